//! Welch's estimate of the power spectral density, with the defaults of
//! `scipy.signal.welch(x, fs, nperseg=segment_len)` (`scaling="density"`).
//!
//! The record is cut into segments of `segment_len` samples overlapping by
//! `⌊segment_len/2⌋` (50 %); trailing samples that do not fill a segment are dropped. Each
//! segment has its mean removed ("detrend constant"), is multiplied by the periodic Hann
//! window `w` and transformed (FFT length = segment length). The one-sided density is
//!
//! ```text
//! P[k] = c_k · |X[k]|² / (fs · Σw²),   c_k = 1 at 0 Hz and at Nyquist (even length), else 2,
//! ```
//!
//! averaged over the segments, in (unit of the record)²/Hz. Its integral `Σ P[k]·Δf`
//! (Δf = fs / segment_len) estimates the variance of the record (Parseval).

use realfft::RealFftPlanner;
use serde::Serialize;

use super::error::{check_sample_rate, SignalError};
use super::window::Window;

/// A one-sided power spectral density: `density[k]` at `frequencies[k] = k·resolution_hz`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PowerSpectralDensity {
    /// Bin frequencies in Hz, from 0 to the Nyquist frequency (or just below it).
    pub frequencies: Vec<f64>,
    /// Density in (unit of the record)²/Hz.
    pub density: Vec<f64>,
    /// Bin spacing `fs / segment_len` in Hz.
    pub resolution_hz: f64,
    /// Segment length actually used (the requested one, or the record length if shorter).
    pub segment_len: usize,
    /// Number of segments averaged.
    pub segments: usize,
}

impl PowerSpectralDensity {
    /// The total power `Σ density[k] · resolution_hz`, an estimate of the record's variance.
    pub fn total_power(&self) -> f64 {
        self.density.iter().sum::<f64>() * self.resolution_hz
    }
}

/// Welch's PSD estimate of `samples` taken at `sample_rate_hz`, with Hann segments of
/// `segment_len` samples overlapping by half.
///
/// If the record is shorter than `segment_len`, one segment of the record's length is used
/// (as scipy does, with a warning there). Errors on a bad sample rate, a segment length
/// below 2 or a record of fewer than 2 samples.
pub fn welch_psd(
    samples: &[f64],
    sample_rate_hz: f64,
    segment_len: usize,
) -> Result<PowerSpectralDensity, SignalError> {
    check_sample_rate(sample_rate_hz)?;
    if segment_len < 2 {
        return Err(SignalError::InvalidSegmentLength(segment_len));
    }
    if samples.len() < 2 {
        return Err(SignalError::SignalTooShort {
            len: samples.len(),
            required: 2,
        });
    }
    let mut accumulator = WelchAccumulator::new(sample_rate_hz, segment_len.min(samples.len()))?;
    for &sample in samples {
        accumulator.push(sample)?;
    }
    accumulator.finish()
}

/// [`welch_psd`] of samples that arrive one at a time, in memory of one segment: the same
/// numbers, bit for bit, for the same segment length.
pub struct WelchAccumulator {
    sample_rate_hz: f64,
    segment_len: usize,
    step: usize,
    window: Vec<f64>,
    fft: std::sync::Arc<dyn realfft::RealToComplex<f64>>,
    /// The samples of the segment being filled.
    buffer: Vec<f64>,
    accumulated: Vec<f64>,
    input: Vec<f64>,
    spectrum: Vec<num_complex::Complex64>,
    scratch: Vec<num_complex::Complex64>,
    segments: usize,
}

impl WelchAccumulator {
    /// Errors on a bad sample rate or a segment length below 2.
    pub fn new(sample_rate_hz: f64, segment_len: usize) -> Result<WelchAccumulator, SignalError> {
        check_sample_rate(sample_rate_hz)?;
        if segment_len < 2 {
            return Err(SignalError::InvalidSegmentLength(segment_len));
        }
        let fft = RealFftPlanner::<f64>::new().plan_fft_forward(segment_len);
        Ok(WelchAccumulator {
            sample_rate_hz,
            segment_len,
            step: segment_len - segment_len / 2,
            window: Window::Hann.coefficients(segment_len),
            input: fft.make_input_vec(),
            spectrum: fft.make_output_vec(),
            scratch: fft.make_scratch_vec(),
            fft,
            buffer: Vec::with_capacity(segment_len),
            accumulated: vec![0.0; segment_len / 2 + 1],
            segments: 0,
        })
    }

    /// The next sample.
    pub fn push(&mut self, sample: f64) -> Result<(), SignalError> {
        self.buffer.push(sample);
        if self.buffer.len() < self.segment_len {
            return Ok(());
        }
        let mean = self.buffer.iter().sum::<f64>() / self.segment_len as f64;
        for ((slot, x), w) in self.input.iter_mut().zip(&self.buffer).zip(&self.window) {
            *slot = (x - mean) * w;
        }
        self.fft
            .process_with_scratch(&mut self.input, &mut self.spectrum, &mut self.scratch)
            .map_err(|error| SignalError::Transform(error.to_string()))?;
        for (sum, value) in self.accumulated.iter_mut().zip(&self.spectrum) {
            *sum += value.norm_sqr();
        }
        self.segments += 1;
        self.buffer.drain(..self.step);
        Ok(())
    }

    /// The density of the whole segments pushed; errors when not one segment was filled.
    pub fn finish(&self) -> Result<PowerSpectralDensity, SignalError> {
        if self.segments == 0 {
            return Err(SignalError::SignalTooShort {
                len: self.buffer.len(),
                required: self.segment_len,
            });
        }
        let window_power: f64 = self.window.iter().map(|w| w * w).sum();
        let scale = 1.0 / (self.sample_rate_hz * window_power * self.segments as f64);
        let density = self
            .accumulated
            .iter()
            .enumerate()
            .map(|(k, sum)| {
                let one_sided = if k == 0 || 2 * k == self.segment_len {
                    1.0
                } else {
                    2.0
                };
                one_sided * sum * scale
            })
            .collect();
        let resolution_hz = self.sample_rate_hz / self.segment_len as f64;
        Ok(PowerSpectralDensity {
            frequencies: (0..self.accumulated.len())
                .map(|k| k as f64 * resolution_hz)
                .collect(),
            density,
            resolution_hz,
            segment_len: self.segment_len,
            segments: self.segments,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_count_follows_half_overlap() {
        let psd = welch_psd(&[0.0; 1000], 100.0, 256).unwrap();
        // (1000 - 128) / 128 = 6 segments starting at 0, 128, ..., 640.
        assert_eq!(psd.segments, 6);
        assert_eq!(psd.frequencies.len(), 129);
        assert!((psd.resolution_hz - 100.0 / 256.0).abs() < 1e-15);
    }

    #[test]
    fn constant_record_has_no_power() {
        let psd = welch_psd(&[3.0; 512], 10.0, 128).unwrap();
        assert!(psd.total_power().abs() < 1e-20);
    }

    #[test]
    fn short_record_uses_one_segment() {
        let psd = welch_psd(&[1.0, -1.0, 1.0, -1.0, 1.0], 4.0, 256).unwrap();
        assert_eq!(psd.segment_len, 5);
        assert_eq!(psd.segments, 1);
    }

    #[test]
    fn rejects_bad_segment_length() {
        assert_eq!(
            welch_psd(&[0.0; 10], 10.0, 1),
            Err(SignalError::InvalidSegmentLength(1))
        );
    }
}
