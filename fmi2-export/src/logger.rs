//! Messages to the importer through its `fmi2CallbackLogger` or `fmi3LogMessageCallback`.
//!
//! The logger is always called with the importer's `componentEnvironment`, our copy of the
//! instance name, a declared category, and the format `"%s"` with the message as its one
//! argument, so that no message text is ever read as a format.

use std::ffi::{c_char, CString};

use crate::fmi3::types::{fmi3InstanceEnvironment, fmi3LogMessageCallback};
use crate::types::{
    fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status, fmi2Status_fmi2Error,
    fmi2Status_fmi2OK, fmi2Status_fmi2Warning,
};

/// The log categories every FMU of this layer declares and uses.
pub const LOG_CATEGORIES: [(&str, &str); 3] = [
    (
        "logStatusError",
        "Errors: refused calls and values, failed steps",
    ),
    ("logStatusWarning", "Warnings"),
    (
        "logCalls",
        "Every call of an FMI function (when debug logging is on)",
    ),
];

/// The categories of [`LOG_CATEGORIES`], by index.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Error = 0,
    Warning = 1,
    Calls = 2,
}

impl Category {
    fn c_name(self) -> &'static [u8] {
        match self {
            Category::Error => b"logStatusError\0",
            Category::Warning => b"logStatusWarning\0",
            Category::Calls => b"logCalls\0",
        }
    }

    fn status(self) -> fmi2Status {
        match self {
            Category::Error => fmi2Status_fmi2Error,
            Category::Warning => fmi2Status_fmi2Warning,
            Category::Calls => fmi2Status_fmi2OK,
        }
    }
}

/// The importer's logger, bound to one instance.
/// The importer's callback: FMI 2.0's takes the instance name and a format, FMI 3.0's the
/// message alone.
#[derive(Debug, Clone, Copy)]
enum Callback {
    Fmi2(fmi2CallbackLogger),
    Fmi3(fmi3LogMessageCallback),
}

#[derive(Debug)]
pub struct Logger {
    callback: Callback,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    /// Whether each category of [`LOG_CATEGORIES`] is passed on.
    enabled: [bool; LOG_CATEGORIES.len()],
}

impl Logger {
    /// Errors and warnings are always reported; calls only with debug logging on.
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: CString,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback: Callback::Fmi2(callback),
            environment,
            instance_name,
            enabled: [true, true, logging_on],
        }
    }

    /// A logger for an FMI 3.0 instance: `callback` with the importer's
    /// `instanceEnvironment`.
    pub fn for_fmi3(
        callback: fmi3LogMessageCallback,
        environment: fmi3InstanceEnvironment,
        instance_name: CString,
        logging_on: bool,
    ) -> Self {
        Logger {
            callback: Callback::Fmi3(callback),
            environment,
            instance_name,
            enabled: [true, true, logging_on],
        }
    }

    /// A logger with no importer behind it, which drops every message (for tests and
    /// tools that drive a model without an importer).
    pub fn without_callback(instance_name: &str) -> Self {
        let name = CString::new(instance_name.replace('\0', " ")).unwrap_or_default();
        Logger::new(None, std::ptr::null_mut(), name, false)
    }

    pub fn instance_name(&self) -> &CString {
        &self.instance_name
    }

    /// `fmi2SetDebugLogging`: with no categories, all of them follow `logging_on`;
    /// otherwise only the named ones do. Unknown names are refused, and nothing changes.
    pub fn set_debug_logging(
        &mut self,
        logging_on: bool,
        categories: &[String],
    ) -> Result<(), String> {
        let mut enabled = self.enabled;
        if categories.is_empty() {
            enabled = [logging_on; LOG_CATEGORIES.len()];
        } else {
            for name in categories {
                let index = LOG_CATEGORIES
                    .iter()
                    .position(|(category, _)| category == name)
                    .ok_or_else(|| {
                        let known: Vec<&str> = LOG_CATEGORIES
                            .iter()
                            .map(|(category, _)| *category)
                            .collect();
                        format!(
                            "unknown log category \"{name}\" (known: {})",
                            known.join(", ")
                        )
                    })?;
                enabled[index] = logging_on;
            }
        }
        self.enabled = enabled;
        Ok(())
    }

    pub fn is_enabled(&self, category: Category) -> bool {
        self.enabled[category as usize]
    }

    pub fn log(&self, category: Category, message: &str) {
        if !self.is_enabled(category) {
            return;
        }
        // A message with an interior NUL is cut there rather than lost.
        let text = message.split('\0').next().unwrap_or_default();
        let Ok(text) = CString::new(text) else {
            return;
        };
        let category_name = category.c_name().as_ptr() as *const c_char;
        match self.callback {
            Callback::Fmi2(Some(callback)) => {
                let format = b"%s\0";
                // SAFETY: the importer gave us this callback for this instance; every
                // pointer passed is a valid NUL-terminated string that outlives the call.
                unsafe {
                    callback(
                        self.environment,
                        self.instance_name.as_ptr(),
                        category.status(),
                        category_name,
                        format.as_ptr() as *const c_char,
                        text.as_ptr(),
                    );
                }
            }
            Callback::Fmi3(Some(callback)) => {
                // SAFETY: as above; FMI 3.0's message is not a format.
                unsafe {
                    callback(
                        self.environment,
                        category.status(),
                        category_name,
                        text.as_ptr(),
                    );
                }
            }
            Callback::Fmi2(None) | Callback::Fmi3(None) => {}
        }
    }
}
