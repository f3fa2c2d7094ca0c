//! `harness calibrate`: the model fitted to a field campaign's records, or held-out runs
//! predicted by a fitted parameter file (`--validate`).

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use harness_core::atomic_files::FileSet;
use harness_core::fmu::Assignment;
use harness_core::optimize::parse_variable;
use harness_paper::calibration::campaign::read_campaign;
use harness_paper::calibration::fit::FitOptions;
use harness_paper::calibration::outcome::{calibrate, validate, CalibrationError};
use harness_paper::calibration::report::{
    calibration_text, figures, parameter_file, validation_text,
};

#[derive(Debug, Args)]
#[command(
    about = "Fit the model to a field campaign's seat and floor records, or predict held-out runs",
    after_help = "Example (the example campaign, made by scripts/make_example_campaign.py):\n  \
harness calibrate examples/campaign/CAMPAIGN.toml --fit k2=5000:40000 --fit c2=100:5000 \
--fit Lc=0.1:0.6 --out calibrated\n  \
harness calibrate --validate examples/campaign/HELD_OUT.toml --params calibrated/calibrated.ssv\n  \
harness guidance --params calibrated/calibrated.ssv\n\n\
The campaign file lists the runs: for each, name, seat (the seat-pad record), floor (the \
floor at the seat mounting) and optionally digging_unit (a second frame point), the speed \
(speed in m/s or speed_kmh) and optionally road_class (A to H). [records] says how records \
are read, as assess reads them (columns = [\"ax\", \"ay\", \"az\"] in x, y, z order, unit, \
time_column or rate, calibration for WAV files, range: the sensor's range in m/s2, noise: \
its noise in m/s2 r.m.s., taken out of the spectra); a run may override any of them (seat's columns, floor_columns, digging_unit_columns). [settings] \
holds the FMU parameters every run shares (model = \"full_vehicle\"; what is known of the \
machine).\n\n\
The fit matches, per run, the floor-to-seat transmissibility per axis (H1, weighted by its \
coherence) and the frame's one-third-octave band spectra, against the model's expected \
values in the frequency domain; each run's road roughness is fitted with them. The GA \
searches the bounds, Levenberg-Marquardt refines, and a bootstrap over 8 s record segments \
gives the 95 % intervals. Each run is then simulated at the fitted values on a road of its \
fitted roughness (the time-domain confirmation). Records at different sample rates are \
resampled to the slowest, records started at different moments aligned by cross-correlation \
(the lag reported), samples at the sensor's range or in drop-outs left out; a run that cannot \
be used is reported and the others are fitted.\n\n\
Writes into --out: calibrated.ssv (the fitted machine, for --params of simulate, optimize, \
study, guidance and cosim), calibration.json, calibration.txt and per run a figure \
(run_NN.png/.svg) of measured against fitted transmissibility and band spectra."
)]
pub struct CalibrateArguments {
    /// The campaign file (CAMPAIGN.toml); with --validate, the held-out runs' file.
    campaign: Option<PathBuf>,
    /// A parameter to fit and its bounds, NAME=LOW:HIGH (repeatable), e.g. k2=5000:40000.
    #[arg(long = "fit", value_name = "NAME=LOW:HIGH")]
    fit: Vec<String>,
    /// Predict the runs of this file (a campaign file) with the model of --params, and
    /// compare each seat axis's a_w.
    #[arg(long, value_name = "RUNS.toml")]
    validate: Option<PathBuf>,
    /// A parameter file (.ssv): the machine's known values (with --fit) or the fitted
    /// machine (with --validate).
    #[arg(long, value_name = "FILE.ssv")]
    params: Option<PathBuf>,
    /// Another parameter of every run, NAME=VALUE (repeatable), after the campaign's
    /// [settings] and --params.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// The .fmu file or unpacked FMU folder (default: dist/SeatHarvester.fmu).
    #[arg(long)]
    fmu: Option<PathBuf>,
    /// Seed of the GA and of the bootstrap.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Bootstrap samples for the intervals.
    #[arg(long, default_value_t = 100, value_name = "COUNT")]
    bootstrap: usize,
    /// Folder for the parameter file, the JSON, the text and the figures.
    #[arg(long, default_value = "calibrated", value_name = "DIR")]
    out: PathBuf,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    pub limits: super::LimitArguments,
}

/// Settings that give no model to fit are a wrong command line (exit 2); the rest is not.
fn wrong_settings(error: CalibrationError) -> anyhow::Error {
    match error {
        CalibrationError::Settings(message) => super::WrongArgument(message).into(),
        other => other.into(),
    }
}

pub fn run(arguments: CalibrateArguments) -> Result<()> {
    let limits = &arguments.limits.limits();
    let path = super::fmu_path(arguments.fmu.clone())?;
    let fmu = harness_core::fmu::open_with(&path, limits)?;
    let mut settings = Vec::new();
    if let Some(validate_path) = &arguments.validate {
        let Some(params) = &arguments.params else {
            super::wrong_argument!("--validate needs --params FILE.ssv, the fitted machine");
        };
        let runs = read_campaign(validate_path)?;
        settings.extend(
            runs.settings
                .iter()
                .map(|(name, value)| format!("{name}={value}")),
        );
        settings.extend(super::parameter_file_settings(params, limits)?);
        settings.extend(arguments.set.iter().cloned());
        Assignment::parse_all(&fmu.info, &settings)?;
        let validation = validate(&fmu, &runs, &settings).map_err(wrong_settings)?;
        if arguments.json {
            return super::print_json(&validation);
        }
        print!("{}", validation_text(&validation));
        return Ok(());
    }
    let Some(campaign_path) = &arguments.campaign else {
        super::wrong_argument!(
            "give the campaign file (CAMPAIGN.toml), or --validate RUNS.toml --params FILE.ssv"
        );
    };
    if arguments.fit.is_empty() {
        super::wrong_argument!(
            "name the parameters to fit with their bounds: --fit k2=5000:40000 --fit c2=100:5000"
        );
    }
    let variables = arguments
        .fit
        .iter()
        .map(|text| {
            parse_variable(text)
                .map_err(|error| super::WrongArgument(format!("--fit {text}: {error}")))
        })
        .collect::<Result<Vec<_>, _>>()?;
    for variable in &variables {
        let known = fmu
            .info
            .variable(variable.name())
            .is_some_and(|info| info.value_type == harness_core::fmu::ValueType::Real);
        if !known {
            super::wrong_argument!(
                "--fit {}: the FMU has no real parameter of that name",
                variable.name()
            );
        }
    }
    let campaign = read_campaign(campaign_path)?;
    settings.extend(
        campaign
            .settings
            .iter()
            .map(|(name, value)| format!("{name}={value}")),
    );
    if let Some(params) = &arguments.params {
        settings.extend(super::parameter_file_settings(params, limits)?);
    }
    settings.extend(arguments.set.iter().cloned());
    let options = FitOptions {
        seed: arguments.seed,
        bootstrap_samples: arguments.bootstrap,
        ..FitOptions::default()
    };
    Assignment::parse_all(&fmu.info, &settings)?;
    let calibration =
        calibrate(&fmu, &campaign, &settings, variables, options).map_err(wrong_settings)?;
    let mut files = FileSet::new();
    let out = &arguments.out;
    files.add(
        &out.join("calibrated.ssv"),
        parameter_file(&calibration).as_bytes(),
    )?;
    files.add(
        &out.join("calibration.json"),
        serde_json::to_string_pretty(&calibration)?.as_bytes(),
    )?;
    let text = calibration_text(&calibration);
    files.add(&out.join("calibration.txt"), text.as_bytes())?;
    for (name, figure) in figures(&calibration) {
        harness_core::plot::stage(&figure, &out.join(&name), &mut files)
            .with_context(|| format!("the figure {name}"))?;
    }
    files.commit()?;
    if arguments.json {
        return super::print_json(&calibration);
    }
    print!("{text}");
    println!(
        "Wrote {} (the fitted machine: --params for simulate, optimize, study, guidance, cosim), calibration.json, calibration.txt and the figures",
        out.join("calibrated.ssv").display()
    );
    Ok(())
}
