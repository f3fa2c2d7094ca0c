//! `modelDescription.xml`, generated from the variable table by the export layer. The
//! committed file at the top of the repository is this function's output (a test checks
//! it).

use fmi2_export::{DefaultExperiment, ModelInfo, ToolAnnotation, Unit};

use crate::fmu::SeatFmu;
use crate::variables::{Quantity, ENUMERATIONS, VARIABLES};
use crate::{MODEL_IDENTIFIER, MODEL_NAME};

/// Each unit used by the variables, with its SI base-unit exponents (kg, m, s, rad).
const UNITS: &[Unit] = &[
    ("s", [0, 0, 1, 0]),
    ("m", [0, 1, 0, 0]),
    ("m/s", [0, 1, -1, 0]),
    ("m/s2", [0, 1, -2, 0]),
    ("rad", [0, 0, 0, 1]),
    ("rad/s", [0, 0, -1, 1]),
    ("rad/s2", [0, 0, -2, 1]),
    ("kg", [1, 0, 0, 0]),
    ("kg.m2", [1, 2, 0, 0]),
    ("N/m", [1, 0, -2, 0]),
    ("N.s/m", [1, 0, -1, 0]),
    ("1", [0, 0, 0, 0]),
    ("N", [1, 1, -2, 0]),
    ("m3", [0, 3, 0, 0]),
];

/// The namespace of the name-based GUID: the GUID the FMU had while it was set by hand.
const GUID_NAMESPACE: u128 = 0x5e2a7c1d_93b4_4f0e_a8d6_2c71f0b9e3a5;

/// The facts of the model description.
pub static INFO: ModelInfo<Quantity> = ModelInfo {
    model_name: MODEL_NAME,
    model_identifier: MODEL_IDENTIFIER,
    description: "Seat vibration of a purple onion harvester: frame heave z1 and pitch theta1 (and roll phi1 in \
                  full_vehicle), suspended seat z2, sinusoidal terrain forces or an ISO 8608 road, fixed-step RK4",
    version: env!("CARGO_PKG_VERSION"),
    generation_tool: concat!("seat-harvester-fmu ", env!("CARGO_PKG_VERSION")),
    guid_namespace: GUID_NAMESPACE,
    variables: &VARIABLES,
    enumerations: ENUMERATIONS,
    units: UNITS,
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 10.0,
        step_size: 0.002,
    },
    // Marks the outputs an ISO 2631-1 rating tool should rate (the harness reads it).
    annotations: &[ToolAnnotation {
        tool: "iso2631",
        wrapper: "Ratings",
        entry: "Rating",
        entries: &[
            &[("variable", "seat_acceleration"), ("axis", "z")],
            &[("variable", "seat_acceleration_x"), ("axis", "x")],
            &[("variable", "seat_acceleration_y"), ("axis", "y")],
        ],
    }],
};

/// The model description as text.
pub fn generate() -> String {
    fmi2_export::description::generate::<SeatFmu>()
}

/// FMI 3.0's model description as text.
pub fn generate_fmi3() -> String {
    fmi2_export::fmi3::description::generate::<SeatFmu>()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_unit_of_a_variable_is_defined() {
        for variable in VARIABLES.iter() {
            if let Some(unit) = variable.unit {
                assert!(
                    UNITS.iter().any(|(name, _)| *name == unit),
                    "the unit {unit} of {} has no unit definition",
                    variable.name
                );
            }
        }
    }
}
