//! Filters, track spectrum, frequency responses and the comfort integral, each against
//! an independent route: the spec's formulas typed in again, closed-form integrals, a
//! time integration, a plain dense quadrature, finer grids.
// Index loops mirror the formulas (sums over axles j and points p) in these tests.
#![allow(clippy::needless_range_loop)]

use std::f64::consts::PI;

use nalgebra::{Complex, SVector};
use railride::comfort::{ComfortModel, FrequencyGrid, Weighting, n_mv_from_sigma};
use railride::filters::{C64, w_a, w_ab, w_b};
use railride::frf::{acceleration_per_axle, acceleration_response, axle_delays_s, axle_offsets_m};
use railride::model::matrices::N_DOF;
use railride::ride::en12299::NORMAL_QUANTILE_95 as PHI_INV_095;
use railride::track::psd::{A_HIGH_QUALITY, A_LOW_QUALITY};
use railride::track::{TrackQuality, TrackSpectrum};
use railride::{Point, Vehicle, VehicleParams};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn vehicle() -> Vehicle {
    Vehicle::new(&VehicleParams::default()).unwrap()
}

// ---------- filters ----------

/// The spec's section 7, typed in as printed.
fn spec_filters(f: f64) -> (C64, C64) {
    let s = C64::new(0.0, 2.0 * PI * f);
    let tp = 2.0 * PI;
    let (f1, f2, q1) = (0.4, 100.0, 0.71);
    let (f3, f4, q2, f5, q3, f6, q4, k) = (16.0, 16.0, 0.63, 2.5, 0.8, 4.0, 0.8, 0.4);
    let ha = s * s * (tp * f2).powi(2)
        / ((s * s + tp * f1 / q1 * s + (tp * f1).powi(2))
            * (s * s + tp * f2 / q1 * s + (tp * f2).powi(2)));
    let hb =
        (s + tp * f3) * (s * s + tp * f5 / q3 * s + (tp * f5).powi(2)) * tp * k * f4 * f4 * f6 * f6
            / ((s * s + tp * f4 / q2 * s + (tp * f4).powi(2))
                * (s * s + tp * f6 / q4 * s + (tp * f6).powi(2))
                * f3
                * f5
                * f5);
    (ha, hb)
}

#[test]
fn filters_match_the_spec_formulas() {
    let (a, b, ab) = (w_a(), w_b(), w_ab());
    for i in 0..200 {
        let f = 0.01 * 1.06f64.powi(i);
        let s = C64::new(0.0, 2.0 * PI * f);
        let (ha, hb) = spec_filters(f);
        assert!(
            (a.eval(s) - ha).norm() < 1e-12 * ha.norm().max(1e-30),
            "W_a at {f} Hz"
        );
        assert!((b.eval(s) - hb).norm() < 1e-12 * hb.norm(), "W_b at {f} Hz");
        assert!((ab.eval(s) - ha * hb).norm() < 1e-12 * (ha * hb).norm().max(1e-30));
        assert!(rel(ab.gain_squared(2.0 * PI * f), (ha * hb).norm_sqr()) < 1e-11);
    }
    // landmarks: W_b's low-frequency gain is K; W_a is -3 dB (gain Q1) at its corners
    assert!(rel(b.eval(C64::new(0.0, 1e-6)).norm(), 0.4) < 1e-6);
    let corner = |f: f64| a.eval(C64::new(0.0, 2.0 * PI * f)).norm();
    assert!((corner(0.4) - 0.71).abs() < 0.01 && (corner(100.0) - 0.71).abs() < 0.01);
}

#[test]
fn state_space_realisations_match_the_transfer_functions() {
    for tf in [w_a(), w_b(), w_ab()] {
        let ss = tf.state_space();
        assert_eq!(ss.order(), 2 * tf.sections.len());
        assert!(
            ss.a.complex_eigenvalues().iter().all(|l| l.re < 0.0),
            "stable"
        );
        for i in 0..60 {
            let s = C64::new(0.0, 2.0 * PI * 0.05 * 1.15f64.powi(i));
            let (h1, h2) = (tf.eval(s), ss.eval(s));
            assert!(
                (h1 - h2).norm() < 1e-10 * h1.norm().max(1e-12),
                "{s}: {h1} vs {h2}"
            );
        }
    }
}

// ---------- track ----------

#[test]
fn track_variance_integral_matches_its_closed_form_at_every_speed() {
    let spec = TrackSpectrum::ore_b176(TrackQuality::Low);
    let closed = spec.variance_m2();
    // (1/pi) int_0^inf G domega by substitution omega = c tan(t), trapezoid in t
    for speed in [10.0, 55.0, 83.3] {
        let c = speed * (spec.omega_r_rad_per_m * spec.omega_c_rad_per_m).sqrt();
        let n = 400_000;
        let h = 0.5 * PI / n as f64;
        // trapezoid: the end t = pi/2 contributes zero, t = 0 half its value
        let sum: f64 = (0..n)
            .map(|i| {
                let t = i as f64 * h;
                let w = c * t.tan();
                let end = if i == 0 { 0.5 } else { 1.0 };
                end * spec.temporal(w, speed) * c / t.cos().powi(2)
            })
            .sum::<f64>()
            * h;
        assert!(
            rel(sum / PI, closed) < 1e-9,
            "V = {speed}: {} vs {closed}",
            sum / PI
        );
    }
    // spec form of G(omega)
    let (v, w): (f64, f64) = (50.0, 3.0);
    let (wc, wr): (f64, f64) = (0.8246, 0.0206);
    let g = A_LOW_QUALITY * wc * wc * v.powi(3)
        / ((w * w + (v * wc).powi(2)) * (w * w + (v * wr).powi(2)));
    assert!(rel(spec.temporal(w, v), g) < 1e-14);
    assert_eq!(
        "high".parse::<TrackQuality>().unwrap().roughness_rad_m(),
        A_HIGH_QUALITY
    );
    assert_eq!(
        "2e-7".parse::<TrackQuality>().unwrap(),
        TrackQuality::Custom(2e-7)
    );
    assert!("-1".parse::<TrackQuality>().is_err() && "bumpy".parse::<TrackQuality>().is_err());
}

#[test]
fn phi_inverse_is_the_95_percent_quantile() {
    // Phi(x) = 1/2 + int_0^x pdf, Simpson
    let n = 20_000;
    let h = PHI_INV_095 / n as f64;
    let pdf = |x: f64| (-0.5 * x * x).exp() / (2.0 * PI).sqrt();
    let integral: f64 = (0..=n)
        .map(|i| {
            let w = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w * pdf(i as f64 * h)
        })
        .sum::<f64>()
        * h
        / 3.0;
    assert!((0.5 + integral - 0.95).abs() < 1e-12);
}

// ---------- frequency response ----------

/// The steady-state amplitude of a separately integrated harmonic response (classical
/// RK4 on the second-order equations with eta and eta' given analytically) equals the
/// frequency response.
#[test]
fn frequency_response_matches_time_integration() {
    let v = vehicle();
    let m = v.matrices_for_zeta(0.15);
    let m_inv = m.mass.try_inverse().unwrap();
    for (axle, f_hz) in [(0, 1.0), (2, 3.0), (1, 8.0)] {
        let w = 2.0 * PI * f_hz;
        let rhs = |t: f64, p: &SVector<f64, N_DOF>, pd: &SVector<f64, N_DOF>| {
            let (eta, etad) = ((w * t).cos(), -w * (w * t).sin());
            let force = m.input_stiffness.column(axle) * eta + m.input_damping.column(axle) * etad;
            m_inv * (force - m.damping * pd - m.stiffness * p)
        };
        let (mut p, mut pd) = (
            SVector::<f64, N_DOF>::zeros(),
            SVector::<f64, N_DOF>::zeros(),
        );
        let dt = 2e-4;
        let settle = 40.0;
        let steps = ((settle + 5.0 / f_hz) / dt).round() as usize;
        let (mut proj_c, mut proj_s, mut count) = ([0.0; 3], [0.0; 3], 0.0);
        let rows = Point::ALL.map(|pt| pt.displacement_row(&v));
        for i in 0..steps {
            let t = i as f64 * dt;
            if t >= settle {
                let acc = rhs(t, &p, &pd);
                for k in 0..3 {
                    let a = rows[k].dot(&acc);
                    proj_c[k] += a * (w * t).cos();
                    proj_s[k] += a * (w * t).sin();
                }
                count += 1.0;
            }
            let k1v = rhs(t, &p, &pd);
            let k1x = pd;
            let k2v = rhs(t + dt / 2.0, &(p + k1x * dt / 2.0), &(pd + k1v * dt / 2.0));
            let k2x = pd + k1v * dt / 2.0;
            let k3v = rhs(t + dt / 2.0, &(p + k2x * dt / 2.0), &(pd + k2v * dt / 2.0));
            let k3x = pd + k2v * dt / 2.0;
            let k4v = rhs(t + dt, &(p + k3x * dt), &(pd + k3v * dt));
            let k4x = pd + k3v * dt;
            p += (k1x + 2.0 * k2x + 2.0 * k3x + k4x) * dt / 6.0;
            pd += (k1v + 2.0 * k2v + 2.0 * k3v + k4v) * dt / 6.0;
        }
        for (k, point) in Point::ALL.into_iter().enumerate() {
            // a(t) = Re(H e^{iwt}) = Re H cos - Im H sin
            let measured = Complex::new(2.0 * proj_c[k] / count, -2.0 * proj_s[k] / count);
            let h = acceleration_per_axle(&v, &m, point, w)[axle];
            assert!(
                (measured - h).norm() < 2e-4 * h.norm(),
                "{point} axle {axle} {f_hz} Hz: {measured} vs {h}"
            );
        }
    }
}

/// The coach's mirror symmetry: the front point answers the leading axle as the rear
/// point answers the last one.
#[test]
fn responses_are_mirror_symmetric() {
    let v = vehicle();
    let m = v.matrices_for_zeta(0.1);
    for w in [3.0, 12.0, 50.0] {
        let (b1, b2, c) = (
            acceleration_per_axle(&v, &m, Point::B1, w),
            acceleration_per_axle(&v, &m, Point::B2, w),
            acceleration_per_axle(&v, &m, Point::C, w),
        );
        for j in 0..4 {
            assert!((b1[j] - b2[3 - j]).norm() < 1e-10 * b1[j].norm());
            assert!((c[j] - c[3 - j]).norm() < 1e-10 * c[j].norm());
        }
    }
    let d = axle_offsets_m(&v);
    for (d, e) in d
        .iter()
        .zip([9.5 + 1.28, 9.5 - 1.28, -(9.5 - 1.28), -(9.5 + 1.28)])
    {
        assert!((d - e).abs() < 1e-12);
    }
    // tau = [a_c + a_b, a_c - a_b, -(a_c - a_b), -(a_c + a_b)] / V
    let tau = axle_delays_s(&v, 50.0);
    assert!((tau[0] - 10.78 / 50.0).abs() < 1e-14 && (tau[2] + 8.22 / 50.0).abs() < 1e-14);
}

// ---------- comfort integral ----------

#[test]
fn rank_two_update_equals_direct_solves() {
    let v = vehicle();
    let cm = ComfortModel::standard(&v);
    let wab = w_ab();
    for zeta in [0.0, 0.05, 0.2, 0.4, 1.0] {
        let m = v.matrices_for_zeta(zeta);
        let r = cm.axle_responses(zeta, Weighting::Wab);
        let raw = cm.axle_responses(zeta, Weighting::None);
        for n in (0..cm.grid().len()).step_by(37) {
            let w = cm.grid().nodes[n];
            for (p, point) in Point::ALL.into_iter().enumerate() {
                let direct = acceleration_per_axle(&v, &m, point, w);
                let filter = wab.eval(C64::new(0.0, w));
                for j in 0..4 {
                    assert!((raw.h[n][p][j] - direct[j]).norm() < 1e-9 * direct[j].norm());
                    assert!(
                        (r.h[n][p][j] - direct[j] * filter).norm()
                            < 1e-9 * (direct[j] * filter).norm()
                    );
                }
            }
        }
    }
}

/// sigma_w by a plain dense trapezoid over direct solves and the filter, sharing no code
/// with the integrator but the matrices and the spec's formulas.
fn dense_sigma(v: &Vehicle, speed: f64, zeta: f64, point: Point, weighted: bool) -> f64 {
    let m = v.matrices_for_zeta(zeta);
    let spec = TrackSpectrum::ore_b176(TrackQuality::Low);
    let (w_max, n) = (2.0 * PI * 150.0, 120_000);
    let h = w_max / n as f64;
    let sum: f64 = (1..=n)
        .map(|i| {
            let w = i as f64 * h;
            let (ha, hb) = spec_filters(w / (2.0 * PI));
            let weight = if weighted { (ha * hb).norm_sqr() } else { 1.0 };
            let end = if i == n { 0.5 } else { 1.0 };
            end * spec.temporal(w, speed)
                * acceleration_response(v, &m, point, w, speed).norm_sqr()
                * weight
        })
        .sum::<f64>()
        * h;
    (sum / PI).sqrt()
}

#[test]
fn comfort_integral_matches_a_dense_quadrature() {
    let v = vehicle();
    let cm = ComfortModel::standard(&v);
    let spec = TrackSpectrum::ore_b176(TrackQuality::Low);
    for (speed_kmh, zeta) in [(60.0, 0.05), (200.0, 0.15), (300.0, 0.4)] {
        let speed = speed_kmh / 3.6;
        let weighted = cm.sigmas(speed, zeta, &spec, Weighting::Wab);
        let raw = cm.sigmas(speed, zeta, &spec, Weighting::None);
        let n_mv = cm.n_mv(speed, zeta, &spec);
        for (k, point) in Point::ALL.into_iter().enumerate() {
            let d = dense_sigma(&v, speed, zeta, point, true);
            assert!(
                rel(weighted[k], d) < 1e-4,
                "{speed_kmh} {zeta} {point}: {} vs {d}",
                weighted[k]
            );
            assert!(rel(n_mv[k], 6.0 * 1.6449 * d) < 1e-4);
            let d_raw = dense_sigma(&v, speed, zeta, point, false);
            assert!(
                rel(raw[k], d_raw) < 2e-4,
                "raw {speed_kmh} {zeta} {point}: {} vs {d_raw}",
                raw[k]
            );
        }
    }
}

fn study_grid() -> (Vec<f64>, Vec<f64>) {
    let speeds = (0..=250).map(|i| (50.0 + i as f64) / 3.6).collect();
    let zetas = (0..=35).map(|i| 0.05 + 0.01 * i as f64).collect();
    (speeds, zetas)
}

#[test]
fn quadrature_is_converged_on_the_whole_study_grid() {
    let v = vehicle();
    let spec = TrackSpectrum::ore_b176(TrackQuality::Low);
    let (speeds, zetas) = study_grid();
    let grid = FrequencyGrid::standard();
    let base = ComfortModel::new(&v, grid.clone()).sweep_variances(&speeds, &zetas, &spec);
    let denser = ComfortModel::new(&v, grid.refined(4)).sweep_variances(&speeds, &zetas, &spec);
    let wider = ComfortModel::new(&v, grid.extended(2.0 * PI * 300.0, 16.0))
        .sweep_variances(&speeds, &zetas, &spec);
    let mut worst: (f64, f64) = (0.0, 0.0);
    for i in 0..speeds.len() {
        for z in 0..zetas.len() {
            for p in 0..3 {
                let s = base[i][z][p].sqrt();
                worst.0 = worst.0.max(rel(s, denser[i][z][p].sqrt()));
                worst.1 = worst.1.max(rel(s, wider[i][z][p].sqrt()));
            }
        }
    }
    assert!(worst.0 < 1e-4, "against a 4x denser grid: {}", worst.0);
    assert!(
        worst.1 < 1e-5,
        "against an upper limit of 300 Hz: {}",
        worst.1
    );
}

#[test]
fn sweep_matches_point_by_point_evaluation() {
    let v = vehicle();
    let cm = ComfortModel::standard(&v);
    let spec = TrackSpectrum::ore_b176(TrackQuality::High);
    let speeds = [50.0 / 3.6, 133.0 / 3.6, 300.0 / 3.6];
    let zetas = [0.05, 0.17, 0.4];
    let sweep = cm.sweep_variances(&speeds, &zetas, &spec);
    for (i, &speed) in speeds.iter().enumerate() {
        let slice = cm.at_speed(speed, &spec);
        for (z, &zeta) in zetas.iter().enumerate() {
            let direct = cm.n_mv(speed, zeta, &spec);
            for (p, point) in Point::ALL.into_iter().enumerate() {
                assert!(rel(n_mv_from_sigma(sweep[i][z][p].sqrt()), direct[p]) < 1e-10);
                assert!(rel(slice.n_mv(zeta, point), direct[p]) < 1e-10);
            }
        }
    }
}

#[test]
fn comfort_index_scales_with_the_square_root_of_roughness() {
    let v = vehicle();
    let cm = ComfortModel::standard(&v);
    let low = cm.n_mv(55.0, 0.2, &TrackSpectrum::ore_b176(TrackQuality::Low));
    let high = cm.n_mv(55.0, 0.2, &TrackSpectrum::ore_b176(TrackQuality::High));
    let custom = cm.n_mv(
        55.0,
        0.2,
        &TrackSpectrum::ore_b176(TrackQuality::Custom(4.0 * A_LOW_QUALITY)),
    );
    for p in 0..3 {
        assert!(rel(high[p] / low[p], (A_HIGH_QUALITY / A_LOW_QUALITY).sqrt()) < 1e-12);
        assert!(rel(custom[p] / low[p], 2.0) < 1e-12);
    }
}

#[test]
fn acceleration_psd_integrates_to_the_variance() {
    let v = vehicle();
    let cm = ComfortModel::standard(&v);
    let spec = TrackSpectrum::ore_b176(TrackQuality::Low);
    let grid = cm.grid();
    let psd = cm.acceleration_psd(40.0, 0.15, &spec, Point::B1, Weighting::Wab, &grid.nodes);
    let var: f64 = psd
        .iter()
        .zip(&grid.weights)
        .map(|(s, w)| s * w)
        .sum::<f64>()
        / PI;
    let sigma = cm.sigmas(40.0, 0.15, &spec, Weighting::Wab)[1];
    assert!(rel(var.sqrt(), sigma) < 1e-10);
}

/// The statistical tolerance of a time-domain rms: checked on the formula's own
/// ingredients against an Ornstein-Uhlenbeck process (R = s^2 e^{-a |tau|}, PSD in the
/// spec's convention 2 a s^2 / (a^2 + w^2)), for which int R^2 = s^4 / a in closed form,
/// and for the coach at 200 km/h, where 5 minutes give "a few percent".
#[test]
fn rms_tolerance_of_a_finite_record() {
    let (a, s2) = (3.0_f64, 2.0_f64);
    let grid = FrequencyGrid::standard().extended(2.0 * PI * 20_000.0, 200.0);
    let psd: Vec<f64> = grid
        .nodes
        .iter()
        .map(|w| 2.0 * a * s2 / (a * a + w * w))
        .collect();
    let var: f64 = psd
        .iter()
        .zip(&grid.weights)
        .map(|(p, w)| p * w)
        .sum::<f64>()
        / PI;
    let int_r2: f64 = psd
        .iter()
        .zip(&grid.weights)
        .map(|(p, w)| p * p * w)
        .sum::<f64>()
        / PI;
    assert!(rel(var, s2) < 1e-3 && rel(int_r2, s2 * s2 / a) < 1e-6);
    let v = vehicle();
    let cm = ComfortModel::standard(&v);
    let spec = TrackSpectrum::ore_b176(TrackQuality::Low);
    for point in Point::ALL {
        let r = cm.rms_relative_std(200.0 / 3.6, 0.15, &spec, point, Weighting::Wab, 300.0);
        assert!(r > 0.002 && r < 0.05, "{point}: {r}");
        // four times the record, half the scatter
        let r4 = cm.rms_relative_std(200.0 / 3.6, 0.15, &spec, point, Weighting::Wab, 1200.0);
        assert!(rel(r4, r / 2.0) < 1e-12);
    }
}
