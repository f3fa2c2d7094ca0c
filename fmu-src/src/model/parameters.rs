//! The model's parameters, their defaults (Table II of the paper plus our documented
//! interpretation choices) and their validation.
//!
//! Each parameter is one entry of the `parameter_table!` invocation below: the entry gives its
//! [`ParameterId`], its [`Parameters`] field with the default, its get/set code and the data
//! of its row in the FMU's variable table.

use std::fmt;

use crate::variables::VariableType;

/// Which equations of motion run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelKind {
    /// Eqs (4)–(11) of the paper, as published (the default).
    Paper = 1,
    /// The frame on front and rear tyres over an ISO 8608 road, the seat suspended on the frame.
    HalfCar = 2,
    /// The frame's heave, pitch and roll on four tyres over two wheel tracks of an ISO 8608
    /// road, the seat suspended on the frame.
    FullVehicle = 3,
}

impl ModelKind {
    /// Whether the model runs on an ISO 8608 road (on tyres): all but the paper's.
    pub fn runs_on_a_road(self) -> bool {
        self != ModelKind::Paper
    }
}

/// How the road's two wheel tracks relate (the full vehicle's).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ParallelTracks {
    /// The coherence of an isotropic road between tracks a track width apart (the default).
    Isotropic = 1,
    /// Both tracks the same profile (a coherence of 1: no roll from the road).
    Identical = 2,
}

/// How the full vehicle's front axle is carried.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrontAxle {
    /// Pivoting about a longitudinal pin at the frame's centre line (an oscillating axle,
    /// as tractors' front axles and harvesters' steering axles are): it passes no roll
    /// moment, so both its tyres carry the same force, and four tyres keep the ground where
    /// a rigid frame would lift one (the default).
    Pivoting = 1,
    /// Fixed to the frame: both axles resist roll.
    Rigid = 2,
}

impl ParameterValue for FrontAxle {
    fn to_real(self) -> f64 {
        f64::from(self as u8)
    }

    fn from_real(value: f64) -> Self {
        if value == 2.0 {
            FrontAxle::Rigid
        } else {
            FrontAxle::Pivoting
        }
    }
}

/// What the seat's horizontal axes report.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeatAxes {
    /// What a seat-pad accelerometer fixed to the tilting frame senses: the inertial
    /// acceleration plus the components of gravity along its tilted axes, g·θ1 and g·φ1
    /// (the default).
    Tilting = 1,
    /// The inertial acceleration alone, −hs·θ̈1 and −hs·φ̈1.
    Inertial = 2,
}

/// The ISO 8608 road classes A to H.
pub const ROAD_CLASSES: [&str; 8] = ["A", "B", "C", "D", "E", "F", "G", "H"];

/// A parameter's Rust value as the real number that [`Parameters::get`] and
/// [`Parameters::set`] exchange.
trait ParameterValue: Copy {
    fn to_real(self) -> f64;
    /// The value of `value`, which the parameter's [`Domain`] has admitted.
    fn from_real(value: f64) -> Self;
}

impl ParameterValue for f64 {
    fn to_real(self) -> f64 {
        self
    }

    fn from_real(value: f64) -> Self {
        value
    }
}

impl ParameterValue for i32 {
    fn to_real(self) -> f64 {
        f64::from(self)
    }

    fn from_real(value: f64) -> Self {
        value as i32
    }
}

impl ParameterValue for u8 {
    fn to_real(self) -> f64 {
        f64::from(self)
    }

    fn from_real(value: f64) -> Self {
        value as u8
    }
}

impl ParameterValue for ModelKind {
    fn to_real(self) -> f64 {
        f64::from(self as u8)
    }

    fn from_real(value: f64) -> Self {
        if value == 1.0 {
            ModelKind::Paper
        } else if value == 2.0 {
            ModelKind::HalfCar
        } else {
            ModelKind::FullVehicle
        }
    }
}

impl ParameterValue for ParallelTracks {
    fn to_real(self) -> f64 {
        f64::from(self as u8)
    }

    fn from_real(value: f64) -> Self {
        if value == 2.0 {
            ParallelTracks::Identical
        } else {
            ParallelTracks::Isotropic
        }
    }
}

impl ParameterValue for SeatAxes {
    fn to_real(self) -> f64 {
        f64::from(self as u8)
    }

    fn from_real(value: f64) -> Self {
        if value == 2.0 {
            SeatAxes::Inertial
        } else {
            SeatAxes::Tilting
        }
    }
}

/// Generates, from one entry per parameter, [`ParameterId`] with its table data,
/// [`Parameters`] with its [`Default`], and [`Parameters::get`] and [`Parameters::set`].
///
/// An entry reads `Variant: field: Rust type = default, "FMI name", value reference,
/// FMI type, unit (`-` for none), fixed or tunable, domain, "description";`.
macro_rules! parameter_table {
    (@unit -) => {
        None
    };
    (@unit $unit:literal) => {
        Some($unit)
    };
    (@tunable fixed) => {
        false
    };
    (@tunable tunable) => {
        true
    };
    (@doc $name:literal, -, $description:literal) => {
        concat!("`", $name, "`: ", $description, ".")
    };
    (@doc $name:literal, $unit:literal, $description:literal) => {
        concat!("`", $name, "`: ", $description, ", ", $unit, ".")
    };
    ($(
        $variant:ident: $field:ident: $rust_type:ty = $default:expr,
        $name:literal, $value_reference:literal, $fmi_type:ident $(($declared:literal))?,
        $unit:tt, $variability:ident, $domain:ident $({ $($bounds:tt)* })?,
        $description:literal;
    )*) => {
        /// Every parameter of the model, in the order of the parameter table.
        ///
        /// The names follow the paper (`k2` is the seat stiffness, `V` the travelling speed,
        /// ...); [`ParameterId::name`] gives the FMI variable name.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum ParameterId {
            $(
                #[doc = parameter_table!(@doc $name, $unit, $description)]
                $variant,
            )*
        }

        impl ParameterId {
            /// The number of parameters.
            pub const COUNT: usize = [$(ParameterId::$variant),*].len();

            /// All parameters, in table order.
            pub const ALL: [ParameterId; ParameterId::COUNT] = [$(ParameterId::$variant),*];

            /// The FMI variable name, as the paper writes the symbol.
            pub const fn name(self) -> &'static str {
                match self {
                    $(ParameterId::$variant => $name,)*
                }
            }

            /// The value reference: the parameter's index in the variable table.
            pub const fn value_reference(self) -> u32 {
                match self {
                    $(ParameterId::$variant => $value_reference,)*
                }
            }

            /// The FMI type the parameter is read and written as.
            pub const fn variable_type(self) -> VariableType {
                match self {
                    $(ParameterId::$variant => VariableType::$fmi_type $(($declared))?,)*
                }
            }

            /// The unit, as declared in the model description's unit definitions.
            pub const fn unit(self) -> Option<&'static str> {
                match self {
                    $(ParameterId::$variant => parameter_table!(@unit $unit),)*
                }
            }

            /// The description in the model description.
            pub const fn description(self) -> &'static str {
                match self {
                    $(ParameterId::$variant => $description,)*
                }
            }

            /// Whether the parameter may change between communication steps (FMI variability
            /// "tunable"): the speed, the excitation amplitudes, the seat's stiffness and
            /// damping (a speed change, a semi-active seat damper) and the limit on internal
            /// steps per `fmi2DoStep`. The masses, the geometry, the frame suspension, the
            /// terrain's wavelength and delay, the solver step and the seed shape the whole run
            /// and are fixed after initialisation.
            pub const fn is_tunable(self) -> bool {
                match self {
                    $(ParameterId::$variant => parameter_table!(@tunable $variability),)*
                }
            }

            /// Which values are acceptable.
            pub const fn domain(self) -> Domain {
                match self {
                    $(ParameterId::$variant => Domain::$domain $({ $($bounds)* })?,)*
                }
            }
        }

        /// The model's parameters, in SI units.
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct Parameters {
            $(
                #[doc = parameter_table!(@doc $name, $unit, $description)]
                pub $field: $rust_type,
            )*
        }

        impl Default for Parameters {
            /// Table II of the paper, with the interpretation choices documented in the
            /// docs/src/model/choices.md: I1 = 500 kg·m², l1 = l2 = 0.75 m, λ = 1 m, τ = 0.1 s, seed 1.
            fn default() -> Self {
                Parameters {
                    $($field: $default,)*
                }
            }
        }

        impl Parameters {
            /// The value of one parameter (the seed, the model and the road class as real
            /// numbers).
            pub fn get(&self, parameter: ParameterId) -> f64 {
                match parameter {
                    $(ParameterId::$variant => ParameterValue::to_real(self.$field),)*
                }
            }

            /// Sets one parameter after checking its value; on error nothing changes.
            ///
            /// The seed, the model and the road class must be whole numbers in their ranges.
            pub fn set(
                &mut self,
                parameter: ParameterId,
                value: f64,
            ) -> Result<(), InvalidParameter> {
                let domain = parameter.domain();
                if !domain.admits(value) {
                    return Err(InvalidParameter {
                        parameter,
                        value,
                        reason: format!("it must be {}", domain.describe()),
                    });
                }
                match parameter {
                    $(ParameterId::$variant => self.$field = ParameterValue::from_real(value),)*
                }
                Ok(())
            }
        }
    };
}

// In the order of `ParameterId::ALL`, which is also that of the serialized state. A new
// parameter goes at the end and takes the next free value reference of the variable table.
parameter_table! {
    FrameMass: frame_mass: f64 = 625.0,
        "m1", 1, Real, "kg", fixed, Positive,
        "Mass of the harvester body";
    FramePitchInertia: frame_pitch_inertia: f64 = 500.0,
        "I1", 2, Real, "kg.m2", fixed, Positive,
        "Pitch moment of inertia of the harvester body";
    FrameStiffness: frame_stiffness: f64 = 20_000.0,
        "k1", 3, Real, "N/m", fixed, NonNegative,
        "Stiffness of the harvester frame suspension (paper model; not used by half_car)";
    FrameDamping: frame_damping: f64 = 800.0,
        "c1", 4, Real, "N.s/m", fixed, NonNegative,
        "Damping coefficient of the harvester frame (paper model; not used by half_car)";
    FrontWheelDistance: front_wheel_distance: f64 = 0.75,
        "l1", 5, Real, "m", fixed, NonNegative,
        "Distance from the body centre to the front wheel";
    RearWheelDistance: rear_wheel_distance: f64 = 0.75,
        "l2", 6, Real, "m", fixed, NonNegative,
        "Distance from the body centre to the rear wheel";
    SeatMass: seat_mass: f64 = 80.0,
        "m2", 7, Real, "kg", fixed, Positive,
        "Mass of the operator seat including the operator";
    SeatStiffness: seat_stiffness: f64 = 10_000.0,
        "k2", 8, Real, "N/m", tunable, NonNegative,
        "Stiffness of the seat suspension";
    SeatDamping: seat_damping: f64 = 400.0,
        "c2", 9, Real, "N.s/m", tunable, NonNegative,
        "Damping coefficient of the seat suspension";
    TravelSpeed: travel_speed: f64 = 5.0 / 3.6,
        "V", 10, Real, "m/s", tunable, NonNegative,
        "Harvester travelling speed";
    SinusoidAmplitude: sinusoid_amplitude: f64 = 2036.0,
        "As", 11, Real, "N", tunable, NonNegative,
        "Amplitude of the periodic excitation force (paper model; not used by half_car)";
    RandomAmplitude: random_amplitude: f64 = 7.2,
        "Ar", 12, Real, "N", tunable, NonNegative,
        "Amplitude of the random excitation force (paper model; not used by half_car)";
    TerrainWavelength: terrain_wavelength: f64 = 1.0,
        "lambda", 13, Real, "m", fixed, Positive,
        "Terrain wavelength: omega = 2 pi V / lambda (paper model; not used by half_car)";
    WheelDelay: wheel_delay: f64 = 0.1,
        "tau", 14, Real, "s", fixed, NonNegative,
        "Delay between front and rear wheel: phase = omega tau (paper model; half_car uses (l1 + l2) / V)";
    SolverStep: solver_step: f64 = 0.002,
        "dt", 15, Real, "s", fixed, Positive,
        "Fixed internal RK4 step";
    Seed: seed: i32 = 1,
        "seed", 16, Integer, -, fixed, Integer { min: i32::MIN, max: i32::MAX },
        "Seed of the random terrain force (ChaCha20)";
    Model: model: ModelKind = ModelKind::Paper,
        "model", 28, Enumeration("Model"), -, fixed, Integer { min: 1, max: 3 },
        "Equations of motion: paper (published, default), half_car or full_vehicle";
    RoadClass: road_class: u8 = 3,
        "road_class", 29, Enumeration("RoadClass"), -, fixed, Integer { min: 1, max: 8 },
        "ISO 8608 road class of the half_car's road";
    FrontTyreStiffness: front_tyre_stiffness: f64 = 150_000.0,
        "kt1", 30, Real, "N/m", fixed, NonNegative,
        "Front tyre vertical stiffness (half_car)";
    RearTyreStiffness: rear_tyre_stiffness: f64 = 150_000.0,
        "kt2", 31, Real, "N/m", fixed, NonNegative,
        "Rear tyre vertical stiffness (half_car)";
    FrontTyreDamping: front_tyre_damping: f64 = 1_500.0,
        "ct1", 32, Real, "N.s/m", fixed, NonNegative,
        "Front tyre damping (half_car)";
    RearTyreDamping: rear_tyre_damping: f64 = 1_500.0,
        "ct2", 33, Real, "N.s/m", fixed, NonNegative,
        "Rear tyre damping (half_car)";
    SeatPosition: seat_position: f64 = 0.5,
        "ls", 34, Real, "m", fixed, Any,
        "Seat mounting position ahead of the frame centre of mass (half_car)";
    Gravity: gravity: f64 = 9.806_65,
        "g", 35, Real, "m/s2", fixed, NonNegative,
        "Gravitational acceleration for the static equilibrium (half_car)";
    MaxStepsPerCall: max_steps_per_call: i32 = 10_000_000,
        "max_steps_per_call", 42, Integer, -, tunable, Integer { min: 1, max: i32::MAX },
        "Most internal steps one fmi2DoStep may take: a longer step is refused with fmi2Error";
    TyreContactLength: tyre_contact_length: f64 = 0.25,
        "Lc", 49, Real, "m", fixed, NonNegative,
        "Tyre contact length: the road is averaged over it (enveloping; 0: none) (half_car)";
    SeatHeight: seat_height: f64 = 1.0,
        "hs", 50, Real, "m", fixed, Any,
        "Height of the seat above the frame's pitch axis, for the fore-aft axis (half_car)";
    SeatDamperMinimum: seat_damper_minimum: f64 = 100.0,
        "c2_min", 52, Real, "N.s/m", tunable, NonNegative,
        "Lowest damping coefficient the seat damper can be set to, the lower bound of c2_command (default: the lowest c2 of the paper's study)";
    SeatDamperMaximum: seat_damper_maximum: f64 = 20_000.0,
        "c2_max", 53, Real, "N.s/m", tunable, NonNegative,
        "Highest damping coefficient the seat damper can be set to, the upper bound of c2_command (default: Table III's upper bound of c2)";
    FrontTrackWidth: front_track_width: f64 = 1.5,
        "bf", 57, Real, "m", fixed, Positive,
        "Front track width, between the front tyres' centres (full_vehicle; assumed, see docs/src/model/choices.md)";
    RearTrackWidth: rear_track_width: f64 = 1.5,
        "br", 58, Real, "m", fixed, Positive,
        "Rear track width, between the rear tyres' centres (full_vehicle; assumed, see docs/src/model/choices.md)";
    FrameRollInertia: frame_roll_inertia: f64 = 170.0,
        "I1_roll", 59, Real, "kg.m2", fixed, Positive,
        "Roll moment of inertia of the harvester body (full_vehicle; assumed, see docs/src/model/choices.md)";
    SeatLateralPosition: seat_lateral_position: f64 = 0.0,
        "ys", 60, Real, "m", fixed, Any,
        "Seat mounting position left of the frame's centre line (full_vehicle)";
    Tracks: tracks: ParallelTracks = ParallelTracks::Isotropic,
        "tracks", 61, Enumeration("Tracks"), -, fixed, Integer { min: 1, max: 2 },
        "How the left and right wheel tracks relate: isotropic (default) or identical (full_vehicle)";
    SeatFreeStroke: seat_free_stroke: f64 = 0.05,
        "s_free", 62, Real, "m", fixed, Positive,
        "Seat travel either side of its static position before the end-stops (half_car, full_vehicle)";
    EndStopStiffness: end_stop_stiffness: f64 = 200_000.0,
        "k_stop", 63, Real, "N/m", fixed, NonNegative,
        "Initial stiffness of the seat's end-stops, progressive beyond (0: no end-stops) (half_car, full_vehicle)";
    EndStopDamping: end_stop_damping: f64 = 1_000.0,
        "c_stop", 64, Real, "N.s/m", fixed, NonNegative,
        "Damping of the seat's end-stops while compressed (half_car, full_vehicle)";
    SeatAxes: seat_axes: SeatAxes = SeatAxes::Tilting,
        "seat_axes", 65, Enumeration("SeatAxes"), -, fixed, Integer { min: 1, max: 2 },
        "What the seat's x and y report: tilting (a seat-pad accelerometer on the tilting frame, gravity included; default) or inertial";
    FrontAxleMounting: front_axle: FrontAxle = FrontAxle::Pivoting,
        "front_axle", 81, Enumeration("FrontAxle"), -, fixed, Integer { min: 1, max: 2 },
        "How the front axle is carried: pivoting about a longitudinal pin (an oscillating axle; default) or rigid (full_vehicle)";
    FloorHeight: floor_height: f64 = 0.5,
        "hf", 82, Real, "m", fixed, Any,
        "Height of the floor at the seat mounting above the frame's pitch axis, for the floor's fore-aft and lateral axes (half_car, full_vehicle; assumed, see docs/src/model/choices.md)";
    DiggingUnitPosition: digging_unit_position: f64 = 1.2,
        "xd", 83, Real, "m", fixed, Any,
        "Position of the second frame measurement point (the digging unit) ahead of the frame's centre of mass (assumed, see docs/src/model/choices.md)";
    DiggingUnitLateralPosition: digging_unit_lateral_position: f64 = 0.0,
        "yd", 84, Real, "m", fixed, Any,
        "Position of the second frame measurement point left of the frame's centre line (full_vehicle)";
    DiggingUnitHeight: digging_unit_height: f64 = -0.3,
        "hd", 85, Real, "m", fixed, Any,
        "Height of the second frame measurement point above the frame's pitch axis (half_car, full_vehicle; assumed, see docs/src/model/choices.md)";
    RoadRoughness: road_roughness: f64 = 0.0,
        "Gd0", 86, Real, "m3", fixed, NonNegative,
        "Road roughness Gd(n0), the displacement PSD at n0 = 0.1 cycles/m; 0 (the default): the road class's value (half_car, full_vehicle)";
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

impl Parameters {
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

    /// The road's Gd(n0), m³: `Gd0` when it is set, the road class's value otherwise.
    pub fn road_reference_roughness(&self) -> f64 {
        if self.road_roughness > 0.0 {
            self.road_roughness
        } else {
            super::road::class_value(self.road_class)
        }
    }

    /// The factor on the road class's profile heights that gives `Gd0`'s roughness: 1
    /// exactly when `Gd0` is not set.
    pub fn road_height_scale(&self) -> f64 {
        if self.road_roughness > 0.0 {
            (self.road_roughness / super::road::class_value(self.road_class)).sqrt()
        } else {
            1.0
        }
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
            (ParameterId::Model, 4.0),
            (ParameterId::Model, 1.5),
            (ParameterId::Tracks, 3.0),
            (ParameterId::SeatAxes, 0.0),
            (ParameterId::SeatFreeStroke, 0.0),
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
                ParameterId::Tracks | ParameterId::SeatAxes | ParameterId::FrontAxleMounting => 2.0,
                _ => 1.0 + index as f64,
            };
            parameters.set(parameter, value).unwrap();
            assert_eq!(parameters.get(parameter), value);
        }
    }
}
