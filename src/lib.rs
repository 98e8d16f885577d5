//! TimberTruck: the dynamic axle loads of a 74-tonne timber truck + drawbar + trailer, as an
//! FMU of FMI 2.0 and FMI 3.0 (Co-Simulation and Model Exchange), and a bridge FMU to couple it
//! with.
//!
//! - [`fmi`]: the FMI core, generic over a model trait ([`fmi::model::Model`]), with FMI 2.0
//!   ([`fmi::fmi2`]) and FMI 3.0 ([`fmi::fmi3`]) as siblings over it; the C boundary there is
//!   the only `unsafe` code of the FMU.
//! - The models: [`truck`] (the report's physics, safe Rust, and [`truck::fmu`], the truck behind
//!   the core's trait) and [`bridge`] (a modal beam or the user's bridge by its modes).
//! - Behind the `sim` feature: [`importer`] (an FMI importer over the C ABI), [`master`] (the
//!   native co-simulation master) and [`study`] (the report's study), for the `timbertruck`
//!   command.
//!
//! One shared library serves both FMUs in both standards: the instantiate calls pick the model
//! by the GUID of the FMU's modelDescription.xml, and `cargo xtask fmu` packs the same binary
//! into `TimberTruck.fmu` and `Bridge.fmu` (and their FMI 3.0 archives).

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
pub const MODELS: [&str; 2] = [
    truck::fmu::variables::MODEL_IDENTIFIER,
    bridge::variables::MODEL_IDENTIFIER,
];

// The fmi2 and fmi3 C symbols of the two FMUs (one binary, packed into each archive of
// either standard).
export_fmi2!(crate::truck::fmu::TruckFmu, crate::bridge::BridgeFmu);
export_fmi3!(crate::truck::fmu::TruckFmu, crate::bridge::BridgeFmu);
