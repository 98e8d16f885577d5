//! The co-simulation side of TimberTruck, behind the `sim` feature so that the FMU's own
//! library links none of it: an FMI 2.0 Co-Simulation importer over the C ABI ([`import`]),
//! the native coupling master for trucks on a bridge FMU ([`master`]) and its case files
//! ([`couple`]), and the report's study through the FMU ([`study`], [`run`]). The
//! `timbertruck` command (`src/bin/timbertruck.rs`) is their front end; `cargo xtask` builds
//! the FMUs and starts it.

pub mod bundle;
pub mod couple;
pub mod import;
pub mod master;
pub mod report;
pub mod run;
pub mod study;

pub use import::Result;
