//! Seat optimisation by a real-coded genetic algorithm, written here rather than taken from
//! a crate so that it owns no threads and draws its random numbers from one seeded stream
//! on the calling thread, which leaves parallel evaluation (one simulator instance per
//! worker thread) to the caller without affecting the result.
//!
//! * [`Variable`]: a named variable with bounds; [`parse_variable`] reads `NAME=LO:HI`.
//! * [`GaOptions`]: population, generations, seed, elitism, tournament size, SBX and
//!   polynomial-mutation parameters, optional [`StallCriterion`].
//! * [`GeneticAlgorithm`]: validates both and [runs](GeneticAlgorithm::run) against an
//!   [`Evaluator`], returning an [`OptimizationResult`] with a per-generation history.
//! * [`SerialEvaluator`] and [`with_threaded_evaluator`]: ready evaluators.
//!
//! On the harness's simulations:
//! * [`objective`]: an output of a simulation (an FMU or a system) as the objective, with
//!   peak constraints, evaluated in this process or in child processes;
//! * [`design`]: a design optimisation from start to end (the GA, then the [`compass`]
//!   search that checks its answer) and the files that record it.
//!
//! The objective is minimised; constraints enter as a violation ≥ 0 per individual and are
//! handled by Deb's feasibility rules.
//!
//! ```
//! use harness_core::optimize::{parse_variable, Evaluation, GaOptions, GeneticAlgorithm, SerialEvaluator};
//!
//! let variables = vec![parse_variable("x=-5:5")?, parse_variable("y=-5:5")?];
//! let options = GaOptions { population_size: 30, generations: 60, seed: 7, ..GaOptions::default() };
//! let ga = GeneticAlgorithm::new(variables, options)?;
//! // Minimise (x − 1)² + (y + 2)² subject to x + y >= 0.
//! let mut evaluator = SerialEvaluator::new(|v: &[f64]| {
//!     let objective = (v[0] - 1.0).powi(2) + (v[1] + 2.0).powi(2);
//!     let violation = (-(v[0] + v[1])).max(0.0);
//!     Ok::<_, std::convert::Infallible>(Evaluation::new(objective, violation))
//! });
//! let result = ga.run(&mut evaluator)?;
//! assert!(result.feasible);
//! // The constrained optimum lies on x + y = 0, at (1.5, −1.5).
//! assert!((result.best_by_name["x"] - 1.5).abs() < 0.05);
//! assert!((result.best_by_name["y"] + 1.5).abs() < 0.05);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod algorithm;
pub mod compass;
pub mod design;
mod error;
mod evaluation;
mod history;
mod mutation;
pub mod objective;
mod options;
pub(crate) mod random;
mod ranking;
mod sbx;
mod selection;
mod serial;
mod threaded;
mod variable;

pub use algorithm::GeneticAlgorithm;
pub use error::{ConfigError, RunError};
pub use evaluation::{Evaluation, Evaluator};
pub use history::{GenerationRecord, OptimizationResult, StopReason};
pub use options::{GaOptions, StallCriterion};
pub use serial::SerialEvaluator;
pub use threaded::{with_threaded_evaluator, ThreadedError, ThreadedEvaluator};
pub use variable::{parse_variable, Variable};
