//! The fixed time grid t_n = t0 + n·Δt: step counts as real numbers, the tolerance within
//! which two instants are the same, and whether Δt is resolved at an instant.

use super::parameters::Parameters;
use super::simulation_error::SimulationError;

/// A step count as a real number: `count as f64` below 2^63 (the only counts a run
/// reaches, as Δt must stay above the rounding of its instants), by the signed conversion,
/// one instruction where the unsigned one takes several; 2^63 above.
#[inline]
pub(crate) fn count_as_real(count: u64) -> f64 {
    count.min(i64::MAX as u64) as i64 as f64
}

/// The tolerance within which two instants near `time` are the same, for a grid from
/// `start_time` with step `solver_step`: 1e-9·Δt plus 8 ULPs of the larger instant.
pub(crate) fn time_tolerance(solver_step: f64, start_time: f64, time: f64) -> f64 {
    1e-9 * solver_step + 8.0 * f64::EPSILON * time.abs().max(start_time.abs())
}

/// Whether Δt is well above the rounding of instants near `time` (the tolerance is under a
/// quarter step), so that consecutive grid points differ and a step count follows from an
/// instant. With Δt = 2 ms this holds for |t| below about 2.8e11 s.
pub(crate) fn resolves_step(solver_step: f64, start_time: f64, time: f64) -> bool {
    time_tolerance(solver_step, start_time, time) < 0.25 * solver_step
}

/// A step count for a message: exact below 2^53, otherwise in exponent form.
pub(crate) fn step_count_text(steps: f64) -> String {
    if steps < 9_007_199_254_740_992.0 {
        format!("{steps:.0}")
    } else {
        format!("{steps:e}")
    }
}

/// Where a run is on its grid: t0, Δt and the step count n of its grid state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Clock {
    pub start_time: f64,
    pub solver_step: f64,
    pub step_count: u64,
}

impl Clock {
    /// t0 + n·Δt for n = `step_count`.
    pub fn grid_time(&self, step_count: u64) -> f64 {
        self.start_time + count_as_real(step_count) * self.solver_step
    }

    /// The grid step to advance to for `target` (s) from the instant `time` reached, and
    /// whether `target` is that grid point: refused for a non-finite target, one before
    /// `time`, or one more than `max_steps` steps ahead (before any work).
    pub fn target_step(
        &self,
        time: f64,
        target: f64,
        max_steps: i32,
    ) -> Result<(u64, bool), SimulationError> {
        if !target.is_finite() {
            return Err(SimulationError::NonFiniteTime { requested: target });
        }
        let tolerance = time_tolerance(self.solver_step, self.start_time, target);
        if target < time - tolerance {
            return Err(SimulationError::BackwardsInTime {
                requested: target,
                current: time,
            });
        }
        // The usual request, the next grid point, needs no search.
        let next_step = self.step_count.saturating_add(1);
        let (target_step, on_grid) = if (target - self.grid_time(next_step)).abs() <= tolerance {
            (next_step, true)
        } else {
            self.grid_position(target, tolerance)
        };
        if target_step - self.step_count > u64::from(max_steps.unsigned_abs()) {
            let solver_step = self.solver_step;
            return Err(SimulationError::TooManySteps {
                from: time,
                to: target,
                steps: if target_step == u64::MAX {
                    ((target - self.grid_time(self.step_count)) / solver_step).floor()
                } else {
                    (target_step - self.step_count) as f64
                },
                solver_step,
                limit: max_steps,
            });
        }
        Ok((target_step, on_grid))
    }

    /// The grid point at or just before `target`, and whether `target` is that point (not
    /// before the current grid point).
    ///
    /// The quotient (t − t0)/Δt is within a step of the answer, as Δt is far above the
    /// rounding of instants (checked at the start, see [`SimulationError::UnresolvedStep`]),
    /// so a few corrections suffice; they are bounded whatever the numbers (the conversions
    /// to u64 saturate).
    pub fn grid_position(&self, target: f64, tolerance: f64) -> (u64, bool) {
        const CORRECTIONS: usize = 4;
        let position = ((target - self.start_time) / self.solver_step).max(0.0);
        // ⌊position⌋ and the nearest whole number by conversions (which saturate), not by
        // calls to `floor` and `round`: position − ⌊position⌋ is exact.
        let below = position as u64;
        let nearest = if position - count_as_real(below) >= 0.5 {
            below.saturating_add(1)
        } else {
            below
        };
        if (target - self.grid_time(nearest)).abs() <= tolerance {
            return (nearest.max(self.step_count), true);
        }
        let mut step = below;
        for _ in 0..CORRECTIONS {
            if step == u64::MAX || self.grid_time(step + 1) > target {
                break;
            }
            step += 1;
        }
        for _ in 0..CORRECTIONS {
            if step == 0 || self.grid_time(step) <= target {
                break;
            }
            step -= 1;
        }
        (step.max(self.step_count), false)
    }
}

/// Whether a run of `parameters` can start at `start_time`: valid parameters, a finite start
/// whose grid resolves Δt.
pub(crate) fn check_start(parameters: &Parameters, start_time: f64) -> Result<(), SimulationError> {
    parameters.validate()?;
    if !start_time.is_finite() {
        return Err(SimulationError::NonFiniteTime {
            requested: start_time,
        });
    }
    if !resolves_step(parameters.solver_step, start_time, start_time) {
        return Err(SimulationError::UnresolvedStep {
            time: start_time,
            solver_step: parameters.solver_step,
        });
    }
    Ok(())
}
