//! Figures as PNG and SVG.
//!
//! A [`Figure`] is a stack of [`Chart`] panels (one above the other), each with any number of
//! line [`Series`], optional logarithmic x and y axes (for spectra: frequency and power
//! spectral density) and optional vertical markers with labels (for spectral peaks). [`save`]
//! draws the figure twice with the `plotters` crate, once into a PNG and once into an SVG, and
//! writes `<path>.png` and `<path>.svg`, each atomically.
//!
//! Text is rendered with DejaVu Sans, embedded in the binary (the `dejavu` crate), so nothing
//! depends on fonts installed on the machine. The SVG names the family `sans-serif`, so a viewer
//! uses its own sans-serif font for the text.
//!
//! Axis ranges: x spans the data (and the markers) without padding; y spans the data with 5 %
//! padding on each side (5 % of the decades on a log axis). A constant series gets a flat range
//! around its value (±5 % of it, or ±1 for zero; ±half a decade on a log axis). Points with a
//! coordinate ≤ 0 on a log axis are not drawn (a line is broken where they are), nor are markers
//! at x ≤ 0 on a log x axis. A chart may name its own x ticks (band centres, categories).
//! Long traces are thinned for drawing only: per pixel column the
//! first, last, lowest and highest points are kept, so no peak is lost.

mod axis;
mod decimate;
mod font;
mod render;

use std::ffi::OsString;
use std::path::{Path, PathBuf};

/// One line: `y[i]` against `x[i]`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series {
    /// Legend text (the legend is shown when a chart has more than one non-empty series).
    pub label: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// Drawn as bars instead of a line: point `i` as a filled bar over `bars[i]` (its lower
    /// and upper x edges) from the bottom of the plotting area up to `y[i]` (one-third-octave
    /// bands, say). `None`: a line.
    pub bars: Option<Vec<(f64, f64)>>,
    /// A reference level rather than data (a limit value, say): drawn black, dashed and
    /// thicker, so that it is not taken for one more curve.
    pub reference: bool,
    /// An interval per point (a 95 % confidence interval, say), `(low, high)` in y, drawn as a
    /// black whisker with caps at the point's x (a bar's centre). `None`: no whiskers.
    pub intervals: Option<Vec<(f64, f64)>>,
}

impl Series {
    pub fn new(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Series {
            label: label.into(),
            x,
            y,
            bars: None,
            reference: false,
            intervals: None,
        }
    }

    /// A reference level (a limit value) over `x`, drawn black and dashed.
    pub fn reference(label: impl Into<String>, x: Vec<f64>, level: f64) -> Self {
        let y = vec![level; x.len()];
        Series {
            reference: true,
            ..Series::new(label, x, y)
        }
    }

    /// Bars over the edges `bands` (lower, upper) with heights `y`; `x` is each band's centre.
    pub fn bars(label: impl Into<String>, bands: Vec<(f64, f64)>, y: Vec<f64>) -> Self {
        Series {
            label: label.into(),
            x: bands
                .iter()
                .map(|(lower, upper)| (lower * upper).sqrt())
                .collect(),
            y,
            bars: Some(bands),
            reference: false,
            intervals: None,
        }
    }

    /// The series with an interval `(low, high)` per point, drawn as whiskers.
    pub fn with_intervals(self, intervals: Vec<(f64, f64)>) -> Self {
        Series {
            intervals: Some(intervals),
            ..self
        }
    }
}

/// One panel of a figure.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Chart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Logarithmic x axis (frequency in a spectrum); points and markers with x ≤ 0 are skipped.
    pub log_x: bool,
    /// Logarithmic y axis; points with y ≤ 0 are skipped.
    pub log_y: bool,
    /// Vertical lines at these x values, each with its label (e.g. spectral peaks).
    pub markers: Vec<(f64, String)>,
    /// The x range to show (panels of one figure sharing their frequency range, say);
    /// `None`: the data's and the markers'.
    pub x_range: Option<(f64, f64)>,
    /// The y range to show (linear axes); a bar beyond it is drawn to its edge, and the
    /// chart's title should say which are. `None`: the data's.
    pub y_range: Option<(f64, f64)>,
    /// Tick marks at these x values with their labels, in place of the axis's own (the
    /// centre frequencies of one-third-octave bands, the names of categories). Every tick
    /// gets its mark; where labels would collide, a label is left out: first the powers of
    /// ten are placed, then the others from left to right, each where it overlaps none.
    pub x_ticks: Vec<(f64, String)>,
}

/// Panels stacked vertically, each `height / charts.len()` pixels high.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    pub charts: Vec<Chart>,
    /// Size of the whole figure in pixels (PNG) or user units (SVG).
    pub width: u32,
    pub height: u32,
}

/// Smallest panel drawn: narrower or lower panels are refused with [`PlotError::InvalidSize`].
pub const MIN_PANEL_WIDTH: u32 = 300;
pub const MIN_PANEL_HEIGHT: u32 = 150;
/// Largest figure side, to keep the RGB buffer of the PNG within reason.
pub const MAX_SIDE: u32 = 16_384;

#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    #[error("figure has no charts")]
    EmptyFigure,
    #[error(
        "figure of {width}x{height} px with {panels} panel(s) is outside the drawable size \
         (each panel at least {MIN_PANEL_WIDTH}x{MIN_PANEL_HEIGHT} px, each side at most {MAX_SIDE} px)"
    )]
    InvalidSize {
        width: u32,
        height: u32,
        panels: usize,
    },
    #[error("chart {chart} ('{title}') has no data points to draw")]
    EmptyChart { chart: usize, title: String },
    #[error("chart {chart} ('{title}') has no point with positive values on its log axes")]
    NoPositiveValues { chart: usize, title: String },
    #[error("chart {chart}, series {series} ('{label}'): x has {x_len} values but y has {y_len}")]
    LengthMismatch {
        chart: usize,
        series: usize,
        label: String,
        x_len: usize,
        y_len: usize,
    },
    #[error("chart {chart}, series {series} ('{label}'): non-finite {axis} value {value} at index {index}")]
    NonFinite {
        chart: usize,
        series: usize,
        label: String,
        axis: char,
        index: usize,
        value: f64,
    },
    #[error("chart {chart}: marker {marker} ('{label}') is at non-finite x {value}")]
    NonFiniteMarker {
        chart: usize,
        marker: usize,
        label: String,
        value: f64,
    },
    #[error("I/O error on {}: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("font error: {0}")]
    Font(String),
    #[error("PNG encoding of {}: {message}", path.display())]
    Encode { path: PathBuf, message: String },
    #[error("drawing error: {0}")]
    Draw(String),
}

/// Draws `figure` and writes `<path_without_extension>.png` and `<path_without_extension>.svg`
/// (the extensions are appended to the file name, so `fig.v1` gives `fig.v1.png`). Creates the
/// parent directory if needed. Both images are drawn before anything is written, and each file
/// is written to a temporary file beside it that then replaces it, so a failure leaves the
/// previous file whole and no temporary file behind. Returns the two paths, PNG first.
pub fn save(figure: &Figure, path_without_extension: &Path) -> Result<Vec<PathBuf>, PlotError> {
    let mut files = crate::atomic_files::FileSet::new();
    stage(figure, path_without_extension, &mut files)?;
    files.commit().map_err(|error| PlotError::Io {
        path: error.path,
        source: error.source,
    })
}

/// Draws `figure` and adds `<path_without_extension>.png` and `.svg` to `files`, to be
/// written with the other files of a result (creating the parent directory if needed).
pub fn stage(
    figure: &Figure,
    path_without_extension: &Path,
    files: &mut crate::atomic_files::FileSet,
) -> Result<(), PlotError> {
    validate(figure)?;
    font::ensure_registered()?;

    let png_path = with_extension_appended(path_without_extension, "png");
    let svg_path = with_extension_appended(path_without_extension, "svg");
    let rgb = render::render_rgb(figure)?;
    let png = encode_png(&png_path, figure.width, figure.height, &rgb)?;
    let svg = render::render_svg(figure)?;

    if let Some(parent) = png_path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|source| PlotError::Io {
            path: parent.to_path_buf(),
            source,
        })?;
    }
    for (path, bytes) in [(&png_path, png.as_slice()), (&svg_path, svg.as_bytes())] {
        files.add(path, bytes).map_err(|error| PlotError::Io {
            path: error.path,
            source: error.source,
        })?;
    }
    Ok(())
}

/// The figure drawn as the bytes of a PNG file (to embed in a page).
pub fn png_bytes(figure: &Figure) -> Result<Vec<u8>, PlotError> {
    validate(figure)?;
    font::ensure_registered()?;
    let rgb = render::render_rgb(figure)?;
    encode_png(
        Path::new("(embedded figure)"),
        figure.width,
        figure.height,
        &rgb,
    )
}

/// Checks everything that can be wrong with a figure before anything is drawn or written.
pub fn validate(figure: &Figure) -> Result<(), PlotError> {
    if figure.charts.is_empty() {
        return Err(PlotError::EmptyFigure);
    }
    let panels = figure.charts.len();
    let size_ok = figure.width >= MIN_PANEL_WIDTH
        && figure.width <= MAX_SIDE
        && figure.height <= MAX_SIDE
        && figure.height / panels as u32 >= MIN_PANEL_HEIGHT;
    if !size_ok {
        return Err(PlotError::InvalidSize {
            width: figure.width,
            height: figure.height,
            panels,
        });
    }
    for (c, chart) in figure.charts.iter().enumerate() {
        for (s, series) in chart.series.iter().enumerate() {
            if series.x.len() != series.y.len() {
                return Err(PlotError::LengthMismatch {
                    chart: c,
                    series: s,
                    label: series.label.clone(),
                    x_len: series.x.len(),
                    y_len: series.y.len(),
                });
            }
            let extra_lengths = [
                series.bars.as_ref().map(Vec::len),
                series.intervals.as_ref().map(Vec::len),
            ];
            if let Some(length) = extra_lengths
                .into_iter()
                .flatten()
                .find(|&length| length != series.y.len())
            {
                return Err(PlotError::LengthMismatch {
                    chart: c,
                    series: s,
                    label: series.label.clone(),
                    x_len: length,
                    y_len: series.y.len(),
                });
            }
            let edges: Vec<f64> = series
                .bars
                .iter()
                .flatten()
                .flat_map(|(lower, upper)| [*lower, *upper])
                .collect();
            for (axis, values) in [('x', &series.x), ('y', &series.y), ('x', &edges)] {
                if let Some((index, &value)) =
                    values.iter().enumerate().find(|(_, v)| !v.is_finite())
                {
                    return Err(PlotError::NonFinite {
                        chart: c,
                        series: s,
                        label: series.label.clone(),
                        axis,
                        index,
                        value,
                    });
                }
            }
        }
        for (m, (x, label)) in chart.markers.iter().chain(&chart.x_ticks).enumerate() {
            if !x.is_finite() {
                return Err(PlotError::NonFiniteMarker {
                    chart: c,
                    marker: m,
                    label: label.clone(),
                    value: *x,
                });
            }
        }
        // Computing the ranges reports charts with nothing to draw.
        render::chart_axes(c, chart)?;
    }
    Ok(())
}

fn with_extension_appended(path: &Path, ext: &str) -> PathBuf {
    let mut s = OsString::from(path.as_os_str());
    s.push(".");
    s.push(ext);
    PathBuf::from(s)
}

/// The RGB pixels `rgb` of a `width`×`height` image as the bytes of a PNG file (`path` is
/// for the error message).
fn encode_png(path: &Path, width: u32, height: u32, rgb: &[u8]) -> Result<Vec<u8>, PlotError> {
    use image::ImageEncoder;
    let mut png = Vec::new();
    image::codecs::png::PngEncoder::new(&mut png)
        .write_image(rgb, width, height, image::ExtendedColorType::Rgb8)
        .map_err(|e| PlotError::Encode {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
    Ok(png)
}
