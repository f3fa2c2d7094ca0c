//! A live stream's lines or binary frames as frames of samples: one value per axis in m/s²
//! and, where the stream has a time column, the sample's time.
//!
//! A text stream is what a logger or `harness simulate --stream` writes: comma, semicolon or
//! tab delimited lines (a decimal comma with the latter two), a header first. Its columns
//! and their units are found as `assess` finds them in a file: a unit in the header
//! (`X [g]`, `az (m/s^2)`) or `--unit`, else m/s² assumed, said as such. A header repeated
//! later (a sender that starts every datagram with it, or one that restarted) is passed
//! over. A stream without a header names its columns by position (1, 2, 3).

use serde::{Deserialize, Serialize};

use crate::record::layout::{
    acceleration_factor, is_time_name, names_column, parse_clock_time, split_unit, time_factor,
};
use crate::record::{ColumnUnit, UnitOrigin};

/// One frame: the sample of every axis at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// s, from the stream's time column; `None` without one.
    pub time: Option<f64>,
    /// One per axis, m/s², in the order of the columns asked for. A field that does not read
    /// as a number is NaN (flagged as implausible, never weighted).
    pub values: Vec<f64>,
}

/// Which columns to take, as the command line gives them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ColumnChoice {
    /// Names (a header's, in any case, with or without its unit) or 1-based positions; empty:
    /// every column but the time column, if there are one to three.
    pub columns: Vec<String>,
    /// The time column's name or position; `None`: the column called time, t, Zeit, … if
    /// there is one.
    pub time_column: Option<String>,
    /// The unit of columns whose header gives none.
    pub unit: Option<String>,
}

/// The layout of a text stream: found from its header (or its first line when it has none),
/// kept in the monitor's state so that a resumed stream that starts without its header is
/// read the same way.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StreamLayout {
    /// The header line as received (empty for a stream without one).
    pub header: String,
    /// Every line before the first samples (a preamble, the header, a units row): passed
    /// over when they come again (a logger that restarted).
    #[serde(default)]
    pub opening: Vec<String>,
    pub delimiter: char,
    /// The time column's position (0-based) and its factor to seconds.
    pub time: Option<(usize, f64)>,
    /// Per axis: the column's position (0-based), its name and its factor to m/s².
    pub columns: Vec<(usize, String, f64)>,
    pub units: Vec<ColumnUnit>,
}

/// Why a stream's lines cannot be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FrameError {
    #[error("the stream has no column {wanted}: its header has {available}")]
    MissingColumn { wanted: String, available: String },
    #[error(
        "the stream has {0} columns besides the time column: name the acceleration columns \
         (one to three) with --columns"
    )]
    TooManyColumns(usize),
    #[error("the stream has no header, so its columns are named by position: \"{0}\" is not one (1, 2, 3, ...)")]
    NotAPosition(String),
    #[error("the unit \"{unit}\" of column {column} is not an acceleration unit known here (m/s2, g, mg, ...)")]
    UnknownUnit { column: String, unit: String },
    #[error("the unit of the time column, \"{0}\", is not a time unit known here (s, ms, min)")]
    UnknownTimeUnit(String),
    #[error("the stream's first line is empty")]
    Empty,
    #[error("column {column}: the stream says \"{file}\", --unit says \"{given}\"")]
    ConflictingUnit {
        column: String,
        file: String,
        given: String,
    },
}

/// What one line of a text stream was.
#[derive(Debug, Clone, PartialEq)]
pub enum Line {
    /// A header: the first one set the layout; a repeat of it is passed over.
    Header,
    /// A header other than the stream's (a sender restarted with other columns): passed
    /// over, and said.
    ForeignHeader(String),
    /// An empty line.
    Blank,
    Frame(Frame),
}

/// Whether a field reads as a number (a decimal comma allowed where the delimiter is not a
/// comma).
fn number(field: &str, delimiter: char) -> Option<f64> {
    let field = field.trim().trim_matches('"').trim();
    if delimiter != ',' && field.contains(',') {
        field.replace(',', ".").parse().ok()
    } else {
        field.parse().ok()
    }
}

fn delimiter_of(line: &str) -> char {
    [';', '\t']
        .into_iter()
        .find(|&delimiter| line.contains(delimiter))
        .unwrap_or(',')
}

/// A line's fields, trimmed and unquoted.
fn fields_of(line: &str, delimiter: char) -> Vec<String> {
    line.split(delimiter)
        .map(|field| field.trim().trim_matches('"').trim().to_string())
        .collect()
}

/// A field as a time stamp: a number, or a clock time (`10:32:05.125`, after a date or not).
fn time_stamp(field: &str, delimiter: char) -> Option<f64> {
    number(field, delimiter).or_else(|| parse_clock_time(field))
}

/// Whether a line is a line of samples: every field that is not empty reads as a number or a
/// clock time (a meter's preamble line `Serial number,20931` is not one).
pub fn is_samples(line: &str) -> bool {
    let line = line.trim_end_matches(['\r', '\n']);
    let delimiter = delimiter_of(line);
    let mut any = false;
    for field in line.split(delimiter) {
        let field = field.trim().trim_matches('"').trim();
        if field.is_empty() {
            continue;
        }
        if time_stamp(field, delimiter).is_none() {
            return false;
        }
        any = true;
    }
    any
}

/// Whether a line is a units row: every field that is not empty is a unit of acceleration or
/// of time (`s;m/s^2;m/s^2`, `[s],[g]`).
fn is_units_row(line: &str) -> bool {
    let fields = fields_of(line, delimiter_of(line));
    fields.iter().any(|field| !field.is_empty())
        && fields.iter().all(|field| {
            let unit = bare_unit(field);
            unit.is_empty() || acceleration_factor(unit).is_some() || time_factor(unit).is_some()
        })
}

/// A units row's field without its brackets.
fn bare_unit(field: &str) -> &str {
    field.trim_matches(|c| c == '[' || c == ']' || c == '(' || c == ')')
}

impl StreamLayout {
    /// The layout of a stream whose first non-empty line is `line` (a header, or samples).
    ///
    /// # Errors
    /// As [`StreamLayout::from_opening`].
    pub fn from_first_line(line: &str, choice: &ColumnChoice) -> Result<StreamLayout, FrameError> {
        if is_samples(line) {
            StreamLayout::from_opening(&[], Some(line), choice)
        } else {
            StreamLayout::from_opening(&[line.to_string()], None, choice)
        }
    }

    /// The layout a stream's opening gives for `choice`, found as `assess` finds a file's:
    /// `opening` is every line before the first line of samples (a meter's metadata preamble,
    /// the header, a units row under it), `samples` that line if it has come. The header is
    /// the first opening line that names every column asked for by name, else the last
    /// opening line (the one before it when the last is a units row); without an opening the
    /// columns are named by position.
    ///
    /// # Errors
    /// [`FrameError`] for a column the stream lacks, too many columns to guess, a unit not
    /// known or one that `--unit` contradicts.
    pub fn from_opening(
        opening: &[String],
        samples: Option<&str>,
        choice: &ColumnChoice,
    ) -> Result<StreamLayout, FrameError> {
        let opening: Vec<&str> = opening
            .iter()
            .map(|line| line.trim_end_matches(['\r', '\n']))
            .filter(|line| !line.trim().is_empty())
            .collect();
        if opening.is_empty() {
            let line = samples
                .ok_or(FrameError::Empty)?
                .trim_end_matches(['\r', '\n']);
            let delimiter = delimiter_of(line);
            return StreamLayout::by_position(&fields_of(line, delimiter), delimiter, choice);
        }
        let named: Vec<&str> = choice
            .columns
            .iter()
            .chain(&choice.time_column)
            .map(String::as_str)
            .filter(|wanted| wanted.trim().parse::<usize>().is_err())
            .collect();
        let last_header = {
            let last = opening.len() - 1;
            if last > 0 && is_units_row(opening[last]) {
                last - 1
            } else {
                last
            }
        };
        let header_index = if named.is_empty() {
            last_header
        } else {
            opening
                .iter()
                .position(|line| {
                    let fields = fields_of(line, delimiter_of(line));
                    named
                        .iter()
                        .all(|wanted| fields.iter().any(|field| names_column(field, wanted)))
                })
                .unwrap_or(last_header)
        };
        let header = opening[header_index];
        let delimiter = if [',', ';', '\t'].iter().any(|&d| header.contains(d)) {
            delimiter_of(header)
        } else {
            samples.map_or(',', delimiter_of)
        };
        let fields = fields_of(header, delimiter);
        let units_row: Vec<String> = opening
            .get(header_index + 1)
            .filter(|line| is_units_row(line))
            .map(|line| fields_of(line, delimiter))
            .unwrap_or_default();
        // A unit the file gives: in the header, else in the units row.
        let file_unit = |index: usize| -> Option<(String, UnitOrigin)> {
            if let Some(unit) = split_unit(&fields[index]).1 {
                return Some((unit, UnitOrigin::Header));
            }
            let unit = bare_unit(units_row.get(index)?);
            (!unit.is_empty()).then(|| (unit.to_string(), UnitOrigin::UnitsRow))
        };
        let find = |wanted: &str| -> Result<usize, FrameError> {
            if let Some(index) = fields.iter().position(|field| names_column(field, wanted)) {
                return Ok(index);
            }
            match wanted.parse::<usize>() {
                Ok(position) if (1..=fields.len()).contains(&position) => Ok(position - 1),
                _ => Err(FrameError::MissingColumn {
                    wanted: wanted.to_string(),
                    available: fields.join(", "),
                }),
            }
        };
        let time_index = match &choice.time_column {
            Some(name) => Some(find(name)?),
            None => fields.iter().position(|field| is_time_name(field)),
        };
        let time = match time_index {
            None => None,
            Some(index) => {
                let factor = match file_unit(index) {
                    None => 1.0,
                    Some((unit, _)) => {
                        time_factor(&unit).ok_or(FrameError::UnknownTimeUnit(unit))?
                    }
                };
                Some((index, factor))
            }
        };
        let indices: Vec<usize> = if choice.columns.is_empty() {
            let rest: Vec<usize> = (0..fields.len())
                .filter(|&index| Some(index) != time_index && !fields[index].is_empty())
                .collect();
            if rest.len() > 3 {
                return Err(FrameError::TooManyColumns(rest.len()));
            }
            rest
        } else {
            choice
                .columns
                .iter()
                .map(|wanted| find(wanted))
                .collect::<Result<_, _>>()?
        };
        let mut columns = Vec::with_capacity(indices.len());
        let mut units = Vec::with_capacity(indices.len());
        for index in indices {
            let name = split_unit(&fields[index]).0;
            let unit = match (file_unit(index), choice.unit.as_deref()) {
                (Some((file, _)), Some(given))
                    if acceleration_factor(&file) != acceleration_factor(given) =>
                {
                    return Err(FrameError::ConflictingUnit {
                        column: name,
                        file,
                        given: given.to_string(),
                    });
                }
                (Some((unit, from)), _) => ColumnUnit { unit, from },
                (None, given) => ColumnUnit::given_or_assumed(given),
            };
            let factor =
                acceleration_factor(&unit.unit).ok_or_else(|| FrameError::UnknownUnit {
                    column: name.clone(),
                    unit: unit.unit.clone(),
                })?;
            columns.push((index, name, factor));
            units.push(unit);
        }
        Ok(StreamLayout {
            header: header.to_string(),
            opening: opening.iter().map(|line| line.to_string()).collect(),
            delimiter,
            time,
            columns,
            units,
        })
    }

    /// The layout of a stream without a header, whose columns are named by position.
    fn by_position(
        fields: &[String],
        delimiter: char,
        choice: &ColumnChoice,
    ) -> Result<StreamLayout, FrameError> {
        let position = |wanted: &str| -> Result<usize, FrameError> {
            match wanted.trim().parse::<usize>() {
                Ok(position) if (1..=fields.len()).contains(&position) => Ok(position - 1),
                _ => Err(FrameError::NotAPosition(wanted.to_string())),
            }
        };
        let time_index = choice.time_column.as_deref().map(position).transpose()?;
        let indices: Vec<usize> = if choice.columns.is_empty() {
            let rest: Vec<usize> = (0..fields.len())
                .filter(|&i| Some(i) != time_index)
                .collect();
            if rest.len() > 3 {
                return Err(FrameError::TooManyColumns(rest.len()));
            }
            rest
        } else {
            choice
                .columns
                .iter()
                .map(|wanted| position(wanted))
                .collect::<Result<_, _>>()?
        };
        let unit = ColumnUnit::given_or_assumed(choice.unit.as_deref());
        let factor = acceleration_factor(&unit.unit).ok_or_else(|| FrameError::UnknownUnit {
            column: "given by --unit".to_string(),
            unit: unit.unit.clone(),
        })?;
        Ok(StreamLayout {
            header: String::new(),
            opening: Vec::new(),
            delimiter,
            time: time_index.map(|index| (index, 1.0)),
            units: vec![unit; indices.len()],
            columns: indices
                .into_iter()
                .map(|index| (index, (index + 1).to_string(), factor))
                .collect(),
        })
    }

    /// The number of axes.
    pub fn axes(&self) -> usize {
        self.columns.len()
    }

    /// Reads one line of the stream (the layout's first line included), each field parsed
    /// once.
    pub fn read(&self, line: &str) -> Line {
        let line = line.trim_end_matches(['\r', '\n']);
        if line.trim().is_empty() {
            return Line::Blank;
        }
        let mut frame = Frame {
            time: None,
            values: vec![f64::NAN; self.columns.len()],
        };
        // A line with no number in it is a header; one with a number is a frame, a field of
        // it that is not a number being NaN (flagged, never weighted).
        let mut numbers = false;
        for (index, field) in line.split(self.delimiter).enumerate() {
            if let Some((time_index, factor)) = self.time {
                if index == time_index {
                    let stamp = time_stamp(field, self.delimiter);
                    numbers |= stamp.is_some();
                    frame.time = stamp.map(|stamp| stamp * factor);
                    continue;
                }
            }
            let value = number(field, self.delimiter);
            numbers |= value.is_some();
            for (slot, (column, _, factor)) in self.columns.iter().enumerate() {
                if let (true, Some(value)) = (*column == index, value) {
                    frame.values[slot] = value * factor;
                }
            }
        }
        let whole = numbers && frame.values.iter().all(|value| !value.is_nan());
        if !whole && (line == self.header || self.opening.iter().any(|known| known == line)) {
            return Line::Header;
        }
        if !numbers {
            return Line::ForeignHeader(line.to_string());
        }
        Line::Frame(frame)
    }
}

/// Frames of raw little-endian 32-bit floats, one per axis, in `unit`.
#[derive(Debug, Clone, PartialEq)]
pub struct BinaryFrames {
    axes: usize,
    factor: f64,
}

impl BinaryFrames {
    /// Frames of `axes` values in `unit` (m/s² when `None`).
    ///
    /// # Errors
    /// [`FrameError::UnknownUnit`] for a unit not known.
    pub fn new(axes: usize, unit: Option<&str>) -> Result<BinaryFrames, FrameError> {
        let unit = unit.unwrap_or("m/s2");
        let factor = acceleration_factor(unit).ok_or_else(|| FrameError::UnknownUnit {
            column: "given by --unit".to_string(),
            unit: unit.to_string(),
        })?;
        Ok(BinaryFrames { axes, factor })
    }

    /// The bytes of one frame.
    pub fn frame_bytes(&self) -> usize {
        4 * self.axes
    }

    /// The frame in `bytes` (exactly [`BinaryFrames::frame_bytes`] long).
    pub fn read(&self, bytes: &[u8]) -> Frame {
        Frame {
            time: None,
            values: bytes
                .chunks_exact(4)
                .map(|value| {
                    f64::from(f32::from_le_bytes([value[0], value[1], value[2], value[3]]))
                        * self.factor
                })
                .collect(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn choice(columns: &[&str]) -> ColumnChoice {
        ColumnChoice {
            columns: columns.iter().map(|c| c.to_string()).collect(),
            time_column: None,
            unit: None,
        }
    }

    #[test]
    fn a_header_gives_the_columns_their_units_and_the_time() {
        let layout = StreamLayout::from_first_line(
            "\"time\",\"X [g]\",\"Y [g]\",\"Z [m/s2]\"\r\n",
            &choice(&[]),
        )
        .unwrap();
        assert_eq!(layout.time, Some((0, 1.0)));
        assert_eq!(layout.axes(), 3);
        assert_eq!(layout.units[0].from, UnitOrigin::Header);
        let Line::Frame(frame) = layout.read("0.5,0.1,-0.2,1.5") else {
            panic!("not a frame")
        };
        assert_eq!(frame.time, Some(0.5));
        assert_eq!(frame.values, vec![0.1 * 9.806_65, -0.2 * 9.806_65, 1.5]);
        assert_eq!(
            layout.read("\"time\",\"X [g]\",\"Y [g]\",\"Z [m/s2]\""),
            Line::Header
        );
        assert!(matches!(layout.read("time,a,b"), Line::ForeignHeader(_)));
        assert_eq!(layout.read(""), Line::Blank);
    }

    #[test]
    fn semicolons_and_decimal_commas_are_read_and_columns_are_chosen_by_name() {
        let mut chosen = choice(&["az"]);
        chosen.unit = Some("g".into());
        let layout = StreamLayout::from_first_line("Zeit [ms];ax;az", &chosen).unwrap();
        assert_eq!(layout.time, Some((0, 1e-3)));
        let Line::Frame(frame) = layout.read("1500;0,1;-0,25") else {
            panic!("not a frame")
        };
        assert_eq!(frame.time, Some(1.5));
        assert_eq!(frame.values, vec![-0.25 * 9.806_65]);
        assert_eq!(layout.units[0].from, UnitOrigin::Flag);
    }

    #[test]
    fn a_stream_without_a_header_is_read_by_position() {
        let mut chosen = choice(&["2", "3"]);
        chosen.time_column = Some("1".into());
        let layout = StreamLayout::from_first_line("0.001,0.5,0.25", &chosen).unwrap();
        assert_eq!(layout.axes(), 2);
        let Line::Frame(frame) = layout.read("0.002,1,x") else {
            panic!("not a frame")
        };
        assert_eq!(frame.time, Some(0.002));
        assert_eq!(frame.values[0], 1.0);
        assert!(
            frame.values[1].is_nan(),
            "a field that is not a number is NaN"
        );
        assert_eq!(layout.units[1].from, UnitOrigin::Assumed);
        assert!(matches!(
            StreamLayout::from_first_line("1,2", &choice(&["x"])),
            Err(FrameError::NotAPosition(_))
        ));
    }

    #[test]
    fn a_missing_column_and_an_unknown_unit_are_refused_by_name() {
        let missing = StreamLayout::from_first_line("time,ax,ay", &choice(&["az"])).unwrap_err();
        assert_eq!(
            missing.to_string(),
            "the stream has no column az: its header has time, ax, ay"
        );
        let unit = StreamLayout::from_first_line("time,az [furlong/s2]", &choice(&[])).unwrap_err();
        assert!(matches!(unit, FrameError::UnknownUnit { .. }));
        let many = StreamLayout::from_first_line("a,b,c,d", &choice(&[])).unwrap_err();
        assert_eq!(many, FrameError::TooManyColumns(4));
    }

    fn opening(text: &str) -> Vec<String> {
        text.lines().map(String::from).collect()
    }

    #[test]
    fn a_meter_preamble_and_a_units_row_are_read_as_assess_reads_them() {
        let lines = opening(
            "Instrument,Seat pad\nSerial number,20931\nDate,2026-09-14 10:32:05\n\nTime,X,Y,Z\ns,g,g,m/s^2",
        );
        assert!(!is_samples("Serial number,20931"));
        assert!(is_samples("0.001,-0.5,0.25,1e-3"));
        assert!(is_samples("10:32:05.125;0,5"));
        let layout =
            StreamLayout::from_opening(&lines, Some("0.000,0.1,0.2,0.3"), &choice(&["X", "Z"]))
                .unwrap();
        assert_eq!(layout.header, "Time,X,Y,Z");
        assert_eq!(layout.time, Some((0, 1.0)));
        assert_eq!(layout.units[0].unit, "g");
        assert_eq!(layout.units[0].from, UnitOrigin::UnitsRow);
        assert_eq!(layout.units[1].unit, "m/s^2");
        let Line::Frame(frame) = layout.read("0.001,0.1,0.2,0.3") else {
            panic!("not a frame")
        };
        assert_eq!(frame.values, vec![0.1 * 9.806_65, 0.3]);
        // The opening again (a logger that restarted) is passed over, the preamble's
        // numbers never read as samples.
        assert_eq!(layout.read("Serial number,20931"), Line::Header);
        assert_eq!(layout.read("s,g,g,m/s^2"), Line::Header);
        // Without columns named the header is the line before the units row.
        let unnamed = StreamLayout::from_opening(&lines, Some("0,1,2,3"), &choice(&[])).unwrap();
        assert_eq!(unnamed.axes(), 3);
        assert_eq!(unnamed.units[2].from, UnitOrigin::UnitsRow);
        // A unit the stream gives and --unit contradicts is refused.
        let mut in_mg = choice(&["X"]);
        in_mg.unit = Some("mg".into());
        assert_eq!(
            StreamLayout::from_opening(&lines, None, &in_mg).unwrap_err(),
            FrameError::ConflictingUnit {
                column: "X".into(),
                file: "g".into(),
                given: "mg".into()
            }
        );
    }

    #[test]
    fn clock_time_stamps_are_read_as_seconds() {
        let layout = StreamLayout::from_first_line("Uhrzeit;az [g]", &choice(&[])).unwrap();
        let Line::Frame(frame) = layout.read("10:32:05,125;0,5") else {
            panic!("not a frame")
        };
        assert_eq!(frame.time, Some(10.0 * 3600.0 + 32.0 * 60.0 + 5.125));
        assert_eq!(frame.values, vec![0.5 * 9.806_65]);
    }

    #[test]
    fn binary_frames_are_little_endian_floats() {
        let frames = BinaryFrames::new(2, Some("g")).unwrap();
        let mut bytes = 0.5f32.to_le_bytes().to_vec();
        bytes.extend((-1.0f32).to_le_bytes());
        assert_eq!(frames.frame_bytes(), 8);
        assert_eq!(frames.read(&bytes).values, vec![0.5 * 9.806_65, -9.806_65]);
    }
}
