//! The seat–harvester model as a [`Model`] of the export layer: its values, its step, its
//! state as bytes. The C boundary, the state machine and the checks of every call are the
//! layer's.

use fmi2_export::state_bytes::{optional_real_at, push_optional_real, real_at};
use fmi2_export::{
    CallError, Category, CheckedVariables, Experiment, Logger, MachineState, Model, ModelInfo,
};

use crate::model::road::RoadCache;
use crate::model::{ParameterId, Parameters, Simulation};
use crate::variables::{Quantity, Variable};

/// The model of one instance.
#[derive(Debug, Clone)]
pub struct SeatFmu {
    /// The parameters as set; applied to the simulation at initialisation, and, for tunable
    /// ones, whenever they are set while stepping.
    parameters: Parameters,
    /// The last value of the input `c2_command`, once it has been set: from then on the
    /// damper has it, bounded to [c2_min, c2_max], in place of c2.
    damper_command: Option<f64>,
    simulation: Option<Simulation>,
    /// The last half-car road profiles, kept across runs of the same seed and class.
    roads: RoadCache,
}

impl SeatFmu {
    /// The parameters the simulation runs with: those set, with the damper's commanded
    /// coefficient in place of c2 once there is one.
    fn effective_parameters(&self) -> Parameters {
        effective(self.parameters, self.damper_command)
    }

    /// The kept road profile of `parameters`'s seed, class and contact length, if any.
    /// The parameter values as set (for the tests).
    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }
}

/// `parameters` with the commanded coefficient, bounded to the damper's range, as c2.
fn effective(mut parameters: Parameters, damper_command: Option<f64>) -> Parameters {
    if let Some(command) = damper_command {
        parameters.seat_damping = command
            .max(parameters.seat_damper_minimum)
            .min(parameters.seat_damper_maximum);
    }
    parameters
}

/// The serialized state's tag (02: the damper command joined).
const STATE_TAG: [u8; 8] = *b"SEATFMU2";

impl Model for SeatFmu {
    type Quantity = Quantity;

    fn info() -> &'static ModelInfo<Quantity> {
        &crate::model_description::INFO
    }

    fn guid() -> &'static str {
        crate::guid()
    }

    fn new() -> Self {
        SeatFmu {
            parameters: Parameters::default(),
            damper_command: None,
            simulation: None,
            roads: RoadCache::default(),
        }
    }

    /// Keeps the road profiles: each depends only on the seed, the class and the contact
    /// length, and is made again only when none kept matches.
    fn reset(&mut self) {
        self.parameters = Parameters::default();
        self.damper_command = None;
        self.simulation = None;
    }

    fn get(
        &mut self,
        experiment: &Experiment,
        variables: &CheckedVariables<'_, Quantity>,
        values: &mut [f64],
    ) -> Result<(), CallError> {
        let parameters = self.parameters;
        let damper_command = self.damper_command;
        let Some(simulation) = &mut self.simulation else {
            // Before initialisation ends: outputs of the system at rest, as set up so far.
            // Its road profile is kept: a master reads the outputs several times while it
            // initialises a system, and the profile takes longer to make than the rest.
            let mut at_rest = Simulation::with_road(
                effective(parameters, damper_command),
                experiment.start_time,
                &self.roads,
            )?;
            for profile in at_rest.road_profiles() {
                self.roads.keep(profile);
            }
            read(&parameters, damper_command, &mut at_rest, variables, values);
            return Ok(());
        };
        read(&parameters, damper_command, simulation, variables, values);
        Ok(())
    }

    fn set(
        &mut self,
        changes: &[(&'static Variable, f64)],
        _stepping: bool,
    ) -> Result<(), CallError> {
        let mut parameters = self.parameters;
        let mut damper_command = self.damper_command;
        for &(variable, value) in changes {
            match variable.quantity {
                Quantity::Parameter(parameter) => parameters.set(parameter, value)?,
                Quantity::DamperCommand => {
                    if !value.is_finite() || value < 0.0 {
                        return Err(CallError(format!(
                            "c2_command must be a finite damping coefficient of at least 0 N.s/m, \
                             not {value}"
                        )));
                    }
                    damper_command = Some(value);
                }
                _ => {
                    return Err(CallError(format!(
                        "variable {} is an {} and cannot be set",
                        variable.name,
                        variable.causality.as_str()
                    )))
                }
            }
        }
        if parameters.seat_damper_minimum > parameters.seat_damper_maximum {
            return Err(CallError(format!(
                "c2_min ({}) must not exceed c2_max ({})",
                parameters.seat_damper_minimum, parameters.seat_damper_maximum
            )));
        }
        let before = self.effective_parameters();
        let after = effective(parameters, damper_command);
        if let Some(simulation) = &mut self.simulation {
            if !same_bits(&before, &after) {
                simulation.set_parameters(after)?;
            }
        }
        self.parameters = parameters;
        self.damper_command = damper_command;
        Ok(())
    }

    fn initialize(&mut self, experiment: &Experiment) -> Result<(), CallError> {
        let simulation = Simulation::with_road(
            self.effective_parameters(),
            experiment.start_time,
            &self.roads,
        )?;
        for profile in simulation.road_profiles() {
            self.roads.keep(profile);
        }
        self.simulation = Some(simulation);
        Ok(())
    }

    fn do_step(&mut self, target: f64, logger: &Logger) -> Result<(), CallError> {
        let simulation = self
            .simulation
            .as_mut()
            .ok_or_else(|| CallError("no simulation is running".into()))?;
        let before = simulation.airborne_steps().total;
        simulation.advance_to(target)?;
        let after = simulation.airborne_steps().total;
        for (wheel, name) in ["front", "rear"].into_iter().enumerate() {
            if before[wheel] == 0 && after[wheel] > 0 {
                logger.log(
                    Category::Warning,
                    &format!(
                        "the {name} tyre left the road before t = {} s: the half-car is \
                         nonlinear from there, and an ISO 8608 road this rough at this speed \
                         throws the machine (see {name}_contact_loss_fraction)",
                        crate::model::simulation_error::number(target)
                    ),
                );
            }
        }
        Ok(())
    }

    fn time(&self) -> Option<f64> {
        self.simulation.as_ref().map(Simulation::time)
    }

    fn time_tolerance(&self, time: f64) -> f64 {
        match &self.simulation {
            Some(simulation) => simulation.time_tolerance(time),
            None => 1e-9 * time.abs().max(1.0),
        }
    }

    const STATE_TAG: [u8; 8] = STATE_TAG;

    /// A flag for a running simulation, then the simulation (or, before initialisation, one
    /// at rest built from the parameters, which carries them), then the damper command (a
    /// flag and the value) and c2 as set.
    fn to_bytes(&self) -> Vec<u8> {
        let mut bytes = vec![u8::from(self.simulation.is_some())];
        let simulation_bytes = match &self.simulation {
            Some(simulation) => simulation.to_bytes(),
            None => Simulation::new(self.effective_parameters(), 0.0)
                .map(|simulation| simulation.to_bytes())
                .unwrap_or_default(),
        };
        bytes.extend_from_slice(&simulation_bytes);
        push_optional_real(&mut bytes, self.damper_command);
        bytes.extend_from_slice(&self.parameters.seat_damping.to_le_bytes());
        bytes
    }

    /// Refused unless [`SeatFmu::to_bytes`] could have written it: a running simulation
    /// exactly when the machine state has one (started at the experiment's start time, not
    /// past its stop time), otherwise the one at rest that carries the parameters; the
    /// simulation itself is checked by [`Simulation::from_bytes`]; the damper command
    /// within its domain and c2 as set within its own, the simulation's c2 the one they give.
    fn from_bytes(
        bytes: &[u8],
        machine_state: MachineState,
        experiment: &Experiment,
    ) -> Result<Self, CallError> {
        const TAIL: usize = 1 + 8 + 8;
        if bytes.len() < 1 + TAIL {
            return Err(CallError(
                "the bytes are not a serialized state of this FMU".into(),
            ));
        }
        let running = match bytes[0] {
            0 => false,
            1 => true,
            other => {
                return Err(CallError(format!(
                "the flag for a running simulation of the serialized state is {other}, not 0 or 1"
            )))
            }
        };
        let has_simulation = machine_state.has_run();
        if has_simulation.is_some_and(|expected| expected != running) {
            return Err(CallError(format!(
                "a serialized state in {} {} a running simulation",
                machine_state.name(),
                if running { "cannot have" } else { "must have" }
            )));
        }
        let (simulation_bytes, tail) = bytes[1..].split_at(bytes.len() - 1 - TAIL);
        let simulation = Simulation::from_bytes(simulation_bytes)?;
        let damper_command = optional_real_at(tail, 0).map_err(|_| {
            CallError("the damper command of the serialized state is malformed".into())
        })?;
        let mut parameters = *simulation.parameters();
        parameters.set(ParameterId::SeatDamping, real_at(tail, 9))?;
        if damper_command.is_some_and(|command| !(command.is_finite() && command >= 0.0)) {
            return Err(CallError(
                "the damper command of the serialized state is not a finite coefficient of at \
                 least 0"
                    .into(),
            ));
        }
        if !same_bits(
            &effective(parameters, damper_command),
            simulation.parameters(),
        ) {
            return Err(CallError(
                "the serialized simulation's c2 is not the one its damper command and c2 give"
                    .into(),
            ));
        }
        let start_time = experiment.start_time;
        if running {
            if simulation.start_time().to_bits() != start_time.to_bits() {
                return Err(CallError(format!(
                    "the serialized simulation starts at t = {} s, its experiment at \
                     {start_time} s",
                    simulation.start_time()
                )));
            }
            if let Some(stop_time) = experiment.stop_time {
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
        Ok(SeatFmu {
            parameters,
            damper_command,
            simulation: running.then_some(simulation),
            roads: RoadCache::default(),
        })
    }
}

/// Whether two parameter sets are the same, bit for bit.
fn same_bits(first: &Parameters, second: &Parameters) -> bool {
    ParameterId::ALL
        .iter()
        .all(|&parameter| first.get(parameter).to_bits() == second.get(parameter).to_bits())
}

/// The values of `variables`.
fn read(
    parameters: &Parameters,
    damper_command: Option<f64>,
    simulation: &mut Simulation,
    variables: &CheckedVariables<'_, Quantity>,
    values: &mut [f64],
) {
    for (slot, variable) in values.iter_mut().zip(variables.iter()) {
        *slot = value_of(parameters, damper_command, simulation, variable.quantity);
    }
}

/// One value. Kept out of line: inlined into the loop above, the compiler loads every
/// parameter before the first iteration, which costs more than the call for the usual one
/// or few references.
#[inline(never)]
fn value_of(
    parameters: &Parameters,
    damper_command: Option<f64>,
    simulation: &mut Simulation,
    quantity: Quantity,
) -> f64 {
    match quantity {
        Quantity::Parameter(parameter) => parameters.get(parameter),
        Quantity::DamperCommand => damper_command.unwrap_or(parameters.seat_damping),
        Quantity::Time => simulation.time(),
        Quantity::Output(output) => simulation.output(output),
        Quantity::Static(deflection) => deflection.value(&simulation.static_deflections()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Output;
    use crate::variables::{self, VariableType};
    use fmi2_export::{Instance, SavedState};

    fn instance() -> Instance<SeatFmu> {
        Instance::new(Logger::without_callback("test"))
    }

    fn reference(name: &str) -> u32 {
        variables::by_name(name).unwrap().0
    }

    fn get(instance: &mut Instance<SeatFmu>, name: &str) -> f64 {
        let mut value = [0.0];
        instance
            .get(&[reference(name)], VariableType::Real, &mut value)
            .unwrap();
        value[0]
    }

    #[test]
    fn a_refused_value_applies_nothing() {
        let mut instance = instance();
        let references = [reference("k2"), reference("m2")];
        let error = instance
            .set(&references, VariableType::Real, &[5000.0, -1.0])
            .unwrap_err();
        assert!(error.0.contains("m2"), "{}", error.0);
        assert_eq!(instance.model().parameters().seat_stiffness, 10_000.0);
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
        assert_eq!(instance.model().parameters().seat_damping, 600.0);
    }

    #[test]
    fn saved_state_round_trips_through_bytes() {
        let mut instance = instance();
        instance.setup_experiment(0.0, Some(10.0)).unwrap();
        instance.enter_initialization_mode();
        instance.exit_initialization_mode().unwrap();
        instance
            .set(&[reference("c2_command")], VariableType::Real, &[1234.0])
            .unwrap();
        instance.do_step(0.0, 0.5).unwrap();
        let saved = SavedState::<SeatFmu>::from_bytes(&instance.save().to_bytes()).unwrap();
        instance.do_step(0.5, 0.5).unwrap();
        let expected = get(&mut instance, "seat_acceleration");
        instance.restore(&saved);
        instance.do_step(0.5, 0.5).unwrap();
        assert_eq!(
            expected.to_bits(),
            get(&mut instance, "seat_acceleration").to_bits()
        );
        assert_eq!(get(&mut instance, "c2"), 400.0, "c2 as set is kept");
    }

    /// The damper with a command equal to c2 runs as the passive seat does, bit for bit;
    /// any other command changes the run, and a command beyond the damper's range acts as
    /// its bound.
    #[test]
    fn the_damper_command_replaces_c2_within_the_damper_range() {
        let run = |command: Option<f64>, model: f64| {
            let mut instance = instance();
            instance
                .set(&[reference("model")], VariableType::Integer, &[model])
                .unwrap();
            instance.enter_initialization_mode();
            instance.exit_initialization_mode().unwrap();
            let mut trace = Vec::new();
            for step in 0..500 {
                if let Some(command) = command {
                    instance
                        .set(&[reference("c2_command")], VariableType::Real, &[command])
                        .unwrap();
                }
                instance.do_step(f64::from(step) * 0.002, 0.002).unwrap();
                trace.push(get(&mut instance, "seat_acceleration").to_bits());
                trace.push(get(&mut instance, "seat_damper_force").to_bits());
            }
            trace
        };
        for model in [1.0, 2.0] {
            let passive = run(None, model);
            assert_eq!(run(Some(400.0), model), passive);
            assert_ne!(run(Some(2000.0), model), passive);
            assert_eq!(run(Some(30_000.0), model), run(Some(20_000.0), model));
            assert_eq!(run(Some(10.0), model), run(Some(100.0), model));
        }
    }

    #[test]
    fn the_damper_force_opposes_the_relative_velocity_with_the_coefficient_in_use() {
        let mut instance = instance();
        instance
            .set(&[reference("model")], VariableType::Integer, &[2.0])
            .unwrap();
        instance.enter_initialization_mode();
        instance.exit_initialization_mode().unwrap();
        instance
            .set(&[reference("c2_command")], VariableType::Real, &[2500.0])
            .unwrap();
        instance.do_step(0.0, 1.0).unwrap();
        let relative =
            get(&mut instance, "seat_velocity") - get(&mut instance, "seat_mount_velocity");
        let force = get(&mut instance, "seat_damper_force");
        assert!(relative.abs() > 1e-6, "{relative}");
        assert!((force + 2500.0 * relative).abs() <= 1e-12 * force.abs().max(1.0));
        // The variable read is the model's damper force output.
        let (_, variable) = variables::by_name("seat_damper_force").unwrap();
        assert!(matches!(
            variable.quantity,
            variables::Quantity::Output(Output::SeatDamperForce)
        ));
    }

    #[test]
    fn a_command_outside_its_domain_is_refused_and_an_empty_range_too() {
        let mut instance = instance();
        for value in [f64::NAN, -1.0, f64::INFINITY] {
            let error = instance
                .set(&[reference("c2_command")], VariableType::Real, &[value])
                .unwrap_err();
            assert!(error.0.contains("c2_command"), "{}", error.0);
        }
        let error = instance
            .set(
                &[reference("c2_min"), reference("c2_max")],
                VariableType::Real,
                &[900.0, 800.0],
            )
            .unwrap_err();
        assert!(error.0.contains("c2_min"), "{}", error.0);
        assert_eq!(instance.model().parameters().seat_damper_minimum, 100.0);
    }
}
