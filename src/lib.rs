//! TimberTruck: the dynamic axle loads of a 74-tonne timber truck + drawbar + trailer, as an
//! FMI 2.0 FMU (Co-Simulation and Model Exchange), and a bridge FMU to couple it with.
//!
//! [`model`] is the truck's physics (safe Rust, no FFI); [`fmi2`] is a generic FMI 2.0 layer
//! over a model trait, the only place with `unsafe` code; [`fmu`] puts the truck behind that
//! trait and [`bridge`] a modal beam. One shared library serves both FMUs: `fmi2Instantiate`
//! picks the model by the GUID of the FMU's modelDescription.xml, and `cargo xtask fmu` packs
//! the same binary into `TimberTruck.fmu` and `Bridge.fmu` (one build, one set of robustness
//! tests, no second copy of the FMI layer).

pub mod bridge;
pub mod fmi;
#[cfg(feature = "sim")]
pub mod importer;
#[cfg(feature = "sim")]
pub mod master;
#[cfg(feature = "sim")]
pub mod study;
pub mod truck;

/// The models this library serves, by model identifier.
pub const MODELS: [&str; 2] = [truck::fmu::variables::MODEL_IDENTIFIER, bridge::variables::MODEL_IDENTIFIER];

// The fmi2 and fmi3 C symbols of the two FMUs (one binary, packed into each archive of
// either standard).
export_fmi2!(crate::truck::fmu::TruckFmu, crate::bridge::BridgeFmu);
export_fmi3!(crate::truck::fmu::TruckFmu, crate::bridge::BridgeFmu);
