//! The continuous part of a saved coach state: the block that flag bit 1 of the coach's
//! byte format announces ([`crate::coach::state`]). A stepping coach has no such block,
//! so its bytes are those of format version 2 as they were.
//!
//! ```text
//! tag "RCT1", then: committed time f64, comfort integrals (tagged, see
//! crate::ride::integrals), rail rewind (tagged, see crate::track::rewind)
//! ```

use super::ContinuousPart;
use crate::error::{Error, Range};
use crate::ride::integrals::IntegralComfort;
use crate::snapshot::{ByteReader, ByteWriter};
use crate::track::{Rewind, TrackSource};

const SNAPSHOT_TAG: &[u8; 4] = b"RCT1";

/// What a coach in continuous time saves beyond a stepping coach: the comfort
/// integrals and completed blocks, the random rail's kept copy and the time of the last
/// completed integrator step or event.
#[derive(Debug, Clone, PartialEq)]
pub struct ContinuousSaved {
    stats: IntegralComfort,
    rewind: Rewind,
    committed_s: f64,
}

impl ContinuousSaved {
    /// Bit-exact bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = ByteWriter::new(SNAPSHOT_TAG);
        w.f64(self.committed_s)
            .bytes(&self.stats.to_bytes())
            .bytes(&self.rewind.to_bytes());
        w.finish()
    }

    /// Parses and checks bytes made by [`Self::to_bytes`]; `source` is the ride drive's
    /// track source saved beside them (a kept rail copy must be of its rail).
    pub fn from_bytes(bytes: &[u8], source: &TrackSource) -> Result<Self, Error> {
        let mut r = ByteReader::new(bytes, SNAPSHOT_TAG, "continuous-time part")?;
        let committed_s = r.f64_in(
            "last completed step time",
            Range::open(f64::NEG_INFINITY, f64::INFINITY).describe("finite"),
        )?;
        let stats = IntegralComfort::from_bytes(r.bytes()?)?;
        let rewind = Rewind::from_bytes(r.bytes()?)?;
        r.finish()?;
        let copy_fits = match (rewind.checkpoint(), source) {
            (None, _) => true,
            (Some(copy), TrackSource::Random(rail)) => {
                copy.spectrum() == rail.spectrum()
                    && copy.seed() == rail.seed()
                    && copy.spacing_m() == rail.spacing_m()
            }
            (Some(_), _) => false,
        };
        if !copy_fits {
            return Err(Error::parameter(
                "saved continuous-time part: a kept rail copy of the ride's own random rail \
                 (1 = yes)",
                0.0,
                Range::exactly(1.0),
            ));
        }
        Ok(Self {
            stats,
            rewind,
            committed_s,
        })
    }
}

impl ContinuousPart {
    /// The part to save.
    pub(crate) fn saved(&self) -> ContinuousSaved {
        ContinuousSaved {
            stats: self.stats.clone(),
            rewind: self.rewind.clone(),
            committed_s: self.committed_s,
        }
    }

    /// The part of a saved state (everything computed from it is recomputed).
    pub(crate) fn restored(saved: &ContinuousSaved) -> Self {
        let mut part = Self::new(saved.stats.start_s(), saved.rewind.committed_m());
        part.stats = saved.stats.clone();
        part.rewind = saved.rewind.clone();
        part.committed_s = saved.committed_s;
        part
    }
}
