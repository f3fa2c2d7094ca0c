//! A system ready to run: every component's FMU opened, its parameter values checked
//! against its model description, every connection resolved to the two variables it joins
//! and checked (an output to an input, of the same type, each input fed once). Each error
//! names the SSD element it comes from.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::cosim::ssp::{self, Component, Package, SspError};
use crate::fmu::{self, ArchiveLimits, Assignment, Fmu, ValueType, VariableInfo};

/// One end of a connection.
#[derive(Debug, Clone, PartialEq)]
pub struct Endpoint {
    /// The component's index in [`System::components`].
    pub component: usize,
    pub value_reference: u32,
    pub value_type: ValueType,
    /// `component.variable`.
    pub name: String,
}

/// A checked connection.
#[derive(Debug, Clone, PartialEq)]
pub struct Link {
    pub from: Endpoint,
    pub to: Endpoint,
    /// The `ssd:Connection` element.
    pub origin: String,
}

/// A component with its FMU and its checked parameter values.
#[derive(Debug)]
pub struct LoadedComponent {
    pub name: String,
    /// Shared by every component that names the same FMU file (unpacked once, instantiated
    /// once per component), unless the FMU can be instantiated only once per process.
    pub fmu: Arc<Fmu>,
    pub assignments: Vec<Assignment>,
}

/// A system of FMUs, checked and ready to run.
#[derive(Debug)]
pub struct System {
    pub package: Package,
    pub components: Vec<LoadedComponent>,
    pub links: Vec<Link>,
}

impl System {
    /// The component called `name`.
    pub fn component_index(&self, name: &str) -> Option<usize> {
        self.components
            .iter()
            .position(|component| component.name == name)
    }

    /// `component.variable` as an endpoint (for recording), or why not.
    pub fn endpoint(&self, qualified: &str) -> Result<Endpoint, String> {
        let (component, variable) = self.locate(qualified)?;
        Ok(endpoint(
            component,
            &self.components[component].name,
            variable,
        ))
    }

    /// `component.variable`'s component index and the variable, or why not.
    pub fn locate(&self, qualified: &str) -> Result<(usize, &VariableInfo), String> {
        let (component_name, variable_name) = qualified
            .split_once('.')
            .ok_or_else(|| format!("\"{qualified}\" is not of the form COMPONENT.VARIABLE"))?;
        let component = self.component_index(component_name).ok_or_else(|| {
            format!(
                "the system has no component \"{component_name}\" (it has {})",
                self.component_names().join(", ")
            )
        })?;
        let info = &self.components[component].fmu.info;
        let variable =
            fmu::find_variable(info, variable_name).map_err(|error| error.to_string())?;
        Ok((component, variable))
    }

    /// Adds `COMPONENT.NAME=VALUE` to that component's parameter values, after those of
    /// the SSD (so it wins), checked against its model description.
    pub fn set(&mut self, text: &str) -> Result<(), String> {
        let (component, assignment) = self.setting(text)?;
        self.components[component].assignments.push(assignment);
        Ok(())
    }

    /// `COMPONENT.NAME=VALUE` as the component's index and its checked value.
    pub fn setting(&self, text: &str) -> Result<(usize, Assignment), String> {
        let (target, value) = text
            .split_once('=')
            .ok_or_else(|| format!("\"{text}\" is not of the form COMPONENT.NAME=VALUE"))?;
        let endpoint = self.endpoint(target.trim())?;
        let component = &self.components[endpoint.component];
        let name = target.trim().split_once('.').map_or("", |(_, name)| name);
        let assignment = Assignment::new(&component.fmu.info, name, value.trim())
            .map_err(|error| error.to_string())?;
        Ok((endpoint.component, assignment))
    }

    /// The model description's entry of `component.variable`.
    pub fn variable_info(&self, qualified: &str) -> Result<&VariableInfo, String> {
        self.locate(qualified).map(|(_, variable)| variable)
    }

    pub fn component_names(&self) -> Vec<&str> {
        self.components
            .iter()
            .map(|component| component.name.as_str())
            .collect()
    }
}

fn endpoint(component: usize, component_name: &str, variable: &VariableInfo) -> Endpoint {
    Endpoint {
        component,
        value_reference: variable.value_reference,
        value_type: variable.value_type,
        name: format!("{component_name}.{}", variable.name),
    }
}

/// Opens the system at `path` (an `.ssp`, a folder or an `.ssd`) and checks it.
pub fn load(path: &Path, limits: &ArchiveLimits) -> Result<System, SspError> {
    let package = ssp::open(path, limits)?;
    let ssd = path.display().to_string();
    let error = |message: String| SspError {
        file: ssd.clone(),
        message,
    };
    let mut components = Vec::new();
    // Each FMU file is unpacked once and shared by the components that name it; the
    // system's archive and all its FMUs unpack within one budget of bytes.
    let mut opened: HashMap<PathBuf, Arc<Fmu>> = HashMap::new();
    let mut unpacked_bytes = package.unpacked_bytes;
    for component in &package.structure.components {
        let source = package.resolve(&component.source, &component.origin)?;
        let identity = std::fs::canonicalize(&source).unwrap_or_else(|_| source.clone());
        let fmu = match opened.get(&identity) {
            Some(fmu) if !only_once_per_process(fmu) => fmu.clone(),
            _ => {
                let fmu =
                    fmu::open_in_budget(&source, limits, unpacked_bytes).map_err(|failure| {
                        error(format!(
                            "{}: its FMU cannot be used: {failure}",
                            component.origin
                        ))
                    })?;
                unpacked_bytes += fmu.unpacked_bytes;
                let fmu = Arc::new(fmu);
                opened.insert(identity, fmu.clone());
                fmu
            }
        };
        check_connectors(component, &fmu, &error)?;
        let mut assignments = Vec::new();
        for parameter in &component.parameters {
            let assignment =
                Assignment::new(&fmu.info, &parameter.name, &parameter.value.text())
                    .map_err(|failure| error(format!("{}: {failure}", parameter.origin)))?;
            assignments.push(assignment);
        }
        components.push(LoadedComponent {
            name: component.name.clone(),
            fmu,
            assignments,
        });
    }
    let mut links: Vec<Link> = Vec::new();
    for connection in &package.structure.connections {
        let origin = &connection.origin;
        let side = |element: &str, connector: &str, role: &str| -> Result<Endpoint, SspError> {
            let index = package
                .structure
                .components
                .iter()
                .position(|component| component.name == element)
                .ok_or_else(|| {
                    error(format!(
                        "{origin}: the system has no component \"{element}\""
                    ))
                })?;
            let declared = &package.structure.components[index];
            if !declared
                .connectors
                .iter()
                .any(|known| known.name == connector)
            {
                return Err(error(format!(
                    "{origin}: \"{connector}\" is not a connector of component \"{element}\" \
                     (declare it in its ssd:Connectors)"
                )));
            }
            let info = &components[index].fmu.info;
            let variable = info.variable(connector).ok_or_else(|| {
                error(format!(
                    "{origin}: the FMU of \"{element}\" has no variable \"{connector}\""
                ))
            })?;
            let allowed = match role {
                "start" => matches!(
                    variable.causality.as_str(),
                    "output" | "calculatedParameter"
                ),
                _ => variable.causality == "input",
            };
            if !allowed {
                return Err(error(format!(
                    "{origin}: the connection's {role} \"{element}.{connector}\" is an {} \
                     variable; a connection goes from an output to an input",
                    variable.causality
                )));
            }
            Ok(endpoint(index, element, variable))
        };
        let from = side(
            &connection.start_element,
            &connection.start_connector,
            "start",
        )?;
        let to = side(&connection.end_element, &connection.end_connector, "end")?;
        let numeric = |value_type: ValueType| match value_type {
            ValueType::Real => Some(ValueType::Real),
            ValueType::Integer | ValueType::Enumeration => Some(ValueType::Integer),
            _ => None,
        };
        match (numeric(from.value_type), numeric(to.value_type)) {
            (Some(start), Some(end)) if start == end => {}
            (Some(_), Some(_)) => {
                return Err(error(format!(
                    "{origin}: {} is {:?} but {} is {:?}: a connection joins variables of one type",
                    from.name, from.value_type, to.name, to.value_type
                )))
            }
            _ => {
                return Err(error(format!(
                    "{origin}: only Real, Integer and Enumeration variables can be connected"
                )))
            }
        }
        if let Some(earlier) = links.iter().find(|link| link.to == to) {
            return Err(error(format!(
                "{origin}: the input {} is already fed by {}",
                to.name, earlier.origin
            )));
        }
        links.push(Link {
            from,
            to,
            origin: origin.clone(),
        });
    }
    Ok(System {
        package,
        components,
        links,
    })
}

/// Whether the FMU says it can be instantiated only once per process: a second component
/// naming it gets a copy of its own (a library loaded from another path has globals of its
/// own).
fn only_once_per_process(fmu: &Fmu) -> bool {
    fmu.info
        .co_simulation
        .as_ref()
        .is_some_and(|capabilities| capabilities.can_be_instantiated_only_once_per_process)
}

/// Each declared connector names a variable of the FMU, of the declared type and a kind
/// that matches its causality.
fn check_connectors(
    component: &Component,
    fmu: &Fmu,
    error: &dyn Fn(String) -> SspError,
) -> Result<(), SspError> {
    for connector in &component.connectors {
        let variable = fmu.info.variable(&connector.name).ok_or_else(|| {
            let similar = fmu.info.similar_names(&connector.name);
            error(format!(
                "{}: the FMU of component \"{}\" has no variable \"{}\"{}",
                connector.origin,
                component.name,
                connector.name,
                if similar.is_empty() {
                    String::new()
                } else {
                    format!(" (did you mean {}?)", similar.join(", "))
                }
            ))
        })?;
        let kind_matches = match connector.kind.as_str() {
            "input" => variable.causality == "input",
            "output" => variable.causality == "output",
            "parameter" => variable.causality == "parameter",
            "calculatedParameter" => variable.causality == "calculatedParameter",
            "inout" => false,
            other => {
                return Err(error(format!(
                    "{}: the connector kind \"{other}\" is not one of SSP 1.0's",
                    connector.origin
                )))
            }
        };
        if !kind_matches {
            return Err(error(format!(
                "{}: the connector is declared {} but the FMU's variable is an {}",
                connector.origin, connector.kind, variable.causality
            )));
        }
        if let Some(declared) = &connector.type_name {
            let actual = match variable.value_type {
                ValueType::Real => "Real",
                ValueType::Integer => "Integer",
                ValueType::Boolean => "Boolean",
                ValueType::String => "String",
                ValueType::Enumeration => "Enumeration",
            };
            if declared != actual {
                return Err(error(format!(
                    "{}: the connector is declared {declared} but the FMU's variable is {actual}",
                    connector.origin
                )));
            }
        }
    }
    Ok(())
}
