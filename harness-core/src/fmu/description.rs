//! The variables and capabilities of an FMU, from its parsed model description.
//!
//! The structure comes from the `fmi` crate's schema (`fmi-schema`). Its FMI 2.0 types do not
//! keep the `unit`, `min`, `max` and `declaredType` attributes of a variable's type element,
//! nor an Enumeration's start value; [`type_attributes`] reads just those with quick-xml, in
//! document order, so that `--set` can enforce the declared bounds and `info` can show units.

use std::collections::HashMap;

use fmi_schema::fmi2::{Causality, Fmi2ModelDescription, ScalarVariableElement, Variability};
use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use serde::Serialize;

/// The FMI 2.0 type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum ValueType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

/// The type of an FMI 3.0 variable, which names the functions that get and set it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Fmi3Type {
    Float64,
    Float32,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
    Boolean,
    String,
    /// An Int64 whose values are a declared type's items.
    Enumeration,
}

impl Fmi3Type {
    /// The type of the FMI 3.0 element `name` (`Float64`, `Int32`, ...), if it is one the
    /// master imports.
    pub fn from_element(name: &str) -> Option<Fmi3Type> {
        Some(match name {
            "Float64" => Fmi3Type::Float64,
            "Float32" => Fmi3Type::Float32,
            "Int8" => Fmi3Type::Int8,
            "UInt8" => Fmi3Type::UInt8,
            "Int16" => Fmi3Type::Int16,
            "UInt16" => Fmi3Type::UInt16,
            "Int32" => Fmi3Type::Int32,
            "UInt32" => Fmi3Type::UInt32,
            "Int64" => Fmi3Type::Int64,
            "UInt64" => Fmi3Type::UInt64,
            "Boolean" => Fmi3Type::Boolean,
            "String" => Fmi3Type::String,
            "Enumeration" => Fmi3Type::Enumeration,
            _ => return None,
        })
    }

    /// The harness's kind of value for this type.
    pub fn value_type(self) -> ValueType {
        match self {
            Fmi3Type::Float64 | Fmi3Type::Float32 => ValueType::Real,
            Fmi3Type::Boolean => ValueType::Boolean,
            Fmi3Type::String => ValueType::String,
            Fmi3Type::Enumeration => ValueType::Enumeration,
            _ => ValueType::Integer,
        }
    }

    /// The values an integer of this type can hold, as far as a setting (an `i32`) reaches.
    pub fn integer_range(self) -> Option<(i64, i64)> {
        Some(match self {
            Fmi3Type::Int8 => (i8::MIN.into(), i8::MAX.into()),
            Fmi3Type::UInt8 => (0, u8::MAX.into()),
            Fmi3Type::Int16 => (i16::MIN.into(), i16::MAX.into()),
            Fmi3Type::UInt16 => (0, u16::MAX.into()),
            Fmi3Type::UInt32 | Fmi3Type::UInt64 => (0, i32::MAX.into()),
            Fmi3Type::Int32 | Fmi3Type::Int64 | Fmi3Type::Enumeration => {
                (i32::MIN.into(), i32::MAX.into())
            }
            _ => return None,
        })
    }
}

/// One variable of the model description.
#[derive(Debug, Clone, Serialize)]
pub struct VariableInfo {
    pub name: String,
    pub value_reference: u32,
    pub value_type: ValueType,
    pub causality: String,
    pub variability: String,
    pub initial: Option<String>,
    pub start: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: Option<String>,
    pub description: Option<String>,
    /// The declared type, for variables of a type definition.
    pub declared_type: Option<String>,
    /// The items (name, value) of an Enumeration variable's type.
    pub items: Vec<(String, i32)>,
    /// The FMI 3.0 type (none for an FMI 2.0 variable, whose type is `value_type`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fmi3_type: Option<Fmi3Type>,
    #[serde(skip)]
    pub(super) causality_kind: Causality,
    #[serde(skip)]
    pub(super) variability_kind: Variability,
}

impl VariableInfo {
    pub fn is_output(&self) -> bool {
        self.causality_kind == Causality::Output
    }

    /// Parameters and inputs may be set; fixed ones only before initialisation.
    pub fn is_settable(&self) -> bool {
        matches!(self.causality_kind, Causality::Parameter | Causality::Input)
    }

    pub fn is_fixed(&self) -> bool {
        matches!(
            self.variability_kind,
            Variability::Fixed | Variability::Constant
        )
    }

    pub fn is_tunable(&self) -> bool {
        self.variability_kind == Variability::Tunable
    }
}

/// The Co-Simulation capabilities, as `info` shows them.
#[derive(Debug, Clone, Serialize)]
pub struct Capabilities {
    pub model_identifier: String,
    pub can_handle_variable_communication_step_size: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub can_interpolate_inputs: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub provides_directional_derivative: bool,
}

/// What the harness needs of a model description.
#[derive(Debug, Clone, Serialize)]
pub struct ModelInfo {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: Option<String>,
    pub generation_tool: Option<String>,
    pub default_start_time: Option<f64>,
    pub default_stop_time: Option<f64>,
    pub default_step_size: Option<f64>,
    pub co_simulation: Option<Capabilities>,
    pub variables: Vec<VariableInfo>,
    /// The outputs the FMU's author marks for an ISO 2631-1 rating, one per axis, in the
    /// description's order (see [`rating_annotation`]).
    pub rated_outputs: Vec<RatedOutput>,
    /// The variables of an FMI 3.0 FMU the master does not import (arrays, Binary and Clock
    /// variables), each with why: they are neither recorded nor set.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub not_imported: Vec<String>,
    /// For each output (by value reference), the value references its value depends on
    /// directly (`ModelStructure/Outputs/Unknown/@dependencies`); `None` where the model
    /// description does not say, which FMI 2.0 reads as "on every input".
    #[serde(skip)]
    pub output_dependencies: std::collections::BTreeMap<u32, Option<Vec<u32>>>,
}

/// The tool name of the vendor annotation that marks an output for an ISO 2631-1 rating.
pub const RATING_TOOL: &str = "iso2631";

/// An output marked for rating: which variable, and the axis it stands for (x, y or z).
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct RatedOutput {
    pub variable: String,
    pub axis: String,
}

impl ModelInfo {
    /// Reads the schema and the type attributes of the same XML text.
    pub fn new(schema: &Fmi2ModelDescription, xml: &str) -> Result<ModelInfo, String> {
        let attributes = type_attributes(xml)?;
        let enumerations = enumeration_items(xml)?;
        let type_units = real_type_units(xml)?;
        if attributes.len() != schema.model_variables.variables.len() {
            return Err(format!(
                "found {} ScalarVariable type elements for {} variables",
                attributes.len(),
                schema.model_variables.variables.len()
            ));
        }
        let variables: Vec<VariableInfo> = schema
            .model_variables
            .variables
            .iter()
            .zip(attributes)
            .map(|(variable, attributes)| {
                let (value_type, schema_start) = match &variable.elem {
                    ScalarVariableElement::Real(real) => {
                        (ValueType::Real, real.start.map(|start| start.to_string()))
                    }
                    ScalarVariableElement::Integer(integer) => (
                        ValueType::Integer,
                        integer.start.map(|start| start.to_string()),
                    ),
                    ScalarVariableElement::Boolean(boolean) => (
                        ValueType::Boolean,
                        boolean.start.map(|start| start.to_string()),
                    ),
                    ScalarVariableElement::String => (ValueType::String, None),
                    ScalarVariableElement::Enumeration => (ValueType::Enumeration, None),
                };
                let number = |key: &str| {
                    attributes
                        .get(key)
                        .and_then(|text| text.parse::<f64>().ok())
                };
                let declared_type = attributes.get("declaredType").cloned();
                let items = if value_type == ValueType::Enumeration {
                    declared_type
                        .as_ref()
                        .and_then(|name| enumerations.get(name))
                        .cloned()
                        .unwrap_or_default()
                } else {
                    Vec::new()
                };
                VariableInfo {
                    name: variable.name.clone(),
                    value_reference: variable.value_reference,
                    value_type,
                    causality: variable.causality.to_string(),
                    variability: variable.variability.unwrap_or_default().to_string(),
                    initial: variable.initial.as_ref().map(|initial| initial.to_string()),
                    start: schema_start.or_else(|| attributes.get("start").cloned()),
                    min: number("min"),
                    max: number("max"),
                    // The variable's own unit, else its declared type's (FMI 2.0 2.2.7).
                    unit: attributes.get("unit").cloned().or_else(|| {
                        declared_type
                            .as_ref()
                            .and_then(|name| type_units.get(name))
                            .cloned()
                    }),
                    description: variable.description.clone(),
                    declared_type,
                    items,
                    fmi3_type: None,
                    causality_kind: variable.causality.clone(),
                    variability_kind: variable.variability.unwrap_or_default(),
                }
            })
            .collect();
        let experiment = schema.default_experiment.as_ref();
        let rated_outputs = rating_annotation(xml)?;
        let output_dependencies = output_dependencies(xml, &variables)?;
        Ok(ModelInfo {
            rated_outputs,
            not_imported: Vec::new(),
            output_dependencies,
            fmi_version: schema.fmi_version.clone(),
            model_name: schema.model_name.clone(),
            guid: schema.guid.clone(),
            description: schema.description.clone(),
            generation_tool: schema.generation_tool.clone(),
            default_start_time: experiment.and_then(|experiment| experiment.start_time),
            default_stop_time: experiment.and_then(|experiment| experiment.stop_time),
            default_step_size: experiment.and_then(|experiment| experiment.step_size),
            co_simulation: schema
                .co_simulation
                .as_ref()
                .map(|co_simulation| Capabilities {
                    model_identifier: co_simulation.model_identifier.clone(),
                    can_handle_variable_communication_step_size: co_simulation
                        .can_handle_variable_communication_step_size
                        .unwrap_or(false),
                    can_get_and_set_fmu_state: co_simulation
                        .can_get_and_set_fmu_state
                        .unwrap_or(false),
                    can_serialize_fmu_state: co_simulation.can_serialize_fmu_state.unwrap_or(false),
                    can_interpolate_inputs: co_simulation.can_interpolate_inputs.unwrap_or(false),
                    can_be_instantiated_only_once_per_process: co_simulation
                        .can_be_instantiated_only_once_per_process
                        .unwrap_or(false),
                    provides_directional_derivative: co_simulation
                        .provides_directional_derivative
                        .unwrap_or(false),
                }),
            variables,
        })
    }

    /// Whether the FMU is an FMI 3.0 one (else FMI 2.0).
    pub fn is_fmi3(&self) -> bool {
        self.fmi_version.starts_with("3.")
    }

    /// The output to rate: `given`, else the first the FMU marks for rating (if any).
    pub fn output_to_rate<'a>(&'a self, given: Option<&'a str>) -> Option<&'a str> {
        given.or(self
            .rated_outputs
            .first()
            .map(|marked| marked.variable.as_str()))
    }

    /// The axis the FMU marks `name` as, if it marks it for rating.
    pub fn marked_axis(&self, name: &str) -> Option<&str> {
        self.rated_outputs
            .iter()
            .find(|marked| marked.variable == name)
            .map(|marked| marked.axis.as_str())
    }

    pub fn variable(&self, name: &str) -> Option<&VariableInfo> {
        self.variables.iter().find(|variable| variable.name == name)
    }

    /// The outputs, in model-description order.
    pub fn outputs(&self) -> Vec<&VariableInfo> {
        self.variables
            .iter()
            .filter(|variable| variable.is_output())
            .collect()
    }

    /// The outputs a numeric trace can hold: all but String ones. What a session records
    /// when it is given no names.
    pub fn numeric_outputs(&self) -> Vec<&VariableInfo> {
        self.variables
            .iter()
            .filter(|variable| variable.is_output() && variable.value_type != ValueType::String)
            .collect()
    }

    /// The names closest to `name`, for "did you mean" hints: those within a quarter of its
    /// length in edits (at least one for a name of two letters or more; none for one letter,
    /// whose case alone may differ): a typo, a letter missing or swapped, case ignored, nearest
    /// first; and those that hold it whole or that it holds (names of three letters or more).
    pub fn similar_names(&self, name: &str) -> Vec<&str> {
        let lower = name.to_lowercase();
        let length = lower.chars().count();
        let allowed = if length < 2 { 0 } else { (length / 4).max(1) };
        let mut scored: Vec<(usize, &str)> = self
            .variables
            .iter()
            .filter_map(|variable| {
                let candidate = variable.name.to_lowercase();
                let distance = strsim::damerau_levenshtein(&lower, &candidate);
                let contained = candidate.chars().count() >= 3
                    && lower.chars().count() >= 3
                    && (candidate.contains(&lower) || lower.contains(&candidate));
                (distance <= allowed || contained).then_some((distance, variable.name.as_str()))
            })
            .collect();
        scored.sort_by_key(|(distance, _)| *distance);
        scored.into_iter().map(|(_, name)| name).take(5).collect()
    }
}

/// The attributes of the type element (`<Real>`, `<Integer>`, ...) of every ScalarVariable,
/// in document order.
pub fn type_attributes(xml: &str) -> Result<Vec<HashMap<String, String>>, String> {
    let mut reader = Reader::from_str(xml);
    let mut inside_variable = false;
    let mut found_type = false;
    let mut all = Vec::new();
    loop {
        match reader.read_event() {
            Err(error) => return Err(xml_error(&reader, &error)),
            Ok(Event::Eof) => break,
            Ok(Event::Start(element)) | Ok(Event::Empty(element)) => {
                let name = element.name();
                if name.as_ref() == "ScalarVariable" {
                    inside_variable = true;
                    found_type = false;
                } else if inside_variable
                    && !found_type
                    && matches!(
                        name.as_ref(),
                        "Real" | "Integer" | "Boolean" | "String" | "Enumeration"
                    )
                {
                    all.push(all_attributes(&element)?);
                    found_type = true;
                }
            }
            Ok(Event::End(element)) if element.name().as_ref() == "ScalarVariable" => {
                if !found_type {
                    all.push(HashMap::new());
                }
                inside_variable = false;
            }
            Ok(_) => {}
        }
    }
    Ok(all)
}

/// The unit of every Real type in `TypeDefinitions` that declares one, by type name.
pub fn real_type_units(xml: &str) -> Result<HashMap<String, String>, String> {
    let mut reader = Reader::from_str(xml);
    let mut units = HashMap::new();
    let mut current: Option<String> = None;
    loop {
        match reader.read_event() {
            Err(error) => return Err(xml_error(&reader, &error)),
            Ok(Event::Eof) => break,
            Ok(Event::Start(element)) | Ok(Event::Empty(element)) => {
                match element.name().as_ref() {
                    "SimpleType" => current = attribute(&element, "name"),
                    "Real" => {
                        if let (Some(name), Some(unit)) =
                            (current.as_ref(), attribute(&element, "unit"))
                        {
                            units.insert(name.clone(), unit);
                        }
                    }
                    // Past the type definitions, a Real is a variable's.
                    "ModelVariables" => break,
                    _ => {}
                }
            }
            Ok(Event::End(element)) if element.name().as_ref() == "SimpleType" => current = None,
            Ok(_) => {}
        }
    }
    Ok(units)
}

/// The items (name, value) of every Enumeration type in `TypeDefinitions`, by type name.
pub fn enumeration_items(xml: &str) -> Result<HashMap<String, Vec<(String, i32)>>, String> {
    let mut reader = Reader::from_str(xml);
    let mut types = HashMap::new();
    let mut current: Option<(String, Vec<(String, i32)>)> = None;
    loop {
        match reader.read_event() {
            Err(error) => return Err(xml_error(&reader, &error)),
            Ok(Event::Eof) => break,
            Ok(Event::Start(element)) | Ok(Event::Empty(element)) => {
                let attribute = |key: &str| attribute(&element, key);
                match element.name().as_ref() {
                    "SimpleType" => current = attribute("name").map(|name| (name, Vec::new())),
                    "Item" => {
                        if let (Some((_, items)), Some(name), Some(value)) =
                            (current.as_mut(), attribute("name"), attribute("value"))
                        {
                            let value = value
                                .trim()
                                .parse()
                                .map_err(|_| format!("enumeration item {name} has the value \"{value}\", not an integer"))?;
                            items.push((name, value));
                        }
                    }
                    _ => {}
                }
            }
            Ok(Event::End(element)) if element.name().as_ref() == "SimpleType" => {
                if let Some((name, items)) = current.take() {
                    if !items.is_empty() {
                        types.insert(name, items);
                    }
                }
            }
            Ok(_) => {}
        }
    }
    Ok(types)
}

/// The outputs an FMU marks for an ISO 2631-1 rating, from its vendor annotation: one
/// `Rating` per axis, alone in the `Tool` or, for several (FMI 2.0's schema allows one
/// element in a `Tool`), inside one `Ratings`:
///
/// ```xml
/// <VendorAnnotations>
///   <Tool name="iso2631">
///     <Ratings>
///       <Rating variable="NAME" axis="z"/>
///       <Rating variable="OTHER" axis="x"/>
///     </Ratings>
///   </Tool>
/// </VendorAnnotations>
/// ```
///
/// Empty when the description has no such annotation.
pub fn rating_annotation(xml: &str) -> Result<Vec<RatedOutput>, String> {
    let mut marked = Vec::new();
    let mut reader = Reader::from_str(xml);
    let mut in_vendor_annotations = false;
    let mut in_rating_tool = false;
    loop {
        match reader.read_event() {
            Err(error) => return Err(xml_error(&reader, &error)),
            Ok(Event::Eof) => return Ok(marked),
            Ok(Event::Start(element)) | Ok(Event::Empty(element)) => {
                let attribute = |key: &str| attribute(&element, key);
                match element.name().as_ref() {
                    "VendorAnnotations" => in_vendor_annotations = true,
                    "Tool" if in_vendor_annotations => {
                        in_rating_tool = attribute("name").as_deref() == Some(RATING_TOOL)
                    }
                    // FMI 3.0 frames a tool's annotation as <Annotation type="tool">.
                    "Annotation" => {
                        in_rating_tool = attribute("type").as_deref() == Some(RATING_TOOL)
                    }
                    "Rating" if in_rating_tool => {
                        let variable = attribute("variable").ok_or(
                            "the iso2631 Rating annotation has no variable attribute".to_string(),
                        )?;
                        let axis = attribute("axis").unwrap_or_else(|| "z".to_string());
                        marked.push(RatedOutput { variable, axis });
                    }
                    _ => {}
                }
            }
            Ok(Event::End(element)) => match element.name().as_ref() {
                "VendorAnnotations" => in_vendor_annotations = false,
                "Tool" | "Annotation" => in_rating_tool = false,
                _ => {}
            },
            Ok(_) => {}
        }
    }
}

/// The direct dependencies of each output: `ModelStructure/Outputs/Unknown` elements, whose
/// indices are 1-based positions in `ModelVariables`, mapped to value references.
fn output_dependencies(
    xml: &str,
    variables: &[VariableInfo],
) -> Result<std::collections::BTreeMap<u32, Option<Vec<u32>>>, String> {
    let reference = |index: &str| -> Result<u32, String> {
        index
            .parse::<usize>()
            .ok()
            .and_then(|index| index.checked_sub(1))
            .and_then(|position| variables.get(position))
            .map(|variable| variable.value_reference)
            .ok_or_else(|| {
                format!("ModelStructure refers to variable index {index}, which does not exist")
            })
    };
    let mut found = std::collections::BTreeMap::new();
    let mut reader = Reader::from_str(xml);
    let (mut in_structure, mut in_outputs) = (false, false);
    loop {
        match reader.read_event() {
            Err(error) => return Err(xml_error(&reader, &error)),
            Ok(Event::Eof) => return Ok(found),
            Ok(Event::Start(element)) | Ok(Event::Empty(element)) => {
                match element.name().as_ref() {
                    "ModelStructure" => in_structure = true,
                    "Outputs" if in_structure => in_outputs = true,
                    "Unknown" if in_outputs => {
                        let index = attribute(&element, "index")
                            .ok_or("an Outputs Unknown has no index".to_string())?;
                        let dependencies = match attribute(&element, "dependencies") {
                            None => None,
                            Some(list) => {
                                Some(list.split_whitespace().map(reference).collect::<Result<
                                    Vec<u32>,
                                    String,
                                >>(
                                )?)
                            }
                        };
                        found.insert(reference(&index)?, dependencies);
                    }
                    _ => {}
                }
            }
            Ok(Event::End(element)) => match element.name().as_ref() {
                "ModelStructure" => in_structure = false,
                "Outputs" => in_outputs = false,
                _ => {}
            },
            Ok(_) => {}
        }
    }
}

/// Every attribute of an element, unescaped.
pub(super) fn all_attributes(element: &BytesStart) -> Result<HashMap<String, String>, String> {
    let mut attributes = HashMap::new();
    for attribute in element.attributes() {
        let attribute = attribute.map_err(|error| format!("XML attribute error: {error}"))?;
        let key = attribute.key.as_ref().to_string();
        let value = attribute
            .normalized_value(quick_xml::XmlVersion::Implicit1_0)
            .map_err(|error| format!("XML attribute error: {error}"))?
            .into_owned();
        attributes.insert(key, value);
    }
    Ok(attributes)
}

/// The value of an element's attribute `key`, if it has one.
pub(super) fn attribute(element: &BytesStart, key: &str) -> Option<String> {
    element
        .attributes()
        .flatten()
        .find(|attribute| attribute.key.as_ref() == key)
        .map(|attribute| attribute.value.to_string())
}

/// A reader's error with where it happened.
pub(super) fn xml_error(reader: &Reader<&[u8]>, error: &quick_xml::Error) -> String {
    format!("XML error at byte {}: {error}", reader.error_position())
}

/// The `fmiVersion` attribute of the root element, read without the schema so that an FMI
/// 3.0 or 1.0 description gets a clear message.
pub fn fmi_version(xml: &str) -> Result<String, String> {
    let mut reader = Reader::from_str(xml);
    loop {
        match reader.read_event() {
            Err(error) => return Err(xml_error(&reader, &error)),
            Ok(Event::Eof) => return Err("no root element".to_string()),
            Ok(Event::Start(element)) | Ok(Event::Empty(element)) => {
                if element.name().as_ref() != "fmiModelDescription" {
                    return Err(format!(
                        "the root element is <{}>, not <fmiModelDescription>",
                        element.name().as_ref()
                    ));
                }
                return attribute(&element, "fmiVersion")
                    .ok_or_else(|| "the root element has no fmiVersion attribute".to_string());
            }
            Ok(_) => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratings_are_read_alone_or_wrapped_and_other_tools_are_ignored() {
        let alone = r#"<fmiModelDescription><VendorAnnotations>
            <Tool name="other"><Rating variable="not_this" axis="y"/></Tool>
            <Tool name="iso2631"><Rating variable="a" axis="z"/></Tool>
            </VendorAnnotations></fmiModelDescription>"#;
        assert_eq!(
            rating_annotation(alone).unwrap(),
            vec![RatedOutput {
                variable: "a".into(),
                axis: "z".into()
            }]
        );
        let wrapped = r#"<fmiModelDescription><VendorAnnotations>
            <Tool name="iso2631"><Ratings><Rating variable="a"/>
            <Rating variable="b" axis="x"/></Ratings></Tool>
            </VendorAnnotations></fmiModelDescription>"#;
        let found = rating_annotation(wrapped).unwrap();
        assert_eq!(found.len(), 2);
        assert_eq!(
            (found[0].axis.as_str(), found[1].variable.as_str()),
            ("z", "b")
        );
        assert!(rating_annotation("<fmiModelDescription/>")
            .unwrap()
            .is_empty());
        assert!(rating_annotation(
            r#"<fmiModelDescription><VendorAnnotations><Tool name="iso2631"><Rating axis="z"/></Tool></VendorAnnotations></fmiModelDescription>"#
        )
        .is_err());
    }
}
