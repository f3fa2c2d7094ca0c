//! `harness spectrum`: the frequency analysis of section IV.B on a simulated or measured
//! acceleration record.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use harness_core::analysis::spectral::{
    analyse, PeakExplanations, SpectralOptions, SpectralReport,
};
use harness_core::fmu::{Assignment, Experiment};
use harness_paper::model::PaperModel;

#[derive(Debug, Args)]
#[command(
    about = "Spectrum of an acceleration record: Butterworth low-pass, FFT, Welch PSD, dominant peaks, weighted band energy",
    after_help = "Examples:\n  harness spectrum --set k2=5000 --out spectrum\n  \
                  harness spectrum --csv seat.csv --time-column t --column az\n\n\
                  On the paper's model each dominant peak is explained by the terrain forcing frequency V/λ \
                  or by a damped natural frequency from an eigen-analysis of M, C and K."
)]
pub struct SpectrumArguments {
    /// The FMU to simulate, or whose parameters explain the peaks of a CSV record
    /// (default: dist/SeatHarvester.fmu).
    fmu: Option<PathBuf>,
    /// Analyse this CSV record instead of simulating.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// The CSV's time column (by default the column called time, t, Zeit, temps, tiempo…,
    /// in any case).
    #[arg(long, default_value = harness_core::record::DEFAULT_TIME_COLUMN)]
    time_column: String,
    /// The CSV's sampling rate, Hz, when it has no usable time column.
    #[arg(long, value_name = "HZ")]
    rate: Option<f64>,
    /// The unit of the CSV's column when the file gives none (m/s2, g, mg, mm/s2, …).
    #[arg(long)]
    unit: Option<String>,
    /// The CSV's acceleration column.
    #[arg(long)]
    column: Option<String>,
    /// The axis of the record (x, y or z): sets the weighting, Wd for x and y, Wk for z.
    #[arg(long, default_value = "z")]
    axis: harness_core::iso2631::Axis,
    /// The weighting of the record, when not the axis's (wk, wd, wf, wc, we, wj, wb).
    #[arg(long)]
    weighting: Option<harness_core::iso2631::Weighting>,
    /// Set a parameter of the FMU: NAME=VALUE (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// The FMU output to analyse (default: the one the FMU marks for rating).
    #[arg(long)]
    output: Option<String>,
    /// Simulated time, s.
    #[arg(long, default_value_t = 10.0)]
    stop: f64,
    /// Communication step, s.
    #[arg(long, default_value_t = 0.002)]
    step: f64,
    /// Cut-off of the fourth-order Butterworth low-pass, Hz.
    #[arg(long, default_value_t = 30.0)]
    cutoff: f64,
    /// Welch segment length, samples (default: 1024 for a simulation, as the paper's
    /// analysis; for a CSV record about 10 s, a resolution of 0.1 Hz, at most a quarter of
    /// the record; either longer where the FMU's lowest mode needs a resolution of half its
    /// frequency, up to half the record).
    #[arg(long)]
    segment: Option<usize>,
    /// Number of dominant peaks.
    #[arg(long, default_value_t = 6)]
    peaks: usize,
    /// Write spectrum.png/.svg and spectrum.json into this folder.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    pub limits: super::LimitArguments,
}

/// What explains the peaks: the paper's model behind the FMU, if it has the paper's
/// variables; nothing otherwise.
fn explanations(fmu: &harness_core::fmu::Fmu, assignments: &[Assignment]) -> PeakExplanations {
    PaperModel::from_assignments(&fmu.info, assignments)
        .map(|model| model.peak_explanations())
        .unwrap_or_default()
}

pub fn run(arguments: SpectrumArguments) -> Result<()> {
    let limits = &arguments.limits.limits();
    let mut options = SpectralOptions {
        cutoff_hz: arguments.cutoff,
        segment_length: arguments.segment.unwrap_or(1024),
        peaks: arguments.peaks,
        weighting: arguments
            .weighting
            .unwrap_or_else(|| arguments.axis.seated_weighting()),
        ..SpectralOptions::default()
    };
    let (samples, sample_rate_hz, model, title) = if let Some(csv) = &arguments.csv {
        let column = arguments.column.clone().ok_or_else(|| {
            super::WrongArgument("give the acceleration column with --column".into())
        })?;
        let record = harness_core::record::read_csv_with(
            csv,
            &harness_core::record::ReadOptions {
                time_column: arguments.time_column.clone(),
                sample_rate_hz: arguments.rate,
                unit: arguments.unit.clone(),
            },
            std::slice::from_ref(&column),
        )?;
        let model = match &arguments.fmu {
            Some(path) => {
                let fmu = harness_core::fmu::open_with(path, limits)?;
                let assignments = Assignment::parse_all(&fmu.info, &arguments.set)?;
                explanations(&fmu, &assignments)
            }
            None => PeakExplanations::default(),
        };
        let samples = record.values.into_iter().next().unwrap_or_default();
        (
            samples,
            record.sample_rate_hz,
            model,
            // The file's name, not its whole path, in the figure's title.
            format!(
                "{} column {column}",
                csv.file_name().map_or_else(
                    || csv.display().to_string(),
                    |name| name.to_string_lossy().into_owned()
                )
            ),
        )
    } else {
        if arguments.column.is_some() {
            super::wrong_argument!(
                "--column goes with --csv; for an FMU choose the variable with --output"
            );
        }
        let path = super::fmu_path(arguments.fmu.clone())?;
        let fmu = harness_core::fmu::open_with(&path, limits)?;
        let assignments = Assignment::parse_all(&fmu.info, &arguments.set)?;
        let output = super::chosen_output(arguments.output.as_deref(), &fmu.info, "analyse")?;
        let experiment = Experiment::new(0.0, arguments.stop, arguments.step)?;
        let trace = harness_core::fmu::simulate(
            &fmu,
            &assignments,
            &experiment,
            std::slice::from_ref(&output),
        )?;
        super::print_fmu_warnings(&trace.warnings, None);
        let samples = trace.column(&output).unwrap_or_default().to_vec();
        (
            samples,
            1.0 / arguments.step,
            explanations(&fmu, &assignments),
            output,
        )
    };
    if arguments.segment.is_none() {
        // The paper's 1024 samples for a simulation, about 10 s for a record; longer where
        // the lowest mode needs it and the record allows.
        let shortest = if arguments.csv.is_some() {
            harness_core::assess::figures::segment_length(sample_rate_hz, samples.len())
        } else {
            1024
        };
        options.segment_length = harness_core::analysis::spectral::segment_for_modes(
            sample_rate_hz,
            samples.len(),
            &model,
            shortest,
        );
    }
    let report = analyse(&samples, sample_rate_hz, &options, &model)?;
    write(&report, &title, arguments.out.as_deref())?;
    if arguments.json {
        return super::print_json(&report);
    }
    print!("{}", report.to_text());
    if let Some(out) = &arguments.out {
        println!(
            "Wrote {0}/spectrum.png/.svg and {0}/spectrum.json",
            out.display()
        );
    }
    Ok(())
}

/// spectrum.json and spectrum.png/.svg into `out`, when given, written together atomically.
pub fn write(report: &SpectralReport, title: &str, out: Option<&std::path::Path>) -> Result<()> {
    if let Some(out) = out {
        std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
        let mut files = harness_core::atomic_files::FileSet::new();
        files.add(
            &out.join("spectrum.json"),
            serde_json::to_string_pretty(report)?.as_bytes(),
        )?;
        harness_core::plot::stage(&report.figure(title), &out.join("spectrum"), &mut files)?;
        files.commit()?;
    }
    Ok(())
}
