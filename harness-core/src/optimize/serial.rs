//! An [`Evaluator`] that calls a function on each individual in turn.

use std::marker::PhantomData;

use super::evaluation::{Evaluation, Evaluator};

/// Evaluates a batch by calling `function` on each individual in order, on the calling
/// thread.
///
/// ```
/// use harness_core::optimize::{Evaluation, SerialEvaluator};
/// let mut evaluator = SerialEvaluator::new(|x: &[f64]| {
///     Ok::<_, std::convert::Infallible>(Evaluation::feasible(x.iter().map(|v| v * v).sum()))
/// });
/// ```
pub struct SerialEvaluator<F, E> {
    function: F,
    error: PhantomData<fn() -> E>,
}

impl<F, E> SerialEvaluator<F, E>
where
    F: FnMut(&[f64]) -> Result<Evaluation, E>,
{
    /// An evaluator calling `function` per individual.
    pub fn new(function: F) -> Self {
        Self {
            function,
            error: PhantomData,
        }
    }
}

impl<F, E> Evaluator for SerialEvaluator<F, E>
where
    F: FnMut(&[f64]) -> Result<Evaluation, E>,
{
    type Error = E;

    fn evaluate(&mut self, population: &[Vec<f64>]) -> Result<Vec<Evaluation>, E> {
        population
            .iter()
            .map(|individual| (self.function)(individual))
            .collect()
    }
}
