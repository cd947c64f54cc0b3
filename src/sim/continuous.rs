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

use crate::sim::system::{CoachSystem, N_FILTER, N_VEHICLE, NU, NX, NY, Output};

/// Rows handled together.
const LANES: usize = 8;
/// One column segment of a row block.
type Lane = [f64; LANES];
/// Row blocks of the state derivative: two for the vehicle (rows 0..8, 8..14 and two
/// unused lanes), then one per filter.
const STATE_BLOCKS: usize = 5;
/// Row blocks of the vehicle part.
const VEHICLE_BLOCKS: usize = 2;
/// The three W_ab filters (C, B1, B2).
const FILTERS: usize = 3;
/// Row blocks of the outputs (26 in 32 lanes).
const OUTPUT_BLOCKS: usize = 4;
/// Index of the first weighted acceleration in the output vector.
const WEIGHTED: usize = 3;
/// Columns of a weighted-acceleration row: the vehicle, its own filter, the inputs.
const WEIGHTED_COLUMNS: usize = N_VEHICLE + N_FILTER + NU;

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
/// documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct Continuous {
    /// What this was built for.
    pub key: OperatingKey,
    /// A on the vehicle states: `[row block][vehicle column]`.
    a_vehicle: [[Lane; N_VEHICLE]; STATE_BLOCKS],
    /// A of each filter on its own states: `[filter][column]`.
    a_filter: [[Lane; N_FILTER]; FILTERS],
    /// B: `[row block][input]`.
    b: [[Lane; NU]; STATE_BLOCKS],
    /// C on the vehicle states: `[output block][vehicle column]`.
    c_vehicle: [[Lane; N_VEHICLE]; OUTPUT_BLOCKS],
    /// The weighted output of each filter on its own states.
    c_filter: [[f64; N_FILTER]; FILTERS],
    /// D: `[output block][input]`.
    d: [[Lane; NU]; OUTPUT_BLOCKS],
    /// The three weighted-acceleration rows of [C | D] on the vehicle states, the
    /// point's own filter and the inputs.
    weighted: [[f64; WEIGHTED_COLUMNS]; FILTERS],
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
            key,
            a_vehicle: [[zero; N_VEHICLE]; STATE_BLOCKS],
            a_filter: [[zero; N_FILTER]; FILTERS],
            b: [[zero; NU]; STATE_BLOCKS],
            c_vehicle: [[zero; N_VEHICLE]; OUTPUT_BLOCKS],
            c_filter: [[0.0; N_FILTER]; FILTERS],
            d: [[zero; NU]; OUTPUT_BLOCKS],
            weighted: [[0.0; WEIGHTED_COLUMNS]; FILTERS],
            dropped_max: 0.0,
        });
        let mut dropped: f64 = 0.0;
        for b in 0..STATE_BLOCKS {
            for lane in 0..block_len(b) {
                let i = block_row(b) + lane;
                for j in 0..NX {
                    let v = sys.a[(i, j)];
                    match (filter_of(i), filter_of(j)) {
                        (_, None) => out.a_vehicle[b][j][lane] = v,
                        (Some(fi), Some(fj)) if fi == fj => {
                            out.a_filter[fi][j - N_VEHICLE - fi * N_FILTER][lane] = v
                        }
                        _ => dropped = dropped.max(v.abs()),
                    }
                }
                for j in 0..NU {
                    out.b[b][j][lane] = sys.b[(i, j)];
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
            let row = &mut out.weighted[f];
            for j in 0..N_VEHICLE {
                row[j] = sys.c[(y, j)];
            }
            for j in 0..N_FILTER {
                row[N_VEHICLE + j] = sys.c[(y, N_VEHICLE + f * N_FILTER + j)];
            }
            for j in 0..NU {
                row[N_VEHICLE + N_FILTER + j] = sys.d[(y, j)];
            }
        }
        out.dropped_max = dropped;
        out
    }

    /// dx = A x + B u. Linear in (x, u), so it also gives the Jacobian's product with a
    /// direction: `derivatives(dx_seed, du_seed, ...)` = A dx_seed + B du_seed.
    #[inline]
    pub fn derivatives(&self, x: &[f64; NX], u: &[f64; NU], dx: &mut [f64; NX]) {
        let xv = &x[..N_VEHICLE];
        for b in 0..STATE_BLOCKS {
            let mut acc = [0.0; LANES];
            for (col, &xj) in self.a_vehicle[b].iter().zip(xv) {
                axpy(&mut acc, col, xj);
            }
            if b >= VEHICLE_BLOCKS {
                let f = b - VEHICLE_BLOCKS;
                let z = &x[N_VEHICLE + f * N_FILTER..N_VEHICLE + (f + 1) * N_FILTER];
                for (col, &zj) in self.a_filter[f].iter().zip(z) {
                    axpy(&mut acc, col, zj);
                }
            }
            for (col, &uj) in self.b[b].iter().zip(u) {
                axpy(&mut acc, col, uj);
            }
            let (row, n) = (block_row(b), block_len(b));
            dx[row..row + n].copy_from_slice(&acc[..n]);
        }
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

    /// The three weighted accelerations a_w at C, B1, B2 only (what the comfort
    /// integrals need at every derivative evaluation).
    #[inline]
    pub fn weighted(&self, x: &[f64; NX], u: &[f64; NU]) -> [f64; FILTERS] {
        std::array::from_fn(|f| {
            let row = &self.weighted[f];
            let z0 = N_VEHICLE + f * N_FILTER;
            let vehicle: f64 = row[..N_VEHICLE].iter().zip(x).map(|(c, v)| c * v).sum();
            let own: f64 = row[N_VEHICLE..N_VEHICLE + N_FILTER]
                .iter()
                .zip(&x[z0..z0 + N_FILTER])
                .map(|(c, z)| c * z)
                .sum();
            let inputs: f64 = row[N_VEHICLE + N_FILTER..]
                .iter()
                .zip(u)
                .map(|(d, v)| d * v)
                .sum();
            vehicle + own + inputs
        })
    }
}

/// acc += col * s, eight lanes.
#[inline(always)]
fn axpy(acc: &mut Lane, col: &Lane, s: f64) {
    for (a, c) in acc.iter_mut().zip(col.iter()) {
        *a += c * s;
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
        let aw = c.weighted(&x, &u);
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
