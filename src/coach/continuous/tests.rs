//! The coach in continuous time against independent routes: the exact discrete step,
//! finite differences, closed-form block integrals and the stepping coach's statistics.

use super::*;
use crate::coach::{ComfortOutput, Input, IntegerParameter, Observable, Parameter, Setting};
use crate::model::parts::{Axle, Bogie};
use crate::sim::{Output, Simulator};

const SOURCE_AXLES: i32 = 1;
const SOURCE_PROFILE: i32 = 2;
const SOURCE_HARMONIC: i32 = 3;
const SOURCE_RANDOM: i32 = 4;

/// A running coach in continuous time on `source` at 250 km/h.
fn running(source: i32) -> Coach {
    let mut coach = Coach::new_continuous();
    coach
        .set_integers([(IntegerParameter::TrackSource, source)])
        .unwrap();
    coach
        .set_reals([(Parameter::Speed.into(), 250.0 / 3.6)])
        .unwrap();
    coach.setup_experiment(1.5, None).unwrap();
    coach.enter_initialization();
    coach.start().unwrap();
    let update = coach.event_update().unwrap();
    assert_eq!(update.next_time_event_s, 6.5);
    coach
}

fn states(coach: &mut Coach) -> [f64; N_STATES] {
    let mut x = [0.0; N_STATES];
    coach.continuous_states(&mut x).unwrap();
    x
}

fn derivatives_at(coach: &mut Coach, t: f64, x: &[f64; N_STATES]) -> [f64; N_STATES] {
    coach.set_time(t).unwrap();
    coach.set_continuous_states(x).unwrap();
    let mut dx = [0.0; N_STATES];
    coach.derivatives(&mut dx).unwrap();
    dx
}

/// Classical RK4 from t over n steps of h, committing each step.
fn rk4(coach: &mut Coach, t0: f64, h: f64, n: usize) {
    let mut x = states(coach);
    let mut t = t0;
    for _ in 0..n {
        let k1 = derivatives_at(coach, t, &x);
        let x2: [f64; N_STATES] = std::array::from_fn(|i| x[i] + 0.5 * h * k1[i]);
        let k2 = derivatives_at(coach, t + 0.5 * h, &x2);
        let x3: [f64; N_STATES] = std::array::from_fn(|i| x[i] + 0.5 * h * k2[i]);
        let k3 = derivatives_at(coach, t + 0.5 * h, &x3);
        let x4: [f64; N_STATES] = std::array::from_fn(|i| x[i] + h * k3[i]);
        let k4 = derivatives_at(coach, t + h, &x4);
        x = std::array::from_fn(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        t += h;
        coach.set_time(t).unwrap();
        coach.set_continuous_states(&x).unwrap();
        let event = coach.completed_integrator_step().unwrap()
            || (t - coach.next_time_event().unwrap()).abs() < 1e-9;
        if event && coach.event_update().unwrap().states_changed {
            x = states(coach);
        }
    }
}

#[test]
fn integrating_the_derivatives_reproduces_the_exact_discrete_step() {
    // a vehicle away from rest under held axle inputs and forces
    let mut coach = running(SOURCE_AXLES);
    let inputs = [
        (Input::AxleHeight(Axle::A1).into(), 2e-3),
        (Input::AxleHeight(Axle::A3).into(), -1e-3),
        (Input::Force(Bogie::B2).into(), 4e3),
        (Input::DampingFactor(Bogie::B1).into(), 0.6),
    ];
    coach.set_reals(inputs).unwrap();
    let mut x0 = states(&mut coach);
    for (i, v) in x0.iter_mut().enumerate().take(NX) {
        *v += if i < 7 {
            1e-3
        } else if i < 14 {
            50.0
        } else {
            1e-3
        } * ((i as f64).sin());
    }
    coach.set_continuous_states(&x0).unwrap();
    // the reference: the simulator's exact step (matrix exponential) over 20 ms
    let h = 0.02;
    let mut sim = Simulator::new(coach.simulator().vehicle().clone(), 0.15, h).unwrap();
    sim.set_state(x0[..NX].try_into().unwrap());
    for j in 0..6 {
        sim.set_linear_input(j, coach.simulator().inputs().linear[j]);
    }
    sim.set_damping_factor(0, 0.6).unwrap();
    sim.step(h).unwrap();
    rk4(&mut coach, 1.5, h / 400.0, 400);
    let x = states(&mut coach);
    for i in 0..NX {
        let scale = x0[i].abs().max(sim.state()[i].abs()).max(1e-12);
        assert!(
            (x[i] - sim.state()[i]).abs() <= 1e-9 * scale,
            "state {i}: integrated {} exact {}",
            x[i],
            sim.state()[i]
        );
    }
    let distance = 250.0 / 3.6 * h;
    assert!((x[DISTANCE] - distance).abs() < 1e-12);
}

/// Central differences of the derivatives and outputs along one known, against the
/// directional derivative.
fn check_partials(coach: &mut Coach, known: Known, delta: f64, tolerance: f64) {
    let t = coach.time_s();
    let x = states(coach);
    let unknowns: Vec<Unknown> = ContinuousState::all()
        .map(Unknown::Derivative)
        .into_iter()
        .chain(Output::all().map(|o| Unknown::Output(Observable::Sim(o))))
        .chain(Axle::ALL.map(|a| Unknown::Output(Observable::AppliedHeight(a))))
        .chain([Unknown::Output(Observable::Distance)])
        .chain(Point::ALL.map(|p| Unknown::Output(Observable::Comfort(ComfortOutput::NGauss, p))))
        .collect();
    let mut exact = vec![0.0; unknowns.len()];
    coach
        .continuous_directional_derivative(&unknowns, &[known], &[1.0], &mut exact)
        .unwrap();
    let evaluate = |sign: f64| -> Vec<f64> {
        let mut c = coach.clone();
        match known {
            Known::State(s) => {
                let mut moved = x;
                moved[s.index()] += sign * delta;
                c.set_continuous_states(&moved).unwrap();
            }
            Known::Input(i) => {
                let v = c.input(i);
                c.set_reals([(i.into(), v + sign * delta)]).unwrap();
            }
        }
        c.set_time(t).unwrap();
        let mut dx = [0.0; N_STATES];
        c.derivatives(&mut dx).unwrap();
        let y = *c.outputs().unwrap();
        let mut all: Vec<f64> = dx.to_vec();
        all.extend_from_slice(&y);
        for a in Axle::ALL {
            all.push(c.observed(Observable::AppliedHeight(a)));
        }
        all.push(c.observed(Observable::Distance));
        for p in Point::ALL {
            all.push(c.observed(Observable::Comfort(ComfortOutput::NGauss, p)));
        }
        all
    };
    let (plus, minus) = (evaluate(1.0), evaluate(-1.0));
    let mut nonzero = 0;
    for (k, u) in unknowns.iter().enumerate() {
        let fd = (plus[k] - minus[k]) / (2.0 * delta);
        let scale = fd.abs().max(exact[k].abs());
        if scale > 0.0 {
            nonzero += 1;
        }
        // the round-off of the difference itself
        let noise = 1e-13 * (plus[k].abs() + minus[k].abs()) / delta;
        assert!(
            (fd - exact[k]).abs() <= tolerance * scale + noise,
            "d {u:?} / d {known:?}: exact {} difference {fd}",
            exact[k]
        );
    }
    assert!(nonzero > 0, "{known:?} moves something");
}

#[test]
fn jacobians_equal_finite_differences_for_every_source() {
    for source in [SOURCE_AXLES, SOURCE_PROFILE, SOURCE_HARMONIC, SOURCE_RANDOM] {
        let mut coach = running(source);
        coach
            .set_reals([(Input::LeadingHeight.into(), 3e-3)])
            .unwrap();
        rk4(&mut coach, 1.5, 1e-3, 700);
        // off the commit, so that the profile's trailing axles are between records
        let mut x = states(&mut coach);
        x[DISTANCE] += 0.31;
        // away from rest, so that the damping factors matter
        for (i, v) in x.iter_mut().enumerate().take(NX) {
            *v += if i < 7 {
                1e-3
            } else if i < 14 {
                50.0
            } else {
                1e-3
            } * (i as f64).cos();
        }
        // N_gauss = c sqrt(total / t) is not differentiable where the integral is 0
        for q in &mut x[INTEGRALS..] {
            *q += 0.01;
        }
        coach.set_continuous_states(&x).unwrap();
        coach
            .set_reals([(Input::LeadingHeight.into(), 2e-3)])
            .unwrap();
        let mut nominal = [0.0; N_STATES];
        coach.nominals(&mut nominal).unwrap();
        // linear (the derivatives) or quadratic (a_w^2): central differences are exact
        // for any step, so take a large one
        for slot in [0, 3, 9, 13, 15, 30] {
            let delta = 0.01 * nominal[slot];
            check_partials(
                &mut coach,
                Known::State(ContinuousState::System(slot)),
                delta,
                1e-7,
            );
        }
        // the rails are smooth (harmonic) or linear within a 25 mm cell (random)
        check_partials(
            &mut coach,
            Known::State(ContinuousState::Distance),
            1e-5,
            1e-5,
        );
        check_partials(
            &mut coach,
            Known::State(ContinuousState::BlockIntegral(Point::B1)),
            1e-9,
            1e-6,
        );
        for input in [
            Input::AxleHeight(Axle::A2),
            Input::LeadingHeight,
            Input::Force(Bogie::B1),
            Input::DampingFactor(Bogie::B2),
        ] {
            let routed = input.linear_column(coach.track().source).is_some()
                || matches!(input, Input::DampingFactor(_));
            if routed {
                check_partials(&mut coach, Known::Input(input), 1e-4, 1e-6);
            }
        }
    }
}

#[test]
fn block_ends_are_time_events_and_reset_the_integrals() {
    let mut coach = running(SOURCE_HARMONIC);
    assert_eq!(coach.next_time_event().unwrap(), 6.5);
    rk4(&mut coach, 1.5, 1e-3, 4999);
    // just before the block end: no event due, the integrals grow
    assert!(!coach.completed_integrator_step().unwrap());
    let before = states(&mut coach)[INTEGRALS];
    assert!(before > 0.0);
    assert_eq!(coach.completed_blocks().unwrap(), 0);
    rk4(&mut coach, 1.5 + 4.999, 1e-3, 1);
    assert_eq!(coach.completed_blocks().unwrap(), 1);
    assert_eq!(states(&mut coach)[INTEGRALS], 0.0);
    assert_eq!(coach.next_time_event().unwrap(), 11.5);
    // a host that steps over the end is told to stop for an event
    let mut x = states(&mut coach);
    coach.set_time(11.6).unwrap();
    x[INTEGRALS] = 0.02;
    coach.set_continuous_states(&x).unwrap();
    assert!(coach.completed_integrator_step().unwrap());
    let update = coach.event_update().unwrap();
    assert!(update.states_changed);
    assert_eq!(update.next_time_event_s, 16.5);
    let rms = coach.observe(Observable::Comfort(ComfortOutput::Rms5, Point::C));
    assert!((rms.unwrap() - (0.02f64 / 5.1).sqrt()).abs() < 1e-15);
}

#[test]
fn the_statistics_from_integrals_agree_with_the_stepping_coach() {
    let mut me = running(SOURCE_RANDOM);
    rk4(&mut me, 1.5, 5e-4, 24_000);
    let mut cs = Coach::new();
    cs.set_integers([(IntegerParameter::TrackSource, SOURCE_RANDOM)])
        .unwrap();
    cs.set_reals([(Parameter::Speed.into(), 250.0 / 3.6)])
        .unwrap();
    cs.setup_experiment(1.5, None).unwrap();
    cs.start().unwrap();
    for k in 0..12_000 {
        cs.step(1.5 + k as f64 * 1e-3, 1e-3).unwrap();
    }
    assert_eq!(me.completed_blocks().unwrap(), 2);
    for p in Point::ALL {
        for what in [
            ComfortOutput::Rms5,
            ComfortOutput::NMv,
            ComfortOutput::NGauss,
        ] {
            let q = Observable::Comfort(what, p);
            let (a, b) = (me.observe(q).unwrap(), cs.observe(q).unwrap());
            assert!(
                b > 0.0 && (a - b).abs() < 2e-3 * b,
                "{q:?}: integrals {a}, samples {b}"
            );
        }
        let q = Observable::Sim(Output::WeightedAcceleration(p));
        let (a, b) = (me.observe(q).unwrap(), cs.observe(q).unwrap());
        assert!((a - b).abs() < 2e-3 * 0.3, "{q:?}: {a} vs {b}");
    }
}

#[test]
fn a_trial_far_ahead_and_back_gives_the_same_derivatives_bit_for_bit() {
    let mut coach = running(SOURCE_RANDOM);
    rk4(&mut coach, 1.5, 1e-3, 2000);
    let t = coach.time_s();
    let x = states(&mut coach);
    let before = derivatives_at(&mut coach, t, &x);
    let mut far = x;
    far[DISTANCE] += 3000.0;
    derivatives_at(&mut coach, t + 40.0, &far);
    let again = derivatives_at(&mut coach, t, &x);
    assert_eq!(before.map(f64::to_bits), again.map(f64::to_bits));
    // behind the last commit by more than the kept rail is refused
    let mut behind = x;
    behind[DISTANCE] -= 100.0;
    coach.set_continuous_states(&behind).unwrap();
    let refused = coach.derivatives(&mut [0.0; N_STATES]).unwrap_err();
    assert!(refused.to_string().contains("kept history"), "{refused}");
}

#[test]
fn refused_calls_change_nothing() {
    let mut coach = running(SOURCE_HARMONIC);
    rk4(&mut coach, 1.5, 1e-3, 50);
    let x = states(&mut coach);
    let t = coach.time_s();
    let mut bad = x;
    bad[17] = f64::NAN;
    let e = coach.set_continuous_states(&bad).unwrap_err().to_string();
    assert!(e.contains("states.filter_C_4") && e.contains("NaN"), "{e}");
    assert!(coach.set_continuous_states(&x[..40]).is_err());
    let e = coach.set_time(t - 0.01).unwrap_err().to_string();
    assert!(e.contains("before the last completed"), "{e}");
    assert_eq!(states(&mut coach), x);
    assert_eq!(coach.time_s(), t);
    assert!(coach.step(t, 1e-3).is_err());
    assert!(Coach::new().derivatives(&mut [0.0; N_STATES]).is_err());
}

#[test]
fn saved_states_continue_bit_for_bit_in_another_coach() {
    for source in [SOURCE_PROFILE, SOURCE_RANDOM] {
        let mut coach = running(source);
        coach
            .set_reals([(Input::LeadingHeight.into(), 1e-3)])
            .unwrap();
        rk4(&mut coach, 1.5, 1e-3, 5200);
        // a trial far ahead leaves a kept rail copy in the state
        let x = states(&mut coach);
        let mut far = x;
        far[DISTANCE] += 500.0;
        let later = coach.time_s() + 1.0;
        derivatives_at(&mut coach, later, &far);
        coach.set_continuous_states(&x).unwrap();
        let frame = crate::coach::Frame {
            magic: *b"RRTESTST",
            state: 11,
        };
        let bytes = coach.save().encode(frame);
        let (decoded, state) = crate::coach::CoachState::decode(&bytes, b"RRTESTST").unwrap();
        assert_eq!(state, 11);
        assert_eq!(decoded, coach.save());
        let mut other = Coach::new_continuous();
        other.restore(&decoded, crate::coach::Lifecycle::Running);
        let t = coach.time_s();
        rk4(&mut coach, t, 1e-3, 300);
        rk4(&mut other, t, 1e-3, 300);
        assert_eq!(
            states(&mut coach).map(f64::to_bits),
            states(&mut other).map(f64::to_bits)
        );
        assert_eq!(other.save().encode(frame), coach.save().encode(frame));
    }
}

#[test]
fn nominals_are_the_sizes_of_the_states() {
    let mut coach = running(SOURCE_RANDOM);
    let mut nominal = [0.0; N_STATES];
    coach.nominals(&mut nominal).unwrap();
    for (i, n) in nominal.iter().enumerate() {
        let exponent = n.log10();
        assert!(exponent == exponent.round(), "{i}: {n}");
    }
    // carbody bounce of millimetres, its momentum of hundreds of N s
    assert!((1e-4..=1e-2).contains(&nominal[0]), "{}", nominal[0]);
    assert!((1e1..=1e4).contains(&nominal[7]), "{}", nominal[7]);
    assert_eq!(nominal[DISTANCE], 1.0);
    // against a ride: the rms of each state over 10 s is within a factor 10 of it
    let mut sum_sq = [0.0; N_STATES];
    let n = 10_000;
    for k in 0..n {
        rk4(&mut coach, 1.5 + k as f64 * 1e-3, 1e-3, 1);
        for (s, x) in sum_sq.iter_mut().zip(states(&mut coach)) {
            *s += x * x / n as f64;
        }
    }
    for i in 0..NX {
        let rms = sum_sq[i].sqrt();
        assert!(
            rms > 0.1 * nominal[i] && rms < 10.0 * nominal[i],
            "{}: rms {rms}, nominal {}",
            ContinuousState::all()[i].name(),
            nominal[i]
        );
    }
}

/// A stepping coach's derivatives (what `der(...)` reads in Co-Simulation) are a
/// continuous coach's at the same states and inputs, bit for bit: the same layout and
/// the same pass; the distance's is the speed.
#[test]
fn a_stepping_coach_has_the_continuous_coachs_derivatives() {
    let heights = [1e-3, -2e-3, 5e-4, 1.5e-3];
    let axles = Axle::ALL
        .iter()
        .zip(heights)
        .map(|(a, v)| (Setting::Input(Input::AxleHeight(*a)), v));
    let mut cs = Coach::new();
    cs.set_reals([(Parameter::Speed.into(), 250.0 / 3.6)])
        .unwrap();
    cs.setup_experiment(0.0, None).unwrap();
    cs.start().unwrap();
    cs.set_reals(axles.clone()).unwrap();
    for k in 0..300 {
        cs.step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let mut stepped = [0.0; N_STATES];
    cs.state_derivatives(&mut stepped).unwrap();
    assert!(stepped[..NX].iter().any(|d| *d != 0.0), "the coach moves");

    let mut me = running(SOURCE_AXLES);
    me.set_reals(axles).unwrap();
    let mut x = states(&mut me);
    for slot in ContinuousState::all() {
        if let ContinuousState::System(_) = slot {
            x[slot.index()] = cs.continuous_state(slot);
        }
    }
    let continuous = derivatives_at(&mut me, 1.5, &x);
    let bits = |v: &[f64]| v.iter().map(|d| d.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&stepped[..NX]), bits(&continuous[..NX]));
    assert_eq!(stepped[DISTANCE], 250.0 / 3.6);
    assert_eq!(bits(&stepped[INTEGRALS..]), bits(&continuous[INTEGRALS..]));
}
