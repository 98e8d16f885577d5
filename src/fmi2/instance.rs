//! One FMU instance: the FMI 2.0 co-simulation call-sequence state machine around the model.
//!
//! Every entry point checks that it is allowed in the current state (masks as in the
//! standard's state table, section 4.2.4, and modelica/Reference-FMUs) and logs why a call is
//! refused. A refused call has no effect: the instance stays usable where the standard lets
//! the importer go on (it may also reset or free it). Only a failure of the model itself
//! (a non-finite state) moves the instance to the Error state.

use std::collections::HashMap;
use std::fmt::Display;
use std::path::PathBuf;

use super::logger::{Logger, CATEGORIES};
use super::state::Snapshot;
use super::uri::file_uri_to_path;
use super::variables::{self, Causality, Slot, VarType, Variable};
use super::{Mode, Status};
use crate::model::assembly::NQ;
use crate::model::drive::{self, ContactEvent, Drive, EVENT_DT, FULL};
use crate::model::road::{self as road, Profile};
use crate::model::{Params, Settings, Truck, Vec20, Vec4};
use std::ffi::{c_char, CString};

const INSTANTIATED: u8 = Mode::Instantiated as u8;
const INIT: u8 = Mode::InitializationMode as u8;
const STEP_COMPLETE: u8 = Mode::StepComplete as u8;
const STEP_FAILED: u8 = Mode::StepFailed as u8;
const TERMINATED: u8 = Mode::Terminated as u8;
const ERROR: u8 = Mode::Error as u8;
const ANY: u8 = INSTANTIATED | INIT | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;

const MASK_SETUP: u8 = INSTANTIATED;
const MASK_ENTER_INIT: u8 = INSTANTIATED;
const MASK_EXIT_INIT: u8 = INIT;
const MASK_TERMINATE: u8 = STEP_COMPLETE | STEP_FAILED;
const MASK_GET: u8 = INIT | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;
const MASK_SET: u8 = INSTANTIATED | INIT | STEP_COMPLETE;
const MASK_SET_FIXED: u8 = INSTANTIATED | INIT;
const MASK_INPUT_DERIVATIVES: u8 = INSTANTIATED | INIT | STEP_COMPLETE;
const MASK_OUTPUT_DERIVATIVES: u8 = STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;
const MASK_DO_STEP: u8 = STEP_COMPLETE;
const MASK_STATUS: u8 = STEP_COMPLETE | STEP_FAILED | TERMINATED;
const MASK_FMU_STATE: u8 = ANY;

/// Road heights beyond ±1 km, or rates beyond ±10 km/s, are unit errors, not roads; refusing
/// them also keeps every state finite (an overflow would need inputs near 1e308).
pub const MAX_ROAD_HEIGHT: f64 = 1e3;
pub const MAX_ROAD_RATE: f64 = 1e4;

/// Highest output derivative order (modelDescription maxOutputDerivativeOrder).
pub const MAX_OUTPUT_DERIVATIVE_ORDER: i32 = 2;

fn mask_names(mask: u8) -> String {
    [Mode::Instantiated, Mode::InitializationMode, Mode::StepComplete, Mode::StepFailed, Mode::Terminated, Mode::Error]
        .into_iter()
        .filter(|m| *m as u8 & mask != 0)
        .map(Mode::name)
        .collect::<Vec<_>>()
        .join(", ")
}

type Outcome = Result<Status, Status>;

/// What fmi2GetXXXStatus reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StatusValue {
    Real(f64),
    Boolean(bool),
}

pub struct Instance {
    name: String,
    logger: Logger,
    logging_on: bool,
    /// Enabled categories, bit k for CATEGORIES[k].
    categories: u32,
    mode: Mode,
    params: Params,
    settings: Settings,
    /// The built model; `None` after a parameter change until it is needed.
    truck: Option<Truck>,
    /// The road and contact law; `None` after a change until it is needed.
    drive: Option<Drive>,
    /// Contact mode: bit i set while tyre i touches the road.
    mask: u8,
    /// The built road is flat (or not built yet): forces need no road term.
    flat_road: bool,
    scratch: Vec<f64>,
    events: Vec<ContactEvent>,
    /// Strings handed out by fmi2GetString, valid until the next call.
    strings: Vec<CString>,
    /// Before the first step: the state must be recomputed at rest for the current inputs.
    at_rest_pending: bool,
    x: Vec20,
    z: Vec4,
    zdot: Vec4,
    start_time: f64,
    time: f64,
    stop_time: Option<f64>,
    resource_dir: Option<PathBuf>,
    /// FMU states handed out, keyed by the address the importer holds.
    states: HashMap<usize, Box<Snapshot>>,
}

impl Instance {
    /// fmi2Instantiate: checks the arguments, logs and refuses what is wrong.
    pub fn instantiate(
        name: Option<&str>,
        co_simulation: bool,
        guid: Option<&str>,
        resource_location: Option<&str>,
        logger: Logger,
        logging_on: bool,
    ) -> Option<Instance> {
        let refuse = |msg: String| {
            logger.log(Status::Error, "logStatusError", &format!("fmi2Instantiate: {msg}"));
            None
        };
        let name = match name {
            Some(n) if !n.is_empty() => n.to_string(),
            _ => return refuse("instanceName is NULL or empty".into()),
        };
        if !co_simulation {
            return refuse("TimberTruck is a Co-Simulation FMU; fmuType ModelExchange is not supported".into());
        }
        match guid {
            Some(g) if g == variables::guid() => {}
            Some(g) => return refuse(format!("GUID '{g}' does not match this binary's '{}': modelDescription.xml and binary are from different builds", variables::guid())),
            None => return refuse("fmuGUID is NULL".into()),
        }
        let mut inst = Instance {
            name,
            logger,
            logging_on,
            categories: u32::MAX,
            mode: Mode::Instantiated,
            params: Params::default(),
            settings: Settings::default(),
            truck: None,
            drive: None,
            mask: FULL,
            flat_road: true,
            scratch: Vec::new(),
            events: Vec::new(),
            strings: Vec::new(),
            at_rest_pending: true,
            x: Vec20::zeros(),
            z: Vec4::zeros(),
            zdot: Vec4::zeros(),
            start_time: 0.0,
            time: 0.0,
            stop_time: None,
            resource_dir: None,
            states: HashMap::new(),
        };
        match resource_location {
            Some(uri) => match file_uri_to_path(uri) {
                Ok(p) => inst.resource_dir = Some(p),
                Err(e) => inst.log(Status::Warning, "logStatusWarning", &format!("fmi2Instantiate: {e}; resources will not be available")),
            },
            None => inst.log(Status::Warning, "logStatusWarning", "fmi2Instantiate: fmuResourceLocation is NULL; resources will not be available"),
        }
        let res = inst.resource_dir.as_ref().map(|p| p.display().to_string()).unwrap_or_else(|| "none".into());
        inst.event(&format!("instantiated '{}' (GUID {}), resources: {res}", inst.name, variables::guid()));
        Some(inst)
    }

    pub fn name(&self) -> &str {
        &self.name
    }
    pub fn mode(&self) -> Mode {
        self.mode
    }
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn resource_dir(&self) -> Option<&PathBuf> {
        self.resource_dir.as_ref()
    }
    pub fn live_states(&self) -> usize {
        self.states.len()
    }

    // ----- logging -------------------------------------------------------------------------

    fn category_enabled(&self, category: &str) -> bool {
        let k = CATEGORIES.iter().position(|(c, _)| *c == category);
        let all = CATEGORIES.iter().position(|(c, _)| *c == "logAll").expect("logAll is declared");
        self.logging_on && (k.is_some_and(|k| self.categories & (1 << k) != 0) || self.categories & (1 << all) != 0)
    }

    pub fn log(&self, status: Status, category: &str, msg: &str) {
        // Errors are always reported: they explain a refusal the user must act on.
        if status >= Status::Error || self.category_enabled(category) {
            self.logger.log(status, category, msg);
        }
    }

    fn event(&self, msg: &str) {
        if self.category_enabled("logEvents") {
            self.logger.log(Status::Ok, "logEvents", msg);
        }
    }

    /// Logs an error of function `func` and returns the status to give back. Cold: keeping
    /// the formatting out of line keeps the per-step paths short.
    #[cold]
    #[inline(never)]
    pub fn fail(&self, func: &str, msg: impl Display) -> Status {
        self.log(Status::Error, "logStatusError", &format!("{func}: {msg}"));
        Status::Error
    }

    #[inline]
    fn check(&self, func: &str, mask: u8) -> Result<(), Status> {
        if self.mode as u8 & mask != 0 {
            Ok(())
        } else {
            Err(self.refuse_call(func, mask))
        }
    }

    #[cold]
    fn refuse_call(&self, func: &str, mask: u8) -> Status {
        self.fail(func, format_args!("not allowed in state {} (allowed in: {})", self.mode.name(), mask_names(mask)))
    }

    /// Called by the export layer when a panic was caught: nothing the instance holds can be
    /// trusted any more.
    pub fn on_panic(&mut self, func: &str, what: &str) {
        self.mode = Mode::Error;
        self.fail(func, format_args!("internal error ({what}); the instance is in the Error state, call fmi2Reset or fmi2FreeInstance"));
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[Option<&str>]) -> Status {
        let mut bits = 0u32;
        for c in categories {
            match c.and_then(|c| CATEGORIES.iter().position(|(k, _)| *k == c)) {
                Some(k) => bits |= 1 << k,
                None => {
                    let known: Vec<_> = CATEGORIES.iter().map(|(c, _)| *c).collect();
                    return self.fail("fmi2SetDebugLogging", format_args!("unknown log category {:?} (known: {})", c.unwrap_or("NULL"), known.join(", ")));
                }
            }
        }
        self.logging_on = on;
        self.categories = if categories.is_empty() { u32::MAX } else { bits };
        Status::Ok
    }

    // ----- life cycle ----------------------------------------------------------------------

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status {
        const F: &str = "fmi2SetupExperiment";
        if let Err(s) = self.check(F, MASK_SETUP) {
            return s;
        }
        if !start.is_finite() {
            return self.fail(F, format_args!("startTime = {start} must be finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return self.fail(F, format_args!("stopTime = {stop} must be finite and >= startTime = {start}"));
            }
        }
        if let Some(tol) = tolerance {
            self.event(&format!("tolerance {tol} ignored: the model is integrated exactly"));
        }
        self.start_time = start;
        self.time = start;
        self.stop_time = stop;
        self.drive = None;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check("fmi2EnterInitializationMode", MASK_ENTER_INIT) {
            return s;
        }
        self.mode = Mode::InitializationMode;
        self.time = self.start_time;
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        const F: &str = "fmi2ExitInitializationMode";
        if let Err(s) = self.check(F, MASK_EXIT_INIT) {
            return s;
        }
        if let Err(e) = self.settle() {
            return self.fail(F, format_args!("the model cannot be initialized: {e}"));
        }
        self.mode = Mode::StepComplete;
        if self.category_enabled("logEvents") {
            let t = self.truck.as_ref().expect("settle built the model");
            let f = t.static_forces();
            self.event(&format!(
                "initialized at t = {} s: static contact forces F1..F4 = {:.3} {:.3} {:.3} {:.3} kN (total {:.3} kN), lowest natural frequency {:.3} Hz",
                self.time,
                f[0] / 1e3,
                f[1] / 1e3,
                f[2] / 1e3,
                f[3] / 1e3,
                t.equilibrium().total_weight / 1e3,
                t.natural_frequencies()[0]
            ));
        }
        Status::Ok
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.check("fmi2Terminate", MASK_TERMINATE) {
            return s;
        }
        self.mode = Mode::Terminated;
        Status::Ok
    }

    /// fmi2Reset: back to the state after fmi2Instantiate, with default values. FMU states
    /// handed out stay valid.
    pub fn reset(&mut self) -> Status {
        self.mode = Mode::Instantiated;
        self.params = Params::default();
        self.settings = Settings::default();
        self.truck = None;
        self.drive = None;
        self.mask = FULL;
        self.at_rest_pending = true;
        self.x = Vec20::zeros();
        self.z = Vec4::zeros();
        self.zdot = Vec4::zeros();
        self.start_time = 0.0;
        self.time = 0.0;
        self.stop_time = None;
        Status::Ok
    }

    // ----- the model -----------------------------------------------------------------------

    fn truck(&mut self) -> Result<&mut Truck, String> {
        if self.truck.is_none() {
            self.settings.validate().map_err(|e| e.to_string())?;
            self.truck = Some(Truck::new(self.params.clone()).map_err(|e| e.to_string())?);
            self.drive = None;
        }
        if self.drive.is_none() {
            let d = self.build_drive()?;
            self.flat_road = d.profile.is_flat();
            self.drive = Some(d);
        }
        Ok(self.truck.as_mut().expect("just built"))
    }

    /// The road from the settings and parameters.
    fn build_drive(&self) -> Result<Drive, String> {
        let p = &self.params;
        let st = &self.settings;
        let profile = match st.road_profile {
            0 => Profile::Flat,
            1 => Profile::Bump { x: p.bump_x, width: p.bump_width, height: p.bump_height },
            2 => Profile::Step { x: p.step_x, height: p.step_height },
            3 => Profile::Plank { x: p.plank_x, width: p.plank_width, height: p.plank_height },
            4 => Profile::Sine { wavelength: p.sine_wavelength, amplitude: p.sine_amplitude },
            5 => {
                // As long as the run: from behind the last axle to ahead of the front at stopTime
                // (10 minutes if no stopTime is set; beyond that the road is level).
                let duration = self.stop_time.map(|s| s - self.start_time).unwrap_or(600.0).max(0.0);
                let from = p.x_start - p.s4 - p.contact_length - 1.0;
                let length = p.Vx * duration + p.s4 + 2.0 * p.contact_length + 2.0;
                Profile::Table(road::iso8608(st.iso_class as u32, st.road_seed as u32 as u64, from, length))
            }
            _ => {
                let path = road::resolve_profile_path(&st.profile_file, self.resource_dir.as_deref());
                Profile::Table(road::read_profile_file(&path).map_err(|e| e.to_string())?)
            }
        };
        Ok(Drive {
            profile,
            contact_length: p.contact_length,
            vx: p.Vx,
            x_start: p.x_start,
            t0: self.start_time,
            offsets: p.axle_offsets(),
            liftoff: st.tyre_liftoff,
        })
    }

    /// Road heights under the axle groups now (built-in road + z) and their rates.
    fn road_now(&self) -> (Vec4, Vec4) {
        match &self.drive {
            Some(d) if !d.profile.is_flat() => {
                let r = d.road(self.time);
                let rate = d.road_rate(self.time);
                (r + self.z, rate + self.zdot)
            }
            _ => (self.z, self.zdot),
        }
    }

    /// Contact forces now, N: zero for a tyre off the road.
    fn forces_now(&self) -> [f64; 4] {
        let truck = self.truck.as_ref().expect("callers build the model first");
        if self.mask == FULL && self.flat_road {
            return truck.contact_forces(&self.x, &self.z, &self.zdot);
        }
        let (u, ud) = self.road_now();
        std::array::from_fn(|i| if drive::in_contact(self.mask, i) { truck.contact_force(&self.x, &u, &ud, i) } else { 0.0 })
    }

    /// Before the first step: build the model and place it at rest on the current inputs.
    fn settle(&mut self) -> Result<(), String> {
        let z = self.z;
        let before_start = matches!(self.mode, Mode::Instantiated | Mode::InitializationMode) && self.at_rest_pending;
        self.truck()?;
        if before_start {
            let road0 = self.drive.as_ref().map(|d| d.road(self.start_time)).unwrap_or_else(Vec4::zeros);
            let truck = self.truck.as_ref().expect("built above");
            let x = truck.at_rest(&(road0 + z)).map_err(|e| e.to_string())?;
            self.x = x;
            self.mask = FULL;
            self.at_rest_pending = false;
        }
        Ok(())
    }

    fn value_of(&self, slot: Slot, forces: &mut Option<[f64; 4]>) -> f64 {
        let truck = self.truck.as_ref().expect("callers build the model first");
        let mut f = || *forces.get_or_insert_with(|| self.forces_now());
        let p = &self.params;
        match slot {
            Slot::Input(i) => self.z[i],
            Slot::Force(i) => f()[i],
            Slot::ForceTotal => f().iter().sum(),
            Slot::Position(i) => p.x_start + p.Vx * (self.time - self.start_time) - p.axle_offsets()[i],
            Slot::Coord(j) => self.x[j],
            Slot::Param(id) => p.get(id),
            Slot::Derived(k) => {
                let d = truck.derived();
                [d.m_c, d.m_ct, d.Iy, d.Iyt, d.Iyd][k]
            }
            Slot::StaticForce(i) => truck.static_forces()[i],
            Slot::ScriptStaticForce(i) => truck.script_static_forces()[i],
            Slot::NaturalFrequency(k) => truck.natural_frequencies()[k],
            Slot::EigenRe(k) => truck.eigenvalues()[k].re,
            Slot::EigenIm(k) => truck.eigenvalues()[k].im,
            Slot::Road(i) => self.road_now().0[i],
            Slot::Contact(i) => drive::in_contact(self.mask, i) as u8 as f64,
            Slot::IntSetting(k) => [self.settings.road_profile, self.settings.iso_class, self.settings.road_seed][k] as f64,
            Slot::Liftoff => self.settings.tyre_liftoff as u8 as f64,
            Slot::ProfileFile => f64::NAN,
        }
    }

    fn lookup(&self, func: &str, vr: u32) -> Result<&'static Variable, Status> {
        variables::lookup(vr).ok_or_else(|| {
            self.fail(func, format_args!("unknown value reference {vr} (this FMU has 0..{})", variables::table().len() - 1))
        })
    }

    // ----- get / set -----------------------------------------------------------------------

    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Status {
        const F: &str = "fmi2GetReal";
        guard(self.get_real_inner(F, vrs, values))
    }

    fn get_real_inner(&mut self, func: &str, vrs: &[u32], values: &mut [f64]) -> Outcome {
        self.check(func, MASK_GET)?;
        if vrs.is_empty() {
            return Ok(Status::Ok);
        }
        // While stepping the model is built and settled; before that, build it on demand.
        if self.truck.is_none() || self.drive.is_none() || self.at_rest_pending {
            if let Err(e) = self.settle() {
                return Err(self.fail(func, format_args!("the model cannot be built from the current parameters: {e}")));
            }
        }
        // The common case while stepping: contact forces only.
        if vrs.iter().all(|vr| variables::FORCES.contains(vr)) {
            let f = self.forces_now();
            for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
                *out = f[(vr - variables::FORCES.start) as usize];
            }
            return Ok(Status::Ok);
        }
        let mut forces = None;
        let slots = variables::slots();
        for (&vr, out) in vrs.iter().zip(values.iter_mut()) {
            let Some(&slot) = slots.get(vr as usize) else {
                return Err(self.lookup(func, vr).err().unwrap_or(Status::Error));
            };
            let ty = variables::table()[vr as usize].ty;
            if ty != VarType::Real {
                return Err(self.wrong_type(func, vr, "Real"));
            }
            *out = self.value_of(slot, &mut forces);
        }
        Ok(Status::Ok)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        guard(self.set_real_inner(vrs, values))
    }

    fn set_real_inner(&mut self, vrs: &[u32], values: &[f64]) -> Outcome {
        const F: &str = "fmi2SetReal";
        self.check(F, MASK_SET)?;
        let slots = variables::slots();
        // The common case while stepping: finite road heights only.
        if vrs.iter().zip(values).all(|(vr, v)| variables::INPUTS.contains(vr) && v.abs() <= MAX_ROAD_HEIGHT) {
            for (&vr, &v) in vrs.iter().zip(values) {
                let i = (vr - variables::INPUTS.start) as usize;
                self.z[i] = v;
                self.zdot[i] = 0.0;
            }
            self.at_rest_pending |= self.mode as u8 & MASK_SET_FIXED != 0;
            return Ok(Status::Ok);
        }
        // Otherwise check everything first, so that a refused call changes nothing.
        for (&vr, &v) in vrs.iter().zip(values) {
            let var = self.lookup(F, vr)?;
            if var.ty != VarType::Real {
                return Err(self.wrong_type(F, vr, "Real"));
            }
            match var.slot {
                Slot::Input(_) => {
                    if !(v.abs() <= MAX_ROAD_HEIGHT) {
                        return Err(self.fail(F, format_args!("input {} = {v} refused: must be a finite road height within ±{MAX_ROAD_HEIGHT} m", var.name)));
                    }
                }
                Slot::Param(id) => {
                    if self.mode as u8 & MASK_SET_FIXED == 0 {
                        return Err(self.fail(
                            F,
                            format!("{} is a fixed parameter and cannot be set in state {} (only before fmi2ExitInitializationMode)", var.name, self.mode.name()),
                        ));
                    }
                    if let Err(why) = id.rule().check(v) {
                        return Err(self.fail(F, format_args!("parameter {} = {v} refused: {why}", var.name)));
                    }
                }
                _ => return Err(self.fail(F, format_args!("{} is {}; only inputs and parameters can be set", var.name, causality_text(var.causality)))),
            }
        }
        // Before the first step, the start state follows the inputs (at rest on them).
        let before_start = self.mode as u8 & MASK_SET_FIXED != 0;
        for (&vr, &v) in vrs.iter().zip(values) {
            match slots[vr as usize] {
                Slot::Input(i) => {
                    self.z[i] = v;
                    // A new value ends the extrapolation of the old one.
                    self.zdot[i] = 0.0;
                    self.at_rest_pending |= before_start;
                }
                Slot::Param(id) => {
                    if self.params.get(id).to_bits() != v.to_bits() {
                        self.params.set(id, v);
                        self.truck = None;
                        self.at_rest_pending = true;
                    }
                }
                _ => unreachable!("checked above"),
            }
        }
        Ok(Status::Ok)
    }

    #[cold]
    fn wrong_type(&self, func: &str, vr: u32, wanted: &str) -> Status {
        match variables::lookup(vr) {
            Some(v) => self.fail(func, format_args!("value reference {vr} ({}) is a {} variable, not {wanted}", v.name, v.ty.name())),
            None => self.fail(func, format_args!("unknown value reference {vr}")),
        }
    }

    /// The variables of `vrs`, all of type `ty`, or the refusal.
    fn typed(&self, func: &str, vrs: &[u32], ty: VarType, mask: u8) -> Result<Vec<&'static Variable>, Status> {
        self.check(func, mask)?;
        vrs.iter()
            .map(|&vr| match variables::lookup(vr) {
                Some(v) if v.ty == ty => Ok(v),
                Some(_) => Err(self.wrong_type(func, vr, ty.name())),
                None => Err(self.fail(func, format_args!("unknown value reference {vr}"))),
            })
            .collect()
    }

    fn check_setting(&self, func: &str, v: &Variable) -> Result<(), Status> {
        if v.causality != Causality::Parameter {
            return Err(self.fail(func, format_args!("{} is {}; only parameters of this type can be set", v.name, causality_text(v.causality))));
        }
        if self.mode as u8 & MASK_SET_FIXED == 0 {
            return Err(self.fail(func, format_args!("{} is a fixed parameter and cannot be set in state {} (only before fmi2ExitInitializationMode)", v.name, self.mode.name())));
        }
        Ok(())
    }

    fn settings_changed(&mut self) {
        self.truck = None;
        self.drive = None;
        self.at_rest_pending = true;
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        match self.typed("fmi2GetInteger", vrs, VarType::Integer, MASK_GET) {
            Ok(vars) => {
                let s = &self.settings;
                for (v, o) in vars.iter().zip(out.iter_mut()) {
                    if let Slot::IntSetting(k) = v.slot {
                        *o = [s.road_profile, s.iso_class, s.road_seed][k];
                    }
                }
                Status::Ok
            }
            Err(st) => st,
        }
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        const F: &str = "fmi2SetInteger";
        let vars = match self.typed(F, vrs, VarType::Integer, MASK_SET) {
            Ok(v) => v,
            Err(st) => return st,
        };
        for (v, &x) in vars.iter().zip(values) {
            if let Err(st) = self.check_setting(F, v) {
                return st;
            }
            if let Err(e) = Settings::check_int(variables::INT_SETTINGS[match v.slot { Slot::IntSetting(k) => k, _ => 0 }], x) {
                return self.fail(F, format_args!("parameter {} = {x} refused: {}", v.name, e.reason));
            }
        }
        for (v, &x) in vars.iter().zip(values) {
            if let Slot::IntSetting(k) = v.slot {
                let s = &mut self.settings;
                *[&mut s.road_profile, &mut s.iso_class, &mut s.road_seed][k] = x;
            }
        }
        if !vars.is_empty() {
            self.settings_changed();
        }
        Status::Ok
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Status {
        const F: &str = "fmi2GetBoolean";
        match self.typed(F, vrs, VarType::Boolean, MASK_GET) {
            Ok(vars) => {
                if vars.iter().any(|v| matches!(v.slot, Slot::Contact(_))) {
                    if let Err(e) = self.settle() {
                        return self.fail(F, e);
                    }
                }
                for (v, o) in vars.iter().zip(out.iter_mut()) {
                    *o = match v.slot {
                        Slot::Contact(i) => drive::in_contact(self.mask, i),
                        _ => self.settings.tyre_liftoff,
                    };
                }
                Status::Ok
            }
            Err(st) => st,
        }
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        const F: &str = "fmi2SetBoolean";
        let vars = match self.typed(F, vrs, VarType::Boolean, MASK_SET) {
            Ok(v) => v,
            Err(st) => return st,
        };
        for v in &vars {
            if let Err(st) = self.check_setting(F, v) {
                return st;
            }
        }
        for &x in values.iter().take(vars.len()) {
            self.settings.tyre_liftoff = x;
        }
        if !vars.is_empty() {
            self.settings_changed();
        }
        Status::Ok
    }

    /// fmi2GetString: the pointers stay valid until the next fmi2GetString call.
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [*const c_char]) -> Status {
        match self.typed("fmi2GetString", vrs, VarType::String, MASK_GET) {
            Ok(vars) => {
                self.strings = vars.iter().map(|_| super::logger::to_cstring(&self.settings.profile_file)).collect();
                for (o, c) in out.iter_mut().zip(&self.strings) {
                    *o = c.as_ptr();
                }
                Status::Ok
            }
            Err(st) => st,
        }
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[Option<&str>]) -> Status {
        const F: &str = "fmi2SetString";
        let vars = match self.typed(F, vrs, VarType::String, MASK_SET) {
            Ok(v) => v,
            Err(st) => return st,
        };
        for (v, x) in vars.iter().zip(values) {
            if let Err(st) = self.check_setting(F, v) {
                return st;
            }
            if x.is_none() {
                return self.fail(F, format_args!("{}: the value is NULL or not UTF-8", v.name));
            }
        }
        for x in values.iter().take(vars.len()).flatten() {
            self.settings.profile_file = x.to_string();
        }
        if !vars.is_empty() {
            self.settings_changed();
        }
        Status::Ok
    }


    pub fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Status {
        guard(self.set_input_derivatives_inner(vrs, orders, values))
    }

    fn set_input_derivatives_inner(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Outcome {
        const F: &str = "fmi2SetRealInputDerivatives";
        self.check(F, MASK_INPUT_DERIVATIVES)?;
        for ((&vr, &order), &v) in vrs.iter().zip(orders).zip(values) {
            let var = self.lookup(F, vr)?;
            if !matches!(var.slot, Slot::Input(_)) {
                return Err(self.fail(F, format_args!("{} is {}, not an input", var.name, causality_text(var.causality))));
            }
            if order != 1 {
                return Err(self.fail(F, format_args!("derivative order {order} of {} refused: this FMU interpolates inputs linearly (order 1 only)", var.name)));
            }
            if !(v.abs() <= MAX_ROAD_RATE) {
                return Err(self.fail(F, format_args!("derivative of {} = {v} refused: must be finite and within ±{MAX_ROAD_RATE} m/s", var.name)));
            }
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            if let Slot::Input(i) = variables::table()[vr as usize].slot {
                self.zdot[i] = v;
            }
        }
        Ok(Status::Ok)
    }

    pub fn get_real_output_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &mut [f64]) -> Status {
        guard(self.output_derivatives_inner(vrs, orders, values))
    }

    fn output_derivatives_inner(&mut self, vrs: &[u32], orders: &[i32], values: &mut [f64]) -> Outcome {
        const F: &str = "fmi2GetRealOutputDerivatives";
        self.check(F, MASK_OUTPUT_DERIVATIVES)?;
        if let Err(e) = self.settle() {
            return Err(self.fail(F, e));
        }
        for ((&vr, &order), out) in vrs.iter().zip(orders).zip(values.iter_mut()) {
            let var = self.lookup(F, vr)?;
            if var.causality != Causality::Output {
                return Err(self.fail(F, format_args!("{} is {}, not an output", var.name, causality_text(var.causality))));
            }
            if !(1..=MAX_OUTPUT_DERIVATIVE_ORDER).contains(&order) {
                return Err(self.fail(F, format_args!("derivative order {order} of {} refused: orders 1 to {MAX_OUTPUT_DERIVATIVE_ORDER} are provided", var.name)));
            }
            let (u, ud) = self.road_now();
            let mask = self.mask;
            let truck = self.truck.as_mut().expect("settled");
            let order = order as u32;
            let fd = |truck: &mut Truck| {
                let d = truck.force_derivatives_in_mode(&self.x, mask, &u, &ud, order);
                std::array::from_fn::<f64, 4, _>(|i| if drive::in_contact(mask, i) { d[i] } else { 0.0 })
            };
            *out = match var.slot {
                Slot::Force(i) => fd(truck)[i],
                Slot::ForceTotal => fd(truck).iter().sum(),
                Slot::Road(i) => ud[i],
                Slot::Contact(_) => 0.0,
                Slot::Position(_) => {
                    if order == 1 {
                        self.params.Vx
                    } else {
                        0.0
                    }
                }
                Slot::Coord(j) => {
                    if order == 1 {
                        self.x[NQ + j]
                    } else {
                        truck.derivative_in_mode(&self.x, mask, &u, &ud)[NQ + j]
                    }
                }
                _ => unreachable!("every output slot is listed"),
            };
        }
        Ok(Status::Ok)
    }

    // ----- stepping ------------------------------------------------------------------------

    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        guard(self.do_step_inner(t, h))
    }

    fn do_step_inner(&mut self, t: f64, h: f64) -> Outcome {
        const F: &str = "fmi2DoStep";
        self.check(F, MASK_DO_STEP)?;
        if !(h > 0.0 && h.is_finite()) {
            return Err(self.fail(F, format_args!("communicationStepSize = {h} refused: must be > 0 and finite")));
        }
        // Masters that accumulate t += h and those that compute t = t0 + n·h differ by
        // rounding; that is accepted. A real mismatch (a skipped or repeated step without
        // fmi2SetFMUstate) is refused.
        let tol = 1e-6 * h + 16.0 * f64::EPSILON * t.abs().max(self.time.abs()).max(1.0);
        if t != self.time && !(t.is_finite() && (t - self.time).abs() <= tol) {
            return Err(self.fail(F, format_args!("currentCommunicationPoint = {t} s does not match the FMU time {} s", self.time)));
        }
        let end = t + h;
        if let Some(stop) = self.stop_time {
            if end > stop + tol {
                return Err(self.fail(F, format_args!("a step to {end} s goes beyond stopTime = {stop} s")));
            }
        }
        if self.truck.is_none() || self.drive.is_none() {
            if let Err(e) = self.truck() {
                self.mode = Mode::Error;
                return Err(self.fail(F, format_args!("the model cannot be built: {e}")));
            }
        }
        let truck = self.truck.as_mut().expect("built above");
        let drive = self.drive.as_ref().expect("built above");
        let ramp = self.zdot != Vec4::zeros();
        // Fast path: no road to follow, all tyres down, no internal step needed.
        let mut slow = !(drive.profile.is_flat() && self.mask == FULL && (!drive.liftoff || h <= EVENT_DT));
        if !slow {
            let before = if drive.liftoff { Some(self.x) } else { None };
            let result = if ramp { truck.step(&mut self.x, &self.z, &self.zdot, h) } else { truck.step_held(&mut self.x, &self.z, h) };
            if let Err(e) = result {
                self.mode = Mode::Error;
                return Err(self.fail(F, format_args!("step from t = {t} s failed: {e}")));
            }
            if let Some(before) = before {
                let u = self.z + self.zdot * h;
                if (0..4).any(|i| truck.contact_force(&self.x, &u, &self.zdot, i) < 0.0) {
                    // A tyre leaves the road within this step: redo it with the event located.
                    self.x = before;
                    slow = true;
                }
            }
        }
        if slow {
            self.events.clear();
            let r = drive::advance(truck, drive, &mut self.x, &mut self.mask, t, h, &self.z, &self.zdot, &mut self.scratch, &mut self.events);
            if let Err(e) = r {
                self.mode = Mode::Error;
                return Err(self.fail(F, format_args!("step from t = {t} s failed: {e}")));
            }
            if !self.events.is_empty() && self.category_enabled("logEvents") {
                for ev in &self.events {
                    let what = if ev.lands { "lands" } else { "leaves the road" };
                    self.logger.log(Status::Ok, "logEvents", &format!("t = {:.6} s: axle group {} {what}", ev.time, ev.axle + 1));
                }
            }
        }
        if ramp {
            self.z += self.zdot * h;
        }
        self.time = end;
        Ok(Status::Ok)
    }

    pub fn cancel_step(&self) -> Status {
        self.fail("fmi2CancelStep", "no asynchronous step is in progress (fmi2DoStep always completes before it returns)")
    }

    pub fn get_status(&self, func: &str, kind: i32) -> (Status, Option<StatusValue>) {
        use super::ffi::{fmi2LastSuccessfulTime, fmi2Terminated};
        if let Err(s) = self.check(func, MASK_STATUS) {
            return (s, None);
        }
        match (func, kind) {
            ("fmi2GetRealStatus", k) if k == fmi2LastSuccessfulTime => (Status::Ok, Some(StatusValue::Real(self.time))),
            ("fmi2GetBooleanStatus", k) if k == fmi2Terminated => (Status::Ok, Some(StatusValue::Boolean(false))),
            _ => {
                self.log(Status::Discard, "logStatusDiscard", &format!("{func}: status kind {kind} is not available (doStep is synchronous)"));
                (Status::Discard, None)
            }
        }
    }

    // ----- FMU state -----------------------------------------------------------------------

    fn snapshot(&self) -> Snapshot {
        Snapshot {
            mode: self.mode,
            params: self.params.clone(),
            settings: self.settings.clone(),
            mask: self.mask,
            x: self.x.into(),
            z: self.z.into(),
            zdot: self.zdot.into(),
            start_time: self.start_time,
            time: self.time,
            stop_time: self.stop_time,
        }
    }

    fn restore(&mut self, s: &Snapshot) {
        if self.truck.as_ref().is_some_and(|t| *t.params() != s.params) || self.settings != s.settings {
            self.truck = None;
        }
        if self.start_time != s.start_time || self.stop_time != s.stop_time {
            self.drive = None;
        }
        self.settings = s.settings.clone();
        self.mask = s.mask;
        self.params = s.params.clone();
        self.mode = s.mode;
        self.x = Vec20::from(s.x);
        self.z = Vec4::from(s.z);
        self.zdot = Vec4::from(s.zdot);
        self.start_time = s.start_time;
        self.time = s.time;
        self.stop_time = s.stop_time;
        // A state taken before initialization holds no settled vehicle yet.
        self.at_rest_pending = matches!(s.mode, Mode::Instantiated | Mode::InitializationMode);
    }

    fn known_state(&self, func: &str, key: usize) -> Result<&Snapshot, Status> {
        self.states.get(&key).map(|b| &**b).ok_or_else(|| self.fail(func, format_args!("FMU state {key:#x} was not created by this instance or was already freed")))
    }

    fn insert_state(&mut self, func: &str, s: Snapshot, into: Option<usize>) -> Result<usize, Status> {
        match into {
            Some(key) => match self.states.get_mut(&key) {
                Some(slot) => {
                    **slot = s;
                    Ok(key)
                }
                None => Err(self.fail(func, format_args!("FMU state {key:#x} was not created by this instance or was already freed"))),
            },
            None => {
                let b = Box::new(s);
                let key = &*b as *const Snapshot as usize;
                self.states.insert(key, b);
                Ok(key)
            }
        }
    }

    /// fmi2GetFMUstate: a new state, or `into` (a state of ours) overwritten.
    pub fn get_fmu_state(&mut self, into: Option<usize>) -> Result<usize, Status> {
        const F: &str = "fmi2GetFMUstate";
        self.check(F, MASK_FMU_STATE)?;
        let s = self.snapshot();
        self.insert_state(F, s, into)
    }

    pub fn set_fmu_state(&mut self, key: usize) -> Status {
        const F: &str = "fmi2SetFMUstate";
        if let Err(s) = self.check(F, MASK_FMU_STATE) {
            return s;
        }
        match self.known_state(F, key) {
            Ok(s) => {
                let s = s.clone();
                self.restore(&s);
                Status::Ok
            }
            Err(st) => st,
        }
    }

    pub fn free_fmu_state(&mut self, key: usize) -> Status {
        const F: &str = "fmi2FreeFMUstate";
        if let Err(s) = self.check(F, MASK_FMU_STATE) {
            return s;
        }
        match self.states.remove(&key) {
            Some(_) => Status::Ok,
            None => self.fail(F, format_args!("FMU state {key:#x} was not created by this instance or was already freed")),
        }
    }

    pub fn serialized_size(&self, key: usize) -> Result<usize, Status> {
        const F: &str = "fmi2SerializedFMUstateSize";
        self.check(F, MASK_FMU_STATE)?;
        Ok(self.known_state(F, key)?.serialized_len())
    }

    pub fn serialize(&self, key: usize, out: &mut [u8]) -> Status {
        const F: &str = "fmi2SerializeFMUstate";
        if let Err(s) = self.check(F, MASK_FMU_STATE) {
            return s;
        }
        match self.known_state(F, key) {
            Ok(s) => {
                let n = s.serialized_len();
                if out.len() < n {
                    return self.fail(F, format_args!("buffer of {} bytes is smaller than the {n} bytes of fmi2SerializedFMUstateSize", out.len()));
                }
                out[..n].copy_from_slice(&s.to_bytes());
                Status::Ok
            }
            Err(st) => st,
        }
    }

    pub fn deserialize(&mut self, bytes: &[u8], into: Option<usize>) -> Result<usize, Status> {
        const F: &str = "fmi2DeSerializeFMUstate";
        self.check(F, MASK_FMU_STATE)?;
        let s = Snapshot::from_bytes(bytes).map_err(|e| self.fail(F, e))?;
        self.insert_state(F, s, into)
    }
}

fn causality_text(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "a parameter",
        Causality::CalculatedParameter => "a calculated parameter",
        Causality::Input => "an input",
        Causality::Output => "an output",
    }
}

fn guard(r: Outcome) -> Status {
    r.unwrap_or_else(|s| s)
}

/// Test helpers for the safe layer.
#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::variables::by_name;

    fn vr(name: &str) -> u32 {
        by_name(name).unwrap().vr
    }

    fn ready() -> Instance {
        let mut i = Instance::instantiate(Some("t"), true, Some(variables::guid()), Some("file:///tmp/x%20y"), Logger::silent(), false).unwrap();
        assert_eq!(i.setup_experiment(None, 0.0, Some(10.0)), Status::Ok);
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        i
    }

    #[test]
    fn instantiate_checks_arguments() {
        let g = variables::guid();
        assert!(Instance::instantiate(None, true, Some(g), None, Logger::silent(), false).is_none());
        assert!(Instance::instantiate(Some("a"), false, Some(g), None, Logger::silent(), false).is_none());
        assert!(Instance::instantiate(Some("a"), true, Some("{wrong}"), None, Logger::silent(), false).is_none());
        let i = Instance::instantiate(Some("a"), true, Some(g), Some("file:///tmp/x%20y"), Logger::silent(), false).unwrap();
        assert_eq!(i.resource_dir().unwrap(), &PathBuf::from("/tmp/x y"));
    }

    #[test]
    fn call_sequence_is_enforced() {
        let mut i = Instance::instantiate(Some("t"), true, Some(variables::guid()), None, Logger::silent(), false).unwrap();
        assert_eq!(i.do_step(0.0, 1e-3), Status::Error);
        assert_eq!(i.exit_initialization_mode(), Status::Error);
        let mut v = [0.0];
        assert_eq!(i.get_real(&[vr("F1")], &mut v), Status::Error);
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        assert_eq!(i.setup_experiment(None, 0.0, None), Status::Error);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        assert_eq!(i.do_step(0.0, 1e-3), Status::Ok);
        assert_eq!(i.terminate(), Status::Ok);
        assert_eq!(i.do_step(1e-3, 1e-3), Status::Error);
        assert_eq!(i.reset(), Status::Ok);
        assert_eq!(i.mode(), Mode::Instantiated);
    }

    #[test]
    fn refused_sets_change_nothing() {
        let mut i = ready();
        let (z1, f1, csf) = (vr("z1"), vr("F1"), vr("Csf"));
        assert_eq!(i.set_real(&[z1, z1], &[0.01, f64::NAN]), Status::Error);
        let mut v = [0.0];
        i.get_real(&[z1], &mut v);
        assert_eq!(v[0], 0.0);
        assert_eq!(i.set_real(&[csf], &[1.0]), Status::Error, "fixed parameter after initialization");
        assert_eq!(i.set_real(&[f1], &[1.0]), Status::Error, "outputs cannot be set");
        assert_eq!(i.set_real(&[99_999], &[1.0]), Status::Error);
        assert_eq!(i.do_step(0.0, 0.0), Status::Error);
        assert_eq!(i.do_step(0.0, -1e-3), Status::Error);
        assert_eq!(i.do_step(0.5, 1e-3), Status::Error, "communication point mismatch");
        assert_eq!(i.do_step(1e-13, 1e-3), Status::Ok, "rounding is accepted");
        assert_eq!(i.mode(), Mode::StepComplete);
    }

    #[test]
    fn parameters_are_checked_when_set_and_when_initializing() {
        let mut i = Instance::instantiate(Some("t"), true, Some(variables::guid()), None, Logger::silent(), false).unwrap();
        assert_eq!(i.set_real(&[vr("m_uf")], &[-5.0]), Status::Error);
        assert_eq!(i.set_real(&[vr("load_fraction")], &[2.0]), Status::Error);
        assert_eq!(i.set_real(&[vr("s2")], &[30.0]), Status::Ok, "valid alone");
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        assert_eq!(i.exit_initialization_mode(), Status::Error, "s2 > s3 is refused at initialization");
        assert_eq!(i.set_real(&[vr("s2")], &[6.835]), Status::Ok);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
    }

    #[test]
    fn state_round_trip_is_bit_identical() {
        let mut i = ready();
        let z = [vr("z1"), vr("z2")];
        let f = [vr("F1"), vr("F2"), vr("F3"), vr("F4")];
        i.set_real(&z, &[0.01, 0.02]);
        for k in 0..10 {
            assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), Status::Ok);
        }
        let s = i.get_fmu_state(None).unwrap();
        let mut a = [[0.0; 4]; 50];
        for (k, out) in a.iter_mut().enumerate() {
            i.do_step(0.01 + k as f64 * 1e-3, 1e-3);
            i.get_real(&f, out);
        }
        assert_eq!(i.set_fmu_state(s), Status::Ok);
        let mut bytes = vec![0u8; i.serialized_size(s).unwrap()];
        assert_eq!(i.serialize(s, &mut bytes), Status::Ok);
        let s2 = i.deserialize(&bytes, None).unwrap();
        for round in [s, s2] {
            assert_eq!(i.set_fmu_state(round), Status::Ok);
            for (k, expect) in a.iter().enumerate() {
                let mut out = [0.0; 4];
                assert_eq!(i.do_step(0.01 + k as f64 * 1e-3, 1e-3), Status::Ok);
                i.get_real(&f, &mut out);
                assert_eq!(out.map(f64::to_bits), expect.map(f64::to_bits));
            }
        }
        bytes[40] ^= 1;
        assert!(i.deserialize(&bytes, None).is_err());
        assert_eq!(i.free_fmu_state(s), Status::Ok);
        assert_eq!(i.free_fmu_state(s), Status::Error, "double free is refused");
        assert_eq!(i.set_fmu_state(12345), Status::Error);
    }
}
