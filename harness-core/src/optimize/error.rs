//! Error types of the optimiser.

use thiserror::Error;

/// An invalid search space or invalid options; reported before any evaluation.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ConfigError {
    /// The search space has no variables.
    #[error("no optimisation variables given")]
    NoVariables,

    /// A variable has an empty name.
    #[error("variable name is empty")]
    EmptyName,

    /// Two variables share a name.
    #[error("variable `{0}` is given more than once")]
    DuplicateName(String),

    /// A bound, or the width of the range, is not finite.
    #[error("variable `{name}`: bounds {lower}:{upper} and their difference must be finite")]
    NonFiniteBound {
        /// Variable name.
        name: String,
        /// Lower bound given.
        lower: f64,
        /// Upper bound given.
        upper: f64,
    },

    /// The lower bound is not below the upper bound.
    #[error("variable `{name}`: lower bound {lower} must be below upper bound {upper}")]
    EmptyRange {
        /// Variable name.
        name: String,
        /// Lower bound given.
        lower: f64,
        /// Upper bound given.
        upper: f64,
    },

    /// A command-line variable specification that is not `NAME=LO:HI`.
    #[error("cannot read variable `{text}` (expected NAME=LO:HI, e.g. m2=40:80): {problem}")]
    Malformed {
        /// The text as given.
        text: String,
        /// What is wrong with it.
        problem: String,
    },

    /// The population is smaller than 2.
    #[error("population size must be at least 2, got {0}")]
    PopulationTooSmall(usize),

    /// The population is larger than [`super::options::MAX_POPULATION`].
    #[error("population size must be at most {max}, got {0}", max = super::options::MAX_POPULATION)]
    PopulationTooLarge(usize),

    /// The elites would fill the whole population.
    #[error("the number of elites ({elites}) must be below the population size ({population})")]
    TooManyElites {
        /// Elites asked for.
        elites: usize,
        /// Population size.
        population: usize,
    },

    /// A probability outside [0, 1].
    #[error("{name} must lie in [0, 1], got {value}")]
    ProbabilityOutOfRange {
        /// Which option.
        name: &'static str,
        /// Value given.
        value: f64,
    },

    /// A distribution index that is negative or not finite.
    #[error("{name} must be finite and non-negative, got {value}")]
    InvalidDistributionIndex {
        /// Which option.
        name: &'static str,
        /// Value given.
        value: f64,
    },

    /// A tournament of size 0.
    #[error("tournament size must be at least 1")]
    ZeroTournamentSize,

    /// A stall criterion over zero generations.
    #[error("the stall criterion needs at least 1 generation")]
    ZeroStallGenerations,

    /// A stall tolerance that is negative or not finite.
    #[error("stall tolerance must be finite and non-negative, got {0}")]
    InvalidStallTolerance(f64),
}

/// Why a run stopped early with an error.
///
/// `E` is the evaluator's error type. `RunError<E>` implements [`std::error::Error`] when `E`
/// is `Debug + Display` (so `anyhow::Error` works); the evaluator's error is shown in the
/// message rather than as a source.
#[derive(Debug, Error)]
pub enum RunError<E> {
    /// The evaluator failed.
    #[error("objective evaluation failed: {0}")]
    Evaluation(E),

    /// The evaluator returned a different number of results than individuals.
    #[error("the evaluator returned {got} results for {expected} individuals")]
    WrongBatchSize {
        /// Individuals in the batch.
        expected: usize,
        /// Results returned.
        got: usize,
    },

    /// A constraint violation that is negative.
    #[error(
        "individual {individual} of generation {generation} has a negative constraint violation {value}"
    )]
    NegativeViolation {
        /// Generation (0 = initial population).
        generation: usize,
        /// Index in the evaluated batch.
        individual: usize,
        /// Value returned.
        value: f64,
    },
}
