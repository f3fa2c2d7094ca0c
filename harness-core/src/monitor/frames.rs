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
    acceleration_factor, is_time_name, names_column, split_unit, time_factor,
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

/// Whether a line is a header: no field of it is a number.
fn is_header(line: &str, delimiter: char) -> bool {
    !line
        .split(delimiter)
        .any(|field| number(field, delimiter).is_some())
}

impl StreamLayout {
    /// The layout a stream's first non-empty line gives for `choice`.
    ///
    /// # Errors
    /// [`FrameError`] for a column the stream lacks, too many columns to guess, or a unit not
    /// known.
    pub fn from_first_line(line: &str, choice: &ColumnChoice) -> Result<StreamLayout, FrameError> {
        let line = line.trim_end_matches(['\r', '\n']);
        if line.trim().is_empty() {
            return Err(FrameError::Empty);
        }
        let delimiter = delimiter_of(line);
        let fields: Vec<String> = line
            .split(delimiter)
            .map(|field| field.trim().trim_matches('"').trim().to_string())
            .collect();
        if !is_header(line, delimiter) {
            return StreamLayout::by_position(&fields, delimiter, choice);
        }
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
                let factor = match split_unit(&fields[index]).1 {
                    None => 1.0,
                    Some(unit) => time_factor(&unit).ok_or(FrameError::UnknownTimeUnit(unit))?,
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
            let (name, header_unit) = split_unit(&fields[index]);
            let unit = match header_unit {
                Some(unit) => ColumnUnit {
                    unit,
                    from: UnitOrigin::Header,
                },
                None => ColumnUnit::given_or_assumed(choice.unit.as_deref()),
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
            header: line.to_string(),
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
            let value = number(field, self.delimiter);
            numbers |= value.is_some();
            if let (Some((time_index, factor)), Some(value)) = (self.time, value) {
                if index == time_index {
                    frame.time = Some(value * factor);
                }
            }
            for (slot, (column, _, factor)) in self.columns.iter().enumerate() {
                if let (true, Some(value)) = (*column == index, value) {
                    frame.values[slot] = value * factor;
                }
            }
        }
        if !numbers {
            return if line == self.header {
                Line::Header
            } else {
                Line::ForeignHeader(line.to_string())
            };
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

    #[test]
    fn binary_frames_are_little_endian_floats() {
        let frames = BinaryFrames::new(2, Some("g")).unwrap();
        let mut bytes = 0.5f32.to_le_bytes().to_vec();
        bytes.extend((-1.0f32).to_le_bytes());
        assert_eq!(frames.frame_bytes(), 8);
        assert_eq!(frames.read(&bytes).values, vec![0.5 * 9.806_65, -9.806_65]);
    }
}
