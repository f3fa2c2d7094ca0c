//! One rule for the exit codes, for every command (docs/src/reference/exit-codes.md): 0 done, 1 an
//! input that cannot be read or run, 2 a wrong command line (the argument parser's own
//! errors, and an option's value that is malformed, out of its range, or names what the
//! input does not have).

mod common;

/// The exit code of `harness arguments…`, and its standard error.
fn code(arguments: &[&str]) -> (i32, String) {
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_harness"))
        .current_dir(common::workspace_root())
        .args(arguments)
        .output()
        .unwrap();
    (
        output.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

#[test]
fn a_wrong_command_line_exits_with_2_and_an_input_that_cannot_be_used_with_1() {
    let folder = tempfile::tempdir().unwrap();
    let oscillator = common::oscillator(folder.path());
    let oscillator = oscillator.to_str().unwrap();
    let seat = common::packed_fmu().to_str().unwrap().to_string();
    let system = common::folder_system(&folder.path().join("s"), "resources/Oscillator.fmu", "");
    let system = system.to_str().unwrap();
    let records = common::workspace_root().join("examples/records");
    let record = |name: &str| records.join(name).display().to_string();
    let (road, wav) = (record("day/road_in_g.csv"), record("meter_4g.wav"));
    let missing = folder.path().join("missing.fmu");
    let missing = missing.to_str().unwrap();
    let not_a_zip = folder.path().join("not_a_zip.fmu");
    std::fs::write(&not_a_zip, "text").unwrap();
    let not_a_zip = not_a_zip.to_str().unwrap();
    let out = folder.path().join("out");
    let out = out.to_str().unwrap();
    let campaign = common::workspace_root().join("examples/campaign/CAMPAIGN.toml");
    let campaign = campaign.to_str().unwrap().to_string();

    let wrong: Vec<Vec<&str>> = vec![
        // The parser's own.
        vec!["simulate", oscillator, "--stop", "ten"],
        vec!["frobnicate"],
        // assess
        vec!["assess", &road, "--columns", "X,Y,Z", "--unit", "gee"],
        vec!["assess", &wav, "--calibration", "4,4"],
        vec!["assess", &road, "--columns", "X,Y,Z", "--weightings", "wk"],
        vec!["assess", &road, "--columns", "Q"],
        vec!["assess", &road],
        vec!["assess", &road, "--columns", "X,Y,Z", "--axes", "x,x,z"],
        // simulate
        vec!["simulate", oscillator, "--set", "no_such=1"],
        vec!["simulate", oscillator, "--set", "mass=-1"],
        vec!["simulate", oscillator, "--output", "position"],
        vec!["simulate", oscillator, "--output", "no_such"],
        vec!["simulate", oscillator, "--stop", "-1"],
        // cosim
        vec!["cosim", system, "--set", "nothing.x=1"],
        vec!["cosim", system, "--set", "oscillator.no_such=1"],
        vec!["cosim", system, "--order", "nothing"],
        vec!["cosim", system, "--output", "oscillator.position"],
        // optimize
        vec![
            "optimize",
            oscillator,
            "--var",
            "k_2=1:2",
            "--output",
            "acceleration",
            "--objective",
            "raw",
            "--generations",
            "1",
            "--population",
            "4",
        ],
        vec![
            "optimize",
            oscillator,
            "--var",
            "damping=5:1",
            "--output",
            "acceleration",
            "--objective",
            "raw",
            "--generations",
            "1",
            "--population",
            "4",
        ],
        vec!["optimize", oscillator, "--output", "acceleration"],
        vec![
            "optimize",
            oscillator,
            "--var",
            "damping=1:20",
            "--output",
            "position",
            "--objective",
            "wk",
        ],
        // study, guidance, spectrum on the seat FMU
        vec!["study", &seat, "--set", "k_2=1", "--out", out],
        vec!["guidance", &seat, "--speeds", "1:2", "--out", out],
        vec!["spectrum", &seat, "--output", "no_such", "--out", out],
        vec!["reproduce", &seat, "--seeds", "x"],
        // calibrate: no campaign, no --fit, a parameter the FMU lacks, --validate alone,
        // the paper's model (no road to fit)
        vec!["calibrate", "--fmu", &seat],
        vec!["calibrate", &campaign, "--fmu", &seat],
        vec!["calibrate", &campaign, "--fmu", &seat, "--fit", "k_2=1:2"],
        vec!["calibrate", "--validate", &campaign, "--fmu", &seat],
        vec![
            "calibrate",
            &campaign,
            "--fmu",
            &seat,
            "--fit",
            "k2=1:2",
            "--set",
            "model=paper",
            "--out",
            out,
        ],
        // monitor: no rate, a unit not known, a column the stream lacks, an address that is
        // none, --resume without --state, columns of binary frames, a rate its time stamps
        // deny
        vec!["monitor", &road],
        vec!["monitor", &road, "--rate", "1000", "--unit", "gee"],
        vec!["monitor", &road, "--rate", "1000", "--columns", "Q"],
        vec!["monitor", "udp://nowhere", "--rate", "1000"],
        vec!["monitor", &road, "--rate", "1000", "--resume"],
        vec![
            "monitor",
            &road,
            "--rate",
            "1000",
            "--binary",
            "--columns",
            "X",
        ],
        vec!["monitor", &road, "--rate", "500"],
    ];
    for arguments in &wrong {
        let (exit, stderr) = code(arguments);
        assert_eq!(exit, 2, "{arguments:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{arguments:?}: {stderr}");
    }

    let unusable: Vec<Vec<&str>> = vec![
        vec!["info", missing],
        vec!["info", not_a_zip],
        vec!["simulate", not_a_zip],
        vec!["cosim", missing],
        vec!["optimize", not_a_zip, "--var", "damping=1:2"],
        vec!["study", not_a_zip, "--out", out],
        vec!["guidance", not_a_zip, "--out", out],
        vec!["spectrum", not_a_zip, "--out", out],
        vec!["reproduce", not_a_zip, "--out", out],
        vec!["assess", "/no/such/record.csv", "--columns", "X"],
        vec!["monitor", "/no/such/record.csv", "--rate", "1000"],
        vec![
            "calibrate",
            missing,
            "--fmu",
            &seat,
            "--fit",
            "k2=1:2",
            "--out",
            out,
        ],
    ];
    for arguments in &unusable {
        let (exit, stderr) = code(arguments);
        assert_eq!(exit, 1, "{arguments:?}: {stderr}");
    }
}

/// The limits on FMU archives and SSP systems belong to the commands that open one: `assess`
/// reads records only, so its help leaves them out and refuses them as a wrong argument.
#[test]
fn only_the_commands_that_open_an_fmu_take_the_archive_limits() {
    let help = |command: &str| {
        let output = std::process::Command::new(env!("CARGO_BIN_EXE_harness"))
            .args([command, "--help"])
            .output()
            .unwrap();
        assert!(output.status.success(), "{command} --help");
        String::from_utf8(output.stdout).unwrap()
    };
    let assess = help("assess");
    assert!(
        !assess.contains("--max-unpacked-mib") && !assess.contains("Limits on FMU"),
        "{assess}"
    );
    for command in [
        "simulate",
        "cosim",
        "info",
        "optimize",
        "study",
        "guidance",
        "spectrum",
        "reproduce",
    ] {
        let text = help(command);
        assert!(
            text.contains("Limits on FMU archives and SSP systems")
                && text.contains("--max-unpacked-mib")
                && text.contains("--max-ssp-parameters"),
            "{command}: {text}"
        );
    }
    let record = common::workspace_root().join("examples/records/day/road_in_g.csv");
    let (exit, stderr) = code(&[
        "assess",
        record.to_str().unwrap(),
        "--columns",
        "X,Y,Z",
        "--max-unpacked-mib",
        "2",
    ]);
    assert_eq!(exit, 2, "{stderr}");
}
