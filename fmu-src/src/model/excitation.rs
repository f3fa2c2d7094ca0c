//! Terrain excitation forces, eqs (10)–(11) of the paper:
//!
//! F_r1(t) = As·sin(ωt) + Ar·(2·random(t) − 1)
//! F_r2(t) = As·sin(ωt + φ) + Ar·(2·random(t + τ) − 1)
//!
//! with ω = 2πV/λ and φ = ωτ. `random(t)` is uniform on [0, 1) and held over each internal
//! step interval: random(t) = r_k for t in [t0 + k·Δt, t0 + (k+1)·Δt). The sequence r_k is a
//! pure function of the seed and k, drawn from ChaCha20 (a portable, documented-reproducible
//! generator), so the force does not depend on how a master chooses its communication steps.

use rand_chacha::ChaCha20Rng;
use rand_core::{Rng, SeedableRng};

use std::sync::Arc;

use super::parameters::{ModelKind, Parameters};
use super::propagator::StageForceMap;
use super::road::RoadProfile;
use super::time_grid::count_as_real;

/// The ChaCha words used by one value: each value is made from one 64-bit output.
const WORDS_PER_VALUE: u128 = 2;

/// The values drawn together: 32 values are 256 bytes, the four ChaCha blocks the generator
/// computes at once.
const BLOCK_LENGTH: usize = 32;

/// The values r_k = U[0, 1) of the seeded sequence, drawn block by block.
///
/// Reading the values of one block is a look-up; the next block continues the generator,
/// any other one seeks it first, so any access pattern gives the same values.
#[derive(Debug, Clone)]
pub struct RandomSequence {
    generator: ChaCha20Rng,
    /// Index of the block in `values` (r_k for k in block·32 .. block·32 + 32), or `None`
    /// before the first read.
    block: Option<u64>,
    values: [f64; BLOCK_LENGTH],
}

impl RandomSequence {
    pub fn new(seed: i32) -> Self {
        // The seed's bit pattern, sign-extended, selects the key.
        let generator = ChaCha20Rng::seed_from_u64(i64::from(seed) as u64);
        RandomSequence {
            generator,
            block: None,
            values: [0.0; BLOCK_LENGTH],
        }
    }

    /// r_k, uniform on [0, 1) with 53 random bits.
    #[inline]
    pub fn value(&mut self, index: u64) -> f64 {
        let block = index / BLOCK_LENGTH as u64;
        if self.block != Some(block) {
            self.load(block);
        }
        self.values[(index % BLOCK_LENGTH as u64) as usize]
    }

    #[cold]
    fn load(&mut self, block: u64) {
        if self.block.and_then(|last| last.checked_add(1)) != Some(block) {
            let first_value = u128::from(block) * BLOCK_LENGTH as u128;
            self.generator.set_word_pos(first_value * WORDS_PER_VALUE);
        }
        for value in &mut self.values {
            let bits = self.generator.next_u64() >> 11;
            // `bits` < 2^53: the signed conversion is exact (and one instruction).
            *value = bits as i64 as f64 * (1.0 / (1u64 << 53) as f64);
        }
        self.block = Some(block);
    }
}

/// The grid points whose sinusoid phase is evaluated directly; the phase at the grid points
/// between is the one before rotated by ω·Δt (so the phase at t0 + n·Δt is the direct one at
/// the anchor a = n − n mod 64 rotated n − a times: a function of n alone, whatever the
/// access pattern, within about 64 rounding errors of sin(ω·t)).
pub const PHASE_ANCHOR_INTERVAL: u64 = 64;

/// (sin, cos) of the sum of two angles given by their (sin, cos).
#[inline]
fn rotate((sine, cosine): (f64, f64), (rotation_sine, rotation_cosine): (f64, f64)) -> (f64, f64) {
    (
        sine * rotation_cosine + cosine * rotation_sine,
        cosine * rotation_cosine - sine * rotation_sine,
    )
}

/// The two wheel forces at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelForces {
    /// F_r1, front wheel, N.
    pub front: f64,
    /// F_r2, rear wheel, N.
    pub rear: f64,
}

/// What the excitation does at the wheels at one instant: the forces of the linear
/// equations and, on a road, the tyre springs' part kt·h of them alone, N (zero for the
/// paper's force excitation), which tells whether a tyre is compressed.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelInput {
    pub forces: WheelForces,
    pub spring_forces: [f64; 2],
}

impl WheelInput {
    /// The input of a force excitation, which has no tyres.
    pub fn of_forces(forces: WheelForces) -> WheelInput {
        WheelInput {
            forces,
            spring_forces: [0.0, 0.0],
        }
    }
}

/// The terrain excitation of eqs (10)–(11).
#[derive(Debug, Clone)]
pub struct TerrainExcitation {
    angular_frequency: f64,
    /// sin φ and cos φ of the phase φ = ωτ.
    phase_sine: f64,
    phase_cosine: f64,
    sinusoid_amplitude: f64,
    random_amplitude: f64,
    /// τ expressed in whole internal intervals: random(t + τ) = r_{k + offset}.
    rear_interval_offset: u64,
    front_sequence: RandomSequence,
    rear_sequence: RandomSequence,
    /// The rear wheel's last values r_j (it reads the same sequence `rear_interval_offset`
    /// intervals ahead), so that the front wheel reads r_k from here rather than from its
    /// own generator: `recent[j & (len − 1)]` holds r_j for `recent_from <= j <= recent_to`.
    /// Empty when the offset is too large to keep.
    recent: Vec<f64>,
    recent_from: u64,
    recent_to: Option<u64>,
    /// The last instant whose phase was computed, and (sin ωt, cos ωt) there: RK4's last
    /// stage of one step and the first of the next (and the outputs) share an instant.
    last_phase: Option<(u64, (f64, f64))>,
    /// The last increment h and (sin ωh, cos ωh).
    last_rotation: Option<(u64, (f64, f64))>,
    /// The grid t0 + n·Δt.
    start_time: f64,
    solver_step: f64,
    /// (sin, cos) of ω·Δt and of ω·Δt/2.
    step_rotation: (f64, f64),
    half_step_rotation: (f64, f64),
    /// The last grid point whose phase was computed, and the phase there.
    last_grid_phase: Option<(u64, (f64, f64))>,
}

impl TerrainExcitation {
    pub fn new(parameters: &Parameters, start_time: f64) -> Self {
        let angular_frequency = parameters.angular_frequency();
        let (phase_sine, phase_cosine) = sine_cosine(angular_frequency * parameters.wheel_delay);
        let solver_step = parameters.solver_step;
        TerrainExcitation {
            start_time,
            solver_step,
            step_rotation: sine_cosine(angular_frequency * solver_step),
            half_step_rotation: sine_cosine(angular_frequency * (0.5 * solver_step)),
            last_grid_phase: None,
            angular_frequency,
            phase_sine,
            phase_cosine,
            sinusoid_amplitude: parameters.sinusoid_amplitude,
            random_amplitude: parameters.random_amplitude,
            rear_interval_offset: interval_offset(parameters.wheel_delay, parameters.solver_step),
            front_sequence: RandomSequence::new(parameters.seed),
            rear_sequence: RandomSequence::new(parameters.seed),
            recent: recent_buffer(interval_offset(
                parameters.wheel_delay,
                parameters.solver_step,
            )),
            recent_from: 0,
            recent_to: None,
            last_phase: None,
            last_rotation: None,
        }
    }

    /// Takes over the tunable parameters (V, As, Ar) without touching the random sequences.
    pub fn retune(&mut self, parameters: &Parameters) {
        self.angular_frequency = parameters.angular_frequency();
        (self.phase_sine, self.phase_cosine) =
            sine_cosine(self.angular_frequency * parameters.wheel_delay);
        self.sinusoid_amplitude = parameters.sinusoid_amplitude;
        self.random_amplitude = parameters.random_amplitude;
        self.last_phase = None;
        self.last_rotation = None;
        self.step_rotation = sine_cosine(self.angular_frequency * self.solver_step);
        self.half_step_rotation = sine_cosine(self.angular_frequency * (0.5 * self.solver_step));
        self.last_grid_phase = None;
    }

    /// (sin ωt, cos ωt) at the grid point t0 + n·Δt: see [`PHASE_ANCHOR_INTERVAL`].
    #[inline]
    fn grid_phase(&mut self, interval: u64) -> (f64, f64) {
        if let Some((last, phase)) = self.last_grid_phase {
            if last == interval {
                return phase;
            }
            if last.checked_add(1) == Some(interval)
                && !interval.is_multiple_of(PHASE_ANCHOR_INTERVAL)
            {
                let phase = rotate(phase, self.step_rotation);
                self.last_grid_phase = Some((interval, phase));
                return phase;
            }
        }
        let anchor = interval - interval % PHASE_ANCHOR_INTERVAL;
        let anchor_time = self.start_time + count_as_real(anchor) * self.solver_step;
        let mut phase = sine_cosine(self.angular_frequency * anchor_time);
        for _ in anchor..interval {
            phase = rotate(phase, self.step_rotation);
        }
        self.last_grid_phase = Some((interval, phase));
        phase
    }

    /// The forces at the grid point t0 + n·Δt (n = `interval`).
    pub fn grid_forces(&mut self, interval: u64) -> WheelForces {
        let phase = self.grid_phase(interval);
        let random = self.random_terms(interval);
        self.forces_at_phase(phase, random)
    }

    /// The forces at the three RK4 stage instants of the grid step from t0 + n·Δt to
    /// t0 + (n + 1)·Δt (n = `interval`), without a `sine_cosine`: the phases by rotation.
    #[inline]
    pub fn grid_stage_forces(&mut self, interval: u64) -> [WheelForces; 3] {
        let start = self.grid_phase(interval);
        let middle = rotate(start, self.half_step_rotation);
        let random = self.random_terms(interval);
        let start_forces = self.forces_at_phase(start, random);
        let middle_forces = self.forces_at_phase(middle, random);
        let end = self.grid_phase(interval.saturating_add(1));
        let end_forces = self.forces_at_phase(end, random);
        [start_forces, middle_forces, end_forces]
    }

    /// The four values w of the grid step from t0 + n·Δt (n = `interval`) whose linear map
    /// [`TerrainExcitation::stage_force_map`] gives its stage forces: sin ωt_n, cos ωt_n
    /// and the two held random terms.
    #[inline]
    pub fn grid_step_values(&mut self, interval: u64) -> [f64; 4] {
        let (sine, cosine) = self.grid_phase(interval);
        let (front_random, rear_random) = self.random_terms(interval);
        // The next step starts from the phase at the end of this one.
        self.grid_phase(interval.saturating_add(1));
        [sine, cosine, front_random, rear_random]
    }

    /// The forces at t_n, t_n + Δt/2 and t_n + Δt as a linear map of the values of
    /// [`TerrainExcitation::grid_step_values`]: at t_n + a,
    /// F_r1 = As·(sin ωt_n·cos ωa + cos ωt_n·sin ωa) + front term and
    /// F_r2 = As·(sin ωt_n·cos(ωa + φ) + cos ωt_n·sin(ωa + φ)) + rear term.
    pub fn stage_force_map(&self) -> StageForceMap {
        let amplitude = self.sinusoid_amplitude;
        let phase = (self.phase_sine, self.phase_cosine);
        let mut map = StageForceMap::zeros();
        let stage_rotations = [(0.0, 1.0), self.half_step_rotation, self.step_rotation];
        for (stage, rotation) in stage_rotations.into_iter().enumerate() {
            let (front_sine, front_cosine) = rotation;
            let (rear_sine, rear_cosine) = rotate(rotation, phase);
            let (front, rear) = (2 * stage, 2 * stage + 1);
            map[(front, 0)] = amplitude * front_cosine;
            map[(front, 1)] = amplitude * front_sine;
            map[(front, 2)] = 1.0;
            map[(rear, 0)] = amplitude * rear_cosine;
            map[(rear, 1)] = amplitude * rear_sine;
            map[(rear, 3)] = 1.0;
        }
        map
    }

    /// (sin ωt, cos ωt), remembered for the last instant asked.
    fn phase_at(&mut self, time: f64) -> (f64, f64) {
        match self.last_phase {
            Some((bits, phase)) if bits == time.to_bits() => phase,
            _ => {
                let phase = sine_cosine(self.angular_frequency * time);
                self.last_phase = Some((time.to_bits(), phase));
                phase
            }
        }
    }

    /// (sin ωh, cos ωh) for an increment h, remembered for the last increment asked (the
    /// half step of the grid).
    fn rotation(&mut self, increment: f64) -> (f64, f64) {
        match self.last_rotation {
            Some((bits, rotation)) if bits == increment.to_bits() => rotation,
            _ => {
                let rotation = sine_cosine(self.angular_frequency * increment);
                self.last_rotation = Some((increment.to_bits(), rotation));
                rotation
            }
        }
    }

    /// Ar·(2·r − 1) of both wheels in interval `interval` (the rear wheel τ later).
    #[inline(always)]
    fn random_terms(&mut self, interval: u64) -> (f64, f64) {
        let rear_index = interval.saturating_add(self.rear_interval_offset);
        let rear_random = self.rear_sequence.value(rear_index);
        let front_random = self.recent_value(rear_index, rear_random, interval);
        (
            self.random_amplitude * (2.0 * front_random - 1.0),
            self.random_amplitude * (2.0 * rear_random - 1.0),
        )
    }

    /// Records r_j = `value` (j = `index`) and returns r_k (k = `wanted`), from the values
    /// kept when it is one of them, from the front wheel's own generator otherwise.
    #[inline(always)]
    fn recent_value(&mut self, index: u64, value: f64, wanted: u64) -> f64 {
        let length = self.recent.len() as u64;
        if length == 0 {
            return self.front_sequence.value(wanted);
        }
        // The length is a power of two: the slot of j is j & mask.
        let mask = length - 1;
        match self.recent_to {
            Some(last) if last == index => {}
            Some(last) if last.checked_add(1) == Some(index) => {
                self.recent[(index & mask) as usize] = value;
                self.recent_to = Some(index);
                self.recent_from = self.recent_from.max((index + 1).saturating_sub(length));
            }
            _ => {
                self.recent[(index & mask) as usize] = value;
                self.recent_to = Some(index);
                self.recent_from = index;
            }
        }
        if wanted >= self.recent_from && wanted <= index {
            self.recent[(wanted & mask) as usize]
        } else {
            self.front_sequence.value(wanted)
        }
    }

    /// The forces for the phase (sin ωt, cos ωt) and the random terms; the rear wheel's
    /// sin(ωt + φ) by the angle-addition formula.
    fn forces_at_phase(
        &self,
        (sine, cosine): (f64, f64),
        (front_random, rear_random): (f64, f64),
    ) -> WheelForces {
        let rear_sine = sine * self.phase_cosine + cosine * self.phase_sine;
        WheelForces {
            front: self.sinusoid_amplitude * sine + front_random,
            rear: self.sinusoid_amplitude * rear_sine + rear_random,
        }
    }

    /// The forces at time `time` (s, absolute), which lies in internal interval `interval`.
    pub fn forces(&mut self, time: f64, interval: u64) -> WheelForces {
        let phase = self.phase_at(time);
        let random = self.random_terms(interval);
        self.forces_at_phase(phase, random)
    }

    /// The forces at the three RK4 stage instants of a step from `start`, the grid point
    /// t0 + n·Δt of n = `interval`, to `end` of length `step` (a partial step to an instant
    /// before the next grid point): at the start as on the grid, at the end from the
    /// sinusoid there, at the middle by rotating the start's phase by ω·step/2.
    pub fn stage_forces(
        &mut self,
        _start: f64,
        end: f64,
        step: f64,
        interval: u64,
    ) -> [WheelForces; 3] {
        let (start_sine, start_cosine) = self.grid_phase(interval);
        let (rotation_sine, rotation_cosine) = self.rotation(0.5 * step);
        let middle = (
            start_sine * rotation_cosine + start_cosine * rotation_sine,
            start_cosine * rotation_cosine - start_sine * rotation_sine,
        );
        let random = self.random_terms(interval);
        let start_forces = self.forces_at_phase((start_sine, start_cosine), random);
        let middle_forces = self.forces_at_phase(middle, random);
        let end_phase = self.phase_at(end);
        let end_forces = self.forces_at_phase(end_phase, random);
        [start_forces, middle_forces, end_forces]
    }
}

/// The half-car's excitation: each tyre's force from the road under it,
/// kt·h(x) + ct·V·h'(x), with the front wheel at x = V·(t − t0) and the rear wheel a
/// wheelbase behind.
#[derive(Debug, Clone)]
pub struct RoadExcitation {
    profile: Arc<RoadProfile>,
    speed: f64,
    start_time: f64,
    wheelbase: f64,
    stiffness: [f64; 2],
    damping: [f64; 2],
    solver_step: f64,
    /// The factor on the profile's heights that gives the run's roughness (`Gd0`); 1 for
    /// the road class's.
    height_scale: f64,
    /// The last grid point whose inputs were computed, and the inputs there (the end of one
    /// step is the start of the next).
    last_grid_input: Option<(u64, WheelInput)>,
}

impl RoadExcitation {
    pub fn new(parameters: &Parameters, start_time: f64, profile: Arc<RoadProfile>) -> Self {
        RoadExcitation {
            profile,
            speed: parameters.travel_speed,
            start_time,
            wheelbase: parameters.wheelbase(),
            stiffness: [
                parameters.front_tyre_stiffness,
                parameters.rear_tyre_stiffness,
            ],
            damping: [parameters.front_tyre_damping, parameters.rear_tyre_damping],
            solver_step: parameters.solver_step,
            height_scale: parameters.road_height_scale(),
            last_grid_input: None,
        }
    }

    /// The road's height and slope at `distance`, at the run's roughness.
    fn road_at(&self, distance: f64) -> (f64, f64) {
        let (height, slope) = self.profile.evaluate(distance);
        (self.height_scale * height, self.height_scale * slope)
    }

    fn grid_time(&self, interval: u64) -> f64 {
        self.start_time + count_as_real(interval) * self.solver_step
    }

    /// The inputs at the grid point t0 + n·Δt (n = `interval`).
    #[inline]
    pub fn grid_input(&mut self, interval: u64) -> WheelInput {
        match self.last_grid_input {
            Some((last, input)) if last == interval => input,
            _ => {
                let input = self.input(self.grid_time(interval));
                self.last_grid_input = Some((interval, input));
                input
            }
        }
    }

    /// The inputs at the three RK4 stage instants of the grid step from t0 + n·Δt.
    #[inline]
    pub fn grid_stage_inputs(&mut self, interval: u64) -> [WheelInput; 3] {
        let start = self.grid_input(interval);
        let middle = self.input(self.grid_time(interval) + 0.5 * self.solver_step);
        let end = self.grid_input(interval.saturating_add(1));
        [start, middle, end]
    }

    /// The tyres' stiffness forces kt·h on the road at t0, and their rates kt·V·h′: what the
    /// static equilibrium on the road there, and its motion, balance.
    pub fn start_forces(&self) -> (WheelForces, WheelForces) {
        let front = 0.0;
        let wheel = |wheel: usize, distance: f64| {
            let (height, slope) = self.road_at(distance);
            (
                self.stiffness[wheel] * height,
                self.stiffness[wheel] * self.speed * slope,
            )
        };
        let (front_height, front_rate) = wheel(0, front);
        let (rear_height, rear_rate) = wheel(1, front - self.wheelbase);
        (
            WheelForces {
                front: front_height,
                rear: rear_height,
            },
            WheelForces {
                front: front_rate,
                rear: rear_rate,
            },
        )
    }

    /// Road heights under the front and the rear wheel, m.
    pub fn heights(&self, time: f64) -> [f64; 2] {
        let front = self.speed * (time - self.start_time);
        [
            self.road_at(front).0,
            self.road_at(front - self.wheelbase).0,
        ]
    }

    /// The forces kt·h + ct·V·h′ at `time`, and their springs' part kt·h.
    pub fn input(&self, time: f64) -> WheelInput {
        let front = self.speed * (time - self.start_time);
        let wheel = |wheel: usize, distance: f64| {
            let (height, slope) = self.road_at(distance);
            let spring = self.stiffness[wheel] * height;
            (spring + self.damping[wheel] * self.speed * slope, spring)
        };
        let (front_force, front_spring) = wheel(0, front);
        let (rear_force, rear_spring) = wheel(1, front - self.wheelbase);
        WheelInput {
            forces: WheelForces {
                front: front_force,
                rear: rear_force,
            },
            spring_forces: [front_spring, rear_spring],
        }
    }
}

/// The excitation of the model that runs.
// The terrain variant carries two ChaCha generators; boxing it would add an indirection to
// every force evaluation of the paper's model, for nothing: one excitation per simulation.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
pub enum Excitation {
    /// Eqs (10)–(11): sinusoidal plus random forces.
    Terrain(TerrainExcitation),
    /// The half-car's ISO 8608 road.
    Road(RoadExcitation),
}

impl Excitation {
    /// The excitation for `parameters`; the half-car uses `road` when it is the profile of
    /// its seed and class, and generates it otherwise.
    pub fn new(parameters: &Parameters, start_time: f64, road: Option<Arc<RoadProfile>>) -> Self {
        match parameters.model {
            ModelKind::Paper => Excitation::Terrain(TerrainExcitation::new(parameters, start_time)),
            ModelKind::HalfCar | ModelKind::FullVehicle => {
                let (seed, class, contact) = (
                    parameters.seed,
                    parameters.road_class,
                    parameters.tyre_contact_length,
                );
                let profile = road
                    .filter(|profile| profile.matches(seed, class, contact))
                    .unwrap_or_else(|| Arc::new(RoadProfile::generate(seed, class, contact)));
                Excitation::Road(RoadExcitation::new(parameters, start_time, profile))
            }
        }
    }

    /// Takes over the tunable parameters.
    pub fn retune(&mut self, parameters: &Parameters) {
        if let Excitation::Terrain(terrain) = self {
            terrain.retune(parameters);
        }
    }

    pub fn road_profile(&self) -> Option<Arc<RoadProfile>> {
        match self {
            Excitation::Terrain(_) => None,
            Excitation::Road(road) => Some(road.profile.clone()),
        }
    }

    /// Road heights under the wheels (zero for the paper's force excitation), m.
    pub fn road_heights(&self, time: f64) -> [f64; 2] {
        match self {
            Excitation::Terrain(_) => [0.0, 0.0],
            Excitation::Road(road) => road.heights(time),
        }
    }

    /// The terrain's [`TerrainExcitation::stage_force_map`]; zero for the road, whose steps
    /// take the forces themselves.
    pub fn stage_force_map(&self) -> StageForceMap {
        match self {
            Excitation::Terrain(terrain) => terrain.stage_force_map(),
            Excitation::Road(_) => StageForceMap::zeros(),
        }
    }

    /// The inputs at the three RK4 stage instants of the grid step from t0 + n·Δt.
    #[inline]
    pub fn grid_stage_inputs(&mut self, interval: u64) -> [WheelInput; 3] {
        match self {
            Excitation::Terrain(terrain) => terrain
                .grid_stage_forces(interval)
                .map(WheelInput::of_forces),
            Excitation::Road(road) => road.grid_stage_inputs(interval),
        }
    }

    /// The inputs at the grid point t0 + n·Δt, or at `time` between grid points of
    /// interval `interval`.
    pub fn input_at(&mut self, time: f64, interval: u64, on_grid: bool) -> WheelInput {
        match (self, on_grid) {
            (Excitation::Terrain(terrain), true) => {
                WheelInput::of_forces(terrain.grid_forces(interval))
            }
            (Excitation::Terrain(terrain), false) => {
                WheelInput::of_forces(terrain.forces(time, interval))
            }
            (Excitation::Road(road), true) => road.grid_input(interval),
            (Excitation::Road(road), false) => road.input(time),
        }
    }

    /// The inputs of a partial step from the grid point `start` (interval `interval`).
    pub fn stage_inputs(
        &mut self,
        start: f64,
        end: f64,
        step: f64,
        interval: u64,
    ) -> [WheelInput; 3] {
        match self {
            Excitation::Terrain(terrain) => terrain
                .stage_forces(start, end, step, interval)
                .map(WheelInput::of_forces),
            Excitation::Road(road) => [
                road.input(start),
                road.input(start + 0.5 * step),
                road.input(end),
            ],
        }
    }
}

/// The rear wheel's values kept for the front wheel: offset + 1 of them or more (a power of
/// two), none beyond 4096 (the front wheel then draws its own).
fn recent_buffer(offset: u64) -> Vec<f64> {
    const MOST: u64 = 4096;
    if offset < MOST {
        vec![0.0; (offset as usize + 1).next_power_of_two()]
    } else {
        Vec::new()
    }
}

/// ⌊τ/Δt⌋, the number of whole intervals in the delay, robust to τ/Δt landing a rounding
/// error below a whole number (0.1/0.002 is exactly 50 in decimal, 50.000000000000007 or
/// 49.99999999999999 in binary depending on how it is computed).
pub fn interval_offset(delay: f64, step: f64) -> u64 {
    let ratio = delay / step;
    let nearest = ratio.round();
    let whole = if (ratio - nearest).abs() <= 1e-9 * nearest.max(1.0) {
        nearest
    } else {
        ratio.floor()
    };
    whole.max(0.0) as u64
}

/// `(sin x, cos x)`, the same to the last bit on every platform: the `libm` crate's
/// functions, not the platform C library's (glibc's and MinGW's differ in the last bit for
/// some arguments, and the FMU's traces must not).
fn sine_cosine(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sequential_and_random_access_give_the_same_values() {
        let mut sequential = RandomSequence::new(7);
        let values: Vec<f64> = (0..300).map(|k| sequential.value(k)).collect();
        let mut jumping = RandomSequence::new(7);
        for k in [299u64, 0, 150, 151, 3, 298, 77] {
            assert_eq!(jumping.value(k).to_bits(), values[k as usize].to_bits());
        }
        assert!(values.iter().all(|&value| (0.0..1.0).contains(&value)));
    }

    #[test]
    fn the_blocks_hold_the_generators_outputs_in_order() {
        let mut generator = ChaCha20Rng::seed_from_u64(i64::from(-5) as u64);
        let mut sequence = RandomSequence::new(-5);
        for k in 0..(3 * BLOCK_LENGTH as u64 + 5) {
            let expected = (generator.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
            assert_eq!(sequence.value(k).to_bits(), expected.to_bits(), "k = {k}");
        }
    }

    #[test]
    fn the_sequence_depends_on_the_seed() {
        let mut first = RandomSequence::new(1);
        let mut second = RandomSequence::new(2);
        let differing = (0..100)
            .filter(|&k| first.value(k) != second.value(k))
            .count();
        assert_eq!(differing, 100);
    }

    #[test]
    fn values_look_uniform() {
        let mut sequence = RandomSequence::new(3);
        let count = 100_000u64;
        let mean = (0..count).map(|k| sequence.value(k)).sum::<f64>() / count as f64;
        // The standard error of the mean of U[0,1) is 1/sqrt(12 n) = 0.00091.
        assert!((mean - 0.5).abs() < 0.004, "mean {mean}");
    }

    #[test]
    fn the_middle_stage_sinusoid_matches_a_direct_evaluation() {
        let parameters = Parameters {
            random_amplitude: 0.0,
            ..Parameters::default()
        };
        let mut excitation = TerrainExcitation::new(&parameters, 0.0);
        let mut direct = TerrainExcitation::new(&parameters, 0.0);
        for n in 0..5000u64 {
            let (start, end) = (n as f64 * 0.002, (n + 1) as f64 * 0.002);
            let [_, middle, _] = excitation.stage_forces(start, end, 0.002, n);
            let expected = direct.forces((n as f64 + 0.5) * 0.002, n);
            assert!((middle.front - expected.front).abs() < 1e-12 * parameters.sinusoid_amplitude);
            assert!((middle.rear - expected.rear).abs() < 1e-12 * parameters.sinusoid_amplitude);
        }
    }

    #[test]
    fn the_grid_phase_matches_a_direct_evaluation_whatever_the_access_order() {
        let parameters = Parameters {
            random_amplitude: 0.0,
            ..Parameters::default()
        };
        let start_time = 0.37;
        let mut sequential = TerrainExcitation::new(&parameters, start_time);
        let mut direct = TerrainExcitation::new(&parameters, start_time);
        let amplitude = parameters.sinusoid_amplitude;
        let mut largest = 0.0f64;
        let values: Vec<WheelForces> = (0..20_000u64)
            .map(|n| {
                let forces = sequential.grid_forces(n);
                let expected = direct.forces(start_time + n as f64 * parameters.solver_step, n);
                largest = largest
                    .max((forces.front - expected.front).abs())
                    .max((forces.rear - expected.rear).abs());
                forces
            })
            .collect();
        assert!(largest <= 1e-12 * amplitude, "{largest:e}");
        let mut jumping = TerrainExcitation::new(&parameters, start_time);
        for n in [19_999u64, 0, 150, 151, 3, 128, 127, 64, 7_777] {
            assert_eq!(jumping.grid_forces(n), values[n as usize]);
        }
    }

    #[test]
    fn the_front_wheel_reads_the_rear_wheels_values_bit_for_bit() {
        for wheel_delay in [0.0, 0.1, 0.0031, 10.0] {
            let parameters = Parameters {
                sinusoid_amplitude: 0.0,
                wheel_delay,
                ..Parameters::default()
            };
            let mut excitation = TerrainExcitation::new(&parameters, 0.0);
            let mut front = RandomSequence::new(parameters.seed);
            let mut rear = RandomSequence::new(parameters.seed);
            let offset = interval_offset(wheel_delay, parameters.solver_step);
            let amplitude = parameters.random_amplitude;
            let order = (0..300u64).chain([1000, 2, 3, 1001, 1002, 7, 8, 9]);
            for k in order {
                let (front_term, rear_term) = excitation.random_terms(k);
                let expected_front = amplitude * (2.0 * front.value(k) - 1.0);
                let expected_rear = amplitude * (2.0 * rear.value(k + offset) - 1.0);
                assert_eq!(front_term.to_bits(), expected_front.to_bits(), "k = {k}");
                assert_eq!(rear_term.to_bits(), expected_rear.to_bits(), "k = {k}");
            }
        }
    }

    #[test]
    fn the_wheel_delay_is_a_whole_number_of_intervals() {
        assert_eq!(interval_offset(0.1, 0.002), 50);
        assert_eq!(interval_offset(0.1, 0.001), 100);
        assert_eq!(interval_offset(0.0, 0.002), 0);
        assert_eq!(interval_offset(0.0031, 0.002), 1);
    }

    #[test]
    fn rear_force_sees_the_front_random_value_tau_later() {
        let parameters = Parameters {
            sinusoid_amplitude: 0.0,
            ..Parameters::default()
        };
        let mut excitation = TerrainExcitation::new(&parameters, 0.0);
        let rear_at_zero = excitation.forces(0.0, 0).rear;
        let front_at_tau = excitation.forces(0.1, 50).front;
        assert_eq!(rear_at_zero, front_at_tau);
    }
}
