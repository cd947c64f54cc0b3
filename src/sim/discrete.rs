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
    /// Step size [s], as bits.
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

/// One discretised system, stored column by column in the block structure of the
/// system so that a step is a few short, contiguous multiply-adds (no allocation):
/// the vehicle does not see the filters, and each filter sees the vehicle and itself.
#[derive(Debug, Clone, PartialEq)]
pub struct Discrete {
    /// What this was computed for.
    pub key: Key,
    /// Columns of Phi for the vehicle states (all rows).
    phi_vehicle: [[f64; NX]; N_VEHICLE],
    /// Phi of each filter on its own states: `[filter][column][row]`.
    phi_filter: [[[f64; N_FILTER]; N_FILTER]; 3],
    /// Columns of Gamma0 (held inputs).
    gamma0: [[f64; NX]; NU],
    /// Columns of Gamma1 (input rates).
    gamma1: [[f64; NX]; NU],
    /// Columns of C for the vehicle states.
    c_vehicle: [[f64; NY]; N_VEHICLE],
    /// Weighted output of each filter on its own states.
    c_filter: [[f64; N_FILTER]; 3],
    /// Columns of D.
    d: [[f64; NY]; NU],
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
    pub fn new(sys: &CoachSystem, key: Key) -> Box<Self> {
        let step_s = f64::from_bits(key.step_bits);
        let (phi, gamma0, gamma1) = discretise_dense(sys, step_s);
        let mut out = Box::new(Self {
            key,
            phi_vehicle: [[0.0; NX]; N_VEHICLE],
            phi_filter: [[[0.0; N_FILTER]; N_FILTER]; 3],
            gamma0: [[0.0; NX]; NU],
            gamma1: [[0.0; NX]; NU],
            c_vehicle: [[0.0; NY]; N_VEHICLE],
            c_filter: [[0.0; N_FILTER]; 3],
            d: [[0.0; NY]; NU],
            dropped_max: 0.0,
        });
        let filter_of = |i: usize| (i >= N_VEHICLE).then(|| (i - N_VEHICLE) / N_FILTER);
        let mut dropped: f64 = 0.0;
        for j in 0..NX {
            for i in 0..NX {
                let v = phi[(i, j)];
                match (filter_of(i), filter_of(j)) {
                    (_, None) => out.phi_vehicle[j][i] = v,
                    (Some(fi), Some(fj)) if fi == fj => {
                        out.phi_filter[fi][(j - N_VEHICLE) % N_FILTER][(i - N_VEHICLE) % N_FILTER] =
                            v
                    }
                    _ => dropped = dropped.max(v.abs()),
                }
            }
        }
        for j in 0..NU {
            for i in 0..NX {
                out.gamma0[j][i] = gamma0[(i, j)];
                out.gamma1[j][i] = gamma1[(i, j)];
            }
            for y in 0..NY {
                out.d[j][y] = sys.d[(y, j)];
            }
        }
        for j in 0..NX {
            for y in 0..NY {
                let v = sys.c[(y, j)];
                match filter_of(j) {
                    None => out.c_vehicle[j][y] = v,
                    Some(f) if y == 3 + f => out.c_filter[f][(j - N_VEHICLE) % N_FILTER] = v,
                    Some(_) => dropped = dropped.max(v.abs()),
                }
            }
        }
        out.dropped_max = dropped;
        out
    }

    /// x <- Phi x + Gamma0 u (+ Gamma1 du when `du` is given).
    #[inline]
    pub fn step(&self, x: &mut [f64; NX], u: &[f64; NU], du: Option<&[f64; NU]>) {
        let mut next = [0.0; NX];
        for (col, &xj) in self.phi_vehicle.iter().zip(x[..N_VEHICLE].iter()) {
            for (n, c) in next.iter_mut().zip(col.iter()) {
                *n += c * xj;
            }
        }
        for (k, block) in self.phi_filter.iter().enumerate() {
            let z0 = N_VEHICLE + k * N_FILTER;
            let mut z = [0.0; N_FILTER];
            for (col, &xj) in block.iter().zip(x[z0..z0 + N_FILTER].iter()) {
                for (n, c) in z.iter_mut().zip(col.iter()) {
                    *n += c * xj;
                }
            }
            for (n, zi) in next[z0..z0 + N_FILTER].iter_mut().zip(z.iter()) {
                *n += zi;
            }
        }
        for (col, &uj) in self.gamma0.iter().zip(u.iter()) {
            for (n, c) in next.iter_mut().zip(col.iter()) {
                *n += c * uj;
            }
        }
        if let Some(du) = du {
            for (col, &dj) in self.gamma1.iter().zip(du.iter()) {
                for (n, c) in next.iter_mut().zip(col.iter()) {
                    *n += c * dj;
                }
            }
        }
        *x = next;
    }

    /// y = C x + D u.
    #[inline]
    pub fn outputs(&self, x: &[f64; NX], u: &[f64; NU], y: &mut [f64; NY]) {
        *y = [0.0; NY];
        for (col, &xj) in self.c_vehicle.iter().zip(x[..N_VEHICLE].iter()) {
            for (o, c) in y.iter_mut().zip(col.iter()) {
                *o += c * xj;
            }
        }
        for (k, row) in self.c_filter.iter().enumerate() {
            let z0 = N_VEHICLE + k * N_FILTER;
            y[3 + k] += row
                .iter()
                .zip(x[z0..z0 + N_FILTER].iter())
                .map(|(c, z)| c * z)
                .sum::<f64>();
        }
        for (col, &uj) in self.d.iter().zip(u.iter()) {
            for (o, c) in y.iter_mut().zip(col.iter()) {
                *o += c * uj;
            }
        }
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
