//! Whether the data contradict the unit a column was assumed to be in.
//!
//! A record in g read as m/s² is 9.81 times low, and nothing in its numbers alone says so.
//! Two signs do, when no unit was given:
//!
//! - a DC-coupled vertical channel carries gravity: its mean is about 9.81 in m/s² but
//!   about 1 in g;
//! - the seat of a working machine has a weighted r.m.s. of about 0.1 to 10 m/s²; one far
//!   below that that would fall inside it in g (or far above it that would in mg) is more
//!   likely a record in that unit than a machine at rest.
//!
//! Each is a warning naming the likely unit and the flag; the numbers are not changed.

use crate::iso2631::Axis;
use crate::record::layout::STANDARD_GRAVITY;
use crate::record::{ColumnUnit, UnitOrigin};

/// The weighted r.m.s. of a machine seat at work, m/s²: the range a plausible record falls
/// in (ISO 2631-1 Annex C calls 0.315 m/s² "not uncomfortable"; Directive 2002/44/EC's
/// limit value is 1.15 m/s² over 8 h).
const PLAUSIBLE_SEAT_A_W: std::ops::RangeInclusive<f64> = 0.1..=10.0;

/// The band of a vertical channel's mean, in the unit read, that reads as gravity in g.
const ONE_G_MEAN: std::ops::RangeInclusive<f64> = 0.9..=1.1;

/// Why the data contradict the assumed unit of one axis, or `None`. `mean` and `a_w` are in
/// m/s² as read (before and after removing the mean).
pub fn unit_warning(
    axis: Axis,
    source: &str,
    unit: &ColumnUnit,
    mean: f64,
    a_w: f64,
) -> Option<String> {
    if unit.from != UnitOrigin::Assumed {
        return None;
    }
    if axis == Axis::Z && ONE_G_MEAN.contains(&mean.abs()) {
        return Some(format!(
            "axis z ({source}): its mean is {mean:.3} m/s² as read, close to 1 where a \
             DC-coupled vertical channel in m/s² reads about 9.81 (gravity): the record is \
             probably in g, and every value here is then {STANDARD_GRAVITY} times too low; \
             if it is, say so with --unit g"
        ));
    }
    if a_w <= 0.0 || PLAUSIBLE_SEAT_A_W.contains(&a_w) {
        return None;
    }
    let in_g = a_w * STANDARD_GRAVITY;
    let in_milli_g = a_w * 1e-3 * STANDARD_GRAVITY;
    if a_w < *PLAUSIBLE_SEAT_A_W.start() && PLAUSIBLE_SEAT_A_W.contains(&in_g) {
        return Some(format!(
            "axis {axis} ({source}): a_w = {a_w:.4} m/s² is below the {} to {} m/s² of a \
             machine seat at work; read in g it would be {in_g:.4} m/s²; if the record is in \
             g, say so with --unit g",
            PLAUSIBLE_SEAT_A_W.start(),
            PLAUSIBLE_SEAT_A_W.end()
        ));
    }
    if a_w > *PLAUSIBLE_SEAT_A_W.end() && PLAUSIBLE_SEAT_A_W.contains(&in_milli_g) {
        return Some(format!(
            "axis {axis} ({source}): a_w = {a_w:.4} m/s² is above the {} to {} m/s² of a \
             machine seat at work; read in mg it would be {in_milli_g:.4} m/s²; if the record \
             is in mg, say so with --unit mg",
            PLAUSIBLE_SEAT_A_W.start(),
            PLAUSIBLE_SEAT_A_W.end()
        ));
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn given(from: UnitOrigin) -> ColumnUnit {
        ColumnUnit {
            unit: "m/s2".into(),
            from,
        }
    }

    #[test]
    fn gravity_near_one_on_an_assumed_vertical_channel_suggests_g() {
        let warning =
            unit_warning(Axis::Z, "column az", &ColumnUnit::assumed(), 1.002, 0.07).unwrap();
        assert!(
            warning.contains("probably in g") && warning.contains("--unit g"),
            "{warning}"
        );
        // Gravity in m/s², a horizontal axis, or a unit the file gave: no warning.
        assert!(unit_warning(Axis::Z, "az", &ColumnUnit::assumed(), 9.81, 0.7).is_none());
        assert!(unit_warning(Axis::X, "ax", &ColumnUnit::assumed(), 1.0, 0.7).is_none());
        for from in [UnitOrigin::Header, UnitOrigin::UnitsRow, UnitOrigin::Flag] {
            assert!(unit_warning(Axis::Z, "az", &given(from), 1.0, 0.07).is_none());
        }
    }

    #[test]
    fn an_implausible_a_w_that_another_unit_explains_is_named() {
        // 0.0747 m/s² read from a record in g: 0.7326 m/s² in g.
        let low = unit_warning(Axis::Z, "az", &ColumnUnit::assumed(), 0.0, 0.0747).unwrap();
        assert!(low.contains("0.7326") && low.contains("--unit g"), "{low}");
        let high = unit_warning(Axis::X, "ax", &ColumnUnit::assumed(), 0.0, 74.7).unwrap();
        assert!(high.contains("--unit mg"), "{high}");
        // Plausible, or explained by no unit (a machine at rest, a shaker table): no warning.
        for a_w in [0.1, 0.7, 9.9, 0.001, 5000.0, 0.0] {
            assert!(
                unit_warning(Axis::Z, "az", &ColumnUnit::assumed(), 0.0, a_w).is_none(),
                "{a_w}"
            );
        }
    }
}
