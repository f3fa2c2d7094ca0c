//! A working day of several tasks, each measured by its own record and lasting its own
//! hours, combined into one daily exposure.
//!
//! Per axis j (with its factor k: 1.4 for x and y, 1 for z, seated):
//!
//! - the partial exposure of task i is `A_ji(8) = k·a_wji·(T_i / 8 h)^½`, and the axis's
//!   daily exposure `A_j(8) = (Σ_i A_ji(8)²)^½` (Directive 2002/44/EC Annex B; EN 14253
//!   6.3);
//! - the task's exposure dose is `VDV_ji = k·VDV_ji,measured·(T_i / T_ji,measured)^¼` and the
//!   axis's daily dose `VDV_j = (Σ_i VDV_ji⁴)^¼` (ISO 2631-1 6.3.2, the fourth-power dose being
//!   additive);
//!
//! and the day's A(8) and VDV are the highest over the axes. For ISO 2631-1 Annex B the
//! energy-equivalent weighted acceleration of the day is `a_w,e = (Σ a_wi²·T_i / Σ T_i)^½`
//! (eq. (B.3)), of the axis that sets A(8).

use std::collections::BTreeMap;
use std::fmt::Write;

use serde::Serialize;

use crate::assess::assessment::Assessment;
use crate::assess::verdicts::{
    headline, hours_to_reach, more_time_text, vdv_caution_zone, verdict_text, HealthGuidance,
    Measure,
};
use crate::iso2631::{
    caution_zone, dominant_axis, eu_verdict_a8, eu_verdict_vdv, Axis, CautionZoneEquation,
    CautionZoneVerdict, EuVerdict, Iso2631Error, EU_ACTION_VALUE_A8, EU_ACTION_VALUE_VDV,
    EU_LIMIT_VALUE_A8, EU_LIMIT_VALUE_VDV, MAX_DAILY_EXPOSURE_H, REFERENCE_DURATION_H,
};

/// One task of the day: its name, where it was measured, and its assessment for its hours.
#[derive(Debug, Clone)]
pub struct Task {
    pub name: String,
    pub source: String,
    pub assessment: Assessment,
}

/// A task's share of the day, per axis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TaskShare {
    pub name: String,
    pub source: String,
    pub hours: f64,
    /// `k·a_w·(T/8 h)^½` per axis, m/s².
    pub partial_a8: BTreeMap<String, f64>,
    /// `k·VDV·(T/T_measured)^¼` per axis, m/s^1.75.
    pub vdv_exposure: BTreeMap<String, f64>,
}

/// The day's exposure from its tasks.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DailyExposureOfTasks {
    pub tasks: Vec<TaskShare>,
    pub exposure_hours: f64,
    /// `(Σ_i A_ji(8)²)^½` per axis, m/s².
    pub a8_per_axis: BTreeMap<String, f64>,
    pub a8: f64,
    pub a8_axis: Axis,
    pub a8_verdict: EuVerdict,
    /// `(Σ_i VDV_ji⁴)^¼` per axis, m/s^1.75.
    pub vdv_per_axis: BTreeMap<String, f64>,
    pub vdv: f64,
    pub vdv_axis: Axis,
    pub vdv_verdict: EuVerdict,
    /// The energy-equivalent `k·a_w` of the day on the axis that sets A(8), m/s².
    pub equivalent_k_a_w: f64,
    /// Annex B for `equivalent_k_a_w` over the day's hours (eq. (B.1)); `None` outside
    /// Figure B.1's 10 min to 24 h.
    pub caution_zone: Option<CautionZoneVerdict>,
    /// The extra hours a day at the day's equivalent level that reach the action and the
    /// limit value (0 when the day is already above it; `None` when the level is zero).
    pub hours_to_action: Option<f64>,
    pub hours_to_limit: Option<f64>,
    /// The extra time that reaches the VDV action and limit values at the day's mean rate of
    /// dose (VDV⁴ grows in proportion to the time), h; `None` when the dose is zero.
    pub hours_to_vdv_action: Option<f64>,
    pub hours_to_vdv_limit: Option<f64>,
    /// The day's one headline: the worse of the two verdicts and the measure that set it.
    pub verdict: String,
    /// Annex B's health guidance by the r.m.s. (eq. B.1) and by the VDV, and which governs.
    pub health_guidance: HealthGuidance,
    /// The tasks' caveats (non-standard weightings), if any.
    pub caveats: Vec<String>,
}

/// Why the tasks could not be combined.
#[derive(Debug, thiserror::Error)]
pub enum DailyExposureError {
    #[error("no task given")]
    NoTasks,
    #[error("the tasks last {hours} h in all, more than a day ({MAX_DAILY_EXPOSURE_H} h)")]
    TooLong { hours: f64 },
    #[error("task {name}: {source}")]
    Evaluation { name: String, source: Iso2631Error },
}

/// Combines the tasks, each assessed for its own hours.
pub fn combine_tasks(tasks: &[Task]) -> Result<DailyExposureOfTasks, DailyExposureError> {
    if tasks.is_empty() {
        return Err(DailyExposureError::NoTasks);
    }
    let exposure_hours: f64 = tasks
        .iter()
        .map(|task| task.assessment.exposure_hours)
        .sum();
    if exposure_hours > MAX_DAILY_EXPOSURE_H {
        return Err(DailyExposureError::TooLong {
            hours: exposure_hours,
        });
    }
    let mut shares = Vec::with_capacity(tasks.len());
    let mut a8_squares = [0.0; 3];
    let mut vdv_fourth = [0.0; 3];
    let mut energy = [0.0; 3];
    for task in tasks {
        let hours = task.assessment.exposure_hours;
        let mut partial_a8 = BTreeMap::new();
        let mut vdv_exposure = BTreeMap::new();
        for axis in Axis::ALL {
            let key = axis.to_string();
            let Some(exposure) = task.assessment.exposures.get(&key) else {
                continue;
            };
            a8_squares[axis.index()] += exposure.partial_a8.powi(2);
            vdv_fourth[axis.index()] += exposure.vdv_exposure.powi(4);
            energy[axis.index()] += exposure.k_a_w.powi(2) * hours;
            partial_a8.insert(key.clone(), exposure.partial_a8);
            vdv_exposure.insert(key, exposure.vdv_exposure);
        }
        shares.push(TaskShare {
            name: task.name.clone(),
            source: task.source.clone(),
            hours,
            partial_a8,
            vdv_exposure,
        });
    }
    let measured: Vec<Axis> = Axis::ALL
        .into_iter()
        .filter(|axis| {
            tasks
                .iter()
                .any(|task| task.assessment.axes.contains_key(&axis.to_string()))
        })
        .collect();
    let combined = |source| DailyExposureError::Evaluation {
        name: "the day".into(),
        source,
    };
    // The highest, the first axis on a tie; when all are zero, the first axis measured
    // (the factors are in the values already).
    let highest = |values: [f64; 3]| -> Result<(Axis, f64), DailyExposureError> {
        let (axis, value) = dominant_axis(values, [1.0; 3]).map_err(combined)?;
        Ok(match (value, measured.first()) {
            (0.0, Some(first)) => (*first, 0.0),
            _ => (axis, value),
        })
    };
    let a8_values = a8_squares.map(f64::sqrt);
    let vdv_values = vdv_fourth.map(|sum| sum.powf(0.25));
    let (a8_axis, a8) = highest(a8_values)?;
    let (vdv_axis, vdv) = highest(vdv_values)?;
    let per_axis = |values: [f64; 3]| -> BTreeMap<String, f64> {
        measured
            .iter()
            .map(|axis| (axis.to_string(), values[axis.index()]))
            .collect()
    };
    let equivalent_k_a_w = if exposure_hours > 0.0 {
        (energy[a8_axis.index()] / exposure_hours).sqrt()
    } else {
        0.0
    };
    // More hours at the day's equivalent level: A(8)² grows by k·a_w,e²·t/8.
    let hours_to = |value: f64| {
        (equivalent_k_a_w > 0.0).then(|| {
            (REFERENCE_DURATION_H * (value.powi(2) - a8.powi(2)) / equivalent_k_a_w.powi(2))
                .max(0.0)
        })
    };
    let a8_verdict = eu_verdict_a8(a8).map_err(combined)?;
    let vdv_verdict = eu_verdict_vdv(vdv).map_err(combined)?;
    let caution_zone = caution_zone(equivalent_k_a_w, exposure_hours, CautionZoneEquation::B1).ok();
    let vdv_hours_to = |value: f64| {
        hours_to_reach(Measure::Vdv, value, vdv, exposure_hours)
            .map(|hours| (hours - exposure_hours).max(0.0))
    };
    let mut crest_factor_above_9: Vec<String> = tasks
        .iter()
        .flat_map(|task| task.assessment.health_guidance.crest_factor_above_9.clone())
        .collect();
    crest_factor_above_9.sort();
    crest_factor_above_9.dedup();
    Ok(DailyExposureOfTasks {
        exposure_hours,
        a8_per_axis: per_axis(a8_values),
        a8,
        a8_axis,
        a8_verdict,
        vdv_per_axis: per_axis(vdv_values),
        vdv,
        vdv_axis,
        vdv_verdict,
        verdict: headline(a8_verdict, vdv_verdict),
        equivalent_k_a_w,
        caution_zone,
        hours_to_action: hours_to(EU_ACTION_VALUE_A8),
        hours_to_limit: hours_to(EU_LIMIT_VALUE_A8),
        hours_to_vdv_action: vdv_hours_to(EU_ACTION_VALUE_VDV),
        hours_to_vdv_limit: vdv_hours_to(EU_LIMIT_VALUE_VDV),
        health_guidance: HealthGuidance {
            by_rms: caution_zone,
            by_vdv: vdv_caution_zone(vdv),
            crest_factor_above_9,
        },
        caveats: tasks
            .iter()
            .filter_map(|task| {
                task.assessment
                    .caveat
                    .as_ref()
                    .map(|caveat| format!("task {}: {caveat}", task.name))
            })
            .collect(),
        tasks: shares,
    })
}

/// The extra time a day of [`DailyExposureOfTasks::hours_to_action`] (or `_limit`) in words:
/// "2.3 h", "none (already exceeded)", "never".
pub fn extra_time_text(hours: Option<f64>) -> String {
    match hours {
        None => "never".to_string(),
        Some(0.0) => "none (already exceeded)".to_string(),
        Some(hours) => crate::number_format::duration_h(hours),
    }
}

impl DailyExposureOfTasks {
    pub fn to_text(&self) -> String {
        let mut text = String::new();
        let _ = writeln!(
            text,
            "Daily exposure of {} task(s), {} h in all (Directive 2002/44/EC, ISO 2631-1)",
            self.tasks.len(),
            crate::number_format::hours(self.exposure_hours)
        );
        for caveat in &self.caveats {
            let _ = writeln!(text, "  caveat: {caveat}");
        }
        let axes: Vec<&String> = self.a8_per_axis.keys().collect();
        let header: String = axes
            .iter()
            .map(|axis| {
                format!(
                    " {:>9} {:>7}",
                    format!("A_{axis}(8)"),
                    format!("VDV_{axis}")
                )
            })
            .collect();
        let _ = writeln!(text, "  {:<24} {:>6}{header}", "task", "hours");
        let units: String = axes
            .iter()
            .map(|_| format!(" {:>9} {:>7}", "m/s2", "m/s1.75"))
            .collect();
        let _ = writeln!(text, "  {:<24} {:>6}{units}", "", "h");
        for task in &self.tasks {
            let values: String = axes
                .iter()
                .map(|axis| {
                    format!(
                        " {:>9.4} {:>7.3}",
                        task.partial_a8.get(*axis).copied().unwrap_or(0.0),
                        task.vdv_exposure.get(*axis).copied().unwrap_or(0.0)
                    )
                })
                .collect();
            let _ = writeln!(text, "  {:<24} {:>6.2}{values}", task.name, task.hours);
        }
        let totals: String = axes
            .iter()
            .map(|axis| {
                format!(
                    " {:>9.4} {:>7.3}",
                    self.a8_per_axis[*axis], self.vdv_per_axis[*axis]
                )
            })
            .collect();
        let _ = writeln!(
            text,
            "  {:<24} {:>6.2}{totals}",
            "the day", self.exposure_hours
        );
        let _ = writeln!(
            text,
            "  A(8) = {:.4} m/s2 (axis {}): {} ({})",
            self.a8,
            self.a8_axis,
            verdict_text(self.a8_verdict, Measure::A8),
            Measure::A8.values()
        );
        let _ = writeln!(
            text,
            "  VDV  = {:.3} m/s1.75 (axis {}): {} ({})",
            self.vdv,
            self.vdv_axis,
            verdict_text(self.vdv_verdict, Measure::Vdv),
            Measure::Vdv.values()
        );
        let _ = writeln!(
            text,
            "  at the day's equivalent level (k·a_w {:.4} m/s2) {}, {}",
            self.equivalent_k_a_w,
            more_time_text("the A(8) action value", self.hours_to_action),
            more_time_text("the A(8) limit value", self.hours_to_limit)
        );
        let _ = writeln!(
            text,
            "  at the day's mean rate of dose {}, {}",
            more_time_text("the VDV action value", self.hours_to_vdv_action),
            more_time_text("the VDV limit value", self.hours_to_vdv_limit)
        );
        let _ = writeln!(text, "  verdict: {}", self.verdict);
        let _ = writeln!(
            text,
            "  health guidance (ISO 2631-1 Annex B): {}",
            self.health_guidance.text()
        );
        text
    }
}
