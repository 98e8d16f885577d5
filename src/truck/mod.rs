//! The physics of the report (section 3, appendices A and B), in safe Rust with no FFI.
//!
//! The modules follow the report's structure: parameters ([`params`], appendix A), elements
//! ([`elements`], equations 7–17), assembly ([`assembly`]), equilibrium ([`equilibrium`]),
//! simulation ([`stepper`] and [`modal_step`], two forms of the same exact step; [`vehicle`];
//! [`drive`]) and the road cases ([`road`], appendix D).
#![forbid(unsafe_code)]

pub mod assembly;
pub mod contact;
pub mod drive;
pub mod elements;
pub mod equilibrium;
pub mod fmu;
pub mod kernel;
pub mod modal;
pub mod modal_step;
pub mod params;
pub mod road;
pub mod stats;
pub mod stepper;
pub mod vehicle;

pub use assembly::{Vec20, Vec4};
pub use params::{ParamError, ParamId, Params, Settings};
pub use vehicle::Truck;

use std::fmt;

/// Why a model could not be built or advanced.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    Param(ParamError),
    Singular(String),
    Unstable(String),
    NonFinite(String),
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Param(e) => write!(f, "{e}"),
            ModelError::Singular(s) | ModelError::Unstable(s) | ModelError::NonFinite(s) => {
                f.write_str(s)
            }
        }
    }
}

impl std::error::Error for ModelError {}

impl From<ParamError> for ModelError {
    fn from(e: ParamError) -> Self {
        ModelError::Param(e)
    }
}
