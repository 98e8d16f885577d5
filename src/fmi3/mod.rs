//! A generic FMI 3.0 layer (Co-Simulation and Model Exchange) beside the FMI 2.0 one, over the
//! same [`Model`](crate::fmi2::model::Model) trait and the same generic instance.
//!
//! What is shared: the instance ([`crate::fmi2::instance::Instance`]) with its call table (one
//! mask of allowed states per function; each call also has its FMI 3.0 name, used in the
//! messages of an instance created through FMI 3.0), the get/set checks, the Co-Simulation and
//! Model Exchange calls, FMU states and their bytes, logging. What is FMI 3.0's own:
//! - [`ffi`]: its C types;
//! - [`instance3`]: the calls that differ — the experiment given at
//!   fmi3EnterInitializationMode, the independent variable `time` and the event indicators as
//!   Float64 variables (value references after the table's), adjoint derivatives;
//! - [`description`]: `modelDescription.xml` in FMI 3.0's schema from the same table;
//! - [`exports`]: the `fmi3*` C symbols ([`export_fmi3!`](crate::export_fmi3)).
//!
//! Co-Simulation has Event Mode (`hasEventMode`): the state events of lift-off and landing are
//! handled inside fmi3DoStep as in FMI 2.0; with eventModeUsed a step that met one reports
//! eventHandlingNeeded, and the Event Mode that follows has nothing left to update.
//!
//! Not declared, and refused when called: clocks and Scheduled Execution, Configuration Mode
//! (there are no structural parameters), intermediate updates and early return; the other FMI
//! 3.0 types (Float32, Int8 … UInt64, Binary) have no variables.

pub mod description;
pub mod exports;
pub mod ffi;
pub mod instance3;
