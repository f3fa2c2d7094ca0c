//! ISO 2631-1:1997 whole-body vibration evaluation of seat accelerations.
//!
//! From a record of acceleration samples at a fixed rate this module computes the quantities
//! of ISO 2631-1 clause 6 and the health, comfort and regulatory assessments built on them:
//!
//! * frequency weightings Wb, Wc, Wd, We, Wf, Wj, Wk: parameters and exact analog response
//!   ([`weighting_parameters`], [`analog_response`]; ISO 2631-1 Annex A, ISO 8041-1:2017
//!   formulae (1)–(5)) and a digital realisation for any sample rate ([`WeightingFilter`]);
//! * the unweighted r.m.s., the weighted r.m.s. `a_w` (eq. (1)), the running r.m.s. with
//!   linear integration (eq. (2)), the MTVV (eq. (4)), the VDV (eq. (5)), the crest factor
//!   (6.2.1) and the ratios `MTVV/a_w` (eq. (6), flag above 1.5) and `VDV/(a_w·T^¼)`
//!   (eq. (7), flag above 1.75) that call for the additional methods (6.3.3)
//!   ([`evaluate_axis`], [`AxisSummary`], and the functions of [`metrics`] for signals that
//!   are already weighted);
//! * for a seated person, the default weightings Wd (x, y) and Wk (z), the vibration total
//!   value `a_v` (eq. (10)) with the health factors 1.4, 1.4, 1 (7.2.3) and the comfort factors
//!   1, 1, 1 (8.2.2.2), and the dominant axis ([`evaluate_seated`], [`SeatedSummary`]);
//! * the daily exposure A(8), the exposure VDV and the whole-body action and limit values of
//!   Directive 2002/44/EC ([`daily_exposure`], [`exposure_vdv`], [`assess_daily_exposure`],
//!   [`EuVerdict`]);
//! * the health guidance caution zones of Annex B ([`caution_zone`]) and the comfort reactions
//!   of Annex C ([`comfort_reactions`]).
//!
//! Units: m/s² for accelerations, m/s^1.75 for dose values, Hz for frequencies and sample
//! rates, s for record durations and h for daily exposures. Every function is deterministic
//! and reports bad input as an [`Iso2631Error`] instead of panicking.
//!
//! # Digital weighting
//!
//! [`WeightingFilter`] is a causal cascade of biquads, one per analog section, so a record can
//! be weighted as a stream. Poles are mapped exactly (`z = e^{s/fs}`); the high-pass and the
//! upward step keep their mapped zeros; the acceleration–velocity transition, an integrator
//! above f4, gets Al-Alaoui's extra zero at `z = -1/7`; the all-pole low-pass gets Vicanek's
//! magnitude-matched numerator (exact at 0 Hz, at Nyquist and at `min(0.3·fs, 4·f2)`). Unlike
//! the bilinear transform, this keeps the analog roll-off up to the Nyquist frequency. At
//! fs = 500 Hz every one-third-octave band from 0.5 Hz to 160 Hz is within about 2.3 % of the
//! analog response, against ISO 8041-1 tolerances of +12/-11 % (0.63–63 Hz) and
//! +26/-21 % (outside). The sample rate must be at least `2·f2` (200 Hz for the 100 Hz
//! band-limited weightings, 1.26 Hz for Wf); below it [`WeightingFilter::new`] returns
//! [`Iso2631Error::SampleRateTooLow`]. See [`filter`] for the derivation and the limits.
//!
//! # Example
//!
//! ```
//! use harness_core::iso2631::{
//!     assess_daily_exposure, caution_zone, comfort_label, evaluate_seated,
//!     CautionZoneEquation, EuVerdict,
//! };
//!
//! let fs = 500.0;
//! let record = |amplitude: f64, f: f64| -> Vec<f64> {
//!     (0..60 * 500)
//!         .map(|k| amplitude * (2.0 * std::f64::consts::PI * f * k as f64 / fs).sin())
//!         .collect()
//! };
//! let (x, y, z) = (record(0.3, 1.5), record(0.2, 2.0), record(0.8, 5.0));
//! let summary = evaluate_seated(&x, &y, &z, fs)?;
//! let day = assess_daily_exposure(&summary, 8.0)?;
//! assert_eq!(day.a8_verdict, EuVerdict::AboveActionValue);
//! let zone = caution_zone(summary.dominant_a_w, 8.0, CautionZoneEquation::B1)?;
//! println!("A(8) = {:.2} m/s², {zone}, comfort: {}", day.a8, comfort_label(summary.a_v_comfort)?);
//! # Ok::<(), harness_core::iso2631::Iso2631Error>(())
//! ```
//!
//! # References
//!
//! * ISO 2631-1:1997, *Mechanical vibration and shock — Evaluation of human exposure to
//!   whole-body vibration — Part 1: General requirements* (equation numbers above).
//! * ISO 8041-1:2017, *Human response to vibration — Measuring instrumentation*, Table 3 and
//!   Annex B (the reference factors the tests compare against,
//!   `tests/reference/iso8041-annexB-weighting-factors.csv`).
//! * Directive 2002/44/EC (physical agents, vibration), Article 3 and Annex B.
//! * M. A. Al-Alaoui, "Novel digital integrator and differentiator", Electronics Letters
//!   29(4), 1993.
//! * M. Vicanek, "Matched Second Order Digital Filters", 2016.

pub mod accumulator;
pub mod axes;
pub mod comfort;
mod error;
pub mod exposure;
pub mod filter;
pub mod health;
pub mod metrics;
#[cfg(test)]
mod reference;
pub mod summary;
pub mod weighting;

pub use accumulator::{AccumulatorState, AxisAccumulator};
pub use axes::{dominant_axis, vector_sum, Axis, SEATED_COMFORT_FACTORS, SEATED_HEALTH_FACTORS};
pub use comfort::{comfort_label, comfort_reactions, ComfortReaction};
pub use error::{Iso2631Error, MAX_SAMPLE_MAGNITUDE};
pub use exposure::{
    assess_daily_exposure, daily_exposure, daily_exposure_seated, eu_verdict_a8, eu_verdict_vdv,
    exposure_vdv, DailyExposure, EuVerdict, EU_ACTION_VALUE_A8, EU_ACTION_VALUE_VDV,
    EU_LIMIT_VALUE_A8, EU_LIMIT_VALUE_VDV, MAX_DAILY_EXPOSURE_H, REFERENCE_DURATION_H,
};
pub use filter::{minimum_sample_rate_hz, WeightingFilter, WeightingStream};
pub use health::{
    caution_zone, CautionZone, CautionZoneEquation, CautionZoneVerdict, CAUTION_ZONE_B1_AT_8_H,
    CAUTION_ZONE_MAX_HOURS, CAUTION_ZONE_MIN_HOURS, CAUTION_ZONE_VDV,
};
pub use metrics::{
    crest_factor, mtvv, peak, rms, running_rms, vdv, CREST_FACTOR_THRESHOLD,
    DEFAULT_INTEGRATION_TIME_S, MTVV_RATIO_THRESHOLD, VDV_RATIO_THRESHOLD,
};
pub use summary::{
    evaluate_axis, evaluate_axis_with, evaluate_seated, evaluate_seated_with, AxisSummary,
    EvaluationOptions, SeatedSummary,
};
pub use weighting::{analog_response, weighting_parameters, Weighting, WeightingParameters};
