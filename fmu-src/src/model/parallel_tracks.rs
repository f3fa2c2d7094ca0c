//! How two parallel wheel tracks of one road relate: the coherence of an isotropic road.
//!
//! A road whose surface is statistically the same in every direction (isotropic; Dodds and
//! Robson, "The description of road surface roughness", Journal of Sound and Vibration
//! 31 (1973) 175–183) with a single-track PSD Gd(n) ∝ n^−2 (ISO 8608's waviness 2) has the
//! two-dimensional spectrum Φ(k) ∝ k^−3. Two tracks B apart then have the cross-spectrum
//!
//!   G_LR(n) = ∫ Φ(√(κ² + κy²)) cos(κy·B) dκy = Gd(n)·ρ·K1(ρ),  ρ = 2π·n·B,
//!
//! (κ = 2πn; the integral is ∫₀^∞ cos(bt)/(t² + a²)^(3/2) dt = (b/a)·K1(ab)), so their
//! coherence is γ(n) = ρ·K1(ρ): 1 at long wavelengths, where both wheels ride the same
//! swell, ½ at ρ ≈ 1.3 (n ≈ 0.14 cycles/m for a 1.5 m track), and nil at the short
//! wavelengths that make most of a seat's acceleration. K1 is the modified Bessel function
//! of the second kind of order 1.
//!
//! K1 is evaluated by the polynomial approximations of Abramowitz and Stegun, *Handbook of
//! Mathematical Functions* (1964), 9.8.3, 9.8.7 and 9.8.8 (errors below 2.2e-7 relative),
//! with `libm`'s logarithm and exponential, so the coherence, and the road made from it,
//! are the same bits on every platform; a test checks it against `puruspe`'s K1.

/// ρ·K1(ρ) of Abramowitz and Stegun 9.8.7 (0 < ρ ≤ 2) and 9.8.8 (ρ ≥ 2); 1 at ρ = 0.
fn rho_k1(rho: f64) -> f64 {
    if rho <= 0.0 {
        return 1.0;
    }
    if rho <= 2.0 {
        // 9.8.3: I1(x)/x for |x| ≤ 3.75, t = x/3.75.
        let t = rho / 3.75;
        let t2 = t * t;
        let i1_over_x = 0.5
            + t2 * (0.878_905_94
                + t2 * (0.514_988_69
                    + t2 * (0.150_849_34
                        + t2 * (0.026_587_33 + t2 * (0.003_015_32 + t2 * 0.000_324_11)))));
        let i1 = rho * i1_over_x;
        // 9.8.7: x·K1(x) = x·ln(x/2)·I1(x) + 1 + Σ c_k (x/2)^(2k).
        let y = 0.25 * rho * rho;
        let series = 1.0
            + y * (0.154_431_44
                + y * (-0.672_785_79
                    + y * (-0.181_568_97
                        + y * (-0.019_194_02 + y * (-0.001_104_04 + y * -0.000_046_86)))));
        rho * libm::log(0.5 * rho) * i1 + series
    } else {
        // 9.8.8: √x·eˣ·K1(x) = Σ d_k (2/x)^k.
        let y = 2.0 / rho;
        let sum = 1.253_314_14
            + y * (0.234_986_19
                + y * (-0.036_556_20
                    + y * (0.015_042_68
                        + y * (-0.007_803_53 + y * (0.003_256_14 + y * -0.000_682_45)))));
        libm::sqrt(rho) * libm::exp(-rho) * sum
    }
}

/// The coherence γ(n) of two tracks `track_width` (m) apart on an isotropic road of waviness
/// 2, at spatial frequency `frequency` (cycles/m): between 0 and 1.
pub fn isotropic_coherence(frequency: f64, track_width: f64) -> f64 {
    let rho = 2.0 * std::f64::consts::PI * frequency * track_width;
    rho_k1(rho).clamp(0.0, 1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against an independent K1 (puruspe's), over the range the road uses.
    #[test]
    fn the_coherence_is_rho_k1_of_rho() {
        let mut largest = 0.0f64;
        for index in 1..=4000 {
            let rho = 0.001 * f64::from(index) * f64::from(index) / 100.0;
            let expected = rho * puruspe::Kn(1, rho);
            let value = rho_k1(rho);
            let error = (value - expected).abs() / expected.max(1e-300);
            largest = largest.max(error);
        }
        assert!(largest < 3e-7, "largest relative error {largest:e}");
        // Its limits: 1 at long wavelengths, and falling off.
        assert_eq!(isotropic_coherence(0.0, 1.5), 1.0);
        assert!(isotropic_coherence(0.011, 1.5) > 0.95);
        assert!(isotropic_coherence(2.0, 1.5) < 1e-7);
    }
}
