//! The reproduction of the paper: its study, its GA from several seeds (each answer checked),
//! the spectra, the half-car's seat design and the published model's flaws, run on the FMU
//! into one typed [`Report`], with the figures written beside it.

use std::path::{Path, PathBuf};

use harness_core::analysis::spectral::{analyse, SpectralError, SpectralOptions, SpectralReport};
use harness_core::fmu::{Experiment, Fmu, FmuError};
use harness_core::optimize::design::{
    optimize, write_outputs, DesignError, OptimizeReport, OptimizeSettings,
};
use harness_core::optimize::objective::{ObjectiveKind, PeakConstraint};
use harness_core::optimize::GenerationRecord;
use harness_core::plot::PlotError;

use crate::model::PaperModel;
use crate::published;
use crate::report::{
    Comparison, FlawsSection, GaRun, GaSection, HalfCarSection, NamedValue, Report, SpectrumEntry,
    StudySection,
};
use crate::sentences::{self, CheckedAnswer, Sentences};
use crate::study::{
    find_case, optimum_figure, run_and_write_study, run_study, CaseKey, CaseResult, StudyCase,
    StudyError, NO_SUSPENSION_STIFFNESS,
};

/// The half-car comparison: an ISO 8608 class E road (a very poor field track); the seat's
/// stiffness and damping over Table III's bounds at Table II's seat mass and speed (the
/// operator's mass and the harvesting speed are not choices of the seat's designer); the seat
/// travel limited to ±25 mm (half of a typical ±50 mm seat-suspension stroke) and the static
/// sag m2·g/k2 to 50 mm (a mechanical seat must stay within its stroke under the operator's
/// weight). Both limits are assumed design figures.
pub const HALF_CAR_ROAD_CLASS: f64 = 5.0;
pub const HALF_CAR_TRAVEL_LIMIT: f64 = 0.025;
pub const HALF_CAR_SAG_LIMIT: f64 = 0.05;

/// What the reproduction runs.
#[derive(Debug, Clone)]
pub struct ReproduceSettings {
    /// The report folder.
    pub out: PathBuf,
    /// One GA run per seed.
    pub seeds: Vec<u64>,
    pub population: usize,
    pub generations: usize,
    /// Worker threads (0: one per core).
    pub threads: usize,
    /// The semi-active seat's SSP system (`examples/semi-active.ssp`); without one the
    /// report has no semi-active section.
    pub semi_active_system: Option<PathBuf>,
}

#[derive(Debug, thiserror::Error)]
pub enum ReproduceError {
    #[error(transparent)]
    Fmu(#[from] FmuError),
    #[error(transparent)]
    Study(#[from] StudyError),
    #[error(transparent)]
    Design(#[from] DesignError),
    #[error(transparent)]
    Spectral(#[from] SpectralError),
    #[error(transparent)]
    Plot(#[from] PlotError),
    #[error(transparent)]
    Expected(#[from] crate::expected_section::ExpectedSectionError),
    #[error(transparent)]
    SemiActive(#[from] crate::semi_active::SemiActiveError),
    #[error(transparent)]
    ThreeAxes(#[from] crate::three_axes_section::ThreeAxesError),
    #[error(transparent)]
    Ssp(#[from] harness_core::cosim::ssp::SspError),
    #[error("{0}")]
    Settings(String),
}

/// Reports progress: a stage's name, and the GA's generations.
pub trait Progress {
    fn stage(&mut self, name: &str);
    /// A GA run of `generations` starts; returns the callback for its generations.
    fn generations(&mut self, generations: usize) -> Box<dyn FnMut(&GenerationRecord) + '_>;
    /// The GA run has ended.
    fn finished(&mut self) {}
}

fn table_three_settings(settings: &ReproduceSettings, seed: u64) -> OptimizeSettings {
    OptimizeSettings {
        variables: published::TABLE_III
            .iter()
            .map(|text| text.to_string())
            .collect(),
        population: settings.population,
        generations: settings.generations,
        seed,
        stall: None,
        objective: ObjectiveKind::Raw,
        output: "seat_acceleration".into(),
        axes: Vec::new(),
        constraints: Vec::new(),
        set: Vec::new(),
        cases: Vec::new(),
        stop: 10.0,
        step: 0.002,
        threads: settings.threads,
        no_check: false,
        time_limit_s: None,
        isolation: None,
    }
}

fn half_car_settings(settings: &ReproduceSettings) -> OptimizeSettings {
    OptimizeSettings {
        variables: published::TABLE_III[1..3]
            .iter()
            .map(|text| text.to_string())
            .collect(),
        set: vec![
            "model=half_car".into(),
            format!("road_class={HALF_CAR_ROAD_CLASS}"),
        ],
        constraints: vec![
            PeakConstraint {
                output: "seat_travel".into(),
                limit: HALF_CAR_TRAVEL_LIMIT,
            },
            PeakConstraint {
                output: "seat_static_deflection".into(),
                limit: HALF_CAR_SAG_LIMIT,
            },
        ],
        ..table_three_settings(settings, settings.seeds.first().copied().unwrap_or(1))
    }
}

fn run_optimisation(
    fmu: &Fmu,
    settings: &OptimizeSettings,
    progress: &mut dyn Progress,
) -> Result<OptimizeReport, ReproduceError> {
    let report = {
        let mut on_generation = progress.generations(settings.generations);
        optimize(fmu, settings, |record| on_generation(record))?
    };
    progress.finished();
    Ok(report)
}

fn spectrum(
    fmu: &Fmu,
    case: &CaseResult,
    out: &Path,
    name: &str,
    title: &str,
) -> Result<SpectrumEntry, ReproduceError> {
    let values = case.case.settings.iter().cloned().collect();
    let explanations = PaperModel::from_values(&fmu.info, &values)
        .map(|model| model.peak_explanations())
        .unwrap_or_default();
    let samples = &case.traces.seat_acceleration;
    // The paper's 1024-sample segments, longer where the lowest mode needs it.
    let options = SpectralOptions {
        segment_length: harness_core::analysis::spectral::segment_for_modes(
            500.0,
            samples.len(),
            &explanations,
            SpectralOptions::default().segment_length,
        ),
        ..SpectralOptions::default()
    };
    let report: SpectralReport = analyse(samples, 500.0, &options, &explanations)?;
    harness_core::plot::save(
        &report.figure(&format!("Seat acceleration, {}", case.case.name)),
        &out.join(name),
    )?;
    Ok(SpectrumEntry {
        title: title.to_string(),
        text: report.to_text(),
        image: format!("{name}.png"),
        report,
    })
}

fn peak_after(times: &[f64], values: &[f64], after: f64) -> f64 {
    times
        .iter()
        .zip(values)
        .filter(|(time, _)| **time >= after)
        .fold(0.0, |peak: f64, (_, value)| peak.max(value.abs()))
}

fn start_value(fmu: &Fmu, name: &str) -> f64 {
    fmu.info
        .variable(name)
        .and_then(|variable| variable.start.as_ref()?.parse().ok())
        .unwrap_or(f64::NAN)
}

fn require(results: &[CaseResult], key: CaseKey) -> Result<&CaseResult, ReproduceError> {
    find_case(results, key)
        .ok_or_else(|| ReproduceError::Settings(format!("the study has no {key:?} case")))
}

/// Runs everything and returns the report; the figures and the GA's files are written into
/// `settings.out` on the way.
pub fn reproduce(
    fmu: &Fmu,
    settings: &ReproduceSettings,
    progress: &mut dyn Progress,
) -> Result<Report, ReproduceError> {
    let out = &settings.out;
    std::fs::create_dir_all(out).map_err(|error| {
        ReproduceError::Settings(format!("creating {}: {error}", out.display()))
    })?;
    let experiment = Experiment::new(0.0, 10.0, 0.002)?;

    progress.stage("study: the cases of section III");
    let study = run_and_write_study(fmu, &[], &experiment, &out.join("study"))?;

    let mut ga_reports: Vec<OptimizeReport> = Vec::new();
    for &seed in &settings.seeds {
        progress.stage(&format!("genetic algorithm, seed {seed}"));
        let report = run_optimisation(fmu, &table_three_settings(settings, seed), progress)?;
        write_outputs(&report, &out.join(format!("ga-seed-{seed}")))?;
        ga_reports.push(report);
    }
    // Our optimum: the best answer after its check (the compass search's design where it
    // beat its GA answer).
    let runs: Vec<GaRun> = ga_reports.iter().map(GaRun::from_report).collect();
    let answers: Vec<CheckedAnswer> = runs.iter().map(CheckedAnswer::of).collect();
    let best_checked = answers
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.objective.total_cmp(&b.1.objective))
        .map(|(index, _)| index)
        .ok_or_else(|| ReproduceError::Settings("no GA seed given".into()))?;
    let checked_report = &ga_reports[best_checked];
    let ours_values: Vec<NamedValue> = {
        let values = match (&checked_report.check, answers[best_checked].improved_by) {
            (Some(check), Some(_)) => &check.best,
            _ => &checked_report.result.best_values,
        };
        checked_report
            .result
            .variables
            .iter()
            .zip(values)
            .map(|(variable, value)| NamedValue {
                name: variable.name().to_string(),
                value: *value,
            })
            .collect()
    };
    let our_optimum = StudyCase {
        key: CaseKey::OurOptimum,
        name: "our optimum".into(),
        settings: ours_values
            .iter()
            .map(|named| (named.name.clone(), named.value))
            .collect(),
    };
    let ours = run_study(fmu, &[our_optimum], &experiment)?.remove(0);
    let paper = require(&study, CaseKey::PaperOptimum)?;
    let baseline = require(&study, CaseKey::Baseline)?;
    let soft = require(&study, CaseKey::SoftSeat)?;
    let rigid = require(&study, CaseKey::NoSuspension)?;
    harness_core::plot::save(&optimum_figure(&[paper, &ours]), &out.join("optimum"))?;

    progress.stage("spectra");
    let baseline_spectrum = spectrum(fmu, baseline, out, "spectrum-baseline", "Table II baseline")?;
    let optimum_spectrum = spectrum(fmu, &ours, out, "spectrum-optimum", "our optimum")?;

    progress.stage("genetic algorithm on the half-car");
    let half_car = run_optimisation(fmu, &half_car_settings(settings), progress)?;
    write_outputs(&half_car, &out.join("ga-half-car"))?;
    let road = vec![
        ("model".to_string(), 2.0),
        ("road_class".to_string(), HALF_CAR_ROAD_CLASS),
    ];
    let mut optimum_settings = road.clone();
    optimum_settings.extend(
        half_car
            .result
            .best_by_name
            .iter()
            .map(|(name, value)| (name.clone(), *value)),
    );
    let half_car_results = run_study(
        fmu,
        &[
            StudyCase {
                key: CaseKey::HalfCarBaseline,
                name: "half-car, Table II seat".into(),
                settings: road.clone(),
            },
            StudyCase {
                key: CaseKey::HalfCarOptimum,
                name: "half-car GA optimum".into(),
                settings: optimum_settings,
            },
        ],
        &experiment,
    )?;
    let half_car_optimum = require(&half_car_results, CaseKey::HalfCarOptimum)?;
    let half_car_spectrum = spectrum(
        fmu,
        half_car_optimum,
        out,
        "spectrum-half-car",
        "half-car GA optimum",
    )?;
    let half_car_study = run_and_write_study(fmu, &road, &experiment, &out.join("study-half-car"))?;

    progress.stage("half-car on expected values: seat design, tyres, speed guidance");
    let expected = crate::expected_section::expected_section(
        fmu,
        HALF_CAR_ROAD_CLASS as u8,
        [published::TABLE_III[1], published::TABLE_III[2]],
        crate::expected_design::DesignLimits {
            travel: HALF_CAR_TRAVEL_LIMIT,
            sag: HALF_CAR_SAG_LIMIT,
        },
        &harness_core::optimize::GaOptions {
            population_size: settings.population,
            generations: settings.generations,
            ..harness_core::optimize::GaOptions::default()
        },
        &settings.seeds,
        out,
    )?;

    progress.stage("the machine in three dimensions: three models, three axes, end-stops");
    let three_axes = crate::three_axes_section::three_axes_section(fmu, baseline.a_w)?;

    let semi_active = match &settings.semi_active_system {
        None => None,
        Some(path) => {
            progress.stage("semi-active seat: the system");
            let system = harness_core::cosim::load(path, &fmu.limits)?;
            Some(crate::semi_active::semi_active_section(
                fmu,
                &system,
                &crate::semi_active::SemiActiveSettings {
                    seed: settings.seeds.first().copied().unwrap_or(1),
                    threads: settings.threads,
                    ..crate::semi_active::SemiActiveSettings::default()
                },
                out,
                progress,
            )?)
        }
    };

    progress.stage("pitch drift");
    let long = Experiment::new(0.0, 60.0, 0.002)?;
    let long_run = harness_core::fmu::simulate(fmu, &[], &long, &["pitch_angle".to_string()])?;
    let pitch_at_60 = long_run
        .column("pitch_angle")
        .and_then(|column| column.last().copied())
        .unwrap_or_default();

    let half_car_run = GaRun::from_report(&half_car);
    let interior: Vec<String> = half_car
        .result
        .variables
        .iter()
        .map(|variable| variable.name().to_string())
        .filter(|name| {
            half_car
                .check
                .as_ref()
                .is_some_and(|check| !check.at_bounds.iter().any(|bound| bound == name))
        })
        .collect();
    let rms_of = |key| find_case(&half_car_study, key).map(|result| result.rms);
    let rigid_worse = matches!(
        (rms_of(CaseKey::NoSuspension), rms_of(CaseKey::Baseline)),
        (Some(rigid), Some(base)) if rigid > base
    );
    let paper_rank = rms_of(CaseKey::PaperOptimum).map(|rms| {
        half_car_study
            .iter()
            .filter(|result| result.rms > rms)
            .count()
            + 1
    });

    let sentences = {
        let values_text = ours_values
            .iter()
            .map(|named| format!("{} = {:.2}", named.name, named.value))
            .collect::<Vec<_>>()
            .join(", ");
        let designed = expected.seats.get(1);
        Sentences {
            ours_origin: sentences::ours_origin(&answers[best_checked]),
            confirmation: sentences::confirmation(&answers),
            corner: sentences::corner(&answers),
            paper_verdict: sentences::paper_verdict(ours.rms, paper.rms, &values_text),
            optimum_rms_row: sentences::optimum_rms_row(ours.rms, published::OPTIMUM_RMS),
            optimum_design_row: sentences::optimum_design_row(&answers[best_checked]),
            frame_row: sentences::size_comparison(
                paper.peak_frame_displacement,
                published::FRAME_OSCILLATION,
            ),
            pitch_row: format!(
                "{}: the pitch has no stiffness or damping and drifts (below)",
                sentences::size_comparison(paper.final_pitch, published::PITCH_AT_OPTIMUM)
            ),
            seat_row: sentences::seat_row(
                peak_after(
                    &paper.traces.times,
                    &paper.traces.seat_displacement,
                    published::SEAT_SETTLING_TIME,
                ),
                published::SEAT_VIBRATION_TO_MM,
            ),
            soft_row: sentences::size_comparison(
                soft.peak_seat_displacement,
                published::SOFT_SEAT_DISPLACEMENT,
            ),
            rigid_row: sentences::rigid_row(
                rigid.peak_seat_displacement,
                baseline.peak_seat_displacement,
                rigid.rms,
                baseline.rms,
            ),
            seeds_agree: sentences::seeds_agree(settings.seeds.len(), expected.designs_agree),
            half_car_check: sentences::half_car_check(&half_car_run),
            expected_limits: match expected.seats.first() {
                Some(baseline_seat) => sentences::expected_limits(
                    baseline_seat,
                    designed,
                    HALF_CAR_TRAVEL_LIMIT,
                    HALF_CAR_SAG_LIMIT,
                ),
                None => String::new(),
            },
        }
    };

    Ok(Report {
        fmu: fmu.path.display().to_string(),
        published: crate::report::Published::new(),
        comparison: Comparison {
            paper_frame_after_settling: peak_after(
                &paper.traces.times,
                &paper.traces.frame_displacement,
                published::FRAME_SETTLING_TIME,
            ),
            paper_seat_after_settling: peak_after(
                &paper.traces.times,
                &paper.traces.seat_displacement,
                published::SEAT_SETTLING_TIME,
            ),
            paper: paper.clone(),
            baseline: baseline.clone(),
            soft_seat: soft.clone(),
            no_suspension: rigid.clone(),
        },
        study: StudySection {
            table: crate::study::markdown_table(&study),
            no_suspension_stiffness: NO_SUSPENSION_STIFFNESS,
            cases: study.clone(),
        },
        ga: GaSection {
            population: checked_report.result.options.population_size,
            generations: checked_report.result.options.generations,
            runs,
            ours,
            ours_values,
        },
        spectra: vec![baseline_spectrum, optimum_spectrum],
        half_car: HalfCarSection {
            road_class: ["A", "B", "C", "D", "E", "F", "G", "H"][HALF_CAR_ROAD_CLASS as usize - 1]
                .to_string(),
            travel_limit: HALF_CAR_TRAVEL_LIMIT,
            sag_limit: HALF_CAR_SAG_LIMIT,
            table: crate::study::markdown_table(&half_car_results),
            cases: half_car_results.clone(),
            run: half_car_run,
            interior,
            study_table: crate::study::markdown_table(&half_car_study),
            study_cases: half_car_study.len(),
            rigid_worse,
            paper_rank,
            spectrum: half_car_spectrum,
        },
        expected,
        three_axes,
        semi_active,
        sentences,
        flaws: FlawsSection {
            baseline_pitch: baseline.final_pitch,
            paper_pitch: paper.final_pitch,
            pitch_at_60,
            baseline_rms: baseline.rms,
            no_suspension_rms: rigid.rms,
            random_amplitude: start_value(fmu, "Ar"),
            sinusoid_amplitude: start_value(fmu, "As"),
            paper_rms: paper.rms,
            paper_a_w: paper.a_w,
        },
    })
}
