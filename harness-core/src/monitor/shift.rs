//! A shift watched frame by frame: each axis weighted and evaluated by the accumulator
//! `assess` uses ([`AxisAccumulator`]), an update every second of samples, warnings when a
//! dose crosses a value or the stream misbehaves (a gap, samples at the sensor's range, a
//! value no seat sees), and the shift's totals as `assess` gives them.
//!
//! The sensor is zeroed as a live meter zeroes it: the mean of the first second (or of
//! [`EvaluationOptions::mean_of_first_s`]) is taken off every sample, since the record's
//! mean is not known until the shift ends. `assess --mean-of-first 1` removes the same mean,
//! so both give the same numbers for the same samples.
//!
//! Everything the monitor has gathered is in its [`ShiftState`], so that a shift carried on
//! after a restart ends with the same totals, bit for bit, as one that never stopped.

use std::collections::{BTreeMap, VecDeque};

use serde::{Deserialize, Serialize};

use super::alerts::{Alarms, Crossing, Measure};
use super::dose::{AxisDose, Thresholds};
use super::frames::Frame;
use crate::assess::assessment::{combine, Assessment};
use crate::iso2631::{
    AccumulatorState, Axis, AxisAccumulator, EvaluationOptions, Iso2631Error, Weighting,
};

/// One axis watched.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MonitoredAxis {
    pub axis: Axis,
    pub weighting: Weighting,
    /// Where its samples come from (the stream's column), for the totals.
    pub source: String,
}

/// How a shift is watched.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShiftSettings {
    pub sample_rate_hz: f64,
    pub axes: Vec<MonitoredAxis>,
    pub options: EvaluationOptions,
    /// The shift's length, h: the daily exposure of the totals and the projections' end.
    pub shift_hours: f64,
    /// The span of the present level, s.
    pub recent_s: f64,
    pub thresholds: Thresholds,
    /// The sensor's range, m/s²: a sample at 99.5 % of it or more is at the range
    /// (saturated).
    pub range: Option<f64>,
    /// A sample larger than this, m/s², is no seat's: the frame is left out.
    pub implausible: f64,
}

/// The share of the range at which a sample counts as saturated.
pub const SATURATION_FRACTION: f64 = 0.995;

/// The default bound of a plausible sample, m/s² (about 50 g: no seat sees it; a broken
/// cable or a wrong unit does).
pub const IMPLAUSIBLE_M_S2: f64 = 500.0;

/// Why a shift cannot be watched or carried on.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ShiftError {
    #[error(transparent)]
    Evaluation(#[from] Iso2631Error),
    #[error("the saved shift was watched with other settings: {0}")]
    OtherSettings(String),
    #[error("a frame has {given} values for {expected} axes")]
    FrameWidth { given: usize, expected: usize },
}

/// The figures of one axis at an update.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AxisUpdate {
    /// The weighted running r.m.s. of the last integration time (1 s), m/s².
    pub running_rms: Option<f64>,
    /// The highest running r.m.s. so far, m/s².
    pub mtvv: f64,
    /// The energy-equivalent weighted r.m.s. so far, m/s².
    pub a_w: f64,
    /// The present level (over the last `recent_s`), m/s².
    pub present_a_w: f64,
    /// The partial A(8) reached so far and at the shift's end at the present level, m/s².
    pub a8: f64,
    pub a8_projected: f64,
    /// The axis's exposure VDV so far and at the shift's end, m/s^1.75.
    pub vdv: f64,
    pub vdv_projected: f64,
    /// Hours from now at the present level to each value (0: reached; `None`: never).
    pub hours_to_a8_action: Option<f64>,
    pub hours_to_a8_limit: Option<f64>,
    pub hours_to_vdv_action: Option<f64>,
    pub hours_to_vdv_limit: Option<f64>,
    /// Samples at the sensor's range so far.
    pub saturated: u64,
}

/// What the monitor says every second of samples.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Update {
    pub sequence: u64,
    /// The stream's time of the last sample (its time stamp, else the time the samples and
    /// gaps cover), s.
    pub stream_time_s: f64,
    /// The shift so far, gaps included, h; and the time the samples cover, h.
    pub elapsed_h: f64,
    pub measured_h: f64,
    pub shift_hours: f64,
    /// The time missing from the stream so far, s.
    pub gap_s: f64,
    pub axes: BTreeMap<String, AxisUpdate>,
    /// The highest over the axes (as the Directive takes them), with the axis that sets it.
    pub a8: f64,
    pub a8_projected: f64,
    pub a8_axis: Axis,
    pub vdv: f64,
    pub vdv_projected: f64,
    pub vdv_axis: Axis,
    /// The soonest over the axes.
    pub hours_to_a8_action: Option<f64>,
    pub hours_to_a8_limit: Option<f64>,
    pub hours_to_vdv_action: Option<f64>,
    pub hours_to_vdv_limit: Option<f64>,
    /// The worst stage the shift has reached or is heading for, and one sentence for the cab
    /// that says it.
    pub status_level: StatusLevel,
    pub status: String,
    /// The values the doses are held against.
    pub thresholds: Thresholds,
}

/// What kind of thing a warning is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WarningKind {
    /// The projection to the shift's end crossed a value.
    Projected,
    /// The dose so far passed a value.
    Reached,
    /// Time is missing from the stream.
    Gap,
    /// Samples at the sensor's range.
    Saturation,
    /// A value no seat sees, or a field that is not a number: the frame was left out.
    Implausible,
    /// Time stamps that went back or repeated: the frames were passed over.
    TimeBack,
    /// The sensor stopped sending.
    Silence,
    /// A line the stream's layout cannot read (another header).
    Unreadable,
}

/// A warning, as printed and sent to `--on-warning`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Warning {
    pub kind: WarningKind,
    pub text: String,
    pub stream_time_s: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub axis: Option<Axis>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub measure: Option<Measure>,
    /// The figure the warning is about, in its measure's unit.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub value: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub threshold: Option<f64>,
}

/// What the monitor has to say.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "event", rename_all = "snake_case")]
pub enum Event {
    Update(Update),
    Warning(Warning),
}

/// The shift's totals: the assessment `assess` gives the same samples for the shift's
/// hours, and what the stream was.
#[derive(Debug, Clone, Serialize)]
pub struct Totals {
    #[serde(flatten)]
    pub assessment: Assessment,
    pub shift: ShiftSummary,
}

/// What the stream of a shift was, beside its assessment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShiftSummary {
    pub elapsed_h: f64,
    pub measured_h: f64,
    pub gaps: u64,
    pub gap_s: f64,
    /// Frames left out: a value not a number or beyond the plausible.
    pub implausible_frames: u64,
    /// Frames passed over whose time stamps went back or repeated.
    pub passed_over_frames: u64,
    /// Per axis, samples at the sensor's range.
    pub saturated: BTreeMap<String, u64>,
    /// The A(8) and exposure VDV the shift reached in its elapsed time (the assessment's are
    /// for `shift_hours`), m/s² and m/s^1.75.
    pub a8_reached: f64,
    pub vdv_reached: f64,
}

/// Where the axes' evaluation is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
enum Phase {
    /// The first frames, held until the sensor's zero (their mean) is known.
    Zeroing {
        frames: Vec<Vec<f64>>,
    },
    Running {
        accumulators: Vec<AccumulatorState>,
    },
}

/// One second's sums of the weighted samples' squares and fourth powers, per axis.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
struct Block {
    squares: Vec<f64>,
    fourth_powers: Vec<f64>,
    samples: usize,
}

/// Everything a [`ShiftMonitor`] has gathered, to carry the shift on after a restart.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShiftState {
    settings: ShiftSettings,
    phase: Phase,
    measured_samples: u64,
    gaps: u64,
    gap_s: f64,
    implausible_frames: u64,
    passed_over_frames: u64,
    saturated: Vec<u64>,
    last_time: Option<f64>,
    block: Block,
    recent: VecDeque<Block>,
    sequence: u64,
    alarms: Alarms,
    /// Whether the last second had samples at the range (a new episode warns).
    saturating: bool,
    implausible_episode: bool,
    passing_over: bool,
}

/// A shift being watched.
pub struct ShiftMonitor {
    state: ShiftState,
    /// The accumulators, once running (their state is in `state.phase` only when saved).
    accumulators: Vec<AxisAccumulator>,
    /// The last running r.m.s. per axis.
    running: Vec<Option<f64>>,
    /// Saturated samples in the current second.
    saturated_now: u64,
    implausible_now: u64,
}

impl ShiftMonitor {
    /// A shift from its start.
    ///
    /// # Errors
    /// [`ShiftError::Evaluation`] for a rate or options no accumulator takes.
    pub fn new(settings: ShiftSettings) -> Result<ShiftMonitor, ShiftError> {
        // Checks the rate and options at once, not a second into the stream.
        for axis in &settings.axes {
            AxisAccumulator::new(
                axis.weighting,
                settings.sample_rate_hz,
                &settings.options,
                0.0,
            )?;
        }
        let width = settings.axes.len();
        let block = Block {
            squares: vec![0.0; width],
            fourth_powers: vec![0.0; width],
            samples: 0,
        };
        let alarms = Alarms::new(&settings.thresholds);
        Ok(ShiftMonitor {
            state: ShiftState {
                settings,
                phase: Phase::Zeroing { frames: Vec::new() },
                measured_samples: 0,
                gaps: 0,
                gap_s: 0.0,
                implausible_frames: 0,
                passed_over_frames: 0,
                saturated: vec![0; width],
                last_time: None,
                block,
                recent: VecDeque::new(),
                sequence: 0,
                alarms,
                saturating: false,
                implausible_episode: false,
                passing_over: false,
            },
            accumulators: Vec::new(),
            running: vec![None; width],
            saturated_now: 0,
            implausible_now: 0,
        })
    }

    /// A shift carried on from `state` with `settings`, which must be those it was saved
    /// with.
    ///
    /// # Errors
    /// [`ShiftError::OtherSettings`] naming what differs, or a state the accumulators refuse.
    pub fn resume(settings: ShiftSettings, state: ShiftState) -> Result<ShiftMonitor, ShiftError> {
        if state.settings != settings {
            return Err(ShiftError::OtherSettings(difference(
                &state.settings,
                &settings,
            )));
        }
        let width = settings.axes.len();
        if state.saturated.len() != width
            || state.block.squares.len() != width
            || state
                .recent
                .iter()
                .any(|block| block.squares.len() != width)
        {
            return Err(ShiftError::OtherSettings(
                "its axes do not match its sums".into(),
            ));
        }
        let mut monitor = ShiftMonitor::new(settings)?;
        if let Phase::Running { accumulators } = &state.phase {
            if accumulators.len() != width {
                return Err(ShiftError::OtherSettings(
                    "it holds another number of axes".into(),
                ));
            }
            monitor.accumulators = monitor
                .state
                .settings
                .axes
                .iter()
                .zip(accumulators)
                .map(|(axis, saved)| {
                    AxisAccumulator::resume(
                        axis.weighting,
                        monitor.state.settings.sample_rate_hz,
                        &monitor.state.settings.options,
                        saved,
                    )
                })
                .collect::<Result<_, _>>()?;
        }
        monitor.state = state;
        // The accumulators hold the evaluation from here on.
        if matches!(monitor.state.phase, Phase::Running { .. }) {
            monitor.state.phase = Phase::Running {
                accumulators: Vec::new(),
            };
        }
        Ok(monitor)
    }

    /// Everything gathered so far.
    pub fn state(&self) -> ShiftState {
        let mut state = self.state.clone();
        if let Phase::Running { accumulators } = &mut state.phase {
            *accumulators = self
                .accumulators
                .iter()
                .map(AxisAccumulator::state)
                .collect();
        }
        state
    }

    pub fn settings(&self) -> &ShiftSettings {
        &self.state.settings
    }

    /// The time stamp of the last frame taken, s.
    pub fn last_time(&self) -> Option<f64> {
        self.state.last_time
    }

    fn period(&self) -> f64 {
        1.0 / self.state.settings.sample_rate_hz
    }

    /// The shift's time so far, gaps included, s.
    pub fn elapsed_s(&self) -> f64 {
        self.state.measured_samples as f64 * self.period() + self.state.gap_s
    }

    fn stream_time_s(&self) -> f64 {
        self.state.last_time.unwrap_or_else(|| self.elapsed_s())
    }

    /// Time missing from the stream (found by the caller: a sensor silent for `seconds` on
    /// a stream without time stamps), said as a gap.
    pub fn add_gap(&mut self, seconds: f64, cause: &str, events: &mut Vec<Event>) {
        if !(seconds.is_finite() && seconds > 0.0) {
            return;
        }
        self.state.gaps += 1;
        self.state.gap_s += seconds;
        events.push(Event::Warning(Warning {
            kind: WarningKind::Gap,
            text: format!(
                "{} missing from the stream ({cause}): it counts at the level measured so far",
                duration_text(seconds)
            ),
            stream_time_s: self.stream_time_s(),
            axis: None,
            measure: None,
            value: Some(seconds),
            threshold: None,
        }));
    }

    /// Takes one frame; what it leads to (an update each second of samples, warnings) goes
    /// into `events`.
    ///
    /// # Errors
    /// [`ShiftError::FrameWidth`] for a frame of another width; an accumulator's error.
    pub fn push(&mut self, frame: &Frame, events: &mut Vec<Event>) -> Result<(), ShiftError> {
        let width = self.state.settings.axes.len();
        if frame.values.len() != width {
            return Err(ShiftError::FrameWidth {
                given: frame.values.len(),
                expected: width,
            });
        }
        if let Some(time) = frame.time {
            if !self.take_time(time, events) {
                return Ok(());
            }
        }
        let settings = &self.state.settings;
        if frame
            .values
            .iter()
            .any(|value| !(value.is_finite() && value.abs() <= settings.implausible))
        {
            self.state.implausible_frames += 1;
            self.implausible_now += 1;
            // The frame's time is missing from the evaluation: a gap of one sample.
            self.state.gap_s += self.period();
            if !self.state.implausible_episode {
                self.state.implausible_episode = true;
                let shown: Vec<String> = frame.values.iter().map(|v| format!("{v}")).collect();
                events.push(self.warning(
                    WarningKind::Implausible,
                    format!(
                        "a frame ({} m/s²) holds a value that is not a number or is beyond \
                         {} m/s²: such frames are left out",
                        shown.join(", "),
                        settings.implausible
                    ),
                ));
            }
            return Ok(());
        }
        if let Some(range) = settings.range {
            for (index, value) in frame.values.iter().enumerate() {
                if value.abs() >= SATURATION_FRACTION * range {
                    self.state.saturated[index] += 1;
                    self.saturated_now += 1;
                }
            }
        }
        self.state.measured_samples += 1;
        match &mut self.state.phase {
            Phase::Zeroing { frames } => {
                frames.push(frame.values.clone());
                let needed = self
                    .state
                    .settings
                    .options
                    .mean_samples(self.state.settings.sample_rate_hz)
                    .unwrap_or(1);
                if frames.len() >= needed || !self.state.settings.options.remove_mean {
                    self.start_running(events)?;
                }
            }
            Phase::Running { .. } => self.evaluate(&frame.values, events)?,
        }
        Ok(())
    }

    /// Checks a frame's time stamp against the last: `false` when the frame is to be passed
    /// over (its time went back or repeated); a gap is said and counted.
    fn take_time(&mut self, time: f64, events: &mut Vec<Event>) -> bool {
        let period = self.period();
        let Some(last) = self.state.last_time else {
            self.state.last_time = Some(time);
            return true;
        };
        let step = time - last;
        if step.is_nan() || step <= 0.5 * period {
            self.state.passed_over_frames += 1;
            if !self.state.passing_over {
                self.state.passing_over = true;
                events.push(self.warning(
                    WarningKind::TimeBack,
                    format!(
                        "the time stamps {} from {last} s to {time} s: frames up to {last} s \
                         are taken once, the others passed over (a stream replayed after a \
                         restart is carried on where it stopped)",
                        if step > 0.0 {
                            "went forward by less than half a sample"
                        } else {
                            "went back"
                        }
                    ),
                ));
            }
            return false;
        }
        self.state.passing_over = false;
        self.state.last_time = Some(time);
        if step > 1.5 * period {
            let missing = step - period;
            self.add_gap(
                missing,
                &format!("the time stamps jump from {last} s to {time} s"),
                events,
            );
        }
        true
    }

    fn start_running(&mut self, events: &mut Vec<Event>) -> Result<(), ShiftError> {
        let Phase::Zeroing { frames } = std::mem::replace(
            &mut self.state.phase,
            Phase::Running {
                accumulators: Vec::new(),
            },
        ) else {
            return Ok(());
        };
        let settings = &self.state.settings;
        self.accumulators = settings
            .axes
            .iter()
            .enumerate()
            .map(|(index, axis)| {
                let column: Vec<f64> = frames.iter().map(|frame| frame[index]).collect();
                let offset = settings.options.offset_of(&column, settings.sample_rate_hz);
                AxisAccumulator::new(
                    axis.weighting,
                    settings.sample_rate_hz,
                    &settings.options,
                    offset,
                )
            })
            .collect::<Result<_, _>>()?;
        for frame in &frames {
            self.evaluate(frame, events)?;
        }
        Ok(())
    }

    fn evaluate(&mut self, values: &[f64], events: &mut Vec<Event>) -> Result<(), ShiftError> {
        for (index, (accumulator, value)) in self.accumulators.iter_mut().zip(values).enumerate() {
            accumulator.push(*value)?;
            if let Some(latest) = accumulator.latest() {
                let square = latest.weighted * latest.weighted;
                self.state.block.squares[index] += square;
                self.state.block.fourth_powers[index] += square * square;
                if latest.running_rms.is_some() {
                    self.running[index] = latest.running_rms;
                }
            }
        }
        self.state.block.samples += 1;
        let per_update = (self.state.settings.sample_rate_hz.round() as usize).max(1);
        if self.state.block.samples >= per_update {
            self.close_second(events);
        }
        Ok(())
    }

    /// Ends one second of samples: the present level moves on, an update is made, and the
    /// values are checked.
    fn close_second(&mut self, events: &mut Vec<Event>) {
        let width = self.state.settings.axes.len();
        let fresh = Block {
            squares: vec![0.0; width],
            fourth_powers: vec![0.0; width],
            samples: 0,
        };
        let block = std::mem::replace(&mut self.state.block, fresh);
        self.state.recent.push_back(block);
        let seconds = (self.state.settings.recent_s.round() as usize).max(1);
        while self.state.recent.len() > seconds {
            self.state.recent.pop_front();
        }
        let Some(update) = self.update() else {
            return;
        };
        if self.saturated_now > 0 && !self.state.saturating {
            let range = self.state.settings.range.unwrap_or(f64::INFINITY);
            events.push(self.warning(
                WarningKind::Saturation,
                format!(
                    "{} samples in the last second at the sensor's range (±{range} m/s²): the \
                     figures while it lasts are too low",
                    self.saturated_now
                ),
            ));
        }
        self.state.saturating = self.saturated_now > 0;
        self.saturated_now = 0;
        if self.implausible_now == 0 {
            self.state.implausible_episode = false;
        }
        self.implausible_now = 0;
        let crossings = [
            (Measure::A8, update.a8, update.a8_projected, update.a8_axis),
            (
                Measure::Vdv,
                update.vdv,
                update.vdv_projected,
                update.vdv_axis,
            ),
        ];
        let shift_hours = self.state.settings.shift_hours;
        // A projection warns once the present level spans its whole time (a minute by
        // default), not on the first seconds' few samples.
        let projecting = self.state.recent.len() >= seconds;
        for (measure, so_far, projected, axis) in crossings {
            let projected = projecting.then_some(projected);
            for crossing in self.state.alarms.check(measure, so_far, projected) {
                let (kind, value, threshold, text) = match crossing {
                    Crossing::Projected { alarm, projected } => (
                        WarningKind::Projected,
                        projected,
                        alarm.threshold,
                        format!(
                            "at the present level the shift's {} will be {} {} after {} h, \
                             above the {} of {} {} (by {axis}){}",
                            measure.name(),
                            figure(projected),
                            measure.unit(),
                            figure(shift_hours),
                            alarm.value.name(),
                            figure(alarm.threshold),
                            measure.unit(),
                            time_to(&update, measure, alarm.value),
                        ),
                    ),
                    Crossing::Reached { alarm, reached } => (
                        WarningKind::Reached,
                        reached,
                        alarm.threshold,
                        format!(
                            "the shift's {} has reached {} {}, above the {} of {} {} (by {axis})",
                            measure.name(),
                            figure(reached),
                            measure.unit(),
                            alarm.value.name(),
                            figure(alarm.threshold),
                            measure.unit(),
                        ),
                    ),
                };
                events.push(Event::Warning(Warning {
                    kind,
                    text,
                    stream_time_s: update.stream_time_s,
                    axis: Some(axis),
                    measure: Some(measure),
                    value: Some(value),
                    threshold: Some(threshold),
                }));
            }
        }
        events.push(Event::Update(update));
    }

    fn warning(&self, kind: WarningKind, text: String) -> Event {
        Event::Warning(Warning {
            kind,
            text,
            stream_time_s: self.stream_time_s(),
            axis: None,
            measure: None,
            value: None,
            threshold: None,
        })
    }

    /// The doses of the axes now; `None` before one integration window has been evaluated.
    fn doses(&self) -> Option<Vec<AxisDose>> {
        let elapsed_s = self.elapsed_s();
        let recent_samples: usize = self.state.recent.iter().map(|block| block.samples).sum();
        self.accumulators
            .iter()
            .zip(&self.state.settings.axes)
            .enumerate()
            .map(|(index, (accumulator, axis))| {
                let summary = accumulator.finish().ok()?;
                let (squares, fourth_powers) =
                    self.state
                        .recent
                        .iter()
                        .fold((0.0, 0.0), |(squares, fourth_powers), block| {
                            (
                                squares + block.squares[index],
                                fourth_powers + block.fourth_powers[index],
                            )
                        });
                let samples = recent_samples.max(1) as f64;
                Some(AxisDose {
                    k: axis.axis.health_factor(),
                    a_w: summary.a_w,
                    vdv: summary.vdv,
                    measured_s: summary.duration_s,
                    elapsed_s,
                    present_square: squares / samples,
                    present_fourth: fourth_powers / samples,
                })
            })
            .collect()
    }

    /// The figures now, `None` before one integration window has been evaluated.
    pub fn update(&mut self) -> Option<Update> {
        let doses = self.doses()?;
        let thresholds = self.state.settings.thresholds;
        let shift_s = self.state.settings.shift_hours * 3600.0;
        let mut axes = BTreeMap::new();
        for ((index, dose), axis) in doses.iter().enumerate().zip(&self.state.settings.axes) {
            let summary = self.accumulators[index].finish().ok()?;
            axes.insert(
                axis.axis.to_string(),
                AxisUpdate {
                    running_rms: self.running[index],
                    mtvv: summary.mtvv,
                    a_w: summary.a_w,
                    present_a_w: dose.present_square.sqrt(),
                    a8: dose.a8(),
                    a8_projected: dose.a8_projected(shift_s),
                    vdv: dose.vdv_so_far(),
                    vdv_projected: dose.vdv_projected(shift_s),
                    hours_to_a8_action: dose.hours_to_a8(thresholds.a8_action),
                    hours_to_a8_limit: dose.hours_to_a8(thresholds.a8_limit),
                    hours_to_vdv_action: dose.hours_to_vdv(thresholds.vdv_action),
                    hours_to_vdv_limit: dose.hours_to_vdv(thresholds.vdv_limit),
                    saturated: self.state.saturated[index],
                },
            );
        }
        let highest = |figure: fn(&AxisUpdate) -> f64| -> (f64, Axis) {
            self.state
                .settings
                .axes
                .iter()
                .map(|axis| (figure(&axes[&axis.axis.to_string()]), axis.axis))
                .fold((f64::NEG_INFINITY, Axis::Z), |best, next| {
                    if next.0 > best.0 {
                        next
                    } else {
                        best
                    }
                })
        };
        let soonest = |hours: fn(&AxisUpdate) -> Option<f64>| -> Option<f64> {
            axes.values().filter_map(hours).reduce(f64::min)
        };
        let (a8, a8_axis) = highest(|axis| axis.a8_projected);
        let (vdv, vdv_axis) = highest(|axis| axis.vdv_projected);
        let a8_so_far = highest(|axis| axis.a8).0;
        let vdv_so_far = highest(|axis| axis.vdv).0;
        self.state.sequence += 1;
        let mut update = Update {
            sequence: self.state.sequence,
            stream_time_s: self.stream_time_s(),
            elapsed_h: self.elapsed_s() / 3600.0,
            measured_h: self.state.measured_samples as f64 * self.period() / 3600.0,
            shift_hours: self.state.settings.shift_hours,
            gap_s: self.state.gap_s,
            a8: a8_so_far,
            a8_projected: a8,
            a8_axis,
            vdv: vdv_so_far,
            vdv_projected: vdv,
            vdv_axis,
            hours_to_a8_action: soonest(|axis| axis.hours_to_a8_action),
            hours_to_a8_limit: soonest(|axis| axis.hours_to_a8_limit),
            hours_to_vdv_action: soonest(|axis| axis.hours_to_vdv_action),
            hours_to_vdv_limit: soonest(|axis| axis.hours_to_vdv_limit),
            axes,
            status_level: StatusLevel::Below,
            status: String::new(),
            thresholds,
        };
        (update.status_level, update.status) = status(
            (update.a8, update.a8_projected),
            (update.vdv, update.vdv_projected),
            &thresholds,
        );
        Some(update)
    }

    /// The shift's totals: the assessment of every sample taken for the shift's hours, as
    /// `assess` gives it, and what the stream was.
    ///
    /// # Errors
    /// [`Iso2631Error::RecordTooShort`] (or empty) when less than one integration window of
    /// samples came.
    pub fn totals(&mut self) -> Result<Totals, ShiftError> {
        if matches!(self.state.phase, Phase::Zeroing { .. }) {
            // A stream shorter than the zeroing span: its mean is that of what came.
            let mut ignored = Vec::new();
            self.start_running(&mut ignored)?;
        }
        let summaries = self
            .accumulators
            .iter()
            .zip(&self.state.settings.axes)
            .map(|(accumulator, axis)| Ok((axis.axis, axis.source.clone(), accumulator.finish()?)))
            .collect::<Result<Vec<_>, Iso2631Error>>()?;
        let assessment = combine(summaries, self.state.settings.shift_hours)?;
        let doses = self.doses().unwrap_or_default();
        let reached = |figure: fn(&AxisDose) -> f64| doses.iter().map(figure).fold(0.0, f64::max);
        Ok(Totals {
            assessment,
            shift: ShiftSummary {
                elapsed_h: self.elapsed_s() / 3600.0,
                measured_h: self.state.measured_samples as f64 * self.period() / 3600.0,
                gaps: self.state.gaps,
                gap_s: self.state.gap_s,
                implausible_frames: self.state.implausible_frames,
                passed_over_frames: self.state.passed_over_frames,
                saturated: self
                    .state
                    .settings
                    .axes
                    .iter()
                    .zip(&self.state.saturated)
                    .map(|(axis, count)| (axis.axis.to_string(), *count))
                    .collect(),
                a8_reached: reached(AxisDose::a8),
                vdv_reached: reached(AxisDose::vdv_so_far),
            },
        })
    }
}

/// What differs between two settings, for the message.
fn difference(saved: &ShiftSettings, given: &ShiftSettings) -> String {
    if saved.sample_rate_hz != given.sample_rate_hz {
        return format!(
            "it was sampled at {} Hz, this run at {} Hz",
            saved.sample_rate_hz, given.sample_rate_hz
        );
    }
    if saved.axes != given.axes {
        let describe = |axes: &[MonitoredAxis]| {
            axes.iter()
                .map(|axis| format!("{} ({}, {})", axis.source, axis.axis, axis.weighting))
                .collect::<Vec<_>>()
                .join(", ")
        };
        return format!(
            "its axes were {}, this run's are {}",
            describe(&saved.axes),
            describe(&given.axes)
        );
    }
    if saved.shift_hours != given.shift_hours {
        return format!(
            "its shift was {} h, this run's is {} h",
            saved.shift_hours, given.shift_hours
        );
    }
    "its evaluation options, thresholds, range or present-level span differ".to_string()
}

/// "in 2.3 h" to the value, or nothing when the projection's own numbers do not give it.
fn time_to(update: &Update, measure: Measure, value: super::alerts::Value) -> String {
    use super::alerts::Value;
    let hours = match (measure, value) {
        (Measure::A8, Value::Action) => update.hours_to_a8_action,
        (Measure::A8, Value::Limit) => update.hours_to_a8_limit,
        (Measure::Vdv, Value::Action) => update.hours_to_vdv_action,
        (Measure::Vdv, Value::Limit) => update.hours_to_vdv_limit,
    };
    match hours {
        Some(hours) if hours > 0.0 => format!(": it is reached in {}", hours_text(hours)),
        _ => String::new(),
    }
}

/// How far the shift's dose has gone, for the cab's colour: the worst of both measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StatusLevel {
    /// Below both action values, so far and at the present level.
    Below,
    /// An action value passed or heading to be passed by the shift's end.
    Action,
    /// A limit value passed or heading to be passed by the shift's end.
    Limit,
}

/// The cab's one sentence for an update, and its level: the worst stage either measure has
/// reached or is heading for, naming every measure at that stage.
/// Each measure is given as (so far, projected).
fn status(a8: (f64, f64), vdv: (f64, f64), thresholds: &Thresholds) -> (StatusLevel, String) {
    let stages = [
        (
            StatusLevel::Limit,
            a8.0 > thresholds.a8_limit,
            vdv.0 > thresholds.vdv_limit,
            true,
        ),
        (
            StatusLevel::Limit,
            a8.1 > thresholds.a8_limit,
            vdv.1 > thresholds.vdv_limit,
            false,
        ),
        (
            StatusLevel::Action,
            a8.0 > thresholds.a8_action,
            vdv.0 > thresholds.vdv_action,
            true,
        ),
        (
            StatusLevel::Action,
            a8.1 > thresholds.a8_action,
            vdv.1 > thresholds.vdv_action,
            false,
        ),
    ];
    for (level, a8, vdv, passed) in stages {
        let value = if level == StatusLevel::Limit {
            "limit"
        } else {
            "action"
        };
        let text = match (a8, vdv, passed) {
            (false, false, _) => continue,
            (true, true, true) => format!("the A(8) and the VDV have passed their {value} values"),
            (true, true, false) => {
                format!("heading above the A(8) and the VDV {value} values by the shift's end")
            }
            (true, false, true) => format!("the A(8) has passed the {value} value"),
            (false, true, true) => format!("the VDV has passed the {value} value"),
            (true, false, false) => {
                format!("heading above the A(8) {value} value by the shift's end")
            }
            (false, true, false) => {
                format!("heading above the VDV {value} value by the shift's end")
            }
        };
        return (level, text);
    }
    (
        StatusLevel::Below,
        "below the action values at the present level".to_string(),
    )
}

/// A figure at three significant digits.
pub fn figure(value: f64) -> String {
    crate::number_format::significant(value, 3)
}

/// "2 h 14 min", "35 min", "40 s".
pub fn hours_text(hours: f64) -> String {
    duration_text(hours * 3600.0)
}

fn duration_text(seconds: f64) -> String {
    if seconds < 60.0 {
        format!("{} s", figure(seconds))
    } else if seconds < 3600.0 {
        format!("{} min", (seconds / 60.0).round())
    } else {
        let minutes = (seconds / 60.0).round() as u64;
        format!("{} h {} min", minutes / 60, minutes % 60)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_status_names_the_worst_stage_and_every_measure_at_it() {
        let eu = Thresholds::default();
        let said = |a8, vdv| status(a8, vdv, &eu);
        assert_eq!(
            said((0.1, 0.3), (2.0, 5.0)),
            (
                StatusLevel::Below,
                "below the action values at the present level".to_string()
            )
        );
        assert_eq!(
            said((0.1, 0.7), (2.0, 11.0)),
            (
                StatusLevel::Action,
                "heading above the A(8) and the VDV action values by the shift's end".to_string()
            )
        );
        // Passed beats heading at the same stage; a limit ahead beats an action passed.
        assert_eq!(
            said((0.6, 0.7), (2.0, 11.0)).1,
            "the A(8) has passed the action value"
        );
        assert_eq!(
            said((0.6, 0.7), (10.0, 22.0)),
            (
                StatusLevel::Limit,
                "heading above the VDV limit value by the shift's end".to_string()
            )
        );
        assert_eq!(
            said((1.2, 1.3), (22.0, 30.0)).1,
            "the A(8) and the VDV have passed their limit values"
        );
    }
}
