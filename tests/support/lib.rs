//! Shared helpers of the conformance tests: the built FMU library, loaded through its C
//! function pointers, and a logger that records what the FMU reports per instance.

use std::ffi::{CStr, CString};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Mutex, OnceLock};

pub use fmi_sys::fmi2::*;

/// The workspace root (`WORKSPACE_ROOT`, set in `.cargo/config.toml`).
pub fn workspace_root() -> PathBuf {
    PathBuf::from(env!("WORKSPACE_ROOT"))
}

/// The FMU's shared library, built in release mode once per test run (cargo makes this a
/// no-op when it is up to date), so the tests always load the current code.
/// Builds `package`'s library in release mode and returns its path.
fn built_library(package: &str, library: &str) -> PathBuf {
    let root = workspace_root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
    let status = Command::new(cargo)
        .current_dir(&root)
        .args(["build", "--release", "--quiet", "-p", package, "--lib"])
        .status()
        .expect("running cargo build for the FMU library");
    assert!(status.success(), "building {package} failed");
    let target =
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
    target.join("release").join(format!(
        "{}{library}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ))
}

/// The seat model's library (built once).
pub fn library_path() -> &'static Path {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| built_library("seat-harvester-fmu", "seat_harvester"))
}

/// The library's functions, loaded once.
pub fn binding() -> &'static Fmi2Binding {
    &seat().binding
}

/// An FMU library under test: its functions, its GUID and its variables' value references.
pub struct FmuUnderTest {
    pub binding: Fmi2Binding,
    pub guid: String,
    pub variables: Vec<(String, fmi2ValueReference)>,
}

impl FmuUnderTest {
    pub fn reference(&self, name: &str) -> fmi2ValueReference {
        self.variables
            .iter()
            .find(|(variable, _)| variable == name)
            .map(|(_, reference)| *reference)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }
}

/// The seat model.
pub fn seat() -> &'static FmuUnderTest {
    static FMU: OnceLock<FmuUnderTest> = OnceLock::new();
    FMU.get_or_init(|| FmuUnderTest {
        // SAFETY: the library is our FMU, whose initialisers have no side effects.
        binding: unsafe { Fmi2Binding::new(library_path()) }.expect("loading the FMU library"),
        guid: seat_harvester::guid().to_string(),
        variables: seat_harvester::variables::VARIABLES
            .iter()
            .enumerate()
            .map(|(index, variable)| (variable.name.to_string(), index as u32))
            .collect(),
    })
}

/// The seat controller. Its GUID and variables come from the model description its program
/// prints: one test binary cannot link two FMU crates (each exports the fmi2 symbols).
pub fn controller() -> &'static FmuUnderTest {
    static FMU: OnceLock<FmuUnderTest> = OnceLock::new();
    FMU.get_or_init(|| {
        let library = built_library("seat-controller-fmu", "seat_controller");
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_string());
        let output = Command::new(cargo)
            .current_dir(workspace_root())
            .args([
                "run",
                "--release",
                "--quiet",
                "-p",
                "seat-controller-fmu",
                "--bin",
            ])
            .arg("seat-controller-description")
            .output()
            .expect("running the controller's description program");
        assert!(output.status.success(), "the description program failed");
        let xml = String::from_utf8(output.stdout).expect("UTF-8");
        let attribute = |tag: &str, key: &str| -> String {
            let start = tag.find(&format!(" {key}=\"")).expect(key) + key.len() + 3;
            tag[start..start + tag[start..].find('"').unwrap()].to_string()
        };
        let root = &xml[xml.find("<fmiModelDescription").unwrap()..];
        let guid = attribute(&root[..root.find('>').unwrap()], "guid");
        let variables = xml
            .split("<ScalarVariable")
            .skip(1)
            .map(|tag| {
                let tag = &tag[..tag.find('>').unwrap()];
                (
                    attribute(tag, "name"),
                    attribute(tag, "valueReference").parse().unwrap(),
                )
            })
            .collect();
        FmuUnderTest {
            // SAFETY: as for the seat's library.
            binding: unsafe { Fmi2Binding::new(&library) }.expect("loading the controller"),
            guid,
            variables,
        }
    })
}

/// One message the FMU sent to the logger.
#[derive(Debug, Clone)]
pub struct LoggedMessage {
    pub instance: String,
    pub level: log::Level,
    pub text: String,
}

struct Recorder {
    messages: Mutex<Vec<LoggedMessage>>,
}

impl log::Log for Recorder {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }

    fn log(&self, record: &log::Record) {
        self.messages.lock().unwrap().push(LoggedMessage {
            instance: record.target().to_string(),
            level: record.level(),
            text: record.args().to_string(),
        });
    }

    fn flush(&self) {}
}

fn recorder() -> &'static Recorder {
    static RECORDER: OnceLock<&'static Recorder> = OnceLock::new();
    RECORDER.get_or_init(|| {
        let recorder: &'static Recorder = Box::leak(Box::new(Recorder {
            messages: Mutex::new(Vec::new()),
        }));
        log::set_logger(recorder).expect("the recorder is the only logger");
        log::set_max_level(log::LevelFilter::Trace);
        recorder
    })
}

/// What the FMU logged for the instance of this name.
pub fn messages_for(instance: &str) -> Vec<LoggedMessage> {
    recorder()
        .messages
        .lock()
        .unwrap()
        .iter()
        .filter(|message| message.instance == instance)
        .cloned()
        .collect()
}

/// The callbacks every test instance gets: fmi-sys's C logger, which formats the
/// variadic message and hands it to [`Recorder`].
pub fn callbacks() -> fmi2CallbackFunctions {
    recorder();
    fmi2CallbackFunctions {
        logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// An instance of the FMU, freed on drop.
pub struct Instance {
    pub name: String,
    pub component: fmi2Component,
    pub fmu: &'static FmuUnderTest,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Instance {
    /// A co-simulation instance with the right GUID, or the test fails.
    pub fn new(name: &str) -> Instance {
        Self::try_new(name, fmi2Type_fmi2CoSimulation, seat_harvester::guid())
            .expect("fmi2Instantiate returned NULL")
    }

    pub fn try_new(name: &str, fmu_type: fmi2Type, guid: &str) -> Option<Instance> {
        Self::try_new_of(seat(), name, fmu_type, guid)
    }

    /// An instance of `fmu`, co-simulation, with its own GUID.
    pub fn of(fmu: &'static FmuUnderTest, name: &str) -> Instance {
        Self::try_new_of(fmu, name, fmi2Type_fmi2CoSimulation, &fmu.guid)
            .expect("fmi2Instantiate returned NULL")
    }

    pub fn try_new_of(
        fmu: &'static FmuUnderTest,
        name: &str,
        fmu_type: fmi2Type,
        guid: &str,
    ) -> Option<Instance> {
        let callbacks = Box::new(callbacks());
        let instance_name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        // SAFETY: valid strings and callbacks that outlive the instance.
        let component = unsafe {
            fmu.binding.fmi2Instantiate(
                instance_name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                std::ptr::null(),
                &*callbacks,
                0,
                0,
            )
        };
        (!component.is_null()).then(|| Instance {
            name: name.to_string(),
            component,
            fmu,
            _callbacks: callbacks,
        })
    }

    /// The value reference of a variable.
    pub fn reference(name: &str) -> fmi2ValueReference {
        seat().reference(name)
    }

    /// The value reference of `name` in this instance's FMU.
    pub fn reference_of(&self, name: &str) -> fmi2ValueReference {
        self.fmu.reference(name)
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            self.fmu.binding.fmi2SetupExperiment(
                self.component,
                0,
                0.0,
                start,
                i32::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn enter_initialization(&self) -> fmi2Status {
        unsafe { self.fmu.binding.fmi2EnterInitializationMode(self.component) }
    }

    pub fn exit_initialization(&self) -> fmi2Status {
        unsafe { self.fmu.binding.fmi2ExitInitializationMode(self.component) }
    }

    /// Setup, enter and exit initialisation, asserting success.
    pub fn initialize(&self, stop: Option<f64>) {
        assert_eq!(self.setup(0.0, stop), fmi2Status_fmi2OK);
        assert_eq!(self.enter_initialization(), fmi2Status_fmi2OK);
        assert_eq!(self.exit_initialization(), fmi2Status_fmi2OK);
    }

    pub fn set_real(&self, names: &[&str], values: &[f64]) -> fmi2Status {
        let references: Vec<_> = names.iter().map(|name| self.reference_of(name)).collect();
        self.set_real_by_reference(&references, values)
    }

    pub fn set_real_by_reference(
        &self,
        references: &[fmi2ValueReference],
        values: &[f64],
    ) -> fmi2Status {
        unsafe {
            self.fmu.binding.fmi2SetReal(
                self.component,
                references.as_ptr(),
                references.len(),
                values.as_ptr(),
            )
        }
    }

    pub fn get_real(&self, name: &str) -> Result<f64, fmi2Status> {
        let reference = self.reference_of(name);
        let mut value = f64::NAN;
        let status = unsafe {
            self.fmu
                .binding
                .fmi2GetReal(self.component, &reference, 1, &mut value)
        };
        if status == fmi2Status_fmi2OK {
            Ok(value)
        } else {
            Err(status)
        }
    }

    pub fn do_step(&self, time: f64, step: f64) -> fmi2Status {
        unsafe { self.fmu.binding.fmi2DoStep(self.component, time, step, 1) }
    }

    pub fn terminate(&self) -> fmi2Status {
        unsafe { self.fmu.binding.fmi2Terminate(self.component) }
    }

    pub fn reset(&self) -> fmi2Status {
        unsafe { self.fmu.binding.fmi2Reset(self.component) }
    }

    /// The seat acceleration at every step of `step` from 0 to `stop`.
    pub fn seat_trace(&self, step: f64, stop: f64) -> Vec<f64> {
        let steps = (stop / step).round() as usize;
        let mut trace = Vec::with_capacity(steps + 1);
        trace.push(self.get_real("seat_acceleration").unwrap());
        for n in 0..steps {
            assert_eq!(self.do_step(n as f64 * step, step), fmi2Status_fmi2OK);
            trace.push(self.get_real("seat_acceleration").unwrap());
        }
        trace
    }

    /// The messages logged for this instance.
    pub fn messages(&self) -> Vec<String> {
        messages_for(&self.name)
            .into_iter()
            .map(|message| message.text)
            .collect()
    }

    /// Whether some logged message contains every one of `parts`.
    pub fn logged(&self, parts: &[&str]) -> bool {
        self.messages()
            .iter()
            .any(|text| parts.iter().all(|part| text.contains(part)))
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        unsafe { self.fmu.binding.fmi2FreeInstance(self.component) }
    }
}

/// A C string as Rust text.
///
/// # Safety
/// `pointer` must point to a NUL-terminated string (the FMU returns static ones).
pub unsafe fn text(pointer: *const std::ffi::c_char) -> String {
    // SAFETY: as the caller promises.
    unsafe { CStr::from_ptr(pointer) }
        .to_string_lossy()
        .into_owned()
}
