//! Simulated binary crossover (SBX) for bounded variables (Deb & Agrawal 1995, in the
//! bounded form of Deb's NSGA-II code).
//!
//! For each variable, with probability ½ and if the parents differ (by more than 1e-14),
//! the two parent values `y1 <= y2` are spread around their mean by a factor `β_q` drawn
//! from the SBX distribution with index `η_c`, truncated so that each child stays within
//! its bound: with `u` uniform in [0, 1) and, for the lower child,
//!
//! ```text
//! β = 1 + 2(y1 − lower)/(y2 − y1),   α = 2 − β^−(η_c+1),
//! β_q = (u·α)^(1/(η_c+1))               if u <= 1/α,
//!       (1/(2 − u·α))^(1/(η_c+1))       otherwise,
//! c1 = ½((y1 + y2) − β_q (y2 − y1)),
//! ```
//!
//! and likewise `c2 = ½((y1 + y2) + β_q (y2 − y1))` with `β = 1 + 2(upper − y2)/(y2 − y1)`,
//! the same `u`. The children then swap places with probability ½. The truncated
//! distribution keeps `c1, c2` within the bounds exactly; a clamp only guards against
//! rounding.

use super::random::GaRng;
use super::variable::Variable;

/// Parents closer than this in a variable are copied unchanged in it.
const SAME_VALUE: f64 = 1e-14;

/// Recombines two parents into two children by SBX with distribution index `eta`.
pub(crate) fn sbx_crossover(
    first: &[f64],
    second: &[f64],
    variables: &[Variable],
    eta: f64,
    rng: &mut GaRng,
) -> (Vec<f64>, Vec<f64>) {
    let mut child_a = first.to_vec();
    let mut child_b = second.to_vec();
    for (i, variable) in variables.iter().enumerate() {
        if rng.uniform() >= 0.5 || (first[i] - second[i]).abs() <= SAME_VALUE {
            continue;
        }
        let (low_child, high_child) = sbx_pair(first[i], second[i], variable, eta, rng.uniform());
        if rng.uniform() < 0.5 {
            child_a[i] = high_child;
            child_b[i] = low_child;
        } else {
            child_a[i] = low_child;
            child_b[i] = high_child;
        }
    }
    (child_a, child_b)
}

/// The two children of parent values `x1 != x2` in `variable` for the uniform number `u`,
/// lower child first.
fn sbx_pair(x1: f64, x2: f64, variable: &Variable, eta: f64, u: f64) -> (f64, f64) {
    let (y1, y2) = if x1 < x2 { (x1, x2) } else { (x2, x1) };
    let spread = y2 - y1;
    let mean = y1 + y2;

    let beta_low = 1.0 + 2.0 * (y1 - variable.lower()) / spread;
    let low = 0.5 * (mean - spread_factor(beta_low, eta, u) * spread);

    let beta_high = 1.0 + 2.0 * (variable.upper() - y2) / spread;
    let high = 0.5 * (mean + spread_factor(beta_high, eta, u) * spread);

    (variable.clamp(low), variable.clamp(high))
}

/// The spread factor `β_q` of the SBX distribution truncated at `beta`.
fn spread_factor(beta: f64, eta: f64, u: f64) -> f64 {
    let exponent = 1.0 / (eta + 1.0);
    let alpha = 2.0 - beta.powf(-(eta + 1.0));
    if u <= 1.0 / alpha {
        (u * alpha).powf(exponent)
    } else {
        (1.0 / (2.0 - u * alpha)).powf(exponent)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn children_at_the_bounds_stay_inside() {
        let variable = Variable::new("x", 0.0, 1.0).unwrap();
        for k in 0..1000 {
            let u = k as f64 / 1000.0;
            let (low, high) = sbx_pair(0.0, 1.0, &variable, 2.0, u);
            assert!(variable.contains(low) && variable.contains(high));
            // Without clamping the truncated distribution is already within bounds.
            let beta = 1.0;
            assert!(0.5 * (1.0 - spread_factor(beta, 2.0, u)) >= 0.0);
        }
    }

    #[test]
    fn children_are_symmetric_about_the_parents_mean() {
        // Far from the bounds both truncations are negligible, so β_q is nearly equal.
        let variable = Variable::new("x", -1e6, 1e6).unwrap();
        let (low, high) = sbx_pair(1.0, 3.0, &variable, 15.0, 0.3);
        assert!((low + high - 4.0).abs() < 1e-9);
        // u = 0.5 gives β_q = 1: the children are the parents.
        let (low, high) = sbx_pair(3.0, 1.0, &variable, 15.0, 0.5);
        assert!((low - 1.0).abs() < 1e-9 && (high - 3.0).abs() < 1e-9);
    }

    #[test]
    fn equal_parents_are_copied() {
        let variables = vec![Variable::new("x", 0.0, 1.0).unwrap(); 3];
        let mut rng = GaRng::new(1);
        let (a, b) = sbx_crossover(&[0.5; 3], &[0.5; 3], &variables, 15.0, &mut rng);
        assert_eq!(a, vec![0.5; 3]);
        assert_eq!(b, vec![0.5; 3]);
    }
}
