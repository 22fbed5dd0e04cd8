//! Messages to the importer's logger, filtered by category. Where they go is the FMI
//! version's business (a [`Sink`]: FMI 2.0's is `fmi2::logger`); which are delivered is
//! decided here.

use std::ffi::{c_void, CStr, CString};

/// The severity of a message; each has its log category.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    Event,
    Warning,
    Discard,
    Error,
    Fatal,
}

/// The log categories every FMU of this project declares, in the order of [`Severity`].
pub const CATEGORIES: [&str; 5] = [
    "logEvents",
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logStatusFatal",
];

impl Severity {
    pub const ALL: [Severity; 5] = [
        Severity::Event,
        Severity::Warning,
        Severity::Discard,
        Severity::Error,
        Severity::Fatal,
    ];

    /// The name of the severity's log category.
    pub fn category(self) -> &'static str {
        CATEGORIES[self as usize]
    }
}

/// The importer's logger callback, as an FMI version calls it.
pub trait Sink: Send {
    fn write(&self, instance_name: &CStr, severity: Severity, category: &CStr, message: &CStr);
}

/// An importer's logger callback `F` and the environment pointer it is handed back: each FMI
/// version's [`Sink`] (`fmi2::logger`, `fmi3::logger`) is one, for its callback's type.
pub struct Callback<F> {
    pub function: F,
    pub environment: *mut c_void,
}

// The environment pointer is the importer's, handed back to it unchanged; an instance may be
// moved to another thread between calls, as the standards allow.
unsafe impl<F: Send> Send for Callback<F> {}

/// The importer's logger and which categories are on.
pub struct Log {
    sink: Option<Box<dyn Sink>>,
    instance_name: CString,
    enabled: [bool; CATEGORIES.len()],
}

impl Log {
    /// Messages that explain a status of warning, error or fatal are always delivered: an
    /// error never comes without its reason. `logging_on` (and later
    /// [`Log::set_categories`]) switches the debug categories: events and discards.
    pub fn new(sink: Option<Box<dyn Sink>>, instance_name: &str, logging_on: bool) -> Self {
        let mut log = Log {
            sink,
            instance_name: to_c_string(instance_name),
            enabled: [true; CATEGORIES.len()],
        };
        log.switch_debug(|_| logging_on);
        log
    }

    /// The log of an instance whose importer gave `callback` (none: a log that goes nowhere).
    pub fn to_callback<F: Send + 'static>(
        callback: Option<F>,
        environment: *mut c_void,
        instance_name: &str,
        logging_on: bool,
    ) -> Self
    where
        Callback<F>: Sink,
    {
        let sink = callback.map(|function| {
            Box::new(Callback {
                function,
                environment,
            }) as Box<dyn Sink>
        });
        Log::new(sink, instance_name, logging_on)
    }

    /// A log that goes nowhere (for tests and tools that use a model directly).
    pub fn silent() -> Self {
        Log::new(None, "", false)
    }

    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("")
    }

    fn switch_debug(&mut self, on: impl Fn(usize) -> bool) {
        for severity in [Severity::Event, Severity::Discard] {
            let i = severity as usize;
            self.enabled[i] = on(i);
        }
    }

    /// fmi2SetDebugLogging (FMI 2.0 section 2.1.5; fmi3SetDebugLogging alike): no categories
    /// means all of them; with `on` and categories, only those are output; without `on`,
    /// those are switched off. Warnings, errors and fatal errors stay on whatever is asked.
    pub fn set_categories(&mut self, on: bool, categories: &[&str]) -> Result<(), String> {
        let mut listed = Vec::with_capacity(categories.len());
        for name in categories {
            match CATEGORIES.iter().position(|c| c == name) {
                Some(i) => listed.push(i),
                None => {
                    return Err(format!(
                        "unknown log category \"{name}\"; the categories are {}",
                        CATEGORIES.join(", ")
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
        let Some(sink) = &self.sink else { return };
        if self.enabled[severity as usize] {
            let category = to_c_string(severity.category());
            sink.write(
                &self.instance_name,
                severity,
                &category,
                &to_c_string(message),
            );
        }
    }
}

/// A C string of `s`, a NUL in it replaced by a space.
pub fn to_c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}
