//! `cargo xtask montecarlo`: the truck over ISO 8608 road realisations × speeds × loads ×
//! spans on Dask (an embedded local cluster, an existing cluster by address, or serial). It
//! builds the FMUs, prepares the pinned venv (which holds dask and distributed, so that
//! `target/venv/bin/dask scheduler` / `dask worker` start a cluster of the same versions) and
//! runs `xtask/montecarlo.py` with this binary as the native master of the coupled cases.

use std::process::Command;

use crate::fmu;
use crate::testcmd::venv_python;
use crate::util::{root, run, Result};

pub fn cmd(args: &[String]) -> Result {
    let script = root().join("xtask").join("montecarlo.py");
    let python = venv_python()?;
    if args.iter().any(|a| a == "--help" || a == "-h") {
        return run(Command::new(&python).arg(&script).args(["--fmu", "-", "--help"]));
    }
    let truck = fmu::build(false)?;
    let exe = std::env::current_exe().map_err(|e| format!("cannot find the xtask binary: {e}"))?;
    let mut cmd = Command::new(&python);
    cmd.arg(&script).arg("--fmu").arg(&truck).arg("--master").arg(exe);
    if !args.iter().any(|a| a == "--bridge-fmu" || a.starts_with("--bridge-fmu=")) {
        cmd.arg("--bridge-fmu").arg(fmu::bridge_fmu_path());
    }
    run(cmd.args(args))
}
