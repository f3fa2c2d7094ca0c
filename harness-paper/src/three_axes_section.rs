//! The report's section on the machine in three dimensions: the seat's a_w in x, y and z and
//! A(8) per class and speed for the three models side by side (expected values for the two
//! on a road, the study's run for the paper's), which axis sets the daily exposure, how the
//! seat's height moves it, and what the seat's end-stops do to VDV and MTVV.

use std::collections::BTreeMap;

use harness_core::assess::assessment::{assess, AxisRecord};
use harness_core::fmu::{simulate, Assignment, Experiment, Fmu, FmuError};
use harness_core::iso2631::{Axis, EvaluationOptions, Iso2631Error};
use serde::Serialize;

use crate::model::PaperModel;
use crate::road_response::{class_letter, road_response, RoadResponse};

/// The classes and speeds (m/s) of the side-by-side table.
pub const CLASSES: [u8; 3] = [3, 4, 5];
pub const SPEEDS: [f64; 3] = [0.8, 5.0 / 3.6, 2.0];
/// The seat heights (m) of the height study, on class E at Table II's speed.
pub const SEAT_HEIGHTS: [f64; 3] = [0.5, 1.0, 1.5];
/// The end-stop runs: a soft seat (the semi-active study's passive design) for 60 s on the
/// design road of that study (class E at Table II's speed) and on a road rough enough to
/// reach the stops (class G at 1 m/s).
const END_STOP_SEAT: (f64, f64) = (2000.0, 547.0);
const END_STOP_ROADS: [(u8, f64); 2] = [(5, 5.0 / 3.6), (7, 1.0)];

/// The k·a_w of one axis set, and A(8) for 8 h.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AxisValues {
    pub a_w_x: f64,
    pub a_w_y: f64,
    pub a_w_z: f64,
    pub a8: f64,
    /// The axis whose k·a_w sets A(8).
    pub dominant: char,
}

impl AxisValues {
    fn of(response: &RoadResponse) -> AxisValues {
        AxisValues::new(response.a_w_x, response.a_w_y, response.a_w_z)
    }

    fn new(a_w_x: f64, a_w_y: f64, a_w_z: f64) -> AxisValues {
        let weighted = [(1.4 * a_w_x, 'x'), (1.4 * a_w_y, 'y'), (a_w_z, 'z')];
        let (a8, dominant) =
            weighted.into_iter().fold(
                (0.0, 'z'),
                |best, next| if next.0 > best.0 { next } else { best },
            );
        AxisValues {
            a_w_x,
            a_w_y,
            a_w_z,
            a8,
            dominant,
        }
    }
}

/// One class and speed: the half-car's and the full vehicle's expected values.
#[derive(Debug, Clone, Serialize)]
pub struct ThreeAxesRow {
    pub class: char,
    pub speed: f64,
    pub half_car: AxisValues,
    pub full_vehicle: AxisValues,
}

/// One seat height: the full vehicle's expected values on class E at Table II's speed.
#[derive(Debug, Clone, Serialize)]
pub struct HeightRow {
    pub seat_height: f64,
    pub values: AxisValues,
}

/// A 60 s run of the soft seat with and without its end-stops: z's VDV and MTVV, the largest
/// travel, and the share of the run on the stops.
#[derive(Debug, Clone, Serialize)]
pub struct EndStopRun {
    pub class: char,
    pub speed: f64,
    pub with_stops: bool,
    /// The largest fraction of the run an axle's tyre spent off the road.
    pub contact_loss: f64,
    pub vdv_z: f64,
    pub mtvv_z: f64,
    pub a_w_z: f64,
    pub largest_travel: f64,
    pub time_on_stops: f64,
    /// How many times the seat arrived on a stop.
    pub hits: usize,
}

#[derive(Debug, Clone, Serialize)]
pub struct ThreeAxesSection {
    /// The paper's model (Table II, its terrain forces: no road class), from the study.
    pub paper: AxisValues,
    pub rows: Vec<ThreeAxesRow>,
    pub heights: Vec<HeightRow>,
    pub end_stops: Vec<EndStopRun>,
    pub free_stroke: f64,
    /// The section's tables and sentences, Markdown.
    pub markdown: String,
}

#[derive(Debug, thiserror::Error)]
pub enum ThreeAxesError {
    #[error(transparent)]
    Fmu(#[from] FmuError),
    #[error(transparent)]
    Iso2631(#[from] Iso2631Error),
    #[error("the FMU has not the full vehicle's variables (model = full_vehicle)")]
    NoFullVehicle,
}

fn model_of(fmu: &Fmu, values: &[(&str, f64)]) -> Result<PaperModel, ThreeAxesError> {
    let values: BTreeMap<String, f64> = values
        .iter()
        .map(|(name, value)| (name.to_string(), *value))
        .collect();
    PaperModel::from_values(&fmu.info, &values).ok_or(ThreeAxesError::NoFullVehicle)
}

/// The section, for Table II's seat; `paper_a_w_z` is the study's Table II a_w (m/s²).
pub fn three_axes_section(fmu: &Fmu, paper_a_w_z: f64) -> Result<ThreeAxesSection, ThreeAxesError> {
    let mut rows = Vec::new();
    for road_class in CLASSES {
        for speed in SPEEDS {
            let half = model_of(fmu, &[("model", 2.0), ("V", speed)])?;
            let full = model_of(fmu, &[("model", 3.0), ("V", speed)])?;
            let (Some(half), Some(full)) = (
                road_response(&half, road_class, speed),
                road_response(&full, road_class, speed),
            ) else {
                return Err(ThreeAxesError::NoFullVehicle);
            };
            rows.push(ThreeAxesRow {
                class: class_letter(road_class),
                speed,
                half_car: AxisValues::of(&half),
                full_vehicle: AxisValues::of(&full),
            });
        }
    }
    let table_two_speed = 5.0 / 3.6;
    let mut heights = Vec::new();
    for seat_height in SEAT_HEIGHTS {
        let full = model_of(
            fmu,
            &[("model", 3.0), ("V", table_two_speed), ("hs", seat_height)],
        )?;
        let response =
            road_response(&full, 5, table_two_speed).ok_or(ThreeAxesError::NoFullVehicle)?;
        heights.push(HeightRow {
            seat_height,
            values: AxisValues::of(&response),
        });
    }
    let free_stroke = start_value(fmu, "s_free");
    let mut end_stops = Vec::new();
    for (road_class, speed) in END_STOP_ROADS {
        for with_stops in [true, false] {
            end_stops.push(end_stop_run(
                fmu,
                (road_class, speed),
                with_stops,
                free_stroke,
            )?);
        }
    }
    let mut section = ThreeAxesSection {
        paper: AxisValues::new(0.0, 0.0, paper_a_w_z),
        rows,
        heights,
        end_stops,
        free_stroke,
        markdown: String::new(),
    };
    section.markdown = markdown(&section);
    Ok(section)
}

fn start_value(fmu: &Fmu, name: &str) -> f64 {
    fmu.info
        .variable(name)
        .and_then(|variable| variable.start.as_ref()?.parse().ok())
        .unwrap_or_default()
}

fn end_stop_run(
    fmu: &Fmu,
    (road_class, speed): (u8, f64),
    with_stops: bool,
    free_stroke: f64,
) -> Result<EndStopRun, ThreeAxesError> {
    let (k2, c2) = END_STOP_SEAT;
    let mut settings = vec![
        "model=full_vehicle".to_string(),
        format!("road_class={road_class}"),
        format!("V={speed}"),
        format!("k2={k2}"),
        format!("c2={c2}"),
    ];
    if !with_stops {
        settings.push("k_stop=0".to_string());
    }
    let assignments = settings
        .iter()
        .map(|text| Assignment::parse(&fmu.info, text))
        .collect::<Result<Vec<_>, _>>()?;
    let outputs = [
        "seat_acceleration",
        "seat_travel",
        "seat_end_stop_force",
        "front_contact_loss_fraction",
        "rear_contact_loss_fraction",
    ]
    .map(String::from);
    let experiment = Experiment::new(0.0, 60.0, 0.002)?;
    let trace = simulate(fmu, &assignments, &experiment, &outputs)?;
    let column = |name: &str| trace.column(name).unwrap_or(&[]);
    let records = [AxisRecord {
        axis: Axis::Z,
        source: "seat_acceleration".to_string(),
        samples: column("seat_acceleration"),
        weighting: None,
    }];
    let assessment = assess(&records, 500.0, 8.0, &EvaluationOptions::default())?;
    let z = &assessment.axes["z"];
    let travel = column("seat_travel");
    let beyond: Vec<bool> = travel
        .iter()
        .map(|value| value.abs() > free_stroke)
        .collect();
    let hits = beyond.windows(2).filter(|pair| !pair[0] && pair[1]).count();
    let stop_force = column("seat_end_stop_force");
    let on_stops = stop_force.iter().filter(|force| **force != 0.0).count();
    let last = |name: &str| column(name).last().copied().unwrap_or_default();
    Ok(EndStopRun {
        class: class_letter(road_class),
        speed,
        with_stops,
        contact_loss: last("front_contact_loss_fraction").max(last("rear_contact_loss_fraction")),
        vdv_z: z.vdv,
        mtvv_z: z.mtvv,
        a_w_z: z.a_w,
        largest_travel: travel
            .iter()
            .fold(0.0f64, |most, value| most.max(value.abs())),
        time_on_stops: on_stops as f64 / stop_force.len().max(1) as f64,
        hits,
    })
}

fn axis_name(axis: char) -> &'static str {
    match axis {
        'x' => "fore-aft (x)",
        'y' => "lateral (y)",
        _ => "vertical (z)",
    }
}

/// The section's tables and sentences.
fn markdown(section: &ThreeAxesSection) -> String {
    let mut text = String::from(
        "| class | speed (m/s) | model | a_w,x (m/s²) | a_w,y (m/s²) | a_w,z (m/s²) | A(8), 8 h (m/s²) | sets A(8) |\n|---|---|---|---|---|---|---|---|\n",
    );
    let row = |class: &str, speed: &str, model: &str, values: &AxisValues| {
        format!(
            "| {class} | {speed} | {model} | {:.3} | {:.3} | {:.3} | {:.3} | {} |\n",
            values.a_w_x, values.a_w_y, values.a_w_z, values.a8, values.dominant
        )
    };
    text.push_str(&row(
        "(terrain forces)",
        "1.39",
        "paper (study run, Table II)",
        &section.paper,
    ));
    for entry in &section.rows {
        let speed = format!("{:.2}", entry.speed);
        let class = entry.class.to_string();
        text.push_str(&row(&class, &speed, "half-car (expected)", &entry.half_car));
        text.push_str(&row(
            &class,
            &speed,
            "full vehicle (expected)",
            &entry.full_vehicle,
        ));
    }
    let count = |model: fn(&ThreeAxesRow) -> &AxisValues, axis: char| {
        section
            .rows
            .iter()
            .filter(|entry| model(entry).dominant == axis)
            .count()
    };
    let total = section.rows.len();
    let full_lateral = count(|entry| &entry.full_vehicle, 'y');
    let full_fore_aft = count(|entry| &entry.full_vehicle, 'x');
    let half_fore_aft = count(|entry| &entry.half_car, 'x');
    text.push_str(&format!(
        "\nTable II's seat, 8 h a day. The paper's model is vertical: its a_w,z alone sets \
         A(8). On the half-car the fore-aft axis sets A(8) in {half_fore_aft} of the {total} \
         conditions, on the full vehicle the lateral axis in {full_lateral} and the fore-aft \
         axis in {full_fore_aft}. The seat's suspension is vertical: it isolates neither \
         horizontal axis.\n"
    ));
    let reference = section
        .rows
        .iter()
        .find(|entry| entry.class == 'E' && (entry.speed - 5.0 / 3.6).abs() < 1e-9);
    if let Some(reference) = reference {
        let (full, half) = (&reference.full_vehicle, &reference.half_car);
        let change = |full: f64, half: f64| 100.0 * (full / half - 1.0);
        text.push_str(&format!(
            "On class E at 1.39 m/s the full vehicle's a_w,z is {:.3} m/s² against the \
             half-car's {:.3} m/s² ({:+.0} %) and its a_w,x {:.3} against {:.3} m/s² ({:+.0} %){}; \
             its A(8) is {:.2} m/s² against {:.2} m/s² ({:+.0} %), set by the {} axis.\n",
            full.a_w_z,
            half.a_w_z,
            change(full.a_w_z, half.a_w_z),
            full.a_w_x,
            half.a_w_x,
            change(full.a_w_x, half.a_w_x),
            if full.a_w_z < half.a_w_z && full.a_w_x < half.a_w_x {
                ": the half-car feeds one track's whole spectrum into heave and pitch, where \
                 the two tracks under a real machine are barely correlated at the wavelengths \
                 that shake the seat"
            } else {
                ""
            },
            full.a8,
            half.a8,
            change(full.a8, half.a8),
            axis_name(full.dominant)
        ));
    }
    text.push_str(
        "\n**The seat's height** (the full vehicle, class E, 1.39 m/s):\n\n\
         | hs (m) | a_w,x (m/s²) | a_w,y (m/s²) | a_w,z (m/s²) | A(8), 8 h (m/s²) | sets A(8) |\n|---|---|---|---|---|---|\n",
    );
    for entry in &section.heights {
        let values = &entry.values;
        text.push_str(&format!(
            "| {:.1} | {:.3} | {:.3} | {:.3} | {:.3} | {} |\n",
            entry.seat_height, values.a_w_x, values.a_w_y, values.a_w_z, values.a8, values.dominant
        ));
    }
    if let (Some(low), Some(high)) = (section.heights.first(), section.heights.last()) {
        text.push_str(&format!(
            "\nFrom hs = {:.1} m to {:.1} m a_w,x goes from {:.3} to {:.3} m/s², a_w,y from {:.3} \
             to {:.3} m/s² and a_w,z from {:.3} to {:.3} m/s²; A(8) from {:.2} to {:.2} m/s², \
             {}.\n",
            low.seat_height,
            high.seat_height,
            low.values.a_w_x,
            high.values.a_w_x,
            low.values.a_w_y,
            high.values.a_w_y,
            low.values.a_w_z,
            high.values.a_w_z,
            low.values.a8,
            high.values.a8,
            if low.values.dominant == high.values.dominant {
                format!("set by the {} axis at both", axis_name(low.values.dominant))
            } else {
                format!(
                    "set by the {} axis at the low seat and the {} axis at the high one",
                    axis_name(low.values.dominant),
                    axis_name(high.values.dominant)
                )
            }
        ));
    }
    text.push_str(&format!(
        "\n**The seat's end-stops** (the full vehicle, 60 s from seed 1, a soft seat: k2 = {} \
         N/m, c2 = {} N·s/m; free stroke ±{:.0} mm):\n\n\
         | class | speed (m/s) | end-stops | a_w,z (m/s²) | VDV,z (m/s^1.75) | MTVV,z (m/s²) | largest travel (mm) | arrivals beyond the stroke | time on the stops | tyres off the road |\n|---|---|---|---|---|---|---|---|---|---|\n",
        END_STOP_SEAT.0,
        END_STOP_SEAT.1,
        1000.0 * section.free_stroke
    ));
    for run in &section.end_stops {
        text.push_str(&format!(
            "| {} | {:.2} | {} | {:.3} | {:.3} | {:.3} | {:.1} | {} | {:.2} % | {:.2} % |\n",
            run.class,
            run.speed,
            if run.with_stops { "with" } else { "without" },
            run.a_w_z,
            run.vdv_z,
            run.mtvv_z,
            1000.0 * run.largest_travel,
            run.hits,
            100.0 * run.time_on_stops,
            100.0 * run.contact_loss
        ));
    }
    text.push('\n');
    for pair in section.end_stops.chunks(2) {
        let [with, without] = pair else { continue };
        let road = format!("On class {} at {:.2} m/s", with.class, with.speed);
        if with.hits == 0 {
            text.push_str(&format!(
                "{road} the seat stays inside its free stroke (its travel reaches {:.0} mm): \
                 the stops are never hit, and VDV and MTVV are those of the seat without them. ",
                1000.0 * with.largest_travel
            ));
        } else {
            let tyres = if with.contact_loss > 0.0 {
                format!(
                    " (a tyre is off the road {:.1} % of the run there too)",
                    100.0 * with.contact_loss
                )
            } else {
                String::new()
            };
            text.push_str(&format!(
                "{road} the seat reaches its stops {} times in the minute and spends {:.2} % of \
                 it on them; against the same seat without stops (whose travel reaches {:.0} \
                 mm) the VDV changes by {:+.0} %, the MTVV by {:+.0} % and a_w by {:+.0} %{tyres}. ",
                with.hits,
                100.0 * with.time_on_stops,
                1000.0 * without.largest_travel,
                100.0 * (with.vdv_z / without.vdv_z - 1.0),
                100.0 * (with.mtvv_z / without.mtvv_z - 1.0),
                100.0 * (with.a_w_z / without.a_w_z - 1.0),
            ));
        }
    }
    text.push('\n');
    text
}
