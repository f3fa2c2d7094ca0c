//! The layout of a record file as vibration meters and spreadsheets write it, found from its
//! first lines: the delimiter (comma, semicolon or tab), a decimal comma, a metadata preamble
//! before the header, a units row under it, and each column's unit (from the header,
//! `X [g]` or `X (m/s^2)`, or from the units row), with the factor to SI units.

/// How many lines are looked at to find the layout.
pub const LAYOUT_LINES: usize = 200;

/// The layout of one file for the columns asked for.
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    pub delimiter: u8,
    pub decimal_comma: bool,
    /// Lines before the header (a meter's metadata).
    pub preamble_lines: usize,
    /// Whether the line under the header holds the units.
    pub units_row: bool,
    /// The header's names, without their units.
    pub names: Vec<String>,
    /// Each header field's unit, if the file gives one.
    pub units: Vec<Option<String>>,
    /// Per header field, whether its unit came from the units row (not the header).
    pub units_from_row: Vec<bool>,
}

/// The factor that takes an acceleration in `unit` to m/s², or `None` for a unit not known.
pub fn acceleration_factor(unit: &str) -> Option<f64> {
    let unit: String = unit
        .chars()
        .filter(|character| !character.is_whitespace())
        .collect::<String>()
        .replace('²', "2")
        .replace('·', "")
        .replace("⁻2", "-2")
        .replace("^-2", "-2")
        .replace("^2", "2")
        .replace("**2", "2")
        .replace("s-2", "/s2")
        .replace("/(s2)", "/s2")
        .to_lowercase()
        .replace("m/s/s", "m/s2");
    match unit.as_str() {
        "m/s2" => Some(1.0),
        "mm/s2" => Some(1e-3),
        "cm/s2" | "gal" => Some(1e-2),
        "ft/s2" => Some(0.3048),
        "in/s2" => Some(0.0254),
        "g" | "gn" | "g0" => Some(STANDARD_GRAVITY),
        "mg" => Some(1e-3 * STANDARD_GRAVITY),
        _ => None,
    }
}

/// The factor that takes a time in `unit` to seconds, or `None` for a unit not known.
pub fn time_factor(unit: &str) -> Option<f64> {
    match unit.trim().to_lowercase().as_str() {
        "s" | "sec" | "second" | "seconds" => Some(1.0),
        "ms" | "msec" => Some(1e-3),
        "us" | "µs" | "μs" => Some(1e-6),
        "min" => Some(60.0),
        _ => None,
    }
}

/// The units the import knows, for messages.
pub const KNOWN_ACCELERATION_UNITS: &str =
    "m/s², m/s^2, m/s2, mm/s², cm/s² (Gal), ft/s², in/s², g, mg";

/// Standard gravity g_n (ISO 80000-3), m/s².
pub const STANDARD_GRAVITY: f64 = 9.806_65;

/// A header field split into its name and its unit: `X [g]`, `X (m/s^2)`, `X in g`? Only
/// bracketed units are taken: `name [unit]` or `name (unit)`.
pub fn split_unit(field: &str) -> (String, Option<String>) {
    let field = field.trim().trim_matches('"').trim();
    for (open, close) in [('[', ']'), ('(', ')')] {
        if let (Some(start), true) = (field.rfind(open), field.ends_with(close)) {
            let name = field[..start].trim();
            let unit = field[start + 1..field.len() - 1].trim();
            if !name.is_empty() && !unit.is_empty() {
                return (name.to_string(), Some(unit.to_string()));
            }
        }
    }
    (field.to_string(), None)
}

/// Splits a line by `delimiter`, trimming each field and its quotes (enough for the layout;
/// the rows themselves are read by the csv crate).
fn fields(line: &str, delimiter: u8) -> Vec<String> {
    line.split(char::from(delimiter))
        .map(|field| field.trim().trim_matches('"').trim().to_string())
        .collect()
}

/// Whether `text` reads as a number with the decimal comma (or point).
pub fn parse_number(text: &str, decimal_comma: bool) -> Option<f64> {
    let text = text.trim().trim_matches('"').trim();
    if decimal_comma {
        text.replace(',', ".").parse().ok()
    } else {
        text.parse().ok()
    }
}

/// Names of a time column in the languages meters are sold in.
const TIME_NAMES: [&str; 15] = [
    "time",
    "t",
    "zeit",
    "temps",
    "tiempo",
    "tempo",
    "tid",
    "czas",
    "timestamp",
    "date/time",
    "datetime",
    "date time",
    "time stamp",
    "zeitstempel",
    "uhrzeit",
];

/// A line or a field as text: UTF-8 when it is, else Windows-1252 (what Windows software
/// writes as "ANSI": `m/s²` with ² as the byte 0xB2).
pub fn decode_line(bytes: &[u8]) -> std::borrow::Cow<'_, str> {
    match std::str::from_utf8(bytes) {
        Ok(text) => std::borrow::Cow::Borrowed(text),
        Err(_) => {
            encoding_rs::WINDOWS_1252
                .decode_without_bom_handling(bytes)
                .0
        }
    }
}

/// A time stamp written as a clock time, `hh:mm:ss[.fff]`, optionally after a date
/// (`2026-09-14 10:32:05.125`, `2026-09-14T10:32:05,125`, `14.09.2026 10:32:05`), as seconds
/// since the day's start (plus the date's days since 1970 when there is one, so that a
/// record that runs past midnight keeps rising). `None` when the text is not one.
pub fn parse_clock_time(text: &str) -> Option<f64> {
    let text = text.trim().trim_matches('"').trim();
    let (date, clock) = match text.rsplit_once([' ', 'T']) {
        Some((date, clock)) => (Some(date.trim()), clock),
        None => (None, text),
    };
    let mut parts = clock.split(':');
    let hours: u32 = parts.next()?.parse().ok()?;
    let minutes: u32 = parts.next()?.parse().ok()?;
    let seconds: f64 = parts.next()?.replace(',', ".").parse().ok()?;
    if parts.next().is_some() || minutes > 59 || !(0.0..61.0).contains(&seconds) {
        return None;
    }
    let days = match date {
        None => 0,
        Some(date) => days_since_1970(date)?,
    };
    Some(days as f64 * 86_400.0 + f64::from(hours) * 3600.0 + f64::from(minutes) * 60.0 + seconds)
}

/// The days from 1970-01-01 to a date written `YYYY-MM-DD`, `DD.MM.YYYY` or `YYYY/MM/DD`.
fn days_since_1970(date: &str) -> Option<i64> {
    let numbers: Vec<i64> = date
        .split(['-', '.', '/'])
        .map(|part| part.parse().ok())
        .collect::<Option<_>>()?;
    let [a, b, c] = numbers[..] else {
        return None;
    };
    let (year, month, day) = if a > 31 { (a, b, c) } else { (c, b, a) };
    if !(1..=12).contains(&month) || !(1..=31).contains(&day) {
        return None;
    }
    // Days from the civil calendar (the days-from-civil algorithm of H. Hinnant).
    let year = if month <= 2 { year - 1 } else { year };
    let era = year.div_euclid(400);
    let year_of_era = year - era * 400;
    let shifted_month = (month + 9) % 12;
    let day_of_year = (153 * shifted_month + 2) / 5 + day - 1;
    let day_of_era = year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
    Some(era * 146_097 + day_of_era - 719_468)
}

/// Whether a header's column name (without its unit) is a time column's.
pub fn is_time_name(name: &str) -> bool {
    let name = split_unit(name).0.to_lowercase();
    TIME_NAMES.contains(&name.as_str())
}

/// Whether a header field names `wanted`: the whole field or its name without the unit, in
/// any case (as the time column's name is matched).
pub fn names_column(field: &str, wanted: &str) -> bool {
    let field = field.trim().trim_matches('"').trim();
    field.eq_ignore_ascii_case(wanted) || split_unit(field).0.eq_ignore_ascii_case(wanted)
}

/// The column names of a file's likely header, for a message that lists them when no column
/// was named: the line before the first line of data (numbers or clock times), or the line
/// before that when it holds the units.
pub fn likely_names(lines: &[String]) -> Vec<String> {
    let probe = detect(lines, &[]);
    let is_data = |line: &String| {
        let fields = fields(line, probe.delimiter);
        fields.iter().any(|field| !field.is_empty())
            && fields.iter().all(|field| {
                field.is_empty()
                    || parse_number(field, probe.decimal_comma).is_some()
                    || (field.contains(':') && field.chars().any(|c| c.is_ascii_digit()))
            })
    };
    let is_units = |line: &String| {
        fields(line, probe.delimiter).iter().all(|field| {
            let unit = field.trim_matches(|c| c == '[' || c == ']' || c == '(' || c == ')');
            unit.is_empty() || acceleration_factor(unit).is_some() || time_factor(unit).is_some()
        })
    };
    let first_data = lines.iter().position(is_data).unwrap_or(lines.len());
    let mut header = first_data.saturating_sub(1);
    if header > 0 && is_units(&lines[header]) {
        header -= 1;
    }
    lines
        .get(header)
        .map(|line| {
            fields(line, probe.delimiter)
                .iter()
                .map(|field| split_unit(field).0)
                .filter(|name| !name.is_empty())
                .collect()
        })
        .unwrap_or_default()
}

/// The layout of a file whose first lines are `lines`, for the `wanted` columns (the time
/// column among them unless the rate is given).
pub fn detect(lines: &[String], wanted: &[&str]) -> Layout {
    let last_data = lines
        .iter()
        .rev()
        .find(|line| !line.trim().is_empty())
        .cloned()
        .unwrap_or_default();
    // A semicolon or a tab in the data is the delimiter; otherwise a comma.
    let delimiter = [b';', b'\t']
        .into_iter()
        .find(|&delimiter| last_data.contains(char::from(delimiter)))
        .unwrap_or(b',');
    let decimal_comma = delimiter != b','
        && fields(&last_data, delimiter)
            .iter()
            .any(|field| field.contains(',') && !field.contains('.'));
    let header_index = lines
        .iter()
        .position(|line| {
            let fields = fields(line, delimiter);
            !wanted.is_empty()
                && wanted
                    .iter()
                    .all(|wanted| fields.iter().any(|field| names_column(field, wanted)))
        })
        .unwrap_or(0);
    let header = lines.get(header_index).cloned().unwrap_or_default();
    let split: Vec<(String, Option<String>)> = fields(&header, delimiter)
        .iter()
        .map(|field| split_unit(field))
        .collect();
    let mut names: Vec<String> = split.iter().map(|(name, _)| name.clone()).collect();
    let mut units: Vec<Option<String>> = split.into_iter().map(|(_, unit)| unit).collect();
    // The exact header text names a column too (`X [g]` asked for as such).
    for (name, field) in names.iter_mut().zip(fields(&header, delimiter)) {
        if wanted.contains(&field.as_str()) {
            *name = field;
        }
    }
    // A units row: the line under the header whose wanted fields are not numbers.
    let next = lines
        .get(header_index + 1)
        .map(|line| fields(line, delimiter))
        .unwrap_or_default();
    let wanted_fields: Vec<&String> = names
        .iter()
        .zip(&next)
        .filter(|(name, _)| {
            wanted
                .iter()
                .any(|wanted| wanted.eq_ignore_ascii_case(name))
        })
        .map(|(_, field)| field)
        .collect();
    let units_row = !wanted_fields.is_empty()
        && wanted_fields
            .iter()
            .all(|field| parse_number(field, decimal_comma).is_none());
    let mut units_from_row = vec![false; units.len()];
    if units_row {
        for ((unit, from_row), field) in units.iter_mut().zip(&mut units_from_row).zip(&next) {
            let field = field.trim_matches(|c| c == '[' || c == ']' || c == '(' || c == ')');
            if unit.is_none() && !field.is_empty() {
                *unit = Some(field.to_string());
                *from_row = true;
            }
        }
    }
    Layout {
        delimiter,
        decimal_comma,
        preamble_lines: header_index,
        units_row,
        names,
        units,
        units_from_row,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines(text: &str) -> Vec<String> {
        text.lines().map(String::from).collect()
    }

    #[test]
    fn a_meter_export_with_preamble_units_row_semicolons_and_decimal_commas() {
        let text = "Device;HVM200\nSerial;12345\nDate;2026-03-04\n\nTime;X;Y;Z\ns;g;g;g\n0,000;0,01;0,02;1,00\n0,001;0,02;0,01;0,99\n";
        let layout = detect(&lines(text), &["Time", "X", "Z"]);
        assert_eq!(layout.delimiter, b';');
        assert!(layout.decimal_comma);
        assert_eq!(layout.preamble_lines, 4);
        assert!(layout.units_row);
        assert_eq!(layout.names, ["Time", "X", "Y", "Z"]);
        assert_eq!(layout.units[1].as_deref(), Some("g"));
        assert_eq!(layout.units[0].as_deref(), Some("s"));
    }

    #[test]
    fn units_in_the_header_and_a_plain_csv() {
        let layout = detect(&lines("t [ms],az (m/s^2)\n0,1.5\n1,1.4\n"), &["t", "az"]);
        assert_eq!((layout.delimiter, layout.decimal_comma), (b',', false));
        assert_eq!(layout.names, ["t", "az"]);
        assert_eq!(layout.units, [Some("ms".into()), Some("m/s^2".into())]);
        assert!(!layout.units_row);
        let plain = detect(&lines("\"time\",\"a\"\n0,1\n"), &["time", "a"]);
        assert_eq!(plain.names, ["time", "a"]);
        assert_eq!(plain.units, [None, None]);
    }

    #[test]
    fn clock_times_and_dates_are_seconds() {
        assert_eq!(parse_clock_time("00:00:01.5"), Some(1.5));
        assert_eq!(parse_clock_time("10:32:05,25"), Some(37_925.25));
        assert_eq!(parse_clock_time("1970-01-02 00:00:00"), Some(86_400.0));
        assert_eq!(
            parse_clock_time("2026-09-14T00:00:00"),
            parse_clock_time("14.09.2026 00:00:00")
        );
        // 2000-03-01 is day 11017 since 1970.
        assert_eq!(
            parse_clock_time("2000-03-01 00:00:00"),
            Some(11_017.0 * 86_400.0)
        );
        assert_eq!(parse_clock_time("12.5"), None);
        assert_eq!(parse_clock_time("10:61:00"), None);
        assert!(is_time_name("Date/Time") && is_time_name("Zeitstempel [s]"));
        assert_eq!(decode_line(b"m/s\xb2"), "m/s²");
        assert_eq!(decode_line("m/s²".as_bytes()), "m/s²");
    }

    #[test]
    fn unit_factors() {
        for (unit, factor) in [
            ("m/s²", 1.0),
            ("m/s^2", 1.0),
            ("m s-2", 1.0),
            ("g", 9.80665),
            ("mg", 9.80665e-3),
            ("mm/s²", 1e-3),
            ("m s^-2", 1.0),
            ("m·s⁻²", 1.0),
            ("m/s/s", 1.0),
        ] {
            assert_eq!(acceleration_factor(unit), Some(factor), "{unit}");
        }
        assert_eq!(acceleration_factor("furlongs"), None);
        assert_eq!(time_factor("ms"), Some(1e-3));
        assert_eq!(time_factor("hours?"), None);
    }
}
