//! The Co-Simulation calls: the step, input and output derivatives, FMI 2.0's status
//! queries, and FMI 3.0's Event Mode in Co-Simulation.

use super::instance::{done, Call, Instance, Outcome};
use super::model::{EventInfo, Model};
use super::variables::Causality;
use super::{Interface, Mode, Status};

/// What fmi2GetXXXStatus reports.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StatusValue {
    Real(f64),
    Boolean(bool),
}

impl<M: Model> Instance<M> {
    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        done(self.do_step_inner(t, h))
    }

    #[inline]
    fn do_step_inner(&mut self, t: f64, h: f64) -> Outcome {
        const C: Call = Call::DoStep;
        self.check(C)?;
        if !(h > 0.0 && h.is_finite()) {
            return Err(self.fail(
                self.call_name(C),
                format_args!("communicationStepSize = {h} refused: must be > 0 and finite"),
            ));
        }
        let now = self.env.time;
        // Masters that accumulate t += h and those that compute t = t0 + n·h differ by
        // rounding; that is accepted. A real mismatch (a skipped or repeated step without
        // fmi2SetFMUstate) is refused.
        let tol = || 1e-6 * h + 16.0 * f64::EPSILON * t.abs().max(now.abs()).max(1.0);
        if t != now && !(t.is_finite() && (t - now).abs() <= tol()) {
            return Err(self.fail(
                self.call_name(C),
                format_args!(
                    "currentCommunicationPoint = {t} s does not match the FMU time {now} s"
                ),
            ));
        }
        let end = t + h;
        if let Some(stop) = self.env.stop_time {
            // The tolerance only where the end passes the stop time at all.
            if end > stop && end > stop + tol() {
                return Err(self.fail(
                    self.call_name(C),
                    format_args!("a step to {end} s goes beyond stopTime = {stop} s"),
                ));
            }
        }
        self.env.time = t;
        match self.model.do_step(&self.env, h) {
            Ok(()) => {
                self.env.time = end;
                Ok(Status::Ok)
            }
            Err(f) => Err(self.fault(C, f)),
        }
    }

    /// fmi2CancelStep: doStep always completes before it returns, so there is never a step
    /// to cancel (the call table allows it in no state).
    pub fn cancel_step(&self) -> Status {
        const C: Call = Call::CancelStep;
        if self.env.interface == Interface::CoSimulation {
            return self.fail(self.call_name(C), "no asynchronous step is in progress (fmi2DoStep always completes before it returns)");
        }
        self.check(C).err().unwrap_or(Status::Error)
    }

    pub fn get_status(&self, call: Call, kind: i32) -> (Status, Option<StatusValue>) {
        use super::fmi2::ffi::{fmi2LastSuccessfulTime, fmi2Terminated};
        if let Err(s) = self.check(call) {
            return (s, None);
        }
        match (call, kind) {
            (Call::GetRealStatus, k) if k == fmi2LastSuccessfulTime => {
                (Status::Ok, Some(StatusValue::Real(self.env.time)))
            }
            (Call::GetBooleanStatus, k) if k == fmi2Terminated => {
                (Status::Ok, Some(StatusValue::Boolean(false)))
            }
            _ => {
                self.env.log(
                    Status::Discard,
                    "logStatusDiscard",
                    &format!(
                        "{}: status kind {kind} is not available (doStep is synchronous)",
                        self.call_name(call)
                    ),
                );
                (Status::Discard, None)
            }
        }
    }

    /// Orders in [1, max] and variables of the given causality; logs the first violation.
    fn check_derivative_request(
        &self,
        call: Call,
        vrs: &[u32],
        orders: &[i32],
        causality: Causality,
        max: i32,
    ) -> Result<(), Status> {
        let info = M::info();
        for (&vr, &order) in vrs.iter().zip(orders) {
            let Some(v) = info.variable(vr) else {
                return Err(self.fail(
                    self.call_name(call),
                    format_args!("unknown value reference {vr}"),
                ));
            };
            if v.causality != causality {
                return Err(self.fail(
                    self.call_name(call),
                    format_args!(
                        "{} is {}, not {}",
                        v.name,
                        v.causality.text(),
                        causality.text()
                    ),
                ));
            }
            if v.ty != super::variables::VarType::Real {
                return Err(self.fail(
                    self.call_name(call),
                    format_args!("{} is a {} variable, not Real", v.name, v.ty.name()),
                ));
            }
            if max == 0 {
                return Err(self.fail(
                    self.call_name(call),
                    format_args!(
                        "not provided by this model (derivatives of {} are not used)",
                        v.name
                    ),
                ));
            }
            if !(1..=max).contains(&order) {
                return Err(self.fail(
                    self.call_name(call),
                    format_args!(
                        "derivative order {order} of {} refused: orders 1 to {max} are provided",
                        v.name
                    ),
                ));
            }
        }
        Ok(())
    }

    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Status {
        const C: Call = Call::SetRealInputDerivatives;
        if let Err(s) = self.check(C) {
            return s;
        }
        let max = if M::info().capabilities.can_interpolate_inputs {
            1
        } else {
            0
        };
        if let Err(s) = self.check_derivative_request(C, vrs, orders, Causality::Input, max) {
            return s;
        }
        match self
            .model
            .set_input_derivatives(&self.env, vrs, orders, values)
        {
            Ok(()) => Status::Ok,
            Err(f) => self.fault(C, f),
        }
    }

    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Status {
        const C: Call = Call::GetRealOutputDerivatives;
        if let Err(s) = self.check(C) {
            return s;
        }
        let max = M::info().capabilities.max_output_derivative_order;
        if let Err(s) = self.check_derivative_request(C, vrs, orders, Causality::Output, max) {
            return s;
        }
        match self
            .model
            .get_output_derivatives(&self.env, vrs, orders, out)
        {
            Ok(()) => Status::Ok,
            Err(f) => self.fault(C, f),
        }
    }
}

// ----- Event Mode in Co-Simulation (FMI 3.0's eventModeUsed) ------------------------------
// The model handles its state events inside the step, as in FMI 2.0; in Event Mode a step that
// met one reports eventHandlingNeeded, and the Event Mode that follows has nothing left to
// update: fmi3UpdateDiscreteStates reports no change.

impl<M: Model> Instance<M> {
    /// A Co-Simulation instance with Event Mode (FMI 3.0, eventModeUsed).
    pub(crate) fn cs_event_mode(&self) -> bool {
        self.env.interface == Interface::CoSimulation && self.env.event_mode_used
    }

    /// fmi3EnterEventMode of a Co-Simulation instance: from Step Mode, with eventModeUsed only.
    pub(crate) fn enter_step_event_mode(&mut self) -> Status {
        let func = self.call_name(Call::EnterEventMode);
        if !self.env.event_mode_used {
            return self.fail(func, "this Co-Simulation instance was instantiated with eventModeUsed = false: it has no Event Mode");
        }
        if self.env.mode != Mode::StepComplete {
            return self.fail(
                func,
                format_args!(
                    "not allowed in state {} (allowed in: StepMode)",
                    self.env.mode.name_in(self.env.standard)
                ),
            );
        }
        self.env.mode = Mode::EventMode;
        Status::Ok
    }

    /// fmi3UpdateDiscreteStates of a Co-Simulation instance in Event Mode: nothing to update
    /// (the step handled its events).
    pub(crate) fn update_in_step_event_mode(&mut self) -> Result<EventInfo, Status> {
        if self.env.mode != Mode::EventMode {
            let func = self.call_name(Call::NewDiscreteStates);
            return Err(self.fail(
                func,
                format_args!(
                    "not allowed in state {} (allowed in: EventMode)",
                    self.env.mode.name_in(self.env.standard)
                ),
            ));
        }
        Ok(EventInfo::default())
    }

    /// fmi3EnterStepMode: Co-Simulation with eventModeUsed, from Event Mode.
    pub fn enter_step_mode(&mut self) -> Status {
        const F: &str = "fmi3EnterStepMode";
        if !self.cs_event_mode() {
            return self.fail(F, "only a Co-Simulation instance with eventModeUsed = true has an Event Mode to leave");
        }
        if self.env.mode != Mode::EventMode {
            return self.fail(
                F,
                format_args!(
                    "not allowed in state {} (allowed in: EventMode)",
                    self.env.mode.name_in(self.env.standard)
                ),
            );
        }
        self.env.mode = Mode::StepComplete;
        Status::Ok
    }

    /// Whether the step just done asks for Event Mode (fmi3DoStep's eventHandlingNeeded): with
    /// eventModeUsed, when it met an event.
    pub fn step_events(&self) -> bool {
        self.cs_event_mode() && self.model.step_had_events()
    }
}
