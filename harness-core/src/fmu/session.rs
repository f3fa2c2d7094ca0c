//! The master: instantiates a Co-Simulation FMU, sets parameters, steps it with a fixed
//! communication step and records outputs at every communication point.

use std::sync::atomic::{AtomicU64, Ordering};

use super::archive::Fmu;
use super::assignment::{find_variable, Assignment};
use super::description::{Fmi3Type, ModelInfo, ValueType, VariableInfo};
use super::error::FmuError;
use super::experiment::Experiment;
use super::memory::fits_in_memory;
use super::participant::Participant;
use super::stepping::{drive, StepOutcome, Stepper};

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
    /// The warnings the FMU logged during the run, each once.
    pub warnings: Vec<String>,
}

impl Trace {
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|candidate| candidate == name)
            .map(|index| self.columns[index].as_slice())
    }
}

/// Samples collected into the columns of a [`Trace`], as a run held in memory gives them.
pub struct TraceColumns {
    times: Vec<f64>,
    columns: Vec<Vec<f64>>,
}

impl TraceColumns {
    /// Room for every sample of a run of `experiment` recording `count` variables, or why
    /// they would not fit in the memory this machine has (see [`fits_in_memory`]).
    pub fn for_run(experiment: &Experiment, count: usize) -> Result<TraceColumns, String> {
        let samples = experiment.steps().saturating_add(1);
        fits_in_memory(samples, count)?;
        let capacity = samples as usize;
        Ok(TraceColumns {
            times: Vec::with_capacity(capacity),
            columns: vec![Vec::with_capacity(capacity); count],
        })
    }

    pub fn push(&mut self, time: f64, values: &[f64]) {
        self.times.push(time);
        for (column, value) in self.columns.iter_mut().zip(values) {
            column.push(*value);
        }
    }

    pub fn into_trace(
        self,
        names: Vec<String>,
        terminated_at: Option<f64>,
        warnings: Vec<String>,
    ) -> Trace {
        Trace {
            names,
            times: self.times,
            columns: self.columns,
            terminated_at,
            warnings,
        }
    }
}

/// A recorded variable.
#[derive(Debug, Clone)]
struct Recorded {
    value_reference: u32,
    value_type: ValueType,
    /// Read with the others of its kind in one call (FMI 2.0 Reals, FMI 3.0 Float64s).
    in_bulk: bool,
}

/// One instance of an FMU, reusable for many runs (through `fmi2Reset`).
pub struct Session<'a> {
    participant: Participant<'a>,
    names: Vec<String>,
    recorded: Vec<Recorded>,
    real_references: Vec<u32>,
    /// Where each value of `real_references` goes in a sample.
    real_positions: Vec<usize>,
    real_buffer: Vec<f64>,
    used: bool,
    /// Whether the FMU ended the current run itself (it is not terminated then).
    ended: bool,
    /// The longest wall-clock time a run may take, checked between communication steps.
    time_limit: Option<std::time::Duration>,
}

/// Numbers the instances of this process, so each has its own name in messages.
static INSTANCE_COUNTER: AtomicU64 = AtomicU64::new(0);

impl<'a> Session<'a> {
    /// Instantiates the FMU to record `outputs` (when empty: all outputs but String ones,
    /// which a numeric trace cannot hold).
    pub fn new(fmu: &'a Fmu, outputs: &[String]) -> Result<Session<'a>, FmuError> {
        let chosen: Vec<&VariableInfo> = if outputs.is_empty() {
            fmu.info.numeric_outputs()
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
        let participant = Participant::new(fmu, &name)?;
        let in_bulk = |variable: &VariableInfo| {
            variable.value_type == ValueType::Real
                && matches!(variable.fmi3_type, None | Some(Fmi3Type::Float64))
        };
        let real_positions: Vec<usize> = chosen
            .iter()
            .enumerate()
            .filter(|(_, variable)| in_bulk(variable))
            .map(|(position, _)| position)
            .collect();
        Ok(Session {
            participant,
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
                    in_bulk: in_bulk(variable),
                })
                .collect(),
            used: false,
            ended: false,
            time_limit: None,
        })
    }

    /// The warnings the FMU logged (status Warning) since they were last taken, each once.
    pub fn take_warnings(&self) -> Vec<String> {
        self.participant.take_warnings()
    }

    /// Ends each later run with [`FmuError::TimedOut`] once it has taken more than `limit`
    /// of wall-clock time (checked between communication steps: a call that never returns
    /// needs the child-process isolation of the simulation sandbox).
    pub fn set_time_limit(&mut self, limit: Option<std::time::Duration>) {
        self.time_limit = limit;
    }

    pub fn info(&self) -> &ModelInfo {
        &self.fmu().info
    }

    /// The FMU this session runs.
    pub fn fmu(&self) -> &'a Fmu {
        self.participant.fmu()
    }

    /// A new instance in place of this one (after fmi2Fatal, when it may not be called
    /// again), recording the same variables within the same time limit.
    pub fn renew(&mut self) -> Result<(), FmuError> {
        let limit = self.time_limit;
        *self = Session::new(self.fmu(), &self.names)?;
        self.time_limit = limit;
        Ok(())
    }

    /// The names of the recorded variables, in the order of each sample's values.
    pub fn recorded_names(&self) -> &[String] {
        &self.names
    }

    /// Whether a call returned fmi2Fatal: the instance may not be called again, and a new
    /// session is needed for another run.
    pub fn is_lost(&self) -> bool {
        self.participant.is_lost()
    }

    /// One run held in memory: [`Session::run_with`] collecting every sample into a
    /// [`Trace`]. A run whose trace would not fit in the memory this machine has is refused
    /// before it starts (stream it with `run_with` instead).
    pub fn run(
        &mut self,
        assignments: &[Assignment],
        experiment: &Experiment,
    ) -> Result<Trace, FmuError> {
        let mut columns =
            TraceColumns::for_run(experiment, self.recorded.len()).map_err(FmuError::Settings)?;
        let terminated_at = self.run_with(assignments, experiment, |time, values| {
            columns.push(time, values);
            Ok(())
        })?;
        Ok(columns.into_trace(self.names.clone(), terminated_at, self.take_warnings()))
    }

    /// One run: reset (from the second run on), set the values, initialise, step to the
    /// stop time handing each communication point's time and recorded values to `sample`,
    /// terminate. Returns the time the FMU ended the run at, if it ended it early (Discard
    /// with `fmi2Terminated`). An error of `sample` ends the run with that error.
    pub fn run_with<'s>(
        &mut self,
        assignments: impl IntoIterator<Item = &'s Assignment>,
        experiment: &Experiment,
        sample: impl FnMut(f64, &[f64]) -> Result<(), FmuError>,
    ) -> Result<Option<f64>, FmuError> {
        if self.is_lost() {
            return Err(FmuError::call(
                &self.fmu().path,
                super::participant::named(self.fmu(), "fmi2Reset"),
                None,
                "the instance returned Fatal earlier and may not be called again",
            ));
        }
        // The watchdog holds this run's calls to its limit, from the reset on.
        self.participant.begin_run(self.time_limit);
        if self.used {
            self.participant.reset()?;
        }
        self.used = true;
        // Warnings are those of this run.
        self.take_warnings();
        for assignment in assignments {
            self.participant.apply(assignment, None)?;
        }
        let start = experiment.start_time;
        self.participant
            .setup_experiment(start, Some(experiment.stop_time))?;
        self.participant.enter_initialization_mode(start)?;
        self.participant.exit_initialization_mode(start)?;

        let limit = self.time_limit;
        let count = self.recorded.len();
        self.ended = false;
        drive(self, experiment, limit, count, sample)
    }
}

impl Stepper for Session<'_> {
    type Error = FmuError;

    /// Every recorded variable: all reals in one `fmi2GetReal` (FMI 3.0: all Float64s in one
    /// `fmi3GetFloat64`), others one by one.
    #[inline]
    fn read(&mut self, time: f64, values: &mut [f64]) -> Result<(), FmuError> {
        let (recorded, references) = (&self.recorded, &self.real_references);
        let (positions, buffer) = (&self.real_positions, &mut self.real_buffer);
        self.participant.call("fmi2Get", Some(time), |instance| {
            if !references.is_empty() {
                instance.get_real(references, buffer)?;
                for (&position, &value) in positions.iter().zip(buffer.iter()) {
                    values[position] = value;
                }
            }
            if references.len() == recorded.len() {
                return Ok(());
            }
            for (slot, recorded) in values.iter_mut().zip(recorded) {
                if !recorded.in_bulk && recorded.value_type != ValueType::String {
                    *slot = instance.get_number(recorded.value_reference, recorded.value_type)?;
                }
            }
            Ok(())
        })
    }

    #[inline]
    fn step(&mut self, time: f64, step: f64) -> Result<StepOutcome, FmuError> {
        let outcome = self.participant.step(time, step)?;
        self.ended = matches!(outcome, StepOutcome::Ended { .. });
        Ok(outcome)
    }

    fn finish(&mut self, time: f64) -> Result<(), FmuError> {
        // An FMI 2.0 FMU that ended the run is in its stepFailed state, where terminating
        // is the importer's choice; an FMI 3.0 one that asked to end it is terminated.
        if self.ended && !self.fmu().info.is_fmi3() {
            return Ok(());
        }
        self.participant.terminate(time)
    }

    fn timed_out(&self, limit: std::time::Duration, time: f64) -> FmuError {
        FmuError::TimedOut {
            path: self.fmu().path.clone(),
            limit_s: limit.as_secs_f64(),
            time,
        }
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

impl std::fmt::Debug for Session<'_> {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter
            .debug_struct("Session")
            .field("instance", &self.participant.name())
            .field("recorded", &self.names)
            .finish()
    }
}
