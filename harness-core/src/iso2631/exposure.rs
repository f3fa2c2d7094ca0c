//! Daily exposure: A(8), the exposure vibration dose value, and the whole-body action and
//! limit values of Directive 2002/44/EC.
//!
//! * `A(8) = a_w·(T_exp / 8 h)^½` (Directive 2002/44/EC Annex B.1; ISO 2631-1:1997
//!   eq. (B.1) scaled to the 8 h reference), where for a seated or standing worker `a_w` is
//!   the highest of `1.4·a_wx`, `1.4·a_wy`, `a_wz`.
//! * `VDV_exp = VDV·(T_exp / T_meas)^¼`: the dose of a measured period extrapolated to the
//!   daily exposure, the fourth-power dose being additive in time (ISO 2631-1 6.3.2); for
//!   three axes the highest of `1.4·VDV_x`, `1.4·VDV_y`, `VDV_z`.
//! * Directive 2002/44/EC Article 3(2), whole-body vibration: daily exposure action value
//!   `A(8) = 0.5 m/s²` (or `VDV = 9.1 m/s^1.75`), daily exposure limit value
//!   `A(8) = 1.15 m/s²` (or `VDV = 21 m/s^1.75`). A value equal to a threshold does not
//!   exceed it ("exceeded", Article 5).

use std::fmt;

use serde::Serialize;

use super::axes::{dominant_axis, Axis, SEATED_HEALTH_FACTORS};
use super::error::{check_magnitude, Iso2631Error};
use super::summary::SeatedSummary;

/// The reference duration of the daily exposure A(8), h.
pub const REFERENCE_DURATION_H: f64 = 8.0;

/// The longest daily exposure accepted, h.
pub const MAX_DAILY_EXPOSURE_H: f64 = 24.0;

/// Directive 2002/44/EC Art. 3(2)(b): whole-body daily exposure action value, A(8), m/s².
pub const EU_ACTION_VALUE_A8: f64 = 0.5;
/// Directive 2002/44/EC Art. 3(2)(a): whole-body daily exposure limit value, A(8), m/s².
pub const EU_LIMIT_VALUE_A8: f64 = 1.15;
/// Directive 2002/44/EC Art. 3(2)(b): whole-body action value as a VDV, m/s^1.75.
pub const EU_ACTION_VALUE_VDV: f64 = 9.1;
/// Directive 2002/44/EC Art. 3(2)(a): whole-body limit value as a VDV, m/s^1.75.
pub const EU_LIMIT_VALUE_VDV: f64 = 21.0;

/// Daily exposure `A(8) = a_w·(T_exp / 8 h)^½` for a weighted r.m.s. `a_w` (m/s², with any
/// axis factor already applied) and `exposure_hours` of exposure per day.
///
/// # Errors
/// [`Iso2631Error::InvalidValue`] for a negative or non-finite `a_w`,
/// [`Iso2631Error::ExposureDurationOutOfRange`] for a duration outside 0–24 h.
pub fn daily_exposure(a_w: f64, exposure_hours: f64) -> Result<f64, Iso2631Error> {
    let a_w = check_magnitude("weighted acceleration", a_w)?;
    let hours = check_daily_hours(exposure_hours)?;
    Ok(a_w * (hours / REFERENCE_DURATION_H).sqrt())
}

/// Daily exposure of a seated or standing worker from the three axes' weighted r.m.s.
/// values `[a_wx, a_wy, a_wz]` (without factors): A(8) of the highest of `1.4·a_wx`,
/// `1.4·a_wy`, `a_wz`, and that axis (Directive 2002/44/EC Annex B.1).
///
/// # Errors
/// As [`daily_exposure`].
pub fn daily_exposure_seated(
    a_w: [f64; 3],
    exposure_hours: f64,
) -> Result<(Axis, f64), Iso2631Error> {
    let (axis, value) = dominant_axis(a_w, SEATED_HEALTH_FACTORS)?;
    Ok((axis, daily_exposure(value, exposure_hours)?))
}

/// The vibration dose value of a measured period of `measurement_s` seconds extrapolated to a
/// daily exposure of `exposure_hours`: `VDV·(T_exp / T_meas)^¼`.
///
/// # Errors
/// [`Iso2631Error::InvalidValue`] for a negative or non-finite VDV or a measurement duration
/// that is not positive and finite, [`Iso2631Error::ExposureDurationOutOfRange`] as in
/// [`daily_exposure`].
pub fn exposure_vdv(
    vdv: f64,
    measurement_s: f64,
    exposure_hours: f64,
) -> Result<f64, Iso2631Error> {
    let vdv = check_magnitude("vibration dose value", vdv)?;
    let measured = check_magnitude("measurement duration", measurement_s)?;
    if measured == 0.0 {
        return Err(Iso2631Error::InvalidValue {
            quantity: "measurement duration",
            value: measurement_s,
        });
    }
    let hours = check_daily_hours(exposure_hours)?;
    Ok(vdv * (hours * 3600.0 / measured).powf(0.25))
}

/// Where a daily exposure stands against the Directive 2002/44/EC values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EuVerdict {
    /// At or below the exposure action value.
    BelowActionValue,
    /// Above the action value, at or below the limit value.
    AboveActionValue,
    /// Above the exposure limit value.
    AboveLimitValue,
}

impl fmt::Display for EuVerdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            EuVerdict::BelowActionValue => "below action value",
            EuVerdict::AboveActionValue => "above action value",
            EuVerdict::AboveLimitValue => "above limit value",
        })
    }
}

/// The verdict for a daily exposure A(8) in m/s² (action 0.5, limit 1.15).
///
/// # Errors
/// [`Iso2631Error::InvalidValue`] for a negative or non-finite value.
pub fn eu_verdict_a8(a8: f64) -> Result<EuVerdict, Iso2631Error> {
    Ok(verdict(
        check_magnitude("A(8)", a8)?,
        EU_ACTION_VALUE_A8,
        EU_LIMIT_VALUE_A8,
    ))
}

/// The verdict for a daily exposure VDV in m/s^1.75 (action 9.1, limit 21).
///
/// # Errors
/// [`Iso2631Error::InvalidValue`] for a negative or non-finite value.
pub fn eu_verdict_vdv(vdv: f64) -> Result<EuVerdict, Iso2631Error> {
    Ok(verdict(
        check_magnitude("exposure VDV", vdv)?,
        EU_ACTION_VALUE_VDV,
        EU_LIMIT_VALUE_VDV,
    ))
}

fn verdict(value: f64, action: f64, limit: f64) -> EuVerdict {
    if value > limit {
        EuVerdict::AboveLimitValue
    } else if value > action {
        EuVerdict::AboveActionValue
    } else {
        EuVerdict::BelowActionValue
    }
}

/// The daily exposure of a seated worker, from a [`SeatedSummary`] of a representative
/// measurement and the exposure hours per day.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DailyExposure {
    /// Exposure per day, h.
    pub exposure_hours: f64,
    /// Daily exposure A(8), m/s².
    pub a8: f64,
    /// The axis that sets A(8) (highest of 1.4·a_wx, 1.4·a_wy, a_wz).
    pub a8_axis: Axis,
    /// Directive 2002/44/EC verdict on A(8).
    pub a8_verdict: EuVerdict,
    /// Exposure vibration dose value for the day, m/s^1.75.
    pub vdv: f64,
    /// The axis that sets it (highest of 1.4·VDV_x, 1.4·VDV_y, VDV_z).
    pub vdv_axis: Axis,
    /// Directive 2002/44/EC verdict on the VDV.
    pub vdv_verdict: EuVerdict,
}

/// A(8), exposure VDV and both Directive verdicts for `exposure_hours` per day of the
/// vibration measured in `summary` (assumed representative of the whole exposure).
///
/// # Errors
/// As [`daily_exposure`] and [`exposure_vdv`].
pub fn assess_daily_exposure(
    summary: &SeatedSummary,
    exposure_hours: f64,
) -> Result<DailyExposure, Iso2631Error> {
    let a8 = daily_exposure(summary.dominant_a_w, exposure_hours)?;
    let vdv = exposure_vdv(summary.dominant_vdv, summary.z.duration_s, exposure_hours)?;
    Ok(DailyExposure {
        exposure_hours,
        a8,
        a8_axis: summary.dominant_axis,
        a8_verdict: eu_verdict_a8(a8)?,
        vdv,
        vdv_axis: summary.dominant_vdv_axis,
        vdv_verdict: eu_verdict_vdv(vdv)?,
    })
}

fn check_daily_hours(hours: f64) -> Result<f64, Iso2631Error> {
    if hours.is_finite() && (0.0..=MAX_DAILY_EXPOSURE_H).contains(&hours) {
        Ok(hours)
    } else {
        Err(Iso2631Error::ExposureDurationOutOfRange {
            hours,
            min_hours: 0.0,
            max_hours: MAX_DAILY_EXPOSURE_H,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::iso2631::summary::evaluate_seated;
    use std::f64::consts::PI;

    #[test]
    fn a8_arithmetic() {
        assert_eq!(daily_exposure(1.0, 8.0).unwrap(), 1.0);
        assert!((daily_exposure(1.0, 2.0).unwrap() - 0.5).abs() < 1e-15);
        assert!((daily_exposure(0.3, 18.0).unwrap() - 0.45).abs() < 1e-15);
        assert_eq!(daily_exposure(0.7, 0.0).unwrap(), 0.0);
        // Seated: max(1.4·0.5, 1.4·0.3, 0.6) = 0.7 on x; at 4 h, 0.7/√2.
        let (axis, a8) = daily_exposure_seated([0.5, 0.3, 0.6], 4.0).unwrap();
        assert_eq!(axis, Axis::X);
        assert!((a8 - 0.7 / 2f64.sqrt()).abs() < 1e-15);
        let (axis, a8) = daily_exposure_seated([0.1, 0.2, 0.6], 8.0).unwrap();
        assert_eq!((axis, a8), (Axis::Z, 0.6));
    }

    #[test]
    fn exposure_vdv_scales_with_the_fourth_root_of_time() {
        // 1 h measured, 16 h exposure: factor 16^¼ = 2.
        assert!((exposure_vdv(5.0, 3600.0, 16.0).unwrap() - 10.0).abs() < 1e-12);
        // 30 min measured, 8 h: 16^¼ = 2 again.
        assert!((exposure_vdv(4.5, 1800.0, 8.0).unwrap() - 9.0).abs() < 1e-12);
        assert!(exposure_vdv(4.5, 0.0, 8.0).is_err());
        assert!(exposure_vdv(-1.0, 60.0, 8.0).is_err());
    }

    #[test]
    fn verdicts_just_below_at_and_above_each_threshold() {
        use EuVerdict::*;
        for (a8, expected) in [
            (0.0, BelowActionValue),
            (0.4999, BelowActionValue),
            (0.5, BelowActionValue),
            (0.5001, AboveActionValue),
            (1.1499, AboveActionValue),
            (1.15, AboveActionValue),
            (1.1501, AboveLimitValue),
            (7.0, AboveLimitValue),
        ] {
            assert_eq!(eu_verdict_a8(a8).unwrap(), expected, "A(8) = {a8}");
        }
        for (vdv, expected) in [
            (9.09, BelowActionValue),
            (9.1, BelowActionValue),
            (9.11, AboveActionValue),
            (20.99, AboveActionValue),
            (21.0, AboveActionValue),
            (21.01, AboveLimitValue),
        ] {
            assert_eq!(eu_verdict_vdv(vdv).unwrap(), expected, "VDV = {vdv}");
        }
        assert!(eu_verdict_a8(-0.1).is_err());
        assert!(eu_verdict_vdv(f64::NAN).is_err());
        assert_eq!(AboveActionValue.to_string(), "above action value");
    }

    #[test]
    fn exposure_durations_outside_a_day_are_refused() {
        for hours in [-1.0, 24.5, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                daily_exposure(0.5, hours),
                Err(Iso2631Error::ExposureDurationOutOfRange { .. })
            ));
        }
        assert!(daily_exposure(0.5, 24.0).is_ok());
    }

    #[test]
    fn daily_assessment_of_a_seated_record() {
        let fs = 500.0;
        let n = 60 * 500;
        let f = 10f64.powf(0.7);
        let sine = |a: f64| -> Vec<f64> {
            (0..n)
                .map(|k| a * (2.0 * PI * f * k as f64 / fs).sin())
                .collect()
        };
        let summary = evaluate_seated(&sine(0.1), &sine(0.1), &sine(0.9), fs).unwrap();
        let d = assess_daily_exposure(&summary, 8.0).unwrap();
        assert_eq!(d.a8_axis, Axis::Z);
        assert!((d.a8 - summary.z.a_w).abs() < 1e-12);
        // Wk(5 Hz) ≈ 1.04: a_wz ≈ 0.66 m/s², above the action value, below the limit.
        assert_eq!(d.a8_verdict, EuVerdict::AboveActionValue);
        let expected_vdv = summary.z.vdv * (8.0f64 * 3600.0 / 60.0).powf(0.25);
        assert!((d.vdv - expected_vdv).abs() < 1e-9);
        assert_eq!(d.vdv_axis, Axis::Z);
        assert_eq!(d.vdv_verdict, eu_verdict_vdv(expected_vdv).unwrap());
        let two_hours = assess_daily_exposure(&summary, 2.0).unwrap();
        assert!((two_hours.a8 - d.a8 / 2.0).abs() < 1e-12);
        assert_eq!(two_hours.a8_verdict, EuVerdict::BelowActionValue);
    }
}
