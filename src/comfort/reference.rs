//! The optimum search's slice and the grid's matrix product as they were before they were
//! vectorised (kept for tests only, as of commit 01d8e0d): the reference the new
//! [`SpeedSlice`](super::SpeedSlice), the sweep and the study's CSV files are compared
//! with to the bit.

use nalgebra::DMatrix;
use rayon::prelude::*;

use super::sweep::SpeedBasis;
use super::{ComfortModel, Weighting, n_mv_from_sigma, node_response};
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

impl ComfortModel {
    pub(crate) fn reference_speed_basis(
        &self,
        speeds_m_per_s: &[f64],
        spectrum: &TrackSpectrum,
    ) -> SpeedBasis {
        let classes = super::sweep::pair_classes(&self.offsets_m);
        let n_feat = 1 + 2 * classes.len();
        let rows = self.nodes.len() * n_feat;
        let mut basis = DMatrix::<f64>::zeros(rows, speeds_m_per_s.len());
        basis
            .as_mut_slice()
            .par_chunks_mut(rows)
            .zip(speeds_m_per_s.par_iter())
            .for_each(|(col, &v)| {
                for (n, node) in self.nodes.iter().enumerate() {
                    let g = node.weight * spectrum.temporal(node.omega, v) / std::f64::consts::PI;
                    let out = &mut col[n * n_feat..(n + 1) * n_feat];
                    out[0] = g;
                    for (c, class) in classes.iter().enumerate() {
                        let (sin, cos) = (node.omega * class.offset_difference_m / v).sin_cos();
                        out[1 + 2 * c] = g * cos;
                        out[2 + 2 * c] = g * sin;
                    }
                }
            });
        SpeedBasis {
            classes,
            n_feat,
            basis,
        }
    }
    pub(crate) fn reference_variances_on(
        &self,
        basis: &SpeedBasis,
        zetas: &[f64],
    ) -> Vec<Vec<[f64; 3]>> {
        let (classes, n_feat) = (&basis.classes, basis.n_feat);
        let rows = self.nodes.len() * n_feat;
        // Damping features: per node, sum |h_j|^2 and the pair products of each class,
        // stored transposed ([zeta, point] x features) for the product below.
        let n_out = 3 * zetas.len();
        let mut features_t = DMatrix::<f64>::zeros(n_out, rows);
        let per_zeta: Vec<Vec<f64>> = zetas
            .par_iter()
            .map(|&zeta| {
                let delta = self.damping_delta(zeta);
                let mut cols = vec![0.0; 3 * rows];
                for (n, node) in self.nodes.iter().enumerate() {
                    let h = node_response(node, delta, Weighting::Wab);
                    for p in 0..3 {
                        let out = &mut cols[p * rows + n * n_feat..p * rows + (n + 1) * n_feat];
                        out[0] = h[p].iter().map(|z| z.norm_sqr()).sum();
                        for (c, class) in classes.iter().enumerate() {
                            let q: C64 = class
                                .pairs
                                .iter()
                                .map(|&(j, k)| h[p][j] * h[p][k].conj())
                                .sum();
                            out[1 + 2 * c] = 2.0 * q.re;
                            out[2 + 2 * c] = -2.0 * q.im;
                        }
                    }
                }
                cols
            })
            .collect();
        for (z, cols) in per_zeta.iter().enumerate() {
            for p in 0..3 {
                for (r, v) in cols[p * rows..(p + 1) * rows].iter().enumerate() {
                    features_t[(3 * z + p, r)] = *v;
                }
            }
        }
        // variances^T ([zeta, point] x speeds) = features^T basis in nalgebra's blocked
        // kernel (a transposed product would fall back to dot products); two halves of
        // the speeds in parallel, since the kernel itself is single-threaded.
        let n_speeds = basis.basis.ncols();
        let half = n_speeds.div_ceil(2);
        let (left, right) = rayon::join(
            || &features_t * basis.basis.columns(0, half),
            || &features_t * basis.basis.columns(half, n_speeds - half),
        );
        (0..n_speeds)
            .map(|i| {
                let (m, c) = if i < half {
                    (&left, i)
                } else {
                    (&right, i - half)
                };
                (0..zetas.len())
                    .map(|z| std::array::from_fn(|p| m[(3 * z + p, c)]))
                    .collect()
            })
            .collect()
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
