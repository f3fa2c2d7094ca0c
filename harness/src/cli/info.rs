//! `harness info FMU`: what `fmpy info` shows: the model, its capabilities and variables.

use harness_core::fmu::ArchiveLimits;
use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use harness_core::fmu::ModelInfo;

#[derive(Debug, Args)]
#[command(
    about = "Show an FMU's model information, capabilities and variables, or an SSP system's components, parameters and connections",
    after_help = "Example:\n  harness info dist/SeatHarvester.fmu\n  harness info model.fmu --json"
)]
pub struct InfoArguments {
    /// The .fmu file or unpacked FMU folder, or an SSP system (.ssp, its folder or .ssd)
    /// (default: dist/SeatHarvester.fmu).
    fmu: Option<PathBuf>,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    pub limits: super::LimitArguments,
}

pub fn run(arguments: InfoArguments) -> Result<()> {
    let limits = &arguments.limits.limits();
    let path = super::fmu_path(arguments.fmu)?;
    if super::optimize::is_system(&path) {
        return system_info(&path, arguments.json, limits);
    }
    // Only the model description is read: nothing is unpacked or loaded.
    let info = harness_core::fmu::describe(&path, limits)?;
    let platforms = match &info.co_simulation {
        Some(capabilities) => {
            harness_core::fmu::binary_platforms(&path, &capabilities.model_identifier, limits)?
        }
        None => Vec::new(),
    };
    if arguments.json {
        #[derive(serde::Serialize)]
        struct InfoJson<'a> {
            #[serde(flatten)]
            info: &'a ModelInfo,
            /// The platform folders of binaries/ that hold the Co-Simulation library.
            platforms: &'a [String],
        }
        return super::print_json(&InfoJson {
            info: &info,
            platforms: &platforms,
        });
    }
    print!("{}", describe(&info, &platforms));
    Ok(())
}

/// An SSP system: its components (each FMU's model description read, nothing loaded),
/// their parameter values and the connections.
fn system_info(path: &std::path::Path, json: bool, limits: &ArchiveLimits) -> Result<()> {
    let package = harness_core::cosim::ssp::open(path, limits)?;
    let structure = &package.structure;
    let mut models = Vec::new();
    for component in &structure.components {
        let source = package.resolve(&component.source, &component.origin)?;
        models.push(harness_core::fmu::describe(&source, limits)?);
    }
    if json {
        #[derive(serde::Serialize)]
        struct ComponentJson<'a> {
            name: &'a str,
            source: &'a str,
            model_name: &'a str,
            parameters: Vec<(String, String)>,
        }
        let components: Vec<ComponentJson> = structure
            .components
            .iter()
            .zip(&models)
            .map(|(component, model)| ComponentJson {
                name: &component.name,
                source: &component.source,
                model_name: &model.model_name,
                parameters: component
                    .parameters
                    .iter()
                    .map(|parameter| (parameter.name.clone(), parameter.value.text()))
                    .collect(),
            })
            .collect();
        let connections: Vec<String> = structure.connections.iter().map(connection_text).collect();
        return super::print_json(&serde_json::json!({
            "system": structure.system_name,
            "components": components,
            "connections": connections,
            "default_experiment": {
                "start_time": structure.default_experiment.start_time,
                "stop_time": structure.default_experiment.stop_time,
                "step_size": structure.default_experiment.step_size,
            },
        }));
    }
    let mut text = format!(
        "System {} ({}): {} component(s), {} connection(s)\n\n",
        structure.system_name,
        path.display(),
        structure.components.len(),
        structure.connections.len()
    );
    for (component, model) in structure.components.iter().zip(&models) {
        text.push_str(&format!(
            "  component {}: {} (model {}, FMI {})\n",
            component.name, component.source, model.model_name, model.fmi_version
        ));
        let rated = rated_text(model);
        if rated != "none" {
            text.push_str(&format!("    rated outputs: {rated}\n"));
        }
        for parameter in &component.parameters {
            text.push_str(&format!(
                "    {} = {}\n",
                parameter.name,
                parameter.value.text()
            ));
        }
    }
    text.push_str("\nConnections\n\n");
    for connection in &structure.connections {
        text.push_str(&format!("  {}\n", connection_text(connection)));
    }
    text.push_str("\n`harness info COMPONENT_FMU` lists a component's variables.\n");
    print!("{}", harness_core::terminal_text::printable(&text));
    Ok(())
}

/// A connection as `seat.seat_velocity -> controller.seat_velocity`.
fn connection_text(connection: &harness_core::cosim::ssp::Connection) -> String {
    format!(
        "{}.{} -> {}.{}",
        connection.start_element,
        connection.start_connector,
        connection.end_element,
        connection.end_connector
    )
}

/// The outputs the FMU marks for an ISO 2631-1 rating, with their axes: "seat_acceleration
/// (z), seat_acceleration_x (x)", or "none".
fn rated_text(info: &ModelInfo) -> String {
    if info.rated_outputs.is_empty() {
        return "none".into();
    }
    info.rated_outputs
        .iter()
        .map(|rated| format!("{} ({})", rated.variable, rated.axis))
        .collect::<Vec<_>>()
        .join(", ")
}

fn or_dash<T: ToString>(value: Option<T>) -> String {
    value.map_or("-".to_string(), |value| value.to_string())
}

fn describe(info: &ModelInfo, platforms: &[String]) -> String {
    let mut text = String::new();
    let mut line = |label: &str, value: String| text.push_str(&format!("  {label:<44} {value}\n"));
    line("FMI version", info.fmi_version.clone());
    line("Model name", info.model_name.clone());
    line(
        if info.is_fmi3() {
            "Instantiation token"
        } else {
            "GUID"
        },
        info.guid.clone(),
    );
    line("Description", or_dash(info.description.as_ref()));
    line("Generation tool", or_dash(info.generation_tool.as_ref()));
    line("Variables", info.variables.len().to_string());
    line("Default start time", or_dash(info.default_start_time));
    line("Default stop time", or_dash(info.default_stop_time));
    line("Default step size", or_dash(info.default_step_size));
    line("Rated outputs (ISO 2631-1, axis)", rated_text(info));
    if let Some(capabilities) = &info.co_simulation {
        line(
            "Co-Simulation model identifier",
            capabilities.model_identifier.clone(),
        );
        line(
            "Platforms (binaries/)",
            if platforms.is_empty() {
                "none".to_string()
            } else {
                platforms.join(", ")
            },
        );
        // The capabilities under the names the FMU's version gives them (FMI 3.0 has no
        // canInterpolateInputs).
        let fmi3 = info.is_fmi3();
        let mut flags = vec![
            (
                "canHandleVariableCommunicationStepSize",
                capabilities.can_handle_variable_communication_step_size,
            ),
            (
                if fmi3 {
                    "canGetAndSetFMUState"
                } else {
                    "canGetAndSetFMUstate"
                },
                capabilities.can_get_and_set_fmu_state,
            ),
            (
                if fmi3 {
                    "canSerializeFMUState"
                } else {
                    "canSerializeFMUstate"
                },
                capabilities.can_serialize_fmu_state,
            ),
        ];
        if !fmi3 {
            flags.push(("canInterpolateInputs", capabilities.can_interpolate_inputs));
        }
        flags.push((
            "canBeInstantiatedOnlyOncePerProcess",
            capabilities.can_be_instantiated_only_once_per_process,
        ));
        flags.push((
            if fmi3 {
                "providesDirectionalDerivatives"
            } else {
                "providesDirectionalDerivative"
            },
            capabilities.provides_directional_derivative,
        ));
        for (name, value) in flags {
            line(name, value.to_string());
        }
    }
    let mut text = format!("Model info\n\n{text}\nVariables\n\n");
    text.push_str(&format!(
        "  {:<20} {:<12} {:<11} {:<11} {:<8} {:>20} {:>8} {:>8} {:<7} {}\n",
        "name",
        "type",
        "causality",
        "variability",
        "vr",
        "start",
        "min",
        "max",
        "unit",
        "description"
    ));
    for variable in &info.variables {
        text.push_str(&format!(
            "  {:<20} {:<12} {:<11} {:<11} {:<8} {:>20} {:>8} {:>8} {:<7} {}\n",
            variable.name,
            variable.fmi3_type.map_or_else(
                || format!("{:?}", variable.value_type),
                |fmi3_type| format!("{fmi3_type:?}")
            ),
            variable.causality,
            variable.variability,
            variable.value_reference,
            or_dash(variable.start.as_ref()),
            or_dash(variable.min),
            or_dash(variable.max),
            or_dash(variable.unit.as_ref()),
            variable.description.as_deref().unwrap_or("")
        ));
    }
    if !info.not_imported.is_empty() {
        text.push_str("\nNot imported (neither recorded nor set by this master)\n\n");
        for variable in &info.not_imported {
            text.push_str(&format!("  {variable}\n"));
        }
    }
    let enumerations: Vec<_> = info
        .variables
        .iter()
        .filter(|variable| !variable.items.is_empty())
        .collect();
    if !enumerations.is_empty() {
        text.push_str("\nEnumerations (the values --set takes, by name or number)\n\n");
        for variable in enumerations {
            let items: Vec<String> = variable
                .items
                .iter()
                .map(|(name, value)| format!("{name} = {value}"))
                .collect();
            text.push_str(&format!("  {:<20} {}\n", variable.name, items.join(", ")));
        }
    }
    text
}
