//! The half-car's tyres push on the road and never pull.
//!
//! The half-car's state is measured from its static equilibrium, so its linear equations
//! carry each tyre's force as the static load S plus kt·(h − y) + ct·(V·h′ − ẏ), with y the
//! frame's height over the wheel and h the road's. That sum T can turn negative on a rough
//! road at speed: the tyre would pull the machine down. A real tyre leaves the road instead:
//! its force is max(0, T). Nor can it push across a gap: while its spring is not compressed
//! (S + kt·(h − y) ≤ 0, the tyre above the road) its force is zero, whatever its damper
//! would give (a tyre falling back fast onto the road would otherwise push from
//! (ct/kt)·|δ̇| above it). This is a deflection-gated spring–damper, the unilateral
//! Kelvin–Voigt contact law (Gilardi and Sharf, "Literature survey of contact dynamics
//! modelling", Mechanism and Machine Theory 37 (2002) 1213–1239). In the equations it is
//! the linear model with, at each wheel, the difference between the true force and T added
//! back to the road's force, which keeps every step that stays in contact the linear map it
//! was.

use super::dynamics::{State, FRAME_DISPLACEMENT, PITCH_ANGLE};
use super::excitation::{WheelForces, WheelInput};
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
        if parameters.model == ModelKind::Paper {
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

    /// Each tyre's T, the force it would carry if it could pull (compression positive), and
    /// its spring's part S + kt·(h − y), positive while the tyre is compressed, N, for the
    /// state and the road's input.
    pub fn linear_tyre_forces(&self, state: &State, input: &WheelInput) -> [(f64, f64); 2] {
        let road = [input.forces.front, input.forces.rear];
        std::array::from_fn(|wheel| {
            let position = self.positions[wheel];
            let height =
                state.displacement[FRAME_DISPLACEMENT] + position * state.displacement[PITCH_ANGLE];
            let speed = state.velocity[FRAME_DISPLACEMENT] + position * state.velocity[PITCH_ANGLE];
            let linear = self.static_loads[wheel] + road[wheel]
                - self.stiffness[wheel] * height
                - self.damping[wheel] * speed;
            let spring = self.static_loads[wheel] + input.spring_forces[wheel]
                - self.stiffness[wheel] * height;
            (linear, spring)
        })
    }

    /// Each tyre's force, N: max(0, T) while its spring is compressed, zero otherwise.
    pub fn tyre_forces(&self, state: &State, input: WheelInput) -> [f64; 2] {
        self.linear_tyre_forces(state, &input).map(
            |(linear, spring)| {
                if spring > 0.0 {
                    linear.max(0.0)
                } else {
                    0.0
                }
            },
        )
    }

    /// Whether both tyres press on the road: compressed, and with a positive force.
    pub fn in_contact(&self, state: &State, input: WheelInput) -> bool {
        self.linear_tyre_forces(state, &input)
            .iter()
            .all(|&(linear, spring)| linear > 0.0 && spring > 0.0)
    }

    /// The forces the linear equations need for the tyres' true forces: the road's, plus at
    /// each wheel the true force less T (the pull max(0, −T) the tyre cannot exert while
    /// compressed, −T while it is off the road).
    pub fn effective_forces(&self, state: &State, input: WheelInput) -> WheelForces {
        let [front, rear] = self
            .linear_tyre_forces(state, &input)
            .map(|(linear, spring)| {
                if spring > 0.0 {
                    (-linear).max(0.0)
                } else {
                    -linear
                }
            });
        WheelForces {
            front: input.forces.front + front,
            rear: input.forces.rear + rear,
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::half_car::static_deflections;
    use crate::model::LinearSystem;

    fn half_car() -> Contact {
        let parameters = Parameters {
            model: ModelKind::HalfCar,
            ..Parameters::default()
        };
        let deflections = static_deflections(&parameters, &LinearSystem::new(&parameters));
        Contact::new(&parameters, [deflections.front_tyre, deflections.rear_tyre]).unwrap()
    }

    /// A tyre falling fast onto a flat road, its spring still 10 mm short of the road: the
    /// spring–damper sum kt·(−0.01) + ct·2 m/s would push with 1500 N, the tyre pushes with
    /// nothing until it touches.
    #[test]
    fn a_tyre_above_the_road_pushes_with_nothing_however_fast_it_falls() {
        let contact = half_car();
        let parameters = Parameters::default();
        let front_static = contact.static_loads[0] / contact.stiffness[0];
        let mut state = State::default();
        // The frame over the front tyre 10 mm above the unloaded tyre, falling at 2 m/s.
        state.displacement[FRAME_DISPLACEMENT] = front_static + 0.01;
        state.displacement[PITCH_ANGLE] = 0.0;
        state.velocity[FRAME_DISPLACEMENT] = -2.0;
        let road = WheelInput::default();
        let linear = contact.linear_tyre_forces(&state, &road)[0].0;
        let expected_linear = -parameters.front_tyre_stiffness * 0.01 + 1500.0 * 2.0;
        assert!((linear - expected_linear).abs() < 1e-6, "{linear} N");
        assert!(linear > 0.0);
        assert_eq!(contact.tyre_forces(&state, road)[0], 0.0);
        assert!(!contact.in_contact(&state, road));
        // The linear equations are given the force that cancels T: the tyre's true force 0.
        let effective = contact.effective_forces(&state, road);
        assert!((effective.front + linear).abs() < 1e-9);
        // 1 mm into the road it pushes with the whole sum.
        state.displacement[FRAME_DISPLACEMENT] = front_static - 0.001;
        let pushing = contact.tyre_forces(&state, road)[0];
        let sum = contact.linear_tyre_forces(&state, &road)[0].0;
        assert!(pushing > 0.0 && pushing == sum);
        // At the static equilibrium both tyres press on the road.
        assert!(contact.in_contact(&State::default(), road));
    }
}
