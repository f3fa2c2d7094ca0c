//! Axis ranges, tick positions and tick labels.
//!
//! [`Axis`] is a plotters coordinate: values are plotted linearly between `lo` and `hi`. On a log
//! axis those values are decimal exponents (`log10(y)`), and the ticks and labels are those of the
//! underlying quantity (1, 2, 5 times powers of ten, or every n-th decade).

use std::ops::Range;

use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged, ValueFormatter};

/// One axis: a linear range `lo..hi` (in decades when `log`), with `lo < hi`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    pub lo: f64,
    pub hi: f64,
    pub log: bool,
    /// The number of labelled ticks asked for (also used to pick the label precision).
    pub labels: usize,
}

/// Relative padding added to each side of a y range.
pub const Y_PADDING: f64 = 0.05;

impl Axis {
    /// A linear axis spanning `min..=max` exactly (a flat range is widened around its value).
    pub fn tight(min: f64, max: f64) -> Axis {
        let (lo, hi) = widen_flat(min, max);
        Axis {
            lo,
            hi,
            log: false,
            labels: 8,
        }
    }

    /// A linear axis over `min..=max` with [`Y_PADDING`] on each side.
    pub fn padded(min: f64, max: f64) -> Axis {
        let (lo, hi) = widen_flat(min, max);
        let pad = (hi - lo) * if min < max { Y_PADDING } else { 0.0 };
        Axis {
            lo: lo - pad,
            hi: hi + pad,
            log: false,
            labels: 6,
        }
    }

    /// A log axis over the positive values `min..=max` (not exponents), padded by [`Y_PADDING`]
    /// of the span in decades; a flat range becomes half a decade each side.
    pub fn log_padded(min: f64, max: f64) -> Axis {
        debug_assert!(min > 0.0 && max >= min);
        let (a, b) = (min.log10(), max.log10());
        let (lo, hi) = if b - a < 1e-9 {
            (a - 0.5, b + 0.5)
        } else {
            let pad = (b - a) * Y_PADDING;
            (a - pad, b + pad)
        };
        Axis {
            lo,
            hi,
            log: true,
            labels: 6,
        }
    }

    /// Tick positions (in axis values), at most `max` of them if possible.
    pub fn ticks(&self, max: usize) -> Vec<f64> {
        let max = max.max(2);
        if self.log {
            log_ticks(self.lo, self.hi, max)
        } else {
            linear_ticks(self.lo, self.hi, max).0
        }
    }

    /// The label for the tick at axis value `v`.
    pub fn label(&self, v: f64) -> String {
        if self.log {
            log_label(v)
        } else {
            let (_, step) = linear_ticks(self.lo, self.hi, self.labels.max(2));
            linear_label(v, step, self.lo.abs().max(self.hi.abs()))
        }
    }

    /// All tick labels at the configured label count (for sizing the label area).
    pub fn labels_text(&self) -> Vec<String> {
        self.ticks(self.labels)
            .into_iter()
            .map(|v| self.label(v))
            .collect()
    }
}

/// Widens a flat range around its value: ±5 % of it, or ±1 around zero.
fn widen_flat(min: f64, max: f64) -> (f64, f64) {
    if max > min {
        (min, max)
    } else {
        let half = if min == 0.0 {
            1.0
        } else {
            min.abs() * Y_PADDING
        };
        (min - half, max + half)
    }
}

/// Multiples of the smallest step from 1, 2, 5 × 10^k giving at most `max` ticks in `lo..=hi`;
/// returns the ticks and the step.
fn linear_ticks(lo: f64, hi: f64, max: usize) -> (Vec<f64>, f64) {
    let span = hi - lo;
    if span.is_nan() || span <= 0.0 || !span.is_finite() {
        return (vec![lo], 1.0);
    }
    let mut exp = (span / max as f64).log10().floor() as i32 - 1;
    loop {
        for m in [1.0, 2.0, 5.0] {
            let step = m * 10f64.powi(exp);
            let first = (lo / step - 1e-9).ceil();
            let last = (hi / step + 1e-9).floor();
            let count = last - first + 1.0;
            if count <= max as f64 {
                let ticks = (0..count.max(0.0) as usize)
                    .map(|i| {
                        let v = (first + i as f64) * step;
                        // Avoid "-0" and 1e-17 noise at zero.
                        if v.abs() < step * 1e-9 {
                            0.0
                        } else {
                            v
                        }
                    })
                    .collect();
                return (ticks, step);
            }
        }
        exp += 1;
    }
}

/// Ticks on a log axis (`lo`, `hi` in decades): the densest of "1…9 per decade", "1, 2, 5 per
/// decade" and "every k-th decade" with at least two and at most `max` ticks; on a range too
/// narrow for any of them, round linear ticks of the quantity itself.
fn log_ticks(lo: f64, hi: f64, max: usize) -> Vec<f64> {
    let in_range = |v: &f64| *v >= lo - 1e-9 && *v <= hi + 1e-9;
    let decades = || (lo.floor() as i64 - 1)..=(hi.ceil() as i64);
    let with_mantissas = |ms: &[f64]| -> Vec<f64> {
        decades()
            .flat_map(|d| ms.iter().map(move |m| d as f64 + m.log10()))
            .filter(in_range)
            .collect()
    };
    let fits = |t: &Vec<f64>| t.len() >= 2 && t.len() <= max;
    let all = with_mantissas(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
    if fits(&all) {
        return all;
    }
    let one_two_five = with_mantissas(&[1.0, 2.0, 5.0]);
    if fits(&one_two_five) {
        return one_two_five;
    }
    let mut every = 1i64;
    loop {
        let ticks: Vec<f64> = decades()
            .filter(|d| d.rem_euclid(every) == 0)
            .map(|d| d as f64)
            .filter(in_range)
            .collect();
        if fits(&ticks) {
            return ticks;
        }
        if ticks.len() < 2 {
            break;
        }
        every = match every {
            1 => 2,
            2 => 5,
            e => e * 2,
        };
    }
    linear_ticks(10f64.powf(lo), 10f64.powf(hi), max)
        .0
        .into_iter()
        .filter(|v| *v > 0.0)
        .map(f64::log10)
        .filter(in_range)
        .collect()
}

/// A linear tick label with as many decimals as the step needs; scientific notation for very
/// large or very small magnitudes.
fn linear_label(v: f64, step: f64, magnitude: f64) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    let step_exp = step.log10().floor() as i32;
    if !(1e-3..1e5).contains(&magnitude) {
        let v_exp = v.abs().log10().floor() as i32;
        let digits = (v_exp - step_exp).clamp(0, 6) as usize;
        let s = format!("{:.*e}", digits, v);
        return tidy_scientific(&s);
    }
    let decimals = (-step_exp).max(0) as usize;
    format!("{:.*}", decimals, v)
}

/// "1.50e-5" → "1.5e-5", "2e0" → "2"; also writes the exponent with a minus sign only.
fn tidy_scientific(s: &str) -> String {
    match s.split_once('e') {
        Some((mantissa, exp)) => {
            let mantissa = if mantissa.contains('.') {
                mantissa.trim_end_matches('0').trim_end_matches('.')
            } else {
                mantissa
            };
            if exp == "0" {
                mantissa.to_string()
            } else {
                format!("{mantissa}e{exp}")
            }
        }
        None => s.to_string(),
    }
}

/// A label for the log-axis tick at exponent `v`: plain numbers from 0.01 to 1000, otherwise
/// `10⁻³` or `2×10⁻³` (three significant digits at most).
fn log_label(v: f64) -> String {
    let value = 10f64.powf(v);
    let mut decade = value.log10().floor();
    // Guard against 10^-3 evaluating to 0.000999….
    if 10f64.powf(decade + 1.0) <= value * (1.0 + 1e-9) {
        decade += 1.0;
    }
    let d = decade as i32;
    if (-2..=3).contains(&d) {
        return significant(value, 3);
    }
    let mantissa = value / 10f64.powi(d);
    let power = format!("10{}", superscript(d));
    let m = significant(mantissa, 3);
    if m == "1" {
        power
    } else {
        format!("{m}×{power}")
    }
}

/// `v` (positive) with at most `digits` significant digits, trailing zeros dropped.
fn significant(v: f64, digits: i32) -> String {
    let decimals = (digits - 1 - v.log10().floor() as i32).max(0) as usize;
    let s = format!("{:.*}", decimals, v);
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

fn superscript(n: i32) -> String {
    n.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            '9' => '⁹',
            other => other,
        })
        .collect()
}

impl Ranged for Axis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let t = (value - self.lo) / (self.hi - self.lo);
        let pixels = (limit.1 - limit.0) as f64;
        let p = limit.0 as f64 + t * pixels;
        p.round().clamp(-1e7, 1e7) as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        self.ticks(hint.max_num_points())
    }

    fn range(&self) -> Range<f64> {
        self.lo..self.hi
    }
}

impl ValueFormatter<f64> for Axis {
    fn format_ext(&self, value: &f64) -> String {
        self.label(*value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_ticks_are_round_and_bounded() {
        let (t, step) = linear_ticks(0.0, 10.0, 6);
        assert_eq!(step, 2.0);
        assert_eq!(t, vec![0.0, 2.0, 4.0, 6.0, 8.0, 10.0]);
        let (t, step) = linear_ticks(-0.013, 0.021, 8);
        assert_eq!(step, 0.005);
        assert!(t.len() <= 8 && t.contains(&0.0));
    }

    #[test]
    fn linear_labels_use_the_step_precision() {
        let a = Axis::tight(0.0, 1.0);
        let labels: Vec<_> = a.labels_text();
        assert!(labels.contains(&"0.2".to_string()), "{labels:?}");
        assert!(!labels.iter().any(|l| l.contains("0000")), "{labels:?}");
        assert_eq!(linear_label(3e-5, 1e-5, 5e-5), "3e-5");
        assert_eq!(linear_label(250000.0, 50000.0, 3e5), "2.5e5");
        assert_eq!(linear_label(-0.5, 0.1, 1.0), "-0.5");
    }

    #[test]
    fn flat_ranges_are_widened() {
        let a = Axis::padded(5.0, 5.0);
        assert!(a.lo < 5.0 && a.hi > 5.0);
        assert!((a.hi - a.lo - 0.5).abs() < 1e-12);
        let z = Axis::padded(0.0, 0.0);
        assert_eq!((z.lo, z.hi), (-1.0, 1.0));
        let l = Axis::log_padded(3.0, 3.0);
        assert!((l.hi - l.lo - 1.0).abs() < 1e-12);
    }

    #[test]
    fn log_ticks_cover_narrow_and_wide_ranges() {
        // Inside one decade: still at least two ticks.
        let t = log_ticks(2f64.log10(), 8f64.log10(), 6);
        assert!(t.len() >= 2, "{t:?}");
        // Many decades: every k-th decade, within the limit.
        let t = log_ticks(-12.0, 0.0, 6);
        assert!(t.len() <= 6 && t.len() >= 2, "{t:?}");
        assert!(t.iter().all(|v| v.fract() == 0.0));
        // Narrower than the gap between 1…9 ticks: round linear ticks of the quantity.
        let t = log_ticks(2.1f64.log10(), 2.9f64.log10(), 6);
        assert!(t.len() >= 2 && t.len() <= 6, "{t:?}");
        let labels: Vec<_> = t.iter().map(|v| log_label(*v)).collect();
        assert!(labels.contains(&"2.4".to_string()), "{labels:?}");
        // Two decades: 1, 2, 5 or decades.
        let t = log_ticks(-3.0, -1.0, 8);
        assert!(t.len() <= 8 && t.len() >= 3, "{t:?}");
    }

    #[test]
    fn log_labels() {
        assert_eq!(log_label(-6.0), "10⁻⁶");
        assert_eq!(log_label(-6.0 + 2f64.log10()), "2×10⁻⁶");
        assert_eq!(log_label(0.0), "1");
        assert_eq!(log_label(-2.0), "0.01");
        assert_eq!(log_label(-1.0 + 5f64.log10()), "0.5");
        assert_eq!(log_label(2.0 + 2f64.log10()), "200");
        assert_eq!(log_label(5.0), "10⁵");
    }
}
