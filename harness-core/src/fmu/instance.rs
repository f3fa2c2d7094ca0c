//! One FMI 2.0 or FMI 3.0 Co-Simulation instance, called through the library's functions
//! with the harness's own callbacks.
//!
//! * Every status value is mapped: one outside the standard's (six in FMI 2.0, five in 3.0)
//!   is an error of the call that returned it, never a panic.
//! * FMI 3.0's logger takes the formatted message, so it is a Rust function
//!   ([`receive_fmi3_message`]) handed this instance's [`LogBook`] as its environment. A value
//!   that does not fit the variable's FMI 3.0 type (an Int8 set to 300) is refused before the
//!   call, with the reason as the error's message.
//! * FMI 3.0 takes the experiment's times in `fmi3EnterInitializationMode`: the master's
//!   setup call keeps them for it. Its `fmi3DoStep` says itself when the FMU ended the
//!   simulation (`terminateSimulation`, `lastSuccessfulTime`).
//! * The logger (`logger.c`) formats each message once and safely, then hands the text to
//!   this instance's [`LogBook`] through the environment pointer the FMU passes back: there
//!   is no process-wide logger state, and a message with a NULL name, a NULL category or an
//!   unknown status is shown, not trusted. Variable references `#r12#` in a message are
//!   replaced by the variable's name and `##` by `#`, as FMI 2.0 (section 2.1.5) asks of an
//!   importer.
//! * After a call returns Fatal nothing is called again, the freeing of the instance included
//!   (both standards forbid it); the instance and its callbacks are then left allocated.

use super::watchdog::{Call, CallSlot};
use std::collections::HashMap;
use std::ffi::{c_char, c_void, CStr, CString};
use std::mem::ManuallyDrop;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::Mutex;

use fmi::fmi2::binding;

use super::description::{Fmi3Type, ModelInfo, ValueType};
use super::fmi3_functions::Fmi3Functions;
use super::library::{Fmi2Functions, Functions};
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

impl Fault {
    /// The status as FMI 3.0 (`fmi3`) or FMI 2.0 names it.
    pub fn describe(self, fmi3: bool) -> String {
        let prefix = if fmi3 { "fmi3" } else { "fmi2" };
        match self {
            Fault::Discard => format!("{prefix}Discard"),
            Fault::Error => format!("{prefix}Error"),
            Fault::Fatal => format!("{prefix}Fatal"),
            Fault::Pending => format!("{prefix}Pending"),
            Fault::Invalid(value) => format!("the invalid status {value}"),
        }
    }
}

impl std::fmt::Display for Fault {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter.write_str(&self.describe(false))
    }
}

/// An FMI 2.0 status (FMI 3.0's five are the same numbers; it has no Pending).
fn check(status: binding::fmi2Status, fmi3: bool) -> Result<(), Fault> {
    match status {
        binding::fmi2Status_fmi2OK | binding::fmi2Status_fmi2Warning => Ok(()),
        binding::fmi2Status_fmi2Discard => Err(Fault::Discard),
        binding::fmi2Status_fmi2Error => Err(Fault::Error),
        binding::fmi2Status_fmi2Fatal => Err(Fault::Fatal),
        binding::fmi2Status_fmi2Pending if !fmi3 => Err(Fault::Pending),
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
    /// Variable names by type letter (`r`, `i`, `b`, `s`) and value reference (FMI 2.0's
    /// `#r12#` in a message; FMI 3.0 defines no such references).
    names: HashMap<(char, u32), String>,
    /// The instance's name, for FMI 3.0, whose logger is not passed it.
    instance_name: Option<String>,
}

impl LogBook {
    fn new(info: &ModelInfo, echo: bool, instance_name: &str) -> LogBook {
        let fmi3 = info.is_fmi3();
        let names = info
            .variables
            .iter()
            .filter(|_| !fmi3)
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
            instance_name: fmi3.then(|| instance_name.to_string()),
        }
    }

    /// Notes an error of the master's own (a value refused before the call) as the message
    /// of the failed call.
    fn note_error(&self, text: String) {
        if let Ok(mut last) = self.last_error.lock() {
            *last = Some(text);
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

/// FMI 3.0's logger: the environment is the instance's [`LogBook`].
unsafe extern "C" fn receive_fmi3_message(
    environment: *mut c_void,
    status: u32,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        if environment.is_null() {
            return;
        }
        // SAFETY: the environment is the LogBook this instance boxed, alive while the
        // instance is; the strings are NULL or NUL-terminated.
        let book = unsafe { &*(environment as *const LogBook) };
        let (category, message) = unsafe { (text(category), text(message)) };
        let printable = |text: Option<std::borrow::Cow<'_, str>>| {
            text.map(|text| crate::terminal_text::printable(&text))
        };
        let (category, message) = (printable(category), printable(message));
        book.receive(
            book.instance_name.clone().as_deref(),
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

/// The functions an instance is called through, and what each version needs kept.
enum Api<'a> {
    Fmi2 {
        functions: &'a Fmi2Functions,
        /// Boxed so their addresses stay fixed while the FMU holds them; dropped only after
        /// `fmi2FreeInstance`, and never after fmi2Fatal (the FMU may still hold them then).
        environment: ManuallyDrop<Box<Environment>>,
        callbacks: ManuallyDrop<Box<binding::fmi2CallbackFunctions>>,
    },
    Fmi3 {
        functions: &'a Fmi3Functions,
        /// The type of each variable by value reference (unique in FMI 3.0).
        types: HashMap<u32, Fmi3Type>,
        /// The experiment's start and stop time, for `fmi3EnterInitializationMode`.
        experiment: (f64, Option<f64>),
    },
}

/// A live FMI 2.0 or FMI 3.0 Co-Simulation instance.
pub(crate) struct Instance<'a> {
    /// The call in progress, for the watchdog.
    watch: std::sync::Arc<CallSlot>,
    api: Api<'a>,
    component: *mut c_void,
    name: String,
    /// Boxed so its address stays fixed while the FMU holds it (the logger's environment);
    /// dropped only after the instance is freed, never after Fatal.
    book: ManuallyDrop<Box<LogBook>>,
    lost: bool,
}

/// Why instantiation failed.
#[derive(Debug)]
pub(crate) struct InstantiationFailed {
    pub reason: String,
}

/// One value of an FMI 3.0 type, read into an `f64`.
macro_rules! get_one {
    ($self:ident, $function:expr, $reference:expr, $type:ty, $convert:expr) => {{
        let mut value: $type = Default::default();
        // SAFETY: a live instance, one reference, one value.
        let status = unsafe { ($function)($self.component, &$reference, 1, &mut value, 1) };
        $self.call(status).map(|()| $convert(value))
    }};
}

/// One value set through an FMI 3.0 function.
macro_rules! set_one {
    ($self:ident, $function:expr, $reference:expr, $value:expr) => {{
        let value = $value;
        // SAFETY: a live instance, one reference, one value alive for the call.
        let status = unsafe { ($function)($self.component, &$reference, 1, &value, 1) };
        $self.call(status)
    }};
}

impl<'a> Instance<'a> {
    /// Instantiates the FMU as Co-Simulation: `fmi2Instantiate` with `resource_location` the
    /// `file:` URI of the unpacked resources folder, or `fmi3InstantiateCoSimulation` with
    /// its path (no event mode, no early return, no intermediate update).
    pub fn new(
        functions: &'a Functions,
        info: &ModelInfo,
        name: &str,
        resource_location: &str,
        echo: bool,
        fmu: &str,
    ) -> Result<Instance<'a>, InstantiationFailed> {
        let watch = CallSlot::new(fmu, name, info.is_fmi3());
        let failed = |reason: String| InstantiationFailed { reason };
        let c_name =
            CString::new(name).map_err(|_| failed("the instance name has a NUL".into()))?;
        let guid = CString::new(info.guid.as_str()).map_err(|_| {
            failed("the GUID (FMI 3.0: the instantiation token) has a NUL character".into())
        })?;
        let location = CString::new(resource_location)
            .map_err(|_| failed("the resource location has a NUL character".into()))?;
        let book = Box::new(LogBook::new(info, echo, name));
        let book_pointer = &*book as *const LogBook as *mut c_void;
        watch.enter(Call::Instantiate);
        let (component, api, function) = match functions {
            Functions::Fmi2(functions) => {
                let mut environment = Box::new(Environment {
                    sink: receive_message,
                    context: book_pointer,
                });
                let callbacks = Box::new(binding::fmi2CallbackFunctions {
                    logger: Some(harness_fmi2_logger),
                    allocateMemory: Some(libc::calloc),
                    freeMemory: Some(libc::free),
                    stepFinished: None,
                    componentEnvironment: &mut *environment as *mut Environment as *mut c_void,
                });
                // SAFETY: every pointer is valid for the call; the callbacks, environment and
                // log book are boxed and outlive the instance.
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
                let api = Api::Fmi2 {
                    functions,
                    environment: ManuallyDrop::new(environment),
                    callbacks: ManuallyDrop::new(callbacks),
                };
                (component, api, "fmi2Instantiate")
            }
            Functions::Fmi3(functions) => {
                // SAFETY: every pointer is valid for the call; the log book is boxed and
                // outlives the instance.
                let component = unsafe {
                    (functions.instantiate_co_simulation)(
                        c_name.as_ptr(),
                        guid.as_ptr(),
                        location.as_ptr(),
                        0,
                        0,
                        0,
                        0,
                        std::ptr::null(),
                        0,
                        book_pointer,
                        Some(receive_fmi3_message),
                        std::ptr::null(),
                    )
                };
                let types = info
                    .variables
                    .iter()
                    .filter_map(|variable| Some((variable.value_reference, variable.fmi3_type?)))
                    .collect();
                let api = Api::Fmi3 {
                    functions,
                    types,
                    experiment: (0.0, None),
                };
                (component, api, "fmi3InstantiateCoSimulation")
            }
        };
        watch.leave();
        if component.is_null() {
            // The FMU did not take the callbacks; they may go.
            if let Api::Fmi2 {
                mut environment,
                mut callbacks,
                ..
            } = api
            {
                // SAFETY: dropped once; the FMU returned no instance that could hold them.
                unsafe {
                    ManuallyDrop::drop(&mut callbacks);
                    ManuallyDrop::drop(&mut environment);
                }
            }
            let reason = book
                .take_last_error()
                .unwrap_or_else(|| format!("{function} returned NULL"));
            return Err(failed(reason));
        }
        Ok(Instance {
            watch,
            api,
            component,
            name: name.to_string(),
            book: ManuallyDrop::new(book),
            lost: false,
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// Whether a call returned Fatal (no call may follow).
    pub fn is_lost(&self) -> bool {
        self.lost
    }

    /// The warnings the FMU logged since they were last taken.
    pub fn take_warnings(&self) -> Vec<String> {
        self.book.take_warnings()
    }

    /// The last error message the FMU logged, if any (taken: the next call starts afresh).
    pub fn take_last_error(&self) -> Option<String> {
        self.book.take_last_error()
    }

    fn is_fmi3(&self) -> bool {
        matches!(self.api, Api::Fmi3 { .. })
    }

    fn call(&mut self, status: binding::fmi2Status) -> Result<(), Fault> {
        self.watch.leave();
        let result = check(status, self.is_fmi3());
        if result == Err(Fault::Fatal) {
            self.lost = true;
        }
        result
    }

    /// The watchdog's slot of this instance: a run sets its deadline there.
    pub fn watch(&self) -> &CallSlot {
        &self.watch
    }

    /// Refuses any call after Fatal.
    fn usable(&self) -> Result<(), Fault> {
        if self.lost {
            Err(Fault::Fatal)
        } else {
            Ok(())
        }
    }

    /// The FMI 3.0 type of the variable `reference`, else `fallback`.
    fn fmi3_type(&self, reference: u32, fallback: Fmi3Type) -> Fmi3Type {
        match &self.api {
            Api::Fmi3 { types, .. } => types.get(&reference).copied().unwrap_or(fallback),
            Api::Fmi2 { .. } => fallback,
        }
    }

    /// `fmi2SetupExperiment`; FMI 3.0 keeps the times for `fmi3EnterInitializationMode`.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Fault> {
        self.usable()?;
        match &mut self.api {
            Api::Fmi2 { functions, .. } => {
                let function = functions.setup_experiment;
                self.watch.enter(Call::SetupExperiment);
                // SAFETY: a live component.
                let status = unsafe {
                    function(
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
            Api::Fmi3 { experiment, .. } => {
                *experiment = (start, stop);
                Ok(())
            }
        }
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), Fault> {
        match &self.api {
            Api::Fmi2 { functions, .. } => {
                let function = functions.enter_initialization_mode;
                self.call_without_arguments(Call::EnterInitializationMode, function)
            }
            Api::Fmi3 {
                functions,
                experiment: (start, stop),
                ..
            } => {
                self.usable()?;
                let (function, start, stop) = (functions.enter_initialization_mode, *start, *stop);
                self.watch.enter(Call::EnterInitializationMode);
                // SAFETY: a live instance.
                let status = unsafe {
                    function(
                        self.component,
                        0,
                        0.0,
                        start,
                        u8::from(stop.is_some()),
                        stop.unwrap_or(0.0),
                    )
                };
                self.call(status)
            }
        }
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), Fault> {
        let function = match &self.api {
            Api::Fmi2 { functions, .. } => functions.exit_initialization_mode,
            Api::Fmi3 { functions, .. } => functions.exit_initialization_mode,
        };
        self.call_without_arguments(Call::ExitInitializationMode, function)
    }

    pub fn terminate(&mut self) -> Result<(), Fault> {
        let function = match &self.api {
            Api::Fmi2 { functions, .. } => functions.terminate,
            Api::Fmi3 { functions, .. } => functions.terminate,
        };
        self.call_without_arguments(Call::Terminate, function)
    }

    pub fn reset(&mut self) -> Result<(), Fault> {
        let function = match &self.api {
            Api::Fmi2 { functions, .. } => functions.reset,
            Api::Fmi3 { functions, .. } => functions.reset,
        };
        self.call_without_arguments(Call::Reset, function)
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

    /// One communication step. FMI 2.0: where `fmi2DoStep` returns fmi2Discard, asks the FMU
    /// whether it ended the simulation (`fmi2Terminated`) and the last time it reached, the
    /// standard way an FMU stops a run early. FMI 3.0: `fmi3DoStep` says both itself.
    #[inline]
    pub fn step(&mut self, time: f64, step: f64) -> Result<StepOutcome, Fault> {
        self.usable()?;
        let function = match &self.api {
            Api::Fmi2 { functions, .. } => functions.do_step,
            Api::Fmi3 { functions, .. } => {
                let function = functions.do_step;
                return self.fmi3_step(function, time, step);
            }
        };
        // SAFETY: a live component.
        self.watch.enter(Call::DoStep);
        let status = unsafe { function(self.component, time, step, 1) };
        match self.call(status) {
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

    /// `fmi3DoStep`, which says itself whether the FMU ended the simulation and where.
    fn fmi3_step(
        &mut self,
        function: super::fmi3_functions::DoStep,
        time: f64,
        step: f64,
    ) -> Result<StepOutcome, Fault> {
        let (mut event, mut terminate, mut early) = (0u8, 0u8, 0u8);
        let mut reached = time;
        self.watch.enter(Call::DoStep);
        // SAFETY: a live instance; the flags are bytes (see `fmi3_functions`).
        let status = unsafe {
            function(
                self.component,
                time,
                step,
                1,
                &mut event,
                &mut terminate,
                &mut early,
                &mut reached,
            )
        };
        let result = self.call(status);
        let ended = terminate != 0 && matches!(result, Ok(()) | Err(Fault::Discard));
        if ended {
            Ok(StepOutcome::Ended {
                reached: if reached.is_finite() {
                    reached.max(time)
                } else {
                    time
                },
            })
        } else {
            result.map(|()| StepOutcome::Completed)
        }
    }

    /// Reals in one call: `fmi2GetReal`, or `fmi3GetFloat64` (every reference a Float64).
    pub fn get_real(&mut self, references: &[u32], values: &mut [f64]) -> Result<(), Fault> {
        self.usable()?;
        let count = references.len().min(values.len());
        self.watch.enter(Call::GetReal);
        // SAFETY: both buffers hold `count` elements.
        let status = match &self.api {
            Api::Fmi2 { functions, .. } => unsafe {
                (functions.get_real)(
                    self.component,
                    references.as_ptr(),
                    count,
                    values.as_mut_ptr(),
                )
            },
            Api::Fmi3 { functions, .. } => unsafe {
                (functions.get_float64)(
                    self.component,
                    references.as_ptr(),
                    count,
                    values.as_mut_ptr(),
                    count,
                )
            },
        };
        self.call(status)
    }

    /// One number of any type (a Boolean as 0 or 1), by the variable's type.
    pub fn get_number(&mut self, reference: u32, value_type: ValueType) -> Result<f64, Fault> {
        self.usable()?;
        let fallback = match value_type {
            ValueType::Real => Fmi3Type::Float64,
            ValueType::Integer => Fmi3Type::Int32,
            ValueType::Enumeration => Fmi3Type::Enumeration,
            ValueType::Boolean => Fmi3Type::Boolean,
            ValueType::String => return Ok(f64::NAN),
        };
        let fmi3_type = self.fmi3_type(reference, fallback);
        let functions = match &self.api {
            Api::Fmi3 { functions, .. } => *functions,
            Api::Fmi2 { .. } => {
                return match value_type {
                    ValueType::Real => {
                        let mut value = [0.0];
                        self.get_real(&[reference], &mut value).map(|()| value[0])
                    }
                    ValueType::Boolean => self
                        .get_boolean(reference)
                        .map(|value| f64::from(u8::from(value))),
                    _ => self.get_integer(reference).map(f64::from),
                }
            }
        };
        self.watch.enter(match fmi3_type {
            Fmi3Type::Float64 | Fmi3Type::Float32 => Call::GetReal,
            Fmi3Type::Boolean => Call::GetBoolean,
            _ => Call::GetInteger,
        });
        match fmi3_type {
            Fmi3Type::Float64 => get_one!(self, functions.get_float64, reference, f64, |v| v),
            Fmi3Type::Float32 => get_one!(self, functions.get_float32, reference, f32, f64::from),
            Fmi3Type::Int8 => get_one!(self, functions.get_int8, reference, i8, f64::from),
            Fmi3Type::UInt8 => get_one!(self, functions.get_uint8, reference, u8, f64::from),
            Fmi3Type::Int16 => get_one!(self, functions.get_int16, reference, i16, f64::from),
            Fmi3Type::UInt16 => get_one!(self, functions.get_uint16, reference, u16, f64::from),
            Fmi3Type::Int32 => get_one!(self, functions.get_int32, reference, i32, f64::from),
            Fmi3Type::UInt32 => get_one!(self, functions.get_uint32, reference, u32, f64::from),
            Fmi3Type::Int64 | Fmi3Type::Enumeration => {
                get_one!(self, functions.get_int64, reference, i64, |v| v as f64)
            }
            Fmi3Type::UInt64 => get_one!(self, functions.get_uint64, reference, u64, |v| v as f64),
            Fmi3Type::Boolean => get_one!(self, functions.get_boolean, reference, u8, |v| {
                f64::from(u8::from(v != 0))
            }),
            Fmi3Type::String => {
                self.watch.leave();
                Ok(f64::NAN)
            }
        }
    }

    /// An FMI 2.0 Integer or Enumeration.
    fn get_integer(&mut self, reference: u32) -> Result<i32, Fault> {
        let Api::Fmi2 { functions, .. } = &self.api else {
            return self
                .get_number(reference, ValueType::Integer)
                .map(|value| value as i32);
        };
        let function = functions.get_integer;
        let mut value = 0;
        // SAFETY: one reference, one value.
        self.watch.enter(Call::GetInteger);
        let status = unsafe { function(self.component, &reference, 1, &mut value) };
        self.call(status).map(|()| value)
    }

    /// An FMI 2.0 Boolean.
    fn get_boolean(&mut self, reference: u32) -> Result<bool, Fault> {
        let Api::Fmi2 { functions, .. } = &self.api else {
            return self
                .get_number(reference, ValueType::Boolean)
                .map(|value| value != 0.0);
        };
        let function = functions.get_boolean;
        let mut value = 0;
        // SAFETY: one reference, one value.
        self.watch.enter(Call::GetBoolean);
        let status = unsafe { function(self.component, &reference, 1, &mut value) };
        self.call(status).map(|()| value != 0)
    }

    pub fn set_real(&mut self, reference: u32, value: f64) -> Result<(), Fault> {
        self.usable()?;
        self.watch.enter(Call::SetReal);
        match &self.api {
            Api::Fmi2 { functions, .. } => {
                let function = functions.set_real;
                // SAFETY: one reference, one value.
                let status = unsafe { function(self.component, &reference, 1, &value) };
                self.call(status)
            }
            Api::Fmi3 { functions, .. } => {
                let functions = *functions;
                if self.fmi3_type(reference, Fmi3Type::Float64) == Fmi3Type::Float32 {
                    set_one!(self, functions.set_float32, reference, value as f32)
                } else {
                    set_one!(self, functions.set_float64, reference, value)
                }
            }
        }
    }

    /// An integer (of any FMI 3.0 integer type, or an enumeration), refused before the call
    /// if the variable's type cannot hold it.
    pub fn set_integer(&mut self, reference: u32, value: i32) -> Result<(), Fault> {
        self.usable()?;
        let functions = match &self.api {
            Api::Fmi2 { functions, .. } => {
                let function = functions.set_integer;
                self.watch.enter(Call::SetInteger);
                // SAFETY: one reference, one value.
                let status = unsafe { function(self.component, &reference, 1, &value) };
                return self.call(status);
            }
            Api::Fmi3 { functions, .. } => *functions,
        };
        let fmi3_type = self.fmi3_type(reference, Fmi3Type::Int32);
        let refuse = |book: &LogBook| {
            book.note_error(format!(
                "the value {value} does not fit the variable's type {fmi3_type:?} (refused \
                 before the call)"
            ));
            Err(Fault::Error)
        };
        macro_rules! fitted {
            ($function:expr, $type:ty) => {
                match <$type>::try_from(value) {
                    Ok(fitted) => {
                        self.watch.enter(Call::SetInteger);
                        set_one!(self, $function, reference, fitted)
                    }
                    Err(_) => refuse(&self.book),
                }
            };
        }
        match fmi3_type {
            Fmi3Type::Int8 => fitted!(functions.set_int8, i8),
            Fmi3Type::UInt8 => fitted!(functions.set_uint8, u8),
            Fmi3Type::Int16 => fitted!(functions.set_int16, i16),
            Fmi3Type::UInt16 => fitted!(functions.set_uint16, u16),
            Fmi3Type::UInt32 => fitted!(functions.set_uint32, u32),
            Fmi3Type::Int64 | Fmi3Type::Enumeration => fitted!(functions.set_int64, i64),
            Fmi3Type::UInt64 => fitted!(functions.set_uint64, u64),
            Fmi3Type::Float64 | Fmi3Type::Float32 => self.set_real(reference, f64::from(value)),
            Fmi3Type::Boolean => self.set_boolean(reference, value != 0),
            _ => fitted!(functions.set_int32, i32),
        }
    }

    pub fn set_boolean(&mut self, reference: u32, value: bool) -> Result<(), Fault> {
        self.usable()?;
        self.watch.enter(Call::SetBoolean);
        match &self.api {
            Api::Fmi2 { functions, .. } => {
                let function = functions.set_boolean;
                let value = i32::from(value);
                // SAFETY: one reference, one value.
                let status = unsafe { function(self.component, &reference, 1, &value) };
                self.call(status)
            }
            Api::Fmi3 { functions, .. } => {
                let function = functions.set_boolean;
                set_one!(self, function, reference, u8::from(value))
            }
        }
    }

    pub fn set_string(&mut self, reference: u32, value: &CStr) -> Result<(), Fault> {
        self.usable()?;
        let pointer = value.as_ptr();
        self.watch.enter(Call::SetString);
        match &self.api {
            Api::Fmi2 { functions, .. } => {
                let function = functions.set_string;
                // SAFETY: one reference, one NUL-terminated string, alive for the call.
                let status = unsafe { function(self.component, &reference, 1, &pointer) };
                self.call(status)
            }
            Api::Fmi3 { functions, .. } => {
                let function = functions.set_string;
                set_one!(self, function, reference, pointer)
            }
        }
    }

    /// After a Discard: whether the FMU ended the simulation (`fmi2Terminated`), if it can
    /// say.
    fn terminated(&mut self) -> Option<bool> {
        let Api::Fmi2 { functions, .. } = &self.api else {
            return None;
        };
        let function = functions.get_boolean_status;
        self.status(function, binding::fmi2StatusKind_fmi2Terminated)
            .map(|value| value != 0)
    }

    /// After the FMU ended the simulation: the last time it reached.
    fn last_successful_time(&mut self) -> Option<f64> {
        let Api::Fmi2 { functions, .. } = &self.api else {
            return None;
        };
        let function = functions.get_real_status;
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
            // The standards allow no call after Fatal: the FMU keeps its memory, and keeps
            // the callbacks it was given, which therefore stay allocated.
            return;
        }
        // SAFETY: a live component, freed once; nothing uses it afterwards. The callbacks
        // are dropped once, after the FMU has let go of them.
        self.watch.enter(Call::FreeInstance);
        unsafe {
            match &mut self.api {
                Api::Fmi2 {
                    functions,
                    environment,
                    callbacks,
                } => {
                    (functions.free_instance)(self.component);
                    ManuallyDrop::drop(callbacks);
                    ManuallyDrop::drop(environment);
                }
                Api::Fmi3 { functions, .. } => (functions.free_instance)(self.component),
            }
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
            instance_name: None,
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
        for fmi3 in [false, true] {
            assert_eq!(check(0, fmi3), Ok(()));
            assert_eq!(check(1, fmi3), Ok(()));
            assert_eq!(check(2, fmi3), Err(Fault::Discard));
            assert_eq!(check(4, fmi3), Err(Fault::Fatal));
            assert_eq!(check(42, fmi3), Err(Fault::Invalid(42)));
        }
        assert_eq!(check(5, false), Err(Fault::Pending));
        // FMI 3.0 has no Pending.
        assert_eq!(check(5, true), Err(Fault::Invalid(5)));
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
