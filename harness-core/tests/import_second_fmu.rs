//! The importer against a second, independent FMU, so that it is not tuned to our one model.
//!
//! The FMU is the Dahlquist test equation x' = -k x, x(0) = x0, written in C in
//! `tests/fmus/dahlquist/` (with the FMI 2.0 types of `tests/fmus/fmi2_types.h`) and built
//! here at test time with gcc into a temporary folder, both unpacked and packed as
//! `Dahlquist.fmu`. It advances x exactly over each step,
//! x(t + h) = x(t) exp(-k h), so the tests have exact answers. It also has a Boolean
//! parameter (`negate`), an Integer parameter (`euler_substeps`: explicit Euler instead of the
//! exact step) and an Integer output (`step_count`), and it ends the simulation itself at
//! `stop_after` (fmi2Discard with fmi2Terminated), so that the importer's Integer, Boolean
//! and early-termination paths all run.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use approx::assert_relative_eq;
use harness_core::fmu::{
    open, simulate, Assignment, Experiment, Fmu, FmuError, Session, Trace, Value, ValueType,
};

/// The GUID in `modelDescription.xml`, which the C code checks in fmi2Instantiate.
const GUID: &str = "{7d3f2a91-5c4e-4b8a-9f06-d1e2c3b4a596}";

// ---- Building the FMU ------------------------------------------------------------------------

/// A Dahlquist FMU built for one test; the temporary folder goes when this is dropped.
struct Built {
    _directory: tempfile::TempDir,
    /// The unpacked FMU: `modelDescription.xml` and `binaries/<platform>/Dahlquist.<so>`.
    folder: PathBuf,
    /// The same files packed as `Dahlquist.fmu`.
    archive: PathBuf,
}

fn source_folder() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fmus/dahlquist")
}

/// The FMI 2.0 binaries folder of this platform (as the `fmi` crate looks it up).
fn platform_folder() -> &'static str {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") | ("linux", "aarch64") => "linux64",
        ("linux", "x86") => "linux32",
        ("macos", _) => "darwin64",
        (os, arch) => {
            panic!("the Dahlquist test FMU is built with gcc for Linux or macOS, not {os}/{arch}")
        }
    }
}

/// Builds the FMU from the sources as they are.
fn build() -> Built {
    build_with_description(|xml| xml)
}

/// Builds the FMU with an edited model description (same binary).
fn build_with_description(edit: impl FnOnce(String) -> String) -> Built {
    let directory = tempfile::Builder::new()
        .prefix("dahlquist-fmu")
        .tempdir()
        .expect("creating a temporary folder");
    let folder = directory.path().join("Dahlquist");
    let library_entry = format!(
        "binaries/{}/Dahlquist{}",
        platform_folder(),
        std::env::consts::DLL_SUFFIX
    );
    let library = folder.join(&library_entry);
    std::fs::create_dir_all(library.parent().unwrap()).unwrap();
    compile(&source_folder().join("dahlquist.c"), &library);

    let description_path = source_folder().join("modelDescription.xml");
    let description = std::fs::read_to_string(&description_path)
        .unwrap_or_else(|error| panic!("reading {}: {error}", description_path.display()));
    let description = edit(description);
    std::fs::write(folder.join("modelDescription.xml"), &description).unwrap();

    let archive = directory.path().join("Dahlquist.fmu");
    pack(
        &archive,
        &description,
        &library_entry,
        &std::fs::read(&library).unwrap(),
    );
    Built {
        _directory: directory,
        folder,
        archive,
    }
}

/// `gcc -shared -fPIC -O2 -o <library> <source> -lm`; a missing gcc fails the test loudly.
fn compile(source: &Path, library: &Path) {
    let result = Command::new("gcc")
        .args(["-shared", "-fPIC", "-O2", "-o"])
        .arg(library)
        .arg(source)
        .arg("-lm")
        .output();
    let output = match result {
        Ok(output) => output,
        Err(error) if error.kind() == std::io::ErrorKind::NotFound => panic!(
            "gcc was not found on PATH: these tests build their second FMU from {} at test time \
             and need a C compiler named gcc (install it, e.g. `apt-get install gcc`)",
            source.display()
        ),
        Err(error) => panic!("could not run gcc: {error}"),
    };
    assert!(
        output.status.success(),
        "gcc could not compile {}:\n{}",
        source.display(),
        String::from_utf8_lossy(&output.stderr)
    );
}

/// Packs the model description and the library into an .fmu (a zip archive).
fn pack(archive: &Path, description: &str, library_entry: &str, library: &[u8]) {
    use zip::write::SimpleFileOptions;
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let mut writer = zip::ZipWriter::new(std::fs::File::create(archive).unwrap());
    writer.start_file("modelDescription.xml", options).unwrap();
    writer.write_all(description.as_bytes()).unwrap();
    writer.add_directory("binaries/", options).unwrap();
    writer
        .add_directory(format!("binaries/{}/", platform_folder()), options)
        .unwrap();
    writer
        .start_file(library_entry, options.unix_permissions(0o755))
        .unwrap();
    writer.write_all(library).unwrap();
    writer.finish().unwrap();
}

// ---- Running it ------------------------------------------------------------------------------

fn open_fmu(path: &Path) -> Fmu {
    open(path).unwrap_or_else(|error| panic!("opening {}: {error}", path.display()))
}

fn assignments(fmu: &Fmu, texts: &[&str]) -> Vec<Assignment> {
    texts
        .iter()
        .map(|text| {
            Assignment::parse(&fmu.info, text)
                .unwrap_or_else(|error| panic!("--set {text}: {error}"))
        })
        .collect()
}

/// A run from 0 to `stop` with step `step`, recording every output.
fn run(fmu: &Fmu, texts: &[&str], stop: f64, step: f64) -> Trace {
    let experiment = Experiment::new(0.0, stop, step).unwrap();
    simulate(fmu, &assignments(fmu, texts), &experiment, &[])
        .unwrap_or_else(|error| panic!("simulating with {texts:?}: {error}"))
}

fn column<'a>(trace: &'a Trace, name: &str) -> &'a [f64] {
    trace
        .column(name)
        .unwrap_or_else(|| panic!("no column {name} in the trace; it has {:?}", trace.names))
}

/// The times 0, step, 2 step, ..., as the master computes them.
fn grid(step: f64, rows: usize) -> Vec<f64> {
    (0..rows).map(|row| row as f64 * step).collect()
}

// ---- 1. Opening ------------------------------------------------------------------------------

/// What `fmu.info` must say of one variable.
struct Expected {
    name: &'static str,
    value_reference: u32,
    value_type: ValueType,
    causality: &'static str,
    variability: &'static str,
    initial: Option<&'static str>,
    start: Option<&'static str>,
    min: Option<f64>,
    unit: Option<&'static str>,
}

#[rustfmt::skip]
const VARIABLES: [Expected; 9] = [
    Expected { name: "time", value_reference: 0, value_type: ValueType::Real, causality: "independent", variability: "continuous", initial: None, start: None, min: None, unit: Some("s") },
    Expected { name: "x", value_reference: 1, value_type: ValueType::Real, causality: "output", variability: "continuous", initial: Some("calculated"), start: None, min: None, unit: None },
    Expected { name: "der_x", value_reference: 2, value_type: ValueType::Real, causality: "output", variability: "continuous", initial: Some("calculated"), start: None, min: None, unit: Some("1/s") },
    Expected { name: "k", value_reference: 3, value_type: ValueType::Real, causality: "parameter", variability: "fixed", initial: Some("exact"), start: Some("1"), min: Some(0.0), unit: Some("1/s") },
    Expected { name: "x0", value_reference: 4, value_type: ValueType::Real, causality: "parameter", variability: "fixed", initial: Some("exact"), start: Some("1"), min: None, unit: None },
    Expected { name: "stop_after", value_reference: 5, value_type: ValueType::Real, causality: "parameter", variability: "fixed", initial: Some("exact"), start: Some("0"), min: Some(0.0), unit: Some("s") },
    Expected { name: "negate", value_reference: 6, value_type: ValueType::Boolean, causality: "parameter", variability: "fixed", initial: Some("exact"), start: Some("false"), min: None, unit: None },
    Expected { name: "euler_substeps", value_reference: 7, value_type: ValueType::Integer, causality: "parameter", variability: "fixed", initial: Some("exact"), start: Some("0"), min: Some(0.0), unit: None },
    Expected { name: "step_count", value_reference: 8, value_type: ValueType::Integer, causality: "output", variability: "discrete", initial: Some("calculated"), start: None, min: None, unit: None },
];

#[test]
fn the_archive_and_the_unpacked_folder_both_open_and_list_the_variables() {
    let built = build();
    for path in [&built.archive, &built.folder] {
        let fmu = open_fmu(path);
        let info = &fmu.info;
        let place = path.display();
        assert_eq!(info.fmi_version, "2.0", "{place}");
        assert_eq!(info.model_name, "Dahlquist", "{place}");
        assert_eq!(info.guid, GUID, "{place}");
        let capabilities = info.co_simulation.as_ref().expect("a CoSimulation element");
        assert_eq!(capabilities.model_identifier, "Dahlquist");
        assert!(capabilities.can_handle_variable_communication_step_size);
        assert!(!capabilities.can_get_and_set_fmu_state);
        assert!(!capabilities.can_serialize_fmu_state);
        assert_eq!(info.default_start_time, Some(0.0));
        assert_eq!(info.default_stop_time, Some(1.0));
        assert_eq!(info.default_step_size, Some(0.1));

        let names: Vec<&str> = info
            .variables
            .iter()
            .map(|variable| variable.name.as_str())
            .collect();
        let expected_names: Vec<&str> = VARIABLES.iter().map(|expected| expected.name).collect();
        assert_eq!(names, expected_names, "{place}");
        for expected in &VARIABLES {
            let variable = info.variable(expected.name).unwrap();
            let context = format!("{place}: variable {}", expected.name);
            assert_eq!(
                variable.value_reference, expected.value_reference,
                "{context}"
            );
            assert_eq!(variable.value_type, expected.value_type, "{context}");
            assert_eq!(variable.causality, expected.causality, "{context}");
            assert_eq!(variable.variability, expected.variability, "{context}");
            assert_eq!(variable.initial.as_deref(), expected.initial, "{context}");
            assert_eq!(variable.start.as_deref(), expected.start, "{context}");
            assert_eq!(variable.min, expected.min, "{context}");
            assert_eq!(variable.max, None, "{context}");
            assert_eq!(variable.unit.as_deref(), expected.unit, "{context}");
            assert!(
                variable.description.is_some(),
                "{context}: the description is read"
            );
            assert_eq!(
                variable.is_output(),
                expected.causality == "output",
                "{context}"
            );
            assert_eq!(
                variable.is_settable(),
                expected.causality == "parameter",
                "{context}"
            );
            assert_eq!(
                variable.is_fixed(),
                expected.variability == "fixed",
                "{context}"
            );
        }
        let outputs: Vec<&str> = info
            .outputs()
            .iter()
            .map(|variable| variable.name.as_str())
            .collect();
        assert_eq!(outputs, ["x", "der_x", "step_count"], "{place}");
    }
}

// ---- 2. The exact answer ---------------------------------------------------------------------

#[test]
fn x_is_the_exact_exponential_decay_at_every_communication_point() {
    let built = build();
    let fmu = open_fmu(&built.archive);
    let trace = run(&fmu, &["k=2", "x0=3"], 1.0, 0.1);

    assert_eq!(trace.names, ["x", "der_x", "step_count"]);
    assert_eq!(trace.times.len(), 11);
    assert_eq!(trace.times, grid(0.1, 11));
    assert_eq!(trace.times.last(), Some(&1.0));
    assert_eq!(trace.terminated_at, None);
    for (row, &time) in trace.times.iter().enumerate() {
        let exact = 3.0 * (-2.0 * time).exp();
        assert_relative_eq!(column(&trace, "x")[row], exact, max_relative = 1e-12);
        assert_relative_eq!(
            column(&trace, "der_x")[row],
            -2.0 * exact,
            max_relative = 1e-12
        );
    }

    // The unpacked folder runs the same binary: the same trace, bit for bit.
    let from_folder = run(&open_fmu(&built.folder), &["k=2", "x0=3"], 1.0, 0.1);
    assert_eq!(from_folder, trace);
}

#[test]
fn a_step_that_does_not_divide_the_interval_ends_with_a_shorter_step_at_the_stop_time() {
    let built = build();
    let fmu = open_fmu(&built.archive);
    let trace = run(&fmu, &["k=2", "x0=3"], 1.0, 0.3);

    assert_eq!(trace.times.len(), 5);
    assert_relative_eq!(trace.times[3], 0.9, max_relative = 1e-15);
    assert_eq!(trace.times[4], 1.0);
    assert_eq!(column(&trace, "step_count"), [0.0, 1.0, 2.0, 3.0, 4.0]);
    for (row, &time) in trace.times.iter().enumerate() {
        assert_relative_eq!(
            column(&trace, "x")[row],
            3.0 * (-2.0 * time).exp(),
            max_relative = 1e-12
        );
    }
}

// ---- 3. Boolean and Integer variables --------------------------------------------------------

#[test]
fn the_boolean_parameter_negate_flips_the_sign_of_the_outputs() {
    let built = build();
    let fmu = open_fmu(&built.archive);
    for (text, sign) in [
        ("negate=true", -1.0),
        ("negate=1", -1.0),
        ("negate=false", 1.0),
        ("negate=0", 1.0),
    ] {
        let trace = run(&fmu, &["k=2", "x0=3", text], 1.0, 0.1);
        assert_eq!(trace.times.len(), 11, "{text}");
        for (row, &time) in trace.times.iter().enumerate() {
            let exact = 3.0 * (-2.0 * time).exp();
            assert_relative_eq!(column(&trace, "x")[row], sign * exact, max_relative = 1e-12);
            assert_relative_eq!(
                column(&trace, "der_x")[row],
                -2.0 * sign * exact,
                max_relative = 1e-12
            );
        }
    }
    // Recording the Boolean parameter itself goes through fmi2GetBoolean.
    let experiment = Experiment::new(0.0, 0.3, 0.1).unwrap();
    let outputs = ["negate".to_string(), "x".to_string()];
    let trace = simulate(
        &fmu,
        &assignments(&fmu, &["negate=true"]),
        &experiment,
        &outputs,
    )
    .unwrap();
    assert_eq!(trace.names, outputs);
    assert_eq!(column(&trace, "negate"), [1.0; 4]);
    assert_eq!(
        column(&trace, "x")[0],
        -1.0,
        "x0 and k keep their start values"
    );
}

#[test]
fn the_integer_output_counts_steps_and_the_integer_parameter_switches_to_euler() {
    let built = build();
    let fmu = open_fmu(&built.archive);

    let exact = run(&fmu, &["k=2", "x0=3"], 1.0, 0.1);
    let counts: Vec<f64> = (0..=10).map(f64::from).collect();
    assert_eq!(column(&exact, "step_count"), counts);

    // Four explicit Euler steps of 0.025 per communication step: x_n = 3 (1 - 2 * 0.025)^(4 n).
    let euler = run(&fmu, &["k=2", "x0=3", "euler_substeps=4"], 1.0, 0.1);
    assert_eq!(column(&euler, "step_count"), counts);
    for (row, &value) in column(&euler, "x").iter().enumerate() {
        assert_relative_eq!(
            value,
            3.0 * 0.95_f64.powi(4 * row as i32),
            max_relative = 1e-12
        );
    }
    // Euler is not the exact answer: the parameter did reach the FMU.
    assert!((column(&euler, "x")[10] - column(&exact, "x")[10]).abs() > 1e-3);

    // Recording the Integer parameter and output, in the order asked for.
    let experiment = Experiment::new(0.0, 0.5, 0.1).unwrap();
    let outputs = ["step_count".to_string(), "euler_substeps".to_string()];
    let trace = simulate(
        &fmu,
        &assignments(&fmu, &["euler_substeps=7"]),
        &experiment,
        &outputs,
    )
    .unwrap();
    assert_eq!(trace.names, outputs);
    assert_eq!(column(&trace, "step_count"), [0.0, 1.0, 2.0, 3.0, 4.0, 5.0]);
    assert_eq!(column(&trace, "euler_substeps"), [7.0; 6]);
}

// ---- 4. The FMU ends the run -----------------------------------------------------------------

#[test]
fn stop_after_ends_the_run_early_at_the_last_successful_time() {
    let built = build();
    let fmu = open_fmu(&built.archive);

    // Between communication points: the FMU reaches 0.45, and the master records there.
    let trace = run(&fmu, &["k=2", "x0=3", "stop_after=0.45"], 1.0, 0.1);
    assert_eq!(trace.terminated_at, Some(0.45));
    let mut expected_times = grid(0.1, 5);
    expected_times.push(0.45);
    assert_eq!(trace.times, expected_times);
    assert_eq!(trace.times.last(), trace.terminated_at.as_ref());
    assert_relative_eq!(
        *column(&trace, "x").last().unwrap(),
        3.0 * (-0.9_f64).exp(),
        max_relative = 1e-12
    );
    assert_eq!(column(&trace, "step_count"), [0.0, 1.0, 2.0, 3.0, 4.0, 4.0]);
    for name in &trace.names {
        assert_eq!(
            column(&trace, name).len(),
            trace.times.len(),
            "column {name}"
        );
    }

    // On a communication point: nothing more is reached, so no row is repeated.
    let trace = run(&fmu, &["k=2", "x0=3", "stop_after=0.4"], 1.0, 0.1);
    assert_eq!(trace.terminated_at, Some(0.4));
    assert_eq!(trace.times, grid(0.1, 5));

    // At the stop time itself the run is not cut short.
    let trace = run(&fmu, &["k=2", "x0=3", "stop_after=1"], 1.0, 0.1);
    assert_eq!(trace.terminated_at, None);
    assert_eq!(trace.times.len(), 11);
}

#[test]
fn a_component_that_ends_the_run_ends_the_systems_run_where_every_component_arrived() {
    use harness_core::cosim::{Algorithm, Options};
    use harness_core::simulation::{record, SystemSimulation};
    let built = build();
    let folder = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(folder.path().join("resources")).unwrap();
    std::fs::copy(
        &built.archive,
        folder.path().join("resources/Dahlquist.fmu"),
    )
    .unwrap();
    let parameters = [("k", 2.0), ("x0", 3.0), ("stop_after", 0.45)]
        .map(|(name, value)| {
            format!("<ssv:Parameter name=\"{name}\"><ssv:Real value=\"{value}\"/></ssv:Parameter>")
        })
        .concat();
    let template = std::fs::read_to_string(source_folder().join("../one_component.ssd")).unwrap();
    let ssd = template
        .replace("COMPONENT", "decay")
        .replace("SOURCE", "resources/Dahlquist.fmu")
        .replace("PARAMETERS", &parameters);
    std::fs::write(folder.path().join("SystemStructure.ssd"), ssd).unwrap();
    let system = harness_core::cosim::load(folder.path(), &Default::default()).unwrap();
    let experiment = Experiment::new(0.0, 1.0, 0.1).unwrap();
    let options = Options {
        experiment,
        algorithm: Algorithm::Jacobi,
        order: None,
    };
    let mut simulation = SystemSimulation::new(&system, options, &["decay.x".into()]).unwrap();
    // The component reaches 0.45 s inside the step from 0.4 s: the system ends at 0.4 s, the
    // last communication point every component reached, with no row repeated.
    let trace = record(&mut simulation, &[], &experiment).unwrap();
    assert_eq!(trace.terminated_at, Some(0.4));
    assert_eq!(trace.times, grid(0.1, 5));
    assert_relative_eq!(
        *trace.column("decay.x").unwrap().last().unwrap(),
        3.0 * (-0.8_f64).exp(),
        max_relative = 1e-12
    );
    // The same master runs again (through fmi2Reset) to the same end.
    assert_eq!(record(&mut simulation, &[], &experiment).unwrap(), trace);
}

// ---- 5. Bad --set values ---------------------------------------------------------------------

#[test]
fn bad_set_values_are_refused_with_messages_that_say_why() {
    let built = build();
    let fmu = open_fmu(&built.archive);
    let refuse = |text: &str| -> FmuError {
        match Assignment::parse(&fmu.info, text) {
            Ok(assignment) => panic!("--set {text} was accepted as {assignment:?}"),
            Err(error) => error,
        }
    };
    let says = |text: &str, words: &[&str]| {
        let message = refuse(text).to_string();
        for word in words {
            assert!(
                message.contains(word),
                "--set {text}: {message:?} does not say {word:?}"
            );
        }
    };

    // Unknown variables are named, with the model and near names.
    assert!(matches!(refuse("gain=2"), FmuError::UnknownVariable { name, .. } if name == "gain"));
    says("gain=2", &["\"gain\"", "Dahlquist"]);
    says("kk=2", &["\"kk\"", "did you mean k"]);
    // Below a declared minimum, Real and Integer.
    assert!(matches!(refuse("k=-1"), FmuError::BadValue { name, .. } if name == "k"));
    says("k=-1", &["\"k\"", "minimum"]);
    says("stop_after=-0.1", &["stop_after", "minimum"]);
    says("euler_substeps=-3", &["euler_substeps", "minimum"]);
    // Not a parameter.
    says("x=1", &["\"x\"", "output"]);
    says("step_count=2", &["step_count", "output"]);
    says("time=0", &["\"time\"", "independent"]);
    // Not of the variable's type.
    says("negate=maybe", &["negate", "not a Boolean"]);
    says("negate=2", &["negate", "not a Boolean"]);
    says("k=abc", &["\"k\"", "not a real number"]);
    says("x0=inf", &["x0", "not finite"]);
    says(
        "euler_substeps=2.5",
        &["euler_substeps", "not a 32-bit integer"],
    );
    // Not NAME=VALUE.
    assert!(matches!(refuse("k"), FmuError::Settings(_)));

    // Recording an unknown variable is refused before anything runs.
    let experiment = Experiment::new(0.0, 1.0, 0.1).unwrap();
    let error = simulate(&fmu, &[], &experiment, &["y".to_string()]).unwrap_err();
    assert!(
        matches!(error, FmuError::UnknownVariable { ref name, .. } if name == "y"),
        "{error}"
    );
}

#[test]
fn values_that_get_past_the_checks_are_refused_by_the_fmu_with_its_own_message() {
    let built = build();
    let fmu = open_fmu(&built.archive);
    let experiment = Experiment::new(0.0, 1.0, 0.1).unwrap();
    let mut session = Session::new(&fmu, &[]).unwrap();

    // Built by hand, so not checked against the declared minimum.
    let negative_k = Assignment {
        name: "k".into(),
        value_reference: 3,
        value: Value::Real(-1.0),
    };
    let error = session.run(&[negative_k], &experiment).unwrap_err();
    assert!(
        matches!(
            error,
            FmuError::Call {
                call: "fmi2Set",
                ..
            }
        ),
        "{error:?}"
    );
    assert!(
        error.to_string().contains("k = -1 is below its minimum 0"),
        "{error}"
    );

    // An Integer value for a Real variable goes to fmi2SetInteger, which the FMU refuses.
    let wrong_type = Assignment {
        name: "k".into(),
        value_reference: 3,
        value: Value::Integer(2),
    };
    let error = session.run(&[wrong_type], &experiment).unwrap_err();
    assert!(
        error
            .to_string()
            .contains("value reference 3 is not an Integer variable"),
        "{error}"
    );

    // The session is still usable: the next run resets the instance.
    let trace = session
        .run(&assignments(&fmu, &["k=2", "x0=3"]), &experiment)
        .unwrap();
    assert_eq!(trace, run(&fmu, &["k=2", "x0=3"], 1.0, 0.1));
}

#[test]
fn an_fmu_whose_description_has_another_guid_is_refused_at_instantiation() {
    let built =
        build_with_description(|xml| xml.replace(GUID, "{00000000-0000-0000-0000-000000000000}"));
    let fmu = open_fmu(&built.archive);
    let experiment = Experiment::new(0.0, 1.0, 0.1).unwrap();
    let error = simulate(&fmu, &[], &experiment, &[]).unwrap_err();
    assert!(
        matches!(
            error,
            FmuError::Call {
                call: "fmi2Instantiate",
                ..
            }
        ),
        "{error:?}"
    );
    let message = error.to_string();
    assert!(
        message.contains("wrong GUID {00000000-0000-0000-0000-000000000000}"),
        "{message}"
    );
}

// ---- 6. One instance, many runs --------------------------------------------------------------

#[test]
fn one_session_reused_gives_identical_traces() {
    let built = build();
    let fmu = open_fmu(&built.archive);
    let experiment = Experiment::new(0.0, 1.0, 0.1).unwrap();
    let decay = assignments(&fmu, &["k=2", "x0=3", "negate=true", "euler_substeps=3"]);
    let mut session = Session::new(&fmu, &[]).unwrap();

    let first = session.run(&decay, &experiment).unwrap();
    let second = session.run(&decay, &experiment).unwrap();
    assert_eq!(first, second);
    assert_eq!(
        first,
        simulate(&fmu, &decay, &experiment, &[]).unwrap(),
        "a fresh instance agrees"
    );

    // After a reset the start values are back: k = 1, x0 = 1, negate = false, exact steps.
    let defaults = session.run(&[], &experiment).unwrap();
    for (row, &time) in defaults.times.iter().enumerate() {
        assert_relative_eq!(
            column(&defaults, "x")[row],
            (-time).exp(),
            max_relative = 1e-12
        );
    }

    // A run the FMU ended early does not spoil the next one.
    let cut_short = session
        .run(&assignments(&fmu, &["stop_after=0.45"]), &experiment)
        .unwrap();
    assert_eq!(cut_short.terminated_at, Some(0.45));
    let third = session.run(&decay, &experiment).unwrap();
    assert_eq!(third, first);
}
