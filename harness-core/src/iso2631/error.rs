//! The error type of the ISO 2631-1 evaluation.

use thiserror::Error;

use super::weighting::Weighting;
use crate::signal::InvalidSampleRate;

/// Why an ISO 2631-1 evaluation function refused its input.
///
/// Every public function of [`crate::iso2631`] reports bad input through this type instead of
/// panicking.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Iso2631Error {
    /// The sample rate is not a finite positive number.
    #[error("sample rate must be finite and positive, got {0} Hz")]
    InvalidSampleRate(f64),

    /// The sample rate is below the minimum of the digital weighting filter (twice the
    /// band-limiting low-pass corner f2, i.e. the Nyquist frequency must reach f2).
    #[error(
        "sample rate {sample_rate_hz} Hz is too low for weighting {weighting}: at least \
         {minimum_hz} Hz is needed (Nyquist frequency at or above the band limit f2)"
    )]
    SampleRateTooLow {
        /// The weighting asked for.
        weighting: Weighting,
        /// The sample rate given, Hz.
        sample_rate_hz: f64,
        /// The lowest accepted sample rate, Hz.
        minimum_hz: f64,
    },

    /// The record has no samples.
    #[error("record is empty")]
    EmptyRecord,

    /// A saved evaluation state does not fit the evaluation it was to continue.
    #[error("the saved evaluation does not fit this one: {0}")]
    StateMismatch(String),

    /// The record is shorter than one integration window of the running r.m.s.
    #[error(
        "record has {len} samples, at least {required} needed (one {integration_time_s} s \
         integration window)"
    )]
    RecordTooShort {
        /// Number of samples given.
        len: usize,
        /// Minimum number of samples needed.
        required: usize,
        /// The integration time of the running r.m.s., s.
        integration_time_s: f64,
    },

    /// An input sample is NaN or infinite.
    #[error("sample {index} is not finite ({value})")]
    NonFiniteSample {
        /// Position of the first offending sample.
        index: usize,
        /// Its value.
        value: f64,
    },

    /// An input sample is larger than [`MAX_SAMPLE_MAGNITUDE`].
    #[error(
        "sample {index} is {value:e}, beyond the magnitude of {MAX_SAMPLE_MAGNITUDE:e} whose \
         fourth power the VDV can hold"
    )]
    SampleTooLarge {
        /// Position of the first offending sample.
        index: usize,
        /// Its value.
        value: f64,
    },

    /// The running-r.m.s. integration time is not a finite positive number.
    #[error("integration time must be finite and positive, got {0} s")]
    InvalidIntegrationTime(f64),

    /// A frequency-weighting name that is none of wb, wc, wd, we, wf, wj, wk.
    #[error("unknown frequency weighting {0:?}; expected one of wb, wc, wd, we, wf, wj, wk")]
    UnknownWeighting(String),

    /// An axis name that is none of x, y, z.
    #[error("unknown axis {0:?}; expected x, y or z")]
    UnknownAxis(String),

    /// A magnitude (acceleration, dose value, duration, factor) that is negative or not
    /// finite.
    #[error("{quantity} must be finite and non-negative, got {value}")]
    InvalidValue {
        /// What the value is.
        quantity: &'static str,
        /// The value given.
        value: f64,
    },

    /// A daily exposure duration outside the range the assessment is defined for.
    #[error("daily exposure of {hours} h is outside [{min_hours}, {max_hours}] h")]
    ExposureDurationOutOfRange {
        /// The duration given, h.
        hours: f64,
        /// Shortest accepted duration, h.
        min_hours: f64,
        /// Longest accepted duration, h.
        max_hours: f64,
    },

    /// The three axes of a tri-axial record have different numbers of samples.
    #[error("axis records differ in length: x {x}, y {y}, z {z} samples")]
    AxisLengthMismatch {
        /// Samples of the x axis.
        x: usize,
        /// Samples of the y axis.
        y: usize,
        /// Samples of the z axis.
        z: usize,
    },
}

impl From<InvalidSampleRate> for Iso2631Error {
    fn from(InvalidSampleRate(rate): InvalidSampleRate) -> Self {
        Iso2631Error::InvalidSampleRate(rate)
    }
}

/// The largest magnitude of a sample that is evaluated: its fourth power (in the VDV), summed
/// over any record, stays finite.
pub const MAX_SAMPLE_MAGNITUDE: f64 = 1e60;

/// Checks that every sample is finite and at most [`MAX_SAMPLE_MAGNITUDE`].
pub(crate) fn check_finite(samples: &[f64]) -> Result<(), Iso2631Error> {
    match samples.iter().position(|x| !sample_is_usable(*x)) {
        Some(index) => Err(unusable_sample(index, samples[index])),
        None => Ok(()),
    }
}

/// Whether a sample can be evaluated: finite and at most [`MAX_SAMPLE_MAGNITUDE`].
#[inline]
pub(crate) fn sample_is_usable(value: f64) -> bool {
    value.abs() <= MAX_SAMPLE_MAGNITUDE
}

/// The error of sample `index`, `value`, which is not usable.
pub(crate) fn unusable_sample(index: usize, value: f64) -> Iso2631Error {
    if value.is_finite() {
        Iso2631Error::SampleTooLarge { index, value }
    } else {
        Iso2631Error::NonFiniteSample { index, value }
    }
}

/// Checks that a magnitude is finite and non-negative and returns it.
pub(crate) fn check_magnitude(quantity: &'static str, value: f64) -> Result<f64, Iso2631Error> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(Iso2631Error::InvalidValue { quantity, value })
    }
}
