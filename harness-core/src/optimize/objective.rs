//! An FMU output as an optimisation objective: simulate the FMU with a candidate's
//! parameters and measure the vibration of one acceleration output, optionally under peak
//! constraints on other outputs.

use serde::Serialize;

use super::evaluation::Evaluation;
use super::variable::Variable;
use crate::cosim::{self, System};
use crate::fmu::{
    find_variable, Assignment, Experiment, Fmu, FmuError, Session, ValueType, VariableInfo,
};
use crate::iso2631::{Axis, Iso2631Error, Weighting, WeightingFilter};
use crate::simulation::{Setting, Simulation, SimulationError, SystemSimulation, Target};

/// What is minimised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ObjectiveKind {
    /// The unweighted r.m.s. of the output over every recorded sample, in its unit.
    Raw,
    /// ISO 2631-1 Wk-weighted r.m.s. acceleration a_w (the vertical seat axis).
    Wk,
    /// A(8) for 8 h a day over the rated axes: the largest k·a_w (Wd and k = 1.4 for x and y,
    /// Wk and k = 1 for z), which sets the daily exposure of Directive 2002/44/EC.
    A8,
    /// The vibration total value a_v = √(Σ (k·a_w)²) over the rated axes, health factors.
    Av,
}

impl ObjectiveKind {
    /// Whether the objective is an ISO 2631-1 rating (a weighted acceleration), rather than
    /// the plain r.m.s. of an output in its own unit.
    pub fn is_rating(self) -> bool {
        !matches!(self, ObjectiveKind::Raw)
    }

    /// Whether the objective rates several axes (the spec's `axes`) rather than one output.
    pub fn is_multi_axis(self) -> bool {
        matches!(self, ObjectiveKind::A8 | ObjectiveKind::Av)
    }
}

/// An output rated as one seat axis by the multi-axis objectives.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, serde::Deserialize)]
pub struct RatedAxis {
    pub output: String,
    pub axis: Axis,
}

/// A limit on the peak absolute value of a recorded output (a suspension's travel, say).
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct PeakConstraint {
    pub output: String,
    pub limit: f64,
}

impl std::str::FromStr for ObjectiveKind {
    type Err = String;

    /// `raw`, `wk`, `a8` or `av`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        match text.to_ascii_lowercase().as_str() {
            "raw" => Ok(ObjectiveKind::Raw),
            "wk" => Ok(ObjectiveKind::Wk),
            "a8" => Ok(ObjectiveKind::A8),
            "av" => Ok(ObjectiveKind::Av),
            _ => Err(format!("\"{text}\" is not an objective: raw, wk, a8 or av")),
        }
    }
}

impl std::str::FromStr for PeakConstraint {
    type Err = String;

    /// `NAME<=LIMIT` or `NAME=LIMIT`.
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let (name, limit) = text
            .split_once("<=")
            .or_else(|| text.split_once('='))
            .ok_or_else(|| format!("\"{text}\" is not of the form NAME<=LIMIT"))?;
        let limit: f64 = limit
            .trim()
            .parse()
            .map_err(|_| format!("\"{}\" in \"{text}\" is not a number", limit.trim()))?;
        if !(limit.is_finite() && limit >= 0.0) {
            return Err(format!(
                "the limit in \"{text}\" must be a finite value of zero or more"
            ));
        }
        Ok(PeakConstraint {
            output: name.trim().to_string(),
            limit,
        })
    }
}

/// Everything that defines the objective, shared by all workers.
#[derive(Debug, Clone, Serialize)]
pub struct ObjectiveSpec {
    pub output: String,
    pub kind: ObjectiveKind,
    /// The axes of [`ObjectiveKind::A8`] and [`ObjectiveKind::Av`] (unused otherwise).
    pub axes: Vec<RatedAxis>,
    pub experiment: Experiment,
    /// Values set in every run besides the design variables (`--set`).
    #[serde(skip)]
    pub fixed: Vec<Assignment>,
    /// The cases each design is run in, `NAME=VALUE` settings each (after the fixed values;
    /// a road seed, say): the objective is measured over all their samples together, the
    /// constraints on the largest peak of any. Empty: one run with the fixed values.
    pub cases: Vec<Vec<String>>,
    pub constraints: Vec<PeakConstraint>,
    /// The longest wall-clock time one design's run may take, s.
    pub time_limit_s: Option<f64>,
}

/// Errors of objective set-up and evaluation.
#[derive(Debug, thiserror::Error)]
pub enum ObjectiveError {
    #[error(transparent)]
    Fmu(#[from] FmuError),
    #[error(transparent)]
    Iso2631(#[from] Iso2631Error),
    #[error(transparent)]
    Simulation(#[from] SimulationError),
    #[error("design variable {name}: {reason}")]
    Variable { name: String, reason: String },
}

/// The measures of one design.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DesignMeasures {
    pub objective: f64,
    /// Sum of the constraint excesses (0 when every peak is within its limit).
    pub violation: f64,
}

/// Checks that each design variable is a settable Real of the FMU whose declared bounds
/// contain the search range.
pub fn check_design_variables(fmu: &Fmu, variables: &[Variable]) -> Result<(), ObjectiveError> {
    for variable in variables {
        check_design_variable(find_variable(&fmu.info, variable.name())?, variable)?;
    }
    Ok(())
}

/// Checks that `info`, the variable of `variable`, is a settable Real whose declared bounds
/// contain the search range.
pub fn check_design_variable(
    info: &VariableInfo,
    variable: &Variable,
) -> Result<(), ObjectiveError> {
    let reason = if info.value_type != ValueType::Real {
        Some(format!("it is {:?}, not Real", info.value_type))
    } else if !info.is_settable() {
        Some(format!("it is an {} and cannot be set", info.causality))
    } else if info.min.is_some_and(|min| variable.lower() < min) {
        Some(format!(
            "the range starts below the declared minimum {}",
            info.min.unwrap_or_default()
        ))
    } else if info.max.is_some_and(|max| variable.upper() > max) {
        Some(format!(
            "the range ends above the declared maximum {}",
            info.max.unwrap_or_default()
        ))
    } else {
        None
    };
    match reason {
        Some(reason) => Err(ObjectiveError::Variable {
            name: variable.name().to_string(),
            reason,
        }),
        None => Ok(()),
    }
}

/// A design whose simulation failed: the GA scores it infeasible and goes on.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FailedDesign {
    /// The design's values, in the order of the design variables.
    pub values: Vec<f64>,
    /// What went wrong (the FMU's message, or the non-finite result).
    pub reason: String,
}

/// Where the evaluators of one run collect their failed designs.
pub type FailureLog = std::sync::Mutex<Vec<FailedDesign>>;

/// One worker's evaluator: a simulation (one FMU, or a system of FMUs) reused for every
/// design through `fmi2Reset`.
pub struct DesignEvaluator<'a> {
    simulation: Box<dyn Simulation + 'a>,
    /// Each design variable's target, in the order of a design's values.
    design: Vec<Target>,
    /// The spec's other values, then a case's, then the design's (reused from run to run).
    settings: Vec<Setting>,
    fixed: usize,
    /// Each case's settings (one empty case when the spec has none).
    cases: Vec<Vec<Setting>>,
    warnings: Vec<String>,
    spec: &'a ObjectiveSpec,
    filter: Option<WeightingFilter>,
    axis_filters: Vec<(WeightingFilter, f64)>,
    peaks: Vec<f64>,
    constraint_columns: Vec<usize>,
    failures: Option<&'a FailureLog>,
}

/// The outputs a spec records (the objective's, then the constraints'), and where each
/// constraint's output is among them.
fn recorded_outputs(spec: &ObjectiveSpec) -> Result<(Vec<String>, Vec<usize>), ObjectiveError> {
    let mut recorded = if spec.kind.is_multi_axis() {
        if spec.axes.is_empty() {
            return Err(ObjectiveError::Variable {
                name: "objective".into(),
                reason: "a8 and av need the outputs to rate and their axes".into(),
            });
        }
        spec.axes.iter().map(|rated| rated.output.clone()).collect()
    } else {
        vec![spec.output.clone()]
    };
    for constraint in &spec.constraints {
        if !recorded.contains(&constraint.output) {
            recorded.push(constraint.output.clone());
        }
    }
    let constraint_columns = spec
        .constraints
        .iter()
        .map(|constraint| {
            recorded
                .iter()
                .position(|name| *name == constraint.output)
                .unwrap_or(0)
        })
        .collect();
    Ok((recorded, constraint_columns))
}

impl<'a> DesignEvaluator<'a> {
    /// An evaluator of designs of `fmu`.
    pub fn new(
        fmu: &'a Fmu,
        spec: &'a ObjectiveSpec,
        variables: &[Variable],
    ) -> Result<Self, ObjectiveError> {
        let (recorded, constraint_columns) = recorded_outputs(spec)?;
        let session = Session::new(fmu, &recorded)?;
        let fixed = spec
            .fixed
            .iter()
            .map(|assignment| Setting {
                component: 0,
                assignment: assignment.clone(),
            })
            .collect();
        Self::with_simulation(
            Box::new(session),
            fixed,
            spec,
            variables,
            constraint_columns,
        )
    }

    /// An evaluator of designs of a system of FMUs, run by `options`: every name (the
    /// outputs, the variables, the spec's other values) is `COMPONENT.NAME`.
    pub fn for_system(
        system: &'a System,
        options: cosim::Options,
        spec: &'a ObjectiveSpec,
        variables: &[Variable],
        settings: &[String],
    ) -> Result<Self, ObjectiveError> {
        let (recorded, constraint_columns) = recorded_outputs(spec)?;
        let simulation = SystemSimulation::new(system, options, &recorded)?;
        let fixed = settings
            .iter()
            .map(|text| simulation.parse_setting(text))
            .collect::<Result<Vec<_>, _>>()?;
        Self::with_simulation(
            Box::new(simulation),
            fixed,
            spec,
            variables,
            constraint_columns,
        )
    }

    fn with_simulation(
        mut simulation: Box<dyn Simulation + 'a>,
        fixed: Vec<Setting>,
        spec: &'a ObjectiveSpec,
        variables: &[Variable],
        constraint_columns: Vec<usize>,
    ) -> Result<Self, ObjectiveError> {
        simulation.set_time_limit(spec.time_limit_s.map(std::time::Duration::from_secs_f64));
        let design = variables
            .iter()
            .map(|variable| simulation.target(variable.name()))
            .collect::<Result<Vec<_>, _>>()?;
        let recorded_count = simulation.recorded_names().len();
        let mut cases = spec
            .cases
            .iter()
            .map(|case| {
                case.iter()
                    .map(|text| simulation.parse_setting(text))
                    .collect::<Result<Vec<_>, _>>()
            })
            .collect::<Result<Vec<_>, _>>()?;
        if cases.is_empty() {
            cases.push(Vec::new());
        }
        let rate = 1.0 / spec.experiment.step_size;
        let filter = match spec.kind {
            ObjectiveKind::Wk => Some(WeightingFilter::new(Weighting::Wk, rate)?),
            _ => None,
        };
        let axis_filters = if spec.kind.is_multi_axis() {
            spec.axes
                .iter()
                .map(|rated| {
                    Ok((
                        WeightingFilter::new(rated.axis.seated_weighting(), rate)?,
                        rated.axis.health_factor(),
                    ))
                })
                .collect::<Result<Vec<_>, Iso2631Error>>()?
        } else {
            Vec::new()
        };
        Ok(DesignEvaluator {
            simulation,
            design,
            fixed: fixed.len(),
            settings: fixed,
            cases,
            warnings: Vec::new(),
            spec,
            filter,
            axis_filters,
            peaks: vec![0.0; recorded_count],
            constraint_columns,
            failures: None,
        })
    }

    /// Failed simulations become infeasible designs, noted in `log`, instead of errors.
    pub fn tolerating_failures(mut self, log: &'a FailureLog) -> Self {
        self.failures = Some(log);
        self
    }

    /// What the FMUs warned of in the last run, each once.
    pub fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    /// Simulates the design `values` in each case and measures its objective (over every
    /// case's samples together) and constraint violation (on the largest peak of any case).
    pub fn measure(&mut self, values: &[f64]) -> Result<DesignMeasures, ObjectiveError> {
        let mut axis_squares = vec![0.0; self.axis_filters.len()];
        let mut squares = 0.0;
        let mut samples = 0usize;
        self.peaks.iter_mut().for_each(|peak| *peak = 0.0);
        let mut warnings = Vec::new();
        for case in 0..self.cases.len() {
            // Each run starts at rest, and so do its weighting filters.
            let mut weighting = self.filter.as_ref().map(WeightingFilter::stream);
            let mut axis_streams: Vec<_> = self
                .axis_filters
                .iter()
                .map(|(filter, _)| filter.stream())
                .collect();
            let peaks = &mut self.peaks;
            let mut consume = |values: &[f64]| {
                if axis_streams.is_empty() {
                    let value = match weighting.as_mut() {
                        None => values[0],
                        Some(stream) => stream.process(values[0]),
                    };
                    squares += value * value;
                } else {
                    for ((stream, sum), value) in
                        axis_streams.iter_mut().zip(&mut axis_squares).zip(values)
                    {
                        let weighted = stream.process(*value);
                        *sum += weighted * weighted;
                    }
                }
                samples += 1;
                for (peak, value) in peaks.iter_mut().zip(values) {
                    *peak = peak.max(value.abs());
                }
            };
            self.settings.truncate(self.fixed);
            self.settings.extend(self.cases[case].iter().cloned());
            self.settings.extend(
                self.design
                    .iter()
                    .zip(values)
                    .map(|(target, &value)| target.real(value)),
            );
            let outcome =
                self.simulation
                    .run(&self.settings, &self.spec.experiment, &mut |_, values| {
                        consume(values);
                        Ok(())
                    })?;
            for warning in outcome.warnings {
                if !warnings.contains(&warning) {
                    warnings.push(warning);
                }
            }
        }
        self.warnings = warnings;
        let count = samples.max(1) as f64;
        let factored: Vec<f64> = axis_squares
            .iter()
            .zip(&self.axis_filters)
            .map(|(sum, (_, factor))| factor * (sum / count).sqrt())
            .collect();
        let objective = match self.spec.kind {
            _ if samples == 0 => 0.0,
            ObjectiveKind::A8 => factored
                .iter()
                .fold(0.0, |most: f64, &value| most.max(value)),
            ObjectiveKind::Av => factored
                .iter()
                .map(|value| value * value)
                .sum::<f64>()
                .sqrt(),
            ObjectiveKind::Raw | ObjectiveKind::Wk => (squares / samples as f64).sqrt(),
        };
        let violation = self
            .spec
            .constraints
            .iter()
            .zip(&self.constraint_columns)
            .map(|(constraint, &column)| (self.peaks[column] - constraint.limit).max(0.0))
            .sum();
        Ok(DesignMeasures {
            objective,
            violation,
        })
    }

    /// [`DesignEvaluator::measure`] as the GA's evaluation. With
    /// [`DesignEvaluator::tolerating_failures`], a failed simulation is an infeasible
    /// design (objective and violation +∞) rather than an error.
    pub fn evaluate(&mut self, values: &[f64]) -> Result<Evaluation, ObjectiveError> {
        let Some(log) = self.failures else {
            let measures = self.measure(values)?;
            return Ok(Evaluation::new(measures.objective, measures.violation));
        };
        let reason = match self.measure(values) {
            Ok(measures) if measures.objective.is_finite() && !measures.violation.is_nan() => {
                return Ok(Evaluation::new(measures.objective, measures.violation))
            }
            Ok(measures) => format!("the objective is {}", measures.objective),
            Err(ObjectiveError::Simulation(error)) if error.is_run_failure() => error.to_string(),
            Err(error) => return Err(error),
        };
        if let Ok(mut failures) = log.lock() {
            failures.push(FailedDesign {
                values: values.to_vec(),
                reason,
            });
        }
        self.simulation.recover()?;
        Ok(Evaluation::new(f64::INFINITY, f64::INFINITY))
    }
}

/// The answer of a design worker (see [`crate::optimize::design::serve_designs`]) to one design.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WorkerAnswer {
    /// The design was simulated: its measures (`None` stands for a non-finite value).
    Measured {
        objective: Option<f64>,
        violation: Option<f64>,
    },
    /// The design's simulation failed.
    Failed { reason: String },
}

/// A design evaluator whose FMU runs in a child process ([`crate::simulation::sandbox::Worker`]): a
/// crash, an abort or a hang of the FMU fails that design only.
pub struct IsolatedDesignEvaluator<'a> {
    worker: crate::simulation::sandbox::Worker,
    limit: std::time::Duration,
    failures: &'a FailureLog,
}

impl<'a> IsolatedDesignEvaluator<'a> {
    /// `worker` answers designs (its set-up already given); each answer is awaited at most
    /// `limit`.
    pub fn new(
        worker: crate::simulation::sandbox::Worker,
        limit: std::time::Duration,
        failures: &'a FailureLog,
    ) -> Self {
        IsolatedDesignEvaluator {
            worker,
            limit,
            failures,
        }
    }

    /// The design's evaluation; a failed design is infeasible (objective and violation +∞)
    /// and noted in the failure log.
    pub fn evaluate(&mut self, values: &[f64]) -> Result<Evaluation, ObjectiveError> {
        let request = serde_json::to_string(values).unwrap_or_default();
        let reason = match self.worker.request(&request, self.limit) {
            Ok(line) => match serde_json::from_str::<WorkerAnswer>(&line) {
                Ok(WorkerAnswer::Measured {
                    objective,
                    violation,
                }) => {
                    let objective = objective.unwrap_or(f64::INFINITY);
                    let violation = violation.unwrap_or(f64::INFINITY);
                    if objective.is_finite() {
                        return Ok(Evaluation::new(objective, violation));
                    }
                    format!("the objective is {objective}")
                }
                Ok(WorkerAnswer::Failed { reason }) => reason,
                Err(error) => format!("the FMU's process answered {line:?}: {error}"),
            },
            Err(fault) => fault.to_string(),
        };
        if let Ok(mut failures) = self.failures.lock() {
            failures.push(FailedDesign {
                values: values.to_vec(),
                reason,
            });
        }
        Ok(Evaluation::new(f64::INFINITY, f64::INFINITY))
    }
}
