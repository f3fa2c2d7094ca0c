//! Throughput of the harness, measured in one run against baselines of the same run:
//!
//! 1. one 10 s simulation (5000 steps of 0.002 s, recording the seat acceleration):
//!    the model in-process, the harness's master through the packed FMU, and
//!    `fmpy.simulate_fmu` on the same FMU;
//! 2. a paper-sized GA (population 50, 100 generations) on 1 and 2 threads, and the same
//!    number of evaluations driven through fmpy (estimated from its per-simulation time).
//!
//! Run: `cargo xtask pack && cargo bench -p harness --bench throughput` (fmpy from `.venv`).

use std::hint::black_box;
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

use harness_core::fmu::{open, Experiment, Session};
use harness_core::objective::{DesignEvaluator, ObjectiveKind, ObjectiveSpec};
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
        trace.push(simulation.outputs().seat_acceleration);
        for n in 1..=5000u64 {
            simulation.advance_to(n as f64 * 0.002).unwrap();
            trace.push(simulation.outputs().seat_acceleration);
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

    println!("One 10 s simulation (5000 steps), fastest of several:");
    println!(
        "  model in-process        {:9.3} ms",
        in_process.as_secs_f64() * 1e3
    );
    println!(
        "  harness master (FMU)    {:9.3} ms   {:.2}x the in-process loop (target at most 1.3)",
        master.as_secs_f64() * 1e3,
        master.as_secs_f64() / in_process.as_secs_f64()
    );
    match fmpy_seconds {
        Some(seconds) => println!(
            "  fmpy.simulate_fmu       {:9.3} ms   harness is {:.0}x faster (target at least 100)",
            seconds * 1e3,
            seconds / master.as_secs_f64()
        ),
        None => println!(
            "  fmpy.simulate_fmu       not measured ({} not found or failed)",
            python.display()
        ),
    }

    let variables: Vec<_> = ["m2=40:80", "k2=2000:20000", "c2=500:20000", "V=0.5:2.5"]
        .iter()
        .map(|text| parse_variable(text).unwrap())
        .collect();
    let spec = ObjectiveSpec {
        output: "seat_acceleration".into(),
        kind: ObjectiveKind::Raw,
        experiment,
        fixed: Vec::new(),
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
    println!("Paper-sized GA (population 50, 100 generations):");
    for (threads, elapsed, result) in &results {
        println!(
            "  {threads} thread(s): {:6.2} s, {} evaluations, {:6.0} evaluations/s (target: at most 2 s on 2 cores)",
            elapsed.as_secs_f64(),
            result.evaluations,
            result.evaluations as f64 / elapsed.as_secs_f64()
        );
    }
    assert_eq!(
        results[0].2.best_values, results[1].2.best_values,
        "thread count changed the result"
    );
    let speedup = results[0].1.as_secs_f64() / results[1].1.as_secs_f64();
    println!("  speed-up on 2 threads: {speedup:.2}x (target at least 1.8)");
    if let Some(seconds) = fmpy_seconds {
        let evaluations = results[1].2.evaluations as f64;
        println!(
            "  the same {} evaluations through fmpy: about {:.0} s; the harness on 2 threads is {:.0}x faster (target at least 100)",
            evaluations,
            evaluations * seconds,
            evaluations * seconds / results[1].1.as_secs_f64()
        );
    }
}
