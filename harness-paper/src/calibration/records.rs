//! A run's records read and made comparable: every record at one sample rate, the floor and
//! the digging unit aligned in time to the seat, and the samples that cannot be trusted
//! (clipped at the sensor's range, drop-outs) marked so that the spectra leave them out.
//!
//! - **Rates.** A record sampled faster than the slowest of its run is low-passed (an
//!   eighth-order Butterworth at 0.4 times the slower rate, forwards and backwards so no
//!   phase is added) and interpolated linearly onto the slower grid.
//! - **Start times.** Records started at different moments are aligned by the peak of their
//!   cross-correlation over the horizontal axis both have (x, else y): the seat's horizontal
//!   axes move with the frame without a suspension between (the model's seat is rigid in x
//!   and y on its frame), so their correlation peaks at the true lag. Where only z is
//!   recorded, z is used, and its peak is late by the suspension's group delay (tens of
//!   milliseconds): the report says so. The lag found is reported.
//! - **Clipping.** With the sensor's range given, a sample at 99.5 % of it or beyond is
//!   clipped; without it, a flat top (three or more equal samples at the column's largest
//!   magnitude) is.
//! - **Drop-outs.** A stretch of at least 10 ms in which every column holds the same value
//!   (a logger's fill while the sensor is silent) is a drop-out.

use harness_core::iso2631::Axis;
use harness_core::record::RecordError;
use harness_core::signal::Butterworth;
use realfft::RealFftPlanner;

use super::campaign::{RecordSpec, RunSpec};
use crate::measurement_points::Point;

/// A record's samples, per axis, on one grid.
#[derive(Debug, Clone)]
pub struct Channels {
    pub point: Point,
    pub sample_rate_hz: f64,
    /// The time of the first sample in the file's own clock, s.
    pub first_time: f64,
    pub axes: Vec<(Axis, Vec<f64>)>,
    /// Samples not to be used (clipped or dropped out), shared by every axis.
    pub bad: Vec<bool>,
    pub clipped_samples: usize,
    pub dropped_samples: usize,
    /// The sensor's noise, m/s² r.m.s. over 0 to half the sample rate it was read at.
    pub noise: f64,
    /// The rate the record was read at, Hz.
    pub original_rate_hz: f64,
}

impl Channels {
    pub fn len(&self) -> usize {
        self.bad.len()
    }

    pub fn is_empty(&self) -> bool {
        self.bad.is_empty()
    }

    pub fn axis(&self, axis: Axis) -> Option<&[f64]> {
        self.axes
            .iter()
            .find(|(each, _)| *each == axis)
            .map(|(_, samples)| samples.as_slice())
    }
}

/// A run's records on one grid, aligned.
#[derive(Debug, Clone)]
pub struct RunRecords {
    pub sample_rate_hz: f64,
    pub records: Vec<Channels>,
    /// What was done to the records, in words (resampling, the lags found, clipping).
    pub notes: Vec<String>,
    /// What the user should check.
    pub warnings: Vec<String>,
    /// How long before the seat's each other record started, s (negative: after).
    pub lags: Vec<(Point, f64)>,
}

impl RunRecords {
    pub fn record(&self, point: Point) -> Option<&Channels> {
        self.records.iter().find(|record| record.point == point)
    }

    pub fn duration_s(&self) -> f64 {
        self.records
            .first()
            .map_or(0.0, |record| record.len() as f64 / self.sample_rate_hz)
    }
}

/// Reads a record into memory (a 60 s tri-axial record at 1 kHz is 1.4 MB).
pub fn read_record(spec: &RecordSpec) -> Result<Channels, RecordError> {
    let mut values: Vec<Vec<f64>> = vec![Vec::new(); spec.columns.len()];
    let shape = spec.source.scan(&spec.columns, |_, row| {
        for (column, value) in values.iter_mut().zip(row) {
            column.push(*value);
        }
        Ok::<(), RecordError>(())
    })?;
    let samples = shape.samples;
    let mut bad = vec![false; samples];
    let clipped = mark_clipped(&values, spec.range, &mut bad);
    let dropped = mark_dropouts(&values, shape.sample_rate_hz, &mut bad);
    Ok(Channels {
        point: spec.point,
        sample_rate_hz: shape.sample_rate_hz,
        first_time: shape.first_time,
        axes: spec.axes.iter().copied().zip(values).collect(),
        bad,
        clipped_samples: clipped,
        dropped_samples: dropped,
        noise: spec.noise.unwrap_or(0.0),
        original_rate_hz: shape.sample_rate_hz,
    })
}

/// Marks the clipped samples; returns how many there are.
fn mark_clipped(values: &[Vec<f64>], range: Option<f64>, bad: &mut [bool]) -> usize {
    let mut count = 0;
    for column in values {
        match range {
            Some(range) => {
                for (flag, value) in bad.iter_mut().zip(column) {
                    if value.abs() >= 0.995 * range {
                        count += usize::from(!*flag);
                        *flag = true;
                    }
                }
            }
            None => {
                let largest = column
                    .iter()
                    .fold(0.0f64, |most, value| most.max(value.abs()));
                if largest == 0.0 {
                    continue;
                }
                let mut start = 0;
                while start < column.len() {
                    let mut end = start;
                    while end < column.len() && column[end] == column[start] {
                        end += 1;
                    }
                    if column[start].abs() == largest && end - start >= 3 {
                        for flag in &mut bad[start..end] {
                            count += usize::from(!*flag);
                            *flag = true;
                        }
                    }
                    start = end;
                }
            }
        }
    }
    count
}

/// Marks the drop-outs (at least 10 ms with every column unchanged); returns how many
/// samples they hold.
fn mark_dropouts(values: &[Vec<f64>], sample_rate_hz: f64, bad: &mut [bool]) -> usize {
    let shortest = ((0.01 * sample_rate_hz).ceil() as usize).max(4);
    let length = bad.len();
    let unchanged = |index: usize| {
        values
            .iter()
            .all(|column| column[index] == column[index - 1])
    };
    let mut count = 0;
    let mut start = 0;
    for index in 1..=length {
        if index < length && unchanged(index) {
            continue;
        }
        if index - start >= shortest {
            for flag in &mut bad[start..index] {
                count += usize::from(!*flag);
                *flag = true;
            }
        }
        start = index;
    }
    count
}

/// `channels` resampled to `rate` (Hz, below its own): low-passed, then interpolated.
fn resample(channels: &Channels, rate: f64) -> Result<Channels, String> {
    let filter = Butterworth::low_pass(8, 0.4 * rate, channels.sample_rate_hz)
        .map_err(|error| error.to_string())?;
    let ratio = channels.sample_rate_hz / rate;
    let count = ((channels.len() - 1) as f64 / ratio).floor() as usize + 1;
    let position = |index: usize| index as f64 * ratio;
    let mut axes = Vec::new();
    for (axis, samples) in &channels.axes {
        let smooth = filter
            .filtfilt(samples)
            .map_err(|error| error.to_string())?;
        let resampled = (0..count)
            .map(|index| {
                let at = position(index);
                let below = (at.floor() as usize).min(smooth.len() - 1);
                let above = (below + 1).min(smooth.len() - 1);
                let fraction = at - below as f64;
                smooth[below] * (1.0 - fraction) + smooth[above] * fraction
            })
            .collect();
        axes.push((*axis, resampled));
    }
    let bad = (0..count)
        .map(|index| {
            let at = position(index);
            let from = (at - ratio).floor().max(0.0) as usize;
            let to = ((at + ratio).ceil() as usize).min(channels.len() - 1);
            channels.bad[from..=to].iter().any(|flag| *flag)
        })
        .collect();
    Ok(Channels {
        sample_rate_hz: rate,
        axes,
        bad,
        ..channels.clone()
    })
}

/// The lag (samples) by which `other` trails `reference`: the peak of their
/// cross-correlation within ±`most` samples, by FFT.
fn lag_by_correlation(reference: &[f64], other: &[f64], most: usize) -> isize {
    let length = (reference.len() + other.len()).next_power_of_two();
    let mut planner = RealFftPlanner::<f64>::new();
    let forward = planner.plan_fft_forward(length);
    let inverse = planner.plan_fft_inverse(length);
    let centred = |samples: &[f64]| {
        let mean = samples.iter().sum::<f64>() / samples.len() as f64;
        let mut padded = vec![0.0; length];
        for (slot, value) in padded.iter_mut().zip(samples) {
            *slot = value - mean;
        }
        padded
    };
    let (mut a, mut b) = (centred(reference), centred(other));
    let mut spectrum_a = forward.make_output_vec();
    let mut spectrum_b = forward.make_output_vec();
    // Lengths are consistent by construction.
    let _ = forward.process(&mut a, &mut spectrum_a);
    let _ = forward.process(&mut b, &mut spectrum_b);
    let mut product: Vec<_> = spectrum_a
        .iter()
        .zip(&spectrum_b)
        .map(|(x, y)| x.conj() * y)
        .collect();
    let mut correlation = inverse.make_output_vec();
    let _ = inverse.process(&mut product, &mut correlation);
    // correlation[k] = Σ a[n]·b[n + k]: b trails a by k where it peaks.
    let mut best = (0isize, f64::NEG_INFINITY);
    for lag in -(most as isize)..=(most as isize) {
        let index = lag.rem_euclid(length as isize) as usize;
        if correlation[index] > best.1 {
            best = (lag, correlation[index]);
        }
    }
    best.0
}

/// `channels` from sample `start` on, `length` samples.
fn window(channels: &Channels, start: usize, length: usize) -> Channels {
    Channels {
        axes: channels
            .axes
            .iter()
            .map(|(axis, samples)| (*axis, samples[start..start + length].to_vec()))
            .collect(),
        bad: channels.bad[start..start + length].to_vec(),
        ..channels.clone()
    }
}

/// Reads and conditions the records of `run`.
pub fn run_records(run: &RunSpec) -> Result<RunRecords, String> {
    let mut records = Vec::new();
    for spec in &run.records {
        let channels = read_record(spec).map_err(|error| error.to_string())?;
        if channels.len() < 2 {
            return Err(format!("the {} record holds no samples", spec.point.name()));
        }
        records.push(channels);
    }
    let mut notes = Vec::new();
    let mut warnings = Vec::new();
    let rate = records
        .iter()
        .map(|record| record.sample_rate_hz)
        .fold(f64::INFINITY, f64::min);
    for record in &mut records {
        if (record.sample_rate_hz / rate - 1.0).abs() > 1e-6 {
            notes.push(format!(
                "the {} record was resampled from {} Hz to {} Hz",
                record.point.name(),
                harness_core::number_format::significant(record.sample_rate_hz, 6),
                harness_core::number_format::significant(rate, 6)
            ));
            *record = resample(record, rate)?;
        }
    }
    for record in &records {
        let total = record.len() as f64;
        if record.clipped_samples > 0 {
            warnings.push(format!(
                "{} samples of the {} record ({:.2} %) are at the sensor's range (clipped): they are left out",
                record.clipped_samples,
                record.point.name(),
                100.0 * record.clipped_samples as f64 / total
            ));
        }
        if record.dropped_samples > 0 {
            warnings.push(format!(
                "the {} record has drop-outs ({} samples, {:.3} s, with every column unchanged): they are left out",
                record.point.name(),
                record.dropped_samples,
                record.dropped_samples as f64 / rate
            ));
        }
    }
    // Align every other record to the seat's.
    let seat_index = records
        .iter()
        .position(|record| record.point == Point::Seat)
        .ok_or("the run has no seat record")?;
    let mut offsets = vec![0isize; records.len()];
    let mut lags = Vec::new();
    for index in 0..records.len() {
        if index == seat_index {
            continue;
        }
        let (seat, other) = (&records[seat_index], &records[index]);
        let axis = [Axis::X, Axis::Y, Axis::Z]
            .into_iter()
            .find(|axis| seat.axis(*axis).is_some() && other.axis(*axis).is_some())
            .ok_or_else(|| {
                format!(
                    "the seat and the {} record have no axis in common",
                    other.point.name()
                )
            })?;
        let most = seat.len().min(other.len()) / 2;
        let lag = lag_by_correlation(
            seat.axis(axis).unwrap_or_default(),
            other.axis(axis).unwrap_or_default(),
            most,
        );
        offsets[index] = lag;
        let seconds = lag as f64 / rate;
        lags.push((other.point, seconds));
        let clock = other.first_time - seat.first_time;
        if lag == 0 && clock.abs() < 0.5 / rate {
            notes.push(format!(
                "the {} record starts with the seat's (the cross-correlation of their {axis} axes peaks at no lag)",
                other.point.name()
            ));
            continue;
        }
        let when = |lead: f64| {
            let size = harness_core::number_format::significant(lead.abs(), 4);
            if lead >= 0.0 {
                format!("{size} s before")
            } else {
                format!("{size} s after")
            }
        };
        notes.push(format!(
            "the {} record was aligned to the seat's by the cross-correlation of their {axis} axes: it started {} the seat's (its time stamps say {}){}",
            other.point.name(),
            when(seconds),
            when(-clock),
            if axis == Axis::Z {
                "; z's correlation peaks late by the suspension's delay"
            } else {
                ""
            }
        ));
    }
    // The span every record covers: sample n of the seat is sample n + lag of another.
    let start = offsets
        .iter()
        .map(|offset| (-offset).max(0))
        .max()
        .unwrap_or(0) as usize;
    let mut end = usize::MAX;
    for (record, offset) in records.iter().zip(&offsets) {
        let last = record.len() as isize - offset;
        end = end.min(last.max(0) as usize);
    }
    if end <= start {
        return Err("the records do not overlap in time once aligned".into());
    }
    let length = end - start;
    let records = records
        .iter()
        .zip(&offsets)
        .map(|(record, offset)| window(record, (start as isize + offset) as usize, length))
        .collect();
    Ok(RunRecords {
        sample_rate_hz: rate,
        records,
        notes,
        warnings,
        lags,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_correlation_finds_a_known_lag() {
        let signal: Vec<f64> = (0..5000)
            .map(|n| ((n * 7919) % 1013) as f64 / 1013.0 - 0.5)
            .collect();
        let delayed: Vec<f64> = (0..4800).map(|n| signal[n + 137]).collect();
        // `delayed` starts 137 samples into `signal`: sample n of `signal` is its n − 137.
        assert_eq!(lag_by_correlation(&signal, &delayed, 1000), -137);
        assert_eq!(lag_by_correlation(&delayed, &signal, 1000), 137);
    }

    #[test]
    fn flat_tops_and_silent_stretches_are_marked() {
        let mut column: Vec<f64> = (0..1000).map(|n| (n as f64 * 0.3).sin()).collect();
        for value in &mut column[100..104] {
            *value = 1.5;
        }
        for value in &mut column[500..530] {
            *value = 0.0;
        }
        let values = vec![column.clone(), column];
        let mut bad = vec![false; 1000];
        assert_eq!(mark_clipped(&values, None, &mut bad), 4);
        assert_eq!(mark_dropouts(&values, 1000.0, &mut bad), 30);
        assert!(bad[100] && bad[103] && !bad[104] && bad[529] && !bad[530]);
        let mut bad = vec![false; 1000];
        assert_eq!(mark_clipped(&values, Some(1.2), &mut bad), 4);
    }
}
