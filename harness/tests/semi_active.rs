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

/// The report's semi-active section, with a small GA: every design, tuned on the design
/// road and run on the six conditions, the tables and the figure.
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
            3,
            "{design} in the three tables"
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
    for design in designs {
        assert_eq!(design["results"].as_array().unwrap().len(), 6);
    }
}
