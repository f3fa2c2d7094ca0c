//! The report's half-car section on expected values: the assumed figures, the tri-axial
//! expected and time-domain results of Table II's seat and of the seat designed on expected
//! values, the tyres' contact, and the speed guidance.

use std::collections::BTreeMap;
use std::path::Path;

use harness_core::assess::assessment::{assess, AxisRecord};
use harness_core::fmu::{simulate, Assignment, Experiment, Fmu};
use harness_core::iso2631::{Axis, EvaluationOptions};
use harness_core::optimize::GaOptions;
use serde::Serialize;

use crate::expected_design::{design_on_expected_values, DesignLimits, ExpectedDesign};
use crate::guidance::{figure, guidance, markdown_table, GuidanceSettings};
use crate::model::PaperModel;
use crate::road_response::{class_letter, road_response};

/// One figure the half-car rests on that the paper does not give.
#[derive(Debug, Clone, Serialize)]
pub struct Assumption {
    pub name: String,
    pub value: String,
    pub why: String,
}

/// One seat on the road: expected and one 60 s time-domain run.
#[derive(Debug, Clone, Serialize)]
pub struct SeatResult {
    pub name: String,
    pub k2: f64,
    pub c2: f64,
    pub expected_a_w_x: f64,
    pub expected_a_w_z: f64,
    pub expected_a_v: f64,
    pub expected_a8: f64,
    pub expected_travel_3_sigma: f64,
    /// The static sag m2·g/k2, m.
    pub sag: f64,
    pub expected_contact_loss: f64,
    /// The time-domain run (seed 1, 60 s): a_w per axis, A(8) and its axis, the fraction
    /// of the run each tyre spent off the road.
    pub run_a_w_x: f64,
    pub run_a_w_z: f64,
    pub run_a8: f64,
    pub run_dominant_axis: String,
    pub run_contact_loss: [f64; 2],
}

#[derive(Debug, Clone, Serialize)]
pub struct ExpectedSection {
    pub road_class: String,
    pub speed: f64,
    pub assumptions: Vec<Assumption>,
    pub seats: Vec<SeatResult>,
    pub designs: Vec<ExpectedDesign>,
    /// Whether every GA seed found the same design (k2 and c2 within 0.1 %).
    pub designs_agree: bool,
    pub guidance_table: String,
    /// The weight of each assumption on the guidance and the expected values (Markdown).
    pub sensitivity_table: String,
    /// How far each assumption moves the design on expected values (Markdown).
    pub design_sensitivity_table: String,
}

#[derive(Debug, thiserror::Error)]
pub enum ExpectedSectionError {
    #[error("{0}")]
    Model(String),
    #[error(transparent)]
    Design(#[from] crate::expected_design::ExpectedDesignError),
    #[error(transparent)]
    Guidance(#[from] crate::guidance::GuidanceError),
    #[error(transparent)]
    Fmu(#[from] harness_core::fmu::FmuError),
    #[error(transparent)]
    Evaluation(#[from] harness_core::iso2631::Iso2631Error),
    #[error(transparent)]
    Plot(#[from] harness_core::plot::PlotError),
}

fn start(fmu: &Fmu, name: &str) -> String {
    fmu.info
        .variable(name)
        .and_then(|variable| variable.start.clone())
        .unwrap_or_default()
}

/// The section for `road_class`, the GA run from each of `seeds` with `options`; the
/// guidance figure is written to `out`/guidance.
pub fn expected_section(
    fmu: &Fmu,
    road_class: u8,
    bounds: [&str; 2],
    limits: DesignLimits,
    options: &GaOptions,
    seeds: &[u64],
    out: &Path,
) -> Result<ExpectedSection, ExpectedSectionError> {
    let values = BTreeMap::from([
        ("model".to_string(), 2.0),
        ("road_class".to_string(), f64::from(road_class)),
    ]);
    let table_two = PaperModel::from_values(&fmu.info, &values)
        .ok_or_else(|| ExpectedSectionError::Model("the FMU lacks the half-car".into()))?;
    let designs =
        design_on_expected_values(&table_two, road_class, bounds, limits, options, seeds)?;
    let first = designs
        .first()
        .ok_or_else(|| ExpectedSectionError::Model("no GA seed given".into()))?;
    let designs_agree = designs.iter().all(|design| {
        (design.k2 / first.k2 - 1.0).abs() < 1e-3 && (design.c2 / first.c2 - 1.0).abs() < 1e-3
    });
    let seats = [
        ("Table II seat", table_two.k2, table_two.c2),
        ("designed on expected values", first.k2, first.c2),
    ]
    .into_iter()
    .map(|(name, k2, c2)| seat_result(fmu, &table_two, road_class, name, k2, c2))
    .collect::<Result<Vec<_>, _>>()?;
    let settings = GuidanceSettings {
        hours: 8.0,
        other_tasks: Vec::new(),
        speeds: (0..59).map(|index| 0.1 + 0.05 * f64::from(index)).collect(),
        kurtosis: crate::guidance::GAUSSIAN_KURTOSIS,
    };
    let classes = guidance(&table_two, &settings)?;
    harness_core::plot::save(&figure(&classes, &settings), &out.join("guidance"))?;
    let sensitivity = crate::sensitivity::sensitivity(&table_two, &settings)?;
    let design_sensitivity = crate::design_sensitivity::design_sensitivity(
        &table_two, road_class, bounds, limits, first,
    )?;
    harness_core::plot::save(&sensitivity.figure(), &out.join("sensitivity"))?;
    let assumption = |name: &str, why: &str| Assumption {
        value: start(fmu, name),
        name: name.to_string(),
        why: why.to_string(),
    };
    Ok(ExpectedSection {
        road_class: class_letter(road_class).to_string(),
        speed: table_two.v,
        assumptions: vec![
            assumption("hs", "the seat's height above the frame's pitch axis, m: an operator's platform on a self-propelled harvester"),
            assumption("Lc", "the tyres' contact length, m: the International Roughness Index's 250 mm for a car tyre, short for a harvester's (less filtering: more vibration)"),
            assumption("kt1", "tyre stiffness, N/m (front and rear): a small implement tyre"),
            assumption("ct1", "tyre damping, N·s/m (front and rear): tyres are lightly damped"),
            assumption("ls", "the seat's mounting ahead of the frame's centre of mass, m"),
            assumption("I1", "the frame's pitch inertia, kg·m²"),
            assumption("l1", "the front axle ahead of the centre of mass, m (and l2 behind it)"),
            Assumption {
                name: "travel and sag limits".into(),
                value: format!("±{} m, {} m", limits.travel, limits.sag),
                why: "half of a ±50 mm seat stroke (3σ of the expected travel); the static sag m2·g/k2 of a mechanical seat".into(),
            },
        ],
        seats,
        designs_agree,
        designs,
        guidance_table: markdown_table(&classes, &settings),
        sensitivity_table: sensitivity.markdown(),
        design_sensitivity_table: design_sensitivity.markdown(),
    })
}

fn seat_result(
    fmu: &Fmu,
    table_two: &PaperModel,
    road_class: u8,
    name: &str,
    k2: f64,
    c2: f64,
) -> Result<SeatResult, ExpectedSectionError> {
    let model = PaperModel {
        k2,
        c2,
        ..*table_two
    };
    let expected = road_response(&model, road_class, model.v)
        .ok_or_else(|| ExpectedSectionError::Model("no expected response".into()))?;
    let settings = [
        "model=half_car".to_string(),
        format!("road_class={road_class}"),
        format!("k2={k2}"),
        format!("c2={c2}"),
    ];
    let assignments = settings
        .iter()
        .map(|text| Assignment::parse(&fmu.info, text))
        .collect::<Result<Vec<_>, _>>()?;
    let outputs = [
        "seat_acceleration",
        "seat_acceleration_x",
        "front_contact_loss_fraction",
        "rear_contact_loss_fraction",
    ]
    .map(String::from);
    let experiment = Experiment::new(0.0, 60.0, 0.002)?;
    let trace = simulate(fmu, &assignments, &experiment, &outputs)?;
    let column = |name: &str| trace.column(name).unwrap_or(&[]);
    let records = [
        (Axis::Z, "seat_acceleration"),
        (Axis::X, "seat_acceleration_x"),
    ]
    .map(|(axis, name)| AxisRecord {
        axis,
        source: name.to_string(),
        samples: column(name),
        weighting: None,
    });
    let assessment = assess(&records, 500.0, 8.0, &EvaluationOptions::default())?;
    let last = |name: &str| column(name).last().copied().unwrap_or_default();
    Ok(SeatResult {
        name: name.to_string(),
        k2,
        c2,
        expected_a_w_x: expected.a_w_x,
        expected_a_w_z: expected.a_w_z,
        expected_a_v: expected.vibration_total_value(),
        expected_a8: expected.a8(8.0),
        expected_travel_3_sigma: 3.0 * expected.seat_travel_rms,
        sag: table_two.m2 * table_two.half_car.map_or(0.0, |terms| terms.g) / k2,
        expected_contact_loss: expected.largest_contact_loss(),
        run_a_w_x: assessment.axes["x"].a_w,
        run_a_w_z: assessment.axes["z"].a_w,
        run_a8: assessment.a8,
        run_dominant_axis: assessment.dominant_axis.to_string(),
        run_contact_loss: [
            last("front_contact_loss_fraction"),
            last("rear_contact_loss_fraction"),
        ],
    })
}
