//! A minimal FMI 2.0 Co-Simulation importer over the raw C ABI, for the native coupling
//! master: any FMU with a linux64 (or win64 on Windows) binary, ours or someone else's.
//! The archive is extracted once; variables are looked up by name in its modelDescription.xml.

use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::fs;
use std::path::{Path, PathBuf};

use libloading::Library;
use quick_xml::events::Event;
use quick_xml::Reader;
use timbertruck::fmi2::ffi::{fmi2CallbackFunctions, fmi2CoSimulation};

use crate::util::Result;

type C = *mut c_void;
type Instantiate = unsafe extern "C" fn(*const c_char, c_int, *const c_char, *const c_char, *const fmi2CallbackFunctions, c_int, c_int) -> C;
type Setup = unsafe extern "C" fn(C, c_int, f64, f64, c_int, f64) -> c_int;
type Simple = unsafe extern "C" fn(C) -> c_int;
type Free = unsafe extern "C" fn(C);
type GetReal = unsafe extern "C" fn(C, *const u32, usize, *mut f64) -> c_int;
type SetReal = unsafe extern "C" fn(C, *const u32, usize, *const f64) -> c_int;
type GetInt = unsafe extern "C" fn(C, *const u32, usize, *mut c_int) -> c_int;
type SetInt = unsafe extern "C" fn(C, *const u32, usize, *const c_int) -> c_int;
type DoStep = unsafe extern "C" fn(C, f64, f64, c_int) -> c_int;
type GetState = unsafe extern "C" fn(C, *mut *mut c_void) -> c_int;
type SetState = unsafe extern "C" fn(C, *mut c_void) -> c_int;
type FreeState = unsafe extern "C" fn(C, *mut *mut c_void) -> c_int;
type InputDer = unsafe extern "C" fn(C, *const u32, usize, *const c_int, *const f64) -> c_int;

struct Fns {
    instantiate: Instantiate,
    setup: Setup,
    enter: Simple,
    exit: Simple,
    terminate: Simple,
    free: Free,
    get_real: GetReal,
    set_real: SetReal,
    get_boolean: GetInt,
    set_integer: SetInt,
    set_boolean: SetInt,
    do_step: DoStep,
    get_state: GetState,
    set_state: SetState,
    free_state: FreeState,
    input_derivatives: InputDer,
}

/// A loaded FMU: its binary and its variables.
pub struct Fmu {
    _lib: Library,
    fns: Fns,
    pub guid: String,
    pub model_identifier: String,
    resources: CString,
    /// name → (value reference, type: "Real", "Integer", "Boolean", "String").
    pub variables: HashMap<String, (u32, String)>,
}

fn attr(e: &quick_xml::events::BytesStart, name: &str) -> Option<String> {
    e.attributes().flatten().find(|a| a.key.as_ref() == name).map(|a| a.value.to_string())
}

impl Fmu {
    /// Extracts `path` into `dir` and loads its Co-Simulation binary.
    pub fn load(path: &Path, dir: &Path) -> Result<Fmu> {
        let file = fs::File::open(path).map_err(|e| format!("cannot open {}: {e}", path.display()))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{} is not an FMU archive: {e}", path.display()))?;
        zip.extract(dir).map_err(|e| format!("cannot extract {}: {e}", path.display()))?;
        let xml = fs::read_to_string(dir.join("modelDescription.xml")).map_err(|e| format!("{}: no modelDescription.xml: {e}", path.display()))?;
        let (mut guid, mut id, mut variables) = (String::new(), String::new(), HashMap::new());
        let mut reader = Reader::from_str(&xml);
        let mut current: Option<(String, u32)> = None;
        loop {
            match reader.read_event().map_err(|e| format!("{}: modelDescription.xml: {e}", path.display()))? {
                Event::Eof => break,
                Event::Start(e) | Event::Empty(e) => match e.name().as_ref() {
                    "fmiModelDescription" => guid = attr(&e, "guid").unwrap_or_default(),
                    "CoSimulation" => id = attr(&e, "modelIdentifier").unwrap_or_default(),
                    "ScalarVariable" => {
                        let name = attr(&e, "name").unwrap_or_default();
                        let vr = attr(&e, "valueReference").and_then(|v| v.parse().ok()).ok_or_else(|| format!("{name}: no valueReference"))?;
                        current = Some((name, vr));
                    }
                    t @ ("Real" | "Integer" | "Boolean" | "String" | "Enumeration") => {
                        if let Some((name, vr)) = current.take() {
                            variables.insert(name, (vr, t.to_string()));
                        }
                    }
                    _ => {}
                },
                _ => {}
            }
        }
        if id.is_empty() {
            return Err(format!("{}: the FMU has no Co-Simulation interface", path.display()));
        }
        let (platform, ext) = if cfg!(windows) { ("win64", "dll") } else if cfg!(target_os = "macos") { ("darwin64", "dylib") } else { ("linux64", "so") };
        let bin = dir.join("binaries").join(platform).join(format!("{id}.{ext}"));
        // SAFETY: loading an FMU's binary runs its initialisers, as every importer does.
        let lib = unsafe { Library::new(&bin) }.map_err(|e| format!("cannot load {}: {e}", bin.display()))?;
        // SAFETY: the symbols are the fmi2 functions with the standard's signatures.
        let fns = unsafe {
            macro_rules! f {
                ($n:literal) => {
                    *lib.get($n).map_err(|e| format!("{}: {e}", String::from_utf8_lossy($n)))?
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
                get_boolean: f!(b"fmi2GetBoolean"),
                set_integer: f!(b"fmi2SetInteger"),
                set_boolean: f!(b"fmi2SetBoolean"),
                do_step: f!(b"fmi2DoStep"),
                get_state: f!(b"fmi2GetFMUstate"),
                set_state: f!(b"fmi2SetFMUstate"),
                free_state: f!(b"fmi2FreeFMUstate"),
                input_derivatives: f!(b"fmi2SetRealInputDerivatives"),
            }
        };
        let res = fs::canonicalize(dir.join("resources")).unwrap_or_else(|_| dir.join("resources"));
        let resources = CString::new(format!("file://{}", res.display().to_string().replace(' ', "%20"))).map_err(|e| e.to_string())?;
        Ok(Fmu { _lib: lib, fns, guid, model_identifier: id, resources, variables })
    }

    pub fn vr(&self, name: &str) -> Result<u32> {
        self.variables.get(name).map(|v| v.0).ok_or_else(|| format!("{} has no variable {name}", self.model_identifier))
    }

    pub fn vrs(&self, names: &[String]) -> Result<Vec<u32>> {
        names.iter().map(|n| self.vr(n)).collect()
    }

    pub fn instantiate(&self, name: &str) -> Result<Instance<'_>> {
        let n = CString::new(name).map_err(|e| e.to_string())?;
        let g = CString::new(self.guid.as_str()).map_err(|e| e.to_string())?;
        let cb = fmi2CallbackFunctions { logger: Some(logger()), allocateMemory: None, freeMemory: None, stepFinished: None, componentEnvironment: std::ptr::null_mut() };
        // SAFETY: arguments as the standard requires; the callbacks outlive the call and our
        // logger needs no state.
        let c = unsafe { (self.fns.instantiate)(n.as_ptr(), fmi2CoSimulation, g.as_ptr(), self.resources.as_ptr(), &cb, 0, 0) };
        if c.is_null() {
            return Err(format!("{}: fmi2Instantiate failed", self.model_identifier));
        }
        Ok(Instance { fmu: self, c })
    }
}

/// Log messages of the FMUs go to stderr, the format text as it is (our FMUs pass finished
/// text, with '%' doubled). Stable Rust cannot define a C-variadic function; this one takes
/// the five fixed arguments, which is how the x86-64 and AArch64 C calling conventions pass
/// them to a variadic callee too.
unsafe extern "C" fn log_fixed(_env: *mut c_void, name: *const c_char, status: c_int, category: *const c_char, message: *const c_char) {
    let s = |p: *const c_char| if p.is_null() { String::new() } else { CStr::from_ptr(p).to_string_lossy().into_owned() };
    eprintln!("[{}] {} {}: {}", s(name), status, s(category), s(message).replace("%%", "%"));
}

fn logger() -> timbertruck::fmi2::ffi::fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
    // SAFETY: see log_fixed; the FMU calls it with exactly these five arguments plus
    // format arguments that the callee never reads.
    unsafe { std::mem::transmute::<Fixed, timbertruck::fmi2::ffi::fmi2CallbackLogger>(log_fixed) }
}

/// One instance; terminated and freed when dropped.
pub struct Instance<'a> {
    fmu: &'a Fmu,
    c: C,
}

/// An FMU state saved by fmi2GetFMUstate.
pub struct State(*mut c_void);

impl Instance<'_> {
    fn ok(&self, what: &str, status: c_int) -> Result {
        if status == 0 {
            Ok(())
        } else {
            Err(format!("{}: {what} returned status {status}", self.fmu.model_identifier))
        }
    }

    /// setupExperiment at 0, the given values set, initialization entered and left.
    /// Sets up the experiment from t = 0 (to `stop` if given: an FMU may size what it builds,
    /// e.g. a random road, by it), sets `values` and initializes.
    pub fn initialize(&self, values: &[(String, f64)], stop: Option<f64>) -> Result {
        // SAFETY (this and every call below): a live instance, arrays of the lengths passed.
        unsafe {
            self.ok("fmi2SetupExperiment", (self.fmu.fns.setup)(self.c, 0, 0.0, 0.0, stop.is_some() as c_int, stop.unwrap_or(0.0)))?;
            for (name, v) in values {
                let (vr, ty) = self.fmu.variables.get(name).ok_or_else(|| format!("{} has no variable {name}", self.fmu.model_identifier))?;
                let s = match ty.as_str() {
                    "Real" => (self.fmu.fns.set_real)(self.c, vr, 1, v),
                    "Integer" => (self.fmu.fns.set_integer)(self.c, vr, 1, &(*v as c_int)),
                    "Boolean" => (self.fmu.fns.set_boolean)(self.c, vr, 1, &((*v != 0.0) as c_int)),
                    t => return Err(format!("{name}: cannot set a {t} variable")),
                };
                self.ok(&format!("setting {name} = {v}"), s)?;
            }
            self.ok("fmi2EnterInitializationMode", (self.fmu.fns.enter)(self.c))?;
            self.ok("fmi2ExitInitializationMode", (self.fmu.fns.exit)(self.c))
        }
    }

    #[inline]
    pub fn get(&self, vrs: &[u32], out: &mut [f64]) -> Result {
        self.ok("fmi2GetReal", unsafe { (self.fmu.fns.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) })
    }

    #[inline]
    pub fn set(&self, vrs: &[u32], values: &[f64]) -> Result {
        self.ok("fmi2SetReal", unsafe { (self.fmu.fns.set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) })
    }

    pub fn get_bool(&self, vrs: &[u32], out: &mut [c_int]) -> Result {
        self.ok("fmi2GetBoolean", unsafe { (self.fmu.fns.get_boolean)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) })
    }

    /// First-order input derivatives.
    pub fn set_input_rates(&self, vrs: &[u32], rates: &[f64]) -> Result {
        const ONES: [c_int; 64] = [1; 64];
        let orders: Vec<c_int>;
        let orders: &[c_int] = if vrs.len() <= ONES.len() {
            &ONES[..vrs.len()]
        } else {
            orders = vec![1; vrs.len()];
            &orders
        };
        self.ok("fmi2SetRealInputDerivatives", unsafe { (self.fmu.fns.input_derivatives)(self.c, vrs.as_ptr(), vrs.len(), orders.as_ptr(), rates.as_ptr()) })
    }

    #[inline]
    pub fn step(&self, t: f64, h: f64) -> Result {
        self.ok("fmi2DoStep", unsafe { (self.fmu.fns.do_step)(self.c, t, h, 0) })
    }

    pub fn save(&self) -> Result<State> {
        let mut s = std::ptr::null_mut();
        self.ok("fmi2GetFMUstate", unsafe { (self.fmu.fns.get_state)(self.c, &mut s) })?;
        Ok(State(s))
    }

    /// Saves into an existing state.
    pub fn save_into(&self, s: &mut State) -> Result {
        self.ok("fmi2GetFMUstate", unsafe { (self.fmu.fns.get_state)(self.c, &mut s.0) })
    }

    pub fn restore(&self, s: &State) -> Result {
        self.ok("fmi2SetFMUstate", unsafe { (self.fmu.fns.set_state)(self.c, s.0) })
    }

    pub fn free_state(&self, mut s: State) -> Result {
        self.ok("fmi2FreeFMUstate", unsafe { (self.fmu.fns.free_state)(self.c, &mut s.0) })
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: the instance is live until here.
        unsafe {
            (self.fmu.fns.terminate)(self.c);
            (self.fmu.fns.free)(self.c);
        }
    }
}

/// A fresh folder for extracting FMUs.
pub fn scratch_dir(tag: &str) -> Result<PathBuf> {
    let d = std::env::temp_dir().join(format!("timbertruck-{tag}-{}-{:?}", std::process::id(), std::thread::current().id()).replace(['(', ')'], ""));
    fs::create_dir_all(&d).map_err(|e| format!("cannot create {}: {e}", d.display()))?;
    Ok(d)
}
