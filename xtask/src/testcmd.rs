//! `cargo xtask test`: every test. Builds the FMU, runs the Rust tests (unit tests and the
//! `fmi`-crate importer tests), prepares a Python venv with the pinned packages and runs the
//! fmpy tests against the same archive.

use std::fs;
use std::path::PathBuf;
use std::process::Command;

use crate::fmu;
use crate::util::{cargo, root, run, target_dir, Result};

/// The venv, created and filled from tests/python/requirements.txt when that file changes.
pub fn venv_python() -> Result<PathBuf> {
    let venv = target_dir().join("venv");
    let python = venv.join("bin").join("python");
    let req_path = root().join("tests/python/requirements.txt");
    let req = fs::read_to_string(&req_path).map_err(|e| format!("cannot read {}: {e}", req_path.display()))?;
    let stamp = venv.join("requirements.installed");
    if python.is_file() && fs::read_to_string(&stamp).ok().as_deref() == Some(req.as_str()) {
        return Ok(python);
    }
    let py = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    eprintln!("creating the Python venv in {}", venv.display());
    run(Command::new(&py).args(["-m", "venv"]).arg(&venv))?;
    run(Command::new(&python).args(["-m", "pip", "install", "--quiet", "--disable-pip-version-check", "-r"]).arg(&req_path))?;
    fs::write(&stamp, req).map_err(|e| e.to_string())?;
    Ok(python)
}

pub fn cmd(args: &[String]) -> Result {
    let pytest_args: Vec<&String> = args.iter().collect();
    let fmu = fmu::build(false)?;
    run(cargo().args(["test", "--workspace"]).env("TIMBERTRUCK_FMU", &fmu))?;
    let python = venv_python()?;
    // The master the product ships, for the test that reads its glibc symbol versions.
    let master = crate::portable::master()?;
    run(Command::new(python)
        .current_dir(root().join("tests/python"))
        .args(["-m", "pytest", "-q", "-p", "no:cacheprovider"])
        .args(pytest_args)
        .env("TIMBERTRUCK_FMU", &fmu)
        .env("TIMBERTRUCK_MASTER", &master))?;
    eprintln!("all tests passed");
    Ok(())
}
