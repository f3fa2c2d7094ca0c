//! `harness simulate`: run any FMU and write its outputs as CSV; rate one output by ISO 2631-1
//! when asked (`--output`) or when the FMU marks one for rating. A record that cannot be
//! rated is a warning, not a failed simulation.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use harness_core::fmu::{Assignment, Experiment, Session};
use harness_core::iso2631::Axis;
use harness_core::simulation::rated_run::{run_rated, RatedOutput};
use harness_core::simulation::Setting;
use serde::Serialize;

#[derive(Debug, Args)]
#[command(
    about = "Simulate an FMU, write its outputs as CSV, and rate an acceleration output by ISO 2631-1",
    after_help = "Examples:\n  harness simulate --set k2=5000 --stop 10 --step 0.002 --out run.csv\n  \
                  harness simulate VanDerPol.fmu --stop 20 --step 0.01 --out run.csv\n  \
                  harness simulate other.fmu --set k=2 --output a_seat --axis z --json\n\n\
                  Without --output, the output the FMU marks for rating (a vendor annotation \
                  <Tool name=\"iso2631\"><Rating variable=\"...\" axis=\"z\"/></Tool>, as the \
                  seat-harvester FMU has) is rated; an FMU without one is only simulated."
)]
pub struct SimulateArguments {
    /// The .fmu file or unpacked FMU folder (default: dist/SeatHarvester.fmu).
    fmu: Option<PathBuf>,
    /// A parameter file (.ssv, as `calibrate` writes it): its values are set first, --set
    /// after them.
    #[arg(long, value_name = "FILE.ssv")]
    params: Option<PathBuf>,
    /// Set a parameter or input before initialisation: NAME=VALUE (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Start time, s.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    start: f64,
    /// Stop time, s (default: the FMU's default experiment, else 10).
    #[arg(long, allow_negative_numbers = true)]
    stop: Option<f64>,
    /// Communication step, s (default: the FMU's default experiment, else 0.002).
    #[arg(long, allow_negative_numbers = true)]
    step: Option<f64>,
    /// Write the recorded variables to this CSV file (fmpy's layout: "time" first).
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    /// Variables to record, comma-separated (default: all outputs).
    #[arg(long, value_delimiter = ',', value_name = "NAMES")]
    record: Vec<String>,
    /// Send the recorded variables as a live stream, as `harness monitor` reads one: to -
    /// (standard output; the run's report then goes to standard error) or udp://HOST:PORT.
    #[arg(long, value_name = "DESTINATION")]
    stream: Option<String>,
    /// The stream's pace: 1 is real time, 10 ten times faster, 0 as fast as it is read.
    #[arg(long, default_value_t = 1.0, requires = "stream")]
    speed: f64,
    #[command(flatten)]
    rating: super::RatingArguments,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
    /// Stop the run when it has taken this much wall-clock time, s.
    #[arg(long, value_name = "SECONDS", value_parser = super::positive_seconds)]
    timeout: Option<f64>,
    /// Run the FMU in a child process, so that a crash, an abort or a hang of the FMU is an
    /// error of this run (for FMUs you do not trust).
    #[arg(long)]
    isolate: bool,
    #[command(flatten)]
    pub limits: super::LimitArguments,
}

#[derive(Serialize)]
struct SimulationReport<'a> {
    fmu: String,
    start: f64,
    stop: f64,
    step: f64,
    set: Vec<&'a str>,
    csv: Option<String>,
    samples: usize,
    terminated_at: Option<f64>,
    /// The rated output, when one was rated.
    output: Option<&'a str>,
    assessment: Option<harness_core::assess::assessment::Assessment>,
    /// Why no rating was made, when an output was to be rated but could not be.
    warning: Option<String>,
    /// What the FMU warned of during the run (status Warning), each once.
    fmu_warnings: Vec<String>,
}

/// The outputs to rate and their axes: the one asked for (its axis `--axis`, else the FMU's
/// mark, else z), else every output the FMU marks, one per axis.
fn rated_outputs(
    arguments: &SimulateArguments,
    info: &harness_core::fmu::ModelInfo,
) -> Result<Vec<(String, Axis)>> {
    let parse = |axis: &str| -> Result<Axis> {
        axis.parse()
            .with_context(|| format!("the FMU's rating annotation names the axis \"{axis}\""))
    };
    if let Some(given) = arguments.rating.output.as_deref() {
        let name = super::chosen_output(Some(given), info, "rate")?;
        let axis = match (arguments.rating.axis, info.marked_axis(&name)) {
            (Some(axis), _) => axis,
            (None, Some(marked)) => parse(marked)?,
            (None, None) => Axis::Z,
        };
        return Ok(vec![(name, axis)]);
    }
    let mut rated: Vec<(String, Axis)> = Vec::new();
    for marked in &info.rated_outputs {
        let name = super::chosen_output(Some(&marked.variable), info, "rate")?;
        let axis = parse(&marked.axis)?;
        if !rated.iter().any(|(_, other)| *other == axis) {
            rated.push((name, axis));
        }
    }
    if let (Some(axis), [(_, only)]) = (arguments.rating.axis, rated.as_mut_slice()) {
        *only = axis;
    }
    Ok(rated)
}

pub fn run(mut arguments: SimulateArguments) -> Result<()> {
    let limits = &arguments.limits.limits();
    arguments.set =
        super::with_parameter_file(arguments.params.as_deref(), &arguments.set, limits)?;
    let path = super::fmu_path(arguments.fmu.clone())?;
    if arguments.isolate {
        return super::rerun_isolated(&path, arguments.timeout);
    }
    let fmu = harness_core::fmu::open_with(&path, limits)?;
    let assignments = Assignment::parse_all(&fmu.info, &arguments.set)?;
    let stop = arguments
        .stop
        .or(fmu.info.default_stop_time)
        .unwrap_or(10.0);
    let step = arguments
        .step
        .or(fmu.info.default_step_size)
        .unwrap_or(0.002);
    let experiment = Experiment::new(arguments.start, stop, step)?;
    let rated = rated_outputs(&arguments, &fmu.info)?;
    // Refused before the run: an output that is not an acceleration.
    let rated_units = rated
        .iter()
        .map(|(name, axis)| {
            let unit = fmu
                .info
                .variable(name)
                .and_then(|variable| variable.unit.as_deref());
            RatedOutput::new(name, *axis, unit).map_err(|error| super::WrongArgument(error).into())
        })
        .collect::<Result<Vec<_>>>()?;
    let to_stdout = arguments.stream.as_deref() == Some("-");
    if to_stdout && arguments.json {
        super::wrong_argument!(
            "--stream - writes the samples to standard output: it cannot take --json too"
        );
    }
    let mut recorded = arguments.record.clone();
    if arguments.out.is_none() && arguments.stream.is_none() {
        // Nothing is written: only the rated outputs are read from the FMU.
        recorded.clear();
    } else if recorded.is_empty() {
        // Every output is written (as fmpy does), and the rated ones with them.
        recorded = fmu
            .info
            .numeric_outputs()
            .into_iter()
            .map(|variable| variable.name.clone())
            .collect();
    }
    for (name, _) in &rated {
        if !recorded.contains(name) {
            recorded.push(name.clone());
        }
    }
    let mut session = Session::new(&fmu, &recorded)?;
    session.set_time_limit(arguments.timeout.map(std::time::Duration::from_secs_f64));
    let names = session.recorded_names().to_vec();
    let settings: Vec<Setting> = assignments
        .into_iter()
        .map(|assignment| Setting {
            component: 0,
            assignment,
        })
        .collect();
    let rating = arguments.rating.rating(rated_units);
    let mut stream = match &arguments.stream {
        Some(destination) => {
            let columns: Vec<(String, Option<String>)> = names
                .iter()
                .map(|name| {
                    let unit = fmu
                        .info
                        .variable(name)
                        .and_then(|variable| variable.unit.clone());
                    (name.clone(), unit)
                })
                .collect();
            Some(
                harness_core::monitor::sender::StreamSender::open(
                    destination,
                    &columns,
                    arguments.speed,
                )
                .map_err(super::WrongArgument)?,
            )
        }
        None => None,
    };
    let mut send = |time: f64, values: &[f64]| match stream.as_mut() {
        Some(stream) => stream.row(time, values),
        None => Ok(()),
    };
    let run = run_rated(
        &mut session,
        &settings,
        &experiment,
        &rating,
        arguments.out.as_deref(),
        Some(&mut send),
    )?;
    if let Some(stream) = stream.take() {
        stream.finish().map_err(anyhow::Error::msg)?;
    }
    let rated_names = || {
        rated
            .iter()
            .map(|(name, _)| name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let (assessment, warning) =
        super::rated_assessment(run.rating, arguments.rating.plot.as_deref(), &rated_names())?;
    let (samples, last_time, terminated_at) = (run.samples, run.last_time, run.outcome.ended_at);
    let fmu_warnings = run.outcome.warnings;
    super::print_fmu_warnings(&fmu_warnings, None);
    if let Some(warning) = &warning {
        eprintln!("warning: {warning}");
    }
    if arguments.json {
        return super::print_json(&SimulationReport {
            fmu: path.display().to_string(),
            start: arguments.start,
            stop,
            step,
            set: arguments.set.iter().map(String::as_str).collect(),
            csv: arguments.out.as_ref().map(|out| out.display().to_string()),
            samples,
            terminated_at,
            output: rated.first().map(|(name, _)| name.as_str()),
            assessment,
            warning,
            fmu_warnings,
        });
    }
    if to_stdout {
        // Standard output holds the stream: the report goes to standard error.
        eprintln!(
            "Simulated {} from {} s to {} s ({} samples), streamed to standard output",
            path.display(),
            arguments.start,
            last_time,
            samples
        );
        if let Some(assessment) = assessment.as_ref() {
            eprint!("{}", assessment.to_text());
        }
        return Ok(());
    }
    println!(
        "Simulated {} from {} s to {} s with a communication step of {} s ({} samples){}",
        path.display(),
        arguments.start,
        last_time,
        step,
        samples,
        if arguments.set.is_empty() {
            String::new()
        } else {
            format!(", {}", arguments.set.join(", "))
        }
    );
    super::print_run_end(
        terminated_at.map(|time| ("The FMU", time)),
        arguments.out.as_deref().map(|out| (out, names.len() + 1)),
        assessment.as_ref(),
    );
    Ok(())
}
