//! The exact Jacobians in continuous time, and their structure (the FMU's
//! ModelStructure).
//!
//! The derivatives of the simulator's states are A x + B u(s) with u the axle heights
//! (functions of the distance s for the internal rails and the profile's trailing axles)
//! and the forces, and A, B affine in each damping factor; the outputs are C x + D u.
//! So a directional derivative is A dx + B du with du = du/d(inputs) d(inputs) +
//! du/ds ds (the rail's slope under each axle), plus, for a damping factor, the
//! difference of the systems one unit apart (exact: they are affine in it). The block
//! integrals' derivatives a_w^2 give 2 a_w d a_w, and N_gauss depends on the current
//! block integral.

use super::super::Coach;
use super::ContinuousState;
use crate::coach::quantities::{ComfortOutput, Input, Observable};
use crate::error::Error;
use crate::model::matrices::{N_AXLES, Vehicle};
use crate::model::parts::Bogie;
use crate::sim::system::{CoachSystem, NU, NX, NY, Operating, Output};
use crate::track::TrackSourceKind;

/// What a partial derivative is taken of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Unknown {
    /// A computed quantity.
    Output(Observable),
    /// The time derivative of a continuous state.
    Derivative(ContinuousState),
}

/// What a partial derivative is taken with respect to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Known {
    /// An input.
    Input(Input),
    /// A continuous state.
    State(ContinuousState),
}

impl Coach {
    /// Directional derivative sum_i d unknown / d known_i * seed_i for each unknown at
    /// the current time, states and inputs, exact (a coach in continuous time).
    pub fn continuous_directional_derivative(
        &mut self,
        unknowns: &[Unknown],
        knowns: &[Known],
        seeds: &[f64],
        out: &mut [f64],
    ) -> Result<(), Error> {
        self.part()?;
        for (k, v) in knowns.iter().zip(seeds) {
            let name = match k {
                Known::Input(i) => i.name().to_string(),
                Known::State(s) => s.name(),
            };
            super::super::check_finite(&format!("seed of {name}"), *v)?;
        }
        self.refresh()?;
        self.continuous_heights()?;
        let source = self.track.source;
        let partials = self.axle_partials();
        // the direction in states, distance, integrals, inputs and damping factors
        let (mut dx, mut ds, mut dq) = ([0.0; NX], 0.0, [0.0; 3]);
        let (mut du, mut dfactor) = ([0.0; NU], [0.0; 2]);
        for (k, seed) in knowns.iter().zip(seeds) {
            match *k {
                Known::State(ContinuousState::System(i)) => dx[i] += seed,
                Known::State(ContinuousState::Distance) => ds += seed,
                Known::State(ContinuousState::BlockIntegral(p)) => dq[p.index()] += seed,
                Known::Input(Input::DampingFactor(b)) => dfactor[b.index()] += seed,
                Known::Input(Input::LeadingHeight) if source == TrackSourceKind::Profile => {
                    for (d, p) in du.iter_mut().zip(partials.per_leading) {
                        *d += p * seed;
                    }
                }
                Known::Input(input) => {
                    if let Some(column) = input.linear_column(source) {
                        du[column] += seed;
                    }
                }
            }
        }
        for (d, p) in du.iter_mut().zip(partials.per_distance) {
            *d += p * ds;
        }
        let (x, u) = (self.sim.state(), self.sim.inputs().linear);
        let factors = self.sim.inputs().damping_factor;
        let (mut d_dx, mut d_y) = ([0.0; NX], [0.0; NY]);
        let layout = self.sim.layout();
        layout.derivatives(&dx, &du, &mut d_dx);
        layout.outputs(&dx, &du, &mut d_y);
        let (mut base_dx, mut base_y) = ([0.0; NX], [0.0; NY]);
        if dfactor.iter().any(|f| *f != 0.0) {
            layout.derivatives(&x, &u, &mut base_dx);
            layout.outputs(&x, &u, &mut base_y);
        }
        let mut y = [0.0; NY];
        layout.outputs(&x, &u, &mut y);
        for b in Bogie::ALL {
            let seed = dfactor[b.index()];
            if seed == 0.0 {
                continue;
            }
            let mut shifted = factors;
            shifted[b.index()] += 1.0;
            let (mut sx, mut sy) = ([0.0; NX], [0.0; NY]);
            let layout = self.sim.layout_with_factors(shifted);
            layout.derivatives(&x, &u, &mut sx);
            layout.outputs(&x, &u, &mut sy);
            for i in 0..NX {
                d_dx[i] += seed * (sx[i] - base_dx[i]);
            }
            for i in 0..NY {
                d_y[i] += seed * (sy[i] - base_y[i]);
            }
        }
        let t = self.sim.time_s();
        let part = self.continuous.as_deref().expect("checked above");
        let weighted = |p: crate::Point| Output::WeightedAcceleration(p).index();
        for (unknown, o) in unknowns.iter().zip(out.iter_mut()) {
            *o = match *unknown {
                Unknown::Derivative(ContinuousState::System(i)) => d_dx[i],
                Unknown::Derivative(ContinuousState::Distance) => 0.0,
                Unknown::Derivative(ContinuousState::BlockIntegral(p)) => {
                    2.0 * y[weighted(p)] * d_y[weighted(p)]
                }
                Unknown::Output(Observable::Sim(o)) => d_y[o.index()],
                Unknown::Output(Observable::Distance) => ds,
                Unknown::Output(Observable::AppliedHeight(a)) => du[a.index()],
                Unknown::Output(Observable::Comfort(ComfortOutput::NGauss, p)) => {
                    let k = p.index();
                    part.stats.n_gauss_per_integral(k, t) * dq[k]
                }
                Unknown::Output(Observable::Comfort(..)) => 0.0,
            };
        }
        Ok(())
    }
}

/// Which knowns each derivative and output depends on directly, under some track
/// source: the structure of the continuous-time system (the ModelStructure's
/// Derivatives and the state dependencies of its Outputs). Built for a vehicle at
/// `zeta_c` from the non-zero entries of A, B, C, D at damping factors 1 and one factor
/// shifted, so that terms that scale with a damping factor count as well.
pub struct ContinuousDependencies {
    base: CoachSystem,
    shifted: [CoachSystem; 2],
}

impl ContinuousDependencies {
    /// The structure of `vehicle`'s system at `zeta_c`.
    pub fn new(vehicle: &Vehicle, zeta_c: f64) -> Self {
        let at = |damping_factor| {
            CoachSystem::new(
                vehicle,
                Operating {
                    zeta_c,
                    damping_factor,
                },
            )
        };
        Self {
            base: at([1.0, 1.0]),
            shifted: [at([2.0, 1.0]), at([1.0, 2.0])],
        }
    }

    fn systems(&self) -> impl Iterator<Item = &CoachSystem> {
        std::iter::once(&self.base).chain(self.shifted.iter())
    }

    /// Whether row `i` of [A | B] depends on the damping factor of `bogie`.
    fn row_scales(&self, i: usize, bogie: Bogie, state_row: bool) -> bool {
        let other = &self.shifted[bogie.index()];
        let (a, b, oa, ob) = if state_row {
            (&self.base.a, &self.base.b, &other.a, &other.b)
        } else {
            (&self.base.c, &self.base.d, &other.c, &other.d)
        };
        (0..NX).any(|j| a[(i, j)] != oa[(i, j)]) || (0..NU).any(|j| b[(i, j)] != ob[(i, j)])
    }

    /// Whether linear combination row `i` of (A, B) (`state_row`) or (C, D) depends on
    /// `known` directly.
    fn row_depends(&self, i: usize, state_row: bool, known: Known) -> bool {
        let state = |j: usize| {
            self.systems().any(|s| {
                let m = if state_row { &s.a } else { &s.c };
                m[(i, j)] != 0.0
            })
        };
        let input = |j: usize| {
            self.systems().any(|s| {
                let m = if state_row { &s.b } else { &s.d };
                m[(i, j)] != 0.0
            })
        };
        let any_axle = || (0..N_AXLES).any(input);
        match known {
            Known::State(ContinuousState::System(j)) => state(j),
            // the rails and the profile's trailing axles move with the distance, and the
            // profile's leading input reaches the trailing axles before it is recorded
            Known::State(ContinuousState::Distance) | Known::Input(Input::LeadingHeight) => {
                any_axle()
            }
            Known::State(ContinuousState::BlockIntegral(_)) => false,
            Known::Input(Input::DampingFactor(b)) => self.row_scales(i, b, state_row),
            Known::Input(other) => TrackSourceKind::ALL
                .into_iter()
                .filter_map(|s| other.linear_column(s))
                .any(input),
        }
    }

    /// Whether the derivative of `state` depends directly on `known`.
    pub fn derivative_depends(&self, state: ContinuousState, known: Known) -> bool {
        match state {
            ContinuousState::System(i) => self.row_depends(i, true, known),
            // ds/dt = V, a parameter
            ContinuousState::Distance => false,
            // a_w^2: what a_w depends on
            ContinuousState::BlockIntegral(p) => {
                self.row_depends(Output::WeightedAcceleration(p).index(), false, known)
            }
        }
    }

    /// Whether the output `q` depends directly on the continuous state `state` (its
    /// dependencies on inputs are [`crate::coach::Dependencies::depends`]).
    pub fn output_depends_on_state(&self, q: Observable, state: ContinuousState) -> bool {
        match q {
            Observable::Sim(o) => self.row_depends(o.index(), false, Known::State(state)),
            Observable::Distance | Observable::AppliedHeight(_) => {
                state == ContinuousState::Distance
            }
            Observable::Comfort(ComfortOutput::NGauss, p) => {
                state == ContinuousState::BlockIntegral(p)
            }
            Observable::Comfort(..) => false,
        }
    }
}
