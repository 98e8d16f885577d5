//! The packaged FMU loaded and stepped by an independent Rust importer (the `fmi` crate),
//! through its C ABI. `cargo xtask test` builds the FMU first; set TIMBERTRUCK_FMU to test
//! another archive.

use std::path::PathBuf;

use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiStatus;

fn fmu_path() -> PathBuf {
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
    p
}

// The `fmi` crate's import, names to value references from the FMU's own modelDescription.xml.
#[path = "common/fmi_crate.rs"]
#[allow(dead_code)]
mod sim;

struct Fmu(sim::Fmu);

impl Fmu {
    fn load() -> Fmu {
        Fmu(sim::Fmu::load(&fmu_path()).expect("the FMU imports"))
    }
    fn vr(&self, name: &str) -> u32 {
        self.0.vr(name).unwrap_or_else(|e| panic!("{e}"))
    }
    fn vrs<const N: usize>(&self, names: [&str; N]) -> [u32; N] {
        self.0.vrs(names).unwrap_or_else(|e| panic!("{e}"))
    }
    fn ready(&self, params: &[(&str, f64)]) -> InstanceCS {
        let mut i = self.0.instantiate("test").expect("instantiates");
        i.setup_experiment(None, 0.0, None).unwrap();
        for (n, v) in params {
            i.set_real(&[self.vr(n)], &[*v]).unwrap();
        }
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i
    }
    fn get<const N: usize>(&self, i: &mut InstanceCS, names: [&str; N]) -> [f64; N] {
        let mut v = [0.0; N];
        i.get_real(&self.vrs(names), &mut v).unwrap();
        v
    }
}

const F: [&str; 4] = ["F1", "F2", "F3", "F4"];
const Z: [&str; 4] = ["z1", "z2", "z3", "z4"];

#[test]
fn flat_road_outputs_stay_at_the_static_loads_for_60_s() {
    let fmu = Fmu::load();
    for load in [1.0, 0.5, 0.0] {
        let mut i = fmu.ready(&[("load_fraction", load)]);
        let fs = fmu.get(&mut i, ["F1_static", "F2_static", "F3_static", "F4_static"]);
        // Weight from the parameters, computed here, not by the FMU.
        let p = fmu.get(
            &mut i,
            [
                "kerb_truck",
                "payload_truck",
                "kerb_trailer",
                "payload_trailer",
                "m_uf",
                "m_ur",
                "m_uft",
                "m_urt",
                "m_d",
                "g",
            ],
        );
        let weight = ((p[0] + load * p[1]) / 2.0
            + (p[2] + load * p[3]) / 2.0
            + p[4]
            + p[5]
            + p[6]
            + p[7]
            + p[8])
            * p[9];
        let sum: f64 = fs.iter().sum();
        assert!(
            (sum - weight).abs() < 1e-9 * weight,
            "static forces sum {sum} vs weight {weight}"
        );
        let coords = [
            "y", "phi1", "Y", "phi2", "w", "phi3", "y1", "y2", "y3", "y4",
        ];
        for k in 0..6000 {
            i.do_step(k as f64 * 0.01, 0.01, true).unwrap();
        }
        let f = fmu.get(&mut i, F);
        for k in 0..4 {
            assert!(
                (f[k] - fs[k]).abs() < 1e-9 * fs[k],
                "F{} moved: {} vs {}",
                k + 1,
                f[k],
                fs[k]
            );
        }
        let q = fmu.get(&mut i, coords);
        assert!(q.iter().all(|v| v.abs() < 1e-12), "{q:?}");
    }
}

#[test]
fn direct_feedthrough_and_positions() {
    let fmu = Fmu::load();
    let mut i = fmu.ready(&[("Vx", 10.0)]);
    let f0 = fmu.get(&mut i, F);
    let cwf = fmu.get(&mut i, ["Cwf"])[0];
    i.set_real(&[fmu.vr("z1")], &[0.01]).unwrap();
    let f1 = fmu.get(&mut i, F);
    assert!(
        (f1[0] - f0[0] - cwf * 0.01).abs() < 1e-6,
        "F1 must see z1 at once"
    );
    assert_eq!(f1[1..], f0[1..]);
    for k in 0..100 {
        i.do_step(k as f64 * 1e-3, 1e-3, true).unwrap();
    }
    let x = fmu.get(&mut i, ["x1", "x2", "x3", "x4"]);
    let s = fmu.get(&mut i, ["s1", "s2", "s3", "s4"]);
    for k in 0..4 {
        assert!((x[k] - (10.0 * 0.1 - s[k])).abs() < 1e-12);
    }
}

#[test]
fn state_restore_and_serialization_are_bit_identical() {
    let fmu = Fmu::load();
    let mut i = fmu.ready(&[("load_fraction", 0.0), ("Vx", 25.0)]);
    let z = fmu.vrs(Z);
    let f = fmu.vrs(F);
    let drive = |i: &mut InstanceCS, from: usize, n: usize| -> Vec<[u64; 4]> {
        (from..from + n)
            .map(|k| {
                let t = k as f64 * 1e-3;
                let h = (0.2 * (t * 9.0).sin()).max(0.0) * 0.05;
                i.set_real(&z, &[h, 0.5 * h, 0.0, h]).unwrap();
                i.do_step(t, 1e-3, false).unwrap();
                let mut out = [0.0; 4];
                i.get_real(&f, &mut out).unwrap();
                out.map(f64::to_bits)
            })
            .collect()
    };
    drive(&mut i, 0, 200);
    let s = i.get_fmu_state().unwrap();
    let first = drive(&mut i, 200, 300);
    i.set_fmu_state(&s).ok().expect("fmi2SetFMUstate");
    assert_eq!(drive(&mut i, 200, 300), first);
    let bytes = i.serialize_fmu_state(&s).unwrap();
    let s2 = i.deserialize_fmu_state(&bytes).unwrap();
    drive(&mut i, 500, 50);
    i.set_fmu_state(&s2).ok().unwrap();
    assert_eq!(drive(&mut i, 200, 300), first);
    for cut in [bytes.len() - 1, 10] {
        assert!(
            i.deserialize_fmu_state(&bytes[..cut]).is_err(),
            "truncated to {cut} bytes must be refused"
        );
    }
    let mut bad = bytes.clone();
    let mid = bad.len() / 2;
    bad[mid] ^= 0x40;
    assert!(
        i.deserialize_fmu_state(&bad).is_err(),
        "a corrupted buffer must be refused"
    );
}

#[test]
fn misuse_is_refused_and_the_instance_survives() {
    let fmu = Fmu::load();
    let mut i = fmu.0.instantiate("misuse").unwrap();
    assert!(
        i.do_step(0.0, 1e-3, true).is_err(),
        "doStep before initialization"
    );
    i.setup_experiment(None, 0.0, None).unwrap();
    assert!(
        i.set_real(&[fmu.vr("m_uf")], &[-250.0]).is_err(),
        "negative mass"
    );
    assert!(
        i.set_real(&[fmu.vr("load_fraction")], &[2.0]).is_err(),
        "load fraction 2"
    );
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let mut v = [0.0];
    assert!(
        i.get_real(&[1_000_000], &mut v).is_err(),
        "unknown value reference"
    );
    assert!(
        i.set_real(&[fmu.vr("Csf")], &[1e5]).is_err(),
        "fixed parameter after initialization"
    );
    assert!(
        i.set_real(&[fmu.vr("z1")], &[f64::NAN]).is_err(),
        "NaN input"
    );
    assert!(
        i.set_real(&[fmu.vr("F1")], &[0.0]).is_err(),
        "setting an output"
    );
    assert!(i.do_step(0.0, 0.0, true).is_err(), "h = 0");
    assert!(i.do_step(0.0, -1e-3, true).is_err(), "h < 0");
    assert!(
        i.do_step(3.0, 1e-3, true).is_err(),
        "wrong communication point"
    );
    // Still usable afterwards.
    i.do_step(0.0, 1e-3, true).unwrap();
    i.get_real(&[fmu.vr("F1")], &mut v).unwrap();
    assert!(v[0] > 0.0);
    i.terminate().unwrap();
    i.reset().unwrap();
}

#[test]
fn several_instances_in_threads_agree_bit_for_bit() {
    let run = || {
        let fmu = Fmu::load();
        let mut i = fmu.ready(&[("Vx", 15.0)]);
        let z = fmu.vrs(Z);
        let f = fmu.vrs(F);
        let mut out = [0.0; 4];
        let mut hist = Vec::new();
        for k in 0..2000 {
            let t = k as f64 * 1e-3;
            let v = if t > 0.5 { 0.03 } else { 0.0 };
            i.set_real(&z, &[v, 0.0, v, 0.0]).unwrap();
            i.do_step(t, 1e-3, true).unwrap();
            i.get_real(&f, &mut out).unwrap();
            hist.push(out.map(f64::to_bits));
        }
        hist
    };
    let serial = run();
    let handles: Vec<_> = (0..4).map(|_| std::thread::spawn(run)).collect();
    for h in handles {
        assert_eq!(h.join().unwrap(), serial);
    }
}
