//! Records as vibration meters and spreadsheets export them: semicolons and decimal commas,
//! a metadata preamble and a units row, columns in g, no time column but a stated rate, time
//! stamps rounded to their printed precision. Each is read with the right result: the a_w of
//! a sum of two sines against the frequency-domain value √Σ(Aᵢ·|W(fᵢ)|)²/2 of the analog
//! weighting (within 1 %), and equal to the same samples in a plain CSV.

use harness_core::assess::assessment::{assess_csv, AxisColumn};
use harness_core::iso2631::{analog_response, Axis, EvaluationOptions, Weighting};
use harness_core::record::ReadOptions;

const TONES: [(f64, f64); 2] = [(1.6, 0.9), (6.3, 0.5)];

fn signal(time: f64) -> f64 {
    TONES
        .iter()
        .map(|(frequency, amplitude)| {
            amplitude * (2.0 * std::f64::consts::PI * frequency * time).sin()
        })
        .sum()
}

fn expected_a_w() -> f64 {
    (TONES
        .iter()
        .map(|(frequency, amplitude)| {
            (amplitude * analog_response(Weighting::Wk, *frequency).norm()).powi(2)
        })
        .sum::<f64>()
        / 2.0)
        .sqrt()
}

/// a_w of column `column` of the file `text`, read with `read`.
fn a_w(text: &str, column: &str, read: &ReadOptions) -> f64 {
    let folder = tempfile::tempdir().unwrap();
    let path = folder.path().join("record.csv");
    std::fs::write(&path, text).unwrap();
    let axes = [AxisColumn {
        axis: Axis::Z,
        column: column.into(),
        weighting: None,
    }];
    let (assessment, _) =
        assess_csv(&path, read, &axes, 8.0, &EvaluationOptions::default()).unwrap();
    assessment.axes["z"].a_w
}

/// `rows` of (time, value) at `rate` over 60 s.
fn samples(rate: f64) -> Vec<(f64, f64)> {
    (0..(60.0 * rate) as usize)
        .map(|n| {
            let time = n as f64 / rate;
            (time, signal(time))
        })
        .collect()
}

#[test]
fn every_layout_gives_the_frequency_domain_a_w() {
    let expected = expected_a_w();
    let rows = samples(1000.0);
    let plain: String = std::iter::once("time,az\n".to_string())
        .chain(rows.iter().map(|(t, a)| format!("{t},{a}\n")))
        .collect();
    let reference = a_w(&plain, "az", &ReadOptions::time("time"));
    assert!(
        (reference / expected - 1.0).abs() < 0.01,
        "plain CSV: {reference} against {expected}"
    );
    let same = |name: &str, value: f64| {
        assert!(
            (value / reference - 1.0).abs() < 1e-9,
            "{name}: {value} against {reference}"
        );
    };

    // Semicolons and decimal commas, as a European spreadsheet writes them.
    let european: String = std::iter::once("Time [s];Z [m/s²]\n".to_string())
        .chain(
            rows.iter()
                .map(|(t, a)| format!("{t};{a}\n").replace('.', ",")),
        )
        .collect();
    same(
        "semicolons",
        a_w(&european, "Z", &ReadOptions::time("Time")),
    );

    // A meter's preamble and a units row, the values in g.
    let meter: String = [
        "Instrument;Seat pad accelerometer\n",
        "Serial;4711\n",
        "Calibration;2026-11-02\n",
        "\n",
        "Time;Z\n",
        "s;g\n",
    ]
    .into_iter()
    .map(String::from)
    .chain(
        rows.iter()
            .map(|(t, a)| format!("{t};{}\n", a / 9.80665).replace('.', ",")),
    )
    .collect();
    same(
        "preamble, units row, g",
        a_w(&meter, "Z", &ReadOptions::time("Time")),
    );

    // The unit in the header, a comma-separated file in g.
    let in_g: String = std::iter::once("t,Z [g]\n".to_string())
        .chain(rows.iter().map(|(t, a)| format!("{t},{}\n", a / 9.80665)))
        .collect();
    same("header unit g", a_w(&in_g, "Z", &ReadOptions::time("t")));

    // No time column: the rate is stated.
    let no_time: String = std::iter::once("az\n".to_string())
        .chain(rows.iter().map(|(_, a)| format!("{a}\n")))
        .collect();
    let rated = ReadOptions {
        sample_rate_hz: Some(1000.0),
        ..ReadOptions::time("time")
    };
    same("--rate", a_w(&no_time, "az", &rated));
}

/// A 1024 Hz record whose time stamps are printed in seconds to 3 decimals (two stamps are
/// sometimes equal) or in milliseconds to 3 decimals: read at its rate, with the
/// frequency-domain a_w.
#[test]
fn time_stamps_rounded_to_their_printed_precision_are_read() {
    let expected = expected_a_w();
    let rows = samples(1024.0);
    for (header, scale) in [("time,az\n", 1.0), ("time [ms],az\n", 1e3)] {
        let text: String = std::iter::once(header.to_string())
            .chain(rows.iter().map(|(t, a)| format!("{:.3},{a}\n", t * scale)))
            .collect();
        let value = a_w(&text, "az", &ReadOptions::time("time"));
        assert!(
            (value / expected - 1.0).abs() < 0.01,
            "{header:?}: {value} against {expected}"
        );
    }
}

/// A unit the import does not know is refused, not guessed; a unit given twice that
/// disagrees is refused too.
#[test]
fn an_unknown_or_conflicting_unit_is_refused() {
    let rows = samples(500.0);
    let text = |header: &str| -> String {
        std::iter::once(header.to_string())
            .chain(rows.iter().map(|(t, a)| format!("{t},{a}\n")))
            .collect()
    };
    let folder = tempfile::tempdir().unwrap();
    let path = folder.path().join("record.csv");
    let axes = [AxisColumn {
        axis: Axis::Z,
        column: "az".into(),
        weighting: None,
    }];
    std::fs::write(&path, text("time,az [furlong/fortnight²]\n")).unwrap();
    let error = assess_csv(
        &path,
        &ReadOptions::time("time"),
        &axes,
        8.0,
        &EvaluationOptions::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        error.contains("furlong") && error.contains("not one the import knows"),
        "{error}"
    );
    std::fs::write(&path, text("time,az [g]\n")).unwrap();
    let given = ReadOptions {
        unit: Some("m/s2".into()),
        ..ReadOptions::time("time")
    };
    let error = assess_csv(&path, &given, &axes, 8.0, &EvaluationOptions::default())
        .unwrap_err()
        .to_string();
    assert!(error.contains("the file says \"g\""), "{error}");
}

/// A WAV file as a meter exports it: three 16-bit channels (the tones on the third, noise-free
/// silence elsewhere), the full scale stated as 2 g. Read with the calibration, its z axis has
/// the frequency-domain a_w (16-bit quantisation is far below 1 %); float samples too.
#[test]
fn a_wav_export_with_its_calibration_gives_the_frequency_domain_a_w() {
    use harness_core::assess::assessment::assess_source;
    use harness_core::record::source::RecordSource;
    use harness_core::record::wav::WavOptions;
    let expected = expected_a_w();
    let folder = tempfile::tempdir().unwrap();
    let full_scale_g = 2.0;
    let full_scale = full_scale_g * harness_core::record::layout::STANDARD_GRAVITY;
    for (name, format, bits) in [
        ("int16.wav", hound::SampleFormat::Int, 16),
        ("float32.wav", hound::SampleFormat::Float, 32),
    ] {
        let path = folder.path().join(name);
        let spec = hound::WavSpec {
            channels: 3,
            sample_rate: 1000,
            bits_per_sample: bits,
            sample_format: format,
        };
        let mut writer = hound::WavWriter::create(&path, spec).unwrap();
        for (_, value) in samples(1000.0) {
            let fraction = value / full_scale;
            for channel_value in [0.0, 0.0, fraction] {
                match format {
                    hound::SampleFormat::Int => writer
                        .write_sample((channel_value * 32768.0).round() as i16)
                        .unwrap(),
                    hound::SampleFormat::Float => {
                        writer.write_sample(channel_value as f32).unwrap()
                    }
                }
            }
        }
        writer.finalize().unwrap();
        let source = RecordSource::Wav {
            path: path.clone(),
            options: WavOptions {
                calibration: vec![full_scale_g],
                unit: Some("g".into()),
            },
        };
        let axes = [AxisColumn {
            axis: Axis::Z,
            column: "3".into(),
            weighting: None,
        }];
        let assessed =
            assess_source(&source, &axes, 8.0, &EvaluationOptions::default(), false).unwrap();
        let value = assessed.assessment.axes["z"].a_w;
        assert_eq!(assessed.shape.samples, 60_000);
        assert_eq!(assessed.assessment.sources["z"], "channel 3");
        assert!(
            (value / expected - 1.0).abs() < 0.01,
            "{name}: {value} against {expected}"
        );
    }
}

/// What Windows software and meters also write: a UTF-8 byte order mark (Excel's "CSV
/// UTF-8"), "ANSI" (Windows-1252) text with the unit m/s² in a units row, clock-time stamps
/// (`10:32:05.125`) and date-and-time stamps in a `Date/Time` column: each read as the plain
/// file (within 1e-9) and so with the frequency-domain a_w.
#[test]
fn byte_order_marks_windows_1252_and_clock_times_are_read() {
    let rows = samples(1000.0);
    let plain: String = std::iter::once("time,az\n".to_string())
        .chain(rows.iter().map(|(t, a)| format!("{t},{a}\n")))
        .collect();
    let reference = a_w(&plain, "az", &ReadOptions::time("time"));
    assert!((reference / expected_a_w() - 1.0).abs() < 0.01);
    let read = |bytes: Vec<u8>, column: &str| -> f64 {
        let folder = tempfile::tempdir().unwrap();
        let path = folder.path().join("record.csv");
        std::fs::write(&path, bytes).unwrap();
        let axes = [AxisColumn {
            axis: Axis::Z,
            column: column.into(),
            weighting: None,
        }];
        let read = ReadOptions::time(harness_core::record::DEFAULT_TIME_COLUMN);
        let (assessment, _) =
            assess_csv(&path, &read, &axes, 8.0, &EvaluationOptions::default()).unwrap();
        assessment.axes["z"].a_w
    };
    let same = |name: &str, value: f64| {
        assert!(
            (value / reference - 1.0).abs() < 1e-9,
            "{name}: {value} against {reference}"
        );
    };
    let mut bom = vec![0xEF, 0xBB, 0xBF];
    bom.extend_from_slice(
        plain
            .replace("time,az", "Time;Z")
            .replace(',', ";")
            .as_bytes(),
    );
    same("byte order mark", read(bom, "Z"));
    // "s;m/s²" in Windows-1252: ² is the single byte 0xB2.
    let mut ansi = b"Time;Z\ns;m/s\xb2\n".to_vec();
    for (t, a) in &rows {
        ansi.extend_from_slice(format!("{t};{a}\n").replace('.', ",").as_bytes());
    }
    same("Windows-1252 units row", read(ansi, "Z"));
    let clock = |t: f64| {
        let t = 10.0 * 3600.0 + 32.0 * 60.0 + t;
        format!(
            "{:02}:{:02}:{:06.3}",
            (t / 3600.0) as u32,
            ((t % 3600.0) / 60.0) as u32,
            t % 60.0
        )
    };
    let clock_text: String = std::iter::once("Uhrzeit,az\n".to_string())
        .chain(rows.iter().map(|(t, a)| format!("{},{a}\n", clock(*t))))
        .collect();
    same("clock times", read(clock_text.into_bytes(), "az"));
    let dated: String = std::iter::once("Date/Time,az\n".to_string())
        .chain(
            rows.iter()
                .map(|(t, a)| format!("2026-09-14 {},{a}\n", clock(*t))),
        )
        .collect();
    same("date and time", read(dated.into_bytes(), "az"));
}
