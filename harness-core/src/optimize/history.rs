//! What a run reports: one record per generation and the final result.

use serde::Serialize;
use std::collections::BTreeMap;

use super::options::GaOptions;
use super::variable::Variable;

/// Summary of one generation's population.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GenerationRecord {
    /// Generation number; 0 is the random initial population.
    pub generation: usize,
    /// Objective of the population's best individual (by the feasibility rules).
    pub best_objective: f64,
    /// Constraint violation of the population's best individual.
    pub best_violation: f64,
    /// Mean of the finite objectives of the population (feasible or not; +∞ when none is
    /// finite, as when every design failed to simulate).
    pub mean_objective: f64,
    /// Largest objective in the population (feasible or not; NaN counted as +∞).
    pub worst_objective: f64,
    /// Number of feasible individuals.
    pub feasible: usize,
    /// Variable values of the population's best individual, in declared order.
    pub best_values: Vec<f64>,
    /// Objective evaluations so far, this generation included.
    pub evaluations: usize,
}

/// Why the run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// The configured number of generations was run.
    GenerationLimit,
    /// The best did not improve enough for the configured number of generations.
    Stalled,
}

/// The outcome of a run. The best is the best individual ever evaluated.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OptimizationResult {
    /// The search space, in declared order.
    pub variables: Vec<Variable>,
    /// The options of the run (including the seed).
    pub options: GaOptions,
    /// Variable values of the best individual, in declared order.
    pub best_values: Vec<f64>,
    /// Variable values of the best individual, by name.
    pub best_by_name: BTreeMap<String, f64>,
    /// Objective of the best individual.
    pub best_objective: f64,
    /// Constraint violation of the best individual (0 if feasible).
    pub best_violation: f64,
    /// Whether the best individual is feasible.
    pub feasible: bool,
    /// Generations run after the initial population.
    pub generations: usize,
    /// Objective evaluations in total.
    pub evaluations: usize,
    /// Why the run ended.
    pub stop_reason: StopReason,
    /// One record per generation, starting with the initial population.
    pub history: Vec<GenerationRecord>,
}
