//! The FMI 3.0 C ABI loaded with libloading from the packaged railride-fmi3.fmu:
//! the same answers as the FMI 2.0 FMU bit for bit, every function in every reachable
//! state against the one legality table (`railride::fmi3::machine::LEGAL`), what is not
//! offered refused with its reason, saved and serialized states, corrupt states,
//! derivatives and dependencies, many instances on many threads. The loaders are in
//! `tests/common/abi.rs` and `tests/common/abi3.rs`.
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod common;

use common::abi::{Instance as Instance2, library, vr as vr2};
use common::abi3::*;
use railride::coach::{Input, IntegerParameter, Parameter};
use railride::fmi::variables::{Binding, Causality, table, table_with_time};
use railride::fmi3::machine::{Function, Interface, State};
use railride::model::parts::{Axle, Bogie};
use std::ffi::c_int;

/// Every Real output's value reference (the same in both FMUs).
fn outputs() -> Vec<u32> {
    table()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.vr)
        .collect()
}

/// One ride through both FMUs: `setup` sets parameters on both before initialization
/// (fmi2 integer, fmi3 integer value reference and value), `inputs(k, t)` the inputs of
/// step k; every output after every step is compared bit for bit. Returns the number of
/// values compared.
fn same_answers(
    source: i32,
    reals: &[(u32, f64)],
    steps: usize,
    step_size: impl Fn(usize) -> f64,
    inputs: impl Fn(usize, f64) -> Vec<(u32, f64)>,
) -> usize {
    let api2 = library();
    let api3 = library3();
    let a = Instance2::new(&api2);
    let b = Instance3::new(&api3);
    let source_vr = vr2(Binding::Integer(IntegerParameter::TrackSource));
    assert_eq!(
        source_vr,
        vr3(Binding::Integer(IntegerParameter::TrackSource))
    );
    let outs = outputs();
    let (mut ya, mut yb) = (vec![0.0; outs.len()], vec![0.0; outs.len()]);
    let mut compared = 0;
    // SAFETY: live instances, valid pointers and lengths throughout.
    unsafe {
        assert_eq!((api2.set_integer)(a.c, &source_vr, 1, &source), 0);
        assert_eq!(
            (api3.set_int64)(b.c, &source_vr, 1, &i64::from(source), 1),
            OK
        );
        for (vr, v) in reals {
            assert_eq!((api2.set_real)(a.c, vr, 1, v), 0);
            assert_eq!((api3.set_float64)(b.c, vr, 1, v, 1), OK);
        }
        assert_eq!((api2.setup_experiment)(a.c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!((api2.enter)(a.c), 0);
        assert_eq!((api3.enter)(b.c, false, 0.0, 0.0, false, 0.0), OK);
        for (vr, v) in inputs(0, 0.0) {
            assert_eq!((api2.set_real)(a.c, &vr, 1, &v), 0);
            assert_eq!((api3.set_float64)(b.c, &vr, 1, &v, 1), OK);
        }
        assert_eq!((api2.exit)(a.c), 0);
        assert_eq!((api3.exit)(b.c), OK);
        let mut t = 0.0;
        for k in 0..steps {
            for (vr, v) in inputs(k, t) {
                assert_eq!((api2.set_real)(a.c, &vr, 1, &v), 0);
                assert_eq!((api3.set_float64)(b.c, &vr, 1, &v, 1), OK);
            }
            let h = step_size(k);
            assert_eq!((api2.do_step)(a.c, t, h, 1), 0);
            assert_eq!(b.step(t, h), OK);
            t += h;
            let n = outs.len();
            assert_eq!((api2.get_real)(a.c, outs.as_ptr(), n, ya.as_mut_ptr()), 0);
            assert_eq!(
                (api3.get_float64)(b.c, outs.as_ptr(), n, yb.as_mut_ptr(), n),
                OK
            );
            for (i, (x, y)) in ya.iter().zip(&yb).enumerate() {
                assert_eq!(x.to_bits(), y.to_bits(), "output {} at step {k}", outs[i]);
            }
            compared += n;
        }
    }
    drop((a, b));
    compared
}

#[test]
fn random_rail_60_s_equals_the_fmi2_fmu_bit_for_bit() {
    let speed = vr2(Binding::Parameter(Parameter::Speed));
    let n = same_answers(4, &[(speed, 250.0 / 3.6)], 60_000, |_| 1e-3, |_, _| vec![]);
    assert_eq!(n, 60_000 * outputs().len());
}

#[test]
fn harmonic_axle_inputs_with_variable_steps_equal_the_fmi2_fmu_bit_for_bit() {
    let leads = common::axle_leads_s(&common::vehicle(), common::SPEED_M_PER_S);
    let etas: Vec<u32> = Axle::ALL
        .iter()
        .map(|a| vr2(Binding::Input(Input::AxleHeight(*a))))
        .collect();
    let factor = vr2(Binding::Input(Input::DampingFactor(Bogie::B1)));
    let force = vr2(Binding::Input(Input::Force(Bogie::B2)));
    let zeta = vr2(Binding::Parameter(Parameter::ZetaC));
    let omega = 2.0 * std::f64::consts::PI * 2.0;
    let n = same_answers(
        1,
        &[(zeta, 0.2)],
        20_000,
        |k| if k % 3 == 2 { 2e-3 } else { 1e-3 },
        |k, t| {
            let mut u: Vec<(u32, f64)> = etas
                .iter()
                .zip(leads)
                .map(|(vr, lead)| (*vr, 1e-3 * (omega * (t + lead)).sin()))
                .collect();
            u.push((factor, 1.0 + 0.5 * (0.3 * t).sin()));
            u.push((force, if k % 1000 < 500 { 0.0 } else { 500.0 }));
            u
        },
    );
    assert!(n > 0);
}

#[test]
fn every_function_in_every_reachable_state_follows_the_legality_table() {
    let api = library3();
    let mut cases = 0;
    for interface in [Interface::CoSimulation, Interface::ModelExchange] {
        let reachable: Vec<State> = State::of(interface)
            .iter()
            .copied()
            .filter(|s| *s != State::Fatal)
            .collect();
        // a state saved by the same interface (the other's is refused, tested below)
        let running = match interface {
            Interface::CoSimulation => State::StepMode,
            Interface::ModelExchange => State::EventMode,
        };
        let saver = Instance3::in_state_of(&api, interface, running);
        let mut saved: I = std::ptr::null_mut();
        // SAFETY: a live instance and a valid slot.
        assert_eq!(unsafe { (api.get_state)(saver.c, &mut saved) }, OK);
        for state in reachable {
            for f in Function::all() {
                let mut i = Instance3::in_state_of(&api, interface, state);
                let status = call3(&mut i, f, saved);
                let refused = f
                    .refusal(interface, state)
                    .is_some_and(|why| i.messages().iter().any(|m| m == &why));
                if f.allowed_in(interface, state) {
                    assert!(
                        !refused && status == OK,
                        "{f:?} in {interface:?} {state:?}: status {status}, log {:?}",
                        i.messages()
                    );
                } else {
                    assert!(
                        refused && status == ERROR,
                        "{f:?} in {interface:?} {state:?}: status {status}, log {:?}",
                        i.messages()
                    );
                }
                cases += 1;
            }
        }
        // SAFETY: the state is live and freed once.
        assert_eq!(unsafe { (api.free_state)(saver.c, &mut saved) }, OK);
        drop(saver);
    }
    // 5 Co-Simulation states, 6 Model Exchange states
    assert_eq!(cases, 11 * railride::fmi3::machine::N_FUNCTIONS);
}

#[test]
fn bad_instantiations_and_scheduled_execution_give_null_with_a_log_line() {
    let api = library3();
    let log: Box<Log> = Box::default();
    let env = &*log as *const Log as *mut std::ffi::c_void;
    // SAFETY: valid strings; the logger environment outlives the calls.
    unsafe {
        let t = token().as_ptr();
        // Model Exchange refuses a wrong token
        let me = (api.instantiate_me)(
            c"m".as_ptr(),
            c"{x}".as_ptr(),
            std::ptr::null(),
            false,
            false,
            env,
            Some(record),
        );
        assert!(me.is_null());
        let null = std::ptr::null::<std::ffi::c_char>();
        let nv = std::ptr::null::<std::ffi::c_void>();
        let se = (api.instantiate_se)(
            c"s".as_ptr(),
            t,
            null,
            false,
            false,
            env,
            Some(record),
            nv,
            nv,
            nv,
        );
        assert!(se.is_null());
        // and a Co-Simulation instance refuses a wrong token, Event Mode and a NULL name
        let wrong = (api.instantiate)(
            c"c".as_ptr(),
            c"{x}".as_ptr(),
            null,
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            env,
            Some(record),
            nv,
        );
        assert!(wrong.is_null());
        let events = (api.instantiate)(
            c"c".as_ptr(),
            t,
            null,
            false,
            false,
            true,
            false,
            std::ptr::null(),
            0,
            env,
            Some(record),
            nv,
        );
        assert!(events.is_null());
        let unnamed = (api.instantiate)(
            std::ptr::null(),
            t,
            null,
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            env,
            Some(record),
            nv,
        );
        assert!(unnamed.is_null());
        // a NULL logger is allowed in FMI 3.0
        let quiet = (api.instantiate)(
            c"q".as_ptr(),
            t,
            null,
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            nv,
        );
        assert!(!quiet.is_null());
        assert_eq!((api.enter_event_mode)(quiet), ERROR);
        (api.free_instance)(quiet);
        let quiet_me = (api.instantiate_me)(
            c"q".as_ptr(),
            t,
            null,
            false,
            false,
            std::ptr::null_mut(),
            None,
        );
        assert!(!quiet_me.is_null());
        (api.free_instance)(quiet_me);
        assert_eq!(
            std::ffi::CStr::from_ptr((api.get_version)())
                .to_str()
                .unwrap(),
            "3.0"
        );
    }
    let log = log.lock().unwrap();
    let messages: Vec<&str> = log.iter().map(|(_, _, m)| m.as_str()).collect();
    assert_eq!(messages.len(), 5, "{messages:?}");
    assert!(
        messages[0]
            .starts_with("fmi3InstantiateModelExchange: instantiationToken {x} does not match"),
        "{}",
        messages[0]
    );
    assert!(
        messages[1].contains("no Scheduled Execution"),
        "{}",
        messages[1]
    );
    assert!(messages[2].contains("does not match"), "{}", messages[2]);
    assert!(messages[3].contains("no Event Mode"), "{}", messages[3]);
    assert!(
        messages[4].contains("instanceName is NULL"),
        "{}",
        messages[4]
    );
    assert!(
        log.iter()
            .all(|(s, c, _)| *s == ERROR && c == "logStatusError")
    );
}

/// Steps `i` from `t` by `n` steps of 1 ms with a changing axle input; returns the time.
fn ride(i: &Instance3, t0: f64, n: usize) -> f64 {
    let eta = vr3(Binding::Input(Input::AxleHeight(Axle::A1)));
    let mut t = t0;
    for _ in 0..n {
        let v = 1e-3 * (7.0 * t).sin();
        // SAFETY: a live instance.
        assert_eq!(unsafe { (i.api.set_float64)(i.c, &eta, 1, &v, 1) }, OK);
        assert_eq!(i.step(t, 1e-3), OK);
        t += 1e-3;
    }
    t
}

fn read_outputs(i: &Instance3) -> Vec<u64> {
    let outs = outputs();
    let mut y = vec![0.0; outs.len()];
    // SAFETY: a live instance, lengths match.
    let s = unsafe { (i.api.get_float64)(i.c, outs.as_ptr(), outs.len(), y.as_mut_ptr(), y.len()) };
    assert_eq!(s, OK);
    y.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn saved_and_serialized_states_continue_bit_for_bit_and_corrupt_ones_change_nothing() {
    let api = library3();
    let a = Instance3::in_state(&api, State::StepMode);
    let b = Instance3::in_state(&api, State::StepMode);
    let source = vr3(Binding::Integer(IntegerParameter::TrackSource));
    // SAFETY: valid pointers and lengths throughout.
    unsafe {
        let t = ride(&a, 0.0, 300);
        let mut state: I = std::ptr::null_mut();
        assert_eq!((api.get_state)(a.c, &mut state), OK);
        let mut size = 0;
        assert_eq!((api.state_size)(a.c, state, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!((api.serialize)(a.c, state, bytes.as_mut_ptr(), size), OK);
        assert_eq!(&bytes[..8], b"RRFMU3ST");
        // too small a buffer is refused
        assert_eq!(
            (api.serialize)(a.c, state, bytes.as_mut_ptr(), size - 1),
            ERROR
        );
        assert_eq!((api.set_state)(a.c, state), OK);
        let t_end = ride(&a, t, 200);
        let expected = read_outputs(&a);
        // the state restores into another instance, in memory and deserialized
        assert_eq!((api.set_state)(b.c, state), OK);
        assert_eq!(ride(&b, t, 200), t_end);
        assert_eq!(read_outputs(&b), expected);
        let mut copy: I = std::ptr::null_mut();
        assert_eq!((api.deserialize)(b.c, bytes.as_ptr(), size, &mut copy), OK);
        assert_eq!((api.set_state)(b.c, copy), OK);
        ride(&b, t, 200);
        assert_eq!(read_outputs(&b), expected);
        // corrupt bytes (a flipped bit every 97 bytes, truncations) are refused and
        // leave the instance as it was: it continues like the uncorrupted run
        assert_eq!((api.set_state)(b.c, state), OK);
        let mut refused = 0;
        for k in (0..size).step_by(97) {
            let mut bad = bytes.clone();
            bad[k] ^= 1 << (k % 8);
            let mut p: I = std::ptr::null_mut();
            assert_eq!((api.deserialize)(b.c, bad.as_ptr(), size, &mut p), ERROR);
            assert!(p.is_null());
            assert_eq!(
                (api.set_state)(b.c, state),
                OK,
                "recovered from the Error state"
            );
            refused += 1;
        }
        for len in [0, 1, 15, 16, size / 2, size - 1] {
            let mut p: I = std::ptr::null_mut();
            assert_eq!((api.deserialize)(b.c, bytes.as_ptr(), len, &mut p), ERROR);
            assert_eq!((api.set_state)(b.c, state), OK);
            refused += 1;
        }
        assert!(refused > size / 97);
        ride(&b, t, 200);
        assert_eq!(read_outputs(&b), expected);
        // an FMI 2.0 state is another FMU's: refused by its magic
        let mut fmi2 = bytes.clone();
        fmi2[..8].copy_from_slice(b"RRFMU2ST");
        let mut p: I = std::ptr::null_mut();
        assert_eq!((api.deserialize)(b.c, fmi2.as_ptr(), size, &mut p), ERROR);
        assert!(
            b.messages()
                .iter()
                .any(|m| m.contains("does not start with RRFMU3ST"))
        );
        // a state saved before initialization restores into Instantiated, where fixed
        // parameters can be set again
        let fresh = Instance3::new(&api);
        let mut early: I = std::ptr::null_mut();
        assert_eq!((api.get_state)(fresh.c, &mut early), OK);
        assert_eq!((api.set_state)(a.c, early), OK);
        assert_eq!((api.set_int64)(a.c, &source, 1, &4, 1), OK);
        for s in [&mut state, &mut copy, &mut early] {
            assert_eq!((api.free_state)(a.c, s), OK);
            assert!(s.is_null());
        }
    }
    drop((a, b));
}

#[test]
fn directional_and_adjoint_derivatives_are_exact_transposes_and_equal_the_fmi2_ones() {
    let api2 = library();
    let api3 = library3();
    let a = Instance2::in_state(&api2, railride::fmi2::machine::State::StepComplete);
    let b = Instance3::in_state(&api3, State::StepMode);
    let unknowns = outputs();
    let knowns: Vec<u32> = table()
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.vr)
        .collect();
    let (nu, nk) = (unknowns.len(), knowns.len());
    ride(&b, 0.0, 100);
    // SAFETY: valid pointers and lengths throughout.
    unsafe {
        let eta = vr3(Binding::Input(Input::AxleHeight(Axle::A1)));
        let mut t = 0.0_f64;
        for _ in 0..100 {
            let v = 1e-3 * (7.0 * t).sin();
            assert_eq!((api2.set_real)(a.c, &eta, 1, &v), 0);
            assert_eq!((api2.do_step)(a.c, t, 1e-3, 1), 0);
            t += 1e-3;
        }
        // the Jacobian column by column from both FMUs
        let mut jacobian = vec![vec![0.0; nu]; nk];
        for (j, known) in knowns.iter().enumerate() {
            let mut col2 = vec![0.0; nu];
            assert_eq!(
                (api2.directional)(
                    a.c,
                    unknowns.as_ptr(),
                    nu,
                    known,
                    1,
                    &1.0,
                    col2.as_mut_ptr()
                ),
                0
            );
            let col3 = &mut jacobian[j];
            assert_eq!(
                (api3.directional)(
                    b.c,
                    unknowns.as_ptr(),
                    nu,
                    known,
                    1,
                    &1.0,
                    1,
                    col3.as_mut_ptr(),
                    nu
                ),
                OK
            );
            assert_eq!(col2, *col3, "column of {known}");
        }
        assert!(jacobian.iter().flatten().any(|x| *x != 0.0));
        // the adjoint with each unit seed is a row of the same Jacobian
        for (i, unknown) in unknowns.iter().enumerate() {
            let mut row = vec![0.0; nk];
            assert_eq!(
                (api3.adjoint)(
                    b.c,
                    unknown,
                    1,
                    knowns.as_ptr(),
                    nk,
                    &1.0,
                    1,
                    row.as_mut_ptr(),
                    nk
                ),
                OK
            );
            for j in 0..nk {
                assert_eq!(row[j], jacobian[j][i], "d {unknown} / d {}", knowns[j]);
            }
        }
        // mismatched lengths and non-inputs are refused
        let mut r = [0.0; 2];
        assert_eq!(
            (api3.directional)(
                b.c,
                unknowns.as_ptr(),
                1,
                knowns.as_ptr(),
                1,
                [1.0, 1.0].as_ptr(),
                2,
                r.as_mut_ptr(),
                1
            ),
            ERROR
        );
    }
    drop((a, b));
}

#[test]
fn variable_dependencies_are_those_of_the_model_description() {
    let api = library3();
    let i = Instance3::in_state(&api, State::StepMode);
    let md =
        std::fs::read_to_string(common::root().join("modelDescription/fmi3/modelDescription.xml"))
            .unwrap();
    let mut listed = 0;
    for line in md.lines().filter(|l| {
        let l = l.trim_start();
        l.starts_with("<Output ") || l.starts_with("<ContinuousStateDerivative ")
    }) {
        let attr = |name: &str| {
            let start = line
                .find(&format!("{name}=\""))
                .map(|k| k + name.len() + 2)?;
            Some(line[start..].split('"').next().unwrap().to_string())
        };
        let vr: u32 = attr("valueReference").unwrap().parse().unwrap();
        let expected: Vec<u32> = attr("dependencies")
            .unwrap()
            .split_whitespace()
            .map(|d| d.parse().unwrap())
            .collect();
        let mut n = usize::MAX;
        // SAFETY: a live instance, arrays of n elements.
        unsafe {
            assert_eq!((api.n_dependencies)(i.c, vr, &mut n), OK);
            assert_eq!(n, expected.len(), "output {vr}");
            let (mut de, mut v, mut e) = (vec![9usize; n], vec![0u32; n], vec![9usize; n]);
            let mut k: Vec<c_int> = vec![0; n];
            let s = (api.dependencies)(
                i.c,
                vr,
                de.as_mut_ptr(),
                v.as_mut_ptr(),
                e.as_mut_ptr(),
                k.as_mut_ptr(),
                n,
            );
            assert_eq!(s, OK);
            assert_eq!(v, expected);
            assert!(de.iter().chain(&e).all(|x| *x == 0));
            assert!(k.iter().all(|x| *x == 5), "fmi3Dependent");
        }
        listed += 1;
    }
    assert_eq!(
        listed,
        outputs().len() + railride::coach::N_CONTINUOUS_STATES,
        "every output and state derivative"
    );
    // a parameter has no dependencies to report
    let zeta = vr3(Binding::Parameter(Parameter::ZetaC));
    let mut n = 0;
    // SAFETY: as above.
    assert_eq!(unsafe { (api.n_dependencies)(i.c, zeta, &mut n) }, ERROR);
    drop(i);
}

#[test]
fn time_is_the_independent_variable_and_cannot_be_set() {
    let api = library3();
    let i = Instance3::in_state(&api, State::StepMode);
    let time = vr3(Binding::Time);
    // after the variables of both interfaces, before the continuous states
    let common = table()
        .iter()
        .filter(|v| v.causality != Causality::Local)
        .count();
    assert_eq!(time as usize, common);
    assert_eq!(table_with_time().len(), table().len() + 1);
    let t = ride(&i, 0.0, 250);
    let mut now = 0.0;
    // SAFETY: a live instance.
    unsafe {
        assert_eq!((api.get_float64)(i.c, &time, 1, &mut now, 1), OK);
        assert_eq!(now, t);
        assert_eq!((api.set_float64)(i.c, &time, 1, &0.0, 1), ERROR);
    }
    assert!(
        i.messages()
            .iter()
            .any(|m| m.contains("time (value reference 78) is the independent variable")),
        "{:?}",
        i.messages()
    );
    drop(i);
}

#[test]
fn many_instances_on_many_threads_equal_one_after_another() {
    let api = library3();
    let run = |k: usize| {
        let i = Instance3::in_state(&api, State::StepMode);
        let factor = vr3(Binding::Input(Input::DampingFactor(Bogie::B2)));
        // SAFETY: a live instance.
        assert_eq!(
            unsafe { (api.set_float64)(i.c, &factor, 1, &(0.5 + k as f64 * 0.1), 1) },
            OK
        );
        ride(&i, 0.0, 400);
        read_outputs(&i)
    };
    let serial: Vec<Vec<u64>> = (0..16).map(run).collect();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..4)
            .map(|t| {
                s.spawn(move || {
                    (0..4)
                        .map(|j| (4 * t + j, run(4 * t + j)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        let mut all: Vec<(usize, Vec<u64>)> = handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect();
        all.sort_by_key(|(k, _)| *k);
        all.into_iter().map(|(_, y)| y).collect()
    });
    assert_eq!(serial, parallel);
}
