//! Exact discretisation of the coach system over one communication step.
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

use crate::sim::system::{CoachSystem, NU, NX};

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
    fn exponential_of_a_rotation() {
        let w = 2.0;
        let m = DMatrix::from_row_slice(2, 2, &[0.0, w, -w, 0.0]);
        let e = expm_balanced(&m);
        assert!((e[(0, 0)] - w.cos()).abs() < 1e-14);
        assert!((e[(0, 1)] - w.sin()).abs() < 1e-14);
    }
}
