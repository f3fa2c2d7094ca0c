//! The equations of motion M q̈ + C q̇ + K q = F(t), eqs (4)–(9) of the paper, with
//! q = [z1, θ1, z2].
//!
//! The matrix form is used as published. Note that eq (1) in the paper drops m1 (it reads
//! F_r1 + F_r2 = z̈1 + ...); the matrix form (6) has it, and is the one implemented.

use nalgebra::{Matrix3, Vector3};

use super::excitation::WheelForces;
use super::parameters::{ModelKind, Parameters};

/// Index of each generalised coordinate in q.
pub const FRAME_DISPLACEMENT: usize = 0;
pub const PITCH_ANGLE: usize = 1;
pub const SEAT_DISPLACEMENT: usize = 2;

/// The state of the first-order system: generalised displacements and velocities.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct State {
    /// q = [z1 (m), θ1 (rad), z2 (m)].
    pub displacement: Vector3<f64>,
    /// q̇ = [ż1 (m/s), θ̇1 (rad/s), ż2 (m/s)].
    pub velocity: Vector3<f64>,
}

impl State {
    /// `self + scale · rate`, the RK4 stage update.
    pub fn advanced(&self, rate: &StateRate, scale: f64) -> State {
        State {
            displacement: self.displacement + rate.velocity * scale,
            velocity: self.velocity + rate.acceleration * scale,
        }
    }

    pub fn is_finite(&self) -> bool {
        self.displacement
            .iter()
            .chain(self.velocity.iter())
            .all(|value| value.is_finite())
    }
}

/// The time derivative of a [`State`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StateRate {
    pub velocity: Vector3<f64>,
    pub acceleration: Vector3<f64>,
}

/// M, C and K of eqs (6)–(8), with M⁻¹, M⁻¹C and M⁻¹K kept for the accelerations, and the
/// lever arms of the force vector (9).
#[derive(Debug, Clone, PartialEq)]
pub struct LinearSystem {
    pub mass: Matrix3<f64>,
    pub damping: Matrix3<f64>,
    pub stiffness: Matrix3<f64>,
    inverse_mass: Matrix3<f64>,
    inverse_mass_damping: Matrix3<f64>,
    inverse_mass_stiffness: Matrix3<f64>,
    front_wheel_distance: f64,
    rear_wheel_distance: f64,
    seat_position: f64,
}

impl LinearSystem {
    /// Builds the matrices from validated parameters (positive masses).
    pub fn new(parameters: &Parameters) -> Self {
        let m1 = parameters.frame_mass;
        let i1 = parameters.frame_pitch_inertia;
        let m2 = parameters.seat_mass;
        let mass = Matrix3::from_diagonal(&Vector3::new(m1, i1, m2));
        let (damping, stiffness) = match parameters.model {
            ModelKind::Paper => (
                paper_matrix(parameters.frame_damping, parameters.seat_damping),
                paper_matrix(parameters.frame_stiffness, parameters.seat_stiffness),
            ),
            // The full vehicle's heave and pitch with each axle's tyres taken together: what
            // it is when nothing rolls.
            ModelKind::HalfCar | ModelKind::FullVehicle => (
                half_car_matrix(
                    parameters,
                    parameters.front_tyre_damping,
                    parameters.rear_tyre_damping,
                    parameters.seat_damping,
                ),
                half_car_matrix(
                    parameters,
                    parameters.front_tyre_stiffness,
                    parameters.rear_tyre_stiffness,
                    parameters.seat_stiffness,
                ),
            ),
        };
        let inverse_mass = Matrix3::from_diagonal(&Vector3::new(1.0 / m1, 1.0 / i1, 1.0 / m2));
        LinearSystem {
            inverse_mass_damping: inverse_mass * damping,
            inverse_mass_stiffness: inverse_mass * stiffness,
            mass,
            damping,
            stiffness,
            inverse_mass,
            front_wheel_distance: parameters.front_wheel_distance,
            rear_wheel_distance: parameters.rear_wheel_distance,
            seat_position: parameters.seat_position,
        }
    }

    /// The static equilibrium under gravity of the half-car, K q = −g [m1, 0, m2]: the
    /// displacements from the unloaded springs. `None` for a singular K (the paper's model,
    /// whose pitch has no stiffness and which carries no weight).
    pub fn static_displacement(&self, gravity: f64) -> Option<Vector3<f64>> {
        let weight = Vector3::new(
            -self.mass[(0, 0)] * gravity,
            0.0,
            -self.mass[(2, 2)] * gravity,
        );
        self.stiffness.lu().solve(&weight)
    }

    /// The force vector of eq (9): [F_r1 + F_r2, l1·F_r1 − l2·F_r2, 0].
    pub fn force_vector(&self, forces: WheelForces) -> Vector3<f64> {
        Vector3::new(
            forces.front + forces.rear,
            self.front_wheel_distance * forces.front - self.rear_wheel_distance * forces.rear,
            0.0,
        )
    }

    /// q̈ = M⁻¹ (F − C q̇ − K q), evaluated as M⁻¹F − (M⁻¹C) q̇ − (M⁻¹K) q.
    #[inline]
    pub fn acceleration(&self, state: &State, forces: WheelForces) -> Vector3<f64> {
        self.inverse_mass * self.force_vector(forces)
            - self.inverse_mass_damping * state.velocity
            - self.inverse_mass_stiffness * state.displacement
    }

    /// Whether the wheel forces act on coordinate `coordinate`: the force vector (9) has
    /// no seat component.
    pub fn is_forced(coordinate: usize) -> bool {
        coordinate != SEAT_DISPLACEMENT
    }

    /// One component of [`LinearSystem::acceleration`], with the same operations in the
    /// same order (so the same bits).
    #[inline]
    pub fn acceleration_of(&self, coordinate: usize, state: &State, forces: WheelForces) -> f64 {
        let row = |matrix: &Matrix3<f64>, vector: &Vector3<f64>| {
            matrix[(coordinate, 0)] * vector[0]
                + matrix[(coordinate, 1)] * vector[1]
                + matrix[(coordinate, 2)] * vector[2]
        };
        let forced = if LinearSystem::is_forced(coordinate) {
            row(&self.inverse_mass, &self.force_vector(forces))
        } else {
            0.0
        };
        forced
            - row(&self.inverse_mass_damping, &state.velocity)
            - row(&self.inverse_mass_stiffness, &state.displacement)
    }

    /// The derivative of the first-order system.
    pub fn rate(&self, state: &State, forces: WheelForces) -> StateRate {
        StateRate {
            velocity: state.velocity,
            acceleration: self.acceleration(state, forces),
        }
    }

    /// The derivative with, besides the wheel forces, a force `seat_force` (N, up on the
    /// seat) between the seat and its mounting on the frame at ls (the end-stops'); the
    /// frame feels the opposite. Zero gives [`LinearSystem::rate`] exactly.
    pub fn rate_with_seat_force(
        &self,
        state: &State,
        forces: WheelForces,
        seat_force: f64,
    ) -> StateRate {
        let mut rate = self.rate(state, forces);
        if seat_force != 0.0 {
            let generalised =
                Vector3::new(-seat_force, -self.seat_position * seat_force, seat_force);
            rate.acceleration += self.inverse_mass * generalised;
        }
        rate
    }
}

/// C or K of eqs (7)–(8) from the frame's and the seat's coefficient.
fn paper_matrix(frame: f64, seat: f64) -> Matrix3<f64> {
    Matrix3::new(
        frame,
        0.0,
        -frame, //
        0.0,
        0.0,
        0.0, //
        -frame,
        0.0,
        frame + seat,
    )
}

/// C or K of the half-car: the frame on front and rear tyres (coefficients `front`, `rear`)
/// at l1 ahead of and l2 behind its centre of mass, the seat on the frame at `ls` ahead of
/// it through the seat coefficient. With z(x) = z1 + x·θ1 the frame's height at x:
///
///   [ kf + kr + ks,          kf·l1 − kr·l2 + ks·ls,      −ks    ]
///   [ kf·l1 − kr·l2 + ks·ls, kf·l1² + kr·l2² + ks·ls²,   −ks·ls ]
///   [ −ks,                   −ks·ls,                      ks    ]
fn half_car_matrix(parameters: &Parameters, front: f64, rear: f64, seat: f64) -> Matrix3<f64> {
    let (l1, l2, ls) = (
        parameters.front_wheel_distance,
        parameters.rear_wheel_distance,
        parameters.seat_position,
    );
    let coupling = front * l1 - rear * l2 + seat * ls;
    Matrix3::new(
        front + rear + seat,
        coupling,
        -seat,
        coupling,
        front * l1 * l1 + rear * l2 * l2 + seat * ls * ls,
        -seat * ls,
        -seat,
        -seat * ls,
        seat,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_acceleration_component_has_the_bits_of_the_whole_vector() {
        let mut value = 0.37f64;
        let mut next = || {
            value = (value * 3.7 + 0.11).fract();
            (value - 0.5) * 10f64.powi((value * 9.0) as i32 - 4)
        };
        for model in [ModelKind::Paper, ModelKind::HalfCar] {
            let system = LinearSystem::new(&Parameters {
                model,
                ..Parameters::default()
            });
            for _ in 0..1000 {
                let state = State {
                    displacement: Vector3::new(next(), next(), next()),
                    velocity: Vector3::new(next(), next(), next()),
                };
                let forces = WheelForces {
                    front: next(),
                    rear: next(),
                };
                let whole = system.acceleration(&state, forces);
                for coordinate in 0..3 {
                    assert_eq!(
                        system.acceleration_of(coordinate, &state, forces).to_bits(),
                        whole[coordinate].to_bits(),
                        "{model:?}, coordinate {coordinate}, {state:?}, {forces:?}"
                    );
                }
            }
        }
    }
}
