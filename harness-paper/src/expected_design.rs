//! The half-car's seat designed on expected values: the GA over k2 and c2 minimises the
//! expected vibration total value a_v (health factors, x and z) on the road (frequency
//! domain, [`crate::road_response`]), not one road sample's: the answer does not depend on a
//! sample, so every GA seed finds it. a_v rather than A(8)'s dominant axis: with the seat
//! 1 m above the pitch axis the fore-aft axis dominates, and the vertical suspension, which
//! does not isolate it, would leave A(8) flat.
//!
//! The GA's answer is polished by a compass search (the objective is smooth, and flat near
//! its optimum). The constraints are the design limits of the time-domain GA, in expected terms: the seat's
//! travel within its limit three standard deviations out (a Gaussian travel passes 3σ 0.27 %
//! of the time) and the static sag m2·g/k2 within its limit.

use harness_core::optimize::{
    parse_variable, Evaluation, GaOptions, GeneticAlgorithm, OptimizationResult, SerialEvaluator,
};
use serde::Serialize;

use harness_core::optimize::compass::compass_search;

use crate::model::PaperModel;
use crate::road_response::{RoadResponse, RoadSpectrum};

/// What the seat's design must meet.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DesignLimits {
    /// The seat's travel limit, m (3σ of the expected travel).
    pub travel: f64,
    /// The static sag m2·g/k2 limit, m.
    pub sag: f64,
}

/// One GA run on expected values.
#[derive(Debug, Clone, Serialize)]
pub struct ExpectedDesign {
    pub seed: u64,
    pub k2: f64,
    pub c2: f64,
    /// The expected response of the design found.
    pub response: RoadResponse,
    pub sag: f64,
    pub evaluations: usize,
}

#[derive(Debug, thiserror::Error)]
pub enum ExpectedDesignError {
    #[error("the expected-value design needs the half-car model")]
    NotHalfCar,
    #[error("the GA: {0}")]
    Optimisation(String),
}

/// The objective of a design (k2, c2) of `model` on `spectrum`: the expected a_v, with the
/// excess over `limits` as its violation.
fn evaluate_design(
    model: &PaperModel,
    spectrum: &RoadSpectrum,
    limits: DesignLimits,
    values: &[f64],
) -> Evaluation {
    let terms = model.half_car.expect("checked by the caller");
    let (k2, c2) = (values[0], values[1]);
    match spectrum.response(&PaperModel { k2, c2, ..*model }) {
        Some(response) => {
            let violation = (3.0 * response.seat_travel_rms - limits.travel).max(0.0)
                + (model.m2 * terms.g / k2 - limits.sag).max(0.0);
            Evaluation::new(response.vibration_total_value(), violation)
        }
        None => Evaluation::new(f64::INFINITY, f64::INFINITY),
    }
}

/// The objective is smooth but flat near its optimum: a compass search from `start`, down to
/// a millionth of each range, settles it.
fn polish(
    model: &PaperModel,
    spectrum: &RoadSpectrum,
    limits: DesignLimits,
    variables: &[harness_core::optimize::Variable],
    start: &[f64],
    initial_fraction: f64,
) -> harness_core::optimize::compass::SearchResult {
    let evaluate = |values: &[f64]| {
        Ok::<_, std::convert::Infallible>(evaluate_design(model, spectrum, limits, values))
    };
    match compass_search(variables, start, initial_fraction, 1e-6, 2000, evaluate) {
        Ok(result) => result,
        Err(never) => match never {},
    }
}

fn design_variables(
    bounds: [&str; 2],
) -> Result<Vec<harness_core::optimize::Variable>, ExpectedDesignError> {
    bounds
        .iter()
        .map(|text| parse_variable(text))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|error| ExpectedDesignError::Optimisation(error.to_string()))
}

fn spectrum_of(model: &PaperModel, road_class: u8) -> Result<RoadSpectrum, ExpectedDesignError> {
    let terms = model.half_car.ok_or(ExpectedDesignError::NotHalfCar)?;
    RoadSpectrum::new(road_class, model.v, terms.lc).ok_or(ExpectedDesignError::NotHalfCar)
}

/// The GA over `bounds` (k2 and c2, as `name=low:high`) for `model` on `road_class` at its
/// speed, one run per seed.
pub fn design_on_expected_values(
    model: &PaperModel,
    road_class: u8,
    bounds: [&str; 2],
    limits: DesignLimits,
    options: &GaOptions,
    seeds: &[u64],
) -> Result<Vec<ExpectedDesign>, ExpectedDesignError> {
    let spectrum = spectrum_of(model, road_class)?;
    let variables = design_variables(bounds)?;
    let design = |seed: u64| -> Result<ExpectedDesign, ExpectedDesignError> {
        let algorithm = GeneticAlgorithm::new(
            variables.clone(),
            GaOptions {
                seed,
                ..options.clone()
            },
        )
        .map_err(|error| ExpectedDesignError::Optimisation(error.to_string()))?;
        let evaluate = |values: &[f64]| {
            Ok::<_, std::convert::Infallible>(evaluate_design(model, &spectrum, limits, values))
        };
        let result: OptimizationResult = algorithm
            .run(&mut SerialEvaluator::new(evaluate))
            .map_err(|error| ExpectedDesignError::Optimisation(error.to_string()))?;
        let polished = polish(
            model,
            &spectrum,
            limits,
            &variables,
            &result.best_values,
            0.01,
        );
        expected_design(
            model,
            &spectrum,
            seed,
            &polished.best,
            result.evaluations + polished.evaluations,
        )
    };
    // One thread per seed: each run is serial and deterministic.
    crate::in_threads::one_thread_each(
        seeds,
        |&seed| design(seed),
        || ExpectedDesignError::Optimisation("a GA thread panicked".into()),
    )
}

/// The design of `model` found by a compass search from `start` (k2, c2; a design found for
/// another model, say), its first steps a tenth of each range.
pub fn redesign_from(
    model: &PaperModel,
    road_class: u8,
    bounds: [&str; 2],
    limits: DesignLimits,
    start: [f64; 2],
) -> Result<ExpectedDesign, ExpectedDesignError> {
    let spectrum = spectrum_of(model, road_class)?;
    let variables = design_variables(bounds)?;
    let polished = polish(model, &spectrum, limits, &variables, &start, 0.1);
    expected_design(model, &spectrum, 0, &polished.best, polished.evaluations)
}

/// The expected a_v of `model` with the design `k2`, `c2` on `road_class` at its speed, m/s².
pub fn expected_a_v(
    model: &PaperModel,
    road_class: u8,
    k2: f64,
    c2: f64,
) -> Result<f64, ExpectedDesignError> {
    let spectrum = spectrum_of(model, road_class)?;
    Ok(expected_design(model, &spectrum, 0, &[k2, c2], 0)?
        .response
        .vibration_total_value())
}

/// The expected response of `model` with the design `values` (k2, c2) on `spectrum`, as of a
/// GA's `seed`.
fn expected_design(
    model: &PaperModel,
    spectrum: &RoadSpectrum,
    seed: u64,
    values: &[f64],
    evaluations: usize,
) -> Result<ExpectedDesign, ExpectedDesignError> {
    let terms = model.half_car.ok_or(ExpectedDesignError::NotHalfCar)?;
    let (k2, c2) = (values[0], values[1]);
    let response = spectrum
        .response(&PaperModel { k2, c2, ..*model })
        .ok_or(ExpectedDesignError::NotHalfCar)?;
    Ok(ExpectedDesign {
        seed,
        k2,
        c2,
        response,
        sag: model.m2 * terms.g / k2,
        evaluations,
    })
}
