//! The derivatives of [`Model`]: fmi2GetRealOutputDerivatives and
//! fmi2GetDirectionalDerivative.

use super::{Model, State, check_finite};
use crate::fmi2::FmiError;
use crate::fmi2::variables::Binding;
use crate::sim::Output;
use crate::sim::system::{CoachSystem, NU, NX, Operating};
use crate::track::TrackSourceKind;

impl Model {
    /// fmi2GetRealOutputDerivatives: y' = C (A x + B u) + D u' (first order).
    pub fn output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<(), FmiError> {
        Self::check_orders(orders)?;
        let outputs: Vec<Option<Output>> = vrs
            .iter()
            .map(|vr| self.any_output_of(*vr))
            .collect::<Result<_, _>>()?;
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
        for ((o, y), vr) in outputs.iter().zip(out.iter_mut()).zip(vrs) {
            let Some(o) = o else {
                *y = self.track_output_derivative(self.table[*vr as usize].binding);
                continue;
            };
            let k = o.index();
            *y = (0..NX).map(|j| sys.c[(k, j)] * xdot[j]).sum::<f64>()
                + (0..NU).map(|j| sys.d[(k, j)] * du[j]).sum::<f64>();
        }
        Ok(())
    }

    /// fmi2GetDirectionalDerivative: exact partial derivatives of outputs with respect to
    /// inputs at the current point. The outputs are linear in eta and the forces (the
    /// entries of D) and affine in each damping factor (so a unit difference is exact).
    pub fn directional_derivative(
        &mut self,
        state: State,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), FmiError> {
        let outputs: Vec<Option<Output>> = unknowns
            .iter()
            .map(|vr| self.any_output_of(*vr))
            .collect::<Result<_, _>>()?;
        let inputs: Vec<Binding> = knowns
            .iter()
            .map(|vr| self.input_binding(*vr))
            .collect::<Result<_, _>>()?;
        for (vr, v) in knowns.iter().zip(dv_known) {
            check_finite(&format!("seed of {}", self.table[*vr as usize].name), *v)?;
        }
        self.ensure_current(state)?;
        let sys = self.sim.system();
        let (x, u) = (*self.sim.state(), self.sim.inputs().linear);
        let shifted: Vec<Option<CoachSystem>> = (0..2)
            .map(|i| {
                inputs.contains(&Binding::DampingFactor(i)).then(|| {
                    let mut f = self.sim.inputs().damping_factor;
                    f[i] += 1.0;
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
        let value = |s: &CoachSystem, k: usize| {
            (0..NX).map(|j| s.c[(k, j)] * x[j]).sum::<f64>()
                + (0..NU).map(|j| s.d[(k, j)] * u[j]).sum::<f64>()
        };
        let axles = self.track.source == TrackSourceKind::Axles;
        let profile = self.track.source == TrackSourceKind::Profile;
        for ((o, dy), vr) in outputs.iter().zip(dv_unknown.iter_mut()).zip(unknowns) {
            *dy = 0.0;
            let Some(o) = o else {
                let unknown = self.table[*vr as usize].binding;
                for (b, dv) in inputs.iter().zip(dv_known) {
                    *dy += Self::track_partial(unknown, *b, self.track.source) * dv;
                }
                continue;
            };
            let k = o.index();
            for (b, dv) in inputs.iter().zip(dv_known) {
                let partial = match b {
                    Binding::Linear(j) if *j < 4 && !axles => 0.0,
                    Binding::Linear(j) => sys.d[(k, *j)],
                    Binding::TrackEta if profile => sys.d[(k, 0)],
                    Binding::TrackEta => 0.0,
                    Binding::DampingFactor(i) => {
                        let s = shifted[*i].as_ref().expect("built for this input");
                        value(s, k) - value(&sys, k)
                    }
                    _ => unreachable!("inputs only"),
                };
                *dy += partial * dv;
            }
        }
        Ok(())
    }
}
