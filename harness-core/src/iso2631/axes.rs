//! The translational axes of a seated person, the standard's default weighting and
//! multiplying factor per axis (ISO 2631-1:1997 7.2 for health, 8.2 for comfort), and the
//! vibration total value (vector sum, eq. (10)).

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use super::error::{check_magnitude, Iso2631Error};
use super::weighting::Weighting;

/// A translational axis of the basicentric coordinate system (ISO 2631-1 Figure 1): x
/// back-to-chest, y right-to-left, z buttocks-to-head.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    /// Fore-and-aft.
    X,
    /// Lateral.
    Y,
    /// Vertical.
    Z,
}

impl Axis {
    /// The three axes in the order x, y, z.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// The weighting for health evaluation of a seated person on the seat surface
    /// (ISO 2631-1 7.2.2, Table 1): Wd for x and y, Wk for z. The same weightings apply for
    /// comfort on the seat surface (8.2.2.2).
    pub fn seated_weighting(self) -> Weighting {
        match self {
            Axis::X | Axis::Y => Weighting::Wd,
            Axis::Z => Weighting::Wk,
        }
    }

    /// The multiplying factor `k` for health (ISO 2631-1 7.2.3): 1.4 for x and y, 1 for z.
    pub fn health_factor(self) -> f64 {
        SEATED_HEALTH_FACTORS[self.index()]
    }

    /// The multiplying factor `k` for comfort on the seat surface (ISO 2631-1 8.2.2.2): 1 for
    /// every axis.
    pub fn comfort_factor(self) -> f64 {
        SEATED_COMFORT_FACTORS[self.index()]
    }

    /// Position in `[x, y, z]` arrays.
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
        })
    }
}

impl FromStr for Axis {
    type Err = Iso2631Error;

    /// Parses `x`, `y` or `z` (any case, surrounding blanks ignored).
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.trim() {
            "x" | "X" => Ok(Axis::X),
            "y" | "Y" => Ok(Axis::Y),
            "z" | "Z" => Ok(Axis::Z),
            _ => Err(Iso2631Error::UnknownAxis(s.to_owned())),
        }
    }
}

/// Health multiplying factors `[kx, ky, kz]` for a seated person (ISO 2631-1 7.2.3).
pub const SEATED_HEALTH_FACTORS: [f64; 3] = [1.4, 1.4, 1.0];

/// Comfort multiplying factors `[kx, ky, kz]` on the seat surface (ISO 2631-1 8.2.2.2).
pub const SEATED_COMFORT_FACTORS: [f64; 3] = [1.0, 1.0, 1.0];

/// Vibration total value `a_v = (kx²·a_wx² + ky²·a_wy² + kz²·a_wz²)^½` (ISO 2631-1 eq. (10)),
/// from the weighted r.m.s. values `[a_wx, a_wy, a_wz]` and factors `[kx, ky, kz]`.
///
/// # Errors
/// [`Iso2631Error::InvalidValue`] for a negative or non-finite value or factor.
pub fn vector_sum(a_w: [f64; 3], factors: [f64; 3]) -> Result<f64, Iso2631Error> {
    let mut sum = 0.0;
    for (a, k) in a_w.into_iter().zip(factors) {
        let a = check_magnitude("weighted acceleration", a)?;
        let k = check_magnitude("multiplying factor", k)?;
        sum += (k * a).powi(2);
    }
    Ok(sum.sqrt())
}

/// The axis with the highest `k·value` and that product, for values `[x, y, z]` and factors
/// `[kx, ky, kz]`; on a tie the earlier axis (x before y before z) wins.
///
/// This is how Directive 2002/44/EC (Annex, B.1) combines the axes: the daily exposure is
/// the highest of `1.4·a_wx`, `1.4·a_wy`, `a_wz` (and likewise for the VDV), not a vector
/// sum.
///
/// # Errors
/// [`Iso2631Error::InvalidValue`] for a negative or non-finite value or factor.
pub fn dominant_axis(values: [f64; 3], factors: [f64; 3]) -> Result<(Axis, f64), Iso2631Error> {
    let mut best = (Axis::X, f64::NEG_INFINITY);
    for axis in Axis::ALL {
        let v = check_magnitude("axis value", values[axis.index()])?;
        let k = check_magnitude("multiplying factor", factors[axis.index()])?;
        if k * v > best.1 {
            best = (axis, k * v);
        }
    }
    Ok(best)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seated_defaults_are_wd_wd_wk_with_health_factors_1_4_1_4_1() {
        assert_eq!(Axis::X.seated_weighting(), Weighting::Wd);
        assert_eq!(Axis::Y.seated_weighting(), Weighting::Wd);
        assert_eq!(Axis::Z.seated_weighting(), Weighting::Wk);
        assert_eq!(Axis::ALL.map(Axis::health_factor), [1.4, 1.4, 1.0]);
        assert_eq!(Axis::ALL.map(Axis::comfort_factor), [1.0, 1.0, 1.0]);
        assert_eq!(Axis::Z.to_string(), "z");
        for axis in Axis::ALL {
            assert_eq!(axis.to_string().parse::<Axis>().unwrap(), axis);
            assert_eq!(
                axis.to_string().to_uppercase().parse::<Axis>().unwrap(),
                axis
            );
        }
        assert_eq!(
            "w".parse::<Axis>(),
            Err(Iso2631Error::UnknownAxis("w".to_owned()))
        );
    }

    #[test]
    fn vector_sum_arithmetic() {
        // 1.96·0.09 + 1.96·0.16 + 0.25 = 0.74.
        let health = vector_sum([0.3, 0.4, 0.5], SEATED_HEALTH_FACTORS).unwrap();
        assert!((health - 0.74f64.sqrt()).abs() < 1e-15);
        // 3-4-12 → 13.
        let comfort = vector_sum([3.0, 4.0, 12.0], SEATED_COMFORT_FACTORS).unwrap();
        assert!((comfort - 13.0).abs() < 1e-12);
        assert!(vector_sum([0.1, -0.2, 0.3], SEATED_COMFORT_FACTORS).is_err());
        assert!(vector_sum([0.1, 0.2, f64::NAN], SEATED_COMFORT_FACTORS).is_err());
    }

    #[test]
    fn dominant_axis_uses_the_factors() {
        // 1.4·0.5 = 0.7 beats z = 0.6 although z is larger unweighted.
        let (axis, value) = dominant_axis([0.5, 0.3, 0.6], SEATED_HEALTH_FACTORS).unwrap();
        assert_eq!(axis, Axis::X);
        assert!((value - 0.7).abs() < 1e-15);
        let (axis, value) = dominant_axis([0.2, 0.3, 0.6], SEATED_HEALTH_FACTORS).unwrap();
        assert_eq!((axis, value), (Axis::Z, 0.6));
        let (axis, _) = dominant_axis([0.5, 0.5, 0.1], SEATED_HEALTH_FACTORS).unwrap();
        assert_eq!(axis, Axis::X);
    }
}
