//! Speed guidance for the operator, the paper's "reduce speed on rough terrain" made a
//! number: for a seat design, the hours a day spent riding and the day's other tasks, the
//! daily exposure A(8) and VDV expected at each speed on each ISO 8608 class, and the highest
//! speed that keeps each below its EU action value and below its limit value (Directive
//! 2002/44/EC lets a member state use either measure): the lower of the two is the speed.
//!
//! The expected values come from the half-car's frequency-domain response
//! ([`crate::road_response`]); the response scales with the road's roughness, so one
//! response per speed serves every class (a_w grows by 2 per class). The day combines per
//! axis as `assess --task` does: A_j(8) = √(Σ (k_j·a_wj)²·T_i / 8 h) and
//! VDV_j = (Σ κ_i·(k_j·a_wj)⁴·T_i)^¼, each the highest over the axes. The ride's kurtosis κ
//! is 3 (E[a⁴] = 3·a_w⁴): the half-car is linear and the ISO 8608 road Gaussian, so its seat
//! acceleration is Gaussian and the VDV exact for the model; `kurtosis` allows for the shocks
//! of a real ride (VDV grows by (κ/3)^¼). A task given by one dominant k·a_w counts on every
//! axis, an upper bound; a measured task (`assess --json`) brings its own dose rate. A speed where a tyre is expected off the road more than 1 % of the
//! time is flagged: there the linear response no longer holds.

use std::fmt::Write;

use harness_core::iso2631::{
    EU_ACTION_VALUE_A8, EU_ACTION_VALUE_VDV, EU_LIMIT_VALUE_A8, EU_LIMIT_VALUE_VDV,
};
use harness_core::plot::{Chart, Figure, Series};
use serde::Serialize;

use crate::model::PaperModel;
use crate::road_response::{class_letter, RoadResponse, RoadSpectrum};

/// The fraction of the time off the road above which a speed is flagged.
pub const CONTACT_LOSS_FLAG: f64 = 0.01;

/// Another task of the working day: its k·a_w per axis (x, y, z; m/s²), its hours, and its
/// dose rate per axis when it was measured (else its VDV is a Gaussian ride's).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Task {
    pub k_a_w: [f64; 3],
    pub hours: f64,
    /// (k·VDV)⁴ per hour of the task, per axis, (m/s^1.75)⁴/h: a measured record's own.
    pub vdv_fourth_per_hour: Option<[f64; 3]>,
}

impl Task {
    /// A task known by its dominant k·a_w alone: counted on every axis (an upper bound).
    pub fn dominant(k_a_w: f64, hours: f64) -> Task {
        Task {
            k_a_w: [k_a_w; 3],
            hours,
            vdv_fourth_per_hour: None,
        }
    }

    /// A task known by its measured a_w per axis: k = 1.4 for x and y, 1 for z.
    pub fn per_axis(a_w: [f64; 3], hours: f64) -> Task {
        Task {
            k_a_w: [1.4 * a_w[0], 1.4 * a_w[1], a_w[2]],
            hours,
            vdv_fourth_per_hour: None,
        }
    }

    /// A task as `assess --json` reports a record: per axis its k·a_w and its exposure VDV
    /// k·VDV for `hours` (the record's own fourth powers, shocks and all).
    pub fn measured(k_a_w: [f64; 3], vdv_exposure: [f64; 3], hours: f64) -> Task {
        Task {
            k_a_w,
            hours,
            vdv_fourth_per_hour: Some(vdv_exposure.map(|vdv| vdv.powi(4) / hours)),
        }
    }

    /// The task's (k·VDV)⁴ on axis `axis` (0, 1, 2 for x, y, z) for its hours.
    fn vdv_fourth(&self, axis: usize) -> f64 {
        match self.vdv_fourth_per_hour {
            Some(rate) => rate[axis] * self.hours,
            None => GAUSSIAN_KURTOSIS * self.k_a_w[axis].powi(4) * self.hours * 3600.0,
        }
    }
}

/// The daily measure a speed is limited by.
pub use harness_core::assess::verdicts::Measure;

/// The highest speed below a pair of values (A(8)'s and the VDV's action values, say), and
/// the measure that sets it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpeedLimit {
    /// The lower of the two speeds; `None` when even the lowest speed exceeds a value.
    pub speed: Option<f64>,
    pub set_by: Measure,
    /// Each measure's own highest speed.
    pub by_a8: Option<f64>,
    pub by_vdv: Option<f64>,
}

/// What the guidance is for.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GuidanceSettings {
    /// Hours a day of riding at the speed.
    pub hours: f64,
    pub other_tasks: Vec<Task>,
    /// The speeds, ascending, m/s.
    pub speeds: Vec<f64>,
    /// The ride's kurtosis E[a⁴]/a_w⁴ for its VDV: 3 for the model's Gaussian ride, more for
    /// a ride with shocks.
    pub kurtosis: f64,
}

/// The model's ride is Gaussian: E[a⁴] = 3·a_w⁴.
pub const GAUSSIAN_KURTOSIS: f64 = 3.0;

/// One speed on one class.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpeedPoint {
    pub speed: f64,
    pub a_w_x: f64,
    /// The lateral axis's (zero for the half-car, which does not roll), m/s².
    pub a_w_y: f64,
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
    /// The highest speed at which A(8) and the VDV stay below their action values (0.5 m/s²,
    /// 9.1 m/s^1.75), and below their limit values (1.15 m/s², 21 m/s^1.75), each
    /// interpolated between the speeds, with the measure that sets it; a speed is `None`
    /// when even the lowest speed exceeds it, the highest speed when none does.
    pub below_action: SpeedLimit,
    pub below_limit: SpeedLimit,
    /// The lowest speed flagged for loss of tyre contact, if any.
    pub contact_lost_from: Option<f64>,
}

#[derive(Debug, thiserror::Error)]
pub enum GuidanceError {
    #[error("speed guidance needs a model on a road (--set model=half_car or model=full_vehicle)")]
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
    // The other tasks' share of each axis's A(8)² and VDV⁴.
    let others: Vec<[f64; 2]> = (0..3)
        .map(|axis| {
            settings
                .other_tasks
                .iter()
                .fold([0.0, 0.0], |[a8, vdv], task| {
                    let level = task.k_a_w[axis];
                    [
                        a8 + level * level * task.hours / 8.0,
                        vdv + task.vdv_fourth(axis),
                    ]
                })
        })
        .collect();
    let ride_seconds = settings.hours * 3600.0;
    Ok((1..=8u8)
        .map(|road_class| {
            let scale = 2f64.powi(i32::from(road_class) - 1);
            let points: Vec<SpeedPoint> = responses
                .iter()
                .map(|response| {
                    let scaled = response.scaled(scale);
                    // The ride's k·a_w per axis (the half-car has no lateral motion).
                    let ride = [1.4 * scaled.a_w_x, 1.4 * scaled.a_w_y, scaled.a_w_z];
                    let (mut a8, mut vdv) = (0.0f64, 0.0f64);
                    for axis in 0..3 {
                        let a8_square = ride[axis].powi(2) * settings.hours / 8.0 + others[axis][0];
                        let vdv_fourth =
                            settings.kurtosis * ride[axis].powi(4) * ride_seconds + others[axis][1];
                        a8 = a8.max(a8_square.sqrt());
                        vdv = vdv.max(vdv_fourth.powf(0.25));
                    }
                    SpeedPoint {
                        speed: response.speed,
                        a_w_x: scaled.a_w_x,
                        a_w_y: scaled.a_w_y,
                        a_w_z: scaled.a_w_z,
                        a8,
                        vdv,
                        contact_loss: scaled.largest_contact_loss(),
                    }
                })
                .collect();
            ClassGuidance {
                road_class,
                letter: class_letter(road_class),
                below_action: speed_limit(&points, EU_ACTION_VALUE_A8, EU_ACTION_VALUE_VDV),
                below_limit: speed_limit(&points, EU_LIMIT_VALUE_A8, EU_LIMIT_VALUE_VDV),
                contact_lost_from: points
                    .iter()
                    .find(|point| point.contact_loss > CONTACT_LOSS_FLAG)
                    .map(|point| point.speed),
                points,
            }
        })
        .collect())
}

/// The highest speed keeping A(8) below `a8` and the VDV below `vdv`, and which sets it.
fn speed_limit(points: &[SpeedPoint], a8: f64, vdv: f64) -> SpeedLimit {
    let by_a8 = highest_speed_below(points, a8, |point| point.a8);
    let by_vdv = highest_speed_below(points, vdv, |point| point.vdv);
    let (speed, set_by) = match (by_a8, by_vdv) {
        (Some(a8), Some(vdv)) if vdv < a8 => (Some(vdv), Measure::Vdv),
        (Some(_), None) => (None, Measure::Vdv),
        (None, _) => (None, Measure::A8),
        (a8, _) => (a8, Measure::A8),
    };
    SpeedLimit {
        speed,
        set_by,
        by_a8,
        by_vdv,
    }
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
        let finite = |values: &[f64; 3]| values.iter().all(|v| *v >= 0.0 && v.is_finite());
        if !(finite(&task.k_a_w)
            && task.vdv_fourth_per_hour.as_ref().is_none_or(finite)
            && task.hours >= 0.0)
        {
            return bad(format!("a task needs a_w ≥ 0 and hours ≥ 0, not {task:?}"));
        }
    }
    if !(settings.kurtosis >= 1.0 && settings.kurtosis.is_finite()) {
        return bad(format!(
            "--kurtosis {} must be at least 1 (3 for a Gaussian ride)",
            settings.kurtosis
        ));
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

/// The highest speed up to which `measure` stays below `value`: the crossing interpolated
/// between the last speed below and the first above.
fn highest_speed_below(
    points: &[SpeedPoint],
    value: f64,
    measure: impl Fn(&SpeedPoint) -> f64,
) -> Option<f64> {
    let first_above = points.iter().position(|point| measure(point) >= value);
    match first_above {
        None => points.last().map(|point| point.speed),
        Some(0) => None,
        Some(index) => {
            let (below, above) = (&points[index - 1], &points[index]);
            let fraction = (value - measure(below)) / (measure(above) - measure(below));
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
         frequency domain; the ride's kurtosis {}{}). The speed is the lower of the two \
         measures' (Directive 2002/44/EC lets a member state use either); the measure that \
         sets it is named.\n\n",
        settings.hours,
        if settings.other_tasks.is_empty() {
            String::new()
        } else {
            format!(", with {} other task(s)", settings.other_tasks.len())
        },
        settings.kurtosis,
        if settings.kurtosis == GAUSSIAN_KURTOSIS {
            ", exact for the model's Gaussian ride; a ride with shocks has more, and a higher VDV"
        } else {
            ""
        }
    );
    text.push_str(
        "| class | highest speed below the action values | by A(8) < 0.5 m/s² | by VDV < 9.1 m/s^1.75 | highest speed below the limit values | by A(8) < 1.15 m/s² | by VDV < 21 m/s^1.75 | tyres leave the road from |\n|---|---|---|---|---|---|---|---|\n",
    );
    for class in classes {
        let limited = |limit: &SpeedLimit| {
            let speed = speed_text(limit.speed, &class.points);
            if limit.speed.is_some() && limit.speed < class.points.last().map(|point| point.speed) {
                format!("{speed}, set by {}", limit.set_by.name())
            } else {
                speed
            }
        };
        let _ = writeln!(
            text,
            "| {} | {} | {} | {} | {} | {} | {} | {} |",
            class.letter,
            limited(&class.below_action),
            speed_text(class.below_action.by_a8, &class.points),
            speed_text(class.below_action.by_vdv, &class.points),
            limited(&class.below_limit),
            speed_text(class.below_limit.by_a8, &class.points),
            speed_text(class.below_limit.by_vdv, &class.points),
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

/// A(8) and the VDV against speed, one panel each, one line per class, with the action and
/// the limit values.
pub fn figure(classes: &[ClassGuidance], settings: &GuidanceSettings) -> Figure {
    // Speeds in km/h, as an operator reads them (the x label gives the factor to m/s).
    let in_km_h = |speed: f64| speed * 3.6;
    let speeds: Vec<f64> = settings
        .speeds
        .iter()
        .map(|&speed| in_km_h(speed))
        .collect();
    let panel = |measure: Measure, values: [f64; 2], unit: &str| {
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
                    class
                        .points
                        .iter()
                        .map(|point| match measure {
                            Measure::A8 => point.a8,
                            Measure::Vdv => point.vdv,
                        })
                        .collect(),
                )
            })
            .collect();
        series.push(Series::reference(
            format!("EU action value {} {unit}", values[0]),
            speeds.clone(),
            values[0],
        ));
        series.push(Series::reference(
            format!("EU limit value {} {unit}", values[1]),
            speeds.clone(),
            values[1],
        ));
        Chart {
            title: format!(
                "Daily {} against speed, {} h a day of riding, ISO 8608 classes A–H",
                match measure {
                    Measure::A8 => "exposure A(8)",
                    Measure::Vdv => "vibration dose value VDV",
                },
                settings.hours
            ),
            x_label: "travelling speed V (km/h; 3.6 km/h = 1 m/s)".into(),
            y_label: format!("{} ({unit})", measure.name()),
            series,
            log_y: true,
            ..Chart::default()
        }
    };
    Figure {
        charts: vec![
            panel(Measure::A8, [EU_ACTION_VALUE_A8, EU_LIMIT_VALUE_A8], "m/s²"),
            panel(
                Measure::Vdv,
                [EU_ACTION_VALUE_VDV, EU_LIMIT_VALUE_VDV],
                "m/s^1.75",
            ),
        ],
        width: 1100,
        height: 1100,
    }
}
