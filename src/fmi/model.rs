//! The narrow interface between the generic FMI layer and a model (compare Reference-FMUs'
//! `model.h`: start values, calculate values, get/set, derivatives, event indicators, event
//! update), and the context object that carries time, the call-sequence state and logging.
//!
//! The layer checks everything that the model description decides (value references, types,
//! causality and variability against the current state, array sizes, the call sequence); the
//! model checks values and does the physics.

use std::path::PathBuf;
use std::sync::OnceLock;

use super::logger::{Logger, CATEGORIES};
use super::variables::{
    fingerprint, guid_from, Causality, UnitDef, Unknown, VarType, Variability, Variable,
};
use super::{Interface, Mode, Standard, Status};

/// Why a model refused or failed a call. `fatal` moves the instance to the Error state (the
/// model's state can no longer be trusted); otherwise the call had no effect.
#[derive(Clone, Debug, PartialEq)]
pub struct Fault {
    pub message: String,
    pub fatal: bool,
}

impl Fault {
    /// A refused call: nothing changed.
    pub fn refuse(message: impl Into<String>) -> Self {
        Fault {
            message: message.into(),
            fatal: false,
        }
    }
    /// A failure of the model: the instance goes to the Error state.
    pub fn fail(message: impl Into<String>) -> Self {
        Fault {
            message: message.into(),
            fatal: true,
        }
    }
}

pub type ModelResult<T = ()> = Result<T, Fault>;

/// What the layer owns and a model may read: interface type, call-sequence state, time,
/// experiment, resources, logging.
pub struct Env {
    pub standard: &'static Standard,
    /// FMI 3.0 Co-Simulation instantiated with eventModeUsed.
    pub event_mode_used: bool,
    pub interface: Interface,
    pub mode: Mode,
    pub instance_name: String,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// The current time: the communication point (CS) or the time of fmi2SetTime (ME).
    pub time: f64,
    pub resource_dir: Option<PathBuf>,
    pub(crate) logger: Logger,
    pub(crate) logging_on: bool,
    /// Enabled categories, bit k for CATEGORIES[k].
    pub(crate) categories: u32,
}

impl Env {
    pub fn new(
        standard: &'static Standard,
        interface: Interface,
        instance_name: &str,
        logger: Logger,
        logging_on: bool,
    ) -> Self {
        Env {
            standard,
            event_mode_used: false,
            interface,
            mode: Mode::Instantiated,
            instance_name: instance_name.to_string(),
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            resource_dir: None,
            logger,
            logging_on,
            categories: u32::MAX,
        }
    }

    pub fn category_enabled(&self, category: &str) -> bool {
        let k = CATEGORIES.iter().position(|(c, _)| *c == category);
        let all = CATEGORIES
            .iter()
            .position(|(c, _)| *c == "logAll")
            .expect("logAll is declared");
        self.logging_on
            && (k.is_some_and(|k| self.categories & (1 << k) != 0)
                || self.categories & (1 << all) != 0)
    }

    /// Logs `msg` if its category is enabled; errors are always reported, since they explain a
    /// refusal the user must act on.
    pub fn log(&self, status: Status, category: &str, msg: &str) {
        if status >= Status::Error || self.category_enabled(category) {
            self.logger.log(status, category, msg);
        }
    }

    /// An event worth logging (category logEvents); the text is only made when it is enabled.
    pub fn event(&self, msg: impl FnOnce() -> String) {
        if self.category_enabled("logEvents") {
            self.logger.log(Status::Ok, "logEvents", &msg());
        }
    }

    pub fn warn(&self, msg: &str) {
        self.log(Status::Warning, "logStatusWarning", msg);
    }

    /// Before fmi2ExitInitializationMode.
    pub fn before_start(&self) -> bool {
        self.mode.before_start()
    }
}

/// fmi2EventInfo, in safe form.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: bool,
    pub terminate_simulation: bool,
    pub nominals_changed: bool,
    pub values_changed: bool,
    pub next_event_time: Option<f64>,
}

/// Capabilities declared in the model description; each must be backed by code.
#[derive(Clone, Debug)]
pub struct Capabilities {
    pub max_output_derivative_order: i32,
    pub can_interpolate_inputs: bool,
    pub provides_directional_derivative: bool,
    /// Model Exchange: the model takes the solver's steps as they come (no step-size need).
    pub completed_integrator_step_not_needed: bool,
}

/// Everything static about a model: identity, variables, structure, capabilities.
pub struct ModelInfo {
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub version: &'static str,
    /// 8 bytes that open a serialized FMU state of this model.
    pub state_magic: [u8; 8],
    /// Version of the model's state payload; part of the fingerprint.
    pub state_format: u32,
    pub variables: Vec<Variable>,
    pub units: &'static [UnitDef],
    /// Continuous states, in state-vector order, and their derivatives (same order).
    pub states: Vec<u32>,
    pub derivatives: Vec<u32>,
    pub n_event_indicators: usize,
    /// Name and description of each event indicator: FMI 3.0 declares them as variables
    /// (value references after the table's, see [`ModelInfo::fmi3_event_indicator_vr`]).
    pub event_indicators: Vec<(String, String)>,
    pub outputs: Vec<Unknown>,
    pub derivative_dependencies: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
    /// start, stop, step of DefaultExperiment.
    pub default_experiment: (f64, f64, f64),
    pub capabilities: Capabilities,
    pub fingerprint: [u64; 2],
    pub guid: String,
    /// Per value reference: its type and the states in which it can be set (0: never); a
    /// compact copy of the table for the checks on every get and set.
    pub(crate) access: Vec<(VarType, u8)>,
    /// Per value reference: its index in `states`, if it is a continuous state.
    pub(crate) state_index: Vec<Option<usize>>,
}

impl ModelInfo {
    /// Completes the static description: fingerprint, GUID and the access tables the layer
    /// checks calls against. The arguments in the groups they come in: who the model is
    /// (identifier, description, version), how its FMU states are tagged (8 magic bytes, the
    /// payload's format version), its table (variables, units), its event indicators, its
    /// ModelStructure (outputs, derivatives, initial unknowns), the default experiment and
    /// its capabilities.
    pub fn new(
        (model_identifier, description, version): (&'static str, &'static str, &'static str),
        (state_magic, state_format): ([u8; 8], u32),
        (variables, units): (Vec<Variable>, &'static [UnitDef]),
        n_event_indicators: usize,
        (outputs, derivative_dependencies, initial_unknowns): (
            Vec<Unknown>,
            Vec<Unknown>,
            Vec<Unknown>,
        ),
        default_experiment: (f64, f64, f64),
        capabilities: Capabilities,
    ) -> Self {
        let derivatives: Vec<u32> = variables
            .iter()
            .filter(|v| v.derivative_of.is_some())
            .map(|v| v.vr)
            .collect();
        let states: Vec<u32> = derivatives
            .iter()
            .map(|&d| variables[d as usize].derivative_of.expect("filtered"))
            .collect();
        let tag = format!("{model_identifier} {version} state-format {state_format}");
        let fp = fingerprint(&tag, &variables);
        let access = variables
            .iter()
            .map(|v| {
                let before = Mode::Instantiated as u8 | Mode::InitializationMode as u8;
                let settable = match (v.causality, v.variability) {
                    (Causality::Parameter, Variability::Fixed) => before,
                    (Causality::Parameter, _) => {
                        before | Mode::EventMode as u8 | Mode::StepComplete as u8
                    }
                    (Causality::Input, Variability::Continuous) => {
                        before
                            | Mode::EventMode as u8
                            | Mode::ContinuousTimeMode as u8
                            | Mode::StepComplete as u8
                    }
                    (Causality::Input, _) => {
                        before | Mode::EventMode as u8 | Mode::StepComplete as u8
                    }
                    _ => 0,
                };
                (v.ty, settable)
            })
            .collect();
        let mut state_index = vec![None; variables.len()];
        for (k, &s) in states.iter().enumerate() {
            state_index[s as usize] = Some(k);
        }
        ModelInfo {
            model_identifier,
            description,
            version,
            state_magic,
            state_format,
            variables,
            units,
            states,
            derivatives,
            n_event_indicators,
            event_indicators: (1..=n_event_indicators)
                .map(|k| {
                    (
                        format!("event_indicator{k}"),
                        format!("Event indicator {k}: a state event where it changes sign"),
                    )
                })
                .collect(),
            outputs,
            derivative_dependencies,
            initial_unknowns,
            default_experiment,
            capabilities,
            fingerprint: fp,
            guid: guid_from(fp),
            access,
            state_index,
        }
    }

    /// The description's `generationTool`: the product and its version (one version for the
    /// product: Cargo.toml's, which the models pass as `version`).
    pub fn generation_tool(&self) -> String {
        format!("TimberTruck {}", self.version)
    }

    pub fn variable(&self, vr: u32) -> Option<&Variable> {
        self.variables.get(vr as usize)
    }

    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    pub fn n_states(&self) -> usize {
        self.states.len()
    }

    /// Names and describes the event indicators (FMI 3.0 variables); they do not enter the
    /// FMI 2.0 description or the GUID.
    pub fn with_event_indicators(mut self, names: Vec<(String, String)>) -> Self {
        assert_eq!(
            names.len(),
            self.n_event_indicators,
            "one name per event indicator"
        );
        self.event_indicators = names;
        self
    }

    /// FMI 3.0's independent variable, time: the value reference after the table's.
    pub fn fmi3_time_vr(&self) -> u32 {
        self.variables.len() as u32
    }

    /// FMI 3.0's event indicator k (0-based) as a variable: after time.
    pub fn fmi3_event_indicator_vr(&self, k: usize) -> u32 {
        self.variables.len() as u32 + 1 + k as u32
    }
}

/// A model behind the generic layer. Value references passed in have been checked against
/// the model description (they exist, have the right type, may be read or set now); the model
/// checks values. Every method that changes the model must change nothing when it refuses.
pub trait Model: Sized {
    /// What a saved FMU state holds of the model.
    type Snapshot: Clone;

    fn info() -> &'static ModelInfo;

    /// A new model with the start values (fmi2Instantiate, fmi2Reset).
    fn new(env: &Env) -> Self;

    /// fmi2SetupExperiment was called (start and stop are in `env`).
    fn setup_experiment(&mut self, _env: &Env, _tolerance: Option<f64>) {}

    /// fmi2ExitInitializationMode: compute everything that follows from the parameters and
    /// the start values (Reference-FMUs' calculateValues) and fix the start state.
    fn exit_initialization(&mut self, env: &Env) -> ModelResult;

    fn get_real(&mut self, env: &Env, vrs: &[u32], out: &mut [f64]) -> ModelResult;
    fn set_real(&mut self, env: &Env, vrs: &[u32], values: &[f64]) -> ModelResult;
    // A model without variables of a type keeps these defaults: the layer's type check refuses
    // such calls before they reach the model.
    fn get_integer(&mut self, _env: &Env, _vrs: &[u32], _out: &mut [i32]) -> ModelResult {
        Err(Fault::refuse("the model has no Integer variables"))
    }
    fn set_integer(&mut self, _env: &Env, _vrs: &[u32], _values: &[i32]) -> ModelResult {
        Err(Fault::refuse("the model has no settable Integer variables"))
    }
    fn get_boolean(&mut self, _env: &Env, _vrs: &[u32], _out: &mut [bool]) -> ModelResult {
        Err(Fault::refuse("the model has no Boolean variables"))
    }
    fn set_boolean(&mut self, _env: &Env, _vrs: &[u32], _values: &[bool]) -> ModelResult {
        Err(Fault::refuse("the model has no settable Boolean variables"))
    }
    fn get_string(&mut self, _env: &Env, _vrs: &[u32]) -> ModelResult<Vec<String>> {
        Err(Fault::refuse("the model has no String variables"))
    }
    fn set_string(&mut self, _env: &Env, _vrs: &[u32], _values: &[&str]) -> ModelResult {
        Err(Fault::refuse("the model has no settable String variables"))
    }

    // ----- Co-Simulation -------------------------------------------------------------------

    /// Advances from `env.time` (= t) by h; the layer has checked t, h and the stop time.
    fn do_step(&mut self, env: &Env, h: f64) -> ModelResult;
    /// Whether the last step met a state event, handled inside it (FMI 3.0 Co-Simulation in
    /// Event Mode reports it as eventHandlingNeeded).
    fn step_had_events(&self) -> bool {
        false
    }
    /// Input derivatives of the given orders (checked: inputs, 1 ≤ order ≤ the capability; a
    /// model that does not interpolate inputs keeps the default, which the layer never calls).
    fn set_input_derivatives(
        &mut self,
        _env: &Env,
        _vrs: &[u32],
        _orders: &[i32],
        _values: &[f64],
    ) -> ModelResult {
        Err(Fault::refuse("input derivatives are not provided"))
    }
    fn get_output_derivatives(
        &mut self,
        _env: &Env,
        _vrs: &[u32],
        _orders: &[i32],
        _out: &mut [f64],
    ) -> ModelResult {
        Err(Fault::refuse("output derivatives are not provided"))
    }

    // ----- Model Exchange ------------------------------------------------------------------

    fn get_continuous_states(&mut self, env: &Env, out: &mut [f64]) -> ModelResult;
    fn set_continuous_states(&mut self, env: &Env, x: &[f64]) -> ModelResult;
    fn get_derivatives(&mut self, env: &Env, out: &mut [f64]) -> ModelResult;
    fn get_event_indicators(&mut self, env: &Env, out: &mut [f64]) -> ModelResult;
    /// fmi2NewDiscreteStates: handle the event at `env.time`, say when the next time event is.
    fn event_update(&mut self, env: &Env) -> ModelResult<EventInfo>;
    /// fmi2CompletedIntegratorStep: the importer accepted the state at `env.time` (a model
    /// that samples its trajectory does it here; declare completedIntegratorStepNotNeeded
    /// false then).
    fn completed_integrator_step(&mut self, _env: &Env) {}

    // ----- both ----------------------------------------------------------------------------

    /// `out = J·seed` with J = ∂unknowns/∂knowns at the current point (unknowns: outputs and
    /// state derivatives; knowns: inputs and, in ME, states).
    fn directional_derivative(
        &mut self,
        _env: &Env,
        _unknowns: &[u32],
        _knowns: &[u32],
        _seed: &[f64],
        _out: &mut [f64],
    ) -> ModelResult {
        Err(Fault::refuse("directional derivatives are not provided"))
    }

    fn snapshot(&self) -> Self::Snapshot;
    fn restore(&mut self, env: &Env, s: &Self::Snapshot);
    fn encode(s: &Self::Snapshot, out: &mut Vec<u8>);
    fn decode(bytes: &[u8]) -> Result<Self::Snapshot, String>;
}

/// A lazily built, process-wide [`ModelInfo`].
pub fn info_once(
    cell: &'static OnceLock<ModelInfo>,
    build: fn() -> ModelInfo,
) -> &'static ModelInfo {
    cell.get_or_init(build)
}
