//! Running untrusted FMUs in a child process, so that a crash, an abort or a hang inside
//! the FMU ends that child, not the harness.
//!
//! A [`Worker`] is a child process that answers one line of JSON per request line on its
//! standard input. The parent waits for each answer at most the request's time limit; when
//! the child dies (a signal, an abort, an exit) or does not answer in time, it is killed, the
//! request fails with a [`WorkerFault`] saying which, and the next request starts a fresh
//! child. Each child gets its own temporary folder (`TMPDIR`), removed when the child has
//! ended, so an FMU unpacked by a killed child leaves nothing behind.
//!
//! The cost is one process start (and FMU unpacking) per child and one round trip of a
//! short line per request; see the README's "Security and limits" for measurements.

use std::ffi::OsString;
use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::mpsc::{channel, Receiver, RecvTimeoutError};
use std::time::Duration;

/// The environment variables that name the temporary folder (Unix reads `TMPDIR`,
/// Windows `TMP` and `TEMP`); a child gets all three set to its own folder.
pub const TEMPORARY_FOLDER_VARIABLES: [&str; 3] = ["TMPDIR", "TMP", "TEMP"];

/// How to start a worker: a program and its arguments (the harness itself, with its
/// hidden worker command).
#[derive(Debug, Clone, PartialEq)]
pub struct WorkerCommand {
    pub program: PathBuf,
    pub arguments: Vec<OsString>,
}

impl WorkerCommand {
    /// The command, with a new temporary folder of its own as its `TMPDIR` (`TMP`, `TEMP`);
    /// the folder is removed when the returned guard is dropped.
    fn in_own_folder(&self, prefix: &str) -> Result<(Command, tempfile::TempDir), WorkerFault> {
        let temporary = tempfile::Builder::new()
            .prefix(prefix)
            .tempdir()
            .map_err(|error| WorkerFault::Io(error.to_string()))?;
        let mut command = Command::new(&self.program);
        command
            .args(&self.arguments)
            .envs(TEMPORARY_FOLDER_VARIABLES.map(|variable| (variable, temporary.path())));
        Ok((command, temporary))
    }
}

/// Why a request got no answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WorkerFault {
    #[error("the FMU's process did not finish within {0} s and was stopped")]
    TimedOut(f64),
    #[error("the FMU's process died ({0})")]
    Ended(String),
    #[error("the FMU's process could not be started or reached: {0}")]
    Io(String),
}

/// A running child, or none yet.
pub struct Worker {
    command: WorkerCommand,
    /// The first line sent to every new child (its set-up).
    setup: String,
    running: Option<Running>,
}

struct Running {
    child: Child,
    input: ChildStdin,
    answers: Receiver<String>,
    /// The child's TMPDIR, removed after the child has ended.
    temporary: tempfile::TempDir,
}

impl Worker {
    /// A worker that starts `command` and sends it `setup` as its first line whenever a
    /// child is started. No process is started until the first request.
    pub fn new(command: WorkerCommand, setup: String) -> Worker {
        Worker {
            command,
            setup,
            running: None,
        }
    }

    /// Sends `request` (one line, without the newline) and waits at most `limit` for the
    /// answer line. A child is started first if none runs; it answers its set-up line before
    /// the request, and that answer is returned as an error if it is not `ready`.
    pub fn request(&mut self, request: &str, limit: Duration) -> Result<String, WorkerFault> {
        if self.running.is_none() {
            let running = self.start()?;
            self.running = Some(running);
            let ready = self.exchange(None, limit)?;
            if ready != "ready" {
                self.stop(false);
                return Err(WorkerFault::Ended(format!(
                    "it refused its set-up: {ready}"
                )));
            }
        }
        self.exchange(Some(request), limit)
    }

    fn start(&self) -> Result<Running, WorkerFault> {
        let io = |error: std::io::Error| WorkerFault::Io(error.to_string());
        let (mut command, temporary) = self.command.in_own_folder("harness-worker")?;
        let mut child = command
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .map_err(io)?;
        let (Some(mut input), Some(output)) = (child.stdin.take(), child.stdout.take()) else {
            let _ = child.kill();
            let _ = child.wait();
            return Err(WorkerFault::Io("no pipes to the child".into()));
        };
        let (sender, answers) = channel();
        std::thread::Builder::new()
            .name("worker-reader".into())
            .spawn(move || {
                for line in BufReader::new(output).lines() {
                    let Ok(line) = line else { break };
                    if sender.send(line).is_err() {
                        break;
                    }
                }
            })
            .map_err(io)?;
        writeln!(input, "{}", self.setup).map_err(io)?;
        input.flush().map_err(io)?;
        Ok(Running {
            child,
            input,
            answers,
            temporary,
        })
    }

    /// Sends `line` (if any) to the running child and waits for one answer line.
    fn exchange(&mut self, line: Option<&str>, limit: Duration) -> Result<String, WorkerFault> {
        let Some(running) = self.running.as_mut() else {
            return Err(WorkerFault::Io("no child is running".into()));
        };
        if let Some(line) = line {
            let sent = writeln!(running.input, "{line}").and_then(|()| running.input.flush());
            if sent.is_err() {
                return Err(WorkerFault::Ended(self.stop(true)));
            }
        }
        match running.answers.recv_timeout(limit) {
            Ok(answer) => Ok(answer),
            Err(RecvTimeoutError::Timeout) => {
                self.stop(false);
                Err(WorkerFault::TimedOut(limit.as_secs_f64()))
            }
            Err(RecvTimeoutError::Disconnected) => Err(WorkerFault::Ended(self.stop(true))),
        }
    }

    /// Ends the child, removes its folder and describes how it ended. A child that is
    /// expected to have ended (its output closed) is given a second to do so before it is
    /// killed; any other is killed at once.
    fn stop(&mut self, expect_exit: bool) -> String {
        let Some(mut running) = self.running.take() else {
            return "not running".into();
        };
        let mut status = running.child.try_wait().ok().flatten();
        if expect_exit {
            for _ in 0..100 {
                if status.is_some() {
                    break;
                }
                std::thread::sleep(Duration::from_millis(10));
                status = running.child.try_wait().ok().flatten();
            }
        }
        let description = match status {
            Some(status) => describe_exit(status),
            None => {
                // The kill may race with the child's own end; either way it is reaped.
                let _ = running.child.kill();
                let _ = running.child.wait();
                "stopped".into()
            }
        };
        drop(running.temporary);
        description
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        self.stop(false);
    }
}

/// Runs `command` as a child with its own `TMPDIR` (removed afterwards) and the parent's
/// standard input and outputs, waiting at most `limit`. Returns the child's exit code; a
/// child that is killed by a signal or overruns the limit is a [`WorkerFault`].
pub fn run_to_end(command: &WorkerCommand, limit: Option<Duration>) -> Result<i32, WorkerFault> {
    let io = |error: std::io::Error| WorkerFault::Io(error.to_string());
    // Dropped after the child has ended, which removes the child's folder.
    let (mut child_command, _temporary) = command.in_own_folder("harness-child")?;
    let mut child = child_command.spawn().map_err(io)?;
    let started = std::time::Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().map_err(io)? {
            break status;
        }
        if limit.is_some_and(|limit| started.elapsed() > limit) {
            let _ = child.kill();
            let _ = child.wait();
            return Err(WorkerFault::TimedOut(
                limit.map_or(0.0, |limit| limit.as_secs_f64()),
            ));
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    match status.code() {
        Some(code) => Ok(code),
        None => Err(WorkerFault::Ended(describe_exit(status))),
    }
}

/// How a process ended, in words: its exit code, or the signal that killed it.
fn describe_exit(status: std::process::ExitStatus) -> String {
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt;
        if let Some(signal) = status.signal() {
            let name = match signal {
                4 => " (SIGILL)",
                6 => " (SIGABRT: an abort)",
                7 => " (SIGBUS)",
                8 => " (SIGFPE)",
                9 => " (SIGKILL)",
                11 => " (SIGSEGV: a crash)",
                _ => "",
            };
            return format!("killed by signal {signal}{name}");
        }
    }
    match status.code() {
        Some(code) => format!("exit code {code}"),
        None => "no exit code".into(),
    }
}
