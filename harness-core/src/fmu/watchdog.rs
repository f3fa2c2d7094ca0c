//! A watchdog for FMI calls that never return, in the harness's own process.
//!
//! A run's time limit is checked between communication steps ([`crate::fmu::stepping`]), so
//! a call that never returns (an `fmi2DoStep` in an endless loop) would hold the run for
//! ever. Each instance has a [`CallSlot`] that says which FMI call it is in (two relaxed
//! stores per call) and the deadline of the run it belongs to. Once [`install`]ed (the
//! command line does), one thread looks at every slot a few times a second; a call still in
//! progress past its run's deadline plus the grace is reported to the handler, which ends the
//! process (a thread stuck in foreign code cannot be stopped any other way). Without
//! `install` nothing is watched.

use std::sync::atomic::{AtomicU64, AtomicU8, Ordering};
use std::sync::{Arc, Mutex, OnceLock, Weak};
use std::time::{Duration, Instant};

/// The FMI calls an instance makes, as a slot records them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Call {
    None = 0,
    Instantiate,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    DoStep,
    GetReal,
    GetInteger,
    GetBoolean,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetStatus,
    Terminate,
    Reset,
    FreeInstance,
}

impl Call {
    const ALL: [Call; 17] = [
        Call::None,
        Call::Instantiate,
        Call::SetupExperiment,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::DoStep,
        Call::GetReal,
        Call::GetInteger,
        Call::GetBoolean,
        Call::SetReal,
        Call::SetInteger,
        Call::SetBoolean,
        Call::SetString,
        Call::GetStatus,
        Call::Terminate,
        Call::Reset,
        Call::FreeInstance,
    ];

    /// Every call, in code order.
    pub fn all() -> [Call; 17] {
        Call::ALL
    }

    /// The function's name in FMI 3.0 (`fmi3`) or FMI 2.0.
    pub fn name_in(self, fmi3: bool) -> &'static str {
        if fmi3 {
            super::call_names::in_fmi3(self.name())
        } else {
            self.name()
        }
    }

    /// The function's name in the FMI 2.0 standard.
    pub fn name(self) -> &'static str {
        match self {
            Call::None => "no call",
            Call::Instantiate => "fmi2Instantiate",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::DoStep => "fmi2DoStep",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetString => "fmi2SetString",
            Call::GetStatus => "fmi2Get*Status",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::FreeInstance => "fmi2FreeInstance",
        }
    }

    fn from_code(code: u8) -> Call {
        Call::ALL
            .get(usize::from(code))
            .copied()
            .unwrap_or(Call::None)
    }
}

/// What the handler is told of a call that did not return.
#[derive(Debug, Clone, PartialEq)]
pub struct HungCall {
    /// The FMU (its path) and the instance's name.
    pub fmu: String,
    pub instance: String,
    pub call: Call,
    /// Whether the FMU is an FMI 3.0 one (the call is named as FMI 3.0 names it).
    pub fmi3: bool,
    /// The run's time limit.
    pub limit: Duration,
}

impl std::fmt::Display for HungCall {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            formatter,
            "{} (instance {}): {} did not return within the run's time limit of {} s",
            self.fmu,
            self.instance,
            self.call.name_in(self.fmi3),
            self.limit.as_secs_f64()
        )
    }
}

/// One instance's call in progress and its run's deadline.
#[derive(Debug)]
pub struct CallSlot {
    fmu: String,
    instance: String,
    fmi3: bool,
    call: AtomicU8,
    /// Milliseconds after the watchdog's epoch; 0: no deadline.
    deadline_ms: AtomicU64,
    limit_ms: AtomicU64,
}

impl CallSlot {
    /// A slot for instance `instance` of the FMU `fmu` (an FMI 3.0 one if `fmi3`), watched
    /// once [`install`] has run.
    pub fn new(fmu: &str, instance: &str, fmi3: bool) -> Arc<CallSlot> {
        let slot = Arc::new(CallSlot {
            fmu: fmu.to_string(),
            instance: instance.to_string(),
            fmi3,
            call: AtomicU8::new(Call::None as u8),
            deadline_ms: AtomicU64::new(0),
            limit_ms: AtomicU64::new(0),
        });
        if let Ok(mut slots) = registry().lock() {
            slots.retain(|slot| slot.strong_count() > 0);
            slots.push(Arc::downgrade(&slot));
        }
        slot
    }

    /// The instance enters `call`.
    #[inline]
    pub fn enter(&self, call: Call) {
        self.call.store(call as u8, Ordering::Relaxed);
    }

    /// The call returned.
    #[inline]
    pub fn leave(&self) {
        self.call.store(Call::None as u8, Ordering::Relaxed);
    }

    /// A run of `limit` (none: unwatched) begins now.
    pub fn begin_run(&self, limit: Option<Duration>) {
        match limit {
            Some(limit) => {
                let deadline = elapsed_ms().saturating_add(duration_ms(limit)).max(1);
                self.limit_ms.store(duration_ms(limit), Ordering::Relaxed);
                self.deadline_ms.store(deadline, Ordering::Relaxed);
            }
            None => self.deadline_ms.store(0, Ordering::Relaxed),
        }
    }

    /// The call this slot's instance is stuck in at `now_ms` past its deadline and `grace`.
    fn hung(&self, now_ms: u64, grace_ms: u64) -> Option<HungCall> {
        let deadline = self.deadline_ms.load(Ordering::Relaxed);
        let call = Call::from_code(self.call.load(Ordering::Relaxed));
        (deadline != 0 && call != Call::None && now_ms > deadline.saturating_add(grace_ms)).then(
            || HungCall {
                fmu: self.fmu.clone(),
                instance: self.instance.clone(),
                call,
                fmi3: self.fmi3,
                limit: Duration::from_millis(self.limit_ms.load(Ordering::Relaxed)),
            },
        )
    }
}

fn registry() -> &'static Mutex<Vec<Weak<CallSlot>>> {
    static SLOTS: OnceLock<Mutex<Vec<Weak<CallSlot>>>> = OnceLock::new();
    SLOTS.get_or_init(|| Mutex::new(Vec::new()))
}

fn epoch() -> Instant {
    static EPOCH: OnceLock<Instant> = OnceLock::new();
    *EPOCH.get_or_init(Instant::now)
}

fn elapsed_ms() -> u64 {
    duration_ms(epoch().elapsed())
}

fn duration_ms(duration: Duration) -> u64 {
    u64::try_from(duration.as_millis()).unwrap_or(u64::MAX)
}

/// How often the watchdog looks at the slots.
const LOOK_EVERY: Duration = Duration::from_millis(100);

/// Starts the watchdog (once per process; later calls do nothing): a call in progress
/// `grace` past its run's deadline is handed to `handler`, which is expected to end the
/// process.
pub fn install(grace: Duration, handler: impl Fn(HungCall) + Send + 'static) {
    static INSTALLED: OnceLock<()> = OnceLock::new();
    if INSTALLED.set(()).is_err() {
        return;
    }
    epoch();
    let grace_ms = duration_ms(grace);
    let _ = std::thread::Builder::new()
        .name("fmi-watchdog".into())
        .spawn(move || loop {
            std::thread::sleep(LOOK_EVERY);
            let now = elapsed_ms();
            let hung = registry().lock().ok().and_then(|slots| {
                slots
                    .iter()
                    .filter_map(Weak::upgrade)
                    .find_map(|slot| slot.hung(now, grace_ms))
            });
            if let Some(hung) = hung {
                handler(hung);
            }
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_call_past_its_deadline_and_grace_is_hung_and_no_other() {
        let slot = CallSlot::new("a.fmu", "a", false);
        slot.begin_run(Some(Duration::from_millis(1000)));
        let deadline = slot.deadline_ms.load(Ordering::Relaxed);
        slot.enter(Call::DoStep);
        assert_eq!(slot.hung(deadline + 400, 500), None, "within the grace");
        let hung = slot.hung(deadline + 501, 500).unwrap();
        assert_eq!(hung.call, Call::DoStep);
        assert_eq!(hung.limit, Duration::from_secs(1));
        assert_eq!(
            hung.to_string(),
            "a.fmu (instance a): fmi2DoStep did not return within the run's time limit of 1 s"
        );
        slot.leave();
        assert_eq!(slot.hung(deadline + 10_000, 500), None, "between calls");
        slot.enter(Call::GetReal);
        slot.begin_run(None);
        assert_eq!(slot.hung(u64::MAX / 2, 500), None, "a run without a limit");
    }

    #[test]
    fn every_call_code_reads_back_as_its_call() {
        for call in Call::ALL {
            assert_eq!(Call::from_code(call as u8), call);
        }
        assert_eq!(Call::from_code(200), Call::None);
    }
}
