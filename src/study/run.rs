//! `timbertruck run --fmu TimberTruck.fmu`: the default simulation through the FMU — the
//! full-load truck at 20 m/s over the report's speed bump (the FMU's own road), printing the
//! static loads and the peak forces.

use crate::importer::{scratch_dir, Fmu};
use crate::master::Result;
use crate::truck::road::RoadKind;
use crate::truck::stats::summarise;

pub const HELP: &str = "timbertruck run [--fmu TimberTruck.fmu] [--speed M_PER_S] [--load FRACTION]
  --fmu: default the TimberTruck.fmu beside this command (release archive, wheel)";

pub fn cmd(args: &[String]) -> Result {
    let (mut vx, mut load, mut path) = (20.0, 1.0, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut val = |name: &str| {
            it.next()
                .cloned()
                .ok_or_else(|| format!("{name} needs a value\n{HELP}"))
        };
        match a.as_str() {
            "--speed" => {
                vx = val("--speed")?
                    .parse::<f64>()
                    .map_err(|_| "--speed: not a number".to_string())?
            }
            "--load" => {
                load = val("--load")?
                    .parse::<f64>()
                    .map_err(|_| "--load: not a number".to_string())?
            }
            "--fmu" => path = Some(std::path::PathBuf::from(val("--fmu")?)),
            "--help" | "-h" => return Err(HELP.into()),
            other => return Err(format!("unknown option {other}\n{HELP}")),
        }
    }
    if !(vx > 0.0 && vx.is_finite()) {
        return Err(format!("--speed {vx}: must be > 0 m/s"));
    }
    if !(0.0..=1.0).contains(&load) {
        return Err(format!("--load {load}: must lie in [0, 1]"));
    }
    let path = crate::master::bundle::fmu_or_bundled(path, "--fmu", crate::master::bundle::TRUCK)?;
    let dir = scratch_dir("run")?;
    let fmu = Fmu::load(&path, &dir)?;
    let s1 = crate::truck::Params::default().s1;
    // The report's timing: the front axle reaches the bump start at 0.5 s (x_start = 0).
    let (h, t_end) = (1e-3, 8.0);
    let inst = fmu.instantiate("run")?;
    let values = [
        ("Vx", vx),
        ("load_fraction", load),
        ("road_profile", RoadKind::Bump.code() as f64),
        ("bump_x", vx * 0.5 - s1),
    ];
    inst.initialize(&values.map(|(n, v)| (n.to_string(), v)), Some(t_end))?;
    let (fv, cv) = (
        fmu.vrs(&["F1", "F2", "F3", "F4"])?,
        fmu.vrs(&["contact1", "contact2", "contact3", "contact4"])?,
    );
    let mut st = [0.0; 8];
    inst.get(
        &fmu.vrs(&[
            "F1_static",
            "F2_static",
            "F3_static",
            "F4_static",
            "F1_static_script",
            "F2_static_script",
            "F3_static_script",
            "F4_static_script",
        ])?,
        &mut st,
    )?;
    let n = (t_end / h).round() as usize;
    let (mut t, mut f, mut c) = (Vec::new(), vec![Vec::new(); 4], vec![Vec::new(); 4]);
    let (mut fk, mut ck) = ([0.0; 4], [0; 4]);
    for k in 0..=n {
        inst.get(&fv, &mut fk)?;
        inst.get_bool(&cv, &mut ck)?;
        t.push(k as f64 * h);
        for i in 0..4 {
            f[i].push(fk[i]);
            c[i].push(ck[i] != 0);
        }
        if k < n {
            inst.step(k as f64 * h, h)?;
        }
    }
    inst.terminate()?;
    std::fs::remove_dir_all(&dir).ok();
    println!("TimberTruck FMU, half vehicle, load fraction {load}, Vx = {vx} m/s ({:.0} km/h), speed bump 0.5 m × 0.1 m, h = {h} s", vx * 3.6);
    println!(
        "{:<16} {:>14} {:>14} {:>12} {:>10} {:>12}",
        "axle group", "static [kN]", "script [kN]", "peak [kN]", "peak/stat", "min [kN]"
    );
    let names = ["truck front", "truck rear", "trailer front", "trailer rear"];
    for i in 0..4 {
        let s = summarise(&t, &f[i], &c[i], st[i]);
        println!(
            "{:<16} {:>14.2} {:>14.2} {:>12.2} {:>10.3} {:>12.2}",
            names[i],
            st[i] / 1e3,
            st[4 + i] / 1e3,
            s.max / 1e3,
            s.max / st[i],
            s.min / 1e3
        );
    }
    let total: f64 = st[..4].iter().sum();
    println!(
        "static contact forces sum to {:.2} kN (the half vehicle's weight)",
        total / 1e3
    );
    Ok(())
}
