//! Axis ranges, and the tick values and labels plotters draws on them.
//!
//! A linear axis is a plain `lo..hi` range with plotters' round key points (1, 2, 5 × 10ⁿ); a
//! log axis is plotters' `LogCoord` (`(lo..hi).log_scale()`) with its key points: powers of ten,
//! and 2…9 times them where there is room. On a log range too narrow to hold two of those, the
//! round linear key points of the quantity are used. The labels are formatted here.

use plotters::coord::ranged1d::{BoldPoints, Ranged};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::{BindKeyPoints, IntoLogRange, LogCoord};

/// Relative padding added to each side of a y range (of its span in decades on a log axis).
pub const Y_PADDING: f64 = 0.05;

/// Light grid lines per labelled tick, at most (on a log axis this allows the 2…9 lines of
/// each decade, never a line per percent of it).
pub const LIGHT_LINES: usize = 4;

/// One axis: the range `lo..hi` in data units, with `lo < hi` (and `lo > 0` when `log`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    pub lo: f64,
    pub hi: f64,
    pub log: bool,
}

/// A log axis as plotters draws it: `LogCoord` with the ticks chosen by [`Axis::log_coord`].
pub type LogAxis = plotters::coord::combinators::WithKeyPoints<LogCoord<f64>>;

impl Axis {
    /// An axis spanning `min..=max` exactly; a flat range is widened around its value (±5 % of
    /// it, or ±1 around zero; half a decade each side on a log axis).
    pub fn tight(min: f64, max: f64, log: bool) -> Axis {
        Axis::padded(min, max, log, 0.0)
    }

    /// An axis over `min..=max` with `padding` of the span (in decades on a log axis) added on
    /// each side; a flat range is widened as in [`Axis::tight`].
    pub fn padded(min: f64, max: f64, log: bool, padding: f64) -> Axis {
        if log {
            debug_assert!(min > 0.0 && max >= min);
            let (a, b) = (min.log10(), max.log10());
            let pad = if b - a < 1e-9 { 0.5 } else { (b - a) * padding };
            Axis {
                lo: 10f64.powf(a - pad),
                hi: 10f64.powf(b + pad),
                log,
            }
        } else if max > min {
            let pad = (max - min) * padding;
            Axis {
                lo: min - pad,
                hi: max + pad,
                log,
            }
        } else {
            let half = if min == 0.0 {
                1.0
            } else {
                min.abs() * Y_PADDING
            };
            Axis {
                lo: min - half,
                hi: max + half,
                log,
            }
        }
    }

    /// Whether a value has a place on this axis (a log axis has none for values ≤ 0).
    pub fn holds(&self, v: f64) -> bool {
        !self.log || v > 0.0
    }

    /// The values plotters labels when asked for at most `labels` of them.
    pub fn label_values(&self, labels: usize) -> Vec<f64> {
        if self.log {
            self.log_key_points(labels)
        } else {
            RangedCoordf64::from(self.lo..self.hi).key_points(BoldPoints(labels))
        }
    }

    /// The log coordinate with `labels` labelled ticks and a light grid line at each of the
    /// finer key points.
    pub fn log_coord(&self, labels: usize) -> LogAxis {
        let light = self.log_key_points(labels * LIGHT_LINES);
        (self.lo..self.hi)
            .log_scale()
            .with_key_points(self.label_values(labels))
            .with_light_points(light)
    }

    /// `LogCoord`'s key points, or round linear ones when it has fewer than two in range.
    /// `LogCoord` starts its key points at the first power of ten in its range, so they are
    /// taken from the decade at or below `lo` on and kept from `lo` on, on a range widened by a
    /// hair, as rounding can miss a decade at either end (`log10(0.1)` comes out above -1).
    fn log_key_points(&self, max_points: usize) -> Vec<f64> {
        let (lo, hi) = (self.lo * (1.0 - 1e-9), self.hi * (1.0 + 1e-9));
        let decade = 10f64.powf(lo.log10().floor());
        let log: LogCoord<f64> = (decade * (1.0 - 1e-9)..hi).log_scale().into();
        let mut points: Vec<f64> = log
            .key_points(max_points)
            .into_iter()
            .filter(|v| (lo..=hi).contains(v))
            .collect();
        // The finest points of one decade end with the next power of ten, which comes again.
        points.dedup_by(|b, a| (*b - *a).abs() <= 1e-9 * a.abs());
        if points.len() >= 2 {
            points
        } else {
            RangedCoordf64::from(self.lo..self.hi).key_points(max_points)
        }
    }

    /// The tick label formatter for this axis with at most `labels` labels: on a linear axis as
    /// many decimals as the tick step needs, on a log axis up to three significant digits; `2e-5`
    /// notation for magnitudes below 10⁻³ or from 10⁵ on (for all labels of a log axis if any).
    pub fn formatter(&self, labels: usize) -> impl Fn(&f64) -> String {
        let axis = *self;
        let values = self.label_values(labels);
        let step = match values.as_slice() {
            [a, b, ..] => (b - a).abs(),
            _ => self.hi - self.lo,
        };
        let magnitude = self.lo.abs().max(self.hi.abs());
        // One notation for every label of a log axis: 1e-3 next to 1e-4, not 0.001.
        let scientific = values.iter().any(|v| !(0.999e-3..1e5).contains(&v.abs()));
        move |v: &f64| {
            if axis.log {
                log_label(*v, scientific)
            } else {
                linear_label(*v, step, magnitude)
            }
        }
    }
}

/// A linear tick label with as many decimals as the step needs; `2.5e5` notation for very large
/// or very small magnitudes.
fn linear_label(v: f64, step: f64, magnitude: f64) -> String {
    if v.abs() < step * 1e-9 {
        return "0".to_string();
    }
    let step_exp = step.log10().floor() as i32;
    if !(1e-3..1e5).contains(&magnitude) {
        let v_exp = v.abs().log10().floor() as i32;
        let digits = (v_exp - step_exp).clamp(0, 6) as usize;
        return tidy_scientific(&format!("{:.*e}", digits, v));
    }
    let decimals = (-step_exp).max(0) as usize;
    format!("{:.*}", decimals, v)
}

/// A log tick label: `v` with at most three significant digits, as `2e-5` when `scientific`,
/// plain otherwise.
fn log_label(v: f64, scientific: bool) -> String {
    let s = format!("{:.2e}", v);
    if scientific {
        return tidy_scientific(&s);
    }
    let exp: i32 = s
        .split_once('e')
        .and_then(|(_, e)| e.parse().ok())
        .unwrap_or(0);
    let plain = format!("{:.*}", (2 - exp).max(0) as usize, v);
    if plain.contains('.') {
        plain
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_string()
    } else {
        plain
    }
}

/// "1.50e-5" → "1.5e-5", "2.00e0" → "2".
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

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(axis: &Axis, n: usize) -> Vec<String> {
        let format = axis.formatter(n);
        axis.label_values(n).iter().map(format).collect()
    }

    #[test]
    fn linear_labels_use_the_step_precision() {
        let a = Axis::tight(0.0, 1.0, false);
        let l = labels(&a, 6);
        assert!(l.contains(&"0.2".to_string()), "{l:?}");
        assert!(!l.iter().any(|l| l.contains("0000")), "{l:?}");
        assert_eq!(
            labels(&Axis::tight(0.0, 10.0, false), 11)[..3],
            ["0", "1", "2"]
        );
        assert_eq!(linear_label(3e-5, 1e-5, 5e-5), "3e-5");
        assert_eq!(linear_label(250000.0, 50000.0, 3e5), "2.5e5");
        assert_eq!(linear_label(-0.5, 0.1, 1.0), "-0.5");
        assert_eq!(linear_label(1e-17, 0.1, 1.0), "0");
    }

    #[test]
    fn flat_ranges_are_widened() {
        let a = Axis::padded(5.0, 5.0, false, Y_PADDING);
        assert!(a.lo < 5.0 && a.hi > 5.0);
        assert!((a.hi - a.lo - 0.5).abs() < 1e-12);
        let z = Axis::padded(0.0, 0.0, false, Y_PADDING);
        assert_eq!((z.lo, z.hi), (-1.0, 1.0));
        let l = Axis::padded(3.0, 3.0, true, Y_PADDING);
        assert!(((l.hi / l.lo).log10() - 1.0).abs() < 1e-12);
        let p = Axis::padded(1e-4, 1.0, true, Y_PADDING);
        assert!((p.lo.log10() + 4.2).abs() < 1e-12 && (p.hi.log10() - 0.2).abs() < 1e-12);
    }

    #[test]
    fn log_axes_have_decade_labels() {
        let f = Axis::tight(0.1, 60.0, true);
        assert_eq!(labels(&f, 10), ["0.1", "1", "10"]);
        let psd = Axis::tight(1e-12, 1e-3, true);
        let l = labels(&psd, 6);
        assert!(l.len() >= 2 && l.len() <= 6, "{l:?}");
        assert!(l.iter().all(|l| l.starts_with("1e-")), "{l:?}");
        // The grid has lines between the labelled decades.
        let coord = f.log_coord(10);
        assert!(coord.light_points().len() > coord.bold_points().len());
    }

    #[test]
    fn log_axes_within_a_decade_get_mantissa_labels() {
        // GA convergence: 0.25 to 1.4 m/s².
        let a = Axis::padded(0.25, 1.4, true, Y_PADDING);
        assert_eq!(
            labels(&a, 10),
            ["0.3", "0.4", "0.5", "0.6", "0.7", "0.8", "0.9", "1"]
        );
        // The light grid covers the part below the first power of ten too.
        let light = a.log_coord(10).light_points().to_vec();
        assert!(light.iter().any(|v| (v - 0.3).abs() < 1e-9), "{light:?}");
    }

    #[test]
    fn narrow_log_axes_still_have_labels() {
        let a = Axis::padded(2.2, 2.8, true, Y_PADDING);
        let l = labels(&a, 6);
        assert!(l.len() >= 2, "{l:?}");
        assert!(
            l.contains(&"2.4".to_string()) || l.contains(&"2.5".to_string()),
            "{l:?}"
        );
        let flat = Axis::tight(3.0, 3.0, true);
        assert!(labels(&flat, 6).len() >= 2);
    }

    #[test]
    fn log_label_forms() {
        assert_eq!(log_label(1e-6, true), "1e-6");
        assert_eq!(log_label(2.0000000000000004e-6, true), "2e-6");
        assert_eq!(log_label(0.001, true), "1e-3");
        assert_eq!(log_label(1.0, true), "1");
        assert_eq!(log_label(1e5, true), "1e5");
        assert_eq!(log_label(1.0, false), "1");
        assert_eq!(log_label(0.01, false), "0.01");
        assert_eq!(log_label(0.0010000000000000002, false), "0.001");
        assert_eq!(log_label(0.5, false), "0.5");
        assert_eq!(log_label(200.0, false), "200");
        assert_eq!(log_label(2.45, false), "2.45");
    }
}
