//! A random road profile of ISO 8608:2016 class A–H as a function of distance, for the
//! half-car model, as the tyre feels it.
//!
//! The displacement PSD is Gd(n) = Gd(n0)·(n/n0)^−2 with n0 = 0.1 cycles/m; Gd(n0) is the
//! geometric mean of the class (A: 16e-6 m³, each class four times the one before, H:
//! 262144e-6 m³; ISO 8608 Table 1). The standard classifies roads over
//! 0.011 ≤ n ≤ 2.83 cycles/m; the profile goes on, with the same law, to 10 cycles/m
//! (wavelengths down to 0.1 m), because a tyre still transmits wavelengths shorter than
//! 0.35 m, and the seat feels them (at 1.39 m/s, 2.83 cycles/m is 3.9 Hz, below Wk's 4–8 Hz
//! peak). What the tyre does not transmit it filters by its contact patch (enveloping): the
//! profile is averaged over the contact length Lc, the moving average that the International
//! Roughness Index applies for a car tyre (250 mm; ASTM E1926, Sayers and Karamihas, *The
//! Little Book of Profiling*, 1998). Its transfer is sin(π n Lc)/(π n Lc), applied to each
//! line; Lc = 0 leaves the profile as synthesised.
//!
//! The profile is a sum of cosines at the lines n_k = k/L of a periodic road of length
//! L = 131072 × 0.025 m = 3276.8 m, with amplitudes √(2·Gd(n_k)·Δn) and phases drawn from
//! ChaCha20 (stream 1 of the seed, apart from the force sequence's stream 0), one per line in
//! order, so the lines below 2.83 cycles/m have the phases they had on the shorter band.
//! Heights and slopes are synthesised on the 0.025 m grid by inverse FFT and read between
//! grid points by cubic Hermite interpolation, so the height is a smooth, deterministic
//! function of distance: the rear wheel meets the front wheel's road a wheelbase later,
//! whatever the master's steps.

use num_complex::Complex64;
use rand_chacha::ChaCha20Rng;
use rand_core::{Rng, SeedableRng};

/// Points of the periodic grid.
pub const ROAD_POINTS: usize = 1 << 17;
/// Grid spacing, m.
pub const ROAD_SPACING: f64 = 0.025;
/// Reference spatial frequency n0, cycles/m.
pub const REFERENCE_SPATIAL_FREQUENCY: f64 = 0.1;
/// The spatial frequencies ISO 8608 classifies roads over, cycles/m.
pub const CLASSIFICATION_RANGE: (f64, f64) = (0.011, 2.83);
/// The spatial frequencies of the profile, cycles/m: the classification range, extended to
/// the wavelengths a tyre still transmits.
pub const SPATIAL_FREQUENCY_RANGE: (f64, f64) = (0.011, 10.0);

/// The contact patch's averaging of a line of spatial frequency `frequency` (cycles/m) for a
/// contact length `contact_length` (m): sin(π n Lc)/(π n Lc), 1 at Lc = 0.
pub fn enveloping(frequency: f64, contact_length: f64) -> f64 {
    let argument = std::f64::consts::PI * frequency * contact_length;
    if argument == 0.0 {
        1.0
    } else {
        libm::sin(argument) / argument
    }
}

/// Gd(n0) of a class, 1 (A) to 8 (H): the geometric mean of its range, m³.
pub fn class_value(road_class: u8) -> f64 {
    16e-6 * 4f64.powi(i32::from(road_class.clamp(1, 8)) - 1)
}

/// The bounds of a class's Gd(n0): the geometric means of the neighbouring classes' values,
/// m³ (class A from 0, class H unbounded above in the standard; here ×2 either side).
pub fn class_bounds(road_class: u8) -> (f64, f64) {
    let value = class_value(road_class);
    (value / 2.0, value * 2.0)
}

/// A generated profile, shared by the simulations of one instance.
#[derive(Debug, Clone, PartialEq)]
pub struct RoadProfile {
    seed: i32,
    road_class: u8,
    contact_length: f64,
    /// The distance (m) to the track this profile is the parallel, right-hand one of (see
    /// [`RoadProfile::generate_right_track`]); `None` for the left (or only) track.
    right_track_width: Option<f64>,
    heights: Vec<f64>,
    slopes: Vec<f64>,
}

impl RoadProfile {
    /// The profile of `seed` and `road_class` (1 to 8), enveloped over `contact_length` (m).
    pub fn generate(seed: i32, road_class: u8, contact_length: f64) -> RoadProfile {
        RoadProfile::synthesise(seed, road_class, contact_length, None)
    }

    /// The track parallel to [`RoadProfile::generate`]'s, `track_width` (m) to its right, on
    /// an isotropic road: each line of spatial frequency n is γ(n) times the left track's
    /// line plus √(1 − γ²) times a line of independent phase (ChaCha20 stream 2 of the seed),
    /// with γ the isotropic coherence of [`super::parallel_tracks::isotropic_coherence`]. So
    /// the track has the same spectrum, and its cross-spectrum with the left one is γ times
    /// it, in expectation.
    pub fn generate_right_track(
        seed: i32,
        road_class: u8,
        contact_length: f64,
        track_width: f64,
    ) -> RoadProfile {
        RoadProfile::synthesise(seed, road_class, contact_length, Some(track_width))
    }

    fn synthesise(
        seed: i32,
        road_class: u8,
        contact_length: f64,
        right_track_width: Option<f64>,
    ) -> RoadProfile {
        let mut generator = ChaCha20Rng::seed_from_u64(i64::from(seed) as u64);
        generator.set_stream(1);
        let mut other_generator = right_track_width.map(|_| {
            let mut other = ChaCha20Rng::seed_from_u64(i64::from(seed) as u64);
            other.set_stream(2);
            other
        });
        let draw_phase = |generator: &mut ChaCha20Rng| {
            2.0 * std::f64::consts::PI * ((generator.next_u64() >> 11) as f64 / (1u64 << 53) as f64)
        };
        let length = ROAD_POINTS as f64 * ROAD_SPACING;
        let line_spacing = 1.0 / length;
        let reference = class_value(road_class);
        let mut height_spectrum = vec![Complex64::new(0.0, 0.0); ROAD_POINTS];
        let mut slope_spectrum = vec![Complex64::new(0.0, 0.0); ROAD_POINTS];
        for (line, (height, slope)) in height_spectrum
            .iter_mut()
            .zip(slope_spectrum.iter_mut())
            .enumerate()
            .take(ROAD_POINTS / 2)
            .skip(1)
        {
            // One phase per line, drawn in order whether or not the line is used, so the
            // phases do not depend on the frequency range.
            let phase = draw_phase(&mut generator);
            let other_phase = other_generator.as_mut().map(draw_phase);
            let frequency = line as f64 * line_spacing;
            if frequency < SPATIAL_FREQUENCY_RANGE.0 || frequency > SPATIAL_FREQUENCY_RANGE.1 {
                continue;
            }
            let density = reference * (frequency / REFERENCE_SPATIAL_FREQUENCY).powi(-2);
            let amplitude =
                (2.0 * density * line_spacing).sqrt() * enveloping(frequency, contact_length);
            // libm's sine and cosine, the same on every platform (see excitation.rs).
            let (sine, cosine) = libm::sincos(phase);
            *height = match (right_track_width, other_phase) {
                (Some(track_width), Some(other_phase)) => {
                    let coherence =
                        super::parallel_tracks::isotropic_coherence(frequency, track_width);
                    let independent = libm::sqrt(1.0 - coherence * coherence);
                    let (other_sine, other_cosine) = libm::sincos(other_phase);
                    Complex64::new(
                        amplitude * (coherence * cosine + independent * other_cosine),
                        amplitude * (coherence * sine + independent * other_sine),
                    )
                }
                _ => Complex64::new(amplitude * cosine, amplitude * sine),
            };
            *slope = *height * Complex64::new(0.0, 2.0 * std::f64::consts::PI * frequency);
        }
        super::inverse_fft::inverse_in_place(&mut height_spectrum);
        super::inverse_fft::inverse_in_place(&mut slope_spectrum);
        RoadProfile {
            seed,
            road_class,
            contact_length,
            right_track_width,
            heights: height_spectrum.iter().map(|value| value.re).collect(),
            slopes: slope_spectrum.iter().map(|value| value.re).collect(),
        }
    }

    /// Whether this is the (left) profile of `seed`, `road_class` and `contact_length`.
    pub fn matches(&self, seed: i32, road_class: u8, contact_length: f64) -> bool {
        self.right_track_width.is_none() && self.has_road(seed, road_class, contact_length)
    }

    /// Whether this is the right track `track_width` (m) from the profile of `seed`,
    /// `road_class` and `contact_length`.
    pub fn matches_right_track(
        &self,
        seed: i32,
        road_class: u8,
        contact_length: f64,
        track_width: f64,
    ) -> bool {
        self.right_track_width
            .is_some_and(|width| width.to_bits() == track_width.to_bits())
            && self.has_road(seed, road_class, contact_length)
    }

    fn has_road(&self, seed: i32, road_class: u8, contact_length: f64) -> bool {
        self.seed == seed
            && self.road_class == road_class
            && self.contact_length.to_bits() == contact_length.to_bits()
    }

    /// The period of the road, m.
    pub fn length(&self) -> f64 {
        ROAD_POINTS as f64 * ROAD_SPACING
    }

    /// The heights on the grid (for analysis).
    pub fn grid_heights(&self) -> &[f64] {
        &self.heights
    }

    /// Height (m) and slope dh/dx at distance `distance` (m, any real number).
    pub fn evaluate(&self, distance: f64) -> (f64, f64) {
        let position = (distance / ROAD_SPACING).rem_euclid(ROAD_POINTS as f64);
        let index = (position.floor() as usize).min(ROAD_POINTS - 1);
        let next = (index + 1) % ROAD_POINTS;
        let t = position - index as f64;
        let (h0, h1) = (self.heights[index], self.heights[next]);
        let (m0, m1) = (
            self.slopes[index] * ROAD_SPACING,
            self.slopes[next] * ROAD_SPACING,
        );
        let (t2, t3) = (t * t, t * t * t);
        let height = (2.0 * t3 - 3.0 * t2 + 1.0) * h0
            + (t3 - 2.0 * t2 + t) * m0
            + (-2.0 * t3 + 3.0 * t2) * h1
            + (t3 - t2) * m1;
        let slope = ((6.0 * t2 - 6.0 * t) * h0
            + (3.0 * t2 - 4.0 * t + 1.0) * m0
            + (-6.0 * t2 + 6.0 * t) * h1
            + (3.0 * t2 - 2.0 * t) * m1)
            / ROAD_SPACING;
        (height, slope)
    }
}

/// The last few road profiles an instance made, the most recently used first. A design
/// search that runs every design on several road samples (seeds), and an importer that
/// runs a few seeds in turn, reuse them instead of making each again (a profile takes
/// milliseconds to make, longer than a 10 s run of the half-car).
#[derive(Debug, Clone, Default)]
pub struct RoadCache {
    profiles: Vec<std::sync::Arc<RoadProfile>>,
}

impl RoadCache {
    /// How many profiles are kept (about 2 MiB each).
    pub const CAPACITY: usize = 4;

    /// The right track `track_width` (m) from the profile of `seed`, `road_class` and
    /// `contact_length`, if one is kept.
    pub fn find_right_track(
        &self,
        seed: i32,
        road_class: u8,
        contact_length: f64,
        track_width: f64,
    ) -> Option<std::sync::Arc<RoadProfile>> {
        self.profiles
            .iter()
            .find(|profile| {
                profile.matches_right_track(seed, road_class, contact_length, track_width)
            })
            .cloned()
    }

    /// The profile of `seed`, `road_class` and `contact_length`, if one is kept.
    pub fn find(
        &self,
        seed: i32,
        road_class: u8,
        contact_length: f64,
    ) -> Option<std::sync::Arc<RoadProfile>> {
        self.profiles
            .iter()
            .find(|profile| profile.matches(seed, road_class, contact_length))
            .cloned()
    }

    /// Keeps `profile` as the most recently used, dropping the least recently used beyond
    /// [`RoadCache::CAPACITY`].
    pub fn keep(&mut self, profile: std::sync::Arc<RoadProfile>) {
        self.profiles
            .retain(|kept| !std::sync::Arc::ptr_eq(kept, &profile));
        self.profiles.insert(0, profile);
        self.profiles.truncate(Self::CAPACITY);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_profile_is_reproducible_and_depends_on_seed_and_class() {
        let first = RoadProfile::generate(1, 3, 0.0);
        assert_eq!(first, RoadProfile::generate(1, 3, 0.0));
        assert_ne!(
            first.grid_heights(),
            RoadProfile::generate(2, 3, 0.0).grid_heights()
        );
        // Class D is class C scaled by 2 in height (4 in PSD), with the same phases.
        let class_d = RoadProfile::generate(1, 4, 0.0);
        for (c, d) in first
            .grid_heights()
            .iter()
            .zip(class_d.grid_heights())
            .take(100)
        {
            assert!((d - 2.0 * c).abs() < 1e-12);
        }
    }

    /// The enveloped road is the raw road with each line scaled by sin(π n Lc)/(π n Lc): its
    /// spectrum divided by the raw one's, line by line, inside and beyond ISO 8608's band.
    #[test]
    fn the_contact_patch_scales_each_line_by_its_moving_average() {
        let contact_length = 0.3;
        let raw = RoadProfile::generate(9, 5, 0.0);
        let enveloped = RoadProfile::generate(9, 5, contact_length);
        let spectrum = |profile: &RoadProfile| {
            let mut values: Vec<Complex64> = profile
                .grid_heights()
                .iter()
                .map(|&height| Complex64::new(height, 0.0))
                .collect();
            rustfft::FftPlanner::new()
                .plan_fft_forward(ROAD_POINTS)
                .process(&mut values);
            values
        };
        let (raw, enveloped) = (spectrum(&raw), spectrum(&enveloped));
        let length = ROAD_POINTS as f64 * ROAD_SPACING;
        for frequency in [0.05, 1.0, 2.5, 3.0, 5.0, 9.5] {
            let line = (frequency * length).round() as usize;
            let ratio = enveloped[line] / raw[line];
            // Written from the formula, not from `enveloping`.
            let argument = std::f64::consts::PI * (line as f64 / length) * contact_length;
            let expected = argument.sin() / argument;
            assert!(
                (ratio.re - expected).abs() < 1e-9 && ratio.im.abs() < 1e-9,
                "n = {frequency}: {ratio} against {expected}"
            );
        }
        // Beyond 10 cycles/m there is nothing.
        let line = (12.0 * length) as usize;
        assert!(raw[line].norm() < 1e-12 * raw[(length) as usize].norm());
    }

    #[test]
    fn interpolation_meets_the_grid_and_its_slope_is_the_derivative() {
        let profile = RoadProfile::generate(4, 3, 0.3);
        for index in [0usize, 17, 40_000] {
            let (height, slope) = profile.evaluate(index as f64 * ROAD_SPACING);
            assert!((height - profile.heights[index]).abs() < 1e-15);
            assert!((slope - profile.slopes[index]).abs() < 1e-12);
        }
        let (x, h) = (12.3456, 1e-6);
        let numeric = (profile.evaluate(x + h).0 - profile.evaluate(x - h).0) / (2.0 * h);
        assert!(
            (numeric - profile.evaluate(x).1).abs() < 1e-6 * profile.evaluate(x).1.abs().max(1e-3)
        );
        // Periodic: one road length further is the same road.
        assert!(
            (profile.evaluate(-3.0).0 - profile.evaluate(profile.length() - 3.0).0).abs() < 1e-12
        );
    }

    /// The cache hands back the profile it was given for the same seed, class and contact
    /// length, keeps the four most recently used, and drops the oldest.
    #[test]
    fn the_cache_keeps_the_four_most_recently_used_profiles() {
        use std::sync::Arc;
        let mut cache = RoadCache::default();
        let profiles: Vec<Arc<RoadProfile>> = (1..=5)
            .map(|seed| Arc::new(RoadProfile::generate(seed, 3, 0.35)))
            .collect();
        for profile in &profiles[..4] {
            cache.keep(profile.clone());
        }
        // Seed 1 used again: it becomes the most recent, and seed 2 the oldest.
        cache.keep(cache.find(1, 3, 0.35).unwrap());
        cache.keep(profiles[4].clone());
        assert!(Arc::ptr_eq(&cache.find(1, 3, 0.35).unwrap(), &profiles[0]));
        assert!(cache.find(2, 3, 0.35).is_none());
        for seed in 3..=5 {
            assert!(Arc::ptr_eq(
                &cache.find(seed, 3, 0.35).unwrap(),
                &profiles[seed as usize - 1]
            ));
        }
        assert!(cache.find(3, 4, 0.35).is_none());
        assert!(cache.find(3, 3, 0.30).is_none());
    }

    /// The right track has the left one's spectrum, and their cross-spectrum is the
    /// isotropic coherence times it: in bands of lines, mean(R·L̄)/mean(|L|²) is the band's
    /// mean coherence, and mean(|R|²)/mean(|L|²) is 1, within four standard deviations of
    /// the random phases' scatter.
    #[test]
    fn the_right_track_has_the_isotropic_coherence_with_the_left_one() {
        let width = 1.5;
        let left = RoadProfile::generate(12, 5, 0.25);
        let right = RoadProfile::generate_right_track(12, 5, 0.25, width);
        assert_eq!(
            right,
            RoadProfile::generate_right_track(12, 5, 0.25, width),
            "reproducible"
        );
        assert!(right.matches_right_track(12, 5, 0.25, width) && !right.matches(12, 5, 0.25));
        let spectrum = |profile: &RoadProfile| {
            let mut values: Vec<Complex64> = profile
                .grid_heights()
                .iter()
                .map(|&height| Complex64::new(height, 0.0))
                .collect();
            rustfft::FftPlanner::new()
                .plan_fft_forward(ROAD_POINTS)
                .process(&mut values);
            values
        };
        let (left, right) = (spectrum(&left), spectrum(&right));
        let length = ROAD_POINTS as f64 * ROAD_SPACING;
        let mut bands = 0;
        let mut band_start = 0.011;
        while band_start < 3.0 {
            let band_end = band_start * 1.5;
            let lines: Vec<usize> = ((band_start * length).ceil() as usize
                ..(band_end * length).ceil() as usize)
                .collect();
            let count = lines.len() as f64;
            let (mut cross, mut left_power, mut right_power, mut coherence) = (0.0, 0.0, 0.0, 0.0);
            let mut independence = 0.0;
            for &line in &lines {
                let frequency = line as f64 / length;
                let gamma = super::super::parallel_tracks::isotropic_coherence(frequency, width);
                cross += (right[line] * left[line].conj()).re;
                left_power += left[line].norm_sqr();
                right_power += right[line].norm_sqr();
                coherence += gamma;
                independence += (1.0 - gamma * gamma).sqrt();
            }
            let (measured, expected) = (cross / left_power, coherence / count);
            // The scatter of a mean of s·cos(uniform phase) over the band's lines.
            let scatter = (independence / count) / (2.0 * count).sqrt();
            assert!(
                (measured - expected).abs() < 4.0 * scatter + 1e-12,
                "{band_start:.3}-{band_end:.3} cycles/m: {measured:.4} against {expected:.4}"
            );
            let power = right_power / left_power;
            assert!(
                (power - 1.0).abs() < 8.0 * scatter + 1e-12,
                "{band_start:.3} cycles/m: power ratio {power:.4}"
            );
            bands += 1;
            band_start = band_end;
        }
        assert!(bands > 10);
    }
}
