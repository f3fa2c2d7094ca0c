//! The one table of the FMU's variables. Value references are the indices of [`VARIABLES`];
//! the model description, its GUID, the get/set code and the guide's table (docs/src/model/fmu.md) are all derived
//! from it. The parameters' rows come from the parameter table of [`crate::model::parameters`].

use crate::model::{Output, ParameterId, Parameters, StaticDeflections};

use fmi2_export::variable::by_value_reference as row_of;
pub use fmi2_export::variable::{Causality, Variability, VariableType};
use fmi2_export::{Enumeration, Quantity as QuantityOfModel};

/// The enumeration types.
pub const ENUMERATIONS: &[Enumeration] = &[
    Enumeration {
        name: "Model",
        description: "Which equations of motion run",
        items: &[
            (
                "paper",
                1,
                "The published model, eqs (4)-(11): frame on the seat, seat on the ground",
            ),
            (
                "half_car",
                2,
                "Frame on front and rear tyres over an ISO 8608 road, seat suspended on the frame",
            ),
            (
                "full_vehicle",
                3,
                "Frame heaving, pitching and rolling on four tyres over two wheel tracks of an ISO 8608 road, seat suspended on the frame",
            ),
        ],
    },
    Enumeration {
        name: "Tracks",
        description: "How the left and right wheel tracks relate (full_vehicle)",
        items: &[
            (
                "isotropic",
                1,
                "The coherence of an isotropic road between tracks bf apart (Dodds and Robson, 1973)",
            ),
            ("identical", 2, "Both tracks the same profile: coherence 1"),
        ],
    },
    Enumeration {
        name: "FrontAxle",
        description: "How the front axle is carried (full_vehicle)",
        items: &[
            (
                "pivoting",
                1,
                "Oscillating about a longitudinal pin: no roll moment, both front tyres carry the same force",
            ),
            ("rigid", 2, "Fixed to the frame"),
        ],
    },
    Enumeration {
        name: "SeatAxes",
        description: "What the seat's x and y outputs report",
        items: &[
            (
                "tilting",
                1,
                "What a seat-pad accelerometer on the tilting frame senses: gravity's components g theta1 and g phi1 included",
            ),
            ("inertial", 2, "The inertial acceleration alone"),
        ],
    },
    Enumeration {
        name: "RoadClass",
        description: "ISO 8608 road class (half_car)",
        items: &[
            ("A", 1, "Gd(n0) = 16e-6 m3"),
            ("B", 2, "Gd(n0) = 64e-6 m3"),
            ("C", 3, "Gd(n0) = 256e-6 m3"),
            ("D", 4, "Gd(n0) = 1024e-6 m3"),
            ("E", 5, "Gd(n0) = 4096e-6 m3"),
            ("F", 6, "Gd(n0) = 16384e-6 m3"),
            ("G", 7, "Gd(n0) = 65536e-6 m3"),
            ("H", 8, "Gd(n0) = 262144e-6 m3"),
        ],
    },
];

/// The calculated parameters: the half-car's static deflections.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StaticId {
    FrontTyre,
    RearTyre,
    Seat,
}

impl StaticId {
    pub fn value(self, deflections: &StaticDeflections) -> f64 {
        match self {
            StaticId::FrontTyre => deflections.front_tyre,
            StaticId::RearTyre => deflections.rear_tyre,
            StaticId::Seat => deflections.seat,
        }
    }
}

/// What a variable stands for in the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    Time,
    Parameter(ParameterId),
    /// The seat damper's coefficient command (`c2_command`).
    DamperCommand,
    Output(Output),
    Static(StaticId),
}

impl QuantityOfModel for Quantity {
    /// The start value, for parameters (Table II and our documented choices) and the input
    /// (c2's).
    fn start(&self) -> Option<f64> {
        match self {
            Quantity::Parameter(parameter) => Some(Parameters::default().get(*parameter)),
            Quantity::DamperCommand => Some(Parameters::default().seat_damping),
            Quantity::Time | Quantity::Output(_) | Quantity::Static(_) => None,
        }
    }

    /// The declared lower bound: zero for parameters that must not be negative.
    fn min(&self) -> Option<f64> {
        match self {
            Quantity::Parameter(parameter) => match parameter.domain() {
                crate::model::parameters::Domain::Any
                | crate::model::parameters::Domain::Integer { .. } => None,
                _ => Some(0.0),
            },
            Quantity::DamperCommand => Some(0.0),
            _ => None,
        }
    }

    /// The outputs that the damper command changes at once: the accelerations and the
    /// damper's force (the displacements and velocities are states).
    fn depends_on_inputs(&self) -> bool {
        matches!(
            self,
            Quantity::Output(
                Output::SeatAcceleration
                    | Output::FrameAcceleration
                    | Output::PitchAcceleration
                    | Output::SeatAccelerationX
                    | Output::SeatAccelerationY
                    | Output::RollAcceleration
                    | Output::SeatDamperForce
                    | Output::FloorAccelerationX
                    | Output::FloorAccelerationY
                    | Output::FloorAccelerationZ
                    | Output::DiggingUnitAccelerationX
                    | Output::DiggingUnitAccelerationY
                    | Output::DiggingUnitAccelerationZ
            )
        )
    }
}

/// One row of the variable table.
pub type Variable = fmi2_export::Variable<Quantity>;

/// The row of a parameter, from its entry in the parameter table.
const fn parameter(id: ParameterId) -> Variable {
    Variable {
        name: id.name(),
        quantity: Quantity::Parameter(id),
        variable_type: id.variable_type(),
        causality: Causality::Parameter,
        variability: if id.is_tunable() {
            Variability::Tunable
        } else {
            Variability::Fixed
        },
        unit: id.unit(),
        description: id.description(),
    }
}

const fn output(
    value_reference: u32,
    id: Output,
    name: &'static str,
    unit: &'static str,
    description: &'static str,
) -> (u32, Variable) {
    let variable = Variable {
        name,
        quantity: Quantity::Output(id),
        variable_type: VariableType::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        unit: Some(unit),
        description,
    };
    (value_reference, variable)
}

const fn static_deflection(
    value_reference: u32,
    id: StaticId,
    name: &'static str,
    description: &'static str,
) -> (u32, Variable) {
    let variable = Variable {
        name,
        quantity: Quantity::Static(id),
        variable_type: VariableType::Real,
        causality: Causality::CalculatedParameter,
        variability: Variability::Fixed,
        unit: Some("m"),
        description,
    };
    (value_reference, variable)
}

const TIME: Variable = Variable {
    name: "time",
    quantity: Quantity::Time,
    variable_type: VariableType::Real,
    causality: Causality::Independent,
    variability: Variability::Continuous,
    unit: Some("s"),
    description: "Simulation time",
};

/// The variables that are not parameters, each with its value reference.
const OTHER_VARIABLES: &[(u32, Variable)] = &[
    (0, TIME),
    output(
        17,
        Output::SeatAcceleration,
        "seat_acceleration",
        "m/s2",
        "Vertical seat acceleration z2'' from the equations of motion",
    ),
    output(
        18,
        Output::SeatDisplacement,
        "seat_displacement",
        "m",
        "Vertical seat displacement z2",
    ),
    output(
        19,
        Output::SeatVelocity,
        "seat_velocity",
        "m/s",
        "Vertical seat velocity z2'",
    ),
    output(
        20,
        Output::FrameDisplacement,
        "frame_displacement",
        "m",
        "Vertical frame displacement z1",
    ),
    output(
        21,
        Output::FrameVelocity,
        "frame_velocity",
        "m/s",
        "Vertical frame velocity z1'",
    ),
    output(
        22,
        Output::FrameAcceleration,
        "frame_acceleration",
        "m/s2",
        "Vertical frame acceleration z1''",
    ),
    output(
        23,
        Output::PitchAngle,
        "pitch_angle",
        "rad",
        "Frame pitch angle theta1",
    ),
    output(
        24,
        Output::PitchRate,
        "pitch_rate",
        "rad/s",
        "Frame pitch rate theta1'",
    ),
    output(
        25,
        Output::PitchAcceleration,
        "pitch_acceleration",
        "rad/s2",
        "Frame pitch acceleration theta1''",
    ),
    output(
        26,
        Output::FrontWheelForce,
        "front_wheel_force",
        "N",
        "Front wheel excitation force Fr1 (half_car: the road term kt h + ct V h', not the tyre force)",
    ),
    output(
        27,
        Output::RearWheelForce,
        "rear_wheel_force",
        "N",
        "Rear wheel excitation force Fr2 (half_car: the road term kt h + ct V h', not the tyre force)",
    ),
    output(
        36,
        Output::SeatTravel,
        "seat_travel",
        "m",
        "Seat displacement relative to its mounting on the frame",
    ),
    output(
        37,
        Output::FrontRoadHeight,
        "front_road_height",
        "m",
        "Road height under the front wheel (half_car)",
    ),
    output(
        38,
        Output::RearRoadHeight,
        "rear_road_height",
        "m",
        "Road height under the rear wheel (half_car)",
    ),
    static_deflection(
        39,
        StaticId::FrontTyre,
        "front_tyre_static_deflection",
        "Static compression of the front tyre under gravity (half_car)",
    ),
    static_deflection(
        40,
        StaticId::RearTyre,
        "rear_tyre_static_deflection",
        "Static compression of the rear tyre under gravity (half_car)",
    ),
    output(
        43,
        Output::FrontTyreForce,
        "front_tyre_force",
        "N",
        "Front tyre force on the road, static load included, never negative (half_car)",
    ),
    output(
        44,
        Output::RearTyreForce,
        "rear_tyre_force",
        "N",
        "Rear tyre force on the road, static load included, never negative (half_car)",
    ),
    output(
        45,
        Output::FrontContactLossFraction,
        "front_contact_loss_fraction",
        "1",
        "Fraction of the run so far with the front tyre off the road (half_car)",
    ),
    output(
        46,
        Output::RearContactLossFraction,
        "rear_contact_loss_fraction",
        "1",
        "Fraction of the run so far with the rear tyre off the road (half_car)",
    ),
    output(
        47,
        Output::FrontLongestAirborneTime,
        "front_longest_airborne_time",
        "s",
        "Longest interval so far with the front tyre off the road (half_car)",
    ),
    output(
        48,
        Output::RearLongestAirborneTime,
        "rear_longest_airborne_time",
        "s",
        "Longest interval so far with the rear tyre off the road (half_car)",
    ),
    output(
        51,
        Output::SeatAccelerationX,
        "seat_acceleration_x",
        "m/s2",
        "Fore-aft seat acceleration from the frame's pitch, -hs theta1'', plus g theta1 with seat_axes = tilting (half_car, full_vehicle; 0 for the paper model)",
    ),
    (
        54,
        Variable {
            name: "c2_command",
            quantity: Quantity::DamperCommand,
            variable_type: VariableType::Real,
            causality: Causality::Input,
            variability: Variability::Continuous,
            unit: Some("N.s/m"),
            description: "Damping coefficient commanded to the seat damper (a semi-active controller's output), held over each communication step and bounded to [c2_min, c2_max]; until it is first set the damper has c2",
        },
    ),
    output(
        55,
        Output::SeatMountVelocity,
        "seat_mount_velocity",
        "m/s",
        "Velocity of the seat damper's lower end: the frame at the seat mounting, z1' + ls theta1' (half_car); the ground, 0 (paper model)",
    ),
    output(
        56,
        Output::SeatDamperForce,
        "seat_damper_force",
        "N",
        "Force of the seat damper on the seat, -c (z2' - seat_mount_velocity), with the coefficient in use",
    ),
    output(
        66,
        Output::SeatAccelerationY,
        "seat_acceleration_y",
        "m/s2",
        "Lateral seat acceleration, to the left: -hs phi1'' from the frame's roll, plus g phi1 with seat_axes = tilting (full_vehicle; 0 otherwise)",
    ),
    output(
        67,
        Output::RollAngle,
        "roll_angle",
        "rad",
        "Frame roll angle phi1, the left side up positive (full_vehicle)",
    ),
    output(
        68,
        Output::RollRate,
        "roll_rate",
        "rad/s",
        "Frame roll rate phi1' (full_vehicle)",
    ),
    output(
        69,
        Output::RollAcceleration,
        "roll_acceleration",
        "rad/s2",
        "Frame roll acceleration phi1'' (full_vehicle)",
    ),
    output(
        70,
        Output::FrontLeftTyreForce,
        "front_left_tyre_force",
        "N",
        "Front left tyre force on the road, static load included, zero off the road (full_vehicle)",
    ),
    output(
        71,
        Output::FrontRightTyreForce,
        "front_right_tyre_force",
        "N",
        "Front right tyre force on the road (full_vehicle)",
    ),
    output(
        72,
        Output::RearLeftTyreForce,
        "rear_left_tyre_force",
        "N",
        "Rear left tyre force on the road (full_vehicle)",
    ),
    output(
        73,
        Output::RearRightTyreForce,
        "rear_right_tyre_force",
        "N",
        "Rear right tyre force on the road (full_vehicle)",
    ),
    output(
        74,
        Output::FrontLeftContact,
        "front_left_contact",
        "1",
        "1 while the front left tyre presses on the road, 0 while it is off it (full_vehicle)",
    ),
    output(
        75,
        Output::FrontRightContact,
        "front_right_contact",
        "1",
        "1 while the front right tyre presses on the road (full_vehicle)",
    ),
    output(
        76,
        Output::RearLeftContact,
        "rear_left_contact",
        "1",
        "1 while the rear left tyre presses on the road (full_vehicle)",
    ),
    output(
        77,
        Output::RearRightContact,
        "rear_right_contact",
        "1",
        "1 while the rear right tyre presses on the road (full_vehicle)",
    ),
    output(
        78,
        Output::FrontRightRoadHeight,
        "front_right_road_height",
        "m",
        "Road height under the front right tyre, on the right track (full_vehicle; front_road_height is the left track's)",
    ),
    output(
        79,
        Output::RearRightRoadHeight,
        "rear_right_road_height",
        "m",
        "Road height under the rear right tyre (full_vehicle)",
    ),
    output(
        80,
        Output::SeatEndStopForce,
        "seat_end_stop_force",
        "N",
        "Force of the seat's end-stops on the seat, up positive; zero inside the free stroke s_free (half_car, full_vehicle)",
    ),
    output(
        87,
        Output::FloorAccelerationX,
        "floor_acceleration_x",
        "m/s2",
        "Fore-aft acceleration of the floor at the seat mounting (ISO 10326-1's floor), -hf theta1'', plus g theta1 with seat_axes = tilting (half_car, full_vehicle; 0 for the paper model)",
    ),
    output(
        88,
        Output::FloorAccelerationY,
        "floor_acceleration_y",
        "m/s2",
        "Lateral acceleration of the floor at the seat mounting, to the left: -hf phi1'', plus g phi1 with seat_axes = tilting (full_vehicle; 0 otherwise)",
    ),
    output(
        89,
        Output::FloorAccelerationZ,
        "floor_acceleration_z",
        "m/s2",
        "Vertical acceleration of the frame at the seat mounting, z1'' + ls theta1'' + ys phi1'' (the paper model: z1'')",
    ),
    output(
        90,
        Output::DiggingUnitAccelerationX,
        "digging_unit_acceleration_x",
        "m/s2",
        "Fore-aft acceleration of the frame at the digging unit (xd, yd, hd), -hd theta1'', plus g theta1 with seat_axes = tilting (half_car, full_vehicle; 0 for the paper model)",
    ),
    output(
        91,
        Output::DiggingUnitAccelerationY,
        "digging_unit_acceleration_y",
        "m/s2",
        "Lateral acceleration of the frame at the digging unit, -hd phi1'', plus g phi1 with seat_axes = tilting (full_vehicle; 0 otherwise)",
    ),
    output(
        92,
        Output::DiggingUnitAccelerationZ,
        "digging_unit_acceleration_z",
        "m/s2",
        "Vertical acceleration of the frame at the digging unit, z1'' + xd theta1'' + yd phi1''",
    ),
    static_deflection(
        41,
        StaticId::Seat,
        "seat_static_deflection",
        "Static compression of the seat suspension under gravity (half_car)",
    ),
];

/// The number of variables.
const VARIABLE_COUNT: usize = ParameterId::COUNT + OTHER_VARIABLES.len();

/// The variable table. Its index is the value reference.
pub static VARIABLES: [Variable; VARIABLE_COUNT] = table();

/// The parameters' rows and [`OTHER_VARIABLES`], each at its value reference. Evaluated at
/// compile time: a value reference out of range or given twice does not compile.
const fn table() -> [Variable; VARIABLE_COUNT] {
    let mut slots: [Option<Variable>; VARIABLE_COUNT] = [None; VARIABLE_COUNT];
    let mut index = 0;
    while index < ParameterId::COUNT {
        let id = ParameterId::ALL[index];
        place(&mut slots, id.value_reference(), parameter(id));
        index += 1;
    }
    let mut index = 0;
    while index < OTHER_VARIABLES.len() {
        let (value_reference, variable) = OTHER_VARIABLES[index];
        place(&mut slots, value_reference, variable);
        index += 1;
    }
    let mut table = [TIME; VARIABLE_COUNT];
    let mut index = 0;
    while index < VARIABLE_COUNT {
        table[index] = match slots[index] {
            Some(variable) => variable,
            None => panic!("a value reference has no variable"),
        };
        index += 1;
    }
    table
}

const fn place(slots: &mut [Option<Variable>], value_reference: u32, variable: Variable) {
    let slot = &mut slots[value_reference as usize];
    if slot.is_some() {
        panic!("two variables have the same value reference");
    }
    *slot = Some(variable);
}

/// The variable with this value reference.
pub fn by_value_reference(value_reference: u32) -> Option<&'static Variable> {
    row_of(&VARIABLES, value_reference)
}

/// The variable with this name.
pub fn by_name(name: &str) -> Option<(u32, &'static Variable)> {
    fmi2_export::variable::by_name(&VARIABLES, name)
}

/// The variable table as Markdown, for docs/src/model/fmu.md (a test keeps the two equal).
pub fn markdown_table() -> String {
    fmi2_export::variable::markdown_table(&VARIABLES)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_parameters_agree_with_the_model() {
        for (index, variable) in VARIABLES.iter().enumerate() {
            assert_eq!(by_name(variable.name).unwrap().0, index as u32);
            if let Quantity::Parameter(parameter) = variable.quantity {
                assert_eq!(parameter.value_reference(), index as u32);
                assert_eq!(parameter.name(), variable.name);
                assert_eq!(
                    parameter.is_tunable(),
                    variable.variability == Variability::Tunable
                );
            }
        }
        let parameters = VARIABLES
            .iter()
            .filter(|variable| matches!(variable.quantity, Quantity::Parameter(_)))
            .count();
        assert_eq!(parameters, ParameterId::ALL.len());
    }
}
