//! What the caller supplies: the [`Evaluator`] of a batch of individuals and the
//! [`Evaluation`] of each.

use serde::Serialize;

/// The value of one individual: the objective to minimise and the total constraint
/// violation (0 when feasible).
///
/// A NaN objective or violation is treated as +∞ (the worst possible); a negative violation
/// is an error of the run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Evaluation {
    /// Objective value; smaller is better.
    pub objective: f64,
    /// Total constraint violation, ≥ 0; 0 means feasible.
    pub violation: f64,
}

impl Evaluation {
    /// An evaluation with the given objective and constraint violation.
    pub fn new(objective: f64, violation: f64) -> Self {
        Self {
            objective,
            violation,
        }
    }

    /// A feasible evaluation (violation 0).
    pub fn feasible(objective: f64) -> Self {
        Self::new(objective, 0.0)
    }

    /// Whether the constraint violation is 0.
    pub fn is_feasible(&self) -> bool {
        self.violation == 0.0
    }
}

impl From<f64> for Evaluation {
    /// An unconstrained objective value.
    fn from(objective: f64) -> Self {
        Self::feasible(objective)
    }
}

/// Evaluates a batch of individuals; implemented by the caller.
///
/// The algorithm hands over each generation's new individuals at once, each a vector of
/// variable values in the order the variables were declared, and expects one
/// [`Evaluation`] per individual in the same order. How the batch is computed (serially, or
/// in parallel with one simulator per worker thread) is up to the implementation; as long as
/// each result depends only on its individual, the run is bit-identical however it is
/// parallelised. The objective is assumed deterministic: elites are not re-evaluated.
///
/// See [`SerialEvaluator`](super::SerialEvaluator) and
/// [`with_threaded_evaluator`](super::with_threaded_evaluator) for ready implementations.
pub trait Evaluator {
    /// Why an evaluation failed; ends the run.
    type Error;

    /// One evaluation per individual of `population`, in order.
    fn evaluate(&mut self, population: &[Vec<f64>]) -> Result<Vec<Evaluation>, Self::Error>;
}

impl<T: Evaluator + ?Sized> Evaluator for &mut T {
    type Error = T::Error;

    fn evaluate(&mut self, population: &[Vec<f64>]) -> Result<Vec<Evaluation>, Self::Error> {
        (**self).evaluate(population)
    }
}
