//! Test support: the published reference factors of ISO 8041-1:2017 Annex B, read at run time
//! from `tests/reference/iso8041-annexB-weighting-factors.csv`, and the tolerances its header
//! states (ISO 8041-1 Tables 4 and 5).

use std::path::PathBuf;

use crate::iso2631::weighting::Weighting;

/// Location of the reference table, relative to the harness crate.
pub(crate) fn reference_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/reference/iso8041-annexB-weighting-factors.csv")
}

/// One row: band number `n`, exact centre frequency `10^(n/10)` Hz and the tabulated factor
/// of each weighting that has one in that band.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ReferenceRow {
    pub(crate) n: i32,
    pub(crate) f_hz: f64,
    values: Vec<(Weighting, f64)>,
}

impl ReferenceRow {
    /// The tabulated |W(f)| of `weighting` in this band, if the table has one.
    pub(crate) fn value(&self, weighting: Weighting) -> Option<f64> {
        self.values
            .iter()
            .find(|(w, _)| *w == weighting)
            .map(|(_, value)| *value)
    }
}

/// Reads the whole reference table. Panics (this is test code) with a message naming the file
/// when it is missing or malformed, so the test fails clearly.
pub(crate) fn reference_table() -> Vec<ReferenceRow> {
    let path = reference_path();
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "reference table {} cannot be read ({e}); the ISO 2631-1 tests need the ISO \
             8041-1 Annex B factors there",
            path.display()
        )
    });
    check_header_tolerances(&text);
    let mut lines = text.lines().filter(|l| !l.trim_start().starts_with('#'));
    let header: Vec<&str> = lines
        .next()
        .unwrap_or_else(|| panic!("{} has no column header", path.display()))
        .split(',')
        .map(str::trim)
        .collect();
    let column = |name: &str| {
        header
            .iter()
            .position(|h| *h == name)
            .unwrap_or_else(|| panic!("{} has no column {name}", path.display()))
    };
    let (i_n, i_f) = (column("n"), column("f_hz"));
    // Every weighting has its column, named by its symbol (Wk, Wd, ...).
    let weighting_columns: Vec<(Weighting, usize)> = Weighting::ALL
        .into_iter()
        .map(|w| (w, column(w.symbol())))
        .collect();
    let rows: Vec<ReferenceRow> = lines
        .filter(|l| !l.trim().is_empty())
        .map(|line| {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            let cell = |i: usize| cells.get(i).copied().unwrap_or("");
            let number = |i: usize| -> Option<f64> {
                let c = cell(i);
                (!c.is_empty()).then(|| {
                    c.parse::<f64>()
                        .unwrap_or_else(|e| panic!("bad number {c:?} in {line:?}: {e}"))
                })
            };
            let n: i32 = cell(i_n)
                .parse()
                .unwrap_or_else(|e| panic!("bad band number in {line:?}: {e}"));
            let f_listed = number(i_f).unwrap_or_else(|| panic!("no frequency in {line:?}"));
            let f_hz = 10f64.powf(f64::from(n) / 10.0);
            assert!(
                (f_listed / f_hz - 1.0).abs() < 1e-5,
                "row {line:?}: f_hz is not 10^(n/10)"
            );
            let values = weighting_columns
                .iter()
                .filter_map(|&(w, i)| number(i).map(|value| (w, value)))
                .collect();
            ReferenceRow { n, f_hz, values }
        })
        .collect();
    assert!(!rows.is_empty(), "{} has no data rows", path.display());
    rows
}

/// The tolerance band of ISO 8041-1 Tables 4/5 as the table's header states it, as fractions
/// `(below, above)`: `+12 %/-11 %` from 0.63 Hz to 63 Hz, `+26 %/-21 %` outside (the header
/// gives the wide band for 0.25–0.63 Hz and 63–158 Hz; it is used for every band outside
/// 0.63–63 Hz here). The band edges 0.63 Hz and 63 Hz take the tighter band.
pub(crate) fn tolerance(f_hz: f64) -> (f64, f64) {
    // One-third-octave bands n = -2 (0.631 Hz) to n = 18 (63.1 Hz).
    if (0.6309..=63.1).contains(&f_hz) {
        (0.11, 0.12)
    } else {
        (0.21, 0.26)
    }
}

/// Whether `measured` lies in the tolerance band around `reference` at `f_hz`.
pub(crate) fn within_tolerance(f_hz: f64, measured: f64, reference: f64) -> bool {
    let (below, above) = tolerance(f_hz);
    measured >= reference * (1.0 - below) && measured <= reference * (1.0 + above)
}

/// The tolerances are written into the code from the header; fail if the header says
/// otherwise.
fn check_header_tolerances(text: &str) {
    let header: String = text
        .lines()
        .filter(|l| l.trim_start().starts_with('#'))
        .collect::<Vec<_>>()
        .join(" ");
    for expected in ["+12 %/-11 % from 0.63 to 63 Hz", "+26 %/-21 %"] {
        assert!(
            header.contains(expected),
            "reference header no longer states {expected:?}; update reference::tolerance"
        );
    }
}

/// `seconds` of `amplitude`·sin(2π·f·t) sampled at `fs`.
pub(crate) fn sine(amplitude: f64, f_hz: f64, fs: f64, seconds: f64) -> Vec<f64> {
    (0..(seconds * fs).round() as usize)
        .map(|k| amplitude * (2.0 * std::f64::consts::PI * f_hz * k as f64 / fs).sin())
        .collect()
}
