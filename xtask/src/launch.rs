//! Thin launchers of the product: `cargo xtask study|run|bridge|montecarlo|modes` build what the
//! command needs and run the `timbertruck` command with it (and, for the Python studies and the
//! plots, the pinned venv with the `timbertruck` package installed). The study and `run` are the
//! library's own functions, which xtask links: they run in this process, and need no command.
//!
//! What a command needs and no more, so that a first `cargo xtask study` on a fresh clone is a
//! few minutes: this machine's library (and command), linked the ordinary way (the portable
//! linux64 and the win64 builds are the release's: `cargo xtask fmu` and `dist`), and the venv's
//! packages tagged for the command in tests/python/requirements.txt. The library, the command and
//! the venv are built side by side. A Monte Carlo on a cluster by address gets the release's FMUs
//! and the portable command instead: those bytes go to other machines' workers.

use std::path::PathBuf;
use std::process::Command;

use crate::fmu;
use crate::testcmd::venv_python;
use crate::util::{run, Result};

/// The requirement tags (tests/python/requirements.txt) of a command.
fn needs(command: &str) -> &'static [&'static str] {
    match command {
        "study" | "run" => &["study"],
        "bridge" => &["bridge"],
        "montecarlo" => &["montecarlo"],
        _ => &["modes"],
    }
}

/// `timbertruck <command> args` with the FMU(s) passed, unless the user gave their own.
pub fn cmd(command: &str, args: &[String]) -> Result {
    let help = args.iter().any(|a| a == "--help" || a == "-h");
    let value = |flag: &str| {
        args.iter().enumerate().find_map(|(i, a)| {
            if a == flag {
                args.get(i + 1).cloned()
            } else {
                a.strip_prefix(&format!("{flag}=")).map(str::to_string)
            }
        })
    };
    let given = |flag: &str| {
        args.iter()
            .any(|a| a == flag || a.starts_with(&format!("{flag}=")))
    };
    // a cluster by address: its workers may be other machines
    let remote = command == "montecarlo"
        && value("--scheduler").is_some_and(|s| s != "local" && s != "serial");
    let with_fmus = !help && command != "modes";
    let library = if with_fmus && !remote {
        Some(fmu::start_host_library()?)
    } else {
        None
    };
    let tags = needs(command);
    let venv = std::thread::spawn(move || venv_python(Some(tags)));
    // The study and the single run are the library's own (xtask links it with its `sim`
    // feature): they run in this process on this machine's FMU and need no command built.
    let in_process = matches!(command, "study" | "run");
    let cli = if in_process {
        Ok(PathBuf::new())
    } else if remote {
        crate::portable::cli()
    } else {
        crate::portable::host_cli()
    };
    let python = venv
        .join()
        .map_err(|_| "the venv's set-up panicked".to_string())?;
    let (cli, python) = match (cli, python) {
        (Ok(c), Ok(p)) => (c, p),
        (c, p) => {
            if let Some(mut l) = library {
                l.wait().ok();
            }
            return Err(c.err().or(p.err()).expect("one failed"));
        }
    };
    if in_process && help {
        // The options passed here (--fmu, --python) are left out of the help.
        let text = if command == "study" {
            timbertruck::study::HELP
        } else {
            timbertruck::study::run::HELP
        }
        .replace(
            &format!("timbertruck {command} [--fmu TimberTruck.fmu]"),
            &format!("cargo xtask {command}"),
        );
        for line in text.lines().filter(|l| {
            !l.trim_start().starts_with("--fmu") && !l.trim_start().starts_with("--python")
        }) {
            println!("{line}");
        }
        return Ok(());
    }
    let mut c = Command::new(&cli);
    // The Python studies' --help names this command and not the options passed here.
    c.arg(command)
        .env("TIMBERTRUCK_PYTHON", &python)
        .env("TIMBERTRUCK_PROG", format!("cargo xtask {command}"));
    if matches!(command, "bridge" | "montecarlo") {
        c.env("TIMBERTRUCK_PASSED", "--fmu,--bridge-fmu");
    }
    if help {
        return run(c.args(args));
    }
    if command == "modes" {
        // the user's model in, a modes file out: no FMU needed
        return run(c.args(args));
    }
    let (truck, bridge) = match library {
        Some(l) => fmu::host_fmus(l)?,
        None => (fmu::build(false)?, fmu::bridge_fmu_path()),
    };
    let fmu_given = given("--fmu");
    let with_fmu = |mut a: Vec<String>| {
        if !fmu_given {
            a.extend(["--fmu".to_string(), truck.display().to_string()]);
        }
        a.extend(args.iter().cloned());
        a
    };
    match command {
        "study" => {
            let a = with_fmu(vec!["--python".into(), python.display().to_string()]);
            timbertruck::study::cmd(&a)
        }
        "run" => timbertruck::study::run::cmd(&with_fmu(Vec::new())),
        _ => {
            if !fmu_given {
                c.arg("--fmu").arg(&truck);
            }
            if !given("--bridge-fmu") {
                c.arg("--bridge-fmu").arg(bridge);
            }
            run(c.args(args))
        }
    }
}

/// The `timbertruck` command the tests run: the release's (`cargo build --features sim`,
/// portable on Linux x86-64).
pub fn cli_path() -> Result<PathBuf> {
    crate::portable::cli()
}

#[cfg(test)]
mod tests {
    use super::needs;
    use crate::util::{pinned_lines, root};

    /// Every command's packages are pinned lines of the tests' requirements, and the study's are
    /// only what it imports (numpy, matplotlib and what matplotlib's pins need).
    #[test]
    fn each_command_installs_its_own_pins() {
        let text = std::fs::read_to_string(root().join("tests/python/requirements.txt")).unwrap();
        let names = |tags: &[&str]| -> Vec<String> {
            pinned_lines(&text, Some(tags))
                .iter()
                .map(|l| l.split("==").next().unwrap().to_string())
                .collect()
        };
        assert_eq!(names(needs("study")), ["numpy", "matplotlib", "packaging"]);
        assert!(names(needs("bridge")).contains(&"fmpy".to_string()));
        for pkg in ["dask", "distributed", "cloudpickle", "fmpy", "matplotlib"] {
            assert!(
                names(needs("montecarlo")).contains(&pkg.to_string()),
                "{pkg}"
            );
        }
        assert!(names(needs("modes")).contains(&"openseespy".to_string()));
        assert_eq!(names(&["base"]), ["setuptools"]);
        assert_eq!(names(&["lint"]), ["ruff"]);
        let all = pinned_lines(&text, None);
        // the tests' own tools are in no command's selection
        assert!(all.iter().all(|l| l.contains("==")), "{all:?}");
        for tool in ["pytest", "pytest-xdist", "scipy", "auditwheel"] {
            assert!(
                all.iter().any(|l| l.starts_with(&format!("{tool}=="))),
                "{tool}"
            );
            for c in ["study", "bridge", "montecarlo", "modes"] {
                assert!(!names(needs(c)).contains(&tool.to_string()), "{c}: {tool}");
            }
        }
    }
}
