//! A bridge given by its modes along the wheel path: the JSON file of the design ("Bridges
//! given by modes"), written by any finite-element program. `x_m` are positions along the
//! path (m, strictly increasing; the truck is on the bridge between the first and the last),
//! and each mode has `f_hz` (> 0, increasing), `zeta` in [0, 1) and a mass-normalised vertical
//! `shape` at those positions (φᵀMφ = 1 kg), the vertical displacement **upward positive**
//! as FE programs write it. With loads F_i pressing down, η̈ + 2ζωη̇ + ω²η = −Σ φ(x_i)·F_i
//! and the deck moves up by Σ φ(x)·η; a mode's sign is arbitrary and cancels.
//!
//! Between the positions a shape is the natural cubic spline through its values. An
//! Euler–Bernoulli element's own shape between its nodes is a cubic, and a spline through
//! nodal values converges at the same order, O(Δx⁴) (a 1 cm grid puts a 10 m span's tenth
//! mode within 2e-9 of its sine, its first within 2e-13); piecewise-linear interpolation is
//! O(Δx²) (1e-4 for that tenth mode) and kinks the modal force at every node. The natural end condition (zero curvature) is the moment-free
//! end of an abutment's bearing; loads outside [x_m[0], x_m[-1]] carry nothing.

/// At most this many modes in a file.
pub const MAX_FILE_MODES: usize = 100;

/// One mode: circular frequency (rad/s), damping ratio, and its shape's spline.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    pub omega: f64,
    pub zeta: f64,
    /// Shape values at the positions, and the spline's second derivatives there.
    pub shape: Vec<f64>,
    curvature: Vec<f64>,
}

/// A bridge by modes.
#[derive(Clone, Debug, PartialEq)]
pub struct ModalBridge {
    pub x: Vec<f64>,
    pub modes: Vec<Mode>,
    pub source: String,
    /// The JSON it was parsed from (an FMU state carries it, so that a state restores without
    /// the file).
    pub text: String,
}

/// The second derivatives of the natural cubic spline through (x, y) (tridiagonal solve).
fn spline_curvature(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m;
    }
    // Thomas algorithm on the interior equations
    // h_{i-1} m_{i-1} + 2(h_{i-1} + h_i) m_i + h_i m_{i+1} = 6 (d_i − d_{i-1}), m_0 = m_{n-1} = 0.
    let (mut c, mut d) = (vec![0.0; n], vec![0.0; n]);
    for i in 1..n - 1 {
        let (h0, h1) = (x[i] - x[i - 1], x[i + 1] - x[i]);
        let rhs = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
        let diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
        c[i] = h1 / diag;
        d[i] = (rhs - h0 * d[i - 1]) / diag;
    }
    for i in (1..n - 1).rev() {
        m[i] = d[i] - c[i] * m[i + 1];
    }
    m
}

impl ModalBridge {
    /// Reads and checks a modes file; the error names the problem (and where).
    pub fn read(path: &std::path::Path) -> Result<ModalBridge, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Self::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Parses and checks the JSON text of a modes file.
    pub fn parse(text: &str) -> Result<ModalBridge, String> {
        let v: serde_json::Value =
            serde_json::from_str(text).map_err(|e| format!("not JSON: {e}"))?;
        let obj = v
            .as_object()
            .ok_or("the file must hold a JSON object with x_m and modes")?;
        let numbers = |val: &serde_json::Value, what: &str| -> Result<Vec<f64>, String> {
            let a = val
                .as_array()
                .ok_or_else(|| format!("{what} must be an array of numbers"))?;
            a.iter()
                .enumerate()
                .map(|(i, x)| match x.as_f64() {
                    Some(f) if f.is_finite() => Ok(f),
                    _ => Err(format!("{what}[{i}] = {x} is not a finite number")),
                })
                .collect()
        };
        let x = numbers(
            obj.get("x_m")
                .ok_or("missing key x_m (positions along the wheel path, m)")?,
            "x_m",
        )?;
        if x.len() < 2 {
            return Err(format!(
                "x_m has {} position(s): at least 2 are needed",
                x.len()
            ));
        }
        if let Some(i) = (1..x.len()).find(|&i| !(x[i] > x[i - 1])) {
            return Err(format!(
                "x_m must increase strictly: x_m[{}] = {} after x_m[{}] = {}",
                i,
                x[i],
                i - 1,
                x[i - 1]
            ));
        }
        let list = obj
            .get("modes")
            .ok_or("missing key modes")?
            .as_array()
            .ok_or("modes must be an array of modes")?;
        if list.is_empty() || list.len() > MAX_FILE_MODES {
            return Err(format!(
                "modes has {} entries: 1 to {MAX_FILE_MODES} are allowed",
                list.len()
            ));
        }
        let mut modes = Vec::with_capacity(list.len());
        let mut last_f = 0.0;
        for (k, m) in list.iter().enumerate() {
            let m = m
                .as_object()
                .ok_or_else(|| format!("modes[{k}] must be an object with f_hz, zeta and shape"))?;
            let num = |key: &str| -> Result<f64, String> {
                let val = m
                    .get(key)
                    .ok_or_else(|| format!("modes[{k}]: missing key {key}"))?;
                val.as_f64()
                    .filter(|f| f.is_finite())
                    .ok_or_else(|| format!("modes[{k}].{key} = {val} is not a finite number"))
            };
            let (f, zeta) = (num("f_hz")?, num("zeta")?);
            if !(f > 0.0) {
                return Err(format!("modes[{k}].f_hz = {f}: a frequency must be > 0"));
            }
            if f < last_f {
                return Err(format!("modes[{k}].f_hz = {f} is below modes[{}].f_hz = {last_f}: frequencies must not decrease", k - 1));
            }
            last_f = f;
            if !(0.0..1.0).contains(&zeta) {
                return Err(format!("modes[{k}].zeta = {zeta}: must lie in [0, 1)"));
            }
            let shape = numbers(
                m.get("shape")
                    .ok_or_else(|| format!("modes[{k}]: missing key shape"))?,
                &format!("modes[{k}].shape"),
            )?;
            if shape.len() != x.len() {
                return Err(format!(
                    "modes[{k}].shape has {} values but x_m has {}",
                    shape.len(),
                    x.len()
                ));
            }
            let curvature = spline_curvature(&x, &shape);
            modes.push(Mode {
                omega: 2.0 * std::f64::consts::PI * f,
                zeta,
                shape,
                curvature,
            });
        }
        let source = obj
            .get("source")
            .and_then(|s| s.as_str())
            .unwrap_or("")
            .to_string();
        Ok(ModalBridge {
            x,
            modes,
            source,
            text: text.to_string(),
        })
    }

    /// The path's length, m: x_m[-1] − x_m[0].
    pub fn length(&self) -> f64 {
        self.x[self.x.len() - 1] - self.x[0]
    }

    /// The path coordinate (x_m) of road coordinate `road_x`, the path's start x_m[0] lying at
    /// road coordinate `x0`.
    pub fn path_coordinate(&self, x0: f64, road_x: f64) -> f64 {
        road_x - x0 + self.x[0]
    }

    /// Where a load at `pos` sits: the interval index and the spline's weights, or None off
    /// the bridge.
    #[inline]
    pub fn locate(&self, pos: f64) -> Option<Place> {
        let x = &self.x;
        let n = x.len();
        if !(pos >= x[0] && pos <= x[n - 1]) {
            return None;
        }
        let i = x.partition_point(|&v| v <= pos).clamp(1, n - 1) - 1;
        let h = x[i + 1] - x[i];
        let (a, b) = ((x[i + 1] - pos) / h, (pos - x[i]) / h);
        Some(Place {
            i,
            a,
            b,
            ca: (a * a * a - a) * h * h / 6.0,
            cb: (b * b * b - b) * h * h / 6.0,
        })
    }

    /// The shape of mode k at a located position.
    #[inline]
    pub fn shape_at(&self, k: usize, p: &Place) -> f64 {
        let m = &self.modes[k];
        p.a * m.shape[p.i]
            + p.b * m.shape[p.i + 1]
            + p.ca * m.curvature[p.i]
            + p.cb * m.curvature[p.i + 1]
    }

    /// The shape of mode k at `pos` (0 off the bridge).
    pub fn shape(&self, k: usize, pos: f64) -> f64 {
        self.locate(pos).map_or(0.0, |p| self.shape_at(k, &p))
    }

    /// The static deflection (m, downward) at path position `at` of loads `f` (N, pressing
    /// down) at path positions `x`, by the modal static sum Σ_k φ_k(at) φ_k(x_i) F_i / ω_k² over
    /// the file's modes (truncated: it converges fast for deflections).
    pub fn static_deflection(&self, at: f64, f: &[f64], x: &[f64]) -> f64 {
        let places: Vec<Option<Place>> = x.iter().map(|&p| self.locate(p)).collect();
        let Some(pa) = self.locate(at) else {
            return 0.0;
        };
        (0..self.modes.len())
            .map(|k| {
                let load: f64 = f
                    .iter()
                    .zip(&places)
                    .filter_map(|(fi, p)| p.as_ref().map(|p| fi * self.shape_at(k, p)))
                    .sum();
                self.shape_at(k, &pa) * load / self.modes[k].omega.powi(2)
            })
            .sum()
    }
}

/// A position on the bridge: interval `i` and the cubic spline's weights there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Place {
    i: usize,
    a: f64,
    b: f64,
    ca: f64,
    cb: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(x: &[f64], modes: &[(f64, f64, Vec<f64>)]) -> String {
        let m: Vec<String> = modes
            .iter()
            .map(|(f, z, s)| format!("{{\"f_hz\": {f}, \"zeta\": {z}, \"shape\": {s:?}}}"))
            .collect();
        format!(
            "{{\"x_m\": {x:?}, \"modes\": [{}], \"source\": \"test\"}}",
            m.join(",")
        )
    }

    #[test]
    fn the_spline_reproduces_a_sine_to_fourth_order() {
        // sin(kπx/L) on a 1 cm grid over 10 m, k = 10: the spline between the nodes within
        // 1.8e-9 (measured; the bound (5/384)·Δx⁴·max|f⁗| is 1.3e-8); on a 2 cm grid 16×
        // that (fourth order).
        let err = |dx: f64, k: f64| {
            let n = (10.0 / dx).round() as usize;
            let x: Vec<f64> = (0..=n).map(|i| i as f64 * dx).collect();
            let s: Vec<f64> = x
                .iter()
                .map(|x| (k * std::f64::consts::PI * x / 10.0).sin())
                .collect();
            let b = ModalBridge::parse(&file(&x, &[(1.0, 0.0, s)])).unwrap();
            (0..997)
                .map(|j| 0.013 + j as f64 * 0.01)
                .map(|p| (b.shape(0, p) - (k * std::f64::consts::PI * p / 10.0).sin()).abs())
                .fold(0.0, f64::max)
        };
        let (fine, coarse) = (err(0.01, 10.0), err(0.02, 10.0));
        assert!(fine < 2.5e-9, "{fine:e}");
        // fourth order: 2⁴ = 16 (18.8 measured: the sampled maxima are not at the same points)
        assert!(
            (14.0..20.0).contains(&(coarse / fine)),
            "order: {}",
            coarse / fine
        );
        assert_eq!(
            ModalBridge::parse(&file(&[0.0, 1.0], &[(1.0, 0.0, vec![0.0, 1.0])]))
                .unwrap()
                .shape(0, 1.5),
            0.0,
            "off the bridge"
        );
    }

    #[test]
    fn bad_files_are_refused_with_the_problem_named() {
        let x = [0.0, 1.0, 2.0];
        let ok = (2.0, 0.02, vec![0.0, 1.0, 0.0]);
        let cases: Vec<(String, &str)> = vec![
            ("[1, 2]".into(), "JSON object"),
            ("{\"modes\": []}".into(), "missing key x_m"),
            ("{\"x_m\": [0, 1]}".into(), "missing key modes"),
            ("not json".into(), "not JSON"),
            (
                file(&[0.0, 2.0, 1.0], std::slice::from_ref(&ok)),
                "x_m must increase strictly: x_m[2] = 1",
            ),
            (file(&[0.0], &[(1.0, 0.0, vec![0.0])]), "at least 2"),
            (
                file(&x, &[(2.0, 0.02, vec![0.0, 1.0])]),
                "modes[0].shape has 2 values but x_m has 3",
            ),
            (
                file(&x, &[(0.0, 0.02, ok.2.clone())]),
                "modes[0].f_hz = 0: a frequency must be > 0",
            ),
            (file(&x, &[(-1.0, 0.02, ok.2.clone())]), "must be > 0"),
            (
                file(&x, &[(2.0, 1.0, ok.2.clone())]),
                "modes[0].zeta = 1: must lie in [0, 1)",
            ),
            (file(&x, &[(2.0, -0.1, ok.2.clone())]), "zeta = -0.1"),
            (
                file(&x, &[ok.clone(), (1.0, 0.02, ok.2.clone())]),
                "modes[1].f_hz = 1 is below",
            ),
            (
                "{\"x_m\": [0, 1, \"a\"], \"modes\": []}".into(),
                "x_m[2] = \"a\" is not a finite number",
            ),
            (
                "{\"x_m\": [0, 1], \"modes\": [{\"f_hz\": 1, \"zeta\": 0, \"shape\": [0, null]}]}"
                    .into(),
                "modes[0].shape[1] = null",
            ),
            (
                "{\"x_m\": [0, 1], \"modes\": [{\"zeta\": 0, \"shape\": [0, 1]}]}".into(),
                "modes[0]: missing key f_hz",
            ),
            (
                "{\"x_m\": [0, 1], \"modes\": []}".into(),
                "modes has 0 entries",
            ),
            (file(&x, &vec![ok.clone(); 101]), "modes has 101 entries"),
        ];
        for (text, needle) in cases {
            let e = ModalBridge::parse(&text).unwrap_err();
            assert!(e.contains(needle), "{needle:?} not in {e:?}");
        }
        let b = ModalBridge::parse(&file(&x, &[ok])).unwrap();
        assert_eq!((b.modes.len(), b.source.as_str()), (1, "test"));
        let e = ModalBridge::read(std::path::Path::new("/nonexistent/modes.json")).unwrap_err();
        assert!(e.contains("cannot read /nonexistent/modes.json"), "{e}");
    }
}
