//! `harness cosim` on the example system and on broken ones: every refusal names the SSD
//! element (and its line) it comes from, and a run's step order is the documented one.

mod common;

use std::path::{Path, PathBuf};

use common::{harness, packed_fmu, workspace_root, write_zip};

/// The example system's folder copied into `folder` with `change` applied to its SSD and the
/// two FMUs under `resources/`; returns the copy's path.
fn system(folder: &Path, change: impl FnOnce(String) -> String) -> PathBuf {
    let dist = packed_fmu().parent().unwrap().to_path_buf();
    let source = workspace_root().join("examples/systems/semi-active");
    let target = folder.join("system");
    std::fs::create_dir_all(target.join("resources")).unwrap();
    for name in ["SystemStructure.ssd", "controller.ssv"] {
        std::fs::copy(source.join(name), target.join(name)).unwrap();
    }
    for fmu in ["SeatHarvester.fmu", "SeatController.fmu"] {
        std::fs::copy(dist.join(fmu), target.join("resources").join(fmu)).unwrap();
    }
    let ssd = target.join("SystemStructure.ssd");
    let text = std::fs::read_to_string(&ssd).unwrap();
    let changed = change(text.clone());
    std::fs::write(&ssd, changed).unwrap();
    target
}

fn refused(path: &Path, extra: &[&str]) -> String {
    let mut arguments = vec!["cosim", path.to_str().unwrap(), "--stop", "0.1"];
    arguments.extend_from_slice(extra);
    let (success, _, stderr) = harness(&arguments);
    assert!(!success, "the run should fail: {stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    stderr
}

#[test]
fn the_example_runs_and_rates_the_seat() {
    packed_fmu();
    let (success, stdout, stderr) = harness(&["cosim", "examples/semi-active.ssp", "--stop", "10"]);
    assert!(success, "{stderr}");
    assert!(
        stdout.contains("seat, controller; 3 connections"),
        "{stdout}"
    );
    assert!(
        stdout.contains("axis z (seat.seat_acceleration, Wk, 10 s at 500 Hz)"),
        "{stdout}"
    );
    assert!(
        stdout.contains("axis x (seat.seat_acceleration_x"),
        "{stdout}"
    );
}

#[test]
fn a_folder_an_ssd_and_an_archive_are_the_same_system() {
    let folder = tempfile::tempdir().unwrap();
    let copy = system(folder.path(), |text| text);
    let run = |path: &Path, name: &str| {
        let out = folder.path().join(name);
        let (success, _, stderr) = harness(&[
            "cosim",
            path.to_str().unwrap(),
            "--stop",
            "1",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(success, "{stderr}");
        std::fs::read_to_string(out).unwrap()
    };
    let archive = run(
        &workspace_root().join("examples/semi-active.ssp"),
        "archive.csv",
    );
    assert_eq!(run(&copy, "folder.csv"), archive);
    assert_eq!(run(&copy.join("SystemStructure.ssd"), "ssd.csv"), archive);
}

/// The example system with its two components' FMI 3.0 archives (`dist/fmi3/`, the same
/// library) in place of the FMI 2.0 ones gives the same trace, byte for byte.
#[test]
fn a_system_of_fmi3_components_gives_the_fmi2_systems_trace() {
    let folder = tempfile::tempdir().unwrap();
    let two = system(folder.path(), |text| text);
    let three = folder.path().join("system3");
    std::fs::create_dir_all(three.join("resources")).unwrap();
    for name in ["SystemStructure.ssd", "controller.ssv"] {
        std::fs::copy(two.join(name), three.join(name)).unwrap();
    }
    let dist = packed_fmu().parent().unwrap().join("fmi3");
    for fmu in ["SeatHarvester.fmu", "SeatController.fmu"] {
        std::fs::copy(dist.join(fmu), three.join("resources").join(fmu)).unwrap();
    }
    let run = |path: &Path, name: &str| {
        let out = folder.path().join(name);
        let (success, stdout, stderr) = harness(&[
            "cosim",
            path.to_str().unwrap(),
            "--stop",
            "2",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(success, "{stderr}");
        (std::fs::read_to_string(out).unwrap(), stdout)
    };
    let (trace_two, words_two) = run(&two, "two.csv");
    let (trace_three, words_three) = run(&three, "three.csv");
    assert!(
        trace_two.lines().count() > 1000,
        "{}",
        trace_two.lines().count()
    );
    assert_eq!(trace_three, trace_two);
    let same_names = |words: &str| {
        words
            .replace("system3", "system")
            .replace("three.csv", "two.csv")
    };
    assert_eq!(same_names(&words_three), words_two);
}

/// Jacobi passes each value one step later; Gauss-Seidel (seat first, as in the SSD) gives
/// the controller the seat's velocity of the same instant.
#[test]
fn jacobi_delays_each_connection_by_one_step_and_gauss_seidel_does_not() {
    let folder = tempfile::tempdir().unwrap();
    let trace = |algorithm: &str| {
        let out = folder.path().join(format!("{algorithm}.csv"));
        let (success, _, stderr) = harness(&[
            "cosim",
            "examples/semi-active.ssp",
            "--stop",
            "1",
            "--algorithm",
            algorithm,
            "--record",
            "seat.seat_velocity,controller.seat_velocity,seat.c2_command,controller.c2_command",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(success, "{stderr}");
        let mut reader = csv::Reader::from_path(out).unwrap();
        let rows: Vec<Vec<f64>> = reader
            .records()
            .map(|row| {
                row.unwrap()
                    .iter()
                    .map(|value| value.parse().unwrap())
                    .collect()
            })
            .collect();
        rows
    };
    let jacobi = trace("jacobi");
    let gauss_seidel = trace("gauss-seidel");
    for k in 1..jacobi.len() {
        assert_eq!(
            jacobi[k][2],
            jacobi[k - 1][1],
            "Jacobi: controller input at row {k}"
        );
        assert_eq!(
            jacobi[k][3],
            jacobi[k - 1][4],
            "Jacobi: seat input at row {k}"
        );
        assert_eq!(
            gauss_seidel[k][2], gauss_seidel[k][1],
            "Gauss-Seidel: same instant"
        );
        assert_eq!(
            gauss_seidel[k][3],
            gauss_seidel[k - 1][4],
            "Gauss-Seidel: seat input"
        );
    }
    assert_ne!(jacobi, gauss_seidel);
}

#[test]
fn broken_systems_are_refused_naming_the_element() {
    /// What is broken, how, and what the message must say.
    type Case<'a> = (&'a str, fn(String) -> String, &'a [&'a str]);
    let cases: [Case; 11] = [
        (
            "an unknown variable, with a suggestion",
            |text| text.replace("name=\"seat_travel\" kind", "name=\"seat_travle\" kind"),
            &[
                "<ssd:Connector name=\"seat_travle\"",
                "has no variable",
                "seat_travel",
            ],
        ),
        (
            "a connector's type",
            |text| {
                text.replace(
                    "<ssd:Connector name=\"c2_command\" kind=\"input\"><ssc:Real/>",
                    "<ssd:Connector name=\"c2_command\" kind=\"input\"><ssc:Integer/>",
                )
            },
            &[
                "<ssd:Connector name=\"c2_command\"",
                "declared Integer",
                "is Real",
            ],
        ),
        (
            "a connector's kind",
            |text| {
                text.replace(
                    "<ssd:Connector name=\"seat_velocity\" kind=\"output\">",
                    "<ssd:Connector name=\"seat_velocity\" kind=\"input\">",
                )
            },
            &[
                "<ssd:Connector name=\"seat_velocity\"",
                "declared input",
                "an output",
            ],
        ),
        (
            "an input to an input",
            |text| {
                text.replace(
                "startElement=\"controller\" startConnector=\"c2_command\" endElement=\"seat\"",
                "startElement=\"controller\" startConnector=\"seat_velocity\" endElement=\"seat\"",
            )
            },
            &[
                "<ssd:Connection startElement=\"controller\"",
                "is an input variable",
                "from an output to an input",
            ],
        ),
        (
            "an input fed twice",
            |text| {
                text.replace(
                "startConnector=\"seat_mount_velocity\" endElement=\"controller\" endConnector=\"mount_velocity\"",
                "startConnector=\"seat_mount_velocity\" endElement=\"controller\" endConnector=\"seat_velocity\"",
            )
            },
            &["the input controller.seat_velocity is already fed by"],
        ),
        (
            "an unknown component",
            |text| {
                text.replace(
                    "endElement=\"controller\" endConnector=\"mount_velocity\"",
                    "endElement=\"control\" endConnector=\"mount_velocity\"",
                )
            },
            &["no component \"control\""],
        ),
        (
            "a bad parameter value",
            |text| {
                text.replace("<ssv:Real value=\"20000\" unit=\"N.s/m\"/></ssv:Parameter>\n                </ssv:Parameters>", "<ssv:Real value=\"-5\" unit=\"N.s/m\"/></ssv:Parameter>\n                </ssv:Parameters>")
            },
            &[
                "<ssv:Parameter name=\"c2_max\"",
                "c2_max",
                "below its minimum",
            ],
        ),
        (
            "an unknown enumeration item",
            |text| {
                text.replace(
                    "<ssv:Enumeration value=\"D\"/>",
                    "<ssv:Enumeration value=\"Z\"/>",
                )
            },
            &["<ssv:Parameter name=\"road_class\"", "\"Z\" is not one of"],
        ),
        (
            "a missing FMU",
            |text| text.replace("resources/SeatController.fmu", "resources/Nothing.fmu"),
            &[
                "<ssd:Component name=\"controller\"",
                "resources/Nothing.fmu",
                "does not exist",
            ],
        ),
        (
            "a connection to the system",
            |text| {
                text.replace(
                    "<ssd:Connection startElement=\"seat\" startConnector=\"seat_velocity\"",
                    "<ssd:Connection startConnector=\"seat_velocity\"",
                )
            },
            &["the system's own connectors"],
        ),
        (
            "malformed XML",
            |text| text.replace("</ssd:Connections>", "</ssd:Connection>"),
            &["XML error on line"],
        ),
    ];
    for (what, change, expected) in cases {
        let folder = tempfile::tempdir().unwrap();
        let path = system(folder.path(), change);
        let stderr = refused(&path, &[]);
        for part in expected {
            assert!(stderr.contains(part), "{what}: {part:?} not in {stderr}");
        }
        assert!(stderr.contains("line "), "{what}: no line in {stderr}");
    }
}

/// A connection through a direct feedthrough each way closes an algebraic loop: refused for
/// Gauss-Seidel, naming the connections; the Jacobi scheme runs it.
#[test]
fn an_algebraic_loop_is_refused_for_gauss_seidel_only() {
    let folder = tempfile::tempdir().unwrap();
    let path = system(folder.path(), |text| {
        text.replace(
            "startElement=\"seat\" startConnector=\"seat_velocity\" endElement=\"controller\"",
            "startElement=\"seat\" startConnector=\"seat_damper_force\" endElement=\"controller\"",
        )
    });
    let stderr = refused(&path, &["--algorithm", "gauss-seidel"]);
    assert!(stderr.contains("algebraic loop"), "{stderr}");
    assert!(
        stderr.contains("startConnector=\"seat_damper_force\""),
        "{stderr}"
    );
    assert!(stderr.contains("startConnector=\"c2_command\""), "{stderr}");
    let (success, _, stderr) = harness(&["cosim", path.to_str().unwrap(), "--stop", "0.1"]);
    assert!(success, "{stderr}");
}

#[test]
fn a_system_given_where_an_fmu_is_expected_says_to_use_cosim() {
    packed_fmu();
    let (success, _, stderr) = harness(&["simulate", "examples/semi-active.ssp"]);
    assert!(!success);
    assert!(stderr.contains("run it with `harness cosim`"), "{stderr}");
    // `info` lists a system instead: its components and connections.
    let (success, stdout, stderr) = harness(&["info", "examples/semi-active.ssp"]);
    assert!(success, "{stderr}");
    assert!(
        stdout.contains("component seat: resources/SeatHarvester.fmu")
            && stdout.contains("component controller: resources/SeatController.fmu")
            && stdout.contains("controller.c2_command -> seat.c2_command"),
        "{stdout}"
    );
}

#[test]
fn hostile_archives_are_refused() {
    let folder = tempfile::tempdir().unwrap();
    let not_zip = folder.path().join("not-a-zip.ssp");
    std::fs::write(&not_zip, b"this is not a zip archive").unwrap();
    assert!(refused(&not_zip, &[]).contains("not a zip archive"));
    let escaping = folder.path().join("escaping.ssp");
    write_zip(&escaping, &[("../outside.ssd", b"<a/>")]);
    assert!(refused(&escaping, &[]).contains("outside the unpacking folder"));
    assert!(!folder.path().join("outside.ssd").exists());
    let empty = folder.path().join("empty.ssp");
    write_zip(&empty, &[("readme.txt", b"nothing")]);
    assert!(refused(&empty, &[]).contains("no SystemStructure.ssd"));
    // An archive's components must be inside it.
    let text = std::fs::read_to_string(
        workspace_root().join("examples/systems/semi-active/SystemStructure.ssd"),
    )
    .unwrap()
    .replace("resources/SeatHarvester.fmu", "../SeatHarvester.fmu");
    let outside = folder.path().join("outside.ssp");
    let parameters =
        std::fs::read(workspace_root().join("examples/systems/semi-active/controller.ssv"))
            .unwrap();
    write_zip(
        &outside,
        &[
            ("SystemStructure.ssd", text.as_bytes()),
            ("controller.ssv", &parameters),
        ],
    );
    let stderr = refused(&outside, &[]);
    assert!(stderr.contains("lies outside the archive"), "{stderr}");
    assert!(stderr.contains("<ssd:Component name=\"seat\""), "{stderr}");
}

/// `--plot` draws the rated signals' figures as `simulate --plot` does; on the paper model,
/// whose fore-aft axis is zero throughout, `simulate --plot` leaves that axis's spectrum out
/// instead of failing.
#[test]
fn plot_draws_the_figures_of_the_rated_signals() {
    packed_fmu();
    let folder = tempfile::tempdir().unwrap();
    for (name, command) in [
        ("system", vec!["cosim", "examples/semi-active.ssp"]),
        ("paper", vec!["simulate"]),
    ] {
        let out = folder.path().join(name);
        let mut arguments = command.clone();
        arguments.extend(["--stop", "10", "--plot", out.to_str().unwrap()]);
        let (success, _, stderr) = harness(&arguments);
        assert!(success, "{name}: {stderr}");
        for file in [
            "time_history.png",
            "bands.png",
            "spectrum.png",
            "spectrum.csv",
        ] {
            assert!(out.join(file).is_file(), "{name}: {file}");
        }
    }
}
