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

/// A fresh instance of the bridge, not yet initialized.
fn instance(name: &str, interface: Interface) -> Inst {
    Inst::instantiate(crate::fmi::fmi2::instantiation(
        Some(name),
        interface,
        Some(&info().guid),
        None,
        Logger::silent(),
        false,
    ))
    .unwrap()
}

fn ready(interface: Interface) -> Inst {
    let mut i = instance("b", interface);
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
    assert_eq!(
        table().len(),
        3 * N_LOADS + 2 + 7 + 3 + 4 * MAX_MODES + MAX_EFFECTS + 1
    );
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
    let mut i = instance("b", Interface::CoSimulation);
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
    let mut i = instance("m", Interface::CoSimulation);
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
    // the beam's section too: x_out beyond its 10 m span is refused
    assert_eq!(
        with_modes("", 10.5).1,
        Status::Error,
        "x_out beyond the beam"
    );
    assert_eq!(with_modes("", 10.0).1, Status::Ok);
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

/// The beam's effects by equilibrium of the part left of the section (written here, apart
/// from the influence lines the FMU uses): R_left = Σ F·(L − a)/L, R_right = ΣF − R_left,
/// M(s) = R_left·s − Σ_{a<s} F·(s − a), V(s) = R_left − Σ_{a<s} F (a load on the section
/// counts as right of it).
fn by_equilibrium(b: &Beam, s: f64, f: &[f64], x: &[f64]) -> [f64; 4] {
    let on: Vec<(f64, f64)> = f
        .iter()
        .zip(x)
        .map(|(&f, &x)| (f, x - b.x0))
        .filter(|(_, a)| (0.0..=b.span).contains(a))
        .collect();
    let rl: f64 = on.iter().map(|(f, a)| f * (b.span - a) / b.span).sum();
    let total: f64 = on.iter().map(|(f, _)| f).sum();
    let left = on.iter().filter(|(_, a)| *a < s);
    let m = rl * s - left.clone().map(|(f, a)| f * (s - a)).sum::<f64>();
    let v = rl - left.map(|(f, _)| f).sum::<f64>();
    [m, v, rl, total - rl]
}

/// The truck's four axle groups crawling over the beam (0.25 m per 1 s step, the beam
/// critically damped, so that each step ends settled: the static limit): moment and shear
/// at x_out and both reactions equal equilibrium's to 1e-12 of their peak (measured 4e-16:
/// rounding; a step leaves e^(−ω₁h) = e^(−64) of the change unsettled), the reactions sum to
/// the loads on the span; with `sections` = 3 the moments at the quarter points. The
/// mode-displacement sum of the same 10 modes (Σ e_j·q_j, from the FMU's q_j) misses the
/// moment by 3.2 % and the shear and the reactions by 60 % (measured) — what the
/// mode-acceleration method is for.
#[test]
fn beam_effects_at_crawl_speed_equal_statics() {
    let b = DEFAULT_BEAM;
    let f = [6.0e4, 1.3e5, 1.2e5, 1.1e5];
    let behind = [0.0, 3.8, 9.5, 13.0];
    for sections in [0, 3] {
        let mut i = instance("c", Interface::CoSimulation);
        assert_eq!(
            i.set_real(&[vr("zeta"), vr("x_out")], &[1.0, 3.7]),
            Status::Ok
        );
        assert_eq!(i.set_integer(&[vr("sections")], &[sections]), Status::Ok);
        assert_eq!(i.enter_initialization_mode(), Status::Ok);
        assert_eq!(i.exit_initialization_mode(), Status::Ok);
        let loads: Vec<u32> = (1..=4).map(|k| vr(&format!("F{k}"))).collect();
        let xs: Vec<u32> = (1..=4).map(|k| vr(&format!("x{k}"))).collect();
        let effects: Vec<u32> = (1..=4).map(|k| vr(&format!("effect{k}"))).collect();
        let qs: Vec<u32> = (1..=b.modes).map(|k| vr(&format!("q{k}"))).collect();
        assert_eq!(i.set_real(&loads, &f), Status::Ok);
        let (mut worst, mut peak) = ([0.0f64; 4], [0.0f64; 4]);
        let mut modal_sum_worst = [0.0f64; 4];
        let mut sum_worst = 0.0f64;
        for k in 0..130 {
            let front = b.x0 - 1.0 + 0.25 * k as f64;
            let x = behind.map(|d| front - d);
            assert_eq!(i.set_real(&xs, &x), Status::Ok);
            assert_eq!(i.do_step(k as f64, 1.0), Status::Ok);
            let (mut e, mut q) = ([0.0; 4], vec![0.0; b.modes]);
            assert_eq!(i.get_real(&effects, &mut e), Status::Ok);
            assert_eq!(i.get_real(&qs, &mut q), Status::Ok);
            let expected = if sections == 0 {
                by_equilibrium(&b, 3.7, &f, &x)
            } else {
                [2.5, 5.0, 7.5, -1.0].map(|s| {
                    if s < 0.0 {
                        0.0
                    } else {
                        by_equilibrium(&b, s, &f, &x)[0]
                    }
                })
            };
            for c in 0..4 {
                worst[c] = worst[c].max((e[c] - expected[c]).abs());
                peak[c] = peak[c].max(expected[c].abs());
            }
            if sections == 0 {
                let on: f64 = f
                    .iter()
                    .zip(&x)
                    .filter(|(_, x)| (b.x0..=b.x0 + b.span).contains(*x))
                    .map(|(f, _)| f)
                    .sum();
                sum_worst = sum_worst.max((e[2] + e[3] - on).abs());
                for (c, eff) in beam::beam_effects(b.span, 3.7, 0).iter().enumerate() {
                    let plain: f64 = (0..b.modes).map(|j| eff.modal(&b, j + 1) * q[j]).sum();
                    modal_sum_worst[c] = modal_sum_worst[c].max((plain - expected[c]).abs());
                }
            }
        }
        for c in 0..4 {
            eprintln!(
                "sections {sections}, effect{}: {:.1e} of its peak {:.4e}{}",
                c + 1,
                worst[c] / peak[c].max(1e-300),
                peak[c],
                if sections == 0 {
                    format!(
                        "; the mode-displacement sum {:.1e}",
                        modal_sum_worst[c] / peak[c]
                    )
                } else {
                    String::new()
                }
            );
            assert!(
                worst[c] <= 1e-12 * peak[c],
                "effect{}: {:e}",
                c + 1,
                worst[c]
            );
        }
        if sections == 0 {
            assert!(peak.iter().all(|p| *p > 1e4), "{peak:?}");
            assert!(sum_worst <= 1e-12 * f.iter().sum::<f64>(), "{sum_worst}");
            assert!(modal_sum_worst[0] > 1e-2 * peak[0], "{modal_sum_worst:?}");
            for c in 1..4 {
                assert!(modal_sum_worst[c] > 0.3 * peak[c], "{modal_sum_worst:?}");
            }
        } else {
            assert_eq!(
                (worst[3], peak[3]),
                (0.0, 0.0),
                "effect4 unused with 3 sections"
            );
        }
    }
}

/// A modes file of the beam's own modes with its four effects (influence lines and modal
/// values from the closed forms, on a 1 cm grid, the section on a node) gives the beam's
/// effects over a 20 m/s crossing of two loads: within 1e-13 of each effect's peak (measured
/// 2.3e-15, rounding: the moment's influence line is linear between nodes, and the spline of
/// a sine on a 1 cm grid is within 2e-9 of it for the tenth mode; the shear away from its section's jump, which the file's linear interpolation
/// spreads over the 1 cm beside it). Two wheel lines (the file's lines at 1.5 and 0.5 times
/// the shape, and the influence lines likewise) give the same as one: the mean is what the
/// half vehicle meets.
#[test]
fn effects_from_a_modes_file_equal_the_beams() {
    let b = DEFAULT_BEAM;
    let dir = std::env::temp_dir().join(format!("tt-effects-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let section = 3.3;
    let effects = beam::beam_effects(b.span, section, 0);
    let n = 1000;
    let x: Vec<f64> = (0..=n).map(|i| i as f64 * b.span / n as f64).collect();
    let amp = (2.0 / (b.mu * b.span)).sqrt();
    let write = |name: &str, two_lines: bool| -> String {
        let rows = |v: Vec<f64>| -> String {
            if two_lines {
                let (a, c): (Vec<f64>, Vec<f64>) = v.iter().map(|y| (1.5 * y, 0.5 * y)).unzip();
                format!("[{a:?}, {c:?}]")
            } else {
                format!("{v:?}")
            }
        };
        let modes: Vec<String> = (1..=b.modes)
            .map(|j| {
                let shape: Vec<f64> = x
                    .iter()
                    .map(|x| amp * (j as f64 * std::f64::consts::PI * x / b.span).sin())
                    .collect();
                // upward shape amp·sin: the beam's downward coordinate is −amp per unit η
                let values: Vec<f64> = effects.iter().map(|e| -amp * e.modal(&b, j)).collect();
                format!(
                    "{{\"f_hz\": {:?}, \"zeta\": {:?}, \"shape\": {}, \"effects\": {values:?}}}",
                    b.omega(j) / (2.0 * std::f64::consts::PI),
                    b.zeta,
                    rows(shape)
                )
            })
            .collect();
        let eff: Vec<String> = effects
            .iter()
            .map(|e| {
                let il: Vec<f64> = x.iter().map(|p| e.influence(&b, b.x0 + p)).collect();
                format!(
                    "{{\"name\": \"{}\", \"kind\": \"{}\", \"unit\": \"{}\", \"influence\": {}}}",
                    e.name(false),
                    e.kind().name(),
                    e.unit(),
                    rows(il)
                )
            })
            .collect();
        let lines = if two_lines {
            "\"lines\": [{\"name\": \"left\", \"y_m\": 1.0}, {\"name\": \"right\", \"y_m\": -1.0}], "
        } else {
            ""
        };
        let path = dir.join(name);
        std::fs::write(
            &path,
            format!(
                "{{\"x_m\": {x:?}, {lines}\"modes\": [{}], \"effects\": [{}]}}",
                modes.join(","),
                eff.join(",")
            ),
        )
        .unwrap();
        path.to_str().unwrap().to_string()
    };
    let (one, two) = (write("one.json", false), write("two.json", true));
    let (mut m1, st) = with_modes(&one, section);
    assert_eq!(st, Status::Ok);
    let (mut m2, st) = with_modes(&two, section);
    assert_eq!(st, Status::Ok);
    let (mut beam_fmu, st) = with_modes("", section);
    assert_eq!(st, Status::Ok);
    let outs: Vec<u32> = (1..=4).map(|k| vr(&format!("effect{k}"))).collect();
    let (mut worst, mut peak, mut lines_worst) = ([0.0f64; 4], [0.0f64; 4], 0.0f64);
    let (v, h) = (20.0, 1e-3);
    for k in 0..1200 {
        let t = k as f64 * h;
        let x = [b.x0 - 2.0 + v * t, b.x0 - 6.0 + v * t];
        for inst in [&mut m1, &mut m2, &mut beam_fmu] {
            let ins = [vr("F1"), vr("F2"), vr("x1"), vr("x2")];
            assert_eq!(inst.set_real(&ins, &[1.2e5, 8e4, x[0], x[1]]), Status::Ok);
            assert_eq!(inst.do_step(t, h), Status::Ok);
        }
        let (mut a, mut a2, mut c) = ([0.0; 4], [0.0; 4], [0.0; 4]);
        assert_eq!(m1.get_real(&outs, &mut a), Status::Ok);
        assert_eq!(m2.get_real(&outs, &mut a2), Status::Ok);
        assert_eq!(beam_fmu.get_real(&outs, &mut c), Status::Ok);
        let near_the_jump = x.iter().any(|p| (p - b.x0 - section).abs() < 0.011);
        for i in 0..4 {
            if !(i == 1 && near_the_jump) {
                worst[i] = worst[i].max((a[i] - c[i]).abs());
            }
            peak[i] = peak[i].max(c[i].abs());
            lines_worst = lines_worst.max((a2[i] - a[i]).abs() / peak[i].max(1.0));
        }
    }
    for i in 0..4 {
        eprintln!(
            "effect{} from the file vs the beam: {:.1e} of the peak {:.4e}",
            i + 1,
            worst[i] / peak[i],
            peak[i]
        );
        assert!(
            peak[i] > 1e4 && worst[i] <= 1e-13 * peak[i],
            "{i}: {worst:?} {peak:?}"
        );
    }
    assert!(lines_worst < 1e-12, "two lines vs one: {lines_worst:e}");
    // An FMU state of the two-line file carries its effects: restored into an instance that
    // never read the file, the next step's effects are the same bits.
    let st = m2.get_fmu_state(None).unwrap();
    let mut bytes = vec![0; m2.serialized_size(st).unwrap()];
    assert_eq!(m2.serialize(st, &mut bytes), Status::Ok);
    let mut fresh = ready(Interface::CoSimulation);
    let st2 = fresh.deserialize(&bytes, None).unwrap();
    assert_eq!(fresh.set_fmu_state(st2), Status::Ok);
    let (mut a, mut c) = ([0.0; 4], [0.0; 4]);
    for inst in [&mut m2, &mut fresh] {
        assert_eq!(inst.do_step(1.2, h), Status::Ok);
    }
    assert_eq!(m2.get_real(&outs, &mut a), Status::Ok);
    assert_eq!(fresh.get_real(&outs, &mut c), Status::Ok);
    assert_eq!(a.map(f64::to_bits), c.map(f64::to_bits));
    // Model Exchange: the effects of the same states and inputs are the CS instance's.
    let mut me = instance("me", Interface::ModelExchange);
    assert_eq!(
        me.set_string(&[vr("modes_file")], &[Some(two.as_str())]),
        Status::Ok
    );
    assert_eq!(me.set_real(&[vr("x_out")], &[section]), Status::Ok);
    assert_eq!(me.enter_initialization_mode(), Status::Ok);
    assert_eq!(me.exit_initialization_mode(), Status::Ok);
    assert!(me.new_discrete_states().is_ok());
    assert_eq!(me.enter_continuous_time_mode(), Status::Ok);
    let ins = [vr("F1"), vr("F2"), vr("x1"), vr("x2")];
    let mut u = [0.0; 4];
    assert_eq!(m2.get_real(&ins, &mut u), Status::Ok);
    // (a CS instance has no fmi2GetContinuousStates: its states as the variables q, q_dot)
    let states: Vec<u32> = info().states.to_vec();
    let mut x = vec![0.0; states.len()];
    assert_eq!(m2.get_real(&states, &mut x), Status::Ok);
    assert_eq!(me.set_real(&ins, &u), Status::Ok);
    assert_eq!(me.set_continuous_states(&x), Status::Ok);
    assert_eq!(me.get_real(&outs, &mut c), Status::Ok);
    assert_eq!(a.map(f64::to_bits), c.map(f64::to_bits));
    std::fs::remove_dir_all(&dir).ok();
}

/// The beam's modal forces by the sine recurrence equal the sum of sines (`Beam::modal_force`)
/// for all 100 modes, loads near the supports and inside: within 3e-14 of the largest
/// possible force 2/(μL)·Σ|F| (measured 1.8e-14, the recurrence's rounding grown over 100
/// terms; 10 modes, the default, stay at a few ulps).
#[test]
fn the_sine_recurrence_gives_the_modal_forces() {
    let env = Env::new(
        &crate::fmi::fmi2::STANDARD,
        Interface::CoSimulation,
        "t",
        Logger::silent(),
        false,
    );
    let mut b = BridgeFmu::new(&env);
    b.beam.modes = MAX_MODES;
    let x = [20.0 + 1e-6, 20.013, 23.7, 29.999_99, 30.0, 19.0];
    let f = [1e5, -3e4, 7e4, 2e5, 5e4, 9e4];
    b.loads[..6].copy_from_slice(&f);
    b.positions[..6].copy_from_slice(&x);
    let ours = b.modal_forces();
    let bound = 2.0 / (b.beam.mu * b.beam.span) * f.iter().map(|v| v.abs()).sum::<f64>();
    let worst = (0..MAX_MODES)
        .map(|k| (ours[k] - b.beam.modal_force(k + 1, &b.loads, &b.positions)).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "sine recurrence vs sines: {:.1e} of the bound",
        worst / bound
    );
    assert!(worst <= 3e-14 * bound, "{worst:e}");
    // and the deck's displacement the sum of q_k·sin(kπξ/L), within the same bound of Σ|q_k|
    // (measured 1e-14), zero off the span
    for (k, q) in b.q.iter_mut().enumerate() {
        *q = 1e-3 * ((k as f64 * 0.7).sin() + 0.1);
    }
    let bound: f64 = b.q.iter().map(|q| q.abs()).sum();
    for &x in &x {
        let sines: f64 = (0..MAX_MODES)
            .map(|k| b.q[k] * b.beam.shape(k + 1, x))
            .sum();
        let d = (b.deck(x) + sines).abs();
        assert!(d <= 3e-14 * bound, "deck at {x}: {d:e} of {bound:e}");
    }
    assert_eq!(b.deck(30.0 + 1e-9), 0.0);
}

fn ready_for_initialization() -> Inst {
    let mut i = instance("i", Interface::CoSimulation);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    i
}

/// Outputs may be read in Initialization Mode, before the derived values of a normal start:
/// the effects are finite there, and follow a parameter set there (found by the FMI 3.0
/// call-sequence fuzzer: a NaN from ω² not yet derived).
#[test]
fn effects_are_finite_before_initialization_ends() {
    let mut i = instance("e", Interface::CoSimulation);
    let effects: Vec<u32> = (1..=MAX_EFFECTS)
        .map(|k| vr(&format!("effect{k}")))
        .collect();
    let mut e = [0.0; MAX_EFFECTS];
    // as instantiated, no parameter set
    let mut plain = ready_for_initialization();
    assert_eq!(
        plain.set_real(&[vr("F1"), vr("x1")], &[1e5, 24.0]),
        Status::Ok
    );
    assert_eq!(plain.get_real(&effects, &mut e), Status::Ok);
    assert!(e.iter().all(|v| v.is_finite()), "{e:?}");
    // a parameter set before: followed
    assert_eq!(i.set_integer(&[vr("n_modes")], &[30]), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.set_real(&[vr("F1"), vr("x1")], &[1e5, 24.0]), Status::Ok);
    assert_eq!(i.get_real(&effects, &mut e), Status::Ok);
    assert!(e.iter().all(|v| v.is_finite()), "{e:?}");
    // at rest (q = 0) the moment at midspan is the static one less the 30 modes' quasi-static
    // part: the residual of the truncated modal sum, small against the static moment
    let b = DEFAULT_BEAM;
    let m0 = by_equilibrium(&b, b.span / 2.0, &[1e5], &[24.0])[0];
    assert!(e[0].abs() < 1e-2 * m0, "{} vs {m0}", e[0]);
}
