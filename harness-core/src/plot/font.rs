//! The one font used for all text: DejaVu Sans from the `dejavu` crate, registered with plotters'
//! `ab_glyph` text renderer under the family name `sans-serif`.

use std::sync::OnceLock;

use plotters::style::FontStyle;

use super::PlotError;

/// The family every text style in this module uses (plotters' `FontFamily::SansSerif`).
pub(crate) const FAMILY: &str = "sans-serif";

static REGISTERED: OnceLock<Result<(), String>> = OnceLock::new();

/// Registers the embedded font once per process (later calls return the first outcome).
pub(crate) fn ensure_registered() -> Result<(), PlotError> {
    REGISTERED
        // Only the regular face: plotters falls back to it for every other style.
        .get_or_init(|| register(dejavu::sans::regular(), FontStyle::Normal))
        .clone()
        .map_err(PlotError::Font)
}

/// Registers `bytes` (a TrueType/OpenType file) as the `sans-serif` family in style `style`.
pub(crate) fn register(bytes: &'static [u8], style: FontStyle) -> Result<(), String> {
    plotters::style::register_font(FAMILY, style, bytes).map_err(|_| {
        format!(
            "the embedded font for '{FAMILY}' ({} style, {} bytes) could not be parsed",
            style.as_str(),
            bytes.len()
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn registration_succeeds_and_is_repeatable() {
        ensure_registered().unwrap();
        ensure_registered().unwrap();
    }

    #[test]
    fn bad_font_bytes_are_an_error() {
        let err = register(b"definitely not a font", FontStyle::Italic).unwrap_err();
        assert!(err.contains("could not be parsed"), "{err}");
    }
}
