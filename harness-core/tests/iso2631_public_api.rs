//! The ISO 2631-1 evaluation through the public API, the way the command line uses it: a
//! weighting named on the command line, records at the simulation rate, JSON out; and the
//! analog weightings against the ISO 8041-1:2017 Annex B factors in
//! `tests/reference/iso8041-annexB-weighting-factors.csv`, read at run time.

use std::f64::consts::{PI, SQRT_2};
use std::path::PathBuf;

use harness_core::iso2631::{
    analog_response, assess_daily_exposure, caution_zone, comfort_label, evaluate_axis,
    evaluate_seated, Axis, CautionZoneEquation, CautionZoneVerdict, EuVerdict, Iso2631Error,
    Weighting, WeightingFilter,
};

fn sine(amplitude: f64, f_hz: f64, fs: f64, seconds: f64) -> Vec<f64> {
    (0..(seconds * fs).round() as usize)
        .map(|k| amplitude * (2.0 * PI * f_hz * k as f64 / fs).sin())
        .collect()
}

/// The weightings of the reference table's columns, in their order after `n` and `f_hz`.
const COLUMNS: [Weighting; 7] = [
    Weighting::Wk,
    Weighting::Wd,
    Weighting::Wf,
    Weighting::Wb,
    Weighting::Wc,
    Weighting::We,
    Weighting::Wj,
];

/// `(n, [Wk, Wd, Wf, Wb, Wc, We, Wj])` rows of the reference table; a missing file fails the
/// test with its path in the message.
fn reference_rows() -> Vec<(i32, [Option<f64>; 7])> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/reference/iso8041-annexB-weighting-factors.csv");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "ISO 8041-1 reference table {} is missing: {e}",
            path.display()
        )
    });
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    assert_eq!(
        lines.next().map(str::trim),
        Some("n,f_hz,Wk,Wd,Wf,Wb,Wc,We,Wj")
    );
    lines
        .filter(|l| !l.trim().is_empty())
        .map(|line| {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            let value = |i: usize| {
                cells
                    .get(i)
                    .filter(|c| !c.is_empty())
                    .map(|c| c.parse().unwrap())
            };
            (
                cells[0].parse().unwrap(),
                std::array::from_fn(|i| value(i + 2)),
            )
        })
        .collect()
}

#[test]
fn analog_weightings_round_to_the_annex_b_factors() {
    let rows = reference_rows();
    let mut checked = 0;
    for (n, values) in rows {
        let f = 10f64.powf(f64::from(n) / 10.0);
        for (w, tabulated) in COLUMNS.into_iter().zip(values) {
            if let Some(t) = tabulated {
                let exact = analog_response(w, f).norm();
                assert!(
                    (exact / t - 1.0).abs() < 1e-3,
                    "{w} at {f} Hz: {exact} vs {t}"
                );
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 95 + 4 * 37);
}

#[test]
fn command_line_flow_for_one_axis() {
    let w: Weighting = "wk".parse().unwrap();
    assert!(matches!(
        "wz".parse::<Weighting>(),
        Err(Iso2631Error::UnknownWeighting(_))
    ));
    let fs = 500.0;
    // 6.31 Hz (n = 8): |Wk| = 1.054 in ISO 8041-1 Annex B.
    let f = 10f64.powf(0.8);
    let summary = evaluate_axis(&sine(1.0, f, fs, 120.0), fs, w).unwrap();
    // Measured 5.6e-4 from Annex B's four figures at 500 Hz; allowed 1.5e-3.
    assert!(
        (summary.a_w / (1.054 / SQRT_2) - 1.0).abs() < 1.5e-3,
        "{summary:?}"
    );
    let json = serde_json::to_value(&summary).unwrap();
    for key in [
        "rms",
        "a_w",
        "vdv",
        "mtvv",
        "crest_factor",
        "mtvv_ratio",
        "vdv_ratio",
        "duration_s",
    ] {
        assert!(json[key].is_number(), "{key} in {json}");
    }
    assert_eq!(json["weighting"], "wk");
    assert_eq!(json["duration_s"], 120.0);
    // A 200 Hz record is accepted and rated as Annex B says (measured 2.6e-3 from it, the
    // digital filter's warping at the lowest rate it takes; allowed 5e-3), a 100 Hz one is
    // refused with a clear error.
    let at_200_hz = evaluate_axis(&sine(1.0, f, 200.0, 120.0), 200.0, w).unwrap();
    assert!(
        (at_200_hz.a_w / (1.054 / SQRT_2) - 1.0).abs() < 5e-3,
        "{at_200_hz:?}"
    );
    let err = evaluate_axis(&sine(1.0, f, 100.0, 10.0), 100.0, w).unwrap_err();
    assert!(err.to_string().contains("too low"), "{err}");
    assert!(WeightingFilter::new(w, 1000.0).is_ok());
}

#[test]
fn daily_assessment_of_a_seated_operator() {
    let fs = 500.0;
    let f = 10f64.powf(0.7); // 5.01 Hz: |Wk| = 1.039, |Wd| = 0.4081 (Annex B)
    let x = sine(0.5, f, fs, 60.0);
    let y = sine(0.3, f, fs, 60.0);
    let z = sine(1.0, f, fs, 60.0);
    let s = evaluate_seated(&x, &y, &z, fs).unwrap();
    let (awx, awz) = (0.4081 * 0.5 / SQRT_2, 1.039 / SQRT_2);
    assert!((s.x.a_w / awx - 1.0).abs() < 5e-3);
    assert!((s.z.a_w / awz - 1.0).abs() < 5e-3);
    assert_eq!(s.dominant_axis, Axis::Z);
    let day = assess_daily_exposure(&s, 8.0).unwrap();
    // a_wz ≈ 0.735 m/s² for 8 h: above the action value 0.5, below the limit 1.15.
    assert_eq!(day.a8_verdict, EuVerdict::AboveActionValue);
    assert_eq!(
        caution_zone(s.dominant_a_w, 8.0, CautionZoneEquation::B1).unwrap(),
        CautionZoneVerdict::InZone
    );
    // 1 h a day: A(8) ≈ 0.26, below the action value; below the 1 h caution zone.
    let hour = assess_daily_exposure(&s, 1.0).unwrap();
    assert_eq!(hour.a8_verdict, EuVerdict::BelowActionValue);
    assert_eq!(
        caution_zone(s.dominant_a_w, 1.0, CautionZoneEquation::B1).unwrap(),
        CautionZoneVerdict::BelowZone
    );
    // a_v(comfort) ≈ sqrt(0.144² + 0.087² + 0.735²) ≈ 0.754: only "fairly" (0.5–1) holds
    // it; the health total with 1.4 on x and y, ≈ 0.79, is still "fairly" alone, and 0.8
    // would add "uncomfortable".
    assert!((s.a_v_comfort - 0.754).abs() < 0.005, "{}", s.a_v_comfort);
    assert_eq!(
        comfort_label(s.a_v_comfort).unwrap(),
        "fairly uncomfortable"
    );
    assert_eq!(
        comfort_label(0.55).unwrap(),
        "a little uncomfortable / fairly uncomfortable"
    );
    let json = serde_json::to_value(&day).unwrap();
    assert_eq!(json["a8_verdict"], "above_action_value");
}
