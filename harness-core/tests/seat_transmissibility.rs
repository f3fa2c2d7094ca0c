//! SEAT % and the transmissibility spectrum against their analytic values: a floor record of
//! three tones and a seat record of the same tones scaled by a known |H(f)| (and shifted in
//! phase), so that SEAT = 100·(Σ (A_i|H_i||W_i|)² / Σ (A_i|W_i|)²)^½ and the PSD ratio at each
//! tone's bin is |H_i|.

use harness_core::assess::assessment::{assess_source, AxisColumn};
use harness_core::assess::transmissibility::{seat_transmissibility, TakenRecord};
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

/// The transmissibility of the CSV record `path`'s `seat` column over its `floor` column
/// (axis z), both read from it with their time column.
fn transmissibility(
    path: std::path::PathBuf,
) -> harness_core::assess::transmissibility::SeatTransmissibility {
    let source = &RecordSource::Csv {
        path,
        options: ReadOptions::time("time"),
    };
    let axes = |column: &str| {
        [AxisColumn {
            axis: Axis::Z,
            column: column.into(),
            weighting: None,
        }]
    };
    let (seat_axes, floor_axes) = (axes("seat"), axes("floor"));
    let assess = |axes: &[AxisColumn]| {
        assess_source(source, axes, 8.0, &EvaluationOptions::default(), true).unwrap()
    };
    let (seat, floor) = (assess(&seat_axes), assess(&floor_axes));
    seat_transmissibility(
        TakenRecord {
            assessed: &seat,
            source,
            axes: &seat_axes,
        },
        TakenRecord {
            assessed: &floor,
            source,
            axes: &floor_axes,
        },
    )
    .unwrap()
}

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
    let result = transmissibility(path);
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
        // Each tone lies on a Welch bin: H1 and the PSD ratio are |H| to the rounding, and
        // the coherence is 1 (no noise).
        let ratio = z.auto_spectrum_ratio[index];
        assert!(
            (value / gain - 1.0).abs() < 1e-12 && (ratio / gain - 1.0).abs() < 1e-12,
            "{frequency} Hz: {value} and {ratio} against {gain}: {:e}",
            value / gain - 1.0
        );
        assert!((z.coherence[index] - 1.0).abs() < 1e-9);
    }
}

/// A uniform number in [−1, 1) from SplitMix64: independent white noise for the test.
fn uniform(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    2.0 * ((z >> 11) as f64 / (1u64 << 53) as f64) - 1.0
}

/// A known linear system (a seat suspension of 1.5 Hz and damping 0.3, as a digital biquad
/// whose response is exact) driven by white floor noise, with independent noise added to
/// the seat channel: the ratio of the auto-spectra is biased upward where the seat's
/// response is small (above 8 Hz, by 10 % to 50 %), while H1 recovers |H| within 5 % there,
/// and the coherence falls where the noise takes over, as the output warns.
#[test]
fn h1_recovers_the_response_where_noise_biases_the_ratio_of_auto_spectra() {
    let rate = 200.0;
    // The bilinear transform of H(s) = (2ζω s + ω²) / (s² + 2ζω s + ω²), prewarped at ω.
    let (natural, damping) = (2.0 * PI * 1.5, 0.3);
    let k = natural / (natural / (2.0 * rate)).tan();
    let (b0, b1, b2) = (
        2.0 * damping * natural * k + natural * natural,
        2.0 * natural * natural,
        natural * natural - 2.0 * damping * natural * k,
    );
    let (a0, a1, a2) = (
        k * k + 2.0 * damping * natural * k + natural * natural,
        2.0 * natural * natural - 2.0 * k * k,
        k * k - 2.0 * damping * natural * k + natural * natural,
    );
    let response = |frequency: f64| {
        let z = num_complex::Complex64::from_polar(1.0, -2.0 * PI * frequency / rate);
        ((b0 + b1 * z + b2 * z * z) / (a0 + a1 * z + a2 * z * z)).norm()
    };
    let folder = tempfile::tempdir().unwrap();
    let path = folder.path().join("noisy.csv");
    let mut text = String::from("time,floor,seat\n");
    let (mut floor_state, mut noise_state) = (1u64, 2u64);
    let (mut x1, mut x2, mut y1, mut y2) = (0.0, 0.0, 0.0, 0.0);
    for n in 0..120_000 {
        let floor = uniform(&mut floor_state);
        let seat = (b0 * floor + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2) / a0;
        (x2, x1, y2, y1) = (x1, floor, y1, seat);
        let measured = seat + 0.05 * uniform(&mut noise_state);
        text.push_str(&format!("{},{floor},{measured}\n", f64::from(n) / rate));
    }
    std::fs::write(&path, text).unwrap();
    let result = transmissibility(path);
    let z = &result.axes["z"];
    assert!(z.segments > 100, "{}", z.segments);
    let band: Vec<usize> = (0..z.frequency_hz.len())
        .filter(|&bin| (8.0..=25.0).contains(&z.frequency_hz[bin]))
        .collect();
    let mean = |values: &dyn Fn(usize) -> f64| {
        band.iter().map(|&bin| values(bin)).sum::<f64>() / band.len() as f64
    };
    let h1 = mean(&|bin| z.transmissibility[bin] / response(z.frequency_hz[bin]));
    let ratio = mean(&|bin| z.auto_spectrum_ratio[bin] / response(z.frequency_hz[bin]));
    assert!(
        ratio > 1.1,
        "the ratio of auto-spectra is not biased here: {ratio}"
    );
    // Measured: H1 / |H| 0.9991 on average over 8–25 Hz, the ratio 1.381 (233 segments).
    assert!(
        (h1 - 1.0).abs() < 0.05,
        "H1 / |H| = {h1} (the ratio {ratio})"
    );
    // Bin by bin, H1 is nearer |H| than the ratio is at most bins.
    let nearer = band
        .iter()
        .filter(|&&bin| {
            let exact = response(z.frequency_hz[bin]);
            (z.transmissibility[bin] - exact).abs() < (z.auto_spectrum_ratio[bin] - exact).abs()
        })
        .count();
    assert!(nearer * 10 > band.len() * 8, "{nearer} of {}", band.len());
    let warning = z.low_coherence.as_deref().expect("a coherence warning");
    assert!(warning.contains("coherence below 0.8"), "{warning}");
    // Below 2 Hz the seat follows the floor: the coherence is near 1.
    for bin in (0..z.frequency_hz.len()).filter(|&bin| z.frequency_hz[bin] < 2.0) {
        assert!(z.coherence[bin] > 0.95, "{} Hz", z.frequency_hz[bin]);
    }
}
