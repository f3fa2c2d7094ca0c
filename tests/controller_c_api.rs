//! The seat controller's C API, probed as the seat model's is (`c_api.rs`): the same faults
//! (wrong GUID or type, calls in the wrong state, a null instance, bad values, steps off the
//! communication point or past the stop time, hostile serialized states) get the same
//! answers from the shared export layer, and the laws' values arrive through fmi2GetReal.

use std::ffi::CString;

use conformance_tests::*;

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

fn instance(name: &str) -> Instance {
    Instance::of(controller(), name)
}

#[test]
fn all_34_functions_are_exported() {
    let library = unsafe { libloading::Library::new(controller_library_path()) }.unwrap();
    for name in seat_harvester::EXPORTED_FUNCTIONS {
        let symbol: Result<libloading::Symbol<unsafe extern "C" fn()>, _> =
            unsafe { library.get(name.as_bytes()) };
        assert!(symbol.is_ok(), "{name} is not exported");
    }
}

fn controller_library_path() -> std::path::PathBuf {
    let root = workspace_root();
    let target =
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), Into::into);
    // `controller()` builds it.
    let _ = controller();
    std::path::Path::new(&target).join("release").join(format!(
        "{}seat_controller{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ))
}

#[test]
fn a_wrong_guid_and_model_exchange_are_refused_with_a_reason() {
    let fmu = controller();
    assert!(Instance::try_new_of(fmu, "wrong-guid", fmi2Type_fmi2CoSimulation, "{0}").is_none());
    assert!(messages_for("wrong-guid")
        .iter()
        .any(|message| message.text.contains("does not match")));
    assert!(
        Instance::try_new_of(fmu, "model-exchange", fmi2Type_fmi2ModelExchange, &fmu.guid)
            .is_none()
    );
    assert!(messages_for("model-exchange")
        .iter()
        .any(|message| message.text.contains("Co-Simulation")));
    // The seat model's GUID is not the controller's.
    assert!(
        Instance::try_new_of(fmu, "seat-guid", fmi2Type_fmi2CoSimulation, &seat().guid).is_none()
    );
}

#[test]
fn calls_in_the_wrong_state_are_refused_with_a_message() {
    type Case<'a> = (&'a str, fn(&Instance));
    let cases: [Case; 4] = [
        ("fmi2DoStep", |instance| {
            assert_eq!(instance.do_step(0.0, 0.002), ERROR)
        }),
        ("fmi2ExitInitializationMode", |instance| {
            assert_eq!(instance.exit_initialization(), ERROR)
        }),
        ("fmi2Terminate", |instance| {
            assert_eq!(instance.terminate(), ERROR)
        }),
        ("fmi2GetReal", |instance| {
            assert_eq!(instance.get_real("c2_command"), Err(ERROR))
        }),
    ];
    for (index, (function, call)) in cases.into_iter().enumerate() {
        let instance = instance(&format!("controller-wrong-state-{index}"));
        call(&instance);
        assert!(
            instance.logged(&[function, "must not be called in state"]),
            "{function}: {:?}",
            instance.messages()
        );
    }
    let stepping = instance("controller-stepping");
    stepping.initialize(None);
    assert_eq!(stepping.setup(0.0, None), ERROR);
    assert_eq!(stepping.enter_initialization(), ERROR);
}

#[test]
fn a_null_instance_is_an_error_not_a_crash() {
    let null = std::ptr::null_mut();
    let reference = 0u32;
    let mut value = 0.0;
    let binding = &controller().binding;
    unsafe {
        assert_eq!(
            binding.fmi2SetupExperiment(null, 0, 0.0, 0.0, 0, 0.0),
            ERROR
        );
        assert_eq!(binding.fmi2DoStep(null, 0.0, 1.0, 0), ERROR);
        assert_eq!(binding.fmi2GetReal(null, &reference, 1, &mut value), ERROR);
        assert_eq!(binding.fmi2SetReal(null, &reference, 1, &value), ERROR);
        assert_eq!(binding.fmi2Reset(null), ERROR);
        binding.fmi2FreeInstance(null);
    }
}

#[test]
fn bad_values_are_refused_naming_the_variable_and_nothing_is_half_applied() {
    let instance = instance("controller-bad-values");
    assert_eq!(
        instance.set_real(&["skyhook_gain", "hybrid_ratio"], &[5000.0, 2.0]),
        ERROR
    );
    assert!(
        instance.logged(&["hybrid_ratio"]),
        "{:?}",
        instance.messages()
    );
    // The Error state: a reset brings the instance back with the start values.
    assert_eq!(instance.reset(), OK);
    instance.initialize(None);
    assert_eq!(instance.get_real("skyhook_gain"), Ok(2000.0));
    for (name, value) in [("seat_velocity", f64::NAN), ("c_min", -1.0)] {
        let instance = instance_named(name);
        assert_eq!(instance.set_real(&[name], &[value]), ERROR);
        assert!(instance.logged(&[name]), "{:?}", instance.messages());
    }
    let output = instance_named("output");
    assert_eq!(output.set_real(&["c2_command"], &[1.0]), ERROR);
    assert!(output.logged(&["c2_command", "cannot be set"]));
}

fn instance_named(name: &str) -> Instance {
    instance(&format!("controller-{name}"))
}

#[test]
fn the_laws_answer_through_the_c_api_at_once() {
    let instance = instance("controller-laws");
    instance.initialize(Some(1.0));
    assert_eq!(
        instance.set_real(&["seat_velocity", "mount_velocity"], &[0.2, -0.3]),
        OK
    );
    // Continuous skyhook, c_sky 2000 N.s/m: 2000·0.2/0.5.
    let command = instance.get_real("c2_command").unwrap();
    assert!((command - 800.0).abs() < 1e-9, "{command}");
    assert_eq!(instance.do_step(0.0, 0.5), OK);
    assert_eq!(
        instance.do_step(0.25, 0.5),
        ERROR,
        "off the communication point"
    );
    let late = instance_named("late");
    late.initialize(Some(1.0));
    assert_eq!(late.do_step(0.0, 2.0), ERROR, "past the stop time");
    assert!(late.logged(&["stop time"]));
}

/// The bytes of `state`, serialized by `instance`.
///
/// # Safety
/// `state` must be a state of `instance`, not yet freed.
unsafe fn serialized(instance: &Instance, state: fmi2FMUstate) -> Vec<u8> {
    let binding = &controller().binding;
    let mut size = 0usize;
    assert_eq!(
        binding.fmi2SerializedFMUstateSize(instance.component, state, &mut size),
        OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        binding.fmi2SerializeFMUstate(
            instance.component,
            state,
            bytes.as_mut_ptr() as *mut fmi2Byte,
            size
        ),
        OK
    );
    bytes
}

/// The command and the inputs after one more step of 1 s from `time`, with the seat's
/// velocity set to `seat_velocity` first.
fn next_step(instance: &Instance, time: f64, seat_velocity: f64) -> [f64; 3] {
    assert_eq!(instance.set_real(&["seat_velocity"], &[seat_velocity]), OK);
    assert_eq!(instance.do_step(time, 1.0), OK);
    ["c2_command", "seat_velocity", "mount_velocity"].map(|name| instance.get_real(name).unwrap())
}

#[test]
fn states_round_trip_and_hostile_serialized_states_are_refused() {
    let fmu = controller();
    let binding = &fmu.binding;
    let instance = instance("controller-states");
    instance.initialize(Some(10.0));
    assert_eq!(
        instance.set_real(&["seat_velocity", "mount_velocity"], &[0.3, -0.1]),
        OK
    );
    assert_eq!(instance.do_step(0.0, 1.0), OK);
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        assert_eq!(binding.fmi2GetFMUstate(instance.component, &mut state), OK);
        let bytes = serialized(&instance, state);
        let size = bytes.len();
        // Restored, the saved state takes the next step as the original did.
        let original = next_step(&instance, 1.0, 0.7);
        assert_eq!(instance.set_real(&["seat_velocity"], &[-0.9]), OK);
        assert_eq!(binding.fmi2SetFMUstate(instance.component, state), OK);
        assert_eq!(instance.get_real("seat_velocity"), Ok(0.3));
        assert_eq!(instance.get_real("mount_velocity"), Ok(-0.1));
        let replayed = next_step(&instance, 1.0, 0.7);
        assert_eq!(original.map(f64::to_bits), replayed.map(f64::to_bits));
        assert_ne!(original[0], 0.0);
        // Deserialized into a fresh instance, the same.
        let fresh = instance_named("deserialized");
        fresh.initialize(Some(10.0));
        let mut copy: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            binding.fmi2DeSerializeFMUstate(
                fresh.component,
                bytes.as_ptr() as *const fmi2Byte,
                size,
                &mut copy
            ),
            OK
        );
        assert_eq!(binding.fmi2SetFMUstate(fresh.component, copy), OK);
        let from_bytes = next_step(&fresh, 1.0, 0.7);
        assert_eq!(original.map(f64::to_bits), from_bytes.map(f64::to_bits));
        binding.fmi2FreeFMUstate(fresh.component, &mut copy);
        // Every byte flipped in turn, and truncations: each is refused or gives a state that
        // serializes back to the same bytes, and the process goes on.
        let mut refused = 0;
        for index in 0..bytes.len() {
            let mut hostile = bytes.clone();
            hostile[index] ^= 0xA5;
            let mut restored: fmi2FMUstate = std::ptr::null_mut();
            let status = binding.fmi2DeSerializeFMUstate(
                instance.component,
                hostile.as_ptr() as *const fmi2Byte,
                hostile.len(),
                &mut restored,
            );
            if status == OK {
                assert_eq!(
                    serialized(&instance, restored),
                    hostile,
                    "byte {index} flipped: accepted, but it serializes to other bytes"
                );
                binding.fmi2FreeFMUstate(instance.component, &mut restored);
            } else {
                refused += 1;
            }
        }
        assert!(
            refused > bytes.len() / 4,
            "{refused} of {} refused",
            bytes.len()
        );
        for length in [0, 1, 8, 26, size - 1] {
            let fresh = instance_named(&format!("truncated-{length}"));
            let mut restored: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(
                binding.fmi2DeSerializeFMUstate(
                    fresh.component,
                    bytes.as_ptr() as *const fmi2Byte,
                    length,
                    &mut restored
                ),
                ERROR
            );
        }
        binding.fmi2FreeFMUstate(instance.component, &mut state);
    }
}

#[test]
fn instances_on_two_threads_are_independent() {
    let run = |name: String, gain: f64| {
        let instance = instance(&name);
        assert_eq!(instance.set_real(&["skyhook_gain"], &[gain]), OK);
        instance.initialize(None);
        let mut commands = Vec::new();
        for step in 0..1000 {
            let velocity = (f64::from(step) * 0.01).sin();
            assert_eq!(
                instance.set_real(&["seat_velocity", "mount_velocity"], &[velocity, 0.1]),
                OK
            );
            assert_eq!(instance.do_step(f64::from(step) * 0.002, 0.002), OK);
            commands.push(instance.get_real("c2_command").unwrap().to_bits());
        }
        commands
    };
    let alone = run("controller-alone".into(), 3000.0);
    let (together, other) = std::thread::scope(|scope| {
        let a = scope.spawn(|| run("controller-thread-a".into(), 3000.0));
        let b = scope.spawn(|| run("controller-thread-b".into(), 500.0));
        (a.join().unwrap(), b.join().unwrap())
    });
    assert_eq!(alone, together);
    assert_ne!(alone, other);
}

#[test]
fn debug_logging_accepts_declared_categories_only() {
    let instance = instance("controller-logging");
    let binding = &controller().binding;
    let unknown = CString::new("logEverything").unwrap();
    unsafe {
        assert_eq!(
            binding.fmi2SetDebugLogging(instance.component, 1, 1, &unknown.as_ptr()),
            ERROR
        );
    }
    assert!(instance.logged(&["unknown log category", "logEverything"]));
}
