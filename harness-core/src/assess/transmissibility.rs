//! How much of the floor's vibration a seat passes on, from a floor and a seat record taken
//! together (ISO 10326-1):
//!
//! - the seat effective amplitude transmissibility, `SEAT % = 100·a_w,seat / a_w,floor`, the
//!   ratio of the weighted r.m.s. values (ISO 10326-1's `(∫G_ss W² df / ∫G_ff W² df)^½`,
//!   since a_w² is the integral of the weighted PSD);
//! - the transmissibility spectrum `|H(f)| = (G_ss(f) / G_ff(f))^½` from the two Welch PSDs,
//!   0.5–80 Hz, and per one-third-octave band the ratio of the band r.m.s. values.
//!
//! The PSD ratio equals |H| where the floor excites the seat alone (no other input, no noise
//! in the seat record); it is the estimate a meter's software gives from two auto-spectra.

use std::collections::BTreeMap;

use serde::Serialize;

use crate::assess::assessment::SourceAssessment;
use crate::plot::{Chart, Figure, Series};

/// One axis's transmissibility.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AxisTransmissibility {
    /// 100·a_w,seat / a_w,floor, %.
    pub seat_percent: f64,
    pub frequency_hz: Vec<f64>,
    /// (G_ss / G_ff)^½ per frequency.
    pub transmissibility: Vec<f64>,
    /// Band nominal mid-frequency and the ratio of the band r.m.s. values.
    pub bands: Vec<(f64, f64)>,
}

/// Per axis (`x`, `y`, `z`) present in both records.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeatTransmissibility {
    pub axes: BTreeMap<String, AxisTransmissibility>,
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
}

/// The transmissibility of the seat over the floor, both assessed with figures.
pub fn seat_transmissibility(
    seat: &SourceAssessment,
    floor: &SourceAssessment,
) -> Result<SeatTransmissibility, TransmissibilityError> {
    let (seat_rate, floor_rate) = (seat.shape.sample_rate_hz, floor.shape.sample_rate_hz);
    if (seat_rate / floor_rate - 1.0).abs() > 1e-6 {
        return Err(TransmissibilityError::RateMismatch {
            floor: floor_rate,
            seat: seat_rate,
        });
    }
    let (Some(seat_figures), Some(floor_figures)) = (&seat.figures, &floor.figures) else {
        return Err(TransmissibilityError::NoFigures);
    };
    let mut axes = BTreeMap::new();
    for seat_axis in seat_figures {
        let Some(floor_axis) = floor_figures
            .iter()
            .find(|figures| figures.axis == seat_axis.axis)
        else {
            continue;
        };
        let key = seat_axis.axis.to_string();
        let floor_a_w = floor.assessment.axes[&key].a_w;
        if floor_a_w == 0.0 {
            return Err(TransmissibilityError::NoFloorVibration { axis: key });
        }
        let seat_percent = 100.0 * seat.assessment.axes[&key].a_w / floor_a_w;
        let (frequency_hz, transmissibility) = match (&seat_axis.spectrum, &floor_axis.spectrum) {
            (Some(seat_psd), Some(floor_psd))
                if seat_psd.frequency_hz == floor_psd.frequency_hz =>
            {
                seat_psd
                    .frequency_hz
                    .iter()
                    .zip(seat_psd.unweighted.iter().zip(&floor_psd.unweighted))
                    .filter(|(_, (_, floor))| **floor > 0.0)
                    .map(|(frequency, (seat, floor))| (*frequency, (seat / floor).sqrt()))
                    .unzip()
            }
            _ => (Vec::new(), Vec::new()),
        };
        let bands = seat_axis
            .bands
            .iter()
            .zip(&floor_axis.bands)
            .filter(|(_, floor)| floor.unweighted > 0.0)
            .map(|(seat, floor)| (seat.nominal_hz, seat.unweighted / floor.unweighted))
            .collect();
        axes.insert(
            key,
            AxisTransmissibility {
                seat_percent,
                frequency_hz,
                transmissibility,
                bands,
            },
        );
    }
    if axes.is_empty() {
        return Err(TransmissibilityError::NoCommonAxis);
    }
    Ok(SeatTransmissibility { axes })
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
                    ", highest transmissibility {} at {} Hz",
                    crate::number_format::significant(*value, 3),
                    crate::number_format::significant(*frequency, 3)
                ))
            ));
        }
        text
    }

    /// The transmissibility spectra, one panel per axis, on a log frequency axis.
    pub fn figure(&self) -> Figure {
        let charts: Vec<Chart> = self
            .axes
            .iter()
            .filter(|(_, values)| !values.frequency_hz.is_empty())
            .map(|(axis, values)| Chart {
                title: format!(
                    "Axis {axis}: seat transmissibility (SEAT {:.1} %)",
                    values.seat_percent
                ),
                x_label: "frequency (Hz)".into(),
                y_label: "seat / floor (–)".into(),
                series: vec![
                    Series::new(
                        "(G_seat / G_floor)^½",
                        values.frequency_hz.clone(),
                        values.transmissibility.clone(),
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
                ..Chart::default()
            })
            .collect();
        let height = 300 * charts.len().max(1) as u32;
        Figure {
            charts,
            width: 1100,
            height,
        }
    }
}
