//! How much of the floor's vibration a seat passes on, from a floor and a seat record taken
//! together (ISO 10326-1):
//!
//! - the seat effective amplitude transmissibility, `SEAT % = 100·a_w,seat / a_w,floor`, the
//!   ratio of the weighted r.m.s. values (ISO 10326-1's `(∫G_ss W² df / ∫G_ff W² df)^½`,
//!   since a_w² is the integral of the weighted PSD);
//! - the transmissibility spectrum, 0.5–80 Hz, as the H1 estimate `|G_fs| / G_ff` from the
//!   cross-spectrum of the two records read together, with the coherence
//!   `|G_fs|² / (G_ff·G_ss)`; and per one-third-octave band the ratio of the band r.m.s.
//!   values.
//!
//! H1 stays unbiased by noise in the seat record (or an input other than the floor), which
//! the ratio of the auto-spectra `(G_ss / G_ff)^½` is not: that ratio is kept beside it, and
//! where the coherence is low both are uncertain and the output says so.

use std::collections::BTreeMap;

use serde::Serialize;

use crate::assess::assessment::{AxisColumn, SourceAssessment};
use crate::plot::{Chart, Figure, Series};
use crate::record::source::RecordSource;
use crate::record::RecordError;
use crate::signal::{CrossSpectrum, CrossSpectrumAccumulator, SignalError};

/// Below this coherence a transmissibility bin is called uncertain.
pub const LOW_COHERENCE: f64 = 0.8;

/// The frequencies shown, Hz (ISO 2631-1's range).
const SPAN_HZ: (f64, f64) = (0.5, 80.0);

/// One axis's transmissibility.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AxisTransmissibility {
    /// 100·a_w,seat / a_w,floor, %.
    pub seat_percent: f64,
    pub frequency_hz: Vec<f64>,
    /// The H1 estimate |G_fs| / G_ff per frequency.
    pub transmissibility: Vec<f64>,
    /// The coherence |G_fs|² / (G_ff·G_ss) per frequency, 0 to 1.
    pub coherence: Vec<f64>,
    /// (G_ss / G_ff)^½ per frequency: equal to H1 where the coherence is 1, above it where
    /// noise or another input moves the seat.
    pub auto_spectrum_ratio: Vec<f64>,
    /// Band nominal mid-frequency and the ratio of the band r.m.s. values.
    pub bands: Vec<(f64, f64)>,
    /// Welch segments averaged.
    pub segments: usize,
    /// Where the coherence is below [`LOW_COHERENCE`], in words; `None` where it is not.
    pub low_coherence: Option<String>,
}

/// Per axis (`x`, `y`, `z`) present in both records.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeatTransmissibility {
    pub axes: BTreeMap<String, AxisTransmissibility>,
    /// What the reader should know (records of different lengths).
    pub notes: Vec<String>,
}

#[derive(Debug, thiserror::Error)]
pub enum TransmissibilityError {
    #[error(
        "the floor record is sampled at {floor} Hz and the seat record at {seat} Hz: they must \
         be taken together, at one rate"
    )]
    RateMismatch { floor: f64, seat: f64 },
    #[error("the floor and the seat records have no axis in common")]
    NoCommonAxis,
    #[error("axis {axis}: the floor's weighted r.m.s. is zero")]
    NoFloorVibration { axis: String },
    #[error("the figures' data are needed for the transmissibility spectrum")]
    NoFigures,
    #[error("reading the records together: {0}")]
    Record(#[from] RecordError),
    #[error("the cross-spectrum: {0}")]
    Signal(#[from] SignalError),
}

/// A record taken for the transmissibility: its assessment (with figures), where it is read
/// from, and its columns.
#[derive(Clone, Copy)]
pub struct TakenRecord<'a> {
    pub assessed: &'a SourceAssessment,
    pub source: &'a RecordSource,
    pub axes: &'a [AxisColumn],
}

/// Rows of the floor record handed over at a time, when the two are read together.
const CHUNK_ROWS: usize = 4096;

/// Why reading the two records together stopped.
enum PairedStop {
    Record(RecordError),
    /// The other record ended (or its reader stopped): not an error.
    Ended,
}

impl From<RecordError> for PairedStop {
    fn from(error: RecordError) -> Self {
        PairedStop::Record(error)
    }
}

/// The cross-spectra of the floor's `floor_columns` (inputs) and the seat's `seat_columns`
/// (outputs), in pairs, the records read together row by row after `skip` rows: the floor
/// in a thread of its own, handed over in chunks, so that memory stays a few chunks and a
/// segment whatever the records' length. Rows beyond the shorter record are left out.
fn cross_spectra(
    seat: &RecordSource,
    seat_columns: &[String],
    floor: &RecordSource,
    floor_columns: &[String],
    sample_rate_hz: f64,
    segment_len: usize,
    skip: usize,
) -> Result<Vec<CrossSpectrum>, TransmissibilityError> {
    let mut accumulators = seat_columns
        .iter()
        .map(|_| CrossSpectrumAccumulator::new(sample_rate_hz, segment_len))
        .collect::<Result<Vec<_>, _>>()?;
    let width = floor_columns.len();
    let (floor_result, seat_result) = std::thread::scope(|scope| {
        let (sender, receiver) = std::sync::mpsc::sync_channel::<Vec<f64>>(4);
        let reader = scope.spawn(move || {
            let mut chunk = Vec::with_capacity(CHUNK_ROWS * width);
            let read = floor.scan(floor_columns, |_, values| {
                chunk.extend_from_slice(values);
                if chunk.len() >= CHUNK_ROWS * width {
                    sender
                        .send(std::mem::replace(
                            &mut chunk,
                            Vec::with_capacity(CHUNK_ROWS * width),
                        ))
                        .map_err(|_| PairedStop::Ended)?;
                }
                Ok::<(), PairedStop>(())
            });
            if !chunk.is_empty() {
                let _ = sender.send(chunk);
            }
            read.map(|_| ())
        });
        let mut chunk: Vec<f64> = Vec::new();
        let mut position = 0;
        let mut row = 0usize;
        let seat_read = seat.scan(seat_columns, |_, values| {
            if position >= chunk.len() {
                chunk = receiver.recv().map_err(|_| PairedStop::Ended)?;
                position = 0;
            }
            let floor_row = &chunk[position..position + width];
            position += width;
            row += 1;
            if row > skip {
                for ((accumulator, seat), floor) in
                    accumulators.iter_mut().zip(values).zip(floor_row)
                {
                    // Finite samples (the scan checked them) never fail a push.
                    let _ = accumulator.push(*floor, *seat);
                }
            }
            Ok::<(), PairedStop>(())
        });
        drop(receiver);
        let floor_result = reader.join().unwrap_or(Ok(()));
        (floor_result, seat_read.map(|_| ()))
    });
    for result in [floor_result, seat_result] {
        if let Err(PairedStop::Record(error)) = result {
            return Err(error.into());
        }
    }
    Ok(accumulators
        .iter()
        .map(CrossSpectrumAccumulator::finish)
        .collect::<Result<Vec<_>, _>>()?)
}

/// Where `coherence` is below [`LOW_COHERENCE`] over `frequency_hz`, in words.
fn low_coherence_text(frequency_hz: &[f64], coherence: &[f64]) -> Option<String> {
    let low: Vec<(f64, f64)> = frequency_hz
        .iter()
        .zip(coherence)
        .filter(|(_, value)| **value < LOW_COHERENCE)
        .map(|(frequency, value)| (*frequency, *value))
        .collect();
    let lowest = low.iter().min_by(|a, b| a.1.total_cmp(&b.1))?;
    Some(format!(
        "coherence below {LOW_COHERENCE} at {} of {} frequencies (from {} to {} Hz), lowest {} \
         at {} Hz: there the seat moves with more than the floor explains (noise, another \
         input) and the transmissibility is uncertain",
        low.len(),
        frequency_hz.len(),
        crate::number_format::significant(low[0].0, 3),
        crate::number_format::significant(low[low.len() - 1].0, 3),
        crate::number_format::significant(lowest.1, 2),
        crate::number_format::significant(lowest.0, 3),
    ))
}

/// The transmissibility of the seat over the floor, both assessed with figures.
pub fn seat_transmissibility(
    seat: TakenRecord,
    floor: TakenRecord,
) -> Result<SeatTransmissibility, TransmissibilityError> {
    let (seat_rate, floor_rate) = (
        seat.assessed.shape.sample_rate_hz,
        floor.assessed.shape.sample_rate_hz,
    );
    if (seat_rate / floor_rate - 1.0).abs() > 1e-6 {
        return Err(TransmissibilityError::RateMismatch {
            floor: floor_rate,
            seat: seat_rate,
        });
    }
    let (Some(seat_figures), Some(floor_figures)) =
        (&seat.assessed.figures, &floor.assessed.figures)
    else {
        return Err(TransmissibilityError::NoFigures);
    };
    // The axes in both records, each with its seat and floor column.
    let mut common = Vec::new();
    for (seat_axis, seat_column) in seat_figures.iter().zip(seat.axes) {
        let Some((floor_axis, floor_column)) = floor_figures
            .iter()
            .zip(floor.axes)
            .find(|(figures, _)| figures.axis == seat_axis.axis)
        else {
            continue;
        };
        common.push((
            seat_axis,
            floor_axis,
            &seat_column.column,
            &floor_column.column,
        ));
    }
    if common.is_empty() {
        return Err(TransmissibilityError::NoCommonAxis);
    }
    let mut notes = Vec::new();
    let (seat_rows, floor_rows) = (seat.assessed.shape.samples, floor.assessed.shape.samples);
    if seat_rows != floor_rows {
        notes.push(format!(
            "the seat record has {seat_rows} rows and the floor record {floor_rows}: the \
             transmissibility spectrum pairs the first {} of each",
            seat_rows.min(floor_rows)
        ));
    }
    // The evaluation's settling time left out, as for SEAT %.
    let first_key = common[0].0.axis.to_string();
    let settling_s = seat.assessed.assessment.axes[&first_key].settling_s;
    let skip = (settling_s * seat_rate).round() as usize;
    let paired = seat_rows.min(floor_rows).saturating_sub(skip);
    let segment_len = crate::assess::figures::segment_length(seat_rate, paired);
    let seat_columns: Vec<String> = common.iter().map(|c| c.2.clone()).collect();
    let floor_columns: Vec<String> = common.iter().map(|c| c.3.clone()).collect();
    let spectra = cross_spectra(
        seat.source,
        &seat_columns,
        floor.source,
        &floor_columns,
        seat_rate,
        segment_len,
        skip,
    )?;
    let mut axes = BTreeMap::new();
    for ((seat_axis, floor_axis, _, _), spectrum) in common.into_iter().zip(spectra) {
        let key = seat_axis.axis.to_string();
        let floor_a_w = floor.assessed.assessment.axes[&key].a_w;
        if floor_a_w == 0.0 {
            return Err(TransmissibilityError::NoFloorVibration { axis: key });
        }
        let seat_percent = 100.0 * seat.assessed.assessment.axes[&key].a_w / floor_a_w;
        let h1 = spectrum.h1_magnitude();
        let coherence = spectrum.coherence();
        let mut values = AxisValues::default();
        for bin in 0..spectrum.frequencies.len() {
            let frequency = spectrum.frequencies[bin];
            if !(SPAN_HZ.0..=SPAN_HZ.1).contains(&frequency) {
                continue;
            }
            let (Some(h1), Some(coherence)) = (h1[bin], coherence[bin]) else {
                continue;
            };
            values.frequency_hz.push(frequency);
            values.transmissibility.push(h1);
            values.coherence.push(coherence);
            values
                .auto_spectrum_ratio
                .push((spectrum.output_density[bin] / spectrum.input_density[bin]).sqrt());
        }
        let bands = seat_axis
            .bands
            .iter()
            .zip(&floor_axis.bands)
            .filter(|(_, floor)| floor.unweighted > 0.0)
            .map(|(seat, floor)| (seat.nominal_hz, seat.unweighted / floor.unweighted))
            .collect();
        let low_coherence = low_coherence_text(&values.frequency_hz, &values.coherence);
        axes.insert(
            key,
            AxisTransmissibility {
                seat_percent,
                frequency_hz: values.frequency_hz,
                transmissibility: values.transmissibility,
                coherence: values.coherence,
                auto_spectrum_ratio: values.auto_spectrum_ratio,
                bands,
                segments: spectrum.segments,
                low_coherence,
            },
        );
    }
    Ok(SeatTransmissibility { axes, notes })
}

/// One axis's spectra over the span shown, as they are collected.
#[derive(Default)]
struct AxisValues {
    frequency_hz: Vec<f64>,
    transmissibility: Vec<f64>,
    coherence: Vec<f64>,
    auto_spectrum_ratio: Vec<f64>,
}

impl SeatTransmissibility {
    pub fn to_text(&self) -> String {
        let mut text = String::from("Seat transmissibility (ISO 10326-1), seat over floor\n");
        for (axis, values) in &self.axes {
            let peak = values
                .frequency_hz
                .iter()
                .zip(&values.transmissibility)
                .max_by(|a, b| a.1.total_cmp(b.1));
            text.push_str(&format!(
                "  axis {axis}: SEAT {:.1} %{}\n",
                values.seat_percent,
                peak.map_or(String::new(), |(frequency, value)| format!(
                    ", highest transmissibility {} at {} Hz (H1, {} segments)",
                    crate::number_format::significant(*value, 3),
                    crate::number_format::significant(*frequency, 3),
                    values.segments
                ))
            ));
            if let Some(warning) = &values.low_coherence {
                text.push_str(&format!("  warning: axis {axis}: {warning}\n"));
            }
        }
        for note in &self.notes {
            text.push_str(&format!("  note: {note}\n"));
        }
        text
    }

    /// The transmissibility spectra and their coherence, two panels per axis, on one log
    /// frequency axis.
    pub fn figure(&self) -> Figure {
        let charts: Vec<Chart> = self
            .axes
            .iter()
            .filter(|(_, values)| !values.frequency_hz.is_empty())
            .flat_map(|(axis, values)| {
                [
                    Chart {
                        title: format!(
                            "Axis {axis}: seat transmissibility (SEAT {:.1} %)",
                            values.seat_percent
                        ),
                        x_label: "frequency (Hz)".into(),
                        y_label: "seat / floor (–)".into(),
                        series: vec![
                            Series::new(
                                "H1 = |G_floor,seat| / G_floor",
                                values.frequency_hz.clone(),
                                values.transmissibility.clone(),
                            ),
                            Series::new(
                                "(G_seat / G_floor)^½",
                                values.frequency_hz.clone(),
                                values.auto_spectrum_ratio.clone(),
                            ),
                            Series::new(
                                "one-third-octave bands",
                                values
                                    .bands
                                    .iter()
                                    .map(|(frequency, _)| *frequency)
                                    .collect(),
                                values.bands.iter().map(|(_, ratio)| *ratio).collect(),
                            ),
                        ],
                        log_x: true,
                        x_range: Some(SPAN_HZ),
                        ..Chart::default()
                    },
                    Chart {
                        title: format!(
                            "Axis {axis}: coherence of floor and seat ({} segments)",
                            values.segments
                        ),
                        x_label: "frequency (Hz)".into(),
                        y_label: "coherence γ² (–)".into(),
                        series: vec![
                            Series::new(
                                "coherence",
                                values.frequency_hz.clone(),
                                values.coherence.clone(),
                            ),
                            Series::reference(
                                format!("{LOW_COHERENCE}: below it, uncertain"),
                                vec![SPAN_HZ.0, SPAN_HZ.1],
                                LOW_COHERENCE,
                            ),
                        ],
                        log_x: true,
                        x_range: Some(SPAN_HZ),
                        ..Chart::default()
                    },
                ]
            })
            .collect();
        let height = 280 * charts.len().max(1) as u32;
        Figure {
            charts,
            width: 1100,
            height,
        }
    }
}
