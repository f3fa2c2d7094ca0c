//! The weight of each assumption: how far the answers a user acts on move when a parameter
//! nobody measured for this machine moves over its plausible range.
//!
//! The half-car rests on figures the paper does not give: the seat's height above the pitch
//! axis hs, the tyres' contact length Lc, the frame's pitch inertia I1, the tyres' stiffness
//! kt and damping ct. For each, at the low and the high end of a stated range (the others at
//! their values), this recomputes the speed guidance (the highest speed below the EU action
//! values, the lower of A(8)'s and the VDV's) on classes C, D and E, and the expected a_w,z,
//! 1.4·a_w,x and A(8) at the model's speed on class E. The ranges are engineering judgement,
//! each with its reason; they are not measured, and a field calibration narrows them.

use std::fmt::Write;

use harness_core::plot::{Chart, Figure, Series};
use serde::Serialize;

use crate::guidance::{guidance, GuidanceError, GuidanceSettings};
use crate::model::PaperModel;
use crate::road_response::road_response;

/// A swing larger than this share of the answer is warned of.
pub const WARNING_SHARE: f64 = 0.2;

/// The classes whose guidance speeds are followed.
pub const CLASSES: [u8; 3] = [3, 4, 5];

/// The class of the expected values at the model's speed.
pub const DESIGN_CLASS: u8 = 5;

/// An assumed parameter and its plausible range.
#[derive(Debug, Clone, Copy)]
pub struct Assumption {
    pub name: &'static str,
    pub unit: &'static str,
    /// The range's ends, as factors of the model's value or as values.
    pub range: Range,
    /// Why this range.
    pub reason: &'static str,
}

#[derive(Debug, Clone, Copy)]
pub enum Range {
    Values(f64, f64),
    Factors(f64, f64),
}

/// The assumptions and their ranges.
pub const ASSUMPTIONS: [Assumption; 5] = [
    Assumption {
        name: "hs",
        unit: "m",
        range: Range::Values(0.4, 1.5),
        reason: "the seat's height above the frame's pitch axis, m: from a low tractor-like \
                 platform to a harvester's raised one; the paper gives none",
    },
    Assumption {
        name: "Lc",
        unit: "m",
        range: Range::Values(0.15, 0.35),
        reason: "the tyres' contact length, m: a small implement tyre at high pressure to a \
                 large one at low pressure (the IRI's 0.25 m for a car between)",
    },
    Assumption {
        name: "I1",
        unit: "kg·m²",
        range: Range::Factors(0.7, 1.3),
        reason: "the frame's pitch inertia, ±30 %: estimated from its mass and length, not \
                 measured",
    },
    Assumption {
        name: "kt",
        unit: "N/m",
        range: Range::Factors(0.7, 1.3),
        reason: "both tyres' radial stiffness, ±30 %: the spread over inflation pressures of \
                 one agricultural tyre",
    },
    Assumption {
        name: "ct",
        unit: "N·s/m",
        range: Range::Factors(0.5, 2.0),
        reason: "both tyres' damping, ×0.5 to ×2: rarely measured for agricultural tyres",
    },
];

/// The answers at one setting of the assumptions.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Answers {
    /// The highest speed below the action values on each of [`CLASSES`], m/s (`None`: even
    /// the lowest speed exceeds them).
    pub speeds: Vec<Option<f64>>,
    /// At the model's speed on [`DESIGN_CLASS`]: a_w,z, 1.4·a_w,x and A(8) for the hours,
    /// m/s².
    pub a_w_z: f64,
    pub k_a_w_x: f64,
    pub a8: f64,
}

/// One assumption's swing.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Swing {
    pub name: String,
    pub unit: String,
    pub nominal: f64,
    pub low: f64,
    pub high: f64,
    pub reason: String,
    pub at_low: Answers,
    pub at_high: Answers,
}

/// The sensitivity of the answers to every assumption.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sensitivity {
    pub hours: f64,
    pub speed: f64,
    pub nominal: Answers,
    pub swings: Vec<Swing>,
    /// The answers one assumption moves by more than [`WARNING_SHARE`], in words.
    pub warnings: Vec<String>,
}

fn value_of(model: &PaperModel, name: &str) -> f64 {
    let terms = model.half_car.expect("checked by the caller");
    match name {
        "hs" => terms.hs,
        "Lc" => terms.lc,
        "I1" => model.i1,
        "kt" => terms.kt1,
        "ct" => terms.ct1,
        _ => f64::NAN,
    }
}

/// `assumption`'s value in `model` and the ends of its range: (nominal, low, high); `None`
/// for a model without the half-car.
pub fn assumption_range(model: &PaperModel, assumption: &Assumption) -> Option<(f64, f64, f64)> {
    model.half_car?;
    let value = value_of(model, assumption.name);
    let (low, high) = match assumption.range {
        Range::Values(low, high) => (low, high),
        Range::Factors(low, high) => (low * value, high * value),
    };
    Some((value, low, high))
}

/// `model` with assumption `name` set to `value` (kt and ct: both tyres by the same factor).
pub fn with_value(model: &PaperModel, name: &str, value: f64) -> PaperModel {
    let mut changed = *model;
    let terms = changed.half_car.as_mut().expect("checked by the caller");
    match name {
        "hs" => terms.hs = value,
        "Lc" => terms.lc = value,
        "I1" => changed.i1 = value,
        "kt" => {
            let factor = value / terms.kt1;
            terms.kt1 = value;
            terms.kt2 *= factor;
        }
        "ct" => {
            let factor = value / terms.ct1;
            terms.ct1 = value;
            terms.ct2 *= factor;
        }
        _ => {}
    }
    changed
}

fn answers(model: &PaperModel, settings: &GuidanceSettings) -> Result<Answers, GuidanceError> {
    let classes = guidance(model, settings)?;
    let speeds = CLASSES
        .iter()
        .map(|&class| classes[usize::from(class) - 1].below_action.speed)
        .collect();
    let response = road_response(model, DESIGN_CLASS, model.v)
        .ok_or_else(|| GuidanceError::Settings(format!("speed {} m/s", model.v)))?;
    Ok(Answers {
        speeds,
        a_w_z: response.a_w_z,
        k_a_w_x: 1.4 * response.a_w_x,
        a8: response.a8(settings.hours),
    })
}

/// How far each assumption moves the answers for `settings`.
pub fn sensitivity(
    model: &PaperModel,
    settings: &GuidanceSettings,
) -> Result<Sensitivity, GuidanceError> {
    if model.half_car.is_none() {
        return Err(GuidanceError::NotHalfCar);
    }
    let nominal = answers(model, settings)?;
    // One thread per assumption: each answer is computed alone.
    let swings = crate::in_threads::one_thread_each(
        &ASSUMPTIONS,
        |assumption| -> Result<Swing, GuidanceError> {
            let (value, low, high) =
                assumption_range(model, assumption).ok_or(GuidanceError::NotHalfCar)?;
            Ok(Swing {
                name: assumption.name.to_string(),
                unit: assumption.unit.to_string(),
                nominal: value,
                low,
                high,
                reason: assumption.reason.to_string(),
                at_low: answers(&with_value(model, assumption.name, low), settings)?,
                at_high: answers(&with_value(model, assumption.name, high), settings)?,
            })
        },
        || GuidanceError::Settings("a sensitivity thread panicked".into()),
    )?;
    let warnings = warnings(&nominal, &swings);
    Ok(Sensitivity {
        hours: settings.hours,
        speed: model.v,
        nominal,
        swings,
        warnings,
    })
}

/// The relative change from `nominal` to `value`, when both exist and `nominal` is not 0.
fn change(nominal: Option<f64>, value: Option<f64>) -> Option<f64> {
    match (nominal, value) {
        (Some(nominal), Some(value)) if nominal != 0.0 => Some(value / nominal - 1.0),
        _ => None,
    }
}

/// One answer of [`Answers`] that is always there.
type Measure = fn(&Answers) -> f64;

/// Every answer one assumption moves by more than [`WARNING_SHARE`] of it.
fn warnings(nominal: &Answers, swings: &[Swing]) -> Vec<String> {
    let mut warnings = Vec::new();
    for swing in swings {
        let mut moved = Vec::new();
        for (index, class) in CLASSES.iter().enumerate() {
            let extremes = [&swing.at_low, &swing.at_high]
                .map(|answers| change(nominal.speeds[index], answers.speeds[index]));
            if let Some(largest) = extremes
                .iter()
                .flatten()
                .map(|share| share.abs())
                .reduce(f64::max)
                .filter(|share| *share > WARNING_SHARE)
            {
                moved.push(format!(
                    "the class {} speed by up to {:.0} %",
                    crate::road_response::class_letter(*class),
                    100.0 * largest
                ));
            }
        }
        let measures: [(&str, Measure); 2] = [
            ("a_w,z", |answers| answers.a_w_z),
            ("A(8)", |answers| answers.a8),
        ];
        for (label, value) in measures {
            let largest = [&swing.at_low, &swing.at_high]
                .iter()
                .filter_map(|answers| change(Some(value(nominal)), Some(value(answers))))
                .map(f64::abs)
                .fold(0.0, f64::max);
            if largest > WARNING_SHARE {
                moved.push(format!("{label} by up to {:.0} %", 100.0 * largest));
            }
        }
        if !moved.is_empty() {
            warnings.push(format!(
                "{} over {}–{} {} moves {}",
                swing.name,
                number(swing.low),
                number(swing.high),
                swing.unit,
                moved.join(", ")
            ));
        }
    }
    warnings
}

/// A value at three significant digits.
fn number(value: f64) -> String {
    harness_core::number_format::significant(value, 3)
}

fn speed_text(speed: Option<f64>) -> String {
    speed.map_or("none".to_string(), |speed| format!("{speed:.2}"))
}

impl Sensitivity {
    /// The table (Markdown): per assumption its range, and each answer at both ends.
    pub fn markdown(&self) -> String {
        let classes: Vec<String> = CLASSES
            .iter()
            .map(|class| crate::road_response::class_letter(*class).to_string())
            .collect();
        let mut text = format!(
            "The weight of each assumption: the answers at each end of its range, the others at \
             their values ({} h a day; the speed guidance's highest speed below the EU action \
             values, m/s, on classes {}; a_w,z, 1.4·a_w,x and A(8), m/s², at {} m/s on class \
             {}). The ranges are engineering judgement, not measurements.\n\n",
            self.hours,
            classes.join(", "),
            number(self.speed),
            crate::road_response::class_letter(DESIGN_CLASS)
        );
        let speed_headers: String = classes
            .iter()
            .map(|class| format!(" speed on {class} |"))
            .collect();
        let _ = writeln!(
            text,
            "| assumption | value |{speed_headers} a_w,z | 1.4·a_w,x | A(8) | why this range |"
        );
        let _ = writeln!(
            text,
            "|---|---|{}---|---|---|---|",
            "---|".repeat(CLASSES.len())
        );
        let row = |label: String, answers: &Answers, reason: &str| {
            let speeds: String = answers
                .speeds
                .iter()
                .map(|speed| format!(" {} |", speed_text(*speed)))
                .collect();
            format!(
                "| {label} |{speeds} {:.3} | {:.3} | {:.3} | {reason} |",
                answers.a_w_z, answers.k_a_w_x, answers.a8
            )
        };
        let _ = writeln!(text, "{}", row("as modelled | –".into(), &self.nominal, ""));
        for swing in &self.swings {
            for (end, value, answers, reason) in [
                ("low", swing.low, &swing.at_low, swing.reason.as_str()),
                ("high", swing.high, &swing.at_high, ""),
            ] {
                let label = format!(
                    "{} {end} | {} {} (as modelled {})",
                    swing.name,
                    number(value),
                    swing.unit,
                    number(swing.nominal)
                );
                let _ = writeln!(text, "{}", row(label, answers, reason));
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

    /// The tornado figure: per assumption, the change of each answer at the low and the high
    /// end of its range, %, one panel per answer.
    pub fn figure(&self) -> Figure {
        let categories: Vec<f64> = (0..self.swings.len()).map(|index| index as f64).collect();
        let ticks: Vec<(f64, String)> = self
            .swings
            .iter()
            .enumerate()
            .map(|(index, swing)| {
                (
                    index as f64,
                    format!(
                        "{} {}–{} {}",
                        swing.name,
                        number(swing.low),
                        number(swing.high),
                        swing.unit
                    ),
                )
            })
            .collect();
        let panel = |title: String, value: &dyn Fn(&Answers) -> Option<f64>| {
            let nominal = value(&self.nominal);
            let series = [("low end", -0.38), ("high end", 0.02)]
                .into_iter()
                .enumerate()
                .map(|(end, (label, offset))| {
                    // A bar where the answer exists at both the nominal and this end (a
                    // speed can be none); its band beside its category's other bar.
                    let (bands, values): (Vec<(f64, f64)>, Vec<f64>) = self
                        .swings
                        .iter()
                        .zip(&categories)
                        .filter_map(|(swing, category)| {
                            let answers = if end == 0 {
                                &swing.at_low
                            } else {
                                &swing.at_high
                            };
                            let share = change(nominal, value(answers))?;
                            Some(((category + offset, category + offset + 0.36), 100.0 * share))
                        })
                        .unzip();
                    Series::bars(label, bands, values)
                })
                .collect();
            Chart {
                title,
                x_label: "assumption and its range".into(),
                y_label: "change from the answer as modelled (%)".into(),
                series,
                x_ticks: ticks.clone(),
                x_range: Some((-0.5, self.swings.len() as f64 - 0.5)),
                ..Chart::default()
            }
        };
        let mut charts: Vec<Chart> = CLASSES
            .iter()
            .enumerate()
            .map(|(index, class)| {
                panel(
                    format!(
                        "Highest speed below the EU action values, class {}",
                        crate::road_response::class_letter(*class)
                    ),
                    &move |answers: &Answers| answers.speeds[index],
                )
            })
            .collect();
        charts.push(panel(
            format!(
                "A(8) at {} m/s on class {}",
                number(self.speed),
                crate::road_response::class_letter(DESIGN_CLASS)
            ),
            &|answers: &Answers| Some(answers.a8),
        ));
        Figure {
            charts,
            width: 1100,
            height: 1200,
        }
    }
}
