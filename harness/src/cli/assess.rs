//! `harness assess`: the ISO 2631-1 evaluation of measured or exported records (CSV or WAV),
//! one or many, or the tasks of a working day combined into its daily exposure.

use harness_core::spreadsheet_text::spreadsheet_safe;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use clap::Args;
use harness_core::assess::assessment::{assess_source, Assessment, AxisColumn, SourceAssessment};
use harness_core::assess::batch::{combine_day, exit_code, record_jobs, Job};
use harness_core::assess::daily_exposure::DailyExposureOfTasks;
use harness_core::assess::report::{render_html, stage_figure_files, RecordSection};
use harness_core::assess::transmissibility::SeatTransmissibility;
use harness_core::atomic_files::FileSet;
use harness_core::iso2631::{Axis, Weighting};
use harness_core::record::source::RecordSource;
use harness_core::record::wav::{is_wav, WavOptions};
use harness_core::record::ReadOptions;
use serde::Serialize;

#[derive(Debug, Args)]
#[command(
    about = "Rate measured or exported acceleration records (CSV or WAV) by ISO 2631-1",
    after_help = "Examples:\n  harness assess seat.csv --time-column t --columns ax,ay,az\n  \
                  harness assess run.csv --columns seat_acceleration --axes z --hours 6 --json\n  \
                  harness assess records/ --columns X,Y,Z --summary summary.csv\n  \
                  harness assess meter.wav --calibration 98.07 --axes x,y,z --report day.html\n  \
                  harness assess --columns X,Y,Z --task 'field=field.csv:5' --task 'road=road.csv:1.5' \
                  --report day.html\n\n\
                  A record must be sampled at a fixed rate; one to three acceleration columns. A CSV's \
                  layout is found from the file: comma, semicolon or tab delimited, a decimal comma, a \
                  metadata preamble before the header, a units row under it; each column's unit from \
                  the header (X [g], az (m/s^2)) or the units row, converted to m/s2 (a unit not known \
                  is refused; --unit for files that give none). A WAV file (.wav) has one channel per \
                  axis (--columns 1,2,3, the default) and needs --calibration. Axes default to z for \
                  one column and x,y,z for three; each axis is weighted as ISO 2631-1 prescribes for a \
                  seated person (Wd for x and y, Wk for z) unless --weightings says otherwise.\n\n\
                  Exit codes: 0 done; 1 an error (with many records: any record that could not be \
                  read, after the others were assessed); 2 a wrong argument (for one record, also a \
                  column or channel it lacks); with --exit-code, 3 above an EU action value \
                  and 4 above a limit value (the highest over the records or the day)."
)]
pub struct AssessArguments {
    /// The records: CSV or WAV files, or folders (their .csv and .wav files, in name order).
    records: Vec<PathBuf>,
    /// A task of the working day, NAME=FILE:HOURS (repeat it): each record is assessed for
    /// its hours and the tasks are combined into the daily A(8) and VDV. A task recorded by
    /// another meter names its own columns after the hours, NAME=FILE:HOURS:COLUMNS
    /// (comma-separated, in place of --columns).
    #[arg(long = "task", value_name = "NAME=FILE:HOURS[:COLUMNS]", value_parser = parse_task)]
    tasks: Vec<TaskArgument>,
    /// The name of the time column of a CSV (its unit from the file, else s); by default the
    /// column called time, t, Zeit, temps, tiempo, tempo, tid or czas, in any case.
    #[arg(long, default_value = "time")]
    time_column: String,
    /// The sampling rate, Hz, for a CSV with no usable time column (the time column is then
    /// not read).
    #[arg(long, value_name = "HZ")]
    rate: Option<f64>,
    /// The unit of the acceleration columns whose file gives none, and of --calibration:
    /// m/s2 (default), g, mg, mm/s2, cm/s2, ft/s2, in/s2.
    #[arg(long)]
    unit: Option<String>,
    /// The acceleration columns (CSV) or channels (WAV: 1, 2, 3), comma-separated; for a WAV
    /// file, every channel when not given.
    #[arg(long, value_delimiter = ',', value_name = "NAMES")]
    columns: Vec<String>,
    /// For WAV files: the acceleration at digital full scale (in --unit, m/s2 by default),
    /// one for every channel or one per channel, comma-separated, as the meter's export
    /// states it.
    #[arg(long, value_delimiter = ',', value_name = "FULL_SCALE")]
    calibration: Vec<f64>,
    /// The axis of each column, comma-separated (x, y, z).
    #[arg(long, value_delimiter = ',', value_name = "AXES")]
    axes: Vec<Axis>,
    /// The weighting of each column, comma-separated (wk, wd, wf, wc, we, wj, wb).
    #[arg(long, value_delimiter = ',', value_name = "WEIGHTINGS")]
    weightings: Vec<Weighting>,
    #[command(flatten)]
    evaluation: super::EvaluationArguments,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
    /// Write a summary CSV, one row per record (or task), to this file.
    #[arg(long, value_name = "FILE")]
    summary: Option<PathBuf>,
    /// Write the figures (time history with running r.m.s., one-third-octave bands,
    /// spectra; PNG and SVG) and their data (CSV) to this folder (one sub-folder per record
    /// when there are several).
    #[arg(long, value_name = "FOLDER")]
    plot: Option<PathBuf>,
    /// Write the exposure report, a self-contained HTML page with the tables and figures.
    #[arg(long, value_name = "FILE")]
    report: Option<PathBuf>,
    /// A floor record taken with the seat record (same layout, rate and time): adds the seat
    /// effective amplitude transmissibility (SEAT %, ISO 10326-1) and the transmissibility
    /// spectrum. One seat record only.
    #[arg(long, value_name = "FILE")]
    floor: Option<PathBuf>,
    /// The floor record's columns, when not those of --columns (same axes, in order).
    #[arg(long, value_delimiter = ',', value_name = "NAMES")]
    floor_columns: Vec<String>,
    /// Exit with 3 when the daily exposure is above an EU action value (A(8) 0.5 m/s² or
    /// VDV 9.1 m/s^1.75) and 4 when above a limit value (1.15 m/s², 21 m/s^1.75), for batch
    /// scripts (0 below both, 1 on an error).
    #[arg(long)]
    exit_code: bool,
}

#[derive(Debug, Clone)]
struct TaskArgument {
    name: String,
    file: PathBuf,
    hours: f64,
    /// The task's own columns (empty: those of --columns).
    columns: Vec<String>,
}

/// `NAME=FILE:HOURS` or `NAME=FILE:HOURS:COLUMNS`; the file may itself hold `:` or `=` (the
/// name ends at the first `=`). The last `:`-field is the columns when the one before it is a
/// number and it is not (a CSV's column names), or it is a number too and the file is a WAV
/// (its channels); else it is the hours.
fn parse_task(text: &str) -> Result<TaskArgument, String> {
    let usage = || {
        format!(
            "\"{text}\" is not a task: write NAME=FILE:HOURS or NAME=FILE:HOURS:COLUMNS, \
             e.g. field=field.csv:5 or road=road.csv:1.5:ax,ay,az"
        )
    };
    let (name, rest) = text.split_once('=').ok_or_else(usage)?;
    let (before, last) = rest.rsplit_once(':').ok_or_else(usage)?;
    let is_number = |field: &str| field.trim().parse::<f64>().is_ok();
    let (file, hours, columns) = match before.rsplit_once(':') {
        Some((file, hours))
            if is_number(hours) && (!is_number(last) || is_wav(Path::new(file.trim()))) =>
        {
            let columns: Vec<String> = last.split(',').map(|c| c.trim().to_string()).collect();
            if columns.iter().any(String::is_empty) {
                return Err(format!(
                    "task \"{name}\": \"{last}\" is not a list of columns (comma-separated names)"
                ));
            }
            (file, hours, columns)
        }
        _ => (before, last, Vec::new()),
    };
    let hours: f64 = hours
        .trim()
        .parse()
        .map_err(|_| format!("task \"{name}\": \"{hours}\" is not a number of hours"))?;
    if !(hours.is_finite() && hours > 0.0 && hours <= 24.0) {
        return Err(format!(
            "task \"{name}\": {hours} h is not a daily duration: it must lie in (0, 24] hours"
        ));
    }
    if name.trim().is_empty() || file.trim().is_empty() {
        return Err(usage());
    }
    Ok(TaskArgument {
        name: name.trim().to_string(),
        file: PathBuf::from(file.trim()),
        hours,
        columns,
    })
}

/// What became of one record.
struct Outcome {
    job: Job,
    result: Result<SourceAssessment>,
}

/// Everything a run found, for the files and the printout.
#[derive(Clone, Copy)]
struct Results<'a> {
    outcomes: &'a [Outcome],
    daily: Option<&'a DailyExposureOfTasks>,
    transmissibility: Option<&'a SeatTransmissibility>,
    /// One record (not tasks): its error is the command's, its figures go straight into
    /// the --plot folder.
    single: bool,
}

/// The JSON of a run over several records or tasks.
#[derive(Serialize)]
struct ManyJson<'a> {
    records: Vec<RecordJson<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    daily: Option<&'a DailyExposureOfTasks>,
}

#[derive(Serialize)]
struct RecordJson<'a> {
    name: &'a str,
    file: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    assessment: Option<&'a Assessment>,
    #[serde(skip_serializing_if = "Option::is_none")]
    figures: Option<&'a [harness_core::assess::figures::AxisFigures]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
}

pub fn run(arguments: AssessArguments) -> Result<()> {
    if let Some(unit) = &arguments.unit {
        if harness_core::record::layout::acceleration_factor(unit).is_none() {
            super::wrong_argument!(
                "--unit {unit}: not a unit of acceleration (known: {})",
                harness_core::record::layout::KNOWN_ACCELERATION_UNITS
            );
        }
    }
    let jobs: Vec<Job> = match (arguments.records.is_empty(), arguments.tasks.is_empty()) {
        (true, true) => {
            super::wrong_argument!(
                "no record given: name CSV or WAV files, a folder, or --task NAME=FILE:HOURS"
            )
        }
        (false, false) => super::wrong_argument!(
            "give records or --task, not both: with --task, every record of the day is a task"
        ),
        (false, true) => record_jobs(&arguments.records, arguments.evaluation.hours)?,
        (true, false) => arguments
            .tasks
            .iter()
            .map(|task| Job {
                title: task.name.clone(),
                path: task.file.clone(),
                hours: task.hours,
                columns: task.columns.clone(),
            })
            .collect(),
    };
    let read = ReadOptions {
        time_column: arguments.time_column.clone(),
        sample_rate_hz: arguments.rate,
        unit: arguments.unit.clone(),
    };
    let wav = WavOptions {
        calibration: arguments.calibration.clone(),
        unit: arguments.unit.clone(),
    };
    let single = jobs.len() == 1 && arguments.tasks.is_empty();
    if arguments.floor.is_some() && !single {
        super::wrong_argument!(
            "--floor goes with one seat record, not with several records or tasks"
        );
    }
    let figures =
        arguments.plot.is_some() || arguments.report.is_some() || arguments.floor.is_some();
    let outcomes: Vec<Outcome> = jobs
        .into_iter()
        .map(|job| {
            let columns = if job.columns.is_empty() {
                &arguments.columns
            } else {
                &job.columns
            };
            let result = assess_one(&arguments, columns, &job, &read, &wav, figures);
            Outcome { job, result }
        })
        .collect();
    let outcomes = if single {
        // One record: its error is the command's.
        let mut outcomes = outcomes;
        match outcomes.pop() {
            Some(Outcome {
                result: Err(error), ..
            }) => return Err(error),
            one => one.into_iter().collect(),
        }
    } else {
        outcomes
    };
    let transmissibility = match &arguments.floor {
        None => None,
        Some(floor) => {
            let floor_job = Job {
                title: floor.display().to_string(),
                path: floor.clone(),
                hours: arguments.evaluation.hours,
                columns: Vec::new(),
            };
            let floor_columns = if arguments.floor_columns.is_empty() {
                &arguments.columns
            } else {
                &arguments.floor_columns
            };
            let floor_assessed =
                assess_one(&arguments, floor_columns, &floor_job, &read, &wav, true)
                    .with_context(|| format!("the floor record {}", floor.display()))?;
            let seat_job = &outcomes[0].job;
            let seat = outcomes[0].result.as_ref().expect("checked above");
            let seat_axes = axis_columns(&arguments, &arguments.columns, &seat_job.path)?;
            let floor_axes = axis_columns(&arguments, floor_columns, floor)?;
            let seat_source = RecordSource::for_path(&seat_job.path, &read, &wav);
            let floor_source = RecordSource::for_path(floor, &read, &wav);
            use harness_core::assess::transmissibility::{seat_transmissibility, TakenRecord};
            Some(seat_transmissibility(
                TakenRecord {
                    assessed: seat,
                    source: &seat_source,
                    axes: &seat_axes,
                },
                TakenRecord {
                    assessed: &floor_assessed,
                    source: &floor_source,
                    axes: &floor_axes,
                },
            )?)
        }
    };
    let failures: Vec<&Outcome> = outcomes
        .iter()
        .filter(|outcome| outcome.result.is_err())
        .collect();
    let daily = if arguments.tasks.is_empty() {
        None
    } else {
        let jobs: Vec<&Job> = outcomes.iter().map(|outcome| &outcome.job).collect();
        let results: Vec<_> = outcomes.iter().map(|outcome| &outcome.result).collect();
        Some(combine_day(&jobs, &results)?)
    };
    let results = Results {
        outcomes: &outcomes,
        daily: daily.as_ref(),
        transmissibility: transmissibility.as_ref(),
        single,
    };
    write_outputs(&arguments, &results)?;
    print_results(&arguments, &results)?;
    if !failures.is_empty() {
        bail!(
            "{} of {} records could not be assessed (each said why above)",
            failures.len(),
            outcomes.len()
        );
    }
    let code = match &daily {
        Some(daily) => exit_code(daily.a8_verdict, daily.vdv_verdict),
        None => outcomes
            .iter()
            .filter_map(|outcome| outcome.result.as_ref().ok())
            .filter_map(|assessed| {
                let assessment = &assessed.assessment;
                exit_code(assessment.a8_verdict, assessment.vdv_verdict)
            })
            .max(),
    };
    match (arguments.exit_code, code) {
        (true, Some(code)) => Err(super::ExitWith(code).into()),
        _ => Ok(()),
    }
}

/// The columns of a record, with their axes and weightings, checked against the options.
fn axis_columns(
    arguments: &AssessArguments,
    columns: &[String],
    path: &Path,
) -> Result<Vec<AxisColumn>> {
    let columns: Vec<String> = if columns.is_empty() {
        if !is_wav(path) {
            let names = harness_core::record::column_names(path);
            super::wrong_argument!(
                "--columns is required for a CSV record: name its acceleration columns{}",
                if names.is_empty() {
                    String::new()
                } else {
                    format!(" (its header has: {})", names.join(", "))
                }
            );
        }
        let channels = harness_core::record::wav::channel_count(path)?;
        (1..=channels).map(|channel| channel.to_string()).collect()
    } else {
        columns.to_vec()
    };
    let axes = match (arguments.axes.len(), columns.len()) {
        (0, 1) => vec![Axis::Z],
        (0, 3) => vec![Axis::X, Axis::Y, Axis::Z],
        (0, count) => {
            super::wrong_argument!(
                "{count} columns: say which axis each is with --axes (for example --axes x,z)"
            )
        }
        (given, count) if given != count => {
            super::wrong_argument!("{count} columns but {given} axes in --axes")
        }
        _ => arguments.axes.clone(),
    };
    for (index, axis) in axes.iter().enumerate() {
        if axes[..index].contains(axis) {
            super::wrong_argument!("axis {axis} is given twice in --axes");
        }
    }
    if !arguments.weightings.is_empty() && arguments.weightings.len() != columns.len() {
        super::wrong_argument!(
            "{} columns but {} weightings in --weightings",
            columns.len(),
            arguments.weightings.len()
        );
    }
    Ok(axes
        .iter()
        .enumerate()
        .map(|(index, &axis)| AxisColumn {
            axis,
            column: columns[index].clone(),
            weighting: arguments.weightings.get(index).copied(),
        })
        .collect())
}

fn assess_one(
    arguments: &AssessArguments,
    columns: &[String],
    job: &Job,
    read: &ReadOptions,
    wav: &WavOptions,
    figures: bool,
) -> Result<SourceAssessment> {
    let columns = axis_columns(arguments, columns, &job.path)
        .with_context(|| job.path.display().to_string())?;
    let source = RecordSource::for_path(&job.path, read, wav);
    // Read twice, in constant memory: a record of any length can be rated.
    Ok(assess_source(
        &source,
        &columns,
        job.hours,
        &arguments.evaluation.options(),
        figures,
    )?)
}

/// A file-system-safe folder name for a record's figures.
fn folder_name(title: &str) -> String {
    let name = Path::new(title)
        .file_stem()
        .map(|stem| stem.to_string_lossy().to_string())
        .unwrap_or_else(|| title.to_string());
    name.chars()
        .map(|c| {
            if c.is_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// The figure folders' names of records titled `titles`, in their order: each title's
/// [`folder_name`], with `-2`, `-3`, … after a name an earlier record already has, so that
/// two records whose names differ only in replaced characters never share a folder.
fn distinct_folder_names<'t>(titles: impl Iterator<Item = &'t str>) -> Vec<String> {
    let mut taken = std::collections::HashSet::new();
    titles
        .map(|title| {
            let base = folder_name(title);
            let mut name = base.clone();
            let mut number = 1;
            while !taken.insert(name.to_lowercase()) {
                number += 1;
                name = format!("{base}-{number}");
            }
            name
        })
        .collect()
}

/// The summary CSV, the figures and the report, all written together, atomically.
fn write_outputs(arguments: &AssessArguments, results: &Results) -> Result<()> {
    let Results {
        outcomes,
        daily,
        transmissibility,
        single,
    } = *results;
    let mut files = FileSet::new();
    for path in arguments.summary.iter().chain(&arguments.report) {
        if let Some(parent) = path
            .parent()
            .filter(|parent| !parent.as_os_str().is_empty())
        {
            std::fs::create_dir_all(parent)
                .with_context(|| format!("{}: cannot create the folder", parent.display()))?;
        }
    }
    if let Some(path) = &arguments.summary {
        files.add(path, summary_csv(outcomes)?.as_bytes())?;
    }
    if let Some(folder) = &arguments.plot {
        let names =
            distinct_folder_names(outcomes.iter().map(|outcome| outcome.job.title.as_str()));
        for (outcome, name) in outcomes.iter().zip(&names) {
            let Ok(assessed) = &outcome.result else {
                continue;
            };
            let Some(figures) = &assessed.figures else {
                continue;
            };
            let target = if single {
                folder.clone()
            } else {
                folder.join(name)
            };
            stage_figure_files(figures, &target, &mut files)?;
        }
        if let Some(transmissibility) = transmissibility {
            harness_core::plot::stage(
                &transmissibility.figure(),
                &folder.join("transmissibility"),
                &mut files,
            )?;
            files.add(
                &folder.join("transmissibility.json"),
                serde_json::to_string_pretty(transmissibility)?.as_bytes(),
            )?;
        }
    }
    if let Some(path) = &arguments.report {
        let sections: Vec<RecordSection> = outcomes
            .iter()
            .filter_map(|outcome| {
                let assessed = outcome.result.as_ref().ok()?;
                Some(RecordSection {
                    title: if daily.is_some() {
                        format!("Task {}", outcome.job.title)
                    } else {
                        outcome.job.title.clone()
                    },
                    source: outcome.job.path.display().to_string(),
                    shape: assessed.shape.clone(),
                    assessment: &assessed.assessment,
                    figures: assessed.figures.as_deref(),
                    transmissibility,
                    metadata: if is_wav(&outcome.job.path) {
                        Vec::new()
                    } else {
                        harness_core::record::preamble(&outcome.job.path, &arguments.columns)
                    },
                })
            })
            .collect();
        let title = match daily {
            Some(_) => "Whole-body vibration: daily exposure".to_string(),
            None if single => format!("Whole-body vibration: {}", outcomes[0].job.title),
            None => format!("Whole-body vibration: {} records", sections.len()),
        };
        let origin = harness_core::assess::report::ReportOrigin {
            tool: format!("harness {}", env!("CARGO_PKG_VERSION")),
            made: harness_core::assess::report::utc_text(
                std::time::SystemTime::now()
                    .duration_since(std::time::UNIX_EPOCH)
                    .map_or(0, |elapsed| elapsed.as_secs()),
            ),
        };
        files.add(
            path,
            render_html(&title, &sections, daily, &origin)?.as_bytes(),
        )?;
    }
    files.commit()?;
    Ok(())
}

/// One row per record: what it is, its numbers, or why it could not be read.
fn summary_csv(outcomes: &[Outcome]) -> Result<String> {
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record([
        "name",
        "file",
        "samples",
        "sample_rate_hz",
        "duration_s",
        "hours",
        "a_wx_m_s2",
        "a_wy_m_s2",
        "a_wz_m_s2",
        "a_v_m_s2",
        "a8_m_s2",
        "a8_axis",
        "a8_verdict",
        "vdv_exposure_m_s1.75",
        "vdv_verdict",
        "mtvv_max_m_s2",
        "crest_factor_above_9",
        "caveat",
        "units",
        "unit_warnings",
        "error",
    ])?;
    let safe = |text: String| spreadsheet_safe(&text).into_owned();
    for outcome in outcomes {
        let name = safe(outcome.job.title.clone());
        let file = safe(outcome.job.path.display().to_string());
        match &outcome.result {
            Err(error) => {
                let mut row = vec![name, file];
                row.extend(std::iter::repeat_n(String::new(), 18));
                row.push(safe(format!("{error:#}")));
                writer.write_record(&row)?;
            }
            Ok(assessed) => {
                let assessment = &assessed.assessment;
                let a_w = |axis: &str| {
                    assessment
                        .axes
                        .get(axis)
                        .map_or(String::new(), |summary| summary.a_w.to_string())
                };
                let mtvv = assessment
                    .axes
                    .values()
                    .map(|summary| summary.mtvv)
                    .fold(0.0, f64::max);
                let crest = assessment
                    .axes
                    .values()
                    .any(|summary| summary.crest_factor_exceeded);
                writer.write_record([
                    name,
                    file,
                    assessed.shape.samples.to_string(),
                    assessed.shape.sample_rate_hz.to_string(),
                    (assessed.shape.samples as f64 / assessed.shape.sample_rate_hz).to_string(),
                    assessment.exposure_hours.to_string(),
                    a_w("x"),
                    a_w("y"),
                    a_w("z"),
                    assessment.a_v_health.to_string(),
                    assessment.a8.to_string(),
                    assessment.dominant_axis.to_string(),
                    assessment.a8_verdict.to_string(),
                    assessment.vdv_exposure.to_string(),
                    assessment.vdv_verdict.to_string(),
                    mtvv.to_string(),
                    crest.to_string(),
                    safe(assessment.caveat.clone().unwrap_or_default()),
                    safe(
                        assessment
                            .units
                            .iter()
                            .map(|(axis, unit)| format!("{axis}: {}", unit.describe()))
                            .collect::<Vec<_>>()
                            .join("; "),
                    ),
                    safe(assessment.warnings.join(" ")),
                    String::new(),
                ])?;
            }
        }
    }
    Ok(String::from_utf8(writer.into_inner()?)?)
}

fn print_results(arguments: &AssessArguments, results: &Results) -> Result<()> {
    let (outcomes, daily) = (results.outcomes, results.daily);
    let (transmissibility, single) = (results.transmissibility, results.single);
    if arguments.json {
        if single {
            let assessed = outcomes[0].result.as_ref().expect("checked above");
            #[derive(Serialize)]
            struct SingleJson<'a> {
                #[serde(flatten)]
                assessment: &'a Assessment,
                #[serde(skip_serializing_if = "Option::is_none")]
                figures: Option<&'a [harness_core::assess::figures::AxisFigures]>,
                #[serde(skip_serializing_if = "Option::is_none")]
                transmissibility: Option<&'a SeatTransmissibility>,
            }
            return super::print_json(&SingleJson {
                assessment: &assessed.assessment,
                figures: assessed.figures.as_deref(),
                transmissibility,
            });
        }
        let records = outcomes
            .iter()
            .map(|outcome| RecordJson {
                name: &outcome.job.title,
                file: outcome.job.path.display().to_string(),
                assessment: outcome
                    .result
                    .as_ref()
                    .ok()
                    .map(|assessed| &assessed.assessment),
                figures: outcome
                    .result
                    .as_ref()
                    .ok()
                    .and_then(|assessed| assessed.figures.as_deref()),
                error: outcome
                    .result
                    .as_ref()
                    .err()
                    .map(|error| format!("{error:#}")),
            })
            .collect();
        return super::print_json(&ManyJson { records, daily });
    }
    for outcome in outcomes {
        match &outcome.result {
            Ok(assessed) => {
                let heading = if daily.is_some() {
                    format!(
                        "task {} ({} h): {}",
                        outcome.job.title,
                        harness_core::number_format::hours(outcome.job.hours),
                        outcome.job.path.display()
                    )
                } else {
                    outcome.job.path.display().to_string()
                };
                println!(
                    "{heading}: {} samples at {} Hz ({} s)",
                    assessed.shape.samples,
                    harness_core::number_format::significant(assessed.shape.sample_rate_hz, 6),
                    harness_core::number_format::significant(
                        assessed.shape.samples as f64 / assessed.shape.sample_rate_hz,
                        6
                    )
                );
                print!("{}", assessed.assessment.to_text());
            }
            // The error names the file.
            Err(error) => eprintln!("error: {error:#}"),
        }
        if outcomes.len() > 1 {
            println!();
        }
    }
    if let Some(daily) = daily {
        print!("{}", daily.to_text());
    }
    if let Some(transmissibility) = transmissibility {
        print!("{}", transmissibility.to_text());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn records_whose_names_differ_in_replaced_characters_get_folders_of_their_own() {
        let names = distinct_folder_names(
            [
                "day/a b.csv",
                "day/a_b.csv",
                "day/a?b.csv",
                "day/A_B.wav",
                "day/c.csv",
            ]
            .into_iter(),
        );
        assert_eq!(names, ["a_b", "a_b-2", "a_b-3", "A_B-4", "c"]);
    }

    #[test]
    fn tasks_are_name_file_hours() {
        let task = parse_task("field work=C:/data/field.csv:5.5").unwrap();
        assert_eq!(task.name, "field work");
        assert_eq!(task.file, PathBuf::from("C:/data/field.csv"));
        assert_eq!(task.hours, 5.5);
        assert!(parse_task("field.csv:5")
            .unwrap_err()
            .contains("NAME=FILE:HOURS"));
        assert!(parse_task("a=field.csv")
            .unwrap_err()
            .contains("NAME=FILE:HOURS"));
        assert!(parse_task("a=field.csv:x")
            .unwrap_err()
            .contains("not a number"));
        assert!(parse_task("a=field.csv:0").unwrap_err().contains("(0, 24]"));
        assert!(parse_task("a=field.csv:25")
            .unwrap_err()
            .contains("(0, 24]"));
        assert!(task.columns.is_empty());
    }

    #[test]
    fn a_task_from_another_meter_names_its_own_columns_after_the_hours() {
        let task = parse_task("road=C:/data/road:2.csv:1.5:ax, ay,az").unwrap();
        assert_eq!(task.file, PathBuf::from("C:/data/road:2.csv"));
        assert_eq!(task.hours, 1.5);
        assert_eq!(task.columns, ["ax", "ay", "az"]);
        let wav = parse_task("idle=idle.wav:0.5:3").unwrap();
        assert_eq!((wav.hours, wav.columns), (0.5, vec!["3".to_string()]));
        // Without columns, a file whose name ends in `:` and a number keeps it.
        let plain = parse_task("a=take:2:4").unwrap();
        assert_eq!((plain.file, plain.hours), (PathBuf::from("take:2"), 4.0));
        assert!(parse_task("a=field.csv:5:X,,Z")
            .unwrap_err()
            .contains("not a list of columns"));
        assert!(parse_task("a=field.csv:x:X")
            .unwrap_err()
            .contains("not a number"));
    }
}
