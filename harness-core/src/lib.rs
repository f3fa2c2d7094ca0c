//! A generic toolkit for whole-body vibration work on FMI 2.0 Co-Simulation FMUs and on
//! measured records. It knows no particular model: every model-specific fact (which output
//! to rate, the modes and forcing frequencies that explain a spectrum's peaks) enters through
//! its API as plain data.
//!
//! The modules, from the ground up (each uses only those above it in this list):
//!
//! - [`number_format`]: numbers written at the precision they carry;
//! - [`spreadsheet_text`]: text cells of CSV files that a spreadsheet cannot take for
//!   formulas;
//! - [`terminal_text`]: text from FMUs and SSP files with no terminal escape left in it;
//! - [`scratch_folder`]: temporary folders only their owner can enter;
//! - [`atomic_files`]: result files written beside their place and moved over it, one or a
//!   set together;
//! - [`plot`]: figures as PNG and SVG;
//! - [`signal`]: filters, spectra, Welch PSDs, one-third-octave bands and peaks;
//! - [`iso2631`]: the ISO 2631-1 frequency weightings and evaluation quantities;
//! - [`analysis`]: the spectral analysis that explains a spectrum's peaks by the forcing
//!   or the modes, and the modes of a linear second-order system M q'' + C q' + K q = f;
//! - [`record`]: acceleration records from CSV files and WAV exports, read row by row;
//! - [`assess`]: a one- to three-axis ISO 2631-1 assessment of records with its verdicts, a
//!   day of tasks, the seat's transmissibility, the figures and the HTML report;
//! - [`fmu`]: importing an FMU (with the archive checks), its instances, the session that
//!   runs one FMU and the run loop every master shares;
//! - [`cosim`]: SSP 1.0 systems of FMUs and the master that runs them;
//! - [`simulation`]: one interface to an FMU and to a system (the [`simulation::Simulation`]
//!   trait), and the child processes that run untrusted FMUs ([`simulation::sandbox`]);
//! - [`monitor`]: a shift watched live from a stream of samples: the running figures, the
//!   dose's projection to the shift's end, warnings, the saved state and the dashboard;
//! - [`optimize`]: the genetic algorithm, an output of a simulation as its objective, the
//!   compass search that checks it, and a design run from start to end.

pub mod analysis;
pub mod assess;
pub mod atomic_files;
pub mod cosim;
pub mod fmu;
pub mod iso2631;
pub mod monitor;
pub mod number_format;
pub mod optimize;
pub mod plot;
pub mod record;
pub mod scratch_folder;
pub mod signal;
pub mod simulation;
pub mod spreadsheet_text;
pub mod terminal_text;
