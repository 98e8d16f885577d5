//! The native coupling master: TimberTruck and a bridge FMU (ours or any other with the
//! bridge fixture's variable names) through their C ABI, with the schemes of the Python
//! master in tests/python/coupling.py, which stays as the independent check:
//!
//! - Jacobi: both FMUs get the other's outputs at t_k and step;
//! - Gauss–Seidel: the truck steps on the deck displacement at t_k, the bridge then on the
//!   truck's forces and positions at t_k+1;
//! - iterated: Gauss–Seidel repeated with fmi2GetFMUstate/fmi2SetFMUstate rollback until the
//!   deck displacement the truck assumed at t_k+1 equals the one the bridge returns (Aitken
//!   relaxation); the truck gets the deck displacement as a ramp over the step
//!   (fmi2SetRealInputDerivatives), the bridge the step's mean force at the mean position and,
//!   after its step, the end positions, at which it returns the deck displacement.
//!
//! Wiring: truck F1..F4, x1..x4 → bridge F1..F4, x1..x4; bridge w1..w4 → truck z1..z4.

use std::ffi::c_int;
use std::time::Instant;

pub mod bundle;
pub mod couple;

use crate::importer::{Fmu, Instance, State};

/// What the master, the studies and the command report: text for the user (the importer's
/// typed [`crate::importer::Error`]s become their text).
pub type Result<T = ()> = std::result::Result<T, String>;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scheme {
    Jacobi,
    GaussSeidel,
    Iterated,
}

impl Scheme {
    pub fn parse(s: &str) -> Result<Scheme> {
        match s {
            "jacobi" => Ok(Scheme::Jacobi),
            "gauss-seidel" => Ok(Scheme::GaussSeidel),
            "iterated" => Ok(Scheme::Iterated),
            o => Err(format!(
                "unknown scheme '{o}': jacobi, gauss-seidel or iterated"
            )),
        }
    }
}

/// One coupled run: one or more trucks (a convoy: each with its own settings, e.g. x_start,
/// load_fraction, tyre_liftoff) on one bridge.
#[derive(Clone, Debug)]
pub struct Case {
    pub name: String,
    pub trucks: Vec<Vec<(String, f64)>>,
    pub bridge: Vec<(String, f64)>,
    /// The bridge's String parameters (e.g. modes_file).
    pub bridge_texts: Vec<(String, String)>,
    pub h: f64,
    pub t_end: f64,
    pub scheme: Scheme,
    /// Road coordinates (m) between which each axle group's force statistics are taken
    /// (written beside the history, see [`window_stats`]); None: none written.
    pub window: Option<(f64, f64)>,
    /// Deck displacement change (m) that ends the iteration.
    pub tol: f64,
    pub max_iter: usize,
}

/// Columns of a run's history, one row per communication point: these three, then for each
/// truck k (1-based) the [`TRUCK_COLUMNS`] named `<column>@k`, e.g. `F1@2` (the static loads
/// are constant columns: one value per row, not packed into rows).
///
/// `w_mid_static` and `w_out_static`: the deflection (m, downward) of the trucks' static axle
/// loads at the same positions, at the middle and at the bridge's section `x_out` (`w_out`
/// its dynamic deflection there), the references of the dynamic amplification. For a bridge
/// by modes (`modes_file`) by the modal static sum of its modes
/// ([`crate::bridge::modes::ModalBridge::static_deflection`]), for a bridge with the beam's
/// parameters (L, EI, x0) by the beam's closed form; NaN for any other bridge (and `w_out`
/// NaN for a bridge without it).
///
/// Then, for a bridge with load effects (Bridge.fmu's `effect1..effect8`) whose static
/// references the master knows (ours, beam or modes file), per effect NAME (the file's
/// names; the beam's M_out, V_out, R_left, R_right or M_x<ξ>) `effect:NAME`, its dynamic
/// value, and `effect:NAME_static`, that of the trucks' static axle loads at the same
/// positions from its influence line (see [`effect_columns`]).
pub const COLUMNS: [&str; 6] = [
    "t",
    "w_mid",
    "w_mid_static",
    "w_out",
    "w_out_static",
    "iterations",
];
pub const TRUCK_COLUMNS: [&str; 16] = [
    "F1",
    "F2",
    "F3",
    "F4",
    "x1",
    "x2",
    "x3",
    "x4",
    "contact1",
    "contact2",
    "contact3",
    "contact4",
    "F1_static",
    "F2_static",
    "F3_static",
    "F4_static",
];

pub struct History {
    /// Column names, in order (see [`COLUMNS`]).
    pub names: Vec<String>,
    pub rows: Vec<f64>,
    /// Time spent in the FMUs' fmi2DoStep calls, s (the rest is the master's own share).
    pub fmu_step_seconds: f64,
    pub steps: usize,
}

impl History {
    pub fn columns(&self) -> usize {
        self.names.len()
    }
}

/// The history's column names for `n_trucks` trucks.
pub fn column_names(n_trucks: usize) -> Vec<String> {
    let mut v: Vec<String> = COLUMNS.iter().map(|c| c.to_string()).collect();
    for k in 1..=n_trucks {
        v.extend(TRUCK_COLUMNS.iter().map(|c| format!("{c}@{k}")));
    }
    v
}

fn names(prefix: &str, from: usize) -> Vec<String> {
    (from + 1..=from + 4)
        .map(|i| format!("{prefix}{i}"))
        .collect()
}

/// The value references of one truck and of its four loads on the bridge.
struct Wires {
    t_f: Vec<u32>,
    t_x: Vec<u32>,
    t_z: Vec<u32>,
    t_c: Vec<u32>,
    b_fx: Vec<u32>,
    b_x: Vec<u32>,
    b_w: Vec<u32>,
}

/// Per truck: its forces, positions, deck displacement and contact flags now.
#[derive(Clone, Copy, Default)]
struct Signals {
    f: [f64; 4],
    x: [f64; 4],
    w: [f64; 4],
    c: [c_int; 4],
}

fn concat(a: &[f64; 4], b: &[f64; 4]) -> [f64; 8] {
    std::array::from_fn(|i| if i < 4 { a[i] } else { b[i - 4] })
}

/// The instances of one run and how they are wired.
struct Fmus<'f> {
    trucks: Vec<Instance<'f>>,
    bridge: Instance<'f>,
    wires: Vec<Wires>,
    /// Time spent in fmi2DoStep, s.
    in_steps: std::cell::Cell<f64>,
}

impl Fmus<'_> {
    fn step(&self, inst: &Instance, t: f64, h: f64) -> Result {
        let t0 = Instant::now();
        let r = inst.step(t, h);
        self.in_steps
            .set(self.in_steps.get() + t0.elapsed().as_secs_f64());
        Ok(r?)
    }

    /// Reads every truck's forces and positions (and, if `deck`, the deck displacements).
    fn read(&self, sig: &mut [Signals], deck: bool) -> Result {
        for ((tr, w), s) in self.trucks.iter().zip(&self.wires).zip(sig.iter_mut()) {
            tr.get(&w.t_f, &mut s.f)?;
            tr.get(&w.t_x, &mut s.x)?;
            if deck {
                self.bridge.get(&w.b_w, &mut s.w)?;
            }
        }
        Ok(())
    }

    /// Jacobi: both sides step on the other's outputs at t_k.
    fn jacobi(&self, sig: &mut [Signals], t: f64, h: f64) -> Result {
        for ((tr, w), s) in self.trucks.iter().zip(&self.wires).zip(sig.iter()) {
            tr.set(&w.t_z, &s.w)?;
            self.bridge.set(&w.b_fx, &concat(&s.f, &s.x))?;
        }
        for tr in &self.trucks {
            self.step(tr, t, h)?;
        }
        self.step(&self.bridge, t, h)?;
        self.read(sig, true)
    }

    /// Gauss–Seidel: the trucks step on the deck displacement at t_k, the bridge on their
    /// forces and positions at t_k+1.
    fn gauss_seidel(&self, sig: &mut [Signals], t: f64, h: f64) -> Result {
        for ((tr, w), s) in self.trucks.iter().zip(&self.wires).zip(sig.iter_mut()) {
            tr.set(&w.t_z, &s.w)?;
            self.step(tr, t, h)?;
            tr.get(&w.t_f, &mut s.f)?;
            tr.get(&w.t_x, &mut s.x)?;
            self.bridge.set(&w.b_fx, &concat(&s.f, &s.x))?;
        }
        self.step(&self.bridge, t, h)?;
        for (w, s) in self.wires.iter().zip(sig.iter_mut()) {
            self.bridge.get(&w.b_w, &mut s.w)?;
        }
        Ok(())
    }
}

/// What the iterated scheme keeps from step to step: the saved states (overwritten in place)
/// and the buffers of the fixed point over all 4N deck displacements.
struct Iteration<'i> {
    states: Option<(Vec<State<'i>>, State<'i>)>,
    /// Deck displacements at t_k, the guess for t_k+1, what the bridge returned, residuals.
    w0: Vec<f64>,
    guess: Vec<f64>,
    w1: Vec<f64>,
    r: Vec<f64>,
    r_prev: Vec<f64>,
}

impl<'i> Iteration<'i> {
    fn new(n_trucks: usize) -> Self {
        let v = || vec![0.0; 4 * n_trucks];
        Iteration {
            states: None,
            w0: v(),
            guess: v(),
            w1: v(),
            r: v(),
            r_prev: v(),
        }
    }

    /// Saves every instance's state (into the states of the previous step, if any).
    fn save(&mut self, f: &'i Fmus<'i>) -> Result {
        match &mut self.states {
            Some((ts, b)) => {
                for (tr, st) in f.trucks.iter().zip(ts.iter_mut()) {
                    tr.save_into(st)?;
                }
                Ok(f.bridge.save_into(b)?)
            }
            None => {
                self.states = Some((
                    f.trucks
                        .iter()
                        .map(|tr| tr.save())
                        .collect::<crate::importer::Result<_>>()?,
                    f.bridge.save()?,
                ));
                Ok(())
            }
        }
    }

    fn restore(&self, f: &Fmus) -> Result {
        let (ts, b) = self
            .states
            .as_ref()
            .expect("saved before the first restore");
        for (tr, st) in f.trucks.iter().zip(ts) {
            tr.restore(st)?;
        }
        Ok(f.bridge.restore(b)?)
    }

    /// One step of Gauss–Seidel iterated to the fixed point of the deck displacement at
    /// t_k+1 (Aitken relaxation, rollback by FMU state); returns the iterations taken.
    fn step(&mut self, f: &'i Fmus<'i>, sig: &mut [Signals], t: f64, case: &Case) -> Result<usize> {
        let h = case.h;
        self.save(f)?;
        let before = sig.to_vec();
        // First guess: the deck displacement held (robust where an axle enters the span and
        // its deck displacement jumps).
        for (j, s) in before.iter().enumerate() {
            self.w0[4 * j..4 * j + 4].copy_from_slice(&s.w);
        }
        self.guess.copy_from_slice(&self.w0);
        let mut omega = 0.5;
        let mut have_prev = false;
        let mut it = 0;
        loop {
            it += 1;
            for (j, ((tr, w), s)) in f
                .trucks
                .iter()
                .zip(&f.wires)
                .zip(sig.iter_mut())
                .enumerate()
            {
                let (w0, guess) = (&self.w0[4 * j..4 * j + 4], &self.guess[4 * j..4 * j + 4]);
                tr.set(&w.t_z, w0)?;
                let rates: [f64; 4] = std::array::from_fn(|i| (guess[i] - w0[i]) / h);
                tr.set_input_rates(&w.t_z, &rates)?;
                f.step(tr, t, h)?;
                tr.get(&w.t_f, &mut s.f)?;
                tr.get(&w.t_x, &mut s.x)?;
                // The bridge steps on the step's mean force at the mean position.
                let b = &before[j];
                let mean: [f64; 8] = std::array::from_fn(|i| {
                    if i < 4 {
                        (b.f[i] + s.f[i]) / 2.0
                    } else {
                        (b.x[i - 4] + s.x[i - 4]) / 2.0
                    }
                });
                f.bridge.set(&w.b_fx, &mean)?;
            }
            f.step(&f.bridge, t, h)?;
            // w has direct feedthrough from x: read the deck displacement where the axles are now.
            for (j, (w, s)) in f.wires.iter().zip(sig.iter()).enumerate() {
                f.bridge.set(&w.b_x, &s.x)?;
                f.bridge.get(&w.b_w, &mut self.w1[4 * j..4 * j + 4])?;
            }
            for ((ri, a), b) in self.r.iter_mut().zip(&self.w1).zip(&self.guess) {
                *ri = a - b;
            }
            let res = self.r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            if res < case.tol {
                for (j, s) in sig.iter_mut().enumerate() {
                    s.w.copy_from_slice(&self.w1[4 * j..4 * j + 4]);
                }
                return Ok(it);
            }
            if it == case.max_iter {
                return Err(format!("{}: t = {t:.4} s: the coupling iteration did not converge in {} iterations (residual {res:.3e} m)", case.name, case.max_iter));
            }
            // Aitken's dynamic relaxation of the guess.
            if have_prev {
                let (mut den, mut num) = (0.0, 0.0);
                for (a, b) in self.r.iter().zip(&self.r_prev) {
                    let d = a - b;
                    den += d * d;
                    num += b * d;
                }
                if den > 0.0 {
                    omega = -omega * num / den;
                }
            }
            for (g, v) in self.guess.iter_mut().zip(&self.r) {
                *g += omega * v;
            }
            self.r_prev.copy_from_slice(&self.r);
            have_prev = true;
            self.restore(f)?;
        }
    }
}

/// The history's columns of effects named `names`: `effect:NAME` and `effect:NAME_static`.
pub fn effect_columns(names: &[String]) -> Vec<String> {
    names
        .iter()
        .flat_map(|n| [format!("effect:{n}"), format!("effect:{n}_static")])
        .collect()
}

/// What the static references are computed from.
enum StaticBridge {
    /// The beam and its effects (by `sections`, an envelope when > 0).
    Beam(
        crate::bridge::beam::Beam,
        Vec<crate::bridge::beam::BeamEffect>,
        bool,
    ),
    /// The modes, the road coordinate of x_m[0].
    Modes(crate::bridge::modes::ModalBridge, f64),
}

impl StaticBridge {
    /// The bridge from its parameters after initialization: its modes file if one is set
    /// (relative names in the bridge FMU's resources, as the FMU reads them), else the beam of
    /// L, EI and x0 if it has them. Also the road coordinates of its middle and of x_out.
    fn of(
        bridge: &Fmu,
        inst: &Instance,
        texts: &[(String, String)],
    ) -> Result<Option<(StaticBridge, f64, f64)>> {
        let Ok(vrs) = bridge.vr_array(["L", "EI", "x0"]) else {
            return Ok(None);
        };
        let mut v = [0.0; 3];
        inst.get(&vrs, &mut v)?;
        let x_out = match bridge.vr("x_out") {
            Ok(vr) => {
                let mut x = [0.0];
                inst.get(&[vr], &mut x)?;
                x[0]
            }
            Err(_) => -1.0,
        };
        let file = texts
            .iter()
            .rev()
            .find(|(k, _)| k == "modes_file")
            .map(|(_, v)| v.as_str())
            .filter(|f| !f.trim().is_empty());
        let (sb, length) = match file {
            Some(f) => {
                let path =
                    crate::truck::road::resolve_profile_path(f, Some(&bridge.resource_dir()));
                let m = crate::bridge::modes::ModalBridge::read(&path)?;
                let length = m.length();
                (StaticBridge::Modes(m, v[2]), length)
            }
            None => {
                // the beam's effects as Bridge.fmu defines them from x_out and `sections`
                let sections = match bridge.vr("sections") {
                    Ok(vr) => {
                        let mut n = [0];
                        inst.get_int(&[vr], &mut n)?;
                        n[0].max(0) as usize
                    }
                    Err(_) => 0,
                };
                let section = crate::bridge::section_position(0.0, v[0], x_out);
                let effects = crate::bridge::beam::beam_effects(v[0], section, sections);
                let beam = crate::bridge::beam::Beam {
                    span: v[0],
                    ei: v[1],
                    x0: v[2],
                    ..crate::bridge::DEFAULT_BEAM
                };
                (StaticBridge::Beam(beam, effects, sections > 0), v[0])
            }
        };
        let (mid, out) = (
            crate::bridge::section_position(v[2], length, -1.0),
            crate::bridge::section_position(v[2], length, x_out),
        );
        Ok(Some((sb, mid, out)))
    }

    /// The names of its load effects, in the order of effect1, effect2, ….
    fn effect_names(&self) -> Vec<String> {
        match self {
            StaticBridge::Beam(_, e, envelope) => e.iter().map(|e| e.name(*envelope)).collect(),
            StaticBridge::Modes(m, _) => m.effects.iter().map(|e| e.name.clone()).collect(),
        }
    }

    /// The static value of effect k of loads `f` at road coordinates `x` (its influence line).
    fn effect(&self, k: usize, f: &[f64], x: &[f64]) -> f64 {
        match self {
            StaticBridge::Beam(b, e, _) => f
                .iter()
                .zip(x)
                .map(|(fi, &xi)| fi * e[k].influence(b, xi))
                .sum(),
            // (the path coordinates one by one: this runs at every communication point)
            StaticBridge::Modes(m, x0) => f
                .iter()
                .zip(x)
                .filter_map(|(fi, &xi)| {
                    m.locate(m.path_coordinate(*x0, xi))
                        .map(|p| fi * m.influence_at(k, &p))
                })
                .sum(),
        }
    }

    /// The static deflection at road coordinate `at` of loads `f` at road coordinates `x`.
    fn deflection(&self, at: f64, f: &[f64], x: &[f64]) -> f64 {
        match self {
            StaticBridge::Beam(b, ..) => b.static_deflection(at, f, x),
            StaticBridge::Modes(m, x0) => {
                let path: Vec<f64> = x.iter().map(|&p| m.path_coordinate(*x0, p)).collect();
                m.static_deflection(m.path_coordinate(*x0, at), f, &path)
            }
        }
    }
}

/// Axle group `axle` (0..4) of truck `truck` (0-based): its force statistics (the FMU's
/// definition, [`crate::truck::stats::summarise`]) over the communication points where it
/// is between road coordinates `from` and `to`; None if it never is.
pub fn window_stats(
    h: &History,
    truck: usize,
    axle: usize,
    from: f64,
    to: f64,
) -> Option<crate::truck::stats::Summary> {
    let col = |name: &str| {
        h.names
            .iter()
            .position(|n| *n == format!("{name}{}@{}", axle + 1, truck + 1))
            .expect("a column of the history")
    };
    let st = h
        .names
        .iter()
        .position(|n| *n == format!("F{}_static@{}", axle + 1, truck + 1))
        .expect("a column of the history");
    let (cf, cx, cc, nc) = (col("F"), col("x"), col("contact"), h.columns());
    let (mut t, mut f, mut c) = (Vec::new(), Vec::new(), Vec::new());
    for row in h.rows.chunks_exact(nc) {
        if row[cx] >= from && row[cx] <= to {
            t.push(row[0]);
            f.push(row[cf]);
            c.push(row[cc] != 0.0);
        }
    }
    let f_static = h.rows.get(st).copied()?;
    (!t.is_empty()).then(|| crate::truck::stats::summarise(&t, &f, &c, f_static))
}

pub fn cosimulate(truck: &Fmu, bridge: &Fmu, case: &Case) -> Result<History> {
    let n_trucks = case.trucks.len();
    if n_trucks == 0 {
        return Err(format!("{}: no truck", case.name));
    }
    let mut wires = Vec::new();
    for k in 0..n_trucks {
        let mut b_fx = bridge.vrs(&names("F", 4 * k))?;
        b_fx.extend(bridge.vrs(&names("x", 4 * k))?);
        wires.push(Wires {
            t_f: truck.vrs(&names("F", 0))?,
            t_x: truck.vrs(&names("x", 0))?,
            t_z: truck.vrs(&names("z", 0))?,
            t_c: truck.vrs(&names("contact", 0))?,
            b_fx,
            b_x: bridge.vrs(&names("x", 4 * k))?,
            b_w: bridge.vrs(&names("w", 4 * k))?,
        });
    }
    let b_mid = [bridge.vr("w_mid")?];
    let statics_vr = truck.vr_array(["F1_static", "F2_static", "F3_static", "F4_static"])?;
    let f = Fmus {
        trucks: (0..n_trucks)
            .map(|k| truck.instantiate(&format!("truck{}", k + 1)))
            .collect::<crate::importer::Result<_>>()?,
        bridge: bridge.instantiate("bridge")?,
        wires,
        in_steps: std::cell::Cell::new(0.0),
    };
    let n = (case.t_end / case.h).round() as usize;
    // The run ends after n steps: that is the FMUs' stop time.
    let stop = Some(n as f64 * case.h);
    for (tr, values) in f.trucks.iter().zip(&case.trucks) {
        tr.initialize(values, stop)?;
    }
    f.bridge.setup(stop)?;
    f.bridge.set_values(&case.bridge)?;
    for (k, v) in &case.bridge_texts {
        f.bridge.set_string(k, v)?;
    }
    f.bridge.enter_initialization()?;
    f.bridge.exit_initialization()?;
    let mut statics = vec![[0.0; 4]; n_trucks];
    for (tr, st) in f.trucks.iter().zip(statics.iter_mut()) {
        tr.get(&statics_vr, st)?;
    }
    let reference = StaticBridge::of(bridge, &f.bridge, &case.bridge_texts)?;
    // The static deflections at the middle and at x_out of every truck's static loads.
    let statics_at = |sig: &[Signals]| -> [f64; 2] {
        let Some((b, mid, out)) = &reference else {
            return [f64::NAN; 2];
        };
        [*mid, *out].map(|at| {
            sig.iter()
                .zip(&statics)
                .map(|(s, st)| b.deflection(at, st, &s.x))
                .sum()
        })
    };
    let b_out = bridge.vr("w_out").ok();
    // The load effects: those the bridge outputs and whose static references are known.
    let effect_names = match &reference {
        Some((b, ..)) if bridge.vr("effect1").is_ok() => b.effect_names(),
        _ => Vec::new(),
    };
    let b_effects = bridge.vrs(
        &(1..=effect_names.len())
            .map(|k| format!("effect{k}"))
            .collect::<Vec<_>>(),
    )?;
    let mut effects = vec![0.0; b_effects.len()];
    let mut sig = vec![Signals::default(); n_trucks];
    f.read(&mut sig, true)?;
    let mut names = column_names(n_trucks);
    names.extend(effect_columns(&effect_names));
    let mut rows = Vec::with_capacity((n + 1) * names.len());
    let (mut mid, mut out) = ([0.0], [f64::NAN]);
    let mut push = |rows: &mut Vec<f64>, k: usize, it: usize, sig: &mut [Signals]| -> Result {
        f.bridge.get(&b_mid, &mut mid)?;
        if let Some(vr) = b_out {
            f.bridge.get(&[vr], &mut out)?;
        }
        let [sm, so] = statics_at(sig);
        rows.extend_from_slice(&[k as f64 * case.h, mid[0], sm, out[0], so, it as f64]);
        for ((s, st), (tr, w)) in sig
            .iter_mut()
            .zip(&statics)
            .zip(f.trucks.iter().zip(&f.wires))
        {
            tr.get_bool(&w.t_c, &mut s.c)?;
            rows.extend_from_slice(&s.f);
            rows.extend_from_slice(&s.x);
            rows.extend(s.c.iter().map(|&c| c as f64));
            rows.extend_from_slice(st);
        }
        if !b_effects.is_empty() {
            f.bridge.get(&b_effects, &mut effects)?;
            let (b, ..) = reference.as_ref().expect("effects only with a reference");
            for (k, e) in effects.iter().enumerate() {
                let stat: f64 = sig
                    .iter()
                    .zip(&statics)
                    .map(|(s, st)| b.effect(k, st, &s.x))
                    .sum();
                rows.extend_from_slice(&[*e, stat]);
            }
        }
        Ok(())
    };
    push(&mut rows, 0, 0, &mut sig)?;
    let mut iteration = Iteration::new(n_trucks);
    for k in 0..n {
        let t = k as f64 * case.h;
        let it = match case.scheme {
            Scheme::Jacobi => f.jacobi(&mut sig, t, case.h).map(|_| 1)?,
            Scheme::GaussSeidel => f.gauss_seidel(&mut sig, t, case.h).map(|_| 1)?,
            Scheme::Iterated => iteration.step(&f, &mut sig, t, case)?,
        };
        push(&mut rows, k + 1, it, &mut sig)?;
    }
    drop(iteration);
    Ok(History {
        names,
        rows,
        fmu_step_seconds: f.in_steps.get(),
        steps: n,
    })
}
