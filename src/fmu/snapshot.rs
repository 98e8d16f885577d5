//! The truck's part of an FMU state and its bytes (inside the layer's envelope, see
//! `fmi2::fmu_state`).
//!
//! Layout (little-endian): parameter count (u32), 4 zero bytes, parameters (f64 each, in
//! ParamId order), x (20 f64), z, ż (CS input derivatives) and dz (ME rate inputs), 4 f64
//! each, contact set (u8), tyre_liftoff (u8), 2 zero bytes, road_profile, iso_class,
//! road_seed (i32), profile_file length (u32) and its UTF-8 bytes.

use crate::model::{ParamId, Params, Settings};

/// Everything of the truck that an FMU state holds.
#[derive(Clone, Debug, PartialEq)]
pub struct TruckSnapshot {
    pub params: Params,
    pub settings: Settings,
    /// Tyres in contact, bit i: tyre i on the road.
    pub contact: u8,
    pub x: [f64; 20],
    pub z: [f64; 4],
    pub zdot: [f64; 4],
    pub dz: [f64; 4],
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
    b.extend_from_slice(&[s.contact, s.settings.tyre_liftoff as u8, 0, 0]);
    for v in [s.settings.road_profile, s.settings.iso_class, s.settings.road_seed] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    b.extend_from_slice(&(s.settings.profile_file.len() as u32).to_le_bytes());
    b.extend_from_slice(s.settings.profile_file.as_bytes());
}

/// Reads and checks the truck's bytes; every refusal says what is wrong.
pub fn decode(bytes: &[u8]) -> Result<TruckSnapshot, String> {
    if bytes.len() < FIXED {
        return Err(format!("the truck's part has {} bytes, at least {FIXED} expected", bytes.len()));
    }
    let rd_u32 = |o: usize| u32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes"));
    let rd_i32 = |o: usize| i32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes"));
    let count = rd_u32(0) as usize;
    if count != ParamId::ALL.len() {
        return Err(format!("it holds {count} parameters, this FMU has {}", ParamId::ALL.len()));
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
    let contact = bytes[o];
    if contact > 0b1111 {
        return Err(format!("invalid contact set {contact}"));
    }
    let liftoff = match bytes[o + 1] {
        0 => false,
        1 => true,
        v => return Err(format!("invalid tyre_liftoff flag {v}")),
    };
    let (road_profile, iso_class, road_seed) = (rd_i32(o + 4), rd_i32(o + 8), rd_i32(o + 12));
    let len = rd_u32(o + 16) as usize;
    if o + 20 + len != bytes.len() {
        return Err("profile_file length does not match the buffer".into());
    }
    let profile_file = std::str::from_utf8(&bytes[o + 20..]).map_err(|_| "profile_file is not UTF-8".to_string())?.to_string();
    let settings = Settings { road_profile, iso_class, road_seed, tyre_liftoff: liftoff, profile_file };
    settings.validate().or_else(|e| if e.name == "profile_file" { Ok(()) } else { Err(e) }).map_err(|e| e.to_string())?;
    params.validate().map_err(|e| e.to_string())?;
    if let Some(i) = x.iter().chain(&z).chain(&zdot).chain(&dz).position(|v| !v.is_finite()) {
        return Err(format!("value {i} of the state vector is not finite"));
    }
    Ok(TruckSnapshot { params, settings, contact, x, z, zdot, dz })
}
