//! Drives the packaged FMU through its C ABI with the `fmi` crate, an importer we did not
//! write (`tests/fmi_import.rs` includes this file).

use std::collections::HashMap;
use std::path::Path;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiImport;

pub type Result<T = ()> = std::result::Result<T, String>;

pub struct Fmu {
    import: Fmi2Import,
    vrs: HashMap<String, u32>,
}

impl Fmu {
    pub fn load(path: &Path) -> Result<Fmu> {
        let import: Fmi2Import = fmi::import::from_path(path)
            .map_err(|e| format!("cannot import {}: {e}", path.display()))?;
        let vrs = import
            .model_description()
            .model_variables
            .variables
            .iter()
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        Ok(Fmu { import, vrs })
    }

    /// The value reference of a variable, from the FMU's modelDescription.xml.
    pub fn vr(&self, name: &str) -> Result<u32> {
        self.vrs
            .get(name)
            .copied()
            .ok_or_else(|| format!("the FMU has no variable '{name}'"))
    }

    pub fn vrs<const N: usize>(&self, names: [&str; N]) -> Result<[u32; N]> {
        let mut out = [0; N];
        for (o, n) in out.iter_mut().zip(names) {
            *o = self.vr(n)?;
        }
        Ok(out)
    }

    pub fn instantiate(&self, name: &str) -> Result<InstanceCS> {
        self.import
            .instantiate_cs(name, false, true)
            .map_err(|e| format!("fmi2Instantiate failed: {e}"))
    }
}

/// A road along the road coordinate x (m) → height (m).
pub type Road<'a> = &'a dyn Fn(f64) -> f64;

/// One run's time histories.
#[derive(Default)]
pub struct Run {
    pub t: Vec<f64>,
    pub z: Vec<[f64; 4]>,
    pub f: Vec<[f64; 4]>,
    pub f_static: [f64; 4],
    pub f_static_script: [f64; 4],
}

/// Simulates `t_end` seconds at communication step `h` with road heights fed as inputs
/// z1..z4 (the road under each axle, from the FMU's own x1..x4). The outputs at t use z(t);
/// over each step the input is held at its mid-step value z(t + h/2), which is second-order
/// accurate (the `fmi` crate does not bind fmi2SetRealInputDerivatives).
pub fn simulate(fmu: &Fmu, params: &[(&str, f64)], road: Road, t_end: f64, h: f64) -> Result<Run> {
    let mut inst = fmu.instantiate("run")?;
    fn e(what: &str) -> impl Fn(fmi::fmi2::Fmi2Error) -> String + '_ {
        move |err| format!("{what} failed: {err:?} (the FMU's log says why)")
    }
    let z = fmu.vrs(["z1", "z2", "z3", "z4"])?;
    let f = fmu.vrs(["F1", "F2", "F3", "F4"])?;
    let x = fmu.vrs(["x1", "x2", "x3", "x4"])?;
    let fs = fmu.vrs(["F1_static", "F2_static", "F3_static", "F4_static"])?;
    let fss = fmu.vrs([
        "F1_static_script",
        "F2_static_script",
        "F3_static_script",
        "F4_static_script",
    ])?;
    let vx = fmu.vr("Vx")?;
    inst.setup_experiment(None, 0.0, Some(t_end))
        .map_err(e("fmi2SetupExperiment"))?;
    for (name, value) in params {
        inst.set_real(&[fmu.vr(name)?], &[*value])
            .map_err(e(&format!("setting {name} = {value}")))?;
    }
    inst.enter_initialization_mode()
        .map_err(e("fmi2EnterInitializationMode"))?;
    let mut pos = [0.0; 4];
    inst.get_real(&x, &mut pos).map_err(e("fmi2GetReal"))?;
    let z0 = pos.map(road);
    inst.set_real(&z, &z0).map_err(e("fmi2SetReal"))?;
    inst.exit_initialization_mode()
        .map_err(e("fmi2ExitInitializationMode"))?;
    let mut run = Run::default();
    inst.get_real(&fs, &mut run.f_static)
        .map_err(e("fmi2GetReal"))?;
    inst.get_real(&fss, &mut run.f_static_script)
        .map_err(e("fmi2GetReal"))?;
    let mut speed = [0.0];
    inst.get_real(&[vx], &mut speed).map_err(e("fmi2GetReal"))?;
    let n = (t_end / h).round() as usize;
    for k in 0..=n {
        let t = k as f64 * h;
        inst.get_real(&x, &mut pos).map_err(e("fmi2GetReal"))?;
        let zk = pos.map(road);
        inst.set_real(&z, &zk).map_err(e("fmi2SetReal"))?;
        let mut fk = [0.0; 4];
        inst.get_real(&f, &mut fk).map_err(e("fmi2GetReal"))?;
        run.t.push(t);
        run.z.push(zk);
        run.f.push(fk);
        if k == n {
            break;
        }
        let mid: [f64; 4] = std::array::from_fn(|i| road(pos[i] + speed[0] * h / 2.0));
        inst.set_real(&z, &mid).map_err(e("fmi2SetReal"))?;
        inst.do_step(t, h, true)
            .map_err(e(&format!("fmi2DoStep at t = {t}")))?;
    }
    inst.terminate().map_err(e("fmi2Terminate"))?;
    Ok(run)
}
