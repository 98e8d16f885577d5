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
pub mod fmi2;
pub mod fmu;
pub mod model;
#[cfg(feature = "sim")]
pub mod sim;

use fmi2::api::Api;
use fmi2::instance::Instance;
use fmi2::logger::Logger;
use fmi2::model::Model;
use fmi2::Interface;

/// The models this library serves, by model identifier.
pub const MODELS: [&str; 2] = [fmu::variables::MODEL_IDENTIFIER, bridge::variables::MODEL_IDENTIFIER];

/// fmi2Instantiate: the model whose GUID the importer passed.
pub fn instantiate(name: Option<&str>, interface: Interface, guid: Option<&str>, resources: Option<&str>, logger: Logger, logging_on: bool) -> Option<Box<dyn Api>> {
    fn make<M: Model + 'static>(name: Option<&str>, i: Interface, guid: Option<&str>, r: Option<&str>, l: Logger, on: bool) -> Option<Box<dyn Api>> {
        Instance::<M>::instantiate(name, i, guid, r, l, on).map(|x| Box::new(x) as Box<dyn Api>)
    }
    if guid == Some(bridge::BridgeFmu::info().guid.as_str()) {
        make::<bridge::BridgeFmu>(name, interface, guid, resources, logger, logging_on)
    } else {
        // The truck's instantiate also reports a GUID that matches no model.
        make::<fmu::TruckFmu>(name, interface, guid, resources, logger, logging_on)
    }
}
