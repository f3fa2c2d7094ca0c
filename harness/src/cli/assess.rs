//! `harness assess`: the ISO 2631-1 evaluation of a measured or exported CSV record.

use std::path::PathBuf;

use anyhow::{bail, Result};
use clap::Args;
use harness_core::assessment::{assess_csv, AxisColumn};
use harness_core::iso2631::{Axis, Weighting};

#[derive(Debug, Args)]
#[command(
    about = "Rate a measured or exported acceleration record (CSV) by ISO 2631-1",
    after_help = "Examples:\n  harness assess seat.csv --time-column t --columns ax,ay,az\n  \
                  harness assess run.csv --columns seat_acceleration --axes z --hours 6 --json\n\n\
                  The record must be sampled at a fixed rate, with a header line; one to three \
                  acceleration columns. The layout is found from the file: comma, semicolon or tab \
                  delimited, a decimal comma, a metadata preamble before the header, a units row \
                  under it; each column's unit from the header (X [g], az (m/s^2)) or the units row, \
                  converted to m/s2 (a unit not known is refused; --unit for files that give none). Axes default to z for one column and x,y,z for three; \
                  each axis is weighted as ISO 2631-1 prescribes for a seated person (Wd for x and y, \
                  Wk for z) unless --weightings says otherwise."
)]
pub struct AssessArguments {
    /// The CSV file.
    csv: PathBuf,
    /// The name of the time column (its unit from the file, else s).
    #[arg(long, default_value = "time")]
    time_column: String,
    /// The sampling rate, Hz, for a file with no usable time column (the time column is then
    /// not read).
    #[arg(long, value_name = "HZ")]
    rate: Option<f64>,
    /// The unit of the acceleration columns whose file gives none: m/s2 (default), g, mg,
    /// mm/s2, cm/s2, ft/s2, in/s2.
    #[arg(long)]
    unit: Option<String>,
    /// The acceleration columns, comma-separated.
    #[arg(long, value_delimiter = ',', required = true, value_name = "NAMES")]
    columns: Vec<String>,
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
    /// Exit with 3 when the daily exposure is above an EU action value (A(8) 0.5 m/s² or
    /// VDV 9.1 m/s^1.75) and 4 when above a limit value (1.15 m/s², 21 m/s^1.75), for batch
    /// scripts (0 below both, 1 on an error).
    #[arg(long)]
    exit_code: bool,
}

pub fn run(arguments: AssessArguments) -> Result<()> {
    let axes = match (arguments.axes.len(), arguments.columns.len()) {
        (0, 1) => vec![Axis::Z],
        (0, 3) => vec![Axis::X, Axis::Y, Axis::Z],
        (0, count) => {
            bail!("{count} columns: say which axis each is with --axes (for example --axes x,z)")
        }
        (given, count) if given != count => bail!("{count} columns but {given} axes in --axes"),
        _ => arguments.axes.clone(),
    };
    for (index, axis) in axes.iter().enumerate() {
        if axes[..index].contains(axis) {
            bail!("axis {axis} is given twice in --axes");
        }
    }
    if !arguments.weightings.is_empty() && arguments.weightings.len() != arguments.columns.len() {
        bail!(
            "{} columns but {} weightings in --weightings",
            arguments.columns.len(),
            arguments.weightings.len()
        );
    }
    // Read twice, in constant memory: a record of any length can be rated.
    let columns: Vec<AxisColumn> = axes
        .iter()
        .enumerate()
        .map(|(index, &axis)| AxisColumn {
            axis,
            column: arguments.columns[index].clone(),
            weighting: arguments.weightings.get(index).copied(),
        })
        .collect();
    let options = arguments.evaluation.options();
    let (assessment, shape) = assess_csv(
        &arguments.csv,
        &harness_core::record::ReadOptions {
            time_column: arguments.time_column.clone(),
            sample_rate_hz: arguments.rate,
            unit: arguments.unit.clone(),
        },
        &columns,
        arguments.evaluation.hours,
        &options,
    )?;
    if arguments.json {
        super::print_json(&assessment)?;
    } else {
        println!(
            "{}: {} samples at {:.6} Hz ({:.3} s)",
            arguments.csv.display(),
            shape.samples,
            shape.sample_rate_hz,
            shape.duration_s()
        );
        print!("{}", assessment.to_text());
    }
    match (arguments.exit_code, exceeded(&assessment)) {
        (true, Some(code)) => Err(super::ExitWith(code).into()),
        _ => Ok(()),
    }
}

/// The exit code of `--exit-code` for an assessment: 4 above a limit value, 3 above an
/// action value (A(8) or the exposure VDV), `None` below both.
fn exceeded(assessment: &harness_core::assessment::Assessment) -> Option<u8> {
    use harness_core::iso2631::{
        EU_ACTION_VALUE_A8, EU_ACTION_VALUE_VDV, EU_LIMIT_VALUE_A8, EU_LIMIT_VALUE_VDV,
    };
    if assessment.a8 > EU_LIMIT_VALUE_A8 || assessment.vdv_exposure > EU_LIMIT_VALUE_VDV {
        Some(4)
    } else if assessment.a8 > EU_ACTION_VALUE_A8 || assessment.vdv_exposure > EU_ACTION_VALUE_VDV {
        Some(3)
    } else {
        None
    }
}
