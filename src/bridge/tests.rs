//! The bridge through the generic layer.

use super::variables::{by_name, info, table};
use super::*;
use crate::fmi::instance::Instance;
use crate::fmi::logger::Logger;
use crate::fmi::{Interface, Status};

type Inst = Instance<BridgeFmu>;

fn vr(n: &str) -> u32 {
    by_name(n).unwrap().vr
}

fn ready(interface: Interface) -> Inst {
    let mut i = Inst::instantiate(crate::fmi::fmi2::instantiation(
        Some("b"),
        interface,
        Some(&info().guid),
        None,
        Logger::silent(),
        false,
    ))
    .unwrap();
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    i
}

#[test]
fn checked_in_model_description_is_current() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription/Bridge.xml");
    assert!(
        std::fs::read_to_string(path).unwrap_or_default() == model_description_xml(),
        "modelDescription/Bridge.xml is out of date: run `cargo xtask md`"
    );
    let path3 = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/fmi3/Bridge.xml"
    );
    assert!(
        std::fs::read_to_string(path3).unwrap_or_default() == super::model_description_xml3(),
        "modelDescription/fmi3/Bridge.xml is out of date: run `cargo xtask md`"
    );
    assert_eq!(table().len(), 3 * N_LOADS + 2 + 7 + 3 + 4 * MAX_MODES);
}

/// A load parked at midspan: the beam settles to the closed-form static deflection and
/// moment, and the deck displacement under the load is the deflection there, upward.
#[test]
fn parked_load_gives_the_static_solution() {
    let mut i = ready(Interface::CoSimulation);
    let mid = DEFAULT_BEAM.x0 + DEFAULT_BEAM.span / 2.0;
    assert_eq!(i.set_real(&[vr("F3"), vr("x3")], &[1e5, mid]), Status::Ok);
    for k in 0..20_000 {
        assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), Status::Ok);
    }
    let mut out = [0.0; 3];
    assert_eq!(
        i.get_real(&[vr("w_mid"), vr("M_mid"), vr("w3")], &mut out),
        Status::Ok
    );
    let b = DEFAULT_BEAM;
    let (v0, m0) = (1e5 * b.span.powi(3) / (48.0 * b.ei), 1e5 * b.span / 4.0);
    assert!((out[0] - v0).abs() < 2e-3 * v0, "{} vs {v0}", out[0]);
    assert!(
        (out[1] - m0).abs() < 1e-6 * m0,
        "mode acceleration gives the exact static moment: {} vs {m0}",
        out[1]
    );
    assert!(
        (out[2] + out[0]).abs() < 1e-15,
        "w3 is the upward deck displacement under load 3"
    );
}

/// ME right-hand side and CS exact steps describe the same beam: under a load parked off
/// midspan (a held input, for which CS is exact), a classical RK4 integration of the ME
/// derivatives at 10 µs follows the CS result (0.2 s, 1 ms steps) to its truncation error,
/// measured 4.4e-13 of w_mid (the fastest of the 10 modes has h·ω = 0.064).
#[test]
fn model_exchange_follows_co_simulation() {
    let (mut cs, mut me) = (
        ready(Interface::CoSimulation),
        ready(Interface::ModelExchange),
    );
    assert!(me.new_discrete_states().is_ok());
    assert_eq!(me.enter_continuous_time_mode(), Status::Ok);
    let n = info().n_states();
    let mut x = vec![0.0; n];
    let h = 1e-5;
    let xs = DEFAULT_BEAM.x0 + 3.0;
    for inst in [&mut cs, &mut me] {
        assert_eq!(inst.set_real(&[vr("F1"), vr("x1")], &[8e4, xs]), Status::Ok);
    }
    let deriv = |me: &mut Inst, x: &[f64]| -> Vec<f64> {
        let mut d = vec![0.0; x.len()];
        assert_eq!(me.set_continuous_states(x), Status::Ok);
        assert_eq!(me.get_derivatives(&mut d), Status::Ok);
        d
    };
    for k in 0..20_000 {
        if k % 100 == 0 {
            assert_eq!(cs.do_step(k as f64 * h, 100.0 * h), Status::Ok);
        }
        let k1 = deriv(&mut me, &x);
        let k2 = deriv(
            &mut me,
            &x.iter()
                .zip(&k1)
                .map(|(a, b)| a + 0.5 * h * b)
                .collect::<Vec<_>>(),
        );
        let k3 = deriv(
            &mut me,
            &x.iter()
                .zip(&k2)
                .map(|(a, b)| a + 0.5 * h * b)
                .collect::<Vec<_>>(),
        );
        let k4 = deriv(
            &mut me,
            &x.iter()
                .zip(&k3)
                .map(|(a, b)| a + h * b)
                .collect::<Vec<_>>(),
        );
        for i in 0..n {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    assert_eq!(me.set_continuous_states(&x), Status::Ok);
    let (mut a, mut b) = ([0.0], [0.0]);
    assert_eq!(cs.get_real(&[vr("w_mid")], &mut a), Status::Ok);
    assert_eq!(me.get_real(&[vr("w_mid")], &mut b), Status::Ok);
    eprintln!(
        "ME (RK4, 10 µs) vs CS: {:.2e} of w_mid",
        (a[0] - b[0]).abs() / a[0].abs()
    );
    assert!(
        (a[0] - b[0]).abs() < 1e-11 * a[0].abs(),
        "{} vs {}",
        a[0],
        b[0]
    );
    assert_eq!(
        cs.directional_derivative(&[vr("w1")], &[vr("x1")], &[1.0], &mut a),
        Status::Error,
        "not provided"
    );
    assert_eq!(
        cs.set_real_input_derivatives(&[vr("F1")], &[1], &[1.0]),
        Status::Error
    );
}

#[test]
fn bad_values_are_refused_and_states_round_trip() {
    let mut i = Inst::instantiate(crate::fmi::fmi2::instantiation(
        Some("b"),
        Interface::CoSimulation,
        Some(&info().guid),
        None,
        Logger::silent(),
        false,
    ))
    .unwrap();
    assert_eq!(i.set_real(&[vr("EI")], &[-1.0]), Status::Error);
    assert_eq!(i.set_real(&[vr("zeta")], &[f64::NAN]), Status::Error);
    assert_eq!(i.set_integer(&[vr("n_modes")], &[0]), Status::Error);
    assert_eq!(
        i.set_integer(&[vr("n_modes")], &[(MAX_MODES + 1) as i32]),
        Status::Error
    );
    assert_eq!(i.set_integer(&[vr("n_modes")], &[4]), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.set_real(&[vr("F2")], &[f64::INFINITY]), Status::Error);
    assert_eq!(i.set_real(&[vr("F2"), vr("x2")], &[5e4, 24.0]), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.01), Status::Ok);
    let s = i.get_fmu_state(None).unwrap();
    let mut bytes = vec![0; i.serialized_size(s).unwrap()];
    assert_eq!(i.serialize(s, &mut bytes), Status::Ok);
    let mut w = [0.0];
    assert_eq!(i.do_step(0.01, 0.01), Status::Ok);
    assert_eq!(i.get_real(&[vr("w_mid")], &mut w), Status::Ok);
    let s2 = i.deserialize(&bytes, None).unwrap();
    assert_eq!(i.set_fmu_state(s2), Status::Ok);
    let mut w2 = [0.0];
    assert_eq!(i.do_step(0.01, 0.01), Status::Ok);
    assert_eq!(i.get_real(&[vr("w_mid")], &mut w2), Status::Ok);
    assert_eq!(w[0].to_bits(), w2[0].to_bits());
    bytes[60] ^= 4;
    assert!(i.deserialize(&bytes, None).is_err());
}

#[test]
fn trafikverket_eq_1_as_the_report_prints_it() {
    // The report's bridge: l_m = (8 + 10 + 8) / 3, L = 1.3 l_m; at 80 km/h D = 740 / (20 + L) %
    // = 23.667 % (the report prints the denominator, 31.267).
    let l = 1.3 * (8.0 + 10.0 + 8.0) / 3.0;
    assert!((100.0 * trafikverket_amplification(80.0 / 3.6, l) - 740.0 / (20.0 + l)).abs() < 1e-12);
    assert!((100.0 * trafikverket_amplification(80.0 / 3.6, l) - 23.667).abs() < 1e-3);
    // 10 km/h over a 10 m span: 180 / 30 %.
    assert!((trafikverket_amplification(10.0 / 3.6, 10.0) - 0.06).abs() < 1e-15);
}

/// The beam's modes written as a modes file: positions every `dx` over the span, mass-normalised
/// upward shapes √(2/(μL))·sin(jπx/L) (∫μφ² dx = 1), the beam's frequencies and damping.
fn beam_as_modes_file(b: &Beam, dx: f64, path: &std::path::Path) {
    let n = (b.span / dx).round() as usize;
    let x: Vec<f64> = (0..=n).map(|i| i as f64 * b.span / n as f64).collect();
    let amp = (2.0 / (b.mu * b.span)).sqrt();
    let modes: Vec<String> = (1..=b.modes)
        .map(|j| {
            let shape: Vec<f64> = x
                .iter()
                .map(|x| amp * (j as f64 * std::f64::consts::PI * x / b.span).sin())
                .collect();
            format!(
                "{{\"f_hz\": {:?}, \"zeta\": {:?}, \"shape\": {shape:?}}}",
                b.omega(j) / (2.0 * std::f64::consts::PI),
                b.zeta
            )
        })
        .collect();
    std::fs::write(
        path,
        format!(
            "{{\"x_m\": {x:?}, \"modes\": [{}], \"source\": \"the analytic beam\"}}",
            modes.join(",")
        ),
    )
    .unwrap();
}

fn with_modes(file: &str, x_out: f64) -> (Inst, Status) {
    let mut i = Inst::instantiate(crate::fmi::fmi2::instantiation(
        Some("m"),
        Interface::CoSimulation,
        Some(&info().guid),
        None,
        Logger::silent(),
        false,
    ))
    .unwrap();
    assert_eq!(i.set_string(&[vr("modes_file")], &[Some(file)]), Status::Ok);
    assert_eq!(i.set_real(&[vr("x_out")], &[x_out]), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    let s = i.exit_initialization_mode();
    (i, s)
}

/// The report's beam written as a modes file (1 cm grid, the same 10 modes) carries two
/// moving loads like the analytic Bridge.fmu: deck displacements under the loads, the
/// deflection at the middle and at x_out within 1e-12 of the peak (measured 9.5e-16: the
/// spline's error between the nodes is 2e-9 of the tenth mode's amplitude, and that mode
/// carries ~1e-4 of the deflection).
#[test]
fn a_simply_supported_span_by_modes_equals_the_analytic_beam() {
    let dir = std::env::temp_dir().join(format!("tt-modes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("ss10.json");
    beam_as_modes_file(&DEFAULT_BEAM, 0.01, &file);
    let (mut m, st) = with_modes(file.to_str().unwrap(), 3.3);
    assert_eq!(st, Status::Ok);
    let (mut b, st) = with_modes("", 3.3);
    assert_eq!(st, Status::Ok, "an empty modes_file: the beam");
    let names = ["w1", "w2", "w_mid", "w_out"];
    let outs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let (mut worst, mut peak) = (0.0f64, 0.0f64);
    let (v, h) = (20.0, 1e-3);
    for k in 0..1200 {
        let t = k as f64 * h;
        let x = [DEFAULT_BEAM.x0 - 2.0 + v * t, DEFAULT_BEAM.x0 - 6.0 + v * t];
        for inst in [&mut m, &mut b] {
            assert_eq!(
                inst.set_real(
                    &[vr("F1"), vr("F2"), vr("x1"), vr("x2")],
                    &[1.2e5, 8e4, x[0], x[1]]
                ),
                Status::Ok
            );
            assert_eq!(inst.do_step(t, h), Status::Ok);
        }
        let (mut a, mut c) = ([0.0; 4], [0.0; 4]);
        assert_eq!(m.get_real(&outs, &mut a), Status::Ok);
        assert_eq!(b.get_real(&outs, &mut c), Status::Ok);
        for i in 0..4 {
            worst = worst.max((a[i] - c[i]).abs());
            peak = peak.max(c[i].abs());
        }
    }
    eprintln!(
        "modes file vs analytic beam: {:.2e} of the peak deflection {peak:.3e} m",
        worst / peak
    );
    assert!(peak > 1e-3, "the loads must bend the span");
    assert!(worst <= 1e-12 * peak, "{worst:e} of {peak:e}");
    let mut f1 = [0.0; 2];
    assert_eq!(m.get_real(&[vr("f1"), vr("M_mid")], &mut f1), Status::Ok);
    assert!(
        (f1[0] - DEFAULT_BEAM.omega(1) / (2.0 * std::f64::consts::PI)).abs() < 1e-12
            && f1[1] == 0.0
    );
    // An FMU state carries the modes: restored into an instance that never read the file.
    let s = m.get_fmu_state(None).unwrap();
    let mut bytes = vec![0; m.serialized_size(s).unwrap()];
    assert_eq!(m.serialize(s, &mut bytes), Status::Ok);
    std::fs::remove_file(&file).unwrap();
    let mut fresh = ready(Interface::CoSimulation);
    let s2 = fresh.deserialize(&bytes, None).unwrap();
    assert_eq!(fresh.set_fmu_state(s2), Status::Ok);
    for inst in [&mut m, &mut fresh] {
        assert_eq!(inst.do_step(1.2, h), Status::Ok);
    }
    let (mut a, mut c) = ([0.0; 4], [0.0; 4]);
    assert_eq!(m.get_real(&outs, &mut a), Status::Ok);
    assert_eq!(fresh.get_real(&outs, &mut c), Status::Ok);
    assert_eq!(a.map(f64::to_bits), c.map(f64::to_bits));
    std::fs::remove_dir_all(&dir).ok();
}

/// A bad modes file is refused at initialization (exitInitializationMode), and nothing
/// crashes; the reasons themselves are tested in `modes`.
#[test]
fn a_bad_modes_file_is_refused_at_initialization() {
    let dir = std::env::temp_dir().join(format!("tt-badmodes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.json");
    std::fs::write(
        &bad,
        "{\"x_m\": [0, 1, 1], \"modes\": [{\"f_hz\": 2, \"zeta\": 0.02, \"shape\": [0, 1, 0]}]}",
    )
    .unwrap();
    for file in [bad.to_str().unwrap(), "/nonexistent/bridge.json"] {
        let (mut i, st) = with_modes(file, -1.0);
        assert_eq!(st, Status::Error, "{file}");
        assert_eq!(
            i.do_step(0.0, 1e-3),
            Status::Error,
            "no stepping after a refused initialization"
        );
    }
    let good = dir.join("good.json");
    std::fs::write(&good, "{\"x_m\": [0, 5, 10], \"modes\": [{\"f_hz\": 2, \"zeta\": 0.02, \"shape\": [0, 0.01, 0]}]}").unwrap();
    assert_eq!(
        with_modes(good.to_str().unwrap(), 11.0).1,
        Status::Error,
        "x_out beyond the 10 m path"
    );
    assert_eq!(with_modes(good.to_str().unwrap(), 10.0).1, Status::Ok);
    std::fs::remove_dir_all(&dir).ok();
}

/// The modal static sum of a modes file against the beam's closed-form deflection: the
/// report's beam with 40 modes, two loads, at midspan: the terms fall as 1/j⁴, and what the
/// truncation after 40 modes leaves is 3.4e-8 of the deflection (measured).
#[test]
fn the_modal_static_sum_converges_to_the_beams_closed_form() {
    let dir = std::env::temp_dir().join(format!("tt-static-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("ss40.json");
    let b = Beam {
        modes: 40,
        ..DEFAULT_BEAM
    };
    beam_as_modes_file(&b, 0.01, &file);
    let m = ModalBridge::read(&file).unwrap();
    let (f, x) = ([1.2e5, 8e4], [2.0, 7.5]);
    // the closed form needs road coordinates: the path starts at the beam's x0
    let road = x.map(|p| b.x0 + p);
    let mid = m.static_deflection(5.0, &f, &x);
    let exact = b.static_midspan_deflection(&f, &road);
    eprintln!(
        "modal static sum, 40 modes: {:.2e} of the closed form",
        (mid - exact).abs() / exact
    );
    assert!((mid - exact).abs() < 1e-7 * exact, "{mid} vs {exact}");
    assert_eq!(
        m.static_deflection(5.0, &f, &[-1.0, 10.5]),
        0.0,
        "loads off the path"
    );
    std::fs::remove_dir_all(&dir).ok();
}
