//! `cargo xtask dist`: the release, in `target/dist/`.
//!
//! - `timbertruck-VERSION-x86_64-linux.tar.gz` and `timbertruck-VERSION-x86_64-windows.zip`:
//!   one folder each with the `timbertruck` command of that platform and, beside it, the four
//!   FMUs (`TimberTruck.fmu`, `Bridge.fmu`, `fmi3/…`: each archive carries both platforms'
//!   binaries), README, CHANGELOG, the licences and the three-span bridge example;
//! - the wheels `timbertruck-VERSION-py3-none-manylinux2014_x86_64.whl` and
//!   `…-py3-none-win_amd64.whl`: the Python package with the same command and FMUs in
//!   `timbertruck/_bundle/`, laid out as in the archive;
//! - `SHA256SUMS`.
//!
//! The wheels are built by setuptools (pinned in `xtask/dist-requirements.txt`) from a copy of
//! `python/` with the bundle added; `python/setup.py` gives them the platform tag. Not
//! maturin's `bin` bindings: maturin builds the command itself, a second build of the same
//! binary with another linker set-up, and cannot carry the FMUs (the cdylib inside a zip with
//! its descriptions); here the wheel carries the very bytes of the archives.
//!
//! Building twice gives the same bytes: fixed time stamps, modes and order in every archive
//! (SOURCE_DATE_EPOCH for setuptools), and binaries that carry no time stamp.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use sha2::{Digest, Sha256};

use crate::fmu::{self, WINDOWS_TARGET};
use crate::util::{cargo, pinned_venv, root, run, target_dir, Result};

/// The product's version (Cargo.toml's).
pub fn version() -> &'static str {
    timbertruck::master::bundle::VERSION
}

/// 1980-01-01 00:00:00 UTC: the earliest time a zip entry can carry, used for every entry of
/// every archive (and by setuptools for the wheels, as SOURCE_DATE_EPOCH).
const EPOCH: u64 = 315_532_800;

pub fn dist_dir() -> PathBuf {
    target_dir().join("dist")
}

/// A file of an archive: its path inside the archive's folder, its bytes, executable or not.
struct Entry {
    name: String,
    bytes: Vec<u8>,
    exec: bool,
}

fn read(path: &Path) -> Result<Vec<u8>> {
    fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))
}

/// One platform of the release.
struct Platform {
    /// In the archive's name: x86_64-linux, x86_64-windows.
    name: &'static str,
    /// The wheel's platform tag.
    wheel_tag: &'static str,
    command: &'static str,
}

const LINUX: Platform = Platform {
    name: "x86_64-linux",
    wheel_tag: "manylinux2014_x86_64",
    command: "timbertruck",
};
const WINDOWS: Platform = Platform {
    name: "x86_64-windows",
    wheel_tag: "win_amd64",
    command: "timbertruck.exe",
};

/// The `timbertruck` command for Windows (mingw-w64, as the FMU's DLL; no time stamp, see
/// .cargo/config.toml).
fn windows_command() -> Result<PathBuf> {
    let dir = target_dir().join("cli");
    run(cargo()
        .args(["build", "--target", WINDOWS_TARGET])
        .args(crate::portable::CLI_ARGS)
        .arg(&dir))?;
    let exe = dir
        .join(WINDOWS_TARGET)
        .join(crate::portable::CLI_PROFILE)
        .join("timbertruck.exe");
    if exe.is_file() {
        Ok(exe)
    } else {
        Err(format!("the build did not produce {}", exe.display()))
    }
}

/// The files that each platform's archive and wheel bundle beside the command: the four FMUs.
fn fmus() -> Result<Vec<Entry>> {
    let mut out = Vec::new();
    for (name, path) in [
        ("TimberTruck.fmu", fmu::fmu_path()),
        ("Bridge.fmu", fmu::bridge_fmu_path()),
        ("fmi3/TimberTruck.fmu", fmu::fmi3_path("TimberTruck")),
        ("fmi3/Bridge.fmu", fmu::fmi3_path("Bridge")),
    ] {
        out.push(Entry {
            name: name.into(),
            bytes: read(&path)?,
            exec: false,
        });
    }
    Ok(out)
}

/// The archive's folder: the command, the FMUs, the documents and the example.
fn archive_entries(command: &Path, platform: &Platform) -> Result<Vec<Entry>> {
    let mut entries = vec![Entry {
        name: platform.command.into(),
        bytes: read(command)?,
        exec: true,
    }];
    entries.extend(fmus()?);
    for doc in ["README.md", "CHANGELOG.md", "LICENSE-MIT", "LICENSE-APACHE"] {
        entries.push(Entry {
            name: doc.into(),
            bytes: read(&root().join(doc))?,
            exec: false,
        });
    }
    // the README's OpenSees examples (Your bridge; Load effects and two wheel lines)
    for example in ["three_span_bridge.py", "two_girder_grillage.py"] {
        entries.push(Entry {
            name: format!("examples/{example}"),
            bytes: read(&root().join("python/examples").join(example))?,
            exec: false,
        });
    }
    entries.sort_by(|a, b| a.name.cmp(&b.name));
    Ok(entries)
}

fn tar_gz(folder: &str, entries: &[Entry], out: &Path) -> Result {
    let file =
        fs::File::create(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    // No file name and time 0 in the gzip header: the bytes depend on the contents only.
    let gz = flate2::GzBuilder::new()
        .mtime(0)
        .write(file, flate2::Compression::best());
    let mut tar = tar::Builder::new(gz);
    for e in entries {
        let mut h = tar::Header::new_gnu();
        h.set_size(e.bytes.len() as u64);
        h.set_mode(if e.exec { 0o755 } else { 0o644 });
        h.set_mtime(EPOCH);
        h.set_uid(0);
        h.set_gid(0);
        h.set_entry_type(tar::EntryType::Regular);
        tar.append_data(&mut h, format!("{folder}/{}", e.name), e.bytes.as_slice())
            .map_err(|e| e.to_string())?;
    }
    tar.into_inner()
        .and_then(|gz| gz.finish())
        .map_err(|e| format!("cannot write {}: {e}", out.display()))?
        .flush()
        .map_err(|e| e.to_string())
}

fn zip(folder: &str, entries: &[Entry], out: &Path) -> Result {
    let named: Vec<(String, Vec<u8>, bool)> = entries
        .iter()
        .map(|e| (format!("{folder}/{}", e.name), e.bytes.clone(), e.exec))
        .collect();
    fmu::write_zip(&named, out).map(|_| ())
}

/// Copies `python/` (the package, its pyproject, setup.py and README) into `stage`, without
/// caches and build left-overs, with fixed modes; then the bundle into `timbertruck/_bundle`.
fn stage_package(stage: &Path, command: &Path, platform: &Platform) -> Result {
    if stage.exists() {
        fs::remove_dir_all(stage).map_err(|e| format!("cannot remove {}: {e}", stage.display()))?;
    }
    let src = root().join("python");
    let mut files = vec![
        "pyproject.toml".to_string(),
        "setup.py".into(),
        "README.md".into(),
    ];
    // The package's modules, its subpackages' too (timbertruck/montecarlo/), in sorted order.
    let mut names = Vec::new();
    package_modules(&src, "timbertruck", &mut names)?;
    names.sort();
    files.extend(names);
    let write = |rel: &str, bytes: &[u8], exec: bool| -> Result {
        let to = stage.join(rel);
        fs::create_dir_all(to.parent().expect("has a parent")).map_err(|e| e.to_string())?;
        fs::write(&to, bytes).map_err(|e| format!("cannot write {}: {e}", to.display()))?;
        set_mode(&to, exec)
    };
    for rel in &files {
        write(rel, &read(&src.join(rel))?, false)?;
    }
    // setuptools puts LICEN[CS]E* into the wheel's .dist-info/licenses by default.
    for doc in ["LICENSE-MIT", "LICENSE-APACHE"] {
        write(doc, &read(&root().join(doc))?, false)?;
    }
    write(
        &format!("timbertruck/_bundle/{}", platform.command),
        &read(command)?,
        true,
    )?;
    for e in fmus()? {
        write(&format!("timbertruck/_bundle/{}", e.name), &e.bytes, false)?;
    }
    Ok(())
}

/// The `.py` files under `src/rel`, as paths relative to `src` with `/`; caches and the bundle
/// are not the package's sources.
fn package_modules(src: &Path, rel: &str, out: &mut Vec<String>) -> Result {
    let dir = src.join(rel);
    for e in fs::read_dir(&dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))? {
        let e = e.map_err(|e| e.to_string())?;
        let name = e.file_name().to_string_lossy().into_owned();
        let path = format!("{rel}/{name}");
        if e.file_type().map_err(|e| e.to_string())?.is_dir() {
            if name != "__pycache__" && name != "_bundle" {
                package_modules(src, &path, out)?;
            }
        } else if name.ends_with(".py") {
            out.push(path);
        }
    }
    Ok(())
}

#[cfg(unix)]
fn set_mode(path: &Path, exec: bool) -> Result {
    use std::os::unix::fs::PermissionsExt;
    fs::set_permissions(
        path,
        fs::Permissions::from_mode(if exec { 0o755 } else { 0o644 }),
    )
    .map_err(|e| e.to_string())
}

#[cfg(not(unix))]
fn set_mode(_: &Path, _: bool) -> Result {
    Ok(())
}

/// The wheel of `platform`, built by setuptools in the pinned venv; returns its path.
fn wheel(command: &Path, platform: &Platform) -> Result<PathBuf> {
    let python = pinned_venv(
        "dist-venv",
        "xtask/dist-requirements.txt",
        "the wheel's build tools (setuptools)",
        None,
    )?
    .join("python");
    let stage = target_dir().join("dist-stage").join(platform.name);
    stage_package(&stage, command, platform)?;
    let out = target_dir()
        .join("dist-stage")
        .join(format!("{}-wheel", platform.name));
    if out.exists() {
        fs::remove_dir_all(&out).map_err(|e| e.to_string())?;
    }
    run(Command::new(&python)
        .args([
            "-m",
            "pip",
            "wheel",
            "--quiet",
            "--disable-pip-version-check",
            "--no-deps",
            "--no-build-isolation",
            "--no-cache-dir",
            "-w",
        ])
        .arg(&out)
        .arg(&stage)
        .env("SOURCE_DATE_EPOCH", EPOCH.to_string())
        .env("TIMBERTRUCK_WHEEL_PLATFORM", platform.wheel_tag)
        .env("PYTHONHASHSEED", "0"))?;
    let name = format!(
        "timbertruck-{}-py3-none-{}.whl",
        version(),
        platform.wheel_tag
    );
    let built = out.join(&name);
    if !built.is_file() {
        let found: Vec<_> = fs::read_dir(&out)
            .map(|d| {
                d.filter_map(|e| e.ok())
                    .map(|e| e.file_name().to_string_lossy().into_owned())
                    .collect()
            })
            .unwrap_or_default();
        return Err(format!(
            "setuptools did not write {name} (found: {})",
            found.join(", ")
        ));
    }
    let to = dist_dir().join(&name);
    fs::rename(&built, &to).map_err(|e| e.to_string())?;
    Ok(to)
}

fn sha256_sums(files: &[PathBuf]) -> Result<String> {
    let mut lines: Vec<String> = Vec::new();
    for f in files {
        let digest = Sha256::digest(read(f)?);
        let hex: String = digest.iter().map(|b| format!("{b:02x}")).collect();
        lines.push(format!(
            "{hex}  {}\n",
            f.file_name().expect("a file").to_string_lossy()
        ));
    }
    lines.sort_by(|a, b| a[66..].cmp(&b[66..]));
    Ok(lines.concat())
}

/// Builds the whole release into `target/dist/` and returns the files written.
pub fn build() -> Result<Vec<PathBuf>> {
    // The FMUs' libraries (target/lib) and the two commands (target/cli) build side by side:
    // each release build ends in a long single-threaded link that leaves the other core free.
    // zig is installed first, so that the two builds do not both install it.
    if crate::portable::applies() {
        crate::portable::zigbuild()?;
    }
    let commands = std::thread::spawn(|| -> Result<(PathBuf, PathBuf)> {
        Ok((crate::portable::cli()?, windows_command()?))
    });
    let fmus = fmu::build(false);
    let commands = commands
        .join()
        .map_err(|_| "the commands' build panicked".to_string())?;
    // The FMUs' error first: it names a missing Windows toolchain.
    fmus?;
    let (linux, windows) = commands?;
    let dir = dist_dir();
    if dir.exists() {
        fs::remove_dir_all(&dir).map_err(|e| format!("cannot remove {}: {e}", dir.display()))?;
    }
    fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let v = version();
    let mut files = Vec::new();
    let folder = |p: &Platform| format!("timbertruck-{v}-{}", p.name);
    let tgz = dir.join(format!("{}.tar.gz", folder(&LINUX)));
    tar_gz(&folder(&LINUX), &archive_entries(&linux, &LINUX)?, &tgz)?;
    files.push(tgz);
    let zipped = dir.join(format!("{}.zip", folder(&WINDOWS)));
    zip(
        &folder(&WINDOWS),
        &archive_entries(&windows, &WINDOWS)?,
        &zipped,
    )?;
    files.push(zipped);
    files.push(wheel(&linux, &LINUX)?);
    files.push(wheel(&windows, &WINDOWS)?);
    fs::write(dir.join("SHA256SUMS"), sha256_sums(&files)?).map_err(|e| e.to_string())?;
    for f in &files {
        let size = fs::metadata(f).map(|m| m.len()).unwrap_or(0);
        eprintln!("wrote {} ({} kB)", f.display(), size / 1024);
    }
    eprintln!("wrote {}", dir.join("SHA256SUMS").display());
    files.push(dir.join("SHA256SUMS"));
    Ok(files)
}

pub fn cmd(args: &[String]) -> Result {
    if let Some(a) = args.first() {
        return Err(format!("unknown option {a} (cargo xtask dist takes none)"));
    }
    build().map(|_| ())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_are_sorted_by_file_and_in_sha256sum_format() {
        let dir = std::env::temp_dir().join(format!("tt-sums-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let (b, a) = (dir.join("b.txt"), dir.join("a.txt"));
        fs::write(&b, b"").unwrap();
        fs::write(&a, b"abc").unwrap();
        let text = sha256_sums(&[b, a]).unwrap();
        // FIPS 180-2's examples: SHA-256("abc") and SHA-256("").
        assert_eq!(
            text,
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad  a.txt\n\
             e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855  b.txt\n"
        );
        fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn tar_gz_is_reproducible() {
        let dir = std::env::temp_dir().join(format!("tt-tgz-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let entries = || {
            vec![
                Entry {
                    name: "a".into(),
                    bytes: b"x".to_vec(),
                    exec: true,
                },
                Entry {
                    name: "d/b".into(),
                    bytes: b"yz".to_vec(),
                    exec: false,
                },
            ]
        };
        let (p, q) = (dir.join("p.tar.gz"), dir.join("q.tar.gz"));
        tar_gz("top", &entries(), &p).unwrap();
        std::thread::sleep(std::time::Duration::from_millis(1100));
        tar_gz("top", &entries(), &q).unwrap();
        assert_eq!(fs::read(&p).unwrap(), fs::read(&q).unwrap());
        fs::remove_dir_all(&dir).ok();
    }
}
