//! The C boundary that FMI 2.0 and FMI 3.0 share: what their symbols do before and after the
//! safe [`Instance`] call. Instance pointers are checked by a magic word, arrays and strings
//! become slices and `&str` (NULL refused with a message), panics are caught, FMU state
//! pointers are keys, and the model is picked by the GUID (instantiation token) at
//! instantiation. With the logger callback in `logger.rs`, this file and the two standards'
//! `exports.rs` hold all `unsafe` code of the crate.
//!
//! [`calls!`](crate::calls) stamps a C symbol from one row: the row names the function once
//! (the symbol and the name in messages), its arguments after the instance, and its body; the
//! pointer checks, the panic guard and the safety contract are written here, once.
#![allow(clippy::missing_safety_doc, clippy::not_unsafe_ptr_arg_deref)]
#![deny(unsafe_op_in_unsafe_fn)]

use std::ffi::{c_char, c_int, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::api::Api;
use super::instance::{Instance, Instantiation};
use super::model::{Model, ModelInfo};
use super::Status;

pub type Inst = dyn Api;

/// What Handle points to. The magic word lets us refuse a pointer that is not (or no
/// longer) one of our instances instead of corrupting memory.
pub struct Component {
    magic: u64,
    inst: Box<Inst>,
}

const MAGIC: u64 = 0x5454_5255_434b_2d32; // "TTRUCK-2" (both standards' instances)
const FREED: u64 = 0xdead_dead_dead_dead;

pub const ERROR: c_int = Status::Error as c_int;

/// An instance as the importer holds it: fmi2Component, fmi3Instance.
pub type Handle = *mut c_void;

/// The instance behind `c`, or None for NULL, a misaligned pointer or one that is not (or no
/// longer) one of ours.
///
/// # Safety
/// `c` is NULL or points to readable memory of at least a `Component`'s size: what an
/// instantiate call returned (the FMI contract). The magic check catches freed or foreign
/// pointers in practice; it cannot make a dangling pointer safe, which no C API can.
pub unsafe fn component<'a>(c: Handle) -> Option<&'a mut Component> {
    if c.is_null() || (c as usize) % std::mem::align_of::<Component>() != 0 {
        return None;
    }
    // SAFETY: non-null and aligned, and readable by the caller's contract.
    let comp = unsafe { &mut *(c as *mut Component) };
    (comp.magic == MAGIC).then_some(comp)
}

/// Boxes a new instance as the handle given to the importer.
pub fn new_component(inst: Box<Inst>) -> Handle {
    Box::into_raw(Box::new(Component { magic: MAGIC, inst })) as Handle
}

/// fmi2FreeInstance, fmi3FreeInstance: frees the component, marking its memory first so that a second free or a
/// later call is refused by [`component`].
///
/// # Safety
/// As for [`component`].
pub unsafe fn free_component(c: Handle) {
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
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic".into())
}

/// Runs `f` on the instance behind `c`, never letting a panic cross the C boundary.
///
/// # Safety
/// As for [`component`].
#[inline]
pub unsafe fn with(c: Handle, func: &str, f: impl FnOnce(&mut Inst) -> Status) -> c_int {
    // SAFETY: the caller's contract.
    let Some(comp) = (unsafe { component(c) }) else {
        return ERROR;
    };
    match catch_unwind(AssertUnwindSafe(|| f(&mut *comp.inst))) {
        Ok(s) => s as c_int,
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
/// call): both standards' contract for every array argument, whose length the importer passes.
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
pub unsafe fn text<'a>(p: *const c_char) -> Option<&'a str> {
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

// ----- FMU states ------------------------------------------------------------------------------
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
pub unsafe fn state_size(
    inst: &mut Inst,
    func: &str,
    state: *mut std::ffi::c_void,
    size: *mut usize,
) -> Status {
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
pub unsafe fn state_serialize(
    inst: &mut Inst,
    func: &str,
    state: *mut std::ffi::c_void,
    bytes: *mut u8,
    size: usize,
) -> Status {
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
pub unsafe fn state_deserialize(
    inst: &mut Inst,
    func: &str,
    bytes: *const u8,
    size: usize,
    state: *mut *mut std::ffi::c_void,
) -> Status {
    if state.is_null() {
        return null_arg(inst, func, "FMU state");
    }
    // SAFETY: the caller's contract.
    let Some(b) = (unsafe { slice(bytes, size) }) else {
        return null_arg(inst, func, "serializedState");
    };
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

// ----- get and set -----------------------------------------------------------------------------

/// A get of `n` values: the importer's `vr` (nvr of them) and `values` (n), scalars only, NULL
/// refused with `what` named; `f` fills the values.
///
/// # Safety
/// As for [`slice()`] and [`slice_mut`].
pub unsafe fn get<T>(
    inst: &mut Inst,
    func: &str,
    what: &str,
    (vr, nvr): (*const u32, usize),
    (values, n): (*mut T, usize),
    f: impl FnOnce(&mut Inst, &[u32], &mut [T]) -> Status,
) -> Status {
    if let Err(s) = scalars(inst, func, nvr, n) {
        return s;
    }
    // SAFETY: the caller's contract.
    match unsafe { (slice(vr, nvr), slice_mut(values, n)) } {
        (Some(v), Some(out)) => f(inst, v, out),
        _ => null_arg(inst, func, what),
    }
}

/// A set of `n` values, as [`get`].
///
/// # Safety
/// As for [`slice()`].
pub unsafe fn set<T>(
    inst: &mut Inst,
    func: &str,
    what: &str,
    (vr, nvr): (*const u32, usize),
    (values, n): (*const T, usize),
    f: impl FnOnce(&mut Inst, &[u32], &[T]) -> Status,
) -> Status {
    if let Err(s) = scalars(inst, func, nvr, n) {
        return s;
    }
    // SAFETY: the caller's contract.
    match unsafe { (slice(vr, nvr), slice(values, n)) } {
        (Some(v), Some(x)) => f(inst, v, x),
        _ => null_arg(inst, func, what),
    }
}

/// An input array of the importer's length, NULL refused with `what` named.
///
/// # Safety
/// As for [`slice()`].
pub unsafe fn array_in<T>(
    inst: &mut Inst,
    func: &str,
    what: &str,
    (p, n): (*const T, usize),
    f: impl FnOnce(&mut Inst, &[T]) -> Status,
) -> Status {
    // SAFETY: the caller's contract.
    match unsafe { slice(p, n) } {
        Some(x) => f(inst, x),
        None => null_arg(inst, func, what),
    }
}

/// An output array of the importer's length, NULL refused with `what` named.
///
/// # Safety
/// As for [`slice_mut`].
pub unsafe fn array_out<T>(
    inst: &mut Inst,
    func: &str,
    what: &str,
    (p, n): (*mut T, usize),
    f: impl FnOnce(&mut Inst, &mut [T]) -> Status,
) -> Status {
    // SAFETY: the caller's contract.
    match unsafe { slice_mut(p, n) } {
        Some(out) => f(inst, out),
        None => null_arg(inst, func, what),
    }
}

/// Every variable is a scalar: FMI 3.0's nValues must equal nValueReferences (FMI 2.0 passes
/// one length for both).
fn scalars(inst: &Inst, func: &str, nvr: usize, n_values: usize) -> Result<(), Status> {
    if nvr == n_values {
        Ok(())
    } else {
        Err(inst.fail_text(func, &format!("nValues = {n_values} for {nvr} value references: every variable of this FMU is a scalar")))
    }
}

/// Booleans read into the importer's type (fmi2Boolean is an int, FMI 3.0's a C99 bool taken
/// as a byte), written only when the read succeeded.
pub fn get_bools<T: From<bool>>(inst: &mut Inst, vr: &[u32], out: &mut [T]) -> Status {
    let mut b = vec![false; vr.len()];
    let s = inst.get_boolean(vr, &mut b);
    if s < Status::Error {
        for (o, x) in out.iter_mut().zip(b) {
            *o = T::from(x);
        }
    }
    s
}

/// Booleans from the importer's type: anything but zero is true (a C caller may pass any int
/// or byte; a Rust `bool` holding anything but 0 or 1 would be undefined behaviour).
pub fn set_bools<T: Copy + Default + PartialEq>(
    inst: &mut Inst,
    vr: &[u32],
    values: &[T],
) -> Status {
    let b: Vec<bool> = values.iter().map(|&x| x != T::default()).collect();
    inst.set_boolean(vr, &b)
}

/// Strings from the importer (each NULL or NUL-terminated).
///
/// # Safety
/// As for [`text`], for each pointer.
pub unsafe fn set_texts(inst: &mut Inst, vr: &[u32], values: &[*const c_char]) -> Status {
    // SAFETY: the caller's contract.
    let texts: Vec<Option<&str>> = values.iter().map(|&p| unsafe { text(p) }).collect();
    inst.set_string(vr, &texts)
}

/// Writes `v` through an output pointer of the importer, NULL refused with `what` named.
///
/// # Safety
/// `p` is NULL or writable.
pub unsafe fn put<T>(inst: &Inst, func: &str, what: &str, p: *mut T, v: T) -> Status {
    if p.is_null() {
        return null_arg(inst, func, what);
    }
    // SAFETY: non-null, writable by the caller's contract.
    unsafe { *p = v };
    Status::Ok
}

/// fmi2CompletedIntegratorStep / fmi3CompletedIntegratorStep: enterEventMode and
/// terminateSimulation written in the standard's Boolean type.
///
/// # Safety
/// Both pointers are NULL or writable.
pub unsafe fn completed_integrator_step<T: From<bool>>(
    inst: &mut Inst,
    func: &str,
    enter_event_mode: *mut T,
    terminate: *mut T,
) -> Status {
    if enter_event_mode.is_null() || terminate.is_null() {
        return null_arg(inst, func, "enterEventMode or terminateSimulation");
    }
    match inst.completed_integrator_step() {
        // SAFETY: both checked for NULL above, writable by the caller's contract.
        Ok((event, stop)) => unsafe {
            *enter_event_mode = T::from(event);
            *terminate = T::from(stop);
            Status::Ok
        },
        Err(s) => s,
    }
}

// ----- instantiation ---------------------------------------------------------------------------

/// A model this library serves: its description, and how to make its instance.
pub struct Served {
    pub info: fn() -> &'static ModelInfo,
    pub make: fn(Instantiation) -> Option<Box<Inst>>,
}

fn make<M: Model + 'static>(a: Instantiation) -> Option<Box<Inst>> {
    Instance::<M>::instantiate(a).map(|x| Box::new(x) as Box<Inst>)
}

impl Served {
    pub const fn model<M: Model + 'static>() -> Served {
        Served {
            info: M::info,
            make: make::<M>,
        }
    }
}

/// An instantiate call of either standard: the model whose GUID (instantiation token) the
/// importer passed, or NULL with the known ones listed.
pub fn instantiate(models: &[Served], a: Instantiation) -> Handle {
    let what = a.standard.token_name;
    let Some(token) = a.token else {
        a.refuse(format_args!("{what} is NULL"));
        return std::ptr::null_mut();
    };
    match models.iter().find(|m| (m.info)().guid == token) {
        Some(m) => (m.make)(a)
            .map(new_component)
            .unwrap_or(std::ptr::null_mut()),
        None => {
            let known: Vec<String> = models
                .iter()
                .map(|m| format!("{} {}", (m.info)().model_identifier, (m.info)().guid))
                .collect();
            a.refuse(format_args!(
                "{what} {token} is none of this binary's FMUs ({}): the modelDescription.xml does not belong to this binary",
                known.join(", ")
            ));
            std::ptr::null_mut()
        }
    }
}

/// Runs an instantiate call, never letting a panic cross the C boundary (NULL then).
pub fn guarded(f: impl FnOnce() -> Handle) -> Handle {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(std::ptr::null_mut())
}

/// Stamps the C symbols of instance functions, one row each:
///
/// ```text
/// calls! { fmi2Component => fmi2Status;
///     fn fmi2Terminate() |i| i.terminate();
///     fn fmi2GetReal(vr: *const u32, nvr: usize, value: *mut f64) |i, F| get(i, F, "vr or value", (vr, nvr), (value, nvr), |i, v, o| i.get_real(v, o));
/// }
/// ```
///
/// A row's name is the symbol and, bound to `F` where the row asks for it, the function's name
/// in messages; `i` is the instance (a NULL, freed or foreign instance pointer is refused
/// before the body runs, and a panic in the body is caught, logged under the name and turned
/// into the Error state and status).
#[macro_export]
#[doc(hidden)]
macro_rules! calls {
    ($instance:ty => $status:ty; $( fn $name:ident($($arg:ident: $ty:ty),* $(,)?) |$inst:ident $(, $f:ident)?| $body:expr; )*) => { $(
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: $instance, $($arg: $ty),*) -> $status {
            $( const $f: &str = stringify!($name); )?
            // SAFETY, for every row: `instance` is what this library's instantiate call returned
            // (or NULL, or a freed or foreign pointer, which `with` refuses by the magic word);
            // every other pointer is the importer's, valid for the call with the length it
            // passes (both standards' contract), and the body reads or writes it only through
            // the checks of `boundary` (`slice`, `slice_mut`, `text`, `put`, `get`, `set`, the
            // state functions), which refuse NULL.
            unsafe { $crate::fmi::boundary::with(instance, stringify!($name), |$inst| $body) }
        }
    )* };
}
