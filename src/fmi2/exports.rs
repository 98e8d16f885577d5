//! The `fmi2*` C symbols. Each is a thin shim: check the pointers, turn them into slices and
//! strings, and call the safe [`Instance`](super::instance::Instance) method inside a panic
//! guard. With the logger callback in `logger.rs`, this file holds all `unsafe` code of the
//! FMU.
//!
//! A shared library carries one set of fmi2 symbols. [`export_fmi2!`](crate::export_fmi2),
//! invoked once by the library with its models, generates them: fmi2Instantiate picks the
//! model by the GUID the importer passes (each FMU's modelDescription.xml has its own) and
//! refuses any other GUID with the known ones listed; the other calls go through [`Api`]. This
//! layer names no model (rust-fmi's `export_fmu!` pattern).
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::not_unsafe_ptr_arg_deref)]
#![deny(unsafe_op_in_unsafe_fn)]

use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::api::Api;
use super::ffi::*;
use super::Status;

pub type Inst = dyn Api;

/// What fmi2Component points to. The magic word lets us refuse a pointer that is not (or no
/// longer) one of our instances instead of corrupting memory.
pub struct Component {
    magic: u64,
    inst: Box<Inst>,
}

const MAGIC: u64 = 0x5454_5255_434b_2d32; // "TTRUCK-2"
const FREED: u64 = 0xdead_dead_dead_dead;

pub const ERROR: fmi2Status = Status::Error as fmi2Status;

/// The instance behind `c`, or None for NULL, a misaligned pointer or one that is not (or no
/// longer) one of ours.
///
/// # Safety
/// `c` is NULL or points to readable memory of at least a `Component`'s size: what
/// fmi2Instantiate returned (the FMI contract). The magic check catches freed or foreign
/// pointers in practice; it cannot make a dangling pointer safe, which no C API can.
pub unsafe fn component<'a>(c: fmi2Component) -> Option<&'a mut Component> {
    if c.is_null() || (c as usize) % std::mem::align_of::<Component>() != 0 {
        return None;
    }
    // SAFETY: non-null and aligned, and readable by the caller's contract.
    let comp = unsafe { &mut *(c as *mut Component) };
    (comp.magic == MAGIC).then_some(comp)
}

/// Boxes a new instance as the fmi2Component handed to the importer.
pub fn new_component(inst: Box<Inst>) -> fmi2Component {
    Box::into_raw(Box::new(Component { magic: MAGIC, inst })) as fmi2Component
}

/// fmi2FreeInstance: frees the component, marking its memory first so that a second free or a
/// later call is refused by [`component`].
///
/// # Safety
/// As for [`component`].
pub unsafe fn free_component(c: fmi2Component) {
    // SAFETY: the caller's contract.
    if unsafe { component(c) }.is_none() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `component` confirmed a live Component, made by Box::into_raw in `new_component`.
        let mut b = unsafe { Box::from_raw(c as *mut Component) };
        b.magic = FREED;
        drop(b);
    }));
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| p.downcast_ref::<String>().cloned()).unwrap_or_else(|| "panic".into())
}

/// Runs `f` on the instance behind `c`, never letting a panic cross the C boundary.
///
/// # Safety
/// As for [`component`].
#[inline]
pub unsafe fn with(c: fmi2Component, func: &str, f: impl FnOnce(&mut Inst) -> Status) -> fmi2Status {
    // SAFETY: the caller's contract.
    let Some(comp) = (unsafe { component(c) }) else { return ERROR };
    match catch_unwind(AssertUnwindSafe(|| f(&mut *comp.inst))) {
        Ok(s) => s as fmi2Status,
        Err(p) => {
            let what = panic_text(&*p);
            let _ = catch_unwind(AssertUnwindSafe(|| comp.inst.on_panic(func, &what)));
            ERROR
        }
    }
}

/// A slice from a C array; `None` for NULL with n > 0.
///
/// # Safety
/// `p` is NULL or points to `n` initialised `T`s that stay valid and unmodified for `'a` (the
/// call): FMI 2.0's contract for every array argument, whose length the importer passes.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: non-null, and n elements by the caller's contract.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// A mutable slice from a C array; `None` for NULL with n > 0.
///
/// # Safety
/// `p` is NULL or points to `n` writable `T`s that nothing else accesses during `'a`.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: non-null, and n exclusive elements by the caller's contract.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A string argument; `None` for NULL or text that is not UTF-8.
///
/// # Safety
/// `p` is NULL or points to a NUL-terminated string valid for `'a`.
pub unsafe fn text<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: NUL-terminated and valid by the caller's contract.
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

pub fn null_arg(inst: &Inst, func: &str, what: &str) -> Status {
    inst.fail_text(func, &format!("{what} is NULL"))
}


// ----- FMU states, shared by the fmi2 and fmi3 symbols -------------------------------------------
// (FMI 2.0's fmi2FMUstate and FMI 3.0's fmi3FMUState are both `void*` keys of the instance's
// store; `func` names the calling function in messages.)

/// fmi2GetFMUstate / fmi3GetFMUState: a new state (`*state` NULL) or `*state` overwritten.
///
/// # Safety
/// `state` is NULL or points to a writable state pointer.
pub unsafe fn state_get(inst: &mut Inst, func: &str, state: *mut *mut std::ffi::c_void) -> Status {
    if state.is_null() {
        return null_arg(inst, func, "FMU state");
    }
    // SAFETY: non-null, writable by the caller's contract.
    let into = unsafe { (!(*state).is_null()).then(|| *state as usize) };
    match inst.get_fmu_state(into) {
        Ok(key) => {
            // SAFETY: as above.
            unsafe { *state = key as *mut std::ffi::c_void };
            Status::Ok
        }
        Err(s) => s,
    }
}

/// fmi2SetFMUstate / fmi3SetFMUState: the state is looked up by its key, never read.
pub fn state_set(inst: &mut Inst, func: &str, state: *mut std::ffi::c_void) -> Status {
    if state.is_null() {
        return null_arg(inst, func, "FMU state");
    }
    inst.set_fmu_state(state as usize)
}

/// fmi2FreeFMUstate / fmi3FreeFMUState: NULL (or a pointer to NULL) is ignored, as the
/// standards have it; `*state` is set to NULL once freed.
///
/// # Safety
/// `state` is NULL or points to a readable, writable state pointer.
pub unsafe fn state_free(inst: &mut Inst, state: *mut *mut std::ffi::c_void) -> Status {
    // SAFETY: checked for NULL before it is read; writable by the caller's contract.
    unsafe {
        if state.is_null() || (*state).is_null() {
            return Status::Ok;
        }
        let s = inst.free_fmu_state(*state as usize);
        if s == Status::Ok {
            *state = std::ptr::null_mut();
        }
        s
    }
}

/// fmi2SerializedFMUstateSize / fmi3SerializedFMUStateSize.
///
/// # Safety
/// `size` is NULL or writable.
pub unsafe fn state_size(inst: &mut Inst, func: &str, state: *mut std::ffi::c_void, size: *mut usize) -> Status {
    if size.is_null() || state.is_null() {
        return null_arg(inst, func, "FMU state or size");
    }
    match inst.serialized_size(state as usize) {
        Ok(n) => {
            // SAFETY: non-null, writable by the caller's contract.
            unsafe { *size = n };
            Status::Ok
        }
        Err(s) => s,
    }
}

/// fmi2SerializeFMUstate / fmi3SerializeFMUState.
///
/// # Safety
/// `bytes` is NULL or holds `size` writable bytes.
pub unsafe fn state_serialize(inst: &mut Inst, func: &str, state: *mut std::ffi::c_void, bytes: *mut u8, size: usize) -> Status {
    if state.is_null() {
        return null_arg(inst, func, "FMU state");
    }
    // SAFETY: the caller's contract.
    match unsafe { slice_mut(bytes, size) } {
        Some(out) => inst.serialize(state as usize, out),
        None => null_arg(inst, func, "serializedState"),
    }
}

/// fmi2DeSerializeFMUstate / fmi3DeserializeFMUState: into a new state (`*state` NULL) or
/// `*state`.
///
/// # Safety
/// `bytes` is NULL or holds `size` readable bytes; `state` is NULL or a readable, writable
/// state pointer.
pub unsafe fn state_deserialize(inst: &mut Inst, func: &str, bytes: *const u8, size: usize, state: *mut *mut std::ffi::c_void) -> Status {
    if state.is_null() {
        return null_arg(inst, func, "FMU state");
    }
    // SAFETY: the caller's contract.
    let Some(b) = (unsafe { slice(bytes, size) }) else { return null_arg(inst, func, "serializedState") };
    // SAFETY: non-null, readable and writable by the caller's contract.
    let into = unsafe { (!(*state).is_null()).then(|| *state as usize) };
    match inst.deserialize(b, into) {
        Ok(key) => {
            // SAFETY: as above.
            unsafe { *state = key as *mut std::ffi::c_void };
            Status::Ok
        }
        Err(s) => s,
    }
}

/// Generates the `fmi2*` C symbols of a library serving `models` (types implementing
/// [`Model`](crate::fmi2::model::Model)), each picked by its GUID at fmi2Instantiate; invoked
/// once, in the crate root: `export_fmi2!(crate::fmu::TruckFmu, crate::bridge::BridgeFmu);`.
#[macro_export]
macro_rules! export_fmi2 {
    ($($model:ty),+ $(,)?) => {
        /// The fmi2 C symbols (generated by `export_fmi2!`).
        #[doc(hidden)]
        pub mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::not_unsafe_ptr_arg_deref)]
            #![deny(unsafe_op_in_unsafe_fn)]
            use std::panic::{catch_unwind, AssertUnwindSafe};
            use $crate::fmi2::cosim::StatusValue;
            use $crate::fmi2::exports::*;
            use $crate::fmi2::ffi::*;
            use $crate::fmi2::instance::{Call, Instance};
            use $crate::fmi2::logger::Logger;
            use $crate::fmi2::model::Model;
            use $crate::fmi2::{Interface, Status};

            /// The model whose GUID the importer passed; any other GUID is refused with the
            /// known ones listed.
            fn instantiate(name: Option<&str>, interface: Interface, guid: Option<&str>, resources: Option<&str>, logger: Logger, on: bool) -> Option<Box<Inst>> {
                let Some(guid) = guid else {
                    logger.log(Status::Error, "logStatusError", "fmi2Instantiate: fmuGUID is NULL");
                    return None;
                };
                $(
                    if guid == <$model as Model>::info().guid {
                        return Instance::<$model>::instantiate(name, interface, Some(guid), resources, logger, on).map(|x| Box::new(x) as Box<Inst>);
                    }
                )+
                let known: Vec<String> = vec![$( format!("{} {}", <$model as Model>::info().model_identifier, <$model as Model>::info().guid) ),+];
                logger.log(Status::Error, "logStatusError", &format!(
                    "fmi2Instantiate: fmuGUID {guid} is none of this binary's FMUs ({}): the modelDescription.xml does not belong to this binary",
                    known.join(", ")));
                None
            }
            // ----- inquiry ---------------------------------------------------------------------------

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> fmi2String {
                c"default".as_ptr()
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> fmi2String {
                c"2.0".as_ptr()
            }

            // ----- creation and destruction ----------------------------------------------------------

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                instanceName: fmi2String,
                fmuType: fmi2Type,
                fmuGUID: fmi2String,
                fmuResourceLocation: fmi2String,
                functions: *const fmi2CallbackFunctions,
                _visible: fmi2Boolean,
                loggingOn: fmi2Boolean,
            ) -> fmi2Component {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    catch_unwind(AssertUnwindSafe(|| {
                        if functions.is_null() {
                            return std::ptr::null_mut();
                        }
                        let cb = &*functions;
                        let name = text(instanceName);
                        let logger = Logger::new(cb.logger, cb.componentEnvironment, name.unwrap_or("?"));
                        let interface = match fmuType {
                            t if t == fmi2CoSimulation => Interface::CoSimulation,
                            t if t == fmi2ModelExchange => Interface::ModelExchange,
                            t => {
                                logger.log(Status::Error, "logStatusError", &format!("fmi2Instantiate: fmuType = {t} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"));
                                return std::ptr::null_mut();
                            }
                        };
                        match instantiate(name, interface, text(fmuGUID), text(fmuResourceLocation), logger, loggingOn != fmi2False) {
                            Some(inst) => new_component(inst),
                            None => std::ptr::null_mut(),
                        }
                    }))
                    .unwrap_or(std::ptr::null_mut())
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe { free_component(c) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(c: fmi2Component, loggingOn: fmi2Boolean, nCategories: usize, categories: *const fmi2String) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2SetDebugLogging", |inst| {
                        let Some(cats) = slice(categories, nCategories) else { return null_arg(inst, "fmi2SetDebugLogging", "categories") };
                        let names: Vec<Option<&str>> = cats.iter().map(|&p| text(p)).collect();
                        inst.set_debug_logging(loggingOn != fmi2False, &names)
                    })
                }
            }

            // ----- initialization, termination, reset ------------------------------------------------

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                toleranceDefined: fmi2Boolean,
                tolerance: fmi2Real,
                startTime: fmi2Real,
                stopTimeDefined: fmi2Boolean,
                stopTime: fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2SetupExperiment", |inst| {
                        inst.setup_experiment((toleranceDefined != fmi2False).then_some(tolerance), startTime, (stopTimeDefined != fmi2False).then_some(stopTime))
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2EnterInitializationMode", |i| i.enter_initialization_mode())
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2ExitInitializationMode", |i| i.exit_initialization_mode())
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2Terminate", |i| i.terminate())
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2Reset", |i| i.reset())
                }
            }

            // ----- get and set -----------------------------------------------------------------------

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2GetReal", |inst| match (slice(vr, nvr), slice_mut(value, nvr)) {
                        (Some(v), Some(out)) => inst.get_real(v, out),
                        _ => null_arg(inst, "fmi2GetReal", "vr or value"),
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2SetReal", |inst| match (slice(vr, nvr), slice(value, nvr)) {
                        (Some(v), Some(vals)) => inst.set_real(v, vals),
                        _ => null_arg(inst, "fmi2SetReal", "vr or value"),
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2GetInteger", |inst| match (slice(vr, nvr), slice_mut(value, nvr)) {
                        (Some(v), Some(out)) => inst.get_integer(v, out),
                        _ => null_arg(inst, "fmi2GetInteger", "vr or value"),
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2SetInteger", |inst| match (slice(vr, nvr), slice(value, nvr)) {
                        (Some(v), Some(vals)) => inst.set_integer(v, vals),
                        _ => null_arg(inst, "fmi2SetInteger", "vr or value"),
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Boolean) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2GetBoolean", |inst| match (slice(vr, nvr), slice_mut(value, nvr)) {
                        (Some(v), Some(out)) => {
                            let mut b = vec![false; v.len()];
                            let s = inst.get_boolean(v, &mut b);
                            if s == Status::Ok {
                                for (o, x) in out.iter_mut().zip(b) {
                                    *o = if x { fmi2True } else { fmi2False };
                                }
                            }
                            s
                        }
                        _ => null_arg(inst, "fmi2GetBoolean", "vr or value"),
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Boolean) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2SetBoolean", |inst| match (slice(vr, nvr), slice(value, nvr)) {
                        (Some(v), Some(vals)) => {
                            let b: Vec<bool> = vals.iter().map(|&x| x != fmi2False).collect();
                            inst.set_boolean(v, &b)
                        }
                        _ => null_arg(inst, "fmi2SetBoolean", "vr or value"),
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2GetString", |inst| match (slice(vr, nvr), slice_mut(value, nvr)) {
                        (Some(v), Some(out)) => inst.get_string(v, out),
                        _ => null_arg(inst, "fmi2GetString", "vr or value"),
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2SetString", |inst| match (slice(vr, nvr), slice(value, nvr)) {
                        (Some(v), Some(vals)) => {
                            let texts: Vec<Option<&str>> = vals.iter().map(|&p| text(p)).collect();
                            inst.set_string(v, &texts)
                        }
                        _ => null_arg(inst, "fmi2SetString", "vr or value"),
                    })
                }
            }

            // ----- FMU state -------------------------------------------------------------------------

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe { with(c, "fmi2GetFMUstate", |inst| state_get(inst, "fmi2GetFMUstate", state)) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe { with(c, "fmi2SetFMUstate", |inst| state_set(inst, "fmi2SetFMUstate", state)) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe { with(c, "fmi2FreeFMUstate", |inst| state_free(inst, state)) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe { with(c, "fmi2SerializedFMUstateSize", |inst| state_size(inst, "fmi2SerializedFMUstateSize", state, size)) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(c: fmi2Component, state: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe { with(c, "fmi2SerializeFMUstate", |inst| state_serialize(inst, "fmi2SerializeFMUstate", state, bytes as *mut u8, size)) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: fmi2Component, bytes: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe { with(c, "fmi2DeSerializeFMUstate", |inst| state_deserialize(inst, "fmi2DeSerializeFMUstate", bytes as *const u8, size, state)) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                vUnknown: *const fmi2ValueReference,
                nUnknown: usize,
                vKnown: *const fmi2ValueReference,
                nKnown: usize,
                dvKnown: *const fmi2Real,
                dvUnknown: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    const F: &str = "fmi2GetDirectionalDerivative";
                    with(c, F, |inst| match (slice(vUnknown, nUnknown), slice(vKnown, nKnown), slice(dvKnown, nKnown), slice_mut(dvUnknown, nUnknown)) {
                        (Some(u), Some(k), Some(seed), Some(out)) => inst.directional_derivative(u, k, seed, out),
                        _ => null_arg(inst, F, "vUnknown_ref, vKnown_ref, dvKnown or dvUnknown"),
                    })
                }
            }

            // ----- co-simulation ---------------------------------------------------------------------

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                order: *const fmi2Integer,
                value: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2SetRealInputDerivatives", |inst| match (slice(vr, nvr), slice(order, nvr), slice(value, nvr)) {
                        (Some(v), Some(o), Some(x)) => inst.set_real_input_derivatives(v, o, x),
                        _ => null_arg(inst, "fmi2SetRealInputDerivatives", "vr, order or value"),
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                nvr: usize,
                order: *const fmi2Integer,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2GetRealOutputDerivatives", |inst| match (slice(vr, nvr), slice(order, nvr), slice_mut(value, nvr)) {
                        (Some(v), Some(o), Some(x)) => inst.get_real_output_derivatives(v, o, x),
                        _ => null_arg(inst, "fmi2GetRealOutputDerivatives", "vr, order or value"),
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(c: fmi2Component, currentCommunicationPoint: fmi2Real, communicationStepSize: fmi2Real, _noSetFMUStatePriorToCurrentPoint: fmi2Boolean) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2DoStep", |inst| inst.do_step(currentCommunicationPoint, communicationStepSize))
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2CancelStep", |inst| inst.cancel_step())
                }
            }

            /// # Safety
            /// As for `with`; `value` is NULL or points to a writable `T`.
            unsafe fn status_query<T>(c: fmi2Component, call: Call, kind: fmi2StatusKind, value: *mut T, store: impl FnOnce(StatusValue, &mut T) -> bool) -> fmi2Status {
                let func = call.name();
                // SAFETY: the caller's contract; `value` is checked for NULL first.
                unsafe { with(c, func, |inst| {
                    if value.is_null() {
                        return null_arg(inst, func, "value");
                    }
                    match inst.get_status(call, kind) {
                        (Status::Ok, Some(v)) => {
                            if store(v, &mut *value) {
                                Status::Ok
                            } else {
                                inst.fail_text(func, "internal status type mismatch")
                            }
                        }
                        (s, _) => s,
                    }
                }) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    status_query(c, Call::GetStatus, s, value, |_, _| false)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    status_query(c, Call::GetRealStatus, s, value, |v, out| match v {
                        StatusValue::Real(r) => {
                            *out = r;
                            true
                        }
                        _ => false,
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    status_query(c, Call::GetIntegerStatus, s, value, |_, _| false)
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    status_query(c, Call::GetBooleanStatus, s, value, |v, out| match v {
                        StatusValue::Boolean(b) => {
                            *out = b as fmi2Boolean;
                            true
                        }
                        _ => false,
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    status_query(c, Call::GetStringStatus, s, value, |_, _| false)
                }
            }

            // ----- model exchange ----------------------------------------------------------------------

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2EnterEventMode", |i| i.enter_event_mode())
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, info: *mut fmi2EventInfo) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    const F: &str = "fmi2NewDiscreteStates";
                    with(c, F, |inst| {
                        if info.is_null() {
                            return null_arg(inst, F, "fmi2EventInfo");
                        }
                        match inst.new_discrete_states() {
                            Ok(e) => {
                                let b = |v: bool| if v { fmi2True } else { fmi2False };
                                *info = fmi2EventInfo {
                                    newDiscreteStatesNeeded: b(e.new_discrete_states_needed),
                                    terminateSimulation: b(e.terminate_simulation),
                                    nominalsOfContinuousStatesChanged: b(e.nominals_changed),
                                    valuesOfContinuousStatesChanged: b(e.values_changed),
                                    nextEventTimeDefined: b(e.next_event_time.is_some()),
                                    nextEventTime: e.next_event_time.unwrap_or(0.0),
                                };
                                Status::Ok
                            }
                            Err(s) => s,
                        }
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2EnterContinuousTimeMode", |i| i.enter_continuous_time_mode())
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
                enterEventMode: *mut fmi2Boolean,
                terminateSimulation: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    const F: &str = "fmi2CompletedIntegratorStep";
                    with(c, F, |inst| {
                        if enterEventMode.is_null() || terminateSimulation.is_null() {
                            return null_arg(inst, F, "enterEventMode or terminateSimulation");
                        }
                        match inst.completed_integrator_step() {
                            Ok((event, terminate)) => {
                                *enterEventMode = event as fmi2Boolean;
                                *terminateSimulation = terminate as fmi2Boolean;
                                Status::Ok
                            }
                            Err(s) => s,
                        }
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    with(c, "fmi2SetTime", |inst| inst.set_time(time))
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    const F: &str = "fmi2SetContinuousStates";
                    with(c, F, |inst| match slice(x, nx) {
                        Some(x) => inst.set_continuous_states(x),
                        None => null_arg(inst, F, "x"),
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    const F: &str = "fmi2GetDerivatives";
                    with(c, F, |inst| match slice_mut(derivatives, nx) {
                        Some(out) => inst.get_derivatives(out),
                        None => null_arg(inst, F, "derivatives"),
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: usize) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    const F: &str = "fmi2GetEventIndicators";
                    with(c, F, |inst| match slice_mut(eventIndicators, ni) {
                        Some(out) => inst.get_event_indicators(out),
                        None => null_arg(inst, F, "eventIndicators"),
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    const F: &str = "fmi2GetContinuousStates";
                    with(c, F, |inst| match slice_mut(x, nx) {
                        Some(out) => inst.get_continuous_states(out),
                        None => null_arg(inst, F, "x"),
                    })
                }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, x_nominal: *mut fmi2Real, nx: usize) -> fmi2Status {
                // SAFETY: the importer's pointers, as the FMI 2.0 contract has them (see `with`, `slice`,
                // `text`); each is checked for NULL before use.
                unsafe {
                    const F: &str = "fmi2GetNominalsOfContinuousStates";
                    with(c, F, |inst| match slice_mut(x_nominal, nx) {
                        Some(out) => inst.get_nominals(out),
                        None => null_arg(inst, F, "x_nominal"),
                    })
                }
            }
        }
    };
}
