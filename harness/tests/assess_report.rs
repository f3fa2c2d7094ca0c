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
    assert!(
        text.contains("the A(8) action value is reached after"),
        "{text}"
    );
    // The VDV's times: the exposure VDV grows as T^¼, so the action value 9.1 is reached
    // after 4·(9.1/VDV)⁴ h at this level.
    let vdv = report["vdv_exposure"].as_f64().unwrap();
    let to_vdv_action = report["hours_to_vdv_action"].as_f64().unwrap();
    assert!((to_vdv_action - 4.0 * (9.1 / vdv).powi(4)).abs() < 1e-12 * to_vdv_action);
    let to_vdv_limit = report["hours_to_vdv_limit"].as_f64().unwrap();
    assert!((to_vdv_limit - 4.0 * (21.0 / vdv).powi(4)).abs() < 1e-12 * to_vdv_limit);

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

/// On the example day (the README's three tasks) the VDV is above its action value and A(8)
/// below its own: every sentence names the measure it is about, the day has one headline
/// that says which measure set it, the times to each value are given for each measure, and
/// the health guidance gives both of Annex B's methods with the one that governs (the road
/// record's crest factor is above 9).
#[test]
fn the_days_verdicts_name_their_measure_and_agree() {
    let records = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/records/day");
    let task = |name: &str, file: &str, hours: &str| {
        format!("{name}={}:{hours}", records.join(file).display())
    };
    let tasks = [
        task("field", "field_semicolon.csv", "5"),
        task("headland", "headland_preamble.csv", "1.5"),
        task("road", "road_in_g.csv", "1"),
    ];
    let mut arguments = vec!["--columns", "X,Y,Z"];
    for task in &tasks {
        arguments.extend(["--task", task.as_str()]);
    }
    let output = assess(&arguments);
    assert!(output.status.success());
    let text = String::from_utf8_lossy(&output.stdout).to_string();
    let day = &text[text
        .find("Daily exposure of 3 task(s)")
        .expect("the day's part")..];
    for line in day.lines().chain(text.lines()) {
        if line.contains("action value") || line.contains("limit value") {
            assert!(
                line.contains("A(8)") || line.contains("VDV"),
                "a verdict without its measure: {line}"
            );
        }
    }
    assert!(
        day.contains("A(8) = 0.3379 m/s2 (axis z): at or below the A(8) action value"),
        "{day}"
    );
    assert!(
        day.contains("VDV  = 9.756 m/s1.75 (axis z): above the VDV action value"),
        "{day}"
    );
    assert!(
        day.contains("verdict: the day exceeds the EU action value, by VDV"),
        "{day}"
    );
    assert!(
        day.contains("the A(8) action value is reached after 8.9 h more")
            && day.contains("the VDV action value is already exceeded"),
        "{day}"
    );
    assert!(
        day.contains("by r.m.s. (eq. B.1): below the caution zone")
            && day.contains("by VDV (8.5–17 m/s1.75): in the caution zone")
            && day.contains("the crest factor is above 9 on axis z")
            && day.contains("so the VDV governs"),
        "{day}"
    );
    // The same in the JSON: one headline, both measures' times.
    arguments.push("--json");
    let json: serde_json::Value = serde_json::from_slice(&assess(&arguments).stdout).unwrap();
    let daily = &json["daily"];
    assert_eq!(
        daily["verdict"], "the day exceeds the EU action value, by VDV",
        "{json}"
    );
    assert_eq!(daily["hours_to_vdv_action"].as_f64(), Some(0.0));
    assert_eq!(daily["health_guidance"]["by_vdv"], "in_zone");
    // The report's task table writes each column (an axis's A(8) or VDV over the tasks and
    // the day) at one precision: the headland's A(8)s at four decimals as the field's.
    let folder = tempfile::tempdir().unwrap();
    let report = folder.path().join("day.html");
    arguments.pop();
    arguments.extend(["--report", report.to_str().unwrap()]);
    assert!(assess(&arguments).status.success());
    let page = std::fs::read_to_string(&report).unwrap();
    assert!(
        page.contains("<td>5</td><td>0.1953</td><td>3.816</td><td>0.1656</td>")
            && page.contains(
                "<td>1.5</td><td>0.0708</td><td>1.816</td><td>0.0572</td><td>1.520</td>\
                 <td>0.0943</td><td>2.534</td>"
            )
            && page.contains("<th>7.5</th><th>0.2204</th><th>3.966</th>"),
        "{page}"
    );
}

/// The HTML reports: a batch opens with an overview table, a day's report carries each
/// record's metadata from its preamble, says which tool made it and when, warns where a
/// short record stands for many hours, and writes a quantity's values at one precision.
#[test]
fn the_reports_give_an_overview_the_records_metadata_and_their_extrapolation() {
    let records = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/records/day");
    let folder = tempfile::tempdir().unwrap();
    let batch = folder.path().join("batch.html");
    let output = assess(&[
        records.to_str().unwrap(),
        "--columns",
        "X,Y,Z",
        "--report",
        batch.to_str().unwrap(),
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let page = std::fs::read_to_string(&batch).unwrap();
    let overview = page.find("Overview of 3 records").expect("an overview");
    assert!(overview < page.find("field_semicolon.csv:").unwrap());
    assert!(page.contains("Made by harness "), "made by");

    let day = folder.path().join("day.html");
    let headland = format!(
        "headland={}:1.5",
        records.join("headland_preamble.csv").display()
    );
    let output = assess(&[
        "--columns",
        "X,Y,Z",
        "--task",
        &headland,
        "--report",
        day.to_str().unwrap(),
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let page = std::fs::read_to_string(&day).unwrap();
    for (key, value) in [
        ("Instrument", "Seat pad accelerometer SAE J1013"),
        ("Serial number", "20931"),
        ("Calibration", "2026-09-01"),
        ("Operator", "field team"),
    ] {
        assert!(
            page.contains(&format!("<tr><td>{key}</td><td>{value}</td></tr>")),
            "{key}"
        );
    }
    assert!(
        page.contains("60 s stand for 1.5 h a day, 90 times its length"),
        "extrapolation"
    );
    // The unweighted r.m.s. of the three axes (0.1225, 0.105, 0.35 m/s²) at one precision.
    assert!(
        page.contains("<td>0.1225</td><td>0.1050</td><td>0.3500</td>"),
        "precision"
    );
}
