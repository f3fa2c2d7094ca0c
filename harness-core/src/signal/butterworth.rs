//! Digital Butterworth low-pass filters as cascaded second-order sections.
//!
//! The design is the standard one (as `scipy.signal.butter(order, cutoff, fs=fs,
//! output="sos")`): the analog Butterworth prototype is scaled to the pre-warped cut-off
//! `Ωc = tan(π·fc/fs)` and mapped to the z-plane by the bilinear transform, so the digital
//! magnitude response is exactly
//!
//! ```text
//! |H(f)| = 1 / sqrt(1 + (tan(π f / fs) / tan(π fc / fs))^(2N))
//! ```
//!
//! with `|H(0)| = 1` and `|H(fc)| = 1/√2`. Conjugate pole pairs become second-order sections;
//! an odd order adds one first-order section (listed first). Every section has unity DC gain
//! (scipy puts the whole gain into the first section instead — the cascade is the same
//! filter), and the sections are ordered from the most to the least damped pole pair, so the
//! section with poles nearest the unit circle comes last, as in scipy.

use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

use super::error::{check_sample_rate, SignalError};
use super::sos::{filter_cascade, SecondOrderSection};
use super::zero_phase;

/// A digital Butterworth low-pass filter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Butterworth {
    order: usize,
    cutoff_hz: f64,
    sample_rate_hz: f64,
    sections: Vec<SecondOrderSection>,
}

impl Butterworth {
    /// Designs a low-pass filter of the given `order` with its −3 dB point at `cutoff_hz`,
    /// for records sampled at `sample_rate_hz`.
    ///
    /// Errors if the order is 0, the sample rate is not finite and positive, or the cut-off
    /// is not strictly between 0 and `sample_rate_hz / 2`.
    pub fn low_pass(
        order: usize,
        cutoff_hz: f64,
        sample_rate_hz: f64,
    ) -> Result<Self, SignalError> {
        if order == 0 {
            return Err(SignalError::ZeroOrder);
        }
        check_sample_rate(sample_rate_hz)?;
        let nyquist_hz = sample_rate_hz / 2.0;
        if !(cutoff_hz > 0.0 && cutoff_hz < nyquist_hz) {
            return Err(SignalError::InvalidCutoff {
                cutoff_hz,
                nyquist_hz,
            });
        }
        let warped = (PI * cutoff_hz / sample_rate_hz).tan();
        Ok(Self {
            order,
            cutoff_hz,
            sample_rate_hz,
            sections: design_sections(order, warped),
        })
    }

    /// The filter order `N`.
    pub fn order(&self) -> usize {
        self.order
    }

    /// The −3 dB cut-off frequency in Hz.
    pub fn cutoff_hz(&self) -> f64 {
        self.cutoff_hz
    }

    /// The sample rate the filter was designed for, in Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }

    /// The cascade of second-order sections, applied first to last.
    pub fn sections(&self) -> &[SecondOrderSection] {
        &self.sections
    }

    /// Causal filtering from rest (zero initial state), in direct form II transposed,
    /// like `scipy.signal.sosfilt`. An empty input gives an empty output.
    pub fn filter(&self, input: &[f64]) -> Vec<f64> {
        let mut states = vec![[0.0; 2]; self.sections.len()];
        filter_cascade(&self.sections, &mut states, input)
    }

    /// Zero-phase forward-backward filtering, like `scipy.signal.sosfiltfilt` with its
    /// defaults. The effective magnitude response is `|H(f)|²` (the −3 dB point of the
    /// filter becomes −6 dB) and the phase is zero.
    ///
    /// Edge handling: the record is extended at both ends by `3·(N + 1)` samples of its odd
    /// reflection about the end samples (`2·x[0] − x[k]` before the start,
    /// `2·x[n−1] − x[n−1−k]` after the end), which continues level and slope; each pass
    /// starts from the cascade's steady state for its first input sample; the extension is
    /// cut off again, so the output has the input's length.
    ///
    /// Errors with [`SignalError::SignalTooShort`] if the record has no more than
    /// `3·(N + 1)` samples.
    pub fn filtfilt(&self, input: &[f64]) -> Result<Vec<f64>, SignalError> {
        zero_phase::filtfilt(&self.sections, self.order, input)
    }

    /// The complex frequency response at `frequency_hz`.
    pub fn frequency_response(&self, frequency_hz: f64) -> Complex64 {
        let omega = 2.0 * PI * frequency_hz / self.sample_rate_hz;
        self.sections
            .iter()
            .map(|section| section.response(omega))
            .product()
    }

    /// The magnitude `|H(f)|` of the frequency response at `frequency_hz`.
    pub fn magnitude(&self, frequency_hz: f64) -> f64 {
        self.frequency_response(frequency_hz).norm()
    }
}

/// The sections of an order-`order` low-pass with pre-warped analog cut-off `warped`
/// (`tan(π fc / fs)`, i.e. the prototype in the bilinear variable `s = (1 − z⁻¹)/(1 + z⁻¹)`).
fn design_sections(order: usize, warped: f64) -> Vec<SecondOrderSection> {
    let k = warped;
    let mut sections = Vec::with_capacity(order.div_ceil(2));
    if order % 2 == 1 {
        // Real pole at s = −Ωc: H(s) = Ωc / (s + Ωc).
        let norm = 1.0 + k;
        sections.push(SecondOrderSection {
            b: [k / norm, k / norm, 0.0],
            a: [1.0, (k - 1.0) / norm, 0.0],
        });
    }
    // Pole pairs at angles θ = π(2i + 1)/(2N) from the imaginary axis; the section
    // s² + 2 sin θ · Ωc s + Ωc² has damping sin θ, growing with i. Most damped first.
    for i in (0..order / 2).rev() {
        let theta = PI * (2 * i + 1) as f64 / (2 * order) as f64;
        let damping_term = 2.0 * theta.sin() * k;
        let k2 = k * k;
        let norm = 1.0 + damping_term + k2;
        let gain = k2 / norm;
        sections.push(SecondOrderSection {
            b: [gain, 2.0 * gain, gain],
            a: [
                1.0,
                2.0 * (k2 - 1.0) / norm,
                (1.0 - damping_term + k2) / norm,
            ],
        });
    }
    sections
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Multiplies the sections out into transfer-function polynomials (b, a).
    fn polynomials(sections: &[SecondOrderSection]) -> (Vec<f64>, Vec<f64>) {
        let multiply = |p: &[f64], q: &[f64]| {
            let mut r = vec![0.0; p.len() + q.len() - 1];
            for (i, x) in p.iter().enumerate() {
                for (j, y) in q.iter().enumerate() {
                    r[i + j] += x * y;
                }
            }
            r
        };
        sections.iter().fold((vec![1.0], vec![1.0]), |(b, a), s| {
            (multiply(&b, &s.b), multiply(&a, &s.a))
        })
    }

    #[test]
    fn matches_scipy_fourth_order_at_a_fifth_of_nyquist() {
        // scipy.signal.butter(4, 0.2) -> b, a
        let filter = Butterworth::low_pass(4, 10.0, 100.0).unwrap();
        let (b, a) = polynomials(filter.sections());
        let b_ref = [0.00482434, 0.01929737, 0.02894606, 0.01929737, 0.00482434];
        let a_ref = [1.0, -2.36951301, 2.31398841, -1.05466541, 0.18737949];
        for (x, y) in b.iter().zip(&b_ref) {
            assert!((x - y).abs() < 1e-8, "b: {x} vs {y}");
        }
        for (x, y) in a.iter().zip(&a_ref) {
            assert!((x - y).abs() < 1e-8, "a: {x} vs {y}");
        }
    }

    #[test]
    fn odd_order_has_a_first_order_section() {
        let filter = Butterworth::low_pass(3, 5.0, 100.0).unwrap();
        assert_eq!(filter.sections().len(), 2);
        assert_eq!(filter.sections()[0].b[2], 0.0);
        assert_eq!(filter.sections()[0].a[2], 0.0);
        assert!((filter.magnitude(5.0) - 0.5f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn sections_have_unity_dc_gain() {
        let filter = Butterworth::low_pass(6, 2.0, 50.0).unwrap();
        for section in filter.sections() {
            assert!((section.dc_gain() - 1.0).abs() < 1e-12);
        }
    }
}
