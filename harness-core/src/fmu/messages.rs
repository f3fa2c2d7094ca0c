//! What FMUs send to their logger. The `fmi` crate forwards each message to the `log`
//! crate with the instance name as target; [`install`] keeps the last error of each
//! instance, so that a failed call can say what the FMU said, and prints warnings and
//! errors to standard error when asked to.

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

struct Recorder {
    last_errors: Mutex<HashMap<String, String>>,
    echo: bool,
}

impl log::Log for Recorder {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        metadata.level() <= log::Level::Warn
    }

    fn log(&self, record: &log::Record) {
        if record.level() > log::Level::Warn || record.module_path() != Some("logger") {
            return;
        }
        let text = record.args().to_string();
        if self.echo {
            eprintln!("[{}] {}: {text}", record.target(), record.level());
        }
        if record.level() == log::Level::Error {
            if let Ok(mut last_errors) = self.last_errors.lock() {
                last_errors.insert(record.target().to_string(), text);
            }
        }
    }

    fn flush(&self) {}
}

static RECORDER: OnceLock<&'static Recorder> = OnceLock::new();

/// Installs the recorder as the process's logger (once; later calls do nothing).
pub fn install(echo: bool) {
    RECORDER.get_or_init(|| {
        let recorder: &'static Recorder = Box::leak(Box::new(Recorder {
            last_errors: Mutex::new(HashMap::new()),
            echo,
        }));
        if log::set_logger(recorder).is_ok() {
            log::set_max_level(log::LevelFilter::Warn);
        }
        recorder
    });
}

/// Takes the last error the instance of this name logged.
pub fn take_last_error(instance: &str) -> Option<String> {
    RECORDER
        .get()
        .and_then(|recorder| recorder.last_errors.lock().ok()?.remove(instance))
}
