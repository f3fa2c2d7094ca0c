//! Polynomial mutation for bounded variables (Deb & Goyal 1996, in the bounded form of
//! Deb's NSGA-II code).
//!
//! Each variable `y` in `[lower, upper]` is mutated with the given probability: with
//! `δ1 = (y − lower)/(upper − lower)`, `δ2 = (upper − y)/(upper − lower)`, `u` uniform in
//! [0, 1) and `p = 1/(η_m + 1)`,
//!
//! ```text
//! u <= ½:  δ_q = (2u + (1 − 2u)(1 − δ1)^(η_m+1))^p − 1
//! u >  ½:  δ_q = 1 − (2(1 − u) + 2(u − ½)(1 − δ2)^(η_m+1))^p
//! y' = y + δ_q (upper − lower)
//! ```
//!
//! so that `y'` never leaves the bounds (`δ_q ∈ [−δ1, δ2]`); a clamp only guards against
//! rounding.

use super::random::GaRng;
use super::variable::Variable;

/// Mutates each variable of `individual` with probability `probability`.
pub(crate) fn polynomial_mutation(
    individual: &mut [f64],
    variables: &[Variable],
    probability: f64,
    eta: f64,
    rng: &mut GaRng,
) {
    for (value, variable) in individual.iter_mut().zip(variables) {
        if rng.uniform() < probability {
            *value = mutate_value(*value, variable, eta, rng.uniform());
        }
    }
}

/// The mutated `value` of `variable` for the uniform number `u`.
fn mutate_value(value: f64, variable: &Variable, eta: f64, u: f64) -> f64 {
    let width = variable.width();
    let below = (value - variable.lower()) / width;
    let above = (variable.upper() - value) / width;
    let power = 1.0 / (eta + 1.0);
    let delta = if u <= 0.5 {
        let base = 2.0 * u + (1.0 - 2.0 * u) * (1.0 - below).powf(eta + 1.0);
        base.powf(power) - 1.0
    } else {
        let base = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * (1.0 - above).powf(eta + 1.0);
        1.0 - base.powf(power)
    };
    variable.clamp(value + delta * width)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extreme_draws_reach_but_do_not_pass_the_bounds() {
        let variable = Variable::new("x", -2.0, 6.0).unwrap();
        for value in [-2.0, 0.0, 5.9, 6.0] {
            let lowest = mutate_value(value, &variable, 20.0, 0.0);
            let highest = mutate_value(value, &variable, 20.0, 1.0 - f64::EPSILON);
            assert!((lowest - -2.0).abs() < 1e-12, "{value}: {lowest}");
            assert!(highest <= 6.0 && highest >= value, "{value}: {highest}");
        }
        assert_eq!(mutate_value(6.0, &variable, 20.0, 1.0 - f64::EPSILON), 6.0);
    }

    #[test]
    fn middle_draw_leaves_the_value() {
        let variable = Variable::new("x", 0.0, 1.0).unwrap();
        assert!((mutate_value(0.3, &variable, 20.0, 0.5) - 0.3).abs() < 1e-15);
    }

    #[test]
    fn probability_zero_changes_nothing() {
        let variables = vec![Variable::new("x", 0.0, 1.0).unwrap(); 4];
        let mut individual = vec![0.1, 0.2, 0.3, 0.4];
        let mut rng = GaRng::new(3);
        polynomial_mutation(&mut individual, &variables, 0.0, 20.0, &mut rng);
        assert_eq!(individual, vec![0.1, 0.2, 0.3, 0.4]);
    }
}
