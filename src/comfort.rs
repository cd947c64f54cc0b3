//! Frequency-domain comfort index N_MV (spec section 8, Gaussian hypothesis):
//!
//! N_MV = 6 Phi^-1(0.95) sigma_w,
//! sigma_w^2 = (1/pi) int_0^inf G(omega) |H_acc(omega)|^2 |W_ab(i omega)|^2 domega.
//!
//! # How it is made fast
//!
//! The per-axle responses H_j(omega) do not depend on the speed, and they depend on the
//! secondary damping only through a rank-2 term (the two vertical secondary dampers).
//! [`ComfortModel`] therefore solves the 7 x 7 system once per quadrature node at a
//! reference damping and obtains any other damping by the Sherman-Morrison-Woodbury
//! formula with a 2 x 2 solve. Speed enters only through the track density and the
//! axle phases e^{i omega d_j / V}; expanding |sum_j H_j e^{i omega d_j/V}|^2 into
//! pairs turns a whole speed x damping grid into one matrix product
//! (see [`ComfortModel::sweep_variances`]).

use nalgebra::SMatrix;
use rayon::prelude::*;

use crate::error::{Error, Range};
use crate::filters::{C64, w_ab};
use crate::frf::{axle_offsets_m, displacement_response, dynamic_stiffness, track_forcing};
use crate::model::matrices::{N_AXLES, N_DOF, Vehicle};
use crate::model::points::Point;
use crate::track::TrackSpectrum;

mod frequency_grid;
#[cfg(test)]
mod reference;
mod slice;
mod sweep;

pub use frequency_grid::FrequencyGrid;
pub use slice::SpeedSlice;
pub use sweep::{SpeedBasis, SpeedColumns};

/// N_MV = 6 Phi^-1(0.95) sigma from the standard deviation of the weighted acceleration
/// [m/s^2]: for a Gaussian a_w, the frequency domain's N_MV is the time domain's N_gauss
/// (one formula, [`crate::ride::en12299::n_gauss_of_rms`]).
pub fn n_mv_from_sigma(sigma_m_per_s2: f64) -> f64 {
    crate::ride::en12299::n_gauss_of_rms(sigma_m_per_s2)
}

/// Whether the acceleration is weighted with W_ab (comfort) or not (raw acceleration).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Weighting {
    /// EN 12299 vertical weighting W_ab.
    Wab,
    /// Unweighted vertical acceleration.
    None,
}

/// Everything about one quadrature node that does not depend on damping or speed.
#[derive(Debug, Clone)]
struct Node {
    omega: f64,
    weight: f64,
    wab: C64,
    /// -w^2 L_p Z_ref^-1 (R + i w P): acceleration per axle at the reference damping.
    ly: [[C64; N_AXLES]; 3],
    /// -w^2 L_p Z_ref^-1 U.
    lw: [[C64; 2]; 3],
    /// U^T Z_ref^-1 U.
    s: [[C64; 2]; 2],
    /// U^T Z_ref^-1 (R + i w P).
    t: [[C64; N_AXLES]; 2],
}

/// Per-axle acceleration responses at the three points for one damping, on the grid:
/// `h[node][point][axle]`.
#[derive(Debug, Clone)]
pub struct AxleResponses {
    /// The responses (weighted or not, as requested).
    pub h: Vec<[[C64; N_AXLES]; 3]>,
}

/// Reference damping ratio at which the full solves are done; any other damping is a
/// rank-2 update of it, which is exact at any damping including zero.
const ZETA_REFERENCE: f64 = 0.2;

/// The comfort integrator of one vehicle on one frequency grid.
///
/// Build it once per vehicle (720 complex solves); every speed, damping ratio and track
/// after that is cheap. Besides N_MV it gives the standard deviations of the weighted or
/// raw accelerations and the statistical scatter of a finite time-domain record, the
/// tolerance a time-domain ride is checked against:
///
/// ```
/// use railride::comfort::{ComfortModel, Weighting};
/// use railride::track::{TrackQuality, TrackSpectrum};
/// use railride::{Point, Vehicle, VehicleParams};
///
/// let model = ComfortModel::standard(&Vehicle::new(&VehicleParams::default())?);
/// let low = TrackSpectrum::ore_b176(TrackQuality::Low);
/// let speed = 250.0 / 3.6; // m/s
/// let [sigma_c, _, _] = model.sigmas(speed, 0.15, &low, Weighting::Wab);
/// let [n_mv_c, _, _] = model.n_mv(speed, 0.15, &low);
/// assert!((n_mv_c - railride::comfort::n_mv_from_sigma(sigma_c)).abs() < 1e-12);
/// // the rms of a 60 s ride scatters by a few percent around sigma_c
/// let rel = model.rms_relative_std(speed, 0.15, &low, Point::C, Weighting::Wab, 60.0);
/// assert!(rel > 0.005 && rel < 0.1, "{rel}");
/// # Ok::<(), railride::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct ComfortModel {
    vehicle: Vehicle,
    grid: FrequencyGrid,
    nodes: Vec<Node>,
    c_reference: f64,
    offsets_m: [f64; N_AXLES],
    slice_constants: slice::SliceConstants,
}

impl ComfortModel {
    /// Precomputes the reference solves on `grid`.
    pub fn new(vehicle: &Vehicle, grid: FrequencyGrid) -> Self {
        let c_reference = vehicle.params.secondary_damping_from_zeta(ZETA_REFERENCE);
        let matrices = vehicle.matrices([c_reference; 2]);
        let mut u = SMatrix::<C64, N_DOF, 2>::zeros();
        for bogie in 0..2 {
            u.set_column(
                bogie,
                &vehicle.secondary_stroke(bogie).map(|v| C64::new(v, 0.0)),
            );
        }
        let rows: [SMatrix<C64, 1, N_DOF>; 3] = Point::ALL.map(|p| {
            p.displacement_row(vehicle)
                .transpose()
                .map(|v| C64::new(v, 0.0))
        });
        let wab = w_ab();
        let nodes = grid
            .nodes
            .par_iter()
            .zip(grid.weights.par_iter())
            .map(|(&omega, &weight)| {
                let lu = dynamic_stiffness(&matrices, omega).lu();
                let y = lu
                    .solve(&track_forcing(&matrices, omega))
                    .expect("damped system");
                let w = lu.solve(&u).expect("damped system");
                let scale = C64::new(-omega * omega, 0.0);
                let ly = rows.map(|r| {
                    let v = r * y * scale;
                    std::array::from_fn(|j| v[j])
                });
                let lw = rows.map(|r| {
                    let v = r * w * scale;
                    [v[0], v[1]]
                });
                let s = u.adjoint() * w; // U is real: adjoint = transpose
                let t = u.adjoint() * y;
                Node {
                    omega,
                    weight,
                    wab: wab.eval(C64::new(0.0, omega)),
                    ly,
                    lw,
                    s: [[s[(0, 0)], s[(0, 1)]], [s[(1, 0)], s[(1, 1)]]],
                    t: [
                        std::array::from_fn(|j| t[(0, j)]),
                        std::array::from_fn(|j| t[(1, j)]),
                    ],
                }
            })
            .collect::<Vec<Node>>();
        Self {
            vehicle: vehicle.clone(),
            grid,
            slice_constants: slice::SliceConstants::new(&nodes),
            nodes,
            c_reference,
            offsets_m: axle_offsets_m(vehicle),
        }
    }

    /// The model on the standard grid.
    pub fn standard(vehicle: &Vehicle) -> Self {
        Self::new(vehicle, FrequencyGrid::standard())
    }

    /// The same model with its third axle `shift_m` further ahead: axles that are not
    /// symmetric about the centre, for tests of that path (`axle_offsets_m` places every
    /// vehicle's axles symmetrically to the bit).
    #[cfg(test)]
    pub(crate) fn with_third_axle_shifted(mut self, shift_m: f64) -> Self {
        self.offsets_m[2] += shift_m;
        self
    }

    /// The vehicle.
    pub fn vehicle(&self) -> &Vehicle {
        &self.vehicle
    }

    /// The frequency grid.
    pub fn grid(&self) -> &FrequencyGrid {
        &self.grid
    }

    /// Checks a damping ratio for the study: finite and non-negative.
    pub fn check_zeta(zeta_c: f64) -> Result<f64, Error> {
        Error::check("zeta_c", zeta_c, Range::closed(0.0, 10.0))
    }

    /// Checks a speed [m/s] against railride's one speed range.
    pub fn check_speed(speed_m_per_s: f64) -> Result<f64, Error> {
        Error::check(
            "speed [m/s]",
            speed_m_per_s,
            crate::track::SPEED_RANGE_M_PER_S,
        )
    }

    /// Change of the per-side-pair damping coefficient 2 c_zc against the reference.
    fn damping_delta(&self, zeta_c: f64) -> f64 {
        2.0 * (self.vehicle.params.secondary_damping_from_zeta(zeta_c) - self.c_reference)
    }

    /// Per-axle accelerations at the three points for damping ratio zeta_c on both bogies.
    pub fn axle_responses(&self, zeta_c: f64, weighting: Weighting) -> AxleResponses {
        let delta = self.damping_delta(zeta_c);
        AxleResponses {
            h: self
                .nodes
                .iter()
                .map(|n| node_response(n, delta, weighting))
                .collect(),
        }
    }

    /// Track density times quadrature weight over pi at each node, for speed V: the
    /// measure of the variance integral.
    fn measure(&self, speed_m_per_s: f64, spectrum: &TrackSpectrum) -> Vec<f64> {
        self.nodes
            .iter()
            .map(|n| n.weight * spectrum.temporal(n.omega, speed_m_per_s) / std::f64::consts::PI)
            .collect()
    }

    /// Axle phases e^{i omega d_j / V} at each node.
    fn phases(&self, speed_m_per_s: f64) -> Vec<[C64; N_AXLES]> {
        self.nodes
            .iter()
            .map(|n| {
                self.offsets_m
                    .map(|d| C64::from_polar(1.0, n.omega * d / speed_m_per_s))
            })
            .collect()
    }

    /// sigma^2 at the three points for precomputed `responses` at speed V [m/s].
    pub fn variances(
        &self,
        responses: &AxleResponses,
        speed_m_per_s: f64,
        spectrum: &TrackSpectrum,
    ) -> [f64; 3] {
        let measure = self.measure(speed_m_per_s, spectrum);
        let phases = self.phases(speed_m_per_s);
        let mut out = [0.0; 3];
        for ((h, g), e) in responses.h.iter().zip(&measure).zip(&phases) {
            for p in 0..3 {
                let sum: C64 = (0..N_AXLES).map(|j| h[p][j] * e[j]).sum();
                out[p] += g * sum.norm_sqr();
            }
        }
        out
    }

    /// N_MV at the three points (C, B1, B2) at speed V [m/s] and damping ratio zeta_c.
    pub fn n_mv(&self, speed_m_per_s: f64, zeta_c: f64, spectrum: &TrackSpectrum) -> [f64; 3] {
        let r = self.axle_responses(zeta_c, Weighting::Wab);
        self.variances(&r, speed_m_per_s, spectrum)
            .map(|v| n_mv_from_sigma(v.sqrt()))
    }

    /// Standard deviations of the (weighted or raw) acceleration at C, B1, B2 [m/s^2].
    pub fn sigmas(
        &self,
        speed_m_per_s: f64,
        zeta_c: f64,
        spectrum: &TrackSpectrum,
        weighting: Weighting,
    ) -> [f64; 3] {
        let r = self.axle_responses(zeta_c, weighting);
        self.variances(&r, speed_m_per_s, spectrum).map(f64::sqrt)
    }

    /// One-sided PSD of the (weighted or raw) acceleration at `point` in the spec's
    /// convention (sigma^2 = (1/pi) int_0^inf PSD domega), at the given frequencies.
    pub fn acceleration_psd(
        &self,
        speed_m_per_s: f64,
        zeta_c: f64,
        spectrum: &TrackSpectrum,
        point: Point,
        weighting: Weighting,
        omegas_rad_per_s: &[f64],
    ) -> Vec<f64> {
        let m = self.vehicle.matrices_for_zeta(zeta_c);
        let row = point
            .displacement_row(&self.vehicle)
            .map(|v| C64::new(v, 0.0));
        let wab = w_ab();
        omegas_rad_per_s
            .iter()
            .map(|&w| {
                let x = displacement_response(&m, w);
                let h: C64 = (0..N_AXLES)
                    .map(|j| {
                        (row.transpose() * x.column(j))[0]
                            * C64::from_polar(1.0, w * self.offsets_m[j] / speed_m_per_s)
                    })
                    .sum::<C64>()
                    * (-w * w);
                let filter = match weighting {
                    Weighting::Wab => wab.gain_squared(w),
                    Weighting::None => 1.0,
                };
                spectrum.temporal(w, speed_m_per_s) * h.norm_sqr() * filter
            })
            .collect()
    }

    /// Relative standard deviation of the rms of the (weighted or raw) acceleration at
    /// `point` estimated from a record of `duration_s` of the stationary Gaussian
    /// response: the statistical tolerance of a time-domain run.
    ///
    /// For a record of length T, Var(sigma_hat^2) = (2/T) int R(tau)^2 dtau, and by
    /// Parseval in the spec's convention int R^2 dtau = (1/pi) int_0^inf PSD^2 domega, so
    /// std(sigma_hat) / sigma = sqrt((2/T) (1/pi) int PSD^2) / (2 sigma^2) (valid when T is
    /// long against the correlation time).
    #[allow(clippy::too_many_arguments)]
    pub fn rms_relative_std(
        &self,
        speed_m_per_s: f64,
        zeta_c: f64,
        spectrum: &TrackSpectrum,
        point: Point,
        weighting: Weighting,
        duration_s: f64,
    ) -> f64 {
        let psd = self.acceleration_psd(
            speed_m_per_s,
            zeta_c,
            spectrum,
            point,
            weighting,
            &self.grid.nodes,
        );
        let (var, square): (f64, f64) = psd
            .iter()
            .zip(&self.grid.weights)
            .fold((0.0, 0.0), |(v, q), (s, w)| (v + w * s, q + w * s * s));
        let (var, square) = (var / std::f64::consts::PI, square / std::f64::consts::PI);
        (2.0 * square / duration_s).sqrt() / (2.0 * var)
    }
}

/// M2 = D (I + D S)^-1 with D = i omega delta.
fn woodbury(node: &Node, delta: f64) -> [[C64; 2]; 2] {
    let d = C64::new(0.0, node.omega * delta);
    let one = C64::new(1.0, 0.0);
    let a = [
        [one + d * node.s[0][0], d * node.s[0][1]],
        [d * node.s[1][0], one + d * node.s[1][1]],
    ];
    let f = d / (a[0][0] * a[1][1] - a[0][1] * a[1][0]);
    [[a[1][1] * f, -a[0][1] * f], [-a[1][0] * f, a[0][0] * f]]
}

/// Unweighted per-axle acceleration at point index `p`.
fn node_response_point(node: &Node, delta: f64, p: usize) -> [C64; N_AXLES] {
    let m = woodbury(node, delta);
    let lw = node.lw[p];
    let v = [
        lw[0] * m[0][0] + lw[1] * m[1][0],
        lw[0] * m[0][1] + lw[1] * m[1][1],
    ];
    std::array::from_fn(|j| node.ly[p][j] - (v[0] * node.t[0][j] + v[1] * node.t[1][j]))
}

fn node_response(node: &Node, delta: f64, weighting: Weighting) -> [[C64; N_AXLES]; 3] {
    let filter = match weighting {
        Weighting::Wab => node.wab,
        Weighting::None => C64::new(1.0, 0.0),
    };
    std::array::from_fn(|p| node_response_point(node, delta, p).map(|h| h * filter))
}
