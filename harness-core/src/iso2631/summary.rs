//! Evaluation of acceleration records: one axis ([`evaluate_axis`]) or the three axes of a
//! seated person ([`evaluate_seated`]), from raw (unweighted) samples at a fixed rate.

use serde::{Deserialize, Serialize};

use super::accumulator::AxisAccumulator;
use super::axes::{dominant_axis, vector_sum, Axis, SEATED_COMFORT_FACTORS, SEATED_HEALTH_FACTORS};
use super::error::{check_finite, Iso2631Error};
use super::metrics::DEFAULT_INTEGRATION_TIME_S;
use super::weighting::Weighting;

/// Options of [`evaluate_axis_with`] and [`evaluate_seated_with`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EvaluationOptions {
    /// Integration time τ of the running r.m.s. behind the MTVV, s (ISO 2631-1 6.3.1
    /// recommends 1 s).
    pub integration_time_s: f64,
    /// Subtract the record's mean before weighting (default `true`). The weighting rejects a
    /// constant in steady state anyway (the band-limiting high-pass); removing it first keeps
    /// a constant offset, e.g. gravity in a z record, from exciting the high-pass's start-up
    /// transient, which would otherwise inflate the MTVV, VDV and peak. The unweighted `rms`
    /// is always about the mean (reported apart as `mean`), whatever this says.
    pub remove_mean: bool,
    /// Initial time, s, through which the filter runs but which is left out of every
    /// quantity (default 0: the whole record is evaluated, as a meter switched on at its
    /// start would). Useful for simulated records that start from rest, to skip the start-up
    /// transient of the model and of the weighting filter. The remaining record must still
    /// hold one integration window.
    pub settling_s: f64,
    /// With `remove_mean`, the mean removed is that of the record's first this many seconds
    /// (a live monitor's zeroing, which cannot wait for the record's end), not the whole
    /// record's; `None` (the default) removes the whole record's.
    pub mean_of_first_s: Option<f64>,
}

impl Default for EvaluationOptions {
    fn default() -> Self {
        EvaluationOptions {
            integration_time_s: DEFAULT_INTEGRATION_TIME_S,
            remove_mean: true,
            settling_s: 0.0,
            mean_of_first_s: None,
        }
    }
}

impl EvaluationOptions {
    /// How many leading samples at `sample_rate_hz` the removed mean is taken over: `None`
    /// for every sample of the record (or none at all without `remove_mean`), else at least
    /// one.
    pub fn mean_samples(&self, sample_rate_hz: f64) -> Option<usize> {
        self.mean_of_first_s
            .map(|seconds| ((seconds * sample_rate_hz).round() as usize).max(1))
    }

    /// The offset removed from a record whose samples are `samples`, as every evaluation
    /// removes it: 0 without `remove_mean`, else the mean of the leading samples
    /// [`EvaluationOptions::mean_samples`] names, summed in order.
    pub fn offset_of(&self, samples: &[f64], sample_rate_hz: f64) -> f64 {
        if !self.remove_mean || samples.is_empty() {
            return 0.0;
        }
        let count = self
            .mean_samples(sample_rate_hz)
            .map_or(samples.len(), |count| count.min(samples.len()));
        samples[..count].iter().sum::<f64>() / count as f64
    }
}

/// The ISO 2631-1 evaluation of one axis. The CLI emits it as JSON; field names are stable.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AxisSummary {
    /// The frequency weighting applied.
    pub weighting: Weighting,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Number of samples evaluated.
    pub samples: usize,
    /// Duration evaluated, `T = samples / fs`, s.
    pub duration_s: f64,
    /// Initial time left out of the evaluation ([`EvaluationOptions::settling_s`]), s.
    pub settling_s: f64,
    /// Integration time of the running r.m.s., s.
    pub integration_time_s: f64,
    /// Mean of the record as given (over the evaluated span), m/s²: gravity on a
    /// DC-coupled vertical pad, a sensor's offset.
    pub mean: f64,
    /// Unweighted r.m.s. of the record about its mean (over the evaluated span), m/s²: its
    /// standard deviation, the vibration without the offset.
    pub rms: f64,
    /// Weighted r.m.s. acceleration `a_w` (eq. (1)), m/s².
    pub a_w: f64,
    /// Maximum transient vibration value (eq. (4)), m/s².
    pub mtvv: f64,
    /// Vibration dose value (eq. (5)), m/s^1.75.
    pub vdv: f64,
    /// Peak weighted acceleration `max |a_w(t)|`, m/s².
    pub peak: f64,
    /// Crest factor `peak / a_w` (6.2.1); `None` (JSON `null`) when `a_w = 0`.
    pub crest_factor: Option<f64>,
    /// `MTVV / a_w` (eq. (6)); `None` when `a_w = 0`.
    pub mtvv_ratio: Option<f64>,
    /// `VDV / (a_w·T^¼)` (eq. (7)); `None` when `a_w = 0`.
    pub vdv_ratio: Option<f64>,
    /// Crest factor above 9: the basic method may underestimate (6.2.1).
    pub crest_factor_exceeded: bool,
    /// `MTVV / a_w` above 1.5: the additional methods are needed (6.3.3).
    pub mtvv_ratio_exceeded: bool,
    /// `VDV / (a_w·T^¼)` above 1.75: the additional methods are needed (6.3.3).
    pub vdv_ratio_exceeded: bool,
}

impl AxisSummary {
    /// Whether either ratio criterion of ISO 2631-1 6.3.3 calls for the additional methods
    /// (running r.m.s./MTVV or VDV) besides the basic r.m.s. method.
    pub fn additional_methods_needed(&self) -> bool {
        self.mtvv_ratio_exceeded || self.vdv_ratio_exceeded
    }
}

/// Evaluates one axis with weighting `w` and the default [`EvaluationOptions`].
///
/// ```
/// use harness_core::iso2631::{analog_response, evaluate_axis, Weighting};
///
/// let fs = 500.0;
/// let f = 5.0;
/// let record: Vec<f64> = (0..30 * 500)
///     .map(|k| (2.0 * std::f64::consts::PI * f * k as f64 / fs).sin())
///     .collect();
/// let summary = evaluate_axis(&record, fs, Weighting::Wk)?;
/// let expected = analog_response(Weighting::Wk, f).norm() / 2f64.sqrt();
/// assert!((summary.a_w / expected - 1.0).abs() < 0.01);
/// assert!(!summary.additional_methods_needed());
/// # Ok::<(), harness_core::iso2631::Iso2631Error>(())
/// ```
///
/// # Errors
/// [`Iso2631Error::InvalidSampleRate`], [`Iso2631Error::SampleRateTooLow`],
/// [`Iso2631Error::EmptyRecord`], [`Iso2631Error::NonFiniteSample`] and
/// [`Iso2631Error::RecordTooShort`] (fewer samples than one 1 s integration window).
pub fn evaluate_axis(
    samples: &[f64],
    sample_rate_hz: f64,
    w: Weighting,
) -> Result<AxisSummary, Iso2631Error> {
    evaluate_axis_with(samples, sample_rate_hz, w, &EvaluationOptions::default())
}

/// Evaluates one axis with weighting `w`: weights the record with [`super::WeightingFilter`] (from
/// rest) and computes the quantities of [`AxisSummary`] on the weighted record (after the
/// settling time of `options`).
///
/// # Errors
/// As [`evaluate_axis`], [`Iso2631Error::InvalidIntegrationTime`], and
/// [`Iso2631Error::InvalidValue`] for a negative or non-finite settling time.
pub fn evaluate_axis_with(
    samples: &[f64],
    sample_rate_hz: f64,
    w: Weighting,
    options: &EvaluationOptions,
) -> Result<AxisSummary, Iso2631Error> {
    // A non-finite sample is reported by its index, before it can spoil the mean.
    check_finite(samples)?;
    let offset = options.offset_of(samples, sample_rate_hz);
    let mut accumulator = AxisAccumulator::new(w, sample_rate_hz, options, offset)?;
    for &sample in samples {
        accumulator.push(sample)?;
    }
    accumulator.finish()
}

/// The evaluation of the three seat-surface axes of a seated person.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeatedSummary {
    /// Fore-and-aft axis (Wd).
    pub x: AxisSummary,
    /// Lateral axis (Wd).
    pub y: AxisSummary,
    /// Vertical axis (Wk).
    pub z: AxisSummary,
    /// Vibration total value for health, `k = (1.4, 1.4, 1)` (eq. (10), 7.2.3), m/s².
    pub a_v_health: f64,
    /// Vibration total value for comfort, `k = (1, 1, 1)` (eq. (10), 8.2.2.2), m/s².
    pub a_v_comfort: f64,
    /// The axis with the highest `k·a_w` for health.
    pub dominant_axis: Axis,
    /// `max(1.4·a_wx, 1.4·a_wy, a_wz)`, m/s²: the basis of the daily exposure A(8).
    pub dominant_a_w: f64,
    /// The axis with the highest `k·VDV` for health.
    pub dominant_vdv_axis: Axis,
    /// `max(1.4·VDV_x, 1.4·VDV_y, VDV_z)` over the record, m/s^1.75.
    pub dominant_vdv: f64,
}

impl SeatedSummary {
    /// The summary of one axis.
    pub fn axis(&self, axis: Axis) -> &AxisSummary {
        match axis {
            Axis::X => &self.x,
            Axis::Y => &self.y,
            Axis::Z => &self.z,
        }
    }
}

/// Evaluates the seat-surface axes `x`, `y`, `z` of a seated person with the standard's
/// weightings (Wd, Wd, Wk) and the default [`EvaluationOptions`].
///
/// # Errors
/// As [`evaluate_axis`], and [`Iso2631Error::AxisLengthMismatch`] if the three records differ
/// in length.
pub fn evaluate_seated(
    x: &[f64],
    y: &[f64],
    z: &[f64],
    sample_rate_hz: f64,
) -> Result<SeatedSummary, Iso2631Error> {
    evaluate_seated_with(x, y, z, sample_rate_hz, &EvaluationOptions::default())
}

/// As [`evaluate_seated`] with explicit options.
///
/// # Errors
/// As [`evaluate_seated`].
pub fn evaluate_seated_with(
    x: &[f64],
    y: &[f64],
    z: &[f64],
    sample_rate_hz: f64,
    options: &EvaluationOptions,
) -> Result<SeatedSummary, Iso2631Error> {
    if x.len() != y.len() || y.len() != z.len() {
        return Err(Iso2631Error::AxisLengthMismatch {
            x: x.len(),
            y: y.len(),
            z: z.len(),
        });
    }
    let evaluate = |record: &[f64], axis: Axis| {
        evaluate_axis_with(record, sample_rate_hz, axis.seated_weighting(), options)
    };
    let (x, y, z) = (
        evaluate(x, Axis::X)?,
        evaluate(y, Axis::Y)?,
        evaluate(z, Axis::Z)?,
    );
    let a_w = [x.a_w, y.a_w, z.a_w];
    let vdvs = [x.vdv, y.vdv, z.vdv];
    let (a_w_axis, a_w_value) = dominant_axis(a_w, SEATED_HEALTH_FACTORS)?;
    let (vdv_axis, vdv_value) = dominant_axis(vdvs, SEATED_HEALTH_FACTORS)?;
    Ok(SeatedSummary {
        a_v_health: vector_sum(a_w, SEATED_HEALTH_FACTORS)?,
        a_v_comfort: vector_sum(a_w, SEATED_COMFORT_FACTORS)?,
        dominant_axis: a_w_axis,
        dominant_a_w: a_w_value,
        dominant_vdv_axis: vdv_axis,
        dominant_vdv: vdv_value,
        x,
        y,
        z,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::iso2631::reference::reference_table;
    use crate::iso2631::weighting::analog_response;
    use std::f64::consts::{PI, SQRT_2};

    use crate::iso2631::reference::sine;

    /// A sine of amplitude A at a band centre has a_w = |W(f)|·A/√2, |W(f)| from the ISO
    /// 8041-1 Annex B table. Over the whole record the filter's start-up transient adds a
    /// little energy (0.5 % tolerance over 120 s; the digital filter itself is within 0.1 %
    /// in these bands) and raises the MTVV; with the transient left out (settling time) the
    /// MTVV and the crest factor take their steady-sine values.
    #[test]
    fn weighted_rms_of_sines_matches_the_tabulated_factors() {
        let table = reference_table();
        let fs = 500.0;
        let settled = EvaluationOptions {
            settling_s: 20.0,
            ..EvaluationOptions::default()
        };
        for w in [Weighting::Wk, Weighting::Wd] {
            for n in [0, 4, 8, 12] {
                let row = table.iter().find(|r| r.n == n).unwrap();
                let factor = row.value(w).unwrap();
                let amplitude = 1.7;
                let record = sine(amplitude, row.f_hz, fs, 120.0);
                let expected = factor * amplitude / SQRT_2;
                let whole = evaluate_axis(&record, fs, w).unwrap();
                assert!(
                    (whole.a_w / expected - 1.0).abs() < 5e-3,
                    "{w} at {} Hz: a_w {} vs {expected}",
                    row.f_hz,
                    whole.a_w
                );
                assert!((whole.rms / (amplitude / SQRT_2) - 1.0).abs() < 1e-3);
                assert!(!whole.additional_methods_needed());
                assert!(!whole.crest_factor_exceeded);

                let s = evaluate_axis_with(&record, fs, w, &settled).unwrap();
                assert_eq!(s.duration_s, 100.0);
                assert_eq!(s.settling_s, 20.0);
                assert!((s.a_w / expected - 1.0).abs() < 1e-3, "{s:?}");
                // Over a 1 s window holding a non-whole number of periods the running mean
                // square of a sine ripples by ±|sin ωτ|/(ωτ) around its mean (ωτ = 2πf·1 s),
                // so MTVV = a_w·(1 + |sin ωτ|/(ωτ))^½.
                let wt = 2.0 * PI * row.f_hz;
                let mtvv_expected = expected * (1.0 + wt.sin().abs() / wt).sqrt();
                assert!((s.mtvv / mtvv_expected - 1.0).abs() < 1e-3, "{s:?}");
                let cf = s.crest_factor.unwrap();
                assert!((cf - SQRT_2).abs() < 2e-3, "crest factor {cf}");
                // VDV of the steady weighted sine, (|W| A)·(3T/8)^¼.
                let vdv_expected = factor * amplitude * (3.0 * 100.0 / 8.0f64).powf(0.25);
                assert!((s.vdv / vdv_expected - 1.0).abs() < 1e-3, "{s:?}");
            }
        }
    }

    #[test]
    fn a_constant_offset_does_not_change_the_evaluation() {
        let fs = 500.0;
        let x = sine(1.0, 4.0, fs, 30.0);
        let lifted: Vec<f64> = x.iter().map(|v| v + 9.81).collect();
        let plain = evaluate_axis(&x, fs, Weighting::Wk).unwrap();
        let offset = evaluate_axis(&lifted, fs, Weighting::Wk).unwrap();
        assert!((offset.a_w / plain.a_w - 1.0).abs() < 1e-9);
        assert!((offset.vdv / plain.vdv - 1.0).abs() < 1e-9);
        // The unweighted r.m.s. is about the mean, the offset reported apart.
        assert!((offset.rms / plain.rms - 1.0).abs() < 1e-9, "{offset:?}");
        assert!((offset.mean - 9.81 - plain.mean).abs() < 1e-9);
        assert!(plain.mean.abs() < 1e-3);
        // Without mean removal the gravity step excites the high-pass: a large MTVV.
        let options = EvaluationOptions {
            remove_mean: false,
            ..EvaluationOptions::default()
        };
        let raw = evaluate_axis_with(&lifted, fs, Weighting::Wk, &options).unwrap();
        assert!(
            raw.mtvv > 2.0 * plain.mtvv,
            "{} vs {}",
            raw.mtvv,
            plain.mtvv
        );
    }

    #[test]
    fn a_shock_in_quiet_vibration_raises_the_flags() {
        let fs = 500.0;
        let mut x = sine(0.05, 5.0, fs, 60.0);
        // A half-sine bump of 0.1 s, 30 m/s², at t = 30 s.
        for k in 0..50 {
            x[15_000 + k] += 30.0 * (PI * k as f64 / 50.0).sin();
        }
        let s = evaluate_axis(&x, fs, Weighting::Wk).unwrap();
        assert!(
            s.mtvv_ratio.unwrap() > 1.5 && s.mtvv_ratio_exceeded,
            "{s:?}"
        );
        assert!(s.vdv_ratio.unwrap() > 1.75 && s.vdv_ratio_exceeded, "{s:?}");
        assert!(
            s.crest_factor.unwrap() > 9.0 && s.crest_factor_exceeded,
            "{s:?}"
        );
        assert!(s.additional_methods_needed());
    }

    #[test]
    fn an_all_zero_record_has_no_ratios() {
        let s = evaluate_axis(&[0.0; 1000], 500.0, Weighting::Wd).unwrap();
        assert_eq!(
            (s.a_w, s.vdv, s.mtvv, s.peak, s.rms),
            (0.0, 0.0, 0.0, 0.0, 0.0)
        );
        assert_eq!(
            (s.crest_factor, s.mtvv_ratio, s.vdv_ratio),
            (None, None, None)
        );
        assert!(!s.additional_methods_needed());
        assert_eq!(s.duration_s, 2.0);
        assert_eq!(s.samples, 1000);
    }

    #[test]
    fn json_field_names_are_the_cli_contract() {
        let s = evaluate_axis(&sine(1.0, 8.0, 500.0, 5.0), 500.0, Weighting::Wk).unwrap();
        let json = serde_json::to_value(&s).unwrap();
        for key in [
            "weighting",
            "sample_rate_hz",
            "samples",
            "duration_s",
            "settling_s",
            "integration_time_s",
            "rms",
            "a_w",
            "mtvv",
            "vdv",
            "peak",
            "crest_factor",
            "mtvv_ratio",
            "vdv_ratio",
            "crest_factor_exceeded",
            "mtvv_ratio_exceeded",
            "vdv_ratio_exceeded",
        ] {
            assert!(json.get(key).is_some(), "missing {key} in {json}");
        }
        assert_eq!(json["weighting"], "wk");
        assert_eq!(json["a_w"].as_f64().unwrap(), s.a_w);
        let zero = evaluate_axis(&[0.0; 600], 500.0, Weighting::Wk).unwrap();
        assert!(serde_json::to_value(&zero).unwrap()["crest_factor"].is_null());
    }

    #[test]
    fn bad_records_are_errors() {
        let fs = 500.0;
        assert_eq!(
            evaluate_axis(&[0.1; 499], fs, Weighting::Wk),
            Err(Iso2631Error::RecordTooShort {
                len: 499,
                required: 500,
                integration_time_s: 1.0
            })
        );
        assert_eq!(
            evaluate_axis(&[], fs, Weighting::Wk),
            Err(Iso2631Error::EmptyRecord)
        );
        let mut x = vec![0.0; 1000];
        x[321] = f64::NEG_INFINITY;
        assert_eq!(
            evaluate_axis(&x, fs, Weighting::Wk),
            Err(Iso2631Error::NonFiniteSample {
                index: 321,
                value: f64::NEG_INFINITY
            })
        );
        assert!(matches!(
            evaluate_axis(&[0.0; 1000], f64::NAN, Weighting::Wk),
            Err(Iso2631Error::InvalidSampleRate(_))
        ));
        assert!(matches!(
            evaluate_axis(&[0.0; 1000], -1.0, Weighting::Wk),
            Err(Iso2631Error::InvalidSampleRate(_))
        ));
        assert!(matches!(
            evaluate_axis(&[0.0; 1000], 100.0, Weighting::Wk),
            Err(Iso2631Error::SampleRateTooLow { .. })
        ));
        let options = EvaluationOptions {
            integration_time_s: 0.0,
            ..EvaluationOptions::default()
        };
        assert_eq!(
            evaluate_axis_with(&[0.0; 1000], fs, Weighting::Wk, &options),
            Err(Iso2631Error::InvalidIntegrationTime(0.0))
        );
        let settle = |settling_s| EvaluationOptions {
            settling_s,
            ..EvaluationOptions::default()
        };
        assert!(matches!(
            evaluate_axis_with(&[0.0; 1000], fs, Weighting::Wk, &settle(-1.0)),
            Err(Iso2631Error::InvalidValue { .. })
        ));
        // 2 s of record, 1.5 s settling: 0.5 s left, less than one window.
        assert!(matches!(
            evaluate_axis_with(&[0.0; 1000], fs, Weighting::Wk, &settle(1.5)),
            Err(Iso2631Error::RecordTooShort { len: 250, .. })
        ));
        assert!(evaluate_axis_with(&[0.0; 1000], fs, Weighting::Wk, &settle(1.0)).is_ok());
    }

    #[test]
    fn seated_evaluation_combines_the_axes() {
        let fs = 500.0;
        let seconds = 60.0;
        let f = 10f64.powf(0.7); // 5.01 Hz band centre
        let (ax, ay, az) = (0.4, 0.2, 0.5);
        let x = sine(ax, f, fs, seconds);
        let y = sine(ay, f, fs, seconds);
        let z = sine(az, f, fs, seconds);
        let s = evaluate_seated(&x, &y, &z, fs).unwrap();
        assert_eq!(s.x.weighting, Weighting::Wd);
        assert_eq!(s.z.weighting, Weighting::Wk);
        let wd = analog_response(Weighting::Wd, f).norm();
        let wk = analog_response(Weighting::Wk, f).norm();
        let expected = [wd * ax, wd * ay, wk * az].map(|v| v / SQRT_2);
        for (axis, e) in Axis::ALL.into_iter().zip(expected) {
            let got = s.axis(axis).a_w;
            assert!((got / e - 1.0).abs() < 5e-3, "{axis}: {got} vs {e}");
        }
        let a_w = [s.x.a_w, s.y.a_w, s.z.a_w];
        let health = (1.96 * a_w[0].powi(2) + 1.96 * a_w[1].powi(2) + a_w[2].powi(2)).sqrt();
        let comfort = (a_w[0].powi(2) + a_w[1].powi(2) + a_w[2].powi(2)).sqrt();
        assert!((s.a_v_health - health).abs() < 1e-12);
        assert!((s.a_v_comfort - comfort).abs() < 1e-12);
        // Wk(5 Hz) ≈ 1.04 and Wd(5 Hz) ≈ 0.41: z dominates (0.52 vs 1.4·0.41·0.4 = 0.23).
        assert_eq!(s.dominant_axis, Axis::Z);
        assert_eq!(s.dominant_a_w, s.z.a_w);
        assert_eq!(s.dominant_vdv_axis, Axis::Z);
        assert_eq!(
            evaluate_seated(&x, &y[..100], &z, fs),
            Err(Iso2631Error::AxisLengthMismatch {
                x: x.len(),
                y: 100,
                z: z.len()
            })
        );
    }
}
