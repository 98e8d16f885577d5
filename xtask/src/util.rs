//! Paths and process helpers shared by the xtask commands.

use std::path::{Path, PathBuf};
use std::process::Command;

pub type Result<T = ()> = std::result::Result<T, String>;

/// The repository root (the workspace of the FMU crate).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace")
        .to_path_buf()
}

pub fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("target"))
}

pub fn cargo() -> Command {
    let mut c = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    c.current_dir(root());
    c
}

/// Runs a command, failing with its description if it does not succeed.
pub fn run(cmd: &mut Command) -> Result {
    let what = format!("{cmd:?}");
    let status = cmd
        .status()
        .map_err(|e| format!("cannot start {what}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{what} failed ({status})"))
    }
}

/// A venv in `target/<name>` with the pinned packages of `requirements` (a path from the
/// repository root), created and filled when that file changes; returns its bin folder.
pub fn pinned_venv(name: &str, requirements: &str, what: &str) -> Result<PathBuf> {
    let venv = target_dir().join(name);
    let bin = venv.join("bin");
    let req_path = root().join(requirements);
    let req = std::fs::read_to_string(&req_path)
        .map_err(|e| format!("cannot read {}: {e}", req_path.display()))?;
    let stamp = venv.join("requirements.installed");
    if bin.join("python").is_file()
        && std::fs::read_to_string(&stamp).ok().as_deref() == Some(req.as_str())
    {
        return Ok(bin);
    }
    let py = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    eprintln!("installing {what} into {}", venv.display());
    run(Command::new(&py).args(["-m", "venv"]).arg(&venv))
        .map_err(|e| format!("{e}: a Python 3 with venv is needed (Debian: python3-venv)"))?;
    run(Command::new(bin.join("python"))
        .args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            "-r",
        ])
        .arg(&req_path))?;
    std::fs::write(&stamp, req).map_err(|e| e.to_string())?;
    Ok(bin)
}
