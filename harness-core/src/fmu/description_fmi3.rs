//! The variables and capabilities of an FMI 3.0 model description, read into the same
//! [`ModelInfo`] as FMI 2.0's.
//!
//! The `fmi` crate's FMI 3.0 schema has no `Enumeration` variable, which the FMI project's
//! own Reference FMUs (and ours) declare, so the description is read here with quick-xml:
//! the root's attributes, `CoSimulation`, `DefaultExperiment`, the unit of each float type
//! and the items of each enumeration type, every variable element of `ModelVariables`, and
//! `ModelStructure/Output`. A variable the master does not import (an array, a Binary or a
//! Clock) is listed in [`ModelInfo::not_imported`] with the reason.

use std::collections::{BTreeMap, HashMap};
use std::str::FromStr;

use fmi_schema::fmi2::{Causality, Variability};
use quick_xml::events::Event;
use quick_xml::Reader;

use super::description::{
    all_attributes, rating_annotation, xml_error, Capabilities, Fmi3Type, ModelInfo, VariableInfo,
};

/// Where the reader is.
#[derive(PartialEq)]
enum Section {
    Other,
    TypeDefinitions,
    ModelVariables,
    ModelStructure,
}

/// A variable element being read (its children may make it an array or give a start).
struct Pending {
    element: String,
    attributes: HashMap<String, String>,
    dimensions: usize,
    start: Option<String>,
    /// The names (and descriptions) of its aliases: the same variable under other names.
    aliases: Vec<(String, Option<String>)>,
}

/// What the variable elements give.
#[derive(Default)]
struct Collected {
    variables: Vec<VariableInfo>,
    not_imported: Vec<String>,
    /// The value references of the variables not imported.
    ignored: Vec<u32>,
    /// The value references of the variables imported.
    seen: std::collections::HashSet<u32>,
}

/// Reads an FMI 3.0 model description.
pub fn model_info(xml: &str) -> Result<ModelInfo, String> {
    let mut reader = Reader::from_str(xml);
    let mut root: Option<HashMap<String, String>> = None;
    let mut co_simulation: Option<HashMap<String, String>> = None;
    let mut experiment: HashMap<String, String> = HashMap::new();
    let mut type_units: HashMap<String, String> = HashMap::new();
    let mut enumerations: HashMap<String, Vec<(String, i32)>> = HashMap::new();
    let mut current_enumeration: Option<String> = None;
    let mut collected = Collected::default();
    let mut outputs: Vec<(u32, Option<Vec<u32>>)> = Vec::new();
    let mut pending: Option<Pending> = None;
    let mut section = Section::Other;
    let mut depth = 0usize;
    loop {
        let event = reader
            .read_event()
            .map_err(|error| xml_error(&reader, &error))?;
        let (element, empty) = match &event {
            Event::Eof => break,
            Event::Start(element) => (element.clone(), false),
            Event::Empty(element) => (element.clone(), true),
            Event::End(end) => {
                depth = depth.saturating_sub(1);
                let name = end.name().as_ref().to_string();
                match name.as_str() {
                    "TypeDefinitions" | "ModelVariables" | "ModelStructure" if depth == 1 => {
                        section = Section::Other
                    }
                    "EnumerationType" => current_enumeration = None,
                    _ => {}
                }
                if section == Section::ModelVariables && depth == 2 {
                    if let Some(variable) = pending.take() {
                        finish(variable, &type_units, &enumerations, &mut collected)?;
                    }
                }
                continue;
            }
            _ => continue,
        };
        let name = element.name().as_ref().to_string();
        let attributes = all_attributes(&element)?;
        match (depth, name.as_str()) {
            (0, "fmiModelDescription") => root = Some(attributes),
            (0, other) => {
                return Err(format!(
                    "the root element is <{other}>, not <fmiModelDescription>"
                ))
            }
            (1, "CoSimulation") => co_simulation = Some(attributes),
            (1, "DefaultExperiment") => experiment = attributes,
            (1, "TypeDefinitions") => section = Section::TypeDefinitions,
            (1, "ModelVariables") => section = Section::ModelVariables,
            (1, "ModelStructure") => section = Section::ModelStructure,
            (2, _) if section == Section::TypeDefinitions => {
                let type_name = attributes.get("name").cloned();
                if name == "EnumerationType" {
                    if let Some(type_name) = &type_name {
                        enumerations.insert(type_name.clone(), Vec::new());
                    }
                    current_enumeration = type_name;
                } else if let (Some(type_name), Some(unit)) = (type_name, attributes.get("unit")) {
                    if name == "Float64Type" || name == "Float32Type" {
                        type_units.insert(type_name, unit.clone());
                    }
                }
            }
            (3, "Item") if section == Section::TypeDefinitions => {
                if let Some(items) = current_enumeration
                    .as_ref()
                    .and_then(|type_name| enumerations.get_mut(type_name))
                {
                    let item = attributes.get("name").cloned().unwrap_or_default();
                    let text = attributes.get("value").cloned().unwrap_or_default();
                    let value = text.trim().parse().map_err(|_| {
                        format!("enumeration item {item} has the value \"{text}\", not a 32-bit integer")
                    })?;
                    items.push((item, value));
                }
            }
            (2, _) if section == Section::ModelVariables => {
                let variable = Pending {
                    element: name,
                    attributes,
                    dimensions: 0,
                    start: None,
                    aliases: Vec::new(),
                };
                if empty {
                    finish(variable, &type_units, &enumerations, &mut collected)?;
                } else {
                    pending = Some(variable);
                }
            }
            (3, "Dimension") if section == Section::ModelVariables => {
                if let Some(variable) = pending.as_mut() {
                    variable.dimensions += 1;
                }
            }
            (3, "Alias") if section == Section::ModelVariables => {
                if let (Some(variable), Some(name)) = (pending.as_mut(), attributes.get("name")) {
                    variable
                        .aliases
                        .push((name.clone(), attributes.get("description").cloned()));
                }
            }
            (3, "Start") if section == Section::ModelVariables => {
                if let Some(variable) = pending.as_mut() {
                    variable.start = attributes.get("value").cloned();
                }
            }
            (2, "Output") if section == Section::ModelStructure => {
                let reference = number(&attributes, "valueReference", "an Output")?;
                let dependencies = match attributes.get("dependencies") {
                    None => None,
                    Some(list) => Some(
                        list.split_whitespace()
                            .map(|item| {
                                item.parse::<u32>().map_err(|_| {
                                    format!("an Output's dependencies hold \"{item}\", not a value reference")
                                })
                            })
                            .collect::<Result<Vec<u32>, String>>()?,
                    ),
                };
                outputs.push((reference, dependencies));
            }
            _ => {}
        }
        if !empty {
            depth += 1;
        }
    }
    let root = root.ok_or("no root element")?;
    let required = |key: &str| {
        root.get(key)
            .cloned()
            .ok_or_else(|| format!("the root element has no {key} attribute"))
    };
    let Collected {
        variables,
        not_imported,
        ignored,
        seen,
    } = collected;
    let mut output_dependencies = BTreeMap::new();
    for (reference, dependencies) in outputs {
        if ignored.contains(&reference) {
            continue;
        }
        if !seen.contains(&reference) {
            return Err(format!(
                "ModelStructure names output valueReference {reference}, which no variable has"
            ));
        }
        output_dependencies.insert(reference, dependencies);
    }
    let flag = |attributes: &HashMap<String, String>, key: &str| {
        attributes
            .get(key)
            .is_some_and(|value| value.trim() == "true")
    };
    let seconds = |key: &str| {
        experiment
            .get(key)
            .and_then(|value| value.trim().parse().ok())
    };
    Ok(ModelInfo {
        fmi_version: required("fmiVersion")?,
        model_name: required("modelName")?,
        guid: required("instantiationToken")?,
        description: root.get("description").cloned(),
        generation_tool: root.get("generationTool").cloned(),
        default_start_time: seconds("startTime"),
        default_stop_time: seconds("stopTime"),
        default_step_size: seconds("stepSize"),
        co_simulation: co_simulation
            .map(|attributes| -> Result<Capabilities, String> {
                Ok(Capabilities {
                    model_identifier: attributes
                        .get("modelIdentifier")
                        .cloned()
                        .ok_or("CoSimulation has no modelIdentifier")?,
                    can_handle_variable_communication_step_size: flag(
                        &attributes,
                        "canHandleVariableCommunicationStepSize",
                    ),
                    can_get_and_set_fmu_state: flag(&attributes, "canGetAndSetFMUState"),
                    can_serialize_fmu_state: flag(&attributes, "canSerializeFMUState"),
                    can_interpolate_inputs: false,
                    can_be_instantiated_only_once_per_process: flag(
                        &attributes,
                        "canBeInstantiatedOnlyOncePerProcess",
                    ),
                    provides_directional_derivative: flag(
                        &attributes,
                        "providesDirectionalDerivatives",
                    ),
                })
            })
            .transpose()?,
        rated_outputs: rating_annotation(xml)?,
        not_imported,
        output_dependencies,
        variables,
    })
}

/// An unsigned attribute the element must have.
fn number(attributes: &HashMap<String, String>, key: &str, what: &str) -> Result<u32, String> {
    let text = attributes
        .get(key)
        .ok_or_else(|| format!("{what} has no {key}"))?;
    text.trim()
        .parse()
        .map_err(|_| format!("{what} has {key}=\"{text}\", not an unsigned 32-bit integer"))
}

/// A variable element read whole: imported, or listed as not imported.
fn finish(
    variable: Pending,
    type_units: &HashMap<String, String>,
    enumerations: &HashMap<String, Vec<(String, i32)>>,
    collected: &mut Collected,
) -> Result<(), String> {
    let attributes = &variable.attributes;
    let name = attributes
        .get("name")
        .cloned()
        .ok_or_else(|| format!("a <{}> variable has no name", variable.element))?;
    let what = format!("variable {name}");
    let value_reference = number(attributes, "valueReference", &what)?;
    if !collected.seen.insert(value_reference) || collected.ignored.contains(&value_reference) {
        return Err(format!(
            "two variables have valueReference {value_reference} (FMI 3.0 requires them unique; \
             an alias is an <Alias> of its variable)"
        ));
    }
    let Some(fmi3_type) = Fmi3Type::from_element(&variable.element) else {
        collected.not_imported.push(format!(
            "{name} ({}: not a type this master reads or writes)",
            variable.element
        ));
        collected.seen.remove(&value_reference);
        collected.ignored.push(value_reference);
        return Ok(());
    };
    if variable.dimensions > 0 {
        collected
            .not_imported
            .push(format!("{name} (an array of {})", variable.element));
        collected.seen.remove(&value_reference);
        collected.ignored.push(value_reference);
        return Ok(());
    }
    let causality_text = attributes.get("causality").map_or("local", String::as_str);
    // A structural parameter is a parameter to this master (it sets no array sizes).
    let causality = match causality_text {
        "structuralParameter" => Causality::Parameter,
        other => Causality::from_str(other).map_err(|_| {
            format!("{what} has causality=\"{other}\", which FMI 3.0 does not define")
        })?,
    };
    let default_variability = match fmi3_type {
        Fmi3Type::Float64 | Fmi3Type::Float32 => "continuous",
        _ => "discrete",
    };
    let variability_text = attributes
        .get("variability")
        .map_or(default_variability, String::as_str);
    let variability = Variability::from_str(variability_text).map_err(|_| {
        format!("{what} has variability=\"{variability_text}\", which FMI 3.0 does not define")
    })?;
    let declared_type = attributes.get("declaredType").cloned();
    let number_of = |key: &str| {
        attributes
            .get(key)
            .and_then(|text| text.trim().parse::<f64>().ok())
    };
    let items = if fmi3_type == Fmi3Type::Enumeration {
        declared_type
            .as_ref()
            .and_then(|type_name| enumerations.get(type_name))
            .cloned()
            .unwrap_or_default()
    } else {
        Vec::new()
    };
    let imported = VariableInfo {
        name,
        value_reference,
        value_type: fmi3_type.value_type(),
        causality: causality_text.to_string(),
        variability: variability_text.to_string(),
        initial: attributes.get("initial").cloned(),
        start: attributes.get("start").cloned().or(variable.start),
        min: number_of("min"),
        max: number_of("max"),
        // The variable's own unit, else its declared type's.
        unit: attributes.get("unit").cloned().or_else(|| {
            declared_type
                .as_ref()
                .and_then(|type_name| type_units.get(type_name))
                .cloned()
        }),
        description: attributes.get("description").cloned(),
        declared_type,
        items,
        fmi3_type: Some(fmi3_type),
        causality_kind: causality,
        variability_kind: variability,
    };
    // Each alias is the same variable under another name (as fmpy lists it), after it.
    let aliases: Vec<VariableInfo> = variable
        .aliases
        .into_iter()
        .map(|(alias, description)| {
            let mut same = imported.clone();
            same.name = alias;
            same.description = description.or(same.description.clone());
            same
        })
        .collect();
    collected.variables.push(imported);
    collected.variables.extend(aliases);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const DESCRIPTION: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Probe" instantiationToken="{token}">
  <CoSimulation modelIdentifier="probe" canHandleVariableCommunicationStepSize="true"/>
  <TypeDefinitions>
    <Float64Type name="Length" unit="m"/>
    <EnumerationType name="Mode"><Item name="off" value="1"/><Item name="on" value="2"/></EnumerationType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.5"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="h" valueReference="1" causality="output" declaredType="Length" initial="exact" start="1"><Alias name="h_ft" displayUnit="ft"/></Float64>
    <Float32 name="g" valueReference="2" causality="parameter" variability="fixed" start="-9.81" min="-20" max="0"/>
    <Int8 name="small" valueReference="3" causality="input" start="0"/>
    <Enumeration name="mode" valueReference="4" causality="parameter" variability="tunable" declaredType="Mode" start="1"/>
    <String name="label" valueReference="5" causality="parameter" variability="fixed"><Start value="a &amp; b"/></String>
    <Float64 name="vector" valueReference="6" causality="output"><Dimension start="3"/></Float64>
    <Binary name="blob" valueReference="7" causality="output"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies="3"/>
    <Output valueReference="6"/>
  </ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn variables_types_units_and_structure_are_read() {
        let info = model_info(DESCRIPTION).unwrap();
        assert!(info.is_fmi3());
        assert_eq!(info.guid, "{token}");
        assert_eq!(info.default_step_size, Some(0.5));
        let names: Vec<&str> = info.variables.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(names, ["time", "h", "h_ft", "g", "small", "mode", "label"]);
        let alias = info.variable("h_ft").unwrap();
        assert_eq!((alias.value_reference, alias.is_output()), (1, true));
        let h = info.variable("h").unwrap();
        assert_eq!(
            (h.unit.as_deref(), h.fmi3_type),
            (Some("m"), Some(Fmi3Type::Float64))
        );
        assert!(h.is_output());
        let g = info.variable("g").unwrap();
        assert_eq!((g.min, g.max, g.is_fixed()), (Some(-20.0), Some(0.0), true));
        assert_eq!(info.variable("mode").unwrap().items.len(), 2);
        assert_eq!(
            info.variable("label").unwrap().start.as_deref(),
            Some("a & b")
        );
        assert_eq!(info.not_imported.len(), 2, "{:?}", info.not_imported);
        assert_eq!(info.output_dependencies[&1], Some(vec![3]));
        assert_eq!(info.co_simulation.unwrap().model_identifier, "probe");
    }

    #[test]
    fn a_structure_naming_no_variable_and_duplicate_references_are_refused() {
        let unknown = DESCRIPTION.replace(
            "<Output valueReference=\"6\"/>",
            "<Output valueReference=\"60\"/>",
        );
        let error = model_info(&unknown).unwrap_err();
        assert!(error.contains("valueReference 60"), "{error}");
        let duplicate = DESCRIPTION.replace(
            "valueReference=\"3\" causality=\"input\"",
            "valueReference=\"2\" causality=\"input\"",
        );
        assert!(model_info(&duplicate)
            .unwrap_err()
            .contains("two variables have valueReference 2"));
    }
}
