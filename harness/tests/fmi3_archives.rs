//! The harness's commands on our FMUs' FMI 3.0 archives (`dist/fmi3/`, the same library as
//! the FMI 2.0 ones): every answer is the FMI 2.0 archive's, but for the version `info`
//! names; isolation in a child process works as for 2.0.

mod common;

use common::{harness, packed_fmu};

fn archives() -> (String, String) {
    let two = packed_fmu();
    let three = two.parent().unwrap().join("fmi3").join("SeatHarvester.fmu");
    (
        two.to_str().unwrap().to_string(),
        three.to_str().unwrap().to_string(),
    )
}

/// A command's JSON answer without what differs between runs (times, speeds) or archives
/// (the path).
fn answer(arguments: &[&str]) -> serde_json::Value {
    let (success, stdout, stderr) = harness(arguments);
    assert!(success, "{arguments:?}: {stderr}");
    let mut value: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    fn strip(value: &mut serde_json::Value) {
        match value {
            serde_json::Value::Object(map) => {
                for key in ["fmu", "wall_time_s", "evaluations_per_second", "elapsed_s"] {
                    map.remove(key);
                }
                map.values_mut().for_each(strip);
            }
            serde_json::Value::Array(items) => items.iter_mut().for_each(strip),
            _ => {}
        }
    }
    strip(&mut value);
    value
}

#[test]
fn optimize_gives_the_fmi2_archives_designs() {
    let (two, three) = archives();
    let run = |fmu: &str| {
        answer(&[
            "optimize",
            fmu,
            "--generations",
            "3",
            "--population",
            "8",
            "--json",
        ])
    };
    let (from_two, from_three) = (run(&two), run(&three));
    assert!(from_two.to_string().contains("objective"), "{from_two}");
    assert_eq!(from_three, from_two);
}

#[test]
fn an_isolated_simulation_gives_the_fmi2_archives_trace() {
    let (two, three) = archives();
    let folder = tempfile::tempdir().unwrap();
    let run = |fmu: &str, name: &str| {
        let out = folder.path().join(name);
        let (success, _, stderr) = harness(&[
            "simulate",
            fmu,
            "--isolate",
            "--timeout",
            "120",
            "--set",
            "k2=9000",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(success, "{stderr}");
        std::fs::read_to_string(out).unwrap()
    };
    let trace_two = run(&two, "two.csv");
    assert_eq!(trace_two.lines().count(), 5002);
    assert_eq!(run(&three, "three.csv"), trace_two);
}

#[test]
fn info_names_the_version_and_the_token() {
    let (two, three) = archives();
    let info = |fmu: &str| {
        let (success, stdout, stderr) = harness(&["info", fmu, "--json"]);
        assert!(success, "{stderr}");
        serde_json::from_str::<serde_json::Value>(&stdout).unwrap()
    };
    let (info_two, info_three) = (info(&two), info(&three));
    let field = |value: &serde_json::Value, key: &str| value.to_string().contains(key);
    assert!(
        field(&info_three, "\"fmi_version\":\"3.0\""),
        "{info_three}"
    );
    assert!(field(&info_two, "\"fmi_version\":\"2.0\""), "{info_two}");
    assert!(field(&info_three, "x86_64-linux"), "{info_three}");
    let (success, text, _) = harness(&["info", &three]);
    assert!(success);
    assert!(text.contains("Instantiation token"), "{text}");
    assert!(text.contains("Float64"), "{text}");
}
