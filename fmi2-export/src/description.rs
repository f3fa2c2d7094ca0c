//! `modelDescription.xml`, generated from a model's [`ModelInfo`] and variable table.

use std::io;

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::logger::LOG_CATEGORIES;
use crate::model::{Model, ModelInfo};
use crate::variable::{Causality, Quantity, VariableType};

/// The model description as text.
pub fn generate<M: Model>() -> String {
    let mut writer = Writer::new_with_indent(Vec::new(), b' ', 2);
    write_document(&mut writer, M::info(), M::guid()).expect("writing to a Vec cannot fail");
    let mut text = String::from_utf8(writer.into_inner()).expect("the writer emits UTF-8");
    text.push('\n');
    text
}

fn write_document<Q: Quantity>(
    writer: &mut Writer<Vec<u8>>,
    info: &ModelInfo<Q>,
    guid: &str,
) -> io::Result<()> {
    writer.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    writer
        .create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", info.model_name),
            ("guid", guid),
            ("description", info.description),
            ("version", info.version),
            ("generationTool", info.generation_tool),
            ("variableNamingConvention", "flat"),
            ("numberOfEventIndicators", "0"),
        ])
        .write_inner_content(|writer| {
            writer
                .create_element("CoSimulation")
                .with_attributes([
                    ("modelIdentifier", info.model_identifier),
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("canGetAndSetFMUstate", "true"),
                    ("canSerializeFMUstate", "true"),
                    ("canNotUseMemoryManagementFunctions", "true"),
                ])
                .write_empty()?;
            write_units(writer, info)?;
            if !info.enumerations.is_empty() {
                write_type_definitions(writer, info)?;
            }
            write_log_categories(writer)?;
            write_default_experiment(writer, info)?;
            if !info.annotations.is_empty() {
                write_annotations(writer, info)?;
            }
            write_variables(writer, info)?;
            write_structure(writer, info)
        })?;
    Ok(())
}

/// The log categories every FMU of this layer declares (`LogCategories`, the same element in
/// FMI 2.0 and 3.0).
pub(crate) fn write_log_categories(writer: &mut Writer<Vec<u8>>) -> io::Result<()> {
    writer
        .create_element("LogCategories")
        .write_inner_content(|writer| {
            for (name, description) in LOG_CATEGORIES {
                writer
                    .create_element("Category")
                    .with_attributes([("name", name), ("description", description)])
                    .write_empty()?;
            }
            Ok(())
        })?;
    Ok(())
}

/// The model's `DefaultExperiment` (the same element in FMI 2.0 and 3.0).
pub(crate) fn write_default_experiment<Q: Quantity>(
    writer: &mut Writer<Vec<u8>>,
    info: &ModelInfo<Q>,
) -> io::Result<()> {
    let experiment = info.default_experiment;
    writer
        .create_element("DefaultExperiment")
        .with_attributes([
            ("startTime", experiment.start_time.to_string().as_str()),
            ("stopTime", experiment.stop_time.to_string().as_str()),
            ("stepSize", experiment.step_size.to_string().as_str()),
        ])
        .write_empty()?;
    Ok(())
}

fn write_annotations<Q: Quantity>(
    writer: &mut Writer<Vec<u8>>,
    info: &ModelInfo<Q>,
) -> io::Result<()> {
    write_tool_annotations(writer, info, ("VendorAnnotations", "Tool", "name"))
}

/// Each tool's annotation in the frame of a version: `(outer, element, key)` is FMI 2.0's
/// `VendorAnnotations`, `Tool`, `name` or FMI 3.0's `Annotations`, `Annotation`, `type`.
pub(crate) fn write_tool_annotations<Q: Quantity>(
    writer: &mut Writer<Vec<u8>>,
    info: &ModelInfo<Q>,
    (outer, element, key): (&str, &str, &str),
) -> io::Result<()> {
    writer.create_element(outer).write_inner_content(|writer| {
        for annotation in info.annotations {
            writer
                .create_element(element)
                .with_attribute((key, annotation.tool))
                .write_inner_content(|writer| {
                    writer
                        .create_element(annotation.wrapper)
                        .write_inner_content(|writer| {
                            for attributes in annotation.entries {
                                writer
                                    .create_element(annotation.entry)
                                    .with_attributes(attributes.iter().copied())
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

pub(crate) fn write_units<Q: Quantity>(
    writer: &mut Writer<Vec<u8>>,
    info: &ModelInfo<Q>,
) -> io::Result<()> {
    writer
        .create_element("UnitDefinitions")
        .write_inner_content(|writer| {
            for &(name, exponents) in info.units {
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

fn write_type_definitions<Q: Quantity>(
    writer: &mut Writer<Vec<u8>>,
    info: &ModelInfo<Q>,
) -> io::Result<()> {
    writer
        .create_element("TypeDefinitions")
        .write_inner_content(|writer| {
            for enumeration in info.enumerations {
                let (name, description, items) =
                    (enumeration.name, enumeration.description, enumeration.items);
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

fn write_variables<Q: Quantity>(
    writer: &mut Writer<Vec<u8>>,
    info: &ModelInfo<Q>,
) -> io::Result<()> {
    writer
        .create_element("ModelVariables")
        .write_inner_content(|writer| {
            for (value_reference, variable) in info.variables.iter().enumerate() {
                let value_reference = value_reference.to_string();
                let mut element = writer.create_element("ScalarVariable").with_attributes([
                    ("name", variable.name),
                    ("valueReference", value_reference.as_str()),
                    ("description", variable.description),
                    ("causality", variable.causality.as_str()),
                    ("variability", variable.variability.as_str()),
                ]);
                if let Some(initial) = variable.initial() {
                    element = element.with_attribute(("initial", initial));
                }
                element.write_inner_content(|writer| {
                    let mut type_element =
                        writer.create_element(variable.variable_type.element_name());
                    if let VariableType::Enumeration(declared) = variable.variable_type {
                        type_element = type_element.with_attribute(("declaredType", declared));
                    }
                    if let Some(unit) = variable.unit {
                        type_element = type_element.with_attribute(("unit", unit));
                    }
                    let numbers = [
                        ("start", variable.start()),
                        ("min", variable.min()),
                        ("max", variable.max()),
                    ];
                    for (key, value) in numbers {
                        if let Some(value) = value {
                            let text = format_number(value, variable.variable_type);
                            type_element = type_element.with_attribute((key, text.as_str()));
                        }
                    }
                    type_element.write_empty()?;
                    Ok(())
                })?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_structure<Q: Quantity>(
    writer: &mut Writer<Vec<u8>>,
    info: &ModelInfo<Q>,
) -> io::Result<()> {
    // ModelStructure indices are 1-based positions in ModelVariables.
    let indices = |causalities: &[Causality]| -> Vec<usize> {
        info.variables
            .iter()
            .enumerate()
            .filter(|(_, variable)| causalities.contains(&variable.causality))
            .map(|(index, _)| index + 1)
            .collect()
    };
    let inputs: Vec<String> = indices(&[Causality::Input])
        .iter()
        .map(usize::to_string)
        .collect();
    let input_list = inputs.join(" ");
    let outputs = indices(&[Causality::Output]);
    let initial_unknowns = indices(&[Causality::Output, Causality::CalculatedParameter]);
    writer
        .create_element("ModelStructure")
        .write_inner_content(|writer| {
            writer
                .create_element("Outputs")
                .write_inner_content(|writer| {
                    for &index in &outputs {
                        let position = index.to_string();
                        let mut element = writer
                            .create_element("Unknown")
                            .with_attribute(("index", position.as_str()));
                        // With inputs, each output says which it depends on directly.
                        if !inputs.is_empty() {
                            let direct = info.variables[index - 1].quantity.depends_on_inputs();
                            element = element.with_attribute((
                                "dependencies",
                                if direct { input_list.as_str() } else { "" },
                            ));
                        }
                        element.write_empty()?;
                    }
                    Ok(())
                })?;
            writer
                .create_element("InitialUnknowns")
                .write_inner_content(|writer| {
                    for index in &initial_unknowns {
                        writer
                            .create_element("Unknown")
                            .with_attribute(("index", index.to_string().as_str()))
                            .write_empty()?;
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

/// The shortest text that reads back as the same number.
pub(crate) fn format_number(value: f64, variable_type: VariableType) -> String {
    match variable_type {
        VariableType::Integer | VariableType::Enumeration(_) => format!("{}", value as i64),
        VariableType::Real => format!("{value}"),
    }
}
