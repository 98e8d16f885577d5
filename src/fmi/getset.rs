//! fmi2Get/Set{Real,Integer,Boolean,String}: the layer checks value references, types and
//! whether the variable may be set in the current state; the model checks values.

use std::ffi::c_char;

use super::instance::{done, Call, Instance, Outcome};
use super::logger::to_cstring;
use super::model::Model;
use super::variables::{Causality, VarType, Variability};
use super::{Interface, Mode, Status};

impl<M: Model> Instance<M> {
    #[cold]
    fn bad_reference(&self, call: Call, vr: u32, ty: VarType) -> Status {
        let info = M::info();
        match info.variable(vr) {
            Some(v) => self.fail(
                self.call_name(call),
                format_args!(
                    "value reference {vr} ({}) is a {} variable, not {}",
                    v.name,
                    v.ty.name(),
                    ty.name()
                ),
            ),
            None => self.fail(
                self.call_name(call),
                format_args!(
                    "unknown value reference {vr} (this FMU has 0..{})",
                    info.variables.len().saturating_sub(1)
                ),
            ),
        }
    }

    #[cold]
    fn not_settable(&self, call: Call, vr: u32) -> Status {
        let v = &M::info().variables[vr as usize];
        let mode = self.env.mode;
        match v.causality {
            Causality::Parameter if v.variability == Variability::Fixed => self.fail(
                self.call_name(call),
                format_args!(
                    "{} is a fixed parameter and cannot be set in state {} (only before {})",
                    v.name,
                    mode.name_in(self.env.standard),
                    self.call_name(Call::ExitInitializationMode)
                ),
            ),
            Causality::Parameter | Causality::Input => self.fail(
                self.call_name(call),
                format_args!(
                    "{} is {} and cannot be set in state {}",
                    v.name,
                    v.causality.text(),
                    mode.name_in(self.env.standard)
                ),
            ),
            c => self.fail(
                self.call_name(call),
                format_args!(
                    "{} is {}; only inputs and parameters can be set",
                    v.name,
                    c.text()
                ),
            ),
        }
    }

    /// Every value reference exists and has type `ty`.
    #[inline]
    fn check_readable(&self, call: Call, vrs: &[u32], ty: VarType) -> Result<(), Status> {
        self.check(call)?;
        let access = &M::info().access;
        match vrs
            .iter()
            .find(|&&vr| access.get(vr as usize).is_none_or(|a| a.0 != ty))
        {
            None => Ok(()),
            Some(&vr) => Err(self.bad_reference(call, vr, ty)),
        }
    }

    /// Every value reference exists, has type `ty` and may be set now (one pass).
    #[inline]
    fn check_settable(&self, call: Call, vrs: &[u32], ty: VarType) -> Result<(), Status> {
        self.check(call)?;
        let access = &M::info().access;
        let mode = self.env.mode as u8;
        for &vr in vrs {
            match access.get(vr as usize) {
                Some(&(t, settable)) if t == ty && settable & mode != 0 => {}
                Some(&(t, _)) if t == ty => return Err(self.not_settable(call, vr)),
                _ => return Err(self.bad_reference(call, vr, ty)),
            }
        }
        Ok(())
    }

    fn apply(&mut self, call: Call, r: super::model::ModelResult) -> Outcome {
        match r {
            Ok(()) => Ok(Status::Ok),
            Err(f) => Err(self.fault(call, f)),
        }
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        const C: Call = Call::GetReal;
        if let Err(s) = self.check_readable(C, vrs, VarType::Real) {
            return s;
        }
        let r = self.model.get_real(&self.env, vrs, out);
        done(self.apply(C, r))
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        const C: Call = Call::SetReal;
        if let Err(s) = self.check_settable(C, vrs, VarType::Real) {
            return s;
        }
        let watch = self.env.interface == Interface::ModelExchange
            && self.env.mode == Mode::ContinuousTimeMode
            && !self.inputs.changed_since_rhs;
        let changed = watch && self.inputs_change(vrs, values);
        let r = self.model.set_real(&self.env, vrs, values);
        let status = done(self.apply(C, r));
        if changed && status == Status::Ok {
            self.inputs.changed_since_rhs = true;
        }
        status
    }

    /// Whether setting `values` changes an input's value (Model Exchange's input watch).
    fn inputs_change(&mut self, vrs: &[u32], values: &[f64]) -> bool {
        let info = M::info();
        let inputs: Vec<(u32, f64)> = vrs
            .iter()
            .zip(values)
            .filter(|(&vr, _)| {
                info.variable(vr)
                    .is_some_and(|v| v.causality == Causality::Input)
            })
            .map(|(&vr, &v)| (vr, v))
            .collect();
        if inputs.is_empty() {
            return false;
        }
        let vr: Vec<u32> = inputs.iter().map(|p| p.0).collect();
        let mut now = vec![0.0; vr.len()];
        self.model.get_real(&self.env, &vr, &mut now).is_err()
            || inputs
                .iter()
                .zip(&now)
                .any(|((_, v), n)| v.to_bits() != n.to_bits())
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        const C: Call = Call::GetInteger;
        if let Err(s) = self.check_readable(C, vrs, VarType::Integer) {
            return s;
        }
        let r = self.model.get_integer(&self.env, vrs, out);
        done(self.apply(C, r))
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        const C: Call = Call::SetInteger;
        if let Err(s) = self.check_settable(C, vrs, VarType::Integer) {
            return s;
        }
        let r = self.model.set_integer(&self.env, vrs, values);
        done(self.apply(C, r))
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Status {
        const C: Call = Call::GetBoolean;
        if let Err(s) = self.check_readable(C, vrs, VarType::Boolean) {
            return s;
        }
        let r = self.model.get_boolean(&self.env, vrs, out);
        done(self.apply(C, r))
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Status {
        const C: Call = Call::SetBoolean;
        if let Err(s) = self.check_settable(C, vrs, VarType::Boolean) {
            return s;
        }
        let r = self.model.set_boolean(&self.env, vrs, values);
        done(self.apply(C, r))
    }

    /// fmi2GetString: the pointers stay valid until the next fmi2GetString call.
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [*const c_char]) -> Status {
        const C: Call = Call::GetString;
        if let Err(s) = self.check_readable(C, vrs, VarType::String) {
            return s;
        }
        match self.model.get_string(&self.env, vrs) {
            Ok(texts) => {
                self.strings = texts.iter().map(|t| to_cstring(t)).collect();
                for (o, c) in out.iter_mut().zip(&self.strings) {
                    *o = c.as_ptr();
                }
                Status::Ok
            }
            Err(f) => self.fault(C, f),
        }
    }

    /// fmi2SetString; `None` is a NULL or non-UTF-8 value, refused.
    pub fn set_string(&mut self, vrs: &[u32], values: &[Option<&str>]) -> Status {
        const C: Call = Call::SetString;
        if let Err(s) = self.check_settable(C, vrs, VarType::String) {
            return s;
        }
        let mut texts = Vec::with_capacity(values.len());
        for (&vr, v) in vrs.iter().zip(values) {
            match v {
                Some(t) => texts.push(*t),
                None => {
                    return self.fail(
                        self.call_name(C),
                        format_args!(
                            "{}: the value is NULL or not UTF-8",
                            M::info().variables[vr as usize].name
                        ),
                    )
                }
            }
        }
        let r = self.model.set_string(&self.env, vrs, &texts);
        done(self.apply(C, r))
    }
}
