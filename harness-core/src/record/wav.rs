//! Acceleration records from WAV files, as vibration meters export them: one channel per
//! axis, at the meter's sampling rate, each sample a fraction of the channel's full scale.
//!
//! A WAV file does not say what its full scale is in physical units: the meter's export
//! states it (a calibration factor or sensitivity). So the calibration is required, never
//! assumed: the acceleration of a sample is `value × calibration`, where `value` is the
//! sample as a fraction of full scale (an integer sample divided by 2^(bits−1); a float
//! sample as it is) and `calibration` is the acceleration at full scale, in the unit given
//! (m/s² unless told otherwise), converted to m/s².

use std::path::Path;

use crate::record::delimited::MAX_MAGNITUDE;
use crate::record::layout::{acceleration_factor, KNOWN_ACCELERATION_UNITS};
use crate::record::{RecordError, RecordShape, MINIMUM_SAMPLES};

/// How to turn a WAV file's samples into accelerations.
#[derive(Debug, Clone, PartialEq)]
pub struct WavOptions {
    /// The acceleration at full scale, in `unit`: one value for every channel, or one per
    /// channel read (in the order of the channels asked for).
    pub calibration: Vec<f64>,
    /// The unit of `calibration` (m/s² when `None`).
    pub unit: Option<String>,
}

/// Whether `path` names a WAV file (by its extension, in any case).
pub fn is_wav(path: &Path) -> bool {
    path.extension()
        .and_then(|extension| extension.to_str())
        .is_some_and(|extension| extension.eq_ignore_ascii_case("wav"))
}

/// The number of channels of the WAV file at `path`.
pub fn channel_count(path: &Path) -> Result<usize, RecordError> {
    let reader = hound::WavReader::open(path).map_err(|error| RecordError::Io {
        path: path.display().to_string(),
        reason: format!("not a readable WAV file: {error}"),
    })?;
    Ok(usize::from(reader.spec().channels))
}

/// The 1-based channel number a column name asks for: `1`, `ch1`, `channel 1`.
fn channel_number(name: &str) -> Option<usize> {
    let trimmed = name.trim().to_ascii_lowercase();
    let digits = trimmed
        .strip_prefix("channel")
        .or_else(|| trimmed.strip_prefix("ch"))
        .unwrap_or(&trimmed)
        .trim();
    digits.parse::<usize>().ok().filter(|&number| number >= 1)
}

/// Reads the channels named in `columns` (`1`, `ch2`, `channel 3`; 1-based) of the WAV file
/// at `path`, handing each frame's time (`index / rate`) and calibrated accelerations to
/// `row`, in constant memory.
pub fn scan_wav<E: From<RecordError>>(
    path: &Path,
    options: &WavOptions,
    columns: &[String],
    mut row: impl FnMut(f64, &[f64]) -> Result<(), E>,
) -> Result<RecordShape, E> {
    let shown = path.display().to_string();
    let failed = |reason: String| RecordError::Io {
        path: shown.clone(),
        reason,
    };
    let wrong_option = |reason: String| RecordError::Options {
        path: shown.clone(),
        reason,
    };
    let mut reader = hound::WavReader::open(path)
        .map_err(|error| failed(format!("not a readable WAV file: {error}")))?;
    let spec = reader.spec();
    let channels = usize::from(spec.channels);
    let mut wanted = Vec::with_capacity(columns.len());
    for column in columns {
        let number = channel_number(column).ok_or_else(|| {
            wrong_option(format!(
                "\"{column}\" is not a channel: name the channels by number, 1 to {channels}"
            ))
        })?;
        if number > channels {
            return Err(wrong_option(format!(
                "channel {number} asked for, but the file has {channels} channel(s)"
            ))
            .into());
        }
        wanted.push(number - 1);
    }
    let unit = options.unit.as_deref().unwrap_or("m/s2");
    let unit_factor = acceleration_factor(unit).ok_or_else(|| {
        wrong_option(format!(
            "unit \"{unit}\" of the calibration is not known (known: {KNOWN_ACCELERATION_UNITS})"
        ))
    })?;
    let calibration: Vec<f64> = match options.calibration.len() {
        0 => {
            return Err(wrong_option(
                "a WAV file does not say what its full scale is: give the acceleration at \
                 full scale with --calibration (from the meter's export)"
                    .into(),
            )
            .into())
        }
        1 => vec![options.calibration[0]; wanted.len()],
        count if count == wanted.len() => options.calibration.clone(),
        count => {
            return Err(wrong_option(format!(
                "{count} calibration factors for {} channels: give one, or one per channel",
                wanted.len()
            ))
            .into())
        }
    };
    if let Some(bad) = calibration
        .iter()
        .find(|value| !(value.is_finite() && **value > 0.0))
    {
        return Err(wrong_option(format!("calibration {bad} is not a positive number")).into());
    }
    let scale: Vec<f64> = calibration
        .iter()
        .map(|value| value * unit_factor)
        .collect();
    let rate = f64::from(spec.sample_rate);
    if spec.sample_rate == 0 {
        return Err(failed("the file's sampling rate is 0 Hz".into()).into());
    }
    let full_scale = match spec.sample_format {
        hound::SampleFormat::Float => 1.0,
        hound::SampleFormat::Int => 2f64.powi(i32::from(spec.bits_per_sample) - 1),
    };
    let mut frame = vec![0.0; channels];
    let mut values = vec![0.0; wanted.len()];
    let mut samples = 0usize;
    let mut channel = 0usize;
    let mut next = |value: Result<f64, hound::Error>| -> Result<(), E> {
        let value = value.map_err(|error| failed(format!("sample {samples}: {error}")))?;
        frame[channel] = value / full_scale;
        channel += 1;
        if channel == channels {
            channel = 0;
            for ((value, &index), scale) in values.iter_mut().zip(&wanted).zip(&scale) {
                *value = frame[index] * scale;
                // A float file may hold any value, and the calibration multiplies it: held
                // to the CSV reader's limit, so that the VDV's fourth power stays finite.
                if !value.is_finite() || value.abs() > MAX_MAGNITUDE {
                    return Err(failed(format!(
                        "sample {samples}, channel {}: {value:e} m/s² after the calibration \
                         (magnitudes up to {MAX_MAGNITUDE:e} m/s² are read: the fourth power in \
                         the VDV must stay finite)",
                        index + 1
                    ))
                    .into());
                }
            }
            row(samples as f64 / rate, &values)?;
            samples += 1;
        }
        Ok(())
    };
    match spec.sample_format {
        hound::SampleFormat::Float => {
            for value in reader.samples::<f32>() {
                next(value.map(f64::from))?;
            }
        }
        hound::SampleFormat::Int => {
            for value in reader.samples::<i32>() {
                next(value.map(f64::from))?;
            }
        }
    }
    if samples < MINIMUM_SAMPLES {
        return Err(RecordError::TooShort {
            path: shown,
            samples,
            minimum: MINIMUM_SAMPLES,
        }
        .into());
    }
    Ok(RecordShape {
        samples,
        first_time: 0.0,
        last_time: (samples - 1) as f64 / rate,
        sample_rate_hz: rate,
        units: vec![
            crate::record::ColumnUnit::given_or_assumed(options.unit.as_deref());
            wanted.len()
        ],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn channels_are_named_by_number() {
        assert_eq!(channel_number("1"), Some(1));
        assert_eq!(channel_number("ch2"), Some(2));
        assert_eq!(channel_number("Channel 3"), Some(3));
        assert_eq!(channel_number("0"), None);
        assert_eq!(channel_number("x"), None);
    }

    fn write_wav(path: &Path, spec: hound::WavSpec, frames: &[[i32; 2]]) {
        let mut writer = hound::WavWriter::create(path, spec).unwrap();
        for frame in frames {
            for &sample in frame {
                writer.write_sample(sample).unwrap();
            }
        }
        writer.finalize().unwrap();
    }

    /// A meter's two channels at 1000 Hz, 16-bit integers.
    const TWO_CHANNELS_16_BIT: hound::WavSpec = hound::WavSpec {
        channels: 2,
        sample_rate: 1000,
        bits_per_sample: 16,
        sample_format: hound::SampleFormat::Int,
    };

    #[test]
    fn integer_samples_are_fractions_of_full_scale_times_the_calibration() {
        let folder = tempfile::tempdir().unwrap();
        let path = folder.path().join("meter.wav");
        let spec = TWO_CHANNELS_16_BIT;
        let frames: Vec<[i32; 2]> = (0..100).map(|i| [i * 100, -16384]).collect();
        write_wav(&path, spec, &frames);
        let options = WavOptions {
            calibration: vec![2.0],
            unit: Some("g".into()),
        };
        let mut rows = Vec::new();
        let shape = scan_wav(
            &path,
            &options,
            &["2".into(), "1".into()],
            |time, values| {
                rows.push((time, values.to_vec()));
                Ok::<(), RecordError>(())
            },
        )
        .unwrap();
        assert_eq!(shape.samples, 100);
        assert_eq!(shape.sample_rate_hz, 1000.0);
        let g = crate::record::layout::STANDARD_GRAVITY;
        // −16384 / 32768 of 2 g full scale = −1 g.
        assert_eq!(rows[7].1[0], -g);
        assert_eq!(rows[7].1[1], 700.0 / 32768.0 * 2.0 * g);
        assert_eq!(rows[7].0, 0.007);
    }

    #[test]
    fn a_sample_too_large_after_its_calibration_is_refused_naming_it() {
        let folder = tempfile::tempdir().unwrap();
        let write = |name: &str, odd: f32| {
            let path = folder.path().join(name);
            let spec = hound::WavSpec {
                channels: 1,
                sample_rate: 1000,
                bits_per_sample: 32,
                sample_format: hound::SampleFormat::Float,
            };
            let mut writer = hound::WavWriter::create(&path, spec).unwrap();
            for n in 0..200 {
                writer
                    .write_sample(if n == 150 { odd } else { 0.5f32 })
                    .unwrap();
            }
            writer.finalize().unwrap();
            path
        };
        let scan = |path: &Path, calibration: f64| {
            let options = WavOptions {
                calibration: vec![calibration],
                unit: None,
            };
            scan_wav(path, &options, &["1".into()], |_, _| {
                Ok::<(), RecordError>(())
            })
            .map_err(|error| error.to_string())
        };
        let large = write("large.wav", 1e20);
        // 1e20 × 1e50 m/s²: beyond the limit at sample 150, not before.
        let error = scan(&large, 1e50).unwrap_err();
        assert!(
            error.contains("large.wav")
                && error.contains("sample 150")
                && error.contains("e70 m/s²"),
            "{error}"
        );
        assert!(scan(&large, 1.0).is_ok());
        // A calibration so large that every sample is beyond it: refused at the first.
        let error = scan(&large, 1e300).unwrap_err();
        assert!(error.contains("sample 0"), "{error}");
        // Float files can hold an infinity or NaN.
        for (name, odd) in [("inf.wav", f32::INFINITY), ("nan.wav", f32::NAN)] {
            let error = scan(&write(name, odd), 1.0).unwrap_err();
            assert!(
                error.contains(name) && error.contains("sample 150"),
                "{error}"
            );
        }
    }

    #[test]
    fn refuses_what_it_cannot_know() {
        let folder = tempfile::tempdir().unwrap();
        let path = folder.path().join("meter.wav");
        let spec = TWO_CHANNELS_16_BIT;
        write_wav(&path, spec, &vec![[0, 0]; 100]);
        let scan = |calibration: Vec<f64>, unit: Option<&str>, columns: &[&str]| {
            let options = WavOptions {
                calibration,
                unit: unit.map(str::to_string),
            };
            let columns: Vec<String> = columns.iter().map(|c| c.to_string()).collect();
            scan_wav(&path, &options, &columns, |_, _| Ok::<(), RecordError>(()))
                .unwrap_err()
                .to_string()
        };
        assert!(scan(vec![], None, &["1"]).contains("--calibration"));
        assert!(scan(vec![1.0], None, &["3"]).contains("has 2 channel"));
        assert!(scan(vec![1.0], None, &["x"]).contains("by number"));
        assert!(scan(vec![1.0], Some("furlong"), &["1"]).contains("not known"));
        assert!(scan(vec![1.0, 2.0, 3.0], None, &["1", "2"]).contains("one per channel"));
        assert!(scan(vec![-1.0], None, &["1"]).contains("positive"));
        std::fs::write(&path, b"RIFF....not a wav").unwrap();
        assert!(scan(vec![1.0], None, &["1"]).contains("not a readable WAV"));
    }
}
