//! Speed guidance for the operator, the paper's "reduce speed on rough terrain" made a
//! number: for a seat design, the hours a day spent riding and the day's other tasks, the
//! daily exposure A(8) and VDV expected at each speed on each ISO 8608 class, and the highest
//! speed that keeps A(8) below the EU action value and below the limit value.
//!
//! The expected values come from the half-car's frequency-domain response
//! ([`crate::road_response`]); the response scales with the road's roughness, so one
//! response per speed serves every class (a_w grows by 2 per class). Other tasks add their
//! partial exposures: A(8) = √(Σ (k·a_w)ᵢ² Tᵢ / 8 h), VDV = (Σ VDVᵢ⁴)^¼ with each VDV of a
//! Gaussian ride (3·(k·a_w)⁴·T)^¼. A speed where a tyre is expected off the road more than
//! 1 % of the time is flagged: there the linear response no longer holds.

use std::fmt::Write;

use harness_core::iso2631::{EU_ACTION_VALUE_A8, EU_LIMIT_VALUE_A8};
use harness_core::plot::{Chart, Figure, Series};
use serde::Serialize;

use crate::model::PaperModel;
use crate::road_response::{class_letter, RoadResponse, RoadSpectrum};

/// The fraction of the time off the road above which a speed is flagged.
pub const CONTACT_LOSS_FLAG: f64 = 0.01;

/// Another task of the working day: its dominant k·a_w (m/s²) and its hours.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Task {
    pub a_w: f64,
    pub hours: f64,
}

/// What the guidance is for.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GuidanceSettings {
    /// Hours a day of riding at the speed.
    pub hours: f64,
    pub other_tasks: Vec<Task>,
    /// The speeds, ascending, m/s.
    pub speeds: Vec<f64>,
}

/// One speed on one class.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpeedPoint {
    pub speed: f64,
    pub a_w_x: f64,
    pub a_w_z: f64,
    /// The day's A(8) and VDV, the other tasks included.
    pub a8: f64,
    pub vdv: f64,
    /// The larger tyre's expected fraction of the time off the road.
    pub contact_loss: f64,
}

/// One ISO 8608 class.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClassGuidance {
    pub road_class: u8,
    pub letter: char,
    pub points: Vec<SpeedPoint>,
    /// The highest speed at which A(8) stays below the action value (0.5 m/s²), and below the
    /// limit value (1.15 m/s²), interpolated between the speeds; `None` when even the lowest
    /// speed exceeds it, the highest speed when none does.
    pub below_action: Option<f64>,
    pub below_limit: Option<f64>,
    /// The lowest speed flagged for loss of tyre contact, if any.
    pub contact_lost_from: Option<f64>,
}

#[derive(Debug, thiserror::Error)]
pub enum GuidanceError {
    #[error("speed guidance needs the half-car model (--set model=half_car)")]
    NotHalfCar,
    #[error("{0}")]
    Settings(String),
}

/// The guidance for classes A–H.
pub fn guidance(
    model: &PaperModel,
    settings: &GuidanceSettings,
) -> Result<Vec<ClassGuidance>, GuidanceError> {
    let terms = model.half_car.ok_or(GuidanceError::NotHalfCar)?;
    check(settings)?;
    // Class A's response at each speed; class c's is 2^(c−1) times it.
    let responses: Vec<RoadResponse> = settings
        .speeds
        .iter()
        .map(|&speed| {
            RoadSpectrum::new(1, speed, terms.lc)
                .and_then(|spectrum| spectrum.response(model))
                .ok_or_else(|| GuidanceError::Settings(format!("speed {speed} m/s")))
        })
        .collect::<Result<_, _>>()?;
    let other_a8_square: f64 = settings
        .other_tasks
        .iter()
        .map(|task| task.a_w * task.a_w * task.hours / 8.0)
        .sum();
    let other_vdv_fourth: f64 = settings
        .other_tasks
        .iter()
        .map(|task| 3.0 * task.a_w.powi(4) * task.hours * 3600.0)
        .sum();
    Ok((1..=8u8)
        .map(|road_class| {
            let scale = 2f64.powi(i32::from(road_class) - 1);
            let points: Vec<SpeedPoint> = responses
                .iter()
                .map(|response| {
                    let scaled = response.scaled(scale);
                    let ride_a8 = scaled.a8(settings.hours);
                    let ride_vdv = scaled.vdv(settings.hours);
                    SpeedPoint {
                        speed: response.speed,
                        a_w_x: scaled.a_w_x,
                        a_w_z: scaled.a_w_z,
                        a8: (ride_a8 * ride_a8 + other_a8_square).sqrt(),
                        vdv: (ride_vdv.powi(4) + other_vdv_fourth).powf(0.25),
                        contact_loss: scaled.largest_contact_loss(),
                    }
                })
                .collect();
            ClassGuidance {
                road_class,
                letter: class_letter(road_class),
                below_action: highest_speed_below(&points, EU_ACTION_VALUE_A8),
                below_limit: highest_speed_below(&points, EU_LIMIT_VALUE_A8),
                contact_lost_from: points
                    .iter()
                    .find(|point| point.contact_loss > CONTACT_LOSS_FLAG)
                    .map(|point| point.speed),
                points,
            }
        })
        .collect())
}

fn check(settings: &GuidanceSettings) -> Result<(), GuidanceError> {
    let bad = |text: String| Err(GuidanceError::Settings(text));
    if !(settings.hours > 0.0 && settings.hours <= 24.0) {
        return bad(format!(
            "--hours {} must be more than 0 and at most 24",
            settings.hours
        ));
    }
    let day: f64 = settings.hours
        + settings
            .other_tasks
            .iter()
            .map(|task| task.hours)
            .sum::<f64>();
    if day > 24.0 {
        return bad(format!("the day's tasks add up to {day} h, more than 24"));
    }
    for task in &settings.other_tasks {
        if !(task.a_w >= 0.0 && task.a_w.is_finite() && task.hours >= 0.0) {
            return bad(format!("a task needs a_w ≥ 0 and hours ≥ 0, not {task:?}"));
        }
    }
    let speeds = &settings.speeds;
    if speeds.is_empty()
        || speeds
            .iter()
            .any(|speed| !(*speed > 0.0 && speed.is_finite()))
        || speeds.windows(2).any(|pair| pair[1] <= pair[0])
    {
        return bad("the speeds must be positive and ascending".into());
    }
    Ok(())
}

/// The highest speed up to which A(8) stays below `value`: the crossing interpolated between
/// the last speed below and the first above.
fn highest_speed_below(points: &[SpeedPoint], value: f64) -> Option<f64> {
    let first_above = points.iter().position(|point| point.a8 >= value);
    match first_above {
        None => points.last().map(|point| point.speed),
        Some(0) => None,
        Some(index) => {
            let (below, above) = (points[index - 1], points[index]);
            let fraction = (value - below.a8) / (above.a8 - below.a8);
            Some(below.speed + fraction * (above.speed - below.speed))
        }
    }
}

/// A speed in m/s and in km/h, as an operator reads it: "1.39 m/s (5.0 km/h)".
fn both_units(speed: f64) -> String {
    format!("{speed:.2} m/s ({:.1} km/h)", 3.6 * speed)
}

fn speed_text(speed: Option<f64>, points: &[SpeedPoint]) -> String {
    match speed {
        None => format!("none (≥ {} exceeds)", both_units(points[0].speed)),
        Some(speed) if Some(speed) == points.last().map(|point| point.speed) => {
            format!("≥ {} (all)", both_units(speed))
        }
        Some(speed) => both_units(speed),
    }
}

/// The summary table (Markdown): per class, the two highest speeds and where tyres leave
/// the road.
pub fn markdown_table(classes: &[ClassGuidance], settings: &GuidanceSettings) -> String {
    let mut text = format!(
        "Speed guidance: {} h a day of riding{}; A(8) and VDV expected (ISO 8608 roads, \
         frequency domain)\n\n",
        settings.hours,
        if settings.other_tasks.is_empty() {
            String::new()
        } else {
            format!(", with {} other task(s)", settings.other_tasks.len())
        }
    );
    text.push_str(
        "| class | highest speed, A(8) < 0.5 m/s² | highest speed, A(8) < 1.15 m/s² | tyres leave the road from |\n|---|---|---|---|\n",
    );
    for class in classes {
        let _ = writeln!(
            text,
            "| {} | {} | {} | {} |",
            class.letter,
            speed_text(class.below_action, &class.points),
            speed_text(class.below_limit, &class.points),
            class.contact_lost_from.map_or("-".to_string(), both_units)
        );
    }
    text
}

/// Every point, one row per class and speed (CSV).
pub fn csv(classes: &[ClassGuidance]) -> String {
    let mut text = String::from(
        "class,speed_m_s,a_w_x_m_s2,a_w_z_m_s2,a8_m_s2,vdv_m_s1_75,contact_loss_fraction\n",
    );
    for class in classes {
        for point in &class.points {
            let _ = writeln!(
                text,
                "{},{},{},{},{},{},{}",
                class.letter,
                point.speed,
                point.a_w_x,
                point.a_w_z,
                point.a8,
                point.vdv,
                point.contact_loss
            );
        }
    }
    text
}

/// A(8) against speed, one line per class, with the action and the limit values.
pub fn figure(classes: &[ClassGuidance], settings: &GuidanceSettings) -> Figure {
    // Speeds in km/h, as an operator reads them (the x label gives the factor to m/s).
    let in_km_h = |speed: f64| speed * 3.6;
    let speeds: Vec<f64> = settings
        .speeds
        .iter()
        .map(|&speed| in_km_h(speed))
        .collect();
    let mut series: Vec<Series> = classes
        .iter()
        .map(|class| {
            Series::new(
                format!("class {}", class.letter),
                class
                    .points
                    .iter()
                    .map(|point| in_km_h(point.speed))
                    .collect(),
                class.points.iter().map(|point| point.a8).collect(),
            )
        })
        .collect();
    series.push(Series::reference(
        "EU action value 0.5 m/s²",
        speeds.clone(),
        EU_ACTION_VALUE_A8,
    ));
    series.push(Series::reference(
        "EU limit value 1.15 m/s²",
        speeds,
        EU_LIMIT_VALUE_A8,
    ));
    Figure {
        charts: vec![Chart {
            title: format!(
                "Daily exposure A(8) against speed, {} h a day of riding, ISO 8608 classes A–H",
                settings.hours
            ),
            x_label: "travelling speed V (km/h; 3.6 km/h = 1 m/s)".into(),
            y_label: "A(8) (m/s²)".into(),
            series,
            log_y: true,
            ..Chart::default()
        }],
        width: 1100,
        height: 700,
    }
}
