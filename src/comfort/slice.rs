//! N_MV at one speed as a function of the damping ratio: the inner loop of the optimum
//! search (753 Brent searches of about 6 evaluations each on the study's defaults).
//!
//! With D = i omega delta the Woodbury correction summed over the axles is a rational
//! function of D per node,
//! h = a - D (alpha + D beta) / (1 + D tr S + D^2 det S),
//! so once a, alpha, beta are known for the speed, an evaluation costs a few dozen flops
//! per node. The speed-independent parts (tr S, det S, the adjugate rows of beta) are
//! computed once per model; the per-speed parts are stored one array per component, so
//! that the per-node terms of an evaluation are computed a block at a time in vector
//! registers, and then summed one by one in node order: the sum, and so every Brent
//! iterate, is the same to the bit as a plain loop over the nodes (checked against the
//! earlier per-node implementation in `reference.rs`).

use super::{ComfortModel, Node};
use crate::filters::C64;
use crate::model::matrices::N_AXLES;
use crate::model::points::Point;
use crate::track::TrackSpectrum;

/// Nodes whose per-speed factors are computed together, one per vector lane.
const W: usize = 4;

/// W complex numbers, real and imaginary parts apart. Its operations are num-complex's,
/// lane by lane, so each lane is the same to the bit as the scalar complex arithmetic.
#[derive(Debug, Clone, Copy, Default)]
struct Lanes {
    re: [f64; W],
    im: [f64; W],
}

impl Lanes {
    const ZERO: Self = Self {
        re: [0.0; W],
        im: [0.0; W],
    };

    fn splat_lane(values: impl Fn(usize) -> C64) -> Self {
        let z: [C64; W] = std::array::from_fn(values);
        Self {
            re: z.map(|z| z.re),
            im: z.map(|z| z.im),
        }
    }

    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Self {
            re: std::array::from_fn(|l| self.re[l] * o.re[l] - self.im[l] * o.im[l]),
            im: std::array::from_fn(|l| self.re[l] * o.im[l] + self.im[l] * o.re[l]),
        }
    }

    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self {
            re: std::array::from_fn(|l| self.re[l] + o.re[l]),
            im: std::array::from_fn(|l| self.im[l] + o.im[l]),
        }
    }

    /// sum_j row_j e_j as `Iterator::sum` forms it: from zero, in axle order.
    #[inline(always)]
    fn dot(row: &[Self; N_AXLES], e: &[Self; N_AXLES]) -> Self {
        let mut acc = Self::ZERO;
        for j in 0..N_AXLES {
            acc = acc.add(row[j].mul(e[j]));
        }
        acc
    }
}

/// The speed-independent factors of W nodes (the last block padded with zeros).
#[derive(Debug, Clone, Copy, Default)]
struct NodeBlock {
    ly: [[Lanes; N_AXLES]; 3],
    t: [[Lanes; N_AXLES]; 2],
    lw: [[Lanes; 2]; 3],
    /// The rows of lw_p adj(S): beta = adj[0] t_0 + adj[1] t_1.
    adjugate: [[Lanes; 2]; 3],
}

/// The speed-independent factors of every node's rational function: per node for the
/// vectorised evaluation, per block of W nodes for the per-speed factors.
#[derive(Debug, Clone, Default)]
pub(super) struct SliceConstants {
    omega: Vec<f64>,
    /// |W_ab(i omega)|^2.
    wab_squared: Vec<f64>,
    trace_re: Vec<f64>,
    trace_im: Vec<f64>,
    det_re: Vec<f64>,
    det_im: Vec<f64>,
    blocks: Vec<NodeBlock>,
}

impl SliceConstants {
    pub(super) fn new(nodes: &[Node]) -> Self {
        let mut c = Self::default();
        for node in nodes {
            let s = node.s;
            let trace = s[0][0] + s[1][1];
            let det = s[0][0] * s[1][1] - s[0][1] * s[1][0];
            c.omega.push(node.omega);
            c.wab_squared.push(node.wab.norm_sqr());
            c.trace_re.push(trace.re);
            c.trace_im.push(trace.im);
            c.det_re.push(det.re);
            c.det_im.push(det.im);
        }
        let zero = C64::new(0.0, 0.0);
        c.blocks = nodes
            .chunks(W)
            .map(|chunk| {
                let lanes = |value: &dyn Fn(&Node) -> C64| {
                    Lanes::splat_lane(|l| chunk.get(l).map_or(zero, value))
                };
                NodeBlock {
                    ly: std::array::from_fn(|p| std::array::from_fn(|j| lanes(&|n| n.ly[p][j]))),
                    t: std::array::from_fn(|i| std::array::from_fn(|j| lanes(&|n| n.t[i][j]))),
                    lw: std::array::from_fn(|p| std::array::from_fn(|i| lanes(&|n| n.lw[p][i]))),
                    adjugate: std::array::from_fn(|p| {
                        [
                            lanes(&|n| n.lw[p][0] * n.s[1][1] - n.lw[p][1] * n.s[1][0]),
                            lanes(&|n| n.lw[p][1] * n.s[0][0] - n.lw[p][0] * n.s[0][1]),
                        ]
                    }),
                }
            })
            .collect();
        c
    }
}

/// One point's per-speed factors of every node, one array per component.
#[derive(Debug, Clone, Default)]
struct PointFactors {
    /// sum_j ly[p][j] e_j: the response at the reference damping.
    a_re: Vec<f64>,
    a_im: Vec<f64>,
    /// lw_p . t.
    alpha_re: Vec<f64>,
    alpha_im: Vec<f64>,
    /// lw_p adj(S) t.
    beta_re: Vec<f64>,
    beta_im: Vec<f64>,
}

impl PointFactors {
    fn components_mut(&mut self) -> [&mut Vec<f64>; 6] {
        [
            &mut self.a_re,
            &mut self.a_im,
            &mut self.alpha_re,
            &mut self.alpha_im,
            &mut self.beta_re,
            &mut self.beta_im,
        ]
    }
}

/// [`ComfortModel`] with one speed fixed.
#[derive(Debug, Clone)]
pub struct SpeedSlice<'a> {
    model: &'a ComfortModel,
    /// Quadrature weight x G(omega) / pi x |W_ab|^2 per node.
    weighted_measure: Vec<f64>,
    points: [PointFactors; 3],
}

/// Axle phases e^{i omega d_j / V} of one node. When the axles sit symmetrically about
/// the carbody centre (d_4 = -d_1 and d_3 = -d_2 exactly, as on the reference coach) the
/// rear pair is the conjugate of the front pair: omega (-d) / V is exactly
/// -(omega d / V), and cos and sin are exactly even and odd, so this is the same to the
/// bit as four evaluations (a test checks both facts).
fn phases(omega: f64, offsets_m: &[f64; N_AXLES], speed_m_per_s: f64) -> [C64; N_AXLES] {
    let phase = |d: f64| {
        let (sin, cos) = (omega * d / speed_m_per_s).sin_cos();
        C64::new(cos, sin)
    };
    if offsets_m[3] == -offsets_m[0] && offsets_m[2] == -offsets_m[1] {
        let (e0, e1) = (phase(offsets_m[0]), phase(offsets_m[1]));
        [e0, e1, e1.conj(), e0.conj()]
    } else {
        offsets_m.map(phase)
    }
}

impl ComfortModel {
    /// N_MV at one point for one speed, as a function of the damping ratio: the inner
    /// loop of the optimum search, with the speed-dependent parts computed once.
    pub fn at_speed(&self, speed_m_per_s: f64, spectrum: &TrackSpectrum) -> SpeedSlice<'_> {
        let n = self.nodes.len();
        let constants = &self.slice_constants;
        // First the libm calls, node by node; then the complex products, W nodes at once.
        let mut weighted_measure = Vec::with_capacity(n);
        let mut e = vec![[Lanes::ZERO; N_AXLES]; constants.blocks.len()];
        for (k, node) in self.nodes.iter().enumerate() {
            let g =
                node.weight * spectrum.temporal(node.omega, speed_m_per_s) / std::f64::consts::PI;
            weighted_measure.push(g * constants.wab_squared[k]);
            let phases = phases(node.omega, &self.offsets_m, speed_m_per_s);
            for (lanes, phase) in e[k / W].iter_mut().zip(phases) {
                lanes.re[k % W] = phase.re;
                lanes.im[k % W] = phase.im;
            }
        }
        let mut points: [PointFactors; 3] = Default::default();
        for factors in &mut points {
            for v in factors.components_mut() {
                v.resize(constants.blocks.len() * W, 0.0);
            }
        }
        for (b, (block, e)) in constants.blocks.iter().zip(&e).enumerate() {
            let t = block.t.each_ref().map(|row| Lanes::dot(row, e));
            for (p, factors) in points.iter_mut().enumerate() {
                let a = Lanes::dot(&block.ly[p], e);
                let (lw, adj) = (block.lw[p], block.adjugate[p]);
                let alpha = lw[0].mul(t[0]).add(lw[1].mul(t[1]));
                let beta = adj[0].mul(t[0]).add(adj[1].mul(t[1]));
                let lanes = b * W..(b + 1) * W;
                for (out, value) in factors
                    .components_mut()
                    .into_iter()
                    .zip([a.re, a.im, alpha.re, alpha.im, beta.re, beta.im])
                {
                    out[lanes.clone()].copy_from_slice(&value);
                }
            }
        }
        for factors in &mut points {
            for v in factors.components_mut() {
                v.truncate(n);
            }
        }
        SpeedSlice {
            model: self,
            weighted_measure,
            points,
        }
    }
}

/// Nodes whose terms are computed together before they are summed in order.
const BLOCK: usize = 64;

impl SpeedSlice<'_> {
    /// N_MV at `point` for damping ratio zeta_c.
    pub fn n_mv(&self, zeta_c: f64, point: Point) -> f64 {
        let delta = self.model.damping_delta(zeta_c);
        let c = &self.model.slice_constants;
        let f = &self.points[point as usize];
        let mut terms = [0.0; BLOCK];
        let mut var = 0.0;
        let n = self.weighted_measure.len();
        let mut start = 0;
        while start < n {
            let len = BLOCK.min(n - start);
            let r = start..start + len;
            block_terms(
                delta,
                Block {
                    omega: &c.omega[r.clone()],
                    trace: (&c.trace_re[r.clone()], &c.trace_im[r.clone()]),
                    det: (&c.det_re[r.clone()], &c.det_im[r.clone()]),
                    a: (&f.a_re[r.clone()], &f.a_im[r.clone()]),
                    alpha: (&f.alpha_re[r.clone()], &f.alpha_im[r.clone()]),
                    beta: (&f.beta_re[r.clone()], &f.beta_im[r.clone()]),
                    weighted_measure: &self.weighted_measure[r],
                },
                &mut terms[..len],
            );
            for &t in &terms[..len] {
                var += t;
            }
            start += len;
        }
        super::n_mv_from_sigma(var.sqrt())
    }
}

/// A block of nodes' factors (real and imaginary parts apart).
struct Block<'s> {
    omega: &'s [f64],
    trace: (&'s [f64], &'s [f64]),
    det: (&'s [f64], &'s [f64]),
    a: (&'s [f64], &'s [f64]),
    alpha: (&'s [f64], &'s [f64]),
    beta: (&'s [f64], &'s [f64]),
    weighted_measure: &'s [f64],
}

/// weighted_measure |h|^2 per node of the block, h = a - D (alpha + D beta) / (1 + D
/// (tr + D det)) with D = i omega delta, written out in the operations of num-complex's
/// complex product, sum and quotient. A product with D, (0 + i w)(x + i y), is
/// (0 x - w y, 0 y + w x) there and (-w y, w x) here: the two differ at most in the sign
/// of a zero, which no later sum, product or quotient by |den|^2 turns into a different
/// non-zero value, and |h|^2 squares it away, so each term is the same to the bit.
fn block_terms(delta: f64, b: Block<'_>, terms: &mut [f64]) {
    let len = terms.len();
    let (omega, wm) = (&b.omega[..len], &b.weighted_measure[..len]);
    let (tr_re, tr_im) = (&b.trace.0[..len], &b.trace.1[..len]);
    let (det_re, det_im) = (&b.det.0[..len], &b.det.1[..len]);
    let (a_re, a_im) = (&b.a.0[..len], &b.a.1[..len]);
    let (al_re, al_im) = (&b.alpha.0[..len], &b.alpha.1[..len]);
    let (be_re, be_im) = (&b.beta.0[..len], &b.beta.1[..len]);
    for k in 0..len {
        let w = omega[k] * delta;
        // alpha + D beta
        let (x_re, x_im) = (al_re[k] + -w * be_im[k], al_im[k] + w * be_re[k]);
        // numerator D (alpha + D beta)
        let (num_re, num_im) = (-w * x_im, w * x_re);
        // denominator 1 + D (tr + D det)
        let (y_re, y_im) = (tr_re[k] + -w * det_im[k], tr_im[k] + w * det_re[k]);
        let (den_re, den_im) = (1.0 + -w * y_im, w * y_re);
        let norm = den_re * den_re + den_im * den_im;
        let q_re = (num_re * den_re + num_im * den_im) / norm;
        let q_im = (num_im * den_re - num_re * den_im) / norm;
        let (h_re, h_im) = (a_re[k] - q_re, a_im[k] - q_im);
        terms[k] = wm[k] * (h_re * h_re + h_im * h_im);
    }
}
