//! `cargo xtask fmu`: build the cdylib, write modelDescription.xml, zip the .fmu.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use timbertruck::fmi2::description::{model_description_xml, MODEL_IDENTIFIER};
use timbertruck::fmi2::variables::{self, Causality};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::util::{cargo, root, run, target_dir, Result};

pub fn fmu_path() -> PathBuf {
    target_dir().join("fmu").join(format!("{MODEL_IDENTIFIER}.fmu"))
}

/// Writes modelDescription/modelDescription.xml if it differs from the generated text.
pub fn write_model_description() -> Result<String> {
    let xml = model_description_xml();
    let path = root().join("modelDescription").join("modelDescription.xml");
    if fs::read_to_string(&path).ok().as_deref() != Some(xml.as_str()) {
        fs::create_dir_all(path.parent().expect("has a parent")).map_err(|e| e.to_string())?;
        fs::write(&path, &xml).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        eprintln!("updated {}", path.strip_prefix(root()).unwrap_or(&path).display());
    }
    Ok(xml)
}

/// Builds the host binary in release mode and returns its path.
fn build_host_library() -> Result<PathBuf> {
    run(cargo().args(["build", "--release", "--lib", "-p", "timbertruck"]))?;
    let name = format!("{}timbertruck{}", std::env::consts::DLL_PREFIX, std::env::consts::DLL_SUFFIX);
    let lib = target_dir().join("release").join(name);
    if lib.is_file() {
        Ok(lib)
    } else {
        Err(format!("cargo build did not produce {}", lib.display()))
    }
}

fn platform_dir() -> Result<&'static str> {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("linux", "x86_64") | ("linux", "aarch64") => Ok("linux64"),
        ("windows", "x86_64") => Ok("win64"),
        ("macos", _) => Ok("darwin64"),
        (os, arch) => Err(format!("no FMI 2.0 platform folder for {os}/{arch}")),
    }
}

/// The documentation page: the template in fmu-build with the variable table filled in.
pub fn documentation_html() -> Result<String> {
    let path = root().join("fmu-build/documentation/index.html");
    let template = fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let mut rows = String::new();
    for v in variables::table() {
        let causality = match v.causality {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculated parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        let start = v.start.map(|s| s.to_string()).unwrap_or_default();
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.name,
            v.vr,
            causality,
            html_escape(v.unit),
            start,
            html_escape(&v.description)
        ));
    }
    Ok(template
        .replace("<!--VARIABLES-->", &rows)
        .replace("<!--GUID-->", variables::guid())
        .replace("<!--VERSION-->", env!("CARGO_PKG_VERSION")))
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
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
                let rel = p.strip_prefix(dir).expect("below dir").to_string_lossy().replace('\\', "/");
                out.push((rel, p));
            }
        }
    }
    out.sort();
    Ok(out)
}

/// The archive's entries: (name in the archive, bytes, executable).
pub fn archive_entries(binaries: &[(String, PathBuf)]) -> Result<Vec<(String, Vec<u8>, bool)>> {
    let mut entries = vec![("modelDescription.xml".to_string(), write_model_description()?.into_bytes(), false)];
    for (name, path) in binaries {
        let bytes = fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        entries.push((name.clone(), bytes, true));
    }
    entries.push(("documentation/index.html".into(), documentation_html()?.into_bytes(), false));
    let extra = root().join("fmu-build");
    for (rel, path) in files_under(&extra)? {
        // The template is filled in above; the folder README is for developers.
        if rel == "documentation/index.html" || rel == "README.md" {
            continue;
        }
        entries.push((rel, fs::read(&path).map_err(|e| e.to_string())?, false));
    }
    entries.sort_by(|a, b| a.0.cmp(&b.0));
    Ok(entries)
}

/// Writes a reproducible zip: sorted entries, fixed time stamps and permissions.
pub fn write_zip(entries: &[(String, Vec<u8>, bool)], out: &Path) -> Result {
    fs::create_dir_all(out.parent().expect("has a parent")).map_err(|e| e.to_string())?;
    let tmp = out.with_extension("fmu.partial");
    let file = fs::File::create(&tmp).map_err(|e| format!("cannot create {}: {e}", tmp.display()))?;
    let mut zip = ZipWriter::new(file);
    for (name, bytes, exec) in entries {
        let opts = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Deflated)
            .last_modified_time(DateTime::default())
            .unix_permissions(if *exec { 0o755 } else { 0o644 });
        zip.start_file(name.as_str(), opts).map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    fs::rename(&tmp, out).map_err(|e| e.to_string())?;
    Ok(())
}

/// Builds the FMU for this host and returns its path.
pub fn build() -> Result<PathBuf> {
    let lib = build_host_library()?;
    let bin = format!("binaries/{}/{MODEL_IDENTIFIER}{}", platform_dir()?, std::env::consts::DLL_SUFFIX);
    let entries = archive_entries(&[(bin.clone(), lib)])?;
    let out = fmu_path();
    write_zip(&entries, &out)?;
    let size = fs::metadata(&out).map(|m| m.len()).unwrap_or(0);
    eprintln!("wrote {} ({} kB): {} entries, binary {bin}", out.display(), size / 1024, entries.len());
    Ok(out)
}

pub fn cmd(args: &[String]) -> Result {
    if let Some(a) = args.first() {
        return Err(format!("cargo xtask fmu takes no arguments yet (got {a})"));
    }
    build().map(|_| ())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn archive_is_reproducible() {
        let dir = std::env::temp_dir().join(format!("tt-zip-{}", std::process::id()));
        fs::create_dir_all(&dir).unwrap();
        let fake_bin = dir.join("lib.so");
        fs::write(&fake_bin, b"\x7fELF not really").unwrap();
        let entries = archive_entries(&[("binaries/linux64/TimberTruck.so".into(), fake_bin)]).unwrap();
        let (a, b) = (dir.join("a.fmu"), dir.join("b.fmu"));
        write_zip(&entries, &a).unwrap();
        std::thread::sleep(std::time::Duration::from_millis(1100));
        write_zip(&archive_entries(&[("binaries/linux64/TimberTruck.so".into(), dir.join("lib.so"))]).unwrap(), &b).unwrap();
        assert_eq!(fs::read(&a).unwrap(), fs::read(&b).unwrap());
        let names: Vec<_> = entries.iter().map(|e| e.0.as_str()).collect();
        assert!(names.contains(&"modelDescription.xml") && names.contains(&"documentation/index.html"));
        fs::remove_dir_all(&dir).ok();
    }
}
