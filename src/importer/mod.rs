//! A minimal FMI 2.0 importer over the raw C ABI (Co-Simulation, and the Model Exchange calls
//! the bench times), for the native coupling master, the study and the bench: any FMU with a linux64 (or win64 on Windows) binary, ours or someone
//! else's. The archive is extracted once; variables are looked up by name in its
//! modelDescription.xml.
//!
//! Soundness: this is the one module of the master with `unsafe` code. Every call into the
//! FMU passes arrays whose lengths were checked against each other here, an [`Instance`]
//! borrows its [`Fmu`] (the library outlives its instances), and a [`State`] borrows its
//! [`Instance`] (a state is freed by, and can only be restored into, the instance that saved
//! it). The logger is C (`logger.c`): the standard's callback is variadic.

use std::cell::Cell;
use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CString};
use std::fs;
use std::path::{Path, PathBuf};

use libloading::Library;
use quick_xml::events::Event;
use quick_xml::Reader;

use crate::fmi::fmi2::ffi::{
    fmi2CallbackFunctions, fmi2CoSimulation, fmi2ComponentEnvironment, fmi2EventInfo,
    fmi2ModelExchange, fmi2Status, fmi2String, fmi2Type,
};

/// What failed in the importer, by kind; its text names the file, the model, the call or the
/// variable.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// The archive: it cannot be opened, extracted or read (the text says which and why).
    Archive(String),
    /// Its modelDescription.xml: unreadable, or without what a Co-Simulation import needs.
    Description(String),
    /// Its binary: it cannot be loaded, or a function is missing.
    Binary(String),
    /// A call that returned a status other than fmi2OK.
    Status {
        model: String,
        call: String,
        status: i32,
    },
    /// fmi2Instantiate returned NULL (the FMU's log says why).
    Instantiate { model: String },
    /// A variable the FMU does not have.
    NoVariable { model: String, name: String },
    /// An argument refused before any call: lengths, values, NUL bytes, a state of another
    /// instance, a folder that cannot be made.
    Argument(String),
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Archive(s) | Error::Description(s) | Error::Binary(s) | Error::Argument(s) => {
                f.write_str(s)
            }
            Error::Status {
                model,
                call,
                status,
            } => write!(f, "{model}: {call} returned status {status}"),
            Error::Instantiate { model } => write!(
                f,
                "{model}: fmi2Instantiate failed (the log above says why)"
            ),
            Error::NoVariable { model, name } => write!(f, "{model} has no variable {name}"),
        }
    }
}

impl std::error::Error for Error {}

/// The master and the studies report errors as text.
impl From<Error> for String {
    fn from(e: Error) -> String {
        e.to_string()
    }
}

/// What the importer's calls return.
pub type Result<T = (), E = Error> = std::result::Result<T, E>;

extern "C" {
    /// `logger.c`: formats the message with its arguments and writes it to stderr.
    fn timbertruck_sim_logger(
        env: fmi2ComponentEnvironment,
        instance: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    );
}

/// The callbacks every instance gets: the C logger, the FMU's own memory functions.
struct Callbacks(fmi2CallbackFunctions);
// SAFETY: never written; the one pointer in it, the environment, is null and never read.
unsafe impl Sync for Callbacks {}
static CALLBACKS: Callbacks = Callbacks(fmi2CallbackFunctions {
    logger: Some(timbertruck_sim_logger),
    allocateMemory: None,
    freeMemory: None,
    stepFinished: None,
    componentEnvironment: std::ptr::null_mut(),
});

type C = *mut c_void;
type Instantiate = unsafe extern "C" fn(
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const fmi2CallbackFunctions,
    c_int,
    c_int,
) -> C;
type Setup = unsafe extern "C" fn(C, c_int, f64, f64, c_int, f64) -> c_int;
type Simple = unsafe extern "C" fn(C) -> c_int;
type Free = unsafe extern "C" fn(C);
type GetReal = unsafe extern "C" fn(C, *const u32, usize, *mut f64) -> c_int;
type SetReal = unsafe extern "C" fn(C, *const u32, usize, *const f64) -> c_int;
type GetInt = unsafe extern "C" fn(C, *const u32, usize, *mut c_int) -> c_int;
type SetInt = unsafe extern "C" fn(C, *const u32, usize, *const c_int) -> c_int;
type SetString = unsafe extern "C" fn(C, *const u32, usize, *const *const c_char) -> c_int;
type DoStep = unsafe extern "C" fn(C, f64, f64, c_int) -> c_int;
type GetState = unsafe extern "C" fn(C, *mut *mut c_void) -> c_int;
type SetState = unsafe extern "C" fn(C, *mut c_void) -> c_int;
type FreeState = unsafe extern "C" fn(C, *mut *mut c_void) -> c_int;
type InputDer = unsafe extern "C" fn(C, *const u32, usize, *const c_int, *const f64) -> c_int;
type SetTime = unsafe extern "C" fn(C, f64) -> c_int;
type States = unsafe extern "C" fn(C, *mut f64, usize) -> c_int;
type SetStates = unsafe extern "C" fn(C, *const f64, usize) -> c_int;
type NewDiscreteStates = unsafe extern "C" fn(C, *mut fmi2EventInfo) -> c_int;

/// The Model Exchange functions, where the binary has them (a Co-Simulation-only FMU has not).
struct MeFns {
    enter_continuous_time_mode: Simple,
    new_discrete_states: NewDiscreteStates,
    set_time: SetTime,
    set_continuous_states: SetStates,
    get_derivatives: States,
}

struct Fns {
    instantiate: Instantiate,
    setup: Setup,
    enter: Simple,
    exit: Simple,
    terminate: Simple,
    free: Free,
    get_real: GetReal,
    set_real: SetReal,
    get_integer: GetInt,
    get_boolean: GetInt,
    set_integer: SetInt,
    set_boolean: SetInt,
    set_string: SetString,
    do_step: DoStep,
    get_state: GetState,
    set_state: SetState,
    free_state: FreeState,
    input_derivatives: InputDer,
    me: Option<MeFns>,
}

/// The type of a variable, from its modelDescription.xml element.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

/// A loaded FMU: its binary and its variables.
pub struct Fmu {
    _lib: Library,
    fns: Fns,
    pub guid: String,
    pub model_identifier: String,
    resources: CString,
    /// name → (value reference, type).
    pub variables: HashMap<String, (u32, Type)>,
}

fn attr(e: &quick_xml::events::BytesStart, name: &str) -> Option<String> {
    e.attributes()
        .flatten()
        .find(|a| a.key.as_ref() == name)
        .map(|a| a.value.to_string())
}

/// Fails unless two arrays passed together to the FMU have the same length.
fn same_len(what: &str, vrs: usize, values: usize) -> Result {
    if vrs == values {
        Ok(())
    } else {
        Err(Error::Argument(format!(
            "{what}: {vrs} value references but {values} values"
        )))
    }
}

impl Fmu {
    /// Extracts `path` into `dir` and loads its Co-Simulation binary.
    pub fn load(path: &Path, dir: &Path) -> Result<Fmu> {
        let file = fs::File::open(path)
            .map_err(|e| Error::Archive(format!("cannot open {}: {e}", path.display())))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| {
            Error::Archive(format!("{} is not an FMU archive: {e}", path.display()))
        })?;
        zip.extract(dir)
            .map_err(|e| Error::Archive(format!("cannot extract {}: {e}", path.display())))?;
        Fmu::open(path, dir, None)
    }

    /// Opens an FMU extracted into `dir` (`path`: the archive, for messages); `binary`: another
    /// build of its library instead of the one in `binaries/` (the bench's profiling build).
    pub fn open(path: &Path, dir: &Path, binary: Option<&Path>) -> Result<Fmu> {
        let xml = fs::read_to_string(dir.join("modelDescription.xml")).map_err(|e| {
            Error::Description(format!("{}: no modelDescription.xml: {e}", path.display()))
        })?;
        let (mut guid, mut id, mut variables) = (String::new(), String::new(), HashMap::new());
        let mut reader = Reader::from_str(&xml);
        let mut current: Option<(String, u32)> = None;
        loop {
            match reader.read_event().map_err(|e| {
                Error::Description(format!("{}: modelDescription.xml: {e}", path.display()))
            })? {
                Event::Eof => break,
                Event::Start(e) | Event::Empty(e) => match e.name().as_ref() {
                    "fmiModelDescription" => guid = attr(&e, "guid").unwrap_or_default(),
                    "CoSimulation" => id = attr(&e, "modelIdentifier").unwrap_or_default(),
                    "ScalarVariable" => {
                        let name = attr(&e, "name").unwrap_or_default();
                        let vr = attr(&e, "valueReference")
                            .and_then(|v| v.parse().ok())
                            .ok_or_else(|| {
                                Error::Description(format!("{name}: no valueReference"))
                            })?;
                        current = Some((name, vr));
                    }
                    t @ ("Real" | "Integer" | "Boolean" | "String" | "Enumeration") => {
                        let ty = match t {
                            "Real" => Type::Real,
                            "Integer" => Type::Integer,
                            "Boolean" => Type::Boolean,
                            "String" => Type::String,
                            _ => Type::Enumeration,
                        };
                        if let Some((name, vr)) = current.take() {
                            variables.insert(name, (vr, ty));
                        }
                    }
                    _ => {}
                },
                _ => {}
            }
        }
        if id.is_empty() {
            return Err(Error::Description(format!(
                "{}: the FMU has no Co-Simulation interface",
                path.display()
            )));
        }
        let (platform, ext) = if cfg!(windows) {
            ("win64", "dll")
        } else if cfg!(target_os = "macos") {
            ("darwin64", "dylib")
        } else {
            ("linux64", "so")
        };
        let bin = binary.map(Path::to_path_buf).unwrap_or_else(|| {
            dir.join("binaries")
                .join(platform)
                .join(format!("{id}.{ext}"))
        });
        // SAFETY: loading an FMU's binary runs its initialisers, as every importer does.
        let lib = unsafe { Library::new(&bin) }
            .map_err(|e| Error::Binary(format!("cannot load {}: {e}", bin.display())))?;
        // SAFETY: the symbols are the fmi2 functions, typed with the standard's signatures
        // (fmi2FunctionTypes.h); the pointers are used only while `lib` is loaded (Fmu owns both).
        let fns = unsafe {
            macro_rules! f {
                ($n:literal) => {
                    *lib.get($n).map_err(|e| {
                        Error::Binary(format!("{}: {e}", String::from_utf8_lossy($n)))
                    })?
                };
            }
            Fns {
                instantiate: f!(b"fmi2Instantiate"),
                setup: f!(b"fmi2SetupExperiment"),
                enter: f!(b"fmi2EnterInitializationMode"),
                exit: f!(b"fmi2ExitInitializationMode"),
                terminate: f!(b"fmi2Terminate"),
                free: f!(b"fmi2FreeInstance"),
                get_real: f!(b"fmi2GetReal"),
                set_real: f!(b"fmi2SetReal"),
                get_integer: f!(b"fmi2GetInteger"),
                get_boolean: f!(b"fmi2GetBoolean"),
                set_integer: f!(b"fmi2SetInteger"),
                set_boolean: f!(b"fmi2SetBoolean"),
                set_string: f!(b"fmi2SetString"),
                do_step: f!(b"fmi2DoStep"),
                get_state: f!(b"fmi2GetFMUstate"),
                set_state: f!(b"fmi2SetFMUstate"),
                free_state: f!(b"fmi2FreeFMUstate"),
                input_derivatives: f!(b"fmi2SetRealInputDerivatives"),
                me: (|| {
                    Some(MeFns {
                        enter_continuous_time_mode: *lib
                            .get(b"fmi2EnterContinuousTimeMode")
                            .ok()?,
                        new_discrete_states: *lib.get(b"fmi2NewDiscreteStates").ok()?,
                        set_time: *lib.get(b"fmi2SetTime").ok()?,
                        set_continuous_states: *lib.get(b"fmi2SetContinuousStates").ok()?,
                        get_derivatives: *lib.get(b"fmi2GetDerivatives").ok()?,
                    })
                })(),
            }
        };
        let res = fs::canonicalize(dir.join("resources")).unwrap_or_else(|_| dir.join("resources"));
        let resources = CString::new(format!(
            "file://{}",
            res.display().to_string().replace(' ', "%20")
        ))
        .map_err(|e| Error::Archive(e.to_string()))?;
        Ok(Fmu {
            _lib: lib,
            fns,
            guid,
            model_identifier: id,
            resources,
            variables,
        })
    }

    /// The folder of the FMU's resources (extracted).
    pub fn resource_dir(&self) -> PathBuf {
        let s = self.resources.to_string_lossy();
        PathBuf::from(s.trim_start_matches("file://").replace("%20", " "))
    }

    pub fn vr(&self, name: &str) -> Result<u32> {
        self.variables
            .get(name)
            .map(|v| v.0)
            .ok_or_else(|| Error::NoVariable {
                model: self.model_identifier.clone(),
                name: name.to_string(),
            })
    }

    pub fn vrs<S: AsRef<str>>(&self, names: &[S]) -> Result<Vec<u32>> {
        names.iter().map(|n| self.vr(n.as_ref())).collect()
    }

    /// The value references of `names`, as an array.
    pub fn vr_array<const N: usize>(&self, names: [&str; N]) -> Result<[u32; N]> {
        let mut out = [0; N];
        for (o, n) in out.iter_mut().zip(names) {
            *o = self.vr(n)?;
        }
        Ok(out)
    }

    /// A Co-Simulation instance.
    pub fn instantiate(&self, name: &str) -> Result<Instance<'_>> {
        self.instantiate_as(name, fmi2CoSimulation)
    }

    /// A Model Exchange instance of the same binary (for an FMU whose binary serves both
    /// interface types under one model identifier, as ours does).
    pub fn instantiate_model_exchange(&self, name: &str) -> Result<Instance<'_>> {
        if self.fns.me.is_none() {
            return Err(Error::Binary(format!(
                "{}: the binary has no Model Exchange functions",
                self.model_identifier
            )));
        }
        self.instantiate_as(name, fmi2ModelExchange)
    }

    fn instantiate_as(&self, name: &str, kind: fmi2Type) -> Result<Instance<'_>> {
        let n = CString::new(name).map_err(|e| Error::Argument(e.to_string()))?;
        let g = CString::new(self.guid.as_str()).map_err(|e| Error::Description(e.to_string()))?;
        // SAFETY: arguments as the standard requires; the strings live until the call returns
        // (an FMU copies what it keeps); the callbacks are a static, as FMI 2.0 lets an FMU
        // keep their address.
        let c = unsafe {
            (self.fns.instantiate)(
                n.as_ptr(),
                kind,
                g.as_ptr(),
                self.resources.as_ptr(),
                &CALLBACKS.0,
                0,
                0,
            )
        };
        if c.is_null() {
            return Err(Error::Instantiate {
                model: self.model_identifier.clone(),
            });
        }
        Ok(Instance {
            fmu: self,
            c,
            terminated: Cell::new(false),
        })
    }
}

/// One instance; terminated and freed when dropped.
pub struct Instance<'a> {
    fmu: &'a Fmu,
    c: C,
    terminated: Cell<bool>,
}

/// An FMU state saved by fmi2GetFMUstate: restored into, and freed by, the instance that
/// saved it (when dropped).
pub struct State<'i> {
    ptr: *mut c_void,
    owner: &'i Instance<'i>,
}

impl Drop for State<'_> {
    fn drop(&mut self) {
        // SAFETY: the state was made by `owner`, which is live (borrowed), and is freed once.
        unsafe {
            (self.owner.fmu.fns.free_state)(self.owner.c, &mut self.ptr);
        }
    }
}

impl<'a> Instance<'a> {
    fn ok(&self, what: &str, status: c_int) -> Result {
        if status == 0 {
            Ok(())
        } else {
            Err(Error::Status {
                model: self.fmu.model_identifier.clone(),
                call: what.to_string(),
                status,
            })
        }
    }

    fn ty(&self, name: &str) -> Result<(u32, Type)> {
        self.fmu
            .variables
            .get(name)
            .copied()
            .ok_or_else(|| Error::NoVariable {
                model: self.fmu.model_identifier.clone(),
                name: name.to_string(),
            })
    }

    /// fmi2SetupExperiment from t = 0 (to `stop` if given: an FMU may size what it builds,
    /// e.g. a random road, by it).
    pub fn setup(&self, stop: Option<f64>) -> Result {
        // SAFETY (this and every call below): a live instance; arrays of the lengths passed,
        // checked by `same_len` where two arrays go together.
        self.ok("fmi2SetupExperiment", unsafe {
            (self.fmu.fns.setup)(
                self.c,
                0,
                0.0,
                0.0,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        })
    }

    /// Sets named values: Real as they are, Integer rounded, Boolean as ≠ 0.
    pub fn set_values(&self, values: &[(String, f64)]) -> Result {
        for (name, v) in values {
            let (vr, ty) = self.ty(name)?;
            let s = match ty {
                Type::Real => unsafe { (self.fmu.fns.set_real)(self.c, &vr, 1, v) },
                Type::Integer | Type::Enumeration => {
                    if v.fract() != 0.0 || !(i32::MIN as f64..=i32::MAX as f64).contains(v) {
                        return Err(Error::Argument(format!(
                            "{name} = {v}: an Integer variable takes a whole number"
                        )));
                    }
                    unsafe { (self.fmu.fns.set_integer)(self.c, &vr, 1, &(*v as c_int)) }
                }
                Type::Boolean => unsafe {
                    (self.fmu.fns.set_boolean)(self.c, &vr, 1, &((*v != 0.0) as c_int))
                },
                Type::String => {
                    return Err(Error::Argument(format!(
                        "{name}: a String variable is set with set_string"
                    )))
                }
            };
            self.ok(&format!("setting {name} = {v}"), s)?;
        }
        Ok(())
    }

    pub fn set_string(&self, name: &str, value: &str) -> Result {
        let (vr, _) = self.ty(name)?;
        let v = CString::new(value)
            .map_err(|_| Error::Argument(format!("{name}: the value contains a NUL byte")))?;
        let p = v.as_ptr();
        self.ok(&format!("setting {name} = {value:?}"), unsafe {
            (self.fmu.fns.set_string)(self.c, &vr, 1, &p)
        })
    }

    pub fn enter_initialization(&self) -> Result {
        self.ok("fmi2EnterInitializationMode", unsafe {
            (self.fmu.fns.enter)(self.c)
        })
    }

    pub fn exit_initialization(&self) -> Result {
        self.ok("fmi2ExitInitializationMode", unsafe {
            (self.fmu.fns.exit)(self.c)
        })
    }

    /// Sets up the experiment, sets `values` and initializes.
    pub fn initialize(&self, values: &[(String, f64)], stop: Option<f64>) -> Result {
        self.setup(stop)?;
        self.set_values(values)?;
        self.enter_initialization()?;
        self.exit_initialization()
    }

    #[inline]
    pub fn get(&self, vrs: &[u32], out: &mut [f64]) -> Result {
        same_len("fmi2GetReal", vrs.len(), out.len())?;
        self.ok("fmi2GetReal", unsafe {
            (self.fmu.fns.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        })
    }

    #[inline]
    pub fn set(&self, vrs: &[u32], values: &[f64]) -> Result {
        same_len("fmi2SetReal", vrs.len(), values.len())?;
        self.ok("fmi2SetReal", unsafe {
            (self.fmu.fns.set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    pub fn get_int(&self, vrs: &[u32], out: &mut [c_int]) -> Result {
        same_len("fmi2GetInteger", vrs.len(), out.len())?;
        self.ok("fmi2GetInteger", unsafe {
            (self.fmu.fns.get_integer)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        })
    }

    pub fn get_bool(&self, vrs: &[u32], out: &mut [c_int]) -> Result {
        same_len("fmi2GetBoolean", vrs.len(), out.len())?;
        self.ok("fmi2GetBoolean", unsafe {
            (self.fmu.fns.get_boolean)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        })
    }

    pub fn set_int(&self, vrs: &[u32], values: &[c_int]) -> Result {
        same_len("fmi2SetInteger", vrs.len(), values.len())?;
        self.ok("fmi2SetInteger", unsafe {
            (self.fmu.fns.set_integer)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    pub fn set_bool(&self, vrs: &[u32], values: &[c_int]) -> Result {
        same_len("fmi2SetBoolean", vrs.len(), values.len())?;
        self.ok("fmi2SetBoolean", unsafe {
            (self.fmu.fns.set_boolean)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    /// First-order input derivatives.
    pub fn set_input_rates(&self, vrs: &[u32], rates: &[f64]) -> Result {
        same_len("fmi2SetRealInputDerivatives", vrs.len(), rates.len())?;
        const ONES: [c_int; 64] = [1; 64];
        let orders: Vec<c_int>;
        let orders: &[c_int] = if vrs.len() <= ONES.len() {
            &ONES[..vrs.len()]
        } else {
            orders = vec![1; vrs.len()];
            &orders
        };
        self.ok("fmi2SetRealInputDerivatives", unsafe {
            (self.fmu.fns.input_derivatives)(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                rates.as_ptr(),
            )
        })
    }

    #[inline]
    pub fn step(&self, t: f64, h: f64) -> Result {
        self.ok("fmi2DoStep", unsafe {
            (self.fmu.fns.do_step)(self.c, t, h, 0)
        })
    }

    pub fn terminate(&self) -> Result {
        self.terminated.set(true);
        self.ok("fmi2Terminate", unsafe { (self.fmu.fns.terminate)(self.c) })
    }

    pub fn save(&self) -> Result<State<'_>> {
        let mut ptr = std::ptr::null_mut();
        self.ok("fmi2GetFMUstate", unsafe {
            (self.fmu.fns.get_state)(self.c, &mut ptr)
        })?;
        Ok(State { ptr, owner: self })
    }

    fn owns(&self, s: &State) -> Result {
        if std::ptr::eq(s.owner, self) {
            Ok(())
        } else {
            Err(Error::Argument(format!(
                "{}: an FMU state belongs to the instance that saved it",
                self.fmu.model_identifier
            )))
        }
    }

    /// Saves into an existing state of this instance (the FMU overwrites it in place).
    pub fn save_into(&self, s: &mut State) -> Result {
        self.owns(s)?;
        self.ok("fmi2GetFMUstate", unsafe {
            (self.fmu.fns.get_state)(self.c, &mut s.ptr)
        })
    }

    fn me(&self) -> Result<&MeFns> {
        self.fmu.fns.me.as_ref().ok_or_else(|| {
            Error::Binary(format!(
                "{}: the binary has no Model Exchange functions",
                self.fmu.model_identifier
            ))
        })
    }

    /// Model Exchange: fmi2NewDiscreteStates once (the event update after initialization),
    /// then fmi2EnterContinuousTimeMode.
    pub fn enter_continuous_time(&self) -> Result {
        let me = self.me()?;
        let mut info = fmi2EventInfo::default();
        self.ok("fmi2NewDiscreteStates", unsafe {
            (me.new_discrete_states)(self.c, &mut info)
        })?;
        self.ok("fmi2EnterContinuousTimeMode", unsafe {
            (me.enter_continuous_time_mode)(self.c)
        })
    }

    #[inline]
    pub fn set_time(&self, t: f64) -> Result {
        self.ok("fmi2SetTime", unsafe { (self.me()?.set_time)(self.c, t) })
    }

    #[inline]
    pub fn set_continuous_states(&self, x: &[f64]) -> Result {
        self.ok("fmi2SetContinuousStates", unsafe {
            (self.me()?.set_continuous_states)(self.c, x.as_ptr(), x.len())
        })
    }

    #[inline]
    pub fn get_derivatives(&self, out: &mut [f64]) -> Result {
        self.ok("fmi2GetDerivatives", unsafe {
            (self.me()?.get_derivatives)(self.c, out.as_mut_ptr(), out.len())
        })
    }

    pub fn restore(&self, s: &State) -> Result {
        self.owns(s)?;
        self.ok("fmi2SetFMUstate", unsafe {
            (self.fmu.fns.set_state)(self.c, s.ptr)
        })
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: the instance is live until here; states borrow it, so none outlives it.
        unsafe {
            if !self.terminated.get() {
                (self.fmu.fns.terminate)(self.c);
            }
            (self.fmu.fns.free)(self.c);
        }
    }
}

/// A fresh folder for extracting FMUs.
pub fn scratch_dir(tag: &str) -> Result<PathBuf> {
    let d = std::env::temp_dir().join(
        format!(
            "timbertruck-{tag}-{}-{:?}",
            std::process::id(),
            std::thread::current().id()
        )
        .replace(['(', ')'], ""),
    );
    fs::create_dir_all(&d)
        .map_err(|e| Error::Argument(format!("cannot create {}: {e}", d.display())))?;
    Ok(d)
}
