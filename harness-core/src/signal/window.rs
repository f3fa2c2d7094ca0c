//! Window functions for spectral analysis.

use serde::Serialize;

/// A data window applied to a record (or segment) before its FFT.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub enum Window {
    /// No tapering: every sample has weight 1.
    #[default]
    Rectangular,
    /// The periodic ("DFT-even") Hann window `w[n] = 0.5 − 0.5·cos(2πn/N)`, `n = 0..N`,
    /// as returned by `scipy.signal.get_window("hann", N)`.
    Hann,
}

impl Window {
    /// The `len` window coefficients.
    pub fn coefficients(self, len: usize) -> Vec<f64> {
        match self {
            Window::Rectangular => vec![1.0; len],
            Window::Hann => {
                let n = len as f64;
                (0..len)
                    .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / n).cos())
                    .collect()
            }
        }
    }
}

/// Coherent gain of a window: the mean of its coefficients (1 for rectangular, 0.5 for Hann).
pub(crate) fn coherent_gain(coefficients: &[f64]) -> f64 {
    coefficients.iter().sum::<f64>() / coefficients.len() as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hann_is_periodic_with_gain_one_half() {
        let w = Window::Hann.coefficients(8);
        assert_eq!(w[0], 0.0);
        assert!((w[4] - 1.0).abs() < 1e-15);
        assert!((w[1] - w[7]).abs() < 1e-15);
        assert!((coherent_gain(&w) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn rectangular_is_all_ones() {
        assert_eq!(Window::Rectangular.coefficients(3), vec![1.0; 3]);
    }
}
