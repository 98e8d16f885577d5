//! One FMU instance, generic over the model: the call table (one mask of allowed states per
//! function, as in the standard's state tables and modelica/Reference-FMUs), logging, the
//! life cycle and FMU states. The get/set, Co-Simulation and Model Exchange calls are in
//! [`super::getset`], [`super::cosim`] and [`super::me`].
//!
//! A refused call has no effect: the instance stays usable where the standard lets the
//! importer go on. Only a failure of the model itself (a non-finite state, a model that cannot
//! be built at a step) moves the instance to the Error state.

use std::ffi::CString;
use std::fmt::Display;

use super::fmu_state::{Snapshot, Store};
use super::logger::{Logger, CATEGORIES};
use super::model::{Env, Fault, Model};
use super::{Interface, Mode, Standard, Status};

const INSTANTIATED: u8 = Mode::Instantiated as u8;
const INIT: u8 = Mode::InitializationMode as u8;
const EVENT: u8 = Mode::EventMode as u8;
const CONT: u8 = Mode::ContinuousTimeMode as u8;
const STEP_COMPLETE: u8 = Mode::StepComplete as u8;
const STEP_FAILED: u8 = Mode::StepFailed as u8;
const TERMINATED: u8 = Mode::Terminated as u8;
const ERROR: u8 = Mode::Error as u8;
const ANY: u8 = u8::MAX;

/// Which interface type a call belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum For {
    Both,
    ModelExchange,
    CoSimulation,
}

/// Every function that depends on the instance's state, by its FMI 2.0 name (FMI 3.0's
/// counterparts share the rules: [`Standard::call_name`]), with the states it is allowed in
/// (FMI 2.0 sections 3.2.3 and 4.2.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetEventIndicators,
    GetContinuousStates,
    GetDerivatives,
    GetNominalsOfContinuousStates,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

impl Call {
    /// (allowed states, interface type): the one table the checks read. The functions' names
    /// are each standard's ([`Standard::call_name`]).
    pub const fn rule(self) -> (u8, For) {
        const GET: u8 = INIT | EVENT | CONT | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;
        const SET: u8 = INSTANTIATED | INIT | EVENT | CONT | STEP_COMPLETE;
        const ME_READ: u8 = INIT | EVENT | CONT | TERMINATED | ERROR;
        const STATUS: u8 = STEP_COMPLETE | STEP_FAILED | TERMINATED;
        use Call::*;
        match self {
            SetDebugLogging => (ANY, For::Both),
            SetupExperiment => (INSTANTIATED, For::Both),
            EnterInitializationMode => (INSTANTIATED, For::Both),
            ExitInitializationMode => (INIT, For::Both),
            Terminate => (EVENT | CONT | STEP_COMPLETE | STEP_FAILED, For::Both),
            GetReal => (GET, For::Both),
            GetInteger => (GET, For::Both),
            GetBoolean => (GET, For::Both),
            GetString => (GET, For::Both),
            SetReal => (SET, For::Both),
            SetInteger => (SET, For::Both),
            SetBoolean => (SET, For::Both),
            SetString => (SET, For::Both),
            GetFMUstate => (ANY, For::Both),
            SetFMUstate => (ANY, For::Both),
            FreeFMUstate => (ANY, For::Both),
            SerializedFMUstateSize => (ANY, For::Both),
            SerializeFMUstate => (ANY, For::Both),
            DeSerializeFMUstate => (ANY, For::Both),
            GetDirectionalDerivative => (GET, For::Both),
            EnterEventMode => (EVENT | CONT, For::ModelExchange),
            NewDiscreteStates => (EVENT, For::ModelExchange),
            EnterContinuousTimeMode => (EVENT, For::ModelExchange),
            CompletedIntegratorStep => (CONT, For::ModelExchange),
            SetTime => (EVENT | CONT, For::ModelExchange),
            SetContinuousStates => (CONT, For::ModelExchange),
            GetEventIndicators => (ME_READ, For::ModelExchange),
            GetContinuousStates => (ME_READ, For::ModelExchange),
            GetDerivatives => (ME_READ, For::ModelExchange),
            GetNominalsOfContinuousStates => (INSTANTIATED | ME_READ, For::ModelExchange),
            SetRealInputDerivatives => (INSTANTIATED | INIT | STEP_COMPLETE, For::CoSimulation),
            GetRealOutputDerivatives => (
                STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR,
                For::CoSimulation,
            ),
            DoStep => (STEP_COMPLETE, For::CoSimulation),
            // doStep always completes before it returns: there is never a step to cancel.
            CancelStep => (0, For::CoSimulation),
            GetStatus => (STATUS, For::CoSimulation),
            GetRealStatus => (STATUS, For::CoSimulation),
            GetIntegerStatus => (STATUS, For::CoSimulation),
            GetBooleanStatus => (STATUS, For::CoSimulation),
            GetStringStatus => (STATUS, For::CoSimulation),
        }
    }
}

pub(crate) fn mode_names(mask: u8, standard: &Standard) -> String {
    let names: Vec<_> = Mode::ALL
        .into_iter()
        .filter(|m| *m as u8 & mask != 0)
        .map(|m| m.name_in(standard))
        .collect();
    if names.is_empty() {
        "none".into()
    } else {
        names.join(", ")
    }
}

pub(crate) type Outcome = Result<Status, Status>;

pub(crate) fn done(r: Outcome) -> Status {
    r.unwrap_or_else(|s| s)
}

pub struct Instance<M: Model> {
    pub(crate) env: Env,
    pub(crate) model: M,
    pub(crate) states: Store<M>,
    /// Strings handed out by fmi2GetString, valid until the next call.
    pub(crate) strings: Vec<CString>,
    /// Model Exchange: inputs changed behind the importer's solver (see [`InputWatch`]).
    pub(crate) inputs: InputWatch,
}

/// Model Exchange: inputs that an importer changes behind its own solver. Some importers
/// (fmusim, fmpy) set continuous inputs only at their output points, after the solver has
/// already integrated past that point (CVODE in CV_NORMAL mode, interpolating back) with the
/// old inputs; they never re-evaluate the right-hand side with the new ones before going on
/// from the solver's internal time. The layer sees it — an input changed at a time behind the
/// latest right-hand side, and no right-hand side evaluated since — and asks for an event at
/// fmi2CompletedIntegratorStep, whose fmi2NewDiscreteStates reports
/// valuesOfContinuousStatesChanged so that the solver restarts with the new inputs. An importer
/// that sets inputs before each right-hand side (a Modelica tool) never meets the condition.
#[derive(Clone, Copy, Debug)]
pub struct InputWatch {
    /// Latest time of a right-hand side (fmi2GetDerivatives) since the last event, s.
    pub rhs_horizon: f64,
    /// An input changed value since the last right-hand side.
    pub changed_since_rhs: bool,
    /// An event was requested for it; the next event update restarts the solver.
    pub restart: bool,
}

impl Default for InputWatch {
    fn default() -> Self {
        InputWatch {
            rhs_horizon: f64::NEG_INFINITY,
            changed_since_rhs: false,
            restart: false,
        }
    }
}

/// What an instantiate call of either standard passes, checked by [`Instance::instantiate`].
pub struct Instantiation<'a> {
    pub standard: &'static Standard,
    pub interface: Interface,
    pub name: Option<&'a str>,
    /// fmi2's fmuGUID, fmi3's instantiationToken.
    pub token: Option<&'a str>,
    /// The resource folder, or the warning why there is none (each standard passes its own
    /// form: a file URI in FMI 2.0, a native path in FMI 3.0).
    pub resources: Result<Option<std::path::PathBuf>, String>,
    pub logger: Logger,
    pub logging_on: bool,
    /// FMI 3.0 Co-Simulation's eventModeUsed.
    pub event_mode_used: bool,
}

impl Instantiation<'_> {
    /// Logs a refusal of the instantiate call.
    pub fn refuse(&self, msg: impl Display) {
        let func = (self.standard.instantiate_name)(self.interface);
        self.logger
            .log(Status::Error, "logStatusError", &format!("{func}: {msg}"));
    }
}

impl<M: Model> Instance<M> {
    /// fmi2Instantiate, fmi3InstantiateModelExchange, fmi3InstantiateCoSimulation: checks the
    /// arguments, logs and refuses what is wrong.
    pub fn instantiate(a: Instantiation) -> Option<Instance<M>> {
        let info = M::info();
        let what = a.standard.token_name;
        let name = match a.name {
            Some(n) if !n.is_empty() => n.to_string(),
            _ => {
                a.refuse("instanceName is NULL or empty");
                return None;
            }
        };
        match a.token {
            Some(g) if g == info.guid => {}
            Some(g) => {
                a.refuse(format_args!(
                    "{what} '{g}' does not match this binary's '{}': modelDescription.xml and binary are from different builds",
                    info.guid
                ));
                return None;
            }
            None => {
                a.refuse(format_args!("{what} is NULL"));
                return None;
            }
        }
        let interface = a.interface;
        let mut env = Env::new(a.standard, interface, &name, a.logger, a.logging_on);
        env.event_mode_used = a.event_mode_used && interface == Interface::CoSimulation;
        match a.resources {
            Ok(p) => env.resource_dir = p,
            Err(warning) => env.warn(&warning),
        }
        let model = M::new(&env);
        let res = env
            .resource_dir
            .as_ref()
            .map(|p| p.display().to_string())
            .unwrap_or_else(|| "none".into());
        env.event(|| {
            format!(
                "instantiated '{name}' for {} (GUID {}), resources: {res}",
                interface.name(),
                info.guid
            )
        });
        Some(Instance {
            env,
            model,
            states: Store::default(),
            strings: Vec::new(),
            inputs: InputWatch::default(),
        })
    }

    pub fn name(&self) -> &str {
        &self.env.instance_name
    }
    /// Whether this instance can be in `mode`: its interface type's states, and Event Mode for
    /// an FMI 3.0 Co-Simulation instance with eventModeUsed.
    pub fn may_be_in(&self, mode: Mode) -> bool {
        mode.belongs_to(self.env.interface) || (mode == Mode::EventMode && self.env.event_mode_used)
    }

    /// A function's name in the standard this instance was created through (for messages).
    pub fn call_name(&self, call: Call) -> &'static str {
        (self.env.standard.call_name)(call)
    }
    pub fn mode(&self) -> Mode {
        self.env.mode
    }
    pub fn interface(&self) -> Interface {
        self.env.interface
    }
    pub fn time(&self) -> f64 {
        self.env.time
    }
    pub fn resource_dir(&self) -> Option<&std::path::PathBuf> {
        self.env.resource_dir.as_ref()
    }
    pub fn live_states(&self) -> usize {
        self.states.len()
    }
    pub fn model(&self) -> &M {
        &self.model
    }

    // ----- logging and checks --------------------------------------------------------------

    /// Logs an error of function `func` and returns the status to give back. Cold: keeping
    /// the formatting out of line keeps the per-step paths short.
    #[cold]
    #[inline(never)]
    pub fn fail(&self, func: &str, msg: impl Display) -> Status {
        self.env
            .log(Status::Error, "logStatusError", &format!("{func}: {msg}"));
        Status::Error
    }

    /// A model's fault: logged; a fatal one moves the instance to the Error state.
    #[cold]
    pub(crate) fn fault(&mut self, call: Call, f: Fault) -> Status {
        self.fault_as(self.call_name(call), f)
    }

    /// As [`Instance::fault`], logged under `name`.
    #[cold]
    pub(crate) fn fault_as(&mut self, name: &'static str, f: Fault) -> Status {
        if f.fatal {
            self.env.mode = Mode::Error;
        }
        self.fail(name, f.message)
    }

    /// Whether `call` is allowed now; logs why not.
    #[inline]
    pub(crate) fn check(&self, call: Call) -> Result<(), Status> {
        let (mask, interface) = call.rule();
        if self.env.mode as u8 & mask != 0 && Self::interface_ok(interface, self.env.interface) {
            Ok(())
        } else {
            // The function's name only for the message.
            Err(self.refuse_call(call, self.call_name(call)))
        }
    }

    /// As [`Instance::check`], for a function of the standard that shares `call`'s rules
    /// under its own `name` (FMI 3.0's fmi3GetAdjointDerivative, fmi3GetDirectionalDerivative's).
    pub(crate) fn check_as(&self, call: Call, name: &'static str) -> Result<(), Status> {
        let (mask, interface) = call.rule();
        if self.env.mode as u8 & mask != 0 && Self::interface_ok(interface, self.env.interface) {
            Ok(())
        } else {
            Err(self.refuse_call(call, name))
        }
    }

    #[inline]
    fn interface_ok(f: For, i: Interface) -> bool {
        match f {
            For::Both => true,
            For::ModelExchange => i == Interface::ModelExchange,
            For::CoSimulation => i == Interface::CoSimulation,
        }
    }

    #[cold]
    fn refuse_call(&self, call: Call, name: &'static str) -> Status {
        let (mask, f) = call.rule();
        if !Self::interface_ok(f, self.env.interface) {
            let other = if f == For::ModelExchange {
                "Model Exchange"
            } else {
                "Co-Simulation"
            };
            return self.fail(
                name,
                format_args!(
                    "is a {other} function; this instance was instantiated for {}",
                    self.env.interface.name()
                ),
            );
        }
        let standard = self.env.standard;
        self.fail(
            name,
            format_args!(
                "not allowed in state {} (allowed in: {})",
                self.env.mode.name_in(standard),
                mode_names(mask, standard)
            ),
        )
    }

    /// Called by the export layer when a panic was caught: nothing the instance holds can be
    /// trusted any more.
    pub fn on_panic(&mut self, func: &str, what: &str) {
        self.env.mode = Mode::Error;
        let p = self.env.standard.prefix;
        self.fail(func, format_args!("internal error ({what}); the instance is in the Error state, call {p}Reset or {p}FreeInstance"));
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[Option<&str>]) -> Status {
        if let Err(s) = self.check(Call::SetDebugLogging) {
            return s;
        }
        let mut bits = 0u32;
        for c in categories {
            match c.and_then(|c| CATEGORIES.iter().position(|(k, _)| *k == c)) {
                Some(k) => bits |= 1 << k,
                None => {
                    let known: Vec<_> = CATEGORIES.iter().map(|(c, _)| *c).collect();
                    return self.fail(
                        self.call_name(Call::SetDebugLogging),
                        format_args!(
                            "unknown log category {:?} (known: {})",
                            c.unwrap_or("NULL"),
                            known.join(", ")
                        ),
                    );
                }
            }
        }
        self.env.logging_on = on;
        self.env.categories = if categories.is_empty() {
            u32::MAX
        } else {
            bits
        };
        Status::Ok
    }

    // ----- life cycle ----------------------------------------------------------------------

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        const C: Call = Call::SetupExperiment;
        if let Err(s) = self.check(C) {
            return s;
        }
        if !start.is_finite() {
            return self.fail(
                self.call_name(C),
                format_args!("startTime = {start} must be finite"),
            );
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return self.fail(
                    self.call_name(C),
                    format_args!("stopTime = {stop} must be finite and >= startTime = {start}"),
                );
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return self.fail(
                    self.call_name(C),
                    format_args!("tolerance = {tol} must be finite and > 0"),
                );
            }
        }
        self.env.start_time = start;
        self.env.time = start;
        self.env.stop_time = stop;
        self.model.setup_experiment(&self.env, tolerance);
        Status::Ok
    }

    /// fmi3EnterInitializationMode: the experiment and Initialization Mode in one call (FMI
    /// 2.0 takes the experiment with fmi2SetupExperiment first).
    pub fn enter_initialization_with(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        let s = self.setup_experiment(tolerance, start, stop);
        if s >= Status::Error {
            return s;
        }
        self.enter_initialization_mode().max(s)
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        if let Err(s) = self.check(Call::EnterInitializationMode) {
            return s;
        }
        self.env.mode = Mode::InitializationMode;
        self.env.time = self.env.start_time;
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        const C: Call = Call::ExitInitializationMode;
        if let Err(s) = self.check(C) {
            return s;
        }
        if let Err(f) = self.model.exit_initialization(&self.env) {
            // The instance stays in Initialization Mode: the importer can fix the parameters.
            return self.fail(
                self.call_name(C),
                format_args!("the model cannot be initialized: {}", f.message),
            );
        }
        // Model Exchange and Co-Simulation with eventModeUsed go to Event Mode, Co-Simulation
        // without it to Step Mode (stepComplete).
        self.env.mode = match self.env.interface {
            Interface::ModelExchange => Mode::EventMode,
            Interface::CoSimulation if self.env.event_mode_used => Mode::EventMode,
            Interface::CoSimulation => Mode::StepComplete,
        };
        Status::Ok
    }

    pub fn terminate(&mut self) -> Status {
        if let Err(s) = self.check(Call::Terminate) {
            return s;
        }
        self.env.mode = Mode::Terminated;
        Status::Ok
    }

    /// fmi2Reset: back to the state after fmi2Instantiate, with start values. FMU states
    /// handed out stay valid.
    pub fn reset(&mut self) -> Status {
        self.env.mode = Mode::Instantiated;
        self.env.start_time = 0.0;
        self.env.time = 0.0;
        self.env.stop_time = None;
        self.model = M::new(&self.env);
        self.inputs = InputWatch::default();
        Status::Ok
    }

    // ----- FMU state -----------------------------------------------------------------------

    fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            mode: self.env.mode,
            start_time: self.env.start_time,
            time: self.env.time,
            stop_time: self.env.stop_time,
            model: self.model.snapshot(),
        }
    }

    fn unknown_state(&self, call: Call, key: usize) -> Status {
        self.fail(
            self.call_name(call),
            format_args!(
                "FMU state {key:#x} was not created by this instance or was already freed"
            ),
        )
    }

    /// fmi2GetFMUstate: a new state, or `into` (a state of ours) overwritten.
    pub fn get_fmu_state(&mut self, into: Option<usize>) -> Result<usize, Status> {
        const C: Call = Call::GetFMUstate;
        self.check(C)?;
        let s = self.snapshot();
        self.states
            .put(s, into)
            .ok_or_else(|| self.unknown_state(C, into.unwrap_or(0)))
    }

    pub fn set_fmu_state(&mut self, key: usize) -> Status {
        const C: Call = Call::SetFMUstate;
        if let Err(s) = self.check(C) {
            return s;
        }
        let Some(s) = self.states.get(key).cloned() else {
            return self.unknown_state(C, key);
        };
        if !self.may_be_in(s.mode) {
            return self.fail(self.call_name(C), format_args!("the state was saved in state {} of the other interface type; this instance is {}", s.mode.name_in(self.env.standard), self.env.interface.name()));
        }
        self.env.mode = s.mode;
        self.env.start_time = s.start_time;
        self.env.time = s.time;
        self.env.stop_time = s.stop_time;
        self.model.restore(&self.env, &s.model);
        Status::Ok
    }

    pub fn free_fmu_state(&mut self, key: usize) -> Status {
        const C: Call = Call::FreeFMUstate;
        if let Err(s) = self.check(C) {
            return s;
        }
        if self.states.remove(key) {
            Status::Ok
        } else {
            self.unknown_state(C, key)
        }
    }

    pub fn serialized_size(&self, key: usize) -> Result<usize, Status> {
        const C: Call = Call::SerializedFMUstateSize;
        self.check(C)?;
        self.states
            .get(key)
            .map(|s| s.to_bytes().len())
            .ok_or_else(|| self.unknown_state(C, key))
    }

    pub fn serialize(&self, key: usize, out: &mut [u8]) -> Status {
        const C: Call = Call::SerializeFMUstate;
        if let Err(s) = self.check(C) {
            return s;
        }
        let Some(s) = self.states.get(key) else {
            return self.unknown_state(C, key);
        };
        let bytes = s.to_bytes();
        if out.len() < bytes.len() {
            return self.fail(
                self.call_name(C),
                format_args!(
                    "buffer of {} bytes is smaller than the {} bytes of fmi2SerializedFMUstateSize",
                    out.len(),
                    bytes.len()
                ),
            );
        }
        out[..bytes.len()].copy_from_slice(&bytes);
        Status::Ok
    }

    pub fn deserialize(&mut self, bytes: &[u8], into: Option<usize>) -> Result<usize, Status> {
        const C: Call = Call::DeSerializeFMUstate;
        self.check(C)?;
        let s = Snapshot::<M>::from_bytes(bytes).map_err(|e| self.fail(self.call_name(C), e))?;
        self.states
            .put(s, into)
            .ok_or_else(|| self.unknown_state(C, into.unwrap_or(0)))
    }
}
