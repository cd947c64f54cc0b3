//! Continuous-time evaluation of the coach system at a point: x' = A x + B u and
//! y = C x + D u, for hosts that integrate the states with their own solver (a
//! Model Exchange host calls this thousands of times per simulated second).
//!
//! The numbers are those of [`CoachSystem`], the same matrices the exact discrete steps
//! exponentiate ([`crate::sim::discrete`]); only their storage differs. The system has a
//! block structure that a dense 38 x 38 product would waste time on: the vehicle rows
//! do not see the filters, and each W_ab filter sees the vehicle and itself only. So the
//! rows are kept in blocks of eight (vehicle rows 0..8 and 8..14, one block per filter),
//! each block as columns of eight lanes that the compiler keeps in vector registers:
//! a derivative is 5 x 20 + 3 x 8 short multiply-adds, with no allocation.
//!
//! A [`ContinuousCache`] keeps the layouts of the last few operating points (damping
//! ratio and damping factors, compared bit for bit), as the discrete cache does for
//! steps: a semi-active controller that switches between damping levels does not
//! reassemble; a factor that changes at every evaluation costs one assembly each.

use crate::sim::kernel::Kernel;
use crate::sim::system::{CoachSystem, N_FILTER, N_VEHICLE, NU, NX, NY, Output};

/// Rows handled together.
const LANES: usize = 8;
/// One column segment of a row block.
pub(crate) type Lane = [f64; LANES];
/// The three weighted-acceleration rows side by side, and a zero lane.
pub(crate) type Quad = [f64; 4];
/// Row blocks of the state derivative: two for the vehicle (rows 0..8, 8..14 and two
/// unused lanes), then one per filter.
pub(crate) const STATE_BLOCKS: usize = 5;
/// Row blocks of the vehicle part.
const VEHICLE_BLOCKS: usize = 2;
/// The three W_ab filters (C, B1, B2).
const FILTERS: usize = 3;
/// Row blocks of the outputs (26 in 32 lanes).
const OUTPUT_BLOCKS: usize = 4;
/// Index of the first weighted acceleration in the output vector.
const WEIGHTED: usize = 3;

/// What a layout depends on besides the vehicle: the damping ratio and the damping
/// factors, compared bit for bit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct OperatingKey {
    zeta_bits: u64,
    factor_bits: [u64; 2],
}

impl OperatingKey {
    /// The key of a damping ratio and two damping factors.
    pub fn new(zeta_c: f64, damping_factor: [f64; 2]) -> Self {
        Self {
            zeta_bits: zeta_c.to_bits(),
            factor_bits: damping_factor.map(f64::to_bits),
        }
    }
}

/// First row of state block `b`.
fn block_row(b: usize) -> usize {
    if b < VEHICLE_BLOCKS {
        b * LANES
    } else {
        N_VEHICLE + (b - VEHICLE_BLOCKS) * N_FILTER
    }
}

/// Rows in state block `b`.
fn block_len(b: usize) -> usize {
    if b == 1 { N_VEHICLE - LANES } else { LANES }
}

/// The filter a state belongs to, if any.
fn filter_of(i: usize) -> Option<usize> {
    (i >= N_VEHICLE).then(|| (i - N_VEHICLE) / N_FILTER)
}

/// A, B, C, D of one operating point in the evaluation layout (see the module
/// documentation). Aligned to a cache line, with the eight-lane arrays first, so that no
/// 256- or 512-bit load of a lane straddles two lines.
#[derive(Debug, Clone, PartialEq)]
#[repr(C, align(64))]
pub struct Continuous {
    /// A on the vehicle states: `[vehicle column][row block]`, the five blocks of a
    /// column side by side (the derivative accumulates them together).
    a_vehicle: [[Lane; STATE_BLOCKS]; N_VEHICLE],
    /// A of each filter on its own states: `[column][filter]`.
    a_filter: [[Lane; FILTERS]; N_FILTER],
    /// B: `[input][row block]`.
    b: [[Lane; STATE_BLOCKS]; NU],
    /// C on the vehicle states: `[output block][vehicle column]`.
    c_vehicle: [[Lane; N_VEHICLE]; OUTPUT_BLOCKS],
    /// The weighted output of each filter on its own states.
    c_filter: [[f64; N_FILTER]; FILTERS],
    /// D: `[output block][input]`.
    d: [[Lane; NU]; OUTPUT_BLOCKS],
    /// The three weighted-acceleration rows of [C | D] side by side (lane f: point f,
    /// the fourth lane zero), on the vehicle states, ...
    weighted_vehicle: [Quad; N_VEHICLE],
    /// ... the point's own filter states (column j of filter f in lane f) ...
    weighted_filter: [Quad; N_FILTER],
    /// ... and the inputs.
    weighted_input: [Quad; NU],
    /// The instruction-set path the derivatives run on ([`Kernel::best`]).
    kernel: Kernel,
    /// What this was built for.
    pub key: OperatingKey,
    /// Largest entry of A or C that the layout leaves out (zero: the structure is
    /// exact, which a test checks).
    pub dropped_max: f64,
}

impl Continuous {
    /// Stores `sys` in the evaluation layout.
    // matrix indices (i, j) address several arrays at once here
    #[allow(clippy::needless_range_loop)]
    pub fn new(sys: &CoachSystem, key: OperatingKey) -> Box<Self> {
        let zero = [0.0; LANES];
        let mut out = Box::new(Self {
            a_vehicle: [[zero; STATE_BLOCKS]; N_VEHICLE],
            a_filter: [[zero; FILTERS]; N_FILTER],
            b: [[zero; STATE_BLOCKS]; NU],
            c_vehicle: [[zero; N_VEHICLE]; OUTPUT_BLOCKS],
            c_filter: [[0.0; N_FILTER]; FILTERS],
            d: [[zero; NU]; OUTPUT_BLOCKS],
            weighted_vehicle: [[0.0; 4]; N_VEHICLE],
            weighted_filter: [[0.0; 4]; N_FILTER],
            weighted_input: [[0.0; 4]; NU],
            kernel: Kernel::best(),
            key,
            dropped_max: 0.0,
        });
        let mut dropped: f64 = 0.0;
        for b in 0..STATE_BLOCKS {
            for lane in 0..block_len(b) {
                let i = block_row(b) + lane;
                for j in 0..NX {
                    let v = sys.a[(i, j)];
                    match (filter_of(i), filter_of(j)) {
                        (_, None) => out.a_vehicle[j][b][lane] = v,
                        (Some(fi), Some(fj)) if fi == fj => {
                            out.a_filter[j - N_VEHICLE - fi * N_FILTER][fi][lane] = v
                        }
                        _ => dropped = dropped.max(v.abs()),
                    }
                }
                for j in 0..NU {
                    out.b[j][b][lane] = sys.b[(i, j)];
                }
            }
        }
        for y in 0..NY {
            let (block, lane) = (y / LANES, y % LANES);
            for j in 0..NU {
                out.d[block][j][lane] = sys.d[(y, j)];
            }
            for j in 0..NX {
                let v = sys.c[(y, j)];
                match filter_of(j) {
                    None => out.c_vehicle[block][j][lane] = v,
                    Some(f) if y == WEIGHTED + f => {
                        out.c_filter[f][j - N_VEHICLE - f * N_FILTER] = v
                    }
                    Some(_) => dropped = dropped.max(v.abs()),
                }
            }
        }
        for f in 0..FILTERS {
            let y = Output::WeightedAcceleration(crate::model::points::Point::ALL[f]).index();
            for j in 0..N_VEHICLE {
                out.weighted_vehicle[j][f] = sys.c[(y, j)];
            }
            for j in 0..N_FILTER {
                out.weighted_filter[j][f] = sys.c[(y, N_VEHICLE + f * N_FILTER + j)];
            }
            for j in 0..NU {
                out.weighted_input[j][f] = sys.d[(y, j)];
            }
        }
        out.dropped_max = dropped;
        out
    }

    /// dx = A x + B u. Linear in (x, u), so it also gives the Jacobian's product with a
    /// direction: `derivatives(dx_seed, du_seed, ...)` = A dx_seed + B du_seed.
    #[inline]
    pub fn derivatives(&self, x: &[f64; NX], u: &[f64; NU], dx: &mut [f64; NX]) {
        self.derivatives_and_weighted_on(self.kernel, x, u, dx);
    }

    /// dx = A x + B u and the three weighted accelerations at C, B1, B2
    /// (what the comfort integrals need) in one pass, on the path the CPU has.
    #[inline]
    pub fn derivatives_and_weighted(
        &self,
        x: &[f64; NX],
        u: &[f64; NU],
        dx: &mut [f64; NX],
    ) -> [f64; FILTERS] {
        self.derivatives_and_weighted_on(self.kernel, x, u, dx)
    }

    /// [`Self::derivatives_and_weighted`] on the path `kernel` (tests compare the paths).
    #[inline]
    pub fn derivatives_and_weighted_on(
        &self,
        kernel: Kernel,
        x: &[f64; NX],
        u: &[f64; NU],
        dx: &mut [f64; NX],
    ) -> [f64; FILTERS] {
        let (rows, aw) = kernel.continuous(self, x, u);
        for (b, block) in rows.iter().enumerate() {
            let (row, n) = (block_row(b), block_len(b));
            dx[row..row + n].copy_from_slice(&block[..n]);
        }
        [aw[0], aw[1], aw[2]]
    }

    /// The body of [`Self::derivatives_and_weighted_on`], compiled once per instruction
    /// set by [`crate::sim::kernel`]. Each row adds its products in column order: the 14
    /// vehicle columns, its filter's 8 (filter rows only), then the inputs; the five row
    /// blocks are accumulated together so that their chains of additions overlap.
    /// Inputs that are exactly zero are skipped: their products are zeros, and adding a
    /// zero changes no sum that starts at +0 (it never becomes -0). The weighted rows
    /// add the vehicle, own-filter and input products in three sums, then those.
    #[inline(always)]
    pub(crate) fn derivative_rows(
        &self,
        x: &[f64; NX],
        u: &[f64; NU],
    ) -> ([Lane; STATE_BLOCKS], Quad) {
        let mut acc = [[0.0; LANES]; STATE_BLOCKS];
        let mut vehicle = [0.0; 4];
        for ((col, w), &xj) in self.a_vehicle.iter().zip(&self.weighted_vehicle).zip(x) {
            for (a, c) in acc.iter_mut().zip(col) {
                axpy(a, c, xj);
            }
            quad_axpy(&mut vehicle, w, &[xj; 4]);
        }
        let mut own = [0.0; 4];
        for (j, (col, w)) in self.a_filter.iter().zip(&self.weighted_filter).enumerate() {
            let z: [f64; FILTERS] = std::array::from_fn(|f| x[N_VEHICLE + f * N_FILTER + j]);
            for ((a, c), &zf) in acc[VEHICLE_BLOCKS..].iter_mut().zip(col).zip(&z) {
                axpy(a, c, zf);
            }
            quad_axpy(&mut own, w, &[z[0], z[1], z[2], 0.0]);
        }
        let mut inputs = [0.0; 4];
        for ((col, w), &uj) in self.b.iter().zip(&self.weighted_input).zip(u) {
            if uj != 0.0 {
                for (a, c) in acc.iter_mut().zip(col) {
                    axpy(a, c, uj);
                }
                quad_axpy(&mut inputs, w, &[uj; 4]);
            }
        }
        let aw = std::array::from_fn(|f| vehicle[f] + own[f] + inputs[f]);
        (acc, aw)
    }

    /// y = C x + D u (linear too, like [`Self::derivatives`]).
    #[inline]
    pub fn outputs(&self, x: &[f64; NX], u: &[f64; NU], y: &mut [f64; NY]) {
        let mut all = [0.0; OUTPUT_BLOCKS * LANES];
        for (b, out) in all.chunks_exact_mut(LANES).enumerate() {
            let mut acc = [0.0; LANES];
            for (col, &xj) in self.c_vehicle[b].iter().zip(&x[..N_VEHICLE]) {
                axpy(&mut acc, col, xj);
            }
            for (col, &uj) in self.d[b].iter().zip(u) {
                axpy(&mut acc, col, uj);
            }
            out.copy_from_slice(&acc);
        }
        for (f, row) in self.c_filter.iter().enumerate() {
            let z0 = N_VEHICLE + f * N_FILTER;
            all[WEIGHTED + f] += row
                .iter()
                .zip(&x[z0..z0 + N_FILTER])
                .map(|(c, z)| c * z)
                .sum::<f64>();
        }
        y.copy_from_slice(&all[..NY]);
    }
}

/// acc += col * s, eight lanes.
#[inline(always)]
fn axpy(acc: &mut Lane, col: &Lane, s: f64) {
    for (a, c) in acc.iter_mut().zip(col.iter()) {
        *a += c * s;
    }
}

/// acc += col * s lane by lane, four lanes.
#[inline(always)]
fn quad_axpy(acc: &mut Quad, col: &Quad, s: &Quad) {
    for ((a, c), v) in acc.iter_mut().zip(col).zip(s) {
        *a += c * v;
    }
}

/// The layouts of the last few operating points, most recently used first.
#[derive(Debug, Clone, Default)]
pub struct ContinuousCache {
    entries: Vec<Box<Continuous>>,
    /// How many layouts were assembled (for tests and benchmarks).
    pub computed: u64,
}

/// Entries kept.
pub const CACHE_SIZE: usize = 4;

impl ContinuousCache {
    /// The layout for `key`, assembled from `system()` if it is not cached.
    pub fn get(&mut self, key: OperatingKey, system: impl FnOnce() -> CoachSystem) -> &Continuous {
        if let Some(pos) = self.entries.iter().position(|e| e.key == key) {
            if pos != 0 {
                let e = self.entries.remove(pos);
                self.entries.insert(0, e);
            }
        } else {
            let c = Continuous::new(&system(), key);
            self.computed += 1;
            if self.entries.len() == CACHE_SIZE {
                self.entries.pop();
            }
            self.entries.insert(0, c);
        }
        &self.entries[0]
    }

    /// Forgets everything (the vehicle changed).
    pub fn clear(&mut self) {
        self.entries.clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::matrices::Vehicle;
    use crate::model::params::VehicleParams;
    use crate::sim::system::Operating;
    use nalgebra::DVector;

    fn system(factors: [f64; 2]) -> CoachSystem {
        let v = Vehicle::new(&VehicleParams::default()).unwrap();
        CoachSystem::new(
            &v,
            Operating {
                zeta_c: 0.15,
                damping_factor: factors,
            },
        )
    }

    /// A state and inputs of realistic size: coordinates of mm, momenta of hundreds,
    /// filter states of mm/s.
    fn point() -> ([f64; NX], [f64; NU]) {
        let x = std::array::from_fn(|i| {
            let scale = if i < 7 {
                1e-3
            } else if i < N_VEHICLE {
                3e2
            } else {
                1e-2
            };
            scale * ((i as f64 * 1.7).sin() + 0.3)
        });
        (x, [1e-3, -2e-3, 5e-4, 1.5e-3, 2e3, -1e3])
    }

    #[test]
    fn the_layout_leaves_out_only_exact_zeros() {
        for f in [[1.0, 1.0], [0.3, 2.5], [0.0, 0.0]] {
            let c = Continuous::new(&system(f), OperatingKey::new(0.15, f));
            assert_eq!(c.dropped_max, 0.0, "factors {f:?}");
        }
    }

    #[test]
    fn derivatives_and_outputs_equal_the_dense_system() {
        let sys = system([0.7, 1.9]);
        let c = Continuous::new(&sys, OperatingKey::new(0.15, [0.7, 1.9]));
        let (x, u) = point();
        let (xd, ud) = (
            DVector::from_column_slice(&x),
            DVector::from_column_slice(&u),
        );
        let dense_dx = &sys.a * &xd + &sys.b * &ud;
        let dense_y = &sys.c * &xd + &sys.d * &ud;
        let mut dx = [0.0; NX];
        c.derivatives(&x, &u, &mut dx);
        for i in 0..NX {
            let scale = (0..NX)
                .map(|j| (sys.a[(i, j)] * x[j]).abs())
                .chain((0..NU).map(|j| (sys.b[(i, j)] * u[j]).abs()))
                .fold(0.0, f64::max);
            assert!(
                (dx[i] - dense_dx[i]).abs() <= 1e-14 * scale,
                "row {i}: {} vs {}",
                dx[i],
                dense_dx[i]
            );
        }
        let mut y = [0.0; NY];
        c.outputs(&x, &u, &mut y);
        let aw = c.derivatives_and_weighted(&x, &u, &mut [0.0; NX]);
        for k in 0..NY {
            let scale = (0..NX)
                .map(|j| (sys.c[(k, j)] * x[j]).abs())
                .chain((0..NU).map(|j| (sys.d[(k, j)] * u[j]).abs()))
                .fold(1e-300, f64::max);
            assert!((y[k] - dense_y[k]).abs() <= 1e-14 * scale, "output {k}");
        }
        for f in 0..FILTERS {
            assert!((aw[f] - y[WEIGHTED + f]).abs() <= 1e-14 * y[WEIGHTED + f].abs().max(1e-300));
        }
    }

    /// Every instruction-set path gives the bits of the dense system summed row by row in
    /// column order (the 38 state columns, the zeros of the other filters included, then
    /// the inputs): the same order, so the same roundings, on any CPU.
    #[test]
    // (i, j) index the dense matrices and the vectors together
    #[allow(clippy::needless_range_loop)]
    fn every_kernel_path_gives_the_bits_of_the_dense_sums_in_column_order() {
        let sys = system([0.7, 1.9]);
        let c = Continuous::new(&sys, OperatingKey::new(0.15, [0.7, 1.9]));
        let (x0, u0) = point();
        // the point, with some zero inputs (skipped), with signed zeros in the states,
        // and scaled over six decades
        let mut cases = vec![(x0, u0)];
        cases.push((x0, [u0[0], 0.0, u0[2], -0.0, 0.0, u0[5]]));
        let mut signed = x0;
        for i in (0..NX).step_by(5) {
            signed[i] = if i % 2 == 0 { 0.0 } else { -0.0 };
        }
        cases.push((signed, u0));
        for k in -3..3 {
            let f = 10f64.powi(k);
            cases.push((x0.map(|v| v * f), u0.map(|v| v / f)));
        }
        let paths = Kernel::supported();
        assert!(!paths.is_empty());
        for (x, u) in cases {
            let dense_dx: [f64; NX] = std::array::from_fn(|i| {
                let mut sum = 0.0;
                for j in 0..NX {
                    sum += sys.a[(i, j)] * x[j];
                }
                for j in 0..NU {
                    sum += sys.b[(i, j)] * u[j];
                }
                sum
            });
            let dense_aw: [f64; FILTERS] = std::array::from_fn(|f| {
                let y = WEIGHTED + f;
                let (mut vehicle, mut own, mut inputs) = (0.0, 0.0, 0.0);
                for j in 0..N_VEHICLE {
                    vehicle += sys.c[(y, j)] * x[j];
                }
                for j in N_VEHICLE + f * N_FILTER..N_VEHICLE + (f + 1) * N_FILTER {
                    own += sys.c[(y, j)] * x[j];
                }
                for j in 0..NU {
                    inputs += sys.d[(y, j)] * u[j];
                }
                vehicle + own + inputs
            });
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            for &kernel in &paths {
                let mut dx = [f64::NAN; NX];
                let aw = c.derivatives_and_weighted_on(kernel, &x, &u, &mut dx);
                assert_eq!(
                    bits(&dx),
                    bits(&dense_dx),
                    "{:?}: derivatives",
                    kernel.path()
                );
                assert_eq!(bits(&aw), bits(&dense_aw), "{:?}: weighted", kernel.path());
            }
        }
    }

    #[test]
    fn the_cache_assembles_each_operating_point_once() {
        let mut cache = ContinuousCache::default();
        for round in 0..3 {
            for f in [[1.0, 1.0], [0.5, 0.5]] {
                cache.get(OperatingKey::new(0.15, f), || system(f));
            }
            assert_eq!(cache.computed, 2, "round {round}");
        }
        for k in 0..CACHE_SIZE + 1 {
            let f = [2.0 + k as f64, 1.0];
            cache.get(OperatingKey::new(0.15, f), || system(f));
        }
        // the first point was the least recently used of CACHE_SIZE + 1 newer ones
        cache.get(OperatingKey::new(0.15, [1.0, 1.0]), || system([1.0, 1.0]));
        assert_eq!(cache.computed, 2 + CACHE_SIZE as u64 + 1 + 1);
    }
}
