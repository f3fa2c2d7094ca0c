//! Shared helpers of the harness's integration tests.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

/// The workspace root (`WORKSPACE_ROOT`, set in `.cargo/config.toml`).
pub fn workspace_root() -> PathBuf {
    PathBuf::from(env!("WORKSPACE_ROOT"))
}

/// This project's FMU, packed from the current code once per test binary
/// (`cargo xtask pack`, a no-op build when nothing changed).
pub fn packed_fmu() -> &'static Path {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let root = workspace_root();
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let output = Command::new(cargo)
            .current_dir(&root)
            .args(["run", "--quiet", "--release", "-p", "xtask", "--", "pack"])
            .output()
            .expect("running cargo xtask pack");
        assert!(
            output.status.success(),
            "cargo xtask pack failed: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        root.join("dist").join("SeatHarvester.fmu")
    })
}

/// What is left in `folder` (a temporary folder that should be empty after a run).
pub fn entries_left(folder: &Path) -> Vec<PathBuf> {
    std::fs::read_dir(folder)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .collect()
}

/// Writes a zip archive with the given entries.
pub fn write_zip(path: &Path, entries: &[(&str, &[u8])]) {
    use std::io::Write;
    let mut archive = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    for (name, bytes) in entries {
        archive
            .start_file(*name, zip::write::SimpleFileOptions::default())
            .unwrap();
        archive.write_all(bytes).unwrap();
    }
    archive.finish().unwrap();
}

/// The harness binary with arguments; returns (success, stdout, stderr).
pub fn harness(arguments: &[&str]) -> (bool, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_harness"))
        .current_dir(workspace_root())
        .args(arguments)
        .output()
        .expect("running the harness binary");
    (
        output.status.success(),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// Builds the Oscillator test FMU into `folder` and returns the .fmu's path.
pub fn oscillator(folder: &Path) -> PathBuf {
    oscillator_with(folder, &[], |binary| binary)
}

/// Builds the Oscillator test FMU into `folder` with extra gcc `flags`, packing the binary
/// as `change` returns it, and returns the .fmu's path.
pub fn oscillator_with(
    folder: &Path,
    flags: &[&str],
    change: impl FnOnce(Vec<u8>) -> Vec<u8>,
) -> PathBuf {
    let source = workspace_root().join("tests/fmus/oscillator");
    let library = folder.join("binaries/linux64/Oscillator.so");
    std::fs::create_dir_all(library.parent().unwrap()).unwrap();
    let status = Command::new("gcc")
        .args(["-shared", "-fPIC", "-O2", "-fvisibility=hidden"])
        .args(flags)
        .arg("-o")
        .arg(&library)
        .arg(source.join("oscillator.c"))
        .arg("-lm")
        .status()
        .expect("running gcc");
    assert!(status.success());
    let fmu = folder.join("Oscillator.fmu");
    let description = std::fs::read(source.join("modelDescription.xml")).unwrap();
    let binary = change(std::fs::read(&library).unwrap());
    write_zip(
        &fmu,
        &[
            ("modelDescription.xml", &description),
            ("binaries/linux64/Oscillator.so", &binary),
        ],
    );
    fmu
}

/// A folder system `folder/system` of one component, "oscillator", from
/// `tests/fmus/one_component.ssd`: `fmu` copied to `resources/Oscillator.fmu`, the component's
/// source `source` (relative to the system's folder) and its parameter values `parameters`
/// (ssv:Parameter elements); returns the system's folder.
pub fn one_component_system(folder: &Path, fmu: &Path, source: &str, parameters: &str) -> PathBuf {
    let system = folder.join("system");
    std::fs::create_dir_all(system.join("resources")).unwrap();
    std::fs::copy(fmu, system.join("resources/Oscillator.fmu")).unwrap();
    let template =
        std::fs::read_to_string(workspace_root().join("tests/fmus/one_component.ssd")).unwrap();
    let ssd = template
        .replace("COMPONENT", "oscillator")
        .replace("SOURCE", source)
        .replace("PARAMETERS", parameters);
    std::fs::write(system.join("SystemStructure.ssd"), ssd).unwrap();
    system
}

/// [`one_component_system`] of the Oscillator built into `folder`.
pub fn folder_system(folder: &Path, source: &str, parameters: &str) -> PathBuf {
    one_component_system(folder, &oscillator(folder), source, parameters)
}

/// The design run of the GA tests over the Oscillator: two variables, a small population,
/// a short run.
pub const OSCILLATOR_DESIGN: [&str; 14] = [
    "--var",
    "damping=1:40",
    "--var",
    "mass=1:4",
    "--output",
    "position",
    "--population",
    "30",
    "--generations",
    "20",
    "--stop",
    "2",
    "--step",
    "0.01",
];
