//! Throughput of the harness, measured in one run against baselines of the same run:
//!
//! 1. one 10 s simulation (5000 steps of 0.002 s, recording the seat acceleration):
//!    the model in-process, the harness's master through the packed FMU, and
//!    `fmpy.simulate_fmu` on the same FMU;
//! 2. a paper-sized GA (population 50, 100 generations) on 1 and 2 threads, and the same
//!    number of evaluations driven through fmpy (estimated from its per-simulation time);
//! 3. the cost of `--isolate` (the FMU in a child process), as whole `harness` processes:
//!    `simulate` of 10 s and of 100 s with and without it (the difference per step, and per
//!    run), and a small `optimize` (population 20, 10 generations) with and without it (the
//!    difference per design).
//!
//! Run: `cargo xtask pack && cargo bench -p harness --bench throughput` (fmpy from `.venv`).

use std::hint::black_box;
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use harness_core::fmu::{open, Experiment, Session};
use harness_core::optimize::objective::{DesignEvaluator, ObjectiveKind, ObjectiveSpec};
use harness_core::optimize::{
    parse_variable, with_threaded_evaluator, GaOptions, GeneticAlgorithm,
};

fn fastest(repetitions: usize, mut run: impl FnMut()) -> Duration {
    run();
    (0..repetitions)
        .map(|_| {
            let start = Instant::now();
            run();
            start.elapsed()
        })
        .min()
        .unwrap()
}

fn main() {
    let root = Path::new(env!("WORKSPACE_ROOT"));
    let fmu_path = root.join("dist").join("SeatHarvester.fmu");
    assert!(
        fmu_path.is_file(),
        "{} is missing: run `cargo xtask pack` first",
        fmu_path.display()
    );
    let fmu = open(&fmu_path).unwrap();
    let experiment = Experiment::new(0.0, 10.0, 0.002).unwrap();

    let in_process = fastest(20, || {
        let mut simulation = seat_harvester::model::Simulation::new(
            seat_harvester::model::Parameters::default(),
            0.0,
        )
        .unwrap();
        let mut trace = Vec::with_capacity(5001);
        trace.push(simulation.output(seat_harvester::model::Output::SeatAcceleration));
        for n in 1..=5000u64 {
            simulation.advance_to(n as f64 * 0.002).unwrap();
            trace.push(simulation.output(seat_harvester::model::Output::SeatAcceleration));
        }
        black_box(trace);
    });
    let mut session = Session::new(&fmu, &["seat_acceleration".to_string()]).unwrap();
    let master = fastest(20, || {
        black_box(session.run(&[], &experiment).unwrap());
    });

    let python = root.join(".venv").join("bin").join("python");
    let fmpy_seconds = Command::new(&python)
        .arg(root.join("harness").join("benches").join("fmpy_timing.py"))
        .arg(&fmu_path)
        .arg("5")
        .output()
        .ok()
        .filter(|output| output.status.success())
        .and_then(|output| serde_json::from_slice::<serde_json::Value>(&output.stdout).ok())
        .and_then(|value| value["simulation_s"].as_f64());

    let variables: Vec<_> = ["m2=40:80", "k2=2000:20000", "c2=500:20000", "V=0.5:2.5"]
        .iter()
        .map(|text| parse_variable(text).unwrap())
        .collect();
    let spec = ObjectiveSpec {
        output: "seat_acceleration".into(),
        kind: ObjectiveKind::Raw,
        axes: Vec::new(),
        experiment,
        fixed: Vec::new(),
        cases: Vec::new(),
        constraints: Vec::new(),
        time_limit_s: None,
    };
    let genetic_algorithm = GeneticAlgorithm::new(
        variables.clone(),
        GaOptions {
            population_size: 50,
            generations: 100,
            seed: 1,
            ..GaOptions::default()
        },
    )
    .unwrap();
    let mut results = Vec::new();
    for threads in [1, 2] {
        let start = Instant::now();
        let result = with_threaded_evaluator(
            threads,
            |_| DesignEvaluator::new(&fmu, &spec, &variables),
            |evaluator, values| evaluator.evaluate(values),
            |evaluator| genetic_algorithm.run(evaluator),
        )
        .unwrap()
        .unwrap();
        results.push((threads, start.elapsed(), result));
    }
    assert_eq!(
        results[0].2.best_values, results[1].2.best_values,
        "thread count changed the result"
    );
    let long_run = long_simulation(&fmu_path, &python);

    let milliseconds = |duration: Duration| duration.as_secs_f64() * 1e3;
    let ga_seconds = |index: usize| results[index].1.as_secs_f64();
    let evaluations = results[1].2.evaluations as f64;
    println!("| measure | before | target | now |");
    println!("|---|---|---|---|");
    println!(
        "| one 10 s simulation, model in-process | 0.54 ms | | {:.3} ms |",
        milliseconds(in_process)
    );
    println!(
        "| one 10 s simulation, harness master through the FMU | 1.26× in-process | | {:.3} ms ({:.2}× in-process) |",
        milliseconds(master),
        master.as_secs_f64() / in_process.as_secs_f64()
    );
    match fmpy_seconds {
        Some(seconds) => println!(
            "| one 10 s simulation vs `fmpy.simulate_fmu` ({:.2} ms) | 34–47× faster | ≥ 150× faster | {:.0}× faster |",
            seconds * 1e3,
            seconds / master.as_secs_f64()
        ),
        None => println!(
            "| one 10 s simulation vs `fmpy.simulate_fmu` | 34–47× faster | ≥ 150× faster | not measured ({} not found or failed) |",
            python.display()
        ),
    }
    if let Some(long_run) = &long_run {
        println!(
            "| `harness simulate --stop 2000` (10⁶ steps), whole process, vs fmpy ({:.2} s, {:.0} MiB) | 14× faster, 145 MB | ≥ 100× faster, memory independent of the length | {:.0}× faster ({:.3} s); {:.1} MiB, {:.1} MiB for 200 s |",
            long_run.fmpy_s,
            long_run.fmpy_mib,
            long_run.fmpy_s / long_run.harness_s,
            long_run.harness_s,
            long_run.harness_mib,
            long_run.short_harness_mib
        );
    }
    println!(
        "| paper-sized GA (50 × 100, {} evaluations), 2 threads | 1.5–2.2 s | ≤ 0.5 s | {:.2} s ({:.2} s on 1 thread) |",
        results[1].2.evaluations,
        ga_seconds(1),
        ga_seconds(0)
    );
    println!(
        "| GA speed-up 1 → 2 threads | 1.94× | ≥ 1.85× | {:.2}× |",
        ga_seconds(0) / ga_seconds(1)
    );
    if let Some(seconds) = fmpy_seconds {
        println!(
            "| GA vs the same evaluations through fmpy (about {:.0} s) | 52–76× | ≥ 200× | {:.0}× |",
            evaluations * seconds,
            evaluations * seconds / ga_seconds(1)
        );
    }

    isolation_cost(&fmu_path);
}

/// `harness simulate FMU --stop 2000` (10⁶ steps, rated, nothing written) against
/// `fmpy.simulate_fmu` of the same run, as whole processes: wall time and peak memory, and the
/// harness's peak memory for a run a tenth as long.
struct LongRun {
    harness_s: f64,
    harness_mib: f64,
    short_harness_mib: f64,
    fmpy_s: f64,
    fmpy_mib: f64,
}

/// Wall time (fastest of `repetitions`) and peak resident memory (the largest) of a command,
/// each run's own, as `wait4` reports it.
fn whole_process(command: &mut Command, repetitions: usize) -> Option<(f64, f64)> {
    let mut fastest = f64::INFINITY;
    let mut peak_mib = 0.0f64;
    for _ in 0..repetitions {
        let start = Instant::now();
        let child = command.stdout(std::process::Stdio::null()).spawn().ok()?;
        let mut status = 0;
        // SAFETY: waits for our own child, filling the two values it is given.
        let usage = unsafe {
            let mut usage = std::mem::zeroed::<libc::rusage>();
            if libc::wait4(child.id() as libc::pid_t, &mut status, 0, &mut usage) < 0 {
                return None;
            }
            usage
        };
        let elapsed = start.elapsed().as_secs_f64();
        if !(libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0) {
            return None;
        }
        fastest = fastest.min(elapsed);
        peak_mib = peak_mib.max(usage.ru_maxrss as f64 / 1024.0);
    }
    Some((fastest, peak_mib))
}

fn long_simulation(fmu_path: &Path, python: &Path) -> Option<LongRun> {
    let fmu = fmu_path.to_str()?;
    let harness = |stop: &str| {
        let mut command = Command::new(env!("CARGO_BIN_EXE_harness"));
        command.args(["simulate", fmu, "--stop", stop, "--step", "0.002"]);
        command
    };
    let (_, short_harness_mib) = whole_process(&mut harness("200"), 3)?;
    let (harness_s, harness_mib) = whole_process(&mut harness("2000"), 5)?;
    let (fmpy_s, fmpy_mib) = whole_process(
        Command::new(python).args([
            "-c",
            "import sys, fmpy; fmpy.simulate_fmu(sys.argv[1], stop_time=2000, \
             output_interval=0.002, output=['seat_acceleration'])",
            fmu,
        ]),
        2,
    )?;
    Some(LongRun {
        harness_s,
        harness_mib,
        short_harness_mib,
        fmpy_s,
        fmpy_mib,
    })
}

/// Wall time of a whole `harness` process, fastest of `repetitions`.
fn harness_run(arguments: &[&str], repetitions: usize) -> Duration {
    fastest(repetitions, || {
        let status = Command::new(env!("CARGO_BIN_EXE_harness"))
            .args(arguments)
            .stdout(std::process::Stdio::null())
            .status()
            .expect("running the harness");
        assert!(status.success(), "{arguments:?}");
    })
}

fn isolation_cost(fmu_path: &Path) {
    let fmu = fmu_path.to_str().unwrap();
    println!("Isolation (--isolate: the FMU in a child process), whole processes, fastest of 5:");
    let mut per_run = Vec::new();
    for stop in ["10", "100"] {
        let direct = harness_run(&["simulate", fmu, "--stop", stop], 5);
        let isolated = harness_run(&["simulate", fmu, "--stop", stop, "--isolate"], 5);
        let steps: f64 = stop.parse::<f64>().unwrap() / 0.002;
        let extra = isolated.as_secs_f64() - direct.as_secs_f64();
        per_run.push((steps, extra));
        println!(
            "  simulate --stop {stop} ({steps} steps): {:.1} ms, isolated {:.1} ms ({:.2}x)",
            direct.as_secs_f64() * 1e3,
            isolated.as_secs_f64() * 1e3,
            isolated.as_secs_f64() / direct.as_secs_f64()
        );
    }
    // The extra time grows by (extra_100 - extra_10) over 45 000 more steps.
    let per_step = (per_run[1].1 - per_run[0].1) / (per_run[1].0 - per_run[0].0);
    println!(
        "  extra per step {:.0} ns (the run is the same code in the child), extra per run {:.1} ms",
        per_step * 1e9,
        (per_run[0].1 - per_step * per_run[0].0) * 1e3
    );
    let optimize = [
        "optimize",
        fmu,
        "--population",
        "20",
        "--generations",
        "10",
        "--no-check",
        "--threads",
        "2",
    ];
    let direct = harness_run(&optimize, 3);
    let mut isolated_arguments = optimize.to_vec();
    isolated_arguments.push("--isolate");
    let isolated = harness_run(&isolated_arguments, 3);
    let mut counted = optimize.to_vec();
    counted.push("--json");
    let report = Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(&counted)
        .output()
        .expect("running the harness");
    let designs = serde_json::from_slice::<serde_json::Value>(&report.stdout).unwrap()["result"]
        ["evaluations"]
        .as_f64()
        .unwrap();
    println!(
        "  optimize, {designs} designs on 2 threads: {:.2} s, isolated {:.2} s ({:.2}x; {:.2} ms more per design and thread)",
        direct.as_secs_f64(),
        isolated.as_secs_f64(),
        isolated.as_secs_f64() / direct.as_secs_f64(),
        (isolated.as_secs_f64() - direct.as_secs_f64()) / designs * 2.0 * 1e3
    );
}
