//! `harness`: simulate FMI 2.0 Co-Simulation FMUs, rate vibration by ISO 2631-1, optimise
//! designs, and reproduce the onion-harvester paper. A thin command line: each subcommand
//! lives in its own module under `cli/`, parses its arguments and prints; the work is done by
//! `harness_core` (generic) and `harness_paper` (the paper's application).

mod cli;

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let arguments = cli::Arguments::parse();
    match cli::run(arguments) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error:#}");
            ExitCode::FAILURE
        }
    }
}
