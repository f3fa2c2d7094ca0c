//! The mean of independent samples with its 95 % confidence interval, from Student's t
//! distribution with n − 1 degrees of freedom: mean ± t(0.975, n − 1)·s/√n, s the sample
//! standard deviation. The samples must be independent (runs on different road seeds, say)
//! and their mean close to normal, which a mean of a few a_w ratios is.

use serde::Serialize;
use statrs::distribution::{ContinuousCDF, StudentsT};

/// A mean with its 95 % confidence interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MeanEstimate {
    pub mean: f64,
    pub low95: f64,
    pub high95: f64,
    /// The number of independent samples.
    pub samples: usize,
}

impl MeanEstimate {
    /// The estimate from `samples`; `None` for fewer than two samples or a non-finite one.
    pub fn from_samples(samples: &[f64]) -> Option<MeanEstimate> {
        let count = samples.len();
        if count < 2 || samples.iter().any(|value| !value.is_finite()) {
            return None;
        }
        let n = count as f64;
        let mean = samples.iter().sum::<f64>() / n;
        let variance = samples
            .iter()
            .map(|value| (value - mean).powi(2))
            .sum::<f64>()
            / (n - 1.0);
        let quantile = StudentsT::new(0.0, 1.0, n - 1.0).ok()?.inverse_cdf(0.975);
        let half_width = quantile * (variance / n).sqrt();
        Some(MeanEstimate {
            mean,
            low95: mean - half_width,
            high95: mean + half_width,
            samples: count,
        })
    }

    /// Whether the interval lies wholly below zero, wholly above it, or holds it.
    pub fn sign(&self) -> std::cmp::Ordering {
        if self.high95 < 0.0 {
            std::cmp::Ordering::Less
        } else if self.low95 > 0.0 {
            std::cmp::Ordering::Greater
        } else {
            std::cmp::Ordering::Equal
        }
    }

    /// The interval's half-width.
    pub fn half_width(&self) -> f64 {
        0.5 * (self.high95 - self.low95)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against Student's t as tabulated (t(0.975, 4) = 2.776, t(0.975, 9) = 2.262; e.g.
    /// NIST/SEMATECH e-Handbook of Statistical Methods, table 1.4.7.2).
    #[test]
    fn the_interval_is_the_tabulated_t_times_the_standard_error() {
        let samples = [1.0, 2.0, 3.0, 4.0, 5.0];
        let estimate = MeanEstimate::from_samples(&samples).unwrap();
        assert_eq!(estimate.mean, 3.0);
        // s = √2.5, s/√5 = 0.70711.
        let half = 2.776 * (2.5f64 / 5.0).sqrt();
        assert!((estimate.half_width() - half).abs() < 1e-3, "{estimate:?}");
        let ten: Vec<f64> = (0..10).map(f64::from).collect();
        let estimate = MeanEstimate::from_samples(&ten).unwrap();
        let half =
            2.262 * (ten.iter().map(|x| (x - 4.5f64).powi(2)).sum::<f64>() / 9.0 / 10.0).sqrt();
        assert!((estimate.half_width() - half).abs() < 1e-3, "{estimate:?}");
        assert_eq!(estimate.sign(), std::cmp::Ordering::Greater);
        assert!(MeanEstimate::from_samples(&[1.0]).is_none());
        assert!(MeanEstimate::from_samples(&[1.0, f64::NAN]).is_none());
    }

    /// Over many sets of normal samples of known mean, the interval holds the mean about 95 %
    /// of the time.
    #[test]
    fn the_interval_covers_the_true_mean_about_ninety_five_percent_of_the_time() {
        let mut generator = crate::optimize::random::GaRng::new(7);
        let normal = |generator: &mut crate::optimize::random::GaRng| {
            // Box–Muller from two uniforms.
            let u = generator.uniform().max(1e-300);
            let v = generator.uniform();
            (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
        };
        let trials = 4000;
        let covered = (0..trials)
            .filter(|_| {
                let samples: Vec<f64> = (0..6).map(|_| 10.0 + normal(&mut generator)).collect();
                let estimate = MeanEstimate::from_samples(&samples).unwrap();
                estimate.low95 <= 10.0 && 10.0 <= estimate.high95
            })
            .count();
        let share = covered as f64 / trials as f64;
        // Binomial standard error at 4000 trials: 0.0034; ±4 of them.
        assert!((share - 0.95).abs() < 0.014, "{share}");
    }
}
