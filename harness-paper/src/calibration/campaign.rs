//! A field campaign as its file describes it (`CAMPAIGN.toml`): the runs, each with its seat
//! record, its floor record and optionally a second frame point's (the digging unit), the
//! speed and optionally the road class; how the records are read (as `assess` reads them:
//! columns, units, a time column or a rate, a WAV file's calibration); the sensor's range;
//! and the FMU parameters every run shares (the model, what is known of the machine).
//!
//! ```toml
//! [records]                     # for every record, unless a run says otherwise
//! columns = ["ax", "ay", "az"]  # x, y, z in this order
//! unit = "m/s2"                 # for columns whose file gives none
//! range = 40.0                  # the sensor's range, m/s2: samples at it are clipped
//! noise = 0.003                 # the sensor's noise, m/s2 r.m.s. (its data sheet's resolution)
//!
//! [settings]                    # FMU parameters of every run
//! model = "full_vehicle"
//!
//! [[run]]
//! name = "field C, 4 km/h"
//! seat = "seat_c_4.csv"
//! floor = "floor_c_4.csv"
//! speed_kmh = 4.0
//! road_class = "C"              # optional
//! ```

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use harness_core::iso2631::Axis;
use harness_core::record::source::RecordSource;
use harness_core::record::wav::WavOptions;
use harness_core::record::ReadOptions;
use serde::Deserialize;

use crate::measurement_points::Point;

/// The file as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CampaignFile {
    #[serde(default)]
    records: RecordSettings,
    #[serde(default)]
    settings: BTreeMap<String, toml::Value>,
    #[serde(default)]
    run: Vec<RunEntry>,
}

/// How records are read; every field optional.
#[derive(Debug, Default, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct RecordSettings {
    time_column: Option<String>,
    rate: Option<f64>,
    unit: Option<String>,
    columns: Option<Vec<String>>,
    floor_columns: Option<Vec<String>>,
    digging_unit_columns: Option<Vec<String>>,
    axes: Option<Vec<String>>,
    calibration: Option<Vec<f64>>,
    range: Option<f64>,
    noise: Option<f64>,
}

impl RecordSettings {
    /// `self`, with what `over` gives in its place.
    fn overridden_by(&self, over: &RecordSettings) -> RecordSettings {
        RecordSettings {
            time_column: over.time_column.clone().or(self.time_column.clone()),
            rate: over.rate.or(self.rate),
            unit: over.unit.clone().or(self.unit.clone()),
            columns: over.columns.clone().or(self.columns.clone()),
            floor_columns: over.floor_columns.clone().or(self.floor_columns.clone()),
            digging_unit_columns: over
                .digging_unit_columns
                .clone()
                .or(self.digging_unit_columns.clone()),
            axes: over.axes.clone().or(self.axes.clone()),
            calibration: over.calibration.clone().or(self.calibration.clone()),
            range: over.range.or(self.range),
            noise: over.noise.or(self.noise),
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RunEntry {
    name: String,
    seat: PathBuf,
    floor: Option<PathBuf>,
    digging_unit: Option<PathBuf>,
    speed: Option<f64>,
    speed_kmh: Option<f64>,
    road_class: Option<String>,
    #[serde(flatten)]
    records: RecordSettings,
}

/// A campaign, its paths resolved against the file's folder.
#[derive(Debug, Clone)]
pub struct Campaign {
    pub path: PathBuf,
    /// FMU parameters every run shares, as `--set` writes them.
    pub settings: Vec<(String, String)>,
    pub runs: Vec<RunSpec>,
}

/// One run of the campaign.
#[derive(Debug, Clone)]
pub struct RunSpec {
    pub name: String,
    /// m/s.
    pub speed: f64,
    /// The ISO 8608 class the run's field was judged to be, 1 (A) to 8 (H).
    pub road_class: Option<u8>,
    pub records: Vec<RecordSpec>,
}

impl RunSpec {
    pub fn record(&self, point: Point) -> Option<&RecordSpec> {
        self.records.iter().find(|record| record.point == point)
    }
}

/// One record of a run: where it is read from, its columns and their axes.
#[derive(Debug, Clone)]
pub struct RecordSpec {
    pub point: Point,
    pub source: RecordSource,
    pub columns: Vec<String>,
    pub axes: Vec<Axis>,
    /// The sensor's range, m/s²: samples at it are taken as clipped.
    pub range: Option<f64>,
    /// The sensor's broadband noise, m/s² r.m.s. over the record's bandwidth (its data
    /// sheet's resolution): its power is taken out of the spectra.
    pub noise: Option<f64>,
}

#[derive(Debug, thiserror::Error)]
pub enum CampaignError {
    #[error("{path}: {reason}")]
    Read { path: String, reason: String },
    #[error("{path}: {reason}")]
    Invalid { path: String, reason: String },
}

/// Reads the campaign file at `path`.
pub fn read_campaign(path: &Path) -> Result<Campaign, CampaignError> {
    let shown = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|error| CampaignError::Read {
        path: shown.clone(),
        reason: error.to_string(),
    })?;
    parse_campaign(&text, path)
}

/// The campaign of `text`, read from `path` (paths in it are relative to its folder).
pub fn parse_campaign(text: &str, path: &Path) -> Result<Campaign, CampaignError> {
    let shown = path.display().to_string();
    let invalid = |reason: String| CampaignError::Invalid {
        path: shown.clone(),
        reason,
    };
    let file: CampaignFile = toml::from_str(text).map_err(|error| CampaignError::Read {
        path: shown.clone(),
        reason: error.to_string(),
    })?;
    if file.run.is_empty() {
        return Err(invalid(
            "it lists no run: add [[run]] tables with name, seat, floor and speed".into(),
        ));
    }
    let folder = path.parent().unwrap_or(Path::new("."));
    let settings = file
        .settings
        .iter()
        .map(|(name, value)| Ok((name.clone(), setting_text(name, value).map_err(&invalid)?)))
        .collect::<Result<Vec<_>, CampaignError>>()?;
    let mut names = std::collections::BTreeSet::new();
    let mut runs = Vec::new();
    for entry in &file.run {
        if !names.insert(entry.name.clone()) {
            return Err(invalid(format!("two runs are called \"{}\"", entry.name)));
        }
        let at = |reason: String| invalid(format!("run \"{}\": {reason}", entry.name));
        let speed = match (entry.speed, entry.speed_kmh) {
            (Some(speed), None) => speed,
            (None, Some(kmh)) => kmh / 3.6,
            (Some(_), Some(_)) => return Err(at("give speed (m/s) or speed_kmh, not both".into())),
            (None, None) => return Err(at("it has no speed (speed in m/s or speed_kmh)".into())),
        };
        if !(speed.is_finite() && speed > 0.0) {
            return Err(at(format!("{speed} m/s is not a travelling speed")));
        }
        let road_class = entry
            .road_class
            .as_deref()
            .map(|letter| {
                parse_road_class(letter)
                    .ok_or_else(|| at(format!("\"{letter}\" is not an ISO 8608 class (A to H)")))
            })
            .transpose()?;
        let settings = file.records.overridden_by(&entry.records);
        let mut records = Vec::new();
        for (point, file_path, columns) in [
            (Point::Seat, Some(&entry.seat), settings.columns.clone()),
            (
                Point::Floor,
                entry.floor.as_ref(),
                settings.floor_columns.clone().or(settings.columns.clone()),
            ),
            (
                Point::DiggingUnit,
                entry.digging_unit.as_ref(),
                settings
                    .digging_unit_columns
                    .clone()
                    .or(settings.columns.clone()),
            ),
        ] {
            let Some(file_path) = file_path else { continue };
            records.push(
                record_spec(point, &folder.join(file_path), columns, &settings).map_err(&at)?,
            );
        }
        runs.push(RunSpec {
            name: entry.name.clone(),
            speed,
            road_class,
            records,
        });
    }
    Ok(Campaign {
        path: path.to_path_buf(),
        settings,
        runs,
    })
}

fn record_spec(
    point: Point,
    path: &Path,
    columns: Option<Vec<String>>,
    settings: &RecordSettings,
) -> Result<RecordSpec, String> {
    let is_wav = harness_core::record::wav::is_wav(path);
    let columns = match columns {
        Some(columns) => columns,
        None if is_wav => vec!["1".into(), "2".into(), "3".into()],
        None => {
            return Err(format!(
                "the {} record {} needs its columns (columns = [\"x\", \"y\", \"z\"] in [records] or the run)",
                point.name(),
                path.display()
            ))
        }
    };
    if columns.is_empty() || columns.len() > 3 {
        return Err(format!(
            "the {} record has {} columns: give one to three (x, y, z)",
            point.name(),
            columns.len()
        ));
    }
    let axes = match &settings.axes {
        Some(axes) => axes
            .iter()
            .map(|text| {
                text.parse::<Axis>()
                    .map_err(|_| format!("\"{text}\" is not an axis (x, y or z)"))
            })
            .collect::<Result<Vec<_>, _>>()?,
        None if columns.len() == 1 => vec![Axis::Z],
        None if columns.len() == 3 => vec![Axis::X, Axis::Y, Axis::Z],
        None => {
            return Err(format!(
                "the {} record has two columns: say their axes (axes = [\"x\", \"z\"])",
                point.name()
            ))
        }
    };
    if axes.len() != columns.len() {
        return Err(format!(
            "{} axes for {} columns of the {} record",
            axes.len(),
            columns.len(),
            point.name()
        ));
    }
    if let Some(noise) = settings.noise {
        if !(noise.is_finite() && noise >= 0.0) {
            return Err(format!("noise = {noise}: the sensor's noise is an r.m.s. acceleration of zero or more (m/s2)"));
        }
    }
    if let Some(range) = settings.range {
        if !(range.is_finite() && range > 0.0) {
            return Err(format!(
                "range = {range}: the sensor's range is a positive acceleration (m/s2)"
            ));
        }
    }
    let read = ReadOptions {
        time_column: settings
            .time_column
            .clone()
            .unwrap_or_else(|| "time".into()),
        sample_rate_hz: settings.rate,
        unit: settings.unit.clone(),
    };
    let wav = WavOptions {
        calibration: settings.calibration.clone().unwrap_or_default(),
        unit: settings.unit.clone(),
    };
    Ok(RecordSpec {
        point,
        source: RecordSource::for_path(path, &read, &wav),
        columns,
        axes,
        range: settings.range,
        noise: settings.noise,
    })
}

/// An ISO 8608 class letter, 1 (A) to 8 (H).
pub fn parse_road_class(text: &str) -> Option<u8> {
    let letter = text.trim().to_ascii_uppercase();
    let byte = *letter.as_bytes().first()?;
    (letter.len() == 1 && (b'A'..=b'H').contains(&byte)).then(|| byte - b'A' + 1)
}

/// A setting's value as `--set` writes it.
fn setting_text(name: &str, value: &toml::Value) -> Result<String, String> {
    match value {
        toml::Value::String(text) => Ok(text.clone()),
        toml::Value::Integer(number) => Ok(number.to_string()),
        toml::Value::Float(number) => Ok(format!("{number:?}")),
        toml::Value::Boolean(flag) => Ok(flag.to_string()),
        _ => Err(format!(
            "settings.{name}: a setting is a number, a word or true/false"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_campaign_reads_with_its_defaults_and_overrides() {
        let text = r#"
            [records]
            columns = ["ax", "ay", "az"]
            range = 40.0
            [settings]
            model = "full_vehicle"
            [[run]]
            name = "one"
            seat = "s1.csv"
            floor = "f1.csv"
            speed_kmh = 7.2
            road_class = "d"
            floor_columns = ["fx", "fy", "fz"]
            [[run]]
            name = "two"
            seat = "s2.csv"
            speed = 1.5
        "#;
        let campaign = parse_campaign(text, Path::new("campaign/CAMPAIGN.toml")).unwrap();
        assert_eq!(
            campaign.settings,
            vec![("model".into(), "full_vehicle".into())]
        );
        let one = &campaign.runs[0];
        assert!((one.speed - 2.0).abs() < 1e-12);
        assert_eq!(one.road_class, Some(4));
        assert_eq!(
            one.record(Point::Floor).unwrap().columns,
            ["fx", "fy", "fz"]
        );
        assert_eq!(
            one.record(Point::Seat).unwrap().source.path(),
            Path::new("campaign/s1.csv")
        );
        assert_eq!(one.record(Point::Seat).unwrap().range, Some(40.0));
        assert!(campaign.runs[1].record(Point::Floor).is_none());
    }

    #[test]
    fn a_wrong_campaign_is_refused_naming_what_is_wrong() {
        for (text, expected) in [
            ("", "lists no run"),
            ("[[run]]\nname = \"a\"\nseat = \"s.csv\"\nspeed = 1\n", "needs its columns"),
            ("[[run]]\nname = \"a\"\nseat = \"s.wav\"\n", "has no speed"),
            ("[[run]]\nname = \"a\"\nseat = \"s.wav\"\nspeed = 1\nroad_class = \"K\"\n", "not an ISO 8608 class"),
            ("[[run]]\nname = \"a\"\nseat = \"s.wav\"\nspeed = 1\n[[run]]\nname = \"a\"\nseat = \"t.wav\"\nspeed = 1\n", "two runs"),
            ("[[run]]\nname = \"a\"\nseat = \"s.wav\"\nspeed = 1\nsped = 2\n", "unknown field"),
        ] {
            let error = parse_campaign(text, Path::new("c.toml")).unwrap_err().to_string();
            assert!(error.contains(expected), "{error}");
        }
    }
}
