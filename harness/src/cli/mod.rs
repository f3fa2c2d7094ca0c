//! The command line: one subcommand per module.

mod assess;
mod calibrate;
mod cosim;
mod guidance;
mod info;
mod monitor;
mod optimize;
mod reproduce;
mod simulate;
mod spectrum;
mod study;

use clap::{Parser, Subcommand};
use harness_core::fmu::unpack::MEBIBYTE;
use harness_core::fmu::ArchiveLimits;

#[derive(Debug, Parser)]
#[command(
    name = "harness",
    version,
    about = "FMI 2.0 and 3.0 master with ISO 2631-1 whole-body vibration evaluation and seat optimisation",
    long_about = "Simulates FMI 2.0 and FMI 3.0 Co-Simulation FMUs (by default the seat-harvester FMU in dist/), \
                  rates acceleration by ISO 2631-1:1997, optimises designs, and reproduces the \
                  onion-harvester paper."
)]
pub struct Arguments {
    #[command(subcommand)]
    command: Command,
}

impl Arguments {
    /// Whether this is the hidden design worker (whose parent watches its time itself).
    pub fn is_worker(&self) -> bool {
        matches!(self.command, Command::Worker)
    }
}

/// Bounds on what an `.fmu` may unpack to; the defaults are far above any real FMU.
#[derive(Debug, Clone, clap::Args)]
#[command(next_help_heading = "Limits on FMU archives and SSP systems")]
pub struct LimitArguments {
    /// Most MiB an .fmu may unpack to, all files together (for an SSP system: its archive
    /// and all its FMUs together, each distinct FMU unpacked once).
    #[arg(long, value_name = "MIB", default_value_t = ArchiveLimits::default().max_total_bytes / MEBIBYTE)]
    max_unpacked_mib: u64,
    /// Most MiB of an FMU's modelDescription.xml (it is read into memory).
    #[arg(long, value_name = "MIB", default_value_t = ArchiveLimits::default().max_description_bytes / MEBIBYTE)]
    max_description_mib: u64,
    /// Largest ratio of unpacked to packed size of a file over 1 MiB in an .fmu.
    #[arg(long, value_name = "RATIO", default_value_t = ArchiveLimits::default().max_compression_ratio)]
    max_compression_ratio: u64,
    /// Most files and folders in an .fmu.
    #[arg(long, value_name = "COUNT", default_value_t = ArchiveLimits::default().max_entries)]
    max_archive_entries: usize,
    /// Most MiB of an SSP system's .ssd or .ssv file (it is read into memory).
    #[arg(long, value_name = "MIB", default_value_t = ArchiveLimits::default().max_ssp_text_bytes / MEBIBYTE)]
    max_ssp_text_mib: u64,
    /// Deepest nesting of elements in an SSP system's .ssd or .ssv file.
    #[arg(long, value_name = "DEPTH", default_value_t = ArchiveLimits::default().max_ssp_depth)]
    max_ssp_depth: usize,
    /// Most elements in an SSP system's .ssd or .ssv file.
    #[arg(long, value_name = "COUNT", default_value_t = ArchiveLimits::default().max_ssp_elements)]
    max_ssp_elements: usize,
    /// Most components of an SSP system.
    #[arg(long, value_name = "COUNT", default_value_t = ArchiveLimits::default().max_ssp_components)]
    max_ssp_components: usize,
    /// Most parameter bindings of an SSP system, over all its components.
    #[arg(long, value_name = "COUNT", default_value_t = ArchiveLimits::default().max_ssp_bindings)]
    max_ssp_bindings: usize,
    /// Most parameter values of an SSP system, over all its bindings (a parameter file
    /// named by several bindings counts for each).
    #[arg(long, value_name = "COUNT", default_value_t = ArchiveLimits::default().max_ssp_parameters)]
    max_ssp_parameters: usize,
}

impl LimitArguments {
    pub fn limits(&self) -> ArchiveLimits {
        ArchiveLimits {
            max_entries: self.max_archive_entries,
            max_total_bytes: self.max_unpacked_mib.saturating_mul(MEBIBYTE),
            max_description_bytes: self.max_description_mib.saturating_mul(MEBIBYTE),
            max_compression_ratio: self.max_compression_ratio,
            max_ssp_text_bytes: self.max_ssp_text_mib.saturating_mul(MEBIBYTE),
            max_ssp_depth: self.max_ssp_depth,
            max_ssp_elements: self.max_ssp_elements,
            max_ssp_components: self.max_ssp_components,
            max_ssp_bindings: self.max_ssp_bindings,
            max_ssp_parameters: self.max_ssp_parameters,
        }
    }
}

#[derive(Debug, Subcommand)]
enum Command {
    Simulate(simulate::SimulateArguments),
    Cosim(cosim::CosimArguments),
    Assess(assess::AssessArguments),
    Info(info::InfoArguments),
    Optimize(optimize::OptimizeArguments),
    Study(study::StudyArguments),
    Guidance(guidance::GuidanceArguments),
    Calibrate(calibrate::CalibrateArguments),
    Monitor(monitor::MonitorArguments),
    Spectrum(spectrum::SpectrumArguments),
    Reproduce(reproduce::ReproduceArguments),
    /// Answers designs for `optimize --isolate` (started by the harness, not by users).
    #[command(hide = true)]
    Worker,
}

/// Passes on what the FMU warned of during a run (of `case`, if the command runs several),
/// one line each on standard error.
pub fn print_fmu_warnings(warnings: &[String], case: Option<&str>) {
    let case = case.map_or(String::new(), |name| format!("case \"{name}\": "));
    for text in warnings {
        eprintln!("warning: {case}the FMU reports: {text}");
    }
}

/// Writes the rated outputs' figures (PNG and SVG, with their data as CSV) into `folder`,
/// all together, when there is a folder and there are figures.
pub fn write_figures(
    folder: Option<&std::path::Path>,
    figures: Option<Vec<harness_core::assess::figures::AxisFigures>>,
) -> anyhow::Result<()> {
    if let (Some(folder), Some(figures)) = (folder, figures) {
        let mut files = harness_core::atomic_files::FileSet::new();
        harness_core::assess::report::stage_figure_files(&figures, folder, &mut files)?;
        files.commit()?;
    }
    Ok(())
}

/// The assessment of a rated run, its figures written into `plot`; or, when the outputs
/// `rated` could not be rated, the warning that says why.
pub fn rated_assessment(
    rating: Option<Result<harness_core::simulation::rated_run::RatedAssessment, String>>,
    plot: Option<&std::path::Path>,
    rated: &str,
) -> anyhow::Result<(
    Option<harness_core::assess::assessment::Assessment>,
    Option<String>,
)> {
    Ok(match rating {
        Some(Ok((assessment, figures))) => {
            write_figures(plot, figures)?;
            (Some(assessment), None)
        }
        Some(Err(error)) => (
            None,
            Some(format!(
                "{rated} {} not rated by ISO 2631-1: {error}",
                if rated.contains(", ") { "were" } else { "was" }
            )),
        ),
        None => (None, None),
    })
}

/// The end of a run's text: where the model ended it early, the CSV written and the
/// assessment.
pub fn print_run_end(
    ended: Option<(&str, f64)>,
    csv: Option<(&std::path::Path, usize)>,
    assessment: Option<&harness_core::assess::assessment::Assessment>,
) {
    if let Some((who, time)) = ended {
        println!("{who} ended the simulation at t = {time} s.");
    }
    if let Some((out, columns)) = csv {
        println!("Wrote {} ({columns} columns)", out.display());
    }
    if let Some(assessment) = assessment {
        print!("{}", assessment.to_text());
    }
}

/// A command line that is wrong: an option's value malformed, out of its range, missing,
/// or naming what the input does not have. It ends the run with exit code 2, as the
/// argument parser's own errors do.
#[derive(Debug)]
pub struct WrongArgument(pub String);

impl std::fmt::Display for WrongArgument {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter.write_str(&self.0)
    }
}

impl std::error::Error for WrongArgument {}

/// Returns a [`WrongArgument`] error from the enclosing function, formatted as `format!`.
macro_rules! wrong_argument {
    ($($message:tt)*) => {
        return Err($crate::cli::WrongArgument(format!($($message)*)).into())
    };
}
pub(crate) use wrong_argument;

/// The exit code of a failed run: 2 when the command line is wrong (a [`WrongArgument`], a
/// `--set` or `--var` naming no variable or a value out of its range, settings that do not
/// make an experiment or a design run, a column or channel the record does not have,
/// calibration factors that do not fit its channels), 1 otherwise (an input that cannot be
/// read or run, a failed write).
pub fn exit_code(error: &anyhow::Error) -> u8 {
    use harness_core::fmu::FmuError;
    use harness_core::optimize::design::DesignError;
    use harness_core::optimize::objective::ObjectiveError;
    // A variable named that the FMU lacks, or a value outside its domain.
    let wrong_value = |error: &FmuError| {
        matches!(
            error,
            FmuError::UnknownVariable { .. } | FmuError::BadValue { .. }
        )
    };
    let wrong = error.chain().any(|cause| {
        cause.is::<WrongArgument>()
            || cause
                .downcast_ref::<FmuError>()
                .is_some_and(|error| wrong_value(error) || matches!(error, FmuError::Settings(_)))
            || cause
                .downcast_ref::<harness_core::record::RecordError>()
                .is_some_and(harness_core::record::RecordError::is_about_the_options)
            || matches!(
                cause.downcast_ref::<harness_core::assess::assessment::AssessError>(),
                Some(harness_core::assess::assessment::AssessError::Record(record))
                    if record.is_about_the_options()
            )
            || match cause.downcast_ref::<DesignError>() {
                Some(DesignError::Settings(_)) => true,
                Some(DesignError::Fmu(error))
                | Some(DesignError::Objective(ObjectiveError::Fmu(error))) => wrong_value(error),
                _ => false,
            }
            || matches!(
                cause.downcast_ref::<ObjectiveError>(),
                Some(ObjectiveError::Fmu(error)) if wrong_value(error)
            )
    });
    if wrong {
        2
    } else {
        1
    }
}

/// Set by the first Ctrl-C or SIGTERM while [`GRACEFUL_STOP`] is: the running command ends
/// as its input's end would end it (`monitor` prints the shift's totals and saves its state).
pub static STOP: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Set by a command that ends gracefully on an interrupt; a second interrupt ends it at once.
pub static GRACEFUL_STOP: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// A run that ends with this exit code and no error message (`assess --exit-code`).
#[derive(Debug)]
pub struct ExitWith(pub u8);

impl std::fmt::Display for ExitWith {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(formatter, "exit code {}", self.0)
    }
}

impl std::error::Error for ExitWith {}

pub fn run(arguments: Arguments) -> anyhow::Result<()> {
    match arguments.command {
        Command::Simulate(arguments) => simulate::run(arguments),
        Command::Cosim(arguments) => cosim::run(arguments),
        Command::Assess(arguments) => assess::run(arguments),
        Command::Info(arguments) => info::run(arguments),
        Command::Optimize(arguments) => optimize::run(arguments),
        Command::Study(arguments) => study::run(arguments),
        Command::Guidance(arguments) => guidance::run(arguments),
        Command::Calibrate(arguments) => calibrate::run(arguments),
        Command::Monitor(arguments) => monitor::run(arguments),
        Command::Spectrum(arguments) => spectrum::run(arguments),
        Command::Reproduce(arguments) => reproduce::run(arguments),
        // The protocol leaves the standard streams before the FMU is loaded.
        Command::Worker => Ok(harness_core::optimize::design::serve_designs(
            harness_core::simulation::sandbox::ChildChannel::take()?,
        )?),
    }
}

/// The parameters of an SSP parameter file (`--params FILE.ssv`, as `calibrate` writes
/// it) as `--set` writes them, `NAME=VALUE`, in the file's order.
pub fn parameter_file_settings(
    path: &std::path::Path,
    limits: &ArchiveLimits,
) -> anyhow::Result<Vec<String>> {
    let parameters = harness_core::cosim::ssp::parameter_file::read_parameter_file(path, limits)
        .map_err(|error| WrongArgument(format!("--params {}: {error}", path.display())))?;
    Ok(parameters
        .iter()
        .map(|parameter| format!("{}={}", parameter.name, parameter.value.text()))
        .collect())
}

/// `--params` then `--set`: the file's values first, so that `--set` overrides them.
pub fn with_parameter_file(
    params: Option<&std::path::Path>,
    set: &[String],
    limits: &ArchiveLimits,
) -> anyhow::Result<Vec<String>> {
    let mut settings = match params {
        Some(path) => parameter_file_settings(path, limits)?,
        None => Vec::new(),
    };
    settings.extend(set.iter().cloned());
    Ok(settings)
}

/// The seat-harvester FMU that the commands use when no FMU is given: `dist/` of the working
/// folder, or of the workspace the `harness` executable sits in (`target/<profile>/`).
const DEFAULT_FMU: &str = "SeatHarvester.fmu";

/// The FMU to use: the one given, or this project's `dist/SeatHarvester.fmu`.
pub fn fmu_path(given: Option<std::path::PathBuf>) -> anyhow::Result<std::path::PathBuf> {
    if let Some(path) = given {
        return Ok(path);
    }
    let relative = std::path::Path::new("dist").join(DEFAULT_FMU);
    default_file(
        &relative,
        "build it with `cargo xtask pack` or pass the path of an .fmu",
    )
    .map_err(|missing| WrongArgument(format!("no FMU given and {missing}")).into())
}

/// A file of this project the commands use by default: `relative` to the working folder, or
/// to the workspace the `harness` executable sits in (`target/<profile>/`); else an error
/// that says what to do (`hint`).
pub fn default_file(relative: &std::path::Path, hint: &str) -> anyhow::Result<std::path::PathBuf> {
    let beside_executable = std::env::current_exe()
        .ok()
        .and_then(|executable| Some(executable.parent()?.parent()?.parent()?.join(relative)));
    std::iter::once(relative.to_path_buf())
        .chain(beside_executable)
        .find(|candidate| candidate.is_file())
        .ok_or_else(|| anyhow::anyhow!("{} was not found: {hint}", relative.display()))
}

/// The output a command works on: `given`, else the one the FMU marks for rating; it must
/// be a variable of the FMU. `purpose` completes "give the output to … with --output".
pub fn chosen_output(
    given: Option<&str>,
    info: &harness_core::fmu::ModelInfo,
    purpose: &str,
) -> anyhow::Result<String> {
    use anyhow::Context;
    let name = info.output_to_rate(given).ok_or_else(|| {
        WrongArgument(format!(
            "the FMU marks no output for rating: give the output to {purpose} with --output"
        ))
    })?;
    harness_core::fmu::find_variable(info, name)
        .with_context(|| format!("give the output to {purpose} with --output"))?;
    Ok(name.to_string())
}

/// Prints a value as pretty JSON.
pub fn print_json(value: &impl serde::Serialize) -> anyhow::Result<()> {
    println!("{}", serde_json::to_string_pretty(value)?);
    Ok(())
}

/// How `simulate` and `cosim` rate their outputs and draw the figures.
#[derive(Debug, clap::Args)]
pub struct RatingArguments {
    /// The acceleration output to rate by ISO 2631-1: NAME of an FMU, COMPONENT.NAME of a
    /// system (default: the ones the FMUs mark, one per axis).
    #[arg(long)]
    pub output: Option<String>,
    /// The axis that output stands for (x, y or z): sets the default weighting (default: the
    /// FMU's mark, else z).
    #[arg(long)]
    pub axis: Option<harness_core::iso2631::Axis>,
    /// A frequency weighting other than the standard's for the axis (wk, wd, wf, wc, we, wj, wb).
    #[arg(long)]
    pub weighting: Option<harness_core::iso2631::Weighting>,
    #[command(flatten)]
    pub evaluation: EvaluationArguments,
    /// Write the figures of the rated outputs (weighted time history with the running r.m.s.
    /// and the MTVV, one-third-octave bands, spectra; PNG and SVG) and their data (CSV) to
    /// this folder.
    #[arg(long, value_name = "FOLDER")]
    pub plot: Option<std::path::PathBuf>,
}

impl RatingArguments {
    /// The rating of `outputs` as these arguments ask.
    pub fn rating(
        &self,
        outputs: Vec<harness_core::simulation::rated_run::RatedOutput>,
    ) -> harness_core::simulation::rated_run::Rating {
        harness_core::simulation::rated_run::Rating {
            outputs,
            weighting: self.weighting,
            options: self.evaluation.options(),
            hours: self.evaluation.hours,
            figures: self.plot.is_some(),
        }
    }
}

/// The ISO 2631-1 options shared by `simulate` and `assess`.
#[derive(Debug, clap::Args)]
pub struct EvaluationArguments {
    /// Daily exposure, hours (more than 0, at most 24), for A(8) and the exposure VDV.
    #[arg(long, default_value_t = 8.0, allow_negative_numbers = true, value_parser = daily_hours)]
    pub hours: f64,
    /// Leave the first seconds out of the evaluation (a start-up transient).
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "SECONDS",
        allow_negative_numbers = true,
        value_parser = non_negative_seconds
    )]
    pub settle: f64,
    /// Remove the mean of the record's first SECONDS, as a live monitor zeroes the sensor
    /// (`harness monitor`, 1 s by default), rather than the whole record's mean.
    #[arg(long, value_name = "SECONDS", value_parser = positive_seconds)]
    pub mean_of_first: Option<f64>,
}

/// A daily exposure in hours: finite, above 0 and at most 24.
fn daily_hours(text: &str) -> Result<f64, String> {
    let hours: f64 = text
        .parse()
        .map_err(|_| format!("\"{text}\" is not a number of hours"))?;
    if hours.is_finite() && hours > 0.0 && hours <= 24.0 {
        Ok(hours)
    } else {
        Err(format!(
            "{text} h is not a daily exposure: it must lie in (0, 24] hours"
        ))
    }
}

/// A number finite and above zero (a rate, a range).
pub fn positive_number(text: &str) -> Result<f64, String> {
    let value: f64 = text
        .parse()
        .map_err(|_| format!("\"{text}\" is not a number"))?;
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(format!("{text} must be finite and above zero"))
    }
}

/// A duration in seconds: finite and above zero.
pub fn positive_seconds(text: &str) -> Result<f64, String> {
    let seconds: f64 = text
        .parse()
        .map_err(|_| format!("\"{text}\" is not a number of seconds"))?;
    if seconds.is_finite() && seconds > 0.0 {
        Ok(seconds)
    } else {
        Err(format!("{text} s must be finite and above zero"))
    }
}

/// Runs this same command without `--isolate` in a child process: its outputs are the
/// child's; its death by a signal, or its overrunning `timeout` (s), is this run's error,
/// named after `subject` (the FMU or the system).
pub fn rerun_isolated(subject: &std::path::Path, timeout: Option<f64>) -> anyhow::Result<()> {
    let command = harness_core::simulation::sandbox::WorkerCommand {
        program: std::env::current_exe()?,
        arguments: std::env::args_os()
            .skip(1)
            .filter(|argument| argument != "--isolate")
            .collect(),
    };
    // The child enforces the time limit between steps, and its watchdog a call that does
    // not return; this one catches the child itself not ending.
    let limit = timeout.map(|seconds| std::time::Duration::from_secs_f64(seconds + 1.0));
    match harness_core::simulation::sandbox::run_to_end(&command, limit) {
        Ok(0) => Ok(()),
        Ok(code) => std::process::exit(code),
        Err(fault) => anyhow::bail!("{}: {fault}", subject.display()),
    }
}

/// The command that starts a design worker: this executable's hidden `worker` command.
pub fn worker_command() -> anyhow::Result<harness_core::simulation::sandbox::WorkerCommand> {
    Ok(harness_core::simulation::sandbox::WorkerCommand {
        program: std::env::current_exe()?,
        arguments: vec!["worker".into()],
    })
}

/// A duration in seconds: finite and not negative.
fn non_negative_seconds(text: &str) -> Result<f64, String> {
    let seconds: f64 = text
        .parse()
        .map_err(|_| format!("\"{text}\" is not a number of seconds"))?;
    if seconds.is_finite() && seconds >= 0.0 {
        Ok(seconds)
    } else {
        Err(format!("{text} s must be finite and not negative"))
    }
}

impl EvaluationArguments {
    pub fn options(&self) -> harness_core::iso2631::EvaluationOptions {
        harness_core::iso2631::EvaluationOptions {
            settling_s: self.settle,
            mean_of_first_s: self.mean_of_first,
            ..harness_core::iso2631::EvaluationOptions::default()
        }
    }
}
