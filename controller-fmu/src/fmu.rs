//! The control laws as a [`Model`] of the export layer. The controller has no state of its
//! own: its outputs are the laws' values at the inputs and parameters as they are now (a
//! direct feedthrough), and a step only moves its time on.

use fmi2_export::{
    CallError, CheckedVariables, DefaultExperiment, Experiment, Logger, MachineState, Model,
    ModelInfo, Unit,
};

use fmi2_export::instance::HEADER_LENGTH;
use fmi2_export::state_bytes::{optional_real_at, push_optional_real, real_at};

use crate::laws::{Law, Settings, Switching};
use crate::variables::{Parameter, Quantity, Variable, VARIABLES};

const PARAMETERS: [Parameter; 7] = [
    Parameter::Law,
    Parameter::Switching,
    Parameter::SkyhookGain,
    Parameter::GroundhookGain,
    Parameter::HybridRatio,
    Parameter::Minimum,
    Parameter::Maximum,
];

/// The model of one instance.
#[derive(Debug, Clone, PartialEq)]
pub struct SeatController {
    /// The parameters in the order of [`PARAMETERS`].
    parameters: [f64; 7],
    seat_velocity: f64,
    mount_velocity: f64,
    /// The time once initialisation has ended.
    time: Option<f64>,
}

impl SeatController {
    fn parameter(&self, parameter: Parameter) -> f64 {
        self.parameters[parameter as usize]
    }

    /// The settings the parameters give (checked when they were set).
    pub fn settings(&self) -> Settings {
        settings_of(&self.parameters).expect("the parameters were checked when set")
    }

    fn value(&self, quantity: Quantity, start_time: f64) -> f64 {
        match quantity {
            Quantity::Time => self.time.unwrap_or(start_time),
            Quantity::Parameter(parameter) => self.parameter(parameter),
            Quantity::SeatVelocity => self.seat_velocity,
            Quantity::MountVelocity => self.mount_velocity,
            Quantity::Command => self
                .settings()
                .command(self.seat_velocity, self.mount_velocity),
            Quantity::DemandedForce => {
                let command = self
                    .settings()
                    .command(self.seat_velocity, self.mount_velocity);
                -command * (self.seat_velocity - self.mount_velocity)
            }
        }
    }
}

/// The settings of `parameters`, or why they are not valid.
fn settings_of(parameters: &[f64; 7]) -> Result<Settings, String> {
    let value = |parameter: Parameter| parameters[parameter as usize];
    let law = match value(Parameter::Law) {
        1.0 => Law::Skyhook,
        2.0 => Law::Groundhook,
        3.0 => Law::Hybrid,
        other => {
            return Err(format!(
                "law must be 1 (skyhook), 2 (groundhook) or 3 (hybrid), not {other}"
            ))
        }
    };
    let switching = match value(Parameter::Switching) {
        1.0 => Switching::OnOff,
        2.0 => Switching::Continuous,
        other => {
            return Err(format!(
                "switching must be 1 (on/off) or 2 (continuous), not {other}"
            ))
        }
    };
    for (parameter, name) in [
        (Parameter::SkyhookGain, "skyhook_gain"),
        (Parameter::GroundhookGain, "groundhook_gain"),
        (Parameter::Minimum, "c_min"),
        (Parameter::Maximum, "c_max"),
    ] {
        let given = value(parameter);
        if !(given.is_finite() && given >= 0.0) {
            return Err(format!("{name} must be finite and at least 0, not {given}"));
        }
    }
    let ratio = value(Parameter::HybridRatio);
    if !(0.0..=1.0).contains(&ratio) {
        return Err(format!("hybrid_ratio must lie in [0, 1], not {ratio}"));
    }
    if value(Parameter::Minimum) > value(Parameter::Maximum) {
        return Err(format!(
            "c_min ({}) must not exceed c_max ({})",
            value(Parameter::Minimum),
            value(Parameter::Maximum)
        ));
    }
    Ok(Settings {
        law,
        switching,
        skyhook_gain: value(Parameter::SkyhookGain),
        groundhook_gain: value(Parameter::GroundhookGain),
        hybrid_ratio: ratio,
        minimum: value(Parameter::Minimum),
        maximum: value(Parameter::Maximum),
    })
}

fn finite_velocity(name: &str, value: f64) -> Result<f64, CallError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(CallError(format!("{name} must be finite, not {value}")))
    }
}

const UNITS: &[Unit] = &[
    ("s", [0, 0, 1, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("N", [1, 1, -2, 0]),
    ("N.s/m", [1, 0, -1, 0]),
    ("1", [0, 0, 0, 0]),
];

/// The facts of the model description.
pub static INFO: ModelInfo<Quantity> = ModelInfo {
    model_name: "SeatController",
    model_identifier: crate::MODEL_IDENTIFIER,
    description: "Semi-active seat damper control: skyhook, groundhook and hybrid laws, on/off or continuous, \
                  commanding a damping coefficient within the damper's range from the seat's and the mounting's velocities",
    version: env!("CARGO_PKG_VERSION"),
    generation_tool: concat!("seat-controller-fmu ", env!("CARGO_PKG_VERSION")),
    guid_namespace: 0x3c9e_41a7_d2b8_4e61_9f05_7a8c_2e6d_b913,
    variables: &VARIABLES,
    enumerations: &[],
    units: UNITS,
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 10.0,
        step_size: 0.002,
    },
    annotations: &[],
};

const ENCODED_LENGTH: usize = 7 * 8 + 2 * 8 + 1 + 8;

impl Model for SeatController {
    type Quantity = Quantity;

    fn info() -> &'static ModelInfo<Quantity> {
        &INFO
    }

    fn guid() -> &'static str {
        static GUID: std::sync::OnceLock<String> = std::sync::OnceLock::new();
        GUID.get_or_init(|| {
            fmi2_export::guid::guid_of(INFO.guid_namespace, INFO.variables, INFO.enumerations)
        })
    }

    fn new() -> Self {
        SeatController {
            parameters: PARAMETERS.map(Parameter::start),
            seat_velocity: 0.0,
            mount_velocity: 0.0,
            time: None,
        }
    }

    fn get(
        &mut self,
        experiment: &Experiment,
        variables: &CheckedVariables<'_, Quantity>,
        values: &mut [f64],
    ) -> Result<(), CallError> {
        for (slot, variable) in values.iter_mut().zip(variables.iter()) {
            *slot = self.value(variable.quantity, experiment.start_time);
        }
        Ok(())
    }

    fn set(
        &mut self,
        changes: &[(&'static Variable, f64)],
        _stepping: bool,
    ) -> Result<(), CallError> {
        let mut next = self.clone();
        for &(variable, value) in changes {
            match variable.quantity {
                Quantity::Parameter(parameter) => next.parameters[parameter as usize] = value,
                Quantity::SeatVelocity => {
                    next.seat_velocity = finite_velocity(variable.name, value)?
                }
                Quantity::MountVelocity => {
                    next.mount_velocity = finite_velocity(variable.name, value)?
                }
                _ => {
                    return Err(CallError(format!(
                        "variable {} is an {} and cannot be set",
                        variable.name,
                        variable.causality.as_str()
                    )))
                }
            }
        }
        settings_of(&next.parameters).map_err(CallError)?;
        *self = next;
        Ok(())
    }

    fn initialize(&mut self, experiment: &Experiment) -> Result<(), CallError> {
        self.time = Some(experiment.start_time);
        Ok(())
    }

    fn do_step(&mut self, target: f64, _logger: &Logger) -> Result<(), CallError> {
        self.time = Some(target);
        Ok(())
    }

    fn time(&self) -> Option<f64> {
        self.time
    }

    const STATE_TAG: [u8; 8] = *b"SEATCTL1";

    /// The parameters, the two inputs, a flag for a running instance and its time.
    fn to_bytes(&self) -> Vec<u8> {
        let mut bytes = Vec::with_capacity(ENCODED_LENGTH);
        for value in self
            .parameters
            .iter()
            .chain([&self.seat_velocity, &self.mount_velocity])
        {
            bytes.extend_from_slice(&value.to_le_bytes());
        }
        push_optional_real(&mut bytes, self.time);
        bytes
    }

    fn from_bytes(
        bytes: &[u8],
        machine_state: MachineState,
        experiment: &Experiment,
    ) -> Result<Self, CallError> {
        if bytes.len() != ENCODED_LENGTH {
            return Err(CallError(format!(
                "a serialized state of this FMU has {} bytes, not {}",
                ENCODED_LENGTH + HEADER_LENGTH,
                bytes.len() + HEADER_LENGTH
            )));
        }
        let real = |index: usize| real_at(bytes, 8 * index);
        let mut parameters = [0.0; 7];
        for (index, slot) in parameters.iter_mut().enumerate() {
            *slot = real(index);
        }
        settings_of(&parameters)
            .map_err(|reason| CallError(format!("the serialized state is invalid: {reason}")))?;
        let seat_velocity = finite_velocity("the serialized seat_velocity", real(7))?;
        let mount_velocity = finite_velocity("the serialized mount_velocity", real(8))?;
        let time = optional_real_at(bytes, 72)
            .map_err(|_| CallError("the serialized state's time is malformed".into()))?;
        let running = machine_state.has_run();
        if running.is_some_and(|running| running != time.is_some()) {
            return Err(CallError(format!(
                "a serialized state in {} {} a time",
                machine_state.name(),
                if time.is_some() {
                    "cannot have"
                } else {
                    "must have"
                }
            )));
        }
        if let Some(time) = time {
            let stop = experiment.stop_time.unwrap_or(f64::INFINITY);
            if !(time >= experiment.start_time && time <= stop + 1e-9 * stop.abs().max(1.0)) {
                return Err(CallError(format!(
                    "the serialized time {time} s lies outside the experiment"
                )));
            }
        }
        Ok(SeatController {
            parameters,
            seat_velocity,
            mount_velocity,
            time,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::{Instance, SavedState, VariableType};

    fn instance() -> Instance<SeatController> {
        Instance::new(Logger::without_callback("test"))
    }

    fn reference(name: &str) -> u32 {
        fmi2_export::variable::by_name(&VARIABLES, name).unwrap().0
    }

    fn get(instance: &mut Instance<SeatController>, name: &str) -> f64 {
        let mut value = [0.0];
        instance
            .get(&[reference(name)], VariableType::Real, &mut value)
            .unwrap();
        value[0]
    }

    #[test]
    fn the_command_follows_the_inputs_at_once() {
        let mut instance = instance();
        instance.enter_initialization_mode();
        instance.exit_initialization_mode().unwrap();
        instance
            .set(
                &[reference("seat_velocity"), reference("mount_velocity")],
                VariableType::Real,
                &[0.2, -0.3],
            )
            .unwrap();
        // Continuous skyhook, c_sky 2000: 2000·0.2/0.5 = 800 N·s/m, force −400 N.
        assert!((get(&mut instance, "c2_command") - 800.0).abs() < 1e-9);
        assert!((get(&mut instance, "damper_force") + 400.0).abs() < 1e-9);
        instance
            .set(&[reference("switching")], VariableType::Integer, &[1.0])
            .unwrap();
        assert_eq!(get(&mut instance, "c2_command"), 20_000.0);
    }

    #[test]
    fn bad_settings_are_refused_and_nothing_is_applied() {
        let mut instance = instance();
        for (name, value, call_type) in [
            ("law", 4.0, VariableType::Integer),
            ("switching", 0.0, VariableType::Integer),
            ("hybrid_ratio", 1.5, VariableType::Real),
            ("skyhook_gain", -1.0, VariableType::Real),
            ("c_min", f64::NAN, VariableType::Real),
            ("seat_velocity", f64::INFINITY, VariableType::Real),
        ] {
            let error = instance
                .set(&[reference(name)], call_type, &[value])
                .unwrap_err();
            assert!(error.0.contains(name), "{}", error.0);
        }
        let error = instance
            .set(
                &[reference("c_max"), reference("c_min")],
                VariableType::Real,
                &[50.0, 60.0],
            )
            .unwrap_err();
        assert!(error.0.contains("c_min"), "{}", error.0);
        assert_eq!(instance.model(), &SeatController::new());
    }

    #[test]
    fn a_saved_state_round_trips_and_a_tampered_one_is_refused() {
        let mut instance = instance();
        instance.setup_experiment(0.0, Some(1.0)).unwrap();
        instance.enter_initialization_mode();
        instance.exit_initialization_mode().unwrap();
        instance
            .set(&[reference("seat_velocity")], VariableType::Real, &[0.4])
            .unwrap();
        instance.do_step(0.0, 0.5).unwrap();
        let bytes = instance.save().to_bytes();
        let restored = SavedState::<SeatController>::from_bytes(&bytes).unwrap();
        assert_eq!(restored.to_bytes(), bytes);
        let mut tampered = bytes.clone();
        // The law, first of the model's bytes after the layer's header.
        let law = fmi2_export::instance::HEADER_LENGTH;
        tampered[law..law + 8].copy_from_slice(&7.0f64.to_le_bytes());
        assert!(SavedState::<SeatController>::from_bytes(&tampered).is_err());
        assert!(SavedState::<SeatController>::from_bytes(&bytes[..bytes.len() - 1]).is_err());
    }
}
