//! The win64 DLL, tested here under wine (headless, no display):
//!
//! - it exports exactly the 34 `fmi2*` and the 75 `fmi3*` functions (one library serves the
//!   FMI 2.0 and the FMI 3.0 archive) and imports only DLLs that Windows 7 ships;
//! - `tests/win64/driver.c`, built with MinGW-w64, runs the lifecycle checks that matter to
//!   importers (GUID, parameters, initialisation, 10 s of steps, outputs, FMU state
//!   get/set/serialize/deserialize, reset, terminate, free, wrong-order calls refused) on the
//!   DLL, and the same source built with gcc runs them on the linux64 library: the traces of
//!   Table II, the paper's optimum, the half-car and the full vehicle (its lateral axis, which
//!   its right wheel track drives) must be equal bit for bit;
//! - `tests/win64/driver3.c` runs the same checks through the FMI 3.0 functions, on win64
//!   under wine and on linux64: its traces equal each other and the FMI 2.0 ones, bit for
//!   bit;
//! - in the probe build (feature `panic-probe`, never packed) a panic inside the DLL is
//!   caught at the C boundary: the call returns fmi2Error and the process goes on.
//!
//! The DLLs come from `cargo xtask pack` and `cargo xtask build-win64 --panic-probe`
//! (`scripts/test.sh` runs both). Without them the tests say so and pass, unless
//! `SEAT_WIN64_TESTS=required` (set by `scripts/test.sh`), when a missing DLL fails them.
//! `SEAT_WIN64_BUILT_SINCE` (seconds since 1970, set by `scripts/test.sh` before it builds)
//! fails them on a DLL older than that: a stale DLL left by an earlier run is never tested.

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("WORKSPACE_ROOT"))
}

/// The DLL of the build, or `None` (after saying why) when it was not built and not required.
fn dll(name: &str) -> Option<PathBuf> {
    let path = root().join("target/win64").join(name);
    if path.is_file() {
        if let Ok(since) = std::env::var("SEAT_WIN64_BUILT_SINCE") {
            let since: u64 = since
                .parse()
                .expect("SEAT_WIN64_BUILT_SINCE is seconds since 1970");
            let built = std::fs::metadata(&path)
                .and_then(|metadata| metadata.modified())
                .unwrap()
                .duration_since(std::time::UNIX_EPOCH)
                .unwrap()
                .as_secs();
            assert!(
                built >= since,
                "{} was built {} s before this run began: a stale DLL, not this run's",
                path.display(),
                since - built
            );
        }
        return Some(path);
    }
    if std::env::var("SEAT_WIN64_TESTS").as_deref() == Ok("required") {
        panic!(
            "{} is missing: scripts/test.sh builds it with cargo xtask",
            path.display()
        );
    }
    eprintln!(
        "{} was not built: the win64 tests are skipped",
        path.display()
    );
    None
}

/// The GUID of the committed model description.
fn guid() -> String {
    let description = std::fs::read_to_string(root().join("modelDescription.xml")).unwrap();
    let start = description.find("guid=\"").unwrap() + 6;
    let end = start + description[start..].find('"').unwrap();
    description[start..end].to_string()
}

/// Compiles the driver with `compiler` into `output`.
fn compile(compiler: &str, output: &Path, libraries: &[&str]) {
    compile_source("driver.c", compiler, output, libraries);
}

/// Compiles `tests/win64/<source>` with `compiler` into `output`.
fn compile_source(source: &str, compiler: &str, output: &Path, libraries: &[&str]) {
    let status = Command::new(compiler)
        .args(["-O2", "-Wall", "-Wextra", "-Werror", "-o"])
        .arg(output)
        .arg(root().join("tests/win64").join(source))
        .args(libraries)
        .status()
        .unwrap_or_else(|error| panic!("running {compiler}: {error}"));
    assert!(status.success(), "{compiler} could not build the driver");
}

/// wine's launcher: on the PATH, or in wine's library folder where Debian puts `wine64`.
fn wine() -> PathBuf {
    for candidate in ["/usr/lib/wine/wine64", "/usr/bin/wine64", "/usr/bin/wine"] {
        if Path::new(candidate).is_file() {
            return PathBuf::from(candidate);
        }
    }
    panic!("wine is not installed: scripts/bootstrap.sh installs wine64");
}

/// Runs a Windows program under wine in a prefix of its own, with no display.
fn run_under_wine(program: &Path, arguments: &[&str]) -> std::process::Output {
    let prefix = root().join("target/win64/wine-prefix");
    std::fs::create_dir_all(&prefix).unwrap();
    Command::new(wine())
        .arg(program)
        .args(arguments)
        .env("WINEPREFIX", &prefix)
        .env("WINEDEBUG", "-all")
        .env("WINEDLLOVERRIDES", "mscoree,mshtml=")
        .env_remove("DISPLAY")
        .output()
        .unwrap()
}

/// The path of a file as wine's Windows programs see it (drive Z: is the root).
fn windows_path(path: &Path) -> String {
    format!("Z:{}", path.display()).replace('/', "\\")
}

#[test]
fn the_dlls_export_the_34_and_75_functions_and_import_only_windows_7_system_dlls() {
    for name in ["seat_harvester.dll", "seat_controller.dll"] {
        let Some(dll) = dll(name) else {
            return;
        };
        check_exports_and_imports(&dll);
    }
}

fn check_exports_and_imports(dll: &Path) {
    let dump = Command::new("x86_64-w64-mingw32-objdump")
        .arg("-p")
        .arg(dll)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&dump.stdout);
    // The export name table: lines "[   n] name" after "[Ordinal/Name Pointer] Table".
    let table = text
        .split("[Ordinal/Name Pointer] Table")
        .nth(1)
        .expect("the DLL has an export table");
    let exported: Vec<&str> = table
        .lines()
        .filter_map(|line| line.trim().strip_prefix('['))
        .filter_map(|line| line.split(']').nth(1))
        .map(str::trim)
        .filter(|name| !name.is_empty())
        .collect();
    let of_version = |prefix: &str| {
        exported
            .iter()
            .filter(|name| name.starts_with(prefix))
            .count()
    };
    assert_eq!(of_version("fmi2"), 34, "exports: {exported:?}");
    assert_eq!(of_version("fmi3"), 75, "exports: {exported:?}");
    assert_eq!(
        exported.len(),
        34 + 75,
        "exports beyond the 109: {exported:?}"
    );
    let imports: Vec<String> = text
        .lines()
        .filter_map(|line| line.trim().strip_prefix("DLL Name:"))
        .map(|name| name.trim().to_ascii_lowercase())
        .collect();
    assert!(!imports.is_empty());
    // What Windows 7 has in System32 (and wine too); no MinGW runtime DLL.
    let system = [
        "kernel32.dll",
        "ntdll.dll",
        "advapi32.dll",
        "userenv.dll",
        "ws2_32.dll",
        "msvcrt.dll",
        "bcrypt.dll",
        "api-ms-win-core-synch-l1-2-0.dll",
    ];
    for import in &imports {
        assert!(
            system.contains(&import.as_str()),
            "the DLL imports {import}, not a system DLL of Windows 7 (all: {imports:?})"
        );
    }
}

/// The driver's output lines starting with `trace`, and its other lines.
fn split_output(stdout: &[u8]) -> (Vec<String>, Vec<String>) {
    let text = String::from_utf8_lossy(stdout);
    text.lines()
        .map(str::to_string)
        .partition(|line| line.starts_with("trace "))
}

#[test]
fn under_wine_the_dll_passes_the_lifecycle_checks_with_the_linux_traces_bit_for_bit() {
    let Some(dll) = dll("seat_harvester.dll") else {
        return;
    };
    let (linux_traces, linux_checks) = linux_run("driver.c");
    let (windows_traces, windows_checks) = wine_run("driver.c", &dll);
    // The same checks passed, with the same r.m.s. values printed.
    assert_eq!(windows_checks, linux_checks);
    assert_same_traces(&windows_traces, &linux_traces);
}

#[test]
fn under_wine_the_dll_passes_the_fmi3_checks_with_the_fmi2_and_linux_traces_bit_for_bit() {
    let Some(dll) = dll("seat_harvester.dll") else {
        return;
    };
    let (linux_traces, linux_checks) = linux_run("driver3.c");
    let (fmi2_traces, _) = linux_run("driver.c");
    // The FMI 3.0 functions give the FMI 2.0 functions' traces (the instantiation token is
    // the GUID).
    assert_eq!(linux_traces.len(), 4 * 5001);
    assert!(
        linux_traces == fmi2_traces,
        "FMI 3.0 and FMI 2.0 traces differ on linux64"
    );
    let (windows_traces, windows_checks) = wine_run("driver3.c", &dll);
    assert_eq!(windows_checks, linux_checks);
    assert_same_traces(&windows_traces, &linux_traces);
}

/// The traces and the checks `source` (`driver.c` or `driver3.c`), built with gcc, prints for
/// the linux64 release library `cargo xtask pack` built; the checks must pass.
fn linux_run(source: &str) -> (Vec<String>, Vec<String>) {
    let library = root().join("target/release/libseat_harvester.so");
    assert!(
        library.is_file(),
        "cargo xtask pack builds {}",
        library.display()
    );
    let folder = root().join("target/win64/driver");
    std::fs::create_dir_all(&folder).unwrap();
    let driver = folder.join(format!("{}-linux", source.trim_end_matches(".c")));
    compile_source(source, "gcc", &driver, &["-ldl", "-lm"]);
    let output = Command::new(&driver)
        .arg(&library)
        .arg(guid())
        .output()
        .unwrap();
    let (traces, checks) = split_output(&output.stdout);
    assert!(output.status.success(), "linux64 {source}: {checks:#?}");
    (traces, checks)
}

/// The traces and the checks `source`, built with MinGW-w64, prints under wine for `dll`;
/// every check must pass.
fn wine_run(source: &str, dll: &Path) -> (Vec<String>, Vec<String>) {
    let folder = root().join("target/win64/driver");
    std::fs::create_dir_all(&folder).unwrap();
    let driver = folder.join(format!("{}.exe", source.trim_end_matches(".c")));
    compile_source(source, "x86_64-w64-mingw32-gcc", &driver, &[]);
    let output = run_under_wine(&driver, &[&windows_path(dll), &guid()]);
    let (traces, checks) = split_output(&output.stdout);
    assert!(
        output.status.success(),
        "win64 under wine, {source}: {checks:#?}\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(checks.iter().any(|line| line == "all checks passed"));
    (traces, checks)
}

/// The four runs' traces of win64 and linux64 are the same, bit for bit.
fn assert_same_traces(windows: &[String], linux: &[String]) {
    assert_eq!(windows.len(), 4 * 5001);
    assert_eq!(linux.len(), windows.len());
    let differing: Vec<(&String, &String)> = windows
        .iter()
        .zip(linux)
        .filter(|(windows, linux)| windows != linux)
        .collect();
    assert!(
        differing.is_empty(),
        "{} of {} trace values differ between win64 and linux64, the first: {:?}",
        differing.len(),
        windows.len(),
        differing.first()
    );
}

#[test]
fn under_wine_a_panic_inside_the_dll_does_not_cross_the_c_boundary() {
    let Some(dll) = dll("seat_harvester-panic-probe.dll") else {
        return;
    };
    let folder = root().join("target/win64/driver-probe");
    std::fs::create_dir_all(&folder).unwrap();
    let driver = folder.join("driver.exe");
    compile("x86_64-w64-mingw32-gcc", &driver, &[]);
    let output = run_under_wine(&driver, &[&windows_path(&dll), &guid(), "--panic-probe"]);
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{text}\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(
        text.contains("ok a panic inside the library returns fmi2Error"),
        "{text}"
    );
    assert!(
        text.contains("ok the process goes on after the panic"),
        "{text}"
    );
}
