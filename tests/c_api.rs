//! The FMU through its C API, as an importer sees it: the built shared library loaded with
//! libloading and called through its function pointers.

use std::ffi::CString;
use std::time::{Duration, Instant};

use conformance_tests::*;

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

fn binding_ref() -> &'static Fmi2Binding {
    binding()
}

#[test]
fn all_34_functions_are_exported() {
    // SAFETY: only symbol look-ups.
    let library = unsafe { libloading::Library::new(library_path()) }.unwrap();
    for name in seat_harvester::EXPORTED_FUNCTIONS {
        let symbol: Result<libloading::Symbol<unsafe extern "C" fn()>, _> =
            unsafe { library.get(name.as_bytes()) };
        assert!(symbol.is_ok(), "{name} is not exported");
    }
}

#[test]
fn platform_and_version() {
    unsafe {
        assert_eq!(text(binding_ref().fmi2GetTypesPlatform()), "default");
        assert_eq!(text(binding_ref().fmi2GetVersion()), "2.0");
    }
}

#[test]
fn instantiate_refuses_a_wrong_guid_and_model_exchange_and_says_why() {
    assert!(Instance::try_new("wrong-guid", fmi2Type_fmi2CoSimulation, "{not-this-one}").is_none());
    assert!(messages_for("wrong-guid")
        .iter()
        .any(|message| message.text.contains("GUID")));
    assert!(Instance::try_new(
        "model-exchange",
        fmi2Type_fmi2ModelExchange,
        seat_harvester::guid()
    )
    .is_none());
    assert!(messages_for("model-exchange")
        .iter()
        .any(|message| message.text.contains("Co-Simulation")));
    let guid = CString::new(seat_harvester::guid()).unwrap();
    let callbacks = callbacks();
    unsafe {
        let no_name = binding_ref().fmi2Instantiate(
            std::ptr::null(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(no_name.is_null());
        let name = CString::new("no-callbacks").unwrap();
        let no_callbacks = binding_ref().fmi2Instantiate(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(no_callbacks.is_null());
    }
}

#[test]
fn the_instance_name_is_copied() {
    let callbacks = callbacks();
    let guid = CString::new(seat_harvester::guid()).unwrap();
    let mut name = CString::new("copied-name").unwrap().into_bytes_with_nul();
    let component = unsafe {
        binding_ref().fmi2Instantiate(
            name.as_ptr() as *const _,
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        )
    };
    assert!(!component.is_null());
    name.fill(b'x');
    *name.last_mut().unwrap() = 0;
    unsafe {
        assert_eq!(binding_ref().fmi2DoStep(component, 0.0, 0.1, 1), ERROR);
        binding_ref().fmi2FreeInstance(component);
    }
    assert!(messages_for("copied-name")
        .iter()
        .any(|message| message.text.contains("fmi2DoStep")));
}

/// Each call that the state machine forbids in a state returns fmi2Error and says so.
#[test]
fn calls_in_the_wrong_state_are_refused_with_a_message() {
    type Call = fn(&Instance) -> fmi2Status;
    type Case<'a> = (&'a str, &'a dyn Fn(&Instance), Call, &'a str);
    let exit: Call = |instance| instance.exit_initialization();
    let step: Call = |instance| instance.do_step(0.0, 0.002);
    let terminate: Call = |instance| instance.terminate();
    let setup: Call = |instance| instance.setup(0.0, None);
    let enter: Call = |instance| instance.enter_initialization();
    let get: Call = |instance| instance.get_real("seat_acceleration").err().unwrap_or(OK);
    let set: Call = |instance| instance.set_real(&["k2"], &[5000.0]);

    let instantiated = |_: &Instance| {};
    let initializing = |instance: &Instance| {
        assert_eq!(instance.enter_initialization(), OK);
    };
    let stepping = |instance: &Instance| instance.initialize(None);
    let terminated = |instance: &Instance| {
        instance.initialize(None);
        assert_eq!(instance.terminate(), OK);
    };
    let cases: [Case; 12] = [
        (
            "instantiated",
            &instantiated,
            exit,
            "fmi2ExitInitializationMode",
        ),
        ("instantiated", &instantiated, step, "fmi2DoStep"),
        ("instantiated", &instantiated, terminate, "fmi2Terminate"),
        ("instantiated", &instantiated, get, "fmi2GetReal"),
        (
            "initialization",
            &initializing,
            setup,
            "fmi2SetupExperiment",
        ),
        (
            "initialization",
            &initializing,
            enter,
            "fmi2EnterInitializationMode",
        ),
        ("initialization", &initializing, step, "fmi2DoStep"),
        ("stepping", &stepping, enter, "fmi2EnterInitializationMode"),
        ("stepping", &stepping, exit, "fmi2ExitInitializationMode"),
        ("terminated", &terminated, step, "fmi2DoStep"),
        ("terminated", &terminated, set, "fmi2SetReal"),
        ("terminated", &terminated, terminate, "fmi2Terminate"),
    ];
    for (index, (state, reach, call, function)) in cases.into_iter().enumerate() {
        let instance = Instance::new(&format!("wrong-state-{index}"));
        reach(&instance);
        assert_eq!(call(&instance), ERROR, "{function} in state {state}");
        assert!(
            instance.logged(&[function, "must not be called in state"]),
            "{function} in {state}: {:?}",
            instance.messages()
        );
    }
}

#[test]
fn a_null_instance_is_an_error_not_a_crash() {
    let null = std::ptr::null_mut();
    let reference = 0u32;
    let mut value = 0.0;
    unsafe {
        let b = binding_ref();
        assert_eq!(b.fmi2SetupExperiment(null, 0, 0.0, 0.0, 0, 0.0), ERROR);
        assert_eq!(b.fmi2EnterInitializationMode(null), ERROR);
        assert_eq!(b.fmi2DoStep(null, 0.0, 1.0, 0), ERROR);
        assert_eq!(b.fmi2GetReal(null, &reference, 1, &mut value), ERROR);
        assert_eq!(b.fmi2Reset(null), ERROR);
        b.fmi2FreeInstance(null);
    }
}

#[test]
fn bad_values_are_refused_naming_the_variable_and_nothing_is_half_applied() {
    let cases: [(&str, f64); 10] = [
        ("m2", 0.0),
        ("m2", -40.0),
        ("k2", -1.0),
        ("c2", -1.0),
        ("k2", f64::NAN),
        ("c2", f64::INFINITY),
        ("V", f64::NEG_INFINITY),
        ("dt", 0.0),
        ("dt", -0.002),
        ("I1", 0.0),
    ];
    for (index, (name, value)) in cases.into_iter().enumerate() {
        let instance = Instance::new(&format!("bad-value-{index}"));
        // A good value first in the same call: it must not be applied either.
        assert_eq!(
            instance.set_real(&["c2", name], &[123.0, value]),
            ERROR,
            "{name} = {value}"
        );
        assert!(
            instance.logged(&["fmi2SetReal", name]),
            "{name}: {:?}",
            instance.messages()
        );
        assert_eq!(
            instance.get_real("c2"),
            Ok(400.0),
            "c2 was applied although {name} = {value} was refused"
        );
    }
    let instance = Instance::new("unknown-reference");
    assert_eq!(instance.set_real_by_reference(&[9999], &[1.0]), ERROR);
    assert!(instance.logged(&["unknown value reference 9999"]));
    let instance = Instance::new("set-output");
    assert_eq!(instance.set_real(&["seat_acceleration"], &[1.0]), ERROR);
    assert!(instance.logged(&["seat_acceleration", "cannot be set"]));
    let instance = Instance::new("set-time");
    assert_eq!(instance.set_real(&["time"], &[1.0]), ERROR);
    assert!(instance.logged(&["time", "cannot be set"]));
    let instance = Instance::new("integer-as-real");
    assert_eq!(instance.set_real(&["seed"], &[3.0]), ERROR);
    assert!(instance.logged(&["seed", "Integer"]));
}

#[test]
fn fixed_parameters_cannot_change_after_initialisation_but_tunable_ones_can() {
    let instance = Instance::new("fixed-after-init");
    instance.initialize(None);
    assert_eq!(instance.set_real(&["k2"], &[5000.0]), OK);
    assert_eq!(instance.get_real("k2"), Ok(5000.0));
    assert_eq!(instance.set_real(&["m2"], &[50.0]), ERROR);
    assert!(instance.logged(&["m2", "fixed parameter"]));
    let reference = Instance::reference("seed");
    let seed = 5;
    let other = Instance::new("seed-after-init");
    other.initialize(None);
    assert_eq!(
        unsafe { binding_ref().fmi2SetInteger(other.component, &reference, 1, &seed) },
        ERROR
    );
    assert!(other.logged(&["seed", "fixed parameter"]));
}

#[test]
fn the_seed_is_an_integer_parameter() {
    let reference = Instance::reference("seed");
    let run = |name: &str, seed: i32| {
        let instance = Instance::new(name);
        assert_eq!(
            unsafe { binding_ref().fmi2SetInteger(instance.component, &reference, 1, &seed) },
            OK
        );
        instance.initialize(None);
        let mut read = 0;
        assert_eq!(
            unsafe { binding_ref().fmi2GetInteger(instance.component, &reference, 1, &mut read) },
            OK
        );
        assert_eq!(read, seed);
        instance.seat_trace(0.002, 1.0)
    };
    assert_eq!(run("seed-a", 9), run("seed-b", 9));
    assert_ne!(run("seed-c", 9), run("seed-d", 10));
}

#[test]
fn do_step_checks_the_communication_point_and_the_stop_time() {
    let instance = Instance::new("communication-point");
    instance.initialize(Some(1.0));
    assert_eq!(instance.do_step(0.0, 0.1), OK);
    // A few ULPs off is the same instant.
    let nearly = 0.1 + 4.0 * f64::EPSILON * 0.1;
    assert_eq!(instance.do_step(nearly, 0.1), OK);
    assert_eq!(instance.do_step(0.5, 0.1), ERROR);
    assert!(instance.logged(&["currentCommunicationPoint 0.5", "does not match"]));

    let instance = Instance::new("stop-time");
    instance.initialize(Some(1.0));
    assert_eq!(instance.do_step(0.0, 1.0), OK);
    assert_eq!(instance.do_step(1.0, 0.002), ERROR);
    assert!(instance.logged(&["stop time"]));

    let instance = Instance::new("bad-step");
    instance.initialize(None);
    assert_eq!(instance.do_step(0.0, -0.1), ERROR);
    assert!(instance.logged(&["communicationStepSize -0.1"]));
    let instance = Instance::new("nan-step");
    instance.initialize(None);
    assert_eq!(instance.do_step(0.0, f64::NAN), ERROR);
    assert!(instance.logged(&["must be finite"]));
}

#[test]
fn a_non_finite_state_is_an_error() {
    let instance = Instance::new("blow-up");
    assert_eq!(instance.set_real(&["m2", "k2"], &[1e-6, 1e9]), OK);
    instance.initialize(None);
    assert_eq!(instance.do_step(0.0, 10.0), ERROR);
    assert!(instance.logged(&["non-finite"]));
    // In the Error state only inquiry, reset and free remain.
    assert_eq!(instance.do_step(10.0, 0.1), ERROR);
    assert_eq!(instance.reset(), OK);
}

#[test]
fn reset_returns_to_the_start_values_and_state() {
    let fresh = Instance::new("reset-fresh");
    fresh.initialize(None);
    let expected = fresh.seat_trace(0.002, 1.0);

    let instance = Instance::new("reset-used");
    assert_eq!(instance.set_real(&["m2", "k2"], &[50.0, 3000.0]), OK);
    instance.initialize(None);
    instance.seat_trace(0.01, 0.5);
    assert_eq!(instance.reset(), OK);
    assert_eq!(
        instance.get_real("m2").err(),
        Some(ERROR),
        "GetReal is not allowed before initialisation"
    );
    instance.initialize(None);
    assert_eq!(instance.get_real("m2"), Ok(80.0));
    assert_eq!(instance.get_real("k2"), Ok(10000.0));
    assert_eq!(instance.get_real("time"), Ok(0.0));
    let again = instance.seat_trace(0.002, 1.0);
    assert_eq!(bits(&expected), bits(&again));
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|value| value.to_bits()).collect()
}

#[test]
fn a_restored_fmu_state_reproduces_the_later_steps_bit_for_bit() {
    let b = binding_ref();
    let instance = Instance::new("fmu-state");
    instance.initialize(None);
    instance.seat_trace(0.002, 1.0);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { b.fmi2GetFMUstate(instance.component, &mut state) },
        OK
    );
    let continue_trace = |instance: &Instance| -> Vec<f64> {
        (0..500)
            .map(|n| {
                assert_eq!(instance.do_step(1.0 + n as f64 * 0.002, 0.002), OK);
                instance.get_real("seat_acceleration").unwrap()
            })
            .collect()
    };
    let first = continue_trace(&instance);
    assert_eq!(unsafe { b.fmi2SetFMUstate(instance.component, state) }, OK);
    let second = continue_trace(&instance);
    assert_eq!(bits(&first), bits(&second));

    // Serialized, deserialized, restored into a new instance.
    let mut size = 0usize;
    assert_eq!(
        unsafe { b.fmi2SerializedFMUstateSize(instance.component, state, &mut size) },
        OK
    );
    let mut bytes = vec![0 as fmi2Byte; size];
    assert_eq!(
        unsafe { b.fmi2SerializeFMUstate(instance.component, state, bytes.as_mut_ptr(), size) },
        OK
    );
    let other = Instance::new("fmu-state-deserialized");
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { b.fmi2DeSerializeFMUstate(other.component, bytes.as_ptr(), size, &mut restored) },
        OK
    );
    assert_eq!(unsafe { b.fmi2SetFMUstate(other.component, restored) }, OK);
    let third = continue_trace(&other);
    assert_eq!(bits(&first), bits(&third));

    // A buffer too small and bytes that are not a state are refused.
    let small = Instance::new("fmu-state-small-buffer");
    assert_eq!(
        unsafe { b.fmi2SerializeFMUstate(small.component, state, bytes.as_mut_ptr(), size - 1) },
        ERROR
    );
    assert!(small.logged(&["fmi2SerializeFMUstate", "bytes"]));
    let garbage = Instance::new("fmu-state-garbage");
    let mut nothing: fmi2FMUstate = std::ptr::null_mut();
    let junk = vec![7 as fmi2Byte; size];
    assert_eq!(
        unsafe { b.fmi2DeSerializeFMUstate(garbage.component, junk.as_ptr(), size, &mut nothing) },
        ERROR
    );
    assert!(nothing.is_null());
    assert!(garbage.logged(&["not a serialized state"]));

    unsafe {
        assert_eq!(b.fmi2FreeFMUstate(instance.component, &mut state), OK);
        assert!(state.is_null());
        assert_eq!(b.fmi2FreeFMUstate(other.component, &mut restored), OK);
    }
}

#[test]
fn instances_on_two_threads_are_independent() {
    let run = |name: String, stiffness: f64| {
        let instance = Instance::new(&name);
        assert_eq!(instance.set_real(&["k2"], &[stiffness]), OK);
        instance.initialize(None);
        bits(&instance.seat_trace(0.002, 10.0))
    };
    let alone_a = run("alone-a".into(), 5000.0);
    let alone_b = run("alone-b".into(), 7000.0);
    let (together_a, together_b) = std::thread::scope(|scope| {
        let a = scope.spawn(|| run("thread-a".into(), 5000.0));
        let b = scope.spawn(|| run("thread-b".into(), 7000.0));
        (a.join().unwrap(), b.join().unwrap())
    });
    assert_eq!(alone_a, together_a);
    assert_eq!(alone_b, together_b);
    assert_ne!(alone_a, alone_b);
}

#[test]
fn debug_logging_accepts_declared_categories_only() {
    let instance = Instance::new("debug-logging");
    let known = CString::new("logCalls").unwrap();
    let unknown = CString::new("logEverything").unwrap();
    unsafe {
        assert_eq!(
            binding_ref().fmi2SetDebugLogging(instance.component, 1, 1, &known.as_ptr()),
            OK
        );
        assert_eq!(instance.setup(0.0, None), OK);
        assert!(
            instance.logged(&["fmi2SetupExperiment"]),
            "calls are logged with logCalls on"
        );
        assert_eq!(
            binding_ref().fmi2SetDebugLogging(instance.component, 1, 1, &unknown.as_ptr()),
            ERROR
        );
    }
    assert!(instance.logged(&["unknown log category", "logEverything"]));
}

#[test]
fn status_inquiries() {
    let b = binding_ref();
    let instance = Instance::new("status");
    instance.initialize(None);
    assert_eq!(instance.do_step(0.0, 0.25), OK);
    let mut time = 0.0;
    let mut terminated = 1;
    let mut status = ERROR;
    unsafe {
        assert_eq!(
            b.fmi2GetRealStatus(
                instance.component,
                fmi2StatusKind_fmi2LastSuccessfulTime,
                &mut time
            ),
            OK
        );
        assert_eq!(
            b.fmi2GetBooleanStatus(
                instance.component,
                fmi2StatusKind_fmi2Terminated,
                &mut terminated
            ),
            OK
        );
        assert_eq!(
            b.fmi2GetStatus(
                instance.component,
                fmi2StatusKind_fmi2DoStepStatus,
                &mut status
            ),
            OK
        );
        assert_eq!(b.fmi2CancelStep(instance.component), ERROR);
    }
    assert_eq!(time, 0.25);
    assert_eq!(terminated, 0);
    assert_eq!(status, OK);
    assert!(instance.logged(&["fmi2CancelStep", "not supported"]));
}

// ---- Bounded work per call and checked FMU states --------------------------------------

/// One generous limit on a whole probe (a debug build, on two cores shared with other
/// builds): the faults these probes guard against were loops of minutes in one call. A
/// single call is held to its work instead (the internal steps it took), never to a time.
const PROBE_LIMIT: Duration = Duration::from_secs(300);

/// Fails when the probe begun at `begun` took longer than [`PROBE_LIMIT`].
fn assert_probe_within_its_limit(begun: Instant, probe: &str) {
    let elapsed = begun.elapsed();
    assert!(
        elapsed < PROBE_LIMIT,
        "{probe} took {elapsed:?}, over its limit of {PROBE_LIMIT:?}"
    );
}

/// The serialized state's header: tag, machine state, start time, stop-time flag, stop
/// time, flag for a running simulation; the simulation's snapshot follows.
const MACHINE_STATE: usize = 8;
const EXPERIMENT_START: usize = 9;
const STOP_DEFINED: usize = 17;
const STOP_TIME: usize = 18;
const RUNNING: usize = 26;
const SNAPSHOT: usize = 27;
/// In the snapshot: a tag, one f64 per parameter, the start time, the step count (u64), the
/// grid state (6 f64), the time and the state (6 f64).
const PARAMETERS: usize = SNAPSHOT + 8;
const START_TIME: usize = PARAMETERS + 8 * seat_harvester::model::ParameterId::COUNT;
const STEP_COUNT: usize = START_TIME + 8;
const GRID_STATE: usize = STEP_COUNT + 8;
const TIME: usize = GRID_STATE + 6 * 8;
/// `MachineState::Error` as the header stores it.
const ERROR_STATE: u8 = 4;

/// Values that break naive arithmetic on times and parameters.
const HOSTILE_REALS: [f64; 18] = [
    -1e150,
    -1e7,
    f64::NAN,
    1e308,
    -1e308,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    1e-300,
    5e-324,
    -1.0,
    1e7,
    1e150,
    f64::MAX,
    2.0,
    1e9,
    0.002,
];

/// Step counts from none to absurd.
const HOSTILE_COUNTS: [u64; 8] = [
    0,
    1,
    5_000_000_000,
    1 << 53,
    1 << 63,
    u64::MAX,
    u64::MAX - 1,
    499,
];

fn put(bytes: &mut [u8], offset: usize, value: [u8; 8]) {
    bytes[offset..offset + 8].copy_from_slice(&value);
}

/// The FMU state of `instance`, got and serialized.
fn serialized_state(instance: &Instance) -> Vec<u8> {
    let b = binding_ref();
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0usize;
    unsafe {
        assert_eq!(b.fmi2GetFMUstate(instance.component, &mut state), OK);
        assert_eq!(
            b.fmi2SerializedFMUstateSize(instance.component, state, &mut size),
            OK
        );
        let mut bytes = vec![0u8; size];
        let buffer = bytes.as_mut_ptr() as *mut fmi2Byte;
        assert_eq!(
            b.fmi2SerializeFMUstate(instance.component, state, buffer, size),
            OK
        );
        assert_eq!(b.fmi2FreeFMUstate(instance.component, &mut state), OK);
        bytes
    }
}

/// `fmi2DeSerializeFMUstate` of `bytes` on `instance`: the status and the state (NULL unless
/// OK; the caller frees it).
fn deserialize(instance: &Instance, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    let pointer = bytes.as_ptr() as *const fmi2Byte;
    let status = unsafe {
        binding_ref().fmi2DeSerializeFMUstate(instance.component, pointer, bytes.len(), &mut state)
    };
    (status, state)
}

fn set_state(instance: &Instance, state: fmi2FMUstate) -> fmi2Status {
    unsafe { binding_ref().fmi2SetFMUstate(instance.component, state) }
}

fn free_state(instance: &Instance, mut state: fmi2FMUstate) {
    assert_eq!(
        unsafe { binding_ref().fmi2FreeFMUstate(instance.component, &mut state) },
        OK
    );
}

/// A running instance's work, read from its serialized state: the internal steps taken
/// since the start, its internal step dt and its bound on one call's steps.
struct Work {
    steps: u64,
    solver_step: f64,
    max_steps_per_call: f64,
}

/// The work of `instance` so far, or None when it is not running a simulation.
fn work(instance: &Instance) -> Option<Work> {
    use seat_harvester::model::ParameterId;
    let bytes = serialized_state(instance);
    if bytes.get(RUNNING) != Some(&1) {
        return None;
    }
    let read = |offset: usize| -> [u8; 8] { bytes[offset..offset + 8].try_into().unwrap() };
    let parameter = |id: ParameterId| {
        let index = ParameterId::ALL.iter().position(|p| *p == id).unwrap();
        f64::from_le_bytes(read(PARAMETERS + 8 * index))
    };
    Some(Work {
        steps: u64::from_le_bytes(read(STEP_COUNT)),
        solver_step: parameter(ParameterId::SolverStep),
        max_steps_per_call: parameter(ParameterId::MaxStepsPerCall),
    })
}

/// `fmi2DoStep` and the internal steps it took (None when the instance was not running
/// before and after). A step of `step` seconds needs at most ⌈step/dt⌉ of them (from the grid
/// point at or before the current time to the one at or before the end), and never more than
/// `max_steps_per_call`: both are asserted here.
fn counted_step(instance: &Instance, time: f64, step: f64) -> (fmi2Status, Option<u64>) {
    let before = work(instance);
    let status = instance.do_step(time, step);
    let taken = match (before, work(instance)) {
        (Some(before), Some(after)) => {
            let taken = after.steps.wrapping_sub(before.steps);
            // A step that is not positive (or not a number) needs none.
            let needed = if step > 0.0 {
                (step / before.solver_step).ceil()
            } else {
                0.0
            };
            assert!(
                (taken as f64) <= needed.min(before.max_steps_per_call),
                "a step of {step} s took {taken} internal steps of {} s (at most {needed} \
                 needed, {} allowed)",
                before.solver_step,
                before.max_steps_per_call
            );
            Some(taken)
        }
        _ => None,
    };
    (status, taken)
}

fn set_integer(instance: &Instance, name: &str, value: i32) -> fmi2Status {
    let reference = Instance::reference(name);
    unsafe { binding_ref().fmi2SetInteger(instance.component, &reference, 1, &value) }
}

#[test]
fn a_step_beyond_max_steps_per_call_is_refused_at_once_and_changes_nothing() {
    let instance = Instance::new("too-many-steps");
    instance.initialize(None);
    assert_eq!(instance.do_step(0.0, 1.0), OK);
    let mut saved: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        unsafe { binding_ref().fmi2GetFMUstate(instance.component, &mut saved) },
        OK
    );
    let before = serialized_state(&instance);
    let (status, taken) = counted_step(&instance, 1.0, 1e9);
    assert_eq!(status, ERROR);
    assert_eq!(taken, Some(0), "a refused 1e9 s step did work");
    assert!(
        instance.logged(&[
            "fmi2DoStep",
            "step of 1000000000 s",
            "500000000000 internal steps",
            "max_steps_per_call = 10000000"
        ]),
        "{:?}",
        instance.messages()
    );
    // Nothing moved: the state differs from the one before only in the machine state.
    assert_eq!(instance.get_real("time"), Ok(1.0));
    let mut after = serialized_state(&instance);
    assert_eq!(after[MACHINE_STATE], ERROR_STATE);
    after[MACHINE_STATE] = before[MACHINE_STATE];
    assert_eq!(after, before);
    // After fmi2Error FMI 2.0 goes on from a saved state: the run continues as one that
    // never saw the refused step.
    assert_eq!(set_state(&instance, saved), OK);
    assert_eq!(instance.do_step(1.0, 0.002), OK);
    let reference = Instance::new("too-many-steps-reference");
    reference.initialize(None);
    assert_eq!(reference.do_step(0.0, 1.0), OK);
    assert_eq!(reference.do_step(1.0, 0.002), OK);
    assert_eq!(
        instance.get_real("seat_acceleration").map(f64::to_bits),
        reference.get_real("seat_acceleration").map(f64::to_bits)
    );
    free_state(&instance, saved);

    // The limit is tunable and exact: 100 internal steps pass, 101 do not.
    assert_eq!(set_integer(&instance, "max_steps_per_call", 100), OK);
    assert_eq!(instance.do_step(1.002, 0.2), OK);
    assert_eq!(instance.do_step(1.202, 0.202), ERROR);
    assert!(instance.logged(&["101 internal steps", "max_steps_per_call = 100"]));
    assert_eq!(set_integer(&reference, "max_steps_per_call", 0), ERROR);
    assert!(reference.logged(&["max_steps_per_call", "from 1 to 2147483647"]));
}

#[test]
fn non_finite_negative_and_zero_communication_steps_are_refused() {
    for (index, step) in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN, -1e9, -0.0, 0.0]
        .into_iter()
        .enumerate()
    {
        let instance = Instance::new(&format!("hostile-step-{index}"));
        instance.initialize(None);
        let (status, taken) = counted_step(&instance, 0.0, step);
        assert_eq!(status, ERROR, "step {step}");
        assert_eq!(taken, Some(0), "step {step}");
        assert!(instance.logged(&["communicationStepSize"]), "step {step}");
        assert_eq!(instance.get_real("time"), Ok(0.0));
    }
    for (index, point) in [f64::NAN, 1e9, -1e150, 0.001].into_iter().enumerate() {
        let instance = Instance::new(&format!("hostile-communication-point-{index}"));
        instance.initialize(None);
        let (status, taken) = counted_step(&instance, point, 0.002);
        assert_eq!(status, ERROR, "point {point}");
        assert_eq!(taken, Some(0), "point {point}");
        assert!(
            instance.logged(&["currentCommunicationPoint"]),
            "point {point}"
        );
        assert_eq!(instance.get_real("time"), Ok(0.0));
    }
}

#[test]
fn a_tiny_dt_cannot_make_a_short_step_hang() {
    let instance = Instance::new("tiny-dt");
    assert_eq!(instance.set_real(&["dt"], &[1e-300]), OK);
    instance.initialize(None);
    let (status, taken) = counted_step(&instance, 0.0, 0.002);
    assert_eq!(status, ERROR);
    assert_eq!(taken, Some(0));
    assert!(
        instance.logged(&["2e297 internal steps", "max_steps_per_call"]),
        "{:?}",
        instance.messages()
    );
    assert_eq!(instance.get_real("time"), Ok(0.0));
    // Where dt is below the rounding of the start time the grid would not advance.
    let instance = Instance::new("huge-start-time");
    assert_eq!(instance.setup(-1e150, None), OK);
    assert_eq!(instance.enter_initialization(), OK);
    assert_eq!(instance.exit_initialization(), ERROR);
    assert!(instance.logged(&["fmi2ExitInitializationMode", "too small"]));
}

#[test]
fn crafted_start_times_are_refused_at_once() {
    let instance = Instance::new("crafted-start");
    instance.initialize(Some(10.0));
    assert_eq!(instance.do_step(0.0, 1.0), OK);
    let genuine = serialized_state(&instance);
    let (status, valid) = deserialize(&instance, &genuine);
    assert_eq!(status, OK);
    for start in [-1e150f64, -1e7] {
        // The simulation's start time alone, then with the experiment's.
        for with_experiment in [false, true] {
            let mut bytes = genuine.clone();
            put(&mut bytes, START_TIME, start.to_le_bytes());
            if with_experiment {
                put(&mut bytes, EXPERIMENT_START, start.to_le_bytes());
            }
            let (status, state) = deserialize(&instance, &bytes);
            assert_eq!(status, ERROR, "start {start}");
            assert!(state.is_null());
            // The instance refused the bytes, not the work: a valid state takes its one step.
            assert_eq!(set_state(&instance, valid), OK);
            let (status, taken) = counted_step(&instance, 1.0, 0.002);
            assert_eq!(status, OK);
            assert_eq!(taken, Some(1));
        }
    }
    assert!(instance.logged(&["fmi2DeSerializeFMUstate", "t = 1 s is neither t0 + n·dt"]));
    assert!(instance.logged(&["fmi2DeSerializeFMUstate", "too small"]));
    free_state(&instance, valid);
}

/// Genuine serialized states of several kinds: running on and off the grid, the half-car,
/// terminated, and before initialisation.
fn genuine_states() -> Vec<Vec<u8>> {
    let on_grid = Instance::new("genuine-on-grid");
    on_grid.initialize(Some(10.0));
    assert_eq!(on_grid.do_step(0.0, 1.0), OK);
    let off_grid = Instance::new("genuine-off-grid");
    off_grid.initialize(None);
    assert_eq!(off_grid.do_step(0.0, 0.7013), OK);
    let half_car = Instance::new("genuine-half-car");
    assert_eq!(set_integer(&half_car, "model", 2), OK);
    half_car.initialize(None);
    assert_eq!(half_car.do_step(0.0, 0.5), OK);
    let terminated = Instance::new("genuine-terminated");
    terminated.initialize(Some(1.0));
    assert_eq!(terminated.do_step(0.0, 0.25), OK);
    assert_eq!(terminated.terminate(), OK);
    let instantiated = Instance::new("genuine-instantiated");
    assert_eq!(instantiated.set_real(&["k2"], &[7000.0]), OK);
    [on_grid, off_grid, half_car, terminated, instantiated]
        .iter()
        .map(serialized_state)
        .collect()
}

/// The offsets of every f64 of a serialized state.
fn real_offsets() -> Vec<usize> {
    let parameters = seat_harvester::model::ParameterId::COUNT;
    [EXPERIMENT_START, STOP_TIME]
        .into_iter()
        .chain((0..=parameters).map(|index| PARAMETERS + 8 * index))
        .chain((0..13).map(|index| GRID_STATE + 8 * index))
        .collect()
}

/// One hostile variant of a genuine state.
fn mutated(genuine: &[u8], random: &mut impl FnMut(usize) -> usize) -> Vec<u8> {
    let mut bytes = genuine.to_vec();
    let reals = real_offsets();
    match random(8) {
        0 => {
            for _ in 0..=random(4) {
                let index = random(bytes.len());
                bytes[index] ^= 1 + random(255) as u8;
            }
        }
        1 | 2 => {
            let offset = reals[random(reals.len())];
            put(&mut bytes, offset, HOSTILE_REALS[random(18)].to_le_bytes());
        }
        3 => {
            let count = match random(2) {
                0 => HOSTILE_COUNTS[random(HOSTILE_COUNTS.len())],
                _ => (random(usize::MAX) as u64) << random(32),
            };
            put(&mut bytes, STEP_COUNT, count.to_le_bytes());
        }
        4 => bytes.truncate(random(bytes.len())),
        5 => bytes.extend((0..=random(64)).map(|_| random(256) as u8)),
        6 => {
            let offset = [MACHINE_STATE, STOP_DEFINED, RUNNING][random(3)];
            bytes[offset] = random(256) as u8;
        }
        _ => {
            // Start, experiment start and time moved together, from step 0: consistent
            // unless the value itself is hostile.
            let value = HOSTILE_REALS[random(18)].to_le_bytes();
            for offset in [EXPERIMENT_START, START_TIME, TIME] {
                put(&mut bytes, offset, value);
            }
            put(&mut bytes, STEP_COUNT, 0u64.to_le_bytes());
            bytes.copy_within(GRID_STATE..GRID_STATE + 48, TIME + 8);
        }
    }
    bytes
}

/// Random bytes: any length, the length of a state, or the length and the tags of one
/// with random fields.
fn random_blob(genuine: &[u8], random: &mut impl FnMut(usize) -> usize) -> Vec<u8> {
    let length = match random(3) {
        0 => random(2 * genuine.len()),
        _ => genuine.len(),
    };
    let mut bytes: Vec<u8> = (0..length).map(|_| random(256) as u8).collect();
    if length == genuine.len() && random(2) == 0 {
        bytes[..8].copy_from_slice(&genuine[..8]);
        bytes[SNAPSHOT..PARAMETERS].copy_from_slice(&genuine[SNAPSHOT..PARAMETERS]);
        bytes[MACHINE_STATE] = random(5) as u8;
        bytes[STOP_DEFINED] = random(2) as u8;
        bytes[RUNNING] = random(2) as u8;
    }
    bytes
}

/// 10 000 random blobs and 10 000 mutations of genuine states: each deserialisation is
/// answered (OK or fmi2Error); an accepted one steps 2 ms taking no more internal steps than
/// 2 ms need and its bound allows; after a refused one, a valid state takes its one step.
/// The whole probe (about 10 s in a debug build) is held to one generous limit.
#[test]
fn hostile_serialized_states_are_answered_within_milliseconds() {
    use rand_core::{Rng, SeedableRng};
    let mut generator = rand_chacha::ChaCha20Rng::seed_from_u64(0x5eed_fa11);
    let mut random = move |bound: usize| (generator.next_u64() % bound.max(1) as u64) as usize;
    let genuine = genuine_states();
    let instance = Instance::new("hostile-states");
    let probe = Instance::new("hostile-states-probe");
    let begun = Instant::now();
    let (status, valid) = deserialize(&instance, &genuine[0]);
    assert_eq!(status, OK);
    let mut most_steps = 0u64;
    let mut accepted = [0usize; 2];
    for round in 0..20_000 {
        let blob = round < 10_000;
        let base = &genuine[random(genuine.len())];
        let bytes = if blob {
            random_blob(base, &mut random)
        } else {
            mutated(base, &mut random)
        };
        let (status, state) = deserialize(&instance, &bytes);
        match status {
            OK => {
                accepted[usize::from(!blob)] += 1;
                assert_eq!(set_state(&probe, state), OK);
                if let Ok(time) = probe.get_real("time") {
                    let (status, taken) = counted_step(&probe, time, 0.002);
                    assert!(status == OK || status == ERROR, "round {round}: {status}");
                    most_steps = most_steps.max(taken.unwrap_or(0));
                }
                free_state(&probe, state);
            }
            ERROR => {
                assert!(state.is_null());
                assert_eq!(set_state(&instance, valid), OK);
                let (status, taken) = counted_step(&instance, 1.0, 0.002);
                assert_eq!(status, OK, "round {round}");
                assert_eq!(taken, Some(1), "round {round}");
            }
            other => panic!("round {round}: status {other}"),
        }
    }
    println!(
        "most internal steps of a 2 ms step after an accepted state: {most_steps}; accepted: \
         {} blobs, {} mutations; the probe took {:?}",
        accepted[0],
        accepted[1],
        begun.elapsed()
    );
    free_state(&instance, valid);
    assert_probe_within_its_limit(begun, "the hostile-state probe");
}
