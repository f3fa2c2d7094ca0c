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

#[test]
fn a_plain_folder_system_runs() {
    let folder = tempfile::tempdir().unwrap();
    let system = common::folder_system(folder.path(), "resources/Oscillator.fmu", "");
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
    // Raised past it, the tree is built, searched and dropped without overflowing the
    // stack, and the system is refused for what it lacks.
    let (ok, stderr) = cosim(&system, &["--max-ssp-depth", "1000000"]);
    assert!(!ok);
    assert!(
        stderr.contains("deep.ssd") && stderr.contains("it has no ssd:System"),
        "{stderr}"
    );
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
    let system = common::folder_system(folder.path(), "resources/Oscillator.fmu", &parameters);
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
    let system = common::folder_system(folder.path(), "resources/Oscillator.fmu", "");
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
    let system = common::folder_system(folder.path(), "../Oscillator.fmu", "");
    let (ok, stderr) = cosim(&system, &[]);
    assert!(!ok);
    assert!(
        stderr.contains("lies outside the system's folder"),
        "{stderr}"
    );

    // A symbolic link inside the folder that leads out of it.
    let folder = tempfile::tempdir().unwrap();
    let system = common::folder_system(folder.path(), "resources/link.fmu", "");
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
        let system = common::folder_system(folder.path(), "resources/Oscillator.fmu", "");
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

/// An SSD of `components` (name, source), each with the parameter bindings `bindings`, and
/// no connections.
fn system_of(components: &[(String, String)], bindings: &str) -> String {
    let mut text = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <ssd:SystemStructureDescription \
         xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
         xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         version=\"1.0\" name=\"many\">\n<ssd:System name=\"many\">\n<ssd:Elements>\n",
    );
    for (name, source) in components {
        text.push_str(&format!(
            "<ssd:Component name=\"{name}\" source=\"{source}\" \
             type=\"application/x-fmu-sharedlibrary\">\
             <ssd:ParameterBindings>{bindings}</ssd:ParameterBindings></ssd:Component>\n"
        ));
    }
    text.push_str("</ssd:Elements>\n</ssd:System>\n</ssd:SystemStructureDescription>\n");
    text
}

/// `count` components all named after the one Oscillator FMU in `folder/resources`.
fn oscillators(count: usize) -> Vec<(String, String)> {
    (0..count)
        .map(|index| {
            (
                format!("oscillator{index}"),
                "resources/Oscillator.fmu".to_string(),
            )
        })
        .collect()
}

/// A folder system with the Oscillator FMU at `resources/Oscillator.fmu` and `ssd`.
fn write_system(folder: &Path, ssd: &str) -> std::path::PathBuf {
    let system = folder.join("system");
    std::fs::create_dir_all(system.join("resources")).unwrap();
    let fmu = common::oscillator(folder);
    std::fs::copy(&fmu, system.join("resources/Oscillator.fmu")).unwrap();
    std::fs::write(system.join("SystemStructure.ssd"), ssd).unwrap();
    system
}

#[test]
fn more_components_than_the_limit_are_refused_and_one_fmu_named_often_is_unpacked_once() {
    let folder = tempfile::tempdir().unwrap();
    let system = write_system(folder.path(), &system_of(&oscillators(1001), ""));
    let (ok, stderr) = cosim(&system, &[]);
    assert!(!ok);
    assert!(
        stderr.contains("SystemStructure.ssd")
            && stderr.contains("name=\"oscillator1000\"")
            && stderr.contains("more than 1000 components")
            && stderr.contains("--max-ssp-components"),
        "{stderr}"
    );
    // Raised, the 1001 components run; they share one unpacked FMU, for unpacked once each
    // they would need far more than the 1 MiB allowed here.
    let fmu_bytes = std::fs::metadata(system.join("resources/Oscillator.fmu"))
        .unwrap()
        .len();
    assert!(1001 * fmu_bytes > 1 << 20, "{fmu_bytes}");
    let (ok, stderr) = cosim(
        &system,
        &["--max-ssp-components", "2000", "--max-unpacked-mib", "1"],
    );
    assert!(ok, "{stderr}");
}

#[test]
fn more_parameter_bindings_than_the_limit_are_refused_and_the_flag_raises_it() {
    let folder = tempfile::tempdir().unwrap();
    let empty_binding = "<ssd:ParameterBinding><ssd:ParameterValues>\
        <ssv:ParameterSet version=\"1.0\" name=\"none\"/></ssd:ParameterValues>\
        </ssd:ParameterBinding>";
    let system = write_system(
        folder.path(),
        &system_of(&oscillators(11), &empty_binding.repeat(1000)),
    );
    let (ok, stderr) = cosim(&system, &[]);
    assert!(!ok);
    assert!(
        stderr.contains("SystemStructure.ssd")
            && stderr.contains("<ssd:ParameterBinding>")
            && stderr.contains("more than 10000 parameter bindings")
            && stderr.contains("--max-ssp-bindings"),
        "{stderr}"
    );
    let (ok, stderr) = cosim(&system, &["--max-ssp-bindings", "11000"]);
    assert!(ok, "{stderr}");
}

#[test]
fn a_parameter_file_named_by_many_bindings_counts_its_values_once_for_each() {
    // One .ssv of 1000 values, small to parse, named by 101 bindings: 101 000 values, over
    // the limit of 100 000 that keeps such a system from filling the memory.
    let folder = tempfile::tempdir().unwrap();
    let binding = "<ssd:ParameterBinding source=\"values.ssv\"/>";
    let system = write_system(
        folder.path(),
        &system_of(&oscillators(1), &binding.repeat(101)),
    );
    let mut values = String::from(
        "<?xml version=\"1.0\"?>\n<ssv:ParameterSet \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         version=\"1.0\" name=\"values\"><ssv:Parameters>\n",
    );
    for _ in 0..1000 {
        values.push_str("<ssv:Parameter name=\"mass\"><ssv:Real value=\"2\"/></ssv:Parameter>\n");
    }
    values.push_str("</ssv:Parameters></ssv:ParameterSet>\n");
    std::fs::write(system.join("values.ssv"), values).unwrap();
    let (ok, stderr) = cosim(&system, &[]);
    assert!(!ok);
    assert!(
        stderr.contains("values.ssv")
            && stderr.contains("more than 100000 parameter values")
            && stderr.contains("--max-ssp-parameters"),
        "{stderr}"
    );
    let (ok, stderr) = cosim(&system, &["--max-ssp-parameters", "200000"]);
    assert!(ok, "{stderr}");
}

#[test]
fn a_systems_distinct_fmus_unpack_within_one_budget() {
    // Two FMU files, each with 700 KiB of incompressible padding: either alone unpacks
    // within 1 MiB, the two together do not.
    let folder = tempfile::tempdir().unwrap();
    let system = folder.path().join("system");
    std::fs::create_dir_all(system.join("resources")).unwrap();
    for (index, name) in ["first", "second"].iter().enumerate() {
        let build = folder.path().join(name);
        std::fs::create_dir_all(&build).unwrap();
        let mut state = 0x9E37_79B9_7F4A_7C15u64 + index as u64;
        let fmu = common::oscillator_with(&build, &[], |mut binary| {
            binary.extend((0..700 * 1024).map(|_| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                state as u8
            }));
            binary
        });
        std::fs::copy(&fmu, system.join(format!("resources/{name}.fmu"))).unwrap();
    }
    let components = |names: &[&str]| -> Vec<(String, String)> {
        names
            .iter()
            .map(|name| (name.to_string(), format!("resources/{name}.fmu")))
            .collect()
    };
    let ssd = system.join("SystemStructure.ssd");
    for alone in ["first", "second"] {
        std::fs::write(&ssd, system_of(&components(&[alone]), "")).unwrap();
        let (ok, stderr) = cosim(&system, &["--max-unpacked-mib", "1"]);
        assert!(ok, "{alone}: {stderr}");
    }
    std::fs::write(&ssd, system_of(&components(&["first", "second"]), "")).unwrap();
    let (ok, stderr) = cosim(&system, &["--max-unpacked-mib", "1"]);
    assert!(!ok);
    assert!(
        stderr.contains("name=\"second\"")
            && stderr.contains("second.fmu")
            && stderr.contains("the system's archives unpack to more than the limit of 1 MiB"),
        "{stderr}"
    );
}

#[test]
fn an_ssds_terminal_escapes_do_not_reach_the_screen() {
    let folder = tempfile::tempdir().unwrap();
    // A component name with an escape that would clear the screen, and a connection to a
    // component of that name that does not exist, so that the error quotes both.
    let mut ssd = system_of(&oscillators(1), "");
    ssd = ssd.replace(
        "</ssd:Elements>",
        "</ssd:Elements><ssd:Connections><ssd:Connection startElement=\"x&#27;[2J\" \
         startConnector=\"x\" endElement=\"oscillator0\" endConnector=\"u\"/>\
         </ssd:Connections>",
    );
    let system = write_system(folder.path(), &ssd);
    let (ok, stderr) = cosim(&system, &[]);
    assert!(!ok);
    assert!(!stderr.contains('\u{1b}'), "{stderr:?}");
    assert!(stderr.contains("x\u{FFFD}[2J"), "{stderr:?}");
}

/// `info` on a system lists its components with their models and parameter values and its
/// connections, reading the model descriptions only; on an FMU it lists the rated outputs
/// and the enumerations' items.
#[test]
fn info_lists_a_systems_components_and_an_fmus_rated_outputs_and_items() {
    let folder = tempfile::tempdir().unwrap();
    let system = common::folder_system(
        folder.path(),
        "resources/Oscillator.fmu",
        "<ssv:Parameter name=\"mass\"><ssv:Real value=\"3\"/></ssv:Parameter>",
    );
    let (ok, stdout, stderr) = common::harness(&["info", system.to_str().unwrap()]);
    assert!(ok, "{stderr}");
    assert!(
        stdout.contains("1 component(s), 0 connection(s)")
            && stdout.contains("component oscillator: resources/Oscillator.fmu (model Oscillator")
            && stdout.contains("    mass = 3.0"),
        "{stdout}"
    );
    let (ok, stdout, _) = common::harness(&["info", common::packed_fmu().to_str().unwrap()]);
    assert!(ok);
    assert!(
        stdout.contains("seat_acceleration (z), seat_acceleration_x (x)")
            && stdout.contains("model                paper = 1, half_car = 2"),
        "{stdout}"
    );
}
