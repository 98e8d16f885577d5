//! Natural frequencies and eigenvalues of the vehicle (in contact with the road).

use nalgebra::{Complex, SymmetricEigen};

use super::assembly::{Assembly, Mat10, Mat20};

/// Undamped natural frequencies, Hz, ascending: `K φ = ω² M φ`, solved in the symmetric form
/// `M^-1/2 K M^-1/2`.
pub fn natural_frequencies(asm: &Assembly) -> [f64; 10] {
    let s = Mat10::from_diagonal(&asm.mass.map(|m| 1.0 / m.sqrt()));
    let ks = s * asm.stiffness * s;
    let ks = (ks + ks.transpose()) * 0.5;
    let eig = SymmetricEigen::new(ks);
    let mut f: [f64; 10] = std::array::from_fn(|i| eig.eigenvalues[i].max(0.0).sqrt() / (2.0 * std::f64::consts::PI));
    f.sort_by(f64::total_cmp);
    f
}

/// The 20 eigenvalues of A, 1/s, sorted by modulus, then by imaginary part.
pub fn eigenvalues(a: &Mat20) -> [Complex<f64>; 20] {
    let ev = a.complex_eigenvalues();
    let mut v: [Complex<f64>; 20] = std::array::from_fn(|i| ev[i]);
    v.sort_by(|x, y| x.norm().total_cmp(&y.norm()).then(x.im.total_cmp(&y.im)));
    v
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::assembly::assemble;
    use crate::model::params::Params;

    #[test]
    fn eigenvalues_are_stable_and_frequencies_plausible() {
        let asm = assemble(&Params::default(), [true; 4]);
        let ev = eigenvalues(&asm.state_space().a);
        assert!(ev.iter().all(|l| l.re < 0.0), "{ev:?}");
        let f = natural_frequencies(&asm);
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
        let ev = eigenvalues(&asm.state_space().a);
        let mut f_eig: Vec<f64> = ev.iter().filter(|l| l.im > 0.0).map(|l| l.im / (2.0 * std::f64::consts::PI)).collect();
        f_eig.sort_by(f64::total_cmp);
        let f = natural_frequencies(&asm);
        assert_eq!(f_eig.len(), 10);
        for (a, b) in f.iter().zip(&f_eig) {
            assert!((a - b).abs() < 1e-6 * b, "{a} vs {b}");
        }
    }
}
