//! Delay line for a single measured profile: the leading axle's irregularity, recorded
//! against the distance travelled, replayed to the trailing axles.
//!
//! The FMU receives eta at the leading axle as a function of time. Axle j passes the
//! same rail (d_1 - d_j) metres later, which at a varying speed is no fixed number of
//! steps, so the samples are stored against the leading axle's distance (integrated by
//! the caller from the speed) and the trailing axles interpolate in distance. The
//! profile is the piecewise-linear interpolant of the recorded (distance, eta) points:
//! for any step sizes and speed history every axle rolls over that same rail.
//!
//! Edge cases, all documented behaviour rather than errors:
//! - before anything is recorded the rail is flat (height 0);
//! - a distance before the first recorded point holds the first value (the trailing
//!   axles at the start of a run stand on rail the leading axle never measured);
//! - a distance beyond the newest point holds the newest value;
//! - recording again at the same distance (vehicle at rest) replaces the value there.
//!
//! Distances must not decrease (the vehicle does not reverse). Points older than the
//! history behind the newest are dropped (one is kept before that mark so it can still
//! be interpolated); querying a distance before the oldest kept point after points were
//! dropped is an error. Memory is one point per recorded step within the history, so a
//! very slow vehicle with a small step keeps many points.

use std::collections::VecDeque;

use crate::error::{Error, Range};
use crate::snapshot::{ByteReader, ByteWriter};

const SNAPSHOT_TAG: &[u8; 4] = b"RPD1";

/// The recorded leading-axle profile.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileDelay {
    history_m: f64,
    /// (distance \[m\], height \[m\]), distances strictly increasing.
    points: VecDeque<(f64, f64)>,
    dropped: bool,
}

impl ProfileDelay {
    /// A delay line keeping `history_m` (> 0) of rail behind the newest point: at least
    /// the axle spread plus the distance covered in one step.
    pub fn new(history_m: f64) -> Result<Self, Error> {
        Error::check("profile history [m]", history_m, Range::positive())?;
        Ok(Self {
            history_m,
            points: VecDeque::new(),
            dropped: false,
        })
    }

    /// The kept history \[m\].
    pub fn history_m(&self) -> f64 {
        self.history_m
    }

    /// Number of points kept.
    pub fn len(&self) -> usize {
        self.points.len()
    }

    /// True before the first record.
    pub fn is_empty(&self) -> bool {
        self.points.is_empty()
    }

    /// Distance \[m\] of the newest point.
    pub fn newest_distance_m(&self) -> Option<f64> {
        self.points.back().map(|p| p.0)
    }

    /// The newest point (distance \[m\], height \[m\]), if any.
    pub fn newest_point(&self) -> Option<(f64, f64)> {
        self.points.back().copied()
    }

    /// Records the leading axle's height \[m\] at its distance \[m\] along the track.
    pub fn record(&mut self, distance_m: f64, height_m: f64) -> Result<(), Error> {
        Error::check(
            "profile height eta [m]",
            height_m,
            Range::open(f64::NEG_INFINITY, f64::INFINITY).describe("finite"),
        )?;
        let newest = self.newest_distance_m().unwrap_or(f64::NEG_INFINITY);
        let min = if newest.is_finite() { newest } else { f64::MIN };
        Error::check(
            "profile distance [m]",
            distance_m,
            Range::closed(min, f64::MAX).describe("finite and not behind the newest point"),
        )?;
        if distance_m == newest {
            if let Some(last) = self.points.back_mut() {
                last.1 = height_m;
            }
        } else {
            self.points.push_back((distance_m, height_m));
        }
        let mark = distance_m - self.history_m;
        while self.points.len() >= 2 && self.points[1].0 <= mark {
            self.points.pop_front();
            self.dropped = true;
        }
        Ok(())
    }

    /// Height \[m\] of the recorded rail at `distance_m`.
    pub fn height_at(&self, distance_m: f64) -> Result<f64, Error> {
        Ok(self.height_and_slope_at(distance_m)?.0)
    }

    /// Height \[m\] and slope d eta / ds \[m/m\] at `distance_m`. The slope is that of the
    /// segment [s_k, s_k+1) holding the distance, 0 where a value is held.
    pub fn height_and_slope_at(&self, distance_m: f64) -> Result<(f64, f64), Error> {
        Error::check(
            "profile query distance [m]",
            distance_m,
            Range::open(f64::NEG_INFINITY, f64::INFINITY).describe("finite"),
        )?;
        let (Some(&first), Some(&last)) = (self.points.front(), self.points.back()) else {
            return Ok((0.0, 0.0));
        };
        if distance_m < first.0 {
            if self.dropped {
                return Err(Error::parameter(
                    "profile query distance [m]",
                    distance_m,
                    Range::closed(first.0, f64::INFINITY)
                        .describe("no further back than the kept history"),
                ));
            }
            return Ok((first.1, 0.0));
        }
        if distance_m >= last.0 {
            return Ok((last.1, 0.0));
        }
        // First point beyond the distance; it exists and is not the first point.
        let k = self.points.partition_point(|p| p.0 <= distance_m);
        let ((s0, h0), (s1, h1)) = (self.points[k - 1], self.points[k]);
        let slope = (h1 - h0) / (s1 - s0);
        let frac = (distance_m - s0) / (s1 - s0);
        Ok((h0 + frac * (h1 - h0), slope))
    }

    /// Bit-exact snapshot.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = ByteWriter::new(SNAPSHOT_TAG);
        w.f64(self.history_m).u64(u64::from(self.dropped));
        let flat: Vec<f64> = self.points.iter().flat_map(|&(s, h)| [s, h]).collect();
        w.f64s(&flat);
        w.finish()
    }

    /// Restores a snapshot made by [`Self::to_bytes`].
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, Error> {
        let mut r = ByteReader::new(bytes, SNAPSHOT_TAG, "profile delay")?;
        let mut d = Self::new(r.f64()?)?;
        let dropped = r.u64()?;
        let flat = r.f64s(Range::closed(0.0, f64::MAX))?;
        r.finish()?;
        if dropped > 1 || flat.len() % 2 != 0 {
            return Err(Error::parameter(
                "saved profile delay state: flag or point array length",
                dropped as f64,
                Range::closed(0.0, 1.0),
            ));
        }
        d.dropped = dropped == 1;
        d.points = flat.chunks_exact(2).map(|c| (c[0], c[1])).collect();
        let ordered = d
            .points
            .iter()
            .zip(d.points.iter().skip(1))
            .all(|(a, b)| a.0 < b.0);
        if !ordered || flat.iter().any(|v| !v.is_finite()) {
            return Err(Error::parameter(
                "saved profile delay state: finite points in increasing distance (1 = yes)",
                0.0,
                Range::exactly(1.0),
            ));
        }
        Ok(d)
    }
}

#[cfg(test)]
mod tests;
