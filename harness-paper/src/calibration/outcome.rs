//! A calibration from start to end, and what it reports: each fitted value with its 95 %
//! interval, the correlations between them (and which the data cannot tell apart), each
//! run's fitted roughness, the goodness of fit per run and axis in the frequency domain and
//! in the time domain (the FMU run at the fitted values on a road of the run's roughness),
//! and the parameter file that the other commands take. [`validate`] predicts held-out runs.

use std::collections::BTreeMap;

use harness_core::assess::assessment::{assess, AxisRecord};
use harness_core::fmu::{simulate, Assignment, Experiment, Fmu, Value};
use harness_core::iso2631::{Axis, EvaluationOptions};
use harness_core::number_format::significant;
use harness_core::optimize::Variable;
use serde::Serialize;

use super::campaign::{Campaign, RunSpec};
use super::estimates::{estimates, Estimates};
use super::fit::{correlation, fit, FitOptions, FitRun, ModelBuilder};
use super::objective::{model_spectra, RunFit};
use super::records::{run_records, RunRecords};
use super::segments::{segment_spectra, SegmentSpectra};
use crate::measurement_points::{axis_index, expected_a_w, Point};
use crate::model::PaperModel;
use crate::road_response::{class_letter, class_of_roughness};

/// A value of one point's axis (an a_w, m/s²).
pub type PointAxisValue = (Point, Axis, f64);

/// A run read and analysed.
pub struct PreparedRun {
    pub spec: RunSpec,
    pub records: RunRecords,
    pub spectra: SegmentSpectra,
    pub estimates: Estimates,
    /// Per point and axis, the record's a_w (ISO 2631-1 seated weightings), m/s².
    pub measured_a_w: Vec<PointAxisValue>,
}

/// A run that could not be used, and why.
#[derive(Debug, Clone, Serialize)]
pub struct FailedRun {
    pub name: String,
    pub error: String,
}

/// Reads and analyses each run; a run that fails is reported and the others go on.
pub fn prepare_runs(campaign: &Campaign) -> (Vec<PreparedRun>, Vec<FailedRun>) {
    let mut prepared = Vec::new();
    let mut failed = Vec::new();
    for spec in &campaign.runs {
        match prepare_run(spec) {
            Ok(run) => prepared.push(run),
            Err(error) => failed.push(FailedRun {
                name: spec.name.clone(),
                error,
            }),
        }
    }
    (prepared, failed)
}

fn prepare_run(spec: &RunSpec) -> Result<PreparedRun, String> {
    let records = run_records(spec)?;
    let spectra = segment_spectra(&records)?;
    let weights = vec![1.0; spectra.segments.len()];
    let estimates = estimates(&spectra, &weights, None);
    let mut measured_a_w = Vec::new();
    for record in &records.records {
        for (axis, samples) in &record.axes {
            let assessed = assess(
                &[AxisRecord {
                    axis: *axis,
                    source: record.point.name().into(),
                    samples,
                    weighting: None,
                }],
                records.sample_rate_hz,
                8.0,
                &EvaluationOptions::default(),
            )
            .map_err(|error| {
                format!("the {} record's {axis} axis: {error}", record.point.name())
            })?;
            measured_a_w.push((record.point, *axis, assessed.axes[&axis.to_string()].a_w));
        }
    }
    Ok(PreparedRun {
        spec: spec.clone(),
        records,
        spectra,
        estimates,
        measured_a_w,
    })
}

/// A value with its 95 % interval.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Interval {
    pub value: f64,
    pub low95: f64,
    pub high95: f64,
}

/// A fitted parameter.
#[derive(Debug, Clone, Serialize)]
pub struct FittedParameter {
    pub value: f64,
    pub low95: f64,
    pub high95: f64,
    pub unit: Option<String>,
    pub bounds: [f64; 2],
    /// Whether the value sits at a bound: the bound, not the data, then sets it.
    pub at_bound: bool,
}

/// The correlation of two fitted parameters over the bootstrap samples.
#[derive(Debug, Clone, Serialize)]
pub struct ParameterCorrelation {
    pub first: String,
    pub second: String,
    pub correlation: f64,
}

/// How well one axis of one point fits.
#[derive(Debug, Clone, Serialize)]
pub struct AxisGoodness {
    pub point: String,
    pub axis: String,
    /// The misfit of the transmissibility over the bins fitted (the seat's axes).
    pub transmissibility: Option<Misfit>,
    /// The misfit of the one-third-octave bands (the frame's points).
    pub bands: Option<Misfit>,
    /// a_w measured, fitted (expected, frequency domain) and simulated (the FMU on one road
    /// sample of the run's roughness and length), m/s², and the errors, %.
    pub measured_a_w: f64,
    pub fitted_a_w: f64,
    pub fitted_error_percent: f64,
    pub simulated_a_w: Option<f64>,
    pub simulated_error_percent: Option<f64>,
}

/// How far a fitted spectrum is from the measured one.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Misfit {
    /// 100·(e^rms − 1) of ln(measured/fitted), %.
    pub percent: f64,
    /// The r.m.s. of ln(measured/fitted) over each point's standard error.
    pub standard_errors: f64,
    /// Bins or bands.
    pub points: usize,
}

/// A run's outcome.
#[derive(Debug, Clone, Serialize)]
pub struct RunOutcome {
    pub name: String,
    /// m/s.
    pub speed: f64,
    pub road_class: Option<String>,
    /// The fitted Gd(n0), m³, and the ISO 8608 class it falls in.
    pub roughness: Interval,
    pub roughness_class: String,
    pub duration_s: f64,
    /// The length of the time-domain confirmation's road sample, s.
    pub simulated_s: f64,
    pub segments: usize,
    pub segments_left_out: usize,
    /// How long before the seat's each other record started, s.
    pub lags_s: BTreeMap<String, f64>,
    pub notes: Vec<String>,
    pub warnings: Vec<String>,
    pub goodness: Vec<AxisGoodness>,
    /// Per seat axis: the measured and fitted transmissibility, for the figure.
    #[serde(skip)]
    pub transmissibility: Vec<(Axis, MeasuredAgainstFitted)>,
    /// Per frame channel: the measured and fitted band r.m.s. (m/s²) at the band centres.
    #[serde(skip)]
    pub bands: Vec<((Point, Axis), MeasuredAgainstFitted)>,
}

/// A curve measured and fitted, over frequency (Hz).
#[derive(Debug, Clone)]
pub struct MeasuredAgainstFitted {
    pub frequency_hz: Vec<f64>,
    pub measured: Vec<f64>,
    pub fitted: Vec<f64>,
}

/// The search's own numbers.
#[derive(Debug, Clone, Serialize)]
pub struct SearchSummary {
    pub sum_of_squares: f64,
    pub residuals: usize,
    pub ga_evaluations: usize,
    pub refinement_iterations: usize,
    pub bootstrap_samples: usize,
    pub seed: u64,
}

/// A calibration's report.
#[derive(Debug, Clone, Serialize)]
pub struct Calibration {
    pub campaign: String,
    pub model: String,
    pub parameters: BTreeMap<String, FittedParameter>,
    pub interval_method: String,
    pub correlations: Vec<ParameterCorrelation>,
    /// Which parameters the data cannot tell apart, in words.
    pub indistinguishable: Vec<String>,
    pub runs: Vec<RunOutcome>,
    pub failed_runs: Vec<FailedRun>,
    pub search: SearchSummary,
    /// The settings every run shared, as `--set` writes them.
    pub fixed: Vec<String>,
}

#[derive(Debug, thiserror::Error)]
pub enum CalibrationError {
    #[error("{0}")]
    Settings(String),
    #[error("no run could be used: {0}")]
    NoRun(String),
    #[error(transparent)]
    Fit(#[from] super::fit::FitError),
    #[error("the time-domain confirmation: {0}")]
    Simulation(String),
}

/// The numeric values of assignments (enumerations by their number).
pub fn numeric_values(assignments: &[Assignment]) -> BTreeMap<String, f64> {
    assignments
        .iter()
        .filter_map(|assignment| match assignment.value {
            Value::Real(value) => Some((assignment.name.clone(), value)),
            Value::Integer(value) => Some((assignment.name.clone(), f64::from(value))),
            _ => None,
        })
        .collect()
}

/// Why a fitted run lacks what the fit needs.
fn check_run(run: &PreparedRun) -> Result<(), String> {
    if run.spec.record(Point::Floor).is_none() && run.spec.record(Point::DiggingUnit).is_none() {
        return Err(
            "it has no frame record (floor or digging_unit): its road cannot be told from its seat"
                .into(),
        );
    }
    if run
        .estimates
        .bands
        .iter()
        .all(|bands| bands.bands.is_empty())
    {
        return Err("its frame records have no power from 0.5 to 20 Hz".into());
    }
    Ok(())
}

/// Fits `variables` to `campaign` on `fmu`, with `fixed` (`NAME=VALUE`) for every run.
pub fn calibrate(
    fmu: &Fmu,
    campaign: &Campaign,
    fixed: &[String],
    variables: Vec<Variable>,
    options: FitOptions,
) -> Result<Calibration, CalibrationError> {
    let assignments = Assignment::parse_all(&fmu.info, fixed)
        .map_err(|error| CalibrationError::Settings(error.to_string()))?;
    let builder = ModelBuilder {
        info: &fmu.info,
        fixed: numeric_values(&assignments),
        variables,
    };
    let base = builder
        .model(&vec![0.5; builder.variables.len()])
        .ok_or_else(|| {
            CalibrationError::Settings("the FMU is not the seat-harvester FMU".into())
        })?;
    if base.half_car.is_none() {
        return Err(CalibrationError::Settings(
            "the paper's model has no road to fit: set model = \"half_car\" or \"full_vehicle\" in the campaign's [settings] (or --set)".into(),
        ));
    }
    let (prepared, mut failed) = prepare_runs(campaign);
    let mut usable = Vec::new();
    for run in prepared {
        match check_run(&run) {
            Ok(()) => usable.push(run),
            Err(error) => failed.push(FailedRun {
                name: run.spec.name.clone(),
                error,
            }),
        }
    }
    if usable.is_empty() {
        let reasons: Vec<String> = failed
            .iter()
            .map(|run| format!("run \"{}\": {}", run.name, run.error))
            .collect();
        return Err(CalibrationError::NoRun(reasons.join("; ")));
    }
    let fit_runs: Vec<FitRun> = usable
        .iter()
        .map(|run| FitRun {
            speed: run.spec.speed,
            spectra: &run.spectra,
            estimates: run.estimates.clone(),
        })
        .collect();
    let outcome = fit(&builder, &fit_runs, options)?;
    let model = builder
        .model(&outcome.scaled)
        .ok_or(super::fit::FitError::NoModel)?;
    // The intervals and correlations from the bootstrap.
    let blocks: Vec<usize> = usable
        .iter()
        .map(|run| run.spectra.segments.len().div_ceil(2))
        .collect();
    let interval = BootstrapInterval::new(&blocks, builder.variables.len() + usable.len());
    let mut parameters = BTreeMap::new();
    for (index, variable) in builder.variables.iter().enumerate() {
        let values: Vec<f64> = outcome
            .bootstrap
            .iter()
            .map(|(values, _)| values[index])
            .collect();
        let value = outcome.values[index];
        let span = variable.upper() - variable.lower();
        let half = interval.half_width(&values);
        parameters.insert(
            variable.name().to_string(),
            FittedParameter {
                value,
                low95: value - half,
                high95: value + half,
                unit: fmu
                    .info
                    .variable(variable.name())
                    .and_then(|info| info.unit.clone()),
                bounds: [variable.lower(), variable.upper()],
                at_bound: (value - variable.lower()).abs() < 1e-3 * span
                    || (variable.upper() - value).abs() < 1e-3 * span,
            },
        );
    }
    let mut correlations = Vec::new();
    let mut indistinguishable = Vec::new();
    for first in 0..builder.variables.len() {
        for second in first + 1..builder.variables.len() {
            let a: Vec<f64> = outcome
                .bootstrap
                .iter()
                .map(|(values, _)| values[first])
                .collect();
            let b: Vec<f64> = outcome
                .bootstrap
                .iter()
                .map(|(values, _)| values[second])
                .collect();
            let r = correlation(&a, &b);
            let (name_a, name_b) = (
                builder.variables[first].name(),
                builder.variables[second].name(),
            );
            if r.abs() >= 0.9 {
                indistinguishable.push(format!(
                    "{name_a} and {name_b} are correlated {} over the bootstrap samples: the records fix a combination of them ({}) better than either; give one from a measurement or a data sheet and fit the other",
                    significant(r, 2),
                    if r > 0.0 { "a larger one goes with a larger other" } else { "a larger one goes with a smaller other" }
                ));
            }
            correlations.push(ParameterCorrelation {
                first: name_a.to_string(),
                second: name_b.to_string(),
                correlation: r,
            });
        }
    }
    let fitted_settings: Vec<String> = fixed
        .iter()
        .cloned()
        .chain(
            builder
                .variables
                .iter()
                .zip(&outcome.values)
                .map(|(variable, value)| format!("{}={value:?}", variable.name())),
        )
        .collect();
    let mut runs = Vec::new();
    for (index, (run, run_fit)) in usable.iter().zip(&outcome.run_fits).enumerate() {
        let samples: Vec<f64> = outcome
            .bootstrap
            .iter()
            .map(|(_, roughness)| roughness[index])
            .collect();
        let roughness = run_fit.log_roughness.exp();
        let half = interval.half_width(&samples);
        let (simulated, simulated_s) = simulate_run(fmu, &fitted_settings, run, roughness)?;
        runs.push(run_outcome(
            run,
            &model,
            run_fit,
            Interval {
                value: roughness,
                low95: (run_fit.log_roughness - half).exp(),
                high95: (run_fit.log_roughness + half).exp(),
            },
            &simulated,
            simulated_s,
        ));
    }
    Ok(Calibration {
        campaign: campaign.path.display().to_string(),
        model: if base.half_car.and_then(|terms| terms.roll).is_some() {
            "full_vehicle".into()
        } else {
            "half_car".into()
        },
        parameters,
        interval_method: interval.describe(outcome.bootstrap.len()),
        correlations,
        indistinguishable,
        runs,
        failed_runs: failed,
        search: SearchSummary {
            sum_of_squares: outcome.sum_of_squares,
            residuals: outcome.residual_count,
            ga_evaluations: outcome.ga_evaluations,
            refinement_iterations: outcome.refinement_iterations,
            bootstrap_samples: outcome.bootstrap.len(),
            seed: options.seed,
        },
        fixed: fixed.to_vec(),
    })
}

/// The FMU's a_w per point and axis on one road sample of the run's roughness and length.
fn simulate_run(
    fmu: &Fmu,
    settings: &[String],
    run: &PreparedRun,
    roughness: f64,
) -> Result<(Vec<PointAxisValue>, f64), CalibrationError> {
    let failure =
        |error: String| CalibrationError::Simulation(format!("run \"{}\": {error}", run.spec.name));
    let mut texts = settings.to_vec();
    texts.push(format!("V={:?}", run.spec.speed));
    texts.push(format!("Gd0={roughness:?}"));
    let assignments =
        Assignment::parse_all(&fmu.info, &texts).map_err(|error| failure(error.to_string()))?;
    let channels: Vec<(Point, Axis, String)> = run
        .measured_a_w
        .iter()
        .map(|(point, axis, _)| (*point, *axis, output_name(*point, *axis)))
        .collect();
    let outputs: Vec<String> = channels.iter().map(|(_, _, name)| name.clone()).collect();
    // Four times the record, two minutes at least: one road sample's a_w scatters about the
    // expected value by several per cent over a record's 30 s to 60 s.
    let duration = (4.0 * run.records.duration_s()).max(120.0);
    let experiment =
        Experiment::new(0.0, duration, 0.002).map_err(|error| failure(error.to_string()))?;
    let trace = simulate(fmu, &assignments, &experiment, &outputs)
        .map_err(|error| failure(error.to_string()))?;
    let mut values = Vec::new();
    for (point, axis, name) in channels {
        let samples = trace.column(&name).unwrap_or(&[]);
        let assessed = assess(
            &[AxisRecord {
                axis,
                source: name.clone(),
                samples,
                weighting: None,
            }],
            500.0,
            8.0,
            &EvaluationOptions::default(),
        )
        .map_err(|error| failure(error.to_string()))?;
        values.push((point, axis, assessed.axes[&axis.to_string()].a_w));
    }
    Ok((values, duration))
}

/// The FMU's output for a point's axis.
pub fn output_name(point: Point, axis: Axis) -> String {
    match point {
        Point::Seat if axis == Axis::Z => "seat_acceleration".into(),
        Point::Seat => format!("seat_acceleration_{axis}"),
        Point::Floor => format!("floor_acceleration_{axis}"),
        Point::DiggingUnit => format!("digging_unit_acceleration_{axis}"),
    }
}

/// A spectrum's misfit: the r.m.s. of ln(measured/fitted) as a percentage, 100·(e^rms − 1),
/// and the r.m.s. of the same over each point's standard error (about 1 where the model
/// explains the data to within their sampling error).
fn misfit(log_ratios: &[(f64, f64)]) -> Option<Misfit> {
    if log_ratios.is_empty() {
        return None;
    }
    let count = log_ratios.len() as f64;
    let mean_square = log_ratios
        .iter()
        .map(|(ratio, _)| ratio * ratio)
        .sum::<f64>()
        / count;
    let normalised = log_ratios
        .iter()
        .map(|(ratio, error)| (ratio / error).powi(2))
        .sum::<f64>()
        / count;
    Some(Misfit {
        percent: 100.0 * (mean_square.sqrt().exp() - 1.0),
        standard_errors: normalised.sqrt(),
        points: log_ratios.len(),
    })
}

fn run_outcome(
    run: &PreparedRun,
    model: &PaperModel,
    run_fit: &RunFit,
    roughness: Interval,
    simulated: &[PointAxisValue],
    simulated_s: f64,
) -> RunOutcome {
    let speed = run.spec.speed;
    let expected = expected_a_w(model, roughness.value, speed).unwrap_or([[0.0; 3]; 3]);
    // The model's spectra again, for the figures; the misfits are the fit's own.
    let spectra = model_spectra(model, speed, &run.spectra);
    let run_fit = Some(run_fit);
    let mut goodness = Vec::new();
    for (point, axis, measured) in &run.measured_a_w {
        let fitted = expected[point.index()][axis_index(*axis)];
        let transmissibility = run_fit.as_ref().and_then(|fit| {
            if *point != Point::Seat {
                return None;
            }
            fit.transmissibility_log_ratios
                .iter()
                .find(|(each, _)| each == axis)
                .and_then(|(_, ratios)| misfit(ratios))
        });
        let bands = run_fit.as_ref().and_then(|fit| {
            fit.band_log_ratios
                .iter()
                .find(|(channel, _)| *channel == (*point, *axis))
                .and_then(|(_, ratios)| misfit(ratios))
        });
        let simulated_a_w = simulated
            .iter()
            .find(|(each_point, each_axis, _)| each_point == point && each_axis == axis)
            .map(|(_, _, value)| *value);
        let percent = |modelled: f64| {
            if *measured > 0.0 {
                100.0 * (modelled / measured - 1.0)
            } else {
                f64::NAN
            }
        };
        goodness.push(AxisGoodness {
            point: point.name().into(),
            axis: axis.to_string(),
            transmissibility,
            bands,
            measured_a_w: *measured,
            fitted_a_w: fitted,
            fitted_error_percent: percent(fitted),
            simulated_a_w,
            simulated_error_percent: simulated_a_w.map(percent),
        });
    }
    let mut transmissibility = Vec::new();
    let mut bands = Vec::new();
    if let Some(modelled) = &spectra {
        for entry in &run.estimates.transmissibility {
            let frequencies = entry
                .bins
                .iter()
                .map(|bin| run.spectra.frequencies[*bin])
                .collect();
            let fitted = entry
                .bins
                .iter()
                .map(|bin| modelled.transmissibility[axis_index(entry.axis)][*bin])
                .collect();
            transmissibility.push((
                entry.axis,
                MeasuredAgainstFitted {
                    frequency_hz: frequencies,
                    measured: entry.magnitude.clone(),
                    fitted,
                },
            ));
        }
        for channel_bands in &run.estimates.bands {
            let Some(index) = run.spectra.channel(channel_bands.channel) else {
                continue;
            };
            let density = &modelled.density[index];
            let centres = channel_bands
                .bands
                .iter()
                .map(|band| band.centre_hz)
                .collect();
            let measured = channel_bands
                .bands
                .iter()
                .map(|band| band.power.sqrt())
                .collect();
            let fitted = channel_bands
                .bands
                .iter()
                .map(|band| {
                    (density[band.bins.clone()].iter().sum::<f64>()
                        * run.spectra.resolution_hz
                        * roughness.value)
                        .sqrt()
                })
                .collect();
            bands.push((
                channel_bands.channel,
                MeasuredAgainstFitted {
                    frequency_hz: centres,
                    measured,
                    fitted,
                },
            ));
        }
    }
    RunOutcome {
        name: run.spec.name.clone(),
        speed,
        road_class: run
            .spec
            .road_class
            .map(|class| class_letter(class).to_string()),
        roughness,
        roughness_class: class_letter(class_of_roughness(roughness.value)).to_string(),
        duration_s: run.records.duration_s(),
        simulated_s,
        segments: run.spectra.segments.len(),
        segments_left_out: run.spectra.left_out,
        lags_s: run
            .records
            .lags
            .iter()
            .map(|(point, lag)| (point.name().to_string(), *lag))
            .collect(),
        notes: run.records.notes.clone(),
        warnings: run.records.warnings.clone(),
        goodness,
        transmissibility,
        bands,
    }
}

/// A held-out run's prediction: its roughness from its frame records (the model fixed),
/// then each seat axis's a_w predicted and compared.
#[derive(Debug, Clone, Serialize)]
pub struct ValidatedRun {
    pub name: String,
    pub speed: f64,
    /// Gd(n0) from the run's frame records (or its road class's when it has none), m³.
    pub roughness: f64,
    pub roughness_from: String,
    pub axes: Vec<ValidatedAxis>,
}

#[derive(Debug, Clone, Serialize)]
pub struct ValidatedAxis {
    pub axis: String,
    pub measured_a_w: f64,
    pub predicted_a_w: f64,
    pub error_percent: f64,
}

/// The held-out runs' predictions.
#[derive(Debug, Clone, Serialize)]
pub struct Validation {
    pub runs: Vec<ValidatedRun>,
    pub failed_runs: Vec<FailedRun>,
    /// The largest |error| over every run and axis, %.
    pub largest_error_percent: f64,
}

/// Predicts `campaign`'s runs with the model of `settings` (`NAME=VALUE`).
pub fn validate(
    fmu: &Fmu,
    campaign: &Campaign,
    settings: &[String],
) -> Result<Validation, CalibrationError> {
    let assignments = Assignment::parse_all(&fmu.info, settings)
        .map_err(|error| CalibrationError::Settings(error.to_string()))?;
    let model = PaperModel::from_values(&fmu.info, &numeric_values(&assignments))
        .filter(|model| model.half_car.is_some())
        .ok_or_else(|| {
            CalibrationError::Settings(
                "the parameters do not give a model on a road (half_car or full_vehicle)".into(),
            )
        })?;
    let (prepared, mut failed) = prepare_runs(campaign);
    let mut runs = Vec::new();
    for run in prepared {
        let speed = run.spec.speed;
        let from_frame = model_spectra(&model, speed, &run.spectra)
            .and_then(|modelled| super::objective::run_fit(&modelled, &run.spectra, &run.estimates))
            .filter(|_| {
                run.estimates
                    .bands
                    .iter()
                    .any(|bands| !bands.bands.is_empty())
            });
        let (roughness, from) = match (from_frame, run.spec.road_class) {
            (Some(fit), _) => (
                fit.log_roughness.exp(),
                "the run's frame records".to_string(),
            ),
            (None, Some(class)) => (
                crate::road_response::class_value(class),
                format!("its road class {}", class_letter(class)),
            ),
            (None, None) => {
                failed.push(FailedRun {
                    name: run.spec.name.clone(),
                    error: "it has neither a frame record nor a road class: its road is not known"
                        .into(),
                });
                continue;
            }
        };
        let Some(expected) = expected_a_w(&model, roughness, speed) else {
            failed.push(FailedRun {
                name: run.spec.name.clone(),
                error: "the model could not be evaluated".into(),
            });
            continue;
        };
        let axes = run
            .measured_a_w
            .iter()
            .filter(|(point, _, _)| *point == Point::Seat)
            .map(|(_, axis, measured)| {
                let predicted = expected[0][axis_index(*axis)];
                ValidatedAxis {
                    axis: axis.to_string(),
                    measured_a_w: *measured,
                    predicted_a_w: predicted,
                    error_percent: 100.0 * (predicted / measured - 1.0),
                }
            })
            .collect();
        runs.push(ValidatedRun {
            name: run.spec.name.clone(),
            speed,
            roughness,
            roughness_from: from,
            axes,
        });
    }
    if runs.is_empty() {
        let reasons: Vec<String> = failed
            .iter()
            .map(|run| format!("run \"{}\": {}", run.name, run.error))
            .collect();
        return Err(CalibrationError::NoRun(reasons.join("; ")));
    }
    let largest_error_percent = runs
        .iter()
        .flat_map(|run| run.axes.iter())
        .map(|axis| axis.error_percent.abs())
        .fold(0.0, f64::max);
    Ok(Validation {
        runs,
        failed_runs: failed,
        largest_error_percent,
    })
}

/// The 95 % interval from the bootstrap's spread: value ± t(0.975, ν)·s·√(n/(n − 1)), with s
/// the standard deviation of the refitted values, n the blocks a run has (on average) and ν
/// the blocks of all runs less the values fitted (the parameters and each run's roughness).
/// A bootstrap over few blocks spreads less than the estimator does, by √((n − 1)/n), and
/// its spread is itself uncertain, which Student's t allows for.
struct BootstrapInterval {
    correction: f64,
    quantile: f64,
    degrees_of_freedom: f64,
    blocks: f64,
}

impl BootstrapInterval {
    fn new(blocks: &[usize], fitted_values: usize) -> BootstrapInterval {
        use statrs::distribution::ContinuousCDF;
        let total: usize = blocks.iter().sum();
        let mean = total as f64 / blocks.len().max(1) as f64;
        let degrees_of_freedom = (total as f64 - fitted_values as f64).max(1.0);
        let quantile = statrs::distribution::StudentsT::new(0.0, 1.0, degrees_of_freedom)
            .map(|distribution| distribution.inverse_cdf(0.975))
            .unwrap_or(12.71);
        BootstrapInterval {
            correction: if mean > 1.0 {
                (mean / (mean - 1.0)).sqrt()
            } else {
                1.0
            },
            quantile,
            degrees_of_freedom,
            blocks: mean,
        }
    }

    /// The half-width for the refitted values `samples`.
    fn half_width(&self, samples: &[f64]) -> f64 {
        let count = samples.len() as f64;
        if count < 2.0 {
            return f64::NAN;
        }
        let mean = samples.iter().sum::<f64>() / count;
        let variance = samples
            .iter()
            .map(|value| (value - mean).powi(2))
            .sum::<f64>()
            / (count - 1.0);
        self.quantile * self.correction * variance.sqrt()
    }

    fn describe(&self, samples: usize) -> String {
        format!(
            "a bootstrap over the records' 8 s segments ({samples} samples; per run, blocks of two consecutive half-overlapping segments drawn with replacement and the fit repeated): the value ± t(0.975, {}) = {} times the refitted values' standard deviation, enlarged by √(n/(n − 1)) = {} for n = {} blocks a run. Chosen over the curvature's covariance, which would take the bins as independent (they share the 8 s window's leakage) and the Welch standard errors as exact",
            significant(self.degrees_of_freedom, 3),
            significant(self.quantile, 3),
            significant(self.correction, 3),
            significant(self.blocks, 3),
        )
    }
}
