//! One run of a [`Simulation`] whose samples stream, as they are simulated, to a CSV file
//! (optional) and to the ISO 2631-1 rating of some of its outputs, in memory independent of
//! the run's length: what `harness simulate` and `harness cosim` do, written once.
//!
//! A rating that cannot be made (a sample rate below what the weighting needs, too few
//! samples, a non-finite value) does not stop the run: its reason is returned beside the
//! samples.

use std::path::Path;

use super::{RunOutcome, Setting, Simulation, SimulationError};
use crate::assess::assessment::{
    assess_streamed_with_figures, Assessment, StreamedAssessError, StreamedAxis,
};
use crate::assess::figures::AxisFigures;
use crate::atomic_files::write_atomically_with;
use crate::fmu::csv_output::TraceWriter;
use crate::fmu::Experiment;
use crate::iso2631::{Axis, EvaluationOptions, Weighting};
use crate::record::layout::acceleration_factor;
use crate::record::{ColumnUnit, UnitOrigin};

/// A recorded output rated as one seat axis.
#[derive(Debug, Clone, PartialEq)]
pub struct RatedOutput {
    /// As in [`Simulation::recorded_names`].
    pub name: String,
    pub axis: Axis,
    /// The unit its values are in, and where that came from.
    pub unit: ColumnUnit,
    /// The factor that takes its values to m/s².
    pub factor: f64,
}

impl RatedOutput {
    /// `name` rated as `axis`, its values in `declared_unit` (m/s² assumed when the model
    /// description declares none); an output whose unit is not an acceleration (a
    /// displacement in m, a force in N) is refused, naming its unit.
    pub fn new(name: &str, axis: Axis, declared_unit: Option<&str>) -> Result<RatedOutput, String> {
        let (unit, factor) = match declared_unit {
            None => (
                ColumnUnit {
                    unit: "m/s2".to_string(),
                    from: UnitOrigin::NotDeclared,
                },
                1.0,
            ),
            Some(declared) => {
                let factor = acceleration_factor(declared).ok_or_else(|| {
                    format!(
                        "{name} is declared in {declared}, which is not a unit of acceleration: \
                         ISO 2631-1 rates accelerations; rate an output in m/s2 (harness info \
                         lists each output with its unit)"
                    )
                })?;
                (
                    ColumnUnit {
                        unit: declared.to_string(),
                        from: UnitOrigin::ModelDescription,
                    },
                    factor,
                )
            }
        };
        Ok(RatedOutput {
            name: name.to_string(),
            axis,
            unit,
            factor,
        })
    }
}

/// How the rated outputs are rated.
#[derive(Debug, Clone)]
pub struct Rating {
    pub outputs: Vec<RatedOutput>,
    /// A weighting other than the standard's for the axis (all outputs).
    pub weighting: Option<Weighting>,
    pub options: EvaluationOptions,
    /// The daily exposure the A(8) and VDV stand for, h.
    pub hours: f64,
    /// Whether the figures' data are collected.
    pub figures: bool,
}

/// The assessment of the rated outputs, with their figures' data when they were collected.
pub type RatedAssessment = (Assessment, Option<Vec<AxisFigures>>);

/// What a rated run gives.
#[derive(Debug)]
pub struct RatedRun {
    pub outcome: RunOutcome,
    pub samples: usize,
    /// The time of the last sample.
    pub last_time: f64,
    /// The assessment of the rated outputs with their figures' data, or why they could not
    /// be rated; `None` when nothing was to be rated.
    pub rating: Option<Result<RatedAssessment, String>>,
}

/// Why a rated run failed.
#[derive(Debug, thiserror::Error)]
pub enum RatedRunError {
    #[error(transparent)]
    Simulation(#[from] SimulationError),
    #[error("a rated output, {0}, is not recorded")]
    NotRecorded(String),
    #[error("writing {path}: {reason}")]
    Write { path: String, reason: String },
}

/// What sees every sample of a run as it is made (a live stream of it): the time and the
/// recorded values; an error stops the run.
pub type Observer<'a> = &'a mut dyn FnMut(f64, &[f64]) -> Result<(), String>;

/// Runs `simulation` once with `settings`, writing every sample to `out` (atomically: the
/// file appears whole, or not at all), handing it to `observer`, and rating `rating`'s
/// outputs.
pub fn run_rated(
    simulation: &mut dyn Simulation,
    settings: &[Setting],
    experiment: &Experiment,
    rating: &Rating,
    out: Option<&Path>,
    mut observer: Option<Observer>,
) -> Result<RatedRun, RatedRunError> {
    let names = simulation.recorded_names();
    let rated_indices = rating
        .outputs
        .iter()
        .map(|rated| {
            names
                .iter()
                .position(|name| *name == rated.name)
                .ok_or_else(|| RatedRunError::NotRecorded(rated.name.clone()))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let expected_samples = usize::try_from(experiment.steps() + 1).unwrap_or(usize::MAX);
    let mut axes: Option<Result<Vec<StreamedAxis>, StreamedAssessError>> =
        (!rating.outputs.is_empty()).then(|| {
            rating
                .outputs
                .iter()
                .map(|rated| {
                    let axis = StreamedAxis::new(
                        rated.axis,
                        &rated.name,
                        rating.weighting,
                        1.0 / experiment.step_size,
                        &rating.options,
                    )?;
                    if rating.figures {
                        axis.with_figures(expected_samples)
                    } else {
                        Ok(axis)
                    }
                })
                .collect()
        });
    let mut samples = 0usize;
    let mut last_time = experiment.start_time;
    let mut keep = |time: f64, values: &[f64]| {
        samples += 1;
        last_time = time;
        if let Some(Ok(streams)) = &mut axes {
            for ((axis, &index), rated) in
                streams.iter_mut().zip(&rated_indices).zip(&rating.outputs)
            {
                if let Err(error) = axis.push(values[index] * rated.factor) {
                    axes = Some(Err(error));
                    return;
                }
            }
        }
    };
    let outcome = match out {
        None => simulation.run(settings, experiment, &mut |time, values| {
            keep(time, values);
            match observer.as_mut() {
                Some(observe) => observe(time, values),
                None => Ok(()),
            }
        })?,
        Some(out) => {
            let mut run = None;
            let written = write_atomically_with(out, |writer| {
                let mut csv = TraceWriter::new(writer, &names)?;
                let result = simulation.run(settings, experiment, &mut |time, values| {
                    keep(time, values);
                    if let Some(observe) = observer.as_mut() {
                        observe(time, values)?;
                    }
                    csv.row(time, values)
                        .map_err(|error| format!("writing {}: {error}", out.display()))
                });
                let failed = result.is_err();
                run = Some(result);
                if failed {
                    return Err(std::io::Error::other("the simulation failed"));
                }
                csv.finish()
            });
            // The simulation's error first; then the file's (which is all there is when the
            // file could not be opened and nothing ran).
            let outcome = run.transpose()?;
            written.map_err(|error| RatedRunError::Write {
                path: out.display().to_string(),
                reason: error.to_string(),
            })?;
            outcome.unwrap_or_default()
        }
    };
    let rating = axes.map(|axes| {
        let axes = axes.map_err(|error| error.to_string())?;
        if samples < 2 {
            return Err("the run recorded fewer than two samples".to_string());
        }
        let (mut assessment, figures) =
            assess_streamed_with_figures(axes, rating.hours).map_err(|error| error.to_string())?;
        assessment.units = rating
            .outputs
            .iter()
            .map(|rated| (rated.axis.to_string(), rated.unit.clone()))
            .collect();
        Ok((assessment, figures))
    });
    Ok(RatedRun {
        outcome,
        samples,
        last_time,
        rating,
    })
}
