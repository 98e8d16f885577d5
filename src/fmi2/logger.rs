//! Delivery of log messages to the importer's logger callback.

use std::ffi::{c_void, CString};

use super::ffi::{fmi2CallbackLogger, fmi2Status};
use super::Status;

/// Log categories declared in the model description.
pub const CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Instantiation, initialization, contact (state) events and time events"),
    ("logStatusWarning", "Calls that returned fmi2Warning"),
    ("logStatusDiscard", "Calls that returned fmi2Discard"),
    ("logStatusError", "Calls that returned fmi2Error, with the reason (always reported)"),
    ("logAll", "Everything"),
];

/// The importer's logger and environment pointer, as handed to fmi2Instantiate.
pub struct Logger {
    callback: Option<fmi2CallbackLogger>,
    env: *mut c_void,
    name: CString,
}

impl Logger {
    pub fn new(callback: Option<fmi2CallbackLogger>, env: *mut c_void, instance_name: &str) -> Self {
        Self { callback, env, name: to_cstring(instance_name) }
    }

    /// A logger that drops every message (for tests of the safe layer).
    pub fn silent() -> Self {
        Self::new(None, std::ptr::null_mut(), "")
    }

    pub fn log(&self, status: Status, category: &str, message: &str) {
        let Some(cb) = self.callback else { return };
        // The logger formats printf-style: '%' is doubled so that the text can never be read
        // as a conversion (a naive logger that prints verbatim shows "%%", nothing worse).
        let msg = to_cstring(&message.replace('%', "%%"));
        let cat = to_cstring(category);
        // SAFETY: the importer promised a callback of this signature valid for the
        // instance's lifetime; every pointer passed is a NUL-terminated string we own.
        unsafe { cb(self.env, self.name.as_ptr(), status as fmi2Status, cat.as_ptr(), msg.as_ptr()) }
    }
}

/// A C string from any text: interior NUL bytes are replaced so that nothing is cut off.
pub fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{2400}")).expect("NUL bytes were replaced")
}
