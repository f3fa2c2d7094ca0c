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
    let terms = model.half_car.ok_or(ExpectedDesignError::NotHalfCar)?;
    let spectrum =
        RoadSpectrum::new(road_class, model.v, terms.lc).ok_or(ExpectedDesignError::NotHalfCar)?;
    let variables = bounds
        .iter()
        .map(|text| parse_variable(text))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|error| ExpectedDesignError::Optimisation(error.to_string()))?;
    let designed = |k2: f64, c2: f64| PaperModel { k2, c2, ..*model };
    let sag = |k2: f64| model.m2 * terms.g / k2;
    let mut designs = Vec::new();
    for &seed in seeds {
        let algorithm = GeneticAlgorithm::new(
            variables.clone(),
            GaOptions {
                seed,
                ..options.clone()
            },
        )
        .map_err(|error| ExpectedDesignError::Optimisation(error.to_string()))?;
        let evaluate = |values: &[f64]| {
            let (k2, c2) = (values[0], values[1]);
            let evaluation = match spectrum.response(&designed(k2, c2)) {
                Some(response) => {
                    let violation = (3.0 * response.seat_travel_rms - limits.travel).max(0.0)
                        + (sag(k2) - limits.sag).max(0.0);
                    Evaluation::new(response.vibration_total_value(), violation)
                }
                None => Evaluation::new(f64::INFINITY, f64::INFINITY),
            };
            Ok::<_, std::convert::Infallible>(evaluation)
        };
        let result: OptimizationResult = algorithm
            .run(&mut SerialEvaluator::new(evaluate))
            .map_err(|error| ExpectedDesignError::Optimisation(error.to_string()))?;
        // The objective is smooth but flat near its optimum: a compass search from the GA's
        // answer, down to a millionth of each range, settles it.
        let polished = compass_search(&variables, &result.best_values, 0.01, 1e-6, 2000, evaluate)
            .map_err(|never: std::convert::Infallible| match never {})?;
        let evaluations = result.evaluations + polished.evaluations;
        let result = OptimizationResult {
            best_values: polished.best,
            ..result
        };
        let (k2, c2) = (result.best_values[0], result.best_values[1]);
        let response = spectrum
            .response(&designed(k2, c2))
            .ok_or(ExpectedDesignError::NotHalfCar)?;
        designs.push(ExpectedDesign {
            seed,
            k2,
            c2,
            response,
            sag: sag(k2),
            evaluations,
        });
    }
    Ok(designs)
}
