//! One run of the model, whichever equations run: the paper's model and the half-car (three
//! coordinates, see [`super::planar`]) or the full vehicle (four, see
//! [`super::full_vehicle`]). Both keep the same fixed time grid and answer the same calls.

use std::sync::Arc;

use super::contact::AirborneSteps;
use super::dynamics::State;
use super::full_vehicle::FullVehicleSimulation;
use super::half_car::StaticDeflections;
use super::outputs::{Output, Outputs};
use super::parameters::{ModelKind, Parameters};
use super::planar::PlanarSimulation;
use super::road::{RoadCache, RoadProfile};
use super::simulation_error::SimulationError;
use super::snapshot::{decode, encode, SnapshotError, FULL_VEHICLE_TAG, PLANAR_TAG};

/// One run of the model.
// The planar run carries the terrain's ChaCha generators; boxing it would add an indirection
// to every call of the paper's model, for nothing: one run per instance.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum Simulation {
    /// The paper's model or the half-car.
    Planar(PlanarSimulation),
    /// The full vehicle.
    FullVehicle(FullVehicleSimulation),
}

/// The same call on whichever run it is.
macro_rules! each {
    ($self:expr, $run:ident => $call:expr) => {
        match $self {
            Simulation::Planar($run) => $call,
            Simulation::FullVehicle($run) => $call,
        }
    };
}

impl Simulation {
    /// A run from rest (a model on a road: from its static equilibrium) at `start_time`.
    pub fn new(parameters: Parameters, start_time: f64) -> Result<Self, SimulationError> {
        Simulation::with_road(parameters, start_time, &RoadCache::default())
    }

    /// As [`Simulation::new`], reusing the road profiles of `roads` that are those of these
    /// parameters (generating one takes milliseconds; a GA runs thousands of times).
    pub fn with_road(
        parameters: Parameters,
        start_time: f64,
        roads: &RoadCache,
    ) -> Result<Self, SimulationError> {
        Ok(match parameters.model {
            ModelKind::FullVehicle => {
                Simulation::FullVehicle(FullVehicleSimulation::new(parameters, start_time, roads)?)
            }
            ModelKind::Paper | ModelKind::HalfCar => {
                let road = roads.find(
                    parameters.seed,
                    parameters.road_class,
                    parameters.tyre_contact_length,
                );
                Simulation::Planar(PlanarSimulation::with_road(parameters, start_time, road)?)
            }
        })
    }

    pub fn parameters(&self) -> &Parameters {
        each!(self, run => run.parameters())
    }

    /// The instant last reached.
    pub fn time(&self) -> f64 {
        each!(self, run => run.time())
    }

    pub fn start_time(&self) -> f64 {
        each!(self, run => run.start_time())
    }

    /// The state of the paper's model or the half-car; `None` for the full vehicle.
    pub fn planar_state(&self) -> Option<&State> {
        match self {
            Simulation::Planar(run) => Some(run.state()),
            Simulation::FullVehicle(_) => None,
        }
    }

    /// One output at the current instant.
    pub fn output(&mut self, output: Output) -> f64 {
        each!(self, run => run.output(output))
    }

    /// Every output at the current instant.
    pub fn outputs(&mut self) -> Outputs {
        Outputs::from_fn(|output| self.output(output))
    }

    /// Advances to `target` (s).
    pub fn advance_to(&mut self, target: f64) -> Result<(), SimulationError> {
        each!(self, run => run.advance_to(target))
    }

    /// Changes tunable parameters during a run.
    pub fn set_parameters(&mut self, parameters: Parameters) -> Result<(), SimulationError> {
        each!(self, run => run.set_parameters(parameters))
    }

    /// The tolerance within which two instants are the same.
    pub fn time_tolerance(&self, time: f64) -> f64 {
        each!(self, run => run.time_tolerance(time))
    }

    pub fn static_deflections(&self) -> StaticDeflections {
        match self {
            Simulation::Planar(run) => *run.static_deflections(),
            Simulation::FullVehicle(run) => run.static_deflections(),
        }
    }

    /// The road profiles the run uses, to keep for the next run.
    pub fn road_profiles(&self) -> Vec<Arc<RoadProfile>> {
        match self {
            Simulation::Planar(run) => run.road_profile().into_iter().collect(),
            Simulation::FullVehicle(run) => run.road_profiles().to_vec(),
        }
    }

    /// Whether the run is still where it started, in its initial state.
    pub fn is_at_rest_at_start(&self) -> bool {
        each!(self, run => run.is_at_rest_at_start())
    }

    /// How long each tyre (each axle's, for the full vehicle) has been off the road.
    pub fn airborne_steps(&self) -> &AirborneSteps {
        each!(self, run => run.airborne_steps())
    }

    /// The run as bytes (see [`super::snapshot`]).
    pub fn to_bytes(&self) -> Vec<u8> {
        match self {
            Simulation::Planar(run) => encode(&run.snapshot_parts(), PLANAR_TAG),
            Simulation::FullVehicle(run) => encode(&run.snapshot_parts(), FULL_VEHICLE_TAG),
        }
    }

    /// A run restored from [`Simulation::to_bytes`]. Bytes that are not the state of a run
    /// are refused, in bounded time; nothing is replayed.
    pub fn from_bytes(bytes: &[u8]) -> Result<Simulation, SnapshotError> {
        if bytes.starts_with(FULL_VEHICLE_TAG) {
            let parts = decode(bytes, FULL_VEHICLE_TAG)?;
            if parts.parameters.model != ModelKind::FullVehicle {
                return Err(SnapshotError::Invalid(
                    "a full vehicle's state carries the parameters of another model".into(),
                ));
            }
            let run = FullVehicleSimulation::from_snapshot_parts(parts, &RoadCache::default())
                .map_err(|error| SnapshotError::Invalid(error.to_string()))?;
            return Ok(Simulation::FullVehicle(run));
        }
        let parts = decode(bytes, PLANAR_TAG)?;
        if parts.parameters.model == ModelKind::FullVehicle {
            return Err(SnapshotError::Invalid(
                "the state of a three-coordinate model carries the full vehicle's parameters"
                    .into(),
            ));
        }
        Ok(Simulation::Planar(PlanarSimulation::from_snapshot_parts(
            parts,
        )?))
    }
}
