//! The genetic algorithm finds known optima: a shifted sphere in 4-D and the global
//! minimum of Rastrigin's function in 2-D, for several seeds.

use harness_core::optimize::{
    Evaluation, GaOptions, GeneticAlgorithm, OptimizationResult, SerialEvaluator, Variable,
};
use std::convert::Infallible;
use std::f64::consts::PI;

fn run(
    variables: Vec<Variable>,
    options: GaOptions,
    objective: fn(&[f64]) -> f64,
) -> OptimizationResult {
    let ga = GeneticAlgorithm::new(variables, options).unwrap();
    let mut evaluator =
        SerialEvaluator::new(|x: &[f64]| Ok::<_, Infallible>(Evaluation::feasible(objective(x))));
    ga.run(&mut evaluator).unwrap()
}

/// Evaluations until the best objective first fell below `level`.
fn evaluations_to_reach(result: &OptimizationResult, level: f64) -> Option<usize> {
    result
        .history
        .iter()
        .find(|record| record.best_objective < level)
        .map(|record| record.evaluations)
}

const SHIFT: [f64; 4] = [1.2, -0.7, 2.5, -3.1];

fn shifted_sphere(x: &[f64]) -> f64 {
    x.iter().zip(SHIFT).map(|(v, s)| (v - s) * (v - s)).sum()
}

fn rastrigin(x: &[f64]) -> f64 {
    10.0 * x.len() as f64
        + x.iter()
            .map(|v| v * v - 10.0 * (2.0 * PI * v).cos())
            .sum::<f64>()
}

#[test]
fn shifted_sphere_in_four_dimensions() {
    let variables: Vec<Variable> = (0..4)
        .map(|i| Variable::new(format!("x{i}"), -5.0, 5.0).unwrap())
        .collect();
    for seed in [1, 2, 3] {
        let options = GaOptions {
            // 500 generations reach 1e-3 for all of seeds 0..200 (300 for 87 % of them).
            population_size: 40,
            generations: 500,
            seed,
            ..GaOptions::default()
        };
        let result = run(variables.clone(), options, shifted_sphere);
        for (value, target) in result.best_values.iter().zip(SHIFT) {
            assert!(
                (value - target).abs() < 1e-3,
                "seed {seed}: {:?}",
                result.best_values
            );
        }
        let within_tolerance = result
            .history
            .iter()
            .find(|r| {
                r.best_values
                    .iter()
                    .zip(SHIFT)
                    .all(|(v, s)| (v - s).abs() < 1e-3)
            })
            .map(|r| r.evaluations);
        eprintln!(
            "sphere seed {seed}: best {:.3e} after {} evaluations; within 1e-3 after {:?}, below 1e-6 after {:?}",
            result.best_objective,
            result.evaluations,
            within_tolerance,
            evaluations_to_reach(&result, 1e-6)
        );
    }
}

#[test]
fn rastrigin_in_two_dimensions_reaches_the_global_minimum() {
    let variables = vec![
        Variable::new("x", -5.12, 5.12).unwrap(),
        Variable::new("y", -5.12, 5.12).unwrap(),
    ];
    for seed in 1..=5 {
        let options = GaOptions {
            // Reaches 1e-2 for all of seeds 0..200, after 1916 evaluations (median).
            population_size: 60,
            generations: 200,
            seed,
            ..GaOptions::default()
        };
        let result = run(variables.clone(), options, rastrigin);
        assert!(result.best_objective < 1e-2, "seed {seed}: {result:?}");
        assert!(result.best_values.iter().all(|v| v.abs() < 1e-2));
        eprintln!(
            "rastrigin seed {seed}: best {:.3e} after {} evaluations; below 1e-2 after {:?}",
            result.best_objective,
            result.evaluations,
            evaluations_to_reach(&result, 1e-2)
        );
    }
}
