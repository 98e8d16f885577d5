//! A simply supported Euler–Bernoulli beam by modal superposition, under moving point loads.
//!
//! Road coordinate x, the left support at x0, span L; ξ = x − x0. Mode j = 1, 2, …:
//! φ_j(ξ) = sin(jπξ/L) on the span (0 off it), ω_j = (jπ/L)²·√(EI/μ), and
//! q̈_j + 2ζω_j q̇_j + ω_j² q_j = Q_j = (2/(μL))·Σ_i F_i φ_j(ξ_i); the deflection (downward
//! positive) is v(ξ) = Σ_j q_j φ_j(ξ). Loads F_i press down (N).
//!
//! The midspan bending moment (sagging positive) uses the mode-acceleration method: the exact
//! static moment of the current loads plus the modal dynamic part,
//! M = M_static(loads) + EI·Σ_j (jπ/L)²·(q_j − Q_j/ω_j²)·φ_j(L/2), which converges with a few
//! modes where the plain modal sum EI·Σ (jπ/L)² q_j φ_j converges as 1/j².

use std::f64::consts::PI;

/// Beam properties, SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Beam {
    /// Span, m.
    pub span: f64,
    /// Bending stiffness, N·m².
    pub ei: f64,
    /// Mass per length, kg/m.
    pub mu: f64,
    /// Modal damping ratio of every mode.
    pub zeta: f64,
    /// Road coordinate of the left support, m.
    pub x0: f64,
    pub modes: usize,
}

impl Beam {
    /// ω_j, rad/s, j = 1..modes.
    pub fn omega(&self, j: usize) -> f64 {
        (j as f64 * PI / self.span).powi(2) * (self.ei / self.mu).sqrt()
    }

    /// φ_j at road coordinate x (0 off the span).
    #[inline]
    pub fn shape(&self, j: usize, x: f64) -> f64 {
        let xi = x - self.x0;
        if (0.0..=self.span).contains(&xi) {
            (j as f64 * PI * xi / self.span).sin()
        } else {
            0.0
        }
    }

    /// dφ_j/dx at x (0 off the span).
    pub fn shape_slope(&self, j: usize, x: f64) -> f64 {
        let xi = x - self.x0;
        if (0.0..=self.span).contains(&xi) {
            let k = j as f64 * PI / self.span;
            k * (k * xi).cos()
        } else {
            0.0
        }
    }

    /// Modal force Q_j of loads (F_i, x_i), m/s² per unit modal coordinate.
    pub fn modal_force(&self, j: usize, loads: &[f64], positions: &[f64]) -> f64 {
        2.0 / (self.mu * self.span)
            * loads
                .iter()
                .zip(positions)
                .map(|(f, x)| f * self.shape(j, *x))
                .sum::<f64>()
    }

    /// Exact static midspan moment of the loads, N·m, sagging positive.
    pub fn static_midspan_moment(&self, loads: &[f64], positions: &[f64]) -> f64 {
        loads
            .iter()
            .zip(positions)
            .map(|(f, x)| {
                let a = x - self.x0;
                if (0.0..=self.span).contains(&a) {
                    f * a.min(self.span - a) / 2.0
                } else {
                    0.0
                }
            })
            .sum()
    }

    /// Exact static deflection at road coordinate `at` of the loads, m, downward (zero off
    /// the span): a load P at a from the left support, b = L − a, deflects x ≤ a by
    /// P·b·x·(L² − b² − x²)/(6·L·EI), and x > a by the mirror image.
    pub fn static_deflection(&self, at: f64, loads: &[f64], positions: &[f64]) -> f64 {
        let (l, x) = (self.span, at - self.x0);
        if !(0.0..=l).contains(&x) {
            return 0.0;
        }
        loads
            .iter()
            .zip(positions)
            .map(|(p, pos)| {
                let a = pos - self.x0;
                if !(0.0..=l).contains(&a) {
                    return 0.0;
                }
                let b = l - a;
                if x <= a {
                    p * b * x * (l * l - b * b - x * x) / (6.0 * l * self.ei)
                } else {
                    let xr = l - x;
                    p * a * xr * (l * l - a * a - xr * xr) / (6.0 * l * self.ei)
                }
            })
            .sum()
    }

    /// Exact static midspan deflection of the loads, m, downward.
    pub fn static_midspan_deflection(&self, loads: &[f64], positions: &[f64]) -> f64 {
        loads
            .iter()
            .zip(positions)
            .map(|(f, x)| {
                let a0 = x - self.x0;
                if (0.0..=self.span).contains(&a0) {
                    let a = a0.min(self.span - a0);
                    f * a * (3.0 * self.span.powi(2) - 4.0 * a * a) / (48.0 * self.ei)
                } else {
                    0.0
                }
            })
            .sum()
    }

    /// Advances mode j over h for a modal force held over the step, exactly.
    pub fn step_mode(&self, j: usize, q: &mut f64, qd: &mut f64, force: f64, h: f64) {
        step_mode(self.omega(j), self.zeta, q, qd, force, h)
    }
}

/// A load effect of the beam, with the conventions of structural analysis: a moment sagging
/// positive, a shear V = dM/dx (so V = R_left just right of the left support), a reaction
/// upward positive. Sections are at ξ from the left support, m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BeamEffect {
    Moment(f64),
    Shear(f64),
    LeftReaction,
    RightReaction,
}

/// The beam's effects, at most [`super::modes::MAX_EFFECTS`]: with `sections` = 0 the moment
/// and the shear at ξ = `section` and both reactions; with `sections` = N ≥ 1 the moment at N
/// sections ξ_k = k·L/(N + 1), k = 1..N (an envelope along the span).
pub fn beam_effects(span: f64, section: f64, sections: usize) -> Vec<BeamEffect> {
    (0..super::modes::MAX_EFFECTS)
        .map_while(|k| beam_effect(span, section, sections, k))
        .collect()
}

/// Effect k (0-based) of [`beam_effects`], without building the list (Bridge.fmu asks for it
/// at every output).
pub fn beam_effect(span: f64, section: f64, sections: usize, k: usize) -> Option<BeamEffect> {
    match (sections, k) {
        (0, 0) => Some(BeamEffect::Moment(section)),
        (0, 1) => Some(BeamEffect::Shear(section)),
        (0, 2) => Some(BeamEffect::LeftReaction),
        (0, 3) => Some(BeamEffect::RightReaction),
        (0, _) => None,
        (n, k) if k < n => Some(BeamEffect::Moment((k + 1) as f64 * span / (n + 1) as f64)),
        _ => None,
    }
}

impl BeamEffect {
    /// The name in the reports: M_out, V_out, R_left, R_right, or M_x<ξ> on an envelope.
    pub fn name(&self, envelope: bool) -> String {
        match self {
            BeamEffect::Moment(s) if envelope => format!("M_x{}", (s * 1e3).round() / 1e3),
            BeamEffect::Moment(_) => "M_out".into(),
            BeamEffect::Shear(_) => "V_out".into(),
            BeamEffect::LeftReaction => "R_left".into(),
            BeamEffect::RightReaction => "R_right".into(),
        }
    }

    pub fn kind(&self) -> super::modes::Kind {
        use super::modes::Kind;
        match self {
            BeamEffect::Moment(_) => Kind::Moment,
            BeamEffect::Shear(_) => Kind::Shear,
            _ => Kind::Reaction,
        }
    }

    pub fn unit(&self) -> &'static str {
        match self {
            BeamEffect::Moment(_) => "N.m",
            _ => "N",
        }
    }

    /// The section's ξ (the reactions': their support's).
    pub fn at(&self, span: f64) -> f64 {
        match *self {
            BeamEffect::Moment(s) | BeamEffect::Shear(s) => s,
            BeamEffect::LeftReaction => 0.0,
            BeamEffect::RightReaction => span,
        }
    }

    /// The closed-form static influence: the effect of 1 N pressing down at road coordinate
    /// x (0 off the span). A load at a from the left support, b = L − a: R_left = b/L,
    /// R_right = a/L; at section s, M = a·(L − s)/L for a ≤ s and s·b/L beyond, V = −a/L for
    /// a < s and b/L from s on (a load on the section counts as right of it).
    pub fn influence(&self, beam: &Beam, x: f64) -> f64 {
        let (l, a) = (beam.span, x - beam.x0);
        if !(0.0..=l).contains(&a) {
            return 0.0;
        }
        let b = l - a;
        match *self {
            BeamEffect::Moment(s) if a <= s => a * (l - s) / l,
            BeamEffect::Moment(s) => s * b / l,
            BeamEffect::Shear(s) if a < s => -a / l,
            BeamEffect::Shear(_) => b / l,
            BeamEffect::LeftReaction => b / l,
            BeamEffect::RightReaction => a / l,
        }
    }

    /// The effect with the beam displaced by mode j's sine (q_j = 1 m downward at its
    /// crest), k = jπ/L: M = EI·k²·sin(k·s), V = EI·k³·cos(k·s), R_left = V(0), R_right =
    /// −V(L).
    pub fn modal(&self, beam: &Beam, j: usize) -> f64 {
        let k = j as f64 * PI / beam.span;
        let (m, v) = (beam.ei * k * k, beam.ei * k * k * k);
        match *self {
            BeamEffect::Moment(s) if (0.0..=beam.span).contains(&s) => m * (k * s).sin(),
            BeamEffect::Shear(s) if (0.0..=beam.span).contains(&s) => v * (k * s).cos(),
            BeamEffect::Moment(_) | BeamEffect::Shear(_) => 0.0,
            BeamEffect::LeftReaction => v,
            BeamEffect::RightReaction => -v * (j as f64 * PI).cos(),
        }
    }
}

/// One exact step of a modal oscillator q̈ + 2ζωq̇ + ω²q = force (held over h): underdamped,
/// critically damped or overdamped.
pub fn step_mode(w: f64, z: f64, q: &mut f64, qd: &mut f64, force: f64, h: f64) {
    let qp = force / (w * w);
    let (e0, ed0) = (*q - qp, *qd);
    let s = (-z * w * h).exp();
    if z < 1.0 {
        let wd = w * (1.0 - z * z).sqrt();
        let (co, sn) = ((wd * h).cos(), (wd * h).sin());
        *q = qp + s * (e0 * (co + z * w / wd * sn) + ed0 * sn / wd);
        *qd = s * (-e0 * w * w / wd * sn + ed0 * (co - z * w / wd * sn));
    } else {
        // Critically or over-damped (ζ ≥ 1): the critically damped form at ζ = 1, and
        // hyperbolic functions above.
        if z == 1.0 {
            *q = qp + s * (e0 * (1.0 + w * h) + ed0 * h);
            *qd = s * (ed0 * (1.0 - w * h) - e0 * w * w * h);
        } else {
            let wd = w * (z * z - 1.0).sqrt();
            let (ch, sh) = ((wd * h).cosh(), (wd * h).sinh());
            *q = qp + s * (e0 * (ch + z * w / wd * sh) + ed0 * sh / wd);
            *qd = s * (e0 * w * w / wd * -sh + ed0 * (ch - z * w / wd * sh));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn beam() -> Beam {
        Beam {
            span: 10.0,
            ei: 2.2e9,
            mu: 5250.0,
            zeta: 0.022,
            x0: 20.0,
            modes: 10,
        }
    }

    /// A held load: the exact step solves the modal ODE (checked against a fine RK4).
    #[test]
    fn exact_mode_step_matches_fine_integration() {
        for zeta in [0.0, 0.022, 1.0, 2.5] {
            let b = Beam { zeta, ..beam() };
            let (j, force, h) = (2, 3.0, 0.01);
            let (mut q, mut qd) = (1e-3, -0.02);
            let (w, z) = (b.omega(j), b.zeta);
            let f = |q: f64, qd: f64| (qd, force - 2.0 * z * w * qd - w * w * q);
            let (mut y, mut yd) = (q, qd);
            let n = 20_000;
            let dt = h / n as f64;
            for _ in 0..n {
                let k1 = f(y, yd);
                let k2 = f(y + dt / 2.0 * k1.0, yd + dt / 2.0 * k1.1);
                let k3 = f(y + dt / 2.0 * k2.0, yd + dt / 2.0 * k2.1);
                let k4 = f(y + dt * k3.0, yd + dt * k3.1);
                y += dt / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
                yd += dt / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
            }
            b.step_mode(j, &mut q, &mut qd, force, h);
            assert!(
                (q - y).abs() < 1e-12 && (qd - yd).abs() < 1e-9,
                "ζ = {zeta}: {q} {qd} vs {y} {yd}"
            );
        }
    }

    /// The deflection anywhere: at midspan the midspan formula, and Maxwell–Betti symmetry
    /// (the deflection at x from a load at a equals that at a from the load at x).
    #[test]
    fn static_deflection_anywhere() {
        let b = beam();
        let (f, x) = ([1e5, 5e4], [23.0, 27.5]);
        let mid = b.x0 + b.span / 2.0;
        assert!(
            (b.static_deflection(mid, &f, &x) - b.static_midspan_deflection(&f, &x)).abs() < 1e-15
        );
        let (u, v) = (
            b.static_deflection(26.1, &[1.0], &[21.3]),
            b.static_deflection(21.3, &[1.0], &[26.1]),
        );
        assert!((u - v).abs() < 1e-22 && u > 0.0, "{u} {v}");
        assert_eq!(b.static_deflection(19.0, &f, &x), 0.0);
    }

    /// The static modal series converges to the closed-form deflection and moment.
    #[test]
    fn static_series_converge_to_the_closed_forms() {
        let b = Beam {
            modes: 200,
            ..beam()
        };
        let (loads, xs) = ([1e5, 5e4], [23.0, 27.5]);
        let mid = b.x0 + b.span / 2.0;
        let (mut v, mut m) = (0.0, 0.0);
        for j in 1..=b.modes {
            let qs = b.modal_force(j, &loads, &xs) / b.omega(j).powi(2);
            v += qs * b.shape(j, mid);
            m += b.ei * (j as f64 * PI / b.span).powi(2) * qs * b.shape(j, mid);
        }
        let (v0, m0) = (
            b.static_midspan_deflection(&loads, &xs),
            b.static_midspan_moment(&loads, &xs),
        );
        assert!((v - v0).abs() < 1e-9 * v0, "{v} vs {v0}");
        assert!((m - m0).abs() < 2e-3 * m0, "{m} vs {m0}");
    }
}
