//! The fixed-step run loop that every master here shares, for one FMU
//! ([`super::Session`]) and for a system of FMUs (the co-simulation master): it hands the
//! recorded values at each communication point to the caller, enforces the run's
//! wall-clock limit, and ends the run where a model ends the simulation early (FMI 2.0:
//! `fmi2DoStep` returns `fmi2Discard` and `fmi2GetBooleanStatus(fmi2Terminated)` says
//! true). What differs between the masters (how a step is taken, what is read) is a
//! [`Stepper`]'s; everything else is here, once.

use std::time::{Duration, Instant};

use super::experiment::Experiment;

/// What a run leaves besides its samples.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunOutcome {
    /// Set when a model ended the run early (Discard with `fmi2Terminated`): the time the
    /// run ended at.
    pub ended_at: Option<f64>,
    /// The warnings the FMUs logged during the run, each once (a system's prefixed with the
    /// component's name).
    pub warnings: Vec<String>,
}

/// How a communication step ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// The step reached its end.
    Completed,
    /// The model ended the simulation during the step; `reached` is the last time it
    /// reached (at least the step's start).
    Ended { reached: f64 },
}

/// A master's side of the loop, after initialisation.
pub trait Stepper {
    type Error;

    /// Reads the recorded values at `time` into `values`.
    fn read(&mut self, time: f64, values: &mut [f64]) -> Result<(), Self::Error>;

    /// What follows the hand-over of the values read at `time` (a system passes its
    /// connected values); not called after the model ended the run.
    fn after_sample(&mut self, _time: f64) -> Result<(), Self::Error> {
        Ok(())
    }

    /// One communication step from `time` to `time + step`.
    fn step(&mut self, time: f64, step: f64) -> Result<StepOutcome, Self::Error>;

    /// Ends the run at `time` (the stop time, or the time the model ended it at): each
    /// instance that has not ended itself is terminated.
    fn finish(&mut self, time: f64) -> Result<(), Self::Error>;

    /// The error of a run stopped at `time` for taking longer than `limit`.
    fn timed_out(&self, limit: Duration, time: f64) -> Self::Error;
}

/// Runs `stepper` over `experiment` from its start (the stepper initialised), handing each
/// communication point's time and recorded values (`count` of them) to `sample`. Returns the
/// time the model ended the run at, if it ended it early. With `limit`, a run that has
/// taken longer than that of wall-clock time is stopped between two steps with
/// [`Stepper::timed_out`] (a call that never returns needs the child-process isolation of
/// the simulation sandbox).
pub fn drive<S: Stepper>(
    stepper: &mut S,
    experiment: &Experiment,
    limit: Option<Duration>,
    count: usize,
    mut sample: impl FnMut(f64, &[f64]) -> Result<(), S::Error>,
) -> Result<Option<f64>, S::Error> {
    let mut values = vec![0.0; count];
    let start = experiment.start_time;
    stepper.read(start, &mut values)?;
    sample(start, &values)?;
    stepper.after_sample(start)?;
    let mut time = start;
    let mut ended_at = None;
    let mut clock = Clock::new(limit);
    let steps = experiment.steps();
    for step in 1..=steps {
        if let Some(limit) = clock.exceeded(step) {
            return Err(stepper.timed_out(limit, time));
        }
        let next = experiment.point(step, steps);
        match stepper.step(time, next - time)? {
            StepOutcome::Completed => {
                time = next;
                stepper.read(time, &mut values)?;
                sample(time, &values)?;
                stepper.after_sample(time)?;
            }
            StepOutcome::Ended { reached } => {
                if reached > time {
                    time = reached;
                    stepper.read(time, &mut values)?;
                    sample(time, &values)?;
                }
                ended_at = Some(time);
                break;
            }
        }
    }
    stepper.finish(time)?;
    Ok(ended_at)
}

/// The wall-clock limit of a run. The clock costs as much to read as a fast model step: it
/// is read after every step while steps are slow, every [`CLOCK_INTERVAL`] steps once they
/// take under [`FAST_STEPS`] / [`CLOCK_INTERVAL`] each.
struct Clock {
    limit: Option<Duration>,
    started: Instant,
    next_check: u64,
    last_check: Duration,
}

/// A run's time limit is checked every this many steps while they are fast: while this
/// many steps take under [`FAST_STEPS`].
const CLOCK_INTERVAL: u64 = 64;
const FAST_STEPS: Duration = Duration::from_millis(1);

impl Clock {
    fn new(limit: Option<Duration>) -> Clock {
        Clock {
            limit,
            started: Instant::now(),
            next_check: 1,
            last_check: Duration::ZERO,
        }
    }

    /// Before step `step`: the limit, if the run has taken longer.
    #[inline]
    fn exceeded(&mut self, step: u64) -> Option<Duration> {
        let limit = self.limit?;
        if step < self.next_check {
            return None;
        }
        let elapsed = self.started.elapsed();
        if elapsed > limit {
            return Some(limit);
        }
        let fast = elapsed - self.last_check < FAST_STEPS;
        self.next_check = step + if fast { CLOCK_INTERVAL } else { 1 };
        self.last_check = elapsed;
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A counter that ends the run itself at `end_at`, or sleeps in every step.
    struct Counter {
        time: f64,
        end_at: Option<f64>,
        nap: Duration,
        finished_at: Option<f64>,
        after_samples: usize,
    }

    impl Stepper for Counter {
        type Error = String;

        fn read(&mut self, _time: f64, values: &mut [f64]) -> Result<(), String> {
            values[0] = self.time;
            Ok(())
        }

        fn after_sample(&mut self, _time: f64) -> Result<(), String> {
            self.after_samples += 1;
            Ok(())
        }

        fn step(&mut self, time: f64, step: f64) -> Result<StepOutcome, String> {
            std::thread::sleep(self.nap);
            match self.end_at {
                Some(end) if time + step > end => {
                    self.time = end;
                    Ok(StepOutcome::Ended { reached: end })
                }
                _ => {
                    self.time = time + step;
                    Ok(StepOutcome::Completed)
                }
            }
        }

        fn finish(&mut self, time: f64) -> Result<(), String> {
            self.finished_at = Some(time);
            Ok(())
        }

        fn timed_out(&self, limit: Duration, time: f64) -> String {
            format!("limit {} s at {time}", limit.as_secs_f64())
        }
    }

    fn counter(end_at: Option<f64>, nap: Duration) -> Counter {
        Counter {
            time: 0.0,
            end_at,
            nap,
            finished_at: None,
            after_samples: 0,
        }
    }

    #[test]
    fn every_communication_point_is_sampled_and_the_run_finished_at_the_stop_time() {
        let experiment = Experiment::new(0.0, 1.0, 0.25).unwrap();
        let mut stepper = counter(None, Duration::ZERO);
        let mut seen = Vec::new();
        let ended = drive(&mut stepper, &experiment, None, 1, |time, values| {
            seen.push((time, values[0]));
            Ok(())
        })
        .unwrap();
        assert_eq!(ended, None);
        assert_eq!(
            seen,
            [
                (0.0, 0.0),
                (0.25, 0.25),
                (0.5, 0.5),
                (0.75, 0.75),
                (1.0, 1.0)
            ]
        );
        assert_eq!(stepper.after_samples, 5);
        assert_eq!(stepper.finished_at, Some(1.0));
    }

    #[test]
    fn a_model_that_ends_the_run_early_is_sampled_where_it_ended_and_no_step_follows() {
        let experiment = Experiment::new(0.0, 1.0, 0.25).unwrap();
        let mut stepper = counter(Some(0.6), Duration::ZERO);
        let mut seen = Vec::new();
        let ended = drive(&mut stepper, &experiment, None, 1, |time, values| {
            seen.push((time, values[0]));
            Ok(())
        })
        .unwrap();
        assert_eq!(ended, Some(0.6));
        assert_eq!(seen, [(0.0, 0.0), (0.25, 0.25), (0.5, 0.5), (0.6, 0.6)]);
        // Nothing is passed after the model ended the run.
        assert_eq!(stepper.after_samples, 3);
        assert_eq!(stepper.finished_at, Some(0.6));
    }

    #[test]
    fn a_run_longer_than_its_limit_is_stopped_between_steps() {
        // 1000 steps of 2 ms each against a limit of 20 ms: the run stops after about ten,
        // never reaching the stop time however slow the machine.
        let experiment = Experiment::new(0.0, 1000.0, 1.0).unwrap();
        let mut stepper = counter(None, Duration::from_millis(2));
        let mut samples = 0;
        let error = drive(
            &mut stepper,
            &experiment,
            Some(Duration::from_millis(20)),
            1,
            |_, _| {
                samples += 1;
                Ok(())
            },
        )
        .unwrap_err();
        assert!(error.starts_with("limit 0.02 s at "), "{error}");
        assert!(samples < 1000, "{samples} samples");
        assert_eq!(stepper.finished_at, None);
    }
}
