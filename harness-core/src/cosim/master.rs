//! Runs a [`System`] with a fixed communication step h.
//!
//! **Initialisation.** Each component gets its parameter values, `fmi2SetupExperiment`
//! (the start and stop time) and `fmi2EnterInitializationMode`. Then the connected values
//! are passed (every output read, then every input set) as many times as there are
//! components, so that a chain of direct feedthroughs settles; then every component leaves
//! initialisation mode, and the values are passed once more. This is libcosim's
//! fixed-step initialisation.
//!
//! **Jacobi** (the default). At each communication point t_n every component steps from
//! t_n to t_n + h with the inputs set from the outputs at t_n; then the values at t_n + h
//! are recorded and passed. An output that feeds an input reaches it one step later. This
//! is libcosim's fixed-step algorithm, and the step semantics of its traces.
//!
//! **Gauss–Seidel.** The components step one after the other, in the order of the SSD's
//! elements (or the order given); before its step each component's inputs are set from the
//! latest outputs: at t_n + h from the components that have stepped already, at t_n from
//! the others. A chain of direct feedthroughs (an output that depends at once on an input,
//! as the model structure declares) that closes on itself is an algebraic loop, which this
//! scheme cannot order: it is refused before the run, naming the connections.
//!
//! Recorded values at t_n + h are read after every component has stepped and before the new
//! inputs are set: an input's value is the one it had during the step.

use std::time::Duration;

use crate::fmu::{
    drive, Assignment, Experiment, FmuError, Participant, RunOutcome, StepOutcome, Stepper,
    ValueType,
};

use super::system::{Endpoint, Link, System};

/// The order of the components' steps within a communication step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Algorithm {
    Jacobi,
    GaussSeidel,
}

/// How to run.
#[derive(Debug, Clone)]
pub struct Options {
    pub experiment: Experiment,
    pub algorithm: Algorithm,
    /// The Gauss–Seidel order, as component indices (default: the SSD's).
    pub order: Option<Vec<usize>>,
}

/// Why a run failed.
#[derive(Debug, thiserror::Error)]
pub enum CosimError {
    #[error("component \"{component}\": {error}")]
    Component { component: String, error: FmuError },
    #[error("{0}")]
    Settings(String),
    #[error("{0}")]
    Sample(String),
    #[error(
        "{system}: the run took longer than its limit of {limit_s} s (stopped at t = {time} s)"
    )]
    TimedOut {
        system: std::path::PathBuf,
        limit_s: f64,
        time: f64,
    },
}

/// A value to set in a run: which component (0 for a single FMU) and its checked value.
#[derive(Debug, Clone, PartialEq)]
pub struct Setting {
    pub component: usize,
    pub assignment: Assignment,
}

/// The master of one run.
struct Run<'a> {
    system: &'a System,
    participants: Vec<Participant<'a>>,
}

impl<'a> Run<'a> {
    fn fail(&self, component: usize) -> impl Fn(FmuError) -> CosimError + '_ {
        move |error| CosimError::Component {
            component: self.system.components[component].name.clone(),
            error,
        }
    }

    fn read(&mut self, endpoint: &Endpoint, time: f64) -> Result<f64, CosimError> {
        let participant = &mut self.participants[endpoint.component];
        let value = match endpoint.value_type {
            ValueType::Real | ValueType::Integer | ValueType::Enumeration => {
                participant.get_number(endpoint.value_reference, endpoint.value_type, time)
            }
            ValueType::Boolean | ValueType::String => Err(FmuError::Settings(format!(
                "{} is not a number and cannot be read here",
                endpoint.name
            ))),
        };
        value.map_err(self.fail(endpoint.component))
    }

    fn write(&mut self, endpoint: &Endpoint, value: f64, time: f64) -> Result<(), CosimError> {
        let participant = &mut self.participants[endpoint.component];
        let result = match endpoint.value_type {
            ValueType::Real => participant.set_real(endpoint.value_reference, value, time),
            _ => participant.set_integer(endpoint.value_reference, value as i32, time),
        };
        result.map_err(self.fail(endpoint.component))
    }

    /// Passes the values of `links`: every output read first, then every input set.
    fn pass(&mut self, links: &[&Link], time: f64) -> Result<(), CosimError> {
        let mut values = Vec::with_capacity(links.len());
        for link in links {
            values.push(self.read(&link.from, time)?);
        }
        for (link, value) in links.iter().zip(values) {
            self.write(&link.to, value, time)?;
        }
        Ok(())
    }
}

/// The master of a system, with one instance per component, reused from run to run (through
/// `fmi2Reset`), as the optimiser runs the same system many times.
pub struct Master<'a> {
    run: Run<'a>,
    used: bool,
    /// The longest wall-clock time a run may take, checked between communication steps.
    time_limit: Option<Duration>,
}

impl<'a> Master<'a> {
    /// Instantiates every component.
    pub fn new(system: &'a System) -> Result<Master<'a>, CosimError> {
        let mut participants = Vec::with_capacity(system.components.len());
        for component in &system.components {
            let participant =
                Participant::new(&component.fmu, &component.name).map_err(|error| {
                    CosimError::Component {
                        component: component.name.clone(),
                        error,
                    }
                })?;
            participants.push(participant);
        }
        Ok(Master {
            run: Run {
                system,
                participants,
            },
            used: false,
            time_limit: None,
        })
    }

    /// Ends each later run with [`CosimError::TimedOut`] once it has taken more than
    /// `limit` of wall-clock time (checked between communication steps, as for one FMU).
    pub fn set_time_limit(&mut self, limit: Option<Duration>) {
        self.time_limit = limit;
    }

    /// The system this master runs.
    pub fn system(&self) -> &'a System {
        self.run.system
    }

    /// A new instance of every component in place of these (after a failure, when they may
    /// be in any state), within the same time limit.
    pub fn renew(&mut self) -> Result<(), CosimError> {
        let limit = self.time_limit;
        *self = Master::new(self.run.system)?;
        self.time_limit = limit;
        Ok(())
    }

    /// One run: the system's parameter values, then `overrides`, initialisation and the
    /// steps, handing the values of `recorded` at every communication point to `sample`.
    /// When a component ends the run early, `ended_at` is the last communication point
    /// every component reached.
    pub fn run(
        &mut self,
        options: &Options,
        overrides: &[Setting],
        recorded: &[Endpoint],
        mut sample: impl FnMut(f64, &[f64]) -> Result<(), String>,
    ) -> Result<RunOutcome, CosimError> {
        let run = &mut self.run;
        let system = run.system;
        let order = step_order(system, options)?;
        // The watchdog holds each component's calls to this run's limit.
        for participant in &run.participants {
            participant.begin_run(self.time_limit);
        }
        if self.used {
            for index in 0..system.components.len() {
                run.participants[index].reset().map_err(run.fail(index))?;
            }
        }
        self.used = true;
        let experiment = options.experiment;
        let start = experiment.start_time;
        for index in 0..system.components.len() {
            // Warnings are those of this run.
            run.participants[index].take_warnings();
            let own = system.components[index].assignments.iter();
            let extra = overrides
                .iter()
                .filter(|setting| setting.component == index)
                .map(|setting| &setting.assignment);
            for assignment in own.chain(extra) {
                run.participants[index]
                    .apply(assignment, None)
                    .map_err(run.fail(index))?;
            }
            run.participants[index]
                .setup_experiment(start, Some(experiment.stop_time))
                .map_err(run.fail(index))?;
            run.participants[index]
                .enter_initialization_mode(start)
                .map_err(run.fail(index))?;
        }
        let all_links: Vec<&Link> = system.links.iter().collect();
        for _ in 0..system.components.len() {
            run.pass(&all_links, start)?;
        }
        for index in 0..system.components.len() {
            run.participants[index]
                .exit_initialization_mode(start)
                .map_err(run.fail(index))?;
        }
        // The links into each component, for Gauss–Seidel.
        let links_into: Vec<Vec<&Link>> = (0..system.components.len())
            .map(|index| {
                system
                    .links
                    .iter()
                    .filter(|link| link.to.component == index)
                    .collect()
            })
            .collect();
        let mut stepper = SystemStepper {
            run: &mut *run,
            recorded,
            algorithm: options.algorithm,
            order,
            all_links,
            links_into,
            ended: vec![false; system.components.len()],
            first: true,
        };
        let ended_at = drive(
            &mut stepper,
            &experiment,
            self.time_limit,
            recorded.len(),
            |time, values| sample(time, values).map_err(CosimError::Sample),
        )?;
        let mut warnings = Vec::new();
        for index in 0..system.components.len() {
            for warning in run.participants[index].take_warnings() {
                warnings.push(format!("{}: {warning}", system.components[index].name));
            }
        }
        Ok(RunOutcome { ended_at, warnings })
    }
}

/// One run of a system after its initialisation, as the shared loop steps it.
struct SystemStepper<'r, 'a> {
    run: &'r mut Run<'a>,
    recorded: &'r [Endpoint],
    algorithm: Algorithm,
    order: Vec<usize>,
    all_links: Vec<&'a Link>,
    /// The links into each component, for Gauss–Seidel.
    links_into: Vec<Vec<&'a Link>>,
    /// The components that ended the simulation themselves (not terminated then).
    ended: Vec<bool>,
    /// Before the first sample has been handed over.
    first: bool,
}

impl Stepper for SystemStepper<'_, '_> {
    type Error = CosimError;

    fn read(&mut self, time: f64, values: &mut [f64]) -> Result<(), CosimError> {
        for (slot, endpoint) in values.iter_mut().zip(self.recorded) {
            *slot = self.run.read(endpoint, time)?;
        }
        Ok(())
    }

    /// The values are passed once after initialisation, and after every Jacobi step.
    fn after_sample(&mut self, time: f64) -> Result<(), CosimError> {
        if self.first || self.algorithm == Algorithm::Jacobi {
            self.first = false;
            self.run.pass(&self.all_links, time)?;
        }
        Ok(())
    }

    /// Every component steps from `time`; when one ends the simulation, the system ends at
    /// `time`, the last point every component reached.
    fn step(&mut self, time: f64, step: f64) -> Result<StepOutcome, CosimError> {
        let count = self.run.participants.len();
        for position in 0..count {
            let index = match self.algorithm {
                Algorithm::Jacobi => position,
                Algorithm::GaussSeidel => {
                    let index = self.order[position];
                    self.run.pass(&self.links_into[index], time)?;
                    index
                }
            };
            let outcome = self.run.participants[index]
                .step(time, step)
                .map_err(self.run.fail(index))?;
            if let StepOutcome::Ended { .. } = outcome {
                self.ended[index] = true;
                return Ok(StepOutcome::Ended { reached: time });
            }
        }
        Ok(StepOutcome::Completed)
    }

    fn finish(&mut self, time: f64) -> Result<(), CosimError> {
        for index in 0..self.run.participants.len() {
            if !self.ended[index] {
                self.run.participants[index]
                    .terminate(time)
                    .map_err(self.run.fail(index))?;
            }
        }
        Ok(())
    }

    fn timed_out(&self, limit: Duration, time: f64) -> CosimError {
        CosimError::TimedOut {
            system: self.run.system.package.path.clone(),
            limit_s: limit.as_secs_f64(),
            time,
        }
    }
}

/// The Gauss–Seidel order, checked for algebraic loops (the Jacobi scheme needs neither).
fn step_order(system: &System, options: &Options) -> Result<Vec<usize>, CosimError> {
    let count = system.components.len();
    let order = options
        .order
        .clone()
        .unwrap_or_else(|| (0..count).collect());
    if options.algorithm == Algorithm::GaussSeidel {
        let mut sorted = order.clone();
        sorted.sort_unstable();
        if sorted != (0..count).collect::<Vec<_>>() {
            return Err(CosimError::Settings(format!(
                "the Gauss-Seidel order must name each of the components once: {}",
                system.component_names().join(", ")
            )));
        }
        if let Some(cycle) = algebraic_loop(system) {
            return Err(CosimError::Settings(format!(
                "the connections {} form an algebraic loop (each output depends directly on \
                 the input before it, as the model descriptions declare): Gauss-Seidel cannot \
                 order it; use the Jacobi scheme, which delays each connection by one step",
                cycle.join(", ")
            )));
        }
    }
    Ok(order)
}

/// A cycle of direct feedthroughs through the connections, as the connections' elements,
/// if there is one.
fn algebraic_loop(system: &System) -> Option<Vec<String>> {
    // From each connection to those it reaches directly: the connections leaving an output
    // of its end component that depends at once on its end input.
    let depends = |link: &Link, next: &Link| {
        if next.from.component != link.to.component {
            return false;
        }
        let info = &system.components[link.to.component].fmu.info;
        match info.output_dependencies.get(&next.from.value_reference) {
            Some(Some(list)) => list.contains(&link.to.value_reference),
            // Not declared: FMI 2.0 reads it as a dependence on every input.
            Some(None) | None => true,
        }
    };
    let links = &system.links;
    let successors: Vec<Vec<usize>> = links
        .iter()
        .map(|link| {
            (0..links.len())
                .filter(|&next| depends(link, &links[next]))
                .collect()
        })
        .collect();
    // Depth-first search with colours: 0 new, 1 on the path, 2 done.
    let mut colour = vec![0u8; links.len()];
    let mut path = Vec::new();
    fn visit(
        node: usize,
        successors: &[Vec<usize>],
        colour: &mut [u8],
        path: &mut Vec<usize>,
    ) -> Option<Vec<usize>> {
        colour[node] = 1;
        path.push(node);
        for &next in &successors[node] {
            if colour[next] == 1 {
                let start = path.iter().position(|&on| on == next).unwrap_or(0);
                return Some(path[start..].to_vec());
            }
            if colour[next] == 0 {
                if let Some(cycle) = visit(next, successors, colour, path) {
                    return Some(cycle);
                }
            }
        }
        path.pop();
        colour[node] = 2;
        None
    }
    for node in 0..links.len() {
        if colour[node] == 0 {
            if let Some(cycle) = visit(node, &successors, &mut colour, &mut path) {
                return Some(
                    cycle
                        .into_iter()
                        .map(|index| links[index].origin.clone())
                        .collect(),
                );
            }
        }
    }
    None
}
