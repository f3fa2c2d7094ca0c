//! A run is a pure function of the search space, the options and the objective: the same
//! for 1 or N evaluation threads and for the same seed, different for another seed.

use harness_core::optimize::{
    with_threaded_evaluator, Evaluation, GaOptions, GeneticAlgorithm, OptimizationResult,
    SerialEvaluator, Variable,
};
use std::convert::Infallible;

/// A constrained test function with some floating-point work in it: Rosenbrock in 3-D,
/// subject to x0 + x1 + x2 <= 2.
fn constrained_rosenbrock(x: &[f64]) -> Evaluation {
    let objective = x
        .windows(2)
        .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
        .sum();
    let violation = (x.iter().sum::<f64>() - 2.0).max(0.0);
    Evaluation::new(objective, violation)
}

fn algorithm(seed: u64) -> GeneticAlgorithm {
    let variables = ["a", "b", "c"]
        .iter()
        .map(|name| Variable::new(*name, -2.0, 2.0).unwrap())
        .collect();
    let options = GaOptions {
        population_size: 37, // odd, and not a multiple of the thread count
        generations: 40,
        seed,
        ..GaOptions::default()
    };
    GeneticAlgorithm::new(variables, options).unwrap()
}

fn run_threaded(seed: u64, threads: usize) -> OptimizationResult {
    let ga = algorithm(seed);
    with_threaded_evaluator(
        threads,
        |_worker| Ok::<_, Infallible>(()),
        |_state, x| Ok(constrained_rosenbrock(x)),
        |evaluator| ga.run(evaluator),
    )
    .unwrap()
    .unwrap()
}

fn run_serial(seed: u64) -> OptimizationResult {
    let mut evaluator =
        SerialEvaluator::new(|x: &[f64]| Ok::<_, Infallible>(constrained_rosenbrock(x)));
    algorithm(seed).run(&mut evaluator).unwrap()
}

/// Every number of the result, history included, as exact bits.
fn fingerprint(result: &OptimizationResult) -> Vec<u64> {
    let mut bits: Vec<u64> = result.best_values.iter().map(|v| v.to_bits()).collect();
    bits.push(result.best_objective.to_bits());
    bits.push(result.best_violation.to_bits());
    bits.push(result.evaluations as u64);
    for record in &result.history {
        bits.extend(record.best_values.iter().map(|v| v.to_bits()));
        bits.push(record.best_objective.to_bits());
        bits.push(record.mean_objective.to_bits());
        bits.push(record.worst_objective.to_bits());
    }
    bits
}

#[test]
fn one_and_four_threads_give_bit_identical_results() {
    let single = run_threaded(11, 1);
    let four = run_threaded(11, 4);
    let serial = run_serial(11);
    assert_eq!(fingerprint(&single), fingerprint(&four));
    assert_eq!(fingerprint(&single), fingerprint(&serial));
    assert_eq!(single, four);
    assert_eq!(
        serde_json::to_string(&single).unwrap(),
        serde_json::to_string(&four).unwrap()
    );
    // Odd thread counts and more threads than individuals as well.
    assert_eq!(fingerprint(&single), fingerprint(&run_threaded(11, 3)));
    assert_eq!(fingerprint(&single), fingerprint(&run_threaded(11, 64)));
}

#[test]
fn same_seed_same_result_other_seed_other_result() {
    assert_eq!(fingerprint(&run_serial(5)), fingerprint(&run_serial(5)));
    assert_ne!(fingerprint(&run_serial(5)), fingerprint(&run_serial(6)));
}

#[test]
fn result_reports_best_by_name_and_history() {
    let result = run_serial(3);
    assert!(result.feasible);
    assert_eq!(result.best_violation, 0.0);
    assert_eq!(result.generations, 40);
    assert_eq!(result.history.len(), 41);
    assert_eq!(result.evaluations, 37 + 40 * (37 - 2));
    assert_eq!(
        result.history.last().unwrap().evaluations,
        result.evaluations
    );
    assert_eq!(result.best_by_name.len(), 3);
    assert_eq!(result.best_by_name["b"], result.best_values[1]);
    // With elitism the best never gets worse.
    for pair in result.history.windows(2) {
        assert!(pair[1].best_objective <= pair[0].best_objective || pair[0].best_violation > 0.0);
        assert!(pair[1].best_objective <= pair[1].mean_objective);
        assert!(pair[1].mean_objective <= pair[1].worst_objective);
    }
    let json: serde_json::Value = serde_json::to_value(&result).unwrap();
    assert_eq!(json["stop_reason"], "generation_limit");
    assert!(json["best_by_name"]["a"].is_number());
    assert_eq!(json["history"][0]["generation"], 0);
}
