//! FMU states: a copy of everything that determines an instance's future, kept by the
//! instance under the address the importer holds, and its portable byte form.
//!
//! Layout of the serialized form (little-endian):
//! ```text
//! 0   8  magic: the model's 8 bytes
//! 8   4  envelope format version (u32) = ENVELOPE_VERSION
//! 12  4  payload length in bytes (u32)
//! 16 16  interface fingerprint (2 × u64): refuses states of another model or version
//! 32  …  payload: mode (u8), stop-time-defined (u8), 6 zero bytes, start, time, stop (f64),
//!        then the model's own bytes (Model::encode)
//! end 8  FNV-1a 64 checksum of all preceding bytes
//! ```

use std::collections::HashMap;

use super::model::Model;
use super::variables::fnv1a;
use super::Mode;

pub const ENVELOPE_VERSION: u32 = 3;
const HEADER: usize = 32;
const FIXED: usize = 8 + 3 * 8;
const CHECKSUM_SEED: u64 = 0xcbf2_9ce4_8422_2325;

/// What an FMU state holds: the layer's part and the model's.
pub struct Snapshot<M: Model> {
    pub mode: Mode,
    pub start_time: f64,
    pub time: f64,
    pub stop_time: Option<f64>,
    pub model: M::Snapshot,
}

impl<M: Model> Clone for Snapshot<M> {
    fn clone(&self) -> Self {
        Snapshot {
            mode: self.mode,
            start_time: self.start_time,
            time: self.time,
            stop_time: self.stop_time,
            model: self.model.clone(),
        }
    }
}

impl<M: Model> Snapshot<M> {
    pub fn to_bytes(&self) -> Vec<u8> {
        let info = M::info();
        let mut payload = Vec::with_capacity(256);
        payload.push(self.mode as u8);
        payload.push(self.stop_time.is_some() as u8);
        payload.extend_from_slice(&[0; 6]);
        for v in [self.start_time, self.time, self.stop_time.unwrap_or(0.0)] {
            payload.extend_from_slice(&v.to_le_bytes());
        }
        M::encode(&self.model, &mut payload);
        let mut b = Vec::with_capacity(HEADER + payload.len() + 8);
        b.extend_from_slice(&info.state_magic);
        b.extend_from_slice(&ENVELOPE_VERSION.to_le_bytes());
        b.extend_from_slice(&(payload.len() as u32).to_le_bytes());
        for w in info.fingerprint {
            b.extend_from_slice(&w.to_le_bytes());
        }
        b.extend_from_slice(&payload);
        let sum = fnv1a(CHECKSUM_SEED, &b);
        b.extend_from_slice(&sum.to_le_bytes());
        b
    }

    /// Reads and checks a serialized state; every refusal says what is wrong.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, String> {
        let info = M::info();
        let id = info.model_identifier;
        let min = HEADER + FIXED + 8;
        if bytes.len() < min {
            return Err(format!(
                "serialized state too short: {} bytes, a {id} state has at least {min}",
                bytes.len()
            ));
        }
        if bytes[..8] != info.state_magic {
            return Err(format!(
                "serialized state is not a {id} state (wrong magic bytes)"
            ));
        }
        let rd_u32 = |o: usize| u32::from_le_bytes(bytes[o..o + 4].try_into().expect("4 bytes"));
        let rd_u64 = |o: usize| u64::from_le_bytes(bytes[o..o + 8].try_into().expect("8 bytes"));
        let rd_f64 = |o: usize| f64::from_le_bytes(bytes[o..o + 8].try_into().expect("8 bytes"));
        let version = rd_u32(8);
        if version != ENVELOPE_VERSION {
            return Err(format!("serialized state has format version {version}; this FMU reads version {ENVELOPE_VERSION}"));
        }
        let need = HEADER + rd_u32(12) as usize + 8;
        if bytes.len() != need {
            return Err(format!("serialized state has {} bytes, its header says {need}: truncated or not from this FMU", bytes.len()));
        }
        if [rd_u64(16), rd_u64(24)] != info.fingerprint {
            return Err(format!("serialized state was written by a different {id} version (interface fingerprint differs)"));
        }
        if rd_u64(need - 8) != fnv1a(CHECKSUM_SEED, &bytes[..need - 8]) {
            return Err("serialized state is corrupted (checksum mismatch)".into());
        }
        let o = HEADER;
        let mode = Mode::from_u8(bytes[o])
            .ok_or_else(|| format!("serialized state has an invalid mode byte {}", bytes[o]))?;
        let stop_defined = match bytes[o + 1] {
            0 => false,
            1 => true,
            v => {
                return Err(format!(
                    "serialized state has an invalid stop-time flag {v}"
                ))
            }
        };
        let (start_time, time, stop) = (rd_f64(o + 8), rd_f64(o + 16), rd_f64(o + 24));
        for (what, v) in [
            ("start time", start_time),
            ("time", time),
            ("stop time", stop),
        ] {
            if !v.is_finite() {
                return Err(format!("serialized state: {what} = {v} is not finite"));
            }
        }
        let model =
            M::decode(&bytes[o + FIXED..need - 8]).map_err(|e| format!("serialized state: {e}"))?;
        Ok(Snapshot {
            mode,
            start_time,
            time,
            stop_time: stop_defined.then_some(stop),
            model,
        })
    }
}

/// The FMU states an instance handed out, keyed by the address the importer holds.
pub struct Store<M: Model> {
    states: HashMap<usize, Box<Snapshot<M>>>,
}

impl<M: Model> Default for Store<M> {
    fn default() -> Self {
        Store {
            states: HashMap::new(),
        }
    }
}

impl<M: Model> Store<M> {
    pub fn len(&self) -> usize {
        self.states.len()
    }
    pub fn is_empty(&self) -> bool {
        self.states.is_empty()
    }
    pub fn get(&self, key: usize) -> Option<&Snapshot<M>> {
        self.states.get(&key).map(|b| &**b)
    }
    /// Stores `s` in `into` (a state of ours) or in a new slot; the key, or None if `into`
    /// is not ours.
    pub fn put(&mut self, s: Snapshot<M>, into: Option<usize>) -> Option<usize> {
        match into {
            Some(key) => {
                let slot = self.states.get_mut(&key)?;
                **slot = s;
                Some(key)
            }
            None => {
                let b = Box::new(s);
                let key = &*b as *const Snapshot<M> as usize;
                self.states.insert(key, b);
                Some(key)
            }
        }
    }
    pub fn remove(&mut self, key: usize) -> bool {
        self.states.remove(&key).is_some()
    }
}
