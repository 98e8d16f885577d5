//! Natural frequencies and eigenvalues of the vehicle (in contact with the road).

use nalgebra::{Complex, Schur, SymmetricEigen};

use super::assembly::{Assembly, Mat10, Mat20};

/// Iteration limit of the eigen-solvers: a finite 20×20 matrix converges in a few dozen sweeps;
/// the limit turns a pathological parameter set into an error instead of a hang.
const MAX_ITERATIONS: usize = 10_000;

/// Undamped natural frequencies, Hz, ascending: `K φ = ω² M φ`, solved in the symmetric form
/// `M^-1/2 K M^-1/2`. `None` if the matrices are not finite or the solver does not converge.
pub fn natural_frequencies(asm: &Assembly) -> Option<[f64; 10]> {
    let s = Mat10::from_diagonal(&asm.mass.map(|m| 1.0 / m.sqrt()));
    let ks = s * asm.stiffness * s;
    let ks = (ks + ks.transpose()) * 0.5;
    if !ks.iter().all(|v| v.is_finite()) {
        return None;
    }
    let eig = SymmetricEigen::try_new(ks, f64::EPSILON, MAX_ITERATIONS)?;
    let mut f: [f64; 10] =
        std::array::from_fn(|i| eig.eigenvalues[i].max(0.0).sqrt() / (2.0 * std::f64::consts::PI));
    f.sort_by(f64::total_cmp);
    Some(f)
}

/// The 20 eigenvalues of A, 1/s, sorted by modulus, then by imaginary part. `None` if A is not
/// finite or the Schur iteration does not converge.
pub fn eigenvalues(a: &Mat20) -> Option<[Complex<f64>; 20]> {
    if !a.iter().all(|v| v.is_finite()) {
        return None;
    }
    let ev = Schur::try_new(*a, f64::EPSILON, MAX_ITERATIONS)?.complex_eigenvalues();
    let mut v: [Complex<f64>; 20] = std::array::from_fn(|i| ev[i]);
    v.sort_by(|x, y| x.norm().total_cmp(&y.norm()).then(x.im.total_cmp(&y.im)));
    Some(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::truck::assembly::assemble;
    use crate::truck::params::Params;

    #[test]
    fn eigenvalues_are_stable_and_frequencies_plausible() {
        let asm = assemble(&Params::default(), [true; 4]);
        let ev = eigenvalues(&asm.state_space().a).unwrap();
        assert!(ev.iter().all(|l| l.re < 0.0), "{ev:?}");
        let f = natural_frequencies(&asm).unwrap();
        // Body bounce/pitch of a loaded truck: around 1-3 Hz; axle hop: ~10 Hz and above.
        assert!(f[0] > 0.5 && f[0] < 3.0, "{f:?}");
        assert!(f[9] > 10.0, "{f:?}");
    }

    #[test]
    fn undamped_frequencies_match_the_eigenvalues_of_an_undamped_a() {
        let mut p = Params::default();
        for id in [&mut p.Dsf, &mut p.Dsr, &mut p.Dsft, &mut p.Dsrt, &mut p.Dsd] {
            *id = 0.0;
        }
        let asm = assemble(&p, [true; 4]);
        let ev = eigenvalues(&asm.state_space().a).unwrap();
        let mut f_eig: Vec<f64> = ev
            .iter()
            .filter(|l| l.im > 0.0)
            .map(|l| l.im / (2.0 * std::f64::consts::PI))
            .collect();
        f_eig.sort_by(f64::total_cmp);
        let f = natural_frequencies(&asm).unwrap();
        assert_eq!(f_eig.len(), 10);
        for (a, b) in f.iter().zip(&f_eig) {
            assert!((a - b).abs() < 1e-6 * b, "{a} vs {b}");
        }
    }
}
