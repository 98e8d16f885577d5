//! `cargo xtask bench`: the cost of a communication step through the C ABI, as a ratio to the
//! arithmetic floor of one exact step, and the time of a 60-case sweep.
//!
//! The FMU is loaded by the product's own importer ([`timbertruck::importer`]) and called
//! exactly as a C importer would: fmi2SetReal(z1..z4), fmi2DoStep, fmi2GetReal(F1..F4) per step,
//! on one core.

use std::hint::black_box;
use std::time::Instant;

use libloading::{Library, Symbol};
use timbertruck::importer::{scratch_dir, Fmu};
use timbertruck::truck::assembly::{Vec20, Vec4};
use timbertruck::truck::fmu::variables::by_name;
use timbertruck::truck::stepper::Discretisation;
use timbertruck::truck::{Params, Truck};

use crate::fmu;
use crate::util::{target_dir, Result};

fn vr(name: &str) -> u32 {
    by_name(name).expect("variable exists").vr
}

/// Runs one case through the C ABI: returns the number of steps taken.
fn run_case(
    fmu: &Fmu,
    params: &[(u32, f64)],
    liftoff: bool,
    steps: usize,
    h: f64,
    road: impl Fn(f64) -> f64,
) -> Result<usize> {
    run_road_case(fmu, params, &[], liftoff, steps, h, road).map(|_| steps)
}

/// [`run_case`] with integer settings (the built-in road) as well: returns the time spent in
/// the stepping loop alone (instantiation and initialization apart), s.
fn run_road_case(
    fmu: &Fmu,
    params: &[(u32, f64)],
    ints: &[(u32, i32)],
    liftoff: bool,
    steps: usize,
    h: f64,
    road: impl Fn(f64) -> f64,
) -> Result<f64> {
    let z: [u32; 4] = [vr("z1"), vr("z2"), vr("z3"), vr("z4")];
    let f: [u32; 4] = [vr("F1"), vr("F2"), vr("F3"), vr("F4")];
    let c = fmu.instantiate("bench")?;
    c.setup(Some(steps as f64 * h))?;
    for &(v, x) in params {
        c.set(&[v], &[x])?;
    }
    for &(v, x) in ints {
        c.set_int(&[v], &[x])?;
    }
    c.set_bool(&[vr("tyre_liftoff")], &[liftoff as i32])?;
    c.enter_initialization()?;
    c.exit_initialization()?;
    let mut forces = [0.0; 4];
    let mut sum = 0.0;
    let start = Instant::now();
    for k in 0..steps {
        let t = k as f64 * h;
        let u = road(t);
        c.set(&z, &[u, u, u, u])?;
        c.step(t, h).map_err(|e| format!("{e} at t = {t}"))?;
        c.get(&f, &mut forces)?;
        sum += forces[0];
    }
    let looped = start.elapsed().as_secs_f64();
    black_box(sum);
    c.terminate()?;
    Ok(looped)
}

/// Best of `reps` timings of `f`, in seconds. On a shared, noisy host the fastest run is the
/// one least disturbed; floor and FMU are measured the same way, so their ratio is fair.
fn best_time(reps: usize, mut f: impl FnMut()) -> f64 {
    (0..reps)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

/// The floor: one exact step is Φx + Γu, a dense 20×20 and a 20×4 matrix–vector product.
fn floor_per_step(n: usize) -> (f64, f64, f64) {
    let truck = Truck::new(Params::default()).expect("defaults are valid");
    let d = Discretisation::new(truck.state_space(), &Vec20::zeros(), 1e-3);
    // nalgebra, as the FMU uses it
    let mut x = Vec20::repeat(1e-3);
    let mut out = Vec20::zeros();
    let u = Vec4::repeat(0.01);
    let t_nalgebra = best_time(5, || {
        for _ in 0..n {
            out.gemv(1.0, &d.phi, black_box(&x), 0.0);
            out.gemv(1.0, &d.gamma0, &u, 1.0);
            out += &d.offset;
            std::mem::swap(&mut x, &mut out);
        }
        black_box(&x);
    }) / n as f64;
    // plain loops over column-major arrays, as a second opinion on what the hardware gives
    let phi: Vec<f64> = d.phi.as_slice().to_vec();
    let gam: Vec<f64> = d.gamma0.as_slice().to_vec();
    let mut xs = [1e-3f64; 20];
    let us = [0.01f64; 4];
    let t_plain = best_time(5, || {
        for _ in 0..n {
            let mut o = [0.0f64; 20];
            for j in 0..20 {
                let xj = xs[j];
                for i in 0..20 {
                    o[i] += phi[j * 20 + i] * xj;
                }
            }
            for j in 0..4 {
                for i in 0..20 {
                    o[i] += gam[j * 20 + i] * us[j];
                }
            }
            xs = black_box(o);
        }
    }) / n as f64;
    // the in-place step with its finiteness check, as the FMU calls it
    let mut xk = Vec20::repeat(1e-3);
    let t_kernel = best_time(5, || {
        for _ in 0..n {
            d.step(black_box(&mut xk), &u, &u, false);
        }
        black_box(&xk);
    }) / n as f64;
    (t_nalgebra, t_plain, t_kernel)
}

type FloorSteps = unsafe extern "C" fn(*const f64, *mut f64, *const f64, usize) -> f64;
type FloorMatvec = unsafe extern "C" fn(*const f64, *const f64, *mut f64, usize) -> f64;

/// The plain-C floor (xtask/bench_floor.c, -O3, baseline x86-64): ns per exact step and per
/// 20×20 mat-vec.
fn c_floor(n: usize) -> Result<(f64, f64)> {
    c_floor_with(n, "libbench_floor.so", &[])
}

/// The same C compiled for AVX (`-mavx`, no FMA contraction: the same sums as the FMU's AVX
/// kernel), when this CPU has AVX: the floor of the same instructions as the FMU's step.
fn c_floor_avx(n: usize) -> Result<Option<(f64, f64)>> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx") {
        return c_floor_with(n, "libbench_floor_avx.so", &["-mavx", "-ffp-contract=off"]).map(Some);
    }
    let _ = n;
    Ok(None)
}

fn c_floor_with(n: usize, name: &str, flags: &[&str]) -> Result<(f64, f64)> {
    let src = crate::util::root().join("xtask/bench_floor.c");
    let dir = target_dir().join("bench");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let so = dir.join(name);
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    crate::util::run(
        std::process::Command::new(&cc)
            .args(["-O3", "-shared", "-fPIC"])
            .args(flags)
            .arg("-o")
            .arg(&so)
            .arg(&src),
    )?;
    let truck = Truck::new(Params::default()).expect("defaults are valid");
    let d = Discretisation::new(truck.state_space(), &Vec20::zeros(), 1e-3);
    let mut m: Vec<f64> = d.phi.as_slice().to_vec();
    m.extend_from_slice(d.gamma0.as_slice());
    let a: Vec<f64> = truck.state_space().a.as_slice().to_vec();
    // SAFETY: our own C file, functions with the signatures above, buffers of the sizes they use.
    unsafe {
        let lib = Library::new(&so).map_err(|e| e.to_string())?;
        let steps: Symbol<FloorSteps> = lib.get(b"floor_steps").map_err(|e| e.to_string())?;
        let matvec: Symbol<FloorMatvec> = lib.get(b"floor_matvec").map_err(|e| e.to_string())?;
        let mut x = [1e-3f64; 20];
        let u = [0.01f64; 4];
        let t_step = best_time(5, || {
            black_box(steps(m.as_ptr(), x.as_mut_ptr(), u.as_ptr(), n));
        }) / n as f64;
        let mut out = [0.0f64; 20];
        let t_mv = best_time(5, || {
            black_box(matvec(a.as_ptr(), x.as_ptr(), out.as_mut_ptr(), n));
        }) / n as f64;
        Ok((t_step, t_mv))
    }
}

/// Model Exchange through the C ABI: ns per fmi2GetDerivatives, and per set time + set states +
/// get derivatives (one right-hand side evaluation of a solver).
fn me_calls(fmu: &Fmu, n: usize) -> Result<(f64, f64)> {
    let c = fmu.instantiate_model_exchange("bench-me")?;
    c.setup(None)?;
    c.set_bool(&[vr("tyre_liftoff")], &[0])?;
    c.enter_initialization()?;
    c.exit_initialization()?;
    c.enter_continuous_time()?;
    let x = [1e-3f64; 20];
    c.set_continuous_states(&x)?;
    let mut d = [0.0f64; 20];
    let mut err = None;
    let t_der = best_time(5, || {
        for _ in 0..n {
            if let Err(e) = c.get_derivatives(&mut d) {
                err = Some(e);
            }
            black_box(&d);
        }
    }) / n as f64;
    let t_rhs = best_time(5, || {
        for k in 0..n {
            let r = c
                .set_time(k as f64 * 1e-6)
                .and_then(|_| c.set_continuous_states(&x))
                .and_then(|_| c.get_derivatives(&mut d));
            if let Err(e) = r {
                err = Some(e);
            }
            black_box(&d);
        }
    }) / n as f64;
    if let Some(e) = err {
        return Err(e.into());
    }
    c.terminate()?;
    Ok((t_der, t_rhs))
}

/// The report's 10 m beam by its modes: a modes file of `modes` sine modes on a `dx` grid
/// (mass-normalised, √(2/(μL))·sin(jπx/L)), for the crossing on a bridge by modes.
fn beam_modes_file(path: &std::path::Path, modes: usize, dx: f64) -> Result<()> {
    let (l, ei, mu, zeta) = (10.0f64, 2.2e9f64, 5250.0f64, 0.022);
    let n = (l / dx).round() as usize;
    let x: Vec<f64> = (0..=n).map(|i| i as f64 * l / n as f64).collect();
    let amp = (2.0 / (mu * l)).sqrt();
    let list: Vec<String> = (1..=modes)
        .map(|j| {
            let k = j as f64 * std::f64::consts::PI / l;
            let shape: Vec<String> = x
                .iter()
                .map(|xi| format!("{:?}", amp * (k * xi).sin()))
                .collect();
            format!(
                "{{\"f_hz\": {:?}, \"zeta\": {zeta:?}, \"shape\": [{}]}}",
                k * k * (ei / mu).sqrt() / (2.0 * std::f64::consts::PI),
                shape.join(",")
            )
        })
        .collect();
    let xs: Vec<String> = x.iter().map(|v| format!("{v:?}")).collect();
    std::fs::write(
        path,
        format!(
            "{{\"x_m\": [{}], \"modes\": [{}], \"source\": \"bench\"}}",
            xs.join(","),
            list.join(",")
        ),
    )
    .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// One coupled crossing through the native master, with one truck and with two; best of 5.
/// `truck`: the truck's settings beyond speed, load and tyre (e.g. a built-in road).
fn coupled_crossing(vx: f64, truck_extra: &[(&str, f64)]) -> Result<Crossing> {
    coupled_crossing_on(vx, truck_extra, 10, None)
}

/// The same on the report's beam with `modes` modes, analytic or (`modes_dx`: the grid of the
/// file) by a modes file of the same modes.
fn coupled_crossing_on(
    vx: f64,
    truck_extra: &[(&str, f64)],
    modes: usize,
    modes_dx: Option<f64>,
) -> Result<Crossing> {
    use timbertruck::importer::{scratch_dir, Fmu};
    use timbertruck::master::{cosimulate, Case, Scheme};
    let dir = scratch_dir("bench")?;
    let truck = Fmu::load(&fmu::fmu_path(), &dir.join("t"))?;
    let bridge = Fmu::load(&fmu::bridge_fmu_path(), &dir.join("b"))?;
    let v = |pairs: &[(&str, f64)]| {
        pairs
            .iter()
            .map(|(k, x)| (k.to_string(), *x))
            .collect::<Vec<_>>()
    };
    let case = Case {
        name: "bench".into(),
        trucks: vec![{
            let mut t = v(&[("Vx", vx), ("load_fraction", 1.0), ("tyre_liftoff", 0.0)]);
            t.extend(v(truck_extra));
            t
        }],
        bridge: v(&[
            ("L", 10.0),
            ("EI", 2.2e9),
            ("mu", 5250.0),
            ("zeta", 0.022),
            ("x0", 20.0),
            ("n_modes", modes as f64),
        ]),
        bridge_texts: match modes_dx {
            Some(dx) => {
                let file = dir.join("modes.json");
                beam_modes_file(&file, modes, dx)?;
                vec![("modes_file".to_string(), file.display().to_string())]
            }
            None => Vec::new(),
        },
        h: 1e-3,
        // the last axle group off the span (x0 + L + s4), then 0.1 s
        t_end: (20.0 + 10.0 + timbertruck::truck::Params::default().s4) / vx + 0.1,
        scheme: Scheme::Iterated,
        window: None,
        tol: 1e-10,
        max_iter: 50,
    };
    let time = |case: &Case| -> Result<(f64, f64, usize)> {
        let mut best = (f64::INFINITY, 0.0, 0);
        for _ in 0..5 {
            let t0 = Instant::now();
            let h = cosimulate(&truck, &bridge, case)?;
            let wall = t0.elapsed().as_secs_f64();
            if wall < best.0 {
                best = (wall, h.fmu_step_seconds, h.steps);
            }
        }
        Ok(best)
    };
    let (wall, in_fmus, steps) = time(&case)?;
    // The same crossing with a second truck 30 m behind (the run as long as the first's).
    let mut two = case.clone();
    let mut follower = two.trucks[0].clone();
    follower.push(("x_start".into(), -30.0));
    two.trucks.push(follower);
    let (wall2, in_fmus2, steps2) = time(&two)?;
    std::fs::remove_dir_all(&dir).ok();
    Ok(Crossing {
        wall,
        per_step: wall / steps as f64,
        master: (wall - in_fmus) / steps as f64,
        steps,
        two_per_step: wall2 / steps2 as f64,
        two_master: (wall2 - in_fmus2) / steps2 as f64,
    })
}

struct Crossing {
    wall: f64,
    per_step: f64,
    master: f64,
    steps: usize,
    two_per_step: f64,
    two_master: f64,
}

/// Truck::step called directly from Rust (no C ABI), with the same input pattern.
fn direct_step(n: usize) -> f64 {
    let mut truck = Truck::new(Params::default()).expect("defaults are valid");
    let mut x = Vec20::zeros();
    let zero = Vec4::zeros();
    best_time(5, || {
        for k in 0..n {
            let u = if k as f64 * 1e-3 > 0.5 { 0.03 } else { 0.0 };
            truck
                .step(&mut x, &Vec4::repeat(u), &zero, 1e-3)
                .expect("finite");
        }
        black_box(&x);
    }) / n as f64
}

/// The communication step on the built-in roads, as a user's master takes it: ns per
/// fmi2SetReal + fmi2DoStep + fmi2GetReal over a 2 s run in which the axle groups cross the
/// feature (the bump's and the step's positions set so that the front axle group meets it at
/// 0.5 s), linear tyre. Rows: road × speed; columns: communication step. Steady state: what a
/// run builds once (the modal form, new discretisations) is timed apart (`first_run`).
struct RoadBench {
    /// What the first run on a road pays once within its steps (the modal form, the
    /// discretisations of its internal step lengths), s.
    first_run: f64,
    steps: [f64; 3],
    speeds: [f64; 5],
    /// `[road][speed][step]`, seconds per communication step.
    cost: Vec<Vec<[f64; 3]>>,
}

const ROADS: [(&str, i32); 4] = [("flat", 0), ("bump", 1), ("step", 2), ("ISO 8608 C", 5)];

fn road_steps(fmu: &Fmu) -> Result<RoadBench> {
    // An instance alive throughout, as in a master that runs case after case (or several
    // instances at once): the process keeps the vehicles built, and what a run's vehicle builds
    // when first needed (the modal form of a mode, the discretisation of a new internal step
    // length, about 1 ms each time) goes to the next run. Without it every 2 s run would pay
    // those again inside its stepping, as a single long run pays them once.
    // What a first run pays once: an ISO 8608 road at 22.22 m/s and 10 ms steps run cold (no
    // instance alive before it) against the same run warm.
    let iso_run = |fmu: &Fmu| {
        let v = 22.22;
        let params = [(vr("Vx"), v)];
        let ints = [(vr("road_profile"), 5), (vr("iso_class"), 3)];
        run_road_case(fmu, &params, &ints, false, 200, 1e-2, |_| 0.0)
    };
    let cold = iso_run(fmu)?;
    let keep = fmu.instantiate("bench-keep")?;
    // Initialized, so that it ends as an instance may (fmi2Terminate after initialization).
    keep.setup(Some(1.0))?;
    keep.enter_initialization()?;
    keep.exit_initialization()?;
    iso_run(fmu)?;
    let warm = (0..5).map(|_| iso_run(fmu)).collect::<Result<Vec<_>>>()?;
    let first_run = cold - warm.iter().cloned().fold(f64::INFINITY, f64::min);
    let steps: [f64; 3] = [1e-4, 1e-3, 1e-2];
    // 13.89 and 22.22 m/s (50 and 80 km/h) put the 5 mm road nodes between the steps; 5, 20 and
    // 25 m/s put them on the 1 ms and 10 ms grids.
    let speeds = [5.0, 13.89, 20.0, 22.22, 25.0];
    let s1 = timbertruck::truck::Params::default().s1;
    let (vx, bump_x, step_x) = (vr("Vx"), vr("bump_x"), vr("step_x"));
    let (profile, class) = (vr("road_profile"), vr("iso_class"));
    let mut cost = Vec::new();
    let mut err = None;
    for (_, code) in ROADS {
        let mut rows = Vec::new();
        for &v in &speeds {
            let mut row = [0.0; 3];
            for (k, &h) in steps.iter().enumerate() {
                let n = (2.0 / h).round() as usize;
                // Repeat short runs so that every figure sums at least 2·10⁵ steps' time.
                let reps = (200_000 / n).max(1);
                let params = [(vx, v), (bump_x, 0.5 * v - s1), (step_x, 0.5 * v - s1)];
                let ints = [(profile, code), (class, 3)];
                row[k] = (0..3)
                    .map(|_| {
                        let mut looped = 0.0;
                        for _ in 0..reps {
                            match run_road_case(fmu, &params, &ints, false, n, h, |_| 0.0) {
                                Ok(t) => looped += t,
                                Err(e) => err = Some(e),
                            }
                        }
                        looped
                    })
                    .fold(f64::INFINITY, f64::min)
                    / (reps * n) as f64;
            }
            rows.push(row);
        }
        cost.push(rows);
    }
    keep.terminate()?;
    if let Some(e) = err {
        return Err(e);
    }
    Ok(RoadBench {
        first_run,
        steps,
        speeds,
        cost,
    })
}

/// The FMU built (`fmu::build`), extracted and loaded as an importer loads it
/// (timbertruck::importer); TIMBERTRUCK_LIB points at another build of the library (for
/// example the `profiling` profile).
fn built_fmu() -> Result<Fmu> {
    fmu::build(false)?;
    let lib_path = std::env::var_os("TIMBERTRUCK_LIB").map(std::path::PathBuf::from);
    let dir = scratch_dir("bench")?;
    let archive = fmu::fmu_path();
    zip::ZipArchive::new(
        std::fs::File::open(&archive)
            .map_err(|e| format!("cannot open {}: {e}", archive.display()))?,
    )
    .and_then(|mut z| z.extract(&dir))
    .map_err(|e| format!("cannot extract {}: {e}", archive.display()))?;
    Ok(Fmu::open(&archive, &dir, lib_path.as_deref())?)
}

/// `cargo xtask bench cell ROAD SPEED STEP [SECONDS]`: the road table's run for one road
/// (flat, bump, step, iso: class C), speed (m/s) and communication step (s), over SECONDS
/// (default 2) of simulated time: the steady state (an instance kept alive, one run before),
/// then the best of three runs, in ns per step.
fn cell(args: &[String]) -> Result {
    let usage = "cargo xtask bench cell ROAD SPEED STEP [SECONDS] (ROAD: flat, bump, step or iso)";
    let num = |k: usize, what: &str| -> Result<Option<f64>> {
        args.get(k)
            .map(|a| {
                a.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite() && *v > 0.0)
                    .ok_or_else(|| format!("{what} = {a}: a positive number ({usage})"))
            })
            .transpose()
    };
    let code = match args.first().map(String::as_str) {
        Some("flat") => 0,
        Some("bump") => 1,
        Some("step") => 2,
        Some("iso") => 5,
        _ => return Err(format!("usage: {usage}")),
    };
    let (Some(v), Some(h)) = (num(1, "SPEED")?, num(2, "STEP")?) else {
        return Err(format!("usage: {usage}"));
    };
    let seconds = num(3, "SECONDS")?.unwrap_or(2.0);
    let api = built_fmu()?;
    let s1 = timbertruck::truck::Params::default().s1;
    // As in the road table: the front axle group at the feature a quarter into the run.
    let x = 0.25 * v * seconds - s1;
    let params = [(vr("Vx"), v), (vr("bump_x"), x), (vr("step_x"), x)];
    let ints = [(vr("road_profile"), code), (vr("iso_class"), 3)];
    let n = (seconds / h).round().max(1.0) as usize;
    let keep = api.instantiate("bench-keep")?;
    keep.setup(Some(1.0))?;
    keep.enter_initialization()?;
    keep.exit_initialization()?;
    run_road_case(&api, &params, &ints, false, n, h, |_| 0.0)?;
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        best = best.min(run_road_case(&api, &params, &ints, false, n, h, |_| 0.0)?);
    }
    keep.terminate()?;
    println!(
        "{} at {v} m/s, h = {h} s: {n} steps a run, {:.1} ns per step (best of 3, after one run)",
        args[0],
        best / n as f64 * 1e9
    );
    Ok(())
}

fn print_roads(rb: &RoadBench, c_step: f64) {
    println!("the communication step on the built-in roads through the C ABI (2 s runs crossing the feature, linear tyre), ns per step and × the flat road at the same step:");
    println!(
        "  {:22} {}",
        "road, speed",
        rb.steps
            .iter()
            .map(|h| format!("{:>22}", format!("h = {} ms", h * 1e3)))
            .collect::<String>()
    );
    let mut worst: f64 = 0.0;
    for (r, (name, _)) in ROADS.iter().enumerate() {
        for (s, v) in rb.speeds.iter().enumerate() {
            let cells: String = (0..3)
                .map(|k| {
                    let ratio = rb.cost[r][s][k] / rb.cost[0][s][k];
                    if r > 0 {
                        worst = worst.max(ratio);
                    }
                    format!(
                        "{:>22}",
                        format!("{:.0} ns = {:.2}×", rb.cost[r][s][k] * 1e9, ratio)
                    )
                })
                .collect();
            println!("  {:22} {cells}", format!("{name}, {v} m/s"));
        }
    }
    println!("  largest ratio to the flat road: {worst:.2}×; the flat road at 1 ms = {:.2}× the plain-C step", rb.cost[0][2][1] / c_step);
    println!(
        "  (steady state: an instance stays alive, so each run starts with what the last built; a first run on a road pays {:.2} ms once for it)",
        rb.first_run * 1e3
    );
}

/// The ISO 8608 road's cost per case (the Monte Carlo builds one per case and instance), for
/// a 30 s case after a 5.5 s approach at 25 m/s (900 m): (building the road of a new seed,
/// of a seed built before, the road the FMU built before roads were defined by their seed
/// alone), s. That older road was an FFT of the run's length: a complex inverse FFT of 2^16
/// points for this case.
fn iso_road_build() -> (f64, f64, f64) {
    use timbertruck::truck::road::iso8608;
    let (from, to) = (-21.0, 25.0 * 35.5 + 1.0);
    let mut seed = 1_000_000u64;
    let cold = best_time(5, || {
        seed += 1;
        std::hint::black_box(iso8608(3, seed, from, to).expect("a road"));
    });
    let warm = best_time(5, || {
        std::hint::black_box(iso8608(3, seed, from, to).expect("a road"));
    });
    let mut planner = rustfft::FftPlanner::<f64>::new();
    let m = 1 << 16;
    let fft = planner.plan_fft_inverse(m);
    let old = best_time(5, || {
        let mut buf = vec![rustfft::num_complex::Complex::new(0.0, 0.0); m];
        for (k, b) in buf.iter_mut().enumerate().take(m / 2).skip(1) {
            *b = rustfft::num_complex::Complex::from_polar(1e-3 / k as f64, k as f64);
        }
        fft.process(&mut buf);
        let x: Vec<f64> = (0..m).map(|j| j as f64 * 0.02).collect();
        let h: Vec<f64> = buf.iter().map(|c| c.re).collect();
        std::hint::black_box(timbertruck::truck::road::Tabulated::new(x, h));
    });
    (cold, warm, old)
}

fn print_iso_build((cold, warm, old): (f64, f64, f64)) {
    println!(
        "ISO 8608 road of a 30 s case at 25 m/s (900 m): a new seed {:.2} ms (5 half blocks of 2^14 points, 2^15-point real inverse FFTs), \
         a seed built before {:.1} µs; the run-length road it replaces {:.2} ms (2^16-point complex FFT)",
        cold * 1e3,
        warm * 1e6,
        old * 1e3
    );
}

/// The floors of one exact step and the step through the C ABI against them.
fn print_floors_and_abi(
    (floor_nalgebra, floor_plain, floor_kernel, c_step, c_avx): (
        f64,
        f64,
        f64,
        f64,
        Option<(f64, f64)>,
    ),
    t_direct: f64,
    t_abi: &[f64; 2],
    floor: f64,
) {
    println!("exact step, arithmetic floor (Φx + Γu, 20×20 + 20×4):");
    println!("  nalgebra gemv       {:8.1} ns/step", floor_nalgebra * 1e9);
    println!("  plain loops         {:8.1} ns/step", floor_plain * 1e9);
    println!(
        "  the FMU's kernel    {:8.1} ns/step (Discretisation::step: AVX where the CPU has it, finiteness checked)",
        floor_kernel * 1e9
    );
    println!(
        "  plain C, -O3        {:8.1} ns/step (column-wise 20×24 multiply-add, baseline x86-64)",
        c_step * 1e9
    );
    if let Some((step, _)) = c_avx {
        println!(
            "  plain C, -O3 -mavx  {:8.1} ns/step (the same C for AVX, as the FMU's kernel runs on this CPU)",
            step * 1e9
        );
    }
    println!(
        "Truck::step called from Rust: {:8.1} ns/step",
        t_direct * 1e9
    );
    println!("through the C ABI (fmi2SetReal z1..z4, fmi2DoStep h = 1 ms, fmi2GetReal F1..F4):");
    for (k, what) in [
        "linear tyre (the report's model)",
        "unilateral tyre (lift-off checked)",
    ]
    .iter()
    .enumerate()
    {
        println!(
            "  {what:36} {:8.1} ns/step = {:.2} million steps/s, {:.2}× the floor",
            t_abi[k] * 1e9,
            1e-6 / t_abi[k],
            t_abi[k] / floor
        );
    }
    println!(
        "  linear tyre against the plain-C step: {:.2}×{}",
        t_abi[0] / c_step,
        c_avx
            .map(|(s, _)| format!(" (against the AVX C step: {:.2}×)", t_abi[0] / s))
            .unwrap_or_default()
    );
}

pub fn cmd(args: &[String]) -> Result {
    // The floors are this process's own arithmetic: timed in the release build, as the FMU's
    // binary is built (`cargo xtask` itself runs in the dev profile).
    if cfg!(debug_assertions) {
        return crate::util::run(
            crate::util::cargo()
                .args(["run", "--quiet", "--release", "-p", "xtask", "--", "bench"])
                .args(args),
        );
    }
    // `cargo xtask bench roads`: the road table alone (with the plain-C floor).
    // `cargo xtask bench abi`: the floors and the C-ABI step alone.
    // `cargo xtask bench cell ROAD SPEED STEP [SECONDS]`: one cell of the road table alone,
    // without the floors (to profile it, e.g. under callgrind with TIMBERTRUCK_LIB).
    let (roads_only, abi_only) = match args.first().map(String::as_str) {
        None => (false, false),
        Some("roads") => (true, false),
        Some("abi") => (false, true),
        Some("cell") => return cell(&args[1..]),
        Some(a) => {
            return Err(format!(
                "cargo xtask bench takes no arguments but `roads`, `abi` or `cell` (got {a})"
            ))
        }
    };
    let api = built_fmu()?;
    // TIMBERTRUCK_BENCH_STEPS shortens the run (for instruction counting under callgrind).
    let n = std::env::var("TIMBERTRUCK_BENCH_STEPS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2_000_000);
    let (floor_nalgebra, floor_plain, floor_kernel) = floor_per_step(n);
    // The fastest of the three: the FMU's own kernel (AVX where the CPU has it) included.
    let floor = floor_nalgebra.min(floor_plain).min(floor_kernel);
    let (c_step, c_matvec) = c_floor(n)?;
    let c_avx = c_floor_avx(n)?;
    if roads_only {
        let rb = road_steps(&api)?;
        print_roads(&rb, c_step);
        print_iso_build(iso_road_build());
        return Ok(());
    }
    let t_direct = direct_step(n);
    let (t_der, t_rhs) = if abi_only {
        (f64::NAN, f64::NAN)
    } else {
        me_calls(&api, n)?
    };
    let mut err = None;
    // The report's linear model (tyre_liftoff = false), and with the default unilateral tyre.
    let mut t_abi = [0.0; 2];
    for (k, liftoff) in [false, true].into_iter().enumerate() {
        t_abi[k] = best_time(5, || {
            if let Err(e) = run_case(&api, &[], liftoff, n, 1e-3, |t| {
                if t > 0.5 {
                    0.03
                } else {
                    0.0
                }
            }) {
                err = Some(e);
            }
        }) / n as f64;
    }
    if let Some(e) = err {
        return Err(e);
    }
    if abi_only {
        print_floors_and_abi(
            (floor_nalgebra, floor_plain, floor_kernel, c_step, c_avx),
            t_direct,
            &t_abi,
            floor,
        );
        return Ok(());
    }
    // The report's sweep shape: 3 loads × 5 speeds × 4 roads = 60 cases of 8 s at 1 kHz.
    let (load, speed) = (vr("load_fraction"), vr("Vx"));
    let t_sweep = best_time(3, || {
        for lf in [1.0, 0.5, 0.0] {
            for v in [5.0, 10.0, 15.0, 20.0, 25.0] {
                for kind in 0..4 {
                    let road = move |t: f64| match kind {
                        0 => timbertruck::truck::road::bump(v * t, v * 0.5, 0.5, 0.1),
                        1 => timbertruck::truck::road::step(v * t, v, 0.03),
                        2 => 0.01 * (2.0 * std::f64::consts::PI * v * t / 10.0).sin(),
                        _ => 0.0,
                    };
                    if let Err(e) =
                        run_case(&api, &[(load, lf), (speed, v)], false, 8000, 1e-3, road)
                    {
                        err = Some(e);
                    }
                }
            }
        }
    });
    if let Some(e) = err {
        return Err(e);
    }
    print_floors_and_abi(
        (floor_nalgebra, floor_plain, floor_kernel, c_step, c_avx),
        t_direct,
        &t_abi,
        floor,
    );
    println!("Model Exchange through the C ABI:");
    println!("  fmi2GetDerivatives                   {:8.1} ns = {:.2}× a plain-C 20×20 mat-vec ({:.1} ns)", t_der * 1e9, t_der / c_matvec, c_matvec * 1e9);
    println!(
        "  fmi2SetTime + SetContinuousStates + GetDerivatives {:8.1} ns",
        t_rhs * 1e9
    );
    let rb = road_steps(&api)?;
    print_roads(&rb, c_step);
    print_iso_build(iso_road_build());
    let c = coupled_crossing(20.0, &[])?;
    println!("coupled crossing of the report's 10 m bridge (our Bridge.fmu, 10 modes), 20 m/s, full load, h = 1 ms, iterated Gauss-Seidel (native master):");
    println!(
        "  {:.1} ms per crossing ({} steps, {:.2} µs per step); the master's own share (sets, gets, FMU states, convergence) {:.2} µs per step, the FMUs' doStep the rest",
        c.wall * 1e3,
        c.steps,
        c.per_step * 1e6,
        c.master * 1e6
    );
    println!(
        "  two trucks (30 m headway): {:.2} µs per step = {:.2}× one truck; the master's own share {:.2} µs = {:.2}× one truck's",
        c.two_per_step * 1e6,
        c.two_per_step / c.per_step,
        c.two_master * 1e6,
        c.two_master / c.master
    );
    // 13.89 m/s: the 5 mm road nodes 0.36 ms apart, between the 1 ms steps; the report's bump
    // at midspan (x0 + L/2), so that every step of the crossing follows road nodes.
    let m = coupled_crossing(13.89, &[("road_profile", 1.0), ("bump_x", 25.0 - 0.25)])?;
    println!(
        "  the same at 13.89 m/s with the report's bump at midspan (road nodes between the steps): {:.1} ms per crossing ({} steps, {:.2} µs per step = {:.2}× the 20 m/s flat crossing's); the master's own share {:.2} µs",
        m.wall * 1e3,
        m.steps,
        m.per_step * 1e6,
        m.per_step / c.per_step,
        m.master * 1e6
    );
    // A bridge by modes: the same beam's modes as a file (1 cm grid: the shapes' cubic
    // splines, a binary search per load and position) against the analytic beam's sines.
    println!("  a bridge by modes (the same beam's modes as a modes file on a 1 cm grid) against the analytic beam with as many modes, µs per step:");
    for modes in [10, 100] {
        let beam = coupled_crossing_on(20.0, &[], modes, None)?;
        let file = coupled_crossing_on(20.0, &[], modes, Some(0.01))?;
        println!(
            "    {modes:3} modes: beam {:.2}, modes file {:.2} = {:.2}× the beam; the master's own share {:.2} and {:.2} (its static references: closed form, modal sum); the FMUs' doStep share {:.2}×",
            beam.per_step * 1e6,
            file.per_step * 1e6,
            file.per_step / beam.per_step,
            beam.master * 1e6,
            file.master * 1e6,
            (file.per_step - file.master) / (beam.per_step - beam.master)
        );
    }
    println!(
        "60-case sweep (3 loads × 5 speeds × 4 roads, 8 s at 1 kHz, one core): {:.3} s",
        t_sweep
    );
    Ok(())
}
