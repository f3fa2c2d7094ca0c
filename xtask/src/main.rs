//! Build tasks of the workspace, run as `cargo xtask <task>`:
//!
//! - `model-description`: writes the top-level `modelDescription.xml` from the variable table;
//! - `variable-table`: prints the variable table as Markdown, for the README;
//! - `pack`: builds the FMU library in release mode and packs `dist/<modelIdentifier>.fmu`
//!   with a freshly generated model description (the committed file is not rewritten).

use std::fs::File;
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
            let fmu = pack(&root)?;
            println!("{}", fmu.strip_prefix(&root).unwrap_or(&fmu).display());
            Ok(())
        }
        "variable-table" => {
            print!("{}", seat_harvester::variables::markdown_table());
            Ok(())
        }
        _ => bail!("usage: cargo xtask <model-description|pack|variable-table>"),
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

fn pack(root: &Path) -> Result<PathBuf> {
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
    let binary =
        std::fs::read(&library).with_context(|| format!("reading {}", library.display()))?;
    // The description is generated, not read from the committed file: the packed FMU always
    // matches the code, and a stale committed file is left for its test to find.
    let description = model_description::generate().into_bytes();

    let dist = root.join("dist");
    std::fs::create_dir_all(&dist)?;
    let fmu_path = dist.join(format!("{MODEL_IDENTIFIER}.fmu"));
    let mut archive = zip::ZipWriter::new(
        File::create(&fmu_path).with_context(|| format!("creating {}", fmu_path.display()))?,
    );
    // A fixed timestamp keeps the archive the same for the same inputs.
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    archive.start_file("modelDescription.xml", options)?;
    archive.write_all(&description)?;
    let binary_entry = format!(
        "binaries/{}/{MODEL_IDENTIFIER}{}",
        platform_folder()?,
        std::env::consts::DLL_SUFFIX
    );
    archive.start_file(binary_entry, options.unix_permissions(0o755))?;
    archive.write_all(&binary)?;
    archive.finish()?;
    Ok(fmu_path)
}
