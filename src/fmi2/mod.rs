//! The FMI 2.0 co-simulation layer. `exports` holds the `fmi2*` C symbols and all `unsafe`
//! code; `instance` is the call-sequence state machine in safe Rust, modelled on the
//! modelica/Reference-FMUs split between the generic FMI layer and the model.

pub mod description;
pub mod exports;
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod state;
pub mod uri;
pub mod variables;

/// fmi2Status.
#[repr(i32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// States of the FMI 2.0 co-simulation state machine (standard section 4.2.4). doStep is
/// synchronous, so stepInProgress and stepCanceled never occur.
#[repr(u8)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Instantiated = 1,
    InitializationMode = 2,
    StepComplete = 4,
    StepFailed = 8,
    Terminated = 16,
    Error = 32,
}

impl Mode {
    pub fn from_u8(v: u8) -> Option<Mode> {
        [Mode::Instantiated, Mode::InitializationMode, Mode::StepComplete, Mode::StepFailed, Mode::Terminated, Mode::Error]
            .into_iter()
            .find(|m| *m as u8 == v)
    }
    pub fn name(self) -> &'static str {
        match self {
            Mode::Instantiated => "Instantiated",
            Mode::InitializationMode => "InitializationMode",
            Mode::StepComplete => "StepComplete",
            Mode::StepFailed => "StepFailed",
            Mode::Terminated => "Terminated",
            Mode::Error => "Error",
        }
    }
}

/// The GUID that modelDescription.xml carries and fmi2Instantiate checks.
pub use variables::guid;
