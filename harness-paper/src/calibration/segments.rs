//! A run's records cut into Hann segments overlapping by half, each segment's spectrum
//! kept: the spectra and cross-spectra of the run are their average, and a bootstrap
//! resamples them. Segments that hold a sample marked bad (clipped, dropped out) are left
//! out. Only the bins up to [`HIGHEST_HZ`] are kept.

use harness_core::iso2631::Axis;
use num_complex::Complex64;
use realfft::RealFftPlanner;

use super::records::RunRecords;
use crate::measurement_points::Point;

/// The longest segment, s: its resolution (1/8 Hz) resolves the lowest band fitted, 0.5 Hz.
pub const SEGMENT_SECONDS: f64 = 8.0;
/// The fewest segments a run needs.
pub const FEWEST_SEGMENTS: usize = 4;
/// The highest frequency kept, Hz.
pub const HIGHEST_HZ: f64 = 25.0;

/// One channel: a point's axis.
pub type Channel = (Point, Axis);

/// The run's segment spectra.
#[derive(Debug, Clone)]
pub struct SegmentSpectra {
    pub frequencies: Vec<f64>,
    pub resolution_hz: f64,
    pub channels: Vec<Channel>,
    /// Per segment, per channel, per bin: the windowed FFT scaled so that
    /// 2·|X|² is the one-sided PSD, m²/s⁴/Hz (the first bin, 0 Hz, is not kept).
    pub segments: Vec<Vec<Vec<Complex64>>>,
    /// Segments that were left out for a bad sample.
    pub left_out: usize,
    /// The window's spectral kernel |W(ν)|² at ν = j·Δf/[`KERNEL_STEPS`] for j from
    /// −[`KERNEL_REACH`] to +[`KERNEL_REACH`], summing to 1: a Welch estimate at f expects
    /// the spectrum averaged over it, E[Ĝ(f)] = Σ_j K_j·G(f + ν_j).
    pub kernel: Vec<f64>,
    /// Per channel, the sensor noise's PSD, (m/s²)²/Hz: white over the bandwidth of the
    /// rate it was sampled at (resampling to a lower rate keeps the density).
    pub noise_density: Vec<f64>,
}

/// Points of the kernel per bin.
pub const KERNEL_STEPS: usize = 4;
/// The kernel's reach either side, in points: three bins (the Hann window's main lobe is
/// two; its side lobes beyond three are below 0.1 % of the whole).
pub const KERNEL_REACH: usize = 3 * KERNEL_STEPS;

/// |W(ν)|² of `window` at ν = j·Δf/[`KERNEL_STEPS`], normalised to sum 1.
fn spectral_kernel(window: &[f64]) -> Vec<f64> {
    let length = window.len() as f64;
    let reach = KERNEL_REACH as isize;
    let values: Vec<f64> = (-reach..=reach)
        .map(|offset| {
            // ν in cycles per sample: (offset / KERNEL_STEPS) bins of 1/N.
            let nu = offset as f64 / (KERNEL_STEPS as f64 * length);
            let (mut real, mut imaginary) = (0.0, 0.0);
            for (n, weight) in window.iter().enumerate() {
                let angle = 2.0 * std::f64::consts::PI * nu * n as f64;
                real += weight * angle.cos();
                imaginary -= weight * angle.sin();
            }
            real * real + imaginary * imaginary
        })
        .collect();
    let total: f64 = values.iter().sum();
    values.iter().map(|value| value / total).collect()
}

impl SegmentSpectra {
    pub fn channel(&self, channel: Channel) -> Option<usize> {
        self.channels.iter().position(|each| *each == channel)
    }

    /// The run's averaged auto- or cross-spectrum of `a` and `b` (conj(A)·B), weighted by
    /// each segment's count in `weights` (one per segment).
    pub fn cross(&self, a: usize, b: usize, weights: &[f64]) -> Vec<Complex64> {
        let total: f64 = weights.iter().sum();
        let mut sum = vec![Complex64::new(0.0, 0.0); self.frequencies.len()];
        for (segment, weight) in self.segments.iter().zip(weights) {
            if *weight == 0.0 {
                continue;
            }
            for ((slot, x), y) in sum.iter_mut().zip(&segment[a]).zip(&segment[b]) {
                *slot += x.conj() * y * (2.0 * weight);
            }
        }
        sum.iter().map(|value| value / total).collect()
    }
}

/// The length of a segment at `rate`, samples: 8 s (realfft plans any length).
pub fn segment_length(rate: f64) -> usize {
    (SEGMENT_SECONDS * rate).round() as usize
}

/// The shortest usable record at `rate`, s.
pub fn shortest_record_s(rate: f64) -> f64 {
    let length = segment_length(rate) as f64;
    (length * (FEWEST_SEGMENTS + 1) as f64 / 2.0) / rate
}

/// The segment spectra of every channel of `run`; an error when fewer than
/// [`FEWEST_SEGMENTS`] segments are free of bad samples.
pub fn segment_spectra(run: &RunRecords) -> Result<SegmentSpectra, String> {
    let rate = run.sample_rate_hz;
    let length = segment_length(rate);
    let step = length / 2;
    let samples = run.records.first().map_or(0, |record| record.len());
    let channels: Vec<Channel> = run
        .records
        .iter()
        .flat_map(|record| record.axes.iter().map(|(axis, _)| (record.point, *axis)))
        .collect();
    let noise_density: Vec<f64> = run
        .records
        .iter()
        .flat_map(|record| {
            let density = record.noise * record.noise / (0.5 * record.original_rate_hz);
            record.axes.iter().map(move |_| density)
        })
        .collect();
    let bad: Vec<bool> = (0..samples)
        .map(|index| run.records.iter().any(|record| record.bad[index]))
        .collect();
    let window: Vec<f64> = (0..length)
        .map(|n| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * n as f64 / length as f64).cos())
        .collect();
    let power: f64 = window.iter().map(|w| w * w).sum();
    let scale = 1.0 / (rate * power).sqrt();
    let resolution_hz = rate / length as f64;
    let bins = ((HIGHEST_HZ / resolution_hz).floor() as usize).min(length / 2);
    let frequencies: Vec<f64> = (1..=bins).map(|bin| bin as f64 * resolution_hz).collect();
    let mut planner = RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(length);
    let mut input = fft.make_input_vec();
    let mut output = fft.make_output_vec();
    let mut segments = Vec::new();
    let mut left_out = 0;
    let mut start = 0;
    while start + length <= samples {
        if bad[start..start + length].iter().any(|flag| *flag) {
            left_out += 1;
            start += step;
            continue;
        }
        let mut spectra = Vec::with_capacity(channels.len());
        for record in &run.records {
            for (_, values) in &record.axes {
                let slice = &values[start..start + length];
                let mean = slice.iter().sum::<f64>() / length as f64;
                for ((slot, value), weight) in input.iter_mut().zip(slice).zip(&window) {
                    *slot = (value - mean) * weight;
                }
                // The lengths are the plan's.
                let _ = fft.process(&mut input, &mut output);
                spectra.push(output[1..=bins].iter().map(|value| value * scale).collect());
            }
        }
        segments.push(spectra);
        start += step;
    }
    if segments.len() < FEWEST_SEGMENTS {
        return Err(format!(
            "the records hold {} s ({} usable segment{} of {} s{}): the lowest band fitted, 0.5 Hz, needs {} segments, a record of at least {} s",
            harness_core::number_format::significant(samples as f64 / rate, 3),
            segments.len(),
            if segments.len() == 1 { "" } else { "s" },
            harness_core::number_format::significant(length as f64 / rate, 3),
            if left_out > 0 {
                format!(", {left_out} left out for clipped or dropped samples")
            } else {
                String::new()
            },
            FEWEST_SEGMENTS,
            harness_core::number_format::significant(shortest_record_s(rate), 3),
        ));
    }
    Ok(SegmentSpectra {
        frequencies,
        resolution_hz,
        channels,
        segments,
        left_out,
        kernel: spectral_kernel(&window),
        noise_density,
    })
}
