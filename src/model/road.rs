//! Road profiles along the road coordinate x (m), heights upward positive (m).

use std::f64::consts::PI;

/// The report's speed bump (appendix D.1): a half sine of `height` over `width`, starting at
/// `start`.
pub fn bump(x: f64, start: f64, width: f64, height: f64) -> f64 {
    let s = (x - start) / width;
    if (0.0..=1.0).contains(&s) {
        height * (PI * s).sin()
    } else {
        0.0
    }
}

/// Slope of [`bump`], m/m.
pub fn bump_slope(x: f64, start: f64, width: f64, height: f64) -> f64 {
    let s = (x - start) / width;
    if (0.0..=1.0).contains(&s) {
        height * PI / width * (PI * s).cos()
    } else {
        0.0
    }
}

/// The report's expansion-joint step (appendix D.2): `height` from `at` on.
pub fn step(x: f64, at: f64, height: f64) -> f64 {
    if x >= at {
        height
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bump_shape() {
        assert_eq!(bump(9.99, 10.0, 0.5, 0.1), 0.0);
        assert!((bump(10.25, 10.0, 0.5, 0.1) - 0.1).abs() < 1e-15);
        assert!(bump(10.5, 10.0, 0.5, 0.1).abs() < 1e-15);
        let h = 1e-6;
        let fd = (bump(10.1 + h, 10.0, 0.5, 0.1) - bump(10.1 - h, 10.0, 0.5, 0.1)) / (2.0 * h);
        assert!((fd - bump_slope(10.1, 10.0, 0.5, 0.1)).abs() < 1e-6);
        assert_eq!(step(0.99, 1.0, 0.03), 0.0);
        assert_eq!(step(1.0, 1.0, 0.03), 0.03);
    }
}
