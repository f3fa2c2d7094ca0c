//! Analysis of a model's outputs: the [`spectral`] analysis (filtering, the spectrum and
//! its Welch PSD, the weighted energy in bands, the peaks explained by the forcing or the
//! modes) and the [`modal`] analysis of a linear second-order system.

pub mod modal;
pub mod spectral;
