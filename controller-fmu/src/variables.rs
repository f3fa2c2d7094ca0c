//! The controller's variable table. Value references are the indices of [`VARIABLES`]; the
//! model description and its GUID are derived from it. The law and the switching are
//! Integer parameters (values in their descriptions), not Enumerations, so that every
//! importer can set them: libcosim 0.11 drops Enumeration variables.

use fmi2_export::{
    Causality, Quantity as QuantityOfModel, Variability, Variable as Row, VariableType,
};

/// What a variable stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    Time,
    Parameter(Parameter),
    SeatVelocity,
    MountVelocity,
    Command,
    DemandedForce,
}

/// The parameters, with their start values and bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parameter {
    Law,
    Switching,
    SkyhookGain,
    GroundhookGain,
    HybridRatio,
    Minimum,
    Maximum,
}

impl Parameter {
    /// The start value: skyhook, continuous, gains of the order of the seat's critical
    /// damping (2·√(k2·m2) = 1789 N·s/m for Table II), an even hybrid, and the seat FMU's
    /// damper range.
    pub const fn start(self) -> f64 {
        match self {
            Parameter::Law => 1.0,
            Parameter::Switching => 2.0,
            Parameter::SkyhookGain => 2000.0,
            Parameter::GroundhookGain => 2000.0,
            Parameter::HybridRatio => 0.5,
            Parameter::Minimum => 100.0,
            Parameter::Maximum => 20_000.0,
        }
    }

    fn bounds(self) -> (Option<f64>, Option<f64>) {
        match self {
            Parameter::Law => (Some(1.0), Some(3.0)),
            Parameter::Switching => (Some(1.0), Some(2.0)),
            Parameter::HybridRatio => (Some(0.0), Some(1.0)),
            _ => (Some(0.0), None),
        }
    }
}

impl QuantityOfModel for Quantity {
    fn start(&self) -> Option<f64> {
        match self {
            Quantity::Parameter(parameter) => Some(parameter.start()),
            Quantity::SeatVelocity | Quantity::MountVelocity => Some(0.0),
            _ => None,
        }
    }
    fn min(&self) -> Option<f64> {
        match self {
            Quantity::Parameter(parameter) => parameter.bounds().0,
            _ => None,
        }
    }
    fn max(&self) -> Option<f64> {
        match self {
            Quantity::Parameter(parameter) => parameter.bounds().1,
            _ => None,
        }
    }
    /// The command and the demanded force follow the velocities at once.
    fn depends_on_inputs(&self) -> bool {
        true
    }
}

/// One row of the table.
pub type Variable = Row<Quantity>;

const fn parameter(
    parameter: Parameter,
    name: &'static str,
    variable_type: VariableType,
    unit: Option<&'static str>,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        quantity: Quantity::Parameter(parameter),
        variable_type,
        causality: Causality::Parameter,
        variability: Variability::Tunable,
        unit,
        description,
    }
}

const fn signal(
    quantity: Quantity,
    name: &'static str,
    causality: Causality,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        quantity,
        variable_type: VariableType::Real,
        causality,
        variability: Variability::Continuous,
        unit: Some(unit),
        description,
    }
}

/// The variable table. Its index is the value reference.
pub static VARIABLES: [Variable; 12] = [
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
        Parameter::Law,
        "law",
        VariableType::Integer,
        None,
        "Control law: 1 skyhook (Karnopp et al. 1974), 2 groundhook (Valasek et al. 1997), 3 hybrid (Goncalves and Ahmadian 2003)",
    ),
    parameter(
        Parameter::Switching,
        "switching",
        VariableType::Integer,
        None,
        "1 on/off (c_min or c_max), 2 continuous (the law's coefficient clipped to [c_min, c_max])",
    ),
    parameter(
        Parameter::SkyhookGain,
        "skyhook_gain",
        VariableType::Real,
        Some("N.s/m"),
        "c_sky: the skyhook damper's coefficient, force -c_sky seat_velocity (continuous skyhook and hybrid)",
    ),
    parameter(
        Parameter::GroundhookGain,
        "groundhook_gain",
        VariableType::Real,
        Some("N.s/m"),
        "c_gnd: the groundhook damper's coefficient, force -c_gnd mount_velocity on the damper's lower end (continuous groundhook and hybrid)",
    ),
    parameter(
        Parameter::HybridRatio,
        "hybrid_ratio",
        VariableType::Real,
        Some("1"),
        "alpha of the hybrid law: 1 skyhook only, 0 groundhook only",
    ),
    parameter(
        Parameter::Minimum,
        "c_min",
        VariableType::Real,
        Some("N.s/m"),
        "Lowest coefficient the damper can be set to",
    ),
    parameter(
        Parameter::Maximum,
        "c_max",
        VariableType::Real,
        Some("N.s/m"),
        "Highest coefficient the damper can be set to",
    ),
    signal(
        Quantity::SeatVelocity,
        "seat_velocity",
        Causality::Input,
        "m/s",
        "Vertical velocity of the seat (absolute)",
    ),
    signal(
        Quantity::MountVelocity,
        "mount_velocity",
        Causality::Input,
        "m/s",
        "Vertical velocity of the damper's lower end: the frame at the seat mounting",
    ),
    signal(
        Quantity::Command,
        "c2_command",
        Causality::Output,
        "N.s/m",
        "Damping coefficient commanded to the seat damper, within [c_min, c_max]",
    ),
    signal(
        Quantity::DemandedForce,
        "damper_force",
        Causality::Output,
        "N",
        "The force on the seat of the commanded damper at the current velocities, -c2_command (seat_velocity - mount_velocity)",
    ),
];
