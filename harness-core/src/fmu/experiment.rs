//! Start, stop and communication step of a run, and its communication points.

use super::error::FmuError;

/// Start, stop and communication step of a run.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

impl Experiment {
    pub fn new(start_time: f64, stop_time: f64, step_size: f64) -> Result<Experiment, FmuError> {
        if !(start_time.is_finite() && stop_time.is_finite() && step_size.is_finite()) {
            return Err(FmuError::Settings(
                "start, stop and step must be finite".into(),
            ));
        }
        if stop_time <= start_time {
            return Err(FmuError::Settings(format!(
                "the stop time {stop_time} s must lie after the start time {start_time} s"
            )));
        }
        if step_size <= 0.0 {
            return Err(FmuError::Settings(format!(
                "the step {step_size} s must be greater than zero"
            )));
        }
        if (stop_time - start_time) / step_size > 1e9 {
            return Err(FmuError::Settings(
                "more than 1e9 communication steps".into(),
            ));
        }
        Ok(Experiment {
            start_time,
            stop_time,
            step_size,
        })
    }

    /// The number of communication steps (the last one may be shorter).
    pub fn steps(&self) -> u64 {
        let exact = (self.stop_time - self.start_time) / self.step_size;
        let nearest = exact.round();
        if (exact - nearest).abs() < 1e-9 * nearest.max(1.0) {
            nearest as u64
        } else {
            exact.ceil() as u64
        }
    }

    /// Communication point n, from the integer count; the last is the stop time.
    pub fn time(&self, step: u64) -> f64 {
        self.point(step, self.steps())
    }

    /// Communication point `step` of a run of `steps` steps ([`Experiment::steps`], counted
    /// once by the caller).
    #[inline]
    pub(super) fn point(&self, step: u64, steps: u64) -> f64 {
        if step >= steps {
            self.stop_time
        } else {
            self.start_time + step as f64 * self.step_size
        }
    }
}
