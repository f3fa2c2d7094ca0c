//! SEAT % and the transmissibility spectrum against their analytic values: a floor record of
//! three tones and a seat record of the same tones scaled by a known |H(f)| (and shifted in
//! phase), so that SEAT = 100·(Σ (A_i|H_i||W_i|)² / Σ (A_i|W_i|)²)^½ and the PSD ratio at each
//! tone's bin is |H_i|.

use harness_core::assess::assessment::{assess_source, AxisColumn};
use harness_core::assess::transmissibility::seat_transmissibility;
use harness_core::iso2631::{analog_response, Axis, EvaluationOptions, Weighting};
use harness_core::record::source::RecordSource;
use harness_core::record::ReadOptions;
use std::f64::consts::PI;

/// The Welch bins of a 8192-sample segment at 1000 Hz hold the tones exactly.
const BIN_HZ: f64 = 1000.0 / 8192.0;
/// (bin, floor amplitude m/s², |H|, phase of H rad).
const TONES: [(f64, f64, f64, f64); 3] = [
    (8.0, 0.8, 1.6, -0.4),
    (20.0, 0.6, 0.9, -1.2),
    (41.0, 0.5, 0.3, -2.4),
];

#[test]
fn seat_percent_and_the_transmissibility_are_the_analytic_ones() {
    let folder = tempfile::tempdir().unwrap();
    let path = folder.path().join("pair.csv");
    let mut text = String::from("time,floor,seat\n");
    for n in 0..60_000 {
        let t = n as f64 / 1000.0;
        let (mut floor, mut seat) = (0.0, 0.0);
        for (bin, amplitude, gain, phase) in TONES {
            let omega = 2.0 * PI * bin * BIN_HZ;
            floor += amplitude * (omega * t).sin();
            seat += gain * amplitude * (omega * t + phase).sin();
        }
        text.push_str(&format!("{t},{floor},{seat}\n"));
    }
    std::fs::write(&path, text).unwrap();
    let source = RecordSource::Csv {
        path,
        options: ReadOptions::time("time"),
    };
    let assess = |column: &str| {
        let axes = [AxisColumn {
            axis: Axis::Z,
            column: column.into(),
            weighting: None,
        }];
        assess_source(&source, &axes, 8.0, &EvaluationOptions::default(), true).unwrap()
    };
    let result = seat_transmissibility(&assess("seat"), &assess("floor")).unwrap();
    let z = &result.axes["z"];
    let weighted = |gain: bool| -> f64 {
        TONES
            .iter()
            .map(|(bin, amplitude, h, _)| {
                let w = analog_response(Weighting::Wk, bin * BIN_HZ).norm();
                (amplitude * w * if gain { *h } else { 1.0 }).powi(2)
            })
            .sum()
    };
    let expected = 100.0 * (weighted(true) / weighted(false)).sqrt();
    // SEAT % from the digital weighting against the analog |W|: 5.1e-4 measured (the filter's
    // start-up and its departure from the analog response), allowed 1.5e-3.
    assert!(
        (z.seat_percent / expected - 1.0).abs() < 1.5e-3,
        "SEAT {} % against {expected} %",
        z.seat_percent
    );
    for (bin, _, gain, _) in TONES {
        let frequency = bin * BIN_HZ;
        let index = z
            .frequency_hz
            .iter()
            .position(|f| (f - frequency).abs() < 1e-9)
            .unwrap();
        let value = z.transmissibility[index];
        // Each tone lies on a Welch bin: the PSD ratio is |H| to the rounding (4e-16 measured).
        assert!(
            (value / gain - 1.0).abs() < 1e-12,
            "{frequency} Hz: {value} against {gain}: {:e}",
            value / gain - 1.0
        );
    }
}
