//! The modes of a linear second-order system M q'' + C q' + K q = f: the eigenvalues of the
//! first-order system matrix A = [[0, I], [−M⁻¹K, −M⁻¹C]] give each mode's damped natural
//! frequency and damping ratio. The matrices come from the caller; nothing here knows a
//! model.

use nalgebra::DMatrix;
use serde::Serialize;

/// One mode of the linear system.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Mode {
    /// Damped natural frequency |Im λ| / 2π, Hz (0 for a non-oscillating mode).
    pub damped_frequency_hz: f64,
    /// Undamped natural frequency |λ| / 2π, Hz.
    pub natural_frequency_hz: f64,
    /// Damping ratio −Re λ / |λ| (1 or more: not oscillating).
    pub damping_ratio: f64,
}

/// The modes of M, C, K (square, of one size), one per complex-conjugate pair or real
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
    let mut modes: Vec<Mode> = eigenvalues
        .iter()
        .filter(|value| value.norm() > 1e-9 * scale && value.im >= 0.0)
        .map(|value| {
            let magnitude = value.norm();
            Mode {
                damped_frequency_hz: value.im.abs() / (2.0 * std::f64::consts::PI),
                natural_frequency_hz: magnitude / (2.0 * std::f64::consts::PI),
                damping_ratio: -value.re / magnitude,
            }
        })
        .collect();
    modes.sort_by(|a, b| a.natural_frequency_hz.total_cmp(&b.natural_frequency_hz));
    modes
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

    #[test]
    fn a_free_coordinate_is_a_rigid_body_mode_and_is_left_out() {
        let mass = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, 1.0]);
        let stiffness = DMatrix::from_row_slice(2, 2, &[100.0, 0.0, 0.0, 0.0]);
        assert_eq!(modes(&mass, &DMatrix::zeros(2, 2), &stiffness).len(), 1);
    }
}
