//! The optimum search's slice as it was before it was vectorised (kept for tests only):
//! the reference the new [`SpeedSlice`](super::SpeedSlice) and the study's CSV files are
//! compared with to the bit.

use super::{ComfortModel, n_mv_from_sigma};
use crate::filters::C64;
use crate::model::matrices::N_AXLES;
use crate::model::points::Point;
use crate::track::TrackSpectrum;

/// [`ComfortModel`] with one speed fixed, one struct per node.
#[derive(Debug, Clone)]
pub(crate) struct ReferenceSlice<'a> {
    model: &'a ComfortModel,
    nodes: Vec<SliceNode>,
}

#[derive(Debug, Clone)]
struct SliceNode {
    omega: f64,
    weighted_measure: f64,
    trace: C64,
    det: C64,
    a: [C64; 3],
    alpha: [C64; 3],
    beta: [C64; 3],
}

impl ComfortModel {
    pub(crate) fn reference_at_speed(
        &self,
        speed_m_per_s: f64,
        spectrum: &TrackSpectrum,
    ) -> ReferenceSlice<'_> {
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
        ReferenceSlice { model: self, nodes }
    }
}

impl ReferenceSlice<'_> {
    pub(crate) fn n_mv(&self, zeta_c: f64, point: Point) -> f64 {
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

#[cfg(test)]
mod tests {
    use std::hint::black_box;

    use super::*;
    use crate::model::matrices::Vehicle;
    use crate::model::params::VehicleParams;
    use crate::track::TrackQuality;

    fn model(params: &VehicleParams) -> ComfortModel {
        ComfortModel::standard(&Vehicle::new(params).unwrap())
    }

    /// The vectorised slice gives every evaluation of the optimum search to the bit, on
    /// the reference coach (symmetric axles: the conjugate phases) and on a coach whose
    /// axles are not symmetric about the centre (four phases).
    #[test]
    fn vectorised_slice_equals_the_reference_to_the_bit() {
        for (m, symmetric) in [
            (model(&VehicleParams::default()), true),
            // the third axle 1e-8 m off the mirror image of the second
            (
                model(&VehicleParams::default()).with_third_axle_shifted(1e-8),
                false,
            ),
        ] {
            let d = m.offsets_m;
            assert_eq!(d[3] == -d[0] && d[2] == -d[1], symmetric);
            let spectrum = TrackSpectrum::ore_b176(TrackQuality::Low);
            for kmh in [50.0, 123.0, 211.5, 300.0] {
                let (new, old) = (
                    m.at_speed(kmh / 3.6, &spectrum),
                    m.reference_at_speed(kmh / 3.6, &spectrum),
                );
                for k in 0..=400 {
                    let zeta = 0.001 * k as f64;
                    for point in Point::ALL {
                        assert_eq!(
                            new.n_mv(zeta, point).to_bits(),
                            old.n_mv(zeta, point).to_bits(),
                            "{kmh} km/h, zeta {zeta}, {point}"
                        );
                    }
                }
            }
        }
    }

    /// What the conjugate phases rely on, on the arguments the study meets: omega (-d) / V
    /// is -(omega d / V), cos is even and sin is odd, and sin_cos is sin and cos.
    #[test]
    fn phases_are_even_and_odd_to_the_bit() {
        let m = model(&VehicleParams::default());
        let d = m.offsets_m;
        assert_eq!(d[3], -d[0]);
        assert_eq!(d[2], -d[1]);
        for &omega in &m.grid.nodes {
            for v in (50..=300).map(|kmh| kmh as f64 / 3.6) {
                for j in 0..2 {
                    let (x, y) = (omega * d[j] / v, omega * d[3 - j] / v);
                    assert_eq!(y.to_bits(), (-x).to_bits());
                    // black_box keeps the compiler from fusing the separate calls
                    // into the sincos that sin_cos may become
                    let (s, c) = x.sin_cos();
                    let (s1, c1) = (black_box(x).sin(), black_box(x).cos());
                    assert_eq!((s.to_bits(), c.to_bits()), (s1.to_bits(), c1.to_bits()));
                    assert_eq!(black_box(y).sin().to_bits(), (-s).to_bits());
                    assert_eq!(black_box(y).cos().to_bits(), c.to_bits());
                }
            }
        }
    }
}
