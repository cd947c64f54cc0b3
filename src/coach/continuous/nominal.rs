//! Nominal values of the continuous states, for a host's error control: with a relative
//! tolerance r a host such as CVode uses the absolute tolerance r x nominal, so a
//! nominal must be the size the state typically has. The states differ by ten orders of
//! magnitude (coordinates of millimetres, momenta of hundreds of N s, filter states of
//! mm/s), so one number for all would make the tolerance meaningless for most of them.
//!
//! Each state's nominal is its rms in a reference ride, computed in the frequency domain
//! from the same system the derivatives use: the vehicle at zeta_c = 0.15 on the
//! low-quality ORE B176 rail at 200 km/h (the FMU's defaults), sigma_i^2 = (1/pi)
//! int_0^inf G(omega) |H_i(omega)|^2 domega with H = (i omega - A)^-1 B_eta e(omega),
//! e_j = e^{i omega d_j / V} the axle phases, on 200 logarithmic frequencies from
//! 0.003 to 200 Hz; rounded to the nearest power of ten (a scale, not a result). The
//! block integrals' nominal is 5 s times sigma_w^2; the distance's is 1 m (it is
//! integrated exactly: its derivative is the constant speed).
//!
//! The reference point is fixed, so the nominals depend on the vehicle parameters only
//! and never change during a run.

use nalgebra::{Complex, DMatrix, DVector};

use super::N_STATES;
use crate::coach::quantities::{DEFAULT_SPEED_M_PER_S, DEFAULT_ZETA_C};
use crate::model::matrices::{N_AXLES, Vehicle};
use crate::ride::en12299::BLOCK_DURATION_S;
use crate::sim::system::{CoachSystem, N_FILTER, N_VEHICLE, NX, Operating, Output};
use crate::track::{AxleOffsets, TrackQuality, TrackSpectrum};

type C64 = Complex<f64>;

/// Frequencies of the integration.
const N_FREQUENCIES: usize = 200;
/// Lowest and highest frequency [rad/s].
const OMEGA_RANGE: (f64, f64) = (0.02, 2.0 * std::f64::consts::PI * 200.0);

/// The rms of every simulator state and of the three weighted accelerations in the
/// reference ride.
pub(super) fn reference_rms(vehicle: &Vehicle) -> ([f64; NX], [f64; 3]) {
    let sys = CoachSystem::new(
        vehicle,
        Operating {
            zeta_c: DEFAULT_ZETA_C,
            damping_factor: [1.0, 1.0],
        },
    );
    let speed = DEFAULT_SPEED_M_PER_S;
    let spectrum = TrackSpectrum::ore_b176(TrackQuality::Low);
    let offsets = AxleOffsets::from_params(&vehicle.params).offsets_m();
    let c = |v: f64| C64::new(v, 0.0);
    let (mut var, mut var_w) = ([0.0; NX], [0.0; 3]);
    let (w0, w1) = OMEGA_RANGE;
    let step = (w1 / w0).ln() / (N_FREQUENCIES - 1) as f64;
    for n in 0..N_FREQUENCIES {
        let omega = w0 * (step * n as f64).exp();
        // trapezoid in ln omega: d omega = omega d ln omega
        let weight = if n == 0 || n == N_FREQUENCIES - 1 {
            0.5
        } else {
            1.0
        } * step
            * omega
            * spectrum.temporal(omega, speed)
            / std::f64::consts::PI;
        let iw = C64::new(0.0, omega);
        let phase: Vec<C64> = offsets
            .iter()
            .map(|d| C64::from_polar(1.0, omega * d / speed))
            .collect();
        let forcing = |rows: std::ops::Range<usize>| {
            DVector::<C64>::from_fn(rows.len(), |i, _| {
                (0..N_AXLES)
                    .map(|j| c(sys.b[(rows.start + i, j)]) * phase[j])
                    .sum()
            })
        };
        let vehicle_block = DMatrix::<C64>::from_fn(N_VEHICLE, N_VEHICLE, |i, j| {
            let diag = if i == j { iw } else { c(0.0) };
            diag - c(sys.a[(i, j)])
        });
        let xv = vehicle_block
            .lu()
            .solve(&forcing(0..N_VEHICLE))
            .expect("a damped vehicle has no pole on the imaginary axis");
        let mut x = DVector::<C64>::zeros(NX);
        x.rows_mut(0, N_VEHICLE).copy_from(&xv);
        for f in 0..3 {
            let z0 = N_VEHICLE + f * N_FILTER;
            let mut rhs = forcing(z0..z0 + N_FILTER);
            for i in 0..N_FILTER {
                rhs[i] += (0..N_VEHICLE)
                    .map(|j| c(sys.a[(z0 + i, j)]) * xv[j])
                    .sum::<C64>();
            }
            let block = DMatrix::<C64>::from_fn(N_FILTER, N_FILTER, |i, j| {
                let diag = if i == j { iw } else { c(0.0) };
                diag - c(sys.a[(z0 + i, z0 + j)])
            });
            let z = block.lu().solve(&rhs).expect("the W_ab filter is stable");
            x.rows_mut(z0, N_FILTER).copy_from(&z);
        }
        for (v, xi) in var.iter_mut().zip(x.iter()) {
            *v += weight * xi.norm_sqr();
        }
        for (k, p) in crate::Point::ALL.iter().enumerate() {
            let row = Output::WeightedAcceleration(*p).index();
            let aw: C64 = (0..NX).map(|j| c(sys.c[(row, j)]) * x[j]).sum::<C64>()
                + (0..N_AXLES)
                    .map(|j| c(sys.d[(row, j)]) * phase[j])
                    .sum::<C64>();
            var_w[k] += weight * aw.norm_sqr();
        }
    }
    (var.map(f64::sqrt), var_w.map(f64::sqrt))
}

/// The nearest power of ten (1 for zero), correctly rounded on every platform: 10^k is
/// exact for k <= 22 and 1 / 10^k one correctly rounded division, whereas `powi` with a
/// negative exponent is left to the platform's runtime (MinGW's gave 0.010000000000000002
/// for 10^-2).
fn power_of_ten(v: f64) -> f64 {
    if v > 0.0 && v.is_finite() {
        let exponent = v.log10().round() as i32;
        if exponent >= 0 {
            10f64.powi(exponent)
        } else {
            1.0 / 10f64.powi(-exponent)
        }
    } else {
        1.0
    }
}

/// The nominals of the continuous states of `vehicle`, in state-vector order.
pub(super) fn nominals(vehicle: &Vehicle) -> [f64; N_STATES] {
    let (rms, rms_w) = reference_rms(vehicle);
    let mut out = [1.0; N_STATES];
    for (o, r) in out.iter_mut().zip(rms) {
        *o = power_of_ten(r);
    }
    // the distance: 1 m
    for (o, w) in out[NX + 1..].iter_mut().zip(rms_w) {
        *o = power_of_ten(BLOCK_DURATION_S * w * w);
    }
    out
}
