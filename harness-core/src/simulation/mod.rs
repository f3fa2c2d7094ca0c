//! One interface to what the harness runs: a single FMU ([`Session`]) or a system of FMUs
//! ([`SystemSimulation`], a [`Master`] with what it records). Whatever runs designs or
//! rates a seat is written once against [`Simulation`]; both sides step through the same
//! loop ([`crate::fmu::stepping`]), so the time limit, an FMU's early end and its warnings
//! behave alike on both.

pub mod rated_run;
pub mod sandbox;

use std::time::Duration;

pub use crate::cosim::Setting;
pub use crate::fmu::RunOutcome;

use crate::cosim::{CosimError, Endpoint, Master, Options, System};
use crate::fmu::{
    find_variable, Assignment, Experiment, FmuError, Session, Trace, TraceColumns, Value,
    VariableInfo,
};

/// A settable variable found by its path (`NAME` in an FMU, `COMPONENT.NAME` in a system).
#[derive(Debug, Clone)]
pub struct Target {
    pub component: usize,
    pub variable: VariableInfo,
}

impl Target {
    /// The setting of this (Real) variable to `value`.
    pub fn real(&self, value: f64) -> Setting {
        Setting {
            component: self.component,
            assignment: Assignment {
                name: self.variable.name.clone(),
                value_reference: self.variable.value_reference,
                value: Value::Real(value),
            },
        }
    }
}

/// Why a simulation could not be set up or run.
#[derive(Debug, thiserror::Error)]
pub enum SimulationError {
    #[error(transparent)]
    Fmu(#[from] FmuError),
    /// A system's run failed (boxed: the error is large and rare).
    #[error(transparent)]
    System(Box<CosimError>),
    /// A variable path that the simulation does not have, or that cannot be set.
    #[error("{0}")]
    Variable(String),
}

impl From<CosimError> for SimulationError {
    fn from(error: CosimError) -> Self {
        SimulationError::System(Box::new(error))
    }
}

impl SimulationError {
    /// Whether the error is a failure of the run itself (an FMI call failed, the run took
    /// too long), which fails one design, rather than of its settings.
    pub fn is_run_failure(&self) -> bool {
        match self {
            SimulationError::Fmu(error) => {
                matches!(error, FmuError::Call { .. } | FmuError::TimedOut { .. })
            }
            SimulationError::System(error) => matches!(
                **error,
                CosimError::Component { .. } | CosimError::TimedOut { .. }
            ),
            SimulationError::Variable(_) => false,
        }
    }
}

/// Where each sample goes: the time and the recorded values, in the order of
/// [`Simulation::recorded_names`]. An error ends the run with it.
pub type SampleSink<'s> = dyn FnMut(f64, &[f64]) -> Result<(), String> + 's;

/// A simulation that can be run many times, each run from the start.
pub trait Simulation {
    /// The recorded variables, in the order of each sample's values.
    fn recorded_names(&self) -> Vec<String>;

    /// The settable variable at `path`: `NAME` for an FMU, `COMPONENT.NAME` in a system.
    fn target(&self, path: &str) -> Result<Target, SimulationError>;

    /// `PATH=VALUE` as a checked setting (the variable exists, may be set, and the value has
    /// its type and lies within its bounds).
    fn parse_setting(&self, text: &str) -> Result<Setting, SimulationError>;

    /// One run from the start with `settings` (after the model's or the system's own
    /// values), handing every communication point's values to `sample`.
    fn run(
        &mut self,
        settings: &[Setting],
        experiment: &Experiment,
        sample: &mut SampleSink<'_>,
    ) -> Result<RunOutcome, SimulationError>;

    /// Ends each later run with an error once it has taken more than `limit` of wall-clock
    /// time.
    fn set_time_limit(&mut self, limit: Option<Duration>);

    /// After a failed run: new instances where the old ones may not be called again.
    fn recover(&mut self) -> Result<(), SimulationError>;
}

/// One run held in memory: every sample of the recorded variables as a [`Trace`]. A run
/// whose samples would not fit in the memory this machine has is refused before it starts
/// (the same guard as [`Session::run`]).
pub fn record(
    simulation: &mut dyn Simulation,
    settings: &[Setting],
    experiment: &Experiment,
) -> Result<Trace, SimulationError> {
    let names = simulation.recorded_names();
    let mut columns = TraceColumns::for_run(experiment, names.len()).map_err(FmuError::Settings)?;
    let outcome = simulation.run(settings, experiment, &mut |time, values| {
        columns.push(time, values);
        Ok(())
    })?;
    Ok(columns.into_trace(names, outcome.ended_at, outcome.warnings))
}

impl Simulation for Session<'_> {
    fn recorded_names(&self) -> Vec<String> {
        Session::recorded_names(self).to_vec()
    }

    fn target(&self, path: &str) -> Result<Target, SimulationError> {
        Ok(Target {
            component: 0,
            variable: find_variable(self.info(), path)?.clone(),
        })
    }

    fn parse_setting(&self, text: &str) -> Result<Setting, SimulationError> {
        Ok(Setting {
            component: 0,
            assignment: Assignment::parse(self.info(), text)?,
        })
    }

    fn run(
        &mut self,
        settings: &[Setting],
        experiment: &Experiment,
        sample: &mut SampleSink<'_>,
    ) -> Result<RunOutcome, SimulationError> {
        let assignments = settings.iter().map(|setting| &setting.assignment);
        let ended_at = self.run_with(assignments, experiment, |time, values| {
            sample(time, values).map_err(FmuError::Sample)
        })?;
        Ok(RunOutcome {
            ended_at,
            warnings: self.take_warnings(),
        })
    }

    fn set_time_limit(&mut self, limit: Option<Duration>) {
        Session::set_time_limit(self, limit);
    }

    fn recover(&mut self) -> Result<(), SimulationError> {
        if self.is_lost() {
            self.renew()?;
        }
        Ok(())
    }
}

/// A system of FMUs as a [`Simulation`]: its master, how it runs and what it records.
pub struct SystemSimulation<'a> {
    master: Master<'a>,
    options: Options,
    recorded: Vec<Endpoint>,
}

impl<'a> SystemSimulation<'a> {
    /// Instantiates every component of `system`, to record `recorded` (`COMPONENT.NAME`).
    pub fn new(
        system: &'a System,
        options: Options,
        recorded: &[String],
    ) -> Result<SystemSimulation<'a>, SimulationError> {
        let recorded = recorded
            .iter()
            .map(|name| system.endpoint(name).map_err(SimulationError::Variable))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(SystemSimulation {
            master: Master::new(system)?,
            options,
            recorded,
        })
    }
}

impl Simulation for SystemSimulation<'_> {
    fn recorded_names(&self) -> Vec<String> {
        self.recorded
            .iter()
            .map(|endpoint| endpoint.name.clone())
            .collect()
    }

    fn target(&self, path: &str) -> Result<Target, SimulationError> {
        let (component, variable) = self
            .master
            .system()
            .locate(path)
            .map_err(SimulationError::Variable)?;
        Ok(Target {
            component,
            variable: variable.clone(),
        })
    }

    fn parse_setting(&self, text: &str) -> Result<Setting, SimulationError> {
        let (component, assignment) = self
            .master
            .system()
            .setting(text)
            .map_err(SimulationError::Variable)?;
        Ok(Setting {
            component,
            assignment,
        })
    }

    fn run(
        &mut self,
        settings: &[Setting],
        experiment: &Experiment,
        sample: &mut SampleSink<'_>,
    ) -> Result<RunOutcome, SimulationError> {
        let options = Options {
            experiment: *experiment,
            ..self.options.clone()
        };
        Ok(self
            .master
            .run(&options, settings, &self.recorded, sample)?)
    }

    fn set_time_limit(&mut self, limit: Option<Duration>) {
        self.master.set_time_limit(limit);
    }

    /// The components' instances may be in any state after a failure: new ones.
    fn recover(&mut self) -> Result<(), SimulationError> {
        Ok(self.master.renew()?)
    }
}
