//! What ships with the `timbertruck` command. In a release archive and in the wheel the FMUs
//! lie in the command's own folder (`TimberTruck.fmu`, `Bridge.fmu`, and the FMI 3.0 archives
//! in `fmi3/`), so an FMU option the user does not give defaults to the one beside the
//! command. A developer build (`target/cli/…`) has none beside it: there `cargo xtask` passes
//! the FMUs it built, and the error names the option.

use std::path::PathBuf;

/// The truck FMU's file name, as shipped.
pub const TRUCK: &str = "TimberTruck.fmu";
/// The bridge FMU's file name, as shipped.
pub const BRIDGE: &str = "Bridge.fmu";

/// The product's version: Cargo.toml's, the one every artefact carries.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// `file` in the folder of the running command, if it is there.
pub fn beside_command(file: &str) -> Option<PathBuf> {
    let exe = std::env::current_exe().ok()?;
    // A symbolic link to the command (a user's ~/bin/timbertruck) points at the bundle.
    let exe = exe.canonicalize().unwrap_or(exe);
    let path = exe.parent()?.join(file);
    path.is_file().then_some(path)
}

/// The FMU an option names, or the bundled `file`; the error says which option is missing.
pub fn fmu_or_bundled(given: Option<PathBuf>, option: &str, file: &str) -> Result<PathBuf, String> {
    given.or_else(|| beside_command(file)).ok_or_else(|| {
        format!("{option} is required: no {file} beside this command (a release archive and the wheel have it there)")
    })
}
