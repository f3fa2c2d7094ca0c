//! A design optimisation on an FMU: the genetic algorithm over some of its parameters,
//! evaluated in parallel with one FMU instance per worker, then checked by an independent
//! compass search; and the files that record it.

use std::path::Path;

use serde::Serialize;

use crate::fmu::{find_variable, Assignment, Experiment, Fmu, FmuError};
use std::time::Duration;

use super::algorithm::GeneticAlgorithm;
use super::compass::{compass_search, SearchResult};
use super::evaluation::Evaluation;
use super::history::{GenerationRecord, OptimizationResult, StopReason};
use super::objective::{
    check_design_variable, check_design_variables, DesignEvaluator, FailedDesign, FailureLog,
    IsolatedDesignEvaluator, ObjectiveError, ObjectiveKind, ObjectiveSpec, PeakConstraint,
    RatedAxis, WorkerAnswer,
};
use super::options::{GaOptions, StallCriterion};
use super::threaded::with_threaded_evaluator;
use super::variable::{parse_variable, Variable};
use crate::cosim::{self, System};
use crate::plot::PlotError;
use crate::simulation::sandbox::{ChildChannel, Worker, WorkerCommand};

/// What an optimisation is asked to do.
#[derive(Debug, Clone, Serialize, serde::Deserialize)]
pub struct OptimizeSettings {
    /// The design variables and their ranges, NAME=LOW:HIGH each.
    pub variables: Vec<String>,
    pub population: usize,
    pub generations: usize,
    /// Seed of the GA's random numbers.
    pub seed: u64,
    /// Stop after this many generations without improvement.
    pub stall: Option<usize>,
    pub objective: ObjectiveKind,
    /// The acceleration output to minimise (`raw`, `wk`).
    pub output: String,
    /// The outputs rated as seat axes by the `a8` and `av` objectives.
    #[serde(default)]
    pub axes: Vec<RatedAxis>,
    /// Limits on outputs' peak absolute values.
    pub constraints: Vec<PeakConstraint>,
    /// Other parameters set in every run, NAME=VALUE each.
    pub set: Vec<String>,
    /// The cases each design runs in, NAME=VALUE settings each after `set` (road seeds, say):
    /// the objective pools every case's samples, the constraints take the largest peak.
    /// Empty: one run per design.
    #[serde(default)]
    pub cases: Vec<Vec<String>>,
    /// Simulated time per evaluation, s.
    pub stop: f64,
    /// Communication step, s.
    pub step: f64,
    /// Worker threads (0: one per core).
    pub threads: usize,
    /// Skip the compass-search check.
    pub no_check: bool,
    /// The longest wall-clock time one design's run may take, s; a design that takes
    /// longer fails (and is scored infeasible).
    pub time_limit_s: Option<f64>,
    /// Run the FMU in child processes started by this command (one per worker thread), so
    /// that a design crashing, aborting or hanging its FMU fails alone.
    #[serde(skip)]
    pub isolation: Option<WorkerCommand>,
}

/// The first line a design worker reads: which FMU or system, within which limits, for
/// which optimisation.
#[derive(Debug, Clone, Serialize, serde::Deserialize)]
pub struct WorkerSetup {
    pub model: WorkerModel,
    pub limits: crate::fmu::ArchiveLimits,
    pub settings: OptimizeSettings,
}

/// What a design worker simulates.
#[derive(Debug, Clone, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WorkerModel {
    /// One FMU (its absolute path).
    Fmu { path: std::path::PathBuf },
    /// A system (the absolute path of its `.ssp`, folder or `.ssd`) and how its master runs.
    System {
        path: std::path::PathBuf,
        algorithm: cosim::Algorithm,
        order: Option<Vec<usize>>,
    },
}

/// What a design worker has opened.
enum Opened {
    Fmu(Box<Fmu>),
    System(Box<System>, cosim::Algorithm, Option<Vec<usize>>),
}

/// The child's side of isolated evaluation: reads a [`WorkerSetup`] line, answers `ready`
/// (or a [`WorkerAnswer::Failed`] line if the set-up fails), then answers each line of design
/// values (a JSON array) with one [`WorkerAnswer`] line, until its input ends. Every line
/// goes through `channel`, numbered (see [`crate::simulation::sandbox`]).
pub fn serve_designs(mut channel: ChildChannel) -> Result<(), DesignError> {
    let io = |error: std::io::Error| DesignError::Run(format!("the design worker: {error}"));
    let Some(setup) = channel.next_request() else {
        return Ok(());
    };
    let (setup_number, setup) = setup.map_err(io)?;
    let answer = |channel: &mut ChildChannel, number: u64, answer: &WorkerAnswer| {
        channel.answer(number, &serde_json::to_string(answer).unwrap_or_default())
    };
    let failed = |reason: String| WorkerAnswer::Failed {
        reason: shortened_reason(reason),
    };
    let prepared = (|| {
        let setup: WorkerSetup =
            serde_json::from_str(&setup).map_err(|error| format!("a bad set-up line: {error}"))?;
        let opened = match setup.model {
            WorkerModel::Fmu { path } => Opened::Fmu(Box::new(
                crate::fmu::open_with(&path, &setup.limits).map_err(|e| e.to_string())?,
            )),
            WorkerModel::System {
                path,
                algorithm,
                order,
            } => Opened::System(
                Box::new(cosim::load(&path, &setup.limits).map_err(|e| e.to_string())?),
                algorithm,
                order,
            ),
        };
        Ok::<_, String>((opened, setup.settings))
    })();
    let (opened, settings) = match prepared {
        Ok(prepared) => prepared,
        Err(reason) => return answer(&mut channel, setup_number, &failed(reason)).map_err(io),
    };
    let spec_and_variables = match &opened {
        Opened::Fmu(fmu) => settings.spec(fmu),
        Opened::System(system, ..) => settings.system_spec(system),
    }
    .and_then(|spec| Ok((spec, settings.variables()?)));
    let (spec, variables) = match spec_and_variables {
        Ok(prepared) => prepared,
        Err(error) => {
            return answer(&mut channel, setup_number, &failed(error.to_string())).map_err(io)
        }
    };
    let failures = FailureLog::default();
    let evaluator = match &opened {
        Opened::Fmu(fmu) => DesignEvaluator::new(fmu, &spec, &variables),
        Opened::System(system, algorithm, order) => DesignEvaluator::for_system(
            system,
            cosim::Options {
                experiment: spec.experiment,
                algorithm: *algorithm,
                order: order.clone(),
            },
            &spec,
            &variables,
            &settings.set,
        ),
    };
    let mut evaluator = match evaluator {
        Ok(evaluator) => evaluator.tolerating_failures(&failures),
        Err(error) => {
            return answer(&mut channel, setup_number, &failed(error.to_string())).map_err(io)
        }
    };
    channel.answer(setup_number, "ready").map_err(io)?;
    while let Some(request) = channel.next_request() {
        let (number, line) = request.map_err(io)?;
        let reply = match serde_json::from_str::<Vec<f64>>(&line) {
            Err(error) => failed(format!("a bad request {line:?}: {error}")),
            Ok(values) => match evaluator.evaluate(&values) {
                Err(error) => failed(error.to_string()),
                Ok(evaluation) => match failures.lock().ok().and_then(|mut log| log.pop()) {
                    Some(failed_design) => failed(failed_design.reason),
                    None => WorkerAnswer::Measured {
                        objective: Some(evaluation.objective).filter(|x| x.is_finite()),
                        violation: Some(evaluation.violation).filter(|x| x.is_finite()),
                    },
                },
            },
        };
        answer(&mut channel, number, &reply).map_err(io)?;
    }
    Ok(())
}

/// A failure's reason, cut to 16 KiB so that its answer stays far below the protocol's
/// longest line.
fn shortened_reason(reason: String) -> String {
    const MOST: usize = 16 << 10;
    if reason.len() <= MOST {
        return reason;
    }
    let mut end = MOST;
    while !reason.is_char_boundary(end) {
        end -= 1;
    }
    format!("{}… (cut at 16 KiB)", &reason[..end])
}

/// Why an optimisation could not run.
#[derive(Debug, thiserror::Error)]
pub enum DesignError {
    #[error(transparent)]
    Fmu(#[from] FmuError),
    #[error(transparent)]
    Objective(#[from] ObjectiveError),
    #[error("{0}")]
    Settings(String),
    #[error("the optimisation failed: {0}")]
    Run(String),
    #[error("writing {path}: {reason}")]
    Write { path: String, reason: String },
    #[error(transparent)]
    Plot(#[from] PlotError),
}

/// The GA's answer and its check.
#[derive(Debug, Serialize)]
pub struct OptimizeReport {
    pub fmu: String,
    /// Designs whose simulation failed (each scored infeasible), sorted by their values.
    pub failed_designs: Vec<FailedDesign>,
    pub objective: ObjectiveSpec,
    pub threads: usize,
    pub wall_time_s: f64,
    pub evaluations_per_second: f64,
    pub result: OptimizationResult,
    pub check: Option<SearchResult>,
    /// Whether the compass search found no design better than the GA's by more than 0.01 %.
    pub confirmed: Option<bool>,
    /// What the FMU warned of in the best design's run, each once (not run again with
    /// isolation: the FMU is then kept out of this process).
    pub best_design_warnings: Vec<String>,
}

impl OptimizeSettings {
    pub fn variables(&self) -> Result<Vec<Variable>, DesignError> {
        if self.variables.is_empty() {
            return Err(DesignError::Settings(
                "no design variable: give at least one NAME=LOW:HIGH".into(),
            ));
        }
        self.variables
            .iter()
            .map(|text| {
                parse_variable(text).map_err(|error| DesignError::Settings(error.to_string()))
            })
            .collect()
    }

    pub fn options(&self) -> GaOptions {
        GaOptions {
            population_size: self.population,
            generations: self.generations,
            seed: self.seed,
            stall: self.stall.map(|generations| StallCriterion {
                generations,
                tolerance: 0.0,
            }),
            ..GaOptions::default()
        }
    }

    /// The spec for a system: every name is `COMPONENT.NAME`; `set` is applied by the
    /// system's evaluator.
    pub fn system_spec(&self, system: &System) -> Result<ObjectiveSpec, DesignError> {
        let spec = self.checked_spec(Vec::new(), |name| system.endpoint(name).map(|_| ()))?;
        for text in &self.set {
            system
                .setting(text)
                .map_err(|reason| DesignError::Settings(format!("--set {text}: {reason}")))?;
        }
        for text in self.cases.iter().flatten() {
            system
                .setting(text)
                .map_err(|reason| DesignError::Settings(format!("a case's {text}: {reason}")))?;
        }
        Ok(spec)
    }

    pub fn spec(&self, fmu: &Fmu) -> Result<ObjectiveSpec, DesignError> {
        let fixed = Assignment::parse_all(&fmu.info, &self.set)?;
        for case in &self.cases {
            Assignment::parse_all(&fmu.info, case)?;
        }
        self.checked_spec(fixed, |name| {
            find_variable(&fmu.info, name)
                .map(|_| ())
                .map_err(|error| error.to_string())
        })
    }

    /// The spec with `fixed`, once `exists` has found every output it names (the one to
    /// minimise, the constraints', the rated axes').
    fn checked_spec(
        &self,
        fixed: Vec<Assignment>,
        exists: impl Fn(&str) -> Result<(), String>,
    ) -> Result<ObjectiveSpec, DesignError> {
        let named = std::iter::once((self.output.as_str(), "the output to minimise"))
            .chain(
                self.constraints
                    .iter()
                    .map(|constraint| (constraint.output.as_str(), "a constraint")),
            )
            .chain(
                self.axes
                    .iter()
                    .map(|rated| (rated.output.as_str(), "a rated axis")),
            );
        for (name, what) in named {
            exists(name).map_err(|reason| DesignError::Settings(format!("{what}: {reason}")))?;
        }
        Ok(ObjectiveSpec {
            output: self.output.clone(),
            kind: self.objective,
            axes: self.axes.clone(),
            experiment: Experiment::new(0.0, self.stop, self.step)?,
            fixed,
            cases: self.cases.clone(),
            constraints: self.constraints.clone(),
            time_limit_s: self.time_limit_s,
        })
    }
}

/// An isolated design's answer may come this long after its run's time limit, s.
const ANSWER_GRACE_S: f64 = 1.0;

/// The wait for an isolated design's answer when no time limit is set, s.
const ISOLATED_DEFAULT_LIMIT_S: f64 = 600.0;

/// How long to wait for an isolated design's answer: its run may take its time limit, and
/// the answer then still has to come.
fn isolated_answer_limit(settings: &OptimizeSettings) -> Duration {
    Duration::from_secs_f64(
        settings.time_limit_s.unwrap_or(ISOLATED_DEFAULT_LIMIT_S) + ANSWER_GRACE_S,
    )
}

/// `path` made absolute (a worker may start elsewhere), or as it is.
fn absolute(path: &Path) -> std::path::PathBuf {
    std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf())
}

/// The set-up line of this optimisation's design workers.
fn worker_setup(
    model: WorkerModel,
    limits: crate::fmu::ArchiveLimits,
    settings: &OptimizeSettings,
) -> Result<String, DesignError> {
    let setup = WorkerSetup {
        model,
        limits,
        settings: settings.clone(),
    };
    serde_json::to_string(&setup).map_err(|error| DesignError::Run(error.to_string()))
}

/// What is optimised: one FMU, or a system of FMUs run by a co-simulation master.
#[derive(Clone, Copy)]
pub enum Target<'a> {
    Fmu(&'a Fmu),
    System {
        system: &'a System,
        options: &'a cosim::Options,
    },
}

impl<'a> Target<'a> {
    /// The FMU's or the system's file, for the report.
    fn path(&self) -> String {
        match self {
            Target::Fmu(fmu) => fmu.path.display().to_string(),
            Target::System { system, .. } => system.package.path.display().to_string(),
        }
    }

    /// The objective of `settings`, its design variables checked against the model.
    fn spec(&self, settings: &OptimizeSettings) -> Result<ObjectiveSpec, DesignError> {
        let variables = settings.variables()?;
        match self {
            Target::Fmu(fmu) => {
                check_design_variables(fmu, &variables)?;
                settings.spec(fmu)
            }
            Target::System { system, .. } => {
                for variable in &variables {
                    let info = system.variable_info(variable.name()).map_err(|reason| {
                        DesignError::Settings(format!("a design variable: {reason}"))
                    })?;
                    check_design_variable(info, variable)?;
                }
                settings.system_spec(system)
            }
        }
    }

    /// An evaluator of designs in this process.
    fn evaluator<'s>(
        &self,
        spec: &'s ObjectiveSpec,
        variables: &[Variable],
        settings: &OptimizeSettings,
    ) -> Result<DesignEvaluator<'s>, ObjectiveError>
    where
        'a: 's,
    {
        match *self {
            Target::Fmu(fmu) => DesignEvaluator::new(fmu, spec, variables),
            Target::System { system, options } => DesignEvaluator::for_system(
                system,
                cosim::Options {
                    experiment: spec.experiment,
                    ..options.clone()
                },
                spec,
                variables,
                &settings.set,
            ),
        }
    }

    /// The set-up line of the design workers in child processes.
    fn worker_setup(&self, settings: &OptimizeSettings) -> Result<String, DesignError> {
        match self {
            Target::Fmu(fmu) => worker_setup(
                WorkerModel::Fmu {
                    path: absolute(&fmu.path),
                },
                fmu.limits,
                settings,
            ),
            Target::System { system, options } => worker_setup(
                WorkerModel::System {
                    path: absolute(&system.package.path),
                    algorithm: options.algorithm,
                    order: options.order.clone(),
                },
                system
                    .components
                    .first()
                    .map_or_else(Default::default, |component| component.fmu.limits),
                settings,
            ),
        }
    }
}

/// The GA over `settings`' variables of `fmu`, checked by a compass search; `progress` is
/// called after each generation.
pub fn optimize(
    fmu: &Fmu,
    settings: &OptimizeSettings,
    progress: impl FnMut(&GenerationRecord),
) -> Result<OptimizeReport, DesignError> {
    optimize_target(Target::Fmu(fmu), settings, progress)
}

/// The GA over a system's parameters: every name is `COMPONENT.NAME`, and `settings.set`
/// holds further `COMPONENT.NAME=VALUE`s; with isolation each worker child runs the whole
/// system.
pub fn optimize_system(
    system: &System,
    options: &cosim::Options,
    settings: &OptimizeSettings,
    progress: impl FnMut(&GenerationRecord),
) -> Result<OptimizeReport, DesignError> {
    optimize_target(Target::System { system, options }, settings, progress)
}

/// Runs the GA (and its check) on `target` as configured.
fn optimize_target(
    target: Target,
    settings: &OptimizeSettings,
    mut progress: impl FnMut(&GenerationRecord),
) -> Result<OptimizeReport, DesignError> {
    let variables = settings.variables()?;
    let spec = target.spec(settings)?;
    // Refused before any design is run.
    let setup = match settings.isolation {
        Some(_) => Some(target.worker_setup(settings)?),
        None => None,
    };
    let new_evaluator = || target.evaluator(&spec, &variables, settings);
    let path = target.path();
    let genetic_algorithm = GeneticAlgorithm::new(variables.clone(), settings.options())
        .map_err(|error| DesignError::Settings(error.to_string()))?;
    // One FMU instance per thread: more threads than cores only cost memory.
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    let threads = if settings.threads == 0 {
        cores
    } else {
        settings.threads.min(cores)
    };
    let started = std::time::Instant::now();
    let failure_log = FailureLog::default();
    // With isolation, every evaluator (the GA's workers and the check) is a child process
    // started with the same set-up line.
    let isolation = match (&settings.isolation, setup) {
        (Some(command), Some(setup)) => Some((command, setup, isolated_answer_limit(settings))),
        _ => None,
    };
    let isolated_evaluator = |(command, setup, limit): &(&WorkerCommand, String, Duration)| {
        let worker = Worker::new((*command).clone(), setup.clone());
        IsolatedDesignEvaluator::new(worker, *limit, &failure_log)
    };
    let result = match &isolation {
        None => with_threaded_evaluator(
            threads,
            |_worker| new_evaluator().map(|evaluator| evaluator.tolerating_failures(&failure_log)),
            |evaluator, values| evaluator.evaluate(values),
            |evaluator| genetic_algorithm.run_with_progress(evaluator, &mut progress),
        ),
        Some(isolation) => with_threaded_evaluator(
            threads,
            |_worker| Ok::<_, ObjectiveError>(isolated_evaluator(isolation)),
            |evaluator, values| evaluator.evaluate(values),
            |evaluator| genetic_algorithm.run_with_progress(evaluator, &mut progress),
        ),
    }
    .map_err(|error| DesignError::Run(error.to_string()))?
    .map_err(|error| DesignError::Run(error.to_string()))?;
    let wall_time_s = started.elapsed().as_secs_f64();
    let search = |evaluate: &mut dyn FnMut(&[f64]) -> Result<Evaluation, ObjectiveError>| {
        compass_search(&variables, &result.best_values, 0.05, 1e-4, 2000, evaluate)
    };
    let check = match (&isolation, settings.no_check) {
        (_, true) => None,
        (None, false) => {
            let mut evaluator = new_evaluator()?.tolerating_failures(&failure_log);
            Some(search(&mut |values| evaluator.evaluate(values))?)
        }
        (Some(isolation), false) => {
            let mut evaluator = isolated_evaluator(isolation);
            Some(search(&mut |values| evaluator.evaluate(values))?)
        }
    };
    let confirmed = check.as_ref().map(|check| {
        check.best_violation >= result.best_violation
            && check.best_objective >= result.best_objective * (1.0 - 1e-4)
    });
    let best_design_warnings = match &isolation {
        Some(_) => Vec::new(),
        None => {
            let mut evaluator = new_evaluator()?;
            match evaluator.measure(&result.best_values) {
                Ok(_) => evaluator.take_warnings(),
                Err(_) => Vec::new(),
            }
        }
    };
    let mut failed_designs = failure_log.into_inner().unwrap_or_default();
    // Workers finish in any order: sort, so the report is the same on every run.
    failed_designs.sort_by(|a, b| {
        a.values
            .iter()
            .zip(&b.values)
            .map(|(x, y)| x.total_cmp(y))
            .find(|order| order.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    failed_designs.dedup();
    Ok(OptimizeReport {
        fmu: path,
        failed_designs,
        objective: spec,
        threads,
        wall_time_s,
        evaluations_per_second: result.evaluations as f64 / wall_time_s,
        result,
        check,
        confirmed,
        best_design_warnings,
    })
}

/// Why the GA stopped, in words.
fn stop_text(result: &OptimizationResult) -> String {
    match result.stop_reason {
        StopReason::GenerationLimit if result.generations == 1 => "its 1 generation run".into(),
        StopReason::GenerationLimit => format!("all {} generations run", result.generations),
        StopReason::Stalled => format!(
            "stopped after {} of {} generations: the best had not improved for {}",
            result.generations,
            result.options.generations,
            result
                .options
                .stall
                .as_ref()
                .map_or(0, |stall| stall.generations)
        ),
    }
}

/// The design's variables as `m2 = 40.000000, k2 = 8000.000000`.
fn design_text(result: &OptimizationResult, values: &[f64]) -> String {
    result
        .variables
        .iter()
        .zip(values)
        .map(|(variable, value)| {
            format!(
                "{} = {}",
                variable.name(),
                crate::number_format::significant(*value, 7)
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The compass search's gain over the GA below which the GA is said to have converged: a
/// polish of 0.1 % is within what the GA's last generations move.
pub const CONVERGED_WITHIN: f64 = 1e-3;

/// Why no design met the constraints: each constraint and, for one, the peak the best
/// design reached.
pub fn infeasible_text(report: &OptimizeReport) -> Option<String> {
    let result = &report.result;
    if result.feasible || report.objective.constraints.is_empty() {
        return None;
    }
    let constraints = report
        .objective
        .constraints
        .iter()
        .map(|constraint| format!("{} <= {}", constraint.output, constraint.limit))
        .collect::<Vec<_>>()
        .join(", ");
    let reached = match report.objective.constraints.as_slice() {
        [only] if result.best_violation.is_finite() => format!(
            "the best design's peak {} reaches {}, {} above its limit",
            only.output,
            crate::number_format::significant(only.limit + result.best_violation, 4),
            crate::number_format::significant(result.best_violation, 3)
        ),
        _ => format!(
            "the best design exceeds them by {} in all",
            crate::number_format::significant(result.best_violation, 3)
        ),
    };
    Some(format!(
        "no design met the constraint{} {constraints}: {reached}; the design above is the \
         least infeasible, not a solution",
        if report.objective.constraints.len() == 1 {
            ""
        } else {
            "s"
        }
    ))
}

pub fn describe(report: &OptimizeReport) -> String {
    let result = &report.result;
    let mut text = format!(
        "Genetic algorithm: population {}, {}, {} evaluations on {} thread{} in {:.2} s ({:.0} evaluations/s)\n",
        result.options.population_size,
        stop_text(result),
        result.evaluations,
        report.threads,
        if report.threads == 1 { "" } else { "s" },
        report.wall_time_s,
        report.evaluations_per_second
    );
    for warning in &report.best_design_warnings {
        text.push_str(&format!(
            "The best design's run: the FMU warns: {warning}\n"
        ));
    }
    if let Some(first) = report.failed_designs.first() {
        text.push_str(&format!(
            "{} designs failed to simulate and were scored infeasible; the first, {:?}: {}\n",
            report.failed_designs.len(),
            first.values,
            first.reason
        ));
    }
    let axes = || {
        report
            .objective
            .axes
            .iter()
            .map(|rated| format!("{} ({})", rated.output, rated.axis))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let objective = match report.objective.kind {
        ObjectiveKind::Raw => format!("unweighted r.m.s. of {}", report.objective.output),
        ObjectiveKind::Wk => format!("Wk-weighted r.m.s. of {}", report.objective.output),
        ObjectiveKind::A8 => format!("A(8), the largest k·a_w, of {}", axes()),
        ObjectiveKind::Av => format!("vibration total value a_v of {}", axes()),
    };
    text.push_str(&format!(
        "Objective: {objective} over {} s\n",
        report.objective.experiment.stop_time
    ));
    for (variable, value) in result.variables.iter().zip(&result.best_values) {
        text.push_str(&format!(
            "  {:<8} = {:>14.6}   (range {} to {})\n",
            variable.name(),
            value,
            variable.lower(),
            variable.upper()
        ));
    }
    // The raw r.m.s. is in the output's own unit; the ratings are in m/s².
    let unit = match report.objective.kind {
        ObjectiveKind::Raw => "",
        _ => " m/s2",
    };
    text.push_str(&format!(
        "  objective = {}{unit}",
        crate::number_format::significant(result.best_objective, 7)
    ));
    if !report.objective.constraints.is_empty() {
        if result.feasible {
            text.push_str(", every constraint met");
        } else {
            text.push_str(", infeasible");
        }
    }
    text.push('\n');
    if let Some(reason) = infeasible_text(report) {
        text.push_str(&format!("No feasible design: {reason}\n"));
    }
    if let Some(check) = &report.check {
        let bounds = if check.at_bounds.is_empty() {
            String::new()
        } else {
            format!(", on the bounds of {}", check.at_bounds.join(", "))
        };
        let gain = 1.0 - check.best_objective / result.best_objective;
        let verdict = if report.confirmed == Some(true) {
            "the GA's answer is confirmed: no design near it is better by more than 0.01 %"
                .to_string()
        } else if check.best_violation < result.best_violation {
            format!(
                "it found a design closer to meeting the constraints: {}",
                design_text(result, &check.best)
            )
        } else {
            format!(
                "it found a better design, {} ({} % lower{})",
                design_text(result, &check.best),
                crate::number_format::significant(100.0 * gain, 2),
                if gain < CONVERGED_WITHIN {
                    ": a polish, within what the GA's last generations move"
                } else {
                    ": the GA had not converged; use the compass search's design"
                }
            )
        };
        text.push_str(&format!(
            "Check by compass search from the GA's best ({} evaluations): objective {}{unit}{bounds}; {verdict}\n",
            check.evaluations,
            crate::number_format::significant(check.best_objective, 7),
        ));
    }
    text
}

/// result.json, history.csv and convergence.{png,svg}, each written atomically.
pub fn write_outputs(report: &OptimizeReport, out: &Path) -> Result<(), DesignError> {
    let write_error = |path: &Path, reason: String| DesignError::Write {
        path: path.display().to_string(),
        reason,
    };
    let staged = |error: crate::atomic_files::FileSetError| DesignError::Write {
        path: error.path.display().to_string(),
        reason: error.source.to_string(),
    };
    std::fs::create_dir_all(out).map_err(|error| write_error(out, error.to_string()))?;
    // All four files are written before any replaces the previous run's.
    let mut files = crate::atomic_files::FileSet::new();
    let json = serde_json::to_string_pretty(report)
        .map_err(|error| write_error(&out.join("result.json"), error.to_string()))?;
    files
        .add(&out.join("result.json"), json.as_bytes())
        .map_err(staged)?;
    let history = history_csv(report)
        .map_err(|error| write_error(&out.join("history.csv"), error.to_string()))?;
    files
        .add(&out.join("history.csv"), &history)
        .map_err(staged)?;
    // A generation whose designs all failed has no finite objective: it is left out.
    let finite_series = |label: &str, value: fn(&GenerationRecord) -> f64| {
        let (x, y) = report
            .result
            .history
            .iter()
            .filter(|record| value(record).is_finite())
            .map(|record| (record.generation as f64, value(record)))
            .unzip();
        crate::plot::Series::new(label, x, y)
    };
    let figure = crate::plot::Figure {
        charts: vec![crate::plot::Chart {
            title: "GA convergence".into(),
            x_label: "generation".into(),
            y_label: "objective (m/s²)".into(),
            series: vec![
                finite_series("best", |record| record.best_objective),
                finite_series("population mean", |record| record.mean_objective),
            ],
            log_y: true,
            ..crate::plot::Chart::default()
        }],
        width: 900,
        height: 500,
    };
    crate::plot::stage(&figure, &out.join("convergence"), &mut files)?;
    files.commit().map_err(staged)?;
    Ok(())
}

/// The per-generation history as CSV (numbers in their shortest round-trip form).
fn history_csv(report: &OptimizeReport) -> Result<Vec<u8>, csv::Error> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    let mut header: Vec<String> = [
        "generation",
        "evaluations",
        "best_objective",
        "best_violation",
        "mean_objective",
        "worst_objective",
        "feasible",
    ]
    .map(str::to_string)
    .to_vec();
    header.extend(report.result.variables.iter().map(|variable| {
        crate::spreadsheet_text::spreadsheet_safe(&format!("best_{}", variable.name())).into_owned()
    }));
    writer.write_record(&header)?;
    for record in &report.result.history {
        let mut row = vec![
            record.generation.to_string(),
            record.evaluations.to_string(),
            format!("{:?}", record.best_objective),
            format!("{:?}", record.best_violation),
            format!("{:?}", record.mean_objective),
            format!("{:?}", record.worst_objective),
            record.feasible.to_string(),
        ];
        row.extend(record.best_values.iter().map(|value| format!("{value:?}")));
        writer.write_record(&row)?;
    }
    writer
        .into_inner()
        .map_err(|error| error.into_error().into())
}
