//! The dose of one axis during a shift: what it has reached so far, where it will be at the
//! shift's end if the present level goes on, and how long until it reaches a value.
//!
//! Both measures follow the Directive 2002/44/EC and ISO 2631-1 as `assess` applies them: the
//! A(8) is k·a_w·√(T/8 h) with a_w the energy-equivalent weighted r.m.s., the exposure VDV
//! is k·(∫a_w⁴ dt)^¼. Time the stream did not cover (a gap) counts at the level measured so
//! far, as `assess` extrapolates a record to its daily hours; the rest of the shift counts
//! at the present level (the last minute's, by default).

use serde::{Deserialize, Serialize};

use crate::iso2631::{
    EU_ACTION_VALUE_A8, EU_ACTION_VALUE_VDV, EU_LIMIT_VALUE_A8, EU_LIMIT_VALUE_VDV,
    REFERENCE_DURATION_H,
};

/// The values a dose is held against: the EU action and limit values unless set otherwise.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Thresholds {
    /// m/s².
    pub a8_action: f64,
    pub a8_limit: f64,
    /// m/s^1.75.
    pub vdv_action: f64,
    pub vdv_limit: f64,
}

impl Default for Thresholds {
    fn default() -> Self {
        Thresholds {
            a8_action: EU_ACTION_VALUE_A8,
            a8_limit: EU_LIMIT_VALUE_A8,
            vdv_action: EU_ACTION_VALUE_VDV,
            vdv_limit: EU_LIMIT_VALUE_VDV,
        }
    }
}

/// One axis's dose so far and its present level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisDose {
    /// The health factor k (1.4 for x and y, 1 for z).
    pub k: f64,
    /// The energy-equivalent weighted r.m.s. of the samples so far, m/s².
    pub a_w: f64,
    /// The VDV of the samples so far, m/s^1.75.
    pub vdv: f64,
    /// The time the samples cover, s.
    pub measured_s: f64,
    /// The shift's time so far, gaps included, s.
    pub elapsed_s: f64,
    /// The present level: the weighted mean square, (m/s²)², and mean fourth power,
    /// (m/s²)⁴, of the recent samples.
    pub present_square: f64,
    pub present_fourth: f64,
}

const REFERENCE_S: f64 = REFERENCE_DURATION_H * 3600.0;

impl AxisDose {
    /// ∫a_w² dt over the shift so far, gaps at the level so far, (m/s²)²·s.
    fn energy(&self) -> f64 {
        if self.measured_s > 0.0 {
            self.a_w * self.a_w * self.elapsed_s
        } else {
            0.0
        }
    }

    /// ∫a_w⁴ dt over the shift so far, gaps at the level so far, m⁴/s⁷.
    fn fourth(&self) -> f64 {
        if self.measured_s > 0.0 {
            self.vdv.powi(4) * self.elapsed_s / self.measured_s
        } else {
            0.0
        }
    }

    /// The partial A(8) reached so far, m/s².
    pub fn a8(&self) -> f64 {
        self.k * (self.energy() / REFERENCE_S).sqrt()
    }

    /// The exposure VDV reached so far, m/s^1.75.
    pub fn vdv_so_far(&self) -> f64 {
        self.k * self.fourth().powf(0.25)
    }

    /// The time left in a shift of `shift_s`, s.
    fn remaining_s(&self, shift_s: f64) -> f64 {
        (shift_s - self.elapsed_s).max(0.0)
    }

    /// The A(8) at the end of a shift of `shift_s` if the present level goes on, m/s².
    pub fn a8_projected(&self, shift_s: f64) -> f64 {
        let energy = self.energy() + self.present_square * self.remaining_s(shift_s);
        self.k * (energy / REFERENCE_S).sqrt()
    }

    /// The exposure VDV at the end of a shift of `shift_s` at the present level, m/s^1.75.
    pub fn vdv_projected(&self, shift_s: f64) -> f64 {
        let fourth = self.fourth() + self.present_fourth * self.remaining_s(shift_s);
        self.k * fourth.powf(0.25)
    }

    /// The hours from now at the present level until the A(8) reaches `value`: 0 when it has,
    /// `None` when the present level is zero (it never will).
    pub fn hours_to_a8(&self, value: f64) -> Option<f64> {
        let target = (value / self.k).powi(2) * REFERENCE_S;
        hours_to(target, self.energy(), self.present_square)
    }

    /// The hours from now at the present level until the exposure VDV reaches `value`.
    pub fn hours_to_vdv(&self, value: f64) -> Option<f64> {
        let target = (value / self.k).powi(4);
        hours_to(target, self.fourth(), self.present_fourth)
    }
}

/// The hours until `reached`, growing by `rate` a second, gets to `target`.
fn hours_to(target: f64, reached: f64, rate: f64) -> Option<f64> {
    if reached >= target {
        Some(0.0)
    } else if rate > 0.0 {
        Some((target - reached) / rate / 3600.0)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn steady(level: f64, elapsed_h: f64) -> AxisDose {
        // A steady sine of amplitude √2·level: mean square level², mean fourth power
        // 1.5·level⁴ (the sine's ⟨sin⁴⟩ = 3/8, times (√2)⁴ = 4).
        AxisDose {
            k: 1.0,
            a_w: level,
            vdv: (1.5 * level.powi(4) * elapsed_h * 3600.0).powf(0.25),
            measured_s: elapsed_h * 3600.0,
            elapsed_s: elapsed_h * 3600.0,
            present_square: level * level,
            present_fourth: 1.5 * level.powi(4),
        }
    }

    #[test]
    fn a_steady_level_projects_to_what_a_whole_shift_at_it_gives() {
        let dose = steady(0.6, 2.0);
        // A(8) = a_w √(T/8 h): 0.6 at 8 h; after 2 h, 0.3.
        assert!((dose.a8() - 0.3).abs() < 1e-12);
        assert!((dose.a8_projected(8.0 * 3600.0) - 0.6).abs() < 1e-12);
        // The action value 0.5 m/s² at 0.6 m/s² is reached after 8·(0.5/0.6)² h.
        let hours = dose.hours_to_a8(0.5).unwrap();
        assert!((hours - (8.0 * (0.5f64 / 0.6).powi(2) - 2.0)).abs() < 1e-9);
        // VDV grows as T^¼: the whole shift's VDV is (1.5·a⁴·8 h)^¼.
        let whole = (1.5 * 0.6f64.powi(4) * 8.0 * 3600.0).powf(0.25);
        assert!((dose.vdv_projected(8.0 * 3600.0) - whole).abs() < 1e-9);
        let to_vdv = dose.hours_to_vdv(whole).unwrap();
        assert!((to_vdv - 6.0).abs() < 1e-9, "{to_vdv}");
    }

    #[test]
    fn a_gap_counts_at_the_level_so_far_and_a_quiet_present_never_reaches_a_value() {
        let mut dose = steady(0.6, 2.0);
        dose.elapsed_s = 3.0 * 3600.0;
        assert!((dose.a8() - 0.6 * (3.0f64 / 8.0).sqrt()).abs() < 1e-12);
        dose.present_square = 0.0;
        dose.present_fourth = 0.0;
        assert_eq!(dose.hours_to_a8(0.5), None);
        assert_eq!(dose.hours_to_a8(0.1), Some(0.0));
        // The health factor scales every measure.
        let mut lateral = steady(0.6, 8.0);
        lateral.k = 1.4;
        assert!((lateral.a8() - 0.84).abs() < 1e-12);
    }
}
