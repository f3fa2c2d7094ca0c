//! The stall criterion, constraint handling, and every validation and run error.

use harness_core::optimize::{
    parse_variable, ConfigError, Evaluation, Evaluator, GaOptions, GeneticAlgorithm, RunError,
    SerialEvaluator, StallCriterion, StopReason, Variable,
};
use std::convert::Infallible;

fn unit_variables(n: usize) -> Vec<Variable> {
    (0..n)
        .map(|i| Variable::new(format!("x{i}"), 0.0, 1.0).unwrap())
        .collect()
}

fn flat(_: &[f64]) -> Result<Evaluation, Infallible> {
    Ok(Evaluation::feasible(1.0))
}

#[test]
fn stall_criterion_stops_early_on_a_flat_function() {
    let options = GaOptions {
        population_size: 10,
        generations: 1000,
        elites: 1,
        stall: Some(StallCriterion {
            generations: 5,
            tolerance: 0.0,
        }),
        ..GaOptions::default()
    };
    let ga = GeneticAlgorithm::new(unit_variables(2), options).unwrap();
    let mut generations_seen = Vec::new();
    let result = ga
        .run_with_progress(&mut SerialEvaluator::new(flat), |record| {
            generations_seen.push(record.generation)
        })
        .unwrap();
    assert_eq!(result.stop_reason, StopReason::Stalled);
    assert_eq!(result.generations, 5);
    assert_eq!(result.evaluations, 10 + 5 * 9);
    assert_eq!(generations_seen, vec![0, 1, 2, 3, 4, 5]);
    assert_eq!(result.history.len(), 6);
}

#[test]
fn stall_tolerance_ignores_tiny_improvements_but_not_their_sum() {
    // The objective improves by 1e-3 per generation (the generation is encoded in the
    // number of calls), so a tolerance of 0.01 sees an improvement every 10–11 generations.
    let population = 8;
    let mut calls = 0usize;
    let creeping = |_: &[f64]| {
        calls += 1;
        Ok::<_, Infallible>(Evaluation::feasible(-1e-3 * (calls / population) as f64))
    };
    let options = GaOptions {
        population_size: population,
        elites: 0,
        generations: 100,
        stall: Some(StallCriterion {
            generations: 12,
            tolerance: 0.01,
        }),
        ..GaOptions::default()
    };
    let ga = GeneticAlgorithm::new(unit_variables(1), options).unwrap();
    let result = ga.run(&mut SerialEvaluator::new(creeping)).unwrap();
    assert_eq!(result.stop_reason, StopReason::GenerationLimit);

    let options = GaOptions {
        stall: Some(StallCriterion {
            generations: 9,
            tolerance: 0.01,
        }),
        ..ga.options().clone()
    };
    let ga = GeneticAlgorithm::new(unit_variables(1), options).unwrap();
    calls = 0;
    let creeping = |_: &[f64]| {
        calls += 1;
        Ok::<_, Infallible>(Evaluation::feasible(-1e-3 * (calls / population) as f64))
    };
    let result = ga.run(&mut SerialEvaluator::new(creeping)).unwrap();
    assert_eq!(result.stop_reason, StopReason::Stalled);
    assert_eq!(result.generations, 9);
}

#[test]
fn feasible_solutions_win_over_infeasible_ones() {
    // Minimise x + y over [0, 1]² subject to x + y >= 1.5: optimum on the line x + y = 1.5.
    let options = GaOptions {
        population_size: 30,
        generations: 80,
        seed: 4,
        ..GaOptions::default()
    };
    let ga = GeneticAlgorithm::new(unit_variables(2), options).unwrap();
    let mut evaluator = SerialEvaluator::new(|x: &[f64]| {
        let sum = x[0] + x[1];
        Ok::<_, Infallible>(Evaluation::new(sum, (1.5 - sum).max(0.0)))
    });
    let result = ga.run(&mut evaluator).unwrap();
    assert!(result.feasible);
    assert_eq!(result.best_violation, 0.0);
    assert!(
        (result.best_objective - 1.5).abs() < 1e-3,
        "{}",
        result.best_objective
    );

    // When nothing is feasible, the smallest violation wins.
    let ga = GeneticAlgorithm::new(
        unit_variables(2),
        GaOptions {
            generations: 40,
            ..GaOptions::default()
        },
    )
    .unwrap();
    let mut impossible = SerialEvaluator::new(|x: &[f64]| {
        Ok::<_, Infallible>(Evaluation::new(0.0, 3.0 - x[0] - x[1]))
    });
    let result = ga.run(&mut impossible).unwrap();
    assert!(!result.feasible);
    assert!(
        (result.best_violation - 1.0).abs() < 1e-3,
        "{}",
        result.best_violation
    );
}

#[test]
fn nan_objectives_rank_last() {
    let options = GaOptions {
        population_size: 20,
        generations: 30,
        ..GaOptions::default()
    };
    let ga = GeneticAlgorithm::new(unit_variables(1), options).unwrap();
    let mut evaluator = SerialEvaluator::new(|x: &[f64]| {
        let objective = if x[0] > 0.5 { f64::NAN } else { -x[0] };
        Ok::<_, Infallible>(Evaluation::feasible(objective))
    });
    let result = ga.run(&mut evaluator).unwrap();
    assert!(result.best_values[0] <= 0.5 && result.best_values[0] > 0.49);
}

#[test]
fn each_validation_error() {
    let ok = GaOptions::default;
    let new = |variables: Vec<Variable>, options: GaOptions| {
        GeneticAlgorithm::new(variables, options).unwrap_err()
    };

    assert_eq!(new(vec![], ok()), ConfigError::NoVariables);
    let twice = vec![
        parse_variable("m2=40:80").unwrap(),
        parse_variable("m2=1:2").unwrap(),
    ];
    assert_eq!(new(twice, ok()), ConfigError::DuplicateName("m2".into()));
    assert_eq!(
        Variable::new("x", 1.0, 1.0).unwrap_err(),
        ConfigError::EmptyRange {
            name: "x".into(),
            lower: 1.0,
            upper: 1.0
        }
    );
    assert_eq!(
        Variable::new("x", 2.0, 1.0).unwrap_err(),
        ConfigError::EmptyRange {
            name: "x".into(),
            lower: 2.0,
            upper: 1.0
        }
    );
    assert!(matches!(
        Variable::new("x", 0.0, f64::INFINITY),
        Err(ConfigError::NonFiniteBound { .. })
    ));
    assert!(matches!(
        Variable::new("x", f64::NAN, 1.0),
        Err(ConfigError::NonFiniteBound { .. })
    ));
    assert_eq!(
        Variable::new("", 0.0, 1.0).unwrap_err(),
        ConfigError::EmptyName
    );

    let v = unit_variables(2);
    assert_eq!(
        new(
            v.clone(),
            GaOptions {
                population_size: 1,
                elites: 0,
                ..ok()
            }
        ),
        ConfigError::PopulationTooSmall(1)
    );
    assert_eq!(
        new(
            v.clone(),
            GaOptions {
                population_size: 4,
                elites: 4,
                ..ok()
            }
        ),
        ConfigError::TooManyElites {
            elites: 4,
            population: 4
        }
    );
    for bad in [-0.1, 1.1, f64::NAN] {
        assert!(matches!(
            new(
                v.clone(),
                GaOptions {
                    crossover_probability: bad,
                    ..ok()
                }
            ),
            ConfigError::ProbabilityOutOfRange {
                name: "crossover probability",
                ..
            }
        ));
        assert!(matches!(
            new(
                v.clone(),
                GaOptions {
                    mutation_probability: Some(bad),
                    ..ok()
                }
            ),
            ConfigError::ProbabilityOutOfRange {
                name: "mutation probability",
                ..
            }
        ));
    }
    for bad in [-1.0, f64::INFINITY, f64::NAN] {
        assert!(matches!(
            new(
                v.clone(),
                GaOptions {
                    crossover_eta: bad,
                    ..ok()
                }
            ),
            ConfigError::InvalidDistributionIndex { .. }
        ));
        assert!(matches!(
            new(
                v.clone(),
                GaOptions {
                    mutation_eta: bad,
                    ..ok()
                }
            ),
            ConfigError::InvalidDistributionIndex { .. }
        ));
    }
    assert_eq!(
        new(
            v.clone(),
            GaOptions {
                tournament_size: 0,
                ..ok()
            }
        ),
        ConfigError::ZeroTournamentSize
    );
    assert_eq!(
        new(
            v.clone(),
            GaOptions {
                stall: Some(StallCriterion {
                    generations: 0,
                    tolerance: 0.0
                }),
                ..ok()
            }
        ),
        ConfigError::ZeroStallGenerations
    );
    assert!(matches!(
        new(
            v.clone(),
            GaOptions {
                stall: Some(StallCriterion {
                    generations: 3,
                    tolerance: -1.0
                }),
                ..ok()
            }
        ),
        ConfigError::InvalidStallTolerance(_)
    ));
    // Boundary values that are valid.
    let edge = GaOptions {
        population_size: 2,
        elites: 1,
        crossover_probability: 0.0,
        mutation_probability: Some(1.0),
        crossover_eta: 0.0,
        ..ok()
    };
    assert!(GeneticAlgorithm::new(v, edge).is_ok());
}

#[test]
fn parse_errors_name_the_bad_text() {
    for text in [
        "m2", "m2=40", "=40:80", "m2=a:80", "m2=40:b", "m2=80:40", "m2=nan:1",
    ] {
        let error = parse_variable(text).unwrap_err();
        assert!(
            matches!(&error, ConfigError::Malformed { text: t, .. } if t == text),
            "{error:?}"
        );
        assert!(error.to_string().contains(&format!("`{text}`")), "{error}");
    }
    let v: Variable = "k_seat=1e3:5e4".parse().unwrap();
    assert_eq!((v.lower(), v.upper()), (1e3, 5e4));
}

#[test]
fn run_errors_from_the_evaluator() {
    let ga = GeneticAlgorithm::new(
        unit_variables(1),
        GaOptions {
            population_size: 4,
            elites: 1,
            ..GaOptions::default()
        },
    )
    .unwrap();

    let mut failing = SerialEvaluator::new(|_: &[f64]| Err::<Evaluation, _>("simulation diverged"));
    let error = ga.run(&mut failing).unwrap_err();
    assert!(matches!(error, RunError::Evaluation("simulation diverged")));
    assert_eq!(
        error.to_string(),
        "objective evaluation failed: simulation diverged"
    );

    struct Short;
    impl Evaluator for Short {
        type Error = Infallible;
        fn evaluate(&mut self, population: &[Vec<f64>]) -> Result<Vec<Evaluation>, Infallible> {
            Ok(vec![Evaluation::feasible(0.0); population.len() - 1])
        }
    }
    assert!(matches!(
        ga.run(&mut Short),
        Err(RunError::WrongBatchSize {
            expected: 4,
            got: 3
        })
    ));

    let mut negative =
        SerialEvaluator::new(|_: &[f64]| Ok::<_, Infallible>(Evaluation::new(0.0, -1.0)));
    assert!(matches!(
        ga.run(&mut negative),
        Err(RunError::NegativeViolation {
            generation: 0,
            individual: 0,
            value: -1.0
        })
    ));
}
