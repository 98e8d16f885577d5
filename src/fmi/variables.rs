//! Variable metadata of the model description, independent of any model. A model builds its
//! table of [`Variable`]s once; the value reference of a variable is its position in the
//! table, so the get/set code (which indexes the table), `modelDescription.xml` (written from
//! it) and the GUID (a hash of it) cannot disagree.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    /// Continuous states that are not outputs, and state derivatives.
    Local,
}

impl Causality {
    pub fn xml(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }

    /// "a parameter", "an input", …: for log messages.
    pub fn text(self) -> &'static str {
        match self {
            Causality::Parameter => "a parameter",
            Causality::CalculatedParameter => "a calculated parameter",
            Causality::Input => "an input",
            Causality::Output => "an output",
            Causality::Local => "a local variable",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl VarType {
    pub fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn xml(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// Not given (inputs).
    None,
    Exact,
    Calculated,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Initial,
    /// The start value, of the variable's type (see [`TableBuilder`]).
    pub start: Option<Start>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Nominal value (continuous states: the solver's error scale).
    pub nominal: Option<f64>,
    pub unit: &'static str,
    pub display_unit: Option<&'static str>,
    pub description: String,
    /// For a state derivative: the value reference of its state.
    pub derivative_of: Option<u32>,
}

impl Variable {
    /// A Real variable; the other attributes are set by the builder's callers.
    pub fn real(
        vr: u32,
        name: impl Into<String>,
        causality: Causality,
        variability: Variability,
        initial: Initial,
        unit: &'static str,
        description: impl Into<String>,
    ) -> Self {
        Variable {
            name: name.into(),
            vr,
            ty: VarType::Real,
            causality,
            variability,
            initial,
            start: None,
            min: None,
            max: None,
            nominal: None,
            unit,
            display_unit: None,
            description: description.into(),
            derivative_of: None,
        }
    }
}

/// A start value, of its variable's type.
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

impl Start {
    pub fn ty(&self) -> VarType {
        match self {
            Start::Real(_) => VarType::Real,
            Start::Integer(_) => VarType::Integer,
            Start::Boolean(_) => VarType::Boolean,
            Start::String(_) => VarType::String,
        }
    }

    /// The value as a number (Real, Integer, Boolean as 0/1), None for a String.
    pub fn number(&self) -> Option<f64> {
        match *self {
            Start::Real(x) => Some(x),
            Start::Integer(i) => Some(i as f64),
            Start::Boolean(b) => Some(b as i32 as f64),
            Start::String(_) => None,
        }
    }

    /// What the fingerprint hashes: the bits of the number (a String: of its hash), so that a
    /// numeric start keeps the GUID it had when starts were all f64.
    fn bits(&self) -> u64 {
        match self {
            Start::String("") => 0,
            Start::String(s) => fnv1a(0xcbf2_9ce4_8422_2325, s.as_bytes()),
            x => x.number().expect("numeric").to_bits(),
        }
    }
}

impl std::fmt::Display for Start {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Start::Real(x) => write!(f, "{x}"),
            Start::Integer(i) => write!(f, "{i}"),
            Start::Boolean(b) => write!(f, "{b}"),
            Start::String(s) => write!(f, "{s:?}"),
        }
    }
}

/// A model's variable table under construction. The value reference of a variable is its
/// position; beside each variable the builder keeps the model's `S` (where its value lives),
/// so that the table, the value references and the model's get/set code cannot drift apart.
/// One method per type, with a start value of that type.
pub struct TableBuilder<S> {
    vars: Vec<Variable>,
    slots: Vec<S>,
    display_for: fn(&str) -> Option<&'static str>,
}

/// What a variable is for: its causality, variability and initial attribute, which the
/// builder's calls take together.
pub type Role = (Causality, Variability, Initial);

impl<S> TableBuilder<S> {
    /// `display_for`: the display unit of a unit, if any.
    pub fn new(display_for: fn(&str) -> Option<&'static str>) -> Self {
        TableBuilder {
            vars: Vec::new(),
            slots: Vec::new(),
            display_for,
        }
    }

    fn push(
        &mut self,
        (ty, unit): (VarType, &'static str),
        name: String,
        (causality, variability, initial): Role,
        start: Option<Start>,
        description: String,
        slot: S,
    ) -> &mut Variable {
        let mut v = Variable::real(
            self.vars.len() as u32,
            name,
            causality,
            variability,
            initial,
            unit,
            description,
        );
        v.ty = ty;
        v.start = start;
        if ty == VarType::Real {
            v.display_unit = (self.display_for)(unit);
        }
        self.vars.push(v);
        self.slots.push(slot);
        self.vars.last_mut().expect("just pushed")
    }

    pub fn real(
        &mut self,
        name: impl Into<String>,
        role: Role,
        start: Option<f64>,
        unit: &'static str,
        desc: impl Into<String>,
        slot: S,
    ) -> &mut Variable {
        self.push(
            (VarType::Real, unit),
            name.into(),
            role,
            start.map(Start::Real),
            desc.into(),
            slot,
        )
    }

    pub fn integer(
        &mut self,
        name: impl Into<String>,
        role: Role,
        start: Option<i32>,
        desc: impl Into<String>,
        slot: S,
    ) -> &mut Variable {
        self.push(
            (VarType::Integer, "1"),
            name.into(),
            role,
            start.map(Start::Integer),
            desc.into(),
            slot,
        )
    }

    pub fn boolean(
        &mut self,
        name: impl Into<String>,
        role: Role,
        start: Option<bool>,
        desc: impl Into<String>,
        slot: S,
    ) -> &mut Variable {
        self.push(
            (VarType::Boolean, "1"),
            name.into(),
            role,
            start.map(Start::Boolean),
            desc.into(),
            slot,
        )
    }

    pub fn string(
        &mut self,
        name: impl Into<String>,
        role: Role,
        start: Option<&'static str>,
        desc: impl Into<String>,
        slot: S,
    ) -> &mut Variable {
        self.push(
            (VarType::String, "1"),
            name.into(),
            role,
            start.map(Start::String),
            desc.into(),
            slot,
        )
    }

    /// The variables so far.
    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    /// Their slots, `slots()[vr]` beside `variables()[vr]`.
    pub fn slots(&self) -> &[S] {
        &self.slots
    }

    /// The table and the slots, `slots[vr]` beside `table[vr]`.
    pub fn finish(self) -> (Vec<Variable>, Vec<S>) {
        (self.vars, self.slots)
    }
}

/// A model's finished table: the content of its model description and, beside each variable
/// (`slots[vr]` beside `info.variables[vr]`), where the model keeps its value.
pub struct ModelTables<S> {
    pub info: super::model::ModelInfo,
    pub slots: Vec<S>,
}

impl<S: Copy + PartialEq> ModelTables<S> {
    /// All variables; `table()[vr]` is the variable with value reference `vr`.
    pub fn table(&self) -> &[Variable] {
        &self.info.variables
    }

    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.table().iter().find(|v| v.name == name)
    }

    /// The value reference of the variable in `slot` (a slot the table has).
    pub fn vr(&self, slot: S) -> u32 {
        self.slots
            .iter()
            .position(|x| *x == slot)
            .expect("the slot is in the table") as u32
    }
}

/// A unit of the model description: name, SI base-unit exponents (kg, m, s, rad), and display
/// units as (name, factor) with display = factor · value.
pub struct UnitDef {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    pub display: &'static [(&'static str, f64)],
}

/// How an unknown depends on a known (ModelStructure dependenciesKind).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DependencyKind {
    /// A constant factor (e.g. road = built-in road + z).
    Constant,
    /// Fixed after initialization, except where it may change at events (contact modes).
    Dependent,
}

/// One `<Unknown>` of ModelStructure: `deps` None means "depends on every known".
#[derive(Clone, Debug, PartialEq)]
pub struct Unknown {
    pub vr: u32,
    pub deps: Option<Vec<(u32, DependencyKind)>>,
}

/// 64-bit FNV-1a.
pub fn fnv1a(seed: u64, bytes: &[u8]) -> u64 {
    let mut h = seed;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// A hash of everything in the interface that an importer or a saved state depends on.
pub fn fingerprint(tag: &str, table: &[Variable]) -> [u64; 2] {
    let mut text = format!("{tag}\n");
    for v in table {
        text.push_str(&format!(
            "{}|{}|{:?}|{:?}|{:?}|{:?}|{:?}|{}|{:?}|{:?}|{:?}\n",
            v.vr,
            v.name,
            v.ty,
            v.causality,
            v.variability,
            v.initial,
            v.start.as_ref().map(Start::bits),
            v.unit,
            v.min,
            v.max,
            v.derivative_of
        ));
    }
    [
        fnv1a(0xcbf2_9ce4_8422_2325, text.as_bytes()),
        fnv1a(0x6c62_272e_07bb_0142, text.as_bytes()),
    ]
}

/// A GUID made from a fingerprint.
pub fn guid_from(fp: [u64; 2]) -> String {
    let [a, b] = fp;
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}
