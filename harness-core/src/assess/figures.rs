//! What a vibration meter's software draws for an assessed axis, collected in the same pass
//! as the assessment, in memory independent of the record's length:
//!
//! - the weighted time history (its lowest and highest value per column of the figure) with
//!   the running r.m.s. of ISO 2631-1 eq. (2) and the instant of the MTVV;
//! - the one-third-octave band r.m.s. values from 0.5 to 80 Hz, unweighted and weighted (each
//!   band times the weighting's factor at its mid-frequency, as ISO 2631-1 eq. (3) combines
//!   band values: `a_w = (Σ (W_i·a_i)²)^½`);
//! - the Welch power spectral density, unweighted and weighted (times `|W(f)|²`), 0.5–80 Hz.
//!
//! Each is data first ([`AxisFigures`], serialised into the JSON and written as CSV) and a
//! figure second ([`time_history_figure`], [`band_figure`], [`spectrum_figure`]).

use serde::Serialize;

use crate::iso2631::accumulator::WeightedSample;
use crate::iso2631::{analog_response, Axis, Weighting};
use crate::plot::{Chart, Figure, Series};
use crate::signal::{ThirdOctaveAnalyser, ThirdOctaveBand, WelchAccumulator};

/// The points of the time history, about one per column of a figure.
const HISTORY_POINTS: usize = 1500;

/// The frequency span of the spectra drawn, Hz.
pub const SPECTRUM_SPAN_HZ: (f64, f64) = (0.5, 80.0);

/// The Welch segment for a record of `evaluated` samples: about 10 s (a resolution of
/// 0.1 Hz, for the 0.5 Hz band), at most a quarter of the record (seven averages), a power of
/// two.
pub fn segment_length(sample_rate_hz: f64, evaluated: usize) -> usize {
    let wanted = (10.0 * sample_rate_hz).max(256.0) as usize;
    let most = (evaluated / 4).max(16);
    let length = wanted.min(most).max(16);
    // The largest power of two not above `length`.
    1usize << (usize::BITS - 1 - length.leading_zeros())
}

/// One point of the time history: a span of samples drawn as one column.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct HistoryPoint {
    /// The span's middle, s.
    pub time_s: f64,
    /// The lowest and highest weighted acceleration in the span, m/s².
    pub weighted_min: f64,
    pub weighted_max: f64,
    /// The highest running r.m.s. in the span (`None` before one integration time), m/s².
    pub running_rms: Option<f64>,
}

/// One band's values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BandValue {
    pub nominal_hz: f64,
    pub lower_hz: f64,
    pub upper_hz: f64,
    /// The band r.m.s. of the record, m/s².
    pub unweighted: f64,
    /// `|W(f_m)|`, the weighting's factor at the band's exact mid-frequency.
    pub weighting_factor: f64,
    /// `weighting_factor · unweighted`, m/s².
    pub weighted: f64,
}

/// The spectra, on the bins from 0.5 to 80 Hz.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpectrumData {
    pub frequency_hz: Vec<f64>,
    /// (m/s²)²/Hz.
    pub unweighted: Vec<f64>,
    pub weighted: Vec<f64>,
    pub resolution_hz: f64,
    pub segments: usize,
}

/// Everything drawn for one axis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AxisFigures {
    pub axis: Axis,
    pub weighting: Weighting,
    pub history: Vec<HistoryPoint>,
    /// When the running r.m.s. reached the MTVV (the end of its window), s, and the MTVV.
    pub mtvv_time_s: Option<f64>,
    pub mtvv: f64,
    pub bands: Vec<BandValue>,
    /// `None` when the record is too short for one Welch segment.
    pub spectrum: Option<SpectrumData>,
}

impl AxisFigures {
    /// Whether the axis is zero throughout (the paper model's fore-aft output): nothing to
    /// draw.
    pub fn is_zero(&self) -> bool {
        self.mtvv == 0.0
            && self
                .history
                .iter()
                .all(|point| point.weighted_min == 0.0 && point.weighted_max == 0.0)
            && self.bands.iter().all(|band| band.unweighted == 0.0)
    }
}

/// The axes worth a panel, in the order x, y, z the text lists them in: all but those zero
/// throughout (unless every axis is).
fn drawn(axes: &[AxisFigures]) -> Vec<&AxisFigures> {
    let nonzero: Vec<&AxisFigures> = axes.iter().filter(|figures| !figures.is_zero()).collect();
    let mut drawn = if nonzero.is_empty() {
        axes.iter().collect()
    } else {
        nonzero
    };
    drawn.sort_by_key(|figures| figures.axis.index());
    drawn
}

/// Collects an axis's figures as its samples are evaluated.
pub struct AxisFigureCollector {
    axis: Axis,
    weighting: Weighting,
    sample_rate_hz: f64,
    first_time_s: f64,
    settling: usize,
    stride: usize,
    pushed: usize,
    span: Option<(f64, f64, Option<f64>)>,
    span_count: usize,
    history: Vec<HistoryPoint>,
    mtvv: Option<(f64, f64)>,
    bands: ThirdOctaveAnalyser,
    welch: WelchAccumulator,
}

impl AxisFigureCollector {
    /// For a record of `samples` samples at `sample_rate_hz` starting at `first_time_s`, of
    /// which the first `settling` are not evaluated.
    pub fn new(
        axis: Axis,
        weighting: Weighting,
        sample_rate_hz: f64,
        first_time_s: f64,
        samples: usize,
        settling: usize,
    ) -> Result<AxisFigureCollector, crate::signal::SignalError> {
        let evaluated = samples.saturating_sub(settling);
        Ok(AxisFigureCollector {
            axis,
            weighting,
            sample_rate_hz,
            first_time_s,
            settling,
            stride: evaluated.div_ceil(HISTORY_POINTS).max(1),
            pushed: 0,
            span: None,
            span_count: 0,
            history: Vec::with_capacity(HISTORY_POINTS + 1),
            mtvv: None,
            bands: ThirdOctaveAnalyser::new(sample_rate_hz, settling)?,
            welch: WelchAccumulator::new(
                sample_rate_hz,
                segment_length(sample_rate_hz, evaluated),
            )?,
        })
    }

    /// The next sample, with its mean removed as the assessment removes it, and what the
    /// assessment's accumulator made of it.
    pub fn push(&mut self, sample: f64, evaluated: Option<WeightedSample>) {
        let index = self.pushed;
        self.pushed += 1;
        self.bands.push(sample);
        let Some(evaluated) = evaluated else {
            return;
        };
        if index >= self.settling {
            // Only the evaluated samples, as the assessment sees them.
            let _ = self.welch.push(sample);
        }
        let time_s = self.first_time_s + index as f64 / self.sample_rate_hz;
        if let Some(running) = evaluated.running_rms {
            if self.mtvv.is_none_or(|(_, best)| running > best) {
                self.mtvv = Some((time_s, running));
            }
        }
        let (low, high, running) = self.span.get_or_insert((
            evaluated.weighted,
            evaluated.weighted,
            evaluated.running_rms,
        ));
        *low = low.min(evaluated.weighted);
        *high = high.max(evaluated.weighted);
        if let Some(value) = evaluated.running_rms {
            *running = Some(running.map_or(value, |previous| previous.max(value)));
        }
        self.span_count += 1;
        if self.span_count == self.stride {
            self.close_span(time_s);
        }
    }

    fn close_span(&mut self, end_time_s: f64) {
        if let Some((low, high, running)) = self.span.take() {
            let span_s = (self.span_count.saturating_sub(1)) as f64 / self.sample_rate_hz;
            self.history.push(HistoryPoint {
                time_s: end_time_s - span_s / 2.0,
                weighted_min: low,
                weighted_max: high,
                running_rms: running,
            });
        }
        self.span_count = 0;
    }

    pub fn finish(mut self) -> AxisFigures {
        let last_time =
            self.first_time_s + self.pushed.saturating_sub(1) as f64 / self.sample_rate_hz;
        self.close_span(last_time);
        let response = |frequency_hz: f64| analog_response(self.weighting, frequency_hz).norm();
        let bands = self
            .bands
            .finish()
            .into_iter()
            .map(|(band, rms): (ThirdOctaveBand, f64)| {
                let factor = response(band.centre_hz);
                BandValue {
                    nominal_hz: band.nominal_hz,
                    lower_hz: band.lower_hz,
                    upper_hz: band.upper_hz,
                    unweighted: rms,
                    weighting_factor: factor,
                    weighted: factor * rms,
                }
            })
            .collect();
        let spectrum = self.welch.finish().ok().map(|psd| {
            let (low, high) = SPECTRUM_SPAN_HZ;
            let kept: Vec<(f64, f64)> = psd
                .frequencies
                .iter()
                .zip(&psd.density)
                .filter(|(frequency, _)| (low..=high).contains(*frequency))
                .map(|(frequency, density)| (*frequency, *density))
                .collect();
            SpectrumData {
                frequency_hz: kept.iter().map(|(frequency, _)| *frequency).collect(),
                unweighted: kept.iter().map(|(_, density)| *density).collect(),
                weighted: kept
                    .iter()
                    .map(|(frequency, density)| density * response(*frequency).powi(2))
                    .collect(),
                resolution_hz: psd.resolution_hz,
                segments: psd.segments,
            }
        });
        AxisFigures {
            axis: self.axis,
            weighting: self.weighting,
            history: self.history,
            mtvv_time_s: self.mtvv.map(|(time, _)| time),
            mtvv: self.mtvv.map_or(0.0, |(_, value)| value),
            bands,
            spectrum,
        }
    }
}

/// Figures with one panel per axis, this high each.
const PANEL_HEIGHT: u32 = 300;
const FIGURE_WIDTH: u32 = 1100;

fn stacked(charts: Vec<Chart>) -> Figure {
    let height = PANEL_HEIGHT * charts.len().max(1) as u32;
    Figure {
        charts,
        width: FIGURE_WIDTH,
        height,
    }
}

/// The weighted acceleration (its envelope) and the running r.m.s., with the MTVV marked.
pub fn time_history_figure(axes: &[AxisFigures]) -> Figure {
    let charts = drawn(axes)
        .into_iter()
        .map(|figures| {
            let mut time = Vec::with_capacity(2 * figures.history.len());
            let mut envelope = Vec::with_capacity(2 * figures.history.len());
            for point in &figures.history {
                time.extend([point.time_s, point.time_s]);
                envelope.extend([point.weighted_min, point.weighted_max]);
            }
            let running: Vec<(f64, f64)> = figures
                .history
                .iter()
                .filter_map(|point| point.running_rms.map(|value| (point.time_s, value)))
                .collect();
            let mut series = vec![Series::new(
                format!("{}-weighted acceleration", figures.weighting),
                time,
                envelope,
            )];
            if !running.is_empty() {
                series.push(Series::new(
                    "running r.m.s. (1 s)",
                    running.iter().map(|(time, _)| *time).collect(),
                    running.iter().map(|(_, value)| *value).collect(),
                ));
            }
            Chart {
                title: format!(
                    "Axis {}: weighted acceleration ({})",
                    figures.axis, figures.weighting
                ),
                x_label: "time (s)".into(),
                y_label: "acceleration (m/s²)".into(),
                series,
                markers: figures
                    .mtvv_time_s
                    .map(|time| {
                        (
                            time,
                            format!("MTVV {:.3} m/s² at {time:.1} s", figures.mtvv),
                        )
                    })
                    .into_iter()
                    .collect(),
                ..Chart::default()
            }
        })
        .collect();
    stacked(charts)
}

/// The one-third-octave bands, unweighted and weighted, side by side in each band.
pub fn band_figure(axes: &[AxisFigures]) -> Figure {
    let charts = drawn(axes)
        .into_iter()
        .map(|figures| {
            // Each band split in two on the log axis, with a gap either side.
            let half = |band: &BandValue, second: bool| {
                let (lower, upper) = (band.lower_hz.ln(), band.upper_hz.ln());
                let gap = 0.08 * (upper - lower);
                let middle = 0.5 * (lower + upper);
                if second {
                    (middle.exp(), (upper - gap).exp())
                } else {
                    ((lower + gap).exp(), middle.exp())
                }
            };
            let unweighted = Series::bars(
                "unweighted",
                figures.bands.iter().map(|band| half(band, false)).collect(),
                figures.bands.iter().map(|band| band.unweighted).collect(),
            );
            let weighted = Series::bars(
                format!("{}-weighted", figures.weighting),
                figures.bands.iter().map(|band| half(band, true)).collect(),
                figures.bands.iter().map(|band| band.weighted).collect(),
            );
            Chart {
                title: format!("Axis {}: one-third-octave bands, r.m.s.", figures.axis),
                x_label: "one-third-octave band, centre frequency (Hz)".into(),
                y_label: "r.m.s. acceleration (m/s²)".into(),
                series: vec![unweighted, weighted],
                log_x: true,
                // Each band's nominal centre frequency under the middle of its pair of bars.
                x_ticks: figures
                    .bands
                    .iter()
                    .map(|band| {
                        (
                            (band.lower_hz * band.upper_hz).sqrt(),
                            band.nominal_hz.to_string(),
                        )
                    })
                    .collect(),
                ..Chart::default()
            }
        })
        .collect();
    stacked(charts)
}

/// The power spectral densities, unweighted and weighted, on log axes from 0.5 to 80 Hz.
/// `None` when no axis has a spectrum. An axis whose record is zero throughout (the paper
/// model's fore-aft seat axis) has nothing to draw on a log axis and is left out.
pub fn spectrum_figure(axes: &[AxisFigures]) -> Option<Figure> {
    let charts: Vec<Chart> = drawn(axes)
        .into_iter()
        .filter_map(|figures| {
            let spectrum = figures.spectrum.as_ref()?;
            if !spectrum.unweighted.iter().any(|&value| value > 0.0) {
                return None;
            }
            Some(Chart {
                title: format!(
                    "Axis {}: power spectral density (Welch, {:.3} Hz resolution, {} averages)",
                    figures.axis, spectrum.resolution_hz, spectrum.segments
                ),
                x_label: "frequency (Hz)".into(),
                y_label: "PSD ((m/s²)²/Hz)".into(),
                series: vec![
                    Series::new(
                        "unweighted",
                        spectrum.frequency_hz.clone(),
                        spectrum.unweighted.clone(),
                    ),
                    Series::new(
                        format!("{}-weighted", figures.weighting),
                        spectrum.frequency_hz.clone(),
                        spectrum.weighted.clone(),
                    ),
                ],
                log_x: true,
                log_y: true,
                ..Chart::default()
            })
        })
        .collect();
    (!charts.is_empty()).then(|| stacked(charts))
}

/// The data of the three figures as CSV text: the time history, the bands, the spectra.
pub fn figure_tables(axes: &[AxisFigures]) -> [(&'static str, String); 3] {
    let mut history =
        String::from("axis,time_s,weighted_min_m_s2,weighted_max_m_s2,running_rms_m_s2\n");
    let mut bands = String::from(
        "axis,nominal_hz,lower_hz,upper_hz,unweighted_rms_m_s2,weighting_factor,weighted_rms_m_s2\n",
    );
    let mut spectra =
        String::from("axis,frequency_hz,unweighted_psd_m2_s4_hz,weighted_psd_m2_s4_hz\n");
    for figures in axes {
        let axis = figures.axis;
        for point in &figures.history {
            history.push_str(&format!(
                "{axis},{},{},{},{}\n",
                point.time_s,
                point.weighted_min,
                point.weighted_max,
                point
                    .running_rms
                    .map_or(String::new(), |value| value.to_string())
            ));
        }
        for band in &figures.bands {
            bands.push_str(&format!(
                "{axis},{},{},{},{},{},{}\n",
                band.nominal_hz,
                band.lower_hz,
                band.upper_hz,
                band.unweighted,
                band.weighting_factor,
                band.weighted
            ));
        }
        if let Some(spectrum) = &figures.spectrum {
            for ((frequency, unweighted), weighted) in spectrum
                .frequency_hz
                .iter()
                .zip(&spectrum.unweighted)
                .zip(&spectrum.weighted)
            {
                spectra.push_str(&format!("{axis},{frequency},{unweighted},{weighted}\n"));
            }
        }
    }
    [
        ("time_history.csv", history),
        ("bands.csv", bands),
        ("spectrum.csv", spectra),
    ]
}
