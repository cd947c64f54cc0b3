//! Shared by the integration tests of both tiers: the independent frequency response,
//! the C ABI from the cdylib (`abi`), the README's figures and scratch directories. The
//! hosts tier (`hosts/tests/common`) adds the packaged FMU and the host tools.
#![allow(dead_code)]

#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
pub mod abi;
#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
pub mod abi3;
pub mod figures;

use nalgebra::{Complex, DMatrix, DVector};
use railride::filters::w_ab;
use railride::model::matrices::{N_AXLES, N_DOF};
use railride::sim::Output;
use railride::{Point, Vehicle, VehicleParams};
use std::path::{Path, PathBuf};

pub type C64 = Complex<f64>;
pub const ZETA: f64 = 0.15;
pub const SPEED_M_PER_S: f64 = 200.0 / 3.6;

pub fn vehicle() -> Vehicle {
    Vehicle::new(&VehicleParams::default()).unwrap()
}

/// Axle time leads tau_j of the spec (section 6): eta_j(t) = eta(V (t + tau_j)).
pub fn axle_leads_s(v: &Vehicle, speed_m_per_s: f64) -> [f64; N_AXLES] {
    let (ac, ab) = (v.params.half_pivot_spacing_m(), v.params.half_wheelbase_m());
    [ac + ab, ac - ab, -(ac - ab), -(ac + ab)].map(|d| d / speed_m_per_s)
}

/// Complex amplitude of every output (in `Output::all()` order) for the harmonic track
/// eta(t) = Re(e^{i w t}) under the axles, by solving (K - w^2 M + i w C) X = (R + i w P) E
/// directly: no state space, no matrix exponential.
pub fn frequency_response(v: &Vehicle, zeta_c: f64, omega: f64, leads: &[f64; 4]) -> Vec<C64> {
    let c_zc = v.params.secondary_damping_from_zeta(zeta_c);
    let m = v.matrices([c_zc, c_zc]);
    let iw = C64::new(0.0, omega);
    let dyn_m = DMatrix::<C64>::from_fn(N_DOF, N_DOF, |i, j| {
        C64::from(m.stiffness[(i, j)]) + iw * m.damping[(i, j)] - omega * omega * m.mass[(i, j)]
    });
    let rhs = DVector::<C64>::from_fn(N_DOF, |i, _| {
        (0..N_AXLES)
            .map(|j| {
                let e = C64::new(0.0, omega * leads[j]).exp();
                (C64::from(m.input_stiffness[(i, j)]) + iw * m.input_damping[(i, j)]) * e
            })
            .sum()
    });
    let x = dyn_m.lu().solve(&rhs).unwrap();
    let dot =
        |row: &nalgebra::SVector<f64, N_DOF>| -> C64 { (0..N_DOF).map(|k| x[k] * row[k]).sum() };
    let wab = w_ab().eval(iw);
    let above = [Point::B1, Point::B2];
    Output::all()
        .iter()
        .map(|o| match *o {
            Output::CarbodyAcceleration(p) => -omega * omega * dot(&p.displacement_row(v)),
            Output::WeightedAcceleration(p) => -omega * omega * dot(&p.displacement_row(v)) * wab,
            Output::Coordinate(k) => x[k],
            Output::Rate(k) => iw * x[k],
            Output::Stroke(i) => dot(&v.secondary_stroke(i)),
            Output::StrokeRate(i) => iw * dot(&v.secondary_stroke(i)),
            Output::CarbodyVelocity(i) => iw * dot(&above[i].displacement_row(v)),
        })
        .collect()
}

/// Amplitude of a sinusoid of known frequency in samples `y` at `t` (least squares on
/// cos, sin and a constant).
pub fn amplitude(t: &[f64], y: &[f64], omega: f64) -> f64 {
    let mut n = nalgebra::Matrix3::<f64>::zeros();
    let mut r = nalgebra::Vector3::<f64>::zeros();
    for (tk, yk) in t.iter().zip(y) {
        let phi = nalgebra::Vector3::new((omega * tk).cos(), (omega * tk).sin(), 1.0);
        n += phi * phi.transpose();
        r += phi * *yk;
    }
    let c = n.lu().solve(&r).unwrap();
    c[0].hypot(c[1])
}

/// The repository root, from either tier: the fast tier's manifest directory is the
/// root, the hosts tier's (`hosts/`) lies inside it.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .find(|d| d.join("hosts").join("Cargo.toml").is_file())
        .expect("the tests run inside the railride repository")
        .to_path_buf()
}

/// A fresh scratch directory for one test (unique per call: tests run in parallel).
pub fn scratch(name: &str) -> PathBuf {
    static COUNT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = COUNT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("railride-{name}-{}-{n}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A deterministic "recorded" irregularity profile along the track [m] at spacing
/// `ds_m`: a random walk through a two-pole smoother (xorshift noise), of mm size.
pub fn recorded_profile(n: usize) -> Vec<f64> {
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    let (mut a, mut b) = (0.0f64, 0.0f64);
    (0..n)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let w = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            a = 0.995 * a + 1e-4 * w;
            b = 0.9 * b + 0.1 * a;
            b
        })
        .collect()
}

/// Linear interpolation of `profile` (spacing `ds_m`, starting at s = 0) at `s_m`.
pub fn interpolate(profile: &[f64], ds_m: f64, s_m: f64) -> f64 {
    let x = (s_m / ds_m).clamp(0.0, (profile.len() - 2) as f64);
    let i = x.floor() as usize;
    let f = x - i as f64;
    profile[i] * (1.0 - f) + profile[i + 1] * f
}
