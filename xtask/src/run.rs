//! `cargo xtask run`: the default simulation through the FMU — the full-load truck at its
//! default speed over the report's speed bump, printing static loads and peak forces.

use timbertruck::model::road;

use crate::fmu;
use crate::sim::{simulate, Fmu};
use crate::util::Result;

pub fn cmd(args: &[String]) -> Result {
    let mut vx = 20.0;
    let mut load = 1.0;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut val = |name: &str| -> Result<f64> {
            let v = it.next().ok_or_else(|| format!("{name} needs a value"))?;
            v.parse::<f64>().map_err(|_| format!("{name} {v}: not a number"))
        };
        match a.as_str() {
            "--speed" => vx = val("--speed")?,
            "--load" => load = val("--load")?,
            other => return Err(format!("unknown option {other} (options: --speed M_PER_S, --load FRACTION)")),
        }
    }
    if !(vx > 0.0 && vx.is_finite()) {
        return Err(format!("--speed {vx}: must be > 0 m/s"));
    }
    if !(0.0..=1.0).contains(&load) {
        return Err(format!("--load {load}: must lie in [0, 1]"));
    }
    let path = fmu::build(false)?;
    let fmu = Fmu::load(&path)?;
    let s1 = timbertruck::model::Params::default().s1;
    // The report's timing: the front axle reaches the bump start at 0.5 s (x_start = 0).
    let bump_x = vx * 0.5 - s1;
    let bump = move |x: f64| road::bump(x, bump_x, 0.5, 0.1);
    let h = 1e-3;
    let run = simulate(&fmu, &[("Vx", vx), ("load_fraction", load)], &bump, 8.0, h)?;
    println!("TimberTruck FMU, half vehicle, load fraction {load}, Vx = {vx} m/s ({:.0} km/h), speed bump 0.5 m × 0.1 m, h = {h} s", vx * 3.6);
    println!("{:<16} {:>14} {:>14} {:>12} {:>10} {:>12}", "axle group", "static [kN]", "script [kN]", "peak [kN]", "peak/stat", "min [kN]");
    let names = ["truck front", "truck rear", "trailer front", "trailer rear"];
    for i in 0..4 {
        let peak = run.f.iter().map(|f| f[i]).fold(f64::MIN, f64::max);
        let min = run.f.iter().map(|f| f[i]).fold(f64::MAX, f64::min);
        println!(
            "{:<16} {:>14.2} {:>14.2} {:>12.2} {:>10.3} {:>12.2}",
            names[i],
            run.f_static[i] / 1e3,
            run.f_static_script[i] / 1e3,
            peak / 1e3,
            peak / run.f_static[i],
            min / 1e3
        );
    }
    let total: f64 = run.f_static.iter().sum();
    println!("static contact forces sum to {:.2} kN (the half vehicle's weight)", total / 1e3);
    Ok(())
}
