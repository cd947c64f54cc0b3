//! The exact derivatives of a [`Coach`]: time derivatives of its outputs, partial
//! derivatives of outputs with respect to inputs, and which outputs depend on which
//! inputs at all (the FMU's ModelStructure).
//!
//! The simulator's outputs are y = C x + D u with u the linear inputs (axle heights,
//! forces): linear in u, so their partials are the entries of D for the column an input
//! drives ([`Input::linear_column`]); and affine in each damping factor, which scales
//! terms of C and D, so a unit difference of the output rows is exact.

use super::Coach;
use super::quantities::{Input, Observable};
use crate::error::Error;
use crate::model::matrices::Vehicle;
use crate::sim::system::{CoachSystem, NU, NX, NY, Operating, feedthrough};
use crate::track::TrackSourceKind;

fn row_value(s: &CoachSystem, k: usize, x: &[f64; NX], u: &[f64; NU]) -> f64 {
    (0..NX).map(|j| s.c[(k, j)] * x[j]).sum::<f64>()
        + (0..NU).map(|j| s.d[(k, j)] * u[j]).sum::<f64>()
}

impl Coach {
    /// First time derivatives of `observables` now: y' = C (A x + B u) + D u' for the
    /// simulator's outputs, the speed for the distance, the ramp rates for the applied
    /// heights, 0 for the statistics (they change only at communication points).
    pub fn output_derivatives(&self, observables: &[Observable], out: &mut [f64]) {
        let sys = self.sim.system();
        let (x, u, du) = (
            self.sim.state(),
            &self.sim.inputs().linear,
            self.sim.linear_rates(),
        );
        let xdot: Vec<f64> = (0..NX)
            .map(|i| {
                (0..NX).map(|j| sys.a[(i, j)] * x[j]).sum::<f64>()
                    + (0..NU).map(|j| sys.b[(i, j)] * u[j]).sum::<f64>()
            })
            .collect();
        for (q, y) in observables.iter().zip(out.iter_mut()) {
            *y = match q {
                Observable::Sim(o) => {
                    let k = o.index();
                    (0..NX).map(|j| sys.c[(k, j)] * xdot[j]).sum::<f64>()
                        + (0..NU).map(|j| sys.d[(k, j)] * du[j]).sum::<f64>()
                }
                Observable::Distance => self.speed_m_per_s,
                Observable::AppliedHeight(a) => du[a.index()],
                Observable::Comfort(..) => 0.0,
            };
        }
    }

    /// Directional derivative sum_i d unknown / d known_i * seed_i for each unknown, at
    /// the current point (after [`Coach::refresh`]), exact.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[Observable],
        knowns: &[Input],
        seeds: &[f64],
        out: &mut [f64],
    ) -> Result<(), Error> {
        for (input, v) in knowns.iter().zip(seeds) {
            super::check_finite(&format!("seed of {}", input.name()), *v)?;
        }
        self.refresh()?;
        let sys = self.sim.system();
        let (x, u) = (self.sim.state(), self.sim.inputs().linear);
        let source = self.track.source;
        // the system with one damping factor one higher, for each factor asked about
        let shifted: Vec<Option<CoachSystem>> = crate::model::parts::Bogie::ALL
            .iter()
            .map(|b| {
                knowns.contains(&Input::DampingFactor(*b)).then(|| {
                    let mut f = self.sim.inputs().damping_factor;
                    f[b.index()] += 1.0;
                    CoachSystem::new(
                        self.sim.vehicle(),
                        Operating {
                            zeta_c: self.sim.zeta_c(),
                            damping_factor: f,
                        },
                    )
                })
            })
            .collect();
        for (q, dy) in unknowns.iter().zip(out.iter_mut()) {
            *dy = 0.0;
            for (input, seed) in knowns.iter().zip(seeds) {
                let partial = match (q, input) {
                    (Observable::Sim(o), Input::DampingFactor(b)) => {
                        let s = shifted[b.index()].as_ref().expect("built for this input");
                        row_value(s, o.index(), &x, &u) - row_value(&sys, o.index(), &x, &u)
                    }
                    (Observable::Sim(o), input) => input
                        .linear_column(source)
                        .map_or(0.0, |column| sys.d[(o.index(), column)]),
                    (Observable::AppliedHeight(a), input) => {
                        if input.linear_column(source) == Some(a.index()) {
                            1.0
                        } else {
                            0.0
                        }
                    }
                    (Observable::Distance | Observable::Comfort(..), _) => 0.0,
                };
                *dy += partial * seed;
            }
        }
        Ok(())
    }
}

impl Coach {
    /// Adjoint derivative: for each known j, sum_i seed_i * d unknown_i / d known_j (the
    /// transposed Jacobian times the seed), from the exact columns of
    /// [`Coach::directional_derivative`].
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[Observable],
        knowns: &[Input],
        seeds: &[f64],
        out: &mut [f64],
    ) -> Result<(), Error> {
        for (q, v) in unknowns.iter().zip(seeds) {
            super::check_finite(&format!("seed of {}", q.name()), *v)?;
        }
        let mut column = vec![0.0; unknowns.len()];
        for (k, dx) in knowns.iter().zip(out.iter_mut()) {
            self.directional_derivative(unknowns, std::slice::from_ref(k), &[1.0], &mut column)?;
            *dx = column.iter().zip(seeds).map(|(j, s)| j * s).sum();
        }
        Ok(())
    }
}

/// Which inputs each observable depends on directly (without integration), under some
/// track source: the structure of the FMU's outputs. Built for the default vehicle at
/// `zeta_c`: the non-zero pattern of D, and the damping factors where they change a row
/// of C or D.
pub struct Dependencies {
    feedthrough: [[bool; NU + 2]; NY],
}

impl Dependencies {
    /// The structure of `vehicle`'s system at `zeta_c`.
    pub fn new(vehicle: &Vehicle, zeta_c: f64) -> Self {
        Self {
            feedthrough: feedthrough(vehicle, zeta_c),
        }
    }

    /// Whether `q` depends directly on `input` under some track source.
    pub fn depends(&self, q: Observable, input: Input) -> bool {
        let columns = || {
            TrackSourceKind::ALL
                .into_iter()
                .filter_map(|s| input.linear_column(s))
        };
        match (q, input) {
            (Observable::Sim(o), Input::DampingFactor(b)) => {
                self.feedthrough[o.index()][NU + b.index()]
            }
            (Observable::Sim(o), _) => columns().any(|c| self.feedthrough[o.index()][c]),
            (Observable::AppliedHeight(a), _) => columns().any(|c| c == a.index()),
            (Observable::Distance | Observable::Comfort(..), _) => false,
        }
    }
}
