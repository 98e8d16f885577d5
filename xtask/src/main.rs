//! Project tasks: `cargo xtask <command>`.

mod bench;
mod dist;
mod fmu;
mod launch;
mod lint;
mod portable;
mod testcmd;
mod util;

use std::process::ExitCode;

const USAGE: &str = "usage: cargo xtask <command>
  fmu     build linux64 and win64 binaries and write target/fmu/TimberTruck.fmu and Bridge.fmu
          (--host-only: this platform's binary only)
  dist    the release in target/dist: Linux and Windows archives, wheels, SHA256SUMS
  md      write modelDescription/*.xml (and the Python package's _version.py) from the tables
  test    every test: Rust unit and integration tests, the FMU, the Python (fmpy) tests
  lint    the style gates: cargo fmt --check, clippy -D warnings, ruff check and format --check
  bench   steps per second through the C ABI, against the arithmetic floor (`bench roads`, `bench abi`, `bench cell ROAD SPEED STEP`)
  cli     build the `timbertruck` command and print its path
The product, built and run with the FMUs (`timbertruck <command> --help` lists the options):
  study   the report's load × speed × road sweep through the FMU
  run     default simulation through the FMU (full load, 20 m/s, the report's bump)
  bridge  the truck coupled with a bridge FMU: midspan dynamic amplification
  montecarlo  ISO road realisations × speeds × loads × spans on Dask: DLC, peak loads, DAF
  modes   a bridge's modes file for Bridge.fmu from the user's OpenSees (openseespy) model";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let rest = args.get(1..).unwrap_or(&[]);
    let result = match args.first().map(String::as_str) {
        Some("fmu") => fmu::cmd(rest),
        Some("dist") => dist::cmd(rest),
        Some("md") => fmu::write_model_description().map(|_| ()),
        Some(c @ ("run" | "study" | "bridge" | "montecarlo" | "modes")) => launch::cmd(c, rest),
        Some("cli") => launch::cli_path().map(|p| println!("{}", p.display())),
        Some("test") => testcmd::cmd(rest),
        Some("lint") => lint::cmd(rest),
        Some("bench") => bench::cmd(rest),
        Some("help") | Some("--help") | None => {
            println!("{USAGE}");
            Ok(())
        }
        Some(other) => Err(format!("unknown command '{other}'\n{USAGE}")),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
