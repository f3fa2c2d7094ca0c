//! Standalone SSP parameter files (`.ssv`): read for `--params`, written by `calibrate`.

use std::path::Path;

use super::document::{parse_parameter_file, Parameter, SspError};
use crate::fmu::ArchiveLimits;

/// Reads the parameter file at `path` within `limits` (those of SSP text files), as a
/// system's parameter files are read.
pub fn read_parameter_file(
    path: &Path,
    limits: &ArchiveLimits,
) -> Result<Vec<Parameter>, SspError> {
    let text = super::package::read_text(path, limits)?;
    parse_parameter_file(path, &text, super::package::system_limits(limits))
}

/// One value to write: a real with its unit (SI base-unit exponents kg, m, s, when known),
/// or an integer.
#[derive(Debug, Clone, PartialEq)]
pub enum WrittenValue {
    Real {
        value: f64,
        unit: Option<(String, [i32; 3])>,
    },
    Integer(i64),
}

/// An `ssv:ParameterSet` named `name` holding `parameters`, with an `ssv:Units` entry for
/// each unit used; `description` goes into an XML comment at the top.
pub fn parameter_set_text(
    name: &str,
    description: &str,
    parameters: &[(String, WrittenValue)],
) -> String {
    let escape = |text: &str| {
        text.replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
            .replace('"', "&quot;")
    };
    let mut text = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    text.push_str(&format!(
        "<!-- {} -->\n",
        escape(description).replace("--", "- -")
    ));
    text.push_str(&format!(
        "<ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" version=\"1.0\" name=\"{}\">\n  <ssv:Parameters>\n",
        escape(name)
    ));
    let mut units: Vec<(String, [i32; 3])> = Vec::new();
    for (parameter, value) in parameters {
        let typed = match value {
            WrittenValue::Real { value, unit } => match unit {
                Some((unit_name, exponents)) => {
                    if !units.iter().any(|(known, _)| known == unit_name) {
                        units.push((unit_name.clone(), *exponents));
                    }
                    format!(
                        "<ssv:Real value=\"{value:?}\" unit=\"{}\"/>",
                        escape(unit_name)
                    )
                }
                None => format!("<ssv:Real value=\"{value:?}\"/>"),
            },
            WrittenValue::Integer(value) => format!("<ssv:Integer value=\"{value}\"/>"),
        };
        text.push_str(&format!(
            "    <ssv:Parameter name=\"{}\">{typed}</ssv:Parameter>\n",
            escape(parameter)
        ));
    }
    text.push_str("  </ssv:Parameters>\n");
    if !units.is_empty() {
        text.push_str("  <ssv:Units>\n");
        for (unit, [kg, m, s]) in &units {
            let mut exponents = String::new();
            for (base, exponent) in [("kg", kg), ("m", m), ("s", s)] {
                if *exponent != 0 {
                    exponents.push_str(&format!(" {base}=\"{exponent}\""));
                }
            }
            text.push_str(&format!(
                "    <ssc:Unit name=\"{}\"><ssc:BaseUnit{exponents}/></ssc:Unit>\n",
                escape(unit)
            ));
        }
        text.push_str("  </ssv:Units>\n");
    }
    text.push_str("</ssv:ParameterSet>\n");
    text
}

/// The SI base-unit exponents (kg, m, s) of the common mechanical units, as FMI writes
/// them (`N.s/m`, `kg.m2`); `None` for another.
pub fn base_unit_exponents(unit: &str) -> Option<[i32; 3]> {
    Some(match unit {
        "kg" => [1, 0, 0],
        "m" => [0, 1, 0],
        "m/s" => [0, 1, -1],
        "m/s2" => [0, 1, -2],
        "s" => [0, 0, 1],
        "N" => [1, 1, -2],
        "N/m" => [1, 0, -2],
        "N.s/m" => [1, 0, -1],
        "kg.m2" => [1, 2, 0],
        "m3" => [0, 3, 0],
        "1" => [0, 0, 0],
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cosim::ssp::document::ParameterValue;

    #[test]
    fn a_written_parameter_set_reads_back() {
        let text = parameter_set_text(
            "fitted",
            "made by a test -- with dashes",
            &[
                (
                    "stiffness".into(),
                    WrittenValue::Real {
                        value: 12_345.678_9,
                        unit: Some(("N/m".into(), [1, 0, -2])),
                    },
                ),
                ("variant".into(), WrittenValue::Integer(3)),
                (
                    "gain".into(),
                    WrittenValue::Real {
                        value: 0.1,
                        unit: None,
                    },
                ),
            ],
        );
        let folder = tempfile::tempdir().unwrap();
        let path = folder.path().join("fitted.ssv");
        std::fs::write(&path, &text).unwrap();
        let parameters = read_parameter_file(&path, &ArchiveLimits::default()).unwrap();
        let values: Vec<(String, ParameterValue)> = parameters
            .into_iter()
            .map(|parameter| (parameter.name, parameter.value))
            .collect();
        assert_eq!(
            values,
            vec![
                ("stiffness".into(), ParameterValue::Real(12_345.678_9)),
                ("variant".into(), ParameterValue::Integer(3)),
                ("gain".into(), ParameterValue::Real(0.1)),
            ]
        );
    }
}
