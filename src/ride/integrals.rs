//! EN 12299 statistics of the three weighted accelerations from integrals of a_w^2 over
//! time, for a coach whose states a host integrates (Model Exchange): the host
//! integrates q_k = int a_w,k^2 dt over the current 5 s block as a continuous state,
//! and at each block end (a time event) the block's rms is sqrt(q_k / 5 s), the
//! integral joins the completed blocks' sum and starts again from zero.
//!
//! Resetting q at every block keeps it small (at most 5 s x a_w^2), so a relative
//! tolerance of the host's solver bounds its error relative to one block, not to the
//! whole ride; the sums of completed blocks are discrete data, added exactly once.
//!
//! The block logic is [`crate::ride::en12299`]'s: the same [`BlockValues`] (the last
//! block, the 95th percentile by the same percentile function, N_MV = 6 a_95), and
//! N_gauss = 6 Phi^-1(0.95) sigma with sigma^2 the integral over all time divided by
//! the time.
//!
//! Timing: block k is [t0 + 5 k, t0 + 5 (k + 1)) s from the start time t0. A block
//! closes when the coach is told of an event at its end (within 1e-9 relative). A host
//! that steps past a block end without stopping there closes it late, at the first
//! event after it ([`IntegralComfort::overdue`] says when to ask for one): that block
//! then covers the longer interval, its rms is normalised by its actual duration, and
//! the next block starts at that event and ends on the regular grid.

use crate::error::{Error, Range};
use crate::ride::en12299::{BLOCK_DURATION_S, BlockValues, n_gauss_of_rms};
use crate::snapshot::{ByteReader, ByteWriter};

const SNAPSHOT_TAG: &[u8; 4] = b"RIC1";
/// The points C, B1, B2.
const POINTS: usize = 3;

/// Whether `t_s` is at `end_s`, to 1e-9 relative (an event requested for a block end).
fn at(t_s: f64, end_s: f64) -> bool {
    (t_s - end_s).abs() <= 1e-9 * end_s.abs().max(1.0)
}

/// The statistics at C, B1, B2 from integrals of a_w^2.
#[derive(Debug, Clone, PartialEq)]
pub struct IntegralComfort {
    start_s: f64,
    /// Index of the block being integrated; it ends at start + 5 (index + 1).
    block_index: u64,
    /// Where the current block began when that was not on the grid (a late close).
    late_start_s: Option<f64>,
    /// int a_w^2 dt over the current block so far [m^2/s^3]: the host's states.
    integral: [f64; POINTS],
    /// int a_w^2 dt over every completed block [m^2/s^3].
    completed: [f64; POINTS],
    blocks: [BlockValues; POINTS],
}

impl IntegralComfort {
    /// No blocks yet; the first starts at `start_s`.
    pub fn new(start_s: f64) -> Self {
        Self {
            start_s,
            block_index: 0,
            late_start_s: None,
            integral: [0.0; POINTS],
            completed: [0.0; POINTS],
            blocks: Default::default(),
        }
    }

    /// The start time t0 \[s\].
    pub fn start_s(&self) -> f64 {
        self.start_s
    }

    /// The integrals of the current block [m^2/s^3] (C, B1, B2).
    pub fn integrals(&self) -> &[f64; POINTS] {
        &self.integral
    }

    /// Sets the integrals of the current block (the host's states; finite).
    pub fn set_integrals(&mut self, integrals: [f64; POINTS]) {
        self.integral = integrals;
    }

    /// The end of block `index` \[s\].
    fn end_of(&self, index: u64) -> f64 {
        self.start_s + BLOCK_DURATION_S * (index + 1) as f64
    }

    /// The end of the current block \[s\]: the next time event.
    pub fn next_block_end_s(&self) -> f64 {
        self.end_of(self.block_index)
    }

    /// Whether `t_s` is past the current block's end without the block having been
    /// closed (a host that did not stop at the time event).
    pub fn overdue(&self, t_s: f64) -> bool {
        let end = self.next_block_end_s();
        t_s > end && !at(t_s, end)
    }

    /// At an event at `t_s`: closes the current block when it ends there (or ended
    /// before). Returns whether it did, which resets the integrals to zero.
    pub fn close_due(&mut self, t_s: f64) -> bool {
        let end = self.next_block_end_s();
        if t_s < end && !at(t_s, end) {
            return false;
        }
        let (duration, next_start) = if at(t_s, end) {
            match self.late_start_s {
                None => (BLOCK_DURATION_S, None),
                Some(began) => (end - began, None),
            }
        } else {
            let began = self.late_start_s.unwrap_or(end - BLOCK_DURATION_S);
            (t_s - began, Some(t_s))
        };
        for k in 0..POINTS {
            let q = self.integral[k].max(0.0);
            self.blocks[k].push((q / duration).sqrt());
            self.completed[k] += q;
            self.integral[k] = 0.0;
        }
        self.block_index += 1;
        self.late_start_s = next_start;
        if let Some(began) = next_start {
            while self.end_of(self.block_index) <= began || at(began, self.end_of(self.block_index))
            {
                self.block_index += 1;
            }
        }
        true
    }

    /// Completed blocks.
    pub fn completed_blocks(&self) -> usize {
        self.blocks[0].len()
    }

    /// The completed block values at point `k` (0 C, 1 B1, 2 B2).
    pub fn blocks(&self, k: usize) -> &BlockValues {
        &self.blocks[k]
    }

    /// rms [m/s^2] of the last completed block at point `k`; 0 before the first.
    pub fn rms5(&self, k: usize) -> f64 {
        self.blocks[k].last()
    }

    /// N_MV = 6 a_95 at point `k`; 0 before the first block completes.
    pub fn n_mv(&self, k: usize) -> f64 {
        self.blocks[k].n_mv()
    }

    /// int a_w^2 dt from the start to now [m^2/s^3] at point `k`.
    pub fn total_integral(&self, k: usize) -> f64 {
        (self.completed[k] + self.integral[k]).max(0.0)
    }

    /// N_gauss at point `k` and time `t_s`: 6 Phi^-1(0.95) times the rms over all time so
    /// far; 0 at the start time.
    pub fn n_gauss(&self, k: usize, t_s: f64) -> f64 {
        let elapsed = t_s - self.start_s;
        if elapsed <= 0.0 {
            return 0.0;
        }
        n_gauss_of_rms((self.total_integral(k) / elapsed).sqrt())
    }

    /// d N_gauss / d q_k at time `t_s` (the partial derivative with respect to the
    /// current block's integral); 0 where N_gauss is 0.
    pub fn n_gauss_per_integral(&self, k: usize, t_s: f64) -> f64 {
        let (elapsed, total) = (t_s - self.start_s, self.total_integral(k));
        if elapsed <= 0.0 || total <= 0.0 {
            return 0.0;
        }
        // N = c sqrt(T / e): dN/dT = c / (2 sqrt(T e))
        n_gauss_of_rms(1.0) / (2.0 * (total * elapsed).sqrt())
    }

    /// Bit-exact snapshot.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = ByteWriter::new(SNAPSHOT_TAG);
        w.f64(self.start_s)
            .u64(self.block_index)
            .u64(u64::from(self.late_start_s.is_some()))
            .f64(self.late_start_s.unwrap_or(0.0))
            .f64s(&self.integral)
            .f64s(&self.completed);
        for b in &self.blocks {
            w.f64(b.last()).f64s(b.sorted());
        }
        w.finish()
    }

    /// Restores a snapshot made by [`Self::to_bytes`], checking every value.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, Error> {
        let mut r = ByteReader::new(bytes, SNAPSHOT_TAG, "comfort integrals")?;
        let finite = || Range::open(f64::NEG_INFINITY, f64::INFINITY).describe("finite");
        let start_s = r.f64_in("start time", finite())?;
        let block_index = r.u64()?;
        let late = r.u64()?;
        let late_at = r.f64_in("late block start", finite())?;
        let integral: [f64; POINTS] = r
            .f64s(Range::exactly(POINTS as f64))?
            .try_into()
            .expect("three points");
        let completed: [f64; POINTS] = r
            .f64s(Range::exactly(POINTS as f64))?
            .try_into()
            .expect("three points");
        let mut blocks: [BlockValues; POINTS] = Default::default();
        for b in &mut blocks {
            let last = r.f64_in("last block rms", Range::non_negative())?;
            *b = BlockValues::from_parts(last, r.f64s(Range::closed(0.0, 1e12))?)?;
        }
        r.finish()?;
        let all_finite = integral.iter().chain(&completed).all(|v| v.is_finite())
            && completed.iter().all(|v| *v >= 0.0)
            && blocks
                .iter()
                .flat_map(|b| b.sorted())
                .all(|v| v.is_finite() && *v >= 0.0);
        let consistent = (late == 1 || (late == 0 && late_at.to_bits() == 0))
            && blocks.iter().all(|b| b.len() == blocks[0].len())
            && blocks[0].len() as u64 <= block_index
            && block_index < 1 << 52;
        if !(all_finite && consistent) {
            return Err(Error::parameter(
                "saved comfort integrals state: finite, non-negative sums and one block \
                 count for the three points (1 = yes)",
                0.0,
                Range::exactly(1.0),
            ));
        }
        Ok(Self {
            start_s,
            block_index,
            late_start_s: (late == 1).then_some(late_at),
            integral,
            completed,
            blocks,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ride::en12299::ComfortStatistics;

    /// A signal whose square integrates in closed form: a(t) = A sin(w t) + c, with
    /// int_a^b a^2 = [A^2 (t/2 - sin(2wt)/(4w)) - 2 A c cos(wt)/w + c^2 t]_a^b.
    fn square_integral(a: f64, b: f64) -> f64 {
        let (amp, w, c) = (0.3, 7.0, 0.05);
        let f = |t: f64| {
            amp * amp * (t / 2.0 - (2.0 * w * t).sin() / (4.0 * w))
                - 2.0 * amp * c * (w * t).cos() / w
                + c * c * t
        };
        f(b) - f(a)
    }

    /// Feeds exact integrals from `from` to `to` to all three points (scaled 1, 2, 3).
    fn integrate(s: &mut IntegralComfort, from: f64, to: f64) {
        let q = square_integral(from, to);
        let current = *s.integrals();
        s.set_integrals(std::array::from_fn(|k| current[k] + (k + 1) as f64 * q));
    }

    #[test]
    fn blocks_from_exact_integrals_match_the_sampled_statistics_in_the_limit() {
        let t0 = 2.0;
        let mut s = IntegralComfort::new(t0);
        let mut t = t0;
        // a host's integrator steps of uneven size, stopping at each block end
        let steps = [0.013, 0.021, 0.008];
        let mut i = 0;
        while t < t0 + 30.0 - 1e-12 {
            let end = s.next_block_end_s();
            let next = (t + steps[i % 3]).min(end);
            integrate(&mut s, t - t0, next - t0);
            t = next;
            i += 1;
            assert!(!s.overdue(t));
            if at(t, end) {
                assert!(s.close_due(t));
                assert_eq!(*s.integrals(), [0.0; 3]);
            } else {
                assert!(!s.close_due(t));
            }
        }
        assert_eq!(s.completed_blocks(), 6);
        // each block's rms against the closed form, and the sampled statistics of a
        // fine grid (midpoint samples) as a second route
        let h = 1e-4;
        let mut sampled = ComfortStatistics::new(h).unwrap();
        for n in 0..(30.0 / h).round() as usize {
            let tm = (n as f64 + 0.5) * h;
            sampled.push(0.3 * (7.0 * tm).sin() + 0.05).unwrap();
        }
        assert_eq!(sampled.completed_blocks(), 6);
        for (got, want) in s.blocks(0).sorted().iter().zip(sampled.block_rms_sorted()) {
            assert!((got - want).abs() < 1e-7 * want, "{got} vs sampled {want}");
        }
        let last = (square_integral(25.0, 30.0) / 5.0).sqrt();
        assert!((s.rms5(0) - last).abs() < 1e-14 * last);
        assert!((s.rms5(2) - 3f64.sqrt() * last).abs() < 1e-14);
        assert!((s.n_mv(0) - sampled.n_mv()).abs() < 1e-7);
        let sigma = (square_integral(0.0, 30.0) / 30.0).sqrt();
        assert!((s.n_gauss(0, t0 + 30.0) - n_gauss_of_rms(sigma)).abs() < 1e-13);
        assert!((s.n_gauss(0, t0 + 30.0) - sampled.n_gauss()).abs() < 1e-8);
        assert_eq!(s.n_gauss(1, t0), 0.0);
    }

    #[test]
    fn a_late_event_closes_the_block_over_its_actual_duration() {
        let mut s = IntegralComfort::new(0.0);
        integrate(&mut s, 0.0, 5.5);
        assert!(s.overdue(5.5) && !s.overdue(5.0) && !s.overdue(4.0));
        assert!(s.close_due(5.5));
        let rms = (square_integral(0.0, 5.5) / 5.5).sqrt();
        assert!((s.rms5(0) - rms).abs() < 1e-15);
        // the next block ends on the grid, at 10 s, and covers 4.5 s
        assert_eq!(s.next_block_end_s(), 10.0);
        integrate(&mut s, 5.5, 10.0);
        assert!(s.close_due(10.0));
        let rms = (square_integral(5.5, 10.0) / 4.5).sqrt();
        assert!((s.rms5(0) - rms).abs() < 1e-15);
        // a jump over two block ends closes one block
        integrate(&mut s, 10.0, 21.0);
        assert!(s.close_due(21.0));
        assert_eq!((s.completed_blocks(), s.next_block_end_s()), (3, 25.0));
        // an event before the end closes nothing
        assert!(!s.close_due(24.0));
    }

    #[test]
    fn snapshots_round_trip_and_reject_damage() {
        let mut s = IntegralComfort::new(1.0);
        integrate(&mut s, 0.0, 5.0);
        s.close_due(6.0);
        integrate(&mut s, 5.0, 7.2);
        s.close_due(8.2);
        integrate(&mut s, 7.2, 8.0);
        let bytes = s.to_bytes();
        assert_eq!(IntegralComfort::from_bytes(&bytes).unwrap(), s);
        for i in 0..bytes.len() {
            let mut bad = bytes.clone();
            bad[i] ^= 0x80;
            if let Ok(other) = IntegralComfort::from_bytes(&bad) {
                assert_ne!(other, s, "byte {i}");
            }
        }
        for len in 0..bytes.len() {
            assert!(IntegralComfort::from_bytes(&bytes[..len]).is_err());
        }
    }
}
