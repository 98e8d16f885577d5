//! Thin launchers of the product: `cargo xtask study|run|bridge|montecarlo|modes` build the FMUs and
//! the `timbertruck` command, and run that command with them (and, for the Python studies and
//! the plots, the pinned venv with the `timbertruck` package installed).

use std::path::PathBuf;
use std::process::Command;

use crate::fmu;
use crate::testcmd::venv_python;
use crate::util::{run, Result};

/// `timbertruck <command> args` with the FMU(s) passed, unless the user gave their own.
pub fn cmd(command: &str, args: &[String]) -> Result {
    let help = args.iter().any(|a| a == "--help" || a == "-h");
    let cli = crate::portable::cli()?;
    let python = venv_python()?;
    let mut c = Command::new(&cli);
    // The Python studies' --help names this command and not the options passed here.
    c.arg(command)
        .env("TIMBERTRUCK_PYTHON", &python)
        .env("TIMBERTRUCK_PROG", format!("cargo xtask {command}"));
    if matches!(command, "bridge" | "montecarlo") {
        c.env("TIMBERTRUCK_PASSED", "--fmu,--bridge-fmu");
    }
    if help {
        if matches!(command, "study" | "run") {
            // The Rust commands' help names their --fmu and --python, which this passes.
            let out = c
                .args(args)
                .output()
                .map_err(|e| format!("cannot run {}: {e}", cli.display()))?;
            let text = String::from_utf8_lossy(&out.stdout).replace(
                &format!("timbertruck {command} [--fmu TimberTruck.fmu]"),
                &format!("cargo xtask {command}"),
            );
            for line in text.lines().filter(|l| {
                !l.trim_start().starts_with("--fmu") && !l.trim_start().starts_with("--python")
            }) {
                println!("{line}");
            }
            return Ok(());
        }
        return run(c.args(args));
    }
    if command == "modes" {
        // the user's model in, a modes file out: no FMU needed
        return run(c.args(args));
    }
    let given = |flag: &str| {
        args.iter()
            .any(|a| a == flag || a.starts_with(&format!("{flag}=")))
    };
    let truck = fmu::build(false)?;
    match command {
        "study" => {
            c.arg("--python").arg(&python);
            if !given("--fmu") {
                c.arg("--fmu").arg(&truck);
            }
        }
        "run" => {
            c.arg("--fmu").arg(&truck);
        }
        _ => {
            if !given("--fmu") {
                c.arg("--fmu").arg(&truck);
            }
            if !given("--bridge-fmu") {
                c.arg("--bridge-fmu").arg(fmu::bridge_fmu_path());
            }
        }
    }
    run(c.args(args))
}

/// The `timbertruck` command built here (`cargo build --features sim`), for the tests.
pub fn cli_path() -> Result<PathBuf> {
    crate::portable::cli()
}
