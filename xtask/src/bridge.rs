//! `cargo xtask bridge`: TimberTruck coupled with the bridge FMU of the tests (a modal beam
//! built with pythonfmu) for the report's loads and speeds, with the linear and the lift-off
//! tyre; writes the bridge's midspan dynamic amplification. The master and the study are
//! Python (fmpy), in the pinned venv: `xtask/bridge_study.py`, `tests/python/coupling.py`.

use std::fs;
use std::process::Command;

use crate::fmu;
use crate::testcmd::venv_python;
use crate::util::{root, run, target_dir, Result};

pub fn cmd(args: &[String]) -> Result {
    let script = root().join("xtask").join("bridge_study.py");
    let python = venv_python()?;
    if args.iter().any(|a| a == "--help" || a == "-h") {
        return run(Command::new(&python).arg(&script).args(["--fmu", "-", "--bridge-fmu", "-", "--help"]));
    }
    let truck = fmu::build(true)?;
    let dir = target_dir().join("bridge");
    fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let pythonfmu = python.with_file_name("pythonfmu");
    run(Command::new(&pythonfmu)
        .args(["build", "-f"])
        .arg(root().join("tests").join("bridge").join("Bridge.py"))
        .arg("-d")
        .arg(&dir)
        .stdout(std::process::Stdio::null()))?;
    run(Command::new(&python)
        .arg(&script)
        .arg("--fmu")
        .arg(&truck)
        .arg("--bridge-fmu")
        .arg(dir.join("Bridge.fmu"))
        .args(args))
}
