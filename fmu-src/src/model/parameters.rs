//! The model's parameters, their defaults (Table II of the paper plus our documented
//! interpretation choices) and their validation.

use std::fmt;

/// Every parameter of the model, in the order of the variable table.
///
/// The names follow the paper (`k2` is the seat stiffness, `V` the travelling speed, ...);
/// [`ParameterId::name`] gives the FMI variable name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ParameterId {
    FrameMass,
    FramePitchInertia,
    FrameStiffness,
    FrameDamping,
    FrontWheelDistance,
    RearWheelDistance,
    SeatMass,
    SeatStiffness,
    SeatDamping,
    TravelSpeed,
    SinusoidAmplitude,
    RandomAmplitude,
    TerrainWavelength,
    WheelDelay,
    SolverStep,
    Seed,
    Model,
    RoadClass,
    FrontTyreStiffness,
    RearTyreStiffness,
    FrontTyreDamping,
    RearTyreDamping,
    SeatPosition,
    Gravity,
}

/// Which equations of motion run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelKind {
    /// Eqs (4)–(11) of the paper, as published (the default).
    Paper = 1,
    /// The frame on front and rear tyres over an ISO 8608 road, the seat suspended on the frame.
    HalfCar = 2,
}

/// The ISO 8608 road classes A to H.
pub const ROAD_CLASSES: [&str; 8] = ["A", "B", "C", "D", "E", "F", "G", "H"];

impl ParameterId {
    /// All parameters, in table order.
    pub const ALL: [ParameterId; 24] = [
        ParameterId::FrameMass,
        ParameterId::FramePitchInertia,
        ParameterId::FrameStiffness,
        ParameterId::FrameDamping,
        ParameterId::FrontWheelDistance,
        ParameterId::RearWheelDistance,
        ParameterId::SeatMass,
        ParameterId::SeatStiffness,
        ParameterId::SeatDamping,
        ParameterId::TravelSpeed,
        ParameterId::SinusoidAmplitude,
        ParameterId::RandomAmplitude,
        ParameterId::TerrainWavelength,
        ParameterId::WheelDelay,
        ParameterId::SolverStep,
        ParameterId::Seed,
        ParameterId::Model,
        ParameterId::RoadClass,
        ParameterId::FrontTyreStiffness,
        ParameterId::RearTyreStiffness,
        ParameterId::FrontTyreDamping,
        ParameterId::RearTyreDamping,
        ParameterId::SeatPosition,
        ParameterId::Gravity,
    ];

    /// The FMI variable name, as the paper writes the symbol.
    pub fn name(self) -> &'static str {
        match self {
            ParameterId::FrameMass => "m1",
            ParameterId::FramePitchInertia => "I1",
            ParameterId::FrameStiffness => "k1",
            ParameterId::FrameDamping => "c1",
            ParameterId::FrontWheelDistance => "l1",
            ParameterId::RearWheelDistance => "l2",
            ParameterId::SeatMass => "m2",
            ParameterId::SeatStiffness => "k2",
            ParameterId::SeatDamping => "c2",
            ParameterId::TravelSpeed => "V",
            ParameterId::SinusoidAmplitude => "As",
            ParameterId::RandomAmplitude => "Ar",
            ParameterId::TerrainWavelength => "lambda",
            ParameterId::WheelDelay => "tau",
            ParameterId::SolverStep => "dt",
            ParameterId::Seed => "seed",
            ParameterId::Model => "model",
            ParameterId::RoadClass => "road_class",
            ParameterId::FrontTyreStiffness => "kt1",
            ParameterId::RearTyreStiffness => "kt2",
            ParameterId::FrontTyreDamping => "ct1",
            ParameterId::RearTyreDamping => "ct2",
            ParameterId::SeatPosition => "ls",
            ParameterId::Gravity => "g",
        }
    }

    /// Whether the parameter may change between communication steps (FMI variability
    /// "tunable"): the speed, the excitation amplitudes and the seat's stiffness and damping
    /// (a speed change, a semi-active seat damper). The masses, the geometry, the frame
    /// suspension, the terrain's wavelength and delay, the solver step and the seed shape the
    /// whole run and are fixed after initialisation.
    pub fn is_tunable(self) -> bool {
        matches!(
            self,
            ParameterId::SeatStiffness
                | ParameterId::SeatDamping
                | ParameterId::TravelSpeed
                | ParameterId::SinusoidAmplitude
                | ParameterId::RandomAmplitude
        )
    }

    /// Which values are acceptable.
    pub fn domain(self) -> Domain {
        match self {
            ParameterId::FrameMass
            | ParameterId::FramePitchInertia
            | ParameterId::SeatMass
            | ParameterId::TerrainWavelength
            | ParameterId::SolverStep => Domain::Positive,
            ParameterId::Seed => Domain::Integer {
                min: i32::MIN,
                max: i32::MAX,
            },
            ParameterId::Model => Domain::Integer { min: 1, max: 2 },
            ParameterId::RoadClass => Domain::Integer { min: 1, max: 8 },
            ParameterId::SeatPosition => Domain::Any,
            _ => Domain::NonNegative,
        }
    }
}

impl fmt::Display for ParameterId {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(self.name())
    }
}

/// The set of values a parameter accepts (always finite).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Domain {
    /// Strictly greater than zero.
    Positive,
    /// Zero or greater.
    NonNegative,
    /// Any finite value.
    Any,
    /// A whole number from `min` to `max`.
    Integer { min: i32, max: i32 },
}

impl Domain {
    fn admits(self, value: f64) -> bool {
        value.is_finite()
            && match self {
                Domain::Positive => value > 0.0,
                Domain::NonNegative => value >= 0.0,
                Domain::Any => true,
                Domain::Integer { min, max } => {
                    value.fract() == 0.0 && value >= f64::from(min) && value <= f64::from(max)
                }
            }
    }

    fn describe(self) -> String {
        match self {
            Domain::Positive => "a finite value greater than zero".into(),
            Domain::NonNegative => "a finite value of zero or more".into(),
            Domain::Any => "a finite value".into(),
            Domain::Integer { min, max } => format!("a whole number from {min} to {max}"),
        }
    }
}

/// A parameter value that was refused, with the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct InvalidParameter {
    pub parameter: ParameterId,
    pub value: f64,
    pub reason: String,
}

impl fmt::Display for InvalidParameter {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            formatter,
            "invalid value {} for {}: {}",
            self.value, self.parameter, self.reason
        )
    }
}

impl std::error::Error for InvalidParameter {}

/// The model's parameters, in SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameters {
    /// m1: mass of the harvester body, kg.
    pub frame_mass: f64,
    /// I1: pitch moment of inertia of the harvester body, kg·m².
    pub frame_pitch_inertia: f64,
    /// k1: stiffness of the harvester frame suspension, N/m.
    pub frame_stiffness: f64,
    /// c1: damping coefficient of the harvester frame, N·s/m.
    pub frame_damping: f64,
    /// l1: distance from the body's centre to the front wheel, m.
    pub front_wheel_distance: f64,
    /// l2: distance from the body's centre to the rear wheel, m.
    pub rear_wheel_distance: f64,
    /// m2: mass of the seat including the operator, kg.
    pub seat_mass: f64,
    /// k2: stiffness of the seat suspension, N/m.
    pub seat_stiffness: f64,
    /// c2: damping coefficient of the seat suspension, N·s/m.
    pub seat_damping: f64,
    /// V: travelling speed, m/s.
    pub travel_speed: f64,
    /// As: amplitude of the periodic excitation force, N.
    pub sinusoid_amplitude: f64,
    /// Ar: amplitude of the random excitation force, N.
    pub random_amplitude: f64,
    /// λ: terrain wavelength, m (ω = 2πV/λ).
    pub terrain_wavelength: f64,
    /// τ: time delay between the front and the rear wheel, s (φ = ωτ).
    pub wheel_delay: f64,
    /// Δt: the fixed internal RK4 step, s.
    pub solver_step: f64,
    /// The seed of the random terrain force (and of the ISO 8608 road).
    pub seed: i32,
    /// Which model runs.
    pub model: ModelKind,
    /// ISO 8608 road class, 1 (A) to 8 (H), for the half-car model.
    pub road_class: u8,
    /// Front tyre vertical stiffness, N/m (half-car).
    pub front_tyre_stiffness: f64,
    /// Rear tyre vertical stiffness, N/m (half-car).
    pub rear_tyre_stiffness: f64,
    /// Front tyre damping, N·s/m (half-car).
    pub front_tyre_damping: f64,
    /// Rear tyre damping, N·s/m (half-car).
    pub rear_tyre_damping: f64,
    /// Position of the seat's mounting forward of the frame's centre of mass, m (half-car).
    pub seat_position: f64,
    /// Gravitational acceleration for the static equilibrium, m/s² (half-car).
    pub gravity: f64,
}

impl Default for Parameters {
    /// Table II of the paper, with the interpretation choices documented in the README:
    /// I1 = 500 kg·m², l1 = l2 = 0.75 m, λ = 1 m, τ = 0.1 s, seed 1.
    fn default() -> Self {
        Parameters {
            frame_mass: 625.0,
            frame_pitch_inertia: 500.0,
            frame_stiffness: 20_000.0,
            frame_damping: 800.0,
            front_wheel_distance: 0.75,
            rear_wheel_distance: 0.75,
            seat_mass: 80.0,
            seat_stiffness: 10_000.0,
            seat_damping: 400.0,
            travel_speed: 5.0 / 3.6,
            sinusoid_amplitude: 2036.0,
            random_amplitude: 7.2,
            terrain_wavelength: 1.0,
            wheel_delay: 0.1,
            solver_step: 0.002,
            seed: 1,
            model: ModelKind::Paper,
            road_class: 3,
            front_tyre_stiffness: 150_000.0,
            rear_tyre_stiffness: 150_000.0,
            front_tyre_damping: 1_500.0,
            rear_tyre_damping: 1_500.0,
            seat_position: 0.5,
            gravity: 9.806_65,
        }
    }
}

impl Parameters {
    /// The value of one parameter (the seed as a real number).
    pub fn get(&self, parameter: ParameterId) -> f64 {
        match parameter {
            ParameterId::FrameMass => self.frame_mass,
            ParameterId::FramePitchInertia => self.frame_pitch_inertia,
            ParameterId::FrameStiffness => self.frame_stiffness,
            ParameterId::FrameDamping => self.frame_damping,
            ParameterId::FrontWheelDistance => self.front_wheel_distance,
            ParameterId::RearWheelDistance => self.rear_wheel_distance,
            ParameterId::SeatMass => self.seat_mass,
            ParameterId::SeatStiffness => self.seat_stiffness,
            ParameterId::SeatDamping => self.seat_damping,
            ParameterId::TravelSpeed => self.travel_speed,
            ParameterId::SinusoidAmplitude => self.sinusoid_amplitude,
            ParameterId::RandomAmplitude => self.random_amplitude,
            ParameterId::TerrainWavelength => self.terrain_wavelength,
            ParameterId::WheelDelay => self.wheel_delay,
            ParameterId::SolverStep => self.solver_step,
            ParameterId::Seed => f64::from(self.seed),
            ParameterId::Model => f64::from(self.model as u8),
            ParameterId::RoadClass => f64::from(self.road_class),
            ParameterId::FrontTyreStiffness => self.front_tyre_stiffness,
            ParameterId::RearTyreStiffness => self.rear_tyre_stiffness,
            ParameterId::FrontTyreDamping => self.front_tyre_damping,
            ParameterId::RearTyreDamping => self.rear_tyre_damping,
            ParameterId::SeatPosition => self.seat_position,
            ParameterId::Gravity => self.gravity,
        }
    }

    /// Sets one parameter after checking its value; on error nothing changes.
    ///
    /// The seed, the model and the road class must be whole numbers in their ranges.
    pub fn set(&mut self, parameter: ParameterId, value: f64) -> Result<(), InvalidParameter> {
        let domain = parameter.domain();
        if !domain.admits(value) {
            return Err(InvalidParameter {
                parameter,
                value,
                reason: format!("it must be {}", domain.describe()),
            });
        }
        let slot = match parameter {
            ParameterId::Seed => {
                self.seed = value as i32;
                return Ok(());
            }
            ParameterId::Model => {
                self.model = if value == 1.0 {
                    ModelKind::Paper
                } else {
                    ModelKind::HalfCar
                };
                return Ok(());
            }
            ParameterId::RoadClass => {
                self.road_class = value as u8;
                return Ok(());
            }
            ParameterId::FrontTyreStiffness => &mut self.front_tyre_stiffness,
            ParameterId::RearTyreStiffness => &mut self.rear_tyre_stiffness,
            ParameterId::FrontTyreDamping => &mut self.front_tyre_damping,
            ParameterId::RearTyreDamping => &mut self.rear_tyre_damping,
            ParameterId::SeatPosition => &mut self.seat_position,
            ParameterId::Gravity => &mut self.gravity,
            ParameterId::FrameMass => &mut self.frame_mass,
            ParameterId::FramePitchInertia => &mut self.frame_pitch_inertia,
            ParameterId::FrameStiffness => &mut self.frame_stiffness,
            ParameterId::FrameDamping => &mut self.frame_damping,
            ParameterId::FrontWheelDistance => &mut self.front_wheel_distance,
            ParameterId::RearWheelDistance => &mut self.rear_wheel_distance,
            ParameterId::SeatMass => &mut self.seat_mass,
            ParameterId::SeatStiffness => &mut self.seat_stiffness,
            ParameterId::SeatDamping => &mut self.seat_damping,
            ParameterId::TravelSpeed => &mut self.travel_speed,
            ParameterId::SinusoidAmplitude => &mut self.sinusoid_amplitude,
            ParameterId::RandomAmplitude => &mut self.random_amplitude,
            ParameterId::TerrainWavelength => &mut self.terrain_wavelength,
            ParameterId::WheelDelay => &mut self.wheel_delay,
            ParameterId::SolverStep => &mut self.solver_step,
        };
        *slot = value;
        Ok(())
    }

    /// Checks every parameter; the first invalid one is reported.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        let mut copy = *self;
        for parameter in ParameterId::ALL {
            copy.set(parameter, self.get(parameter))?;
        }
        Ok(())
    }

    /// ω = 2πV/λ, rad/s.
    pub fn angular_frequency(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.travel_speed / self.terrain_wavelength
    }

    /// The distance between the wheels, l1 + l2, m.
    pub fn wheelbase(&self) -> f64 {
        self.front_wheel_distance + self.rear_wheel_distance
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_match_table_two() {
        let parameters = Parameters::default();
        parameters.validate().unwrap();
        assert_eq!(parameters.frame_mass, 625.0);
        assert_eq!(parameters.seat_mass, 80.0);
        assert_eq!(parameters.frame_stiffness, 20_000.0);
        assert_eq!(parameters.frame_damping, 800.0);
        assert_eq!(parameters.seat_stiffness, 10_000.0);
        assert_eq!(parameters.seat_damping, 400.0);
        assert_eq!(parameters.sinusoid_amplitude, 2036.0);
        assert_eq!(parameters.random_amplitude, 7.2);
        assert!((parameters.travel_speed - 1.388_888_888_888_889).abs() < 1e-15);
    }

    #[test]
    fn refused_values_leave_the_parameters_unchanged() {
        let mut parameters = Parameters::default();
        for (parameter, value) in [
            (ParameterId::SeatMass, 0.0),
            (ParameterId::SeatMass, -1.0),
            (ParameterId::SeatStiffness, -5.0),
            (ParameterId::SeatDamping, f64::NAN),
            (ParameterId::TravelSpeed, f64::INFINITY),
            (ParameterId::SolverStep, 0.0),
            (ParameterId::Seed, 1.5),
            (ParameterId::Seed, 1e12),
            (ParameterId::Model, 3.0),
            (ParameterId::Model, 1.5),
            (ParameterId::RoadClass, 0.0),
            (ParameterId::RoadClass, 9.0),
            (ParameterId::FrontTyreStiffness, -1.0),
        ] {
            let error = parameters.set(parameter, value).unwrap_err();
            assert_eq!(error.parameter, parameter);
            assert!(error.to_string().contains(parameter.name()));
        }
        assert_eq!(parameters, Parameters::default());
    }

    #[test]
    fn get_returns_what_set_stored() {
        let mut parameters = Parameters::default();
        for (index, parameter) in ParameterId::ALL.into_iter().enumerate() {
            let value = match parameter {
                ParameterId::Model => 2.0,
                ParameterId::RoadClass => 5.0,
                _ => 1.0 + index as f64,
            };
            parameters.set(parameter, value).unwrap();
            assert_eq!(parameters.get(parameter), value);
        }
    }
}
