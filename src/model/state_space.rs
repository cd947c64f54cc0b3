//! First-order form without input derivatives (spec section 5).
//!
//! With y = [p ; M p' - P eta] the track rate eta' disappears from the equations:
//!
//! ```text
//! p'  = M^-1 (y2 + P eta)
//! y2' = -C M^-1 (y2 + P eta) - K p + R eta + F f
//! ```
//!
//! where f are the two active secondary forces (positive lifts the carbody) and F their
//! generalised-force directions. Held or ramped inputs can then be discretised exactly.

use nalgebra::{SMatrix, SVector};

use crate::model::matrices::{DofMatrix, DofVector, Matrices, N_AXLES, N_DOF, Vehicle};

/// Number of first-order states.
pub const N_STATES: usize = 2 * N_DOF;
/// Number of inputs: four axle irregularities, then the two active forces.
pub const N_INPUTS: usize = N_AXLES + 2;

/// State vector x = [p ; M p' - P eta].
pub type StateVector = SVector<f64, N_STATES>;
/// Input vector u = [eta_1..eta_4 (m), f_1, f_2 (N)].
pub type InputVector = SVector<f64, N_INPUTS>;
/// A linear output: value = state_row . x + input_row . u.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputRow {
    /// Coefficients on the state.
    pub state: SVector<f64, N_STATES>,
    /// Direct feedthrough of the inputs.
    pub input: SVector<f64, N_INPUTS>,
}

impl OutputRow {
    /// Evaluates the output.
    pub fn eval(&self, x: &StateVector, u: &InputVector) -> f64 {
        self.state.dot(x) + self.input.dot(u)
    }
}

/// x' = A x + B u for one set of matrices.
#[derive(Debug, Clone, PartialEq)]
pub struct FirstOrder {
    /// State matrix.
    pub a: SMatrix<f64, N_STATES, N_STATES>,
    /// Input matrix.
    pub b: SMatrix<f64, N_STATES, N_INPUTS>,
    mass: DofMatrix,
    input_damping: SMatrix<f64, N_DOF, N_AXLES>,
    m_inv: DofMatrix,
    m_inv_p: SMatrix<f64, N_DOF, N_AXLES>,
    c: DofMatrix,
    k: DofMatrix,
    r: SMatrix<f64, N_DOF, N_AXLES>,
    force_directions: SMatrix<f64, N_DOF, 2>,
}

impl FirstOrder {
    /// Builds the first-order form of `matrices` for `vehicle`'s active-force directions.
    pub fn new(vehicle: &Vehicle, matrices: &Matrices) -> Self {
        let m_inv = matrices
            .mass
            .try_inverse()
            .expect("validated masses and inertias are positive");
        let (c, k) = (matrices.damping, matrices.stiffness);
        let (p_in, r) = (matrices.input_damping, matrices.input_stiffness);
        let m_inv_p = m_inv * p_in;
        let mut force_directions = SMatrix::<f64, N_DOF, 2>::zeros();
        for bogie in 0..2 {
            force_directions.set_column(bogie, &vehicle.secondary_stroke(bogie));
        }
        let mut a = SMatrix::<f64, N_STATES, N_STATES>::zeros();
        a.fixed_view_mut::<N_DOF, N_DOF>(0, N_DOF).copy_from(&m_inv);
        a.fixed_view_mut::<N_DOF, N_DOF>(N_DOF, 0).copy_from(&(-k));
        a.fixed_view_mut::<N_DOF, N_DOF>(N_DOF, N_DOF)
            .copy_from(&(-c * m_inv));
        let mut b = SMatrix::<f64, N_STATES, N_INPUTS>::zeros();
        b.fixed_view_mut::<N_DOF, N_AXLES>(0, 0).copy_from(&m_inv_p);
        b.fixed_view_mut::<N_DOF, N_AXLES>(N_DOF, 0)
            .copy_from(&(r - c * m_inv_p));
        b.fixed_view_mut::<N_DOF, 2>(N_DOF, N_AXLES)
            .copy_from(&force_directions);
        Self {
            a,
            b,
            mass: matrices.mass,
            input_damping: p_in,
            m_inv,
            m_inv_p,
            c,
            k,
            r,
            force_directions,
        }
    }

    /// The state of a vehicle with coordinates `p` and rates `p_dot` under track input
    /// `eta`.
    pub fn state_from(
        &self,
        p: &DofVector,
        p_dot: &DofVector,
        eta: &[f64; N_AXLES],
    ) -> StateVector {
        let eta = SVector::<f64, N_AXLES>::from(*eta);
        let y2 = self.mass * p_dot - self.input_damping * eta;
        let mut x = StateVector::zeros();
        x.fixed_rows_mut::<N_DOF>(0).copy_from(p);
        x.fixed_rows_mut::<N_DOF>(N_DOF).copy_from(&y2);
        x
    }

    /// Output row of coordinate `k` of p.
    pub fn coordinate(&self, k: usize) -> OutputRow {
        let mut state = SVector::zeros();
        state[k] = 1.0;
        OutputRow {
            state,
            input: SVector::zeros(),
        }
    }

    /// Output row of the rate of coordinate `k`: p' = M^-1 (y2 + P eta).
    pub fn rate(&self, k: usize) -> OutputRow {
        let mut state = SVector::zeros();
        let mut input = SVector::zeros();
        for j in 0..N_DOF {
            state[N_DOF + j] = self.m_inv[(k, j)];
        }
        for j in 0..N_AXLES {
            input[j] = self.m_inv_p[(k, j)];
        }
        OutputRow { state, input }
    }

    /// Output row of the acceleration of coordinate `k`, *without* the term
    /// (M^-1 P eta')_k, which is zero for the carbody coordinates (the primary dampers act
    /// on the bogies only); see [`Self::acceleration_rate_feedthrough`].
    pub fn acceleration(&self, k: usize) -> OutputRow {
        // p'' = M^-1 (-C p' - K p + R eta + F f), p' = M^-1 (y2 + P eta)
        let mut state = SVector::zeros();
        let mut input = SVector::zeros();
        let mk = self.m_inv.row(k);
        let cm = self.c * self.m_inv;
        let row_p = -(mk * self.k);
        let row_y = -(mk * cm);
        let row_eta = mk * (self.r - self.c * self.m_inv_p);
        let row_f = mk * self.force_directions;
        for j in 0..N_DOF {
            state[j] = row_p[j];
            state[N_DOF + j] = row_y[j];
        }
        for j in 0..N_AXLES {
            input[j] = row_eta[j];
        }
        for j in 0..2 {
            input[N_AXLES + j] = row_f[j];
        }
        OutputRow { state, input }
    }

    /// (M^-1 P)_k: how much of eta' enters the acceleration of coordinate `k`.
    pub fn acceleration_rate_feedthrough(&self, k: usize) -> [f64; N_AXLES] {
        std::array::from_fn(|j| self.m_inv_p[(k, j)])
    }

    /// The linear combination `row . p` (or its rate, or acceleration) as an output row.
    pub fn combine(rows: &[OutputRow], weights: &DofVector) -> OutputRow {
        let mut out = OutputRow {
            state: SVector::zeros(),
            input: SVector::zeros(),
        };
        for (row, w) in rows.iter().zip(weights.iter()) {
            out.state += *w * row.state;
            out.input += *w * row.input;
        }
        out
    }
}
