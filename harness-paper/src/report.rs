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
    /// The semi-active seat, when the reproduction had its system.
    pub semi_active: Option<crate::semi_active::SemiActiveSection>,
    pub flaws: FlawsSection,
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
    pub best: GaRun,
    /// Whether the best design beats the paper's point by more than 0.01 %.
    pub beats_paper: bool,
    pub all_at_corner: bool,
    pub all_confirmed: bool,
    /// The best design simulated again as a study case.
    pub ours: CaseResult,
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

/// Markdown to HTML with tables; images become data URIs of the files under `figures`.
pub fn markdown_to_html(markdown: &str, figures: &Path) -> Result<String, ReportError> {
    let mut events = Vec::new();
    for event in Parser::new_ext(markdown, Options::ENABLE_TABLES) {
        let event = match event {
            Event::Start(Tag::Image {
                link_type,
                dest_url,
                title,
                id,
            }) => {
                let path = figures.join(dest_url.as_ref());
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

#[cfg(test)]
mod tests {
    use super::*;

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
