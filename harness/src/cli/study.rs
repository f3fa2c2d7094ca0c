//! `harness study`: the paper's section III cases, as a table and as its figures 3 and 4.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use harness_core::fmu::Experiment;
use harness_paper::study::{markdown_table, run_and_write_study};

#[derive(Debug, Args)]
#[command(
    about = "Run the paper's parameter study (Table II baseline, k2 and c2 variants, no suspension, optimum)",
    after_help = "Examples:\n  harness study --out study\n  harness study --set model=half_car --set road_class=D --out study-half-car\n\nWrites study.md, study.json, seat_displacement.png/.svg (Fig. 3) and optimum.png/.svg (Fig. 4)."
)]
pub struct StudyArguments {
    /// The .fmu file or unpacked FMU folder (default: dist/SeatHarvester.fmu).
    fmu: Option<PathBuf>,
    /// A parameter file (.ssv, as `calibrate` writes it): its values are set first, --set
    /// after them.
    #[arg(long, value_name = "FILE.ssv")]
    params: Option<PathBuf>,
    /// Set a parameter in every case before the case's own changes, NAME=VALUE (repeatable),
    /// e.g. model=half_car.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Simulated time, s.
    #[arg(long, default_value_t = 10.0)]
    stop: f64,
    /// Communication step, s.
    #[arg(long, default_value_t = 0.002)]
    step: f64,
    /// Folder for the table and the figures.
    #[arg(long, default_value = "study", value_name = "DIR")]
    out: PathBuf,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    pub limits: super::LimitArguments,
}

pub fn run(mut arguments: StudyArguments) -> Result<()> {
    let limits = &arguments.limits.limits();
    arguments.set =
        super::with_parameter_file(arguments.params.as_deref(), &arguments.set, limits)?;
    let path = super::fmu_path(arguments.fmu)?;
    let fmu = harness_core::fmu::open_with(&path, limits)?;
    let experiment = Experiment::new(0.0, arguments.stop, arguments.step)?;
    let common = arguments
        .set
        .iter()
        .map(|text| {
            let assignment = harness_core::fmu::Assignment::parse(&fmu.info, text)?;
            let value = match assignment.value {
                harness_core::fmu::Value::Real(value) => value,
                harness_core::fmu::Value::Integer(value) => f64::from(value),
                _ => super::wrong_argument!("--set {text}: the study sets numeric parameters only"),
            };
            Ok((assignment.name, value))
        })
        .collect::<Result<Vec<_>>>()?;
    let results = run_and_write_study(&fmu, &common, &experiment, &arguments.out)?;
    for result in &results {
        super::print_fmu_warnings(&result.warnings, Some(&result.case.name));
    }
    if arguments.json {
        return super::print_json(&results);
    }
    print!("{}", markdown_table(&results));
    println!(
        "Wrote {0}/study.md, {0}/study.json, {0}/seat_displacement.png/.svg (Fig. 3), {0}/optimum.png/.svg (Fig. 4)",
        arguments.out.display()
    );
    Ok(())
}
