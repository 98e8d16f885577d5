//! TimberTruck: the dynamic axle loads of a 74-tonne timber truck + drawbar + trailer, as an
//! FMI 2.0 co-simulation FMU.
//!
//! [`model`] is the physics (safe Rust, no FFI); [`fmi2`] is the FMI layer, the only place
//! with `unsafe` code.

pub mod fmi2;
pub mod model;
