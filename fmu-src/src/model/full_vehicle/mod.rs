//! The full vehicle: the frame's heave, pitch and roll on four tyres over two wheel tracks,
//! the seat suspended on the frame, integrated by classical RK4 on the same fixed grid as
//! the other models (see [`crate::model::simulation`] for the grid and off-grid instants).
//! Every step is taken stage by stage with the tyres' and the end-stops' true forces.

pub mod dynamics;
pub mod tracks;

use dynamics::{FullState, FullVehicle, TyreInputs, HEAVE, PITCH, ROLL, SEAT};
use tracks::TrackExcitation;

use super::contact::AirborneSteps;
use super::half_car::StaticDeflections;
use super::outputs::Output;
use super::parameters::{Parameters, SeatAxes};
use super::road::{RoadCache, RoadProfile};
use super::simulation_error::{check_retuning, SimulationError};
use super::time_grid::{check_start, count_as_real, time_tolerance, Clock};
use std::sync::Arc;

/// One run of the full vehicle.
#[derive(Debug, Clone)]
pub struct FullVehicleSimulation {
    parameters: Parameters,
    vehicle: FullVehicle,
    tracks: TrackExcitation,
    start_time: f64,
    step_count: u64,
    grid_state: FullState,
    time: f64,
    state: FullState,
    /// The instant whose outputs are reported: its time, interval and whether on the grid.
    point: (f64, u64, bool),
    /// Steps with a tyre of the axle (front, rear) off the road.
    airborne: AirborneSteps,
}

impl FullVehicleSimulation {
    /// A run from the static equilibrium on the road at `start_time`, moving with it.
    pub fn new(
        parameters: Parameters,
        start_time: f64,
        roads: &RoadCache,
    ) -> Result<Self, SimulationError> {
        check_start(&parameters, start_time)?;
        let vehicle = FullVehicle::new(&parameters);
        let mut tracks = TrackExcitation::new(&parameters, start_time, roads);
        let initial = vehicle.equilibrium_on(&tracks.grid_input(0));
        Ok(FullVehicleSimulation {
            parameters,
            vehicle,
            tracks,
            start_time,
            step_count: 0,
            grid_state: initial,
            time: start_time,
            state: initial,
            point: (start_time, 0, true),
            airborne: AirborneSteps::default(),
        })
    }

    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    pub fn state(&self) -> &FullState {
        &self.state
    }

    pub fn vehicle(&self) -> &FullVehicle {
        &self.vehicle
    }

    pub fn airborne_steps(&self) -> &AirborneSteps {
        &self.airborne
    }

    /// The left and right tracks' profiles, to keep for the next run.
    pub fn road_profiles(&self) -> [Arc<RoadProfile>; 2] {
        self.tracks.profiles()
    }

    pub fn time_tolerance(&self, time: f64) -> f64 {
        time_tolerance(self.parameters.solver_step, self.start_time, time)
    }

    fn clock(&self) -> Clock {
        Clock {
            start_time: self.start_time,
            solver_step: self.parameters.solver_step,
            step_count: self.step_count,
        }
    }

    /// Whether the run is where [`FullVehicleSimulation::new`] put it: at its start time in
    /// the static equilibrium on the road there (the road at t0 is the grid input of step 0).
    pub fn is_at_rest_at_start(&self) -> bool {
        let initial = self
            .vehicle
            .equilibrium_on(&self.tracks.input(self.start_time));
        self.step_count == 0
            && self.time == self.start_time
            && self.grid_state == initial
            && self.state == initial
    }

    /// The static deflections: each axle's tyres' mean, and the seat's.
    pub fn static_deflections(&self) -> StaticDeflections {
        let (tyres, seat) = self.vehicle.static_deflections();
        StaticDeflections {
            front_tyre: 0.5 * (tyres[0] + tyres[1]),
            rear_tyre: 0.5 * (tyres[2] + tyres[3]),
            seat,
        }
    }

    /// Advances to `target` (s), as the other models do.
    pub fn advance_to(&mut self, target: f64) -> Result<(), SimulationError> {
        let (target_step, on_grid) =
            self.clock()
                .target_step(self.time, target, self.parameters.max_steps_per_call)?;
        let step = self.parameters.solver_step;
        let (mut state, mut step_count) = (self.grid_state, self.step_count);
        while step_count < target_step {
            let inputs = self.tracks.grid_stage_inputs(step_count);
            state = self.vehicle.rk4_step(&state, &inputs, step);
            step_count += 1;
            self.count_airborne(&state, &inputs[2]);
            if !state.is_finite() {
                (self.grid_state, self.step_count) = (state, step_count);
                return Err(SimulationError::NonFiniteState {
                    time: self.clock().grid_time(step_count),
                });
            }
        }
        (self.grid_state, self.step_count) = (state, step_count);
        let grid_time = self.clock().grid_time(step_count);
        self.state = if on_grid {
            state
        } else {
            let inputs = [
                self.tracks.input(grid_time),
                self.tracks.input(grid_time + 0.5 * (target - grid_time)),
                self.tracks.input(target),
            ];
            self.vehicle.rk4_step(&state, &inputs, target - grid_time)
        };
        if !self.state.is_finite() {
            return Err(SimulationError::NonFiniteState { time: target });
        }
        self.time = target;
        self.point = if on_grid {
            (grid_time, step_count, true)
        } else {
            (target, step_count, false)
        };
        Ok(())
    }

    fn count_airborne(&mut self, state: &FullState, input: &TyreInputs) {
        let forces = self.vehicle.tyre_forces(state, input);
        self.airborne
            .count([forces[0].min(forces[1]), forces[2].min(forces[3])]);
    }

    /// Changes the tunable parameters, from the current grid point on.
    pub fn set_parameters(&mut self, parameters: Parameters) -> Result<(), SimulationError> {
        check_retuning(&self.parameters, &parameters)?;
        self.parameters = parameters;
        self.vehicle = FullVehicle::new(&parameters);
        Ok(())
    }

    /// The road under the tyres at the output instant.
    fn point_input(&mut self) -> TyreInputs {
        let (time, interval, on_grid) = self.point;
        if on_grid {
            self.tracks.grid_input(interval)
        } else {
            self.tracks.input(time)
        }
    }

    fn acceleration(&mut self) -> nalgebra::Vector4<f64> {
        let input = self.point_input();
        self.vehicle.acceleration(&self.state, &input)
    }

    fn fraction_off(&self, axle: usize) -> f64 {
        if self.step_count == 0 {
            0.0
        } else {
            count_as_real(self.airborne.total[axle]) / count_as_real(self.step_count)
        }
    }

    /// One output at the current instant.
    pub fn output(&mut self, output: Output) -> f64 {
        let q = self.state.displacement;
        let v = self.state.velocity;
        let parameters = self.parameters;
        let tyre = |simulation: &mut Self, tyre: usize| {
            let input = simulation.point_input();
            simulation.vehicle.tyre_forces(&simulation.state, &input)[tyre]
        };
        let contact = |simulation: &mut Self, index: usize| {
            if tyre(simulation, index) > 0.0 {
                1.0
            } else {
                0.0
            }
        };
        let seat_pad = (
            parameters.seat_position,
            parameters.seat_lateral_position,
            parameters.seat_height,
        );
        let floor = (
            parameters.seat_position,
            parameters.seat_lateral_position,
            parameters.floor_height,
        );
        let digging_unit = (
            parameters.digging_unit_position,
            parameters.digging_unit_lateral_position,
            parameters.digging_unit_height,
        );
        match output {
            Output::SeatAcceleration => self.acceleration()[SEAT],
            Output::SeatDisplacement => q[SEAT],
            Output::SeatVelocity => v[SEAT],
            Output::FrameDisplacement => q[HEAVE],
            Output::FrameVelocity => v[HEAVE],
            Output::FrameAcceleration => self.acceleration()[HEAVE],
            Output::PitchAngle => q[PITCH],
            Output::PitchRate => v[PITCH],
            Output::PitchAcceleration => self.acceleration()[PITCH],
            Output::RollAngle => q[ROLL],
            Output::RollRate => v[ROLL],
            Output::RollAcceleration => self.acceleration()[ROLL],
            Output::FrontWheelForce | Output::RearWheelForce => {
                let input = self.point_input();
                let axle = if output == Output::FrontWheelForce {
                    0
                } else {
                    2
                };
                let (stiffness, damping) = if axle == 0 {
                    (
                        parameters.front_tyre_stiffness,
                        parameters.front_tyre_damping,
                    )
                } else {
                    (parameters.rear_tyre_stiffness, parameters.rear_tyre_damping)
                };
                (0..2)
                    .map(|side| {
                        0.5 * (stiffness * input.heights[axle + side]
                            + damping * input.rates[axle + side])
                    })
                    .sum()
            }
            Output::SeatTravel => self.vehicle.seat_travel(&self.state).0,
            Output::FrontRoadHeight => self.point_input().heights[0],
            Output::FrontRightRoadHeight => self.point_input().heights[1],
            Output::RearRoadHeight => self.point_input().heights[2],
            Output::RearRightRoadHeight => self.point_input().heights[3],
            Output::FrontTyreForce => tyre(self, 0) + tyre(self, 1),
            Output::RearTyreForce => tyre(self, 2) + tyre(self, 3),
            Output::FrontLeftTyreForce => tyre(self, 0),
            Output::FrontRightTyreForce => tyre(self, 1),
            Output::RearLeftTyreForce => tyre(self, 2),
            Output::RearRightTyreForce => tyre(self, 3),
            Output::FrontLeftContact => contact(self, 0),
            Output::FrontRightContact => contact(self, 1),
            Output::RearLeftContact => contact(self, 2),
            Output::RearRightContact => contact(self, 3),
            Output::FrontContactLossFraction => self.fraction_off(0),
            Output::RearContactLossFraction => self.fraction_off(1),
            Output::FrontLongestAirborneTime => {
                count_as_real(self.airborne.longest[0]) * parameters.solver_step
            }
            Output::RearLongestAirborneTime => {
                count_as_real(self.airborne.longest[1]) * parameters.solver_step
            }
            Output::SeatMountVelocity => self.vehicle.mounting_height(&v),
            Output::SeatDamperForce => self.vehicle.damper_force(&self.state),
            Output::SeatEndStopForce => self.vehicle.end_stop_force(&self.state),
            // The seat pad, rigid on the frame in x and y at its height hs; the floor at the
            // seat mounting; the digging unit.
            Output::SeatAccelerationX => self.frame_point_acceleration(seat_pad, 0),
            Output::SeatAccelerationY => self.frame_point_acceleration(seat_pad, 1),
            Output::FloorAccelerationX => self.frame_point_acceleration(floor, 0),
            Output::FloorAccelerationY => self.frame_point_acceleration(floor, 1),
            Output::FloorAccelerationZ => self.frame_point_acceleration(floor, 2),
            Output::DiggingUnitAccelerationX => self.frame_point_acceleration(digging_unit, 0),
            Output::DiggingUnitAccelerationY => self.frame_point_acceleration(digging_unit, 1),
            Output::DiggingUnitAccelerationZ => self.frame_point_acceleration(digging_unit, 2),
        }
    }

    /// The acceleration along `axis` (0 fore-aft, 1 lateral, 2 vertical) of the frame point
    /// `(x, y, h)`: x ahead of the centre of mass, y left of the centre line, h above the
    /// frame's axes. It moves up by z1 + x·θ1 + y·φ1, back by h·θ1 when the nose rises and to
    /// the right by h·φ1 when the left side rises; tilted, an accelerometer there senses
    /// g·θ1 and g·φ1 of gravity along its x and y axes (`seat_axes = tilting`).
    fn frame_point_acceleration(&mut self, (x, y, height): (f64, f64, f64), axis: usize) -> f64 {
        let parameters = self.parameters;
        let q = self.state.displacement;
        let gravity = |angle: f64| match parameters.seat_axes {
            SeatAxes::Tilting => parameters.gravity * angle,
            SeatAxes::Inertial => 0.0,
        };
        let a = self.acceleration();
        match axis {
            0 => -height * a[PITCH] + gravity(q[PITCH]),
            1 => -height * a[ROLL] + gravity(q[ROLL]),
            _ => a[HEAVE] + x * a[PITCH] + y * a[ROLL],
        }
    }

    /// The persistent part of the run, for a snapshot.
    pub(crate) fn snapshot_parts(&self) -> super::snapshot::SnapshotParts<FullState> {
        super::snapshot::SnapshotParts {
            parameters: self.parameters,
            start_time: self.start_time,
            step_count: self.step_count,
            grid_state: self.grid_state,
            time: self.time,
            state: self.state,
            airborne: self.airborne,
        }
    }

    /// The run of checked snapshot parts.
    pub(crate) fn from_snapshot_parts(
        parts: super::snapshot::SnapshotParts<FullState>,
        roads: &RoadCache,
    ) -> Result<Self, SimulationError> {
        let mut simulation = FullVehicleSimulation::new(parts.parameters, parts.start_time, roads)?;
        simulation.step_count = parts.step_count;
        simulation.grid_state = parts.grid_state;
        simulation.time = parts.time;
        simulation.state = parts.state;
        simulation.airborne = parts.airborne;
        let tolerance = simulation.time_tolerance(parts.time);
        let (step, on_grid) = simulation.clock().grid_position(parts.time, tolerance);
        simulation.point = if on_grid {
            (simulation.clock().grid_time(step), step, true)
        } else {
            (parts.time, step, false)
        };
        Ok(simulation)
    }
}
