//! The truck's part of an FMU state and its bytes (inside the layer's envelope, see
//! `fmi2::fmu_state`).
//!
//! Layout (little-endian): parameter count (u32), 4 zero bytes, parameters (f64 each, in
//! ParamId order), x (20 f64), z, ż (CS input derivatives) and dz (ME rate inputs), 4 f64
//! each, contact set (u8), tyre_liftoff (u8), 2 zero bytes, road_profile, iso_class,
//! road_seed (i32), profile_file length (u32) and its UTF-8 bytes, then the force statistics
//! (32 f64: the parameter stats_start, the effective start, reference ×4, last sample time and forces ×4, time, max, min, ∫dF, ∫dF²,
//! time off contact ×4 each), then the node state carried to the next step (u64: 0 none, 1
//! one, then its node index, end time (f64), modal form (u64), x at the end (20 f64), z (4),
//! the modal state's real and imaginary parts (20 each) and free motions (10 each)).

use crate::truck::assembly::{Vec20, Vec4, NQ, NX};
use crate::truck::contact::ContactSet;
use crate::truck::drive::NodeCarry;
use crate::truck::modal_step::Modal;
use crate::truck::stats::ForceStats;
use crate::truck::{ParamId, Params, Settings};

/// Everything of the truck that an FMU state holds.
#[derive(Clone, Debug, PartialEq)]
pub struct TruckSnapshot {
    pub params: Params,
    pub settings: Settings,
    /// The axle groups in contact with the road.
    pub contact: ContactSet,
    pub x: [f64; 20],
    pub z: [f64; 4],
    pub zdot: [f64; 4],
    pub dz: [f64; 4],
    pub stats_start: f64,
    pub stats: ForceStats,
    /// The node state the last step left for the next ([`NodeCarry`]).
    pub carry: NodeCarry,
}

const STATS: usize = 8 * 32;

fn stats_values(s: &ForceStats) -> Vec<f64> {
    let mut v = vec![s.from];
    v.extend_from_slice(&s.reference);
    v.push(s.last_t);
    v.extend_from_slice(&s.last_f);
    v.push(s.time);
    for a in [&s.max, &s.min, &s.s1, &s.s2, &s.off] {
        v.extend_from_slice(a);
    }
    v
}

fn stats_from(v: &[f64]) -> Result<ForceStats, String> {
    let four = |o: usize| -> [f64; 4] { std::array::from_fn(|i| v[o + i]) };
    let s = ForceStats {
        from: v[0],
        reference: four(1),
        last_t: v[5],
        last_f: four(6),
        time: v[10],
        max: four(11),
        min: four(15),
        s1: four(19),
        s2: four(23),
        off: four(27),
    };
    // ±∞ peaks mean "no sample yet", NaN last_t "no sample yet"; everything else is finite.
    let finite = [s.from, s.time]
        .iter()
        .chain(&s.reference)
        .chain(&s.last_f)
        .chain(&s.s1)
        .chain(&s.s2)
        .chain(&s.off)
        .all(|x| x.is_finite());
    if !finite
        || s.max.iter().chain(&s.min).any(|x| x.is_nan())
        || !(s.time >= 0.0)
        || s.s2.iter().chain(&s.off).any(|&x| x < 0.0)
    {
        return Err("the force statistics are not finite or negative where they cannot be".into());
    }
    Ok(s)
}

/// The carried node state's bytes after its flag.
const CARRY: usize = 8 * (3 + 20 + 4 + 2 * NX + 2 * NQ);

fn carry_values(c: &NodeCarry) -> Vec<f64> {
    let mut v = vec![c.node, c.end, f64::from_bits(c.form)];
    v.extend_from_slice(c.x_end.as_slice());
    v.extend_from_slice(c.z.as_slice());
    for a in [&c.eta.re[..], &c.eta.im, &c.eta.alpha, &c.eta.beta] {
        v.extend_from_slice(a);
    }
    v
}

fn carry_from(v: &[f64]) -> Result<NodeCarry, String> {
    let mut o = 3;
    let mut take = |n: usize| {
        o += n;
        &v[o - n..o]
    };
    let x_end = Vec20::from_column_slice(take(20));
    let z = Vec4::from_column_slice(take(4));
    let mut eta = Modal::ZERO;
    eta.re.copy_from_slice(take(NX));
    eta.im.copy_from_slice(take(NX));
    eta.alpha.copy_from_slice(take(NQ));
    eta.beta.copy_from_slice(take(NQ));
    let c = NodeCarry {
        valid: true,
        node: v[0],
        end: v[1],
        form: v[2].to_bits(),
        x_end,
        z,
        eta,
    };
    // The form is a hash (any bits); everything else is a finite number.
    let values = carry_values(&c);
    if let Some(i) = values
        .iter()
        .enumerate()
        .position(|(i, x)| i != 2 && !x.is_finite())
    {
        return Err(format!("value {i} of the carried node state is not finite"));
    }
    if c.node.fract() != 0.0 {
        return Err(format!("the carried node index {} is not whole", c.node));
    }
    Ok(c)
}

const FIXED: usize = 8 + 8 * ParamId::ALL.len() + 8 * (20 + 3 * 4) + 4 + 3 * 4 + 4;

pub fn encode(s: &TruckSnapshot, b: &mut Vec<u8>) {
    b.extend_from_slice(&(ParamId::ALL.len() as u32).to_le_bytes());
    b.extend_from_slice(&[0; 4]);
    for &id in ParamId::ALL {
        b.extend_from_slice(&s.params.get(id).to_le_bytes());
    }
    for v in s.x.iter().chain(&s.z).chain(&s.zdot).chain(&s.dz) {
        b.extend_from_slice(&v.to_le_bytes());
    }
    b.extend_from_slice(&[s.contact.bits(), s.settings.tyre_liftoff as u8, 0, 0]);
    for v in [
        s.settings.road_profile,
        s.settings.iso_class,
        s.settings.road_seed,
    ] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    b.extend_from_slice(&(s.settings.profile_file.len() as u32).to_le_bytes());
    b.extend_from_slice(s.settings.profile_file.as_bytes());
    b.extend_from_slice(&s.stats_start.to_le_bytes());
    for v in stats_values(&s.stats) {
        b.extend_from_slice(&v.to_le_bytes());
    }
    b.extend_from_slice(&(s.carry.valid as u64).to_le_bytes());
    if s.carry.valid {
        for v in carry_values(&s.carry) {
            b.extend_from_slice(&v.to_le_bytes());
        }
    }
}

/// Reads and checks the truck's bytes; every refusal says what is wrong.
pub fn decode(bytes: &[u8]) -> Result<TruckSnapshot, String> {
    if bytes.len() < FIXED + STATS + 8 {
        return Err(format!(
            "the truck's part has {} bytes, at least {} expected",
            bytes.len(),
            FIXED + STATS + 8
        ));
    }
    let rd_u32 = |o: usize| u32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes"));
    let rd_i32 = |o: usize| i32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes"));
    let count = rd_u32(0) as usize;
    if count != ParamId::ALL.len() {
        return Err(format!(
            "it holds {count} parameters, this FMU has {}",
            ParamId::ALL.len()
        ));
    }
    let mut o = 8;
    let mut f = || {
        let v = f64::from_le_bytes(bytes[o..o + 8].try_into().expect("8 bytes"));
        o += 8;
        v
    };
    let mut params = Params::default();
    for &id in ParamId::ALL {
        params.set(id, f());
    }
    let x: [f64; 20] = std::array::from_fn(|_| f());
    let z: [f64; 4] = std::array::from_fn(|_| f());
    let zdot: [f64; 4] = std::array::from_fn(|_| f());
    let dz: [f64; 4] = std::array::from_fn(|_| f());
    let o = FIXED - 4 - 3 * 4 - 4;
    let Some(contact) = ContactSet::from_bits(bytes[o]) else {
        return Err(format!("invalid contact set {}", bytes[o]));
    };
    let liftoff = match bytes[o + 1] {
        0 => false,
        1 => true,
        v => return Err(format!("invalid tyre_liftoff flag {v}")),
    };
    let (road_profile, iso_class, road_seed) = (rd_i32(o + 4), rd_i32(o + 8), rd_i32(o + 12));
    let len = rd_u32(o + 16) as usize;
    // The statistics and the carry's flag follow the name, then the carry if the flag says so.
    let flag_at = o + 20 + len + STATS;
    let flag = bytes
        .get(flag_at..flag_at + 8)
        .map(|f| u64::from_le_bytes(f.try_into().expect("8 bytes")));
    let carried = match flag {
        Some(0) => false,
        Some(1) => true,
        Some(v) => return Err(format!("invalid carried node state flag {v}")),
        None => return Err("profile_file length does not match the buffer".into()),
    };
    if flag_at + 8 + if carried { CARRY } else { 0 } != bytes.len() {
        return Err("profile_file length does not match the buffer".into());
    }
    let profile_file = std::str::from_utf8(&bytes[o + 20..o + 20 + len])
        .map_err(|_| "profile_file is not UTF-8".to_string())?
        .to_string();
    let settings = Settings {
        road_profile,
        iso_class,
        road_seed,
        tyre_liftoff: liftoff,
        profile_file,
    };
    settings
        .validate()
        .or_else(|e| {
            if e.name == "profile_file" {
                Ok(())
            } else {
                Err(e)
            }
        })
        .map_err(|e| e.to_string())?;
    params.validate().map_err(|e| e.to_string())?;
    if let Some(i) = x
        .iter()
        .chain(&z)
        .chain(&zdot)
        .chain(&dz)
        .position(|v| !v.is_finite())
    {
        return Err(format!("value {i} of the state vector is not finite"));
    }
    let tail = &bytes[o + 20 + len..flag_at];
    let values: Vec<f64> = tail
        .chunks_exact(8)
        .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
        .collect();
    let stats_start = values[0];
    if !stats_start.is_finite() {
        return Err(format!("stats_start = {stats_start} is not finite"));
    }
    let stats = stats_from(&values[1..])?;
    Ok(TruckSnapshot {
        params,
        settings,
        contact,
        x,
        z,
        zdot,
        dz,
        stats_start,
        stats,
        carry: if carried {
            let v: Vec<f64> = bytes[flag_at + 8..]
                .chunks_exact(8)
                .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
                .collect();
            carry_from(&v)?
        } else {
            NodeCarry::NONE
        },
    })
}
