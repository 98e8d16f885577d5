//! `cargo xtask test`: every test. Builds the FMU, runs the Rust tests (unit tests and the
//! `fmi`-crate importer tests), prepares a Python venv with the pinned packages and runs the
//! fmpy tests against the same archive.

use std::path::PathBuf;
use std::process::Command;

use crate::util::{cargo, pinned_venv, root, run, Result};
use crate::{dist, fmu};

/// The venv of the Python tests and product scripts, with the pins of
/// tests/python/requirements.txt: those tagged with one of `tags` (what a command needs: see
/// `launch::needs`), or, with None, all of them (the tests).
/// The product's Python package (`python/`) is installed into it editable, as a user's
/// `pip install -e ./python` would; the tests import it from there.
pub fn venv_python(tags: Option<&[&str]>) -> Result<PathBuf> {
    let what = match tags {
        None => "the pinned Python packages of the tests".to_string(),
        Some(t) => format!("the pinned Python packages of {}", t.join(", ")),
    };
    // `base`: what installing the package itself needs (setuptools)
    let tags: Option<Vec<&str>> = tags.map(|t| t.iter().copied().chain(["base"]).collect());
    let python = pinned_venv(
        "venv",
        "tests/python/requirements.txt",
        &what,
        tags.as_deref(),
    )?
    .join("python");
    let project = root().join("python/pyproject.toml");
    let text = std::fs::read_to_string(&project)
        .map_err(|e| format!("cannot read {}: {e}", project.display()))?;
    let stamp = python
        .parent()
        .and_then(|b| b.parent())
        .expect("venv/bin/python")
        .join("timbertruck-package.installed");
    if std::fs::read_to_string(&stamp).ok().as_deref() != Some(text.as_str()) {
        // No build isolation: the venv's pinned setuptools builds it, nothing is downloaded.
        run(Command::new(&python)
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
                "--no-deps",
                "--no-build-isolation",
                "-e",
            ])
            .arg(root().join("python")))?;
        std::fs::write(&stamp, text).map_err(|e| e.to_string())?;
    }
    Ok(python)
}

/// Builds the release twice and fails unless both give the same bytes; returns its folder.
fn reproducible_dist() -> Result<std::path::PathBuf> {
    let sums = |files: &[std::path::PathBuf]| -> Result<Vec<(std::path::PathBuf, Vec<u8>)>> {
        files
            .iter()
            .map(|f| {
                std::fs::read(f)
                    .map(|b| (f.clone(), b))
                    .map_err(|e| e.to_string())
            })
            .collect()
    };
    let first = sums(&dist::build()?)?;
    let second = sums(&dist::build()?)?;
    for ((f, a), (_, b)) in first.iter().zip(&second) {
        if a != b {
            return Err(format!(
                "cargo xtask dist is not reproducible: {} differs between two builds",
                f.display()
            ));
        }
    }
    eprintln!("the release was built twice with the same bytes");
    Ok(dist::dist_dir())
}

pub fn cmd(args: &[String]) -> Result {
    let pytest_args: Vec<&String> = args.iter().collect();
    // The Rust tests' build (target/debug) beside the release's (target/lib, target/cli): each
    // release build ends in a long single-threaded link (fat LTO), which leaves a core free.
    let mut tests_build = cargo();
    tests_build.args(["test", "--workspace", "--no-run", "--quiet"]);
    let tests_build = tests_build
        .spawn()
        .map_err(|e| format!("cannot start the Rust tests' build: {e}"))?;
    // The release (which builds the FMUs and the command first), built once for the tests.
    let dist = reproducible_dist();
    crate::util::wait(tests_build, "the Rust tests' build (cargo test --no-run)")?;
    let dist = dist?;
    let fmu = fmu::fmu_path();
    run(cargo()
        .args(["test", "--workspace"])
        .env("TIMBERTRUCK_FMU", &fmu))?;
    let python = venv_python(None)?;
    // The master the product ships, for the test that reads its glibc symbol versions.
    let master = crate::portable::cli()?;
    // Both cores (pytest-xdist): the cases are independent, each FMU instance its own.
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut pytest = Command::new(python);
    pytest.current_dir(root().join("tests/python")).args([
        "-m",
        "pytest",
        "-q",
        "-p",
        "no:cacheprovider",
    ]);
    if cores > 1 && !args.iter().any(|a| a.starts_with("-n")) {
        pytest.args(["-n", &cores.to_string()]);
    }
    run(pytest
        .args(pytest_args)
        .env("TIMBERTRUCK_FMU", &fmu)
        .env("TIMBERTRUCK_DIST", &dist)
        .env("TIMBERTRUCK_MASTER", &master))?;
    eprintln!("all tests passed");
    Ok(())
}
