//! The Model Exchange calls (standard section 3.2), and the directional derivatives that both
//! interface types provide.

use super::instance::{Call, InputWatch, Instance};
use super::model::{EventInfo, Model};
use super::variables::{Causality, VarType};
use super::{Interface, Mode, Status};

impl<M: Model> Instance<M> {
    fn check_len(&self, call: Call, what: &str, n: usize, expected: usize) -> Result<(), Status> {
        if n == expected {
            Ok(())
        } else {
            Err(self.fail(
                self.call_name(call),
                format_args!("{what} = {n} does not match the model's {expected}"),
            ))
        }
    }

    pub fn set_time(&mut self, t: f64) -> Status {
        const C: Call = Call::SetTime;
        if let Err(s) = self.check(C) {
            return s;
        }
        if !t.is_finite() {
            return self.fail(self.call_name(C), format_args!("time = {t} must be finite"));
        }
        self.env.time = t;
        Status::Ok
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        const C: Call = Call::SetContinuousStates;
        if let Err(s) = self
            .check(C)
            .and_then(|_| self.check_len(C, "nx", x.len(), M::info().n_states()))
        {
            return s;
        }
        match self.model.set_continuous_states(&self.env, x) {
            Ok(()) => Status::Ok,
            Err(f) => self.fault(C, f),
        }
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Status {
        const C: Call = Call::GetContinuousStates;
        if let Err(s) = self
            .check(C)
            .and_then(|_| self.check_len(C, "nx", out.len(), M::info().n_states()))
        {
            return s;
        }
        match self.model.get_continuous_states(&self.env, out) {
            Ok(()) => Status::Ok,
            Err(f) => self.fault(C, f),
        }
    }

    pub fn get_derivatives(&mut self, out: &mut [f64]) -> Status {
        const C: Call = Call::GetDerivatives;
        if let Err(s) = self
            .check(C)
            .and_then(|_| self.check_len(C, "nx", out.len(), M::info().n_states()))
        {
            return s;
        }
        match self.model.get_derivatives(&self.env, out) {
            Ok(()) => {
                self.inputs.changed_since_rhs = false;
                self.inputs.rhs_horizon = self.inputs.rhs_horizon.max(self.env.time);
                Status::Ok
            }
            Err(f) => self.fault(C, f),
        }
    }

    pub fn get_event_indicators(&mut self, out: &mut [f64]) -> Status {
        const C: Call = Call::GetEventIndicators;
        if let Err(s) = self
            .check(C)
            .and_then(|_| self.check_len(C, "ni", out.len(), M::info().n_event_indicators))
        {
            return s;
        }
        match self.model.get_event_indicators(&self.env, out) {
            Ok(()) => Status::Ok,
            Err(f) => self.fault(C, f),
        }
    }

    /// The nominal values of the model description's states (1 where none is given).
    pub fn get_nominals(&mut self, out: &mut [f64]) -> Status {
        const C: Call = Call::GetNominalsOfContinuousStates;
        let info = M::info();
        if let Err(s) = self
            .check(C)
            .and_then(|_| self.check_len(C, "nx", out.len(), info.n_states()))
        {
            return s;
        }
        for (o, &vr) in out.iter_mut().zip(&info.states) {
            *o = info.variables[vr as usize].nominal.unwrap_or(1.0);
        }
        Status::Ok
    }

    pub fn enter_event_mode(&mut self) -> Status {
        if self.env.interface == Interface::CoSimulation && self.env.standard.cs_event_mode {
            return self.enter_step_event_mode();
        }
        if let Err(s) = self.check(Call::EnterEventMode) {
            return s;
        }
        self.env.mode = Mode::EventMode;
        Status::Ok
    }

    pub fn new_discrete_states(&mut self) -> Result<EventInfo, Status> {
        const C: Call = Call::NewDiscreteStates;
        if self.cs_event_mode() {
            return self.update_in_step_event_mode();
        }
        self.check(C)?;
        match self.model.event_update(&self.env) {
            Ok(mut info) => {
                // Inputs changed behind the solver: it must restart with them (see InputWatch).
                info.values_changed |= self.inputs.restart;
                self.inputs = InputWatch::default();
                Ok(info)
            }
            Err(f) => Err(self.fault(C, f)),
        }
    }

    pub fn enter_continuous_time_mode(&mut self) -> Status {
        if let Err(s) = self.check(Call::EnterContinuousTimeMode) {
            return s;
        }
        self.env.mode = Mode::ContinuousTimeMode;
        Status::Ok
    }

    /// fmi2CompletedIntegratorStep: (enterEventMode, terminateSimulation). The models' events
    /// are state and time events, never step events; a model may sample its trajectory here.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), Status> {
        self.check(Call::CompletedIntegratorStep)?;
        self.model.completed_integrator_step(&self.env);
        // A step event where the inputs changed behind the solver (see InputWatch).
        let w = &mut self.inputs;
        let behind = w.rhs_horizon > self.env.time + 1e-12 * self.env.time.abs().max(1.0);
        if w.changed_since_rhs && behind {
            w.restart = true;
        }
        Ok((w.restart, false))
    }

    /// fmi2GetDirectionalDerivative: unknowns are outputs (and, in Model Exchange, state
    /// derivatives); knowns are inputs (and, in Model Exchange, states).
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        self.directional_derivative_as(
            self.call_name(Call::GetDirectionalDerivative),
            unknowns,
            knowns,
            seed,
            out,
        )
    }

    /// The directional derivative, its refusals logged under `name` (FMI 3.0's adjoint
    /// derivative is computed from it and refuses under its own name).
    pub(crate) fn directional_derivative_as(
        &mut self,
        name: &'static str,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        const C: Call = Call::GetDirectionalDerivative;
        if let Err(s) = self.check_as(C, name) {
            return s;
        }
        let info = M::info();
        if !info.capabilities.provides_directional_derivative {
            return self.fail(
                name,
                "not provided by this model (providesDirectionalDerivative = false)",
            );
        }
        let me = self.env.interface == Interface::ModelExchange;
        for &vr in unknowns {
            let ok = info.variable(vr).is_some_and(|v| {
                v.ty == VarType::Real
                    && (v.causality == Causality::Output || (me && v.derivative_of.is_some()))
            });
            if !ok {
                return self.bad_derivative_argument(
                    name,
                    vr,
                    "an unknown",
                    if me {
                        "a Real output or state derivative"
                    } else {
                        "a Real output"
                    },
                );
            }
        }
        for &vr in knowns {
            let ok = info.variable(vr).is_some_and(|v| {
                v.ty == VarType::Real
                    && (v.causality == Causality::Input
                        || (me && info.state_index[vr as usize].is_some()))
            });
            if !ok {
                return self.bad_derivative_argument(
                    name,
                    vr,
                    "a known",
                    if me {
                        "a Real input or continuous state"
                    } else {
                        "a Real input"
                    },
                );
            }
        }
        if let Some(i) = seed.iter().position(|v| !v.is_finite()) {
            return self.fail(
                name,
                format_args!("dvKnown[{i}] = {} is not finite", seed[i]),
            );
        }
        match self
            .model
            .directional_derivative(&self.env, unknowns, knowns, seed, out)
        {
            Ok(()) => Status::Ok,
            Err(f) => self.fault_as(name, f),
        }
    }

    #[cold]
    fn bad_derivative_argument(
        &self,
        name: &'static str,
        vr: u32,
        role: &str,
        wanted: &str,
    ) -> Status {
        let what = match M::info().variable(vr) {
            Some(v) => format!("{} ({})", v.name, v.causality.text()),
            None => "unknown".into(),
        };
        self.fail(
            name,
            format_args!("value reference {vr} ({what}) cannot be {role}: it must be {wanted}"),
        )
    }

    pub fn n_event_indicators(&self) -> usize {
        M::info().n_event_indicators
    }

    pub fn n_continuous_states(&self) -> usize {
        M::info().n_states()
    }
}
