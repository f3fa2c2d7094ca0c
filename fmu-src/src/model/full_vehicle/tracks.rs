//! The road under the full vehicle's four tyres: a left and a right wheel track of one ISO
//! 8608 road (see [`crate::model::road`] and [`crate::model::parallel_tracks`]), the front
//! tyres at x = V·(t − t0) and each rear tyre on its front tyre's track a wheelbase behind.
//! The coherence between the tracks is that of the front track width; rear tyres on a
//! different track width still ride their front tyres' tracks.

use std::sync::Arc;

use super::dynamics::TyreInputs;
use crate::model::parameters::{ParallelTracks, Parameters};
use crate::model::road::{RoadCache, RoadProfile};
use crate::model::time_grid::count_as_real;

/// The two tracks and where the tyres are on them.
#[derive(Debug, Clone)]
pub struct TrackExcitation {
    left: Arc<RoadProfile>,
    right: Arc<RoadProfile>,
    speed: f64,
    start_time: f64,
    wheelbase: f64,
    solver_step: f64,
    /// The factor on the profiles' heights that gives the run's roughness (`Gd0`).
    height_scale: f64,
    /// The last grid point whose inputs were computed, and the inputs there.
    last_grid_input: Option<(u64, TyreInputs)>,
}

impl TrackExcitation {
    /// The tracks of `parameters`, taken from `roads` when kept there, made otherwise.
    pub fn new(parameters: &Parameters, start_time: f64, roads: &RoadCache) -> TrackExcitation {
        let (seed, class, contact) = (
            parameters.seed,
            parameters.road_class,
            parameters.tyre_contact_length,
        );
        let left = roads
            .find(seed, class, contact)
            .unwrap_or_else(|| Arc::new(RoadProfile::generate(seed, class, contact)));
        let right = match parameters.tracks {
            ParallelTracks::Identical => left.clone(),
            ParallelTracks::Isotropic => {
                let width = parameters.front_track_width;
                roads
                    .find_right_track(seed, class, contact, width)
                    .unwrap_or_else(|| {
                        Arc::new(RoadProfile::generate_right_track(
                            seed, class, contact, width,
                        ))
                    })
            }
        };
        TrackExcitation {
            left,
            right,
            speed: parameters.travel_speed,
            start_time,
            wheelbase: parameters.wheelbase(),
            solver_step: parameters.solver_step,
            height_scale: parameters.road_height_scale(),
            last_grid_input: None,
        }
    }

    /// The profiles, left then right, to keep for the next run.
    pub fn profiles(&self) -> [Arc<RoadProfile>; 2] {
        [self.left.clone(), self.right.clone()]
    }

    fn grid_time(&self, interval: u64) -> f64 {
        self.start_time + count_as_real(interval) * self.solver_step
    }

    /// The road under the tyres at `time`.
    pub fn input(&self, time: f64) -> TyreInputs {
        let front = self.speed * (time - self.start_time);
        let rear = front - self.wheelbase;
        let points = [
            (&self.left, front),
            (&self.right, front),
            (&self.left, rear),
            (&self.right, rear),
        ];
        let mut input = TyreInputs::default();
        for (tyre, (profile, distance)) in points.into_iter().enumerate() {
            let (height, slope) = profile.evaluate(distance);
            input.heights[tyre] = self.height_scale * height;
            input.rates[tyre] = self.speed * (self.height_scale * slope);
        }
        input
    }

    /// The road at grid point t0 + n·Δt (n = `interval`).
    pub fn grid_input(&mut self, interval: u64) -> TyreInputs {
        match self.last_grid_input {
            Some((last, input)) if last == interval => input,
            _ => {
                let input = self.input(self.grid_time(interval));
                self.last_grid_input = Some((interval, input));
                input
            }
        }
    }

    /// The road at the three RK4 stage instants of the grid step from t0 + n·Δt.
    pub fn grid_stage_inputs(&mut self, interval: u64) -> [TyreInputs; 3] {
        let start = self.grid_input(interval);
        let middle = self.input(self.grid_time(interval) + 0.5 * self.solver_step);
        let end = self.grid_input(interval.saturating_add(1));
        [start, middle, end]
    }
}
