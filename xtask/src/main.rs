//! Build tasks of the workspace, run as `cargo xtask <task>`:
//!
//! - `model-description`: writes the top-level `modelDescription.xml` from the variable table;
//! - `variable-table`: prints the variable table as Markdown, for docs/src/model/fmu.md;
//! - `pack [--linux-only] [--dist FOLDER]`: builds each FMU's library ([`PRODUCTS`]: the seat
//!   model and the seat controller) in release mode for linux64 and, when the cross toolchain
//!   is installed ([`windows`]), for win64, and packs them into `dist/<modelIdentifier>.fmu`
//!   (or FOLDER, when the example systems are not packed) with a freshly generated model
//!   description (the committed file is not rewritten); it says which platforms it packed;
//! - `build-win64 [--panic-probe]`: the win64 libraries alone (with the test-only panic
//!   probe when asked), for the tests; prints the DLLs' paths.

mod archive;
mod windows;

use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};

use archive::{fmu_entries, platforms, write_zip, Binary, ZipEntry};

/// One FMU of the workspace.
pub struct Product {
    /// The cargo package.
    pub package: &'static str,
    /// The library's file stem.
    pub library: &'static str,
    pub model_identifier: &'static str,
    /// The package's program that prints its model description. A program of its own,
    /// because one binary cannot link two FMU crates: each exports the same `fmi2*` symbols.
    pub description_program: &'static str,
}

/// The FMUs `pack` builds.
pub const PRODUCTS: [Product; 2] = [
    Product {
        package: "seat-harvester-fmu",
        library: "seat_harvester",
        model_identifier: "SeatHarvester",
        description_program: "seat-harvester-description",
    },
    Product {
        package: "seat-controller-fmu",
        library: "seat_controller",
        model_identifier: "SeatController",
        description_program: "seat-controller-description",
    },
];

fn main() -> Result<()> {
    let task = std::env::args().nth(1).unwrap_or_default();
    let root = workspace_root();
    match task.as_str() {
        "model-description" => write_model_description(&root),
        "pack" => {
            let arguments: Vec<String> = std::env::args().skip(2).collect();
            let linux_only = arguments.iter().any(|argument| argument == "--linux-only");
            let dist = match arguments.iter().position(|argument| argument == "--dist") {
                Some(index) => Some(PathBuf::from(
                    arguments.get(index + 1).context("--dist needs a folder")?,
                )),
                None => None,
            };
            let toolchain = if linux_only {
                Err("--linux-only".to_string())
            } else {
                windows::toolchain()
            };
            if let Err(missing) = &toolchain {
                if !linux_only {
                    eprintln!(
                        "xtask: win64 not packed: it needs {missing} (scripts/bootstrap.sh installs them)"
                    );
                }
            }
            let folder = dist.clone().unwrap_or_else(|| root.join("dist"));
            for product in &PRODUCTS {
                for (fmu, platforms) in pack(&root, &folder, product, &toolchain)? {
                    println!(
                        "{} ({})",
                        fmu.strip_prefix(&root).unwrap_or(&fmu).display(),
                        platforms.join(", ")
                    );
                }
            }
            if dist.is_none() {
                for system in pack_systems(&root)? {
                    println!("{}", system.strip_prefix(&root).unwrap_or(&system).display());
                }
            }
            Ok(())
        }
        "build-win64" => {
            let probe = std::env::args().skip(2).any(|argument| argument == "--panic-probe");
            let toolchain = windows::toolchain().map_err(|missing| {
                anyhow::anyhow!("the win64 build needs {missing}: scripts/bootstrap.sh installs them")
            })?;
            for product in &PRODUCTS {
                let dll = windows::build(&root, &toolchain, product, probe)?;
                println!("{}", dll.strip_prefix(&root).unwrap_or(&dll).display());
            }
            Ok(())
        }
        "variable-table" => {
            let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
            let status = Command::new(cargo)
                .current_dir(&root)
                .args(["run", "--quiet", "--release", "-p", "seat-harvester-fmu", "--bin"])
                .args(["seat-harvester-description", "--", "--variable-table"])
                .status()
                .context("running cargo run")?;
            if !status.success() {
                bail!("seat-harvester-description failed");
            }
            Ok(())
        }
        _ => bail!(
            "usage: cargo xtask <model-description | pack [--linux-only] [--dist FOLDER] | build-win64 [--panic-probe] | variable-table>"
        ),
    }
}

/// The workspace root (`WORKSPACE_ROOT`, set in `.cargo/config.toml`).
fn workspace_root() -> PathBuf {
    PathBuf::from(env!("WORKSPACE_ROOT"))
}

fn write_model_description(root: &Path) -> Result<()> {
    let path = root.join("modelDescription.xml");
    let description = model_description(root, &PRODUCTS[0], false)?;
    std::fs::write(&path, description).with_context(|| format!("writing {}", path.display()))
}

/// The model description of `product`, as its program prints it: FMI 3.0's with `fmi3`.
fn model_description(root: &Path, product: &Product, fmi3: bool) -> Result<Vec<u8>> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let output = Command::new(cargo)
        .current_dir(root)
        .args([
            "run",
            "--quiet",
            "--release",
            "-p",
            product.package,
            "--bin",
        ])
        .arg(product.description_program)
        .args(fmi3.then_some(["--", "--fmi3"]).into_iter().flatten())
        .stderr(std::process::Stdio::inherit())
        .output()
        .context("running cargo run")?;
    if !output.status.success() || output.stdout.is_empty() {
        bail!(
            "{} did not print a model description",
            product.description_program
        );
    }
    Ok(output.stdout)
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

/// This machine's library of `product`, built in release mode.
fn native_library(root: &Path, product: &Product) -> Result<Vec<u8>> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let status = Command::new(cargo)
        .current_dir(root)
        .args(["build", "--release", "-p", product.package, "--lib"])
        .status()
        .context("running cargo build")?;
    if !status.success() {
        bail!("cargo build of {} failed", product.package);
    }
    let target_dir =
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
    let library_name = format!(
        "{}{}{}",
        std::env::consts::DLL_PREFIX,
        product.library,
        std::env::consts::DLL_SUFFIX
    );
    let library = target_dir.join("release").join(&library_name);
    std::fs::read(&library).with_context(|| format!("reading {}", library.display()))
}

/// Packs each folder of `examples/systems/` into `examples/<folder>.ssp`: its files, and
/// under `resources/` the FMUs of `dist/` its SSD names (`source="resources/X.fmu"`).
fn pack_systems(root: &Path) -> Result<Vec<PathBuf>> {
    let systems = root.join("examples").join("systems");
    let mut packed = Vec::new();
    let mut folders: Vec<PathBuf> = std::fs::read_dir(&systems)
        .with_context(|| format!("reading {}", systems.display()))?
        .filter_map(|entry| entry.ok().map(|entry| entry.path()))
        .filter(|path| path.join("SystemStructure.ssd").is_file())
        .collect();
    folders.sort();
    for folder in folders {
        let name = folder
            .file_name()
            .and_then(|name| name.to_str())
            .context("a system folder's name is not UTF-8")?;
        let mut entries: Vec<ZipEntry> = Vec::new();
        let mut files: Vec<PathBuf> = std::fs::read_dir(&folder)?
            .filter_map(|entry| entry.ok().map(|entry| entry.path()))
            .filter(|path| path.is_file())
            .collect();
        files.sort();
        for file in files {
            let entry = file
                .file_name()
                .and_then(|name| name.to_str())
                .context("a file name is not UTF-8")?
                .to_string();
            entries.push((entry, std::fs::read(&file)?, None));
        }
        let ssd = std::fs::read_to_string(folder.join("SystemStructure.ssd"))?;
        let mut sources: Vec<&str> = ssd
            .split("source=\"resources/")
            .skip(1)
            .filter_map(|rest| rest.split('"').next())
            .collect();
        sources.sort_unstable();
        sources.dedup();
        for source in sources {
            let fmu = root.join("dist").join(source);
            let bytes = std::fs::read(&fmu).with_context(|| {
                format!(
                    "{} names resources/{source}, but {} is not there",
                    name,
                    fmu.display()
                )
            })?;
            entries.push((format!("resources/{source}"), bytes, None));
        }
        let target = root.join("examples").join(format!("{name}.ssp"));
        write_zip(&target, &entries)?;
        packed.push(target);
    }
    Ok(packed)
}

/// Packs the FMU of `product` into `dist` as FMI 2.0 and into `dist/fmi3` as FMI 3.0 (win64
/// too when `toolchain` is there); returns each archive's path and the platforms in it, read
/// from the entries written, with what was left out and why.
fn pack(
    root: &Path,
    dist: &Path,
    product: &Product,
    toolchain: &std::result::Result<windows::Toolchain, String>,
) -> Result<Vec<(PathBuf, Vec<String>)>> {
    let model_identifier = product.model_identifier;
    let mut binaries = vec![Binary {
        platform: platform_folder()?,
        file_name: format!("{model_identifier}{}", std::env::consts::DLL_SUFFIX),
        bytes: native_library(root, product)?,
    }];
    let left_out = match toolchain {
        Ok(toolchain) => {
            let dll = windows::build(root, toolchain, product, false)?;
            let bytes =
                std::fs::read(&dll).with_context(|| format!("reading {}", dll.display()))?;
            binaries.push(Binary {
                platform: "win64",
                file_name: format!("{model_identifier}.dll"),
                bytes,
            });
            None
        }
        Err(reason) if reason == "--linux-only" => Some("win64 left out (--linux-only)"),
        Err(_) => Some("win64 not packed: cross toolchain missing"),
    };
    // The description is generated, not read from the committed file: the packed FMU always
    // matches the code, and a stale committed file is left for its test to find.
    let description = model_description(root, product, false)?;
    let description_3 = model_description(root, product, true)?;
    // One library exports both versions' functions: the FMI 3.0 archive holds the same
    // bytes under 3.0's platform tuples.
    let binaries_3: Vec<Binary> = binaries
        .iter()
        .map(|binary| Binary {
            platform: fmi3_platform(binary.platform),
            file_name: binary.file_name.clone(),
            bytes: binary.bytes.clone(),
        })
        .collect();
    let mut packed = Vec::new();
    for (folder, description, binaries) in [
        (dist.to_path_buf(), description, binaries),
        (dist.join("fmi3"), description_3, binaries_3),
    ] {
        std::fs::create_dir_all(&folder)?;
        let fmu_path = folder.join(format!("{model_identifier}.fmu"));
        let entries: Vec<ZipEntry> = fmu_entries(description, binaries);
        write_zip(&fmu_path, &entries)?;
        let mut reported = platforms(&entries);
        reported.extend(left_out.map(String::from));
        packed.push((fmu_path, reported));
    }
    Ok(packed)
}

/// FMI 3.0's platform tuple for FMI 2.0's platform folder.
fn fmi3_platform(folder: &str) -> &'static str {
    match folder {
        "linux64" => "x86_64-linux",
        "linux32" => "x86-linux",
        "win64" => "x86_64-windows",
        "darwin64" => "x86_64-darwin",
        _ => "unknown",
    }
}
