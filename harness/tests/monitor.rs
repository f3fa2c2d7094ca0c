//! `harness monitor` as a cab's logger feeds it: a 10-minute stream of the FMU's seat
//! acceleration through the monitor and the same samples through `assess` (the same
//! figures), a monitor killed with SIGKILL mid-shift and resumed from its state (the same
//! totals as a run that never stopped), gaps, saturation and implausible values, a silent
//! sensor, UDP, a serial port, the dashboard's event stream and `--on-warning`.

mod common;

use std::io::{BufRead, BufReader, Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;

const SEAT: &str = "seat_acceleration_x,seat_acceleration_y,seat_acceleration";

fn harness_command() -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_harness"));
    command.current_dir(common::workspace_root());
    command
}

fn run(arguments: &[&str]) -> Output {
    harness_command().args(arguments).output().unwrap()
}

fn success(output: &Output) -> String {
    assert!(
        output.status.success(),
        "{}\n{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// The full vehicle's seat and floor streamed for `seconds` at 500 Hz, as `monitor` reads
/// it, written to `path`.
fn simulated_stream(path: &Path, seconds: u32) {
    let output = harness_command()
        .args([
            "simulate",
            common::packed_fmu().to_str().unwrap(),
            "--set",
            "model=full_vehicle",
            "--set",
            "V=2.5",
            "--stop",
            &seconds.to_string(),
            "--stream",
            "-",
            "--speed",
            "0",
            "--record",
            &format!("{SEAT},floor_acceleration_z"),
        ])
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    std::fs::write(path, &output.stdout).unwrap();
}

/// The JSON lines a monitor printed.
fn json_lines(text: &str) -> Vec<Value> {
    text.lines()
        .filter(|line| !line.trim().is_empty())
        .map(|line| serde_json::from_str(line).unwrap_or_else(|error| panic!("{error}: {line}")))
        .collect()
}

fn totals(lines: &[Value]) -> &Value {
    let last = lines.last().expect("no output");
    assert_eq!(last["event"], "totals", "{last}");
    &last["totals"]
}

/// Every number of `expected` against the same field of `actual`, to `relative`; other
/// fields equal. Returns how many numbers were compared.
fn compare(actual: &Value, expected: &Value, path: &str, relative: f64) -> usize {
    match (actual, expected) {
        (Value::Object(actual), Value::Object(expected)) => expected
            .iter()
            .map(|(key, value)| {
                let inner = actual
                    .get(key)
                    .unwrap_or_else(|| panic!("{path}.{key} is missing from the monitor's totals"));
                compare(inner, value, &format!("{path}.{key}"), relative)
            })
            .sum(),
        (Value::Array(actual), Value::Array(expected)) => {
            assert_eq!(actual.len(), expected.len(), "{path}");
            actual
                .iter()
                .zip(expected)
                .enumerate()
                .map(|(index, (a, e))| compare(a, e, &format!("{path}[{index}]"), relative))
                .sum()
        }
        (Value::Number(a), Value::Number(e)) => {
            let (a, e) = (a.as_f64().unwrap(), e.as_f64().unwrap());
            let scale = a.abs().max(e.abs()).max(f64::MIN_POSITIVE);
            assert!(
                (a - e).abs() <= relative * scale,
                "{path}: monitor {a}, assess {e}"
            );
            1
        }
        _ => {
            assert_eq!(actual, expected, "{path}");
            0
        }
    }
}

/// The harness run with `arguments`, `bytes` written to its standard input in pieces of
/// `piece` bytes (lines cut anywhere) from a thread of their own; its output once it ends.
fn fed_through_a_pipe(arguments: &[&str], bytes: Vec<u8>, piece: usize) -> std::process::Output {
    let mut child = harness_command()
        .args(arguments)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || {
        for chunk in bytes.chunks(piece.max(1)) {
            stdin.write_all(chunk).unwrap();
        }
    });
    let output = child.wait_with_output().unwrap();
    writer.join().unwrap();
    output
}

#[test]
fn ten_minutes_through_the_monitor_give_the_figures_assess_gives_the_same_samples() {
    let folder = tempfile::tempdir().unwrap();
    let stream = folder.path().join("ten_minutes.csv");
    simulated_stream(&stream, 600);
    // The stream through a pipe, as a logger feeds it.
    let output = fed_through_a_pipe(
        &["monitor", "-", "--rate", "500", "--columns", SEAT, "--json"],
        std::fs::read(&stream).unwrap(),
        7919,
    );
    let lines = json_lines(&success(&output));
    let updates = lines
        .iter()
        .filter(|line| line["event"] == "update")
        .count();
    assert!(
        (599..=600).contains(&updates),
        "{updates} updates for 600 s"
    );
    let monitored = totals(&lines);

    let assessed: Value = serde_json::from_str(&success(&run(&[
        "assess",
        stream.to_str().unwrap(),
        "--columns",
        SEAT,
        "--mean-of-first",
        "1",
        "--json",
    ])))
    .unwrap();
    let compared = compare(monitored, &assessed, "", 1e-9);
    assert!(compared > 60, "only {compared} numbers compared");
    for axis in ["x", "y", "z"] {
        assert_eq!(monitored["axes"][axis]["samples"], 300_001);
    }
    // The last update's running figures are the totals' own.
    let last_update = lines
        .iter()
        .rev()
        .find(|line| line["event"] == "update")
        .unwrap();
    assert_eq!(
        last_update["axes"]["y"]["mtvv"],
        monitored["axes"]["y"]["mtvv"]
    );
    // What the shift reached in its 10 minutes, against the totals rated for 8 h: A(8)
    // grows as √T.
    let a8_reached = monitored["shift"]["a8_reached"].as_f64().unwrap();
    let a8 = monitored["a8"].as_f64().unwrap();
    let ratio = a8_reached / a8;
    let expected = (600.002f64 / (8.0 * 3600.0)).sqrt();
    assert!(
        (ratio - expected).abs() < 1e-6 * expected,
        "{ratio} against {expected}"
    );
}

/// A meter's exports streamed as they are (a metadata preamble and a units row in g;
/// semicolons, decimal commas and a German time column; a header unit in g) give the figures
/// `assess` gives the files.
#[test]
fn meter_exports_streamed_as_they_are_give_the_figures_assess_gives_the_files() {
    let records = common::workspace_root().join("examples/records/day");
    for name in [
        "headland_preamble.csv",
        "field_semicolon.csv",
        "road_in_g.csv",
    ] {
        let path = records.join(name);
        let output = fed_through_a_pipe(
            &[
                "monitor",
                "-",
                "--rate",
                "1000",
                "--columns",
                "X,Y,Z",
                "--json",
            ],
            std::fs::read(&path).unwrap(),
            4099,
        );
        let lines = json_lines(&success(&output));
        // Warnings of the dose only: nothing of the stream was unreadable, a gap or a step
        // back.
        for line in lines.iter().filter(|line| line["event"] == "warning") {
            assert!(
                line["kind"] == "projected" || line["kind"] == "reached",
                "{name}: {line}"
            );
        }
        let monitored = totals(&lines);
        let assessed: Value = serde_json::from_str(&success(&run(&[
            "assess",
            path.to_str().unwrap(),
            "--columns",
            "X,Y,Z",
            "--mean-of-first",
            "1",
            "--json",
        ])))
        .unwrap();
        let mut compared = compare(&monitored["axes"], &assessed["axes"], name, 1e-9);
        for figure in ["a8", "vdv_exposure", "a_v_health", "a_v_comfort"] {
            compared += compare(&monitored[figure], &assessed[figure], figure, 1e-9);
        }
        assert_eq!(monitored["verdict"], assessed["verdict"], "{name}");
        assert_eq!(monitored["units"], assessed["units"], "{name}");
        assert!(compared > 40, "{name}: only {compared} numbers compared");
    }
}

/// Waits until the state at `path` says it has taken at least `samples` samples.
fn wait_for_state(path: &Path, samples: u64, child: &mut Child) {
    let deadline = Instant::now() + Duration::from_secs(60);
    loop {
        if let Ok(text) = std::fs::read_to_string(path) {
            if let Ok(state) = serde_json::from_str::<Value>(&text) {
                if state["state"]["shift"]["measured_samples"]
                    .as_u64()
                    .unwrap_or(0)
                    >= samples
                {
                    return;
                }
            }
        }
        assert!(
            child.try_wait().unwrap().is_none(),
            "the monitor ended early"
        );
        assert!(
            Instant::now() < deadline,
            "the state never reached {samples} samples"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn sigkill(child: &mut Child) {
    // `kill` is SIGKILL on Unix: no handler runs, nothing is flushed.
    child.kill().unwrap();
    let status = child.wait().unwrap();
    assert!(!status.success());
}

#[test]
fn a_monitor_killed_mid_shift_resumes_from_its_state_to_the_same_totals() {
    let folder = tempfile::tempdir().unwrap();
    let stream = folder.path().join("shift.csv");
    simulated_stream(&stream, 120);
    let bytes = std::fs::read(&stream).unwrap();
    let arguments = ["--rate", "500", "--columns", SEAT, "--json"];

    let whole = run(&[&["monitor", stream.to_str().unwrap()][..], &arguments].concat());
    let uninterrupted = json_lines(&success(&whole));
    let expected = totals(&uninterrupted);

    // A live stream on standard input: killed after its state holds about 40 s, then
    // started again on the stream replayed from its start (as a logger's buffer replays
    // it), which passes over what the state already has.
    let state = folder.path().join("stdin.state");
    let state_flags = [
        "--state",
        state.to_str().unwrap(),
        "--checkpoint-every",
        "0.1",
    ];
    let mut first = harness_command()
        .args([&["monitor", "-"][..], &arguments, &state_flags].concat())
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut stdin = first.stdin.take().unwrap();
    let half = bytes.len() / 2;
    // Lines cut anywhere: the state holds only whole ones.
    for chunk in bytes[..half].chunks(4093) {
        stdin.write_all(chunk).unwrap();
    }
    stdin.flush().unwrap();
    wait_for_state(&state, 15_000, &mut first);
    sigkill(&mut first);
    drop(stdin);
    let resumed = fed_through_a_pipe(
        &[
            &["monitor", "-"][..],
            &arguments,
            &state_flags,
            &["--resume"],
        ]
        .concat(),
        bytes.clone(),
        bytes.len(),
    );
    let resumed_lines = json_lines(&success(&resumed));
    let carried = totals(&resumed_lines);
    assert_eq!(
        carried["axes"], expected["axes"],
        "the axes' figures differ"
    );
    for field in ["a8", "vdv_exposure", "a_v_health", "a_v_comfort", "verdict"] {
        assert_eq!(carried[field], expected[field], "{field}");
    }
    assert_eq!(carried["shift"]["gap_s"], 0.0);
    assert!(carried["shift"]["passed_over_frames"].as_u64().unwrap() > 10_000);
    assert!(
        resumed_lines.iter().any(|line| line["kind"] == "time_back"),
        "the replay's passing over is said"
    );

    // A file being written, followed: killed, then carried on from the byte its state
    // stopped at once the rest has been written (and read to its end, not followed).
    let growing = folder.path().join("growing.csv");
    std::fs::write(&growing, &bytes[..half]).unwrap();
    let file_state = folder.path().join("file.state");
    let file_flags = [
        "--state",
        file_state.to_str().unwrap(),
        "--checkpoint-every",
        "0.1",
    ];
    let mut follower = harness_command()
        .args(
            [
                &["monitor", growing.to_str().unwrap(), "--follow"][..],
                &arguments,
                &file_flags,
            ]
            .concat(),
        )
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    wait_for_state(&file_state, 25_000, &mut follower);
    sigkill(&mut follower);
    std::fs::OpenOptions::new()
        .append(true)
        .open(&growing)
        .unwrap()
        .write_all(&bytes[half..])
        .unwrap();
    let carried_on = run(&[
        &["monitor", growing.to_str().unwrap()][..],
        &arguments,
        &file_flags,
        &["--resume"],
    ]
    .concat());
    let from_file = json_lines(&success(&carried_on));
    let from_file = totals(&from_file);
    assert_eq!(from_file["axes"], expected["axes"]);
    assert_eq!(
        from_file["shift"]["passed_over_frames"], 0,
        "a file is read on from its byte"
    );

    // A state of other settings is refused by name, and a file that is not a state too.
    let other_rate = run(&[
        "monitor",
        stream.to_str().unwrap(),
        "--rate",
        "1000",
        "--columns",
        SEAT,
        "--state",
        state.to_str().unwrap(),
        "--resume",
    ]);
    assert_eq!(other_rate.status.code(), Some(2));
    let said = String::from_utf8_lossy(&other_rate.stderr);
    assert!(
        said.contains("sampled at 500 Hz, this run at 1000 Hz"),
        "{said}"
    );
    std::fs::write(&state, "{\"format\":\"harness-monitor-state\",\"vers").unwrap();
    let broken = run(&[
        &["monitor", stream.to_str().unwrap()][..],
        &arguments,
        &state_flags,
        &["--resume"],
    ]
    .concat());
    assert_eq!(broken.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&broken.stderr).contains("is not a monitor's state"));
}

/// A stream at 200 Hz of `seconds`, a 2 Hz sine on z, with the rows `edit` changes.
fn synthetic(path: &Path, seconds: f64, edit: impl Fn(usize, f64, &mut String)) {
    let mut text = String::from("time,z [m/s2]\n");
    let count = (seconds * 200.0) as usize;
    for index in 0..count {
        let time = index as f64 / 200.0;
        let mut line = format!(
            "{time},{}\n",
            0.8 * (2.0 * std::f64::consts::PI * 2.0 * time).sin()
        );
        edit(index, time, &mut line);
        text.push_str(&line);
    }
    std::fs::write(path, text).unwrap();
}

#[test]
fn gaps_samples_at_the_range_and_implausible_values_are_said_and_handled() {
    let folder = tempfile::tempdir().unwrap();
    let stream = folder.path().join("troubled.csv");
    synthetic(&stream, 30.0, |index, time, line| {
        if (2000..2400).contains(&index) {
            line.clear(); // two seconds missing
        } else if index == 3000 {
            *line = format!("{time},not a number\n");
        } else if index == 3100 {
            *line = format!("{time},9000\n");
        } else if (4000..4010).contains(&index) {
            *line = format!("{time},40\n");
        }
    });
    let output = run(&[
        "monitor",
        stream.to_str().unwrap(),
        "--rate",
        "200",
        "--range",
        "40",
        "--json",
    ]);
    let lines = json_lines(&success(&output));
    let warnings: Vec<&Value> = lines
        .iter()
        .filter(|line| line["event"] == "warning")
        .collect();
    let kinds: Vec<&str> = warnings
        .iter()
        .map(|w| w["kind"].as_str().unwrap())
        .collect();
    for kind in ["gap", "implausible", "saturation"] {
        assert!(kinds.contains(&kind), "no {kind} warning in {kinds:?}");
    }
    let gap = warnings.iter().find(|w| w["kind"] == "gap").unwrap();
    assert!((gap["value"].as_f64().unwrap() - 2.0).abs() < 1e-9, "{gap}");
    assert!(
        gap["text"].as_str().unwrap().contains("2 s missing"),
        "{gap}"
    );
    let shift = &totals(&lines)["shift"];
    assert_eq!(shift["gaps"], 1);
    assert_eq!(shift["implausible_frames"], 2);
    assert_eq!(shift["saturated"]["z"], 10);
    // The gap and the two frames left out count as shift time, not as samples.
    let elapsed_s = shift["elapsed_h"].as_f64().unwrap() * 3600.0;
    let measured_s = shift["measured_h"].as_f64().unwrap() * 3600.0;
    assert!((elapsed_s - measured_s - (2.0 + 2.0 / 200.0)).abs() < 1e-9);
    assert!((measured_s - (6000.0 - 400.0 - 2.0) / 200.0).abs() < 1e-9);
}

/// Reads `reader`'s lines on a thread, sending each.
fn lines_of(reader: impl Read + Send + 'static) -> std::sync::mpsc::Receiver<String> {
    let (sender, receiver) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(reader).lines() {
            let Ok(line) = line else { return };
            if sender.send(line).is_err() {
                return;
            }
        }
    });
    receiver
}

/// The first line `receiver` gives that satisfies `wanted`, within `seconds`.
fn wait_for_line(
    receiver: &std::sync::mpsc::Receiver<String>,
    seconds: u64,
    wanted: impl Fn(&str) -> bool,
) -> String {
    let deadline = Instant::now() + Duration::from_secs(seconds);
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        match receiver.recv_timeout(left) {
            Ok(line) if wanted(&line) => return line,
            Ok(_) => {}
            Err(error) => panic!("no such line within {seconds} s: {error}"),
        }
    }
}

#[test]
fn a_silent_sensor_is_a_warning_after_the_timeout_and_its_silence_a_gap() {
    let mut monitor = harness_command()
        .args([
            "monitor",
            "-",
            "--rate",
            "200",
            "--timeout",
            "0.5",
            "--json",
        ])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut stdin = monitor.stdin.take().unwrap();
    let lines = lines_of(monitor.stdout.take().unwrap());
    let sine = |from: usize, to: usize| -> String {
        (from..to)
            .map(|k| format!("{}\n", 0.5 * (k as f64 * 0.05).sin()))
            .collect()
    };
    stdin.write_all(b"z\n").unwrap();
    stdin.write_all(sine(0, 600).as_bytes()).unwrap();
    stdin.flush().unwrap();
    let silence = wait_for_line(&lines, 20, |line| line.contains("\"kind\":\"silence\""));
    assert!(
        silence.contains("no samples from standard input for 0.5 s"),
        "{silence}"
    );
    std::thread::sleep(Duration::from_millis(300));
    stdin.write_all(sine(600, 1200).as_bytes()).unwrap();
    drop(stdin);
    let mut rest = Vec::new();
    while let Ok(line) = lines.recv_timeout(Duration::from_secs(20)) {
        rest.push(line);
    }
    assert!(monitor.wait().unwrap().success());
    let parsed = json_lines(&rest.join("\n"));
    let gap = parsed
        .iter()
        .find(|line| line["kind"] == "gap")
        .expect("the silence as a gap");
    assert!(gap["value"].as_f64().unwrap() >= 0.5, "{gap}");
    assert_eq!(totals(&parsed)["shift"]["gaps"], 1);
}

fn free_udp_port() -> u16 {
    std::net::UdpSocket::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

#[test]
fn a_simulation_streamed_over_udp_is_monitored_to_the_figures_of_its_samples() {
    let folder = tempfile::tempdir().unwrap();
    let port = free_udp_port();
    let address = format!("udp://127.0.0.1:{port}");
    let mut monitor = harness_command()
        .args([
            "monitor",
            &address,
            "--rate",
            "500",
            "--columns",
            SEAT,
            "--json",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let said = lines_of(monitor.stderr.take().unwrap());
    wait_for_line(&said, 20, |line| {
        line.starts_with("monitor: reading udp://")
    });
    let sent = run(&[
        "simulate",
        common::packed_fmu().to_str().unwrap(),
        "--set",
        "model=full_vehicle",
        "--stop",
        "20",
        "--stream",
        &address,
        "--speed",
        "10",
        "--record",
        SEAT,
    ]);
    assert!(
        sent.status.success(),
        "{}",
        String::from_utf8_lossy(&sent.stderr)
    );
    let output = monitor.wait_with_output().unwrap();
    let lines = json_lines(&success(&output));
    let monitored = totals(&lines);
    assert_eq!(
        monitored["shift"]["gaps"], 0,
        "datagrams were lost on the loopback"
    );
    // The same samples from standard output, rated by assess.
    let stream = folder.path().join("twenty.csv");
    let output = harness_command()
        .args([
            "simulate",
            common::packed_fmu().to_str().unwrap(),
            "--set",
            "model=full_vehicle",
            "--stop",
            "20",
            "--stream",
            "-",
            "--speed",
            "0",
            "--record",
            SEAT,
        ])
        .output()
        .unwrap();
    std::fs::write(&stream, &output.stdout).unwrap();
    let assessed: Value = serde_json::from_str(&success(&run(&[
        "assess",
        stream.to_str().unwrap(),
        "--columns",
        SEAT,
        "--mean-of-first",
        "1",
        "--json",
    ])))
    .unwrap();
    compare(monitored, &assessed, "", 1e-9);
}

/// A pseudo-terminal pair: the test writes to the first, the monitor reads the second's
/// path as a serial port.
fn pseudo_terminal() -> (std::fs::File, PathBuf) {
    let mut controller = 0;
    let mut device = 0;
    // SAFETY: openpty writes the two descriptors; the name and settings may be null.
    let result = unsafe {
        libc::openpty(
            &mut controller,
            &mut device,
            std::ptr::null_mut(),
            std::ptr::null(),
            std::ptr::null(),
        )
    };
    assert_eq!(result, 0, "openpty failed");
    let path = std::fs::read_link(format!("/proc/self/fd/{device}")).unwrap();
    // SAFETY: the descriptor is ours and open; the File owns it from here.
    let controller = unsafe { <std::fs::File as std::os::fd::FromRawFd>::from_raw_fd(controller) };
    // The device side stays open in this process too (closing it would hang up the line
    // before the monitor opens it); it is left to the end of the test.
    (controller, path)
}

#[test]
fn a_serial_port_is_read_and_sigterm_ends_the_shift_with_its_totals() {
    let (mut controller, device) = pseudo_terminal();
    let source = format!("serial://{}?baud=115200", device.display());
    let mut monitor = harness_command()
        .args(["monitor", &source, "--rate", "200", "--json"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let lines = lines_of(monitor.stdout.take().unwrap());
    let said = lines_of(monitor.stderr.take().unwrap());
    wait_for_line(&said, 20, |line| {
        line.starts_with("monitor: reading serial://")
    });
    // A decimal comma after a semicolon, as a European logger writes it.
    let mut text = String::from("time;z [g]\r\n");
    for k in 0..1000 {
        let time = k as f64 / 200.0;
        text.push_str(
            &format!(
                "{time};{}\r\n",
                0.05 * (2.0 * std::f64::consts::PI * 4.0 * time).sin()
            )
            .replace('.', ","),
        );
    }
    for chunk in text.as_bytes().chunks(256) {
        controller.write_all(chunk).unwrap();
        std::thread::sleep(Duration::from_millis(2));
    }
    wait_for_line(&lines, 20, |line| line.contains("\"sequence\":4,"));
    // SAFETY: signals the child this test started.
    unsafe { libc::kill(monitor.id() as i32, libc::SIGTERM) };
    let last = wait_for_line(&lines, 20, |line| line.contains("\"event\":\"totals\""));
    assert!(monitor.wait().unwrap().success());
    let totals: Value = serde_json::from_str(&last).unwrap();
    assert_eq!(totals["stream_ended"], false);
    let z = &totals["totals"]["axes"]["z"];
    assert!(z["samples"].as_u64().unwrap() >= 800, "{z}");
    assert_eq!(totals["totals"]["units"]["z"]["unit"], "g");
    drop(controller);
}

#[test]
fn the_dashboard_serves_its_page_and_the_updates_json_prints() {
    let mut monitor = harness_command()
        .args([
            "monitor",
            "-",
            "--rate",
            "200",
            "--serve",
            "127.0.0.1:0",
            "--json",
        ])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let said = lines_of(monitor.stderr.take().unwrap());
    let line = wait_for_line(&said, 20, |line| line.starts_with("dashboard: http://"));
    let address = line
        .trim_start_matches("dashboard: http://")
        .trim_end_matches('/')
        .to_string();
    let get = |path: &str| -> String {
        let mut connection = std::net::TcpStream::connect(&address).unwrap();
        write!(
            connection,
            "GET {path} HTTP/1.1\r\nHost: {address}\r\nConnection: close\r\n\r\n"
        )
        .unwrap();
        let mut answer = String::new();
        connection.read_to_string(&mut answer).unwrap();
        answer
    };
    let page = get("/");
    assert!(page.starts_with("HTTP/1.1 200"), "{page}");
    assert!(page.contains("new EventSource(\"/events\")"));
    for outside in ["src=\"http", "href=\"http", "url(http", "@import", "<link"] {
        assert!(
            !page.contains(outside),
            "the page loads nothing from elsewhere: {outside}"
        );
    }
    assert!(get("/elsewhere").starts_with("HTTP/1.1 404"));

    let mut events = std::net::TcpStream::connect(&address).unwrap();
    write!(events, "GET /events HTTP/1.1\r\nHost: {address}\r\n\r\n").unwrap();
    let events = lines_of(events);
    let mut stdin = monitor.stdin.take().unwrap();
    let lines = lines_of(monitor.stdout.take().unwrap());
    let mut text = String::from("time,z\n");
    for k in 0..1000 {
        text.push_str(&format!(
            "{},{}\n",
            k as f64 / 200.0,
            0.4 * (k as f64 * 0.1).sin()
        ));
    }
    stdin.write_all(text.as_bytes()).unwrap();
    stdin.flush().unwrap();
    // The page gets the latest update when it connects, then each new one: the first it
    // gets (whichever the monitor had reached, as the connection may be accepted after the
    // stream was read) is what --json printed under the same sequence number.
    let sent = wait_for_line(&events, 20, |line| {
        line.starts_with("data: {\"event\":\"update\",\"sequence\":")
    });
    let sequence: String = sent
        .trim_start_matches("data: {\"event\":\"update\",\"sequence\":")
        .chars()
        .take_while(char::is_ascii_digit)
        .collect();
    assert!(!sequence.is_empty(), "{sent}");
    let printed = wait_for_line(&lines, 20, |line| {
        line.starts_with(&format!("{{\"event\":\"update\",\"sequence\":{sequence},"))
    });
    assert_eq!(
        sent.trim_start_matches("data: "),
        printed,
        "the page gets what --json prints"
    );
    drop(stdin);
    assert!(monitor.wait().unwrap().success());
}

#[test]
fn on_warning_runs_its_command_with_the_warning() {
    let folder = tempfile::tempdir().unwrap();
    let stream = folder.path().join("rough.csv");
    // 2 m/s² r.m.s. at 4 Hz on z: far above the action value at any shift's end.
    synthetic(&stream, 20.0, |_, time, line| {
        *line = format!(
            "{time},{}\n",
            2.0 * 2f64.sqrt() * (2.0 * std::f64::consts::PI * 4.0 * time).sin()
        );
    });
    let heard = folder.path().join("heard.txt");
    let command = format!(
        "printf '%s|%s\\n' \"$HARNESS_WARNING_KIND\" \"$HARNESS_WARNING\" >> '{}'",
        heard.display()
    );
    let output = run(&[
        "monitor",
        stream.to_str().unwrap(),
        "--rate",
        "200",
        "--recent",
        "5",
        "--on-warning",
        &command,
    ]);
    let text = success(&output);
    assert!(text.contains("WARNING at"), "{text}");
    let deadline = Instant::now() + Duration::from_secs(10);
    let heard_text = loop {
        let heard_text = std::fs::read_to_string(&heard).unwrap_or_default();
        if heard_text.lines().count() >= 2 || Instant::now() > deadline {
            break heard_text;
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    assert!(
        heard_text.lines().any(|line| line.starts_with("projected|at the present level the shift's A(8) will be")),
        "{heard_text}"
    );
    assert!(
        heard_text.contains("above the limit value of 1.15 m/s²"),
        "{heard_text}"
    );
}

#[test]
fn wrong_arguments_are_refused_with_what_to_write() {
    let folder = tempfile::tempdir().unwrap();
    let stream = folder.path().join("short.csv");
    synthetic(&stream, 3.0, |_, _, _| {});
    let missing = run(&[
        "monitor",
        stream.to_str().unwrap(),
        "--rate",
        "200",
        "--columns",
        "x",
    ]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&missing.stderr)
        .contains("the stream has no column x: its header has time, z [m/s2]"));
    let address = run(&["monitor", "udp://nowhere", "--rate", "200"]);
    assert_eq!(address.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&address.stderr).contains("udp://HOST:PORT"));
    let values = run(&[
        "monitor",
        stream.to_str().unwrap(),
        "--rate",
        "200",
        "--a8-values",
        "1.2,0.5",
    ]);
    assert_eq!(values.status.code(), Some(2));
    let resume = run(&[
        "monitor",
        stream.to_str().unwrap(),
        "--rate",
        "200",
        "--resume",
    ]);
    assert_eq!(resume.status.code(), Some(2));
    // Time stamps at 200 Hz read at another rate would be all gaps or all steps back: the
    // rate is refused, with the stamps' own, before any sample is taken.
    for other in ["250", "400"] {
        let state = folder.path().join(format!("at-{other}.state"));
        let wrong_rate = run(&[
            "monitor",
            stream.to_str().unwrap(),
            "--rate",
            other,
            "--state",
            state.to_str().unwrap(),
        ]);
        assert_eq!(wrong_rate.status.code(), Some(2), "--rate {other}");
        let said = String::from_utf8_lossy(&wrong_rate.stderr);
        assert!(
            said.contains("its time stamps are 0.005 s apart (200 Hz), but the rate given is"),
            "{said}"
        );
        assert!(!said.contains("WARNING"), "{said}");
        assert!(!state.exists(), "no state of a refused stream");
    }
    // A rate too low for the weighting is a wrong --rate too.
    let low = run(&["monitor", stream.to_str().unwrap(), "--rate", "100"]);
    assert_eq!(low.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&low.stderr).contains("--rate: sample rate 100 Hz is too low"));
}
