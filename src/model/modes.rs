//! Modal analysis: natural frequencies, damping ratios and the dominant motion of each
//! mode of the damped vehicle.

use nalgebra::{Complex, SMatrix, SVector};

use crate::model::matrices::{Matrices, N_DOF, Vehicle, dof};
use crate::model::state_space::N_STATES;

/// The motion that carries most of a mode's kinetic energy.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Motion {
    /// Carbody bounce.
    CarbodyBounce,
    /// Carbody pitch.
    CarbodyPitch,
    /// Carbody first vertical bending.
    CarbodyBending,
    /// Bounce of one bogie (0: front, 1: rear).
    BogieBounce(usize),
    /// Pitch of one bogie.
    BogiePitch(usize),
    /// Bounce of both bogies, equal share; `in_phase` tells the relative sign.
    BogiesBounce {
        /// Both bogies move the same way.
        in_phase: bool,
    },
    /// Pitch of both bogies, equal share.
    BogiesPitch {
        /// Both bogies pitch the same way.
        in_phase: bool,
    },
}

impl std::fmt::Display for Motion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let phase = |p: bool| if p { "in phase" } else { "anti-phase" };
        match self {
            Motion::CarbodyBounce => write!(f, "carbody bounce"),
            Motion::CarbodyPitch => write!(f, "carbody pitch"),
            Motion::CarbodyBending => write!(f, "carbody bending"),
            Motion::BogieBounce(i) => write!(f, "bogie {} bounce", i + 1),
            Motion::BogiePitch(i) => write!(f, "bogie {} pitch", i + 1),
            Motion::BogiesBounce { in_phase } => {
                write!(f, "bogie 1/2 bounce ({})", phase(*in_phase))
            }
            Motion::BogiesPitch { in_phase } => write!(f, "bogie 1/2 pitch ({})", phase(*in_phase)),
        }
    }
}

/// One mode of the damped system.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// Undamped natural frequency |lambda| / 2 pi \[Hz\].
    pub frequency_hz: f64,
    /// Damping ratio -Re(lambda) / |lambda|.
    pub damping_ratio: f64,
    /// Dominant motion.
    pub motion: Motion,
    /// Share of the mode's kinetic energy per coordinate (sums to 1).
    pub energy_share: [f64; N_DOF],
    /// The eigenvalue with non-negative imaginary part [1/s].
    pub eigenvalue: Complex<f64>,
}

/// Share of the energy above which two bogies count as moving together: in a coach
/// symmetric about its middle the two bogies' modes are degenerate and split exactly
/// into in-phase and anti-phase pairs.
const SHARED_SHARE: f64 = 0.25;

fn classify(shape: &SVector<Complex<f64>, N_DOF>, share: &[f64; N_DOF]) -> Motion {
    let (best, _) =
        share.iter().enumerate().fold(
            (0, -1.0),
            |(bi, bv), (i, &v)| if v > bv { (i, v) } else { (bi, bv) },
        );
    let pair = |k0: usize, k1: usize| {
        let both = share[k0] >= SHARED_SHARE && share[k1] >= SHARED_SHARE;
        let in_phase = (shape[k0] * shape[k1].conj()).re > 0.0;
        (both, in_phase)
    };
    match best {
        dof::Z_C => Motion::CarbodyBounce,
        dof::TH_C => Motion::CarbodyPitch,
        dof::T_C => Motion::CarbodyBending,
        k if k == dof::z_b(0) || k == dof::z_b(1) => match pair(dof::z_b(0), dof::z_b(1)) {
            (true, in_phase) => Motion::BogiesBounce { in_phase },
            _ => Motion::BogieBounce(if k == dof::z_b(0) { 0 } else { 1 }),
        },
        k => match pair(dof::th_b(0), dof::th_b(1)) {
            (true, in_phase) => Motion::BogiesPitch { in_phase },
            _ => Motion::BogiePitch(if k == dof::th_b(0) { 0 } else { 1 }),
        },
    }
}

/// Mode shape for eigenvalue `lambda`: the null vector of lambda^2 M + lambda C + K,
/// taken as the right singular vector of its smallest singular value.
fn shape_for(m: &Matrices, lambda: Complex<f64>) -> SVector<Complex<f64>, N_DOF> {
    let z = m.mass.map(|v| Complex::new(v, 0.0)) * (lambda * lambda)
        + m.damping.map(|v| Complex::new(v, 0.0)) * lambda
        + m.stiffness.map(|v| Complex::new(v, 0.0));
    let svd = z.svd(false, true);
    let v_t = svd.v_t.expect("requested");
    let (imin, _) =
        svd.singular_values
            .iter()
            .enumerate()
            .fold(
                (0, f64::INFINITY),
                |(bi, bv), (i, &s)| if s < bv { (i, s) } else { (bi, bv) },
            );
    v_t.row(imin).transpose().map(|c| c.conj())
}

/// [[0, I], [-M^-1/2 K M^-1/2, -M^-1/2 C M^-1/2]]: the same eigenvalues as the
/// first-order form of [`crate::model::state_space`], but with entries of the size of
/// omega^2 instead of spanning 1/m_c to k_mc, so the eigenvalues come out accurate to
/// round-off instead of to about 1e-6.
fn mass_normalised_state_matrix(m: &Matrices) -> SMatrix<f64, N_STATES, N_STATES> {
    let s = m.mass.diagonal().map(|v| 1.0 / v.sqrt());
    let scale = |a: &SMatrix<f64, N_DOF, N_DOF>| {
        SMatrix::<f64, N_DOF, N_DOF>::from_fn(|i, j| s[i] * a[(i, j)] * s[j])
    };
    let mut a = SMatrix::<f64, N_STATES, N_STATES>::zeros();
    a.fixed_view_mut::<N_DOF, N_DOF>(0, N_DOF)
        .fill_with_identity();
    a.fixed_view_mut::<N_DOF, N_DOF>(N_DOF, 0)
        .copy_from(&(-scale(&m.stiffness)));
    a.fixed_view_mut::<N_DOF, N_DOF>(N_DOF, N_DOF)
        .copy_from(&(-scale(&m.damping)));
    a
}

/// All 7 modes of the vehicle with the given matrices, by increasing frequency.
///
/// Oscillatory modes come as complex-conjugate eigenvalue pairs of the first-order
/// system; an overdamped mode appears as two real eigenvalues with the same dominant
/// motion, and is reported with omega_n = sqrt(l1 l2), zeta = -(l1 + l2) / (2 omega_n).
pub fn modes(_vehicle: &Vehicle, matrices: &Matrices) -> Vec<Mode> {
    let eig = mass_normalised_state_matrix(matrices).complex_eigenvalues();
    let mut modes = Vec::with_capacity(N_DOF);
    let mut real_roots: Vec<(f64, Motion, [f64; N_DOF])> = Vec::new();
    let describe = |lambda: Complex<f64>| {
        let shape = shape_for(matrices, lambda);
        let energies: Vec<f64> = (0..N_DOF)
            .map(|k| shape[k].norm_sqr() * matrices.mass[(k, k)])
            .collect();
        let total: f64 = energies.iter().sum();
        let share: [f64; N_DOF] = std::array::from_fn(|k| energies[k] / total);
        (classify(&shape, &share), share)
    };
    for lambda in eig.iter() {
        let scale = lambda.norm().max(1.0);
        if lambda.im > 1e-9 * scale {
            let (motion, energy_share) = describe(*lambda);
            modes.push(Mode {
                frequency_hz: lambda.norm() / (2.0 * std::f64::consts::PI),
                damping_ratio: -lambda.re / lambda.norm(),
                motion,
                energy_share,
                eigenvalue: *lambda,
            });
        } else if lambda.im.abs() <= 1e-9 * scale {
            let (motion, share) = describe(Complex::new(lambda.re, 0.0));
            real_roots.push((lambda.re, motion, share));
        }
    }
    while let Some((l1, motion, share)) = real_roots.pop() {
        let partner = real_roots.iter().position(|r| r.1 == motion).unwrap_or(0);
        if real_roots.is_empty() {
            break;
        }
        let (l2, _, _) = real_roots.remove(partner);
        let wn = (l1 * l2).sqrt();
        modes.push(Mode {
            frequency_hz: wn / (2.0 * std::f64::consts::PI),
            damping_ratio: -(l1 + l2) / (2.0 * wn),
            motion,
            energy_share: share,
            eigenvalue: Complex::new(l1.max(l2), 0.0),
        });
    }
    modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    modes
}
