//! The parameter study of the paper's section III: the Table II baseline, seat stiffness
//! and damping variants, the case without seat suspension, and the optimum.

use serde::Serialize;

use harness_core::fmu::{Assignment, Experiment, Fmu, FmuError, Session};
use harness_core::iso2631::{comfort_label, evaluate_axis, Iso2631Error, Weighting};
use harness_core::plot::{Chart, Figure, PlotError, Series};
use harness_core::signal::{peak_magnitude, root_mean_square};

use crate::published;

/// k2 standing for "k2 → ∞" in the no-suspension case: 100 times Table II's 10 000 N/m.
/// The seat–ground mode it makes (about 18 Hz for m2 = 80 kg) is still resolved by RK4 at
/// Δt = 0.002 s (ωΔt ≈ 0.22). In the published topology k2 joins the seat to the ground, so a
/// stiffer k2 holds the seat to the ground: its motion vanishes as k2 grows.
pub const NO_SUSPENSION_STIFFNESS: f64 = 1.0e6;

/// Which case a result is: the report finds cases by key, never by their display name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CaseKey {
    Baseline,
    SoftSeat,
    MediumSeat,
    StiffSeat,
    LightDamping,
    TableDamping,
    HeavyDamping,
    NoSuspension,
    PaperOptimum,
    OurOptimum,
    HalfCarBaseline,
    HalfCarOptimum,
}

/// One case of the study: its key, a name for people and the parameters it changes from
/// Table II.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StudyCase {
    pub key: CaseKey,
    pub name: String,
    pub settings: Vec<(String, f64)>,
}

impl StudyCase {
    pub fn new(key: CaseKey, name: &str, settings: &[(&str, f64)]) -> StudyCase {
        StudyCase {
            key,
            name: name.to_string(),
            settings: settings
                .iter()
                .map(|(name, value)| (name.to_string(), *value))
                .collect(),
        }
    }
}

/// The result of `key` among `results`.
pub fn find_case(results: &[CaseResult], key: CaseKey) -> Option<&CaseResult> {
    results.iter().find(|result| result.case.key == key)
}

/// The cases of section III.B, in the paper's order, then the optimum.
pub fn paper_cases() -> Vec<StudyCase> {
    vec![
        StudyCase::new(CaseKey::Baseline, "Table II baseline", &[]),
        StudyCase::new(CaseKey::SoftSeat, "k2 = 3000 N/m", &[("k2", 3000.0)]),
        StudyCase::new(CaseKey::MediumSeat, "k2 = 5000 N/m", &[("k2", 5000.0)]),
        StudyCase::new(CaseKey::StiffSeat, "k2 = 7000 N/m", &[("k2", 7000.0)]),
        StudyCase::new(CaseKey::LightDamping, "c2 = 100 N.s/m", &[("c2", 100.0)]),
        StudyCase::new(CaseKey::TableDamping, "c2 = 400 N.s/m", &[("c2", 400.0)]),
        StudyCase::new(CaseKey::HeavyDamping, "c2 = 600 N.s/m", &[("c2", 600.0)]),
        StudyCase::new(
            CaseKey::NoSuspension,
            "no suspension (c2 = 0, k2 = 1e6)",
            &[("c2", 0.0), ("k2", NO_SUSPENSION_STIFFNESS)],
        ),
        StudyCase::new(
            CaseKey::PaperOptimum,
            "paper's optimum",
            &published::OPTIMUM,
        ),
    ]
}

/// The traces a case keeps for the figures.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CaseTraces {
    pub times: Vec<f64>,
    pub seat_displacement: Vec<f64>,
    pub frame_displacement: Vec<f64>,
    pub pitch_angle: Vec<f64>,
    pub seat_acceleration: Vec<f64>,
}

/// The measures of one case.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseResult {
    pub case: StudyCase,
    /// Unweighted r.m.s. seat acceleration over every sample (the paper's measure), m/s².
    pub rms: f64,
    /// Wk-weighted r.m.s. seat acceleration (ISO 2631-1), m/s².
    pub a_w: f64,
    /// Vibration dose value of the Wk-weighted seat acceleration, m/s^1.75.
    pub vdv: f64,
    /// Wd-weighted r.m.s. fore-aft seat acceleration (the half-car and the full vehicle; 0
    /// for the paper's model, which is vertical), m/s².
    pub a_w_x: f64,
    /// Wd-weighted r.m.s. lateral seat acceleration (the full vehicle; 0 for the models that
    /// do not roll), m/s².
    pub a_w_y: f64,
    /// A(8) for 8 h a day of the run: the largest of 1.4·a_wx, 1.4·a_wy and a_wz, m/s².
    pub a8: f64,
    /// The fraction of the run each tyre spent off the road (front, rear; the half-car).
    pub contact_loss: [f64; 2],
    /// The fraction of the run the seat spent on its end-stops (the half-car and the full
    /// vehicle).
    pub time_on_end_stops: f64,
    /// What the FMU warned of during the case's run, each once.
    pub warnings: Vec<String>,
    pub peak_seat_displacement: f64,
    pub peak_frame_displacement: f64,
    /// Frame pitch at the end of the run, rad.
    pub final_pitch: f64,
    /// The vibration total value for comfort over the seat's axes, √(a_wx² + a_wy² + a_wz²) with
    /// ISO 2631-1's comfort factors 1 (8.2.3); a_w for the paper's vertical model, m/s².
    pub a_v: f64,
    /// The largest seat travel (the seat relative to its mounting on the frame), m: what a
    /// seat's stroke limits, unlike its displacement over the ground.
    pub peak_seat_travel: f64,
    /// ISO 2631-1 Annex C comfort reaction for a_v.
    pub comfort: String,
    #[serde(skip)]
    pub traces: CaseTraces,
}

#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    #[error("case \"{case}\": {source}")]
    Fmu { case: String, source: FmuError },
    #[error("case \"{case}\": {source}")]
    Iso2631 { case: String, source: Iso2631Error },
    #[error(transparent)]
    Plot(#[from] PlotError),
    #[error("writing {path}: {reason}")]
    Write { path: String, reason: String },
}

const RECORDED: [&str; 10] = [
    "seat_acceleration",
    "seat_end_stop_force",
    "seat_acceleration_y",
    "seat_displacement",
    "seat_travel",
    "frame_displacement",
    "pitch_angle",
    "seat_acceleration_x",
    "front_contact_loss_fraction",
    "rear_contact_loss_fraction",
];

/// Runs every case on one FMU instance (reset between cases).
pub fn run_study(
    fmu: &Fmu,
    cases: &[StudyCase],
    experiment: &Experiment,
) -> Result<Vec<CaseResult>, StudyError> {
    let recorded: Vec<String> = RECORDED.iter().map(|name| name.to_string()).collect();
    let mut session = Session::new(fmu, &recorded).map_err(|source| StudyError::Fmu {
        case: "(instantiation)".into(),
        source,
    })?;
    let sample_rate_hz = 1.0 / experiment.step_size;
    cases
        .iter()
        .map(|case| {
            let fmu_error = |source| StudyError::Fmu {
                case: case.name.clone(),
                source,
            };
            let iso_error = |source| StudyError::Iso2631 {
                case: case.name.clone(),
                source,
            };
            let assignments = case
                .settings
                .iter()
                .map(|(name, value)| Assignment::real(&fmu.info, name, *value))
                .collect::<Result<Vec<_>, _>>()
                .map_err(fmu_error)?;
            let trace = session.run(&assignments, experiment).map_err(fmu_error)?;
            let column = |name: &str| trace.column(name).unwrap_or_default().to_vec();
            let traces = CaseTraces {
                times: trace.times.clone(),
                seat_displacement: column("seat_displacement"),
                frame_displacement: column("frame_displacement"),
                pitch_angle: column("pitch_angle"),
                seat_acceleration: column("seat_acceleration"),
            };
            let summary = evaluate_axis(&traces.seat_acceleration, sample_rate_hz, Weighting::Wk)
                .map_err(iso_error)?;
            let fore_aft = evaluate_axis(
                &column("seat_acceleration_x"),
                sample_rate_hz,
                Weighting::Wd,
            )
            .map_err(iso_error)?;
            let lateral = evaluate_axis(
                &column("seat_acceleration_y"),
                sample_rate_hz,
                Weighting::Wd,
            )
            .map_err(iso_error)?;
            let last = |name: &str| trace.column(name).and_then(|values| values.last().copied());
            let a_v = (fore_aft.a_w.powi(2) + lateral.a_w.powi(2) + summary.a_w.powi(2)).sqrt();
            Ok(CaseResult {
                case: case.clone(),
                rms: root_mean_square(&traces.seat_acceleration),
                a_w: summary.a_w,
                vdv: summary.vdv,
                a_w_x: fore_aft.a_w,
                a_w_y: lateral.a_w,
                a8: (1.4 * fore_aft.a_w).max(1.4 * lateral.a_w).max(summary.a_w),
                contact_loss: [
                    last("front_contact_loss_fraction").unwrap_or_default(),
                    last("rear_contact_loss_fraction").unwrap_or_default(),
                ],
                time_on_end_stops: {
                    let forces = column("seat_end_stop_force");
                    let on = forces.iter().filter(|force| **force != 0.0).count();
                    on as f64 / forces.len().max(1) as f64
                },
                warnings: trace.warnings.clone(),
                peak_seat_displacement: peak_magnitude(&traces.seat_displacement),
                peak_frame_displacement: peak_magnitude(&traces.frame_displacement),
                final_pitch: traces.pitch_angle.last().copied().unwrap_or_default(),
                a_v,
                peak_seat_travel: peak_magnitude(&column("seat_travel")),
                comfort: comfort_label(a_v).map_err(iso_error)?,
                traces,
            })
        })
        .collect()
}

/// The study table as Markdown.
pub fn markdown_table(results: &[CaseResult]) -> String {
    // The fore-aft axis and the tyres exist in the half-car and the full vehicle only, the
    // lateral axis in the full vehicle.
    let half_car = results.iter().any(|result| result.a_w_x > 0.0);
    let lateral = results.iter().any(|result| result.a_w_y > 0.0);
    // The comfort judged from a_v over the axes (a_w where the model has one axis); the
    // half-car's seat travel beside its displacement, as its design limits are on the travel.
    let mut table = String::from(
        "| case | unweighted RMS (m/s²) | a_w Wk (m/s²) | VDV (m/s^1.75) | peak seat displacement (m) | peak frame displacement (m) | pitch at end (rad) |",
    );
    if lateral {
        table.push_str(" a_w Wd, lateral (m/s²) |");
    }
    if half_car {
        table.push_str(
            " a_w Wd, fore-aft (m/s²) | a_v, comfort (m/s²) | A(8), 8 h (m/s²) | peak seat travel (m) | tyres off the road (front, rear) | seat on its end-stops | comfort (Annex C, a_v) |",
        );
    } else {
        table.push_str(" comfort (Annex C, a_w) |");
    }
    table.push_str("\n|---|---|---|---|---|---|---|---|");
    if lateral {
        table.push_str("---|");
    }
    if half_car {
        table.push_str("---|---|---|---|---|---|");
    }
    table.push('\n');
    for result in results {
        table.push_str(&format!(
            "| {} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} | {:.3} |",
            result.case.name,
            result.rms,
            result.a_w,
            result.vdv,
            result.peak_seat_displacement,
            result.peak_frame_displacement,
            result.final_pitch,
        ));
        if lateral {
            table.push_str(&format!(" {:.4} |", result.a_w_y));
        }
        if half_car {
            table.push_str(&format!(
                " {:.4} | {:.4} | {:.4} | {:.4} | {:.2} %, {:.2} % | {:.2} % of the run | {} |",
                result.a_w_x,
                result.a_v,
                result.a8,
                result.peak_seat_travel,
                100.0 * result.contact_loss[0],
                100.0 * result.contact_loss[1],
                100.0 * result.time_on_end_stops,
                result.comfort
            ));
        } else {
            table.push_str(&format!(" {} |", result.comfort));
        }
        table.push('\n');
    }
    table
}

/// Fig. 3 drawn again: seat displacement over time for every case but the optimum. Cases
/// whose traces are the same (a case that sets Table II's own value) share one curve, named
/// for all of them, so that none hides under another.
pub fn seat_displacement_figure(results: &[CaseResult]) -> Figure {
    let mut series: Vec<Series> = Vec::new();
    let mut traces: Vec<&[f64]> = Vec::new();
    for result in results
        .iter()
        .filter(|result| result.case.key != CaseKey::PaperOptimum)
    {
        let trace = result.traces.seat_displacement.as_slice();
        match traces.iter().position(|earlier| *earlier == trace) {
            Some(index) => {
                let label = &mut series[index].label;
                label.push_str(" = ");
                label.push_str(&result.case.name);
            }
            None => {
                traces.push(trace);
                series.push(Series::new(
                    result.case.name.clone(),
                    result.traces.times.clone(),
                    result.traces.seat_displacement.clone(),
                ));
            }
        }
    }
    Figure {
        charts: vec![Chart {
            title: "Seat displacement z2 for the cases of section III (Fig. 3)".into(),
            x_label: "time (s)".into(),
            y_label: "z2 (m)".into(),
            series,
            ..Chart::default()
        }],
        width: 1200,
        height: 600,
    }
}

/// Fig. 4 drawn again: frame displacement, pitch and seat displacement of the given cases.
pub fn optimum_figure(results: &[&CaseResult]) -> Figure {
    let panel = |title: &str, y_label: &str, pick: fn(&CaseTraces) -> &Vec<f64>| Chart {
        title: title.into(),
        x_label: "time (s)".into(),
        y_label: y_label.into(),
        series: results
            .iter()
            .map(|result| {
                Series::new(
                    result.case.name.clone(),
                    result.traces.times.clone(),
                    pick(&result.traces).clone(),
                )
            })
            .collect(),
        ..Chart::default()
    };
    Figure {
        charts: vec![
            panel(
                "Frame displacement z1 after optimisation (Fig. 4)",
                "z1 (m)",
                |traces| &traces.frame_displacement,
            ),
            panel("Frame pitch θ1", "θ1 (rad)", |traces| &traces.pitch_angle),
            panel("Seat displacement z2", "z2 (m)", |traces| {
                &traces.seat_displacement
            }),
        ],
        width: 1100,
        height: 1100,
    }
}

/// Runs the study, with `common` settings before each case's own, and writes its table
/// (`study.md`, `study.json`) and figures (Fig. 3 and 4) into `out`.
pub fn run_and_write_study(
    fmu: &Fmu,
    common: &[(String, f64)],
    experiment: &Experiment,
    out: &std::path::Path,
) -> Result<Vec<CaseResult>, StudyError> {
    let cases: Vec<_> = paper_cases()
        .into_iter()
        .map(|mut case| {
            let mut settings = common.to_vec();
            settings.append(&mut case.settings);
            case.settings = settings;
            case
        })
        .collect();
    let results = run_study(fmu, &cases, experiment)?;
    let write_error = |name: &str, reason: String| StudyError::Write {
        path: out.join(name).display().to_string(),
        reason,
    };
    std::fs::create_dir_all(out).map_err(|error| write_error("", error.to_string()))?;
    let model = if results.iter().any(|result| result.a_w_y > 0.0) {
        "the full vehicle (heave, pitch and roll on two wheel tracks) on an ISO 8608 road"
    } else if results.iter().any(|result| result.a_w_x > 0.0) {
        "the half-car model on an ISO 8608 road"
    } else {
        "the paper's model"
    };
    let document = format!(
        "# The parameter study of section III\n\nEach case of the paper's section III \
         (Table II's seat; three seat stiffnesses, three dampings, no suspension and the \
         paper's optimum) \
         simulated for {} s at a step of {} s on {model}, with its seat's ride: the \
         unweighted r.m.s. (the paper's measure) and ISO 2631-1's weighted values, its \
         displacements and the comfort reaction of Annex C. Fig. 3 \
         (`seat_displacement.png`) draws every case's seat displacement, Fig. 4 \
         (`optimum.png`) the paper's optimum.\n\n{}",
        harness_core::number_format::significant(experiment.stop_time - experiment.start_time, 6),
        harness_core::number_format::significant(experiment.step_size, 6),
        markdown_table(&results)
    );
    harness_core::atomic_files::write_atomically(&out.join("study.md"), document.as_bytes())
        .map_err(|error| write_error("study.md", error.to_string()))?;
    let json = serde_json::to_string_pretty(&results)
        .map_err(|error| write_error("study.json", error.to_string()))?;
    harness_core::atomic_files::write_atomically(&out.join("study.json"), json.as_bytes())
        .map_err(|error| write_error("study.json", error.to_string()))?;
    harness_core::plot::save(
        &seat_displacement_figure(&results),
        &out.join("seat_displacement"),
    )?;
    let optimum: Vec<&CaseResult> = results
        .iter()
        .filter(|result| result.case.key == CaseKey::PaperOptimum)
        .collect();
    harness_core::plot::save(&optimum_figure(&optimum), &out.join("optimum"))?;
    Ok(results)
}
