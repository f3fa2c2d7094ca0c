//! `harness reproduce`: the paper's study, GA and spectrum with its defaults, written as a
//! report folder (Markdown and a self-contained HTML page) with every published number
//! beside ours.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use harness_core::optimize::GenerationRecord;
use harness_paper::reproduce::{reproduce, Progress, ReproduceSettings};

#[derive(Debug, Args)]
#[command(
    about = "Reproduce the paper: study, GA and spectrum with its defaults, as a report with figures",
    after_help = "Example:\n  harness reproduce --out report\n\n\
                  Writes report/report.md and report/report.html (figures embedded), with the \
                  figures and the GA's files beside them; --json prints the report's data."
)]
pub struct ReproduceArguments {
    /// The .fmu file or unpacked FMU folder (default: dist/SeatHarvester.fmu).
    fmu: Option<PathBuf>,
    /// The report folder.
    #[arg(long, default_value = "report", value_name = "DIR")]
    out: PathBuf,
    /// GA seeds: the GA runs once per seed and each answer is checked independently.
    #[arg(long, value_delimiter = ',', default_values_t = [1u64, 2, 3])]
    seeds: Vec<u64>,
    /// GA population size.
    #[arg(long, default_value_t = 50)]
    population: usize,
    /// GA generations.
    #[arg(long, default_value_t = 100)]
    generations: usize,
    /// Worker threads (0: one per core).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// The semi-active seat's SSP system (default: examples/semi-active.ssp, which
    /// `cargo xtask pack` builds).
    #[arg(long, value_name = "SYSTEM")]
    semi_active: Option<PathBuf>,
    /// Leave out the semi-active seat's section.
    #[arg(long, conflicts_with = "semi_active")]
    no_semi_active: bool,
    /// Print the report's data as JSON (the files are written all the same).
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    pub limits: super::LimitArguments,
}

/// The semi-active system: the one given, else `examples/semi-active.ssp` here or in the
/// workspace the executable sits in.
fn semi_active_system(given: Option<PathBuf>) -> Result<PathBuf> {
    if let Some(path) = given {
        return Ok(path);
    }
    super::default_file(
        &std::path::Path::new("examples").join("semi-active.ssp"),
        "build it with `cargo xtask pack`, give --semi-active SYSTEM, or leave the section out with --no-semi-active",
    )
}

/// Stages on standard error, a progress bar for each GA run.
struct Terminal {
    bar: Option<indicatif::ProgressBar>,
}

impl Progress for Terminal {
    fn stage(&mut self, name: &str) {
        eprintln!("{name}");
    }

    fn generations(&mut self, generations: usize) -> Box<dyn FnMut(&GenerationRecord) + '_> {
        let bar = super::optimize::progress_bar(generations);
        self.bar = Some(bar.clone());
        Box::new(move |record| {
            bar.set_position(record.generation as u64 + 1);
            bar.set_message(format!("{:.6}", record.best_objective));
        })
    }

    fn finished(&mut self) {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }
}

pub fn run(arguments: ReproduceArguments) -> Result<()> {
    let limits = &arguments.limits.limits();
    let path = super::fmu_path(arguments.fmu.clone())?;
    let fmu = harness_core::fmu::open_with(&path, limits)?;
    let settings = ReproduceSettings {
        out: arguments.out.clone(),
        seeds: arguments.seeds.clone(),
        population: arguments.population,
        generations: arguments.generations,
        threads: arguments.threads,
        semi_active_system: if arguments.no_semi_active {
            None
        } else {
            Some(semi_active_system(arguments.semi_active.clone())?)
        },
    };
    let report = reproduce(&fmu, &settings, &mut Terminal { bar: None })?;
    let out = &arguments.out;
    let write = |name: &str, bytes: &[u8]| {
        harness_core::atomic_files::write_atomically(&out.join(name), bytes)
            .with_context(|| format!("writing {}", out.join(name).display()))
    };
    let markdown = report.to_markdown()?;
    write("report.md", markdown.as_bytes())?;
    write(
        "report.html",
        harness_paper::report::html_page(&markdown, out)?.as_bytes(),
    )?;
    let optimum = serde_json::json!({ "paper": report.comparison.paper, "ours": report.ga.ours });
    write(
        "optimum.json",
        serde_json::to_string_pretty(&optimum)?.as_bytes(),
    )?;
    write(
        "report.json",
        serde_json::to_string_pretty(&report)?.as_bytes(),
    )?;
    if arguments.json {
        return super::print_json(&report);
    }
    println!("Wrote {0}/report.md and {0}/report.html", out.display());
    Ok(())
}
