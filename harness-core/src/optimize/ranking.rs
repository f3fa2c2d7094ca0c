//! Deb's feasibility rules, the order in which individuals are ranked:
//!
//! 1. a feasible individual (violation 0) beats an infeasible one;
//! 2. of two feasible individuals, the smaller objective wins;
//! 3. of two infeasible individuals, the smaller violation wins.
//!
//! NaN objectives and violations count as +∞.

use std::cmp::Ordering;

use super::evaluation::Evaluation;

/// `evaluation` with NaNs replaced by +∞.
pub(crate) fn sanitized(evaluation: Evaluation) -> Evaluation {
    let fix = |value: f64| if value.is_nan() { f64::INFINITY } else { value };
    Evaluation::new(fix(evaluation.objective), fix(evaluation.violation))
}

/// `Less` if `a` ranks before (is better than) `b`. Both must be [`sanitized`].
pub(crate) fn compare(a: &Evaluation, b: &Evaluation) -> Ordering {
    match (a.is_feasible(), b.is_feasible()) {
        (true, true) => a.objective.total_cmp(&b.objective),
        (true, false) => Ordering::Less,
        (false, true) => Ordering::Greater,
        (false, false) => a.violation.total_cmp(&b.violation),
    }
}

impl Evaluation {
    /// Whether this evaluation ranks before (is better than) `other` by Deb's rules.
    pub fn ranks_before(&self, other: &Evaluation) -> bool {
        compare(&sanitized(*self), &sanitized(*other)) == Ordering::Less
    }
}

/// Whether `new` is better than `old` by more than `tolerance` (in the objective if both are
/// feasible, in the violation if both are infeasible); becoming feasible always counts.
pub(crate) fn improves_by_more_than(new: &Evaluation, old: &Evaluation, tolerance: f64) -> bool {
    match (new.is_feasible(), old.is_feasible()) {
        (true, true) => old.objective - new.objective > tolerance,
        (true, false) => true,
        (false, true) => false,
        (false, false) => old.violation - new.violation > tolerance,
    }
}

/// Indices of `evaluations` from best to worst; ties keep their index order.
pub(crate) fn ranked_indices(evaluations: &[Evaluation]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..evaluations.len()).collect();
    order.sort_by(|&i, &j| compare(&evaluations[i], &evaluations[j]));
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn feasibility_rules() {
        let feasible_bad = Evaluation::feasible(10.0);
        let feasible_good = Evaluation::feasible(1.0);
        let slightly_infeasible = Evaluation::new(-100.0, 0.1);
        let very_infeasible = Evaluation::new(-1000.0, 5.0);
        assert_eq!(compare(&feasible_good, &feasible_bad), Ordering::Less);
        assert_eq!(compare(&feasible_bad, &slightly_infeasible), Ordering::Less);
        assert_eq!(
            compare(&slightly_infeasible, &very_infeasible),
            Ordering::Less
        );
        let order = ranked_indices(&[
            very_infeasible,
            feasible_bad,
            slightly_infeasible,
            feasible_good,
        ]);
        assert_eq!(order, vec![3, 1, 2, 0]);
    }

    #[test]
    fn nan_is_worst() {
        let nan = sanitized(Evaluation::feasible(f64::NAN));
        assert_eq!(compare(&Evaluation::feasible(1e300), &nan), Ordering::Less);
        let nan_violation = sanitized(Evaluation::new(0.0, f64::NAN));
        assert_eq!(
            compare(&Evaluation::new(0.0, 1e300), &nan_violation),
            Ordering::Less
        );
    }

    #[test]
    fn improvement_needs_more_than_tolerance() {
        let old = Evaluation::feasible(1.0);
        assert!(improves_by_more_than(&Evaluation::feasible(0.5), &old, 0.1));
        assert!(!improves_by_more_than(
            &Evaluation::feasible(0.95),
            &old,
            0.1
        ));
        assert!(!improves_by_more_than(
            &Evaluation::new(0.0, 1.0),
            &old,
            0.0
        ));
        assert!(improves_by_more_than(&old, &Evaluation::new(0.0, 1.0), 0.0));
        assert!(improves_by_more_than(
            &Evaluation::new(0.0, 1.0),
            &Evaluation::new(0.0, 2.0),
            0.5
        ));
    }
}
