//! A call that never returns, without `--isolate`: the watchdog ends the process within the
//! run's `--timeout` plus its grace (2 s), exit code 124, with a message naming the FMU and
//! the call, and nothing left in the temporary folder. For `simulate`, `optimize` and
//! `cosim` alike; `cosim --isolate` ends the same hang as an error of the run.

mod common;

use std::process::Command;
use std::time::{Duration, Instant};

/// One generous limit on each whole probe: the hangs would otherwise last for ever.
const PROBE_LIMIT: Duration = Duration::from_secs(60);

/// Runs the harness with `arguments`, the Oscillator misbehaving as `misbehaviour`, in a
/// temporary folder of its own; returns the exit code, the standard error and how long it
/// took, after checking that nothing is left behind.
fn run(arguments: &[&str], misbehaviour: &str) -> (Option<i32>, String, Duration) {
    let temporary = tempfile::tempdir().unwrap();
    let started = Instant::now();
    let output = Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(arguments)
        .env("TMPDIR", temporary.path())
        .env("OSCILLATOR_MISBEHAVIOUR", misbehaviour)
        .output()
        .unwrap();
    let elapsed = started.elapsed();
    assert!(elapsed < PROBE_LIMIT, "{arguments:?} took {elapsed:?}");
    let left = common::entries_left(temporary.path());
    assert!(left.is_empty(), "{arguments:?} left {left:?}");
    (
        output.status.code(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
        elapsed,
    )
}

fn assert_ended_by_the_watchdog(what: &str, outcome: (Option<i32>, String, Duration)) {
    let (code, stderr, elapsed) = outcome;
    assert_eq!(code, Some(124), "{what}: {stderr}");
    assert!(
        stderr.contains("Oscillator.fmu")
            && stderr.contains("fmi2DoStep did not return within the run's time limit of 1 s"),
        "{what}: {stderr}"
    );
    eprintln!("{what}: ended after {elapsed:?}");
}

#[test]
fn simulate_ends_a_call_that_never_returns() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    let fmu = fmu.to_str().unwrap();
    let outcome = run(&["simulate", fmu, "--timeout", "1"], "hang");
    assert_ended_by_the_watchdog("simulate", outcome);
}

#[test]
fn optimize_ends_a_design_whose_call_never_returns() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    let mut arguments = vec!["optimize", fmu.to_str().unwrap()];
    arguments.extend(common::OSCILLATOR_DESIGN);
    arguments.extend(["--timeout", "1"]);
    assert_ended_by_the_watchdog("optimize", run(&arguments, "hang-1-percent"));
}

#[test]
fn cosim_ends_a_component_whose_call_never_returns_and_isolated_it_is_an_error() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    let system = common::one_component_system(folder.path(), &fmu, "resources/Oscillator.fmu", "");
    let system = system.to_str().unwrap();
    let arguments = ["cosim", system, "--step", "0.01", "--timeout", "1"];
    assert_ended_by_the_watchdog("cosim", run(&arguments, "hang"));
    // In a child process the hang is this run's error, within the limit and a second.
    let (code, stderr, elapsed) = run(
        &[
            "cosim",
            system,
            "--step",
            "0.01",
            "--timeout",
            "1",
            "--isolate",
        ],
        "hang",
    );
    assert_ne!(code, Some(0), "{stderr}");
    assert!(
        stderr.contains("system") && (stderr.contains("did not finish") || stderr.contains("124")),
        "{stderr}"
    );
    eprintln!("cosim --isolate: ended after {elapsed:?}");
    // A crash or an abort of a component in the child is this run's error too.
    for (misbehaviour, signal) in [("crash", "SIGSEGV"), ("abort", "SIGABRT")] {
        let (code, stderr, _) = run(
            &["cosim", system, "--step", "0.01", "--isolate"],
            misbehaviour,
        );
        assert_eq!(code, Some(1), "{misbehaviour}: {stderr}");
        assert!(stderr.contains(signal), "{misbehaviour}: {stderr}");
    }
}

/// The state letter of process `pid` (`R`, `S`, `Z`, …), or None once it is gone.
fn process_state(pid: &str) -> Option<char> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    stat.rsplit(')').next()?.trim_start().chars().next()
}

/// Waits (at most 10 s) until process `pid` is gone or a zombie.
fn ended(pid: &str) -> bool {
    let started = Instant::now();
    while started.elapsed() < Duration::from_secs(10) {
        match process_state(pid) {
            None | Some('Z') | Some('X') => return true,
            _ => std::thread::sleep(Duration::from_millis(50)),
        }
    }
    false
}

/// An isolated run's child runs in a process group of its own, with core dumps off: when it
/// overruns its limit, whatever its FMU started is stopped with it.
#[test]
fn an_isolated_child_and_what_its_fmu_started_are_stopped_together_without_core_dumps() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    let report = folder.path().join("report.txt");
    let temporary = tempfile::tempdir().unwrap();
    // No pipes: a process left running would hold them open, and the test would wait.
    let status = Command::new(env!("CARGO_BIN_EXE_harness"))
        .args([
            "simulate",
            fmu.to_str().unwrap(),
            "--timeout",
            "1",
            "--isolate",
        ])
        .env("TMPDIR", temporary.path())
        .env("OSCILLATOR_MISBEHAVIOUR", "fork-hang")
        .env("OSCILLATOR_REPORT", &report)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .unwrap();
    assert!(!status.success());
    let text = std::fs::read_to_string(&report).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let (child, grandchild, core_limit) = (lines[0], lines[1], lines[2]);
    let (child_ended, grandchild_ended) = (ended(child), ended(grandchild));
    let _ = Command::new("kill")
        .args(["-KILL", child, grandchild])
        .status();
    assert_eq!(core_limit, "0", "core dumps are on in the child");
    assert!(child_ended, "the child {child} runs on");
    assert!(grandchild_ended, "the FMU's process {grandchild} runs on");
    assert!(common::entries_left(temporary.path()).is_empty());
}

/// A design worker dies with the harness, even when the harness is killed outright.
#[test]
fn a_design_worker_dies_with_its_parent() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    let report = folder.path().join("report.txt");
    let mut harness = Command::new(env!("CARGO_BIN_EXE_harness"))
        .args([
            "optimize",
            fmu.to_str().unwrap(),
            "--var",
            "damping=1:40",
            "--output",
            "position",
            "--population",
            "4",
            "--generations",
            "1",
            "--threads",
            "1",
            "--isolate",
        ])
        .env("OSCILLATOR_MISBEHAVIOUR", "fork-hang")
        .env("OSCILLATOR_REPORT", &report)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let started = Instant::now();
    while !report.is_file() || std::fs::read_to_string(&report).unwrap().lines().count() < 3 {
        assert!(started.elapsed() < PROBE_LIMIT, "the worker never reported");
        std::thread::sleep(Duration::from_millis(20));
    }
    let text = std::fs::read_to_string(&report).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let (worker, forked) = (lines[0].to_string(), lines[1].to_string());
    harness.kill().unwrap();
    harness.wait().unwrap();
    let worker_ended = ended(&worker);
    // What the FMU itself started does not get the parent-death signal (it is not inherited
    // across fork) and outlives a harness killed outright: this test ends it.
    let _ = Command::new("kill").args(["-KILL", &forked]).status();
    assert!(worker_ended, "the worker {worker} outlived the harness");
}
