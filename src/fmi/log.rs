//! Messages to the importer's logger callback, filtered by category.

use std::ffi::{c_char, CString};

use super::description::LOG_CATEGORIES;
use super::ffi::*;

/// The severity of a message; each has its log category.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    Event,
    Warning,
    Discard,
    Error,
    Fatal,
}

impl Severity {
    fn category_index(self) -> usize {
        self as usize // the order of LOG_CATEGORIES
    }
    fn status(self) -> fmi2Status {
        match self {
            Severity::Event => fmi2OK,
            Severity::Warning => fmi2Warning,
            Severity::Discard => fmi2Discard,
            Severity::Error => fmi2Error,
            Severity::Fatal => fmi2Fatal,
        }
    }
}

/// The importer's logger and which categories are on.
pub struct Log {
    callback: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: [bool; LOG_CATEGORIES.len()],
}

// The environment pointer is the importer's, handed back to it unchanged; an instance may be
// moved to another thread between calls, as the standard allows.
unsafe impl Send for Log {}

impl Log {
    /// Messages that explain a status of fmi2Warning, fmi2Error or fmi2Fatal are always
    /// delivered: an error never comes without its reason. `logging_on` (and later
    /// fmi2SetDebugLogging) switches the debug categories: events and discards.
    pub fn new(
        callback: fmi2CallbackLogger,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        logging_on: bool,
    ) -> Self {
        let mut log = Log {
            callback,
            environment,
            instance_name: to_c_string(instance_name),
            enabled: [true; LOG_CATEGORIES.len()],
        };
        log.switch_debug(|_| logging_on);
        log
    }

    /// A log that goes nowhere (for tests and tools that use a model directly).
    pub fn silent() -> Self {
        Log::new(None, std::ptr::null_mut(), "", false)
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("")
    }

    fn switch_debug(&mut self, on: impl Fn(usize) -> bool) {
        for severity in [Severity::Event, Severity::Discard] {
            let i = severity.category_index();
            self.enabled[i] = on(i);
        }
    }

    /// fmi2SetDebugLogging (FMI 2.0 section 2.1.5): no categories means all of them; with
    /// `on` and categories, only those are output; without `on`, those are switched off.
    /// Warnings, errors and fatal errors stay on whatever is asked.
    pub fn set_categories(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        let mut listed = Vec::with_capacity(categories.len());
        for name in categories {
            match LOG_CATEGORIES.iter().position(|(c, _)| c == name) {
                Some(i) => listed.push(i),
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(c, _)| *c).collect();
                    return Err(format!(
                        "unknown log category \"{name}\"; the categories are {}",
                        known.join(", ")
                    ));
                }
            }
        }
        let before = self.enabled;
        match (on, listed.is_empty()) {
            (_, true) => self.switch_debug(|_| on),
            (true, false) => self.switch_debug(|i| listed.contains(&i)),
            (false, false) => self.switch_debug(|i| before[i] && !listed.contains(&i)),
        }
        Ok(())
    }

    pub fn event(&self, message: &str) {
        self.message(Severity::Event, message);
    }

    pub fn message(&self, severity: Severity, message: &str) {
        let Some(logger) = self.callback else { return };
        let index = severity.category_index();
        if !self.enabled[index] {
            return;
        }
        let category = to_c_string(LOG_CATEGORIES[index].0);
        let text = to_c_string(message);
        // The message goes as an argument of a "%s" format, never as the format itself.
        unsafe {
            logger(
                self.environment,
                self.instance_name.as_ptr(),
                severity.status(),
                category.as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr() as *const c_char,
            );
        }
    }
}

fn to_c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}
