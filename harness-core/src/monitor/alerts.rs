//! When a dose crosses a value: a warning when the projection to the shift's end first rises
//! above it, and again only after it has fallen back below 95 % of it (so that a level
//! hovering at the value does not sound every second); a warning when the dose reached so
//! far passes it, once.

use serde::{Deserialize, Serialize};

use super::dose::Thresholds;

/// The share of a value below which a projection must fall before it can warn again.
pub const REARM_FRACTION: f64 = 0.95;

/// The measure a value is of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Measure {
    #[serde(rename = "A(8)")]
    A8,
    #[serde(rename = "VDV")]
    Vdv,
}

impl Measure {
    pub fn unit(self) -> &'static str {
        match self {
            Measure::A8 => "m/s²",
            Measure::Vdv => "m/s^1.75",
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Measure::A8 => "A(8)",
            Measure::Vdv => "VDV",
        }
    }
}

/// Which of a measure's values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Value {
    Action,
    Limit,
}

impl Value {
    pub fn name(self) -> &'static str {
        match self {
            Value::Action => "action value",
            Value::Limit => "limit value",
        }
    }
}

/// One value watched: its threshold and whether it may still warn.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Alarm {
    pub measure: Measure,
    pub value: Value,
    pub threshold: f64,
    /// The projection is below the value (or has fallen back below 95 % of it).
    pub armed: bool,
    /// The dose so far has passed the value.
    pub reached: bool,
}

/// What a check found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Crossing {
    /// The projection to the shift's end rose above the value.
    Projected { alarm: Alarm, projected: f64 },
    /// The dose so far passed the value.
    Reached { alarm: Alarm, reached: f64 },
}

/// The four values of a shift.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Alarms {
    pub alarms: Vec<Alarm>,
}

impl Alarms {
    pub fn new(thresholds: &Thresholds) -> Alarms {
        let alarm = |measure, value, threshold| Alarm {
            measure,
            value,
            threshold,
            armed: true,
            reached: false,
        };
        Alarms {
            alarms: vec![
                alarm(Measure::A8, Value::Action, thresholds.a8_action),
                alarm(Measure::A8, Value::Limit, thresholds.a8_limit),
                alarm(Measure::Vdv, Value::Action, thresholds.vdv_action),
                alarm(Measure::Vdv, Value::Limit, thresholds.vdv_limit),
            ],
        }
    }

    /// Checks the shift's values of `measure`: `so_far` reached and `projected` at its end
    /// (`None` while the present level is not yet measured over its whole span).
    pub fn check(
        &mut self,
        measure: Measure,
        so_far: f64,
        projected: Option<f64>,
    ) -> Vec<Crossing> {
        let projected = projected.unwrap_or(f64::NAN);
        let mut crossings = Vec::new();
        for alarm in self
            .alarms
            .iter_mut()
            .filter(|alarm| alarm.measure == measure)
        {
            if !alarm.reached && so_far > alarm.threshold {
                alarm.reached = true;
                alarm.armed = false;
                crossings.push(Crossing::Reached {
                    alarm: *alarm,
                    reached: so_far,
                });
            } else if alarm.armed && projected > alarm.threshold {
                // NaN (no projection yet) compares false: nothing warns.
                alarm.armed = false;
                crossings.push(Crossing::Projected {
                    alarm: *alarm,
                    projected,
                });
            } else if !alarm.armed && !alarm.reached && projected < REARM_FRACTION * alarm.threshold
            {
                alarm.armed = true;
            }
        }
        crossings
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_projection_warns_once_until_it_falls_well_below_and_a_reached_value_once() {
        let mut alarms = Alarms::new(&Thresholds::default());
        assert!(alarms.check(Measure::A8, 0.1, Some(0.4)).is_empty());
        let first = alarms.check(Measure::A8, 0.1, Some(0.55));
        assert!(
            matches!(first.as_slice(), [Crossing::Projected { alarm, .. }] if alarm.value == Value::Action)
        );
        // Hovering just under and over the value: no new warning.
        assert!(alarms.check(Measure::A8, 0.1, Some(0.49)).is_empty());
        assert!(alarms.check(Measure::A8, 0.1, Some(0.51)).is_empty());
        // Well below (under 95 %), then above again: a new warning.
        assert!(alarms.check(Measure::A8, 0.1, Some(0.47)).is_empty());
        assert_eq!(alarms.check(Measure::A8, 0.1, Some(0.52)).len(), 1);
        // The dose itself passes the value: once.
        let reached = alarms.check(Measure::A8, 0.51, Some(0.7));
        assert!(matches!(reached.as_slice(), [Crossing::Reached { .. }]));
        assert!(alarms.check(Measure::A8, 0.6, Some(0.3)).is_empty());
        // No projection yet: only the dose so far can warn.
        let mut fresh = Alarms::new(&Thresholds::default());
        assert!(fresh.check(Measure::A8, 0.1, None).is_empty());
        // The VDV's values are apart.
        assert_eq!(alarms.check(Measure::Vdv, 1.0, Some(25.0)).len(), 2);
    }
}
