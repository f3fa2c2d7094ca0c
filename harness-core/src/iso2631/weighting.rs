//! The frequency weightings of ISO 2631-1:1997 Annex A (Table A.2), as specified by
//! ISO 8041-1:2017 (Table 3, formulae (1) to (5)): their parameters and their exact analog
//! transfer function.
//!
//! Every weighting is the product of up to four analog sections, evaluated at `s = j2πf`:
//!
//! | section | transfer function | ISO 2631-1 / ISO 8041-1 |
//! | --- | --- | --- |
//! | band-limiting high-pass | `1 / (1 + √2·ω1/s + (ω1/s)²)` | eq. (A.1) / (1) |
//! | band-limiting low-pass | `1 / (1 + √2·s/ω2 + (s/ω2)²)` | eq. (A.2) / (2) |
//! | acceleration–velocity transition | `K·(1 + s/ω3) / (1 + s/(Q4·ω4) + (s/ω4)²)` | eq. (A.3) / (3) |
//! | upward step | `(ω5/ω6)²·(1 + s/(Q5·ω5) + (s/ω5)²) / (1 + s/(Q6·ω6) + (s/ω6)²)` | eq. (A.4) / (4) |
//!
//! with `ωi = 2π·fi`. A frequency given as "∞" in the standard (f3 of Wf; f3, f4 of Wd, Wc,
//! We, Wj; f5, f6 of all but Wk, Wf, Wj, Wb) removes the corresponding factor; here it is
//! `None`.

use std::f64::consts::{PI, SQRT_2};
use std::fmt;
use std::str::FromStr;

use num_complex::Complex64;
use serde::{Deserialize, Serialize};

use super::error::Iso2631Error;

/// A frequency weighting of ISO 2631-1:1997 (Table 1 and Annex A).
///
/// | weighting | use (ISO 2631-1 Tables 1 and 2) |
/// | --- | --- |
/// | `Wb` | vertical vibration in rail vehicles (ISO 2631-4), an alternative to `Wk` |
/// | `Wc` | seat-back, x axis |
/// | `Wd` | seat surface x and y axes (health, comfort) |
/// | `We` | rotational vibration (comfort) |
/// | `Wf` | vertical vibration, motion sickness |
/// | `Wj` | vertical vibration under the head of a recumbent person |
/// | `Wk` | seat surface z axis (health, comfort) |
///
/// Names parse case-insensitively (`"wk"`, `"Wk"`, `"WK"`); [`fmt::Display`] prints the
/// standard's spelling (`Wk`) and serde uses the lower-case name (`"wk"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Weighting {
    /// Vertical, rail vehicles (ISO 2631-4); gain `K = 1.024`.
    Wb,
    /// Seat-back, x axis.
    Wc,
    /// Horizontal (x, y) on the seat surface.
    Wd,
    /// Rotational.
    We,
    /// Motion sickness, vertical.
    Wf,
    /// Vertical under the head of a recumbent person.
    Wj,
    /// Vertical (z) on the seat surface.
    Wk,
}

impl Weighting {
    /// All weightings, in alphabetical order.
    pub const ALL: [Weighting; 7] = [
        Weighting::Wb,
        Weighting::Wc,
        Weighting::Wd,
        Weighting::We,
        Weighting::Wf,
        Weighting::Wj,
        Weighting::Wk,
    ];

    /// The standard's symbol, e.g. `"Wk"`.
    pub fn symbol(self) -> &'static str {
        match self {
            Weighting::Wb => "Wb",
            Weighting::Wc => "Wc",
            Weighting::Wd => "Wd",
            Weighting::We => "We",
            Weighting::Wf => "Wf",
            Weighting::Wj => "Wj",
            Weighting::Wk => "Wk",
        }
    }

    /// The parameters of this weighting; the same as [`weighting_parameters`].
    pub fn parameters(self) -> WeightingParameters {
        weighting_parameters(self)
    }
}

impl fmt::Display for Weighting {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.symbol())
    }
}

impl FromStr for Weighting {
    type Err = Iso2631Error;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let trimmed = s.trim();
        Weighting::ALL
            .into_iter()
            .find(|w| w.symbol().eq_ignore_ascii_case(trimmed))
            .ok_or_else(|| Iso2631Error::UnknownWeighting(s.to_owned()))
    }
}

/// The parameters of a frequency weighting (ISO 2631-1:1997 Table A.2; ISO 8041-1:2017
/// Table 3). Frequencies are in Hz; `None` stands for the standard's "∞" (the factor is
/// absent).
///
/// The band-limiting high-pass (`f1`) and low-pass (`f2`) are second-order Butterworth
/// sections (`Q = 1/√2`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WeightingParameters {
    /// Corner of the band-limiting high-pass, Hz.
    pub f1: f64,
    /// Corner of the band-limiting low-pass, Hz.
    pub f2: f64,
    /// Zero of the acceleration–velocity transition, Hz (`None`: ∞).
    pub f3: Option<f64>,
    /// Pole of the acceleration–velocity transition, Hz (`None`: no transition).
    pub f4: Option<f64>,
    /// Quality factor of the transition's pole pair.
    pub q4: Option<f64>,
    /// Zero pair of the upward step, Hz (`None`: no step).
    pub f5: Option<f64>,
    /// Quality factor of the step's zero pair.
    pub q5: Option<f64>,
    /// Pole pair of the upward step, Hz (`None`: no step).
    pub f6: Option<f64>,
    /// Quality factor of the step's pole pair.
    pub q6: Option<f64>,
    /// Overall gain `K`.
    pub k: f64,
}

impl WeightingParameters {
    const fn band_limited(f1: f64, f2: f64) -> Self {
        WeightingParameters {
            f1,
            f2,
            f3: None,
            f4: None,
            q4: None,
            f5: None,
            q5: None,
            f6: None,
            q6: None,
            k: 1.0,
        }
    }

    const fn with_transition(mut self, f3: Option<f64>, f4: f64, q4: f64) -> Self {
        self.f3 = f3;
        self.f4 = Some(f4);
        self.q4 = Some(q4);
        self
    }

    const fn with_step(mut self, f5: f64, q5: f64, f6: f64, q6: f64) -> Self {
        self.f5 = Some(f5);
        self.q5 = Some(q5);
        self.f6 = Some(f6);
        self.q6 = Some(q6);
        self
    }

    const fn with_gain(mut self, k: f64) -> Self {
        self.k = k;
        self
    }
}

/// The parameters of weighting `w`, ISO 2631-1:1997 Table A.2 (Wb: ISO 2631-4:2001
/// Table A.1 and ISO 8041-1:2017 Table 3, which adds the gain `K = 1.024`).
///
/// | | f1 | f2 | f3 | f4 | Q4 | f5 | Q5 | f6 | Q6 | K |
/// | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
/// | Wb | 0.4 | 100 | 16 | 16 | 0.55 | 2.5 | 0.9 | 4 | 0.95 | 1.024 |
/// | Wc | 0.4 | 100 | 8 | 8 | 0.63 | ∞ | | ∞ | | 1 |
/// | Wd | 0.4 | 100 | 2 | 2 | 0.63 | ∞ | | ∞ | | 1 |
/// | We | 0.4 | 100 | 1 | 1 | 0.63 | ∞ | | ∞ | | 1 |
/// | Wf | 0.08 | 0.63 | ∞ | 0.25 | 0.86 | 0.0625 | 0.80 | 0.1 | 0.80 | 1 |
/// | Wj | 0.4 | 100 | ∞ | ∞ | | 3.75 | 0.91 | 5.32 | 0.91 | 1 |
/// | Wk | 0.4 | 100 | 12.5 | 12.5 | 0.63 | 2.37 | 0.91 | 3.35 | 0.91 | 1 |
pub fn weighting_parameters(w: Weighting) -> WeightingParameters {
    let band = WeightingParameters::band_limited(0.4, 100.0);
    match w {
        Weighting::Wb => band
            .with_transition(Some(16.0), 16.0, 0.55)
            .with_step(2.5, 0.9, 4.0, 0.95)
            .with_gain(1.024),
        Weighting::Wc => band.with_transition(Some(8.0), 8.0, 0.63),
        Weighting::Wd => band.with_transition(Some(2.0), 2.0, 0.63),
        Weighting::We => band.with_transition(Some(1.0), 1.0, 0.63),
        Weighting::Wf => WeightingParameters::band_limited(0.08, 0.63)
            .with_transition(None, 0.25, 0.86)
            .with_step(0.0625, 0.80, 0.1, 0.80),
        Weighting::Wj => band.with_step(3.75, 0.91, 5.32, 0.91),
        Weighting::Wk => band
            .with_transition(Some(12.5), 12.5, 0.63)
            .with_step(2.37, 0.91, 3.35, 0.91),
    }
}

/// The exact analog frequency response `H(j2πf)` of weighting `w` at `f_hz` (ISO 8041-1:2017
/// formula (5); ISO 2631-1:1997 Annex A): the complex product of the sections listed in the
/// module documentation. `|analog_response(w, f)|` is the weighting factor tabulated in
/// ISO 8041-1 Annex B.
///
/// The response is 0 at 0 Hz (the band-limiting high-pass blocks DC) and satisfies
/// `H(-f) = conj(H(f))`. A non-finite `f_hz` gives a non-finite result.
pub fn analog_response(w: Weighting, f_hz: f64) -> Complex64 {
    analog_sections(w)
        .iter()
        .map(|section| section.response(f_hz))
        .product()
}

/// The role of an analog section in the cascade.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SectionKind {
    HighPass,
    LowPass,
    Transition,
    Step,
}

/// One second-order analog section `N(s)/D(s)`, with polynomial coefficients in ascending
/// powers of `s` (`c[0] + c[1]·s + c[2]·s²`). Denominators are always of second order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct AnalogSection {
    pub(crate) kind: SectionKind,
    pub(crate) numerator: [f64; 3],
    pub(crate) denominator: [f64; 3],
}

impl AnalogSection {
    /// Response at `s = j2πf`.
    pub(crate) fn response(&self, f_hz: f64) -> Complex64 {
        let s = Complex64::new(0.0, 2.0 * PI * f_hz);
        polynomial(&self.numerator, s) / polynomial(&self.denominator, s)
    }

    /// Undamped natural frequency of the pole pair, Hz.
    pub(crate) fn pole_frequency_hz(&self) -> f64 {
        (self.denominator[0] / self.denominator[2]).sqrt() / (2.0 * PI)
    }
}

/// Evaluates `c[0] + c[1]·s + c[2]·s²`.
fn polynomial(c: &[f64; 3], s: Complex64) -> Complex64 {
    (s * c[2] + c[1]) * s + c[0]
}

/// The analog sections of weighting `w`, in the order high-pass, low-pass, transition, step.
/// The gain `K` is carried by the transition (ISO 8041-1 formula (3)), or by the high-pass
/// when there is no transition.
pub(crate) fn analog_sections(w: Weighting) -> Vec<AnalogSection> {
    let p = weighting_parameters(w);
    let omega = |f: f64| 2.0 * PI * f;
    let w1 = omega(p.f1);
    let w2 = omega(p.f2);
    let mut sections = vec![
        AnalogSection {
            kind: SectionKind::HighPass,
            numerator: [0.0, 0.0, 1.0 / (w1 * w1)],
            denominator: [1.0, SQRT_2 / w1, 1.0 / (w1 * w1)],
        },
        AnalogSection {
            kind: SectionKind::LowPass,
            numerator: [1.0, 0.0, 0.0],
            denominator: [1.0, SQRT_2 / w2, 1.0 / (w2 * w2)],
        },
    ];
    if let (Some(f4), Some(q4)) = (p.f4, p.q4) {
        let w4 = omega(f4);
        let zero = p.f3.map_or(0.0, |f3| 1.0 / omega(f3));
        sections.push(AnalogSection {
            kind: SectionKind::Transition,
            numerator: [p.k, p.k * zero, 0.0],
            denominator: [1.0, 1.0 / (q4 * w4), 1.0 / (w4 * w4)],
        });
    } else {
        for c in &mut sections[0].numerator {
            *c *= p.k;
        }
    }
    if let (Some(f5), Some(q5), Some(f6), Some(q6)) = (p.f5, p.q5, p.f6, p.q6) {
        let w5 = omega(f5);
        let w6 = omega(f6);
        let g = (w5 / w6).powi(2);
        sections.push(AnalogSection {
            kind: SectionKind::Step,
            numerator: [g, g / (q5 * w5), g / (w5 * w5)],
            denominator: [1.0, 1.0 / (q6 * w6), 1.0 / (w6 * w6)],
        });
    }
    sections
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::iso2631::reference::reference_table;

    #[test]
    fn names_parse_case_insensitively_and_display_the_standard_symbol() {
        for w in Weighting::ALL {
            let lower = w.symbol().to_ascii_lowercase();
            assert_eq!(lower.parse::<Weighting>().unwrap(), w);
            assert_eq!(
                w.symbol()
                    .to_ascii_uppercase()
                    .parse::<Weighting>()
                    .unwrap(),
                w
            );
            assert_eq!(w.to_string().parse::<Weighting>().unwrap(), w);
        }
        assert_eq!(Weighting::Wk.to_string(), "Wk");
        assert_eq!(" wd ".parse::<Weighting>().unwrap(), Weighting::Wd);
    }

    #[test]
    fn unknown_names_are_an_error() {
        for bad in ["", "w", "wh", "wkk", "Wm", "k"] {
            assert_eq!(
                bad.parse::<Weighting>(),
                Err(Iso2631Error::UnknownWeighting(bad.to_owned()))
            );
        }
    }

    #[test]
    fn serde_uses_lower_case_names() {
        assert_eq!(serde_json::to_string(&Weighting::Wk).unwrap(), "\"wk\"");
        let back: Weighting = serde_json::from_str("\"wb\"").unwrap();
        assert_eq!(back, Weighting::Wb);
    }

    #[test]
    fn parameters_match_table_a2() {
        let wk = weighting_parameters(Weighting::Wk);
        assert_eq!(
            (wk.f1, wk.f2, wk.f3, wk.f4, wk.q4),
            (0.4, 100.0, Some(12.5), Some(12.5), Some(0.63))
        );
        assert_eq!(
            (wk.f5, wk.q5, wk.f6, wk.q6, wk.k),
            (Some(2.37), Some(0.91), Some(3.35), Some(0.91), 1.0)
        );
        let wf = weighting_parameters(Weighting::Wf);
        assert_eq!((wf.f1, wf.f2, wf.f3, wf.f4), (0.08, 0.63, None, Some(0.25)));
        let wj = weighting_parameters(Weighting::Wj);
        assert_eq!((wj.f4, wj.f5, wj.f6), (None, Some(3.75), Some(5.32)));
        assert_eq!(weighting_parameters(Weighting::Wb).k, 1.024);
        assert_eq!(weighting_parameters(Weighting::Wd).f5, None);
    }

    /// ISO 8041-1:2017 Annex B tabulates |W(f)| to four significant figures; the exact analog
    /// response must round to the tabulated value (half a unit in the fourth figure, plus a
    /// hair for binary rounding).
    #[test]
    fn analog_response_reproduces_iso8041_annex_b_factors() {
        let table = reference_table();
        let mut checked = 0;
        for w in Weighting::ALL {
            let mut worst: f64 = 0.0;
            for row in &table {
                let Some(tabulated) = row.value(w) else {
                    continue;
                };
                let exact = analog_response(w, row.f_hz).norm();
                let half_unit = 0.5 * 10f64.powf(tabulated.log10().floor() - 3.0);
                assert!(
                    (exact - tabulated).abs() <= half_unit * 1.0001,
                    "{w} at {} Hz (n = {}): |H| = {exact:.6}, table {tabulated}",
                    row.f_hz,
                    row.n
                );
                worst = worst.max((exact / tabulated - 1.0).abs());
                checked += 1;
            }
            println!(
                "{w}: analog |H| vs ISO 8041-1 Annex B, worst {:.4} %",
                100.0 * worst
            );
            assert!(worst < 1e-3);
        }
        // Wk, Wd, Wf: 95 values; Wb, Wc, We, Wj: 37 bands each.
        assert_eq!(checked, 95 + 4 * 37, "tabulated values found");
    }

    #[test]
    fn response_is_zero_at_dc_and_hermitian() {
        for w in Weighting::ALL {
            assert_eq!(analog_response(w, 0.0).norm(), 0.0);
            let h = analog_response(w, 3.7);
            let h_neg = analog_response(w, -3.7);
            assert!((h - h_neg.conj()).norm() < 1e-12 * h.norm());
        }
    }
}
