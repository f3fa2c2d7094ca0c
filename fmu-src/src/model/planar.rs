//! Fixed-step RK4 integration of the model on a fixed time grid t_n = t0 + n·Δt, and
//! output at any instant.
//!
//! The grid never moves: time is `t0 + n·Δt` computed from the integer step count, never a
//! sum of steps. A requested instant within a tolerance of a grid point is that grid point.
//! An instant between two grid points t_n < t < t_{n+1} is reached by a separate partial RK4
//! step of length t − t_n from the grid state at t_n; the grid state itself stays at t_n, and
//! the next request continues from there. Outputs at any instant are therefore a function of
//! that instant alone, not of the communication steps that led there.
//!
//! One request takes at most `max_steps_per_call` internal steps: a longer one is refused
//! before any work, so a huge step (or a tiny Δt) cannot make a call run for hours.

use super::dynamics::{LinearSystem, State, FRAME_DISPLACEMENT, PITCH_ANGLE, SEAT_DISPLACEMENT};
use std::sync::Arc;

use super::contact::{AirborneSteps, Contact};
use super::end_stops::EndStops;
use super::excitation::{Excitation, WheelForces, WheelInput};
use super::half_car::{
    contact_of, seat_travel, seat_travel_rate, static_deflections, true_forces, with_contact,
    StaticDeflections,
};
use super::outputs::{Output, Outputs};
use super::parameters::{ModelKind, Parameters, SeatAxes};
use super::propagator::{rk4_staged, rk4_staged_by, Propagator};
use super::road::RoadProfile;
use super::simulation_error::{check_retuning, SimulationError};
use super::snapshot::{SnapshotError, SnapshotParts};
use super::time_grid::{check_start, count_as_real, time_tolerance, Clock};

/// One run of the model.
#[derive(Debug, Clone)]
pub struct PlanarSimulation {
    parameters: Parameters,
    system: LinearSystem,
    excitation: Excitation,
    static_deflections: StaticDeflections,
    start_time: f64,
    /// n of the grid state: it is the state at t0 + n·Δt.
    step_count: u64,
    grid_state: State,
    /// The instant last reached (as requested) and the state there.
    time: f64,
    state: State,
    /// Where the outputs of `time` are evaluated, and the forces there once asked for:
    /// outputs are computed only when asked for.
    point: OutputPoint,
    point_input: Option<WheelInput>,
    /// One grid step as a linear map (derived from the parameters, never serialised).
    propagator: Propagator,
    /// The half-car's tyres (derived from the parameters), and how long each has been off
    /// the road.
    contact: Option<Contact>,
    airborne: AirborneSteps,
    /// The half-car seat's end-stops (derived from the parameters).
    end_stops: Option<EndStops>,
}

/// The instant whose outputs are reported: a grid point (its time t0 + n·Δt) or an instant
/// between grid points, in internal interval `interval`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct OutputPoint {
    time: f64,
    interval: u64,
    on_grid: bool,
}

impl PlanarSimulation {
    /// A run from rest (the half-car: from its static equilibrium) at `start_time`.
    pub fn new(parameters: Parameters, start_time: f64) -> Result<Self, SimulationError> {
        PlanarSimulation::with_road(parameters, start_time, None)
    }

    /// As [`PlanarSimulation::new`], reusing a road profile generated before when it is the one
    /// of these parameters (generating one takes milliseconds; a GA runs thousands of times).
    pub fn with_road(
        parameters: Parameters,
        start_time: f64,
        road: Option<Arc<RoadProfile>>,
    ) -> Result<Self, SimulationError> {
        check_start(&parameters, start_time)?;
        let system = LinearSystem::new(&parameters);
        let static_deflections = static_deflections(&parameters, &system);
        let excitation = Excitation::new(&parameters, start_time, road);
        let propagator = Propagator::new(
            &system,
            parameters.solver_step,
            &excitation.stage_force_map(),
        );
        let mut simulation = PlanarSimulation {
            propagator,
            contact: contact_of(&parameters, &static_deflections),
            airborne: AirborneSteps::default(),
            end_stops: EndStops::new(&parameters),
            excitation,
            system,
            static_deflections,
            parameters,
            start_time,
            step_count: 0,
            grid_state: State::default(),
            time: start_time,
            state: State::default(),
            point: OutputPoint {
                time: start_time,
                interval: 0,
                on_grid: true,
            },
            point_input: None,
        };
        let initial = simulation.initial_state();
        (simulation.grid_state, simulation.state) = (initial, initial);
        simulation.mark_current_output_point();
        Ok(simulation)
    }

    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }

    pub fn system(&self) -> &LinearSystem {
        &self.system
    }

    /// The instant last reached.
    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    pub fn state(&self) -> &State {
        &self.state
    }

    /// One output at the current instant, computed from the state now (nothing else is).
    pub fn output(&mut self, output: Output) -> f64 {
        let displacement = &self.state.displacement;
        let velocity = &self.state.velocity;
        match output {
            Output::SeatDisplacement => displacement[SEAT_DISPLACEMENT],
            Output::SeatVelocity => velocity[SEAT_DISPLACEMENT],
            Output::SeatAcceleration => self.acceleration(SEAT_DISPLACEMENT),
            Output::FrameDisplacement => displacement[FRAME_DISPLACEMENT],
            Output::FrameVelocity => velocity[FRAME_DISPLACEMENT],
            Output::FrameAcceleration => self.acceleration(FRAME_DISPLACEMENT),
            Output::PitchAngle => displacement[PITCH_ANGLE],
            Output::PitchRate => velocity[PITCH_ANGLE],
            Output::PitchAcceleration => self.acceleration(PITCH_ANGLE),
            Output::FrontWheelForce => self.point_forces().front,
            Output::RearWheelForce => self.point_forces().rear,
            Output::SeatTravel => match self.parameters.model {
                ModelKind::Paper => {
                    displacement[SEAT_DISPLACEMENT] - displacement[FRAME_DISPLACEMENT]
                }
                _ => seat_travel(&self.state, self.parameters.seat_position),
            },
            Output::FrontRoadHeight => self.excitation.road_heights(self.point.time)[0],
            Output::RearRoadHeight => self.excitation.road_heights(self.point.time)[1],
            Output::FrontTyreForce => self.tyre_forces()[0],
            Output::RearTyreForce => self.tyre_forces()[1],
            Output::FrontContactLossFraction => self.contact_loss_fraction(0),
            Output::RearContactLossFraction => self.contact_loss_fraction(1),
            Output::FrontLongestAirborneTime => self.longest_airborne_time(0),
            Output::RearLongestAirborneTime => self.longest_airborne_time(1),
            Output::SeatMountVelocity => self.seat_mount_velocity(),
            Output::SeatDamperForce => {
                -self.parameters.seat_damping
                    * (velocity[SEAT_DISPLACEMENT] - self.seat_mount_velocity())
            }
            // A point hs above the pitch axis moves back by hs·θ1 when the nose rises, and an
            // accelerometer tilted nose up by θ1 senses g·θ1 of gravity along its x axis.
            Output::SeatAccelerationX => match self.parameters.model {
                ModelKind::Paper => 0.0,
                _ => {
                    let inertial = -self.parameters.seat_height * self.acceleration(PITCH_ANGLE);
                    match self.parameters.seat_axes {
                        SeatAxes::Inertial => inertial,
                        SeatAxes::Tilting => {
                            inertial
                                + self.parameters.gravity * self.state.displacement[PITCH_ANGLE]
                        }
                    }
                }
            },
            Output::SeatEndStopForce => self.end_stop_force(),
            Output::FloorAccelerationZ => {
                let at = match self.parameters.model {
                    ModelKind::Paper => 0.0,
                    _ => self.parameters.seat_position,
                };
                self.frame_point_acceleration(at)
            }
            Output::DiggingUnitAccelerationZ => {
                self.frame_point_acceleration(self.parameters.digging_unit_position)
            }
            Output::FloorAccelerationX => self.frame_point_fore_aft(self.parameters.floor_height),
            Output::DiggingUnitAccelerationX => {
                self.frame_point_fore_aft(self.parameters.digging_unit_height)
            }
            // What only the full vehicle has.
            Output::FloorAccelerationY
            | Output::DiggingUnitAccelerationY
            | Output::SeatAccelerationY
            | Output::RollAngle
            | Output::RollRate
            | Output::RollAcceleration
            | Output::FrontLeftTyreForce
            | Output::FrontRightTyreForce
            | Output::RearLeftTyreForce
            | Output::RearRightTyreForce
            | Output::FrontLeftContact
            | Output::FrontRightContact
            | Output::RearLeftContact
            | Output::RearRightContact
            | Output::FrontRightRoadHeight
            | Output::RearRightRoadHeight => 0.0,
        }
    }

    /// The vertical acceleration of the frame at `position` ahead of its centre of mass,
    /// z̈1 + x·θ̈1, m/s².
    fn frame_point_acceleration(&mut self, position: f64) -> f64 {
        let heave = self.acceleration(FRAME_DISPLACEMENT);
        heave + position * self.acceleration(PITCH_ANGLE)
    }

    /// The fore-aft acceleration of a frame point `height` above the pitch axis: −h·θ̈1,
    /// with gravity's component g·θ1 when tilting (zero in the paper's model, whose seat
    /// has no fore-aft axis), m/s².
    fn frame_point_fore_aft(&mut self, height: f64) -> f64 {
        if self.parameters.model == ModelKind::Paper {
            return 0.0;
        }
        let inertial = -height * self.acceleration(PITCH_ANGLE);
        match self.parameters.seat_axes {
            SeatAxes::Inertial => inertial,
            SeatAxes::Tilting => {
                inertial + self.parameters.gravity * self.state.displacement[PITCH_ANGLE]
            }
        }
    }

    /// The velocity of the seat damper's lower end: the ground in the paper's model (the
    /// seat sits on the ground through k2 and c2, eqs (7)–(8)), the frame at the seat's
    /// mounting in the half-car.
    fn seat_mount_velocity(&self) -> f64 {
        let velocity = &self.state.velocity;
        match self.parameters.model {
            ModelKind::Paper => 0.0,
            _ => {
                velocity[FRAME_DISPLACEMENT] + self.parameters.seat_position * velocity[PITCH_ANGLE]
            }
        }
    }

    /// The half-car's tyre forces at the current instant (zero for the paper's model).
    fn tyre_forces(&mut self) -> [f64; 2] {
        let input = self.point_input();
        match &self.contact {
            Some(contact) => contact.tyre_forces(&self.state, input),
            None => [0.0, 0.0],
        }
    }

    fn contact_loss_fraction(&self, wheel: usize) -> f64 {
        if self.step_count == 0 {
            0.0
        } else {
            count_as_real(self.airborne.total[wheel]) / count_as_real(self.step_count)
        }
    }

    fn longest_airborne_time(&self, wheel: usize) -> f64 {
        count_as_real(self.airborne.longest[wheel]) * self.parameters.solver_step
    }

    /// How long each tyre has been off the road (grid steps).
    pub fn airborne_steps(&self) -> &AirborneSteps {
        &self.airborne
    }

    /// Every output at the current instant.
    pub fn outputs(&mut self) -> Outputs {
        Outputs::from_fn(|output| self.output(output))
    }

    /// q̈ of one coordinate; the wheel forces are evaluated only for the coordinates they
    /// act on (the frame's, eq (9)). The half-car's are those of its tyres' and end-stops'
    /// true forces (the linear equations' while the tyres press on the road and the seat is
    /// inside its free stroke).
    fn acceleration(&mut self, coordinate: usize) -> f64 {
        let forced = LinearSystem::is_forced(coordinate);
        let forces = if forced {
            self.point_forces()
        } else {
            WheelForces::default()
        };
        let linear = self.system.acceleration_of(coordinate, &self.state, forces);
        if self.contact.is_none() {
            return linear;
        }
        let seat_force = self.end_stop_force();
        let input = self.point_input();
        let effective = match &self.contact {
            Some(contact) if forced => Some(contact.effective_forces(&self.state, input))
                .filter(|effective| *effective != input.forces),
            _ => None,
        };
        if seat_force == 0.0 && effective.is_none() {
            return linear;
        }
        self.system
            .rate_with_seat_force(&self.state, effective.unwrap_or(forces), seat_force)
            .acceleration[coordinate]
    }

    /// The end-stops' force on the seat now, N.
    fn end_stop_force(&self) -> f64 {
        match &self.end_stops {
            None => 0.0,
            Some(stops) => stops.force(
                seat_travel(&self.state, self.parameters.seat_position),
                seat_travel_rate(&self.state, self.parameters.seat_position),
            ),
        }
    }

    /// The wheel forces at the current instant: the sinusoid at that instant, the random
    /// value of its interval.
    fn point_forces(&mut self) -> WheelForces {
        self.point_input().forces
    }

    /// The excitation's input at the current instant.
    fn point_input(&mut self) -> WheelInput {
        if let Some(input) = self.point_input {
            return input;
        }
        let OutputPoint {
            time,
            interval,
            on_grid,
        } = self.point;
        let input = self.excitation.input_at(time, interval, on_grid);
        self.point_input = Some(input);
        input
    }

    /// Whether the run is still where [`PlanarSimulation::new`] put it: at its start time in its
    /// initial state (see [`PlanarSimulation::initial_state`]).
    pub fn is_at_rest_at_start(&self) -> bool {
        let initial = self.initial_state();
        self.step_count == 0
            && self.time == self.start_time
            && self.grid_state == initial
            && self.state == initial
    }

    /// Where a run starts: the paper's model at rest; the half-car in its static equilibrium
    /// on the road heights under its wheels at t0, moving with it (the equilibrium's rate of
    /// change as the wheels roll on), so that the road at t0 is not a step input.
    pub fn initial_state(&self) -> State {
        match &self.excitation {
            Excitation::Terrain(_) => State::default(),
            Excitation::Road(road) => {
                let (heights, rates) = road.start_forces();
                let solve = |forces: WheelForces| {
                    self.system
                        .stiffness
                        .lu()
                        .solve(&self.system.force_vector(forces))
                        .unwrap_or_default()
                };
                State {
                    displacement: solve(heights),
                    velocity: solve(rates),
                }
            }
        }
    }

    pub fn static_deflections(&self) -> &StaticDeflections {
        &self.static_deflections
    }

    /// The half-car's road profile, to hand to the next run of the same seed and class.
    pub fn road_profile(&self) -> Option<Arc<RoadProfile>> {
        self.excitation.road_profile()
    }

    /// Changes parameters during a run. Only tunable parameters may differ from the current
    /// ones; they act from the current grid point t_n on (at most one Δt before the current
    /// instant when it lies between grid points).
    pub fn set_parameters(&mut self, parameters: Parameters) -> Result<(), SimulationError> {
        check_retuning(&self.parameters, &parameters)?;
        self.parameters = parameters;
        self.system = LinearSystem::new(&parameters);
        self.excitation.retune(&parameters);
        self.propagator = Propagator::new(
            &self.system,
            parameters.solver_step,
            &self.excitation.stage_force_map(),
        );
        self.static_deflections = static_deflections(&parameters, &self.system);
        self.contact = contact_of(&parameters, &self.static_deflections);
        self.end_stops = EndStops::new(&parameters);
        self.mark_current_output_point();
        Ok(())
    }

    /// The tolerance within which two instants are the same: importers send communication
    /// points that differ from ours by a few ULPs.
    pub fn time_tolerance(&self, time: f64) -> f64 {
        time_tolerance(self.parameters.solver_step, self.start_time, time)
    }

    fn grid_time(&self, step_count: u64) -> f64 {
        self.clock().grid_time(step_count)
    }

    fn clock(&self) -> Clock {
        Clock {
            start_time: self.start_time,
            solver_step: self.parameters.solver_step,
            step_count: self.step_count,
        }
    }

    /// Advances to `target` (s). See the module documentation for off-grid instants.
    pub fn advance_to(&mut self, target: f64) -> Result<(), SimulationError> {
        let (target_step, on_grid) =
            self.clock()
                .target_step(self.time, target, self.parameters.max_steps_per_call)?;
        let (mut state, mut step_count) = (self.grid_state, self.step_count);
        while step_count < target_step {
            state = self.grid_step(state, step_count);
            step_count += 1;
            if !state.is_finite() {
                (self.grid_state, self.step_count) = (state, step_count);
                return Err(SimulationError::NonFiniteState {
                    time: self.grid_time(step_count),
                });
            }
        }
        (self.grid_state, self.step_count) = (state, step_count);
        self.state = if on_grid {
            state
        } else {
            let grid_time = self.grid_time(self.step_count);
            self.rk4_step(
                self.grid_state,
                grid_time,
                target,
                target - grid_time,
                self.step_count,
            )
        };
        if !self.state.is_finite() {
            return Err(SimulationError::NonFiniteState { time: target });
        }
        self.time = target;
        let output_time = if on_grid {
            self.grid_time(self.step_count)
        } else {
            target
        };
        self.mark_output_point(output_time, self.step_count, on_grid);
        Ok(())
    }

    /// One full step from grid point n to n + 1, by the propagator.
    #[inline]
    fn grid_step(&mut self, state: State, step_count: u64) -> State {
        match &mut self.excitation {
            Excitation::Terrain(terrain) => self
                .propagator
                .step_reduced(&state, terrain.grid_step_values(step_count)),
            Excitation::Road(road) => {
                let inputs = road.grid_stage_inputs(step_count);
                let linear = self
                    .propagator
                    .step(&state, inputs.map(|input| input.forces));
                match &self.contact {
                    None => linear,
                    Some(contact) => with_contact(
                        &self.system,
                        (contact, self.end_stops.as_ref()),
                        &mut self.airborne,
                        (state, linear),
                        inputs,
                        (self.parameters.solver_step, self.parameters.seat_position),
                    ),
                }
            }
        }
    }

    /// The same step stage by stage, the tyres' contact checked at every stage (the reference
    /// of the propagator).
    #[cfg(test)]
    fn grid_step_staged(&mut self, state: State, step_count: u64) -> State {
        let inputs = self.excitation.grid_stage_inputs(step_count);
        self.staged_step(state, inputs, self.parameters.solver_step)
    }

    /// The classical RK4 step of length `step` from `start` to `end`, with the forcing at the
    /// stage instants; the random force is that of interval `interval`.
    fn rk4_step(&mut self, state: State, start: f64, end: f64, step: f64, interval: u64) -> State {
        let inputs = self.excitation.stage_inputs(start, end, step, interval);
        self.staged_step(state, inputs, step)
    }

    /// The RK4 step of length `step` stage by stage, the half-car's tyres' contact checked at
    /// every stage.
    fn staged_step(&self, state: State, inputs: [WheelInput; 3], step: f64) -> State {
        match &self.contact {
            None => rk4_staged(&self.system, state, inputs.map(|input| input.forces), step),
            Some(contact) => rk4_staged_by(&self.system, state, inputs, step, |state, input| {
                true_forces(
                    contact,
                    self.end_stops.as_ref(),
                    state,
                    input,
                    self.parameters.seat_position,
                )
            }),
        }
    }

    pub(super) fn snapshot_parts(&self) -> SnapshotParts {
        SnapshotParts {
            parameters: self.parameters,
            start_time: self.start_time,
            step_count: self.step_count,
            grid_state: self.grid_state,
            time: self.time,
            state: self.state,
            airborne: self.airborne,
        }
    }

    /// The run of a decoded snapshot, after checking that its parts are those of a run: valid
    /// parameters, a start time whose grid resolves Δt, a time on the grid point of the step
    /// count or between it and the next (the grid state equal to the state on a grid point).
    /// The checks come first and cost nothing; only then is the excitation built (for the
    /// half-car, its road profile: milliseconds). Nothing is replayed.
    pub(super) fn from_snapshot_parts(
        parts: SnapshotParts,
    ) -> Result<PlanarSimulation, SnapshotError> {
        let mut simulation = PlanarSimulation::new(parts.parameters, parts.start_time)
            .map_err(|error| SnapshotError::Invalid(error.to_string()))?;
        simulation.step_count = parts.step_count;
        simulation.grid_state = parts.grid_state;
        simulation.time = parts.time;
        simulation.state = parts.state;
        simulation.airborne = parts.airborne;
        simulation.mark_current_output_point();
        Ok(simulation)
    }

    /// The output point of the current instant, wherever it lies.
    fn mark_current_output_point(&mut self) {
        let (step, on_grid) = self
            .clock()
            .grid_position(self.time, self.time_tolerance(self.time));
        let time = if on_grid {
            self.grid_time(step)
        } else {
            self.time
        };
        self.mark_output_point(time, step, on_grid);
    }

    /// The outputs are those of `time`, which lies in internal interval `interval`
    /// (`on_grid`: `time` is its grid point); they are evaluated when asked for.
    fn mark_output_point(&mut self, time: f64, interval: u64, on_grid: bool) {
        self.point = OutputPoint {
            time,
            interval,
            on_grid,
        };
        self.point_input = None;
    }
}

#[cfg(test)]
mod tests {
    use super::super::propagator::to_vector;
    use super::*;

    /// The largest difference between the propagator's and the staged RK4's trajectories
    /// (each run on its own from rest) at every grid point of `steps` steps, per component
    /// relative to its max |x| over the run.
    fn largest_relative_difference(parameters: Parameters, steps: u64) -> f64 {
        let mut propagated = PlanarSimulation::new(parameters, 0.0).unwrap();
        let mut staged = propagated.clone();
        let mut scale = [0.0f64; 6];
        let mut difference = [0.0f64; 6];
        let mut state = State::default();
        let mut reference = State::default();
        for n in 0..steps {
            state = propagated.grid_step(state, n);
            reference = staged.grid_step_staged(reference, n);
            let (a, b) = (to_vector(&state), to_vector(&reference));
            for i in 0..6 {
                scale[i] = scale[i].max(b[i].abs());
                difference[i] = difference[i].max((a[i] - b[i]).abs());
            }
        }
        (0..6)
            .filter(|&i| scale[i] > 0.0)
            .map(|i| difference[i] / scale[i])
            .fold(0.0, f64::max)
    }

    fn assert_agrees_within(name: &str, parameters: Parameters, tolerance: f64) {
        let steps = (10.0 / parameters.solver_step).round() as u64;
        let relative = largest_relative_difference(parameters, steps);
        eprintln!("{name}: propagator vs staged RK4, largest relative difference {relative:e}");
        assert!(relative <= tolerance, "{name}: {relative:e}");
    }

    #[test]
    fn the_propagator_agrees_with_the_staged_rk4() {
        // Measured: 7.2e-15 (paper), 1.9e-14 (half-car in contact), 1.1e-12 (class H losing
        // contact); each allowed under three times that.
        let (paper, half_car, losing_contact) = (2e-14, 5e-14, 3e-12);
        assert_agrees_within("paper, defaults", Parameters::default(), paper);
        assert_agrees_within(
            "paper, Table III",
            Parameters {
                seat_mass: 40.05,
                seat_stiffness: 18726.12,
                seat_damping: 19940.50,
                travel_speed: 2.48,
                ..Parameters::default()
            },
            paper,
        );
        for road_class in [1, 3] {
            assert_agrees_within(
                &format!("half_car, class {road_class}"),
                Parameters {
                    model: ModelKind::HalfCar,
                    road_class,
                    ..Parameters::default()
                },
                half_car,
            );
        }
        // Class H loses contact: the grid steps that do are taken stage by stage in both, but
        // a step whose ends are in contact and a middle stage is not is the linear map in the
        // propagated run only (a loss of contact shorter than a step, not seen). The seat's
        // end-stops are left out here: they are checked on their own below.
        let class_h = Parameters {
            model: ModelKind::HalfCar,
            road_class: 8,
            end_stop_stiffness: 0.0,
            ..Parameters::default()
        };
        let mut run = PlanarSimulation::new(class_h, 0.0).unwrap();
        run.advance_to(10.0).unwrap();
        assert!(run.output(Output::RearContactLossFraction) > 0.0);
        assert_agrees_within("half_car, class 8, losing contact", class_h, losing_contact);
    }

    /// Lifted well above its static equilibrium and let go, the half-car leaves the road:
    /// both tyre forces are zero, so the centre of mass of frame and seat falls freely,
    /// z(t) = z(0) − g t²/2 (RK4 is exact for it), until a tyre touches down.
    #[test]
    fn a_half_car_let_go_above_the_road_falls_freely_until_a_tyre_touches_down() {
        let parameters = Parameters {
            model: ModelKind::HalfCar,
            road_class: 1,
            ..Parameters::default()
        };
        let mut simulation = PlanarSimulation::new(parameters, 0.0).unwrap();
        let lift = 0.3;
        let lifted = State {
            displacement: nalgebra::Vector3::new(lift, 0.0, lift),
            velocity: nalgebra::Vector3::zeros(),
        };
        (simulation.grid_state, simulation.state) = (lifted, lifted);
        let (m1, m2) = (parameters.frame_mass, parameters.seat_mass);
        let centre = |state: &State| {
            (m1 * state.displacement[FRAME_DISPLACEMENT]
                + m2 * state.displacement[SEAT_DISPLACEMENT])
                / (m1 + m2)
        };
        let mut airborne_steps = 0;
        for n in 1..=400u32 {
            let time = f64::from(n) * parameters.solver_step;
            simulation.advance_to(time).unwrap();
            let forces = [
                simulation.output(Output::FrontTyreForce),
                simulation.output(Output::RearTyreForce),
            ];
            if forces.iter().any(|&force| force > 0.0) {
                break;
            }
            airborne_steps = n;
            let expected = lift - 0.5 * parameters.gravity * time * time;
            let error = (centre(simulation.state()) - expected).abs();
            assert!(error < 1e-12, "t = {time} s: error {error:e} m");
        }
        // A tyre touches down once the frame has fallen 0.3 m less the tyre's static
        // deflection (the larger one first; the frame pitches a little meanwhile): ~0.23 s.
        let deflections = simulation.static_deflections();
        let fall = lift - deflections.front_tyre.max(deflections.rear_tyre);
        let expected_steps = (2.0 * fall / parameters.gravity).sqrt() / parameters.solver_step;
        assert!(
            (f64::from(airborne_steps) - expected_steps).abs() < 0.1 * expected_steps,
            "airborne for {airborne_steps} steps, about {expected_steps:.0} expected"
        );
        let longest = simulation.output(Output::FrontLongestAirborneTime);
        assert!(longest >= f64::from(airborne_steps) * parameters.solver_step - 1e-12);
        assert!(simulation.output(Output::FrontContactLossFraction) > 0.9);
    }

    /// On a rough road at speed the rear tyre of the half-car leaves the road part of the
    /// time (its dynamic force's r.m.s. exceeds a third of its static load); on a smooth road
    /// at the paper's speed it never does. In contact, the tyre force's mean is its static
    /// load.
    #[test]
    fn tyres_leave_a_rough_road_at_speed_and_never_a_smooth_one() {
        let run = |road_class: u8, travel_speed: f64| {
            let parameters = Parameters {
                model: ModelKind::HalfCar,
                road_class,
                travel_speed,
                ..Parameters::default()
            };
            let mut simulation = PlanarSimulation::new(parameters, 0.0).unwrap();
            let mut rear_force_sum = 0.0;
            let steps = 30_000u32;
            for n in 1..=steps {
                simulation
                    .advance_to(f64::from(n) * parameters.solver_step)
                    .unwrap();
                rear_force_sum += simulation.output(Output::RearTyreForce);
            }
            (
                simulation.output(Output::FrontContactLossFraction),
                simulation.output(Output::RearContactLossFraction),
                rear_force_sum / f64::from(steps),
                simulation.static_deflections().rear_tyre * parameters.rear_tyre_stiffness,
            )
        };
        let (front, rear, mean, static_load) = run(2, 5.0 / 3.6);
        assert_eq!((front, rear), (0.0, 0.0));
        assert!(
            (mean - static_load).abs() < 0.01 * static_load,
            "{mean} N against {static_load} N"
        );
        let (_, rear, _, _) = run(6, 2.5);
        assert!(
            rear > 0.01 && rear < 0.5,
            "class F at 2.5 m/s: rear off {rear}"
        );
    }

    #[test]
    fn the_propagator_is_recomputed_on_a_parameter_change() {
        let mut simulation = PlanarSimulation::new(Parameters::default(), 0.0).unwrap();
        simulation.advance_to(1.0).unwrap();
        let changed = Parameters {
            seat_stiffness: 2.0 * Parameters::default().seat_stiffness,
            ..Parameters::default()
        };
        simulation.set_parameters(changed).unwrap();
        let fresh = LinearSystem::new(&changed);
        let excitation = Excitation::new(&changed, 0.0, None);
        assert_eq!(
            simulation.propagator,
            Propagator::new(&fresh, changed.solver_step, &excitation.stage_force_map())
        );
    }
}
