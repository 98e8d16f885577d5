//! `cargo xtask test`: every test. Builds the FMU, runs the Rust tests (unit tests and the
//! `fmi`-crate importer tests), prepares a Python venv with the pinned packages and runs the
//! fmpy tests against the same archive.

use std::path::PathBuf;
use std::process::Command;

use crate::fmu;
use crate::util::{cargo, pinned_venv, root, run, Result};

/// The venv of the Python tests and product scripts, with the pins of
/// tests/python/requirements.txt.
pub fn venv_python() -> Result<PathBuf> {
    Ok(pinned_venv("venv", "tests/python/requirements.txt", "the pinned Python packages")?.join("python"))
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
