//! Traces as CSV in the layout fmpy writes (`fmpy.util.write_csv`): a header of quoted names
//! with `time` first, then one row per communication point, numbers in their shortest
//! round-trip form, so that the two tools' files can be compared column by column.

use std::io::Write;

use super::session::Trace;

/// A number as Python's `repr` would write it (shortest round trip, exponent outside
/// 1e-4 ≤ |x| < 1e16).
pub fn format_number(value: f64) -> String {
    let magnitude = value.abs();
    if value == 0.0 || (1e-4..1e16).contains(&magnitude) || !value.is_finite() {
        let text = format!("{value:?}");
        text.strip_suffix(".0").map(str::to_string).unwrap_or(text)
    } else {
        format!("{value:e}")
    }
}

/// Writes `trace` through the csv crate: the header quoted as fmpy quotes it (a name with a
/// comma or a quote stays one field), the numbers unquoted.
pub fn write_trace(trace: &Trace, out: impl Write) -> std::io::Result<()> {
    let mut writer = TraceWriter::new(out, &trace.names)?;
    let mut values = vec![0.0; trace.columns.len()];
    for (row, time) in trace.times.iter().enumerate() {
        for (value, column) in values.iter_mut().zip(&trace.columns) {
            *value = column[row];
        }
        writer.row(*time, &values)?;
    }
    writer.finish()
}

/// A trace written row by row as it is simulated, in the layout of [`write_trace`].
pub struct TraceWriter<W: Write> {
    rows: csv::Writer<W>,
    fields: Vec<String>,
}

impl<W: Write> TraceWriter<W> {
    /// Writes the header: `time`, then `names`.
    pub fn new(mut out: W, names: &[String]) -> std::io::Result<Self> {
        {
            let mut header = csv::WriterBuilder::new()
                .quote_style(csv::QuoteStyle::Always)
                .from_writer(&mut out);
            header
                .write_record(
                    std::iter::once("time".to_string()).chain(
                        names.iter().map(|name| {
                            crate::spreadsheet_text::spreadsheet_safe(name).into_owned()
                        }),
                    ),
                )
                .map_err(std::io::Error::other)?;
            header.flush()?;
        }
        let rows = csv::WriterBuilder::new()
            .quote_style(csv::QuoteStyle::Necessary)
            .from_writer(out);
        Ok(TraceWriter {
            rows,
            fields: Vec::with_capacity(names.len() + 1),
        })
    }

    /// Writes one communication point.
    pub fn row(&mut self, time: f64, values: &[f64]) -> std::io::Result<()> {
        self.fields.clear();
        self.fields.push(format_number(time));
        self.fields
            .extend(values.iter().map(|value| format_number(*value)));
        self.rows
            .write_record(&self.fields)
            .map_err(std::io::Error::other)
    }

    /// Flushes what is buffered.
    pub fn finish(mut self) -> std::io::Result<()> {
        self.rows.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_read_back_exactly() {
        for value in [
            0.0,
            0.002,
            10.0,
            -3.685,
            1.3888888888888888,
            1e-5,
            2.5e-300,
            1e20,
            -0.1,
        ] {
            let text = format_number(value);
            assert_eq!(text.parse::<f64>().unwrap(), value, "{text}");
        }
        assert_eq!(format_number(10.0), "10");
        assert_eq!(format_number(0.002), "0.002");
    }

    #[test]
    fn header_has_time_first_and_quoted_names() {
        let trace = Trace {
            names: vec!["a".into(), "b".into()],
            times: vec![0.0, 0.5],
            columns: vec![vec![1.0, 2.0], vec![3.0, 4.5]],
            terminated_at: None,
            warnings: Vec::new(),
        };
        let mut bytes = Vec::new();
        write_trace(&trace, &mut bytes).unwrap();
        assert_eq!(
            String::from_utf8(bytes).unwrap(),
            "\"time\",\"a\",\"b\"\n0,1,3\n0.5,2,4.5\n"
        );
    }

    #[test]
    fn names_with_commas_and_quotes_stay_one_field() {
        let trace = Trace {
            names: vec!["a,b".into(), "say \"hi\"".into()],
            times: vec![0.0, 0.5],
            columns: vec![vec![1.0, 2.0], vec![3.0, 4.0]],
            terminated_at: None,
            warnings: Vec::new(),
        };
        let mut bytes = Vec::new();
        write_trace(&trace, &mut bytes).unwrap();
        let text = String::from_utf8(bytes).unwrap();
        assert_eq!(
            text,
            "\"time\",\"a,b\",\"say \"\"hi\"\"\"\n0,1,3\n0.5,2,4\n"
        );
        let mut reader = csv::Reader::from_reader(text.as_bytes());
        let header: Vec<String> = reader
            .headers()
            .unwrap()
            .iter()
            .map(str::to_string)
            .collect();
        assert_eq!(header, ["time", "a,b", "say \"hi\""]);
    }
}
