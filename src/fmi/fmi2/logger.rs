//! FMI 2.0's logger callback as the core's [`Sink`]: a message with its status and category.

use std::ffi::CStr;

use super::ffi::*;
use crate::fmi::log::{Callback, Severity, Sink};
use crate::fmi::machine::status;

/// The importer's `fmi2CallbackLogger` and its component environment.
impl Sink
    for Callback<
        unsafe extern "C" fn(
            fmi2ComponentEnvironment,
            fmi2String,
            fmi2Status,
            fmi2String,
            fmi2String,
            ...
        ),
    >
{
    fn write(&self, instance_name: &CStr, severity: Severity, category: &CStr, message: &CStr) {
        // The message goes as an argument of a "%s" format, never as the format itself.
        unsafe {
            (self.function)(
                self.environment,
                instance_name.as_ptr(),
                status(severity),
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            );
        }
    }
}
