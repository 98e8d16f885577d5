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
    let child = cmd
        .spawn()
        .map_err(|e| format!("cannot start {what}: {e}"))?;
    wait(child, &what)
}

/// Waits for a child started by the caller, failing with `what` if it does not succeed.
pub fn wait(mut child: std::process::Child, what: &str) -> Result {
    let status = child
        .wait()
        .map_err(|e| format!("cannot wait for {what}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{what} failed ({status})"))
    }
}

/// The pinned lines of a requirements file: `name==version`, without comments. With `tags`,
/// only the lines tagged with one of them (a trailing `# [tag, tag]`); without, every line.
pub fn pinned_lines(text: &str, tags: Option<&[&str]>) -> Vec<String> {
    text.lines()
        .filter_map(|line| {
            let (req, comment) = line.split_once('#').unwrap_or((line, ""));
            let req = req.trim();
            if req.is_empty() {
                return None;
            }
            let tagged = |t: &&str| {
                comment
                    .trim()
                    .strip_prefix('[')
                    .and_then(|c| c.split_once(']'))
                    .is_some_and(|(list, _)| list.split(',').any(|x| x.trim() == *t))
            };
            match tags {
                Some(tags) if !tags.iter().any(tagged) => None,
                _ => Some(req.to_string()),
            }
        })
        .collect()
}

/// A venv in `target/<name>` with pinned packages of `requirements` (a path from the
/// repository root): those tagged with one of `tags` (see `pinned_lines`), or all of them.
/// It installs only what the venv lacks, so that a command installs what it needs and a later
/// one adds its own (the study: numpy and matplotlib; the tests: everything). What is installed
/// is kept beside the venv; returns its bin folder.
pub fn pinned_venv(
    name: &str,
    requirements: &str,
    what: &str,
    tags: Option<&[&str]>,
) -> Result<PathBuf> {
    let venv = target_dir().join(name);
    let bin = venv.join("bin");
    let req_path = root().join(requirements);
    let req = std::fs::read_to_string(&req_path)
        .map_err(|e| format!("cannot read {}: {e}", req_path.display()))?;
    let wanted = pinned_lines(&req, tags);
    let stamp = venv.join("requirements.installed");
    let have: Vec<String> = if bin.join("python").is_file() {
        std::fs::read_to_string(&stamp)
            .map(|t| t.lines().map(str::to_string).collect())
            .unwrap_or_default()
    } else {
        Vec::new()
    };
    let missing: Vec<&String> = wanted.iter().filter(|l| !have.contains(l)).collect();
    if missing.is_empty() {
        return Ok(bin);
    }
    if !bin.join("python").is_file() {
        let py = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
        run(Command::new(&py).args(["-m", "venv"]).arg(&venv))
            .map_err(|e| format!("{e}: a Python 3 with venv is needed (Debian: python3-venv)"))?;
    }
    eprintln!(
        "installing {what} into {} ({} packages)",
        venv.display(),
        missing.len()
    );
    // The whole selection, not only what is missing: pip keeps what is installed and resolves
    // the new pins together with the old ones.
    run(Command::new(bin.join("python"))
        .args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
        ])
        .args(&wanted))?;
    let mut all = have;
    all.extend(missing.into_iter().cloned());
    std::fs::write(&stamp, all.join("\n") + "\n").map_err(|e| e.to_string())?;
    Ok(bin)
}

#[cfg(test)]
mod tests {
    use super::pinned_lines;

    #[test]
    fn pinned_lines_pick_the_tagged_ones() {
        let text = "# a comment\nnumpy==2.4.6  # [plots, dask]\nscipy==1.17.1\n\nruff==0.17.5 # [lint]\nx==1 # not [a tag\n";
        assert_eq!(
            pinned_lines(text, None),
            ["numpy==2.4.6", "scipy==1.17.1", "ruff==0.17.5", "x==1"]
        );
        assert_eq!(pinned_lines(text, Some(&["dask"])), ["numpy==2.4.6"]);
        assert_eq!(
            pinned_lines(text, Some(&["lint", "plots"])),
            ["numpy==2.4.6", "ruff==0.17.5"]
        );
        assert!(pinned_lines(text, Some(&["tests"])).is_empty());
    }
}
