//! Road profiles along the road coordinate x (m), heights upward positive (m), and the tyre's
//! view of them: point contact, or the average over a contact length (enveloping).
//!
//! Every profile also provides its antiderivative, so that the moving average over the contact
//! length `Lc`, `(I(x + Lc/2) − I(x − Lc/2)) / Lc`, is exact (also across the step's jump).

use std::f64::consts::PI;
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, Weak};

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

/// ISO 8608 classes A..H: Gd(n0) at n0 = 0.1 cycles/m, m³, the geometric class means
/// (16·4^k × 10⁻⁶), waviness w = 2.
pub fn iso8608_gd0(class: u32) -> f64 {
    16e-6 * 4f64.powi(class as i32 - 1)
}

/// Spatial frequency band of the generated ISO road, cycles/m (ISO 8608's 0.011–2.83).
pub const ISO_BAND: (f64, f64) = (0.011, 2.83);
/// Grid spacing of the generated ISO road, m: 17 points per shortest wavelength (0.35 m).
pub const ISO_DX: f64 = 0.02;

/// A profile given at points (x_k, h_k), linear in between, held constant outside.
#[derive(Clone, Debug, PartialEq)]
pub struct Tabulated {
    x: Vec<f64>,
    h: Vec<f64>,
    /// ∫ from x_0 to x_k of the profile.
    cum: Vec<f64>,
}

/// A table's kink counts as a breakpoint where a straight stretch of at least this length
/// begins or ends, m: over such a stretch a solver's step can grow past a short feature that
/// follows. Between the short segments of a rough table (an ISO road's 20 mm) the solver's
/// steps stay short by themselves, and a restart at every point would only cost accuracy.
pub const STRAIGHT_RUN: f64 = 0.25;

impl Tabulated {
    /// The points where the slope changes and one of the two segments there (the level road
    /// beyond the table's ends counts as endless) is at least `min_run` long, m.
    pub fn kinks(&self, min_run: f64) -> Vec<f64> {
        let n = self.x.len();
        let seg = |k: usize| -> (f64, f64) {
            // Segment k runs from point k-1 to point k; 0 and n are the level road outside.
            if k == 0 || k == n {
                (f64::INFINITY, 0.0)
            } else {
                let dx = self.x[k] - self.x[k - 1];
                (dx, (self.h[k] - self.h[k - 1]) / dx)
            }
        };
        (0..n)
            .filter(|&i| {
                let ((la, sa), (lb, sb)) = (seg(i), seg(i + 1));
                (sa - sb).abs() > 1e-12 * sa.abs().max(sb.abs()).max(1e-9) && la.max(lb) >= min_run
            })
            .map(|i| self.x[i])
            .collect()
    }

    /// Points must be strictly increasing in x, at least two, all finite (callers check).
    pub fn new(x: Vec<f64>, h: Vec<f64>) -> Self {
        let mut cum = Vec::with_capacity(x.len());
        cum.push(0.0);
        for k in 1..x.len() {
            cum.push(cum[k - 1] + 0.5 * (h[k] + h[k - 1]) * (x[k] - x[k - 1]));
        }
        Self { x, h, cum }
    }

    fn segment(&self, x: f64) -> usize {
        let n = self.x.len();
        self.x.partition_point(|&xk| xk <= x).clamp(1, n - 1) - 1
    }

    pub fn height(&self, x: f64) -> f64 {
        let n = self.x.len();
        if x <= self.x[0] {
            return self.h[0];
        }
        if x >= self.x[n - 1] {
            return self.h[n - 1];
        }
        let k = self.segment(x);
        let s = (x - self.x[k]) / (self.x[k + 1] - self.x[k]);
        self.h[k] + s * (self.h[k + 1] - self.h[k])
    }

    /// ∫ from x_0 to x (constant continuation outside the table).
    pub fn integral(&self, x: f64) -> f64 {
        let n = self.x.len();
        if x <= self.x[0] {
            return (x - self.x[0]) * self.h[0];
        }
        if x >= self.x[n - 1] {
            return self.cum[n - 1] + (x - self.x[n - 1]) * self.h[n - 1];
        }
        let k = self.segment(x);
        let d = x - self.x[k];
        let slope = (self.h[k + 1] - self.h[k]) / (self.x[k + 1] - self.x[k]);
        self.cum[k] + self.h[k] * d + 0.5 * slope * d * d
    }

    pub fn len(&self) -> usize {
        self.x.len()
    }

    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }
}

/// The built-in roads by the code of the FMU's Integer parameter `road_profile`: the one place
/// where the codes, the command-line names and the descriptions are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RoadKind {
    Flat = 0,
    Bump = 1,
    Step = 2,
    Plank = 3,
    Sine = 4,
    Iso8608 = 5,
    File = 6,
}

impl RoadKind {
    pub const ALL: [RoadKind; 7] = [RoadKind::Flat, RoadKind::Bump, RoadKind::Step, RoadKind::Plank, RoadKind::Sine, RoadKind::Iso8608, RoadKind::File];

    /// The value of `road_profile`.
    pub const fn code(self) -> i32 {
        self as i32
    }

    pub fn from_code(code: i32) -> Option<RoadKind> {
        RoadKind::ALL.into_iter().find(|k| k.code() == code)
    }

    /// Short name, as the commands take it (`--roads bump,step`).
    pub const fn name(self) -> &'static str {
        match self {
            RoadKind::Flat => "flat",
            RoadKind::Bump => "bump",
            RoadKind::Step => "step",
            RoadKind::Plank => "plank",
            RoadKind::Sine => "sine",
            RoadKind::Iso8608 => "iso",
            RoadKind::File => "file",
        }
    }

    pub const fn description(self) -> &'static str {
        match self {
            RoadKind::Flat => "flat",
            RoadKind::Bump => "speed bump",
            RoadKind::Step => "expansion-joint step",
            RoadKind::Plank => "plank",
            RoadKind::Sine => "sine",
            RoadKind::Iso8608 => "ISO 8608 random road",
            RoadKind::File => "profile file",
        }
    }

    /// "0 flat, 1 speed bump, …, 6 profile file".
    pub fn codes_text() -> String {
        RoadKind::ALL.iter().map(|k| format!("{} {}", k.code(), k.description())).collect::<Vec<_>>().join(", ")
    }
}

/// A built-in road.
#[derive(Clone, Debug, PartialEq)]
pub enum Profile {
    Flat,
    /// Half-sine bump starting at `x`.
    Bump { x: f64, width: f64, height: f64 },
    /// Step up by `height` at `x`.
    Step { x: f64, height: f64 },
    /// A plank: up by `height` at `x`, down again at `x + width` (Eurocode's 30 mm plank).
    Plank { x: f64, width: f64, height: f64 },
    /// `amplitude · sin(2π x / wavelength)`.
    Sine { wavelength: f64, amplitude: f64 },
    /// An ISO 8608 random road.
    Iso(IsoRoad),
    /// Tabulated: a profile file.
    Table(Tabulated),
}

impl Profile {
    pub fn is_flat(&self) -> bool {
        matches!(self, Profile::Flat)
    }

    pub fn height(&self, x: f64) -> f64 {
        match self {
            Profile::Flat => 0.0,
            Profile::Bump { x: x0, width, height } => bump(x, *x0, *width, *height),
            Profile::Step { x: x0, height } => step(x, *x0, *height),
            Profile::Plank { x: x0, width, height } => {
                if x >= *x0 && x < x0 + width {
                    *height
                } else {
                    0.0
                }
            }
            Profile::Sine { wavelength, amplitude } => amplitude * (2.0 * PI * x / wavelength).sin(),
            Profile::Iso(r) => r.height(x),
            Profile::Table(t) => t.height(x),
        }
    }

    /// Road coordinates where the height or its slope jumps, m.
    pub fn breakpoints(&self) -> Vec<f64> {
        match self {
            Profile::Bump { x, width, .. } => vec![*x, x + width],
            Profile::Step { x, .. } => vec![*x],
            Profile::Plank { x, width, .. } => vec![*x, x + width],
            Profile::Table(t) => t.kinks(STRAIGHT_RUN),
            Profile::Flat | Profile::Sine { .. } | Profile::Iso(_) => Vec::new(),
        }
    }

    /// Whether the road a tyre of contact length `lc` sees is straight (affine in x) over the
    /// whole of [a, b]: there the road nodes carry no kink and a step may run across them.
    /// Conservative: a sine, an ISO road or a table (a profile file) is never straight.
    pub fn straight(&self, a: f64, b: f64, lc: f64) -> bool {
        // Closed, with a margin: a node sampled exactly at a jump already has the new level
        // (and a road position is computed with rounding), so an interval that only touches
        // a feature counts as touching it.
        let margin = 1e-9 * (1.0 + a.abs().max(b.abs()));
        let (a, b) = (a - 0.5 * lc - margin, b + 0.5 * lc + margin);
        match self {
            Profile::Flat => true,
            Profile::Bump { x, width, .. } => b < *x || a > x + width,
            Profile::Step { x, .. } => b < *x || a > *x,
            Profile::Plank { x, width, .. } => b < *x || a > x + width || (a > *x && b < x + width),
            Profile::Sine { .. } | Profile::Iso(_) | Profile::Table(_) => false,
        }
    }

    /// The height of the road a tyre of contact length `lc` sees, if it is level (constant)
    /// over the whole of [a, b] (with the margin of [`Profile::straight`]), m.
    pub fn level(&self, a: f64, b: f64, lc: f64) -> Option<f64> {
        let margin = 1e-9 * (1.0 + a.abs().max(b.abs()));
        let (a, b) = (a - 0.5 * lc - margin, b + 0.5 * lc + margin);
        match self {
            Profile::Flat => Some(0.0),
            Profile::Bump { x, width, .. } => (b < *x || a > x + width).then_some(0.0),
            Profile::Step { x, height } => (b < *x).then_some(0.0).or((a > *x).then_some(*height)),
            Profile::Plank { x, width, height } => (b < *x || a > x + width).then_some(0.0).or((a > *x && b < x + width).then_some(*height)),
            Profile::Sine { .. } | Profile::Iso(_) | Profile::Table(_) => None,
        }
    }

    /// An antiderivative of the height, m².
    pub fn integral(&self, x: f64) -> f64 {
        match self {
            Profile::Flat => 0.0,
            Profile::Bump { x: x0, width, height } => {
                let s = ((x - x0) / width).clamp(0.0, 1.0);
                height * width / PI * (1.0 - (PI * s).cos())
            }
            Profile::Step { x: x0, height } => height * (x - x0).max(0.0),
            Profile::Plank { x: x0, width, height } => height * ((x - x0).max(0.0) - (x - x0 - width).max(0.0)),
            Profile::Sine { wavelength, amplitude } => -amplitude * wavelength / (2.0 * PI) * (2.0 * PI * x / wavelength).cos(),
            Profile::Iso(r) => r.integral(x),
            Profile::Table(t) => t.integral(x),
        }
    }

    /// The road as a tyre of contact length `lc` sees it: the average over [x − lc/2, x + lc/2]
    /// (point contact for lc = 0).
    pub fn seen(&self, x: f64, lc: f64) -> f64 {
        if lc > 0.0 {
            (self.integral(x + 0.5 * lc) - self.integral(x - 0.5 * lc)) / lc
        } else {
            self.height(x)
        }
    }
}

/// A 64-bit SplitMix generator: the same seed gives the same road on every platform.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Points of an ISO 8608 road's period: 2²⁰ on the [`ISO_DX`] grid.
pub const ISO_POINTS: usize = 1 << 20;
/// Period of an ISO 8608 road, m: 20 971.52 m, more than ten minutes of driving at 126 km/h.
pub const ISO_PERIOD: f64 = ISO_POINTS as f64 * ISO_DX;

/// The class-A road of one seed over one period: heights at `j·ISO_DX` and their running
/// integral (trapezoid, `cum[j]` from 0 to `j·ISO_DX`, `ISO_POINTS + 1` values).
struct IsoBase {
    h: Vec<f64>,
    cum: Vec<f64>,
}

/// An ISO 8608 random road: a function of the class, the seed and the road coordinate alone.
///
/// It is one realisation of the class's spectrum, periodic with [`ISO_PERIOD`] and anchored at
/// x = 0: the sum of cosines `Σ a_k·cos(2π n_k x + φ_k)` at the frequencies `n_k = k/ISO_PERIOD`
/// of the band [`ISO_BAND`], amplitudes `a_k = sqrt(2·Gd(n_k)·Δn)` (Δn = 1/ISO_PERIOD), the
/// phases φ_k drawn from the seed in the order of k, evaluated by an inverse FFT at the grid
/// points `j·ISO_DX` and linear in between. Nothing of a run enters it — not the start
/// position, the speed, the stop time or the run's length — so every run of a seed, in any
/// tool, drives the same road. Classes differ by a factor only (B = 2·A, C = 4·A, … exactly),
/// so the grid of a seed is computed once, at class A, and shared: by every instance of the
/// process that drives that seed (held while one does) and by the next ones (the last
/// [`ISO_CACHED`] seeds are kept).
#[derive(Clone)]
pub struct IsoRoad {
    class: u32,
    seed: u64,
    /// 2^(class − 1): the class's amplitude over class A's (Gd(n0) = 16·4^(class−1)).
    scale: f64,
    base: Arc<IsoBase>,
}

/// Seeds whose class-A grid is kept after the last instance that drove it is gone (a Monte
/// Carlo worker runs a realisation's speeds, loads and spans one after another): 2 × 16 MB.
pub const ISO_CACHED: usize = 2;

static ISO_CACHE: Mutex<Vec<(u64, Weak<IsoBase>)>> = Mutex::new(Vec::new());
static ISO_KEPT: Mutex<Vec<(u64, Arc<IsoBase>)>> = Mutex::new(Vec::new());

impl PartialEq for IsoRoad {
    fn eq(&self, other: &Self) -> bool {
        self.class == other.class && self.seed == other.seed
    }
}

impl fmt::Debug for IsoRoad {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "IsoRoad {{ class: {}, seed: {} }}", self.class, self.seed)
    }
}

/// The ISO 8608 road of `class` (1 = A … 8 = H) and `seed`; see [`IsoRoad`].
pub fn iso8608(class: u32, seed: u64) -> Result<IsoRoad, String> {
    Ok(IsoRoad { class, seed, scale: 2f64.powi(class as i32 - 1), base: iso_base(seed)? })
}

/// The class-A grid of `seed`: shared with a live road of the same seed, or kept from a recent
/// one, or computed. A poisoned lock is taken as it is (the lists stay consistent: each
/// change is one push or one removal).
fn iso_base(seed: u64) -> Result<Arc<IsoBase>, String> {
    let kept = |seed: u64| -> Option<Arc<IsoBase>> {
        let mut kept = ISO_KEPT.lock().unwrap_or_else(|e| e.into_inner());
        let at = kept.iter().position(|(s, _)| *s == seed)?;
        let hit = kept.remove(at);
        let base = hit.1.clone();
        kept.insert(0, hit);
        Some(base)
    };
    let live = |seed: u64| -> Option<Arc<IsoBase>> {
        let mut live = ISO_CACHE.lock().unwrap_or_else(|e| e.into_inner());
        live.retain(|(_, w)| w.strong_count() > 0);
        live.iter().find(|(s, _)| *s == seed).and_then(|(_, w)| w.upgrade())
    };
    if let Some(b) = kept(seed).or_else(|| live(seed)) {
        return Ok(keep(seed, b));
    }
    let b = Arc::new(iso_grid(seed)?);
    ISO_CACHE.lock().unwrap_or_else(|e| e.into_inner()).push((seed, Arc::downgrade(&b)));
    Ok(keep(seed, b))
}

/// Puts `seed` first among the kept grids, dropping the oldest beyond [`ISO_CACHED`].
fn keep(seed: u64, base: Arc<IsoBase>) -> Arc<IsoBase> {
    let mut kept = ISO_KEPT.lock().unwrap_or_else(|e| e.into_inner());
    kept.retain(|(s, _)| *s != seed);
    kept.insert(0, (seed, base.clone()));
    kept.truncate(ISO_CACHED);
    base
}

/// One period of the class-A road of `seed` (see [`IsoRoad`]).
fn iso_grid(seed: u64) -> Result<IsoBase, String> {
    let m = ISO_POINTS;
    let dn = 1.0 / ISO_PERIOD;
    let gd0 = iso8608_gd0(1);
    let mut rng = SplitMix64(seed ^ 0x5444_5452_4f41_4400); // "TTROAD"
    // The half spectrum of a real inverse FFT (realfft: an FFT of m/2 points): bins 0..=m/2,
    // h_j = X_0 + 2·Re Σ_{0<k<m/2} X_k·e^{2πi k j/m} + X_{m/2}·(−1)^j, so X_k = amp·e^{iφ}/2
    // gives h_j = Σ amp·cos(2π k j/m + φ).
    let mut spectrum = vec![realfft::num_complex::Complex::new(0.0, 0.0); m / 2 + 1];
    let (k_lo, k_hi) = ((ISO_BAND.0 / dn).ceil() as usize, ((ISO_BAND.1 / dn).floor() as usize).min(m / 2 - 1));
    for (k, bin) in spectrum.iter_mut().enumerate().take(k_hi + 1).skip(k_lo) {
        let n = k as f64 * dn;
        let phase = 2.0 * PI * rng.next_f64();
        let amp = (2.0 * gd0 * (n / 0.1).powi(-2) * dn).sqrt();
        *bin = realfft::num_complex::Complex::from_polar(0.5 * amp, phase);
    }
    thread_local!(static PLANNER: std::cell::RefCell<realfft::RealFftPlanner<f64>> = std::cell::RefCell::new(realfft::RealFftPlanner::new()));
    let fft = PLANNER.with(|p| p.borrow_mut().plan_fft_inverse(m));
    let mut h = vec![0.0; m];
    // Fails only on lengths other than the plan's, or bins 0 and m/2 not real (here zero).
    fft.process(&mut spectrum, &mut h).map_err(|e| format!("the ISO 8608 road of seed {seed}: {e}"))?;
    drop(spectrum);
    let mut cum = Vec::with_capacity(m + 1);
    cum.push(0.0);
    for j in 0..m {
        cum.push(cum[j] + 0.5 * (h[j] + h[(j + 1) % m]) * ISO_DX);
    }
    Ok(IsoBase { h, cum })
}

impl IsoRoad {
    /// The grid interval holding x: its index in the period, the number of whole periods
    /// before it, and x's fraction of the interval.
    #[inline]
    fn locate(x: f64) -> (usize, i64, f64) {
        let u = x / ISO_DX;
        // floor without a libm call (this runs at every road node)
        let mut k = u as i64;
        if (k as f64) > u {
            k -= 1;
        }
        let s = u - k as f64;
        (k.rem_euclid(ISO_POINTS as i64) as usize, k.div_euclid(ISO_POINTS as i64), s)
    }

    pub fn height(&self, x: f64) -> f64 {
        let (j, _, s) = Self::locate(x);
        let h = &self.base.h;
        let (a, b) = (h[j], h[(j + 1) & (ISO_POINTS - 1)]);
        self.scale * (a + s * (b - a))
    }

    /// ∫ from 0 to x, m².
    pub fn integral(&self, x: f64) -> f64 {
        let (j, periods, s) = Self::locate(x);
        let (h, cum) = (&self.base.h, &self.base.cum);
        let (a, b) = (h[j], h[(j + 1) & (ISO_POINTS - 1)]);
        self.scale * (periods as f64 * cum[ISO_POINTS] + cum[j] + ISO_DX * s * (a + 0.5 * s * (b - a)))
    }

    /// Root mean square of the heights over a period, m.
    pub fn rms(&self) -> f64 {
        self.scale * (self.base.h.iter().map(|v| v * v).sum::<f64>() / ISO_POINTS as f64).sqrt()
    }

    pub fn class(&self) -> u32 {
        self.class
    }

    pub fn seed(&self) -> u64 {
        self.seed
    }
}

/// Why a profile file was refused.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfileFileError(pub String);

impl fmt::Display for ProfileFileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// Resolves a profile file name: absolute as given, relative against the FMU's resources.
pub fn resolve_profile_path(name: &str, resources: Option<&Path>) -> PathBuf {
    let p = Path::new(name);
    match resources {
        Some(r) if p.is_relative() => r.join(p),
        _ => p.to_path_buf(),
    }
}

/// Reads a profile CSV: two columns, road coordinate (m) and height (m), separated by a comma,
/// semicolon, tab or spaces; lines starting with '#' and blank lines are skipped. The
/// coordinates must increase strictly; at least two points.
pub fn read_profile_file(path: &Path) -> Result<Tabulated, ProfileFileError> {
    let name = path.display();
    let text = std::fs::read_to_string(path).map_err(|e| ProfileFileError(format!("profile file {name}: cannot be read: {e}")))?;
    let (mut xs, mut hs) = (Vec::new(), Vec::new());
    for (i, line) in text.lines().enumerate() {
        let line_no = i + 1;
        let t = line.trim();
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        let cols: Vec<&str> = t.split(|c: char| c == ',' || c == ';' || c.is_whitespace()).filter(|c| !c.is_empty()).collect();
        if cols.len() != 2 {
            return Err(ProfileFileError(format!("profile file {name}, line {line_no}: expected two columns (x, height), found {}: {t:?}", cols.len())));
        }
        let parse = |s: &str, what: &str| -> Result<f64, ProfileFileError> {
            match s.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(ProfileFileError(format!("profile file {name}, line {line_no}: {what} {s:?} is not a finite number"))),
            }
        };
        let (x, h) = (parse(cols[0], "road coordinate")?, parse(cols[1], "height")?);
        if let Some(&prev) = xs.last() {
            if x <= prev {
                return Err(ProfileFileError(format!(
                    "profile file {name}, line {line_no}: road coordinate {x} does not increase (previous {prev})"
                )));
            }
        }
        if h.abs() > 10.0 {
            return Err(ProfileFileError(format!("profile file {name}, line {line_no}: height {h} m is not a road height (|h| > 10 m)")));
        }
        xs.push(x);
        hs.push(h);
    }
    if xs.len() < 2 {
        return Err(ProfileFileError(format!("profile file {name}: needs at least two points, has {}", xs.len())));
    }
    Ok(Tabulated::new(xs, hs))
}

#[cfg(test)]
mod tests {
    #[test]
    fn road_kinds_round_trip_their_codes_and_names() {
        for (k, kind) in RoadKind::ALL.iter().enumerate() {
            assert_eq!(kind.code(), k as i32, "codes are 0..7 in order: the FMU's road_profile interface");
            assert_eq!(RoadKind::from_code(kind.code()), Some(*kind));
            assert_eq!(RoadKind::ALL.iter().filter(|o| o.name() == kind.name()).count(), 1);
        }
        assert_eq!(RoadKind::from_code(7), None);
        assert_eq!(RoadKind::from_code(-1), None);
        assert!(RoadKind::codes_text().starts_with("0 flat, 1 speed bump, 2 expansion-joint step"));
    }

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

    /// Each antiderivative against a fine midpoint sum of the height.
    #[test]
    fn integrals_match_quadrature() {
        let tab = Tabulated::new(vec![0.0, 1.0, 1.5, 4.0], vec![0.0, 0.02, -0.01, 0.05]);
        let profiles = [
            Profile::Bump { x: 1.0, width: 0.5, height: 0.1 },
            Profile::Step { x: 1.2, height: 0.03 },
            Profile::Plank { x: 0.7, width: 0.3, height: 0.03 },
            Profile::Sine { wavelength: 0.8, amplitude: 0.01 },
            Profile::Table(tab),
        ];
        for p in &profiles {
            let (a, b) = (-0.5, 4.5);
            let n = 200_000;
            let dx = (b - a) / n as f64;
            let q: f64 = (0..n).map(|k| p.height(a + (k as f64 + 0.5) * dx) * dx).sum();
            let exact = p.integral(b) - p.integral(a);
            assert!((q - exact).abs() < 1e-7, "{p:?}: {q} vs {exact}");
        }
    }

    #[test]
    fn envelope_of_a_sine_is_sinc() {
        for (lambda, gain) in [(0.24, 0.0), (0.48, 0.6366), (1.0, 0.9079)] {
            let p = Profile::Sine { wavelength: lambda, amplitude: 1.0 };
            let peak = (0..2000).map(|k| p.seen(k as f64 * lambda / 2000.0, 0.24).abs()).fold(0.0, f64::max);
            assert!((peak - gain).abs() < 2e-4, "λ = {lambda}: {peak} vs {gain}");
        }
    }

    #[test]
    fn iso_road_has_the_class_rms_and_is_reproducible() {
        // ISO 8608 class A over 0.011–2.83 cycles/m: ∫ Gd dn = 16e-6·0.01·(1/0.011 − 1/2.83),
        // 3.81 mm rms. Over a whole period the road's mean square is the sum of a_k²/2, the
        // Riemann sum of that integral on the lines k/ISO_PERIOD (4.8e-5 cycles/m apart).
        let exact = (16e-6 * 0.01 * (1.0 / ISO_BAND.0 - 1.0 / ISO_BAND.1)).sqrt();
        assert!((exact - 3.81e-3).abs() < 0.005e-3, "{exact}");
        let a = iso8608(1, 7).unwrap();
        assert!((a.rms() / exact - 1.0).abs() < 2e-3, "rms {} against {exact}", a.rms());
        assert_eq!(a, iso8608(1, 7).unwrap());
        let again = iso8608(1, 7).unwrap();
        let c = iso8608(3, 7).unwrap();
        let b = iso8608(1, 8).unwrap();
        let mut differ = 0.0f64;
        for k in 0..20_000 {
            let x = -50.0 + k as f64 * 0.0137;
            assert_eq!(a.height(x), again.height(x));
            assert_eq!(c.height(x), 4.0 * a.height(x), "class C is exactly 4× class A for the same seed");
            differ = differ.max((b.height(x) - a.height(x)).abs());
        }
        assert!(differ > 1e-3, "another seed is another road");
        assert_ne!(a, b);
    }

    #[test]
    fn iso_road_is_periodic_linear_between_grid_points_and_its_integral_is_exact() {
        let r = iso8608(2, 3).unwrap();
        // The same height a period on (to the rounding of x ± a period: 1.5e-11 m at 63 km,
        // times a slope of at most 1 %).
        for x in [-1234.567, -0.01, 0.0, 0.013, 17.2, 5000.0, ISO_PERIOD - 0.005] {
            assert!((r.height(x + ISO_PERIOD) - r.height(x)).abs() <= 2e-13, "{x}");
            assert!((r.height(x - 3.0 * ISO_PERIOD) - r.height(x)).abs() <= 2e-13, "{x}");
        }
        // At the grid points the table's value; halfway, the mean of the neighbours.
        let (a, b) = (r.height(100.0 * ISO_DX), r.height(101.0 * ISO_DX));
        assert!((r.height(100.5 * ISO_DX) - 0.5 * (a + b)).abs() < 1e-15);
        // The integral against a fine midpoint sum across a negative stretch and a wrap.
        for (lo, hi) in [(-3.0, 2.0), (ISO_PERIOD - 1.0, ISO_PERIOD + 1.5)] {
            let n = 200_000;
            let dx = (hi - lo) / n as f64;
            let sum: f64 = (0..n).map(|k| r.height(lo + (k as f64 + 0.5) * dx) * dx).sum();
            let exact = r.integral(hi) - r.integral(lo);
            assert!((sum - exact).abs() < 1e-12, "[{lo}, {hi}]: {sum} vs {exact}");
        }
    }

    #[test]
    fn profile_files_are_checked_line_by_line() {
        let dir = std::env::temp_dir().join(format!("tt-profile-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let write = |name: &str, text: &str| {
            let p = dir.join(name);
            std::fs::write(&p, text).unwrap();
            p
        };
        let ok = read_profile_file(&write("ok.csv", "# x, h\n0, 0\n1.5; 0.01\n3 0.0\n")).unwrap();
        assert!((ok.height(0.75) - 0.005).abs() < 1e-15);
        let e = read_profile_file(&write("bad.csv", "0,0\n1,abc\n")).unwrap_err().0;
        assert!(e.contains("bad.csv, line 2") && e.contains("abc"), "{e}");
        let e = read_profile_file(&write("order.csv", "0,0\n2,0\n1,0\n")).unwrap_err().0;
        assert!(e.contains("line 3") && e.contains("does not increase"), "{e}");
        let e = read_profile_file(&write("cols.csv", "0,0,1\n")).unwrap_err().0;
        assert!(e.contains("line 1") && e.contains("two columns"), "{e}");
        let e = read_profile_file(&dir.join("missing.csv")).unwrap_err().0;
        assert!(e.contains("missing.csv") && e.contains("cannot be read"), "{e}");
        std::fs::remove_dir_all(&dir).ok();
    }
}
