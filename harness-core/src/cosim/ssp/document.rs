//! The SSP 1.0 system structure (`SystemStructure.ssd`) as data: the components with their
//! FMU sources, connectors and parameter values, the connections and the default
//! experiment. What the harness does not run (nested systems, the system's own connectors
//! and parameter bindings, signal dictionaries, parameter mappings) is refused here, naming
//! the element, rather than ignored.

use std::path::Path;

use super::tree::{self, Element};
use crate::terminal_text::printable;

/// A value of an `ssv:Parameter`.
#[derive(Debug, Clone, PartialEq)]
pub enum ParameterValue {
    Real(f64),
    Integer(i64),
    Boolean(bool),
    String(String),
    /// An Enumeration's item, by name.
    Enumeration(String),
}

impl ParameterValue {
    /// The value as `--set` writes it.
    pub fn text(&self) -> String {
        match self {
            ParameterValue::Real(value) => format!("{value:?}"),
            ParameterValue::Integer(value) => value.to_string(),
            ParameterValue::Boolean(value) => value.to_string(),
            ParameterValue::String(value) | ParameterValue::Enumeration(value) => value.clone(),
        }
    }
}

/// One parameter value, with the element that gave it.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    pub name: String,
    pub value: ParameterValue,
    /// Where it was given: the element and the file.
    pub origin: String,
}

/// A connector of a component.
#[derive(Debug, Clone, PartialEq)]
pub struct Connector {
    pub name: String,
    /// input, output, parameter, calculatedParameter, inout.
    pub kind: String,
    /// Real, Integer, Boolean, String or Enumeration, when declared.
    pub type_name: Option<String>,
    pub origin: String,
}

/// An FMU of the system.
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    pub name: String,
    /// The `source` attribute: the FMU's path relative to the SSD's folder.
    pub source: String,
    pub connectors: Vec<Connector>,
    /// The values of every parameter binding, in the order given (a later one wins).
    pub parameters: Vec<Parameter>,
    pub origin: String,
}

/// A connection from an output to an input.
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    pub start_element: String,
    pub start_connector: String,
    pub end_element: String,
    pub end_connector: String,
    pub origin: String,
}

/// `ssd:DefaultExperiment`, and the communication step of the Open Simulation Platform's
/// annotation (`osp:FixedStepAlgorithm baseStepSize`), which libcosim reads.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub step_size: Option<f64>,
}

/// A system structure description.
#[derive(Debug, Clone, PartialEq)]
pub struct SystemStructure {
    pub name: String,
    pub system_name: String,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub default_experiment: DefaultExperiment,
}

/// An error in an SSP file, naming the file and the element. It is shown with every control
/// character replaced: the names and values it quotes come from the file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}: {}", printable(file), printable(message))]
pub struct SspError {
    pub file: String,
    pub message: String,
}

impl SspError {
    pub fn new(file: &Path, message: impl Into<String>) -> SspError {
        SspError {
            file: file.display().to_string(),
            message: message.into(),
        }
    }
}

/// How large a system may be: its text files' trees, and the components, parameter
/// bindings and parameter values it adds up to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SystemLimits {
    pub tree: tree::TreeLimits,
    pub max_components: usize,
    pub max_bindings: usize,
    pub max_parameters: usize,
}

/// What the system has added up to so far, checked against its limits as it grows.
struct Tally {
    limits: SystemLimits,
    components: usize,
    bindings: usize,
    parameters: usize,
}

impl Tally {
    fn new(limits: SystemLimits) -> Tally {
        Tally {
            limits,
            components: 0,
            bindings: 0,
            parameters: 0,
        }
    }

    fn component(&mut self, file: &Path, element: &Element) -> Result<(), SspError> {
        self.components += 1;
        let most = self.limits.max_components;
        check(
            file,
            element,
            self.components,
            most,
            "components",
            "--max-ssp-components",
        )
    }

    fn binding(&mut self, file: &Path, element: &Element) -> Result<(), SspError> {
        self.bindings += 1;
        let most = self.limits.max_bindings;
        check(
            file,
            element,
            self.bindings,
            most,
            "parameter bindings",
            "--max-ssp-bindings",
        )
    }

    fn parameter(&mut self, file: &Path, element: &Element) -> Result<(), SspError> {
        self.parameters += 1;
        let most = self.limits.max_parameters;
        check(
            file,
            element,
            self.parameters,
            most,
            "parameter values",
            "--max-ssp-parameters",
        )
    }
}

fn check(
    file: &Path,
    element: &Element,
    count: usize,
    most: usize,
    what: &str,
    flag: &str,
) -> Result<(), SspError> {
    if count > most {
        return Err(SspError::new(
            file,
            format!(
                "{}: the system has more than {most} {what} (raise {flag})",
                element.describe()
            ),
        ));
    }
    Ok(())
}

/// Gives the path and the element tree of a parameter file named relative to the SSD's
/// folder (each file read and parsed once, however often it is named).
pub type ReadFile<'a> =
    dyn Fn(&str) -> Result<(std::path::PathBuf, std::rc::Rc<Element>), SspError> + 'a;

/// Reads `text`, the SSD at `file`, within `limits`; `read` gives the tree of a parameter
/// file named relative to the SSD's folder.
pub fn parse(
    file: &Path,
    text: &str,
    read: &ReadFile,
    limits: SystemLimits,
) -> Result<SystemStructure, SspError> {
    let error = |message: String| SspError::new(file, message);
    let root = tree::parse(text, limits.tree).map_err(error)?;
    let mut tally = Tally::new(limits);
    let at = |element: &Element, message: &str| error(format!("{}: {message}", element.describe()));
    if root.name != "SystemStructureDescription" {
        return Err(at(
            &root,
            "the root element of an SSD is ssd:SystemStructureDescription",
        ));
    }
    match root.attribute("version") {
        Some(version) if version.starts_with("1.") => {}
        Some(version) => {
            return Err(at(
                &root,
                &format!("SSP version {version} is not read here; SSP 1.0 is"),
            ))
        }
        None => {
            return Err(at(
                &root,
                "the version attribute is missing (SSP 1.0: version=\"1.0\")",
            ))
        }
    }
    let name = required(&root, "name", file)?.to_string();
    let system = root
        .child("System")
        .ok_or_else(|| at(&root, "it has no ssd:System"))?;
    for unsupported in ["ParameterBindings", "SignalDictionaries", "Connectors"] {
        if let Some(element) = system.child(unsupported) {
            let has_content = unsupported != "Connectors" || !element.children.is_empty();
            if has_content {
                return Err(at(
                    element,
                    &format!(
                        "the system's own {unsupported} are not supported: give parameter values \
                         on the components and connect components to each other"
                    ),
                ));
            }
        }
    }
    let elements = system
        .child("Elements")
        .ok_or_else(|| at(system, "the system has no ssd:Elements"))?;
    let mut components = Vec::new();
    for element in &elements.children {
        match element.name.as_str() {
            "Component" => {
                tally.component(file, element)?;
                components.push(component(element, file, read, &mut tally)?);
            }
            "Annotations" => {}
            _ => {
                return Err(at(
                    element,
                    "only ssd:Component elements (FMUs) are supported inside ssd:Elements; nested \
                     systems and signal dictionaries are not",
                ))
            }
        }
    }
    if components.is_empty() {
        return Err(at(elements, "the system has no components"));
    }
    for (index, component) in components.iter().enumerate() {
        if components[..index]
            .iter()
            .any(|other| other.name == component.name)
        {
            return Err(error(format!(
                "{}: two components are called \"{}\"",
                component.origin, component.name
            )));
        }
    }
    let mut connections = Vec::new();
    if let Some(list) = system.child("Connections") {
        for element in list.children_named("Connection") {
            let origin = element.describe();
            let (Some(start_element), Some(end_element)) = (
                element.attribute("startElement"),
                element.attribute("endElement"),
            ) else {
                return Err(at(
                    element,
                    "a connection to or from the system's own connectors (no startElement or \
                     endElement) is not supported: connect components to each other",
                ));
            };
            if element.child("LinearTransformation").is_some()
                || element.child("BooleanMappingTransformation").is_some()
                || element.child("IntegerMappingTransformation").is_some()
                || element.child("EnumerationMappingTransformation").is_some()
            {
                return Err(at(element, "connection transformations are not supported"));
            }
            connections.push(Connection {
                start_element: start_element.to_string(),
                start_connector: required(element, "startConnector", file)?.to_string(),
                end_element: end_element.to_string(),
                end_connector: required(element, "endConnector", file)?.to_string(),
                origin,
            });
        }
    }
    let default_experiment = match root.child("DefaultExperiment") {
        None => DefaultExperiment::default(),
        Some(element) => DefaultExperiment {
            start_time: number(element, "startTime", file)?,
            stop_time: number(element, "stopTime", file)?,
            step_size: fixed_step(element, file)?,
        },
    };
    Ok(SystemStructure {
        name,
        system_name: required(system, "name", file)?.to_string(),
        components,
        connections,
        default_experiment,
    })
}

fn required<'a>(element: &'a Element, key: &str, file: &Path) -> Result<&'a str, SspError> {
    element.attribute(key).ok_or_else(|| {
        SspError::new(
            file,
            format!("{}: the attribute {key} is missing", element.describe()),
        )
    })
}

fn number(element: &Element, key: &str, file: &Path) -> Result<Option<f64>, SspError> {
    element
        .attribute(key)
        .map(|text| {
            text.trim()
                .parse::<f64>()
                .ok()
                .filter(|value| value.is_finite())
                .ok_or_else(|| {
                    SspError::new(
                        file,
                        format!(
                            "{}: {key}=\"{text}\" is not a finite number",
                            element.describe()
                        ),
                    )
                })
        })
        .transpose()
}

/// The `baseStepSize` of an `osp:FixedStepAlgorithm` among the annotations of `element`.
fn fixed_step(element: &Element, file: &Path) -> Result<Option<f64>, SspError> {
    match element.find("FixedStepAlgorithm") {
        None => Ok(None),
        Some(algorithm) => {
            let step = number(algorithm, "baseStepSize", file)?;
            if step.is_some_and(|step| step <= 0.0) {
                return Err(SspError::new(
                    file,
                    format!(
                        "{}: baseStepSize must be greater than zero",
                        algorithm.describe()
                    ),
                ));
            }
            Ok(step)
        }
    }
}

fn component(
    element: &Element,
    file: &Path,
    read: &ReadFile,
    tally: &mut Tally,
) -> Result<Component, SspError> {
    let at = |message: &str| SspError::new(file, format!("{}: {message}", element.describe()));
    let name = required(element, "name", file)?.to_string();
    let source = required(element, "source", file)?.to_string();
    if let Some(kind) = element.attribute("type") {
        if kind != "application/x-fmu-sharedlibrary" {
            return Err(at(&format!(
                "the component type {kind} is not supported; FMUs are \
                 application/x-fmu-sharedlibrary"
            )));
        }
    }
    let mut connectors = Vec::new();
    if let Some(list) = element.child("Connectors") {
        for connector in list.children_named("Connector") {
            let type_name = typed_child(connector).map(|child| child.name.clone());
            connectors.push(Connector {
                name: required(connector, "name", file)?.to_string(),
                kind: required(connector, "kind", file)?.to_string(),
                type_name,
                origin: connector.describe(),
            });
        }
    }
    let mut parameters = Vec::new();
    if let Some(bindings) = element.child("ParameterBindings") {
        for binding in bindings.children_named("ParameterBinding") {
            tally.binding(file, binding)?;
            if binding
                .attribute("prefix")
                .is_some_and(|prefix| !prefix.is_empty())
            {
                return Err(SspError::new(
                    file,
                    format!("{}: a prefix is not supported", binding.describe()),
                ));
            }
            if binding.child("ParameterMapping").is_some() {
                return Err(SspError::new(
                    file,
                    format!(
                        "{}: parameter mappings are not supported",
                        binding.describe()
                    ),
                ));
            }
            match (
                binding.attribute("source"),
                binding.child("ParameterValues"),
            ) {
                (Some(_), Some(_)) => {
                    return Err(SspError::new(
                        file,
                        format!(
                        "{}: a binding has either a source or inline ssd:ParameterValues, not both",
                        binding.describe()
                    ),
                    ))
                }
                (Some(source), None) => {
                    let (path, set) = read(source)?;
                    parameter_set(&set, &path, &mut parameters, tally)?;
                }
                (None, Some(values)) => {
                    let set = values.child("ParameterSet").ok_or_else(|| {
                        SspError::new(
                            file,
                            format!("{}: it holds no ssv:ParameterSet", values.describe()),
                        )
                    })?;
                    parameter_set(set, file, &mut parameters, tally)?;
                }
                (None, None) => {
                    return Err(SspError::new(
                        file,
                        format!(
                            "{}: a binding needs a source or inline ssd:ParameterValues",
                            binding.describe()
                        ),
                    ))
                }
            }
        }
    }
    Ok(Component {
        name,
        source,
        connectors,
        parameters,
        origin: element.describe(),
    })
}

/// The first child of `element` that names a type (`ssc:Real` of a connector, `ssv:Real` of
/// a parameter, …).
fn typed_child(element: &Element) -> Option<&Element> {
    const TYPES: [&str; 6] = [
        "Real",
        "Integer",
        "Boolean",
        "String",
        "Enumeration",
        "Binary",
    ];
    element
        .children
        .iter()
        .find(|child| TYPES.contains(&child.name.as_str()))
}

/// The values of an `ssv:ParameterSet`.
fn parameter_set(
    set: &Element,
    file: &Path,
    parameters: &mut Vec<Parameter>,
    tally: &mut Tally,
) -> Result<(), SspError> {
    let at = |element: &Element, message: String| {
        SspError::new(file, format!("{}: {message}", element.describe()))
    };
    if set.name != "ParameterSet" {
        return Err(at(
            set,
            "a parameter file's root is ssv:ParameterSet".into(),
        ));
    }
    let Some(list) = set.child("Parameters") else {
        return Ok(());
    };
    for parameter in list.children_named("Parameter") {
        tally.parameter(file, parameter)?;
        let name = required(parameter, "name", file)?.to_string();
        let typed = typed_child(parameter).ok_or_else(|| {
            at(
                parameter,
                "it has no typed value (ssv:Real, ssv:Integer, …)".into(),
            )
        })?;
        let text = required(typed, "value", file)?;
        let bad = |what: &str| at(typed, format!("\"{text}\" is not {what}"));
        let value = match typed.name.as_str() {
            "Real" => ParameterValue::Real(
                text.trim()
                    .parse::<f64>()
                    .ok()
                    .filter(|value| value.is_finite())
                    .ok_or_else(|| bad("a finite real number"))?,
            ),
            "Integer" => {
                ParameterValue::Integer(text.trim().parse().map_err(|_| bad("an integer"))?)
            }
            "Boolean" => ParameterValue::Boolean(match text.trim() {
                "true" | "1" => true,
                "false" | "0" => false,
                _ => return Err(bad("a Boolean (true or false)")),
            }),
            "String" => ParameterValue::String(text.to_string()),
            "Enumeration" => ParameterValue::Enumeration(text.trim().to_string()),
            _ => {
                return Err(at(
                    typed,
                    "Binary parameter values are not supported".into(),
                ))
            }
        };
        parameters.push(Parameter {
            name,
            value,
            origin: format!("{} in {}", parameter.describe(), file.display()),
        });
    }
    Ok(())
}

/// The parameters of a standalone parameter file (`.ssv`, an `ssv:ParameterSet`), as
/// `--params` reads it, within `limits`.
pub fn parse_parameter_file(
    file: &Path,
    text: &str,
    limits: SystemLimits,
) -> Result<Vec<Parameter>, SspError> {
    let root = tree::parse(text, limits.tree).map_err(|message| SspError::new(file, message))?;
    let mut parameters = Vec::new();
    parameter_set(&root, file, &mut parameters, &mut Tally::new(limits))?;
    Ok(parameters)
}
