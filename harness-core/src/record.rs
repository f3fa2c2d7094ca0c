//! Acceleration records from CSV files (measured, or exported by fmpy or this harness):
//! a time column and one to three acceleration columns, sampled at a fixed rate.

use std::path::Path;

/// The largest magnitude a record may hold: the VDV sums fourth powers, which overflow
/// beyond about 1e77; no acceleration, time or meter reading comes near this.
pub const MAX_MAGNITUDE: f64 = 1e60;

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
    #[error("{path}: the file has no header line")]
    NoHeader { path: String },
    #[error("{path}: no column \"{column}\" (the header has: {available})")]
    MissingColumn {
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
    let shown = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|error| RecordError::Io {
        path: shown.clone(),
        reason: error.to_string(),
    })?;
    parse_csv(file, &shown, time_column, columns)
}

/// [`read_csv`] on any reader; `path` is only used in messages.
pub fn parse_csv(
    reader: impl std::io::Read,
    path: &str,
    time_column: &str,
    columns: &[String],
) -> Result<Record, RecordError> {
    let mut times = Vec::new();
    let mut values = vec![Vec::new(); columns.len()];
    let shape = scan(reader, path, time_column, columns, |time, row| {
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
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordShape {
    pub samples: usize,
    pub first_time: f64,
    pub last_time: f64,
    /// `(samples − 1) / (last − first)`: the rate from the whole span, so rounding in the
    /// time stamps averages out.
    pub sample_rate_hz: f64,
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
    let shown = path.display().to_string();
    let file = std::fs::File::open(path).map_err(|error| RecordError::Io {
        path: shown.clone(),
        reason: error.to_string(),
    })?;
    scan(
        std::io::BufReader::new(file),
        &shown,
        time_column,
        columns,
        row,
    )
}

/// The checked pass over a record, with the caller's error type for `row_sink`.
fn scan<E: From<RecordError>>(
    reader: impl std::io::Read,
    path: &str,
    time_column: &str,
    columns: &[String],
    mut row_sink: impl FnMut(f64, &[f64]) -> Result<(), E>,
) -> Result<RecordShape, E> {
    let mut failure = None;
    let result = scan_rows(reader, path, time_column, columns, |time, values| {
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

/// The checked pass over a record: header, columns, then each row.
fn scan_rows(
    reader: impl std::io::Read,
    path: &str,
    time_column: &str,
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
    let mut csv_reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .trim(csv::Trim::All)
        .flexible(true)
        .from_reader(reader);
    let io = |error: csv::Error| RecordError::Io {
        path: path.to_string(),
        reason: error.to_string(),
    };
    let headers = csv_reader.headers().map_err(io)?.clone();
    if headers.is_empty() {
        return Err(RecordError::NoHeader {
            path: path.to_string(),
        });
    }
    let names: Vec<String> = headers
        .iter()
        .map(|name| name.trim_matches('"').to_string())
        .collect();
    let index_of = |column: &str| {
        names
            .iter()
            .position(|name| name == column)
            .ok_or_else(|| RecordError::MissingColumn {
                path: path.to_string(),
                column: column.to_string(),
                available: names.join(", "),
            })
    };
    let time_index = index_of(time_column)?;
    let value_indices: Vec<usize> = columns
        .iter()
        .map(|column| index_of(column))
        .collect::<Result<_, _>>()?;

    let mut samples = 0usize;
    let mut first_time = 0.0;
    let mut previous_time: Option<f64> = None;
    let mut row_values = vec![0.0; columns.len()];
    let mut expected_step: Option<f64> = None;
    for row in csv_reader.records() {
        let row = row.map_err(io)?;
        let line = row.position().map_or(0, |position| position.line());
        if row.len() != names.len() {
            return Err(RecordError::RaggedRow {
                path: path.to_string(),
                line,
                found: row.len(),
                expected: names.len(),
                hint: row.iter().find(|field| field.contains('\n')).map_or(
                    String::new(),
                    |field| {
                        format!(
                            " (the field {} runs over {} lines: an unclosed quote?)",
                            quoted_excerpt(field),
                            field.lines().count()
                        )
                    },
                ),
            });
        }
        let number = |index: usize, column: &str| -> Result<f64, RecordError> {
            let text = &row[index];
            let value: f64 = text.parse().map_err(|_| RecordError::NotANumber {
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
        let time = number(time_index, time_column)?;
        if let Some(previous) = previous_time {
            let step = time - previous;
            if step <= 0.0 {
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
            match expected_step {
                None => expected_step = Some(step),
                Some(expected) if (step - expected).abs() > 0.01 * expected => {
                    return Err(RecordError::UnevenTime {
                        path: path.to_string(),
                        line,
                        step,
                        expected,
                    })
                }
                Some(_) => {}
            }
        }
        for ((value, &index), column) in row_values.iter_mut().zip(&value_indices).zip(columns) {
            *value = number(index, column)?;
        }
        if previous_time.is_none() {
            first_time = time;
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
