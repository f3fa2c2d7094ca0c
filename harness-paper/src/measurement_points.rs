//! The model's accelerations at the points a field campaign measures (the seat pad, the
//! floor at the seat mounting, the digging unit on the frame), in the frequency domain: for
//! each independent source of road heights, the complex gain from the left track's height
//! to each point's x, y and z, and the road's temporal height spectrum they multiply.
//!
//! With these, a point's expected PSD is G_h(f)·Σ_sources |H|², the cross-spectrum of two
//! points G_h(f)·Σ_sources conj(H_floor)·H_seat, and the floor-to-seat transmissibility the
//! H1 estimator converges to is their ratio: what a campaign's records are compared with,
//! whatever road sample they were taken on. The gains follow the FMU's outputs
//! (`floor_acceleration_*`, `digging_unit_acceleration_*`): a frame point at (x, y) at
//! height h above the pitch axis moves up by z1 + x·θ1 + y·φ1, back by h·θ1 and right by h·φ1,
//! and, tilting, senses g·θ1 and g·φ1 of gravity.

use nalgebra::Complex;

use crate::model::PaperModel;
use crate::road_response::REFERENCE_SPATIAL_FREQUENCY;

/// A measured point of the machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Point {
    Seat,
    Floor,
    DiggingUnit,
}

impl Point {
    pub const ALL: [Point; 3] = [Point::Seat, Point::Floor, Point::DiggingUnit];

    pub fn name(self) -> &'static str {
        match self {
            Point::Seat => "seat",
            Point::Floor => "floor",
            Point::DiggingUnit => "digging unit",
        }
    }

    /// The point's place in [`Point::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }
}

/// An axis's index in the gains: 0 x, 1 y, 2 z.
pub fn axis_index(axis: harness_core::iso2631::Axis) -> usize {
    match axis {
        harness_core::iso2631::Axis::X => 0,
        harness_core::iso2631::Axis::Y => 1,
        harness_core::iso2631::Axis::Z => 2,
    }
}

/// One source's gains: per point, x, y and z, (m/s²) per m of the left track's height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SourceGains {
    gains: [[Complex<f64>; 3]; 3],
}

impl SourceGains {
    /// The gain of `point`'s axis (0 x, 1 y, 2 z).
    pub fn gain(&self, point: Point, axis: usize) -> Complex<f64> {
        self.gains[point.index()][axis]
    }
}

/// The gains of every independent road source at angular frequency `omega` (rad/s) and
/// `speed` (m/s): one for the half-car, two for the full vehicle (see
/// [`crate::full_vehicle_response`]); `None` for the paper's model (it has no road) or a
/// singular system.
pub fn source_gains(model: &PaperModel, speed: f64, omega: f64) -> Option<Vec<SourceGains>> {
    let terms = model.half_car?;
    let square = omega * omega;
    let gravity = if terms.tilting { terms.g } else { 0.0 };
    let horizontal = |height: f64| height * square + gravity;
    let [digging_x, digging_y, digging_h] = terms.points.digging_unit;
    let floor_h = terms.points.floor_height;
    // [z1, θ1, φ1, z2] per source.
    let coordinates: Vec<[Complex<f64>; 4]> = match terms.roll {
        None => {
            let q = crate::road_response::half_car_coordinates(model, speed, omega)?;
            vec![[q[0], q[1], Complex::new(0.0, 0.0), q[2]]]
        }
        Some(_) => crate::full_vehicle_response::source_coordinates(model, speed, omega)?
            .iter()
            .map(|q| [q[0], q[1], q[2], q[3]])
            .collect(),
    };
    let seat_y = terms.roll.map_or(0.0, |roll| roll.ys);
    Some(
        coordinates
            .into_iter()
            .map(|[heave, pitch, roll, seat]| {
                let vertical = |x: f64, y: f64| -(heave + pitch * x + roll * y) * square;
                let point = |x: f64, y: f64, height: f64| {
                    [
                        pitch * horizontal(height),
                        roll * horizontal(height),
                        vertical(x, y),
                    ]
                };
                SourceGains {
                    gains: [
                        [
                            pitch * horizontal(terms.hs),
                            roll * horizontal(terms.hs),
                            -seat * square,
                        ],
                        point(terms.ls, seat_y, floor_h),
                        point(digging_x, digging_y, digging_h),
                    ],
                }
            })
            .collect(),
    )
}

/// The one-sided PSD of the left track's height under a tyre moving at `speed` (m/s), at
/// `frequency_hz`, for a road of Gd(n0) = `roughness` (m³) enveloped over `contact_length`
/// (m), as the FMU synthesises it: Gd(n0)·(n/n0)^−2·envelope(n)²/V over 0.011–10
/// cycles/m, zero outside, m²/Hz.
pub fn road_height_density(
    roughness: f64,
    speed: f64,
    contact_length: f64,
    frequency_hz: f64,
) -> f64 {
    let spatial = frequency_hz / speed;
    let (low, high) = crate::road_response::SPATIAL_FREQUENCY_RANGE;
    if !(low..=high).contains(&spatial) {
        return 0.0;
    }
    let envelope = crate::road_response::enveloping(spatial, contact_length);
    roughness * (spatial / REFERENCE_SPATIAL_FREQUENCY).powi(-2) * envelope * envelope / speed
}

/// The expected weighted r.m.s. (ISO 2631-1 seated: Wd in x and y, Wk in z) of each point's
/// axes, [point][axis], on a road of Gd(n0) = `roughness` (m³) at `speed` (m/s), m/s²;
/// `None` for the paper's model.
pub fn expected_a_w(model: &PaperModel, roughness: f64, speed: f64) -> Option<[[f64; 3]; 3]> {
    let terms = model.half_car?;
    let spectrum = crate::road_response::RoadSpectrum::with_roughness(
        roughness,
        crate::road_response::class_of_roughness(roughness),
        speed,
        terms.lc,
    )?;
    let mut sums = [[0.0f64; 3]; 3];
    for point in spectrum.points() {
        let Some(sources) = source_gains(model, speed, point.omega) else {
            continue;
        };
        let weightings = [point.wd_square, point.wd_square, point.wk_square];
        for source in &sources {
            for measured in Point::ALL {
                for axis in 0..3 {
                    sums[measured.index()][axis] += weightings[axis]
                        * source.gain(measured, axis).norm_sqr()
                        * point.height_square;
                }
            }
        }
    }
    Some(sums.map(|axes| axes.map(f64::sqrt)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model(name: &str) -> PaperModel {
        use crate::model::{HalfCarTerms, MeasurementPoints, RollTerms};
        PaperModel {
            m1: 625.0,
            i1: 500.0,
            k1: 0.0,
            c1: 0.0,
            m2: 80.0,
            k2: 10_000.0,
            c2: 400.0,
            v: 1.39,
            lambda: 1.0,
            half_car: Some(HalfCarTerms {
                kt1: 150_000.0,
                kt2: 150_000.0,
                ct1: 1500.0,
                ct2: 1500.0,
                l1: 0.75,
                l2: 0.75,
                ls: 0.5,
                g: 9.806_65,
                hs: 1.0,
                lc: 0.25,
                road_class: 3,
                road_roughness: 0.0,
                tilting: true,
                roll: (name == "full").then_some(RollTerms {
                    bf: 1.5,
                    br: 1.5,
                    i1_roll: 170.0,
                    ys: 0.2,
                    identical_tracks: false,
                    front_pivots: true,
                }),
                points: MeasurementPoints::DEFAULT,
            }),
        }
    }

    #[test]
    fn the_seat_point_gives_the_road_responses_a_w() {
        // Two independent paths to the seat's a_w: the road response's own gains and the
        // measurement points' on the same grid.
        for name in ["half", "full"] {
            let model = model(name);
            let response = crate::road_response::road_response(&model, 3, 1.39).unwrap();
            let points = expected_a_w(&model, crate::road_response::class_value(3), 1.39).unwrap();
            for (axis, expected) in [response.a_w_x, response.a_w_y, response.a_w_z]
                .iter()
                .enumerate()
            {
                let got = points[Point::Seat.index()][axis];
                assert!(
                    (got - expected).abs() <= 1e-12 * expected.max(1e-30),
                    "{name} {axis}: {got} {expected}"
                );
            }
        }
    }

    #[test]
    fn the_seat_over_the_floor_is_the_seats_own_suspension_in_z() {
        // The seat is a mass m2 on k2 and c2 over the floor: H = (k2 + iωc2)/(k2 − ω²m2 + iωc2),
        // whatever the frame does, in each source alike.
        for name in ["half", "full"] {
            let model = model(name);
            for frequency in [0.7, 1.8, 4.0, 11.0] {
                let omega = 2.0 * std::f64::consts::PI * frequency;
                let expected = Complex::new(model.k2, omega * model.c2)
                    / Complex::new(model.k2 - omega * omega * model.m2, omega * model.c2);
                for source in source_gains(&model, 1.39, omega).unwrap() {
                    let ratio = source.gain(Point::Seat, 2) / source.gain(Point::Floor, 2);
                    assert!(
                        (ratio - expected).norm() < 1e-9 * expected.norm(),
                        "{name} {frequency}"
                    );
                }
            }
        }
    }
}
