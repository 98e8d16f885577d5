//! The exact step's one hot product, `out = Φ x + Γ0 u0 (+ Γ1 u1) + γ`, written once and
//! compiled twice: for baseline x86-64 (SSE2, two lanes) and for AVX (four lanes), chosen once
//! per process at run time ([`multiversion`]: the CPU check and the dispatch are the crate's;
//! this module has no `unsafe` of its own).
//!
//! Both versions perform the same IEEE operations in the same order, the order of nalgebra's
//! `gemv` that the step used before: for each row, the column products added one column after
//! the other (Φ's first column, …, Φ's last, Γ0's, Γ1's), then γ. Rust never fuses a multiply
//! and an add, so the AVX version gives the same bits as the baseline one (and as the former
//! gemv); `apply_is_gemv_bit_for_bit` checks it on the CPU the tests run on. A 20-row column is
//! five AVX registers against ten SSE2 ones: about half the instructions of a step.

use multiversion::multiversion;

use super::assembly::{Vec20, Vec4};
use super::stepper::Discretisation;

/// Rows of the state (x = [q; q̇]).
pub const N: usize = 20;
/// A column of a 20-row matrix, as nalgebra stores it (column-major).
type Col = [f64; N];

/// `x ← Φ x + Γ0 u0 (+ Γ1 u1 when `ramp`) + γ` with the matrices of `d`, in place; returns
/// whether the result is finite, and leaves `x` unchanged when it is not.
#[inline]
pub fn affine(d: &Discretisation, x: &mut Vec20, u0: &Vec4, u1: &Vec4, ramp: bool) -> bool {
    let (x, u0) = (&mut x.data.0[0], &u0.data.0[0]);
    if ramp {
        affine_ramp(d, x, u0, &u1.data.0[0])
    } else {
        affine_held(d, x, u0)
    }
}

/// `to ← Φ from + Γ0 u0 (+ Γ1 u1 when `ramp`) + γ`: [`affine`] from another vector (a walk
/// steps from one of its states into another without copying the first); `to` is unchanged
/// when the result is not finite.
#[inline]
pub fn affine_from(
    d: &Discretisation,
    from: &Vec20,
    to: &mut Vec20,
    u0: &Vec4,
    u1: &Vec4,
    ramp: bool,
) -> bool {
    let (from, to, u0) = (&from.data.0[0], &mut to.data.0[0], &u0.data.0[0]);
    if ramp {
        affine_ramp_from(d, from, to, u0, &u1.data.0[0])
    } else {
        affine_held_from(d, from, to, u0)
    }
}

/// The product column by column, in the order stated above (the first column assigns), and
/// whether it is finite; inlined into each version, the sums stay in registers until stored.
#[inline(always)]
fn body(d: &Discretisation, x: &Col, u0: &[f64; 4], u1: Option<&[f64; 4]>) -> (Col, bool) {
    let phi: &[Col; N] = &d.phi.data.0;
    let mut acc = [0.0f64; N];
    for i in 0..N {
        acc[i] = phi[0][i] * x[0];
    }
    for j in 1..N {
        let s = x[j];
        for i in 0..N {
            acc[i] += phi[j][i] * s;
        }
    }
    add_columns(&mut acc, &d.gamma0.data.0, u0);
    if let Some(u1) = u1 {
        add_columns(&mut acc, &d.gamma1.data.0, u1);
    }
    let offset: &Col = &d.offset.data.0[0];
    for i in 0..N {
        acc[i] += offset[i];
    }
    // v·0 is ±0 for a finite v and NaN otherwise; four lanes of partial sums keep it one
    // vector operation per register instead of twenty compares and branches.
    let mut lanes = [0.0f64; 4];
    for c in 0..N / 4 {
        for k in 0..4 {
            let v = acc[4 * c + k];
            lanes[k] += v * 0.0;
        }
    }
    let finite = (lanes[0] + lanes[1] + lanes[2] + lanes[3]) == 0.0;
    (acc, finite)
}

/// Stores the product in `to` if it is finite.
#[inline(always)]
fn store((acc, finite): (Col, bool), to: &mut Col) -> bool {
    if finite {
        *to = acc;
    }
    finite
}

/// `acc += g·u`, one column after the other.
#[inline(always)]
fn add_columns(acc: &mut Col, g: &[Col; 4], u: &[f64; 4]) {
    for j in 0..4 {
        let s = u[j];
        for i in 0..N {
            acc[i] += g[j][i] * s;
        }
    }
}

#[multiversion(targets("x86_64+avx"))]
fn affine_held(d: &Discretisation, x: &mut Col, u0: &[f64; 4]) -> bool {
    store(body(d, x, u0, None), x)
}

#[multiversion(targets("x86_64+avx"))]
fn affine_ramp(d: &Discretisation, x: &mut Col, u0: &[f64; 4], u1: &[f64; 4]) -> bool {
    store(body(d, x, u0, Some(u1)), x)
}

#[multiversion(targets("x86_64+avx"))]
fn affine_held_from(d: &Discretisation, from: &Col, to: &mut Col, u0: &[f64; 4]) -> bool {
    store(body(d, from, u0, None), to)
}

#[multiversion(targets("x86_64+avx"))]
fn affine_ramp_from(
    d: &Discretisation,
    from: &Col,
    to: &mut Col,
    u0: &[f64; 4],
    u1: &[f64; 4],
) -> bool {
    store(body(d, from, u0, Some(u1)), to)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::truck::assembly::{Mat20, Mat20x4};

    fn disc(phi: Mat20, gamma0: Mat20x4, gamma1: Mat20x4, offset: Vec20) -> Discretisation {
        Discretisation {
            h: 1e-3,
            phi,
            gamma0,
            gamma1,
            offset,
        }
    }

    /// A value spread over many binades and both signs, so that every rounding shows.
    fn v(k: usize) -> f64 {
        let s = ((k as f64) * 0.618_033_988_749_895).fract();
        (s - 0.5) * 10f64.powi((k % 9) as i32 - 4)
    }

    #[test]
    fn apply_is_gemv_bit_for_bit() {
        // The former step, nalgebra's gemv in the order it has always used, is the reference:
        // the kernel (AVX where the CPU has it, as on the machines the tests run on) must give
        // the same bits, not nearly the same.
        #[cfg(target_arch = "x86_64")]
        eprintln!(
            "AVX on this CPU: {}",
            std::arch::is_x86_feature_detected!("avx")
        );
        for trial in 0..50 {
            let o = 1000 * trial;
            let phi = Mat20::from_fn(|i, j| v(o + 20 * j + i));
            let g0 = Mat20x4::from_fn(|i, j| v(o + 400 + 20 * j + i));
            let g1 = Mat20x4::from_fn(|i, j| v(o + 480 + 20 * j + i));
            let off = Vec20::from_fn(|i, _| v(o + 560 + i));
            let x = Vec20::from_fn(|i, _| v(o + 600 + i));
            let (u0, u1) = (
                Vec4::from_fn(|i, _| v(o + 620 + i)),
                Vec4::from_fn(|i, _| v(o + 630 + i)),
            );
            for ramp in [false, true] {
                let mut want = Vec20::zeros();
                want.gemv(1.0, &phi, &x, 0.0);
                want.gemv(1.0, &g0, &u0, 1.0);
                if ramp {
                    want.gemv(1.0, &g1, &u1, 1.0);
                }
                want += &off;
                let d = disc(phi, g0, g1, off);
                let mut in_place = x;
                assert!(affine(&d, &mut in_place, &u0, &u1, ramp));
                // From another vector: into one holding something else, x itself unchanged.
                let mut into = Vec20::repeat(7.0);
                assert!(affine_from(&d, &x, &mut into, &u0, &u1, ramp));
                assert_eq!(x, Vec20::from_fn(|i, _| v(o + 600 + i)));
                for (how, got) in [("in place", in_place), ("from x", into)] {
                    for i in 0..N {
                        assert_eq!(
                            got[i].to_bits(),
                            want[i].to_bits(),
                            "trial {trial}, ramp {ramp}, {how}, row {i}: {} against {}",
                            got[i],
                            want[i]
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn a_non_finite_entry_anywhere_is_reported_and_leaves_x_unchanged() {
        let (phi, g) = (Mat20::repeat(0.5), Mat20x4::repeat(0.25));
        let u = Vec4::repeat(1.0);
        let mut x = Vec20::repeat(1.0);
        assert!(affine(
            &disc(phi, g, g, Vec20::zeros()),
            &mut x,
            &u,
            &u,
            true
        ));
        assert_eq!(x, Vec20::repeat(0.5 * 20.0 + 0.25 * 8.0));
        for bad in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
            for row in 0..N {
                let mut off = Vec20::zeros();
                off[row] = bad;
                let mut x = Vec20::repeat(1.0);
                assert!(
                    !affine(&disc(phi, g, g, off), &mut x, &u, &u, false),
                    "{bad} in row {row}"
                );
                assert_eq!(x, Vec20::repeat(1.0), "{bad} in row {row}: x changed");
                let mut to = Vec20::repeat(3.0);
                assert!(
                    !affine_from(&disc(phi, g, g, off), &x, &mut to, &u, &u, true),
                    "{bad} in row {row}, from x"
                );
                assert_eq!(to, Vec20::repeat(3.0), "{bad} in row {row}: `to` changed");
            }
        }
        // An overflow of finite entries is non-finite too.
        let mut x = Vec20::repeat(2.0);
        let huge = disc(Mat20::repeat(f64::MAX), g, g, Vec20::zeros());
        assert!(!affine(&huge, &mut x, &u, &u, false));
    }
}
