//! The TimberTruck FMU: the truck model ([`crate::truck`]) behind the generic FMI layer's
//! [`Model`] trait. Here live what the FMU adds to the physics: the road the truck drives
//! over, the tyre contact set, exact stepping between communication points (CS), the
//! right-hand side, event indicators and time events (ME), and FMU states.
//!
//! Conventions: the state is x = [q; q̇] measured from the flat-road static equilibrium
//! (heave up, pitch nose-down positive); forces positive in compression; SI units.

pub mod snapshot;
pub mod variables;

use crate::fmi::model::{Env, EventInfo, Fault, Model, ModelInfo, ModelResult};
use crate::fmi::Interface;
use crate::truck::assembly::NQ;
use crate::truck::contact::ContactSet;
use crate::truck::drive::{self, ContactLaw, Drive, Motion, RoadInput, StepInputs};
use crate::truck::elements::coord;
use crate::truck::stats::ForceStats;
use crate::truck::{Params, Settings, Truck, Vec20, Vec4};
pub use snapshot::TruckSnapshot;
use variables::{Derived, Slot, Stat, MAX_ROAD_HEIGHT, MAX_ROAD_RATE};

/// `modelDescription.xml` of the TimberTruck FMU.
pub fn model_description_xml() -> String {
    crate::fmi::fmi2::description::model_description_xml(variables::info())
}

/// The same in FMI 3.0 (`target/fmu/fmi3/TimberTruck.fmu`).
pub fn model_description_xml3() -> String {
    crate::fmi::fmi3::description::model_description_xml(variables::info())
}

/// The truck as an FMU model.
pub struct TruckFmu {
    params: Params,
    settings: Settings,
    /// The vehicle and its road; `None` after a parameter or setting change until needed.
    built: Option<Built>,
    /// Model Exchange: the time event set for a predicted contact change.
    predicted: Option<f64>,
    /// Model Exchange: the time of the last event update.
    last_event_update: f64,
    /// The state and the axle groups whose tyres touch the road.
    motion: Motion,
    /// Before the first step: the state must be recomputed at rest for the current inputs.
    at_rest_pending: bool,
    /// Road heights added to the built-in road (inputs z1..z4), m, and in Co-Simulation their
    /// rates over the step (fmi2SetRealInputDerivatives), m/s.
    inputs: StepInputs,
    /// Model Exchange: their rates as inputs dz1..dz4, m/s.
    dz: Vec4,
    dz_warned: bool,
    scratch: drive::Scratch,
    /// Co-Simulation: a tyre left or met the road in the last step (FMI 3.0's
    /// eventHandlingNeeded in Event Mode).
    step_events: bool,
    /// The parameter stats_start, s.
    stats_start: f64,
    /// Force statistics since `stats.from` = max(stats_start, start time).
    stats: ForceStats,
    /// Co-Simulation: the contact forces at the end of the last step, as that step computed
    /// them for the statistics, and the time they hold at (s). fmi2GetReal of F1..F4 returns
    /// them instead of computing them again. Only a level step on a flat road with every tyre
    /// down keeps them (there they are `forces_now`'s formula on the same numbers, so the same
    /// bits); every call that changes an input, a parameter, the state or the time drops them.
    end_forces: Option<(f64, [f64; 4])>,
}

/// What the parameters, settings and experiment define: built when first needed.
struct Built {
    truck: Truck,
    /// The road under the axles, built for the experiment (start, stop time) it is kept with.
    road: RoadInput,
    experiment: (f64, Option<f64>),
    /// Model Exchange: the times where the road jumps or kinks under an axle group.
    time_events: Vec<f64>,
}

impl Built {
    /// The road for the experiment of `env`, and its time events in Model Exchange.
    fn road(
        params: &Params,
        settings: &Settings,
        env: &Env,
    ) -> Result<(RoadInput, Vec<f64>), String> {
        let road = RoadInput::from_settings(
            params,
            settings,
            env.start_time,
            env.stop_time,
            env.resource_dir.as_deref(),
        )?;
        let time_events = if env.interface == Interface::ModelExchange {
            road.time_events(env.stop_time.unwrap_or(env.start_time + drive::HORIZON))
        } else {
            Vec::new()
        };
        Ok((road, time_events))
    }
}

/// The vehicles built last in this process, as built (before any step): a master that runs
/// case after case with fmi2Reset, or several instances, on a few parameter sets (the Monte
/// Carlo's loads and speeds) builds each once. [`Truck::new`] is a function of the parameters
/// alone, so a copy of a kept one is what building it again would give; building costs a 29×29
/// matrix exponential and the eigenvalues, about 1 ms, a copy a few µs. A dropped instance
/// gives what its vehicle built since (modal forms, discretisations) to the kept one
/// ([`give_back`]).
/// They are dropped with the last instance (fmi2FreeInstance): a library unloaded after its
/// instances are freed holds nothing of them (Rust runs no destructors of statics).
const KEPT_TRUCKS: usize = 16;

static KEPT: std::sync::Mutex<Vec<Truck>> = std::sync::Mutex::new(Vec::new());
/// Instances of the model alive in this process.
static LIVE: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

fn built_truck(params: &Params) -> Result<Truck, crate::truck::ModelError> {
    // A poisoned lock (a panic elsewhere while it was held) only loses the cache.
    let found = KEPT
        .lock()
        .ok()
        .and_then(|v| v.iter().find(|t| t.params().same_bits(params)).cloned());
    if let Some(t) = found {
        return Ok(t);
    }
    let t = Truck::new(params.clone())?;
    if let Ok(mut v) = KEPT.lock() {
        if v.len() == KEPT_TRUCKS {
            v.remove(0);
        }
        v.push(t.clone());
    }
    Ok(t)
}

/// The kept vehicle of `truck`'s parameters takes the modal forms and discretisations `truck`
/// has built ([`Truck::adopt_built`]): the next instance or case on them starts with them.
fn give_back(truck: &Truck) {
    if let Ok(mut v) = KEPT.lock() {
        if let Some(k) = v.iter_mut().find(|t| t.params().same_bits(truck.params())) {
            k.adopt_built(truck);
        }
    }
}

/// `out[k]` ← the force of value reference `vrs[k]` (all of them F1..F4) in `f`.
#[inline]
fn put_forces(vrs: &[u32], f: &[f64; 4], out: &mut [f64]) {
    for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
        *o = f[(vr - variables::FORCES.start) as usize];
    }
}

/// How long after a predicted contact change its time event comes, s: late enough that the
/// importer's state shows the crossed event indicator (not one that is zero, which CVODE
/// would mask at the restart), early enough that the force misses nothing (≲ 1 N).
const PREDICTION_MARGIN: f64 = 1e-6;

impl TruckFmu {
    /// Builds what the parameters, settings and experiment define (the vehicle, the road),
    /// if not built yet; a new experiment rebuilds the road only.
    fn build(&mut self, env: &Env) -> Result<(), String> {
        let experiment = (env.start_time, env.stop_time);
        match &mut self.built {
            Some(b) if b.experiment == experiment => {}
            Some(b) => {
                (b.road, b.time_events) = Built::road(&self.params, &self.settings, env)?;
                b.experiment = experiment;
            }
            None => {
                self.settings.validate().map_err(|e| e.to_string())?;
                let truck = built_truck(&self.params).map_err(|e| e.to_string())?;
                let (road, time_events) = Built::road(&self.params, &self.settings, env)?;
                self.built = Some(Built {
                    truck,
                    road,
                    experiment,
                    time_events,
                });
            }
        }
        Ok(())
    }

    /// The built vehicle and road: every caller has built them first ([`Self::ready`],
    /// [`Self::settle`], or a step).
    #[inline]
    fn b(&self) -> &Built {
        self.built.as_ref().expect("callers build the model first")
    }

    #[inline]
    fn b_mut(&mut self) -> &mut Built {
        self.built.as_mut().expect("callers build the model first")
    }

    fn contact_law(&self) -> ContactLaw {
        if self.settings.tyre_liftoff {
            ContactLaw::Unilateral
        } else {
            ContactLaw::Linear
        }
    }

    #[inline]
    fn is_built(&self, env: &Env) -> bool {
        self.built
            .as_ref()
            .is_some_and(|b| b.experiment == (env.start_time, env.stop_time))
    }

    /// Builds the model if needed and, before the first step, places it at rest on the road
    /// and the current inputs.
    fn settle(&mut self, env: &Env) -> Result<(), String> {
        self.build(env)?;
        if env.before_start() && self.at_rest_pending {
            let b = self.b();
            let road0 = b.road.road(env.start_time);
            let x = b
                .truck
                .at_rest(&(road0 + self.inputs.z))
                .map_err(|e| e.to_string())?;
            let f0 = b.truck.static_forces();
            self.motion = Motion::new(x, ContactSet::ALL);
            self.at_rest_pending = false;
            self.stats = ForceStats::new(self.stats_start.max(env.start_time), f0);
            let f = self.forces_now(env);
            self.stats.restart(env.start_time, f);
        }
        Ok(())
    }

    fn ready(&mut self, env: &Env, what: &str) -> ModelResult {
        if !self.is_built(env) || self.at_rest_pending {
            self.settle(env)
                .map_err(|e| Fault::refuse(format!("{what}: {e}")))?;
        }
        Ok(())
    }

    /// The rate of the external road z: the CS ramp, or the ME inputs dz.
    #[inline]
    fn external_rate(&self, env: &Env) -> Vec4 {
        match env.interface {
            Interface::CoSimulation => self.inputs.zdot,
            Interface::ModelExchange => self.dz,
        }
    }

    /// Road heights under the axle groups now (built-in road + z) and their rates.
    fn road_now(&self, env: &Env) -> (Vec4, Vec4) {
        let rate = self.external_rate(env);
        match &self.built {
            Some(b) if !b.road.profile().is_flat() => (
                b.road.road(env.time) + self.inputs.z,
                b.road.road_rate(env.time) + rate,
            ),
            _ => (self.inputs.z, rate),
        }
    }

    fn flat_road(&self) -> bool {
        self.built
            .as_ref()
            .is_none_or(|b| b.road.profile().is_flat())
    }

    /// Contact forces now, N: zero for a tyre off the road.
    fn forces_now(&self, env: &Env) -> [f64; 4] {
        let truck = &self.b().truck;
        if self.motion.contact == ContactSet::ALL && self.flat_road() {
            return truck.contact_forces(&self.motion.x, &self.inputs.z, &self.external_rate(env));
        }
        let (u, ud) = self.road_now(env);
        drive::forces(truck, &self.motion.x, &u, &ud, self.motion.contact)
    }

    /// Model Exchange with lift-off: the next time event for the contact, from the exact
    /// solution ahead of the importer's current state (inputs held at their values and rates):
    /// just after the first contact change within [`drive::LOOKAHEAD`], or the end of that
    /// look-ahead, where it is renewed. A solver that steps over a brief crossing of an event
    /// indicator, or that integrates past it, stops there all the same; `predicted` records it
    /// so that the solver is restarted there.
    fn predict_contact_change(&mut self, env: &Env) -> ModelResult<Option<f64>> {
        let t = env.time;
        let end = env
            .stop_time
            .unwrap_or(f64::INFINITY)
            .min(t + drive::LOOKAHEAD);
        if end <= t + 1e-12 * t.abs().max(1.0) {
            // At the stop time: nothing ahead.
            self.predicted = None;
            return Ok(None);
        }
        let inputs = StepInputs {
            z: self.inputs.z,
            zdot: self.dz,
        };
        let Built { truck, road, .. } = self.built.as_mut().expect("settled");
        let mut drive = Drive {
            truck,
            road,
            law: ContactLaw::Unilateral,
        };
        let change = drive
            .next_contact_change(&self.motion, t, end - t, &inputs, &mut self.scratch)
            .map_err(|e| {
                Fault::fail(format!(
                    "predicting the next contact change from t = {t} s failed: {e}"
                ))
            })?;
        self.predicted = change.map(|tc| tc + PREDICTION_MARGIN);
        Ok(Some(self.predicted.unwrap_or(end)))
    }

    /// Model Exchange: the force statistics sampled at the current point.
    fn sample_stats(&mut self, env: &Env) {
        let f = self.forces_now(env);
        self.stats
            .sample(env.time, f, drive::flying(self.motion.contact));
    }

    /// ẋ now, in the current contact set.
    fn derivative_now(&mut self, env: &Env) -> Vec20 {
        let (u, ud) = self.road_now(env);
        let Motion { x, contact, .. } = self.motion;
        self.b_mut().truck.derivative_in_mode(&x, contact, &u, &ud)
    }

    fn value_of(
        &mut self,
        env: &Env,
        slot: Slot,
        forces: &mut Option<[f64; 4]>,
        der: &mut Option<Vec20>,
    ) -> f64 {
        if let Slot::Derivative(k) = slot {
            if der.is_none() {
                *der = Some(self.derivative_now(env));
            }
            return der.expect("just set")[k];
        }
        let truck = &self.b().truck;
        let mut f = || *forces.get_or_insert_with(|| self.forces_now(env));
        let p = &self.params;
        match slot {
            Slot::Input(i) => self.inputs.z[i],
            Slot::InputRate(i) => self.dz[i],
            Slot::Force(i) => f()[i],
            Slot::ForceTotal => f().iter().sum(),
            Slot::Position(i) => {
                p.x_start + p.Vx * (env.time - env.start_time) - p.axle_offsets()[i]
            }
            Slot::Coord(j) => self.motion.x[j],
            Slot::Velocity(j) => self.motion.x[NQ + j],
            Slot::Param(id) => p.get(id),
            Slot::Derived(k) => {
                let d = truck.derived();
                match k {
                    Derived::Mc => d.m_c,
                    Derived::Mct => d.m_ct,
                    Derived::Iy => d.Iy,
                    Derived::Iyt => d.Iyt,
                    Derived::Iyd => d.Iyd,
                }
            }
            Slot::StaticForce(i) => truck.static_forces()[i],
            Slot::IsoNodeSpacing => crate::truck::road::ISO_DX,
            Slot::ScriptStaticForce(i) => truck.script_static_forces()[i],
            Slot::NaturalFrequency(k) => truck.natural_frequencies()[k],
            Slot::EigenRe(k) => truck.eigenvalues()[k].re,
            Slot::EigenIm(k) => truck.eigenvalues()[k].im,
            Slot::Road(i) => self.road_now(env).0[i],
            Slot::StatsStart => self.stats_start,
            Slot::StatsTime => self.stats.time,
            Slot::Stat(stat, i) => {
                let s = &self.stats;
                match stat {
                    Stat::Max => s.max(i),
                    Stat::Min => s.min(i),
                    Stat::Mean => s.mean(i),
                    Stat::Std => s.std(i),
                    Stat::Dlc => s.std(i) / truck.static_forces()[i],
                    Stat::OffTime => s.off[i],
                }
            }
            Slot::Derivative(_)
            | Slot::Contact(_)
            | Slot::Int(_)
            | Slot::Liftoff
            | Slot::ProfileFile => {
                unreachable!("not a Real variable, or handled above")
            }
        }
    }

    /// fmi2GetReal beyond the kept forces: any variables, the model built on demand.
    #[inline(never)]
    fn get_real_any(&mut self, env: &Env, vrs: &[u32], out: &mut [f64]) -> ModelResult {
        if vrs.is_empty() {
            return Ok(());
        }
        // While stepping the model is built and settled; before that, build it on demand.
        self.ready(env, "the model cannot be built from the current parameters")?;
        // The common case while stepping: contact forces only.
        if vrs.iter().all(|vr| variables::FORCES.contains(vr)) {
            put_forces(vrs, &self.forces_now(env), out);
            return Ok(());
        }
        let (mut forces, mut der) = (None, None);
        let slots = variables::slots();
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self.value_of(env, slots[vr as usize], &mut forces, &mut der);
        }
        Ok(())
    }

    /// fmi2SetReal beyond road heights alone: parameters, rates, statistics start.
    #[inline(never)]
    fn set_real_any(&mut self, env: &Env, vrs: &[u32], values: &[f64]) -> ModelResult {
        let before_start = env.before_start();
        // Check everything first, so that a refused call changes nothing.
        let slots = variables::slots();
        let table = variables::table();
        for (&vr, &v) in vrs.iter().zip(values) {
            let name = &table[vr as usize].name;
            match slots[vr as usize] {
                Slot::Input(_) if !(v.abs() <= MAX_ROAD_HEIGHT) => {
                    return Err(Fault::refuse(format!("input {name} = {v} refused: must be a finite road height within ±{MAX_ROAD_HEIGHT} m")));
                }
                Slot::InputRate(_) if !(v.abs() <= MAX_ROAD_RATE) => {
                    return Err(Fault::refuse(format!("input {name} = {v} refused: must be a finite rate within ±{MAX_ROAD_RATE} m/s")));
                }
                Slot::Param(id) => id.rule().check(v).map_err(|why| {
                    Fault::refuse(format!("parameter {name} = {v} refused: {why}"))
                })?,
                Slot::StatsStart if !v.is_finite() => {
                    return Err(Fault::refuse(format!(
                        "parameter {name} = {v} refused: must be a finite time in s"
                    )))
                }
                _ => {}
            }
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            match slots[vr as usize] {
                Slot::Input(i) => {
                    self.inputs.z[i] = v;
                    self.inputs.zdot[i] = 0.0;
                    self.at_rest_pending |= before_start;
                }
                Slot::InputRate(i) => {
                    self.dz[i] = v;
                    if v != 0.0 && env.interface == Interface::CoSimulation && !self.dz_warned {
                        self.dz_warned = true;
                        env.warn(&format!(
                            "fmi2SetReal: {} = {v} is ignored in Co-Simulation (Model Exchange input); give the rate of z with fmi2SetRealInputDerivatives",
                            table[vr as usize].name
                        ));
                    }
                }
                Slot::StatsStart => {
                    self.stats_start = v;
                    self.at_rest_pending = true;
                }
                Slot::Param(id) => {
                    if self.params.get(id).to_bits() != v.to_bits() {
                        self.params.set(id, v);
                        self.built = None;
                        self.at_rest_pending = true;
                    }
                }
                s => unreachable!("the layer lets only inputs and parameters be set, not {s:?}"),
            }
        }
        Ok(())
    }

    fn settings_changed(&mut self) {
        self.built = None;
        self.at_rest_pending = true;
    }

    /// ∂unknown/∂known in the current contact set (knowns: inputs z, dz and the states).
    fn partial(
        &self,
        env: &Env,
        ss: &crate::truck::assembly::StateSpace,
        unknown: Slot,
        known: Slot,
    ) -> f64 {
        let truck = &self.b().truck;
        let on = |i: usize| drive::in_contact(self.motion.contact, i);
        let me = env.interface == Interface::ModelExchange;
        match (unknown, known) {
            (Slot::Derivative(r), Slot::Coord(j)) => ss.a[(r, j)],
            (Slot::Derivative(r), Slot::Velocity(j)) => ss.a[(r, NQ + j)],
            (Slot::Derivative(r), Slot::Input(i)) => ss.b[(r, i)],
            (Slot::Derivative(r), Slot::InputRate(i)) => ss.e[(r, i)],
            (Slot::Force(i), k) if on(i) => {
                let (kt, ct) = truck.tyre(i);
                match k {
                    Slot::Input(m) if m == i => kt,
                    Slot::InputRate(m) if m == i && me => ct,
                    Slot::Coord(j) if j == coord::AXLE[i] => -kt,
                    Slot::Velocity(j) if j == coord::AXLE[i] => -ct,
                    _ => 0.0,
                }
            }
            (Slot::ForceTotal, k) => (0..4)
                .map(|i| self.partial(env, ss, Slot::Force(i), k))
                .sum(),
            (Slot::Road(i), Slot::Input(m)) if m == i => 1.0,
            (Slot::Coord(j), Slot::Coord(m)) if j == m => 1.0,
            _ => 0.0,
        }
    }
}

impl Drop for TruckFmu {
    fn drop(&mut self) {
        if let Some(b) = &self.built {
            give_back(&b.truck);
        }
        // fmi2Reset makes the new model before it drops the old one: the count stays above 0.
        if LIVE.fetch_sub(1, std::sync::atomic::Ordering::AcqRel) == 1 {
            if let Ok(mut v) = KEPT.lock() {
                *v = Vec::new();
            }
        }
    }
}

impl Model for TruckFmu {
    type Snapshot = TruckSnapshot;

    fn info() -> &'static ModelInfo {
        variables::info()
    }

    fn new(_env: &Env) -> Self {
        LIVE.fetch_add(1, std::sync::atomic::Ordering::AcqRel);
        TruckFmu {
            params: Params::default(),
            settings: Settings::default(),
            built: None,
            predicted: None,
            last_event_update: f64::NEG_INFINITY,
            motion: Motion::new(Vec20::zeros(), ContactSet::ALL),
            at_rest_pending: true,
            inputs: StepInputs::default(),
            dz: Vec4::zeros(),
            dz_warned: false,
            scratch: drive::Scratch::default(),
            step_events: false,
            stats_start: 0.0,
            stats: ForceStats::new(0.0, [0.0; 4]),
            end_forces: None,
        }
    }

    fn setup_experiment(&mut self, env: &Env, tolerance: Option<f64>) {
        self.end_forces = None;
        if let (Some(tol), Interface::CoSimulation) = (tolerance, env.interface) {
            env.event(|| format!("tolerance {tol} ignored: Co-Simulation steps are exact"));
        }
        self.at_rest_pending = true;
    }

    fn exit_initialization(&mut self, env: &Env) -> ModelResult {
        self.end_forces = None;
        self.settle(env).map_err(Fault::refuse)?;
        let t = &self.b().truck;
        env.event(|| {
            let f = t.static_forces();
            format!(
                "initialized at t = {} s: static contact forces F1..F4 = {:.3} {:.3} {:.3} {:.3} kN (total {:.3} kN), lowest natural frequency {:.3} Hz",
                env.time,
                f[0] / 1e3,
                f[1] / 1e3,
                f[2] / 1e3,
                f[3] / 1e3,
                t.equilibrium().total_weight / 1e3,
                t.natural_frequencies()[0]
            )
        });
        Ok(())
    }

    // ----- get / set -----------------------------------------------------------------------

    #[inline]
    fn get_real(&mut self, env: &Env, vrs: &[u32], out: &mut [f64]) -> ModelResult {
        // The common case in Co-Simulation: the forces the last step ended with. Kept apart
        // from the general case, which needs a large stack frame this one does not.
        if let Some((t, f)) = self.end_forces {
            if t == env.time && vrs.iter().all(|vr| variables::FORCES.contains(vr)) {
                put_forces(vrs, &f, out);
                return Ok(());
            }
        }
        self.get_real_any(env, vrs, out)
    }

    #[inline]
    fn set_real(&mut self, env: &Env, vrs: &[u32], values: &[f64]) -> ModelResult {
        self.end_forces = None;
        // The common case while stepping: finite road heights only.
        if vrs
            .iter()
            .zip(values)
            .all(|(vr, v)| variables::INPUTS.contains(vr) && v.abs() <= MAX_ROAD_HEIGHT)
        {
            for (&vr, &v) in vrs.iter().zip(values) {
                let i = (vr - variables::INPUTS.start) as usize;
                self.inputs.z[i] = v;
                // A new value ends the extrapolation of the old one.
                self.inputs.zdot[i] = 0.0;
            }
            self.at_rest_pending |= env.before_start();
            return Ok(());
        }
        self.set_real_any(env, vrs, values)
    }

    fn get_integer(&mut self, _env: &Env, vrs: &[u32], out: &mut [i32]) -> ModelResult {
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            if let Slot::Int(k) = variables::slots()[vr as usize] {
                *o = *k.of(&mut self.settings);
            }
        }
        Ok(())
    }

    fn set_integer(&mut self, _env: &Env, vrs: &[u32], values: &[i32]) -> ModelResult {
        self.end_forces = None;
        let k_of = |vr: u32| match variables::slots()[vr as usize] {
            Slot::Int(k) => k,
            s => unreachable!("Integer variable in slot {s:?}"),
        };
        for (&vr, &x) in vrs.iter().zip(values) {
            Settings::check_int(k_of(vr).name(), x).map_err(|e| {
                Fault::refuse(format!("parameter {} = {x} refused: {}", e.name, e.reason))
            })?;
        }
        for (&vr, &x) in vrs.iter().zip(values) {
            *k_of(vr).of(&mut self.settings) = x;
        }
        if !vrs.is_empty() {
            self.settings_changed();
        }
        Ok(())
    }

    fn get_boolean(&mut self, env: &Env, vrs: &[u32], out: &mut [bool]) -> ModelResult {
        let slots = variables::slots();
        if vrs
            .iter()
            .any(|&vr| matches!(slots[vr as usize], Slot::Contact(_)))
        {
            self.ready(env, "the model cannot be built from the current parameters")?;
        }
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = match slots[vr as usize] {
                Slot::Contact(i) => drive::in_contact(self.motion.contact, i),
                _ => self.settings.tyre_liftoff,
            };
        }
        Ok(())
    }

    fn set_boolean(&mut self, _env: &Env, vrs: &[u32], values: &[bool]) -> ModelResult {
        self.end_forces = None;
        // tyre_liftoff is the only settable Boolean.
        if let Some(&x) = values.iter().take(vrs.len()).next_back() {
            self.settings.tyre_liftoff = x;
            self.settings_changed();
        }
        Ok(())
    }

    fn get_string(&mut self, _env: &Env, vrs: &[u32]) -> ModelResult<Vec<String>> {
        Ok(vrs
            .iter()
            .map(|_| self.settings.profile_file.clone())
            .collect())
    }

    fn set_string(&mut self, _env: &Env, vrs: &[u32], values: &[&str]) -> ModelResult {
        self.end_forces = None;
        // profile_file is the only String.
        if let Some(x) = values.iter().take(vrs.len()).next_back() {
            self.settings.profile_file = x.to_string();
            self.settings_changed();
        }
        Ok(())
    }

    // ----- Co-Simulation -------------------------------------------------------------------

    fn do_step(&mut self, env: &Env, h: f64) -> ModelResult {
        let t = env.time;
        if !self.is_built(env) {
            self.build(env)
                .map_err(|e| Fault::fail(format!("the model cannot be built: {e}")))?;
        }
        self.end_forces = None;
        let law = self.contact_law();
        let Built { truck, road, .. } = self.built.as_mut().expect("built above");
        let flat = road.profile().is_flat();
        let level = Drive { truck, road, law }
            .step(
                &mut self.motion,
                t,
                h,
                &self.inputs,
                &mut self.scratch,
                &mut self.stats,
            )
            .map_err(|e| Fault::fail(format!("step from t = {t} s failed: {e}")))?;
        for ev in &self.scratch.events {
            env.event(|| {
                format!(
                    "t = {:.6} s: axle group {} {}",
                    ev.time,
                    ev.axle + 1,
                    if ev.lands { "lands" } else { "leaves the road" }
                )
            });
        }
        self.step_events = !self.scratch.events.is_empty();
        self.inputs.advance(h);
        if let (Some(f), true) = (level, flat) {
            // The time the layer sets after this step: t + h, computed the same way.
            self.end_forces = Some((t + h, f));
        }
        Ok(())
    }

    fn step_had_events(&self) -> bool {
        self.step_events
    }

    fn set_input_derivatives(
        &mut self,
        _env: &Env,
        vrs: &[u32],
        _orders: &[i32],
        values: &[f64],
    ) -> ModelResult {
        self.end_forces = None;
        let slots = variables::slots();
        for (&vr, &v) in vrs.iter().zip(values) {
            let name = &variables::table()[vr as usize].name;
            if !matches!(slots[vr as usize], Slot::Input(_)) {
                return Err(Fault::refuse(format!(
                    "{name} takes no input derivatives: they are for the road heights z1..z4"
                )));
            }
            if !(v.abs() <= MAX_ROAD_RATE) {
                return Err(Fault::refuse(format!("derivative of {name} = {v} refused: must be finite and within ±{MAX_ROAD_RATE} m/s")));
            }
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            if let Slot::Input(i) = slots[vr as usize] {
                self.inputs.zdot[i] = v;
            }
        }
        Ok(())
    }

    fn get_output_derivatives(
        &mut self,
        env: &Env,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> ModelResult {
        self.ready(env, "the model cannot be built")?;
        let (u, ud) = self.road_now(env);
        let Motion { x, contact, .. } = self.motion;
        let vx = self.params.Vx;
        let truck = &mut self.b_mut().truck;
        for ((&vr, &order), o) in vrs.iter().zip(orders).zip(out.iter_mut()) {
            let order = order as u32;
            let mut fd = || {
                let d = truck.force_derivatives_in_mode(&x, contact, &u, &ud, order);
                std::array::from_fn::<f64, 4, _>(|i| {
                    if drive::in_contact(contact, i) {
                        d[i]
                    } else {
                        0.0
                    }
                })
            };
            *o = match variables::slots()[vr as usize] {
                Slot::Force(i) => fd()[i],
                Slot::ForceTotal => fd().iter().sum(),
                Slot::Road(i) => {
                    if order == 1 {
                        ud[i]
                    } else {
                        0.0
                    }
                }
                Slot::Contact(_) => 0.0,
                Slot::Position(_) => {
                    if order == 1 {
                        vx
                    } else {
                        0.0
                    }
                }
                Slot::Coord(j) => {
                    if order == 1 {
                        x[NQ + j]
                    } else {
                        truck.derivative_in_mode(&x, contact, &u, &ud)[NQ + j]
                    }
                }
                s => unreachable!("output in slot {s:?}"),
            };
        }
        Ok(())
    }

    // ----- Model Exchange ------------------------------------------------------------------

    fn get_continuous_states(&mut self, env: &Env, out: &mut [f64]) -> ModelResult {
        self.ready(env, "the model cannot be built")?;
        out.copy_from_slice(self.motion.x.as_slice());
        Ok(())
    }

    fn set_continuous_states(&mut self, _env: &Env, x: &[f64]) -> ModelResult {
        self.end_forces = None;
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            let name = &variables::table()[Self::info().states[k] as usize].name;
            return Err(Fault::refuse(format!(
                "x[{k}] ({name}) = {} refused: continuous states must be finite",
                x[k]
            )));
        }
        self.motion.x.as_mut_slice().copy_from_slice(x);
        Ok(())
    }

    fn get_derivatives(&mut self, env: &Env, out: &mut [f64]) -> ModelResult {
        self.ready(env, "the model cannot be built")?;
        let d = self.derivative_now(env);
        out.copy_from_slice(d.as_slice());
        Ok(())
    }

    /// Per tyre: in contact, its force over the static force (lift-off when it turns
    /// negative); in flight, the smaller of its compression and its would-be force (landing
    /// when both turn positive). Constant 1 with the linear tyre.
    fn get_event_indicators(&mut self, env: &Env, out: &mut [f64]) -> ModelResult {
        if !self.settings.tyre_liftoff {
            out.fill(1.0);
            return Ok(());
        }
        self.ready(env, "the model cannot be built")?;
        let (u, ud) = self.road_now(env);
        let truck = &self.b().truck;
        let f0 = truck.static_forces();
        for (i, o) in out.iter_mut().enumerate() {
            let (k, _) = truck.tyre(i);
            *o = drive::event_value(
                truck,
                &self.motion.x,
                &u,
                &ud,
                i,
                drive::in_contact(self.motion.contact, i),
                k,
            ) / f0[i];
        }
        Ok(())
    }

    fn event_update(&mut self, env: &Env) -> ModelResult<EventInfo> {
        self.end_forces = None;
        self.ready(env, "the model cannot be built")?;
        let eps = 1e-12 * env.time.abs().max(1.0);
        let contact_before = self.motion.contact;
        if self.settings.tyre_liftoff {
            let (u, ud) = self.road_now(env);
            let truck = &self.built.as_ref().expect("settled").truck;
            for i in 0..4 {
                let on = drive::in_contact(self.motion.contact, i);
                let (k, _) = truck.tyre(i);
                let e = drive::event_value(truck, &self.motion.x, &u, &ud, i, on, k);
                if (on && e < 0.0) || (!on && e > 0.0) {
                    self.motion.contact = self.motion.contact.toggled(ContactSet::only(i));
                    env.event(|| {
                        format!(
                            "t = {:.6} s: axle group {} {}",
                            env.time,
                            i + 1,
                            if on { "leaves the road" } else { "lands" }
                        )
                    });
                }
            }
        }
        self.sample_stats(env);
        // An event passed since the last event update counts too: an importer may handle a time
        // event a little late (fmusim takes an output point within 1e-5·t after it instead).
        let since = self.last_event_update.min(env.time - eps);
        let at = |te: f64| te > since && te <= env.time + eps;
        // A restart is due where the right-hand side changes abruptly: at a road kink or jump, a
        // contact change, and where one was predicted (see `predict_contact_change`).
        let time_events = &self.b().time_events;
        let restart = time_events.iter().any(|&te| at(te))
            || self.motion.contact != contact_before
            || self.predicted.is_some_and(at);
        let mut next = time_events.iter().copied().find(|&te| te > env.time + eps);
        if self.settings.tyre_liftoff {
            if let Some(te) = self.predict_contact_change(env)? {
                next = Some(next.map_or(te, |n| n.min(te)));
            }
        }
        self.last_event_update = env.time;
        Ok(EventInfo {
            next_event_time: next,
            values_changed: restart,
            ..EventInfo::default()
        })
    }

    /// Model Exchange samples the force statistics at the importer's accepted steps and events.
    fn completed_integrator_step(&mut self, env: &Env) {
        if self.is_built(env) && !self.at_rest_pending {
            self.sample_stats(env);
        }
    }

    // ----- both ----------------------------------------------------------------------------

    fn directional_derivative(
        &mut self,
        env: &Env,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> ModelResult {
        self.ready(env, "the model cannot be built")?;
        let contact = self.motion.contact;
        let ss = self.b_mut().truck.mode_state_space(contact).0.clone();
        let slots = variables::slots();
        for (&u, o) in unknowns.iter().zip(out.iter_mut()) {
            *o = knowns
                .iter()
                .zip(seed)
                .map(|(&k, &s)| s * self.partial(env, &ss, slots[u as usize], slots[k as usize]))
                .sum();
        }
        Ok(())
    }

    fn snapshot(&self) -> TruckSnapshot {
        TruckSnapshot {
            params: self.params.clone(),
            settings: self.settings.clone(),
            contact: self.motion.contact,
            x: self.motion.x.into(),
            carry: self.motion.carry,
            z: self.inputs.z.into(),
            zdot: self.inputs.zdot.into(),
            dz: self.dz.into(),
            stats_start: self.stats_start,
            stats: self.stats.clone(),
        }
    }

    fn restore(&mut self, env: &Env, s: &TruckSnapshot) {
        self.end_forces = None;
        if self
            .built
            .as_ref()
            .is_some_and(|b| *b.truck.params() != s.params)
            || self.settings != s.settings
        {
            self.built = None;
        }
        self.params = s.params.clone();
        self.settings = s.settings.clone();
        self.motion = Motion {
            x: Vec20::from(s.x),
            contact: s.contact,
            carry: s.carry,
        };
        self.inputs.z = Vec4::from(s.z);
        self.inputs.zdot = Vec4::from(s.zdot);
        self.dz = Vec4::from(s.dz);
        self.stats_start = s.stats_start;
        self.stats = s.stats.clone();
        // Model Exchange: the event bookkeeping starts afresh (a rewind may revisit events).
        self.predicted = None;
        self.last_event_update = f64::NEG_INFINITY;
        // A state taken before initialization holds no settled vehicle yet.
        self.at_rest_pending = env.before_start();
    }

    fn encode(s: &TruckSnapshot, out: &mut Vec<u8>) {
        snapshot::encode(s, out)
    }

    fn decode(bytes: &[u8]) -> Result<TruckSnapshot, String> {
        snapshot::decode(bytes)
    }
}

#[cfg(test)]
mod tests;
