//! The GUID of the model description: the export layer's name-based UUID of the variable
//! table, so that the GUID changes whenever the interface does and stays the same while it
//! does not.

use std::sync::OnceLock;

use crate::model_description::INFO;

/// Identifies this model description; `fmi2Instantiate` refuses any other.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| {
        fmi2_export::guid::guid_of(INFO.guid_namespace, INFO.variables, INFO.enumerations)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::{Variability, VariableType, ENUMERATIONS};
    use uuid::Uuid;

    fn guid_of(variables: &[crate::variables::Variable]) -> String {
        fmi2_export::guid::guid_of(
            crate::model_description::INFO.guid_namespace,
            variables,
            ENUMERATIONS,
        )
    }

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
        let original = guid_of(&crate::variables::VARIABLES);
        assert_eq!(original, guid());
        let changes: [fn(&mut crate::variables::Variable); 4] = [
            |variable| variable.name = "k2_renamed",
            |variable| variable.variability = Variability::Fixed,
            |variable| variable.unit = Some("kg"),
            |variable| variable.variable_type = VariableType::Integer,
        ];
        let stiffness = crate::model::ParameterId::SeatStiffness.value_reference() as usize;
        for change in changes {
            let mut variables = crate::variables::VARIABLES.to_vec();
            change(&mut variables[stiffness]);
            assert_ne!(guid_of(&variables), original);
        }
        let mut variables = crate::variables::VARIABLES.to_vec();
        variables.swap(1, 2);
        assert_ne!(guid_of(&variables), original, "value references count");
        variables = crate::variables::VARIABLES.to_vec();
        variables.pop();
        assert_ne!(guid_of(&variables), original, "a variable less counts");
        variables = crate::variables::VARIABLES.to_vec();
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
