//! The GUID of the model description, derived from the variable table: a name-based UUID
//! (version 5) of a canonical text of the variables, so that the GUID changes whenever the
//! interface does and stays the same while it does not.

use std::fmt::Write;
use std::sync::OnceLock;

use uuid::Uuid;

use crate::variables::{Variable, VariableType, ENUMERATIONS, VARIABLES};

/// The namespace of the name-based UUIDs: the GUID the FMU had while it was set by hand.
const NAMESPACE: Uuid = Uuid::from_u128(0x5e2a7c1d_93b4_4f0e_a8d6_2c71f0b9e3a5);

/// Identifies this model description; `fmi2Instantiate` refuses any other.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| guid_of(&VARIABLES))
}

/// The GUID of a variable table (indexed by value reference), as `{xxxxxxxx-xxxx-...}`.
pub fn guid_of(variables: &[Variable]) -> String {
    Uuid::new_v5(&NAMESPACE, canonical_text(variables).as_bytes())
        .braced()
        .to_string()
}

/// One line per variable with what an importer relies on: value reference, name, causality,
/// variability, type (with the items of an enumeration), unit, start and minimum. The
/// descriptions are left out: they document the interface but are not part of it.
fn canonical_text(variables: &[Variable]) -> String {
    let mut text = String::new();
    for (value_reference, variable) in variables.iter().enumerate() {
        let optional = |value: Option<f64>| value.map_or(String::new(), |value| value.to_string());
        // Writing to a String cannot fail.
        let _ = writeln!(
            text,
            "{value_reference}\t{}\t{}\t{}\t{}\t{}\t{}\t{}",
            variable.name,
            variable.causality.as_str(),
            variable.variability.as_str(),
            type_text(variable.variable_type),
            variable.unit.unwrap_or(""),
            optional(variable.start()),
            optional(variable.min()),
        );
    }
    text
}

fn type_text(variable_type: VariableType) -> String {
    match variable_type {
        VariableType::Real => "Real".into(),
        VariableType::Integer => "Integer".into(),
        VariableType::Enumeration(declared) => {
            let items = ENUMERATIONS
                .iter()
                .find(|(name, _, _)| *name == declared)
                .map_or(&[][..], |(_, _, items)| items);
            let items: Vec<String> = items
                .iter()
                .map(|(item, value, _)| format!("{item}={value}"))
                .collect();
            format!("Enumeration {declared}({})", items.join(","))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::Variability;

    #[test]
    fn the_guid_is_a_braced_version_5_uuid() {
        let guid = guid();
        assert_eq!(guid.len(), 38, "{guid}");
        assert!(guid.starts_with('{') && guid.ends_with('}'), "{guid}");
        let uuid = Uuid::parse_str(&guid[1..37]).unwrap();
        assert_eq!(uuid.get_version_num(), 5);
        assert_eq!(guid, uuid.braced().to_string());
        assert!(std::ptr::eq(guid, super::guid()));
    }

    #[test]
    fn the_guid_changes_with_any_variable_entry_but_not_with_descriptions() {
        let original = guid_of(&VARIABLES);
        assert_eq!(original, guid());
        let changes: [fn(&mut Variable); 4] = [
            |variable| variable.name = "k2_renamed",
            |variable| variable.variability = Variability::Fixed,
            |variable| variable.unit = Some("kg"),
            |variable| variable.variable_type = VariableType::Integer,
        ];
        let stiffness = crate::model::ParameterId::SeatStiffness.value_reference() as usize;
        for change in changes {
            let mut variables = VARIABLES.to_vec();
            change(&mut variables[stiffness]);
            assert_ne!(guid_of(&variables), original);
        }
        let mut variables = VARIABLES.to_vec();
        variables.swap(1, 2);
        assert_ne!(guid_of(&variables), original, "value references count");
        variables = VARIABLES.to_vec();
        variables.pop();
        assert_ne!(guid_of(&variables), original, "a variable less counts");
        variables = VARIABLES.to_vec();
        variables[stiffness].description = "Another description";
        assert_eq!(guid_of(&variables), original);
    }

    #[test]
    fn the_committed_model_description_has_this_guid() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription.xml");
        let committed =
            std::fs::read_to_string(&path).expect("modelDescription.xml at the workspace root");
        assert!(
            committed.contains(&format!("guid=\"{}\"", guid())),
            "modelDescription.xml has another GUID than {}: run `cargo xtask model-description`",
            guid()
        );
    }
}
