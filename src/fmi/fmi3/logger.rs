//! FMI 3.0's `fmi3LogMessageCallback` as the core's [`Sink`]: the message as it is (FMI 3.0
//! has no format string, and the instance name is the environment's business), with its
//! status and category.

use std::ffi::CStr;

use super::ffi::*;
use crate::fmi::log::{Callback, Severity, Sink};
use crate::fmi::machine::status;

impl Sink
    for Callback<unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String)>
{
    fn write(&self, _instance_name: &CStr, severity: Severity, category: &CStr, message: &CStr) {
        unsafe {
            (self.function)(
                self.environment,
                status(severity),
                category.as_ptr(),
                message.as_ptr(),
            );
        }
    }
}
