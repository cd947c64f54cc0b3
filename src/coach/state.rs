//! A coach's state as plain data, and its one byte format: versioned, pointer-free,
//! checksummed, and validated here, in one place, before anything is applied.
//!
//! ```text
//! offset  size  content
//!      0     8  magic, chosen by the caller's framing (the FMI 2.0 layer: "RRFMU2ST")
//!      8     2  format version (little endian), currently 2
//!     10     1  the caller's state byte (the FMI 2.0 layer: its state machine's state),
//!               which also says where the coach was in its life
//!     11     1  flags: bit 0 = stop time defined, bit 1 = a continuous-time block
//!               follows the ride drive (a coach whose host integrates its states)
//!     12     4  number of f64 values that follow (little endian)
//!     16  8*n  the values, little endian, in `CoachState::floats` order
//!   16+8n    4  length m of the ride-drive block (little endian)
//!   20+8n    m  the ride drive: track source with its state (the random rail's
//!               generator and kept history, the profile's delay line), distance,
//!               comfort statistics ([`RideDrive::to_bytes`], tagged and checked)
//!            (bit 1 only) 4 bytes length k, then k bytes: the continuous-time part
//!               ([`crate::coach::continuous`]: comfort integrals and completed blocks,
//!               the random rail's kept copy, the last completed step's time)
//! end - 8    8  FNV-1a 64 checksum of all bytes before it
//! ```
//!
//! Compatibility: this is the layout railride has written since format version 2 (its
//! first FMU with track sources), byte for byte, so a state serialized by an earlier
//! release of that format restores bit for bit. Version 1 (no track source, no comfort
//! statistics) is refused with its version named: its instance could not continue a
//! track-driven ride. Values are stored bit for bit, so a restore is exact. The
//! continuous-time block came with Model Exchange; a stepping coach never writes it, so
//! its bytes did not change, and a reader of an earlier release refuses a state with it
//! (unknown flag) rather than misreading it.

use super::quantities::{Input, IntegerParameter, Parameter, SPEED_RANGE_M_PER_S};
use super::{Coach, Experiment, Lifecycle, Ramp, TrackParams};
use crate::coach::continuous::ContinuousPart;
use crate::coach::continuous::ContinuousSaved;
use crate::error::{Error, Range};
use crate::model::matrices::{N_AXLES, Vehicle};
use crate::model::params::{N_PARAMETERS, PARAMETERS, VehicleParams};
use crate::model::parts::{Axle, Bogie};
use crate::ride::RideDrive;
use crate::sim::stepper::{Inputs, Snapshot, damping_factor_range, step_range, zeta_range};
use crate::sim::system::FORCE;
use crate::sim::{NU, NX};
use crate::snapshot::fnv1a;
use crate::track::TrackSourceKind;

/// Current format version.
pub const VERSION: u16 = 2;
const HEADER: usize = 16;
/// Number of f64 values in version 2.
pub const N_FLOATS: usize = N_PARAMETERS + 4 + NX + NU + 2 + NU + 2 + 2 + 5 + 2 + N_AXLES;
/// Size of a version-2 state in bytes without the ride-drive block (whose length
/// depends on the source: a few hundred bytes, about 28 kB for the random rail).
pub const FIXED_SIZE: usize = HEADER + 8 * N_FLOATS + 4 + 8;

/// The caller's part of the bytes: its magic and its state byte.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Frame {
    /// Eight bytes that say whose state this is.
    pub magic: [u8; 8],
    /// The caller's state (for the FMI layers, their state machine's state).
    pub state: u8,
}

/// Everything a coach needs to continue exactly where it was, but where it is in its
/// life, which the caller's framing carries.
#[derive(Debug, Clone, PartialEq)]
pub struct CoachState {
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
    pub leading: Ramp,
    /// `track.eta_1..4` as set.
    pub axle_heights_m: [f64; N_AXLES],
    /// Track source state, distance, comfort statistics.
    pub drive: RideDrive,
    /// The continuous-time part, for a coach whose host integrates its states.
    pub continuous: Option<ContinuousSaved>,
}

fn bad(why: impl std::fmt::Display) -> Error {
    Error::Argument(format!("serialized FMU state rejected: {why}"))
}

impl CoachState {
    fn floats(&self) -> Vec<f64> {
        let mut v: Vec<f64> = PARAMETERS.iter().map(|p| p.value(&self.params)).collect();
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
        v.extend_from_slice(&[self.leading.value, self.leading.rate]);
        v.extend_from_slice(&self.axle_heights_m);
        debug_assert_eq!(v.len(), N_FLOATS);
        v
    }

    /// The bytes of this state in `frame`.
    pub fn encode(&self, frame: Frame) -> Vec<u8> {
        let drive = self.drive.to_bytes();
        let continuous = self.continuous.as_ref().map(ContinuousSaved::to_bytes);
        let mut out = Vec::with_capacity(FIXED_SIZE + drive.len());
        out.extend_from_slice(&frame.magic);
        out.extend_from_slice(&VERSION.to_le_bytes());
        out.push(frame.state);
        out.push(u8::from(self.stop_time_s.is_some()) | u8::from(continuous.is_some()) << 1);
        out.extend_from_slice(&(N_FLOATS as u32).to_le_bytes());
        for x in self.floats() {
            out.extend_from_slice(&x.to_le_bytes());
        }
        out.extend_from_slice(&(drive.len() as u32).to_le_bytes());
        out.extend_from_slice(&drive);
        if let Some(block) = continuous {
            out.extend_from_slice(&(block.len() as u32).to_le_bytes());
            out.extend_from_slice(&block);
        }
        let sum = fnv1a(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    /// Parses and checks `bytes` framed with `magic`; returns the state and the caller's
    /// state byte (for the caller to check). Nothing is applied anywhere.
    pub fn decode(bytes: &[u8], magic: &[u8; 8]) -> Result<(CoachState, u8), Error> {
        if bytes.len() < HEADER + 8 {
            return Err(bad(format!(
                "{} bytes is shorter than the header",
                bytes.len()
            )));
        }
        if bytes[..8] != magic[..] {
            return Err(bad(format!(
                "it does not start with {}",
                String::from_utf8_lossy(magic)
            )));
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
        let flags = bytes[11];
        if flags > 3 {
            return Err(bad(format!("unknown flags {flags:#x}")));
        }
        let drive_end = floats_end + 4 + m;
        // with bit 1 the continuous-time block follows the drive, with its length
        let k = if flags & 2 == 0 {
            None
        } else {
            bytes
                .get(drive_end..drive_end + 4)
                .map(|b| u32::from_le_bytes(b.try_into().expect("4 bytes")) as usize)
                .filter(|k| *k <= bytes.len())
        };
        let expected = match (flags & 2 == 0, k) {
            (true, _) => Some(FIXED_SIZE + m),
            (false, Some(k)) => Some(FIXED_SIZE + m + 4 + k),
            (false, None) => None,
        };
        if expected != Some(bytes.len()) {
            return Err(bad(format!(
                "{} bytes, a ride-drive block of {m} bytes{} makes {}",
                bytes.len(),
                if flags & 2 == 0 {
                    ""
                } else {
                    " and a continuous-time block"
                },
                expected.map_or("more".to_string(), |n| n.to_string())
            )));
        }
        let (body, sum) = bytes.split_at(bytes.len() - 8);
        if fnv1a(body) != u64::from_le_bytes(sum.try_into().expect("8 bytes")) {
            return Err(bad("checksum mismatch (corrupt data)"));
        }
        let drive = RideDrive::from_bytes(&body[floats_end + 4..drive_end]).map_err(bad)?;
        let continuous = match k {
            None => None,
            Some(_) => Some(
                ContinuousSaved::from_bytes(&body[drive_end + 4..], drive.source()).map_err(bad)?,
            ),
        };
        let state_byte = bytes[10];
        let f: Vec<f64> = body[HEADER..floats_end]
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect();
        if let Some(i) = f.iter().position(|x| !x.is_finite()) {
            return Err(bad(format!("value {i} is not finite")));
        }
        let mut params = VehicleParams::default();
        for (p, x) in PARAMETERS.iter().zip(f.iter()) {
            *p.value_mut(&mut params) = *x;
        }
        Vehicle::new(&params).map_err(bad)?;
        let mut k = N_PARAMETERS;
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
        let leading = Ramp {
            value: leading[0],
            rate: leading[1],
        };
        let axle_heights_m: [f64; N_AXLES] = take(N_AXLES).try_into().expect("4");
        let check = |name: &str, v: f64, r: Range| Error::check(name, v, r).map_err(bad);
        check(Parameter::Speed.name(), speed, SPEED_RANGE_M_PER_S)?;
        check(Parameter::ZetaC.name(), zeta, zeta_range())?;
        check("last step size", last_step_s, step_range())?;
        for d in damping_factor {
            check("suspension.damping_factor", d, damping_factor_range())?;
        }
        // the track heights as set and the forces within the ranges a setter allows
        for a in Axle::ALL {
            let input = Input::AxleHeight(a);
            check(input.name(), axle_heights_m[a.index()], input.range())?;
        }
        for b in Bogie::ALL {
            let input = Input::Force(b);
            check(input.name(), linear[FORCE + b.index()], input.range())?;
        }
        if flags & 1 == 1 && stop < start {
            return Err(bad(format!(
                "stop time {stop} s is before the start time {start} s"
            )));
        }
        let [source, amplitude_m, wavelength_m, roughness_rad_m, seed] = track_values;
        for (p, v) in [
            (IntegerParameter::TrackSource, source),
            (IntegerParameter::Seed, seed),
        ] {
            check(p.name(), v, p.range())?;
        }
        if source.fract() != 0.0 || seed.fract() != 0.0 {
            return Err(bad("track.source or track.seed is not an integer"));
        }
        for (p, v) in [
            (Parameter::HarmonicAmplitude, amplitude_m),
            (Parameter::HarmonicWavelength, wavelength_m),
            (Parameter::Roughness, roughness_rad_m),
        ] {
            check(p.name(), v, p.range())?;
        }
        let track = TrackParams {
            source: TrackSourceKind::ALL[source as usize - 1],
            amplitude_m,
            wavelength_m,
            roughness_rad_m,
            seed: seed as i32,
        };
        if drive.kind() != track.source {
            return Err(bad(format!(
                "the ride drive is a {} source, track.source says {}",
                drive.kind().name(),
                track.source.name()
            )));
        }
        let decoded = CoachState {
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
            axle_heights_m,
            drive,
            continuous,
        };
        Ok((decoded, state_byte))
    }
}

impl Coach {
    /// The coach's state as plain data. Before the run the drive saved is the one the
    /// coach would ride with its current parameters (the drive is rebuilt from them when
    /// the coach is put at rest).
    pub fn save(&self) -> CoachState {
        let drive = match self.lifecycle {
            Lifecycle::Running | Lifecycle::Initializing { at_rest: true } => self.drive.clone(),
            _ => self
                .track
                .drive(&self.params)
                .unwrap_or_else(|_| self.drive.clone()),
        };
        let continuous = self.continuous.as_ref().map(|part| match self.lifecycle {
            Lifecycle::Running | Lifecycle::Initializing { at_rest: true } => part.saved(),
            // before the run the part is started afresh with the drive
            _ => ContinuousPart::new(self.experiment.start_s, drive.axles().offsets_m()[3]).saved(),
        });
        CoachState {
            params: self.params.clone(),
            speed_m_per_s: self.speed_m_per_s,
            start_time_s: self.experiment.start_s,
            stop_time_s: self.experiment.stop_s,
            sim: self.sim.snapshot(),
            track: self.track,
            leading: self.leading,
            axle_heights_m: self.axle_heights_m,
            drive,
            continuous,
        }
    }

    /// Restores a decoded state at the given point of its life. A state saved before the
    /// run is put at rest again when next read or started, as the coach it came from
    /// would have been.
    pub fn restore(&mut self, saved: &CoachState, lifecycle: Lifecycle) {
        if saved.params != self.sim.vehicle().params {
            let vehicle = Vehicle::new(&saved.params).expect("decode validated the parameters");
            self.sim.set_vehicle(vehicle);
        }
        self.params = saved.params.clone();
        self.speed_m_per_s = saved.speed_m_per_s;
        self.experiment = Experiment {
            start_s: saved.start_time_s,
            stop_s: saved.stop_time_s,
        };
        self.sim.restore(&saved.sim);
        self.track = saved.track;
        self.leading = saved.leading;
        self.axle_heights_m = saved.axle_heights_m;
        self.drive = saved.drive.clone();
        self.continuous = saved
            .continuous
            .as_ref()
            .map(|c| Box::new(ContinuousPart::restored(c)));
        self.lifecycle = match lifecycle {
            Lifecycle::Initializing { .. } => Lifecycle::Initializing { at_rest: false },
            other => other,
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MAGIC: [u8; 8] = *b"RRTESTST";

    fn sample() -> CoachState {
        let mut coach = Coach::new();
        coach.setup_experiment(0.0, Some(10.0)).unwrap();
        coach.start().unwrap();
        coach.step(0.0, 1e-3).unwrap();
        coach.save()
    }

    #[test]
    fn round_trip_is_exact() {
        let s = sample();
        let bytes = s.encode(Frame {
            magic: MAGIC,
            state: 3,
        });
        assert!(bytes.len() > FIXED_SIZE);
        assert_eq!(CoachState::decode(&bytes, &MAGIC).unwrap(), (s, 3));
    }

    #[test]
    fn every_single_bit_flip_and_truncation_is_rejected() {
        let bytes = sample().encode(Frame {
            magic: MAGIC,
            state: 3,
        });
        for i in 0..bytes.len() {
            for bit in 0..8 {
                let mut b = bytes.clone();
                b[i] ^= 1 << bit;
                assert!(
                    CoachState::decode(&b, &MAGIC).is_err(),
                    "byte {i} bit {bit}"
                );
            }
        }
        for len in 0..bytes.len() {
            assert!(CoachState::decode(&bytes[..len], &MAGIC).is_err());
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(CoachState::decode(&longer, &MAGIC).is_err());
        let mut v1 = bytes;
        v1[8] = 1;
        let refused = CoachState::decode(&v1, &MAGIC).unwrap_err().to_string();
        assert!(refused.contains("format version 1"), "{refused}");
    }
}
