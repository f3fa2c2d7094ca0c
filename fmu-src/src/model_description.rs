//! `modelDescription.xml`, generated from the variable table. The committed file at the top
//! of the repository is this function's output (a test checks it).

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::variables::{Causality, VariableType, ENUMERATIONS, VARIABLES};
use crate::{guid, MODEL_IDENTIFIER, MODEL_NAME};

/// The log categories the FMU declares and uses.
pub const LOG_CATEGORIES: [(&str, &str); 3] = [
    (
        "logStatusError",
        "Errors: refused calls and values, failed steps",
    ),
    ("logStatusWarning", "Warnings"),
    (
        "logCalls",
        "Every call of an fmi2 function (when debug logging is on)",
    ),
];

/// Each unit used by the variables, with its SI base-unit exponents (kg, m, s, rad).
const UNITS: &[(&str, [i32; 4])] = &[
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
];
const NEWTON: (&str, [i32; 4]) = ("N", [1, 1, -2, 0]);

/// The model description as text.
pub fn generate() -> String {
    let mut writer = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_document(&mut writer).expect("writing to a Vec cannot fail");
    let mut text = String::from_utf8(writer.into_inner()).expect("the writer emits UTF-8");
    text.push('\n');
    text
}

fn write_document(writer: &mut Writer<Vec<u8>>) -> io::Result<()> {
    writer.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let version = env!("CARGO_PKG_VERSION");
    let generation_tool = format!("seat-harvester-fmu {version}");
    writer
        .create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", MODEL_NAME),
            ("guid", guid()),
            (
                "description",
                "Seat vibration of a purple onion harvester: frame heave z1 and pitch theta1, suspended seat z2, \
                 sinusoidal plus random terrain forces, fixed-step RK4",
            ),
            ("version", version),
            ("generationTool", generation_tool.as_str()),
            ("variableNamingConvention", "flat"),
            ("numberOfEventIndicators", "0"),
        ])
        .write_inner_content(|writer| {
            writer
                .create_element("CoSimulation")
                .with_attributes([
                    ("modelIdentifier", MODEL_IDENTIFIER),
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("canGetAndSetFMUstate", "true"),
                    ("canSerializeFMUstate", "true"),
                    ("canNotUseMemoryManagementFunctions", "true"),
                ])
                .write_empty()?;
            write_units(writer)?;
            write_type_definitions(writer)?;
            writer.create_element("LogCategories").write_inner_content(|writer| {
                for (name, description) in LOG_CATEGORIES {
                    writer
                        .create_element("Category")
                        .with_attributes([("name", name), ("description", description)])
                        .write_empty()?;
                }
                Ok(())
            })?;
            writer
                .create_element("DefaultExperiment")
                .with_attributes([("startTime", "0"), ("stopTime", "10"), ("stepSize", "0.002")])
                .write_empty()?;
            // Marks the output an ISO 2631-1 rating tool should rate (the harness reads it).
            writer.create_element("VendorAnnotations").write_inner_content(|writer| {
                writer
                    .create_element("Tool")
                    .with_attribute(("name", "iso2631"))
                    .write_inner_content(|writer| {
                        // FMI 2.0's schema allows one element in a Tool: the ratings
                        // are wrapped in one.
                        writer
                            .create_element("Ratings")
                            .write_inner_content(|writer| {
                                for (variable, axis) in
                                    [("seat_acceleration", "z"), ("seat_acceleration_x", "x")]
                                {
                                    writer
                                        .create_element("Rating")
                                        .with_attributes([("variable", variable), ("axis", axis)])
                                        .write_empty()?;
                                }
                                Ok(())
                            })?;
                        Ok(())
                    })?;
                Ok(())
            })?;
            write_variables(writer)?;
            write_structure(writer)
        })?;
    Ok(())
}

fn write_units(writer: &mut Writer<Vec<u8>>) -> io::Result<()> {
    writer
        .create_element("UnitDefinitions")
        .write_inner_content(|writer| {
            let mut units: Vec<_> = UNITS.to_vec();
            units.push(NEWTON);
            for (name, exponents) in units {
                writer
                    .create_element("Unit")
                    .with_attribute(("name", name))
                    .write_inner_content(|writer| {
                        let mut base = writer.create_element("BaseUnit");
                        for (symbol, exponent) in ["kg", "m", "s", "rad"].iter().zip(exponents) {
                            if exponent != 0 {
                                base =
                                    base.with_attribute((*symbol, exponent.to_string().as_str()));
                            }
                        }
                        base.write_empty()?;
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_type_definitions(writer: &mut Writer<Vec<u8>>) -> io::Result<()> {
    writer
        .create_element("TypeDefinitions")
        .write_inner_content(|writer| {
            for &(name, description, items) in ENUMERATIONS {
                writer
                    .create_element("SimpleType")
                    .with_attributes([("name", name), ("description", description)])
                    .write_inner_content(|writer| {
                        writer
                            .create_element("Enumeration")
                            .write_inner_content(|writer| {
                                for (item, value, description) in items.iter() {
                                    let value = value.to_string();
                                    writer
                                        .create_element("Item")
                                        .with_attributes([
                                            ("name", *item),
                                            ("value", value.as_str()),
                                            ("description", *description),
                                        ])
                                        .write_empty()?;
                                }
                                Ok(())
                            })?;
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_variables(writer: &mut Writer<Vec<u8>>) -> io::Result<()> {
    writer
        .create_element("ModelVariables")
        .write_inner_content(|writer| {
            for (value_reference, variable) in VARIABLES.iter().enumerate() {
                let value_reference = value_reference.to_string();
                let mut element = writer.create_element("ScalarVariable").with_attributes([
                    ("name", variable.name),
                    ("valueReference", value_reference.as_str()),
                    ("description", variable.description),
                    ("causality", variable.causality.as_str()),
                    ("variability", variable.variability.as_str()),
                ]);
                match variable.causality {
                    Causality::Parameter => element = element.with_attribute(("initial", "exact")),
                    Causality::CalculatedParameter => {
                        element = element.with_attribute(("initial", "calculated"))
                    }
                    _ => {}
                }
                element.write_inner_content(|writer| {
                    let type_name = match variable.variable_type {
                        VariableType::Real => "Real",
                        VariableType::Integer => "Integer",
                        VariableType::Enumeration(_) => "Enumeration",
                    };
                    let mut type_element = writer.create_element(type_name);
                    if let VariableType::Enumeration(declared) = variable.variable_type {
                        type_element = type_element.with_attribute(("declaredType", declared));
                    }
                    if let Some(unit) = variable.unit {
                        type_element = type_element.with_attribute(("unit", unit));
                    }
                    if let Some(start) = variable.start() {
                        type_element = type_element.with_attribute((
                            "start",
                            format_number(start, variable.variable_type).as_str(),
                        ));
                    }
                    if let Some(min) = variable.min() {
                        type_element = type_element.with_attribute((
                            "min",
                            format_number(min, variable.variable_type).as_str(),
                        ));
                    }
                    type_element.write_empty()?;
                    Ok(())
                })?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_structure(writer: &mut Writer<Vec<u8>>) -> io::Result<()> {
    // ModelStructure indices are 1-based positions in ModelVariables.
    let indices = |causalities: &[Causality]| -> Vec<String> {
        VARIABLES
            .iter()
            .enumerate()
            .filter(|(_, variable)| causalities.contains(&variable.causality))
            .map(|(index, _)| (index + 1).to_string())
            .collect()
    };
    let outputs = indices(&[Causality::Output]);
    let initial_unknowns = indices(&[Causality::Output, Causality::CalculatedParameter]);
    writer
        .create_element("ModelStructure")
        .write_inner_content(|writer| {
            for (section, list) in [
                ("Outputs", &outputs),
                ("InitialUnknowns", &initial_unknowns),
            ] {
                writer
                    .create_element(section)
                    .write_inner_content(|writer| {
                        for index in list {
                            writer
                                .create_element("Unknown")
                                .with_attribute(("index", index.as_str()))
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

/// The shortest text that reads back as the same number.
fn format_number(value: f64, variable_type: VariableType) -> String {
    match variable_type {
        VariableType::Integer | VariableType::Enumeration(_) => format!("{}", value as i64),
        VariableType::Real => format!("{value}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_unit_of_a_variable_is_defined() {
        for variable in VARIABLES.iter() {
            if let Some(unit) = variable.unit {
                assert!(
                    UNITS.iter().chain([&NEWTON]).any(|(name, _)| *name == unit),
                    "the unit {unit} of {} has no unit definition",
                    variable.name
                );
            }
        }
    }
}
