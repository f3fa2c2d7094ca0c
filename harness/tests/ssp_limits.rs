//! Hostile SSP systems, each built here: nesting deep enough to overflow a recursive walk,
//! more elements or bytes than the limits (each limit raised by its flag), paths and symbolic
//! links leading out of a folder system, and files that are not regular files. Each is
//! refused naming the file and what is wrong, and nothing is left in the temporary folder.

mod common;

use std::path::Path;
use std::process::Command;

/// Runs `harness cosim SYSTEM extra…` in a temporary folder of its own: (success, stderr).
fn cosim(system: &Path, extra: &[&str]) -> (bool, String) {
    let temporary = tempfile::tempdir().unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_harness"))
        .arg("cosim")
        .arg(system)
        .args(["--step", "0.01", "--stop", "0.1"])
        .args(extra)
        .env("TMPDIR", temporary.path())
        .output()
        .unwrap();
    let left = common::entries_left(temporary.path());
    assert!(left.is_empty(), "left {left:?}");
    (
        output.status.success(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

/// A folder system of one Oscillator whose SSD is `ssd` (COMPONENT, SOURCE, PARAMETERS
/// replaced as in `tests/fmus/one_component.ssd`).
fn folder_system(folder: &Path, source: &str, parameters: &str) -> std::path::PathBuf {
    let system = folder.join("system");
    std::fs::create_dir_all(system.join("resources")).unwrap();
    let fmu = common::oscillator(folder);
    std::fs::copy(&fmu, system.join("resources/Oscillator.fmu")).unwrap();
    let template =
        std::fs::read_to_string(common::workspace_root().join("tests/fmus/one_component.ssd"))
            .unwrap();
    let ssd = template
        .replace("COMPONENT", "oscillator")
        .replace("SOURCE", source)
        .replace("PARAMETERS", parameters);
    std::fs::write(system.join("SystemStructure.ssd"), ssd).unwrap();
    system
}

#[test]
fn a_plain_folder_system_runs() {
    let folder = tempfile::tempdir().unwrap();
    let system = folder_system(folder.path(), "resources/Oscillator.fmu", "");
    let (ok, stderr) = cosim(&system, &[]);
    assert!(ok, "{stderr}");
}

#[test]
fn deep_nesting_is_refused_where_it_crosses_the_limit() {
    let folder = tempfile::tempdir().unwrap();
    let system = folder.path().join("deep.ssd");
    let depth = 200_000;
    let mut text = String::from(
        "<?xml version=\"1.0\"?>\n<ssd:SystemStructureDescription version=\"1.0\" name=\"x\">\n",
    );
    text.push_str(&"<a>".repeat(depth));
    text.push_str(&"</a>".repeat(depth));
    text.push_str("\n</ssd:SystemStructureDescription>\n");
    std::fs::write(&system, text).unwrap();
    let (ok, stderr) = cosim(&system, &[]);
    assert!(!ok);
    assert!(
        stderr.contains("deep.ssd")
            && stderr.contains("nested deeper than 64")
            && stderr.contains("--max-ssp-depth"),
        "{stderr}"
    );
    assert!(!stderr.contains("overflow"), "{stderr}");
}

#[test]
fn more_elements_than_the_limit_are_refused_and_the_flag_raises_it() {
    let folder = tempfile::tempdir().unwrap();
    let mut parameters = String::new();
    for index in 0..3000 {
        parameters.push_str(&format!(
            "<ssv:Parameter name=\"unused{index}\"><ssv:Real value=\"1\"/></ssv:Parameter>\n"
        ));
    }
    let system = folder_system(folder.path(), "resources/Oscillator.fmu", &parameters);
    let (ok, stderr) = cosim(&system, &["--max-ssp-elements", "1000"]);
    assert!(!ok);
    assert!(
        stderr.contains("more than 1000 elements") && stderr.contains("--max-ssp-elements"),
        "{stderr}"
    );
    // Raised, the same system gets past the count (and fails on its unknown parameters).
    let (_, stderr) = cosim(&system, &["--max-ssp-elements", "100000"]);
    assert!(!stderr.contains("elements"), "{stderr}");
}

#[test]
fn an_ssd_over_its_size_limit_is_refused_before_it_is_read() {
    let folder = tempfile::tempdir().unwrap();
    let system = folder_system(folder.path(), "resources/Oscillator.fmu", "");
    let ssd = system.join("SystemStructure.ssd");
    let mut text = std::fs::read_to_string(&ssd).unwrap();
    text.push_str(&format!("<!-- {} -->\n", "x".repeat(17 << 20)));
    std::fs::write(&ssd, text).unwrap();
    let (ok, stderr) = cosim(&system, &[]);
    assert!(!ok);
    assert!(
        stderr.contains("SystemStructure.ssd")
            && stderr.contains("allowed for an SSP text file")
            && stderr.contains("--max-ssp-text-mib"),
        "{stderr}"
    );
    let (ok, stderr) = cosim(&system, &["--max-ssp-text-mib", "64"]);
    assert!(ok, "{stderr}");
}

#[test]
fn a_folder_system_keeps_to_its_folder_and_to_regular_files() {
    let folder = tempfile::tempdir().unwrap();
    // A path out of the folder.
    let system = folder_system(folder.path(), "../Oscillator.fmu", "");
    let (ok, stderr) = cosim(&system, &[]);
    assert!(!ok);
    assert!(
        stderr.contains("lies outside the system's folder"),
        "{stderr}"
    );

    // A symbolic link inside the folder that leads out of it.
    let folder = tempfile::tempdir().unwrap();
    let system = folder_system(folder.path(), "resources/link.fmu", "");
    std::os::unix::fs::symlink(
        folder.path().join("Oscillator.fmu"),
        system.join("resources/link.fmu"),
    )
    .unwrap();
    let (ok, stderr) = cosim(&system, &[]);
    assert!(!ok);
    assert!(stderr.contains("through a symbolic link"), "{stderr}");

    // A parameter file that is a FIFO (reading it would block) or a device.
    for (name, make) in [("fifo.ssv", true), ("zero.ssv", false)] {
        let folder = tempfile::tempdir().unwrap();
        let system = folder_system(folder.path(), "resources/Oscillator.fmu", "");
        let ssd = system.join("SystemStructure.ssd");
        let text = std::fs::read_to_string(&ssd).unwrap();
        let start = text.find("<ssd:ParameterValues>").unwrap();
        let end = text.find("</ssd:ParameterValues>").unwrap() + "</ssd:ParameterValues>".len();
        let text = format!("{}{}", &text[..start], &text[end..]).replace(
            "<ssd:ParameterBinding>",
            &format!("<ssd:ParameterBinding source=\"{name}\">"),
        );
        std::fs::write(&ssd, text).unwrap();
        if make {
            let status = Command::new("mkfifo")
                .arg(system.join(name))
                .status()
                .unwrap();
            assert!(status.success());
        } else {
            std::os::unix::fs::symlink("/dev/zero", system.join(name)).unwrap();
        }
        let (ok, stderr) = cosim(&system, &[]);
        assert!(!ok, "{name}");
        assert!(
            stderr.contains(name)
                && (stderr.contains("is not a regular file") || stderr.contains("symbolic link")),
            "{name}: {stderr}"
        );
    }

    // The system itself a device.
    let (ok, stderr) = cosim(Path::new("/dev/zero"), &[]);
    assert!(!ok);
    assert!(
        stderr.contains("neither a folder nor a regular file"),
        "{stderr}"
    );
}
