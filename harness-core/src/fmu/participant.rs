//! One FMU instance driven call by call, for a master of several FMUs (see
//! the co-simulation master): the caller decides the order of the calls; each failure is an
//! [`FmuError`] naming the call, the time and the FMU's own message.

use super::archive::Fmu;
use super::assignment::{set_value, Assignment};
use super::description::ValueType;
use super::error::FmuError;
use super::instance::{Fault, Instance};
use super::stepping::StepOutcome;

/// An instance of `fmu` under the name the system gives it.
pub struct Participant<'a> {
    fmu: &'a Fmu,
    instance: Instance<'a>,
}

impl<'a> Participant<'a> {
    /// Instantiates the FMU as Co-Simulation (`fmi2Instantiate`, `fmi3InstantiateCoSimulation`),
    /// with `name` as the instance name.
    pub fn new(fmu: &'a Fmu, name: &str) -> Result<Participant<'a>, FmuError> {
        let instance = Instance::new(
            &fmu.library.functions,
            &fmu.info,
            name,
            &fmu.resource_location,
            false,
            &fmu.path.display().to_string(),
        )
        .map_err(|failure| {
            let call = named(fmu, "fmi2Instantiate");
            FmuError::call(&fmu.path, call, None, failure.reason)
        })?;
        Ok(Participant { fmu, instance })
    }

    pub fn fmu(&self) -> &'a Fmu {
        self.fmu
    }

    /// A run with time limit `limit` begins: the watchdog ([`super::watchdog`]) holds the
    /// calls from now on to it.
    pub fn begin_run(&self, limit: Option<std::time::Duration>) {
        self.instance.watch().begin_run(limit);
    }

    /// The error of `call` at `time` that returned `fault`, with the FMU's own last message
    /// when it logged one.
    fn failure(&self, call: &'static str, time: Option<f64>, fault: Fault) -> FmuError {
        let fault = fault.describe(self.fmu.info.is_fmi3());
        let reason = match self.instance.take_last_error() {
            Some(message) => format!("{fault}: {message}"),
            None => format!("it returned {fault}"),
        };
        FmuError::call(&self.fmu.path, named(self.fmu, call), time, reason)
    }

    /// Calls the instance through `function`; a fault is the error of `call` at `time`.
    #[inline]
    pub(super) fn call<T>(
        &mut self,
        call: &'static str,
        time: Option<f64>,
        function: impl FnOnce(&mut Instance<'a>) -> Result<T, Fault>,
    ) -> Result<T, FmuError> {
        let result = function(&mut self.instance);
        result.map_err(|fault| self.failure(call, time, fault))
    }

    /// Sets a checked value.
    pub fn apply(&mut self, assignment: &Assignment, time: Option<f64>) -> Result<(), FmuError> {
        set_value(&mut self.instance, assignment)?
            .map_err(|fault| self.failure("fmi2Set", time, fault))
    }

    pub fn set_real(&mut self, reference: u32, value: f64, time: f64) -> Result<(), FmuError> {
        self.call("fmi2SetReal", Some(time), |instance| {
            instance.set_real(reference, value)
        })
    }

    pub fn set_integer(&mut self, reference: u32, value: i32, time: f64) -> Result<(), FmuError> {
        self.call("fmi2SetInteger", Some(time), |instance| {
            instance.set_integer(reference, value)
        })
    }

    pub fn get_real(&mut self, reference: u32, time: f64) -> Result<f64, FmuError> {
        let mut value = [0.0];
        self.call("fmi2GetReal", Some(time), |instance| {
            instance.get_real(&[reference], &mut value)
        })?;
        Ok(value[0])
    }

    /// One number of the variable's type (a Boolean as 0 or 1).
    pub fn get_number(
        &mut self,
        reference: u32,
        value_type: ValueType,
        time: f64,
    ) -> Result<f64, FmuError> {
        let call = match value_type {
            ValueType::Real => "fmi2GetReal",
            ValueType::Boolean => "fmi2GetBoolean",
            _ => "fmi2GetInteger",
        };
        self.call(call, Some(time), |instance| {
            instance.get_number(reference, value_type)
        })
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), FmuError> {
        self.call("fmi2SetupExperiment", Some(start), |instance| {
            instance.setup_experiment(start, stop)
        })
    }

    pub fn enter_initialization_mode(&mut self, time: f64) -> Result<(), FmuError> {
        self.call("fmi2EnterInitializationMode", Some(time), |instance| {
            instance.enter_initialization_mode()
        })
    }

    pub fn exit_initialization_mode(&mut self, time: f64) -> Result<(), FmuError> {
        self.call("fmi2ExitInitializationMode", Some(time), |instance| {
            instance.exit_initialization_mode()
        })
    }

    /// `fmi2DoStep`: completed, or the FMU ended the simulation (see [`StepOutcome`]).
    #[inline]
    pub fn step(&mut self, time: f64, step: f64) -> Result<StepOutcome, FmuError> {
        self.call("fmi2DoStep", Some(time), |instance| {
            instance.step(time, step)
        })
    }

    pub fn terminate(&mut self, time: f64) -> Result<(), FmuError> {
        self.call("fmi2Terminate", Some(time), Instance::terminate)
    }

    pub fn reset(&mut self) -> Result<(), FmuError> {
        self.call("fmi2Reset", None, Instance::reset)
    }

    /// Whether a call returned fmi2Fatal: the instance may not be called again.
    pub fn is_lost(&self) -> bool {
        self.instance.is_lost()
    }

    /// The instance's name.
    pub fn name(&self) -> &str {
        self.instance.name()
    }

    /// The warnings the FMU logged since they were last taken, each once.
    pub fn take_warnings(&self) -> Vec<String> {
        self.instance.take_warnings()
    }
}

/// The FMI 2.0 function `call` as the FMU's version names it.
pub(super) fn named(fmu: &Fmu, call: &'static str) -> &'static str {
    if fmu.info.is_fmi3() {
        super::call_names::in_fmi3(call)
    } else {
        call
    }
}
