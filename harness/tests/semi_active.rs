//! The semi-active seat: `optimize` over an SSP system's parameters, the controlled damper
//! against the passive one, and the report's section.

mod common;

use common::{harness, packed_fmu};

fn column(path: &std::path::Path, name: &str) -> Vec<u64> {
    let mut reader = csv::Reader::from_path(path).unwrap();
    let index = reader
        .headers()
        .unwrap()
        .iter()
        .position(|header| header == name)
        .unwrap_or_else(|| panic!("no column {name}"));
    reader
        .records()
        .map(|row| row.unwrap()[index].parse::<f64>().unwrap().to_bits())
        .collect()
}

/// A controller held at one coefficient (c_min = c_max) makes the co-simulated seat the
/// passive seat with that c2, bit for bit.
#[test]
fn a_controller_held_at_one_coefficient_is_the_passive_seat() {
    packed_fmu();
    let folder = tempfile::tempdir().unwrap();
    let system = folder.path().join("system.csv");
    let alone = folder.path().join("alone.csv");
    let (success, _, stderr) = harness(&[
        "cosim",
        "examples/semi-active.ssp",
        "--set",
        "controller.c_min=1234.5",
        "--set",
        "controller.c_max=1234.5",
        "--record",
        "seat.seat_acceleration,seat.seat_travel",
        "--out",
        system.to_str().unwrap(),
    ]);
    assert!(success, "{stderr}");
    let (success, _, stderr) = harness(&[
        "simulate",
        "--set",
        "model=half_car",
        "--set",
        "road_class=D",
        "--set",
        "c2=1234.5",
        "--record",
        "seat_acceleration,seat_travel",
        "--out",
        alone.to_str().unwrap(),
    ]);
    assert!(success, "{stderr}");
    assert_eq!(
        column(&system, "seat.seat_acceleration"),
        column(&alone, "seat_acceleration")
    );
    assert_eq!(
        column(&system, "seat.seat_travel"),
        column(&alone, "seat_travel")
    );
}

#[test]
fn optimize_tunes_a_systems_parameters_under_a_constraint() {
    packed_fmu();
    let (success, stdout, stderr) = harness(&[
        "optimize",
        "examples/semi-active.ssp",
        "--var",
        "controller.skyhook_gain=0:20000",
        "--objective",
        "wk",
        "--constraint",
        "seat.seat_travel<=0.025",
        "--population",
        "8",
        "--generations",
        "3",
        "--json",
    ]);
    assert!(success, "{stderr}");
    let report: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let gain = report["result"]["best_by_name"]["controller.skyhook_gain"]
        .as_f64()
        .unwrap();
    assert!((0.0..=20000.0).contains(&gain), "{gain}");
    assert_eq!(report["result"]["feasible"], true);
    assert_eq!(report["objective"]["output"], "seat.seat_acceleration");
    let evaluations = report["result"]["evaluations"].as_u64().unwrap();
    assert!(evaluations >= 8, "{evaluations}");
}

#[test]
fn optimize_on_a_system_says_what_is_wrong() {
    packed_fmu();
    for (arguments, expected) in [
        (vec![], "--var COMPONENT.NAME=LOW:HIGH"),
        (
            vec!["--var", "control.skyhook_gain=0:1"],
            "no component \"control\"",
        ),
        (
            vec!["--var", "controller.law=1:3"],
            "it is Integer, not Real",
        ),
        (vec!["--var", "controller.c2_command=0:1"], "cannot be set"),
    ] {
        let mut all = vec!["optimize", "examples/semi-active.ssp", "--generations", "1"];
        all.extend(arguments);
        let (success, _, stderr) = harness(&all);
        assert!(!success);
        assert!(stderr.contains(expected), "{expected:?} not in {stderr}");
    }
}

/// The report's semi-active section: every design, tuned on the design road's tuning samples
/// and judged on the six conditions' own samples, the tables, the verdicts with their
/// intervals and the figure.
#[test]
fn the_report_has_the_semi_active_section() {
    packed_fmu();
    let folder = tempfile::tempdir().unwrap();
    let out = folder.path().join("report");
    let (success, _, stderr) = harness(&[
        "reproduce",
        "--out",
        out.to_str().unwrap(),
        "--seeds",
        "1",
        "--population",
        "6",
        "--generations",
        "2",
    ]);
    assert!(success, "{stderr}");
    let markdown = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(markdown.contains("## The paper's recommendation tried: a semi-active seat"));
    for design in [
        "| passive, Table II",
        "| passive, GA's best",
        "| semi-active, skyhook, continuous",
        "| semi-active, skyhook, on/off",
        "| semi-active, groundhook, continuous",
        "| semi-active, hybrid, continuous",
    ] {
        assert_eq!(
            markdown.matches(design).count(),
            4,
            "{design} in the four tables"
        );
    }
    assert!(markdown.contains("Karnopp, M. J. Crosby and R. A. Harwood"));
    assert!(markdown.contains("Goncalves and M. Ahmadian"));
    assert!(markdown.contains("Valášek"));
    assert!(out.join("semi-active.png").is_file());
    let data: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("report.json")).unwrap()).unwrap();
    let designs = data["semi_active"]["designs"].as_array().unwrap();
    assert_eq!(designs.len(), 6);
    let mut seeds = std::collections::HashSet::new();
    for design in designs {
        let results = design["results"].as_array().unwrap();
        assert_eq!(results.len(), 6);
        for result in results {
            let runs = result["runs"].as_array().unwrap();
            assert_eq!(runs.len(), 10);
            let a_w_z = &result["a_w_z"];
            let (low, mean, high) = (
                a_w_z["low95"].as_f64().unwrap(),
                a_w_z["mean"].as_f64().unwrap(),
                a_w_z["high95"].as_f64().unwrap(),
            );
            assert!(low < mean && mean < high, "{a_w_z}");
            for run in runs {
                seeds.insert(run["seed"].as_i64().unwrap());
            }
        }
    }
    // Every condition on its own roads, none of them the tuning roads 1 and 2.
    assert_eq!(seeds.len(), 60);
    assert!(!seeds.contains(&1) && !seeds.contains(&2));
    let change = &designs[2]["results"][5]["a_w_z_change_percent"];
    assert!(change["low95"].as_f64().unwrap() <= change["high95"].as_f64().unwrap());
    assert!(markdown.contains("(95 % CI"));
}

/// A design run in several cases (road seeds) is measured over all their samples together:
/// its objective is the r.m.s. of the cases' own objectives (runs of one length), and its
/// violation is that of the largest peak of any case.
#[test]
fn a_design_over_several_roads_pools_their_samples() {
    use harness_core::optimize::design::OptimizeSettings;
    use harness_core::optimize::objective::{DesignEvaluator, ObjectiveKind, PeakConstraint};
    let fmu = harness_core::fmu::open(packed_fmu()).unwrap();
    let settings = |cases: Vec<Vec<String>>| OptimizeSettings {
        variables: vec!["c2=500:20000".into()],
        population: 4,
        generations: 0,
        seed: 1,
        stall: None,
        objective: ObjectiveKind::Wk,
        output: "seat_acceleration".into(),
        axes: Vec::new(),
        constraints: vec![PeakConstraint {
            output: "seat_travel".into(),
            limit: 0.001,
        }],
        set: vec!["model=half_car".into(), "road_class=5".into()],
        cases,
        stop: 2.0,
        step: 0.002,
        threads: 1,
        no_check: true,
        time_limit_s: None,
        isolation: None,
    };
    let variables = settings(Vec::new()).variables().unwrap();
    let measure = |cases: Vec<Vec<String>>| {
        let spec = settings(cases).spec(&fmu).unwrap();
        let mut evaluator = DesignEvaluator::new(&fmu, &spec, &variables).unwrap();
        evaluator.measure(&[1500.0]).unwrap()
    };
    let first = measure(vec![vec!["seed=1".into()]]);
    let second = measure(vec![vec!["seed=2".into()]]);
    let both = measure(vec![vec!["seed=1".into()], vec!["seed=2".into()]]);
    assert_ne!(first.objective, second.objective);
    let pooled = ((first.objective.powi(2) + second.objective.powi(2)) / 2.0).sqrt();
    assert!(
        (both.objective - pooled).abs() <= 1e-12 * pooled,
        "{both:?} {pooled}"
    );
    assert_eq!(both.violation, first.violation.max(second.violation));
    // A case's setting is checked before any run.
    assert!(settings(vec![vec!["no_such_variable=1".into()]])
        .spec(&fmu)
        .is_err());
}
