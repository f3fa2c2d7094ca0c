//! One-third-octave band filters, as a vibration meter has them (ISO 8041-1 refers to
//! IEC 61260-1 for them): base-10 bands with exact mid-frequencies `f_m = 1000·G^(x/3)` Hz,
//! `G = 10^(3/10)`, edges `f_m·G^(∓1/6)`, each a third-order Butterworth band-pass (six poles).
//!
//! The design maps the analog low-pass prototype to a band-pass (`s → (s² + Ω₀²)/(B·s)`,
//! `Ω₀² = Ω₁Ω₂`, `B = Ω₂ − Ω₁`) with the edges pre-warped (`Ω = tan(π f / fs)`), then to the
//! z-plane by the bilinear transform: the digital filter's −3 dB points are the band edges
//! exactly. Each pole pair is one second-order section with zeros at z = ±1, scaled to unit
//! gain at the digital centre `tan(π f₀ / fs) = Ω₀`.

use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

use super::error::{check_sample_rate, SignalError};
use super::sos::SecondOrderSection;

/// The band ratio `G` of base-10 fractional-octave bands.
const BAND_RATIO: f64 = 1.995_262_314_968_879_6; // 10^(3/10)

/// The nominal mid-frequencies of the bands from 0.5 to 80 Hz (IEC 61260-1 Annex E), those
/// ISO 2631-1 tabulates its weighting factors for.
pub const NOMINAL_BANDS_HZ: [f64; 23] = [
    0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0,
    25.0, 31.5, 40.0, 50.0, 63.0, 80.0,
];

/// The band index `x` of the first nominal band (0.5 Hz: `1000·G^(−33/3)`).
const FIRST_BAND_INDEX: i32 = -33;

/// One band.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ThirdOctaveBand {
    /// The nominal mid-frequency (its label), Hz.
    pub nominal_hz: f64,
    /// The exact mid-frequency, Hz.
    pub centre_hz: f64,
    pub lower_hz: f64,
    pub upper_hz: f64,
}

/// The bands from 0.5 Hz up to 80 Hz whose upper edge lies below 0.45 of the sample rate (a
/// band-pass needs room below the Nyquist frequency).
pub fn third_octave_bands(sample_rate_hz: f64) -> Vec<ThirdOctaveBand> {
    NOMINAL_BANDS_HZ
        .iter()
        .enumerate()
        .map(|(offset, &nominal_hz)| {
            let exponent = f64::from(FIRST_BAND_INDEX + offset as i32) / 3.0;
            let centre_hz = 1000.0 * BAND_RATIO.powf(exponent);
            ThirdOctaveBand {
                nominal_hz,
                centre_hz,
                lower_hz: centre_hz * BAND_RATIO.powf(-1.0 / 6.0),
                upper_hz: centre_hz * BAND_RATIO.powf(1.0 / 6.0),
            }
        })
        .filter(|band| band.upper_hz < 0.45 * sample_rate_hz)
        .collect()
}

/// The sections of the order-`order` Butterworth band-pass from `lower_hz` to `upper_hz`
/// (its −3 dB points) at `sample_rate_hz`.
pub fn band_pass_sections(
    order: usize,
    lower_hz: f64,
    upper_hz: f64,
    sample_rate_hz: f64,
) -> Result<Vec<SecondOrderSection>, SignalError> {
    if order == 0 {
        return Err(SignalError::ZeroOrder);
    }
    check_sample_rate(sample_rate_hz)?;
    let nyquist_hz = sample_rate_hz / 2.0;
    for cutoff_hz in [lower_hz, upper_hz] {
        if !(cutoff_hz > 0.0 && cutoff_hz < nyquist_hz && lower_hz < upper_hz) {
            return Err(SignalError::InvalidCutoff {
                cutoff_hz,
                nyquist_hz,
            });
        }
    }
    let lower = (PI * lower_hz / sample_rate_hz).tan();
    let upper = (PI * upper_hz / sample_rate_hz).tan();
    let centre_squared = lower * upper;
    let bandwidth = upper - lower;
    // The prototype's poles in the upper half plane and on the real axis; each gives two
    // band-pass poles, of which the one in the upper half plane (or, for a real prototype
    // pole with complex band-pass poles, either of the pair) is kept with its conjugate.
    let mut poles = Vec::with_capacity(order);
    for i in 0..order.div_ceil(2) {
        let theta = PI * (2 * i + 1) as f64 / (2 * order) as f64;
        let prototype = Complex64::new(-theta.sin(), theta.cos());
        let half = prototype * bandwidth / 2.0;
        let root = (half * half - centre_squared).sqrt();
        for pole in [half + root, half - root] {
            // For the real prototype pole (odd order) the two poles are conjugates: keep one.
            let real_prototype = theta.cos().abs() < 1e-12;
            if real_prototype && pole.im < 0.0 {
                continue;
            }
            poles.push(pole);
        }
    }
    // The digital centre frequency, where each section is scaled to unit gain.
    let omega_centre = 2.0 * centre_squared.sqrt().atan();
    let sections = poles
        .into_iter()
        .map(|pole| {
            let z = (Complex64::new(1.0, 0.0) + pole) / (Complex64::new(1.0, 0.0) - pole);
            let section = SecondOrderSection {
                b: [1.0, 0.0, -1.0],
                a: [1.0, -2.0 * z.re, z.norm_sqr()],
            };
            let gain = section.response(omega_centre).norm();
            SecondOrderSection {
                b: [1.0 / gain, 0.0, -1.0 / gain],
                a: section.a,
            }
        })
        .collect();
    Ok(sections)
}

/// The r.m.s. in each band of samples that arrive one at a time.
pub struct ThirdOctaveAnalyser {
    bands: Vec<ThirdOctaveBand>,
    /// Per band, its sections and their states.
    filters: Vec<(Vec<SecondOrderSection>, Vec<[f64; 2]>)>,
    squares: Vec<f64>,
    /// Samples filtered but not counted (the filters' settling, as the caller chooses).
    skip: usize,
    pushed: usize,
}

impl ThirdOctaveAnalyser {
    /// The bands of [`third_octave_bands`] for `sample_rate_hz`; the first `skip` samples
    /// run through the filters but are not counted.
    pub fn new(sample_rate_hz: f64, skip: usize) -> Result<ThirdOctaveAnalyser, SignalError> {
        let bands = third_octave_bands(sample_rate_hz);
        let filters = bands
            .iter()
            .map(|band| {
                let sections = band_pass_sections(3, band.lower_hz, band.upper_hz, sample_rate_hz)?;
                let states = vec![[0.0; 2]; sections.len()];
                Ok((sections, states))
            })
            .collect::<Result<Vec<_>, SignalError>>()?;
        Ok(ThirdOctaveAnalyser {
            squares: vec![0.0; bands.len()],
            bands,
            filters,
            skip,
            pushed: 0,
        })
    }

    pub fn push(&mut self, sample: f64) {
        self.pushed += 1;
        let counted = self.pushed > self.skip;
        for ((sections, states), square) in self.filters.iter_mut().zip(&mut self.squares) {
            let mut value = sample;
            for (section, state) in sections.iter().zip(states.iter_mut()) {
                value = section.step(value, state);
            }
            if counted {
                *square += value * value;
            }
        }
    }

    /// Each band and its r.m.s. over the samples counted (0 when none was).
    pub fn finish(&self) -> Vec<(ThirdOctaveBand, f64)> {
        let counted = self.pushed.saturating_sub(self.skip).max(1) as f64;
        self.bands
            .iter()
            .zip(&self.squares)
            .map(|(band, square)| (*band, (square / counted).sqrt()))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn magnitude(sections: &[SecondOrderSection], frequency_hz: f64, rate: f64) -> f64 {
        sections
            .iter()
            .map(|section| section.response_at(frequency_hz, rate).norm())
            .product()
    }

    #[test]
    fn edges_are_half_power_and_the_centre_unity() {
        for band in third_octave_bands(1000.0) {
            let sections = band_pass_sections(3, band.lower_hz, band.upper_hz, 1000.0).unwrap();
            assert_eq!(sections.len(), 3);
            for edge in [band.lower_hz, band.upper_hz] {
                let gain = magnitude(&sections, edge, 1000.0);
                assert!((gain - 0.5f64.sqrt()).abs() < 1e-9, "{edge} Hz: {gain}");
            }
            let centre = (PI * band.lower_hz / 1000.0).tan() * (PI * band.upper_hz / 1000.0).tan();
            let digital_centre = centre.sqrt().atan() * 1000.0 / PI;
            assert!((magnitude(&sections, digital_centre, 1000.0) - 1.0).abs() < 1e-12);
            // A sixth-order band-pass: an octave beyond an edge it is down more than 40 dB.
            assert!(magnitude(&sections, band.centre_hz * 4.0, 1000.0) < 0.02);
            assert!(magnitude(&sections, band.centre_hz / 4.0, 1000.0) < 0.02);
        }
    }

    #[test]
    fn the_bands_are_iec_61260s() {
        let bands = third_octave_bands(1000.0);
        assert_eq!(bands.len(), 23);
        assert!((bands[0].centre_hz - 0.501_187).abs() < 1e-6);
        assert!((bands[3].centre_hz - 1.0).abs() < 1e-12);
        assert!((bands[22].centre_hz - 79.432_8).abs() < 1e-4);
        for pair in bands.windows(2) {
            assert!((pair[0].upper_hz - pair[1].lower_hz).abs() < 1e-9);
        }
        // At 100 Hz only the bands whose upper edge is below 45 Hz.
        assert_eq!(third_octave_bands(100.0).last().unwrap().nominal_hz, 40.0);
    }

    #[test]
    fn a_sine_lands_in_its_band() {
        let rate = 1000.0;
        let mut analyser = ThirdOctaveAnalyser::new(rate, 5000).unwrap();
        for n in 0..65_000 {
            analyser.push((2.0 * PI * 4.0 * n as f64 / rate).sin());
        }
        let bands = analyser.finish();
        let (band, rms) = bands
            .iter()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .copied()
            .unwrap();
        assert_eq!(band.nominal_hz, 4.0);
        assert!((rms - 0.5f64.sqrt()).abs() < 0.01, "{rms}");
    }
}
