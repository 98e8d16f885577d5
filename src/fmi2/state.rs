//! FMU state: a copy of everything that determines the future of an instance, and its
//! portable byte form (little-endian, versioned, checksummed).
//!
//! Layout of format version 2:
//! ```text
//! 0   8  magic "TTRUCKS\0"
//! 8   4  format version (u32) = 1
//! 12  4  payload length in bytes (u32)
//! 16 16  interface fingerprint (2 × u64): refuses states of another model version
//! 32  …  payload: mode (u8), stop-time-defined (u8), 6 zero bytes,
//!        start, time, stop (f64), parameter count (u32), 4 zero bytes,
//!        parameters (f64 each, in ParamId order), x (20 f64), z (4 f64), ż (4 f64),
//!        contact mask (u8), tyre_liftoff (u8), 2 zero bytes, road_profile, iso_class,
//!        road_seed (i32), profile_file length (u32) and UTF-8 bytes
//! end 8  FNV-1a 64 checksum of all preceding bytes
//! ```

use super::variables::{fingerprint, fnv1a};
use super::Mode;
use crate::model::{ParamId, Params, Settings};

/// Everything an FMU state holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    pub mode: Mode,
    pub params: Params,
    pub settings: Settings,
    /// Contact mode, bit i: tyre i on the road.
    pub mask: u8,
    pub x: [f64; 20],
    pub z: [f64; 4],
    pub zdot: [f64; 4],
    pub start_time: f64,
    pub time: f64,
    pub stop_time: Option<f64>,
}

const MAGIC: &[u8; 8] = b"TTRUCKS\0";
pub const FORMAT_VERSION: u32 = 2;
const HEADER: usize = 32;
const CHECKSUM_SEED: u64 = 0xcbf2_9ce4_8422_2325;

fn fixed_payload_len() -> usize {
    8 + 3 * 8 + 8 + 8 * ParamId::ALL.len() + 8 * (20 + 4 + 4) + 4 + 3 * 4 + 4
}

impl Snapshot {
    fn payload_len(&self) -> usize {
        fixed_payload_len() + self.settings.profile_file.len()
    }

    /// Size of the serialized form, bytes.
    pub fn serialized_len(&self) -> usize {
        HEADER + self.payload_len() + 8
    }
}

impl Snapshot {
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = Vec::with_capacity(self.serialized_len());
        b.extend_from_slice(MAGIC);
        b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        b.extend_from_slice(&(self.payload_len() as u32).to_le_bytes());
        for w in fingerprint() {
            b.extend_from_slice(&w.to_le_bytes());
        }
        b.push(self.mode as u8);
        b.push(self.stop_time.is_some() as u8);
        b.extend_from_slice(&[0; 6]);
        for v in [self.start_time, self.time, self.stop_time.unwrap_or(0.0)] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        b.extend_from_slice(&(ParamId::ALL.len() as u32).to_le_bytes());
        b.extend_from_slice(&[0; 4]);
        for &id in ParamId::ALL {
            b.extend_from_slice(&self.params.get(id).to_le_bytes());
        }
        for v in self.x.iter().chain(&self.z).chain(&self.zdot) {
            b.extend_from_slice(&v.to_le_bytes());
        }
        b.extend_from_slice(&[self.mask, self.settings.tyre_liftoff as u8, 0, 0]);
        for v in [self.settings.road_profile, self.settings.iso_class, self.settings.road_seed] {
            b.extend_from_slice(&v.to_le_bytes());
        }
        b.extend_from_slice(&(self.settings.profile_file.len() as u32).to_le_bytes());
        b.extend_from_slice(self.settings.profile_file.as_bytes());
        let sum = fnv1a(CHECKSUM_SEED, &b);
        b.extend_from_slice(&sum.to_le_bytes());
        debug_assert_eq!(b.len(), self.serialized_len());
        b
    }

    /// Reads and checks a serialized state; every refusal says what is wrong.
    pub fn from_bytes(bytes: &[u8]) -> Result<Snapshot, String> {
        let min = HEADER + fixed_payload_len() + 8;
        if bytes.len() < HEADER {
            return Err(format!("serialized state too short: {} bytes, a TimberTruck state has at least {min}", bytes.len()));
        }
        if &bytes[..8] != MAGIC {
            return Err("serialized state is not a TimberTruck state (wrong magic bytes)".into());
        }
        let rd_u32 = |o: usize| u32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes"));
        let rd_u64 = |o: usize| u64::from_le_bytes(bytes[o..o + 8].try_into().expect("8 bytes"));
        let version = rd_u32(8);
        if version != FORMAT_VERSION {
            return Err(format!("serialized state has format version {version}; this FMU reads version {FORMAT_VERSION}"));
        }
        let need = HEADER + rd_u32(12) as usize + 8;
        if bytes.len() < min || bytes.len() != need {
            return Err(format!("serialized state has {} bytes, its header says {need}: truncated or not from this FMU", bytes.len()));
        }
        if [rd_u64(16), rd_u64(24)] != fingerprint() {
            return Err("serialized state was written by a different TimberTruck version (interface fingerprint differs)".into());
        }
        let sum = rd_u64(need - 8);
        if sum != fnv1a(CHECKSUM_SEED, &bytes[..need - 8]) {
            return Err("serialized state is corrupted (checksum mismatch)".into());
        }
        let mut o = HEADER;
        let mode = Mode::from_u8(bytes[o]).ok_or_else(|| format!("serialized state has an invalid mode byte {}", bytes[o]))?;
        let stop_defined = match bytes[o + 1] {
            0 => false,
            1 => true,
            v => return Err(format!("serialized state has an invalid stop-time flag {v}")),
        };
        o += 8;
        let mut f = || {
            let v = f64::from_le_bytes(bytes[o..o + 8].try_into().expect("8 bytes"));
            o += 8;
            v
        };
        let (start_time, time, stop) = (f(), f(), f());
        f(); // the parameter-count word, checked below
        let mut params = Params::default();
        for &id in ParamId::ALL {
            params.set(id, f());
        }
        let x: [f64; 20] = std::array::from_fn(|_| f());
        let z: [f64; 4] = std::array::from_fn(|_| f());
        let zdot: [f64; 4] = std::array::from_fn(|_| f());
        let o = HEADER + fixed_payload_len() - 4 - 3 * 4 - 4;
        let mask = bytes[o];
        if mask > 0b1111 {
            return Err(format!("serialized state has an invalid contact mask {mask}"));
        }
        let liftoff = match bytes[o + 1] {
            0 => false,
            1 => true,
            v => return Err(format!("serialized state has an invalid tyre_liftoff flag {v}")),
        };
        let rd_i32 = |o: usize| i32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes"));
        let (road_profile, iso_class, road_seed) = (rd_i32(o + 4), rd_i32(o + 8), rd_i32(o + 12));
        let len = rd_u32(o + 16) as usize;
        if o + 20 + len != need - 8 {
            return Err("serialized state: profile_file length does not match the buffer".into());
        }
        let profile_file = std::str::from_utf8(&bytes[o + 20..o + 20 + len])
            .map_err(|_| "serialized state: profile_file is not UTF-8".to_string())?
            .to_string();
        let settings = Settings { road_profile, iso_class, road_seed, tyre_liftoff: liftoff, profile_file };
        settings.validate().or_else(|e| if e.name == "profile_file" { Ok(()) } else { Err(e) }).map_err(|e| format!("serialized state: {e}"))?;
        let count = rd_u32(HEADER + 32) as usize;
        if count != ParamId::ALL.len() {
            return Err(format!("serialized state holds {count} parameters, this FMU has {}", ParamId::ALL.len()));
        }
        params.validate().map_err(|e| format!("serialized state: {e}"))?;
        for (what, v) in [("start time", start_time), ("time", time), ("stop time", stop)] {
            if !v.is_finite() {
                return Err(format!("serialized state: {what} = {v} is not finite"));
            }
        }
        if let Some(i) = x.iter().chain(&z).chain(&zdot).position(|v| !v.is_finite()) {
            return Err(format!("serialized state: value {i} of the state vector is not finite"));
        }
        Ok(Snapshot { mode, params, settings, mask, x, z, zdot, start_time, time, stop_time: stop_defined.then_some(stop) })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Snapshot {
        Snapshot {
            mode: Mode::StepComplete,
            params: Params { load_fraction: 0.5, Vx: 12.5, ..Params::default() },
            settings: Settings { road_profile: 6, profile_file: "roads/E4 km 12.csv".into(), ..Settings::default() },
            mask: 0b1011,
            x: std::array::from_fn(|i| i as f64 * 1e-3 - 0.004),
            z: [0.01, 0.0, -0.02, 0.03],
            zdot: [0.0, 0.5, 0.0, 0.0],
            start_time: 0.0,
            time: 1.234,
            stop_time: Some(8.0),
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let s = sample();
        let b = s.to_bytes();
        assert_eq!(b.len(), s.serialized_len());
        assert_eq!(Snapshot::from_bytes(&b).unwrap(), s);
    }

    #[test]
    fn every_single_byte_corruption_is_refused() {
        let b = sample().to_bytes();
        for i in 0..b.len() {
            let mut c = b.clone();
            c[i] ^= 0x5a;
            assert!(Snapshot::from_bytes(&c).is_err(), "flipping byte {i} was not detected");
        }
        for n in [0, 7, 31, 32, b.len() - 1] {
            let e = Snapshot::from_bytes(&b[..n]).unwrap_err();
            assert!(e.contains("short") || e.contains("truncated") || e.contains("magic"), "{e}");
        }
        let mut longer = b.clone();
        longer.push(0);
        assert!(Snapshot::from_bytes(&longer).is_err());
    }
}
