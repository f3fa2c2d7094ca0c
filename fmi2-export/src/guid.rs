//! A model description's GUID, derived from its variable table: a name-based UUID
//! (version 5) of a canonical text of the variables, so that the GUID changes whenever the
//! interface does and stays the same while it does not.

use std::fmt::Write;

use uuid::Uuid;

use crate::variable::{Enumeration, Quantity, Variable, VariableType};

/// The GUID of a variable table (indexed by value reference) with its enumerations, in the
/// model's `namespace`, as `{xxxxxxxx-xxxx-...}`.
pub fn guid_of<Q: Quantity>(
    namespace: u128,
    variables: &[Variable<Q>],
    enumerations: &[Enumeration],
) -> String {
    Uuid::new_v5(
        &Uuid::from_u128(namespace),
        canonical_text(variables, enumerations).as_bytes(),
    )
    .braced()
    .to_string()
}

/// One line per variable with what an importer relies on: value reference, name, causality,
/// variability, type (with the items of an enumeration), unit, start and bounds. The
/// descriptions are left out: they document the interface but are not part of it.
fn canonical_text<Q: Quantity>(variables: &[Variable<Q>], enumerations: &[Enumeration]) -> String {
    let mut text = String::new();
    for (value_reference, variable) in variables.iter().enumerate() {
        let optional = |value: Option<f64>| value.map_or(String::new(), |value| value.to_string());
        // Writing to a String cannot fail.
        let _ = write!(
            text,
            "{value_reference}\t{}\t{}\t{}\t{}\t{}\t{}\t{}",
            variable.name,
            variable.causality.as_str(),
            variable.variability.as_str(),
            type_text(variable.variable_type, enumerations),
            variable.unit.unwrap_or(""),
            optional(variable.start()),
            optional(variable.min()),
        );
        // The upper bound entered the text with the first model that declares one, so that
        // the GUIDs of tables without any stayed as they were.
        if let Some(max) = variable.max() {
            let _ = write!(text, "\t{max}");
        }
        text.push('\n');
    }
    text
}

fn type_text(variable_type: VariableType, enumerations: &[Enumeration]) -> String {
    match variable_type {
        VariableType::Real => "Real".into(),
        VariableType::Integer => "Integer".into(),
        VariableType::Enumeration(declared) => {
            let items = enumerations
                .iter()
                .find(|enumeration| enumeration.name == declared)
                .map_or(&[][..], |enumeration| enumeration.items);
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
    use crate::variable::{Causality, Variability};

    #[derive(Debug, Clone, Copy, PartialEq)]
    struct Plain;
    impl Quantity for Plain {}

    fn table() -> Vec<Variable<Plain>> {
        ["a", "b", "c"]
            .into_iter()
            .map(|name| Variable {
                name,
                quantity: Plain,
                variable_type: VariableType::Real,
                causality: Causality::Parameter,
                variability: Variability::Tunable,
                unit: Some("m"),
                description: "a length",
            })
            .collect()
    }

    #[test]
    fn the_guid_is_a_braced_version_5_uuid() {
        let guid = guid_of(7, &table(), &[]);
        assert_eq!(guid.len(), 38, "{guid}");
        let uuid = Uuid::parse_str(&guid[1..37]).unwrap();
        assert_eq!(uuid.get_version_num(), 5);
        assert_eq!(guid, uuid.braced().to_string());
    }

    #[test]
    fn the_guid_changes_with_any_variable_entry_but_not_with_descriptions() {
        let original = guid_of(7, &table(), &[]);
        assert_ne!(guid_of(8, &table(), &[]), original, "the namespace counts");
        let changes: [fn(&mut Variable<Plain>); 5] = [
            |variable| variable.name = "renamed",
            |variable| variable.variability = Variability::Fixed,
            |variable| variable.causality = Causality::Input,
            |variable| variable.unit = Some("kg"),
            |variable| variable.variable_type = VariableType::Integer,
        ];
        for change in changes {
            let mut variables = table();
            change(&mut variables[1]);
            assert_ne!(guid_of(7, &variables, &[]), original);
        }
        let mut variables = table();
        variables.swap(0, 1);
        assert_ne!(
            guid_of(7, &variables, &[]),
            original,
            "value references count"
        );
        variables = table();
        variables.pop();
        assert_ne!(
            guid_of(7, &variables, &[]),
            original,
            "a variable less counts"
        );
        variables = table();
        variables[1].description = "Another description";
        assert_eq!(guid_of(7, &variables, &[]), original);
    }
}
