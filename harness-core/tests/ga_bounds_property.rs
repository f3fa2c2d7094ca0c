//! Property: every individual the algorithm ever asks to evaluate lies within the bounds,
//! for random bounds, seeds and operator settings.

use harness_core::optimize::{Evaluation, Evaluator, GaOptions, GeneticAlgorithm, Variable};
use proptest::prelude::*;
use std::convert::Infallible;

/// Records every individual handed over and scores it by a bumpy function, so that
/// selection pushes some individuals towards the bounds.
struct Recorder {
    seen: Vec<Vec<f64>>,
}

impl Evaluator for Recorder {
    type Error = Infallible;

    fn evaluate(&mut self, population: &[Vec<f64>]) -> Result<Vec<Evaluation>, Infallible> {
        self.seen.extend_from_slice(population);
        Ok(population
            .iter()
            .map(|x| Evaluation::feasible(x.iter().map(|v| (3.0 * v).sin() - v).sum()))
            .collect())
    }
}

fn bounds() -> impl Strategy<Value = (f64, f64)> {
    (
        -1e3f64..1e3,
        prop_oneof![1e-9f64..1e-6, 1e-3f64..10.0, 10.0f64..1e4],
    )
        .prop_map(|(lower, width)| (lower, lower + width))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn every_evaluated_individual_is_within_bounds(
        ranges in prop::collection::vec(bounds(), 1..5),
        seed in any::<u64>(),
        crossover_eta in 0.0f64..30.0,
        mutation_eta in 0.0f64..50.0,
        mutation_probability in 0.0f64..=1.0,
        population_size in 2usize..20,
    ) {
        let variables: Vec<Variable> = ranges
            .iter()
            .enumerate()
            .map(|(i, &(lower, upper))| Variable::new(format!("v{i}"), lower, upper).unwrap())
            .collect();
        let options = GaOptions {
            population_size,
            generations: 15,
            seed,
            elites: 1,
            crossover_probability: 1.0,
            crossover_eta,
            mutation_eta,
            mutation_probability: Some(mutation_probability),
            ..GaOptions::default()
        };
        let ga = GeneticAlgorithm::new(variables.clone(), options).unwrap();
        let mut recorder = Recorder { seen: Vec::new() };
        let result = ga.run(&mut recorder).unwrap();
        prop_assert_eq!(recorder.seen.len(), result.evaluations);
        for individual in &recorder.seen {
            prop_assert_eq!(individual.len(), variables.len());
            for (value, variable) in individual.iter().zip(&variables) {
                prop_assert!(
                    variable.contains(*value),
                    "{} = {} outside [{}, {}]", variable.name(), value, variable.lower(), variable.upper()
                );
            }
        }
    }
}
