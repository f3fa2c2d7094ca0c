//! Numbers printed at the precision they mean: a frequency of 124.99999999999999 Hz is
//! 125 Hz, a duration of 10.002 s from a trace's last stamp is 10 s at its resolution.

/// `value` with at most `digits` significant digits, in plain notation from 1e-4 to 1e9
/// (trailing zeros dropped: 5.6901 with 3 digits is "5.69", 124.99999999999999 is "125"), in
/// scientific notation outside.
pub fn significant(value: f64, digits: usize) -> String {
    if !value.is_finite() {
        return value.to_string();
    }
    if value == 0.0 {
        return "0".into();
    }
    let digits = digits.max(1);
    let magnitude = value.abs().log10().floor() as i32;
    if !(-4..9).contains(&magnitude) {
        return format!("{:.*e}", digits - 1, value);
    }
    // Rounding may carry into the next decade (99.96 → 100.0): format once, then recount.
    let decimals = (digits as i32 - 1 - magnitude).max(0) as usize;
    trim_zeros(&format!("{value:.decimals$}"))
}

/// `values` written at one precision, as a table's column (or row) of one quantity is: the
/// decimals that give the largest magnitude `digits` significant digits, for every value
/// (zeros kept: 0.1050 beside 0.3500, not 0.105 beside 0.35).
pub fn at_one_precision(values: &[f64], digits: usize) -> Vec<String> {
    let largest = values
        .iter()
        .filter(|value| value.is_finite())
        .fold(0.0f64, |most, value| most.max(value.abs()));
    if largest == 0.0 {
        return values
            .iter()
            .map(|value| significant(*value, digits))
            .collect();
    }
    let magnitude = largest.log10().floor() as i32;
    if !(-4..9).contains(&magnitude) {
        return values
            .iter()
            .map(|value| significant(*value, digits))
            .collect();
    }
    let decimals = (digits.max(1) as i32 - 1 - magnitude).max(0) as usize;
    values
        .iter()
        .map(|value| {
            if value.is_finite() {
                format!("{value:.decimals$}")
            } else {
                value.to_string()
            }
        })
        .collect()
}

/// Hours as typed: "8", "2.5", "0.25" (at most three decimals).
pub fn hours(value: f64) -> String {
    trim_zeros(&format!("{value:.3}"))
}

/// A daily duration in words: "35 min" below an hour, "2.3 h", "more than 24 h".
pub fn duration_h(hours: f64) -> String {
    if hours > 24.0 {
        "more than 24 h".into()
    } else if hours < 1.0 {
        format!("{:.0} min", hours * 60.0)
    } else {
        format!("{hours:.1} h")
    }
}

fn trim_zeros(text: &str) -> String {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text.to_string()
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_column_is_written_at_one_precision() {
        assert_eq!(
            super::at_one_precision(&[0.1225, 0.105, 0.35], 4),
            ["0.1225", "0.1050", "0.3500"]
        );
        assert_eq!(
            super::at_one_precision(&[1.816, 1.52, 2.534], 4),
            ["1.816", "1.520", "2.534"]
        );
        assert_eq!(super::at_one_precision(&[0.0, 0.0], 4), ["0", "0"]);
    }

    use super::*;

    #[test]
    fn prints_what_the_number_means() {
        assert_eq!(significant(124.999_999_999_999_99, 4), "125");
        assert_eq!(significant(5.6901, 3), "5.69");
        assert_eq!(significant(99.96, 3), "100");
        assert_eq!(significant(0.012_345, 3), "0.0123");
        assert_eq!(significant(-2.5, 3), "-2.5");
        assert_eq!(significant(0.0, 3), "0");
        assert_eq!(significant(1.5e-7, 2), "1.5e-7");
        assert_eq!(hours(8.0), "8");
        assert_eq!(hours(2.5), "2.5");
        assert_eq!(hours(0.25), "0.25");
        assert_eq!(duration_h(0.5), "30 min");
        assert_eq!(duration_h(2.34), "2.3 h");
        assert_eq!(duration_h(30.0), "more than 24 h");
    }
}
