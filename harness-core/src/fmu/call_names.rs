//! The names of the FMI functions the master calls, as FMI 3.0 names them: errors and the
//! watchdog name the call an FMU's author will find in its own version's standard.

/// The FMI 3.0 function that does what the FMI 2.0 function `fmi2` does for this master.
pub(crate) fn in_fmi3(fmi2: &'static str) -> &'static str {
    match fmi2 {
        "fmi2Instantiate" => "fmi3InstantiateCoSimulation",
        // FMI 3.0 takes the experiment's times in fmi3EnterInitializationMode.
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => "fmi3EnterInitializationMode",
        "fmi2ExitInitializationMode" => "fmi3ExitInitializationMode",
        "fmi2DoStep" => "fmi3DoStep",
        "fmi2GetReal" => "fmi3GetFloat64",
        "fmi2GetInteger" => "fmi3GetInt32",
        "fmi2GetBoolean" => "fmi3GetBoolean",
        "fmi2SetReal" => "fmi3SetFloat64",
        "fmi2SetInteger" => "fmi3SetInt32",
        "fmi2SetBoolean" => "fmi3SetBoolean",
        "fmi2SetString" => "fmi3SetString",
        "fmi2Get" => "fmi3Get",
        "fmi2Set" => "fmi3Set",
        "fmi2Get*Status" => "fmi3DoStep",
        "fmi2Terminate" => "fmi3Terminate",
        "fmi2Reset" => "fmi3Reset",
        "fmi2FreeInstance" => "fmi3FreeInstance",
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_call_the_master_makes_has_its_fmi3_name() {
        for call in super::super::watchdog::Call::all() {
            let name = call.name();
            if name.starts_with("fmi2") {
                assert!(in_fmi3(name).starts_with("fmi3"), "{name}");
            }
        }
        assert_eq!(in_fmi3("fmi2DoStep"), "fmi3DoStep");
    }
}
