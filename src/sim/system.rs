//! The vehicle and the three W_ab filters as one continuous linear system
//! x' = A x + B u, y = C x + D u.
//!
//! The filters are driven by the carbody accelerations at C, B1 and B2, which have direct
//! feedthrough of the inputs (the secondary dampers and active forces act on the carbody
//! at once), so the filter input is an *output* of the vehicle: the filter rows of A take
//! `b_f * c_acc` and the filter rows of B take `b_f * d_acc`. One system, one matrix
//! exponential, no algebraic loop.

use nalgebra::{DMatrix, SVector};

use crate::filters::{Lti, w_ab};
use crate::model::matrices::{N_AXLES, N_DOF, Vehicle};
use crate::model::points::Point;
use crate::model::state_space::{FirstOrder, N_INPUTS, N_STATES, OutputRow};

/// States of the vehicle part (p and the generalised momenta M p' - P eta).
pub const N_VEHICLE: usize = N_STATES;
/// States of one W_ab filter.
pub const N_FILTER: usize = 8;
/// All states: vehicle, then the filters of C, B1, B2.
pub const NX: usize = N_VEHICLE + 3 * N_FILTER;
/// Linear inputs u = [eta_1..eta_4 (m), f_1, f_2 (N)].
pub const NU: usize = N_INPUTS;
/// Number of outputs (see [`Output`]).
pub const NY: usize = 26;

/// One output of the simulation, in the order of the output vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Output {
    /// Vertical carbody acceleration at a point [m/s^2].
    CarbodyAcceleration(Point),
    /// W_ab-weighted carbody acceleration at a point [m/s^2].
    WeightedAcceleration(Point),
    /// Generalised coordinate k of p = [z_c, th_c, T_c, z_b1, th_b1, z_b2, th_b2] [m or rad].
    Coordinate(usize),
    /// Rate of coordinate k [m/s or rad/s].
    Rate(usize),
    /// Secondary vertical suspension stroke of bogie i (0 front), positive when the
    /// carbody rises relative to the bogie \[m\].
    Stroke(usize),
    /// Rate of [`Output::Stroke`] [m/s].
    StrokeRate(usize),
    /// Vertical carbody velocity above bogie pivot i [m/s].
    CarbodyVelocity(usize),
}

impl Output {
    /// Every output, in output-vector order.
    pub fn all() -> [Output; NY] {
        let mut v = Vec::with_capacity(NY);
        v.extend(Point::ALL.map(Output::CarbodyAcceleration));
        v.extend(Point::ALL.map(Output::WeightedAcceleration));
        v.extend((0..N_DOF).map(Output::Coordinate));
        v.extend((0..N_DOF).map(Output::Rate));
        v.extend((0..2).map(Output::Stroke));
        v.extend((0..2).map(Output::StrokeRate));
        v.extend((0..2).map(Output::CarbodyVelocity));
        v.try_into().expect("NY outputs")
    }

    /// Position in the output vector.
    pub fn index(self) -> usize {
        match self {
            Output::CarbodyAcceleration(p) => p.index(),
            Output::WeightedAcceleration(p) => 3 + p.index(),
            Output::Coordinate(k) => 6 + k,
            Output::Rate(k) => 6 + N_DOF + k,
            Output::Stroke(i) => 6 + 2 * N_DOF + i,
            Output::StrokeRate(i) => 8 + 2 * N_DOF + i,
            Output::CarbodyVelocity(i) => 10 + 2 * N_DOF + i,
        }
    }
}

/// What the continuous system depends on besides the (fixed) vehicle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Operating {
    /// Secondary damping ratio zeta_c of both bogies at factor 1.
    pub zeta_c: f64,
    /// Factors on the secondary vertical damping of bogie 1 and 2.
    pub damping_factor: [f64; 2],
}

/// x' = A x + B u, y = C x + D u of vehicle plus filters.
#[derive(Debug, Clone, PartialEq)]
pub struct CoachSystem {
    /// NX x NX.
    pub a: DMatrix<f64>,
    /// NX x NU.
    pub b: DMatrix<f64>,
    /// NY x NX.
    pub c: DMatrix<f64>,
    /// NY x NU.
    pub d: DMatrix<f64>,
    /// The vehicle part, for equilibrium states.
    pub first_order: FirstOrder,
}

fn row_of(first_order: &FirstOrder, output: Output, vehicle: &Vehicle) -> OutputRow {
    let coords: Vec<OutputRow> = (0..N_DOF).map(|k| first_order.coordinate(k)).collect();
    let rates: Vec<OutputRow> = (0..N_DOF).map(|k| first_order.rate(k)).collect();
    let accs: Vec<OutputRow> = (0..N_DOF).map(|k| first_order.acceleration(k)).collect();
    let above = |i: usize| if i == 0 { Point::B1 } else { Point::B2 };
    match output {
        Output::CarbodyAcceleration(p) | Output::WeightedAcceleration(p) => {
            FirstOrder::combine(&accs, &p.displacement_row(vehicle))
        }
        Output::Coordinate(k) => coords[k].clone(),
        Output::Rate(k) => rates[k].clone(),
        Output::Stroke(i) => FirstOrder::combine(&coords, &vehicle.secondary_stroke(i)),
        Output::StrokeRate(i) => FirstOrder::combine(&rates, &vehicle.secondary_stroke(i)),
        Output::CarbodyVelocity(i) => {
            FirstOrder::combine(&rates, &above(i).displacement_row(vehicle))
        }
    }
}

impl CoachSystem {
    /// Assembles the system for `vehicle` at `operating`.
    pub fn new(vehicle: &Vehicle, operating: Operating) -> Self {
        let c_zc = vehicle.params.secondary_damping_from_zeta(operating.zeta_c);
        let [f1, f2] = operating.damping_factor;
        let matrices = vehicle.matrices([f1 * c_zc, f2 * c_zc]);
        let first_order = FirstOrder::new(vehicle, &matrices);
        let filter: Lti = w_ab().state_space();
        assert_eq!(filter.order(), N_FILTER, "W_ab has four sections");

        let mut a = DMatrix::zeros(NX, NX);
        let mut b = DMatrix::zeros(NX, NU);
        let mut c = DMatrix::zeros(NY, NX);
        let mut d = DMatrix::zeros(NY, NU);
        a.view_mut((0, 0), (N_VEHICLE, N_VEHICLE))
            .copy_from(&first_order.a);
        b.view_mut((0, 0), (N_VEHICLE, NU))
            .copy_from(&first_order.b);

        for output in Output::all() {
            let row = row_of(&first_order, output, vehicle);
            let y = output.index();
            for j in 0..N_VEHICLE {
                c[(y, j)] = row.state[j];
            }
            for j in 0..NU {
                d[(y, j)] = row.input[j];
            }
            if let Output::WeightedAcceleration(_) = output {
                // y = c_f z + d_f acc, and the filter rows see acc = row . (x, u)
                let k = y - 3;
                let z0 = N_VEHICLE + k * N_FILTER;
                for j in 0..N_VEHICLE {
                    c[(y, j)] *= filter.d;
                }
                for j in 0..NU {
                    d[(y, j)] *= filter.d;
                }
                for i in 0..N_FILTER {
                    c[(y, z0 + i)] = filter.c[i];
                    for j in 0..N_FILTER {
                        a[(z0 + i, z0 + j)] = filter.a[(i, j)];
                    }
                    for j in 0..N_VEHICLE {
                        a[(z0 + i, j)] = filter.b[i] * row.state[j];
                    }
                    for j in 0..NU {
                        b[(z0 + i, j)] = filter.b[i] * row.input[j];
                    }
                }
            }
        }
        Self {
            a,
            b,
            c,
            d,
            first_order,
        }
    }

    /// The state at rest under constant inputs `u`: K p = R eta + F f, p' = 0, filters at
    /// zero (W_ab has no DC gain and the carbody does not accelerate).
    pub fn equilibrium(&self, u: &[f64; NU]) -> [f64; NX] {
        // Solve A_v x_v + B_v u = 0 directly: it encodes p' = 0 and the force balance.
        let av = self.a.view((0, 0), (N_VEHICLE, N_VEHICLE)).into_owned();
        let bu = self.b.view((0, 0), (N_VEHICLE, NU)) * SVector::<f64, NU>::from(*u);
        let xv = av
            .lu()
            .solve(&(-bu))
            .expect("the suspended vehicle has no rigid-body mode, so A_v is regular");
        let mut x = [0.0; NX];
        x[..N_VEHICLE].copy_from_slice(xv.as_slice());
        x
    }
}

/// Which inputs an output depends on directly (a non-zero D entry), plus the damping
/// factors (which scale terms of C and D). Used for the ModelStructure.
pub fn feedthrough(vehicle: &Vehicle, zeta_c: f64) -> [[bool; NU + 2]; NY] {
    let base = CoachSystem::new(
        vehicle,
        Operating {
            zeta_c,
            damping_factor: [1.0, 1.0],
        },
    );
    let scaled = [[2.0, 1.0], [1.0, 2.0]].map(|damping_factor| {
        CoachSystem::new(
            vehicle,
            Operating {
                zeta_c,
                damping_factor,
            },
        )
    });
    let mut out = [[false; NU + 2]; NY];
    for (y, row) in out.iter_mut().enumerate() {
        for (j, dep) in row.iter_mut().take(NU).enumerate() {
            *dep = base.d[(y, j)] != 0.0;
        }
        for (bogie, other) in scaled.iter().enumerate() {
            row[NU + bogie] = (0..NX).any(|j| other.c[(y, j)] != base.c[(y, j)])
                || (0..NU).any(|j| other.d[(y, j)] != base.d[(y, j)]);
        }
    }
    out
}

/// Index of the first axle input in u.
pub const ETA: usize = 0;
/// Index of the first active force in u.
pub const FORCE: usize = N_AXLES;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::matrices::dof;
    use crate::model::params::VehicleParams;

    #[test]
    fn output_indices_are_a_permutation() {
        let mut seen = [false; NY];
        for o in Output::all() {
            assert!(!seen[o.index()]);
            seen[o.index()] = true;
        }
        for (i, o) in Output::all().iter().enumerate() {
            assert_eq!(o.index(), i);
        }
    }

    #[test]
    fn equilibrium_is_a_fixed_point() {
        let v = Vehicle::new(&VehicleParams::default()).unwrap();
        let sys = CoachSystem::new(
            &v,
            Operating {
                zeta_c: 0.15,
                damping_factor: [1.0, 1.0],
            },
        );
        let u = [1e-3, 2e-3, -1e-3, 0.5e-3, 1e3, -2e3];
        let x = sys.equilibrium(&u);
        let dx = &sys.a * DMatrix::from_column_slice(NX, 1, &x)
            + &sys.b * DMatrix::from_column_slice(NU, 1, &u);
        assert!(dx.amax() < 1e-9, "{}", dx.amax());
        // a uniform lift of all axles lifts everything by the same amount
        let x = sys.equilibrium(&[1e-3, 1e-3, 1e-3, 1e-3, 0.0, 0.0]);
        for k in [dof::Z_C, dof::z_b(0), dof::z_b(1)] {
            assert!((x[k] - 1e-3).abs() < 1e-12);
        }
    }

    #[test]
    fn weighted_accelerations_have_no_feedthrough() {
        let v = Vehicle::new(&VehicleParams::default()).unwrap();
        let f = feedthrough(&v, 0.15);
        for p in Point::ALL {
            assert!(
                f[Output::WeightedAcceleration(p).index()]
                    .iter()
                    .all(|d| !d)
            );
            assert!(f[Output::CarbodyAcceleration(p).index()].iter().all(|d| *d));
        }
        assert!(f[Output::Coordinate(0).index()].iter().all(|d| !d));
    }
}
