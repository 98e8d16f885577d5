//! The model's spring–damper elements, each as a deflection row over the coordinates.
//!
//! Coordinates `q` (report B.1, design note order), all measured upward / nose-down positive:
//! `[y, y1, y2, phi1, Y, y3, y4, phi2, w, phi3]`. A point at distance `l` ahead of a body's
//! CoG is at height `y − l·phi` (so positive pitch lowers the front), as in equations 7–17.
//!
//! Every element acts on an *extension* `δ = g·q − z_i` (z_i only for tyres); its force on the
//! coordinates is `−k·δ·g − c·δ̇·g`, so it adds `k·g·gᵀ` to the stiffness matrix. The rows are
//! read straight off the report's equations of motion.

use super::params::Params;

/// Number of generalized coordinates.
pub const NQ: usize = 10;

/// Indices into `q`.
pub mod coord {
    pub const Y: usize = 0; // truck heave
    pub const Y1: usize = 1; // truck front axle group
    pub const Y2: usize = 2; // truck rear axle group
    pub const PHI1: usize = 3; // truck pitch
    pub const YT: usize = 4; // trailer heave (the report's capital Y)
    pub const Y3: usize = 5; // trailer front axle group
    pub const Y4: usize = 6; // trailer rear axle group
    pub const PHI2: usize = 7; // trailer pitch
    pub const W: usize = 8; // drawbar heave
    pub const PHI3: usize = 9; // drawbar pitch
    /// The unsprung coordinate of axle group i (0..4), on which tyre i acts.
    pub const AXLE: [usize; 4] = [Y1, Y2, Y3, Y4];
}

/// A linear spring–damper acting on the extension `g·q − (z_i if tyre)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    pub name: &'static str,
    /// N/m
    pub stiffness: f64,
    /// N·s/m
    pub damping: f64,
    /// ∂δ/∂q, dimensionless for heave and m/rad for pitch.
    pub row: [f64; NQ],
    /// For a tyre: the axle group index whose road height enters the extension.
    pub road: Option<usize>,
}

fn row(entries: &[(usize, f64)]) -> [f64; NQ] {
    let mut g = [0.0; NQ];
    for &(i, v) in entries {
        g[i] += v;
    }
    g
}

/// The four suspension groups and the two drawbar joints.
pub fn body_elements(p: &Params) -> [Element; 6] {
    use coord::*;
    [
        // eq. 7 / 9 / 11: front spring attachment y − lf·phi1 above axle y1
        Element {
            name: "truck front suspension",
            stiffness: p.Csf,
            damping: p.Dsf,
            row: row(&[(Y, 1.0), (PHI1, -p.lf), (Y1, -1.0)]),
            road: None,
        },
        // eq. 7 / 9 / 12
        Element {
            name: "truck rear suspension",
            stiffness: p.Csr,
            damping: p.Dsr,
            row: row(&[(Y, 1.0), (PHI1, p.lr), (Y2, -1.0)]),
            road: None,
        },
        // eq. 8 / 10 / 13
        Element {
            name: "trailer front suspension",
            stiffness: p.Csft,
            damping: p.Dsft,
            row: row(&[(YT, 1.0), (PHI2, -p.lft), (Y3, -1.0)]),
            road: None,
        },
        // eq. 8 / 10 / 14
        Element {
            name: "trailer rear suspension",
            stiffness: p.Csrt,
            damping: p.Dsrt,
            row: row(&[(YT, 1.0), (PHI2, p.lrt), (Y4, -1.0)]),
            road: None,
        },
        // eq. 7 / 9 / 16 / 17: truck joint y + a1·phi1 against drawbar front end w − lfd·phi3
        Element {
            name: "drawbar front joint",
            stiffness: p.Csd,
            damping: p.Dsd,
            row: row(&[(Y, 1.0), (PHI1, p.a1), (W, -1.0), (PHI3, p.lfd)]),
            road: None,
        },
        // eq. 8 / 10 / 16 / 17: trailer joint Y − a2·phi2 against drawbar rear end w + lrd·phi3
        // (eq. 15 prints w − lrd·phi3; eqs. 8, 16, 17 and the script use this sign)
        Element {
            name: "drawbar rear joint",
            stiffness: p.Csd,
            damping: p.Dsd,
            row: row(&[(YT, 1.0), (PHI2, -p.a2), (W, -1.0), (PHI3, -p.lrd)]),
            road: None,
        },
    ]
}

/// The four tyres (eqs. 11–14): extension `y_i − z_i`.
pub fn tyre_elements(p: &Params) -> [Element; 4] {
    let k = [p.Cwf, p.Cwr, p.Cwtf, p.Cwtr];
    let c = [p.Dwf, p.Dwr, p.Dwtf, p.Dwtr];
    let names = [
        "truck front tyres",
        "truck rear tyres",
        "trailer front tyres",
        "trailer rear tyres",
    ];
    std::array::from_fn(|i| Element {
        name: names[i],
        stiffness: k[i],
        damping: c[i],
        row: row(&[(coord::AXLE[i], 1.0)]),
        road: Some(i),
    })
}
