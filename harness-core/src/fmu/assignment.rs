//! A value to set on an FMU, checked against its model description before any call: the
//! variable exists, may be set, and the value has its type and lies within its bounds.

use super::description::{ModelInfo, ValueType, VariableInfo};
use super::error::FmuError;
use super::instance::{Fault, Instance};

/// Sets a checked value on `instance`: the FMU's answer, or an error before the call (a
/// String with a NUL).
pub(super) fn set_value(
    instance: &mut Instance<'_>,
    assignment: &Assignment,
) -> Result<Result<(), Fault>, FmuError> {
    let reference = assignment.value_reference;
    Ok(match &assignment.value {
        Value::Real(value) => instance.set_real(reference, *value),
        Value::Integer(value) => instance.set_integer(reference, *value),
        Value::Boolean(value) => instance.set_boolean(reference, *value),
        Value::String(value) => {
            let text = std::ffi::CString::new(value.as_str()).map_err(|_| FmuError::BadValue {
                name: assignment.name.clone(),
                reason: "the text contains a NUL character".into(),
            })?;
            instance.set_string(reference, &text)
        }
    })
}

/// A value to set, type-checked against the model description.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// `NAME=VALUE`, checked: the variable exists, may be set, the value has its type and lies
/// within its declared `min`/`max`.
#[derive(Debug, Clone, PartialEq)]
pub struct Assignment {
    pub name: String,
    pub value_reference: u32,
    pub value: Value,
}

impl Assignment {
    /// Parses `NAME=VALUE` against the model.
    pub fn parse(info: &ModelInfo, text: &str) -> Result<Assignment, FmuError> {
        let (name, value) = text.split_once('=').ok_or_else(|| {
            FmuError::Settings(format!("\"{text}\" is not of the form NAME=VALUE"))
        })?;
        Assignment::new(info, name.trim(), value.trim())
    }

    /// Parses every `NAME=VALUE` of `texts` against the model (the `--set` options).
    pub fn parse_all(
        info: &ModelInfo,
        texts: &[impl AsRef<str>],
    ) -> Result<Vec<Assignment>, FmuError> {
        texts
            .iter()
            .map(|text| Assignment::parse(info, text.as_ref()))
            .collect()
    }

    pub fn new(info: &ModelInfo, name: &str, value: &str) -> Result<Assignment, FmuError> {
        let variable = find_variable(info, name)?;
        Assignment::for_variable(variable, value)
    }

    /// A numeric value for a variable, as the optimiser and the studies set it (a whole
    /// number for Integer and Enumeration variables).
    pub fn real(info: &ModelInfo, name: &str, value: f64) -> Result<Assignment, FmuError> {
        let variable = find_variable(info, name)?;
        let text = match variable.value_type {
            ValueType::Integer | ValueType::Enumeration
                if value.fract() == 0.0 && value.abs() < 2.1e9 =>
            {
                format!("{}", value as i64)
            }
            _ => format!("{value:?}"),
        };
        Assignment::for_variable(variable, &text)
    }

    fn for_variable(variable: &VariableInfo, value: &str) -> Result<Assignment, FmuError> {
        let bad = |reason: String| FmuError::BadValue {
            name: variable.name.clone(),
            reason,
        };
        if !variable.is_settable() {
            return Err(bad(format!(
                "it is an {} variable; only parameters and inputs can be set",
                variable.causality
            )));
        }
        let parsed = match variable.value_type {
            ValueType::Real => {
                let number: f64 = value
                    .parse()
                    .map_err(|_| bad(format!("\"{value}\" is not a real number")))?;
                if !number.is_finite() {
                    return Err(bad(format!("{value} is not finite")));
                }
                Value::Real(number)
            }
            ValueType::Integer => {
                let number: i32 = value
                    .parse()
                    .map_err(|_| bad(format!("\"{value}\" is not a 32-bit integer")))?;
                Value::Integer(number)
            }
            ValueType::Enumeration => {
                let by_name = variable
                    .items
                    .iter()
                    .find(|(name, _)| name == value)
                    .map(|(_, number)| *number);
                let number = match by_name {
                    Some(number) => number,
                    None => value.parse().map_err(|_| {
                        bad(format!("\"{value}\" is not one of {}", item_list(variable)))
                    })?,
                };
                if !variable.items.is_empty()
                    && !variable.items.iter().any(|(_, item)| *item == number)
                {
                    return Err(bad(format!(
                        "{number} is not one of {}",
                        item_list(variable)
                    )));
                }
                Value::Integer(number)
            }
            ValueType::Boolean => match value {
                "true" | "1" => Value::Boolean(true),
                "false" | "0" => Value::Boolean(false),
                _ => {
                    return Err(bad(format!(
                        "\"{value}\" is not a Boolean (true, false, 1 or 0)"
                    )))
                }
            },
            ValueType::String => Value::String(value.to_string()),
        };
        let numeric = match parsed {
            Value::Real(number) => Some(number),
            Value::Integer(number) => Some(f64::from(number)),
            _ => None,
        };
        if let Some(number) = numeric {
            if let Some(min) = variable.min {
                if number < min {
                    return Err(bad(format!("{value} is below its minimum {min}")));
                }
            }
            if let Some(max) = variable.max {
                if number > max {
                    return Err(bad(format!("{value} is above its maximum {max}")));
                }
            }
        }
        Ok(Assignment {
            name: variable.name.clone(),
            value_reference: variable.value_reference,
            value: parsed,
        })
    }
}

fn item_list(variable: &VariableInfo) -> String {
    variable
        .items
        .iter()
        .map(|(name, value)| format!("{name} ({value})"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The variable of this name, or an error with the names it may have meant.
pub fn find_variable<'a>(info: &'a ModelInfo, name: &str) -> Result<&'a VariableInfo, FmuError> {
    info.variable(name).ok_or_else(|| {
        let similar = info.similar_names(name);
        FmuError::UnknownVariable {
            name: name.to_string(),
            hint: if similar.is_empty() {
                format!(
                    " in {}: `harness info` lists the variables",
                    info.model_name
                )
            } else {
                format!(
                    " in {} (did you mean {}?)",
                    info.model_name,
                    similar.join(", ")
                )
            },
        }
    })
}
