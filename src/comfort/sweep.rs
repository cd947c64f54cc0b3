//! The whole speed x damping grid as one matrix product, and the compromise search's
//! evaluation of one damping ratio at many speeds.
//!
//! |sum_j H_j e^{i omega d_j / V}|^2 = sum_j |H_j|^2 + 2 sum_{j<k} Re(H_j conj(H_k)
//! e^{i omega (d_j - d_k) / V}): per node, features that depend only on the damping
//! (sum |H_j|^2 and the pair products of each distinct offset difference) times a basis
//! that depends only on the speed (the track density and the cosine and sine of each
//! difference's phase). sigma^2 over a grid is then features^T x basis.

use nalgebra::DMatrix;
use rayon::prelude::*;

use super::{ComfortModel, Node, Weighting, node_response};
use crate::filters::C64;
use crate::model::matrices::N_AXLES;
use crate::track::TrackSpectrum;

impl ComfortModel {
    /// The damping half of a sweep for one damping ratio, `[point][row]`: per node the sum
    /// of |h_j|^2 and the pair products of each class (real and imaginary part).
    fn damping_features(&self, classes: &[PairClass], n_feat: usize, zeta_c: f64) -> Vec<f64> {
        let rows = self.nodes.len() * n_feat;
        let delta = self.damping_delta(zeta_c);
        let mut cols = vec![0.0; 3 * rows];
        for (n, node) in self.nodes.iter().enumerate() {
            node_features(node, classes, delta, |p, f, v| {
                cols[p * rows + n * n_feat + f] = v;
            });
        }
        cols
    }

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
                    // one chunk per class, so that nothing lies between the sine and
                    // the cosine of an angle and both come from one sincos call
                    for (pair, class) in out[1..].chunks_exact_mut(2).zip(&classes) {
                        let (sin, cos) = (node.omega * class.offset_difference_m / v).sin_cos();
                        pair.copy_from_slice(&[g * cos, g * sin]);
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
        // stored transposed ([zeta, point] x features) for the product below; a node's
        // columns are contiguous, so the nodes are filled in parallel.
        let n_out = 3 * zetas.len();
        let deltas: Vec<f64> = zetas.iter().map(|&z| self.damping_delta(z)).collect();
        let mut features_t = DMatrix::<f64>::zeros(n_out, rows);
        features_t
            .as_mut_slice()
            .par_chunks_mut(n_feat * n_out)
            .zip(self.nodes.par_iter())
            .for_each(|(block, node)| {
                for (z, &delta) in deltas.iter().enumerate() {
                    node_features(node, classes, delta, |p, f, v| {
                        block[f * n_out + 3 * z + p] = v;
                    });
                }
            });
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
    pub(super) classes: Vec<PairClass>,
    pub(super) n_feat: usize,
    pub(super) basis: DMatrix<f64>,
}

/// Axle pairs (j < k) grouped by their offset difference d_j - d_k.
#[derive(Debug, Clone)]
pub(super) struct PairClass {
    pub(super) offset_difference_m: f64,
    pub(super) pairs: Vec<(usize, usize)>,
}

pub(super) fn pair_classes(offsets_m: &[f64; N_AXLES]) -> Vec<PairClass> {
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

/// A node's damping features at damping change `delta`, handed to `put(point, feature,
/// value)`: sum_j |h_j|^2, then per pair class 2 Re and -2 Im of sum h_j conj(h_k).
fn node_features(
    node: &Node,
    classes: &[PairClass],
    delta: f64,
    mut put: impl FnMut(usize, usize, f64),
) {
    let h = node_response(node, delta, Weighting::Wab);
    for (p, h) in h.iter().enumerate() {
        put(p, 0, h.iter().map(|z| z.norm_sqr()).sum());
        for (c, class) in classes.iter().enumerate() {
            let q: C64 = class.pairs.iter().map(|&(j, k)| h[j] * h[k].conj()).sum();
            put(p, 1 + 2 * c, 2.0 * q.re);
            put(p, 2 + 2 * c, -2.0 * q.im);
        }
    }
}

/// Speeds summed side by side by [`SpeedColumns::variances`].
const LANES: usize = 4;

/// Chosen speeds of a [`SpeedBasis`] ([`ComfortModel::speed_columns`]), evaluated one
/// damping ratio at a time: the inner loop of the compromise search.
#[derive(Debug, Clone)]
pub struct SpeedColumns<'a> {
    model: &'a ComfortModel,
    basis: &'a SpeedBasis,
    speed_indices: Vec<usize>,
}

impl ComfortModel {
    /// The speeds `speed_indices` of `basis` (indices into the speeds it was built for),
    /// for [`SpeedColumns::variances`].
    pub fn speed_columns<'a>(
        &'a self,
        basis: &'a SpeedBasis,
        speed_indices: &[usize],
    ) -> SpeedColumns<'a> {
        assert!(
            speed_indices.iter().all(|&i| i < basis.basis.ncols()),
            "speed indices inside the basis"
        );
        SpeedColumns {
            model: self,
            basis,
            speed_indices: speed_indices.to_vec(),
        }
    }
}

impl SpeedColumns<'_> {
    /// sigma^2 of the weighted acceleration at C, B1, B2 for damping ratio zeta_c at each
    /// chosen speed, `[speed][point]`.
    ///
    /// Each variance is the sum over the basis rows taken in order, sum_r f_r b_r, which
    /// is how nalgebra forms the product of a matrix with fewer than 6 rows (one
    /// damping ratio: 3 rows): column by column, a multiply and an add per row. So this
    /// equals `variances_on` of the same speeds for `&[zeta_c]` to the bit (a test
    /// checks it), while summing four speeds' columns side by side in vector
    /// registers, in parallel over groups of four speeds.
    pub fn variances(&self, zeta_c: f64) -> Vec<[f64; 3]> {
        let (classes, n_feat) = (&self.basis.classes, self.basis.n_feat);
        let features = self.model.damping_features(classes, n_feat, zeta_c);
        let rows = features.len() / 3;
        let (f0, rest) = features.split_at(rows);
        let (f1, f2) = rest.split_at(rows);
        let basis = self.basis.basis.as_slice();
        let groups: Vec<[[f64; LANES]; 3]> = self
            .speed_indices
            .par_chunks(LANES)
            .map(|indices| {
                // a short last group repeats its last speed in the spare lanes
                let columns: [&[f64]; LANES] = std::array::from_fn(|l| {
                    let i = indices[l.min(indices.len() - 1)];
                    &basis[i * rows..(i + 1) * rows]
                });
                column_variances([f0, f1, f2], columns)
            })
            .collect();
        groups
            .iter()
            .flat_map(|acc| (0..LANES).map(move |l| [acc[0][l], acc[1][l], acc[2][l]]))
            .take(self.speed_indices.len())
            .collect()
    }
}

/// sum_r f_p[r] column_l[r] for the three points and LANES columns, in row order (the
/// first product, then a multiply and an add per row). Four columns keep the twelve
/// running sums, the four column values and the three features in registers.
#[inline(never)]
fn column_variances(f: [&[f64]; 3], columns: [&[f64]; LANES]) -> [[f64; LANES]; 3] {
    let rows = f[0].len();
    let [c0, c1, c2, c3] = columns;
    let (f0, f1, f2) = (&f[0][..rows], &f[1][..rows], &f[2][..rows]);
    let (c0, c1, c2, c3) = (&c0[..rows], &c1[..rows], &c2[..rows], &c3[..rows]);
    if rows == 0 {
        return [[0.0; LANES]; 3];
    }
    let first = [c0[0], c1[0], c2[0], c3[0]];
    let (mut a0, mut a1, mut a2) = (
        first.map(|b| f0[0] * b),
        first.map(|b| f1[0] * b),
        first.map(|b| f2[0] * b),
    );
    for r in 1..rows {
        let b = [c0[r], c1[r], c2[r], c3[r]];
        let (x0, x1, x2) = (f0[r], f1[r], f2[r]);
        for l in 0..LANES {
            a0[l] += x0 * b[l];
            a1[l] += x1 * b[l];
            a2[l] += x2 * b[l];
        }
    }
    [a0, a1, a2]
}

#[cfg(test)]
mod tests {
    use crate::comfort::ComfortModel;
    use crate::model::matrices::Vehicle;
    use crate::model::params::VehicleParams;
    use crate::track::{TrackQuality, TrackSpectrum};

    /// The compromise search's evaluation gives what the matrix product of one damping
    /// ratio gives, to the bit, for any subset of the speeds (here every third of 25,
    /// not a multiple of the 4 lanes).
    #[test]
    fn speed_columns_equal_the_one_zeta_product_to_the_bit() {
        let model = ComfortModel::standard(&Vehicle::new(&VehicleParams::default()).unwrap());
        let spectrum = TrackSpectrum::ore_b176(TrackQuality::Low);
        let speeds: Vec<f64> = (0..25).map(|k| (50.0 + 10.0 * k as f64) / 3.6).collect();
        let basis = model.speed_basis(&speeds, &spectrum);
        let chosen: Vec<usize> = (0..speeds.len()).step_by(3).collect();
        let subset: Vec<f64> = chosen.iter().map(|&i| speeds[i]).collect();
        let subset_basis = model.speed_basis(&subset, &spectrum);
        let columns = model.speed_columns(&basis, &chosen);
        for zeta in [0.0, 0.05, 0.1234, 0.2, 0.4, 1.5] {
            let fast = columns.variances(zeta);
            let product = model.variances_on(&subset_basis, &[zeta]);
            assert_eq!(fast.len(), product.len());
            for (f, p) in fast.iter().zip(&product) {
                assert_eq!(f.map(f64::to_bits), p[0].map(f64::to_bits), "zeta {zeta}");
            }
        }
    }
}
