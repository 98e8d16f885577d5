//! `cargo xtask bridge`: TimberTruck coupled with the bridge FMU of the tests (a modal beam
//! built with pythonfmu) for the report's loads and speeds, with the linear and the lift-off
//! tyre; writes the bridge's midspan dynamic amplification. The master and the study are
//! Python (fmpy), in the pinned venv: `xtask/bridge_study.py`, `tests/python/coupling.py`.

use std::process::Command;

use crate::fmu;
use crate::testcmd::venv_python;
use crate::util::{root, run, Result};

pub fn cmd(args: &[String]) -> Result {
    let script = root().join("xtask").join("bridge_study.py");
    let python = venv_python()?;
    if args.iter().any(|a| a == "--help" || a == "-h") {
        return run(Command::new(&python).arg(&script).args(["--fmu", "-", "--help"]));
    }
    let truck = fmu::build(false)?;
    run(Command::new(&python).arg(&script).arg("--fmu").arg(&truck).args(args))
}
