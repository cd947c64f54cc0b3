//! Rejected values through the C ABI: each bad call returns fmi2Error with a log line
//! naming the variable and what is allowed, stores nothing, leaves the instance in the
//! Error state, and after fmi2SetFMUstate with a state saved before the bad call the
//! run gives exactly the results of a run that never saw it.
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod common;

use common::abi::*;
use railride::coach::{Input, IntegerParameter, Observable};
use railride::fmi::variables::{Binding, table};
use railride::fmi2::machine::State;
use railride::model::parts::Axle;
use std::ffi::{c_int, c_void};

fn vr_named(name: &str) -> u32 {
    table().iter().find(|v| v.name == name).unwrap().vr
}

fn outputs() -> Vec<u32> {
    table()
        .iter()
        .filter(|v| matches!(v.binding, Binding::Output(Observable::Sim(_))))
        .map(|v| v.vr)
        .collect()
}

/// Steps k0..k0+n with a harmonic track; all outputs after every step.
fn run(i: &Instance, k0: usize, n: usize) -> Vec<u64> {
    let eta: Vec<u32> = Axle::ALL
        .iter()
        .map(|a| vr(Binding::Input(Input::AxleHeight(*a))))
        .collect();
    let out = outputs();
    let mut y = vec![0.0; out.len()];
    let mut all = Vec::new();
    // SAFETY: valid pointers and lengths throughout.
    unsafe {
        for k in k0..k0 + n {
            let t = k as f64 * 1e-3;
            let e: Vec<f64> = (0..4).map(|j| 1e-3 * (7.0 * t - j as f64).sin()).collect();
            assert_eq!((i.api.set_real)(i.c, eta.as_ptr(), 4, e.as_ptr()), 0);
            assert_eq!((i.api.do_step)(i.c, t, 1e-3, 1), 0, "step {k}");
            assert_eq!(
                (i.api.get_real)(i.c, out.as_ptr(), out.len(), y.as_mut_ptr()),
                0
            );
            all.extend(y.iter().map(|v| v.to_bits()));
        }
    }
    all
}

fn last_error(i: &Instance) -> String {
    let log = i.log.lock().unwrap();
    let (status, cat, msg) = log.last().expect("a log line").clone();
    assert_eq!((status, cat.as_str()), (ERROR, "logStatusError"));
    msg
}

#[test]
fn rejected_values_are_not_stored_and_a_restore_gives_the_untouched_run() {
    let api = library();
    let reference = {
        let i = Instance::in_state(&api, State::StepComplete);
        run(&i, 0, 400)
    };
    let i = Instance::in_state(&api, State::StepComplete);
    let first = run(&i, 0, 200);
    let mut saved: *mut c_void = std::ptr::null_mut();
    // SAFETY: a live instance and slot.
    assert_eq!(unsafe { (api.get_state)(i.c, &mut saved) }, 0);
    let nan = f64::NAN;
    let cases: Vec<(&str, f64, &str)> = vec![
        (
            "track.eta_2",
            nan,
            "track.eta_2 = NaN is not allowed: it must be finite",
        ),
        (
            "track.eta_3",
            f64::INFINITY,
            "track.eta_3 = inf is not allowed",
        ),
        (
            "suspension.force_1",
            f64::NEG_INFINITY,
            "suspension.force_1 = -inf",
        ),
        (
            "suspension.damping_factor_1",
            -0.5,
            "suspension.damping_factor_1 = -0.5 is not allowed: it must be finite and in [0, 100]",
        ),
        (
            "suspension.damping_factor_2",
            nan,
            "suspension.damping_factor_2 = NaN",
        ),
        (
            "suspension.zeta_c",
            11.0,
            "suspension.zeta_c = 11 is not allowed",
        ),
        (
            "vehicle.speed",
            0.0,
            "vehicle.speed = 0 is not allowed: it must be positive and below 150 m/s",
        ),
        (
            "carbody.mass",
            40e3,
            "carbody.mass (value reference 0) is a fixed parameter",
        ),
        (
            "carbody.acc_C",
            1.0,
            "carbody.acc_C (value reference 32) is an output and cannot be set",
        ),
        ("rates.z_c", 0.0, "is an output"),
    ];
    for (name, value, expected) in &cases {
        let v = vr_named(name);
        let (mut before, mut after) = (0.0, 0.0);
        // SAFETY: valid pointers throughout.
        unsafe {
            assert_eq!((api.get_real)(i.c, &v, 1, &mut before), 0);
            assert_eq!((api.set_real)(i.c, &v, 1, value), ERROR, "{name} = {value}");
            let msg = last_error(&i);
            assert!(msg.contains(expected), "{name}: {msg}");
            assert_eq!(
                (api.get_real)(i.c, &v, 1, &mut after),
                0,
                "readable in the Error state"
            );
            assert_eq!(
                before.to_bits(),
                after.to_bits(),
                "{name}: the rejected value was stored"
            );
            assert_eq!(
                (api.do_step)(i.c, 0.2, 1e-3, 1),
                ERROR,
                "Error state after {name}"
            );
            assert_eq!((api.set_state)(i.c, saved), 0);
        }
    }
    // a call with a good and a bad value stores neither
    let (eta1, eta2) = (vr_named("track.eta_1"), vr_named("track.eta_2"));
    // SAFETY: valid pointers throughout.
    unsafe {
        let mut before = [0.0; 2];
        (api.get_real)(i.c, [eta1, eta2].as_ptr(), 2, before.as_mut_ptr());
        assert_eq!(
            (api.set_real)(i.c, [eta1, eta2].as_ptr(), 2, [5e-3, nan].as_ptr()),
            ERROR
        );
        let mut after = [0.0; 2];
        (api.get_real)(i.c, [eta1, eta2].as_ptr(), 2, after.as_mut_ptr());
        assert_eq!(before.map(f64::to_bits), after.map(f64::to_bits));
        assert_eq!((api.set_state)(i.c, saved), 0);
        for h in [0.0, -1e-3, nan, f64::INFINITY] {
            assert_eq!((api.do_step)(i.c, 0.2, h, 1), ERROR, "h = {h}");
            assert!(
                last_error(&i).contains("communication step size"),
                "{}",
                last_error(&i)
            );
            assert_eq!((api.set_state)(i.c, saved), 0);
        }
        assert_eq!((api.do_step)(i.c, 0.3, 1e-3, 1), ERROR);
        assert!(last_error(&i).contains("does not match the FMU's time 0.2"));
        assert_eq!((api.set_state)(i.c, saved), 0);
    }
    let second = run(&i, 200, 200);
    assert_eq!(
        [first, second].concat(),
        reference,
        "the restored run differs from the untouched one"
    );
    // SAFETY: live state, freed once.
    assert_eq!(unsafe { (api.free_state)(i.c, &mut saved) }, 0);
    drop(i);
}

#[test]
fn invalid_parameters_are_named_with_their_range() {
    let api = library();
    // one parameter on its own: refused when set
    let i = Instance::in_state(&api, State::Instantiated);
    let mass = vr_named("carbody.mass");
    // SAFETY: valid pointers throughout.
    unsafe {
        assert_eq!((api.set_real)(i.c, &mass, 1, &-1.0), ERROR);
        let msg = last_error(&i);
        assert!(
            msg.contains("carbody.mass = -1 is not allowed: it must be finite and in (0, inf)"),
            "{msg}"
        );
    }
    drop(i);
    // the geometry as a whole: checked at fmi2ExitInitializationMode
    let i = Instance::in_state(&api, State::InitializationMode);
    let front = vr_named("geometry.front_support");
    // SAFETY: valid pointers throughout.
    unsafe {
        assert_eq!((api.set_real)(i.c, &front, 1, &30.0), 0);
        assert_eq!((api.exit)(i.c), ERROR);
        let msg = last_error(&i);
        assert!(
            msg.contains("geometry.front_support (front_support_m) = 30 is not allowed")
                && msg.contains("inside the carbody"),
            "{msg}"
        );
        // fmi2Reset brings back the defaults, and the instance runs
        assert_eq!((api.reset)(i.c), 0);
        assert_eq!((api.enter)(i.c), 0);
        assert_eq!((api.exit)(i.c), 0);
        let mut v = 0.0;
        assert_eq!((api.get_real)(i.c, &front, 1, &mut v), 0);
        assert_eq!(v, 3.5);
    }
    drop(i);
}

#[test]
fn input_derivatives_ramp_the_input_until_a_new_value_is_set() {
    let api = library();
    let i = Instance::in_state(&api, State::StepComplete);
    let eta = vr(Binding::Input(Input::AxleHeight(Axle::A1)));
    let mut v = 0.0;
    // SAFETY: valid pointers throughout.
    unsafe {
        assert_eq!((api.set_input_derivatives)(i.c, &eta, 1, &1, &2.0), 0);
        assert_eq!((api.do_step)(i.c, 0.0, 1e-3, 1), 0);
        assert_eq!((api.get_real)(i.c, &eta, 1, &mut v), 0);
        assert_eq!(v, 2e-3, "the ramp moved the input");
        assert_eq!((api.do_step)(i.c, 1e-3, 1e-3, 1), 0);
        assert_eq!((api.get_real)(i.c, &eta, 1, &mut v), 0);
        assert_eq!(v, 4e-3, "the rate holds until set again");
        assert_eq!((api.set_real)(i.c, &eta, 1, &1e-3), 0);
        assert_eq!((api.do_step)(i.c, 2e-3, 1e-3, 1), 0);
        assert_eq!((api.get_real)(i.c, &eta, 1, &mut v), 0);
        assert_eq!(v, 1e-3, "a new value without a derivative is held");
        // orders other than 1 and derivatives of non-inputs are refused
        assert_eq!((api.set_input_derivatives)(i.c, &eta, 1, &2, &1.0), ERROR);
        assert!(last_error(&i).contains("order 2"));
    }
    drop(i);
}

#[test]
fn output_derivatives_match_differences_of_tiny_steps() {
    let api = library();
    let i = Instance::in_state(&api, State::StepComplete);
    run(&i, 0, 300);
    let out = outputs();
    let n = out.len();
    let orders = vec![1; n];
    let (mut d, mut y0, mut y1, mut y2) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let eta: Vec<u32> = Axle::ALL
        .iter()
        .map(|a| vr(Binding::Input(Input::AxleHeight(*a))))
        .collect();
    let rates = [0.02, -0.01, 0.03, 0.0];
    let delta = 1e-5;
    // SAFETY: valid pointers and lengths throughout.
    unsafe {
        assert_eq!(
            (api.set_input_derivatives)(i.c, eta.as_ptr(), 4, [1; 4].as_ptr(), rates.as_ptr()),
            0
        );
        assert_eq!(
            (api.get_output_derivatives)(i.c, out.as_ptr(), n, orders.as_ptr(), d.as_mut_ptr()),
            0
        );
        assert_eq!((api.get_real)(i.c, out.as_ptr(), n, y0.as_mut_ptr()), 0);
        assert_eq!((api.do_step)(i.c, 0.3, delta, 1), 0);
        assert_eq!((api.get_real)(i.c, out.as_ptr(), n, y1.as_mut_ptr()), 0);
        assert_eq!((api.do_step)(i.c, 0.3 + delta, delta, 1), 0);
        assert_eq!((api.get_real)(i.c, out.as_ptr(), n, y2.as_mut_ptr()), 0);
        assert_eq!(
            (api.get_output_derivatives)(i.c, out.as_ptr(), 1, [2].as_ptr(), d.as_mut_ptr()),
            ERROR
        );
    }
    for k in 0..n {
        // second-order one-sided difference
        let fd = (-3.0 * y0[k] + 4.0 * y1[k] - y2[k]) / (2.0 * delta);
        let scale = d[k].abs().max(fd.abs()).max(1e-9);
        assert!(
            (fd - d[k]).abs() / scale < 2e-3,
            "output {k}: derivative {}, difference {fd}",
            d[k]
        );
    }
    drop(i);
}

/// `track.source` and `track.seed` through fmi2SetInteger / fmi2GetInteger: values
/// read back, out-of-range values and Reals through the Integer functions refused with a
/// log line naming the variable, the random source then runs, and the fixed parameters
/// are refused after initialization.
#[test]
fn integer_variables_through_the_c_abi() {
    let api = library();
    // fmi2GetInteger is legal from initialization mode on (FMI 2.0 state table)
    let i = Instance::in_state(&api, State::InitializationMode);
    let (source, seed) = (
        vr(Binding::Integer(IntegerParameter::TrackSource)),
        vr(Binding::Integer(IntegerParameter::Seed)),
    );
    let vrs = [source, seed];
    let mut got = [0; 2];
    // SAFETY: valid pointers and lengths throughout.
    unsafe {
        assert_eq!((api.get_integer)(i.c, vrs.as_ptr(), 2, got.as_mut_ptr()), 0);
        assert_eq!(got, [1, 1]);
        assert_eq!((api.set_integer)(i.c, &source, 1, &5), ERROR);
        assert!(
            last_error(&i).contains("track.source"),
            "{}",
            last_error(&i)
        );
    }
    drop(i);
    let i = Instance::new(&api);
    let real = vr_named("track.A");
    // SAFETY: valid pointers and lengths throughout.
    unsafe {
        assert_eq!((api.set_integer)(i.c, &real, 1, &1), ERROR);
        assert!(last_error(&i).contains("fmi2SetReal"), "{}", last_error(&i));
    }
    drop(i);
    let i = Instance::new(&api);
    // SAFETY: valid pointers and lengths throughout.
    unsafe {
        assert_eq!((api.set_integer)(i.c, vrs.as_ptr(), 2, [4, 77].as_ptr()), 0);
        assert_eq!((api.enter)(i.c), 0);
        assert_eq!((api.get_integer)(i.c, vrs.as_ptr(), 2, got.as_mut_ptr()), 0);
        assert_eq!(got, [4, 77]);
        assert_eq!((api.exit)(i.c), 0);
        let applied = vr_named("track.eta_applied_1");
        let mut h = 0.0;
        for k in 0..100 {
            assert_eq!((api.do_step)(i.c, k as f64 * 1e-3, 1e-3, 1), 0);
        }
        assert_eq!((api.get_real)(i.c, &applied, 1, &mut h), 0);
        assert!(h != 0.0 && h.abs() < 0.05, "{h}");
        assert_eq!((api.set_integer)(i.c, &seed, 1, &3), ERROR);
        assert!(
            last_error(&i).contains("fixed parameter"),
            "{}",
            last_error(&i)
        );
    }
    drop(i);
}

/// A tolerance is information, not a warning (a master such as OMSimulator counts every
/// fmi2Warning line): fmi2SetupExperiment with a tolerance returns fmi2OK and logs one
/// fmi2OK line in `logInfo`, nothing at fmi2Warning or above; with logging off (the
/// default apart from errors) it logs nothing at all.
#[test]
fn a_tolerance_is_noted_not_warned() {
    let api = library();
    for logging_on in [true, false] {
        let i = Instance::new(&api);
        // SAFETY: a live instance; with nCategories 0 the categories pointer is not read.
        unsafe {
            let all: *const *const std::ffi::c_char = std::ptr::null();
            assert_eq!(
                (api.set_debug_logging)(i.c, c_int::from(logging_on), 0, all),
                0
            );
            i.log.lock().unwrap().clear();
            assert_eq!((api.setup_experiment)(i.c, 1, 1e-4, 0.0, 0, 0.0), 0);
        }
        let log = i.log.lock().unwrap().clone();
        assert!(log.iter().all(|(status, _, _)| *status == 0), "{log:?}");
        let notes: Vec<_> = log.iter().filter(|(_, c, _)| c == "logInfo").collect();
        if logging_on {
            assert_eq!(notes.len(), 1, "{log:?}");
            assert!(
                notes[0].2.contains("tolerance 0.0001 is not used"),
                "{log:?}"
            );
        } else {
            assert!(log.is_empty(), "{log:?}");
        }
    }
}

/// The Real getter plans each list once: outputs read all in order (one copy from the
/// output vector), a run from the middle, reversed, with gaps, repeated, or with a
/// parameter among them give the bits of reading each output alone.
#[test]
fn every_list_of_outputs_reads_the_values_of_single_reads() {
    let api = library();
    let i = Instance::in_state(&api, State::StepComplete);
    let out = outputs();
    let mid: Vec<u32> = out[5..17].to_vec();
    let reversed: Vec<u32> = out.iter().rev().copied().collect();
    let gaps: Vec<u32> = out.iter().step_by(3).copied().collect();
    let repeated: Vec<u32> = vec![out[2], out[2], out[3]];
    let mut mixed = out[..4].to_vec();
    mixed.insert(2, vr_named("vehicle.speed"));
    let lists = [out.clone(), mid, reversed, gaps, repeated, mixed];
    // SAFETY: valid pointers and lengths throughout.
    unsafe {
        let eta: Vec<u32> = Axle::ALL
            .iter()
            .map(|a| vr(Binding::Input(Input::AxleHeight(*a))))
            .collect();
        for k in 0..40 {
            let t = k as f64 * 1e-3;
            let e: Vec<f64> = (0..4).map(|j| 1e-3 * (7.0 * t - j as f64).sin()).collect();
            assert_eq!((i.api.set_real)(i.c, eta.as_ptr(), 4, e.as_ptr()), 0);
            assert_eq!((i.api.do_step)(i.c, t, 1e-3, 1), 0, "step {k}");
            // the lists in turn, a different one first at each step
            for n in 0..lists.len() {
                let list = &lists[(n + k) % lists.len()];
                let mut got = vec![0.0; list.len()];
                let status = (i.api.get_real)(i.c, list.as_ptr(), list.len(), got.as_mut_ptr());
                assert_eq!(status, 0);
                for (vr, value) in list.iter().zip(&got) {
                    let mut alone = 0.0;
                    assert_eq!((i.api.get_real)(i.c, vr, 1, &mut alone), 0);
                    assert_eq!(value.to_bits(), alone.to_bits(), "vr {vr}, step {k}");
                }
            }
        }
    }
}
