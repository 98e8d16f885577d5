//! `cargo xtask lint`: the style gates CI runs before the tests, each with its configuration in
//! the repository: rustfmt (`rustfmt.toml`), clippy with `-D warnings` on every target, with and
//! without the `sim` feature (the lints the code does not follow, and why, in Cargo.toml's
//! `[workspace.lints.clippy]`), and ruff's linter and formatter on the Python package
//! (`python/pyproject.toml`, `[tool.ruff]`).

use std::process::Command;

use crate::testcmd::venv_python;
use crate::util::{cargo, root, run, Result};

pub fn cmd(args: &[String]) -> Result {
    if let Some(a) = args.first() {
        return Err(format!("cargo xtask lint takes no arguments (got {a})"));
    }
    run(cargo().args(["fmt", "--all", "--check"]))?;
    // The FMU's own build (no features) and everything else (the importer, the master, the
    // studies, xtask and the tests).
    run(cargo().args(["clippy", "--lib", "--", "-D", "warnings"]))?;
    run(cargo().args([
        "clippy",
        "--workspace",
        "--all-targets",
        "--features",
        "sim",
        "--",
        "-D",
        "warnings",
    ]))?;
    let ruff = venv_python(Some(&["lint"]))?.with_file_name("ruff");
    let python = root().join("python");
    run(Command::new(&ruff)
        .current_dir(&python)
        .args(["check", "."]))?;
    run(Command::new(&ruff)
        .current_dir(&python)
        .args(["format", "--check", "."]))?;
    eprintln!("the style gates passed (rustfmt, clippy -D warnings, ruff check and format)");
    Ok(())
}
