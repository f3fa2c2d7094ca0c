//! The full vehicle's equations of motion: the frame's heave z1, pitch θ1 and roll φ1 on four
//! tyres, and the seat's z2 on its suspension on the frame.
//!
//! Axes: x forward, y to the left, z up. The pitch θ1 is positive nose up and the roll φ1
//! positive left side up, so that the frame's height at (x, y) is z1 + x·θ1 + y·φ1. Tyre i
//! sits at (x_i, y_i): the front ones at x = l1, the rear ones at x = −l2, the left ones at
//! y = +b/2, the right ones at −b/2 (b the axle's track width bf or br), each with half its
//! axle's stiffness and damping (kt1, ct1, kt2, ct2 are the axle's, as in the half-car). The
//! seat is mounted at (ls, ys). The state is measured from the static equilibrium, so the
//! equations carry each force's change from its static value:
//!
//!   m1·z̈1 = Σ D_i − F_s
//!   I1·θ̈1 = Σ x_i·D_i − ls·F_s
//!   Ix·φ̈1 = Σ y_i·D_i − ys·F_s
//!   m2·z̈2 = F_s
//!
//! with D_i = F_i − S_i the tyre's force less its static load, and F_s the suspension's and
//! the end-stops' force on the seat, −k2·e − c2·ė + F_stop(e, ė), e = z2 − (z1 + ls·θ1 +
//! ys·φ1). A tyre's force is that of the half-car's tyres (see [`crate::model::contact`]):
//! S_i + kt_i·(h_i − w_i) + ct_i·(ḣ_i − ẇ_i) while its spring is compressed and the sum is
//! positive, zero otherwise (w_i the frame's height over the tyre, h_i the road's). On the
//! road, with identical tracks and the seat on the centre line, the left and right tyres of an
//! axle carry the same force, the roll stays zero and the rest is the half-car.
//!
//! A pivoting front axle (`front_axle = pivoting`, the default) is massless and turns about a
//! longitudinal pin on the frame's centre line at x = l1: it passes the frame no roll moment,
//! so its tyres carry equal forces, and their sum is that of one tyre of the axle's kt1 and
//! ct1 at the pin over the mean of the two tracks' heights (whatever the axle's angle, as the
//! two tyres' deflections sum to twice the pin's). It leaves the road when that sum would
//! pull. In the equations its tyres act at y = 0.

use nalgebra::{Matrix4, Vector4};

use crate::model::end_stops::EndStops;
use crate::model::parameters::{FrontAxle, Parameters};

/// Index of each coordinate in q.
pub const HEAVE: usize = 0;
pub const PITCH: usize = 1;
pub const ROLL: usize = 2;
pub const SEAT: usize = 3;

/// The tyres, in this order.
pub const TYRES: [&str; 4] = ["front left", "front right", "rear left", "rear right"];

/// q = [z1 (m), θ1 (rad), φ1 (rad), z2 (m)] and its rate.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FullState {
    pub displacement: Vector4<f64>,
    pub velocity: Vector4<f64>,
}

impl FullState {
    pub fn is_finite(&self) -> bool {
        self.displacement
            .iter()
            .chain(self.velocity.iter())
            .all(|value| value.is_finite())
    }

    fn advanced(&self, rate: &(Vector4<f64>, Vector4<f64>), scale: f64) -> FullState {
        FullState {
            displacement: self.displacement + rate.0 * scale,
            velocity: self.velocity + rate.1 * scale,
        }
    }
}

/// What the road does under the four tyres at one instant: heights (m) and their rates
/// V·h′ (m/s).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TyreInputs {
    pub heights: [f64; 4],
    pub rates: [f64; 4],
}

/// The full vehicle's data, from its parameters, with its static equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct FullVehicle {
    masses: Vector4<f64>,
    /// Where each tyre's force acts on the frame, (x_i, y_i), m: y = 0 for a pivoting
    /// axle's.
    positions: [(f64, f64); 4],
    /// Whether the front axle pivots (its tyres share one force).
    front_pivots: bool,
    tyre_stiffness: [f64; 4],
    tyre_damping: [f64; 4],
    /// The tyres' static loads, N.
    pub static_loads: [f64; 4],
    seat_mounting: (f64, f64),
    seat_stiffness: f64,
    seat_damping: f64,
    end_stops: Option<EndStops>,
    /// The linear stiffness matrix (tyres in contact, the seat inside its stroke).
    stiffness: Matrix4<f64>,
    /// The static displacements under gravity from the unloaded springs.
    static_displacement: Vector4<f64>,
}

impl FullVehicle {
    /// The full vehicle of validated parameters.
    pub fn new(parameters: &Parameters) -> FullVehicle {
        let (l1, l2) = (
            parameters.front_wheel_distance,
            parameters.rear_wheel_distance,
        );
        let front_pivots = parameters.front_axle == FrontAxle::Pivoting;
        let front = if front_pivots {
            0.0
        } else {
            0.5 * parameters.front_track_width
        };
        let rear = 0.5 * parameters.rear_track_width;
        let mut vehicle = FullVehicle {
            masses: Vector4::new(
                parameters.frame_mass,
                parameters.frame_pitch_inertia,
                parameters.frame_roll_inertia,
                parameters.seat_mass,
            ),
            positions: [(l1, front), (l1, -front), (-l2, rear), (-l2, -rear)],
            front_pivots,
            tyre_stiffness: [
                0.5 * parameters.front_tyre_stiffness,
                0.5 * parameters.front_tyre_stiffness,
                0.5 * parameters.rear_tyre_stiffness,
                0.5 * parameters.rear_tyre_stiffness,
            ],
            tyre_damping: [
                0.5 * parameters.front_tyre_damping,
                0.5 * parameters.front_tyre_damping,
                0.5 * parameters.rear_tyre_damping,
                0.5 * parameters.rear_tyre_damping,
            ],
            static_loads: [0.0; 4],
            seat_mounting: (parameters.seat_position, parameters.seat_lateral_position),
            seat_stiffness: parameters.seat_stiffness,
            seat_damping: parameters.seat_damping,
            end_stops: EndStops::new(parameters),
            stiffness: Matrix4::zeros(),
            static_displacement: Vector4::zeros(),
        };
        vehicle.stiffness = vehicle.linear_stiffness();
        let weight = Vector4::new(
            -parameters.frame_mass * parameters.gravity,
            0.0,
            0.0,
            -parameters.seat_mass * parameters.gravity,
        );
        vehicle.static_displacement = vehicle.stiffness.lu().solve(&weight).unwrap_or_default();
        let q = vehicle.static_displacement;
        vehicle.static_loads = std::array::from_fn(|tyre| {
            -vehicle.tyre_stiffness[tyre] * vehicle.frame_height_at(tyre, &q)
        });
        vehicle
    }

    /// K of the linear equations, column by column from the forces of unit displacements
    /// (tyres in contact, the seat free).
    fn linear_stiffness(&self) -> Matrix4<f64> {
        let mut stiffness = Matrix4::zeros();
        for column in 0..4 {
            let mut q = Vector4::zeros();
            q[column] = 1.0;
            let forces = self.linear_generalised_forces(&q, &TyreInputs::default(), false);
            stiffness.set_column(column, &(-forces));
        }
        stiffness
    }

    /// The generalised forces of the linear springs at displacement `q` over the road
    /// `input` (its heights, or with `rates` its rates over displacement rates `q`).
    fn linear_generalised_forces(
        &self,
        q: &Vector4<f64>,
        input: &TyreInputs,
        rates: bool,
    ) -> Vector4<f64> {
        let road = if rates { &input.rates } else { &input.heights };
        let mut forces = Vector4::zeros();
        for (tyre, height) in road.iter().enumerate() {
            let force = self.tyre_stiffness[tyre] * (height - self.frame_height_at(tyre, q));
            forces += self.lever(tyre) * force;
        }
        let seat = -self.seat_stiffness * (q[SEAT] - self.mounting_height(q));
        forces + self.seat_lever() * seat
    }

    /// [1, x_i, y_i, 0]: how a vertical force at tyre i acts on q.
    fn lever(&self, tyre: usize) -> Vector4<f64> {
        let (x, y) = self.positions[tyre];
        Vector4::new(1.0, x, y, 0.0)
    }

    /// [−1, −ls, −ys, 1]: how a force up on the seat (down on its mounting) acts on q.
    fn seat_lever(&self) -> Vector4<f64> {
        let (x, y) = self.seat_mounting;
        Vector4::new(-1.0, -x, -y, 1.0)
    }

    /// The frame's height over tyre `tyre` for displacements (or rates) `q`.
    #[inline]
    pub fn frame_height_at(&self, tyre: usize, q: &Vector4<f64>) -> f64 {
        let (x, y) = self.positions[tyre];
        q[HEAVE] + x * q[PITCH] + y * q[ROLL]
    }

    /// The seat mounting's height (or rate) for `q`.
    #[inline]
    pub fn mounting_height(&self, q: &Vector4<f64>) -> f64 {
        let (x, y) = self.seat_mounting;
        q[HEAVE] + x * q[PITCH] + y * q[ROLL]
    }

    /// The seat's travel on its suspension and its rate, m and m/s.
    pub fn seat_travel(&self, state: &FullState) -> (f64, f64) {
        (
            state.displacement[SEAT] - self.mounting_height(&state.displacement),
            state.velocity[SEAT] - self.mounting_height(&state.velocity),
        )
    }

    /// Each tyre's spring force S + kt·(h − w) (positive while compressed) and its whole
    /// force, zero off the road, N.
    pub fn tyre_forces(&self, state: &FullState, input: &TyreInputs) -> [f64; 4] {
        // The force of a tyre of (static load, stiffness, damping) at tyre `tyre`'s place
        // over the road (height, rate).
        let force = |tyre: usize, (load, stiffness, damping): (f64, f64, f64), road: (f64, f64)| {
            let height = self.frame_height_at(tyre, &state.displacement);
            let rate = self.frame_height_at(tyre, &state.velocity);
            let spring = load + stiffness * (road.0 - height);
            let force = spring + damping * (road.1 - rate);
            if spring > 0.0 {
                force.max(0.0)
            } else {
                0.0
            }
        };
        let own = |tyre: usize| {
            let coefficients = (
                self.static_loads[tyre],
                self.tyre_stiffness[tyre],
                self.tyre_damping[tyre],
            );
            force(tyre, coefficients, (input.heights[tyre], input.rates[tyre]))
        };
        let (front_left, front_right) = if self.front_pivots {
            let axle = (
                self.static_loads[0] + self.static_loads[1],
                self.tyre_stiffness[0] + self.tyre_stiffness[1],
                self.tyre_damping[0] + self.tyre_damping[1],
            );
            let mean_road = (
                0.5 * (input.heights[0] + input.heights[1]),
                0.5 * (input.rates[0] + input.rates[1]),
            );
            let axle_force = force(0, axle, mean_road);
            (0.5 * axle_force, 0.5 * axle_force)
        } else {
            (own(0), own(1))
        };
        [front_left, front_right, own(2), own(3)]
    }

    /// The end-stops' force on the seat, N.
    pub fn end_stop_force(&self, state: &FullState) -> f64 {
        self.end_stops.map_or(0.0, |stops| {
            let (travel, rate) = self.seat_travel(state);
            stops.force(travel, rate)
        })
    }

    /// The seat damper's force on the seat, −c2·ė, N.
    pub fn damper_force(&self, state: &FullState) -> f64 {
        -self.seat_damping * self.seat_travel(state).1
    }

    /// q̈ for the state and the road.
    pub fn acceleration(&self, state: &FullState, input: &TyreInputs) -> Vector4<f64> {
        let tyres = self.tyre_forces(state, input);
        let (travel, travel_rate) = self.seat_travel(state);
        let seat = -self.seat_stiffness * travel - self.seat_damping * travel_rate
            + self.end_stop_force(state);
        let dynamic: [f64; 4] = std::array::from_fn(|tyre| tyres[tyre] - self.static_loads[tyre]);
        let (x, y) = (
            self.positions.map(|position| position.0),
            self.positions.map(|position| position.1),
        );
        // Each axle's pair first: with equal forces on a symmetric axle the roll moment is
        // exactly zero.
        let vertical = (dynamic[0] + dynamic[1]) + (dynamic[2] + dynamic[3]);
        let pitch =
            (x[0] * dynamic[0] + x[1] * dynamic[1]) + (x[2] * dynamic[2] + x[3] * dynamic[3]);
        let roll =
            (y[0] * dynamic[0] + y[1] * dynamic[1]) + (y[2] * dynamic[2] + y[3] * dynamic[3]);
        let (seat_x, seat_y) = self.seat_mounting;
        Vector4::new(
            (vertical - seat) / self.masses[HEAVE],
            (pitch - seat_x * seat) / self.masses[PITCH],
            (roll - seat_y * seat) / self.masses[ROLL],
            seat / self.masses[SEAT],
        )
    }

    /// The classical RK4 step of length `step` with the road at the step's start, middle and
    /// end.
    pub fn rk4_step(&self, state: &FullState, inputs: &[TyreInputs; 3], step: f64) -> FullState {
        let rate = |state: &FullState, input: &TyreInputs| {
            (state.velocity, self.acceleration(state, input))
        };
        let half = 0.5 * step;
        let rate1 = rate(state, &inputs[0]);
        let rate2 = rate(&state.advanced(&rate1, half), &inputs[1]);
        let rate3 = rate(&state.advanced(&rate2, half), &inputs[1]);
        let rate4 = rate(&state.advanced(&rate3, step), &inputs[2]);
        let sixth = step / 6.0;
        FullState {
            displacement: state.displacement
                + (rate1.0 + (rate2.0 + rate3.0) * 2.0 + rate4.0) * sixth,
            velocity: state.velocity + (rate1.1 + (rate2.1 + rate3.1) * 2.0 + rate4.1) * sixth,
        }
    }

    /// The static equilibrium on the road `input` (its heights and rates), moving with it:
    /// K q = Σ kt_i·h_i·[1, x_i, y_i, 0], and the same for the rates.
    pub fn equilibrium_on(&self, input: &TyreInputs) -> FullState {
        let solve = |rates: bool| {
            let forces = self.linear_generalised_forces(&Vector4::zeros(), input, rates);
            self.stiffness.lu().solve(&forces).unwrap_or_default()
        };
        FullState {
            displacement: solve(false),
            velocity: solve(true),
        }
    }

    /// The static deflections (compression positive), m: each tyre's, and the seat's.
    pub fn static_deflections(&self) -> ([f64; 4], f64) {
        let q = &self.static_displacement;
        (
            std::array::from_fn(|tyre| -self.frame_height_at(tyre, q)),
            -(q[SEAT] - self.mounting_height(q)),
        )
    }
}
