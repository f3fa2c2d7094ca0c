//! The words of a day's verdicts, shared by a record's assessment and a day of tasks, so that
//! every sentence names its measure (A(8) or VDV), the day has one headline, and the health
//! guidance gives both of Annex B's methods and which one governs.

use std::fmt::Write as _;

use serde::Serialize;

use crate::iso2631::{
    CautionZoneVerdict, EuVerdict, CAUTION_ZONE_VDV, EU_ACTION_VALUE_A8, EU_ACTION_VALUE_VDV,
    EU_LIMIT_VALUE_A8, EU_LIMIT_VALUE_VDV,
};

/// A measure of Directive 2002/44/EC.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    A8,
    Vdv,
}

impl Measure {
    pub fn name(self) -> &'static str {
        match self {
            Measure::A8 => "A(8)",
            Measure::Vdv => "VDV",
        }
    }

    /// The action and limit values with their unit: "0.5 and 1.15 m/s2".
    pub fn values(self) -> String {
        match self {
            Measure::A8 => format!("action {EU_ACTION_VALUE_A8}, limit {EU_LIMIT_VALUE_A8} m/s2"),
            Measure::Vdv => {
                format!("action {EU_ACTION_VALUE_VDV}, limit {EU_LIMIT_VALUE_VDV} m/s1.75")
            }
        }
    }
}

/// "below the A(8) action value", "above the VDV limit value".
pub fn verdict_text(verdict: EuVerdict, measure: Measure) -> String {
    let name = measure.name();
    match verdict {
        EuVerdict::BelowActionValue => format!("at or below the {name} action value"),
        EuVerdict::AboveActionValue => {
            format!("above the {name} action value, below its limit value")
        }
        EuVerdict::AboveLimitValue => format!("above the {name} limit value"),
    }
}

/// The day's one headline from its two verdicts: the worse of the two, and the measure (or
/// measures) that set it.
pub fn headline(a8: EuVerdict, vdv: EuVerdict) -> String {
    let worst = a8.max(vdv);
    let by = match (a8 == worst, vdv == worst) {
        (true, true) => "by A(8) and by VDV",
        (true, false) => "by A(8)",
        _ => "by VDV",
    };
    let other = if a8 == worst {
        (vdv, "VDV")
    } else {
        (a8, "A(8)")
    };
    let and_other = match (worst, other.0) {
        (EuVerdict::AboveLimitValue, EuVerdict::AboveActionValue) => {
            format!(" (and the action value by {})", other.1)
        }
        _ => String::new(),
    };
    match worst {
        EuVerdict::BelowActionValue => {
            "the day is at or below the EU action values, by A(8) and by VDV".to_string()
        }
        EuVerdict::AboveActionValue => format!("the day exceeds the EU action value, {by}"),
        EuVerdict::AboveLimitValue => {
            format!("the day exceeds the EU limit value, {by}{and_other}")
        }
    }
}

/// Where the exposure VDV for the day lies against Annex B's VDV caution zone (8.5 to
/// 17 m/s^1.75, the bounds of eq. B.2 expressed as dose values).
pub fn vdv_caution_zone(vdv: f64) -> CautionZoneVerdict {
    if vdv < CAUTION_ZONE_VDV.0 {
        CautionZoneVerdict::BelowZone
    } else if vdv <= CAUTION_ZONE_VDV.1 {
        CautionZoneVerdict::InZone
    } else {
        CautionZoneVerdict::AboveZone
    }
}

/// Annex B's health guidance by both methods, and which one governs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HealthGuidance {
    /// By the r.m.s. (eq. B.1) for the daily duration; `None` outside Figure B.1's 10 min to
    /// 24 h.
    pub by_rms: Option<CautionZoneVerdict>,
    /// By the exposure VDV against 8.5 to 17 m/s^1.75.
    pub by_vdv: CautionZoneVerdict,
    /// The axes whose crest factor is above 9, for which the r.m.s. method underestimates
    /// (ISO 2631-1 6.3.1) and the VDV governs.
    pub crest_factor_above_9: Vec<String>,
}

impl HealthGuidance {
    /// The method whose verdict the guidance takes: the VDV when a crest factor is above 9,
    /// else the r.m.s. (the basic method).
    pub fn governing(&self) -> &'static str {
        if self.crest_factor_above_9.is_empty() && self.by_rms.is_some() {
            "r.m.s."
        } else {
            "VDV"
        }
    }

    /// "by r.m.s. (eq. B.1): below the caution zone; by VDV (8.5–17 m/s1.75): in the
    /// caution zone; the crest factor is above 9 on axis z, so the VDV governs".
    pub fn text(&self) -> String {
        let zone = |verdict: CautionZoneVerdict| match verdict {
            CautionZoneVerdict::BelowZone => "below the caution zone",
            CautionZoneVerdict::InZone => "in the caution zone",
            CautionZoneVerdict::AboveZone => "above the caution zone",
        };
        let mut text = match self.by_rms {
            Some(verdict) => format!("by r.m.s. (eq. B.1): {}", zone(verdict)),
            None => "by r.m.s. (eq. B.1): not given (the day is outside Figure B.1's 10 min to \
                     24 h)"
                .to_string(),
        };
        let _ = write!(
            text,
            "; by VDV ({}–{} m/s1.75): {}",
            CAUTION_ZONE_VDV.0,
            CAUTION_ZONE_VDV.1,
            zone(self.by_vdv)
        );
        if self.crest_factor_above_9.is_empty() {
            if self.by_rms.is_some() {
                text.push_str("; no crest factor is above 9, so the r.m.s. method governs");
            }
        } else {
            let _ = write!(
                text,
                "; the crest factor is above 9 on axis {}, where the r.m.s. method \
                 underestimates (ISO 2631-1 6.3.1), so the VDV governs",
                self.crest_factor_above_9.join(", ")
            );
        }
        text
    }
}

/// The daily time that reaches `value` of `measure`, h: A(8) grows as √T, the exposure VDV as
/// T^¼, so at the level measured over `hours` the value is reached after
/// `hours·(value/level)²` or `hours·(value/level)⁴`; `None` when the level is zero.
pub fn hours_to_reach(measure: Measure, value: f64, level: f64, hours: f64) -> Option<f64> {
    (level > 0.0).then(|| match measure {
        Measure::A8 => hours * (value / level).powi(2),
        Measure::Vdv => hours * (value / level).powi(4),
    })
}

/// How much more time of the day reaches `what` (the extra hours, 0 when it is already
/// exceeded): "the VDV action value is reached after 2.3 h more", "… is already exceeded".
pub fn more_time_text(what: &str, hours: Option<f64>) -> String {
    match hours {
        None => format!("{what} is never reached"),
        Some(hours) if hours <= 0.0 => format!("{what} is already exceeded"),
        Some(hours) if hours > 24.0 => format!("{what} is not reached within 24 h more"),
        Some(hours) => format!(
            "{what} is reached after {} more",
            crate::number_format::duration_h(hours)
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use EuVerdict::*;

    #[test]
    fn the_headline_names_the_worse_verdict_and_the_measure_that_set_it() {
        assert_eq!(
            headline(BelowActionValue, AboveActionValue),
            "the day exceeds the EU action value, by VDV"
        );
        assert_eq!(
            headline(AboveActionValue, AboveActionValue),
            "the day exceeds the EU action value, by A(8) and by VDV"
        );
        assert_eq!(
            headline(AboveLimitValue, AboveActionValue),
            "the day exceeds the EU limit value, by A(8) (and the action value by VDV)"
        );
        assert_eq!(
            headline(BelowActionValue, BelowActionValue),
            "the day is at or below the EU action values, by A(8) and by VDV"
        );
    }

    #[test]
    fn each_sentence_names_its_measure() {
        assert_eq!(
            verdict_text(AboveActionValue, Measure::Vdv),
            "above the VDV action value, below its limit value"
        );
        assert_eq!(
            verdict_text(BelowActionValue, Measure::A8),
            "at or below the A(8) action value"
        );
    }

    #[test]
    fn times_to_each_value_follow_each_measures_power_of_time() {
        // A(8) 0.25 m/s² over 8 h reaches 0.5 after 32 h; a VDV of 4.55 (half 9.1) after 16×.
        assert_eq!(hours_to_reach(Measure::A8, 0.5, 0.25, 8.0), Some(32.0));
        assert_eq!(hours_to_reach(Measure::Vdv, 9.1, 4.55, 1.0), Some(16.0));
        assert_eq!(hours_to_reach(Measure::Vdv, 9.1, 0.0, 1.0), None);
    }

    #[test]
    fn the_vdv_zone_and_the_governing_method() {
        assert_eq!(vdv_caution_zone(8.4), CautionZoneVerdict::BelowZone);
        assert_eq!(vdv_caution_zone(8.5), CautionZoneVerdict::InZone);
        assert_eq!(vdv_caution_zone(17.0), CautionZoneVerdict::InZone);
        assert_eq!(vdv_caution_zone(17.1), CautionZoneVerdict::AboveZone);
        let mut guidance = HealthGuidance {
            by_rms: Some(CautionZoneVerdict::BelowZone),
            by_vdv: CautionZoneVerdict::InZone,
            crest_factor_above_9: vec![],
        };
        assert_eq!(guidance.governing(), "r.m.s.");
        assert!(guidance.text().contains("so the r.m.s. method governs"));
        guidance.crest_factor_above_9 = vec!["z".into()];
        assert_eq!(guidance.governing(), "VDV");
        assert!(
            guidance
                .text()
                .ends_with("on axis z, where the r.m.s. method underestimates (ISO 2631-1 6.3.1), so the VDV governs"),
            "{}",
            guidance.text()
        );
    }
}
