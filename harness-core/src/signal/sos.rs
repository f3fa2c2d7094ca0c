//! Second-order sections (biquads) and their cascade, filtered in direct form II transposed.

use num_complex::Complex64;
use serde::Serialize;

/// One second-order section `H(z) = (b0 + b1·z⁻¹ + b2·z⁻²) / (1 + a1·z⁻¹ + a2·z⁻²)`.
///
/// The leading denominator coefficient is normalised to 1. A first-order section has
/// `b2 = a2 = 0`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SecondOrderSection {
    /// Numerator coefficients `[b0, b1, b2]`.
    pub b: [f64; 3],
    /// Denominator coefficients `[1, a1, a2]`.
    pub a: [f64; 3],
}

impl SecondOrderSection {
    /// The section as a row `[b0, b1, b2, 1, a1, a2]`, the layout of scipy's `sos` arrays.
    pub fn coefficients(&self) -> [f64; 6] {
        [
            self.b[0], self.b[1], self.b[2], self.a[0], self.a[1], self.a[2],
        ]
    }

    /// The section's gain at z = 1 (zero frequency).
    pub fn dc_gain(&self) -> f64 {
        self.b.iter().sum::<f64>() / self.a.iter().sum::<f64>()
    }

    /// The complex response at the normalised angular frequency `omega` (radians per sample).
    pub fn response(&self, omega: f64) -> Complex64 {
        let z_inverse = Complex64::from_polar(1.0, -omega);
        let numerator = (z_inverse * self.b[2] + self.b[1]) * z_inverse + self.b[0];
        let denominator = (z_inverse * self.a[2] + self.a[1]) * z_inverse + self.a[0];
        numerator / denominator
    }

    /// The complex response at `frequency_hz` for the sample rate `sample_rate_hz`.
    pub fn response_at(&self, frequency_hz: f64, sample_rate_hz: f64) -> Complex64 {
        self.response(2.0 * std::f64::consts::PI * frequency_hz / sample_rate_hz)
    }

    /// The filter state after a unit step has been applied for ever (scipy's `lfilter_zi`).
    ///
    /// Starting from `x0 · steady_state()` lets the filter begin on a constant input `x0`
    /// without a transient.
    pub fn steady_state(&self) -> [f64; 2] {
        let gain = self.dc_gain();
        [
            self.b[1] + self.b[2] - (self.a[1] + self.a[2]) * gain,
            self.b[2] - self.a[2] * gain,
        ]
    }

    /// Filters one sample, updating the two-element direct-form-II-transposed `state`.
    pub(crate) fn step(&self, input: f64, state: &mut [f64; 2]) -> f64 {
        let output = self.b[0] * input + state[0];
        state[0] = self.b[1] * input - self.a[1] * output + state[1];
        state[1] = self.b[2] * input - self.a[2] * output;
        output
    }
}

/// Passes one sample through the cascade `sections`, updating the per-section `states`.
pub(crate) fn step_cascade(
    sections: &[SecondOrderSection],
    states: &mut [[f64; 2]],
    sample: f64,
) -> f64 {
    sections
        .iter()
        .zip(states.iter_mut())
        .fold(sample, |value, (section, state)| section.step(value, state))
}

/// Filters `input` through the cascade `sections`, starting from the given per-section
/// `states` (updated in place), in direct form II transposed.
pub(crate) fn filter_cascade(
    sections: &[SecondOrderSection],
    states: &mut [[f64; 2]],
    input: &[f64],
) -> Vec<f64> {
    input
        .iter()
        .map(|&sample| step_cascade(sections, states, sample))
        .collect()
}

/// Per-section states of a cascade at rest under a unit constant input (scipy's `sosfilt_zi`):
/// each section's steady state is scaled by the DC gain of the sections before it.
pub(crate) fn cascade_steady_state(sections: &[SecondOrderSection]) -> Vec<[f64; 2]> {
    let mut scale = 1.0;
    sections
        .iter()
        .map(|section| {
            let [s0, s1] = section.steady_state();
            let state = [scale * s0, scale * s1];
            scale *= section.dc_gain();
            state
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn example() -> SecondOrderSection {
        SecondOrderSection {
            b: [0.2, 0.3, 0.1],
            a: [1.0, -0.5, 0.25],
        }
    }

    #[test]
    fn steady_state_removes_the_step_transient() {
        let section = example();
        let sections = [section, section];
        let mut states = cascade_steady_state(&sections);
        for state in &mut states {
            state[0] *= 3.0;
            state[1] *= 3.0;
        }
        let output = filter_cascade(&sections, &mut states, &[3.0; 20]);
        let expected = 3.0 * section.dc_gain() * section.dc_gain();
        for y in output {
            assert!((y - expected).abs() < 1e-12, "{y} != {expected}");
        }
    }

    #[test]
    fn impulse_response_matches_difference_equation() {
        let section = example();
        let mut input = vec![0.0; 6];
        input[0] = 1.0;
        let output = filter_cascade(&[section], &mut [[0.0; 2]], &input);
        // y[n] = b0 x[n] + b1 x[n-1] + b2 x[n-2] - a1 y[n-1] - a2 y[n-2]
        let mut expected = vec![0.0; 6];
        for n in 0..6 {
            let x = |k: isize| if k == 0 { 1.0 } else { 0.0 };
            let y = |k: isize, e: &Vec<f64>| if k < 0 { 0.0 } else { e[k as usize] };
            let n_i = n as isize;
            expected[n] =
                0.2 * x(n_i) + 0.3 * x(n_i - 1) + 0.1 * x(n_i - 2) + 0.5 * y(n_i - 1, &expected)
                    - 0.25 * y(n_i - 2, &expected);
        }
        for (y, e) in output.iter().zip(&expected) {
            assert!((y - e).abs() < 1e-15);
        }
    }

    #[test]
    fn response_at_zero_is_dc_gain() {
        let section = example();
        assert!((section.response(0.0).re - section.dc_gain()).abs() < 1e-15);
        assert!(section.response(0.0).im.abs() < 1e-15);
    }
}
