//! The win64 build of the FMU library, from this Linux machine: every flag in one place.
//!
//! rustup has only Linux targets here, so the build uses Debian's packaged Rust toolchain
//! (`rustc-web`, `cargo-web`, with the standard library's source in `rust-web-src`), which
//! builds the standard library for the target from source (`-Zbuild-std`, allowed on a
//! stable compiler by `RUSTC_BOOTSTRAP=1`), and MinGW-w64's linker
//! (`gcc-mingw-w64-x86-64`). The target is `x86_64-win7-windows-gnu`: it runs on Windows 7
//! to 11 and imports only the system DLLs of Windows 7 (the plain `x86_64-pc-windows-gnu`
//! standard library needs `bcryptprimitives.dll`, which Windows 7 and wine 8 lack). The FMU
//! crate needs no C bindings (it declares the FMI types itself), so no bindgen runs for the
//! target. `scripts/bootstrap.sh` installs the packages.

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};

/// The Rust target of the win64 build.
pub const TARGET: &str = "x86_64-win7-windows-gnu";
/// MinGW-w64's C compiler, the linker of the build.
pub const LINKER: &str = "x86_64-w64-mingw32-gcc";

/// Where Debian's packaged toolchain puts its programs, newest first (rustup's `cargo` and
/// `rustc` come first on the PATH, so these are called by their full path).
const DEBIAN_TOOLCHAIN_FOLDERS: [&str; 2] = ["/usr/lib/rust-web/bin", "/usr/bin"];

/// The programs and headers of the build.
#[derive(Debug, Clone)]
pub struct Toolchain {
    pub cargo: PathBuf,
    pub rustc: PathBuf,
}

fn on_path(program: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|paths| {
        std::env::split_paths(&paths).any(|folder| folder.join(program).is_file())
    })
}

/// A Debian rustc that has the standard library's source for `-Zbuild-std`.
fn debian_rustc(folder: &Path) -> Option<(PathBuf, PathBuf)> {
    let rustc = folder.join("rustc");
    let cargo = folder.join("cargo");
    if !(rustc.is_file() && cargo.is_file()) {
        return None;
    }
    // rustup's proxies are not Debian's toolchain.
    if std::fs::read_link(&rustc).is_ok_and(|target| target.ends_with("rustup")) {
        return None;
    }
    let sysroot = Command::new(&rustc)
        .args(["--print", "sysroot"])
        .env_remove("RUSTUP_TOOLCHAIN")
        .output()
        .ok()?;
    let sysroot = PathBuf::from(String::from_utf8_lossy(&sysroot.stdout).trim());
    sysroot
        .join("lib/rustlib/src/rust/library/std/Cargo.toml")
        .is_file()
        .then_some((cargo, rustc))
}

/// The toolchain, or what is missing.
pub fn toolchain() -> std::result::Result<Toolchain, String> {
    let mut missing = Vec::new();
    let debian = DEBIAN_TOOLCHAIN_FOLDERS
        .iter()
        .find_map(|folder| debian_rustc(Path::new(folder)));
    if debian.is_none() {
        missing
            .push("Debian's Rust toolchain with its source (rustc-web, cargo-web, rust-web-src)");
    }
    if !on_path(LINKER) {
        missing.push("the MinGW-w64 linker (gcc-mingw-w64-x86-64)");
    }
    match debian {
        Some((cargo, rustc)) if missing.is_empty() => Ok(Toolchain { cargo, rustc }),
        _ => Err(missing.join(", ")),
    }
}

/// Builds the library of `product` for win64 (with the test-only `panic-probe` feature when
/// asked) and returns the DLL's path.
pub fn build(
    root: &Path,
    toolchain: &Toolchain,
    product: &crate::Product,
    panic_probe: bool,
) -> Result<PathBuf> {
    let target_dir = root.join("target").join("win64");
    let mut command = Command::new(&toolchain.cargo);
    command
        .current_dir(root)
        .args([
            "build",
            "--release",
            "--locked",
            "-p",
            product.package,
            "--lib",
            "--target",
            TARGET,
            "-Zbuild-std=std,panic_unwind",
        ])
        .arg("--target-dir")
        .arg(&target_dir);
    if panic_probe {
        command.args(["--features", "panic-probe"]);
    }
    // The environment of rustup's cargo, which runs this task, is not the build's.
    for variable in [
        "RUSTUP_TOOLCHAIN",
        "RUSTUP_HOME",
        "CARGO",
        "RUSTC",
        "RUSTDOC",
        "RUSTC_WRAPPER",
        "CARGO_TARGET_DIR",
        "CARGO_MANIFEST_DIR",
        "CARGO_PKG_NAME",
    ] {
        command.env_remove(variable);
    }
    command
        .env("RUSTC", &toolchain.rustc)
        .env("RUSTC_BOOTSTRAP", "1")
        .env("CARGO_TARGET_X86_64_WIN7_WINDOWS_GNU_LINKER", LINKER);
    let status = command
        .status()
        .with_context(|| format!("running {}", toolchain.cargo.display()))?;
    if !status.success() {
        bail!("the win64 build of {} failed", product.package);
    }
    let built = target_dir
        .join(TARGET)
        .join("release")
        .join(format!("{}.dll", product.library));
    // Each build keeps its own copy: the probe build and the packed one share the folder.
    let kept = target_dir.join(if panic_probe {
        format!("{}-panic-probe.dll", product.library)
    } else {
        format!("{}.dll", product.library)
    });
    std::fs::copy(&built, &kept)
        .with_context(|| format!("copying {} to {}", built.display(), kept.display()))?;
    Ok(kept)
}
