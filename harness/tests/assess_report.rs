//! `harness assess` as an exposure report: each axis's k·a_w and partial A(8), the time to
//! reach the EU action and limit values (against a hand calculation), the caveat for a
//! non-standard weighting, and `--exit-code` for batch scripts.

fn write_sine(folder: &std::path::Path, amplitude: f64) -> std::path::PathBuf {
    // 6.3 Hz, near Wk's peak, for 60 s at 500 Hz.
    let mut text = String::from("time,az\n");
    for n in 0..30_000 {
        let time = f64::from(n) / 500.0;
        let value = amplitude * (2.0 * std::f64::consts::PI * 6.3 * time).sin();
        text.push_str(&format!("{time},{value}\n"));
    }
    let path = folder.join(format!("sine-{amplitude}.csv"));
    std::fs::write(&path, text).unwrap();
    path
}

fn assess(arguments: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_harness"))
        .arg("assess")
        .args(arguments)
        .output()
        .unwrap()
}

#[test]
fn the_report_gives_partial_exposures_and_the_time_to_each_value() {
    let folder = tempfile::tempdir().unwrap();
    let path = write_sine(folder.path(), 1.0);
    let output = assess(&[
        path.to_str().unwrap(),
        "--columns",
        "az",
        "--hours",
        "4",
        "--json",
    ]);
    assert!(output.status.success());
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    let a_w = report["axes"]["z"]["a_w"].as_f64().unwrap();
    let exposure = &report["exposures"]["z"];
    assert_eq!(exposure["k"].as_f64().unwrap(), 1.0);
    // Partial A(8) = k·a_w·√(4/8); the action value 0.5 is reached after 8·(0.5/(k·a_w))² h.
    let partial = exposure["partial_a8"].as_f64().unwrap();
    assert!((partial - a_w * 0.5f64.sqrt()).abs() < 1e-12 * a_w);
    let to_action = report["hours_to_action"].as_f64().unwrap();
    assert!((to_action - 8.0 * (0.5 / a_w).powi(2)).abs() < 1e-12 * to_action);
    let to_limit = report["hours_to_limit"].as_f64().unwrap();
    assert!((to_limit - 8.0 * (1.15 / a_w).powi(2)).abs() < 1e-12 * to_limit);
    assert!(report["caveat"].is_null());

    let text = assess(&[path.to_str().unwrap(), "--columns", "az"]);
    let text = String::from_utf8_lossy(&text.stdout).to_string();
    assert!(text.contains("partial A(8)"), "{text}");
    assert!(text.contains("the action value is reached after"), "{text}");

    // A weighting ISO 2631-1 does not give for this axis is said so.
    let caveat = assess(&[
        path.to_str().unwrap(),
        "--columns",
        "az",
        "--weightings",
        "wd",
    ]);
    let caveat = String::from_utf8_lossy(&caveat.stdout).to_string();
    assert!(
        caveat.contains("caveat: non-standard weighting: Wd for axis z"),
        "{caveat}"
    );
}

#[test]
fn the_exit_code_says_which_value_is_exceeded() {
    let folder = tempfile::tempdir().unwrap();
    // a_w of a 6.3 Hz sine is about 0.73 of its r.m.s. (Wk there): amplitudes for an A(8)
    // below 0.5, between 0.5 and 1.15, and above 1.15 m/s².
    for (amplitude, code) in [(0.5, 0), (1.2, 3), (3.0, 4)] {
        let path = write_sine(folder.path(), amplitude);
        let output = assess(&[path.to_str().unwrap(), "--columns", "az", "--exit-code"]);
        assert_eq!(output.status.code(), Some(code), "amplitude {amplitude}");
        assert!(
            output.stderr.is_empty(),
            "{}",
            String::from_utf8_lossy(&output.stderr)
        );
        // Without the option, success whatever the level.
        let plain = assess(&[path.to_str().unwrap(), "--columns", "az"]);
        assert!(plain.status.success());
    }
}
