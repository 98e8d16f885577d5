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
    pub const ALL: [RoadKind; 7] = [
        RoadKind::Flat,
        RoadKind::Bump,
        RoadKind::Step,
        RoadKind::Plank,
        RoadKind::Sine,
        RoadKind::Iso8608,
        RoadKind::File,
    ];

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
        RoadKind::ALL
            .iter()
            .map(|k| format!("{} {}", k.code(), k.description()))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// A built-in road.
#[derive(Clone, Debug, PartialEq)]
pub enum Profile {
    Flat,
    /// Half-sine bump starting at `x`.
    Bump {
        x: f64,
        width: f64,
        height: f64,
    },
    /// Step up by `height` at `x`.
    Step {
        x: f64,
        height: f64,
    },
    /// A plank: up by `height` at `x`, down again at `x + width` (Eurocode's 30 mm plank).
    Plank {
        x: f64,
        width: f64,
        height: f64,
    },
    /// `amplitude · sin(2π x / wavelength)`.
    Sine {
        wavelength: f64,
        amplitude: f64,
    },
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
            Profile::Bump {
                x: x0,
                width,
                height,
            } => bump(x, *x0, *width, *height),
            Profile::Step { x: x0, height } => step(x, *x0, *height),
            Profile::Plank {
                x: x0,
                width,
                height,
            } => {
                if x >= *x0 && x < x0 + width {
                    *height
                } else {
                    0.0
                }
            }
            Profile::Sine {
                wavelength,
                amplitude,
            } => amplitude * (2.0 * PI * x / wavelength).sin(),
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

    /// Whether [`Profile::straight`] is false over every interval (a road that varies
    /// everywhere: every road node is an internal step boundary).
    #[inline]
    pub fn nowhere_straight(&self) -> bool {
        matches!(
            self,
            Profile::Sine { .. } | Profile::Iso(_) | Profile::Table(_)
        )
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
            Profile::Plank { x, width, height } => (b < *x || a > x + width)
                .then_some(0.0)
                .or((a > *x && b < x + width).then_some(*height)),
            Profile::Sine { .. } | Profile::Iso(_) | Profile::Table(_) => None,
        }
    }

    /// An antiderivative of the height, m².
    pub fn integral(&self, x: f64) -> f64 {
        match self {
            Profile::Flat => 0.0,
            Profile::Bump {
                x: x0,
                width,
                height,
            } => {
                let s = ((x - x0) / width).clamp(0.0, 1.0);
                height * width / PI * (1.0 - (PI * s).cos())
            }
            Profile::Step { x: x0, height } => height * (x - x0).max(0.0),
            Profile::Plank {
                x: x0,
                width,
                height,
            } => height * ((x - x0).max(0.0) - (x - x0 - width).max(0.0)),
            Profile::Sine {
                wavelength,
                amplitude,
            } => -amplitude * wavelength / (2.0 * PI) * (2.0 * PI * x / wavelength).cos(),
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

    /// [`Profile::seen`] at four points (the axle groups at a road node): the same values, with
    /// the kind of road told apart once instead of four times.
    #[inline]
    pub fn seen4(&self, x: [f64; 4], lc: f64) -> [f64; 4] {
        match self {
            Profile::Iso(r) if lc <= 0.0 => x.map(|xi| r.height(xi)),
            _ => x.map(|xi| self.seen(xi, lc)),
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

/// Points of one block of an ISO 8608 road: 2¹⁵ on the [`ISO_DX`] grid (655.36 m).
pub const ISO_BLOCK: usize = 1 << 15;
/// Points of a half block, the road's unit of storage (327.68 m).
pub const ISO_HALF: usize = ISO_BLOCK / 2;
/// Length of a block, m.
pub const ISO_BLOCK_LENGTH: f64 = ISO_BLOCK as f64 * ISO_DX;

/// One half block of a seed's class-A road: the heights at its grid points and their running
/// integral from its start (trapezoid, within the half).
struct IsoHalf {
    h: Vec<f64>,
    cum: Vec<f64>,
}

/// An ISO 8608 random road: a function of the class, the seed and the road coordinate alone.
///
/// The road is a sequence of independent blocks, each one realisation of the class's spectrum,
/// overlapped by half a block and cross-faded with power-complementary windows. Block b
/// (any integer) starts at b·[`ISO_BLOCK_LENGTH`]/2: g_b is the sum of cosines
/// `Σ a_k·cos(2π k x'/L + φ_{b,k})` over the lines n_k = k/L of the band [`ISO_BAND`]
/// (L = [`ISO_BLOCK_LENGTH`], x' measured from the block's start), each line with the band's
/// variance around it, `a_k² = 2·∫ Gd dn` over [n_k − 1/2L, n_k + 1/2L] clipped to the band,
/// the phases drawn in the order of k from a generator seeded by
/// the seed and b, evaluated by a real inverse FFT at the grid points. On the half block from
/// b·L/2 the road is `sin(πx'/L)·g_b + cos(πx'/L)·g_{b−1}`: sin² + cos² = 1, so the variance
/// is the spectrum's at every point, and the windows' own spectrum (1/L wide) leaves the
/// band's shape as it is. Linear between the 20 mm grid points j·[`ISO_DX`].
///
/// Nothing of a run enters it — not the start position, the speed, the stop time or the run's
/// length — so every run of a seed, in any tool, drives the same road, which has no end and no
/// period. Classes differ by a factor only (B = 2·A, C = 4·A, … exactly). A road holds the half
/// blocks it was built to cover and the value at either end beyond them; the half blocks of a
/// seed are computed once per process and shared (by live roads, and the last
/// [`ISO_CACHED`] ones kept).
#[derive(Clone)]
pub struct IsoRoad {
    class: u32,
    seed: u64,
    /// 2^(class − 1): the class's amplitude over class A's (Gd(n0) = 16·4^(class−1)).
    scale: f64,
    /// Index of the first half block held (half block i starts at i·ISO_HALF·ISO_DX).
    first: i64,
    halves: Vec<Arc<IsoHalf>>,
    /// ∫ of the class-A road from the first half's start to each half's start, m².
    before: Vec<f64>,
}

/// Half blocks kept after the last road that held them is gone: 64 × 256 kB (a Monte Carlo
/// worker runs a realisation's speeds, loads and spans one after another).
pub const ISO_CACHED: usize = 64;

type HalfKey = (u64, i64);
static ISO_LIVE: Mutex<Vec<(HalfKey, Weak<IsoHalf>)>> = Mutex::new(Vec::new());
static ISO_KEPT: Mutex<Vec<(HalfKey, Arc<IsoHalf>)>> = Mutex::new(Vec::new());

impl PartialEq for IsoRoad {
    fn eq(&self, other: &Self) -> bool {
        self.class == other.class && self.seed == other.seed
    }
}

impl fmt::Debug for IsoRoad {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "IsoRoad {{ class: {}, seed: {}, half blocks {}..{} }}",
            self.class,
            self.seed,
            self.first,
            self.first + self.halves.len() as i64
        )
    }
}

/// The ISO 8608 road of `class` (1 = A … 8 = H) and `seed`, built to cover road coordinates
/// [x_from, x_to] (m); see [`IsoRoad`].
pub fn iso8608(class: u32, seed: u64, x_from: f64, x_to: f64) -> Result<IsoRoad, String> {
    if !(x_from.is_finite() && x_to.is_finite() && x_to >= x_from) {
        return Err(format!("an ISO 8608 road over [{x_from}, {x_to}] m"));
    }
    let half = ISO_HALF as f64 * ISO_DX;
    let first = (x_from / half).floor() as i64;
    let last = (x_to / half).floor() as i64 + 1;
    if last - first > 1_000_000 {
        return Err(format!(
            "an ISO 8608 road over [{x_from}, {x_to}] m: longer than 300 000 km"
        ));
    }
    let mut halves = Vec::with_capacity((last - first + 1) as usize);
    let mut block_before: Option<(i64, Vec<f64>)> = None;
    for i in first..=last {
        halves.push(iso_half(seed, i, &mut block_before)?);
    }
    let mut before = Vec::with_capacity(halves.len());
    let mut acc = 0.0;
    for (k, hf) in halves.iter().enumerate() {
        before.push(acc);
        let next = halves.get(k + 1).map_or(hf.h[ISO_HALF - 1], |n| n.h[0]);
        acc += hf.cum[ISO_HALF - 1] + 0.5 * (hf.h[ISO_HALF - 1] + next) * ISO_DX;
    }
    Ok(IsoRoad {
        class,
        seed,
        scale: 2f64.powi(class as i32 - 1),
        first,
        halves,
        before,
    })
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    // A poisoned lock is taken as it is: each change to the lists is one push or removal.
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// Half block i of `seed`: shared, kept, or computed (from blocks i and i − 1; `block_before`
/// carries the last block computed to the next half).
fn iso_half(
    seed: u64,
    i: i64,
    block_before: &mut Option<(i64, Vec<f64>)>,
) -> Result<Arc<IsoHalf>, String> {
    let key = (seed, i);
    let found = {
        let mut kept = lock(&ISO_KEPT);
        kept.iter().position(|(k, _)| *k == key).map(|at| {
            let hit = kept.remove(at);
            let h = hit.1.clone();
            kept.insert(0, hit);
            h
        })
    }
    .or_else(|| {
        let mut live = lock(&ISO_LIVE);
        live.retain(|(_, w)| w.strong_count() > 0);
        live.iter()
            .find(|(k, _)| *k == key)
            .and_then(|(_, w)| w.upgrade())
    });
    let half = match found {
        Some(h) => h,
        None => {
            let older = match block_before.take() {
                Some((b, g)) if b == i - 1 => g,
                _ => iso_block(seed, i - 1)?,
            };
            let newer = iso_block(seed, i)?;
            // The cross-fade's windows, computed once per process (a third of a half's cost).
            static WINDOW: std::sync::OnceLock<Vec<(f64, f64)>> = std::sync::OnceLock::new();
            let window = WINDOW.get_or_init(|| {
                (0..ISO_HALF)
                    .map(|u| (PI * u as f64 / ISO_BLOCK as f64).sin_cos())
                    .collect()
            });
            let h: Vec<f64> = window
                .iter()
                .enumerate()
                .map(|(u, (sin, cos))| sin * newer[u] + cos * older[u + ISO_HALF])
                .collect();
            let mut cum = Vec::with_capacity(ISO_HALF);
            cum.push(0.0);
            for u in 1..ISO_HALF {
                cum.push(cum[u - 1] + 0.5 * (h[u - 1] + h[u]) * ISO_DX);
            }
            *block_before = Some((i, newer));
            let half = Arc::new(IsoHalf { h, cum });
            lock(&ISO_LIVE).push((key, Arc::downgrade(&half)));
            half
        }
    };
    let mut kept = lock(&ISO_KEPT);
    kept.retain(|(k, _)| *k != key);
    kept.insert(0, (key, half.clone()));
    kept.truncate(ISO_CACHED);
    Ok(half)
}

/// Block b of the class-A road of `seed` at its ISO_BLOCK grid points (see [`IsoRoad`]).
fn iso_block(seed: u64, b: i64) -> Result<Vec<f64>, String> {
    let m = ISO_BLOCK;
    let dn = 1.0 / ISO_BLOCK_LENGTH;
    let gd0 = iso8608_gd0(1);
    // The block's generator: the seed's stream and the block's index, each through SplitMix64.
    let mut rng = SplitMix64(
        SplitMix64(seed ^ 0x5444_5452_4f41_4400).next_u64() ^ SplitMix64(b as u64).next_u64(),
    ); // "TTROAD"
       // The half spectrum of a real inverse FFT (realfft: an FFT of m/2 points), bins 0..=m/2:
       // h_j = X_0 + 2·Re Σ_{0<k<m/2} X_k·e^{2πi k j/m} + X_{m/2}·(−1)^j, so X_k = amp·e^{iφ}/2
       // gives h_j = Σ amp·cos(2π k j/m + φ).
    let mut spectrum = vec![realfft::num_complex::Complex::new(0.0, 0.0); m / 2 + 1];
    // Line k carries the band's variance over [(k − ½)Δn, (k + ½)Δn] (clipped to the band):
    // ∫ Gd0·(n/n0)^−2 dn = Gd0·n0²·(1/a − 1/b), so a block's mean square is the band's exactly.
    let (k_lo, k_hi) = (
        (ISO_BAND.0 / dn + 0.5).floor() as usize,
        ((ISO_BAND.1 / dn + 0.5).floor() as usize).min(m / 2 - 1),
    );
    for (k, bin) in spectrum.iter_mut().enumerate().take(k_hi + 1).skip(k_lo) {
        let a = ((k as f64 - 0.5) * dn).max(ISO_BAND.0);
        let b = ((k as f64 + 0.5) * dn).min(ISO_BAND.1);
        let phase = 2.0 * PI * rng.next_f64();
        let amp = (2.0 * gd0 * 0.01 * (1.0 / a - 1.0 / b)).max(0.0).sqrt();
        *bin = realfft::num_complex::Complex::from_polar(0.5 * amp, phase);
    }
    thread_local!(static PLANNER: std::cell::RefCell<realfft::RealFftPlanner<f64>> = std::cell::RefCell::new(realfft::RealFftPlanner::new()));
    let fft = PLANNER.with(|p| p.borrow_mut().plan_fft_inverse(m));
    let mut g = vec![0.0; m];
    // Fails only on lengths other than the plan's, or bins 0 and m/2 not real (here zero).
    fft.process(&mut spectrum, &mut g)
        .map_err(|e| format!("the ISO 8608 road of seed {seed}: {e}"))?;
    Ok(g)
}

impl IsoRoad {
    /// The grid point at or before x (its global index) and x's fraction of the interval.
    #[inline]
    fn locate(x: f64) -> (i64, f64) {
        let u = x / ISO_DX;
        // floor without a libm call (this runs at every road node)
        let mut k = u as i64;
        if (k as f64) > u {
            k -= 1;
        }
        (k, u - k as f64)
    }

    /// The half held for grid point j, and j's index in it; beyond the ends, the end point.
    #[inline]
    fn at(&self, j: i64) -> f64 {
        let half = j.div_euclid(ISO_HALF as i64) - self.first;
        if half < 0 {
            return self.halves[0].h[0];
        }
        match self.halves.get(half as usize) {
            Some(hf) => hf.h[j.rem_euclid(ISO_HALF as i64) as usize],
            None => self.halves[self.halves.len() - 1].h[ISO_HALF - 1],
        }
    }

    #[inline]
    pub fn height(&self, x: f64) -> f64 {
        let (j, s) = Self::locate(x);
        // Both grid points in one half held (all but one interval in 2¹⁴): one look-up of the
        // half. The same values as `at`, which takes the rest.
        let half = j.div_euclid(ISO_HALF as i64) - self.first;
        let u = j.rem_euclid(ISO_HALF as i64) as usize;
        if let Some(hf) = usize::try_from(half).ok().and_then(|k| self.halves.get(k)) {
            if let (Some(&a), Some(&b)) = (hf.h.get(u), hf.h.get(u + 1)) {
                return self.scale * (a + s * (b - a));
            }
        }
        let (a, b) = (self.at(j), self.at(j + 1));
        self.scale * (a + s * (b - a))
    }

    /// ∫ from the start of the road held to x (the end values continued beyond), m².
    pub fn integral(&self, x: f64) -> f64 {
        let n = self.halves.len();
        let (x0, x1) = (
            self.first as f64 * ISO_HALF as f64 * ISO_DX,
            (self.first + n as i64) as f64 * ISO_HALF as f64 * ISO_DX - ISO_DX,
        );
        if x <= x0 {
            return self.scale * (x - x0) * self.halves[0].h[0];
        }
        if x >= x1 {
            let end = self.before[n - 1] + self.halves[n - 1].cum[ISO_HALF - 1];
            return self.scale * (end + (x - x1) * self.halves[n - 1].h[ISO_HALF - 1]);
        }
        let (j, s) = Self::locate(x);
        let half = (j.div_euclid(ISO_HALF as i64) - self.first) as usize;
        let u = j.rem_euclid(ISO_HALF as i64) as usize;
        let (a, b) = (self.at(j), self.at(j + 1));
        self.scale
            * (self.before[half] + self.halves[half].cum[u] + ISO_DX * s * (a + 0.5 * s * (b - a)))
    }

    /// Root mean square of the heights held, m.
    pub fn rms(&self) -> f64 {
        let sum: f64 = self
            .halves
            .iter()
            .map(|hf| hf.h.iter().map(|v| v * v).sum::<f64>())
            .sum();
        self.scale * (sum / (self.halves.len() * ISO_HALF) as f64).sqrt()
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
    let text = std::fs::read_to_string(path)
        .map_err(|e| ProfileFileError(format!("profile file {name}: cannot be read: {e}")))?;
    let (mut xs, mut hs) = (Vec::new(), Vec::new());
    for (i, line) in text.lines().enumerate() {
        let line_no = i + 1;
        let t = line.trim();
        if t.is_empty() || t.starts_with('#') {
            continue;
        }
        let cols: Vec<&str> = t
            .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
            .filter(|c| !c.is_empty())
            .collect();
        if cols.len() != 2 {
            return Err(ProfileFileError(format!("profile file {name}, line {line_no}: expected two columns (x, height), found {}: {t:?}", cols.len())));
        }
        let parse = |s: &str, what: &str| -> Result<f64, ProfileFileError> {
            match s.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(ProfileFileError(format!(
                    "profile file {name}, line {line_no}: {what} {s:?} is not a finite number"
                ))),
            }
        };
        let (x, h) = (
            parse(cols[0], "road coordinate")?,
            parse(cols[1], "height")?,
        );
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
        return Err(ProfileFileError(format!(
            "profile file {name}: needs at least two points, has {}",
            xs.len()
        )));
    }
    Ok(Tabulated::new(xs, hs))
}

#[cfg(test)]
mod tests {
    #[test]
    fn road_kinds_round_trip_their_codes_and_names() {
        for (k, kind) in RoadKind::ALL.iter().enumerate() {
            assert_eq!(
                kind.code(),
                k as i32,
                "codes are 0..7 in order: the FMU's road_profile interface"
            );
            assert_eq!(RoadKind::from_code(kind.code()), Some(*kind));
            assert_eq!(
                RoadKind::ALL
                    .iter()
                    .filter(|o| o.name() == kind.name())
                    .count(),
                1
            );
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
            Profile::Bump {
                x: 1.0,
                width: 0.5,
                height: 0.1,
            },
            Profile::Step {
                x: 1.2,
                height: 0.03,
            },
            Profile::Plank {
                x: 0.7,
                width: 0.3,
                height: 0.03,
            },
            Profile::Sine {
                wavelength: 0.8,
                amplitude: 0.01,
            },
            Profile::Table(tab),
        ];
        for p in &profiles {
            let (a, b) = (-0.5, 4.5);
            let n = 200_000;
            let dx = (b - a) / n as f64;
            let q: f64 = (0..n)
                .map(|k| p.height(a + (k as f64 + 0.5) * dx) * dx)
                .sum();
            let exact = p.integral(b) - p.integral(a);
            assert!((q - exact).abs() < 1e-7, "{p:?}: {q} vs {exact}");
        }
    }

    #[test]
    fn envelope_of_a_sine_is_sinc() {
        for (lambda, gain) in [
            (0.24, 0.0),
            (0.48, std::f64::consts::FRAC_2_PI),
            (1.0, 0.9079),
        ] {
            let p = Profile::Sine {
                wavelength: lambda,
                amplitude: 1.0,
            };
            let peak = (0..2000)
                .map(|k| p.seen(k as f64 * lambda / 2000.0, 0.24).abs())
                .fold(0.0, f64::max);
            assert!((peak - gain).abs() < 2e-4, "λ = {lambda}: {peak} vs {gain}");
        }
    }

    #[test]
    fn iso_road_has_the_class_rms_and_is_reproducible() {
        // ISO 8608 class A over 0.011–2.83 cycles/m: ∫ Gd dn = 16e-6·0.01·(1/0.011 − 1/2.83),
        // 3.81 mm rms. Each block's mean square over its length is that integral exactly (its
        // lines carry the band's variance around them); the cross-faded road's over 33 km
        // (100 half blocks) scatters around it (the windows weight a block's slow waves
        // unevenly).
        let exact = (16e-6 * 0.01 * (1.0 / ISO_BAND.0 - 1.0 / ISO_BAND.1)).sqrt();
        assert!((exact - 3.81e-3).abs() < 0.005e-3, "{exact}");
        let a = iso8608(1, 7, 0.0, 100.0 * ISO_HALF as f64 * ISO_DX).unwrap();
        assert!(
            (a.rms() / exact - 1.0).abs() < 0.03,
            "rms {} against {exact}",
            a.rms()
        );
        let again = iso8608(1, 7, -50.0, 400.0).unwrap();
        let c = iso8608(3, 7, -3000.0, 300.0).unwrap();
        let b = iso8608(1, 8, -50.0, 400.0).unwrap();
        assert_eq!(a, again);
        assert_ne!(a, b);
        let mut differ = 0.0f64;
        for k in 0..20_000 {
            let x = k as f64 * 0.0137;
            assert_eq!(
                a.height(x),
                again.height(x),
                "another stretch built, the same road at {x}"
            );
            assert_eq!(
                c.height(x),
                4.0 * a.height(x),
                "class C is exactly 4× class A for the same seed"
            );
            differ = differ.max((b.height(x) - a.height(x)).abs());
        }
        assert!(differ > 1e-3, "another seed is another road");
    }

    #[test]
    fn iso_road_is_continuous_across_its_halves_and_its_integral_is_exact() {
        let r = iso8608(2, 3, -700.0, 700.0).unwrap();
        let half = ISO_HALF as f64 * ISO_DX;
        // Across each half block's and block's edge the road is linear between two grid points.
        // No step there: the increment across an edge is of the road's own size (rms of the
        // 20 mm increments over the stretch; a jump of a block's amplitude would be 40×).
        let steps: Vec<f64> = (-30_000..30_000)
            .map(|k| r.height((k + 1) as f64 * ISO_DX) - r.height(k as f64 * ISO_DX))
            .collect();
        let rms_step = (steps.iter().map(|d| d * d).sum::<f64>() / steps.len() as f64).sqrt();
        for edge in [-2.0 * half, -half, 0.0, half, 2.0 * half] {
            let (a, b) = (r.height(edge - ISO_DX), r.height(edge));
            assert!(
                (r.height(edge - 0.5 * ISO_DX) - 0.5 * (a + b)).abs() < 1e-15,
                "{edge}"
            );
            assert!(
                (a - b).abs() < 5.0 * rms_step,
                "a jump of {} m at {edge} (increments {rms_step} m rms)",
                a - b
            );
        }
        // The integral against a fine midpoint sum across a negative stretch and an edge.
        for (lo, hi) in [(-3.0, 2.0), (half - 1.0, half + 1.5), (-700.0, -690.0)] {
            let n = 200_000;
            let dx = (hi - lo) / n as f64;
            let sum: f64 = (0..n)
                .map(|k| r.height(lo + (k as f64 + 0.5) * dx) * dx)
                .sum();
            let exact = r.integral(hi) - r.integral(lo);
            assert!(
                (sum - exact).abs() < 1e-12,
                "[{lo}, {hi}]: {sum} vs {exact}"
            );
        }
        // Beyond what it holds: the end values.
        let far = r.halves.len() as f64 * half + r.first as f64 * half;
        assert_eq!(r.height(far + 10.0), r.height(far + 50.0));
        assert!(iso8608(1, 1, 5.0, 4.0).is_err() && iso8608(1, 1, f64::NAN, 4.0).is_err());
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
        let e = read_profile_file(&write("bad.csv", "0,0\n1,abc\n"))
            .unwrap_err()
            .0;
        assert!(e.contains("bad.csv, line 2") && e.contains("abc"), "{e}");
        let e = read_profile_file(&write("order.csv", "0,0\n2,0\n1,0\n"))
            .unwrap_err()
            .0;
        assert!(
            e.contains("line 3") && e.contains("does not increase"),
            "{e}"
        );
        let e = read_profile_file(&write("cols.csv", "0,0,1\n"))
            .unwrap_err()
            .0;
        assert!(e.contains("line 1") && e.contains("two columns"), "{e}");
        let e = read_profile_file(&dir.join("missing.csv")).unwrap_err().0;
        assert!(
            e.contains("missing.csv") && e.contains("cannot be read"),
            "{e}"
        );
        std::fs::remove_dir_all(&dir).ok();
    }
}
