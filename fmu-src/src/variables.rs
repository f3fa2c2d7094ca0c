//! The one table of the FMU's variables. Value references are the indices of [`VARIABLES`];
//! the model description, the get/set code and the README's table are all derived from it.

use crate::model::{Outputs, ParameterId, Parameters, StaticDeflections};

/// The FMI causality of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Independent,
    Parameter,
    CalculatedParameter,
    Output,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Independent => "independent",
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Output => "output",
        }
    }
}

/// The FMI variability of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Continuous => "continuous",
        }
    }
}

/// The FMI type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VariableType {
    Real,
    Integer,
    /// An Enumeration of the named type of [`ENUMERATIONS`] (read and written as Integer).
    Enumeration(&'static str),
}

impl VariableType {
    /// Whether a value of this type is read and written through `call_type` (fmi2GetReal is
    /// Real; fmi2GetInteger serves Integer and Enumeration).
    pub fn is_accessed_as(self, call_type: VariableType) -> bool {
        match call_type {
            VariableType::Real => self == VariableType::Real,
            _ => matches!(self, VariableType::Integer | VariableType::Enumeration(_)),
        }
    }
}

/// One item of an enumeration type: name, value, description.
pub type EnumerationItem = (&'static str, i32, &'static str);

/// The enumeration types: name, description, items.
pub const ENUMERATIONS: [(&str, &str, &[EnumerationItem]); 2] = [
    (
        "Model",
        "Which equations of motion run",
        &[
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
        ],
    ),
    (
        "RoadClass",
        "ISO 8608 road class (half_car)",
        &[
            ("A", 1, "Gd(n0) = 16e-6 m3"),
            ("B", 2, "Gd(n0) = 64e-6 m3"),
            ("C", 3, "Gd(n0) = 256e-6 m3"),
            ("D", 4, "Gd(n0) = 1024e-6 m3"),
            ("E", 5, "Gd(n0) = 4096e-6 m3"),
            ("F", 6, "Gd(n0) = 16384e-6 m3"),
            ("G", 7, "Gd(n0) = 65536e-6 m3"),
            ("H", 8, "Gd(n0) = 262144e-6 m3"),
        ],
    ),
];

/// The outputs, one per field of [`Outputs`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutputId {
    SeatAcceleration,
    SeatDisplacement,
    SeatVelocity,
    FrameDisplacement,
    FrameVelocity,
    FrameAcceleration,
    PitchAngle,
    PitchRate,
    PitchAcceleration,
    FrontWheelForce,
    RearWheelForce,
    SeatTravel,
    FrontRoadHeight,
    RearRoadHeight,
}

impl OutputId {
    pub fn value(self, outputs: &Outputs) -> f64 {
        match self {
            OutputId::SeatAcceleration => outputs.seat_acceleration,
            OutputId::SeatDisplacement => outputs.seat_displacement,
            OutputId::SeatVelocity => outputs.seat_velocity,
            OutputId::FrameDisplacement => outputs.frame_displacement,
            OutputId::FrameVelocity => outputs.frame_velocity,
            OutputId::FrameAcceleration => outputs.frame_acceleration,
            OutputId::PitchAngle => outputs.pitch_angle,
            OutputId::PitchRate => outputs.pitch_rate,
            OutputId::PitchAcceleration => outputs.pitch_acceleration,
            OutputId::FrontWheelForce => outputs.front_wheel_force,
            OutputId::RearWheelForce => outputs.rear_wheel_force,
            OutputId::SeatTravel => outputs.seat_travel,
            OutputId::FrontRoadHeight => outputs.front_road_height,
            OutputId::RearRoadHeight => outputs.rear_road_height,
        }
    }
}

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
    Output(OutputId),
    Static(StaticId),
}

/// One row of the variable table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    pub name: &'static str,
    pub quantity: Quantity,
    pub variable_type: VariableType,
    pub causality: Causality,
    pub variability: Variability,
    /// The unit, as declared in the model description's unit definitions.
    pub unit: Option<&'static str>,
    pub description: &'static str,
}

impl Variable {
    /// The start value, for parameters (Table II and our documented choices).
    pub fn start(&self) -> Option<f64> {
        match self.quantity {
            Quantity::Parameter(parameter) => Some(Parameters::default().get(parameter)),
            Quantity::Time | Quantity::Output(_) | Quantity::Static(_) => None,
        }
    }

    /// The declared lower bound: zero for parameters that must not be negative.
    pub fn min(&self) -> Option<f64> {
        match self.quantity {
            Quantity::Parameter(parameter) => match parameter.domain() {
                crate::model::parameters::Domain::Any
                | crate::model::parameters::Domain::Integer { .. } => None,
                _ => Some(0.0),
            },
            _ => None,
        }
    }
}

const fn parameter(
    id: ParameterId,
    name: &'static str,
    unit: &'static str,
    tunable: bool,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        quantity: Quantity::Parameter(id),
        variable_type: VariableType::Real,
        causality: Causality::Parameter,
        variability: if tunable {
            Variability::Tunable
        } else {
            Variability::Fixed
        },
        unit: Some(unit),
        description,
    }
}

const fn output(
    id: OutputId,
    name: &'static str,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        quantity: Quantity::Output(id),
        variable_type: VariableType::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        unit: Some(unit),
        description,
    }
}

const fn enumeration(
    id: ParameterId,
    name: &'static str,
    type_name: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        quantity: Quantity::Parameter(id),
        variable_type: VariableType::Enumeration(type_name),
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        description,
    }
}

const fn static_deflection(
    id: StaticId,
    name: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        quantity: Quantity::Static(id),
        variable_type: VariableType::Real,
        causality: Causality::CalculatedParameter,
        variability: Variability::Fixed,
        unit: Some("m"),
        description,
    }
}

/// The variable table. Its index is the value reference.
pub static VARIABLES: [Variable; 42] = [
    Variable {
        name: "time",
        quantity: Quantity::Time,
        variable_type: VariableType::Real,
        causality: Causality::Independent,
        variability: Variability::Continuous,
        unit: Some("s"),
        description: "Simulation time",
    },
    parameter(
        ParameterId::FrameMass,
        "m1",
        "kg",
        false,
        "Mass of the harvester body",
    ),
    parameter(
        ParameterId::FramePitchInertia,
        "I1",
        "kg.m2",
        false,
        "Pitch moment of inertia of the harvester body",
    ),
    parameter(
        ParameterId::FrameStiffness,
        "k1",
        "N/m",
        false,
        "Stiffness of the harvester frame suspension",
    ),
    parameter(
        ParameterId::FrameDamping,
        "c1",
        "N.s/m",
        false,
        "Damping coefficient of the harvester frame",
    ),
    parameter(
        ParameterId::FrontWheelDistance,
        "l1",
        "m",
        false,
        "Distance from the body centre to the front wheel",
    ),
    parameter(
        ParameterId::RearWheelDistance,
        "l2",
        "m",
        false,
        "Distance from the body centre to the rear wheel",
    ),
    parameter(
        ParameterId::SeatMass,
        "m2",
        "kg",
        false,
        "Mass of the operator seat including the operator",
    ),
    parameter(
        ParameterId::SeatStiffness,
        "k2",
        "N/m",
        true,
        "Stiffness of the seat suspension",
    ),
    parameter(
        ParameterId::SeatDamping,
        "c2",
        "N.s/m",
        true,
        "Damping coefficient of the seat suspension",
    ),
    parameter(
        ParameterId::TravelSpeed,
        "V",
        "m/s",
        true,
        "Harvester travelling speed",
    ),
    parameter(
        ParameterId::SinusoidAmplitude,
        "As",
        "N",
        true,
        "Amplitude of the periodic excitation force",
    ),
    parameter(
        ParameterId::RandomAmplitude,
        "Ar",
        "N",
        true,
        "Amplitude of the random excitation force",
    ),
    parameter(
        ParameterId::TerrainWavelength,
        "lambda",
        "m",
        false,
        "Terrain wavelength: omega = 2 pi V / lambda",
    ),
    parameter(
        ParameterId::WheelDelay,
        "tau",
        "s",
        false,
        "Delay between front and rear wheel: phase = omega tau",
    ),
    parameter(
        ParameterId::SolverStep,
        "dt",
        "s",
        false,
        "Fixed internal RK4 step",
    ),
    Variable {
        name: "seed",
        quantity: Quantity::Parameter(ParameterId::Seed),
        variable_type: VariableType::Integer,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: None,
        description: "Seed of the random terrain force (ChaCha20)",
    },
    output(
        OutputId::SeatAcceleration,
        "seat_acceleration",
        "m/s2",
        "Vertical seat acceleration z2'' from the equations of motion",
    ),
    output(
        OutputId::SeatDisplacement,
        "seat_displacement",
        "m",
        "Vertical seat displacement z2",
    ),
    output(
        OutputId::SeatVelocity,
        "seat_velocity",
        "m/s",
        "Vertical seat velocity z2'",
    ),
    output(
        OutputId::FrameDisplacement,
        "frame_displacement",
        "m",
        "Vertical frame displacement z1",
    ),
    output(
        OutputId::FrameVelocity,
        "frame_velocity",
        "m/s",
        "Vertical frame velocity z1'",
    ),
    output(
        OutputId::FrameAcceleration,
        "frame_acceleration",
        "m/s2",
        "Vertical frame acceleration z1''",
    ),
    output(
        OutputId::PitchAngle,
        "pitch_angle",
        "rad",
        "Frame pitch angle theta1",
    ),
    output(
        OutputId::PitchRate,
        "pitch_rate",
        "rad/s",
        "Frame pitch rate theta1'",
    ),
    output(
        OutputId::PitchAcceleration,
        "pitch_acceleration",
        "rad/s2",
        "Frame pitch acceleration theta1''",
    ),
    output(
        OutputId::FrontWheelForce,
        "front_wheel_force",
        "N",
        "Front wheel excitation force Fr1",
    ),
    output(
        OutputId::RearWheelForce,
        "rear_wheel_force",
        "N",
        "Rear wheel excitation force Fr2",
    ),
    enumeration(
        ParameterId::Model,
        "model",
        "Model",
        "Equations of motion: paper (published, default) or half_car",
    ),
    enumeration(
        ParameterId::RoadClass,
        "road_class",
        "RoadClass",
        "ISO 8608 road class of the half_car's road",
    ),
    parameter(
        ParameterId::FrontTyreStiffness,
        "kt1",
        "N/m",
        false,
        "Front tyre vertical stiffness (half_car)",
    ),
    parameter(
        ParameterId::RearTyreStiffness,
        "kt2",
        "N/m",
        false,
        "Rear tyre vertical stiffness (half_car)",
    ),
    parameter(
        ParameterId::FrontTyreDamping,
        "ct1",
        "N.s/m",
        false,
        "Front tyre damping (half_car)",
    ),
    parameter(
        ParameterId::RearTyreDamping,
        "ct2",
        "N.s/m",
        false,
        "Rear tyre damping (half_car)",
    ),
    parameter(
        ParameterId::SeatPosition,
        "ls",
        "m",
        false,
        "Seat mounting position ahead of the frame centre of mass (half_car)",
    ),
    parameter(
        ParameterId::Gravity,
        "g",
        "m/s2",
        false,
        "Gravitational acceleration for the static equilibrium (half_car)",
    ),
    output(
        OutputId::SeatTravel,
        "seat_travel",
        "m",
        "Seat displacement relative to its mounting on the frame",
    ),
    output(
        OutputId::FrontRoadHeight,
        "front_road_height",
        "m",
        "Road height under the front wheel (half_car)",
    ),
    output(
        OutputId::RearRoadHeight,
        "rear_road_height",
        "m",
        "Road height under the rear wheel (half_car)",
    ),
    static_deflection(
        StaticId::FrontTyre,
        "front_tyre_static_deflection",
        "Static compression of the front tyre under gravity (half_car)",
    ),
    static_deflection(
        StaticId::RearTyre,
        "rear_tyre_static_deflection",
        "Static compression of the rear tyre under gravity (half_car)",
    ),
    static_deflection(
        StaticId::Seat,
        "seat_static_deflection",
        "Static compression of the seat suspension under gravity (half_car)",
    ),
];

/// The variable with this value reference.
pub fn by_value_reference(value_reference: u32) -> Option<&'static Variable> {
    VARIABLES.get(value_reference as usize)
}

/// The variable with this name.
pub fn by_name(name: &str) -> Option<(u32, &'static Variable)> {
    VARIABLES
        .iter()
        .enumerate()
        .find(|(_, variable)| variable.name == name)
        .map(|(index, variable)| (index as u32, variable))
}

/// The variable table as Markdown, for the README (a test keeps the two equal).
pub fn markdown_table() -> String {
    let mut table = String::from(
        "| value reference | name | type | causality | variability | unit | start | description |\n\
         |---|---|---|---|---|---|---|---|\n",
    );
    for (value_reference, variable) in VARIABLES.iter().enumerate() {
        let start = variable
            .start()
            .map_or(String::new(), |start| format!("{start}"));
        let type_name = match variable.variable_type {
            VariableType::Enumeration(name) => format!("Enumeration {name}"),
            other => format!("{other:?}"),
        };
        table.push_str(&format!(
            "| {value_reference} | `{}` | {type_name} | {} | {} | {} | {start} | {} |\n",
            variable.name,
            variable.causality.as_str(),
            variable.variability.as_str(),
            variable.unit.unwrap_or(""),
            variable.description
        ));
    }
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_parameters_agree_with_the_model() {
        for (index, variable) in VARIABLES.iter().enumerate() {
            assert_eq!(by_name(variable.name).unwrap().0, index as u32);
            if let Quantity::Parameter(parameter) = variable.quantity {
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
