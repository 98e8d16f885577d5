//! Delivery of log messages to the importer's logger callback.

use std::ffi::{c_char, c_void, CString};

use super::fmi2::ffi::{fmi2CallbackLogger, fmi2Status};
use super::Status;

/// Log categories declared in the model description.
pub const CATEGORIES: &[(&str, &str)] = &[
    (
        "logEvents",
        "Instantiation, initialization, contact (state) events and time events",
    ),
    ("logStatusWarning", "Calls that returned fmi2Warning"),
    ("logStatusDiscard", "Calls that returned fmi2Discard"),
    (
        "logStatusError",
        "Calls that returned fmi2Error, with the reason (always reported)",
    ),
    ("logAll", "Everything"),
];

/// FMI 3.0's logMessage callback (not variadic: the message is final text).
pub type Fmi3LogMessage = unsafe extern "C" fn(
    env: *mut c_void,
    status: i32,
    category: *const c_char,
    message: *const c_char,
);

#[derive(Clone, Copy)]
enum Sink {
    Fmi2(fmi2CallbackLogger),
    Fmi3(Fmi3LogMessage),
}

/// The importer's logger and environment pointer, as handed to fmi2Instantiate or
/// fmi3Instantiate*.
pub struct Logger {
    callback: Option<Sink>,
    env: *mut c_void,
    name: CString,
}

impl Logger {
    pub fn new(
        callback: Option<fmi2CallbackLogger>,
        env: *mut c_void,
        instance_name: &str,
    ) -> Self {
        Self {
            callback: callback.map(Sink::Fmi2),
            env,
            name: to_cstring(instance_name),
        }
    }

    /// FMI 3.0's logger (the instance environment pointer is passed back with each message).
    pub fn fmi3(callback: Option<Fmi3LogMessage>, env: *mut c_void, instance_name: &str) -> Self {
        Self {
            callback: callback.map(Sink::Fmi3),
            env,
            name: to_cstring(instance_name),
        }
    }

    /// A logger that drops every message (for tests of the safe layer).
    pub fn silent() -> Self {
        Self::new(None, std::ptr::null_mut(), "")
    }

    pub fn log(&self, status: Status, category: &str, message: &str) {
        let Some(sink) = self.callback else { return };
        let cat = to_cstring(category);
        match sink {
            Sink::Fmi2(cb) => {
                // The logger formats printf-style: '%' is doubled so that the text can never be
                // read as a conversion (a naive logger that prints verbatim shows "%%", nothing
                // worse).
                let msg = to_cstring(&message.replace('%', "%%"));
                // SAFETY: the importer promised a callback of this signature valid for the
                // instance's lifetime; every pointer passed is a NUL-terminated string we own.
                unsafe {
                    cb(
                        self.env,
                        self.name.as_ptr(),
                        status as fmi2Status,
                        cat.as_ptr(),
                        msg.as_ptr(),
                    )
                }
            }
            Sink::Fmi3(cb) => {
                let msg = to_cstring(message);
                // SAFETY: as above, for FMI 3.0's logMessage signature (fmi3Status is an int).
                unsafe { cb(self.env, status as i32, cat.as_ptr(), msg.as_ptr()) }
            }
        }
    }
}

/// A C string from any text: interior NUL bytes are replaced so that nothing is cut off.
pub fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{2400}")).expect("NUL bytes were replaced")
}
