//! One FMU instance: the FMI 2.0 Co-Simulation state machine around a [`Simulation`].
//! Nothing here knows about C pointers; `exports` converts the arguments.

use crate::model::{Parameters, Simulation};
use crate::variables::{self, Causality, Quantity, Variability, VariableType};

use super::logger::{Category, Logger};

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

    pub fn bit(self) -> u8 {
        1 << (self as u8)
    }

    fn from_index(index: u8) -> Option<MachineState> {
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

/// What `fmi2GetFMUstate` saves and `fmi2SetFMUstate` restores.
#[derive(Debug, Clone)]
pub struct SavedState {
    machine_state: MachineState,
    experiment: Experiment,
    parameters: Parameters,
    simulation: Option<Simulation>,
}

const SAVED_STATE_TAG: &[u8; 8] = b"SEATFMU1";

impl SavedState {
    /// Bytes: the tag, the machine state, the experiment, a flag for a running
    /// simulation, then the simulation (or, before initialisation, one at rest built from
    /// the parameters, which carries them).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut bytes = SAVED_STATE_TAG.to_vec();
        bytes.push(self.machine_state as u8);
        bytes.extend_from_slice(&self.experiment.start_time.to_le_bytes());
        bytes.push(u8::from(self.experiment.stop_time.is_some()));
        bytes.extend_from_slice(&self.experiment.stop_time.unwrap_or(0.0).to_le_bytes());
        bytes.push(u8::from(self.simulation.is_some()));
        let simulation_bytes = match &self.simulation {
            Some(simulation) => simulation.to_bytes(),
            None => Simulation::new(self.parameters, 0.0)
                .map(|simulation| simulation.to_bytes())
                .unwrap_or_default(),
        };
        bytes.extend_from_slice(&simulation_bytes);
        bytes
    }

    /// The state saved in `bytes`, refused unless it is one that [`SavedState::to_bytes`]
    /// could have written: flags of 0 or 1, an experiment that `fmi2SetupExperiment` accepts,
    /// a running simulation exactly when the machine state has one (started at the
    /// experiment's start time, not past its stop time), otherwise the one at rest that
    /// carries the parameters; the simulation itself is checked by [`Simulation::from_bytes`].
    pub fn from_bytes(bytes: &[u8]) -> Result<SavedState, CallError> {
        const HEADER: usize = 8 + 1 + 8 + 1 + 8 + 1;
        if bytes.len() < HEADER || &bytes[..8] != SAVED_STATE_TAG {
            return Err(CallError(
                "the bytes are not a serialized state of this FMU".into(),
            ));
        }
        let real = |offset: usize| {
            f64::from_le_bytes(bytes[offset..offset + 8].try_into().expect("8 bytes"))
        };
        let flag = |offset: usize, what: &str| match bytes[offset] {
            0 => Ok(false),
            1 => Ok(true),
            other => Err(CallError(format!(
                "the flag {what} of the serialized state is {other}, not 0 or 1"
            ))),
        };
        let machine_state = MachineState::from_index(bytes[8]).ok_or_else(|| {
            CallError(format!(
                "unknown machine state {} in the serialized state",
                bytes[8]
            ))
        })?;
        let start_time = real(9);
        let stop_time = match flag(17, "stopTimeDefined")? {
            true => Some(real(18)),
            false if real(18).to_bits() == 0 => None,
            false => {
                return Err(CallError(format!(
                    "the serialized state has no stop time but {} in its place",
                    real(18)
                )))
            }
        };
        let running = flag(26, "for a running simulation")?;
        let experiment = Experiment::new(start_time, stop_time).map_err(|error| {
            CallError(format!("the serialized experiment is invalid: {}", error.0))
        })?;
        let has_simulation = match machine_state {
            MachineState::Instantiated | MachineState::InitializationMode => Some(false),
            MachineState::StepComplete | MachineState::Terminated => Some(true),
            MachineState::Error => None,
        };
        if has_simulation.is_some_and(|expected| expected != running) {
            return Err(CallError(format!(
                "a serialized state in {} {} a running simulation",
                machine_state.name(),
                if running { "cannot have" } else { "must have" }
            )));
        }
        let simulation = Simulation::from_bytes(&bytes[HEADER..])?;
        if running {
            if simulation.start_time().to_bits() != start_time.to_bits() {
                return Err(CallError(format!(
                    "the serialized simulation starts at t = {} s, its experiment at \
                     {start_time} s",
                    simulation.start_time()
                )));
            }
            if let Some(stop_time) = stop_time {
                if simulation.time() > stop_time + simulation.time_tolerance(stop_time) {
                    return Err(CallError(format!(
                        "the serialized simulation is at t = {} s, past the stop time \
                         {stop_time} s",
                        simulation.time()
                    )));
                }
            }
        } else if !(simulation.start_time() == 0.0 && simulation.is_at_rest_at_start()) {
            return Err(CallError(
                "the serialized state has no running simulation, so its simulation must be the \
                 one at rest at t = 0 that carries the parameters"
                    .into(),
            ));
        }
        Ok(SavedState {
            machine_state,
            experiment,
            parameters: *simulation.parameters(),
            simulation: running.then_some(simulation),
        })
    }
}

/// One instance of the FMU.
#[derive(Debug)]
pub struct Instance {
    pub logger: Logger,
    pub state: MachineState,
    experiment: Experiment,
    /// The parameters as set; applied to the simulation at initialisation, and, for tunable
    /// ones, whenever they are set while stepping.
    parameters: Parameters,
    simulation: Option<Simulation>,
    /// The last half-car road profile, kept across runs of the same seed and class.
    road: Option<std::sync::Arc<crate::model::road::RoadProfile>>,
}

impl Instance {
    pub fn new(logger: Logger) -> Self {
        Instance {
            logger,
            state: MachineState::Instantiated,
            experiment: Experiment::default(),
            parameters: Parameters::default(),
            simulation: None,
            road: None,
        }
    }

    /// `fmi2Reset`: start values and state, as after `fmi2Instantiate`.
    pub fn reset(&mut self) {
        self.state = MachineState::Instantiated;
        self.experiment = Experiment::default();
        self.parameters = Parameters::default();
        self.simulation = None;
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
        let simulation = Simulation::with_road(
            self.parameters,
            self.experiment.start_time,
            self.road.clone(),
        )?;
        self.road = simulation.road_profile().or(self.road.take());
        self.simulation = Some(simulation);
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
    ) -> Result<&'static variables::Variable, CallError> {
        let variable = variables::by_value_reference(value_reference)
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
        let parameters = &self.parameters;
        let Some(simulation) = &mut self.simulation else {
            // Before initialisation ends: outputs of the system at rest, as set up so far.
            let mut at_rest = Simulation::with_road(
                self.parameters,
                self.experiment.start_time,
                self.road.clone(),
            )?;
            return read(parameters, &mut at_rest, value_references, expected, values);
        };
        read(parameters, simulation, value_references, expected, values)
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
        let mut parameters = self.parameters;
        for (&value_reference, &value) in value_references.iter().zip(values) {
            let variable = Self::variable(value_reference, expected)?;
            let parameter = match (variable.causality, variable.quantity) {
                (Causality::Parameter, Quantity::Parameter(parameter)) => parameter,
                _ => {
                    return Err(CallError(format!(
                        "variable {} is an {} and cannot be set",
                        variable.name,
                        variable.causality.as_str()
                    )))
                }
            };
            if stepping && variable.variability != Variability::Tunable {
                return Err(CallError(format!(
                    "{} is a fixed parameter: it can only be set before fmi2ExitInitializationMode",
                    variable.name
                )));
            }
            parameters.set(parameter, value)?;
        }
        if let Some(simulation) = &mut self.simulation {
            simulation.set_parameters(parameters)?;
        }
        self.parameters = parameters;
        Ok(())
    }

    /// `fmi2DoStep`.
    pub fn do_step(&mut self, communication_point: f64, step_size: f64) -> Result<(), CallError> {
        let simulation = self
            .simulation
            .as_mut()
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
        let current = simulation.time();
        if (communication_point - current).abs() > simulation.time_tolerance(current) {
            return Err(CallError(format!(
                "currentCommunicationPoint {communication_point} does not match the FMU's time {current}"
            )));
        }
        let target = communication_point + step_size;
        if let Some(stop_time) = self.experiment.stop_time {
            if target > stop_time + simulation.time_tolerance(stop_time) {
                return Err(CallError(format!(
                    "the step to t = {target} s would pass the stop time {stop_time} s"
                )));
            }
        }
        let before = simulation.airborne_steps().total;
        simulation.advance_to(target)?;
        let after = simulation.airborne_steps().total;
        for (wheel, name) in ["front", "rear"].into_iter().enumerate() {
            if before[wheel] == 0 && after[wheel] > 0 {
                self.logger.log(
                    Category::Warning,
                    &format!(
                        "the {name} tyre left the road before t = {} s: the half-car is \
                         nonlinear from there, and an ISO 8608 road this rough at this speed \
                         throws the machine (see {name}_contact_loss_fraction)",
                        crate::model::simulation::number(target)
                    ),
                );
            }
        }
        Ok(())
    }

    /// The time of the last completed step (`fmi2LastSuccessfulTime`).
    pub fn time(&self) -> f64 {
        self.simulation
            .as_ref()
            .map_or(self.experiment.start_time, Simulation::time)
    }

    pub fn save(&self) -> SavedState {
        SavedState {
            machine_state: self.state,
            experiment: self.experiment,
            parameters: self.parameters,
            simulation: self.simulation.clone(),
        }
    }

    pub fn restore(&mut self, saved: &SavedState) {
        self.state = saved.machine_state;
        self.experiment = saved.experiment;
        self.parameters = saved.parameters;
        self.simulation = saved.simulation.clone();
    }

    pub fn log_error(&self, message: &str) {
        self.logger.log(Category::Error, message);
    }

    pub fn log_call(&self, function: &str) {
        if self.logger.is_enabled(Category::Calls) {
            self.logger.log(Category::Calls, function);
        }
    }

    /// The tunable parameter check used by the tests of this module.
    #[cfg(test)]
    fn parameter(&self, parameter: crate::model::ParameterId) -> f64 {
        self.parameters.get(parameter)
    }
}

/// The values of `value_references`, each checked to be a variable of type `expected`.
fn read(
    parameters: &Parameters,
    simulation: &mut Simulation,
    value_references: &[u32],
    expected: VariableType,
    values: &mut [f64],
) -> Result<(), CallError> {
    for (slot, &value_reference) in values.iter_mut().zip(value_references) {
        let variable = Instance::variable(value_reference, expected)?;
        *slot = value_of(parameters, simulation, variable.quantity);
    }
    Ok(())
}

/// One value. Kept out of line: inlined into the loop above, the compiler loads every
/// parameter before the first iteration, which costs more than the call for the usual one
/// or few references.
#[inline(never)]
fn value_of(parameters: &Parameters, simulation: &mut Simulation, quantity: Quantity) -> f64 {
    match quantity {
        Quantity::Parameter(parameter) => parameters.get(parameter),
        Quantity::Time => simulation.time(),
        Quantity::Output(output) => simulation.output(output),
        Quantity::Static(deflection) => deflection.value(simulation.static_deflections()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::ParameterId;
    use std::ffi::CString;

    fn instance() -> Instance {
        Instance::new(Logger::new(
            None,
            std::ptr::null_mut(),
            CString::new("test").unwrap(),
            false,
        ))
    }

    fn reference(name: &str) -> u32 {
        variables::by_name(name).unwrap().0
    }

    #[test]
    fn a_refused_value_applies_nothing() {
        let mut instance = instance();
        let references = [reference("k2"), reference("m2")];
        let error = instance
            .set(&references, VariableType::Real, &[5000.0, -1.0])
            .unwrap_err();
        assert!(error.0.contains("m2"), "{}", error.0);
        assert_eq!(instance.parameter(ParameterId::SeatStiffness), 10_000.0);
    }

    #[test]
    fn fixed_parameters_are_refused_while_stepping_and_tunable_ones_accepted() {
        let mut instance = instance();
        instance.enter_initialization_mode();
        instance.exit_initialization_mode().unwrap();
        let error = instance
            .set(&[reference("m2")], VariableType::Real, &[50.0])
            .unwrap_err();
        assert!(error.0.contains("fixed"), "{}", error.0);
        instance
            .set(&[reference("c2")], VariableType::Real, &[600.0])
            .unwrap();
        assert_eq!(instance.parameter(ParameterId::SeatDamping), 600.0);
    }

    #[test]
    fn saved_state_round_trips_through_bytes() {
        let mut instance = instance();
        instance.setup_experiment(0.0, Some(10.0)).unwrap();
        instance.enter_initialization_mode();
        instance.exit_initialization_mode().unwrap();
        instance.do_step(0.0, 0.5).unwrap();
        let saved = SavedState::from_bytes(&instance.save().to_bytes()).unwrap();
        instance.do_step(0.5, 0.5).unwrap();
        let mut expected = [0.0];
        instance
            .get(
                &[reference("seat_acceleration")],
                VariableType::Real,
                &mut expected,
            )
            .unwrap();
        instance.restore(&saved);
        instance.do_step(0.5, 0.5).unwrap();
        let mut restored = [0.0];
        instance
            .get(
                &[reference("seat_acceleration")],
                VariableType::Real,
                &mut restored,
            )
            .unwrap();
        assert_eq!(expected[0].to_bits(), restored[0].to_bits());
    }
}
