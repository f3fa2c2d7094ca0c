//! The paper's recommendation of a semi-active seat, tried: the half-car's seat with its
//! damper commanded by the SeatController FMU (skyhook, groundhook, hybrid), co-simulated
//! as the SSP system of `examples/semi-active.ssp`, against the passive seat (Table II, and
//! the GA's best passive k2 and c2).
//!
//! Every design is tuned the same way: the GA minimises the seat's Wk-weighted a_w (the
//! vertical axis, which the seat suspension acts on; the fore-aft axis comes from the
//! frame's pitch) on the design road, ISO 8608 class E at Table II's speed, with the seat's
//! travel within ±25 mm there (and, for the passive spring, the static sag within 50 mm:
//! the limits of the half-car's time-domain design). The semi-active seats keep the best
//! passive spring k2 and get the same damper range as the passive search, Table III's
//! 500–20000 N·s/m; the GA tunes only the controller's gains. Each design is then run on
//! classes C, D and E at 3 and 5 km/h.

use std::path::Path;

use serde::Serialize;

use harness_core::cosim::{self, System};
use harness_core::fmu::{Experiment, Fmu, FmuError, Session};
use harness_core::iso2631::{evaluate_axis, Iso2631Error, Weighting};
use harness_core::optimize::design::{
    optimize, optimize_system, DesignError, OptimizeReport, OptimizeSettings,
};
use harness_core::optimize::objective::{ObjectiveKind, PeakConstraint};
use harness_core::plot::{Chart, Figure, PlotError, Series};
use harness_core::signal::{peak_magnitude, root_mean_square};
use harness_core::simulation::{record, Simulation, SimulationError, SystemSimulation};

use crate::published;
use crate::reproduce::Progress;

/// The design road: ISO 8608 class E.
pub const DESIGN_ROAD_CLASS: u8 = 5;
/// The travel limit at the design road, m (the half-car design's).
pub const TRAVEL_LIMIT: f64 = 0.025;
/// The static sag limit of the passive spring, m.
pub const SAG_LIMIT: f64 = 0.05;
/// The damper's range, N·s/m: Table III's bounds of c2 (`published::TABLE_III[2]`).
pub const DAMPER_RANGE: (f64, f64) = (500.0, 20000.0);
/// The road classes of the comparison (C, D, E) and the speeds, km/h.
pub const ROAD_CLASSES: [u8; 3] = [3, 4, 5];
pub const SPEEDS_KMH: [f64; 2] = [3.0, 5.0];

/// How long each run is, and its communication step.
const STOP: f64 = 10.0;
const STEP: f64 = 0.002;

#[derive(Debug, thiserror::Error)]
pub enum SemiActiveError {
    #[error(transparent)]
    Fmu(#[from] FmuError),
    #[error(transparent)]
    Simulation(#[from] SimulationError),
    #[error(transparent)]
    Design(#[from] DesignError),
    #[error(transparent)]
    Iso2631(#[from] Iso2631Error),
    #[error(transparent)]
    Plot(#[from] PlotError),
    #[error("the semi-active system: {0}")]
    System(String),
}

/// A value of a tuned design.
#[derive(Debug, Clone, Serialize)]
pub struct TunedValue {
    pub name: String,
    pub value: f64,
}

/// One design on one road at one speed.
#[derive(Debug, Clone, Serialize)]
pub struct ConditionResult {
    pub road_class: String,
    pub speed_kmh: f64,
    /// Wk-weighted r.m.s. of the vertical seat acceleration, m/s².
    pub a_w_z: f64,
    /// Wd-weighted r.m.s. of the fore-aft seat acceleration, m/s².
    pub a_w_x: f64,
    /// A(8) for 8 h a day at this level: the larger of 1.4·a_w,x and a_w,z, m/s².
    pub a8: f64,
    /// Peak |seat travel|, m.
    pub travel: f64,
    /// R.m.s. and peak of the seat damper's force, N.
    pub damper_force_rms: f64,
    pub damper_force_peak: f64,
}

/// One design and its results.
#[derive(Debug, Clone, Serialize)]
pub struct DesignResult {
    pub name: String,
    /// Where its control law comes from (empty for the passive seats).
    pub source: String,
    pub tuned: Vec<TunedValue>,
    /// Whether the GA's answer met the travel limit on the design road.
    pub feasible: bool,
    pub results: Vec<ConditionResult>,
}

impl DesignResult {
    fn at(&self, road_class: &str, speed_kmh: f64) -> Option<&ConditionResult> {
        self.results
            .iter()
            .find(|result| result.road_class == road_class && result.speed_kmh == speed_kmh)
    }
}

/// The section of the report.
#[derive(Debug, Clone, Serialize)]
pub struct SemiActiveSection {
    pub design_road: String,
    pub design_speed_kmh: f64,
    pub travel_limit: f64,
    pub sag_limit: f64,
    pub damper_range: (f64, f64),
    pub population: usize,
    pub generations: usize,
    pub designs: Vec<DesignResult>,
    /// The table at the design condition, and a_w,z over every condition (Markdown).
    pub design_table: String,
    pub conditions_table: String,
    /// a_w,x, A(8) and the damper force over every condition (Markdown).
    pub exposure_table: String,
    /// One sentence per control law: whether and by how much it beats the best passive
    /// seat at the design condition and over the conditions.
    pub verdicts: Vec<String>,
    /// The largest relative difference of A(8) between the designs on the design road, %.
    pub a8_spread_percent: f64,
    /// Table II's static sag m2·g/k2 and its peak travel on the design road, m.
    pub table_two_sag: f64,
    pub table_two_travel: f64,
    pub figure: String,
}

/// What the study runs.
#[derive(Debug, Clone)]
pub struct SemiActiveSettings {
    pub population: usize,
    pub generations: usize,
    pub seed: u64,
    pub threads: usize,
}

fn class_name(road_class: u8) -> String {
    char::from(b'A' + road_class - 1).to_string()
}

fn speed_ms(speed_kmh: f64) -> f64 {
    speed_kmh / 3.6
}

fn ga_settings(settings: &SemiActiveSettings, variables: Vec<String>) -> OptimizeSettings {
    OptimizeSettings {
        variables,
        population: settings.population,
        generations: settings.generations,
        seed: settings.seed,
        stall: None,
        objective: ObjectiveKind::Wk,
        output: String::new(),
        axes: Vec::new(),
        constraints: Vec::new(),
        set: Vec::new(),
        stop: STOP,
        step: STEP,
        threads: settings.threads,
        no_check: false,
        time_limit_s: None,
        isolation: None,
    }
}

/// The control laws compared: name, source, fixed controller settings, tuned variables.
fn controllers() -> Vec<(&'static str, &'static str, Vec<String>, Vec<String>)> {
    let range = |name: &str| format!("controller.{name}=0:20000");
    vec![
        (
            "skyhook, continuous",
            "Karnopp, Crosby and Harwood, ASME J. Eng. Industry 96(2), 1974",
            vec!["controller.law=1".into(), "controller.switching=2".into()],
            vec![range("skyhook_gain")],
        ),
        (
            "skyhook, on/off",
            "Karnopp, Crosby and Harwood, 1974",
            vec!["controller.law=1".into(), "controller.switching=1".into()],
            vec![format!(
                "controller.c_max={}:{}",
                DAMPER_RANGE.0, DAMPER_RANGE.1
            )],
        ),
        (
            "groundhook, continuous",
            "Valášek, Novák, Šika and Vaculín, Vehicle System Dynamics 27(5-6), 1997",
            vec!["controller.law=2".into(), "controller.switching=2".into()],
            vec![range("groundhook_gain")],
        ),
        (
            "hybrid, continuous",
            "Goncalves and Ahmadian, Shock and Vibration 10(1), 2003",
            vec!["controller.law=3".into(), "controller.switching=2".into()],
            vec![
                range("skyhook_gain"),
                range("groundhook_gain"),
                "controller.hybrid_ratio=0:1".into(),
            ],
        ),
    ]
}

/// The seat's settings on a road at a speed, as `COMPONENT.NAME=VALUE` (system) or bare.
fn road(road_class: u8, speed_kmh: f64, prefix: &str) -> Vec<String> {
    vec![
        format!("{prefix}model=half_car"),
        format!("{prefix}road_class={road_class}"),
        format!("{prefix}V={:?}", speed_ms(speed_kmh)),
    ]
}

fn tuned(report: &OptimizeReport) -> Vec<TunedValue> {
    report
        .result
        .variables
        .iter()
        .zip(&report.result.best_values)
        .map(|(variable, value)| TunedValue {
            name: variable.name().to_string(),
            value: *value,
        })
        .collect()
}

/// The measures of one run's traces.
fn measures(
    road_class: u8,
    speed_kmh: f64,
    vertical: &[f64],
    fore_aft: &[f64],
    travel: &[f64],
    force: &[f64],
) -> Result<ConditionResult, SemiActiveError> {
    let a_w_z = evaluate_axis(vertical, 1.0 / STEP, Weighting::Wk)?.a_w;
    let a_w_x = evaluate_axis(fore_aft, 1.0 / STEP, Weighting::Wd)?.a_w;
    Ok(ConditionResult {
        road_class: class_name(road_class),
        speed_kmh,
        a_w_z,
        a_w_x,
        a8: (1.4 * a_w_x).max(a_w_z),
        travel: peak_magnitude(travel),
        damper_force_rms: root_mean_square(force),
        damper_force_peak: peak_magnitude(force),
    })
}

/// The seat's outputs that the conditions are measured by.
const MEASURED: [&str; 4] = [
    "seat_acceleration",
    "seat_acceleration_x",
    "seat_travel",
    "seat_damper_force",
];

/// The passive seat `settings` (bare names) over every condition.
fn run_passive(fmu: &Fmu, settings: &[String]) -> Result<Vec<ConditionResult>, SemiActiveError> {
    let recorded: Vec<String> = MEASURED.iter().map(|name| name.to_string()).collect();
    let mut session = Session::new(fmu, &recorded)?;
    run_conditions(&mut session, "", settings)
}

/// The semi-active seat `settings` (`COMPONENT.NAME=VALUE`) over every condition.
fn run_semi_active(
    system: &System,
    settings: &[String],
) -> Result<Vec<ConditionResult>, SemiActiveError> {
    let recorded: Vec<String> = MEASURED.iter().map(|name| format!("seat.{name}")).collect();
    let options = cosim::Options {
        experiment: Experiment::new(0.0, STOP, STEP)?,
        algorithm: cosim::Algorithm::Jacobi,
        order: None,
    };
    let mut simulation = SystemSimulation::new(system, options, &recorded)?;
    run_conditions(&mut simulation, "seat.", settings)
}

/// `simulation` over every condition with `settings`, the seat's variables under `prefix`.
fn run_conditions(
    simulation: &mut dyn Simulation,
    prefix: &str,
    settings: &[String],
) -> Result<Vec<ConditionResult>, SemiActiveError> {
    let experiment = Experiment::new(0.0, STOP, STEP)?;
    let mut results = Vec::new();
    for &speed in &SPEEDS_KMH {
        for &road_class in &ROAD_CLASSES {
            let mut texts = road(road_class, speed, prefix);
            texts.extend(settings.iter().cloned());
            let settings = texts
                .iter()
                .map(|text| simulation.parse_setting(text))
                .collect::<Result<Vec<_>, _>>()?;
            let trace = record(simulation, &settings, &experiment)?;
            let [vertical, fore_aft, travel, force] = &trace.columns[..] else {
                unreachable!("the four measured outputs are recorded")
            };
            results.push(measures(
                road_class, speed, vertical, fore_aft, travel, force,
            )?);
        }
    }
    Ok(results)
}

/// Runs the study: the GA designs, each over every condition, the tables and the figure
/// (written into `out`).
pub fn semi_active_section(
    fmu: &Fmu,
    system: &System,
    settings: &SemiActiveSettings,
    out: &Path,
    progress: &mut dyn Progress,
) -> Result<SemiActiveSection, SemiActiveError> {
    // Table II's speed, 5 km/h.
    let design_speed = SPEEDS_KMH[1];
    let mut designs = Vec::new();

    // The passive seats: Table II, and the GA's best k2 and c2.
    let table_two = run_passive(fmu, &[])?;
    let start = |name: &str| {
        fmu.info
            .variable(name)
            .and_then(|variable| variable.start.as_deref()?.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    let table_two_sag = start("m2") * start("g") / start("k2");
    let table_two_travel = table_two
        .iter()
        .find(|result| {
            result.road_class == class_name(DESIGN_ROAD_CLASS) && result.speed_kmh == design_speed
        })
        .map_or(f64::NAN, |result| result.travel);
    designs.push(DesignResult {
        name: format!("passive, Table II (k2 {}, c2 {})", start("k2"), start("c2")),
        source: String::new(),
        tuned: Vec::new(),
        feasible: table_two_travel <= TRAVEL_LIMIT && table_two_sag <= SAG_LIMIT,
        results: table_two,
    });
    progress.stage("semi-active seat: the GA's best passive seat");
    let mut passive = ga_settings(
        settings,
        vec![
            published::TABLE_III[1].to_string(),
            published::TABLE_III[2].to_string(),
        ],
    );
    passive.output = "seat_acceleration".into();
    passive.set = road(DESIGN_ROAD_CLASS, design_speed, "");
    passive.constraints = vec![
        PeakConstraint {
            output: "seat_travel".into(),
            limit: TRAVEL_LIMIT,
        },
        PeakConstraint {
            output: "seat_static_deflection".into(),
            limit: SAG_LIMIT,
        },
    ];
    let passive_report = {
        let mut on_generation = progress.generations(passive.generations);
        optimize(fmu, &passive, |record| on_generation(record))?
    };
    progress.finished();
    let best = tuned(&passive_report);
    let value_of = |name: &str| {
        best.iter()
            .find(|value| value.name == name)
            .map_or(f64::NAN, |value| value.value)
    };
    let (spring, damping) = (value_of("k2"), value_of("c2"));
    designs.push(DesignResult {
        name: "passive, GA's best".into(),
        source: String::new(),
        tuned: best.clone(),
        feasible: passive_report.result.feasible,
        results: run_passive(fmu, &[format!("k2={spring:?}"), format!("c2={damping:?}")])?,
    });

    // The semi-active seats: the passive spring, the same damper range, tuned gains.
    let seat = vec![
        format!("seat.k2={spring:?}"),
        format!("seat.c2_min={:?}", DAMPER_RANGE.0),
        format!("seat.c2_max={:?}", DAMPER_RANGE.1),
        format!("controller.c_min={:?}", DAMPER_RANGE.0),
        format!("controller.c_max={:?}", DAMPER_RANGE.1),
    ];
    let options = cosim::Options {
        experiment: Experiment::new(0.0, STOP, STEP)?,
        algorithm: cosim::Algorithm::Jacobi,
        order: None,
    };
    for (name, source, fixed, variables) in controllers() {
        progress.stage(&format!("semi-active seat: {name}"));
        let mut ga = ga_settings(settings, variables);
        ga.output = "seat.seat_acceleration".into();
        ga.set = road(DESIGN_ROAD_CLASS, design_speed, "seat.");
        ga.set.extend(seat.iter().cloned());
        ga.set.extend(fixed.iter().cloned());
        ga.constraints = vec![PeakConstraint {
            output: "seat.seat_travel".into(),
            limit: TRAVEL_LIMIT,
        }];
        let report = {
            let mut on_generation = progress.generations(ga.generations);
            optimize_system(system, &options, &ga, |record| on_generation(record))?
        };
        progress.finished();
        let values = tuned(&report);
        let mut run = seat.clone();
        run.extend(fixed.iter().cloned());
        run.extend(
            values
                .iter()
                .map(|value| format!("{}={:?}", value.name, value.value)),
        );
        designs.push(DesignResult {
            name: format!("semi-active, {name}"),
            source: source.to_string(),
            tuned: values,
            feasible: report.result.feasible,
            results: run_semi_active(system, &run)?,
        });
    }

    let design_road = class_name(DESIGN_ROAD_CLASS);
    let a8: Vec<f64> = designs
        .iter()
        .filter_map(|design| {
            design
                .at(&design_road, design_speed)
                .map(|result| result.a8)
        })
        .collect();
    let (lowest, highest) = a8
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(low, high), &value| {
            (low.min(value), high.max(value))
        });
    let figure_name = "semi-active";
    harness_core::plot::save(&figure(&designs), &out.join(figure_name))?;
    Ok(SemiActiveSection {
        design_table: design_table(&designs, &design_road, design_speed),
        conditions_table: conditions_table(&designs),
        exposure_table: exposure_table(&designs),
        verdicts: verdicts(&designs, &design_road, design_speed),
        a8_spread_percent: 100.0 * (highest - lowest) / lowest,
        table_two_sag,
        table_two_travel,
        design_road,
        design_speed_kmh: design_speed,
        travel_limit: TRAVEL_LIMIT,
        sag_limit: SAG_LIMIT,
        damper_range: DAMPER_RANGE,
        population: settings.population,
        generations: settings.generations,
        designs,
        figure: format!("{figure_name}.png"),
    })
}

fn tuned_text(design: &DesignResult) -> String {
    if design.tuned.is_empty() {
        return "—".into();
    }
    design
        .tuned
        .iter()
        .map(|value| {
            let name = value.name.rsplit('.').next().unwrap_or(&value.name);
            format!(
                "{name} {}",
                harness_core::number_format::significant(value.value, 4)
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The designs at the design condition.
fn design_table(designs: &[DesignResult], road: &str, speed: f64) -> String {
    let mut table = String::from(
        "| seat | tuned | a_w,z Wk (m/s²) | a_w,x Wd (m/s²) | A(8), 8 h (m/s²) | peak travel (mm) | damper force r.m.s. / peak (N) |\n\
         |---|---|---|---|---|---|---|\n",
    );
    for design in designs {
        if let Some(result) = design.at(road, speed) {
            table.push_str(&format!(
                "| {}{} | {} | {:.4} | {:.4} | {:.4} | {:.1} | {:.0} / {:.0} |\n",
                design.name,
                if design.feasible {
                    ""
                } else {
                    " (outside the design limits)"
                },
                tuned_text(design),
                result.a_w_z,
                result.a_w_x,
                result.a8,
                1000.0 * result.travel,
                result.damper_force_rms,
                result.damper_force_peak,
            ));
        }
    }
    table
}

/// a_w,z and the peak travel of every design on every road and speed.
fn conditions_table(designs: &[DesignResult]) -> String {
    table_over_conditions(designs, &|result| {
        format!("{:.3} ({:.0} mm)", result.a_w_z, 1000.0 * result.travel)
    })
}

/// a_w,x, A(8) and the damper force's r.m.s. of every design on every road and speed.
fn exposure_table(designs: &[DesignResult]) -> String {
    table_over_conditions(designs, &|result| {
        format!(
            "{:.3} / {:.3} / {:.0} N",
            result.a_w_x, result.a8, result.damper_force_rms
        )
    })
}

/// One row per design, one column per road and speed, each cell `cell` of the result.
fn table_over_conditions(
    designs: &[DesignResult],
    cell: &dyn Fn(&ConditionResult) -> String,
) -> String {
    let conditions: Vec<(String, f64)> = SPEEDS_KMH
        .iter()
        .flat_map(|&speed| {
            ROAD_CLASSES
                .iter()
                .map(move |&road_class| (class_name(road_class), speed))
        })
        .collect();
    let mut table = String::from("| seat |");
    for (road, speed) in &conditions {
        table.push_str(&format!(" {road}, {speed} km/h |"));
    }
    table.push_str("\n|---|");
    table.push_str(&"---|".repeat(conditions.len()));
    table.push('\n');
    for design in designs {
        table.push_str(&format!("| {} |", design.name));
        for (road, speed) in &conditions {
            match design.at(road, *speed) {
                Some(result) => table.push_str(&format!(" {} |", cell(result))),
                None => table.push_str(" — |"),
            }
        }
        table.push('\n');
    }
    table
}

/// Whether and by how much each semi-active seat beats the best passive one.
fn verdicts(designs: &[DesignResult], road: &str, speed: f64) -> Vec<String> {
    let Some(passive) = designs
        .iter()
        .find(|design| design.name == "passive, GA's best")
    else {
        return Vec::new();
    };
    let change = |ours: f64, theirs: f64| 100.0 * (ours - theirs) / theirs;
    designs
        .iter()
        .filter(|design| design.name.starts_with("semi-active"))
        .map(|design| {
            let (Some(ours), Some(reference)) = (design.at(road, speed), passive.at(road, speed))
            else {
                return format!("{}: no result at the design condition", design.name);
            };
            let at_design = change(ours.a_w_z, reference.a_w_z);
            let over: Vec<f64> = design
                .results
                .iter()
                .filter_map(|result| {
                    passive
                        .at(&result.road_class, result.speed_kmh)
                        .map(|reference| change(result.a_w_z, reference.a_w_z))
                })
                .collect();
            let (best, worst) = over.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(low, high), &value| {
                (low.min(value), high.max(value))
            });
            format!(
                "{}: a_w,z {} by {:.1} % on the design road ({} at {} km/h; travel {:.1} mm against the passive seat's {:.1} mm, limit {:.0} mm); over the six conditions from {:+.1} % to {:+.1} %{}.",
                design.name,
                if at_design < 0.0 { "lower" } else { "higher" },
                at_design.abs(),
                road,
                speed,
                1000.0 * ours.travel,
                1000.0 * reference.travel,
                1000.0 * TRAVEL_LIMIT,
                best,
                worst,
                if design.feasible { "" } else { " (its GA did not meet the travel limit)" }
            )
        })
        .collect()
}

/// a_w,z against the road class at each speed, and the travel at the design speed.
fn figure(designs: &[DesignResult]) -> Figure {
    let classes: Vec<f64> = ROAD_CLASSES.iter().map(|&class| f64::from(class)).collect();
    let x_label = "ISO 8608 road class (one group of bars each)";
    // The road classes are categories: each class a group of bars, one per design, labelled
    // by its letter; no line joins one class to the next.
    let width = 0.8 / designs.len().max(1) as f64;
    let panel =
        |speed: f64, title: String, y_label: &str, value: &dyn Fn(&ConditionResult) -> f64| {
            let series = designs
                .iter()
                .enumerate()
                .map(|(index, design)| {
                    let values = ROAD_CLASSES
                        .iter()
                        .map(|&class| design.at(&class_name(class), speed).map_or(f64::NAN, value))
                        .collect();
                    let bands = classes
                        .iter()
                        .map(|&class| {
                            let lower = class - 0.4 + index as f64 * width;
                            (lower + 0.1 * width, lower + 0.9 * width)
                        })
                        .collect();
                    Series::bars(design.name.clone(), bands, values)
                })
                .collect();
            Chart {
                title,
                x_label: x_label.into(),
                y_label: y_label.into(),
                series,
                // Each group labelled by its class's letter; all panels over the same range.
                x_ticks: ROAD_CLASSES
                    .iter()
                    .map(|&class| (f64::from(class), format!("class {}", class_name(class))))
                    .collect(),
                x_range: Some((
                    f64::from(ROAD_CLASSES[0]) - 0.5,
                    f64::from(ROAD_CLASSES[ROAD_CLASSES.len() - 1]) + 0.5,
                )),
                ..Chart::default()
            }
        };
    let mut charts: Vec<Chart> = SPEEDS_KMH
        .iter()
        .map(|&speed| {
            panel(
                speed,
                format!("Vertical seat vibration at {speed} km/h"),
                "a_w,z, Wk-weighted (m/s²)",
                &|result| result.a_w_z,
            )
        })
        .collect();
    let mut travel = panel(
        SPEEDS_KMH[1],
        format!("Peak seat travel at {} km/h", SPEEDS_KMH[1]),
        "peak |seat travel| (mm)",
        &|result| 1000.0 * result.travel,
    );
    travel.series.push(Series::reference(
        "travel limit (design road E)",
        vec![classes[0] - 0.45, classes[classes.len() - 1] + 0.45],
        1000.0 * TRAVEL_LIMIT,
    ));
    charts.push(travel);
    Figure {
        charts,
        width: 1200,
        height: 1500,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn design(name: &str, scale: f64) -> DesignResult {
        let results = SPEEDS_KMH
            .iter()
            .flat_map(|&speed_kmh| {
                ROAD_CLASSES.iter().map(move |&class| ConditionResult {
                    road_class: class_name(class),
                    speed_kmh,
                    a_w_z: scale * f64::from(class) * speed_kmh,
                    a_w_x: 0.0,
                    a8: 0.0,
                    travel: 0.001 * scale * f64::from(class),
                    damper_force_rms: 0.0,
                    damper_force_peak: 0.0,
                })
            })
            .collect();
        DesignResult {
            name: name.into(),
            source: String::new(),
            tuned: Vec::new(),
            feasible: true,
            results,
        }
    }

    /// The road classes are categories: each panel has a group of bars per class, one bar per
    /// design standing in its class's group, the groups labelled by their letters and every
    /// panel over the same range; the travel panel adds the limit as a reference line.
    #[test]
    fn the_figure_groups_bars_by_road_class() {
        let designs = [design("passive", 1.0), design("skyhook", 0.8)];
        let figure = figure(&designs);
        assert_eq!(figure.charts.len(), SPEEDS_KMH.len() + 1);
        for chart in &figure.charts {
            let labels: Vec<&str> = chart
                .x_ticks
                .iter()
                .map(|(_, label)| label.as_str())
                .collect();
            assert_eq!(labels, ["class C", "class D", "class E"], "{}", chart.title);
            assert_eq!(chart.x_range, Some((2.5, 5.5)));
            assert!(chart.markers.is_empty(), "{}", chart.title);
            let bars: Vec<&Series> = chart.series.iter().filter(|s| s.bars.is_some()).collect();
            assert_eq!(bars.len(), designs.len(), "{}", chart.title);
            for (index, series) in bars.iter().enumerate() {
                assert_eq!(series.label, designs[index].name);
                for (&class, &(lower, upper)) in
                    ROAD_CLASSES.iter().zip(series.bars.as_ref().unwrap())
                {
                    let centre = f64::from(class);
                    assert!(lower < upper && lower >= centre - 0.4 && upper <= centre + 0.4);
                }
            }
        }
        // The first panel's skyhook bar on class D at 3 km/h: 0.8·4·3.
        assert_eq!(figure.charts[0].series[1].y[1], 0.8 * 4.0 * 3.0);
        let travel = figure.charts.last().unwrap();
        let limit = travel
            .series
            .iter()
            .find(|s| s.reference)
            .expect("the limit");
        assert!(limit.y.iter().all(|&y| y == 1000.0 * TRAVEL_LIMIT));
        harness_core::plot::validate(&figure).unwrap();
    }
}
