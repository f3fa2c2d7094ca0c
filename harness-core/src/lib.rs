//! A generic toolkit for whole-body vibration work on FMI 2.0 Co-Simulation FMUs and on
//! measured records. It knows no particular model: every model-specific fact (which output
//! to rate, the modes and forcing frequencies that explain a spectrum's peaks) enters through
//! its API as plain data.
//!
//! - [`fmu`]: importing an FMU (with the archive checks) and the master that steps it;
//! - [`record`]: acceleration records from CSV files; [`wav_record`]: from WAV files;
//!   [`record_source`]: either, read row by row;
//! - [`iso2631`]: the ISO 2631-1 frequency weightings and evaluation quantities;
//! - [`assessment`]: a one- to three-axis ISO 2631-1 assessment with its verdicts;
//! - [`signal`]: filters, spectra, Welch PSDs and peaks; [`spectral`] puts them together;
//! - [`modal`]: the modes of a linear second-order system M q'' + C q' + K q = f;
//! - [`optimize`]: the genetic algorithm; [`verification`]: the compass search that checks
//!   it; [`objective`]: an FMU output as the objective; [`design`]: the three together;
//! - [`plot`]: figures as PNG and SVG; [`output`]: result files written atomically;
//! - [`isolation`]: untrusted FMUs run in child processes;
//! - [`ssp`]: SSP 1.0 systems of FMUs; [`cosim`]: the master that runs them.

pub mod assessment;
pub mod cosim;
pub mod daily_exposure;
pub mod design;
pub mod exposure_report;
pub mod fmu;
pub mod iso2631;
pub mod isolation;
pub mod modal;
pub mod objective;
pub mod optimize;
pub mod output;
pub mod plot;
pub mod precision;
pub mod record;
pub mod record_figures;
pub mod record_layout;
pub mod record_source;
pub mod signal;
pub mod spectral;
pub mod ssp;
pub mod transmissibility;
pub mod verification;
pub mod wav_record;
