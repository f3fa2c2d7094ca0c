//! A byte encoding of a [`Simulation`], for FMI's serialized FMU state.
//!
//! Layout (little-endian): the 8-byte tag, every parameter in table order as f64, the
//! start time, the step count (u64), the grid state (6 × f64; 8 for the full vehicle), the
//! current instant and the state there (7 × f64; 9), and the tyres' steps off the road:
//! total, current and longest interval, front then rear axle (6 × u64). The random sequence and the matrices are rebuilt from the
//! parameters, so a restored run continues bit for bit as the original would. Decoding
//! replays nothing (the random sequence seeks to any step count at once) and refuses bytes
//! that are not the state of a run: parameters out of their domains, non-finite numbers, a
//! time that does not follow from the start time and the step count.

use nalgebra::{Vector3, Vector4};

use super::contact::AirborneSteps;
use super::dynamics::State;
use super::full_vehicle::dynamics::FullState;
use super::parameters::{ParameterId, Parameters};
use super::simulation_error::{number, SimulationError};
use super::time_grid::{count_as_real, resolves_step, time_tolerance};

/// The tag of the paper's model and the half-car, with the layout's version (06: the
/// measurement points' positions and the road's roughness joined the parameters).
pub(super) const PLANAR_TAG: &[u8; 8] = b"SEATHV06";
/// The tag of the full vehicle, whose states have four coordinates (02: as the planar
/// layout's 06).
pub(super) const FULL_VEHICLE_TAG: &[u8; 8] = b"SEATFV02";

/// A state as the reals of a snapshot: its displacements, then its velocities.
pub(super) trait SnapshotState: Copy + PartialEq + std::fmt::Debug {
    /// The number of reals.
    const REALS: usize;
    fn reals(&self) -> Vec<f64>;
    /// The state of [`SnapshotState::REALS`] reals.
    fn from_reals(reals: &[f64]) -> Self;
    fn is_finite(&self) -> bool;
}

impl SnapshotState for State {
    const REALS: usize = 6;

    fn reals(&self) -> Vec<f64> {
        self.displacement
            .iter()
            .chain(self.velocity.iter())
            .copied()
            .collect()
    }

    fn from_reals(reals: &[f64]) -> Self {
        State {
            displacement: Vector3::new(reals[0], reals[1], reals[2]),
            velocity: Vector3::new(reals[3], reals[4], reals[5]),
        }
    }

    fn is_finite(&self) -> bool {
        State::is_finite(self)
    }
}

impl SnapshotState for FullState {
    const REALS: usize = 8;

    fn reals(&self) -> Vec<f64> {
        self.displacement
            .iter()
            .chain(self.velocity.iter())
            .copied()
            .collect()
    }

    fn from_reals(reals: &[f64]) -> Self {
        FullState {
            displacement: Vector4::new(reals[0], reals[1], reals[2], reals[3]),
            velocity: Vector4::new(reals[4], reals[5], reals[6], reals[7]),
        }
    }

    fn is_finite(&self) -> bool {
        FullState::is_finite(self)
    }
}

/// The length of a snapshot whose states are `S`.
pub(super) fn encoded_length<S: SnapshotState>() -> usize {
    8 + 8 * ParameterId::ALL.len() + 8 + 8 + S::REALS * 8 + 8 + S::REALS * 8 + 6 * 8
}

/// Why bytes could not be decoded into a simulation.
#[derive(Debug, Clone, PartialEq)]
pub enum SnapshotError {
    WrongLength { expected: usize, found: usize },
    WrongTag,
    Invalid(String),
}

impl std::fmt::Display for SnapshotError {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SnapshotError::WrongLength { expected, found } => write!(
                formatter,
                "a serialized state of this FMU has {expected} bytes, not {found}"
            ),
            SnapshotError::WrongTag => {
                formatter.write_str("the bytes are not a serialized state of this FMU")
            }
            SnapshotError::Invalid(reason) => {
                write!(formatter, "the serialized state is invalid: {reason}")
            }
        }
    }
}

impl std::error::Error for SnapshotError {}

/// The persistent part of a simulation.
pub(crate) struct SnapshotParts<S = State> {
    pub parameters: Parameters,
    pub start_time: f64,
    pub step_count: u64,
    pub grid_state: S,
    pub time: f64,
    pub state: S,
    pub airborne: AirborneSteps,
}

fn push_state<S: SnapshotState>(bytes: &mut Vec<u8>, state: &S) {
    for value in state.reals() {
        bytes.extend_from_slice(&value.to_le_bytes());
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
}

impl Reader<'_> {
    fn take8(&mut self) -> [u8; 8] {
        let (head, tail) = self.bytes.split_at(8);
        self.bytes = tail;
        head.try_into().expect("split_at(8) gives 8 bytes")
    }

    fn real(&mut self) -> f64 {
        f64::from_le_bytes(self.take8())
    }

    fn state<S: SnapshotState>(&mut self) -> S {
        let reals: Vec<f64> = (0..S::REALS).map(|_| self.real()).collect();
        S::from_reals(&reals)
    }
}

pub(super) fn encode<S: SnapshotState>(parts: &SnapshotParts<S>, tag: &[u8; 8]) -> Vec<u8> {
    let mut bytes = Vec::with_capacity(encoded_length::<S>());
    bytes.extend_from_slice(tag);
    for parameter in ParameterId::ALL {
        bytes.extend_from_slice(&parts.parameters.get(parameter).to_le_bytes());
    }
    bytes.extend_from_slice(&parts.start_time.to_le_bytes());
    bytes.extend_from_slice(&parts.step_count.to_le_bytes());
    push_state(&mut bytes, &parts.grid_state);
    bytes.extend_from_slice(&parts.time.to_le_bytes());
    push_state(&mut bytes, &parts.state);
    let counts = &parts.airborne;
    for count in [counts.total, counts.current, counts.longest]
        .iter()
        .flatten()
    {
        bytes.extend_from_slice(&count.to_le_bytes());
    }
    debug_assert_eq!(bytes.len(), encoded_length::<S>());
    bytes
}

/// The parts of `bytes`, a snapshot with `tag` whose states are `S`, after checking them
/// (see [`check_snapshot`]).
pub(super) fn decode<S: SnapshotState>(
    bytes: &[u8],
    tag: &[u8; 8],
) -> Result<SnapshotParts<S>, SnapshotError> {
    let expected = encoded_length::<S>();
    if bytes.len() != expected {
        return Err(SnapshotError::WrongLength {
            expected,
            found: bytes.len(),
        });
    }
    let mut reader = Reader { bytes };
    if &reader.take8() != tag {
        return Err(SnapshotError::WrongTag);
    }
    let mut parameters = Parameters::default();
    for parameter in ParameterId::ALL {
        let value = reader.real();
        parameters
            .set(parameter, value)
            .map_err(|error| SnapshotError::Invalid(error.to_string()))?;
    }
    let start_time = reader.real();
    let step_count = u64::from_le_bytes(reader.take8());
    let grid_state = reader.state();
    let time = reader.real();
    let state = reader.state();
    let mut count = || u64::from_le_bytes(reader.take8());
    let mut pair = || [count(), count()];
    let airborne = AirborneSteps {
        total: pair(),
        current: pair(),
        longest: pair(),
    };
    let parts = SnapshotParts {
        parameters,
        start_time,
        step_count,
        grid_state,
        time,
        state,
        airborne,
    };
    check_snapshot(&parts).map_err(SnapshotError::Invalid)?;
    Ok(parts)
}

/// Why the parts of a snapshot are not those of a run, if they are not.
pub(super) fn check_snapshot<S: SnapshotState>(parts: &SnapshotParts<S>) -> Result<(), String> {
    parts
        .parameters
        .validate()
        .map_err(|error| error.to_string())?;
    let (start, time, n) = (parts.start_time, parts.time, parts.step_count);
    let solver_step = parts.parameters.solver_step;
    let finite = [start, time].iter().all(|value| value.is_finite());
    if !(finite && parts.grid_state.is_finite() && parts.state.is_finite()) {
        return Err("non-finite time or state".to_string());
    }
    if !resolves_step(solver_step, start, time) {
        return Err(SimulationError::UnresolvedStep { time, solver_step }.to_string());
    }
    // As `advance_to` leaves a run: on the grid point n (within the tolerance), with the
    // state the grid state, or between it and the next one, clear of both.
    let tolerance = time_tolerance(solver_step, start, time);
    let grid_time = start + count_as_real(n) * solver_step;
    let next_grid_time = start + count_as_real(n.saturating_add(1)) * solver_step;
    let on_grid = (time - grid_time).abs() <= tolerance;
    if !(on_grid || (time > grid_time + tolerance && time < next_grid_time - tolerance)) {
        return Err(format!(
            "t = {} s is neither t0 + n·dt nor between it and the next grid point \
             (t0 = {} s, n = {n}, dt = {} s: t0 + n·dt = {} s)",
            number(time),
            number(start),
            number(solver_step),
            number(grid_time)
        ));
    }
    if !parts.airborne.is_consistent(n) {
        return Err(format!(
            "the tyres' counts off the road {:?} are not those of a run of {n} steps",
            parts.airborne
        ));
    }
    if on_grid && parts.grid_state != parts.state {
        return Err(format!(
            "t = {} s is the grid point t0 + n·dt but the state there differs from the \
             grid state",
            number(time)
        ));
    }
    Ok(())
}
