//! The frequency-domain analysis of an acceleration record: a fourth-order Butterworth
//! low-pass, the FFT amplitude spectrum, the Welch PSD, the dominant peaks, and the share of
//! the frequency-weighted energy (Wk unless told otherwise) in the 1–4 Hz band and in the
//! 4–8 Hz band of Wk's peak. When the caller knows the system behind the record, it passes
//! its forcing frequencies and modes as [`PeakExplanations`], and each peak is attributed to
//! one of them.

use serde::Serialize;

use crate::analysis::modal::Mode;
use crate::iso2631::{Iso2631Error, Weighting, WeightingFilter};
use crate::plot::{Chart, Figure, Series};
use crate::signal::{
    amplitude_spectrum, find_peaks, welch_psd, Butterworth, PeakOptions, SignalError, Window,
};

/// Settings of the analysis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpectralOptions {
    /// Cut-off of the fourth-order Butterworth low-pass, Hz.
    pub cutoff_hz: f64,
    /// Welch segment length, samples.
    pub segment_length: usize,
    /// At most this many dominant peaks.
    pub peaks: usize,
    /// Peaks of at least this fraction of the highest one.
    pub relative_threshold: f64,
    /// The frequency weighting of the band-energy shares.
    pub weighting: Weighting,
}

impl Default for SpectralOptions {
    fn default() -> Self {
        SpectralOptions {
            cutoff_hz: 30.0,
            segment_length: 1024,
            peaks: 6,
            relative_threshold: 0.05,
            weighting: Weighting::Wk,
        }
    }
}

/// A known forcing frequency of the system behind the record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Forcing {
    /// What it is, e.g. "terrain forcing frequency V/λ".
    pub label: String,
    pub frequency_hz: f64,
}

/// What the caller knows of the system behind the record, to explain its peaks.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct PeakExplanations {
    /// Periodic forcing frequencies (lines in the spectrum).
    pub forcing: Vec<Forcing>,
    /// The system's modes (resonances).
    pub modes: Vec<Mode>,
    /// A broadband excitation: look for resonances in the averaged Welch PSD rather than
    /// for lines in the single FFT.
    pub broadband: bool,
}

/// A dominant peak of the amplitude spectrum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExplainedPeak {
    pub frequency_hz: f64,
    /// Amplitude of the (Hann-windowed) spectrum, in the record's unit; for a broadband
    /// excitation, the Welch PSD there (unit²/Hz).
    pub amplitude: f64,
    /// What the peak is, when the explanations account for it.
    pub explanation: Option<String>,
}

/// The result of the analysis.
#[derive(Debug, Clone, Serialize)]
pub struct SpectralReport {
    pub options: SpectralOptions,
    pub sample_rate_hz: f64,
    pub frequency_resolution_hz: f64,
    pub peaks: Vec<ExplainedPeak>,
    /// Share of the weighted signal's PSD integral between 1 and 4 Hz.
    pub weighted_share_1_to_4_hz: f64,
    /// Share of the weighted signal's PSD integral between 4 and 8 Hz.
    pub weighted_share_4_to_8_hz: f64,
    /// The forcing frequencies given.
    pub forcing: Vec<Forcing>,
    /// The modes given.
    pub modes: Vec<Mode>,
    /// Peaks that nothing given explains.
    pub unexplained_peaks: usize,
    /// The peaks were found in the Welch PSD (a broadband excitation: their `amplitude` is a
    /// density, (m/s²)²/Hz), not in the FFT amplitude spectrum (m/s²).
    pub broadband_peaks: bool,
    /// The Welch PSD's resolution, Hz.
    pub psd_resolution_hz: f64,
    /// What the reader should know of the analysis's limits (a mode the PSD's resolution is
    /// too coarse to show).
    pub notes: Vec<String>,
    /// The curves behind the figure: the FFT amplitude spectrum (m/s²) and the Welch PSDs
    /// ((m/s²)²/Hz) of the low-passed record, as it is and weighted.
    pub data: SpectralData,
}

/// The curves, for plotting.
#[derive(Debug, Clone, Default, Serialize)]
pub struct SpectralData {
    pub frequencies: Vec<f64>,
    pub amplitudes: Vec<f64>,
    pub psd_frequencies: Vec<f64>,
    pub psd: Vec<f64>,
    /// The PSD of the low-passed record weighted: comparable with `psd` bin by bin (their
    /// ratio is the weighting's gain squared).
    pub weighted_psd: Vec<f64>,
}

#[derive(Debug, thiserror::Error)]
pub enum SpectralError {
    #[error(transparent)]
    Signal(#[from] SignalError),
    #[error(transparent)]
    Iso2631(#[from] Iso2631Error),
}

/// The lowest oscillating mode of `explanations` (damped natural frequency, Hz), if any.
fn lowest_mode_hz(explanations: &PeakExplanations) -> Option<(usize, f64)> {
    explanations
        .modes
        .iter()
        .enumerate()
        .filter(|(_, mode)| mode.damped_frequency_hz > 0.0)
        .map(|(index, mode)| (index, mode.damped_frequency_hz))
        .min_by(|a, b| a.1.total_cmp(&b.1))
}

/// The Welch segment, samples, for `sample_count` samples taken at `sample_rate_hz`: at
/// least `shortest`, and long enough that the PSD resolves the lowest mode of
/// `explanations` (a resolution of half its frequency or finer, so that a bin lies near
/// it), a power of two; at most half the record (three segments overlapping by half), and
/// never shorter than `shortest` for that.
pub fn segment_for_modes(
    sample_rate_hz: f64,
    sample_count: usize,
    explanations: &PeakExplanations,
    shortest: usize,
) -> usize {
    let Some((_, lowest_hz)) = lowest_mode_hz(explanations) else {
        return shortest;
    };
    let needed = (2.0 * sample_rate_hz / lowest_hz).ceil();
    if !needed.is_finite() || needed <= shortest as f64 {
        return shortest;
    }
    let needed = (needed.min(usize::MAX as f64 / 4.0) as usize).next_power_of_two();
    let half_record = sample_count / 2;
    if half_record < needed {
        // The largest power of two within half the record, if longer than `shortest`.
        let most = 1usize << (usize::BITS - 1 - half_record.max(1).leading_zeros());
        return most.max(shortest);
    }
    needed
}

/// The frequency a peak is attributed to must lie within this distance: three bins of the
/// spectrum or 5 % of the frequency, whichever is larger.
fn matches(peak_hz: f64, candidate_hz: f64, resolution_hz: f64) -> bool {
    (peak_hz - candidate_hz).abs() <= (3.0 * resolution_hz).max(0.05 * candidate_hz)
}

fn explain(peak_hz: f64, resolution_hz: f64, explanations: &PeakExplanations) -> Option<String> {
    if let Some(forcing) = explanations
        .forcing
        .iter()
        .find(|forcing| matches(peak_hz, forcing.frequency_hz, resolution_hz))
    {
        return Some(format!(
            "{} = {:.3} Hz",
            forcing.label, forcing.frequency_hz
        ));
    }
    explanations
        .modes
        .iter()
        .enumerate()
        .filter(|(_, mode)| {
            mode.damped_frequency_hz > 0.0
                && matches(peak_hz, mode.damped_frequency_hz, resolution_hz)
        })
        .min_by(|a, b| {
            (a.1.damped_frequency_hz - peak_hz)
                .abs()
                .total_cmp(&(b.1.damped_frequency_hz - peak_hz).abs())
        })
        .map(|(index, mode)| {
            format!(
                "mode {}: damped natural frequency {:.3} Hz (damping ratio {:.3})",
                index + 1,
                mode.damped_frequency_hz,
                mode.damping_ratio
            )
        })
}

/// Analyses `samples` taken at `sample_rate_hz`; `explanations` (empty when nothing is
/// known of the system) attribute the peaks.
pub fn analyse(
    samples: &[f64],
    sample_rate_hz: f64,
    options: &SpectralOptions,
    explanations: &PeakExplanations,
) -> Result<SpectralReport, SpectralError> {
    let low_pass = Butterworth::low_pass(4, options.cutoff_hz, sample_rate_hz)?;
    let filtered = low_pass.filtfilt(samples)?;
    let spectrum = amplitude_spectrum(&filtered, sample_rate_hz, Window::Hann)?;
    let psd = welch_psd(&filtered, sample_rate_hz, options.segment_length)?;
    // The shares of the weighted energy are the record's own (the weighting band-limits
    // it); the weighted PSD drawn beside the low-passed one is of the same low-passed signal.
    let weighting = WeightingFilter::new(options.weighting, sample_rate_hz)?;
    let weighted = weighting.apply(samples);
    let weighted_psd = welch_psd(&weighted, sample_rate_hz, options.segment_length)?;
    let weighted_low_passed = welch_psd(
        &weighting.apply(&filtered),
        sample_rate_hz,
        options.segment_length,
    )?;
    let mut notes = Vec::new();
    if let Some((index, lowest_hz)) = lowest_mode_hz(explanations) {
        if psd.resolution_hz > 0.5 * lowest_hz {
            let needed = segment_for_modes(sample_rate_hz, usize::MAX, explanations, 2);
            notes.push(format!(
                "the Welch PSD's resolution, {} Hz, is too coarse to show mode {} at {} Hz: it \
                 takes segments of {needed} samples (0.5·{} Hz or finer), a record of at least \
                 {} s",
                crate::number_format::significant(psd.resolution_hz, 3),
                index + 1,
                crate::number_format::significant(lowest_hz, 3),
                crate::number_format::significant(lowest_hz, 3),
                crate::number_format::significant(2.0 * needed as f64 / sample_rate_hz, 3),
            ));
        }
    }
    let peak_options = PeakOptions {
        relative_threshold: options.relative_threshold,
        min_separation_hz: 3.0 * spectrum.resolution_hz,
        max_peaks: Some(options.peaks),
    };
    // A periodic forcing shows as a line: find it in the fine FFT spectrum. A broadband
    // excitation makes the single FFT a noisy periodogram: find the resonances in the
    // averaged Welch PSD instead.
    let (found, resolution_hz) = if explanations.broadband {
        let peak_options = PeakOptions {
            min_separation_hz: 2.0 * psd.resolution_hz,
            ..peak_options
        };
        (
            find_peaks(&psd.frequencies, &psd.density, &peak_options)?,
            psd.resolution_hz,
        )
    } else {
        (
            find_peaks(&spectrum.frequencies, &spectrum.amplitudes, &peak_options)?,
            spectrum.resolution_hz,
        )
    };
    let peaks: Vec<ExplainedPeak> = found
        .iter()
        .map(|peak| ExplainedPeak {
            frequency_hz: peak.frequency_hz,
            amplitude: peak.magnitude,
            explanation: explain(peak.frequency_hz, resolution_hz, explanations),
        })
        .collect();
    Ok(SpectralReport {
        options: *options,
        sample_rate_hz,
        frequency_resolution_hz: spectrum.resolution_hz,
        unexplained_peaks: peaks
            .iter()
            .filter(|peak| peak.explanation.is_none())
            .count(),
        weighted_share_1_to_4_hz: weighted_psd.band_share(1.0, 4.0)?,
        weighted_share_4_to_8_hz: weighted_psd.band_share(4.0, 8.0)?,
        forcing: explanations.forcing.clone(),
        modes: explanations.modes.clone(),
        broadband_peaks: explanations.broadband,
        peaks,
        psd_resolution_hz: psd.resolution_hz,
        notes,
        data: SpectralData {
            frequencies: spectrum.frequencies,
            amplitudes: spectrum.amplitudes,
            psd_frequencies: psd.frequencies.clone(),
            psd: psd.density,
            weighted_psd: weighted_low_passed.density,
        },
    })
}

impl SpectralReport {
    pub fn to_text(&self) -> String {
        let mut text = format!(
            "Spectrum: fourth-order Butterworth low-pass at {} Hz (zero phase), FFT resolution {} Hz, Welch segments of {} samples (PSD resolution {} Hz)\n",
            crate::number_format::significant(self.options.cutoff_hz, 4),
            crate::number_format::significant(self.frequency_resolution_hz, 4),
            self.options.segment_length,
            crate::number_format::significant(self.psd_resolution_hz, 4)
        );
        for note in &self.notes {
            text.push_str(&format!("  note: {note}\n"));
        }
        for forcing in &self.forcing {
            text.push_str(&format!(
                "  {}: {:.3} Hz\n",
                forcing.label, forcing.frequency_hz
            ));
        }
        for (index, mode) in self.modes.iter().enumerate() {
            if mode.time_constants_s.is_empty() {
                text.push_str(&format!(
                    "  mode {}: damped natural frequency {:.3} Hz, undamped {:.3} Hz, damping ratio {:.3}\n",
                    index + 1,
                    mode.damped_frequency_hz,
                    mode.natural_frequency_hz,
                    mode.damping_ratio
                ));
            } else {
                let constants: Vec<String> = mode
                    .time_constants_s
                    .iter()
                    .map(|value| format!("{value:.4} s"))
                    .collect();
                text.push_str(&format!(
                    "  mode {}: not oscillating (damping ratio {:.3}), time constants {}\n",
                    index + 1,
                    mode.damping_ratio,
                    constants.join(" and ")
                ));
            }
        }
        text.push_str("  dominant peaks:\n");
        for peak in &self.peaks {
            let unit = if self.broadband_peaks {
                "(m/s²)²/Hz"
            } else {
                "m/s²"
            };
            text.push_str(&format!(
                "    {:8.3} Hz  {} {} {unit}  {}\n",
                peak.frequency_hz,
                if self.broadband_peaks {
                    "PSD"
                } else {
                    "amplitude"
                },
                crate::number_format::significant(peak.amplitude, 4),
                peak.explanation.as_deref().unwrap_or("(not explained)")
            ));
        }
        text.push_str(&format!(
            "  share of the {}-weighted energy: {:.1} % in 1–4 Hz, {:.1} % in 4–8 Hz\n",
            self.options.weighting,
            100.0 * self.weighted_share_1_to_4_hz,
            100.0 * self.weighted_share_4_to_8_hz
        ));
        text
    }

    /// The amplitude spectrum with the peaks marked, and the PSDs on a log scale; both over a
    /// log frequency axis (the DC bin is left out).
    pub fn figure(&self, title: &str) -> Figure {
        // ISO 2631-1's range for health, comfort and perception, 0.5 to 80 Hz, reaching
        // lower when a mode or a peak lies near or below 0.5 Hz.
        let lowest = self
            .modes
            .iter()
            .map(|mode| mode.damped_frequency_hz)
            .chain(self.peaks.iter().map(|peak| peak.frequency_hz))
            .filter(|frequency| *frequency > 0.0)
            .fold(f64::INFINITY, f64::min);
        let low = 0.5f64.min(0.8 * lowest);
        let high = 80.0f64.min(self.sample_rate_hz / 2.0);
        let clip = |x: &[f64], y: &[f64]| -> (Vec<f64>, Vec<f64>) {
            x.iter()
                .zip(y)
                .filter(|(x, _)| (low..=high).contains(*x))
                .map(|(x, y)| (*x, *y))
                .unzip()
        };
        let (frequencies, amplitudes) = clip(&self.data.frequencies, &self.data.amplitudes);
        let (psd_frequencies, psd) = clip(&self.data.psd_frequencies, &self.data.psd);
        let (_, weighted_psd) = clip(&self.data.psd_frequencies, &self.data.weighted_psd);
        Figure {
            charts: vec![
                Chart {
                    title: format!(
                        "{title}: FFT amplitude spectrum (Butterworth low-pass {} Hz)",
                        self.options.cutoff_hz
                    ),
                    x_label: "frequency (Hz)".into(),
                    y_label: "amplitude (m/s²)".into(),
                    series: vec![Series::new("amplitude", frequencies, amplitudes)],
                    log_x: true,
                    markers: self
                        .peaks
                        .iter()
                        .map(|peak| (peak.frequency_hz, format!("{:.2} Hz", peak.frequency_hz)))
                        .collect(),
                    // Both panels over the same frequencies, so their peaks line up.
                    x_range: Some((low, high)),
                    ..Chart::default()
                },
                Chart {
                    title: "Welch power spectral density".into(),
                    x_label: "frequency (Hz)".into(),
                    y_label: "PSD ((m/s²)²/Hz)".into(),
                    series: vec![
                        Series::new("low-passed", psd_frequencies.clone(), psd),
                        Series::new(
                            format!("low-passed, {}-weighted", self.options.weighting),
                            psd_frequencies,
                            weighted_psd,
                        ),
                    ],
                    log_x: true,
                    log_y: true,
                    markers: vec![
                        (1.0, "1 Hz".into()),
                        (4.0, "4 Hz".into()),
                        (8.0, "8 Hz".into()),
                    ],
                    x_range: Some((low, high)),
                    ..Chart::default()
                },
            ],
            width: 1100,
            height: 800,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with_lowest_mode(frequency_hz: f64) -> PeakExplanations {
        PeakExplanations {
            modes: vec![
                Mode {
                    damped_frequency_hz: 3.0,
                    natural_frequency_hz: 3.1,
                    damping_ratio: 0.3,
                    time_constants_s: Vec::new(),
                },
                Mode {
                    damped_frequency_hz: frequency_hz,
                    natural_frequency_hz: frequency_hz,
                    damping_ratio: 0.05,
                    time_constants_s: Vec::new(),
                },
            ],
            ..PeakExplanations::default()
        }
    }

    /// The segment resolves the lowest mode to half its frequency, as a power of two, within
    /// half the record; never below the shortest asked for.
    #[test]
    fn the_segment_is_long_enough_for_the_lowest_mode_where_the_record_allows() {
        let rate = 500.0;
        // 0.504 Hz: 2·500/0.504 = 1984.1 samples, so 2048 (0.244 Hz).
        let segment = segment_for_modes(rate, 5000, &with_lowest_mode(0.504), 1024);
        assert_eq!(segment, 2048);
        assert!(rate / segment as f64 <= 0.5 * 0.504);
        // A mode well resolved by the shortest keeps it.
        assert_eq!(
            segment_for_modes(rate, 5000, &with_lowest_mode(2.0), 1024),
            1024
        );
        assert_eq!(
            segment_for_modes(rate, 5000, &PeakExplanations::default(), 1024),
            1024
        );
        // 0.1 Hz needs 16384 samples: half of 20000 allows 8192 at most.
        assert_eq!(
            segment_for_modes(rate, 20_000, &with_lowest_mode(0.1), 1024),
            8192
        );
        // A record too short for more than the shortest keeps the shortest.
        assert_eq!(
            segment_for_modes(rate, 1500, &with_lowest_mode(0.1), 1024),
            1024
        );
    }
}
