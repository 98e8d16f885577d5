//! Exact steps of any length in modal coordinates, for one contact mode.
//!
//! With `A = V Λ V⁻¹` (Λ diagonal: the eigenvalues, complex-conjugate pairs and real ones), the
//! state `x = V η` decouples into scalar equations `η̇ₛ = λₛ ηₛ + gₛ(τ)`. For an input that is
//! linear over the step, `u(τ) = u0 + u1·τ` (so `u̇ = u1`), the forcing is `g0 + g1·τ` with
//! `g0 = V⁻¹(B u0 + E u1 + b)` and `g1 = V⁻¹ B u1`, and the exact solution after τ is
//!
//! ```text
//! ηₛ(τ) = e^{λτ} ηₛ(0) + τ φ₁(λτ) g0ₛ + τ² φ₂(λτ) g1ₛ,   φ₁(z) = (e^z − 1)/z,  φ₂(z) = (e^z − 1 − z)/z²
//! ```
//!
//! — the same trajectory as the matrix exponential of [`super::stepper`], but a step of a new
//! length costs a few scalar exponentials instead of a 29×29 matrix exponential. That is what
//! makes a communication step that ends between two road nodes as cheap as one that ends on a
//! node.
//!
//! A real state needs only one eigenvalue of each conjugate pair: `x = Σ wₛ Re(vₛ ηₛ)` with
//! weight 2 for a pair and 1 for a real eigenvalue.
//!
//! With a tyre off the road the vehicle has motions that no spring or damper resists (a
//! direction r with K r = 0 and C r = 0): the zero eigenvalue is then double with one
//! eigenvector, a Jordan block, and has no modal form. Each such direction is kept as a pair of
//! real coordinates, `x ∋ α [r; 0] + β [0; r]` with `α̇ = β + g_α`, `β̇ = g_β`, whose exact
//! solution under a linear input is a cubic in τ. A mode whose eigenvector matrix is still
//! ill-conditioned is refused by [`ModalStepper::new`]; the caller keeps the matrix exponential
//! there.

use multiversion::multiversion;
use nalgebra::{Complex, SMatrix, SVector};

use super::assembly::{Mat20, StateSpace, Vec20, Vec4, NQ, NU, NX};
use super::elements::coord;

/// Calls `f::<W, T>(args)`: W the slot count n rounded up to a multiple of four, T the slots
/// whose imaginary parts are computed: W − 4 where the last four slots are real eigenvalues or
/// padding (`real_tail`: their imaginary parts are exact zeros, and so is everything computed
/// from them; the terms they would add are zeros, which change no sum), else W.
macro_rules! by_widths {
    ($n:expr, $tail:expr, $f:ident($($a:expr),*)) => {
        match ($n, $tail) {
            (0..=4, false) => $f::<4, 4>($($a),*),
            (0..=4, true) => $f::<4, 0>($($a),*),
            (5..=8, false) => $f::<8, 8>($($a),*),
            (5..=8, true) => $f::<8, 4>($($a),*),
            (9..=12, false) => $f::<12, 12>($($a),*),
            (9..=12, true) => $f::<12, 8>($($a),*),
            (13..=16, false) => $f::<16, 16>($($a),*),
            (13..=16, true) => $f::<16, 12>($($a),*),
            (_, false) => $f::<NX, NX>($($a),*),
            (_, true) => $f::<NX, 16>($($a),*),
        }
    };
}

type C64 = Complex<f64>;
type CMat20 = SMatrix<C64, NX, NX>;
type CVec20 = SVector<C64, NX>;

/// Modal coordinates: one complex number per slot (an eigenvalue with non-negative imaginary
/// part), real and imaginary parts apart so that the loops over slots vectorise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Modal {
    pub re: [f64; NX],
    pub im: [f64; NX],
    /// Free body motions (Jordan blocks of the zero eigenvalue): displacement α and rate β
    /// along each rigid direction.
    pub alpha: [f64; NQ],
    pub beta: [f64; NQ],
}

impl Modal {
    pub const ZERO: Modal = Modal {
        re: [0.0; NX],
        im: [0.0; NX],
        alpha: [0.0; NQ],
        beta: [0.0; NQ],
    };
}

/// `e^{λτ}`, `τφ₁(λτ)` and `τ²φ₂(λτ)` of every slot for one step length τ.
#[derive(Clone, Debug)]
struct Coefficients {
    tau: f64,
    /// The node interval of the table they came from (0: computed exactly).
    table: f64,
    e_re: [f64; NX],
    e_im: [f64; NX],
    a1_re: [f64; NX],
    a1_im: [f64; NX],
    a2_re: [f64; NX],
    a2_im: [f64; NX],
}

/// Where a step's coefficients are held ([`ModalStepper::coefficients`]).
#[derive(Clone, Copy)]
enum At {
    Kept(usize),
    Fraction,
}

/// Step lengths whose coefficients are kept: a road step uses the node interval and the
/// communication step (and the bisections' ends); its fractions of a node interval are held
/// apart ([`ModalStepper::fraction`]).
const KEPT: usize = 4;

/// Below this |λτ| the φ functions are summed as series (their closed forms cancel there:
/// the relative error of φ₂'s is about ε/|λτ|², 6e-15 here).
const SERIES_BELOW: f64 = 0.2;

/// Entries of a node interval's table of coefficients ([`Fractions`]) after the zero length:
/// a fraction δ past an entry is then at most dt/32, and its series (at |λδ| ≤ 0.02 on a road
/// at 1 ms node intervals) needs 6 or 7 terms.
const FRACTION_ENTRIES: usize = 32;

/// The rows of x that [`ModalStepper::view`] forms: the axle groups' displacements, then their
/// rates (coordinate order of [`coord::AXLE`]).
pub const VIEW_ROWS: [usize; VIEW] = {
    let mut r = [0; VIEW];
    let mut i = 0;
    while i < 4 {
        r[i] = coord::AXLE[i];
        r[4 + i] = NQ + coord::AXLE[i];
        i += 1;
    }
    r
};
pub const VIEW: usize = 8;

/// Largest admissible condition number of the eigenvector matrix: the modal step's rounding
/// error is about this times the machine epsilon relative to the state.
const MAX_CONDITION: f64 = 1e6;

/// One free body motion of a contact mode (see the module notes).
#[derive(Clone, Debug)]
struct Rigid {
    r: [f64; NQ],
    t_alpha: [f64; NX],
    t_beta: [f64; NX],
    b_alpha: [f64; NU],
    b_beta: [f64; NU],
    e_alpha: [f64; NU],
    e_beta: [f64; NU],
    bias_alpha: f64,
    bias_beta: f64,
}

/// One contact mode's dynamics in modal form, with the transformations in and out.
#[derive(Clone, Debug)]
pub struct ModalStepper {
    /// Number of slots: real eigenvalues plus one per conjugate pair.
    n: usize,
    /// Whether the last four slots of the loops' width (n rounded up to a multiple of four)
    /// hold real eigenvalues or padding only: their imaginary parts are then exact zeros, and
    /// the loops leave them out ([`by_widths!`]; a truck with all tyres down has its four real
    /// eigenvalues, the tyres' overdamped motions, last).
    real_tail: bool,
    lam_re: [f64; NX],
    lam_im: [f64; NX],
    /// The largest |λ|, 1/s.
    lam_max: f64,
    /// 1/λ (zero for a zero eigenvalue, whose φ functions are always summed as series).
    inv_re: [f64; NX],
    inv_im: [f64; NX],
    /// η = T x, column j of T (the slots' rows of V⁻¹) at `t_re[j]`, `t_im[j]`.
    t_re: [[f64; NX]; NX],
    t_im: [[f64; NX]; NX],
    /// V⁻¹B and V⁻¹E, column i at `[i]`, and V⁻¹b.
    pb_re: [[f64; NX]; NU],
    pb_im: [[f64; NX]; NU],
    pe_re: [[f64; NX]; NU],
    pe_im: [[f64; NX]; NU],
    has_e: bool,
    bias_re: [f64; NX],
    bias_im: [f64; NX],
    /// x = Σₛ back_re[s]·η_re[s] + back_im[s]·η_im[s]: column s is wₛ Re vₛ and −wₛ Im vₛ.
    back_re: [[f64; NX]; NX],
    back_im: [[f64; NX]; NX],
    /// The rows [`VIEW_ROWS`] of `back_re` and `back_im`, slot after slot: what the contact
    /// forces read, in one pass over the slots ([`ModalStepper::view`]).
    view_re: [[f64; VIEW]; NX],
    view_im: [[f64; VIEW]; NX],
    /// The free body motions: their directions r (coordinates, unit length), the rows of V⁻¹
    /// giving α and β (column j at `[j]`), and the projections of B, E and b on them.
    rigid: Vec<Rigid>,
    kept: Vec<Coefficients>,
    /// The last fraction of a node interval taken from the table: a length of its own (a
    /// communication step's end between two nodes), seldom met again bit for bit, kept apart
    /// so that it does not push a recurring length out of `kept`.
    fraction: Coefficients,
    /// Which entry of `kept` to replace next (least recently used first).
    age: [u64; KEPT],
    clock: u64,
    /// The coefficients of the lengths within one road node interval (the fractions of a
    /// communication step that ends between two nodes), by table.
    fractions: Option<Box<Fractions>>,
    /// A hash of the bits of what gives modal coordinates their meaning (eigenvalues, the
    /// transformations in and out): modal coordinates kept in an FMU state are read only by
    /// the form they were computed in ([`ModalStepper::form`]).
    form: u64,
}

/// The coefficients of every step length in [0, dt) from a table of the exact ones at
/// `j·dt/N` and the composition of two lengths (first a, then δ):
///
/// ```text
/// e(a+δ) = e(δ) e(a),   a1(a+δ) = e(δ) a1(a) + a1(δ),   a2(a+δ) = e(δ) a2(a) + a2(δ) + a·a1(δ)
/// ```
///
/// with δ ∈ [0, dt/N) by its series (a few terms, as |λδ| is small). A step of a length of its
/// own then costs a few complex products per slot instead of a complex exponential; and the
/// result is a function of the length and of dt alone (the table is), so that a step redone
/// after an FMU state was set again gives the same bits. No term cancels: every one is of the
/// sign of the whole for small |λ|, and the table's entries are exact to rounding.
#[derive(Clone, Debug)]
struct Fractions {
    dt: f64,
    /// Entry spacing dt/N and its inverse.
    ds: f64,
    per: f64,
    /// Terms of the series of φ₂ at the largest |λ|·ds.
    terms: usize,
    at: Vec<Coefficients>,
}

impl ModalStepper {
    /// The modal form of `ẋ = A x + B u + E u̇ + b`, or `None` if A is not diagonalisable to
    /// working accuracy (a defective or nearly defective eigenvalue, or an eigen-solver that
    /// does not converge).
    pub fn new(ss: &StateSpace, bias: &Vec20) -> Option<Self> {
        let lambdas = super::modal::eigenvalues(&ss.a)?;
        let scale = lambdas
            .iter()
            .map(|l| l.norm())
            .fold(0.0, f64::max)
            .max(f64::MIN_POSITIVE);
        let rigid_dirs = rigid_directions(&ss.a)?;
        let m2 = 2 * rigid_dirs.len();
        // The eigenvalues come sorted by modulus: the 2m smallest are the free motions' double
        // zeros (computed as a split pair of size ~√ε·scale, the sensitivity of a Jordan block).
        if lambdas[..m2].iter().any(|l| l.norm() > 1e-5 * scale)
            || lambdas[m2..].iter().any(|l| l.norm() <= 1e-5 * scale)
        {
            return None;
        }
        // Slots: real eigenvalues and the upper member of each pair. An eigenvalue counts as
        // real when its imaginary part is at rounding level (the Schur form may leave 1e-17).
        let real_tol = 1e-12 * scale;
        let mut slots: Vec<(C64, bool)> = Vec::new();
        let (mut upper, mut lower) = (0, 0);
        for &l in &lambdas[m2..] {
            if l.im.abs() <= real_tol {
                slots.push((C64::new(l.re, 0.0), false));
            } else if l.im > 0.0 {
                slots.push((l, true));
                upper += 1;
            } else {
                lower += 1;
            }
        }
        if upper != lower {
            return None;
        }
        // Right eigenvectors by inverse iteration: the columns of V, pairs with their conjugates.
        let mut v = CMat20::zeros();
        let mut col = 0;
        let ac = ss.a.map(|a| C64::new(a, 0.0));
        for &(l, pair) in &slots {
            let vec = eigenvector(&ac, l, scale)?;
            v.set_column(col, &vec);
            col += 1;
            if pair {
                v.set_column(col, &vec.map(|c| c.conj()));
                col += 1;
            }
        }
        for r in &rigid_dirs {
            for j in 0..NQ {
                v[(j, col)] = C64::new(r[j], 0.0);
                v[(NQ + j, col + 1)] = C64::new(r[j], 0.0);
            }
            col += 2;
        }
        debug_assert_eq!(col, NX);
        // Balance before inverting: with the rates scaled by 1/s (s the geometric mean of the
        // eigenvalue moduli, ~40 1/s here) positions and rates are of one size in every
        // eigenvector, and V's condition number drops from 8.5e3 to 2e2; the inverse and the
        // transformations are computed in that scaling and mapped back exactly (s is rounded
        // to a power of two).
        let moduli: Vec<f64> = slots
            .iter()
            .map(|(l, _)| l.norm())
            .filter(|&m| m > 0.0)
            .collect();
        let s_rate = if moduli.is_empty() {
            1.0
        } else {
            let (lo, hi) = moduli.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &m| {
                (lo.min(m), hi.max(m))
            });
            (lo * hi).sqrt().log2().round().exp2()
        };
        for c in 0..NX {
            for r in NQ..NX {
                v[(r, c)] /= s_rate;
            }
            // Eigenvectors to unit length; the free motions' columns [r; 0], [0; r] keep theirs
            // (their Jordan chain fixes the relative scale).
            if c < NX - m2 {
                let nrm = v.column(c).norm();
                v.column_mut(c).unscale_mut(nrm);
            }
        }
        let vinv_b = v.try_inverse()?;
        let cond = norm_inf(&v) * norm_inf(&vinv_b);
        if !(cond <= MAX_CONDITION) {
            return None;
        }
        // Back to physical rows and columns: V = D V_b, V⁻¹ = V_b⁻¹ D⁻¹ with D = diag(1, s).
        let mut vinv = vinv_b;
        for r in NQ..NX {
            for c in 0..NX {
                v[(r, c)] *= s_rate;
                vinv[(c, r)] /= s_rate;
            }
        }
        // The decomposition must reproduce A: the residual of A V − V Λ, relative.
        let mut lam_full = CVec20::zeros();
        {
            let mut c = 0;
            for &(l, pair) in &slots {
                lam_full[c] = l;
                c += 1;
                if pair {
                    lam_full[c] = l.conj();
                    c += 1;
                }
            }
        }
        let mut jordan = CMat20::from_diagonal(&lam_full);
        for k in 0..rigid_dirs.len() {
            let c = NX - m2 + 2 * k;
            jordan[(c, c + 1)] = C64::new(1.0, 0.0);
        }
        let resid = ac * v - v * jordan;
        if !(norm_inf(&resid) <= 1e-11 * scale * norm_inf(&v)) {
            return None;
        }

        let n = slots.len();
        let width = n.div_ceil(4) * 4;
        let mut m = ModalStepper {
            n,
            real_tail: width >= 4 && slots[width - 4..].iter().all(|&(_, pair)| !pair),
            lam_re: [0.0; NX],
            lam_im: [0.0; NX],
            lam_max: slots.iter().map(|(l, _)| l.norm()).fold(0.0, f64::max),
            inv_re: [0.0; NX],
            inv_im: [0.0; NX],
            t_re: [[0.0; NX]; NX],
            t_im: [[0.0; NX]; NX],
            pb_re: [[0.0; NX]; NU],
            pb_im: [[0.0; NX]; NU],
            pe_re: [[0.0; NX]; NU],
            pe_im: [[0.0; NX]; NU],
            has_e: ss.e.iter().any(|&v| v != 0.0),
            bias_re: [0.0; NX],
            bias_im: [0.0; NX],
            back_re: [[0.0; NX]; NX],
            back_im: [[0.0; NX]; NX],
            view_re: [[0.0; VIEW]; NX],
            view_im: [[0.0; VIEW]; NX],
            rigid: Vec::new(),
            kept: Vec::with_capacity(KEPT),
            fraction: Coefficients::zero(f64::NAN),
            age: [0; KEPT],
            clock: 0,
            fractions: None,
            form: 0,
        };
        let bc = ss.b.map(|a| C64::new(a, 0.0));
        let ec = ss.e.map(|a| C64::new(a, 0.0));
        let pb = vinv * bc;
        let pe = vinv * ec;
        let pbias = vinv * bias.map(|a| C64::new(a, 0.0));
        let mut c = 0;
        for (s, &(l, pair)) in slots.iter().enumerate() {
            m.lam_re[s] = l.re;
            m.lam_im[s] = l.im;
            if l.norm() > 0.0 {
                let inv = l.inv();
                m.inv_re[s] = inv.re;
                m.inv_im[s] = inv.im;
            }
            for j in 0..NX {
                m.t_re[j][s] = vinv[(c, j)].re;
                m.t_im[j][s] = vinv[(c, j)].im;
            }
            for i in 0..NU {
                m.pb_re[i][s] = pb[(c, i)].re;
                m.pb_im[i][s] = pb[(c, i)].im;
                m.pe_re[i][s] = pe[(c, i)].re;
                m.pe_im[i][s] = pe[(c, i)].im;
            }
            m.bias_re[s] = pbias[c].re;
            m.bias_im[s] = pbias[c].im;
            let w = if pair { 2.0 } else { 1.0 };
            for r in 0..NX {
                m.back_re[s][r] = w * v[(r, c)].re;
                m.back_im[s][r] = -w * v[(r, c)].im;
            }
            if !pair {
                // A real eigenvalue's coordinate stays real: drop the rounding-level imaginary
                // parts of its row and column so that it does.
                for j in 0..NX {
                    m.t_im[j][s] = 0.0;
                }
                for i in 0..NU {
                    m.pb_im[i][s] = 0.0;
                    m.pe_im[i][s] = 0.0;
                }
                m.bias_im[s] = 0.0;
                for r in 0..NX {
                    m.back_im[s][r] = 0.0;
                }
            }
            for (v, &r) in VIEW_ROWS.iter().enumerate() {
                m.view_re[s][v] = m.back_re[s][r];
                m.view_im[s][v] = m.back_im[s][r];
            }
            c += if pair { 2 } else { 1 };
        }
        for (k, r) in rigid_dirs.iter().enumerate() {
            let (a, b) = (NX - m2 + 2 * k, NX - m2 + 2 * k + 1);
            m.rigid.push(Rigid {
                r: *r,
                t_alpha: std::array::from_fn(|j| vinv[(a, j)].re),
                t_beta: std::array::from_fn(|j| vinv[(b, j)].re),
                b_alpha: std::array::from_fn(|i| pb[(a, i)].re),
                b_beta: std::array::from_fn(|i| pb[(b, i)].re),
                e_alpha: std::array::from_fn(|i| pe[(a, i)].re),
                e_beta: std::array::from_fn(|i| pe[(b, i)].re),
                bias_alpha: pbias[a].re,
                bias_beta: pbias[b].re,
            });
        }
        m.form = m.fingerprint();
        Some(m)
    }

    /// See [`ModalStepper::form`].
    fn fingerprint(&self) -> u64 {
        let mut bytes = Vec::with_capacity(8 * (2 * NX + 4 * NX * NX + 1));
        let rows = self
            .t_re
            .iter()
            .chain(&self.t_im)
            .chain(&self.back_re)
            .chain(&self.back_im);
        for v in self.lam_re.iter().chain(&self.lam_im).chain(rows.flatten()) {
            bytes.extend_from_slice(&v.to_le_bytes());
        }
        bytes.extend_from_slice(&(self.n as u64).to_le_bytes());
        crate::fmi::variables::fnv1a(0xcbf2_9ce4_8422_2325, &bytes)
    }

    /// The fingerprint of this modal form: equal for forms that give the same modal
    /// coordinates the same meaning (the same vehicle, built by the same code).
    #[inline]
    pub fn form(&self) -> u64 {
        self.form
    }

    /// Number of free body motions (Jordan blocks).
    pub fn free_motions(&self) -> usize {
        self.rigid.len()
    }

    /// Number of modal slots (real eigenvalues plus conjugate pairs).
    pub fn slots(&self) -> usize {
        self.n
    }

    /// η = V⁻¹ x.
    pub fn to_modal(&self, x: &Vec20) -> Modal {
        let mut out = Modal::ZERO;
        self.to_modal_into(x, &mut out);
        out
    }

    /// [`ModalStepper::to_modal`] into `out` (its slots from this mode's n to the width of the
    /// loops get ±0, those beyond are left as they are: nothing reads either).
    pub fn to_modal_into(&self, x: &Vec20, out: &mut Modal) {
        by_widths!(self.n, self.real_tail, to_modal_slots(self, x, out));
        for (k, g) in self.rigid.iter().enumerate() {
            out.alpha[k] = (0..NX).map(|j| g.t_alpha[j] * x[j]).sum();
            out.beta[k] = (0..NX).map(|j| g.t_beta[j] * x[j]).sum();
        }
    }

    /// x = Σ wₛ Re(vₛ ηₛ).
    pub fn to_physical(&self, eta: &Modal) -> Vec20 {
        let mut x = by_widths!(self.n, self.real_tail, to_physical_slots(self, eta));
        for (k, g) in self.rigid.iter().enumerate() {
            for j in 0..NQ {
                x[j] += eta.alpha[k] * g.r[j];
                x[NQ + j] += eta.beta[k] * g.r[j];
            }
        }
        Vec20::from(x)
    }

    /// Entry r of x = V η (one physical coordinate, without forming the whole state): the
    /// scalar sum [`ModalStepper::view`] must give the bits of.
    #[cfg(test)]
    pub fn component(&self, eta: &Modal, r: usize) -> f64 {
        let mut acc = 0.0;
        for s in 0..self.n {
            acc += self.back_re[s][r] * eta.re[s] + self.back_im[s][r] * eta.im[s];
        }
        for (k, g) in self.rigid.iter().enumerate() {
            acc += if r < NQ {
                eta.alpha[k] * g.r[r]
            } else {
                eta.beta[k] * g.r[r - NQ]
            };
        }
        acc
    }

    /// Entries [`VIEW_ROWS`] of x = V η, each the sum over the slots in slot order (the bits of
    /// the scalar `component` of the tests): the axle displacements and rates, all that the contact forces and event functions read.
    #[inline]
    pub fn view(&self, eta: &Modal) -> [f64; VIEW] {
        let mut acc = view_slots(self, eta);
        for (k, g) in self.rigid.iter().enumerate() {
            for (a, &r) in acc.iter_mut().zip(&VIEW_ROWS) {
                *a += if r < NQ {
                    eta.alpha[k] * g.r[r]
                } else {
                    eta.beta[k] * g.r[r - NQ]
                };
            }
        }
        acc
    }

    /// η after τ seconds from `eta` under the input `u0 + u1·t` (and `u̇ = u1`), exactly. The
    /// coefficients for τ are kept for the next steps of the same length.
    pub fn step(&mut self, eta: &Modal, tau: f64, u0: &Vec4, u1: &Vec4) -> Modal {
        let mut out = Modal::ZERO;
        self.step_into(eta, tau, None, u0, u1, &mut out);
        out
    }

    /// [`ModalStepper::step`] into `out`; returns whether `out` is finite. `dt`: on a road,
    /// its node interval: a length shorter than it (a fraction of a node interval) takes its
    /// coefficients from the table of dt, every other is kept as without one.
    pub fn step_into(
        &mut self,
        eta: &Modal,
        tau: f64,
        dt: Option<f64>,
        u0: &Vec4,
        u1: &Vec4,
        out: &mut Modal,
    ) -> bool {
        let at = self.coefficients(tau, dt);
        self.apply(self.held(at), eta, tau, u0, u1, out)
    }

    /// [`ModalStepper::step_into`] for a length used once (a bisection's trial), leaving the
    /// kept coefficients alone; `dt` as in `step_into`.
    pub fn step_once_into(
        &mut self,
        eta: &Modal,
        tau: f64,
        dt: Option<f64>,
        u0: &Vec4,
        u1: &Vec4,
        out: &mut Modal,
    ) -> bool {
        let table = self.source(tau, dt);
        let mut c = Coefficients::zero(tau);
        self.fill(tau, table, &mut c);
        self.apply(&c, eta, tau, u0, u1, out)
    }

    /// The step with coefficients `c`; returns whether `out` is finite (its slots and free
    /// motions).
    #[inline]
    fn apply(
        &self,
        c: &Coefficients,
        eta: &Modal,
        tau: f64,
        u0: &Vec4,
        u1: &Vec4,
        out: &mut Modal,
    ) -> bool {
        let finite = by_widths!(
            self.n,
            self.real_tail,
            apply_slots(self, c, eta, u0, u1, out)
        );
        if self.rigid.is_empty() {
            return finite;
        }
        self.step_rigid(eta, tau, u0, u1, out);
        finite && out.alpha.iter().chain(&out.beta).all(|v| v.is_finite())
    }

    /// The coefficients where [`ModalStepper::coefficients`] put them.
    #[inline]
    fn held(&self, at: At) -> &Coefficients {
        match at {
            At::Kept(k) => &self.kept[k],
            At::Fraction => &self.fraction,
        }
    }

    /// The free motions over τ: β̇ = g_β, α̇ = β + g_α with g = g0 + g1·t, integrated exactly.
    fn step_rigid(&self, eta: &Modal, tau: f64, u0: &Vec4, u1: &Vec4, out: &mut Modal) {
        let (t2, t3) = (tau * tau / 2.0, tau * tau * tau / 6.0);
        for (k, g) in self.rigid.iter().enumerate() {
            let dot = |p: &[f64; NU], u: &Vec4| (0..NU).map(|i| p[i] * u[i]).sum::<f64>();
            let g0a = dot(&g.b_alpha, u0) + dot(&g.e_alpha, u1) + g.bias_alpha;
            let g0b = dot(&g.b_beta, u0) + dot(&g.e_beta, u1) + g.bias_beta;
            let (g1a, g1b) = (dot(&g.b_alpha, u1), dot(&g.b_beta, u1));
            let (a, b) = (eta.alpha[k], eta.beta[k]);
            out.beta[k] = b + g0b * tau + g1b * t2;
            out.alpha[k] = a + b * tau + g0a * tau + g1a * t2 + g0b * t2 + g1b * t3;
        }
    }

    /// Where the coefficients for τ are held, computed if they are not: a fraction of the node
    /// interval `dt` from its table (into `fraction`), any other length exactly (into `kept`).
    fn coefficients(&mut self, tau: f64, dt: Option<f64>) -> At {
        self.clock += 1;
        let table = self.source(tau, dt);
        // Exact lengths only, and from the same source: the coefficients are then a function
        // of τ (and dt) alone, whatever was kept before, so that a step redone after an FMU
        // state was set again gives the same bits. The caller passes a node interval as its
        // nominal length.
        if let Some(k) = self
            .kept
            .iter()
            .position(|c| c.tau == tau && c.table == table)
        {
            self.age[k] = self.clock;
            return At::Kept(k);
        }
        if table > 0.0 {
            if !(self.fraction.tau == tau && self.fraction.table == table) {
                let f = self.fractions.as_deref().expect("built by `source`");
                f.coefficients(
                    (self.n, self.real_tail),
                    (&self.lam_re, &self.lam_im),
                    tau,
                    &mut self.fraction,
                );
            }
            return At::Fraction;
        }
        let k = if self.kept.len() < KEPT {
            self.kept.push(Coefficients::zero(tau));
            self.kept.len() - 1
        } else {
            (0..KEPT).min_by_key(|&k| self.age[k]).expect("KEPT > 0")
        };
        // Into the slot in place (a Coefficients is 1 kB); the list is moved out meanwhile.
        let mut kept = std::mem::take(&mut self.kept);
        self.fill(tau, table, &mut kept[k]);
        self.kept = kept;
        self.age[k] = self.clock;
        At::Kept(k)
    }

    /// Where the coefficients of τ come from: the node interval of the table (built if it is
    /// not the one held) for a fraction of `dt` that the table serves, else 0 (exactly).
    fn source(&mut self, tau: f64, dt: Option<f64>) -> f64 {
        match dt {
            Some(dt) if self.tabled(tau, dt) => {
                if self.fractions.as_ref().is_none_or(|f| f.dt != dt) {
                    self.fractions = Some(Box::new(Fractions::new(self, dt)));
                }
                dt
            }
            _ => 0.0,
        }
    }

    /// The coefficients of τ into `c`, from the source `table` ([`ModalStepper::source`]).
    fn fill(&self, tau: f64, table: f64, c: &mut Coefficients) {
        if table > 0.0 {
            let f = self.fractions.as_deref().expect("built by `source`");
            f.coefficients(
                (self.n, self.real_tail),
                (&self.lam_re, &self.lam_im),
                tau,
                c,
            );
        } else {
            *c = self.compute(tau);
        }
    }

    /// Whether τ takes its coefficients from the table of node interval dt: a fraction of it,
    /// and an interval whose entries are close enough for the series between them (|λ|·dt/32
    /// within [`SERIES_BELOW`] for every slot; with the default truck's |λ| up to 767 1/s: an
    /// interval up to 8.3 ms, an ISO road's 20 mm nodes at 2.4 m/s or faster, the 5 mm nodes at
    /// 0.6 m/s). On a slower road every length is computed exactly, as before the table.
    #[inline]
    fn tabled(&self, tau: f64, dt: f64) -> bool {
        is_fraction(tau, dt)
            && self.lam_max * dt * (1.0 + 1e-9) <= SERIES_BELOW * FRACTION_ENTRIES as f64
    }

    fn compute(&self, tau: f64) -> Coefficients {
        let mut c = Coefficients::zero(tau);
        let n = self.n;
        let zr: [f64; NX] = std::array::from_fn(|s| self.lam_re[s] * tau);
        let zi: [f64; NX] = std::array::from_fn(|s| self.lam_im[s] * tau);
        // |z|² against the bound (the modulus, hypot, is dear). The series of the slots below it
        // run side by side, one Horner term for every slot at a time: a single slot's Horner
        // chain is latency-bound, the slots are independent.
        let small: [bool; NX] = std::array::from_fn(|s| {
            s < n && zr[s] * zr[s] + zi[s] * zi[s] < SERIES_BELOW * SERIES_BELOW
        });
        let r_max = (0..n)
            .filter(|&s| small[s])
            .map(|s| zr[s] * zr[s] + zi[s] * zi[s])
            .fold(0.0, f64::max)
            .sqrt();
        let terms = series_terms(r_max);
        let (mut pr, mut pi) = ([0.0; NX], [0.0; NX]);
        for k in (0..=terms).rev() {
            let ck = INV_FACTORIAL[k + 2];
            for s in 0..n {
                let (a, b) = (pr[s], pi[s]);
                pr[s] = a * zr[s] - b * zi[s] + ck;
                pi[s] = a * zi[s] + b * zr[s];
            }
        }
        for s in 0..n {
            let z = C64::new(zr[s], zi[s]);
            let (e, a1, a2) = if small[s] {
                // φ₂ from the series, φ₁ = 1 + z φ₂, e^z = 1 + z φ₁.
                let p2 = C64::new(pr[s], pi[s]);
                let p1 = C64::new(1.0, 0.0) + z * p2;
                (C64::new(1.0, 0.0) + z * p1, p1 * tau, p2 * (tau * tau))
            } else {
                let e = z.exp();
                let inv = C64::new(self.inv_re[s], self.inv_im[s]);
                let a1 = (e - 1.0) * inv;
                (e, a1, (a1 - tau) * inv)
            };
            c.e_re[s] = e.re;
            c.e_im[s] = e.im;
            c.a1_re[s] = a1.re;
            c.a1_im[s] = a1.im;
            c.a2_re[s] = a2.re;
            c.a2_im[s] = a2.im;
        }
        c
    }
}

impl Coefficients {
    fn zero(tau: f64) -> Self {
        Coefficients {
            tau,
            table: 0.0,
            e_re: [0.0; NX],
            e_im: [0.0; NX],
            a1_re: [0.0; NX],
            a1_im: [0.0; NX],
            a2_re: [0.0; NX],
            a2_im: [0.0; NX],
        }
    }
}

/// Whether τ is a fraction of the node interval dt (shorter than it beyond rounding): a whole
/// interval is stepped at its nominal length, dt itself.
#[inline]
fn is_fraction(tau: f64, dt: f64) -> bool {
    tau < dt * (1.0 - 1e-9)
}

impl Fractions {
    fn new(m: &ModalStepper, dt: f64) -> Self {
        let ds = dt / FRACTION_ENTRIES as f64;
        let at = (0..=FRACTION_ENTRIES)
            .map(|j| m.compute(j as f64 * ds))
            .collect();
        // Within SERIES_BELOW (`tabled`): |λδ| < |λ|·ds for every slot.
        let r = m.lam_max * ds * (1.0 + 1e-9);
        debug_assert!(r <= SERIES_BELOW, "a table with |λ|·ds = {r}");
        Fractions {
            dt,
            ds,
            per: 1.0 / ds,
            terms: series_terms(r),
            at,
        }
    }

    /// The coefficients of τ ∈ [0, dt) into `c` (see the type's notes), for the `n` slots'
    /// eigenvalues `lam` (real and imaginary parts; `real_tail` as in [`ModalStepper`]).
    fn coefficients(
        &self,
        (n, real_tail): (usize, bool),
        (l_re, l_im): (&[f64; NX], &[f64; NX]),
        tau: f64,
        c: &mut Coefficients,
    ) {
        c.tau = tau;
        c.table = self.dt;
        let mut j = ((tau * self.per) as usize).min(FRACTION_ENTRIES - 1);
        // The entry's length as the table computed it; at or before τ.
        while j > 0 && j as f64 * self.ds > tau {
            j -= 1;
        }
        let a = j as f64 * self.ds;
        let d = tau - a;
        let t = &self.at[j];
        by_widths!(
            n,
            real_tail,
            fraction_slots(l_re, l_im, t, a, d, self.terms, c)
        );
    }
}

/// How many terms of φ₂ = Σ zᵏ/(k+2)! bring the remainder below 1e-17 for |z| ≤ r (< 1).
fn series_terms(r: f64) -> usize {
    // The k-th term is below r^k/(k+2)!.
    let mut terms = 1;
    let mut bound = 0.5;
    while bound > 1e-17 && terms < 30 {
        bound *= r / (terms as f64 + 2.0);
        terms += 1;
    }
    terms
}

/// φ₁(z) and φ₂(z) for |z| < [`SERIES_BELOW`]: φ₂ by its Taylor series, φ₁ = 1 + z φ₂ (an
/// identity of the two, with no cancellation for small z). The scalar form of the loop in
/// [`ModalStepper::compute`], for its test.
#[cfg(test)]
fn phi_series(z: C64) -> (C64, C64) {
    let terms = series_terms(z.norm());
    let mut p2 = C64::new(0.0, 0.0);
    for k in (0..=terms).rev() {
        p2 = p2 * z + INV_FACTORIAL[k + 2];
    }
    (C64::new(1.0, 0.0) + z * p2, p2)
}

/// 1/k! for k = 0..=32 (the series above use up to k = 32).
const INV_FACTORIAL: [f64; 33] = {
    let mut t = [1.0; 33];
    let mut k = 1;
    while k < 33 {
        t[k] = t[k - 1] / k as f64;
        k += 1;
    }
    t
};

// The loops over the slots, the modal step's hot arithmetic. Each runs over a fixed number W
// of slots, the mode's n rounded up to a multiple of four (12, every slot, with all tyres
// down), so that its sums stay in vector registers, and is compiled for baseline x86-64 and
// for AVX, chosen once per process (as in `super::kernel`). Every slot's operations are those
// of the scalar formulas in the notes, in the same order: the slots are independent, so
// running them side by side changes no bit, and Rust fuses no multiply with an add, so neither
// does the AVX version. The slots from n to W have zero rows and columns: what they compute is
// ±0 (or a finite coefficient) and nothing reads it (the transformation back, the view and the
// finiteness check take the first n).

/// `acc[s] += a[s]·k` for every slot.
#[inline(always)]
fn axpy(acc: &mut [f64], a: &[f64], k: f64) {
    for (o, &v) in acc.iter_mut().zip(a) {
        *o += v * k;
    }
}

/// η = T x over the slots (the free motions apart): column after column; the imaginary parts
/// of the first T (the others are zero: see [`by_widths!`]).
#[multiversion(targets("x86_64+avx"))]
fn to_modal_slots<const W: usize, const T: usize>(m: &ModalStepper, x: &Vec20, out: &mut Modal) {
    // The sums in registers, stored once.
    let (mut re, mut im) = ([0.0; W], [0.0; T]);
    for j in 0..NX {
        let xj = x[j];
        axpy(&mut re, &m.t_re[j][..W], xj);
        axpy(&mut im, &m.t_im[j][..T], xj);
    }
    out.re[..W].copy_from_slice(&re);
    out.im[..T].copy_from_slice(&im);
    out.im[T..W].fill(0.0);
}

/// The slots' part of x = Σ wₛ Re(vₛ ηₛ), slot after slot (from slot T on a real one:
/// `bi·ei` is a zero, and adding it changes no sum).
#[multiversion(targets("x86_64+avx"))]
fn to_physical_slots<const W: usize, const T: usize>(m: &ModalStepper, eta: &Modal) -> [f64; NX] {
    let mut x = [0.0; NX];
    for s in 0..T {
        let (er, ei) = (eta.re[s], eta.im[s]);
        let (br, bi) = (&m.back_re[s], &m.back_im[s]);
        for r in 0..NX {
            x[r] += br[r] * er + bi[r] * ei;
        }
    }
    for s in T..W {
        let (er, br) = (eta.re[s], &m.back_re[s]);
        for r in 0..NX {
            x[r] += br[r] * er;
        }
    }
    x
}

/// The slots' step (see [`ModalStepper::apply`]): per slot the forcing g0 = V⁻¹(B u0 + E u1 +
/// b), g1 = V⁻¹B u1, input after input, then η' = e η + a1 g0 + a2 g1.
#[multiversion(targets("x86_64+avx"))]
fn apply_slots<const W: usize, const T: usize>(
    m: &ModalStepper,
    c: &Coefficients,
    eta: &Modal,
    u0: &Vec4,
    u1: &Vec4,
    out: &mut Modal,
) -> bool {
    let (mut g0r, mut g0i) = (m.bias_re, m.bias_im);
    let (mut g1r, mut g1i) = ([0.0; NX], [0.0; NX]);
    let (g0r, g0i) = (&mut g0r[..W], &mut g0i[..T]);
    let (g1r, g1i) = (&mut g1r[..W], &mut g1i[..T]);
    for i in 0..NU {
        let (a, b) = (u0[i], u1[i]);
        let (pr, pi) = (&m.pb_re[i][..W], &m.pb_im[i][..T]);
        axpy(g0r, pr, a);
        axpy(g0i, pi, a);
        axpy(g1r, pr, b);
        axpy(g1i, pi, b);
    }
    if m.has_e {
        for i in 0..NU {
            axpy(g0r, &m.pe_re[i][..W], u1[i]);
            axpy(g0i, &m.pe_im[i][..T], u1[i]);
        }
    }
    let (er, ei) = (&c.e_re[..W], &c.e_im[..W]);
    let (a1r, a1i) = (&c.a1_re[..W], &c.a1_im[..W]);
    let (a2r, a2i) = (&c.a2_re[..W], &c.a2_im[..W]);
    let (yr, yi) = (&eta.re[..W], &eta.im[..W]);
    let (or, oi) = (&mut out.re[..W], &mut out.im[..W]);
    // Finite: v·0 summed is ±0 for finite slots, NaN otherwise (the padding slots are ±0
    // whenever the inputs are finite, and non-finite inputs reach every slot).
    let mut lanes = [0.0f64; 4];
    for s in 0..T {
        or[s] = er[s] * yr[s] - ei[s] * yi[s] + a1r[s] * g0r[s] - a1i[s] * g0i[s] + a2r[s] * g1r[s]
            - a2i[s] * g1i[s];
        oi[s] = er[s] * yi[s]
            + ei[s] * yr[s]
            + a1r[s] * g0i[s]
            + a1i[s] * g0r[s]
            + a2r[s] * g1i[s]
            + a2i[s] * g1r[s];
    }
    // Real slots: the terms left out are zeros, which change no sum.
    for s in T..W {
        or[s] = er[s] * yr[s] + a1r[s] * g0r[s] + a2r[s] * g1r[s];
        oi[s] = 0.0;
    }
    for c in 0..W / 4 {
        for k in 0..4 {
            lanes[k] += or[4 * c + k] * 0.0 + oi[4 * c + k] * 0.0;
        }
    }
    (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]) == 0.0
}

/// The slots' part of [`ModalStepper::view`]: the rows side by side, slot after slot (each
/// row's sum in the order of [`ModalStepper::component`]).
#[multiversion(targets("x86_64+avx"))]
fn view_slots(m: &ModalStepper, eta: &Modal) -> [f64; VIEW] {
    let n = m.n;
    let mut acc = [0.0; VIEW];
    // Over every slot, the real tail's zero `bi·ei` too: apart, the tail's loop cost more than
    // the products it left out.
    for ((br, bi), (&er, &ei)) in m.view_re[..n]
        .iter()
        .zip(&m.view_im[..n])
        .zip(eta.re[..n].iter().zip(&eta.im[..n]))
    {
        for r in 0..VIEW {
            acc[r] += br[r] * er + bi[r] * ei;
        }
    }
    acc
}

/// A fraction's coefficients from table entry `t` at length `a` and the remainder δ = `d` (see
/// [`Fractions`]): φ₂(λδ) of every slot side by side by its series of `terms` terms, then the
/// composition.
#[multiversion(targets("x86_64+avx"))]
#[allow(clippy::too_many_arguments)]
fn fraction_slots<const W: usize, const T: usize>(
    lam_re: &[f64; NX],
    lam_im: &[f64; NX],
    t: &Coefficients,
    a: f64,
    d: f64,
    terms: usize,
    c: &mut Coefficients,
) {
    let (mut zr, mut zi) = ([0.0; NX], [0.0; NX]);
    let (zr, zi) = (&mut zr[..W], &mut zi[..T]);
    for (z, &l) in zr.iter_mut().zip(&lam_re[..W]) {
        *z = l * d;
    }
    for (z, &l) in zi.iter_mut().zip(&lam_im[..T]) {
        *z = l * d;
    }
    let (mut pr, mut pi) = ([0.0; NX], [0.0; NX]);
    let (pr, pi) = (&mut pr[..W], &mut pi[..T]);
    for k in (0..=terms).rev() {
        let ck = INV_FACTORIAL[k + 2];
        for s in 0..T {
            let (x, y) = (pr[s], pi[s]);
            pr[s] = x * zr[s] - y * zi[s] + ck;
            pi[s] = x * zi[s] + y * zr[s];
        }
        // Real slots (see `by_widths!`): the terms in zi and pi are zeros.
        for s in T..W {
            pr[s] = pr[s] * zr[s] + ck;
        }
    }
    let d2 = d * d;
    let (ter, tei) = (&t.e_re[..W], &t.e_im[..W]);
    let (t1r, t1i) = (&t.a1_re[..W], &t.a1_im[..W]);
    let (t2r, t2i) = (&t.a2_re[..W], &t.a2_im[..W]);
    let (cer, cei) = (&mut c.e_re[..W], &mut c.e_im[..W]);
    let (c1r, c1i) = (&mut c.a1_re[..W], &mut c.a1_im[..W]);
    let (c2r, c2i) = (&mut c.a2_re[..W], &mut c.a2_im[..W]);
    for s in 0..T {
        // φ₁ = 1 + z φ₂, e^z = 1 + z φ₁; a1(δ) = δ φ₁, a2(δ) = δ² φ₂.
        let (p1r, p1i) = (
            1.0 + zr[s] * pr[s] - zi[s] * pi[s],
            zr[s] * pi[s] + zi[s] * pr[s],
        );
        let (er, ei) = (1.0 + zr[s] * p1r - zi[s] * p1i, zr[s] * p1i + zi[s] * p1r);
        let (b1r, b1i) = (d * p1r, d * p1i);
        let (b2r, b2i) = (d2 * pr[s], d2 * pi[s]);
        let (ar, ai) = (ter[s], tei[s]);
        cer[s] = er * ar - ei * ai;
        cei[s] = er * ai + ei * ar;
        let (ar, ai) = (t1r[s], t1i[s]);
        c1r[s] = er * ar - ei * ai + b1r;
        c1i[s] = er * ai + ei * ar + b1i;
        let (ar, ai) = (t2r[s], t2i[s]);
        c2r[s] = er * ar - ei * ai + b2r + a * b1r;
        c2i[s] = er * ai + ei * ar + b2i + a * b1i;
    }
    // Real slots: the same without the zeros.
    for s in T..W {
        let p1r = 1.0 + zr[s] * pr[s];
        let er = 1.0 + zr[s] * p1r;
        let (b1r, b2r) = (d * p1r, d2 * pr[s]);
        cer[s] = er * ter[s];
        c1r[s] = er * t1r[s] + b1r;
        c2r[s] = er * t2r[s] + b2r + a * b1r;
        cei[s] = 0.0;
        c1i[s] = 0.0;
        c2i[s] = 0.0;
    }
}

/// Right eigenvector for eigenvalue `l` by inverse iteration on `A − μI` with μ a hair off `l`
/// (so that the matrix is invertible): two solves converge to rounding for a simple eigenvalue.
fn eigenvector(a: &CMat20, l: C64, scale: f64) -> Option<CVec20> {
    // The shift is moved off the eigenvalue by a relative 1e-10: far enough for an LU without
    // a zero pivot, close enough that each solve multiplies the wanted component by ~1e10 over
    // the others (whose eigenvalues are at least a relative 1e-6 away, else the check on V's
    // condition refuses the mode).
    let off = 1e-10 * scale;
    let mu = if l.im == 0.0 {
        l + off
    } else {
        l + C64::new(off, off)
    };
    let m = a - CMat20::identity() * mu;
    let lu = m.lu();
    // A start vector with components of every eigenvector.
    let mut v = CVec20::from_fn(|i, _| {
        C64::new(
            1.0 + 0.37 * i as f64,
            if l.im == 0.0 {
                0.0
            } else {
                0.1 * (i as f64).sin()
            },
        )
    });
    for _ in 0..3 {
        v = lu.solve(&v)?;
        let big = v.iter().map(|c| c.norm()).fold(0.0, f64::max);
        if !(big.is_finite() && big > 0.0) {
            return None;
        }
        // Normalise by the largest component, which also makes a real eigenvector exactly real.
        let k = v
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.norm().total_cmp(&b.1.norm()))
            .map(|p| p.0)
            .unwrap_or(0);
        let p = v[k];
        v /= p;
    }
    if l.im == 0.0 {
        v.apply(|c| c.im = 0.0);
    }
    Some(v)
}

/// The coordinate directions r that no element resists, K r = 0 and C r = 0: the null space
/// of A's lower half [−M⁻¹K  −M⁻¹C] restricted to positions and velocities alike, that is of
/// the 20×10 stack of −M⁻¹K over −M⁻¹C. Unit vectors; `None` if the SVD does not converge.
fn rigid_directions(a: &Mat20) -> Option<Vec<[f64; NQ]>> {
    let mut stack = nalgebra::DMatrix::<f64>::zeros(2 * NQ, NQ);
    stack
        .view_mut((0, 0), (NQ, NQ))
        .copy_from(&a.fixed_view::<NQ, NQ>(NQ, 0));
    stack
        .view_mut((NQ, 0), (NQ, NQ))
        .copy_from(&a.fixed_view::<NQ, NQ>(NQ, NQ));
    let svd = nalgebra::SVD::try_new(stack, false, true, f64::EPSILON, 10_000)?;
    let vt = svd.v_t?;
    let top = svd.singular_values.iter().cloned().fold(0.0, f64::max);
    // A free motion's singular value is rounding (~1e-16 of the largest); every resisted one is
    // at least a spring over a mass, many orders above.
    Some(
        (0..NQ)
            .filter(|&k| svd.singular_values[k] <= 1e-10 * top)
            .map(|k| std::array::from_fn(|j| vt[(k, j)]))
            .collect(),
    )
}

/// Infinity norm (largest row sum of moduli).
fn norm_inf(m: &CMat20) -> f64 {
    (0..NX)
        .map(|i| (0..NX).map(|j| m[(i, j)].norm()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// The matrix A as the modal form sees it, for tests: V Λ V⁻¹ rebuilt from the stepper.
#[cfg(test)]
fn step_matrix(m: &mut ModalStepper, tau: f64) -> Mat20 {
    let mut phi = Mat20::zeros();
    for j in 0..NX {
        let mut e = Vec20::zeros();
        e[j] = 1.0;
        // Bias is part of the forcing; subtract the free response to the bias.
        let eta = m.to_modal(&e);
        let zero = m.step(&Modal::ZERO, tau, &Vec4::zeros(), &Vec4::zeros());
        let y = m.step(&eta, tau, &Vec4::zeros(), &Vec4::zeros());
        let d = Modal {
            re: std::array::from_fn(|s| y.re[s] - zero.re[s]),
            im: std::array::from_fn(|s| y.im[s] - zero.im[s]),
            alpha: std::array::from_fn(|k| y.alpha[k] - zero.alpha[k]),
            beta: std::array::from_fn(|k| y.beta[k] - zero.beta[k]),
        };
        phi.set_column(j, &m.to_physical(&d));
    }
    phi
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::truck::assembly::assemble;
    use crate::truck::params::Params;
    use crate::truck::stepper::Discretisation;

    fn relative(a: &Vec20, b: &Vec20) -> f64 {
        (a - b).abs().max() / b.abs().max().max(1e-300)
    }

    /// The modal step against the matrix exponential (an independent computation of the same
    /// exact solution) at step lengths from 1 µs to 50 ms, with ramp inputs, tyre damping and
    /// a bias, in contact modes with tyres off the road.
    #[test]
    fn modal_step_equals_the_matrix_exponential() {
        let p = Params {
            Dwr: 2500.0,
            ..Params::default()
        }; // the E·u̇ path
        for p in [
            p.clone(),
            Params {
                load_fraction: 0.0,
                ..p.clone()
            },
            Params::report_script(),
        ] {
            let ss = assemble(&p, [true; 4]).state_space();
            let bias = Vec20::from_fn(|i, _| {
                if i >= 10 {
                    -0.3 * (i as f64 - 9.0)
                } else {
                    0.0
                }
            });
            let mut m = ModalStepper::new(&ss, &bias).expect("all tyres down: a modal form");
            let x0 = Vec20::from_fn(|i, _| 1e-3 * ((i as f64) * 0.7).sin());
            let u0 = Vec4::new(0.01, -0.02, 0.005, 0.0);
            let u1 = Vec4::new(0.3, 0.0, -0.1, 0.2);
            for tau in [1e-6, 3.7e-5, 2.5e-4, 1e-3, 4e-3, 1e-2, 5e-2] {
                let d = Discretisation::new(&ss, &bias, tau);
                let mut want = Vec20::zeros();
                d.apply(&x0, &u0, &u1, true, &mut want);
                let eta = m.to_modal(&x0);
                let end = m.step(&eta, tau, &u0, &u1);
                let got = m.to_physical(&end);
                let err = relative(&got, &want);
                // Measured: 3e-13 at 1 µs and up to 10 ms, 2.9e-12 at 50 ms (where the
                // exponential's own scaling and squaring loses digits); the condition number of
                // the balanced V (2e2) times the rounding of one step bounds it.
                assert!(err < 5e-12, "τ = {tau}: relative error {err}");
            }
        }
    }

    /// A fraction of a node interval from the table ([`Fractions`]) against the exact
    /// coefficients of its length, over many lengths of every part of the interval (and those
    /// next to its entries), at the node intervals of an ISO road at 5 and 25 m/s and of the
    /// 5 mm nodes at 25 m/s; and the table's step against the matrix exponential.
    #[test]
    fn fractions_from_the_table_equal_the_exact_coefficients() {
        let p = Params::default();
        let ss = assemble(&p, [true; 4]).state_space();
        let bias = Vec20::zeros();
        let mut m = ModalStepper::new(&ss, &bias).expect("a modal form");
        let mut worst: f64 = 0.0;
        // A road too slow for the table (20 mm nodes at 0.1 m/s): its fractions are computed
        // exactly, the same bits as `compute`.
        let slow = 0.2;
        assert!(!m.tabled(0.3 * slow, slow));
        let at = m.coefficients(0.3 * slow, Some(slow));
        assert!(matches!(at, At::Kept(_)), "an exact length is kept");
        let exact = m.compute(0.3 * slow);
        assert_eq!(m.held(at).e_re, exact.e_re);
        assert_eq!(m.held(at).a2_im, exact.a2_im);
        assert_eq!(m.held(at).table, 0.0);
        for dt in [4e-3, 8e-4, 2e-4] {
            assert!(m.tabled(0.5 * dt, dt));
            m.source(0.5 * dt, Some(dt)); // builds the table
            let f = m.fractions.as_deref().expect("built").clone();
            let ds = dt / FRACTION_ENTRIES as f64;
            let mut taus: Vec<f64> = (1..2000)
                .map(|k| dt * k as f64 / 2000.0 * 0.999_999)
                .collect();
            for j in 1..FRACTION_ENTRIES {
                let a = j as f64 * ds;
                taus.extend([a, a * (1.0 - 1e-15), a * (1.0 + 1e-15), a + 1e-3 * ds]);
            }
            taus.extend([1e-15, 1e-9 * dt]);
            for tau in taus {
                let want = m.compute(tau);
                let mut got = Coefficients::zero(0.0);
                f.coefficients((m.n, m.real_tail), (&m.lam_re, &m.lam_im), tau, &mut got);
                for s in 0..m.n {
                    let d = |a: f64, b: f64, c: f64, e: f64| (a - c).hypot(b - e);
                    let n = |a: f64, b: f64| a.hypot(b);
                    // Relative to each coefficient's own size: e ~ 1, a1 ~ τ, a2 ~ τ²/2.
                    let errs = [
                        d(got.e_re[s], got.e_im[s], want.e_re[s], want.e_im[s])
                            / n(want.e_re[s], want.e_im[s]),
                        d(got.a1_re[s], got.a1_im[s], want.a1_re[s], want.a1_im[s])
                            / n(want.a1_re[s], want.a1_im[s]),
                        d(got.a2_re[s], got.a2_im[s], want.a2_re[s], want.a2_im[s])
                            / n(want.a2_re[s], want.a2_im[s]),
                    ];
                    for e in errs {
                        assert!(e < 3e-14, "dt {dt}, τ {tau}, slot {s}: relative error {e}");
                        worst = worst.max(e);
                    }
                }
            }
        }
        // Measured: 1.0e-14 at worst. The exact closed forms themselves lose up to ε/|λτ|
        // (5e-15 just above the series' switch at |λτ| = 0.2); the table adds a few roundings.
        assert!(
            worst > 0.0,
            "the table reproduces compute() bit for bit: nothing was tested"
        );
        // The step through the table against the matrix exponential.
        let (dt, tau) = (8e-4, 3.3e-4);
        let x0 = Vec20::from_fn(|i, _| 1e-3 * ((i as f64) * 0.7).sin());
        let (u0, u1) = (
            Vec4::new(0.01, -0.02, 0.005, 0.0),
            Vec4::new(0.3, 0.0, -0.1, 0.2),
        );
        let d = Discretisation::new(&ss, &bias, tau);
        let mut want = Vec20::zeros();
        d.apply(&x0, &u0, &u1, true, &mut want);
        let eta = m.to_modal(&x0);
        let mut end = Modal::ZERO;
        m.step_into(&eta, tau, Some(dt), &u0, &u1, &mut end);
        let err = relative(&m.to_physical(&end), &want);
        assert!(err < 5e-12, "relative error {err}");
    }

    /// The response to a ramp alone over short steps, where the closed forms of φ₁ and φ₂
    /// cancel catastrophically (|λτ| ~ 1e-6 for the body modes): it is tiny next to a state's
    /// free response, so it gets its own check against the exponential's Γ1.
    #[test]
    fn ramp_response_of_short_steps_is_accurate() {
        let ss = assemble(&Params::default(), [true; 4]).state_space();
        let mut m = ModalStepper::new(&ss, &Vec20::zeros()).unwrap();
        for tau in [1e-7, 1e-6, 1e-5, 1e-4] {
            let d = Discretisation::new(&ss, &Vec20::zeros(), tau);
            for i in 0..NU {
                let mut u1 = Vec4::zeros();
                u1[i] = 1.0;
                let want: Vec20 = d.gamma1 * u1;
                let end = m.step(&Modal::ZERO, tau, &Vec4::zeros(), &u1);
                let err = relative(&m.to_physical(&end), &want);
                // Measured ≤ 1e-14 (the closed forms alone: 3e-6 at 0.1 µs).
                assert!(err < 5e-14, "τ = {tau}, input {i}: relative error {err}");
            }
        }
    }

    #[test]
    fn transformations_invert_each_other_and_rebuild_phi() {
        let ss = assemble(&Params::default(), [true; 4]).state_space();
        let mut m = ModalStepper::new(&ss, &Vec20::zeros()).unwrap();
        let x = Vec20::from_fn(|i, _| (i as f64 * 1.3).cos());
        let back = m.to_physical(&m.to_modal(&x));
        // A round trip loses about cond(V) times the machine epsilon, relative to the largest
        // entry of x (measured 2.3e-13 with every entry of order 1).
        assert!(relative(&back, &x) < 1e-12, "{}", relative(&back, &x));
        for r in 0..NX {
            assert!(
                (m.component(&m.to_modal(&x), r) - back[r]).abs() < 1e-15,
                "{r}"
            );
        }
        let phi = step_matrix(&mut m, 1e-3);
        let want = Discretisation::new(&ss, &Vec20::zeros(), 1e-3).phi;
        let err = (phi - want).abs().max() / want.abs().max();
        assert!(err < 1e-12, "{err}");
    }

    #[test]
    fn every_contact_mode_has_a_modal_form_with_its_free_motions() {
        // With any tyre off the road the vehicle has a motion that no spring or damper resists
        // (with all off, every body is free): A has a double zero eigenvalue with a single
        // eigenvector (a Jordan block) per such motion. Each mode's step, Jordan blocks
        // included, must equal the matrix exponential.
        let p = Params {
            Dwf: 1500.0,
            ..Params::default()
        };
        let bias = Vec20::from_fn(|i, _| {
            if i >= 10 {
                -9.81 * (i as f64 - 9.5) / 5.0
            } else {
                0.0
            }
        });
        let x0 = Vec20::from_fn(|i, _| 1e-3 * ((i as f64) * 0.9).cos());
        let (u0, u1) = (
            Vec4::new(0.02, -0.01, 0.0, 0.01),
            Vec4::new(-0.2, 0.4, 0.1, 0.0),
        );
        for mask in 0..16u8 {
            let contact: [bool; 4] = std::array::from_fn(|i| mask & (1 << i) != 0);
            let ss = assemble(&p, contact).state_space();
            let mut m = ModalStepper::new(&ss, &bias)
                .unwrap_or_else(|| panic!("{contact:?} has a modal form"));
            assert_eq!(m.free_motions() > 0, mask != 0b1111, "{contact:?}");
            for tau in [1e-5, 3.3e-4, 1e-3, 4e-3] {
                let d = Discretisation::new(&ss, &bias, tau);
                let mut want = Vec20::zeros();
                d.apply(&x0, &u0, &u1, true, &mut want);
                let eta = m.to_modal(&x0);
                let end = m.step(&eta, tau, &u0, &u1);
                let err = relative(&m.to_physical(&end), &want);
                assert!(err < 5e-12, "{contact:?}, τ = {tau}: relative error {err}");
            }
        }
    }

    /// The slot loops (fixed widths, side by side, AVX where the CPU has it) against the
    /// scalar formulas of the notes, slot after slot as they were first written: the same
    /// bits, in every contact mode of two trucks (slot counts 6 to 12, so padded widths too;
    /// with and without real eigenvalues in the last four slots), with damped tyres, a bias
    /// and ramp inputs; and the view's rows are `component`'s.
    #[test]
    fn slot_loops_give_the_scalar_formulas_bits() {
        let heavy = Params {
            Dwf: 1500.0,
            Dwtr: 900.0,
            ..Params::default()
        };
        // Suspensions and drawbar damped a tenth as much: every motion oscillates with all tyres
        // down, and no real eigenvalue is left at the end of the slots.
        let light = Params {
            Dsf: 1.2e3,
            Dsr: 3.6e3,
            Dsft: 2.6e3,
            Dsrt: 3.9e3,
            Dsd: 5e3,
            ..heavy.clone()
        };
        let bias = Vec20::from_fn(|i, _| {
            if i >= 10 {
                -9.81 * (i as f64 - 9.5)
            } else {
                0.0
            }
        });
        let x =
            Vec20::from_fn(|i, _| 1e-3 * ((i as f64) * 0.9).cos() * 10f64.powi(i as i32 % 5 - 2));
        let (u0, u1) = (
            Vec4::new(0.02, -0.01, 3e-5, 0.01),
            Vec4::new(-0.2, 0.4, 0.1, -7e-3),
        );
        let mut widths = std::collections::BTreeSet::new();
        let mut tails = std::collections::BTreeSet::new();
        for (p, mask) in [&heavy, &light]
            .into_iter()
            .flat_map(|p| (0..16u8).map(move |k| (p, k)))
        {
            let contact: [bool; 4] = std::array::from_fn(|i| mask & (1 << i) != 0);
            let ss = assemble(p, contact).state_space();
            let mut m = ModalStepper::new(&ss, &bias).expect("a modal form");
            let n = m.n;
            widths.insert(n);
            tails.insert(m.real_tail);
            // The damped tyres on the road give an E (none with every tyre off).
            assert_eq!(m.has_e, mask & 0b1001 != 0, "{contact:?}");
            // η = T x, column after column.
            let eta = m.to_modal(&x);
            for s in 0..n {
                let (mut re, mut im) = (0.0, 0.0);
                for j in 0..NX {
                    re += m.t_re[j][s] * x[j];
                    im += m.t_im[j][s] * x[j];
                }
                assert_eq!(
                    (eta.re[s].to_bits(), eta.im[s].to_bits()),
                    (re.to_bits(), im.to_bits()),
                    "{contact:?} η slot {s}"
                );
            }
            // The view: component's rows.
            let view = m.view(&eta);
            for (v, &r) in view.iter().zip(&VIEW_ROWS) {
                assert_eq!(
                    v.to_bits(),
                    m.component(&eta, r).to_bits(),
                    "{contact:?} row {r}"
                );
            }
            // A fraction's coefficients from the table, and the step with them.
            let dt = 9e-4;
            for tau in [1.3e-5, 2.9e-4, 8.1e-4] {
                assert!(m.tabled(tau, dt));
                let end = {
                    let mut out = Modal::ZERO;
                    m.step_into(&eta, tau, Some(dt), &u0, &u1, &mut out);
                    out
                };
                let f = m.fractions.as_deref().expect("the table");
                let mut j = ((tau * f.per) as usize).min(FRACTION_ENTRIES - 1);
                while j > 0 && j as f64 * f.ds > tau {
                    j -= 1;
                }
                let (a, d, t) = (j as f64 * f.ds, tau - j as f64 * f.ds, &f.at[j]);
                let mut c = Coefficients::zero(tau);
                for s in 0..n {
                    let z = C64::new(m.lam_re[s] * d, m.lam_im[s] * d);
                    let (mut pr, mut pi) = (0.0, 0.0);
                    for k in (0..=f.terms).rev() {
                        let (x, y) = (pr, pi);
                        pr = x * z.re - y * z.im + INV_FACTORIAL[k + 2];
                        pi = x * z.im + y * z.re;
                    }
                    let (p1r, p1i) = (1.0 + z.re * pr - z.im * pi, z.re * pi + z.im * pr);
                    let (er, ei) = (1.0 + z.re * p1r - z.im * p1i, z.re * p1i + z.im * p1r);
                    let (b1r, b1i) = (d * p1r, d * p1i);
                    let (b2r, b2i) = (d * d * pr, d * d * pi);
                    c.e_re[s] = er * t.e_re[s] - ei * t.e_im[s];
                    c.e_im[s] = er * t.e_im[s] + ei * t.e_re[s];
                    c.a1_re[s] = er * t.a1_re[s] - ei * t.a1_im[s] + b1r;
                    c.a1_im[s] = er * t.a1_im[s] + ei * t.a1_re[s] + b1i;
                    c.a2_re[s] = er * t.a2_re[s] - ei * t.a2_im[s] + b2r + a * b1r;
                    c.a2_im[s] = er * t.a2_im[s] + ei * t.a2_re[s] + b2i + a * b1i;
                }
                for s in 0..n {
                    // g0 = V⁻¹(B u0 + E u1 + b), g1 = V⁻¹B u1; η' = e η + a1 g0 + a2 g1.
                    let (mut g0r, mut g0i) = (m.bias_re[s], m.bias_im[s]);
                    let (mut g1r, mut g1i) = (0.0, 0.0);
                    for i in 0..NU {
                        g0r += m.pb_re[i][s] * u0[i];
                        g0i += m.pb_im[i][s] * u0[i];
                        g1r += m.pb_re[i][s] * u1[i];
                        g1i += m.pb_im[i][s] * u1[i];
                    }
                    for i in 0..NU {
                        g0r += m.pe_re[i][s] * u1[i];
                        g0i += m.pe_im[i][s] * u1[i];
                    }
                    let (yr, yi) = (eta.re[s], eta.im[s]);
                    let re = c.e_re[s] * yr - c.e_im[s] * yi + c.a1_re[s] * g0r - c.a1_im[s] * g0i
                        + c.a2_re[s] * g1r
                        - c.a2_im[s] * g1i;
                    let im = c.e_re[s] * yi
                        + c.e_im[s] * yr
                        + c.a1_re[s] * g0i
                        + c.a1_im[s] * g0r
                        + c.a2_re[s] * g1i
                        + c.a2_im[s] * g1r;
                    assert_eq!(
                        (end.re[s].to_bits(), end.im[s].to_bits()),
                        (re.to_bits(), im.to_bits()),
                        "{contact:?} τ = {tau}, slot {s}"
                    );
                }
            }
        }
        // The step reports a non-finite result: an input of ±inf or NaN under any axle group,
        // or a non-finite state (in a slot, or in a free motion of a mode with one).
        for mask in [0b1111u8, 0b0110] {
            let contact: [bool; 4] = std::array::from_fn(|i| mask & (1 << i) != 0);
            let mut m = ModalStepper::new(&assemble(&heavy, contact).state_space(), &bias).unwrap();
            let eta = m.to_modal(&x);
            let mut out = Modal::ZERO;
            assert!(
                m.step_into(&eta, 1e-3, None, &u0, &u1, &mut out),
                "{contact:?}"
            );
            for i in (0..NU).filter(|&i| contact[i]) {
                for bad in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
                    let mut u = u0;
                    u[i] = bad;
                    assert!(
                        !m.step_into(&eta, 1e-3, None, &u, &u1, &mut out),
                        "{contact:?} u{i} = {bad}"
                    );
                    assert!(
                        !m.step_into(&eta, 1e-3, None, &u0, &u, &mut out),
                        "{contact:?} u̇{i} = {bad}"
                    );
                }
            }
            for s in 0..m.n + m.free_motions() {
                let mut bad = eta;
                if s < m.n {
                    bad.re[s] = f64::INFINITY;
                } else {
                    bad.beta[s - m.n] = f64::INFINITY;
                }
                assert!(
                    !m.step_into(&bad, 1e-3, None, &u0, &u1, &mut out),
                    "{contact:?} slot {s}"
                );
            }
        }
        // Padded widths are exercised: the modes have 6 to 12 slots.
        assert_eq!(
            widths.into_iter().collect::<Vec<_>>(),
            vec![6, 7, 8, 9, 10, 11, 12]
        );
        // So are both kinds of loops: with the imaginary parts of the last four slots left out
        // (real eigenvalues there) and with all of them.
        assert_eq!(tails.into_iter().collect::<Vec<_>>(), vec![false, true]);
    }

    #[test]
    fn phi_series_meets_the_closed_form_at_the_switch() {
        for z in [
            C64::new(0.49, 0.0),
            C64::new(-0.3, 0.38),
            C64::new(0.0, -0.499),
            C64::new(1e-9, 1e-9),
        ] {
            let (p1, p2) = phi_series(z);
            if z.norm() > 0.1 {
                let e = z.exp();
                let c1 = (e - 1.0) / z;
                let c2 = (c1 - 1.0) / z;
                assert!((p1 - c1).norm() < 1e-15, "{z}: {p1} vs {c1}");
                assert!((p2 - c2).norm() < 1e-14, "{z}: {p2} vs {c2}");
            } else {
                assert!((p1 - 1.0).norm() < 1e-8 && (p2 - 0.5).norm() < 1e-8);
            }
        }
    }
}
