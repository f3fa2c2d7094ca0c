//! One FMI 2.0 Co-Simulation instance, called through the library's functions with the
//! harness's own callbacks.
//!
//! * Every status value is mapped: one outside the standard's six is an error of the call
//!   that returned it, never a panic.
//! * The logger (`logger.c`) formats each message once and safely, then hands the text to
//!   this instance's [`LogBook`] through the environment pointer the FMU passes back: there
//!   is no process-wide logger state, and a message with a NULL name, a NULL category or an
//!   unknown status is shown, not trusted. Variable references `#r12#` in a message are
//!   replaced by the variable's name and `##` by `#`, as FMI 2.0 (section 2.1.5) asks of an
//!   importer.
//! * After a call returns fmi2Fatal nothing is called again, `fmi2FreeInstance` included
//!   (the standard forbids it); the instance and its callbacks are then left allocated.

use super::watchdog::{Call, CallSlot};
use std::collections::HashMap;
use std::ffi::{c_char, c_void, CStr, CString};
use std::mem::ManuallyDrop;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Mutex;

use fmi::fmi2::binding;

use super::description::{ModelInfo, ValueType};
use super::library::Functions;
use super::stepping::StepOutcome;

/// What a call returned, when it was not OK or Warning.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fault {
    Discard,
    Error,
    Fatal,
    /// fmi2Pending, which only an asynchronous fmi2DoStep may return (this master never asks
    /// for one).
    Pending,
    /// A value outside the standard's statuses.
    Invalid(u32),
}

impl std::fmt::Display for Fault {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Fault::Discard => formatter.write_str("fmi2Discard"),
            Fault::Error => formatter.write_str("fmi2Error"),
            Fault::Fatal => formatter.write_str("fmi2Fatal"),
            Fault::Pending => formatter.write_str("fmi2Pending"),
            Fault::Invalid(value) => write!(formatter, "the invalid status {value}"),
        }
    }
}

fn check(status: binding::fmi2Status) -> Result<(), Fault> {
    match status {
        binding::fmi2Status_fmi2OK | binding::fmi2Status_fmi2Warning => Ok(()),
        binding::fmi2Status_fmi2Discard => Err(Fault::Discard),
        binding::fmi2Status_fmi2Error => Err(Fault::Error),
        binding::fmi2Status_fmi2Fatal => Err(Fault::Fatal),
        binding::fmi2Status_fmi2Pending => Err(Fault::Pending),
        other => Err(Fault::Invalid(other)),
    }
}

/// The most warnings a log book keeps between takes.
const MAX_WARNINGS: usize = 20;

/// What one instance's logger has received.
pub(crate) struct LogBook {
    /// The last message logged with status Error or Fatal (or an unknown status).
    last_error: Mutex<Option<String>>,
    /// The messages logged with status Warning since they were last taken, each once, at
    /// most [`MAX_WARNINGS`] of them.
    warnings: Mutex<Vec<String>>,
    /// Whether warnings and errors are also printed to standard error.
    echo: bool,
    /// Variable names by type letter (`r`, `i`, `b`, `s`) and value reference.
    names: HashMap<(char, u32), String>,
}

impl LogBook {
    fn new(info: &ModelInfo, echo: bool) -> LogBook {
        let names = info
            .variables
            .iter()
            .map(|variable| {
                let letter = match variable.value_type {
                    ValueType::Real => 'r',
                    ValueType::Integer | ValueType::Enumeration => 'i',
                    ValueType::Boolean => 'b',
                    ValueType::String => 's',
                };
                ((letter, variable.value_reference), variable.name.clone())
            })
            .collect();
        LogBook {
            last_error: Mutex::new(None),
            warnings: Mutex::new(Vec::new()),
            echo,
            names,
        }
    }

    fn receive(
        &self,
        instance_name: Option<&str>,
        status: u32,
        category: Option<&str>,
        text: &str,
    ) {
        let text = self.expand_references(text);
        let level = match status {
            binding::fmi2Status_fmi2OK => "info",
            binding::fmi2Status_fmi2Warning => "warning",
            binding::fmi2Status_fmi2Discard => "discard",
            binding::fmi2Status_fmi2Error => "error",
            binding::fmi2Status_fmi2Fatal => "fatal",
            binding::fmi2Status_fmi2Pending => "pending",
            _ => "unknown status",
        };
        let is_error = !matches!(
            status,
            binding::fmi2Status_fmi2OK
                | binding::fmi2Status_fmi2Warning
                | binding::fmi2Status_fmi2Discard
                | binding::fmi2Status_fmi2Pending
        );
        if self.echo && status != binding::fmi2Status_fmi2OK {
            eprintln!(
                "[{}] {level} ({}): {text}",
                instance_name.unwrap_or("(no instance name)"),
                category.unwrap_or("(no category)")
            );
        }
        if status == binding::fmi2Status_fmi2Warning {
            if let Ok(mut warnings) = self.warnings.lock() {
                if warnings.len() < MAX_WARNINGS && !warnings.contains(&text) {
                    warnings.push(text.clone());
                }
            }
        }
        if is_error {
            if let Ok(mut last) = self.last_error.lock() {
                *last = Some(text);
            }
        }
    }

    /// Replaces `#<type><value reference>#` by the variable's name and `##` by `#`.
    fn expand_references(&self, text: &str) -> String {
        let mut out = String::with_capacity(text.len());
        let mut rest = text;
        while let Some(start) = rest.find('#') {
            out.push_str(&rest[..start]);
            let after = &rest[start + 1..];
            if let Some(tail) = after.strip_prefix('#') {
                out.push('#');
                rest = tail;
                continue;
            }
            let reference = after.find('#').and_then(|end| {
                let inner = &after[..end];
                let letter = inner.chars().next()?;
                let value_reference: u32 = inner.get(1..)?.parse().ok()?;
                let name = self.names.get(&(letter, value_reference))?;
                Some((name, end))
            });
            match reference {
                Some((name, end)) => {
                    out.push_str(name);
                    rest = &after[end + 1..];
                }
                None => {
                    out.push('#');
                    rest = after;
                }
            }
        }
        out.push_str(rest);
        out
    }

    fn take_warnings(&self) -> Vec<String> {
        self.warnings
            .lock()
            .map(|mut warnings| std::mem::take(&mut *warnings))
            .unwrap_or_default()
    }

    fn take_last_error(&self) -> Option<String> {
        self.last_error.lock().ok()?.take()
    }
}

/// The text of a C string the FMU passed, if it passed one.
///
/// # Safety
/// `pointer` is NULL or points to a NUL-terminated string (the logger shim guarantees it for
/// the formatted text; the names are the FMU's, trusted as far as the standard requires).
unsafe fn text<'a>(pointer: *const c_char) -> Option<std::borrow::Cow<'a, str>> {
    if pointer.is_null() {
        None
    } else {
        // SAFETY: see the function's contract.
        Some(unsafe { CStr::from_ptr(pointer) }.to_string_lossy())
    }
}

/// Called by the logger shim with the formatted message.
extern "C" fn receive_message(
    context: *mut c_void,
    instance_name: *const c_char,
    status: u32,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if context.is_null() {
            return;
        }
        // SAFETY: the context is the LogBook this instance boxed, alive while the instance
        // is; the strings are NULL or NUL-terminated.
        let book = unsafe { &*(context as *const LogBook) };
        let (name, category, message) =
            unsafe { (text(instance_name), text(category), text(message)) };
        // What the FMU says reaches terminals and reports: no control character (a terminal
        // escape among them) is kept.
        let printable = |text: Option<std::borrow::Cow<'_, str>>| {
            text.map(|text| crate::terminal_text::printable(&text))
        };
        let (name, category, message) = (printable(name), printable(category), printable(message));
        book.receive(
            name.as_deref(),
            status,
            category.as_deref(),
            message.as_deref().unwrap_or("(no message)"),
        );
    }));
}

type Sink = extern "C" fn(*mut c_void, *const c_char, u32, *const c_char, *const c_char);

/// The componentEnvironment handed to the FMU: the layout `logger.c` reads.
#[repr(C)]
struct Environment {
    sink: Sink,
    context: *mut c_void,
}

extern "C" {
    fn harness_fmi2_logger(
        environment: binding::fmi2ComponentEnvironment,
        instance_name: binding::fmi2String,
        status: binding::fmi2Status,
        category: binding::fmi2String,
        message: binding::fmi2String,
        ...
    );
}

/// A live FMI 2.0 Co-Simulation instance.
pub(crate) struct Instance<'a> {
    /// The call in progress, for the watchdog.
    watch: std::sync::Arc<CallSlot>,
    functions: &'a Functions,
    component: binding::fmi2Component,
    name: String,
    /// Boxed so their addresses stay fixed while the FMU holds them; dropped only after
    /// `fmi2FreeInstance`, and never after fmi2Fatal (the FMU may still hold them then).
    book: ManuallyDrop<Box<LogBook>>,
    environment: ManuallyDrop<Box<Environment>>,
    callbacks: ManuallyDrop<Box<binding::fmi2CallbackFunctions>>,
    lost: bool,
}

/// Why instantiation failed.
#[derive(Debug)]
pub(crate) struct InstantiationFailed {
    pub reason: String,
}

impl<'a> Instance<'a> {
    /// `fmi2Instantiate` as Co-Simulation, with `resource_location` the `file:` URI of the
    /// unpacked resources folder.
    pub fn new(
        functions: &'a Functions,
        info: &ModelInfo,
        name: &str,
        resource_location: &str,
        echo: bool,
        fmu: &str,
    ) -> Result<Instance<'a>, InstantiationFailed> {
        let watch = CallSlot::new(fmu, name);
        let failed = |reason: String| InstantiationFailed { reason };
        let c_name =
            CString::new(name).map_err(|_| failed("the instance name has a NUL".into()))?;
        let guid = CString::new(info.guid.as_str())
            .map_err(|_| failed("the GUID has a NUL character".into()))?;
        let location = CString::new(resource_location)
            .map_err(|_| failed("the resource location has a NUL character".into()))?;
        let book = Box::new(LogBook::new(info, echo));
        let mut environment = Box::new(Environment {
            sink: receive_message,
            context: &*book as *const LogBook as *mut c_void,
        });
        let callbacks = Box::new(binding::fmi2CallbackFunctions {
            logger: Some(harness_fmi2_logger),
            allocateMemory: Some(libc::calloc),
            freeMemory: Some(libc::free),
            stepFinished: None,
            componentEnvironment: &mut *environment as *mut Environment as *mut c_void,
        });
        // SAFETY: every pointer is valid for the call; the callbacks, environment and log
        // book are boxed and outlive the instance.
        watch.enter(Call::Instantiate);
        let component = unsafe {
            (functions.instantiate)(
                c_name.as_ptr(),
                binding::fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                location.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        watch.leave();
        if component.is_null() {
            let reason = book
                .take_last_error()
                .unwrap_or_else(|| "fmi2Instantiate returned NULL".into());
            return Err(failed(reason));
        }
        Ok(Instance {
            watch,
            functions,
            component,
            name: name.to_string(),
            book: ManuallyDrop::new(book),
            environment: ManuallyDrop::new(environment),
            callbacks: ManuallyDrop::new(callbacks),
            lost: false,
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// Whether a call returned fmi2Fatal (no call may follow).
    pub fn is_lost(&self) -> bool {
        self.lost
    }

    /// The last error message the FMU logged, if any (taken: the next call starts afresh).
    /// The warnings the FMU logged since they were last taken.
    pub fn take_warnings(&self) -> Vec<String> {
        self.book.take_warnings()
    }

    pub fn take_last_error(&self) -> Option<String> {
        self.book.take_last_error()
    }

    fn call(&mut self, status: binding::fmi2Status) -> Result<(), Fault> {
        self.watch.leave();
        let result = check(status);
        if result == Err(Fault::Fatal) {
            self.lost = true;
        }
        result
    }

    /// The watchdog's slot of this instance: a run sets its deadline there.
    pub fn watch(&self) -> &CallSlot {
        &self.watch
    }

    /// Refuses any call after fmi2Fatal.
    fn usable(&self) -> Result<(), Fault> {
        if self.lost {
            Err(Fault::Fatal)
        } else {
            Ok(())
        }
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Fault> {
        self.usable()?;
        // SAFETY: a live component.
        self.watch.enter(Call::SetupExperiment);
        let status = unsafe {
            (self.functions.setup_experiment)(
                self.component,
                0,
                0.0,
                start,
                i32::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        };
        self.call(status)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), Fault> {
        let function = self.functions.enter_initialization_mode;
        self.call_without_arguments(Call::EnterInitializationMode, function)
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), Fault> {
        let function = self.functions.exit_initialization_mode;
        self.call_without_arguments(Call::ExitInitializationMode, function)
    }

    pub fn terminate(&mut self) -> Result<(), Fault> {
        self.call_without_arguments(Call::Terminate, self.functions.terminate)
    }

    pub fn reset(&mut self) -> Result<(), Fault> {
        self.call_without_arguments(Call::Reset, self.functions.reset)
    }

    /// A call that takes the component alone.
    fn call_without_arguments(
        &mut self,
        call: Call,
        function: unsafe extern "C" fn(binding::fmi2Component) -> binding::fmi2Status,
    ) -> Result<(), Fault> {
        self.usable()?;
        self.watch.enter(call);
        // SAFETY: a live component.
        let status = unsafe { function(self.component) };
        self.call(status)
    }

    /// `fmi2DoStep`; where it returns fmi2Discard, asks the FMU whether it ended the
    /// simulation (`fmi2Terminated`) and the last time it reached: the standard way an FMU
    /// stops a run early.
    #[inline]
    pub fn step(&mut self, time: f64, step: f64) -> Result<StepOutcome, Fault> {
        match self.do_step(time, step) {
            Ok(()) => Ok(StepOutcome::Completed),
            Err(Fault::Discard) if self.terminated().unwrap_or(false) => {
                let reached = self.last_successful_time().unwrap_or(time);
                Ok(StepOutcome::Ended {
                    reached: reached.max(time),
                })
            }
            Err(fault) => Err(fault),
        }
    }

    pub fn do_step(&mut self, time: f64, step: f64) -> Result<(), Fault> {
        self.usable()?;
        // SAFETY: a live component.
        self.watch.enter(Call::DoStep);
        let status = unsafe { (self.functions.do_step)(self.component, time, step, 1) };
        self.call(status)
    }

    pub fn get_real(&mut self, references: &[u32], values: &mut [f64]) -> Result<(), Fault> {
        self.usable()?;
        let count = references.len().min(values.len());
        // SAFETY: both buffers hold `count` elements.
        self.watch.enter(Call::GetReal);
        let status = unsafe {
            (self.functions.get_real)(
                self.component,
                references.as_ptr(),
                count,
                values.as_mut_ptr(),
            )
        };
        self.call(status)
    }

    pub fn get_integer(&mut self, reference: u32) -> Result<i32, Fault> {
        self.usable()?;
        let mut value = 0;
        // SAFETY: one reference, one value.
        self.watch.enter(Call::GetInteger);
        let status =
            unsafe { (self.functions.get_integer)(self.component, &reference, 1, &mut value) };
        self.call(status).map(|()| value)
    }

    pub fn get_boolean(&mut self, reference: u32) -> Result<bool, Fault> {
        self.usable()?;
        let mut value = 0;
        // SAFETY: one reference, one value.
        self.watch.enter(Call::GetBoolean);
        let status =
            unsafe { (self.functions.get_boolean)(self.component, &reference, 1, &mut value) };
        self.call(status).map(|()| value != 0)
    }

    pub fn set_real(&mut self, reference: u32, value: f64) -> Result<(), Fault> {
        self.usable()?;
        // SAFETY: one reference, one value.
        self.watch.enter(Call::SetReal);
        let status = unsafe { (self.functions.set_real)(self.component, &reference, 1, &value) };
        self.call(status)
    }

    pub fn set_integer(&mut self, reference: u32, value: i32) -> Result<(), Fault> {
        self.usable()?;
        // SAFETY: one reference, one value.
        self.watch.enter(Call::SetInteger);
        let status = unsafe { (self.functions.set_integer)(self.component, &reference, 1, &value) };
        self.call(status)
    }

    pub fn set_boolean(&mut self, reference: u32, value: bool) -> Result<(), Fault> {
        self.usable()?;
        let value = i32::from(value);
        // SAFETY: one reference, one value.
        self.watch.enter(Call::SetBoolean);
        let status = unsafe { (self.functions.set_boolean)(self.component, &reference, 1, &value) };
        self.call(status)
    }

    pub fn set_string(&mut self, reference: u32, value: &CStr) -> Result<(), Fault> {
        self.usable()?;
        let pointer = value.as_ptr();
        // SAFETY: one reference, one NUL-terminated string, alive for the call.
        self.watch.enter(Call::SetString);
        let status =
            unsafe { (self.functions.set_string)(self.component, &reference, 1, &pointer) };
        self.call(status)
    }

    /// After a Discard: whether the FMU ended the simulation (`fmi2Terminated`), if it can
    /// say.
    pub fn terminated(&mut self) -> Option<bool> {
        let function = self.functions.get_boolean_status;
        self.status(function, binding::fmi2StatusKind_fmi2Terminated)
            .map(|value| value != 0)
    }

    /// After the FMU ended the simulation: the last time it reached.
    pub fn last_successful_time(&mut self) -> Option<f64> {
        let function = self.functions.get_real_status;
        self.status(function, binding::fmi2StatusKind_fmi2LastSuccessfulTime)
    }

    /// One status value through `fmi2Get*Status`, if the FMU has the function and answers.
    fn status<T: Default>(
        &mut self,
        function: Option<
            unsafe extern "C" fn(
                binding::fmi2Component,
                binding::fmi2StatusKind,
                *mut T,
            ) -> binding::fmi2Status,
        >,
        kind: binding::fmi2StatusKind,
    ) -> Option<T> {
        let function = function?;
        if self.lost {
            return None;
        }
        let mut value = T::default();
        // SAFETY: a live component and one value.
        self.watch.enter(Call::GetStatus);
        let status = unsafe { function(self.component, kind, &mut value) };
        self.call(status).ok().map(|()| value)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        if self.lost {
            // The standard allows no call after fmi2Fatal: the FMU keeps its memory, and
            // keeps the callbacks it was given, which therefore stay allocated.
            return;
        }
        // SAFETY: a live component, freed once; nothing uses it afterwards. The callbacks
        // are dropped once, after the FMU has let go of them.
        self.watch.enter(Call::FreeInstance);
        unsafe {
            (self.functions.free_instance)(self.component);
            ManuallyDrop::drop(&mut self.callbacks);
            ManuallyDrop::drop(&mut self.environment);
            ManuallyDrop::drop(&mut self.book);
        }
        self.watch.leave();
    }
}

/// A log book knowing no variable names, for the logger's tests.
#[cfg(test)]
impl LogBook {
    fn empty() -> LogBook {
        LogBook {
            last_error: Mutex::new(None),
            warnings: Mutex::new(Vec::new()),
            echo: false,
            names: HashMap::new(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn book() -> LogBook {
        let mut book = LogBook::empty();
        book.names.insert(('r', 12), "body_acceleration".into());
        book
    }

    #[test]
    fn variable_references_are_named_and_hashes_unescaped() {
        let book = book();
        assert_eq!(
            book.expand_references("#r12# is 3 ## of #r99# and #x#"),
            "body_acceleration is 3 # of #r99# and #x#"
        );
        assert_eq!(book.expand_references("trailing #"), "trailing #");
    }

    #[test]
    fn every_status_value_is_mapped() {
        assert_eq!(check(0), Ok(()));
        assert_eq!(check(1), Ok(()));
        assert_eq!(check(2), Err(Fault::Discard));
        assert_eq!(check(4), Err(Fault::Fatal));
        assert_eq!(check(5), Err(Fault::Pending));
        assert_eq!(check(42), Err(Fault::Invalid(42)));
    }

    #[test]
    fn the_logger_formats_once_and_safely() {
        let book = LogBook::empty();
        let mut environment = Environment {
            sink: receive_message,
            context: &book as *const LogBook as *mut c_void,
        };
        let environment_pointer = &mut environment as *mut Environment as *mut c_void;
        let format = CString::new("%s, %d, %.2f, %n%q").unwrap();
        let argument = CString::new("text with %s %n %x").unwrap();
        let mut count = 0i32;
        // SAFETY: arguments match the directives up to %n; %q ends the formatting.
        unsafe {
            harness_fmi2_logger(
                environment_pointer,
                std::ptr::null(),
                binding::fmi2Status_fmi2Error,
                std::ptr::null(),
                format.as_ptr(),
                argument.as_ptr(),
                7i32,
                2.5f64,
                &mut count as *mut i32,
            );
        }
        assert_eq!(count, 0, "%n must not write");
        assert_eq!(
            book.take_last_error().unwrap(),
            "text with %s %n %x, 7, 2.50, %q"
        );
        // A status outside the standard and NULL strings are shown, not trusted.
        unsafe {
            harness_fmi2_logger(
                environment_pointer,
                std::ptr::null(),
                42,
                std::ptr::null(),
                std::ptr::null(),
            );
        }
        assert_eq!(book.take_last_error().unwrap(), "(no message)");
        // A %s whose argument is not a readable pointer.
        let format = CString::new("bad: %s").unwrap();
        unsafe {
            harness_fmi2_logger(
                environment_pointer,
                std::ptr::null(),
                binding::fmi2Status_fmi2Error,
                std::ptr::null(),
                format.as_ptr(),
                16usize as *const c_char,
            );
        }
        let message = book.take_last_error().unwrap();
        if cfg!(target_os = "linux") {
            assert_eq!(message, "bad: (unreadable string)");
        }
    }
}
