//! The full vehicle's stationary response to an ISO 8608 road in the frequency domain:
//! heave, pitch and roll of the frame on four tyres over two wheel tracks, and the seat.
//!
//! Written from the equations of motion (the README's), independently of the FMU's code:
//! q = [z1, θ1, φ1, z2], tyre i at (x_i, y_i) with half its axle's kt and ct, the seat on k2
//! and c2 at (ls, ys). With e_i = [1, x_i, y_i, 0] and s = [−1, −ls, −ys, 1] (the seat
//! spring's extension is sᵀq),
//!
//!   K = Σ kt_i·e_i·e_iᵀ + k2·s·sᵀ,  C = Σ ct_i·e_i·e_iᵀ + c2·s·sᵀ,  M = diag(m1, I1, I1_roll, m2),
//!
//! and the road heights h_i under the tyres force F = Σ (kt_i + iω·ct_i)·h_i·e_i, so
//! q = (K − ω²M + iωC)⁻¹ F. The right track is γ(n) times the left one plus √(1 − γ²)
//! times an independent track of the same spectrum (γ the coherence of two tracks bf apart
//! on an isotropic road, ρ·K1(ρ) with ρ = 2π·n·bf; γ = 1 for identical tracks), and each
//! rear tyre meets its front tyre's road (l1 + l2)/V later. Each output's PSD is then
//! (|H_A|² + |H_B|²)·G_h, with H_A its response to the left track (the right one following
//! it by γ) and H_B its response to the independent part of the right one. The seat's
//! axes: z = −ω²·q_z2; x = (hs·ω² + g)·q_θ1 and y = (hs·ω² + g)·q_φ1, g dropped when the seat
//! reports the inertial acceleration alone; each tyre's force (kt_i + iω·ct_i)·(h_i −
//! e_iᵀq). A pivoting front axle passes no roll moment: its tyres act at y = 0 (their forces'
//! sum is then that of one tyre over the tracks' mean height; each carries half of it).
//! K1 is `puruspe`'s, not the FMU's approximation.

use nalgebra::{Complex, Matrix4, Vector4};

use crate::model::{HalfCarTerms, PaperModel, RollTerms};
use crate::road_response::{contact_loss_probabilities, RoadResponse, RoadSpectrum};

/// The vehicle's data the response needs.
struct Vehicle {
    mass: Matrix4<f64>,
    damping: Matrix4<f64>,
    stiffness: Matrix4<f64>,
    levers: [Vector4<f64>; 4],
    tyre_stiffness: [f64; 4],
    tyre_damping: [f64; 4],
    seat_lever: Vector4<f64>,
    seat_height: f64,
    sensed_gravity: f64,
    static_loads: [f64; 4],
    track_width: f64,
    identical_tracks: bool,
    front_pivots: bool,
}

impl Vehicle {
    fn of(model: &PaperModel, terms: &HalfCarTerms, roll: &RollTerms) -> Option<Vehicle> {
        // A pivoting front axle's tyres push on its pin, on the centre line.
        let front = if roll.front_pivots {
            0.0
        } else {
            0.5 * roll.bf
        };
        let positions = [
            (terms.l1, front),
            (terms.l1, -front),
            (-terms.l2, 0.5 * roll.br),
            (-terms.l2, -0.5 * roll.br),
        ];
        let levers = positions.map(|(x, y)| Vector4::new(1.0, x, y, 0.0));
        let tyre_stiffness = [terms.kt1, terms.kt1, terms.kt2, terms.kt2].map(|k| 0.5 * k);
        let tyre_damping = [terms.ct1, terms.ct1, terms.ct2, terms.ct2].map(|c| 0.5 * c);
        let seat_lever = Vector4::new(-1.0, -terms.ls, -roll.ys, 1.0);
        let matrix = |tyres: &[f64; 4], seat: f64| {
            let mut matrix = seat_lever * seat_lever.transpose() * seat;
            for (lever, coefficient) in levers.iter().zip(tyres) {
                matrix += lever * lever.transpose() * *coefficient;
            }
            matrix
        };
        let stiffness = matrix(&tyre_stiffness, model.k2);
        let weight = Vector4::new(-model.m1 * terms.g, 0.0, 0.0, -model.m2 * terms.g);
        let static_displacement = stiffness.lu().solve(&weight)?;
        let static_loads = std::array::from_fn(|tyre| {
            -tyre_stiffness[tyre] * levers[tyre].dot(&static_displacement)
        });
        Some(Vehicle {
            mass: Matrix4::from_diagonal(&Vector4::new(model.m1, model.i1, roll.i1_roll, model.m2)),
            damping: matrix(&tyre_damping, model.c2),
            stiffness,
            levers,
            tyre_stiffness,
            tyre_damping,
            seat_lever,
            seat_height: terms.hs,
            sensed_gravity: if terms.tilting { terms.g } else { 0.0 },
            static_loads,
            track_width: roll.bf,
            identical_tracks: roll.identical_tracks,
            front_pivots: roll.front_pivots,
        })
    }
}

/// The outputs' responses to one source of road heights at one frequency.
struct Gains {
    seat: [Complex<f64>; 3],
    travel: Complex<f64>,
    tyre_forces: [Complex<f64>; 4],
}

fn gains(vehicle: &Vehicle, omega: f64, heights: [Complex<f64>; 4]) -> Option<Gains> {
    let i = Complex::new(0.0, 1.0);
    let tyre =
        |index: usize| vehicle.tyre_stiffness[index] + i * omega * vehicle.tyre_damping[index];
    let q = solve(vehicle, omega, heights)?;
    let horizontal = vehicle.seat_height * omega * omega + vehicle.sensed_gravity;
    let mut tyre_forces: [Complex<f64>; 4] = std::array::from_fn(|index| {
        tyre(index) * (heights[index] - real_vector(&vehicle.levers[index]).dot(&q))
    });
    if vehicle.front_pivots {
        // The pin shares the axle's force equally between its tyres.
        let half = (tyre_forces[0] + tyre_forces[1]) * 0.5;
        tyre_forces[0] = half;
        tyre_forces[1] = half;
    }
    Some(Gains {
        seat: [
            q[1] * horizontal,
            q[2] * horizontal,
            -q[3] * (omega * omega),
        ],
        travel: real_vector(&vehicle.seat_lever).dot(&q),
        tyre_forces,
    })
}

fn real_vector(vector: &Vector4<f64>) -> Vector4<Complex<f64>> {
    vector.map(|value| Complex::new(value, 0.0))
}

/// The full vehicle's coordinates [z1, θ1, φ1, z2] in response to each independent source of
/// road heights at angular frequency `omega` and `speed` (m/s), for a unit height PSD of
/// the left track: the left track (the right one following it by the coherence γ), then the
/// right track's independent part. `None` for a model without roll or a singular system.
pub(crate) fn source_coordinates(
    model: &PaperModel,
    speed: f64,
    omega: f64,
) -> Option<[Vector4<Complex<f64>>; 2]> {
    let terms = model.half_car?;
    let roll = terms.roll?;
    let vehicle = Vehicle::of(model, &terms, &roll)?;
    let delay = (terms.l1 + terms.l2) / speed;
    let gamma = coherence(&vehicle, omega / (2.0 * std::f64::consts::PI * speed));
    let independent = (1.0 - gamma * gamma).sqrt();
    let one = Complex::new(1.0, 0.0);
    let zero = Complex::new(0.0, 0.0);
    let rear = (-Complex::new(0.0, 1.0) * omega * delay).exp();
    let sources = [
        [one, one * gamma, rear, rear * gamma],
        [zero, one * independent, zero, rear * independent],
    ];
    let mut coordinates = [Vector4::zeros(); 2];
    for (slot, heights) in coordinates.iter_mut().zip(sources) {
        *slot = solve(&vehicle, omega, heights)?;
    }
    Some(coordinates)
}

/// q = (K − ω²M + iωC)⁻¹ F for the road heights `heights` under the four tyres.
fn solve(
    vehicle: &Vehicle,
    omega: f64,
    heights: [Complex<f64>; 4],
) -> Option<Vector4<Complex<f64>>> {
    let i = Complex::new(0.0, 1.0);
    let real = |matrix: &Matrix4<f64>| matrix.map(|value| Complex::new(value, 0.0));
    let impedance = real(&(vehicle.stiffness - vehicle.mass * (omega * omega)))
        + real(&vehicle.damping) * (i * omega);
    let tyre =
        |index: usize| vehicle.tyre_stiffness[index] + i * omega * vehicle.tyre_damping[index];
    let mut force = Vector4::<Complex<f64>>::zeros();
    for (index, height) in heights.iter().enumerate() {
        force += real_vector(&vehicle.levers[index]) * (tyre(index) * height);
    }
    impedance.lu().solve(&force)
}

/// The coherence of the two tracks at spatial frequency `frequency` (cycles/m).
fn coherence(vehicle: &Vehicle, frequency: f64) -> f64 {
    if vehicle.identical_tracks {
        return 1.0;
    }
    let rho = 2.0 * std::f64::consts::PI * frequency * vehicle.track_width;
    if rho <= 0.0 {
        1.0
    } else {
        (rho * puruspe::Kn(1, rho)).clamp(0.0, 1.0)
    }
}

/// The expected response of the full vehicle `model` on `spectrum`'s road; `None` for a
/// model without roll or a singular system.
pub fn response(spectrum: &RoadSpectrum, model: &PaperModel) -> Option<RoadResponse> {
    let terms = model.half_car?;
    let roll = terms.roll?;
    let vehicle = Vehicle::of(model, &terms, &roll)?;
    let speed = spectrum.speed();
    let delay = (terms.l1 + terms.l2) / speed;
    let one = Complex::new(1.0, 0.0);
    let zero = Complex::new(0.0, 0.0);
    // Sums of |H|²·G·Δn: unweighted z, weighted x, y, z, the travel, each tyre's force.
    let mut rms_z = 0.0;
    let mut weighted = [0.0f64; 3];
    let mut travel = 0.0;
    let mut tyres = [0.0f64; 4];
    for point in spectrum.points() {
        let omega = point.omega;
        let gamma = coherence(&vehicle, omega / (2.0 * std::f64::consts::PI * speed));
        let independent = (1.0 - gamma * gamma).sqrt();
        let rear = (-Complex::new(0.0, 1.0) * omega * delay).exp();
        let sources = [
            [one, one * gamma, rear, rear * gamma],
            [zero, one * independent, zero, rear * independent],
        ];
        for heights in sources {
            let Some(gains) = gains(&vehicle, omega, heights) else {
                continue;
            };
            let weightings = [point.wd_square, point.wd_square, point.wk_square];
            for axis in 0..3 {
                weighted[axis] +=
                    weightings[axis] * gains.seat[axis].norm_sqr() * point.height_square;
            }
            rms_z += gains.seat[2].norm_sqr() * point.height_square;
            travel += gains.travel.norm_sqr() * point.height_square;
            for (sum, force) in tyres.iter_mut().zip(gains.tyre_forces) {
                *sum += force.norm_sqr() * point.height_square;
            }
        }
    }
    let tyre_rms = tyres.map(f64::sqrt);
    // Of each axle, the tyre likeliest to leave the road.
    let pick = |left: usize| {
        let probabilities = contact_loss_probabilities(
            [vehicle.static_loads[left], vehicle.static_loads[left + 1]],
            [tyre_rms[left], tyre_rms[left + 1]],
        );
        if probabilities[1] > probabilities[0] {
            left + 1
        } else {
            left
        }
    };
    let (front, rear) = (pick(0), pick(2));
    let static_loads = [vehicle.static_loads[front], vehicle.static_loads[rear]];
    let tyre_force_rms = [tyre_rms[front], tyre_rms[rear]];
    Some(RoadResponse {
        road_class: spectrum.road_class(),
        speed,
        rms_z: rms_z.sqrt(),
        a_w_z: weighted[2].sqrt(),
        a_w_x: weighted[0].sqrt(),
        a_w_y: weighted[1].sqrt(),
        tyre_force_rms,
        static_loads,
        contact_loss_probability: contact_loss_probabilities(static_loads, tyre_force_rms),
        seat_travel_rms: travel.sqrt(),
    })
}
