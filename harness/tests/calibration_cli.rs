//! `harness calibrate` as a user runs it: the example of its help on the example campaign,
//! the parameter file it writes driving `guidance` and `--validate`, and the real records'
//! troubles (another sample rate, a late start, clipping, a drop-out, a run too short) each
//! handled and reported while the other runs are still fitted.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn harness(arguments: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(arguments)
        .current_dir(common::workspace_root())
        .output()
        .unwrap()
}

fn success(output: &Output) -> String {
    assert!(
        output.status.success(),
        "{}\n{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout).into_owned()
}

fn json(output: &Output) -> serde_json::Value {
    serde_json::from_str(&success(output)).unwrap()
}

fn example(name: &str) -> PathBuf {
    common::workspace_root()
        .join("examples")
        .join("campaign")
        .join(name)
}

#[test]
fn the_help_example_runs_and_its_parameter_file_drives_guidance() {
    let fmu = common::packed_fmu().to_str().unwrap().to_string();
    let help = success(&harness(&["calibrate", "--help"]));
    let shown = "harness calibrate examples/campaign/CAMPAIGN.toml --fit k2=5000:40000 --fit c2=100:5000 --fit Lc=0.1:0.6 --out calibrated";
    assert!(help.contains(shown), "{help}");
    let folder = tempfile::tempdir().unwrap();
    let out = folder.path().join("calibrated");
    let out_text = out.to_str().unwrap();
    // The example as shown, with the output folder and the FMU of this build.
    let mut arguments: Vec<&str> = shown.split(' ').skip(1).collect();
    let last = arguments.len() - 1;
    arguments[last] = out_text;
    arguments.extend(["--fmu", &fmu, "--json"]);
    let calibration = json(&harness(&arguments));
    for name in ["k2", "c2", "Lc"] {
        let parameter = &calibration["parameters"][name];
        let (value, low, high) = (
            parameter["value"].as_f64().unwrap(),
            parameter["low95"].as_f64().unwrap(),
            parameter["high95"].as_f64().unwrap(),
        );
        assert!(low < value && value < high, "{name}: {parameter}");
    }
    // The example's machine: k2 14 000 N/m, c2 900 N.s/m, Lc 0.35 m (the script's).
    let k2 = calibration["parameters"]["k2"]["value"].as_f64().unwrap();
    assert!((k2 / 14_000.0 - 1.0).abs() < 0.1, "{k2}");
    for file in [
        "calibrated.ssv",
        "calibration.json",
        "calibration.txt",
        "run_01.png",
        "run_01.svg",
    ] {
        assert!(out.join(file).is_file(), "{file}");
    }
    let parameters = out.join("calibrated.ssv");
    let parameters = parameters.to_str().unwrap();
    // The fitted machine's speeds differ from those of Table II's seat on the full vehicle.
    let fitted = json(&harness(&[
        "guidance",
        &fmu,
        "--params",
        parameters,
        "--json",
        "--out",
        folder.path().join("g1").to_str().unwrap(),
    ]));
    let default = json(&harness(&[
        "guidance",
        &fmu,
        "--set",
        "model=full_vehicle",
        "--json",
        "--out",
        folder.path().join("g2").to_str().unwrap(),
    ]));
    assert_ne!(fitted["classes"], default["classes"]);
    assert_eq!(
        fitted["model"]["k2"].as_f64(),
        Some(k2),
        "{}",
        fitted["model"]
    );
    // --set after --params overrides it: the Table II seat on the fitted file's model.
    let overridden = json(&harness(&[
        "guidance",
        &fmu,
        "--params",
        parameters,
        "--set",
        "k2=10000",
        "--set",
        "c2=400",
        "--set",
        "Lc=0.25",
        "--json",
        "--out",
        folder.path().join("g3").to_str().unwrap(),
    ]));
    assert_eq!(overridden["classes"], default["classes"]);
    // The held-out run predicted.
    let validation = json(&harness(&[
        "calibrate",
        "--validate",
        example("HELD_OUT.toml").to_str().unwrap(),
        "--params",
        parameters,
        "--fmu",
        &fmu,
        "--json",
    ]));
    let largest = validation["largest_error_percent"].as_f64().unwrap();
    assert!(largest < 10.0, "{validation}");
    // cosim sets each value on the components that have it: the seat's k2, c2 and Lc, the
    // model; a value no component has is a wrong argument.
    let system = common::workspace_root()
        .join("examples")
        .join("semi-active.ssp");
    let system = system.to_str().unwrap();
    success(&harness(&[
        "cosim", system, "--params", parameters, "--stop", "1", "--json",
    ]));
    let foreign = folder.path().join("foreign.ssv");
    std::fs::write(
        &foreign,
        std::fs::read_to_string(out.join("calibrated.ssv"))
            .unwrap()
            .replace("name=\"k2\"", "name=\"no_such\""),
    )
    .unwrap();
    let refused = harness(&[
        "cosim",
        system,
        "--params",
        foreign.to_str().unwrap(),
        "--stop",
        "1",
    ]);
    assert_eq!(
        refused.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&refused.stderr)
    );
    assert!(String::from_utf8_lossy(&refused.stderr)
        .contains("no component of the system has a variable no_such"));
    // So do optimize and study (a short search and short cases: that they run on the
    // fitted machine's model).
    success(&harness(&[
        "optimize",
        &fmu,
        "--params",
        parameters,
        "--var",
        "k2=8000:20000",
        "--generations",
        "1",
        "--population",
        "4",
        "--stop",
        "2",
        "--no-check",
        "--out",
        folder.path().join("ga").to_str().unwrap(),
    ]));
    success(&harness(&[
        "study",
        &fmu,
        "--params",
        parameters,
        "--stop",
        "2",
        "--out",
        folder.path().join("study").to_str().unwrap(),
    ]));
    // simulate takes the file too.
    success(&harness(&[
        "simulate", &fmu, "--params", parameters, "--stop", "2", "--json",
    ]));
}

/// Rows of a CSV record, its header apart.
fn rows(path: &Path) -> (String, Vec<String>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().to_string();
    (header, lines.map(String::from).collect())
}

fn write(path: &Path, header: &str, rows: &[String]) {
    std::fs::write(path, format!("{header}\n{}\n", rows.join("\n"))).unwrap();
}

/// The rows with their time column restarted at zero.
fn restarted(rows: &[String], step: f64) -> Vec<String> {
    rows.iter()
        .enumerate()
        .map(|(index, row)| {
            let (_, rest) = row.split_once(',').unwrap();
            format!("{:.4},{rest}", index as f64 * step)
        })
        .collect()
}

#[test]
fn real_records_troubles_are_handled_and_reported() {
    let fmu = common::packed_fmu().to_str().unwrap().to_string();
    let folder = tempfile::tempdir().unwrap();
    let at = |name: &str| folder.path().join(name);
    let step = 0.005;
    // Run "rates": the floor at 400 Hz (the 200 Hz record interpolated halfway between rows).
    let (header, seat) = rows(&example("C_5kmh_seat.csv"));
    let (_, floor) = rows(&example("C_5kmh_floor.csv"));
    write(&at("rates_seat.csv"), &header, &seat);
    let values = |row: &String| -> Vec<f64> {
        row.split(',')
            .skip(1)
            .map(|field| field.parse().unwrap())
            .collect()
    };
    let mut doubled = Vec::new();
    for pair in floor.windows(2) {
        let (a, b) = (values(&pair[0]), values(&pair[1]));
        let middle: Vec<String> = a
            .iter()
            .zip(&b)
            .map(|(a, b)| format!("{:.5}", 0.5 * (a + b)))
            .collect();
        doubled.push(pair[0].clone());
        doubled.push(format!("0,{}", middle.join(",")));
    }
    write(
        &at("rates_floor.csv"),
        &header,
        &restarted(&doubled, 0.5 * step),
    );
    // Run "late": the floor record started 0.35 s (70 rows) after the seat's.
    let (_, seat_d) = rows(&example("D_4kmh_seat.csv"));
    let (_, floor_d) = rows(&example("D_4kmh_floor.csv"));
    write(&at("late_seat.csv"), &header, &seat_d);
    write(
        &at("late_floor.csv"),
        &header,
        &restarted(&floor_d[70..], step),
    );
    // Run "faults": the seat clipped for ten samples and silent for half a second.
    let (_, mut seat_f) = rows(&example("D_8kmh_seat.csv"));
    let (_, floor_f) = rows(&example("D_8kmh_floor.csv"));
    for row in &mut seat_f[100..110] {
        let time = row.split_once(',').unwrap().0.to_string();
        *row = format!("{time},40.00000,40.00000,40.00000");
    }
    for row in &mut seat_f[5300..5400] {
        let time = row.split_once(',').unwrap().0.to_string();
        *row = format!("{time},0.00000,0.00000,0.00000");
    }
    write(&at("faults_seat.csv"), &header, &seat_f);
    write(&at("faults_floor.csv"), &header, &floor_f);
    // Run "short": 15 s.
    write(&at("short_seat.csv"), &header, &seat_d[..3000]);
    write(&at("short_floor.csv"), &header, &floor_d[..3000]);
    let mut campaign = String::from(
        "[records]\ncolumns = [\"ax\", \"ay\", \"az\"]\nrange = 40.0\nnoise = 0.003\n[settings]\nmodel = \"full_vehicle\"\n",
    );
    for (name, speed) in [
        ("rates", 5.0),
        ("late", 4.0),
        ("faults", 8.0),
        ("short", 4.0),
    ] {
        campaign.push_str(&format!(
            "[[run]]\nname = \"{name}\"\nseat = \"{name}_seat.csv\"\nfloor = \"{name}_floor.csv\"\nspeed_kmh = {speed}\n"
        ));
    }
    std::fs::write(at("CAMPAIGN.toml"), campaign).unwrap();
    let calibration = json(&harness(&[
        "calibrate",
        at("CAMPAIGN.toml").to_str().unwrap(),
        "--fit",
        "k2=5000:40000",
        "--fit",
        "c2=100:5000",
        "--fmu",
        &fmu,
        "--out",
        at("out").to_str().unwrap(),
        "--json",
    ]));
    let failed = calibration["failed_runs"].as_array().unwrap();
    assert_eq!(failed.len(), 1, "{failed:?}");
    assert_eq!(failed[0]["name"], "short");
    let error = failed[0]["error"].as_str().unwrap();
    assert!(
        error.contains("15 s") && error.contains("at least"),
        "{error}"
    );
    let runs = calibration["runs"].as_array().unwrap();
    let run = |name: &str| runs.iter().find(|run| run["name"] == name).unwrap();
    let notes = |name: &str| serde_json::to_string(&run(name)["notes"]).unwrap();
    assert!(
        notes("rates").contains("the floor record was resampled from 400 Hz to 200 Hz"),
        "{}",
        notes("rates")
    );
    let lag = run("late")["lags_s"]["floor"].as_f64().unwrap();
    assert!(
        (lag + 0.35).abs() <= 0.0051,
        "the floor started 0.35 s after the seat: {lag}"
    );
    assert!(notes("late").contains("0.35 s after"), "{}", notes("late"));
    let warnings = serde_json::to_string(&run("faults")["warnings"]).unwrap();
    assert!(
        warnings.contains("clipped") && warnings.contains("drop-outs"),
        "{warnings}"
    );
    assert!(run("faults")["segments_left_out"].as_u64().unwrap() >= 1);
    // The fit still finds the example's seat.
    let k2 = calibration["parameters"]["k2"]["value"].as_f64().unwrap();
    let c2 = calibration["parameters"]["c2"]["value"].as_f64().unwrap();
    assert!(
        (k2 / 14_000.0 - 1.0).abs() < 0.1 && (c2 / 900.0 - 1.0).abs() < 0.1,
        "{k2} {c2}"
    );
}
