//! One monitoring session from its source's first byte to its end: bytes into lines (or
//! binary frames), lines into frames, frames into the shift; the state saved every few
//! seconds and at the end; a silent source said after a timeout; an interrupt ending the
//! session as the stream's end does, with the totals.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::RecvTimeoutError;
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};

use super::checkpoint::{self, CheckpointError};
use super::frames::{
    is_samples, BinaryFrames, ColumnChoice, Frame, FrameError, Line, StreamLayout,
};
use super::shift::{
    Event, MonitoredAxis, ShiftError, ShiftMonitor, ShiftSettings, ShiftState, Totals, Warning,
    WarningKind,
};
use super::sources::{self, Chunk, SourceError, SourceSpec};
use crate::iso2631::{Axis, Weighting};
use crate::record::layout::LAYOUT_LINES;
use crate::record::ColumnUnit;

/// How the stream's bytes are read.
#[derive(Debug, Clone, PartialEq)]
pub enum StreamFormat {
    Text(ColumnChoice),
    /// Little-endian f32 frames of `axes` values in `unit`.
    Binary {
        axes: usize,
        unit: Option<String>,
    },
}

/// Everything a session needs.
#[derive(Debug, Clone)]
pub struct SessionOptions {
    pub source: SourceSpec,
    pub format: StreamFormat,
    /// The axes of the columns, in order (empty: z for one, x, y, z for three).
    pub axes: Vec<Axis>,
    /// Their weightings (empty: ISO 2631-1's for a seated person).
    pub weightings: Vec<Weighting>,
    /// The shift's settings but its axes, which the stream's layout gives.
    pub template: ShiftSettings,
    pub state: Option<PathBuf>,
    pub resume: bool,
    pub checkpoint_every: Duration,
    /// A live source silent this long is a warning (and, without time stamps, a gap).
    pub silence: Duration,
}

/// What a state file holds: the shift and where the stream was.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SavedSession {
    pub shift: ShiftState,
    pub layout: Option<StreamLayout>,
    /// The bytes of the source taken (a file's resumed shift starts after them).
    pub consumed: u64,
    pub source: String,
}

/// Why a session could not run.
#[derive(Debug, thiserror::Error)]
pub enum SessionError {
    #[error(transparent)]
    Source(#[from] SourceError),
    #[error("{stream}: {error}")]
    Layout { stream: String, error: FrameError },
    #[error(transparent)]
    Shift(#[from] ShiftError),
    #[error(transparent)]
    Checkpoint(#[from] CheckpointError),
    #[error("{0}")]
    Axes(String),
    #[error("--resume needs --state FILE: the state to carry on")]
    ResumeWithoutState,
    #[error("the stream {stream} failed: {reason}")]
    Failed { stream: String, reason: String },
    #[error("the stream {0} ended before its first sample")]
    NoSamples(String),
    #[error(
        "{stream}: its time stamps are {step_s} s apart ({stamps_hz} Hz), but the rate given is \
         {rate_hz} Hz: give the rate the sensor samples at"
    )]
    RateMismatch {
        stream: String,
        step_s: String,
        stamps_hz: String,
        rate_hz: f64,
    },
}

/// The time-stamped frames held at a stream's start to check their rate against the rate
/// given (a wrong rate would read every sample as a gap or as a step back).
const RATE_CHECK_FRAMES: usize = 101;

/// How far the stamps' rate may be from the rate given, relative: time stamps rounded to a
/// millisecond at 300 Hz are within it over 100 steps.
const RATE_TOLERANCE: f64 = 0.02;

/// Checks the held frames' time stamps against the rate: the mean step over them, or their
/// median step (which a gap among them does not move), must be the rate's period.
fn check_rate(held: &[Frame], rate_hz: f64, stream: &str) -> Result<(), SessionError> {
    let times: Vec<f64> = held.iter().filter_map(|frame| frame.time).collect();
    if times.len() < 11 {
        return Ok(());
    }
    let period = 1.0 / rate_hz;
    let mean = (times[times.len() - 1] - times[0]) / (times.len() - 1) as f64;
    let mut steps: Vec<f64> = times.windows(2).map(|pair| pair[1] - pair[0]).collect();
    steps.sort_by(f64::total_cmp);
    let median = steps[steps.len() / 2];
    let near = |step: f64| ((step - period) / period).abs() <= RATE_TOLERANCE;
    if near(mean) || near(median) || median.is_nan() || median <= 0.0 {
        return Ok(());
    }
    Err(SessionError::RateMismatch {
        stream: stream.to_string(),
        step_s: crate::number_format::significant(median, 4),
        stamps_hz: crate::number_format::significant(1.0 / median, 4),
        rate_hz,
    })
}

/// How a session ended.
pub struct Ending {
    pub totals: Totals,
    pub units: Vec<ColumnUnit>,
    /// The stream ended (`false`: the session was interrupted).
    pub stream_ended: bool,
}

/// The axes and weightings of `columns` columns.
fn monitored_axes(
    options: &SessionOptions,
    names: &[String],
) -> Result<Vec<MonitoredAxis>, SessionError> {
    let count = names.len();
    let axes = match (options.axes.len(), count) {
        (0, 1) => vec![Axis::Z],
        (0, 3) => vec![Axis::X, Axis::Y, Axis::Z],
        (0, count) => {
            return Err(SessionError::Axes(format!(
                "{count} columns: say which axis each is with --axes (for example --axes x,z)"
            )))
        }
        (given, count) if given != count => {
            return Err(SessionError::Axes(format!(
                "{count} columns but {given} axes in --axes"
            )))
        }
        _ => options.axes.clone(),
    };
    for (index, axis) in axes.iter().enumerate() {
        if axes[..index].contains(axis) {
            return Err(SessionError::Axes(format!(
                "axis {axis} is given twice in --axes"
            )));
        }
    }
    if !options.weightings.is_empty() && options.weightings.len() != count {
        return Err(SessionError::Axes(format!(
            "{count} columns but {} weightings in --weightings",
            options.weightings.len()
        )));
    }
    Ok(axes
        .iter()
        .enumerate()
        .map(|(index, &axis)| MonitoredAxis {
            axis,
            weighting: options
                .weightings
                .get(index)
                .copied()
                .unwrap_or_else(|| axis.seated_weighting()),
            source: names[index].clone(),
        })
        .collect())
}

/// How the totals name each column's source, as `assess` names a record's: "column X".
fn column_sources(layout: &StreamLayout) -> Vec<String> {
    layout
        .columns
        .iter()
        .map(|(_, name, _)| format!("column {name}"))
        .collect()
}

/// The reading of a stream's bytes.
enum Reader {
    /// The first line of samples has not come yet: the lines before it (a preamble, the
    /// header, a units row) wait for it.
    AwaitingLayout {
        choice: ColumnChoice,
        opening: Vec<String>,
    },
    Text(StreamLayout),
    Binary(BinaryFrames),
}

/// A running session.
struct Session<'a> {
    options: &'a SessionOptions,
    reader: Reader,
    monitor: Option<ShiftMonitor>,
    /// A saved shift waiting for the layout (a text stream's header) to be checked against.
    saved: Option<SavedSession>,
    /// Bytes of a line not yet ended.
    pending: Vec<u8>,
    consumed: u64,
    units: Vec<ColumnUnit>,
    events: Vec<Event>,
    unreadable_said: bool,
    /// The first time-stamped frames, held until their rate is checked (`None` once it is),
    /// and the stream's offset before the first of them (what a saved state has consumed).
    rate_check: Option<(Vec<Frame>, u64)>,
}

impl Session<'_> {
    fn layout(&self) -> Option<&StreamLayout> {
        match &self.reader {
            Reader::Text(layout) => Some(layout),
            _ => None,
        }
    }

    /// Starts the shift once the axes are known: anew, or carried on from the saved state.
    fn start_shift(&mut self, names: &[String]) -> Result<(), SessionError> {
        let mut settings = self.options.template.clone();
        settings.axes = monitored_axes(self.options, names)?;
        self.monitor = Some(match self.saved.take() {
            Some(saved) => ShiftMonitor::resume(settings, saved.shift)?,
            None => ShiftMonitor::new(settings)?,
        });
        Ok(())
    }

    fn take_line(&mut self, line: &[u8]) -> Result<(), SessionError> {
        let text = crate::record::layout::decode_line(line);
        if let Reader::AwaitingLayout { choice, opening } = &mut self.reader {
            if text.trim().is_empty() {
                return Ok(());
            }
            let samples = is_samples(&text);
            if !samples && opening.len() < LAYOUT_LINES {
                opening.push(text.into_owned());
                return Ok(());
            }
            let layout =
                StreamLayout::from_opening(opening, samples.then_some(text.as_ref()), choice)
                    .map_err(|error| SessionError::Layout {
                        stream: self.options.source.describe(),
                        error,
                    })?;
            let names = column_sources(&layout);
            self.units = layout.units.clone();
            self.reader = Reader::Text(layout);
            self.start_shift(&names)?;
        }
        let Reader::Text(layout) = &self.reader else {
            return Ok(());
        };
        match layout.read(&text) {
            Line::Blank | Line::Header => Ok(()),
            Line::ForeignHeader(line) => {
                if !self.unreadable_said {
                    self.unreadable_said = true;
                    let time = self
                        .monitor
                        .as_ref()
                        .and_then(ShiftMonitor::last_time)
                        .unwrap_or(0.0);
                    self.events.push(Event::Warning(Warning {
                        kind: WarningKind::Unreadable,
                        text: format!(
                            "a line that is not the stream's header nor numbers was passed over: \"{}\"",
                            crate::terminal_text::printable(&line.chars().take(120).collect::<String>())
                        ),
                        stream_time_s: time,
                        axis: None,
                        measure: None,
                        value: None,
                        threshold: None,
                    }));
                }
                Ok(())
            }
            Line::Frame(frame) => self.take_frame(frame),
        }
    }

    fn take_frame(&mut self, frame: Frame) -> Result<(), SessionError> {
        if frame.time.is_some() {
            let consumed = self.consumed;
            if let Some((held, from)) = self.rate_check.as_mut() {
                if held.is_empty() {
                    *from = consumed;
                }
                held.push(frame);
                if held.len() >= RATE_CHECK_FRAMES {
                    self.release_held()?;
                }
                return Ok(());
            }
        }
        self.push(&frame)
    }

    fn push(&mut self, frame: &Frame) -> Result<(), SessionError> {
        if let Some(monitor) = self.monitor.as_mut() {
            monitor.push(frame, &mut self.events)?;
        }
        Ok(())
    }

    /// Checks the held frames' rate and takes them into the shift.
    fn release_held(&mut self) -> Result<(), SessionError> {
        let Some((held, _)) = self.rate_check.take() else {
            return Ok(());
        };
        check_rate(
            &held,
            self.options.template.sample_rate_hz,
            &self.options.source.describe(),
        )?;
        for frame in &held {
            self.push(frame)?;
        }
        Ok(())
    }

    /// Takes a chunk's bytes: whole lines (or frames) are read, the rest waits.
    fn take_bytes(&mut self, bytes: &[u8], ends_line: bool) -> Result<(), SessionError> {
        if let Reader::Binary(frames) = &self.reader {
            let frames = frames.clone();
            let size = frames.frame_bytes();
            self.pending.extend_from_slice(bytes);
            let whole = self.pending.len() / size * size;
            let pending = std::mem::take(&mut self.pending);
            for bytes in pending[..whole].chunks_exact(size) {
                let frame = frames.read(bytes);
                self.push(&frame)?;
            }
            self.consumed += whole as u64;
            self.pending = pending[whole..].to_vec();
            return Ok(());
        }
        let mut start = 0;
        if !self.pending.is_empty() {
            match bytes.iter().position(|&byte| byte == b'\n') {
                Some(end) => {
                    let mut line = std::mem::take(&mut self.pending);
                    line.extend_from_slice(&bytes[..end]);
                    self.take_line(&line)?;
                    self.consumed += line.len() as u64 + 1;
                    start = end + 1;
                }
                None => {
                    self.pending.extend_from_slice(bytes);
                    start = bytes.len();
                }
            }
        }
        while start < bytes.len() {
            match bytes[start..].iter().position(|&byte| byte == b'\n') {
                Some(length) => {
                    self.take_line(&bytes[start..start + length])?;
                    self.consumed += length as u64 + 1;
                    start += length + 1;
                }
                None => {
                    self.pending.extend_from_slice(&bytes[start..]);
                    break;
                }
            }
        }
        if ends_line && !self.pending.is_empty() {
            let line = std::mem::take(&mut self.pending);
            self.take_line(&line)?;
            self.consumed += line.len() as u64;
        }
        Ok(())
    }

    fn save(&self) -> Result<(), SessionError> {
        let (Some(path), Some(monitor)) = (&self.options.state, &self.monitor) else {
            return Ok(());
        };
        // Frames held for the rate check are not in the shift yet: a resumed file reads them
        // again.
        let consumed = match &self.rate_check {
            Some((held, from)) if !held.is_empty() => *from,
            _ => self.consumed,
        };
        checkpoint::save(
            path,
            &SavedSession {
                shift: monitor.state(),
                layout: self.layout().cloned(),
                consumed,
                source: self.options.source.describe(),
            },
        )?;
        Ok(())
    }
}

/// Runs a session until its stream ends or `stop` is set, calling `ready` once the source
/// is open (a UDP address bound) and handing every event to `sink` as it comes.
///
/// # Errors
/// [`SessionError`]: a source that cannot be opened or fails, a layout or a saved state that
/// does not fit, a state that cannot be written.
pub fn run(
    options: &SessionOptions,
    stop: &AtomicBool,
    ready: &mut dyn FnMut(),
    sink: &mut dyn FnMut(&Event),
) -> Result<Ending, SessionError> {
    let saved: Option<SavedSession> = if options.resume {
        let path = options
            .state
            .as_ref()
            .ok_or(SessionError::ResumeWithoutState)?;
        Some(checkpoint::load(path)?)
    } else {
        None
    };
    let start = match (&saved, options.source.is_file()) {
        (Some(saved), true) => saved.consumed,
        _ => 0,
    };
    let mut session = Session {
        options,
        reader: match &options.format {
            StreamFormat::Text(choice) => Reader::AwaitingLayout {
                choice: choice.clone(),
                opening: Vec::new(),
            },
            StreamFormat::Binary { axes, unit } => {
                Reader::Binary(BinaryFrames::new(*axes, unit.as_deref()).map_err(|error| {
                    SessionError::Layout {
                        stream: options.source.describe(),
                        error,
                    }
                })?)
            }
        },
        monitor: None,
        saved: None,
        pending: Vec::new(),
        consumed: start,
        units: Vec::new(),
        events: Vec::new(),
        unreadable_said: false,
        rate_check: Some((Vec::new(), start)),
    };
    // A saved text layout is taken up at once, so that a resumed stream may start without
    // its header; a header that does come must then be the same.
    let saved_layout = saved.as_ref().and_then(|saved| saved.layout.clone());
    session.saved = saved;
    match (&session.reader, saved_layout) {
        (Reader::AwaitingLayout { .. }, Some(layout)) => {
            let names = column_sources(&layout);
            session.units = layout.units.clone();
            session.reader = Reader::Text(layout);
            session.start_shift(&names)?;
        }
        (Reader::Binary(_), _) => {
            let StreamFormat::Binary { axes, unit } = &options.format else {
                unreachable!("a binary reader comes from a binary format")
            };
            let names: Vec<String> = (1..=*axes)
                .map(|channel| format!("channel {channel}"))
                .collect();
            session.units = vec![ColumnUnit::given_or_assumed(unit.as_deref()); *axes];
            session.start_shift(&names)?;
        }
        _ => {}
    }
    let receiver = sources::start(&options.source, start)?;
    ready();
    let mut last_save = Instant::now();
    let mut last_data = Instant::now();
    let mut silent_said = false;
    let mut stream_ended = false;
    let poll = Duration::from_millis(200).min(options.silence);
    loop {
        if stop.load(Ordering::SeqCst) {
            break;
        }
        let chunk = receiver.recv_timeout(poll);
        let mut data_came = false;
        match chunk {
            Ok(Chunk::Data { bytes, ends_line }) => {
                if !bytes.is_empty() {
                    data_came = true;
                    session.take_bytes(&bytes, ends_line)?;
                }
            }
            Ok(Chunk::Notice(text)) => session.events.push(Event::Warning(Warning {
                kind: WarningKind::Silence,
                text,
                stream_time_s: session
                    .monitor
                    .as_ref()
                    .and_then(ShiftMonitor::last_time)
                    .unwrap_or(0.0),
                axis: None,
                measure: None,
                value: None,
                threshold: None,
            })),
            Ok(Chunk::Restarted) => {
                session.pending.clear();
                session.consumed = 0;
            }
            Ok(Chunk::End) | Err(RecvTimeoutError::Disconnected) => {
                if !session.pending.is_empty() {
                    let line = std::mem::take(&mut session.pending);
                    if matches!(session.reader, Reader::Binary(_)) {
                        session.pending = line;
                    } else {
                        session.take_line(&line)?;
                        session.consumed += line.len() as u64;
                    }
                }
                stream_ended = true;
            }
            Ok(Chunk::Failed(reason)) => {
                // The shift so far is kept before the error is said.
                session.save()?;
                return Err(SessionError::Failed {
                    stream: options.source.describe(),
                    reason,
                });
            }
            Err(RecvTimeoutError::Timeout) => {}
        }
        if data_came {
            let silent_for = last_data.elapsed();
            if silent_said {
                silent_said = false;
                let has_times = session.layout().is_some_and(|layout| layout.time.is_some());
                if !has_times {
                    if let Some(monitor) = session.monitor.as_mut() {
                        monitor.add_gap(
                            silent_for.as_secs_f64(),
                            "the sensor was silent and the stream has no time stamps",
                            &mut session.events,
                        );
                    }
                }
            }
            last_data = Instant::now();
        } else if options.source.is_live()
            && !silent_said
            && !stream_ended
            && last_data.elapsed() >= options.silence
        {
            silent_said = true;
            let time = session
                .monitor
                .as_ref()
                .and_then(ShiftMonitor::last_time)
                .unwrap_or(0.0);
            session.events.push(Event::Warning(Warning {
                kind: WarningKind::Silence,
                text: format!(
                    "no samples from {} for {} s: is the sensor connected and sending?",
                    options.source.describe(),
                    options.silence.as_secs_f64()
                ),
                stream_time_s: time,
                axis: None,
                measure: None,
                value: Some(options.silence.as_secs_f64()),
                threshold: None,
            }));
        }
        for event in session.events.drain(..) {
            sink(&event);
        }
        if stream_ended {
            break;
        }
        if last_save.elapsed() >= options.checkpoint_every {
            session.save()?;
            last_save = Instant::now();
        }
    }
    // A stream shorter than the rate check's frames: checked on what came.
    session.release_held()?;
    for event in session.events.drain(..) {
        sink(&event);
    }
    session.save()?;
    let Some(monitor) = session.monitor.as_mut() else {
        return Err(SessionError::NoSamples(options.source.describe()));
    };
    let mut totals = monitor.totals()?;
    let axes = &monitor.settings().axes;
    totals.assessment.units = axes
        .iter()
        .zip(&session.units)
        .map(|(axis, unit)| (axis.axis.to_string(), unit.clone()))
        .collect();
    totals.assessment.warnings = axes
        .iter()
        .zip(&session.units)
        .filter_map(|(axis, unit)| {
            let summary = totals.assessment.axes.get(&axis.axis.to_string())?;
            crate::assess::unit_check::unit_warning(
                axis.axis,
                &axis.source,
                unit,
                summary.mean,
                summary.a_w,
            )
        })
        .collect();
    Ok(Ending {
        totals,
        units: session.units,
        stream_ended,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stamped(times: impl Iterator<Item = f64>) -> Vec<Frame> {
        times
            .map(|time| Frame {
                time: Some(time),
                values: vec![0.0],
            })
            .collect()
    }

    #[test]
    fn the_stamps_rate_is_held_to_the_rate_given_through_rounding_and_a_gap() {
        // 300 Hz stamped to the millisecond: steps of 3 and 4 ms, 3.33 ms on average.
        let rounded = stamped((0..101).map(|k| (k as f64 / 300.0 * 1000.0).round() / 1000.0));
        assert!(check_rate(&rounded, 300.0, "s").is_ok());
        // A gap of a second among the first frames: the median step is still the period.
        let gapped = stamped((0..101).map(|k| k as f64 / 1000.0 + if k > 50 { 1.0 } else { 0.0 }));
        assert!(check_rate(&gapped, 1000.0, "s").is_ok());
        let fast = stamped((0..101).map(|k| k as f64 / 1000.0));
        let error = check_rate(&fast, 500.0, "s").unwrap_err().to_string();
        assert_eq!(
            error,
            "s: its time stamps are 0.001 s apart (1000 Hz), but the rate given is 500 Hz: \
             give the rate the sensor samples at"
        );
        assert!(check_rate(&fast, 1015.0, "s").is_ok(), "within 2 %");
        assert!(check_rate(&fast, 1030.0, "s").is_err());
        // Too few frames to judge: taken as they are.
        assert!(check_rate(&fast[..5], 500.0, "s").is_ok());
    }
}
