//! Portable linux64 binaries. Linked on this machine, a binary asks for the symbol versions of
//! this machine's glibc (2.35+: `hypot`, `pthread_key_create`, `stat64`, `exp`…), and then does
//! not load on RHEL 8/9, SLES 15, Ubuntu 20.04 or Debian 11 — the systems MATLAB/Simulink
//! supports and most clusters run. cargo-zigbuild links against glibc 2.17 instead
//! (manylinux2014: RHEL/CentOS 7 and everything newer), with zig as the linker; the tools are
//! pinned in `xtask/zig-requirements.txt` and installed from PyPI into `target/zig-venv`.

use std::ffi::OsString;
use std::path::PathBuf;
use std::process::Command;

use crate::util::{cargo, pinned_venv, root, run, target_dir, Result};

/// The oldest glibc the linux64 binaries load with.
pub const GLIBC: &str = "2.17";
/// The Rust target of the linux64 binaries.
pub const LINUX_TARGET: &str = "x86_64-unknown-linux-gnu";

/// Whether this host builds the portable linux64 binaries (Linux x86-64).
pub fn applies() -> bool {
    std::env::consts::OS == "linux" && std::env::consts::ARCH == "x86_64"
}

/// The bin folder of the venv with zig and cargo-zigbuild.
fn tools() -> Result<PathBuf> {
    let bin = pinned_venv(
        "zig-venv",
        "xtask/zig-requirements.txt",
        &format!("zig and cargo-zigbuild (the glibc {GLIBC} linker of the linux64 binaries)"),
        None,
    )?;
    if bin.join("cargo-zigbuild").is_file() {
        Ok(bin)
    } else {
        Err(format!(
            "{} has no cargo-zigbuild: remove target/zig-venv and run again",
            bin.display()
        ))
    }
}

/// `cargo zigbuild` for `LINUX_TARGET` at glibc `GLIBC`: a cargo command with the tools first
/// on PATH (cargo finds its `cargo-zigbuild` subcommand there, and that finds zig as the
/// venv's `python -m ziglang`).
pub fn zigbuild() -> Result<Command> {
    let bin = tools()?;
    let mut path = OsString::from(bin.as_os_str());
    if let Some(p) = std::env::var_os("PATH") {
        path.push(":");
        path.push(p);
    }
    let mut cmd = cargo();
    // Run from the tools' own folder: zig reports its library folder relative to the current
    // directory when that lies inside the working directory (here: target/zig-venv below the
    // repository), and a build script in another directory (bindgen's, for the master) then
    // cannot find zig's C headers (`stddef.h`).
    cmd.current_dir(&bin)
        .env("PATH", path)
        .args(["zigbuild", "--manifest-path"])
        .arg(root().join("Cargo.toml"));
    cmd.args(["--target", &format!("{LINUX_TARGET}.{GLIBC}")]);
    Ok(cmd)
}

/// The cargo arguments of the `timbertruck` command's build (then the target folder): in the
/// `command` profile (Cargo.toml), the shipped one as the one built for this machine.
pub const CLI_ARGS: [&str; 9] = [
    "--profile",
    CLI_PROFILE,
    "-p",
    "timbertruck",
    "--bin",
    "timbertruck",
    "--features",
    "sim",
    "--target-dir",
];

/// The command's cargo profile, and so the folder its build lands in.
pub const CLI_PROFILE: &str = "command";

/// The `timbertruck` command (the co-simulation master, the study), built portable on Linux
/// x86-64, as the release ships it (and the Monte Carlo to a cluster's workers); elsewhere a
/// plain release build.
pub fn cli() -> Result<PathBuf> {
    if !applies() {
        return host_cli();
    }
    let dir = target_dir().join("cli");
    run(zigbuild()?.args(CLI_ARGS).arg(&dir))?;
    found(dir.join(LINUX_TARGET).join(CLI_PROFILE).join("timbertruck"))
}

/// The `timbertruck` command linked the ordinary way, for this machine only: what the product's
/// commands run from the repository (no zig to install, nothing to cross-link).
pub fn host_cli() -> Result<PathBuf> {
    let dir = target_dir().join("cli");
    run(cargo().arg("build").args(CLI_ARGS).arg(&dir))?;
    found(dir.join(CLI_PROFILE).join(if cfg!(windows) {
        "timbertruck.exe"
    } else {
        "timbertruck"
    }))
}

fn found(exe: PathBuf) -> Result<PathBuf> {
    if exe.is_file() {
        Ok(exe)
    } else {
        Err(format!("the build did not produce {}", exe.display()))
    }
}
