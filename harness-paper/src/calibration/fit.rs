//! The fit: the GA over the parameters' bounds (a global search, the seat's resonance and
//! the road's enveloping make the misfit multimodal), Levenberg–Marquardt from its best,
//! then the bootstrap for the confidence intervals.
//!
//! **Why a bootstrap over record segments, not the curvature.** The curvature's covariance
//! (JᵀJ)⁻¹ is exact only if the residuals are independent with the standard errors
//! assumed. Here neighbouring bins share data (Hann segments overlapping by half smear
//! each line over about two bins) and the standard errors are the textbook's
//! approximations. The segments,
//! instead, are what is really repeated: the road under one 8 s stretch is independent of
//! that under another. Each bootstrap sample draws, per run, blocks of two consecutive
//! segments (one half-overlapping pair, so the overlap's dependence stays inside a block)
//! with replacement, forms the estimates again and refits from the fitted values (one
//! Gauss–Newton step, see `bootstrap`); the refitted values' spread gives the 95 %
//! interval (see `outcome`'s `BootstrapInterval`), their correlation the parameters'.

use std::collections::BTreeMap;

use harness_core::fmu::ModelInfo;
use harness_core::optimize::{Evaluation, GaOptions, GeneticAlgorithm, SerialEvaluator, Variable};
use nalgebra::{DMatrix, DVector};
use rand_chacha::ChaCha20Rng;
use rand_core::{Rng, SeedableRng};

use super::estimates::{estimates, Estimates};
use super::least_squares::refine;
use super::objective::{model_spectra, run_fit, RunFit};
use super::segments::SegmentSpectra;
use crate::model::PaperModel;

/// What the fit needs of a run.
pub struct FitRun<'a> {
    pub speed: f64,
    pub spectra: &'a SegmentSpectra,
    pub estimates: Estimates,
}

/// The model behind parameter values: the FMU's start values, overridden by the fixed
/// settings and then by the fitted values.
pub struct ModelBuilder<'a> {
    pub info: &'a ModelInfo,
    pub fixed: BTreeMap<String, f64>,
    pub variables: Vec<Variable>,
}

impl ModelBuilder<'_> {
    /// The model at scaled values `scaled` (each in [0, 1] over its bounds).
    pub fn model(&self, scaled: &[f64]) -> Option<PaperModel> {
        let mut values = self.fixed.clone();
        for (variable, value) in self.variables.iter().zip(self.unscale(scaled)) {
            values.insert(variable.name().to_string(), value);
        }
        PaperModel::from_values(self.info, &values)
    }

    pub fn unscale(&self, scaled: &[f64]) -> Vec<f64> {
        self.variables
            .iter()
            .zip(scaled)
            .map(|(variable, value)| {
                variable.lower() + value * (variable.upper() - variable.lower())
            })
            .collect()
    }

    pub fn scale(&self, values: &[f64]) -> Vec<f64> {
        self.variables
            .iter()
            .zip(values)
            .map(|(variable, value)| {
                (value - variable.lower()) / (variable.upper() - variable.lower())
            })
            .collect()
    }
}

/// Every run's fit at scaled values `scaled`, with `estimates` per run.
pub fn fits(
    builder: &ModelBuilder,
    runs: &[FitRun],
    estimates: &[&Estimates],
    scaled: &[f64],
) -> Option<Vec<RunFit>> {
    let model = builder.model(scaled)?;
    runs.iter()
        .zip(estimates)
        .map(|(run, estimates)| {
            let spectra = model_spectra(&model, run.speed, run.spectra)?;
            run_fit(&spectra, run.spectra, estimates)
        })
        .collect()
}

fn residuals(
    builder: &ModelBuilder,
    runs: &[FitRun],
    estimates: &[&Estimates],
    scaled: &[f64],
) -> Option<Vec<f64>> {
    let fitted = fits(builder, runs, estimates, scaled)?;
    let values: Vec<f64> = fitted.into_iter().flat_map(|fit| fit.residuals).collect();
    values
        .iter()
        .all(|value| value.is_finite())
        .then_some(values)
}

/// How the search runs.
#[derive(Debug, Clone, Copy)]
pub struct FitOptions {
    pub seed: u64,
    pub population: usize,
    pub generations: usize,
    pub bootstrap_samples: usize,
}

impl Default for FitOptions {
    fn default() -> Self {
        FitOptions {
            seed: 1,
            population: 24,
            generations: 20,
            bootstrap_samples: 100,
        }
    }
}

/// The fit's outcome.
#[derive(Debug, Clone)]
pub struct FitOutcome {
    /// Scaled best values.
    pub scaled: Vec<f64>,
    pub values: Vec<f64>,
    pub sum_of_squares: f64,
    pub residual_count: usize,
    pub ga_evaluations: usize,
    pub refinement_iterations: usize,
    /// Per run at the best values.
    pub run_fits: Vec<RunFit>,
    /// Per bootstrap sample: the refitted values, then each run's ln roughness.
    pub bootstrap: Vec<(Vec<f64>, Vec<f64>)>,
}

#[derive(Debug, thiserror::Error)]
pub enum FitError {
    #[error("the search: {0}")]
    Search(String),
    #[error(
        "no model could be evaluated at the fitted values: check the parameters' bounds \
         (a model on a road: model = half_car or full_vehicle)"
    )]
    NoModel,
}

/// Fits `builder`'s variables to `runs`.
pub fn fit(
    builder: &ModelBuilder,
    runs: &[FitRun],
    options: FitOptions,
) -> Result<FitOutcome, FitError> {
    let original: Vec<&Estimates> = runs.iter().map(|run| &run.estimates).collect();
    let unit: Vec<Variable> = builder
        .variables
        .iter()
        .map(|variable| Variable::new(variable.name(), 0.0, 1.0))
        .collect::<Result<_, _>>()
        .map_err(|error| FitError::Search(error.to_string()))?;
    let ga = GeneticAlgorithm::new(
        unit,
        GaOptions {
            population_size: options.population,
            generations: options.generations,
            seed: options.seed,
            ..GaOptions::default()
        },
    )
    .map_err(|error| FitError::Search(error.to_string()))?;
    let mut evaluator = SerialEvaluator::new(|scaled: &[f64]| {
        Ok::<_, std::convert::Infallible>(match residuals(builder, runs, &original, scaled) {
            Some(values) => Evaluation::feasible(values.iter().map(|value| value * value).sum()),
            None => Evaluation::new(f64::MAX, 1.0),
        })
    });
    let searched = ga
        .run(&mut evaluator)
        .map_err(|error| FitError::Search(error.to_string()))?;
    if !searched.feasible {
        return Err(FitError::NoModel);
    }
    let mut objective = |scaled: &[f64]| residuals(builder, runs, &original, scaled);
    let refined = refine(&searched.best_values, &mut objective, 60).ok_or(FitError::NoModel)?;
    let run_fits = fits(builder, runs, &original, &refined.point).ok_or(FitError::NoModel)?;
    let residual_count = run_fits.iter().map(|fit| fit.residuals.len()).sum();
    let bootstrap = bootstrap(builder, runs, &refined.point, options);
    Ok(FitOutcome {
        values: builder.unscale(&refined.point),
        scaled: refined.point,
        sum_of_squares: refined.sum_of_squares,
        residual_count,
        ga_evaluations: searched.evaluations,
        refinement_iterations: refined.iterations,
        run_fits,
        bootstrap,
    })
}

/// The block bootstrap over each run's segments, each sample refitted from `best` by one
/// Gauss–Newton step with the Jacobian at `best`. The model's spectra, and so the Jacobian
/// of the residuals (the roughness profiled out is linear in the data), do not depend on
/// the data: only the residuals at `best` change from sample to sample, and the step is
/// the refit to first order in the intervals' width (a few per cent of each value at
/// most where the data tell a parameter well).
fn bootstrap(
    builder: &ModelBuilder,
    runs: &[FitRun],
    best: &[f64],
    options: FitOptions,
) -> Vec<(Vec<f64>, Vec<f64>)> {
    let Some(model) = builder.model(best) else {
        return Vec::new();
    };
    let Some(modelled) = runs
        .iter()
        .map(|run| model_spectra(&model, run.speed, run.spectra))
        .collect::<Option<Vec<_>>>()
    else {
        return Vec::new();
    };
    let original: Vec<&Estimates> = runs.iter().map(|run| &run.estimates).collect();
    let Some(jacobian) = jacobian(builder, runs, &original, best) else {
        return Vec::new();
    };
    let normal = jacobian.transpose() * &jacobian;
    let Some(inverse) = normal.try_inverse() else {
        return Vec::new();
    };
    let projection = inverse * jacobian.transpose();
    let mut generator = ChaCha20Rng::seed_from_u64(options.seed);
    generator.set_stream(7);
    let mut samples = Vec::with_capacity(options.bootstrap_samples);
    for _ in 0..options.bootstrap_samples {
        let resampled: Vec<Estimates> = runs
            .iter()
            .map(|run| {
                let count = run.spectra.segments.len();
                let mut weights = vec![0.0; count];
                for _ in 0..count.div_ceil(2) {
                    let start = (generator.next_u64() % (count as u64 - 1)) as usize;
                    weights[start] += 1.0;
                    weights[start + 1] += 1.0;
                }
                estimates(run.spectra, &weights, Some(&run.estimates))
            })
            .collect();
        let Some(fits) = runs
            .iter()
            .zip(&modelled)
            .zip(&resampled)
            .map(|((run, modelled), estimates)| run_fit(modelled, run.spectra, estimates))
            .collect::<Option<Vec<RunFit>>>()
        else {
            continue;
        };
        let residuals: Vec<f64> = fits
            .iter()
            .flat_map(|fit| fit.residuals.iter().copied())
            .collect();
        if residuals.len() != jacobian.nrows() {
            continue;
        }
        let step = -(&projection * DVector::from_column_slice(&residuals));
        let scaled: Vec<f64> = best
            .iter()
            .zip(step.iter())
            .map(|(value, change)| value + change)
            .collect();
        // The roughness moves with the parameters: its profile at the stepped values.
        let Some(stepped) = fits_at(builder, runs, &resampled, &scaled) else {
            continue;
        };
        samples.push((
            builder.unscale(&scaled),
            stepped.iter().map(|fit| fit.log_roughness).collect(),
        ));
    }
    samples
}

fn fits_at(
    builder: &ModelBuilder,
    runs: &[FitRun],
    estimates: &[Estimates],
    scaled: &[f64],
) -> Option<Vec<RunFit>> {
    let references: Vec<&Estimates> = estimates.iter().collect();
    fits(builder, runs, &references, scaled)
}

/// The residuals' Jacobian in the scaled parameters at `point`, by central differences.
fn jacobian(
    builder: &ModelBuilder,
    runs: &[FitRun],
    estimates: &[&Estimates],
    point: &[f64],
) -> Option<DMatrix<f64>> {
    let step = 1e-5;
    let centre = residuals(builder, runs, estimates, point)?;
    let mut matrix = DMatrix::zeros(centre.len(), point.len());
    for column in 0..point.len() {
        let (mut up, mut down) = (point.to_vec(), point.to_vec());
        up[column] += step;
        down[column] -= step;
        let (high, low) = (
            residuals(builder, runs, estimates, &up)?,
            residuals(builder, runs, estimates, &down)?,
        );
        if high.len() != centre.len() || low.len() != centre.len() {
            return None;
        }
        for row in 0..centre.len() {
            matrix[(row, column)] = (high[row] - low[row]) / (2.0 * step);
        }
    }
    Some(matrix)
}

/// The correlation of two equally long series.
pub fn correlation(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (mean_a, mean_b) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut ab, mut aa, mut bb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        ab += (x - mean_a) * (y - mean_b);
        aa += (x - mean_a).powi(2);
        bb += (y - mean_b).powi(2);
    }
    if aa == 0.0 || bb == 0.0 {
        0.0
    } else {
        ab / (aa * bb).sqrt()
    }
}
