//! The plain statistics of a record that several parts of the crate need: its r.m.s. value
//! and its largest magnitude. No checks: an empty record gives 0, a NaN propagates (the
//! ISO 2631-1 metrics check their input first; the optimiser ranks NaN last).

/// `[ (1/N) Σ a² ]^½`; 0 for an empty record.
pub fn root_mean_square(samples: &[f64]) -> f64 {
    if samples.is_empty() {
        return 0.0;
    }
    (samples.iter().map(|value| value * value).sum::<f64>() / samples.len() as f64).sqrt()
}

/// `max |a|`; 0 for an empty record.
pub fn peak_magnitude(samples: &[f64]) -> f64 {
    samples
        .iter()
        .fold(0.0, |peak: f64, value| peak.max(value.abs()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rms_and_peak_of_a_square_wave() {
        let samples = [2.0, -2.0, 2.0, -2.0];
        assert_eq!(root_mean_square(&samples), 2.0);
        assert_eq!(peak_magnitude(&samples), 2.0);
        assert_eq!(root_mean_square(&[]), 0.0);
        assert_eq!(peak_magnitude(&[]), 0.0);
        assert!(root_mean_square(&[1.0, f64::NAN]).is_nan());
    }
}
