//! The truck through the generic layer, in safe Rust (the C ABI is tested from Python and
//! through the `fmi` crate).

use std::path::PathBuf;

use super::variables::{by_name, guid, table};
use super::*;
use crate::fmi::instance::Instance;
use crate::fmi::logger::Logger;
use crate::fmi::{Interface, Mode, Status};

type Inst = Instance<TruckFmu>;

fn vr(name: &str) -> u32 {
    by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

fn new(interface: Interface) -> Inst {
    Inst::instantiate(crate::fmi::fmi2::instantiation(
        Some("t"),
        interface,
        Some(guid()),
        Some("file:///tmp/x%20y"),
        Logger::silent(),
        false,
    ))
    .unwrap()
}

fn ready(interface: Interface) -> Inst {
    let mut i = new(interface);
    initialize(&mut i, 10.0);
    i
}

/// Set up from 0 to `stop` s, through initialization.
fn initialize(i: &mut Inst, stop: f64) {
    assert_eq!(i.setup_experiment(None, 0.0, Some(stop)), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
}

fn get(i: &mut Inst, names: &[&str]) -> Vec<f64> {
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let mut out = vec![f64::NAN; vrs.len()];
    assert_eq!(i.get_real(&vrs, &mut out), Status::Ok, "get {names:?}");
    out
}

/// The checked-in file is what the code generates: value references, names and the GUID
/// of the binary and of the XML cannot drift apart.
#[test]
fn checked_in_model_description_is_current() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    );
    let on_disk = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        on_disk == model_description_xml(),
        "modelDescription/modelDescription.xml is out of date: run `cargo xtask fmu` (or `cargo xtask md`) and commit it"
    );
    let path3 = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/fmi3/modelDescription.xml"
    );
    assert!(
        std::fs::read_to_string(path3).unwrap_or_default() == super::model_description_xml3(),
        "modelDescription/fmi3/modelDescription.xml is out of date: run `cargo xtask md` and commit it"
    );
}

#[test]
fn every_variable_appears_once_with_its_reference() {
    let xml = model_description_xml();
    for v in table() {
        let needle = format!("name=\"{}\" valueReference=\"{}\"", v.name, v.vr);
        assert_eq!(xml.matches(&needle).count(), 1, "{needle}");
    }
    assert!(xml.contains(guid()));
    assert!(xml.contains("<ModelExchange") && xml.contains("<CoSimulation"));
    assert_eq!(
        xml.matches("<Unknown index=").count(),
        table()
            .iter()
            .filter(|v| v.causality == crate::fmi::variables::Causality::Output)
            .count()
            + 20
            + table()
                .iter()
                .filter(|v| v.initial == crate::fmi::variables::Initial::Calculated)
                .count()
    );
}

#[test]
fn instantiate_checks_arguments() {
    let g = guid();
    assert!(Inst::instantiate(crate::fmi::fmi2::instantiation(
        None,
        Interface::CoSimulation,
        Some(g),
        None,
        Logger::silent(),
        false
    ))
    .is_none());
    assert!(Inst::instantiate(crate::fmi::fmi2::instantiation(
        Some("a"),
        Interface::CoSimulation,
        Some("{wrong}"),
        None,
        Logger::silent(),
        false
    ))
    .is_none());
    assert!(Inst::instantiate(crate::fmi::fmi2::instantiation(
        Some("a"),
        Interface::ModelExchange,
        None,
        None,
        Logger::silent(),
        false
    ))
    .is_none());
    let i = Inst::instantiate(crate::fmi::fmi2::instantiation(
        Some("a"),
        Interface::ModelExchange,
        Some(g),
        Some("file:///tmp/x%20y"),
        Logger::silent(),
        false,
    ))
    .unwrap();
    assert_eq!(i.resource_dir().unwrap(), &PathBuf::from("/tmp/x y"));
    assert_eq!(i.interface(), Interface::ModelExchange);
}

#[test]
fn call_sequence_is_enforced() {
    let mut i = new(Interface::CoSimulation);
    assert_eq!(i.do_step(0.0, 1e-3), Status::Error);
    assert_eq!(i.exit_initialization_mode(), Status::Error);
    let mut v = [0.0];
    assert_eq!(i.get_real(&[vr("F1")], &mut v), Status::Error);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Error);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.mode(), Mode::StepComplete);
    assert_eq!(
        i.set_time(0.5),
        Status::Error,
        "a Model Exchange call on a CS instance"
    );
    assert_eq!(i.do_step(0.0, 1e-3), Status::Ok);
    assert_eq!(i.terminate(), Status::Ok);
    assert_eq!(i.do_step(1e-3, 1e-3), Status::Error);
    assert_eq!(i.reset(), Status::Ok);
    assert_eq!(i.mode(), Mode::Instantiated);

    let mut m = new(Interface::ModelExchange);
    assert_eq!(m.enter_initialization_mode(), Status::Ok);
    assert_eq!(m.exit_initialization_mode(), Status::Ok);
    assert_eq!(m.mode(), Mode::EventMode);
    assert_eq!(
        m.do_step(0.0, 1e-3),
        Status::Error,
        "a CS call on an ME instance"
    );
    assert_eq!(
        m.set_continuous_states(&[0.0; 20]),
        Status::Error,
        "only in continuous-time mode"
    );
    assert!(m.new_discrete_states().is_ok());
    assert_eq!(m.enter_continuous_time_mode(), Status::Ok);
    assert!(m.new_discrete_states().is_err(), "only in event mode");
    assert_eq!(
        m.set_continuous_states(&[0.0; 19]),
        Status::Error,
        "wrong nx"
    );
    assert_eq!(m.set_continuous_states(&[0.0; 20]), Status::Ok);
    assert_eq!(m.enter_event_mode(), Status::Ok);
    assert_eq!(m.terminate(), Status::Ok);
}

#[test]
fn refused_sets_change_nothing() {
    let mut i = ready(Interface::CoSimulation);
    let (z1, f1, csf) = (vr("z1"), vr("F1"), vr("Csf"));
    assert_eq!(i.set_real(&[z1, z1], &[0.01, f64::NAN]), Status::Error);
    assert_eq!(get(&mut i, &["z1"]), [0.0]);
    assert_eq!(i.set_real(&[z1], &[0.01]), Status::Ok);
    assert_eq!(i.set_real(&[z1, z1], &[0.02, 2e3]), Status::Error);
    assert_eq!(
        get(&mut i, &["z1"]),
        [0.01],
        "the refused call left z1 as it was"
    );
    assert_eq!(
        i.set_real(&[csf], &[1.0]),
        Status::Error,
        "fixed parameter after initialization"
    );
    assert_eq!(get(&mut i, &["Csf"]), [200e3]);
    assert_eq!(
        i.set_real(&[f1], &[1.0]),
        Status::Error,
        "outputs cannot be set"
    );
    assert_eq!(i.set_real(&[99_999], &[1.0]), Status::Error);
    assert_eq!(i.do_step(0.0, 0.0), Status::Error);
    assert_eq!(i.do_step(0.0, -1e-3), Status::Error);
    assert_eq!(
        i.do_step(0.5, 1e-3),
        Status::Error,
        "communication point mismatch"
    );
    assert_eq!(i.do_step(1e-13, 1e-3), Status::Ok, "rounding is accepted");
    assert_eq!(i.mode(), Mode::StepComplete);
}

#[test]
fn parameters_are_checked_when_set_and_when_initializing() {
    let mut i = new(Interface::CoSimulation);
    assert_eq!(i.set_real(&[vr("m_uf")], &[-5.0]), Status::Error);
    assert_eq!(i.set_real(&[vr("load_fraction")], &[2.0]), Status::Error);
    assert_eq!(i.set_real(&[vr("s2")], &[30.0]), Status::Ok, "valid alone");
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(
        i.exit_initialization_mode(),
        Status::Error,
        "s2 > s3 is refused at initialization"
    );
    assert_eq!(i.mode(), Mode::InitializationMode);
    assert_eq!(i.set_real(&[vr("s2")], &[6.835]), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(get(&mut i, &["m_uf", "load_fraction"]), [250.0, 1.0]);
}

#[test]
fn state_round_trip_is_bit_identical() {
    let mut i = ready(Interface::CoSimulation);
    let z = [vr("z1"), vr("z2")];
    let f = [vr("F1"), vr("F2"), vr("F3"), vr("F4")];
    assert_eq!(i.set_real(&z, &[0.01, 0.02]), Status::Ok);
    for k in 0..10 {
        assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), Status::Ok);
    }
    let s = i.get_fmu_state(None).unwrap();
    let mut a = [[0.0; 4]; 50];
    for (k, out) in a.iter_mut().enumerate() {
        assert_eq!(i.do_step(0.01 + k as f64 * 1e-3, 1e-3), Status::Ok);
        assert_eq!(i.get_real(&f, out), Status::Ok);
    }
    assert_eq!(i.set_fmu_state(s), Status::Ok);
    let mut bytes = vec![0u8; i.serialized_size(s).unwrap()];
    assert_eq!(i.serialize(s, &mut bytes), Status::Ok);
    let s2 = i.deserialize(&bytes, None).unwrap();
    for round in [s, s2] {
        assert_eq!(i.set_fmu_state(round), Status::Ok);
        for (k, expect) in a.iter().enumerate() {
            let mut out = [0.0; 4];
            assert_eq!(i.do_step(0.01 + k as f64 * 1e-3, 1e-3), Status::Ok);
            assert_eq!(i.get_real(&f, &mut out), Status::Ok);
            assert_eq!(out.map(f64::to_bits), expect.map(f64::to_bits));
        }
    }
    bytes[40] ^= 1;
    assert!(i.deserialize(&bytes, None).is_err());
    assert_eq!(i.free_fmu_state(s), Status::Ok);
    assert_eq!(i.free_fmu_state(s), Status::Error, "double free is refused");
    assert_eq!(i.set_fmu_state(12345), Status::Error);
}

/// On the report's bump at 13.89 m/s with 0.7 ms steps nearly every step ends between two road
/// nodes (0.36 ms apart): a state taken there and set again replays the same bits, serialized
/// too, with lift-off (the unladen truck leaves the road on the bump).
#[test]
fn state_round_trip_across_fractional_steps_is_bit_identical() {
    let mut i = new(Interface::CoSimulation);
    assert_eq!(i.set_integer(&[vr("road_profile")], &[1]), Status::Ok);
    assert_eq!(
        i.set_real(
            &[vr("Vx"), vr("load_fraction"), vr("bump_x")],
            &[13.89, 0.0, 13.89 * 0.5 - 1.365]
        ),
        Status::Ok
    );
    initialize(&mut i, 3.0);
    let f = [
        vr("F1"),
        vr("F2"),
        vr("F3"),
        vr("F4"),
        vr("F1_max"),
        vr("t_off1"),
        vr("t_off2"),
    ];
    let h = 7e-4;
    let mut t = 0.0;
    for _ in 0..700 {
        assert_eq!(i.do_step(t, h), Status::Ok);
        t += h;
    }
    // 0.49 s: the front axle group is on the bump, between two nodes.
    let node = (t * 13.89 / crate::truck::drive::ROAD_DX).fract();
    assert!(
        node > 0.01 && node < 0.99,
        "the state is taken between two nodes ({node})"
    );
    let s = i.get_fmu_state(None).unwrap();
    let t_saved = t;
    let mut a = Vec::new();
    for _ in 0..600 {
        assert_eq!(i.do_step(t, h), Status::Ok);
        t += h;
        let mut out = [0.0; 7];
        assert_eq!(i.get_real(&f, &mut out), Status::Ok);
        a.push(out);
    }
    assert!(
        a.last().unwrap()[5] + a.last().unwrap()[6] > 0.0,
        "the unladen truck should lift off on the bump"
    );
    let mut bytes = vec![0u8; i.serialized_size(s).unwrap()];
    assert_eq!(i.serialize(s, &mut bytes), Status::Ok);
    let s2 = i.deserialize(&bytes, None).unwrap();
    let mut now = t;
    for round in [s, s2] {
        // A detour with other step sizes first: what the stepper keeps between calls (step
        // lengths' exponentials and coefficients) is then different, the result must not be.
        for k in 0..40 {
            let hk = 3.7e-4 + k as f64 * 1e-5;
            assert_eq!(i.do_step(now, hk), Status::Ok);
            now += hk;
        }
        assert_eq!(i.set_fmu_state(round), Status::Ok);
        let mut t = t_saved;
        for expect in &a {
            assert_eq!(i.do_step(t, h), Status::Ok);
            t += h;
            let mut out = [0.0; 7];
            assert_eq!(i.get_real(&f, &mut out), Status::Ok);
            assert_eq!(out.map(f64::to_bits), expect.map(f64::to_bits), "t = {t}");
        }
        now = t;
    }
}

/// An FMU state taken between two road nodes of an ISO 8608 road, with 1 ms steps at the
/// importer's times k·h (where a step starts from the node state the last one carried): the
/// carry is part of the state, so the steps after it, redone from the state and from its bytes
/// after a detour, give the same bits.
#[test]
fn state_round_trip_keeps_the_carried_node_state() {
    let mut i = new(Interface::CoSimulation);
    assert_eq!(
        i.set_integer(&[vr("road_profile"), vr("iso_class")], &[5, 3]),
        Status::Ok
    );
    assert_eq!(i.set_real(&[vr("Vx")], &[22.22]), Status::Ok);
    initialize(&mut i, 2.0);
    let f = ["F1", "F2", "F3", "F4", "F1_max", "F4_std"].map(vr);
    let h = 1e-3;
    for k in 0..500 {
        assert_eq!(i.do_step(k as f64 * h, h), Status::Ok);
    }
    assert!(
        i.model.motion.carry.valid,
        "a step ending between two nodes leaves its last node's state"
    );
    let s = i.get_fmu_state(None).unwrap();
    let mut a = Vec::new();
    for k in 500..800 {
        assert_eq!(i.do_step(k as f64 * h, h), Status::Ok);
        let mut out = [0.0; 6];
        assert_eq!(i.get_real(&f, &mut out), Status::Ok);
        a.push(out);
    }
    let mut bytes = vec![0u8; i.serialized_size(s).unwrap()];
    assert_eq!(i.serialize(s, &mut bytes), Status::Ok);
    let s2 = i.deserialize(&bytes, None).unwrap();
    for round in [s, s2] {
        // A detour first, so that the instance's own carry is another one.
        for k in 800..830 {
            assert_eq!(i.do_step(k as f64 * h, h), Status::Ok);
        }
        assert_eq!(i.set_fmu_state(round), Status::Ok);
        for (k, expect) in (500..800).zip(&a) {
            assert_eq!(i.do_step(k as f64 * h, h), Status::Ok);
            let mut out = [0.0; 6];
            assert_eq!(i.get_real(&f, &mut out), Status::Ok);
            assert_eq!(out.map(f64::to_bits), expect.map(f64::to_bits), "step {k}");
        }
    }
}

/// Away from the bump, the step and the plank edges the road is level under every axle group
/// and a step of at most 1 ms takes the flat road's fast path with the road's height as input;
/// steps longer than 1 ms never do. The two agree at common times to 1e-10 of the static load
/// on each of those roads, laden and unladen (the unladen truck lifts off on the bump), at a
/// speed whose road nodes fall between the steps.
#[test]
fn level_stretches_of_a_road_step_like_a_raised_flat_road() {
    let run = |road: i32, load: f64, h: f64, every: usize| -> Vec<[f64; 4]> {
        let mut i = new(Interface::CoSimulation);
        assert_eq!(i.set_integer(&[vr("road_profile")], &[road]), Status::Ok);
        let x = 13.89 * 0.5 - 1.365;
        assert_eq!(
            i.set_real(
                &[
                    vr("Vx"),
                    vr("load_fraction"),
                    vr("bump_x"),
                    vr("step_x"),
                    vr("plank_x")
                ],
                &[13.89, load, x, x, x]
            ),
            Status::Ok
        );
        assert_eq!(i.setup_experiment(None, 0.0, Some(2.1)), Status::Ok);
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        let mut out = Vec::new();
        for k in 0..(2.1 / h).round() as usize {
            assert_eq!(i.do_step(k as f64 * h, h), Status::Ok);
            if (k + 1) % every == 0 {
                let f = get(&mut i, &["F1", "F2", "F3", "F4"]);
                out.push([f[0], f[1], f[2], f[3]]);
            }
        }
        out
    };
    for road in [1, 2, 3] {
        for load in [1.0, 0.0] {
            let f0 = Truck::new(crate::truck::Params {
                load_fraction: load,
                ..Default::default()
            })
            .unwrap()
            .static_forces();
            let fine = run(road, load, 0.7e-3, 10);
            let long = run(road, load, 7e-3, 1);
            assert_eq!(fine.len(), long.len());
            for (k, (a, b)) in fine.iter().zip(&long).enumerate() {
                for j in 0..4 {
                    let d = (a[j] - b[j]).abs() / f0[j];
                    assert!(d < 1e-10, "road {road}, load {load}: F{} at t = {} s differs by {d:e} of the static load", j + 1, (k + 1) as f64 * 7e-3);
                }
            }
        }
    }
}

#[test]
fn every_single_byte_corruption_of_a_state_is_refused() {
    let mut i = ready(Interface::CoSimulation);
    assert_eq!(i.set_real(&[vr("z3")], &[0.02]), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.05), Status::Ok);
    let s = i.get_fmu_state(None).unwrap();
    let mut b = vec![0u8; i.serialized_size(s).unwrap()];
    assert_eq!(i.serialize(s, &mut b), Status::Ok);
    for k in 0..b.len() {
        let mut c = b.clone();
        c[k] ^= 0x5a;
        assert!(
            i.deserialize(&c, None).is_err(),
            "flipping byte {k} was not detected"
        );
    }
    for n in [0, 7, 31, 32, b.len() - 1] {
        assert!(i.deserialize(&b[..n], None).is_err(), "{n} bytes");
    }
    assert!(i.deserialize(&b, None).is_ok());
}

#[test]
fn snapshot_payload_round_trips() {
    let s = TruckSnapshot {
        params: Params {
            load_fraction: 0.5,
            Vx: 12.5,
            ..Params::default()
        },
        settings: Settings {
            road_profile: 6,
            profile_file: "roads/E4 km 12.csv".into(),
            ..Settings::default()
        },
        contact: crate::truck::contact::ContactSet::from_bits(0b1011).unwrap(),
        x: std::array::from_fn(|i| i as f64 * 1e-3 - 0.004),
        z: [0.01, 0.0, -0.02, 0.03],
        zdot: [0.0, 0.5, 0.0, 0.0],
        dz: [0.0, 0.0, 0.1, 0.0],
        stats_start: 2.5,
        stats: {
            let mut st = crate::truck::stats::ForceStats::new(2.5, [9e4, 1.2e5, 1.1e5, 1.1e5]);
            st.sample(2.0, [9.1e4, 1.2e5, 1.0e5, 1.1e5], [false; 4]);
            st.sample(3.0, [9.3e4, 1.1e5, 0.0, 1.0e5], [false, false, true, false]);
            st
        },
        carry: crate::truck::drive::NodeCarry::NONE,
    };
    let mut b = Vec::new();
    snapshot::encode(&s, &mut b);
    assert_eq!(snapshot::decode(&b).unwrap(), s);
    let mut bad = b.clone();
    // Before the statistics (32 f64) and the carry's flag (u64).
    let o = b.len() - 8 - 32 * 8 - 4 - "roads/E4 km 12.csv".len() - 3 * 4 - 4;
    bad[o] = 0b1_0000;
    assert!(snapshot::decode(&bad).unwrap_err().contains("contact"));
    // A statistic that cannot be (negative time without contact) is refused.
    let mut bad = b.clone();
    let off = b.len() - 16;
    bad[off..off + 8].copy_from_slice(&(-1.0f64).to_le_bytes());
    assert!(snapshot::decode(&bad).unwrap_err().contains("statistics"));
    // A flag that is neither 0 nor 1, or one that promises a carry the bytes do not hold.
    let mut bad = b.clone();
    let flag = b.len() - 8;
    bad[flag] = 2;
    assert!(snapshot::decode(&bad).unwrap_err().contains("flag"));
    bad[flag] = 1;
    assert!(snapshot::decode(&bad).is_err());

    // With a node state carried: every number of it round-trips, the form's hash as bits.
    let mut c = s.clone();
    c.carry = crate::truck::drive::NodeCarry {
        valid: true,
        node: 1234.0,
        end: 2.75,
        form: 0xfff8_0000_0000_0001,
        x_end: crate::truck::assembly::Vec20::from_fn(|i, _| i as f64 * 1e-3),
        z: crate::truck::assembly::Vec4::new(0.01, 0.0, -0.02, 0.03),
        eta: {
            let mut e = crate::truck::modal_step::Modal::ZERO;
            e.re = std::array::from_fn(|i| 1e-4 * i as f64);
            e.im = std::array::from_fn(|i| -1e-4 * i as f64);
            e.alpha[3] = 0.5;
            e.beta[9] = -0.25;
            e
        },
    };
    let mut bc = Vec::new();
    snapshot::encode(&c, &mut bc);
    assert_eq!(bc.len(), b.len() + 8 * (3 + 20 + 4 + 40 + 20));
    assert_eq!(snapshot::decode(&bc).unwrap(), c);
    // A non-finite number in it, or a node index that is not whole, is refused.
    for (at, v) in [(bc.len() - 8, f64::NAN), (b.len(), 12.5)] {
        let mut bad = bc.clone();
        bad[at..at + 8].copy_from_slice(&v.to_le_bytes());
        assert!(snapshot::decode(&bad).unwrap_err().contains("carried node"));
    }
    // Without the flag's promise, its bytes are too many.
    let mut bad = bc.clone();
    bad[flag] = 0;
    assert!(snapshot::decode(&bad).is_err());
}

/// ME right-hand side: ẋ = A x + B u (+ E u̇) of the report, here checked against the
/// matrices the exact stepper uses and against a CS step.
#[test]
fn model_exchange_derivatives_are_the_state_space_model() {
    let mut m = ready(Interface::ModelExchange);
    assert_eq!(m.set_real(&[vr("z2")], &[0.01]), Status::Ok);
    assert!(m.new_discrete_states().is_ok());
    assert_eq!(m.enter_continuous_time_mode(), Status::Ok);
    let mut x: Vec<f64> = (0..20)
        .map(|k| 1e-3 * ((k * 7 % 11) as f64 - 5.0))
        .collect();
    x[NQ + 1] = 0.05;
    assert_eq!(m.set_continuous_states(&x), Status::Ok);
    let mut d = vec![0.0; 20];
    assert_eq!(m.get_derivatives(&mut d), Status::Ok);
    let truck = Truck::new(Params::default()).unwrap();
    let xv = Vec20::from_column_slice(&x);
    // The full state-space product, not the FMU's structured right-hand side.
    let ss = truck.state_space();
    let expect = ss.a * xv + ss.b * Vec4::new(0.0, 0.01, 0.0, 0.0);
    for k in 0..20 {
        assert!(
            (d[k] - expect[k]).abs() <= 1e-12 * expect[k].abs().max(1.0),
            "{k}: {} vs {}",
            d[k],
            expect[k]
        );
    }
    // The derivative variables read the same values.
    let names: Vec<String> = (0..20)
        .map(|k| {
            table()[Inst::info_of().derivatives[k] as usize]
                .name
                .clone()
        })
        .collect();
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    assert_eq!(get(&mut m, &refs), d);
}

impl Inst {
    fn info_of() -> &'static crate::fmi::model::ModelInfo {
        <TruckFmu as crate::fmi::model::Model>::info()
    }
}

#[test]
fn nan_states_are_refused_with_the_state_named() {
    let mut m = ready(Interface::ModelExchange);
    assert!(m.new_discrete_states().is_ok());
    assert_eq!(m.enter_continuous_time_mode(), Status::Ok);
    let mut x = [0.0; 20];
    x[3] = f64::NAN;
    assert_eq!(m.set_continuous_states(&x), Status::Error);
    let mut back = [1.0; 20];
    assert_eq!(m.get_continuous_states(&mut back), Status::Ok);
    assert!(
        back.iter().all(|v| *v == 0.0),
        "the refused call changed nothing"
    );
    let mut ind = [0.0; 4];
    assert_eq!(m.get_event_indicators(&mut ind), Status::Ok);
    assert!(
        ind.iter().all(|v| (*v - 1.0).abs() < 1e-12),
        "at rest every tyre carries its static load: {ind:?}"
    );
    assert_eq!(
        m.get_event_indicators(&mut [0.0; 3]),
        Status::Error,
        "wrong ni"
    );
}

#[test]
fn time_events_bracket_the_step_under_every_axle() {
    let mut m = new(Interface::ModelExchange);
    assert_eq!(m.setup_experiment(None, 0.0, Some(3.0)), Status::Ok);
    assert_eq!(m.set_integer(&[vr("road_profile")], &[2]), Status::Ok);
    // The road's own events only (with lift-off, predicted contact changes come in between:
    // `predicted_contact_changes_are_time_events_with_a_restart`).
    assert_eq!(m.set_boolean(&[vr("tyre_liftoff")], &[false]), Status::Ok);
    assert_eq!(m.enter_initialization_mode(), Status::Ok);
    assert_eq!(m.exit_initialization_mode(), Status::Ok);
    let p = Params::default();
    let dt = crate::truck::drive::ROAD_DX / p.Vx;
    let mut t = 0.0;
    let mut events = Vec::new();
    loop {
        assert_eq!(m.set_time(t), Status::Ok);
        let e = m.new_discrete_states().unwrap();
        // The road kinks at each of its events: the importer's solver must restart there.
        assert_eq!(e.values_changed, t > 0.0, "restart at t = {t}");
        match e.next_event_time {
            Some(te) => {
                assert!(te > t);
                events.push(te);
                t = te;
            }
            None => break,
        }
    }
    // Per axle group, the nodes around the step: two, or three where the step lies on a node
    // (the default step_x does at 20 m/s: either neighbouring interval may hold the jump).
    let mut groups: Vec<Vec<f64>> = Vec::new();
    for &te in &events {
        match groups.last_mut() {
            Some(g) if te - g[g.len() - 1] < 1.5 * dt => g.push(te),
            _ => groups.push(vec![te]),
        }
    }
    assert_eq!(groups.len(), 4, "{events:?}");
    for (i, (s, g)) in p.axle_offsets().iter().zip(&groups).enumerate() {
        let tau = (p.step_x + s) / p.Vx;
        let (a, b) = (g[0], g[g.len() - 1]);
        let on_node = ((tau / dt) - (tau / dt).round()).abs() < 1e-6;
        assert_eq!(g.len(), if on_node { 3 } else { 2 }, "axle {i}: {g:?}");
        assert!(
            a < tau - 0.5 * dt && tau + 0.5 * dt < b + 1e-12 || !on_node && a <= tau && tau <= b,
            "axle {i}: {tau} not inside {g:?}"
        );
        assert!(
            (b - a - (g.len() - 1) as f64 * dt).abs() < 1e-9,
            "axle {i}: node spacing {g:?}"
        );
    }
}

/// The layer's input watch: an input changed behind the solver (set at a time before the
/// latest right-hand side, none evaluated since) asks for a step event and a restart; set before
/// a right-hand side, as a Modelica tool does, it does not.
#[test]
fn inputs_changed_behind_the_solver_restart_it() {
    let mut m = ready(Interface::ModelExchange);
    assert!(!m.new_discrete_states().unwrap().values_changed);
    assert_eq!(m.enter_continuous_time_mode(), Status::Ok);
    let mut d = [0.0; 20];
    // A solver that sets the input before its right-hand side: no event.
    assert_eq!(m.set_time(0.002), Status::Ok);
    assert_eq!(m.set_real(&[vr("z1")], &[0.01]), Status::Ok);
    assert_eq!(m.get_derivatives(&mut d), Status::Ok);
    assert_eq!(m.completed_integrator_step().unwrap(), (false, false));
    // An importer that integrated ahead (to 0.01 s) and then sets a new input at 0.005 s.
    assert_eq!(m.set_time(0.01), Status::Ok);
    assert_eq!(m.get_derivatives(&mut d), Status::Ok);
    assert_eq!(m.set_time(0.005), Status::Ok);
    assert_eq!(
        m.set_real(&[vr("z1")], &[0.01]),
        Status::Ok,
        "the same value is no change"
    );
    assert_eq!(m.completed_integrator_step().unwrap(), (false, false));
    assert_eq!(m.set_real(&[vr("z1")], &[0.02]), Status::Ok);
    assert_eq!(
        m.completed_integrator_step().unwrap(),
        (true, false),
        "a step event for the restart"
    );
    assert_eq!(m.enter_event_mode(), Status::Ok);
    assert!(m.new_discrete_states().unwrap().values_changed);
    assert_eq!(m.enter_continuous_time_mode(), Status::Ok);
    assert_eq!(
        m.completed_integrator_step().unwrap(),
        (false, false),
        "once"
    );
}

/// fmi2GetDirectionalDerivative against the Jacobian's definition: central differences of
/// the FMU's own derivatives and outputs (fmi2GetDerivatives, fmi2GetReal), a code path that
/// does not use the directional-derivative code. The model is linear, so the difference
/// quotient is exact but for rounding: 1e-6 steps of states of order 1e-3 leave ~1e-9.
#[test]
fn directional_derivatives_are_the_jacobian() {
    let mut m = ready(Interface::ModelExchange);
    let info = Inst::info_of();
    let mut fd = ready(Interface::ModelExchange);
    assert!(fd.new_discrete_states().is_ok());
    assert_eq!(fd.enter_continuous_time_mode(), Status::Ok);
    let mut x0 = vec![0.0; 20];
    assert_eq!(fd.get_continuous_states(&mut x0), Status::Ok);
    let forces = [vr("F1"), vr("F2"), vr("F3"), vr("F4"), vr("F_total")];
    // ẋ and F at x0 + s·e_c.
    let mut at = |c: usize, s: f64| -> (Vec<f64>, Vec<f64>) {
        let mut x = x0.clone();
        x[c] += s;
        assert_eq!(fd.set_continuous_states(&x), Status::Ok);
        let (mut d, mut f) = (vec![0.0; 20], vec![0.0; forces.len()]);
        assert_eq!(fd.get_derivatives(&mut d), Status::Ok);
        assert_eq!(fd.get_real(&forces, &mut f), Status::Ok);
        (d, f)
    };
    let e = 1e-6;
    for c in 0..20 {
        let (mut out, mut fout) = (vec![0.0; 20], vec![0.0; forces.len()]);
        assert_eq!(
            m.directional_derivative(&info.derivatives, &[info.states[c]], &[1.0], &mut out),
            Status::Ok
        );
        assert_eq!(
            m.directional_derivative(&forces, &[info.states[c]], &[1.0], &mut fout),
            Status::Ok
        );
        let ((dp, fp), (dm, fm)) = (at(c, e), at(c, -e));
        let scale = out.iter().chain(&fout).fold(1.0f64, |a, v| a.max(v.abs()));
        for r in 0..20 {
            let q = (dp[r] - dm[r]) / (2.0 * e);
            assert!(
                (out[r] - q).abs() <= 1e-8 * scale,
                "∂ẋ{r}/∂x{c}: {} vs the difference quotient {q}",
                out[r]
            );
        }
        for r in 0..forces.len() {
            let q = (fp[r] - fm[r]) / (2.0 * e);
            assert!(
                (fout[r] - q).abs() <= 1e-8 * scale,
                "∂F/∂x{c} ({r}): {} vs {q}",
                fout[r]
            );
        }
    }
    // Inputs: ∂F2/∂z2 is the tyre stiffness (report eq. A: F = k_w (z − y)), and seeds scale.
    let mut df = [0.0; 1];
    assert_eq!(
        m.directional_derivative(&[vr("F2")], &[vr("z2")], &[1.0], &mut df),
        Status::Ok
    );
    assert_eq!(df[0], Params::default().Cwr);
    assert_eq!(
        m.directional_derivative(&[vr("F2")], &[vr("y2")], &[2.0], &mut df),
        Status::Ok
    );
    assert_eq!(df[0], -2.0 * Params::default().Cwr);
    assert_eq!(
        m.directional_derivative(&[vr("F2")], &[vr("Csf")], &[1.0], &mut df),
        Status::Error,
        "a parameter is no known"
    );
    assert_eq!(
        m.directional_derivative(&[vr("z1")], &[vr("z2")], &[1.0], &mut df),
        Status::Error,
        "an input is no unknown"
    );
    let mut cs = ready(Interface::CoSimulation);
    assert_eq!(
        cs.directional_derivative(&[vr("F3")], &[vr("z3")], &[1.0], &mut df),
        Status::Ok
    );
    assert_eq!(df[0], Params::default().Cwtf);
    assert_eq!(
        cs.directional_derivative(&[vr("F3")], &[vr("y3")], &[1.0], &mut df),
        Status::Error,
        "no states in CS"
    );
}

/// An ISO road case set up for the statistics tests: class C, seed 3, stats from 1 s.
fn iso_case(liftoff: bool, load: f64) -> Inst {
    let mut i = new(Interface::CoSimulation);
    assert_eq!(
        i.set_integer(
            &[vr("road_profile"), vr("iso_class"), vr("road_seed")],
            &[5, 5, 3]
        ),
        Status::Ok
    );
    assert_eq!(i.set_boolean(&[vr("tyre_liftoff")], &[liftoff]), Status::Ok);
    assert_eq!(
        i.set_real(
            &[vr("stats_start"), vr("load_fraction"), vr("Vx")],
            &[1.0, load, 25.0]
        ),
        Status::Ok
    );
    assert_eq!(i.setup_experiment(None, 0.0, Some(3.0)), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    i
}

const STAT_NAMES: [&str; 25] = [
    "F1_max",
    "F2_max",
    "F3_max",
    "F4_max",
    "F1_min",
    "F2_min",
    "F3_min",
    "F4_min",
    "F1_mean",
    "F2_mean",
    "F3_mean",
    "F4_mean",
    "F1_std",
    "F2_std",
    "F3_std",
    "F4_std",
    "DLC1",
    "DLC2",
    "DLC3",
    "DLC4",
    "t_off1",
    "t_off2",
    "t_off3",
    "t_off4",
    "stats_time",
];

/// One 3 s doStep gives the statistics of 4 ms steps (at 25 m/s the ISO road's 20 mm nodes are
/// 0.8 ms apart: 4 ms is five of them, the same internal steps), and those agree with the
/// 1 kHz history of a run with 1 ms steps (the same trajectory sampled elsewhere).
#[test]
fn force_statistics_do_not_depend_on_the_communication_step() {
    for liftoff in [false, true] {
        let mut one = iso_case(liftoff, 0.0);
        assert_eq!(one.do_step(0.0, 3.0), Status::Ok);
        let a = get(&mut one, &STAT_NAMES);
        let mut four = iso_case(liftoff, 0.0);
        for k in 0..750 {
            assert_eq!(four.do_step(k as f64 * 4e-3, 4e-3), Status::Ok);
        }
        let b = get(&mut four, &STAT_NAMES);
        let f0 = get(
            &mut four,
            &["F1_static", "F2_static", "F3_static", "F4_static"],
        );
        for (k, name) in STAT_NAMES.iter().enumerate() {
            let scale = if name.starts_with("DLC") {
                1.0
            } else if name.starts_with('s') {
                1e-3
            } else {
                f0[k % 4]
            };
            // The time without contact sums the intervals between located lift-offs and
            // landings; the two runs reach each of them from other step starts, so each is
            // located to other roundings: 1.0e-12 s apart over this road's events (measured),
            // bound 3e-12 s.
            let bound = if name.starts_with("t_off") {
                3e-12
            } else {
                1e-9 * scale
            };
            assert!(
                (a[k] - b[k]).abs() <= bound,
                "{name} (lift-off {liftoff}): one step {} vs 4 ms steps {}",
                a[k],
                b[k]
            );
        }
        assert!((a[24] - 2.0).abs() < 1e-9, "stats_time {}", a[24]);
        let mut fine = iso_case(liftoff, 0.0);
        let mut hist: Vec<[f64; 4]> = Vec::new();
        for k in 0..3000 {
            let t = k as f64 * 1e-3;
            if t >= 1.0 - 1e-12 {
                let f = get(&mut fine, &["F1", "F2", "F3", "F4"]);
                hist.push([f[0], f[1], f[2], f[3]]);
            }
            assert_eq!(fine.do_step(t, 1e-3), Status::Ok);
        }
        let f = get(&mut fine, &["F1", "F2", "F3", "F4"]);
        hist.push([f[0], f[1], f[2], f[3]]);
        for i in 0..4 {
            let col: Vec<f64> = hist.iter().map(|r| r[i]).collect();
            let hmax = col.iter().copied().fold(f64::MIN, f64::max);
            let hmin = col.iter().copied().fold(f64::MAX, f64::min);
            let range = hmax - hmin;
            assert!(
                (a[i] - hmax).abs() < 0.01 * range,
                "F{}_max {} vs 1 kHz history {hmax}",
                i + 1,
                a[i]
            );
            assert!(
                (a[4 + i] - hmin).abs() < 0.01 * range,
                "F{}_min {} vs 1 kHz history {hmin}",
                i + 1,
                a[4 + i]
            );
            // Trapezoidal mean and std of the 1 kHz history.
            let n = col.len() - 1;
            let mean = (0..n).map(|k| 0.5 * (col[k] + col[k + 1])).sum::<f64>() / n as f64;
            let ms = (0..n)
                .map(|k| ((col[k] - mean).powi(2) + (col[k + 1] - mean).powi(2)) * 0.5)
                .sum::<f64>()
                / n as f64;
            let std = ms.sqrt();
            assert!(
                (a[8 + i] - mean).abs() < 1e-3 * std,
                "F{}_mean {} vs {mean}",
                i + 1,
                a[8 + i]
            );
            assert!(
                (a[12 + i] - std).abs() < 0.01 * std,
                "F{}_std {} vs {std}",
                i + 1,
                a[12 + i]
            );
            assert!((a[16 + i] - a[12 + i] / f0[i]).abs() < 1e-15);
        }
        let off: f64 = a[20..24].iter().sum();
        if liftoff {
            assert!(
                off > 0.0,
                "the unladen truck on class E at 25 m/s should lift off"
            );
            assert!(
                a[4..8].iter().all(|&m| m >= 0.0),
                "a lift-off tyre never pulls"
            );
        } else {
            assert!(
                a[4..8].iter().any(|&m| m < 0.0) && off > 0.0,
                "the linear tyre goes into tension there"
            );
        }
    }
}

/// Rolling back with an FMU state rolls the statistics back too (the iterated master).
#[test]
fn force_statistics_roll_back_with_the_state() {
    let mut i = iso_case(true, 0.5);
    for k in 0..1500 {
        assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), Status::Ok);
    }
    let s = i.get_fmu_state(None).unwrap();
    let before = get(&mut i, &STAT_NAMES);
    assert_eq!(i.do_step(1.5, 0.5), Status::Ok);
    assert_ne!(get(&mut i, &STAT_NAMES), before);
    assert_eq!(i.set_fmu_state(s), Status::Ok);
    assert_eq!(get(&mut i, &STAT_NAMES), before);
}

/// fmi2GetReal of F1..F4 alone returns the forces the last step ended with; asked together
/// with another variable it computes them afresh. Whatever happens between steps (new inputs,
/// input rates, a rewind to an FMU state, steps of another size), both must agree bit for bit:
/// the kept forces are never stale.
#[test]
fn forces_kept_from_the_step_are_the_forces() {
    let f: Vec<u32> = ["F1", "F2", "F3", "F4"].iter().map(|n| vr(n)).collect();
    let mut fresh_vrs = f.clone();
    fresh_vrs.push(vr("Vx"));
    let z: Vec<u32> = ["z1", "z2", "z3", "z4"].iter().map(|n| vr(n)).collect();
    // Damped tyres, so that the forces depend on the rates of the inputs too.
    let mut i = new(Interface::CoSimulation);
    assert_eq!(i.setup_experiment(None, 0.0, Some(10.0)), Status::Ok);
    let damping: Vec<u32> = ["Dwf", "Dwr", "Dwtf", "Dwtr"]
        .iter()
        .map(|n| vr(n))
        .collect();
    assert_eq!(
        i.set_real(&damping, &[2000.0, 3000.0, 2500.0, 1500.0]),
        Status::Ok
    );
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    let check = |i: &mut Inst, what: &str| {
        let mut kept = [f64::NAN; 4];
        assert_eq!(i.get_real(&f, &mut kept), Status::Ok);
        let mut fresh = [f64::NAN; 5];
        assert_eq!(i.get_real(&fresh_vrs, &mut fresh), Status::Ok);
        for k in 0..4 {
            assert_eq!(
                kept[k].to_bits(),
                fresh[k].to_bits(),
                "{what}: F{} kept {} against fresh {}",
                k + 1,
                kept[k],
                fresh[k]
            );
        }
    };
    let mut t = 0.0;
    let mut saved = None;
    for n in 0..60 {
        let h = if n % 7 == 3 { 2.5e-4 } else { 1e-3 };
        let zn = 0.01 * ((n as f64) * 0.37).sin();
        assert_eq!(i.set_real(&z, &[zn, -zn, 0.5 * zn, 0.0]), Status::Ok);
        check(&mut i, "after setting z");
        assert_eq!(i.do_step(t, h), Status::Ok);
        t += h;
        check(&mut i, "after a step");
        if n % 5 == 1 {
            // New rates of the inputs as they are: the damper forces change now.
            let rates = [0.2, -0.1, 0.05, 0.3];
            assert_eq!(
                i.set_real_input_derivatives(&z, &[1; 4], &rates),
                Status::Ok
            );
            check(&mut i, "after setting the rates of z");
        }
        if n == 20 {
            saved = Some((i.get_fmu_state(None).unwrap(), t));
        }
        if n == 40 {
            let (s, ts) = saved.unwrap();
            assert_eq!(i.set_fmu_state(s), Status::Ok);
            t = ts;
            check(&mut i, "after a rewind");
        }
    }
}

/// A vehicle from the process's kept ones is the vehicle built afresh, for the parameters
/// asked, whatever was kept or dropped before (more parameter sets than are kept).
#[test]
fn kept_trucks_are_the_trucks_built_afresh() {
    let sets: Vec<Params> = (0..KEPT_TRUCKS + 5)
        .map(|k| Params {
            load_fraction: (k % 5) as f64 / 4.0,
            Vx: 5.0 + k as f64,
            ..Params::default()
        })
        .collect();
    // Twice round: the second time the first sets have been dropped and the last are kept.
    for round in 0..2 {
        for p in sets.iter().chain(sets.iter().rev()) {
            // Its modal forms apart: instances of other tests may have given some back.
            let kept = format!("{:?}", built_truck(p).unwrap().as_built());
            let fresh = format!("{:?}", Truck::new(p.clone()).unwrap());
            assert!(
                kept == fresh,
                "round {round}: the kept truck for {p:?} is not the one built afresh"
            );
        }
    }
    // −0 and 0 are different parameters here (the same value, not the same bits).
    let zero = Params {
        x_start: 0.0,
        ..Params::default()
    };
    let minus = Params {
        x_start: -0.0,
        ..Params::default()
    };
    assert_eq!(
        built_truck(&zero).unwrap().params().x_start.to_bits(),
        0.0f64.to_bits()
    );
    assert_eq!(
        built_truck(&minus).unwrap().params().x_start.to_bits(),
        (-0.0f64).to_bits()
    );
}

/// A freed instance gives the modal forms its vehicle built to the kept vehicle of its
/// parameters, so the next case on them starts with them (a form costs as much as 1800 road
/// nodes); that case's outputs are the bits of the first, whose vehicle built its own.
#[test]
fn the_next_case_takes_the_modal_forms_the_last_one_built() {
    // Parameters of this test alone, so that no other test's instance gives back to them.
    let (vx, load) = (19.75, 0.375);
    let ours = |t: &Truck| t.params().Vx == vx && t.params().load_fraction == load;
    let tried = || {
        KEPT.lock()
            .unwrap()
            .iter()
            .find(|t| ours(t))
            .map(Truck::modal_forms_tried)
    };
    let outputs = [
        "F1", "F2", "F3", "F4", "F1_max", "F4_max", "F2_min", "DLC1", "DLC3",
    ];
    let case = |i: &mut Inst| -> Vec<u64> {
        assert_eq!(i.setup_experiment(None, 0.0, Some(3.0)), Status::Ok);
        let ints = [vr("road_profile"), vr("iso_class"), vr("road_seed")];
        assert_eq!(i.set_integer(&ints, &[5, 3, 41]), Status::Ok);
        assert_eq!(
            i.set_real(&[vr("Vx"), vr("load_fraction")], &[vx, load]),
            Status::Ok
        );
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        // One step over the case: fractions of a node interval at both ends (the modal form).
        assert_eq!(i.do_step(0.0, 3.0), Status::Ok);
        get(i, &outputs).iter().map(|v| v.to_bits()).collect()
    };
    // The kept vehicles go with the last instance: this one holds them between the cases.
    let _hold = new(Interface::CoSimulation);
    let mut first = new(Interface::CoSimulation);
    let want = case(&mut first);
    assert_eq!(tried(), Some(0), "kept as built, before any form");
    drop(first);
    let given = tried().expect("the vehicle is kept");
    assert!(given > 0, "the freed instance gave back no modal form");
    let sizes = KEPT
        .lock()
        .unwrap()
        .iter()
        .find(|t| ours(t))
        .map(Truck::cached_step_sizes);
    // Built with the 1 ms check; the case's whole node intervals gave one more.
    assert!(
        sizes > Some(1),
        "the freed instance gave back no discretisation: {sizes:?}"
    );
    let mut second = new(Interface::CoSimulation);
    assert_eq!(case(&mut second), want, "the case on adopted forms");
    // And after fmi2Reset (which drops the model too).
    assert_eq!(second.reset(), Status::Ok);
    assert_eq!(case(&mut second), want, "the case after a reset");
}
