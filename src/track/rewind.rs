//! A random rail that a solver may query far ahead and then come back to where it last
//! accepted a step.
//!
//! [`RandomTrack`] generates its rail forward on demand and keeps a fixed length behind
//! the furthest point generated (the axle spread plus 64 m). A host that integrates the
//! coach itself (Model Exchange) evaluates trial states ahead of its last accepted
//! point and, when it rejects the step, comes back: a trial far enough ahead would have
//! pushed the rail it must come back to out of the ring. [`Rewind`] prevents that:
//! before a query would forget the rail at or after the committed distance (the rear
//! axle at the last accepted step or event), it keeps a copy of the generator as it was,
//! and a later query behind the ring continues from that copy. The rail is a pure
//! function of (spectrum, seed, distance), so the copy regenerates exactly the same
//! heights: every query gives the same answer, bit for bit, however far ahead the
//! trials went and in whatever order they came.
//!
//! The margin: a trial may go any distance ahead of the committed distance (it costs
//! generating the rail up to there, about 30 ns per 25 mm); a query behind the committed
//! distance is served while it is within the ring (64 m behind the furthest point
//! generated, less the axle spread), which a host needs only if it sets states behind
//! its own last accepted step; further back is an error that names the kept history.

use super::random::RandomTrack;
use crate::error::{Error, Range};
use crate::snapshot::{ByteReader, ByteWriter};

const SNAPSHOT_TAG: &[u8; 4] = b"RRW1";

/// The committed distance and, when a query went far ahead, the generator as it was.
#[derive(Debug, Clone, PartialEq)]
pub struct Rewind {
    /// The smallest distance that must stay available \[m\].
    committed_m: f64,
    /// The generator before a query made it forget rail at or after `committed_m`.
    checkpoint: Option<RandomTrack>,
}

impl Rewind {
    /// Keeps the rail from `committed_m` on available.
    pub fn new(committed_m: f64) -> Self {
        Self {
            committed_m,
            checkpoint: None,
        }
    }

    /// The distance kept available \[m\].
    pub fn committed_m(&self) -> f64 {
        self.committed_m
    }

    /// Whether a copy of the generator is kept (a query went far ahead).
    pub fn has_checkpoint(&self) -> bool {
        self.checkpoint.is_some()
    }

    /// The kept copy of the generator, if any.
    pub fn checkpoint(&self) -> Option<&RandomTrack> {
        self.checkpoint.as_ref()
    }

    /// Height \[m\] and slope \[m/m\] of `track` at `distance_m` (see
    /// [`RandomTrack::height_and_slope_at`]), coming back to the kept copy when the
    /// distance is behind the ring and keeping one before going too far ahead.
    pub fn height_and_slope_at(
        &mut self,
        track: &mut RandomTrack,
        distance_m: f64,
    ) -> Result<(f64, f64), Error> {
        if !track.serves(distance_m)
            && let Some(earlier) = self.checkpoint.take()
        {
            *track = earlier;
        }
        if self.checkpoint.is_none() && track.would_forget(distance_m, self.committed_m) {
            self.checkpoint = Some(track.clone());
        }
        track.height_and_slope_at(distance_m)
    }

    /// Moves the committed distance to `committed_m` (a step was accepted there); the
    /// copy is dropped once `track` itself serves it.
    pub fn commit(&mut self, track: &mut RandomTrack, committed_m: f64) -> Result<(), Error> {
        Error::check(
            "committed rail distance [m]",
            committed_m,
            Range::open(f64::NEG_INFINITY, f64::INFINITY).describe("finite"),
        )?;
        if !track.serves(committed_m)
            && let Some(earlier) = self.checkpoint.take()
        {
            *track = earlier;
        }
        self.committed_m = committed_m;
        if track.serves(committed_m) {
            self.checkpoint = None;
        }
        Ok(())
    }

    /// Bit-exact snapshot (with the kept copy, if any).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = ByteWriter::new(SNAPSHOT_TAG);
        w.f64(self.committed_m);
        match &self.checkpoint {
            None => w.u64(0),
            Some(track) => w.u64(1).bytes(&track.to_bytes()),
        };
        w.finish()
    }

    /// Restores a snapshot made by [`Self::to_bytes`].
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, Error> {
        let mut r = ByteReader::new(bytes, SNAPSHOT_TAG, "rail rewind")?;
        let committed_m = r.f64_in(
            "committed distance",
            Range::open(f64::NEG_INFINITY, f64::INFINITY).describe("finite"),
        )?;
        let checkpoint = match r.u64()? {
            0 => None,
            1 => Some(RandomTrack::from_bytes(r.bytes()?)?),
            other => {
                return Err(Error::parameter(
                    "saved rail rewind state: copy present",
                    other as f64,
                    Range::closed(0.0, 1.0),
                ));
            }
        };
        r.finish()?;
        Ok(Self {
            committed_m,
            checkpoint,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::psd::{TrackQuality, TrackSpectrum};

    fn rail() -> RandomTrack {
        RandomTrack::with_history(TrackSpectrum::ore_b176(TrackQuality::Low), 7, 0.025, 85.56)
            .unwrap()
    }

    #[test]
    fn a_trial_far_ahead_does_not_lose_the_committed_rail() {
        let mut reference = rail();
        let want: Vec<(f64, f64)> = (0..400)
            .map(|k| reference.height_and_slope_at(k as f64 * 0.37).unwrap())
            .collect();
        let mut track = rail();
        let mut rewind = Rewind::new(0.0);
        rewind.height_and_slope_at(&mut track, 10.0).unwrap();
        // a trial 5 km ahead, then back to the committed rail: the same heights
        rewind.height_and_slope_at(&mut track, 5000.0).unwrap();
        assert!(rewind.has_checkpoint());
        for (k, w) in want.iter().enumerate() {
            let got = rewind
                .height_and_slope_at(&mut track, k as f64 * 0.37)
                .unwrap();
            assert_eq!(got, *w, "point {k}");
        }
        // without the rewind the rail behind is gone
        let mut plain = rail();
        plain.height_and_slope_at(5000.0).unwrap();
        assert!(plain.height_and_slope_at(1.0).is_err());
        // and the far point is the same as a straight run's
        let mut straight = rail();
        assert_eq!(
            rewind.height_and_slope_at(&mut track, 5000.0).unwrap(),
            straight.height_and_slope_at(5000.0).unwrap()
        );
    }

    #[test]
    fn committing_drops_the_copy_and_the_margin_behind_is_the_ring() {
        let mut track = rail();
        let mut rewind = Rewind::new(0.0);
        rewind.height_and_slope_at(&mut track, 3000.0).unwrap();
        assert!(rewind.has_checkpoint());
        // the host accepted a step at 100 m: the copy serves it, the far rail is
        // regenerated when next asked
        rewind.commit(&mut track, 100.0).unwrap();
        rewind.height_and_slope_at(&mut track, 150.0).unwrap();
        rewind.commit(&mut track, 140.0).unwrap();
        assert!(!rewind.has_checkpoint());
        // 60 m behind the furthest point generated is kept, 90 m is not
        assert!(rewind.height_and_slope_at(&mut track, 150.0 - 60.0).is_ok());
        let refused = rewind
            .height_and_slope_at(&mut track, 150.0 - 90.0)
            .unwrap_err();
        assert!(refused.to_string().contains("kept history"), "{refused}");
    }

    #[test]
    fn snapshots_round_trip() {
        let mut track = rail();
        let mut rewind = Rewind::new(3.0);
        rewind.height_and_slope_at(&mut track, 900.0).unwrap();
        for r in [Rewind::new(2.5), rewind] {
            let bytes = r.to_bytes();
            assert_eq!(Rewind::from_bytes(&bytes).unwrap(), r);
            assert!(Rewind::from_bytes(&bytes[..bytes.len() - 1]).is_err());
        }
    }
}
