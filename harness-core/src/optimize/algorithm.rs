//! The generational loop of the genetic algorithm.

use std::collections::{BTreeMap, HashSet};

use super::error::{ConfigError, RunError};
use super::evaluation::{Evaluation, Evaluator};
use super::history::{GenerationRecord, OptimizationResult, StopReason};
use super::mutation::polynomial_mutation;
use super::options::{GaOptions, StallCriterion};
use super::random::GaRng;
use super::ranking::{compare, improves_by_more_than, ranked_indices, sanitized};
use super::sbx::sbx_crossover;
use super::selection::tournament;
use super::variable::Variable;

/// A real-coded genetic algorithm minimising an objective over bounded variables.
///
/// Each run:
///
/// 1. draws the initial population uniformly within the bounds and evaluates it;
/// 2. per generation, carries the `elites` best individuals over unchanged and fills the
///    rest of the population with children: two parents chosen by tournaments, recombined
///    by bounded SBX with the crossover probability (otherwise copied), then each child
///    mutated by bounded polynomial mutation; only the children are evaluated;
/// 3. stops after the configured generations or when the [stall criterion](StallCriterion)
///    is met.
///
/// Individuals are ranked by Deb's feasibility rules (a feasible individual beats an
/// infeasible one, feasible ones compare by objective, infeasible ones by violation).
///
/// All random numbers come from one ChaCha8 generator seeded with `options.seed` and are
/// drawn on the calling thread in a fixed order, so a run is a pure function of the search
/// space, the options and the objective, however the [`Evaluator`] parallelises a batch.
#[derive(Debug, Clone)]
pub struct GeneticAlgorithm {
    variables: Vec<Variable>,
    options: GaOptions,
}

impl GeneticAlgorithm {
    /// Checks the search space and options.
    ///
    /// Errors if there are no variables, a name is used twice, or an option is invalid (see
    /// [`GaOptions::validate`]).
    pub fn new(variables: Vec<Variable>, options: GaOptions) -> Result<Self, ConfigError> {
        if variables.is_empty() {
            return Err(ConfigError::NoVariables);
        }
        let mut names = HashSet::new();
        for variable in &variables {
            if !names.insert(variable.name()) {
                return Err(ConfigError::DuplicateName(variable.name().to_string()));
            }
        }
        options.validate()?;
        Ok(Self { variables, options })
    }

    /// The search space.
    pub fn variables(&self) -> &[Variable] {
        &self.variables
    }

    /// The options.
    pub fn options(&self) -> &GaOptions {
        &self.options
    }

    /// Runs the algorithm, evaluating through `evaluator`.
    pub fn run<V>(&self, evaluator: &mut V) -> Result<OptimizationResult, RunError<V::Error>>
    where
        V: Evaluator + ?Sized,
    {
        self.run_with_progress(evaluator, |_| {})
    }

    /// Runs the algorithm, calling `progress` with each generation's record (the initial
    /// population's included) as soon as it is complete.
    pub fn run_with_progress<V, P>(
        &self,
        evaluator: &mut V,
        mut progress: P,
    ) -> Result<OptimizationResult, RunError<V::Error>>
    where
        V: Evaluator + ?Sized,
        P: FnMut(&GenerationRecord),
    {
        let options = &self.options;
        let mut rng = GaRng::new(options.seed);

        let mut population: Vec<Vec<f64>> = (0..options.population_size)
            .map(|_| self.random_individual(&mut rng))
            .collect();
        let mut scores = evaluate_batch(evaluator, &population, 0)?;
        let mut evaluations = population.len();

        let mut best = Champion::of(&population, &scores);
        let mut history = vec![summarize(0, &population, &scores, evaluations)];
        progress(&history[0]);
        let mut stall = options
            .stall
            .map(|criterion| StallWatch::new(criterion, best.evaluation));

        let mut stop_reason = StopReason::GenerationLimit;
        let mut generations = 0;
        for generation in 1..=options.generations {
            let order = ranked_indices(&scores);
            let elites = &order[..options.elites];
            let children = self.breed(&population, &scores, &mut rng);
            let child_scores = evaluate_batch(evaluator, &children, generation)?;
            evaluations += children.len();

            let mut next_population: Vec<Vec<f64>> =
                elites.iter().map(|&i| population[i].clone()).collect();
            let mut next_scores: Vec<Evaluation> = elites.iter().map(|&i| scores[i]).collect();
            next_population.extend(children);
            next_scores.extend(child_scores);
            population = next_population;
            scores = next_scores;

            best.update(&population, &scores);
            let record = summarize(generation, &population, &scores, evaluations);
            progress(&record);
            history.push(record);
            generations = generation;

            if let Some(watch) = stall.as_mut() {
                if watch.stalled_after(best.evaluation) {
                    stop_reason = StopReason::Stalled;
                    break;
                }
            }
        }

        let best_by_name: BTreeMap<String, f64> = self
            .variables
            .iter()
            .zip(&best.values)
            .map(|(variable, &value)| (variable.name().to_string(), value))
            .collect();
        Ok(OptimizationResult {
            variables: self.variables.clone(),
            options: self.options.clone(),
            best_by_name,
            best_objective: best.evaluation.objective,
            best_violation: best.evaluation.violation,
            feasible: best.evaluation.is_feasible(),
            best_values: best.values,
            generations,
            evaluations,
            stop_reason,
            history,
        })
    }

    /// An individual drawn uniformly within the bounds.
    fn random_individual(&self, rng: &mut GaRng) -> Vec<f64> {
        self.variables
            .iter()
            .map(|variable| variable.clamp(variable.lower() + rng.uniform() * variable.width()))
            .collect()
    }

    /// The children filling the population after the elites, in a fixed order of draws:
    /// per pair, two tournaments, the crossover decision (and SBX), then the mutation of
    /// the first and of the second child.
    fn breed(
        &self,
        population: &[Vec<f64>],
        scores: &[Evaluation],
        rng: &mut GaRng,
    ) -> Vec<Vec<f64>> {
        let options = &self.options;
        let wanted = options.population_size - options.elites;
        let mutation_probability = options
            .mutation_probability
            .unwrap_or(1.0 / self.variables.len() as f64);
        let mut children = Vec::with_capacity(wanted + 1);
        while children.len() < wanted {
            let first = &population[tournament(scores, options.tournament_size, rng)];
            let second = &population[tournament(scores, options.tournament_size, rng)];
            let (mut child_a, mut child_b) = if rng.uniform() < options.crossover_probability {
                sbx_crossover(first, second, &self.variables, options.crossover_eta, rng)
            } else {
                (first.clone(), second.clone())
            };
            for child in [&mut child_a, &mut child_b] {
                polynomial_mutation(
                    child,
                    &self.variables,
                    mutation_probability,
                    options.mutation_eta,
                    rng,
                );
            }
            children.push(child_a);
            children.push(child_b);
        }
        children.truncate(wanted);
        children
    }
}

/// Evaluates `batch`, checks the answer and replaces NaNs by +∞.
fn evaluate_batch<V: Evaluator + ?Sized>(
    evaluator: &mut V,
    batch: &[Vec<f64>],
    generation: usize,
) -> Result<Vec<Evaluation>, RunError<V::Error>> {
    let results = evaluator.evaluate(batch).map_err(RunError::Evaluation)?;
    if results.len() != batch.len() {
        return Err(RunError::WrongBatchSize {
            expected: batch.len(),
            got: results.len(),
        });
    }
    results
        .into_iter()
        .enumerate()
        .map(|(individual, evaluation)| {
            if evaluation.violation < 0.0 {
                Err(RunError::NegativeViolation {
                    generation,
                    individual,
                    value: evaluation.violation,
                })
            } else {
                Ok(sanitized(evaluation))
            }
        })
        .collect()
}

/// The mean of the finite values (a failed design's +∞ would swamp it), +∞ if none is.
fn finite_mean(values: impl Iterator<Item = f64>) -> f64 {
    let (sum, count) = values
        .filter(|value| value.is_finite())
        .fold((0.0, 0usize), |(sum, count), value| {
            (sum + value, count + 1)
        });
    if count == 0 {
        f64::INFINITY
    } else {
        sum / count as f64
    }
}

/// The record of one generation.
fn summarize(
    generation: usize,
    population: &[Vec<f64>],
    scores: &[Evaluation],
    evaluations: usize,
) -> GenerationRecord {
    let best = ranked_indices(scores)[0];
    let objectives = scores.iter().map(|s| s.objective);
    GenerationRecord {
        generation,
        best_objective: scores[best].objective,
        best_violation: scores[best].violation,
        mean_objective: finite_mean(objectives.clone()),
        worst_objective: objectives.fold(f64::NEG_INFINITY, f64::max),
        feasible: scores.iter().filter(|s| s.is_feasible()).count(),
        best_values: population[best].clone(),
        evaluations,
    }
}

/// The best individual evaluated so far.
struct Champion {
    values: Vec<f64>,
    evaluation: Evaluation,
}

impl Champion {
    fn of(population: &[Vec<f64>], scores: &[Evaluation]) -> Self {
        let best = ranked_indices(scores)[0];
        Self {
            values: population[best].clone(),
            evaluation: scores[best],
        }
    }

    /// Replaces the champion if the population holds a strictly better individual.
    fn update(&mut self, population: &[Vec<f64>], scores: &[Evaluation]) {
        let challenger = Self::of(population, scores);
        if compare(&challenger.evaluation, &self.evaluation).is_lt() {
            *self = challenger;
        }
    }
}

/// Counts generations without a significant improvement of the champion.
struct StallWatch {
    criterion: StallCriterion,
    reference: Evaluation,
    quiet_generations: usize,
}

impl StallWatch {
    fn new(criterion: StallCriterion, initial_best: Evaluation) -> Self {
        Self {
            criterion,
            reference: initial_best,
            quiet_generations: 0,
        }
    }

    /// Registers this generation's champion; true once the criterion is met.
    fn stalled_after(&mut self, best: Evaluation) -> bool {
        if improves_by_more_than(&best, &self.reference, self.criterion.tolerance) {
            self.reference = best;
            self.quiet_generations = 0;
        } else {
            self.quiet_generations += 1;
        }
        self.quiet_generations >= self.criterion.generations
    }
}
