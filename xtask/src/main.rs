//! Project tasks: `cargo xtask <command>`.

mod bench;
mod bridge;
mod couple;
mod import;
mod master;
mod fmu;
mod montecarlo;
mod portable;
mod run;
mod sim;
mod study;
mod testcmd;
mod util;

use std::process::ExitCode;

const USAGE: &str = "usage: cargo xtask <command>
  fmu     build linux64 and win64 binaries and write target/fmu/TimberTruck.fmu
          (--host-only: this platform's binary only)
  md      write modelDescription/modelDescription.xml from the variable table
  study   the report's load × speed × road sweep through the FMU (--help for options)
  run     default simulation through the FMU (full load, 20 m/s, the report's bump)
  test    every test: Rust unit and integration tests, the FMU, the Python (fmpy) tests
  bench   steps per second through the C ABI, against the arithmetic floor
  bridge  the truck coupled with a bridge FMU: midspan dynamic amplification (--help)
  couple  coupled runs with the native master from a case file (see xtask/src/couple.rs)
  montecarlo  ISO road realisations × speeds × loads × spans on Dask: DLC, peak loads, DAF (--help)";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let rest = args.get(1..).unwrap_or(&[]);
    let result = match args.first().map(String::as_str) {
        Some("fmu") => fmu::cmd(rest),
        Some("md") => fmu::write_model_description().map(|_| ()),
        Some("run") => run::cmd(rest),
        Some("study") => study::cmd(rest),
        Some("test") => testcmd::cmd(rest),
        Some("bench") => bench::cmd(rest),
        Some("bridge") => bridge::cmd(rest),
        Some("couple") => couple::cmd(rest),
        Some("montecarlo") => montecarlo::cmd(rest),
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
