//! What watching a shift costs: a 12-hour stream of three axes at 1000 Hz (43.2 million
//! frames) fed to `harness monitor` through a pipe as fast as it reads it, as CSV lines and
//! as binary f32 frames, with its state checkpointed; its speed as a multiple of real time,
//! its processor time per second of the shift (what it takes of a core when the stream comes
//! at real time) and its peak resident memory, for a 1-hour and a 12-hour shift (constant
//! memory: the same peak for both); and a minute of the CSV at real time, a line a
//! millisecond as a sensor sends it (what it takes of a core then). The baseline of the
//! same run: the same CSV bytes piped
//! through a process that only reads them (`cat` to /dev/null), and `harness assess` of a
//! 1-hour CSV file of the same samples (the same evaluation, offline).
//!
//! Run: `cargo bench -p harness --bench monitor`.

use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Instant;

const RATE: usize = 1000;
/// The block of samples the stream repeats: 10 s, so that the stream is a pipe's worth of
/// bytes written without formatting costing the feeder anything.
const BLOCK_SECONDS: usize = 10;

/// Three axes of a seat on rough ground: tones and a deterministic noise.
fn block_samples() -> Vec<[f32; 3]> {
    let mut noise: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = move || {
        noise ^= noise << 13;
        noise ^= noise >> 7;
        noise ^= noise << 17;
        (noise >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    (0..RATE * BLOCK_SECONDS)
        .map(|k| {
            let t = k as f64 / RATE as f64;
            let tau = 2.0 * std::f64::consts::PI;
            [
                (0.3 * (tau * 1.7 * t).sin() + 0.2 * next()) as f32,
                (0.2 * (tau * 2.3 * t).sin() + 0.15 * next()) as f32,
                (0.8 * (tau * 4.5 * t).sin() + 0.3 * (tau * 10.0 * t).sin() + 0.4 * next()) as f32,
            ]
        })
        .collect()
}

fn csv_block(samples: &[[f32; 3]]) -> Vec<u8> {
    let mut text = String::new();
    for [x, y, z] in samples {
        text.push_str(&format!("{x},{y},{z}\n"));
    }
    text.into_bytes()
}

fn binary_block(samples: &[[f32; 3]]) -> Vec<u8> {
    samples
        .iter()
        .flat_map(|frame| frame.iter().flat_map(|value| value.to_le_bytes()))
        .collect()
}

/// One whole process's cost: wall time, processor time (user and system) and peak RSS.
struct Cost {
    wall_s: f64,
    cpu_s: f64,
    peak_rss_mib: f64,
}

/// Runs the command with `header` and then `block` written `repeats` times to its standard
/// input, as fast as it reads them, and waits for it with its own resource usage.
fn run(command: &mut Command, header: &[u8], block: &[u8], repeats: usize) -> Cost {
    let header = header.to_vec();
    let block = block.to_vec();
    run_fed(command, move |input| {
        input.write_all(&header).unwrap();
        for _ in 0..repeats {
            input.write_all(&block).unwrap();
        }
    })
}

/// Runs the command with `header` and then `seconds` of the block's lines written to its
/// standard input at real time, each line alone as a sensor sends it, one a millisecond.
fn run_at_real_time(command: &mut Command, header: &[u8], block: &[u8], seconds: usize) -> Cost {
    let header = header.to_vec();
    let lines: Vec<Vec<u8>> = block
        .split_inclusive(|&byte| byte == b'\n')
        .map(<[u8]>::to_vec)
        .collect();
    run_fed(command, move |input| {
        input.write_all(&header).unwrap();
        input.flush().unwrap();
        let start = Instant::now();
        for index in 0..seconds * RATE {
            input.write_all(&lines[index % lines.len()]).unwrap();
            input.flush().unwrap();
            let due = start + std::time::Duration::from_micros((index as u64 + 1) * 1000);
            if let Some(wait) = due.checked_duration_since(Instant::now()) {
                std::thread::sleep(wait);
            }
        }
    })
}

// The child is waited for by wait4 (for its own resource usage), which std does not see.
#[allow(clippy::zombie_processes)]
fn run_fed(
    command: &mut Command,
    feed: impl FnOnce(&mut std::process::ChildStdin) + Send + 'static,
) -> Cost {
    let start = Instant::now();
    let mut child = command
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("the command starts");
    let mut input = child.stdin.take().unwrap();
    let feeder = std::thread::spawn(move || feed(&mut input));
    let mut status = 0;
    // SAFETY: an all-zero rusage is a valid value for wait4 to fill.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: waits for this process's own child, whose id it has; nothing else waits for it.
    let waited = unsafe { libc::wait4(child.id() as i32, &mut status, 0, &mut usage) };
    let wall_s = start.elapsed().as_secs_f64();
    assert_eq!(waited, child.id() as i32, "wait4 for the child");
    assert!(
        libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0,
        "the command succeeds ({status})"
    );
    feeder.join().unwrap();
    let seconds = |time: libc::timeval| time.tv_sec as f64 + time.tv_usec as f64 * 1e-6;
    Cost {
        wall_s,
        cpu_s: seconds(usage.ru_utime) + seconds(usage.ru_stime),
        peak_rss_mib: usage.ru_maxrss as f64 / 1024.0,
    }
}

fn monitor(binary: bool, state: &Path) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_harness"));
    command.args(["monitor", "-", "--rate", "1000", "--json", "--state"]);
    command.arg(state);
    if binary {
        command.args(["--binary", "--axes", "x,y,z", "--unit", "m/s2"]);
    }
    command
}

fn say(name: &str, hours: usize, costs: &[Cost]) {
    let shift_s = (hours * 3600) as f64;
    let speeds: Vec<f64> = costs.iter().map(|cost| shift_s / cost.wall_s).collect();
    let core: Vec<f64> = costs
        .iter()
        .map(|cost| 100.0 * cost.cpu_s / shift_s)
        .collect();
    let rss: Vec<f64> = costs.iter().map(|cost| cost.peak_rss_mib).collect();
    let span = |values: &[f64]| {
        (
            values.iter().copied().fold(f64::INFINITY, f64::min),
            values.iter().copied().fold(0.0, f64::max),
        )
    };
    let (speed_low, speed_high) = span(&speeds);
    let (core_low, core_high) = span(&core);
    let (rss_low, rss_high) = span(&rss);
    println!(
        "{name}, {hours} h: {speed_low:.0} to {speed_high:.0} times real time; \
         {core_low:.4} to {core_high:.4} % of a core at real time; \
         peak RSS {rss_low:.1} to {rss_high:.1} MiB"
    );
}

fn main() {
    let samples = block_samples();
    let csv = csv_block(&samples);
    let binary = binary_block(&samples);
    let header = b"x [m/s2],y [m/s2],z [m/s2]\n";
    let blocks_per_hour = 3600 / BLOCK_SECONDS;
    let folder = tempfile::tempdir().unwrap();
    let state = folder.path().join("shift.state");
    let repetitions = 2;
    println!(
        "the 12-hour stream: {:.2} GB of CSV, {:.2} GB of binary frames",
        (csv.len() * 12 * blocks_per_hour) as f64 / 1e9,
        (binary.len() * 12 * blocks_per_hour) as f64 / 1e9
    );

    let pipe: Vec<Cost> = (0..repetitions)
        .map(|_| {
            let mut cat = Command::new("sh");
            cat.args(["-c", "cat > /dev/null"]);
            run(&mut cat, header, &csv, 12 * blocks_per_hour)
        })
        .collect();
    say("baseline: the CSV through cat", 12, &pipe);

    let hour_file = folder.path().join("hour.csv");
    {
        let mut file = std::io::BufWriter::new(std::fs::File::create(&hour_file).unwrap());
        file.write_all(header).unwrap();
        for _ in 0..blocks_per_hour {
            file.write_all(&csv).unwrap();
        }
    }
    let assess: Vec<Cost> = (0..repetitions)
        .map(|_| {
            let mut command = Command::new(env!("CARGO_BIN_EXE_harness"));
            command
                .args(["assess", "--rate", "1000", "--columns", "x,y,z", "--json"])
                .args(["--mean-of-first", "1"])
                .arg(&hour_file);
            run(&mut command, b"", b"", 0)
        })
        .collect();
    say("baseline: assess of a 1-hour CSV file", 1, &assess);

    let mut monitored = Vec::new();
    for (name, binary_frames, block) in [("CSV", false, &csv), ("binary", true, &binary)] {
        for hours in [1, 12] {
            let costs: Vec<Cost> = (0..repetitions)
                .map(|_| {
                    let header: &[u8] = if binary_frames { b"" } else { header };
                    run(
                        &mut monitor(binary_frames, &state),
                        header,
                        block,
                        hours * blocks_per_hour,
                    )
                })
                .collect();
            say(&format!("monitor, {name}"), hours, &costs);
            monitored.push((name, hours, costs));
        }
    }

    // At real time, a line a millisecond: the processor time it takes of a core.
    let seconds = 60;
    for run_index in 0..repetitions {
        let cost = run_at_real_time(&mut monitor(false, &state), header, &csv, seconds);
        println!(
            "monitor, CSV at real time, a line a millisecond for {seconds} s (run {}): {:.2} % \
             of a core ({:.3} s of processor time in {:.1} s)",
            run_index + 1,
            100.0 * cost.cpu_s / cost.wall_s,
            cost.cpu_s,
            cost.wall_s
        );
    }

    let per_hour = |costs: &[Cost], hours: usize| {
        costs
            .iter()
            .map(|cost| cost.wall_s)
            .fold(f64::INFINITY, f64::min)
            / hours as f64
    };
    let assess_hour = per_hour(&assess, 1);
    let cat_hour = per_hour(&pipe, 12);
    for (name, hours, costs) in &monitored {
        let hour = per_hour(costs, *hours);
        println!(
            "monitor, {name}, {hours} h: {:.2} times assess's time per hour of samples, \
             {:.1} times cat's",
            hour / assess_hour,
            hour / cat_hour
        );
    }
    let peak = |name: &str, hours: usize| {
        monitored
            .iter()
            .find(|(n, h, _)| *n == name && *h == hours)
            .map(|(_, _, costs)| costs.iter().map(|c| c.peak_rss_mib).fold(0.0, f64::max))
            .unwrap()
    };
    for name in ["CSV", "binary"] {
        println!(
            "monitor, {name}: peak RSS of the 12-hour shift {:.3} times the 1-hour shift's",
            peak(name, 12) / peak(name, 1)
        );
    }
}
