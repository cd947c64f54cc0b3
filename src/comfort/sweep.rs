//! The whole speed x damping grid as one matrix product.
//!
//! |sum_j H_j e^{i omega d_j / V}|^2 = sum_j |H_j|^2 + 2 sum_{j<k} Re(H_j conj(H_k)
//! e^{i omega (d_j - d_k) / V}): per node, features that depend only on the damping
//! (sum |H_j|^2 and the pair products of each distinct offset difference) times a basis
//! that depends only on the speed (the track density and the cosine and sine of each
//! difference's phase). sigma^2 over a grid is then features^T x basis.

use nalgebra::DMatrix;
use rayon::prelude::*;

use super::{ComfortModel, Weighting, node_response};
use crate::filters::C64;
use crate::model::matrices::N_AXLES;
use crate::track::TrackSpectrum;

impl ComfortModel {
    /// The speed-dependent half of a sweep: track density times the cosine and sine of
    /// each axle pair's phase difference, at every node, for each speed.
    pub fn speed_basis(&self, speeds_m_per_s: &[f64], spectrum: &TrackSpectrum) -> SpeedBasis {
        let classes = pair_classes(&self.offsets_m);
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

    /// sigma^2 of the weighted acceleration for every speed of `basis` x damping ratio x
    /// point, as `[speed][zeta][point]`, by one matrix product (module docs).
    pub fn variances_on(&self, basis: &SpeedBasis, zetas: &[f64]) -> Vec<Vec<[f64; 3]>> {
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

    /// sigma^2 of the weighted acceleration for every speed x damping ratio x point, as
    /// `[speed][zeta][point]`.
    pub fn sweep_variances(
        &self,
        speeds_m_per_s: &[f64],
        zetas: &[f64],
        spectrum: &TrackSpectrum,
    ) -> Vec<Vec<[f64; 3]>> {
        self.variances_on(&self.speed_basis(speeds_m_per_s, spectrum), zetas)
    }
}

/// The speed-dependent factors of a sweep, reusable for any damping ratios
/// ([`ComfortModel::speed_basis`]).
#[derive(Debug, Clone)]
pub struct SpeedBasis {
    classes: Vec<PairClass>,
    n_feat: usize,
    basis: DMatrix<f64>,
}

/// Axle pairs (j < k) grouped by their offset difference d_j - d_k.
#[derive(Debug, Clone)]
struct PairClass {
    offset_difference_m: f64,
    pairs: Vec<(usize, usize)>,
}

fn pair_classes(offsets_m: &[f64; N_AXLES]) -> Vec<PairClass> {
    let mut classes: Vec<PairClass> = Vec::new();
    for j in 0..N_AXLES {
        for k in j + 1..N_AXLES {
            let diff = offsets_m[j] - offsets_m[k];
            match classes
                .iter_mut()
                .find(|c| (c.offset_difference_m - diff).abs() < 1e-9)
            {
                Some(c) => c.pairs.push((j, k)),
                None => classes.push(PairClass {
                    offset_difference_m: diff,
                    pairs: vec![(j, k)],
                }),
            }
        }
    }
    classes
}
