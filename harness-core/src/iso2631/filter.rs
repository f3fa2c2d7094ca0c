//! The digital realisation of the frequency weightings: a causal cascade of second-order IIR
//! sections (biquads), one per analog section of [`super::weighting`], usable on a stream.
//!
//! # Method
//!
//! Each analog section `N(s)/D(s)` becomes one biquad `B(z)/A(z)`:
//!
//! 1. **Poles** are mapped exactly, `z = exp(s/fs)` (the matched z-transform; the poles of the
//!    impulse-invariant design). The digital section then has the analog section's resonance
//!    frequency and damping at every sample rate.
//! 2. **Sections with a second-order numerator** (band-limiting high-pass: double zero at
//!    `s = 0`; upward step: a complex zero pair) get their zeros mapped the same way. Their
//!    poles and zeros all lie far below the Nyquist frequency (at most a few Hz), where this
//!    mapping is accurate; above them numerator and denominator tend to the same shape and
//!    the section tends to its analog high-frequency gain. The gain is set so the digital
//!    magnitude equals the analog one at the pole frequency (at most `fs/4`).
//! 3. **The acceleration–velocity transition with a finite f3** (first-order numerator) is an
//!    integrator above f4 (`|H| ∝ 1/f` up to the Nyquist frequency). Its analog zero is
//!    mapped, and the digital numerator gets one more zero at `z = -1/7`: with it the section
//!    tends to Al-Alaoui's integrator `(1 + z⁻¹/7)/(1 - z⁻¹)` (M. A. Al-Alaoui, "Novel digital
//!    integrator and differentiator", Electronics Letters 29(4), 1993, 376–378), whose
//!    magnitude follows `1/ω` within 2 % up to two thirds of the Nyquist frequency — where the
//!    plain matched z-transform (backward-rectangle integrator) is 19 % high at 160 Hz for
//!    fs = 500 Hz and the bilinear transform (trapezoid) about 35 % low. Gain as in 2.
//! 4. **All-pole sections** (the band-limiting low-pass; Wf's transition, f3 = ∞) get a
//!    numerator `b0 + b1·z⁻¹ + b2·z⁻²` chosen by magnitude matching (M. Vicanek, "Matched
//!    Second Order Digital Filters", 2016): `|B/A|` equals the analog `|N/D|` exactly at 0 Hz,
//!    at the Nyquist frequency and at `fm = min(0.3·fs, 4·f_pole)`. Unlike the bilinear
//!    transform, which forces a zero at Nyquist and so attenuates far too much near it (the
//!    100 Hz low-pass at fs = 500 Hz), this keeps the analog roll-off up to the top bands.
//!
//! # Accuracy and limits
//!
//! Measured with steady sines at fs = 500 Hz in every one-third-octave band 0.5–160 Hz
//! (n = -3 … 22), the magnitude stays within about 2.3 % of the exact analog response for all
//! seven weightings (within 0.2 % below 25 Hz); ISO 8041-1 allows +12/-11 % from 0.63 to 63 Hz
//! and +26/-21 % outside (see the tests). The error is largest in the top bands, where the
//! residual errors of the low-pass match and of the integrator approximation remain; it
//! shrinks as `fs` grows (below 2 % at 1 kHz, 0.05 % at 5 kHz, in the bands up to 160 Hz).
//!
//! The design needs the Nyquist frequency to reach the band-limiting low-pass corner:
//! `fs ≥ 2·f2` ([`minimum_sample_rate_hz`]: 200 Hz for Wb, Wc, Wd, We, Wj, Wk and 1.26 Hz for
//! Wf); [`WeightingFilter::new`] returns [`Iso2631Error::SampleRateTooLow`] below it. At
//! fs = 200 Hz the bands up to 80 Hz (0.4·fs) stay within about 5 %; bands above `0.4·fs` are
//! too close to Nyquist to be verified and content above `fs/2` cannot be represented at all.
//! For Wf the relative error grows far above its own band (to about -11 % at 160 Hz for
//! fs = 500 Hz, where `|Wf|` is below 10⁻⁹) and, at rates below about 10 Hz, in the bands
//! next to the Nyquist frequency (up to about 15–20 % at 0.4·fs).
//!
//! Only the magnitude is specified by the tolerance. The phase comes out as the analog phase
//! plus an almost pure time shift: the digital filter leads the analog one by about one
//! sample (0.99–1.05 samples for the weightings with an a-v transition, 0.61 for Wj, 1.46 for
//! Wf at fs = 500 Hz), and that lead varies by less than 0.1 sample over all tested bands up
//! to 0.4·fs. A constant shift leaves the waveform, hence r.m.s., running r.m.s., MTVV, VDV
//! and peak, unchanged.

use std::f64::consts::PI;

use num_complex::Complex64;

use super::error::Iso2631Error;
use super::weighting::{analog_sections, weighting_parameters, AnalogSection, Weighting};
use crate::signal::sos::step_cascade;
use crate::signal::{check_sample_rate, SecondOrderSection};

/// Location of the extra numerator zero of the integrating transition section, `z = -1/7`
/// (Al-Alaoui's integrator).
const INTEGRATOR_EXTRA_ZERO: f64 = -1.0 / 7.0;

/// The magnitude-matched (all-pole) sections match the analog magnitude at
/// `min(MATCH_FRACTION_OF_FS·fs, MATCH_MULTIPLE_OF_POLE·f_pole)`.
const MATCH_FRACTION_OF_FS: f64 = 0.3;
const MATCH_MULTIPLE_OF_POLE: f64 = 4.0;

/// The gain of the other sections is matched at the pole frequency, but at most at this
/// fraction of the sample rate.
const GAIN_REFERENCE_MAX_FRACTION_OF_FS: f64 = 0.25;

/// The lowest sample rate [`WeightingFilter::new`] accepts for weighting `w`: twice the
/// band-limiting low-pass corner f2 (200 Hz for Wb, Wc, Wd, We, Wj and Wk; 1.26 Hz for Wf).
pub fn minimum_sample_rate_hz(w: Weighting) -> f64 {
    2.0 * weighting_parameters(w).f2
}

/// A frequency weighting realised as a causal IIR filter for one sample rate.
///
/// ```
/// use harness_core::iso2631::{analog_response, Weighting, WeightingFilter};
///
/// let fs = 500.0;
/// let filter = WeightingFilter::new(Weighting::Wk, fs)?;
/// // Steady-state gain at 6.3 Hz, the digital filter against the exact analog weighting.
/// let f = 10f64.powf(0.8);
/// let digital = filter.response(f).norm();
/// let analog = analog_response(Weighting::Wk, f).norm();
/// assert!((digital / analog - 1.0).abs() < 1e-3);
/// let weighted = filter.apply(&[0.0, 1.0, 0.0, -1.0]);
/// assert_eq!(weighted.len(), 4);
/// # Ok::<(), harness_core::iso2631::Iso2631Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct WeightingFilter {
    weighting: Weighting,
    sample_rate_hz: f64,
    sections: Vec<SecondOrderSection>,
}

impl WeightingFilter {
    /// Designs the digital weighting `weighting` for sample rate `sample_rate_hz` (see the
    /// module documentation for the method).
    ///
    /// # Errors
    /// [`Iso2631Error::InvalidSampleRate`] if the rate is not finite and positive,
    /// [`Iso2631Error::SampleRateTooLow`] if it is below [`minimum_sample_rate_hz`].
    pub fn new(weighting: Weighting, sample_rate_hz: f64) -> Result<Self, Iso2631Error> {
        check_sample_rate(sample_rate_hz)?;
        let minimum_hz = minimum_sample_rate_hz(weighting);
        if sample_rate_hz < minimum_hz {
            return Err(Iso2631Error::SampleRateTooLow {
                weighting,
                sample_rate_hz,
                minimum_hz,
            });
        }
        let sections = analog_sections(weighting)
            .iter()
            .map(|section| design_section(section, sample_rate_hz))
            .collect();
        Ok(WeightingFilter {
            weighting,
            sample_rate_hz,
            sections,
        })
    }

    /// The weighting this filter realises.
    pub fn weighting(&self) -> Weighting {
        self.weighting
    }

    /// The sample rate the filter was designed for, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }

    /// The cascaded sections, in the order high-pass, low-pass, transition, step.
    pub fn sections(&self) -> &[SecondOrderSection] {
        &self.sections
    }

    /// The steady-state frequency response of the digital filter at `f_hz`.
    pub fn response(&self, f_hz: f64) -> Complex64 {
        self.sections
            .iter()
            .map(|s| s.response_at(f_hz, self.sample_rate_hz))
            .product()
    }

    /// Weights a whole record, starting from rest (zero initial state).
    ///
    /// Non-finite samples propagate into the output; validate the input first if that
    /// matters (as [`super::evaluate_axis`] does).
    pub fn apply(&self, samples: &[f64]) -> Vec<f64> {
        let mut stream = self.stream();
        samples.iter().map(|&x| stream.process(x)).collect()
    }

    /// A stateful filter that weights one sample at a time, starting from rest.
    pub fn stream(&self) -> WeightingStream {
        WeightingStream {
            sections: self.sections.clone(),
            state: vec![[0.0; 2]; self.sections.len()],
        }
    }
}

/// The running state of a [`WeightingFilter`], for sample-by-sample (streaming) use.
///
/// ```
/// use harness_core::iso2631::{Weighting, WeightingFilter};
///
/// let filter = WeightingFilter::new(Weighting::Wd, 500.0)?;
/// let mut stream = filter.stream();
/// let block: Vec<f64> = (0..100).map(|k| (0.1 * k as f64).sin()).collect();
/// let streamed: Vec<f64> = block.iter().map(|&x| stream.process(x)).collect();
/// assert_eq!(streamed, filter.apply(&block));
/// # Ok::<(), harness_core::iso2631::Iso2631Error>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct WeightingStream {
    sections: Vec<SecondOrderSection>,
    state: Vec<[f64; 2]>,
}

impl WeightingStream {
    /// Feeds one sample and returns the weighted sample (transposed direct form II).
    pub fn process(&mut self, x: f64) -> f64 {
        step_cascade(&self.sections, &mut self.state, x)
    }

    /// The state of each section (its two delay elements), to carry the filter on later.
    pub fn state(&self) -> &[[f64; 2]] {
        &self.state
    }

    /// Takes up a state [`WeightingStream::state`] gave, one pair per section; `false` (and
    /// the state unchanged) when its length or a value does not fit this filter.
    pub fn set_state(&mut self, state: &[[f64; 2]]) -> bool {
        let fits = state.len() == self.state.len()
            && state.iter().flatten().all(|value| value.is_finite());
        if fits {
            self.state.copy_from_slice(state);
        }
        fits
    }

    /// Returns the filter to rest.
    pub fn reset(&mut self) {
        self.state.iter_mut().for_each(|z| *z = [0.0; 2]);
    }
}

/// Designs the biquad for one analog section (see the module documentation).
fn design_section(section: &AnalogSection, fs: f64) -> SecondOrderSection {
    let a = mapped_quadratic(&section.denominator, fs);
    let num = &section.numerator;
    if num[1] == 0.0 && num[2] == 0.0 {
        magnitude_matched(section, a, fs)
    } else {
        let b = if num[2] == 0.0 {
            // First-order numerator: the mapped zero times the integrator zero.
            let zero = (-num[0] / num[1] / fs).exp();
            [
                1.0,
                -zero - INTEGRATOR_EXTRA_ZERO,
                zero * INTEGRATOR_EXTRA_ZERO,
            ]
        } else {
            mapped_quadratic(num, fs)
        };
        let reference_hz = section
            .pole_frequency_hz()
            .min(GAIN_REFERENCE_MAX_FRACTION_OF_FS * fs);
        let unit = SecondOrderSection { b, a };
        let gain =
            section.response(reference_hz).norm() / unit.response_at(reference_hz, fs).norm();
        SecondOrderSection {
            b: b.map(|c| c * gain),
            a,
        }
    }
}

/// The monic polynomial `1 + c1·z⁻¹ + c2·z⁻²` whose roots are `exp(s_k/fs)` for the roots
/// `s_k` of `c[0] + c[1]·s + c[2]·s²` (which must be of second order).
fn mapped_quadratic(c: &[f64; 3], fs: f64) -> [f64; 3] {
    let discriminant = Complex64::new(c[1] * c[1] - 4.0 * c[2] * c[0], 0.0).sqrt();
    let s1 = (-c[1] + discriminant) / (2.0 * c[2]);
    let s2 = (-c[1] - discriminant) / (2.0 * c[2]);
    let z1 = (s1 / fs).exp();
    let z2 = (s2 / fs).exp();
    // For a conjugate pair the sum and product are real; for two real roots they are too.
    [1.0, -(z1 + z2).re, (z1 * z2).re]
}

/// Vicanek's magnitude-matched numerator for an all-pole section with denominator `a`:
/// `|B/A|` equals the analog magnitude at 0 Hz, at Nyquist and at the match frequency.
///
/// With `φ1 = sin²(ω/2)`, `φ0 = 1 - φ1`, `φ2 = 4·φ0·φ1`, a biquad's squared magnitude is
/// `(B0·φ0 + B1·φ1 + B2·φ2) / (A0·φ0 + A1·φ1 + A2·φ2)` with `B0 = (b0 + b1 + b2)²`,
/// `B1 = (b0 - b1 + b2)²`, `B2 = -4·b0·b2` (likewise for `A`), so the three targets fix
/// `B0`, `B1`, `B2` linearly.
fn magnitude_matched(section: &AnalogSection, a: [f64; 3], fs: f64) -> SecondOrderSection {
    let big_a0 = (a[0] + a[1] + a[2]).powi(2);
    let big_a1 = (a[0] - a[1] + a[2]).powi(2);
    let big_a2 = -4.0 * a[0] * a[2];
    let match_hz =
        (MATCH_FRACTION_OF_FS * fs).min(MATCH_MULTIPLE_OF_POLE * section.pole_frequency_hz());
    let phi1 = (PI * match_hz / fs).sin().powi(2);
    let phi0 = 1.0 - phi1;
    let phi2 = 4.0 * phi0 * phi1;
    let h_dc = section.response(0.0).norm();
    let h_nyquist = section.response(fs / 2.0).norm();
    let h_match = section.response(match_hz).norm();
    let big_b0 = h_dc * h_dc * big_a0;
    let big_b1 = h_nyquist * h_nyquist * big_a1;
    let big_b2 = (h_match * h_match * (big_a0 * phi0 + big_a1 * phi1 + big_a2 * phi2)
        - big_b0 * phi0
        - big_b1 * phi1)
        / phi2;
    let sum_root = big_b0.sqrt();
    let difference_root = big_b1.sqrt();
    let half_sum = 0.5 * (sum_root + difference_root);
    // A negative radicand would mean the three targets are not realisable together; the DC
    // and Nyquist matches are kept then. It does not occur for the ISO weightings at
    // fs >= 2·f2.
    let b0 = 0.5 * (half_sum + (half_sum * half_sum + big_b2).max(0.0).sqrt());
    let b1 = 0.5 * (sum_root - difference_root);
    let b2 = half_sum - b0;
    SecondOrderSection { b: [b0, b1, b2], a }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::iso2631::reference::{reference_table, within_tolerance};
    use crate::iso2631::weighting::analog_response;

    /// Band numbers of the test range 0.5–160 Hz.
    const BANDS: std::ops::RangeInclusive<i32> = -3..=22;

    fn band_hz(n: i32) -> f64 {
        10f64.powf(f64::from(n) / 10.0)
    }

    /// Output/input r.m.s. ratio of a steady sine of `f_hz` through `filter`: the filter runs
    /// from rest through a settling time long against the slowest pole (the high-pass), then
    /// both r.m.s. values are taken over the same span, as close to a whole number of periods
    /// as the sampling allows and at least 20 periods and 20 s long.
    fn measured_gain(filter: &WeightingFilter, f_hz: f64) -> f64 {
        let fs = filter.sample_rate_hz();
        let f1 = weighting_parameters(filter.weighting()).f1;
        let settle = (fs * (15.0 / f1).max(10.0 / f_hz)).ceil() as usize;
        let cycles = (20.0f64).max((20.0 * f_hz).ceil());
        let span = (cycles * fs / f_hz).round() as usize;
        let input: Vec<f64> = (0..settle + span)
            .map(|k| (2.0 * PI * f_hz * k as f64 / fs).sin())
            .collect();
        let output = filter.apply(&input);
        let rms = |x: &[f64]| (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
        rms(&output[settle..]) / rms(&input[settle..])
    }

    /// The reference factor for a band: the ISO 8041-1 Annex B value.
    fn reference(w: Weighting, n: i32, table: &[crate::iso2631::reference::ReferenceRow]) -> f64 {
        table
            .iter()
            .find(|r| r.n == n)
            .and_then(|r| r.value(w))
            .unwrap_or_else(|| panic!("ISO 8041-1 Annex B tabulates no {w} at band {n}"))
    }

    /// The bands a weighting is tested in: 0.5–160 Hz, for Wf only where ISO 8041-1 Annex B
    /// tabulates it (then all of its tabulated bands, 0.02–2 Hz).
    fn tested_bands(w: Weighting, table: &[crate::iso2631::reference::ReferenceRow]) -> Vec<i32> {
        if w == Weighting::Wf {
            table
                .iter()
                .filter(|r| r.value(Weighting::Wf).is_some())
                .map(|r| r.n)
                .collect()
        } else {
            BANDS.collect()
        }
    }

    /// ISO 8041-1 tolerance, band by band, with steady sines at the project's 500 Hz.
    #[test]
    fn sines_at_500_hz_stay_within_iso8041_tolerance_in_every_band() {
        let table = reference_table();
        let fs = 500.0;
        for w in Weighting::ALL {
            let filter = WeightingFilter::new(w, fs).unwrap();
            let mut worst = (0.0f64, 0);
            for n in tested_bands(w, &table) {
                let f = band_hz(n);
                let measured = measured_gain(&filter, f);
                let expected = reference(w, n, &table);
                assert!(
                    within_tolerance(f, measured, expected),
                    "{w} at {f:.4} Hz (n = {n}): measured {measured:.5}, reference {expected:.5}"
                );
                let deviation = measured / expected - 1.0;
                if deviation.abs() > worst.0.abs() {
                    worst = (deviation, n);
                }
            }
            println!(
                "{w} at {fs} Hz: worst deviation from reference {:+.3} % at {:.4} Hz",
                100.0 * worst.0,
                band_hz(worst.1)
            );
            // The margin claimed in the module documentation.
            assert!(worst.0.abs() < 0.03, "{w}: worst deviation {:.4}", worst.0);
        }
    }

    /// The sine measurement and the computed digital response agree, so the response can
    /// stand in for sines in the sample-rate sweep below.
    #[test]
    fn computed_response_matches_filtered_sines() {
        for (w, fs) in [
            (Weighting::Wk, 200.0),
            (Weighting::Wb, 1000.0),
            (Weighting::Wf, 20.0),
        ] {
            let filter = WeightingFilter::new(w, fs).unwrap();
            for n in [-2, 5, 12, 18] {
                let f = band_hz(n);
                if f > 0.4 * fs {
                    continue;
                }
                let measured = measured_gain(&filter, f);
                let computed = filter.response(f).norm();
                assert!(
                    (measured / computed - 1.0).abs() < 2e-4,
                    "{w} at {fs} Hz, {f} Hz: sine {measured}, response {computed}"
                );
            }
        }
    }

    /// Other sample rates a measured record may have: every band up to 160 Hz or 0.4·fs.
    #[test]
    fn tolerance_holds_at_other_sample_rates() {
        let table = reference_table();
        for fs in [200.0, 250.0, 400.0, 1000.0, 2000.0, 10_000.0] {
            for w in Weighting::ALL {
                let filter = WeightingFilter::new(w, fs).unwrap();
                let mut worst: f64 = 0.0;
                for n in tested_bands(w, &table) {
                    let f = band_hz(n);
                    if f > 0.4 * fs {
                        continue;
                    }
                    let gain = filter.response(f).norm();
                    let expected = reference(w, n, &table);
                    assert!(
                        within_tolerance(f, gain, expected),
                        "{w} at fs = {fs} Hz, {f:.4} Hz: {gain:.5} vs {expected:.5}"
                    );
                    worst = worst.max((gain / expected - 1.0).abs());
                }
                assert!(worst < 0.08, "{w} at fs = {fs} Hz: worst {worst}");
            }
        }
    }

    /// A plain bilinear transform misses the tolerance in the top bands; the realisation
    /// here must do clearly better there (guards against a regression to bilinear-like
    /// behaviour, which would still pass in the mid bands).
    #[test]
    fn top_bands_keep_the_analog_roll_off() {
        let filter = WeightingFilter::new(Weighting::Wk, 500.0).unwrap();
        for n in [20, 21, 22] {
            let f = band_hz(n);
            let ratio = filter.response(f).norm() / analog_response(Weighting::Wk, f).norm();
            assert!((ratio - 1.0).abs() < 0.03, "{f} Hz: ratio {ratio}");
        }
    }

    /// The phase error is a near-constant time shift (about one sample), so the weighted
    /// waveform is the analog one, shifted: the equivalent shift `-Δφ/ω` may vary by less
    /// than 0.1 sample over the tested bands.
    #[test]
    fn phase_differs_from_analog_by_a_near_constant_time_shift() {
        let table = reference_table();
        for fs in [200.0, 500.0, 1000.0] {
            for w in Weighting::ALL {
                let filter = WeightingFilter::new(w, fs).unwrap();
                let shifts: Vec<f64> = tested_bands(w, &table)
                    .into_iter()
                    .map(band_hz)
                    .filter(|&f| f <= 0.4 * fs)
                    .map(|f| {
                        let phase = (filter.response(f) / analog_response(w, f)).arg();
                        -phase / (2.0 * PI * f) * fs
                    })
                    .collect();
                let lo = shifts.iter().copied().fold(f64::INFINITY, f64::min);
                let hi = shifts.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                assert!(
                    hi - lo < 0.1,
                    "{w} at {fs} Hz: shift {lo:.3}..{hi:.3} samples"
                );
                assert!(
                    lo > -1.6 && hi < 0.0,
                    "{w} at {fs} Hz: shift {lo:.3}..{hi:.3}"
                );
            }
        }
    }

    #[test]
    fn sample_rates_below_twice_f2_are_refused() {
        assert_eq!(minimum_sample_rate_hz(Weighting::Wk), 200.0);
        assert!((minimum_sample_rate_hz(Weighting::Wf) - 1.26).abs() < 1e-12);
        match WeightingFilter::new(Weighting::Wk, 199.0) {
            Err(Iso2631Error::SampleRateTooLow {
                weighting,
                sample_rate_hz,
                minimum_hz,
            }) => {
                assert_eq!(weighting, Weighting::Wk);
                assert_eq!(sample_rate_hz, 199.0);
                assert_eq!(minimum_hz, 200.0);
            }
            other => panic!("expected SampleRateTooLow, got {other:?}"),
        }
        assert!(WeightingFilter::new(Weighting::Wk, 200.0).is_ok());
        assert!(WeightingFilter::new(Weighting::Wf, 2.0).is_ok());
        assert!(WeightingFilter::new(Weighting::Wf, 1.0).is_err());
    }

    #[test]
    fn invalid_sample_rates_are_refused() {
        for fs in [0.0, -500.0, f64::NAN, f64::INFINITY] {
            let result = WeightingFilter::new(Weighting::Wd, fs);
            assert!(
                matches!(result, Err(Iso2631Error::InvalidSampleRate(_))),
                "fs = {fs}: {result:?}"
            );
        }
    }

    #[test]
    fn a_constant_input_decays_to_zero() {
        for w in Weighting::ALL {
            let fs = if w == Weighting::Wf { 20.0 } else { 500.0 };
            let filter = WeightingFilter::new(w, fs).unwrap();
            let seconds = if w == Weighting::Wf { 400.0 } else { 60.0 };
            let out = filter.apply(&vec![9.81; (seconds * fs) as usize]);
            let tail = out[out.len() - 100..]
                .iter()
                .fold(0.0f64, |m, v| m.max(v.abs()));
            assert!(tail < 1e-5, "{w}: tail {tail}");
            assert!(filter.response(0.0).norm() < 1e-12);
        }
    }

    #[test]
    fn streaming_equals_whole_record_and_reset_restarts() {
        let filter = WeightingFilter::new(Weighting::Wk, 500.0).unwrap();
        let record: Vec<f64> = (0..2000)
            .map(|k| (0.05 * k as f64).sin() + 0.3 * (0.9 * k as f64).cos())
            .collect();
        let whole = filter.apply(&record);
        let mut stream = filter.stream();
        let first: Vec<f64> = record.iter().map(|&x| stream.process(x)).collect();
        assert_eq!(first, whole);
        stream.reset();
        let again: Vec<f64> = record.iter().map(|&x| stream.process(x)).collect();
        assert_eq!(again, whole);
        assert_eq!(filter.sections().len(), 4);
        assert_eq!(filter.weighting(), Weighting::Wk);
        assert_eq!(filter.sample_rate_hz(), 500.0);
    }
}
