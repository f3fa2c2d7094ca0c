//! The comfort reactions of ISO 2631-1:1997 Annex C (C.2.3), for the vibration total value
//! `a_v` (eq. (10), comfort factors) in public transport:
//!
//! | a_v, m/s² | likely reaction |
//! | --- | --- |
//! | less than 0.315 | not uncomfortable |
//! | 0.315 to 0.63 | a little uncomfortable |
//! | 0.5 to 1 | fairly uncomfortable |
//! | 0.8 to 1.6 | uncomfortable |
//! | 1.25 to 2.5 | very uncomfortable |
//! | greater than 2 | extremely uncomfortable |
//!
//! The ranges overlap in the standard. [`comfort_reactions`] returns **every** reaction whose
//! range contains the value, in ascending order: one label outside the overlaps, two inside
//! them (e.g. 0.55 m/s² is both "a little uncomfortable" and "fairly uncomfortable"). The
//! stated ranges are closed ("0.315 to 0.63" includes both ends); "less than 0.315" and
//! "greater than 2" are open, so 0.315 is only "a little uncomfortable" and 2.0 only "very
//! uncomfortable".

use std::fmt;

use serde::Serialize;

use super::error::{check_magnitude, Iso2631Error};

/// A likely reaction to a vibration magnitude (ISO 2631-1 Annex C), mildest first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ComfortReaction {
    /// Less than 0.315 m/s².
    NotUncomfortable,
    /// 0.315 m/s² to 0.63 m/s².
    ALittleUncomfortable,
    /// 0.5 m/s² to 1 m/s².
    FairlyUncomfortable,
    /// 0.8 m/s² to 1.6 m/s².
    Uncomfortable,
    /// 1.25 m/s² to 2.5 m/s².
    VeryUncomfortable,
    /// Greater than 2 m/s².
    ExtremelyUncomfortable,
}

impl ComfortReaction {
    /// All reactions, mildest first.
    pub const ALL: [ComfortReaction; 6] = [
        ComfortReaction::NotUncomfortable,
        ComfortReaction::ALittleUncomfortable,
        ComfortReaction::FairlyUncomfortable,
        ComfortReaction::Uncomfortable,
        ComfortReaction::VeryUncomfortable,
        ComfortReaction::ExtremelyUncomfortable,
    ];

    /// The range of `a_v` in m/s² for which the standard gives this reaction, `(lower,
    /// upper)`; `None` for the open ends.
    pub fn range_m_s2(self) -> (Option<f64>, Option<f64>) {
        match self {
            ComfortReaction::NotUncomfortable => (None, Some(0.315)),
            ComfortReaction::ALittleUncomfortable => (Some(0.315), Some(0.63)),
            ComfortReaction::FairlyUncomfortable => (Some(0.5), Some(1.0)),
            ComfortReaction::Uncomfortable => (Some(0.8), Some(1.6)),
            ComfortReaction::VeryUncomfortable => (Some(1.25), Some(2.5)),
            ComfortReaction::ExtremelyUncomfortable => (Some(2.0), None),
        }
    }

    /// Whether `a_v` lies in this reaction's range (closed ranges; the open ends exclusive).
    fn contains(self, a_v: f64) -> bool {
        match self {
            ComfortReaction::NotUncomfortable => a_v < 0.315,
            ComfortReaction::ExtremelyUncomfortable => a_v > 2.0,
            other => {
                let (Some(lower), Some(upper)) = other.range_m_s2() else {
                    return false;
                };
                (lower..=upper).contains(&a_v)
            }
        }
    }
}

impl fmt::Display for ComfortReaction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ComfortReaction::NotUncomfortable => "not uncomfortable",
            ComfortReaction::ALittleUncomfortable => "a little uncomfortable",
            ComfortReaction::FairlyUncomfortable => "fairly uncomfortable",
            ComfortReaction::Uncomfortable => "uncomfortable",
            ComfortReaction::VeryUncomfortable => "very uncomfortable",
            ComfortReaction::ExtremelyUncomfortable => "extremely uncomfortable",
        })
    }
}

/// Every Annex C reaction whose range contains `a_v` (m/s²), mildest first: one or two.
///
/// # Errors
/// [`Iso2631Error::InvalidValue`] for a negative or non-finite value.
pub fn comfort_reactions(a_v: f64) -> Result<Vec<ComfortReaction>, Iso2631Error> {
    let a_v = check_magnitude("vibration total value", a_v)?;
    Ok(ComfortReaction::ALL
        .into_iter()
        .filter(|r| r.contains(a_v))
        .collect())
}

/// The reactions of [`comfort_reactions`] as one label, joined by `" / "`, e.g.
/// `"a little uncomfortable / fairly uncomfortable"`.
///
/// # Errors
/// As [`comfort_reactions`].
pub fn comfort_label(a_v: f64) -> Result<String, Iso2631Error> {
    Ok(comfort_reactions(a_v)?
        .iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join(" / "))
}

#[cfg(test)]
mod tests {
    use super::*;
    use ComfortReaction::*;

    #[test]
    fn labels_at_and_around_every_band_edge() {
        let cases: &[(f64, &[ComfortReaction])] = &[
            (0.0, &[NotUncomfortable]),
            (0.3149, &[NotUncomfortable]),
            (0.315, &[ALittleUncomfortable]),
            (0.4999, &[ALittleUncomfortable]),
            (0.5, &[ALittleUncomfortable, FairlyUncomfortable]),
            (0.63, &[ALittleUncomfortable, FairlyUncomfortable]),
            (0.6301, &[FairlyUncomfortable]),
            (0.7999, &[FairlyUncomfortable]),
            (0.8, &[FairlyUncomfortable, Uncomfortable]),
            (1.0, &[FairlyUncomfortable, Uncomfortable]),
            (1.0001, &[Uncomfortable]),
            (1.2499, &[Uncomfortable]),
            (1.25, &[Uncomfortable, VeryUncomfortable]),
            (1.6, &[Uncomfortable, VeryUncomfortable]),
            (1.6001, &[VeryUncomfortable]),
            (2.0, &[VeryUncomfortable]),
            (2.0001, &[VeryUncomfortable, ExtremelyUncomfortable]),
            (2.5, &[VeryUncomfortable, ExtremelyUncomfortable]),
            (2.5001, &[ExtremelyUncomfortable]),
            (10.0, &[ExtremelyUncomfortable]),
        ];
        for (a_v, expected) in cases {
            assert_eq!(comfort_reactions(*a_v).unwrap(), *expected, "a_v = {a_v}");
        }
    }

    #[test]
    fn every_value_gets_one_or_two_labels() {
        for k in 0..4000 {
            let a_v = k as f64 * 0.001;
            let n = comfort_reactions(a_v).unwrap().len();
            assert!((1..=2).contains(&n), "a_v = {a_v}: {n} labels");
        }
    }

    #[test]
    fn label_text_and_errors() {
        assert_eq!(
            comfort_label(0.55).unwrap(),
            "a little uncomfortable / fairly uncomfortable"
        );
        assert_eq!(comfort_label(0.1).unwrap(), "not uncomfortable");
        assert!(comfort_reactions(-0.01).is_err());
        assert!(comfort_reactions(f64::NAN).is_err());
        assert_eq!(
            serde_json::to_string(&ALittleUncomfortable).unwrap(),
            "\"a_little_uncomfortable\""
        );
    }
}
