//! The assembled vehicle: parameters → matrices → equilibrium → exact stepping → forces.
//!
//! The state `x = [q̃; q̃̇]` is measured from the static equilibrium on a flat road, so gravity
//! drops out of the dynamics (`K q0 = f_g` cancels it) and `x = 0` is the vehicle at rest.

use nalgebra::{Complex, SMatrix, SVector};

use super::assembly::{assemble, Assembly, StateSpace, Vec10, Vec20, Vec4};
use super::elements::coord;
use super::elements::NQ;
use super::equilibrium::{self, Equilibrium};
use super::modal;
use super::modal_step::{Modal, ModalStepper};
use super::params::{Derived, Params};
use super::stepper::StepCache;
use super::ModelError;

#[derive(Clone, Debug)]
pub struct Truck {
    params: Params,
    derived: Derived,
    asm: Assembly,
    ss: StateSpace,
    equilibrium: Equilibrium,
    frequencies: [f64; 10],
    eigenvalues: [Complex<f64>; 20],
    tyre_k: [f64; 4],
    tyre_c: [f64; 4],
    script_loads: [f64; 4],
    /// Constant term b of ẋ = A x + B u + b: zero about the equilibrium of the linear model.
    bias: Vec20,
    /// The lower half of [A B E] (A's upper half is [0 I]: q̇ = q̇), for the right-hand side.
    rhs_lower: SMatrix<f64, NQ, { 2 * NQ + 8 }>,
    cache: StepCache,
    /// The contact modes with some tyre off the road (bit i set: tyre i in contact), built
    /// when first needed.
    lifted: Vec<Option<Box<ModeModel>>>,
    /// Each contact mode's modal form (index: the mode's bit mask), built when first needed.
    modal: Vec<ModalSlot>,
    /// Step only with the matrix exponential (the tests' reference for the modal path).
    reference: bool,
}

#[derive(Clone, Debug)]
enum ModalSlot {
    Untried,
    Refused,
    Ready(Box<ModalStepper>),
}

/// The dynamics of one contact mode: tyres off the road drop out of K, C and B, and so does
/// their share of the static load, which becomes the constant term b.
#[derive(Clone, Debug)]
struct ModeModel {
    ss: StateSpace,
    bias: Vec20,
    cache: StepCache,
}

pub use super::contact::ContactSet;

impl Truck {
    /// Validates the parameters and builds the model; refuses a singular or unstable system.
    pub fn new(params: Params) -> Result<Self, ModelError> {
        params.validate()?;
        let asm = assemble(&params, [true; 4]);
        let equilibrium = equilibrium::solve(&asm, &Vec4::zeros())?;
        let ss = asm.state_space();
        let unusable = || {
            ModelError::NonFinite("the state matrix is not finite or has no computable eigenvalues: check the masses and stiffnesses".into())
        };
        let eigenvalues = modal::eigenvalues(&ss.a).ok_or_else(unusable)?;
        let worst = eigenvalues
            .iter()
            .map(|l| l.re)
            .fold(f64::NEG_INFINITY, f64::max);
        let scale = eigenvalues.iter().map(|l| l.norm()).fold(0.0, f64::max);
        if !(worst <= 1e-9 * scale) {
            return Err(ModelError::Unstable(format!(
                "an eigenvalue has real part {worst:.3e} 1/s > 0"
            )));
        }
        let frequencies = modal::natural_frequencies(&asm).ok_or_else(unusable)?;
        let mut rhs_lower = SMatrix::<f64, NQ, { 2 * NQ + 8 }>::zeros();
        rhs_lower
            .fixed_view_mut::<NQ, { 2 * NQ }>(0, 0)
            .copy_from(&ss.a.fixed_view::<NQ, { 2 * NQ }>(NQ, 0));
        rhs_lower
            .fixed_view_mut::<NQ, 4>(0, 2 * NQ)
            .copy_from(&ss.b.fixed_view::<NQ, 4>(NQ, 0));
        rhs_lower
            .fixed_view_mut::<NQ, 4>(0, 2 * NQ + 4)
            .copy_from(&ss.e.fixed_view::<NQ, 4>(NQ, 0));
        let p = &params;
        let mut truck = Self {
            rhs_lower,
            derived: params.derived(),
            tyre_k: [p.Cwf, p.Cwr, p.Cwtf, p.Cwtr],
            tyre_c: [p.Dwf, p.Dwr, p.Dwtf, p.Dwtr],
            script_loads: p.script_static_loads(),
            bias: Vec20::zeros(),
            params,
            asm,
            ss,
            equilibrium,
            frequencies,
            eigenvalues,
            cache: StepCache::default(),
            lifted: vec![None; ContactSet::ALL.index()],
            modal: vec![ModalSlot::Untried; ContactSet::COUNT],
            reference: false,
        };
        // Absurd magnitudes (say masses of 1e-300 kg) pass every check above and still overflow
        // the matrix exponential: refuse them now, with the reason, rather than at the first step.
        let h = 1e-3;
        if !truck.cache.get(&truck.ss, &truck.bias, h).is_finite() {
            return Err(ModelError::NonFinite(format!(
                "the exact discretisation is not finite (fastest eigenvalue {scale:.3e} 1/s): check the masses and stiffnesses"
            )));
        }
        Ok(truck)
    }

    pub fn params(&self) -> &Params {
        &self.params
    }
    pub fn derived(&self) -> &Derived {
        &self.derived
    }
    pub fn assembly(&self) -> &Assembly {
        &self.asm
    }
    pub fn state_space(&self) -> &StateSpace {
        &self.ss
    }
    /// Flat-road static equilibrium.
    pub fn equilibrium(&self) -> &Equilibrium {
        &self.equilibrium
    }
    /// Static contact forces F1..F4 on a flat road, N.
    pub fn static_forces(&self) -> [f64; 4] {
        self.equilibrium.contact_forces
    }
    /// Static axle loads by the report script's formula, N (for comparison).
    pub fn script_static_forces(&self) -> [f64; 4] {
        self.script_loads
    }
    /// Undamped natural frequencies, Hz, ascending.
    pub fn natural_frequencies(&self) -> &[f64; 10] {
        &self.frequencies
    }
    /// Eigenvalues of A, 1/s, by modulus.
    pub fn eigenvalues(&self) -> &[Complex<f64>; 20] {
        &self.eigenvalues
    }

    /// The state at rest on road heights `z0` (zero for a flat road).
    pub fn at_rest(&self, z0: &Vec4) -> Result<Vec20, ModelError> {
        let q = equilibrium::solve_spd(&self.asm, &(self.asm.road_stiffness * z0))?;
        let mut x = Vec20::zeros();
        x.fixed_rows_mut::<NQ>(0).copy_from(&q);
        Ok(x)
    }

    /// Advances `x` by `h` seconds with road heights `z + ż·τ` over the step, exactly.
    /// On a non-finite result `x` is left unchanged and an error returned.
    pub fn step(&mut self, x: &mut Vec20, z: &Vec4, zdot: &Vec4, h: f64) -> Result<(), ModelError> {
        let ramp = zdot.iter().any(|&v| v != 0.0);
        self.advance(x, z, zdot, ramp, h)
    }

    /// [`Truck::step`] for inputs held constant over the step (ż = 0).
    pub fn step_held(&mut self, x: &mut Vec20, z: &Vec4, h: f64) -> Result<(), ModelError> {
        self.advance(x, z, &Vec4::zeros(), false, h)
    }

    #[inline]
    fn advance(
        &mut self,
        x: &mut Vec20,
        z: &Vec4,
        zdot: &Vec4,
        ramp: bool,
        h: f64,
    ) -> Result<(), ModelError> {
        let d = self.mode_discretisation(ContactSet::ALL, h)?;
        if d.step(x, z, zdot, ramp) {
            Ok(())
        } else {
            Err(step_failed(d, ContactSet::ALL, h))
        }
    }

    fn mode_model(&mut self, mask: ContactSet) -> &mut ModeModel {
        let k = mask.index();
        if self.lifted[k].is_none() {
            let contact = mask.on_road();
            let asm = assemble(&self.params, contact);
            let mut bias = Vec20::zeros();
            for i in 0..4 {
                if !contact[i] {
                    let j = coord::AXLE[i];
                    bias[NQ + j] = -self.equilibrium.contact_forces[i] / asm.mass[j];
                }
            }
            self.lifted[k] = Some(Box::new(ModeModel {
                ss: asm.state_space(),
                bias,
                cache: StepCache::default(),
            }));
        }
        self.lifted[k].as_mut().expect("built above")
    }

    /// Selects the matrix exponential for every step (`true`), the tests' reference for the
    /// modal path, or the modal form where a mode has one (`false`, the default).
    pub fn set_reference_stepping(&mut self, on: bool) {
        self.reference = on;
    }

    /// Takes what `other`, a vehicle of the same parameters, has built and this one has not:
    /// its modal forms (a Monte Carlo runs case after case on a few parameter sets, and a form
    /// costs about 2.5 million instructions, as much as 1800 road nodes) and its all-contact
    /// discretisations (a 29×29 matrix exponential each, about 0.4 million), the latter for
    /// their own step sizes only ([`StepCache::adopt`]). A form is a function of the
    /// parameters and the contact mode alone, the coefficients it keeps a function of their
    /// step length alone, a discretisation one of its step size: so the copies step with the
    /// same bits as what this vehicle would build (`adopted_modal_forms_step_as_built_ones`).
    /// Vehicles of other parameters are ignored.
    pub fn adopt_built(&mut self, other: &Truck) {
        if !self.params.same_bits(&other.params) {
            return;
        }
        self.cache.adopt(&other.cache);
        for (mine, theirs) in self.modal.iter_mut().zip(&other.modal) {
            if matches!(mine, ModalSlot::Untried) && !matches!(theirs, ModalSlot::Untried) {
                *mine = theirs.clone();
            }
        }
    }

    /// The vehicle as built, without what it adopted or built since (what the tests compare
    /// kept ones by).
    #[cfg(test)]
    pub fn as_built(mut self) -> Truck {
        self.modal.fill(ModalSlot::Untried);
        self.cache.without_adopted();
        self
    }

    /// How many contact modes' modal forms have been tried (built, or found to have none).
    pub fn modal_forms_tried(&self) -> usize {
        self.modal
            .iter()
            .filter(|m| !matches!(m, ModalSlot::Untried))
            .count()
    }

    /// The modal form of contact mode `mask` (bit i: tyre i on the road), built when first
    /// needed; `None` where the mode has none to working accuracy (the caller keeps the matrix
    /// exponential) or the reference stepping is selected.
    #[inline]
    pub fn modal(&mut self, mask: ContactSet) -> Option<&mut ModalStepper> {
        if self.reference {
            return None;
        }
        let k = mask.index();
        if matches!(self.modal[k], ModalSlot::Untried) {
            self.build_modal(mask);
        }
        match &mut self.modal[k] {
            ModalSlot::Ready(m) => Some(m),
            _ => None,
        }
    }

    /// The modal form of mode `mask` tried (once per mode and vehicle): out of line, as the
    /// walk asks for the form at every internal step.
    #[cold]
    #[inline(never)]
    fn build_modal(&mut self, mask: ContactSet) {
        let (ss, bias) = {
            let (ss, bias) = self.mode_state_space(mask);
            (ss.clone(), *bias)
        };
        self.modal[mask.index()] = match ModalStepper::new(&ss, &bias) {
            Some(m) => ModalSlot::Ready(Box::new(m)),
            None => ModalSlot::Refused,
        };
    }

    /// The tyre rows of the state in modal coordinates `eta` of mode `mask`, written into `v`:
    /// its axle displacements, and the rates of damped tyres (the entries the contact forces
    /// and compressions read), become those of `eta`, an undamped tyre's rate zero; the other
    /// entries are left as they are (nothing reads them).
    #[inline]
    pub fn tyre_view_into(&mut self, mask: ContactSet, eta: &Modal, v: &mut Vec20) {
        let damped = self.tyre_c.map(|c| c != 0.0);
        let m = self
            .modal(mask)
            .expect("a modal state exists only for a mode with a modal form");
        let rows = m.view(eta);
        for (i, j) in coord::AXLE.into_iter().enumerate() {
            v[j] = rows[i];
            v[NQ + j] = if damped[i] { rows[4 + i] } else { 0.0 };
        }
    }

    /// `to` ← the state `from` after `h` in contact mode `mask` (bit i: tyre i on the road)
    /// with road heights `u0 + u1·τ`, exactly, with the kept discretisation of `h`; `to` is
    /// unchanged on error. Inlined into the walk, which calls it at every road node.
    #[inline]
    pub fn step_in_mode_from(
        &mut self,
        from: &Vec20,
        to: &mut Vec20,
        mask: ContactSet,
        u0: &Vec4,
        u1: &Vec4,
        h: f64,
    ) -> Result<(), ModelError> {
        let d = self.mode_discretisation(mask, h)?;
        if d.apply(from, u0, u1, true, to) {
            Ok(())
        } else {
            Err(step_failed(d, mask, h))
        }
    }

    /// The kept discretisation of contact mode `mask` for steps of `h`.
    #[inline]
    fn mode_discretisation(
        &mut self,
        mask: ContactSet,
        h: f64,
    ) -> Result<&super::stepper::Discretisation, ModelError> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(ModelError::NonFinite(format!(
                "step size {h} s must be positive and finite"
            )));
        }
        Ok(if mask == ContactSet::ALL {
            self.cache.get(&self.ss, &self.bias, h)
        } else {
            let m = self.mode_model(mask);
            m.cache.get(&m.ss, &m.bias, h)
        })
    }

    /// The state after `tau` seconds in mode `mask` from `x`, without caching the
    /// discretisation (for locating contact events); `None` if it is not finite.
    pub fn state_after(
        &mut self,
        x: &Vec20,
        mask: ContactSet,
        u0: &Vec4,
        u1: &Vec4,
        tau: f64,
    ) -> Option<Vec20> {
        let (ss, bias) = if mask == ContactSet::ALL {
            (self.ss.clone(), self.bias)
        } else {
            let m = self.mode_model(mask);
            (m.ss.clone(), m.bias)
        };
        let d = super::stepper::Discretisation::new(&ss, &bias, tau);
        let mut out = Vec20::zeros();
        d.apply(x, u0, u1, true, &mut out).then_some(out)
    }

    /// The state-space matrices of contact mode `mask` (bit i: tyre i on the road) and the
    /// constant term b of `ẋ = A x + B u + E u̇ + b`.
    pub fn mode_state_space(&mut self, mask: ContactSet) -> (&StateSpace, &Vec20) {
        if mask == ContactSet::ALL {
            return (&self.ss, &self.bias);
        }
        let m = self.mode_model(mask);
        (&m.ss, &m.bias)
    }

    /// Radial stiffness (N/m) and damping (N·s/m) of tyre i.
    pub fn tyre(&self, i: usize) -> (f64, f64) {
        (self.tyre_k[i], self.tyre_c[i])
    }

    /// `ẋ` in contact mode `mask`.
    pub fn derivative_in_mode(
        &mut self,
        x: &Vec20,
        mask: ContactSet,
        u: &Vec4,
        udot: &Vec4,
    ) -> Vec20 {
        if mask == ContactSet::ALL {
            return self.derivative(x, u, udot);
        }
        let m = self.mode_model(mask);
        m.ss.a * x + m.ss.b * u + m.ss.e * udot + m.bias
    }

    /// d^k F_i / dt^k (k = 1, 2) in contact mode `mask`, for inputs linear in time; the value
    /// for a tyre off the road is meaningless (its force is zero).
    pub fn force_derivatives_in_mode(
        &mut self,
        x: &Vec20,
        mask: ContactSet,
        u: &Vec4,
        udot: &Vec4,
        order: u32,
    ) -> [f64; 4] {
        if mask == ContactSet::ALL {
            return self.force_derivatives(x, u, udot, order);
        }
        let d1 = self.derivative_in_mode(x, mask, u, udot);
        let m = self.mode_model(mask);
        let d2 = m.ss.a * d1 + m.ss.b * udot;
        std::array::from_fn(|i| {
            let j = coord::AXLE[i];
            match order {
                1 => self.tyre_k[i] * (udot[i] - d1[j]) - self.tyre_c[i] * d1[NQ + j],
                _ => -self.tyre_k[i] * d2[j] - self.tyre_c[i] * d2[NQ + j],
            }
        })
    }

    /// Tyre compression of axle group i, m: positive when the tyre presses on the road (at
    /// rest it is the static deflection F0/k).
    #[inline]
    pub fn compression(&self, x: &Vec20, u: &Vec4, i: usize) -> f64 {
        u[i] - x[coord::AXLE[i]] + self.equilibrium.contact_forces[i] / self.tyre_k[i]
    }

    /// The force tyre i would carry if in contact (may be negative), N.
    #[inline]
    pub fn contact_force(&self, x: &Vec20, u: &Vec4, udot: &Vec4, i: usize) -> f64 {
        let j = coord::AXLE[i];
        self.equilibrium.contact_forces[i]
            + self.tyre_k[i] * (u[i] - x[j])
            + self.tyre_c[i] * (udot[i] - x[NQ + j])
    }

    /// Tyre contact forces F1..F4, N, positive in compression (static + dynamic).
    #[inline]
    pub fn contact_forces(&self, x: &Vec20, z: &Vec4, zdot: &Vec4) -> [f64; 4] {
        let f0 = &self.equilibrium.contact_forces;
        std::array::from_fn(|i| {
            let j = coord::AXLE[i];
            f0[i] + self.tyre_k[i] * (z[i] - x[j]) + self.tyre_c[i] * (zdot[i] - x[NQ + j])
        })
    }

    /// `ẋ = A x + B z + E ż`, all tyres in contact. A's upper half is [0 I], so the work is
    /// one 10×28 product: `q̈ = [A B E]_lower · [x; z; ż]`, and `d/dt q = q̇` is a copy.
    pub fn derivative(&self, x: &Vec20, z: &Vec4, zdot: &Vec4) -> Vec20 {
        let mut xu = SVector::<f64, { 2 * NQ + 8 }>::zeros();
        xu.fixed_rows_mut::<{ 2 * NQ }>(0).copy_from(x);
        xu.fixed_rows_mut::<4>(2 * NQ).copy_from(z);
        xu.fixed_rows_mut::<4>(2 * NQ + 4).copy_from(zdot);
        let mut acc = Vec10::zeros();
        acc.gemv(1.0, &self.rhs_lower, &xu, 0.0);
        let mut d = Vec20::zeros();
        d.fixed_rows_mut::<NQ>(0).copy_from(&x.fixed_rows::<NQ>(NQ));
        d.fixed_rows_mut::<NQ>(NQ).copy_from(&acc);
        d
    }

    /// Time derivatives of order 1 or 2 of the state, for inputs `z + ż·t` (z̈ = 0).
    pub fn state_derivatives(&self, x: &Vec20, z: &Vec4, zdot: &Vec4) -> (Vec20, Vec20) {
        let d1 = self.derivative(x, z, zdot);
        let d2 = self.ss.a * d1 + self.ss.b * zdot;
        (d1, d2)
    }

    /// d^k F_i / dt^k for k = 1, 2 (inputs linear in time).
    pub fn force_derivatives(&self, x: &Vec20, z: &Vec4, zdot: &Vec4, order: u32) -> [f64; 4] {
        let (d1, d2) = self.state_derivatives(x, z, zdot);
        std::array::from_fn(|i| {
            let j = coord::AXLE[i];
            match order {
                1 => self.tyre_k[i] * (zdot[i] - d1[j]) - self.tyre_c[i] * d1[NQ + j],
                _ => -self.tyre_k[i] * d2[j] - self.tyre_c[i] * d2[NQ + j],
            }
        })
    }

    /// Coordinates measured from the flat-road equilibrium, m / rad.
    pub fn coordinates(x: &Vec20) -> Vec10 {
        x.fixed_rows::<NQ>(0).into_owned()
    }

    /// Number of step sizes whose discretisation is cached.
    pub fn cached_step_sizes(&self) -> usize {
        self.cache.len()
    }
}

/// Why a step of `h` in mode `mask` with discretisation `d` gave a non-finite state: the
/// all-contact discretisation itself (absurd parameters), or the state.
fn step_failed(d: &super::stepper::Discretisation, mask: ContactSet, h: f64) -> ModelError {
    if mask == ContactSet::ALL && !d.is_finite() {
        ModelError::NonFinite(format!("the exact discretisation for a step of {h} s is not finite: check the parameters (masses, stiffnesses)"))
    } else {
        ModelError::NonFinite(format!("the state became non-finite over a step of {h} s"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_road_keeps_static_forces() {
        let mut t = Truck::new(Params::default()).unwrap();
        let mut x = t.at_rest(&Vec4::zeros()).unwrap();
        let f0 = t.static_forces();
        for _ in 0..60_000 {
            t.step(&mut x, &Vec4::zeros(), &Vec4::zeros(), 1e-3)
                .unwrap();
        }
        let f = t.contact_forces(&x, &Vec4::zeros(), &Vec4::zeros());
        for i in 0..4 {
            assert!((f[i] - f0[i]).abs() < 1e-9 * f0[i]);
        }
    }

    #[test]
    fn constant_raised_road_settles_to_the_same_forces() {
        let mut t = Truck::new(Params::default()).unwrap();
        let mut x = Vec20::zeros();
        let z = Vec4::repeat(0.02);
        for _ in 0..60_000 {
            t.step(&mut x, &z, &Vec4::zeros(), 1e-3).unwrap();
        }
        let f = t.contact_forces(&x, &z, &Vec4::zeros());
        let f0 = t.static_forces();
        for i in 0..4 {
            assert!(
                (f[i] - f0[i]).abs() < 1e-6 * f0[i],
                "{i}: {} vs {}",
                f[i],
                f0[i]
            );
        }
        let rest = t.at_rest(&z).unwrap();
        let dev = (rest - x).abs().max();
        assert!(dev < 1e-9, "deviation from rest {dev}");
    }

    #[test]
    fn refuses_bad_parameters_and_non_positive_steps() {
        let e = Truck::new(Params {
            m_ur: -1.0,
            ..Params::default()
        })
        .unwrap_err();
        assert!(e.to_string().contains("m_ur = -1"), "{e}");
        let mut t = Truck::new(Params::default()).unwrap();
        let mut x = Vec20::zeros();
        assert!(t.step(&mut x, &Vec4::zeros(), &Vec4::zeros(), 0.0).is_err());
        assert!(t
            .step(&mut x, &Vec4::zeros(), &Vec4::zeros(), f64::NAN)
            .is_err());
        assert!(t
            .step(&mut x, &Vec4::repeat(f64::INFINITY), &Vec4::zeros(), 1e-3)
            .is_err());
        assert_eq!(x, Vec20::zeros());
    }

    #[test]
    fn force_derivatives_match_finite_differences() {
        let p = Params {
            Dwr: 3000.0,
            ..Params::default()
        };
        let mut t = Truck::new(p).unwrap();
        let mut x = Vec20::zeros();
        let z = Vec4::new(0.01, 0.02, -0.01, 0.0);
        let zd = Vec4::new(0.1, -0.2, 0.0, 0.05);
        t.step(&mut x, &z, &zd, 0.05).unwrap();
        let z1 = z + zd * 0.05;
        let h = 1e-5;
        let f = |t: &mut Truck, dt: f64| {
            let mut y = x;
            if dt > 0.0 {
                t.step(&mut y, &z1, &zd, dt).unwrap();
            }
            t.contact_forces(&y, &(z1 + zd * dt), &zd)
        };
        let (f0, f1, f2) = (f(&mut t, 0.0), f(&mut t, h), f(&mut t, 2.0 * h));
        let d1 = t.force_derivatives(&x, &z1, &zd, 1);
        let d2 = t.force_derivatives(&x, &z1, &zd, 2);
        for i in 0..4 {
            let fd1 = (-3.0 * f0[i] + 4.0 * f1[i] - f2[i]) / (2.0 * h);
            let fd2 = (f0[i] - 2.0 * f1[i] + f2[i]) / (h * h);
            assert!(
                (fd1 - d1[i]).abs() <= 1e-4 * d1[i].abs().max(1e3),
                "{i}: {fd1} vs {}",
                d1[i]
            );
            assert!(
                (fd2 - d2[i]).abs() <= 2e-2 * d2[i].abs().max(1e5),
                "{i}: {fd2} vs {}",
                d2[i]
            );
        }
    }
}
