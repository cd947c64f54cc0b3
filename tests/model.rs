//! The model core against independent computations: closed forms, limits, symmetry,
//! finite differences. No expected value here was printed by the code under test.
// Index loops mirror the formulas (sums over axles j and points p) in these tests.
#![allow(clippy::needless_range_loop)]

use nalgebra::{Complex, SMatrix};
use railride::model::bending::{BendingMode, free_free_root};
use railride::model::matrices::{N_DOF, dof};
use railride::model::modes::{Motion, modes};
use railride::model::state_space::{FirstOrder, InputVector};
use railride::{Error, Vehicle, VehicleParams};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

// ---------- parameters ----------

#[test]
fn defaults_are_the_spec_table_and_validate() {
    let p = VehicleParams::default();
    p.validate().unwrap();
    assert_eq!(p.carbody_mass_kg, 34.0e3);
    assert_eq!(p.half_pivot_spacing_m(), 9.5);
    assert_eq!(p.half_wheelbase_m(), 1.28);
    // zeta_c = 4 c / (2 sqrt(4 k m))
    let c = p.secondary_damping_from_zeta(0.15);
    let zeta =
        4.0 * c / (2.0 * (4.0 * p.secondary_vertical_stiffness_n_per_m * p.carbody_mass_kg).sqrt());
    assert!(rel(zeta, 0.15) < 1e-14);
    assert!(rel(p.zeta_from_secondary_damping(c), 0.15) < 1e-14);
}

#[test]
fn json_round_trip_and_partial_files() {
    let p = VehicleParams {
        bogie_mass_kg: 2900.0,
        ..Default::default()
    };
    let back = VehicleParams::from_json(&p.to_json()).unwrap();
    assert_eq!(back, p);
    let partial = VehicleParams::from_json(r#"{ "bogie_mass_kg": 2900.0 }"#).unwrap();
    assert_eq!(partial, p);
}

fn rejected(json: &str) -> String {
    VehicleParams::from_json(json).unwrap_err().to_string()
}

#[test]
fn bad_parameter_files_name_the_problem() {
    let msg = rejected(r#"{ "carbody_mass_kg": -1.0 }"#);
    assert!(
        msg.contains("carbody_mass_kg") && msg.contains("-1") && msg.contains("(0, inf)"),
        "{msg}"
    );
    let msg = rejected(r#"{ "primary_vertical_damping_n_s_per_m": -5.0 }"#);
    assert!(
        msg.contains("primary_vertical_damping_n_s_per_m") && msg.contains("[0, inf)"),
        "{msg}"
    );
    let msg = rejected(r#"{ "carbody_mas_kg": 1.0 }"#);
    assert!(msg.contains("unknown parameter `carbody_mas_kg`"), "{msg}");
    let msg = rejected(r#"{ "front_support_m": 30.0 }"#);
    assert!(
        msg.contains("front_support_m") && msg.contains("inside the carbody"),
        "{msg}"
    );
    let msg = rejected(r#"{ "rear_support_m": 22.0 }"#);
    assert!(
        msg.contains("rear_support_m") && msg.contains("symmetric"),
        "{msg}"
    );
    let msg = rejected(r#"{ "bogie_pivot_spacing_m": 18.0 }"#);
    assert!(msg.contains("bogie_pivot_spacing_m"), "{msg}");
    let msg = rejected(r#"{ "bogie_wheelbase_m": 25.0 }"#);
    assert!(msg.contains("bogie_wheelbase_m"), "{msg}");
    assert!(rejected("[1, 2]").contains("JSON object"));
    assert!(rejected("{ not json").contains("parameter file"));
    // zero damping is physical, zero mass is not
    VehicleParams::from_json(r#"{ "secondary_rotational_damping_n_m_s_per_rad": 0.0 }"#).unwrap();
    assert!(
        rejected(r#"{ "bogie_pitch_inertia_kg_m2": 0.0 }"#).contains("bogie_pitch_inertia_kg_m2")
    );
}

#[test]
fn non_finite_values_are_rejected_by_validation() {
    for name in [
        "carbody_mass_kg",
        "link_height_m",
        "secondary_longitudinal_damping_n_s_per_m",
    ] {
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut p = VehicleParams::default();
            *p.value_mut(name).unwrap() = bad;
            match p.validate() {
                Err(Error::OutOfRange { name: n, .. }) => assert_eq!(n, name),
                other => panic!("{name} = {bad}: {other:?}"),
            }
        }
    }
    // every named value is reachable by name
    let p = VehicleParams::default();
    let mut q = p.clone();
    for (name, v) in p.named_values() {
        assert_eq!(*q.value_mut(name).unwrap(), v);
    }
}

// ---------- bending mode ----------

#[test]
fn frequency_equation_root() {
    let x = free_free_root();
    assert!((x.cos() * x.cosh() - 1.0).abs() < 1e-12);
    assert!((x - 4.7300).abs() < 1e-4);
}

#[test]
fn mode_shape_satisfies_beam_equation_and_free_ends() {
    let p = VehicleParams::default();
    let m = BendingMode::new(&p);
    let b = m.wavenumber_per_m;
    let l = p.carbody_length_m;
    let scale = m.shape(0.0).abs();
    // analytic derivatives against central differences of the function below them
    let h = 1e-4;
    for i in 0..=20 {
        let x = l * i as f64 / 20.0;
        let fd = |f: &dyn Fn(f64) -> f64| (f(x + h) - f(x - h)) / (2.0 * h);
        assert!((fd(&|x| m.shape(x)) - m.slope(x)).abs() < 1e-7 * b * scale);
        assert!((fd(&|x| m.slope(x)) - m.curvature(x)).abs() < 1e-7 * b * b * scale);
        assert!((fd(&|x| m.curvature(x)) - m.third_derivative(x)).abs() < 1e-7 * b.powi(3) * scale);
        // EI X'''' = omega^2 rho X  <=>  X'''' = b^4 X
        let fourth = fd(&|x| m.third_derivative(x));
        assert!(
            (fourth - b.powi(4) * m.shape(x)).abs() < 1e-6 * b.powi(4) * scale,
            "x = {x}"
        );
    }
    // free ends: no moment (X'') and no shear (X''')
    for x in [0.0, l] {
        assert!(m.curvature(x).abs() < 1e-10 * b * b * scale);
        assert!(m.third_derivative(x).abs() < 1e-10 * b.powi(3) * scale);
    }
    // symmetric mode: X(L - x) = X(x); the spec's eps and lambda
    for i in 0..=10 {
        let x = l * i as f64 / 10.0;
        assert!((m.shape(l - x) - m.shape(x)).abs() < 1e-10 * scale);
    }
    assert!((m.shape(p.rear_support_m) - m.eps).abs() < 1e-12);
    assert!((m.slope(p.rear_support_m) + m.lambda_per_m).abs() < 1e-12);
    assert_eq!(m.centre, m.shape(l / 2.0));
}

#[test]
fn mode_is_orthogonal_to_rigid_motions() {
    // Simpson's rule, independent of the library's Gauss-Legendre
    let p = VehicleParams::default();
    let m = BendingMode::new(&p);
    let l = p.carbody_length_m;
    let n = 2000;
    let simpson = |f: &dyn Fn(f64) -> f64| {
        let h = l / n as f64;
        (0..=n)
            .map(|i| {
                let w = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                w * f(i as f64 * h)
            })
            .sum::<f64>()
            * h
            / 3.0
    };
    let norm = simpson(&|x| m.shape(x).powi(2));
    assert!(simpson(&|x| m.shape(x)).abs() < 1e-9 * norm);
    assert!(simpson(&|x| (l / 2.0 - x) * m.shape(x)).abs() < 1e-9 * norm * l);
    // modal mass and stiffness from the shape, within 0.2 % of the table
    let rho = p.carbody_mass_kg / l;
    let m_mc = rho * norm;
    let k_mc = p.carbody_bending_stiffness_n_m2 * simpson(&|x| m.curvature(x).powi(2));
    assert!(rel(m_mc, p.bending_modal_mass_kg) < 2e-3, "{m_mc}");
    assert!(
        rel(k_mc, p.bending_modal_stiffness_n_per_m) < 2e-3,
        "{k_mc}"
    );
    assert!(rel(m.derived_modal_mass_kg(&p), m_mc) < 1e-9);
    assert!(rel(m.derived_modal_stiffness_n_per_m(&p), k_mc) < 1e-9);
    // k / m of the shape is the free beam's frequency squared
    let w = m.free_beam_frequency_rad_per_s(&p);
    assert!(rel(k_mc / m_mc, w * w) < 1e-9);
    let derived = p.with_derived_bending_mode().unwrap();
    assert_eq!(derived.bending_modal_mass_kg, m.derived_modal_mass_kg(&p));
}

// ---------- matrices ----------

fn is_symmetric(m: &SMatrix<f64, N_DOF, N_DOF>) -> bool {
    let scale = m.amax();
    (m - m.transpose()).amax() <= 1e-12 * scale
}

#[test]
fn structural_matrices_are_symmetric_and_definite() {
    let v = Vehicle::new(&VehicleParams::default()).unwrap();
    for zeta in [0.0, 0.05, 0.15, 0.4] {
        let m = v.matrices_for_zeta(zeta);
        assert!(is_symmetric(&m.mass) && is_symmetric(&m.damping) && is_symmetric(&m.stiffness));
        assert!(m.stiffness.cholesky().is_some(), "K positive definite");
        let eig = m.damping.symmetric_eigenvalues();
        assert!(eig.min() > -1e-9 * eig.max(), "C positive semi-definite");
        // the mass matrix is diagonal (the bending mode is orthogonal to the rigid ones)
        assert_eq!(m.mass, SMatrix::from_diagonal(&m.mass.diagonal()));
    }
}

#[test]
fn track_forces_act_on_the_bogies_only_with_the_axle_sign() {
    let p = VehicleParams::default();
    let v = Vehicle::new(&p).unwrap();
    let m = v.matrices_for_zeta(0.15);
    let (k, c, ab) = (
        2.0 * p.primary_vertical_stiffness_n_per_m,
        2.0 * p.primary_vertical_damping_n_s_per_m,
        p.half_wheelbase_m(),
    );
    for axle in 0..4 {
        let bogie = axle / 2;
        let sign = if axle % 2 == 0 { 1.0 } else { -1.0 }; // leading axle ahead of the pivot
        for row in 0..N_DOF {
            let expected = if row == dof::z_b(bogie) {
                1.0
            } else if row == dof::th_b(bogie) {
                sign * ab
            } else {
                0.0
            };
            assert!((m.input_stiffness[(row, axle)] - k * expected).abs() < 1e-6);
            assert!((m.input_damping[(row, axle)] - c * expected).abs() < 1e-6);
        }
    }
}

/// The coach is symmetric about its middle: mirroring x -> L - x swaps the bogies and
/// flips every pitch angle and the axle order, and maps the matrices onto themselves.
#[test]
fn matrices_are_mirror_symmetric() {
    let v = Vehicle::new(&VehicleParams::default()).unwrap();
    let m = v.matrices_for_zeta(0.2);
    let mut t = SMatrix::<f64, N_DOF, N_DOF>::zeros();
    t[(dof::Z_C, dof::Z_C)] = 1.0;
    t[(dof::TH_C, dof::TH_C)] = -1.0;
    t[(dof::T_C, dof::T_C)] = 1.0;
    for b in 0..2 {
        t[(dof::z_b(1 - b), dof::z_b(b))] = 1.0;
        t[(dof::th_b(1 - b), dof::th_b(b))] = -1.0;
    }
    let mut axles = SMatrix::<f64, 4, 4>::zeros();
    for j in 0..4 {
        axles[(3 - j, j)] = 1.0;
    }
    for (a, b) in [
        (&m.stiffness, t.transpose() * m.stiffness * t),
        (&m.damping, t.transpose() * m.damping * t),
    ] {
        assert!((a - b).amax() < 1e-9 * a.amax());
    }
    let r = t.transpose() * m.input_stiffness * axles;
    assert!((r - m.input_stiffness).amax() < 1e-9 * r.amax());
}

/// With the longitudinal and rotational secondary elements removed, a bending mode made
/// very stiff and no damping, the coach splits into closed-form blocks: carbody bounce
/// with in-phase bogie bounce, carbody pitch with anti-phase bogie bounce (2 x 2 each),
/// and the bogie pitch (one degree of freedom each).
#[test]
fn rigid_carbody_limit_matches_closed_forms() {
    // springs must be positive, so the removed ones get a negligible 1e-9
    let p = VehicleParams {
        secondary_longitudinal_stiffness_n_per_m: 1e-9,
        secondary_longitudinal_damping_n_s_per_m: 0.0,
        secondary_rotational_stiffness_n_m_per_rad: 1e-9,
        secondary_rotational_damping_n_m_s_per_rad: 0.0,
        primary_vertical_damping_n_s_per_m: 0.0,
        bending_modal_damping_n_s_per_m: 0.0,
        bending_modal_stiffness_n_per_m: 1e13,
        ..Default::default()
    };
    let v = Vehicle::new(&p).unwrap();
    let m = v.matrices([0.0, 0.0]);
    let (kc, kb) = (
        p.secondary_vertical_stiffness_n_per_m,
        p.primary_vertical_stiffness_n_per_m,
    );
    let (mc, mb, jc, jb) = (
        p.carbody_mass_kg,
        p.bogie_mass_kg,
        p.carbody_pitch_inertia_kg_m2,
        p.bogie_pitch_inertia_kg_m2,
    );
    let (ac, ab) = (p.half_pivot_spacing_m(), p.half_wheelbase_m());
    // roots omega^2 of det(K - w2 M) = 0 for K = [[k11, k12], [k12, k22]], M = diag(m1, m2)
    let two_by_two = |k11: f64, k12: f64, k22: f64, m1: f64, m2: f64| {
        let (a, b, c) = (m1 * m2, -(k11 * m2 + k22 * m1), k11 * k22 - k12 * k12);
        let d = (b * b - 4.0 * a * c).sqrt();
        [(-b - d) / (2.0 * a), (-b + d) / (2.0 * a)]
            .map(|w2: f64| w2.sqrt() / (2.0 * std::f64::consts::PI))
    };
    let bounce = two_by_two(4.0 * kc, -4.0 * kc, 4.0 * kc + 8.0 * kb, mc, 2.0 * mb);
    let pitch = two_by_two(
        4.0 * kc * ac * ac,
        -4.0 * kc * ac,
        4.0 * kc + 8.0 * kb,
        jc,
        2.0 * mb,
    );
    let bogie_pitch = (4.0 * kb * ab * ab / jb).sqrt() / (2.0 * std::f64::consts::PI);
    let found = modes(&v, &m);
    let freq_of = |motion: Motion| {
        found
            .iter()
            .find(|md| md.motion == motion)
            .unwrap_or_else(|| panic!("{motion:?} in {found:?}"))
            .frequency_hz
    };
    assert!(rel(freq_of(Motion::CarbodyBounce), bounce[0]) < 1e-6);
    assert!(rel(freq_of(Motion::BogiesBounce { in_phase: true }), bounce[1]) < 1e-6);
    assert!(rel(freq_of(Motion::CarbodyPitch), pitch[0]) < 1e-6);
    assert!(rel(freq_of(Motion::BogiesBounce { in_phase: false }), pitch[1]) < 1e-6);
    let bp: Vec<_> = found
        .iter()
        .filter(|md| matches!(md.motion, Motion::BogiesPitch { .. }))
        .collect();
    assert_eq!(bp.len(), 2);
    for md in bp {
        assert!(rel(md.frequency_hz, bogie_pitch) < 1e-6);
        assert!(md.damping_ratio.abs() < 1e-9);
    }
}

#[test]
fn bogie_pitch_damping_ratio_matches_single_degree_of_freedom() {
    let p = VehicleParams {
        secondary_longitudinal_stiffness_n_per_m: 1e-9,
        secondary_longitudinal_damping_n_s_per_m: 0.0,
        secondary_rotational_stiffness_n_m_per_rad: 1e-9,
        secondary_rotational_damping_n_m_s_per_rad: 0.0,
        ..Default::default()
    };
    let v = Vehicle::new(&p).unwrap();
    let ab = p.half_wheelbase_m();
    let (k, c, j) = (
        4.0 * p.primary_vertical_stiffness_n_per_m * ab * ab,
        4.0 * p.primary_vertical_damping_n_s_per_m * ab * ab,
        p.bogie_pitch_inertia_kg_m2,
    );
    let zeta = c / (2.0 * (k * j).sqrt());
    let wn = (k / j).sqrt() / (2.0 * std::f64::consts::PI);
    for md in modes(&v, &v.matrices_for_zeta(0.2)) {
        if matches!(md.motion, Motion::BogiesPitch { .. }) {
            assert!(
                rel(md.damping_ratio, zeta) < 1e-6 && rel(md.frequency_hz, wn) < 1e-6,
                "{md:?}"
            );
        }
    }
}

#[test]
fn default_modes_are_seven_labelled_and_ordered() {
    let v = Vehicle::new(&VehicleParams::default()).unwrap();
    let found = modes(&v, &v.matrices_for_zeta(0.15));
    assert_eq!(found.len(), 7);
    let labels: Vec<String> = found.iter().map(|m| m.motion.to_string()).collect();
    for expected in ["carbody bounce", "carbody pitch", "carbody bending"] {
        assert_eq!(
            labels.iter().filter(|l| *l == expected).count(),
            1,
            "{labels:?}"
        );
    }
    assert_eq!(
        labels
            .iter()
            .filter(|l| l.contains("bogie 1/2 bounce"))
            .count(),
        2
    );
    assert_eq!(
        labels
            .iter()
            .filter(|l| l.contains("bogie 1/2 pitch"))
            .count(),
        2
    );
    assert!(
        found
            .windows(2)
            .all(|w| w[0].frequency_hz <= w[1].frequency_hz)
    );
    // the bending mode sits near the free beam's frequency, raised by the suspension
    let bending = found
        .iter()
        .find(|m| m.motion == Motion::CarbodyBending)
        .unwrap();
    let free = v.mode.free_beam_frequency_rad_per_s(&v.params) / (2.0 * std::f64::consts::PI);
    assert!(bending.frequency_hz > 0.95 * free && bending.frequency_hz < 1.1 * free);
    // eigenvalue and mode agree: lambda^2 M + lambda C + K is singular
    let m = v.matrices_for_zeta(0.15);
    for md in &found {
        let l = md.eigenvalue;
        let z = m.mass.map(|x| Complex::new(x, 0.0)) * (l * l)
            + m.damping.map(|x| Complex::new(x, 0.0)) * l
            + m.stiffness.map(|x| Complex::new(x, 0.0));
        let sv = z.singular_values();
        assert!(
            sv.min() < 1e-12 * sv.max(),
            "{} {md:?}",
            sv.min() / sv.max()
        );
    }
}

// ---------- first-order form ----------

#[test]
fn first_order_form_has_the_static_equilibrium_and_accelerations() {
    let v = Vehicle::new(&VehicleParams::default()).unwrap();
    let m = v.matrices_for_zeta(0.15);
    let fo = FirstOrder::new(&v, &m);
    let eta = [0.01, -0.02, 0.005, 0.003];
    let eta_v = nalgebra::SVector::<f64, 4>::from(eta);
    // static: K p = R eta
    let p_static = m
        .stiffness
        .lu()
        .solve(&(m.input_stiffness * eta_v))
        .unwrap();
    let x = fo.state_from(&p_static, &nalgebra::SVector::zeros(), &eta);
    let u = InputVector::from([eta[0], eta[1], eta[2], eta[3], 0.0, 0.0]);
    let xdot = fo.a * x + fo.b * u;
    assert!(xdot.amax() < 1e-9 * x.amax().max(1.0), "{xdot}");
    // a random moving state: rates and accelerations from the output rows equal the
    // second-order equations evaluated directly
    let p = nalgebra::SVector::<f64, N_DOF>::from_fn(|i, _| 0.01 * (i as f64 + 1.0).sin());
    let pd = nalgebra::SVector::<f64, N_DOF>::from_fn(|i, _| 0.1 * (i as f64 + 2.0).cos());
    let f = [1000.0, -2500.0];
    let etad = [0.3, -0.1, 0.2, 0.05];
    let x = fo.state_from(&p, &pd, &eta);
    let u = InputVector::from([eta[0], eta[1], eta[2], eta[3], f[0], f[1]]);
    let forces = v.secondary_stroke(0) * f[0] + v.secondary_stroke(1) * f[1];
    let pdd = m.mass.try_inverse().unwrap()
        * (-m.damping * pd - m.stiffness * p
            + m.input_damping * nalgebra::SVector::<f64, 4>::from(etad)
            + m.input_stiffness * eta_v
            + forces);
    for k in 0..N_DOF {
        assert!((fo.rate(k).eval(&x, &u) - pd[k]).abs() < 1e-12);
        let rate_term: f64 = (0..4)
            .map(|j| fo.acceleration_rate_feedthrough(k)[j] * etad[j])
            .sum();
        assert!(
            (fo.acceleration(k).eval(&x, &u) + rate_term - pdd[k]).abs() < 1e-9 * pdd.amax(),
            "dof {k}"
        );
    }
    // carbody accelerations have no eta' feedthrough
    for k in [dof::Z_C, dof::TH_C, dof::T_C] {
        assert_eq!(fo.acceleration_rate_feedthrough(k), [0.0; 4]);
    }
}
