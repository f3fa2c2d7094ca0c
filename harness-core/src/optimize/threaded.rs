//! An [`Evaluator`] that spreads each batch over worker threads, each owning its own state
//! (e.g. one FMU instance), created on and never leaving its thread.
//!
//! The batch is split into contiguous chunks of `⌈len / threads⌉` individuals; worker `i`
//! evaluates chunk `i` in order and the results are put back by index. Since each result
//! depends only on its individual (and the worker's state is assumed not to carry over from
//! one individual to the next), the results, and so the whole run, are identical for any
//! number of threads.
//!
//! Panics inside the state factory or the evaluation function are caught on the worker and
//! reported as [`ThreadedError::WorkerPanicked`]; that worker is then gone and every later
//! batch fails with the same error.

use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::thread;

use thiserror::Error;

use super::evaluation::{Evaluation, Evaluator};

/// Why a threaded evaluation failed. `E` is the error type of the caller's functions.
#[derive(Debug, Error)]
pub enum ThreadedError<E> {
    /// Creating a worker's state failed (the lowest failing worker is reported).
    #[error("creating the state of worker {worker} failed: {error}")]
    State {
        /// Worker index.
        worker: usize,
        /// The factory's error.
        error: E,
    },

    /// Evaluating an individual failed (the lowest failing index is reported).
    #[error("evaluating individual {index} of the batch failed: {error}")]
    Evaluation {
        /// Index in the batch.
        index: usize,
        /// The function's error.
        error: E,
    },

    /// The operating system refused to start a worker thread.
    #[error("starting worker thread {worker} failed: {reason}")]
    Spawn {
        /// Worker index.
        worker: usize,
        /// The system's reason.
        reason: String,
    },

    /// A worker panicked, now or in an earlier batch.
    #[error("worker {worker} panicked: {message}")]
    WorkerPanicked {
        /// Worker index.
        worker: usize,
        /// The panic message, if it was a string.
        message: String,
    },
}

/// Runs `body` with an evaluator over `threads` worker threads (0 means one per available
/// core), then shuts the workers down and returns what `body` returned.
///
/// Each worker `i` first calls `make_state(i)` on its own thread; if any fails, `body` is not
/// run and the error of the lowest failing worker is returned. Individuals are then
/// evaluated by `evaluate(&mut state, individual)`. The state type need not be `Send`.
///
/// ```
/// use harness_core::optimize::{with_threaded_evaluator, Evaluation, GaOptions, GeneticAlgorithm, Variable};
/// let variables = vec![Variable::new("x", -1.0, 1.0)?];
/// let options = GaOptions { generations: 5, ..GaOptions::default() };
/// let ga = GeneticAlgorithm::new(variables, options)?;
/// let result = with_threaded_evaluator(
///     2,
///     |_worker| Ok::<_, String>(()),
///     |_state, x| Ok(Evaluation::feasible(x[0] * x[0])),
///     |evaluator| ga.run(evaluator),
/// )??;
/// assert!(result.best_objective < 0.1);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn with_threaded_evaluator<S, E, M, F, B, R>(
    threads: usize,
    make_state: M,
    evaluate: F,
    body: B,
) -> Result<R, ThreadedError<E>>
where
    M: Fn(usize) -> Result<S, E> + Sync,
    F: Fn(&mut S, &[f64]) -> Result<Evaluation, E> + Sync,
    E: Send,
    B: FnOnce(&mut ThreadedEvaluator<E>) -> R,
{
    let threads = if threads == 0 {
        thread::available_parallelism().map_or(1, usize::from)
    } else {
        threads
    };
    thread::scope(|scope| {
        let mut workers = Vec::with_capacity(threads);
        let mut failure = None;
        for worker in 0..threads {
            let (job_sender, jobs) = channel();
            let (reply_sender, replies) = channel();
            let (make_state, evaluate) = (&make_state, &evaluate);
            let spawned = thread::Builder::new()
                .name(format!("evaluator-{worker}"))
                .spawn_scoped(scope, move || {
                    run_worker(worker, make_state, evaluate, jobs, reply_sender)
                });
            if let Err(error) = spawned {
                failure = Some(ThreadedError::Spawn {
                    worker,
                    reason: error.to_string(),
                });
                break;
            }
            workers.push(WorkerLink {
                jobs: job_sender,
                replies,
            });
        }

        for (worker, link) in workers.iter().enumerate() {
            let error = match link.replies.recv() {
                Ok(Reply::Ready) => continue,
                Ok(Reply::StateFailed(error)) => ThreadedError::State { worker, error },
                Ok(Reply::Panicked(message)) => ThreadedError::WorkerPanicked { worker, message },
                Ok(Reply::Done(_)) | Err(_) => gone(worker),
            };
            failure.get_or_insert(error);
        }
        if let Some(error) = failure {
            return Err(error);
        }
        let mut evaluator = ThreadedEvaluator { workers };
        Ok(body(&mut evaluator))
        // Dropping the evaluator closes the job channels, so the workers return.
    })
}

/// The evaluator handed to the body of [`with_threaded_evaluator`].
pub struct ThreadedEvaluator<E> {
    workers: Vec<WorkerLink<E>>,
}

impl<E> ThreadedEvaluator<E> {
    /// Number of worker threads.
    pub fn threads(&self) -> usize {
        self.workers.len()
    }
}

impl<E> Evaluator for ThreadedEvaluator<E> {
    type Error = ThreadedError<E>;

    fn evaluate(&mut self, population: &[Vec<f64>]) -> Result<Vec<Evaluation>, Self::Error> {
        if population.is_empty() {
            return Ok(Vec::new());
        }
        let chunk_len = population.len().div_ceil(self.workers.len());
        let chunks: Vec<&[Vec<f64>]> = population.chunks(chunk_len).collect();

        // Send every chunk first so the workers run concurrently, then collect every reply
        // (even after a failure, so that no stale reply is left for the next batch).
        let sent: Vec<bool> = self
            .workers
            .iter()
            .zip(&chunks)
            .map(|(link, chunk)| link.jobs.send(chunk.to_vec()).is_ok())
            .collect();
        let mut results = Vec::with_capacity(population.len());
        let mut failure = None;
        for (worker, (link, was_sent)) in self.workers.iter().zip(sent).enumerate() {
            let reply = if was_sent {
                link.replies.recv().ok()
            } else {
                None
            };
            let error = match reply {
                Some(Reply::Done(Ok(evaluations))) => {
                    results.extend(evaluations);
                    continue;
                }
                Some(Reply::Done(Err((offset, error)))) => ThreadedError::Evaluation {
                    index: worker * chunk_len + offset,
                    error,
                },
                Some(Reply::Panicked(message)) => ThreadedError::WorkerPanicked { worker, message },
                Some(Reply::Ready | Reply::StateFailed(_)) | None => gone(worker),
            };
            failure.get_or_insert(error);
        }
        match failure {
            Some(error) => Err(error),
            None => Ok(results),
        }
    }
}

/// The main thread's ends of one worker's channels.
struct WorkerLink<E> {
    jobs: Sender<Vec<Vec<f64>>>,
    replies: Receiver<Reply<E>>,
}

/// A worker's answer.
enum Reply<E> {
    /// The state was created.
    Ready,
    /// The state could not be created; the worker has ended.
    StateFailed(E),
    /// A chunk's evaluations, or the offset of the first failing individual and its error.
    Done(Result<Vec<Evaluation>, (usize, E)>),
    /// The factory or the function panicked; the worker has ended.
    Panicked(String),
}

fn run_worker<S, E, M, F>(
    worker: usize,
    make_state: &M,
    evaluate: &F,
    jobs: Receiver<Vec<Vec<f64>>>,
    replies: Sender<Reply<E>>,
) where
    M: Fn(usize) -> Result<S, E>,
    F: Fn(&mut S, &[f64]) -> Result<Evaluation, E>,
{
    let mut state = match catch_unwind(AssertUnwindSafe(|| make_state(worker))) {
        Ok(Ok(state)) => state,
        Ok(Err(error)) => {
            let _ = replies.send(Reply::StateFailed(error));
            return;
        }
        Err(payload) => {
            let _ = replies.send(Reply::Panicked(panic_message(payload.as_ref())));
            return;
        }
    };
    if replies.send(Reply::Ready).is_err() {
        return;
    }
    while let Ok(chunk) = jobs.recv() {
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            chunk
                .iter()
                .enumerate()
                .map(|(offset, individual)| {
                    evaluate(&mut state, individual).map_err(|e| (offset, e))
                })
                .collect::<Result<Vec<_>, _>>()
        }));
        let (reply, keep_going) = match outcome {
            Ok(result) => (Reply::Done(result), true),
            Err(payload) => (Reply::Panicked(panic_message(payload.as_ref())), false),
        };
        if replies.send(reply).is_err() || !keep_going {
            return;
        }
    }
}

fn gone<E>(worker: usize) -> ThreadedError<E> {
    ThreadedError::WorkerPanicked {
        worker,
        message: "the worker ended after an earlier panic".into(),
    }
}

fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(text) = payload.downcast_ref::<&str>() {
        (*text).to_string()
    } else if let Some(text) = payload.downcast_ref::<String>() {
        text.clone()
    } else {
        "(non-string panic payload)".into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(_: &mut (), x: &[f64]) -> Result<Evaluation, String> {
        Ok(Evaluation::feasible(x[0] * x[0]))
    }

    #[test]
    fn results_are_placed_by_index() {
        let batch: Vec<Vec<f64>> = (0..11).map(|i| vec![i as f64]).collect();
        for threads in [1, 3, 4, 20] {
            let results =
                with_threaded_evaluator(threads, |_| Ok(()), square, |ev| ev.evaluate(&batch))
                    .unwrap()
                    .unwrap();
            let objectives: Vec<f64> = results.iter().map(|e| e.objective).collect();
            let expected: Vec<f64> = (0..11).map(|i| (i * i) as f64).collect();
            assert_eq!(objectives, expected, "{threads} threads");
        }
    }

    #[test]
    fn each_worker_keeps_its_own_state_on_its_own_thread() {
        // A !Send state: Rc cannot cross threads, so it must stay on its worker.
        use std::rc::Rc;
        let batch: Vec<Vec<f64>> = (0..8).map(|i| vec![i as f64]).collect();
        let workers = with_threaded_evaluator(
            4,
            |worker| Ok::<_, String>(Rc::new(worker)),
            |state, _| Ok(Evaluation::feasible(**state as f64)),
            |ev| ev.evaluate(&batch),
        )
        .unwrap()
        .unwrap();
        let workers: Vec<f64> = workers.iter().map(|e| e.objective).collect();
        assert_eq!(workers, vec![0.0, 0.0, 1.0, 1.0, 2.0, 2.0, 3.0, 3.0]);
    }

    #[test]
    fn the_lowest_failing_index_is_reported() {
        let batch: Vec<Vec<f64>> = (0..9).map(|i| vec![i as f64]).collect();
        let failing = |_: &mut (), x: &[f64]| {
            if x[0] == 5.0 || x[0] == 7.0 {
                Err(format!("bad {}", x[0]))
            } else {
                Ok(Evaluation::feasible(0.0))
            }
        };
        let error = with_threaded_evaluator(3, |_| Ok(()), failing, |ev| ev.evaluate(&batch))
            .unwrap()
            .unwrap_err();
        assert!(
            matches!(error, ThreadedError::Evaluation { index: 5, ref error } if error == "bad 5")
        );
    }

    #[test]
    fn state_failures_and_panics_are_errors() {
        let error = with_threaded_evaluator(
            3,
            |worker| {
                if worker >= 1 {
                    Err(format!("no FMU for {worker}"))
                } else {
                    Ok(())
                }
            },
            square,
            |_| (),
        )
        .unwrap_err();
        assert!(matches!(error, ThreadedError::State { worker: 1, .. }));

        let batch: Vec<Vec<f64>> = (0..4).map(|i| vec![i as f64]).collect();
        let outcome = with_threaded_evaluator(
            2,
            |_| Ok::<_, String>(()),
            |_, x| {
                if x[0] == 3.0 {
                    panic!("diverged")
                } else {
                    Ok(Evaluation::feasible(x[0]))
                }
            },
            |ev| (ev.evaluate(&batch), ev.evaluate(&batch)),
        )
        .unwrap();
        for attempt in [outcome.0, outcome.1] {
            assert!(matches!(
                attempt,
                Err(ThreadedError::WorkerPanicked { worker: 1, .. })
            ));
        }
    }
}
