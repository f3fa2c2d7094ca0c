//! The error type of the signal analysis.

use thiserror::Error;

/// Why a signal-analysis function refused its input.
///
/// Every public function of [`crate::signal`] reports bad input through this type instead of
/// panicking.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SignalError {
    /// The sample rate is not a finite positive number.
    #[error("sample rate must be finite and positive, got {0} Hz")]
    InvalidSampleRate(f64),

    /// A filter order of zero was asked for.
    #[error("filter order must be at least 1")]
    ZeroOrder,

    /// The cut-off frequency is not strictly between 0 and the Nyquist frequency.
    #[error("cut-off frequency must lie in (0, {nyquist_hz}) Hz, got {cutoff_hz} Hz")]
    InvalidCutoff {
        /// The requested cut-off frequency in Hz.
        cutoff_hz: f64,
        /// Half the sample rate in Hz.
        nyquist_hz: f64,
    },

    /// The record has fewer samples than the operation needs.
    #[error("signal has {len} samples, at least {required} needed")]
    SignalTooShort {
        /// Number of samples given.
        len: usize,
        /// Minimum number of samples needed.
        required: usize,
    },

    /// The Welch segment length is below 2 samples.
    #[error("segment length must be at least 2 samples, got {0}")]
    InvalidSegmentLength(usize),

    /// A frequency axis and its values differ in length.
    #[error("{frequencies} frequencies but {values} spectrum values")]
    LengthMismatch {
        /// Length of the frequency axis.
        frequencies: usize,
        /// Length of the values.
        values: usize,
    },

    /// A frequency band whose edges are not finite, negative or not increasing.
    #[error("frequency band [{low_hz}, {high_hz}] Hz must be finite with 0 <= low < high")]
    InvalidBand {
        /// Lower band edge in Hz.
        low_hz: f64,
        /// Upper band edge in Hz.
        high_hz: f64,
    },

    /// A peak threshold outside [0, 1].
    #[error("relative peak threshold must lie in [0, 1], got {0}")]
    InvalidThreshold(f64),

    /// A negative or non-finite minimum peak separation.
    #[error("minimum peak separation must be finite and non-negative, got {0} Hz")]
    InvalidSeparation(f64),

    /// The frequency axis is not strictly increasing and finite.
    #[error("frequencies must be finite and strictly increasing")]
    UnorderedFrequencies,

    /// The real-input FFT refused its buffers (a length mismatch; not expected).
    #[error("FFT failed: {0}")]
    Transform(String),

    /// The spectrum has no positive, finite total energy to share out.
    #[error("spectrum has no positive finite total energy (total = {0})")]
    NoEnergy(f64),
}

/// A sample rate that is not a finite positive number; each module's error type takes it in
/// as its own `InvalidSampleRate` variant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct InvalidSampleRate(pub f64);

impl From<InvalidSampleRate> for SignalError {
    fn from(InvalidSampleRate(rate): InvalidSampleRate) -> Self {
        SignalError::InvalidSampleRate(rate)
    }
}

/// Checks that a sample rate is finite and positive (the one check for every module).
pub(crate) fn check_sample_rate(sample_rate_hz: f64) -> Result<(), InvalidSampleRate> {
    if sample_rate_hz.is_finite() && sample_rate_hz > 0.0 {
        Ok(())
    } else {
        Err(InvalidSampleRate(sample_rate_hz))
    }
}
