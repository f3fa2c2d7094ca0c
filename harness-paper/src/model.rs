//! The seat–harvester FMU's models as matrices, written out here independently of the FMU's
//! code (the paper's eqs 6–8, or the half-car's): their modes (by the generic modal
//! analysis), the terrain forcing frequency and the half-car's static equilibrium, which
//! explain the spectra and check the FMU.

use std::collections::BTreeMap;

use harness_core::analysis::modal::Mode;
use harness_core::analysis::spectral::{Forcing, PeakExplanations};
use harness_core::fmu::{Assignment, ModelInfo, Value};
use nalgebra::{DMatrix, Matrix3};
use serde::Serialize;

/// The parameters of the paper's model that shape its modes and its forcing.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PaperModel {
    pub m1: f64,
    pub i1: f64,
    pub k1: f64,
    pub c1: f64,
    pub m2: f64,
    pub k2: f64,
    pub c2: f64,
    pub v: f64,
    pub lambda: f64,
    /// The half-car's terms, when `model = half_car`.
    pub half_car: Option<HalfCarTerms>,
}

/// What the half-car adds: tyres at l1 ahead of and l2 behind the frame's centre of mass,
/// the seat mounted at ls ahead of it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HalfCarTerms {
    pub kt1: f64,
    pub kt2: f64,
    pub ct1: f64,
    pub ct2: f64,
    pub l1: f64,
    pub l2: f64,
    pub ls: f64,
    pub g: f64,
    /// The seat's height above the pitch axis, m (the fore-aft axis).
    pub hs: f64,
    /// The tyres' contact length, m (the road's enveloping).
    pub lc: f64,
    /// The ISO 8608 road class, 1 (A) to 8 (H).
    pub road_class: u8,
    /// The road's Gd(n0) when set apart from the class (`Gd0`), m³; 0: the class's value.
    pub road_roughness: f64,
    /// Whether the seat's x (and y) report what an accelerometer on the tilting frame
    /// senses, gravity's component g·θ1 (g·φ1) included (`seat_axes = tilting`).
    pub tilting: bool,
    /// The full vehicle's roll terms, when `model = full_vehicle`.
    pub roll: Option<RollTerms>,
    /// The frame's measurement points: the floor at the seat mounting and the digging unit.
    pub points: MeasurementPoints,
}

/// Where the frame's accelerometers sit: the floor under the seat (at the seat mounting, ls
/// and ys, at height hf) and a second frame point, the digging unit (xd, yd, hd); heights
/// above the pitch axis, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeasurementPoints {
    pub floor_height: f64,
    pub digging_unit: [f64; 3],
}

impl MeasurementPoints {
    /// The FMU's defaults, for an FMU from before the measurement points.
    pub const DEFAULT: MeasurementPoints = MeasurementPoints {
        floor_height: 0.5,
        digging_unit: [1.2, 0.0, -0.3],
    };
}

/// What the full vehicle adds to the half-car: two wheel tracks, the frame's roll.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RollTerms {
    /// Front and rear track widths, m.
    pub bf: f64,
    pub br: f64,
    /// The frame's roll moment of inertia, kg·m².
    pub i1_roll: f64,
    /// The seat mounting's position left of the centre line, m.
    pub ys: f64,
    /// Whether both tracks are the same profile (`tracks = identical`); otherwise they have
    /// an isotropic road's coherence.
    pub identical_tracks: bool,
    /// Whether the front axle pivots about a longitudinal pin (`front_axle = pivoting`): it
    /// passes no roll moment.
    pub front_pivots: bool,
}

impl PaperModel {
    /// The start values of an FMU with the paper's variables, overridden by `values`
    /// (name → value). Returns `None` when a variable is missing (not the paper's model).
    pub fn from_values(info: &ModelInfo, values: &BTreeMap<String, f64>) -> Option<PaperModel> {
        let value = |name: &str| {
            values
                .get(name)
                .copied()
                .or_else(|| info.variable(name)?.start.as_ref()?.parse().ok())
        };
        let model = value("model")?;
        let roll = if model == 3.0 {
            Some(RollTerms {
                bf: value("bf")?,
                br: value("br")?,
                i1_roll: value("I1_roll")?,
                ys: value("ys")?,
                identical_tracks: value("tracks")? == 2.0,
                front_pivots: value("front_axle")? == 1.0,
            })
        } else {
            None
        };
        let half_car = if model == 2.0 || model == 3.0 {
            Some(HalfCarTerms {
                kt1: value("kt1")?,
                kt2: value("kt2")?,
                ct1: value("ct1")?,
                ct2: value("ct2")?,
                l1: value("l1")?,
                l2: value("l2")?,
                ls: value("ls")?,
                g: value("g")?,
                hs: value("hs")?,
                lc: value("Lc")?,
                road_class: value("road_class")? as u8,
                // An FMU from before `seat_axes` reported the inertial x alone.
                tilting: value("seat_axes").unwrap_or(2.0) == 1.0,
                roll,
                points: MeasurementPoints {
                    floor_height: value("hf").unwrap_or(MeasurementPoints::DEFAULT.floor_height),
                    digging_unit: [
                        value("xd").unwrap_or(MeasurementPoints::DEFAULT.digging_unit[0]),
                        value("yd").unwrap_or(MeasurementPoints::DEFAULT.digging_unit[1]),
                        value("hd").unwrap_or(MeasurementPoints::DEFAULT.digging_unit[2]),
                    ],
                },
                road_roughness: value("Gd0").unwrap_or(0.0),
            })
        } else {
            None
        };
        Some(PaperModel {
            half_car,
            m1: value("m1")?,
            i1: value("I1")?,
            k1: value("k1")?,
            c1: value("c1")?,
            m2: value("m2")?,
            k2: value("k2")?,
            c2: value("c2")?,
            v: value("V")?,
            lambda: value("lambda")?,
        })
    }

    /// M, C and K, q = [z1, θ1, z2]: eqs (6)–(8) of the paper, or the half-car's.
    pub fn matrices(&self) -> (Matrix3<f64>, Matrix3<f64>, Matrix3<f64>) {
        let mass = Matrix3::from_diagonal(&nalgebra::Vector3::new(self.m1, self.i1, self.m2));
        if let Some(terms) = &self.half_car {
            // Generalised forces of a spring k between the frame point z1 + x·θ1 and the
            // ground (tyres) or the seat z2 (seat), written out term by term.
            let matrix = |front: f64, rear: f64, seat: f64| {
                let (l1, l2, ls) = (terms.l1, terms.l2, terms.ls);
                Matrix3::new(
                    front + rear + seat,
                    front * l1 - rear * l2 + seat * ls,
                    -seat,
                    front * l1 - rear * l2 + seat * ls,
                    front * l1 * l1 + rear * l2 * l2 + seat * ls * ls,
                    -seat * ls,
                    -seat,
                    -seat * ls,
                    seat,
                )
            };
            return (
                mass,
                matrix(terms.ct1, terms.ct2, self.c2),
                matrix(terms.kt1, terms.kt2, self.k2),
            );
        }
        let damping = Matrix3::new(
            self.c1,
            0.0,
            -self.c1,
            0.0,
            0.0,
            0.0,
            -self.c1,
            0.0,
            self.c1 + self.c2,
        );
        let stiffness = Matrix3::new(
            self.k1,
            0.0,
            -self.k1,
            0.0,
            0.0,
            0.0,
            -self.k1,
            0.0,
            self.k1 + self.k2,
        );
        (mass, damping, stiffness)
    }

    /// The terrain forcing frequency V/λ, Hz; `None` for the half-car's broadband road.
    pub fn forcing_frequency_hz(&self) -> Option<f64> {
        self.half_car.is_none().then(|| self.v / self.lambda)
    }

    /// The half-car's static displacements under gravity, K q = −g [m1, 0, m2].
    pub fn static_displacement(&self) -> Option<nalgebra::Vector3<f64>> {
        let terms = self.half_car?;
        let (_, _, stiffness) = self.matrices();
        stiffness.lu().solve(&nalgebra::Vector3::new(
            -self.m1 * terms.g,
            0.0,
            -self.m2 * terms.g,
        ))
    }

    /// The modes, one per complex-conjugate pair or real eigenvalue, by frequency; the pitch
    /// degree of freedom of the paper's model, with neither stiffness nor damping, is a
    /// rigid-body mode (a double zero eigenvalue) and is left out.
    pub fn modes(&self) -> Vec<Mode> {
        let (mass, damping, stiffness) = self.matrices();
        let dynamic = |matrix: Matrix3<f64>| DMatrix::from_iterator(3, 3, matrix.iter().copied());
        harness_core::analysis::modal::modes(&dynamic(mass), &dynamic(damping), &dynamic(stiffness))
    }

    /// What explains the peaks of a seat-acceleration spectrum of this model: the terrain
    /// forcing frequency (the paper's model) or a broadband road (the half-car), and the
    /// modes.
    pub fn peak_explanations(&self) -> PeakExplanations {
        PeakExplanations {
            forcing: self
                .forcing_frequency_hz()
                .map(|frequency_hz| Forcing {
                    label: "terrain forcing frequency V/λ".into(),
                    frequency_hz,
                })
                .into_iter()
                .collect(),
            modes: self.modes(),
            broadband: self.half_car.is_some(),
        }
    }

    /// The model behind an FMU with these assignments (`--set` values), if the FMU has the
    /// paper's variables.
    pub fn from_assignments(info: &ModelInfo, assignments: &[Assignment]) -> Option<PaperModel> {
        let values: BTreeMap<String, f64> = assignments
            .iter()
            .filter_map(|assignment| match assignment.value {
                Value::Real(value) => Some((assignment.name.clone(), value)),
                Value::Integer(value) => Some((assignment.name.clone(), f64::from(value))),
                _ => None,
            })
            .collect();
        PaperModel::from_values(info, &values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table_two() -> PaperModel {
        PaperModel {
            m1: 625.0,
            i1: 500.0,
            k1: 20_000.0,
            c1: 800.0,
            m2: 80.0,
            k2: 10_000.0,
            c2: 400.0,
            v: 5.0 / 3.6,
            lambda: 1.0,
            half_car: None,
        }
    }

    #[test]
    fn undamped_modes_match_the_two_mass_closed_form() {
        // Without damping the heave–seat pair has ω² roots of
        // m1 m2 ω⁴ − (m1 (k1 + k2) + m2 k1) ω² + k1 k2 = 0.
        let model = PaperModel {
            c1: 0.0,
            c2: 0.0,
            ..table_two()
        };
        let (a, b, c) = (
            model.m1 * model.m2,
            -(model.m1 * (model.k1 + model.k2) + model.m2 * model.k1),
            model.k1 * model.k2,
        );
        let discriminant = (b * b - 4.0 * a * c).sqrt();
        let mut expected: Vec<f64> = [
            (-b - discriminant) / (2.0 * a),
            (-b + discriminant) / (2.0 * a),
        ]
        .iter()
        .map(|omega_squared| omega_squared.sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
        expected.sort_by(f64::total_cmp);
        let modes = model.modes();
        assert_eq!(modes.len(), 2, "{modes:?}");
        for (mode, expected) in modes.iter().zip(expected) {
            assert!(
                (mode.damped_frequency_hz - expected).abs() < 1e-9 * expected,
                "{mode:?} vs {expected}"
            );
            assert!(mode.damping_ratio.abs() < 1e-9);
        }
    }

    #[test]
    fn a_single_damped_oscillator_has_the_textbook_frequency_and_ratio() {
        // A stiff frame spring decouples nothing, so test the seat alone: k1 = c1 = 0 makes
        // the seat a mass on k2, c2 to ground; the frame becomes a free (rigid) body.
        let model = PaperModel {
            k1: 0.0,
            c1: 0.0,
            ..table_two()
        };
        let omega = (model.k2 / model.m2).sqrt();
        let ratio = model.c2 / (2.0 * (model.k2 * model.m2).sqrt());
        let modes = model.modes();
        assert_eq!(modes.len(), 1, "{modes:?}");
        let expected = omega * (1.0 - ratio * ratio).sqrt() / (2.0 * std::f64::consts::PI);
        assert!((modes[0].damped_frequency_hz - expected).abs() < 1e-9 * expected);
        assert!((modes[0].damping_ratio - ratio).abs() < 1e-9);
    }
}
