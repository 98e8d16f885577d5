//! FMI 2.0 on the core: its C types ([`ffi`]), its names ([`STANDARD`]), its model
//! description ([`description`]), its resource URI ([`uri`]) and its C symbols ([`exports`],
//! [`export_fmi2!`](crate::export_fmi2)).

pub mod description;
pub mod exports;
pub mod ffi;
pub mod uri;

use super::instance::{Call, Instantiation};
use super::logger::Logger;
use super::{Interface, Mode, Standard};

/// FMI 2.0 as the core sees it.
pub static STANDARD: Standard = Standard {
    prefix: "fmi2",
    call_name,
    mode_name: Mode::name,
    instantiate_name: |_| "fmi2Instantiate",
    token_name: "fmuGUID",
    cs_event_mode: false,
};

/// A function's FMI 2.0 name.
pub const fn call_name(call: Call) -> &'static str {
    use Call::*;
    match call {
        SetDebugLogging => "fmi2SetDebugLogging",
        SetupExperiment => "fmi2SetupExperiment",
        EnterInitializationMode => "fmi2EnterInitializationMode",
        ExitInitializationMode => "fmi2ExitInitializationMode",
        Terminate => "fmi2Terminate",
        GetReal => "fmi2GetReal",
        GetInteger => "fmi2GetInteger",
        GetBoolean => "fmi2GetBoolean",
        GetString => "fmi2GetString",
        SetReal => "fmi2SetReal",
        SetInteger => "fmi2SetInteger",
        SetBoolean => "fmi2SetBoolean",
        SetString => "fmi2SetString",
        GetFMUstate => "fmi2GetFMUstate",
        SetFMUstate => "fmi2SetFMUstate",
        FreeFMUstate => "fmi2FreeFMUstate",
        SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
        SerializeFMUstate => "fmi2SerializeFMUstate",
        DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
        GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
        EnterEventMode => "fmi2EnterEventMode",
        NewDiscreteStates => "fmi2NewDiscreteStates",
        EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
        CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
        SetTime => "fmi2SetTime",
        SetContinuousStates => "fmi2SetContinuousStates",
        GetEventIndicators => "fmi2GetEventIndicators",
        GetContinuousStates => "fmi2GetContinuousStates",
        GetDerivatives => "fmi2GetDerivatives",
        GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
        SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
        GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
        DoStep => "fmi2DoStep",
        CancelStep => "fmi2CancelStep",
        GetStatus => "fmi2GetStatus",
        GetRealStatus => "fmi2GetRealStatus",
        GetIntegerStatus => "fmi2GetIntegerStatus",
        GetBooleanStatus => "fmi2GetBooleanStatus",
        GetStringStatus => "fmi2GetStringStatus",
    }
}

/// fmi2Instantiate's arguments as the core takes them: the resource location is a file URI
/// (NULL or one that is not a folder's: a warning, and no resources).
pub fn instantiation<'a>(
    name: Option<&'a str>,
    interface: Interface,
    guid: Option<&'a str>,
    resource_location: Option<&str>,
    logger: Logger,
    logging_on: bool,
) -> Instantiation<'a> {
    let resources = match resource_location {
        Some(uri) => uri::file_uri_to_path(uri)
            .map(Some)
            .map_err(|e| format!("fmi2Instantiate: {e}; resources will not be available")),
        None => Err(
            "fmi2Instantiate: fmuResourceLocation is NULL; resources will not be available".into(),
        ),
    };
    Instantiation {
        standard: &STANDARD,
        interface,
        name,
        token: guid,
        resources,
        logger,
        logging_on,
        event_mode_used: false,
    }
}
