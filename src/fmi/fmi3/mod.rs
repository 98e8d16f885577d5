//! FMI 3.0 on the core (Co-Simulation and Model Exchange), the sibling of [`super::fmi2`] over
//! the same [`Model`](crate::fmi::model::Model) trait and the same generic instance.
//!
//! What is shared: the instance ([`crate::fmi::instance::Instance`]) with its call table (one
//! mask of allowed states per function), the get/set checks, the Co-Simulation and Model
//! Exchange calls, FMU states and their bytes, logging, the C boundary. What is FMI 3.0's own:
//! - [`ffi`]: its C types;
//! - [`STANDARD`]: its names of the functions and states, and Event Mode in Co-Simulation;
//! - [`instance`]: the calls only it has — the independent variable `time` and the event
//!   indicators as Float64 variables (value references after the table's), adjoint
//!   derivatives;
//! - [`description`]: `modelDescription.xml` in FMI 3.0's schema from the same table;
//! - [`exports`]: the `fmi3*` C symbols ([`export_fmi3!`](crate::export_fmi3)).
//!
//! Co-Simulation has Event Mode (`hasEventMode`): the state events of lift-off and landing are
//! handled inside fmi3DoStep as in FMI 2.0; with eventModeUsed a step that met one reports
//! eventHandlingNeeded, and the Event Mode that follows has nothing left to update.
//!
//! Not declared, and refused when called: clocks and Scheduled Execution, Configuration Mode
//! (there are no structural parameters), intermediate updates and early return; the other FMI
//! 3.0 types (Float32, Int8 … UInt64, Binary) have no variables.

pub mod description;
pub mod exports;
pub mod ffi;
pub mod instance;

use super::instance::Call;
use super::{Interface, Mode, Standard};

/// FMI 3.0 as the core sees it.
pub static STANDARD: Standard = Standard {
    prefix: "fmi3",
    call_name,
    mode_name,
    instantiate_name: |interface| match interface {
        Interface::ModelExchange => "fmi3InstantiateModelExchange",
        Interface::CoSimulation => "fmi3InstantiateCoSimulation",
    },
    token_name: "instantiationToken",
    cs_event_mode: true,
};

/// A state's FMI 3.0 name: Co-Simulation's stepComplete (and the state after a discarded step)
/// is Step Mode.
fn mode_name(mode: Mode) -> &'static str {
    match mode {
        Mode::StepComplete => "StepMode",
        Mode::StepFailed => "StepMode (after a discarded step)",
        _ => mode.name(),
    }
}

/// A function's FMI 3.0 name: the counterpart where FMI 3.0 renamed or merged the call.
pub const fn call_name(call: Call) -> &'static str {
    use Call::*;
    match call {
        SetDebugLogging => "fmi3SetDebugLogging",
        // FMI 3.0 takes the experiment with fmi3EnterInitializationMode
        SetupExperiment | EnterInitializationMode => "fmi3EnterInitializationMode",
        ExitInitializationMode => "fmi3ExitInitializationMode",
        Terminate => "fmi3Terminate",
        GetReal => "fmi3GetFloat64",
        GetInteger => "fmi3GetInt32",
        GetBoolean => "fmi3GetBoolean",
        GetString => "fmi3GetString",
        SetReal => "fmi3SetFloat64",
        SetInteger => "fmi3SetInt32",
        SetBoolean => "fmi3SetBoolean",
        SetString => "fmi3SetString",
        GetFMUstate => "fmi3GetFMUState",
        SetFMUstate => "fmi3SetFMUState",
        FreeFMUstate => "fmi3FreeFMUState",
        SerializedFMUstateSize => "fmi3SerializedFMUStateSize",
        SerializeFMUstate => "fmi3SerializeFMUState",
        DeSerializeFMUstate => "fmi3DeserializeFMUState",
        GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
        EnterEventMode => "fmi3EnterEventMode",
        NewDiscreteStates => "fmi3UpdateDiscreteStates",
        EnterContinuousTimeMode => "fmi3EnterContinuousTimeMode",
        CompletedIntegratorStep => "fmi3CompletedIntegratorStep",
        SetTime => "fmi3SetTime",
        SetContinuousStates => "fmi3SetContinuousStates",
        GetEventIndicators => "fmi3GetEventIndicators",
        GetContinuousStates => "fmi3GetContinuousStates",
        GetDerivatives => "fmi3GetContinuousStateDerivatives",
        GetNominalsOfContinuousStates => "fmi3GetNominalsOfContinuousStates",
        GetRealOutputDerivatives => "fmi3GetOutputDerivatives",
        DoStep => "fmi3DoStep",
        // FMI 3.0 has no counterpart; no FMI 3.0 symbol makes these calls.
        SetRealInputDerivatives
        | CancelStep
        | GetStatus
        | GetRealStatus
        | GetIntegerStatus
        | GetBooleanStatus
        | GetStringStatus => "(no FMI 3.0 function)",
    }
}
