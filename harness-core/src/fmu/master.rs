//! The master: instantiates a Co-Simulation FMU, sets parameters, steps it with a fixed
//! communication step and records outputs at every communication point.

use std::cell::Cell;
use std::mem::ManuallyDrop;
use std::sync::atomic::{AtomicU64, Ordering};

use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::Fmi2Error;
use fmi::traits::FmiInstance;

use super::archive::Fmu;
use super::description::{ModelInfo, ValueType, VariableInfo};
use super::error::FmuError;
use super::messages;

/// A value to set, type-checked against the model description.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// `NAME=VALUE`, checked: the variable exists, may be set, the value has its type and lies
/// within its declared `min`/`max`.
#[derive(Debug, Clone, PartialEq)]
pub struct Assignment {
    pub name: String,
    pub value_reference: u32,
    pub value: Value,
}

impl Assignment {
    /// Parses `NAME=VALUE` against the model.
    pub fn parse(info: &ModelInfo, text: &str) -> Result<Assignment, FmuError> {
        let (name, value) = text.split_once('=').ok_or_else(|| {
            FmuError::Settings(format!("\"{text}\" is not of the form NAME=VALUE"))
        })?;
        Assignment::new(info, name.trim(), value.trim())
    }

    pub fn new(info: &ModelInfo, name: &str, value: &str) -> Result<Assignment, FmuError> {
        let variable = find_variable(info, name)?;
        Assignment::for_variable(variable, value)
    }

    /// A numeric value for a variable, as the optimiser and the studies set it (a whole
    /// number for Integer and Enumeration variables).
    pub fn real(info: &ModelInfo, name: &str, value: f64) -> Result<Assignment, FmuError> {
        let variable = find_variable(info, name)?;
        let text = match variable.value_type {
            ValueType::Integer | ValueType::Enumeration
                if value.fract() == 0.0 && value.abs() < 2.1e9 =>
            {
                format!("{}", value as i64)
            }
            _ => format!("{value:?}"),
        };
        Assignment::for_variable(variable, &text)
    }

    fn for_variable(variable: &VariableInfo, value: &str) -> Result<Assignment, FmuError> {
        let bad = |reason: String| FmuError::BadValue {
            name: variable.name.clone(),
            reason,
        };
        if !variable.is_settable() {
            return Err(bad(format!(
                "it is an {} variable; only parameters and inputs can be set",
                variable.causality
            )));
        }
        let parsed = match variable.value_type {
            ValueType::Real => {
                let number: f64 = value
                    .parse()
                    .map_err(|_| bad(format!("\"{value}\" is not a real number")))?;
                if !number.is_finite() {
                    return Err(bad(format!("{value} is not finite")));
                }
                Value::Real(number)
            }
            ValueType::Integer => {
                let number: i32 = value
                    .parse()
                    .map_err(|_| bad(format!("\"{value}\" is not a 32-bit integer")))?;
                Value::Integer(number)
            }
            ValueType::Enumeration => {
                let by_name = variable
                    .items
                    .iter()
                    .find(|(name, _)| name == value)
                    .map(|(_, number)| *number);
                let number = match by_name {
                    Some(number) => number,
                    None => value.parse().map_err(|_| {
                        bad(format!("\"{value}\" is not one of {}", item_list(variable)))
                    })?,
                };
                if !variable.items.is_empty()
                    && !variable.items.iter().any(|(_, item)| *item == number)
                {
                    return Err(bad(format!(
                        "{number} is not one of {}",
                        item_list(variable)
                    )));
                }
                Value::Integer(number)
            }
            ValueType::Boolean => match value {
                "true" | "1" => Value::Boolean(true),
                "false" | "0" => Value::Boolean(false),
                _ => {
                    return Err(bad(format!(
                        "\"{value}\" is not a Boolean (true, false, 1 or 0)"
                    )))
                }
            },
            ValueType::String => Value::String(value.to_string()),
        };
        let numeric = match parsed {
            Value::Real(number) => Some(number),
            Value::Integer(number) => Some(f64::from(number)),
            _ => None,
        };
        if let Some(number) = numeric {
            if let Some(min) = variable.min {
                if number < min {
                    return Err(bad(format!("{value} is below its minimum {min}")));
                }
            }
            if let Some(max) = variable.max {
                if number > max {
                    return Err(bad(format!("{value} is above its maximum {max}")));
                }
            }
        }
        Ok(Assignment {
            name: variable.name.clone(),
            value_reference: variable.value_reference,
            value: parsed,
        })
    }
}

fn item_list(variable: &VariableInfo) -> String {
    variable
        .items
        .iter()
        .map(|(name, value)| format!("{name} ({value})"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The variable of this name, or an error with the names it may have meant.
pub fn find_variable<'a>(info: &'a ModelInfo, name: &str) -> Result<&'a VariableInfo, FmuError> {
    info.variable(name).ok_or_else(|| {
        let similar = info.similar_names(name);
        FmuError::UnknownVariable {
            name: name.to_string(),
            hint: if similar.is_empty() {
                format!(
                    " in {}: `harness info` lists the variables",
                    info.model_name
                )
            } else {
                format!(
                    " in {} (did you mean {}?)",
                    info.model_name,
                    similar.join(", ")
                )
            },
        }
    })
}

/// Start, stop and communication step of a run.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

impl Experiment {
    pub fn new(start_time: f64, stop_time: f64, step_size: f64) -> Result<Experiment, FmuError> {
        if !(start_time.is_finite() && stop_time.is_finite() && step_size.is_finite()) {
            return Err(FmuError::Settings(
                "start, stop and step must be finite".into(),
            ));
        }
        if stop_time <= start_time {
            return Err(FmuError::Settings(format!(
                "the stop time {stop_time} s must lie after the start time {start_time} s"
            )));
        }
        if step_size <= 0.0 {
            return Err(FmuError::Settings(format!(
                "the step {step_size} s must be greater than zero"
            )));
        }
        if (stop_time - start_time) / step_size > 1e9 {
            return Err(FmuError::Settings(
                "more than 1e9 communication steps".into(),
            ));
        }
        Ok(Experiment {
            start_time,
            stop_time,
            step_size,
        })
    }

    /// The number of communication steps (the last one may be shorter).
    pub fn steps(&self) -> u64 {
        let exact = (self.stop_time - self.start_time) / self.step_size;
        let nearest = exact.round();
        if (exact - nearest).abs() < 1e-9 * nearest.max(1.0) {
            nearest as u64
        } else {
            exact.ceil() as u64
        }
    }

    /// Communication point n, from the integer count; the last is the stop time.
    pub fn time(&self, step: u64) -> f64 {
        if step >= self.steps() {
            self.stop_time
        } else {
            self.start_time + step as f64 * self.step_size
        }
    }
}

/// Recorded values at every communication point.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    pub names: Vec<String>,
    pub times: Vec<f64>,
    /// One column per name, each as long as `times`.
    pub columns: Vec<Vec<f64>>,
    /// Set when the FMU ended the run early (Discard with `fmi2Terminated`): the time it
    /// reached.
    pub terminated_at: Option<f64>,
}

impl Trace {
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|candidate| candidate == name)
            .map(|index| self.columns[index].as_slice())
    }
}

/// A recorded variable.
#[derive(Debug, Clone)]
struct Recorded {
    value_reference: u32,
    value_type: ValueType,
}

/// One instance of an FMU, reusable for many runs (through `fmi2Reset`).
pub struct Session<'a> {
    fmu: &'a Fmu,
    /// Freed on drop unless a call returned fmi2Fatal, after which the standard allows no
    /// call at all, `fmi2FreeInstance` included (the instance is then left allocated).
    instance: ManuallyDrop<InstanceCS>,
    /// Whether a call returned fmi2Fatal.
    fatal: Cell<bool>,
    name: String,
    names: Vec<String>,
    recorded: Vec<Recorded>,
    real_references: Vec<u32>,
    /// Where each value of `real_references` goes in a sample.
    real_positions: Vec<usize>,
    real_buffer: Vec<f64>,
    used: bool,
}

static INSTANCE_COUNTER: AtomicU64 = AtomicU64::new(0);

impl<'a> Session<'a> {
    /// Instantiates the FMU to record `outputs` (all outputs when empty).
    pub fn new(fmu: &'a Fmu, outputs: &[String]) -> Result<Session<'a>, FmuError> {
        messages::install(false);
        let chosen: Vec<&VariableInfo> = if outputs.is_empty() {
            fmu.info.outputs()
        } else {
            outputs
                .iter()
                .map(|name| find_variable(&fmu.info, name))
                .collect::<Result<_, _>>()?
        };
        for variable in &chosen {
            if variable.value_type == ValueType::String {
                return Err(FmuError::BadValue {
                    name: variable.name.clone(),
                    reason: "String variables cannot be recorded in a numeric trace".into(),
                });
            }
        }
        let name = format!(
            "{}-{}",
            fmu.info.model_name,
            INSTANCE_COUNTER.fetch_add(1, Ordering::Relaxed)
        );
        let instance = fmu
            .import
            .instantiate_cs(&name, false, false)
            .map_err(|error| {
                let reason = messages::take_last_error(&name).unwrap_or_else(|| error.to_string());
                FmuError::call("fmi2Instantiate", None, reason)
            })?;
        let real_positions: Vec<usize> = chosen
            .iter()
            .enumerate()
            .filter(|(_, variable)| variable.value_type == ValueType::Real)
            .map(|(position, _)| position)
            .collect();
        Ok(Session {
            fmu,
            instance: ManuallyDrop::new(instance),
            fatal: Cell::new(false),
            name,
            real_references: real_positions
                .iter()
                .map(|&position| chosen[position].value_reference)
                .collect(),
            real_buffer: vec![0.0; real_positions.len()],
            real_positions,
            names: chosen
                .iter()
                .map(|variable| variable.name.clone())
                .collect(),
            recorded: chosen
                .iter()
                .map(|variable| Recorded {
                    value_reference: variable.value_reference,
                    value_type: variable.value_type,
                })
                .collect(),
            used: false,
        })
    }

    pub fn info(&self) -> &ModelInfo {
        &self.fmu.info
    }

    /// Whether a call returned fmi2Fatal: the instance may not be called again, and a new
    /// session is needed for another run.
    pub fn is_lost(&self) -> bool {
        self.fatal.get()
    }

    fn failure(&self, call: &'static str, time: Option<f64>, error: Fmi2Error) -> FmuError {
        if matches!(error, Fmi2Error::Fatal) {
            self.fatal.set(true);
        }
        let reason =
            messages::take_last_error(&self.name).unwrap_or_else(|| format!("status {error}"));
        FmuError::call(call, time, reason)
    }

    fn apply(&mut self, assignment: &Assignment, time: Option<f64>) -> Result<(), FmuError> {
        let references = [assignment.value_reference];
        let result = match &assignment.value {
            Value::Real(value) => self.instance.set_real(&references, &[*value]),
            Value::Integer(value) => self.instance.set_integer(&references, &[*value]),
            Value::Boolean(value) => self.instance.set_boolean(&references, &[i32::from(*value)]),
            Value::String(value) => {
                let text =
                    std::ffi::CString::new(value.as_str()).map_err(|_| FmuError::BadValue {
                        name: assignment.name.clone(),
                        reason: "the text contains a NUL character".into(),
                    })?;
                self.instance
                    .set_string(&references, &[text])
                    .map(|_| fmi::fmi2::Fmi2Res::OK)
            }
        };
        result
            .map(|_| ())
            .map_err(|error| self.failure("fmi2Set", time, error))
    }

    /// Reads every recorded variable: all reals in one `fmi2GetReal`, others one by one.
    fn sample(&mut self, values: &mut [f64]) -> Result<(), Fmi2Error> {
        if !self.real_references.is_empty() {
            self.instance
                .get_real(&self.real_references, &mut self.real_buffer)?;
            for (&position, &value) in self.real_positions.iter().zip(&self.real_buffer) {
                values[position] = value;
            }
        }
        if self.real_references.len() == self.recorded.len() {
            return Ok(());
        }
        for (slot, recorded) in values.iter_mut().zip(&self.recorded) {
            let references = [recorded.value_reference];
            match recorded.value_type {
                ValueType::Real | ValueType::String => {}
                ValueType::Integer | ValueType::Enumeration => {
                    let mut value = [0];
                    self.instance.get_integer(&references, &mut value)?;
                    *slot = f64::from(value[0]);
                }
                ValueType::Boolean => {
                    let mut value = [0];
                    self.instance.get_boolean(&references, &mut value)?;
                    *slot = f64::from(value[0]);
                }
            }
        }
        Ok(())
    }

    /// One run: reset (from the second run on), set the values, initialise, step to the
    /// stop time recording at every communication point, terminate.
    pub fn run(
        &mut self,
        assignments: &[Assignment],
        experiment: &Experiment,
    ) -> Result<Trace, FmuError> {
        if self.is_lost() {
            return Err(FmuError::call(
                "fmi2Reset",
                None,
                "the instance returned fmi2Fatal earlier and may not be called again",
            ));
        }
        if self.used {
            Common::reset(&mut *self.instance)
                .map_err(|error| self.failure("fmi2Reset", None, error))?;
        }
        self.used = true;
        for assignment in assignments {
            self.apply(assignment, None)?;
        }
        let start = experiment.start_time;
        Common::setup_experiment(&mut *self.instance, None, start, Some(experiment.stop_time))
            .map_err(|error| self.failure("fmi2SetupExperiment", Some(start), error))?;
        Common::enter_initialization_mode(&mut *self.instance)
            .map_err(|error| self.failure("fmi2EnterInitializationMode", Some(start), error))?;
        Common::exit_initialization_mode(&mut *self.instance)
            .map_err(|error| self.failure("fmi2ExitInitializationMode", Some(start), error))?;

        let steps = experiment.steps();
        let capacity = steps as usize + 1;
        let mut columns = vec![Vec::with_capacity(capacity); self.recorded.len()];
        let mut times = Vec::with_capacity(capacity);
        let mut values = vec![0.0; self.recorded.len()];
        let mut record =
            |session: &mut Self, time: f64, times: &mut Vec<f64>, columns: &mut Vec<Vec<f64>>| {
                session
                    .sample(&mut values)
                    .map_err(|error| session.failure("fmi2Get", Some(time), error))?;
                times.push(time);
                for (column, value) in columns.iter_mut().zip(&values) {
                    column.push(*value);
                }
                Ok::<(), FmuError>(())
            };
        record(self, start, &mut times, &mut columns)?;
        let mut terminated_at = None;
        let mut time = start;
        for step in 1..=steps {
            let next = experiment.time(step);
            match self.instance.do_step(time, next - time, true) {
                Ok(_) => {
                    time = next;
                    record(self, time, &mut times, &mut columns)?;
                }
                Err(Fmi2Error::Discard) => {
                    // The standard way: did the FMU end the simulation, and where?
                    let terminated = self.instance.terminated().unwrap_or(false);
                    if !terminated {
                        return Err(self.failure("fmi2DoStep", Some(time), Fmi2Error::Discard));
                    }
                    let reached = self.instance.last_successful_time().unwrap_or(time);
                    if reached > time {
                        record(self, reached, &mut times, &mut columns)?;
                    }
                    terminated_at = Some(reached);
                    break;
                }
                Err(error) => return Err(self.failure("fmi2DoStep", Some(time), error)),
            }
        }
        if terminated_at.is_none() {
            Common::terminate(&mut *self.instance)
                .map_err(|error| self.failure("fmi2Terminate", Some(time), error))?;
        }
        Ok(Trace {
            names: self.names.clone(),
            times,
            columns,
            terminated_at,
        })
    }
}

/// Opens a session and runs once.
pub fn simulate(
    fmu: &Fmu,
    assignments: &[Assignment],
    experiment: &Experiment,
    outputs: &[String],
) -> Result<Trace, FmuError> {
    Session::new(fmu, outputs)?.run(assignments, experiment)
}

impl Drop for Session<'_> {
    fn drop(&mut self) {
        if !self.fatal.get() {
            // SAFETY: the instance is dropped once, here, and never used afterwards.
            unsafe { ManuallyDrop::drop(&mut self.instance) };
        }
    }
}

impl std::fmt::Debug for Session<'_> {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter
            .debug_struct("Session")
            .field("instance", &self.instance.name())
            .field("recorded", &self.names)
            .finish()
    }
}
