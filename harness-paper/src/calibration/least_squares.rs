//! Levenberg–Marquardt on a box: the local refinement after the GA's global search, on
//! parameters scaled to [0, 1] by their bounds, a step that would leave the box clipped to
//! it, the Jacobian by central differences. Written here because the crates that implement
//! it (levenberg-marquardt, argmin) take no bounds and would bring a second nalgebra.

use nalgebra::{DMatrix, DVector};

/// The refined point (scaled), its sum of squares, and the iterations taken.
#[derive(Debug, Clone)]
pub struct Refined {
    pub point: Vec<f64>,
    pub sum_of_squares: f64,
    pub iterations: usize,
}

/// Minimises Σ r(u)² over u in [0, 1]ⁿ from `start`; `residuals` gives `None` where the
/// model cannot be evaluated (taken as a step too far).
pub fn refine(
    start: &[f64],
    residuals: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>,
    most_iterations: usize,
) -> Option<Refined> {
    let sum = |values: &[f64]| values.iter().map(|value| value * value).sum::<f64>();
    let mut point = start.to_vec();
    let mut current = residuals(&point)?;
    let mut cost = sum(&current);
    let mut damping = 1e-3;
    let size = point.len();
    let mut iterations = 0;
    while iterations < most_iterations {
        iterations += 1;
        let step = 1e-5;
        let mut jacobian = DMatrix::<f64>::zeros(current.len(), size);
        for column in 0..size {
            let (mut up, mut down) = (point.clone(), point.clone());
            up[column] = (point[column] + step).min(1.0);
            down[column] = (point[column] - step).max(0.0);
            let (Some(high), Some(low)) = (residuals(&up), residuals(&down)) else {
                return Some(Refined {
                    point,
                    sum_of_squares: cost,
                    iterations,
                });
            };
            if high.len() != current.len() || low.len() != current.len() {
                return Some(Refined {
                    point,
                    sum_of_squares: cost,
                    iterations,
                });
            }
            let width = up[column] - down[column];
            for row in 0..current.len() {
                jacobian[(row, column)] = (high[row] - low[row]) / width;
            }
        }
        let normal = jacobian.transpose() * &jacobian;
        let gradient = jacobian.transpose() * DVector::from_column_slice(&current);
        let mut improved = false;
        for _ in 0..12 {
            let mut system = normal.clone();
            for index in 0..size {
                system[(index, index)] += damping * normal[(index, index)].max(1e-12);
            }
            let Some(delta) = system.lu().solve(&(-&gradient)) else {
                damping *= 10.0;
                continue;
            };
            let trial: Vec<f64> = point
                .iter()
                .zip(delta.iter())
                .map(|(value, change)| (value + change).clamp(0.0, 1.0))
                .collect();
            match residuals(&trial) {
                Some(values) if values.len() == current.len() && sum(&values) < cost => {
                    let new_cost = sum(&values);
                    let gain = cost - new_cost;
                    point = trial;
                    current = values;
                    cost = new_cost;
                    damping = (damping / 3.0).max(1e-12);
                    improved = true;
                    if gain <= 1e-10 * cost.max(1e-300) {
                        return Some(Refined {
                            point,
                            sum_of_squares: cost,
                            iterations,
                        });
                    }
                    break;
                }
                _ => damping *= 4.0,
            }
        }
        if !improved {
            break;
        }
    }
    Some(Refined {
        point,
        sum_of_squares: cost,
        iterations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn it_finds_a_curve_fits_parameters() {
        // y = a·exp(−b·t) sampled without noise: the fit recovers a = 2.5, b = 0.8 from
        // scaled bounds a ∈ [0, 5], b ∈ [0, 2].
        let times: Vec<f64> = (0..40).map(|n| n as f64 * 0.1).collect();
        let data: Vec<f64> = times.iter().map(|t| 2.5 * (-0.8 * t).exp()).collect();
        let mut residuals = |u: &[f64]| {
            let (a, b) = (5.0 * u[0], 2.0 * u[1]);
            Some(
                times
                    .iter()
                    .zip(&data)
                    .map(|(t, y)| a * (-b * t).exp() - y)
                    .collect(),
            )
        };
        let refined = refine(&[0.2, 0.9], &mut residuals, 100).unwrap();
        assert!((5.0 * refined.point[0] - 2.5).abs() < 1e-6, "{refined:?}");
        assert!((2.0 * refined.point[1] - 0.8).abs() < 1e-6, "{refined:?}");
    }
}
