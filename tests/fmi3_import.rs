//! The FMI 3.0 archive (`target/fmu/fmi3/TimberTruck.fmu`) loaded and stepped by the `fmi`
//! crate's FMI 3.0 importer, an importer we did not write, against the FMI 2.0 archive through
//! the same crate's FMI 2.0 importer: the same runs give the same forces, bit for bit (both
//! standards call the same model code in the same order).

use std::collections::HashMap;
use std::path::PathBuf;

use fmi::fmi2::instance::{CoSimulation as _, Common as _};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS;
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model as _, GetSet as _};
use fmi::traits::FmiImport as _;

fn archive(fmi3: bool) -> PathBuf {
    let two = std::env::var_os("TIMBERTRUCK_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/TimberTruck.fmu")
        });
    let p = if fmi3 {
        two.parent()
            .expect("in a folder")
            .join("fmi3")
            .join("TimberTruck.fmu")
    } else {
        two
    };
    assert!(
        p.is_file(),
        "{} does not exist: run `cargo xtask fmu` (cargo xtask test does it) first",
        p.display()
    );
    p
}

#[path = "common/fmi_crate.rs"]
#[allow(dead_code)]
mod sim;

/// The expansion-joint step under each axle group in turn, as tests/c/harness.c has it.
fn road(t: f64) -> [f64; 4] {
    std::array::from_fn(|i| {
        if t >= 0.1 + 0.15 * i as f64 {
            0.03
        } else {
            0.0
        }
    })
}

const STEPS: usize = 1000;
const H: f64 = 1e-3;

fn run3(liftoff: bool) -> Vec<[f64; 4]> {
    let import: Fmi3Import =
        fmi::import::from_path(archive(true)).expect("the FMI 3.0 archive imports");
    let md = import.model_description();
    assert_eq!(md.fmi_version, "3.0");
    let vrs: HashMap<String, u32> = md
        .model_variables
        .iter_abstract()
        .map(|v| (v.name().to_string(), v.value_reference()))
        .collect();
    let vr = |n: &str| *vrs.get(n).unwrap_or_else(|| panic!("no variable {n}"));
    let mut i: InstanceCS = import
        .instantiate_cs("fmi3", false, true, false, false, &[])
        .expect("instantiates");
    i.set_boolean(&[vr("tyre_liftoff")], &[liftoff]).unwrap();
    i.enter_initialization_mode(None, 0.0, None).unwrap();
    i.exit_initialization_mode().unwrap();
    let (z, f) = (
        ["z1", "z2", "z3", "z4"].map(vr),
        ["F1", "F2", "F3", "F4"].map(vr),
    );
    let mut out = Vec::with_capacity(STEPS);
    let (mut event, mut stop, mut early, mut last) = (false, false, false, 0.0);
    for k in 0..STEPS {
        let t = k as f64 * H;
        i.set_float64(&z, &road(t)).unwrap();
        i.do_step(t, H, true, &mut event, &mut stop, &mut early, &mut last)
            .unwrap();
        assert!(
            !event && !stop && !early && last == t + H,
            "fmi3DoStep's outputs at t = {t}"
        );
        let mut fs = [0.0; 4];
        i.get_float64(&f, &mut fs).unwrap();
        out.push(fs);
    }
    out
}

fn run2(liftoff: bool) -> Vec<[f64; 4]> {
    let fmu = sim::Fmu::load(&archive(false)).expect("the FMI 2.0 archive imports");
    let mut i = fmu.instantiate("fmi2").unwrap();
    i.setup_experiment(None, 0.0, None).unwrap();
    i.set_boolean(&[fmu.vr("tyre_liftoff").unwrap()], &[liftoff as i32])
        .unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let (z, f) = (
        fmu.vrs(["z1", "z2", "z3", "z4"]).unwrap(),
        fmu.vrs(["F1", "F2", "F3", "F4"]).unwrap(),
    );
    let mut out = Vec::with_capacity(STEPS);
    for k in 0..STEPS {
        let t = k as f64 * H;
        i.set_real(&z, &road(t)).unwrap();
        i.do_step(t, H, true).unwrap();
        let mut fs = [0.0; 4];
        i.get_real(&f, &mut fs).unwrap();
        out.push(fs);
    }
    out
}

#[test]
fn the_fmi3_archive_in_the_fmi_crate_equals_the_fmi2_archive() {
    for liftoff in [false, true] {
        let (three, two) = (run3(liftoff), run2(liftoff));
        assert_eq!(three, two, "lift-off {liftoff}");
        // the joint moved the forces: the front axle group's force left its static value
        let moved = two
            .iter()
            .map(|f| (f[0] - two[0][0]).abs())
            .fold(0.0, f64::max);
        assert!(moved > 1e3, "{moved}");
    }
}
