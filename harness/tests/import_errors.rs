//! Malformed FMUs and bad settings each give a clear error, and nothing is written outside
//! the unpacking folder.

mod common;

use harness_core::fmu::{open, Assignment, FmuError};

fn temporary() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

fn model_description() -> Vec<u8> {
    std::fs::read(common::workspace_root().join("modelDescription.xml")).unwrap()
}

fn error_text(result: Result<harness_core::fmu::Fmu, FmuError>) -> String {
    result.expect_err("opening should fail").to_string()
}

#[test]
fn a_missing_file_is_reported() {
    let message = error_text(open(std::path::Path::new("/nonexistent/model.fmu")));
    assert!(message.contains("no such file"), "{message}");
}

#[test]
fn a_file_that_is_not_a_zip_is_reported() {
    let folder = temporary();
    let path = folder.path().join("model.fmu");
    std::fs::write(&path, b"this is not a zip archive").unwrap();
    let message = error_text(open(&path));
    assert!(message.contains("not a zip archive"), "{message}");
}

#[test]
fn an_archive_without_a_model_description_is_reported() {
    let folder = temporary();
    let path = folder.path().join("model.fmu");
    common::write_zip(&path, &[("documentation/index.html", b"<html/>")]);
    let message = error_text(open(&path));
    assert!(message.contains("no modelDescription.xml"), "{message}");
}

#[test]
fn an_archive_without_a_binary_for_this_platform_is_reported() {
    let folder = temporary();
    let path = folder.path().join("model.fmu");
    let description = model_description();
    common::write_zip(
        &path,
        &[
            ("modelDescription.xml", &description),
            ("binaries/win64/SeatHarvester.dll", b"MZ"),
        ],
    );
    let message = error_text(open(&path));
    assert!(
        message.contains("no binary for this platform") && message.contains("linux64"),
        "{message}"
    );
}

#[test]
fn entries_escaping_the_folder_are_refused_and_nothing_is_written() {
    let folder = temporary();
    let description = model_description();
    for (index, (entry, reason)) in [
        ("../escaped.txt", "\"..\" component"),
        ("binaries/../../escaped.txt", "\"..\" component"),
        ("/tmp/escaped-absolute.txt", "absolute path"),
    ]
    .into_iter()
    .enumerate()
    {
        let path = folder.path().join(format!("model-{index}.fmu"));
        common::write_zip(
            &path,
            &[("modelDescription.xml", &description), (entry, b"escaped")],
        );
        let message = error_text(open(&path));
        assert!(
            message.contains(entry) && message.contains(reason),
            "{message}"
        );
    }
    assert!(!folder.path().parent().unwrap().join("escaped.txt").exists());
    assert!(!std::path::Path::new("/tmp/escaped-absolute.txt").exists());
}

#[test]
fn broken_xml_is_reported() {
    let folder = temporary();
    let path = folder.path().join("model.fmu");
    common::write_zip(
        &path,
        &[(
            "modelDescription.xml",
            b"<fmiModelDescription fmiVersion=\"2.0\" modelName=",
        )],
    );
    let message = error_text(open(&path));
    assert!(
        message.contains("not a valid FMI 2.0 or 3.0 model description"),
        "{message}"
    );
}

#[test]
fn another_fmi_version_is_reported() {
    let folder = temporary();
    let path = folder.path().join("model.fmu");
    common::write_zip(
        &path,
        &[("modelDescription.xml", b"<?xml version=\"1.0\"?><fmiModelDescription fmiVersion=\"1.0\" modelName=\"m\" guid=\"x\"/>")],
    );
    let message = error_text(open(&path));
    assert!(
        message.contains("is FMI 1.0; this master imports FMI 2.0 and FMI 3.0"),
        "{message}"
    );
    // An FMI 3.0 description is read as 3.0: one without a CoSimulation element is refused
    // for that.
    common::write_zip(
        &path,
        &[("modelDescription.xml", b"<?xml version=\"1.0\"?><fmiModelDescription fmiVersion=\"3.0\" modelName=\"m\" instantiationToken=\"x\"><ModelVariables/><ModelStructure/></fmiModelDescription>")],
    );
    let message = error_text(open(&path));
    assert!(
        message.contains("does not support Co-Simulation"),
        "{message}"
    );
}

#[test]
fn a_folder_without_a_model_description_is_reported() {
    let folder = temporary();
    let message = error_text(open(folder.path()));
    assert!(message.contains("no modelDescription.xml"), "{message}");
}

#[test]
fn unknown_variables_and_out_of_range_values_are_refused() {
    let fmu = open(common::packed_fmu()).unwrap();
    let unknown = Assignment::parse(&fmu.info, "K2=5000")
        .unwrap_err()
        .to_string();
    assert!(
        unknown.contains("unknown variable \"K2\"") && unknown.contains("did you mean k2"),
        "{unknown}"
    );
    // Only names close to what was typed: a typo finds its name, not a one-letter one it
    // happens to contain.
    let typo = Assignment::parse(&fmu.info, "seat_travl=1")
        .unwrap_err()
        .to_string();
    assert!(typo.contains("did you mean seat_travel?"), "{typo}");
    let below = Assignment::parse(&fmu.info, "m2=-5")
        .unwrap_err()
        .to_string();
    assert!(
        below.contains("m2") && below.contains("below its minimum 0"),
        "{below}"
    );
    let not_a_number = Assignment::parse(&fmu.info, "k2=soft")
        .unwrap_err()
        .to_string();
    assert!(not_a_number.contains("not a real number"), "{not_a_number}");
    let output = Assignment::parse(&fmu.info, "seat_acceleration=1")
        .unwrap_err()
        .to_string();
    assert!(output.contains("only parameters and inputs"), "{output}");
    let integer = Assignment::parse(&fmu.info, "seed=1.5")
        .unwrap_err()
        .to_string();
    assert!(integer.contains("32-bit integer"), "{integer}");
    let malformed = Assignment::parse(&fmu.info, "k2").unwrap_err().to_string();
    assert!(malformed.contains("NAME=VALUE"), "{malformed}");
}

#[test]
fn a_value_the_fmu_refuses_is_reported_with_its_message() {
    // m2 = 0 passes the declared min = 0 but the FMU requires m2 > 0.
    let fmu = open(common::packed_fmu()).unwrap();
    let assignment = Assignment::parse(&fmu.info, "m2=0").unwrap();
    let experiment = harness_core::fmu::Experiment::new(0.0, 1.0, 0.002).unwrap();
    let message = harness_core::fmu::simulate(&fmu, &[assignment], &experiment, &[])
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("m2") && message.contains("greater than zero"),
        "{message}"
    );
}

#[test]
fn the_command_line_reports_errors_without_panicking() {
    let folder = temporary();
    let not_zip = folder.path().join("broken.fmu");
    std::fs::write(&not_zip, b"nope").unwrap();
    let fmu = common::packed_fmu().to_str().unwrap().to_string();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["info", not_zip.to_str().unwrap()], "not a zip archive"),
        (
            vec!["simulate", &fmu, "--set", "k9=1"],
            "unknown variable \"k9\"",
        ),
        (
            vec!["simulate", &fmu, "--set", "c2=-3"],
            "below its minimum",
        ),
        (vec!["simulate", &fmu, "--stop", "-1"], "stop time"),
        (
            vec!["simulate", &fmu, "--output", "nothing"],
            "unknown variable \"nothing\"",
        ),
        (
            vec!["assess", "/nonexistent.csv", "--columns", "a"],
            "/nonexistent.csv",
        ),
        (
            vec!["assess", "run.csv", "--columns", "a", "--hours", "-1"],
            "-1 h is not a daily exposure: it must lie in (0, 24] hours",
        ),
        (
            vec!["simulate", &fmu, "--settle", "-2"],
            "-2 s must be finite and not negative",
        ),
        (
            vec!["optimize", &fmu, "--population", "100000000"],
            "population size must be at most 100000",
        ),
    ];
    for (arguments, expected) in cases {
        let (success, _, stderr) = common::harness(&arguments);
        assert!(!success, "{arguments:?} should fail");
        assert!(
            stderr.starts_with("error:") && stderr.contains(expected),
            "{arguments:?}: {stderr}"
        );
        assert!(!stderr.contains("panicked"), "{arguments:?}: {stderr}");
    }
}

#[test]
fn more_threads_than_cores_are_capped_not_spawned() {
    let fmu = common::packed_fmu().to_str().unwrap().to_string();
    let (success, stdout, stderr) = common::harness(&[
        "optimize",
        &fmu,
        "--population",
        "4",
        "--generations",
        "1",
        "--stop",
        "0.5",
        "--threads",
        "20000",
        "--no-check",
        "--json",
    ]);
    assert!(success, "{stderr}");
    let report: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    assert_eq!(report["threads"].as_u64(), Some(cores as u64));
}

/// A command whose reader goes away (`harness info … | head -1`) ends quietly: no panic
/// message, exit code 0.
#[test]
fn a_closed_pipe_ends_a_command_quietly() {
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(["info", common::packed_fmu().to_str().unwrap()])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // The reader goes before the command has unpacked the FMU and printed anything.
    drop(child.stdout.take());
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{:?}: {stderr}", output.status);
    assert!(!stderr.contains("panicked"), "{stderr}");
}

/// `harness info` names the platforms the archive has a library for, from its directory.
#[test]
fn info_lists_the_platforms_of_the_archive() {
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(["info", common::packed_fmu().to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert!(output.status.success());
    let info: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let platforms: Vec<String> = serde_json::from_value(info["platforms"].clone()).unwrap();
    assert!(platforms.contains(&"linux64".to_string()), "{platforms:?}");
    if std::env::var("SEAT_WIN64_TESTS").as_deref() == Ok("required") {
        assert_eq!(platforms, ["linux64", "win64"]);
    }
    // A folder with no binaries/ has none.
    let folder = tempfile::tempdir().unwrap();
    let platforms =
        harness_core::fmu::binary_platforms(folder.path(), "SeatHarvester", &Default::default())
            .unwrap();
    assert!(platforms.is_empty());
}
