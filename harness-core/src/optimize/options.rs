//! Settings of the genetic algorithm.

use serde::Serialize;

use super::error::ConfigError;

/// The largest population accepted: far above what a GA needs (tens to hundreds), low
/// enough that the population and its evaluations fit in memory.
pub const MAX_POPULATION: usize = 100_000;

/// Stop when the best individual has not improved by more than `tolerance` for
/// `generations` consecutive generations.
///
/// Improvement is measured against the best at the last *counted* improvement, so slow
/// progress in steps below the tolerance still counts once it adds up. For infeasible bests
/// the constraint violation is compared instead of the objective; becoming feasible always
/// counts as an improvement.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StallCriterion {
    /// Generations without improvement before stopping (at least 1).
    pub generations: usize,
    /// Smallest decrease of the objective (or violation) that counts (finite, ≥ 0).
    pub tolerance: f64,
}

/// Options of [`GeneticAlgorithm`](super::GeneticAlgorithm). Start from
/// `GaOptions::default()` and change what you need.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GaOptions {
    /// Individuals per generation (≥ 2). Default 50.
    pub population_size: usize,
    /// Generations after the initial population (0 evaluates the initial population only).
    /// Default 100.
    pub generations: usize,
    /// Seed of the random number generator. Default 0.
    pub seed: u64,
    /// Best individuals carried unchanged into the next generation (< population size).
    /// Default 2.
    pub elites: usize,
    /// Individuals drawn (with replacement) per tournament; the best wins. Default 2.
    pub tournament_size: usize,
    /// Probability that a pair of parents is recombined by SBX, in [0, 1]. Default 0.9.
    pub crossover_probability: f64,
    /// SBX distribution index η_c (≥ 0; larger keeps children nearer their parents).
    /// Default 15.
    pub crossover_eta: f64,
    /// Probability that a variable of a child is mutated, in [0, 1]; `None` means
    /// 1 / (number of variables). Default `None`.
    pub mutation_probability: Option<f64>,
    /// Polynomial-mutation distribution index η_m (≥ 0). Default 20.
    pub mutation_eta: f64,
    /// Optional early stop when progress stalls. Default `None`.
    pub stall: Option<StallCriterion>,
}

impl Default for GaOptions {
    fn default() -> Self {
        Self {
            population_size: 50,
            generations: 100,
            seed: 0,
            elites: 2,
            tournament_size: 2,
            crossover_probability: 0.9,
            crossover_eta: 15.0,
            mutation_probability: None,
            mutation_eta: 20.0,
            stall: None,
        }
    }
}

impl GaOptions {
    /// Checks every option; the first problem found is reported.
    pub fn validate(&self) -> Result<(), ConfigError> {
        if self.population_size < 2 {
            return Err(ConfigError::PopulationTooSmall(self.population_size));
        }
        if self.population_size > MAX_POPULATION {
            return Err(ConfigError::PopulationTooLarge(self.population_size));
        }
        if self.elites >= self.population_size {
            return Err(ConfigError::TooManyElites {
                elites: self.elites,
                population: self.population_size,
            });
        }
        if self.tournament_size == 0 {
            return Err(ConfigError::ZeroTournamentSize);
        }
        check_probability("crossover probability", self.crossover_probability)?;
        if let Some(probability) = self.mutation_probability {
            check_probability("mutation probability", probability)?;
        }
        check_distribution_index("crossover distribution index eta_c", self.crossover_eta)?;
        check_distribution_index("mutation distribution index eta_m", self.mutation_eta)?;
        if let Some(stall) = self.stall {
            if stall.generations == 0 {
                return Err(ConfigError::ZeroStallGenerations);
            }
            if !(stall.tolerance.is_finite() && stall.tolerance >= 0.0) {
                return Err(ConfigError::InvalidStallTolerance(stall.tolerance));
            }
        }
        Ok(())
    }
}

fn check_probability(name: &'static str, value: f64) -> Result<(), ConfigError> {
    if (0.0..=1.0).contains(&value) {
        Ok(())
    } else {
        Err(ConfigError::ProbabilityOutOfRange { name, value })
    }
}

fn check_distribution_index(name: &'static str, value: f64) -> Result<(), ConfigError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(ConfigError::InvalidDistributionIndex { name, value })
    }
}
