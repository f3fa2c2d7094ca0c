//! `harness assess` as a vibration meter's software, run as a user would on the example
//! records of `examples/records` (made by `scripts/make_example_records.py`): every layout
//! read, a folder of records with its summary CSV (a bad file reported in its row, the others
//! assessed), a WAV export with its calibration, three tasks combined into the day, and the
//! self-contained HTML report with its tables and figures.

use std::path::{Path, PathBuf};
use std::process::Output;

fn records() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/records")
}

fn record(name: &str) -> String {
    records().join(name).display().to_string()
}

fn assess(arguments: &[&str]) -> Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_harness"))
        .arg("assess")
        .args(arguments)
        .output()
        .unwrap()
}

fn json(output: &Output) -> serde_json::Value {
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).unwrap()
}

fn a_w(report: &serde_json::Value, axis: &str) -> f64 {
    report["axes"][axis]["a_w"].as_f64().unwrap()
}

/// The r.m.s. of the Z column of `day/road_in_g.csv`, m/s², computed here from the file (in g,
/// comma-separated; about zero, as `assess` reports the unweighted r.m.s.).
fn road_record_z_rms() -> f64 {
    let text = std::fs::read_to_string(record("day/road_in_g.csv")).unwrap();
    let values: Vec<f64> = text
        .lines()
        .skip(1)
        .map(|line| line.rsplit(',').next().unwrap().parse::<f64>().unwrap() * 9.80665)
        .collect();
    // About the mean, as `assess` reports the unweighted r.m.s. (the shocks are not
    // symmetric: their mean is 0.0141 m/s²).
    let mean = values.iter().sum::<f64>() / values.len() as f64;
    (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / values.len() as f64).sqrt()
}

/// Each example is read at its rate and in m/s²: the script (`scripts/make_example_records.py`)
/// scaled each seat's z noise to an r.m.s. of 0.55, 0.35, 0.5 and 0.5 m/s² (about a mean of
/// nought); the road record adds shocks to its 0.45 m/s², so its r.m.s. about its mean is
/// computed from the file. Read in g as if
/// m/s², a record would be 9.8 times lower; at the wrong rate, its a_w would move.
#[test]
fn every_example_record_is_read_at_its_rate_and_in_m_per_s2() {
    for (name, extra, rate, z_rms) in [
        ("day/field_semicolon.csv", vec![], 1000.0, 0.55),
        ("day/headland_preamble.csv", vec![], 1000.0, 0.35),
        ("day/road_in_g.csv", vec![], 1000.0, road_record_z_rms()),
        ("rate_only.csv", vec!["--rate", "1000"], 1000.0, 0.5),
        ("milliseconds_1024hz.csv", vec![], 1024.0, 0.5),
    ] {
        let columns = if name == "rate_only.csv" {
            "ax,ay,az"
        } else {
            "X,Y,Z"
        };
        let path = record(name);
        let mut arguments = vec![path.as_str(), "--columns", columns, "--json"];
        arguments.extend(extra);
        let report = json(&assess(&arguments));
        let z = &report["axes"]["z"];
        assert!(
            (z["sample_rate_hz"].as_f64().unwrap() / rate - 1.0).abs() < 1e-6,
            "{name}: {}",
            z["sample_rate_hz"]
        );
        // x below z, as made.
        let rms = z["rms"].as_f64().unwrap();
        // What remains is the files' rounding to 5 or 6 decimals: 4e-8 measured.
        assert!(
            (rms / z_rms - 1.0).abs() < 1e-6,
            "{name}: z r.m.s. {rms} m/s2, made {z_rms} m/s2"
        );
        assert!(a_w(&report, "x") < a_w(&report, "z"), "{name}");
    }
}

#[test]
fn a_wav_export_needs_its_calibration_and_then_reads_like_the_meter() {
    let path = record("meter_4g.wav");
    // Without its calibration the command line is incomplete: a wrong argument.
    let refused = assess(&[&path]);
    assert_eq!(refused.status.code(), Some(2));
    let message = String::from_utf8_lossy(&refused.stderr);
    assert!(message.contains("--calibration"), "{message}");
    // Full scale 4 g, in g or in m/s²: the same numbers.
    let in_g = json(&assess(&[
        &path,
        "--calibration",
        "4",
        "--unit",
        "g",
        "--json",
    ]));
    let in_si = json(&assess(&[&path, "--calibration", "39.2266", "--json"]));
    for axis in ["x", "y", "z"] {
        assert!((a_w(&in_g, axis) / a_w(&in_si, axis) - 1.0).abs() < 1e-9);
    }
    let rms = in_g["axes"]["z"]["rms"].as_f64().unwrap();
    assert!((rms / 0.5 - 1.0).abs() < 0.01, "z r.m.s. {rms}, made 0.5");
    assert_eq!(in_g["sources"]["x"], "channel 1");
}

#[test]
fn a_folder_of_records_gives_one_summary_row_each_and_a_bad_file_its_error() {
    let folder = tempfile::tempdir().unwrap();
    for name in ["field_semicolon.csv", "road_in_g.csv"] {
        std::fs::copy(records().join("day").join(name), folder.path().join(name)).unwrap();
    }
    std::fs::write(folder.path().join("broken.csv"), "time,X,Y,Z\n0,1,2\n").unwrap();
    let summary = folder.path().join("out/summary.csv");
    let output = assess(&[
        folder.path().to_str().unwrap(),
        "--columns",
        "X,Y,Z",
        "--summary",
        summary.to_str().unwrap(),
    ]);
    // The bad file fails the run, after the others were assessed and the summary written.
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("broken.csv"), "{stderr}");
    assert!(stderr.contains("1 of 3 records"), "{stderr}");
    let mut reader = csv::Reader::from_path(&summary).unwrap();
    let headers = reader.headers().unwrap().clone();
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 3);
    let column = |name: &str| headers.iter().position(|header| header == name).unwrap();
    assert!(rows[0][column("file")].ends_with("broken.csv"));
    assert!(!rows[0][column("error")].is_empty());
    assert!(rows[1][column("file")].ends_with("field_semicolon.csv"));
    let a8: f64 = rows[1][column("a8_m_s2")].parse().unwrap();
    // The summary's numbers are those of the record assessed alone.
    let alone = json(&assess(&[
        &record("day/field_semicolon.csv"),
        "--columns",
        "X,Y,Z",
        "--json",
    ]));
    assert_eq!(a8, alone["a8"].as_f64().unwrap());
    assert_eq!(&rows[2][column("crest_factor_above_9")], "true");
}

#[test]
fn three_tasks_make_the_day_and_the_report_shows_it() {
    let folder = tempfile::tempdir().unwrap();
    let report = folder.path().join("day.html");
    let plots = folder.path().join("figures");
    let field = format!("field={}:5", record("day/field_semicolon.csv"));
    let headland = format!("headland={}:1.5", record("day/headland_preamble.csv"));
    let road = format!("road={}:1", record("day/road_in_g.csv"));
    let arguments = [
        "--columns",
        "X,Y,Z",
        "--task",
        &field,
        "--task",
        &headland,
        "--task",
        &road,
    ];
    let mut with_json = arguments.to_vec();
    with_json.push("--json");
    let day = json(&assess(&with_json));
    // The day's A(8) is the root-sum-square of the tasks' partial exposures, per axis.
    let daily = &day["daily"];
    for axis in ["x", "y", "z"] {
        let sum: f64 = day["records"]
            .as_array()
            .unwrap()
            .iter()
            .map(|task| {
                task["assessment"]["exposures"][axis]["partial_a8"]
                    .as_f64()
                    .unwrap()
                    .powi(2)
            })
            .sum();
        let combined = daily["a8_per_axis"][axis].as_f64().unwrap();
        assert!((combined - sum.sqrt()).abs() < 1e-12, "axis {axis}");
    }
    assert_eq!(daily["exposure_hours"].as_f64().unwrap(), 7.5);
    // The road's shocks carry the day's VDV above the action value: --exit-code says 3.
    assert!(daily["vdv"].as_f64().unwrap() > 9.1);
    let mut batch = arguments.to_vec();
    batch.push("--exit-code");
    assert_eq!(assess(&batch).status.code(), Some(3));

    let mut with_report = arguments.to_vec();
    with_report.extend([
        "--report",
        report.to_str().unwrap(),
        "--plot",
        plots.to_str().unwrap(),
    ]);
    let output = assess(&with_report);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        text.contains("Daily exposure of 3 task(s), 7.5 h"),
        "{text}"
    );
    let page = std::fs::read_to_string(&report).unwrap();
    assert!(page.contains("Daily exposure of 3 tasks"));
    assert!(page.contains("the day"));
    assert!(page.contains("crest factor is above 9"));
    // Three figures per task, embedded.
    assert_eq!(page.matches("src=\"data:image/png;base64,").count(), 9);
    for task in ["field", "headland", "road"] {
        for file in [
            "time_history.png",
            "bands.svg",
            "spectrum.csv",
            "bands.csv",
            "time_history.csv",
        ] {
            assert!(plots.join(task).join(file).is_file(), "{task}/{file}");
        }
    }
    // The bands' data: 23 bands per axis, 0.5 to 80 Hz.
    let bands = std::fs::read_to_string(plots.join("road/bands.csv")).unwrap();
    assert_eq!(bands.lines().count(), 1 + 3 * 23);
}

/// A day recorded with two meters: the road's CSV names its columns ax, ay, az, the field's
/// X, Y, Z. The road task names its own columns after its hours and the day equals the day
/// of the same data under one naming.
#[test]
fn a_task_from_another_meter_names_its_own_columns() {
    let folder = tempfile::tempdir().unwrap();
    let original = std::fs::read_to_string(record("day/road_in_g.csv")).unwrap();
    let (header, rest) = original.split_once('\n').unwrap();
    assert_eq!(header, "time,X [g],Y [g],Z [g]");
    let renamed = folder.path().join("other_meter.csv");
    std::fs::write(&renamed, format!("time,ax [g],ay [g],az [g]\n{rest}")).unwrap();
    let field = format!("field={}:5", record("day/field_semicolon.csv"));
    let day_of = |road: &str| {
        let output = assess(&[
            "--columns",
            "X,Y,Z",
            "--task",
            &field,
            "--task",
            road,
            "--json",
        ]);
        (output.status.code(), json(&output))
    };
    let (code, one_naming) = day_of(&format!("road={}:1", record("day/road_in_g.csv")));
    assert_eq!(code, Some(0));
    let (code, two_meters) = day_of(&format!("road={}:1:ax,ay,az", renamed.display()));
    assert_eq!(code, Some(0));
    for measure in ["a8", "vdv"] {
        assert_eq!(
            two_meters["daily"][measure], one_naming["daily"][measure],
            "{measure}"
        );
    }
    // Without its own columns the road task lacks X: the day is not combined.
    let shared = assess(&[
        "--columns",
        "X,Y,Z",
        "--task",
        &field,
        "--task",
        &format!("road={}:1", renamed.display()),
    ]);
    assert_ne!(shared.status.code(), Some(0));
    let stderr = String::from_utf8_lossy(&shared.stderr);
    assert!(stderr.contains("ax"), "{stderr}");
}

#[test]
fn task_and_record_arguments_are_checked() {
    let refused = assess(&["--columns", "X", "--task", "field.csv:5"]);
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("NAME=FILE:HOURS"));
    let both = assess(&[
        &record("day/road_in_g.csv"),
        "--columns",
        "X,Y,Z",
        "--task",
        "a=b.csv:1",
    ]);
    assert!(String::from_utf8_lossy(&both.stderr).contains("not both"));
    let none = assess(&["--columns", "X"]);
    assert!(String::from_utf8_lossy(&none.stderr).contains("no record given"));
}

/// The floor and the seat of `floor_and_seat.csv`, measured together: SEAT % is the ratio of
/// the two a_w, and the transmissibility peaks where the script's suspension (1.5 Hz,
/// damping 0.3: |H| = 1.98 at 1.38 Hz, analytically) does.
#[test]
fn a_floor_record_gives_the_seat_transmissibility() {
    let pair = record("floor_and_seat.csv");
    let report = json(&assess(&[
        &pair,
        "--columns",
        "seat_z",
        "--floor",
        &pair,
        "--floor-columns",
        "floor_z",
        "--json",
    ]));
    let seat = a_w(&report, "z");
    let floor = a_w(
        &json(&assess(&[&pair, "--columns", "floor_z", "--json"])),
        "z",
    );
    let z = &report["transmissibility"]["axes"]["z"];
    let percent = z["seat_percent"].as_f64().unwrap();
    assert!((percent - 100.0 * seat / floor).abs() < 1e-9, "{percent}");
    let frequencies: Vec<f64> = serde_json::from_value(z["frequency_hz"].clone()).unwrap();
    let values: Vec<f64> = serde_json::from_value(z["transmissibility"].clone()).unwrap();
    let (peak_frequency, peak) = frequencies
        .iter()
        .zip(&values)
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map(|(f, v)| (*f, *v))
        .unwrap();
    // The analytic peak of (2ζωs + ω²)/(s² + 2ζωs + ω²) for ζ = 0.3, f = 1.5 Hz.
    let analytic = |f: f64| {
        let r = f / 1.5;
        ((1.0 + (0.6 * r).powi(2)) / ((1.0 - r * r).powi(2) + (0.6 * r).powi(2))).sqrt()
    };
    let (best_f, best) = (1..400)
        .map(|k| 0.5 + k as f64 * 0.005)
        .map(|f| (f, analytic(f)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    assert!(
        (peak / best - 1.0).abs() < 0.05,
        "peak {peak} against {best}"
    );
    assert!(
        (peak_frequency - best_f).abs() < 0.15,
        "at {peak_frequency} Hz against {best_f}"
    );
    // With several seat records there is no one floor.
    let refused = assess(&[&pair, &pair, "--columns", "seat_z", "--floor", &pair]);
    assert!(String::from_utf8_lossy(&refused.stderr).contains("one seat record"));
}

/// Every axis says the unit it was read in and where that came from, in the text and the
/// JSON; a record in g read without a unit is 9.81 times low, and the data say so: a
/// DC-coupled vertical channel's mean near 1, or an a_w too low for a seat that would be a
/// seat's in g. A WAV export read without `--unit` is warned of the same way.
#[test]
fn each_axis_states_its_unit_and_an_assumed_unit_the_data_contradict_is_a_warning() {
    // The units row, the header, --unit and nothing.
    let headland = json(&assess(&[
        &record("day/headland_preamble.csv"),
        "--columns",
        "X,Y,Z",
        "--json",
    ]));
    assert_eq!(headland["units"]["z"]["unit"], "m/s^2");
    assert_eq!(headland["units"]["z"]["from"], "units_row");
    let road = json(&assess(&[
        &record("day/road_in_g.csv"),
        "--columns",
        "X,Y,Z",
        "--json",
    ]));
    assert_eq!(road["units"]["z"]["unit"], "g");
    assert_eq!(road["units"]["z"]["from"], "header");
    assert_eq!(road["warnings"].as_array().unwrap().len(), 0);

    // The road record in g, its units taken out of the header: AC-coupled, then with
    // gravity on z (DC-coupled).
    let folder = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(record("day/road_in_g.csv")).unwrap();
    let plain = text.replacen("time,X [g],Y [g],Z [g]", "time,X,Y,Z", 1);
    let ac = folder.path().join("ac.csv");
    std::fs::write(&ac, &plain).unwrap();
    let dc = folder.path().join("dc.csv");
    let with_gravity: Vec<String> = plain
        .lines()
        .enumerate()
        .map(|(index, line)| {
            if index == 0 {
                return line.to_string();
            }
            let (rest, z) = line.rsplit_once(',').unwrap();
            format!("{rest},{:.6}", z.parse::<f64>().unwrap() + 1.0)
        })
        .collect();
    std::fs::write(&dc, with_gravity.join("\n") + "\n").unwrap();
    for (file, sign) in [(&ac, "read in g it would be"), (&dc, "probably in g")] {
        let path = file.display().to_string();
        let output = assess(&[&path, "--columns", "X,Y,Z", "--json"]);
        let report = json(&output);
        assert_eq!(report["units"]["z"]["from"], "assumed", "{path}");
        let warnings = report["warnings"].as_array().unwrap();
        assert!(
            warnings.iter().any(|warning| {
                let warning = warning.as_str().unwrap();
                warning.contains("axis z") && warning.contains(sign) && warning.contains("--unit g")
            }),
            "{path}: {warnings:?}"
        );
        let text = assess(&[&path, "--columns", "X,Y,Z"]);
        let shown = String::from_utf8_lossy(&text.stdout);
        assert!(
            shown.contains("warning: axis z")
                && shown.contains("read in                   m/s2, assumed"),
            "{shown}"
        );
        // Given its unit, the same record is read as the original and warns of nothing.
        let given = json(&assess(&[
            &path,
            "--columns",
            "X,Y,Z",
            "--unit",
            "g",
            "--json",
        ]));
        assert_eq!(given["units"]["z"]["from"], "flag");
        assert_eq!(given["warnings"].as_array().unwrap().len(), 0, "{path}");
        if file == &ac {
            assert_eq!(a_w(&given, "z"), a_w(&road, "z"));
        }
    }

    // The meter's WAV export, its calibration in g: without --unit the warning names it.
    let wav = record("meter_4g.wav");
    let without = json(&assess(&[&wav, "--calibration", "4", "--json"]));
    assert_eq!(without["units"]["z"]["from"], "assumed");
    assert!(
        without["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .any(|warning| warning.as_str().unwrap().contains("--unit g")),
        "{without}"
    );
    let with = json(&assess(&[
        &wav,
        "--calibration",
        "4",
        "--unit",
        "g",
        "--json",
    ]));
    assert_eq!(with["units"]["z"]["unit"], "g");
    assert_eq!(with["warnings"].as_array().unwrap().len(), 0);
}

/// The small things a user meets first: a column named in another case is found (as the
/// time column is), a record without its columns named lists its header, a record without
/// a time column points to --rate, and an output folder that does not exist is made.
#[test]
fn columns_are_found_in_any_case_and_what_is_missing_is_named() {
    let road = record("day/road_in_g.csv");
    let exact = json(&assess(&[&road, "--columns", "X,Y,Z", "--json"]));
    let lower = json(&assess(&[&road, "--columns", "x,y,z", "--json"]));
    assert_eq!(a_w(&exact, "z"), a_w(&lower, "z"));

    let unnamed = assess(&[&road]);
    assert_eq!(unnamed.status.code(), Some(2));
    let message = String::from_utf8_lossy(&unnamed.stderr);
    assert!(
        message.contains("--columns is required")
            && message.contains("(its header has: time, X, Y, Z)"),
        "{message}"
    );
    // The meter's export with a preamble and a units row: its header, not its preamble.
    let headland = assess(&[&record("day/headland_preamble.csv")]);
    let message = String::from_utf8_lossy(&headland.stderr);
    assert!(
        message.contains("(its header has: Time, X, Y, Z)"),
        "{message}"
    );

    let no_time = assess(&[&record("rate_only.csv"), "--columns", "ax,ay,az"]);
    assert_eq!(no_time.status.code(), Some(2));
    let message = String::from_utf8_lossy(&no_time.stderr);
    assert!(
        message.contains("no time column") && message.contains("--rate HZ"),
        "{message}"
    );

    let folder = tempfile::tempdir().unwrap();
    let summary = folder.path().join("not/yet/made/summary.csv");
    let written = assess(&[
        &road,
        "--columns",
        "X,Y,Z",
        "--summary",
        summary.to_str().unwrap(),
    ]);
    assert!(
        written.status.success(),
        "{}",
        String::from_utf8_lossy(&written.stderr)
    );
    assert!(summary.is_file());
}

/// A DC-coupled vertical pad reads gravity: the same vibration with 9.81 m/s² added has the
/// same unweighted r.m.s. (about the mean), a_w and VDV, and its mean is reported apart, in
/// the JSON, the text and the report.
#[test]
fn gravity_on_a_vertical_pad_is_the_mean_not_the_rms() {
    let folder = tempfile::tempdir().unwrap();
    let write = |name: &str, offset: f64| {
        let mut text = String::from("time,az\n");
        for n in 0..20_000 {
            let time = f64::from(n) / 500.0;
            let value = offset
                + 0.8 * (2.0 * std::f64::consts::PI * 4.0 * time).sin()
                + 0.3 * (2.0 * std::f64::consts::PI * 11.0 * time).cos();
            text.push_str(&format!("{time},{value}\n"));
        }
        let path = folder.path().join(name);
        std::fs::write(&path, text).unwrap();
        path.display().to_string()
    };
    let (plain, lifted) = (write("plain.csv", 0.0), write("gravity.csv", 9.81));
    let axis =
        |path: &str| json(&assess(&[path, "--columns", "az", "--json"]))["axes"]["z"].clone();
    let (plain, lifted_axis) = (axis(&plain), axis(&lifted));
    let value = |axis: &serde_json::Value, key: &str| axis[key].as_f64().unwrap();
    // (0.8² + 0.3²)/2 over whole periods.
    let expected_rms = ((0.64 + 0.09) / 2.0f64).sqrt();
    for axis in [&plain, &lifted_axis] {
        assert!(
            (value(axis, "rms") / expected_rms - 1.0).abs() < 1e-6,
            "{axis}"
        );
    }
    assert!((value(&lifted_axis, "rms") / value(&plain, "rms") - 1.0).abs() < 1e-9);
    assert!((value(&lifted_axis, "a_w") / value(&plain, "a_w") - 1.0).abs() < 1e-9);
    assert!((value(&lifted_axis, "mean") - 9.81).abs() < 1e-9);
    assert!(value(&plain, "mean").abs() < 1e-9);
    let text = assess(&[&lifted, "--columns", "az"]);
    let text = String::from_utf8_lossy(&text.stdout).to_string();
    assert!(
        text.contains("    mean                          9.8100 m/s2")
            && text.contains("    unweighted r.m.s.             0.6042 m/s2 (about the mean)"),
        "{text}"
    );
    let report = folder.path().join("gravity.html");
    let output = assess(&[
        &lifted,
        "--columns",
        "az",
        "--report",
        report.to_str().unwrap(),
    ]);
    assert!(output.status.success());
    let page = std::fs::read_to_string(&report).unwrap();
    assert!(
        page.contains("<td>mean (m/s²)</td><td>9.810</td>")
            && page.contains("<td>unweighted r.m.s. about the mean (m/s²)</td><td>0.6042</td>"),
        "{page}"
    );
}
