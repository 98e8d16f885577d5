//! The master's importer (`timbertruck::importer`) cannot be misused from safe code: arrays
//! of different lengths are refused before the FMU is called, and an FMU state goes back only
//! into the instance that saved it. `cargo xtask test` builds the FMU first; TIMBERTRUCK_FMU
//! names another archive.

use std::path::PathBuf;

use timbertruck::importer::{scratch_dir, Error, Fmu};

fn load(tag: &str) -> Fmu {
    let p = std::env::var_os("TIMBERTRUCK_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/TimberTruck.fmu")
        });
    assert!(
        p.is_file(),
        "{} does not exist: run `cargo xtask fmu` (cargo xtask test does it) first",
        p.display()
    );
    Fmu::load(&p, &scratch_dir(tag).unwrap()).expect("the FMU loads")
}

#[test]
fn arrays_of_different_lengths_are_refused_before_the_call() {
    let fmu = load("lengths");
    let inst = fmu.instantiate("a").unwrap();
    inst.initialize(&[], Some(1.0)).unwrap();
    let vrs = fmu.vrs(&["F1", "F2", "F3"]).unwrap();
    let mut two = [0.0; 2];
    let e = inst.get(&vrs, &mut two).unwrap_err();
    assert!(
        matches!(&e, Error::Argument(m) if m.contains("3 value references but 2 values")),
        "{e}"
    );
    assert!(inst.set(&fmu.vrs(&["z1", "z2"]).unwrap(), &[0.0]).is_err());
    assert!(inst
        .set_input_rates(&fmu.vrs(&["z1"]).unwrap(), &[0.0, 1.0])
        .is_err());
    assert!(inst
        .get_bool(&fmu.vrs(&["contact1"]).unwrap(), &mut [0; 4])
        .is_err());
    let mut three = [0.0; 3];
    inst.get(&vrs, &mut three).unwrap();
    assert!(
        three.iter().all(|f| *f > 1e4),
        "static contact forces: {three:?}"
    );
}

#[test]
fn a_state_goes_back_only_into_its_own_instance() {
    let fmu = load("states");
    let (a, b) = (fmu.instantiate("a").unwrap(), fmu.instantiate("b").unwrap());
    let bump = [
        ("road_profile".to_string(), 1.0),
        ("bump_x".to_string(), 1.0),
    ];
    a.initialize(&bump, Some(2.0)).unwrap();
    b.initialize(&bump, Some(2.0)).unwrap();
    let f = fmu.vrs(&["F1", "F2", "F3", "F4"]).unwrap();
    let s = a.save().unwrap();
    let e = b.restore(&s).unwrap_err();
    assert!(
        matches!(&e, Error::Argument(m) if m.contains("belongs to the instance that saved it")),
        "{e}"
    );
    // Its own instance: a replay is bit-identical.
    let run = |n: usize| {
        let mut out = [0.0; 4];
        for k in 0..n {
            a.step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        a.get(&f, &mut out).unwrap();
        out
    };
    let first = run(400);
    a.restore(&s).unwrap();
    assert_eq!(run(400), first);
}
