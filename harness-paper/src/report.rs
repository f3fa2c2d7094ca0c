//! The reproduction report: a typed result, one struct per section, rendered through a
//! template into Markdown, and from that Markdown into a self-contained HTML page with the
//! figures embedded. The published numbers come from [`crate::published`], never from the
//! template's text.

use std::path::Path;

use base64::Engine as _;
use harness_core::analysis::spectral::SpectralReport;
use harness_core::optimize::design::OptimizeReport;
use minijinja::{Environment, Value};
use pulldown_cmark::{html, CowStr, Event, Options, Parser, Tag};
use serde::Serialize;

use crate::published;
use crate::study::CaseResult;

const MARKDOWN_TEMPLATE: &str = include_str!("../templates/report.md.j2");
const HTML_TEMPLATE: &str = include_str!("../templates/report.html.j2");

/// The whole report.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub fmu: String,
    pub published: Published,
    pub comparison: Comparison,
    pub study: StudySection,
    pub ga: GaSection,
    pub spectra: Vec<SpectrumEntry>,
    pub half_car: HalfCarSection,
    pub expected: crate::expected_section::ExpectedSection,
    /// The machine in three dimensions: the three models side by side.
    pub three_axes: crate::three_axes_section::ThreeAxesSection,
    /// The semi-active seat, when the reproduction had its system.
    pub semi_active: Option<crate::semi_active::SemiActiveSection>,
    pub flaws: FlawsSection,
    /// Every sentence that states a result, generated from it.
    pub sentences: crate::sentences::Sentences,
}

/// The paper's numbers, as the template sees them.
#[derive(Debug, Clone, Serialize)]
pub struct Published {
    pub optimum: Vec<NamedValue>,
    pub optimum_c2_in_conclusion: f64,
    pub optimum_rms: f64,
    pub frame_oscillation: f64,
    pub frame_settling_time: f64,
    pub pitch_at_optimum: f64,
    pub seat_vibration_from_mm: f64,
    pub seat_vibration_to_mm: f64,
    pub seat_settling_time: f64,
    pub soft_seat_displacement: f64,
    pub comfort_threshold: f64,
}

impl Published {
    pub fn new() -> Published {
        Published {
            optimum: published::OPTIMUM
                .iter()
                .map(|(name, value)| NamedValue {
                    name: name.to_string(),
                    value: *value,
                })
                .collect(),
            optimum_c2_in_conclusion: published::OPTIMUM_C2_IN_CONCLUSION,
            optimum_rms: published::OPTIMUM_RMS,
            frame_oscillation: published::FRAME_OSCILLATION,
            frame_settling_time: published::FRAME_SETTLING_TIME,
            pitch_at_optimum: published::PITCH_AT_OPTIMUM,
            seat_vibration_from_mm: published::SEAT_VIBRATION_FROM_MM,
            seat_vibration_to_mm: published::SEAT_VIBRATION_TO_MM,
            seat_settling_time: published::SEAT_SETTLING_TIME,
            soft_seat_displacement: published::SOFT_SEAT_DISPLACEMENT,
            comfort_threshold: published::COMFORT_THRESHOLD,
        }
    }
}

impl Default for Published {
    fn default() -> Self {
        Published::new()
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct NamedValue {
    pub name: String,
    pub value: f64,
}

/// The study cases the comparison with the published numbers needs.
#[derive(Debug, Clone, Serialize)]
pub struct Comparison {
    pub paper: CaseResult,
    pub baseline: CaseResult,
    pub soft_seat: CaseResult,
    pub no_suspension: CaseResult,
    /// Peak frame displacement at the paper's optimum after its settling time, m.
    pub paper_frame_after_settling: f64,
    /// Peak seat displacement at the paper's optimum after its settling time, m.
    pub paper_seat_after_settling: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct StudySection {
    pub table: String,
    pub no_suspension_stiffness: f64,
    pub cases: Vec<CaseResult>,
}

/// One GA run, as the report shows it.
#[derive(Debug, Clone, Serialize)]
pub struct GaRun {
    pub seed: u64,
    pub values: Vec<NamedValue>,
    pub objective: f64,
    pub violation: f64,
    pub feasible: bool,
    pub evaluations: usize,
    pub wall_time_s: f64,
    /// The compass search's best objective and the variables it ends on a bound of.
    pub check_objective: Option<f64>,
    pub check_at_bounds: Vec<String>,
    pub confirmed: Option<bool>,
}

impl GaRun {
    pub fn from_report(report: &OptimizeReport) -> GaRun {
        GaRun {
            seed: report.result.options.seed,
            values: report
                .result
                .variables
                .iter()
                .zip(&report.result.best_values)
                .map(|(variable, value)| NamedValue {
                    name: variable.name().to_string(),
                    value: *value,
                })
                .collect(),
            objective: report.result.best_objective,
            violation: report.result.best_violation,
            feasible: report.result.feasible,
            evaluations: report.result.evaluations,
            wall_time_s: report.wall_time_s,
            check_objective: report.check.as_ref().map(|check| check.best_objective),
            check_at_bounds: report
                .check
                .as_ref()
                .map(|check| check.at_bounds.clone())
                .unwrap_or_default(),
            confirmed: report.confirmed,
        }
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct GaSection {
    pub population: usize,
    pub generations: usize,
    pub runs: Vec<GaRun>,
    /// Our optimum (the best checked answer: the compass search's design where it beat its
    /// GA answer) simulated again as a study case, and its values.
    pub ours: CaseResult,
    pub ours_values: Vec<NamedValue>,
}

#[derive(Debug, Clone, Serialize)]
pub struct SpectrumEntry {
    pub title: String,
    pub text: String,
    pub image: String,
    pub report: SpectralReport,
}

#[derive(Debug, Clone, Serialize)]
pub struct HalfCarSection {
    pub road_class: String,
    pub travel_limit: f64,
    pub sag_limit: f64,
    pub table: String,
    pub cases: Vec<CaseResult>,
    pub run: GaRun,
    /// The design variables strictly inside their bounds at the checked optimum.
    pub interior: Vec<String>,
    pub study_table: String,
    pub study_cases: usize,
    pub rigid_worse: bool,
    /// The rank of the paper's optimum among the half-car's study cases by RMS (1 = worst).
    pub paper_rank: Option<usize>,
    pub spectrum: SpectrumEntry,
}

#[derive(Debug, Clone, Serialize)]
pub struct FlawsSection {
    pub baseline_pitch: f64,
    pub paper_pitch: f64,
    pub pitch_at_60: f64,
    pub baseline_rms: f64,
    pub no_suspension_rms: f64,
    pub random_amplitude: f64,
    pub sinusoid_amplitude: f64,
    pub paper_rms: f64,
    pub paper_a_w: f64,
}

#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    #[error("rendering the report template: {0}")]
    Template(#[from] minijinja::Error),
    #[error("embedding the figure {path}: {reason}")]
    Figure { path: String, reason: String },
}

/// `value` with `digits` decimals.
fn fixed(value: f64, digits: usize) -> String {
    format!("{value:.digits$}")
}

/// `text` (a path, a name: anything a user chose) as a Markdown code span that shows it
/// literally whatever it holds: fenced by more backticks than its longest run of them, padded
/// when it begins or ends with one, its control characters (line ends among them, which could
/// end the paragraph) shown as U+FFFD.
fn code(text: String) -> String {
    let text: String = text
        .chars()
        .map(|c| if c.is_control() { '\u{FFFD}' } else { c })
        .collect();
    let mut longest = 0;
    let mut run = 0;
    for c in text.chars() {
        run = if c == '`' { run + 1 } else { 0 };
        longest = longest.max(run);
    }
    let fence = "`".repeat(longest + 1);
    let padding = if text.starts_with('`') || text.ends_with('`') {
        " "
    } else {
        ""
    };
    format!("{fence}{padding}{text}{padding}{fence}")
}

/// `value` in its shortest form, as Rust's `{}` writes it (2 for 2.0).
fn plain(value: f64) -> String {
    format!("{value}")
}

/// `value` in exponent form with `digits` decimals.
fn exponent(value: f64, digits: usize) -> String {
    format!("{value:.digits$e}")
}

/// How far `ours` lies from `published`, as a signed percentage.
fn percent(ours: f64, published: f64) -> String {
    format!("{:+.2} %", 100.0 * (ours / published - 1.0))
}

fn environment() -> Result<Environment<'static>, minijinja::Error> {
    let mut environment = Environment::new();
    environment.set_keep_trailing_newline(true);
    environment.set_trim_blocks(true);
    environment.set_lstrip_blocks(true);
    // A misspelt field is an error, not an empty string in the report.
    environment.set_undefined_behavior(minijinja::UndefinedBehavior::Strict);
    environment.add_filter("fixed", fixed);
    environment.add_filter("exponent", exponent);
    environment.add_filter("plain", plain);
    environment.add_filter("code", code);
    environment.add_function("percent", percent);
    environment.add_template("report.md", MARKDOWN_TEMPLATE)?;
    environment.add_template("report.html", HTML_TEMPLATE)?;
    Ok(environment)
}

impl Report {
    /// The report as Markdown, the figures referred to by their file names.
    pub fn to_markdown(&self) -> Result<String, ReportError> {
        let environment = environment()?;
        Ok(environment
            .get_template("report.md")?
            .render(Value::from_serialize(self))?)
    }
}

/// The report as one self-contained HTML page, from its Markdown ([`Report::to_markdown`]):
/// each figure read from `figures` and embedded as a data URI.
pub fn html_page(markdown: &str, figures: &Path) -> Result<String, ReportError> {
    let body = markdown_to_html(markdown, figures)?;
    Ok(environment()?
        .get_template("report.html")?
        .render(minijinja::context! { body => body })?)
}

/// Markdown to HTML with tables; images become data URIs of the files under `figures`. Raw
/// HTML in the Markdown is shown as text, never passed through; an image is embedded only
/// when it names a PNG or SVG file of the report's own figures: a relative path of plain
/// names (letters, digits, `.`, `_`, `-`, none starting with `.`) to a regular file under
/// `figures`, never through a symbolic link.
pub fn markdown_to_html(markdown: &str, figures: &Path) -> Result<String, ReportError> {
    let mut events = Vec::new();
    for event in Parser::new_ext(markdown, Options::ENABLE_TABLES) {
        let event = match event {
            Event::Html(text) | Event::InlineHtml(text) => Event::Text(text),
            Event::Start(Tag::Image {
                link_type,
                dest_url,
                title,
                id,
            }) => {
                let path = own_figure(figures, &dest_url)?;
                let bytes = std::fs::read(&path).map_err(|error| ReportError::Figure {
                    path: path.display().to_string(),
                    reason: error.to_string(),
                })?;
                let mime = if dest_url.ends_with(".svg") {
                    "image/svg+xml"
                } else {
                    "image/png"
                };
                let data = base64::engine::general_purpose::STANDARD.encode(bytes);
                Event::Start(Tag::Image {
                    link_type,
                    dest_url: CowStr::from(format!("data:{mime};base64,{data}")),
                    title,
                    id,
                })
            }
            other => other,
        };
        events.push(event);
    }
    let mut body = String::new();
    html::push_html(&mut body, events.into_iter());
    Ok(body)
}

/// The file of a figure the report refers to as `reference`, if it is one of its own (see
/// [`markdown_to_html`]).
fn own_figure(figures: &Path, reference: &str) -> Result<std::path::PathBuf, ReportError> {
    let refused = |reason: &str| ReportError::Figure {
        path: reference.to_string(),
        reason: reason.to_string(),
    };
    let plain_name = |name: &str| {
        !name.is_empty()
            && !name.starts_with('.')
            && name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '.' | '_' | '-'))
    };
    if !reference.split('/').all(plain_name) {
        return Err(refused(
            "not one of the report's figures (a plain relative path)",
        ));
    }
    if !(reference.ends_with(".png") || reference.ends_with(".svg")) {
        return Err(refused("not a PNG or SVG figure"));
    }
    let mut path = figures.to_path_buf();
    for name in reference.split('/') {
        path.push(name);
        let metadata = std::fs::symlink_metadata(&path).map_err(|error| ReportError::Figure {
            path: path.display().to_string(),
            reason: error.to_string(),
        })?;
        if metadata.file_type().is_symlink() {
            return Err(refused("a symbolic link, not one of the report's figures"));
        }
    }
    if !std::fs::symlink_metadata(&path).is_ok_and(|metadata| metadata.is_file()) {
        return Err(refused("not a regular file"));
    }
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn user_strings_cannot_put_markup_or_files_into_the_page() {
        let folder = tempfile::tempdir().unwrap();
        std::fs::write(folder.path().join("a.png"), [0x89, b'P', b'N', b'G']).unwrap();
        let secret = folder.path().join("secret.txt");
        std::fs::write(&secret, "password").unwrap();
        // A file name that closes its code span and opens an image and script.
        let hostile =
            "x`<img src=x onerror=alert(1)>`![s](secret.txt)\n\n<script>alert(2)</script>.fmu";
        let markdown = format!("With the FMU {}: done.\n", code(hostile.to_string()));
        let html = markdown_to_html(&markdown, folder.path()).unwrap();
        assert!(!html.contains("<img"), "{html}");
        assert!(!html.contains("<script"), "{html}");
        assert!(
            html.contains("&lt;img src=x onerror=alert(1)&gt;"),
            "{html}"
        );
        // Raw HTML outside a code span is shown as text.
        let html =
            markdown_to_html("a <b onclick=x>b</b>\n\n<div>c</div>\n", folder.path()).unwrap();
        assert!(!html.contains("<b ") && !html.contains("<div>"), "{html}");
        // Only the report's own figures are embedded: no other file, no path out, no link.
        for reference in [
            "secret.txt",
            "../a.png",
            "/etc/passwd.png",
            ".hidden.png",
            "a%2Fb.png",
        ] {
            let error = markdown_to_html(&format!("![f]({reference})"), folder.path()).unwrap_err();
            assert!(error.to_string().contains("figure"), "{reference}: {error}");
        }
        #[cfg(unix)]
        {
            std::os::unix::fs::symlink(&secret, folder.path().join("link.png")).unwrap();
            let error = markdown_to_html("![f](link.png)", folder.path()).unwrap_err();
            assert!(error.to_string().contains("symbolic link"), "{error}");
        }
        assert!(markdown_to_html("![f](a.png)", folder.path()).is_ok());
    }

    #[test]
    fn a_code_span_holds_any_text() {
        assert_eq!(code("plain.fmu".into()), "`plain.fmu`");
        assert_eq!(code("a`b".into()), "``a`b``");
        assert_eq!(code("`x".into()), "`` `x ``");
        assert_eq!(code("a\nb".into()), "`a\u{FFFD}b`");
    }

    #[test]
    fn figures_are_embedded_and_tables_rendered() {
        let folder = tempfile::tempdir().unwrap();
        std::fs::write(folder.path().join("a.png"), [0x89, b'P', b'N', b'G']).unwrap();
        let html = markdown_to_html(
            "| x | y |\n|---|---|\n| 1 | 2 |\n\n![a](a.png)\n",
            folder.path(),
        )
        .unwrap();
        assert!(html.contains("<table>"), "{html}");
        assert!(
            html.contains("src=\"data:image/png;base64,iVBORw==\""),
            "{html}"
        );
        let missing = markdown_to_html("![b](b.png)", folder.path()).unwrap_err();
        assert!(missing.to_string().contains("b.png"), "{missing}");
    }

    #[test]
    fn number_filters() {
        assert_eq!(fixed(0.27288, 4), "0.2729");
        assert_eq!(exponent(1.0e6, 0), "1e6");
        assert_eq!(percent(0.27288, 0.2726), "+0.10 %");
    }
}
