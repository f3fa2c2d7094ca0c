//! The half-car's stationary response to an ISO 8608 road, in the frequency domain: the
//! expected values that one road sample's time-domain run only estimates.
//!
//! The half-car is linear while its tyres stay on the road, and the road is a stationary
//! random process, so the seat's acceleration PSD is |H(f)|² times the road's temporal PSD
//! G_h(f) = Gd(f/V)/V, with Gd the road's displacement PSD as the FMU synthesises it
//! (Gd(n0)·(n/n0)^−2 over 0.011–10 cycles/m, times the contact patch's enveloping
//! sin²(π n Lc)/(π n Lc)²). H is the transfer from the front wheel's road height to the seat:
//! with Z(ω) = K − ω²M + iωC and the rear wheel meeting the same road (l1 + l2)/V later,
//! q = Z⁻¹ B [(kt1 + iω ct1), (kt2 + iω ct2)·e^(−iω(l1+l2)/V)] h. The seat's vertical
//! acceleration is −ω² q_z2, its fore-aft one hs·ω²·q_θ1 (−hs·θ̈1); the tyre's dynamic force
//! is (kt + iω ct)(h − y) with y the frame's height over the wheel. Each r.m.s. is the square
//! root of the integral of the weighted PSD (midpoint rule on 2048 log-spaced bands of
//! 0.011–10 cycles/m), the mean square a long run of the FMU converges to while its tyres
//! keep contact. The seat's travel on its suspension is z2 − (z1 + ls·θ1). A tyre's force being Gaussian about its static load, the
//! probability that it would pull, Φ(−S/σ), says how often it leaves the road.

use harness_core::iso2631::{analog_response, Weighting};
use nalgebra::{Complex, Matrix3, Vector3};
use serde::Serialize;

use crate::model::PaperModel;

/// The spatial frequencies of the FMU's road, cycles/m.
pub(crate) const SPATIAL_FREQUENCY_RANGE: (f64, f64) = (0.011, 10.0);
pub(crate) const REFERENCE_SPATIAL_FREQUENCY: f64 = 0.1;

/// The ISO 8608 class whose range (half to twice its value) holds `roughness` (Gd(n0),
/// m³), 1 (A) to 8 (H), the nearest for values beyond A's or H's.
pub fn class_of_roughness(roughness: f64) -> u8 {
    let steps = (roughness / class_value(1)).log(4.0).round();
    (steps.clamp(0.0, 7.0) as u8) + 1
}

/// Gd(n0) of an ISO 8608 class, 1 (A) to 8 (H), m³ (the geometric mean of its range).
pub fn class_value(road_class: u8) -> f64 {
    16e-6 * 4f64.powi(i32::from(road_class.clamp(1, 8)) - 1)
}

/// The class's letter.
pub fn class_letter(road_class: u8) -> char {
    char::from(b'A' + road_class.clamp(1, 8) - 1)
}

/// The expected stationary response of the half-car on one road class at one speed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RoadResponse {
    pub road_class: u8,
    pub speed: f64,
    /// Unweighted r.m.s. of the seat's vertical acceleration, m/s².
    pub rms_z: f64,
    /// Weighted r.m.s.: z with Wk, x and y with Wd (ISO 2631-1 seated), m/s² (y is zero
    /// for the half-car, which does not roll).
    pub a_w_z: f64,
    pub a_w_x: f64,
    pub a_w_y: f64,
    /// R.m.s. of the tyres' dynamic forces (front, rear; the full vehicle's: the tyre of
    /// each axle likeliest to leave the road), N.
    pub tyre_force_rms: [f64; 2],
    /// The tyres' static loads, N.
    pub static_loads: [f64; 2],
    /// The probability that each tyre would pull on the road (its force below zero), the
    /// fraction of the time a Gaussian force spends there.
    pub contact_loss_probability: [f64; 2],
    /// R.m.s. of the seat's travel on its suspension, m.
    pub seat_travel_rms: f64,
}

impl RoadResponse {
    /// The dominant k·a_w (health factors: 1.4 for x and y, 1 for z), m/s².
    pub fn dominant_a_w(&self) -> f64 {
        (1.4 * self.a_w_x).max(1.4 * self.a_w_y).max(self.a_w_z)
    }

    /// The vibration total value with the health factors, √((1.4·a_wx)² + (1.4·a_wy)² +
    /// a_wz²), m/s²: it counts every axis, where the dominant one alone does not see the
    /// seat's suspension when a horizontal axis, which the suspension does not isolate,
    /// dominates.
    pub fn vibration_total_value(&self) -> f64 {
        (1.4 * self.a_w_x).hypot(1.4 * self.a_w_y).hypot(self.a_w_z)
    }

    /// A(8) for `hours` a day of this ride, m/s².
    pub fn a8(&self, hours: f64) -> f64 {
        self.dominant_a_w() * (hours / 8.0).sqrt()
    }

    /// The VDV expected for `hours` of this ride, m/s^1.75: a Gaussian process has
    /// E[a⁴] = 3·a_w⁴, so VDV = (3·(k·a_w)⁴·T)^¼ (the larger of 1.4·x and z).
    pub fn vdv(&self, hours: f64) -> f64 {
        let duration = hours * 3600.0;
        [1.4 * self.a_w_x, 1.4 * self.a_w_y, self.a_w_z]
            .map(|a_w| (3.0 * a_w.powi(4) * duration).powf(0.25))
            .into_iter()
            .fold(0.0, f64::max)
    }

    /// The larger tyre's expected fraction of the time off the road.
    pub fn largest_contact_loss(&self) -> f64 {
        self.contact_loss_probability
            .iter()
            .fold(0.0, |most: f64, &value| most.max(value))
    }

    /// The response to a road `scale` times rougher in height: the model is linear, so every
    /// r.m.s. scales with it, and the tyres' probabilities of leaving the road follow.
    pub fn scaled(&self, scale: f64) -> RoadResponse {
        let tyre_force_rms = self.tyre_force_rms.map(|rms| rms * scale);
        RoadResponse {
            rms_z: self.rms_z * scale,
            a_w_z: self.a_w_z * scale,
            a_w_x: self.a_w_x * scale,
            a_w_y: self.a_w_y * scale,
            seat_travel_rms: self.seat_travel_rms * scale,
            tyre_force_rms,
            contact_loss_probability: contact_loss_probabilities(self.static_loads, tyre_force_rms),
            ..*self
        }
    }
}

/// The half-car's terms the response needs, from the model (`None` for the paper's model).
struct HalfCar {
    mass: Matrix3<f64>,
    damping: Matrix3<f64>,
    stiffness: Matrix3<f64>,
    tyre_stiffness: [f64; 2],
    tyre_damping: [f64; 2],
    /// l1 and −l2.
    wheel_positions: [f64; 2],
    seat_position: f64,
    seat_height: f64,
    /// g while the seat's x senses gravity's component g·θ1, zero otherwise, m/s².
    sensed_gravity: f64,
    static_loads: [f64; 2],
}

impl HalfCar {
    fn of(model: &PaperModel) -> Option<HalfCar> {
        let terms = model.half_car?;
        let (mass, damping, stiffness) = model.matrices();
        let displacement = model.static_displacement()?;
        let frame_at = |x: f64| displacement[0] + x * displacement[1];
        Some(HalfCar {
            mass,
            damping,
            stiffness,
            tyre_stiffness: [terms.kt1, terms.kt2],
            tyre_damping: [terms.ct1, terms.ct2],
            wheel_positions: [terms.l1, -terms.l2],
            seat_position: terms.ls,
            seat_height: terms.hs,
            sensed_gravity: if terms.tilting { terms.g } else { 0.0 },
            static_loads: [
                -terms.kt1 * frame_at(terms.l1),
                -terms.kt2 * frame_at(-terms.l2),
            ],
        })
    }
}

/// The expected response of the half-car `model` on `road_class` at `speed` (m/s); `None`
/// for the paper's model or a speed that is not positive.
pub fn road_response(model: &PaperModel, road_class: u8, speed: f64) -> Option<RoadResponse> {
    let terms = model.half_car?;
    let spectrum = RoadSpectrum::new(road_class, speed, terms.lc)?;
    spectrum.response(model)
}

/// Points of the frequency grid, log-spaced over the road's spatial frequencies: the
/// integrands are smooth on it (the rear wheel's delay turns them once per 1/(l1 + l2)
/// cycles/m, over ten points at 10 cycles/m; the modes' peaks span several points).
const GRID_POINTS: usize = 2048;

/// The road as the seat's response integrates it, for one class, speed and contact length:
/// at each point of the grid, the angular frequency, the road's mean square height in the
/// point's band (Gd(n)·Δn·envelope²) and the squared weightings Wk and Wd there.
#[derive(Debug, Clone)]
pub struct RoadSpectrum {
    road_class: u8,
    speed: f64,
    points: Vec<SpectrumPoint>,
}

#[derive(Debug, Clone, Copy)]
pub(crate) struct SpectrumPoint {
    pub omega: f64,
    pub height_square: f64,
    pub wk_square: f64,
    pub wd_square: f64,
}

impl RoadSpectrum {
    pub(crate) fn points(&self) -> &[SpectrumPoint] {
        &self.points
    }

    pub fn road_class(&self) -> u8 {
        self.road_class
    }

    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// The spectrum of `road_class` at `speed` (m/s) for `contact_length` (m); `None` for a
    /// speed that is not positive.
    pub fn new(road_class: u8, speed: f64, contact_length: f64) -> Option<RoadSpectrum> {
        RoadSpectrum::with_roughness(class_value(road_class), road_class, speed, contact_length)
    }

    /// The spectrum of a road of Gd(n0) = `reference` (m³), reported as of `road_class`.
    pub fn with_roughness(
        reference: f64,
        road_class: u8,
        speed: f64,
        contact_length: f64,
    ) -> Option<RoadSpectrum> {
        if !(speed > 0.0 && speed.is_finite() && reference.is_finite() && reference >= 0.0) {
            return None;
        }
        let (low, high) = SPATIAL_FREQUENCY_RANGE;
        let log_step = (high / low).ln() / GRID_POINTS as f64;
        let points = (0..GRID_POINTS)
            .map(|index| {
                // The midpoint of each log band, and the band's width in cycles/m.
                let spatial = low * (log_step * (index as f64 + 0.5)).exp();
                let band = low * (log_step * (index as f64 + 1.0)).exp()
                    - low * (log_step * index as f64).exp();
                let envelope = enveloping(spatial, contact_length);
                let frequency = spatial * speed;
                SpectrumPoint {
                    omega: 2.0 * std::f64::consts::PI * frequency,
                    height_square: reference
                        * (spatial / REFERENCE_SPATIAL_FREQUENCY).powi(-2)
                        * band
                        * envelope
                        * envelope,
                    wk_square: analog_response(Weighting::Wk, frequency).norm_sqr(),
                    wd_square: analog_response(Weighting::Wd, frequency).norm_sqr(),
                }
            })
            .collect();
        Some(RoadSpectrum {
            road_class,
            speed,
            points,
        })
    }

    /// The expected response of the half-car `model` (its own speed and class aside: this
    /// spectrum's); `None` for the paper's model.
    pub fn response(&self, model: &PaperModel) -> Option<RoadResponse> {
        if model.half_car?.roll.is_some() {
            return crate::full_vehicle_response::response(self, model);
        }
        let car = HalfCar::of(model)?;
        let delay = (car.wheel_positions[0] - car.wheel_positions[1]) / self.speed;
        let mut sums = [0.0f64; 6];
        for point in &self.points {
            let Some(gains) = unit_height_response(&car, point.omega, delay) else {
                continue;
            };
            let z = gains.seat_z.norm_sqr();
            sums[0] += z * point.height_square;
            sums[1] += point.wk_square * z * point.height_square;
            sums[2] += point.wd_square * gains.seat_x.norm_sqr() * point.height_square;
            sums[3] += gains.tyre_forces[0].norm_sqr() * point.height_square;
            sums[4] += gains.tyre_forces[1].norm_sqr() * point.height_square;
            sums[5] += gains.seat_travel.norm_sqr() * point.height_square;
        }
        let [rms_z, a_w_z, a_w_x, front, rear, seat_travel_rms] = sums.map(f64::sqrt);
        let tyre_force_rms = [front, rear];
        let contact_loss_probability = contact_loss_probabilities(car.static_loads, tyre_force_rms);
        Some(RoadResponse {
            road_class: self.road_class,
            speed: self.speed,
            rms_z,
            a_w_z,
            a_w_x,
            a_w_y: 0.0,
            tyre_force_rms,
            static_loads: car.static_loads,
            contact_loss_probability,
            seat_travel_rms,
        })
    }
}

/// The probability that each tyre's Gaussian force, about its static load with r.m.s.
/// `force_rms`, is below zero: Φ(−S/σ).
pub(crate) fn contact_loss_probabilities(static_loads: [f64; 2], force_rms: [f64; 2]) -> [f64; 2] {
    std::array::from_fn(|wheel| {
        let sigma = force_rms[wheel];
        if sigma > 0.0 {
            0.5 * libm::erfc(static_loads[wheel] / (sigma * std::f64::consts::SQRT_2))
        } else {
            0.0
        }
    })
}

/// The contact patch's moving average over `contact_length` at spatial frequency `n`.
pub(crate) fn enveloping(n: f64, contact_length: f64) -> f64 {
    let argument = std::f64::consts::PI * n * contact_length;
    if argument == 0.0 {
        1.0
    } else {
        argument.sin() / argument
    }
}

/// The half-car's coordinates [z1, θ1, z2] in response to a unit road height under the front
/// wheel at angular frequency `omega` and `speed` (m/s); `None` for the paper's model.
pub(crate) fn half_car_coordinates(
    model: &PaperModel,
    speed: f64,
    omega: f64,
) -> Option<Vector3<Complex<f64>>> {
    let car = HalfCar::of(model)?;
    let delay = (car.wheel_positions[0] - car.wheel_positions[1]) / speed;
    Some(unit_height_response(&car, omega, delay)?.coordinates)
}

/// The responses to a unit road height under the front wheel at angular frequency `omega`.
struct Gains {
    coordinates: Vector3<Complex<f64>>,
    seat_z: Complex<f64>,
    seat_travel: Complex<f64>,
    seat_x: Complex<f64>,
    tyre_forces: [Complex<f64>; 2],
}

fn unit_height_response(car: &HalfCar, omega: f64, delay: f64) -> Option<Gains> {
    let i = Complex::new(0.0, 1.0);
    let impedance = (car.stiffness - car.mass * (omega * omega))
        .map(|value| Complex::new(value, 0.0))
        + car.damping.map(|value| i * (omega * value));
    let heights = [Complex::new(1.0, 0.0), (-i * omega * delay).exp()];
    let tyre = |wheel: usize| car.tyre_stiffness[wheel] + i * omega * car.tyre_damping[wheel];
    let wheel_forces = [tyre(0) * heights[0], tyre(1) * heights[1]];
    let [l1, minus_l2] = car.wheel_positions;
    let force = Vector3::new(
        wheel_forces[0] + wheel_forces[1],
        wheel_forces[0] * l1 + wheel_forces[1] * minus_l2,
        Complex::new(0.0, 0.0),
    );
    let q = impedance.lu().solve(&force)?;
    let frame_at = |position: f64| q[0] + q[1] * position;
    Some(Gains {
        coordinates: q,
        seat_z: -q[2] * (omega * omega),
        seat_travel: q[2] - frame_at(car.seat_position),
        seat_x: q[1] * (car.seat_height * omega * omega + car.sensed_gravity),
        tyre_forces: [
            tyre(0) * (heights[0] - frame_at(l1)),
            tyre(1) * (heights[1] - frame_at(minus_l2)),
        ],
    })
}
