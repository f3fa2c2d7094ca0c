//! The seat's end-stops: bump stops that take over from the suspension when the seat travels
//! more than its free stroke from its static position, up or down.
//!
//! Beyond the free stroke s the stop is compressed by e = |travel| − s and pushes the seat
//! back with a progressive spring and a damper, F = k_stop·e·(1 + (e/e_p)²) + c_stop·ė, and
//! never pulls (F ≥ 0, and zero while e ≤ 0): a unilateral Kelvin–Voigt contact, the law of
//! the tyres as well (see Gilardi and Sharf, "Literature survey of contact dynamics
//! modelling", Mechanism and Machine Theory 37 (2002) 1213–1239). The stiffness doubles
//! over e_p = 10 mm of compression, as a rubber bump stop's does. The defaults (a free
//! stroke of ±50 mm, the 100 mm total stroke of a tractor suspension seat;
//! k_stop = 200 kN/m, c_stop = 1000 N·s/m, which stop an 80 kg seat arriving at 0.5 m/s within
//! about 10 mm) are assumed, as the README says.

use super::parameters::{ModelKind, Parameters};

/// The compression over which the stops' stiffness doubles, m.
pub const PROGRESSION: f64 = 0.01;

/// The seat's end-stops.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EndStops {
    free_stroke: f64,
    stiffness: f64,
    damping: f64,
}

impl EndStops {
    /// The stops of a model with a suspended seat on a frame (the half-car and the full
    /// vehicle); `None` for the paper's model and for a zero stop stiffness.
    pub fn new(parameters: &Parameters) -> Option<EndStops> {
        if parameters.model == ModelKind::Paper || parameters.end_stop_stiffness == 0.0 {
            return None;
        }
        Some(EndStops {
            free_stroke: parameters.seat_free_stroke,
            stiffness: parameters.end_stop_stiffness,
            damping: parameters.end_stop_damping,
        })
    }

    /// Whether the seat at travel `travel` (m, from its static position) is inside its free
    /// stroke, where the stops do nothing.
    #[inline]
    pub fn is_free(&self, travel: f64) -> bool {
        travel.abs() <= self.free_stroke
    }

    /// The stops' force on the seat (up positive; the frame feels the opposite), N, at travel
    /// `travel` (m) and its rate `travel_rate` (m/s).
    pub fn force(&self, travel: f64, travel_rate: f64) -> f64 {
        if self.is_free(travel) {
            return 0.0;
        }
        let direction = travel.signum();
        let compression = travel.abs() - self.free_stroke;
        let compression_rate = direction * travel_rate;
        let relative = compression / PROGRESSION;
        let push = self.stiffness * compression * (1.0 + relative * relative)
            + self.damping * compression_rate;
        -direction * push.max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stops() -> EndStops {
        EndStops::new(&Parameters {
            model: ModelKind::HalfCar,
            ..Parameters::default()
        })
        .unwrap()
    }

    #[test]
    fn the_stops_push_back_beyond_the_free_stroke_and_never_pull() {
        let stops = stops();
        let free = Parameters::default().seat_free_stroke;
        assert_eq!(stops.force(0.9 * free, 5.0), 0.0);
        assert_eq!(stops.force(-free, -5.0), 0.0);
        // 10 mm beyond the stroke, at rest: k·e·(1 + 1) = 200000 · 0.01 · 2 = 4000 N down.
        let force = stops.force(free + 0.01, 0.0);
        assert!((force + 4000.0).abs() < 1e-9, "{force}");
        // The same below, pushing up.
        assert!((stops.force(-free - 0.01, 0.0) - 4000.0).abs() < 1e-9);
        // Leaving the stop fast, the damper would pull: the force is zero instead.
        assert_eq!(stops.force(free + 0.001, -10.0), 0.0);
        // Arriving, the damper adds: 1000 N·s/m · 1 m/s.
        let arriving = stops.force(free + 0.01, 1.0);
        assert!((arriving + 5000.0).abs() < 1e-9, "{arriving}");
    }

    #[test]
    fn the_paper_model_and_a_zero_stiffness_have_no_stops() {
        assert!(EndStops::new(&Parameters::default()).is_none());
        let none = Parameters {
            model: ModelKind::FullVehicle,
            end_stop_stiffness: 0.0,
            ..Parameters::default()
        };
        assert!(EndStops::new(&none).is_none());
    }
}
