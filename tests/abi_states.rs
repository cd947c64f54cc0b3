//! The C ABI loaded with libloading from the packaged FMU: every function in every
//! reachable state of the Co-Simulation and the Model Exchange state machines against the
//! one legality table (`railride::fmi2::machine::LEGAL`), saved-state corruption through
//! the ABI, and many instances stepping on many threads.
//! The loader and the logging test host are in `tests/common/abi.rs`.
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod common;

use common::abi::*;
use railride::coach::{Input, Observable, Parameter};
use railride::fmi::variables::{Binding, table};
use railride::fmi2::machine::{Function, Interface, State};
use railride::model::parts::Axle;
use railride::sim::Output;
use std::ffi::c_char;

/// Every function in every state an instance of `interface` can reach, against the one
/// legality table; `saved` is a state of that interface. Returns the number of cases.
fn walk(api: &Api, interface: Interface, reachable: &[State], saved: C) -> usize {
    let mut cases = 0;
    for &state in reachable {
        for f in Function::all() {
            let mut i = Instance::in_state_of(api, interface, state);
            let status = call(&mut i, f, saved);
            let refused = i
                .messages()
                .iter()
                .any(|m| m == &format!("{} is not allowed in state {state:?}", f.c_name()));
            if f.allowed_in(interface, state) {
                assert!(!refused, "{interface:?}: {f:?} refused in {state:?}");
            } else {
                assert!(
                    refused && status == ERROR,
                    "{interface:?}: {f:?} in {state:?}: status {status}, log {:?}",
                    i.messages()
                );
            }
            cases += 1;
        }
    }
    cases
}

#[test]
fn every_function_in_every_reachable_state_follows_the_legality_table() {
    let api = library();
    let mut cases = 0;
    for (interface, reachable, running) in [
        (
            Interface::CoSimulation,
            &[
                State::Instantiated,
                State::InitializationMode,
                State::StepComplete,
                State::Terminated,
                State::Error,
            ][..],
            State::StepComplete,
        ),
        (
            Interface::ModelExchange,
            &[
                State::Instantiated,
                State::InitializationMode,
                State::EventMode,
                State::ContinuousTimeMode,
                State::Terminated,
                State::Error,
            ][..],
            State::ContinuousTimeMode,
        ),
    ] {
        let saver = Instance::in_state_of(&api, interface, running);
        let mut saved: C = std::ptr::null_mut();
        // SAFETY: a live instance and a valid slot.
        assert_eq!(unsafe { (api.get_state)(saver.c, &mut saved) }, 0);
        cases += walk(&api, interface, reachable, saved);
        // SAFETY: the state is live and freed once.
        assert_eq!(unsafe { (api.free_state)(saver.c, &mut saved) }, 0);
    }
    assert_eq!(cases, (5 + 6) * 41);
}

#[test]
fn corrupt_serialized_states_are_rejected_and_change_nothing() {
    let api = library();
    let a = Instance::in_state(&api, State::StepComplete);
    let outputs: Vec<u32> = table()
        .iter()
        .filter(|v| matches!(v.binding, Binding::Output(Observable::Sim(_))))
        .map(|v| v.vr)
        .collect();
    let eta = vr(Binding::Input(Input::AxleHeight(Axle::A1)));
    // SAFETY: valid pointers and lengths throughout.
    unsafe {
        for k in 0..100 {
            assert_eq!((api.set_real)(a.c, &eta, 1, &(1e-3 * k as f64).sin()), 0);
            assert_eq!((api.do_step)(a.c, k as f64 * 1e-3, 1e-3, 1), 0);
        }
        let mut state: C = std::ptr::null_mut();
        assert_eq!((api.get_state)(a.c, &mut state), 0);
        let mut size = 0;
        assert_eq!((api.state_size)(a.c, state, &mut size), 0);
        let mut bytes = vec![0 as c_char; size];
        assert_eq!((api.serialize)(a.c, state, bytes.as_mut_ptr(), size), 0);
        let mut before = vec![0.0; outputs.len()];
        assert_eq!(
            (api.get_real)(a.c, outputs.as_ptr(), outputs.len(), before.as_mut_ptr()),
            0
        );
        for pos in 0..size {
            let mut bad = bytes.clone();
            bad[pos] ^= 0x40;
            let mut p: C = std::ptr::null_mut();
            assert_eq!(
                (api.deserialize)(a.c, bad.as_ptr(), size, &mut p),
                ERROR,
                "byte {pos}"
            );
            assert!(p.is_null());
        }
        for len in [0, 1, size / 2, size - 1] {
            let mut p: C = std::ptr::null_mut();
            assert_eq!((api.deserialize)(a.c, bytes.as_ptr(), len, &mut p), ERROR);
        }
        let mut after = vec![0.0; outputs.len()];
        assert_eq!(
            (api.get_real)(a.c, outputs.as_ptr(), outputs.len(), after.as_mut_ptr()),
            0
        );
        assert_eq!(before, after, "a rejected state changed the instance");
        // back from the error state with the saved state, and it steps on
        assert_eq!((api.set_state)(a.c, state), 0);
        assert_eq!((api.do_step)(a.c, 0.1, 1e-3, 1), 0);
        assert_eq!((api.free_state)(a.c, &mut state), 0);
    }
    drop(a);
}

#[test]
fn many_instances_on_many_threads_equal_running_them_one_after_another() {
    let api = library();
    let outputs: Vec<u32> = table()
        .iter()
        .filter(|v| matches!(v.binding, Binding::Output(Observable::Sim(_))))
        .map(|v| v.vr)
        .collect();
    let eta: Vec<u32> = Axle::ALL
        .iter()
        .map(|a| vr(Binding::Input(Input::AxleHeight(*a))))
        .collect();
    let run = |seed: usize| -> Vec<f64> {
        let i = Instance::in_state(&api, State::StepComplete);
        let mut y = vec![0.0; outputs.len()];
        let mut all = Vec::new();
        // SAFETY: valid pointers and lengths throughout.
        unsafe {
            for k in 0..1000 {
                let t = k as f64 * 1e-3;
                let e: Vec<f64> = (0..4)
                    .map(|j| 1e-3 * ((seed + 1) as f64 * t + j as f64).sin())
                    .collect();
                assert_eq!((api.set_real)(i.c, eta.as_ptr(), 4, e.as_ptr()), 0);
                assert_eq!((api.do_step)(i.c, t, 1e-3, 1), 0);
                assert_eq!(
                    (api.get_real)(i.c, outputs.as_ptr(), outputs.len(), y.as_mut_ptr()),
                    0
                );
                all.extend_from_slice(&y);
            }
        }
        all
    };
    let n = 32;
    let sequential: Vec<Vec<f64>> = (0..n).map(run).collect();
    let parallel: Vec<Vec<f64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8)
            .map(|t| {
                let run = &run;
                s.spawn(move || {
                    (t..n)
                        .step_by(8)
                        .map(|seed| (seed, run(seed)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        let mut out = vec![Vec::new(); n];
        for h in handles {
            for (seed, r) in h.join().unwrap() {
                out[seed] = r;
            }
        }
        out
    });
    for (a, b) in sequential.iter().zip(&parallel) {
        assert!(
            a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()),
            "results differ"
        );
    }
}

#[test]
fn debug_logging_switches_the_declared_categories() {
    let api = library();
    let i = Instance::in_state(&api, State::StepComplete);
    let zeta = vr(Binding::Parameter(Parameter::ZetaC));
    let mut r = 0.0;
    // SAFETY: valid pointers and lengths throughout.
    unsafe {
        assert_eq!((api.get_real)(i.c, &zeta, 1, &mut r), 0);
        assert!(
            i.log.lock().unwrap().is_empty(),
            "loggingOn = false logs no calls"
        );
        let calls = [c"logCalls".as_ptr()];
        assert_eq!((api.set_debug_logging)(i.c, 1, 1, calls.as_ptr()), 0);
        assert_eq!((api.get_real)(i.c, &zeta, 1, &mut r), 0);
        let log = i.log.lock().unwrap().clone();
        assert_eq!(
            log.last().unwrap(),
            &(0, "logCalls".to_string(), "fmi2GetReal".to_string())
        );
        assert_eq!((api.set_debug_logging)(i.c, 0, 0, std::ptr::null()), 0);
        i.log.lock().unwrap().clear();
        // every category off: even the rejection below is silent
        let out = vr(Binding::Output(Observable::Sim(Output::Coordinate(0))));
        assert_eq!((api.set_real)(i.c, &out, 1, &1.0), ERROR);
        assert!(i.log.lock().unwrap().is_empty());
        // an unknown category is an error that names the declared ones
        let errors = [c"logStatusError".as_ptr()];
        assert_eq!((api.set_debug_logging)(i.c, 1, 1, errors.as_ptr()), 0);
        let bogus = [c"logEverything".as_ptr()];
        assert_eq!((api.set_debug_logging)(i.c, 1, 1, bogus.as_ptr()), ERROR);
        let log = i.log.lock().unwrap().clone();
        let (status, cat, msg) = log.last().unwrap();
        assert_eq!((*status, cat.as_str()), (ERROR, "logStatusError"));
        assert!(
            msg.contains("logEverything") && msg.contains("logCalls"),
            "{msg}"
        );
        // NULL array with a length
        assert_eq!((api.set_debug_logging)(i.c, 1, 2, std::ptr::null()), ERROR);
    }
    drop(i);
}
