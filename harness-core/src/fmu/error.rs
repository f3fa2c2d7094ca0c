//! Errors of FMU import and simulation, each saying what went wrong and where.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    #[error("{path}: no such file or folder")]
    NotFound { path: PathBuf },
    #[error("{path}: not a zip archive (an .fmu is a zip file): {reason}")]
    NotAZip { path: PathBuf, reason: String },
    #[error("{path}: the archive has no modelDescription.xml at its root")]
    NoModelDescription { path: PathBuf },
    #[error("{path}: this is a system of FMUs in SSP (it has a SystemStructure.ssd), not an FMU: run it with `harness cosim`")]
    IsSystem { path: PathBuf },
    #[error("{path}: archive entry \"{entry}\" would be written outside the unpacking folder ({reason}); refusing to unpack")]
    UnsafeEntry {
        path: PathBuf,
        entry: String,
        reason: &'static str,
    },
    #[error("{path}: refused: {what}; raise the limit if this FMU is genuine (see --help)")]
    LimitExceeded { path: PathBuf, what: String },
    #[error(
        "{path}: modelDescription.xml is not a valid FMI {version} model description: {reason}"
    )]
    BadModelDescription {
        path: PathBuf,
        version: String,
        reason: String,
    },
    #[error(
        "{path}: the model description is FMI {version}; this master imports FMI 2.0 and FMI 3.0"
    )]
    UnsupportedVersion { path: PathBuf, version: String },
    #[error("{path}: the FMU does not support Co-Simulation (no <CoSimulation> element)")]
    NoCoSimulation { path: PathBuf },
    #[error("{path}: no binary for this platform: expected {expected}")]
    NoBinary { path: PathBuf, expected: String },
    #[error("{path}: the binary {binary} is unusable: {reason}")]
    BadBinary {
        path: PathBuf,
        binary: String,
        reason: String,
    },
    #[error("{path}: could not unpack or read the FMU: {reason}")]
    Io { path: PathBuf, reason: String },
    #[error("unknown variable \"{name}\"{hint}")]
    UnknownVariable { name: String, hint: String },
    #[error("variable \"{name}\": {reason}")]
    BadValue { name: String, reason: String },
    #[error("{path}: {call} failed{at}: {reason}")]
    Call {
        path: PathBuf,
        call: &'static str,
        at: String,
        reason: String,
    },
    /// The receiver of the samples failed (a file could not be written, say).
    #[error("{0}")]
    Sample(String),
    #[error("invalid simulation settings: {0}")]
    Settings(String),
    #[error("{path}: the run took longer than its limit of {limit_s} s (stopped at t = {time} s)")]
    TimedOut {
        path: PathBuf,
        limit_s: f64,
        time: f64,
    },
}

impl FmuError {
    /// A failed FMI call of the FMU at `path`, with the FMU's own last message when it
    /// logged one.
    pub fn call(
        path: &std::path::Path,
        call: &'static str,
        time: Option<f64>,
        reason: impl Into<String>,
    ) -> Self {
        FmuError::Call {
            path: path.to_path_buf(),
            call,
            at: time.map_or(String::new(), |time| format!(" at t = {time} s")),
            reason: reason.into(),
        }
    }
}
