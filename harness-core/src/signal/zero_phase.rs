//! Zero-phase (forward-backward) filtering of a second-order-section cascade, the way
//! `scipy.signal.sosfiltfilt` does it with its defaults.
//!
//! Edge handling:
//!
//! 1. The record is extended at both ends by `3·(order + 1)` samples of its *odd* reflection
//!    about the end samples (`2·x[0] − x[k]` before the start, `2·x[n−1] − x[n−1−k]` after the
//!    end). This continues the local level and slope, so the filter does not see a step.
//! 2. The forward pass starts from the cascade's steady state for a constant input equal to
//!    the first extended sample; the backward pass likewise from the last forward output.
//! 3. The extension is cut off again, so the output has the input's length.
//!
//! The result has zero phase and the squared magnitude response of the filter.

use super::error::SignalError;
use super::sos::{cascade_steady_state, filter_cascade, SecondOrderSection};

/// Number of samples of odd reflection added at each end for a filter of `order`.
pub(crate) fn pad_length(order: usize) -> usize {
    3 * (order + 1)
}

/// Forward-backward filters `input` through `sections` (a filter of the given `order`).
///
/// Errors with [`SignalError::SignalTooShort`] unless `input` is longer than
/// [`pad_length`]`(order)`.
pub(crate) fn filtfilt(
    sections: &[SecondOrderSection],
    order: usize,
    input: &[f64],
) -> Result<Vec<f64>, SignalError> {
    let pad = pad_length(order);
    if input.len() <= pad {
        return Err(SignalError::SignalTooShort {
            len: input.len(),
            required: pad + 1,
        });
    }
    let extended = odd_extension(input, pad);
    let rest = cascade_steady_state(sections);

    let forward = filter_from_rest(sections, &rest, &extended);
    let mut backward_input = forward;
    backward_input.reverse();
    let mut output = filter_from_rest(sections, &rest, &backward_input);
    output.reverse();

    Ok(output[pad..output.len() - pad].to_vec())
}

/// Filters `input`, starting from the steady state for a constant input equal to `input[0]`.
fn filter_from_rest(sections: &[SecondOrderSection], rest: &[[f64; 2]], input: &[f64]) -> Vec<f64> {
    let first = input.first().copied().unwrap_or(0.0);
    let mut states: Vec<[f64; 2]> = rest.iter().map(|s| [s[0] * first, s[1] * first]).collect();
    filter_cascade(sections, &mut states, input)
}

/// `input` extended by `pad` samples of odd reflection at both ends (requires `input.len() > pad`).
fn odd_extension(input: &[f64], pad: usize) -> Vec<f64> {
    let n = input.len();
    let first = input[0];
    let last = input[n - 1];
    let mut extended = Vec::with_capacity(n + 2 * pad);
    extended.extend((1..=pad).rev().map(|k| 2.0 * first - input[k]));
    extended.extend_from_slice(input);
    extended.extend((1..=pad).map(|k| 2.0 * last - input[n - 1 - k]));
    extended
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn odd_extension_reflects_about_the_end_samples() {
        let extended = odd_extension(&[1.0, 2.0, 4.0, 7.0], 2);
        assert_eq!(extended, vec![-2.0, 0.0, 1.0, 2.0, 4.0, 7.0, 10.0, 12.0]);
    }
}
