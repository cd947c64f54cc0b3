//! N_MV at one speed as a function of the damping ratio: the inner loop of the optimum
//! search.

use super::{ComfortModel, n_mv_from_sigma};
use crate::filters::C64;
use crate::model::matrices::N_AXLES;
use crate::model::points::Point;
use crate::track::TrackSpectrum;

impl ComfortModel {
    /// N_MV at one point for one speed, as a function of the damping ratio: the inner
    /// loop of the optimum search, with the speed-dependent parts computed once.
    pub fn at_speed(&self, speed_m_per_s: f64, spectrum: &TrackSpectrum) -> SpeedSlice<'_> {
        let measure = self.measure(speed_m_per_s, spectrum);
        let phases = self.phases(speed_m_per_s);
        let nodes = self
            .nodes
            .iter()
            .zip(measure)
            .zip(phases)
            .map(|((node, g), e)| {
                let sum = |row: &[C64; N_AXLES]| (0..N_AXLES).map(|j| row[j] * e[j]).sum::<C64>();
                let (ly, t) = (node.ly.each_ref().map(sum), node.t.each_ref().map(sum));
                let s = node.s;
                SliceNode {
                    omega: node.omega,
                    weighted_measure: g * node.wab.norm_sqr(),
                    trace: s[0][0] + s[1][1],
                    det: s[0][0] * s[1][1] - s[0][1] * s[1][0],
                    a: ly,
                    alpha: node.lw.map(|lw| lw[0] * t[0] + lw[1] * t[1]),
                    beta: node.lw.map(|lw| {
                        (lw[0] * s[1][1] - lw[1] * s[1][0]) * t[0]
                            + (lw[1] * s[0][0] - lw[0] * s[0][1]) * t[1]
                    }),
                }
            })
            .collect();
        SpeedSlice { model: self, nodes }
    }
}

/// [`ComfortModel`] with one speed fixed.
#[derive(Debug, Clone)]
pub struct SpeedSlice<'a> {
    model: &'a ComfortModel,
    nodes: Vec<SliceNode>,
}

/// A node's speed-dependent factors. With D = i omega delta the Woodbury correction
/// summed over the axles is a rational function of D,
/// h = a - D (alpha + D beta) / (1 + D tr S + D^2 det S),
/// so a damping evaluation costs a handful of flops per node.
#[derive(Debug, Clone)]
struct SliceNode {
    omega: f64,
    /// Quadrature weight x G(omega) / pi x |W_ab|^2.
    weighted_measure: f64,
    trace: C64,
    det: C64,
    /// sum_j ly[p][j] e_j per point: the response at the reference damping.
    a: [C64; 3],
    /// lw_p . t per point.
    alpha: [C64; 3],
    /// lw_p adj(S) t per point.
    beta: [C64; 3],
}

impl SpeedSlice<'_> {
    /// N_MV at `point` for damping ratio zeta_c.
    pub fn n_mv(&self, zeta_c: f64, point: Point) -> f64 {
        let p = point as usize;
        let delta = self.model.damping_delta(zeta_c);
        let var: f64 = self
            .nodes
            .iter()
            .map(|n| {
                let d = C64::new(0.0, n.omega * delta);
                let h =
                    n.a[p] - d * (n.alpha[p] + d * n.beta[p]) / (1.0 + d * (n.trace + d * n.det));
                n.weighted_measure * h.norm_sqr()
            })
            .sum();
        n_mv_from_sigma(var.sqrt())
    }
}
