//! The seat–harvester model, with no FMI in it: parameters, the equations of motion
//! M q̈ + C q̇ + K q = F(t) of the paper or of the half-car, the terrain excitation or the
//! ISO 8608 road, and the RK4 integration.

pub mod contact;
pub mod dynamics;
pub mod end_stops;
pub mod excitation;
pub mod full_vehicle;
mod half_car;
mod inverse_fft;
pub mod outputs;
pub mod parallel_tracks;
pub mod parameters;
pub mod planar;
pub mod propagator;
pub mod road;
pub mod simulation;
pub mod simulation_error;
pub mod snapshot;
mod time_grid;

pub use dynamics::{LinearSystem, State};
pub use excitation::{Excitation, RoadExcitation, TerrainExcitation, WheelForces};
pub use half_car::StaticDeflections;
pub use outputs::{Output, Outputs};
pub use parameters::{
    FrontAxle, InvalidParameter, ModelKind, ParallelTracks, ParameterId, Parameters, SeatAxes,
    ROAD_CLASSES,
};
pub use simulation::Simulation;
pub use simulation_error::SimulationError;
pub use snapshot::SnapshotError;
