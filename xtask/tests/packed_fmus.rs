//! The FMUs `cargo xtask pack` wrote to `dist/` (`scripts/test.sh` packs before it tests):
//! each holds exactly its model description and its libraries, the description is the one
//! its program generates from the code, the libraries are the ones this build made, and
//! win64 is in them whenever the run requires it (`SEAT_WIN64_TESTS=required`).

use std::io::Read;
use std::path::PathBuf;
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("WORKSPACE_ROOT"))
}

/// (model identifier, cargo package, library stem, description program), as xtask packs them.
const PRODUCTS: [(&str, &str, &str, &str); 2] = [
    (
        "SeatHarvester",
        "seat-harvester-fmu",
        "seat_harvester",
        "seat-harvester-description",
    ),
    (
        "SeatController",
        "seat-controller-fmu",
        "seat_controller",
        "seat-controller-description",
    ),
];

/// Every entry of an archive with its bytes, in the archive's order.
fn entries(path: &PathBuf) -> Vec<(String, Vec<u8>)> {
    let file = std::fs::File::open(path)
        .unwrap_or_else(|error| panic!("{}: {error}; run cargo xtask pack", path.display()));
    let mut archive = zip::ZipArchive::new(file).unwrap();
    (0..archive.len())
        .map(|index| {
            let mut entry = archive.by_index(index).unwrap();
            let mut bytes = Vec::new();
            entry.read_to_end(&mut bytes).unwrap();
            (entry.name().to_string(), bytes)
        })
        .collect()
}

/// The model description the product's program prints from the code.
fn generated_description(package: &str, program: &str) -> Vec<u8> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let output = Command::new(cargo)
        .current_dir(root())
        .args([
            "run",
            "--quiet",
            "--release",
            "-p",
            package,
            "--bin",
            program,
        ])
        .output()
        .unwrap();
    assert!(output.status.success(), "{program} failed");
    output.stdout
}

#[test]
fn each_fmu_holds_exactly_its_generated_description_and_this_builds_libraries() {
    let win64_required = std::env::var("SEAT_WIN64_TESTS").as_deref() == Ok("required");
    for (identifier, package, library, program) in PRODUCTS {
        let fmu = root().join("dist").join(format!("{identifier}.fmu"));
        let entries = entries(&fmu);
        let names: Vec<&str> = entries.iter().map(|(name, _)| name.as_str()).collect();
        let linux = format!("binaries/linux64/{identifier}.so");
        let windows = format!("binaries/win64/{identifier}.dll");
        let has_windows = names.contains(&windows.as_str());
        let mut expected = vec!["modelDescription.xml", linux.as_str()];
        if has_windows || win64_required {
            expected.push(windows.as_str());
        }
        assert_eq!(names, expected, "{identifier}.fmu");

        let bytes = |name: &str| &entries.iter().find(|(entry, _)| entry == name).unwrap().1;
        assert!(
            *bytes("modelDescription.xml") == generated_description(package, program),
            "{identifier}.fmu: its model description is not the one the code generates"
        );
        let built = std::fs::read(root().join(format!("target/release/lib{library}.so"))).unwrap();
        assert!(
            *bytes(&linux) == built,
            "{identifier}.fmu: its linux64 library is not this build's"
        );
        if has_windows {
            let dll = std::fs::read(root().join(format!("target/win64/{library}.dll"))).unwrap();
            assert!(
                *bytes(&windows) == dll,
                "{identifier}.fmu: its win64 library is not this build's"
            );
        }
    }
}

/// The seat FMU's committed model description (the repository's root) is the generated one.
#[test]
fn the_committed_model_description_is_the_seat_fmus_generated_one() {
    let committed = std::fs::read(root().join("modelDescription.xml")).unwrap();
    assert!(
        committed == generated_description("seat-harvester-fmu", "seat-harvester-description"),
        "modelDescription.xml is stale: cargo xtask model-description writes it"
    );
}

/// The platform folders of the FMU at `path` that hold a library, in the archive's order.
fn platforms_in(path: &PathBuf) -> Vec<String> {
    entries(path)
        .into_iter()
        .filter_map(|(name, _)| {
            let (platform, file) = name.strip_prefix("binaries/")?.split_once('/')?;
            (!file.is_empty()).then(|| platform.to_string())
        })
        .collect()
}

/// `pack` reports the platforms it packed, the folders with a library in each archive:
/// with win64 when the toolchain is there, and without it under `--linux-only` (into a
/// scratch folder, so the FMUs of `dist/` stay as they are).
#[test]
fn pack_reports_the_platforms_in_the_archives() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let scratch = tempfile::tempdir().unwrap();
    let pack = |extra: &[&str]| {
        let output = Command::new(&cargo)
            .current_dir(root())
            .args(["xtask", "pack", "--dist"])
            .arg(scratch.path())
            .args(extra)
            .output()
            .unwrap();
        assert!(output.status.success(), "cargo xtask pack {extra:?} failed");
        String::from_utf8(output.stdout).unwrap()
    };
    for extra in [&[][..], &["--linux-only"][..]] {
        let report = pack(extra);
        for (identifier, ..) in PRODUCTS {
            let fmu = scratch.path().join(format!("{identifier}.fmu"));
            // The report's line: "<path>/<identifier>.fmu (linux64, win64)", with a note
            // after the platforms when win64 was left out.
            let line = report
                .lines()
                .find(|line| line.contains(&format!("{identifier}.fmu (")))
                .unwrap_or_else(|| panic!("no line for {identifier}.fmu in {report}"));
            let listed: Vec<&str> = line
                .split_once(".fmu (")
                .unwrap()
                .1
                .trim_end_matches(')')
                .split(", ")
                .filter(|item| !item.contains(' '))
                .collect();
            assert_eq!(listed, platforms_in(&fmu), "{extra:?}: {line}");
            if extra.is_empty() && std::env::var("SEAT_WIN64_TESTS").as_deref() == Ok("required") {
                assert_eq!(listed, ["linux64", "win64"], "{line}");
            }
            if !extra.is_empty() {
                assert_eq!(listed, ["linux64"], "{line}");
                assert!(line.contains("win64 left out (--linux-only)"), "{line}");
            }
        }
    }
}
