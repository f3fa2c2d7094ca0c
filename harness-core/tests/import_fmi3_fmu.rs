//! The importer against an FMI 3.0 Co-Simulation FMU that is not ours: the Dahlquist test
//! equation x' = -k x of `tests/fmus/dahlquist3/`, written in C from the text of the standard
//! and built here with gcc. It advances x exactly over each step, so the tests have exact
//! answers; it has Float64, Float32, Int32, UInt8 and Boolean variables, and it ends the
//! simulation itself at `stop_after` (fmi3DoStep's terminateSimulation), so that each of the
//! importer's FMI 3.0 paths runs.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use harness_core::fmu::{
    fmi3_platform, open, simulate, Assignment, Experiment, Fmi3Type, Fmu, Session, Trace, ValueType,
};

/// The instantiation token in `modelDescription.xml`, which the C code checks.
const TOKEN: &str = "{0c6f3e52-8a1d-4e27-b5c9-3f4d2a1b7e60}";

struct Built {
    _directory: tempfile::TempDir,
    folder: PathBuf,
    archive: PathBuf,
}

fn source_folder() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fmus/dahlquist3")
}

/// Builds the FMU, its description edited by `edit`, unpacked and packed.
fn build_with_description(edit: impl FnOnce(String) -> String) -> Built {
    let directory = tempfile::Builder::new()
        .prefix("dahlquist3-fmu")
        .tempdir()
        .unwrap();
    let folder = directory.path().join("Dahlquist3");
    let library_entry = format!(
        "binaries/{}/Dahlquist3{}",
        fmi3_platform(),
        std::env::consts::DLL_SUFFIX
    );
    let library = folder.join(&library_entry);
    std::fs::create_dir_all(library.parent().unwrap()).unwrap();
    let output = Command::new("gcc")
        .args(["-shared", "-fPIC", "-O2", "-fvisibility=hidden", "-o"])
        .arg(&library)
        .arg(source_folder().join("dahlquist3.c"))
        .arg("-lm")
        .output()
        .expect("gcc builds the FMI 3.0 test FMU (install gcc)");
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let description =
        edit(std::fs::read_to_string(source_folder().join("modelDescription.xml")).unwrap());
    std::fs::write(folder.join("modelDescription.xml"), &description).unwrap();
    let archive = directory.path().join("Dahlquist3.fmu");
    use zip::write::SimpleFileOptions;
    let options = SimpleFileOptions::default();
    let mut writer = zip::ZipWriter::new(std::fs::File::create(&archive).unwrap());
    writer.start_file("modelDescription.xml", options).unwrap();
    writer.write_all(description.as_bytes()).unwrap();
    writer.start_file(&library_entry, options).unwrap();
    writer.write_all(&std::fs::read(&library).unwrap()).unwrap();
    writer.finish().unwrap();
    Built {
        _directory: directory,
        folder,
        archive,
    }
}

fn build() -> Built {
    build_with_description(|xml| xml)
}

fn run(fmu: &Fmu, texts: &[&str], stop: f64, step: f64) -> Result<Trace, String> {
    let assignments = texts
        .iter()
        .map(|text| Assignment::parse(&fmu.info, text))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|error| error.to_string())?;
    let experiment = Experiment::new(0.0, stop, step).unwrap();
    simulate(fmu, &assignments, &experiment, &[]).map_err(|error| error.to_string())
}

fn column<'a>(trace: &'a Trace, name: &str) -> &'a [f64] {
    trace.column(name).unwrap()
}

#[test]
fn the_archive_and_the_folder_open_as_fmi3_with_every_type() {
    let built = build();
    for path in [&built.archive, &built.folder] {
        let info = open(path).unwrap().info;
        assert!(info.is_fmi3());
        assert_eq!(info.fmi_version, "3.0");
        assert_eq!(info.guid, TOKEN);
        assert_eq!(info.default_step_size, Some(0.1));
        let types: Vec<(&str, Option<Fmi3Type>, ValueType)> = info
            .variables
            .iter()
            .map(|variable| {
                (
                    variable.name.as_str(),
                    variable.fmi3_type,
                    variable.value_type,
                )
            })
            .collect();
        assert_eq!(types.len(), 11);
        assert_eq!(
            types[9],
            ("percent", Some(Fmi3Type::UInt8), ValueType::Integer)
        );
        assert_eq!(
            types[10],
            ("x_single", Some(Fmi3Type::Float32), ValueType::Real)
        );
        assert_eq!(
            types[6],
            ("negate", Some(Fmi3Type::Boolean), ValueType::Boolean)
        );
        // The declared type's unit.
        assert_eq!(info.variable("k").unwrap().unit.as_deref(), Some("1/s"));
        let outputs: Vec<&str> = info.outputs().iter().map(|v| v.name.as_str()).collect();
        assert_eq!(outputs, ["x", "der_x", "step_count", "x_single"]);
    }
}

#[test]
fn a_run_is_the_exact_solution_in_every_type() {
    let built = build();
    let fmu = open(&built.archive).unwrap();
    let trace = run(
        &fmu,
        &["k=2", "x0=3", "percent=50", "negate=true"],
        1.0,
        0.1,
    )
    .unwrap();
    assert_eq!(trace.times.len(), 11);
    for (row, &time) in trace.times.iter().enumerate() {
        let exact = -0.5 * 3.0 * (-2.0 * time).exp();
        let x = column(&trace, "x")[row];
        assert!(
            (x - exact).abs() <= 1e-14 * exact.abs(),
            "t = {time}: {x} against {exact}"
        );
        assert_eq!(column(&trace, "der_x")[row], -2.0 * x);
        assert_eq!(column(&trace, "step_count")[row], row as f64);
        assert_eq!(column(&trace, "x_single")[row], f64::from(x as f32));
    }
}

#[test]
fn a_session_runs_again_after_fmi3_reset_with_the_same_numbers() {
    let built = build();
    let fmu = open(&built.archive).unwrap();
    let mut session = Session::new(&fmu, &[]).unwrap();
    let experiment = Experiment::new(0.0, 1.0, 0.1).unwrap();
    let set = [Assignment::parse(&fmu.info, "k=0.5").unwrap()];
    let first = session.run(&set, &experiment).unwrap();
    let second = session.run(&set, &experiment).unwrap();
    assert_eq!(first.columns, second.columns);
    let defaults = session.run(&[], &experiment).unwrap();
    assert_ne!(defaults.columns, first.columns, "the reset restored k = 1");
}

#[test]
fn the_model_ending_the_simulation_ends_the_run_where_it_ended() {
    let built = build();
    let fmu = open(&built.archive).unwrap();
    let trace = run(&fmu, &["stop_after=0.55"], 1.0, 0.1).unwrap();
    assert_eq!(trace.terminated_at, Some(0.55));
    assert_eq!(*trace.times.last().unwrap(), 0.55);
    let x = *column(&trace, "x").last().unwrap();
    assert!((x - (-0.55f64).exp()).abs() < 1e-14, "{x}");
}

#[test]
fn a_value_its_type_cannot_hold_and_a_refused_call_are_errors_naming_fmi3() {
    let built = build();
    let fmu = open(&built.archive).unwrap();
    let error = run(&fmu, &["percent=300"], 1.0, 0.1).unwrap_err();
    assert!(
        error.contains("fmi3Set") && error.contains("does not fit") && error.contains("UInt8"),
        "{error}"
    );
    // The FMU's own refusal and message: k below its minimum, checked by the FMU after the
    // description's min is lifted.
    let unbounded =
        build_with_description(|xml| xml.replace(" start=\"1\" min=\"0\"", " start=\"1\""));
    let fmu = open(&unbounded.archive).unwrap();
    let error = run(&fmu, &["k=-1"], 1.0, 0.1).unwrap_err();
    assert!(
        error.contains("fmi3Set failed")
            && error.contains("fmi3Error")
            && error.contains("-1 is not allowed"),
        "{error}"
    );
}

#[test]
fn a_wrong_instantiation_token_is_the_fmus_own_refusal() {
    let built = build_with_description(|xml| xml.replace(TOKEN, "{not-this-binary}"));
    let fmu = open(&built.archive).unwrap();
    let error = match Session::new(&fmu, &[]) {
        Ok(_) => panic!("instantiated with a wrong token"),
        Err(error) => error.to_string(),
    };
    assert!(
        error.contains("fmi3InstantiateCoSimulation failed")
            && error.contains("wrong instantiation token"),
        "{error}"
    );
}

#[test]
fn a_library_without_fmi3_functions_is_refused_naming_them() {
    // The FMI 2.0 Dahlquist's library in an FMI 3.0 archive.
    let built = build();
    let library = built.folder.join(format!(
        "binaries/{}/Dahlquist3{}",
        fmi3_platform(),
        std::env::consts::DLL_SUFFIX
    ));
    let output = Command::new("gcc")
        .args(["-shared", "-fPIC", "-O2", "-o"])
        .arg(&library)
        .arg(source_folder().join("../dahlquist/dahlquist.c"))
        .arg("-lm")
        .output()
        .unwrap();
    assert!(output.status.success());
    let error = open(&built.folder).unwrap_err().to_string();
    assert!(
        error.contains(
            "does not export the FMI 3.0 Co-Simulation functions fmi3InstantiateCoSimulation"
        ),
        "{error}"
    );
}
