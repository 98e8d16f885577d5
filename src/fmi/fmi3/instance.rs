//! FMI 3.0's own calls on the core instance (the rest of FMI 3.0's differences are rules of the
//! core: the experiment at fmi3EnterInitializationMode, Event Mode in Co-Simulation).
//!
//! - The independent variable `time` and the event indicators are Float64 variables in FMI
//!   3.0: their value references follow the table's ([`ModelInfo::fmi3_time_vr`],
//!   [`ModelInfo::fmi3_event_indicator_vr`]), so the FMI 2.0 description and GUID stay as they
//!   are. They can be read in every state where Float64 variables can, never set.
//! - Adjoint derivatives: `sensitivity = Jᵀ·seed`, one directional derivative per known.

use crate::fmi::instance::{done, Call, Instance};
use crate::fmi::model::{Model, ModelInfo};
use crate::fmi::Status;

/// What an FMI 3.0 value reference beyond the table names.
enum Extra {
    Time,
    EventIndicator(usize),
}

fn extra(info: &ModelInfo, vr: u32) -> Option<Extra> {
    let t = info.fmi3_time_vr();
    if vr == t {
        Some(Extra::Time)
    } else if vr > t && ((vr - t - 1) as usize) < info.n_event_indicators {
        Some(Extra::EventIndicator((vr - t - 1) as usize))
    } else {
        None
    }
}

impl<M: Model> Instance<M> {
    /// fmi3GetFloat64: the table's Real variables, time and the event indicators.
    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        let info = M::info();
        let n = info.variables.len() as u32;
        if vrs.iter().all(|&v| v < n) {
            return self.get_real(vrs, out);
        }
        done(self.get_float64_extra(info, vrs, out))
    }

    fn get_float64_extra(
        &mut self,
        info: &ModelInfo,
        vrs: &[u32],
        out: &mut [f64],
    ) -> Result<Status, Status> {
        self.check(Call::GetReal)?;
        if vrs.len() != out.len() {
            return Err(self.fail(
                self.call_name(Call::GetReal),
                format_args!("nValues = {} for {} value references", out.len(), vrs.len()),
            ));
        }
        let n = info.variables.len() as u32;
        let table: Vec<u32> = vrs.iter().copied().filter(|&v| v < n).collect();
        let mut values = vec![0.0; table.len()];
        let mut status = Status::Ok;
        if !table.is_empty() {
            status = self.get_real(&table, &mut values);
            if status >= Status::Error {
                return Err(status);
            }
        }
        let mut indicators: Option<Vec<f64>> = None;
        let mut next = values.into_iter();
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            if vr < n {
                *o = next.next().expect("one value per table reference");
                continue;
            }
            *o = match extra(info, vr) {
                Some(Extra::Time) => self.env.time,
                Some(Extra::EventIndicator(k)) => {
                    if indicators.is_none() {
                        let mut buf = vec![0.0; info.n_event_indicators];
                        if let Err(f) = self.model.get_event_indicators(&self.env, &mut buf) {
                            return Err(self.fault(Call::GetReal, f));
                        }
                        indicators = Some(buf);
                    }
                    indicators.as_ref().expect("just computed")[k]
                }
                None => return Err(self.unknown_vr(vr)),
            };
        }
        Ok(status)
    }

    #[cold]
    fn unknown_vr(&self, vr: u32) -> Status {
        let info = M::info();
        let last = info.fmi3_event_indicator_vr(info.n_event_indicators) - 1;
        self.fail(
            self.call_name(Call::GetReal),
            format_args!("unknown value reference {vr} (this FMU has 0..{last})"),
        )
    }

    /// fmi3SetFloat64: the table's Real variables; time and the event indicators are not
    /// settable.
    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        let info = M::info();
        let n = info.variables.len() as u32;
        if let Some(&vr) = vrs.iter().find(|&&v| v >= n) {
            let func = self.call_name(Call::SetReal);
            return match extra(info, vr) {
                Some(Extra::Time) => self.fail(func, "time (the independent variable) cannot be set: it advances with fmi3DoStep and fmi3SetTime"),
                Some(Extra::EventIndicator(k)) => {
                    self.fail(func, format_args!("{} is an event indicator (a local variable); only inputs and parameters can be set", info.event_indicators[k].0))
                }
                None => self.fail(func, format_args!("unknown value reference {vr} (this FMU has 0..{})", info.fmi3_event_indicator_vr(info.n_event_indicators) - 1)),
            };
        }
        self.set_real(vrs, values)
    }

    /// fmi3GetAdjointDerivative: `out = Jᵀ·seed` (J = ∂unknowns/∂knowns), one directional
    /// derivative per known (a column of J each).
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        const F: &str = "fmi3GetAdjointDerivative";
        if let Err(s) = self.check_as(Call::GetDirectionalDerivative, F) {
            return s;
        }
        if seed.len() != unknowns.len() || out.len() != knowns.len() {
            return self.fail(
                F,
                format_args!(
                    "nSeed = {} and nSensitivity = {} must equal nUnknowns = {} and nKnowns = {}",
                    seed.len(),
                    out.len(),
                    unknowns.len(),
                    knowns.len()
                ),
            );
        }
        if let Some(i) = seed.iter().position(|s| !s.is_finite()) {
            return self.fail(F, format_args!("seed[{i}] = {} is not finite", seed[i]));
        }
        let mut column = vec![0.0; unknowns.len()];
        let mut status = Status::Ok;
        for (j, &known) in knowns.iter().enumerate() {
            let s = self.directional_derivative_as(F, unknowns, &[known], &[1.0], &mut column);
            if s >= Status::Error {
                return s;
            }
            status = status.max(s);
            out[j] = column.iter().zip(seed).map(|(c, s)| c * s).sum();
        }
        status
    }
}
