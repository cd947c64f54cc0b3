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

use super::{ComfortModel, Weighting, node_response};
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
            .map(|&zeta| self.damping_features(classes, n_feat, zeta))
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

/// Speeds evaluated together by [`SpeedColumns::variances`], one per vector lane.
const LANES: usize = 8;

/// Chosen speeds of a [`SpeedBasis`] laid out for the evaluation of one damping ratio at a
/// time ([`ComfortModel::speed_columns`]): the inner loop of the compromise search.
#[derive(Debug, Clone)]
pub struct SpeedColumns<'a> {
    model: &'a ComfortModel,
    classes: Vec<PairClass>,
    n_feat: usize,
    speeds: usize,
    /// `[block][row][lane]`: LANES speeds per block, the last block padded with zeros.
    blocked: Vec<f64>,
}

impl ComfortModel {
    /// The speeds `speed_indices` of `basis` (indices into the speeds it was built for),
    /// ready for [`SpeedColumns::variances`].
    pub fn speed_columns<'a>(
        &'a self,
        basis: &SpeedBasis,
        speed_indices: &[usize],
    ) -> SpeedColumns<'a> {
        let rows = basis.basis.nrows();
        let mut blocked = vec![0.0; rows * LANES * speed_indices.len().div_ceil(LANES)];
        blocked
            .par_chunks_mut(rows * LANES)
            .zip(speed_indices.par_chunks(LANES))
            .for_each(|(block, indices)| {
                let columns: Vec<&[f64]> = indices
                    .iter()
                    .map(|&i| &basis.basis.as_slice()[i * rows..(i + 1) * rows])
                    .collect();
                for (r, out) in block.chunks_exact_mut(LANES).enumerate() {
                    for (lane, column) in out.iter_mut().zip(&columns) {
                        *lane = column[r];
                    }
                }
            });
        SpeedColumns {
            model: self,
            classes: basis.classes.clone(),
            n_feat: basis.n_feat,
            speeds: speed_indices.len(),
            blocked,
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
    /// checks it), while evaluating eight speeds per pass in vector registers, in
    /// parallel over the blocks of speeds.
    pub fn variances(&self, zeta_c: f64) -> Vec<[f64; 3]> {
        let features = self
            .model
            .damping_features(&self.classes, self.n_feat, zeta_c);
        let rows = features.len() / 3;
        let (f0, rest) = features.split_at(rows);
        let (f1, f2) = rest.split_at(rows);
        let blocks: Vec<[[f64; LANES]; 3]> = self
            .blocked
            .par_chunks(rows * LANES)
            .map(|block| block_variances([f0, f1, f2], block))
            .collect();
        blocks
            .iter()
            .flat_map(|acc| (0..LANES).map(move |l| [acc[0][l], acc[1][l], acc[2][l]]))
            .take(self.speeds)
            .collect()
    }
}

/// sum_r f_p[r] b[r][lane] for the three points and the block's speeds, in row order
/// (the first product, then a multiply and an add per row).
fn block_variances(f: [&[f64]; 3], block: &[f64]) -> [[f64; LANES]; 3] {
    let mut rows = block
        .chunks_exact(LANES)
        .zip(f[0].iter().zip(f[1]).zip(f[2]));
    let Some((first, ((&x0, &x1), &x2))) = rows.next() else {
        return [[0.0; LANES]; 3];
    };
    let first: &[f64; LANES] = first.try_into().expect("a row of LANES speeds");
    let (mut a0, mut a1, mut a2) = (
        first.map(|b| x0 * b),
        first.map(|b| x1 * b),
        first.map(|b| x2 * b),
    );
    for (b, ((&x0, &x1), &x2)) in rows {
        let b: &[f64; LANES] = b.try_into().expect("a row of LANES speeds");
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
    /// not a multiple of the 8 lanes).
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
