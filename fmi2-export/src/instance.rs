//! One FMU instance: the FMI 2.0 Co-Simulation state machine around a [`Model`]. Nothing
//! here knows about C pointers; `functions` converts the arguments.

use crate::logger::{Category, Logger};
use crate::machine::{CallError, Experiment, MachineState};
use crate::model::Model;
use crate::state_bytes::{optional_real_at, push_optional_real, real_at, OptionalRealError};
use crate::variable::{self, Causality, Variability, Variable, VariableType};

/// What `fmi2GetFMUstate` saves and `fmi2SetFMUstate` restores.
#[derive(Debug, Clone)]
pub struct SavedState<M> {
    machine_state: MachineState,
    experiment: Experiment,
    model: M,
}

/// The layer's bytes before the model's: the tag, the machine state, the start time, the
/// stop-time flag and the stop time.
pub const HEADER_LENGTH: usize = 8 + 1 + 8 + 1 + 8;

impl<M: Model> SavedState<M> {
    /// Bytes: the model's tag, the machine state, the experiment, then the model's bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut bytes = M::STATE_TAG.to_vec();
        bytes.push(self.machine_state as u8);
        bytes.extend_from_slice(&self.experiment.start_time.to_le_bytes());
        push_optional_real(&mut bytes, self.experiment.stop_time);
        bytes.extend_from_slice(&self.model.to_bytes());
        bytes
    }

    /// The state saved in `bytes`, refused unless [`SavedState::to_bytes`] could have
    /// written it: the model's tag, a known machine state, a flag of 0 or 1, an experiment
    /// that `fmi2SetupExperiment` accepts, and model bytes the model accepts for them.
    pub fn from_bytes(bytes: &[u8]) -> Result<SavedState<M>, CallError> {
        if bytes.len() < HEADER_LENGTH || bytes[..8] != M::STATE_TAG {
            return Err(CallError(
                "the bytes are not a serialized state of this FMU".into(),
            ));
        }
        let machine_state = MachineState::from_index(bytes[8]).ok_or_else(|| {
            CallError(format!(
                "unknown machine state {} in the serialized state",
                bytes[8]
            ))
        })?;
        let start_time = real_at(bytes, 9);
        let stop_time = optional_real_at(bytes, 17).map_err(|error| match error {
            OptionalRealError::ValueWithoutFlag(value) => CallError(format!(
                "the serialized state has no stop time but {value} in its place"
            )),
            OptionalRealError::Flag(flag) => CallError(format!(
                "the flag stopTimeDefined of the serialized state is {flag}, not 0 or 1"
            )),
        })?;
        let experiment = Experiment::new(start_time, stop_time).map_err(|error| {
            CallError(format!("the serialized experiment is invalid: {}", error.0))
        })?;
        let model = M::from_bytes(&bytes[HEADER_LENGTH..], machine_state, &experiment)?;
        Ok(SavedState {
            machine_state,
            experiment,
            model,
        })
    }
}

/// Value references the layer has checked: each exists and has the type of the call.
#[derive(Debug, Clone, Copy)]
pub struct CheckedVariables<'a, Q: 'static> {
    table: &'static [Variable<Q>],
    value_references: &'a [u32],
}

impl<Q> CheckedVariables<'_, Q> {
    /// The variables, in the order of the call.
    pub fn iter(&self) -> impl Iterator<Item = &'static Variable<Q>> + '_ {
        let table = self.table;
        self.value_references
            .iter()
            .map(move |&value_reference| &table[value_reference as usize])
    }

    pub fn len(&self) -> usize {
        self.value_references.len()
    }

    pub fn is_empty(&self) -> bool {
        self.value_references.is_empty()
    }
}

/// One instance of an FMU.
#[derive(Debug)]
pub struct Instance<M> {
    pub logger: Logger,
    pub state: MachineState,
    experiment: Experiment,
    model: M,
}

impl<M: Model> Instance<M> {
    pub fn new(logger: Logger) -> Self {
        Instance {
            logger,
            state: MachineState::Instantiated,
            experiment: Experiment::default(),
            model: M::new(),
        }
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    /// `fmi2Reset`: start values and state, as after `fmi2Instantiate`.
    pub fn reset(&mut self) {
        self.state = MachineState::Instantiated;
        self.experiment = Experiment::default();
        self.model.reset();
    }

    pub fn setup_experiment(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), CallError> {
        self.experiment = Experiment::new(start_time, stop_time)?;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) {
        self.state = MachineState::InitializationMode;
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), CallError> {
        self.model.initialize(&self.experiment)?;
        self.state = MachineState::StepComplete;
        Ok(())
    }

    pub fn terminate(&mut self) {
        self.state = MachineState::Terminated;
    }

    /// The variable of `value_reference`, checked against the type the call uses.
    #[inline]
    fn variable(
        value_reference: u32,
        expected: VariableType,
    ) -> Result<&'static Variable<M::Quantity>, CallError> {
        let variable = variable::by_value_reference(M::info().variables, value_reference)
            .ok_or_else(|| CallError(format!("unknown value reference {value_reference}")))?;
        if !variable.variable_type.is_accessed_as(expected) {
            return Err(CallError(format!(
                "variable {} (value reference {value_reference}) is of type {:?}, not {:?}",
                variable.name, variable.variable_type, expected
            )));
        }
        Ok(variable)
    }

    /// `fmi2GetReal` / `fmi2GetInteger` (as f64). On an error the values are undefined, as
    /// FMI 2.0 has it.
    pub fn get(
        &mut self,
        value_references: &[u32],
        expected: VariableType,
        values: &mut [f64],
    ) -> Result<(), CallError> {
        for &value_reference in value_references {
            Self::variable(value_reference, expected)?;
        }
        let variables = CheckedVariables {
            table: M::info().variables,
            value_references,
        };
        self.model.get(&self.experiment, &variables, values)
    }

    /// `fmi2SetReal` / `fmi2SetInteger`: every value is checked first; on any error
    /// nothing is applied.
    pub fn set(
        &mut self,
        value_references: &[u32],
        expected: VariableType,
        values: &[f64],
    ) -> Result<(), CallError> {
        let stepping = matches!(self.state, MachineState::StepComplete);
        let mut changes = Vec::with_capacity(value_references.len());
        for (&value_reference, &value) in value_references.iter().zip(values) {
            let variable = Self::variable(value_reference, expected)?;
            if !variable.is_settable() {
                return Err(CallError(format!(
                    "variable {} is an {} and cannot be set",
                    variable.name,
                    variable.causality.as_str()
                )));
            }
            if stepping
                && variable.causality == Causality::Parameter
                && variable.variability != Variability::Tunable
            {
                return Err(CallError(format!(
                    "{} is a fixed parameter: it can only be set before fmi2ExitInitializationMode",
                    variable.name
                )));
            }
            changes.push((variable, value));
        }
        self.model.set(&changes, stepping)
    }

    /// `fmi2DoStep`.
    pub fn do_step(&mut self, communication_point: f64, step_size: f64) -> Result<(), CallError> {
        let current = self
            .model
            .time()
            .ok_or_else(|| CallError("no simulation is running".into()))?;
        if !communication_point.is_finite() || !step_size.is_finite() {
            return Err(CallError(format!(
                "currentCommunicationPoint {communication_point} and communicationStepSize {step_size} must be finite"
            )));
        }
        if step_size <= 0.0 {
            return Err(CallError(format!(
                "communicationStepSize {step_size} must be greater than zero"
            )));
        }
        if (communication_point - current).abs() > self.model.time_tolerance(current) {
            return Err(CallError(format!(
                "currentCommunicationPoint {communication_point} does not match the FMU's time {current}"
            )));
        }
        let target = communication_point + step_size;
        if let Some(stop_time) = self.experiment.stop_time {
            if target > stop_time + self.model.time_tolerance(stop_time) {
                return Err(CallError(format!(
                    "the step to t = {target} s would pass the stop time {stop_time} s"
                )));
            }
        }
        self.model.do_step(target, &self.logger)
    }

    /// The time of the last completed step (`fmi2LastSuccessfulTime`).
    pub fn time(&self) -> f64 {
        self.model.time().unwrap_or(self.experiment.start_time)
    }

    pub fn save(&self) -> SavedState<M> {
        SavedState {
            machine_state: self.state,
            experiment: self.experiment,
            model: self.model.clone(),
        }
    }

    pub fn restore(&mut self, saved: &SavedState<M>) {
        self.state = saved.machine_state;
        self.experiment = saved.experiment;
        self.model = saved.model.clone();
    }

    pub fn log_error(&self, message: &str) {
        self.logger.log(Category::Error, message);
    }

    pub fn log_call(&self, function: &str) {
        if self.logger.is_enabled(Category::Calls) {
            self.logger.log(Category::Calls, function);
        }
    }
}
