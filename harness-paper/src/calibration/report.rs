//! A calibration told: the text a user reads, the parameter file (SSP's `.ssv`) the other
//! commands take with `--params`, and the figures of measured against fitted
//! transmissibility and band spectra.

use harness_core::cosim::ssp::parameter_file::{
    base_unit_exponents, parameter_set_text, WrittenValue,
};
use harness_core::number_format::significant;
use harness_core::plot::{Chart, Figure, Series};

use super::outcome::{Calibration, Validation};

fn unit_text(unit: &Option<String>) -> String {
    unit.as_deref()
        .map_or(String::new(), |unit| format!(" {unit}"))
}

/// The calibration in words and tables.
pub fn calibration_text(calibration: &Calibration) -> String {
    let mut text = format!(
        "Calibration of the {} model to {} ({} run{} fitted{})\n\n",
        calibration.model,
        calibration.campaign,
        calibration.runs.len(),
        if calibration.runs.len() == 1 { "" } else { "s" },
        if calibration.failed_runs.is_empty() {
            String::new()
        } else {
            format!(", {} left out", calibration.failed_runs.len())
        }
    );
    text.push_str("Fitted parameters, with their 95 % intervals:\n");
    for (name, parameter) in &calibration.parameters {
        let unit = unit_text(&parameter.unit);
        text.push_str(&format!(
            "  {name} = {}{unit}  (95 %: {} to {}{unit}; searched {} to {}){}\n",
            significant(parameter.value, 4),
            significant(parameter.low95, 4),
            significant(parameter.high95, 4),
            significant(parameter.bounds[0], 4),
            significant(parameter.bounds[1], 4),
            if parameter.at_bound {
                "  warning: at a bound of the search, which then sets it: widen the bounds"
            } else {
                ""
            }
        ));
    }
    text.push_str(&format!("  intervals: {}\n", calibration.interval_method));
    if !calibration.correlations.is_empty() {
        let pairs: Vec<String> = calibration
            .correlations
            .iter()
            .map(|pair| {
                format!(
                    "{}–{} {}",
                    pair.first,
                    pair.second,
                    significant(pair.correlation, 2)
                )
            })
            .collect();
        text.push_str(&format!("  correlations: {}\n", pairs.join(", ")));
    }
    if calibration.indistinguishable.is_empty() && calibration.parameters.len() > 1 {
        text.push_str(
            "  no two fitted parameters are correlated beyond ±0.9: the records tell each apart\n",
        );
    }
    for sentence in &calibration.indistinguishable {
        text.push_str(&format!("  {sentence}\n"));
    }
    for run in &calibration.runs {
        text.push_str(&format!(
            "\nRun \"{}\": {} m/s ({} km/h), {} s, {} segments{}\n",
            run.name,
            significant(run.speed, 3),
            significant(run.speed * 3.6, 3),
            significant(run.duration_s, 3),
            run.segments,
            if run.segments_left_out > 0 {
                format!(
                    " ({} left out for clipped or dropped samples)",
                    run.segments_left_out
                )
            } else {
                String::new()
            }
        ));
        text.push_str(&format!(
            "  road roughness Gd(n0) = {} m³ (95 %: {} to {}), class {}{}\n",
            significant(run.roughness.value * 1e6, 3).to_string() + "e-6",
            significant(run.roughness.low95 * 1e6, 3).to_string() + "e-6",
            significant(run.roughness.high95 * 1e6, 3).to_string() + "e-6",
            run.roughness_class,
            match &run.road_class {
                Some(class) if *class == run.roughness_class =>
                    format!(", as the campaign says ({class})"),
                Some(class) => format!(", where the campaign says {class}"),
                None => String::new(),
            }
        ));
        for note in &run.notes {
            text.push_str(&format!("  note: {note}\n"));
        }
        for warning in &run.warnings {
            text.push_str(&format!("  warning: {warning}\n"));
        }
        text.push_str(&format!(
            "  point, axis: a_w measured, fitted (expected), simulated (the FMU on one road sample of {} s) in m/s²; fit of the spectra\n",
            significant(run.simulated_s, 3)
        ));
        for axis in &run.goodness {
            let simulated = match (axis.simulated_a_w, axis.simulated_error_percent) {
                (Some(value), Some(error)) => {
                    format!("{} ({:+.1} %)", significant(value, 3), error)
                }
                _ => "–".into(),
            };
            let spectra = match (&axis.transmissibility, &axis.bands) {
                (Some(misfit), _) => format!(
                    "transmissibility {:.1} % r.m.s. from the model over {} bins ({} standard errors)",
                    misfit.percent,
                    misfit.points,
                    significant(misfit.standard_errors, 2)
                ),
                (None, Some(misfit)) => format!(
                    "bands {:.1} % r.m.s. from the model over {} bands ({} standard errors)",
                    misfit.percent,
                    misfit.points,
                    significant(misfit.standard_errors, 2)
                ),
                _ => "not fitted".into(),
            };
            text.push_str(&format!(
                "    {} {}: {}, {} ({:+.1} %), {}; {}\n",
                axis.point,
                axis.axis,
                significant(axis.measured_a_w, 3),
                significant(axis.fitted_a_w, 3),
                axis.fitted_error_percent,
                simulated,
                spectra
            ));
        }
    }
    for failed in &calibration.failed_runs {
        text.push_str(&format!(
            "\nwarning: run \"{}\" left out: {}\n",
            failed.name, failed.error
        ));
    }
    text.push_str(&format!(
        "\nSearch: {} GA evaluations, {} refinement iterations, {} bootstrap samples (seed {}); sum of squares {} over {} residuals\n",
        calibration.search.ga_evaluations,
        calibration.search.refinement_iterations,
        calibration.search.bootstrap_samples,
        calibration.search.seed,
        significant(calibration.search.sum_of_squares, 4),
        calibration.search.residuals
    ));
    text
}

/// The parameter file of the fitted machine: the campaign's fixed settings, then the fitted
/// values (with their units).
pub fn parameter_file(calibration: &Calibration) -> String {
    let mut parameters: Vec<(String, WrittenValue)> = Vec::new();
    for setting in &calibration.fixed {
        let Some((name, value)) = setting.split_once('=') else {
            continue;
        };
        let value = value.trim();
        let written = if let Ok(number) = value.parse::<i64>() {
            WrittenValue::Integer(number)
        } else if let Ok(number) = value.parse::<f64>() {
            WrittenValue::Real {
                value: number,
                unit: None,
            }
        } else if name.trim() == "model" {
            WrittenValue::Integer(match value {
                "paper" => 1,
                "half_car" => 2,
                _ => 3,
            })
        } else {
            continue;
        };
        parameters.push((name.trim().to_string(), written));
    }
    for (name, parameter) in &calibration.parameters {
        parameters.push((
            name.clone(),
            WrittenValue::Real {
                value: parameter.value,
                unit: parameter
                    .unit
                    .as_ref()
                    .and_then(|unit| Some((unit.clone(), base_unit_exponents(unit)?))),
            },
        ));
    }
    let intervals: Vec<String> = calibration
        .parameters
        .iter()
        .map(|(name, parameter)| {
            format!(
                "{name} {} ({} to {}){}",
                significant(parameter.value, 4),
                significant(parameter.low95, 4),
                significant(parameter.high95, 4),
                unit_text(&parameter.unit)
            )
        })
        .collect();
    parameter_set_text(
        "calibrated",
        &format!(
            "The {} model fitted to {} ({} runs); 95 % intervals: {}",
            calibration.model,
            calibration.campaign,
            calibration.runs.len(),
            intervals.join("; ")
        ),
        &parameters,
    )
}

/// Per run: each seat axis's transmissibility, measured and fitted, and each frame channel's
/// band spectrum.
pub fn figures(calibration: &Calibration) -> Vec<(String, Figure)> {
    let mut figures = Vec::new();
    for (index, run) in calibration.runs.iter().enumerate() {
        let mut charts = Vec::new();
        for (axis, curve) in &run.transmissibility {
            charts.push(Chart {
                title: format!("Run \"{}\", axis {axis}: seat over floor", run.name),
                x_label: "frequency (Hz)".into(),
                y_label: "transmissibility (–)".into(),
                series: vec![
                    Series::new(
                        "measured (H1)",
                        curve.frequency_hz.clone(),
                        curve.measured.clone(),
                    ),
                    Series::new(
                        "fitted model",
                        curve.frequency_hz.clone(),
                        curve.fitted.clone(),
                    ),
                ],
                log_x: true,
                x_range: Some((0.5, 20.0)),
                ..Chart::default()
            });
        }
        for ((point, axis), curve) in &run.bands {
            charts.push(Chart {
                title: format!(
                    "Run \"{}\", {} {axis}: one-third-octave bands",
                    run.name,
                    point.name()
                ),
                x_label: "band centre frequency (Hz)".into(),
                y_label: "band r.m.s. (m/s²)".into(),
                series: vec![
                    Series::new(
                        "measured",
                        curve.frequency_hz.clone(),
                        curve.measured.clone(),
                    ),
                    Series::new(
                        "fitted model at the fitted roughness",
                        curve.frequency_hz.clone(),
                        curve.fitted.clone(),
                    ),
                ],
                log_x: true,
                log_y: true,
                x_range: Some((0.45, 22.0)),
                ..Chart::default()
            });
        }
        if charts.is_empty() {
            continue;
        }
        let height = 320 * charts.len() as u32;
        figures.push((
            format!("run_{:02}", index + 1),
            Figure {
                charts,
                width: 1000,
                height,
            },
        ));
    }
    figures
}

/// The held-out runs' predictions in words.
pub fn validation_text(validation: &Validation) -> String {
    let mut text = String::from("Held-out runs predicted by the fitted model (seat a_w, m/s²)\n");
    for run in &validation.runs {
        text.push_str(&format!(
            "  run \"{}\" at {} m/s, road Gd(n0) {}e-6 m³ from {}:\n",
            run.name,
            significant(run.speed, 3),
            significant(run.roughness * 1e6, 3),
            run.roughness_from
        ));
        for axis in &run.axes {
            text.push_str(&format!(
                "    {}: measured {}, predicted {} ({:+.1} %)\n",
                axis.axis,
                significant(axis.measured_a_w, 3),
                significant(axis.predicted_a_w, 3),
                axis.error_percent
            ));
        }
    }
    for failed in &validation.failed_runs {
        text.push_str(&format!(
            "  warning: run \"{}\" left out: {}\n",
            failed.name, failed.error
        ));
    }
    text.push_str(&format!(
        "Largest error over the runs and axes: {:.1} %\n",
        validation.largest_error_percent
    ));
    text
}
