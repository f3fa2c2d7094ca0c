//! Welch's cross-spectral estimate of a linear system from its input and its output taken
//! together: the auto-spectra G_xx and G_yy and the cross-spectrum G_xy averaged over Hann
//! segments overlapping by half, in memory of one segment. From them the H1 estimate of the
//! frequency response, H1 = G_xy / G_xx, and the coherence γ² = |G_xy|² / (G_xx·G_yy).
//!
//! Noise in the output that the input does not explain leaves H1 unbiased (it averages out
//! of G_xy) while it adds to G_yy: the ratio of the auto-spectra, (G_yy / G_xx)^½, is then
//! biased upward, and the coherence falls below 1 by as much.

use num_complex::Complex64;
use realfft::RealFftPlanner;

use super::error::check_sample_rate;
use super::window::Window;
use super::SignalError;

/// The averaged spectra of an input and an output (one-sided, per Hz).
#[derive(Debug, Clone, PartialEq)]
pub struct CrossSpectrum {
    pub frequencies: Vec<f64>,
    /// G_xx, the input's power spectral density.
    pub input_density: Vec<f64>,
    /// G_yy, the output's.
    pub output_density: Vec<f64>,
    /// G_xy, the cross-spectral density (the input's spectrum conjugated times the output's).
    pub cross_density: Vec<Complex64>,
    pub resolution_hz: f64,
    pub segments: usize,
}

impl CrossSpectrum {
    /// |H1| = |G_xy| / G_xx per frequency (`None` where the input has no power).
    pub fn h1_magnitude(&self) -> Vec<Option<f64>> {
        self.cross_density
            .iter()
            .zip(&self.input_density)
            .map(|(cross, input)| (*input > 0.0).then(|| cross.norm() / input))
            .collect()
    }

    /// γ² = |G_xy|² / (G_xx·G_yy) per frequency, in [0, 1] (`None` where either has no
    /// power). With one segment it is 1 whatever the data: it means something only over
    /// several.
    pub fn coherence(&self) -> Vec<Option<f64>> {
        self.cross_density
            .iter()
            .zip(self.input_density.iter().zip(&self.output_density))
            .map(|(cross, (input, output))| {
                (*input > 0.0 && *output > 0.0)
                    .then(|| (cross.norm_sqr() / (input * output)).min(1.0))
            })
            .collect()
    }
}

/// [`CrossSpectrum`] of sample pairs that arrive one at a time.
pub struct CrossSpectrumAccumulator {
    sample_rate_hz: f64,
    segment_len: usize,
    step: usize,
    window: Vec<f64>,
    fft: std::sync::Arc<dyn realfft::RealToComplex<f64>>,
    /// The pairs of the segment being filled.
    input_buffer: Vec<f64>,
    output_buffer: Vec<f64>,
    input_sum: Vec<f64>,
    output_sum: Vec<f64>,
    cross_sum: Vec<Complex64>,
    real: Vec<f64>,
    input_spectrum: Vec<Complex64>,
    output_spectrum: Vec<Complex64>,
    scratch: Vec<Complex64>,
    segments: usize,
}

impl CrossSpectrumAccumulator {
    /// Errors on a bad sample rate or a segment length below 2.
    pub fn new(
        sample_rate_hz: f64,
        segment_len: usize,
    ) -> Result<CrossSpectrumAccumulator, SignalError> {
        check_sample_rate(sample_rate_hz)?;
        if segment_len < 2 {
            return Err(SignalError::InvalidSegmentLength(segment_len));
        }
        let fft = RealFftPlanner::<f64>::new().plan_fft_forward(segment_len);
        let bins = segment_len / 2 + 1;
        Ok(CrossSpectrumAccumulator {
            sample_rate_hz,
            segment_len,
            step: segment_len - segment_len / 2,
            window: Window::Hann.coefficients(segment_len),
            real: fft.make_input_vec(),
            input_spectrum: fft.make_output_vec(),
            output_spectrum: fft.make_output_vec(),
            scratch: fft.make_scratch_vec(),
            fft,
            input_buffer: Vec::with_capacity(segment_len),
            output_buffer: Vec::with_capacity(segment_len),
            input_sum: vec![0.0; bins],
            output_sum: vec![0.0; bins],
            cross_sum: vec![Complex64::new(0.0, 0.0); bins],
            segments: 0,
        })
    }

    /// The segment's samples less their mean, windowed, transformed into `spectrum`.
    fn transform(
        fft: &dyn realfft::RealToComplex<f64>,
        window: &[f64],
        samples: &[f64],
        real: &mut [f64],
        spectrum: &mut [Complex64],
        scratch: &mut [Complex64],
    ) -> Result<(), SignalError> {
        let mean = samples.iter().sum::<f64>() / samples.len() as f64;
        for ((slot, x), w) in real.iter_mut().zip(samples).zip(window) {
            *slot = (x - mean) * w;
        }
        fft.process_with_scratch(real, spectrum, scratch)
            .map_err(|error| SignalError::Transform(error.to_string()))
    }

    /// The next pair: the input's sample and the output's, taken at the same time.
    pub fn push(&mut self, input: f64, output: f64) -> Result<(), SignalError> {
        self.input_buffer.push(input);
        self.output_buffer.push(output);
        if self.input_buffer.len() < self.segment_len {
            return Ok(());
        }
        let fft = self.fft.as_ref();
        Self::transform(
            fft,
            &self.window,
            &self.input_buffer,
            &mut self.real,
            &mut self.input_spectrum,
            &mut self.scratch,
        )?;
        Self::transform(
            fft,
            &self.window,
            &self.output_buffer,
            &mut self.real,
            &mut self.output_spectrum,
            &mut self.scratch,
        )?;
        for (bin, (x, y)) in self
            .input_spectrum
            .iter()
            .zip(&self.output_spectrum)
            .enumerate()
        {
            self.input_sum[bin] += x.norm_sqr();
            self.output_sum[bin] += y.norm_sqr();
            self.cross_sum[bin] += x.conj() * y;
        }
        self.segments += 1;
        self.input_buffer.drain(..self.step);
        self.output_buffer.drain(..self.step);
        Ok(())
    }

    /// The spectra of the whole segments pushed; errors when not one segment was filled.
    pub fn finish(&self) -> Result<CrossSpectrum, SignalError> {
        if self.segments == 0 {
            return Err(SignalError::SignalTooShort {
                len: self.input_buffer.len(),
                required: self.segment_len,
            });
        }
        let window_power: f64 = self.window.iter().map(|w| w * w).sum();
        let scale = 1.0 / (self.sample_rate_hz * window_power * self.segments as f64);
        let one_sided = |bin: usize| {
            if bin == 0 || 2 * bin == self.segment_len {
                scale
            } else {
                2.0 * scale
            }
        };
        let resolution_hz = self.sample_rate_hz / self.segment_len as f64;
        Ok(CrossSpectrum {
            frequencies: (0..self.input_sum.len())
                .map(|bin| bin as f64 * resolution_hz)
                .collect(),
            input_density: (0..self.input_sum.len())
                .map(|bin| one_sided(bin) * self.input_sum[bin])
                .collect(),
            output_density: (0..self.output_sum.len())
                .map(|bin| one_sided(bin) * self.output_sum[bin])
                .collect(),
            cross_density: (0..self.cross_sum.len())
                .map(|bin| one_sided(bin) * self.cross_sum[bin])
                .collect(),
            resolution_hz,
            segments: self.segments,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The auto-spectra are Welch's PSDs of each channel, bit for bit; an output that is the
    /// input times 3 has |H1| = 3 and a coherence of 1.
    #[test]
    fn the_auto_spectra_are_welchs_and_a_gain_is_recovered() {
        let rate = 200.0;
        let input: Vec<f64> = (0..4000)
            .map(|n| {
                let t = f64::from(n) / rate;
                (2.0 * std::f64::consts::PI * 3.0 * t).sin()
                    + 0.5 * (2.0 * std::f64::consts::PI * 17.0 * t).cos()
            })
            .collect();
        let mut accumulator = CrossSpectrumAccumulator::new(rate, 256).unwrap();
        for &sample in &input {
            accumulator.push(sample, 3.0 * sample).unwrap();
        }
        let spectra = accumulator.finish().unwrap();
        let welch = super::super::welch_psd(&input, rate, 256).unwrap();
        assert_eq!(spectra.input_density, welch.density);
        assert_eq!(spectra.segments, welch.segments);
        let h1 = spectra.h1_magnitude();
        let coherence = spectra.coherence();
        for (bin, frequency) in spectra.frequencies.iter().enumerate() {
            if (*frequency - 3.125).abs() < 0.01 || (*frequency - 17.1875).abs() < 0.01 {
                assert!((h1[bin].unwrap() - 3.0).abs() < 1e-12, "{frequency}");
                assert!((coherence[bin].unwrap() - 1.0).abs() < 1e-12, "{frequency}");
            }
        }
    }
}
