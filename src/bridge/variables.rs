//! The Bridge FMU's variable table and model structure (the single source for its value
//! references, modelDescription.xml and GUID).

use std::sync::OnceLock;

use super::{DEFAULT_BEAM, OFF_SPAN};
use crate::fmi::model::{Capabilities, ModelInfo};
use crate::fmi::variables::{
    Causality, DependencyKind, Initial, ModelTables, TableBuilder, UnitDef, Unknown, Variability,
    Variable,
};

/// Trucks the bridge carries at once, and their loads (four axle groups each).
pub const N_TRUCKS: usize = 8;
pub const N_LOADS: usize = 4 * N_TRUCKS;
/// Modes the bridge can use (n_modes, or the modes of a modes file, ≤ this); the Model
/// Exchange state has 2·MAX_MODES entries (those above the bridge's modes stay zero).
pub const MAX_MODES: usize = super::modes::MAX_FILE_MODES;
/// Load effects (outputs effect1..effect8).
pub const MAX_EFFECTS: usize = super::modes::MAX_EFFECTS;

pub const MODEL_IDENTIFIER: &str = "Bridge";

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    Load(usize),
    Position(usize),
    Deck(usize),
    MidDeflection,
    MidMoment,
    Span,
    Ei,
    Mu,
    Zeta,
    X0,
    Modes,
    /// modes_file (String parameter).
    ModesFile,
    /// x_out: where w_out is read.
    XOut,
    /// w_out: the deflection there.
    OutDeflection,
    F1,
    Q(usize),
    Qd(usize),
    /// Derivative of state k of [q; q̇].
    Der(usize),
    /// Load effect k (0-based): effect1..effect8.
    Effect(usize),
    /// sections: the beam's effects (0: M, V at x_out and the reactions; N: M at N sections).
    Sections,
}

const UNITS: &[UnitDef] = &[
    UnitDef {
        name: "1",
        kg: 0,
        m: 0,
        s: 0,
        rad: 0,
        display: &[],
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
        name: "m/s",
        kg: 0,
        m: 1,
        s: -1,
        rad: 0,
        display: &[],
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
        name: "N",
        kg: 1,
        m: 1,
        s: -2,
        rad: 0,
        display: &[("kN", 1e-3)],
    },
    UnitDef {
        name: "N.m",
        kg: 1,
        m: 2,
        s: -2,
        rad: 0,
        display: &[("kN.m", 1e-3)],
    },
    UnitDef {
        name: "N.m2",
        kg: 1,
        m: 3,
        s: -2,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "kg/m",
        kg: 1,
        m: -1,
        s: 0,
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
];

fn build() -> (Vec<Variable>, Vec<Slot>) {
    use Causality::*;
    use Variability::*;
    // The bridge's table shows no display units (its description predates them).
    let mut t = TableBuilder::new(|_| None);
    for i in 0..N_LOADS {
        let (k, a) = (i / 4 + 1, i % 4 + 1);
        t.real(
            format!("F{}", i + 1),
            (Input, Continuous, Initial::None),
            Some(0.0),
            "N",
            format!(
                "Load {} on the deck, N, pressing down (truck {k}, axle group {a}: its F{a})",
                i + 1
            ),
            Slot::Load(i),
        );
    }
    for i in 0..N_LOADS {
        t.real(
            format!("x{}", i + 1),
            (Input, Continuous, Initial::None),
            Some(OFF_SPAN),
            "m",
            format!(
                "Road coordinate of load {}, m (off the span: no effect)",
                i + 1
            ),
            Slot::Position(i),
        );
    }
    for i in 0..N_LOADS {
        t.real(format!("w{}", i + 1), (Output, Continuous, Initial::Calculated), None, "m",
            format!("Deck displacement under load {}, m, upward positive (for the truck's z; 0 off the span)", i + 1), Slot::Deck(i));
    }
    t.real("w_mid", (Output, Continuous, Initial::Calculated), None, "m", "Deflection at the middle of the bridge (the beam's midspan, a modes file's middle of x_m), m, downward positive", Slot::MidDeflection);
    t.real("M_mid", (Output, Continuous, Initial::Calculated), None, "N.m",
        "Midspan bending moment, N·m, sagging positive: the exact static moment of the current loads plus the modal dynamic part (mode-acceleration method); the beam only (0 for a bridge by modes, whose file gives no curvature)", Slot::MidMoment);
    let b = DEFAULT_BEAM;
    t.real(
        "L",
        (Parameter, Fixed, Initial::Exact),
        Some(b.span),
        "m",
        "Span, m",
        Slot::Span,
    );
    t.real(
        "EI",
        (Parameter, Fixed, Initial::Exact),
        Some(b.ei),
        "N.m2",
        "Bending stiffness of the beam that carries one wheel line, N·m²",
        Slot::Ei,
    );
    t.real(
        "mu",
        (Parameter, Fixed, Initial::Exact),
        Some(b.mu),
        "kg/m",
        "Mass per length of that beam, kg/m",
        Slot::Mu,
    );
    t.real(
        "zeta",
        (Parameter, Fixed, Initial::Exact),
        Some(b.zeta),
        "1",
        "Modal damping ratio of every mode",
        Slot::Zeta,
    );
    t.real(
        "x0",
        (Parameter, Fixed, Initial::Exact),
        Some(b.x0),
        "m",
        "Road coordinate of the left support, m",
        Slot::X0,
    );
    t.integer(
        "n_modes",
        (Parameter, Fixed, Initial::Exact),
        Some(b.modes as i32),
        format!("Number of modes, 1 to {MAX_MODES}"),
        Slot::Modes,
    );
    t.real(
        "f1",
        (CalculatedParameter, Fixed, Initial::Calculated),
        None,
        "Hz",
        "First natural frequency, Hz",
        Slot::F1,
    );
    t.string("modes_file", (Parameter, Fixed, Initial::Exact), Some(""),
        "The bridge given by its modes instead of the beam: a JSON file of positions x_m along the wheel path and per mode f_hz, zeta and a mass-normalised vertical shape (upward) there, optionally two wheel lines (lines) and up to 8 load effects (effects: name, kind, unit, influence line; per mode its value) (see the documentation); an absolute path or a name in the FMU's resources; x0 is the road coordinate of x_m[0]. Empty: the beam of L, EI, mu, zeta, n_modes",
        Slot::ModesFile);
    t.real("x_out", (Parameter, Fixed, Initial::Exact), Some(-1.0), "m",
        "Where w_out is read: distance along the bridge from its start (the beam's left support, a modes file's x_m[0]), m; negative: the middle", Slot::XOut);
    t.real(
        "w_out",
        (Output, Continuous, Initial::Calculated),
        None,
        "m",
        "Deflection at x_out, m, downward positive",
        Slot::OutDeflection,
    );
    for k in 0..MAX_MODES {
        t.real(
            format!("q{}", k + 1),
            (Local, Continuous, Initial::Calculated),
            None,
            "m",
            format!(
                "Modal coordinate {} (midspan-scaled deflection of mode {}), m, downward",
                k + 1,
                k + 1
            ),
            Slot::Q(k),
        )
        .nominal = Some(1e-3);
    }
    for k in 0..MAX_MODES {
        t.real(
            format!("q{}_dot", k + 1),
            (Local, Continuous, Initial::Calculated),
            None,
            "m/s",
            format!("Rate of modal coordinate {}", k + 1),
            Slot::Qd(k),
        )
        .nominal = Some(1e-2);
    }
    for k in 0..2 * MAX_MODES {
        let state = if k < MAX_MODES {
            format!("q{}", k + 1)
        } else {
            format!("q{}_dot", k - MAX_MODES + 1)
        };
        let svr = t
            .variables()
            .iter()
            .position(|x| x.name == state)
            .expect("states first") as u32;
        t.real(
            format!("der({state})"),
            (Local, Continuous, Initial::Calculated),
            None,
            if k < MAX_MODES { "m/s" } else { "m/s2" },
            format!("Time derivative of {state}"),
            Slot::Der(k),
        )
        .derivative_of = Some(svr);
    }
    // Appended, so that the value references of the variables before them stay.
    for k in 0..MAX_EFFECTS {
        t.real(
            format!("effect{}", k + 1),
            (Output, Continuous, Initial::Calculated),
            None,
            // no declared unit: the effect's own (a file's `unit`; the beam's N·m or N)
            "",
            format!(
                "Load effect {} by the mode-acceleration method (exact in statics: Σ influence·F plus the modes' dynamic part): a modes file's effects[{k}] in its unit and sign convention (0 if it has fewer); the beam's {}; see the documentation",
                k + 1,
                match k {
                    0 => "M_out: bending moment at x_out, N·m, sagging positive (sections = N: the moment at the first of N sections)",
                    1 => "V_out: shear force at x_out, N, V = dM/dx (sections = N: the moment at the second section)",
                    2 => "R_left: left support reaction, N, upward (sections = N: the moment at the third section)",
                    3 => "R_right: right support reaction, N, upward (sections = N: the moment at the fourth section)",
                    _ => "0 (sections = N: the moment at a further section, N·m)",
                }
            ),
            Slot::Effect(k),
        );
    }
    t.integer(
        "sections",
        (Parameter, Fixed, Initial::Exact),
        Some(0),
        format!("The beam's effects: 0, M_out and V_out at x_out, R_left and R_right (effect1..effect4); 1 to {MAX_EFFECTS}, the sagging moment at that many sections k·L/(N+1) of the span (effect1..effectN, an envelope). A modes file gives its own effects"),
        Slot::Sections,
    );
    let (mut v, slots) = t.finish();
    for x in v.iter_mut() {
        match x.name.as_str() {
            "L" | "EI" | "mu" => x.min = Some(0.0),
            "zeta" => {
                x.min = Some(0.0);
                x.max = Some(10.0);
            }
            "n_modes" => {
                x.min = Some(1.0);
                x.max = Some(MAX_MODES as f64);
            }
            "sections" => {
                x.min = Some(0.0);
                x.max = Some(MAX_EFFECTS as f64);
            }
            _ => {}
        }
    }
    (v, slots)
}

fn structure(v: &[Variable], slots: &[Slot]) -> (Vec<Unknown>, Vec<Unknown>, Vec<Unknown>) {
    use DependencyKind::Dependent;
    let vr = |s: Slot| slots.iter().position(|x| *x == s).expect("in the table") as u32;
    let modes = |deps: &mut Vec<(u32, DependencyKind)>| {
        deps.extend((0..MAX_MODES).map(|k| (vr(Slot::Q(k)), Dependent)))
    };
    let outputs = v
        .iter()
        .zip(slots)
        .filter(|(x, _)| x.causality == Causality::Output)
        .map(|(x, &s)| {
            let mut deps = Vec::new();
            match s {
                Slot::Deck(i) => deps.push((vr(Slot::Position(i)), Dependent)),
                Slot::MidMoment | Slot::Effect(_) => deps.extend((0..N_LOADS).flat_map(|i| {
                    [
                        (vr(Slot::Load(i)), Dependent),
                        (vr(Slot::Position(i)), Dependent),
                    ]
                })),
                _ => {}
            }
            modes(&mut deps);
            deps.sort_by_key(|d| d.0);
            Unknown {
                vr: x.vr,
                deps: Some(deps),
            }
        })
        .collect();
    let derivatives = (0..2 * MAX_MODES)
        .map(|k| {
            let m = k % MAX_MODES;
            let mut deps = vec![(vr(Slot::Qd(m)), Dependent)];
            if k >= MAX_MODES {
                deps.push((vr(Slot::Q(m)), Dependent));
                deps.extend((0..N_LOADS).flat_map(|i| {
                    [
                        (vr(Slot::Load(i)), Dependent),
                        (vr(Slot::Position(i)), Dependent),
                    ]
                }));
            }
            deps.sort_by_key(|d| d.0);
            Unknown {
                vr: vr(Slot::Der(k)),
                deps: Some(deps),
            }
        })
        .collect();
    let initial = v
        .iter()
        .filter(|x| x.initial == Initial::Calculated)
        .map(|x| Unknown {
            vr: x.vr,
            deps: None,
        })
        .collect();
    (outputs, derivatives, initial)
}

fn tables() -> &'static ModelTables<Slot> {
    static T: OnceLock<ModelTables<Slot>> = OnceLock::new();
    T.get_or_init(|| {
        let (v, slots) = build();
        let (outputs, derivatives, initial) = structure(&v, &slots);
        let info = ModelInfo::new(
            (
                MODEL_IDENTIFIER,
                "Simply supported Euler-Bernoulli beam, or a bridge given by the modes and load effects of its finite-element model, by modal superposition under up to 32 moving loads (8 trucks), for coupling with TimberTruck",
                env!("CARGO_PKG_VERSION"),
            ),
            // state format 2: x_out, modes_file and its JSON text added; 3: sections.
            (*b"TTBRIDGE", 3),
            (v, UNITS),
            0,
            (outputs, derivatives, initial),
            (0.0, 3.0, 1e-3),
            Capabilities {
                max_output_derivative_order: 0,
                can_interpolate_inputs: false,
                provides_directional_derivative: false,
                // Needed: the layer's input watch asks for a solver restart there when an
                // importer changes the loads behind its solver (fmi2::instance::InputWatch).
                completed_integrator_step_not_needed: false,
            },
        );
        ModelTables { info, slots }
    })
}

pub fn info() -> &'static ModelInfo {
    &tables().info
}

pub fn table() -> &'static [Variable] {
    &info().variables
}

pub fn slots() -> &'static [Slot] {
    &tables().slots
}

pub fn by_name(name: &str) -> Option<&'static Variable> {
    tables().by_name(name)
}
