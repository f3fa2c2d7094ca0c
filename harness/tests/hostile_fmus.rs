//! FMUs that misbehave inside the master: invalid status values, a hostile logger, fmi2Fatal,
//! missing functions and a binary for another CPU. Each is an error naming the `.fmu` and the
//! fault; none crashes or aborts the harness. The FMU is `tests/fmus/oscillator/`, built here
//! with gcc and told how to misbehave by `OSCILLATOR_MISBEHAVIOUR`.

mod common;

use std::path::Path;
use std::process::Command;

/// Runs `harness simulate FMU` with the misbehaviour; returns (exit code, stderr).
fn simulate(fmu: &Path, misbehaviour: &str, environment: &[(&str, &str)]) -> (Option<i32>, String) {
    simulate_with(fmu, misbehaviour, environment, &[])
}

/// [`simulate`] with more command-line `options`.
fn simulate_with(
    fmu: &Path,
    misbehaviour: &str,
    environment: &[(&str, &str)],
    options: &[&str],
) -> (Option<i32>, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_harness"))
        .args([
            "simulate",
            fmu.to_str().unwrap(),
            "--stop",
            "0.1",
            "--step",
            "0.01",
        ])
        .args(options)
        .env("OSCILLATOR_MISBEHAVIOUR", misbehaviour)
        .envs(environment.iter().copied())
        .output()
        .expect("running the harness");
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(!stderr.contains("panicked"), "{misbehaviour}: {stderr}");
    (output.status.code(), stderr)
}

#[test]
fn status_values_outside_the_standard_are_errors_not_crashes() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    for (misbehaviour, expected) in [
        (
            "status-42",
            "fmi2DoStep failed at t = 0 s: it returned the invalid status 42",
        ),
        (
            "pending",
            "fmi2DoStep failed at t = 0 s: it returned fmi2Pending",
        ),
        (
            "fatal",
            "fmi2DoStep failed at t = 0 s: it returned fmi2Fatal",
        ),
    ] {
        let (code, stderr) = simulate(&fmu, misbehaviour, &[]);
        assert_eq!(code, Some(1), "{misbehaviour}: {stderr}");
        assert!(
            stderr.contains("Oscillator.fmu") && stderr.contains(expected),
            "{misbehaviour}: {stderr}"
        );
        assert_eq!(stderr.lines().count(), 1, "one line: {stderr}");
    }
}

#[test]
fn no_call_follows_fmi2_fatal_not_even_fmi2_free_instance() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    let marker = folder.path().join("freed-after-fatal");
    let marker_text = marker.to_str().unwrap();
    let (code, _) = simulate(
        &fmu,
        "fatal",
        &[("OSCILLATOR_FREED_AFTER_FATAL", marker_text)],
    );
    assert_eq!(code, Some(1));
    assert!(
        !marker.exists(),
        "fmi2FreeInstance was called after fmi2Fatal"
    );
}

#[test]
fn a_hostile_logger_call_is_shown_safely() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    let (code, stderr) = simulate(&fmu, "hostile-logger", &[]);
    assert_eq!(code, Some(1), "{stderr}");
    // NULL names, statuses 5 and 42, directives inside an argument and a %s without an
    // argument neither crash nor abort; the error shows the FMU's last message. (How each
    // message is formatted is tested on the logger itself, in `fmu::instance`.)
    assert!(
        stderr.contains("Oscillator.fmu") && stderr.contains("fmi2Error: last words"),
        "{stderr}"
    );
}

#[test]
fn a_library_without_the_fmi_functions_is_refused_before_any_call() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator_with(folder.path(), &["-DWITHOUT_DO_STEP"], |binary| binary);
    let (code, stderr) = simulate(&fmu, "", &[]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.contains("Oscillator.fmu")
            && stderr.contains("binaries/linux64/Oscillator.so")
            && stderr.contains("does not export the FMI 2.0 Co-Simulation functions fmi2DoStep"),
        "{stderr}"
    );
}

#[test]
fn a_library_cut_short_is_refused_before_loading() {
    // Loading a library whose segments lie beyond the end of its file maps pages that do
    // not exist: the first touch kills the process with SIGBUS. It is refused instead.
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator_with(folder.path(), &[], |mut binary| {
        binary.truncate(4096);
        binary
    });
    let (code, stderr) = simulate(&fmu, "", &[]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.contains("Oscillator.fmu")
            && stderr.contains("binaries/linux64/Oscillator.so")
            && (stderr.contains("cut short") || stderr.contains("cannot be read as one")),
        "{stderr}"
    );
}

#[test]
fn a_binary_for_another_cpu_or_not_a_library_is_refused_before_loading() {
    let folder = tempfile::tempdir().unwrap();
    // The same library with its ELF machine set to 64-bit ARM.
    let fmu = common::oscillator_with(folder.path(), &[], |mut binary| {
        binary[18..20].copy_from_slice(&183u16.to_le_bytes());
        binary
    });
    let (code, stderr) = simulate(&fmu, "", &[]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.contains("Oscillator.fmu")
            && stderr.contains("it is built for 64-bit ARM, this machine is x86-64"),
        "{stderr}"
    );

    let other = tempfile::tempdir().unwrap();
    let fmu = common::oscillator_with(other.path(), &[], |_| {
        b"#!/bin/sh\necho not a library\n".to_vec()
    });
    let (code, stderr) = simulate(&fmu, "", &[]);
    assert_eq!(code, Some(1), "{stderr}");
    assert!(
        stderr.contains("Oscillator.fmu") && stderr.contains("is not a Linux shared library"),
        "{stderr}"
    );
    assert!(
        !stderr.contains("/tmp/harness-fmu"),
        "the temporary path is not shown: {stderr}"
    );
}

#[test]
fn in_a_child_process_a_crash_an_abort_or_a_hang_is_an_error_of_the_run() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    for (misbehaviour, options, expected) in [
        (
            "crash",
            &[][..],
            "the FMU's process died (killed by signal 11 (SIGSEGV: a crash))",
        ),
        (
            "abort",
            &[][..],
            "the FMU's process died (killed by signal 6 (SIGABRT: an abort))",
        ),
        (
            "hang",
            &["--timeout", "0.5"][..],
            "did not finish within 1.5 s and was stopped",
        ),
    ] {
        let temporary = tempfile::tempdir().unwrap();
        let isolated: Vec<&str> = std::iter::once("--isolate")
            .chain(options.iter().copied())
            .collect();
        let (code, stderr) = simulate_with(
            &fmu,
            misbehaviour,
            &[("TMPDIR", temporary.path().to_str().unwrap())],
            &isolated,
        );
        assert_eq!(code, Some(1), "{misbehaviour}: {stderr}");
        assert!(
            stderr.contains("Oscillator.fmu") && stderr.contains(expected),
            "{misbehaviour}: {stderr}"
        );
        let left = common::entries_left(temporary.path());
        assert!(left.is_empty(), "{misbehaviour} left {left:?}");
    }
    // A well-behaved run in a child process writes the same CSV as in this process.
    let direct = folder.path().join("direct.csv");
    let isolated = folder.path().join("isolated.csv");
    for (out, isolate) in [(&direct, false), (&isolated, true)] {
        let mut command = Command::new(env!("CARGO_BIN_EXE_harness"));
        command.args([
            "simulate",
            fmu.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        if isolate {
            command.arg("--isolate");
        }
        assert!(command
            .env_remove("OSCILLATOR_MISBEHAVIOUR")
            .status()
            .unwrap()
            .success());
    }
    assert_eq!(
        std::fs::read(&direct).unwrap(),
        std::fs::read(&isolated).unwrap()
    );
}

#[test]
fn a_run_longer_than_its_timeout_is_stopped_with_an_error() {
    let fmu = common::packed_fmu().to_str().unwrap().to_string();
    let started = std::time::Instant::now();
    let (success, _, stderr) =
        common::harness(&["simulate", &fmu, "--stop", "1e6", "--timeout", "1"]);
    assert!(!success);
    assert!(
        stderr.contains("SeatHarvester.fmu") && stderr.contains("longer than its limit of 1 s"),
        "{stderr}"
    );
    // Not a speed assertion: without the limit this run takes hours.
    assert!(started.elapsed().as_secs() < 60);
}

#[test]
fn an_interrupted_run_removes_its_unpacked_fmu() {
    let fmu = common::packed_fmu().to_str().unwrap().to_string();
    let temporary = tempfile::tempdir().unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(["simulate", &fmu, "--stop", "1e6"])
        .env("TMPDIR", temporary.path())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Wait until the FMU is unpacked (its folder appears), then interrupt.
    let unpacked = || {
        std::fs::read_dir(temporary.path())
            .unwrap()
            .filter_map(Result::ok)
            .any(|run| std::fs::read_dir(run.path()).is_ok_and(|mut inner| inner.next().is_some()))
    };
    let started = std::time::Instant::now();
    while !unpacked() {
        assert!(
            started.elapsed().as_secs() < 60,
            "the FMU was never unpacked"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let status = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130));
    let left = common::entries_left(temporary.path());
    assert!(left.is_empty(), "left behind: {left:?}");
}

#[test]
fn a_trace_too_large_for_memory_is_refused_before_the_run() {
    let folder = tempfile::tempdir().unwrap();
    // An Oscillator whose first fmi2DoStep returns fmi2Fatal: had the run begun, its error
    // would be that step's.
    let built = common::oscillator_with(folder.path(), &["-DMISBEHAVIOUR=\"fatal\""], |binary| {
        binary
    });
    let fmu = harness_core::fmu::open(&built).unwrap();
    let mut session = harness_core::fmu::Session::new(&fmu, &[]).unwrap();
    // 1e9 samples of 4 outputs and the time: 37 GiB, refused before the first step.
    let experiment = harness_core::fmu::Experiment::new(0.0, 10.0, 1e-8).unwrap();
    let error = session.run(&[], &experiment).unwrap_err().to_string();
    assert!(
        error.contains("1000000001 samples of 4 variables need 37.3 GiB"),
        "{error}"
    );
    // The same FMU fails at its first step, so the test above would see it.
    let short = harness_core::fmu::Experiment::new(0.0, 0.1, 0.01).unwrap();
    let error = session.run(&[], &short).unwrap_err().to_string();
    assert!(error.contains("fmi2Fatal"), "{error}");
}
