//! `harness`: simulate FMI 2.0 and 3.0 Co-Simulation FMUs, rate vibration by ISO 2631-1, optimise
//! designs, and reproduce the onion-harvester paper. A thin command line: each subcommand
//! lives in its own module under `cli/`, parses its arguments and prints; the work is done by
//! `harness_core` (generic) and `harness_paper` (the paper's application).

mod cli;

use std::process::ExitCode;

use clap::Parser;

/// The exit code after an interrupt (128 + SIGINT), as shells report it.
const INTERRUPTED: i32 = 130;

/// The exit code when an FMI call did not return within its run's time limit and the
/// grace after it (as `timeout` reports a command it stopped).
const HUNG: i32 = 124;

/// How long past its run's time limit an FMI call may go on before the process is ended.
const HUNG_CALL_GRACE: std::time::Duration = std::time::Duration::from_secs(2);

fn main() -> ExitCode {
    let arguments = cli::Arguments::parse();
    // Every temporary folder of this run (unpacked FMUs, the child processes' folders) is
    // made inside one folder, removed at the end, on an error, and on Ctrl-C or SIGTERM.
    let temporary = match scratch_folder(!arguments.is_worker()) {
        Ok(folder) => folder,
        Err(error) => {
            eprintln!("error: {error:#}");
            return ExitCode::FAILURE;
        }
    };
    // Printing to a pipe whose reader has gone (`harness … | head`) panics in `print!`:
    // that ends the run quietly, as a closed pipe ends any command-line tool, with the
    // temporary folder removed.
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if !is_closed_pipe(info.payload()) {
            default_hook(info);
        }
    }));
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| cli::run(arguments)));
    drop(temporary);
    match result {
        Ok(Ok(())) => ExitCode::SUCCESS,
        Ok(Err(error)) => match error.downcast_ref::<cli::ExitWith>() {
            Some(cli::ExitWith(code)) => ExitCode::from(*code),
            None => {
                // An error may quote what an FMU or a system's file said: no terminal
                // escape of theirs reaches the screen.
                let shown = harness_core::terminal_text::printable(&format!("{error:#}"));
                eprintln!("error: {shown}");
                ExitCode::from(cli::exit_code(&error))
            }
        },
        Err(payload) if is_closed_pipe(payload.as_ref()) => ExitCode::SUCCESS,
        Err(payload) => std::panic::resume_unwind(payload),
    }
}

/// Whether a panic is `print!`'s on a closed pipe.
fn is_closed_pipe(payload: &(dyn std::any::Any + Send)) -> bool {
    let message = payload
        .downcast_ref::<String>()
        .map(String::as_str)
        .or_else(|| payload.downcast_ref::<&str>().copied())
        .unwrap_or_default();
    message.contains("failed printing to stdout") && message.contains("Broken pipe")
}

/// Makes the run's temporary folder, points `TMPDIR` at it and removes it on an interrupt
/// and, when `watch_calls`, when an FMI call does not return in time (the watchdog of
/// `harness_core::fmu::watchdog` then ends the process with [`HUNG`]).
fn scratch_folder(watch_calls: bool) -> anyhow::Result<tempfile::TempDir> {
    let folder = harness_core::scratch_folder::create("harness-run")?;
    let path = folder.path().to_path_buf();
    // No other thread runs yet, so changing the environment races with nothing.
    for variable in harness_core::simulation::sandbox::TEMPORARY_FOLDER_VARIABLES {
        std::env::set_var(variable, &path);
    }
    let interrupted = path.clone();
    ctrlc::set_handler(move || {
        use std::sync::atomic::Ordering;
        if cli::GRACEFUL_STOP.load(Ordering::SeqCst) && !cli::STOP.swap(true, Ordering::SeqCst) {
            eprintln!("stopping: the totals follow (interrupt again to end at once)");
            return;
        }
        let _ = std::fs::remove_dir_all(&interrupted);
        eprintln!("interrupted");
        std::process::exit(INTERRUPTED);
    })?;
    if watch_calls {
        harness_core::fmu::watchdog::install(HUNG_CALL_GRACE, move |hung| {
            eprintln!(
                "error: {hung} (and {} s more): the run was stopped",
                HUNG_CALL_GRACE.as_secs()
            );
            let _ = std::fs::remove_dir_all(&path);
            // Another thread is inside the FMU: end at once, running no exit handlers
            // (the FMU's own among them) and flushing nothing it may hold.
            // SAFETY: `_exit` only ends the process.
            unsafe { libc::_exit(HUNG) }
        });
    }
    Ok(folder)
}
