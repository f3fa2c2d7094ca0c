//! The daily-exposure report as a self-contained HTML page, like a vibration meter's
//! software prints: per record, each axis's values, the vibration total value, the daily
//! exposure and its verdicts, and the figures (embedded as PNG); for a day of several tasks,
//! their combination first. The figures and their data are also written as files.

use std::path::Path;

use base64::Engine as _;
use serde::Serialize;

use crate::assess::assessment::Assessment;
use crate::assess::daily_exposure::DailyExposureOfTasks;
use crate::assess::figures::{
    band_figure, figure_tables, spectrum_figure, time_history_figure, AxisFigures,
};
use crate::assess::transmissibility::SeatTransmissibility;
use crate::atomic_files::FileSet;
use crate::iso2631::EuVerdict;
use crate::number_format::{duration_h, hours, significant};
use crate::plot::{Figure, PlotError};
use crate::record::RecordShape;

use crate::assess::verdicts::{verdict_text, Measure};

const TEMPLATE: &str = include_str!("../../templates/exposure_report.html.j2");

/// One assessed record in the report.
pub struct RecordSection<'a> {
    /// The task's name, or the record's file name.
    pub title: String,
    pub source: String,
    pub shape: RecordShape,
    pub assessment: &'a Assessment,
    pub figures: Option<&'a [AxisFigures]>,
    /// The seat's transmissibility over a floor record taken with it.
    pub transmissibility: Option<&'a SeatTransmissibility>,
    /// What the record says of itself (a meter's preamble: instrument, serial number, date,
    /// calibration, operator), as (key, value) pairs.
    pub metadata: Vec<(String, String)>,
}

/// Who made the report and when, for its first lines.
#[derive(Debug, Clone, Serialize)]
pub struct ReportOrigin {
    /// The tool and its version: "harness 0.1.0".
    pub tool: String,
    /// When the report was made, in UTC: "2026-12-17 22:40 UTC".
    pub made: String,
}

/// `seconds` since the Unix epoch as a UTC date and time, "2026-12-17 22:40 UTC".
pub fn utc_text(seconds: u64) -> String {
    let days = (seconds / 86_400) as i64;
    let (hour, minute) = ((seconds % 86_400) / 3600, (seconds % 3600) / 60);
    // Days to a civil date (the proleptic Gregorian calendar), after H. Hinnant's algorithm.
    let shifted = days + 719_468;
    let era = shifted.div_euclid(146_097);
    let day_of_era = shifted - era * 146_097;
    let year_of_era =
        (day_of_era - day_of_era / 1460 + day_of_era / 36_524 - day_of_era / 146_096) / 365;
    let day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
    let month_index = (5 * day_of_year + 2) / 153;
    let day = day_of_year - (153 * month_index + 2) / 5 + 1;
    let month = if month_index < 10 {
        month_index + 3
    } else {
        month_index - 9
    };
    let year = year_of_era + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02} {hour:02}:{minute:02} UTC")
}

/// How many times its own length a record may be extrapolated to the day before the report
/// says so.
const EXTRAPOLATION_WARNING_RATIO: f64 = 10.0;

#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("the report's template: {0}")]
    Template(#[from] minijinja::Error),
    #[error("a figure: {0}")]
    Figure(#[from] PlotError),
    #[error("{}: {source}", path.display())]
    Write {
        path: std::path::PathBuf,
        source: std::io::Error,
    },
}

/// The figures of a record, with their file stems and captions.
pub fn record_figures(figures: &[AxisFigures]) -> Vec<(&'static str, String, Figure)> {
    let mut all = vec![
        (
            "time_history",
            "Weighted acceleration, its 1 s running r.m.s. and the MTVV".to_string(),
            time_history_figure(figures),
        ),
        (
            "bands",
            "One-third-octave bands 0.5–80 Hz, unweighted and weighted".to_string(),
            band_figure(figures),
        ),
    ];
    if let Some(spectrum) = spectrum_figure(figures) {
        all.push((
            "spectrum",
            "Power spectral density 0.5–80 Hz, unweighted and weighted".to_string(),
            spectrum,
        ));
    }
    all
}

/// Adds the figures of a record (PNG and SVG) and their data (CSV) to `files`, in `folder`.
pub fn stage_figure_files(
    figures: &[AxisFigures],
    folder: &Path,
    files: &mut FileSet,
) -> Result<(), ReportError> {
    for (stem, _, figure) in record_figures(figures) {
        crate::plot::stage(&figure, &folder.join(stem), files)?;
    }
    for (name, table) in figure_tables(figures) {
        let path = folder.join(name);
        files
            .add(&path, table.as_bytes())
            .map_err(|error| ReportError::Write {
                path: error.path,
                source: error.source,
            })?;
    }
    Ok(())
}

#[derive(Serialize)]
struct AxisColumnView {
    name: String,
}

#[derive(Serialize)]
struct RowView {
    label: &'static str,
    values: Vec<String>,
}

#[derive(Serialize)]
struct FigureView {
    caption: String,
    data: String,
}

#[derive(Serialize)]
struct SectionView {
    title: String,
    metadata: Vec<(String, String)>,
    /// a_w per axis x, y, z for the overview ("-" where absent).
    overview_a_w: Vec<String>,
    source: String,
    samples: usize,
    rate: String,
    duration: String,
    hours: String,
    caveat: Option<String>,
    warnings: Vec<String>,
    axes: Vec<AxisColumnView>,
    rows: Vec<RowView>,
    a_v_health: String,
    a_v_comfort: String,
    comfort: String,
    a8: String,
    dominant: String,
    a8_verdict: String,
    a8_class: &'static str,
    vdv: String,
    vdv_verdict: String,
    vdv_class: &'static str,
    to_action: String,
    to_limit: String,
    vdv_to_action: String,
    vdv_to_limit: String,
    verdict: String,
    zone: String,
    figures: Vec<FigureView>,
    /// Per axis: (axis, SEAT %).
    seat: Vec<(String, String)>,
}

#[derive(Serialize)]
struct TaskView {
    name: String,
    source: String,
    hours: String,
    values: Vec<String>,
}

#[derive(Serialize)]
struct DailyView {
    task_count: usize,
    hours: String,
    caveats: Vec<String>,
    axes: Vec<String>,
    tasks: Vec<TaskView>,
    totals: Vec<String>,
    a8: String,
    a8_axis: String,
    a8_verdict: String,
    a8_class: &'static str,
    vdv: String,
    vdv_axis: String,
    vdv_verdict: String,
    vdv_class: &'static str,
    equivalent: String,
    to_action: String,
    to_limit: String,
    vdv_to_action: String,
    vdv_to_limit: String,
    verdict: String,
    zone: String,
}

fn verdict_class(verdict: EuVerdict) -> &'static str {
    match verdict {
        EuVerdict::BelowActionValue => "verdict-below",
        EuVerdict::AboveActionValue => "verdict-action",
        EuVerdict::AboveLimitValue => "verdict-limit",
    }
}

/// `values` at one precision of `digits` significant digits for the largest, "–" where
/// there is none: a row or a column of a table.
fn present_at_one_precision(values: &[Option<f64>], digits: usize) -> Vec<String> {
    let present: Vec<f64> = values.iter().flatten().copied().collect();
    let mut written = crate::number_format::at_one_precision(&present, digits).into_iter();
    values
        .iter()
        .map(|value| match value {
            Some(_) => written.next().unwrap_or_default(),
            None => "–".to_string(),
        })
        .collect()
}

fn value(number: f64) -> String {
    significant(number, 4)
}

fn png_data(figure: &Figure) -> Result<String, ReportError> {
    let png = crate::plot::png_bytes(figure)?;
    Ok(format!(
        "data:image/png;base64,{}",
        base64::engine::general_purpose::STANDARD.encode(png)
    ))
}

fn section_view(section: &RecordSection) -> Result<SectionView, ReportError> {
    let assessment = section.assessment;
    let names: Vec<&String> = assessment.axes.keys().collect();
    let per_axis = |value_of: &dyn Fn(&str) -> String| -> Vec<String> {
        names.iter().map(|axis| value_of(axis)).collect()
    };
    let summary = |axis: &str| &assessment.axes[axis];
    let exposure = |axis: &str| assessment.exposures[axis];
    let mut warnings = assessment.warnings.clone();
    let record_s = section.shape.samples as f64 / section.shape.sample_rate_hz;
    let day_s = assessment.exposure_hours * 3600.0;
    if day_s > EXTRAPOLATION_WARNING_RATIO * record_s {
        warnings.push(format!(
            "The record's {} s stand for {} h a day, {} times its length: A(8) and the VDV \
             assume the rest of the day is like it. A longer record, or records of the \
             day's other conditions as tasks, narrows that assumption.",
            significant(record_s, 3),
            hours(assessment.exposure_hours),
            significant(day_s / record_s, 2)
        ));
    }
    let flagged = |flag: &dyn Fn(&crate::iso2631::AxisSummary) -> bool| -> Vec<String> {
        names
            .iter()
            .filter(|axis| flag(summary(axis)))
            .map(|axis| axis.to_string())
            .collect()
    };
    let crest = flagged(&|summary| summary.crest_factor_exceeded);
    if !crest.is_empty() {
        warnings.push(format!(
            "Axis {}: the crest factor is above 9: the r.m.s. method underestimates shocks; \
             ISO 2631-1 6.3 calls for the running r.m.s. (MTVV) and the fourth-power vibration \
             dose value (VDV), given below.",
            crest.join(", ")
        ));
    }
    let ratios = flagged(&|summary| {
        !summary.crest_factor_exceeded
            && (summary.mtvv_ratio_exceeded || summary.vdv_ratio_exceeded)
    });
    if !ratios.is_empty() {
        warnings.push(format!(
            "Axis {}: MTVV/a_w above 1.5 or VDV/(a_w·T^¼) above 1.75: ISO 2631-1 6.3.3 asks for \
             the additional methods (MTVV, VDV) to be reported with the basic one.",
            ratios.join(", ")
        ));
    }
    // A quantity's values across the axes at one precision (0.1050 beside 0.3500), "–" where
    // an axis has none.
    let numbers = |value_of: &dyn Fn(&str) -> Option<f64>, digits: usize| -> Vec<String> {
        let values: Vec<Option<f64>> = names.iter().map(|axis| value_of(axis)).collect();
        present_at_one_precision(&values, digits)
    };
    let rows = vec![
        RowView {
            label: "source",
            values: per_axis(&|axis| assessment.sources[axis].clone()),
        },
        RowView {
            label: "read in",
            values: per_axis(&|axis| {
                assessment
                    .units
                    .get(axis)
                    .map_or_else(|| "-".to_string(), |unit| unit.describe())
            }),
        },
        RowView {
            label: "frequency weighting",
            values: per_axis(&|axis| summary(axis).weighting.to_string()),
        },
        RowView {
            label: "mean (m/s²)",
            values: numbers(&|axis| Some(summary(axis).mean), 4),
        },
        RowView {
            label: "unweighted r.m.s. about the mean (m/s²)",
            values: numbers(&|axis| Some(summary(axis).rms), 4),
        },
        RowView {
            label: "weighted r.m.s. a<sub>w</sub> (m/s²)",
            values: numbers(&|axis| Some(summary(axis).a_w), 4),
        },
        RowView {
            label: "factor k",
            values: numbers(&|axis| Some(exposure(axis).k), 3),
        },
        RowView {
            label: "k·a<sub>w</sub> (m/s²)",
            values: numbers(&|axis| Some(exposure(axis).k_a_w), 4),
        },
        RowView {
            label: "partial A(8) (m/s²)",
            values: numbers(&|axis| Some(exposure(axis).partial_a8), 4),
        },
        RowView {
            label: "MTVV, 1 s running r.m.s. (m/s²)",
            values: numbers(&|axis| Some(summary(axis).mtvv), 4),
        },
        RowView {
            label: "VDV of the record (m/s<sup>1.75</sup>)",
            values: numbers(&|axis| Some(summary(axis).vdv), 4),
        },
        RowView {
            label: "k·VDV for the day (m/s<sup>1.75</sup>)",
            values: numbers(&|axis| Some(exposure(axis).vdv_exposure), 4),
        },
        RowView {
            label: "weighted peak (m/s²)",
            values: numbers(&|axis| Some(summary(axis).peak), 4),
        },
        RowView {
            label: "crest factor (above 9: additional methods)",
            values: numbers(&|axis| summary(axis).crest_factor, 3),
        },
        RowView {
            label: "MTVV / a<sub>w</sub> (above 1.5: additional methods)",
            values: numbers(&|axis| summary(axis).mtvv_ratio, 3),
        },
        RowView {
            label: "VDV / (a<sub>w</sub>·T<sup>¼</sup>) (above 1.75: additional methods)",
            values: numbers(&|axis| summary(axis).vdv_ratio, 3),
        },
    ];
    let daily = |hours: Option<f64>| hours.map_or("never".into(), duration_h);
    let mut figures = match section.figures {
        None => Vec::new(),
        Some(figures) => record_figures(figures)
            .into_iter()
            .map(|(_, caption, figure)| {
                Ok(FigureView {
                    caption,
                    data: png_data(&figure)?,
                })
            })
            .collect::<Result<Vec<_>, ReportError>>()?,
    };
    if let Some(transmissibility) = section.transmissibility {
        let figure = transmissibility.figure();
        if !figure.charts.is_empty() {
            figures.push(FigureView {
                caption: "Seat transmissibility over the floor (ISO 10326-1)".into(),
                data: png_data(&figure)?,
            });
        }
    }
    Ok(SectionView {
        seat: section
            .transmissibility
            .map(|transmissibility| {
                transmissibility
                    .axes
                    .iter()
                    .map(|(axis, values)| (axis.clone(), format!("{:.1} %", values.seat_percent)))
                    .collect()
            })
            .unwrap_or_default(),
        title: section.title.clone(),
        metadata: section.metadata.clone(),
        overview_a_w: ["x", "y", "z"]
            .iter()
            .map(|axis| {
                assessment
                    .axes
                    .get(*axis)
                    .map_or_else(|| "-".to_string(), |summary| value(summary.a_w))
            })
            .collect(),
        source: section.source.clone(),
        samples: section.shape.samples,
        rate: significant(section.shape.sample_rate_hz, 6),
        duration: significant(
            section.shape.samples as f64 / section.shape.sample_rate_hz,
            6,
        ),
        hours: hours(assessment.exposure_hours),
        caveat: assessment.caveat.clone(),
        warnings,
        axes: names
            .iter()
            .map(|name| AxisColumnView {
                name: name.to_string(),
            })
            .collect(),
        rows,
        a_v_health: value(assessment.a_v_health),
        a_v_comfort: value(assessment.a_v_comfort),
        comfort: assessment.comfort.clone(),
        a8: value(assessment.a8),
        dominant: assessment.dominant_axis.to_string(),
        a8_verdict: verdict_text(assessment.a8_verdict, Measure::A8),
        a8_class: verdict_class(assessment.a8_verdict),
        vdv: value(assessment.vdv_exposure),
        vdv_verdict: verdict_text(assessment.vdv_verdict, Measure::Vdv),
        vdv_class: verdict_class(assessment.vdv_verdict),
        to_action: daily(assessment.hours_to_action),
        to_limit: daily(assessment.hours_to_limit),
        vdv_to_action: daily(assessment.hours_to_vdv_action),
        vdv_to_limit: daily(assessment.hours_to_vdv_limit),
        verdict: assessment.verdict.clone(),
        zone: assessment.health_guidance.text(),
        figures,
    })
}

fn daily_view(daily: &DailyExposureOfTasks) -> DailyView {
    let axes: Vec<String> = daily.a8_per_axis.keys().cloned().collect();
    let more = |hours: Option<f64>| match hours {
        Some(hours) if hours > 0.0 => format!("{} more", duration_h(hours)),
        other => crate::assess::daily_exposure::extra_time_text(other),
    };
    // Each column (an axis's A(8) or VDV, over the tasks and the day) at one precision;
    // its last value is the day's.
    let columns: Vec<Vec<String>> = axes
        .iter()
        .flat_map(|axis| {
            let a8: Vec<Option<f64>> = daily
                .tasks
                .iter()
                .map(|task| task.partial_a8.get(axis).copied())
                .chain([daily.a8_per_axis.get(axis).copied()])
                .collect();
            let vdv: Vec<Option<f64>> = daily
                .tasks
                .iter()
                .map(|task| task.vdv_exposure.get(axis).copied())
                .chain([daily.vdv_per_axis.get(axis).copied()])
                .collect();
            [
                present_at_one_precision(&a8, 4),
                present_at_one_precision(&vdv, 4),
            ]
        })
        .collect();
    let row = |index: usize| -> Vec<String> {
        columns.iter().map(|column| column[index].clone()).collect()
    };
    DailyView {
        task_count: daily.tasks.len(),
        hours: hours(daily.exposure_hours),
        caveats: daily.caveats.clone(),
        tasks: daily
            .tasks
            .iter()
            .enumerate()
            .map(|(index, task)| TaskView {
                name: task.name.clone(),
                source: task.source.clone(),
                hours: hours(task.hours),
                values: row(index),
            })
            .collect(),
        totals: row(daily.tasks.len()),
        axes,
        a8: value(daily.a8),
        a8_axis: daily.a8_axis.to_string(),
        a8_verdict: verdict_text(daily.a8_verdict, Measure::A8),
        a8_class: verdict_class(daily.a8_verdict),
        vdv: value(daily.vdv),
        vdv_axis: daily.vdv_axis.to_string(),
        vdv_verdict: verdict_text(daily.vdv_verdict, Measure::Vdv),
        vdv_class: verdict_class(daily.vdv_verdict),
        equivalent: value(daily.equivalent_k_a_w),
        to_action: more(daily.hours_to_action),
        to_limit: more(daily.hours_to_limit),
        vdv_to_action: more(daily.hours_to_vdv_action),
        vdv_to_limit: more(daily.hours_to_vdv_limit),
        verdict: daily.verdict.clone(),
        zone: daily.health_guidance.text(),
    }
}

/// The report as one self-contained HTML page.
pub fn render_html(
    title: &str,
    sections: &[RecordSection],
    daily: Option<&DailyExposureOfTasks>,
    origin: &ReportOrigin,
) -> Result<String, ReportError> {
    let mut environment = minijinja::Environment::new();
    environment.add_template("exposure_report.html", TEMPLATE)?;
    let sections = sections
        .iter()
        .map(section_view)
        .collect::<Result<Vec<_>, _>>()?;
    let page = environment
        .get_template("exposure_report.html")?
        .render(minijinja::context! {
            title => title,
            overview => sections.len() > 1 && daily.is_none(),
            sections => sections,
            daily => daily.map(daily_view),
            origin => origin,
        })?;
    Ok(page)
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_time_is_written_as_its_utc_date() {
        assert_eq!(super::utc_text(0), "1970-01-01 00:00 UTC");
        assert_eq!(super::utc_text(951_868_740), "2000-02-29 23:59 UTC");
        assert_eq!(super::utc_text(1_797_547_200), "2026-12-17 22:40 UTC");
    }
}
