//! The monitor's saved state on disk: JSON (numbers in their shortest round-trip form, so
//! that every sum reads back to the same bits), written beside its place, flushed and moved
//! over it, so that a crash or a power cut mid-write leaves the last whole state, never a
//! part of one.

use std::path::Path;

use serde::{de::DeserializeOwned, Serialize};

/// What a state file must say it is.
pub const FORMAT: &str = "harness-monitor-state";

/// The format's version; a state of another is refused, not guessed at.
pub const VERSION: u32 = 1;

/// The largest state file read, bytes: a state holds one integration window per axis (a
/// second at 10 kHz is 10 000 numbers), nothing that grows with the shift.
pub const MAX_STATE_BYTES: u64 = 64 << 20;

/// Why a state could not be saved or read.
#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    #[error("writing the state {path}")]
    Write {
        path: String,
        source: std::io::Error,
    },
    #[error("reading the state {path}")]
    Read {
        path: String,
        source: std::io::Error,
    },
    #[error("the state {path} is {size} bytes, more than the {MAX_STATE_BYTES} a monitor's state holds: it is not one")]
    TooLarge { path: String, size: u64 },
    #[error("the state {path} is not a monitor's state: {reason}")]
    NotAState { path: String, reason: String },
}

#[derive(Serialize)]
struct Envelope<'a, T> {
    format: &'a str,
    version: u32,
    state: &'a T,
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Loaded<T> {
    format: String,
    version: u32,
    state: T,
}

/// Saves `state` to `path` atomically.
///
/// # Errors
/// [`CheckpointError::Write`].
pub fn save<T: Serialize>(path: &Path, state: &T) -> Result<(), CheckpointError> {
    let write = |source| CheckpointError::Write {
        path: path.display().to_string(),
        source,
    };
    let text = serde_json::to_vec(&Envelope {
        format: FORMAT,
        version: VERSION,
        state,
    })
    .map_err(|error| write(std::io::Error::other(error)))?;
    crate::atomic_files::write_atomically(path, &text).map_err(write)
}

/// Reads the state saved at `path`.
///
/// # Errors
/// [`CheckpointError::Read`], [`CheckpointError::TooLarge`], or
/// [`CheckpointError::NotAState`] for a file of another format or version, or whose
/// contents do not fit.
pub fn load<T: DeserializeOwned>(path: &Path) -> Result<T, CheckpointError> {
    let shown = || path.display().to_string();
    let read = |source| CheckpointError::Read {
        path: shown(),
        source,
    };
    let size = std::fs::metadata(path).map_err(read)?.len();
    if size > MAX_STATE_BYTES {
        return Err(CheckpointError::TooLarge {
            path: shown(),
            size,
        });
    }
    let bytes = std::fs::read(path).map_err(read)?;
    let not_a_state = |reason: String| CheckpointError::NotAState {
        path: shown(),
        reason,
    };
    let loaded: Loaded<T> = serde_json::from_slice(&bytes).map_err(|error| {
        not_a_state(if error.is_eof() {
            "it ends early".to_string()
        } else {
            error.to_string()
        })
    })?;
    if loaded.format != FORMAT {
        return Err(not_a_state(format!("its format is \"{}\"", loaded.format)));
    }
    if loaded.version != VERSION {
        return Err(not_a_state(format!(
            "it is of version {}, this harness reads version {VERSION}",
            loaded.version
        )));
    }
    Ok(loaded.state)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_state_reads_back_to_the_same_bits_and_a_foreign_file_is_refused() {
        let folder = tempfile::tempdir().unwrap();
        let path = folder.path().join("shift.state");
        let values = vec![0.1 + 0.2, 1e-300, std::f64::consts::PI, -0.0];
        save(&path, &values).unwrap();
        let back: Vec<f64> = load(&path).unwrap();
        let bits = |values: &[f64]| values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&back), bits(&values));

        std::fs::write(&path, br#"{"format":"other","version":1,"state":[]}"#).unwrap();
        let error = load::<Vec<f64>>(&path).unwrap_err().to_string();
        assert!(error.contains("its format is \"other\""), "{error}");
        std::fs::write(
            &path,
            br#"{"format":"harness-monitor-state","version":1,"sta"#,
        )
        .unwrap();
        let error = load::<Vec<f64>>(&path).unwrap_err().to_string();
        assert!(error.contains("ends early"), "{error}");
    }
}
