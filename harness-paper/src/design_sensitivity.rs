//! The weight of each assumption on the seat's design: how far the best k2 and c2 on
//! expected values move when an assumed parameter (hs, Lc, I1, kt, ct; see
//! [`crate::sensitivity::ASSUMPTIONS`] for the ranges and their reasons) moves to either end
//! of its range, and what the design as modelled gives there.
//!
//! At each end the design is found again by a compass search started from the design as
//! modelled (the expected a_v is smooth in k2 and c2, so the search finds the optimum the GA
//! would), under the same limits. Beside it, the a_v of the design as modelled in the changed
//! machine: what a designer loses by trusting the assumption when the machine is at that end.

use std::fmt::Write;

use serde::Serialize;

use crate::expected_design::{
    expected_a_v, redesign_from, DesignLimits, ExpectedDesign, ExpectedDesignError,
};
use crate::model::PaperModel;
use crate::sensitivity::{assumption_range, with_value, ASSUMPTIONS, WARNING_SHARE};

/// The design at one end of an assumption's range.
#[derive(Debug, Clone, Serialize)]
pub struct DesignAtEnd {
    /// The assumption's value there.
    pub value: f64,
    /// The design found again there, N/m and N·s/m, and its expected a_v, m/s².
    pub k2: f64,
    pub c2: f64,
    pub a_v: f64,
    /// The expected a_v there of the design as modelled, m/s².
    pub modelled_design_a_v: f64,
}

/// One assumption's effect on the design.
#[derive(Debug, Clone, Serialize)]
pub struct DesignSwing {
    pub name: String,
    pub unit: String,
    pub nominal: f64,
    pub reason: String,
    pub at_low: DesignAtEnd,
    pub at_high: DesignAtEnd,
}

/// The effect of every assumption on the design.
#[derive(Debug, Clone, Serialize)]
pub struct DesignSensitivity {
    /// The design as modelled (the GA's), N/m and N·s/m, and its expected a_v, m/s².
    pub k2: f64,
    pub c2: f64,
    pub a_v: f64,
    /// The design found again for the machine as modelled by the same search as at the
    /// ends: the reference of the moves (the objective is flat near its optimum, so the
    /// search may stop elsewhere than the GA did).
    pub again: DesignAtEnd,
    pub swings: Vec<DesignSwing>,
    /// The design values one assumption moves by more than [`WARNING_SHARE`], in words.
    pub warnings: Vec<String>,
}

/// How far each assumption moves `design`, the design of `model` on `road_class` within
/// `bounds` and `limits`.
pub fn design_sensitivity(
    model: &PaperModel,
    road_class: u8,
    bounds: [&str; 2],
    limits: DesignLimits,
    design: &ExpectedDesign,
) -> Result<DesignSensitivity, ExpectedDesignError> {
    let swing = |assumption: &crate::sensitivity::Assumption| {
        let (nominal, low, high) =
            assumption_range(model, assumption).ok_or(ExpectedDesignError::NotHalfCar)?;
        let at = |value: f64| -> Result<DesignAtEnd, ExpectedDesignError> {
            let changed = with_value(model, assumption.name, value);
            let found =
                redesign_from(&changed, road_class, bounds, limits, [design.k2, design.c2])?;
            Ok(DesignAtEnd {
                value,
                k2: found.k2,
                c2: found.c2,
                a_v: found.response.vibration_total_value(),
                modelled_design_a_v: expected_a_v(&changed, road_class, design.k2, design.c2)?,
            })
        };
        Ok(DesignSwing {
            name: assumption.name.to_string(),
            unit: assumption.unit.to_string(),
            nominal,
            reason: assumption.reason.to_string(),
            at_low: at(low)?,
            at_high: at(high)?,
        })
    };
    // One thread per assumption; each search is deterministic.
    let swings = crate::in_threads::one_thread_each(&ASSUMPTIONS, swing, || {
        ExpectedDesignError::Optimisation("a search thread panicked".into())
    })?;
    let found = redesign_from(model, road_class, bounds, limits, [design.k2, design.c2])?;
    let again = DesignAtEnd {
        value: f64::NAN,
        k2: found.k2,
        c2: found.c2,
        a_v: found.response.vibration_total_value(),
        modelled_design_a_v: design.response.vibration_total_value(),
    };
    let warnings = warnings(&again, &swings);
    Ok(DesignSensitivity {
        k2: design.k2,
        c2: design.c2,
        a_v: design.response.vibration_total_value(),
        again,
        swings,
        warnings,
    })
}

/// One value of a design (k2 or c2).
type DesignValue = fn(&DesignAtEnd) -> f64;

/// Every design value one assumption moves by more than [`WARNING_SHARE`] from `again`, with
/// what the design as modelled loses there.
fn warnings(again: &DesignAtEnd, swings: &[DesignSwing]) -> Vec<String> {
    let mut warnings = Vec::new();
    for swing in swings {
        let mut moved = Vec::new();
        let values: [(&str, f64, DesignValue); 2] = [
            ("k2", again.k2, |end| end.k2),
            ("c2", again.c2, |end| end.c2),
        ];
        for (label, nominal, value) in values {
            let largest = [&swing.at_low, &swing.at_high]
                .iter()
                .map(|end| (value(end) / nominal - 1.0).abs())
                .fold(0.0, f64::max);
            if largest > WARNING_SHARE {
                moved.push(format!(
                    "the best {label} by up to {:.0} %",
                    100.0 * largest
                ));
            }
        }
        if !moved.is_empty() {
            let loss = [&swing.at_low, &swing.at_high]
                .iter()
                .map(|end| end.modelled_design_a_v / end.a_v - 1.0)
                .fold(0.0, f64::max);
            warnings.push(format!(
                "{} over {}–{} {} moves {}; the design as modelled then gives at most {:.1} % more a_v than the best design there",
                swing.name,
                number(swing.at_low.value),
                number(swing.at_high.value),
                swing.unit,
                moved.join(" and "),
                100.0 * loss
            ));
        }
    }
    warnings
}

fn number(value: f64) -> String {
    harness_core::number_format::significant(value, 3)
}

impl DesignSensitivity {
    /// The table (Markdown): per assumption and end, the design found again and what the
    /// design as modelled gives there.
    pub fn markdown(&self) -> String {
        let mut text = format!(
            "The weight of each assumption on the seat's design: at each end of its range (the \
             others at their values) the design found again on expected values (a compass \
             search from the design as modelled, k2 {} N/m and c2 {} N·s/m, expected a_v {} \
             m/s², under the same limits; its first row the same search on the machine as \
             modelled), and the expected a_v there of the design as modelled. A warning \
             names a best k2 or c2 that moves by more than {:.0} % from the first row's.\n\n\
             | assumption | end | value | best k2 (N/m) | best c2 (N·s/m) | its a_v (m/s²) | a_v of the design as modelled (m/s²) |\n\
             |---|---|---|---|---|---|---|\n\
             | as modelled | — | — | {} | {} | {} | {} |\n",
            number(self.k2),
            number(self.c2),
            number(self.a_v),
            100.0 * WARNING_SHARE,
            number(self.again.k2),
            number(self.again.c2),
            number(self.again.a_v),
            number(self.a_v)
        );
        for swing in &self.swings {
            for (end, at) in [("low", &swing.at_low), ("high", &swing.at_high)] {
                let _ = writeln!(
                    text,
                    "| {} | {end} | {} {} | {} | {} | {} | {} |",
                    swing.name,
                    number(at.value),
                    swing.unit,
                    number(at.k2),
                    number(at.c2),
                    number(at.a_v),
                    number(at.modelled_design_a_v),
                );
            }
        }
        if !self.warnings.is_empty() {
            text.push('\n');
            for warning in &self.warnings {
                let _ = writeln!(text, "- warning: {warning}.");
            }
        }
        text
    }
}
