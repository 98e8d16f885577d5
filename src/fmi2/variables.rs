//! The variable table: the single source of every FMU variable's name, value reference,
//! type, causality, variability, initial, start, unit and description.
//!
//! The value reference of a variable is its position in the table, so the get/set code (which
//! indexes the table), `modelDescription.xml` (written from the table) and the GUID (a hash of
//! the table) cannot disagree.

use std::sync::OnceLock;

use crate::model::params::{ParamId, Rule};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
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

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// Not given (inputs).
    None,
    Exact,
    Calculated,
}

/// Where a variable's value lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    /// Road height z_i under axle group i (added to the built-in road).
    Input(usize),
    /// Contact force F_i.
    Force(usize),
    /// Sum of the four contact forces.
    ForceTotal,
    /// Road coordinate x_i of axle group i.
    Position(usize),
    /// Coordinate q_j (index into the model's q), from static equilibrium.
    Coord(usize),
    Param(ParamId),
    /// m_c, m_ct, Iy, Iyt, Iyd.
    Derived(usize),
    /// Static contact force from the equilibrium solution.
    StaticForce(usize),
    /// Static axle load by the report script's formula.
    ScriptStaticForce(usize),
    /// Undamped natural frequency k (ascending).
    NaturalFrequency(usize),
    EigenRe(usize),
    EigenIm(usize),
    /// Road height under axle group i: the built-in road as the tyre sees it, plus z_i.
    Road(usize),
    /// Whether axle group i is in contact with the road (Boolean).
    Contact(usize),
    /// road_profile, iso_class, road_seed (Integer parameters).
    IntSetting(usize),
    /// tyre_liftoff (Boolean parameter).
    Liftoff,
    /// profile_file (String parameter).
    ProfileFile,
}

/// Names of the Integer settings, in `Slot::IntSetting` order.
pub const INT_SETTINGS: [&str; 3] = ["road_profile", "iso_class", "road_seed"];

#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Initial,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: &'static str,
    pub display_unit: Option<&'static str>,
    pub description: String,
    pub slot: Slot,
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

pub const UNITS: &[UnitDef] = &[
    UnitDef { name: "1", kg: 0, m: 0, s: 0, rad: 0, display: &[("%", 100.0)] },
    UnitDef { name: "m", kg: 0, m: 1, s: 0, rad: 0, display: &[("mm", 1000.0)] },
    UnitDef { name: "rad", kg: 0, m: 0, s: 0, rad: 1, display: &[("deg", 57.295_779_513_082_32)] },
    UnitDef { name: "N", kg: 1, m: 1, s: -2, rad: 0, display: &[("kN", 1e-3)] },
    UnitDef { name: "N/m", kg: 1, m: 0, s: -2, rad: 0, display: &[("kN/mm", 1e-6)] },
    UnitDef { name: "N.s/m", kg: 1, m: 0, s: -1, rad: 0, display: &[("kN.s/m", 1e-3)] },
    UnitDef { name: "kg", kg: 1, m: 0, s: 0, rad: 0, display: &[("t", 1e-3)] },
    UnitDef { name: "kg.m2", kg: 1, m: 2, s: 0, rad: 0, display: &[] },
    UnitDef { name: "m/s", kg: 0, m: 1, s: -1, rad: 0, display: &[("km/h", 3.6)] },
    UnitDef { name: "m/s2", kg: 0, m: 1, s: -2, rad: 0, display: &[] },
    UnitDef { name: "Hz", kg: 0, m: 0, s: -1, rad: 0, display: &[] },
    UnitDef { name: "1/s", kg: 0, m: 0, s: -1, rad: 0, display: &[] },
];

const AXLE_NAMES: [&str; 4] = ["truck front", "truck rear", "trailer front", "trailer rear"];

/// The coordinates in the interface order, with their index into the model's q.
const COORDS: [(&str, usize, &str, &str); 10] = [
    ("y", 0, "m", "Truck body heave at its CoG, upward positive"),
    ("phi1", 3, "rad", "Truck body pitch, positive nose down (front end lowered)"),
    ("Y", 4, "m", "Trailer body heave at its CoG, upward positive"),
    ("phi2", 7, "rad", "Trailer body pitch, positive nose down"),
    ("w", 8, "m", "Drawbar heave at its CoG, upward positive"),
    ("phi3", 9, "rad", "Drawbar pitch, positive nose down"),
    ("y1", 1, "m", "Truck front axle group heave, upward positive"),
    ("y2", 2, "m", "Truck rear axle group heave, upward positive"),
    ("y3", 5, "m", "Trailer front axle group heave, upward positive"),
    ("y4", 6, "m", "Trailer rear axle group heave, upward positive"),
];

fn display_for(unit: &str) -> Option<&'static str> {
    match unit {
        "N" => Some("kN"),
        "m/s" => Some("km/h"),
        "rad" => Some("deg"),
        "kg" => Some("t"),
        _ => None,
    }
}

fn build() -> Vec<Variable> {
    let mut v: Vec<Variable> = Vec::new();
    #[allow(clippy::too_many_arguments)]
    fn add(v: &mut Vec<Variable>, name: String, causality: Causality, variability: Variability, initial: Initial, start: Option<f64>, unit: &'static str, description: String, slot: Slot) {
        let vr = v.len() as u32;
        v.push(Variable {
            name,
            vr,
            ty: VarType::Real,
            causality,
            variability,
            initial,
            start,
            min: None,
            max: None,
            unit,
            display_unit: display_for(unit),
            description,
            slot,
        });
    }
    macro_rules! push {
        ($($a:expr),* $(,)?) => { add(&mut v, $($a),*) };
    }
    use Causality::*;
    use Variability::*;
    for i in 0..4 {
        push!(
            format!("z{}", i + 1),
            Input,
            Continuous,
            Initial::None,
            Some(0.0),
            "m",
            format!(
                "Road height under the {} axle group, upward positive, added to the built-in road (for a bridge: the deck displacement there)",
                AXLE_NAMES[i]
            ),
            Slot::Input(i),
        );
        let z = v.last_mut().expect("just pushed");
        z.min = Some(-crate::fmi2::instance::MAX_ROAD_HEIGHT);
        z.max = Some(crate::fmi2::instance::MAX_ROAD_HEIGHT);
    }
    for i in 0..4 {
        push!(
            format!("F{}", i + 1),
            Output,
            Continuous,
            Initial::Calculated,
            None,
            "N",
            format!("Tyre contact force of the {} axle group on the road, positive in compression (static + dynamic)", AXLE_NAMES[i]),
            Slot::Force(i),
        );
    }
    push!("F_total".into(), Output, Continuous, Initial::Calculated, None, "N", "Sum of the four contact forces, positive in compression".into(), Slot::ForceTotal);
    for i in 0..4 {
        push!(
            format!("x{}", i + 1),
            Output,
            Continuous,
            Initial::Calculated,
            None,
            "m",
            format!("Road coordinate of the {} axle group: x_start + Vx·(t − t_start) − s{}", AXLE_NAMES[i], i + 1),
            Slot::Position(i),
        );
    }
    for (name, j, unit, desc) in COORDS {
        push!(name.into(), Output, Continuous, Initial::Calculated, None, unit, format!("{desc}, from static equilibrium on a flat road"), Slot::Coord(j));
    }
    for i in 0..4 {
        push!(
            format!("road{}", i + 1),
            Output,
            Continuous,
            Initial::Calculated,
            None,
            "m",
            format!("Road height under the {} axle group as its tyre sees it (built-in road, averaged over contact_length) plus z{}", AXLE_NAMES[i], i + 1),
            Slot::Road(i),
        );
    }
    for i in 0..4 {
        push!(
            format!("contact{}", i + 1),
            Output,
            Continuous,
            Initial::Calculated,
            None,
            "1",
            format!("Whether the {} axle group's tyres touch the road (false while it flies after a lift-off)", AXLE_NAMES[i]),
            Slot::Contact(i),
        );
        let c = v.last_mut().expect("just pushed");
        c.ty = VarType::Boolean;
        c.variability = Variability::Discrete;
    }
    for &id in ParamId::ALL {
        push!(id.name().into(), Parameter, Fixed, Initial::Exact, Some(id.default_value()), id.unit(), id.description().into(), Slot::Param(id));
        let var = v.last_mut().expect("just pushed");
        match id.rule() {
            Rule::Positive | Rule::NonNegative => var.min = Some(0.0),
            Rule::Fraction => {
                var.min = Some(0.0);
                var.max = Some(1.0);
            }
            Rule::Finite => {}
        }
    }
    let int_settings = [
        (3, "road_profile", 0.0, "Built-in road: 0 flat, 1 speed bump, 2 expansion-joint step, 3 plank, 4 sine, 5 ISO 8608 random road, 6 profile file"),
        (4, "iso_class", 3.0, "ISO 8608 road class of road_profile 5: 1 = A, 2 = B, ... 8 = H (Gd(0.1 cycles/m) = 16·4^(class-1) × 1e-6 m³)"),
        (5, "road_seed", 1.0, "Seed of the random phases of the ISO 8608 road: the same seed gives the same road"),
    ];
    for (k, (_, name, start, desc)) in int_settings.into_iter().enumerate() {
        push!(name.into(), Parameter, Fixed, Initial::Exact, Some(start), "1", desc.into(), Slot::IntSetting(k));
        v.last_mut().expect("just pushed").ty = VarType::Integer;
    }
    push!("tyre_liftoff".into(), Parameter, Fixed, Initial::Exact, Some(1.0), "1",
        "Unilateral tyre contact: a tyre whose contact force would turn tensile leaves the road and lands again (false: the report's linear tyre)".into(), Slot::Liftoff);
    v.last_mut().expect("just pushed").ty = VarType::Boolean;
    push!("profile_file".into(), Parameter, Fixed, Initial::Exact, Some(0.0), "1",
        "Road profile file of road_profile 6: CSV of road coordinate (m) and height (m); an absolute path or a name in the FMU's resources folder".into(), Slot::ProfileFile);
    v.last_mut().expect("just pushed").ty = VarType::String;
    let derived = [
        ("m_c", "kg", "Truck sprung half-mass (kerb_truck + load_fraction·payload_truck)/2"),
        ("m_ct", "kg", "Trailer sprung half-mass (kerb_trailer + load_fraction·payload_trailer)/2"),
        ("Iy", "kg.m2", "Truck pitch inertia m_c(lf² + lr²)/2"),
        ("Iyt", "kg.m2", "Trailer pitch inertia m_ct(lft² + lrt²)/2"),
        ("Iyd", "kg.m2", "Drawbar pitch inertia m_d(lfd² + lrd²)/2"),
    ];
    for (k, (name, unit, desc)) in derived.into_iter().enumerate() {
        push!(name.into(), CalculatedParameter, Fixed, Initial::Calculated, None, unit, desc.into(), Slot::Derived(k));
    }
    for i in 0..4 {
        push!(
            format!("F{}_static", i + 1),
            CalculatedParameter,
            Fixed,
            Initial::Calculated,
            None,
            "N",
            format!("Static contact force of the {} axle group on a flat road, from the equilibrium K·q0 = f_g", AXLE_NAMES[i]),
            Slot::StaticForce(i),
        );
    }
    for i in 0..4 {
        push!(
            format!("F{}_static_script", i + 1),
            CalculatedParameter,
            Fixed,
            Initial::Calculated,
            None,
            "N",
            format!(
                "Static load of the {} axle group by the report script's formula (ignores the drawbar's load sharing; for comparison)",
                AXLE_NAMES[i]
            ),
            Slot::ScriptStaticForce(i),
        );
    }
    for k in 0..10 {
        push!(
            format!("f_n{}", k + 1),
            CalculatedParameter,
            Fixed,
            Initial::Calculated,
            None,
            "Hz",
            format!("Undamped natural frequency {} of 10 (ascending), all tyres in contact", k + 1),
            Slot::NaturalFrequency(k),
        );
    }
    for k in 0..20 {
        push!(
            format!("eig_re{:02}", k + 1),
            CalculatedParameter,
            Fixed,
            Initial::Calculated,
            None,
            "1/s",
            format!("Real part of eigenvalue {} of 20 of the state matrix A (sorted by modulus, then imaginary part)", k + 1),
            Slot::EigenRe(k),
        );
        push!(
            format!("eig_im{:02}", k + 1),
            CalculatedParameter,
            Fixed,
            Initial::Calculated,
            None,
            "1/s",
            format!("Imaginary part of eigenvalue {} of 20 of the state matrix A", k + 1),
            Slot::EigenIm(k),
        );
    }
    v
}

/// All variables; `table()[vr]` is the variable with value reference `vr`.
pub fn table() -> &'static [Variable] {
    static TABLE: OnceLock<Vec<Variable>> = OnceLock::new();
    TABLE.get_or_init(build)
}

/// The variable with value reference `vr`, if there is one.
#[inline]
pub fn lookup(vr: u32) -> Option<&'static Variable> {
    table().get(vr as usize)
}

/// Just the slots, `slots()[vr]`: a compact copy of the table for the get/set hot path.
#[inline]
pub fn slots() -> &'static [Slot] {
    static SLOTS: OnceLock<Vec<Slot>> = OnceLock::new();
    SLOTS.get_or_init(|| table().iter().map(|v| v.slot).collect())
}

pub fn by_name(name: &str) -> Option<&'static Variable> {
    table().iter().find(|v| v.name == name)
}

/// The value reference of input z_i.
pub fn input_vr(i: usize) -> u32 {
    table().iter().find(|v| v.slot == Slot::Input(i)).map(|v| v.vr).expect("every input is in the table")
}

/// The table starts with z1..z4 (value references 0..4) and F1..F4 (4..8), so that the calls
/// made every step (set the road heights, read the forces) need no table look-up.
/// `hot_path_layout_matches_the_table` checks it.
pub const INPUTS: std::ops::Range<u32> = 0..4;
pub const FORCES: std::ops::Range<u32> = 4..8;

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
pub fn fingerprint() -> [u64; 2] {
    static FP: OnceLock<[u64; 2]> = OnceLock::new();
    *FP.get_or_init(|| {
        let mut text = format!("TimberTruck {} state-format 2\n", env!("CARGO_PKG_VERSION"));
        for v in table() {
            text.push_str(&format!(
                "{}|{}|{:?}|{:?}|{:?}|{:?}|{:?}|{}|{:?}|{:?}\n",
                v.vr, v.name, v.ty, v.causality, v.variability, v.initial, v.start.map(f64::to_bits), v.unit, v.min, v.max
            ));
        }
        [fnv1a(0xcbf2_9ce4_8422_2325, text.as_bytes()), fnv1a(0x6c62_272e_07bb_0142, text.as_bytes())]
    })
}

/// The GUID of the model description, derived from the variable table.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| {
        let [a, b] = fingerprint();
        format!(
            "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
            a >> 32,
            (a >> 16) & 0xffff,
            a & 0xffff,
            b >> 48,
            b & 0xffff_ffff_ffff
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn table_is_consistent() {
        let t = table();
        let mut names = HashSet::new();
        for (i, v) in t.iter().enumerate() {
            assert_eq!(v.vr as usize, i);
            assert!(names.insert(v.name.clone()), "duplicate name {}", v.name);
            assert!(!v.description.is_empty() && !v.unit.is_empty(), "{}", v.name);
            assert!(UNITS.iter().any(|u| u.name == v.unit), "unit {} of {} is not defined", v.unit, v.name);
            match v.causality {
                Causality::Input | Causality::Parameter => assert!(v.start.is_some()),
                _ => assert!(v.start.is_none()),
            }
        }
        // The names of the interface contract.
        for n in ["z1", "z4", "F1", "F4", "x1", "x4", "y", "phi1", "Y", "phi2", "w", "phi3", "y1", "y4", "Csf", "Dsd", "Cwf", "Dwtr", "m_uf", "m_d", "lf", "lrd", "kerb_truck", "payload_trailer", "load_fraction", "Vx", "s1", "s4", "x_start", "m_c", "m_ct", "Iy", "Iyt", "Iyd", "F1_static", "F4_static"] {
            assert!(by_name(n).is_some(), "{n} missing");
        }
        assert!(guid().starts_with('{') && guid().len() == 38);
    }

    #[test]
    fn hot_path_layout_matches_the_table() {
        for (k, vr) in INPUTS.enumerate() {
            assert_eq!(table()[vr as usize].slot, Slot::Input(k));
        }
        for (k, vr) in FORCES.enumerate() {
            assert_eq!(table()[vr as usize].slot, Slot::Force(k));
        }
        assert_eq!(slots().len(), table().len());
    }
}
