//! The bridge FMU: a simply supported Euler–Bernoulli beam by modal superposition ([`beam`]),
//! or the user's own bridge given by the modes of its finite-element model ([`modes`],
//! parameter `modes_file`), behind the same generic FMI layer as the truck.
//!
//! Interface (the coupling contract of the design, for up to [`N_TRUCKS`] trucks): loads
//! `F1..F{4N}` (N, pressing down) at road coordinates `x1..x{4N}` (m) in; the deck
//! displacement under each load `w1..w{4N}` (m, **upward**, ready for the truck's z) out, with
//! direct feedthrough from the positions; `w_mid` (m, downward) and `M_mid` (N·m, sagging,
//! mode-acceleration method). Truck k's axle group i is load 4(k−1)+i; unused loads stay at
//! zero force (and far off the span).
//!
//! Load effects `effect1..effect8` (the design's "Load effects and wheel lines in a modes
//! file"), by the mode-acceleration method, exact in statics whatever the number of modes:
//! E = Σ_i IL(x_i)·F_i + Σ_j e_j·(q_j − q_j,qs), q_j,qs = Q_j/ω_j² the quasi-static modal
//! coordinate of the same loads. A modes file gives its effects (names, influence lines
//! IL, each mode's value e_j); the beam's are, by `sections`, the moment and the shear at
//! x_out and both reactions, or the moment at N sections, with closed-form influence lines
//! ([`beam::BeamEffect`]). On a file with two wheel lines each line carries half of each
//! load, and w1..w32 are the mean of the lines' displacements (the half vehicle has no
//! roll). The names of the first four loads and of the parameters
//! are those of the pythonfmu bridge in the tests, so either bridge plugs into the same master.

pub mod beam;
pub mod modes;
pub mod variables;

use crate::fmi::model::{Env, EventInfo, Fault, Model, ModelInfo, ModelResult};
use std::sync::Arc;

use beam::Beam;
use beam::BeamEffect;
use modes::ModalBridge;
use variables::{Slot, MAX_EFFECTS, MAX_MODES, N_LOADS};

pub use variables::N_TRUCKS;

/// `modelDescription.xml` of the Bridge FMU.
pub fn model_description_xml() -> String {
    crate::fmi::fmi2::description::model_description_xml(variables::info())
}

/// The same in FMI 3.0 (`target/fmu/fmi3/Bridge.fmu`).
pub fn model_description_xml3() -> String {
    crate::fmi::fmi3::description::model_description_xml(variables::info())
}

/// The bridge as an FMU model.
#[derive(Clone, Debug, PartialEq)]
pub struct BridgeFmu {
    beam: Beam,
    /// `modes_file` as set, and the bridge read from it at initialization (None: the beam).
    modes_file: String,
    by_modes: Option<Arc<ModalBridge>>,
    /// Where `w_out` is read: distance along the path from its start, m (negative: the middle).
    x_out: f64,
    /// The beam's effects: 0, M and V at x_out and the reactions; N, the moment at N sections.
    sections: usize,
    loads: [f64; N_LOADS],
    positions: [f64; N_LOADS],
    /// Modal coordinates and their rates; modes above `n_modes()` stay at zero. The beam's are
    /// midspan-scaled deflections (m, downward), a modes file's mass-normalised (m·√kg).
    q: [f64; MAX_MODES],
    qd: [f64; MAX_MODES],
    /// Derived at initialization (and on a decoded state) from the parameters, so that an
    /// output does not recompute them: each mode's ω² and its value of each effect (shared:
    /// an FMU state, taken at every iteration of the master, copies a pointer, not 7 kB).
    derived: Arc<Derived>,
}

#[derive(Clone, Debug, PartialEq)]
struct Derived {
    omega2: [f64; MAX_MODES],
    effects: [[f64; MAX_EFFECTS]; MAX_MODES],
}

impl Default for Derived {
    fn default() -> Self {
        Derived {
            omega2: [0.0; MAX_MODES],
            effects: [[0.0; MAX_EFFECTS]; MAX_MODES],
        }
    }
}

/// The defaults: one wheel line's share of the report's 10 m bridge (half of a 7 m × 0.6 m
/// concrete slab: EI 2.2e9 N·m², 5250 kg/m; ζ 2.2 %, EN 1991-2's lower bound for L = 10 m).
pub const DEFAULT_BEAM: Beam = Beam {
    span: 10.0,
    ei: 2.2e9,
    mu: 5250.0,
    zeta: 0.022,
    x0: 20.0,
    modes: 10,
};
/// Trafikverket's dynamic amplification for road bridges (TRVFS 2011:12 eq. 8-1, the report's
/// eqs. 1-3) as a fraction: (180 + 8·(v_kmh − 10)) / (20 + L) %, with the speed `v` in m/s
/// and the determinant length `l` in m (for a continuous bridge 1.3 × the mean span). The one
/// definition: the study's table, and the bridge and Monte Carlo reports (through
/// `timbertruck trafikverket`), use it.
pub fn trafikverket_amplification(v: f64, l: f64) -> f64 {
    (180.0 + 8.0 * (v * 3.6 - 10.0)) / (20.0 + l) / 100.0
}

/// The road coordinate of the section `x_out` (distance from the start of a path of `length`
/// m that starts at road coordinate `x0`; negative: the middle): where Bridge.fmu reads
/// `w_out`, and where the master takes its static reference.
pub fn section_position(x0: f64, length: f64, x_out: f64) -> f64 {
    x0 + if x_out < 0.0 { length / 2.0 } else { x_out }
}

/// Start value of the load positions: far from the span.
pub const OFF_SPAN: f64 = -1e9;

impl BridgeFmu {
    fn n_modes(&self) -> usize {
        self.by_modes
            .as_ref()
            .map_or(self.beam.modes, |m| m.modes.len())
    }

    /// Circular frequency (rad/s) and damping ratio of mode k (0-based).
    fn mode(&self, k: usize) -> (f64, f64) {
        match &self.by_modes {
            Some(m) => (m.modes[k].omega, m.modes[k].zeta),
            None => (self.beam.omega(k + 1), self.beam.zeta),
        }
    }

    /// A modes file's path coordinate (x_m) of road coordinate x: its x_m[0] lies at x0.
    fn path_position(&self, x: f64) -> f64 {
        self.by_modes
            .as_ref()
            .map_or(x - self.beam.x0, |m| m.path_coordinate(self.beam.x0, x))
    }

    /// The path's length, m: the beam's span, or x_m[-1] − x_m[0].
    fn path_length(&self) -> f64 {
        self.by_modes
            .as_ref()
            .map_or(self.beam.span, |m| m.length())
    }

    /// Road coordinate of the section of w_out.
    fn out_position(&self) -> f64 {
        section_position(self.beam.x0, self.path_length(), self.x_out)
    }

    /// The generalised force of every mode: the beam's per unit midspan deflection
    /// (2/(μL)·Σ F sin), a modes file's Σ −φ(x_i)·F_i (its upward shapes, loads pressing down).
    fn modal_forces(&self) -> [f64; MAX_MODES] {
        let n = self.n_modes();
        match &self.by_modes {
            // Each load on the span once, its sines sin(jθ) by the recurrence
            // sin(jθ) = 2·cos θ·sin((j−1)θ) − sin((j−2)θ): one sin_cos per load instead of a sin
            // per mode (this runs at every step and every output of the effects); within 2e-14
            // of the largest force of Beam::modal_force's sines over 100 modes (its test).
            None => {
                let b = &self.beam;
                let scale = 2.0 / (b.mu * b.span);
                let mut f = [0.0; MAX_MODES];
                for (load, &x) in self.loads.iter().zip(&self.positions) {
                    let xi = x - b.x0;
                    if *load == 0.0 || !(0.0..=b.span).contains(&xi) {
                        continue;
                    }
                    let (s1, c1) = (std::f64::consts::PI * xi / b.span).sin_cos();
                    let (mut prev, mut sine) = (0.0, s1);
                    for fk in f.iter_mut().take(n) {
                        *fk += scale * load * sine;
                        (prev, sine) = (sine, 2.0 * c1 * sine - prev);
                    }
                }
                f
            }
            Some(m) => {
                let mut f = [0.0; MAX_MODES];
                for (load, &x) in self.loads.iter().zip(&self.positions) {
                    if *load == 0.0 {
                        continue;
                    }
                    if let Some(p) = m.locate(self.path_position(x)) {
                        for (k, fk) in f.iter_mut().enumerate().take(n) {
                            *fk -= load * m.shape_at(k, &p);
                        }
                    }
                }
                f
            }
        }
    }

    /// Deck displacement at road coordinate x, m, upward: Σ q_k φ_k(x) with the shapes in the
    /// unit their coordinates multiply, the beam's downward (sin), a modes file's upward (the
    /// FE frame).
    fn deck(&self, x: f64) -> f64 {
        match &self.by_modes {
            // the spline's interval found once for all modes (a binary search over x_m)
            Some(m) => m.locate(self.path_position(x)).map_or(0.0, |p| {
                (0..m.modes.len())
                    .map(|k| self.q[k] * m.shape_at(k, &p))
                    .sum()
            }),
            // the sines by the recurrence of `modal_forces` (a sine per mode and output was
            // the bridge study's largest single cost)
            None => {
                let b = &self.beam;
                let xi = x - b.x0;
                if !(0.0..=b.span).contains(&xi) {
                    return 0.0;
                }
                let (s1, c1) = (std::f64::consts::PI * xi / b.span).sin_cos();
                let (mut prev, mut sine, mut sum) = (0.0, s1, 0.0);
                for q in self.q.iter().take(self.n_modes()) {
                    sum += q * sine;
                    (prev, sine) = (sine, 2.0 * c1 * sine - prev);
                }
                -sum
            }
        }
    }

    /// The beam's effect k (0-based), if it has one.
    fn beam_effect(&self, k: usize) -> Option<BeamEffect> {
        // ξ from x_out itself: through the road coordinate it could round off the section
        // by an ulp, and a load on the section would then fall on the shear's other side
        let section = section_position(0.0, self.beam.span, self.x_out);
        beam::beam_effect(self.beam.span, section, self.sections, k)
    }

    /// Fills [`Derived`] from the parameters and the modes file.
    fn derive(&mut self) {
        let mut d = Derived::default();
        for j in 0..self.n_modes() {
            d.omega2[j] = self.mode(j).0.powi(2);
            for k in 0..MAX_EFFECTS {
                d.effects[j][k] = match &self.by_modes {
                    Some(m) => m.modes[j].effects.get(k).copied().unwrap_or(0.0),
                    None => self
                        .beam_effect(k)
                        .map_or(0.0, |e| e.modal(&self.beam, j + 1)),
                };
            }
        }
        self.derived = Arc::new(d);
    }

    /// Load effect k by the mode-acceleration method: the exact static value of the current
    /// loads plus each mode's effect times its dynamic part (its coordinate less the
    /// quasi-static one of the same loads).
    fn effect(&self, k: usize, forces: &mut Option<[f64; MAX_MODES]>) -> f64 {
        let n = self.n_modes();
        let on = |k: usize| -> bool {
            match &self.by_modes {
                Some(m) => k < m.effects.len(),
                None => self.beam_effect(k).is_some(),
            }
        };
        if !on(k) {
            return 0.0;
        }
        let f = forces.get_or_insert_with(|| self.modal_forces());
        let d = &self.derived;
        let dynamic: f64 = (0..n)
            .map(|j| d.effects[j][k] * (self.q[j] - f[j] / d.omega2[j]))
            .sum();
        match &self.by_modes {
            Some(m) => {
                let loads = self.loads.iter().zip(&self.positions);
                let stat: f64 = loads
                    .filter(|(fi, _)| **fi != 0.0)
                    .filter_map(|(fi, &x)| {
                        m.locate(self.path_position(x))
                            .map(|p| fi * m.influence_at(k, &p))
                    })
                    .sum();
                stat + dynamic
            }
            None => {
                let e = self.beam_effect(k).expect("checked");
                let stat: f64 = self
                    .loads
                    .iter()
                    .zip(&self.positions)
                    .map(|(fi, &x)| fi * e.influence(&self.beam, x))
                    .sum();
                stat + dynamic
            }
        }
    }

    /// Reads `modes_file` (relative: in the FMU's resources), or drops it when empty.
    fn load_modes(&mut self, env: &Env) -> ModelResult {
        if self.modes_file.trim().is_empty() {
            self.by_modes = None;
            if self.x_out > self.beam.span {
                return Err(Fault::refuse(format!(
                    "x_out = {} refused: beyond the beam's span L = {} m",
                    self.x_out, self.beam.span
                )));
            }
            return Ok(());
        }
        let path =
            crate::truck::road::resolve_profile_path(&self.modes_file, env.resource_dir.as_deref());
        let m = ModalBridge::read(&path)
            .map_err(|e| Fault::refuse(format!("modes_file {:?} refused: {e}", self.modes_file)))?;
        if m.modes.len() > MAX_MODES {
            return Err(Fault::refuse(format!(
                "modes_file {:?} refused: {} modes, at most {MAX_MODES}",
                self.modes_file,
                m.modes.len()
            )));
        }
        if self.x_out > m.length() {
            return Err(Fault::refuse(format!(
                "x_out = {} refused: beyond the path of modes_file ({} m long)",
                self.x_out,
                m.length()
            )));
        }
        self.by_modes = Some(Arc::new(m));
        Ok(())
    }

    fn value(&self, slot: Slot, forces: &mut Option<[f64; MAX_MODES]>) -> f64 {
        let b = &self.beam;
        let mid = b.x0 + b.span / 2.0;
        match slot {
            Slot::Load(i) => self.loads[i],
            Slot::Position(i) => self.positions[i],
            Slot::Deck(i) => self.deck(self.positions[i]),
            Slot::MidDeflection => -self.deck(b.x0 + self.path_length() / 2.0),
            Slot::OutDeflection => -self.deck(self.out_position()),
            Slot::XOut => self.x_out,
            Slot::MidMoment if self.by_modes.is_some() => 0.0,
            Slot::MidMoment => {
                let f = forces.get_or_insert_with(|| self.modal_forces());
                let dynamic: f64 = (0..b.modes)
                    .map(|k| {
                        let j = k + 1;
                        let kj = j as f64 * std::f64::consts::PI / b.span;
                        b.ei * kj * kj * (self.q[k] - f[k] / b.omega(j).powi(2)) * b.shape(j, mid)
                    })
                    .sum();
                b.static_midspan_moment(&self.loads, &self.positions) + dynamic
            }
            Slot::Span => b.span,
            Slot::Ei => b.ei,
            Slot::Mu => b.mu,
            Slot::Zeta => b.zeta,
            Slot::X0 => b.x0,
            Slot::F1 => self.mode(0).0 / (2.0 * std::f64::consts::PI),
            Slot::Q(k) => self.q[k],
            Slot::Qd(k) => self.qd[k],
            Slot::Der(k) => self.derivative(k, forces),
            Slot::Modes => self.n_modes() as f64,
            Slot::Sections => self.sections as f64,
            Slot::Effect(k) => self.effect(k, forces),
            Slot::ModesFile => 0.0,
        }
    }

    /// Derivative k of the state [q; q̇].
    fn derivative(&self, k: usize, forces: &mut Option<[f64; MAX_MODES]>) -> f64 {
        let m = k % MAX_MODES;
        if m >= self.n_modes() {
            return 0.0;
        }
        if k < MAX_MODES {
            return self.qd[m];
        }
        let f = forces.get_or_insert_with(|| self.modal_forces());
        let (w, zeta) = self.mode(m);
        f[m] - 2.0 * zeta * w * self.qd[m] - w * w * self.q[m]
    }
}

fn check(name: &str, v: f64, ok: bool, rule: &str) -> ModelResult {
    if ok {
        Ok(())
    } else {
        Err(Fault::refuse(format!("{name} = {v} refused: {rule}")))
    }
}

impl Model for BridgeFmu {
    type Snapshot = BridgeFmu;

    fn info() -> &'static ModelInfo {
        variables::info()
    }

    fn new(_env: &Env) -> Self {
        let mut b = BridgeFmu {
            beam: DEFAULT_BEAM,
            modes_file: String::new(),
            by_modes: None,
            x_out: -1.0,
            sections: 0,
            loads: [0.0; N_LOADS],
            positions: [OFF_SPAN; N_LOADS],
            q: [0.0; MAX_MODES],
            qd: [0.0; MAX_MODES],
            derived: Arc::default(),
        };
        // (outputs may be read before initialization ends: the derived values from the start)
        b.derive();
        b
    }

    /// The bridge starts at rest and unloaded (the loads come from the truck's first outputs);
    /// a modes file is read and checked here.
    fn exit_initialization(&mut self, env: &Env) -> ModelResult {
        self.load_modes(env)?;
        self.derive();
        self.q = [0.0; MAX_MODES];
        self.qd = [0.0; MAX_MODES];
        Ok(())
    }

    fn get_real(&mut self, _env: &Env, vrs: &[u32], out: &mut [f64]) -> ModelResult {
        let slots = variables::slots();
        let mut forces = None;
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self.value(slots[vr as usize], &mut forces);
        }
        Ok(())
    }

    fn set_real(&mut self, _env: &Env, vrs: &[u32], values: &[f64]) -> ModelResult {
        let slots = variables::slots();
        let table = variables::table();
        for (&vr, &v) in vrs.iter().zip(values) {
            let name = &table[vr as usize].name;
            let finite = v.is_finite();
            match slots[vr as usize] {
                Slot::Load(_) => check(
                    name,
                    v,
                    finite && v.abs() <= 1e9,
                    "a load must be finite and within ±1e9 N",
                )?,
                Slot::Position(_) | Slot::X0 => check(
                    name,
                    v,
                    finite && v.abs() <= 1e12,
                    "must be a finite road coordinate",
                )?,
                Slot::Span | Slot::Ei | Slot::Mu => {
                    check(name, v, finite && v > 0.0, "must be finite and > 0")?
                }
                Slot::Zeta => check(
                    name,
                    v,
                    finite && (0.0..=10.0).contains(&v),
                    "must lie in [0, 10]",
                )?,
                Slot::XOut => check(
                    name,
                    v,
                    finite && v.abs() <= 1e6,
                    "must be a finite distance along the path, m (negative: the middle)",
                )?,
                s => unreachable!("the layer lets only inputs and parameters be set, not {s:?}"),
            }
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            match slots[vr as usize] {
                Slot::Load(i) => self.loads[i] = v,
                Slot::Position(i) => self.positions[i] = v,
                Slot::Span => self.beam.span = v,
                Slot::Ei => self.beam.ei = v,
                Slot::Mu => self.beam.mu = v,
                Slot::Zeta => self.beam.zeta = v,
                Slot::X0 => self.beam.x0 = v,
                Slot::XOut => self.x_out = v,
                _ => unreachable!("checked above"),
            }
        }
        // A parameter (not an input) changes what is derived from it.
        if vrs
            .iter()
            .any(|&vr| !matches!(slots[vr as usize], Slot::Load(_) | Slot::Position(_)))
        {
            self.derive();
        }
        Ok(())
    }

    fn get_integer(&mut self, _env: &Env, vrs: &[u32], out: &mut [i32]) -> ModelResult {
        let slots = variables::slots();
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = match slots[vr as usize] {
                Slot::Sections => self.sections as i32,
                _ => self.n_modes() as i32,
            };
        }
        Ok(())
    }

    fn get_string(&mut self, _env: &Env, vrs: &[u32]) -> ModelResult<Vec<String>> {
        Ok(vrs.iter().map(|_| self.modes_file.clone()).collect())
    }

    fn set_string(&mut self, _env: &Env, vrs: &[u32], values: &[&str]) -> ModelResult {
        // modes_file is the only String; it is read at exitInitializationMode.
        if let Some(x) = values.iter().take(vrs.len()).next_back() {
            self.modes_file = x.to_string();
        }
        Ok(())
    }

    fn set_integer(&mut self, _env: &Env, vrs: &[u32], values: &[i32]) -> ModelResult {
        let slots = variables::slots();
        for (&vr, &v) in vrs.iter().zip(values) {
            match slots[vr as usize] {
                Slot::Sections if !(0..=MAX_EFFECTS as i32).contains(&v) => {
                    return Err(Fault::refuse(format!(
                        "sections = {v} refused: must be 0 (M, V at x_out and the reactions) to {MAX_EFFECTS}"
                    )))
                }
                Slot::Modes if !(1..=MAX_MODES as i32).contains(&v) => {
                    return Err(Fault::refuse(format!(
                        "n_modes = {v} refused: must be 1 to {MAX_MODES}"
                    )))
                }
                _ => {}
            }
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            match slots[vr as usize] {
                Slot::Sections => self.sections = v as usize,
                _ => self.beam.modes = v as usize,
            }
        }
        self.derive();
        Ok(())
    }

    /// Exact per mode for loads and positions held over the step.
    fn do_step(&mut self, _env: &Env, h: f64) -> ModelResult {
        let f = self.modal_forces();
        for k in 0..self.n_modes() {
            let (w, zeta) = self.mode(k);
            beam::step_mode(w, zeta, &mut self.q[k], &mut self.qd[k], f[k], h);
        }
        if self.q.iter().chain(&self.qd).any(|v| !v.is_finite()) {
            return Err(Fault::fail("the modal state became non-finite"));
        }
        Ok(())
    }

    fn get_continuous_states(&mut self, _env: &Env, out: &mut [f64]) -> ModelResult {
        out[..MAX_MODES].copy_from_slice(&self.q);
        out[MAX_MODES..].copy_from_slice(&self.qd);
        Ok(())
    }

    fn set_continuous_states(&mut self, _env: &Env, x: &[f64]) -> ModelResult {
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            let name = &variables::table()[Self::info().states[k] as usize].name;
            return Err(Fault::refuse(format!(
                "x[{k}] ({name}) = {} refused: continuous states must be finite",
                x[k]
            )));
        }
        self.q.copy_from_slice(&x[..MAX_MODES]);
        self.qd.copy_from_slice(&x[MAX_MODES..]);
        Ok(())
    }

    fn get_derivatives(&mut self, _env: &Env, out: &mut [f64]) -> ModelResult {
        let mut forces = None;
        for (k, o) in out.iter_mut().enumerate() {
            *o = self.derivative(k, &mut forces);
        }
        Ok(())
    }

    fn get_event_indicators(&mut self, _env: &Env, _out: &mut [f64]) -> ModelResult {
        Ok(())
    }

    fn event_update(&mut self, _env: &Env) -> ModelResult<EventInfo> {
        Ok(EventInfo::default())
    }

    fn snapshot(&self) -> BridgeFmu {
        self.clone()
    }

    /// Field by field, in place (the master restores a state at every iteration: a clone and
    /// a move would copy the 2 kB twice); the destructuring names every field, so that a new
    /// one cannot be forgotten.
    fn restore(&mut self, _env: &Env, s: &BridgeFmu) {
        let BridgeFmu {
            beam,
            modes_file,
            by_modes,
            x_out,
            sections,
            loads,
            positions,
            q,
            qd,
            derived,
        } = s;
        self.beam = *beam;
        self.modes_file.clone_from(modes_file);
        self.by_modes.clone_from(by_modes);
        self.x_out = *x_out;
        self.sections = *sections;
        self.loads = *loads;
        self.positions = *positions;
        self.q = *q;
        self.qd = *qd;
        self.derived.clone_from(derived);
    }

    /// Span, EI, μ, ζ, x0 (f64), modes (u32), then loads, positions, q, q̇ (f64 each), x_out
    /// (f64), sections (u32), then modes_file and the modes file's JSON (each a u32 length and UTF-8 bytes; the
    /// JSON empty for the beam), so that a state restores without the file.
    fn encode(s: &BridgeFmu, out: &mut Vec<u8>) {
        let b = &s.beam;
        for v in [b.span, b.ei, b.mu, b.zeta, b.x0] {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&(b.modes as u32).to_le_bytes());
        for v in s.loads.iter().chain(&s.positions).chain(&s.q).chain(&s.qd) {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out.extend_from_slice(&s.x_out.to_le_bytes());
        out.extend_from_slice(&(s.sections as u32).to_le_bytes());
        for text in [
            s.modes_file.as_str(),
            s.by_modes.as_ref().map_or("", |m| m.text.as_str()),
        ] {
            out.extend_from_slice(&(text.len() as u32).to_le_bytes());
            out.extend_from_slice(text.as_bytes());
        }
    }

    fn decode(bytes: &[u8]) -> Result<BridgeFmu, String> {
        let fixed = 5 * 8 + 4 + 8 * (2 * N_LOADS + 2 * MAX_MODES);
        if bytes.len() < fixed + 12 + 8 {
            return Err(format!(
                "the bridge's part has {} bytes, at least {} expected",
                bytes.len(),
                fixed + 20
            ));
        }
        let x_out = f64::from_le_bytes(bytes[fixed..fixed + 8].try_into().expect("8 bytes"));
        let sections =
            u32::from_le_bytes(bytes[fixed + 8..fixed + 12].try_into().expect("4 bytes")) as usize;
        if sections > MAX_EFFECTS {
            return Err(format!("invalid sections {sections}"));
        }
        let mut at = fixed + 12;
        let mut text = || -> Result<String, String> {
            let n = bytes
                .get(at..at + 4)
                .map(|b| u32::from_le_bytes(b.try_into().expect("4 bytes")) as usize)
                .ok_or("the bridge's part ends early")?;
            let t = bytes
                .get(at + 4..at + 4 + n)
                .ok_or("the bridge's part ends early")?;
            at += 4 + n;
            String::from_utf8(t.to_vec())
                .map_err(|_| "a text of the bridge's part is not UTF-8".to_string())
        };
        let (modes_file, json) = (text()?, text()?);
        if at != bytes.len() {
            return Err(format!(
                "the bridge's part has {} bytes, {at} expected",
                bytes.len()
            ));
        }
        if !x_out.is_finite() {
            return Err(format!("invalid x_out {x_out}"));
        }
        let by_modes = if json.is_empty() {
            None
        } else {
            Some(Arc::new(
                ModalBridge::parse(&json).map_err(|e| format!("the modes in the state: {e}"))?,
            ))
        };
        let f = |k: usize| f64::from_le_bytes(bytes[8 * k..8 * k + 8].try_into().expect("8 bytes"));
        let modes = u32::from_le_bytes(bytes[40..44].try_into().expect("4 bytes")) as usize;
        let g = |k: usize| {
            f64::from_le_bytes(bytes[44 + 8 * k..52 + 8 * k].try_into().expect("8 bytes"))
        };
        let beam = Beam {
            span: f(0),
            ei: f(1),
            mu: f(2),
            zeta: f(3),
            x0: f(4),
            modes,
        };
        // (negated comparisons: a NaN fails them)
        let valid = beam.span > 0.0
            && beam.ei > 0.0
            && beam.mu > 0.0
            && (0.0..=10.0).contains(&beam.zeta)
            && beam.x0.is_finite();
        if !(1..=MAX_MODES).contains(&modes) || !valid {
            return Err(format!("invalid beam {beam:?}"));
        }
        let mut s = BridgeFmu {
            beam,
            modes_file,
            by_modes,
            x_out,
            sections,
            loads: std::array::from_fn(g),
            positions: std::array::from_fn(|i| g(N_LOADS + i)),
            q: std::array::from_fn(|i| g(2 * N_LOADS + i)),
            qd: std::array::from_fn(|i| g(2 * N_LOADS + MAX_MODES + i)),
            derived: Arc::default(),
        };
        if s.loads
            .iter()
            .chain(&s.positions)
            .chain(&s.q)
            .chain(&s.qd)
            .any(|v| !v.is_finite())
        {
            return Err("a value is not finite".into());
        }
        s.derive();
        Ok(s)
    }
}

#[cfg(test)]
mod tests;
