//! The FMI core: one generic instance over a narrow model interface, shared by FMI 2.0 and
//! FMI 3.0 as equal siblings on top (modelica/Reference-FMUs keeps `model.h` and
//! `cosimulation.c` under `fmi2Functions.c` and `fmi3Functions.c` the same way).
//!
//! - [`model`]: the [`model::Model`] trait a model implements, and the [`model::Env`]
//!   context that keeps the call sequence, time and logging out of the model.
//! - [`instance`]: the generic instance, the call table with one state mask per function
//!   (FMI 2.0 sections 3.2.3 and 4.2.4, FMI 3.0 section 3.1), life cycle and logging.
//! - [`getset`], [`cosim`], [`me`]: the get/set, Co-Simulation and Model Exchange calls.
//! - [`fmu_state`]: FMU states and their portable, versioned, checked bytes.
//! - [`variables`], [`xml`]: variable metadata, and what both model descriptions write alike.
//! - [`api`]: the object-safe view of an instance of any model, which the C symbols call.
//! - [`boundary`]: the C boundary both standards share (instance pointers, arrays, strings,
//!   panics, FMU state pointers, picking the model at instantiation) and the [`calls!`](crate::calls)
//!   macro that stamps each C symbol from one row; with the logger callback in [`logger`], the
//!   only `unsafe` code of the crate.
//! - [`fmi2`] and [`fmi3`]: each standard's C types, names, model description and C symbols.
//!
//! Nothing here knows about trucks: the tests in `testmodel` run a damped oscillator
//! through the same layer.

pub mod api;
pub mod boundary;
pub mod cosim;
pub mod fmi2;
pub mod fmi3;
pub mod fmu_state;
pub mod getset;
pub mod instance;
pub mod logger;
pub mod me;
pub mod model;
pub mod variables;
pub mod xml;

#[cfg(test)]
mod testmodel;

use instance::Call;

/// A call's status: fmi2Status and fmi3Status have the same values (FMI 3.0 drops Pending).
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

/// What the core needs of the standard an instance was created through: its names (for
/// messages) and the rules that differ. [`fmi2::STANDARD`] and [`fmi3::STANDARD`] are the two.
#[derive(Debug)]
pub struct Standard {
    /// The prefix of the standard's function names: "fmi2", "fmi3".
    pub prefix: &'static str,
    /// A function's name in this standard (the counterpart where the standard renamed or merged
    /// the call).
    pub call_name: fn(Call) -> &'static str,
    /// A state's name in this standard.
    pub mode_name: fn(Mode) -> &'static str,
    /// The name of the function that instantiates for an interface type.
    pub instantiate_name: fn(Interface) -> &'static str,
    /// What the instantiate call names the GUID: fmuGUID, instantiationToken.
    pub token_name: &'static str,
    /// Co-Simulation may have Event Mode (FMI 3.0's eventModeUsed); Event Mode's calls then
    /// belong to Co-Simulation too.
    pub cs_event_mode: bool,
}

impl PartialEq for Standard {
    fn eq(&self, other: &Self) -> bool {
        self.prefix == other.prefix
    }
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

/// States of the call sequence: Model Exchange (FMI 2.0 section 3.2.3) and Co-Simulation
/// (section 4.2.4); FMI 3.0 has the same, with Step Mode for stepComplete and Event Mode in
/// Co-Simulation with eventModeUsed. One bit each, so that a function's allowed states are one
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

    /// The state's name in the given standard.
    pub fn name_in(self, standard: &Standard) -> &'static str {
        (standard.mode_name)(self)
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
