//! What a run's records say independently of the road sample they were taken on, from the
//! segment spectra: per axis the floor-to-seat transmissibility (the H1 estimate
//! |G_floor,seat| / G_floor, with its coherence), and per frame channel (floor, digging
//! unit) the band powers over one-third octaves. Each carries its standard error on the
//! log scale: Bendat and Piersol's (1 − γ²)/(2·γ²·n) for |H1|, 1/(m·n) for a band of m bins
//! averaged over n segments. Those set the weights of the fit; the confidence intervals
//! come from the bootstrap, which does not trust them.

use harness_core::iso2631::Axis;

use super::segments::{Channel, SegmentSpectra};
use crate::measurement_points::Point;

/// The frequencies fitted, Hz: from the lowest band an 8 s segment resolves to where the
/// seat's response has fallen below the sensors' noise.
pub const FITTED_SPAN_HZ: (f64, f64) = (0.5, 20.0);
/// Below this coherence a transmissibility bin is not fitted: noise or another input
/// moves the seat more than the floor does there.
pub const FEWEST_COHERENCE: f64 = 0.5;
/// Bins either side whose coherence sets a bin's weight.
const NEIGHBOURS: usize = 4;
/// The smallest standard errors assumed (ln scale): estimates are never better than this.
const SMALLEST_TRANSMISSIBILITY_ERROR: f64 = 0.01;
const SMALLEST_BAND_ERROR: f64 = 0.02;

/// One axis's transmissibility bins.
#[derive(Debug, Clone)]
pub struct TransmissibilityBins {
    pub axis: Axis,
    /// Indices into the segment spectra's frequencies.
    pub bins: Vec<usize>,
    pub magnitude: Vec<f64>,
    pub coherence: Vec<f64>,
    /// Standard error of ln|H1|.
    pub error: Vec<f64>,
}

/// One one-third-octave band of a channel.
#[derive(Debug, Clone)]
pub struct Band {
    pub centre_hz: f64,
    pub bins: std::ops::Range<usize>,
    /// Σ PSD·Δf over the band's bins, (m/s²)².
    pub power: f64,
    /// Standard error of ln(power).
    pub error: f64,
}

/// One frame channel's bands.
#[derive(Debug, Clone)]
pub struct ChannelBands {
    pub channel: Channel,
    pub bands: Vec<Band>,
}

/// A run's estimates.
#[derive(Debug, Clone)]
pub struct Estimates {
    pub transmissibility: Vec<TransmissibilityBins>,
    pub bands: Vec<ChannelBands>,
}

/// The nominal one-third-octave centres fitted, Hz.
const BAND_CENTRES: [f64; 17] = [
    0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0,
];

/// The estimates of `spectra` with each segment counted `weights` times; the bins and the
/// standard errors are those of `reference` when given (a bootstrap sample keeps the
/// original's), else found here.
pub fn estimates(
    spectra: &SegmentSpectra,
    weights: &[f64],
    reference: Option<&Estimates>,
) -> Estimates {
    let segments = spectra.segments.len() as f64;
    let frequencies = &spectra.frequencies;
    let in_span = |frequency: f64| (FITTED_SPAN_HZ.0..=FITTED_SPAN_HZ.1).contains(&frequency);
    let mut transmissibility = Vec::new();
    for axis in [Axis::X, Axis::Y, Axis::Z] {
        let (Some(floor), Some(seat)) = (
            spectra.channel((Point::Floor, axis)),
            spectra.channel((Point::Seat, axis)),
        ) else {
            continue;
        };
        // The floor sensor's noise biases H1 low by G_nn/G_ff: its power is taken out of the
        // floor's auto-spectrum (the seat sensor's noise averages out of the cross-spectrum).
        let floor_noise = spectra.noise_density[floor];
        let seat_noise = spectra.noise_density[seat];
        let input = spectra.cross(floor, floor, weights);
        let output = spectra.cross(seat, seat, weights);
        let cross = spectra.cross(floor, seat, weights);
        // |H1| from the floor's spectrum less its noise; the coherence of what the sensors
        // read, noise and all, which is what sets the estimate's scatter.
        let at = |bin: usize| {
            let (g_ff, g_ss) = (input[bin].re, output[bin].re);
            // A resampled estimate may come near the noise where the original did not: the
            // noise taken out is at most three quarters of what was read.
            let magnitude = cross[bin].norm() / (g_ff - floor_noise).max(0.25 * g_ff);
            let coherence = (cross[bin].norm_sqr() / (g_ff * g_ss)).min(1.0);
            (magnitude, coherence)
        };
        let entry = match reference.and_then(|reference| {
            reference
                .transmissibility
                .iter()
                .find(|entry| entry.axis == axis)
        }) {
            Some(original) => {
                let (magnitude, coherence) = original.bins.iter().map(|bin| at(*bin)).unzip();
                TransmissibilityBins {
                    magnitude,
                    coherence,
                    ..original.clone()
                }
            }
            None => {
                let mut entry = TransmissibilityBins {
                    axis,
                    bins: Vec::new(),
                    magnitude: Vec::new(),
                    coherence: Vec::new(),
                    error: Vec::new(),
                };
                // The weights and the choice of bins come from the coherence averaged over
                // the neighbouring bins: a bin's own coherence rises with its own error
                // (a larger |G_fs| by chance), and weighting or choosing by it would bias
                // the fit towards the bins that came out high.
                let raw: Vec<f64> = (0..frequencies.len())
                    .map(|bin| {
                        if input[bin].re > 0.0 && output[bin].re > 0.0 {
                            at(bin).1
                        } else {
                            0.0
                        }
                    })
                    .collect();
                let smoothed = |bin: usize| {
                    let (low, high) = (
                        bin.saturating_sub(NEIGHBOURS),
                        (bin + NEIGHBOURS).min(raw.len() - 1),
                    );
                    raw[low..=high].iter().sum::<f64>() / (high - low + 1) as f64
                };
                for (bin, frequency) in frequencies.iter().enumerate() {
                    // Where the noise is more than half of what a sensor reads, it is not fitted.
                    if !in_span(*frequency)
                        || input[bin].re <= 2.0 * floor_noise
                        || output[bin].re <= 2.0 * seat_noise
                    {
                        continue;
                    }
                    let (magnitude, coherence) = at(bin);
                    let typical = smoothed(bin);
                    if typical < FEWEST_COHERENCE || magnitude <= 0.0 {
                        continue;
                    }
                    entry.bins.push(bin);
                    entry.magnitude.push(magnitude);
                    entry.coherence.push(coherence);
                    entry.error.push(
                        ((1.0 - typical) / (2.0 * typical * segments))
                            .sqrt()
                            .max(SMALLEST_TRANSMISSIBILITY_ERROR),
                    );
                }
                if entry.bins.is_empty() {
                    continue;
                }
                entry
            }
        };
        transmissibility.push(entry);
    }
    let mut bands = Vec::new();
    for (index, channel) in spectra.channels.iter().enumerate() {
        if channel.0 == Point::Seat {
            continue;
        }
        let density = spectra.cross(index, index, weights);
        let noise = spectra.noise_density[index];
        let power = |range: &std::ops::Range<usize>| {
            let read = density[range.clone()]
                .iter()
                .map(|value| value.re)
                .sum::<f64>();
            let left = read - noise * range.len() as f64;
            left.max(0.25 * read) * spectra.resolution_hz
        };
        let noise_power =
            |range: &std::ops::Range<usize>| noise * range.len() as f64 * spectra.resolution_hz;
        let channel_bands = match reference.and_then(|reference| {
            reference
                .bands
                .iter()
                .find(|entry| entry.channel == *channel)
        }) {
            Some(original) => ChannelBands {
                channel: *channel,
                bands: original
                    .bands
                    .iter()
                    .map(|band| Band {
                        power: power(&band.bins),
                        ..band.clone()
                    })
                    .collect(),
            },
            None => ChannelBands {
                channel: *channel,
                bands: BAND_CENTRES
                    .iter()
                    .filter_map(|centre| {
                        let (low, high) = (
                            centre * 2f64.powf(-1.0 / 6.0),
                            centre * 2f64.powf(1.0 / 6.0),
                        );
                        let first = frequencies.iter().position(|f| *f >= low)?;
                        let end = frequencies
                            .iter()
                            .position(|f| *f >= high)
                            .unwrap_or(frequencies.len());
                        let bins = first..end;
                        if bins.is_empty() {
                            return None;
                        }
                        let value = power(&bins);
                        let noise = noise_power(&bins);
                        // The scatter is that of the power read, noise and all, relative
                        // to the power left when the noise is taken out.
                        (value > noise).then(|| Band {
                            centre_hz: *centre,
                            error: ((1.0 / (bins.len() as f64 * segments)).sqrt()
                                * (value + noise)
                                / value)
                                .max(SMALLEST_BAND_ERROR),
                            bins,
                            power: value,
                        })
                    })
                    .collect(),
            },
        };
        bands.push(channel_bands);
    }
    Estimates {
        transmissibility,
        bands,
    }
}
