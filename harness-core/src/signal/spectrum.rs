//! The single-sided FFT amplitude spectrum of a record.
//!
//! Normalisation: with window coefficients `w[n]` (all 1 for [`Window::Rectangular`]) and
//! `X[k] = Σ w[n]·x[n]·e^(−2πi·kn/N)`, the amplitude at bin `k` (frequency `k·fs/N`,
//! `k = 0..=⌊N/2⌋`) is
//!
//! ```text
//! A[k] = 2·|X[k]| / Σw     for 0 < k < N/2,
//! A[k] =   |X[k]| / Σw     for k = 0 and, if N is even, k = N/2.
//! ```
//!
//! Dividing by `Σw = N·CG`, the window's coherent gain `CG` times `N`, corrects the window's
//! loss of amplitude, so a sine `A·sin(2πf t + φ)` whose frequency `f` is exactly on a bin
//! shows the amplitude `A` at that bin, and a constant `c` shows `|c|` at 0 Hz, with or
//! without the Hann window. (Off-bin sines lose up to 36 % (rectangular) or 15 % (Hann) to
//! scalloping and leak into neighbouring bins.)

use realfft::RealFftPlanner;
use serde::Serialize;

use super::error::{check_sample_rate, SignalError};
use super::window::{coherent_gain, Window};

/// A single-sided amplitude spectrum: `amplitudes[k]` at `frequencies[k] = k·resolution_hz`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AmplitudeSpectrum {
    /// Bin frequencies in Hz, from 0 to the Nyquist frequency (or just below it).
    pub frequencies: Vec<f64>,
    /// Amplitudes in the unit of the record.
    pub amplitudes: Vec<f64>,
    /// Bin spacing `fs / N` in Hz.
    pub resolution_hz: f64,
}

/// The single-sided amplitude spectrum of `samples` taken at `sample_rate_hz`, over the
/// whole record (one FFT of length `samples.len()`), after applying `window`.
///
/// The record is used as it is: remove its mean first if a large DC component would
/// obscure the spectrum. Errors on fewer than 2 samples or a bad sample rate.
pub fn amplitude_spectrum(
    samples: &[f64],
    sample_rate_hz: f64,
    window: Window,
) -> Result<AmplitudeSpectrum, SignalError> {
    check_sample_rate(sample_rate_hz)?;
    let n = samples.len();
    if n < 2 {
        return Err(SignalError::SignalTooShort {
            len: n,
            required: 2,
        });
    }
    let weights = window.coefficients(n);
    let weight_sum = n as f64 * coherent_gain(&weights);

    let mut input: Vec<f64> = samples.iter().zip(&weights).map(|(x, w)| x * w).collect();
    let fft = RealFftPlanner::<f64>::new().plan_fft_forward(n);
    let mut spectrum = fft.make_output_vec();
    fft.process(&mut input, &mut spectrum)
        .map_err(|error| SignalError::Transform(error.to_string()))?;

    let bins = n / 2 + 1;
    let resolution_hz = sample_rate_hz / n as f64;
    let amplitudes = spectrum
        .iter()
        .enumerate()
        .map(|(k, value)| {
            let single_sided = if k == 0 || 2 * k == n { 1.0 } else { 2.0 };
            single_sided * value.norm() / weight_sum
        })
        .collect();
    let frequencies = (0..bins).map(|k| k as f64 * resolution_hz).collect();
    Ok(AmplitudeSpectrum {
        frequencies,
        amplitudes,
        resolution_hz,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constant_appears_at_zero_hertz() {
        for window in [Window::Rectangular, Window::Hann] {
            let spectrum = amplitude_spectrum(&[-2.5; 64], 10.0, window).unwrap();
            assert!((spectrum.amplitudes[0] - 2.5).abs() < 1e-12);
            assert_eq!(spectrum.frequencies.len(), 33);
            assert!((spectrum.frequencies[32] - 5.0).abs() < 1e-12);
        }
    }

    #[test]
    fn odd_length_has_no_nyquist_bin() {
        let spectrum = amplitude_spectrum(&[1.0; 9], 9.0, Window::Rectangular).unwrap();
        assert_eq!(spectrum.frequencies.len(), 5);
        assert!((spectrum.resolution_hz - 1.0).abs() < 1e-15);
    }

    #[test]
    fn rejects_short_records_and_bad_rates() {
        assert!(matches!(
            amplitude_spectrum(&[1.0], 10.0, Window::Hann),
            Err(SignalError::SignalTooShort {
                len: 1,
                required: 2
            })
        ));
        assert!(matches!(
            amplitude_spectrum(&[1.0, 2.0], f64::NAN, Window::Hann),
            Err(SignalError::InvalidSampleRate(_))
        ));
    }
}
