//! One axis evaluated sample by sample, in constant memory: the weighting is a causal
//! filter and every quantity of an [`AxisSummary`] is a running sum, a running maximum or a
//! window of one integration time, so a record of any length can be rated as it is read.
//!
//! The sums run in the order of the samples, exactly as the functions of `metrics` sum a
//! record held in memory, so both give the same numbers, bit for bit
//! ([`super::evaluate_axis_with`] is this accumulator fed from a slice).

use super::error::{check_magnitude, Iso2631Error};
use super::filter::{WeightingFilter, WeightingStream};
use super::metrics::{
    check_length, mtvv_ratio, vdv_ratio, window_samples, CREST_FACTOR_THRESHOLD,
    MTVV_RATIO_THRESHOLD, VDV_RATIO_THRESHOLD,
};
use super::summary::{AxisSummary, EvaluationOptions};
use super::weighting::Weighting;
use serde::{Deserialize, Serialize};

/// The running evaluation of one axis.
pub struct AxisAccumulator {
    weighting: Weighting,
    sample_rate_hz: f64,
    integration_time_s: f64,
    settling_s: f64,
    stream: WeightingStream,
    /// Subtracted from every sample before weighting (the record's mean, or 0).
    offset: f64,
    /// Samples left out at the start (the settling time).
    skip: usize,
    /// Samples pushed so far, the skipped ones included.
    pushed: usize,
    /// Samples evaluated (after the settling time).
    evaluated: usize,
    /// Sums of the evaluated samples less `offset`, and of their squares: the mean and the
    /// r.m.s. about it (`offset` near the mean keeps the difference of the two exact).
    unweighted_sum: f64,
    unweighted_squares: f64,
    weighted_squares: f64,
    weighted_fourth_powers: f64,
    peak: f64,
    /// The last window's squared weighted samples, sample `k` at `k % window`.
    window: Vec<f64>,
    window_sum: f64,
    mtvv: f64,
    /// What the last sample pushed gave, when it was evaluated.
    latest: Option<WeightedSample>,
}

/// One evaluated sample: its weighted value and, once a whole integration window has
/// passed, the running r.m.s. ending with it (ISO 2631-1 eq. (2)), m/s².
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightedSample {
    pub weighted: f64,
    pub running_rms: Option<f64>,
}

impl AxisAccumulator {
    /// An accumulator for weighting `w` at `sample_rate_hz` with `options`; `offset` is
    /// subtracted from every sample before weighting (the record's mean when
    /// `options.remove_mean`; pass 0 otherwise).
    ///
    /// # Errors
    /// As [`WeightingFilter::new`], [`Iso2631Error::InvalidIntegrationTime`], and
    /// [`Iso2631Error::InvalidValue`] for a bad settling time.
    pub fn new(
        w: Weighting,
        sample_rate_hz: f64,
        options: &EvaluationOptions,
        offset: f64,
    ) -> Result<AxisAccumulator, Iso2631Error> {
        let filter = WeightingFilter::new(w, sample_rate_hz)?;
        let window = window_samples(sample_rate_hz, options.integration_time_s)?;
        let settling_s = check_magnitude("settling time", options.settling_s)?;
        // Saturates for absurd settling times; `finish` then refuses the record as short.
        let skip = (settling_s * sample_rate_hz).round() as usize;
        if window > MAX_WINDOW_SAMPLES {
            return Err(Iso2631Error::InvalidIntegrationTime(
                options.integration_time_s,
            ));
        }
        Ok(AxisAccumulator {
            weighting: w,
            sample_rate_hz,
            integration_time_s: options.integration_time_s,
            settling_s,
            stream: filter.stream(),
            offset,
            skip,
            pushed: 0,
            evaluated: 0,
            unweighted_sum: 0.0,
            unweighted_squares: 0.0,
            weighted_squares: 0.0,
            weighted_fourth_powers: 0.0,
            peak: 0.0,
            window: vec![0.0; window],
            window_sum: 0.0,
            mtvv: 0.0,
            latest: None,
        })
    }

    /// Takes the next sample.
    ///
    /// # Errors
    /// [`Iso2631Error::NonFiniteSample`] for a non-finite sample (its index in the record),
    /// or a weighted value that overflowed (its index after the settling time).
    pub fn push(&mut self, sample: f64) -> Result<(), Iso2631Error> {
        if !sample.is_finite() {
            return Err(Iso2631Error::NonFiniteSample {
                index: self.pushed,
                value: sample,
            });
        }
        self.pushed += 1;
        self.latest = None;
        let weighted = self.stream.process(sample - self.offset);
        if self.pushed <= self.skip {
            return Ok(());
        }
        if !weighted.is_finite() {
            return Err(Iso2631Error::NonFiniteSample {
                index: self.evaluated,
                value: weighted,
            });
        }
        let square = weighted * weighted;
        let centred = sample - self.offset;
        self.unweighted_sum += centred;
        self.unweighted_squares += centred * centred;
        self.weighted_squares += square;
        self.weighted_fourth_powers += square * square;
        self.peak = self.peak.max(weighted.abs());

        // The running r.m.s. over the last `window` samples (ISO 2631-1 eq. (2)), summed as
        // `metrics::running_rms` sums: in order up to the first full window, then by adding
        // the newest square and taking off the oldest, re-summed whenever the window starts
        // on a multiple of its length so that rounding cannot accumulate.
        let end = self.evaluated;
        let length = self.window.len();
        let slot = end % length;
        let oldest = std::mem::replace(&mut self.window[slot], square);
        self.evaluated += 1;
        if end + 1 < length {
            self.window_sum += square;
            self.latest = Some(WeightedSample {
                weighted,
                running_rms: None,
            });
            return Ok(());
        }
        if end + 1 == length {
            self.window_sum += square;
        } else if (end + 1 - length).is_multiple_of(length) {
            self.window_sum = self.window.iter().sum();
        } else {
            self.window_sum += square - oldest;
        }
        let running = (self.window_sum.max(0.0) / length as f64).sqrt();
        self.mtvv = self.mtvv.max(running);
        self.latest = Some(WeightedSample {
            weighted,
            running_rms: Some(running),
        });
        Ok(())
    }

    /// Everything the evaluation has gathered, to be carried on later by
    /// [`AxisAccumulator::resume`] with the same numbers, bit for bit, as if it had never
    /// stopped.
    pub fn state(&self) -> AccumulatorState {
        AccumulatorState {
            offset: self.offset,
            filter: self.stream.state().to_vec(),
            pushed: self.pushed,
            evaluated: self.evaluated,
            unweighted_sum: self.unweighted_sum,
            unweighted_squares: self.unweighted_squares,
            weighted_squares: self.weighted_squares,
            weighted_fourth_powers: self.weighted_fourth_powers,
            peak: self.peak,
            window: self.window.clone(),
            window_sum: self.window_sum,
            mtvv: self.mtvv,
        }
    }

    /// An accumulator as [`AxisAccumulator::new`] makes it for `w`, `sample_rate_hz` and
    /// `options`, carried on from `state`.
    ///
    /// # Errors
    /// As [`AxisAccumulator::new`], and [`Iso2631Error::StateMismatch`] for a state whose
    /// filter or window does not fit these settings or which holds a value no evaluation
    /// gives (a count backwards, a non-finite or negative sum).
    pub fn resume(
        w: Weighting,
        sample_rate_hz: f64,
        options: &EvaluationOptions,
        state: &AccumulatorState,
    ) -> Result<AxisAccumulator, Iso2631Error> {
        let mut accumulator = AxisAccumulator::new(w, sample_rate_hz, options, state.offset)?;
        let mismatch = |what: &str| Err(Iso2631Error::StateMismatch(what.to_string()));
        if !state.offset.is_finite() {
            return mismatch("its offset is not a number");
        }
        if !accumulator.stream.set_state(&state.filter) {
            return mismatch(
                "its weighting filter has another order, or a value that is not finite",
            );
        }
        if state.window.len() != accumulator.window.len() {
            return mismatch(&format!(
                "its running r.m.s. window holds {} samples, these settings {}",
                state.window.len(),
                accumulator.window.len()
            ));
        }
        let sums = [
            state.unweighted_squares,
            state.weighted_squares,
            state.weighted_fourth_powers,
            state.peak,
            state.mtvv,
        ];
        if sums
            .iter()
            .any(|value| !(value.is_finite() && *value >= 0.0))
            || !state.unweighted_sum.is_finite()
            || !state.window_sum.is_finite()
            || state
                .window
                .iter()
                .any(|value| !(value.is_finite() && *value >= 0.0))
        {
            return mismatch("a sum is negative or not finite");
        }
        if state.evaluated > state.pushed {
            return mismatch("it evaluated more samples than it took");
        }
        accumulator.pushed = state.pushed;
        accumulator.evaluated = state.evaluated;
        accumulator.unweighted_sum = state.unweighted_sum;
        accumulator.unweighted_squares = state.unweighted_squares;
        accumulator.weighted_squares = state.weighted_squares;
        accumulator.weighted_fourth_powers = state.weighted_fourth_powers;
        accumulator.peak = state.peak;
        accumulator.window.copy_from_slice(&state.window);
        accumulator.window_sum = state.window_sum;
        accumulator.mtvv = state.mtvv;
        Ok(accumulator)
    }

    /// The samples taken so far, the settling ones included.
    pub fn pushed(&self) -> usize {
        self.pushed
    }

    /// The weighted value and running r.m.s. of the last sample pushed, `None` while the
    /// settling time lasts.
    pub fn latest(&self) -> Option<WeightedSample> {
        self.latest
    }

    /// The sample rate, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }

    /// The samples left out at the start (the settling time).
    pub fn settling_samples(&self) -> usize {
        self.skip
    }

    /// The summary of the samples pushed.
    ///
    /// # Errors
    /// [`Iso2631Error::EmptyRecord`] if none was pushed, [`Iso2631Error::RecordTooShort`] if
    /// fewer than one integration window remain after the settling time.
    pub fn finish(&self) -> Result<AxisSummary, Iso2631Error> {
        if self.pushed == 0 {
            return Err(Iso2631Error::EmptyRecord);
        }
        check_length(self.evaluated, self.window.len(), self.integration_time_s)?;
        let count = self.evaluated as f64;
        let duration_s = count / self.sample_rate_hz;
        let a_w = (self.weighted_squares / count).sqrt();
        let vdv = (self.weighted_fourth_powers / self.sample_rate_hz).powf(0.25);
        let crest = (a_w > 0.0).then(|| self.peak / a_w);
        let centred_mean = self.unweighted_sum / count;
        let rms = (self.unweighted_squares / count - centred_mean * centred_mean)
            .max(0.0)
            .sqrt();
        let m_ratio = mtvv_ratio(self.mtvv, a_w);
        let v_ratio = vdv_ratio(vdv, a_w, duration_s);
        Ok(AxisSummary {
            weighting: self.weighting,
            sample_rate_hz: self.sample_rate_hz,
            samples: self.evaluated,
            duration_s,
            settling_s: self.settling_s,
            integration_time_s: self.integration_time_s,
            mean: self.offset + centred_mean,
            rms,
            a_w,
            mtvv: self.mtvv,
            vdv,
            peak: self.peak,
            crest_factor: crest,
            mtvv_ratio: m_ratio,
            vdv_ratio: v_ratio,
            crest_factor_exceeded: crest.is_some_and(|c| c > CREST_FACTOR_THRESHOLD),
            mtvv_ratio_exceeded: m_ratio.is_some_and(|r| r > MTVV_RATIO_THRESHOLD),
            vdv_ratio_exceeded: v_ratio.is_some_and(|r| r > VDV_RATIO_THRESHOLD),
        })
    }
}

/// What an [`AxisAccumulator`] has gathered ([`AxisAccumulator::state`]); its settings
/// (weighting, rate, options) are not in it: they are given again to resume.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AccumulatorState {
    pub offset: f64,
    pub filter: Vec<[f64; 2]>,
    pub pushed: usize,
    pub evaluated: usize,
    pub unweighted_sum: f64,
    pub unweighted_squares: f64,
    pub weighted_squares: f64,
    pub weighted_fourth_powers: f64,
    pub peak: f64,
    pub window: Vec<f64>,
    pub window_sum: f64,
    pub mtvv: f64,
}

/// The longest integration window held, in samples (an hour at 10 kHz): the window is the
/// accumulator's only memory that grows with the settings.
const MAX_WINDOW_SAMPLES: usize = 36_000_000;

#[cfg(test)]
mod tests {
    use super::*;

    fn signal(count: usize) -> Vec<f64> {
        (0..count)
            .map(|k| {
                let t = k as f64 / 400.0;
                9.81 + 0.7 * (2.0 * std::f64::consts::PI * 2.3 * t).sin() + 0.2 * (41.0 * t).cos()
            })
            .collect()
    }

    #[test]
    fn a_resumed_evaluation_gives_the_same_bits_as_one_that_never_stopped() {
        let samples = signal(4000);
        let options = EvaluationOptions {
            settling_s: 0.5,
            ..EvaluationOptions::default()
        };
        let offset = options.offset_of(&samples, 400.0);
        let mut whole = AxisAccumulator::new(Weighting::Wk, 400.0, &options, offset).unwrap();
        for &sample in &samples {
            whole.push(sample).unwrap();
        }
        // Stopped at a point that is neither a window's end nor the settling time's.
        let mut first = AxisAccumulator::new(Weighting::Wk, 400.0, &options, offset).unwrap();
        for &sample in &samples[..1733] {
            first.push(sample).unwrap();
        }
        let saved = serde_json::to_string(&first.state()).unwrap();
        let state: AccumulatorState = serde_json::from_str(&saved).unwrap();
        let mut resumed = AxisAccumulator::resume(Weighting::Wk, 400.0, &options, &state).unwrap();
        for &sample in &samples[1733..] {
            resumed.push(sample).unwrap();
        }
        assert_eq!(resumed.finish().unwrap(), whole.finish().unwrap());
    }

    #[test]
    fn a_state_of_other_settings_is_refused() {
        let options = EvaluationOptions::default();
        let mut accumulator = AxisAccumulator::new(Weighting::Wd, 400.0, &options, 0.0).unwrap();
        for sample in signal(500) {
            accumulator.push(sample).unwrap();
        }
        let state = accumulator.state();
        let other_rate = AxisAccumulator::resume(Weighting::Wd, 500.0, &options, &state);
        assert!(matches!(other_rate, Err(Iso2631Error::StateMismatch(_))));
        let mut broken = state.clone();
        broken.weighted_squares = -1.0;
        let refused = AxisAccumulator::resume(Weighting::Wd, 400.0, &options, &broken);
        assert!(matches!(refused, Err(Iso2631Error::StateMismatch(_))));
    }
}
