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
    /// E[ln(estimate/power)]: the log of a Welch estimate, χ² with ν degrees of freedom, is
    /// low on average by ψ(ν/2) − ln(ν/2) (8.6 % in power for one bin over six segments).
    pub log_bias: f64,
}

/// The degrees of freedom of a band's power summed over `bins` Hann-windowed bins and
/// averaged over `segments` half-overlapping segments: 2 per independent periodogram value.
/// Adjacent bins of a Hann window are correlated (their powers by 4/9, bins two apart by
/// 1/36), so m bins count as m²/(m + 2(m − 1)·4/9 + 2(m − 2)·1/36); segments overlapping by
/// half count as n/1.056 (Welch, 1967).
pub fn band_degrees_of_freedom(bins: usize, segments: f64) -> f64 {
    let m = bins as f64;
    let variance = m + 2.0 * (m - 1.0).max(0.0) * 4.0 / 9.0 + 2.0 * (m - 2.0).max(0.0) / 36.0;
    2.0 * (m * m / variance) * (segments / 1.056)
}

/// ψ′(x), the trigamma function, for x > 0: the recurrence ψ′(x) = ψ′(x + 1) + 1/x² up to
/// x ≥ 10, then its asymptotic series 1/x + 1/(2x²) + 1/(6x³) − 1/(30x⁵) + 1/(42x⁷) −
/// 1/(30x⁹) (the next term, 5/(66x¹¹), is below 1e-11 there). The variance of ln of a gamma
/// variable of shape x.
pub fn trigamma(mut x: f64) -> f64 {
    let mut sum = 0.0;
    while x < 10.0 {
        sum += 1.0 / (x * x);
        x += 1.0;
    }
    let inverse = 1.0 / x;
    let square = inverse * inverse;
    sum + inverse
        + 0.5 * square
        + inverse
            * square
            * (1.0 / 6.0 - square * (1.0 / 30.0 - square * (1.0 / 42.0 - square / 30.0)))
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
                        ((1.0 - typical) / (2.0 * typical * segments / 1.056))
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
                        let half_dof = 0.5 * band_degrees_of_freedom(bins.len(), segments);
                        (value > noise).then(|| Band {
                            centre_hz: *centre,
                            error: (trigamma(half_dof).sqrt() * (value + noise) / value)
                                .max(SMALLEST_BAND_ERROR),
                            log_bias: statrs::function::gamma::digamma(half_dof) - half_dof.ln(),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trigamma_meets_its_known_values() {
        // ψ′(1) = π²/6, ψ′(1/2) = π²/2, ψ′(6) = π²/6 − Σ 1/k² for k = 1..5.
        let pi_square = std::f64::consts::PI * std::f64::consts::PI;
        assert!((trigamma(1.0) - pi_square / 6.0).abs() < 1e-10);
        assert!((trigamma(0.5) - pi_square / 2.0).abs() < 1e-10);
        let partial: f64 = (1..=5).map(|k| 1.0 / (k * k) as f64).sum();
        assert!((trigamma(6.0) - (pi_square / 6.0 - partial)).abs() < 1e-10);
    }

    #[test]
    fn a_band_of_one_bin_has_two_degrees_of_freedom_a_segment() {
        assert!((band_degrees_of_freedom(1, 1.056) - 2.0).abs() < 1e-12);
        // Many bins count about half: 1 + 8/9 + 1/18 per bin.
        let wide = band_degrees_of_freedom(1000, 1.056) / 2000.0;
        assert!(
            (wide - 1.0 / (1.0 + 8.0 / 9.0 + 1.0 / 18.0)).abs() < 2e-3,
            "{wide}"
        );
    }
}
