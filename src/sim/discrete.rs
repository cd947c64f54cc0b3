//! Exact discretisation of the coach system over one communication step, and a small
//! cache of discretisations.
//!
//! With the inputs a ramp over the step, u(t + s) = u0 + s du, the augmented state
//! [x; u; du] obeys a linear system with the block matrix
//! `[[A, B, 0], [0, 0, I], [0, 0, 0]]`, so one matrix exponential of that matrix times h
//! gives `x(h) = Phi x0 + Gamma0 u0 + Gamma1 du` exactly: Gamma0 is the zero-order-hold
//! input matrix and Gamma1 the first-order-hold correction for ramps.
//!
//! The momenta in the state are of order 1e3 while the coordinates are of order 1e-3, so
//! A has entries from 1e-6 to 1e7. Before the exponential the block matrix is balanced by
//! a diagonal similarity with powers of two (exact in floating point), which keeps the
//! scaling-and-squaring of `exp()` short and accurate.

use nalgebra::DMatrix;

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
/// One column segment of a row block.
type Lane = [f64; LANES];
/// Padded state length: vehicle rows 0..14 (+2 zero rows), filters at rows 16, 24, 32,
/// so that every filter is exactly one row block.
const NXP: usize = 40;
/// Row blocks of the state.
const STATE_BLOCKS: usize = NXP / LANES;
/// First padded row of the filters.
const FILTER_ROW: usize = 16;
/// Row blocks of the outputs (26 padded to 32).
const OUTPUT_BLOCKS: usize = 4;

/// Position of state `i` in the padded layout.
fn padded(i: usize) -> usize {
    if i < N_VEHICLE {
        i
    } else {
        i - N_VEHICLE + FILTER_ROW
    }
}

/// One discretised system, stored in row blocks of eight in the block structure of the
/// system, so that a step is a few short, register-resident multiply-adds with no
/// allocation: the vehicle does not see the filters, and each filter sees the vehicle
/// and itself.
#[derive(Debug, Clone, PartialEq)]
pub struct Discrete {
    /// What this was computed for.
    pub key: Key,
    /// Phi on the vehicle states: `[row block][vehicle column]`.
    phi_vehicle: [[Lane; N_VEHICLE]; STATE_BLOCKS],
    /// Phi of each filter on its own states: `[filter][column]`.
    phi_filter: [[Lane; N_FILTER]; 3],
    /// Gamma0 (held inputs): `[row block][input]`.
    gamma0: [[Lane; NU]; STATE_BLOCKS],
    /// Gamma1 (input rates): `[row block][input]`.
    gamma1: [[Lane; NU]; STATE_BLOCKS],
    /// C on the vehicle states: `[output block][k]` for the k-th column of the block
    /// that is not all zero (coordinates, rates and strokes are sparse rows).
    c_vehicle: [[Lane; N_VEHICLE]; OUTPUT_BLOCKS],
    /// Which vehicle column each entry of `c_vehicle` is, and how many there are.
    c_columns: [([u8; N_VEHICLE], usize); OUTPUT_BLOCKS],
    /// Weighted output of each filter on its own states.
    c_filter: [[f64; N_FILTER]; 3],
    /// D: `[output block][k]` for the non-zero input columns of the block.
    d: [[Lane; NU]; OUTPUT_BLOCKS],
    /// Which input each entry of `d` is, and how many there are.
    d_columns: [([u8; NU], usize); OUTPUT_BLOCKS],
    /// Largest entry that the block layout drops (zero up to round-off).
    pub dropped_max: f64,
}

/// Balances `m` in place by D^-1 m D with D a diagonal of powers of two (Parlett and
/// Reinsch); returns the diagonal. Rows or columns that are zero off the diagonal are
/// left alone.
fn balance(m: &mut DMatrix<f64>) -> Vec<f64> {
    let n = m.nrows();
    let mut scale = vec![1.0; n];
    for _sweep in 0..100 {
        let mut converged = true;
        for i in 0..n {
            let c: f64 = (0..n).filter(|&j| j != i).map(|j| m[(j, i)].abs()).sum();
            let r: f64 = (0..n).filter(|&j| j != i).map(|j| m[(i, j)].abs()).sum();
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let (mut c2, mut f) = (c, 1.0);
            let total = c + r;
            while c2 < r / 2.0 {
                f *= 2.0;
                c2 *= 4.0;
            }
            while c2 > r * 2.0 {
                f /= 2.0;
                c2 /= 4.0;
            }
            if (c * f + r / f) < 0.95 * total {
                converged = false;
                scale[i] *= f;
                for j in 0..n {
                    m[(i, j)] /= f;
                    m[(j, i)] *= f;
                }
            }
        }
        if converged {
            break;
        }
    }
    scale
}

/// exp(m) through balancing: exp(D^-1 m D) = D^-1 exp(m) D.
pub fn expm_balanced(m: &DMatrix<f64>) -> DMatrix<f64> {
    let mut b = m.clone();
    let d = balance(&mut b);
    let mut e = b.exp();
    let n = m.nrows();
    for i in 0..n {
        for j in 0..n {
            e[(i, j)] *= d[i] / d[j];
        }
    }
    e
}

/// Phi, Gamma0 and Gamma1 of `sys` over a step of `step_s` seconds, as dense matrices.
pub fn discretise_dense(
    sys: &CoachSystem,
    step_s: f64,
) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let n = NX + 2 * NU;
    let mut m = DMatrix::zeros(n, n);
    m.view_mut((0, 0), (NX, NX)).copy_from(&(&sys.a * step_s));
    m.view_mut((0, NX), (NX, NU)).copy_from(&(&sys.b * step_s));
    for i in 0..NU {
        m[(NX + i, NX + NU + i)] = step_s;
    }
    let e = expm_balanced(&m);
    (
        e.view((0, 0), (NX, NX)).into_owned(),
        e.view((0, NX), (NX, NU)).into_owned(),
        e.view((0, NX + NU), (NX, NU)).into_owned(),
    )
}

impl Discrete {
    /// Discretises `sys` over `step_s` and stores it in the step layout.
    // matrix indices (i, j) address several arrays at once here
    #[allow(clippy::needless_range_loop)]
    pub fn new(sys: &CoachSystem, key: Key) -> Box<Self> {
        let step_s = f64::from_bits(key.step_bits);
        let (phi, gamma0, gamma1) = discretise_dense(sys, step_s);
        let zero = [0.0; LANES];
        let mut out = Box::new(Self {
            key,
            phi_vehicle: [[zero; N_VEHICLE]; STATE_BLOCKS],
            phi_filter: [[zero; N_FILTER]; 3],
            gamma0: [[zero; NU]; STATE_BLOCKS],
            gamma1: [[zero; NU]; STATE_BLOCKS],
            c_vehicle: [[zero; N_VEHICLE]; OUTPUT_BLOCKS],
            c_filter: [[0.0; N_FILTER]; 3],
            c_columns: [([0; N_VEHICLE], 0); OUTPUT_BLOCKS],
            d: [[zero; NU]; OUTPUT_BLOCKS],
            d_columns: [([0; NU], 0); OUTPUT_BLOCKS],
            dropped_max: 0.0,
        });
        let filter_of = |i: usize| (i >= N_VEHICLE).then(|| (i - N_VEHICLE) / N_FILTER);
        let mut dropped: f64 = 0.0;
        for i in 0..NX {
            let (block, lane) = (padded(i) / LANES, padded(i) % LANES);
            for j in 0..NX {
                let v = phi[(i, j)];
                match (filter_of(i), filter_of(j)) {
                    (_, None) => out.phi_vehicle[block][j][lane] = v,
                    (Some(fi), Some(fj)) if fi == fj => {
                        out.phi_filter[fi][(j - N_VEHICLE) % N_FILTER][lane] = v
                    }
                    _ => dropped = dropped.max(v.abs()),
                }
            }
            for j in 0..NU {
                out.gamma0[block][j][lane] = gamma0[(i, j)];
                out.gamma1[block][j][lane] = gamma1[(i, j)];
            }
        }
        let mut c_dense = [[zero; N_VEHICLE]; OUTPUT_BLOCKS];
        let mut d_dense = [[zero; NU]; OUTPUT_BLOCKS];
        for y in 0..NY {
            let (block, lane) = (y / LANES, y % LANES);
            for j in 0..NU {
                d_dense[block][j][lane] = sys.d[(y, j)];
            }
            for j in 0..NX {
                let v = sys.c[(y, j)];
                match filter_of(j) {
                    None => c_dense[block][j][lane] = v,
                    Some(f) if y == 3 + f => out.c_filter[f][(j - N_VEHICLE) % N_FILTER] = v,
                    Some(_) => dropped = dropped.max(v.abs()),
                }
            }
        }
        for b in 0..OUTPUT_BLOCKS {
            for (j, col) in c_dense[b].iter().enumerate() {
                if col.iter().any(|v| *v != 0.0) {
                    let (idx, n) = &mut out.c_columns[b];
                    out.c_vehicle[b][*n] = *col;
                    idx[*n] = j as u8;
                    *n += 1;
                }
            }
            for (j, col) in d_dense[b].iter().enumerate() {
                if col.iter().any(|v| *v != 0.0) {
                    let (idx, n) = &mut out.d_columns[b];
                    out.d[b][*n] = *col;
                    idx[*n] = j as u8;
                    *n += 1;
                }
            }
        }
        out.dropped_max = dropped;
        out
    }

    /// x <- Phi x + Gamma0 u (+ Gamma1 du when `du` is given).
    #[inline]
    pub fn step(&self, x: &mut [f64; NX], u: &[f64; NU], du: Option<&[f64; NU]>) {
        let mut xp = [0.0; NXP];
        xp[..N_VEHICLE].copy_from_slice(&x[..N_VEHICLE]);
        xp[FILTER_ROW..].copy_from_slice(&x[N_VEHICLE..]);
        // inputs that are exactly zero (typically the active forces) cost nothing
        let (mut active, mut n_active) = ([0usize; NU], 0);
        for (j, uj) in u.iter().enumerate() {
            if *uj != 0.0 {
                active[n_active] = j;
                n_active += 1;
            }
        }
        let mut next = [0.0; NXP];
        for (b, out) in next.chunks_exact_mut(LANES).enumerate() {
            let mut acc = [0.0; LANES];
            for (col, &xj) in self.phi_vehicle[b].iter().zip(xp[..N_VEHICLE].iter()) {
                axpy(&mut acc, col, xj);
            }
            if b >= FILTER_ROW / LANES {
                let k = b - FILTER_ROW / LANES;
                let z = &xp[FILTER_ROW + k * N_FILTER..FILTER_ROW + (k + 1) * N_FILTER];
                for (col, &zj) in self.phi_filter[k].iter().zip(z.iter()) {
                    axpy(&mut acc, col, zj);
                }
            }
            for &j in &active[..n_active] {
                axpy(&mut acc, &self.gamma0[b][j], u[j]);
            }
            if let Some(du) = du {
                for (col, &dj) in self.gamma1[b].iter().zip(du.iter()) {
                    axpy(&mut acc, col, dj);
                }
            }
            out.copy_from_slice(&acc);
        }
        x[..N_VEHICLE].copy_from_slice(&next[..N_VEHICLE]);
        x[N_VEHICLE..].copy_from_slice(&next[FILTER_ROW..]);
    }

    /// y = C x + D u.
    #[inline]
    pub fn outputs(&self, x: &[f64; NX], u: &[f64; NU], y: &mut [f64; NY]) {
        let mut all = [0.0; OUTPUT_BLOCKS * LANES];
        for (b, out) in all.chunks_exact_mut(LANES).enumerate() {
            let mut acc = [0.0; LANES];
            let (idx, n) = &self.c_columns[b];
            for (col, j) in self.c_vehicle[b][..*n].iter().zip(idx.iter()) {
                axpy(&mut acc, col, x[*j as usize]);
            }
            let (idx, n) = &self.d_columns[b];
            for (col, j) in self.d[b][..*n].iter().zip(idx.iter()) {
                let uj = u[*j as usize];
                if uj != 0.0 {
                    axpy(&mut acc, col, uj);
                }
            }
            out.copy_from_slice(&acc);
        }
        for (k, row) in self.c_filter.iter().enumerate() {
            let z0 = N_VEHICLE + k * N_FILTER;
            all[3 + k] += row
                .iter()
                .zip(x[z0..z0 + N_FILTER].iter())
                .map(|(c, z)| c * z)
                .sum::<f64>();
        }
        y.copy_from_slice(&all[..NY]);
    }
}

/// acc += col * s, eight lanes (the compiler keeps `acc` in vector registers).
#[inline(always)]
fn axpy(acc: &mut Lane, col: &Lane, s: f64) {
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
    pub fn get(&mut self, key: Key, system: impl FnOnce() -> CoachSystem) -> &Discrete {
        if let Some(pos) = self.entries.iter().position(|e| e.key == key) {
            if pos != 0 {
                let e = self.entries.remove(pos);
                self.entries.insert(0, e);
            }
        } else {
            let d = Discrete::new(&system(), key);
            self.computed += 1;
            if self.entries.len() == CACHE_SIZE {
                self.entries.pop();
            }
            self.entries.insert(0, d);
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

    #[test]
    fn balanced_exponential_matches_plain_one_on_a_tame_matrix() {
        let m = DMatrix::from_row_slice(3, 3, &[-1.0, 2.0, 0.0, 0.0, -3.0, 1e3, 0.0, 0.0, -0.5]);
        let (a, b) = (expm_balanced(&(&m * 0.01)), (&m * 0.01).exp());
        assert!((a - b).amax() < 1e-12);
    }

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
    fn exponential_of_a_rotation() {
        let w = 2.0;
        let m = DMatrix::from_row_slice(2, 2, &[0.0, w, -w, 0.0]);
        let e = expm_balanced(&m);
        assert!((e[(0, 0)] - w.cos()).abs() < 1e-14);
        assert!((e[(0, 1)] - w.sin()).abs() < 1e-14);
    }
}
