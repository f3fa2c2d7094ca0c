//! Dominant peaks of a spectrum.
//!
//! A peak is a local maximum: a bin (or the middle of a run of equal bins) higher than its
//! neighbours on both sides. The first and last bins are never peaks, since they have a
//! neighbour on one side only. Peaks below `relative_threshold` times the highest peak are
//! dropped; the rest are sorted by magnitude, largest first. With a minimum separation, a
//! peak closer than that to a larger peak already kept is dropped (greedy, largest first).
//!
//! The frequency and magnitude of a single-bin maximum are refined by fitting a parabola
//! through the bin and its two neighbours (on the values as given, so pass an amplitude
//! spectrum or a PSD as you want it interpolated). On a uniform axis with spacing Δf and
//! values α, β, γ at bins k−1, k, k+1 the vertex lies at
//!
//! ```text
//! p = (α − γ) / (2(α − 2β + γ)),   f = f_k + p·Δf,   magnitude = β − (α − γ)·p/4,   |p| ≤ ½.
//! ```

use serde::Serialize;

use super::error::SignalError;

/// Settings of [`find_peaks`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PeakOptions {
    /// Keep peaks of at least this fraction of the highest peak, in [0, 1]. Default 0.1.
    pub relative_threshold: f64,
    /// Minimum distance in Hz between kept peaks; 0 disables the check. Default 0.
    pub min_separation_hz: f64,
    /// Keep at most this many peaks (the largest); `None` keeps all. Default `None`.
    pub max_peaks: Option<usize>,
}

impl Default for PeakOptions {
    fn default() -> Self {
        Self {
            relative_threshold: 0.1,
            min_separation_hz: 0.0,
            max_peaks: None,
        }
    }
}

/// One spectral peak.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Peak {
    /// Interpolated peak frequency in Hz.
    pub frequency_hz: f64,
    /// Interpolated peak value, in the unit of the spectrum.
    pub magnitude: f64,
    /// Index of the maximal bin.
    pub bin: usize,
}

/// The dominant peaks of the spectrum `values` over `frequencies`, largest first.
///
/// Errors if the lengths differ, the frequencies are not finite and strictly increasing, or
/// an option is out of range. A spectrum without local maxima gives an empty list.
pub fn find_peaks(
    frequencies: &[f64],
    values: &[f64],
    options: &PeakOptions,
) -> Result<Vec<Peak>, SignalError> {
    check_axis(frequencies, values)?;
    if !(0.0..=1.0).contains(&options.relative_threshold) {
        return Err(SignalError::InvalidThreshold(options.relative_threshold));
    }
    if !(options.min_separation_hz.is_finite() && options.min_separation_hz >= 0.0) {
        return Err(SignalError::InvalidSeparation(options.min_separation_hz));
    }

    let maxima = local_maxima(values);
    let highest = maxima
        .iter()
        .map(|&k| values[k])
        .fold(f64::NEG_INFINITY, f64::max);
    let threshold = options.relative_threshold * highest;

    let mut candidates: Vec<Peak> = maxima
        .into_iter()
        .filter(|&k| values[k] >= threshold)
        .map(|k| refine(frequencies, values, k))
        .collect();
    candidates.sort_by(|a, b| {
        b.magnitude
            .total_cmp(&a.magnitude)
            .then(a.frequency_hz.total_cmp(&b.frequency_hz))
    });

    let limit = options.max_peaks.unwrap_or(usize::MAX);
    let mut kept: Vec<Peak> = Vec::new();
    for peak in candidates {
        if kept.len() >= limit {
            break;
        }
        let far_enough = kept
            .iter()
            .all(|k| (k.frequency_hz - peak.frequency_hz).abs() >= options.min_separation_hz);
        if far_enough {
            kept.push(peak);
        }
    }
    Ok(kept)
}

/// Checks that `frequencies` and `values` have equal length and the axis is finite and
/// strictly increasing.
pub(crate) fn check_axis(frequencies: &[f64], values: &[f64]) -> Result<(), SignalError> {
    if frequencies.len() != values.len() {
        return Err(SignalError::LengthMismatch {
            frequencies: frequencies.len(),
            values: values.len(),
        });
    }
    let ordered = frequencies.iter().all(|f| f.is_finite())
        && frequencies.windows(2).all(|pair| pair[0] < pair[1]);
    if ordered {
        Ok(())
    } else {
        Err(SignalError::UnorderedFrequencies)
    }
}

/// Indices of the interior local maxima; a plateau counts once, at its middle.
fn local_maxima(values: &[f64]) -> Vec<usize> {
    let mut maxima = Vec::new();
    let n = values.len();
    let mut i = 1;
    while i + 1 < n {
        if values[i - 1] < values[i] {
            let mut end = i;
            while end + 1 < n && values[end + 1] == values[i] {
                end += 1;
            }
            if end + 1 < n && values[end + 1] < values[i] {
                maxima.push((i + end) / 2);
            }
            i = end + 1;
        } else {
            i += 1;
        }
    }
    maxima
}

/// The peak at bin `k`, refined by parabolic interpolation when `k` is a strict maximum.
fn refine(frequencies: &[f64], values: &[f64], k: usize) -> Peak {
    let (alpha, beta, gamma) = (values[k - 1], values[k], values[k + 1]);
    let curvature = alpha - 2.0 * beta + gamma;
    let strict = beta > alpha && beta > gamma;
    if !(strict && curvature < 0.0 && curvature.is_finite()) {
        return Peak {
            frequency_hz: frequencies[k],
            magnitude: beta,
            bin: k,
        };
    }
    let offset = 0.5 * (alpha - gamma) / curvature;
    let spacing = if offset >= 0.0 {
        frequencies[k + 1] - frequencies[k]
    } else {
        frequencies[k] - frequencies[k - 1]
    };
    Peak {
        frequency_hz: frequencies[k] + offset * spacing,
        magnitude: beta - 0.25 * (alpha - gamma) * offset,
        bin: k,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axis(n: usize) -> Vec<f64> {
        (0..n).map(|k| k as f64).collect()
    }

    #[test]
    fn parabola_vertex_is_recovered_exactly() {
        // y = 5 − (f − 3.3)²: vertex at 3.3 with value 5.
        let f = axis(8);
        let y: Vec<f64> = f.iter().map(|x| 5.0 - (x - 3.3) * (x - 3.3)).collect();
        let peaks = find_peaks(&f, &y, &PeakOptions::default()).unwrap();
        assert_eq!(peaks.len(), 1);
        assert_eq!(peaks[0].bin, 3);
        assert!((peaks[0].frequency_hz - 3.3).abs() < 1e-12);
        assert!((peaks[0].magnitude - 5.0).abs() < 1e-12);
    }

    #[test]
    fn plateau_counts_once_at_its_middle() {
        let y = [0.0, 1.0, 2.0, 2.0, 2.0, 1.0, 0.0];
        let peaks = find_peaks(&axis(7), &y, &PeakOptions::default()).unwrap();
        assert_eq!(peaks.len(), 1);
        assert_eq!(peaks[0].bin, 3);
        assert_eq!(peaks[0].frequency_hz, 3.0);
    }

    #[test]
    fn edges_and_monotone_runs_are_not_peaks() {
        let y = [5.0, 4.0, 3.0, 3.0, 4.0, 6.0];
        assert!(find_peaks(&axis(6), &y, &PeakOptions::default())
            .unwrap()
            .is_empty());
    }

    #[test]
    fn threshold_separation_and_limit() {
        let y = [0.0, 10.0, 0.0, 9.0, 0.0, 0.5, 0.0, 4.0, 0.0];
        let f = axis(9);
        let all = find_peaks(&f, &y, &PeakOptions::default()).unwrap();
        let bins: Vec<usize> = all.iter().map(|p| p.bin).collect();
        assert_eq!(bins, vec![1, 3, 7]); // 0.5 < 10 % of 10
        let separated = PeakOptions {
            min_separation_hz: 2.5,
            ..PeakOptions::default()
        };
        let bins: Vec<usize> = find_peaks(&f, &y, &separated)
            .unwrap()
            .iter()
            .map(|p| p.bin)
            .collect();
        assert_eq!(bins, vec![1, 7]);
        let limited = PeakOptions {
            max_peaks: Some(1),
            ..PeakOptions::default()
        };
        assert_eq!(find_peaks(&f, &y, &limited).unwrap().len(), 1);
    }

    #[test]
    fn rejects_bad_input() {
        let o = PeakOptions::default();
        assert!(matches!(
            find_peaks(&[0.0, 1.0], &[1.0], &o),
            Err(SignalError::LengthMismatch {
                frequencies: 2,
                values: 1
            })
        ));
        assert_eq!(
            find_peaks(&[0.0, 0.0], &[1.0, 2.0], &o),
            Err(SignalError::UnorderedFrequencies)
        );
        let bad = PeakOptions {
            relative_threshold: 1.5,
            ..o
        };
        assert_eq!(
            find_peaks(&[0.0], &[1.0], &bad),
            Err(SignalError::InvalidThreshold(1.5))
        );
        let bad = PeakOptions {
            min_separation_hz: -1.0,
            ..o
        };
        assert_eq!(
            find_peaks(&[0.0], &[1.0], &bad),
            Err(SignalError::InvalidSeparation(-1.0))
        );
    }
}
