//! Assembly of the equations of motion `M q̈ + C q̇ + K q = B_z z + B_ż ż + f_g`
//! and their first-order state-space form `ẋ = A x + B u + E u̇ + b`, with `x = [q; q̇]`.

use nalgebra::{SMatrix, SVector};

pub use super::elements::NQ;
use super::elements::{body_elements, coord, tyre_elements, Element};
use super::params::Params;

/// Number of states, `[q; q̇]`.
pub const NX: usize = 2 * NQ;
/// Number of road inputs, z1..z4.
pub const NU: usize = 4;

pub type Mat10 = SMatrix<f64, NQ, NQ>;
pub type Vec10 = SVector<f64, NQ>;
pub type Mat10x4 = SMatrix<f64, NQ, NU>;
pub type Mat20 = SMatrix<f64, NX, NX>;
pub type Mat20x4 = SMatrix<f64, NX, NU>;
pub type Vec20 = SVector<f64, NX>;
pub type Vec4 = SVector<f64, NU>;

/// Second-order matrices of the half vehicle.
#[derive(Clone, Debug)]
pub struct Assembly {
    /// Diagonal of M: kg for heave, kg·m² for pitch coordinates.
    pub mass: Vec10,
    /// K = Σ k·g·gᵀ, N/m (N or N·m per m or rad).
    pub stiffness: Mat10,
    /// C = Σ c·g·gᵀ, N·s/m.
    pub damping: Mat10,
    /// Column i: tyre stiffness of group i times its row — the force per metre of road z_i.
    pub road_stiffness: Mat10x4,
    /// Column i: tyre damping of group i times its row — the force per m/s of ż_i.
    pub road_damping: Mat10x4,
    /// Weight on each coordinate, N (negative: downward).
    pub gravity: Vec10,
}

/// First-order form, `ẋ = A x + B u + E u̇ (+ b)`.
#[derive(Clone, Debug)]
pub struct StateSpace {
    pub a: Mat20,
    pub b: Mat20x4,
    pub e: Mat20x4,
}

/// Assembles M, K, C, the road input matrices and gravity. `contact[i]` includes tyre i (all
/// true for the report's linear model).
pub fn assemble(p: &Params, contact: [bool; 4]) -> Assembly {
    let d = p.derived();
    use coord::*;
    let mut mass = Vec10::zeros();
    mass[Y] = d.m_c;
    mass[Y1] = p.m_uf;
    mass[Y2] = p.m_ur;
    mass[PHI1] = d.Iy;
    mass[YT] = d.m_ct;
    mass[Y3] = p.m_uft;
    mass[Y4] = p.m_urt;
    mass[PHI2] = d.Iyt;
    mass[W] = p.m_d;
    mass[PHI3] = d.Iyd;

    let mut gravity = Vec10::zeros();
    for i in [Y, Y1, Y2, YT, Y3, Y4, W] {
        gravity[i] = -mass[i] * p.g;
    }

    let mut asm = Assembly {
        mass,
        stiffness: Mat10::zeros(),
        damping: Mat10::zeros(),
        road_stiffness: Mat10x4::zeros(),
        road_damping: Mat10x4::zeros(),
        gravity,
    };
    for el in body_elements(p).iter() {
        add_element(&mut asm, el);
    }
    for (i, el) in tyre_elements(p).iter().enumerate() {
        if contact[i] {
            add_element(&mut asm, el);
        }
    }
    asm
}

fn add_element(asm: &mut Assembly, el: &Element) {
    let g = Vec10::from_column_slice(&el.row);
    let ggt = g * g.transpose();
    asm.stiffness += el.stiffness * ggt;
    asm.damping += el.damping * ggt;
    if let Some(i) = el.road {
        // δ = g·q − z_i: the term −k·δ·g contributes +k·g·z_i.
        asm.road_stiffness.set_column(i, &(el.stiffness * g));
        asm.road_damping.set_column(i, &(el.damping * g));
    }
}

impl Assembly {
    /// `A = [0 I; −M⁻¹K −M⁻¹C]`, `B = [0; M⁻¹B_z]`, `E = [0; M⁻¹B_ż]`.
    pub fn state_space(&self) -> StateSpace {
        let minv = Mat10::from_diagonal(&self.mass.map(|m| 1.0 / m));
        let mut a = Mat20::zeros();
        a.fixed_view_mut::<NQ, NQ>(0, NQ)
            .copy_from(&Mat10::identity());
        a.fixed_view_mut::<NQ, NQ>(NQ, 0)
            .copy_from(&(-minv * self.stiffness));
        a.fixed_view_mut::<NQ, NQ>(NQ, NQ)
            .copy_from(&(-minv * self.damping));
        let mut b = Mat20x4::zeros();
        b.fixed_view_mut::<NQ, NU>(NQ, 0)
            .copy_from(&(minv * self.road_stiffness));
        let mut e = Mat20x4::zeros();
        e.fixed_view_mut::<NQ, NU>(NQ, 0)
            .copy_from(&(minv * self.road_damping));
        StateSpace { a, b, e }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The script's stiffness matrix (its variable `C`, which is −K), typed from appendix B.2
    /// lines 149–158 as printed.
    #[allow(non_snake_case)]
    fn script_minus_k(p: &Params) -> Mat10 {
        let (Csf, Csr, Csd, Cwf, Cwr) = (p.Csf, p.Csr, p.Csd, p.Cwf, p.Cwr);
        let (Csft, Csrt, Cwtf, Cwtr) = (p.Csft, p.Csrt, p.Cwtf, p.Cwtr);
        let (lf, lr, lft, lrt, a1, a2, lfd, lrd) =
            (p.lf, p.lr, p.lft, p.lrt, p.a1, p.a2, p.lfd, p.lrd);
        #[rustfmt::skip]
        let rows: [[f64; 10]; 10] = [
            [-(Csf+Csr+Csd), Csf, Csr, -Csr*lr+Csf*lf-Csd*a1, 0., 0., 0., 0., Csd, -Csd*lfd],
            [Csf, -(Csf+Cwf), 0., -Csf*lf, 0., 0., 0., 0., 0., 0.],
            [Csr, 0., -(Csr+Cwr), Csr*lr, 0., 0., 0., 0., 0., 0.],
            [-Csr*lr+Csf*lf-Csd*a1, -Csf*lf, Csr*lr, -(Csr*lr*lr+Csf*lf*lf+Csd*a1*a1), 0., 0., 0., 0., Csd*a1, -Csd*lfd*a1],
            [0., 0., 0., 0., -(Csft+Csrt+Csd), Csft, Csrt, -Csrt*lrt+Csft*lft+Csd*a2, Csd, Csd*lrd],
            [0., 0., 0., 0., Csft, -(Csft+Cwtf), 0., -Csft*lft, 0., 0.],
            [0., 0., 0., 0., Csrt, 0., -(Csrt+Cwtr), Csrt*lrt, 0., 0.],
            [0., 0., 0., 0., -Csrt*lrt+Csft*lft+Csd*a2, -Csft*lft, Csrt*lrt, -(Csrt*lrt*lrt+Csft*lft*lft+Csd*a2*a2), -Csd*a2, -Csd*lrd*a2],
            [Csd, 0., 0., Csd*a1, Csd, 0., 0., -Csd*a2, -(Csd+Csd), Csd*lfd-Csd*lrd],
            [-Csd*lfd, 0., 0., -Csd*lfd*a1, Csd*lrd, 0., 0., -Csd*lrd*a2, -Csd*lrd+Csd*lfd, -(Csd*lfd*lfd+Csd*lrd*lrd)],
        ];
        Mat10::from_fn(|i, j| rows[i][j])
    }

    /// The script's damping matrix (its variable `K`, which is −C; no tyre damping), lines 160–169.
    #[allow(non_snake_case)]
    fn script_minus_c(p: &Params) -> Mat10 {
        let (Dsf, Dsr, Dsd, Dsft, Dsrt) = (p.Dsf, p.Dsr, p.Dsd, p.Dsft, p.Dsrt);
        let (lf, lr, lft, lrt, a1, a2, lfd, lrd) =
            (p.lf, p.lr, p.lft, p.lrt, p.a1, p.a2, p.lfd, p.lrd);
        #[rustfmt::skip]
        let rows: [[f64; 10]; 10] = [
            [-(Dsf+Dsr+Dsd), Dsf, Dsr, -Dsr*lr+Dsf*lf-Dsd*a1, 0., 0., 0., 0., Dsd, -Dsd*lfd],
            [Dsf, -Dsf, 0., -Dsf*lf, 0., 0., 0., 0., 0., 0.],
            [Dsr, 0., -Dsr, Dsr*lr, 0., 0., 0., 0., 0., 0.],
            [-Dsr*lr+Dsf*lf-Dsd*a1, -Dsf*lf, Dsr*lr, -(Dsr*lr*lr+Dsf*lf*lf+Dsd*a1*a1), 0., 0., 0., 0., Dsd*a1, -Dsd*lfd*a1],
            [0., 0., 0., 0., -(Dsft+Dsrt+Dsd), Dsft, Dsrt, -Dsrt*lrt+Dsft*lft+Dsd*a2, Dsd, Dsd*lrd],
            [0., 0., 0., 0., Dsft, -Dsft, 0., -Dsft*lft, 0., 0.],
            [0., 0., 0., 0., Dsrt, 0., -Dsrt, Dsrt*lrt, 0., 0.],
            [0., 0., 0., 0., -Dsrt*lrt+Dsft*lft+Dsd*a2, -Dsft*lft, Dsrt*lrt, -(Dsrt*lrt*lrt+Dsft*lft*lft+Dsd*a2*a2), -Dsd*a2, -Dsd*lrd*a2],
            [Dsd, 0., 0., Dsd*a1, Dsd, 0., 0., -Dsd*a2, -(Dsd+Dsd), Dsd*lfd-Dsd*lrd],
            [-Dsd*lfd, 0., 0., -Dsd*lfd*a1, Dsd*lrd, 0., 0., -Dsd*lrd*a2, -Dsd*lrd+Dsd*lfd, -(Dsd*lfd*lfd+Dsd*lrd*lrd)],
        ];
        Mat10::from_fn(|i, j| rows[i][j])
    }

    fn cases() -> Vec<Params> {
        let mut v = Vec::new();
        for base in [Params::default(), Params::report_script()] {
            for lf in [1.0, 0.5, 0.0] {
                v.push(Params {
                    load_fraction: lf,
                    ..base.clone()
                });
            }
        }
        v
    }

    #[test]
    fn stiffness_and_damping_equal_the_script_matrices() {
        for p in cases() {
            let asm = assemble(&p, [true; 4]);
            let dk = (asm.stiffness + script_minus_k(&p)).abs().max();
            let dc = (asm.damping + script_minus_c(&p)).abs().max();
            let scale = asm.stiffness.abs().max();
            assert!(dk <= 1e-12 * scale, "K differs by {dk} for {p:?}");
            assert!(dc <= 1e-12 * asm.damping.abs().max(), "C differs by {dc}");
            assert!(asm.stiffness == asm.stiffness.transpose());
        }
    }

    #[test]
    fn mass_matrix_and_input_matrix_match_the_script() {
        for p in cases() {
            let asm = assemble(&p, [true; 4]);
            let d = p.derived();
            let expect = [
                d.m_c, p.m_uf, p.m_ur, d.Iy, d.m_ct, p.m_uft, p.m_urt, d.Iyt, p.m_d, d.Iyd,
            ];
            assert_eq!(asm.mass.as_slice(), &expect);
            // Script B (lines 180-199): rows 12, 13, 16, 17 (1-based) carry Cw/m_u.
            let ss = asm.state_space();
            let mut b = Mat20x4::zeros();
            b[(11, 0)] = p.Cwf / p.m_uf;
            b[(12, 1)] = p.Cwr / p.m_ur;
            b[(15, 2)] = p.Cwtf / p.m_uft;
            b[(16, 3)] = p.Cwtr / p.m_urt;
            assert!((ss.b - b).abs().max() < 1e-9);
        }
    }

    #[test]
    fn lifted_tyre_leaves_the_stiffness_matrix() {
        let p = Params::default();
        let all = assemble(&p, [true; 4]);
        let lifted = assemble(&p, [true, false, true, true]);
        let d = all.stiffness - lifted.stiffness;
        assert_eq!(d[(coord::Y2, coord::Y2)], p.Cwr);
        assert_eq!(d.abs().sum(), p.Cwr);
        assert_eq!(lifted.road_stiffness.column(1).abs().sum(), 0.0);
    }
}
