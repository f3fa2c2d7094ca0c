//! The half-car model of the FMU against references computed here independently: static
//! deflections and natural frequencies from its M and K, a bounded pitch, and the ISO 8608
//! class of the generated road.

mod common;

use std::collections::BTreeMap;

use harness_core::fmu::{open, Assignment, Experiment, Session};
use harness_core::signal::{find_peaks, welch_psd, PeakOptions};
use harness_paper::model::PaperModel;
use seat_harvester::model::road::{RoadProfile, ROAD_SPACING};

fn half_car_run(
    settings: &[&str],
    stop: f64,
    recorded: &[&str],
) -> (harness_core::fmu::Trace, PaperModel) {
    let fmu = open(common::packed_fmu()).unwrap();
    let mut assignments = vec![Assignment::parse(&fmu.info, "model=half_car").unwrap()];
    let mut values = BTreeMap::from([("model".to_string(), 2.0)]);
    for setting in settings {
        let assignment = Assignment::parse(&fmu.info, setting).unwrap();
        let (name, value) = setting.split_once('=').unwrap();
        if let Ok(number) = value.parse::<f64>() {
            values.insert(name.to_string(), number);
        }
        assignments.push(assignment);
    }
    let model =
        PaperModel::from_values(&fmu.info, &values).expect("the FMU has the paper's variables");
    assert!(model.half_car.is_some());
    let recorded: Vec<String> = recorded.iter().map(|name| name.to_string()).collect();
    let mut session = Session::new(&fmu, &recorded).unwrap();
    let trace = session
        .run(&assignments, &Experiment::new(0.0, stop, 0.002).unwrap())
        .unwrap();
    (trace, model)
}

#[test]
fn static_deflections_match_an_independent_solve_of_k_q_equals_the_weight() {
    let (trace, model) = half_car_run(
        &["ls=0.3", "l1=0.9", "l2=0.6"],
        0.01,
        &[
            "front_tyre_static_deflection",
            "rear_tyre_static_deflection",
            "seat_static_deflection",
        ],
    );
    let terms = model.half_car.unwrap();
    let q = model.static_displacement().unwrap();
    let frame_at = |x: f64| q[0] + x * q[1];
    let expected = [
        -frame_at(terms.l1),
        -frame_at(-terms.l2),
        -(q[2] - frame_at(terms.ls)),
    ];
    for (name, expected) in [
        "front_tyre_static_deflection",
        "rear_tyre_static_deflection",
        "seat_static_deflection",
    ]
    .iter()
    .zip(expected)
    {
        let value = trace.column(name).unwrap()[0];
        assert!(
            (value - expected).abs() <= 1e-12 * expected.abs(),
            "{name}: {value} vs {expected}"
        );
    }
    // Equilibrium by hand: the tyres carry the whole weight, the seat spring the seat's.
    let carried = terms.kt1 * expected[0] + terms.kt2 * expected[1];
    assert!((carried - (model.m1 + model.m2) * terms.g).abs() < 1e-9 * carried);
    assert!((model.k2 * expected[2] - model.m2 * terms.g).abs() < 1e-9 * model.m2 * terms.g);
}

#[test]
fn the_eigen_analysis_matches_closed_forms_of_the_decoupled_half_car() {
    // With the seat spring at the centre of mass (ls = 0), equal tyres and no damping,
    // bounce and pitch of the frame decouple: ω² = 2 kt / (m1 …) and kt (l1² + l2²) / I1;
    // pitch is then a single mode, bounce couples only with the seat.
    let fmu = open(common::packed_fmu()).unwrap();
    let values = BTreeMap::from([
        ("model".to_string(), 2.0),
        ("ls".to_string(), 0.0),
        ("ct1".to_string(), 0.0),
        ("ct2".to_string(), 0.0),
        ("c2".to_string(), 0.0),
    ]);
    let model = PaperModel::from_values(&fmu.info, &values).unwrap();
    let terms = model.half_car.unwrap();
    let pitch = (terms.kt1 * terms.l1 * terms.l1 + terms.kt2 * terms.l2 * terms.l2) / model.i1;
    // Two-mass bounce–seat: m1 m2 ω⁴ − (m1 k2 + m2 (kt + k2)) ω² + kt k2 = 0, kt = kt1 + kt2.
    let kt = terms.kt1 + terms.kt2;
    let (a, b, c) = (
        model.m1 * model.m2,
        -(model.m1 * model.k2 + model.m2 * (kt + model.k2)),
        kt * model.k2,
    );
    let root = (b * b - 4.0 * a * c).sqrt();
    let mut expected: Vec<f64> = [(-b - root) / (2.0 * a), (-b + root) / (2.0 * a), pitch]
        .iter()
        .map(|omega_squared| omega_squared.sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    expected.sort_by(f64::total_cmp);
    let modes = model.modes();
    assert_eq!(modes.len(), 3, "{modes:?}");
    for (mode, expected) in modes.iter().zip(&expected) {
        assert!(
            (mode.damped_frequency_hz - expected).abs() < 1e-9 * expected,
            "{mode:?} vs {expected}"
        );
    }
}

#[test]
fn the_simulated_resonances_are_the_eigen_analysis_frequencies() {
    // Undamped but for a little tyre damping, the seat's response to a broadband road peaks
    // at the natural frequencies: the FMU's dynamics against the independent eigen-analysis.
    let (trace, model) = half_car_run(
        &["ct1=50", "ct2=50", "c2=20", "road_class=A"],
        200.0,
        &["seat_acceleration"],
    );
    let psd = welch_psd(trace.column("seat_acceleration").unwrap(), 500.0, 8192).unwrap();
    let peaks = find_peaks(
        &psd.frequencies,
        &psd.density,
        &PeakOptions {
            relative_threshold: 1e-3,
            min_separation_hz: 0.2,
            max_peaks: Some(8),
        },
    )
    .unwrap();
    for mode in model.modes() {
        let nearest = peaks
            .iter()
            .map(|peak| (peak.frequency_hz - mode.damped_frequency_hz).abs())
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest < 2.0 * psd.resolution_hz,
            "mode {mode:?}: nearest peak {nearest} Hz away in {peaks:?}"
        );
    }
}

#[test]
fn the_half_car_pitch_stays_bounded() {
    let (trace, _) = half_car_run(&["road_class=D"], 120.0, &["pitch_angle", "seat_travel"]);
    let peak_pitch = trace
        .column("pitch_angle")
        .unwrap()
        .iter()
        .fold(0.0_f64, |peak, value| peak.max(value.abs()));
    assert!(peak_pitch < 0.1, "pitch reached {peak_pitch} rad");
    // And it is not simply zero: the road does pitch the frame.
    assert!(peak_pitch > 1e-4);
}

/// ISO 8608:2016 Table 1, the degree of roughness Gd(n0) at n0 = 0.1 cycles/m, 1e-6 m³:
/// (class, lower limit, geometric mean, upper limit); class A from 0, class H's upper
/// limit is taken as twice its mean.
const ISO_8608_CLASSES: [(u8, f64, f64, f64); 8] = [
    (1, 0.0, 16.0, 32.0),
    (2, 32.0, 64.0, 128.0),
    (3, 128.0, 256.0, 512.0),
    (4, 512.0, 1024.0, 2048.0),
    (5, 2048.0, 4096.0, 8192.0),
    (6, 8192.0, 16384.0, 32768.0),
    (7, 32768.0, 65536.0, 131072.0),
    (8, 131072.0, 262144.0, 524288.0),
];

#[test]
fn the_generated_road_lies_in_its_iso_8608_class() {
    for road_class in [1u8, 3, 5, 8] {
        let (_, lower, class_mean, upper) = ISO_8608_CLASSES[usize::from(road_class) - 1];
        let (lower, class_mean, upper) = (lower * 1e-6, class_mean * 1e-6, upper * 1e-6);
        let profile = RoadProfile::generate(7, road_class, 0.0);
        let psd = welch_psd(profile.grid_heights(), 1.0 / ROAD_SPACING, 8192).unwrap();
        // Gd(n0) estimated from the PSD scaled back by (n/n0)² over 0.05–1 cycles/m.
        let estimates: Vec<f64> = psd
            .frequencies
            .iter()
            .zip(&psd.density)
            .filter(|(n, _)| (0.05..=1.0).contains(*n))
            .map(|(n, density)| density * (n / 0.1).powi(2))
            .collect();
        let mean = estimates.iter().sum::<f64>() / estimates.len() as f64;
        assert!(
            lower < mean && mean < upper,
            "class {road_class}: Gd(n0) {mean:e}, band {lower:e}–{upper:e}"
        );
        // The estimate's sampling error over these ~200 Welch bins is about 2 %; measured
        // +1.0 % (the classes share their phases); allowed 5 %.
        assert!(
            (mean / class_mean - 1.0).abs() < 0.05,
            "class {road_class}: {mean:e}"
        );
        // The slope: the PSD falls by 20 dB per decade (n^-2) between 0.1 and 1 cycles/m.
        let at = |n: f64| {
            let index = psd.frequencies.iter().position(|f| *f >= n).unwrap();
            psd.density[index.saturating_sub(5)..index + 5]
                .iter()
                .sum::<f64>()
                / 10.0
        };
        let decade = at(0.1) / at(1.0);
        assert!(
            (50.0..200.0).contains(&decade),
            "class {road_class}: decade ratio {decade}"
        );
    }
}

#[test]
fn the_rear_wheel_meets_the_front_wheels_road_a_wheelbase_later() {
    let (trace, model) = half_car_run(
        &["V=2", "road_class=C"],
        4.0,
        &["front_road_height", "rear_road_height"],
    );
    let terms = model.half_car.unwrap();
    let delay_steps = ((terms.l1 + terms.l2) / 2.0 / 0.002).round() as usize;
    let front = trace.column("front_road_height").unwrap();
    let rear = trace.column("rear_road_height").unwrap();
    for index in (0..front.len() - delay_steps).step_by(97) {
        assert!(
            (rear[index + delay_steps] - front[index]).abs() < 1e-9,
            "index {index}"
        );
    }
}

/// A run whose tyres leave the road says so: `harness simulate` passes on the FMU's warning,
/// in its text and its JSON; a run that keeps contact has none.
#[test]
fn a_run_that_loses_tyre_contact_warns_and_one_that_keeps_it_does_not() {
    let fmu = common::packed_fmu();
    let run = |road_class: &str, speed: &str| {
        let output = std::process::Command::new(env!("CARGO_BIN_EXE_harness"))
            .args(["simulate", fmu.to_str().unwrap(), "--stop", "20", "--json"])
            .args([
                "--set",
                "model=half_car",
                "--set",
                &format!("road_class={road_class}"),
            ])
            .args(["--set", &format!("V={speed}")])
            .output()
            .unwrap();
        assert!(output.status.success());
        let report: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
        (String::from_utf8_lossy(&output.stderr).to_string(), report)
    };
    let (stderr, report) = run("G", "2");
    assert!(stderr.contains("tyre left the road"), "{stderr}");
    assert!(report["fmu_warnings"][0]
        .as_str()
        .unwrap()
        .contains("contact_loss_fraction"));
    let (stderr, report) = run("B", "1.39");
    assert!(!stderr.contains("tyre left the road"), "{stderr}");
    assert_eq!(report["fmu_warnings"].as_array().unwrap().len(), 0);
    // `optimize` says so of its best design.
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(["optimize", fmu.to_str().unwrap(), "--var", "k2=8000:20000"])
        .args([
            "--set",
            "model=half_car",
            "--set",
            "road_class=G",
            "--set",
            "V=2",
        ])
        .args([
            "--population",
            "4",
            "--generations",
            "1",
            "--no-check",
            "--json",
        ])
        .output()
        .unwrap();
    assert!(output.status.success());
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert!(report["best_design_warnings"][0]
        .as_str()
        .unwrap()
        .contains("tyre left the road"));
}

/// `optimize --objective av` minimises the vibration total value over the axes the FMU marks
/// (x and z for the half-car): its best objective is the a_v `simulate` reports for the
/// best design (within the mean removal that `simulate`'s rating adds: 1e-4).
#[test]
fn the_vibration_total_value_objective_is_what_simulate_reports() {
    let fmu = common::packed_fmu();
    let harness = |arguments: &[&str]| {
        let output = std::process::Command::new(env!("CARGO_BIN_EXE_harness"))
            .args(arguments)
            .output()
            .unwrap();
        assert!(
            output.status.success(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
        serde_json::from_slice::<serde_json::Value>(&output.stdout).unwrap()
    };
    let fmu = fmu.to_str().unwrap();
    let report = harness(&[
        "optimize",
        fmu,
        "--var",
        "k2=8000:20000",
        "--var",
        "c2=500:3000",
        "--objective",
        "av",
        "--set",
        "model=half_car",
        "--set",
        "road_class=E",
        "--population",
        "8",
        "--generations",
        "2",
        "--no-check",
        "--threads",
        "1",
        "--json",
    ]);
    let best = &report["result"]["best_by_name"];
    let objective = report["result"]["best_objective"].as_f64().unwrap();
    let k2 = format!("k2={}", best["k2"].as_f64().unwrap());
    let c2 = format!("c2={}", best["c2"].as_f64().unwrap());
    let simulated = harness(&[
        "simulate",
        fmu,
        "--set",
        "model=half_car",
        "--set",
        "road_class=E",
        "--set",
        &k2,
        "--set",
        &c2,
        "--json",
    ]);
    let a_v = simulated["assessment"]["a_v_health"].as_f64().unwrap();
    assert!(
        (objective / a_v - 1.0).abs() < 1e-4,
        "optimize's a_v {objective} against simulate's {a_v}"
    );
    assert!(
        simulated["assessment"]["axes"]["x"]["a_w"]
            .as_f64()
            .unwrap()
            > 0.0
    );
}

/// A half-car run starts in the static equilibrium on the road under its wheels, not on a
/// flat road: at t0, K q = [F1 + F2, l1·F1 − l2·F2, 0] with Fi = kti·hi(t0), solved here
/// from the harness's own matrices and the road heights the FMU reports.
#[test]
fn a_half_car_run_starts_in_equilibrium_on_the_road_under_its_wheels() {
    for seed in ["seed=1", "seed=7"] {
        let (trace, model) = half_car_run(
            &["road_class=5", seed],
            0.002,
            &[
                "front_road_height",
                "rear_road_height",
                "frame_displacement",
                "pitch_angle",
                "seat_displacement",
            ],
        );
        let terms = model.half_car.unwrap();
        let at_start = |name: &str| trace.column(name).unwrap()[0];
        let (front, rear) = (
            terms.kt1 * at_start("front_road_height"),
            terms.kt2 * at_start("rear_road_height"),
        );
        assert!(front.abs() > 0.0 && rear.abs() > 0.0);
        let (_, _, stiffness) = model.matrices();
        let q = stiffness
            .lu()
            .solve(&nalgebra::Vector3::new(
                front + rear,
                terms.l1 * front - terms.l2 * rear,
                0.0,
            ))
            .unwrap();
        for (name, expected) in [
            ("frame_displacement", q[0]),
            ("pitch_angle", q[1]),
            ("seat_displacement", q[2]),
        ] {
            let found = at_start(name);
            assert!(
                (found - expected).abs() <= 1e-9 * expected.abs().max(1e-6),
                "{seed}: {name} {found} against {expected}"
            );
        }
    }
}
