//! The health guidance caution zones of ISO 2631-1:1997 Annex B (B.3.1, Figure B.1).
//!
//! Annex B gives two dependences of the tolerable weighted r.m.s. on the daily exposure
//! duration `T`:
//!
//! * eq. (B.1), `a_w1·T1^½ = a_w2·T2^½` (energy equivalence), and
//! * eq. (B.2), `a_w1·T1^¼ = a_w2·T2^¼` (fourth-power, dose equivalence),
//!
//! each with a lower and an upper boundary line drawn in Figure B.1 from 10 min to 24 h.
//! Below the zone health effects have not been clearly documented or objectively observed; in
//! the zone caution with respect to potential health risks is indicated; above it health
//! risks are likely. The zones are based mainly on exposures of 4 h to 8 h, where the two
//! dependences give nearly the same bounds.
//!
//! The boundary values used here, at the 8 h reference:
//!
//! * eq. (B.1): 0.43 m/s² and 0.86 m/s², the 8 h bounds of Figure B.1 as they are commonly
//!   quoted. They could not be checked against the figure itself for this module; they are
//!   consistent with the 8 h classification of a NIOSH field study (Int. J. Ind. Ergon. 64
//!   (2018) 188–198, Table 2; PMC5928797), where dominant-axis A(8) values of 0.47 and
//!   0.49 m/s² are "within" and 0.35–0.37 m/s² "below" the ISO 2631-1 zone. Scaled
//!   by eq. (B.1) they give about 3 m/s² and 6 m/s² at 10 min.
//! * eq. (B.2): the lines of the vibration dose values 8.5 m/s^1.75 and 17 m/s^1.75 through
//!   the crest-factor-1.4 estimate `eVDV = 1.4·a_w·T^¼` (T in s), i.e.
//!   `a_w = 8.5 / (1.4·28 800^¼) = 0.466 m/s²` and `0.932 m/s²` at 8 h. The VDV bounds
//!   8.5/17 m/s^1.75 and the resulting 0.47/0.93 m/s² at 8 h are the figures quoted, for
//!   instance, by Orelaja et al., J. Healthcare Eng. 2019, 5723830 (doi:10.1155/2019/5723830).
//!
//! The value to compare is the highest axis value with its multiplying factor (ISO 2631-1
//! 7.2.3: `max(1.4·a_wx, 1.4·a_wy, a_wz)` for a seated person, see
//! [`super::SeatedSummary::dominant_a_w`]). A value on a boundary counts as in the zone.

use std::fmt;

use serde::Serialize;

use super::error::{check_magnitude, Iso2631Error};

/// The reference duration at which the zone bounds are stated, h.
const REFERENCE_HOURS: f64 = 8.0;

/// Eq. (B.1) lower and upper bound at 8 h, m/s².
pub const CAUTION_ZONE_B1_AT_8_H: (f64, f64) = (0.43, 0.86);

/// Eq. (B.2) bounds as vibration dose values, m/s^1.75.
pub const CAUTION_ZONE_VDV: (f64, f64) = (8.5, 17.0);

/// Shortest duration of Figure B.1 (10 min), h.
pub const CAUTION_ZONE_MIN_HOURS: f64 = 10.0 / 60.0;

/// Longest duration of Figure B.1, h.
pub const CAUTION_ZONE_MAX_HOURS: f64 = 24.0;

/// Which time dependence of Annex B bounds the zone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CautionZoneEquation {
    /// Eq. (B.1): `a_w·T^½` constant.
    B1,
    /// Eq. (B.2): `a_w·T^¼` constant.
    B2,
}

/// Where a weighted acceleration lies relative to the caution zone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CautionZoneVerdict {
    /// Below the zone: health effects not clearly documented.
    BelowZone,
    /// In the zone (boundaries included): caution, potential health risks.
    InZone,
    /// Above the zone: health risks likely.
    AboveZone,
}

impl fmt::Display for CautionZoneVerdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            CautionZoneVerdict::BelowZone => "below the health guidance caution zone",
            CautionZoneVerdict::InZone => "in the health guidance caution zone",
            CautionZoneVerdict::AboveZone => "above the health guidance caution zone",
        })
    }
}

/// The caution zone for one daily exposure duration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CautionZone {
    /// The time dependence used.
    pub equation: CautionZoneEquation,
    /// The daily exposure duration, h.
    pub exposure_hours: f64,
    /// Lower bound of the zone, m/s².
    pub lower_m_s2: f64,
    /// Upper bound of the zone, m/s².
    pub upper_m_s2: f64,
}

impl CautionZone {
    /// The zone bounds for `exposure_hours` per day by `equation`.
    ///
    /// # Errors
    /// [`Iso2631Error::ExposureDurationOutOfRange`] outside Figure B.1's 10 min to 24 h.
    pub fn new(equation: CautionZoneEquation, exposure_hours: f64) -> Result<Self, Iso2631Error> {
        if !(exposure_hours.is_finite()
            && (CAUTION_ZONE_MIN_HOURS..=CAUTION_ZONE_MAX_HOURS).contains(&exposure_hours))
        {
            return Err(Iso2631Error::ExposureDurationOutOfRange {
                hours: exposure_hours,
                min_hours: CAUTION_ZONE_MIN_HOURS,
                max_hours: CAUTION_ZONE_MAX_HOURS,
            });
        }
        let ratio = REFERENCE_HOURS / exposure_hours;
        let (lower_8h, upper_8h, exponent) = match equation {
            CautionZoneEquation::B1 => (CAUTION_ZONE_B1_AT_8_H.0, CAUTION_ZONE_B1_AT_8_H.1, 0.5),
            CautionZoneEquation::B2 => {
                let root = 1.4 * (REFERENCE_HOURS * 3600.0).powf(0.25);
                (CAUTION_ZONE_VDV.0 / root, CAUTION_ZONE_VDV.1 / root, 0.25)
            }
        };
        let scale = ratio.powf(exponent);
        Ok(CautionZone {
            equation,
            exposure_hours,
            lower_m_s2: lower_8h * scale,
            upper_m_s2: upper_8h * scale,
        })
    }

    /// Where `a_w` (m/s², axis factor applied) lies relative to this zone.
    ///
    /// # Errors
    /// [`Iso2631Error::InvalidValue`] for a negative or non-finite value.
    pub fn classify(&self, a_w: f64) -> Result<CautionZoneVerdict, Iso2631Error> {
        let a_w = check_magnitude("weighted acceleration", a_w)?;
        Ok(if a_w < self.lower_m_s2 {
            CautionZoneVerdict::BelowZone
        } else if a_w > self.upper_m_s2 {
            CautionZoneVerdict::AboveZone
        } else {
            CautionZoneVerdict::InZone
        })
    }
}

/// Whether `a_w` (m/s², axis factor applied) for `exposure_hours` per day lies below, in or
/// above the caution zone of `equation`.
///
/// # Errors
/// As [`CautionZone::new`] and [`CautionZone::classify`].
pub fn caution_zone(
    a_w: f64,
    exposure_hours: f64,
    equation: CautionZoneEquation,
) -> Result<CautionZoneVerdict, Iso2631Error> {
    CautionZone::new(equation, exposure_hours)?.classify(a_w)
}

#[cfg(test)]
mod tests {
    use super::*;
    use CautionZoneVerdict::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-12
    }

    #[test]
    fn b1_bounds_scale_with_the_square_root_of_time() {
        let z = CautionZone::new(CautionZoneEquation::B1, 8.0).unwrap();
        assert!(close(z.lower_m_s2, 0.43) && close(z.upper_m_s2, 0.86));
        // A quarter of the time, twice the acceleration.
        let z = CautionZone::new(CautionZoneEquation::B1, 2.0).unwrap();
        assert!(close(z.lower_m_s2, 0.86) && close(z.upper_m_s2, 1.72));
        // 10 min: about 3 and 6 m/s² (Figure B.1's left edge).
        let z = CautionZone::new(CautionZoneEquation::B1, 1.0 / 6.0).unwrap();
        assert!((z.lower_m_s2 - 3.0).abs() < 0.03 && (z.upper_m_s2 - 6.0).abs() < 0.05);
    }

    #[test]
    fn b2_bounds_are_the_vdv_8_5_and_17_lines() {
        let z = CautionZone::new(CautionZoneEquation::B2, 8.0).unwrap();
        // 8.5/(1.4·28800^¼) with 28800^¼ = 13.0271...
        assert!((z.lower_m_s2 - 0.4661).abs() < 5e-4, "{}", z.lower_m_s2);
        assert!((z.upper_m_s2 - 0.9321).abs() < 5e-4, "{}", z.upper_m_s2);
        // 0.5 h: 16^¼ = 2 times the 8 h bounds.
        let half = CautionZone::new(CautionZoneEquation::B2, 0.5).unwrap();
        assert!(close(half.lower_m_s2, 2.0 * z.lower_m_s2));
        // The bound expressed as eVDV at 8 h is 8.5 m/s^1.75.
        assert!(close(1.4 * z.lower_m_s2 * (28_800f64).powf(0.25), 8.5));
    }

    #[test]
    fn verdicts_below_in_and_above() {
        let b1 = CautionZoneEquation::B1;
        assert_eq!(caution_zone(0.42, 8.0, b1).unwrap(), BelowZone);
        assert_eq!(caution_zone(0.43, 8.0, b1).unwrap(), InZone);
        assert_eq!(caution_zone(0.6, 8.0, b1).unwrap(), InZone);
        assert_eq!(caution_zone(0.86, 8.0, b1).unwrap(), InZone);
        assert_eq!(caution_zone(0.87, 8.0, b1).unwrap(), AboveZone);
        // 0.6 m/s² for 1 h is below the 1 h zone (1.22–2.43 m/s²).
        assert_eq!(caution_zone(0.6, 1.0, b1).unwrap(), BelowZone);
        let b2 = CautionZoneEquation::B2;
        assert_eq!(caution_zone(0.45, 8.0, b2).unwrap(), BelowZone);
        assert_eq!(caution_zone(0.95, 8.0, b2).unwrap(), AboveZone);
        assert_eq!(caution_zone(0.7, 8.0, b2).unwrap(), InZone);
    }

    #[test]
    fn durations_outside_figure_b1_and_bad_values_are_errors() {
        for hours in [0.0, 0.1, 24.01, f64::NAN] {
            assert!(matches!(
                caution_zone(0.5, hours, CautionZoneEquation::B1),
                Err(Iso2631Error::ExposureDurationOutOfRange { .. })
            ));
        }
        assert!(caution_zone(-0.5, 8.0, CautionZoneEquation::B1).is_err());
        assert!(caution_zone(f64::INFINITY, 8.0, CautionZoneEquation::B2).is_err());
        assert!(caution_zone(0.5, 24.0, CautionZoneEquation::B1).is_ok());
    }
}
