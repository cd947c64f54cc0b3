//! The stepping core against independent routes: a direct complex solve of the
//! structural equations in the frequency domain (no state space, no matrix exponential),
//! the factored W_ab transfer function, the semigroup property of exact discretisation,
//! and the static equilibrium.

mod common;

use common::{SPEED_M_PER_S, ZETA, amplitude, axle_leads_s, frequency_response, vehicle};
use proptest::prelude::*;
use railride::Point;
use railride::model::matrices::{N_AXLES, N_DOF};
use railride::sim::{NU, NX, Output, Simulator};
use std::f64::consts::PI;

/// Steady-state amplitudes of every output under a harmonic track at `f_hz`, with the
/// axle inputs given as ramps between the exact samples (first-order hold) or held.
fn simulated_amplitudes(f_hz: f64, h: f64, ramp: bool) -> Vec<f64> {
    let v = vehicle();
    let leads = axle_leads_s(&v, SPEED_M_PER_S);
    let omega = 2.0 * PI * f_hz;
    let mut sim = Simulator::new(v, ZETA, h).unwrap();
    let eta = |j: usize, t: f64| (omega * (t + leads[j])).cos();
    // settle: the slowest mode (W_a at 0.4 Hz, carbody bounce) decays within ~10 s
    let settle_steps = (25.0 / h) as usize;
    let window_periods = (4.0 * f_hz).ceil().max(4.0);
    let window_steps = (window_periods / f_hz / h).round() as usize;
    let mut record = vec![Vec::with_capacity(window_steps); Output::all().len()];
    let mut times = Vec::with_capacity(window_steps);
    for k in 0..settle_steps + window_steps {
        let t = sim.time_s();
        for j in 0..N_AXLES {
            sim.set_linear_input(j, eta(j, t));
            let rate = if ramp {
                (eta(j, t + h) - eta(j, t)) / h
            } else {
                0.0
            };
            sim.set_linear_rate(j, rate);
        }
        sim.step(h).unwrap();
        // outputs at t + h with the inputs at t + h
        let t1 = sim.time_s();
        for j in 0..N_AXLES {
            sim.set_linear_input(j, eta(j, t1));
        }
        if k >= settle_steps {
            times.push(t1);
            for (rec, y) in record.iter_mut().zip(sim.outputs().iter()) {
                rec.push(*y);
            }
        }
    }
    record.iter().map(|y| amplitude(&times, y, omega)).collect()
}

fn has_eta_feedthrough(o: Output) -> bool {
    matches!(o, Output::Rate(k) if k >= 3)
        || matches!(o, Output::StrokeRate(_) | Output::CarbodyAcceleration(_))
}

#[test]
fn harmonic_steady_state_matches_frequency_response_from_half_to_twenty_hz() {
    let h = 1e-3;
    let v = vehicle();
    let mut worst = (0.0, String::new());
    for i in 0..13 {
        let f_hz = 0.5 * (40.0f64).powf(i as f64 / 12.0);
        let leads = axle_leads_s(&v, SPEED_M_PER_S);
        let expected = frequency_response(&v, ZETA, 2.0 * PI * f_hz, &leads);
        for ramp in [true, false] {
            let got = simulated_amplitudes(f_hz, h, ramp);
            for (k, o) in Output::all().iter().enumerate() {
                // A held (staircase) displacement input lags the continuous one by half
                // a step, while the direct feedthrough of eta (through the dampers) sees
                // the input of the sampling instant: outputs with feedthrough are
                // checked with ramps only, the physical, continuous input.
                if !ramp && has_eta_feedthrough(*o) {
                    continue;
                }
                let e = expected[k].norm();
                let err = (got[k] - e).abs() / e;
                if err > worst.0 {
                    worst = (err, format!("{o:?} at {f_hz:.3} Hz (ramp {ramp})"));
                }
                assert!(
                    err < 5e-3,
                    "{o:?} at {f_hz} Hz (ramp {ramp}): simulated {} vs FRF {e}, error {err}",
                    got[k]
                );
            }
        }
    }
    eprintln!(
        "worst relative amplitude error: {:.3e} ({})",
        worst.0, worst.1
    );
}

fn run(sim: &mut Simulator, steps: usize, h: f64) {
    for _ in 0..steps {
        sim.step(h).unwrap();
    }
}

fn max_rel_diff(a: &[f64; NX], b: &[f64; NX]) -> f64 {
    let scale = a.iter().chain(b.iter()).fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter()
        .zip(b.iter())
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale.max(1e-300)
}

/// A simulator in a non-trivial state: a few steps after a kick.
fn excited(h: f64) -> Simulator {
    let mut sim = Simulator::new(vehicle(), ZETA, h).unwrap();
    sim.set_linear_input(0, 0.01);
    sim.set_linear_input(4, 5e3);
    run(&mut sim, 200, 1e-3);
    sim
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn n_steps_of_h_equal_one_step_of_n_h(
        h in 1e-4f64..5e-3,
        n in 1usize..40,
        u in proptest::array::uniform6(-1.0f64..1.0),
        f in proptest::array::uniform2(0.0f64..3.0),
    ) {
        let mut a = excited(h);
        for (j, uj) in u.iter().enumerate() {
            let scale = if j < N_AXLES { 1e-2 } else { 1e4 };
            a.set_linear_input(j, uj * scale);
        }
        a.set_damping_factor(0, f[0]).unwrap();
        a.set_damping_factor(1, f[1]).unwrap();
        let mut b = a.clone();
        run(&mut a, n, h);
        b.step(n as f64 * h).unwrap();
        let d = max_rel_diff(&a.state(), &b.state());
        prop_assert!(d < 1e-10, "relative difference {}", d);
    }
}

#[test]
fn a_ramp_step_is_exact() {
    // A ramp over H in one step against the limit of many held substeps at the midpoint
    // of each substep (midpoint rule, error ~ 1/n^2), and against many ramp substeps.
    let big_h = 0.05;
    let rates = [0.2, -0.1, 0.05, 0.3, 2e4, -1e4];
    let start = excited(1e-3);
    let mut one = start.clone();
    for (j, r) in rates.iter().enumerate() {
        one.set_linear_rate(j, *r);
    }
    one.step(big_h).unwrap();

    let mut many = one.clone();
    many.restore(&start.snapshot());
    for (j, r) in rates.iter().enumerate() {
        many.set_linear_rate(j, *r);
    }
    run(&mut many, 50, big_h / 50.0);
    assert!(max_rel_diff(&one.state(), &many.state()) < 1e-10);
    for j in 0..NU {
        assert!((one.inputs().linear[j] - many.inputs().linear[j]).abs() <= 1e-12 * 2e4);
    }

    let n = 2000;
    let sub = big_h / n as f64;
    let mut held = start.clone();
    let u0 = start.inputs().linear;
    for k in 0..n {
        let tm = (k as f64 + 0.5) * sub;
        for j in 0..NU {
            held.set_linear_input(j, u0[j] + rates[j] * tm);
        }
        held.step(sub).unwrap();
    }
    let d = max_rel_diff(&one.state(), &held.state());
    assert!(d < 1e-6, "ramp vs midpoint-held substeps: {d}");
}

#[test]
fn long_runs_reach_and_keep_the_static_equilibrium_without_drift() {
    let v = vehicle();
    let c_zc = v.params.secondary_damping_from_zeta(ZETA);
    let m = v.matrices([c_zc, c_zc]);
    let eta = [2e-3, 1e-3, -1e-3, 0.5e-3];
    // independent route: K p = R eta
    let rhs = m.input_stiffness * nalgebra::SVector::<f64, 4>::from(eta);
    let p_static = m.stiffness.lu().solve(&rhs).unwrap();

    let mut sim = Simulator::new(v, ZETA, 1e-3).unwrap();
    for (j, e) in eta.iter().enumerate() {
        sim.set_linear_input(j, *e);
    }
    run(&mut sim, 120_000, 1e-3);
    for k in 0..N_DOF {
        assert!(
            (sim.state()[k] - p_static[k]).abs() < 1e-12,
            "coordinate {k}"
        );
        assert!(sim.outputs()[Output::Rate(k).index()].abs() < 1e-12);
    }
    // from the exact equilibrium, a million steps stay there up to round-off
    sim.settle();
    let start = sim.state();
    run(&mut sim, 1_000_000, 1e-3);
    let d = max_rel_diff(&start, &sim.state());
    assert!(d < 1e-12, "drift {d}");
    assert_eq!(sim.discretisations_computed(), 1);
}

#[test]
fn discretisations_are_cached_per_step_and_damping() {
    let mut sim = Simulator::new(vehicle(), ZETA, 1e-3).unwrap();
    run(&mut sim, 10, 1e-3);
    assert_eq!(sim.discretisations_computed(), 1);
    run(&mut sim, 10, 2e-3);
    assert_eq!(sim.discretisations_computed(), 2);
    for k in 0..20 {
        sim.set_damping_factor(0, if k % 2 == 0 { 0.5 } else { 1.5 })
            .unwrap();
        sim.step(1e-3).unwrap();
    }
    assert_eq!(sim.discretisations_computed(), 4);
    run(&mut sim, 10, 2e-3);
    assert_eq!(
        sim.discretisations_computed(),
        5,
        "factor 1.5 at 2 ms is new"
    );
    sim.set_zeta_c(0.3).unwrap();
    sim.step(2e-3).unwrap();
    assert_eq!(sim.discretisations_computed(), 6);
}

#[test]
fn damping_factor_and_force_act_like_the_model_says() {
    // Doubling the damping factor of both bogies equals doubling zeta_c.
    let mut a = excited(1e-3);
    let mut b = a.clone();
    a.set_damping_factor(0, 2.0).unwrap();
    a.set_damping_factor(1, 2.0).unwrap();
    b.set_zeta_c(2.0 * ZETA).unwrap();
    run(&mut a, 500, 1e-3);
    run(&mut b, 500, 1e-3);
    assert!(max_rel_diff(&a.state(), &b.state()) < 1e-9);
    // A constant lift force F on both bogies raises the carbody statically by
    // 2F / (4 k_zc) relative to the bogies (two springs per bogie, two bogies).
    let v = vehicle();
    let k = v.params.secondary_vertical_stiffness_n_per_m;
    let mut sim = Simulator::new(v, ZETA, 1e-3).unwrap();
    sim.set_linear_input(4, 1e4);
    sim.set_linear_input(5, 1e4);
    sim.settle();
    let stroke = sim.outputs()[Output::Stroke(0).index()];
    assert!((stroke - 1e4 / (2.0 * k)).abs() < 1e-12, "stroke {stroke}");
    assert!(sim.outputs()[Output::CarbodyAcceleration(Point::C).index()].abs() < 1e-9);
}

#[test]
fn bad_values_are_rejected_and_not_stored() {
    let mut sim = Simulator::new(vehicle(), ZETA, 1e-3).unwrap();
    let e = sim.set_damping_factor(1, -1.0).unwrap_err().to_string();
    assert!(
        e.contains("suspension.damping_factor_2") && e.contains("[0, 100]"),
        "{e}"
    );
    assert_eq!(sim.inputs().damping_factor, [1.0, 1.0]);
    assert!(sim.set_zeta_c(f64::NAN).is_err());
    assert_eq!(sim.zeta_c(), ZETA);
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert!(sim.step(h).is_err());
    }
    assert_eq!(sim.time_s(), 0.0);
}
