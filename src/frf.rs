//! Frequency responses of the vehicle to the track, by direct complex solves.
//!
//! This is the plain, obviously-correct route: one 7 x 7 complex LU per frequency. The
//! comfort integrator ([`crate::comfort`]) uses a faster rank-2 update of the same
//! solve and is tested against this module.

use nalgebra::SMatrix;

use crate::filters::C64;
use crate::model::matrices::{Matrices, N_AXLES, N_DOF, Vehicle};
use crate::model::points::Point;

/// Complex displacement response of p to each axle input: column j is p / eta_j.
pub type AxleResponse = SMatrix<C64, N_DOF, N_AXLES>;

fn complex<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> SMatrix<C64, R, C> {
    m.map(|v| C64::new(v, 0.0))
}

/// Dynamic stiffness K - omega^2 M + i omega C.
pub fn dynamic_stiffness(m: &Matrices, omega_rad_per_s: f64) -> SMatrix<C64, N_DOF, N_DOF> {
    let w = omega_rad_per_s;
    complex(&(m.stiffness - w * w * m.mass)) + complex(&m.damping) * C64::new(0.0, w)
}

/// Track forcing per unit irregularity, R + i omega P.
pub fn track_forcing(m: &Matrices, omega_rad_per_s: f64) -> SMatrix<C64, N_DOF, N_AXLES> {
    complex(&m.input_stiffness) + complex(&m.input_damping) * C64::new(0.0, omega_rad_per_s)
}

/// p / eta_j at circular frequency omega: (K - w^2 M + i w C)^-1 (R + i w P).
pub fn displacement_response(m: &Matrices, omega_rad_per_s: f64) -> AxleResponse {
    dynamic_stiffness(m, omega_rad_per_s)
        .lu()
        .solve(&track_forcing(m, omega_rad_per_s))
        .expect("a damped vehicle has no real-frequency pole")
}

/// Vertical acceleration at `point` per unit irregularity at each axle:
/// -omega^2 L . (p / eta_j).
pub fn acceleration_per_axle(
    vehicle: &Vehicle,
    m: &Matrices,
    point: Point,
    omega_rad_per_s: f64,
) -> [C64; N_AXLES] {
    let x = displacement_response(m, omega_rad_per_s);
    let row = point.displacement_row(vehicle).map(|v| C64::new(v, 0.0));
    let w2 = omega_rad_per_s * omega_rad_per_s;
    std::array::from_fn(|j| -(row.transpose() * x.column(j))[0] * w2)
}

/// Distance of each axle ahead of the carbody centre, d = [a_c + a_b, a_c - a_b,
/// -(a_c - a_b), -(a_c + a_b)] \[m\]: axle j meets a track point d_j / V earlier than the
/// centre does. The time domain's offsets ([`crate::track::AxleOffsets::from_params`]),
/// so that both domains put the axles in the same places to the bit.
pub fn axle_offsets_m(vehicle: &Vehicle) -> [f64; N_AXLES] {
    crate::track::AxleOffsets::from_params(&vehicle.params).offsets_m()
}

/// Time by which each axle leads the carbody centre over the same track point at speed V,
/// tau_j = d_j / V \[s\] (the spec's tau).
pub fn axle_delays_s(vehicle: &Vehicle, speed_m_per_s: f64) -> [f64; N_AXLES] {
    axle_offsets_m(vehicle).map(|d| d / speed_m_per_s)
}

/// Acceleration at `point` per unit *track* irregularity of circular frequency omega at
/// speed V: sum_j H_j e^{i omega d_j / V} (the geometric filter of the axle spacing).
pub fn acceleration_response(
    vehicle: &Vehicle,
    m: &Matrices,
    point: Point,
    omega_rad_per_s: f64,
    speed_m_per_s: f64,
) -> C64 {
    let h = acceleration_per_axle(vehicle, m, point, omega_rad_per_s);
    axle_offsets_m(vehicle)
        .iter()
        .zip(h.iter())
        .map(|(d, h)| h * C64::from_polar(1.0, omega_rad_per_s * d / speed_m_per_s))
        .sum()
}
