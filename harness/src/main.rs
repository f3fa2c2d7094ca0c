//! `harness`: simulate FMI 2.0 Co-Simulation FMUs, rate vibration by ISO 2631-1, optimise
//! designs, and reproduce the onion-harvester paper. A thin command line: each subcommand
//! lives in its own module under `cli/`, parses its arguments and prints; the work is done by
//! `harness_core` (generic) and `harness_paper` (the paper's application).

mod cli;

use std::process::ExitCode;

use clap::Parser;

/// The exit code after an interrupt (128 + SIGINT), as shells report it.
const INTERRUPTED: i32 = 130;

fn main() -> ExitCode {
    let arguments = cli::Arguments::parse();
    // Every temporary folder of this run (unpacked FMUs, the child processes' folders) is
    // made inside one folder, removed at the end, on an error, and on Ctrl-C or SIGTERM.
    let temporary = match scratch_folder() {
        Ok(folder) => folder,
        Err(error) => {
            eprintln!("error: {error:#}");
            return ExitCode::FAILURE;
        }
    };
    let result = cli::run(arguments);
    drop(temporary);
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error:#}");
            ExitCode::FAILURE
        }
    }
}

/// Makes the run's temporary folder, points `TMPDIR` at it and removes it on an interrupt.
fn scratch_folder() -> anyhow::Result<tempfile::TempDir> {
    let folder = tempfile::Builder::new().prefix("harness-run").tempdir()?;
    let path = folder.path().to_path_buf();
    // No other thread runs yet, so changing the environment races with nothing.
    for variable in harness_core::isolation::TEMPORARY_FOLDER_VARIABLES {
        std::env::set_var(variable, &path);
    }
    ctrlc::set_handler(move || {
        let _ = std::fs::remove_dir_all(&path);
        eprintln!("interrupted");
        std::process::exit(INTERRUPTED);
    })?;
    Ok(folder)
}
