//! `harness optimize`: the genetic algorithm over FMU parameters, evaluated in parallel with
//! one FMU instance per worker, then checked by an independent compass search.

use std::path::PathBuf;

use anyhow::Result;
use clap::Args;
use harness_core::optimize::design::{describe, optimize, write_outputs, OptimizeSettings};
use harness_core::optimize::objective::{ObjectiveKind, PeakConstraint};

#[derive(Debug, Args)]
#[command(
    about = "Optimise FMU parameters with a genetic algorithm (default: the paper's Table III seat design)",
    after_help = "Examples:\n  harness optimize\n  \
                  harness optimize --var m2=40:80 --var k2=2000:20000 --var c2=500:20000 --var V=0.5:2.5 \
                  --population 50 --generations 100 --seed 1 --out ga\n  \
                  harness optimize --objective wk --constraint seat_displacement<=0.02 --json"
)]
pub struct OptimizeArguments {
    /// The .fmu file or unpacked FMU folder (default: dist/SeatHarvester.fmu), or a system
    /// of FMUs in SSP 1.0 (.ssp, .ssd, or a folder with SystemStructure.ssd), whose names
    /// are then COMPONENT.NAME.
    fmu: Option<PathBuf>,
    #[command(flatten)]
    settings: DesignArguments,
    /// Write the result (JSON), the per-generation history (CSV) and the convergence plot
    /// (PNG and SVG) into this folder.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    pub limits: super::LimitArguments,
}

/// The design options.
#[derive(Debug, Clone, Args)]
pub struct DesignArguments {
    /// A design variable and its range, NAME=LOW:HIGH (repeatable; default for the
    /// seat-harvester FMU: the paper's Table III).
    #[arg(long = "var", value_name = "NAME=LOW:HIGH")]
    pub variables: Vec<String>,
    /// Population size.
    #[arg(long, default_value_t = 50)]
    pub population: usize,
    /// Number of generations.
    #[arg(long, default_value_t = 100)]
    pub generations: usize,
    /// Seed of the GA's random numbers.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Stop after this many generations without improvement (default: never).
    #[arg(long, value_name = "GENERATIONS")]
    pub stall: Option<usize>,
    /// Objective: unweighted r.m.s. (raw) or ISO 2631-1 Wk-weighted a_w (wk) of one output,
    /// or over the seat axes the FMU marks for rating (x and y with Wd and k = 1.4, z with
    /// Wk): A(8)'s largest k·a_w (a8) or the vibration total value a_v (av).
    #[arg(long, default_value = "raw")]
    pub objective: ObjectiveKind,
    /// The acceleration output to minimise (default: the one the FMU marks for rating).
    #[arg(long)]
    pub output: Option<String>,
    /// A limit on an output's peak absolute value, NAME<=LIMIT (repeatable), e.g.
    /// seat_displacement<=0.02.
    #[arg(long = "constraint", value_name = "NAME<=LIMIT")]
    pub constraints: Vec<PeakConstraint>,
    /// A parameter file (.ssv, as `calibrate` writes it): its values are set first, --set
    /// after them.
    #[arg(long, value_name = "FILE.ssv")]
    pub params: Option<PathBuf>,
    /// Another parameter set in every run, NAME=VALUE (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Simulated time per evaluation, s.
    #[arg(long, default_value_t = 10.0)]
    pub stop: f64,
    /// Communication step, s.
    #[arg(long, default_value_t = 0.002)]
    pub step: f64,
    /// Worker threads (0: one per core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Skip the independent compass-search check of the GA's answer.
    #[arg(long)]
    pub no_check: bool,
    /// The longest wall-clock time one design's run may take, s (a slower design fails and
    /// is scored infeasible).
    #[arg(long, value_name = "SECONDS", default_value_t = 60.0, value_parser = super::positive_seconds)]
    pub timeout: f64,
    /// Run the FMU, or the whole system, in child processes (one per thread), so that a design
    /// crashing, aborting or hanging an FMU fails alone (for FMUs you do not trust; costs a
    /// round trip per design).
    #[arg(long)]
    pub isolate: bool,
}

impl DesignArguments {
    /// The library's settings for this FMU: the defaults that need the FMU filled in.
    fn settings(&self, fmu: &harness_core::fmu::Fmu) -> Result<OptimizeSettings> {
        let variables = if self.variables.is_empty() {
            let table_three = harness_paper::published::TABLE_III;
            let has_all = table_three.iter().all(|text| {
                let name = text.split('=').next().unwrap_or_default();
                fmu.info.variable(name).is_some()
            });
            if !has_all {
                super::wrong_argument!("give the design variables with --var NAME=LOW:HIGH");
            }
            table_three.iter().map(|text| text.to_string()).collect()
        } else {
            self.variables.clone()
        };
        let output = super::chosen_output(self.output.as_deref(), &fmu.info, "minimise")?;
        let axes = if self.objective.is_multi_axis() {
            let axes = fmu
                .info
                .rated_outputs
                .iter()
                .map(|marked| {
                    let axis = marked.axis.parse().map_err(|error| {
                        anyhow::anyhow!(
                            "the FMU marks {} as axis {}: {error}",
                            marked.variable,
                            marked.axis
                        )
                    })?;
                    Ok(harness_core::optimize::objective::RatedAxis {
                        output: marked.variable.clone(),
                        axis,
                    })
                })
                .collect::<Result<Vec<_>>>()?;
            if axes.is_empty() {
                super::wrong_argument!(
                    "--objective {:?} rates the seat axes the FMU marks for rating, and this FMU marks none",
                    self.objective
                );
            }
            axes
        } else {
            Vec::new()
        };
        let unit_of = |name: &str| {
            fmu.info
                .variable(name)
                .and_then(|variable| variable.unit.clone())
        };
        if self.objective.is_rating() {
            check_rated_units(&output, &axes, unit_of)?;
        }
        let isolation = if self.isolate {
            Some(super::worker_command()?)
        } else {
            None
        };
        Ok(self.with(variables, output, axes, isolation))
    }
}

/// A rating objective's outputs are accelerations in m/s²: an output declared in another
/// unit (a displacement in m, an acceleration in g) is refused, naming its unit. (The raw
/// r.m.s. takes any output, in its own unit.)
fn check_rated_units(
    output: &str,
    axes: &[harness_core::optimize::objective::RatedAxis],
    unit_of: impl Fn(&str) -> Option<String>,
) -> Result<()> {
    let names = std::iter::once(output).chain(axes.iter().map(|rated| rated.output.as_str()));
    for name in names {
        let unit = unit_of(name);
        let rated = harness_core::simulation::rated_run::RatedOutput::new(
            name,
            harness_core::iso2631::Axis::Z,
            unit.as_deref(),
        )
        .map_err(super::WrongArgument)?;
        if rated.factor != 1.0 {
            super::wrong_argument!(
                "{name} is declared in {}: the design objectives are computed in m/s2, so \
                 minimise an output in m/s2",
                rated.unit.unit
            );
        }
    }
    Ok(())
}

/// A progress bar on standard error when it is a terminal; nothing otherwise.
pub fn progress_bar(generations: usize) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::with_draw_target(
        Some(generations as u64 + 1),
        indicatif::ProgressDrawTarget::stderr(),
    );
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{bar:40} generation {pos}/{len}  best {msg}")
    {
        bar.set_style(style);
    }
    bar
}

/// Whether `path` is an SSP system rather than an FMU.
pub fn is_system(path: &std::path::Path) -> bool {
    let extension = path
        .extension()
        .and_then(|extension| extension.to_str())
        .map(str::to_ascii_lowercase);
    matches!(extension.as_deref(), Some("ssp" | "ssd"))
        || path
            .join(harness_core::cosim::ssp::SYSTEM_STRUCTURE)
            .is_file()
}

impl DesignArguments {
    /// The settings for a system: the variables must be given; the output to minimise and
    /// the rated axes are those the components' FMUs mark, as COMPONENT.NAME.
    fn system_settings(&self, system: &harness_core::cosim::System) -> Result<OptimizeSettings> {
        if self.variables.is_empty() {
            super::wrong_argument!("give the design variables with --var COMPONENT.NAME=LOW:HIGH");
        }
        let mut axes: Vec<harness_core::optimize::objective::RatedAxis> = Vec::new();
        for component in &system.components {
            for marked in &component.fmu.info.rated_outputs {
                let axis: harness_core::iso2631::Axis = marked.axis.parse().map_err(|error| {
                    anyhow::anyhow!(
                        "{} marks {} as axis {}: {error}",
                        component.name,
                        marked.variable,
                        marked.axis
                    )
                })?;
                if !axes.iter().any(|rated| rated.axis == axis) {
                    axes.push(harness_core::optimize::objective::RatedAxis {
                        output: format!("{}.{}", component.name, marked.variable),
                        axis,
                    });
                }
            }
        }
        let output = match &self.output {
            Some(output) => output.clone(),
            None => axes
                .iter()
                .find(|rated| rated.axis == harness_core::iso2631::Axis::Z)
                .or(axes.first())
                .map(|rated| rated.output.clone())
                .ok_or_else(|| {
                    super::WrongArgument(
                        "no component marks an output for rating: give --output COMPONENT.NAME"
                            .into(),
                    )
                })?,
        };
        if self.objective.is_multi_axis() && axes.is_empty() {
            super::wrong_argument!(
                "--objective {:?} rates the marked seat axes, and no component marks one",
                self.objective
            );
        }
        let axes = if self.objective.is_multi_axis() {
            axes
        } else {
            Vec::new()
        };
        let unit_of = |name: &str| {
            system
                .variable_info(name)
                .ok()
                .and_then(|variable| variable.unit.clone())
        };
        if self.objective.is_rating() {
            check_rated_units(&output, &axes, unit_of)?;
        }
        let isolation = if self.isolate {
            Some(super::worker_command()?)
        } else {
            None
        };
        Ok(self.with(self.variables.clone(), output, axes, isolation))
    }

    /// The settings with these arguments' GA options, constraints and run.
    fn with(
        &self,
        variables: Vec<String>,
        output: String,
        axes: Vec<harness_core::optimize::objective::RatedAxis>,
        isolation: Option<harness_core::simulation::sandbox::WorkerCommand>,
    ) -> OptimizeSettings {
        OptimizeSettings {
            axes,
            variables,
            population: self.population,
            generations: self.generations,
            seed: self.seed,
            stall: self.stall,
            objective: self.objective,
            output,
            constraints: self.constraints.clone(),
            set: self.set.clone(),
            cases: Vec::new(),
            stop: self.stop,
            step: self.step,
            threads: self.threads,
            no_check: self.no_check,
            time_limit_s: Some(self.timeout),
            isolation,
        }
    }
}

pub fn run(mut arguments: OptimizeArguments) -> Result<()> {
    let limits = &arguments.limits.limits();
    arguments.settings.set = super::with_parameter_file(
        arguments.settings.params.as_deref(),
        &arguments.settings.set,
        limits,
    )?;
    let path = super::fmu_path(arguments.fmu)?;
    let bar_for = |generations: usize| progress_bar(generations);
    let report = if is_system(&path) {
        let system = harness_core::cosim::load(&path, limits)?;
        let settings = arguments.settings.system_settings(&system)?;
        let options = harness_core::cosim::Options {
            experiment: harness_core::fmu::Experiment::new(0.0, settings.stop, settings.step)?,
            algorithm: harness_core::cosim::Algorithm::Jacobi,
            order: None,
        };
        let bar = bar_for(settings.generations);
        let report = harness_core::optimize::design::optimize_system(
            &system,
            &options,
            &settings,
            |record| {
                bar.set_position(record.generation as u64 + 1);
                bar.set_message(format!("{:.6}", record.best_objective));
            },
        )?;
        bar.finish_and_clear();
        report
    } else {
        let fmu = harness_core::fmu::open_with(&path, limits)?;
        let settings = arguments.settings.settings(&fmu)?;
        let bar = bar_for(settings.generations);
        let report = optimize(&fmu, &settings, |record| {
            bar.set_position(record.generation as u64 + 1);
            bar.set_message(format!("{:.6}", record.best_objective));
        })?;
        bar.finish_and_clear();
        report
    };
    if let Some(out) = &arguments.out {
        write_outputs(&report, out)?;
    }
    if arguments.json {
        super::print_json(&report)?;
    } else {
        print!("{}", describe(&report));
        if let Some(out) = &arguments.out {
            println!(
                "Wrote {0}/result.json, {0}/history.csv, {0}/convergence.png and .svg",
                out.display()
            );
        }
    }
    // No design met the constraints: the run did what it was asked, but its answer is not
    // a solution, which a script must be able to tell.
    if harness_core::optimize::design::infeasible_text(&report).is_some() {
        return Err(super::ExitWith(NO_FEASIBLE_DESIGN).into());
    }
    Ok(())
}

/// The exit code of an optimisation in which no design met the constraints.
const NO_FEASIBLE_DESIGN: u8 = 3;
