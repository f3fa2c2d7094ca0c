//! `harness simulate` works on any FMU: it simulates and writes the CSV, rates an output
//! only when asked or when the FMU marks one, and a record that cannot be rated is a warning,
//! not a failure. The other FMU is `tests/fmus/oscillator/`, built here with gcc.

mod common;

#[test]
fn another_fmu_is_simulated_without_a_rating() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    let out = folder.path().join("run.csv");
    let (ok, stdout, stderr) = common::harness(&[
        "simulate",
        fmu.to_str().unwrap(),
        "--stop",
        "2",
        "--step",
        "0.01",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{stderr}");
    assert!(!stdout.contains("ISO 2631-1"), "{stdout}");
    assert!(stderr.is_empty(), "{stderr}");
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("\"time\",\"position\",\"velocity\",\"acceleration\",\"steps\"")
    );
    assert_eq!(lines.count(), 201);
}

#[test]
fn a_record_that_cannot_be_rated_is_a_warning() {
    // 100 Hz is below the 200 Hz that Wk's 100 Hz band limit needs.
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    let out = folder.path().join("run.csv");
    let (ok, _, stderr) = common::harness(&[
        "simulate",
        fmu.to_str().unwrap(),
        "--output",
        "acceleration",
        "--step",
        "0.01",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{stderr}");
    assert!(
        stderr.contains("warning: acceleration was not rated"),
        "{stderr}"
    );
    assert!(out.is_file());

    // At 1 kHz it is rated, as `assess` rates the same CSV.
    let rated = folder.path().join("rated.csv");
    let (ok, stdout, stderr) = common::harness(&[
        "simulate",
        fmu.to_str().unwrap(),
        "--output",
        "acceleration",
        "--step",
        "0.001",
        "--out",
        rated.to_str().unwrap(),
    ]);
    assert!(ok, "{stderr}");
    assert!(stdout.contains("weighted r.m.s. a_w"), "{stdout}");
    let json = |arguments: &[&str]| -> serde_json::Value {
        let (ok, stdout, stderr) = common::harness(arguments);
        assert!(ok, "{stderr}");
        serde_json::from_str(&stdout).unwrap()
    };
    let simulated = json(&[
        "simulate",
        fmu.to_str().unwrap(),
        "--output",
        "acceleration",
        "--step",
        "0.001",
        "--json",
    ]);
    let assessed = json(&[
        "assess",
        rated.to_str().unwrap(),
        "--columns",
        "acceleration",
        "--json",
    ]);
    // The same samples through the same weighting: equal, bit for bit.
    let axis = |report: &serde_json::Value| report["axes"]["z"].clone();
    let (simulated, assessed) = (axis(&simulated["assessment"]), axis(&assessed));
    assert!(simulated["a_w"].as_f64().unwrap() > 0.0);
    for metric in ["a_w", "vdv", "mtvv", "peak", "samples"] {
        assert_eq!(simulated[metric], assessed[metric], "{metric}");
    }

    // An unknown output is still an error.
    let (ok, _, stderr) = common::harness(&["simulate", fmu.to_str().unwrap(), "--output", "nope"]);
    assert!(!ok);
    assert!(stderr.contains("unknown variable \"nope\""), "{stderr}");
}

#[test]
fn the_seat_fmu_marks_its_seat_acceleration_for_rating() {
    let fmu = common::packed_fmu().to_str().unwrap().to_string();
    let (ok, stdout, stderr) = common::harness(&["simulate", &fmu, "--stop", "2", "--json"]);
    assert!(ok, "{stderr}");
    let report: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(report["output"], "seat_acceleration");
    assert!(report["assessment"]["axes"]["z"]["a_w"].as_f64().unwrap() > 0.0);
}

/// An output beyond the magnitude the VDV can hold (1e60) is not rated, with a warning that
/// says why: no `inf` or `null` reaches the report. For `simulate` and for `cosim`.
#[test]
fn an_output_too_large_to_rate_is_a_warning_not_an_infinite_vdv() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    // Released from 1e70 m, the mass accelerates at 4e72 m/s².
    let (ok, stdout, stderr) = common::harness(&[
        "simulate",
        fmu.to_str().unwrap(),
        "--output",
        "acceleration",
        "--step",
        "0.001",
        "--set",
        "position0=1e70",
        "--json",
    ]);
    assert!(ok, "{stderr}");
    let report: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert!(report["assessment"].is_null(), "{report}");
    let warning = report["warning"].as_str().unwrap();
    assert!(
        warning.contains("beyond the magnitude of 1e60"),
        "{warning}"
    );
    assert!(!stdout.contains("inf"), "{stdout}");

    let system = common::one_component_system(
        folder.path(),
        &fmu,
        "resources/Oscillator.fmu",
        r#"<ssv:Parameter name="position0"><ssv:Real value="1e70"/></ssv:Parameter>"#,
    );
    let (ok, stdout, stderr) = common::harness(&[
        "cosim",
        system.to_str().unwrap(),
        "--output",
        "oscillator.acceleration",
        "--step",
        "0.001",
        "--json",
    ]);
    assert!(ok, "{stderr}");
    let report: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert!(report["assessment"].is_null(), "{report}");
    let warning = report["warning"].as_str().unwrap();
    assert!(
        warning.contains("beyond the magnitude of 1e60"),
        "{warning}"
    );
}

/// Only accelerations are rated: an output declared in m (the Oscillator's position) is
/// refused before the run, naming its unit, by `simulate` and `optimize`; an output declared
/// in g (through its declared type) is rated in m/s², 9.80665 times its values; the JSON
/// says each rated output's unit and where it came from.
#[test]
fn only_an_acceleration_is_rated_and_in_its_declared_unit() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    let fmu_path = fmu.to_str().unwrap();
    let rate = |fmu: &str, output: &str| {
        common::harness(&[
            "simulate", fmu, "--stop", "5", "--step", "0.002", "--output", output, "--json",
        ])
    };
    let (ok, _, stderr) = rate(fmu_path, "position");
    assert!(!ok);
    assert!(
        stderr.contains("position is declared in m, which is not a unit of acceleration"),
        "{stderr}"
    );
    let (ok, _, stderr) = common::harness(&[
        "optimize",
        fmu_path,
        "--var",
        "damping=1:20",
        "--output",
        "position",
        "--objective",
        "wk",
        "--generations",
        "1",
        "--population",
        "4",
    ]);
    assert!(!ok);
    assert!(stderr.contains("position is declared in m"), "{stderr}");

    let (ok, stdout, stderr) = rate(fmu_path, "acceleration");
    assert!(ok, "{stderr}");
    let in_metres: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let units = &in_metres["assessment"]["units"]["z"];
    assert_eq!(units["unit"], "m/s2");
    assert_eq!(units["from"], "model_description");

    // The same FMU with its acceleration typed as "g" through a declared type.
    let g_folder = folder.path().join("in_g");
    std::fs::create_dir_all(&g_folder).unwrap();
    let description = std::fs::read_to_string(
        common::workspace_root().join("tests/fmus/oscillator/modelDescription.xml"),
    )
    .unwrap();
    let typed = description
        .replace(
            "</UnitDefinitions>",
            "<Unit name=\"g\"><BaseUnit m=\"1\" s=\"-2\" factor=\"9.80665\"/></Unit>\
             </UnitDefinitions><TypeDefinitions><SimpleType name=\"AccelerationInG\">\
             <Real quantity=\"Acceleration\" unit=\"g\"/></SimpleType></TypeDefinitions>",
        )
        .replace(
            "<Real unit=\"m/s2\"/></ScalarVariable>",
            "<Real declaredType=\"AccelerationInG\"/></ScalarVariable>",
        );
    assert_ne!(typed, description);
    let binary = std::fs::read(folder.path().join("binaries/linux64/Oscillator.so")).unwrap();
    let in_g = g_folder.join("Oscillator.fmu");
    common::write_zip(
        &in_g,
        &[
            ("modelDescription.xml", typed.as_bytes()),
            ("binaries/linux64/Oscillator.so", &binary),
        ],
    );
    let (ok, stdout, stderr) = rate(in_g.to_str().unwrap(), "acceleration");
    assert!(ok, "{stderr}");
    let in_g: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert_eq!(in_g["assessment"]["units"]["z"]["unit"], "g");
    let a_w =
        |report: &serde_json::Value| report["assessment"]["axes"]["z"]["a_w"].as_f64().unwrap();
    let ratio = a_w(&in_g) / a_w(&in_metres);
    assert!((ratio - 9.80665).abs() < 1e-12 * 9.80665, "{ratio}");
}

/// The paper model's fore-aft output is zero throughout: one line says so, instead of a
/// block of zeros and dashes; `--out` into a folder that does not exist makes it.
#[test]
fn a_zero_axis_is_one_line_and_a_missing_output_folder_is_made() {
    let folder = tempfile::tempdir().unwrap();
    let out = folder.path().join("new/folder/run.csv");
    let (ok, stdout, stderr) = common::harness(&[
        "simulate",
        common::packed_fmu().to_str().unwrap(),
        "--stop",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{stderr}");
    assert!(out.is_file());
    assert!(
        stdout.contains("axis x (seat_acceleration_x): zero throughout (2 s at 500 Hz)"),
        "{stdout}"
    );
    let x_block = stdout.split("axis z").next().unwrap();
    assert!(!x_block.contains("unweighted r.m.s."), "{stdout}");
    // Nor is it drawn: its panels are left out of every figure.
    let plots = folder.path().join("plots");
    let (ok, _, stderr) = common::harness(&[
        "simulate",
        common::packed_fmu().to_str().unwrap(),
        "--stop",
        "20",
        "--plot",
        plots.to_str().unwrap(),
    ]);
    assert!(ok, "{stderr}");
    for figure in ["time_history.svg", "bands.svg", "spectrum.svg"] {
        let svg = std::fs::read_to_string(plots.join(figure)).unwrap();
        assert!(
            svg.contains("Axis z") && !svg.contains("Axis x"),
            "{figure}"
        );
    }
    // The half-car's two axes are drawn in the text's order, x before z.
    let plots = folder.path().join("half-car");
    let (ok, stdout, stderr) = common::harness(&[
        "simulate",
        common::packed_fmu().to_str().unwrap(),
        "--set",
        "model=half_car",
        "--stop",
        "20",
        "--plot",
        plots.to_str().unwrap(),
    ]);
    assert!(ok, "{stderr}");
    assert!(stdout.find("axis x").unwrap() < stdout.find("axis z").unwrap());
    for figure in ["time_history.svg", "bands.svg", "spectrum.svg"] {
        let svg = std::fs::read_to_string(plots.join(figure)).unwrap();
        let (x, z) = (svg.find("Axis x").unwrap(), svg.find("Axis z").unwrap());
        assert!(x < z, "{figure}");
    }
}
