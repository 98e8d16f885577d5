//! `cargo xtask fmu`: build the cdylib once, write both model descriptions, zip
//! TimberTruck.fmu and Bridge.fmu (the same binary under each FMU's model identifier: its
//! fmi2Instantiate picks the model by GUID).

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use timbertruck::fmi::model::ModelInfo;
use timbertruck::truck::fmu::variables::MODEL_IDENTIFIER;
use timbertruck::{bridge, truck::fmu};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::portable;
use crate::util::{cargo, root, run, target_dir, Result};

pub fn fmu_path() -> PathBuf {
    target_dir()
        .join("fmu")
        .join(format!("{MODEL_IDENTIFIER}.fmu"))
}

pub fn bridge_fmu_path() -> PathBuf {
    target_dir()
        .join("fmu")
        .join(format!("{}.fmu", bridge::variables::MODEL_IDENTIFIER))
}

/// One FMU of the library: its description, where its XML is checked in, its documentation
/// template, and the folder of fmu-build it takes extra files from.
struct Product {
    info: &'static ModelInfo,
    xml: fn() -> String,
    /// FMI 3.0's description, checked in under modelDescription/fmi3/ with the same name.
    xml3: fn() -> String,
    checked_in: &'static str,
    doc_template: &'static str,
    extra: Option<&'static str>,
}

fn truck() -> Product {
    Product {
        info: fmu::variables::info(),
        xml: fmu::model_description_xml,
        xml3: fmu::model_description_xml3,
        checked_in: "modelDescription.xml",
        doc_template: "documentation/index.html",
        extra: Some(""),
    }
}

fn bridge_product() -> Product {
    Product {
        info: bridge::variables::info(),
        xml: bridge::model_description_xml,
        xml3: bridge::model_description_xml3,
        checked_in: "Bridge.xml",
        doc_template: "bridge/index.html",
        extra: None,
    }
}

/// The Python package's version module: Cargo.toml's version, which the wheel's metadata
/// takes (python/pyproject.toml reads it) and `timbertruck.__version__` gives.
pub fn python_version_module() -> String {
    format!(
        "\"\"\"The product's version: Cargo.toml's, written here by `cargo xtask md` (do not edit).\"\"\"\n\n__version__ = \"{}\"\n",
        timbertruck::master::bundle::VERSION
    )
}

/// Where [`python_version_module`] is checked in.
pub fn python_version_path() -> PathBuf {
    root().join("python/timbertruck/_version.py")
}

/// Writes modelDescription/{modelDescription,Bridge}.xml and modelDescription/fmi3/ where they
/// differ from the generated text, and the Python package's version module; returns the
/// truck's FMI 2.0 description.
pub fn write_model_description() -> Result<String> {
    let (path, text) = (python_version_path(), python_version_module());
    if fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
        fs::write(&path, &text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        eprintln!(
            "updated {}",
            path.strip_prefix(root()).unwrap_or(&path).display()
        );
    }
    let mut first = None;
    for p in [truck(), bridge_product()] {
        let xml = write_checked_in(&p, Standard::Fmi2)?;
        write_checked_in(&p, Standard::Fmi3)?;
        first.get_or_insert(xml);
    }
    Ok(first.expect("two products"))
}

/// What an FMI 3.0 archive's documentation page says first: where it differs from the FMI 2.0
/// archive the rest of the page describes.
const FMI3_NOTE: &str = r#"<body>
<div style="border:1px solid #888;padding:0.5em 1em;margin-bottom:1em">
<p><b>This archive is FMI 3.0</b> (Co-Simulation and Model Exchange): the same model and the same
binary code as the FMI 2.0 archive this page describes, with the same variables (names, value
references, units, meaning; Real is Float64, Integer is Int32). Where FMI 3.0 differs:</p>
<ul>
<li>the experiment (tolerance, start, stop) is given to <code>fmi3EnterInitializationMode</code>;</li>
<li>the independent variable <code>time</code> and the event indicators (the truck's
<code>contact_event1..4</code>) are Float64 variables, with value references after the table's;
they can be read, not set;</li>
<li>Co-Simulation: lift-off and landing are handled inside <code>fmi3DoStep</code>, which never
returns early; instantiated with <code>eventModeUsed</code>, a step that met one sets
<code>eventHandlingNeeded</code>, and the Event Mode that follows has nothing left to update
(<code>hasEventMode</code>); there are no input derivatives (FMI 3.0 has none): inputs are held
over a step;</li>
<li>directional and adjoint derivatives, FMU states and their serialization as in FMI 2.0; no
clocks, Scheduled Execution or Configuration Mode.</li>
</ul>
</div>"#;

/// The FMI standard of an archive.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

fn write_checked_in(p: &Product, standard: Standard) -> Result<String> {
    let (xml, dir) = match standard {
        Standard::Fmi2 => ((p.xml)(), root().join("modelDescription")),
        Standard::Fmi3 => ((p.xml3)(), root().join("modelDescription").join("fmi3")),
    };
    let path = dir.join(p.checked_in);
    if fs::read_to_string(&path).ok().as_deref() != Some(xml.as_str()) {
        fs::create_dir_all(path.parent().expect("has a parent")).map_err(|e| e.to_string())?;
        fs::write(&path, &xml).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        eprintln!(
            "updated {}",
            path.strip_prefix(root()).unwrap_or(&path).display()
        );
    }
    Ok(xml)
}

/// The Windows target of the FMU's win64 binary (mingw-w64; no runtime DLLs beyond Windows').
pub const WINDOWS_TARGET: &str = "x86_64-pc-windows-gnu";

fn lib_file(dir: &Path, os: &str) -> PathBuf {
    match os {
        "windows" => dir.join("timbertruck.dll"),
        "macos" => dir.join("libtimbertruck.dylib"),
        _ => dir.join("libtimbertruck.so"),
    }
}

/// Where the FMU's library is built: a target directory of its own. Built in the workspace's
/// target directory, the cdylib+rlib build of the library and the rlib that xtask links share
/// output files with different fingerprints, and each `cargo xtask` rebuilt the other (a
/// minute every time).
fn lib_target_dir() -> PathBuf {
    target_dir().join("lib")
}

/// Builds the release library for `target` (None: this host; on Linux x86-64 linked against
/// glibc 2.17, see `portable`) and returns its path.
fn build_library(target: Option<&str>) -> Result<PathBuf> {
    let mut cmd = library_build(target, target.is_none() && portable::applies())?;
    run(&mut cmd)?;
    library_output(target, target.is_none() && portable::applies())
}

/// The cargo command that builds the release library for `target` (None: this host, linked
/// against glibc 2.17 if `portable`).
fn library_build(target: Option<&str>, portable: bool) -> Result<std::process::Command> {
    let mut cmd = if portable {
        portable::zigbuild()?
    } else {
        cargo()
    };
    if !portable {
        cmd.arg("build");
    }
    cmd.args(["--release", "--lib", "-p", "timbertruck", "--target-dir"])
        .arg(lib_target_dir());
    if let Some(t) = target {
        cmd.args(["--target", t]);
    }
    Ok(cmd)
}

/// Where `library_build` puts the library.
fn library_output(target: Option<&str>, portable: bool) -> Result<PathBuf> {
    let (dir, os) = match target {
        Some(t) => (
            lib_target_dir().join(t).join("release"),
            if t.contains("windows") {
                "windows"
            } else {
                "linux"
            },
        ),
        None if portable => (
            lib_target_dir()
                .join(portable::LINUX_TARGET)
                .join("release"),
            "linux",
        ),
        None => (lib_target_dir().join("release"), std::env::consts::OS),
    };
    let lib = lib_file(&dir, os);
    if lib.is_file() {
        Ok(lib)
    } else {
        Err(format!("cargo build did not produce {}", lib.display()))
    }
}

/// Checks that the win64 cross build can run here, with the fix if not.
fn check_windows_toolchain() -> Result {
    let installed = std::process::Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output();
    if let Ok(out) = &installed {
        if out.status.success()
            && !String::from_utf8_lossy(&out.stdout)
                .lines()
                .any(|l| l.trim() == WINDOWS_TARGET)
        {
            return Err(format!(
                "the Rust target {WINDOWS_TARGET} is not installed, so binaries/win64 cannot be built: run `rustup target add {WINDOWS_TARGET}` (or `bash .ci/setup`), or pass --host-only"
            ));
        }
    }
    let linker = std::process::Command::new("x86_64-w64-mingw32-gcc")
        .arg("--version")
        .output();
    if !linker.map(|o| o.status.success()).unwrap_or(false) {
        return Err("the mingw-w64 linker x86_64-w64-mingw32-gcc is missing, so binaries/win64 cannot be built: install Debian's gcc-mingw-w64-x86-64 (or run `bash .ci/setup`), or pass --host-only".into());
    }
    Ok(())
}

fn host_platform_dir() -> Result<&'static str> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") | ("linux", "aarch64") => Ok("linux64"),
        ("windows", "x86_64") => Ok("win64"),
        ("macos", _) => Ok("darwin64"),
        (os, arch) => Err(format!("no FMI 2.0 platform folder for {os}/{arch}")),
    }
}

/// A documentation page: the template in fmu-build with the variable table filled in.
fn doc_page(p: &Product) -> Result<String> {
    let path = root().join("fmu-build").join(p.doc_template);
    let template =
        fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut rows = String::new();
    for v in &p.info.variables {
        let causality = v.causality.xml();
        let start = v
            .start
            .as_ref()
            .map(|s| html_escape(&s.to_string()))
            .unwrap_or_default();
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(&v.name),
            v.vr,
            causality,
            html_escape(v.unit),
            start,
            html_escape(&v.description)
        ));
    }
    Ok(template
        .replace("<!--VARIABLES-->", &rows)
        .replace("<!--GUID-->", &p.info.guid)
        .replace("<!--VERSION-->", env!("CARGO_PKG_VERSION")))
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// Every file of `dir`, recursively, as (path relative to `dir`, absolute path), sorted.
fn files_under(dir: &Path) -> Result<Vec<(String, PathBuf)>> {
    let mut out = Vec::new();
    if !dir.exists() {
        return Ok(out);
    }
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in fs::read_dir(&d).map_err(|e| format!("cannot list {}: {e}", d.display()))? {
            let p = e.map_err(|e| e.to_string())?.path();
            if p.is_dir() {
                stack.push(p);
            } else {
                let rel = p
                    .strip_prefix(dir)
                    .expect("below dir")
                    .to_string_lossy()
                    .replace('\\', "/");
                out.push((rel, p));
            }
        }
    }
    out.sort();
    Ok(out)
}

/// The truck archive's entries: (name in the archive, bytes, executable).
#[cfg(test)]
pub fn archive_entries(binaries: &[(String, PathBuf)]) -> Result<Vec<(String, Vec<u8>, bool)>> {
    product_entries(&truck(), Standard::Fmi2, binaries)
}

/// An archive's entries; `binaries` are (platform folder, file), named here by the product's
/// model identifier.
fn product_entries(
    p: &Product,
    standard: Standard,
    binaries: &[(String, PathBuf)],
) -> Result<Vec<(String, Vec<u8>, bool)>> {
    let mut entries = vec![(
        "modelDescription.xml".to_string(),
        write_checked_in(p, standard)?.into_bytes(),
        false,
    )];
    for (name, path) in binaries {
        let bytes = fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        entries.push((
            name.replace(MODEL_IDENTIFIER, p.info.model_identifier),
            bytes,
            true,
        ));
    }
    let mut page = doc_page(p)?;
    if standard == Standard::Fmi3 {
        page = page.replacen("<body>", FMI3_NOTE, 1);
    }
    entries.push(("documentation/index.html".into(), page.into_bytes(), false));
    if let Some(sub) = p.extra {
        for (rel, path) in files_under(&root().join("fmu-build").join(sub))? {
            // The template is filled in above; the folder README is for developers; bridge/
            // is the other FMU's.
            if rel == "documentation/index.html" || rel == "README.md" || rel.starts_with("bridge/")
            {
                continue;
            }
            entries.push((rel, fs::read(&path).map_err(|e| e.to_string())?, false));
        }
    }
    entries.sort_by(|a, b| a.0.cmp(&b.0));
    Ok(entries)
}

/// Writes a reproducible zip: sorted entries, fixed time stamps and permissions.
/// Returns whether it wrote the archive (false: the one there has these entries).
pub fn write_zip(entries: &[(String, Vec<u8>, bool)], out: &Path) -> Result<bool> {
    fs::create_dir_all(out.parent().expect("has a parent")).map_err(|e| e.to_string())?;
    // The same entries give the same bytes: an archive whose entries did not change is not
    // compressed again (its entries' digest is kept beside it).
    let digest = {
        use sha2::{Digest, Sha256};
        let mut h = Sha256::new();
        for (name, bytes, exec) in entries {
            h.update((name.len() as u64).to_le_bytes());
            h.update(name.as_bytes());
            h.update((bytes.len() as u64).to_le_bytes());
            h.update(bytes);
            h.update([*exec as u8]);
        }
        h.finalize()
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect::<String>()
    };
    // (kept apart, so that the archive's folder holds only what is shipped)
    let stamp = target_dir()
        .join("zip-entries")
        .join(out.to_string_lossy().replace(['/', '\\', ':'], "_"));
    fs::create_dir_all(stamp.parent().expect("has a parent")).map_err(|e| e.to_string())?;
    // the digest and the archive's length: an archive changed by hand is written again
    let recorded = |len: u64| format!("{digest} {len}");
    if let (Ok(m), Ok(text)) = (fs::metadata(out), fs::read_to_string(&stamp)) {
        if text == recorded(m.len()) {
            return Ok(false);
        }
    }
    fs::remove_file(&stamp).ok();
    let tmp = out.with_extension("fmu.partial");
    let file =
        fs::File::create(&tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
    let mut zip = ZipWriter::new(file);
    for (name, bytes, exec) in entries {
        let opts = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default())
            .unix_permissions(if *exec { 0o755 } else { 0o644 });
        zip.start_file(name.as_str(), opts)
            .map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    fs::rename(&tmp, out).map_err(|e| e.to_string())?;
    let len = fs::metadata(out).map_err(|e| e.to_string())?.len();
    fs::write(&stamp, recorded(len)).map_err(|e| e.to_string())?;
    Ok(true)
}

/// The FMI 3.0 archive of an FMU: `target/fmu/fmi3/NAME.fmu`.
pub fn fmi3_path(model_identifier: &str) -> PathBuf {
    target_dir()
        .join("fmu")
        .join("fmi3")
        .join(format!("{model_identifier}.fmu"))
}

/// FMI 3.0's name of an FMI 2.0 platform folder.
fn fmi3_platform(dir: &str) -> &'static str {
    match dir {
        "linux64" => "x86_64-linux",
        "win64" => "x86_64-windows",
        "darwin64" => "x86_64-darwin",
        _ => "unknown",
    }
}

/// Builds the FMUs and returns the truck's FMI 2.0 path: the host binary and, unless
/// `host_only`, the win64 one, in the FMI 2.0 archives (target/fmu/) and the FMI 3.0 ones
/// (target/fmu/fmi3/, FMI 3.0's platform names). The same binary serves both standards.
pub fn build(host_only: bool) -> Result<PathBuf> {
    let host_dir = host_platform_dir()?;
    let mut libs = vec![(host_dir, std::env::consts::DLL_SUFFIX, build_library(None)?)];
    if !host_only && host_dir != "win64" {
        check_windows_toolchain()?;
        libs.push(("win64", ".dll", build_library(Some(WINDOWS_TARGET))?));
    }
    let binaries = |standard: Standard| -> Vec<(String, PathBuf)> {
        libs.iter()
            .map(|(dir, suffix, path)| {
                let dir = if standard == Standard::Fmi3 {
                    fmi3_platform(dir)
                } else {
                    dir
                };
                (
                    format!("binaries/{dir}/{MODEL_IDENTIFIER}{suffix}"),
                    path.clone(),
                )
            })
            .collect()
    };
    for (p, standard, out) in [
        (truck(), Standard::Fmi2, fmu_path()),
        (bridge_product(), Standard::Fmi2, bridge_fmu_path()),
        (truck(), Standard::Fmi3, fmi3_path(MODEL_IDENTIFIER)),
        (
            bridge_product(),
            Standard::Fmi3,
            fmi3_path(bridge::variables::MODEL_IDENTIFIER),
        ),
    ] {
        write_product(&p, standard, &binaries(standard), &out)?;
    }
    Ok(fmu_path())
}

/// Writes one archive (unless its entries are those of the archive already there) and says so.
fn write_product(
    p: &Product,
    standard: Standard,
    binaries: &[(String, PathBuf)],
    out: &Path,
) -> Result {
    let entries = product_entries(p, standard, binaries)?;
    let written = write_zip(&entries, out)?;
    let size = fs::metadata(out).map(|m| m.len()).unwrap_or(0);
    let names: Vec<&str> = entries
        .iter()
        .filter(|e| e.2)
        .map(|e| e.0.as_str())
        .collect();
    if written {
        eprintln!(
            "wrote {} ({} kB, {} entries) with {}",
            out.display(),
            size / 1024,
            entries.len(),
            names.join(" and ")
        );
    } else {
        eprintln!("{} is up to date", out.display());
    }
    Ok(())
}

/// The FMI 2.0 archives the product's commands run from the repository (`cargo xtask study`,
/// `run`, `bridge`, a local `montecarlo`): this machine's binary only, linked the ordinary way
/// (no zig, no win64: those are for the release, `cargo xtask fmu` and `dist`), in
/// target/fmu/host/. `library` is the host library's cargo build, started by the caller (it
/// runs beside the command's build); this waits for it. Returns the truck's and the bridge's.
pub fn host_fmus(library: std::process::Child) -> Result<(PathBuf, PathBuf)> {
    crate::util::wait(library, "the host library's build")?;
    let lib = library_output(None, false)?;
    let dir = host_platform_dir()?;
    let binaries = vec![(
        format!(
            "binaries/{dir}/{MODEL_IDENTIFIER}{}",
            std::env::consts::DLL_SUFFIX
        ),
        lib,
    )];
    let folder = target_dir().join("fmu").join("host");
    let out = |p: &Product| folder.join(format!("{}.fmu", p.info.model_identifier));
    let (truck, bridge) = (truck(), bridge_product());
    write_product(&truck, Standard::Fmi2, &binaries, &out(&truck))?;
    write_product(&bridge, Standard::Fmi2, &binaries, &out(&bridge))?;
    Ok((out(&truck), out(&bridge)))
}

/// Starts the host library's plain build (see `host_fmus`).
pub fn start_host_library() -> Result<std::process::Child> {
    let mut cmd = library_build(None, false)?;
    cmd.spawn()
        .map_err(|e| format!("cannot start {cmd:?}: {e}"))
}

pub fn cmd(args: &[String]) -> Result {
    let mut host_only = false;
    for a in args {
        match a.as_str() {
            "--host-only" => host_only = true,
            other => {
                return Err(format!(
                    "unknown option {other} (cargo xtask fmu [--host-only])"
                ))
            }
        }
    }
    build(host_only).map(|_| ())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One version: the Python package's (and so the wheel's metadata) is Cargo.toml's.
    #[test]
    fn python_version_module_is_cargo_version() {
        assert_eq!(
            fs::read_to_string(python_version_path()).unwrap(),
            python_version_module(),
            "run `cargo xtask md`"
        );
    }

    #[test]
    fn archive_is_reproducible() {
        let dir = std::env::temp_dir().join(format!("tt-zip-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let fake_bin = dir.join("lib.so");
        fs::write(&fake_bin, b"\x7fELF not really").unwrap();
        let entries =
            archive_entries(&[("binaries/linux64/TimberTruck.so".into(), fake_bin)]).unwrap();
        let (a, b) = (dir.join("a.fmu"), dir.join("b.fmu"));
        write_zip(&entries, &a).unwrap();
        std::thread::sleep(std::time::Duration::from_millis(1100));
        write_zip(
            &archive_entries(&[("binaries/linux64/TimberTruck.so".into(), dir.join("lib.so"))])
                .unwrap(),
            &b,
        )
        .unwrap();
        assert_eq!(fs::read(&a).unwrap(), fs::read(&b).unwrap());
        let names: Vec<_> = entries.iter().map(|e| e.0.as_str()).collect();
        assert!(
            names.contains(&"modelDescription.xml") && names.contains(&"documentation/index.html")
        );
        fs::remove_dir_all(&dir).ok();
    }
}
