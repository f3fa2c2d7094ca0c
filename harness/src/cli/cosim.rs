//! `harness cosim`: run a system of FMUs described in SSP 1.0, write the chosen signals as
//! CSV, and rate the seat's acceleration by ISO 2631-1 as `simulate` does.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use harness_core::cosim::{self, Algorithm, Endpoint, Options};
use harness_core::fmu::Experiment;
use harness_core::iso2631::Axis;
use harness_core::simulation::rated_run::{run_rated, RatedOutput};
use harness_core::simulation::{Simulation, SystemSimulation};
use serde::Serialize;

#[derive(Debug, Clone, Copy, ValueEnum)]
enum AlgorithmName {
    /// Every component steps from the values at the step's start (libcosim's scheme).
    Jacobi,
    /// The components step one after the other, each with the latest values.
    GaussSeidel,
}

#[derive(Debug, Args)]
#[command(
    about = "Co-simulate a system of FMUs described in SSP 1.0 (.ssp, a folder or an .ssd), write signals as CSV, rate the seat by ISO 2631-1",
    after_help = "Examples:\n  harness cosim examples/semi-active.ssp --stop 10\n  \
                  harness cosim examples/semi-active.ssp --set controller.law=2 --out run.csv\n  \
                  harness cosim examples/semi-active.ssp --algorithm gauss-seidel --record seat.seat_acceleration,controller.c2_command\n\n\
                  The communication step is --step, else the SSD's osp:FixedStepAlgorithm \
                  baseStepSize, else the smallest default step of the FMUs. The rated outputs \
                  are those the FMUs mark (the iso2631 vendor annotation), or --output."
)]
pub struct CosimArguments {
    /// The system: an .ssp archive, a folder holding SystemStructure.ssd, or an .ssd file.
    system: PathBuf,
    /// A parameter file (.ssv, as `calibrate` writes it): each of its values is set on every
    /// component whose FMU has a variable of that name (COMPONENT.NAME names one), after the
    /// SSD's values and before --set.
    #[arg(long, value_name = "FILE.ssv")]
    params: Option<PathBuf>,
    /// Set a component's parameter or input before initialisation, after the SSD's values:
    /// COMPONENT.NAME=VALUE (repeatable).
    #[arg(long = "set", value_name = "COMPONENT.NAME=VALUE")]
    set: Vec<String>,
    /// Start time, s (default: the SSD's default experiment, else 0).
    #[arg(long, allow_negative_numbers = true)]
    start: Option<f64>,
    /// Stop time, s (default: the SSD's default experiment, else 10).
    #[arg(long, allow_negative_numbers = true)]
    stop: Option<f64>,
    /// Communication step, s.
    #[arg(long)]
    step: Option<f64>,
    /// The order of the steps within a communication step.
    #[arg(long, value_enum, default_value_t = AlgorithmName::Jacobi)]
    algorithm: AlgorithmName,
    /// The Gauss-Seidel order of the components, comma-separated (default: the SSD's).
    #[arg(long, value_delimiter = ',', value_name = "COMPONENTS")]
    order: Vec<String>,
    /// Signals to record, COMPONENT.VARIABLE, comma-separated (default: both ends of every
    /// connection and the rated outputs).
    #[arg(long, value_delimiter = ',', value_name = "SIGNALS")]
    record: Vec<String>,
    /// Write the recorded signals to this CSV file ("time" first).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    #[command(flatten)]
    rating: super::RatingArguments,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
    /// Stop the run when it has taken this much wall-clock time, s.
    #[arg(long, value_name = "SECONDS", value_parser = super::positive_seconds)]
    timeout: Option<f64>,
    /// Run the whole system in a child process, so that a crash, an abort or a hang of a
    /// component is an error of this run (for FMUs you do not trust).
    #[arg(long)]
    isolate: bool,
    #[command(flatten)]
    pub limits: super::LimitArguments,
}

#[derive(Serialize)]
struct CosimReport {
    system: String,
    components: Vec<String>,
    algorithm: Algorithm,
    start: f64,
    stop: f64,
    step: f64,
    set: Vec<String>,
    csv: Option<String>,
    samples: usize,
    /// Set when a component ended the simulation early: the time the run ended at.
    terminated_at: Option<f64>,
    recorded: Vec<String>,
    rated: Vec<String>,
    assessment: Option<harness_core::assess::assessment::Assessment>,
    warning: Option<String>,
    fmu_warnings: Vec<String>,
}

/// The signals to rate with their axes.
fn rated_signals(
    arguments: &CosimArguments,
    system: &cosim::System,
) -> Result<Vec<(Endpoint, Axis)>> {
    if let Some(given) = &arguments.rating.output {
        let endpoint = system.endpoint(given).map_err(anyhow::Error::msg)?;
        let info = &system.components[endpoint.component].fmu.info;
        let variable = given.split_once('.').map_or("", |(_, name)| name);
        let axis = match (arguments.rating.axis, info.marked_axis(variable)) {
            (Some(axis), _) => axis,
            (None, Some(marked)) => marked.parse().context("the FMU's rating annotation")?,
            (None, None) => Axis::Z,
        };
        return Ok(vec![(endpoint, axis)]);
    }
    let mut rated: Vec<(Endpoint, Axis)> = Vec::new();
    for component in &system.components {
        for marked in &component.fmu.info.rated_outputs {
            let axis: Axis = marked
                .axis
                .parse()
                .with_context(|| format!("the rating annotation of {}", component.name))?;
            if rated.iter().any(|(_, other)| *other == axis) {
                continue;
            }
            let endpoint = system
                .endpoint(&format!("{}.{}", component.name, marked.variable))
                .map_err(anyhow::Error::msg)?;
            rated.push((endpoint, axis));
        }
    }
    Ok(rated)
}

/// The options of a run of `system` from the arguments and the SSD's default experiment.
fn options(arguments: &CosimArguments, system: &cosim::System) -> Result<Options> {
    let defaults = system.package.structure.default_experiment;
    let start = arguments.start.or(defaults.start_time).unwrap_or(0.0);
    let stop = arguments.stop.or(defaults.stop_time).unwrap_or(10.0);
    let step = match arguments.step.or(defaults.step_size) {
        Some(step) => step,
        None => system
            .components
            .iter()
            .filter_map(|component| component.fmu.info.default_step_size)
            .fold(None, |smallest: Option<f64>, step| {
                Some(smallest.map_or(step, |smallest| smallest.min(step)))
            })
            .context(
                "no communication step: give --step, or an osp:FixedStepAlgorithm baseStepSize \
                 in the SSD's DefaultExperiment",
            )?,
    };
    let order = if arguments.order.is_empty() {
        None
    } else {
        Some(
            arguments
                .order
                .iter()
                .map(|name| {
                    system.component_index(name).ok_or_else(|| {
                        super::WrongArgument(format!(
                            "--order names \"{name}\", which is not a component ({})",
                            system.component_names().join(", ")
                        ))
                        .into()
                    })
                })
                .collect::<Result<Vec<_>>>()?,
        )
    };
    Ok(Options {
        experiment: Experiment::new(start, stop, step)?,
        algorithm: match arguments.algorithm {
            AlgorithmName::Jacobi => Algorithm::Jacobi,
            AlgorithmName::GaussSeidel => Algorithm::GaussSeidel,
        },
        order,
    })
}

pub fn run(arguments: CosimArguments) -> Result<()> {
    let limits = &arguments.limits.limits();
    if arguments.isolate {
        return super::rerun_isolated(&arguments.system, arguments.timeout);
    }
    let mut system = cosim::load(&arguments.system, limits)?;
    if let Some(params) = &arguments.params {
        for text in super::parameter_file_settings(params, limits)? {
            let (name, value) = text.split_once('=').unwrap_or((&text, ""));
            let targets: Vec<String> = if name.contains('.') {
                vec![name.to_string()]
            } else {
                system
                    .components
                    .iter()
                    .filter(|component| component.fmu.info.variable(name).is_some())
                    .map(|component| format!("{}.{name}", component.name))
                    .collect()
            };
            if targets.is_empty() {
                super::wrong_argument!(
                    "--params {}: no component of the system has a variable {name}",
                    params.display()
                );
            }
            for target in targets {
                system.set(&format!("{target}={value}")).map_err(|error| {
                    super::WrongArgument(format!(
                        "--params {}: {target}: {error}",
                        params.display()
                    ))
                })?;
            }
        }
    }
    for text in &arguments.set {
        system
            .set(text)
            .map_err(|error| super::WrongArgument(format!("--set {text}: {error}")))?;
    }
    let options = options(&arguments, &system)?;
    let rated = rated_signals(&arguments, &system)?;
    // Refused before the run: an output that is not an acceleration.
    let rated_units = rated
        .iter()
        .map(|(endpoint, axis)| {
            let unit = system
                .variable_info(&endpoint.name)
                .ok()
                .and_then(|variable| variable.unit.as_deref());
            RatedOutput::new(&endpoint.name, *axis, unit)
                .map_err(|error| super::WrongArgument(error).into())
        })
        .collect::<Result<Vec<_>>>()?;
    let mut recorded: Vec<Endpoint> = Vec::new();
    let mut add = |endpoint: Endpoint| {
        if !recorded.contains(&endpoint) {
            recorded.push(endpoint);
        }
    };
    if arguments.record.is_empty() {
        for link in &system.links {
            add(link.from.clone());
            add(link.to.clone());
        }
    } else {
        for name in &arguments.record {
            add(system.endpoint(name).map_err(anyhow::Error::msg)?);
        }
    }
    for (endpoint, _) in &rated {
        add(endpoint.clone());
    }
    let names: Vec<String> = recorded
        .iter()
        .map(|endpoint| endpoint.name.clone())
        .collect();
    let rating = arguments.rating.rating(rated_units);
    let step = options.experiment.step_size;
    let experiment = options.experiment;
    let mut simulation = SystemSimulation::new(&system, options.clone(), &names)?;
    simulation.set_time_limit(arguments.timeout.map(std::time::Duration::from_secs_f64));
    let run = run_rated(
        &mut simulation,
        &[],
        &experiment,
        &rating,
        arguments.out.as_deref(),
        None,
    )?;
    let rated_names: Vec<&str> = rated
        .iter()
        .map(|(endpoint, _)| endpoint.name.as_str())
        .collect();
    let (assessment, warning) = super::rated_assessment(
        run.rating,
        arguments.rating.plot.as_deref(),
        &rated_names.join(", "),
    )?;
    let summary = run.outcome;
    let samples = run.samples;
    super::print_fmu_warnings(&summary.warnings, None);
    if let Some(warning) = &warning {
        eprintln!("warning: {warning}");
    }
    if arguments.json {
        return super::print_json(&CosimReport {
            system: arguments.system.display().to_string(),
            components: system
                .component_names()
                .iter()
                .map(|name| name.to_string())
                .collect(),
            algorithm: options.algorithm,
            start: experiment.start_time,
            stop: experiment.stop_time,
            step,
            set: arguments.set.clone(),
            csv: arguments.out.as_ref().map(|out| out.display().to_string()),
            samples,
            terminated_at: summary.ended_at,
            recorded: names,
            rated: rated
                .iter()
                .map(|(endpoint, _)| endpoint.name.clone())
                .collect(),
            assessment,
            warning,
            fmu_warnings: summary.warnings,
        });
    }
    println!(
        "Co-simulated {} ({}; {} connections) from {} s to {} s, communication step {} s, {} ({} samples)",
        arguments.system.display(),
        system.component_names().join(", "),
        system.links.len(),
        experiment.start_time,
        experiment.stop_time,
        step,
        match options.algorithm {
            Algorithm::Jacobi => "Jacobi",
            Algorithm::GaussSeidel => "Gauss-Seidel",
        },
        samples
    );
    super::print_run_end(
        summary.ended_at.map(|time| ("A component", time)),
        arguments.out.as_deref().map(|out| (out, names.len() + 1)),
        assessment.as_ref(),
    );
    Ok(())
}
