//! The evaluation quantities of ISO 2631-1:1997 clause 6, computed on a frequency-weighted
//! acceleration signal sampled at a fixed rate: r.m.s. (eq. (1)), running r.m.s. (eq. (2))
//! and its maximum, the MTVV (eq. (4)), the vibration dose value (eq. (5)) and the crest
//! factor (6.2.1).
//!
//! Integrals become sums over the samples (rectangle rule, `dt = 1/fs`).

use super::error::{check_finite, Iso2631Error};
use crate::signal::check_sample_rate;

/// The integration time of the running r.m.s. recommended by ISO 2631-1 6.3.1 ("slow"), s.
pub const DEFAULT_INTEGRATION_TIME_S: f64 = 1.0;

/// ISO 2631-1 6.2.1: above this crest factor the basic (r.m.s.) method may underestimate.
pub const CREST_FACTOR_THRESHOLD: f64 = 9.0;

/// ISO 2631-1 6.3.3, eq. (6): above this `MTVV / a_w` the additional methods are needed.
pub const MTVV_RATIO_THRESHOLD: f64 = 1.5;

/// ISO 2631-1 6.3.3, eq. (7): above this `VDV / (a_w·T^¼)` the additional methods are needed.
pub const VDV_RATIO_THRESHOLD: f64 = 1.75;

/// Root-mean-square value `[ (1/T) ∫ a²(t) dt ]^½` (ISO 2631-1 eq. (1) when `a` is weighted).
///
/// # Errors
/// [`Iso2631Error::EmptyRecord`], [`Iso2631Error::NonFiniteSample`].
pub fn rms(samples: &[f64]) -> Result<f64, Iso2631Error> {
    check_record(samples)?;
    Ok(crate::signal::root_mean_square(samples))
}

/// The number of samples in one integration window of `integration_time_s` at
/// `sample_rate_hz`, `round(τ·fs)` but at least one.
///
/// # Errors
/// [`Iso2631Error::InvalidSampleRate`], [`Iso2631Error::InvalidIntegrationTime`].
pub fn window_samples(sample_rate_hz: f64, integration_time_s: f64) -> Result<usize, Iso2631Error> {
    check_sample_rate(sample_rate_hz)?;
    if !(integration_time_s.is_finite() && integration_time_s > 0.0) {
        return Err(Iso2631Error::InvalidIntegrationTime(integration_time_s));
    }
    // `as` saturates for absurdly long windows; the record-length check then refuses them.
    Ok(((integration_time_s * sample_rate_hz).round() as usize).max(1))
}

/// Running r.m.s. with linear integration over the past `τ = integration_time_s`
/// (ISO 2631-1 eq. (2)): `a_w(t0) = [ (1/τ) ∫_{t0-τ}^{t0} a_w²(t) dt ]^½`.
///
/// Evaluated at every sample `t0` from the end of the first full window to the end of the
/// record (`len - N + 1` values for a window of `N` = [`window_samples`] samples); no value is
/// given for a window reaching before the start of the record.
///
/// # Errors
/// [`Iso2631Error::InvalidSampleRate`], [`Iso2631Error::InvalidIntegrationTime`],
/// [`Iso2631Error::EmptyRecord`], [`Iso2631Error::NonFiniteSample`], and
/// [`Iso2631Error::RecordTooShort`] when the record is shorter than one window.
pub fn running_rms(
    weighted: &[f64],
    sample_rate_hz: f64,
    integration_time_s: f64,
) -> Result<Vec<f64>, Iso2631Error> {
    let window = window_samples(sample_rate_hz, integration_time_s)?;
    check_record(weighted)?;
    check_length(weighted.len(), window, integration_time_s)?;
    let squares: Vec<f64> = weighted.iter().map(|a| a * a).collect();
    let mut sum: f64 = squares[..window].iter().sum();
    let mut values = Vec::with_capacity(squares.len() - window + 1);
    values.push((sum / window as f64).sqrt());
    for end in window..squares.len() {
        let start = end + 1 - window;
        if start % window == 0 {
            // Re-sum once per window length so that rounding cannot accumulate over long
            // records; the cost stays linear.
            sum = squares[start..=end].iter().sum();
        } else {
            sum += squares[end] - squares[start - 1];
        }
        values.push((sum.max(0.0) / window as f64).sqrt());
    }
    Ok(values)
}

/// Maximum transient vibration value, the highest running r.m.s. (ISO 2631-1 eq. (4)),
/// with integration time `integration_time_s` (1 s recommended).
///
/// # Errors
/// As [`running_rms`].
pub fn mtvv(
    weighted: &[f64],
    sample_rate_hz: f64,
    integration_time_s: f64,
) -> Result<f64, Iso2631Error> {
    Ok(running_rms(weighted, sample_rate_hz, integration_time_s)?
        .into_iter()
        .fold(0.0, f64::max))
}

/// Vibration dose value `[ ∫_0^T a_w⁴(t) dt ]^¼` in m/s^1.75 (ISO 2631-1 eq. (5)).
///
/// # Errors
/// [`Iso2631Error::InvalidSampleRate`], [`Iso2631Error::EmptyRecord`],
/// [`Iso2631Error::NonFiniteSample`].
pub fn vdv(weighted: &[f64], sample_rate_hz: f64) -> Result<f64, Iso2631Error> {
    check_sample_rate(sample_rate_hz)?;
    check_record(weighted)?;
    let fourth: f64 = weighted.iter().map(|a| (a * a) * (a * a)).sum();
    Ok((fourth / sample_rate_hz).powf(0.25))
}

/// The largest magnitude `max |a(t)|` of a record.
///
/// # Errors
/// [`Iso2631Error::EmptyRecord`], [`Iso2631Error::NonFiniteSample`].
pub fn peak(samples: &[f64]) -> Result<f64, Iso2631Error> {
    check_record(samples)?;
    Ok(crate::signal::peak_magnitude(samples))
}

/// Crest factor, `max |a_w(t)| / a_w` (ISO 2631-1 6.2.1); `None` for an all-zero record,
/// whose ratio is undefined.
///
/// # Errors
/// [`Iso2631Error::EmptyRecord`], [`Iso2631Error::NonFiniteSample`].
pub fn crest_factor(weighted: &[f64]) -> Result<Option<f64>, Iso2631Error> {
    let rms_value = rms(weighted)?;
    let peak_value = peak(weighted)?;
    Ok((rms_value > 0.0).then(|| peak_value / rms_value))
}

/// `MTVV / a_w` (ISO 2631-1 eq. (6)); `None` when `a_w = 0`.
pub fn mtvv_ratio(mtvv: f64, a_w: f64) -> Option<f64> {
    (a_w > 0.0).then(|| mtvv / a_w)
}

/// `VDV / (a_w·T^¼)` for a record of `duration_s` seconds (ISO 2631-1 eq. (7)); `None` when
/// `a_w = 0` or the duration is not positive.
pub fn vdv_ratio(vdv: f64, a_w: f64, duration_s: f64) -> Option<f64> {
    (a_w > 0.0 && duration_s > 0.0).then(|| vdv / (a_w * duration_s.powf(0.25)))
}

fn check_record(samples: &[f64]) -> Result<(), Iso2631Error> {
    if samples.is_empty() {
        return Err(Iso2631Error::EmptyRecord);
    }
    check_finite(samples)
}

pub(crate) fn check_length(
    len: usize,
    window: usize,
    integration_time_s: f64,
) -> Result<(), Iso2631Error> {
    if len < window {
        Err(Iso2631Error::RecordTooShort {
            len,
            required: window,
            integration_time_s,
        })
    } else {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::SQRT_2;

    use crate::iso2631::reference::sine;

    #[test]
    fn rms_of_a_sine_over_whole_periods_is_amplitude_over_root_two() {
        let x = sine(2.0, 5.0, 500.0, 3.0);
        assert!((rms(&x).unwrap() - 2.0 / SQRT_2).abs() < 1e-12);
    }

    /// VDV of A·sin(2πft) over T seconds (whole periods): ∫ sin⁴ = 3T/8, so
    /// VDV = A·(3T/8)^¼. With fs a multiple of 4f the sampled sum is exact as well.
    #[test]
    fn vdv_of_a_sine_has_its_closed_form() {
        for (a, f, seconds) in [(1.0, 4.0, 10.0), (0.7, 12.5, 32.0), (3.0, 1.0, 60.0)] {
            let x = sine(a, f, 500.0, seconds);
            let expected = a * (3.0 * seconds / 8.0f64).powf(0.25);
            let got = vdv(&x, 500.0).unwrap();
            assert!((got / expected - 1.0).abs() < 1e-12, "{got} vs {expected}");
        }
    }

    /// Over whole periods per window, every running r.m.s. value of a constant-amplitude sine
    /// equals its overall r.m.s., and so does the MTVV.
    #[test]
    fn running_rms_of_a_steady_sine_is_flat_at_its_rms() {
        let x = sine(1.5, 4.0, 500.0, 12.0);
        let running = running_rms(&x, 500.0, 1.0).unwrap();
        assert_eq!(running.len(), x.len() - 500 + 1);
        let expected = 1.5 / SQRT_2;
        for v in &running {
            assert!((v - expected).abs() < 1e-12, "{v}");
        }
        assert!((mtvv(&x, 500.0, 1.0).unwrap() - expected).abs() < 1e-12);
    }

    /// A 0.5 s burst of whole sine periods in silence: the 1 s window that holds the whole
    /// burst gives sqrt(0.5/1)·A/√2, the MTVV.
    #[test]
    fn mtvv_of_a_short_burst() {
        let fs = 500.0;
        let mut x = vec![0.0; 5000];
        let burst = sine(2.0, 10.0, fs, 0.5);
        x[2000..2000 + burst.len()].copy_from_slice(&burst);
        let expected = (0.5f64).sqrt() * 2.0 / SQRT_2;
        assert!((mtvv(&x, fs, 1.0).unwrap() - expected).abs() < 1e-12);
        // A 0.25 s integration time holds only half the burst at a time.
        let short = mtvv(&x, fs, 0.25).unwrap();
        assert!((short - 2.0 / SQRT_2).abs() < 1e-9, "{short}");
        // A rectangular pulse of height c and 0.2 s in a 1 s window: c·sqrt(0.2).
        let mut pulse = vec![0.0; 2000];
        pulse[700..800].iter_mut().for_each(|v| *v = 3.0);
        assert!((mtvv(&pulse, fs, 1.0).unwrap() - 3.0 * 0.2f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn running_rms_stays_exact_on_long_records() {
        // 1 hour at 500 Hz of a large offset-free sine: the re-summing keeps it exact.
        let x = sine(1000.0, 2.0, 500.0, 3600.0);
        let running = running_rms(&x, 500.0, 1.0).unwrap();
        let expected = 1000.0 / SQRT_2;
        let last = *running.last().unwrap();
        assert!((last / expected - 1.0).abs() < 1e-12, "{last}");
    }

    #[test]
    fn crest_factor_of_a_sine_is_root_two() {
        // 100 samples per period: the peaks are sampled exactly.
        let x = sine(0.8, 5.0, 500.0, 4.0);
        let cf = crest_factor(&x).unwrap().unwrap();
        assert!((cf - SQRT_2).abs() < 1e-12, "{cf}");
        assert_eq!(crest_factor(&[0.0; 10]).unwrap(), None);
        // A single spike in N samples: peak/rms = sqrt(N).
        let mut spike = vec![0.0; 400];
        spike[17] = -5.0;
        assert!((crest_factor(&spike).unwrap().unwrap() - 20.0).abs() < 1e-12);
    }

    #[test]
    fn ratios_of_a_sine_stay_below_the_thresholds_and_a_shock_exceeds_them() {
        let fs = 500.0;
        let seconds = 20.0;
        let x = sine(1.0, 5.0, fs, seconds);
        let a_w = rms(&x).unwrap();
        // MTVV/a_w = 1 and VDV/(a_w T^¼) = (3/8)^¼·√2 ≈ 1.107 for a sine.
        let m = mtvv_ratio(mtvv(&x, fs, 1.0).unwrap(), a_w).unwrap();
        let v = vdv_ratio(vdv(&x, fs).unwrap(), a_w, seconds).unwrap();
        assert!((m - 1.0).abs() < 1e-12);
        assert!((v - (3.0f64 / 8.0).powf(0.25) * SQRT_2).abs() < 1e-12);
        assert!(m < MTVV_RATIO_THRESHOLD && v < VDV_RATIO_THRESHOLD);
        // One short shock in a quiet minute.
        let mut shock = vec![0.01; 30_000];
        shock[10_000..10_025].iter_mut().for_each(|a| *a = 20.0);
        let a_w = rms(&shock).unwrap();
        let m = mtvv_ratio(mtvv(&shock, fs, 1.0).unwrap(), a_w).unwrap();
        let v = vdv_ratio(vdv(&shock, fs).unwrap(), a_w, 60.0).unwrap();
        assert!(m > MTVV_RATIO_THRESHOLD, "{m}");
        assert!(v > VDV_RATIO_THRESHOLD, "{v}");
        assert_eq!(mtvv_ratio(1.0, 0.0), None);
        assert_eq!(vdv_ratio(1.0, 1.0, 0.0), None);
    }

    #[test]
    fn bad_input_is_an_error() {
        assert_eq!(rms(&[]), Err(Iso2631Error::EmptyRecord));
        assert!(matches!(
            vdv(&[0.0, f64::NAN, 1.0], 100.0),
            Err(Iso2631Error::NonFiniteSample { index: 1, value }) if value.is_nan()
        ));
        assert!(matches!(
            peak(&[1.0, f64::INFINITY]),
            Err(Iso2631Error::NonFiniteSample { index: 1, .. })
        ));
        assert_eq!(
            running_rms(&[1.0; 499], 500.0, 1.0),
            Err(Iso2631Error::RecordTooShort {
                len: 499,
                required: 500,
                integration_time_s: 1.0
            })
        );
        assert!(running_rms(&[1.0; 500], 500.0, 1.0).is_ok());
        for tau in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(
                matches!(
                    running_rms(&[1.0; 10], 500.0, tau),
                    Err(Iso2631Error::InvalidIntegrationTime(_))
                ),
                "tau = {tau}"
            );
        }
        assert_eq!(vdv(&[1.0], 0.0), Err(Iso2631Error::InvalidSampleRate(0.0)));
        assert_eq!(window_samples(500.0, 0.001).unwrap(), 1);
        assert_eq!(window_samples(500.0, 1.0).unwrap(), 500);
    }

    proptest::proptest! {
        #![proptest_config(proptest::test_runner::Config::with_cases(64))]

        /// Invariants for any record: r.m.s. and MTVV never exceed the peak; by the
        /// Cauchy–Schwarz inequality mean(a⁴) ≥ mean(a²)², so VDV ≥ a_w·T^¼; every quantity
        /// scales with the amplitude.
        #[test]
        fn invariants_hold_for_any_record(
            record in proptest::collection::vec(-50.0f64..50.0, 500..1500),
            scale in 0.01f64..100.0,
        ) {
            let fs = 500.0;
            let a_w = rms(&record).unwrap();
            let top = peak(&record).unwrap();
            let m = mtvv(&record, fs, 1.0).unwrap();
            let v = vdv(&record, fs).unwrap();
            let duration = record.len() as f64 / fs;
            proptest::prop_assert!(a_w <= top * (1.0 + 1e-12));
            proptest::prop_assert!(m <= top * (1.0 + 1e-12));
            if a_w > 0.0 {
                proptest::prop_assert!(vdv_ratio(v, a_w, duration).unwrap() >= 1.0 - 1e-12);
            }
            let scaled: Vec<f64> = record.iter().map(|a| a * scale).collect();
            let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * y.abs().max(1e-300);
            proptest::prop_assert!(close(rms(&scaled).unwrap(), scale * a_w));
            proptest::prop_assert!(close(mtvv(&scaled, fs, 1.0).unwrap(), scale * m));
            proptest::prop_assert!(close(vdv(&scaled, fs).unwrap(), scale * v));
        }
    }
}
