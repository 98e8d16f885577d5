//! The TimberTruck variable table: the single source of every FMU variable's name, value
//! reference, type, causality, variability, initial, start, unit and description, and of the
//! model structure (output and derivative dependencies) written to modelDescription.xml.
//!
//! The value reference of a variable is its position in the table, so the get/set code (which
//! indexes the table), `modelDescription.xml` (written from the table) and the GUID (a hash of
//! the table) cannot disagree.

use std::sync::OnceLock;

use crate::fmi::model::{Capabilities, ModelInfo};
use crate::fmi::variables::{
    Causality, DependencyKind, Initial, ModelTables, TableBuilder, UnitDef, Unknown, Variability,
    Variable,
};
use crate::truck::assembly::{assemble, NQ};
use crate::truck::elements::coord;
use crate::truck::params::{ParamId, Params, Rule, Settings};

/// Road heights beyond ±1 km, or rates beyond ±10 km/s, are unit errors, not roads; refusing
/// them also keeps every state finite (an overflow would need inputs near 1e308).
pub const MAX_ROAD_HEIGHT: f64 = 1e3;
pub const MAX_ROAD_RATE: f64 = 1e4;

/// Highest output derivative order (modelDescription maxOutputDerivativeOrder).
pub const MAX_OUTPUT_DERIVATIVE_ORDER: i32 = 2;

pub const MODEL_IDENTIFIER: &str = "TimberTruck";

/// Default experiment: the report's runs last 8 s; 1 ms is the communication step of the
/// study (the model itself has no step-size limit).
pub const DEFAULT_STOP_TIME: f64 = 8.0;
pub const DEFAULT_STEP_SIZE: f64 = 1e-3;

/// Version of the truck's part of a serialized FMU state (5: the carried node state).
pub const STATE_FORMAT: u32 = 5;

/// Where a variable's value lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    /// Road height z_i under axle group i (added to the built-in road).
    Input(usize),
    /// Rate of z_i for the tyre damper (Model Exchange).
    InputRate(usize),
    /// Contact force F_i.
    Force(usize),
    /// Sum of the four contact forces.
    ForceTotal,
    /// Road coordinate x_i of axle group i.
    Position(usize),
    /// Coordinate q_j (index into the model's q), from static equilibrium; a continuous state.
    Coord(usize),
    /// Rate of q_j; a continuous state.
    Velocity(usize),
    /// Derivative of state k of x = [q; q̇].
    Derivative(usize),
    Param(ParamId),
    /// A mass or inertia derived from the parameters.
    Derived(Derived),
    /// Static contact force from the equilibrium solution.
    StaticForce(usize),
    /// The ISO road's node spacing (`road::ISO_DX`).
    IsoNodeSpacing,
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
    /// An Integer parameter.
    Int(IntSetting),
    /// tyre_liftoff (Boolean parameter).
    Liftoff,
    /// profile_file (String parameter).
    ProfileFile,
    /// stats_start: where the force statistics begin, s.
    StatsStart,
    /// A force statistic of axle group i.
    Stat(Stat, usize),
    /// Time the statistics cover, s.
    StatsTime,
}

/// The force statistics kept per axle group (see `model::stats`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stat {
    Max,
    Min,
    Mean,
    Std,
    Dlc,
    OffTime,
}

impl Stat {
    pub const ALL: [Stat; 6] = [
        Stat::Max,
        Stat::Min,
        Stat::Mean,
        Stat::Std,
        Stat::Dlc,
        Stat::OffTime,
    ];

    /// (name of axle group i's variable, unit, description).
    fn variable(self, i: usize) -> (String, &'static str, String) {
        let n = i + 1;
        let g = AXLE_NAMES[i];
        match self {
            Stat::Max => (format!("F{n}_max"), "N", format!("Largest contact force of the {g} axle group since stats_start, N")),
            Stat::Min => (format!("F{n}_min"), "N", format!("Smallest contact force of the {g} axle group since stats_start, N (0 after a lift-off; negative: a linear tyre in tension)")),
            Stat::Mean => (format!("F{n}_mean"), "N", format!("Time-weighted mean contact force of the {g} axle group since stats_start, N")),
            Stat::Std => (format!("F{n}_std"), "N", format!("Time-weighted standard deviation of the contact force of the {g} axle group since stats_start, N")),
            Stat::Dlc => (format!("DLC{n}"), "1", format!("Dynamic load coefficient of the {g} axle group since stats_start: F{n}_std / F{n}_static")),
            Stat::OffTime => (format!("t_off{n}"), "s", format!("Time since stats_start without contact of the {g} axle group (lifted off, or a linear tyre in tension), s")),
        }
    }
}

/// The Integer parameters: each one's name, default and description in one place (the table,
/// the get/set code and the settings' checks read them here).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IntSetting {
    RoadProfile,
    IsoClass,
    RoadSeed,
}

impl IntSetting {
    pub const ALL: [IntSetting; 3] = [
        IntSetting::RoadProfile,
        IntSetting::IsoClass,
        IntSetting::RoadSeed,
    ];

    pub const fn name(self) -> &'static str {
        match self {
            IntSetting::RoadProfile => "road_profile",
            IntSetting::IsoClass => "iso_class",
            IntSetting::RoadSeed => "road_seed",
        }
    }

    pub fn default_value(self) -> i32 {
        *self.of(&mut Settings::default())
    }

    /// Its field of the settings.
    pub fn of(self, s: &mut Settings) -> &mut i32 {
        match self {
            IntSetting::RoadProfile => &mut s.road_profile,
            IntSetting::IsoClass => &mut s.iso_class,
            IntSetting::RoadSeed => &mut s.road_seed,
        }
    }

    fn description(self) -> String {
        match self {
            IntSetting::RoadProfile => format!("Built-in road: {}", crate::truck::road::RoadKind::codes_text()),
            IntSetting::IsoClass => "ISO 8608 road class of road_profile 5: 1 = A, 2 = B, ... 8 = H (Gd(0.1 cycles/m) = 16·4^(class-1) × 1e-6 m³)".into(),
            IntSetting::RoadSeed => "Seed of the random phases of the ISO 8608 road: with iso_class it alone defines the height at each road coordinate (not the speed, start, stop time or run length)".into(),
        }
    }
}

/// The masses and inertias derived from the parameters (calculated parameters).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Derived {
    Mc,
    Mct,
    Iy,
    Iyt,
    Iyd,
}

impl Derived {
    pub const ALL: [Derived; 5] = [
        Derived::Mc,
        Derived::Mct,
        Derived::Iy,
        Derived::Iyt,
        Derived::Iyd,
    ];

    /// (name, unit, description).
    fn variable(self) -> (&'static str, &'static str, &'static str) {
        match self {
            Derived::Mc => (
                "m_c",
                "kg",
                "Truck sprung half-mass (kerb_truck + load_fraction·payload_truck)/2",
            ),
            Derived::Mct => (
                "m_ct",
                "kg",
                "Trailer sprung half-mass (kerb_trailer + load_fraction·payload_trailer)/2",
            ),
            Derived::Iy => ("Iy", "kg.m2", "Truck pitch inertia m_c(lf² + lr²)/2"),
            Derived::Iyt => ("Iyt", "kg.m2", "Trailer pitch inertia m_ct(lft² + lrt²)/2"),
            Derived::Iyd => ("Iyd", "kg.m2", "Drawbar pitch inertia m_d(lfd² + lrd²)/2"),
        }
    }
}

pub const UNITS: &[UnitDef] = &[
    UnitDef {
        name: "1",
        kg: 0,
        m: 0,
        s: 0,
        rad: 0,
        display: &[("%", 100.0)],
    },
    UnitDef {
        name: "m",
        kg: 0,
        m: 1,
        s: 0,
        rad: 0,
        display: &[("mm", 1000.0)],
    },
    UnitDef {
        name: "rad",
        kg: 0,
        m: 0,
        s: 0,
        rad: 1,
        display: &[("deg", 57.295_779_513_082_32)],
    },
    UnitDef {
        name: "N",
        kg: 1,
        m: 1,
        s: -2,
        rad: 0,
        display: &[("kN", 1e-3)],
    },
    UnitDef {
        name: "N/m",
        kg: 1,
        m: 0,
        s: -2,
        rad: 0,
        display: &[("kN/mm", 1e-6)],
    },
    UnitDef {
        name: "N.s/m",
        kg: 1,
        m: 0,
        s: -1,
        rad: 0,
        display: &[("kN.s/m", 1e-3)],
    },
    UnitDef {
        name: "kg",
        kg: 1,
        m: 0,
        s: 0,
        rad: 0,
        display: &[("t", 1e-3)],
    },
    UnitDef {
        name: "kg.m2",
        kg: 1,
        m: 2,
        s: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "m/s",
        kg: 0,
        m: 1,
        s: -1,
        rad: 0,
        display: &[("km/h", 3.6)],
    },
    UnitDef {
        name: "m/s2",
        kg: 0,
        m: 1,
        s: -2,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "Hz",
        kg: 0,
        m: 0,
        s: -1,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "s",
        kg: 0,
        m: 0,
        s: 1,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "1/s",
        kg: 0,
        m: 0,
        s: -1,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "rad/s",
        kg: 0,
        m: 0,
        s: -1,
        rad: 1,
        display: &[("deg/s", 57.295_779_513_082_32)],
    },
    UnitDef {
        name: "rad/s2",
        kg: 0,
        m: 0,
        s: -2,
        rad: 1,
        display: &[],
    },
];

const AXLE_NAMES: [&str; 4] = ["truck front", "truck rear", "trailer front", "trailer rear"];

/// The coordinates in the interface order, with their index into the model's q.
pub const COORDS: [(&str, usize, &str, &str); 10] = [
    ("y", 0, "m", "Truck body heave at its CoG, upward positive"),
    (
        "phi1",
        3,
        "rad",
        "Truck body pitch, positive nose down (front end lowered)",
    ),
    (
        "Y",
        4,
        "m",
        "Trailer body heave at its CoG, upward positive",
    ),
    ("phi2", 7, "rad", "Trailer body pitch, positive nose down"),
    ("w", 8, "m", "Drawbar heave at its CoG, upward positive"),
    ("phi3", 9, "rad", "Drawbar pitch, positive nose down"),
    (
        "y1",
        1,
        "m",
        "Truck front axle group heave, upward positive",
    ),
    ("y2", 2, "m", "Truck rear axle group heave, upward positive"),
    (
        "y3",
        5,
        "m",
        "Trailer front axle group heave, upward positive",
    ),
    (
        "y4",
        6,
        "m",
        "Trailer rear axle group heave, upward positive",
    ),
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

/// The COORDS entry of coordinate q_j.
fn coord_by_index(j: usize) -> (&'static str, usize, &'static str, &'static str) {
    *COORDS
        .iter()
        .find(|c| c.1 == j)
        .expect("every coordinate is listed")
}

fn build() -> (Vec<Variable>, Vec<Slot>) {
    let mut t = TableBuilder::new(display_for);
    use Causality::*;
    use Variability::*;
    for i in 0..4 {
        let z = t.real(
            format!("z{}", i + 1),
            (Input,
            Continuous,
            Initial::None),
            Some(0.0),
            "m",
            format!(
                "Road height under the {} axle group, upward positive, added to the built-in road (for a bridge: the deck displacement there)",
                AXLE_NAMES[i]
            ),
            Slot::Input(i),
        );
        z.min = Some(-MAX_ROAD_HEIGHT);
        z.max = Some(MAX_ROAD_HEIGHT);
    }
    for i in 0..4 {
        t.real(
            format!("F{}", i + 1),
            (Output,
            Continuous,
            Initial::Calculated),
            None,
            "N",
            format!("Tyre contact force of the {} axle group on the road, positive in compression (static + dynamic)", AXLE_NAMES[i]),
            Slot::Force(i),
        );
    }
    t.real(
        "F_total",
        (Output, Continuous, Initial::Calculated),
        None,
        "N",
        "Sum of the four contact forces, positive in compression",
        Slot::ForceTotal,
    );
    for i in 0..4 {
        t.real(
            format!("x{}", i + 1),
            (Output, Continuous, Initial::Calculated),
            None,
            "m",
            format!(
                "Road coordinate of the {} axle group: x_start + Vx·(t − t_start) − s{}",
                AXLE_NAMES[i],
                i + 1
            ),
            Slot::Position(i),
        );
    }
    for (name, j, unit, desc) in COORDS {
        t.real(
            name,
            (Output, Continuous, Initial::Calculated),
            None,
            unit,
            format!("{desc}, from static equilibrium on a flat road"),
            Slot::Coord(j),
        )
        .nominal = Some(if unit == "rad" { 1e-3 } else { 1e-2 });
    }
    for i in 0..4 {
        t.real(
            format!("road{}", i + 1),
            (Output,
            Continuous,
            Initial::Calculated),
            None,
            "m",
            format!("Road height under the {} axle group as its tyre sees it (built-in road, averaged over contact_length) plus z{}", AXLE_NAMES[i], i + 1),
            Slot::Road(i),
        );
    }
    for i in 0..4 {
        t.boolean(
            format!("contact{}", i + 1),
            (Output,
            Discrete,
            Initial::Calculated),
            None,
            format!("Whether the {} axle group's tyres touch the road (false while it flies after a lift-off)", AXLE_NAMES[i]),
            Slot::Contact(i),
        );
    }
    for &id in ParamId::ALL {
        let var = t.real(
            id.name(),
            (Parameter, Fixed, Initial::Exact),
            Some(id.default_value()),
            id.unit(),
            id.description(),
            Slot::Param(id),
        );
        match id.rule() {
            Rule::Positive | Rule::NonNegative => var.min = Some(0.0),
            Rule::Fraction => {
                var.min = Some(0.0);
                var.max = Some(1.0);
            }
            Rule::Finite => {}
        }
    }
    for k in IntSetting::ALL {
        t.integer(
            k.name(),
            (Parameter, Fixed, Initial::Exact),
            Some(k.default_value()),
            k.description(),
            Slot::Int(k),
        );
    }
    t.boolean("tyre_liftoff", (Parameter, Fixed, Initial::Exact), Some(true),
        "Unilateral tyre contact: a tyre whose contact force would turn tensile leaves the road and lands again (false: the report's linear tyre)", Slot::Liftoff);
    t.string("profile_file", (Parameter, Fixed, Initial::Exact), Some(""),
        "Road profile file of road_profile 6: CSV of road coordinate (m) and height (m); an absolute path or a name in the FMU's resources folder", Slot::ProfileFile);
    for d in Derived::ALL {
        let (name, unit, desc) = d.variable();
        t.real(
            name,
            (CalculatedParameter, Fixed, Initial::Calculated),
            None,
            unit,
            desc,
            Slot::Derived(d),
        );
    }
    for i in 0..4 {
        t.real(
            format!("F{}_static", i + 1),
            (CalculatedParameter,
            Fixed,
            Initial::Calculated),
            None,
            "N",
            format!("Static contact force of the {} axle group on a flat road, from the equilibrium K·q0 = f_g", AXLE_NAMES[i]),
            Slot::StaticForce(i),
        );
    }
    for i in 0..4 {
        t.real(
            format!("F{}_static_script", i + 1),
            (CalculatedParameter,
            Fixed,
            Initial::Calculated),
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
        t.real(
            format!("f_n{}", k + 1),
            (CalculatedParameter, Fixed, Initial::Calculated),
            None,
            "Hz",
            format!(
                "Undamped natural frequency {} of 10 (ascending), all tyres in contact",
                k + 1
            ),
            Slot::NaturalFrequency(k),
        );
    }
    for k in 0..20 {
        t.real(
            format!("eig_re{:02}", k + 1),
            (CalculatedParameter,
            Fixed,
            Initial::Calculated),
            None,
            "1/s",
            format!("Real part of eigenvalue {} of 20 of the state matrix A (sorted by modulus, then imaginary part)", k + 1),
            Slot::EigenRe(k),
        );
        t.real(
            format!("eig_im{:02}", k + 1),
            (CalculatedParameter, Fixed, Initial::Calculated),
            None,
            "1/s",
            format!(
                "Imaginary part of eigenvalue {} of 20 of the state matrix A",
                k + 1
            ),
            Slot::EigenIm(k),
        );
    }
    // Appended after the variables of the first release, so that their value references stay.
    for i in 0..4 {
        let d = t.real(
            format!("dz{}", i + 1),
            (Input,
            Continuous,
            Initial::None),
            Some(0.0),
            "m/s",
            format!(
                "Rate of z{} for the {} tyre damper, upward positive. Model Exchange only (a solver cannot differentiate an input: connect the deck velocity if the tyres are damped); Co-Simulation ignores it and takes the rate of z from fmi2SetRealInputDerivatives",
                i + 1,
                AXLE_NAMES[i]
            ),
            Slot::InputRate(i),
        );
        d.min = Some(-MAX_ROAD_RATE);
        d.max = Some(MAX_ROAD_RATE);
    }
    // Velocities: the other ten continuous states (Model Exchange).
    for j in 0..NQ {
        let (name, _, unit, desc) = coord_by_index(j);
        let vunit = if unit == "rad" { "rad/s" } else { "m/s" };
        t.real(
            format!("{name}_dot"),
            (Local, Continuous, Initial::Calculated),
            None,
            vunit,
            format!("Rate of {name} ({desc})"),
            Slot::Velocity(j),
        )
        .nominal = Some(if unit == "rad" { 1e-2 } else { 1e-1 });
    }
    // State derivatives in state-vector order x = [q; q̇]: this order is the ME state vector.
    for k in 0..2 * NQ {
        let want = if k < NQ {
            Slot::Coord(k)
        } else {
            Slot::Velocity(k - NQ)
        };
        let state = t
            .slots()
            .iter()
            .position(|s| *s == want)
            .expect("states are in the table");
        let (sname, sunit) = (t.variables()[state].name.clone(), t.variables()[state].unit);
        let unit = match sunit {
            "m" => "m/s",
            "rad" => "rad/s",
            "m/s" => "m/s2",
            _ => "rad/s2",
        };
        t.real(
            format!("der({sname})"),
            (Local, Continuous, Initial::Calculated),
            None,
            unit,
            format!("Time derivative of {sname}"),
            Slot::Derivative(k),
        )
        .derivative_of = Some(state as u32);
    }
    // Force statistics at the model's internal resolution (one doStep per case is enough).
    t.real("stats_start", (Parameter, Fixed, Initial::Exact), Some(0.0), "s",
        "Time from which the force statistics (F1_max ... t_off4, stats_time) accumulate, s; before it they hold the current force", Slot::StatsStart);
    for stat in Stat::ALL {
        for i in 0..4 {
            let (name, unit, desc) = stat.variable(i);
            t.real(name, (Output, Continuous, Initial::Calculated), None, unit, format!("{desc}. Sampled at every internal step (road nodes 5 mm apart, contact events, at most 1 ms apart; linear in between), not only at communication points"), Slot::Stat(stat, i));
        }
    }
    t.real(
        "stats_time",
        (Output, Continuous, Initial::Calculated),
        None,
        "s",
        "Time covered by the force statistics, s: max(0, t − max(stats_start, start time))",
        Slot::StatsTime,
    );
    t.real("iso_dx", (CalculatedParameter, Fixed, Initial::Calculated), None, "m",
        "Node spacing of the ISO 8608 road (road_profile 5), m: its heights are linear between nodes, so a communication step of whole node intervals (iso_dx/Vx) is the cheapest", Slot::IsoNodeSpacing);
    t.finish()
}

fn vr_of(slots: &[Slot], s: Slot) -> u32 {
    slots
        .iter()
        .position(|x| *x == s)
        .expect("slot is in the table") as u32
}

/// ModelStructure. Dependencies are structural: a coefficient that is zero for the default
/// parameters (undamped tyres) but not for others is listed. Contact modes remove tyre terms
/// at events, so such dependencies are `dependent`, not `fixed`.
fn structure(v: &[Variable], slots: &[Slot]) -> (Vec<Unknown>, Vec<Unknown>, Vec<Unknown>) {
    use DependencyKind::*;
    let input = |i| vr_of(slots, Slot::Input(i));
    let rate = |i| vr_of(slots, Slot::InputRate(i));
    let state = |k: usize| {
        if k < NQ {
            vr_of(slots, Slot::Coord(k))
        } else {
            vr_of(slots, Slot::Velocity(k - NQ))
        }
    };
    let tyre = |i: usize| {
        vec![
            (input(i), Dependent),
            (rate(i), Dependent),
            (state(coord::AXLE[i]), Dependent),
            (state(NQ + coord::AXLE[i]), Dependent),
        ]
    };
    let outputs = v
        .iter()
        .zip(slots)
        .filter(|(var, _)| var.causality == Causality::Output)
        .map(|(var, &s)| {
            let mut deps = match s {
                Slot::Force(i) => tyre(i),
                Slot::ForceTotal => (0..4).flat_map(tyre).collect(),
                Slot::Road(i) => vec![(input(i), Constant)],
                Slot::Coord(j) => vec![(state(j), Constant)],
                _ => Vec::new(),
            };
            deps.sort_by_key(|d| d.0);
            Unknown {
                vr: var.vr,
                deps: Some(deps),
            }
        })
        .collect();
    // Structural pattern of A, B and E: every element damped, every tyre in contact.
    let mut p = Params::default();
    for id in [ParamId::Dwf, ParamId::Dwr, ParamId::Dwtf, ParamId::Dwtr] {
        p.set(id, 1.0);
    }
    let ss = assemble(&p, [true; 4]).state_space();
    let derivatives = (0..2 * NQ)
        .map(|k| {
            let der = vr_of(slots, Slot::Derivative(k));
            let mut deps = Vec::new();
            for m in 0..2 * NQ {
                if ss.a[(k, m)] != 0.0 {
                    // der(q) = q̇ exactly; the rest changes with the contact mode.
                    deps.push((state(m), if k < NQ { Constant } else { Dependent }));
                }
            }
            for i in 0..4 {
                if ss.b[(k, i)] != 0.0 {
                    deps.push((input(i), Dependent));
                }
                if ss.e[(k, i)] != 0.0 {
                    deps.push((rate(i), Dependent));
                }
            }
            deps.sort_by_key(|d| d.0);
            Unknown {
                vr: der,
                deps: Some(deps),
            }
        })
        .collect();
    // An initial unknown may depend on every parameter and input: no dependencies attribute.
    let initial = v
        .iter()
        .filter(|var| var.initial == Initial::Calculated)
        .map(|var| Unknown {
            vr: var.vr,
            deps: None,
        })
        .collect();
    (outputs, derivatives, initial)
}

fn build_info(v: Vec<Variable>, slots: &[Slot]) -> ModelInfo {
    let (outputs, derivatives, initial) = structure(&v, slots);
    ModelInfo::new(
        (
            MODEL_IDENTIFIER,
            "Dynamic tyre contact forces of a timber truck + drawbar + trailer (half vehicle, 20-state linear model of the TME180 2025 report) for bridge studies",
            env!("CARGO_PKG_VERSION"),
        ),
        (*b"TTRUCKS\0", STATE_FORMAT),
        (v, UNITS),
        4,
        (outputs, derivatives, initial),
        (0.0, DEFAULT_STOP_TIME, DEFAULT_STEP_SIZE),
        Capabilities {
            max_output_derivative_order: MAX_OUTPUT_DERIVATIVE_ORDER,
            can_interpolate_inputs: true,
            provides_directional_derivative: true,
            completed_integrator_step_not_needed: false,
        },
    )
    .with_event_indicators(
        (1..=4)
            .map(|i| {
                (format!("contact_event{i}"), format!(
                    "State event of the {} axle group's tyre: in contact, its force over the static force (lift-off where it turns negative); in flight, the smaller of its compression and its would-be force (landing where both turn positive); constant 1 with the linear tyre",
                    AXLE_NAMES[i - 1]
                ))
            })
            .collect(),
    )
}

fn tables() -> &'static ModelTables<Slot> {
    static T: OnceLock<ModelTables<Slot>> = OnceLock::new();
    T.get_or_init(|| {
        let (v, slots) = build();
        ModelTables {
            info: build_info(v, &slots),
            slots,
        }
    })
}

/// The model description's content.
pub fn info() -> &'static ModelInfo {
    &tables().info
}

/// All variables; `table()[vr]` is the variable with value reference `vr`.
pub fn table() -> &'static [Variable] {
    &info().variables
}

/// `slots()[vr]`: where the value of variable `vr` lives.
#[inline]
pub fn slots() -> &'static [Slot] {
    &tables().slots
}

/// The variable with value reference `vr`, if there is one.
pub fn lookup(vr: u32) -> Option<&'static Variable> {
    table().get(vr as usize)
}

pub fn by_name(name: &str) -> Option<&'static Variable> {
    tables().by_name(name)
}

/// The value reference of the variable in `slot`.
pub fn vr(slot: Slot) -> u32 {
    tables().vr(slot)
}

pub fn guid() -> &'static str {
    &info().guid
}

/// The table starts with z1..z4 (value references 0..4) and F1..F4 (4..8), so that the calls
/// made every step (set the road heights, read the forces) need no table look-up.
/// `hot_path_layout_matches_the_table` checks it.
pub const INPUTS: std::ops::Range<u32> = 0..4;
pub const FORCES: std::ops::Range<u32> = 4..8;

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn table_is_consistent() {
        let t = table();
        let mut names = HashSet::new();
        assert_eq!(t.len(), slots().len());
        for (i, v) in t.iter().enumerate() {
            assert_eq!(v.vr as usize, i);
            assert!(names.insert(v.name.clone()), "duplicate name {}", v.name);
            assert!(
                !v.description.is_empty() && !v.unit.is_empty(),
                "{}",
                v.name
            );
            assert!(
                UNITS.iter().any(|u| u.name == v.unit),
                "unit {} of {} is not defined",
                v.unit,
                v.name
            );
            match v.causality {
                Causality::Input | Causality::Parameter => assert!(v.start.is_some()),
                _ => assert!(v.start.is_none()),
            }
        }
        // The names of the interface contract.
        for n in [
            "z1",
            "z4",
            "F1",
            "F4",
            "x1",
            "x4",
            "y",
            "phi1",
            "Y",
            "phi2",
            "w",
            "phi3",
            "y1",
            "y4",
            "Csf",
            "Dsd",
            "Cwf",
            "Dwtr",
            "m_uf",
            "m_d",
            "lf",
            "lrd",
            "kerb_truck",
            "payload_trailer",
            "load_fraction",
            "Vx",
            "s1",
            "s4",
            "x_start",
            "m_c",
            "m_ct",
            "Iy",
            "Iyt",
            "Iyd",
            "F1_static",
            "F4_static",
        ] {
            assert!(by_name(n).is_some(), "{n} missing");
        }
        assert!(guid().starts_with('{') && guid().len() == 38);
    }

    #[test]
    fn hot_path_layout_matches_the_table() {
        for (k, vr) in INPUTS.enumerate() {
            assert_eq!(slots()[vr as usize], Slot::Input(k));
        }
        for (k, vr) in FORCES.enumerate() {
            assert_eq!(slots()[vr as usize], Slot::Force(k));
        }
    }

    #[test]
    fn states_are_the_model_state_vector_in_order() {
        let info = info();
        assert_eq!(info.n_states(), 2 * NQ);
        for (k, (&s, &d)) in info.states.iter().zip(&info.derivatives).enumerate() {
            let want = if k < NQ {
                Slot::Coord(k)
            } else {
                Slot::Velocity(k - NQ)
            };
            assert_eq!(slots()[s as usize], want);
            assert_eq!(slots()[d as usize], Slot::Derivative(k));
            assert_eq!(table()[d as usize].derivative_of, Some(s));
            assert!(table()[s as usize].nominal.is_some());
        }
    }

    #[test]
    fn derivative_dependencies_follow_the_equations() {
        let info = info();
        let names = |k: usize| -> Vec<String> {
            info.derivative_dependencies[k]
                .deps
                .as_ref()
                .unwrap()
                .iter()
                .map(|(vr, _)| table()[*vr as usize].name.clone())
                .collect()
        };
        // der(y1) = y1_dot; der(y1_dot) couples truck heave, pitch, y1 and its tyre input.
        assert_eq!(names(coord::Y1), ["y1_dot"]);
        let d = names(NQ + coord::Y1);
        for n in [
            "z1", "dz1", "y", "phi1", "y1", "y_dot", "phi1_dot", "y1_dot",
        ] {
            assert!(d.contains(&n.to_string()), "der(y1_dot) lacks {n}: {d:?}");
        }
        assert!(
            !d.contains(&"z2".to_string()) && !d.contains(&"Y".to_string()),
            "{d:?}"
        );
    }
}
