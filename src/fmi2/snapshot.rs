//! The byte format of a saved FMU state: versioned, pointer-free, checksummed.
//!
//! ```text
//! offset  size  content
//!      0     8  magic "RRFMU2ST"
//!      8     2  format version (little endian), currently 2
//!     10     1  FMI state-machine state
//!     11     1  flags: bit 0 = stop time defined
//!     12     4  number of f64 values that follow (little endian)
//!     16  8*n  the values, little endian, in `Saved::floats` order
//!   16+8n    4  length m of the ride-drive block (little endian)
//!   20+8n    m  the ride drive: track source with its state (the random rail's
//!               generator and kept history, the profile's delay line), distance,
//!               comfort statistics ([`RideDrive::to_bytes`], tagged and checked)
//! 20+8n+m    8  FNV-1a 64 checksum of all bytes before it
//! ```
//!
//! Version 1 (no track source, no comfort statistics) is refused with its version
//! named: its instance could not continue a track-driven ride.
//!
//! Values are stored bit for bit, so a restore is exact. Decoding checks everything
//! (length, magic, version, checksum, state, parameter validity, ranges) before the
//! caller changes anything.

use crate::error::Error;
use crate::fmi2::FmiError;
use crate::fmi2::machine::State;
use crate::fmi2::model::TrackParams;
use crate::fmi2::variables::{Binding, speed_range, table};
use crate::model::matrices::Vehicle;
use crate::model::params::VehicleParams;
use crate::ride::RideDrive;
use crate::sim::stepper::{Inputs, Snapshot, damping_factor_range, step_range, zeta_range};
use crate::sim::{NU, NX};
use crate::track::TrackSourceKind;

/// Magic bytes at the start of every saved state.
pub const MAGIC: [u8; 8] = *b"RRFMU2ST";
/// Current format version.
pub const VERSION: u16 = 2;
const HEADER: usize = 16;
const N_PARAMS: usize = 22;
/// Number of f64 values in version 2.
pub const N_FLOATS: usize = N_PARAMS + 4 + NX + NU + 2 + NU + 2 + 2 + 5 + 2 + 4;
/// Size of a version-2 saved state in bytes without the ride-drive block (whose length
/// depends on the source: a few hundred bytes, about 28 kB for the random rail).
pub const FIXED_SIZE: usize = HEADER + 8 * N_FLOATS + 4 + 8;

/// Everything an FMU instance needs to continue exactly where it was.
#[derive(Debug, Clone, PartialEq)]
pub struct Saved {
    /// State-machine state.
    pub machine: State,
    /// Vehicle parameters.
    pub params: VehicleParams,
    /// Running speed [m/s].
    pub speed_m_per_s: f64,
    /// Experiment start time \[s\].
    pub start_time_s: f64,
    /// Experiment stop time \[s\], if defined.
    pub stop_time_s: Option<f64>,
    /// The simulator's data.
    pub sim: Snapshot,
    /// Track source parameters.
    pub track: TrackParams,
    /// `track.eta` and its rate.
    pub leading: (f64, f64),
    /// `track.eta_1..4` as set by the master.
    pub external_eta: [f64; 4],
    /// Track source state, distance, comfort statistics.
    pub drive: RideDrive,
}

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    })
}

impl Saved {
    fn floats(&self) -> Vec<f64> {
        let mut v: Vec<f64> = self.params.named_values().iter().map(|(_, x)| *x).collect();
        v.push(self.speed_m_per_s);
        v.push(self.start_time_s);
        v.push(self.stop_time_s.unwrap_or(0.0));
        v.push(self.sim.zeta_c);
        v.extend_from_slice(&self.sim.state);
        v.extend_from_slice(&self.sim.inputs.linear);
        v.extend_from_slice(&self.sim.inputs.damping_factor);
        v.extend_from_slice(&self.sim.rates);
        v.extend_from_slice(&self.sim.factor_rates);
        v.push(self.sim.time_s);
        v.push(self.sim.last_step_s);
        v.push(f64::from(self.track.source_value()));
        v.push(self.track.amplitude_m);
        v.push(self.track.wavelength_m);
        v.push(self.track.roughness_rad_m);
        v.push(f64::from(self.track.seed));
        v.extend_from_slice(&[self.leading.0, self.leading.1]);
        v.extend_from_slice(&self.external_eta);
        debug_assert_eq!(v.len(), N_FLOATS);
        v
    }

    /// The bytes of this state.
    pub fn encode(&self) -> Vec<u8> {
        let drive = self.drive.to_bytes();
        let mut out = Vec::with_capacity(FIXED_SIZE + drive.len());
        out.extend_from_slice(&MAGIC);
        out.extend_from_slice(&VERSION.to_le_bytes());
        out.push(self.machine as u8);
        out.push(u8::from(self.stop_time_s.is_some()));
        out.extend_from_slice(&(N_FLOATS as u32).to_le_bytes());
        for x in self.floats() {
            out.extend_from_slice(&x.to_le_bytes());
        }
        out.extend_from_slice(&(drive.len() as u32).to_le_bytes());
        out.extend_from_slice(&drive);
        let sum = fnv1a(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// Parses and checks `bytes`; nothing is applied anywhere.
    pub fn decode(bytes: &[u8]) -> Result<Saved, FmiError> {
        let bad = |why: String| FmiError(format!("serialized FMU state rejected: {why}"));
        if bytes.len() < HEADER + 8 {
            return Err(bad(format!(
                "{} bytes is shorter than the header",
                bytes.len()
            )));
        }
        if bytes[..8] != MAGIC {
            return Err(bad("it does not start with RRFMU2ST".into()));
        }
        let version = u16::from_le_bytes([bytes[8], bytes[9]]);
        if version != VERSION {
            return Err(bad(format!(
                "format version {version}, this FMU reads {VERSION}"
            )));
        }
        if bytes.len() < FIXED_SIZE {
            return Err(bad(format!(
                "{} bytes, version {VERSION} has at least {FIXED_SIZE}",
                bytes.len()
            )));
        }
        let n = u32::from_le_bytes(bytes[12..16].try_into().expect("4 bytes")) as usize;
        if n != N_FLOATS {
            return Err(bad(format!("{n} values, version {VERSION} has {N_FLOATS}")));
        }
        let floats_end = HEADER + 8 * N_FLOATS;
        let m = u32::from_le_bytes(
            bytes[floats_end..floats_end + 4]
                .try_into()
                .expect("4 bytes"),
        ) as usize;
        if bytes.len() != FIXED_SIZE + m {
            return Err(bad(format!(
                "{} bytes, a ride-drive block of {m} bytes makes {}",
                bytes.len(),
                FIXED_SIZE + m
            )));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        if fnv1a(body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
            return Err(bad("checksum mismatch (corrupt data)".into()));
        }
        let drive =
            RideDrive::from_bytes(&body[floats_end + 4..]).map_err(|e| bad(e.to_string()))?;
        let machine = State::from_u8(bytes[10])
            .filter(|s| !matches!(s, State::Error | State::Fatal | State::StepInProgress))
            .ok_or_else(|| bad(format!("state byte {} is not a savable state", bytes[10])))?;
        let flags = bytes[11];
        if flags > 1 {
            return Err(bad(format!("unknown flags {flags:#x}")));
        }
        let f: Vec<f64> = body[HEADER..floats_end]
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect();
        if let Some(i) = f.iter().position(|x| !x.is_finite()) {
            return Err(bad(format!("value {i} is not finite")));
        }
        let mut params = VehicleParams::default();
        let names: Vec<&str> = params.named_values().iter().map(|(n, _)| *n).collect();
        for (name, x) in names.iter().zip(f.iter()) {
            *params.value_mut(name).expect("own field names") = *x;
        }
        Vehicle::new(&params).map_err(|e| bad(e.to_string()))?;
        let mut k = N_PARAMS;
        let mut take = |m: usize| {
            let s = &f[k..k + m];
            k += m;
            s
        };
        let speed = take(1)[0];
        let start = take(1)[0];
        let stop = take(1)[0];
        let zeta = take(1)[0];
        let state: [f64; NX] = take(NX).try_into().expect("NX");
        let linear: [f64; NU] = take(NU).try_into().expect("NU");
        let damping_factor: [f64; 2] = take(2).try_into().expect("2");
        let rates: [f64; NU] = take(NU).try_into().expect("NU");
        let factor_rates: [f64; 2] = take(2).try_into().expect("2");
        let time_s = take(1)[0];
        let last_step_s = take(1)[0];
        let track_values: [f64; 5] = take(5).try_into().expect("5");
        let leading = take(2);
        let leading = (leading[0], leading[1]);
        let external_eta: [f64; 4] = take(4).try_into().expect("4");
        let check =
            |name: &str, v: f64, r| Error::check(name, v, r).map_err(|e| bad(e.to_string()));
        check("vehicle.speed", speed, speed_range())?;
        check("suspension.zeta_c", zeta, zeta_range())?;
        check("last step size", last_step_s, step_range())?;
        for d in damping_factor {
            check("suspension.damping_factor", d, damping_factor_range())?;
        }
        // the track inputs (as the master set them) and forces within the ranges
        // fmi2SetReal allows
        for var in table() {
            if let (Binding::Linear(j), Some(range)) = (var.binding, var.range) {
                let v = if j < 4 { external_eta[j] } else { linear[j] };
                check(&var.name, v, range)?;
            }
        }
        if flags & 1 == 1 && stop < start {
            return Err(bad(format!(
                "stop time {stop} s is before the start time {start} s"
            )));
        }
        let source = track_values[0];
        check(
            "track.source",
            source,
            crate::fmi2::track_vars::source_range(),
        )?;
        check(
            "track.seed",
            track_values[4],
            crate::fmi2::track_vars::seed_range(),
        )?;
        if source.fract() != 0.0 || track_values[4].fract() != 0.0 {
            return Err(bad("track.source or track.seed is not an integer".into()));
        }
        let track = TrackParams {
            source: TrackSourceKind::ALL[source as usize - 1],
            amplitude_m: track_values[1],
            wavelength_m: track_values[2],
            roughness_rad_m: track_values[3],
            seed: track_values[4] as i32,
        };
        if drive.kind() != track.source {
            return Err(bad(format!(
                "the ride drive is a {} source, track.source says {}",
                drive.kind().name(),
                track.source.name()
            )));
        }
        Ok(Saved {
            machine,
            params,
            speed_m_per_s: speed,
            start_time_s: start,
            stop_time_s: (flags & 1 == 1).then_some(stop),
            sim: Snapshot {
                zeta_c: zeta,
                state,
                inputs: Inputs {
                    linear,
                    damping_factor,
                },
                rates,
                factor_rates,
                time_s,
                last_step_s,
            },
            track,
            leading,
            external_eta,
            drive,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Saved {
        let mut state = [0.0; NX];
        state[3] = 1.25e-3;
        Saved {
            machine: State::StepComplete,
            params: VehicleParams::default(),
            speed_m_per_s: 50.0,
            start_time_s: 0.0,
            stop_time_s: Some(10.0),
            sim: Snapshot {
                zeta_c: 0.2,
                state,
                inputs: Inputs::default(),
                rates: [0.0; NU],
                factor_rates: [0.0; 2],
                time_s: 1.5,
                last_step_s: 1e-3,
            },
            track: TrackParams::default(),
            leading: (0.0, 0.0),
            external_eta: [0.0; 4],
            drive: TrackParams::default()
                .drive(&VehicleParams::default())
                .unwrap(),
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let s = sample();
        let bytes = s.encode();
        assert!(bytes.len() > FIXED_SIZE);
        assert_eq!(Saved::decode(&bytes).unwrap(), s);
    }

    #[test]
    fn every_single_bit_flip_and_truncation_is_rejected() {
        let bytes = sample().encode();
        for i in 0..bytes.len() {
            for bit in 0..8 {
                let mut b = bytes.clone();
                b[i] ^= 1 << bit;
                assert!(Saved::decode(&b).is_err(), "byte {i} bit {bit}");
            }
        }
        for len in 0..bytes.len() {
            assert!(Saved::decode(&bytes[..len]).is_err());
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(Saved::decode(&longer).is_err());
        let mut v1 = bytes;
        v1[8] = 1;
        assert!(Saved::decode(&v1).unwrap_err().0.contains("version 1"));
    }
}
