//! `harness calibrate`: the model fitted to a field campaign's records, the paper's next
//! step ("to calibrate the simulation model and verify the correlation between the
//! theoretical predictions and real-world measurements").
//!
//! - [`campaign`]: the campaign file (`CAMPAIGN.toml`);
//! - [`records`]: each run's records read, put on one rate, aligned, bad samples marked;
//! - [`segments`]: the records' segment spectra;
//! - [`estimates`]: what they say whatever the road sample: transmissibility, band powers;
//! - [`objective`]: the model's misfit to them, the run's roughness profiled out;
//! - [`fit`]: the GA, Levenberg–Marquardt ([`least_squares`]) and the bootstrap;
//! - [`outcome`]: the fitted values, their intervals and correlations, the goodness of fit
//!   per run and axis, the time-domain confirmation, the parameter file; and the held-out
//!   runs' predictions ([`outcome::validate`]).

pub mod campaign;
pub mod estimates;
pub mod fit;
pub mod least_squares;
pub mod objective;
pub mod outcome;
pub mod records;
pub mod report;
pub mod segments;
