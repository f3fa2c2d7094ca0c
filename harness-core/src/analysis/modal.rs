//! The modes of a linear second-order system M q'' + C q' + K q = f: the eigenvalues of the
//! first-order system matrix A = [[0, I], [−M⁻¹K, −M⁻¹C]] give each mode's damped natural
//! frequency and damping ratio. The matrices come from the caller; nothing here knows a
//! model.

use nalgebra::DMatrix;
use serde::Serialize;

/// One mode of the linear system.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// Damped natural frequency |Im λ| / 2π, Hz (0 for a non-oscillating mode).
    pub damped_frequency_hz: f64,
    /// Undamped natural frequency |λ| / 2π, Hz (√(λ1 λ2) / 2π for an overdamped pair).
    pub natural_frequency_hz: f64,
    /// Damping ratio −Re λ / |λ|; −(λ1 + λ2) / (2√(λ1 λ2)) for an overdamped pair (above 1),
    /// 1 for a lone real eigenvalue.
    pub damping_ratio: f64,
    /// A non-oscillating mode's time constants −1/λ, s: two for an overdamped pair (one
    /// mode of two real eigenvalues sharing their shape), one for a lone real eigenvalue,
    /// none for an oscillating mode.
    pub time_constants_s: Vec<f64>,
}

/// The modes of M, C, K (square, of one size), one per complex-conjugate pair, per pair of
/// real eigenvalues with the same shape (an overdamped mode), or per remaining real
/// eigenvalue, by natural frequency. Rigid-body modes (zero eigenvalues, a coordinate with
/// neither stiffness nor damping) are left out; a singular M gives no modes.
pub fn modes(mass: &DMatrix<f64>, damping: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> Vec<Mode> {
    let size = mass.nrows();
    if mass.ncols() != size || damping.shape() != (size, size) || stiffness.shape() != (size, size)
    {
        return Vec::new();
    }
    let Some(inverse_mass) = mass.clone().try_inverse() else {
        return Vec::new();
    };
    let mut system = DMatrix::<f64>::zeros(2 * size, 2 * size);
    system
        .view_mut((0, size), (size, size))
        .copy_from(&DMatrix::identity(size, size));
    system
        .view_mut((size, 0), (size, size))
        .copy_from(&(-&inverse_mass * stiffness));
    system
        .view_mut((size, size), (size, size))
        .copy_from(&(-&inverse_mass * damping));
    let eigenvalues = system.complex_eigenvalues();
    let scale = eigenvalues
        .iter()
        .map(|value| value.norm())
        .fold(0.0, f64::max)
        .max(1.0);
    let kept = eigenvalues
        .iter()
        .filter(|value| value.norm() > 1e-9 * scale && value.im >= 0.0);
    let (real, oscillating): (Vec<&nalgebra::Complex<f64>>, Vec<_>) =
        kept.partition(|value| value.im <= 1e-12 * scale);
    let mut modes: Vec<Mode> = oscillating
        .into_iter()
        .map(|value| {
            let magnitude = value.norm();
            Mode {
                damped_frequency_hz: value.im.abs() / TWO_PI,
                natural_frequency_hz: magnitude / TWO_PI,
                damping_ratio: -value.re / magnitude,
                time_constants_s: Vec::new(),
            }
        })
        .collect();
    let real: Vec<f64> = real.iter().map(|value| value.re).collect();
    modes.extend(real_modes(&system, size, &real));
    modes.sort_by(|a, b| a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz));
    modes
}

const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

/// Two real eigenvalues are one overdamped mode when their shapes (the displacement part of
/// their eigenvectors) are this parallel.
const SAME_SHAPE: f64 = 0.99;

/// The non-oscillating modes of the real eigenvalues `real` of the first-order `system`:
/// the eigenvalues whose shapes are most nearly parallel are paired, pair after pair.
fn real_modes(system: &DMatrix<f64>, size: usize, real: &[f64]) -> Vec<Mode> {
    let shapes: Vec<Option<nalgebra::DVector<f64>>> = real
        .iter()
        .map(|&value| displacement_shape(system, size, value))
        .collect();
    let mut left: Vec<usize> = (0..real.len()).collect();
    let mut modes = Vec::new();
    loop {
        let mut best: Option<(f64, usize, usize)> = None;
        for (position, &first) in left.iter().enumerate() {
            for &second in &left[position + 1..] {
                if let (Some(a), Some(b)) = (&shapes[first], &shapes[second]) {
                    let parallel = a.dot(b).abs();
                    if parallel >= SAME_SHAPE && best.is_none_or(|(most, _, _)| parallel > most) {
                        best = Some((parallel, first, second));
                    }
                }
            }
        }
        let Some((_, first, second)) = best else {
            break;
        };
        left.retain(|&index| index != first && index != second);
        let (a, b) = (real[first], real[second]);
        let natural = (a * b).sqrt();
        let mut time_constants_s = vec![-1.0 / a, -1.0 / b];
        time_constants_s.sort_by(f64::total_cmp);
        modes.push(Mode {
            damped_frequency_hz: 0.0,
            natural_frequency_hz: natural / TWO_PI,
            damping_ratio: -(a + b) / (2.0 * natural),
            time_constants_s,
        });
    }
    modes.extend(left.into_iter().map(|index| Mode {
        damped_frequency_hz: 0.0,
        natural_frequency_hz: real[index].abs() / TWO_PI,
        damping_ratio: 1.0,
        time_constants_s: vec![-1.0 / real[index]],
    }));
    modes
}

/// The displacement part of the eigenvector of the real eigenvalue `value` (the null space
/// of A − λI, from its singular value decomposition), of unit length; `None` if it has none.
fn displacement_shape(
    system: &DMatrix<f64>,
    size: usize,
    value: f64,
) -> Option<nalgebra::DVector<f64>> {
    let shifted = system - DMatrix::<f64>::identity(2 * size, 2 * size) * value;
    let decomposition = shifted.svd(false, true);
    let v_t = decomposition.v_t?;
    let (smallest, _) = decomposition
        .singular_values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))?;
    let vector = v_t.row(smallest).transpose();
    let shape = vector.rows(0, size).into_owned();
    let length = shape.norm();
    (length > 0.0).then(|| shape / length)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_damped_oscillator_has_the_textbook_frequency_and_ratio() {
        let (mass, damping, stiffness): (f64, f64, f64) = (3.0, 4.0, 1200.0);
        let omega: f64 = (stiffness / mass).sqrt();
        let ratio = damping / (2.0 * (stiffness * mass).sqrt());
        let one = |value: f64| DMatrix::from_element(1, 1, value);
        let found = modes(&one(mass), &one(damping), &one(stiffness));
        assert_eq!(found.len(), 1, "{found:?}");
        let expected = omega * (1.0 - ratio * ratio).sqrt() / (2.0 * std::f64::consts::PI);
        assert!((found[0].damped_frequency_hz - expected).abs() < 1e-9 * expected);
        assert!((found[0].damping_ratio - ratio).abs() < 1e-9);
    }

    #[test]
    fn two_masses_on_springs_match_the_closed_form() {
        // Ground–k1–m1–k2–m2, undamped: m1 m2 ω⁴ − (m1 k2 + m2 (k1 + k2)) ω² + k1 k2 = 0.
        let (m1, m2, k1, k2) = (10.0, 2.0, 5000.0, 800.0);
        let mass = DMatrix::from_row_slice(2, 2, &[m1, 0.0, 0.0, m2]);
        let stiffness = DMatrix::from_row_slice(2, 2, &[k1 + k2, -k2, -k2, k2]);
        let found = modes(&mass, &DMatrix::zeros(2, 2), &stiffness);
        let (a, b, c) = (m1 * m2, -(m1 * k2 + m2 * (k1 + k2)), k1 * k2);
        let root = (b * b - 4.0 * a * c).sqrt();
        let expected = [(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)]
            .map(|omega_squared: f64| omega_squared.sqrt() / (2.0 * std::f64::consts::PI));
        assert_eq!(found.len(), 2);
        for (mode, expected) in found.iter().zip(expected) {
            assert!((mode.damped_frequency_hz - expected).abs() < 1e-9 * expected);
            assert!(mode.damping_ratio.abs() < 1e-9);
        }
    }

    /// An overdamped oscillator is one mode with the two time constants of
    /// λ = −ζω ± ω√(ζ² − 1), not two modes of damping ratio 1.
    #[test]
    fn an_overdamped_oscillator_is_one_mode_with_two_time_constants() {
        let (mass, damping, stiffness): (f64, f64, f64) = (2.0, 300.0, 800.0);
        let omega = (stiffness / mass).sqrt();
        let ratio = damping / (2.0 * (stiffness * mass).sqrt());
        let one = |value: f64| DMatrix::from_element(1, 1, value);
        let found = modes(&one(mass), &one(damping), &one(stiffness));
        assert_eq!(found.len(), 1, "{found:?}");
        let root = omega * (ratio * ratio - 1.0).sqrt();
        let expected = [1.0 / (ratio * omega + root), 1.0 / (ratio * omega - root)];
        for (found, expected) in found[0].time_constants_s.iter().zip(expected) {
            assert!(
                (found - expected).abs() < 1e-9 * expected,
                "{found} {expected}"
            );
        }
        assert!((found[0].damping_ratio - ratio).abs() < 1e-9 * ratio);
        assert!((found[0].natural_frequency_hz - omega / TWO_PI).abs() < 1e-9 * omega);
        assert_eq!(found[0].damped_frequency_hz, 0.0);
    }

    #[test]
    fn a_free_coordinate_is_a_rigid_body_mode_and_is_left_out() {
        let mass = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 1.0]);
        let stiffness = DMatrix::from_row_slice(2, 2, &[100.0, 0.0, 0.0, 0.0]);
        assert_eq!(modes(&mass, &DMatrix::zeros(2, 2), &stiffness).len(), 1);
    }
}
