//! Rating a CSV file as it streams gives the numbers of rating it in memory, bit for bit.

use harness_core::assess::assessment::{assess, assess_csv, AxisColumn, AxisRecord};
use harness_core::iso2631::{Axis, EvaluationOptions};
use harness_core::record::read_csv;

/// A three-axis record with a mean, a few tones and deterministic noise, at 500 Hz.
fn write_record(path: &std::path::Path, seconds: f64) {
    let fs = 500.0;
    let mut text = String::from("\"time\",\"ax\",\"ay\",\"az\"\n");
    let mut noise: u64 = 0x2545_f491_4f6c_dd1d;
    let samples = (seconds * fs) as usize;
    for n in 0..samples {
        let t = n as f64 / fs;
        noise ^= noise << 13;
        noise ^= noise >> 7;
        noise ^= noise << 17;
        let random = (noise >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        let two_pi = 2.0 * std::f64::consts::PI;
        let ax = 0.3 * (two_pi * 1.7 * t).sin() + 0.05 * random;
        let ay = 0.2 * (two_pi * 3.1 * t).cos() - 0.02 * random;
        let az = 9.81 + 0.8 * (two_pi * 5.3 * t).sin() + 0.4 * random;
        text.push_str(&format!("{t},{ax},{ay},{az}\n"));
    }
    std::fs::write(path, text).unwrap();
}

/// The default options, and a settling time without the mean removed.
fn option_sets() -> [EvaluationOptions; 2] {
    [
        EvaluationOptions::default(),
        EvaluationOptions {
            settling_s: 2.5,
            remove_mean: false,
            ..EvaluationOptions::default()
        },
    ]
}

#[test]
fn a_streamed_assessment_equals_the_one_in_memory() {
    let folder = tempfile::tempdir().unwrap();
    let path = folder.path().join("seat.csv");
    write_record(&path, 30.0);
    let columns: Vec<String> = ["ax", "ay", "az"].map(String::from).to_vec();
    let axes = [Axis::X, Axis::Y, Axis::Z];
    for options in option_sets() {
        let record = read_csv(&path, "time", &columns).unwrap();
        let records: Vec<AxisRecord> = axes
            .iter()
            .zip(&columns)
            .zip(&record.values)
            .map(|((&axis, column), samples)| AxisRecord {
                axis,
                source: format!("column {column}"),
                samples,
                weighting: None,
            })
            .collect();
        let in_memory = assess(&records, record.sample_rate_hz, 6.0, &options).unwrap();
        let axis_columns: Vec<AxisColumn> = axes
            .iter()
            .zip(&columns)
            .map(|(&axis, column)| AxisColumn {
                axis,
                column: column.clone(),
                weighting: None,
            })
            .collect();
        let (streamed, shape) = assess_csv(
            &path,
            &harness_core::record::ReadOptions::time("time"),
            &axis_columns,
            6.0,
            &options,
        )
        .unwrap();
        assert_eq!(shape.samples, record.times.len());
        assert_eq!(
            shape.sample_rate_hz.to_bits(),
            record.sample_rate_hz.to_bits()
        );
        // The file's assessment says the unit each column was read in (none given here,
        // so m/s² assumed) and what the data say against it; samples in memory have no
        // unit. The rest is compared as JSON text: every number in its shortest round-trip
        // form.
        let mut streamed = streamed;
        assert!(
            streamed.units.len() == columns.len()
                && streamed.units.values().all(|unit| {
                    unit.from == harness_core::record::UnitOrigin::Assumed && unit.unit == "m/s2"
                }),
            "{:?}",
            streamed.units
        );
        streamed.units.clear();
        streamed.warnings.clear();
        assert_eq!(
            serde_json::to_string(&streamed).unwrap(),
            serde_json::to_string(&in_memory).unwrap()
        );
    }
}

/// A simulation's output rated sample by sample as it arrives, with and without mean
/// removal: the numbers of rating the stored samples, bit for bit; a non-finite sample is
/// reported by its index as in memory.
#[test]
fn an_axis_rated_as_its_samples_arrive_equals_the_one_in_memory() {
    use harness_core::assess::assessment::StreamedAxis;
    let fs = 250.0;
    let samples: Vec<f64> = (0..7_500)
        .map(|n| {
            let t = f64::from(n) / fs;
            9.81 + 0.7 * (2.0 * std::f64::consts::PI * 4.3 * t).sin() + 0.1 * (t * 37.0).cos()
        })
        .collect();
    for options in option_sets() {
        // The same samples assessed in memory and as they arrive.
        let both = |samples: &[f64]| {
            let record = AxisRecord {
                axis: Axis::Z,
                source: "seat_acceleration".into(),
                samples,
                weighting: None,
            };
            let in_memory = assess(&[record], fs, 8.0, &options);
            let mut streamed =
                StreamedAxis::new(Axis::Z, "seat_acceleration", None, fs, &options).unwrap();
            for &sample in samples {
                streamed.push(sample).unwrap();
            }
            (in_memory, streamed.finish(8.0))
        };
        let (in_memory, streamed) = both(&samples);
        let (in_memory, streamed) = (in_memory.unwrap(), streamed.unwrap());
        assert_eq!(
            serde_json::to_string(&streamed).unwrap(),
            serde_json::to_string(&in_memory).unwrap(),
            "{options:?}"
        );

        let mut spoiled = samples.clone();
        spoiled[4_000] = f64::NAN;
        let (expected, streamed) = both(&spoiled);
        let (expected, error) = (expected.unwrap_err(), streamed.unwrap_err());
        assert_eq!(error.to_string(), expected.to_string());
    }
}
