//! The paper's recommendation of a semi-active seat, tried: the half-car's seat with its
//! damper commanded by the SeatController FMU (skyhook, groundhook, hybrid), co-simulated
//! as the SSP system of `examples/semi-active.ssp`, against the passive seat (Table II, and
//! the GA's best passive k2 and c2).
//!
//! Every design is tuned the same way and judged on roads it was not tuned on:
//! - **Tuning.** The GA minimises the seat's Wk-weighted a_w (the vertical axis, which the
//!   seat suspension acts on; the fore-aft axis comes from the frame's pitch) over
//!   [`TUNING_SAMPLES`] road samples of the design road (ISO 8608 class E at Table II's
//!   speed; seeds 1, 2, …), pooled, with the seat's dynamic travel within ±25 mm on each. The
//!   seat's static sag under the operator is taken up by its height adjustment, as a
//!   suspension seat's is, so the spring is not limited by it. The semi-active seats keep
//!   the best passive spring k2 and get the same damper range as the passive search, Table
//!   III's 500–20000 N·s/m; the GA tunes only the controller's gains.
//! - **Judging.** Each design then runs on [`JUDGING_SAMPLES`] road samples of each class
//!   (C, D, E) at each speed (3 and 5 km/h), every condition on seeds of its own that no
//!   design was tuned on. Every figure is the mean over a condition's samples with its 95 %
//!   confidence interval (Student's t), and each design's change of a_w,z against the best
//!   passive seat is the mean of its changes on the same samples (paired), with its interval.

use std::path::Path;

use serde::Serialize;

use harness_core::analysis::confidence::MeanEstimate;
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
/// The dynamic travel limit at the design road, m (the half-car design's).
pub const TRAVEL_LIMIT: f64 = 0.025;
/// The damper's range, N·s/m: Table III's bounds of c2 (`published::TABLE_III[2]`).
pub const DAMPER_RANGE: (f64, f64) = (500.0, 20000.0);
/// The road classes of the comparison (C, D, E) and the speeds, km/h.
pub const ROAD_CLASSES: [u8; 3] = [3, 4, 5];
pub const SPEEDS_KMH: [f64; 2] = [3.0, 5.0];
/// The road samples of the design road every design is tuned on (seeds 1, 2, …).
pub const TUNING_SAMPLES: usize = 2;
/// The road samples each design is judged on per road class and speed, none of them tuned on.
pub const JUDGING_SAMPLES: usize = 10;
/// The GA of each design: its population and generations. Each design has one or two
/// variables, and each GA's answer is checked by a compass search from it (the report says
/// whether that search found a better design).
pub const POPULATION: usize = 16;
pub const GENERATIONS: usize = 12;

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
    #[error("the semi-active study: {0}")]
    Statistics(String),
}

/// A value of a tuned design.
#[derive(Debug, Clone, Serialize)]
pub struct TunedValue {
    pub name: String,
    pub value: f64,
}

/// The measures of one run (one road sample).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct RunMeasures {
    pub seed: i32,
    /// Wk-weighted r.m.s. of the vertical seat acceleration, m/s².
    pub a_w_z: f64,
    /// Wd-weighted r.m.s. of the fore-aft seat acceleration, m/s².
    pub a_w_x: f64,
    /// Peak |seat travel|, m.
    pub travel: f64,
    /// R.m.s. and peak of the seat damper's force, N.
    pub damper_force_rms: f64,
    pub damper_force_peak: f64,
}

impl RunMeasures {
    /// A(8) for 8 h a day at this level: the larger of 1.4·a_w,x and a_w,z, m/s².
    pub fn a8(&self) -> f64 {
        (1.4 * self.a_w_x).max(self.a_w_z)
    }
}

/// One design on one road class at one speed: each figure the mean over the condition's road
/// samples with its 95 % confidence interval.
#[derive(Debug, Clone, Serialize)]
pub struct ConditionResult {
    pub road_class: String,
    pub speed_kmh: f64,
    pub runs: Vec<RunMeasures>,
    /// m/s².
    pub a_w_z: MeanEstimate,
    pub a_w_x: MeanEstimate,
    pub a8: MeanEstimate,
    /// Peak |seat travel| of a run, m, and how many runs exceeded the travel limit.
    pub travel: MeanEstimate,
    pub runs_over_travel_limit: usize,
    /// N.
    pub damper_force_rms: MeanEstimate,
    /// The largest peak damper force of any run, N.
    pub damper_force_peak: f64,
    /// The change of a_w,z against the best passive seat on the same road samples, %
    /// (`None` for that seat itself).
    pub a_w_z_change_percent: Option<MeanEstimate>,
}

/// One design and its results.
#[derive(Debug, Clone, Serialize)]
pub struct DesignResult {
    pub name: String,
    /// Where its control law comes from (empty for the passive seats).
    pub source: String,
    pub tuned: Vec<TunedValue>,
    /// Whether the design met the travel limit on every tuning sample.
    pub feasible: bool,
    /// Its tuning objective: a_w,z pooled over the tuning samples, m/s².
    pub tuned_a_w_z: f64,
    /// Whether the design is the compass search's, which improved on the GA's answer.
    pub improved_by_the_compass_search: bool,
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
    pub damper_range: (f64, f64),
    pub population: usize,
    pub generations: usize,
    pub tuning_seeds: Vec<i32>,
    pub judging_samples: usize,
    pub designs: Vec<DesignResult>,
    /// The table at the design condition, and a_w,z over every condition (Markdown).
    pub design_table: String,
    pub conditions_table: String,
    /// The change of a_w,z against the best passive seat over every condition (Markdown).
    pub improvement_table: String,
    /// a_w,x, A(8) and the damper force over every condition (Markdown).
    pub exposure_table: String,
    /// One sentence per control law: whether and by how much it beats the best passive
    /// seat at the design condition and over the conditions; then which law is best.
    pub verdicts: Vec<String>,
    /// The largest relative difference of mean A(8) between the designs on the design road, %.
    pub a8_spread_percent: f64,
    /// The static sag m2·g/k2 of Table II's seat and of the GA's best passive seat, which
    /// their height adjustment takes up, m.
    pub table_two_sag: f64,
    pub passive_sag: f64,
    /// The seat's natural frequency on its spring, √(k2/m2)/2π, Hz.
    pub table_two_natural_frequency: f64,
    pub passive_natural_frequency: f64,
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

impl Default for SemiActiveSettings {
    fn default() -> Self {
        SemiActiveSettings {
            population: POPULATION,
            generations: GENERATIONS,
            seed: 1,
            threads: 0,
        }
    }
}

fn class_name(road_class: u8) -> String {
    char::from(b'A' + road_class - 1).to_string()
}

fn speed_ms(speed_kmh: f64) -> f64 {
    speed_kmh / 3.6
}

/// The tuning samples' road seeds: 1, 2, ….
pub fn tuning_seeds() -> Vec<i32> {
    (1..=TUNING_SAMPLES as i32).collect()
}

/// The road seeds of a condition's judging samples: 100000 + 10000·class + 1000·(speed's
/// index) + sample, so that no two conditions share a road and none is a tuning sample.
pub fn judging_seeds(road_class: u8, speed_index: usize) -> Vec<i32> {
    (0..JUDGING_SAMPLES as i32)
        .map(|sample| 100_000 + 10_000 * i32::from(road_class) + 1000 * speed_index as i32 + sample)
        .collect()
}

fn ga_settings(
    settings: &SemiActiveSettings,
    variables: Vec<String>,
    prefix: &str,
) -> OptimizeSettings {
    OptimizeSettings {
        variables,
        population: settings.population,
        generations: settings.generations,
        seed: settings.seed,
        stall: None,
        objective: ObjectiveKind::Wk,
        output: format!("{prefix}seat_acceleration"),
        axes: Vec::new(),
        constraints: vec![PeakConstraint {
            output: format!("{prefix}seat_travel"),
            limit: TRAVEL_LIMIT,
        }],
        set: road(DESIGN_ROAD_CLASS, SPEEDS_KMH[1], prefix),
        cases: tuning_seeds()
            .into_iter()
            .map(|seed| vec![format!("{prefix}seed={seed}")])
            .collect(),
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
            // α·c_sky·v_seat − (1 − α)·c_gnd·v_mount has two free coefficients, not three:
            // α is held at 0.5 and both gains tuned over twice the others' range, so that
            // either coefficient spans 0–20000 N·s/m as the other laws' gains do.
            vec![
                "controller.law=3".into(),
                "controller.switching=2".into(),
                "controller.hybrid_ratio=0.5".into(),
            ],
            vec![
                "controller.skyhook_gain=0:40000".into(),
                "controller.groundhook_gain=0:40000".into(),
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

/// A GA's answer: its design, or the compass search's where that search found a better one
/// (within the limits, or nearer them).
struct Answer {
    tuned: Vec<TunedValue>,
    objective: f64,
    feasible: bool,
    /// Whether the compass search's design replaced the GA's.
    improved: bool,
}

fn answer(report: &OptimizeReport) -> Answer {
    let result = &report.result;
    let better = report.check.as_ref().filter(|check| {
        check.best_violation < result.best_violation
            || (check.best_violation <= result.best_violation
                && check.best_objective < result.best_objective)
    });
    let (values, objective, violation) = match better {
        Some(check) => (&check.best, check.best_objective, check.best_violation),
        None => (
            &result.best_values,
            result.best_objective,
            result.best_violation,
        ),
    };
    Answer {
        tuned: result
            .variables
            .iter()
            .zip(values)
            .map(|(variable, value)| TunedValue {
                name: variable.name().to_string(),
                value: *value,
            })
            .collect(),
        objective,
        feasible: violation <= 0.0,
        improved: better.is_some(),
    }
}

/// The seat's outputs that the runs are measured by.
const MEASURED: [&str; 4] = [
    "seat_acceleration",
    "seat_acceleration_x",
    "seat_travel",
    "seat_damper_force",
];

/// One run to measure: the road class, the speed's index and the road seed.
#[derive(Debug, Clone, Copy)]
struct Job {
    road_class: u8,
    speed_index: usize,
    seed: i32,
}

/// Makes one worker's simulation (each worker thread has its own instances).
type MakeSimulation<'a> = dyn Fn() -> Result<Box<dyn Simulation + 'a>, SemiActiveError> + Sync + 'a;

/// Measures `jobs` for each design of `designs` (its settings, the seat's variables under
/// `prefix`), on `threads` workers: each worker runs every design on one road before the
/// next road, so that each road profile is made once per worker. The answers per design, in
/// the order of the jobs, whatever the threads.
fn run_jobs(
    make: &MakeSimulation<'_>,
    prefix: &str,
    designs: &[Vec<String>],
    jobs: &[Job],
    threads: usize,
) -> Result<Vec<Vec<RunMeasures>>, SemiActiveError> {
    let experiment = Experiment::new(0.0, STOP, STEP)?;
    let workers = threads.clamp(1, jobs.len().max(1));
    type Answer = Result<Vec<(usize, usize, RunMeasures)>, SemiActiveError>;
    let answers: Vec<Answer> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..workers)
            .map(|worker| {
                let experiment = &experiment;
                scope.spawn(move || {
                    let mut simulation = make()?;
                    let mut done = Vec::new();
                    for (index, job) in jobs.iter().enumerate().skip(worker).step_by(workers) {
                        for (design, settings) in designs.iter().enumerate() {
                            let mut texts =
                                road(job.road_class, SPEEDS_KMH[job.speed_index], prefix);
                            texts.push(format!("{prefix}seed={}", job.seed));
                            texts.extend(settings.iter().cloned());
                            let parsed = texts
                                .iter()
                                .map(|text| simulation.parse_setting(text))
                                .collect::<Result<Vec<_>, _>>()?;
                            let trace = record(simulation.as_mut(), &parsed, experiment)?;
                            let [vertical, fore_aft, travel, force] = &trace.columns[..] else {
                                unreachable!("the four measured outputs are recorded")
                            };
                            done.push((
                                design,
                                index,
                                RunMeasures {
                                    seed: job.seed,
                                    a_w_z: evaluate_axis(vertical, 1.0 / STEP, Weighting::Wk)?.a_w,
                                    a_w_x: evaluate_axis(fore_aft, 1.0 / STEP, Weighting::Wd)?.a_w,
                                    travel: peak_magnitude(travel),
                                    damper_force_rms: root_mean_square(force),
                                    damper_force_peak: peak_magnitude(force),
                                },
                            ));
                        }
                    }
                    Ok(done)
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|handle| {
                handle.join().unwrap_or_else(|_| {
                    Err(SemiActiveError::System("a worker thread panicked".into()))
                })
            })
            .collect()
    });
    let mut measured: Vec<Vec<Option<RunMeasures>>> = vec![vec![None; jobs.len()]; designs.len()];
    for answer in answers {
        for (design, index, measures) in answer? {
            measured[design][index] = Some(measures);
        }
    }
    measured
        .into_iter()
        .map(|runs| {
            runs.into_iter()
                .map(|measures| {
                    measures.ok_or_else(|| SemiActiveError::System("a run was not measured".into()))
                })
                .collect()
        })
        .collect()
}

/// Every judging run: each condition's samples, conditions in the tables' order.
fn judging_jobs() -> Vec<Job> {
    SPEEDS_KMH
        .iter()
        .enumerate()
        .flat_map(|(speed_index, _)| {
            ROAD_CLASSES.iter().flat_map(move |&road_class| {
                judging_seeds(road_class, speed_index)
                    .into_iter()
                    .map(move |seed| Job {
                        road_class,
                        speed_index,
                        seed,
                    })
            })
        })
        .collect()
}

/// The tuning runs: the design road's tuning samples.
fn tuning_jobs() -> Vec<Job> {
    tuning_seeds()
        .into_iter()
        .map(|seed| Job {
            road_class: DESIGN_ROAD_CLASS,
            speed_index: 1,
            seed,
        })
        .collect()
}

fn estimate(values: &[f64], what: &str) -> Result<MeanEstimate, SemiActiveError> {
    MeanEstimate::from_samples(values).ok_or_else(|| {
        SemiActiveError::Statistics(format!("{what}: no interval from {} runs", values.len()))
    })
}

/// The judging runs of one design grouped into its conditions.
fn conditions(runs: &[RunMeasures]) -> Result<Vec<ConditionResult>, SemiActiveError> {
    let jobs = judging_jobs();
    let mut results = Vec::new();
    for (speed_index, &speed_kmh) in SPEEDS_KMH.iter().enumerate() {
        for &road_class in &ROAD_CLASSES {
            let ours: Vec<RunMeasures> = jobs
                .iter()
                .zip(runs)
                .filter(|(job, _)| job.road_class == road_class && job.speed_index == speed_index)
                .map(|(_, run)| *run)
                .collect();
            let of = |value: fn(&RunMeasures) -> f64| ours.iter().map(value).collect::<Vec<f64>>();
            let name = class_name(road_class);
            let what = format!("class {name} at {speed_kmh} km/h");
            results.push(ConditionResult {
                a_w_z: estimate(&of(|run| run.a_w_z), &what)?,
                a_w_x: estimate(&of(|run| run.a_w_x), &what)?,
                a8: estimate(&of(RunMeasures::a8), &what)?,
                travel: estimate(&of(|run| run.travel), &what)?,
                runs_over_travel_limit: ours.iter().filter(|run| run.travel > TRAVEL_LIMIT).count(),
                damper_force_rms: estimate(&of(|run| run.damper_force_rms), &what)?,
                damper_force_peak: of(|run| run.damper_force_peak)
                    .into_iter()
                    .fold(0.0, f64::max),
                a_w_z_change_percent: None,
                road_class: name,
                speed_kmh,
                runs: ours,
            });
        }
    }
    Ok(results)
}

/// The paired change of a_w,z of `design` against `reference` on each condition's samples, %.
fn paired_changes(
    design: &mut DesignResult,
    reference: &DesignResult,
) -> Result<(), SemiActiveError> {
    for result in &mut design.results {
        let Some(theirs) = reference.at(&result.road_class, result.speed_kmh) else {
            continue;
        };
        let changes: Vec<f64> = result
            .runs
            .iter()
            .zip(&theirs.runs)
            .map(|(ours, theirs)| {
                debug_assert_eq!(ours.seed, theirs.seed);
                100.0 * (ours.a_w_z - theirs.a_w_z) / theirs.a_w_z
            })
            .collect();
        result.a_w_z_change_percent = Some(estimate(&changes, &design.name)?);
    }
    Ok(())
}

/// What one design is, before it is judged.
struct Tuned {
    name: String,
    source: String,
    tuned: Vec<TunedValue>,
    feasible: bool,
    tuned_a_w_z: f64,
    improved: bool,
    /// Its settings, bare names (passive) or `COMPONENT.NAME` (semi-active).
    settings: Vec<String>,
    semi_active: bool,
}

fn threads(settings: &SemiActiveSettings) -> usize {
    if settings.threads > 0 {
        settings.threads
    } else {
        std::thread::available_parallelism().map_or(1, usize::from)
    }
}

/// Runs the study: the GA designs tuned on the tuning samples, each judged over every
/// condition's own samples, the tables and the figure (written into `out`).
pub fn semi_active_section(
    fmu: &Fmu,
    system: &System,
    settings: &SemiActiveSettings,
    out: &Path,
    progress: &mut dyn Progress,
) -> Result<SemiActiveSection, SemiActiveError> {
    let design_speed = SPEEDS_KMH[1];
    let workers = threads(settings);
    let passive_outputs: Vec<String> = MEASURED.iter().map(|name| name.to_string()).collect();
    let system_outputs: Vec<String> = MEASURED.iter().map(|name| format!("seat.{name}")).collect();
    let cosim_options = cosim::Options {
        experiment: Experiment::new(0.0, STOP, STEP)?,
        algorithm: cosim::Algorithm::Jacobi,
        order: None,
    };
    let make_passive = || -> Result<Box<dyn Simulation + '_>, SemiActiveError> {
        Ok(Box::new(Session::new(fmu, &passive_outputs)?))
    };
    let make_system = || -> Result<Box<dyn Simulation + '_>, SemiActiveError> {
        Ok(Box::new(SystemSimulation::new(
            system,
            cosim_options.clone(),
            &system_outputs,
        )?))
    };
    let mut designs: Vec<Tuned> = Vec::new();

    // The passive seats: Table II, and the GA's best k2 and c2.
    let start = |name: &str| {
        fmu.info
            .variable(name)
            .and_then(|variable| variable.start.as_deref()?.parse::<f64>().ok())
            .unwrap_or(f64::NAN)
    };
    let table_two_tuning =
        run_jobs(&make_passive, "", &[Vec::new()], &tuning_jobs(), workers)?.remove(0);
    designs.push(Tuned {
        name: format!("passive, Table II (k2 {}, c2 {})", start("k2"), start("c2")),
        source: String::new(),
        tuned: Vec::new(),
        feasible: table_two_tuning
            .iter()
            .all(|run| run.travel <= TRAVEL_LIMIT),
        tuned_a_w_z: pooled(&table_two_tuning),
        improved: false,
        settings: Vec::new(),
        semi_active: false,
    });
    progress.stage("semi-active seat: the GA's best passive seat");
    let passive = ga_settings(
        settings,
        vec![
            published::TABLE_III[1].to_string(),
            published::TABLE_III[2].to_string(),
        ],
        "",
    );
    let passive_report = {
        let mut on_generation = progress.generations(passive.generations);
        optimize(fmu, &passive, |record| on_generation(record))?
    };
    progress.finished();
    let best = answer(&passive_report);
    let value_of = |name: &str| {
        best.tuned
            .iter()
            .find(|value| value.name == name)
            .map_or(f64::NAN, |value| value.value)
    };
    let (spring, damping) = (value_of("k2"), value_of("c2"));
    designs.push(Tuned {
        name: "passive, GA's best".into(),
        source: String::new(),
        tuned: best.tuned.clone(),
        feasible: best.feasible,
        tuned_a_w_z: best.objective,
        improved: best.improved,
        settings: vec![format!("k2={spring:?}"), format!("c2={damping:?}")],
        semi_active: false,
    });

    // The semi-active seats: the passive spring, the same damper range, tuned gains.
    let seat = vec![
        format!("seat.k2={spring:?}"),
        format!("seat.c2_min={:?}", DAMPER_RANGE.0),
        format!("seat.c2_max={:?}", DAMPER_RANGE.1),
        format!("controller.c_min={:?}", DAMPER_RANGE.0),
        format!("controller.c_max={:?}", DAMPER_RANGE.1),
    ];
    for (name, source, fixed, variables) in controllers() {
        progress.stage(&format!("semi-active seat: {name}"));
        let mut ga = ga_settings(settings, variables, "seat.");
        ga.set.extend(seat.iter().cloned());
        ga.set.extend(fixed.iter().cloned());
        let report = {
            let mut on_generation = progress.generations(ga.generations);
            optimize_system(system, &cosim_options, &ga, |record| on_generation(record))?
        };
        progress.finished();
        let best = answer(&report);
        let mut run = seat.clone();
        run.extend(fixed.iter().cloned());
        run.extend(
            best.tuned
                .iter()
                .map(|value| format!("{}={:?}", value.name, value.value)),
        );
        designs.push(Tuned {
            name: format!("semi-active, {name}"),
            source: source.to_string(),
            tuned: best.tuned,
            feasible: best.feasible,
            tuned_a_w_z: best.objective,
            improved: best.improved,
            settings: run,
            semi_active: true,
        });
    }

    progress.stage(&format!(
        "semi-active seat: each design on {JUDGING_SAMPLES} new road samples per condition"
    ));
    let jobs = judging_jobs();
    let settings_of = |semi_active: bool| -> Vec<Vec<String>> {
        designs
            .iter()
            .filter(|design| design.semi_active == semi_active)
            .map(|design| design.settings.clone())
            .collect()
    };
    let mut passive_runs =
        run_jobs(&make_passive, "", &settings_of(false), &jobs, workers)?.into_iter();
    let mut system_runs =
        run_jobs(&make_system, "seat.", &settings_of(true), &jobs, workers)?.into_iter();
    let mut judged = Vec::new();
    for design in designs {
        let runs = if design.semi_active {
            system_runs.next()
        } else {
            passive_runs.next()
        }
        .ok_or_else(|| SemiActiveError::System("a design was not judged".into()))?;
        judged.push(DesignResult {
            name: design.name,
            source: design.source,
            tuned: design.tuned,
            feasible: design.feasible,
            tuned_a_w_z: design.tuned_a_w_z,
            improved_by_the_compass_search: design.improved,
            results: conditions(&runs)?,
        });
    }
    let reference = judged[1].clone();
    for (index, design) in judged.iter_mut().enumerate() {
        if index != 1 {
            paired_changes(design, &reference)?;
        }
    }

    let design_road = class_name(DESIGN_ROAD_CLASS);
    let a8: Vec<f64> = judged
        .iter()
        .filter_map(|design| {
            design
                .at(&design_road, design_speed)
                .map(|result| result.a8.mean)
        })
        .collect();
    let (lowest, highest) = a8
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(low, high), &value| {
            (low.min(value), high.max(value))
        });
    let figure_name = "semi-active";
    harness_core::plot::save(&figure(&judged), &out.join(figure_name))?;
    let gravity = start("g");
    Ok(SemiActiveSection {
        design_table: design_table(&judged, &design_road, design_speed),
        conditions_table: conditions_table(&judged),
        improvement_table: improvement_table(&judged),
        exposure_table: exposure_table(&judged),
        verdicts: verdicts(&judged, &design_road, design_speed),
        a8_spread_percent: 100.0 * (highest - lowest) / lowest,
        table_two_sag: start("m2") * gravity / start("k2"),
        passive_sag: start("m2") * gravity / spring,
        table_two_natural_frequency: natural_frequency(start("k2"), start("m2")),
        passive_natural_frequency: natural_frequency(spring, start("m2")),
        design_road,
        design_speed_kmh: design_speed,
        travel_limit: TRAVEL_LIMIT,
        damper_range: DAMPER_RANGE,
        population: settings.population,
        generations: settings.generations,
        tuning_seeds: tuning_seeds(),
        judging_samples: JUDGING_SAMPLES,
        designs: judged,
        figure: format!("{figure_name}.png"),
    })
}

/// √(k/m)/2π, Hz.
fn natural_frequency(stiffness: f64, mass: f64) -> f64 {
    (stiffness / mass).sqrt() / std::f64::consts::TAU
}

/// a_w,z over several runs together: the r.m.s. of their a_w,z (every run as long).
fn pooled(runs: &[RunMeasures]) -> f64 {
    (runs.iter().map(|run| run.a_w_z.powi(2)).sum::<f64>() / runs.len().max(1) as f64).sqrt()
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

/// `value` at `decimals`, with a sign when `signed`, its minus the typographic one.
fn number(value: f64, decimals: usize, signed: bool) -> String {
    let text = if signed {
        format!("{value:+.decimals$}")
    } else {
        format!("{value:.decimals$}")
    };
    text.replace('-', "−")
}

/// `estimate` as "mean ± half-width" at `decimals`, scaled by `scale`.
fn plus_minus(estimate: &MeanEstimate, scale: f64, decimals: usize) -> String {
    format!(
        "{:.*} ± {:.*}",
        decimals,
        scale * estimate.mean,
        decimals,
        scale * estimate.half_width()
    )
}

/// A change with its interval: "−12.3 % (−14.1 to −10.5)".
fn change_text(change: &MeanEstimate) -> String {
    format!(
        "{} % ({} to {})",
        number(change.mean, 1, true),
        number(change.low95, 1, true),
        number(change.high95, 1, true)
    )
}

/// The designs at the design condition.
fn design_table(designs: &[DesignResult], road: &str, speed: f64) -> String {
    let mut table = String::from(
        "| seat | tuned | a_w,z on its tuning roads (m/s²) | a_w,z Wk on the judging roads (m/s²) | a_w,x Wd (m/s²) | A(8), 8 h (m/s²) | peak travel (mm) | runs over the travel limit | damper force r.m.s. (N) / largest peak (N) | a_w,z against the best passive seat |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for design in designs {
        if let Some(result) = design.at(road, speed) {
            table.push_str(&format!(
                "| {}{} | {} | {:.4}{} | {} | {} | {} | {} | {} of {} | {} / {:.0} | {} |\n",
                design.name,
                if design.feasible {
                    ""
                } else {
                    " (over the travel limit on its tuning roads)"
                },
                tuned_text(design),
                design.tuned_a_w_z,
                if design.improved_by_the_compass_search {
                    " (the compass search's design, better than the GA's)"
                } else {
                    ""
                },
                plus_minus(&result.a_w_z, 1.0, 4),
                plus_minus(&result.a_w_x, 1.0, 4),
                plus_minus(&result.a8, 1.0, 4),
                plus_minus(&result.travel, 1000.0, 1),
                result.runs_over_travel_limit,
                result.runs.len(),
                plus_minus(&result.damper_force_rms, 1.0, 0),
                result.damper_force_peak,
                result
                    .a_w_z_change_percent
                    .as_ref()
                    .map_or("(the reference)".into(), change_text),
            ));
        }
    }
    table
}

/// a_w,z and the peak travel of every design on every road and speed.
fn conditions_table(designs: &[DesignResult]) -> String {
    table_over_conditions(designs, &|result| {
        format!(
            "{} ({:.0} mm)",
            plus_minus(&result.a_w_z, 1.0, 3),
            1000.0 * result.travel.mean
        )
    })
}

/// The change of a_w,z against the best passive seat on every road and speed.
fn improvement_table(designs: &[DesignResult]) -> String {
    table_over_conditions(designs, &|result| {
        result
            .a_w_z_change_percent
            .as_ref()
            .map_or("(the reference)".into(), change_text)
    })
}

/// a_w,x, A(8) and the damper force's r.m.s. of every design on every road and speed.
fn exposure_table(designs: &[DesignResult]) -> String {
    table_over_conditions(designs, &|result| {
        format!(
            "{:.3} / {:.3} / {:.0} N",
            result.a_w_x.mean, result.a8.mean, result.damper_force_rms.mean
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

/// "lower by 12.3 % (95 % CI 10.5 to 14.1 %)", "higher by …", or "not told apart from it
/// (… CI −1.0 to +0.8 %)" when the interval holds zero.
fn change_words(change: &MeanEstimate) -> String {
    let interval = |low: f64, high: f64| {
        format!(
            "95 % CI {} to {} %",
            number(low, 1, false),
            number(high, 1, false)
        )
    };
    match change.sign() {
        std::cmp::Ordering::Less => format!(
            "lower by {:.1} % ({})",
            -change.mean,
            interval(-change.high95, -change.low95)
        ),
        std::cmp::Ordering::Greater => format!(
            "higher by {:.1} % ({})",
            change.mean,
            interval(change.low95, change.high95)
        ),
        std::cmp::Ordering::Equal => format!(
            "not told apart from it ({} %, {})",
            number(change.mean, 1, true),
            interval(change.low95, change.high95)
        ),
    }
}

/// A difference between two laws smaller than this share of the passive seat's a_w,z, %, is
/// said to be of no practical size: ISO 2631-1 reports a_w to two significant figures, and
/// 1 % is below what a seat test tells apart.
const PRACTICAL_DIFFERENCE_PERCENT: f64 = 1.0;

/// Whether and by how much each semi-active seat beats the best passive one, on roads none
/// was tuned on; then which law is best on the design road, and whether the samples tell it
/// from the next; then how the travel limit met on the tuning roads holds on the others.
fn verdicts(designs: &[DesignResult], road: &str, speed: f64) -> Vec<String> {
    let Some(passive) = designs
        .iter()
        .find(|design| design.name == "passive, GA's best")
    else {
        return Vec::new();
    };
    let laws: Vec<&DesignResult> = designs
        .iter()
        .filter(|design| design.name.starts_with("semi-active"))
        .collect();
    let mut sentences: Vec<String> = laws
        .iter()
        .map(|design| {
            let (Some(ours), Some(reference)) = (design.at(road, speed), passive.at(road, speed))
            else {
                return format!("{}: no result at the design condition", design.name);
            };
            let Some(at_design) = &ours.a_w_z_change_percent else {
                return format!("{}: no change against the passive seat", design.name);
            };
            let changes: Vec<&MeanEstimate> = design
                .results
                .iter()
                .filter_map(|result| result.a_w_z_change_percent.as_ref())
                .collect();
            let count = |sign: std::cmp::Ordering| {
                changes.iter().filter(|change| change.sign() == sign).count()
            };
            let (best, worst) = changes
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(low, high), change| {
                    (low.min(change.mean), high.max(change.mean))
                });
            format!(
                "{}: a_w,z against the best passive seat's is {} on the design road (class {} at {} km/h, {} road samples none of the designs was tuned on; peak travel {:.1} mm against the passive seat's {:.1} mm, limit {:.0} mm). Over the {} conditions the mean change runs from {} % to {} %: lower in {}, higher in {}, not told apart in {}{}.",
                design.name,
                change_words(at_design),
                road,
                speed,
                ours.runs.len(),
                1000.0 * ours.travel.mean,
                1000.0 * reference.travel.mean,
                1000.0 * TRAVEL_LIMIT,
                changes.len(),
                number(best, 1, true),
                number(worst, 1, true),
                count(std::cmp::Ordering::Less),
                count(std::cmp::Ordering::Greater),
                count(std::cmp::Ordering::Equal),
                if design.feasible {
                    ""
                } else {
                    " (its GA did not meet the travel limit on the tuning roads)"
                }
            )
        })
        .collect();
    // The best law on the design road against the next, on the same samples.
    let mut ranked: Vec<(&DesignResult, &ConditionResult)> = laws
        .iter()
        .filter_map(|design| design.at(road, speed).map(|result| (*design, result)))
        .filter(|(_, result)| result.a_w_z_change_percent.is_some())
        .collect();
    ranked.sort_by(|a, b| a.1.a_w_z.mean.total_cmp(&b.1.a_w_z.mean));
    if let ([first, second, ..], Some(reference)) = (ranked.as_slice(), passive.at(road, speed)) {
        let differences: Vec<f64> = first
            .1
            .runs
            .iter()
            .zip(&second.1.runs)
            .zip(&reference.runs)
            .map(|((ours, theirs), passive)| 100.0 * (theirs.a_w_z - ours.a_w_z) / passive.a_w_z)
            .collect();
        if let Some(difference) = MeanEstimate::from_samples(&differences) {
            let name =
                |design: &DesignResult| design.name.trim_start_matches("semi-active, ").to_string();
            let (first, second) = (name(first.0), name(second.0));
            let interval = format!(
                "95 % CI {} to {} %, the same road samples",
                number(difference.low95, 2, false),
                number(difference.high95, 2, false)
            );
            sentences.push(if difference.high95 < PRACTICAL_DIFFERENCE_PERCENT {
                format!(
                    "On the design road the {first} and the {second} law give the same a_w,z within {PRACTICAL_DIFFERENCE_PERCENT} % of the passive seat's: the {first} law's is lower by {} % ({interval}).",
                    number(difference.mean, 2, false)
                )
            } else if difference.sign() == std::cmp::Ordering::Greater {
                format!(
                    "On the design road the {first} law is the best: its a_w,z is lower than the next best's ({second}) by {} % of the passive seat's ({interval}).",
                    number(difference.mean, 1, false)
                )
            } else {
                format!(
                    "On the design road the {first} law has the lowest mean a_w,z, but the road samples do not tell it from the next best ({second}): the difference is {} % of the passive seat's ({interval}).",
                    number(difference.mean, 1, false)
                )
            });
        }
    }
    // The travel limit, met on the tuning roads, on the judging roads.
    if let Some(reference) = passive.at(road, speed) {
        sentences.push(format!(
            "Each design meets the travel limit on its {} tuning roads, and the GA puts it on the limit; on the design road's {} judging roads the best passive seat's peak travel exceeds it in {} (mean {:.1} mm, 95 % CI {:.1} to {:.1} mm): a 10 s run's peak travel varies from road to road, so a design on its limit on some roads is over it on others, and a seat needs its end-stops' margin beyond it.",
            TUNING_SAMPLES,
            reference.runs.len(),
            reference.runs_over_travel_limit,
            1000.0 * reference.travel.mean,
            1000.0 * reference.travel.low95,
            1000.0 * reference.travel.high95,
        ));
    }
    sentences
}

/// The bars of `designs`, one group per entry of `groups` (at x = 1, 2, …), one bar per
/// design in each group, with their 95 % intervals as whiskers.
fn grouped_bars(
    designs: &[&DesignResult],
    groups: &[(u8, f64)],
    value: &dyn Fn(&ConditionResult) -> Option<MeanEstimate>,
) -> Vec<Series> {
    let width = 0.8 / designs.len().max(1) as f64;
    designs
        .iter()
        .enumerate()
        .map(|(index, design)| {
            let estimates: Vec<Option<MeanEstimate>> = groups
                .iter()
                .map(|&(class, speed)| design.at(&class_name(class), speed).and_then(value))
                .collect();
            let bands = (0..groups.len())
                .map(|group| {
                    let lower = (group + 1) as f64 - 0.4 + index as f64 * width;
                    (lower + 0.1 * width, lower + 0.9 * width)
                })
                .collect();
            Series::bars(
                design.name.clone(),
                bands,
                estimates
                    .iter()
                    .map(|estimate| estimate.map_or(f64::NAN, |estimate| estimate.mean))
                    .collect(),
            )
            .with_intervals(
                estimates
                    .iter()
                    .map(|estimate| {
                        estimate.map_or((f64::NAN, f64::NAN), |estimate| {
                            (estimate.low95, estimate.high95)
                        })
                    })
                    .collect(),
            )
        })
        .collect()
}

/// The change of a_w,z of each semi-active seat against the best passive one over every
/// condition; a_w,z of every design at the design speed; the peak travel there.
fn figure(designs: &[DesignResult]) -> Figure {
    let conditions: Vec<(u8, f64)> = SPEEDS_KMH
        .iter()
        .flat_map(|&speed| ROAD_CLASSES.iter().map(move |&class| (class, speed)))
        .collect();
    let design_speed = SPEEDS_KMH[1];
    let at_design_speed: Vec<(u8, f64)> = ROAD_CLASSES
        .iter()
        .map(|&class| (class, design_speed))
        .collect();
    let ticks = |groups: &[(u8, f64)], with_speed: bool| -> Vec<(f64, String)> {
        groups
            .iter()
            .enumerate()
            .map(|(index, &(class, speed))| {
                let label = if with_speed {
                    format!("{}, {speed} km/h", class_name(class))
                } else {
                    format!("class {}", class_name(class))
                };
                ((index + 1) as f64, label)
            })
            .collect()
    };
    let range = |groups: usize| Some((0.5, groups as f64 + 0.5));
    let all: Vec<&DesignResult> = designs.iter().collect();
    // Every design, in the same order (and so the same colours) as the other panels: the
    // best passive seat's change against itself is zero. A design whose change exceeds
    // OFF_SCALE_PERCENT somewhere would squash the others' to nothing: the axis ends there
    // and the title names it.
    const OFF_SCALE_PERCENT: f64 = 50.0;
    let change = |result: &ConditionResult| {
        Some(result.a_w_z_change_percent.unwrap_or(MeanEstimate {
            mean: 0.0,
            low95: 0.0,
            high95: 0.0,
            samples: result.runs.len(),
        }))
    };
    let estimates: Vec<(&str, Vec<MeanEstimate>)> = designs
        .iter()
        .map(|design| {
            (
                design.name.as_str(),
                design.results.iter().filter_map(change).collect(),
            )
        })
        .collect();
    let on_scale = |values: &[MeanEstimate]| values.iter().all(|v| v.high95 <= OFF_SCALE_PERCENT);
    let off_scale: Vec<&str> = estimates
        .iter()
        .filter(|(_, values)| !on_scale(values))
        .map(|(name, _)| *name)
        .collect();
    let (low, high) = estimates
        .iter()
        .filter(|(_, values)| on_scale(values))
        .flat_map(|(_, values)| values.iter())
        .fold((0.0f64, 0.0f64), |(low, high), value| {
            (low.min(value.low95), high.max(value.high95))
        });
    let short = |name: &str| {
        let name = name.split(" (").next().unwrap_or(name);
        name.trim_start_matches("semi-active, ")
            .trim_start_matches("passive, ")
            .to_string()
    };
    let mut x_label = "ISO 8608 road class and speed (one group of bars each)".to_string();
    if !off_scale.is_empty() {
        let names: Vec<String> = off_scale.iter().map(|name| short(name)).collect();
        x_label = format!(
            "ISO 8608 road class and speed; cut at the top (see the table): {}",
            names.join("; ")
        );
    }
    let mut improvement = Chart {
        title: "Change of a_w,z against the best passive seat (mean, 95 % CI)".into(),
        x_label,
        y_label: "change of a_w,z (%)".into(),
        series: grouped_bars(&all, &conditions, &change),
        x_ticks: ticks(&conditions, true),
        x_range: range(conditions.len()),
        y_range: (!off_scale.is_empty()).then_some((low, high.max(0.2 * (high - low)))),
        ..Chart::default()
    };
    improvement.series.push(Series::reference(
        "no change",
        vec![0.55, conditions.len() as f64 + 0.45],
        0.0,
    ));
    let vibration = Chart {
        title: format!("Vertical seat vibration at {design_speed} km/h (95 % CI)"),
        x_label: "ISO 8608 road class (one group of bars each)".into(),
        y_label: "a_w,z, Wk-weighted (m/s²)".into(),
        series: grouped_bars(&all, &at_design_speed, &|result| Some(result.a_w_z)),
        x_ticks: ticks(&at_design_speed, false),
        x_range: range(at_design_speed.len()),
        ..Chart::default()
    };
    let mut travel = Chart {
        title: format!("Peak seat travel at {design_speed} km/h (95 % CI)"),
        x_label: "ISO 8608 road class (one group of bars each)".into(),
        y_label: "peak |seat travel| (mm)".into(),
        series: grouped_bars(&all, &at_design_speed, &|result| {
            let scale = |value: f64| 1000.0 * value;
            Some(MeanEstimate {
                mean: scale(result.travel.mean),
                low95: scale(result.travel.low95),
                high95: scale(result.travel.high95),
                samples: result.travel.samples,
            })
        }),
        x_ticks: ticks(&at_design_speed, false),
        x_range: range(at_design_speed.len()),
        ..Chart::default()
    };
    travel.series.push(Series::reference(
        "travel limit (design road E)",
        vec![0.55, at_design_speed.len() as f64 + 0.45],
        1000.0 * TRAVEL_LIMIT,
    ));
    Figure {
        charts: vec![improvement, vibration, travel],
        width: 1200,
        height: 1500,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn estimate_of(mean: f64) -> MeanEstimate {
        MeanEstimate {
            mean,
            low95: mean - 0.1,
            high95: mean + 0.1,
            samples: 3,
        }
    }

    fn design(name: &str, scale: f64) -> DesignResult {
        let results = SPEEDS_KMH
            .iter()
            .flat_map(|&speed_kmh| {
                ROAD_CLASSES.iter().map(move |&class| {
                    let runs: Vec<RunMeasures> = (0..3)
                        .map(|sample| RunMeasures {
                            seed: sample,
                            a_w_z: scale * f64::from(class) * speed_kmh + 0.01 * f64::from(sample),
                            a_w_x: 0.1,
                            travel: 0.001 * scale * f64::from(class),
                            damper_force_rms: 1.0,
                            damper_force_peak: 2.0,
                        })
                        .collect();
                    ConditionResult {
                        road_class: class_name(class),
                        speed_kmh,
                        a_w_z: estimate_of(scale * f64::from(class) * speed_kmh),
                        a_w_x: estimate_of(0.1),
                        a8: estimate_of(0.14),
                        travel: estimate_of(0.001 * scale * f64::from(class)),
                        runs_over_travel_limit: 0,
                        damper_force_rms: estimate_of(1.0),
                        damper_force_peak: 2.0,
                        a_w_z_change_percent: None,
                        runs,
                    }
                })
            })
            .collect();
        DesignResult {
            name: name.into(),
            source: String::new(),
            tuned: Vec::new(),
            feasible: true,
            tuned_a_w_z: 0.0,
            improved_by_the_compass_search: false,
            results,
        }
    }

    /// The conditions are categories: each panel has a group of bars per condition, one bar
    /// per design standing in its group with its interval as a whisker, the groups labelled
    /// and every panel over its groups' range; the travel panel adds the limit.
    #[test]
    fn the_figure_groups_bars_by_condition_with_their_intervals() {
        let mut designs = vec![
            design("passive, GA's best", 1.0),
            design("semi-active, skyhook", 0.8),
            design("semi-active, hybrid", 0.7),
        ];
        let reference = designs[0].clone();
        for design in designs.iter_mut().skip(1) {
            paired_changes(design, &reference).unwrap();
        }
        let figure = figure(&designs);
        assert_eq!(figure.charts.len(), 3);
        let labels = |chart: &Chart| -> Vec<String> {
            chart
                .x_ticks
                .iter()
                .map(|(_, label)| label.clone())
                .collect()
        };
        assert_eq!(
            labels(&figure.charts[0]),
            [
                "C, 3 km/h",
                "D, 3 km/h",
                "E, 3 km/h",
                "C, 5 km/h",
                "D, 5 km/h",
                "E, 5 km/h"
            ]
        );
        assert_eq!(labels(&figure.charts[1]), ["class C", "class D", "class E"]);
        // Every panel has every design, in the same order (the same colours).
        for chart in &figure.charts {
            let names: Vec<&str> = chart
                .series
                .iter()
                .filter(|s| s.bars.is_some())
                .map(|s| s.label.as_str())
                .collect();
            assert_eq!(
                names,
                [
                    "passive, GA's best",
                    "semi-active, skyhook",
                    "semi-active, hybrid"
                ]
            );
        }
        for chart in &figure.charts {
            for series in chart.series.iter().filter(|s| s.bars.is_some()) {
                let intervals = series.intervals.as_ref().expect("whiskers");
                for (&y, &(low, high)) in series.y.iter().zip(intervals) {
                    assert!(low <= y && y <= high, "{}", chart.title);
                }
            }
        }
        // Skyhook's change on class D at 3 km/h: 0.8 against 1, the same offsets per sample.
        assert_eq!(figure.charts[0].series[0].y[1], 0.0);
        assert_eq!(figure.charts[0].y_range, None);
        let change = figure.charts[0].series[1].y[1];
        assert!(change < -19.0 && change > -21.0, "{change}");
        let travel = figure.charts.last().unwrap();
        let limit = travel
            .series
            .iter()
            .find(|s| s.reference)
            .expect("the limit");
        assert!(limit.y.iter().all(|&y| y == 1000.0 * TRAVEL_LIMIT));
        harness_core::plot::validate(&figure).unwrap();
    }

    /// A design whose change is far beyond the others' does not squash them: the axis ends
    /// at the others' range and the title names it.
    #[test]
    fn a_design_far_beyond_the_others_is_named_off_the_scale() {
        let mut designs = vec![
            design("passive, GA's best", 1.0),
            design("semi-active, skyhook", 0.9),
            design("semi-active, groundhook", 3.0),
        ];
        let reference = designs[0].clone();
        for design in designs.iter_mut().skip(1) {
            paired_changes(design, &reference).unwrap();
        }
        let chart = &figure(&designs).charts[0];
        assert!(
            chart
                .x_label
                .ends_with("cut at the top (see the table): groundhook"),
            "{}",
            chart.x_label
        );
        let (low, high) = chart.y_range.expect("a range");
        assert!(low < -10.0 && high < 50.0, "{low} {high}");
    }

    /// The verdicts follow the intervals: lower where the interval lies below zero, not told
    /// apart where it holds zero; the best law is named against the next.
    #[test]
    fn the_verdicts_follow_the_intervals() {
        let mut designs = vec![
            design("passive, GA's best", 1.0),
            design("semi-active, skyhook", 0.8),
            design("semi-active, groundhook", 1.0),
        ];
        let reference = designs[0].clone();
        for design in designs.iter_mut().skip(1) {
            paired_changes(design, &reference).unwrap();
        }
        // Groundhook equal to the passive seat but for noise on one sample of each condition.
        for result in &mut designs[2].results {
            result.runs[0].a_w_z *= 1.001;
            result.runs[1].a_w_z *= 0.999;
        }
        let groundhook_reference = designs[0].clone();
        paired_changes(&mut designs[2], &groundhook_reference).unwrap();
        let sentences = verdicts(&designs, "E", 5.0);
        assert_eq!(sentences.len(), 4, "{sentences:?}");
        assert!(!sentences
            .iter()
            .any(|sentence| sentence.contains("semi−active")));
        assert!(
            sentences[0].contains("is lower by 20.0 %"),
            "{}",
            sentences[0]
        );
        assert!(
            sentences[0].contains("lower in 6, higher in 0, not told apart in 0"),
            "{}",
            sentences[0]
        );
        assert!(
            sentences[1].contains("is not told apart from it"),
            "{}",
            sentences[1]
        );
        assert!(
            sentences[2].starts_with("On the design road the skyhook law is the best"),
            "{}",
            sentences[2]
        );
    }

    /// Every condition has its own road seeds, none of them a tuning seed.
    #[test]
    fn no_two_conditions_share_a_road_and_none_is_tuned_on() {
        let mut seen = std::collections::HashSet::new();
        for seed in tuning_seeds() {
            assert!(seen.insert(seed));
        }
        for (speed_index, _) in SPEEDS_KMH.iter().enumerate() {
            for &class in &ROAD_CLASSES {
                for seed in judging_seeds(class, speed_index) {
                    assert!(seen.insert(seed), "seed {seed} twice");
                }
            }
        }
        assert_eq!(
            seen.len(),
            TUNING_SAMPLES + JUDGING_SAMPLES * SPEEDS_KMH.len() * ROAD_CLASSES.len()
        );
    }
}
