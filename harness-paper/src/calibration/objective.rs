//! The misfit of a model to a run's estimates: the log-ratios of measured to modelled
//! transmissibility and band powers, each over its standard error. The run's road roughness
//! is not a parameter the search sees: for each model, the roughness that fits the run's
//! frame bands best is found in closed form (the bands' log-ratios' weighted mean, since a
//! rougher road scales every band power by one factor), which is the run's fitted
//! roughness.

use harness_core::iso2631::Axis;
use nalgebra::Complex;

use super::estimates::Estimates;
use super::segments::{Channel, SegmentSpectra, KERNEL_REACH, KERNEL_STEPS};
use crate::measurement_points::{axis_index, road_height_density, source_gains, Point};
use crate::model::PaperModel;

/// The model's spectra at a run's bins, for a road of unit roughness (Gd(n0) = 1 m³).
#[derive(Debug, Clone)]
pub struct ModelSpectra {
    /// |H| floor to seat per axis x, y, z at each bin (zero where the floor does not move).
    pub transmissibility: [Vec<f64>; 3],
    /// PSD per channel of the run (the order of the segment spectra's channels), (m/s²)²/Hz.
    pub density: Vec<Vec<f64>>,
}

/// The spectra of `model` at `speed` (m/s) over the bins of `spectra`, as the Welch
/// estimates expect them: the model's spectra averaged over the window's spectral kernel
/// about each bin (without it the resonance's spectra, smeared over a bin or two by the
/// 8 s window, would bias k2 and c2 by a few tenths of a per cent). `None` for a model
/// without a road or a singular one.
pub fn model_spectra(
    model: &PaperModel,
    speed: f64,
    spectra: &SegmentSpectra,
) -> Option<ModelSpectra> {
    let contact_length = model.half_car?.lc;
    let bins = spectra.frequencies.len();
    let steps = KERNEL_STEPS as f64;
    let reach = KERNEL_REACH as isize;
    let fine_step = spectra.resolution_hz / steps;
    // Fine point p is at (p − reach)·Δf/steps + the first bin's frequency.
    let first = spectra.frequencies.first().copied().unwrap_or(0.0);
    let fine_count = (bins - 1) * KERNEL_STEPS + 2 * KERNEL_REACH + 1;
    let channels = spectra.channels.len();
    let mut cross = vec![[Complex::new(0.0, 0.0); 3]; fine_count];
    let mut floor = vec![[0.0f64; 3]; fine_count];
    let mut density = vec![vec![0.0f64; fine_count]; channels];
    for point in 0..fine_count {
        let frequency = first + (point as isize - reach) as f64 * fine_step;
        if frequency <= 0.0 {
            continue;
        }
        let road = road_height_density(1.0, speed, contact_length, frequency);
        if road == 0.0 {
            continue;
        }
        let omega = 2.0 * std::f64::consts::PI * frequency;
        let sources = source_gains(model, speed, omega)?;
        for axis in 0..3 {
            for source in &sources {
                let f = source.gain(Point::Floor, axis);
                cross[point][axis] += f.conj() * source.gain(Point::Seat, axis) * road;
                floor[point][axis] += f.norm_sqr() * road;
            }
        }
        for ((measured, axis), slot) in spectra.channels.iter().zip(density.iter_mut()) {
            let power: f64 = sources
                .iter()
                .map(|source| source.gain(*measured, axis_index(*axis)).norm_sqr())
                .sum();
            slot[point] = power * road;
        }
    }
    let kernel = &spectra.kernel;
    let mut transmissibility = [vec![0.0; bins], vec![0.0; bins], vec![0.0; bins]];
    let mut smeared = vec![vec![0.0; bins]; channels];
    for bin in 0..bins {
        let centre = bin * KERNEL_STEPS + KERNEL_REACH;
        let taps = centre - KERNEL_REACH..=centre + KERNEL_REACH;
        for axis in 0..3 {
            let (mut sum_cross, mut sum_floor) = (Complex::new(0.0, 0.0), 0.0);
            for (weight, point) in kernel.iter().zip(taps.clone()) {
                sum_cross += cross[point][axis] * *weight;
                sum_floor += floor[point][axis] * weight;
            }
            if sum_floor > 0.0 {
                transmissibility[axis][bin] = sum_cross.norm() / sum_floor;
            }
        }
        for (slot, fine) in smeared.iter_mut().zip(&density) {
            slot[bin] = kernel
                .iter()
                .zip(taps.clone())
                .map(|(weight, point)| weight * fine[point])
                .sum();
        }
    }
    Some(ModelSpectra {
        transmissibility,
        density: smeared,
    })
}

/// A run's residuals against a model, and the roughness that fits it.
#[derive(Debug, Clone)]
pub struct RunFit {
    pub residuals: Vec<f64>,
    /// ln of the fitted Gd(n0), m³.
    pub log_roughness: f64,
    /// The transmissibility's ln(measured/modelled) per axis, in bin order, each with its
    /// standard error.
    pub transmissibility_log_ratios: Vec<(Axis, Vec<(f64, f64)>)>,
    /// The bands' ln(measured/modelled at the fitted roughness) per channel, with theirs.
    pub band_log_ratios: Vec<(Channel, Vec<(f64, f64)>)>,
}

/// The misfit of `model` to a run's `estimates`.
pub fn run_fit(
    model_spectra: &ModelSpectra,
    spectra: &SegmentSpectra,
    estimates: &Estimates,
) -> Option<RunFit> {
    let mut residuals = Vec::new();
    let mut transmissibility_log_ratios = Vec::new();
    for entry in &estimates.transmissibility {
        let modelled = &model_spectra.transmissibility[axis_index(entry.axis)];
        let mut ratios = Vec::with_capacity(entry.bins.len());
        for ((bin, measured), error) in entry.bins.iter().zip(&entry.magnitude).zip(&entry.error) {
            if modelled[*bin] <= 0.0 {
                continue;
            }
            let ratio = (measured / modelled[*bin]).ln();
            ratios.push((ratio, *error));
            residuals.push(ratio / error);
        }
        transmissibility_log_ratios.push((entry.axis, ratios));
    }
    // Bands against the model at unit roughness; the roughness is their weighted mean.
    let mut band_terms = Vec::new();
    for channel_bands in &estimates.bands {
        let index = spectra.channel(channel_bands.channel)?;
        let density = &model_spectra.density[index];
        let mut terms = Vec::new();
        for band in &channel_bands.bands {
            let modelled: f64 =
                density[band.bins.clone()].iter().sum::<f64>() * spectra.resolution_hz;
            if modelled > 0.0 {
                terms.push(((band.power / modelled).ln() - band.log_bias, band.error));
            }
        }
        if !terms.is_empty() {
            band_terms.push((channel_bands.channel, terms));
        }
    }
    let (weighted, weights) = band_terms.iter().flat_map(|(_, terms)| terms.iter()).fold(
        (0.0, 0.0),
        |(sum, total), (ratio, error)| {
            let weight = 1.0 / (error * error);
            (sum + weight * ratio, total + weight)
        },
    );
    if weights == 0.0 {
        return None;
    }
    let log_roughness = weighted / weights;
    let mut band_log_ratios = Vec::new();
    for (channel, terms) in band_terms {
        let mut ratios = Vec::with_capacity(terms.len());
        for (ratio, error) in terms {
            ratios.push((ratio - log_roughness, error));
            residuals.push((ratio - log_roughness) / error);
        }
        band_log_ratios.push((channel, ratios));
    }
    Some(RunFit {
        residuals,
        log_roughness,
        transmissibility_log_ratios,
        band_log_ratios,
    })
}
