//! Why a simulation request failed, and the numbers its messages show.

use super::parameters::{InvalidParameter, ParameterId, Parameters};
use super::time_grid::step_count_text;

/// Why a simulation request failed.
#[derive(Debug, Clone, PartialEq)]
pub enum SimulationError {
    /// The requested instant lies before the current one.
    BackwardsInTime { requested: f64, current: f64 },
    /// The requested instant is not a finite number.
    NonFiniteTime { requested: f64 },
    /// The state became NaN or infinite (the parameters make the system blow up).
    NonFiniteState { time: f64 },
    /// A parameter change that is not allowed during a run.
    FixedParameterChanged { parameter: ParameterId },
    /// A parameter value out of its domain.
    InvalidParameter(InvalidParameter),
    /// The half-car's road position is V·(t − t0), so V cannot change during its run.
    SpeedFixedForHalfCar,
    /// Δt is not well above the rounding of instants near `time` (the time tolerance is a
    /// quarter of Δt or more): the grid t0 + n·Δt would not advance.
    UnresolvedStep { time: f64, solver_step: f64 },
    /// A step from `from` to `to` needs `steps` internal steps, more than `limit`
    /// (`max_steps_per_call`); nothing was done.
    TooManySteps {
        from: f64,
        to: f64,
        steps: f64,
        solver_step: f64,
        limit: i32,
    },
}

impl std::fmt::Display for SimulationError {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SimulationError::BackwardsInTime { requested, current } => write!(
                formatter,
                "cannot go back in time from t = {current} s to t = {requested} s"
            ),
            SimulationError::NonFiniteTime { requested } => {
                write!(formatter, "the requested time {requested} is not finite")
            }
            SimulationError::NonFiniteState { time } => write!(
                formatter,
                "the state became non-finite before t = {time} s (check the parameters)"
            ),
            SimulationError::FixedParameterChanged { parameter } => write!(
                formatter,
                "{parameter} is a fixed parameter and cannot change during a run"
            ),
            SimulationError::InvalidParameter(error) => error.fmt(formatter),
            SimulationError::SpeedFixedForHalfCar => formatter.write_str(
                "V cannot change during a run on a road (half_car, full_vehicle: the wheels' road position is V·(t − t0)); set it before initialisation",
            ),
            SimulationError::UnresolvedStep { time, solver_step } => write!(
                formatter,
                "dt = {} s is too small for instants near t = {} s: their rounding \
                 error is more than a quarter of dt, so the grid t0 + n·dt would not advance",
                number(*solver_step),
                number(*time)
            ),
            SimulationError::TooManySteps {
                from,
                to,
                steps,
                solver_step,
                limit,
            } => write!(
                formatter,
                "the step of {} s from t = {} s to t = {} s needs {} internal steps of \
                 dt = {} s, more than max_steps_per_call = {limit}; nothing was done \
                 (take shorter communication steps or raise max_steps_per_call)",
                number(to - from),
                number(*from),
                number(*to),
                step_count_text(*steps),
                number(*solver_step),
            ),
        }
    }
}

impl std::error::Error for SimulationError {}

/// A number for a message: as Rust writes it between 1e-4 and 1e15 in magnitude, in
/// exponent form outside (1e300, not three hundred digits).
pub(crate) fn number(value: f64) -> String {
    let magnitude = value.abs();
    if value == 0.0 || !value.is_finite() || (1e-4..1e15).contains(&magnitude) {
        format!("{value}")
    } else {
        format!("{value:e}")
    }
}

impl From<InvalidParameter> for SimulationError {
    fn from(error: InvalidParameter) -> Self {
        SimulationError::InvalidParameter(error)
    }
}

/// Whether a run of `current` parameters may take `next`: valid, and differing only in
/// tunable parameters, the speed excepted on a road (the wheels' position is V·(t − t0)).
pub(crate) fn check_retuning(
    current: &Parameters,
    next: &Parameters,
) -> Result<(), SimulationError> {
    next.validate()?;
    for parameter in ParameterId::ALL {
        let changed = next.get(parameter).to_bits() != current.get(parameter).to_bits();
        if changed && !parameter.is_tunable() {
            return Err(SimulationError::FixedParameterChanged { parameter });
        }
        if changed && parameter == ParameterId::TravelSpeed && next.model.runs_on_a_road() {
            return Err(SimulationError::SpeedFixedForHalfCar);
        }
    }
    Ok(())
}
