//! Analysis of a model's outputs: the [`spectral`] analysis (filtering, the spectrum and
//! its Welch PSD, the weighted energy in bands, the peaks explained by the forcing or the
//! modes), the [`modal`] analysis of a linear second-order system, and the [`confidence`]
//! interval of a mean over independent runs.

pub mod confidence;
pub mod modal;
pub mod spectral;
