//! The FMU's FMI 3.0 functions through its C API, as an FMI 3.0 importer sees them: the
//! built library (the same one the FMI 2.0 archive holds) loaded with the `fmi-sys`
//! bindings and called through its function pointers, with calls out of order, NULL
//! instances, wrong types, wrong sizes and the functions the FMU does not provide.

use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::{Mutex, OnceLock};

use conformance_tests::library_path;
use fmi_sys::fmi3::*;

const OK: fmi3Status = fmi3Status_fmi3OK;
const ERROR: fmi3Status = fmi3Status_fmi3Error;

fn fmi() -> &'static Fmi3Binding {
    static BINDING: OnceLock<Fmi3Binding> = OnceLock::new();
    // SAFETY: the FMU's own library, loaded once for the tests.
    BINDING.get_or_init(|| unsafe { Fmi3Binding::new(library_path()) }.unwrap())
}

/// What one instance's logger received: (status, category, message).
type Log = Mutex<Vec<(fmi3Status, String, String)>>;

unsafe extern "C" fn logger(
    environment: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let text = |pointer: *const c_char| {
        if pointer.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings.
            unsafe { CStr::from_ptr(pointer) }
                .to_string_lossy()
                .into_owned()
        }
    };
    // SAFETY: the environment is the test's Log, alive while the instance is.
    let log = unsafe { &*(environment as *const Log) };
    log.lock()
        .unwrap()
        .push((status, text(category), text(message)));
}

/// An instance with its own log; freed when dropped.
struct Instance {
    pointer: fmi3Instance,
    log: Box<Log>,
}

impl Instance {
    /// The instance, or the log of the refused instantiation.
    fn try_new(token: &str, event_mode: bool) -> Result<Instance, Box<Log>> {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let name = CString::new("probe").unwrap();
        let token = CString::new(token).unwrap();
        // SAFETY: valid strings; the log outlives the instance.
        let pointer = unsafe {
            (fmi().fmi3InstantiateCoSimulation.as_ref().unwrap())(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                event_mode,
                false,
                std::ptr::null(),
                0,
                &*log as *const Log as *mut c_void,
                Some(logger),
                None,
            )
        };
        if pointer.is_null() {
            Err(log)
        } else {
            Ok(Instance { pointer, log })
        }
    }

    fn new() -> Instance {
        Instance::try_new(seat_harvester::guid(), false)
            .ok()
            .unwrap()
    }

    fn messages(&self) -> Vec<String> {
        self.log
            .lock()
            .unwrap()
            .iter()
            .map(|(_, _, message)| message.clone())
            .collect()
    }

    fn initialise(&self) {
        unsafe {
            assert_eq!(
                (fmi().fmi3EnterInitializationMode.as_ref().unwrap())(
                    self.pointer,
                    false,
                    0.0,
                    0.0,
                    true,
                    10.0
                ),
                OK
            );
            assert_eq!(
                (fmi().fmi3ExitInitializationMode.as_ref().unwrap())(self.pointer),
                OK
            );
        }
    }

    fn step(&self, time: f64, step: f64) -> (fmi3Status, [bool; 3], f64) {
        let (mut event, mut terminate, mut early, mut reached) = (true, true, true, -1.0);
        // SAFETY: a live instance and four out-parameters.
        let status = unsafe {
            (fmi().fmi3DoStep.as_ref().unwrap())(
                self.pointer,
                time,
                step,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut reached,
            )
        };
        (status, [event, terminate, early], reached)
    }

    fn get_float64(&self, references: &[u32], count: usize) -> (fmi3Status, Vec<f64>) {
        let mut values = vec![f64::NAN; count];
        // SAFETY: `count` values for the references given (a wrong count is what is probed).
        let status = unsafe {
            (fmi().fmi3GetFloat64.as_ref().unwrap())(
                self.pointer,
                references.as_ptr(),
                references.len(),
                values.as_mut_ptr(),
                count,
            )
        };
        (status, values)
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: freed once.
        unsafe { (fmi().fmi3FreeInstance.as_ref().unwrap())(self.pointer) };
    }
}

/// The value reference of a variable of the seat FMU.
fn reference(name: &str) -> u32 {
    seat_harvester::variables::VARIABLES
        .iter()
        .position(|variable| variable.name == name)
        .unwrap_or_else(|| panic!("no variable {name}")) as u32
}

#[test]
fn all_75_functions_are_exported_and_the_version_is_3_0() {
    // SAFETY: only symbol look-ups.
    let library = unsafe { libloading::Library::new(library_path()) }.unwrap();
    for name in seat_harvester::EXPORTED_FMI3_FUNCTIONS {
        let symbol: Result<libloading::Symbol<unsafe extern "C" fn()>, _> =
            unsafe { library.get(name.as_bytes()) };
        assert!(symbol.is_ok(), "{name} is not exported");
    }
    let version = unsafe { CStr::from_ptr((fmi().fmi3GetVersion.as_ref().unwrap())()) };
    assert_eq!(version.to_str().unwrap(), "3.0");
}

#[test]
fn instantiation_refuses_a_wrong_token_event_mode_and_model_exchange_and_says_why() {
    let log = Instance::try_new("{not-this-one}", false).err().unwrap();
    let said = log.lock().unwrap().clone();
    assert!(
        said.iter()
            .any(|(status, _, message)| *status == ERROR && message.contains("instantiationToken")),
        "{said:?}"
    );
    let log = Instance::try_new(seat_harvester::guid(), true)
        .err()
        .unwrap();
    assert!(log.lock().unwrap()[0].2.contains("event mode"));
    let name = CString::new("me").unwrap();
    let token = CString::new(seat_harvester::guid()).unwrap();
    let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
    let model_exchange = unsafe {
        (fmi().fmi3InstantiateModelExchange.as_ref().unwrap())(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            &*log as *const Log as *mut c_void,
            Some(logger),
        )
    };
    assert!(model_exchange.is_null());
    assert!(log.lock().unwrap()[0].2.contains("Co-Simulation"));
}

#[test]
fn a_null_instance_is_an_error_not_a_crash() {
    let null = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            (fmi().fmi3ExitInitializationMode.as_ref().unwrap())(null),
            ERROR
        );
        assert_eq!((fmi().fmi3Terminate.as_ref().unwrap())(null), ERROR);
        assert_eq!((fmi().fmi3Reset.as_ref().unwrap())(null), ERROR);
        assert_eq!((fmi().fmi3EnterStepMode.as_ref().unwrap())(null), ERROR);
        (fmi().fmi3FreeInstance.as_ref().unwrap())(null);
    }
}

#[test]
fn calls_out_of_order_are_refused_with_a_message() {
    let instance = Instance::new();
    assert_eq!(instance.step(0.0, 0.002).0, ERROR);
    assert_eq!(
        unsafe { (fmi().fmi3ExitInitializationMode.as_ref().unwrap())(instance.pointer) },
        ERROR
    );
    assert!(
        instance.messages().iter().any(|m| m.contains("fmi3DoStep")),
        "{:?}",
        instance.messages()
    );
}

#[test]
fn a_step_says_it_needs_no_event_no_termination_and_reached_its_end() {
    let instance = Instance::new();
    instance.initialise();
    let (status, flags, reached) = instance.step(0.0, 0.002);
    assert_eq!(status, OK);
    assert_eq!(flags, [false, false, false]);
    assert_eq!(reached, 0.002);
    // The independent variable is readable and is the FMU's time.
    let (status, values) = instance.get_float64(&[reference("time")], 1);
    assert_eq!((status, values[0]), (OK, 0.002));
}

#[test]
fn sizes_types_and_references_are_checked() {
    let instance = Instance::new();
    instance.initialise();
    let seat = reference("seat_acceleration");
    // nValues must equal the number of scalar references.
    assert_eq!(instance.get_float64(&[seat], 2).0, ERROR);
    // A reference of another type, and one that does not exist.
    let model = reference("model");
    assert_eq!(instance.get_float64(&[model], 1).0, ERROR);
    assert_eq!(instance.get_float64(&[100_000], 1).0, ERROR);
    let mut integer = [0i32];
    let status = unsafe {
        (fmi().fmi3GetInt32.as_ref().unwrap())(instance.pointer, &seat, 1, integer.as_mut_ptr(), 1)
    };
    assert_eq!(status, ERROR);
    let messages = instance.messages();
    assert!(
        messages.iter().any(|m| m.contains("nValues")),
        "{messages:?}"
    );
}

#[test]
fn time_cannot_be_set_and_a_reset_recovers_the_instance() {
    let instance = Instance::new();
    let time = reference("time");
    let k2 = reference("k2");
    let values = [1.0, 123.0];
    let status = unsafe {
        (fmi().fmi3SetFloat64.as_ref().unwrap())(
            instance.pointer,
            [k2, time].as_ptr(),
            2,
            values.as_ptr(),
            2,
        )
    };
    assert_eq!(status, ERROR);
    assert!(
        instance.messages().iter().any(|m| m.contains("time")),
        "{:?}",
        instance.messages()
    );
    assert_eq!(
        unsafe { (fmi().fmi3Reset.as_ref().unwrap())(instance.pointer) },
        OK
    );
    instance.initialise();
    let (status, read) = instance.get_float64(&[k2], 1);
    assert_eq!(status, OK);
    assert_ne!(read[0], 1.0, "k2 is its start value after the reset");
    assert_eq!(instance.step(0.0, 0.002).0, OK);
}

#[test]
fn functions_the_fmu_does_not_provide_return_an_error_with_a_message() {
    let instance = Instance::new();
    unsafe {
        assert_eq!(
            (fmi().fmi3EnterEventMode.as_ref().unwrap())(instance.pointer),
            ERROR
        );
        assert_eq!(
            (fmi().fmi3EnterContinuousTimeMode.as_ref().unwrap())(instance.pointer),
            ERROR
        );
    }
    assert!(instance.messages().len() >= 2, "{:?}", instance.messages());
}
