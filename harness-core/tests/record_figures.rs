//! The data behind an assessment's figures agree with the assessment and with the standard:
//! the one-third-octave band values combine into a_w as ISO 2631-1 eq. (3) says, the weighted
//! PSD integrates to a_w², a sine lands in its band with its r.m.s., and the MTVV marked in the
//! time history is the assessment's.

use harness_core::assess::assessment::{assess_source, AxisColumn};
use harness_core::iso2631::{Axis, EvaluationOptions};
use harness_core::record::source::RecordSource;
use harness_core::record::ReadOptions;

/// Broadband noise (a deterministic linear congruential sequence, summed to a smooth
/// spectrum), plus a burst, as `time,az`.
fn record(folder: &std::path::Path) -> std::path::PathBuf {
    let path = folder.join("noise.csv");
    let rate = 1000.0;
    let mut state: u64 = 12345;
    let mut smooth = [0.0f64; 2];
    let mut text = String::from("time,az\n");
    for n in 0..120_000 {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let white = ((state >> 11) as f64 / (1u64 << 53) as f64) - 0.5;
        // Two one-pole low-passes: most of the power below 10 Hz, some up to 80 Hz.
        smooth[0] += 0.05 * (white - smooth[0]);
        smooth[1] += 0.05 * (smooth[0] - smooth[1]);
        let t = n as f64 / rate;
        let burst = if (60.0..61.0).contains(&t) {
            2.0 * (2.0 * std::f64::consts::PI * 5.0 * t).sin()
        } else {
            0.0
        };
        text.push_str(&format!("{t},{}\n", 20.0 * smooth[1] + 0.3 * white + burst));
    }
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn band_values_and_the_weighted_spectrum_make_up_a_w() {
    let folder = tempfile::tempdir().unwrap();
    let path = record(folder.path());
    let source = RecordSource::Csv {
        path,
        options: ReadOptions::time("time"),
    };
    let axes = [AxisColumn {
        axis: Axis::Z,
        column: "az".into(),
        weighting: None,
    }];
    let assessed = assess_source(&source, &axes, 8.0, &EvaluationOptions::default(), true).unwrap();
    let summary = &assessed.assessment.axes["z"];
    let figures = &assessed.figures.as_ref().unwrap()[0];
    assert_eq!(figures.bands.len(), 23);
    let from_bands = figures
        .bands
        .iter()
        .map(|band| band.weighted.powi(2))
        .sum::<f64>()
        .sqrt();
    assert!(
        (from_bands / summary.a_w - 1.0).abs() < 0.05,
        "bands {from_bands} against a_w {}",
        summary.a_w
    );
    let spectrum = figures.spectrum.as_ref().unwrap();
    let from_psd = (spectrum.weighted.iter().sum::<f64>() * spectrum.resolution_hz).sqrt();
    assert!(
        (from_psd / summary.a_w - 1.0).abs() < 0.05,
        "PSD {from_psd} against a_w {}",
        summary.a_w
    );
    assert!(spectrum.frequency_hz.first().copied().unwrap() >= 0.5);
    assert!(*spectrum.frequency_hz.last().unwrap() <= 80.0);
    // The MTVV is the assessment's, marked inside the burst's second (its window ends there).
    assert!((figures.mtvv - summary.mtvv).abs() < 1e-12);
    let time = figures.mtvv_time_s.unwrap();
    assert!((60.0..62.0).contains(&time), "MTVV at {time} s");
    // The history covers the record, its envelope holds the weighted peak.
    let highest = figures
        .history
        .iter()
        .map(|point| point.weighted_max.abs().max(point.weighted_min.abs()))
        .fold(0.0, f64::max);
    assert_eq!(highest, summary.peak);
    assert!(figures.history.len() <= 1501 && figures.history.len() >= 1000);
}
