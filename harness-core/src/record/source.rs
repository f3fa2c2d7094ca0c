//! Where a record comes from: a CSV file (in a meter's or a spreadsheet's layout) or a WAV
//! file (one channel per axis), read the same way, row by row.

use std::path::{Path, PathBuf};

use crate::record::wav::{is_wav, scan_wav, WavOptions};
use crate::record::{scan_csv_with, ReadOptions, RecordError, RecordShape};

/// A record file and how to read it.
#[derive(Debug, Clone, PartialEq)]
pub enum RecordSource {
    Csv { path: PathBuf, options: ReadOptions },
    Wav { path: PathBuf, options: WavOptions },
}

impl RecordSource {
    /// A WAV source for a `.wav` path, else a CSV one.
    pub fn for_path(path: &Path, csv: &ReadOptions, wav: &WavOptions) -> RecordSource {
        if is_wav(path) {
            RecordSource::Wav {
                path: path.to_path_buf(),
                options: wav.clone(),
            }
        } else {
            RecordSource::Csv {
                path: path.to_path_buf(),
                options: csv.clone(),
            }
        }
    }

    pub fn path(&self) -> &Path {
        match self {
            RecordSource::Csv { path, .. } | RecordSource::Wav { path, .. } => path,
        }
    }

    /// How a column is named in a report: `column az`, `channel 1`.
    pub fn describe(&self, column: &str) -> String {
        match self {
            RecordSource::Csv { .. } => format!("column {column}"),
            RecordSource::Wav { .. } => format!("channel {}", column.trim()),
        }
    }

    /// Hands each row's time and the values of `columns` to `row`, with every check of the
    /// format, in constant memory.
    pub fn scan<E: From<RecordError>>(
        &self,
        columns: &[String],
        row: impl FnMut(f64, &[f64]) -> Result<(), E>,
    ) -> Result<RecordShape, E> {
        match self {
            RecordSource::Csv { path, options } => scan_csv_with(path, options, columns, row),
            RecordSource::Wav { path, options } => scan_wav(path, options, columns, row),
        }
    }
}
