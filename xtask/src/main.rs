//! Build tasks of the workspace, run as `cargo xtask <task>`:
//!
//! - `model-description`: writes the top-level `modelDescription.xml` from the variable table;
//! - `variable-table`: prints the variable table as Markdown, for the README;
//! - `pack [--linux-only]`: builds the FMU library in release mode for linux64 and, when the
//!   cross toolchain is installed ([`windows`]), for win64, and packs both into
//!   `dist/<modelIdentifier>.fmu` with a freshly generated model description (the committed
//!   file is not rewritten); it says which platforms it packed;
//! - `build-win64 [--panic-probe]`: the win64 library alone (with the test-only panic probe
//!   when asked), for the tests; prints the DLL's path.

mod windows;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};
use seat_harvester::{model_description, MODEL_IDENTIFIER};
use zip::write::SimpleFileOptions;

fn main() -> Result<()> {
    let task = std::env::args().nth(1).unwrap_or_default();
    let root = workspace_root();
    match task.as_str() {
        "model-description" => write_model_description(&root),
        "pack" => {
            let linux_only = std::env::args().skip(2).any(|argument| argument == "--linux-only");
            let (fmu, platforms) = pack(&root, linux_only)?;
            println!(
                "{} ({})",
                fmu.strip_prefix(&root).unwrap_or(&fmu).display(),
                platforms.join(", ")
            );
            Ok(())
        }
        "build-win64" => {
            let probe = std::env::args().skip(2).any(|argument| argument == "--panic-probe");
            let toolchain = windows::toolchain().map_err(|missing| {
                anyhow::anyhow!("the win64 build needs {missing}: scripts/bootstrap.sh installs them")
            })?;
            let dll = windows::build(&root, &toolchain, probe)?;
            println!("{}", dll.strip_prefix(&root).unwrap_or(&dll).display());
            Ok(())
        }
        "variable-table" => {
            print!("{}", seat_harvester::variables::markdown_table());
            Ok(())
        }
        _ => bail!(
            "usage: cargo xtask <model-description | pack [--linux-only] | build-win64 [--panic-probe] | variable-table>"
        ),
    }
}

/// The workspace root (`WORKSPACE_ROOT`, set in `.cargo/config.toml`).
fn workspace_root() -> PathBuf {
    PathBuf::from(env!("WORKSPACE_ROOT"))
}

fn write_model_description(root: &Path) -> Result<()> {
    let path = root.join("modelDescription.xml");
    std::fs::write(&path, model_description::generate())
        .with_context(|| format!("writing {}", path.display()))
}

/// The platform folder of FMI 2.0 for this machine.
fn platform_folder() -> Result<&'static str> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") => Ok("linux64"),
        ("linux", "x86") => Ok("linux32"),
        ("windows", "x86_64") => Ok("win64"),
        ("macos", _) => Ok("darwin64"),
        (os, arch) => bail!("FMI 2.0 has no platform folder for {os}/{arch}"),
    }
}

/// This machine's library, built in release mode.
fn native_library(root: &Path) -> Result<Vec<u8>> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let status = Command::new(cargo)
        .current_dir(root)
        .args(["build", "--release", "-p", "seat-harvester-fmu", "--lib"])
        .status()
        .context("running cargo build")?;
    if !status.success() {
        bail!("cargo build of the FMU library failed");
    }
    let target_dir =
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
    let library_name = format!(
        "{}seat_harvester{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    );
    let library = target_dir.join("release").join(&library_name);
    std::fs::read(&library).with_context(|| format!("reading {}", library.display()))
}

/// Packs the FMU; returns its path and the platforms in it.
fn pack(root: &Path, linux_only: bool) -> Result<(PathBuf, Vec<String>)> {
    let mut binaries = vec![(
        format!(
            "binaries/{}/{MODEL_IDENTIFIER}{}",
            platform_folder()?,
            std::env::consts::DLL_SUFFIX
        ),
        native_library(root)?,
    )];
    let mut platforms = vec![platform_folder()?.to_string()];
    if linux_only {
        platforms.push("win64 left out (--linux-only)".into());
    } else {
        match windows::toolchain() {
            Ok(toolchain) => {
                let dll = windows::build(root, &toolchain, false)?;
                let bytes =
                    std::fs::read(&dll).with_context(|| format!("reading {}", dll.display()))?;
                binaries.push((format!("binaries/win64/{MODEL_IDENTIFIER}.dll"), bytes));
                platforms.push("win64".into());
            }
            Err(missing) => {
                eprintln!(
                    "xtask: win64 not packed: it needs {missing} (scripts/bootstrap.sh installs them)"
                );
                platforms.push("win64 not packed: cross toolchain missing".into());
            }
        }
    }
    // The description is generated, not read from the committed file: the packed FMU always
    // matches the code, and a stale committed file is left for its test to find.
    let description = model_description::generate().into_bytes();

    let dist = root.join("dist");
    std::fs::create_dir_all(&dist)?;
    let fmu_path = dist.join(format!("{MODEL_IDENTIFIER}.fmu"));
    // Written beside the old archive and moved over it: an interrupted pack leaves the
    // previous FMU whole.
    let mut file = tempfile::NamedTempFile::new_in(&dist)
        .with_context(|| format!("creating a temporary file in {}", dist.display()))?;
    let mut archive = zip::ZipWriter::new(file.as_file_mut());
    // A fixed timestamp keeps the archive the same for the same inputs.
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    archive.start_file("modelDescription.xml", options)?;
    archive.write_all(&description)?;
    for (entry, bytes) in &binaries {
        archive.start_file(entry.as_str(), options.unix_permissions(0o755))?;
        archive.write_all(bytes)?;
    }
    archive.finish()?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        file.as_file()
            .set_permissions(std::fs::Permissions::from_mode(0o644))?;
    }
    file.as_file().sync_all()?;
    file.persist(&fmu_path)
        .with_context(|| format!("writing {}", fmu_path.display()))?;
    Ok((fmu_path, platforms))
}
