//! A write that fails half-way (here: the file-size limit of `ulimit -f`, which fails writes
//! with "File too large" as a full disk fails them with "No space left") loses nothing: the
//! previous output stays whole, no temporary file is left, and the error names the file.

#![cfg(unix)]

mod common;

use std::path::Path;
use std::process::Command;

/// Runs the harness under a file-size limit of `kibibytes`, with SIGXFSZ ignored so that
/// an oversized write fails with EFBIG instead of killing the process.
fn harness_with_file_limit(kibibytes: u32, arguments: &[&str]) -> (bool, String) {
    let script = format!("trap '' XFSZ; ulimit -f {kibibytes}; exec \"$0\" \"$@\"");
    let output = Command::new("bash")
        .current_dir(common::workspace_root())
        .arg("-c")
        .arg(script)
        .arg(env!("CARGO_BIN_EXE_harness"))
        .args(arguments)
        .output()
        .expect("running bash");
    (
        output.status.success(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

fn entries(folder: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(folder)
        .unwrap()
        .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn a_simulation_csv_that_cannot_be_written_whole_keeps_the_previous_one() {
    let fmu = common::packed_fmu().to_str().unwrap().to_string();
    let folder = tempfile::tempdir().unwrap();
    let out = folder.path().join("run.csv");
    let previous = "time,seat_acceleration\n0,0\n";
    std::fs::write(&out, previous).unwrap();
    let out_text = out.to_str().unwrap();

    // The limit lets the FMU's library (about 1.5 MiB) be unpacked; 30 s at 2 ms are about
    // 15 000 rows of several columns, over 3 MiB.
    let (success, stderr) =
        harness_with_file_limit(2048, &["simulate", &fmu, "--stop", "30", "--out", out_text]);
    assert!(!success, "the write should fail");
    assert!(
        stderr.contains(out_text),
        "the error names the file: {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(std::fs::read_to_string(&out).unwrap(), previous);
    assert_eq!(entries(folder.path()), ["run.csv"]);

    // Without the limit the same command replaces the file.
    let (success, _, stderr) = common::harness(&["simulate", &fmu, "--out", out_text]);
    assert!(success, "{stderr}");
    assert!(std::fs::read_to_string(&out).unwrap().lines().count() > 5000);
}

#[test]
fn an_optimisation_that_cannot_write_all_its_results_keeps_the_previous_ones() {
    let fmu = common::packed_fmu().to_str().unwrap().to_string();
    let folder = tempfile::tempdir().unwrap();
    let out = folder.path().join("design");
    let out_text = out.to_str().unwrap();
    let run = |seed: &str| {
        common::harness(&[
            "optimize",
            &fmu,
            "--population",
            "6",
            "--generations",
            "2",
            "--stop",
            "1",
            "--seed",
            seed,
            "--no-check",
            "--out",
            out_text,
        ])
    };
    let (success, _, stderr) = run("1");
    assert!(success, "{stderr}");
    let result = out.join("result.json");
    let previous = std::fs::read(&result).unwrap();
    // The last file to be replaced cannot be: a folder stands in its place.
    let svg = out.join("convergence.svg");
    std::fs::remove_file(&svg).unwrap();
    std::fs::create_dir(&svg).unwrap();

    let (success, _, stderr) = run("2");
    assert!(!success, "the write should fail");
    assert!(
        stderr.contains("convergence.svg") && stderr.contains("it is a folder"),
        "the error names the file: {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(
        std::fs::read(&result).unwrap(),
        previous,
        "result.json was replaced"
    );
    assert_eq!(
        entries(&out),
        [
            "convergence.png",
            "convergence.svg",
            "history.csv",
            "result.json"
        ]
    );
}
