//! The discretised coach system in the step kernel's layout, the kernel's generic body,
//! and a small cache of discretisations.
//!
//! A discretisation (Phi, Gamma0, Gamma1 over one step, [`crate::sim::exponential`]) is
//! stored in row blocks of eight so that a step is a few short, register-resident
//! multiply-adds; [`crate::sim::kernel`] compiles the body once per instruction set.

use crate::model::matrices::{N_AXLES, N_DOF};
use crate::model::points::Point;
pub use crate::sim::exponential::{discretise_dense, expm_balanced};
use crate::sim::kernel::Kernel;
use crate::sim::system::Output;
use crate::sim::system::{CoachSystem, N_FILTER, N_VEHICLE, NU, NX, NY};

/// What a discretisation depends on; compared bit for bit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Key {
    /// Step size \[s\], as bits.
    pub step_bits: u64,
    /// zeta_c, as bits.
    pub zeta_bits: u64,
    /// Damping factors of bogie 1 and 2, as bits.
    pub factor_bits: [u64; 2],
}

impl Key {
    /// The key of a step size, damping ratio and damping factors.
    pub fn new(step_s: f64, zeta_c: f64, damping_factor: [f64; 2]) -> Self {
        Self {
            step_bits: step_s.to_bits(),
            zeta_bits: zeta_c.to_bits(),
            factor_bits: damping_factor.map(f64::to_bits),
        }
    }
}

/// Rows handled together: eight accumulators stay in registers over a whole row block.
const LANES: usize = 8;
/// One column segment of a row block: the coefficients of eight rows in one column,
/// aligned to a cache line so that no 256- or 512-bit load of it straddles two lines.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(64))]
pub(crate) struct Lane([f64; LANES]);
const ZERO_LANE: Lane = Lane([0.0; LANES]);
/// The next state as the kernel writes it: all rows of the padded layout.
pub(crate) type StateRows = [Lane; STATE_BLOCKS];
/// The outputs as the kernel writes them: all rows of the padded layout without the
/// weighted accelerations' filter terms, and those terms.
pub(crate) struct OutputRows {
    blocks: [Lane; OUTPUT_BLOCKS],
    filters: [f64; FILTER_BLOCKS],
}
/// Padded state length: vehicle rows 0..14 (+2 zero rows), filters at rows 16, 24, 32,
/// so that every filter is exactly one row block.
const NXP: usize = 40;
/// Row blocks of the state.
const STATE_BLOCKS: usize = NXP / LANES;
/// First padded row of the filters.
const FILTER_ROW: usize = 16;
/// Row block of the first filter.
const FILTER_BLOCK: usize = FILTER_ROW / LANES;
/// Row blocks of the filters, one per filter.
const FILTER_BLOCKS: usize = STATE_BLOCKS - FILTER_BLOCK;
/// The three filters' dot products side by side, padded to a vector of four.
const FILTER_LANES: usize = FILTER_BLOCKS + 1;
/// Row blocks of the outputs (26 padded to 32).
const OUTPUT_BLOCKS: usize = 4;
const _: () = assert!(N_FILTER == LANES && NX == N_VEHICLE + FILTER_BLOCKS * N_FILTER);

/// Where output y sits in the output blocks (block `slot / 8`, lane `slot % 8`). The
/// rows are grouped by the vehicle columns they depend on, so that three of the four
/// blocks add only half of the columns:
///
/// - block 0: the carbody accelerations (every vehicle column and every input), the
///   weighted accelerations (no vehicle column: W_ab has no feedthrough, so their rows
///   are the filters' alone) and the two strokes;
/// - block 1: the seven coordinates p (the first seven states, unit rows);
/// - blocks 2 and 3: the seven rates, the two stroke rates and the two carbody
///   velocities, which are M^-1 (x_2 + P eta): the momentum states and the axle inputs.
const SLOT_OF_OUTPUT: [usize; NY] = {
    let mut slots = [0; NY];
    let mut y = 0;
    while y < NY {
        slots[y] = match y {
            0..6 => y,                      // accelerations, weighted accelerations
            6..13 => LANES + (y - 6),       // coordinates
            13..20 => 2 * LANES + (y - 13), // rates
            20..22 => 6 + (y - 20),         // strokes
            _ => 3 * LANES + (y - 22),      // stroke rates, carbody velocities
        };
        y += 1;
    }
    slots
};
/// The vehicle columns `lo..hi` that output block b adds; its rows are zero in the others
/// (checked for each discretisation: [`Discrete::structured`]).
const BLOCK_COLUMNS: [(usize, usize); OUTPUT_BLOCKS] = [
    (0, N_VEHICLE),
    (0, N_DOF),
    (N_DOF, N_VEHICLE),
    (N_DOF, N_VEHICLE),
];
/// The inputs `0..n` that output block b adds: every input for the accelerations, none for
/// the coordinates, the axle irregularities for the rates.
const BLOCK_INPUTS: [usize; OUTPUT_BLOCKS] = [NU, 0, N_AXLES, N_AXLES];

/// Whether output block `b` adds vehicle column `j` ([`BLOCK_COLUMNS`]).
#[inline(always)]
const fn adds_column(b: usize, j: usize) -> bool {
    BLOCK_COLUMNS[b].0 <= j && j < BLOCK_COLUMNS[b].1
}

/// Whether output block `b` adds input `j` ([`BLOCK_INPUTS`]).
#[inline(always)]
const fn adds_input(b: usize, j: usize) -> bool {
    j < BLOCK_INPUTS[b]
}

/// Position of state `i` in the padded layout.
const fn padded(i: usize) -> usize {
    if i < N_VEHICLE {
        i
    } else {
        i - N_VEHICLE + FILTER_ROW
    }
}

/// A state vector in the kernel's padded row layout, one row block per cache line:
/// the simulator keeps its state so, and the kernel writes each new row block whole and
/// aligned (the unpadded vector puts the filters' blocks across cache lines, and a
/// step then had to copy its rows into it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaddedState(pub(crate) StateRows);

impl Default for PaddedState {
    fn default() -> Self {
        Self([ZERO_LANE; STATE_BLOCKS])
    }
}

impl PaddedState {
    /// The padded layout of `x` (the padding rows zero).
    pub fn from_state(x: &[f64; NX]) -> Self {
        let mut p = Self::default();
        p.0[0].0.copy_from_slice(&x[..LANES]);
        p.0[1].0[..N_VEHICLE - LANES].copy_from_slice(&x[LANES..N_VEHICLE]);
        for (k, block) in p.0[FILTER_BLOCK..].iter_mut().enumerate() {
            block
                .0
                .copy_from_slice(&x[N_VEHICLE + k * N_FILTER..][..N_FILTER]);
        }
        p
    }

    /// The state vector.
    pub fn to_state(&self) -> [f64; NX] {
        let mut x = [0.0; NX];
        x[..LANES].copy_from_slice(&self.0[0].0);
        x[LANES..N_VEHICLE].copy_from_slice(&self.0[1].0[..N_VEHICLE - LANES]);
        for (k, block) in self.0[FILTER_BLOCK..].iter().enumerate() {
            x[N_VEHICLE + k * N_FILTER..][..N_FILTER].copy_from_slice(&block.0);
        }
        x
    }

    /// State `i` of the unpadded vector.
    #[inline(always)]
    pub fn at(&self, i: usize) -> f64 {
        self.0[padded(i) / LANES].0[padded(i) % LANES]
    }
}

/// One discretised system, stored in row blocks of eight in the block structure of the
/// system, so that a step is a few short, register-resident multiply-adds with no
/// allocation: the vehicle does not see the filters, and each filter sees the vehicle
/// and itself. The state matrices are stored column by column with the row blocks of a
/// column side by side, the order in which the kernel reads them.
#[derive(Debug, Clone, PartialEq)]
pub struct Discrete {
    /// What this was computed for.
    pub key: Key,
    /// The instruction-set path [`Self::step`] and [`Self::outputs`] run on.
    kernel: Kernel,
    /// Phi on the vehicle states: `[vehicle column][row block]`.
    phi_vehicle: [[Lane; STATE_BLOCKS]; N_VEHICLE],
    /// Phi of each filter on its own states: `[column][filter]`.
    phi_filter: [[Lane; FILTER_BLOCKS]; N_FILTER],
    /// Gamma0 (held inputs): `[input][row block]`.
    gamma0: [[Lane; STATE_BLOCKS]; NU],
    /// Gamma1 (input rates): `[input][row block]`.
    gamma1: [[Lane; STATE_BLOCKS]; NU],
    /// C on the vehicle states: `[vehicle column][output block]`.
    c_vehicle: [[Lane; OUTPUT_BLOCKS]; N_VEHICLE],
    /// Per vehicle column, bit b set when the column is not all zero in output block b:
    /// only those are added (coordinates, rates and strokes are sparse rows).
    c_blocks: [u8; N_VEHICLE],
    /// Weighted output of each filter on its own states: `[column][filter]`, the filters
    /// side by side (a fourth lane of zeros) so that the three dot products run in one
    /// vector.
    c_filter: [[f64; FILTER_LANES]; N_FILTER],
    /// D: `[input][output block]`.
    d: [[Lane; OUTPUT_BLOCKS]; NU],
    /// Per input, bit b set when its column is not all zero in output block b.
    d_blocks: [u8; NU],
    /// Whether C and D are zero outside [`BLOCK_COLUMNS`] and [`BLOCK_INPUTS`], so that
    /// the outputs may skip those columns (always, for the coach's structure; a system
    /// that breaks it takes the exact sparse loop).
    structured: bool,
    /// Whether the weighted accelerations' rows of C and D are zero on the vehicle
    /// states and the inputs (W_ab has no feedthrough), so that
    /// [`Self::weighted_accelerations`] may take them from the filters alone.
    weighted_alone: bool,
    /// Largest entry that the block layout drops (zero up to round-off).
    pub dropped_max: f64,
}

impl Discrete {
    /// Discretises `sys` over `step_s` and stores it in the step layout.
    // matrix indices (i, j) address several arrays at once here
    #[allow(clippy::needless_range_loop)]
    pub fn new(sys: &CoachSystem, key: Key) -> Box<Self> {
        let step_s = f64::from_bits(key.step_bits);
        let (phi, gamma0, gamma1) = discretise_dense(sys, step_s);
        let zero = ZERO_LANE;
        let mut out = Box::new(Self {
            key,
            kernel: Kernel::best(),
            phi_vehicle: [[zero; STATE_BLOCKS]; N_VEHICLE],
            phi_filter: [[zero; FILTER_BLOCKS]; N_FILTER],
            gamma0: [[zero; STATE_BLOCKS]; NU],
            gamma1: [[zero; STATE_BLOCKS]; NU],
            c_vehicle: [[zero; OUTPUT_BLOCKS]; N_VEHICLE],
            c_filter: [[0.0; FILTER_LANES]; N_FILTER],
            c_blocks: [0; N_VEHICLE],
            d: [[zero; OUTPUT_BLOCKS]; NU],
            d_blocks: [0; NU],
            structured: false,
            weighted_alone: false,
            dropped_max: 0.0,
        });
        let filter_of = |i: usize| (i >= N_VEHICLE).then(|| (i - N_VEHICLE) / N_FILTER);
        let mut dropped: f64 = 0.0;
        for i in 0..NX {
            let (block, lane) = (padded(i) / LANES, padded(i) % LANES);
            for j in 0..NX {
                let v = phi[(i, j)];
                match (filter_of(i), filter_of(j)) {
                    (_, None) => out.phi_vehicle[j][block].0[lane] = v,
                    (Some(fi), Some(fj)) if fi == fj => {
                        out.phi_filter[(j - N_VEHICLE) % N_FILTER][fi].0[lane] = v
                    }
                    _ => dropped = dropped.max(v.abs()),
                }
            }
            for j in 0..NU {
                out.gamma0[j][block].0[lane] = gamma0[(i, j)];
                out.gamma1[j][block].0[lane] = gamma1[(i, j)];
            }
        }
        for y in 0..NY {
            let (block, lane) = (SLOT_OF_OUTPUT[y] / LANES, SLOT_OF_OUTPUT[y] % LANES);
            for j in 0..NU {
                out.d[j][block].0[lane] = sys.d[(y, j)];
            }
            for j in 0..NX {
                let v = sys.c[(y, j)];
                match filter_of(j) {
                    None => out.c_vehicle[j][block].0[lane] = v,
                    Some(f) if y == 3 + f => out.c_filter[(j - N_VEHICLE) % N_FILTER][f] = v,
                    Some(_) => dropped = dropped.max(v.abs()),
                }
            }
        }
        let nonzero = |blocks: &[Lane; OUTPUT_BLOCKS]| {
            (0..OUTPUT_BLOCKS)
                .filter(|b| blocks[*b].0.iter().any(|v| *v != 0.0))
                .fold(0u8, |mask, b| mask | 1 << b)
        };
        out.c_blocks = out.c_vehicle.each_ref().map(nonzero);
        out.d_blocks = out.d.each_ref().map(nonzero);
        // every block a column is non-zero in must be one that adds it
        let within = |mask: u8, adds: &dyn Fn(usize) -> bool| {
            (0..OUTPUT_BLOCKS).all(|b| mask & 1 << b == 0 || adds(b))
        };
        out.structured = (out.c_blocks.iter().enumerate())
            .all(|(j, mask)| within(*mask, &|b| adds_column(b, j)))
            && (out.d_blocks.iter().enumerate())
                .all(|(j, mask)| within(*mask, &|b| adds_input(b, j)));
        out.weighted_alone = Point::ALL.iter().all(|p| {
            let slot = SLOT_OF_OUTPUT[Output::WeightedAcceleration(*p).index()];
            let zero = |col: &[Lane; OUTPUT_BLOCKS]| col[slot / LANES].0[slot % LANES] == 0.0;
            out.c_vehicle.iter().all(zero) && out.d.iter().all(zero)
        });
        out.dropped_max = dropped;
        out
    }

    /// The weighted accelerations at C, B1 and B2 of [`Self::outputs`], the same bits,
    /// without the other outputs: what the comfort statistics need after every step.
    /// W_ab has no feedthrough, so their rows are zero on the vehicle states and the
    /// inputs, and each is its filter's dot product added to the +0 that those zero
    /// products sum to in the outputs. A non-finite vehicle state or input (whose
    /// product with zero is NaN) takes the whole outputs.
    pub fn weighted_accelerations(&self, x: &PaddedState, u: &[f64; NU]) -> [f64; FILTER_BLOCKS] {
        // v * 0 is NaN exactly for an infinite or NaN v, and a NaN survives the sums: a
        // finiteness test without a branch or an integer compare per value (the x86-64
        // baseline has no 64-bit vector compare); the vehicle rows' padding is zero
        let mut probe = [0.0; 2];
        for block in &x.0[..FILTER_BLOCK] {
            for pair in block.0.chunks_exact(2) {
                probe[0] += pair[0] * 0.0;
                probe[1] += pair[1] * 0.0;
            }
        }
        for pair in u.chunks_exact(2) {
            probe[0] += pair[0] * 0.0;
            probe[1] += pair[1] * 0.0;
        }
        if self.weighted_alone && probe[0] + probe[1] == 0.0 {
            let dots = self.filter_dots(x);
            std::array::from_fn(|k| 0.0 + dots[k])
        } else {
            self.weighted_of_outputs(x, u)
        }
    }

    /// The weighted accelerations taken from all outputs (a non-finite value).
    #[cold]
    #[inline(never)]
    fn weighted_of_outputs(&self, x: &PaddedState, u: &[f64; NU]) -> [f64; FILTER_BLOCKS] {
        let mut y = [0.0; NY];
        self.outputs(x, u, &mut y);
        Point::ALL.map(|p| y[Output::WeightedAcceleration(p).index()])
    }

    /// x <- Phi x + Gamma0 u (+ Gamma1 du when `du` is given), on the widest
    /// instruction-set path the CPU has ([`Kernel::best`]).
    #[inline]
    pub fn step(&self, x: &mut PaddedState, u: &[f64; NU], du: Option<&[f64; NU]>) {
        self.step_on(self.kernel, x, u, du);
    }

    /// y = C x + D u, on the path of [`Self::step`].
    #[inline]
    pub fn outputs(&self, x: &PaddedState, u: &[f64; NU], y: &mut [f64; NY]) {
        self.outputs_on(self.kernel, x, u, y);
    }

    /// The output block that output `y` is computed in (the rows are grouped by the
    /// vehicle columns they depend on): with a non-finite state or input, a column
    /// reaches an output only if it is non-zero somewhere in the output's block (where
    /// 0 x inf is NaN), so this is part of what the outputs are then.
    pub fn output_block(y: usize) -> usize {
        SLOT_OF_OUTPUT[y] / LANES
    }

    /// [`Self::step`] on the path of `kernel` (the same bits on every path).
    #[inline]
    pub fn step_on(
        &self,
        kernel: Kernel,
        x: &mut PaddedState,
        u: &[f64; NU],
        du: Option<&[f64; NU]>,
    ) {
        kernel.step(self, x, u, du);
    }

    /// [`Self::outputs`] on the path of `kernel` (the same bits on every path).
    #[inline]
    pub fn outputs_on(&self, kernel: Kernel, x: &PaddedState, u: &[f64; NU], y: &mut [f64; NY]) {
        let rows = kernel.outputs(self, x, u);
        for (out, slot) in y.iter_mut().zip(SLOT_OF_OUTPUT) {
            *out = rows.blocks[slot / LANES].0[slot % LANES];
        }
        for (k, term) in rows.filters.iter().enumerate() {
            y[Output::WeightedAcceleration(Point::ALL[k]).index()] += term;
        }
    }

    /// Multiply-adds of one [`Self::step`] and [`Self::outputs`] with the inputs `u`
    /// and, for a ramp, their rates `du`, as the kernel executes them: 8 per column of a
    /// row block (the padding rows included), none for a zero input or rate, each
    /// output block over the columns and inputs of its structure (their path for a
    /// finite state), and the three filter dot products.
    pub fn multiply_adds(&self, u: &[f64; NU], du: Option<&[f64; NU]>) -> usize {
        let nonzero = |v: &[f64; NU]| v.iter().filter(|v| **v != 0.0).count();
        let (inputs, rates) = (nonzero(u), du.map_or(0, nonzero));
        let step = LANES * (STATE_BLOCKS * (N_VEHICLE + inputs + rates) + FILTER_BLOCKS * N_FILTER);
        let output_columns: usize = (0..OUTPUT_BLOCKS)
            .map(|b| {
                let columns = (0..N_VEHICLE).filter(|j| adds_column(b, *j)).count();
                let inputs = (0..NU)
                    .filter(|j| u[*j] != 0.0 && adds_input(b, *j))
                    .count();
                columns + inputs
            })
            .sum();
        step + LANES * output_columns + FILTER_BLOCKS * N_FILTER
    }

    /// The kernel of [`Self::step`], compiled once per instruction set by
    /// [`crate::sim::kernel`]. Each row's products are added in one fixed order, columns
    /// ascending: the vehicle states, the row's filter states, the inputs, the input
    /// rates. `ALL_BLOCKS` only chooses whether the five row blocks are accumulated
    /// together (wide registers) or two at a time, which does not change that order.
    ///
    /// Inputs and rates that are exactly zero are skipped (typically the active forces):
    /// their products are zeros, and adding a zero leaves every sum as it is (a sum that
    /// starts at +0 is never -0), so skipping them does not change a bit.
    #[inline(always)]
    pub(crate) fn step_rows<const ALL_BLOCKS: bool>(
        &self,
        x: &PaddedState,
        u: &[f64; NU],
        du: Option<&[f64; NU]>,
    ) -> StateRows {
        let mut next = [ZERO_LANE; STATE_BLOCKS];
        if ALL_BLOCKS {
            self.rows::<0, STATE_BLOCKS>(x, u, du, &mut next);
        } else {
            self.rows::<0, 2>(x, u, du, &mut next);
            self.rows::<2, 2>(x, u, du, &mut next);
            self.rows::<4, 1>(x, u, du, &mut next);
        }
        next
    }

    /// Row blocks `FIRST..FIRST + COUNT` of the next state into `next`.
    #[inline(always)]
    fn rows<const FIRST: usize, const COUNT: usize>(
        &self,
        x: &PaddedState,
        u: &[f64; NU],
        du: Option<&[f64; NU]>,
        next: &mut StateRows,
    ) {
        let mut acc = [[0.0; LANES]; COUNT];
        for (j, col) in self.phi_vehicle.iter().enumerate() {
            let xj = x.at(j);
            for (a, c) in acc.iter_mut().zip(&col[FIRST..FIRST + COUNT]) {
                axpy(a, &c.0, xj);
            }
        }
        for (j, col) in self.phi_filter.iter().enumerate() {
            for (b, a) in acc.iter_mut().enumerate() {
                if let Some(k) = (FIRST + b).checked_sub(FILTER_BLOCK) {
                    axpy(a, &col[k].0, x.0[FILTER_BLOCK + k].0[j]);
                }
            }
        }
        for (col, &uj) in self.gamma0.iter().zip(u) {
            if uj != 0.0 {
                for (a, c) in acc.iter_mut().zip(&col[FIRST..FIRST + COUNT]) {
                    axpy(a, &c.0, uj);
                }
            }
        }
        if let Some(du) = du {
            for (col, &dj) in self.gamma1.iter().zip(du) {
                if dj != 0.0 {
                    for (a, c) in acc.iter_mut().zip(&col[FIRST..FIRST + COUNT]) {
                        axpy(a, &c.0, dj);
                    }
                }
            }
        }
        for (n, a) in next[FIRST..FIRST + COUNT].iter_mut().zip(acc) {
            n.0 = a;
        }
    }

    /// The kernel of [`Self::outputs`] (see [`Self::step_rows`]): per output block the
    /// vehicle columns, ascending, then the non-zero inputs; then the weighted
    /// accelerations add their filter's dot product. The four blocks are accumulated
    /// together.
    ///
    /// Columns that are all zero in a block are left out of it. With finite states and
    /// inputs (always, short of a diverged run) leaving out their zero products changes
    /// no bit, and each block adds the columns of its rows' structure
    /// ([`BLOCK_COLUMNS`], [`BLOCK_INPUTS`]) without a branch; a non-finite value
    /// (whose product with zero is NaN) takes the exact sparse loop over the non-zero
    /// blocks of each column.
    #[inline(always)]
    pub(crate) fn output_rows(&self, x: &PaddedState, u: &[f64; NU]) -> OutputRows {
        // the padding rows are zero, so the whole blocks can be tested
        let mut finite = true;
        for block in &x.0 {
            for v in &block.0 {
                finite &= v.is_finite();
            }
        }
        for v in u {
            finite &= v.is_finite();
        }
        let mut acc = [[0.0; LANES]; OUTPUT_BLOCKS];
        if finite && self.structured {
            // the loops have constant bounds and are unrolled, so each block's column
            // test is resolved at compile time: no branch, no zero products
            for (j, col) in self.c_vehicle.iter().enumerate() {
                let xj = x.at(j);
                for (b, (a, c)) in acc.iter_mut().zip(col).enumerate() {
                    if adds_column(b, j) {
                        axpy(a, &c.0, xj);
                    }
                }
            }
            for (j, (col, &uj)) in self.d.iter().zip(u).enumerate() {
                if uj != 0.0 {
                    for (b, (a, c)) in acc.iter_mut().zip(col).enumerate() {
                        if adds_input(b, j) {
                            axpy(a, &c.0, uj);
                        }
                    }
                }
            }
        } else {
            for (j, (col, mask)) in self.c_vehicle.iter().zip(&self.c_blocks).enumerate() {
                let xj = x.at(j);
                for (b, (a, c)) in acc.iter_mut().zip(col).enumerate() {
                    if mask & 1 << b != 0 {
                        axpy(a, &c.0, xj);
                    }
                }
            }
            for ((col, mask), &uj) in self.d.iter().zip(&self.d_blocks).zip(u) {
                if uj != 0.0 {
                    for (b, (a, c)) in acc.iter_mut().zip(col).enumerate() {
                        if mask & 1 << b != 0 {
                            axpy(a, &c.0, uj);
                        }
                    }
                }
            }
        }
        // added to the rows by the caller: kept apart, the three rows do not split the
        // vector registers of the first block
        let dots = self.filter_dots(x);
        let filters = std::array::from_fn(|k| dots[k]);
        OutputRows {
            blocks: acc.map(Lane),
            filters,
        }
    }

    /// Each filter's dot product of its weighted-output row with its states, adding the
    /// products in column order, p0 + p1 + ... + p7 (what the sum of an iterator gives:
    /// it starts from -0, and -0 + p0 is p0), one filter per lane.
    #[inline(always)]
    fn filter_dots(&self, x: &PaddedState) -> [f64; FILTER_LANES] {
        let mut dots = [0.0; FILTER_LANES];
        for (j, c) in self.c_filter.iter().enumerate() {
            let filter = |k: usize| x.0[FILTER_BLOCK + k].0[j];
            let z = [filter(0), filter(1), filter(2), 0.0];
            for ((d, c), z) in dots.iter_mut().zip(c).zip(z) {
                *d = if j == 0 { c * z } else { *d + c * z };
            }
        }
        dots
    }
}

/// acc += col * s, eight lanes (the compiler keeps `acc` in vector registers).
#[inline(always)]
fn axpy(acc: &mut [f64; LANES], col: &[f64; LANES], s: f64) {
    for (a, c) in acc.iter_mut().zip(col.iter()) {
        *a += c * s;
    }
}

/// The last few discretisations, most recently used first. A semi-active controller
/// that switches between two damping levels, or a master that alternates two step
/// sizes, then never recomputes.
#[derive(Debug, Clone, Default)]
pub struct Cache {
    entries: Vec<Box<Discrete>>,
    /// How many discretisations were computed (for tests and benchmarks).
    pub computed: u64,
}

/// Entries kept.
pub const CACHE_SIZE: usize = 8;

impl Cache {
    /// The discretisation for `key`, computed with `system()` if it is not cached.
    #[inline]
    pub fn get(&mut self, key: Key, system: impl FnOnce() -> CoachSystem) -> &Discrete {
        // every step but the first after a change asks for the one used last: one
        // comparison, inlined into the step
        if !self.entries.first().is_some_and(|e| e.key == key) {
            self.bring_to_front(key, system);
        }
        &self.entries[0]
    }

    /// Moves the entry of `key` to the front, computing it if it is not cached.
    #[inline(never)]
    fn bring_to_front(&mut self, key: Key, system: impl FnOnce() -> CoachSystem) {
        if let Some(pos) = self.entries.iter().position(|e| e.key == key) {
            let e = self.entries.remove(pos);
            self.entries.insert(0, e);
        } else {
            let d = Discrete::new(&system(), key);
            self.computed += 1;
            if self.entries.len() == CACHE_SIZE {
                self.entries.pop();
            }
            self.entries.insert(0, d);
        }
    }

    /// Forgets everything (the vehicle changed).
    pub fn clear(&mut self) {
        self.entries.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_block_layout_drops_only_round_off() {
        use crate::model::matrices::Vehicle;
        use crate::model::params::VehicleParams;
        use crate::sim::system::Operating;
        let v = Vehicle::new(&VehicleParams::default()).unwrap();
        let op = Operating {
            zeta_c: 0.15,
            damping_factor: [0.3, 2.0],
        };
        let sys = CoachSystem::new(&v, op);
        for h in [1e-4, 1e-3, 1e-2, 0.1] {
            let d = Discrete::new(&sys, Key::new(h, op.zeta_c, op.damping_factor));
            assert!(d.dropped_max < 1e-13, "h = {h}: {}", d.dropped_max);
        }
    }

    #[test]
    fn the_padded_state_holds_the_state_vector() {
        let x: [f64; NX] = std::array::from_fn(|i| i as f64 + 1.0);
        let p = PaddedState::from_state(&x);
        assert_eq!(p.to_state(), x);
        for (i, v) in x.iter().enumerate() {
            assert_eq!(p.at(i), *v);
        }
        // the padding rows are zero, and every value sits at its padded row
        let placed: usize = p.0.iter().flat_map(|b| b.0).filter(|v| *v != 0.0).count();
        assert_eq!(placed, NX);
        assert_eq!((p.0[1].0[6], p.0[1].0[7]), (0.0, 0.0));
        assert_eq!(p.0[FILTER_BLOCK].0[0], x[N_VEHICLE]);
    }

    #[test]
    fn output_slots_are_distinct_and_in_the_blocks() {
        let mut seen = [false; OUTPUT_BLOCKS * LANES];
        for slot in SLOT_OF_OUTPUT {
            assert!(!seen[slot], "slot {slot} twice");
            seen[slot] = true;
        }
        // the weighted accelerations' filter terms are added by output index
        for p in Point::ALL {
            assert_eq!(
                Discrete::output_block(Output::WeightedAcceleration(p).index()),
                0
            );
        }
    }

    /// The outputs' fast path needs every discretisation of the coach to have the
    /// structure of BLOCK_COLUMNS and BLOCK_INPUTS, and the weighted accelerations'
    /// rows must be zero on the vehicle states and the inputs: for the default vehicle and with
    /// each parameter changed by 30 %, at several damping settings and step sizes.
    #[test]
    fn every_coach_has_the_output_structure() {
        use crate::model::matrices::Vehicle;
        use crate::model::params::{PARAMETERS, VehicleParams};
        use crate::sim::system::Operating;
        let mut vehicles = vec![VehicleParams::default()];
        for spec in PARAMETERS {
            let mut p = VehicleParams::default();
            *spec.value_mut(&mut p) *= 1.3;
            vehicles.push(p);
        }
        let mut checked = 0;
        for params in &vehicles {
            let Ok(v) = Vehicle::new(params) else {
                continue;
            };
            for damping_factor in [[1.0, 1.0], [0.0, 0.0], [0.3, 2.0]] {
                let op = Operating {
                    zeta_c: 0.15,
                    damping_factor,
                };
                let sys = CoachSystem::new(&v, op);
                for h in [1e-3, 0.05] {
                    let d = Discrete::new(&sys, Key::new(h, op.zeta_c, op.damping_factor));
                    let case = format!("{params:?}, factors {damping_factor:?}, h = {h}");
                    assert!(d.structured, "{case}");
                    assert!(d.weighted_alone, "{case}");
                    checked += 1;
                }
            }
        }
        // a few changed geometries are not valid vehicles; most are
        assert!(checked >= 6 * PARAMETERS.len() * 2 / 3, "{checked}");
    }
}
