//! The unit each column of a record was read in, and where that unit came from, so that
//! every output can say it and a unit nobody gave is never silent.

use serde::{Deserialize, Serialize};

/// Where a column's unit came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UnitOrigin {
    /// The header names it: `az [g]`, `az (m/s^2)`.
    Header,
    /// The line under the header holds the units.
    UnitsRow,
    /// `--unit` gave it, the file giving none.
    Flag,
    /// The model description declares it (an FMU's output).
    ModelDescription,
    /// The model description declares no unit for the output: m/s² was assumed.
    NotDeclared,
    /// Nothing gave it: m/s² was assumed.
    Assumed,
}

impl UnitOrigin {
    /// How a sentence says it: "from the units row".
    pub fn describe(self) -> &'static str {
        match self {
            UnitOrigin::Header => "from the header",
            UnitOrigin::UnitsRow => "from the units row",
            UnitOrigin::Flag => "from --unit",
            UnitOrigin::ModelDescription => "from the model description",
            UnitOrigin::NotDeclared => "assumed: the model description declares no unit",
            UnitOrigin::Assumed => "assumed: neither the file nor --unit gives one",
        }
    }
}

/// The unit a column was read in.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ColumnUnit {
    /// As written (`g`, `m/s^2`), or `m/s2` when assumed.
    pub unit: String,
    pub from: UnitOrigin,
}

impl ColumnUnit {
    /// The unit assumed when nothing gives one.
    pub fn assumed() -> ColumnUnit {
        ColumnUnit {
            unit: "m/s2".to_string(),
            from: UnitOrigin::Assumed,
        }
    }

    /// The unit `--unit` gives, else the assumed m/s²: a column whose file says nothing.
    pub fn given_or_assumed(given: Option<&str>) -> ColumnUnit {
        match given {
            Some(unit) => ColumnUnit {
                unit: unit.to_string(),
                from: UnitOrigin::Flag,
            },
            None => ColumnUnit::assumed(),
        }
    }

    /// "g, from the units row".
    pub fn describe(&self) -> String {
        format!("{}, {}", self.unit, self.from.describe())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_unit_says_where_it_came_from() {
        let row = ColumnUnit {
            unit: "g".into(),
            from: UnitOrigin::UnitsRow,
        };
        assert_eq!(row.describe(), "g, from the units row");
        assert_eq!(
            ColumnUnit::assumed().describe(),
            "m/s2, assumed: neither the file nor --unit gives one"
        );
        assert_eq!(
            serde_json::to_string(&row).unwrap(),
            r#"{"unit":"g","from":"units_row"}"#
        );
    }
}
