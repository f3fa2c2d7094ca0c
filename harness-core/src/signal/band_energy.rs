//! The share of a spectrum's energy that falls in a frequency band.
//!
//! Both integrals use the trapezoidal rule on the piecewise-linear interpolation of the
//! spectrum between its bins, so the band edges need not fall on bins and the share varies
//! continuously with them:
//!
//! ```text
//! share = ∫[f_lo, f_hi] P(f) df / ∫[f_0, f_last] P(f) df.
//! ```
//!
//! Parts of the band beyond the frequency axis contribute nothing.

use super::error::SignalError;
use super::peaks::check_axis;
use super::welch::PowerSpectralDensity;

/// The fraction of the integral of `density` over `frequencies` that lies within
/// `[low_hz, high_hz]`, a number in [0, 1] for a non-negative density.
///
/// Errors if the lengths differ, there are fewer than 2 bins, the axis is not strictly
/// increasing, the band is not `0 <= low_hz < high_hz` (finite), or the total is not
/// positive and finite.
pub fn band_energy_share(
    frequencies: &[f64],
    density: &[f64],
    low_hz: f64,
    high_hz: f64,
) -> Result<f64, SignalError> {
    check_axis(frequencies, density)?;
    if frequencies.len() < 2 {
        return Err(SignalError::SignalTooShort {
            len: frequencies.len(),
            required: 2,
        });
    }
    let valid_band = low_hz.is_finite() && high_hz.is_finite() && low_hz >= 0.0 && low_hz < high_hz;
    if !valid_band {
        return Err(SignalError::InvalidBand { low_hz, high_hz });
    }
    let total = integrate(frequencies, density, f64::NEG_INFINITY, f64::INFINITY);
    if !(total.is_finite() && total > 0.0) {
        return Err(SignalError::NoEnergy(total));
    }
    Ok(integrate(frequencies, density, low_hz, high_hz) / total)
}

impl PowerSpectralDensity {
    /// The share of this PSD's integral within `[low_hz, high_hz]`; see [`band_energy_share`].
    pub fn band_share(&self, low_hz: f64, high_hz: f64) -> Result<f64, SignalError> {
        band_energy_share(&self.frequencies, &self.density, low_hz, high_hz)
    }
}

/// Integral of the linear interpolant of (`frequencies`, `values`) over `[low, high]`.
fn integrate(frequencies: &[f64], values: &[f64], low: f64, high: f64) -> f64 {
    frequencies
        .windows(2)
        .zip(values.windows(2))
        .map(|(f, y)| {
            let start = f[0].max(low);
            let end = f[1].min(high);
            if start >= end {
                return 0.0;
            }
            let slope = (y[1] - y[0]) / (f[1] - f[0]);
            let at = |x: f64| y[0] + slope * (x - f[0]);
            0.5 * (end - start) * (at(start) + at(end))
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_spectrum_shares_by_width() {
        let f: Vec<f64> = (0..=100).map(|k| k as f64 * 0.1).collect(); // 0..10 Hz
        let p = vec![2.0; f.len()];
        let share = band_energy_share(&f, &p, 1.0, 4.0).unwrap();
        assert!((share - 0.3).abs() < 1e-12);
        let share = band_energy_share(&f, &p, 1.05, 1.15).unwrap();
        assert!((share - 0.01).abs() < 1e-12);
        assert!((band_energy_share(&f, &p, 0.0, 50.0).unwrap() - 1.0).abs() < 1e-12);
        assert_eq!(band_energy_share(&f, &p, 20.0, 30.0).unwrap(), 0.0);
    }

    #[test]
    fn linear_ramp_is_integrated_exactly() {
        let f = [0.0, 1.0, 2.0];
        let p = [0.0, 1.0, 2.0]; // ∫0^2 f df = 2, ∫0.5^1.5 f df = 1
        assert!((band_energy_share(&f, &p, 0.5, 1.5).unwrap() - 0.5).abs() < 1e-12);
    }

    #[test]
    fn rejects_bad_bands_and_empty_spectra() {
        let f = [0.0, 1.0, 2.0];
        let p = [1.0, 1.0, 1.0];
        for (lo, hi) in [
            (2.0, 1.0),
            (1.0, 1.0),
            (-1.0, 1.0),
            (f64::NAN, 1.0),
            (0.0, f64::INFINITY),
        ] {
            assert!(matches!(
                band_energy_share(&f, &p, lo, hi),
                Err(SignalError::InvalidBand { .. })
            ));
        }
        assert_eq!(
            band_energy_share(&f, &[0.0; 3], 0.0, 1.0),
            Err(SignalError::NoEnergy(0.0))
        );
        assert!(matches!(
            band_energy_share(&[0.0], &[1.0], 0.0, 1.0),
            Err(SignalError::SignalTooShort { .. })
        ));
    }
}
