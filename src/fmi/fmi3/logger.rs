//! FMI 3.0's `fmi3LogMessageCallback` as the core's [`Sink`]: the message as it is (FMI 3.0
//! has no format string), with its status and category.

use std::ffi::CStr;

use super::ffi::*;
use crate::fmi::log::{to_c_string, Log, Severity, Sink};

struct Logger {
    callback: unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String),
    environment: fmi3InstanceEnvironment,
}

// The environment pointer is the importer's, handed back to it unchanged; an instance may be
// moved to another thread between calls, as the standard allows.
unsafe impl Send for Logger {}

/// The status a message of `severity` explains.
pub fn status(severity: Severity) -> fmi3Status {
    match severity {
        Severity::Event => fmi3OK,
        Severity::Warning => fmi3Warning,
        Severity::Discard => fmi3Discard,
        Severity::Error => fmi3Error,
        Severity::Fatal => fmi3Fatal,
    }
}

impl Sink for Logger {
    fn write(&self, _instance_name: &CStr, severity: Severity, category: &str, message: &str) {
        let category = to_c_string(category);
        let text = to_c_string(message);
        unsafe {
            (self.callback)(
                self.environment,
                status(severity),
                category.as_ptr(),
                text.as_ptr(),
            );
        }
    }
}

/// The log of an instance whose importer gave `callback` (none: a log that goes nowhere).
pub fn log(
    callback: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
    instance_name: &str,
    logging_on: bool,
) -> Log {
    let sink = callback.map(|callback| {
        Box::new(Logger {
            callback,
            environment,
        }) as Box<dyn Sink>
    });
    Log::new(sink, instance_name, logging_on)
}
