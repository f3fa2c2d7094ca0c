//! Known-answer tests of `harness_core::signal`: Butterworth responses, FFT amplitudes, Welch
//! PSD (Parseval, sine power), peak finding and zero-phase filtering.

use harness_core::signal::{
    amplitude_spectrum, band_energy_share, find_peaks, welch_psd, Butterworth, PeakOptions,
    SignalError, Window,
};
use rand_chacha::ChaCha8Rng;
use rand_core::{Rng, SeedableRng};
use std::f64::consts::PI;

fn sine(
    amplitude: f64,
    frequency_hz: f64,
    phase: f64,
    sample_rate_hz: f64,
    len: usize,
) -> Vec<f64> {
    (0..len)
        .map(|n| amplitude * (2.0 * PI * frequency_hz * n as f64 / sample_rate_hz + phase).sin())
        .collect()
}

/// Uniform white noise in [−1, 1) (variance 1/3) from a seeded ChaCha8 generator.
fn white_noise(seed: u64, len: usize) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..len)
        .map(|_| (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0)
        .collect()
}

fn variance(x: &[f64]) -> f64 {
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / x.len() as f64
}

#[test]
fn butterworth_magnitude_at_cutoff_is_one_over_root_two() {
    for (order, cutoff, rate) in [
        (4, 10.0, 100.0),
        (4, 80.0, 1000.0),
        (1, 3.0, 50.0),
        (7, 0.5, 20.0),
        (2, 45.0, 100.0),
    ] {
        let filter = Butterworth::low_pass(order, cutoff, rate).unwrap();
        let magnitude = filter.magnitude(cutoff);
        assert!(
            (magnitude - 0.5f64.sqrt()).abs() < 1e-12,
            "order {order}: {magnitude}"
        );
    }
}

#[test]
fn butterworth_magnitude_follows_the_prewarped_analog_formula() {
    let rate = 200.0;
    for order in 1..=8 {
        for cutoff in [1.0, 12.5, 60.0, 99.0] {
            let filter = Butterworth::low_pass(order, cutoff, rate).unwrap();
            for f in [0.0, 0.3, 1.0, 5.0, 12.5, 20.0, 50.0, 80.0, 99.9] {
                let ratio = (PI * f / rate).tan() / (PI * cutoff / rate).tan();
                let expected = 1.0 / (1.0 + ratio.powi(2 * order as i32)).sqrt();
                let got = filter.magnitude(f);
                assert!(
                    (got - expected).abs() < 1e-10,
                    "N={order} fc={cutoff} f={f}: {got} vs {expected}"
                );
            }
        }
    }
}

#[test]
fn butterworth_has_unit_dc_gain() {
    let filter = Butterworth::low_pass(4, 5.0, 100.0).unwrap();
    assert!((filter.magnitude(0.0) - 1.0).abs() < 1e-14);
    let output = filter.filter(&[1.0; 2000]);
    assert!((output[1999] - 1.0).abs() < 1e-12);
    // Zero-phase filtering starts in steady state: a constant passes unchanged everywhere.
    let output = filter.filtfilt(&[2.5; 100]).unwrap();
    for y in output {
        assert!((y - 2.5).abs() < 1e-12);
    }
}

#[test]
fn fft_spectrum_recovers_a_sine_amplitude() {
    let rate = 100.0;
    let len = 4000; // resolution 0.025 Hz, so 2.5 Hz is bin 100
    let record: Vec<f64> = sine(1.7, 2.5, 0.4, rate, len)
        .iter()
        .map(|x| x + 0.3)
        .collect();
    for window in [Window::Rectangular, Window::Hann] {
        let spectrum = amplitude_spectrum(&record, rate, window).unwrap();
        assert!((spectrum.frequencies[100] - 2.5).abs() < 1e-12);
        assert!((spectrum.amplitudes[100] - 1.7).abs() < 1e-9, "{window:?}");
        assert!((spectrum.amplitudes[0] - 0.3).abs() < 1e-9, "{window:?}");
    }
    // Without a window, every other bin of the on-bin sine is empty.
    let spectrum = amplitude_spectrum(&record, rate, Window::Rectangular).unwrap();
    let leakage = spectrum.amplitudes[1..100]
        .iter()
        .chain(&spectrum.amplitudes[101..]);
    assert!(leakage.fold(0.0f64, |m, &a| m.max(a)) < 1e-9);
}

#[test]
fn welch_psd_integrates_to_the_variance_of_white_noise() {
    // 2^17 samples, 1024-sample segments: the standard error of the integral is about 0.3 %
    // of the variance for uniform noise (var(x²) = 4/45), so 1.5 % is about 5 standard errors.
    // Against the record's own variance the tolerance is 0.5 %.
    for seed in [1, 2, 3] {
        let record = white_noise(seed, 1 << 17);
        let psd = welch_psd(&record, 250.0, 1024).unwrap();
        let integral = psd.total_power();
        assert!(
            (integral / (1.0 / 3.0) - 1.0).abs() < 0.015,
            "seed {seed}: {integral}"
        );
        assert!(
            (integral / variance(&record) - 1.0).abs() < 0.005,
            "seed {seed}: {integral}"
        );
        // White: the density is flat, so 25–50 Hz of the 0–125 Hz axis holds a fifth of it.
        let share = band_energy_share(&psd.frequencies, &psd.density, 25.0, 50.0).unwrap();
        assert!((share - 0.2).abs() < 0.01, "seed {seed}: share {share}");
    }
}

#[test]
fn welch_psd_puts_a_sine_power_in_its_peak() {
    let rate = 100.0;
    let amplitude = 2.0;
    for frequency in [5.0, 7.3, 12.81] {
        let record = sine(amplitude, frequency, 1.0, rate, 20_000);
        let psd = welch_psd(&record, rate, 1000).unwrap(); // 0.1 Hz bins
        let peak = psd
            .density
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map(|(k, _)| k)
            .unwrap();
        assert!((psd.frequencies[peak] - frequency).abs() <= 0.05 + 1e-9);
        let region: f64 = psd.density[peak - 3..=peak + 3].iter().sum::<f64>() * psd.resolution_hz;
        let expected = amplitude * amplitude / 2.0;
        assert!(
            (region / expected - 1.0).abs() < 0.01,
            "{frequency} Hz: {region} vs {expected}"
        );
    }
}

#[test]
fn peak_finding_recovers_two_sine_frequencies() {
    let rate = 100.0;
    let len = 5000; // 0.02 Hz bins; both sines lie between bins
    let record: Vec<f64> = sine(1.0, 1.313, 0.0, rate, len)
        .iter()
        .zip(sine(0.4, 5.771, 2.0, rate, len))
        .map(|(a, b)| a + b)
        .collect();
    let spectrum = amplitude_spectrum(&record, rate, Window::Hann).unwrap();
    let options = PeakOptions {
        relative_threshold: 0.2,
        min_separation_hz: 0.5,
        max_peaks: Some(4),
    };
    let peaks = find_peaks(&spectrum.frequencies, &spectrum.amplitudes, &options).unwrap();
    assert_eq!(peaks.len(), 2, "{peaks:?}");
    // Parabolic interpolation on a Hann spectrum is good to a small fraction of a bin.
    assert!(
        (peaks[0].frequency_hz - 1.313).abs() < 0.1 * spectrum.resolution_hz,
        "{peaks:?}"
    );
    assert!(
        (peaks[1].frequency_hz - 5.771).abs() < 0.1 * spectrum.resolution_hz,
        "{peaks:?}"
    );
    // The interpolated magnitude is within 6 % (Hann scalloping alone costs up to 15 %).
    assert!((peaks[0].magnitude / 1.0 - 1.0).abs() < 0.06, "{peaks:?}");
    assert!((peaks[1].magnitude / 0.4 - 1.0).abs() < 0.06, "{peaks:?}");

    // The same two frequencies from the Welch PSD, where the smaller sine has 16 % of the
    // larger one's power density.
    let psd = welch_psd(&record, rate, 2500).unwrap();
    let options = PeakOptions {
        relative_threshold: 0.05,
        ..options
    };
    let peaks = find_peaks(&psd.frequencies, &psd.density, &options).unwrap();
    let mut found: Vec<f64> = peaks.iter().map(|p| p.frequency_hz).collect();
    found.sort_by(f64::total_cmp);
    assert_eq!(found.len(), 2, "{peaks:?}");
    assert!(
        (found[0] - 1.313).abs() < 0.25 * psd.resolution_hz,
        "{found:?}"
    );
    assert!(
        (found[1] - 5.771).abs() < 0.25 * psd.resolution_hz,
        "{found:?}"
    );
}

#[test]
fn filtfilt_has_zero_phase() {
    let rate = 100.0;
    let frequency = 2.0; // 50 samples per period
    let filter = Butterworth::low_pass(4, 8.0, rate).unwrap();
    let record = sine(1.0, frequency, 0.0, rate, 1000);
    let zero_phase = filter.filtfilt(&record).unwrap();
    let causal = filter.filter(&record);
    let gain = filter.magnitude(frequency).powi(2);

    // Away from the ends the output is the input scaled by |H|², without any shift.
    for n in 200..800 {
        assert!(
            (zero_phase[n] - gain * record[n]).abs() < 1e-6,
            "sample {n}"
        );
    }
    // The crest of the period starting at sample 400 stays at sample 412.5 (between 412
    // and 413); the causal filter delays it by several samples.
    let crest = |x: &[f64]| (400..450).max_by(|&a, &b| x[a].total_cmp(&x[b])).unwrap();
    assert!([412, 413].contains(&crest(&zero_phase)));
    assert!(crest(&causal) > 415);
    assert_eq!(zero_phase.len(), record.len());
}

#[test]
fn bad_input_is_an_error() {
    assert_eq!(
        Butterworth::low_pass(0, 1.0, 10.0),
        Err(SignalError::ZeroOrder)
    );
    for cutoff in [0.0, -1.0, 5.0, 6.0, f64::NAN, f64::INFINITY] {
        assert!(
            matches!(
                Butterworth::low_pass(4, cutoff, 10.0),
                Err(SignalError::InvalidCutoff { .. })
            ),
            "cut-off {cutoff}"
        );
    }
    for rate in [0.0, -10.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            Butterworth::low_pass(4, 1.0, rate),
            Err(SignalError::InvalidSampleRate(_))
        ));
    }
    let filter = Butterworth::low_pass(4, 1.0, 10.0).unwrap();
    assert_eq!(
        filter.filtfilt(&[0.0; 15]),
        Err(SignalError::SignalTooShort {
            len: 15,
            required: 16
        })
    );
    assert!(filter.filtfilt(&[0.0; 16]).is_ok());
    assert!(filter.filter(&[]).is_empty());
    assert!(matches!(
        amplitude_spectrum(&[], 10.0, Window::Hann),
        Err(SignalError::SignalTooShort { .. })
    ));
    assert_eq!(
        welch_psd(&[0.0; 10], 10.0, 0),
        Err(SignalError::InvalidSegmentLength(0))
    );
    assert!(matches!(
        welch_psd(&[0.0; 10], 0.0, 4),
        Err(SignalError::InvalidSampleRate(_))
    ));
    assert!(matches!(
        welch_psd(&[1.0], 10.0, 4),
        Err(SignalError::SignalTooShort { .. })
    ));
}
