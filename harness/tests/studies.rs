//! The paper's studies on this project's FMU: the study table against stored values, the GA
//! over the FMU (thread-count independence), the spectrum's explained peaks, and the
//! command line's checks of its options.

mod common;

use harness_core::fmu::{open, Experiment};
use harness_paper::study::{paper_cases, run_study};

/// A stored study row: (case, unweighted RMS, a_w, peak seat displacement, pitch at 10 s).
struct Stored {
    name: String,
    rms: f64,
    a_w: f64,
    peak: f64,
    pitch: f64,
}

/// The study table recorded from a run of this code (`tests/reference/paper-study-table.csv`,
/// which the fmpy tests read too), kept to catch unintended changes in the model, the master
/// or the weighting.
fn stored() -> Vec<Stored> {
    let path = common::workspace_root().join("tests/reference/paper-study-table.csv");
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_path(&path)
        .unwrap();
    reader
        .records()
        .map(|record| {
            let record = record.unwrap();
            let number = |index: usize| record[index].parse::<f64>().unwrap();
            Stored {
                name: record[0].to_string(),
                rms: number(1),
                a_w: number(2),
                peak: number(3),
                pitch: number(4),
            }
        })
        .collect()
}

/// A sine record's VDV against its closed form: measured within 0.11 % (x, where 60 s
/// holds no whole number of periods and the weighting's start-up counts most), allowed 0.3 %.
const VDV_TOLERANCE: f64 = 3e-3;

/// Within 1e-12 relative: a change in the order of rounding moves these values by about
/// 1e-14 (re-recorded then); any change to the model, the master or the weighting by more.
fn close(actual: f64, expected: f64) -> bool {
    (actual - expected).abs() <= 1e-12 * expected.abs()
}

#[test]
fn the_study_table_matches_the_stored_values() {
    let fmu = open(common::packed_fmu()).unwrap();
    let experiment = Experiment::new(0.0, 10.0, 0.002).unwrap();
    let results = run_study(&fmu, &paper_cases(), &experiment).unwrap();
    let stored = stored();
    assert_eq!(results.len(), stored.len());
    for (result, row) in results.iter().zip(&stored) {
        let Stored {
            name,
            rms,
            a_w,
            peak,
            pitch,
        } = row;
        let (rms, a_w, peak, pitch) = (*rms, *a_w, *peak, *pitch);
        assert_eq!(&result.case.name, name);
        assert!(
            close(result.rms, rms),
            "{name}: rms {} vs {rms}",
            result.rms
        );
        assert!(
            close(result.a_w, a_w),
            "{name}: a_w {} vs {a_w}",
            result.a_w
        );
        assert!(
            close(result.peak_seat_displacement, peak),
            "{name}: peak {}",
            result.peak_seat_displacement
        );
        assert!(
            close(result.final_pitch, pitch),
            "{name}: pitch {}",
            result.final_pitch
        );
        assert_eq!(result.traces.times.len(), 5001);
    }
    // The paper's reported optimum reproduces its published 0.2726 m/s² within 0.11 % (the
    // README's claim); allowed 0.2 %, which the published value's rounding (±0.02 %) leaves.
    let deviation = (results[8].rms / 0.2726 - 1.0).abs();
    assert!(deviation < 0.002, "{} m/s2: {deviation:e}", results[8].rms);
    // Softer springs move the seat more, as the paper's Fig. 3 shows.
    assert!(results[1].peak_seat_displacement > results[2].peak_seat_displacement);
    assert!(results[2].peak_seat_displacement > results[3].peak_seat_displacement);
}

#[test]
fn the_ga_over_the_fmu_gives_the_same_bits_on_one_and_two_threads() {
    let run = |threads: &str| {
        let (success, stdout, stderr) = common::harness(&[
            "optimize",
            common::packed_fmu().to_str().unwrap(),
            "--population",
            "8",
            "--generations",
            "3",
            "--stop",
            "1",
            "--threads",
            threads,
            "--seed",
            "5",
            "--no-check",
            "--json",
        ]);
        assert!(success, "{stderr}");
        let report: serde_json::Value = serde_json::from_str(&stdout).unwrap();
        (
            report["result"]["best_values"].clone(),
            report["result"]["history"].clone(),
        )
    };
    let one = run("1");
    let two = run("2");
    assert_eq!(one, two);
    for value in one.0.as_array().unwrap() {
        assert!(value.as_f64().unwrap().is_finite());
    }
}

#[test]
fn every_dominant_peak_of_the_baseline_is_explained() {
    let (success, stdout, stderr) =
        common::harness(&["spectrum", common::packed_fmu().to_str().unwrap(), "--json"]);
    assert!(success, "{stderr}");
    let report: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(report["unexplained_peaks"], 0, "{stdout}");
    let peaks = report["peaks"].as_array().unwrap();
    assert!(!peaks.is_empty());
    let strongest = peaks[0]["frequency_hz"].as_f64().unwrap();
    // The forcing frequency V/λ = (5/3.6)/1 Hz dominates.
    assert!((strongest - 5.0 / 3.6).abs() < 0.05, "{strongest}");
    let share = report["weighted_share_1_to_4_hz"].as_f64().unwrap();
    assert!(share > 0.5 && share <= 1.0, "{share}");
}

/// The baseline's PSD resolves its lowest mode (0.504 Hz: segments of 2048 samples, a
/// resolution of 0.244 Hz, not the paper's 1024 and 0.488 Hz), the figure's range reaches
/// below it, and the weighted PSD is of the same low-passed signal: above the cut-off it
/// lies below the low-passed one, where Wk's gain is below 1. A record too short for the
/// mode says so.
#[test]
fn the_spectrum_resolves_the_lowest_mode_and_weights_the_low_passed_signal() {
    let fmu = common::packed_fmu().to_str().unwrap().to_string();
    let (success, stdout, stderr) = common::harness(&["spectrum", &fmu, "--json"]);
    assert!(success, "{stderr}");
    let report: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let lowest = report["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|mode| mode["damped_frequency_hz"].as_f64().unwrap())
        .filter(|frequency| *frequency > 0.0)
        .fold(f64::INFINITY, f64::min);
    assert!((lowest - 0.504).abs() < 0.001, "{lowest}");
    let resolution = report["psd_resolution_hz"].as_f64().unwrap();
    assert!(resolution <= 0.5 * lowest, "{resolution}");
    assert_eq!(report["options"]["segment_length"], 2048);
    assert!(report["notes"].as_array().unwrap().is_empty(), "{stdout}");
    let data = &report["data"];
    let values = |key: &str| -> Vec<f64> {
        data[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|value| value.as_f64().unwrap())
            .collect()
    };
    let (frequencies, low_passed, weighted) = (
        values("psd_frequencies"),
        values("psd"),
        values("weighted_psd"),
    );
    let above_cutoff: Vec<usize> = (0..frequencies.len())
        .filter(|&bin| frequencies[bin] > 40.0)
        .collect();
    assert!(!above_cutoff.is_empty());
    for bin in above_cutoff {
        assert!(
            weighted[bin] < low_passed[bin],
            "{} Hz: weighted {} against low-passed {}",
            frequencies[bin],
            weighted[bin],
            low_passed[bin]
        );
    }

    let folder = tempfile::tempdir().unwrap();
    let out = folder.path().to_str().unwrap();
    let (success, stdout, stderr) =
        common::harness(&["spectrum", &fmu, "--stop", "4", "--out", out]);
    assert!(success, "{stderr}");
    assert!(
        stdout.contains(
            "note: the Welch PSD's resolution, 0.488 Hz, is too coarse to show mode 1 at 0.504 Hz"
        ) && stdout.contains("segments of 2048 samples")
            && stdout.contains("a record of at least 8.19 s"),
        "{stdout}"
    );
}

#[test]
fn bad_optimisation_options_are_refused_with_a_clear_error() {
    let fmu = common::packed_fmu().to_str().unwrap().to_string();
    let cases: [(&[&str], &str); 6] = [
        (&["--var", "x9=1:2"], "unknown variable \"x9\""),
        (&["--var", "k2=5000:1000"], "k2"),
        (&["--var", "k2=5000:5000"], "k2"),
        (&["--var", "k2=lots"], "k2=lots"),
        (&["--population", "1"], "population"),
        (&["--var", "m2=-10:80"], "below the declared minimum"),
    ];
    for (options, expected) in cases {
        let mut arguments = vec!["optimize", fmu.as_str(), "--generations", "1"];
        arguments.extend_from_slice(options);
        let (success, _, stderr) = common::harness(&arguments);
        assert!(!success, "{options:?} should fail");
        assert!(
            stderr.contains(expected) && !stderr.contains("panicked"),
            "{options:?}: {stderr}"
        );
    }
}

#[test]
fn assess_rates_a_triaxial_record_per_axis() {
    use harness_core::iso2631::{analog_response, Weighting};
    let folder = tempfile::tempdir().unwrap();
    let path = folder.path().join("seat.csv");
    let fs = 500.0;
    let (fx, fy, fz) = (1.0, 2.0, 5.0);
    let mut text = String::from("t,ax,ay,az\n");
    for k in 0..(60 * 500) {
        let t = k as f64 / fs;
        let sine = |f: f64, amplitude: f64| amplitude * (2.0 * std::f64::consts::PI * f * t).sin();
        text.push_str(&format!(
            "{t},{},{},{}\n",
            sine(fx, 0.3),
            sine(fy, 0.2),
            sine(fz, 0.8)
        ));
    }
    std::fs::write(&path, text).unwrap();
    let (success, stdout, stderr) = common::harness(&[
        "assess",
        path.to_str().unwrap(),
        "--time-column",
        "t",
        "--columns",
        "ax,ay,az",
        "--json",
    ]);
    assert!(success, "{stderr}");
    let report: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    for (axis, weighting, frequency, amplitude) in [
        ("x", Weighting::Wd, fx, 0.3),
        ("y", Weighting::Wd, fy, 0.2),
        ("z", Weighting::Wk, fz, 0.8),
    ] {
        let expected = analog_response(weighting, frequency).norm() * amplitude / 2f64.sqrt();
        let a_w = report["axes"][axis]["a_w"].as_f64().unwrap();
        assert!(
            (a_w / expected - 1.0).abs() < 0.02,
            "axis {axis}: a_w {a_w} vs {expected}"
        );
        // A sine's VDV over T = 60 s: (∫ a_w(t)⁴ dt)^¼ = a_w·(1.5·T)^¼ (the mean of sin⁴ is
        // 3/8 of the amplitude's fourth power, 3/2 of the r.m.s.'s).
        let vdv = report["axes"][axis]["vdv"].as_f64().unwrap();
        let sine_vdv = a_w * (1.5 * 60.0f64).powf(0.25);
        assert!(
            (vdv / sine_vdv - 1.0).abs() < VDV_TOLERANCE,
            "axis {axis}: VDV {vdv} vs {sine_vdv}"
        );
    }
    // A(8) over 8 h is the largest k·a_w: 1.4 for x and y, 1 for z.
    let a8 = report["a8"].as_f64().unwrap();
    let factored = ["x", "y", "z"].map(|axis| {
        let k = if axis == "z" { 1.0 } else { 1.4 };
        k * report["axes"][axis]["a_w"].as_f64().unwrap()
    });
    let largest = factored.iter().fold(0.0f64, |most, &value| most.max(value));
    assert!((a8 / largest - 1.0).abs() < 1e-12, "A(8) {a8} vs {largest}");
    assert!(report["a8_verdict"].is_string());

    let (success, _, stderr) = common::harness(&[
        "assess",
        path.to_str().unwrap(),
        "--time-column",
        "t",
        "--columns",
        "ax,aw",
        "--axes",
        "x,z",
    ]);
    assert!(!success && stderr.contains("no column \"aw\""), "{stderr}");
}

/// On the half-car, the study judges comfort (Annex C) from the vibration total value over
/// both axes, and tabulates the seat travel, on which the design limits are, beside the
/// displacement over the ground.
#[test]
fn the_half_car_study_rates_comfort_by_a_v_and_shows_the_seat_travel() {
    let fmu = open(common::packed_fmu()).unwrap();
    let experiment = Experiment::new(0.0, 10.0, 0.002).unwrap();
    let cases: Vec<_> = paper_cases()
        .into_iter()
        .map(|mut case| {
            case.settings.insert(0, ("model".to_string(), 2.0));
            case
        })
        .collect();
    let results = run_study(&fmu, &cases, &experiment).unwrap();
    for result in &results {
        let a_v = (result.a_w_x.powi(2) + result.a_w.powi(2)).sqrt();
        assert_eq!(result.a_v.to_bits(), a_v.to_bits(), "{}", result.case.name);
        assert_eq!(
            result.comfort,
            harness_core::iso2631::comfort_label(a_v).unwrap(),
            "{}",
            result.case.name
        );
        assert!(result.peak_seat_travel > 0.0, "{}", result.case.name);
    }
    // The fore-aft axis matters: on some case comfort by a_v is worse than by a_w alone.
    assert!(results
        .iter()
        .any(|result| result.comfort != harness_core::iso2631::comfort_label(result.a_w).unwrap()));
    let table = harness_paper::study::markdown_table(&results);
    assert!(
        table.contains("peak seat travel (m)") && table.contains("comfort (Annex C, a_v)"),
        "{table}"
    );
}

/// Fig. 3 draws each distinct trace once: a case that sets Table II's own value shares the
/// baseline's curve and its legend, so the baseline is not hidden under it.
#[test]
fn fig_3_draws_no_curve_under_another() {
    let fmu = open(common::packed_fmu()).unwrap();
    let experiment = Experiment::new(0.0, 10.0, 0.002).unwrap();
    let results = run_study(&fmu, &paper_cases(), &experiment).unwrap();
    let figure = harness_paper::study::seat_displacement_figure(&results);
    let series = &figure.charts[0].series;
    for (index, one) in series.iter().enumerate() {
        for other in &series[..index] {
            assert_ne!(one.y, other.y, "{} hides {}", one.label, other.label);
        }
    }
    assert!(
        series[0].label.starts_with("Table II baseline = "),
        "{}",
        series[0].label
    );
}
