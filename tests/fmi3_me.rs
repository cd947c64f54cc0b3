//! FMI 3.0 Model Exchange through the C ABI of this build's cdylib, against independent
//! routes: the derivatives are the FMI 2.0 Model Exchange ones bit for bit (the same
//! shared logic, reached through the other ABI); a fixed-step RK4 integration through
//! the FMI 3.0 functions meets the exact Co-Simulation steps; saved and serialized
//! states continue bit for bit and stay within their interface; bad vectors are refused
//! with a log line and change nothing.
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod common;

use common::abi::{EventInfo, Instance as Instance2, NX, library};
use common::abi3::*;
use railride::coach::{Input, IntegerParameter, N_CONTINUOUS_STATES};
use railride::fmi::variables::{Binding, table, table_with_time};
use railride::fmi3::machine::State;
use railride::model::parts::Axle;

fn vr_named(name: &str) -> u32 {
    table_with_time()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{name} is a variable"))
        .vr
}

/// The FMI 2.0 value reference of `name`.
fn vr2_named(name: &str) -> u32 {
    table().iter().find(|v| v.name == name).unwrap().vr
}

/// What fmi3UpdateDiscreteStates says: (values of the states changed, next event time).
fn update(api: &Api3, c: I) -> (bool, f64) {
    let (mut again, mut term, mut nom, mut val, mut def, mut next) =
        (true, true, true, false, false, f64::NAN);
    // SAFETY: a live instance and writable flags.
    let s = unsafe {
        (api.update_discrete_states)(
            c, &mut again, &mut term, &mut nom, &mut val, &mut def, &mut next,
        )
    };
    assert_eq!(s, OK);
    assert!(!again && !term && !nom && def);
    (val, next)
}

/// An ME instance with the track `source`, initialized and in continuous-time mode;
/// returns it with the next event time.
fn me_running(api: &Api3, source: i64) -> (Instance3<'_>, f64) {
    let i = Instance3::new_me(api);
    let src = vr3(Binding::Integer(IntegerParameter::TrackSource));
    // SAFETY: the FMI calling sequence on a live instance.
    unsafe {
        assert_eq!((api.set_int64)(i.c, &src, 1, &source, 1), OK);
        assert_eq!((api.enter)(i.c, false, 0.0, 0.0, false, 0.0), OK);
        assert_eq!((api.exit)(i.c), OK);
    }
    let (_, next) = update(api, i.c);
    // SAFETY: as above.
    assert_eq!(unsafe { (api.enter_continuous_time_mode)(i.c) }, OK);
    (i, next)
}

/// f(t, x) through the FMI 3.0 functions.
fn f3(api: &Api3, c: I, t: f64, x: &[f64], dx: &mut [f64]) {
    // SAFETY: a live instance in continuous-time mode, vectors of nx.
    unsafe {
        assert_eq!((api.set_time)(c, t), OK);
        assert_eq!((api.set_continuous_states)(c, x.as_ptr(), x.len()), OK);
        assert_eq!((api.get_derivatives)(c, dx.as_mut_ptr(), dx.len()), OK);
    }
}

/// A host's fixed-step RK4 loop of `n` steps of `h` from the instance's current time
/// `t`, with the time events the FMU announces; `next` is the next event time. Returns
/// `probe` after every step, the final time and the next event time.
fn rk4(
    api: &Api3,
    c: I,
    mut t: f64,
    mut next: f64,
    h: f64,
    n: usize,
    probe: u32,
) -> (Vec<f64>, f64, f64) {
    let mut x = vec![0.0; N_CONTINUOUS_STATES];
    let (mut k1, mut k2, mut k3, mut k4) = (x.clone(), x.clone(), x.clone(), x.clone());
    let mut tmp = x.clone();
    let mut out = Vec::with_capacity(n);
    // SAFETY: a live instance.
    assert_eq!(
        unsafe { (api.get_continuous_states)(c, x.as_mut_ptr(), x.len()) },
        OK
    );
    for _ in 0..n {
        let mut t1 = t + h;
        if (t1 - next).abs() < 1e-9 * h.max(1.0) || t1 > next {
            t1 = next;
        }
        let hh = t1 - t;
        f3(api, c, t, &x, &mut k1);
        for j in 0..x.len() {
            tmp[j] = x[j] + 0.5 * hh * k1[j];
        }
        f3(api, c, t + 0.5 * hh, &tmp, &mut k2);
        for j in 0..x.len() {
            tmp[j] = x[j] + 0.5 * hh * k2[j];
        }
        f3(api, c, t + 0.5 * hh, &tmp, &mut k3);
        for j in 0..x.len() {
            tmp[j] = x[j] + hh * k3[j];
        }
        f3(api, c, t1, &tmp, &mut k4);
        for j in 0..x.len() {
            x[j] += hh / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        t = t1;
        let (mut enter, mut term) = (false, true);
        // SAFETY: as above.
        unsafe {
            assert_eq!((api.set_time)(c, t), OK);
            assert_eq!((api.set_continuous_states)(c, x.as_ptr(), x.len()), OK);
            assert_eq!(
                (api.completed_integrator_step)(c, true, &mut enter, &mut term),
                OK
            );
        }
        assert!(!term);
        if enter || t >= next {
            // SAFETY: as above.
            assert_eq!(unsafe { (api.enter_event_mode)(c) }, OK);
            let (changed, n) = update(api, c);
            next = n;
            // SAFETY: as above.
            unsafe {
                if changed {
                    assert_eq!((api.get_continuous_states)(c, x.as_mut_ptr(), x.len()), OK);
                }
                assert_eq!((api.enter_continuous_time_mode)(c), OK);
            }
        }
        let mut y = f64::NAN;
        // SAFETY: as above.
        assert_eq!(unsafe { (api.get_float64)(c, &probe, 1, &mut y, 1) }, OK);
        out.push(y);
    }
    (out, t, next)
}

fn rms_relative(a: &[f64], b: &[f64]) -> f64 {
    let d: f64 = a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum();
    let r: f64 = b.iter().map(|y| y * y).sum();
    (d / r).sqrt()
}

#[test]
fn derivatives_are_the_fmi2_model_exchange_ones_bit_for_bit() {
    let (api2, api3) = (library(), library3());
    let src2 = vr2_named("track.source");
    let src3 = vr3(Binding::Integer(IntegerParameter::TrackSource));
    let speed = vr_named("vehicle.speed");
    assert_eq!(speed, vr2_named("vehicle.speed"));
    let eta = vr3(Binding::Input(Input::AxleHeight(Axle::A2)));
    let mut compared = 0;
    for source in [1i32, 3, 4] {
        let a = Instance2::new_me(&api2);
        let b = Instance3::new_me(&api3);
        // SAFETY: the FMI calling sequences on live instances, vectors of nx.
        unsafe {
            assert_eq!((api2.set_integer)(a.c, &src2, 1, &source), 0);
            assert_eq!((api3.set_int64)(b.c, &src3, 1, &i64::from(source), 1), OK);
            assert_eq!((api2.set_real)(a.c, &speed, 1, &60.0), 0);
            assert_eq!((api3.set_float64)(b.c, &speed, 1, &60.0, 1), OK);
            assert_eq!((api2.setup_experiment)(a.c, 0, 0.0, 0.0, 0, 0.0), 0);
            assert_eq!((api2.enter)(a.c), 0);
            assert_eq!((api3.enter)(b.c, false, 0.0, 0.0, false, 0.0), OK);
            assert_eq!((api2.exit)(a.c), 0);
            assert_eq!((api3.exit)(b.c), OK);
            let mut info = EventInfo::default();
            assert_eq!((api2.new_discrete_states)(a.c, &mut info), 0);
            let (_, next) = update(&api3, b.c);
            assert_eq!(next.to_bits(), info.next_event_time.to_bits());
            assert_eq!((api2.enter_continuous_time_mode)(a.c), 0);
            assert_eq!((api3.enter_continuous_time_mode)(b.c), OK);
            let mut nominal = vec![0.0; NX];
            assert_eq!((api3.get_nominals)(b.c, nominal.as_mut_ptr(), NX), OK);
            let mut nominal2 = vec![0.0; NX];
            assert_eq!((api2.get_nominals)(a.c, nominal2.as_mut_ptr(), NX), 0);
            assert_eq!(nominal, nominal2);
            for k in 0..20 {
                let t = 0.173 * k as f64;
                // states away from the equilibrium, of the size of their nominals
                let x: Vec<f64> = (0..NX)
                    .map(|j| nominal[j] * ((j * 7 + k * 3) as f64).sin())
                    .collect();
                let u = 1e-3 * (0.9 * t).cos();
                let (mut da, mut db) = (vec![0.0; NX], vec![1.0; NX]);
                assert_eq!((api2.set_time)(a.c, t), 0);
                assert_eq!((api3.set_time)(b.c, t), OK);
                assert_eq!((api2.set_continuous_states)(a.c, x.as_ptr(), NX), 0);
                assert_eq!((api3.set_continuous_states)(b.c, x.as_ptr(), NX), OK);
                if source == 1 {
                    assert_eq!((api2.set_real)(a.c, &eta, 1, &u), 0);
                    assert_eq!((api3.set_float64)(b.c, &eta, 1, &u, 1), OK);
                }
                assert_eq!((api2.get_derivatives)(a.c, da.as_mut_ptr(), NX), 0);
                assert_eq!((api3.get_derivatives)(b.c, db.as_mut_ptr(), NX), OK);
                for j in 0..NX {
                    assert_eq!(
                        da[j].to_bits(),
                        db[j].to_bits(),
                        "source {source} state {j}"
                    );
                }
                assert!(db.iter().any(|d| *d != 0.0));
                let mut xb = vec![0.0; NX];
                assert_eq!((api3.get_continuous_states)(b.c, xb.as_mut_ptr(), NX), OK);
                assert_eq!(xb, x);
                let (mut ea, mut ta, mut eb, mut tb) = (0, 0, false, false);
                assert_eq!(
                    (api2.completed_integrator_step)(a.c, 1, &mut ea, &mut ta),
                    0
                );
                assert_eq!(
                    (api3.completed_integrator_step)(b.c, true, &mut eb, &mut tb),
                    OK
                );
                assert_eq!(ea != 0, eb);
                compared += NX;
            }
        }
    }
    assert_eq!(compared, 3 * 20 * NX);
}

#[test]
fn rk4_through_fmi3_model_exchange_meets_co_simulation() {
    let api = library3();
    let h = 1e-3;
    let n = 7000; // past the first block end at 5 s
    let probe = vr_named("comfort.aw_C");
    let (me, next) = me_running(&api, 3);
    assert_eq!(next, 5.0, "the first block ends at 5 s");
    let (y_me, t, _) = rk4(&api, me.c, 0.0, next, h, n, probe);
    assert!((t - n as f64 * h).abs() < 1e-9);
    let cs = Instance3::new(&api);
    let src = vr3(Binding::Integer(IntegerParameter::TrackSource));
    let mut y_cs = Vec::with_capacity(n);
    // SAFETY: the FMI calling sequence on a live instance.
    unsafe {
        assert_eq!((api.set_int64)(cs.c, &src, 1, &3, 1), OK);
        assert_eq!((api.enter)(cs.c, false, 0.0, 0.0, false, 0.0), OK);
        assert_eq!((api.exit)(cs.c), OK);
        for k in 0..n {
            assert_eq!(cs.step(k as f64 * h, h), OK);
            let mut y = f64::NAN;
            assert_eq!((api.get_float64)(cs.c, &probe, 1, &mut y, 1), OK);
            y_cs.push(y);
        }
    }
    let e = rms_relative(&y_me, &y_cs);
    println!(
        "RK4 at 1 ms through FMI 3.0 Model Exchange: rms-relative difference {e:.2e} from Co-Simulation"
    );
    assert!(e < 2e-3, "rms-relative difference {e}");
    assert!(y_cs.iter().any(|y| *y != 0.0));
}

#[test]
fn saved_and_serialized_states_continue_bit_for_bit_within_their_interface() {
    let api = library3();
    let h = 1e-3;
    let probe = vr_named("comfort.rms5_C");
    let (a, next) = me_running(&api, 4);
    let (_, t, next) = rk4(&api, a.c, 0.0, next, h, 2500, probe);
    let mut s: I = std::ptr::null_mut();
    let mut bytes = vec![0u8; 1 << 16];
    let mut size = 0;
    // SAFETY: live instances and states, buffers of the sizes given.
    unsafe {
        assert_eq!((api.get_state)(a.c, &mut s), OK);
        assert_eq!((api.state_size)(a.c, s, &mut size), OK);
        assert_eq!((api.serialize)(a.c, s, bytes.as_mut_ptr(), bytes.len()), OK);
    }
    // past the block end at 5 s
    let (first, ..) = rk4(&api, a.c, t, next, h, 3500, probe);
    // in memory, into the same instance
    // SAFETY: as above.
    unsafe {
        assert_eq!((api.set_state)(a.c, s), OK);
        assert_eq!((api.free_state)(a.c, &mut s), OK);
    }
    let (again, ..) = rk4(&api, a.c, t, next, h, 3500, probe);
    // serialized, into a fresh instance
    let b = Instance3::new_me(&api);
    let mut d: I = std::ptr::null_mut();
    // SAFETY: as above.
    unsafe {
        assert_eq!((api.deserialize)(b.c, bytes.as_ptr(), size, &mut d), OK);
        assert_eq!((api.set_state)(b.c, d), OK);
        assert_eq!((api.free_state)(b.c, &mut d), OK);
    }
    let (restored, ..) = rk4(&api, b.c, t, next, h, 3500, probe);
    for k in 0..first.len() {
        assert_eq!(first[k].to_bits(), again[k].to_bits(), "step {k}");
        assert_eq!(first[k].to_bits(), restored[k].to_bits(), "step {k}");
    }
    assert!(first.iter().any(|y| *y > 0.0));
    // a Co-Simulation state is refused by a Model Exchange instance, and back: as a
    // handle (fmi3SetFMUState) and as bytes (fmi3DeserializeFMUState, which creates no
    // state, as FMI 2.0's fmi2DeSerializeFMUstate refuses them)
    for (cs_saves, saved, this) in [
        (true, "CoSimulation", "ModelExchange"),
        (false, "ModelExchange", "CoSimulation"),
    ] {
        let want = format!("saved by a {saved} instance, this is a {this} instance");
        for (f, as_bytes) in [
            ("fmi3SetFMUState", false),
            ("fmi3DeserializeFMUState", true),
        ] {
            let cs = Instance3::in_state(&api, State::StepMode);
            let me = Instance3::in_state_me(&api, State::EventMode);
            let (from, into) = if cs_saves { (&cs, &me) } else { (&me, &cs) };
            let (mut s, mut none): (I, I) = (std::ptr::null_mut(), std::ptr::null_mut());
            // SAFETY: as above.
            unsafe {
                assert_eq!((api.get_state)(from.c, &mut s), OK);
                if as_bytes {
                    let mut size = 0;
                    assert_eq!((api.state_size)(from.c, s, &mut size), OK);
                    let mut bytes = vec![0u8; size];
                    assert_eq!((api.serialize)(from.c, s, bytes.as_mut_ptr(), size), OK);
                    assert_eq!(
                        (api.deserialize)(into.c, bytes.as_ptr(), size, &mut none),
                        ERROR
                    );
                    assert!(none.is_null(), "{f} created a state");
                } else {
                    assert_eq!((api.set_state)(into.c, s), ERROR);
                }
                assert_eq!((api.free_state)(from.c, &mut s), OK);
            }
            let refusal = format!("{f}: serialized FMU state rejected: it was {want}");
            assert!(
                into.messages().iter().any(|m| m == &refusal),
                "{f}: {:?}",
                into.messages()
            );
        }
    }
}

#[test]
fn bad_vectors_are_refused_with_a_log_line_and_change_nothing() {
    let api = library3();
    type Call = fn(&Api3, I, &mut [f64]) -> std::ffi::c_int;
    let cases: [(&str, Call, &str); 10] = [
        (
            "nx",
            |a, c, x| unsafe { (a.set_continuous_states)(c, x.as_ptr(), NX - 1) },
            "nContinuousStates = 41",
        ),
        (
            "nx",
            |a, c, x| unsafe { (a.get_derivatives)(c, x.as_mut_ptr(), NX + 1) },
            "nContinuousStates = 43",
        ),
        (
            "nx",
            |a, c, x| unsafe { (a.get_continuous_states)(c, x.as_mut_ptr(), 0) },
            "nContinuousStates = 0",
        ),
        (
            "nx",
            |a, c, x| unsafe { (a.get_nominals)(c, x.as_mut_ptr(), 1) },
            "nContinuousStates = 1",
        ),
        (
            "ni",
            |a, c, x| unsafe { (a.get_event_indicators)(c, x.as_mut_ptr(), 1) },
            "nEventIndicators = 1",
        ),
        (
            "null",
            |a, c, _| unsafe { (a.set_continuous_states)(c, std::ptr::null(), NX) },
            "continuousStates",
        ),
        (
            "null",
            |a, c, _| unsafe { (a.get_derivatives)(c, std::ptr::null_mut(), NX) },
            "derivatives",
        ),
        (
            "null",
            |a, c, _| unsafe { (a.n_continuous_states)(c, std::ptr::null_mut()) },
            "nContinuousStates",
        ),
        (
            "nan",
            |a, c, x| {
                let mut y = x.to_vec();
                y[7] = f64::NAN;
                unsafe { (a.set_continuous_states)(c, y.as_ptr(), NX) }
            },
            "NaN",
        ),
        (
            // the adjoint's seeds (one per unknown) are checked as the directional
            // derivative's are
            "seed",
            |a, c, _| {
                let (der, z) = (vr_named("der(states.z_c)"), vr_named("states.z_c"));
                let mut y = 0.0;
                unsafe { (a.adjoint)(c, &der, 1, &z, 1, &f64::NAN, 1, &mut y, 1) }
            },
            "fmi3GetAdjointDerivative: seed of der(states.z_c) = NaN is not allowed",
        ),
    ];
    for (what, call, needle) in cases {
        let (i, _) = me_running(&api, 3);
        let mut x = vec![0.0; NX];
        let (mut before, mut after) = (vec![0.0; NX], vec![0.0; NX]);
        // SAFETY: a live instance, vectors of nx.
        unsafe {
            assert_eq!(
                (api.get_continuous_states)(i.c, before.as_mut_ptr(), NX),
                OK
            );
            x.copy_from_slice(&before);
            for v in &mut x {
                *v += 1e-3;
            }
            i.log.lock().unwrap().clear();
            assert_eq!(call(&api, i.c, &mut x), ERROR, "{what} {needle}");
            // in Error the states can still be read: unchanged
            assert_eq!((api.get_continuous_states)(i.c, after.as_mut_ptr(), NX), OK);
        }
        let log = i.messages();
        assert!(log.iter().any(|m| m.contains(needle)), "{what}: {log:?}");
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(
            bits(&before),
            bits(&after),
            "{what} {needle} changed the states"
        );
    }
    // a CS-only call on an ME instance names the interface
    let i = Instance3::in_state_me(&api, State::EventMode);
    assert_eq!(i.step(0.0, 1e-3), ERROR);
    assert!(
        i.messages()
            .iter()
            .any(|m| m.contains("fmi3DoStep is a CoSimulation function")),
        "{:?}",
        i.messages()
    );
    // the sizes
    let (mut nx, mut ni) = (0usize, 9usize);
    let i = Instance3::new_me(&api);
    // SAFETY: a live instance, writable sizes.
    unsafe {
        assert_eq!((api.n_continuous_states)(i.c, &mut nx), OK);
        assert_eq!((api.n_event_indicators)(i.c, &mut ni), OK);
    }
    assert_eq!((nx, ni), (NX, 0));
}
