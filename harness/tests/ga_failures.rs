//! A GA run survives designs whose simulation fails: with the Oscillator test FMU failing
//! about 1 % of its parameter sets (fmi2Error, or fmi2Fatal, which loses the instance), the
//! run completes, reports those designs as failed, and finds the optimum it finds without
//! them.

mod common;

use std::process::Command;

fn optimize(fmu: &std::path::Path, misbehaviour: Option<&str>) -> serde_json::Value {
    optimize_with(fmu, misbehaviour, &[])
}

fn optimize_with(
    fmu: &std::path::Path,
    misbehaviour: Option<&str>,
    extra: &[&str],
) -> serde_json::Value {
    let mut command = Command::new(env!("CARGO_BIN_EXE_harness"));
    command
        .args(["optimize", fmu.to_str().unwrap()])
        .args(common::OSCILLATOR_DESIGN)
        .args(["--threads", "2", "--json"]);
    command.args(extra);
    // Every unpacked FMU, the children's included, must be gone afterwards.
    let temporary = tempfile::tempdir().unwrap();
    command.env("TMPDIR", temporary.path());
    match misbehaviour {
        Some(value) => command.env("OSCILLATOR_MISBEHAVIOUR", value),
        None => command.env_remove("OSCILLATOR_MISBEHAVIOUR"),
    };
    let output = command.output().expect("running the harness");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{misbehaviour:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    let left = common::entries_left(temporary.path());
    assert!(left.is_empty(), "{misbehaviour:?} left {left:?}");
    serde_json::from_slice(&output.stdout).expect("optimize --json prints JSON")
}

/// Whether the Oscillator fails for this damping and mass under a `*-1-percent` misbehaviour:
/// its rule (`fails` in `tests/fmus/oscillator/oscillator.c`), the FNV-1a hash of the bytes of
/// mass, stiffness (800 N/m, not varied here) and damping, divisible by 100.
fn oscillator_fails(damping: f64, mass: f64) -> bool {
    let mut hash: u64 = 1469598103934665603;
    for value in [mass, 800.0, damping] {
        for byte in value.to_ne_bytes() {
            hash = (hash ^ u64::from(byte)).wrapping_mul(1099511628211);
        }
    }
    hash.is_multiple_of(100)
}

fn best(report: &serde_json::Value) -> (f64, Vec<f64>) {
    let result = &report["result"];
    let values = result["best_values"]
        .as_array()
        .unwrap()
        .iter()
        .map(|value| value.as_f64().unwrap())
        .collect();
    (result["best_objective"].as_f64().unwrap(), values)
}

/// An FMU that prints to standard output on every step (lines that read like the worker
/// protocol's answers) gives the isolated GA the same best design, to the last digit, as
/// the same FMU silent: the protocol does not share the FMU's standard output.
/// Exactly the designs the FMU's rule picks failed, each for its reason.
fn assert_failed_as_the_fmu_rules(
    failed: &[serde_json::Value],
    misbehaviour: &str,
    expected: &str,
) {
    for design in failed {
        let reason = design["reason"].as_str().unwrap();
        assert!(reason.contains(expected), "{misbehaviour}: {reason}");
        let values: Vec<f64> = design["values"]
            .as_array()
            .unwrap()
            .iter()
            .map(|value| value.as_f64().unwrap())
            .collect();
        assert!(
            oscillator_fails(values[0], values[1]),
            "{misbehaviour}: a design the FMU does not fail was scored failed: {values:?}"
        );
    }
}

/// The GA's path differs once some designs score infeasible, so its answer is compared with
/// the clean run's at the precision of the search, not bit for bit.
fn assert_near_the_clean_optimum(
    report: &serde_json::Value,
    misbehaviour: &str,
    clean_objective: f64,
    clean_values: &[f64],
) {
    let (objective, values) = best(report);
    assert!(
        (objective - clean_objective).abs() <= 1e-3 * clean_objective,
        "{misbehaviour}: {objective} against {clean_objective}"
    );
    for (value, clean) in values.iter().zip(clean_values) {
        assert!(
            (value - clean).abs() <= 0.02 * clean,
            "{misbehaviour}: {values:?} against {clean_values:?}"
        );
    }
}

#[test]
fn an_fmu_printing_on_every_step_does_not_shift_or_forge_the_isolated_answers() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    let silent = optimize_with(&fmu, None, &["--isolate"]);
    let chatty = optimize_with(&fmu, Some("chatty"), &["--isolate"]);
    assert!(chatty["failed_designs"].as_array().unwrap().is_empty());
    let ((silent_objective, silent_values), (chatty_objective, chatty_values)) =
        (best(&silent), best(&chatty));
    assert_eq!(chatty_objective.to_bits(), silent_objective.to_bits());
    let bits = |values: &[f64]| values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&chatty_values), bits(&silent_values));
    assert_eq!(
        chatty["result"]["evaluations"],
        silent["result"]["evaluations"]
    );
}

#[test]
fn failing_designs_are_infeasible_reported_and_leave_the_optimum_unchanged() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());

    let clean = optimize(&fmu, None);
    assert!(clean["failed_designs"].as_array().unwrap().is_empty());
    let (clean_objective, clean_values) = best(&clean);
    // The lightest mass, and the damping that ends the free vibration fastest (about half
    // the critical damping 2·sqrt(k·m) = 56.6 N·s/m: overdamped, it creeps back slower).
    assert!((clean_values[1] - 1.0).abs() < 1e-3, "{clean_values:?}");
    assert!((20.0..40.0).contains(&clean_values[0]), "{clean_values:?}");

    let cases: [(&str, &[&str], &str); 6] = [
        ("error-1-percent", &[], "this parameter set fails"),
        ("fatal-1-percent", &[], "this parameter set fails"),
        // The same failures of an FMU in child processes come back the same way. A healthy
        // design takes a few milliseconds: 5 s cannot end one, even on a loaded machine.
        (
            "error-1-percent",
            &["--isolate"],
            "this parameter set fails",
        ),
        ("crash-1-percent", &["--isolate"], "SIGSEGV"),
        ("abort-1-percent", &["--isolate"], "SIGABRT"),
        (
            "hang-1-percent",
            &["--isolate", "--timeout", "5"],
            "did not finish within",
        ),
    ];
    for (misbehaviour, options, expected) in cases {
        let report = optimize_with(&fmu, Some(misbehaviour), options);
        let failed = report["failed_designs"].as_array().unwrap();
        let evaluations = report["result"]["evaluations"].as_u64().unwrap() as usize;
        assert!(
            !failed.is_empty() && failed.len() * 20 < evaluations,
            "{misbehaviour}: {} of {evaluations} designs failed",
            failed.len()
        );
        assert_failed_as_the_fmu_rules(failed, misbehaviour, expected);
        assert_near_the_clean_optimum(&report, misbehaviour, clean_objective, &clean_values);
        assert_eq!(
            report["confirmed"],
            serde_json::Value::Bool(true),
            "{misbehaviour}"
        );
    }
}

/// A system of one Oscillator whose runs take far longer than their limit: a microsecond per
/// internal RK4 step (10 000 per communication step) over 2000 s of simulated time make one
/// design's run take over a minute (0.4 ms per communication step on a 2-core build machine,
/// 200 000 steps). `optimize SYSTEM --timeout 1` stops each design's run after 1 s (the same
/// loop as for a single FMU), scores it infeasible with the reason, and leaves nothing in the
/// temporary folder.
#[test]
fn a_system_whose_component_runs_on_is_stopped_at_each_designs_time_limit() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    let system = common::one_component_system(
        folder.path(),
        &fmu,
        "resources/Oscillator.fmu",
        r#"<ssv:Parameter name="max_step"><ssv:Real value="1e-6"/></ssv:Parameter>"#,
    );
    let temporary = tempfile::tempdir().unwrap();
    let started = std::time::Instant::now();
    let options = "--var oscillator.damping=4:12 --output oscillator.position --objective raw \
                   --population 4 --generations 1 --stop 2000 --step 0.01 --threads 2 \
                   --no-check --timeout 1 --json";
    let output = Command::new(env!("CARGO_BIN_EXE_harness"))
        .arg("optimize")
        .arg(&system)
        .args(options.split_whitespace())
        .env("TMPDIR", temporary.path())
        .env_remove("OSCILLATOR_MISBEHAVIOUR")
        .output()
        .expect("running the harness");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let failed = report["failed_designs"].as_array().unwrap();
    let evaluations = report["result"]["evaluations"].as_u64().unwrap() as usize;
    assert!(evaluations > 0);
    assert_eq!(failed.len(), evaluations, "every design runs on: {report}");
    for design in failed {
        let reason = design["reason"].as_str().unwrap();
        assert!(
            reason.contains(system.to_str().unwrap())
                && reason.contains("the run took longer than its limit of 1 s"),
            "{reason}"
        );
    }
    // Without the limit, the six runs take over a minute each, two at a time; with it,
    // about a second each.
    assert!(started.elapsed().as_secs() < 60);
    let left = common::entries_left(temporary.path());
    assert!(left.is_empty(), "left {left:?}");
}

/// `optimize SYSTEM --isolate`: each worker child runs the whole system. A component that
/// crashes, aborts or hangs for 1 % of the designs fails those designs alone (a hang at the
/// design's time limit), the run finds the clean run's optimum and leaves nothing behind.
#[test]
fn an_isolated_system_optimisation_survives_its_components_crashing_aborting_and_hanging() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    let system = common::one_component_system(folder.path(), &fmu, "resources/Oscillator.fmu", "");
    let run = |misbehaviour: Option<&str>, extra: &[&str]| -> serde_json::Value {
        let options = "--var oscillator.damping=1:40 --var oscillator.mass=1:4 \
                       --output oscillator.position --objective raw --population 30 \
                       --generations 20 --stop 2 --step 0.01 --threads 2 --json";
        let temporary = tempfile::tempdir().unwrap();
        let mut command = Command::new(env!("CARGO_BIN_EXE_harness"));
        command
            .arg("optimize")
            .arg(&system)
            .args(options.split_whitespace())
            .args(extra)
            .env("TMPDIR", temporary.path());
        match misbehaviour {
            Some(value) => command.env("OSCILLATOR_MISBEHAVIOUR", value),
            None => command.env_remove("OSCILLATOR_MISBEHAVIOUR"),
        };
        let output = command.output().expect("running the harness");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(output.status.success(), "{misbehaviour:?}: {stderr}");
        let left = common::entries_left(temporary.path());
        assert!(left.is_empty(), "{misbehaviour:?} left {left:?}");
        serde_json::from_slice(&output.stdout).unwrap()
    };
    let clean = run(None, &[]);
    let (clean_objective, clean_values) = best(&clean);
    let isolated = run(None, &["--isolate"]);
    assert_eq!(best(&isolated).0.to_bits(), clean_objective.to_bits());
    for (misbehaviour, options, expected) in [
        ("crash-1-percent", &["--isolate"][..], "SIGSEGV"),
        ("abort-1-percent", &["--isolate"][..], "SIGABRT"),
        (
            "hang-1-percent",
            &["--isolate", "--timeout", "5"][..],
            "did not finish within",
        ),
    ] {
        let report = run(Some(misbehaviour), options);
        let failed = report["failed_designs"].as_array().unwrap();
        assert!(!failed.is_empty(), "{misbehaviour}");
        assert_failed_as_the_fmu_rules(failed, misbehaviour, expected);
        assert_near_the_clean_optimum(&report, misbehaviour, clean_objective, &clean_values);
    }
}

/// What `optimize` prints is its result in words: no internal names, a compass design that
/// beats the GA printed with its gain, and a run in which no design meets its constraint
/// naming the constraint and the peak reached, exiting with 3.
#[test]
fn the_optimisers_words_follow_its_result() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = common::oscillator(folder.path());
    let fmu = fmu.to_str().unwrap();
    let run = |extra: &[&str]| {
        let mut arguments = vec![
            "optimize",
            fmu,
            "--var",
            "damping=1:40",
            "--output",
            "acceleration",
            "--objective",
            "wk",
            "--stop",
            "4",
            "--threads",
            "1",
            "--seed",
            "7",
        ];
        arguments.extend(extra);
        let output = std::process::Command::new(env!("CARGO_BIN_EXE_harness"))
            .args(&arguments)
            .output()
            .unwrap();
        (
            output.status.code(),
            String::from_utf8_lossy(&output.stdout).into_owned(),
        )
    };
    // Two designs and one generation: the compass search finds better, and says by how much.
    let (code, text) = run(&["--population", "4", "--generations", "1"]);
    assert_eq!(code, Some(0), "{text}");
    assert!(
        !text.contains("GenerationLimit") && !text.contains("0.000e0"),
        "{text}"
    );
    assert!(
        text.contains("its 1 generation run") && text.contains("on 1 thread in"),
        "{text}"
    );
    assert!(
        text.contains("it found a better design, damping = ") && text.contains("% lower"),
        "{text}"
    );
    // A peak no design can stay under: the position starts at 0.05 m.
    let (code, text) = run(&[
        "--population",
        "4",
        "--generations",
        "2",
        "--constraint",
        "position<=0.001",
    ]);
    assert_eq!(code, Some(3), "{text}");
    assert!(
        text.contains("No feasible design: no design met the constraint position <= 0.001")
            && text.contains("the best design's peak position reaches 0.05"),
        "{text}"
    );
}
