//! Running untrusted FMUs in a child process, so that a crash, an abort or a hang inside
//! the FMU ends that child, not the harness.
//!
//! A [`Worker`] is a child process that answers one line per request line. The lines are
//! numbered (`<number> <text>`) and the answer must carry its request's number, so nothing
//! but the protocol can be taken for an answer; an answer is at most [`MAX_ANSWER_BYTES`]
//! long. The child takes the protocol off its standard streams before it loads any FMU
//! ([`ChildChannel::take`]): what an FMU prints to standard output goes to standard error,
//! and what it reads from standard input is empty. The parent waits for each answer at most
//! the request's time limit; when the child dies (a signal, an abort, an exit), does not
//! answer in time or answers out of turn, it is killed, the request fails with a
//! [`WorkerFault`] saying which, and the next request starts a fresh child. Each child gets
//! its own temporary folder (`TMPDIR`), removed when the child has ended, so an FMU unpacked
//! by a killed child leaves nothing behind.
//!
//! The cost is one process start (and FMU unpacking) per child and one round trip of a
//! short line per request; see docs/src/reference/limits.md for measurements.

use std::ffi::OsString;
use std::io::{BufRead, BufReader, Read, Write};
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
        let temporary = crate::scratch_folder::create(prefix)
            .map_err(|error| WorkerFault::Io(error.to_string()))?;
        let mut command = Command::new(&self.program);
        command
            .args(&self.arguments)
            .envs(TEMPORARY_FOLDER_VARIABLES.map(|variable| (variable, temporary.path())));
        contain(&mut command);
        Ok((command, temporary))
    }
}

/// The longest answer line a child may send, bytes: a design's answer is a few dozen bytes,
/// a failure's reason a message; anything longer is not the protocol.
pub const MAX_ANSWER_BYTES: usize = 1 << 20;

/// Starts a child in a process group of its own (so it and whatever it starts are stopped
/// together, [`stop_group`]), killed when this process dies (Linux's parent-death signal),
/// and with core dumps off (a crashing FMU leaves no core file behind).
fn contain(command: &mut Command) {
    #[cfg(unix)]
    {
        use std::os::unix::process::CommandExt;
        command.process_group(0);
        // SAFETY: between fork and exec only async-signal-safe system calls are made.
        unsafe {
            command.pre_exec(|| {
                let no_core = libc::rlimit {
                    rlim_cur: 0,
                    rlim_max: 0,
                };
                libc::setrlimit(libc::RLIMIT_CORE, &no_core);
                #[cfg(target_os = "linux")]
                libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL);
                Ok(())
            });
        }
    }
}

/// Kills `child` and every process of its group, and reaps the child.
fn stop_group(child: &mut Child) {
    #[cfg(unix)]
    if let Ok(pid) = i32::try_from(child.id()) {
        // SAFETY: a signal to the group the child leads (its id is the group's).
        unsafe {
            libc::kill(-pid, libc::SIGKILL);
        }
    }
    let _ = child.kill();
    let _ = child.wait();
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
    #[error("the FMU's process broke the protocol and was stopped: {0}")]
    Protocol(String),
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
    answers: Receiver<Result<String, String>>,
    /// The number of the next line sent (the set-up line is 0).
    next_number: u64,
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
    /// the request, and that answer is returned as an error if it is not `ready`. The
    /// answer is returned without its number.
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
            stop_group(&mut child);
            return Err(WorkerFault::Io("no pipes to the child".into()));
        };
        let (sender, answers) = channel();
        std::thread::Builder::new()
            .name("worker-reader".into())
            .spawn(move || {
                let mut output = BufReader::new(output);
                loop {
                    let line = read_bounded_line(&mut output, MAX_ANSWER_BYTES);
                    let last = !matches!(line, Ok(Some(_)));
                    let message = match line {
                        Ok(Some(line)) => Ok(line),
                        Ok(None) => break,
                        Err(reason) => Err(reason),
                    };
                    if sender.send(message).is_err() || last {
                        break;
                    }
                }
            })
            .map_err(io)?;
        writeln!(input, "0 {}", self.setup).map_err(io)?;
        input.flush().map_err(io)?;
        Ok(Running {
            child,
            input,
            answers,
            next_number: 0,
            temporary,
        })
    }

    /// Sends `line` (if any: the set-up line went with the child's start) to the running
    /// child under the next number and waits for the one answer line that carries it.
    fn exchange(&mut self, line: Option<&str>, limit: Duration) -> Result<String, WorkerFault> {
        let Some(running) = self.running.as_mut() else {
            return Err(WorkerFault::Io("no child is running".into()));
        };
        if let Some(line) = line {
            running.next_number += 1;
            let number = running.next_number;
            let sent =
                writeln!(running.input, "{number} {line}").and_then(|()| running.input.flush());
            if sent.is_err() {
                return Err(WorkerFault::Ended(self.stop(true)));
            }
        }
        let number = running.next_number;
        match running.answers.recv_timeout(limit) {
            Ok(Ok(answer)) => match split_number(&answer) {
                Some((answered, text)) if answered == number => Ok(text.to_string()),
                _ => {
                    self.stop(false);
                    Err(WorkerFault::Protocol(format!(
                        "request {number} was answered {:?}",
                        shortened(&answer)
                    )))
                }
            },
            Ok(Err(reason)) => {
                self.stop(false);
                Err(WorkerFault::Protocol(reason))
            }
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
            Some(status) => {
                // What the child started may still run in its group.
                stop_group(&mut running.child);
                describe_exit(status)
            }
            None => {
                // The kill may race with the child's own end; either way it is reaped.
                stop_group(&mut running.child);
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

/// A line's number and its text: `"<number> <text>"`.
fn split_number(line: &str) -> Option<(u64, &str)> {
    let (number, text) = line.split_once(' ')?;
    Some((number.parse().ok()?, text))
}

/// At most the first 200 characters of `text`, for a message.
fn shortened(text: &str) -> String {
    match text.char_indices().nth(200) {
        Some((end, _)) => format!("{}…", &text[..end]),
        None => text.to_string(),
    }
}

/// The next line of `input` without its line end, `None` at the end of the input, or why
/// it is not a line: longer than `limit` bytes, or not UTF-8.
fn read_bounded_line(input: &mut impl BufRead, limit: usize) -> Result<Option<String>, String> {
    let mut line = Vec::new();
    let read = input
        .by_ref()
        .take(limit as u64 + 1)
        .read_until(b'\n', &mut line)
        .map_err(|error| error.to_string())?;
    if read == 0 {
        return Ok(None);
    }
    if line.last() == Some(&b'\n') {
        line.pop();
        if line.last() == Some(&b'\r') {
            line.pop();
        }
    } else if line.len() > limit {
        return Err(format!("an answer longer than {limit} bytes"));
    }
    String::from_utf8(line)
        .map(Some)
        .map_err(|_| "an answer that is not UTF-8 text".to_string())
}

/// The child's side of the protocol: numbered request lines in, numbered answer lines out,
/// on descriptors of its own.
pub struct ChildChannel {
    requests: Box<dyn BufRead>,
    answers: Box<dyn Write>,
}

impl ChildChannel {
    /// Takes the protocol off the standard streams, before any FMU is loaded: the requests
    /// are read from a duplicate of standard input and the answers written to a duplicate of
    /// standard output, then standard input is pointed at the null device and standard
    /// output at standard error. What an FMU prints can then never reach the parent as an
    /// answer, nor can it read a request. (On systems without POSIX descriptors the standard
    /// streams themselves are used.)
    pub fn take() -> std::io::Result<ChildChannel> {
        #[cfg(unix)]
        {
            use std::os::fd::AsFd;
            let requests = std::io::stdin().as_fd().try_clone_to_owned()?;
            let answers = std::io::stdout().as_fd().try_clone_to_owned()?;
            let null = std::fs::File::open("/dev/null")?;
            // SAFETY: dup2 on descriptors this process owns; 0 and 1 are replaced atomically.
            let redirected = unsafe {
                use std::os::fd::AsRawFd;
                libc::dup2(null.as_raw_fd(), 0) == 0 && libc::dup2(2, 1) == 1
            };
            if !redirected {
                return Err(std::io::Error::last_os_error());
            }
            Ok(ChildChannel::new(
                BufReader::new(std::fs::File::from(requests)),
                std::fs::File::from(answers),
            ))
        }
        #[cfg(not(unix))]
        {
            Ok(ChildChannel::new(
                BufReader::new(std::io::stdin()),
                std::io::stdout(),
            ))
        }
    }

    /// A channel over any reader and writer (for tests).
    pub fn new(requests: impl BufRead + 'static, answers: impl Write + 'static) -> ChildChannel {
        ChildChannel {
            requests: Box::new(requests),
            answers: Box::new(answers),
        }
    }

    /// The next request: its number and text; `None` when the parent has closed the input.
    pub fn next_request(&mut self) -> Option<std::io::Result<(u64, String)>> {
        let line = match read_bounded_line(&mut self.requests, MAX_ANSWER_BYTES) {
            Ok(Some(line)) => line,
            Ok(None) => return None,
            Err(reason) => return Some(Err(std::io::Error::other(reason))),
        };
        Some(match split_number(&line) {
            Some((number, text)) => Ok((number, text.to_string())),
            None => Err(std::io::Error::other(format!(
                "a request without its number: {:?}",
                shortened(&line)
            ))),
        })
    }

    /// Answers request `number` with `text` (one line; a line end in it is replaced).
    pub fn answer(&mut self, number: u64, text: &str) -> std::io::Result<()> {
        let text = text.replace(['\n', '\r'], " ");
        writeln!(self.answers, "{number} {text}")?;
        self.answers.flush()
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
            stop_group(&mut child);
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_are_read_up_to_their_limit_and_no_further() {
        let mut input = std::io::Cursor::new(b"1 short\r\n2 a line far too long\n".to_vec());
        assert_eq!(
            read_bounded_line(&mut input, 12),
            Ok(Some("1 short".into()))
        );
        assert_eq!(
            read_bounded_line(&mut input, 12),
            Err("an answer longer than 12 bytes".into())
        );
        let mut input = std::io::Cursor::new(b"4 ok\n".to_vec());
        assert_eq!(read_bounded_line(&mut input, 4), Ok(Some("4 ok".into())));
        assert_eq!(read_bounded_line(&mut input, 4), Ok(None));
        let mut binary = std::io::Cursor::new(vec![b'1', b' ', 0xff, b'\n']);
        assert!(read_bounded_line(&mut binary, 100).is_err());
    }

    #[test]
    fn numbers_are_split_from_the_text() {
        assert_eq!(split_number("17 {\"a\":1}"), Some((17, "{\"a\":1}")));
        assert_eq!(split_number("ready"), None);
        assert_eq!(split_number("x ready"), None);
        assert_eq!(split_number("-1 ready"), None);
    }

    #[test]
    fn the_child_side_reads_numbered_requests_and_numbers_its_answers() {
        let answers = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
        struct Shared(std::sync::Arc<std::sync::Mutex<Vec<u8>>>);
        impl Write for Shared {
            fn write(&mut self, bytes: &[u8]) -> std::io::Result<usize> {
                self.0.lock().unwrap().extend_from_slice(bytes);
                Ok(bytes.len())
            }
            fn flush(&mut self) -> std::io::Result<()> {
                Ok(())
            }
        }
        let requests = std::io::Cursor::new(b"0 setup\n1 [1.5]\nno number\n".to_vec());
        let mut channel = ChildChannel::new(requests, Shared(answers.clone()));
        assert_eq!(
            channel.next_request().unwrap().unwrap(),
            (0, "setup".into())
        );
        channel.answer(0, "ready").unwrap();
        assert_eq!(
            channel.next_request().unwrap().unwrap(),
            (1, "[1.5]".into())
        );
        channel.answer(1, "two\nlines").unwrap();
        assert!(channel.next_request().unwrap().is_err());
        assert!(channel.next_request().is_none());
        assert_eq!(
            String::from_utf8(answers.lock().unwrap().clone()).unwrap(),
            "0 ready\n1 two lines\n"
        );
    }
}
