//! Text cells of the CSV files the harness writes, made safe to open in a spreadsheet.
//!
//! A cell that begins with `=`, `+`, `-` or `@` (or a tab or a carriage return, which some
//! spreadsheets skip before reading a formula) is taken for a formula when the file is
//! opened, and a formula can run commands or send data away ("CSV injection"). Every text
//! cell the harness writes from names it did not choose (FMU variable names, SSP component
//! names, record file names, task names, error messages) goes through [`spreadsheet_safe`],
//! which puts a `'` before such a first character, as OWASP advises. Number cells are
//! written by the harness itself and left as they are.

use std::borrow::Cow;

/// The first characters that make a spreadsheet read a cell as a formula.
const FORMULA_STARTS: [char; 6] = ['=', '+', '-', '@', '\t', '\r'];

/// `text` as a CSV text cell: with a leading `'` when its first character would start a
/// formula, unchanged otherwise.
pub fn spreadsheet_safe(text: &str) -> Cow<'_, str> {
    match text.chars().next() {
        Some(first) if FORMULA_STARTS.contains(&first) => Cow::Owned(format!("'{text}")),
        _ => Cow::Borrowed(text),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formula_starts_are_quoted_and_everything_else_is_left_alone() {
        for hostile in [
            "=cmd|' /C calc'!A0",
            "+1+1",
            "-2+3",
            "@SUM(A1)",
            "\tx",
            "\rx",
        ] {
            assert_eq!(spreadsheet_safe(hostile), format!("'{hostile}"));
        }
        for plain in ["position", "field.csv", "", "a=b", "component.output"] {
            assert!(
                matches!(spreadsheet_safe(plain), Cow::Borrowed(_)),
                "{plain}"
            );
        }
    }
}
