//! Signal analysis of records sampled at a fixed rate: second-order sections, Butterworth
//! low-pass filtering (causal and zero-phase), the FFT amplitude spectrum, Welch's power spectral density, dominant peaks and the share of energy in a
//! frequency band.
//!
//! Conventions: frequencies are in Hz, sample rates in samples per second, spectra are
//! single-sided from 0 Hz to the Nyquist frequency. Functions return [`SignalError`] on bad
//! input instead of panicking.
//!
//! ```
//! use harness_core::signal::{band_energy_share, welch_psd, Butterworth};
//!
//! let fs = 100.0;
//! let record: Vec<f64> = (0..2000)
//!     .map(|n| (2.0 * std::f64::consts::PI * 2.0 * n as f64 / fs).sin())
//!     .collect();
//! let smooth = Butterworth::low_pass(4, 20.0, fs)?.filtfilt(&record)?;
//! let psd = welch_psd(&smooth, fs, 512)?;
//! let share = band_energy_share(&psd.frequencies, &psd.density, 1.0, 4.0)?;
//! assert!(share > 0.95);
//! # Ok::<(), harness_core::signal::SignalError>(())
//! ```

mod band_energy;
mod butterworth;
mod cross_spectrum;
mod error;
mod peaks;
pub(crate) mod sos;
mod spectrum;
mod statistics;
mod third_octave;
mod welch;
mod window;
mod zero_phase;

pub use band_energy::band_energy_share;
pub use butterworth::Butterworth;
pub use cross_spectrum::{CrossSpectrum, CrossSpectrumAccumulator};
pub use error::SignalError;
pub(crate) use error::{check_sample_rate, InvalidSampleRate};
pub use peaks::{find_peaks, Peak, PeakOptions};
pub use sos::SecondOrderSection;
pub use spectrum::{amplitude_spectrum, AmplitudeSpectrum};
pub use statistics::{peak_magnitude, root_mean_square};
pub use third_octave::{
    band_pass_sections, third_octave_bands, ThirdOctaveAnalyser, ThirdOctaveBand, NOMINAL_BANDS_HZ,
};
pub use welch::{welch_psd, PowerSpectralDensity, WelchAccumulator};
pub use window::Window;
