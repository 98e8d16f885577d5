//! One object-safe view of an instance of any model, so that one shared library can carry
//! several FMUs: the instantiate calls pick the model by GUID and the other symbols of both
//! standards call through this trait. Each method forwards to the generic [`Instance`] method of the same name.

use std::ffi::c_char;

use super::cosim::StatusValue;
use super::instance::{Call, Instance};
use super::model::{EventInfo, Model};
use super::Status;

macro_rules! api {
    (
        ref { $( fn $rname:ident($($rarg:ident: $rty:ty),*) -> $rret:ty; )* }
        mut { $( fn $mname:ident($($marg:ident: $mty:ty),*) -> $mret:ty; )* }
    ) => {
        /// The calls of an instance, whatever its model and standard.
        pub trait Api {
            /// Logs an error of `func` and returns fmi2Error.
            fn fail_text(&self, func: &str, msg: &str) -> Status;
            $( fn $rname(&self $(, $rarg: $rty)*) -> $rret; )*
            $( fn $mname(&mut self $(, $marg: $mty)*) -> $mret; )*
        }
        impl<M: Model> Api for Instance<M> {
            fn fail_text(&self, func: &str, msg: &str) -> Status {
                self.fail(func, msg)
            }
            $( #[inline] fn $rname(&self $(, $rarg: $rty)*) -> $rret { Instance::<M>::$rname(self $(, $rarg)*) } )*
            $( #[inline] fn $mname(&mut self $(, $marg: $mty)*) -> $mret { Instance::<M>::$mname(self $(, $marg)*) } )*
        }
    };
}

api! {
    ref {
        fn serialized_size(key: usize) -> Result<usize, Status>;
        fn serialize(key: usize, out: &mut [u8]) -> Status;
        fn cancel_step() -> Status;
        fn get_status(call: Call, kind: i32) -> (Status, Option<StatusValue>);
        fn n_event_indicators() -> usize;
        fn n_continuous_states() -> usize;
        fn call_name(call: Call) -> &'static str;
        fn step_events() -> bool;
    }
    mut {
        fn on_panic(func: &str, what: &str) -> ();
        fn set_debug_logging(on: bool, categories: &[Option<&str>]) -> Status;
        fn setup_experiment(tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status;
        fn enter_initialization_mode() -> Status;
        fn exit_initialization_mode() -> Status;
        fn terminate() -> Status;
        fn reset() -> Status;
        fn get_real(vrs: &[u32], out: &mut [f64]) -> Status;
        fn set_real(vrs: &[u32], values: &[f64]) -> Status;
        fn get_integer(vrs: &[u32], out: &mut [i32]) -> Status;
        fn set_integer(vrs: &[u32], values: &[i32]) -> Status;
        fn get_boolean(vrs: &[u32], out: &mut [bool]) -> Status;
        fn set_boolean(vrs: &[u32], values: &[bool]) -> Status;
        fn get_string(vrs: &[u32], out: &mut [*const c_char]) -> Status;
        fn set_string(vrs: &[u32], values: &[Option<&str>]) -> Status;
        fn get_fmu_state(into: Option<usize>) -> Result<usize, Status>;
        fn set_fmu_state(key: usize) -> Status;
        fn free_fmu_state(key: usize) -> Status;
        fn deserialize(bytes: &[u8], into: Option<usize>) -> Result<usize, Status>;
        fn directional_derivative(unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) -> Status;
        fn set_real_input_derivatives(vrs: &[u32], orders: &[i32], values: &[f64]) -> Status;
        fn get_real_output_derivatives(vrs: &[u32], orders: &[i32], out: &mut [f64]) -> Status;
        fn do_step(t: f64, h: f64) -> Status;
        fn enter_event_mode() -> Status;
        fn new_discrete_states() -> Result<EventInfo, Status>;
        fn enter_continuous_time_mode() -> Status;
        fn completed_integrator_step() -> Result<(bool, bool), Status>;
        fn set_time(t: f64) -> Status;
        fn set_continuous_states(x: &[f64]) -> Status;
        fn get_derivatives(out: &mut [f64]) -> Status;
        fn get_event_indicators(out: &mut [f64]) -> Status;
        fn get_continuous_states(out: &mut [f64]) -> Status;
        fn get_nominals(out: &mut [f64]) -> Status;
        fn enter_initialization_with(tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Status;
        fn enter_step_mode() -> Status;
        // FMI 3.0's own (fmi3/instance.rs)
        fn get_float64(vrs: &[u32], out: &mut [f64]) -> Status;
        fn set_float64(vrs: &[u32], values: &[f64]) -> Status;
        fn adjoint_derivative(unknowns: &[u32], knowns: &[u32], seed: &[f64], out: &mut [f64]) -> Status;
    }
}
