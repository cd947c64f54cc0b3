//! Online EN 12299 comfort statistics of one weighted acceleration a_w (spec section 8).
//!
//! Fed one sample per time step h, it keeps:
//! - `rms5`: the rms of a_w over the last completed 5 s block;
//! - `N_MV`: the standard method, 6 a_95, with a_95 the 95th percentile of all completed
//!   block rms values so far (the standard evaluates 60 blocks, 5 minutes);
//! - `N_gauss`: the Gaussian estimate the frequency-domain study uses,
//!   6 Phi^-1(0.95) sigma, with sigma the running rms of every sample so far.
//!
//! Timing. Sample i (counting from 0) stands for a_w over [i h, (i + 1) h) (a
//! zero-order hold), and block b is [5 b, 5 (b + 1)) s. When h divides 5 s (5 / h within
//! 1e-9 relative of an integer n) a block is exactly n samples and its mean square is
//! their plain mean. Otherwise the sample that straddles a boundary is split between the
//! two blocks in proportion to the time it spends in each, so block boundaries stay at
//! exact multiples of 5 s for any step; positions are counted in samples (exact
//! integers) so no time drift accumulates.
//!
//! Percentile. Linear interpolation between order statistics, the "type 7" of Hyndman
//! and Fan (numpy's and spreadsheet PERCENTILE's default): for sorted values
//! x_0 <= ... <= x_{n-1}, position (n - 1) p, interpolated between its neighbours. For
//! the standard's 60 blocks a_95 = x_56 + 0.05 (x_57 - x_56).
//!
//! Before the first block completes `rms5` and `N_MV` are 0 (no value yet; check
//! [`ComfortStatistics::completed_blocks`]); before the first sample `N_gauss` is 0.

use crate::error::{Error, Range};
use crate::snapshot::{ByteReader, ByteWriter};

/// Length of one evaluation block \[s\].
pub const BLOCK_DURATION_S: f64 = 5.0;
/// Phi^-1(0.95), the standard normal 95 % quantile.
pub const NORMAL_QUANTILE_95: f64 = 1.644_853_626_951_472_2;
/// The percentile EN 12299 takes of the block values.
pub const PERCENTILE: f64 = 0.95;

const SNAPSHOT_TAG: &[u8; 4] = b"RCS2";

/// The p-quantile (0 <= p <= 1) of ascending `sorted` values by linear interpolation
/// between order statistics (Hyndman-Fan type 7); 0 for an empty slice.
pub fn percentile_sorted(sorted: &[f64], p: f64) -> f64 {
    match sorted.len() {
        0 => 0.0,
        1 => sorted[0],
        n => {
            let position = (n - 1) as f64 * p.clamp(0.0, 1.0);
            // position >= 0, so truncation is the floor (without a libm call)
            let lo = position as usize;
            if lo + 1 >= n {
                return sorted[n - 1];
            }
            let frac = position - lo as f64;
            sorted[lo] + frac * (sorted[lo + 1] - sorted[lo])
        }
    }
}

/// What [`ComfortStatistics::push_for`] allows for a sample's duration.
const DURATION_RANGE: Range = Range::open(0.0, f64::INFINITY).describe("positive and finite");
const DURATION_NAME: &str = "comfort statistics sample duration [s]";
/// What [`ComfortStatistics::push`] allows for a_w (the messages name the range).
const ACCELERATION_RANGE: Range = Range::open(f64::NEG_INFINITY, f64::INFINITY).describe("finite");
const ACCELERATION_NAME: &str = "weighted acceleration a_w [m/s^2]";

/// Comfort statistics of one weighted acceleration signal.
#[derive(Debug, Clone, PartialEq)]
pub struct ComfortStatistics {
    sample_time_s: f64,
    /// 5 s / h, rounded to the integer when h divides 5 s.
    samples_per_block: f64,
    samples: u64,
    /// Time fed so far in units of h (= `samples` when every step is h), exact integers
    /// while it is.
    position: f64,
    /// Index of the block being filled (= number of completed blocks).
    block_index: u64,
    /// Where that block ends, in units of h: (block_index + 1) * samples_per_block,
    /// kept with `block_index` so that a sample does not convert and multiply it again.
    block_end: f64,
    /// Sum of a_w^2 times the fraction of each sample inside the current block.
    block_sum_sq: f64,
    /// Sum of a_w^2 over all samples.
    total_sum_sq: f64,
    blocks: BlockValues,
}

/// The completed 5 s block values of one signal: the last one, and all of them in
/// ascending order for the standard's percentile. Shared by the sampled statistics
/// ([`ComfortStatistics`]) and those from integrals
/// ([`crate::ride::integrals::IntegralComfort`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BlockValues {
    last: f64,
    sorted: Vec<f64>,
}

impl BlockValues {
    /// Adds the rms [m/s^2] of a block that just completed.
    pub fn push(&mut self, rms: f64) {
        let at = self.sorted.partition_point(|&x| x <= rms);
        self.sorted.insert(at, rms);
        self.last = rms;
    }

    /// Number of completed blocks.
    pub fn len(&self) -> usize {
        self.sorted.len()
    }

    /// True before the first block completes.
    pub fn is_empty(&self) -> bool {
        self.sorted.is_empty()
    }

    /// Completed block values [m/s^2], ascending.
    pub fn sorted(&self) -> &[f64] {
        &self.sorted
    }

    /// The value of the last completed block [m/s^2]; 0 before the first.
    pub fn last(&self) -> f64 {
        self.last
    }

    /// a_95 [m/s^2], the 95th percentile of the block values; 0 before the first.
    pub fn a95(&self) -> f64 {
        percentile_sorted(&self.sorted, PERCENTILE)
    }

    /// N_MV = 6 a_95.
    pub fn n_mv(&self) -> f64 {
        6.0 * self.a95()
    }

    /// Restores saved values: `last` and the ascending `sorted` ones (checked).
    pub fn from_parts(last: f64, sorted: Vec<f64>) -> Result<Self, Error> {
        if !sorted.windows(2).all(|w| w[0] <= w[1]) {
            return Err(Error::parameter(
                "saved comfort statistics state: block values in ascending order (1 = yes)",
                0.0,
                Range::exactly(1.0),
            ));
        }
        Ok(Self { last, sorted })
    }
}

/// N_gauss = 6 Phi^-1(0.95) sigma for the rms `sigma` [m/s^2] of a ride.
pub fn n_gauss_of_rms(sigma_m_per_s2: f64) -> f64 {
    6.0 * NORMAL_QUANTILE_95 * sigma_m_per_s2
}

impl ComfortStatistics {
    /// Statistics for samples every `sample_time_s` (0 < h <= 5 s).
    pub fn new(sample_time_s: f64) -> Result<Self, Error> {
        Error::check(
            "comfort statistics sample time h [s]",
            sample_time_s,
            Range {
                max_inclusive: true,
                ..Range::open(0.0, BLOCK_DURATION_S)
            },
        )?;
        let exact = BLOCK_DURATION_S / sample_time_s;
        let rounded = exact.round();
        let samples_per_block = if (exact - rounded).abs() <= 1e-9 * exact {
            rounded
        } else {
            exact
        };
        Ok(Self {
            sample_time_s,
            samples_per_block,
            samples: 0,
            position: 0.0,
            block_index: 0,
            block_end: samples_per_block,
            block_sum_sq: 0.0,
            total_sum_sq: 0.0,
            blocks: BlockValues::default(),
        })
    }

    /// The sample time h \[s\].
    pub fn sample_time_s(&self) -> f64 {
        self.sample_time_s
    }

    /// True when h divides 5 s, so that every block is a whole number of samples.
    pub fn blocks_are_whole_samples(&self) -> bool {
        self.samples_per_block.fract() == 0.0
    }

    /// Adds the weighted acceleration a_w [m/s^2] of the next step; refuses non-finite
    /// values, which would poison every statistic from then on.
    pub fn push(&mut self, weighted_acceleration_m_per_s2: f64) -> Result<(), Error> {
        self.push_span(weighted_acceleration_m_per_s2, 1.0)
    }

    /// Adds a_w [m/s^2] held over `duration_s` (> 0) instead of one sample time: a
    /// communication step of another size. The sample counts as duration / h samples in
    /// the blocks and the running rms; with every step equal to h this is [`Self::push`].
    pub fn push_for(
        &mut self,
        weighted_acceleration_m_per_s2: f64,
        duration_s: f64,
    ) -> Result<(), Error> {
        if !DURATION_RANGE.contains(duration_s) {
            return Err(Error::parameter(DURATION_NAME, duration_s, DURATION_RANGE));
        }
        // a step of the sample time, the usual case, is one sample (h / h is exactly 1)
        let span = if duration_s == self.sample_time_s {
            1.0
        } else {
            let span = duration_s / self.sample_time_s;
            if (span - 1.0).abs() <= 1e-9 {
                1.0
            } else {
                span
            }
        };
        self.push_span(weighted_acceleration_m_per_s2, span)
    }

    fn push_span(&mut self, weighted_acceleration_m_per_s2: f64, span: f64) -> Result<(), Error> {
        let a = weighted_acceleration_m_per_s2;
        if !a.is_finite() {
            return Err(Error::parameter(ACCELERATION_NAME, a, ACCELERATION_RANGE));
        }
        let a2 = a * a;
        let mut start = self.position;
        let end = start + span;
        loop {
            let boundary = self.block_end;
            if end >= boundary {
                self.block_sum_sq += a2 * (boundary - start);
                self.complete_block();
                if end == boundary {
                    break;
                }
                start = boundary;
            } else {
                self.block_sum_sq += a2 * (end - start);
                break;
            }
        }
        self.samples += 1;
        self.position = end;
        self.total_sum_sq += a2 * span;
        Ok(())
    }

    fn complete_block(&mut self) {
        let rms = (self.block_sum_sq / self.samples_per_block).sqrt();
        self.blocks.push(rms);
        self.block_sum_sq = 0.0;
        self.block_index += 1;
        self.block_end = (self.block_index + 1) as f64 * self.samples_per_block;
    }

    /// Number of samples fed.
    pub fn samples(&self) -> u64 {
        self.samples
    }

    /// Number of completed 5 s blocks.
    pub fn completed_blocks(&self) -> usize {
        self.blocks.len()
    }

    /// Completed block rms values [m/s^2], ascending.
    pub fn block_rms_sorted(&self) -> &[f64] {
        self.blocks.sorted()
    }

    /// rms [m/s^2] over the last completed 5 s block; 0 before the first completes.
    pub fn rms5(&self) -> f64 {
        self.blocks.last()
    }

    /// a_95 [m/s^2]: 95th percentile of the completed block rms values; 0 before the
    /// first block completes.
    pub fn a95(&self) -> f64 {
        self.blocks.a95()
    }

    /// N_MV by the standard method, 6 a_95 (a_95 in m/s^2); 0 before the first block.
    pub fn n_mv(&self) -> f64 {
        self.blocks.n_mv()
    }

    /// Integral of a_w^2 over the current (incomplete) block so far [m^2/s^3], each
    /// sample held over its share of the block.
    pub fn block_integral(&self) -> f64 {
        self.block_sum_sq * self.sample_time_s
    }

    /// rms [m/s^2] of every sample so far; 0 before the first sample.
    pub fn running_rms(&self) -> f64 {
        if self.samples == 0 {
            0.0
        } else {
            (self.total_sum_sq / self.position).sqrt()
        }
    }

    /// N_gauss = 6 Phi^-1(0.95) times the running rms; 0 before the first sample.
    pub fn n_gauss(&self) -> f64 {
        n_gauss_of_rms(self.running_rms())
    }

    /// Bit-exact snapshot.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = ByteWriter::new(SNAPSHOT_TAG);
        w.f64(self.sample_time_s)
            .u64(self.samples)
            .f64(self.position)
            .u64(self.block_index)
            .f64(self.block_sum_sq)
            .f64(self.total_sum_sq)
            .f64(self.blocks.last())
            .f64s(self.blocks.sorted());
        w.finish()
    }

    /// Restores a snapshot made by [`Self::to_bytes`].
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, Error> {
        let mut r = ByteReader::new(bytes, SNAPSHOT_TAG, "comfort statistics")?;
        let mut s = Self::new(r.f64()?)?;
        s.samples = r.u64()?;
        s.position = r.f64_in("elapsed samples", Range::non_negative())?;
        let blocks = r.u64()?;
        s.block_sum_sq = r.f64_in("block sum of squares", Range::non_negative())?;
        s.total_sum_sq = r.f64_in("total sum of squares", Range::non_negative())?;
        let last = r.f64_in("last block rms", Range::non_negative())?;
        let sorted = r.f64s(Range::exactly(blocks as f64))?;
        r.finish()?;
        s.block_index = blocks;
        s.block_end = (blocks + 1) as f64 * s.samples_per_block;
        let blocks_by_samples = s.position / s.samples_per_block;
        if (blocks_by_samples - blocks as f64).abs() > 1.0 + 1e-9 * blocks_by_samples {
            return Err(Error::parameter(
                "saved comfort statistics state: completed blocks",
                blocks as f64,
                Range::closed(blocks_by_samples - 1.0, blocks_by_samples),
            ));
        }
        s.blocks = BlockValues::from_parts(last, sorted)?;
        Ok(s)
    }
}

#[cfg(test)]
mod tests;
