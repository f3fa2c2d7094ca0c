//! FMI 3.0's `modelDescription.xml`, generated from the same [`ModelInfo`] and variable
//! table as 2.0's: the `instantiationToken` is 2.0's GUID, the variables keep their value
//! references, `time` is added as the independent variable if the table has none (see
//! [`time_reference`](super::functions::time_reference)), and the `ModelStructure` names
//! value references rather than positions.

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::description::{
    format_number, write_default_experiment, write_log_categories, write_tool_annotations,
    write_units,
};
use crate::model::{Model, ModelInfo};
use crate::variable::{Causality, Quantity, VariableType};

/// The model description as text.
pub fn generate<M: Model>() -> String {
    let mut writer = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_document(
        &mut writer,
        M::info(),
        M::guid(),
        super::functions::adds_time::<M>().then(super::functions::time_reference::<M>),
    )
    .expect("writing to a Vec cannot fail");
    let mut text = String::from_utf8(writer.into_inner()).expect("the writer emits UTF-8");
    text.push('\n');
    text
}

fn write_document<Q: Quantity>(
    writer: &mut Writer<Vec<u8>>,
    info: &ModelInfo<Q>,
    token: &str,
    added_time: Option<u32>,
) -> io::Result<()> {
    writer.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    writer
        .create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "3.0"),
            ("modelName", info.model_name),
            ("instantiationToken", token),
            ("description", info.description),
            ("version", info.version),
            ("generationTool", info.generation_tool),
            ("variableNamingConvention", "flat"),
        ])
        .write_inner_content(|writer| {
            writer
                .create_element("CoSimulation")
                .with_attributes([
                    ("modelIdentifier", info.model_identifier),
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("canGetAndSetFMUState", "true"),
                    ("canSerializeFMUState", "true"),
                    ("hasEventMode", "false"),
                    ("providesIntermediateUpdate", "false"),
                    ("canReturnEarlyAfterIntermediateUpdate", "false"),
                ])
                .write_empty()?;
            write_units(writer, info)?;
            if !info.enumerations.is_empty() {
                write_type_definitions(writer, info)?;
            }
            write_log_categories(writer)?;
            write_default_experiment(writer, info)?;
            write_variables(writer, info, added_time)?;
            write_structure(writer, info)?;
            if !info.annotations.is_empty() {
                write_annotations(writer, info)?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_type_definitions<Q: Quantity>(
    writer: &mut Writer<Vec<u8>>,
    info: &ModelInfo<Q>,
) -> io::Result<()> {
    writer
        .create_element("TypeDefinitions")
        .write_inner_content(|writer| {
            for enumeration in info.enumerations {
                writer
                    .create_element("EnumerationType")
                    .with_attributes([
                        ("name", enumeration.name),
                        ("description", enumeration.description),
                    ])
                    .write_inner_content(|writer| {
                        for (item, value, description) in enumeration.items.iter() {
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
            }
            Ok(())
        })?;
    Ok(())
}

/// The element of a variable of this type in FMI 3.0.
fn element_name(variable_type: VariableType) -> &'static str {
    match variable_type {
        VariableType::Real => "Float64",
        VariableType::Integer => "Int32",
        VariableType::Enumeration(_) => "Enumeration",
    }
}

fn write_variables<Q: Quantity>(
    writer: &mut Writer<Vec<u8>>,
    info: &ModelInfo<Q>,
    added_time: Option<u32>,
) -> io::Result<()> {
    writer
        .create_element("ModelVariables")
        .write_inner_content(|writer| {
            if let Some(time_reference) = added_time {
                let time_reference = time_reference.to_string();
                let mut time = writer.create_element("Float64").with_attributes([
                    ("name", "time"),
                    ("valueReference", time_reference.as_str()),
                    ("description", "Simulation time"),
                    ("causality", "independent"),
                    ("variability", "continuous"),
                ]);
                // In seconds where the model defines the unit.
                if info.units.iter().any(|(name, _)| *name == "s") {
                    time = time.with_attribute(("unit", "s"));
                }
                time.write_empty()?;
            }
            for (value_reference, variable) in info.variables.iter().enumerate() {
                let value_reference = value_reference.to_string();
                let mut element = writer
                    .create_element(element_name(variable.variable_type))
                    .with_attributes([
                        ("name", variable.name),
                        ("valueReference", value_reference.as_str()),
                        ("description", variable.description),
                        ("causality", variable.causality.as_str()),
                        ("variability", variable.variability.as_str()),
                    ]);
                if let Some(initial) = variable.initial() {
                    element = element.with_attribute(("initial", initial));
                }
                match variable.variable_type {
                    VariableType::Enumeration(declared) => {
                        element = element.with_attribute(("declaredType", declared));
                    }
                    VariableType::Real => {
                        if let Some(unit) = variable.unit {
                            element = element.with_attribute(("unit", unit));
                        }
                    }
                    VariableType::Integer => {}
                }
                let numbers = [
                    ("start", variable.start()),
                    ("min", variable.min()),
                    ("max", variable.max()),
                ];
                for (key, value) in numbers {
                    if let Some(value) = value {
                        let text = format_number(value, variable.variable_type);
                        element = element.with_attribute((key, text.as_str()));
                    }
                }
                element.write_empty()?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_structure<Q: Quantity>(
    writer: &mut Writer<Vec<u8>>,
    info: &ModelInfo<Q>,
) -> io::Result<()> {
    let references = |causalities: &[Causality]| -> Vec<usize> {
        info.variables
            .iter()
            .enumerate()
            .filter(|(_, variable)| causalities.contains(&variable.causality))
            .map(|(reference, _)| reference)
            .collect()
    };
    let inputs: Vec<String> = references(&[Causality::Input])
        .iter()
        .map(usize::to_string)
        .collect();
    let input_list = inputs.join(" ");
    writer
        .create_element("ModelStructure")
        .write_inner_content(|writer| {
            for reference in references(&[Causality::Output]) {
                let text = reference.to_string();
                let mut element = writer
                    .create_element("Output")
                    .with_attribute(("valueReference", text.as_str()));
                // With inputs, each output says which it depends on directly.
                if !inputs.is_empty() {
                    let direct = info.variables[reference].quantity.depends_on_inputs();
                    element = element.with_attribute((
                        "dependencies",
                        if direct { input_list.as_str() } else { "" },
                    ));
                }
                element.write_empty()?;
            }
            for reference in references(&[Causality::Output, Causality::CalculatedParameter]) {
                writer
                    .create_element("InitialUnknown")
                    .with_attribute(("valueReference", reference.to_string().as_str()))
                    .write_empty()?;
            }
            Ok(())
        })?;
    Ok(())
}

/// A tool's annotation, as FMI 3.0 frames it: `<Annotation type="tool">` around the same
/// element as 2.0's `<Tool>`.
fn write_annotations<Q: Quantity>(
    writer: &mut Writer<Vec<u8>>,
    info: &ModelInfo<Q>,
) -> io::Result<()> {
    write_tool_annotations(writer, info, ("Annotations", "Annotation", "type"))
}
