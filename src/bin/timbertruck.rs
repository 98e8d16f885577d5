//! `timbertruck`: the product's command line.
//!
//! - `couple`: coupled runs of trucks on a bridge FMU from a case file (the native master);
//! - `study`: the report's load × speed × road sweep through the FMU;
//! - `run`: one default run through the FMU;
//! - `trafikverket`: Trafikverket's dynamic amplification (report eq. 1);
//! - `bridge`, `montecarlo`: the Python studies of the `timbertruck` package (`pip install
//!   ./python`), run with this binary as their co-simulation master;
//! - `modes`: a bridge's modes file from the user's OpenSees model (the package, openseespy).

use std::process::{Command, ExitCode};

use timbertruck::master::Result;
use timbertruck::master::{bundle, couple};
use timbertruck::study::{self, run};

const USAGE: &str = "usage: timbertruck <command> [options]   (timbertruck <command> --help; timbertruck --version)
  couple        coupled runs of trucks on a bridge FMU from a case file (the native master)
  study         the report's load × speed × road sweep through the FMU: summary, report, plots
  run           one run through the FMU: the full-load truck at 20 m/s over the speed bump
  trafikverket  Trafikverket's dynamic amplification (report eq. 1) for speeds and lengths
  bridge        the truck on a bridge FMU: midspan dynamic amplification (Python package)
  montecarlo    ISO road realisations × speeds × loads × spans on Dask (Python package)
  modes         a bridge's modes file for Bridge.fmu from an OpenSees model (Python package, openseespy)";

const TRAFIKVERKET: &str = "timbertruck trafikverket --speeds LIST --lengths LIST
  prints CSV speed_m_s,length_m,amplification: (180 + 8·(v_kmh − 10)) / (20 + L) % as a
  fraction, for every speed (m/s) and determinant length (m) given";

fn list(v: Option<&String>, what: &str) -> Result<Vec<f64>> {
    let v = v.ok_or_else(|| format!("{what} needs a value\n{TRAFIKVERKET}"))?;
    v.split(',')
        .map(|s| {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("{what}: '{s}' is not a number"))
        })
        .collect()
}

fn trafikverket(args: &[String]) -> Result {
    let (mut speeds, mut lengths) = (None, None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--speeds" => speeds = Some(list(it.next(), "--speeds")?),
            "--lengths" => lengths = Some(list(it.next(), "--lengths")?),
            "--help" | "-h" => return Err(TRAFIKVERKET.into()),
            o => return Err(format!("unknown option {o}\n{TRAFIKVERKET}")),
        }
    }
    let (Some(speeds), Some(lengths)) = (speeds, lengths) else {
        return Err(format!(
            "--speeds and --lengths are required\n{TRAFIKVERKET}"
        ));
    };
    println!("speed_m_s,length_m,amplification");
    for v in &speeds {
        for l in &lengths {
            println!(
                "{v:?},{l:?},{:?}",
                timbertruck::bridge::trafikverket_amplification(*v, *l)
            );
        }
    }
    Ok(())
}

/// A study of the Python package, with this binary as its master. Its --help then names
/// this command and leaves out --master (TIMBERTRUCK_PROG, TIMBERTRUCK_PASSED: see the
/// package's `_cli`); a launcher that passes more options (`cargo xtask bridge`) has set them.
fn python(command: &str, module: &str, args: &[String]) -> Result {
    python_with(command, module, args, true)
}

/// A command of the Python package; `master`: it couples FMUs, with this binary as the master.
fn python_with(command: &str, module: &str, args: &[String], master: bool) -> Result {
    let python = std::env::var_os("TIMBERTRUCK_PYTHON").unwrap_or_else(|| "python3".into());
    let me = std::env::current_exe().map_err(|e| format!("cannot find this binary: {e}"))?;
    let passed = match (std::env::var("TIMBERTRUCK_PASSED"), master) {
        (Ok(p), true) if !p.is_empty() => format!("{p},--master"),
        (Ok(p), false) => p,
        (_, true) => "--master".into(),
        (_, false) => String::new(),
    };
    let prog =
        std::env::var("TIMBERTRUCK_PROG").unwrap_or_else(|_| format!("timbertruck {command}"));
    let mut c = Command::new(&python);
    c.args(["-m", module]);
    if master {
        c.arg("--master").arg(me);
        // The FMUs beside this command (a release archive, the wheel), unless the user or the
        // launcher gives them.
        let given = |flag: &str| {
            passed.split(',').any(|p| p == flag)
                || args
                    .iter()
                    .any(|a| a == flag || a.starts_with(&format!("{flag}=")))
        };
        for (flag, file) in [("--fmu", bundle::TRUCK), ("--bridge-fmu", bundle::BRIDGE)] {
            if let (false, Some(path)) = (given(flag), bundle::beside_command(file)) {
                c.arg(flag).arg(path);
            }
        }
    }
    let status = c
        .args(args)
        .env("TIMBERTRUCK_PASSED", passed)
        .env("TIMBERTRUCK_PROG", prog)
        .status()
        .map_err(|e| {
            format!(
                "cannot start {} (TIMBERTRUCK_PYTHON: a Python with the timbertruck package): {e}",
                python.to_string_lossy()
            )
        })?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "{module} failed ({status}); it runs in {} (TIMBERTRUCK_PYTHON), which needs the timbertruck package: pip install timbertruck",
            python.to_string_lossy()
        ))
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let rest = args.get(1..).unwrap_or(&[]);
    let help = match args.first().map(String::as_str) {
        Some("couple") => Some(couple::HELP),
        Some("study") => Some(study::HELP),
        Some("run") => Some(run::HELP),
        Some("trafikverket") => Some(TRAFIKVERKET),
        _ => None,
    };
    if let (Some(h), true) = (help, rest.iter().any(|a| a == "--help" || a == "-h")) {
        println!("{h}");
        return ExitCode::SUCCESS;
    }
    let result = match args.first().map(String::as_str) {
        Some("couple") => couple::cmd(rest),
        Some("study") => study::cmd(rest),
        Some("run") => run::cmd(rest),
        Some("trafikverket") => trafikverket(rest),
        Some("bridge") => python("bridge", "timbertruck.bridge_study", rest),
        Some("montecarlo") => python("montecarlo", "timbertruck.montecarlo", rest),
        Some("modes") => python_with("modes", "timbertruck.modes", rest, false),
        Some("--version" | "-V" | "version") => {
            println!("timbertruck {}", bundle::VERSION);
            Ok(())
        }
        Some("help" | "--help" | "-h") | None => {
            println!("{USAGE}");
            Ok(())
        }
        Some(other) => Err(format!("unknown command '{other}'\n{USAGE}")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{e}");
            ExitCode::FAILURE
        }
    }
}
