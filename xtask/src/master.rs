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

use crate::import::{Fmu, Instance};
use crate::util::Result;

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
            o => Err(format!("unknown scheme '{o}': jacobi, gauss-seidel or iterated")),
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
    pub h: f64,
    pub t_end: f64,
    pub scheme: Scheme,
    /// Deck displacement change (m) that ends the iteration.
    pub tol: f64,
    pub max_iter: usize,
}

/// Columns of a run's history, one row per communication point: these three, then for each
/// truck k the 13 of [`TRUCK_COLUMNS`] (F_static: the static load of axle group 1..4 in the
/// first four rows, 0 below).
pub const COLUMNS: [&str; 3] = ["t", "w_mid", "iterations"];
pub const TRUCK_COLUMNS: [&str; 13] = ["F1", "F2", "F3", "F4", "x1", "x2", "x3", "x4", "contact1", "contact2", "contact3", "contact4", "F_static"];

pub struct History {
    pub columns: usize,
    pub rows: Vec<f64>,
    /// Time spent in the FMUs' fmi2DoStep calls, s (the rest is the master's own share).
    pub fmu_step_seconds: f64,
    pub steps: usize,
}

fn names(prefix: &str, from: usize) -> Vec<String> {
    (from + 1..=from + 4).map(|i| format!("{prefix}{i}")).collect()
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

pub fn cosimulate(truck: &Fmu, bridge: &Fmu, case: &Case) -> Result<History> {
    let n_trucks = case.trucks.len();
    if n_trucks == 0 {
        return Err(format!("{}: no truck", case.name));
    }
    let trs: Vec<Instance> = (0..n_trucks).map(|k| truck.instantiate(&format!("truck{}", k + 1))).collect::<Result<_>>()?;
    let br = bridge.instantiate("bridge")?;
    let n = (case.t_end / case.h).round() as usize;
    // The run ends after n steps: that is the FMUs' stop time.
    let stop = Some(n as f64 * case.h);
    for (tr, values) in trs.iter().zip(&case.trucks) {
        tr.initialize(values, stop)?;
    }
    br.initialize(&case.bridge, stop)?;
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
    let statics_vr = truck.vrs(&names("F", 0).iter().map(|n| format!("{n}_static")).collect::<Vec<_>>())?;
    let mut statics = vec![[0.0; 4]; n_trucks];
    for (tr, st) in trs.iter().zip(statics.iter_mut()) {
        tr.get(&statics_vr, st)?;
    }
    let mut sig = vec![Signals::default(); n_trucks];
    for ((tr, w), s) in trs.iter().zip(&wires).zip(sig.iter_mut()) {
        tr.get(&w.t_f, &mut s.f)?;
        tr.get(&w.t_x, &mut s.x)?;
        tr.get_bool(&w.t_c, &mut s.c)?;
        br.get(&w.b_w, &mut s.w)?;
    }
    let mut mid = [0.0];
    br.get(&b_mid, &mut mid)?;
    let columns = COLUMNS.len() + TRUCK_COLUMNS.len() * n_trucks;
    let mut rows = Vec::with_capacity((n + 1) * columns);
    let push = |rows: &mut Vec<f64>, k: usize, mid: f64, it: usize, sig: &[Signals]| {
        rows.extend_from_slice(&[k as f64 * case.h, mid, it as f64]);
        for (s, st) in sig.iter().zip(&statics) {
            rows.extend_from_slice(&s.f);
            rows.extend_from_slice(&s.x);
            rows.extend(s.c.iter().map(|&c| c as f64));
            rows.push(if k < 4 { st[k] } else { 0.0 });
        }
    };
    push(&mut rows, 0, mid[0], 0, &sig);
    let mut in_fmus = 0.0;
    let mut timed = |inst: &Instance, t: f64, h: f64| -> Result {
        let t0 = std::time::Instant::now();
        let r = inst.step(t, h);
        in_fmus += t0.elapsed().as_secs_f64();
        r
    };
    let mut states: Option<(Vec<crate::import::State>, crate::import::State)> = None;
    let h = case.h;
    // Buffers of the iteration, over all 4N deck displacements.
    let (mut w0, mut guess) = (Vec::with_capacity(4 * n_trucks), Vec::with_capacity(4 * n_trucks));
    let (mut w1, mut r, mut r_prev) = (vec![0.0; 4 * n_trucks], vec![0.0; 4 * n_trucks], vec![0.0; 4 * n_trucks]);
    for k in 0..n {
        let t = k as f64 * h;
        let before = sig.clone();
        let mut it = 1;
        match case.scheme {
            Scheme::Jacobi => {
                for ((tr, w), (s, b)) in trs.iter().zip(&wires).zip(sig.iter().zip(&before)) {
                    tr.set(&w.t_z, &s.w)?;
                    br.set(&w.b_fx, &concat(&b.f, &b.x))?;
                }
                for tr in &trs {
                    timed(tr, t, h)?;
                }
                timed(&br, t, h)?;
                for ((tr, w), s) in trs.iter().zip(&wires).zip(sig.iter_mut()) {
                    tr.get(&w.t_f, &mut s.f)?;
                    tr.get(&w.t_x, &mut s.x)?;
                    br.get(&w.b_w, &mut s.w)?;
                }
            }
            Scheme::GaussSeidel => {
                for ((tr, w), s) in trs.iter().zip(&wires).zip(sig.iter_mut()) {
                    tr.set(&w.t_z, &s.w)?;
                    timed(tr, t, h)?;
                    tr.get(&w.t_f, &mut s.f)?;
                    tr.get(&w.t_x, &mut s.x)?;
                    br.set(&w.b_fx, &concat(&s.f, &s.x))?;
                }
                timed(&br, t, h)?;
                for (w, s) in wires.iter().zip(sig.iter_mut()) {
                    br.get(&w.b_w, &mut s.w)?;
                }
            }
            Scheme::Iterated => {
                // States saved once per run and overwritten in place every step.
                match &mut states {
                    Some((ts, b)) => {
                        for (tr, st) in trs.iter().zip(ts.iter_mut()) {
                            tr.save_into(st)?;
                        }
                        br.save_into(b)?;
                    }
                    None => states = Some((trs.iter().map(|tr| tr.save()).collect::<Result<_>>()?, br.save()?)),
                }
                let (s_t, s_b) = states.as_ref().expect("saved");
                // First guess: the deck displacement held (robust where an axle enters the
                // span and its deck displacement jumps). The fixed point is over all 4N.
                w0.clear();
                w0.extend(before.iter().flat_map(|s| s.w));
                guess.clear();
                guess.extend_from_slice(&w0);
                let mut omega = 0.5;
                let mut have_prev = false;
                it = 0;
                loop {
                    it += 1;
                    for (j, ((tr, w), s)) in trs.iter().zip(&wires).zip(sig.iter_mut()).enumerate() {
                        tr.set(&w.t_z, &w0[4 * j..4 * j + 4])?;
                        let rates: [f64; 4] = std::array::from_fn(|i| (guess[4 * j + i] - w0[4 * j + i]) / h);
                        tr.set_input_rates(&w.t_z, &rates)?;
                        timed(tr, t, h)?;
                        tr.get(&w.t_f, &mut s.f)?;
                        tr.get(&w.t_x, &mut s.x)?;
                        let b = &before[j];
                        let mut mean = [0.0; 8];
                        for i in 0..4 {
                            mean[i] = (b.f[i] + s.f[i]) / 2.0;
                            mean[4 + i] = (b.x[i] + s.x[i]) / 2.0;
                        }
                        br.set(&w.b_fx, &mean)?;
                    }
                    timed(&br, t, h)?;
                    // w has direct feedthrough from x: read the deck displacement where the
                    // axles are now.
                    for (j, (w, s)) in wires.iter().zip(sig.iter()).enumerate() {
                        br.set(&w.b_x, &s.x)?;
                        br.get(&w.b_w, &mut w1[4 * j..4 * j + 4])?;
                    }
                    for ((ri, a), b) in r.iter_mut().zip(&w1).zip(&guess) {
                        *ri = a - b;
                    }
                    let res = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                    if res < case.tol {
                        for (j, s) in sig.iter_mut().enumerate() {
                            s.w.copy_from_slice(&w1[4 * j..4 * j + 4]);
                        }
                        break;
                    }
                    if it == case.max_iter {
                        return Err(format!("{}: t = {t:.4} s: the coupling iteration did not converge in {} iterations (residual {res:.3e} m)", case.name, case.max_iter));
                    }
                    // Aitken's dynamic relaxation of the fixed point guess → w1.
                    if have_prev {
                        let (mut den, mut num) = (0.0, 0.0);
                        for (a, b) in r.iter().zip(&r_prev) {
                            let d = a - b;
                            den += d * d;
                            num += b * d;
                        }
                        if den > 0.0 {
                            omega = -omega * num / den;
                        }
                    }
                    for (g, v) in guess.iter_mut().zip(&r) {
                        *g += omega * v;
                    }
                    r_prev.copy_from_slice(&r);
                    have_prev = true;
                    for (tr, st) in trs.iter().zip(s_t) {
                        tr.restore(st)?;
                    }
                    br.restore(s_b)?;
                }
            }
        }
        br.get(&b_mid, &mut mid)?;
        for ((tr, w), s) in trs.iter().zip(&wires).zip(sig.iter_mut()) {
            tr.get_bool(&w.t_c, &mut s.c)?;
        }
        push(&mut rows, k + 1, mid[0], it, &sig);
    }
    if let Some((ts, b)) = states {
        for (tr, st) in trs.iter().zip(ts) {
            tr.free_state(st)?;
        }
        br.free_state(b)?;
    }
    Ok(History { columns, rows, fmu_step_seconds: in_fmus, steps: n })
}
