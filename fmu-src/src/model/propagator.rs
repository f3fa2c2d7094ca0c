//! One classical RK4 grid step of the linear model, as the linear map it is, and the staged
//! RK4 step it is derived from (and checked against).

use nalgebra::{SMatrix, SVector, Vector3};

use super::dynamics::{LinearSystem, State};
use super::excitation::WheelForces;

/// One classical RK4 step of length h of the linear system x' = A x + B u(t), written as
/// the linear map it is:
///
///   x_{n+1} = P x_n + G0 u(t_n) + Gh u(t_n + h/2) + G1 u(t_n + h),
///
/// with x = [q, q̇] and u = the two wheel forces. Expanding k1..k4 (k2 and k3 both at
/// t_n + h/2) with Z = hA gives P = I + Z + Z²/2 + Z³/6 + Z⁴/24,
/// G0 = (I + Z + Z²/2 + Z³/4)·hB/6, Gh = (4I + 2Z + Z²/2)·hB/6 and G1 = hB/6. The matrices
/// are obtained by applying the staged step [`rk4_staged`] to unit vectors, so they are
/// those polynomials by construction, with the model's own A and B.
///
/// When the stage forces are themselves a linear map S of a few values w per step (the
/// terrain excitation: the sinusoid at t_n + a is sin ωt_n·cos ωa + cos ωt_n·sin ωa, and the
/// random terms are held over the step), the step is x_{n+1} = P x_n + (G S) w, with G S
/// computed once: fewer operations per step for the same map.
#[derive(Debug, Clone, PartialEq)]
pub struct Propagator {
    /// P.
    state_map: SMatrix<f64, 6, 6>,
    /// G = [G0 | Gh | G1], applied to the six stage forces.
    force_map: SMatrix<f64, 6, 6>,
    /// G S, applied to the four values w of a [`StageForceMap`] S.
    reduced_map: SMatrix<f64, 6, 4>,
}

/// The stage forces [F_r1, F_r2 at t_n, at t_n + h/2, at t_n + h] of one step as a linear
/// map of four values per step.
pub type StageForceMap = SMatrix<f64, 6, 4>;

impl Propagator {
    /// The step map of `system` for step `step`, with `stage_forces` the excitation's
    /// [`StageForceMap`] (zero for an excitation without one, whose steps take the forces).
    pub fn new(system: &LinearSystem, step: f64, stage_forces: &StageForceMap) -> Self {
        let zero = WheelForces {
            front: 0.0,
            rear: 0.0,
        };
        let mut state_map = SMatrix::<f64, 6, 6>::zeros();
        for column in 0..6 {
            let mut state = State::default();
            if column < 3 {
                state.displacement[column] = 1.0;
            } else {
                state.velocity[column - 3] = 1.0;
            }
            let image = to_vector(&rk4_staged(system, state, [zero; 3], step));
            state_map.set_column(column, &image);
        }
        let mut force_map = SMatrix::<f64, 6, 6>::zeros();
        for stage in 0..3 {
            for wheel in 0..2 {
                let mut forces = [zero; 3];
                if wheel == 0 {
                    forces[stage].front = 1.0;
                } else {
                    forces[stage].rear = 1.0;
                }
                let image = to_vector(&rk4_staged(system, State::default(), forces, step));
                force_map.set_column(2 * stage + wheel, &image);
            }
        }
        Propagator {
            state_map,
            force_map,
            reduced_map: force_map * stage_forces,
        }
    }

    /// The step with the forces at the three stage instants.
    #[inline]
    pub fn step(&self, state: &State, forces: [WheelForces; 3]) -> State {
        let [start, middle, end] = forces;
        let inputs = SVector::<f64, 6>::from_column_slice(&[
            start.front,
            start.rear,
            middle.front,
            middle.rear,
            end.front,
            end.rear,
        ]);
        from_vector(&(self.state_map * to_vector(state) + self.force_map * inputs))
    }

    /// The step with the four values w of the stage forces' [`StageForceMap`].
    #[inline]
    pub fn step_reduced(&self, state: &State, values: [f64; 4]) -> State {
        let values = SVector::<f64, 4>::from(values);
        from_vector(&(self.state_map * to_vector(state) + self.reduced_map * values))
    }
}

pub fn to_vector(state: &State) -> SVector<f64, 6> {
    SVector::<f64, 6>::from_column_slice(&[
        state.displacement[0],
        state.displacement[1],
        state.displacement[2],
        state.velocity[0],
        state.velocity[1],
        state.velocity[2],
    ])
}

fn from_vector(vector: &SVector<f64, 6>) -> State {
    State {
        displacement: Vector3::new(vector[0], vector[1], vector[2]),
        velocity: Vector3::new(vector[3], vector[4], vector[5]),
    }
}

/// The classical RK4 step of length `step` with the forcing `forces` at the start, the
/// middle and the end of the step, stage by stage: the reference of [`Propagator`], and
/// the step to an instant between grid points.
pub fn rk4_staged(
    system: &LinearSystem,
    state: State,
    forces: [WheelForces; 3],
    step: f64,
) -> State {
    rk4_staged_by(system, state, forces, step, |_, forces| (forces, 0.0))
}

/// [`rk4_staged`] with each stage's forces made from the stage's input and state by
/// `forces_of`: the wheel forces (the tyres' loss of contact, see [`super::contact`]) and a
/// force between the seat and its mounting (the end-stops', see [`super::end_stops`]).
pub fn rk4_staged_by<I: Copy>(
    system: &LinearSystem,
    state: State,
    [start_input, middle_input, end_input]: [I; 3],
    step: f64,
    forces_of: impl Fn(&State, I) -> (WheelForces, f64),
) -> State {
    let half = 0.5 * step;
    let rate = |state: &State, input: I| {
        let (forces, seat_force) = forces_of(state, input);
        system.rate_with_seat_force(state, forces, seat_force)
    };
    let rate1 = rate(&state, start_input);
    let rate2 = rate(&state.advanced(&rate1, half), middle_input);
    let rate3 = rate(&state.advanced(&rate2, half), middle_input);
    let rate4 = rate(&state.advanced(&rate3, step), end_input);
    let sixth = step / 6.0;
    State {
        displacement: state.displacement
            + (rate1.velocity + (rate2.velocity + rate3.velocity) * 2.0 + rate4.velocity) * sixth,
        velocity: state.velocity
            + (rate1.acceleration
                + (rate2.acceleration + rate3.acceleration) * 2.0
                + rate4.acceleration)
                * sixth,
    }
}
