//! `timbertruck study`: the report's load × speed × road sweep (appendix B.2, D) through the
//! FMU, loaded through its C ABI. Writes time histories, a summary and a report page into one
//! folder.

use std::fmt::Write as _;
use std::fs;
use std::io::Write as _;
use std::path::PathBuf;
use std::time::Instant;

pub mod report;
pub mod run;

use crate::bridge::trafikverket_amplification;
use crate::importer::{scratch_dir, Fmu, Instance};
use crate::master::Result;
use crate::truck::road::RoadKind;
use crate::truck::stats::summarise;

const LOADS: [(&str, f64); 3] = [("FullLoad", 1.0), ("HalfLoad", 0.5), ("NoLoad", 0.0)];
const AXLES: [&str; 4] = ["truck front", "truck rear", "trailer front", "trailer rear"];
/// The script's suspension set (appendix B.2 lines 10-19), from the model's one definition.
fn script_suspension() -> Vec<(&'static str, f64)> {
    use crate::truck::ParamId::*;
    let p = crate::truck::Params::report_script();
    [Csf, Dsf, Csr, Dsr, Csft, Dsft, Csrt, Dsrt]
        .map(|id| (id.name(), p.get(id)))
        .to_vec()
}

/// Axle group offsets behind the vehicle front, m (the model's defaults).
fn axle_offsets() -> [f64; 4] {
    crate::truck::Params::default().axle_offsets()
}

#[derive(Clone, Debug)]
pub struct Options {
    pub loads: Vec<(String, f64)>,
    pub speeds: Vec<f64>,
    pub roads: Vec<(String, RoadKind)>,
    /// Tyre models to run: false = the report's linear tyre, true = lift-off.
    pub liftoff: Vec<bool>,
    pub script_params: bool,
    pub contact_length: f64,
    pub span: f64,
    pub duration: f64,
    pub step: f64,
    pub out: PathBuf,
    pub fmu: Option<PathBuf>,
    /// The Python that draws the plots (with the `timbertruck` package and matplotlib).
    pub python: PathBuf,
    pub plots: bool,
    /// Write each case's time history as CSV, every N-th communication point (`--histories [N]`).
    pub histories: Option<usize>,
    /// The profile file of the `file` road: a path, or a name in the FMU's resources.
    pub profile_file: Option<String>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            loads: LOADS.iter().map(|(n, f)| (n.to_string(), *f)).collect(),
            speeds: vec![5.0, 10.0, 15.0, 20.0, 25.0],
            roads: [RoadKind::Bump, RoadKind::Step]
                .map(|k| (k.name().to_string(), k))
                .to_vec(),
            liftoff: vec![false, true],
            script_params: false,
            contact_length: 0.0,
            span: 15.0,
            duration: 8.0,
            step: 1e-3,
            out: PathBuf::from("study-output"),
            fmu: None,
            python: default_python(),
            plots: true,
            histories: None,
            profile_file: None,
        }
    }
}

/// The Python of the plots: the one the `timbertruck` launcher of the wheel runs in
/// (TIMBERTRUCK_PYTHON), else the system's.
fn default_python() -> PathBuf {
    std::env::var_os("TIMBERTRUCK_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(if cfg!(windows) { "python" } else { "python3" }))
}

pub const HELP: &str = "timbertruck study [--fmu TimberTruck.fmu] [options]
  --loads LIST        full,half,none or load fractions in [0, 1] (default full,half,none)
  --speeds LIST       m/s, > 0 (default 5,10,15,20,25)
  --roads LIST        flat,bump,step,plank,sine,iso,file (default bump,step)
  --profile-file F    the road of `file`: a CSV path, or a name in the FMU's resources
  --liftoff MODE      off (the report's linear tyre), on, or both (default both)
  --params SET        table2 (default) or script (appendix B.2 suspension values)
  --contact-length M  tyre enveloping length, m (default 0: point contact)
  --span M            bridge span for the force along the span, m (default 15, as the script)
  --duration S        simulated time per case, s (default 8)
  --step S            communication step, s (default 0.001)
  --out DIR           output folder (default study-output)
  --fmu PATH          the TimberTruck FMU (default: the one beside this command)
  --python PATH       the Python of the plots, with the timbertruck package and its plots
                      extra (default $TIMBERTRUCK_PYTHON, else python3)
  --no-plots          skip the PNG plots
  --histories [N]     also write cases/<case>.csv time histories, every N-th point (default 1)";

fn parse_list<T>(v: &str, what: &str, f: impl Fn(&str) -> Option<T>) -> Result<Vec<T>> {
    let items: Vec<T> = v
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| f(s).ok_or_else(|| format!("{what}: '{s}' is not valid")))
        .collect::<Result<_>>()?;
    if items.is_empty() {
        return Err(format!("{what}: the list is empty"));
    }
    Ok(items)
}

pub fn parse(args: &[String]) -> Result<Options> {
    let mut o = Options::default();
    let mut it = args.iter().peekable();
    while let Some(a) = it.next() {
        if a == "--help" || a == "-h" {
            return Err(HELP.into());
        }
        if a == "--no-plots" {
            o.plots = false;
            continue;
        }
        if a == "--histories" {
            // An optional decimation factor.
            let n = match it.peek().map(|v| v.parse::<usize>()) {
                Some(Ok(n)) if n >= 1 => {
                    it.next();
                    n
                }
                Some(Ok(_)) => return Err("--histories N: N must be at least 1".into()),
                _ => 1,
            };
            o.histories = Some(n);
            continue;
        }
        let v = it
            .next()
            .ok_or_else(|| format!("{a} needs a value\n{HELP}"))?;
        let num = |what: &str| {
            v.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("{what} {v}: not a number"))
        };
        match a.as_str() {
            "--loads" => {
                o.loads = parse_list(v, "--loads", |s| match s {
                    "full" => Some(("FullLoad".into(), 1.0)),
                    "half" => Some(("HalfLoad".into(), 0.5)),
                    "none" | "no" => Some(("NoLoad".into(), 0.0)),
                    _ => s
                        .parse::<f64>()
                        .ok()
                        .filter(|f| (0.0..=1.0).contains(f))
                        .map(|f| (format!("Load{f}"), f)),
                })
                .map_err(|e| format!("{e} (use full, half, none or a load fraction in [0, 1])"))?
            }
            "--speeds" => {
                o.speeds = parse_list(v, "--speeds", |s| {
                    s.parse::<f64>().ok().filter(|x| *x > 0.0 && x.is_finite())
                })
                .map_err(|e| format!("{e} (speeds are m/s, > 0)"))?
            }
            "--roads" => {
                o.roads = parse_list(v, "--roads", |s| {
                    RoadKind::ALL
                        .into_iter()
                        .find(|k| k.name() == s)
                        .map(|k| (k.name().to_string(), k))
                })
                .map_err(|e| {
                    format!(
                        "{e} (roads: {})",
                        RoadKind::ALL.map(RoadKind::name).join(", ")
                    )
                })?
            }
            "--liftoff" => {
                o.liftoff = match v.as_str() {
                    "off" => vec![false],
                    "on" => vec![true],
                    "both" => vec![false, true],
                    _ => return Err(format!("--liftoff {v}: use off, on or both")),
                }
            }
            "--params" => {
                o.script_params = match v.as_str() {
                    "table2" => false,
                    "script" => true,
                    _ => return Err(format!("--params {v}: use table2 or script")),
                }
            }
            "--contact-length" => {
                o.contact_length = num("--contact-length").and_then(|x| {
                    if x >= 0.0 {
                        Ok(x)
                    } else {
                        Err(format!("--contact-length {x}: must be >= 0"))
                    }
                })?
            }
            "--span" => {
                o.span = num("--span").and_then(|x| {
                    if x > 0.0 {
                        Ok(x)
                    } else {
                        Err(format!("--span {x}: must be > 0"))
                    }
                })?
            }
            "--duration" => {
                o.duration = num("--duration").and_then(|x| {
                    if x > 0.0 {
                        Ok(x)
                    } else {
                        Err(format!("--duration {x}: must be > 0"))
                    }
                })?
            }
            "--step" => {
                o.step = num("--step").and_then(|x| {
                    if x > 0.0 && x <= 0.1 {
                        Ok(x)
                    } else {
                        Err(format!("--step {x}: must be in (0, 0.1] s"))
                    }
                })?
            }
            "--out" => o.out = PathBuf::from(v),
            "--profile-file" => o.profile_file = Some(v.clone()),
            "--fmu" => o.fmu = Some(PathBuf::from(v)),
            "--python" => o.python = PathBuf::from(v),
            other => return Err(format!("unknown option {other}\n{HELP}")),
        }
    }
    if o.roads.iter().any(|r| r.1 == RoadKind::File) && o.profile_file.is_none() {
        return Err("--roads file needs --profile-file".into());
    }
    Ok(o)
}

/// One case of the study and its results.
#[derive(Clone, Debug)]
pub struct CaseResult {
    /// The case's name (its file names).
    pub tag: String,
    pub load: String,
    /// m/s
    pub speed: f64,
    pub road: String,
    pub liftoff: bool,
    /// Per axle group.
    pub axles: Vec<AxleResult>,
}

/// One case's results per axle group.
#[derive(Clone, Debug, Default)]
pub struct AxleResult {
    pub static_eq: f64,
    pub static_script: f64,
    pub peak: f64,
    pub min: f64,
    pub amplification: f64,
    pub settling: f64,
    pub dlc: f64,
    pub airborne: f64,
    pub peak_on_span: f64,
}

/// The script's settling time (B.2 lines 75-90): the last time the force is outside ±5 % of its
/// final value.
pub fn settling_time(t: &[f64], f: &[f64]) -> f64 {
    let last = *f.last().unwrap_or(&0.0);
    let (lo, hi) = (last * 0.95, last * 1.05);
    let (lo, hi) = (lo.min(hi), lo.max(hi));
    t.iter()
        .zip(f)
        .filter(|(_, &v)| v < lo || v > hi)
        .map(|(&t, _)| t)
        .next_back()
        .unwrap_or(0.0)
}

struct Case {
    load: (String, f64),
    speed: f64,
    road: (String, RoadKind),
    liftoff: bool,
}

impl Case {
    fn tag(&self) -> String {
        format!(
            "{}_V{:02}_{}_{}",
            self.load.0,
            self.speed.round() as i64,
            self.road.0,
            if self.liftoff { "liftoff" } else { "linear" }
        )
    }
}

/// Columns of a case's time history (contact flags as 0/1).
pub const HISTORY_COLUMNS: [&str; 23] = [
    "time", "road1", "road2", "road3", "road4", "F1", "F2", "F3", "F4", "x1", "x2", "x3", "x4",
    "y", "phi1", "Y", "phi2", "w", "phi3", "contact1", "contact2", "contact3", "contact4",
];

/// The history as CSV, every `every`-th row (contact flags as true/false).
fn history_csv(rows: &[f64], every: usize) -> String {
    let mut csv = HISTORY_COLUMNS.join(",");
    csv.push('\n');
    for row in rows.chunks_exact(HISTORY_COLUMNS.len()).step_by(every) {
        for (j, x) in row.iter().enumerate() {
            if j > 0 {
                csv.push(',');
            }
            if HISTORY_COLUMNS[j].starts_with("contact") {
                csv.push_str(if *x != 0.0 { "true" } else { "false" });
            } else {
                let _ = write!(csv, "{x}");
            }
        }
        csv.push('\n');
    }
    csv
}

/// The history for the plots: rows and columns (as f64), then the rows, little-endian f64
/// (the column names are in `columns.txt` beside it).
fn history_bin(rows: &[f64]) -> Vec<u8> {
    let mut b = Vec::with_capacity(16 + 8 * rows.len());
    for v in [
        (rows.len() / HISTORY_COLUMNS.len()) as f64,
        HISTORY_COLUMNS.len() as f64,
    ]
    .iter()
    .chain(rows)
    {
        b.extend_from_slice(&v.to_le_bytes());
    }
    b
}

/// Sets a case's parameters on a fresh instance and initializes it.
fn initialize(inst: &Instance, o: &Options, c: &Case) -> Result {
    let s1 = axle_offsets()[0];
    inst.setup(Some(o.duration))?;
    let mut values: Vec<(String, f64)> = vec![
        ("load_fraction".into(), c.load.1),
        ("Vx".into(), c.speed),
        // The report's timing: the front axle reaches the bump (and the plank) at 0.5 s, the
        // step at 1.0 s.
        ("bump_x".into(), c.speed * 0.5 - s1),
        ("plank_x".into(), c.speed * 0.5 - s1),
        ("step_x".into(), c.speed * 1.0 - s1),
        ("contact_length".into(), o.contact_length),
        ("road_profile".into(), c.road.1.code() as f64),
        ("tyre_liftoff".into(), c.liftoff as i32 as f64),
    ];
    if o.script_params {
        values.extend(
            script_suspension()
                .into_iter()
                .map(|(n, v)| (n.to_string(), v)),
        );
    }
    inst.set_values(&values)?;
    if let (RoadKind::File, Some(f)) = (c.road.1, &o.profile_file) {
        inst.set_string("profile_file", f)?;
    }
    inst.enter_initialization()?;
    Ok(inst.exit_initialization()?)
}

/// Where the case's disturbance (and the bridge, for the force along the span) starts, m: the
/// bump or plank, the step; for the other roads the front axle's start position.
fn disturbance_x(c: &Case) -> f64 {
    let s1 = axle_offsets()[0];
    match c.road.1 {
        RoadKind::Bump | RoadKind::Plank => c.speed * 0.5 - s1,
        RoadKind::Step => c.speed * 1.0 - s1,
        RoadKind::Flat | RoadKind::Sine | RoadKind::Iso8608 | RoadKind::File => -s1,
    }
}

fn run_case(fmu: &Fmu, o: &Options, c: &Case) -> Result<(Vec<AxleResult>, Vec<f64>)> {
    let inst = fmu.instantiate(&c.tag())?;
    initialize(&inst, o, c)?;
    let names = [
        "road1", "road2", "road3", "road4", "F1", "F2", "F3", "F4", "x1", "x2", "x3", "x4", "y",
        "phi1", "Y", "phi2", "w", "phi3",
    ];
    let vrs = fmu.vrs(&names)?;
    let cvr = fmu.vrs(&["contact1", "contact2", "contact3", "contact4"])?;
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
    let n = (o.duration / o.step).round() as usize;
    let mut rows: Vec<f64> = Vec::with_capacity((n + 1) * HISTORY_COLUMNS.len());
    fn per_axle<T>(n: usize) -> Vec<Vec<T>> {
        (0..4).map(|_| Vec::with_capacity(n)).collect()
    }
    let mut t: Vec<f64> = Vec::with_capacity(n + 1);
    let (mut f, mut xs): (Vec<Vec<f64>>, Vec<Vec<f64>>) = (per_axle(n + 1), per_axle(n + 1));
    let mut contact: Vec<Vec<bool>> = per_axle(n + 1);
    let mut v = vec![0.0; names.len()];
    let mut b = [0; 4];
    for k in 0..=n {
        let tk = k as f64 * o.step;
        inst.get(&vrs, &mut v)?;
        inst.get_bool(&cvr, &mut b)?;
        rows.push(tk);
        rows.extend_from_slice(&v);
        rows.extend(b.iter().map(|&x| (x != 0) as i32 as f64));
        t.push(tk);
        for i in 0..4 {
            f[i].push(v[4 + i]);
            xs[i].push(v[8 + i]);
            contact[i].push(b[i] != 0);
        }
        if k < n {
            inst.step(tk, o.step)?;
        }
    }
    inst.terminate()?;
    let x_dist = disturbance_x(c);
    let mut out = Vec::new();
    for i in 0..4 {
        let whole = summarise(&t, &f[i], &contact[i], st[i]);
        // DLC and time without contact once the axle has reached the disturbance: the
        // FMU's statistics (model::stats) over that window of the history.
        let arrive = t
            .iter()
            .position(|&tk| tk >= (x_dist + axle_offsets()[i]) / c.speed - 1e-12)
            .unwrap_or(0)
            .min(t.len() - 1);
        let after = summarise(&t[arrive..], &f[i][arrive..], &contact[i][arrive..], st[i]);
        let on_span = f[i]
            .iter()
            .zip(&xs[i])
            .filter(|(_, &x)| x >= x_dist && x <= x_dist + o.span)
            .map(|(&v, _)| v)
            .fold(f64::MIN, f64::max);
        out.push(AxleResult {
            static_eq: st[i],
            static_script: st[4 + i],
            peak: whole.max,
            min: whole.min,
            amplification: whole.max / st[i],
            settling: settling_time(&t, &f[i]),
            dlc: after.dlc,
            airborne: whole.t_off,
            peak_on_span: on_span,
        });
    }
    Ok((out, rows))
}

/// Where the plots read the histories from (binary, removed after plotting).
fn plot_data(o: &Options) -> PathBuf {
    o.out.join(".plot-data")
}

pub fn run(o: &Options) -> Result<Vec<CaseResult>> {
    let path = crate::master::bundle::fmu_or_bundled(
        o.fmu.clone(),
        "--fmu",
        crate::master::bundle::TRUCK,
    )?;
    let dir = scratch_dir("study")?;
    let fmu = Fmu::load(&path, &dir)?;
    let cases: Vec<Case> = o
        .loads
        .iter()
        .flat_map(|l| {
            o.speeds.iter().flat_map(move |&v| {
                o.roads.iter().flat_map(move |r| {
                    o.liftoff.iter().map(move |&lo| Case {
                        load: l.clone(),
                        speed: v,
                        road: r.clone(),
                        liftoff: lo,
                    })
                })
            })
        })
        .collect();
    fs::create_dir_all(&o.out).map_err(|e| format!("cannot create {}: {e}", o.out.display()))?;
    if o.histories.is_some() {
        fs::create_dir_all(o.out.join("cases"))
            .map_err(|e| format!("cannot create {}: {e}", o.out.display()))?;
    }
    if o.plots {
        fs::create_dir_all(plot_data(o))
            .map_err(|e| format!("cannot create {}: {e}", plot_data(o).display()))?;
        fs::write(plot_data(o).join("columns.txt"), HISTORY_COLUMNS.join("\n"))
            .map_err(|e| e.to_string())?;
    }
    let started = Instant::now();
    let mut results = Vec::new();
    for (k, c) in cases.iter().enumerate() {
        let done = (k * 30) / cases.len().max(1);
        eprint!(
            "\r[{}{}] {:3}/{} {:40}",
            "#".repeat(done),
            ".".repeat(30 - done),
            k + 1,
            cases.len(),
            c.tag()
        );
        let _ = std::io::stderr().flush();
        let (r, rows) = run_case(&fmu, o, c).map_err(|e| format!("case {}: {e}", c.tag()))?;
        if let Some(every) = o.histories {
            fs::write(
                o.out.join("cases").join(format!("{}.csv", c.tag())),
                history_csv(&rows, every),
            )
            .map_err(|e| e.to_string())?;
        }
        if o.plots {
            fs::write(
                plot_data(o).join(format!("{}.bin", c.tag())),
                history_bin(&rows),
            )
            .map_err(|e| e.to_string())?;
        }
        results.push(CaseResult {
            tag: c.tag(),
            load: c.load.0.clone(),
            speed: c.speed,
            road: c.road.0.clone(),
            liftoff: c.liftoff,
            axles: r,
        });
    }
    eprintln!(
        "\r[{}] {} cases in {:.2} s{:40}",
        "#".repeat(30),
        cases.len(),
        started.elapsed().as_secs_f64(),
        ""
    );
    Ok(results)
}

pub fn cmd(args: &[String]) -> Result {
    let o = parse(args)?;
    let results = run(&o)?;
    let mut summary = String::from(
        "case,load,speed_m_s,road,tyre,axle_group,static_equilibrium_N,static_script_formula_N,peak_N,min_N,amplification,settling_time_s,dlc,time_without_contact_s,peak_on_span_N\n",
    );
    for CaseResult {
        tag,
        load,
        speed: v,
        road,
        liftoff: lo,
        axles,
    } in &results
    {
        for (i, a) in axles.iter().enumerate() {
            let _ = writeln!(
                summary,
                "{tag},{load},{v},{road},{},{},{:.3},{:.3},{:.3},{:.3},{:.5},{:.4},{:.5},{:.4},{:.3}",
                if *lo { "liftoff" } else { "linear" },
                AXLES[i],
                a.static_eq,
                a.static_script,
                a.peak,
                a.min,
                a.amplification,
                a.settling,
                a.dlc,
                a.airborne,
                a.peak_on_span
            );
        }
    }
    fs::write(o.out.join("summary.csv"), &summary).map_err(|e| e.to_string())?;
    let mut plots = Vec::new();
    if o.plots {
        plots = draw_plots(&o)?;
    }
    let md = report(&o, &results, &plots);
    fs::write(o.out.join("report.md"), &md).map_err(|e| e.to_string())?;
    fs::write(
        o.out.join("report.html"),
        report::html_page("TimberTruck study", &md),
    )
    .map_err(|e| e.to_string())?;
    println!(
        "wrote {} (summary.csv, report.md, report.html{}, {} plots)",
        o.out.display(),
        if o.histories.is_some() {
            ", cases/*.csv"
        } else {
            ""
        },
        plots.len()
    );
    Ok(())
}

/// What `timbertruck.plots` exits with when matplotlib is missing (the package's `plots`
/// extra); `plots.py` says so too.
const PLOTS_EXTRA_MISSING: i32 = 3;

/// Draws the plots with the Python package; returns their file names. Without a Python that
/// has the package and its `plots` extra (a release archive used on its own) the report is
/// written without them, and the message says what to install; a failure of the plotting
/// itself is an error.
fn draw_plots(o: &Options) -> Result<Vec<String>> {
    let out = std::process::Command::new(&o.python)
        .args(["-m", "timbertruck.plots"])
        .arg(&o.out)
        .arg(o.span.to_string())
        .arg(plot_data(o))
        .output();
    fs::remove_dir_all(plot_data(o)).ok();
    let skip = |why: String| {
        eprintln!("plots skipped: {why}; they need the timbertruck Python package with its plots extra (pip install \"timbertruck[plots]\"; --python names that Python, --no-plots skips the plots)");
        Ok(Vec::new())
    };
    let out = match out {
        Ok(out) => out,
        Err(e) => return skip(format!("cannot run {}: {e}", o.python.display())),
    };
    let stderr = String::from_utf8_lossy(&out.stderr);
    if out.status.code() == Some(PLOTS_EXTRA_MISSING) {
        return skip(format!("{} has no matplotlib", o.python.display()));
    }
    if !out.status.success() && stderr.contains("No module named 'timbertruck'") {
        return skip(format!("{} has no timbertruck package", o.python.display()));
    }
    if !out.status.success() {
        return Err(format!("plotting failed: {stderr}"));
    }
    Ok(String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(str::to_string)
        .collect())
}

fn report(o: &Options, results: &[CaseResult], plots: &[String]) -> String {
    let mut r = String::new();
    let _ = writeln!(
        r,
        "# TimberTruck study: load × speed × road through the FMU\n"
    );
    // What an engineer asks first: the largest amplification per load and road, and where.
    let _ = writeln!(
        r,
        "## Largest amplification (peak / static contact force)\n"
    );
    let _ = writeln!(
        r,
        "| load | road | tyre | largest amplification | axle group | speed m/s | peak kN |"
    );
    let _ = writeln!(r, "|---|---|---|---|---|---|---|");
    for (load, _) in &o.loads {
        for (road, _) in &o.roads {
            for &lo in &o.liftoff {
                let worst = results
                    .iter()
                    .filter(|x| &x.load == load && &x.road == road && x.liftoff == lo)
                    .flat_map(|x| {
                        x.axles
                            .iter()
                            .enumerate()
                            .map(move |(i, a)| (x.speed, i, a))
                    })
                    .max_by(|a, b| a.2.amplification.total_cmp(&b.2.amplification));
                if let Some((v, i, a)) = worst {
                    let tyre = if lo { "lift-off" } else { "linear" };
                    let _ = writeln!(
                        r,
                        "| {load} | {road} | {tyre} | **{:.3}** | {} | {v} | {:.1} |",
                        a.amplification,
                        AXLES[i],
                        a.peak / 1e3
                    );
                }
            }
        }
    }
    let _ = writeln!(r);
    let shown: Vec<&String> = plots
        .iter()
        .filter(|p| p.contains("AF_vs_speed_"))
        .collect();
    for p in &shown {
        let _ = writeln!(r, "![{p}](plots/{p})\n");
    }
    let _ = writeln!(
        r,
        "## The runs\n\nParameters: {} suspension set, loads {:?}, speeds {:?} m/s, roads {:?}, {} s at a {} s communication step, contact length {} m, span {} m. \
         Peak = largest contact force (compression), amplification = peak / static (equilibrium), settling = last time outside ±5 % of the final force (the script's definition), \
         DLC = std(F)/static after the axle reaches the disturbance and airborne = time without contact, both by the FMU's statistics (model::stats) on the 1 ms history.\n",
        if o.script_params { "the script's (appendix B.2)" } else { "Table 2" },
        o.loads.iter().map(|l| &l.0).collect::<Vec<_>>(),
        o.speeds,
        o.roads.iter().map(|r| &r.0).collect::<Vec<_>>(),
        o.duration,
        o.step,
        o.contact_length,
        o.span
    );
    let _ = writeln!(
        r,
        "\n## Dynamic amplification for bridges (Trafikverket eq. 8-1, report eqs. 1-3)\n"
    );
    let lm = (8.0 + 10.0 + 8.0) / 3.0;
    let l = 1.3 * lm;
    let _ = writeln!(r, "D = (180 + 8(v − 10)) / (20 + L) %, v in km/h; the report's bridge: l_m = (8 + 10 + 8)/3 = {lm:.3} m, L = 1.3·l_m = {l:.3} m.");
    let _ = writeln!(r, "For v = 80 km/h: D = 740 / {:.3} = {:.2} % (the report prints the denominator, 31.267, as the result).\n", 20.0 + l, 100.0 * trafikverket_amplification(80.0 / 3.6, l));
    let _ = writeln!(r, "| V m/s | km/h | D % |\n|---|---|---|");
    for v in &o.speeds {
        let _ = writeln!(
            r,
            "| {v} | {:.0} | {:.2} |",
            v * 3.6,
            100.0 * trafikverket_amplification(*v, l)
        );
    }
    if !plots.is_empty() {
        let _ = writeln!(r, "\n## More plots\n");
        for p in plots.iter().filter(|p| {
            p.contains("_vs_speed_") && !p.contains("AF_vs_speed_") || p.ends_with("_span.png")
        }) {
            let _ = writeln!(r, "![{p}](plots/{p})\n");
        }
        let _ = writeln!(r, "Forces of every case: `plots/<case>_forces.png`.");
    }
    let _ = writeln!(
        r,
        "\n## Every case: amplification (peak / static), linear tyre vs lift-off\n"
    );
    let _ = writeln!(r, "| load | road | V m/s | axle group | static kN | peak kN (linear) | AF linear | peak kN (lift-off) | AF lift-off | min kN linear | airborne s |");
    let _ = writeln!(r, "|---|---|---|---|---|---|---|---|---|---|---|");
    for CaseResult {
        load,
        speed: v,
        road,
        axles,
        ..
    } in results.iter().filter(|x| !x.liftoff)
    {
        let other = results
            .iter()
            .find(|y| y.liftoff && &y.load == load && y.speed == *v && &y.road == road);
        for (i, a) in axles.iter().enumerate() {
            let (p2, af2, air) = other
                .map(|y| {
                    (
                        format!("{:.1}", y.axles[i].peak / 1e3),
                        format!("{:.3}", y.axles[i].amplification),
                        format!("{:.3}", y.axles[i].airborne),
                    )
                })
                .unwrap_or_default();
            let _ = writeln!(
                r,
                "| {load} | {road} | {v} | {} | {:.1} | {:.1} | {:.3} | {p2} | {af2} | {:.1} | {air} |",
                AXLES[i],
                a.static_eq / 1e3,
                a.peak / 1e3,
                a.amplification,
                a.min / 1e3
            );
        }
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settling_time_is_the_last_time_outside_the_band() {
        let t = [0.0, 1.0, 2.0, 3.0];
        assert_eq!(settling_time(&t, &[100.0, 120.0, 101.0, 100.0]), 1.0);
        assert_eq!(settling_time(&t, &[100.0; 4]), 0.0);
    }

    #[test]
    fn bad_options_are_refused() {
        let a = |v: &[&str]| parse(&v.iter().map(|s| s.to_string()).collect::<Vec<_>>());
        assert!(a(&["--roads", "cobbles"]).unwrap_err().contains("cobbles"));
        assert!(a(&["--speeds", "-5"]).unwrap_err().contains("-5"));
        assert!(a(&["--loads", "2"]).unwrap_err().contains("'2'"));
        assert!(a(&["--liftoff", "maybe"]).is_err());
        assert!(a(&["--span"]).is_err());
        let o = a(&[
            "--loads",
            "full,none",
            "--speeds",
            "5,25",
            "--roads",
            "bump,iso",
        ])
        .unwrap();
        assert_eq!((o.loads.len(), o.speeds.len(), o.roads.len()), (2, 2, 2));
    }
}
