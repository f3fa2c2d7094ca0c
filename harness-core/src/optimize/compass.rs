//! An independent check of an optimiser's answer: a bounded compass (pattern) search from a
//! point, which polls ± a step along each variable, moves to any better point, and halves
//! the step when no poll improves. It shares nothing with the GA but the objective.

use serde::Serialize;

use super::evaluation::Evaluation;
use super::variable::Variable;

/// Where the search ended.
#[derive(Debug, Clone, Serialize)]
pub struct SearchResult {
    pub start: Vec<f64>,
    pub start_objective: f64,
    pub best: Vec<f64>,
    pub best_objective: f64,
    pub best_violation: f64,
    pub evaluations: usize,
    /// The final step, as a fraction of each variable's range.
    pub final_step_fraction: f64,
    /// Variables whose best value lies on a bound (within 1e-9 of the range).
    pub at_bounds: Vec<String>,
}

/// Compass search from `start` with initial step `initial_fraction` of each range, down to
/// `final_fraction`, at most `max_evaluations` evaluations.
pub fn compass_search<E>(
    variables: &[Variable],
    start: &[f64],
    initial_fraction: f64,
    final_fraction: f64,
    max_evaluations: usize,
    mut evaluate: impl FnMut(&[f64]) -> Result<Evaluation, E>,
) -> Result<SearchResult, E> {
    let mut best = start.to_vec();
    let mut best_evaluation = evaluate(&best)?;
    let start_objective = best_evaluation.objective;
    let mut evaluations = 1;
    let mut fraction = initial_fraction;
    while fraction >= final_fraction && evaluations < max_evaluations {
        let mut improved = false;
        for (index, variable) in variables.iter().enumerate() {
            for direction in [1.0, -1.0] {
                if evaluations >= max_evaluations {
                    break;
                }
                let mut candidate = best.clone();
                candidate[index] =
                    variable.clamp(best[index] + direction * fraction * variable.width());
                if candidate[index] == best[index] {
                    continue;
                }
                let evaluation = evaluate(&candidate)?;
                evaluations += 1;
                if evaluation.ranks_before(&best_evaluation) {
                    best = candidate;
                    best_evaluation = evaluation;
                    improved = true;
                    break;
                }
            }
        }
        if !improved {
            fraction /= 2.0;
        }
    }
    let at_bounds = variables
        .iter()
        .zip(&best)
        .filter(|(variable, &value)| {
            (value - variable.lower()).abs() <= 1e-9 * variable.width()
                || (value - variable.upper()).abs() <= 1e-9 * variable.width()
        })
        .map(|(variable, _)| variable.name().to_string())
        .collect();
    Ok(SearchResult {
        start: start.to_vec(),
        start_objective,
        best,
        best_objective: best_evaluation.objective,
        best_violation: best_evaluation.violation,
        evaluations,
        final_step_fraction: fraction,
        at_bounds,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_minimum_of_a_bowl_and_a_corner_optimum() {
        let variables = vec![
            Variable::new("x", -2.0, 2.0).unwrap(),
            Variable::new("y", -2.0, 2.0).unwrap(),
        ];
        let bowl = |v: &[f64]| {
            Ok::<_, ()>(Evaluation::feasible(
                (v[0] - 0.3).powi(2) + (v[1] + 1.1).powi(2),
            ))
        };
        let result = compass_search(&variables, &[1.5, 1.5], 0.1, 1e-7, 10_000, bowl).unwrap();
        assert!(
            (result.best[0] - 0.3).abs() < 1e-5 && (result.best[1] + 1.1).abs() < 1e-5,
            "{:?}",
            result.best
        );
        assert!(result.at_bounds.is_empty());

        let slope = |v: &[f64]| Ok::<_, ()>(Evaluation::feasible(v[0] - v[1]));
        let result = compass_search(&variables, &[0.0, 0.0], 0.1, 1e-6, 10_000, slope).unwrap();
        assert_eq!(result.best, vec![-2.0, 2.0]);
        assert_eq!(result.at_bounds, vec!["x".to_string(), "y".to_string()]);
    }

    #[test]
    fn feasibility_comes_first() {
        let variables = vec![Variable::new("x", 0.0, 10.0).unwrap()];
        // Minimise −x subject to x ≤ 4.
        let constrained = |v: &[f64]| Ok::<_, ()>(Evaluation::new(-v[0], (v[0] - 4.0).max(0.0)));
        let result = compass_search(&variables, &[1.0], 0.1, 1e-8, 10_000, constrained).unwrap();
        assert!((result.best[0] - 4.0).abs() < 1e-6, "{:?}", result.best);
        assert_eq!(result.best_violation, 0.0);
    }
}
