//! A working day of three tasks, each a record of its own, combined into the daily A(8) and
//! VDV, against a hand calculation from the sines' analytic values:
//!
//! for a sine of amplitude A at f, weighted by W: a_w = A·|W(f)|/√2 and, over T seconds,
//! VDV⁴ = ∫(A|W| sin ωt)⁴ dt = (3/8)·(A|W|)⁴·T; per axis, A_j(8) = (Σ_i (k a_wji)²·T_i/8 h)^½
//! and VDV_j = (Σ_i k⁴·VDV_ji⁴·T_i/T_measured)^¼; the day's values are the highest over the axes.

use harness_core::assess::assessment::{assess_source, AxisColumn};
use harness_core::assess::daily_exposure::{combine_tasks, Task};
use harness_core::iso2631::{analog_response, Axis, EuVerdict, EvaluationOptions, Weighting};
use harness_core::record::source::RecordSource;
use harness_core::record::ReadOptions;
use std::f64::consts::PI;

/// One task: its z and x sines (frequency, amplitude) and its hours.
struct Sines {
    name: &'static str,
    z: (f64, f64),
    x: (f64, f64),
    hours: f64,
}

const TASKS: [Sines; 3] = [
    Sines {
        name: "field",
        z: (2.0, 0.9),
        x: (1.0, 0.3),
        hours: 5.0,
    },
    Sines {
        name: "headland",
        z: (5.0, 0.5),
        x: (1.6, 0.4),
        hours: 1.5,
    },
    Sines {
        name: "road",
        z: (4.0, 1.6),
        x: (2.5, 0.5),
        hours: 1.0,
    },
];

const SECONDS: f64 = 60.0;
const RATE: f64 = 1000.0;

fn write_record(folder: &std::path::Path, task: &Sines) -> std::path::PathBuf {
    let path = folder.join(format!("{}.csv", task.name));
    let mut text = String::from("time,ax,az\n");
    for n in 0..(SECONDS * RATE) as usize {
        let t = n as f64 / RATE;
        let x = task.x.1 * (2.0 * PI * task.x.0 * t).sin();
        let z = task.z.1 * (2.0 * PI * task.z.0 * t).sin();
        text.push_str(&format!("{t},{x},{z}\n"));
    }
    std::fs::write(&path, text).unwrap();
    path
}

/// The hand calculation of one axis over the day: (A(8), VDV).
fn by_hand(sine: impl Fn(&Sines) -> (f64, f64), weighting: Weighting, k: f64) -> (f64, f64) {
    let mut a8_squares = 0.0;
    let mut vdv_fourth = 0.0;
    for task in &TASKS {
        let (frequency, amplitude) = sine(task);
        let weighted_peak = amplitude * analog_response(weighting, frequency).norm();
        let a_w = weighted_peak / 2f64.sqrt();
        a8_squares += (k * a_w).powi(2) * task.hours / 8.0;
        let vdv_measured_fourth = 3.0 / 8.0 * weighted_peak.powi(4) * SECONDS;
        vdv_fourth += k.powi(4) * vdv_measured_fourth * task.hours * 3600.0 / SECONDS;
    }
    (a8_squares.sqrt(), vdv_fourth.powf(0.25))
}

#[test]
fn three_tasks_combine_into_the_hand_calculated_daily_exposure() {
    let folder = tempfile::tempdir().unwrap();
    let axes = [
        AxisColumn {
            axis: Axis::X,
            column: "ax".into(),
            weighting: None,
        },
        AxisColumn {
            axis: Axis::Z,
            column: "az".into(),
            weighting: None,
        },
    ];
    let tasks: Vec<Task> = TASKS
        .iter()
        .map(|task| {
            let path = write_record(folder.path(), task);
            let source = RecordSource::Csv {
                path: path.clone(),
                options: ReadOptions::time("time"),
            };
            let assessed = assess_source(
                &source,
                &axes,
                task.hours,
                &EvaluationOptions::default(),
                false,
            )
            .unwrap();
            Task {
                name: task.name.into(),
                source: path.display().to_string(),
                assessment: assessed.assessment,
            }
        })
        .collect();
    let day = combine_tasks(&tasks).unwrap();
    let (a8_z, vdv_z) = by_hand(|task| task.z, Weighting::Wk, 1.0);
    let (a8_x, vdv_x) = by_hand(|task| task.x, Weighting::Wd, 1.4);
    let close = |what: &str, value: f64, expected: f64| {
        assert!(
            (value / expected - 1.0).abs() < 0.01,
            "{what}: {value} against the hand calculation {expected}"
        );
    };
    close("A_z(8)", day.a8_per_axis["z"], a8_z);
    close("A_x(8)", day.a8_per_axis["x"], a8_x);
    close("VDV_z", day.vdv_per_axis["z"], vdv_z);
    close("VDV_x", day.vdv_per_axis["x"], vdv_x);
    // The day's values are the highest axis's.
    let (a8_axis, a8) = if a8_z >= a8_x {
        (Axis::Z, a8_z)
    } else {
        (Axis::X, a8_x)
    };
    assert_eq!(day.a8_axis, a8_axis);
    close("A(8)", day.a8, a8);
    close("VDV", day.vdv, vdv_z.max(vdv_x));
    assert_eq!(day.exposure_hours, 7.5);
    // The numbers land where the hand calculation puts them against the Directive.
    let expected_verdict = if a8 > 1.15 {
        EuVerdict::AboveLimitValue
    } else if a8 > 0.5 {
        EuVerdict::AboveActionValue
    } else {
        EuVerdict::BelowActionValue
    };
    assert_eq!(day.a8_verdict, expected_verdict);
    // Each task's share: the root-sum-square of the shares is the day's value, exactly.
    let shares: f64 = day
        .tasks
        .iter()
        .map(|task| task.partial_a8["z"].powi(2))
        .sum();
    assert!((shares.sqrt() - day.a8_per_axis["z"]).abs() < 1e-12);
    // More hours at the day's equivalent level reach the action value where A(8) says.
    if let Some(hours) = day.hours_to_action {
        let reached = (day.a8.powi(2) + day.equivalent_k_a_w.powi(2) * hours / 8.0).sqrt();
        assert!((reached - 0.5).abs() < 1e-9 || hours == 0.0);
    }
}

#[test]
fn a_day_longer_than_24_hours_or_of_no_task_is_refused() {
    assert!(combine_tasks(&[])
        .unwrap_err()
        .to_string()
        .contains("no task"));
    let folder = tempfile::tempdir().unwrap();
    let path = write_record(folder.path(), &TASKS[0]);
    let axes = [AxisColumn {
        axis: Axis::Z,
        column: "az".into(),
        weighting: None,
    }];
    let source = RecordSource::Csv {
        path,
        options: ReadOptions::time("time"),
    };
    let assessment = assess_source(&source, &axes, 13.0, &EvaluationOptions::default(), false)
        .unwrap()
        .assessment;
    let task = |name: &str| Task {
        name: name.into(),
        source: "x".into(),
        assessment: assessment.clone(),
    };
    let error = combine_tasks(&[task("a"), task("b")])
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("26 h") && error.contains("more than a day"),
        "{error}"
    );
}
