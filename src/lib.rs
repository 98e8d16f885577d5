//! TimberTruck: the dynamic axle loads of a 74-tonne timber truck + drawbar + trailer, as an
//! FMI 2.0 FMU (Co-Simulation and Model Exchange).
//!
//! [`model`] is the physics (safe Rust, no FFI); [`fmi2`] is a generic FMI 2.0 layer over a
//! model trait, the only place with `unsafe` code; [`fmu`] puts the truck behind that trait.

pub mod fmi2;
pub mod fmu;
pub mod model;

/// The model whose fmi2 symbols this library exports.
pub type Exported = fmu::TruckFmu;
