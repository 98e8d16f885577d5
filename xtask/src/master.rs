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

/// One coupled run.
#[derive(Clone, Debug)]
pub struct Case {
    pub name: String,
    pub truck: Vec<(String, f64)>,
    pub bridge: Vec<(String, f64)>,
    pub h: f64,
    pub t_end: f64,
    pub scheme: Scheme,
    /// Deck displacement change (m) that ends the iteration.
    pub tol: f64,
    pub max_iter: usize,
}

/// Columns of a run's history, one row per communication point.
pub const COLUMNS: [&str; 16] = ["t", "w_mid", "F1", "F2", "F3", "F4", "x1", "x2", "x3", "x4", "contact1", "contact2", "contact3", "contact4", "iterations", "F_static"];

/// The history of a run: rows of COLUMNS (F_static: the static load of axle group 1..4 in the
/// first four rows, 0 below).
pub struct History {
    pub rows: Vec<[f64; 16]>,
    /// Time spent in the FMUs' fmi2DoStep calls, s (the rest is the master's own share).
    pub fmu_step_seconds: f64,
}

fn names(prefix: &str) -> Vec<String> {
    (1..=4).map(|i| format!("{prefix}{i}")).collect()
}

struct Wires {
    t_f: Vec<u32>,
    t_x: Vec<u32>,
    t_z: Vec<u32>,
    t_c: Vec<u32>,
    b_fx: Vec<u32>,
    b_x: Vec<u32>,
    b_w: Vec<u32>,
    b_mid: [u32; 1],
}

pub fn cosimulate(truck: &Fmu, bridge: &Fmu, case: &Case) -> Result<History> {
    let tr = truck.instantiate("truck")?;
    let br = bridge.instantiate("bridge")?;
    tr.initialize(&case.truck)?;
    br.initialize(&case.bridge)?;
    let mut b_fx = bridge.vrs(&names("F"))?;
    b_fx.extend(bridge.vrs(&names("x"))?);
    let w = Wires {
        t_f: truck.vrs(&names("F"))?,
        t_x: truck.vrs(&names("x"))?,
        t_z: truck.vrs(&names("z"))?,
        t_c: truck.vrs(&names("contact"))?,
        b_fx,
        b_x: bridge.vrs(&names("x"))?,
        b_w: bridge.vrs(&names("w"))?,
        b_mid: [bridge.vr("w_mid")?],
    };
    let mut statics = [0.0; 4];
    tr.get(&truck.vrs(&names("F").iter().map(|n| format!("{n}_static")).collect::<Vec<_>>())?, &mut statics)?;
    let n = (case.t_end / case.h).round() as usize;
    let (mut f, mut x, mut wd, mut mid) = ([0.0; 4], [0.0; 4], [0.0; 4], [0.0; 1]);
    let mut c = [0 as c_int; 4];
    tr.get(&w.t_f, &mut f)?;
    tr.get(&w.t_x, &mut x)?;
    br.get(&w.b_mid, &mut mid)?;
    tr.get_bool(&w.t_c, &mut c)?;
    br.get(&w.b_w, &mut wd)?;
    let mut rows = Vec::with_capacity(n + 1);
    let row = |t: f64, mid: f64, f: &[f64; 4], x: &[f64; 4], c: &[c_int; 4], it: usize, k: usize| {
        let mut r = [0.0; 16];
        r[0] = t;
        r[1] = mid;
        r[2..6].copy_from_slice(f);
        r[6..10].copy_from_slice(x);
        for i in 0..4 {
            r[10 + i] = c[i] as f64;
        }
        r[14] = it as f64;
        r[15] = if k < 4 { statics[k] } else { 0.0 };
        r
    };
    rows.push(row(0.0, mid[0], &f, &x, &c, 0, 0));
    let mut in_fmus = 0.0;
    let mut timed = |inst: &Instance, t: f64, h: f64| -> Result {
        let t0 = std::time::Instant::now();
        let r = inst.step(t, h);
        in_fmus += t0.elapsed().as_secs_f64();
        r
    };
    let (mut st_t, mut st_b) = (None, None);
    for k in 0..n {
        let t = k as f64 * case.h;
        let (f0, x0) = (f, x);
        let mut it = 1;
        match case.scheme {
            Scheme::Jacobi => {
                tr.set(&w.t_z, &wd)?;
                br.set(&w.b_fx, &[f0, x0].concat())?;
                timed(&tr, t, case.h)?;
                timed(&br, t, case.h)?;
                tr.get(&w.t_f, &mut f)?;
                tr.get(&w.t_x, &mut x)?;
                br.get(&w.b_w, &mut wd)?;
            }
            Scheme::GaussSeidel => {
                tr.set(&w.t_z, &wd)?;
                timed(&tr, t, case.h)?;
                tr.get(&w.t_f, &mut f)?;
                tr.get(&w.t_x, &mut x)?;
                br.set(&w.b_fx, &[f, x].concat())?;
                timed(&br, t, case.h)?;
                br.get(&w.b_w, &mut wd)?;
            }
            Scheme::Iterated => {
                // States saved once per run and overwritten in place every step.
                match (&mut st_t, &mut st_b) {
                    (Some(a), Some(b)) => {
                        tr.save_into(a)?;
                        br.save_into(b)?;
                    }
                    _ => {
                        st_t = Some(tr.save()?);
                        st_b = Some(br.save()?);
                    }
                }
                let (s_t, s_b) = (st_t.as_ref().expect("saved"), st_b.as_ref().expect("saved"));
                let w0 = wd;
                // First guess: the deck displacement held (robust where an axle enters the
                // span and its deck displacement jumps).
                let mut guess = w0;
                let (mut r_prev, mut omega): (Option<[f64; 4]>, f64) = (None, 0.5);
                it = 0;
                loop {
                    it += 1;
                    tr.set(&w.t_z, &w0)?;
                    let rates: Vec<f64> = (0..4).map(|i| (guess[i] - w0[i]) / case.h).collect();
                    tr.set_input_rates(&w.t_z, &rates)?;
                    timed(&tr, t, case.h)?;
                    tr.get(&w.t_f, &mut f)?;
                    tr.get(&w.t_x, &mut x)?;
                    let mut mean = [0.0; 8];
                    for i in 0..4 {
                        mean[i] = (f0[i] + f[i]) / 2.0;
                        mean[4 + i] = (x0[i] + x[i]) / 2.0;
                    }
                    br.set(&w.b_fx, &mean)?;
                    timed(&br, t, case.h)?;
                    // w has direct feedthrough from x: read the deck displacement where the
                    // axles are now.
                    br.set(&w.b_x, &x)?;
                    let mut w1 = [0.0; 4];
                    br.get(&w.b_w, &mut w1)?;
                    let r: [f64; 4] = std::array::from_fn(|i| w1[i] - guess[i]);
                    if r.iter().fold(0.0f64, |m, v| m.max(v.abs())) < case.tol {
                        wd = w1;
                        break;
                    }
                    if it == case.max_iter {
                        return Err(format!(
                            "{}: t = {t:.4} s: the coupling iteration did not converge in {} iterations (residual {:.3e} m)",
                            case.name,
                            case.max_iter,
                            r.iter().fold(0.0f64, |m, v| m.max(v.abs()))
                        ));
                    }
                    // Aitken's dynamic relaxation of the fixed point guess → w1.
                    if let Some(rp) = r_prev {
                        let dr: [f64; 4] = std::array::from_fn(|i| r[i] - rp[i]);
                        let den: f64 = dr.iter().map(|v| v * v).sum();
                        if den > 0.0 {
                            omega = -omega * rp.iter().zip(&dr).map(|(a, b)| a * b).sum::<f64>() / den;
                        }
                    }
                    r_prev = Some(r);
                    for i in 0..4 {
                        guess[i] += omega * r[i];
                    }
                    tr.restore(s_t)?;
                    br.restore(s_b)?;
                }
            }
        }
        br.get(&w.b_mid, &mut mid)?;
        tr.get_bool(&w.t_c, &mut c)?;
        rows.push(row((k + 1) as f64 * case.h, mid[0], &f, &x, &c, it, k + 1));
    }
    if let Some(s) = st_t {
        tr.free_state(s)?;
    }
    if let Some(s) = st_b {
        br.free_state(s)?;
    }
    Ok(History { rows, fmu_step_seconds: in_fmus })
}
