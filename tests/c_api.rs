//! The FMU through its C API, as an importer sees it: the built shared library loaded with
//! libloading and called through its function pointers.

use std::ffi::CString;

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
    for name in seat_harvester::fmi2::exports::EXPORTED_FUNCTIONS {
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
