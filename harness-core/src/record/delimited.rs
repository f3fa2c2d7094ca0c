//! Acceleration records from CSV files (measured and exported by a vibration meter, or
//! written by fmpy or this harness): a time column (or a stated rate) and one to three
//! acceleration columns, sampled at a fixed rate, in whatever layout and units the file uses
//! ([`crate::record::layout`]), converted to seconds and m/s².

use std::path::Path;

use super::layout;

/// The largest magnitude a record may hold: the VDV sums fourth powers, which overflow
/// beyond about 1e77; no acceleration, time or meter reading comes near this.
pub const MAX_MAGNITUDE: f64 = crate::iso2631::MAX_SAMPLE_MAGNITUDE;

/// Longest excerpt of a field quoted in an error (a field that runs on for lines is most
/// likely an unclosed quote, which would otherwise put the rest of the file in the message).
const EXCERPT_CHARACTERS: usize = 40;

/// `text` as it is, or its first characters and what follows, on one line.
fn quoted_excerpt(text: &str) -> String {
    let first_line = text.lines().next().unwrap_or("");
    let excerpt: String = first_line.chars().take(EXCERPT_CHARACTERS).collect();
    if excerpt.len() == text.len() {
        format!("\"{excerpt}\"")
    } else {
        format!("\"{excerpt}…\"")
    }
}

/// Why a record could not be read, with where.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    #[error("{path}: {reason}")]
    Io { path: String, reason: String },
    /// The options given do not fit the file (a channel it lacks, calibration factors for
    /// another number of channels).
    #[error("{path}: {reason}")]
    Options { path: String, reason: String },
    #[error("{path}: the file has no header line")]
    NoHeader { path: String },
    #[error("{path}: no column \"{column}\" (the header has: {available})")]
    MissingColumn {
        path: String,
        column: String,
        available: String,
    },
    #[error(
        "{path}: no time column \"{column}\" (the header has: {available}): name it with \
         --time-column, or give the sampling rate with --rate HZ"
    )]
    MissingTimeColumn {
        path: String,
        column: String,
        available: String,
    },
    #[error("{path}, line {line}, column \"{column}\": {text} is not a number")]
    NotANumber {
        path: String,
        line: u64,
        column: String,
        text: String,
    },
    #[error(
        "{path}, line {line}, column \"{column}\": the value is {value}; records must be finite"
    )]
    NonFinite {
        path: String,
        line: u64,
        column: String,
        value: f64,
    },
    #[error(
        "{path}, line {line}, column \"{column}\": the value {value:e} is too large to evaluate \
         (magnitudes up to {MAX_MAGNITUDE:e} are read: the fourth power in the VDV must stay finite)"
    )]
    TooLarge {
        path: String,
        line: u64,
        column: String,
        value: f64,
    },
    #[error("{path}, line {line}: the row has {found} fields, the header {expected}{hint}")]
    RaggedRow {
        path: String,
        line: u64,
        found: usize,
        expected: usize,
        /// What may have caused it (an unclosed quote), or empty.
        hint: String,
    },
    #[error(
        "{path}, line {line}: time {time} s does not increase (previous {previous} s){duplicate}"
    )]
    TimeNotIncreasing {
        path: String,
        line: u64,
        time: f64,
        previous: f64,
        duplicate: &'static str,
    },
    #[error(
        "{path}, line {line}: the time step {step} s differs from the record's {expected} s by more than 1 %: \
         the record must be sampled at a fixed rate (resample it first)"
    )]
    UnevenTime {
        path: String,
        line: u64,
        step: f64,
        expected: f64,
    },
    #[error("{path}: {samples} samples are too few; at least {minimum} are needed")]
    TooShort {
        path: String,
        samples: usize,
        minimum: usize,
    },
    #[error("{0}")]
    Columns(String),
    #[error(
        "{path}, column \"{column}\": the unit \"{unit}\" is not one the import knows ({known}); \
         give the column's unit with --unit if the file's is a spelling of one of them"
    )]
    UnknownUnit {
        path: String,
        column: String,
        unit: String,
        known: &'static str,
    },
    #[error("{path}, column \"{column}\": the file says \"{file}\", --unit says \"{given}\"")]
    ConflictingUnit {
        path: String,
        column: String,
        file: String,
        given: String,
    },
    #[error("{path}: the sampling rate {rate} Hz is not a positive number")]
    BadRate { path: String, rate: f64 },
}

/// The time column asked for when none is named: the header's column called time, t, Zeit,
/// temps, tiempo, tempo, tid or czas, in any case, with or without a unit.
pub const DEFAULT_TIME_COLUMN: &str = "time";

impl RecordError {
    /// Whether the options given, not the file, are wrong: a column or channel the file
    /// does not have, calibration factors that do not fit its channels.
    pub fn is_about_the_options(&self) -> bool {
        matches!(
            self,
            RecordError::MissingColumn { .. }
                | RecordError::MissingTimeColumn { .. }
                | RecordError::Options { .. }
                | RecordError::ConflictingUnit { .. }
        )
    }
}

/// How to read a record file beyond its layout, which is found from the file.
#[derive(Debug, Clone, PartialEq)]
pub struct ReadOptions {
    /// The time column (its unit from the file, seconds if it gives none); not read when
    /// `sample_rate_hz` is given.
    pub time_column: String,
    /// The sampling rate of a file with no usable time column, Hz.
    pub sample_rate_hz: Option<f64>,
    /// The unit of the acceleration columns whose file gives none (m/s² when `None`).
    pub unit: Option<String>,
}

impl ReadOptions {
    /// A time column, the units from the file.
    pub fn time(time_column: &str) -> ReadOptions {
        ReadOptions {
            time_column: time_column.to_string(),
            sample_rate_hz: None,
            unit: None,
        }
    }
}

/// A record sampled at a fixed rate.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    pub columns: Vec<String>,
    pub times: Vec<f64>,
    /// One vector per column in `columns`.
    pub values: Vec<Vec<f64>>,
    pub sample_rate_hz: f64,
}

impl Record {
    pub fn duration_s(&self) -> f64 {
        self.times.last().copied().unwrap_or(0.0) - self.times.first().copied().unwrap_or(0.0)
    }
}

/// The fewest samples a record may have (two seconds at 500 Hz would be 1000; the running
/// r.m.s. needs at least one second of data, which [`crate::iso2631`] checks per rate).
pub const MINIMUM_SAMPLES: usize = 16;

/// Reads `time_column` and `columns` from a CSV file with a header line. Header names may be
/// quoted (fmpy writes `"time","a"`); surrounding spaces are ignored.
pub fn read_csv(path: &Path, time_column: &str, columns: &[String]) -> Result<Record, RecordError> {
    read_csv_with(path, &ReadOptions::time(time_column), columns)
}

/// [`read_csv`] with [`ReadOptions`].
pub fn read_csv_with(
    path: &Path,
    options: &ReadOptions,
    columns: &[String],
) -> Result<Record, RecordError> {
    let shown = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|error| RecordError::Io {
        path: shown.clone(),
        reason: error.to_string(),
    })?;
    parse_csv_with(file, &shown, options, columns)
}

/// [`read_csv`] on any reader; `path` is only used in messages.
pub fn parse_csv(
    reader: impl std::io::Read,
    path: &str,
    time_column: &str,
    columns: &[String],
) -> Result<Record, RecordError> {
    parse_csv_with(reader, path, &ReadOptions::time(time_column), columns)
}

/// [`parse_csv`] with [`ReadOptions`].
pub fn parse_csv_with(
    reader: impl std::io::Read,
    path: &str,
    options: &ReadOptions,
    columns: &[String],
) -> Result<Record, RecordError> {
    let mut times = Vec::new();
    let mut values = vec![Vec::new(); columns.len()];
    let shape = scan(reader, path, options, columns, |time, row| {
        times.push(time);
        for (column, value) in values.iter_mut().zip(row) {
            column.push(*value);
        }
        Ok::<(), RecordError>(())
    })?;
    Ok(Record {
        columns: columns.to_vec(),
        times,
        values,
        sample_rate_hz: shape.sample_rate_hz,
    })
}

/// What a pass over a record found, without holding its samples.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordShape {
    pub samples: usize,
    pub first_time: f64,
    pub last_time: f64,
    /// `(samples − 1) / (last − first)`: the rate from the whole span, so rounding in the
    /// time stamps averages out.
    pub sample_rate_hz: f64,
    /// The unit each column asked for was read in, and where it came from, in their order.
    pub units: Vec<super::ColumnUnit>,
}

impl RecordShape {
    pub fn duration_s(&self) -> f64 {
        self.last_time - self.first_time
    }
}

/// Reads the CSV file at `path` row by row, with every check of [`read_csv`], handing each
/// row's time and values (in the order of `columns`) to `row`, in constant memory.
pub fn scan_csv<E: From<RecordError>>(
    path: &Path,
    time_column: &str,
    columns: &[String],
    row: impl FnMut(f64, &[f64]) -> Result<(), E>,
) -> Result<RecordShape, E> {
    scan_csv_with(path, &ReadOptions::time(time_column), columns, row)
}

/// [`scan_csv`] with [`ReadOptions`].
pub fn scan_csv_with<E: From<RecordError>>(
    path: &Path,
    options: &ReadOptions,
    columns: &[String],
    row: impl FnMut(f64, &[f64]) -> Result<(), E>,
) -> Result<RecordShape, E> {
    let shown = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|error| RecordError::Io {
        path: shown.clone(),
        reason: error.to_string(),
    })?;
    scan(std::io::BufReader::new(file), &shown, options, columns, row)
}

/// The checked pass over a record, with the caller's error type for `row_sink`.
fn scan<E: From<RecordError>>(
    reader: impl std::io::Read,
    path: &str,
    options: &ReadOptions,
    columns: &[String],
    mut row_sink: impl FnMut(f64, &[f64]) -> Result<(), E>,
) -> Result<RecordShape, E> {
    let mut failure = None;
    let result = scan_rows(reader, path, options, columns, |time, values| {
        row_sink(time, values).map_err(|error| {
            failure = Some(error);
            // Stops the pass; the caller's error is returned instead.
            RecordError::Io {
                path: path.to_string(),
                reason: "stopped".into(),
            }
        })
    });
    match (result, failure) {
        (_, Some(error)) => Err(error),
        (Ok(shape), None) => Ok(shape),
        (Err(error), None) => Err(error.into()),
    }
}

/// The most bytes of a file's start read to find its layout.
const LAYOUT_BYTES: usize = 4 << 20;

/// The file's first lines (at most [`layout::LAYOUT_LINES`], within
/// [`LAYOUT_BYTES`]), where each starts in the bytes read, those bytes, and the reader of the
/// rest.
/// The column names of the file's likely header (for a message that lists them), or an
/// empty list when it has none.
pub fn column_names(path: &Path) -> Vec<String> {
    let shown = path.display().to_string();
    std::fs::File::open(path)
        .ok()
        .and_then(|file| first_lines(file, &shown).ok())
        .map(|(start, _)| layout::likely_names(&start.lines))
        .unwrap_or_default()
}

/// The metadata a meter writes before the header (`Instrument,Seat pad accelerometer`,
/// `Serial number,20931`, ...), as (key, value) pairs in their order: the lines before the
/// header found for `columns`, each split at its first delimiter.
pub fn preamble(path: &Path, columns: &[String]) -> Vec<(String, String)> {
    let shown = path.display().to_string();
    let Some((start, _)) = std::fs::File::open(path)
        .ok()
        .and_then(|file| first_lines(file, &shown).ok())
    else {
        return Vec::new();
    };
    let wanted: Vec<&str> = columns.iter().map(String::as_str).collect();
    let layout = layout::detect(&start.lines, &wanted);
    start.lines[..layout.preamble_lines.min(start.lines.len())]
        .iter()
        .filter_map(|line| {
            let (key, value) = line.split_once(char::from(layout.delimiter))?;
            let clean = |text: &str| text.trim().trim_matches('"').trim().to_string();
            let (key, value) = (clean(key), clean(value));
            (!key.is_empty() && !value.is_empty()).then_some((key, value))
        })
        .collect()
}

fn first_lines(
    reader: impl std::io::Read,
    path: &str,
) -> Result<(FileStart, impl std::io::Read), RecordError> {
    use std::io::{BufRead, Read};
    let mut reader = std::io::BufReader::new(reader);
    let mut start = Vec::new();
    let mut lines = Vec::new();
    let mut offsets = Vec::new();
    while lines.len() < layout::LAYOUT_LINES && start.len() < LAYOUT_BYTES {
        let mut line = Vec::new();
        let read = Read::take(&mut reader, (LAYOUT_BYTES - start.len()) as u64)
            .read_until(b'\n', &mut line)
            .map_err(|error| RecordError::Io {
                path: path.to_string(),
                reason: error.to_string(),
            })?;
        if read == 0 {
            break;
        }
        // The byte order mark spreadsheets write at the start of a UTF-8 file is not text.
        if start.is_empty() && line.starts_with(&[0xEF, 0xBB, 0xBF]) {
            line.drain(..3);
        }
        offsets.push(start.len());
        lines.push(
            layout::decode_line(&line)
                .trim_end_matches(['\r', '\n'])
                .to_string(),
        );
        start.extend_from_slice(&line);
    }
    Ok((
        FileStart {
            lines,
            offsets,
            bytes: start,
        },
        reader,
    ))
}

/// A file's first lines, where each starts, and the bytes they came from.
struct FileStart {
    lines: Vec<String>,
    offsets: Vec<usize>,
    bytes: Vec<u8>,
}

/// The number of decimals of a number as written (its resolution is 10^−decimals).
fn decimals(text: &str) -> i32 {
    let text = text.trim().trim_matches('"');
    let mantissa = text.split(['e', 'E']).next().unwrap_or("");
    // The digits after the last separator (of the seconds, in a clock time); none when
    // what follows it is not all digits (`14.09.2026 10:32:05`).
    mantissa
        .rsplit_once(['.', ','])
        .filter(|(_, fraction)| fraction.bytes().all(|byte| byte.is_ascii_digit()))
        .map_or(0, |(_, fraction)| fraction.len() as i32)
}

/// The checked pass over a record: layout, header, columns, then each row.
fn scan_rows(
    reader: impl std::io::Read,
    path: &str,
    options: &ReadOptions,
    columns: &[String],
    mut row_sink: impl FnMut(f64, &[f64]) -> Result<(), RecordError>,
) -> Result<RecordShape, RecordError> {
    if columns.is_empty() {
        return Err(RecordError::Columns(
            "give at least one acceleration column".into(),
        ));
    }
    if columns.len() > 3 {
        return Err(RecordError::Columns(format!(
            "at most three axes, not {}",
            columns.len()
        )));
    }
    if let Some(rate) = options.sample_rate_hz {
        if !(rate > 0.0 && rate.is_finite()) {
            return Err(RecordError::BadRate {
                path: path.to_string(),
                rate,
            });
        }
    }
    let (
        FileStart {
            lines,
            offsets,
            bytes: start,
        },
        rest,
    ) = first_lines(reader, path)?;
    if lines.iter().all(|line| line.trim().is_empty()) {
        return Err(RecordError::NoHeader {
            path: path.to_string(),
        });
    }
    let mut wanted: Vec<&str> = columns.iter().map(String::as_str).collect();
    // The default time column is the header's time column, whatever its language or case.
    let found_time_column = (options.time_column == DEFAULT_TIME_COLUMN
        && options.sample_rate_hz.is_none())
    .then(|| {
        layout::detect(&lines, &wanted)
            .names
            .into_iter()
            .find(|name| layout::is_time_name(name))
    })
    .flatten();
    let time_column = found_time_column
        .as_deref()
        .unwrap_or(options.time_column.as_str());
    if options.sample_rate_hz.is_none() {
        wanted.push(time_column);
    }
    let layout = layout::detect(&lines, &wanted);
    // The rows from the header on: the preamble's lines are not read as CSV.
    let header_offset = offsets.get(layout.preamble_lines).copied().unwrap_or(0);
    let mut from_header = std::io::Cursor::new(start);
    from_header.set_position(header_offset as u64);
    let reader = std::io::Read::chain(from_header, rest);
    let mut csv_reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .delimiter(layout.delimiter)
        .trim(csv::Trim::All)
        .flexible(true)
        .from_reader(reader);
    let io = |error: csv::Error| RecordError::Io {
        path: path.to_string(),
        reason: error.to_string(),
    };
    // The header is read as the CSV's; the units row under it is not data.
    let records = csv_reader.byte_records();
    let names = &layout.names;
    if names.is_empty() || names.iter().all(String::is_empty) {
        return Err(RecordError::NoHeader {
            path: path.to_string(),
        });
    }
    // A column is named exactly, or else in another case when that names one column alone.
    let index_of = |column: &str| {
        names.iter().position(|name| name == column).or_else(|| {
            let mut matching = names
                .iter()
                .enumerate()
                .filter(|(_, name)| name.eq_ignore_ascii_case(column));
            match (matching.next(), matching.next()) {
                (Some((index, _)), None) => Some(index),
                _ => None,
            }
        })
    };
    let missing = |column: &str| RecordError::MissingColumn {
        path: path.to_string(),
        column: column.to_string(),
        available: names.join(", "),
    };
    let time_index = match options.sample_rate_hz {
        Some(_) => None,
        None => Some(
            index_of(time_column).ok_or_else(|| RecordError::MissingTimeColumn {
                path: path.to_string(),
                column: time_column.to_string(),
                available: names.join(", "),
            })?,
        ),
    };
    let value_indices: Vec<usize> = columns
        .iter()
        .map(|column| index_of(column).ok_or_else(|| missing(column)))
        .collect::<Result<_, _>>()?;
    // Each column's unit, where it came from, and its factor to m/s² (seconds for the time).
    let units: Vec<super::ColumnUnit> = value_indices
        .iter()
        .map(|&index| {
            let origin = if layout.units_from_row[index] {
                super::UnitOrigin::UnitsRow
            } else {
                super::UnitOrigin::Header
            };
            match &layout.units[index] {
                Some(unit) => super::ColumnUnit {
                    unit: unit.clone(),
                    from: origin,
                },
                None => super::ColumnUnit::given_or_assumed(options.unit.as_deref()),
            }
        })
        .collect();
    let factors: Vec<f64> = value_indices
        .iter()
        .zip(columns)
        .map(|(&index, column)| {
            let file_unit = layout.units[index].as_deref();
            let unit = match (file_unit, options.unit.as_deref()) {
                (Some(file), Some(given))
                    if layout::acceleration_factor(file) != layout::acceleration_factor(given) =>
                {
                    return Err(RecordError::ConflictingUnit {
                        path: path.to_string(),
                        column: column.clone(),
                        file: file.to_string(),
                        given: given.to_string(),
                    })
                }
                (Some(unit), _) | (None, Some(unit)) => unit,
                (None, None) => "m/s2",
            };
            layout::acceleration_factor(unit).ok_or_else(|| RecordError::UnknownUnit {
                path: path.to_string(),
                column: column.clone(),
                unit: unit.to_string(),
                known: layout::KNOWN_ACCELERATION_UNITS,
            })
        })
        .collect::<Result<_, _>>()?;
    let time_factor = match time_index.and_then(|index| layout.units[index].as_deref()) {
        None => 1.0,
        Some(unit) => layout::time_factor(unit).ok_or_else(|| RecordError::UnknownUnit {
            path: path.to_string(),
            column: time_column.to_string(),
            unit: unit.to_string(),
            known: "s, ms, us, min",
        })?,
    };

    let mut samples = 0usize;
    let mut first_time = 0.0;
    let mut previous_time: Option<f64> = None;
    let mut row_values = vec![0.0; columns.len()];
    let mut skip_units_row = layout.units_row;
    let mut most_decimals = 0;
    for row in records {
        let row = row.map_err(io)?;
        if std::mem::take(&mut skip_units_row) {
            continue;
        }
        let line = row.position().map_or(0, |position| position.line());
        if row.len() != names.len() {
            return Err(RecordError::RaggedRow {
                path: path.to_string(),
                line,
                found: row.len(),
                expected: names.len(),
                hint: row.iter().find(|field| field.contains(&b'\n')).map_or(
                    String::new(),
                    |field| {
                        let field = layout::decode_line(field);
                        format!(
                            " (the field {} runs over {} lines: an unclosed quote?)",
                            quoted_excerpt(&field),
                            field.lines().count()
                        )
                    },
                ),
            });
        }
        let number = |index: usize, column: &str| -> Result<f64, RecordError> {
            let text = layout::decode_line(&row[index]);
            let text = text.as_ref();
            let is_time = Some(index) == time_index;
            let value = layout::parse_number(text, layout.decimal_comma)
                .or_else(|| is_time.then(|| layout::parse_clock_time(text)).flatten())
                .ok_or_else(|| RecordError::NotANumber {
                    path: path.to_string(),
                    line,
                    column: column.to_string(),
                    text: quoted_excerpt(text),
                })?;
            if !value.is_finite() {
                return Err(RecordError::NonFinite {
                    path: path.to_string(),
                    line,
                    column: column.to_string(),
                    value,
                });
            }
            if value.abs() > MAX_MAGNITUDE {
                return Err(RecordError::TooLarge {
                    path: path.to_string(),
                    line,
                    column: column.to_string(),
                    value,
                });
            }
            Ok(value)
        };
        let time = match (time_index, options.sample_rate_hz) {
            (Some(index), _) => number(index, time_column)? * time_factor,
            (None, Some(rate)) => samples as f64 / rate,
            (None, None) => 0.0,
        };
        if let (Some(previous), Some(index)) = (previous_time, time_index) {
            // Time stamps are rounded to their printed decimals (the most any stamp shows:
            // shortest-form printing drops trailing zeros): a step may be off the record's by
            // that much (two steps of 0.977 ms printed as 0.001 s and 0.000 s).
            most_decimals = most_decimals.max(decimals(&layout::decode_line(&row[index])));
            let resolution = 10f64.powi(-most_decimals) * time_factor;
            let step = time - previous;
            let expected = (previous - first_time) / (samples - 1).max(1) as f64;
            let tolerance = (0.01 * expected).max(1.01 * resolution);
            // Two stamps print the same only if the step is below their resolution (the
            // step estimated from stamps so far is within a resolution over their count).
            let smallest_step = expected - resolution / (samples - 1).max(1) as f64;
            if step < 0.0 || (step == 0.0 && (samples == 1 || smallest_step >= resolution)) {
                return Err(RecordError::TimeNotIncreasing {
                    path: path.to_string(),
                    line,
                    time,
                    previous,
                    duplicate: if step == 0.0 {
                        " (a duplicate time stamp)"
                    } else {
                        ""
                    },
                });
            }
            if samples > 1 && (step - expected).abs() > tolerance {
                return Err(RecordError::UnevenTime {
                    path: path.to_string(),
                    line,
                    step,
                    expected,
                });
            }
        }
        for (((value, &index), column), factor) in row_values
            .iter_mut()
            .zip(&value_indices)
            .zip(columns)
            .zip(&factors)
        {
            *value = number(index, column)? * factor;
        }
        if previous_time.is_none() {
            first_time = time;
            if let Some(index) = time_index {
                most_decimals = decimals(&layout::decode_line(&row[index]));
            }
        }
        previous_time = Some(time);
        samples += 1;
        row_sink(time, &row_values)?;
    }
    if samples < MINIMUM_SAMPLES {
        return Err(RecordError::TooShort {
            path: path.to_string(),
            samples,
            minimum: MINIMUM_SAMPLES,
        });
    }
    let last_time = previous_time.unwrap_or(first_time);
    Ok(RecordShape {
        samples,
        first_time,
        last_time,
        sample_rate_hz: (samples - 1) as f64 / (last_time - first_time),
        units,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn csv_text(rows: &[&str]) -> String {
        let mut text = String::from("\"t\",\"ax\",\"az\"\n");
        for row in rows {
            text.push_str(row);
            text.push('\n');
        }
        text
    }

    fn regular(count: usize) -> String {
        let rows: Vec<String> = (0..count)
            .map(|k| format!("{},{},{}", k as f64 * 0.002, k, -(k as f64)))
            .collect();
        csv_text(&rows.iter().map(String::as_str).collect::<Vec<_>>())
    }

    fn parse(text: &str, columns: &[&str]) -> Result<Record, RecordError> {
        let columns: Vec<String> = columns.iter().map(|column| column.to_string()).collect();
        parse_csv(text.as_bytes(), "test.csv", "t", &columns)
    }

    #[test]
    fn reads_quoted_headers_and_the_rate() {
        let record = parse(&regular(100), &["ax", "az"]).unwrap();
        assert_eq!(record.times.len(), 100);
        assert!((record.sample_rate_hz - 500.0).abs() < 1e-9);
        assert_eq!(record.values[1][3], -3.0);
    }

    #[test]
    fn errors_say_what_and_where() {
        let missing = parse(&regular(100), &["ay"]).unwrap_err().to_string();
        assert!(
            missing.contains("no column \"ay\"") && missing.contains("t, ax, az"),
            "{missing}"
        );

        let mut text = regular(20);
        text.push_str("0.04,nan,1\n");
        let error = parse(&text, &["ax"]).unwrap_err().to_string();
        assert!(
            error.contains("line 22") && error.contains("NaN"),
            "{error}"
        );

        let mut text = regular(20);
        text.push_str("0.038,1,1\n");
        let error = parse(&text, &["ax"]).unwrap_err().to_string();
        assert!(
            error.contains("duplicate time stamp") && error.contains("line 22"),
            "{error}"
        );

        let mut text = regular(20);
        text.push_str("0.05,1,1\n");
        let error = parse(&text, &["ax"]).unwrap_err().to_string();
        assert!(error.contains("fixed rate"), "{error}");

        let error = parse(&regular(5), &["ax"]).unwrap_err().to_string();
        assert!(error.contains("too few"), "{error}");

        let mut text = regular(20);
        text.push_str("0.04,abc,1\n");
        let error = parse(&text, &["ax"]).unwrap_err().to_string();
        assert!(error.contains("\"abc\" is not a number"), "{error}");

        let mut text = regular(20);
        text.push_str("0.04,1e308,1\n");
        let error = parse(&text, &["ax"]).unwrap_err().to_string();
        assert!(
            error.contains("line 22") && error.contains("1e308 is too large"),
            "{error}"
        );

        // An unclosed quote swallows the rest of the file into one field: the message
        // quotes its start, on one line.
        let mut text = regular(20);
        text.push_str("0.04,\"1,1\n");
        for k in 0..5000 {
            text.push_str(&format!("{},1,1\n", 0.042 + 0.002 * k as f64));
        }
        let error = parse(&text, &["ax"]).unwrap_err().to_string();
        assert!(error.contains("line 22"), "{error}");
        assert!(error.contains("unclosed quote"), "{error}");
        assert!(error.len() < 300 && !error.contains('\n'), "{error}");

        let mut text = regular(20);
        text.push_str("0.04,1\n");
        assert!(matches!(
            parse(&text, &["ax"]).unwrap_err(),
            RecordError::RaggedRow { .. }
        ));
    }
}
