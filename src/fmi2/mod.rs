//! A generic FMI 2.0 layer (Co-Simulation and Model Exchange) over a narrow model interface,
//! in the spirit of modelica/Reference-FMUs (`model.h` under `fmi2Functions.c`) and rust-fmi's
//! fmi-export (one file per interface type over one generic instance).
//!
//! - [`model`]: the [`model::Model`] trait a model implements, and the [`model::Env`]
//!   context that keeps the call sequence, time and logging out of the model.
//! - [`instance`]: the generic instance, the call table with one state mask per function
//!   (standard sections 3.2.3 and 4.2.4), life cycle and logging.
//! - [`getset`], [`cosim`], [`me`]: the get/set, Co-Simulation and Model Exchange calls.
//! - [`fmu_state`]: FMU states and their portable, versioned, checked bytes.
//! - [`variables`], [`description`]: variable metadata and `modelDescription.xml` from it.
//! - [`exports`]: the `fmi2*` C symbols, the only `unsafe` code of the crate besides the
//!   logger callback in [`logger`].
//!
//! Nothing here knows about trucks: the tests in [`testmodel`] run a damped oscillator
//! through the same layer.

pub mod api;
pub mod cosim;
pub mod description;
pub mod exports;
pub mod ffi;
pub mod fmu_state;
pub mod getset;
pub mod instance;
pub mod logger;
pub mod me;
pub mod model;
pub mod uri;
pub mod variables;

#[cfg(test)]
mod testmodel;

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

/// The FMI standard an instance was created through: its functions' names in messages, and
/// the calls that differ (FMI 3.0 takes the experiment at fmi3EnterInitializationMode, its
/// Boolean is one byte, its event indicators are variables).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

/// The interface type an instance was created for (fmi2Type).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

impl Interface {
    pub fn name(self) -> &'static str {
        match self {
            Interface::ModelExchange => "Model Exchange",
            Interface::CoSimulation => "Co-Simulation",
        }
    }
}

/// States of the FMI 2.0 call sequence: Model Exchange (standard section 3.2.3) and
/// Co-Simulation (section 4.2.4). One bit each, so that a function's allowed states are one
/// mask. doStep is synchronous, so stepInProgress and stepCanceled never occur.
#[repr(u8)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Instantiated = 1,
    InitializationMode = 2,
    /// Model Exchange; FMI 3.0 Co-Simulation with eventModeUsed.
    EventMode = 4,
    /// Model Exchange.
    ContinuousTimeMode = 8,
    /// Co-Simulation.
    StepComplete = 16,
    /// Co-Simulation.
    StepFailed = 32,
    Terminated = 64,
    Error = 128,
}

impl Mode {
    pub const ALL: [Mode; 8] = [
        Mode::Instantiated,
        Mode::InitializationMode,
        Mode::EventMode,
        Mode::ContinuousTimeMode,
        Mode::StepComplete,
        Mode::StepFailed,
        Mode::Terminated,
        Mode::Error,
    ];

    pub fn from_u8(v: u8) -> Option<Mode> {
        Mode::ALL.into_iter().find(|m| *m as u8 == v)
    }

    pub fn name(self) -> &'static str {
        match self {
            Mode::Instantiated => "Instantiated",
            Mode::InitializationMode => "InitializationMode",
            Mode::EventMode => "EventMode",
            Mode::ContinuousTimeMode => "ContinuousTimeMode",
            Mode::StepComplete => "StepComplete",
            Mode::StepFailed => "StepFailed",
            Mode::Terminated => "Terminated",
            Mode::Error => "Error",
        }
    }

    /// The state's name in the given standard: FMI 3.0 calls Co-Simulation's stepComplete
    /// (and the state after a discarded step) Step Mode.
    pub fn name_in(self, standard: Standard) -> &'static str {
        match (standard, self) {
            (Standard::Fmi3, Mode::StepComplete) => "StepMode",
            (Standard::Fmi3, Mode::StepFailed) => "StepMode (after a discarded step)",
            _ => self.name(),
        }
    }

    /// Whether an instance of `interface` can be in this state.
    pub fn belongs_to(self, interface: Interface) -> bool {
        match self {
            // (an FMI 3.0 Co-Simulation instance with eventModeUsed has Event Mode too: see
            // `Instance::may_be_in`)
            Mode::EventMode | Mode::ContinuousTimeMode => interface == Interface::ModelExchange,
            Mode::StepComplete | Mode::StepFailed => interface == Interface::CoSimulation,
            _ => true,
        }
    }

    /// Before fmi2ExitInitializationMode: parameters may change, the start state is not fixed.
    pub fn before_start(self) -> bool {
        matches!(self, Mode::Instantiated | Mode::InitializationMode)
    }
}
