//! Bounded optimisation variables and their command-line form `NAME=LO:HI`.

use serde::Serialize;
use std::str::FromStr;

use super::error::ConfigError;

/// A real variable with a name and finite bounds `lower < upper` (both inclusive).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Variable {
    name: String,
    lower: f64,
    upper: f64,
}

impl Variable {
    /// A variable `name` ranging over `[lower, upper]`.
    ///
    /// Errors if the name is empty, a bound or the width is not finite, or `lower >= upper`.
    pub fn new(name: impl Into<String>, lower: f64, upper: f64) -> Result<Self, ConfigError> {
        let name = name.into();
        if name.is_empty() {
            return Err(ConfigError::EmptyName);
        }
        if !(lower.is_finite() && upper.is_finite() && (upper - lower).is_finite()) {
            return Err(ConfigError::NonFiniteBound { name, lower, upper });
        }
        if lower >= upper {
            return Err(ConfigError::EmptyRange { name, lower, upper });
        }
        Ok(Self { name, lower, upper })
    }

    /// The variable's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The lower bound.
    pub fn lower(&self) -> f64 {
        self.lower
    }

    /// The upper bound.
    pub fn upper(&self) -> f64 {
        self.upper
    }

    /// `upper − lower`.
    pub fn width(&self) -> f64 {
        self.upper - self.lower
    }

    /// `value` limited to the bounds.
    pub fn clamp(&self, value: f64) -> f64 {
        value.clamp(self.lower, self.upper)
    }

    /// Whether `lower <= value <= upper`.
    pub fn contains(&self, value: f64) -> bool {
        (self.lower..=self.upper).contains(&value)
    }
}

/// Reads the command-line form `NAME=LO:HI`, e.g. `mass=40:80` or `c = 1e2 : 5e3`
/// (whitespace around the parts is ignored).
///
/// Errors name the text as given.
pub fn parse_variable(text: &str) -> Result<Variable, ConfigError> {
    let malformed = |problem: String| ConfigError::Malformed {
        text: text.to_string(),
        problem,
    };
    let (name, range) = text
        .split_once('=')
        .ok_or_else(|| malformed("no `=` between name and range".into()))?;
    let (lower, upper) = range
        .split_once(':')
        .ok_or_else(|| malformed("no `:` between lower and upper bound".into()))?;
    let name = name.trim();
    if name.is_empty() {
        return Err(malformed("the name is empty".into()));
    }
    let number = |part: &str, which: &str| {
        part.trim()
            .parse::<f64>()
            .map_err(|_| malformed(format!("{which} bound `{}` is not a number", part.trim())))
    };
    let lower = number(lower, "lower")?;
    let upper = number(upper, "upper")?;
    Variable::new(name, lower, upper).map_err(|error| malformed(error.to_string()))
}

impl FromStr for Variable {
    type Err = ConfigError;

    /// See [`parse_variable`].
    fn from_str(text: &str) -> Result<Self, Self::Err> {
        parse_variable(text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_command_line_form() {
        let v = parse_variable("mass=40:80").unwrap();
        assert_eq!((v.name(), v.lower(), v.upper()), ("mass", 40.0, 80.0));
        let v: Variable = " c_seat = -1.5e3 : 2e3 ".parse().unwrap();
        assert_eq!(
            (v.name(), v.lower(), v.upper()),
            ("c_seat", -1500.0, 2000.0)
        );
    }

    #[test]
    fn parse_errors_name_the_text() {
        for (text, fragment) in [
            ("mass", "no `=`"),
            ("mass=40", "no `:`"),
            ("=40:80", "name is empty"),
            ("mass=forty:80", "lower bound `forty`"),
            ("mass=40:", "upper bound ``"),
            ("mass=80:40", "must be below"),
            ("mass=40:inf", "must be finite"),
        ] {
            let error = parse_variable(text).unwrap_err();
            let message = error.to_string();
            assert!(
                matches!(&error, ConfigError::Malformed { text: t, .. } if t == text),
                "{text}: {error:?}"
            );
            assert!(message.contains(text), "{message}");
            assert!(message.contains(fragment), "{message}");
        }
    }

    #[test]
    fn new_validates_bounds() {
        assert_eq!(Variable::new("", 0.0, 1.0), Err(ConfigError::EmptyName));
        assert!(matches!(
            Variable::new("x", 1.0, 1.0),
            Err(ConfigError::EmptyRange { .. })
        ));
        assert!(matches!(
            Variable::new("x", 2.0, 1.0),
            Err(ConfigError::EmptyRange { .. })
        ));
        assert!(matches!(
            Variable::new("x", f64::NAN, 1.0),
            Err(ConfigError::NonFiniteBound { .. })
        ));
        assert!(matches!(
            Variable::new("x", -f64::MAX, f64::MAX),
            Err(ConfigError::NonFiniteBound { .. })
        ));
        let v = Variable::new("x", -1.0, 3.0).unwrap();
        assert_eq!(v.width(), 4.0);
        assert_eq!(v.clamp(7.0), 3.0);
        assert!(v.contains(-1.0) && v.contains(3.0) && !v.contains(3.1));
    }
}
