//! The paper's application of the harness: *Vibration Analysis at the Operator's Seat of a
//! Purple Onion Harvester* reproduced on the seat-harvester FMU. It knows that FMU's
//! variables and the paper's numbers; everything generic comes from `harness_core`.
//!
//! - [`published`]: the paper's numbers;
//! - [`model`]: the FMU's models as M, C, K (modes, forcing, static equilibrium);
//! - [`study`]: the section III cases, by key;
//! - [`reproduce`]: study, GA, spectra and half-car into one typed [`report::Report`];
//! - [`report`]: that report rendered to Markdown and to a self-contained HTML page.

pub mod calibration;
pub mod design_sensitivity;
pub mod expected_design;
pub mod expected_section;
pub mod full_vehicle_response;
pub mod guidance;
pub mod in_threads;
pub mod measurement_points;
pub mod model;
pub mod published;
pub mod report;
pub mod reproduce;
pub mod road_response;
pub mod semi_active;
pub mod sensitivity;
pub mod sentences;
pub mod study;
pub mod three_axes_section;
