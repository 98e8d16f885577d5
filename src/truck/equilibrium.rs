//! Static equilibrium: `K q0 = f_g + B_z z0`, the start point of every run.

use super::assembly::{Assembly, Vec10, Vec4};
use super::elements::coord;
use super::ModelError;

/// The vehicle at rest on a road of heights `z0`.
#[derive(Clone, Debug, PartialEq)]
pub struct Equilibrium {
    /// Absolute coordinates at rest (m, rad), from the unloaded spring lengths.
    pub q0: Vec10,
    /// Tyre contact force of each axle group, N, positive in compression.
    pub contact_forces: [f64; 4],
    /// Weight of the half vehicle, N; the contact forces sum to it.
    pub total_weight: f64,
}

/// Solves the static equilibrium. Refuses a singular or ill-conditioned stiffness matrix (a
/// body without support) instead of returning meaningless numbers.
pub fn solve(asm: &Assembly, z0: &Vec4) -> Result<Equilibrium, ModelError> {
    let rhs = asm.gravity + asm.road_stiffness * z0;
    let q0 = solve_spd(asm, &rhs)?;
    let tyre_k: [f64; 4] = std::array::from_fn(|i| asm.road_stiffness[(coord::AXLE[i], i)]);
    let contact_forces = std::array::from_fn(|i| tyre_k[i] * (z0[i] - q0[coord::AXLE[i]]));
    Ok(Equilibrium {
        q0,
        contact_forces,
        total_weight: -asm.gravity.sum(),
    })
}

/// Solves `K q = rhs`. K is symmetric; Cholesky fails exactly when it is not positive definite
/// (a free body, a zero or negative stiffness), which is the case to refuse.
pub fn solve_spd(asm: &Assembly, rhs: &Vec10) -> Result<Vec10, ModelError> {
    let chol = asm.stiffness.cholesky().ok_or_else(|| {
        ModelError::Singular(
            "the stiffness matrix is not positive definite: some body has no elastic support"
                .into(),
        )
    })?;
    let l = chol.l();
    let d = l.diagonal();
    let (lo, hi) = (d.min(), d.max());
    // cond(K) = (hi/lo)²; beyond ~1e14 the static solution has no correct digits left.
    if !(lo > 0.0) || hi / lo > 1e7 {
        return Err(ModelError::Singular(format!(
            "the stiffness matrix is nearly singular (condition number about {:.1e}): check the stiffness parameters",
            (hi / lo).powi(2)
        )));
    }
    let q = chol.solve(rhs);
    if q.iter().all(|v| v.is_finite()) {
        Ok(q)
    } else {
        Err(ModelError::Singular(
            "the static solution is not finite".into(),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::truck::assembly::assemble;
    use crate::truck::params::Params;

    #[test]
    fn contact_forces_carry_the_whole_weight() {
        for lf in [1.0, 0.5, 0.0] {
            let p = Params {
                load_fraction: lf,
                ..Params::default()
            };
            let asm = assemble(&p, [true; 4]);
            let eq = solve(&asm, &Vec4::zeros()).unwrap();
            let d = p.derived();
            let weight = (d.m_c + d.m_ct + p.m_uf + p.m_ur + p.m_uft + p.m_urt + p.m_d) * p.g;
            assert!((eq.total_weight - weight).abs() < 1e-9 * weight);
            let sum: f64 = eq.contact_forces.iter().sum();
            assert!((sum - weight).abs() < 1e-9 * weight, "{sum} vs {weight}");
            // Residual of the equations themselves.
            let r = asm.stiffness * eq.q0 - asm.gravity;
            assert!(r.abs().max() < 1e-9 * weight);
            assert!(eq.contact_forces.iter().all(|&f| f > 0.0));
        }
    }

    #[test]
    fn script_formula_differs_by_the_drawbar_share() {
        // The script's formula splits each body's weight between its own axles only; the
        // equilibrium moves part of the drawbar load from trailer to truck. Totals agree up to
        // the drawbar mass that the formula leaves out.
        let p = Params::default();
        let asm = assemble(&p, [true; 4]);
        let eq = solve(&asm, &Vec4::zeros()).unwrap();
        let script = p.script_static_loads();
        let diff: f64 = eq.contact_forces.iter().sum::<f64>() - script.iter().sum::<f64>();
        assert!((diff - p.m_d * p.g).abs() < 1e-6 * eq.total_weight);
    }

    #[test]
    fn raised_road_lifts_the_vehicle_rigidly() {
        let p = Params::default();
        let asm = assemble(&p, [true; 4]);
        let flat = solve(&asm, &Vec4::zeros()).unwrap();
        let up = solve(&asm, &Vec4::repeat(0.05)).unwrap();
        for i in [coord::Y, coord::Y1, coord::YT, coord::W, coord::Y4] {
            assert!((up.q0[i] - flat.q0[i] - 0.05).abs() < 1e-9);
        }
        for i in 0..4 {
            assert!((up.contact_forces[i] - flat.contact_forces[i]).abs() < 1e-6);
        }
    }
}
