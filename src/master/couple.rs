//! `timbertruck couple --cases FILE --truck-fmu T.fmu --bridge-fmu B.fmu --out DIR [--jobs N]`:
//! runs coupled cases with the native master, in parallel, and writes each run's history as
//! `DIR/NAME.bin`: a line of column names (master::column_names), then the rows as
//! little-endian f64.
//!
//! With run settings `stats_from=A stats_to=B` (road coordinates, m) it also writes
//! `DIR/NAME.stats.csv`: per truck and axle group the force statistics while the axle group
//! is between A and B (master::window_stats: the FMU's definition of DLC and time without
//! contact, on the communication points).
//!
//! A bridge's String parameter is given in double quotes without spaces, e.g.
//! `modes_file="/data/bridge.json"` (relative names are looked up in the bridge FMU's
//! resources, as the FMU does).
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

use super::Result;
use super::{cosimulate, Case, History, Scheme};
use crate::importer::{scratch_dir, Fmu};

fn pairs(part: &str, line: usize) -> Result<Vec<(String, String)>> {
    part.split_whitespace()
        .map(|kv| {
            kv.split_once('=')
                .map(|(k, v)| (k.to_string(), v.to_string()))
                .ok_or_else(|| format!("line {line}: '{kv}' is not name=value"))
        })
        .collect()
}

fn number(k: &str, v: &str, line: usize) -> Result<f64> {
    let x: f64 = v
        .parse()
        .map_err(|_| format!("line {line}: {k} = '{v}' is not a number"))?;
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
            return Err(format!(
                "line {line}: expected NAME | truck | bridge | run, got {} parts",
                parts.len()
            ));
        }
        let name = parts[0].trim().to_string();
        if name.is_empty() || name.contains(['/', '\\']) {
            return Err(format!("line {line}: the case name '{name}' must be non-empty and contain no path separator"));
        }
        let values = |p: &str| -> Result<Vec<(String, f64)>> {
            pairs(p, line)?
                .into_iter()
                .map(|(k, v)| if v.starts_with('"') { Err(format!("line {line}: {k} = {v}: text values are for the bridge's String parameters")) } else { Ok((k.clone(), number(&k, &v, line)?)) })
                .collect()
        };
        let trucks = parts[1]
            .split(';')
            .map(values)
            .collect::<Result<Vec<_>>>()?;
        // The bridge's settings: numbers, and texts in double quotes (no spaces, | or ;).
        let (mut bridge, mut bridge_texts) = (Vec::new(), Vec::new());
        for (k, v) in pairs(parts[2], line)? {
            match v.strip_prefix('"').and_then(|t| t.strip_suffix('"')) {
                Some(text) => bridge_texts.push((k, text.to_string())),
                None => bridge.push((k.clone(), number(&k, &v, line)?)),
            }
        }
        let mut case = Case {
            name,
            trucks,
            bridge,
            bridge_texts,
            h: 1e-3,
            t_end: f64::NAN,
            scheme: Scheme::Iterated,
            window: None,
            tol: 1e-10,
            max_iter: 50,
        };
        let (mut from, mut to) = (None, None);
        for (k, v) in pairs(parts[3], line)? {
            match k.as_str() {
                "h" => case.h = number(&k, &v, line)?,
                "t_end" => case.t_end = number(&k, &v, line)?,
                "tol" => case.tol = number(&k, &v, line)?,
                "max_iter" => case.max_iter = number(&k, &v, line)? as usize,
                "scheme" => case.scheme = Scheme::parse(&v).map_err(|e| format!("line {line}: {e}"))?,
                "stats_from" => from = Some(number(&k, &v, line)?),
                "stats_to" => to = Some(number(&k, &v, line)?),
                o => return Err(format!("line {line}: unknown run setting '{o}' (h, t_end, scheme, tol, max_iter, stats_from, stats_to)")),
            }
        }
        case.window = match (from, to) {
            (Some(a), Some(b)) if a < b => Some((a, b)),
            (None, None) => None,
            _ => {
                return Err(format!(
                    "line {line}: stats_from and stats_to go together, stats_from < stats_to"
                ))
            }
        };
        if !(case.h > 0.0) || !(case.t_end > 0.0) || case.max_iter == 0 {
            return Err(format!(
                "line {line}: h and t_end must be > 0 and max_iter ≥ 1"
            ));
        }
        cases.push(case);
    }
    Ok(cases)
}

/// A run's history: one text line with the column names (comma-separated, see
/// [`super::column_names`]), then the rows as little-endian f64.
fn write_history(path: &Path, h: &History) -> Result {
    let header = h.names.join(",") + "\n";
    let mut b = Vec::with_capacity(header.len() + h.rows.len() * 8);
    b.extend_from_slice(header.as_bytes());
    for v in &h.rows {
        b.extend_from_slice(&v.to_le_bytes());
    }
    fs::write(path, b).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// The window statistics of every truck's axle groups (empty figures for an axle group that
/// never is in the window).
fn write_stats(path: &Path, h: &History, trucks: usize, (from, to): (f64, f64)) -> Result {
    let mut csv = String::from("truck,axle,F_max,F_min,DLC,t_off\n");
    for k in 0..trucks {
        for i in 0..4 {
            csv += &match super::window_stats(h, k, i, from, to) {
                Some(s) => format!(
                    "{},{},{:?},{:?},{:?},{:?}\n",
                    k + 1,
                    i + 1,
                    s.max,
                    s.min,
                    s.dlc,
                    s.t_off
                ),
                None => format!("{},{},,,,\n", k + 1, i + 1),
            };
        }
    }
    fs::write(path, csv).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Runs `cases` on `jobs` threads; each thread loads the two FMUs once.
pub fn run_cases(
    cases: &[Case],
    truck: &Path,
    bridge: &Path,
    out: &Path,
    jobs: usize,
    quiet: bool,
) -> Result<(f64, f64)> {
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
                    let (tf, bf) = (
                        Fmu::load(truck, &dir.join("truck"))?,
                        Fmu::load(bridge, &dir.join("bridge"))?,
                    );
                    loop {
                        let k = next.fetch_add(1, Ordering::SeqCst);
                        let Some(case) = cases.get(k) else { break };
                        let h = cosimulate(&tf, &bf, case)?;
                        write_history(&out.join(format!("{}.bin", case.name)), &h)?;
                        if let Some(w) = case.window {
                            write_stats(
                                &out.join(format!("{}.stats.csv", case.name)),
                                &h,
                                case.trucks.len(),
                                w,
                            )?;
                        }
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
    Ok((
        t0.elapsed().as_secs_f64(),
        in_fmus.into_inner().expect("not poisoned"),
    ))
}

pub const HELP: &str = "timbertruck couple --cases FILE --truck-fmu T.fmu --bridge-fmu B.fmu --out DIR [--jobs N] [--quiet]
  FILE: one case per line, NAME | truck settings | bridge settings | run settings (see the
  README, \"Coupling with a bridge\"); writes DIR/NAME.bin (and NAME.stats.csv)
  --truck-fmu, --bridge-fmu: default the TimberTruck.fmu and Bridge.fmu beside this command
  (release archive, wheel)";

pub fn cmd(args: &[String]) -> Result {
    let (mut cases, mut truck, mut bridge, mut out, mut jobs, mut quiet) = (
        None,
        None,
        None,
        None,
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1),
        false,
    );
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut val = || {
            it.next()
                .cloned()
                .ok_or_else(|| format!("{a} needs a value"))
        };
        match a.as_str() {
            "--cases" => cases = Some(PathBuf::from(val()?)),
            "--truck-fmu" => truck = Some(PathBuf::from(val()?)),
            "--bridge-fmu" => bridge = Some(PathBuf::from(val()?)),
            "--out" => out = Some(PathBuf::from(val()?)),
            "--jobs" => {
                jobs = val()?
                    .parse()
                    .map_err(|_| "--jobs takes a whole number".to_string())?
            }
            "--quiet" => quiet = true,
            o => return Err(format!("unknown option {o}\n{HELP}")),
        }
    }
    let need = |o: Option<PathBuf>, what: &str| o.ok_or_else(|| format!("{what} is required"));
    let (cases, out) = (need(cases, "--cases")?, need(out, "--out")?);
    let truck = super::bundle::fmu_or_bundled(truck, "--truck-fmu", super::bundle::TRUCK)?;
    let bridge = super::bundle::fmu_or_bundled(bridge, "--bridge-fmu", super::bundle::BRIDGE)?;
    let text =
        fs::read_to_string(&cases).map_err(|e| format!("cannot read {}: {e}", cases.display()))?;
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
        assert_eq!(
            c[0].trucks,
            vec![vec![("Vx".into(), 20.0), ("tyre_liftoff".into(), 1.0)]]
        );
        let two = parse_cases("b | Vx=20 ; Vx=20 x_start=-30 | | t_end=1").unwrap();
        assert_eq!(two[0].trucks.len(), 2);
        assert_eq!(two[0].trucks[1][1], ("x_start".into(), -30.0));
        assert_eq!(
            (c[0].h, c[0].t_end, c[0].scheme),
            (0.002, 1.5, Scheme::Jacobi)
        );
        let m =
            parse_cases("m | Vx=20 | modes_file=\"/data/bridge.json\" x0=15 | t_end=1").unwrap();
        assert_eq!(
            (m[0].bridge_texts.clone(), m[0].bridge.clone()),
            (
                vec![("modes_file".into(), "/data/bridge.json".into())],
                vec![("x0".into(), 15.0)]
            )
        );
        assert!(
            parse_cases("m | road=\"x\" | | t_end=1").is_err(),
            "a text for the truck"
        );
        let w = parse_cases("c | | | t_end=1 stats_from=20 stats_to=30").unwrap();
        assert_eq!(w[0].window, Some((20.0, 30.0)));
        for bad in [
            "a | | | t_end=1 stats_from=2",
            "a | | | t_end=1 stats_from=3 stats_to=2",
            "a | Vx=x | | t_end=1",
            "a | | | t_end=1 scheme=euler",
            "a | | |",
            "a/b | | | t_end=1",
            "a | | | t_end=1 foo=2",
            "a | Vx | | t_end=1",
        ] {
            assert!(parse_cases(bad).is_err(), "{bad}");
        }
    }
}
