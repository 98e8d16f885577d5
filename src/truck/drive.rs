//! Driving along a road: [`RoadInput`], the road under each axle group as a function of time
//! (the state space's input u(t)); [`Drive::step`], sub-stepping so that the result does not depend
//! on the communication step, under a [`ContactLaw`]: the report's linear tyre, or unilateral
//! contact with located lift-off and landing events.

use super::assembly::{Vec20, Vec4};
use super::contact::ContactSet;
use super::modal_step::Modal;
use super::params::{Params, Settings};
use super::road::{self, Profile, RoadKind};
use super::stats::ForceStats;
use super::vehicle::Truck;
use super::ModelError;

/// Spacing along the road of the nodes between which the built-in road is interpolated
/// linearly in time, m. 5 mm: the half-sine bump's chord error is 0.1 % of its height.
pub const ROAD_DX: f64 = 0.005;
/// Node spacing on an ISO 8608 road: its own grid spacing (`road::ISO_DX`, 20 mm), on which it
/// is generated and linear between; finer nodes would resolve only that interpolation. (The
/// nodes follow the vehicle: axle group i's lie at x_start − s_i + k·20 mm, the road's grid at
/// j·20 mm.)
pub const ISO_NODE_DX: f64 = super::road::ISO_DX;
/// Longest internal step, s: a contact event shorter than this could be stepped over, and the
/// force statistics sample at least this often.
pub const EVENT_DT: f64 = 1e-3;
/// A communication step with more whole node intervals than this and a fraction walks the
/// whole intervals on kept exponentials and only the fractions in modal coordinates (each
/// switch costs a change of coordinates, about two matrix–vector products).
const SWITCH_ABOVE: usize = 8;
/// How closely a contact event is located in time, s.
pub const EVENT_RESOLUTION: f64 = 1e-13;
/// Most contact events within one internal step before the step is refused (chattering).
const MAX_EVENTS: usize = 64;

/// How a tyre meets the road.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ContactLaw {
    /// The report's linear tyre: the contact force may turn tensile.
    Linear,
    /// Unilateral contact: a tyre leaves the road when its force would turn tensile.
    Unilateral,
}

/// The road heights under the four axle groups as functions of time: the profile (seen over
/// the contact length), the forward motion and the axle offsets.
#[derive(Clone, Debug)]
pub struct RoadInput {
    profile: Profile,
    /// Tyre contact length for enveloping, m (0: point contact).
    pub contact_length: f64,
    /// Forward speed, m/s.
    vx: f64,
    /// Road coordinate of the vehicle front at `t0`, m.
    pub x_start: f64,
    pub t0: f64,
    /// Axle group offsets behind the vehicle front, m.
    pub offsets: [f64; 4],
    /// Spacing of the road nodes, m ([`ROAD_DX`], or [`ISO_NODE_DX`] on an ISO road).
    node_dx: f64,
    /// The time between road nodes, s, if the road varies under the vehicle (`node_dx / vx`):
    /// found once, as every step asks for it several times (a division each time was 50
    /// instructions of an ISO road's step). Hence the private profile, speed and spacing.
    dt: Option<f64>,
    /// The last road nodes evaluated.
    memo: NodeMemo,
}

/// The heights at the last two road nodes evaluated, by node index: a step's internal
/// boundaries, the interpolation at its ends and the outputs after it ask for the same nodes
/// (an ISO road's height is four table look-ups). A cache of a pure function: what it returns
/// is what it would compute.
#[derive(Clone, Debug)]
struct NodeMemo {
    /// Node indices (NaN: empty), apart from the heights so that a look-up that misses reads
    /// two numbers and copies nothing.
    k: [std::cell::Cell<f64>; 2],
    v: [std::cell::Cell<Vec4>; 2],
    /// The entry the next miss replaces (the older one).
    next: std::cell::Cell<usize>,
    /// The last time the road was asked for between nodes, and the heights there: a step ends
    /// there, the next one starts there and fmi2GetReal's forces read it (NaN: none).
    t: std::cell::Cell<f64>,
    at_t: std::cell::Cell<Vec4>,
    /// The nodes around `t` (heights at the later one minus the earlier one): the road's rate
    /// there, which fmi2GetReal's forces read after every step, is this over the interval.
    rise_t: std::cell::Cell<Vec4>,
}

impl Default for NodeMemo {
    fn default() -> Self {
        NodeMemo {
            k: [
                std::cell::Cell::new(f64::NAN),
                std::cell::Cell::new(f64::NAN),
            ],
            v: Default::default(),
            next: std::cell::Cell::new(0),
            t: std::cell::Cell::new(f64::NAN),
            at_t: Default::default(),
            rise_t: Default::default(),
        }
    }
}

/// A contact change found while stepping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactEvent {
    pub time: f64,
    pub axle: usize,
    pub lands: bool,
}

/// Without a stop time, an ISO 8608 road is built and the time events of Model Exchange are
/// found this far ahead, s (10 minutes; beyond it the road keeps its last height).
pub const HORIZON: f64 = 600.0;

impl RoadInput {
    /// The road of the parameters and settings, for an experiment from `start_time` (to
    /// `stop_time`, if given); `resource_dir`: where a profile file's name is looked up.
    pub fn from_settings(
        p: &Params,
        st: &Settings,
        start_time: f64,
        stop_time: Option<f64>,
        resource_dir: Option<&std::path::Path>,
    ) -> Result<RoadInput, String> {
        let kind = RoadKind::from_code(st.road_profile)
            .ok_or_else(|| format!("road_profile = {} is not a road", st.road_profile))?;
        let profile = match kind {
            RoadKind::Flat => Profile::Flat,
            RoadKind::Bump => Profile::Bump {
                x: p.bump_x,
                width: p.bump_width,
                height: p.bump_height,
            },
            RoadKind::Step => Profile::Step {
                x: p.step_x,
                height: p.step_height,
            },
            RoadKind::Plank => Profile::Plank {
                x: p.plank_x,
                width: p.plank_width,
                height: p.plank_height,
            },
            RoadKind::Sine => Profile::Sine {
                wavelength: p.sine_wavelength,
                amplitude: p.sine_amplitude,
            },
            // The class, the seed and the road coordinate alone define it (nothing of the run);
            // it is built over the run: from behind the last axle to ahead of the front at the
            // stop time (HORIZON without one).
            RoadKind::Iso8608 => {
                let duration = stop_time
                    .map(|s| s - start_time)
                    .unwrap_or(HORIZON)
                    .max(0.0);
                let from = p.x_start - p.s4 - p.contact_length - 1.0;
                let to = p.x_start + p.Vx * duration + p.contact_length + 1.0;
                Profile::Iso(road::iso8608(
                    st.iso_class as u32,
                    st.road_seed as u32 as u64,
                    from,
                    to,
                )?)
            }
            RoadKind::File => {
                let path = road::resolve_profile_path(&st.profile_file, resource_dir);
                Profile::Table(road::read_profile_file(&path).map_err(|e| e.to_string())?)
            }
        };
        Ok(RoadInput::new(
            profile,
            p.contact_length,
            p.Vx,
            (p.x_start, start_time),
            p.axle_offsets(),
            if kind == RoadKind::Iso8608 {
                ISO_NODE_DX
            } else {
                ROAD_DX
            },
        ))
    }

    /// The road `profile` under axle groups `offsets` (m behind the vehicle front) at speed
    /// `vx` (m/s), the front at road coordinate `x_start` (m) at time `t0` (s), with tyres of
    /// contact length `contact_length` (m) and road nodes `node_dx` (m) apart.
    pub fn new(
        profile: Profile,
        contact_length: f64,
        vx: f64,
        (x_start, t0): (f64, f64),
        offsets: [f64; 4],
        node_dx: f64,
    ) -> RoadInput {
        let dt = (!profile.is_flat() && vx > 0.0).then(|| node_dx / vx);
        RoadInput {
            profile,
            contact_length,
            vx,
            x_start,
            t0,
            offsets,
            node_dx,
            dt,
            memo: NodeMemo::default(),
        }
    }

    /// The road's profile.
    pub fn profile(&self) -> &Profile {
        &self.profile
    }

    /// Road coordinate of axle group i at time t, m.
    pub fn position(&self, t: f64, i: usize) -> f64 {
        self.x_start + self.vx * (t - self.t0) - self.offsets[i]
    }

    /// Time between road nodes, if the road varies under the vehicle.
    #[inline]
    fn node_dt(&self) -> Option<f64> {
        self.dt
    }

    fn road_exact(&self, t: f64) -> Vec4 {
        let x = std::array::from_fn(|i| self.position(t, i));
        Vec4::from(self.profile.seen4(x, self.contact_length))
    }

    /// The built-in road under each axle group at time t, m: exact at the nodes
    /// `t0 + k·node_dx/vx`, linear between them. The same function of time whatever the
    /// communication steps are.
    pub fn road(&self, t: f64) -> Vec4 {
        match self.node_dt() {
            None => self.road_exact(t),
            Some(dt) => {
                if self.memo.t.get() == t {
                    return self.memo.at_t.get();
                }
                let k = ((t - self.t0) / dt).floor();
                let (ta, tb) = (self.node_time(k, dt), self.node_time(k + 1.0, dt));
                // At a node (every internal step boundary on a road) one evaluation is enough.
                if t == ta {
                    return self.node(k, dt);
                }
                if t == tb {
                    return self.node(k + 1.0, dt);
                }
                let s = ((t - ta) / dt).clamp(0.0, 1.0);
                let (ra, rb) = (self.node(k, dt), self.node(k + 1.0, dt));
                let r = ra + (rb - ra) * s;
                self.memo.t.set(t);
                self.memo.at_t.set(r);
                self.memo.rise_t.set(rb - ra);
                r
            }
        }
    }

    /// The time of node k, s: the one formula of every node time, so that a node's time has
    /// the same bits wherever it is asked for.
    #[inline]
    fn node_time(&self, k: f64, dt: f64) -> f64 {
        self.t0 + k * dt
    }

    /// The road under each axle group at node k (time `t0 + k·dt`), m, without the memo.
    #[inline]
    fn node_exact(&self, k: f64, dt: f64) -> Vec4 {
        self.road_exact(self.node_time(k, dt))
    }

    /// The road under each axle group at node k (time `t0 + k·dt`), m.
    #[inline]
    fn node(&self, k: f64, dt: f64) -> Vec4 {
        let m = &self.memo;
        for e in 0..2 {
            if m.k[e].get() == k {
                return m.v[e].get();
            }
        }
        let v = self.node_exact(k, dt);
        let e = m.next.get();
        m.k[e].set(k);
        m.v[e].set(v);
        m.next.set(1 - e);
        v
    }

    /// The input u of a walk at internal step boundary `tau`: the road there (at road node
    /// `node` from its index, the same bits as `road` at the node's time; NaN: not a node),
    /// through the memo if `memo`, plus the heights z and their rates from `t`. Always inlined: a
    /// long step calls it once per node interval, and as a call it cost 40 instructions there.
    #[inline(always)]
    fn input_at(&self, tau: f64, node: f64, memo: bool, t: f64, inputs: &StepInputs) -> Vec4 {
        let road = match self.node_dt() {
            Some(d) if !node.is_nan() => {
                if memo {
                    self.node(node, d)
                } else {
                    self.node_exact(node, d)
                }
            }
            _ => self.road(tau),
        };
        road + inputs.z + inputs.zdot * (tau - t)
    }

    /// Rate of [`RoadInput::road`] at time t (the slope of the segment that starts at or before t), m/s.
    pub fn road_rate(&self, t: f64) -> Vec4 {
        match self.node_dt() {
            None => Vec4::zeros(),
            Some(dt) => {
                // Between the nodes `road` last interpolated between (a step's end): their
                // difference as it kept it, the same numbers.
                if self.memo.t.get() == t {
                    return self.memo.rise_t.get() / dt;
                }
                let k = ((t - self.t0) / dt).floor();
                (self.node(k + 1.0, dt) - self.node(k, dt)) / dt
            }
        }
    }

    /// Times in [t0, until] at which the road under some axle group jumps or kinks (a step,
    /// plank edges, the ends of a bump): the two road nodes around each such point, so that a
    /// Model Exchange solver stops there instead of integrating across it. Sorted, distinct.
    pub fn time_events(&self, until: f64) -> Vec<f64> {
        let Some(dt) = self.node_dt() else {
            return Vec::new();
        };
        let half = 0.5 * self.contact_length;
        let mut out = Vec::new();
        for b in self.profile.breakpoints() {
            // An enveloping tyre sees a breakpoint from half a contact length ahead to behind.
            let seen: &[f64] = if half > 0.0 {
                &[b - half, b + half]
            } else {
                &[b]
            };
            for &xb in seen {
                for &s in &self.offsets {
                    // The node interval that holds the breakpoint; a breakpoint on a node (to
                    // rounding: the road's own node times and positions round differently) may
                    // have its jump in the interval on either side, so both are taken.
                    let k = (xb - self.x_start + s) / self.vx / dt;
                    let (lo, hi) = ((k - 1e-6).floor(), (k + 1e-6).ceil());
                    let mut j = lo;
                    while j <= hi {
                        let te = self.node_time(j, dt);
                        if te > self.t0 && te <= until {
                            out.push(te);
                        }
                        j += 1.0;
                    }
                }
            }
        }
        out.sort_by(f64::total_cmp);
        out.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * dt);
        out
    }

    /// The internal step boundaries of [t, t + h]. Where the road under some axle group is not
    /// straight within the step: the road nodes, except those where the road under every axle
    /// group is straight on both sides (no kink there, so a step across the node follows the
    /// same input), kept at most [`EVENT_DT`] apart. Where it is straight under all of them
    /// throughout (a flat road; a bump road away from the bump): equal steps of at most
    /// [`EVENT_DT`]. Returns whether the boundaries are road nodes; `nodes[k]` is boundary k's
    /// node index where it is one (NaN for the ends and the equal parts), so that the walk
    /// takes its heights without finding the node again.
    fn boundaries(&self, t: f64, h: f64, out: &mut Vec<f64>, nodes: &mut Vec<f64>) -> bool {
        out.clear();
        nodes.clear();
        out.push(t);
        nodes.push(f64::NAN);
        let end = t + h;
        let mut on_nodes = false;
        if let Some(dt) = self.node_dt() {
            let first = ((t - self.t0) / dt).floor() + 1.0;
            if self.profile.nowhere_straight() {
                // Every node within the step is kinked: all of them, as the general loop would
                // find them (without asking each one; on an ISO road that was 150 instructions
                // of a 1 ms step).
                let mut k = first;
                loop {
                    let tk = self.node_time(k, dt);
                    if tk >= end - 1e-12 * dt {
                        break;
                    }
                    if tk > t + 1e-12 * dt {
                        out.push(tk);
                        nodes.push(k);
                        on_nodes = true;
                    }
                    k += 1.0;
                }
            } else {
                let mut k = first;
                let mut last = t;
                loop {
                    let tk = self.node_time(k, dt);
                    // Skip nodes within rounding of an end point (no sliver steps).
                    if tk >= end - 1e-12 * dt {
                        break;
                    }
                    if tk > t + 1e-12 * dt
                        && (self.kinked(tk)
                            || (on_nodes && (tk + dt).min(end) - last > EVENT_DT * (1.0 + 1e-9)))
                    {
                        if !on_nodes {
                            // The first kink: from here on the step follows the nodes; start again
                            // from the step's beginning so that the nodes before it keep the
                            // internal steps within EVENT_DT.
                            on_nodes = true;
                            out.truncate(1);
                            nodes.truncate(1);
                            last = t;
                            k = first;
                            continue;
                        }
                        out.push(tk);
                        nodes.push(k);
                        last = tk;
                    }
                    k += 1.0;
                }
            }
        }
        if !on_nodes && h > EVENT_DT {
            let n = (h / EVENT_DT).ceil();
            for k in 1..n as usize {
                out.push(t + h * k as f64 / n);
                nodes.push(f64::NAN);
            }
        }
        out.push(end);
        nodes.push(f64::NAN);
        on_nodes
    }

    /// Whether the road varies under the vehicle and [t, t + h] holds no road node (beyond
    /// rounding of its ends, as [`RoadInput::boundaries`] skips them): then the input is one
    /// ramp over the step.
    fn no_node_within(&self, t: f64, h: f64) -> bool {
        let Some(dt) = self.node_dt() else {
            return false;
        };
        // Longer than a node interval (beyond the rounding of node times): a node inside.
        if h > dt * (1.0 + 1e-9) {
            return false;
        }
        let end = t + h;
        let mut k = ((t - self.t0) / dt).floor() + 1.0;
        loop {
            let tk = self.node_time(k, dt);
            if tk >= end - 1e-12 * dt {
                return true;
            }
            if tk > t + 1e-12 * dt {
                return false;
            }
            k += 1.0;
        }
    }

    /// The road heights under the four axle groups if each is level over [t, t + h] and one
    /// node interval either side: then the step is that of a flat road raised by them.
    pub fn level_over(&self, t: f64, h: f64) -> Option<Vec4> {
        let mut out = Vec4::zeros();
        if self.node_dt().is_none() {
            // No road to follow (flat, or standing still): the heights at t hold.
            return Some(if self.profile.is_flat() {
                out
            } else {
                self.road(t)
            });
        }
        for i in 0..4 {
            let (a, b) = (self.position(t, i), self.position(t + h, i));
            out[i] = self.profile.level(
                a.min(b) - self.node_dx,
                a.max(b) + self.node_dx,
                self.contact_length,
            )?;
        }
        Some(out)
    }

    /// Whether the input may kink at node time `tk`: the road under some axle group is not
    /// straight over the node intervals on both sides.
    #[inline]
    fn kinked(&self, tk: f64) -> bool {
        (0..4).any(|i| {
            let x = self.position(tk, i);
            !self
                .profile
                .straight(x - self.node_dx, x + self.node_dx, self.contact_length)
        })
    }
}

/// The tyre stiffnesses of the four axle groups, N/m (what [`event_value`] scales by).
fn tyre_stiffness(truck: &Truck) -> [f64; 4] {
    let p = truck.params();
    [p.Cwf, p.Cwr, p.Cwtf, p.Cwtr]
}

/// Event function of tyre i: in contact, the contact force (lift-off when it turns negative);
/// off the road, the smaller of k·compression and the force it would carry (landing when both
/// are positive).
pub fn event_value(
    truck: &Truck,
    x: &Vec20,
    u: &Vec4,
    udot: &Vec4,
    i: usize,
    in_contact: bool,
    k: f64,
) -> f64 {
    let f = truck.contact_force(x, u, udot, i);
    if in_contact {
        f
    } else {
        (k * truck.compression(x, u, i)).min(f)
    }
}

/// The tyres whose event function has changed sign in `mask`: on the road with a tensile force
/// (lift-off), or off it with the road above the tyre (landing).
fn triggered(
    truck: &Truck,
    x: &Vec20,
    u: &Vec4,
    udot: &Vec4,
    mask: ContactSet,
    k: &[f64; 4],
) -> ContactSet {
    let mut hit = ContactSet::NONE;
    for i in 0..4 {
        let on = mask.contains(i);
        let e = event_value(truck, x, u, udot, i, on, k[i]);
        if (on && e < 0.0) || (!on && e > 0.0) {
            hit = hit.union(ContactSet::only(i));
        }
    }
    hit
}

/// Scratch space of a step, kept by its caller so that a step allocates nothing: the internal
/// step boundaries, the states within the step, and the contact events the step met.
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    boundaries: Vec<f64>,
    /// Each boundary's road node index, NaN where it is none.
    nodes: Vec<f64>,
    walk: Box<Walk>,
    /// The contact events of the last step (or prediction), in time order.
    pub events: Vec<ContactEvent>,
}

/// The inputs of a communication step: the heights added to the built-in road at the step's
/// start, m, and their rates over the step, m/s. Axle group i drives over
/// `road_i(τ) + z_i + ż_i·(τ − t)`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StepInputs {
    pub z: Vec4,
    pub zdot: Vec4,
}

impl StepInputs {
    /// The heights at the end of a step of `h`: extrapolated by their rates.
    #[inline]
    pub fn advance(&mut self, h: f64) {
        if self.zdot != Vec4::zeros() {
            self.z += self.zdot * h;
        }
    }
}

/// What a step advances: the state x = [q; q̇] from the flat-road static equilibrium, the
/// axle groups whose tyres touch the road, and the state at the last road node of a step that
/// ended between two nodes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion {
    pub x: Vec20,
    pub contact: ContactSet,
    pub carry: NodeCarry,
}

impl Motion {
    /// At state x in contact mode `contact`, with nothing carried.
    pub fn new(x: Vec20, contact: ContactSet) -> Self {
        Motion {
            x,
            contact,
            carry: NodeCarry::NONE,
        }
    }
}

/// The modal state at the last road node a walked step crossed, when the step ended a fraction
/// of a node interval past it with every tyre down. The next step, if it continues this one
/// (from its end, with the same state, the same heights z and no rates), starts from here:
/// its first internal step is then a whole node interval, whose coefficients are kept, instead
/// of a fraction of one of its own, and the state need not be changed into modal coordinates.
/// The same trajectory to rounding. Part of the FMU state, so that a step redone from a saved
/// state gives the same bits. Kept in place (a step refills it), as it is 0.7 kB.
#[derive(Clone, Copy, Debug)]
pub struct NodeCarry {
    /// Whether it holds a node state; the rest is meaningless when it does not.
    pub valid: bool,
    /// The node's index ([`RoadInput::boundaries`]).
    pub node: f64,
    /// The end of the step that left it, s.
    pub end: f64,
    /// The modal form `eta` is in ([`ModalStepper::form`]).
    pub form: u64,
    /// The state and the heights z that step ended with: the carry holds while they do.
    pub x_end: Vec20,
    pub z: Vec4,
    pub eta: Modal,
}

impl PartialEq for NodeCarry {
    /// Two carries without a node state are the same, whatever their stale numbers.
    fn eq(&self, o: &Self) -> bool {
        self.valid == o.valid
            && (!self.valid
                || (self.node.to_bits() == o.node.to_bits()
                    && self.end.to_bits() == o.end.to_bits()
                    && self.form == o.form
                    && self.x_end == o.x_end
                    && self.z == o.z
                    && self.eta == o.eta))
    }
}

impl NodeCarry {
    pub const NONE: NodeCarry = NodeCarry {
        valid: false,
        node: 0.0,
        end: 0.0,
        form: 0,
        x_end: Vec20::from_array_storage(nalgebra::ArrayStorage([[0.0; 20]; 1])),
        z: Vec4::from_array_storage(nalgebra::ArrayStorage([[0.0; 4]; 1])),
        eta: Modal::ZERO,
    };

    /// Whether a step from t, from state x in mode `mask` under `inputs`, continues the step
    /// that left this carry.
    #[inline]
    fn continues(&self, t: f64, x: &Vec20, mask: ContactSet, inputs: &StepInputs) -> bool {
        // The importer's t and the last step's t + h may differ in their last bits
        // (t = k·h against (k − 1)·h + h): the same instant.
        self.valid
            && (t - self.end).abs() <= 8.0 * f64::EPSILON * t.abs().max(self.end.abs())
            && mask == ContactSet::ALL
            && same_bits(inputs.zdot.as_slice(), &[0.0; 4])
            && same_bits(inputs.z.as_slice(), self.z.as_slice())
            && same_bits(x.as_slice(), self.x_end.as_slice())
    }
}

impl NodeCarry {
    /// Holds the modal state `eta` (of form `form`) at road node `node`, left by a step that
    /// ended at `end` with state x under heights z.
    #[inline]
    fn keep(&mut self, form: u64, node: f64, end: f64, x: &Vec20, z: &Vec4, eta: &Modal) {
        self.form = form;
        self.node = node;
        self.end = end;
        self.x_end = *x;
        self.z = *z;
        self.eta = *eta;
        self.valid = true;
    }
}

/// The number of node intervals in a length, if it is a whole number of them (to 1e-9 of
/// one: node times are sums, so a whole number of intervals differs from k·dt in its last
/// bits); `per_node`: 1 / the node interval.
#[inline]
fn whole_intervals(len: f64, per_node: f64) -> Option<f64> {
    let r = len * per_node;
    let k = r.round();
    (k >= 1.0 && (r - k).abs() <= 1e-9).then_some(k)
}

/// Whether a and b hold the same numbers bit for bit (one pass without branches: nalgebra's
/// `==` compares entry by entry through iterators, ten times dearer).
#[inline]
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .fold(0u64, |d, (p, q)| d | (p.to_bits() ^ q.to_bits()))
            == 0
}

/// The truck on its road under a contact law: what every step of a run shares.
pub struct Drive<'a> {
    pub truck: &'a mut Truck,
    pub road: &'a RoadInput,
    pub law: ContactLaw,
}

/// How a communication step is walked (see [`Drive::step`]).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Path {
    /// Physical coordinates with the kept exponentials of recurring lengths.
    Recurring,
    /// Modal coordinates where the mode has them, else physical.
    Modal,
}

/// The states within a communication step, three at a time (the current one, the end of the
/// internal step tried, a bisection's trial), in place: in the contact mode's modal
/// coordinates where it has a modal form (a step of any length costs a few scalar
/// exponentials), else physical (a matrix exponential per new step length).
#[derive(Clone, Debug)]
struct Walk {
    modal: bool,
    /// The road's node interval, s: the modal step's fractions of it come from its table.
    node_dt: Option<f64>,
    eta: [Modal; 3],
    /// Physical: the states. Modal: their tyre rows ([`Truck::tyre_view_into`]), all that the
    /// forces and event functions read. Either way `x[slot]` is what the forces of a slot are
    /// computed from, read in place.
    x: [Vec20; 3],
}

impl Default for Walk {
    fn default() -> Self {
        Walk {
            modal: false,
            node_dt: None,
            eta: [Modal::ZERO; 3],
            x: [Vec20::zeros(); 3],
        }
    }
}

/// Which of the three states a [`Walk`] holds.
#[derive(Clone, Copy, PartialEq, Eq)]
struct Held(usize);

/// Slot `from` to read and slot `to` (another one) to write.
fn two<T>(slots: &mut [T; 3], (from, to): (Held, Held)) -> (&T, &mut T) {
    let [a, b, c] = slots;
    match (from.0, to.0) {
        (0, 1) => (a, b),
        (0, 2) => (a, c),
        (1, 0) => (b, a),
        (1, 2) => (b, c),
        (2, 0) => (c, a),
        (2, 1) => (c, b),
        _ => unreachable!("distinct slots"),
    }
}

impl Walk {
    /// Starts from the physical state `x` in mode `mask`, into slot `at`.
    fn enter(&mut self, truck: &mut Truck, mask: ContactSet, x: &Vec20, at: Held, path: Path) {
        self.enter_as(truck, mask, x, at, path, false);
    }

    /// [`Walk::enter`]; `keep_view`: the slot's view is the physical state's own tyre rows (at a
    /// step's start; at a switch from physical to modal coordinates within a mode, the very
    /// numbers the last segment's end force came from, so that the next segment starts from
    /// the same force).
    fn enter_as(
        &mut self,
        truck: &mut Truck,
        mask: ContactSet,
        x: &Vec20,
        at: Held,
        path: Path,
        keep_view: bool,
    ) {
        let modal = if path == Path::Modal {
            truck.modal(mask)
        } else {
            None
        };
        match modal {
            Some(m) => {
                self.modal = true;
                m.to_modal_into(x, &mut self.eta[at.0]);
                if keep_view {
                    self.x[at.0] = *x;
                } else {
                    truck.tyre_view_into(mask, &self.eta[at.0], &mut self.x[at.0]);
                }
            }
            None => {
                self.modal = false;
                self.x[at.0] = *x;
            }
        }
    }

    fn physical(&self, truck: &mut Truck, mask: ContactSet, at: Held) -> Vec20 {
        if self.modal {
            truck
                .modal(mask)
                .expect("modal state of a modal mode")
                .to_physical(&self.eta[at.0])
        } else {
            self.x[at.0]
        }
    }

    /// What the forces of slot `at` are computed from (see [`Walk::x`]).
    #[inline]
    fn tyres(&self, at: Held) -> &Vec20 {
        &self.x[at.0]
    }

    /// Slot `to` ← the modal state `eta` (of mode `mask`, kept outside the walk) after τ under
    /// the ramp `u0 + u1·τ`, with the kept coefficients of τ.
    fn after_from(
        &mut self,
        truck: &mut Truck,
        mask: ContactSet,
        eta: &Modal,
        to: Held,
        tau: f64,
        (u0, u1): (&Vec4, &Vec4),
    ) -> Result<(), ModelError> {
        let m = truck.modal(mask).expect("modal state of a modal mode");
        if !m.step_into(eta, tau, self.node_dt, u0, u1, &mut self.eta[to.0]) {
            return Err(ModelError::NonFinite(format!(
                "the state became non-finite over a step of {tau} s"
            )));
        }
        truck.tyre_view_into(mask, &self.eta[to.0], &mut self.x[to.0]);
        Ok(())
    }

    /// Slot `to` ← the state of slot `from` after τ under the ramp `u0 + u1·τ`. `keep`: τ is a
    /// step length worth keeping the coefficients (or discretisation) of; a bisection's trial
    /// lengths are not. `full`: in modal coordinates, `x[to]` gets the whole physical state
    /// instead of its tyre rows alone (the step's last internal step, whose end the step
    /// returns: the same sums, so the rows are the view's numbers).
    #[allow(clippy::too_many_arguments)]
    fn after(
        &mut self,
        truck: &mut Truck,
        mask: ContactSet,
        slots: (Held, Held),
        tau: f64,
        (u0, u1): (&Vec4, &Vec4),
        keep: bool,
        full: bool,
    ) -> Result<(), ModelError> {
        let non_finite = || {
            ModelError::NonFinite(format!(
                "the state became non-finite over a step of {tau} s"
            ))
        };
        if self.modal {
            let m = truck.modal(mask).expect("modal state of a modal mode");
            let (src, dst) = two(&mut self.eta, slots);
            let finite = if keep {
                m.step_into(src, tau, self.node_dt, u0, u1, dst)
            } else {
                m.step_once_into(src, tau, self.node_dt, u0, u1, dst)
            };
            if !finite {
                return Err(non_finite());
            }
            if full {
                self.x[slots.1 .0] = m.to_physical(&self.eta[slots.1 .0]);
            } else {
                truck.tyre_view_into(mask, &self.eta[slots.1 .0], &mut self.x[slots.1 .0]);
            }
            Ok(())
        } else if keep {
            // From slot `from` into slot `to`, without a copy (the step checks that the result
            // is finite).
            let (src, dst) = two(&mut self.x, slots);
            truck.step_in_mode_from(src, dst, mask, u0, u1, tau)
        } else {
            let out = truck.state_after(&self.x[slots.0 .0], mask, u0, u1, tau);
            self.x[slots.1 .0] = out.ok_or_else(non_finite)?;
            Ok(())
        }
    }
}

impl Drive<'_> {
    /// One communication step [t, t + h]: the motion under the built-in road plus the step's
    /// inputs, every internal step recorded in `stats`, the contact events met in
    /// `scratch.events`. On error the motion may hold a partial step.
    ///
    /// A step of at most [`EVENT_DT`] with all tyres down over a road level under every axle
    /// group (a flat road, or a bump road away from the bump) is one exact step of the linear
    /// system; if a tyre would leave the road within it, it is walked instead, with the event
    /// located. Such a level step returns the contact forces it ended with (N, those of
    /// [`Truck::contact_forces`] at t + h with the inputs advanced), `None` a walked one.
    pub fn step(
        &mut self,
        m: &mut Motion,
        t: f64,
        h: f64,
        inputs: &StepInputs,
        scratch: &mut Scratch,
        stats: &mut ForceStats,
    ) -> Result<Option<[f64; 4]>, ModelError> {
        scratch.events.clear();
        let level = if m.contact == ContactSet::ALL && h <= EVENT_DT {
            self.road.level_over(t, h)
        } else {
            None
        };
        if let Some(road) = level {
            // The state to redo the step from, if a unilateral tyre turns out to leave the road.
            let before = (self.law == ContactLaw::Unilateral).then_some(m.x);
            let (u, zdot) = (inputs.z + road, inputs.zdot);
            let fa = self.truck.contact_forces(&m.x, &u, &zdot);
            if zdot != Vec4::zeros() {
                self.truck.step(&mut m.x, &u, &zdot, h)?;
            } else {
                self.truck.step_held(&mut m.x, &u, h)?;
            }
            let fb = self.truck.contact_forces(&m.x, &(u + zdot * h), &zdot);
            if let Some(x) = before.filter(|_| fb.iter().any(|&f| f < 0.0)) {
                // A tyre leaves the road within this step: redo it with the event located.
                m.x = x;
            } else {
                stats.segment(t, fa, t + h, fb, [false; 4]);
                return Ok(Some(fb));
            }
        }
        if m.contact == ContactSet::ALL && !tests_without_short_path() {
            // Each left to the walk if a unilateral tyre leaves the road within the step.
            if self.road.no_node_within(t, h) {
                if self.within_interval(m, t, h, inputs, stats)? {
                    return Ok(None);
                }
            } else if m.carry.valid && self.continue_carry(m, t, h, inputs, scratch, stats)? {
                return Ok(None);
            }
        }
        self.walk(m, t, h, inputs, scratch, stats).map(|()| None)
    }

    /// A step that continues the last one from the node state it carried ([`NodeCarry`]): its
    /// first internal step ends at the node after the carried one, and it meets no contact
    /// event (the commonest step on an ISO road at a millisecond). The walk's internal steps
    /// on its boundaries, without the walk's bookkeeping of events, switches and slots: the
    /// node interval after the carried node stepped whole from it (its coefficients are kept,
    /// and the state needs no change into modal coordinates), the whole intervals after it,
    /// the fraction at the end in modal coordinates, whose last step gives the whole state;
    /// its statistics' first segment is that interval's part from t. The same trajectory as
    /// the walk from the state to rounding (a test holds the two together). Returns false, the
    /// motion and statistics untouched, if the step is not such a step or a unilateral tyre
    /// would leave the road within it: the walk then takes it from the state.
    fn continue_carry(
        &mut self,
        m: &mut Motion,
        t: f64,
        h: f64,
        inputs: &StepInputs,
        scratch: &mut Scratch,
        stats: &mut ForceStats,
    ) -> Result<bool, ModelError> {
        let (truck, drive, all) = (&mut *self.truck, self.road, ContactSet::ALL);
        let Some(d) = drive.node_dt() else {
            return Ok(false);
        };
        let carry = &mut m.carry;
        if !carry.continues(t, &m.x, m.contact, inputs) {
            return Ok(false);
        }
        let Scratch {
            boundaries,
            nodes,
            walk,
            ..
        } = scratch;
        if !drive.boundaries(t, h, boundaries, nodes)
            || nodes.len() < 3
            || nodes[1] != carry.node + 1.0
        {
            return Ok(false);
        }
        // The walk's path for these boundaries must be its modal one without switches: some
        // internal step a fraction, and few whole ones.
        let per_node = 1.0 / d;
        let n_whole = boundaries
            .windows(2)
            .filter(|w| whole_intervals(w[1] - w[0], per_node).is_some())
            .count();
        if n_whole + 1 == boundaries.len() || n_whole >= SWITCH_ABOVE {
            return Ok(false);
        }
        let form = truck.modal(all).map(|m| m.form());
        if form != Some(carry.form) {
            return Ok(false);
        }
        let unilateral = self.law == ContactLaw::Unilateral;
        let k = tyre_stiffness(truck);
        // What a refused step gives back: the statistics before it.
        let before = unilateral.then(|| stats.clone());
        let refuse = |stats: &mut ForceStats| {
            if let Some(s) = &before {
                *stats = s.clone();
            }
            Ok(false)
        };
        walk.node_dt = Some(d);
        walk.modal = true;
        let (mut cur, mut end) = (Held(0), Held(1));
        // The node interval from the carried node, whole.
        let tn = drive.node_time(carry.node, d);
        let b1 = boundaries[1];
        let un = drive.input_at(tn, carry.node, true, t, inputs);
        let mut u_next = drive.input_at(b1, nodes[1], true, t, inputs);
        let u1 = (u_next - un) / (b1 - tn);
        walk.after_from(truck, all, &carry.eta, end, d, (&un, &u1))?;
        if unilateral && !triggered(truck, walk.tyres(end), &u_next, &u1, all, &k).is_empty() {
            return refuse(stats);
        }
        // The road at t on the same ramp (within rounding, its value there).
        let ua = un + u1 * (t - tn);
        stats.segment(
            t,
            forces(truck, &m.x, &ua, &u1, all),
            b1,
            forces(truck, walk.tyres(end), &u_next, &u1, all),
            flying(all),
        );
        std::mem::swap(&mut cur, &mut end);
        // The internal steps after it, as the walk takes them: whole intervals at their nominal
        // length, the rest as they are; the last gives the whole state.
        let last = boundaries.len() - 2;
        for n in 1..=last {
            let (a, b) = (boundaries[n], boundaries[n + 1]);
            let ua = u_next;
            u_next = drive.input_at(b, nodes[n + 1], n + 1 == last, t, inputs);
            let dt = b - a;
            let u1 = (u_next - ua) / dt;
            let len = whole_intervals(dt, per_node).map_or(dt, |k| k * d);
            walk.after(truck, all, (cur, end), len, (&ua, &u1), true, n == last)?;
            let ub = ua + u1 * dt;
            if unilateral && !triggered(truck, walk.tyres(end), &ub, &u1, all, &k).is_empty() {
                return refuse(stats);
            }
            stats.segment(
                a,
                forces(truck, walk.tyres(cur), &ua, &u1, all),
                b,
                forces(truck, walk.tyres(end), &ub, &u1, all),
                flying(all),
            );
            std::mem::swap(&mut cur, &mut end);
        }
        // The last internal step started at the step's last node, from slot `end` (swapped).
        m.x = walk.x[cur.0];
        #[cfg(test)]
        CARRIED.with(|c| c.set(c.get() + 1));
        let form = carry.form;
        carry.keep(form, nodes[last], t + h, &m.x, &inputs.z, &walk.eta[end.0]);
        Ok(true)
    }

    /// A step with every tyre down and no road node inside it (one road node interval, as a
    /// coupled Monte Carlo case steps, or a part of one): the walk's internal steps, the step's
    /// equal parts of at most [`EVENT_DT`], without the walk's bookkeeping. The same operations
    /// on the same numbers in the same order as [`Drive::walk`] takes for such a step (the same
    /// bits; a test holds the two together): exact steps under the road's ramp between the
    /// parts' ends, with the kept discretisation of the part. Returns false, the motion and
    /// statistics untouched, if a unilateral tyre would leave the road within it: the walk then
    /// locates the event.
    fn within_interval(
        &mut self,
        m: &mut Motion,
        t: f64,
        h: f64,
        inputs: &StepInputs,
        stats: &mut ForceStats,
    ) -> Result<bool, ModelError> {
        let all = ContactSet::ALL;
        let end = t + h;
        // As `RoadInput::boundaries` divides a step without nodes.
        let n = if h > EVENT_DT {
            (h / EVENT_DT).ceil()
        } else {
            1.0
        };
        let parts = n as usize;
        let part = h / parts as f64;
        let unilateral = self.law == ContactLaw::Unilateral;
        let k = tyre_stiffness(self.truck);
        // What a refused step gives back: the statistics of the parts before the lift-off.
        let before = (unilateral && parts > 1).then(|| stats.clone());
        let (mut x, mut next) = (m.x, Vec20::zeros());
        let mut a = t;
        // The walk's input at its first boundary, `zdot·(a − t)` with a = t included (its ±0
        // keeps the sign of a zero height as the walk's does).
        let mut ua = self.road.input_at(a, f64::NAN, true, t, inputs);
        for j in 1..=parts {
            let b = if j == parts {
                end
            } else {
                t + h * j as f64 / n
            };
            let u_next = self.road.input_at(b, f64::NAN, true, t, inputs);
            let dt = b - a;
            let u1 = (u_next - ua) / dt;
            self.truck
                .step_in_mode_from(&x, &mut next, all, &ua, &u1, part)?;
            let ub = ua + u1 * dt;
            if unilateral && !triggered(self.truck, &next, &ub, &u1, all, &k).is_empty() {
                if let Some(s) = before {
                    *stats = s;
                }
                return Ok(false);
            }
            stats.segment(
                a,
                forces(self.truck, &x, &ua, &u1, all),
                b,
                forces(self.truck, &next, &ub, &u1, all),
                flying(all),
            );
            std::mem::swap(&mut x, &mut next);
            a = b;
            ua = u_next;
        }
        // A carried node state holds on through a step inside the node interval after it: the
        // walk from it to the next node follows the same ramp (one node interval, one ramp).
        let holds = m.carry.continues(t, &m.x, m.contact, inputs);
        m.x = x;
        if holds {
            m.carry.end = end;
            m.carry.x_end = x;
        }
        Ok(true)
    }

    /// The time of the first contact change after t on the exact solution from `m` under the
    /// built-in road plus the inputs, if there is one within [t, t + horizon]: located as in a
    /// step (to [`EVENT_RESOLUTION`], on its late side, so the tyre's event function has
    /// changed sign). The contact law is unilateral whatever the drive's.
    pub fn next_contact_change(
        &mut self,
        m: &Motion,
        t: f64,
        horizon: f64,
        inputs: &StepInputs,
        scratch: &mut Scratch,
    ) -> Result<Option<f64>, ModelError> {
        if horizon <= 0.0 {
            return Ok(None);
        }
        let mut m = *m;
        // The prediction is not part of the trajectory: its samples go nowhere.
        let mut stats = ForceStats::new(f64::INFINITY, [0.0; 4]);
        scratch.events.clear();
        let mut ahead = Drive {
            truck: &mut *self.truck,
            road: self.road,
            law: ContactLaw::Unilateral,
        };
        ahead.walk(&mut m, t, horizon, inputs, scratch, &mut stats)?;
        Ok(scratch.events.first().map(|e| e.time))
    }

    /// The general step: internal steps at the road nodes, contact events located in time.
    fn walk(
        &mut self,
        m: &mut Motion,
        t: f64,
        h: f64,
        inputs: &StepInputs,
        scratch: &mut Scratch,
        stats: &mut ForceStats,
    ) -> Result<(), ModelError> {
        let Drive {
            truck,
            road: drive,
            law,
        } = self;
        let (truck, drive, law) = (&mut **truck, *drive, *law);
        let Motion {
            x,
            contact: mask,
            carry,
        } = m;
        let StepInputs { z, zdot } = inputs;
        let Scratch {
            boundaries,
            nodes,
            walk,
            events,
        } = scratch;
        let on_nodes = drive.boundaries(t, h, boundaries, nodes);
        let k = tyre_stiffness(truck);
        let node_dt = drive.node_dt();
        // The road at the internal step boundaries: at road nodes from its index (the same bits
        // as `road` at the node's time, without finding it). The first and the last interior
        // node go through the memo: the last step's end was interpolated between the nodes
        // around it, so the first node of this step is seldom new, and this step's end will be
        // interpolated from its last node. The nodes between (thousands in a long step, each
        // new) skip it: a look-up that always misses costs a tenth of the step's time there.
        let memo_last = boundaries.len() - 2;
        let memo = |n: usize| n <= 1 || n == memo_last;
        // A step whose internal steps are all whole node intervals (or, on a flat road, the equal
        // parts of a step of the size kept) walks in physical coordinates with the kept
        // exponentials: one matrix-vector product per internal step. A step with a fraction of a
        // node interval at either end walks in modal coordinates, where a length of its own costs
        // a few scalar exponentials instead of a matrix exponential.
        let per_node = node_dt.map_or(0.0, |d| 1.0 / d);
        // The number of node intervals in a length, if it is a whole number of them.
        let intervals = |len: f64| node_dt.and(whole_intervals(len, per_node));
        let whole = |len: f64| intervals(len).is_some();
        // A long step (one doStep over a whole road-only case) with fractions at its ends switches
        // between the two: modal for the fractions, kept exponentials for the many whole intervals.
        let mut switching = false;
        let mut path = match node_dt {
            Some(_) if on_nodes => {
                let n_whole = boundaries.windows(2).filter(|w| whole(w[1] - w[0])).count();
                if n_whole + 1 == boundaries.len() {
                    Path::Recurring
                } else {
                    switching = n_whole >= SWITCH_ABOVE;
                    Path::Modal
                }
            }
            // Equal parts of the communication step (a flat or straight road).
            _ => Path::Recurring,
        };
        // The length an internal step is stepped with: a whole number of node intervals, or an
        // equal part of the communication step, as its nominal value (b − a differs from it in the
        // last bits), so that the kept exponentials and coefficients are those of one length and
        // a function of it alone; any other length as it is.
        let parts = boundaries.len() - 1;
        let part = h / parts as f64;
        let nominal = |len: f64| -> f64 {
            match node_dt {
                Some(d) if on_nodes => intervals(len).map_or(len, |k| k * d),
                _ => part,
            }
        };
        // Slots: the current state, the end of the internal step tried, a bisection's trial.
        let (mut cur, mut end, mut trial) = (Held(0), Held(1), Held(2));
        walk.node_dt = node_dt;
        // Every path of the walk changes the state: a carry left behind would no longer
        // continue (a step that continues one is `continue_carry`'s).
        carry.valid = false;
        // The step's first force from the state's own tyre rows (in modal coordinates too): the
        // physical state is what the step starts from, and its view is one product fewer.
        walk.enter_as(truck, *mask, x, cur, path, true);
        let mut u_next = drive.input_at(t, f64::NAN, true, t, inputs);
        // What the step leaves for the next one: the state at its last boundary, if that is a
        // road node, the walk is in modal coordinates there with every tyre down, and the rest
        // of the step meets no event.
        let last = boundaries.len() - 2;
        let mut node_state = None;
        // Whether slot `cur` holds the whole physical state at the step's end (see Walk::after).
        let mut ended_full = false;
        for (n, w) in boundaries.windows(2).enumerate() {
            if n == last
                && path == Path::Modal
                && walk.modal
                && *mask == ContactSet::ALL
                && !nodes[n].is_nan()
                && same_bits(zdot.as_slice(), &[0.0; 4])
            {
                node_state = Some((nodes[n], cur, events.len()));
            }
            let (mut a, b) = (w[0], w[1]);
            if switching && *mask == ContactSet::ALL {
                let want = if whole(b - a) {
                    Path::Recurring
                } else {
                    Path::Modal
                };
                if want != path {
                    let x_a = walk.physical(truck, *mask, cur);
                    path = want;
                    walk.enter_as(truck, *mask, &x_a, cur, path, true);
                }
            }
            let ua = u_next;
            u_next = drive.input_at(b, nodes[n + 1], memo(n + 1), t, inputs);
            let u1 = (u_next - ua) / (b - a);
            let mut ua = ua;
            for _ in 0..MAX_EVENTS {
                let dt = b - a;
                // A whole internal step at its nominal length; the rest of one after an event as is.
                let len = if a == w[0] { nominal(dt) } else { dt };
                let full = n == last && a == w[0] && walk.modal;
                walk.after(truck, *mask, (cur, end), len, (&ua, &u1), true, full)?;
                let ub = ua + u1 * dt;
                let hit = if law == ContactLaw::Unilateral {
                    triggered(truck, walk.tyres(end), &ub, &u1, *mask, &k)
                } else {
                    ContactSet::NONE
                };
                if hit.is_empty() {
                    stats.segment(
                        a,
                        forces(truck, walk.tyres(cur), &ua, &u1, *mask),
                        b,
                        forces(truck, walk.tyres(end), &ub, &u1, *mask),
                        flying(*mask),
                    );
                    std::mem::swap(&mut cur, &mut end);
                    a = b;
                    ended_full = full;
                    break;
                }
                if path == Path::Recurring && !walk.modal && truck.modal(*mask).is_some() {
                    // An event: its bisection and what follows it in the step are lengths of their
                    // own, for the modal coordinates. Redo this internal step there.
                    let x_a = walk.physical(truck, *mask, cur);
                    path = Path::Modal;
                    walk.enter_as(truck, *mask, &x_a, cur, path, true);
                    continue;
                }
                // Bisection on the exact solution: [lo, hi] brackets the first event, whose state
                // is kept in slot `end`. It runs down to EVENT_RESOLUTION, where a landing's force
                // rate (up to ~1e7 N/s) moves the force by a few 1e-6 N: a trajectory does not
                // depend on which internal step held its event.
                let (mut lo, mut hi) = (0.0, dt);
                // Slot `end` holds the late side's state throughout.
                let mut hit_hi = hit;
                for _ in 0..64 {
                    let mid = 0.5 * (lo + hi);
                    if mid <= lo || mid >= hi {
                        break;
                    }
                    walk.after(truck, *mask, (cur, trial), mid, (&ua, &u1), false, false)?;
                    let hm = triggered(truck, walk.tyres(trial), &(ua + u1 * mid), &u1, *mask, &k);
                    if hm.is_empty() {
                        lo = mid;
                    } else {
                        hi = mid;
                        std::mem::swap(&mut end, &mut trial);
                        hit_hi = hm;
                    }
                    if hi - lo <= EVENT_RESOLUTION {
                        break;
                    }
                }
                let u_hi = ua + u1 * hi;
                let mut f_hi = forces(truck, walk.tyres(end), &u_hi, &u1, *mask);
                for (i, f) in f_hi.iter_mut().enumerate() {
                    // At its event a tyre's force is zero (located to EVENT_RESOLUTION, it is a hair below).
                    if hit_hi.contains(i) {
                        *f = 0.0;
                    }
                }
                stats.segment(
                    a,
                    forces(truck, walk.tyres(cur), &ua, &u1, *mask),
                    a + hi,
                    f_hi,
                    flying(*mask),
                );
                for i in 0..4 {
                    if hit_hi.contains(i) {
                        events.push(ContactEvent {
                            time: a + hi,
                            axle: i,
                            lands: !mask.contains(i),
                        });
                    }
                }
                // The new contact mode has its own coordinates: through the physical state.
                let x_hi = walk.physical(truck, *mask, end);
                *mask = mask.toggled(hit_hi);
                walk.enter(truck, *mask, &x_hi, cur, path);
                ua += u1 * hi;
                a += hi;
                if b - a <= 1e-12 * h.max(1e-300) {
                    break;
                }
            }
            if a < b - 1e-12 * h {
                // MAX_EVENTS reached without finishing the internal step.
                *x = walk.physical(truck, *mask, cur);
                return Err(ModelError::NonFinite(format!("more than {MAX_EVENTS} contact changes within one internal step at t = {a} s (chattering)")));
            }
        }
        *x = if ended_full {
            walk.x[cur.0]
        } else {
            walk.physical(truck, *mask, cur)
        };
        if let Some((node, at, n_events)) = node_state {
            // The last internal step wrote the other slot: `at` still holds its start.
            if events.len() == n_events && *mask == ContactSet::ALL {
                let form = truck.modal(*mask).map_or(0, |m| m.form());
                carry.keep(form, node, t + h, x, z, &walk.eta[at.0]);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
thread_local! {
    /// The tests' switch for the reference: steps as before the short path (`within_interval`).
    static WITHOUT_SHORT_PATH: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
    /// The tests' count of steps that started from a carried node state.
    static CARRIED: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

#[cfg(test)]
fn tests_without_short_path() -> bool {
    WITHOUT_SHORT_PATH.with(|c| c.get())
}

#[cfg(not(test))]
#[inline(always)]
fn tests_without_short_path() -> bool {
    false
}

/// Model Exchange: how far ahead [`Drive::next_contact_change`] looks, s. The prediction holds
/// the inputs z at their current values and rates, so it is renewed at least this often.
pub const LOOKAHEAD: f64 = 0.02;

/// Contact forces in contact set `mask`, N: zero for a tyre off the road.
#[inline]
pub fn forces(truck: &Truck, x: &Vec20, u: &Vec4, udot: &Vec4, mask: ContactSet) -> [f64; 4] {
    std::array::from_fn(|i| {
        if in_contact(mask, i) {
            truck.contact_force(x, u, udot, i)
        } else {
            0.0
        }
    })
}

/// The tyres off the road in `mask`.
#[inline]
pub fn flying(mask: ContactSet) -> [bool; 4] {
    mask.flying()
}

/// Whether tyre i is in contact in `mask`.
pub fn in_contact(mask: ContactSet, i: usize) -> bool {
    mask.contains(i)
}

#[cfg(test)]
mod tests {
    //! The modal path against the matrix exponential (kept as the reference) and misaligned
    //! communication steps against aligned ones: the same trajectory, every road kind.

    use super::*;
    use crate::truck::road::{self, Tabulated};
    use crate::truck::Params;

    /// The road input of `profile` for the vehicle of `p` at `vx`, from the road's origin at
    /// t = 0.
    fn drive_on(
        profile: Profile,
        contact_length: f64,
        vx: f64,
        p: &Params,
        node_dx: f64,
    ) -> RoadInput {
        RoadInput::new(
            profile,
            contact_length,
            vx,
            (0.0, 0.0),
            p.axle_offsets(),
            node_dx,
        )
    }

    /// One to four communication steps of random length that sum to `span`.
    fn random_steps(rng: &mut Rng, span: f64) -> Vec<f64> {
        let n = 1 + (rng.next() * 4.0) as usize;
        let cuts: Vec<f64> = (0..n).map(|_| 0.05 + rng.next()).collect();
        let sum: f64 = cuts.iter().sum();
        cuts.iter().map(|c| c / sum * span).collect()
    }

    /// xorshift64*: reproducible step sizes without a dependency.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// The road and its rate with the node memo, asked in any order (at nodes, between them,
    /// at the same node twice, going back), against the interpolation of `road_exact` at the
    /// two nodes around each time, computed here without the memo: the same bits.
    #[test]
    fn the_memoised_road_is_the_road() {
        let drive = RoadInput::new(
            Profile::Iso(road::iso8608(3, 7, -30.0, 200.0).unwrap()),
            0.0,
            22.22,
            (0.0, 0.1),
            Params::default().axle_offsets(),
            ISO_NODE_DX,
        );
        let dt = ISO_NODE_DX / 22.22;
        let mut rng = Rng(7);
        let mut times = Vec::new();
        for _ in 0..3000 {
            let k = (rng.next() * 300.0).floor();
            let t = match (rng.next() * 4.0) as u32 {
                0 => drive.t0 + k * dt,
                1 => drive.t0 + (k + rng.next()) * dt,
                // the last time again, or its neighbour node
                2 => times.last().copied().unwrap_or(drive.t0),
                _ => times.last().map_or(drive.t0, |t: &f64| t + dt),
            };
            times.push(t);
        }
        for &t in &times {
            let k = ((t - drive.t0) / dt).floor();
            let (ta, tb) = (drive.t0 + k * dt, drive.t0 + (k + 1.0) * dt);
            let (ra, rb) = (drive.road_exact(ta), drive.road_exact(tb));
            let want = if t == ta {
                ra
            } else if t == tb {
                rb
            } else {
                ra + (rb - ra) * ((t - ta) / dt).clamp(0.0, 1.0)
            };
            assert_eq!(
                drive.road(t).map(f64::to_bits),
                want.map(f64::to_bits),
                "t = {t}"
            );
            let rate = (rb - ra) / dt;
            assert_eq!(
                drive.road_rate(t).map(f64::to_bits),
                rate.map(f64::to_bits),
                "t = {t}"
            );
        }
    }

    fn profiles() -> Vec<(&'static str, Profile, f64)> {
        let p = Params::default();
        // A profile file's shape: level, a 25 mm ramp over 0.3 m, level, a 20 mm drop.
        let file = Tabulated::new(
            vec![0.0, 8.6, 8.9, 9.5, 9.52, 40.0],
            vec![0.0, 0.0, 0.025, 0.025, 0.005, 0.005],
        );
        vec![
            ("flat", Profile::Flat, ROAD_DX),
            (
                "bump",
                Profile::Bump {
                    x: p.bump_x,
                    width: p.bump_width,
                    height: p.bump_height,
                },
                ROAD_DX,
            ),
            (
                "step",
                Profile::Step {
                    x: p.step_x - 10.0,
                    height: p.step_height,
                },
                ROAD_DX,
            ),
            (
                "plank",
                Profile::Plank {
                    x: p.plank_x,
                    width: p.plank_width,
                    height: p.plank_height,
                },
                ROAD_DX,
            ),
            (
                "sine",
                Profile::Sine {
                    wavelength: p.sine_wavelength,
                    amplitude: p.sine_amplitude,
                },
                ROAD_DX,
            ),
            (
                "iso",
                Profile::Iso(road::iso8608(6, 11, -30.0, 120.0).unwrap()),
                ISO_NODE_DX,
            ),
            ("file", Profile::Table(file), ROAD_DX),
        ]
    }

    struct Run {
        /// Contact forces and contact set at every checkpoint.
        at: Vec<([f64; 4], ContactSet)>,
        events: Vec<ContactEvent>,
    }

    /// Drives `truck` over `drive` for `windows` checkpoint intervals of `span` seconds, each
    /// covered by communication steps from `steps` (which sum to `span`).
    fn run(
        truck: &mut Truck,
        drive: &RoadInput,
        law: ContactLaw,
        span: f64,
        windows: usize,
        mut steps: impl FnMut() -> Vec<f64>,
    ) -> Run {
        // Released 10 mm above its rest on the road: a flat road has dynamics to follow too.
        let x = truck
            .at_rest(&(drive.road(0.0) + Vec4::repeat(0.01)))
            .unwrap();
        let mut m = Motion::new(x, ContactSet::ALL);
        let mut scratch = Scratch::default();
        let mut stats = ForceStats::new(0.0, truck.static_forces());
        let mut out = Run {
            at: Vec::new(),
            events: Vec::new(),
        };
        let zero = StepInputs::default();
        for w in 0..windows {
            let mut t = w as f64 * span;
            let hs = steps();
            for (k, h) in hs.iter().enumerate() {
                // The window's last step ends exactly on the checkpoint.
                let h = if k + 1 == hs.len() {
                    (w + 1) as f64 * span - t
                } else {
                    *h
                };
                // The general path (what a step takes off a level road).
                Drive {
                    truck: &mut *truck,
                    road: drive,
                    law,
                }
                .walk(&mut m, t, h, &zero, &mut scratch, &mut stats)
                .unwrap();
                out.events.append(&mut scratch.events);
                t += h;
            }
            let te = (w + 1) as f64 * span;
            let u = drive.road(te);
            out.at.push((
                forces(truck, &m.x, &u, &drive.road_rate(te), m.contact),
                m.contact,
            ));
        }
        out
    }

    /// Every road kind, linear and unilateral tyre, laden and unladen, at speeds whose nodes do
    /// not fall on the millisecond: the modal path with random communication steps (nearly
    /// every one ending between two road nodes) against the matrix exponential on steps that
    /// end on nodes, compared at the checkpoints, to 1e-10 of the static load. Measured: at most
    /// 1e-11 without contact events, 6.6e-11 with them (ISO class E, unladen, lift-off); the
    /// largest difference is printed.
    #[test]
    fn random_misaligned_steps_follow_the_exponential_on_aligned_steps() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let mut worst: f64 = 0.0;
        let mut lifted_in_a_fraction = 0;
        for (name, profile, node_dx) in profiles() {
            for (load, vx) in [(1.0, 13.89), (0.0, 22.22), (0.0, 10.0)] {
                for law in [ContactLaw::Linear, ContactLaw::Unilateral] {
                    let p = Params {
                        load_fraction: load,
                        Vx: vx,
                        Dwr: if load == 0.0 { 800.0 } else { 0.0 },
                        ..Params::default()
                    };
                    let lc = if name == "step" { 0.2 } else { 0.0 };
                    let drive = drive_on(profile.clone(), lc, vx, &p, node_dx);
                    // Checkpoints 16 node intervals apart: the reference's steps end on nodes; a
                    // window covered by one or two random steps has a step with fractions at its
                    // ends and more whole intervals than SWITCH_ABOVE between (the switching walk).
                    let span = 16.0 * node_dx / vx;
                    let windows = (1.6 / span) as usize;
                    let mut reference = Truck::new(p.clone()).unwrap();
                    reference.set_reference_stepping(true);
                    let want = run(&mut reference, &drive, law, span, windows, || vec![span]);
                    let mut modal = Truck::new(p.clone()).unwrap();
                    let got = run(&mut modal, &drive, law, span, windows, || {
                        random_steps(&mut rng, span)
                    });
                    let f0 = modal.static_forces();
                    for (k, ((fw, mw), (fg, mg))) in want.at.iter().zip(&got.at).enumerate() {
                        assert_eq!(
                            mw, mg,
                            "{name}, load {load}, {vx} m/s, {law:?}: contact set at checkpoint {k}"
                        );
                        for i in 0..4 {
                            let d = (fw[i] - fg[i]).abs() / f0[i];
                            worst = worst.max(d);
                            assert!(d <= 1e-10, "{name}, load {load}, {vx} m/s, {law:?}: F{} at checkpoint {k} differs by {d:e} of the static load", i + 1);
                        }
                    }
                    assert_eq!(
                        want.events.len(),
                        got.events.len(),
                        "{name}, load {load}, {vx} m/s, {law:?}: contact events"
                    );
                    for (a, b) in want.events.iter().zip(&got.events) {
                        assert_eq!((a.axle, a.lands), (b.axle, b.lands));
                        assert!(
                            (a.time - b.time).abs() <= 1e-9,
                            "{name}: event at {} vs {}",
                            a.time,
                            b.time
                        );
                        // An event strictly inside a node interval: located in a fraction.
                        let phase = (b.time * vx / node_dx).fract();
                        if phase > 1e-6 && phase < 1.0 - 1e-6 {
                            lifted_in_a_fraction += 1;
                        }
                    }
                }
            }
        }
        eprintln!("largest difference: {worst:e} of the static load; {lifted_in_a_fraction} contact events inside node intervals");
        assert!(
            lifted_in_a_fraction > 10,
            "the cases must include lift-offs and landings inside fractions"
        );
    }

    /// A step from the node state the last step carried ([`NodeCarry`]) against the same step
    /// from the state alone, on two vehicles side by side over an ISO 8608 class D road,
    /// unladen (its tyres leave the road at times), with 1 ms steps at the importer's times k·h
    /// (the steps' ends between nodes) at 22.22 m/s (a node inside nearly every step) and
    /// 13.89 m/s (a node inside two steps of three; the third, inside one node interval, keeps
    /// the carry), linear and unilateral tyre: the same trajectory to rounding, and the carry
    /// taken by most steps. Measured: the forces after any step within 3.6e-12 of the static
    /// load, the states within 1.3e-12 (m, m/s); that is the rounding of the change into modal
    /// coordinates (its condition number is about 2e2) that one of the two pays every step,
    /// over 3000 steps of a damped motion. And never taken where it must not be: after heights
    /// z that change between steps (as a bridge's deflection does), a step that starts
    /// elsewhere than where the last one ended, a state set between two steps, or a carry of
    /// another modal form, the two vehicles take the same bits.
    #[test]
    fn a_step_from_the_carried_node_state_is_the_step_from_the_state() {
        let (profile, node_dx) = (
            Profile::Iso(road::iso8608(4, 11, -30.0, 120.0).unwrap()),
            ISO_NODE_DX,
        );
        let mut worst: (f64, f64) = (0.0, 0.0);
        // 22.22 m/s: a node inside nearly every step; 13.89 m/s: in two steps of three, the
        // third inside one node interval (the short path, which keeps the carry).
        for (vx, law) in [
            (22.22, ContactLaw::Linear),
            (22.22, ContactLaw::Unilateral),
            (13.89, ContactLaw::Linear),
            (13.89, ContactLaw::Unilateral),
        ] {
            let p = Params {
                load_fraction: 0.0,
                Vx: vx,
                ..Params::default()
            };
            for case in [
                "carried",
                "heights change",
                "time jumps",
                "state set",
                "another form",
            ] {
                let drive = drive_on(profile.clone(), 0.0, vx, &p, node_dx);
                let (mut ta, mut tb) = (
                    Truck::new(p.clone()).unwrap(),
                    Truck::new(p.clone()).unwrap(),
                );
                let x = ta.at_rest(&drive.road(0.0)).unwrap();
                let (mut ma, mut mb) = (
                    Motion::new(x, ContactSet::ALL),
                    Motion::new(x, ContactSet::ALL),
                );
                let (mut sa, mut sb) = (Scratch::default(), Scratch::default());
                let f0 = ta.static_forces();
                let (mut fa, mut fb) = (ForceStats::new(0.0, f0), ForceStats::new(0.0, f0));
                let before = CARRIED.with(|c| c.get());
                let (h, steps) = (1e-3, 3000);
                let mut inputs = StepInputs::default();
                for k in 0..steps {
                    // The importer's time, k·h, not the last step's t + h to the bit.
                    let mut t = k as f64 * h;
                    match case {
                        "heights change" => inputs.z = Vec4::repeat(1e-4 * (k % 3) as f64),
                        "time jumps" if k % 2 == 1 => t += 1e-4,
                        // As an importer sets a state (fmi2SetReal of x, fmi2SetFMUstate).
                        "state set" => {
                            for m in [&mut ma, &mut mb] {
                                m.x[3] += 1e-9;
                            }
                        }
                        // A carry from a state of another vehicle (or build of the code).
                        "another form" => ma.carry.form = 0x5eed,
                        _ => {}
                    }
                    mb.carry = NodeCarry::NONE;
                    for (truck, m, scratch, stats) in [
                        (&mut ta, &mut ma, &mut sa, &mut fa),
                        (&mut tb, &mut mb, &mut sb, &mut fb),
                    ] {
                        Drive {
                            truck,
                            road: &drive,
                            law,
                        }
                        .step(m, t, h, &inputs, scratch, stats)
                        .unwrap();
                    }
                    assert_eq!(
                        ma.contact, mb.contact,
                        "{vx} m/s, {law:?}, {case}: contact set at step {k}"
                    );
                    assert_eq!(
                        sa.events.len(),
                        sb.events.len(),
                        "{vx} m/s, {law:?}, {case}: events at step {k}"
                    );
                    if case != "carried" {
                        assert!(
                            same_bits(ma.x.as_slice(), mb.x.as_slice()) && fa == fb,
                            "{vx} m/s, {law:?}, {case}: a carry was taken at step {k}"
                        );
                        continue;
                    }
                    let dx = (ma.x - mb.x).amax();
                    // The last forces, and the statistics of every segment so far (the peaks,
                    // and the mean and mean square over the time covered): each segment's
                    // forces at both ends, the first one's start included.
                    let time = fa.time.max(h);
                    let df = (0..4)
                        .map(|i| {
                            [
                                fa.last_f[i] - fb.last_f[i],
                                fa.max[i] - fb.max[i],
                                fa.min[i] - fb.min[i],
                                (fa.s1[i] - fb.s1[i]) / time,
                                (fa.s2[i] - fb.s2[i]) / time / f0[i],
                            ]
                            .iter()
                            .fold(0.0, |w: f64, d| w.max(d.abs()))
                                / f0[i]
                        })
                        .fold(0.0, f64::max);
                    worst = (worst.0.max(df), worst.1.max(dx));
                    assert!(
                        df <= 1e-11,
                        "{vx} m/s, {law:?}: forces or statistics after step {k} differ by {df:e} of the static load"
                    );
                    assert!(
                        dx <= 3e-12,
                        "{vx} m/s, {law:?}: the states after step {k} differ by {dx:e} m"
                    );
                }
                let carried = CARRIED.with(|c| c.get()) - before;
                let off: f64 = fa.off.iter().sum();
                if case == "carried" {
                    // At 13.89 m/s the steps with a node inside (0.69 of them) take it.
                    let most = if vx > 20.0 {
                        steps * 3 / 4
                    } else {
                        steps * 3 / 5
                    };
                    assert!(
                        carried > most,
                        "{vx} m/s, {law:?}: {carried} of {steps} steps started from a carried node state"
                    );
                    if law == ContactLaw::Unilateral {
                        assert!(off > 0.0, "the unladen truck must leave this road");
                    }
                } else {
                    assert_eq!(carried, 0, "{vx} m/s, {law:?}, {case}");
                }
            }
        }
        eprintln!(
            "largest differences: {:e} of the static load, {:e} m",
            worst.0, worst.1
        );
    }

    /// The short path of a step with no road node inside ([`Drive::step`]'s `within_interval`)
    /// against the step without it (the walk), on two vehicles side by side: whole node
    /// intervals (of one internal step, or of two at 1.44 ms), parts of one and steps across
    /// nodes in a random order, with ramped inputs z, on every road with nodes, linear and
    /// unilateral tyre: the same bits of the state and of the force statistics after every
    /// step, and the same contact events.
    #[test]
    fn a_step_within_a_node_interval_is_the_walks_step() {
        let mut rng = Rng(0x2545_f491_4f6c_dd1d);
        let (mut short, mut lifted) = (0, 0);
        for (name, profile, node_dx) in profiles() {
            if name == "flat" {
                continue;
            }
            // 25 m/s: 20 mm nodes 0.8 ms apart; 13.89 m/s: 1.44 ms, each interval two parts.
            for (load, vx) in [(1.0, 25.0), (0.0, 13.89)] {
                for law in [ContactLaw::Linear, ContactLaw::Unilateral] {
                    let p = Params {
                        load_fraction: load,
                        Vx: vx,
                        ..Params::default()
                    };
                    let drive = drive_on(profile.clone(), 0.0, vx, &p, node_dx);
                    let dt = node_dx / vx;
                    let (mut ta, mut tb) = (
                        Truck::new(p.clone()).unwrap(),
                        Truck::new(p.clone()).unwrap(),
                    );
                    let x = ta.at_rest(&drive.road(0.0)).unwrap();
                    let mut ma = Motion::new(x, ContactSet::ALL);
                    let mut mb = ma;
                    let (mut sa, mut sb) = (Scratch::default(), Scratch::default());
                    let mut fa = ForceStats::new(0.0, ta.static_forces());
                    let mut fb = fa.clone();
                    let mut t = 0.0;
                    for n in 0..300 {
                        let r = rng.next();
                        // From a node a whole interval; else to the next node, part of the way
                        // to it, or across it.
                        let k = (t / dt + 1e-9).floor();
                        let on_node = t - k * dt <= 1e-9 * dt;
                        let next = (k + 1.0) * dt;
                        let h = if on_node && r < 0.3 {
                            dt
                        } else if r < 0.55 {
                            next - t
                        } else if r < 0.85 {
                            (next - t) * (0.05 + 0.9 * rng.next())
                        } else {
                            dt * (0.1 + 1.5 * rng.next())
                        };
                        let inputs = StepInputs {
                            z: Vec4::repeat(1e-3 * (n % 7) as f64),
                            zdot: Vec4::repeat(if n % 3 == 0 { 0.0 } else { 0.02 }),
                        };
                        if ma.contact == ContactSet::ALL && drive.no_node_within(t, h) {
                            short += 1;
                        }
                        Drive {
                            truck: &mut ta,
                            road: &drive,
                            law,
                        }
                        .step(&mut ma, t, h, &inputs, &mut sa, &mut fa)
                        .unwrap();
                        WITHOUT_SHORT_PATH.with(|c| c.set(true));
                        let before = Drive {
                            truck: &mut tb,
                            road: &drive,
                            law,
                        }
                        .step(&mut mb, t, h, &inputs, &mut sb, &mut fb);
                        WITHOUT_SHORT_PATH.with(|c| c.set(false));
                        before.unwrap();
                        let bits = |x: &Vec20| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                        assert_eq!(bits(&ma.x), bits(&mb.x), "{name}, load {load}, {vx} m/s, {law:?}: state after step {n} at t = {t}");
                        assert_eq!(ma.contact, mb.contact);
                        assert_eq!(
                            format!("{fa:?}"),
                            format!("{fb:?}"),
                            "{name}, {law:?}: statistics after step {n}"
                        );
                        assert_eq!(sa.events, sb.events);
                        lifted += sa.events.len();
                        t += h;
                    }
                }
            }
        }
        eprintln!("{short} steps on the short path, {lifted} contact events");
        assert!(
            short > 2000 && lifted > 0,
            "{short} short steps, {lifted} events"
        );
    }

    /// A vehicle that adopted the modal forms another one built on the same parameters (with
    /// the coefficients they kept of that one's step lengths) walks as one that builds its own:
    /// the same bits at every checkpoint, the same events at the same times. The forms are what
    /// a dropped FMU instance hands to the next case of a Monte Carlo.
    #[test]
    fn adopted_modal_forms_step_as_built_ones() {
        let (_, profile, node_dx) = profiles()
            .into_iter()
            .find(|(n, ..)| *n == "iso")
            .expect("an ISO profile");
        let vx = 22.22;
        let p = Params {
            load_fraction: 0.0,
            Vx: vx,
            Dwr: 800.0,
            ..Params::default()
        };
        let drive = drive_on(profile, 0.0, vx, &p, node_dx);
        let span = 16.0 * node_dx / vx;
        let windows = (1.6 / span) as usize;
        let steps = |seed: u64| {
            let mut rng = Rng(seed);
            move || random_steps(&mut rng, span)
        };
        let law = ContactLaw::Unilateral;
        // Through lift-offs and landings: forms of several contact modes, with kept coefficients.
        let mut first = Truck::new(p.clone()).unwrap();
        let before = run(&mut first, &drive, law, span, windows, steps(1));
        assert!(
            !before.events.is_empty(),
            "the first run must leave the road"
        );
        assert!(first.modal_forms_tried() > 1);
        // Other steps on the same road: from a vehicle that builds its forms, and from one that
        // adopted them.
        let want = run(
            &mut Truck::new(p.clone()).unwrap(),
            &drive,
            law,
            span,
            windows,
            steps(2),
        );
        let mut adopted = Truck::new(p.clone()).unwrap();
        adopted.adopt_built(&first);
        assert_eq!(adopted.modal_forms_tried(), first.modal_forms_tried());
        let got = run(&mut adopted, &drive, law, span, windows, steps(2));
        assert!(!want.events.is_empty());
        for (k, ((fw, mw), (fg, mg))) in want.at.iter().zip(&got.at).enumerate() {
            assert_eq!(mw, mg, "contact set at checkpoint {k}");
            assert_eq!(
                fw.map(f64::to_bits),
                fg.map(f64::to_bits),
                "forces at checkpoint {k}: {fw:?} against {fg:?}"
            );
        }
        assert_eq!(want.events, got.events);
        // A vehicle of other parameters takes nothing.
        let mut other = Truck::new(Params {
            load_fraction: 1.0,
            ..p.clone()
        })
        .unwrap();
        other.adopt_built(&first);
        assert_eq!(other.modal_forms_tried(), 0);
    }

    /// A minute of ISO road at 25 m/s in 2 ms steps (2.5 node intervals each: a fraction at
    /// both ends of every step) stays on the exponential's trajectory: rounding must not build
    /// up over 30 000 steps (coefficients derived from derived ones once did, growing by 1.4×
    /// per generation).
    #[test]
    fn a_long_run_of_fractional_steps_does_not_drift() {
        let (vx, h) = (25.0, 2e-3);
        let p = Params {
            Vx: vx,
            ..Params::default()
        };
        let iso = Profile::Iso(road::iso8608(3, 3, -30.0, 1600.0).unwrap());
        let drive = drive_on(iso, 0.0, vx, &p, ISO_NODE_DX);
        let mut out = Vec::new();
        for reference in [true, false] {
            let mut truck = Truck::new(p.clone()).unwrap();
            truck.set_reference_stepping(reference);
            let x = truck.at_rest(&drive.road(0.0)).unwrap();
            let mut m = Motion::new(x, ContactSet::ALL);
            let mut scratch = Scratch::default();
            let mut stats = ForceStats::new(0.0, truck.static_forces());
            let zero = StepInputs::default();
            for k in 0..30_000 {
                Drive {
                    truck: &mut truck,
                    road: &drive,
                    law: ContactLaw::Linear,
                }
                .walk(&mut m, k as f64 * h, h, &zero, &mut scratch, &mut stats)
                .unwrap();
            }
            let t = 30_000.0 * h;
            out.push((
                forces(&truck, &m.x, &drive.road(t), &drive.road_rate(t), m.contact),
                truck.static_forces(),
            ));
        }
        for i in 0..4 {
            let d = (out[0].0[i] - out[1].0[i]).abs() / out[0].1[i];
            assert!(
                d < 1e-10,
                "F{} after 60 s differs by {d:e} of the static load",
                i + 1
            );
        }
    }
}
