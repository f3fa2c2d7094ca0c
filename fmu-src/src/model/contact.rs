//! The half-car's tyres push on the road and never pull.
//!
//! The half-car's state is measured from its static equilibrium, so its linear equations
//! carry each tyre's force as the static load S plus kt·(h − y) + ct·(V·h′ − ẏ), with y the
//! frame's height over the wheel and h the road's. That sum T can turn negative on a rough
//! road at speed: the tyre would pull the machine down. A real tyre leaves the road instead:
//! its force is max(0, T). In the equations this is the linear model with, at each wheel,
//! the pull it cannot exert, max(0, −T), added back to the road's force, which keeps every
//! step that stays in contact the linear map it was.

use super::dynamics::{State, FRAME_DISPLACEMENT, PITCH_ANGLE};
use super::excitation::WheelForces;
use super::parameters::{ModelKind, Parameters};

/// The tyres' coefficients, lever arms and static loads.
#[derive(Debug, Clone, PartialEq)]
pub struct Contact {
    /// Static load of the front and the rear tyre, N.
    static_loads: [f64; 2],
    stiffness: [f64; 2],
    damping: [f64; 2],
    /// Position of each wheel ahead of the centre of mass: l1 and −l2, m.
    positions: [f64; 2],
}

impl Contact {
    /// The half-car's tyres, with their static deflections (compression positive); `None`
    /// for the paper's model, whose forces act on a frame without tyres.
    pub fn new(parameters: &Parameters, static_deflections: [f64; 2]) -> Option<Contact> {
        if parameters.model != ModelKind::HalfCar {
            return None;
        }
        let stiffness = [
            parameters.front_tyre_stiffness,
            parameters.rear_tyre_stiffness,
        ];
        Some(Contact {
            static_loads: [
                stiffness[0] * static_deflections[0],
                stiffness[1] * static_deflections[1],
            ],
            stiffness,
            damping: [parameters.front_tyre_damping, parameters.rear_tyre_damping],
            positions: [
                parameters.front_wheel_distance,
                -parameters.rear_wheel_distance,
            ],
        })
    }

    /// T of each tyre: the force it would carry if it could pull (compression positive), N,
    /// for the state and the road's forces kt·h + ct·V·h′.
    pub fn linear_tyre_forces(&self, state: &State, road: WheelForces) -> [f64; 2] {
        let road = [road.front, road.rear];
        std::array::from_fn(|wheel| {
            let position = self.positions[wheel];
            let height =
                state.displacement[FRAME_DISPLACEMENT] + position * state.displacement[PITCH_ANGLE];
            let speed = state.velocity[FRAME_DISPLACEMENT] + position * state.velocity[PITCH_ANGLE];
            self.static_loads[wheel] + road[wheel]
                - self.stiffness[wheel] * height
                - self.damping[wheel] * speed
        })
    }

    /// Each tyre's force, max(0, T), N.
    pub fn tyre_forces(&self, state: &State, road: WheelForces) -> [f64; 2] {
        self.linear_tyre_forces(state, road)
            .map(|force| force.max(0.0))
    }

    /// Whether both tyres press on the road.
    pub fn in_contact(&self, state: &State, road: WheelForces) -> bool {
        self.linear_tyre_forces(state, road)
            .iter()
            .all(|&force| force > 0.0)
    }

    /// The forces the linear equations need for the tyres' true force max(0, T): the road's,
    /// plus at each wheel the pull max(0, −T) the tyre cannot exert.
    pub fn effective_forces(&self, state: &State, road: WheelForces) -> WheelForces {
        let [front, rear] = self.linear_tyre_forces(state, road);
        WheelForces {
            front: road.front + (-front).max(0.0),
            rear: road.rear + (-rear).max(0.0),
        }
    }
}

/// How long each tyre has been off the road over a run, counted in grid steps: a tyre is off
/// the road over a step when its force is zero at the step's end.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct AirborneSteps {
    /// Steps off the road, front and rear.
    pub total: [u64; 2],
    /// The steps of the current interval off the road (0 when in contact).
    pub current: [u64; 2],
    /// The longest interval off the road so far.
    pub longest: [u64; 2],
}

impl AirborneSteps {
    /// Counts one grid step whose end has the tyre forces `forces`.
    pub fn count(&mut self, forces: [f64; 2]) {
        for (wheel, force) in forces.into_iter().enumerate() {
            if force > 0.0 {
                self.current[wheel] = 0;
            } else {
                self.total[wheel] += 1;
                self.current[wheel] += 1;
                self.longest[wheel] = self.longest[wheel].max(self.current[wheel]);
            }
        }
    }

    /// Whether the counts are those of a run of `steps` steps.
    pub fn is_consistent(&self, steps: u64) -> bool {
        (0..2).all(|wheel| {
            self.current[wheel] <= self.longest[wheel]
                && self.longest[wheel] <= self.total[wheel]
                && self.total[wheel] <= steps
        })
    }
}
