//! FMI 2.0's co-simulation state machine, the calls each state allows, a refused call, and
//! the experiment of `fmi2SetupExperiment`.

/// The states of FMI 2.0's co-simulation state machine (section 4.2.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MachineState {
    Instantiated,
    InitializationMode,
    /// "slaveInitialized": stepping.
    StepComplete,
    Terminated,
    Error,
}

impl MachineState {
    pub fn name(self) -> &'static str {
        match self {
            MachineState::Instantiated => "Instantiated",
            MachineState::InitializationMode => "InitializationMode",
            MachineState::StepComplete => "StepComplete",
            MachineState::Terminated => "Terminated",
            MachineState::Error => "Error",
        }
    }

    /// Whether a model in this state has been initialised (a running simulation): `None`
    /// for the Error state, which may come before or after.
    pub fn has_run(self) -> Option<bool> {
        match self {
            MachineState::Instantiated | MachineState::InitializationMode => Some(false),
            MachineState::StepComplete | MachineState::Terminated => Some(true),
            MachineState::Error => None,
        }
    }

    pub fn bit(self) -> u8 {
        1 << (self as u8)
    }

    pub fn from_index(index: u8) -> Option<MachineState> {
        [
            MachineState::Instantiated,
            MachineState::InitializationMode,
            MachineState::StepComplete,
            MachineState::Terminated,
            MachineState::Error,
        ]
        .get(index as usize)
        .copied()
    }
}

/// Sets of states in which a function may be called.
pub mod allowed {
    use super::MachineState::*;
    pub const INSTANTIATED: u8 = 1 << Instantiated as u8;
    pub const INITIALIZATION: u8 = 1 << InitializationMode as u8;
    pub const STEPPING: u8 = 1 << StepComplete as u8;
    pub const TERMINATED: u8 = 1 << Terminated as u8;
    pub const ERROR: u8 = 1 << Error as u8;
    pub const ANY: u8 = INSTANTIATED | INITIALIZATION | STEPPING | TERMINATED | ERROR;
    pub const GET: u8 = INITIALIZATION | STEPPING | TERMINATED | ERROR;
    pub const SET: u8 = INSTANTIATED | INITIALIZATION | STEPPING;
    pub const STATUS: u8 = STEPPING | TERMINATED | ERROR;
}

/// A refused call, with the message for the logger.
#[derive(Debug, Clone, PartialEq)]
pub struct CallError(pub String);

impl<T: std::fmt::Display> From<T> for CallError {
    fn from(error: T) -> Self {
        CallError(error.to_string())
    }
}

/// The experiment set up by `fmi2SetupExperiment`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
}

impl Experiment {
    /// The experiment of `fmi2SetupExperiment`: a finite start time, and a finite stop time
    /// not before it if there is one.
    pub fn new(start_time: f64, stop_time: Option<f64>) -> Result<Experiment, CallError> {
        if !start_time.is_finite() {
            return Err(CallError(format!("startTime {start_time} is not finite")));
        }
        if let Some(stop_time) = stop_time {
            if !stop_time.is_finite() || stop_time < start_time {
                return Err(CallError(format!(
                    "stopTime {stop_time} must be finite and not before startTime {start_time}"
                )));
            }
        }
        Ok(Experiment {
            start_time,
            stop_time,
        })
    }
}

impl Default for Experiment {
    fn default() -> Self {
        Experiment {
            start_time: 0.0,
            stop_time: None,
        }
    }
}
