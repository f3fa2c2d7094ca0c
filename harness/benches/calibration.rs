//! What a calibration costs, measured in one run against a baseline of the same run: the
//! fit of the example campaign (examples/campaign: three 30 s runs at 200 Hz, k2, c2 and Lc
//! fitted, 100 bootstrap samples), in the process and as a whole `harness calibrate`, against
//! the baseline of one 30 s simulation of the full vehicle through the packed FMU (what the
//! time-domain confirmation runs once per run, at four times the length).
//!
//! Run: `cargo xtask pack && cargo bench -p harness --bench calibration`.

use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use harness_core::fmu::{open, simulate, Assignment, Experiment};
use harness_core::optimize::parse_variable;
use harness_paper::calibration::campaign::read_campaign;
use harness_paper::calibration::fit::FitOptions;
use harness_paper::calibration::outcome::calibrate;

fn times(repetitions: usize, mut run: impl FnMut()) -> Vec<Duration> {
    run();
    (0..repetitions)
        .map(|_| {
            let start = Instant::now();
            run();
            start.elapsed()
        })
        .collect()
}

fn range(times: &[Duration]) -> (f64, f64) {
    let seconds: Vec<f64> = times.iter().map(Duration::as_secs_f64).collect();
    (
        seconds.iter().copied().fold(f64::INFINITY, f64::min),
        seconds.iter().copied().fold(0.0, f64::max),
    )
}

fn main() {
    let root = Path::new(env!("WORKSPACE_ROOT"));
    let fmu_path = root.join("dist").join("SeatHarvester.fmu");
    let fmu = open(&fmu_path).expect("the packed FMU (cargo xtask pack)");
    let campaign = read_campaign(&root.join("examples/campaign/CAMPAIGN.toml")).unwrap();
    let settings = vec!["model=full_vehicle".to_string()];
    let variables: Vec<_> = ["k2=5000:40000", "c2=100:5000", "Lc=0.1:0.6"]
        .iter()
        .map(|text| parse_variable(text).unwrap())
        .collect();
    let assignments = Assignment::parse_all(&fmu.info, &settings).unwrap();
    let experiment = Experiment::new(0.0, 30.0, 0.002).unwrap();
    let outputs = vec!["seat_acceleration".to_string()];
    let baseline = times(5, || {
        simulate(&fmu, &assignments, &experiment, &outputs).unwrap();
    });
    let fit = times(3, || {
        calibrate(
            &fmu,
            &campaign,
            &settings,
            variables.clone(),
            FitOptions::default(),
        )
        .unwrap();
    });
    let folder = tempfile::tempdir().unwrap();
    let command = times(3, || {
        let status = Command::new(env!("CARGO_BIN_EXE_harness"))
            .current_dir(root)
            .args([
                "calibrate",
                "examples/campaign/CAMPAIGN.toml",
                "--fit",
                "k2=5000:40000",
            ])
            .args(["--fit", "c2=100:5000", "--fit", "Lc=0.1:0.6", "--out"])
            .arg(folder.path())
            .arg("--fmu")
            .arg(&fmu_path)
            .output()
            .unwrap()
            .status;
        assert!(status.success());
    });
    let (base_low, base_high) = range(&baseline);
    let (fit_low, fit_high) = range(&fit);
    let (command_low, command_high) = range(&command);
    println!("one 30 s full-vehicle simulation (baseline): {base_low:.3} to {base_high:.3} s");
    println!(
        "the example campaign's fit, in the process: {fit_low:.2} to {fit_high:.2} s ({:.0} to {:.0} baselines)",
        fit_low / base_high,
        fit_high / base_low
    );
    println!(
        "harness calibrate of the example campaign, the whole process: {command_low:.2} to {command_high:.2} s ({:.0} to {:.0} baselines)",
        command_low / base_high,
        command_high / base_low
    );
}
