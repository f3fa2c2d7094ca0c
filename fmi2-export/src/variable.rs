//! A model's variable table: one row per FMI variable, indexed by value reference. The
//! model description, its GUID and the checks of every get and set are derived from it.

/// The FMI causality of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Independent,
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Independent => "independent",
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

/// The FMI variability of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// The FMI type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VariableType {
    Real,
    Integer,
    /// An Enumeration of the named type of the model's enumerations (read and written as
    /// Integer).
    Enumeration(&'static str),
}

impl VariableType {
    /// Whether a value of this type is read and written through `call_type` (fmi2GetReal is
    /// Real; fmi2GetInteger serves Integer and Enumeration).
    pub fn is_accessed_as(self, call_type: VariableType) -> bool {
        match call_type {
            VariableType::Real => self == VariableType::Real,
            _ => matches!(self, VariableType::Integer | VariableType::Enumeration(_)),
        }
    }

    /// The element name in the model description.
    pub fn element_name(self) -> &'static str {
        match self {
            VariableType::Real => "Real",
            VariableType::Integer => "Integer",
            VariableType::Enumeration(_) => "Enumeration",
        }
    }
}

/// One item of an enumeration type: name, value, description.
pub type EnumerationItem = (&'static str, i32, &'static str);

/// An enumeration type of the model description.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Enumeration {
    pub name: &'static str,
    pub description: &'static str,
    pub items: &'static [EnumerationItem],
}

/// What a variable stands for in its model: the model's own key, which also gives the
/// declared start value and bounds.
pub trait Quantity: Copy + std::fmt::Debug + 'static {
    /// The start value, if the variable declares one.
    fn start(&self) -> Option<f64> {
        None
    }
    /// The declared lower bound.
    fn min(&self) -> Option<f64> {
        None
    }
    /// The declared upper bound.
    fn max(&self) -> Option<f64> {
        None
    }
    /// For an output: whether its value depends directly on the model's inputs at the same
    /// instant (direct feedthrough), as the model structure declares.
    fn depends_on_inputs(&self) -> bool {
        true
    }
}

/// One row of a variable table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable<Q> {
    pub name: &'static str,
    pub quantity: Q,
    pub variable_type: VariableType,
    pub causality: Causality,
    pub variability: Variability,
    /// The unit, as declared in the model description's unit definitions.
    pub unit: Option<&'static str>,
    pub description: &'static str,
}

impl<Q: Quantity> Variable<Q> {
    pub fn start(&self) -> Option<f64> {
        self.quantity.start()
    }
    pub fn min(&self) -> Option<f64> {
        self.quantity.min()
    }
    pub fn max(&self) -> Option<f64> {
        self.quantity.max()
    }

    /// The `initial` attribute the model description gives it, if any.
    pub fn initial(&self) -> Option<&'static str> {
        match self.causality {
            Causality::Parameter => Some("exact"),
            Causality::CalculatedParameter => Some("calculated"),
            _ => None,
        }
    }

    /// Whether `fmi2SetReal`/`fmi2SetInteger` may write it.
    pub fn is_settable(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }
}

/// The variable of `value_reference` in `table` (indexed by value reference).
pub fn by_value_reference<Q>(table: &[Variable<Q>], value_reference: u32) -> Option<&Variable<Q>> {
    table.get(value_reference as usize)
}

/// The variable called `name` in `table`, with its value reference.
pub fn by_name<'a, Q>(table: &'a [Variable<Q>], name: &str) -> Option<(u32, &'a Variable<Q>)> {
    table
        .iter()
        .enumerate()
        .find(|(_, variable)| variable.name == name)
        .map(|(index, variable)| (index as u32, variable))
}

/// The table as Markdown, for a README.
pub fn markdown_table<Q: Quantity>(table: &[Variable<Q>]) -> String {
    let mut text = String::from(
        "| value reference | name | type | causality | variability | unit | start | description |\n\
         |---|---|---|---|---|---|---|---|\n",
    );
    for (value_reference, variable) in table.iter().enumerate() {
        let start = variable
            .start()
            .map_or(String::new(), |start| format!("{start}"));
        let type_name = match variable.variable_type {
            VariableType::Enumeration(name) => format!("Enumeration {name}"),
            other => format!("{other:?}"),
        };
        text.push_str(&format!(
            "| {value_reference} | `{}` | {type_name} | {} | {} | {} | {start} | {} |\n",
            variable.name,
            variable.causality.as_str(),
            variable.variability.as_str(),
            variable.unit.unwrap_or(""),
            variable.description
        ));
    }
    text
}
