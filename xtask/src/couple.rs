//! `cargo xtask couple --cases FILE --truck-fmu T.fmu --bridge-fmu B.fmu --out DIR [--jobs N]`:
//! runs coupled cases with the native master, in parallel, and writes each run's history as
//! `DIR/NAME.bin`: little-endian f64, the number of rows, of columns and of trucks, then the
//! rows (master::COLUMNS, then master::TRUCK_COLUMNS for each truck).
//!
//! A case file has one case per line, `NAME | truck settings | bridge settings | run
//! settings`, each settings part `name=value` pairs separated by spaces, e.g.
//! `a | Vx=20 load_fraction=1 tyre_liftoff=0 | L=10 EI=2.2e9 | h=0.001 t_end=1.6 scheme=iterated`.
//! A convoy: the trucks' settings separated by `;` (truck k drives loads 4(k−1)+1..4k; give
//! each its own x_start). Booleans are 0/1; run settings: h, t_end, scheme, tol (default
//! 1e-10), max_iter (50).

use std::fs;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use crate::import::{scratch_dir, Fmu};
use crate::master::{cosimulate, Case, History, Scheme};
use crate::util::Result;

fn pairs(part: &str, line: usize) -> Result<Vec<(String, String)>> {
    part.split_whitespace()
        .map(|kv| kv.split_once('=').map(|(k, v)| (k.to_string(), v.to_string())).ok_or_else(|| format!("line {line}: '{kv}' is not name=value")))
        .collect()
}

fn number(k: &str, v: &str, line: usize) -> Result<f64> {
    let x: f64 = v.parse().map_err(|_| format!("line {line}: {k} = '{v}' is not a number"))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("line {line}: {k} = {v} is not finite"))
    }
}

pub fn parse_cases(text: &str) -> Result<Vec<Case>> {
    let mut cases = Vec::new();
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        if raw.trim().is_empty() || raw.trim_start().starts_with('#') {
            continue;
        }
        let parts: Vec<&str> = raw.split('|').collect();
        if parts.len() != 4 {
            return Err(format!("line {line}: expected NAME | truck | bridge | run, got {} parts", parts.len()));
        }
        let name = parts[0].trim().to_string();
        if name.is_empty() || name.contains(['/', '\\']) {
            return Err(format!("line {line}: the case name '{name}' must be non-empty and contain no path separator"));
        }
        let values = |p: &str| -> Result<Vec<(String, f64)>> { pairs(p, line)?.into_iter().map(|(k, v)| Ok((k.clone(), number(&k, &v, line)?))).collect() };
        let trucks = parts[1].split(';').map(values).collect::<Result<Vec<_>>>()?;
        let mut case = Case { name, trucks, bridge: values(parts[2])?, h: 1e-3, t_end: f64::NAN, scheme: Scheme::Iterated, tol: 1e-10, max_iter: 50 };
        for (k, v) in pairs(parts[3], line)? {
            match k.as_str() {
                "h" => case.h = number(&k, &v, line)?,
                "t_end" => case.t_end = number(&k, &v, line)?,
                "tol" => case.tol = number(&k, &v, line)?,
                "max_iter" => case.max_iter = number(&k, &v, line)? as usize,
                "scheme" => case.scheme = Scheme::parse(&v).map_err(|e| format!("line {line}: {e}"))?,
                o => return Err(format!("line {line}: unknown run setting '{o}' (h, t_end, scheme, tol, max_iter)")),
            }
        }
        if !(case.h > 0.0) || !(case.t_end > 0.0) || case.max_iter == 0 {
            return Err(format!("line {line}: h and t_end must be > 0 and max_iter ≥ 1"));
        }
        cases.push(case);
    }
    Ok(cases)
}

fn write_history(path: &Path, h: &History, trucks: usize) -> Result {
    let mut b = Vec::with_capacity(24 + h.rows.len() * 8);
    for v in [(h.rows.len() / h.columns) as f64, h.columns as f64, trucks as f64].iter().chain(&h.rows) {
        b.extend_from_slice(&v.to_le_bytes());
    }
    fs::write(path, b).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Runs `cases` on `jobs` threads; each thread loads the two FMUs once.
pub fn run_cases(cases: &[Case], truck: &Path, bridge: &Path, out: &Path, jobs: usize, quiet: bool) -> Result<(f64, f64)> {
    fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let errors = Mutex::new(Vec::new());
    let in_fmus = Mutex::new(0.0);
    let t0 = Instant::now();
    std::thread::scope(|s| {
        for j in 0..jobs.max(1).min(cases.len().max(1)) {
            let (next, done, errors, in_fmus) = (&next, &done, &errors, &in_fmus);
            s.spawn(move || {
                let work = || -> Result {
                    let dir = scratch_dir(&format!("couple{j}"))?;
                    let (tf, bf) = (Fmu::load(truck, &dir.join("truck"))?, Fmu::load(bridge, &dir.join("bridge"))?);
                    loop {
                        let k = next.fetch_add(1, Ordering::SeqCst);
                        let Some(case) = cases.get(k) else { break };
                        let h = cosimulate(&tf, &bf, case)?;
                        write_history(&out.join(format!("{}.bin", case.name)), &h, case.trucks.len())?;
                        *in_fmus.lock().expect("not poisoned") += h.fmu_step_seconds;
                        let n = done.fetch_add(1, Ordering::SeqCst) + 1;
                        if !quiet {
                            eprint!("\r[{n}/{}] {}          ", cases.len(), case.name);
                        }
                    }
                    fs::remove_dir_all(&dir).ok();
                    Ok(())
                };
                if let Err(e) = work() {
                    errors.lock().expect("not poisoned").push(e);
                }
            });
        }
    });
    if !quiet {
        eprintln!();
    }
    let errors = errors.into_inner().expect("not poisoned");
    if let Some(e) = errors.first() {
        return Err(e.clone());
    }
    Ok((t0.elapsed().as_secs_f64(), in_fmus.into_inner().expect("not poisoned")))
}

pub fn cmd(args: &[String]) -> Result {
    let (mut cases, mut truck, mut bridge, mut out, mut jobs, mut quiet) = (None, None, None, None, std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1), false);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut val = || it.next().cloned().ok_or_else(|| format!("{a} needs a value"));
        match a.as_str() {
            "--cases" => cases = Some(PathBuf::from(val()?)),
            "--truck-fmu" => truck = Some(PathBuf::from(val()?)),
            "--bridge-fmu" => bridge = Some(PathBuf::from(val()?)),
            "--out" => out = Some(PathBuf::from(val()?)),
            "--jobs" => jobs = val()?.parse().map_err(|_| "--jobs takes a whole number".to_string())?,
            "--quiet" => quiet = true,
            o => return Err(format!("unknown option {o}\nusage: cargo xtask couple --cases FILE --truck-fmu T.fmu --bridge-fmu B.fmu --out DIR [--jobs N] [--quiet]")),
        }
    }
    let need = |o: Option<PathBuf>, what: &str| o.ok_or_else(|| format!("{what} is required"));
    let (cases, truck, bridge, out) = (need(cases, "--cases")?, need(truck, "--truck-fmu")?, need(bridge, "--bridge-fmu")?, need(out, "--out")?);
    let text = fs::read_to_string(&cases).map_err(|e| format!("cannot read {}: {e}", cases.display()))?;
    let list = parse_cases(&text)?;
    let (wall, in_fmus) = run_cases(&list, &truck, &bridge, &out, jobs, quiet)?;
    let steps: f64 = list.iter().map(|c| (c.t_end / c.h).round()).sum();
    eprintln!(
        "{} coupled runs, {steps} communication steps in {wall:.2} s on {jobs} threads; the FMUs' doStep took {in_fmus:.2} s of thread time",
        list.len()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn case_lines_are_parsed_and_checked() {
        let c = parse_cases("# comment\na | Vx=20 tyre_liftoff=1 | L=10 n_modes=4 | h=0.002 t_end=1.5 scheme=jacobi\n").unwrap();
        assert_eq!(c.len(), 1);
        assert_eq!(c[0].trucks, vec![vec![("Vx".into(), 20.0), ("tyre_liftoff".into(), 1.0)]]);
        let two = parse_cases("b | Vx=20 ; Vx=20 x_start=-30 | | t_end=1").unwrap();
        assert_eq!(two[0].trucks.len(), 2);
        assert_eq!(two[0].trucks[1][1], ("x_start".into(), -30.0));
        assert_eq!((c[0].h, c[0].t_end, c[0].scheme), (0.002, 1.5, Scheme::Jacobi));
        for bad in ["a | Vx=x | | t_end=1", "a | | | t_end=1 scheme=euler", "a | | |", "a/b | | | t_end=1", "a | | | t_end=1 foo=2", "a | Vx | | t_end=1"] {
            assert!(parse_cases(bad).is_err(), "{bad}");
        }
    }
}
