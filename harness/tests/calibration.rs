//! `calibrate` recovers a machine it has not seen: a synthetic field campaign made here with
//! the packed FMU at parameters other than the defaults (k2, c2 and Lc), six runs at three
//! speeds on two road classes, 60 s each at 1000 Hz, recorded as the paper's sensors would
//! (±40 m/s², 16 bits over the range, 0.003 m/s² r.m.s. of noise), on road seeds no other
//! test or example uses. The fit must find k2 and c2 within 10 % and Lc within 20 %, each
//! true value inside its 95 % interval, and predict two held-out runs' seat a_w within 10 %.

mod common;

use std::fmt::Write as _;
use std::path::Path;

use harness_core::fmu::{open_with, simulate, ArchiveLimits, Assignment, Experiment};
use harness_core::optimize::parse_variable;
use harness_paper::calibration::campaign::parse_campaign;
use harness_paper::calibration::fit::FitOptions;
use harness_paper::calibration::outcome::{calibrate, validate};

const TRUTH: [(&str, f64); 3] = [("k2", 14_000.0), ("c2", 900.0), ("Lc", 0.35)];
const RANGE: f64 = 40.0;
const NOISE: f64 = 0.003;

/// A small deterministic generator (xorshift64*) and Box–Muller: the noise needs no crate.
struct Noise(u64);

impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    fn gauss(&mut self) -> f64 {
        let (a, b) = (self.uniform(), self.uniform());
        (-2.0 * a.ln()).sqrt() * (2.0 * std::f64::consts::PI * b).cos()
    }
}

fn sensed(value: f64, noise: &mut Noise) -> f64 {
    let lsb = 2.0 * RANGE / 65536.0;
    let noisy = value + NOISE * noise.gauss();
    (noisy.clamp(-RANGE, RANGE - lsb) / lsb).round() * lsb
}

/// Simulates one run and writes its seat and floor records into `folder`.
fn record_run(fmu_path: &Path, folder: &Path, stem: &str, speed: f64, class: u8, seed: i32) {
    let fmu = open_with(fmu_path, &ArchiveLimits::default()).unwrap();
    let mut settings = vec![
        "model=full_vehicle".to_string(),
        format!("V={speed}"),
        format!("road_class={class}"),
        format!("seed={seed}"),
        "dt=0.001".into(),
    ];
    settings.extend(TRUTH.iter().map(|(name, value)| format!("{name}={value}")));
    let assignments = Assignment::parse_all(&fmu.info, &settings).unwrap();
    let points = [
        (
            "seat",
            [
                "seat_acceleration_x",
                "seat_acceleration_y",
                "seat_acceleration",
            ],
        ),
        (
            "floor",
            [
                "floor_acceleration_x",
                "floor_acceleration_y",
                "floor_acceleration_z",
            ],
        ),
    ];
    let outputs: Vec<String> = points
        .iter()
        .flat_map(|(_, names)| names.map(String::from))
        .collect();
    let trace = simulate(
        &fmu,
        &assignments,
        &Experiment::new(0.0, 65.0, 0.001).unwrap(),
        &outputs,
    )
    .unwrap();
    let mut noise = Noise(0x9e37_79b9_7f4a_7c15 ^ (seed as u64).wrapping_mul(0x1000_0000_01b3));
    for (point, names) in points {
        let columns: Vec<&[f64]> = names
            .iter()
            .map(|name| trace.column(name).unwrap())
            .collect();
        let mut text = String::from("time [s],ax [m/s^2],ay [m/s^2],az [m/s^2]\n");
        // The first 5 s are the start from the static equilibrium, which a field record of
        // a machine in steady motion does not have: left out, the record is 60 s.
        for row in 5000..columns[0].len() {
            let _ = write!(text, "{:.3}", (row - 5000) as f64 * 0.001);
            for column in &columns {
                let _ = write!(text, ",{:.5}", sensed(column[row], &mut noise));
            }
            text.push('\n');
        }
        std::fs::write(folder.join(format!("{stem}_{point}.csv")), text).unwrap();
    }
}

fn campaign_text(runs: &[(&str, f64, u8, i32)]) -> String {
    let mut text = String::from(
        "[records]\ncolumns = [\"ax\", \"ay\", \"az\"]\nrange = 40.0\nnoise = 0.003\n[settings]\nmodel = \"full_vehicle\"\n",
    );
    for (stem, speed, class, _) in runs {
        let _ = write!(
            text,
            "[[run]]\nname = \"{stem}\"\nseat = \"{stem}_seat.csv\"\nfloor = \"{stem}_floor.csv\"\nspeed = {speed}\nroad_class = \"{}\"\n",
            char::from(b'A' + class - 1)
        );
    }
    text
}

#[test]
fn a_synthetic_campaign_is_recovered_and_held_out_runs_are_predicted() {
    let fmu_path = common::packed_fmu();
    let folder = tempfile::tempdir().unwrap();
    // Three speeds (4, 6.5 and 9 km/h) on two classes; seeds 7101–7108 are this test's.
    let fitted = [
        ("c_slow", 1.11, 3, 7101),
        ("c_middle", 1.81, 3, 7102),
        ("c_fast", 2.5, 3, 7103),
        ("d_slow", 1.11, 4, 7104),
        ("d_middle", 1.81, 4, 7105),
        ("d_fast", 2.5, 4, 7106),
    ];
    let held_out = [("held_c", 1.5, 3, 7107), ("held_d", 2.2, 4, 7108)];
    for (stem, speed, class, seed) in fitted.iter().chain(&held_out) {
        record_run(fmu_path, folder.path(), stem, *speed, *class, *seed);
    }
    let campaign = parse_campaign(
        &campaign_text(&fitted),
        &folder.path().join("CAMPAIGN.toml"),
    )
    .unwrap();
    let fmu = open_with(fmu_path, &ArchiveLimits::default()).unwrap();
    let settings = vec!["model=full_vehicle".to_string()];
    let variables = ["k2=5000:40000", "c2=100:5000", "Lc=0.1:0.6"]
        .map(|text| parse_variable(text).unwrap())
        .to_vec();
    let calibration =
        calibrate(&fmu, &campaign, &settings, variables, FitOptions::default()).unwrap();
    assert!(
        calibration.failed_runs.is_empty(),
        "{:?}",
        calibration.failed_runs
    );
    for ((name, truth), tolerance) in TRUTH.iter().zip([0.10, 0.10, 0.20]) {
        let fitted = &calibration.parameters[*name];
        let error = fitted.value / truth - 1.0;
        assert!(
            error.abs() < tolerance,
            "{name}: {} against {truth} ({:+.1} %)",
            fitted.value,
            100.0 * error
        );
        assert!(
            fitted.low95 <= *truth && *truth <= fitted.high95,
            "{name}: {truth} outside its 95 % interval {} to {}",
            fitted.low95,
            fitted.high95
        );
    }
    // Each run's roughness falls in its class.
    for (run, (_, _, class, _)) in calibration.runs.iter().zip(&fitted) {
        assert_eq!(
            run.roughness_class,
            char::from(b'A' + class - 1).to_string(),
            "{}",
            run.name
        );
    }
    // The held-out runs, predicted from a parameter file of the fitted values.
    let held = parse_campaign(
        &campaign_text(&held_out),
        &folder.path().join("HELD_OUT.toml"),
    )
    .unwrap();
    let mut fitted_settings = settings.clone();
    for (name, parameter) in &calibration.parameters {
        fitted_settings.push(format!("{name}={}", parameter.value));
    }
    let validation = validate(&fmu, &held, &fitted_settings).unwrap();
    assert_eq!(validation.runs.len(), 2);
    for run in &validation.runs {
        assert_eq!(run.axes.len(), 3);
        for axis in &run.axes {
            assert!(
                axis.error_percent.abs() < 10.0,
                "{} {}: {:+.1} %",
                run.name,
                axis.axis,
                axis.error_percent
            );
        }
    }
    eprintln!(
        "fitted {:?}; held-out largest error {:.1} %",
        calibration
            .parameters
            .iter()
            .map(|(name, parameter)| format!(
                "{name} {} ({}–{})",
                parameter.value, parameter.low95, parameter.high95
            ))
            .collect::<Vec<_>>(),
        validation.largest_error_percent
    );
}
