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
//! O(Δx²) (1e-4 for that tenth mode) and kinks the modal force at every node. The natural
//! end condition (zero curvature) is the moment-free end of an abutment's bearing; loads
//! outside [x_m[0], x_m[-1]] carry nothing.
//!
//! Optional keys (the design's "Load effects and wheel lines in a modes file"):
//! - `lines`: one or two wheel lines of a 3D deck, each sampled at the same `x_m`; `shape` and
//!   `influence` then hold one array per line. The half vehicle (no roll) puts half of each
//!   axle-group force on each of two lines and feels the mean of their displacements, so
//!   the bridge is, to the truck, the mean of the lines: that mean is what is kept (the
//!   spline of a mean is the mean of the splines).
//! - `effects` (at most [`MAX_EFFECTS`]): load effects (a moment, a shear, a reaction, a
//!   girder's deflection) by name, kind, unit and static influence line (the effect under
//!   1 N pressing down at each x_m of each line); each mode's `effects` its value of each
//!   effect with the structure displaced by that mode. Influence lines are interpolated
//!   linearly between the positions: a shear's has a jump at its section, which a spline
//!   would ring about, and a moment's a kink.

/// At most this many modes in a file.
pub const MAX_FILE_MODES: usize = 100;
/// At most this many load effects in a file (Bridge.fmu's outputs effect1..effect8).
pub const MAX_EFFECTS: usize = 8;
/// At most this many wheel lines (the half vehicle's two).
pub const MAX_LINES: usize = 2;

/// What an effect is (it names the quantity in the reports; the arithmetic is the same).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Moment,
    Shear,
    Reaction,
    Deflection,
    Other,
}

impl Kind {
    pub const NAMES: [&'static str; 5] = ["moment", "shear", "reaction", "deflection", "other"];

    pub fn parse(s: &str) -> Option<Kind> {
        Some(match s {
            "moment" => Kind::Moment,
            "shear" => Kind::Shear,
            "reaction" => Kind::Reaction,
            "deflection" => Kind::Deflection,
            "other" => Kind::Other,
            _ => return None,
        })
    }

    pub fn name(self) -> &'static str {
        Self::NAMES[self as usize]
    }
}

/// A load effect of the file.
#[derive(Clone, Debug, PartialEq)]
pub struct Effect {
    /// Letters, digits, `_`, `.` and `-` (it names the reports' columns).
    pub name: String,
    pub kind: Kind,
    /// Free text.
    pub unit: String,
    /// Where along x_m its section is, m (optional `at_m`: the envelope's abscissa).
    pub at: Option<f64>,
    /// The static influence line at the positions, the mean over the lines.
    pub influence: Vec<f64>,
}

/// A wheel line: name and transverse position (informative).
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    pub name: String,
    pub y: f64,
}

/// One mode: circular frequency (rad/s), damping ratio, and its shape's spline.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    pub omega: f64,
    pub zeta: f64,
    /// Shape values at the positions (the mean over the lines), and the spline's second
    /// derivatives there.
    pub shape: Vec<f64>,
    curvature: Vec<f64>,
    /// The value of each effect with the structure displaced by this mode (η = 1).
    pub effects: Vec<f64>,
}

/// A bridge by modes.
#[derive(Clone, Debug, PartialEq)]
pub struct ModalBridge {
    pub x: Vec<f64>,
    pub modes: Vec<Mode>,
    /// The wheel lines (one, unnamed, when the file has no `lines`).
    pub lines: Vec<Line>,
    pub effects: Vec<Effect>,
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

/// An array of finite numbers; the error names `what` and the bad entry.
fn numbers(val: &serde_json::Value, what: &str) -> Result<Vec<f64>, String> {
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
}

/// `lines`: absent, one line; else 1 to [`MAX_LINES`] objects with a name and y_m.
fn parse_lines(val: Option<&serde_json::Value>) -> Result<Vec<Line>, String> {
    let Some(val) = val else {
        return Ok(vec![Line {
            name: String::new(),
            y: 0.0,
        }]);
    };
    let a = val
        .as_array()
        .ok_or("lines must be an array of wheel lines ({\"name\": ..., \"y_m\": ...})")?;
    if a.is_empty() || a.len() > MAX_LINES {
        return Err(format!(
            "lines has {} entries: 1 or {MAX_LINES} wheel lines (the half vehicle's)",
            a.len()
        ));
    }
    a.iter()
        .enumerate()
        .map(|(l, v)| {
            let o = v
                .as_object()
                .ok_or_else(|| format!("lines[{l}] must be an object with name and y_m"))?;
            let y = match o.get("y_m") {
                None => 0.0,
                Some(y) => y
                    .as_f64()
                    .filter(|y| y.is_finite())
                    .ok_or_else(|| format!("lines[{l}].y_m = {y} is not a finite number"))?,
            };
            Ok(Line {
                name: o
                    .get("name")
                    .and_then(|n| n.as_str())
                    .unwrap_or("")
                    .to_string(),
                y,
            })
        })
        .collect()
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
        let lines = parse_lines(obj.get("lines"))?;
        // One wheel line: plain arrays; several: an array of one array per line.
        let per_line = obj.contains_key("lines");
        let sampled = |val: Option<&serde_json::Value>, what: &str| -> Result<Vec<f64>, String> {
            let val = val.ok_or_else(|| format!("{what}: missing"))?;
            let rows: Vec<Vec<f64>> = if per_line {
                let a = val
                    .as_array()
                    .filter(|a| a.iter().all(|r| r.is_array()))
                    .ok_or_else(|| {
                        format!(
                            "{what} must be an array of one array per line (the file has lines)"
                        )
                    })?;
                if a.len() != lines.len() {
                    return Err(format!(
                        "{what} has {} line(s) but lines has {}",
                        a.len(),
                        lines.len()
                    ));
                }
                a.iter()
                    .enumerate()
                    .map(|(l, r)| numbers(r, &format!("{what}[{l}]")))
                    .collect::<Result<_, _>>()?
            } else {
                vec![numbers(val, what)?]
            };
            for (l, r) in rows.iter().enumerate() {
                if r.len() != x.len() {
                    let at = if per_line {
                        format!("[{l}]")
                    } else {
                        String::new()
                    };
                    return Err(format!(
                        "{what}{at} has {} values but x_m has {}",
                        r.len(),
                        x.len()
                    ));
                }
            }
            let n = rows.len() as f64;
            Ok((0..x.len())
                .map(|i| rows.iter().map(|r| r[i]).sum::<f64>() / n)
                .collect())
        };
        let effects = match obj.get("effects") {
            None => Vec::new(),
            Some(e) => {
                let list = e.as_array().ok_or("effects must be an array of effects")?;
                if list.len() > MAX_EFFECTS {
                    return Err(format!(
                        "effects has {} entries: at most {MAX_EFFECTS} (Bridge.fmu's effect1..effect{MAX_EFFECTS})",
                        list.len()
                    ));
                }
                let mut out: Vec<Effect> = Vec::with_capacity(list.len());
                for (k, e) in list.iter().enumerate() {
                    let e = e.as_object().ok_or_else(|| {
                        format!(
                            "effects[{k}] must be an object with name, kind, unit and influence"
                        )
                    })?;
                    let text = |key: &str| -> Result<String, String> {
                        e.get(key)
                            .ok_or_else(|| format!("effects[{k}]: missing key {key}"))?
                            .as_str()
                            .map(str::to_string)
                            .ok_or_else(|| format!("effects[{k}].{key} must be a string"))
                    };
                    let name = text("name")?;
                    let legal = |c: char| c.is_ascii_alphanumeric() || "_.-".contains(c);
                    if name.is_empty() || name.len() > 64 || !name.chars().all(legal) {
                        return Err(format!(
                            "effects[{k}].name = {name:?}: 1 to 64 letters, digits, '_', '.' or '-' (it names the reports' columns)"
                        ));
                    }
                    if out.iter().any(|o| o.name == name) {
                        return Err(format!("effects[{k}].name = {name:?} is given twice"));
                    }
                    let kind = text("kind")?;
                    let kind = Kind::parse(&kind).ok_or_else(|| {
                        format!(
                            "effects[{k}].kind = {kind:?}: one of {}",
                            Kind::NAMES.join(", ")
                        )
                    })?;
                    let at = match e.get("at_m") {
                        None => None,
                        Some(v) => Some(
                            v.as_f64()
                                .filter(|a| a.is_finite() && *a >= x[0] && *a <= x[x.len() - 1])
                                .ok_or_else(|| {
                                    format!("effects[{k}].at_m = {v}: a position within x_m, m")
                                })?,
                        ),
                    };
                    out.push(Effect {
                        name,
                        kind,
                        unit: text("unit")?,
                        at,
                        influence: sampled(e.get("influence"), &format!("effects[{k}].influence"))?,
                    });
                }
                out
            }
        };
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
            if !m.contains_key("shape") {
                return Err(format!("modes[{k}]: missing key shape"));
            }
            let shape = sampled(m.get("shape"), &format!("modes[{k}].shape"))?;
            let values = match m.get("effects") {
                None if effects.is_empty() => Vec::new(),
                None => {
                    return Err(format!(
                        "modes[{k}]: missing key effects (the file has {} effects)",
                        effects.len()
                    ))
                }
                Some(_) if effects.is_empty() => {
                    return Err(format!(
                        "modes[{k}].effects given, but the file has no effects"
                    ))
                }
                Some(v) => numbers(v, &format!("modes[{k}].effects"))?,
            };
            if values.len() != effects.len() {
                return Err(format!(
                    "modes[{k}].effects has {} values but the file has {} effects",
                    values.len(),
                    effects.len()
                ));
            }
            let curvature = spline_curvature(&x, &shape);
            modes.push(Mode {
                omega: 2.0 * std::f64::consts::PI * f,
                zeta,
                shape,
                curvature,
                effects: values,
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
            lines,
            effects,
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

    /// Effect k's static influence at a located position (linear between the positions).
    #[inline]
    pub fn influence_at(&self, k: usize, p: &Place) -> f64 {
        let il = &self.effects[k].influence;
        p.a * il[p.i] + p.b * il[p.i + 1]
    }

    /// The static value of effect k under loads `f` (N, pressing down) at path positions `x`:
    /// Σ IL(x_i)·F_i, exact in statics (the influence line is the FE model's own).
    pub fn static_effect(&self, k: usize, f: &[f64], x: &[f64]) -> f64 {
        f.iter()
            .zip(x)
            .filter_map(|(fi, &xi)| self.locate(xi).map(|p| fi * self.influence_at(k, &p)))
            .sum()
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
        // The optional keys: lines, effects, and each mode's effects.
        let eff = |name: &str, kind: &str, il: &str| {
            format!("{{\"name\": \"{name}\", \"kind\": \"{kind}\", \"unit\": \"N.m\", \"influence\": {il}}}")
        };
        let doc = |lines: &str, shape: &str, values: &str, effects: &[String]| {
            format!(
                "{{\"x_m\": [0, 1, 2], {lines}\"modes\": [{{\"f_hz\": 2, \"zeta\": 0.02, \"shape\": {shape}{values}}}], \"effects\": [{}]}}",
                effects.join(",")
            )
        };
        let one = eff("M1", "moment", "[0, 0.5, 0]");
        let two_lines =
            "\"lines\": [{\"name\": \"l\", \"y_m\": 1}, {\"name\": \"r\", \"y_m\": -1}], ";
        let more: Vec<(String, &str)> = vec![
            (doc("", "[0, 1, 0]", ", \"effects\": [1, 2]", std::slice::from_ref(&one)), "modes[0].effects has 2 values but the file has 1 effects"),
            (doc("", "[0, 1, 0]", "", std::slice::from_ref(&one)), "modes[0]: missing key effects (the file has 1 effects)"),
            (doc("", "[0, 1, 0]", ", \"effects\": [null]", std::slice::from_ref(&one)), "modes[0].effects[0] = null is not a finite number"),
            (doc("", "[0, 1, 0]", ", \"effects\": [1]", &[eff("M1", "moment", "[0, 0.5]")]), "effects[0].influence has 2 values but x_m has 3"),
            (doc("", "[0, 1, 0]", ", \"effects\": [1]", &[eff("M1", "torque", "[0, 0.5, 0]")]), "effects[0].kind = \"torque\": one of moment, shear, reaction, deflection, other"),
            (doc("", "[0, 1, 0]", ", \"effects\": [1]", &[eff("M 1", "moment", "[0, 0.5, 0]")]), "effects[0].name = \"M 1\": 1 to 64 letters"),
            (doc("", "[0, 1, 0]", ", \"effects\": [1, 1]", &[one.clone(), one.clone()]), "effects[1].name = \"M1\" is given twice"),
            (doc("", "[0, 1, 0]", ", \"effects\": [1]", &[eff("M1", "moment", "[0, NaN, 0]")]), "not JSON"),
            (doc("", "[0, 1, 0]", ", \"effects\": [1]", &[eff("M1", "moment", "[0, \"x\", 0]")]), "effects[0].influence[1] = \"x\" is not a finite number"),
            (doc("", "[0, 1, 0]", ", \"effects\": [1, 1, 1, 1, 1, 1, 1, 1, 1]", &(0..9).map(|k| eff(&format!("E{k}"), "other", "[0, 1, 0]")).collect::<Vec<_>>()), "effects has 9 entries: at most 8"),
            (doc(two_lines, "[[0, 1, 0], [0, 1, 0]]", ", \"effects\": [1]", &[eff("M1", "moment", "[0, 0.5, 0]")]), "effects[0].influence must be an array of one array per line"),
            (doc(two_lines, "[[0, 1, 0]]", ", \"effects\": [1]", &[eff("M1", "moment", "[[0, 0.5, 0], [0, 0.5, 0]]")]), "modes[0].shape has 1 line(s) but lines has 2"),
            (doc(two_lines, "[[0, 1, 0], [0, 1]]", ", \"effects\": [1]", &[eff("M1", "moment", "[[0, 0.5, 0], [0, 0.5, 0]]")]), "modes[0].shape[1] has 2 values but x_m has 3"),
            (doc(two_lines, "[[0, 1, 0], [0, 1, 0]]", ", \"effects\": [1]", &[eff("M1", "moment", "[[0, 0.5, 0], [0, 0.5, 0], [0, 1, 0]]")]), "effects[0].influence has 3 line(s) but lines has 2"),
            (doc("\"lines\": [{}, {}, {}], ", "[[0, 1, 0], [0, 1, 0], [0, 1, 0]]", ", \"effects\": [1]", std::slice::from_ref(&one)), "lines has 3 entries: 1 or 2"),
            (doc("\"lines\": [{\"y_m\": \"left\"}], ", "[[0, 1, 0]]", ", \"effects\": [1]", std::slice::from_ref(&one)), "lines[0].y_m = \"left\" is not a finite number"),
            (doc("", "[0, 1, 0]", ", \"effects\": [1]", &["{\"name\": \"M1\", \"kind\": \"moment\", \"influence\": [0, 1, 0]}".to_string()]), "effects[0]: missing key unit"),
            (doc("", "[0, 1, 0]", ", \"effects\": [1]", &["{\"name\": \"M1\", \"kind\": \"moment\", \"unit\": \"N.m\", \"at_m\": 5, \"influence\": [0, 1, 0]}".to_string()]), "effects[0].at_m = 5: a position within x_m"),
            ("{\"x_m\": [0, 1], \"modes\": [{\"f_hz\": 1, \"zeta\": 0, \"shape\": [0, 1], \"effects\": [1]}]}".into(), "modes[0].effects given, but the file has no effects"),
        ];
        let cases: Vec<(String, &str)> = cases.into_iter().chain(more).collect();
        for (text, needle) in cases {
            let e = ModalBridge::parse(&text).unwrap_err();
            assert!(e.contains(needle), "{needle:?} not in {e:?}");
        }
        let b = ModalBridge::parse(&file(&x, &[ok])).unwrap();
        assert_eq!((b.modes.len(), b.source.as_str()), (1, "test"));
        assert!(
            b.effects.is_empty() && b.lines.len() == 1,
            "an old file stays valid"
        );
        // Two lines: the mean of their shapes and influence lines is the bridge the truck meets.
        let b = ModalBridge::parse(&doc(
            two_lines,
            "[[0, 2, 0], [0, 0, 0]]",
            ", \"effects\": [3]",
            &[eff("M1", "moment", "[[0, 1, 0], [0, 0, 0.5]]")],
        ))
        .unwrap();
        assert_eq!(b.modes[0].shape, vec![0.0, 1.0, 0.0]);
        assert_eq!(b.effects[0].influence, vec![0.0, 0.5, 0.25]);
        assert_eq!(
            (b.effects[0].kind, b.modes[0].effects[0]),
            (Kind::Moment, 3.0)
        );
        assert_eq!(
            b.lines[1],
            Line {
                name: "r".into(),
                y: -1.0
            }
        );
        assert_eq!(
            b.static_effect(0, &[2.0, 4.0], &[1.5, 9.0]),
            2.0 * 0.375,
            "linear, 0 off the path"
        );
        let e = ModalBridge::read(std::path::Path::new("/nonexistent/modes.json")).unwrap_err();
        assert!(e.contains("cannot read /nonexistent/modes.json"), "{e}");
    }
}
