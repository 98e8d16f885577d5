//! Exact discretisation of `ẋ = A x + B u(t) + E u̇ + b` over a step of length h, for inputs
//! that vary linearly over the step, `u(τ) = u0 + u1·τ`:
//!
//! `x(h) = Φ x(0) + Γ0 u0 + Γ1 u1 + γ`, read off `exp(M h)` of the augmented matrix
//! ```text
//!       x    u    u1   1
//! M = [ A    B    E    b ]   x
//!     [ 0    0    I    0 ]   u   (u̇ = u1)
//!     [ 0    0    0    0 ]   u1
//!     [ 0    0    0    0 ]   1
//! ```
//! Held inputs are the case u1 = 0. There is no step-size limit and no truncation error.
//!
//! This form costs a 29×29 matrix exponential per step length and then one matrix–vector
//! product per step: it serves the lengths that recur (the communication step, a road's node
//! interval). A length of its own goes to [`super::modal_step`], the same solution in modal
//! coordinates, and this form is the tests' reference for that one.

use nalgebra::DMatrix;

use super::assembly::{Mat20, Mat20x4, StateSpace, Vec20, Vec4, NU, NX};
use super::kernel;

/// Φ, Γ0, Γ1, γ for one step size.
#[derive(Clone, Debug)]
pub struct Discretisation {
    pub h: f64,
    pub phi: Mat20,
    pub gamma0: Mat20x4,
    pub gamma1: Mat20x4,
    pub offset: Vec20,
}

impl Discretisation {
    pub fn new(ss: &StateSpace, bias: &Vec20, h: f64) -> Self {
        let n = NX + 2 * NU + 1;
        let mut m = DMatrix::<f64>::zeros(n, n);
        m.view_mut((0, 0), (NX, NX)).copy_from(&ss.a);
        m.view_mut((0, NX), (NX, NU)).copy_from(&ss.b);
        m.view_mut((0, NX + NU), (NX, NU)).copy_from(&ss.e);
        m.view_mut((0, n - 1), (NX, 1)).copy_from(bias);
        for i in 0..NU {
            m[(NX + i, NX + NU + i)] = 1.0;
        }
        let ex = (m * h).exp();
        // A finite discretisation is checked by the caller (`is_finite`).
        Self {
            h,
            phi: ex.fixed_view::<NX, NX>(0, 0).into_owned(),
            gamma0: ex.fixed_view::<NX, NU>(0, NX).into_owned(),
            gamma1: ex.fixed_view::<NX, NU>(0, NX + NU).into_owned(),
            offset: ex.fixed_view::<NX, 1>(0, n - 1).into_owned(),
        }
    }

    /// `out = Φ x + Γ0 u0 + Γ1 u1 + γ`; the u1 terms are skipped when `with_u1` is false.
    /// Returns whether the result is finite (`out` is unchanged if it is not). The same bits
    /// as [`Discretisation::step`] of a copy of x.
    #[inline]
    pub fn apply(&self, x: &Vec20, u0: &Vec4, u1: &Vec4, with_u1: bool, out: &mut Vec20) -> bool {
        kernel::affine_from(self, x, out, u0, u1, with_u1)
    }

    /// Whether every entry is finite (an absurd parameter set can overflow the exponential).
    pub fn is_finite(&self) -> bool {
        self.phi
            .iter()
            .chain(self.gamma0.iter())
            .chain(self.gamma1.iter())
            .chain(self.offset.iter())
            .all(|v| v.is_finite())
    }

    /// `x ← Φ x + Γ0 u0 + Γ1 u1 + γ`, in place. Returns false, leaving `x` unchanged, if the
    /// result is not finite. The product is [`kernel::affine`]: the same bits on every x86-64
    /// CPU, in half the instructions where AVX is there.
    #[inline]
    pub fn step(&self, x: &mut Vec20, u0: &Vec4, u1: &Vec4, with_u1: bool) -> bool {
        kernel::affine(self, x, u0, u1, with_u1)
    }
}

/// Discretisations for the last few step sizes, so that variable communication steps and a
/// master that alternates two step sizes cost one matrix exponential per new size only.
#[derive(Clone, Debug, Default)]
pub struct StepCache {
    entries: Vec<Discretisation>,
    /// Per entry: taken from another vehicle's cache ([`StepCache::adopt`]); such an entry
    /// serves its own step size only, not those within [`SAME_H`] of it, so that a case's
    /// bits do not depend on which case ran before it.
    adopted: Vec<bool>,
    next: usize,
    /// The entry the last look-up found for its step size exactly, or the last one made: the
    /// one `get_slow` returns for that size (its first match) as long as no entry is replaced
    /// or removed, each of which sets this anew. A step of two sizes (a road node interval
    /// split in two parts, besides a first entry of another size) then finds its own without
    /// the scan.
    last: usize,
}

/// Step sizes that agree to this relative tolerance share one discretisation: a master's
/// rounding of h (t_{n+1} − t_n) must not force a new exponential every step, and the
/// resulting error (relative 1e-13 of the step) is far below anything measurable.
const SAME_H: f64 = 1e-13;
const CAPACITY: usize = 8;

impl StepCache {
    pub fn clear(&mut self) {
        self.entries.clear();
        self.adopted.clear();
        self.next = 0;
        self.last = 0;
    }

    /// Takes the discretisations of `other` (a cache of the same system) for step sizes this
    /// one has none of, into its free places: a discretisation is a function of the system and
    /// the step size alone, so a copy is what computing it would give.
    pub fn adopt(&mut self, other: &StepCache) {
        for d in &other.entries {
            if self.entries.len() == CAPACITY {
                break;
            }
            if !self.entries.iter().any(|e| e.h.to_bits() == d.h.to_bits()) {
                self.entries.push(d.clone());
                self.adopted.push(true);
            }
        }
    }

    /// Forgets the adopted entries (the cache as this vehicle's own steps made it).
    #[cfg(test)]
    pub fn without_adopted(&mut self) {
        let mut adopted = self.adopted.iter();
        self.entries.retain(|_| adopted.next() == Some(&false));
        self.adopted.retain(|a| !a);
        self.next = 0;
        self.last = 0;
    }

    #[inline]
    pub fn get(&mut self, ss: &StateSpace, bias: &Vec20, h: f64) -> &Discretisation {
        // Fast path: a constant step size.
        if self.entries.first().is_some_and(|d| d.h == h) {
            return &self.entries[0];
        }
        if self.entries.get(self.last).is_some_and(|d| d.h == h) {
            return &self.entries[self.last];
        }
        self.get_slow(ss, bias, h)
    }

    #[inline(never)]
    fn get_slow(&mut self, ss: &StateSpace, bias: &Vec20, h: f64) -> &Discretisation {
        if let Some(i) = self.entries.iter().zip(&self.adopted).position(|(d, &a)| {
            if a {
                d.h == h
            } else {
                (d.h - h).abs() <= SAME_H * h
            }
        }) {
            if self.entries[i].h == h {
                self.last = i;
            }
            return &self.entries[i];
        }
        let d = Discretisation::new(ss, bias, h);
        let slot = if self.entries.len() < CAPACITY {
            self.entries.push(d);
            self.adopted.push(false);
            self.entries.len() - 1
        } else {
            let s = self.next;
            self.entries[s] = d;
            self.adopted[s] = false;
            self.next = (s + 1) % CAPACITY;
            s
        };
        self.last = slot;
        &self.entries[slot]
    }

    pub fn len(&self) -> usize {
        self.entries.len()
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::truck::assembly::assemble;
    use crate::truck::params::Params;

    /// Classical RK4 with a tiny step, as an independent reference for the exponential.
    fn rk4(ss: &StateSpace, x0: &Vec20, u0: &Vec4, u1: &Vec4, h: f64, n: usize) -> Vec20 {
        let f = |t: f64, x: &Vec20| ss.a * x + ss.b * (u0 + u1 * t) + ss.e * u1;
        let dt = h / n as f64;
        let mut x = *x0;
        for k in 0..n {
            let t = k as f64 * dt;
            let k1 = f(t, &x);
            let k2 = f(t + dt / 2.0, &(x + k1 * (dt / 2.0)));
            let k3 = f(t + dt / 2.0, &(x + k2 * (dt / 2.0)));
            let k4 = f(t + dt, &(x + k3 * dt));
            x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0);
        }
        x
    }

    #[test]
    fn exponential_step_matches_fine_rk4_with_ramp_inputs() {
        let p = Params {
            Dwf: 2000.0,
            ..Params::default()
        }; // exercise the E·u̇ path
        let ss = assemble(&p, [true; 4]).state_space();
        let x0 = Vec20::from_fn(|i, _| 1e-3 * ((i as f64) * 0.7).sin());
        let u0 = Vec4::new(0.01, -0.02, 0.005, 0.0);
        let u1 = Vec4::new(0.3, 0.0, -0.1, 0.2);
        for h in [1e-3, 1e-2, 5e-2] {
            let d = Discretisation::new(&ss, &Vec20::zeros(), h);
            let mut out = Vec20::zeros();
            d.apply(&x0, &u0, &u1, true, &mut out);
            let r = rk4(&ss, &x0, &u0, &u1, h, (h / 2e-6) as usize);
            let err = (out - r).abs().max() / r.abs().max();
            assert!(err < 1e-9, "h = {h}: relative error {err}");
        }
    }

    #[test]
    fn in_place_step_equals_apply_and_refuses_non_finite() {
        let ss = assemble(&Params::default(), [true; 4]).state_space();
        let d = Discretisation::new(&ss, &Vec20::from_fn(|i, _| i as f64), 2e-3);
        let x = Vec20::from_fn(|i, _| (i as f64 * 1.3).cos());
        let (u0, u1) = (
            Vec4::new(0.1, 0.2, -0.3, 0.4),
            Vec4::new(1.0, -2.0, 0.5, 0.0),
        );
        for with_u1 in [false, true] {
            let mut a = Vec20::zeros();
            d.apply(&x, &u0, &u1, with_u1, &mut a);
            let mut b = x;
            assert!(d.step(&mut b, &u0, &u1, with_u1));
            // One product, from x or in place: the same bits.
            assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits));
        }
        let mut bad = Vec20::repeat(1.0);
        bad[3] = f64::INFINITY;
        let keep = bad;
        assert!(!d.step(&mut bad, &Vec4::zeros(), &Vec4::zeros(), false));
        assert_eq!(bad.map(f64::to_bits), keep.map(f64::to_bits));
        let mut out = Vec20::repeat(2.0);
        assert!(!d.apply(&bad, &Vec4::zeros(), &Vec4::zeros(), false, &mut out));
        assert_eq!(out, Vec20::repeat(2.0), "apply leaves `out` as it was");
    }

    /// An adopted discretisation serves its own step size, bit for bit, and no other: a step
    /// size within SAME_H of it gets its own (what a cache without it would compute), while
    /// the cache's own entries keep serving rounded step sizes.
    #[test]
    fn adopted_entries_serve_their_own_step_size_only() {
        let ss = assemble(&Params::default(), [true; 4]).state_space();
        let b = Vec20::zeros();
        let mut theirs = StepCache::default();
        theirs.get(&ss, &b, 2e-3);
        let mut mine = StepCache::default();
        mine.get(&ss, &b, 1e-3);
        mine.adopt(&theirs);
        assert_eq!(mine.len(), 2);
        let want = Discretisation::new(&ss, &b, 2e-3);
        assert_eq!(mine.get(&ss, &b, 2e-3).phi, want.phi);
        // 2e-3 rounded: an own entry would serve it; the adopted one must not.
        let near = 2e-3 * (1.0 + 1e-14);
        assert_ne!(near, 2e-3);
        assert_eq!(mine.get(&ss, &b, near).h, near);
        assert_eq!(mine.len(), 3);
        // The own entry of 1e-3 still serves a rounded 1e-3.
        assert_eq!(mine.get(&ss, &b, 0.3 - 0.299).h, 1e-3);
        mine.without_adopted();
        assert_eq!(mine.len(), 2);
        assert!(mine.entries.iter().all(|d| d.h != 2e-3));
    }

    /// The look-up of the last size found gives what the scan gives (its first match), through
    /// insertions, replacements once full, rounded sizes, adopted entries and their removal:
    /// random sizes from a few, some rounded, against that rule applied here to the entries.
    #[test]
    fn the_last_size_found_is_the_first_match() {
        let ss = assemble(&Params::default(), [true; 4]).state_space();
        let b = Vec20::zeros();
        let mut theirs = StepCache::default();
        for h in [7e-4, 1.1e-3] {
            theirs.get(&ss, &b, h);
        }
        let sizes = [
            1e-3, 5e-4, 7e-4, 7.2e-4, 1.44e-3, 2e-4, 3e-4, 4e-4, 6e-4, 8e-4, 9e-4,
        ];
        let mut c = StepCache::default();
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut rnd = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for n in 0..400 {
            if n == 50 {
                c.adopt(&theirs);
            }
            if n == 300 {
                c.without_adopted();
            }
            let mut h = sizes[(rnd() % sizes.len() as u64) as usize];
            if rnd() % 4 == 0 {
                h *= 1.0 + 1e-14;
            }
            let want = c
                .entries
                .iter()
                .zip(&c.adopted)
                .position(|(d, &a)| {
                    if a {
                        d.h == h
                    } else {
                        (d.h - h).abs() <= SAME_H * h
                    }
                })
                .map(|i| c.entries[i].h.to_bits());
            let got = c.get(&ss, &b, h).h.to_bits();
            assert_eq!(got, want.unwrap_or(h.to_bits()), "look-up {n} of {h}");
        }
    }

    #[test]
    fn cache_reuses_rounded_step_sizes() {
        let ss = assemble(&Params::default(), [true; 4]).state_space();
        let mut c = StepCache::default();
        c.get(&ss, &Vec20::zeros(), 1e-3);
        c.get(&ss, &Vec20::zeros(), 0.3 - 0.299); // 1e-3 with rounding
        assert_eq!(c.len(), 1);
        for k in 1..=20 {
            c.get(&ss, &Vec20::zeros(), k as f64 * 1e-4);
        }
        assert_eq!(c.len(), CAPACITY);
    }
}
