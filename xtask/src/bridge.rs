//! `cargo xtask bridge`: TimberTruck coupled with a bridge FMU (by default the project's own
//! Bridge.fmu) for the report's loads and speeds, with the linear and the lift-off tyre;
//! writes the bridge's midspan dynamic amplification. The coupled runs go through the native
//! master (`cargo xtask couple`); the case list, the summary, the report and the plots are
//! `xtask/bridge_study.py` in the pinned venv.

use std::process::Command;

use crate::fmu;
use crate::testcmd::venv_python;
use crate::util::{root, run, Result};

pub fn cmd(args: &[String]) -> Result {
    run_product_script("bridge_study.py", "--xtask", args)
}

/// Runs a Python command of the product (`xtask/<script>`) in the pinned venv with the full
/// TimberTruck.fmu, our Bridge.fmu unless `--bridge-fmu` is given, and this binary as the
/// native master (passed as `master_flag`).
pub fn run_product_script(script: &str, master_flag: &str, args: &[String]) -> Result {
    let script = root().join("xtask").join(script);
    let python = venv_python()?;
    if args.iter().any(|a| a == "--help" || a == "-h") {
        return run(Command::new(&python).arg(&script).args(["--fmu", "-", "--help"]));
    }
    let truck = fmu::build(false)?;
    // The master the scripts run (and the Monte Carlo ships to its workers): portable to glibc 2.17.
    let exe = crate::portable::master()?;
    let mut cmd = Command::new(&python);
    cmd.arg(&script).arg("--fmu").arg(&truck).arg(master_flag).arg(exe);
    if !args.iter().any(|a| a == "--bridge-fmu" || a.starts_with("--bridge-fmu=")) {
        cmd.arg("--bridge-fmu").arg(fmu::bridge_fmu_path());
    }
    run(cmd.args(args))
}
