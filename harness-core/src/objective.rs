//! An FMU output as an optimisation objective: simulate the FMU with a candidate's
//! parameters and measure the vibration of one acceleration output, optionally under peak
//! constraints on other outputs.

use serde::Serialize;

use crate::cosim::{self, Endpoint, Master, System};
use crate::fmu::{
    find_variable, Assignment, Experiment, Fmu, FmuError, Session, Value, ValueType, VariableInfo,
};
use crate::iso2631::{Axis, Iso2631Error, Weighting, WeightingFilter};
use crate::optimize::{Evaluation, Variable};

impl From<cosim::CosimError> for ObjectiveError {
    fn from(error: cosim::CosimError) -> Self {
        ObjectiveError::Cosim(Box::new(error))
    }
}

/// What is minimised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ObjectiveKind {
    /// Unweighted r.m.s. acceleration over every recorded sample.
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
    /// A system's run failed (boxed: the error is large and rare).
    #[error(transparent)]
    Cosim(Box<cosim::CosimError>),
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

/// What an evaluator runs: one FMU, or a system of FMUs (SSP), each reused for every design
/// through `fmi2Reset`.
enum Runner<'a> {
    Fmu {
        fmu: &'a Fmu,
        session: Session<'a>,
        /// The recorded outputs' names.
        recorded: Vec<String>,
        design_references: Vec<(String, u32)>,
        assignments: Vec<Assignment>,
    },
    System {
        system: &'a System,
        master: Master<'a>,
        options: cosim::Options,
        recorded: Vec<Endpoint>,
        /// Each design variable's component and value reference.
        design: Vec<(usize, String, u32)>,
        /// The spec's other values (`COMPONENT.NAME=VALUE`), then the design's.
        overrides: Vec<(usize, Assignment)>,
        fixed: usize,
        warnings: Vec<String>,
    },
}

/// One worker's evaluator: an FMU session (or a system's master) reused for every design.
pub struct DesignEvaluator<'a> {
    runner: Runner<'a>,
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
        let mut session = Session::new(fmu, &recorded)?;
        session.set_time_limit(spec.time_limit_s.map(std::time::Duration::from_secs_f64));
        let design_references = variables
            .iter()
            .map(|variable| {
                let info = find_variable(&fmu.info, variable.name())?;
                Ok((info.name.clone(), info.value_reference))
            })
            .collect::<Result<_, FmuError>>()?;
        let count = recorded.len();
        let runner = Runner::Fmu {
            fmu,
            session,
            recorded,
            design_references,
            assignments: Vec::new(),
        };
        Self::with_runner(runner, spec, count, constraint_columns)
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
        let (names, constraint_columns) = recorded_outputs(spec)?;
        let system_error = |reason: String| ObjectiveError::Variable {
            name: "system".into(),
            reason,
        };
        let recorded = names
            .iter()
            .map(|name| system.endpoint(name).map_err(system_error))
            .collect::<Result<Vec<_>, _>>()?;
        let design = variables
            .iter()
            .map(|variable| {
                let endpoint = system.endpoint(variable.name()).map_err(system_error)?;
                let name = variable
                    .name()
                    .split_once('.')
                    .map_or("", |(_, name)| name)
                    .to_string();
                Ok((endpoint.component, name, endpoint.value_reference))
            })
            .collect::<Result<Vec<_>, ObjectiveError>>()?;
        let overrides = settings
            .iter()
            .map(|text| system.setting(text).map_err(system_error))
            .collect::<Result<Vec<_>, _>>()?;
        let count = recorded.len();
        let runner = Runner::System {
            system,
            master: Master::new(system)?,
            options,
            recorded,
            design,
            fixed: overrides.len(),
            overrides,
            warnings: Vec::new(),
        };
        Self::with_runner(runner, spec, count, constraint_columns)
    }

    fn with_runner(
        runner: Runner<'a>,
        spec: &'a ObjectiveSpec,
        recorded_count: usize,
        constraint_columns: Vec<usize>,
    ) -> Result<Self, ObjectiveError> {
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
            runner,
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
        match &mut self.runner {
            Runner::Fmu { session, .. } => session.take_warnings(),
            Runner::System { warnings, .. } => std::mem::take(warnings),
        }
    }

    /// Simulates the design `values` and measures its objective and constraint violation.
    pub fn measure(&mut self, values: &[f64]) -> Result<DesignMeasures, ObjectiveError> {
        let mut weighting = self.filter.as_ref().map(WeightingFilter::stream);
        let mut axis_streams: Vec<_> = self
            .axis_filters
            .iter()
            .map(|(filter, _)| filter.stream())
            .collect();
        let mut axis_squares = vec![0.0; axis_streams.len()];
        let mut squares = 0.0;
        let mut samples = 0usize;
        let peaks = &mut self.peaks;
        peaks.iter_mut().for_each(|peak| *peak = 0.0);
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
        match &mut self.runner {
            Runner::Fmu {
                session,
                design_references,
                assignments,
                ..
            } => {
                assignments.clear();
                assignments.extend(self.spec.fixed.iter().cloned());
                for ((name, value_reference), &value) in design_references.iter().zip(values) {
                    assignments.push(Assignment {
                        name: name.clone(),
                        value_reference: *value_reference,
                        value: Value::Real(value),
                    });
                }
                session.run_with(assignments, &self.spec.experiment, |_, values| {
                    consume(values);
                    Ok(())
                })?;
            }
            Runner::System {
                master,
                options,
                recorded,
                design,
                overrides,
                fixed,
                warnings,
                ..
            } => {
                overrides.truncate(*fixed);
                for ((component, name, value_reference), &value) in design.iter().zip(values) {
                    overrides.push((
                        *component,
                        Assignment {
                            name: name.clone(),
                            value_reference: *value_reference,
                            value: Value::Real(value),
                        },
                    ));
                }
                let summary = master.run(options, overrides, recorded, |_, values| {
                    consume(values);
                    Ok(())
                })?;
                *warnings = summary.warnings;
            }
        }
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
            Err(ObjectiveError::Fmu(
                error @ (FmuError::Call { .. } | FmuError::TimedOut { .. }),
            )) => error.to_string(),
            Err(ObjectiveError::Cosim(error))
                if matches!(*error, cosim::CosimError::Component { .. }) =>
            {
                error.to_string()
            }
            Err(error) => return Err(error),
        };
        if let Ok(mut failures) = log.lock() {
            failures.push(FailedDesign {
                values: values.to_vec(),
                reason,
            });
        }
        match &mut self.runner {
            Runner::Fmu {
                fmu,
                session,
                recorded,
                ..
            } => {
                if session.is_lost() {
                    *session = Session::new(fmu, recorded)?;
                    session.set_time_limit(
                        self.spec
                            .time_limit_s
                            .map(std::time::Duration::from_secs_f64),
                    );
                }
            }
            // The components' instances may be in any state after a failure: new ones.
            Runner::System { system, master, .. } => *master = Master::new(system)?,
        }
        Ok(Evaluation::new(f64::INFINITY, f64::INFINITY))
    }
}

/// The answer of a design worker (see [`crate::design::serve_designs`]) to one design.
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

/// A design evaluator whose FMU runs in a child process ([`crate::isolation::Worker`]): a
/// crash, an abort or a hang of the FMU fails that design only.
pub struct IsolatedDesignEvaluator<'a> {
    worker: crate::isolation::Worker,
    limit: std::time::Duration,
    failures: &'a FailureLog,
}

impl<'a> IsolatedDesignEvaluator<'a> {
    /// `worker` answers designs (its set-up already given); each answer is awaited at most
    /// `limit`.
    pub fn new(
        worker: crate::isolation::Worker,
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
