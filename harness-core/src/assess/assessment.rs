//! The ISO 2631-1 assessment the commands print: one to three axes of a record, each
//! weighted as the standard prescribes for a seated person unless told otherwise, with the
//! vibration total value, the daily exposure and the verdicts built on them.

use std::collections::BTreeMap;
use std::fmt::Write;

use serde::Serialize;

use crate::assess::figures::{AxisFigureCollector, AxisFigures};
use crate::record::source::RecordSource;
use crate::record::{ColumnUnit, ReadOptions, RecordError, RecordShape};

use crate::assess::verdicts::{
    headline, hours_to_reach, vdv_caution_zone, verdict_text, HealthGuidance, Measure,
};
use crate::iso2631::{
    caution_zone, comfort_label, daily_exposure, dominant_axis, eu_verdict_a8, eu_verdict_vdv,
    evaluate_axis_with, exposure_vdv, vector_sum, Axis, AxisAccumulator, AxisSummary,
    CautionZoneEquation, CautionZoneVerdict, EuVerdict, EvaluationOptions, Iso2631Error, Weighting,
    EU_ACTION_VALUE_A8, EU_ACTION_VALUE_VDV, EU_LIMIT_VALUE_A8, EU_LIMIT_VALUE_VDV,
};

/// One axis to assess.
#[derive(Debug, Clone)]
pub struct AxisRecord<'a> {
    pub axis: Axis,
    /// The source of the samples (a CSV column or an FMU variable), for the report.
    pub source: String,
    pub samples: &'a [f64],
    /// `None`: Wd for x and y, Wk for z.
    pub weighting: Option<Weighting>,
}

/// The assessment of a record, as printed and as JSON.
#[derive(Debug, Clone, Serialize)]
pub struct Assessment {
    /// Per axis, keyed `x`, `y`, `z`.
    pub axes: BTreeMap<String, AxisSummary>,
    /// Where each axis came from.
    pub sources: BTreeMap<String, String>,
    /// Vibration total value with the health factors 1.4, 1.4, 1 (axes not given count 0).
    pub a_v_health: f64,
    /// Vibration total value with the comfort factors 1, 1, 1.
    pub a_v_comfort: f64,
    /// The comfort reaction(s) of ISO 2631-1 Annex C for `a_v_comfort`.
    pub comfort: String,
    pub exposure_hours: f64,
    /// The axis with the highest k·a_w (health factors), which sets A(8).
    pub dominant_axis: Axis,
    /// A(8) from the highest of 1.4·a_wx, 1.4·a_wy, a_wz (Directive 2002/44/EC).
    pub a8: f64,
    pub a8_verdict: EuVerdict,
    /// The exposure VDV for the day from the highest of 1.4·VDV_x, 1.4·VDV_y, VDV_z.
    pub vdv_exposure: f64,
    /// The axis with the highest k·VDV, which sets the exposure VDV.
    pub vdv_axis: Axis,
    pub vdv_verdict: EuVerdict,
    /// The day's one headline: the worse of the two verdicts and the measure that set it.
    pub verdict: String,
    /// Annex B health guidance caution zone (eq. B.1) for the dominant k·a_w and the hours;
    /// `None` for daily exposures outside Figure B.1's 10 min to 24 h.
    pub caution_zone: Option<CautionZoneVerdict>,
    /// Per axis, keyed `x`, `y`, `z`: its health factor k, k·a_w and its partial A(8).
    pub exposures: BTreeMap<String, AxisExposure>,
    /// The daily exposure time at this level that reaches the EU action value (0.5 m/s²)
    /// and the limit value (1.15 m/s²), h; `None` when the level is zero.
    pub hours_to_action: Option<f64>,
    pub hours_to_limit: Option<f64>,
    /// The daily exposure time at this level that reaches the EU action value for VDV
    /// (9.1 m/s^1.75) and the limit value (21 m/s^1.75), h; `None` when the level is zero.
    pub hours_to_vdv_action: Option<f64>,
    pub hours_to_vdv_limit: Option<f64>,
    /// Annex B's health guidance by the r.m.s. (eq. B.1) and by the VDV, and which governs.
    pub health_guidance: HealthGuidance,
    /// Said when a weighting other than ISO 2631-1's for a seated person's health was
    /// chosen: the Directive's values assume Wd (x, y) and Wk (z).
    pub caveat: Option<String>,
    /// Per axis, keyed `x`, `y`, `z`: the unit its record was read in and where that unit
    /// came from (empty where the samples did not come from a record file).
    pub units: BTreeMap<String, ColumnUnit>,
    /// What the data say against an assumed unit (see [`super::unit_check`]).
    pub warnings: Vec<String>,
}

/// One axis's share of the daily exposure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AxisExposure {
    pub k: f64,
    pub k_a_w: f64,
    /// k·a_w·√(T/8 h), m/s².
    pub partial_a8: f64,
    /// The axis's dose for the day, k·VDV·(T/T_measured)^¼, m/s^1.75.
    pub vdv_exposure: f64,
}

/// Evaluates every axis and what follows from them.
pub fn assess(
    records: &[AxisRecord],
    sample_rate_hz: f64,
    exposure_hours: f64,
    options: &EvaluationOptions,
) -> Result<Assessment, Iso2631Error> {
    let mut summaries = Vec::with_capacity(records.len());
    for record in records {
        let weighting = record
            .weighting
            .unwrap_or_else(|| record.axis.seated_weighting());
        let summary = evaluate_axis_with(record.samples, sample_rate_hz, weighting, options)?;
        summaries.push((record.axis, record.source.clone(), summary));
    }
    combine(summaries, exposure_hours)
}

/// One axis of a record read from a file: which column, which axis, which weighting.
#[derive(Debug, Clone)]
pub struct AxisColumn {
    pub axis: Axis,
    pub column: String,
    /// `None`: Wd for x and y, Wk for z.
    pub weighting: Option<Weighting>,
}

/// Why a record file could not be assessed.
#[derive(Debug, thiserror::Error)]
pub enum AssessError {
    #[error(transparent)]
    Record(#[from] RecordError),
    #[error("{path}: {source}")]
    Evaluation { path: String, source: Iso2631Error },
    #[error("{path}: the figures: {source}")]
    Figures {
        path: String,
        source: crate::signal::SignalError,
    },
}

/// [`assess`] of the columns of a CSV file, in constant memory: a first pass checks the
/// record and finds its sample rate and each column's mean, a second weights and evaluates
/// it sample by sample. The numbers are those of [`assess`] on the record read into memory.
pub fn assess_csv(
    path: &std::path::Path,
    read: &ReadOptions,
    axes: &[AxisColumn],
    exposure_hours: f64,
    options: &EvaluationOptions,
) -> Result<(Assessment, RecordShape), AssessError> {
    let source = RecordSource::Csv {
        path: path.to_path_buf(),
        options: read.clone(),
    };
    let assessed = assess_source(&source, axes, exposure_hours, options, false)?;
    Ok((assessed.assessment, assessed.shape))
}

/// A record file's assessment, its shape and, when asked for, its figures' data.
#[derive(Debug, Clone)]
pub struct SourceAssessment {
    pub assessment: Assessment,
    pub shape: RecordShape,
    /// Per axis, in the order given.
    pub figures: Option<Vec<AxisFigures>>,
}

/// [`assess_csv`] of any record file (CSV or WAV), with the data of the figures collected in
/// the same pass when `figures` is set.
pub fn assess_source(
    source: &RecordSource,
    axes: &[AxisColumn],
    exposure_hours: f64,
    options: &EvaluationOptions,
    figures: bool,
) -> Result<SourceAssessment, AssessError> {
    let path = source.path();
    let columns: Vec<String> = axes.iter().map(|axis| axis.column.clone()).collect();
    let mut sums = vec![0.0; columns.len()];
    // With a leading span for the removed mean, its samples are summed in a pass of their
    // own, once the first has found the rate (the pass stops adding after them).
    let mut leading_sums = vec![0.0; columns.len()];
    let mut rows = 0usize;
    let shape = source.scan(&columns, |_, values| {
        for (sum, value) in sums.iter_mut().zip(values) {
            *sum += value;
        }
        Ok::<(), RecordError>(())
    })?;
    if let Some(count) = options.mean_samples(shape.sample_rate_hz) {
        let limit = count.min(shape.samples);
        source.scan(&columns, |_, values| {
            if rows < limit {
                for (sum, value) in leading_sums.iter_mut().zip(values) {
                    *sum += value;
                }
                rows += 1;
            }
            Ok::<(), RecordError>(())
        })?;
    }
    let evaluation = |source: Iso2631Error| AssessError::Evaluation {
        path: path.display().to_string(),
        source,
    };
    let offsets: Vec<f64> = sums
        .iter()
        .zip(&leading_sums)
        .map(
            |(sum, leading)| match (options.remove_mean, options.mean_samples(1.0)) {
                (false, _) => 0.0,
                (true, None) => sum / shape.samples as f64,
                (true, Some(_)) => leading / rows.max(1) as f64,
            },
        )
        .collect();
    let weightings: Vec<Weighting> = axes
        .iter()
        .map(|axis| {
            axis.weighting
                .unwrap_or_else(|| axis.axis.seated_weighting())
        })
        .collect();
    let mut accumulators = weightings
        .iter()
        .zip(&offsets)
        .map(|(&weighting, &offset)| {
            AxisAccumulator::new(weighting, shape.sample_rate_hz, options, offset)
        })
        .collect::<Result<Vec<_>, _>>()
        .map_err(evaluation)?;
    let mut collectors = if figures {
        Some(
            axes.iter()
                .zip(&weightings)
                .zip(&accumulators)
                .map(|((axis, &weighting), accumulator)| {
                    AxisFigureCollector::new(
                        axis.axis,
                        weighting,
                        shape.sample_rate_hz,
                        shape.first_time,
                        shape.samples,
                        accumulator.settling_samples(),
                    )
                })
                .collect::<Result<Vec<_>, _>>()
                .map_err(|error| AssessError::Figures {
                    path: path.display().to_string(),
                    source: error,
                })?,
        )
    } else {
        None
    };
    let mut failure = None;
    source.scan(&columns, |_, values| {
        if failure.is_some() {
            return Ok(());
        }
        for (index, (accumulator, value)) in accumulators.iter_mut().zip(values).enumerate() {
            if let Err(error) = accumulator.push(*value) {
                failure.get_or_insert(error);
            }
            if let Some(collectors) = collectors.as_mut() {
                collectors[index].push(*value - offsets[index], accumulator.latest());
            }
        }
        Ok::<(), RecordError>(())
    })?;
    if let Some(error) = failure {
        return Err(evaluation(error));
    }
    let summaries = axes
        .iter()
        .zip(&accumulators)
        .map(|(axis, accumulator)| {
            Ok((
                axis.axis,
                source.describe(&axis.column),
                accumulator.finish()?,
            ))
        })
        .collect::<Result<Vec<_>, Iso2631Error>>()
        .map_err(evaluation)?;
    let warnings = axes
        .iter()
        .zip(&summaries)
        .zip(&shape.units)
        .zip(&sums)
        .filter_map(|(((axis, (_, _, summary)), unit), sum)| {
            super::unit_check::unit_warning(
                axis.axis,
                &source.describe(&axis.column),
                unit,
                sum / shape.samples as f64,
                summary.a_w,
            )
        })
        .collect();
    let mut assessment = combine(summaries, exposure_hours).map_err(evaluation)?;
    assessment.units = axes
        .iter()
        .zip(&shape.units)
        .map(|(axis, unit)| (axis.axis.to_string(), unit.clone()))
        .collect();
    assessment.warnings = warnings;
    Ok(SourceAssessment {
        assessment,
        shape,
        figures: collectors.map(|collectors| {
            collectors
                .into_iter()
                .map(AxisFigureCollector::finish)
                .collect()
        }),
    })
}

/// Why a [`StreamedAxis`] could not be assessed.
#[derive(Debug, thiserror::Error)]
pub enum StreamedAssessError {
    #[error(transparent)]
    Evaluation(#[from] Iso2631Error),
    #[error("keeping the samples in a temporary file until their mean is known: {0}")]
    Spool(#[from] std::io::Error),
    #[error("the figures: {0}")]
    Figures(String),
}

/// One axis assessed from samples that arrive one at a time (a simulation's output), in
/// memory independent of their number. The numbers are those of [`assess`] on the samples
/// stored: without mean removal each sample is weighted as it arrives; with it (the
/// default), the mean is summed as the samples arrive and the samples wait in an anonymous
/// temporary file, 8 bytes each, until it is known.
pub struct StreamedAxis {
    axis: Axis,
    source: String,
    weighting: Weighting,
    sample_rate_hz: f64,
    options: EvaluationOptions,
    sum: f64,
    /// How many samples `sum` holds: every one, or the leading ones the options name.
    summed: usize,
    count: usize,
    /// The first non-finite sample, by index, reported before anything else.
    non_finite: Option<(usize, f64)>,
    state: StreamState,
    figures: FigureState,
}

/// Whether a [`StreamedAxis`] collects its figures' data.
enum FigureState {
    Off,
    /// Asked for, with the samples are spooled: the collector is made when they are read
    /// back, their mean and number known.
    Pending,
    Collecting(Box<AxisFigureCollector>),
}

enum StreamState {
    Weighting(Box<AxisAccumulator>),
    Spooling(std::io::BufWriter<std::fs::File>),
}

impl StreamedAxis {
    /// An axis of samples at `sample_rate_hz`; `weighting` `None` is Wd for x and y, Wk for z.
    pub fn new(
        axis: Axis,
        source: &str,
        weighting: Option<Weighting>,
        sample_rate_hz: f64,
        options: &EvaluationOptions,
    ) -> Result<StreamedAxis, StreamedAssessError> {
        let weighting = weighting.unwrap_or_else(|| axis.seated_weighting());
        // Checks the rate and the options now, whatever the state.
        let accumulator = AxisAccumulator::new(weighting, sample_rate_hz, options, 0.0)?;
        let state = if options.remove_mean {
            StreamState::Spooling(std::io::BufWriter::new(tempfile::tempfile()?))
        } else {
            StreamState::Weighting(Box::new(accumulator))
        };
        Ok(StreamedAxis {
            axis,
            source: source.to_string(),
            weighting,
            sample_rate_hz,
            options: *options,
            // The sum [`assess`] takes of the stored samples, in the same order.
            sum: -0.0,
            summed: 0,
            count: 0,
            non_finite: None,
            state,
            figures: FigureState::Off,
        })
    }

    /// Also collects the data of the figures ([`crate::assess::figures`]) for a record of
    /// about `expected_samples` samples (which sets the time history's resolution).
    pub fn with_figures(
        mut self,
        expected_samples: usize,
    ) -> Result<StreamedAxis, StreamedAssessError> {
        self.figures = match &self.state {
            StreamState::Weighting(accumulator) => FigureState::Collecting(Box::new(
                figure_collector(self.axis, self.weighting, expected_samples, accumulator)?,
            )),
            StreamState::Spooling(_) => FigureState::Pending,
        };
        Ok(self)
    }

    /// The next sample.
    pub fn push(&mut self, sample: f64) -> Result<(), StreamedAssessError> {
        let unusable = sample.is_nan() || sample.abs() > crate::iso2631::MAX_SAMPLE_MAGNITUDE;
        if unusable && self.non_finite.is_none() {
            self.non_finite = Some((self.count, sample));
        }
        if self
            .options
            .mean_samples(self.sample_rate_hz)
            .is_none_or(|leading| self.count < leading)
        {
            self.sum += sample;
            self.summed += 1;
        }
        self.count += 1;
        match &mut self.state {
            StreamState::Weighting(accumulator) => {
                if self.non_finite.is_none() {
                    accumulator.push(sample)?;
                    if let FigureState::Collecting(collector) = &mut self.figures {
                        collector.push(sample, accumulator.latest());
                    }
                }
            }
            StreamState::Spooling(file) => {
                std::io::Write::write_all(file, &sample.to_le_bytes())?;
            }
        }
        Ok(())
    }

    /// The assessment of the samples pushed, for a daily exposure of `exposure_hours`.
    pub fn finish(self, exposure_hours: f64) -> Result<Assessment, StreamedAssessError> {
        assess_streamed(vec![self], exposure_hours)
    }

    /// The axis's summary, and its figures' data when asked for.
    fn summary(
        mut self,
    ) -> Result<(Axis, String, AxisSummary, Option<AxisFigures>), StreamedAssessError> {
        if let Some((index, value)) = self.non_finite {
            let error = if value.is_finite() {
                Iso2631Error::SampleTooLarge { index, value }
            } else {
                Iso2631Error::NonFiniteSample { index, value }
            };
            return Err(error.into());
        }
        let figures = std::mem::replace(&mut self.figures, FigureState::Off);
        let pending = matches!(figures, FigureState::Pending);
        let mut collector = match figures {
            FigureState::Collecting(collector) => Some(collector),
            FigureState::Off | FigureState::Pending => None,
        };
        let summary = match self.state {
            StreamState::Weighting(accumulator) => accumulator.finish()?,
            StreamState::Spooling(file) => {
                let mean = if self.summed == 0 {
                    0.0
                } else {
                    self.sum / self.summed as f64
                };
                let mut accumulator =
                    AxisAccumulator::new(self.weighting, self.sample_rate_hz, &self.options, mean)?;
                if pending {
                    collector = Some(Box::new(figure_collector(
                        self.axis,
                        self.weighting,
                        self.count,
                        &accumulator,
                    )?));
                }
                let mut file = file.into_inner().map_err(|error| error.into_error())?;
                std::io::Seek::rewind(&mut file)?;
                let mut reader = std::io::BufReader::new(file);
                let mut bytes = [0u8; 8];
                for _ in 0..self.count {
                    std::io::Read::read_exact(&mut reader, &mut bytes)?;
                    let sample = f64::from_le_bytes(bytes);
                    accumulator.push(sample)?;
                    if let Some(collector) = &mut collector {
                        collector.push(sample - mean, accumulator.latest());
                    }
                }
                accumulator.finish()?
            }
        };
        Ok((
            self.axis,
            self.source,
            summary,
            collector.map(|collector| collector.finish()),
        ))
    }
}

/// The figures' collector of a record of `samples` samples on `axis`, evaluated by
/// `accumulator` (its rate and settling time are the collector's).
fn figure_collector(
    axis: Axis,
    weighting: Weighting,
    samples: usize,
    accumulator: &AxisAccumulator,
) -> Result<AxisFigureCollector, StreamedAssessError> {
    AxisFigureCollector::new(
        axis,
        weighting,
        accumulator.sample_rate_hz(),
        0.0,
        samples,
        accumulator.settling_samples(),
    )
    .map_err(|error| StreamedAssessError::Figures(error.to_string()))
}

/// The assessment of several axes of one record, each rated as its samples arrived: the
/// numbers of [`assess`] on the stored samples.
pub fn assess_streamed(
    axes: Vec<StreamedAxis>,
    exposure_hours: f64,
) -> Result<Assessment, StreamedAssessError> {
    Ok(assess_streamed_with_figures(axes, exposure_hours)?.0)
}

/// [`assess_streamed`], with the figures' data of the axes made [`StreamedAxis::with_figures`]
/// (`None` when none was).
pub fn assess_streamed_with_figures(
    axes: Vec<StreamedAxis>,
    exposure_hours: f64,
) -> Result<(Assessment, Option<Vec<AxisFigures>>), StreamedAssessError> {
    let mut summaries = Vec::with_capacity(axes.len());
    let mut figures = Vec::new();
    for axis in axes {
        let (axis, source, summary, collected) = axis.summary()?;
        summaries.push((axis, source, summary));
        figures.extend(collected);
    }
    let figures = (!figures.is_empty()).then_some(figures);
    Ok((combine(summaries, exposure_hours)?, figures))
}

/// The assessment built on the axes' summaries (each axis, the source it came from, its
/// summary) for a daily exposure of `exposure_hours`.
pub fn combine(
    summaries: Vec<(Axis, String, AxisSummary)>,
    exposure_hours: f64,
) -> Result<Assessment, Iso2631Error> {
    let mut axes = BTreeMap::new();
    let mut sources = BTreeMap::new();
    let mut a_w = [0.0; 3];
    let mut vdv = [0.0; 3];
    let mut duration_s = 0.0;
    let first_axis = summaries.first().map(|(axis, _, _)| *axis);
    let mut exposures = BTreeMap::new();
    let mut non_standard = Vec::new();
    for (axis, _, summary) in &summaries {
        let k = axis.health_factor();
        exposures.insert(
            axis.to_string(),
            AxisExposure {
                k,
                k_a_w: k * summary.a_w,
                partial_a8: daily_exposure(k * summary.a_w, exposure_hours)?,
                vdv_exposure: exposure_vdv(k * summary.vdv, summary.duration_s, exposure_hours)?,
            },
        );
        if summary.weighting != axis.seated_weighting() {
            non_standard.push(format!(
                "{} for axis {axis} (ISO 2631-1: {})",
                summary.weighting,
                axis.seated_weighting()
            ));
        }
    }
    for (axis, source, summary) in summaries {
        a_w[axis.index()] = summary.a_w;
        vdv[axis.index()] = summary.vdv;
        duration_s = summary.duration_s;
        axes.insert(axis.to_string(), summary);
        sources.insert(axis.to_string(), source);
    }
    let health = Axis::ALL.map(Axis::health_factor);
    let comfort = Axis::ALL.map(Axis::comfort_factor);
    let a_v_health = vector_sum(a_w, health)?;
    let a_v_comfort = vector_sum(a_w, comfort)?;
    let (vdv_axis, dominant_vdv) = dominant_axis(vdv, health)?;
    let crest_factor_above_9: Vec<String> = axes
        .iter()
        .filter(|(_, summary)| summary.crest_factor_exceeded)
        .map(|(axis, _)| axis.clone())
        .collect();
    let (mut dominant_axis, dominant_a_w) = dominant_axis(a_w, health)?;
    if dominant_a_w == 0.0 {
        // All zero: name an axis that was given, not the tie-breaking x.
        dominant_axis = first_axis.unwrap_or(Axis::Z);
    }
    let a8 = daily_exposure(dominant_a_w, exposure_hours)?;
    let caveat = (!non_standard.is_empty()).then(|| {
        format!(
            "non-standard weighting: {}; Directive 2002/44/EC's action and limit values and \
             ISO 2631-1's health guidance assume Wd (x, y) and Wk (z), so the verdicts below are \
             not theirs",
            non_standard.join(", ")
        )
    });
    let vdv_exposure = exposure_vdv(dominant_vdv, duration_s, exposure_hours)?;
    let a8_verdict = eu_verdict_a8(a8)?;
    let vdv_verdict = eu_verdict_vdv(vdv_exposure)?;
    let caution_zone = caution_zone(dominant_a_w, exposure_hours, CautionZoneEquation::B1).ok();
    let vdv_hours_to =
        |value: f64| hours_to_reach(Measure::Vdv, value, vdv_exposure, exposure_hours);
    Ok(Assessment {
        axes,
        sources,
        a_v_health,
        a_v_comfort,
        comfort: comfort_label(a_v_comfort)?,
        exposure_hours,
        dominant_axis,
        a8,
        a8_verdict,
        vdv_exposure,
        vdv_axis,
        vdv_verdict,
        verdict: headline(a8_verdict, vdv_verdict),
        caution_zone,
        exposures,
        hours_to_action: hours_to_reach(Measure::A8, EU_ACTION_VALUE_A8, a8, exposure_hours),
        hours_to_limit: hours_to_reach(Measure::A8, EU_LIMIT_VALUE_A8, a8, exposure_hours),
        hours_to_vdv_action: vdv_hours_to(EU_ACTION_VALUE_VDV),
        hours_to_vdv_limit: vdv_hours_to(EU_LIMIT_VALUE_VDV),
        health_guidance: HealthGuidance {
            by_rms: caution_zone,
            by_vdv: vdv_caution_zone(vdv_exposure),
            crest_factor_above_9,
        },
        caveat,
        units: BTreeMap::new(),
        warnings: Vec::new(),
    })
}

fn optional(value: Option<f64>) -> String {
    value.map_or("-".to_string(), |value| format!("{value:.3}"))
}

impl Assessment {
    /// The human-readable summary.
    pub fn to_text(&self) -> String {
        let mut text = String::new();
        let _ = writeln!(text, "ISO 2631-1:1997 evaluation (seated person)");
        if let Some(caveat) = &self.caveat {
            let _ = writeln!(text, "  caveat: {caveat}");
        }
        for warning in &self.warnings {
            let _ = writeln!(text, "  warning: {warning}");
        }
        for (axis, summary) in &self.axes {
            if summary.rms == 0.0 && summary.a_w == 0.0 && summary.vdv == 0.0 {
                // A zero axis (the paper model's fore-aft output) in one line, not a block
                // of zeros and dashes.
                let _ = writeln!(
                    text,
                    "  axis {axis} ({}): zero throughout ({} s at {} Hz), so it adds nothing",
                    self.sources[axis],
                    crate::number_format::significant(summary.duration_s, 3),
                    crate::number_format::significant(summary.sample_rate_hz, 6)
                );
                continue;
            }
            let _ = writeln!(
                text,
                "  axis {axis} ({}, {}, {} s at {} Hz)",
                self.sources[axis],
                summary.weighting,
                crate::number_format::significant(summary.duration_s, 3),
                crate::number_format::significant(summary.sample_rate_hz, 6)
            );
            if let Some(unit) = self.units.get(axis) {
                let _ = writeln!(text, "    read in                   {}", unit.describe());
            }
            let _ = writeln!(
                text,
                "    mean                      {:10.4} m/s2",
                summary.mean
            );
            let _ = writeln!(
                text,
                "    unweighted r.m.s.         {:10.4} m/s2 (about the mean)",
                summary.rms
            );
            let _ = writeln!(
                text,
                "    weighted r.m.s. a_w       {:10.4} m/s2",
                summary.a_w
            );
            let _ = writeln!(
                text,
                "    MTVV (1 s)                {:10.4} m/s2",
                summary.mtvv
            );
            let _ = writeln!(
                text,
                "    VDV                       {:10.4} m/s1.75",
                summary.vdv
            );
            let _ = writeln!(
                text,
                "    crest factor              {:>10}{}",
                optional(summary.crest_factor),
                if summary.crest_factor_exceeded {
                    "  > 9: the r.m.s. method underestimates; use the additional methods (MTVV, VDV)"
                } else {
                    ""
                }
            );
            if let Some(exposure) = self.exposures.get(axis) {
                let _ = writeln!(
                    text,
                    "    {:<26}{:10.4} m/s2, partial A(8) for {} h {:.4} m/s2",
                    format!("k·a_w (k = {})", exposure.k),
                    exposure.k_a_w,
                    crate::number_format::hours(self.exposure_hours),
                    exposure.partial_a8
                );
            }
            let _ = writeln!(
                text,
                "    MTVV/a_w                  {:>10}{}",
                optional(summary.mtvv_ratio),
                if summary.mtvv_ratio_exceeded {
                    "  > 1.5: use the additional methods"
                } else {
                    ""
                }
            );
            let _ = writeln!(
                text,
                "    VDV/(a_w T^1/4)           {:>10}{}",
                optional(summary.vdv_ratio),
                if summary.vdv_ratio_exceeded {
                    "  > 1.75: use the additional methods"
                } else {
                    ""
                }
            );
        }
        let _ = writeln!(
            text,
            "  vibration total value a_v (health 1.4, 1.4, 1)   {:.4} m/s2",
            self.a_v_health
        );
        let _ = writeln!(
            text,
            "  vibration total value a_v (comfort 1, 1, 1)      {:.4} m/s2: {}",
            self.a_v_comfort, self.comfort
        );
        let day = crate::number_format::hours(self.exposure_hours);
        let hours =
            |value: Option<f64>| value.map_or("never".into(), crate::number_format::duration_h);
        let _ = writeln!(
            text,
            "  daily exposure for {day} h: A(8) = {:.4} m/s2 (axis {}): {} (Directive 2002/44/EC: {})",
            self.a8,
            self.dominant_axis,
            verdict_text(self.a8_verdict, Measure::A8),
            Measure::A8.values()
        );
        let _ = writeln!(
            text,
            "  at this level the A(8) action value is reached after {} a day, the A(8) limit value after {}",
            hours(self.hours_to_action),
            hours(self.hours_to_limit)
        );
        let _ = writeln!(
            text,
            "  exposure VDV for {day} h = {:.3} m/s1.75 (axis {}): {} ({})",
            self.vdv_exposure,
            self.vdv_axis,
            verdict_text(self.vdv_verdict, Measure::Vdv),
            Measure::Vdv.values()
        );
        let _ = writeln!(
            text,
            "  at this level the VDV action value is reached after {} a day, the VDV limit value after {}",
            hours(self.hours_to_vdv_action),
            hours(self.hours_to_vdv_limit)
        );
        let _ = writeln!(text, "  verdict: {}", self.verdict);
        let _ = writeln!(
            text,
            "  health guidance (ISO 2631-1 Annex B): {}",
            self.health_guidance.text()
        );
        text
    }
}
