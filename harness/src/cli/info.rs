//! `harness info FMU`: what `fmpy info` shows: the model, its capabilities and variables.

use harness_core::fmu::ArchiveLimits;
use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use harness_core::fmu::ModelInfo;

#[derive(Debug, Args)]
#[command(
    about = "Show an FMU's model information, capabilities and variables",
    after_help = "Example:\n  harness info dist/SeatHarvester.fmu\n  harness info model.fmu --json"
)]
pub struct InfoArguments {
    /// The .fmu file or unpacked FMU folder (default: dist/SeatHarvester.fmu).
    fmu: Option<PathBuf>,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

pub fn run(arguments: InfoArguments, limits: &ArchiveLimits) -> Result<()> {
    let path = super::fmu_path(arguments.fmu)?;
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

fn or_dash<T: ToString>(value: Option<T>) -> String {
    value.map_or("-".to_string(), |value| value.to_string())
}

fn describe(info: &ModelInfo, platforms: &[String]) -> String {
    let mut text = String::new();
    let mut line = |label: &str, value: String| text.push_str(&format!("  {label:<44} {value}\n"));
    line("FMI version", info.fmi_version.clone());
    line("Model name", info.model_name.clone());
    line("GUID", info.guid.clone());
    line("Description", or_dash(info.description.as_ref()));
    line("Generation tool", or_dash(info.generation_tool.as_ref()));
    line("Variables", info.variables.len().to_string());
    line("Default start time", or_dash(info.default_start_time));
    line("Default stop time", or_dash(info.default_stop_time));
    line("Default step size", or_dash(info.default_step_size));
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
        line(
            "canHandleVariableCommunicationStepSize",
            capabilities
                .can_handle_variable_communication_step_size
                .to_string(),
        );
        line(
            "canGetAndSetFMUstate",
            capabilities.can_get_and_set_fmu_state.to_string(),
        );
        line(
            "canSerializeFMUstate",
            capabilities.can_serialize_fmu_state.to_string(),
        );
        line(
            "canInterpolateInputs",
            capabilities.can_interpolate_inputs.to_string(),
        );
        line(
            "canBeInstantiatedOnlyOncePerProcess",
            capabilities
                .can_be_instantiated_only_once_per_process
                .to_string(),
        );
        line(
            "providesDirectionalDerivative",
            capabilities.provides_directional_derivative.to_string(),
        );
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
            format!("{:?}", variable.value_type),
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
    text
}
