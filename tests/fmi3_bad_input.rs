//! Bad input through the FMI 3.0 C ABI, generated from tables (one row per case), as
//! `tests/abi_bad_input.rs` does for FMI 2.0: NaN, infinite and out-of-range values of
//! every settable Float64, Int32 and Int64 variable, fixed parameters after
//! initialization, outputs and `time`, unknown value references, references of another
//! base type, duplicates, a valid value beside a bad one, `nValues` that do not match,
//! NULL arrays, bad experiments, steps, derivative orders, seeds, dependency queries,
//! unknown log categories and bad FMU states.
//!
//! Every row checks: the status is fmi3Error; the last `logStatusError` line names the
//! problem; nothing changed (every variable read before and after, in the Error state
//! where reading is allowed for debugging); and both `fmi3SetFMUState` with a state
//! saved before the bad call and `fmi3Reset` plus the same setup give bit for bit the
//! results of a run that never saw it.
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod common;

use common::abi3::*;
use railride::fmi::variables::{Causality, VarType, Variability, Variable, table_with_time};
use railride::fmi3::machine::State;
use std::ffi::c_int;

/// Where in the run a bad call comes.
#[derive(Debug, Clone, Copy, PartialEq)]
enum At {
    Instantiated,
    Init,
    Stepping,
}

const ALL_AT: [At; 3] = [At::Instantiated, At::Init, At::Stepping];
const PRE_STEPS: usize = 50;
const STEPS: usize = 150;
const H: f64 = 1e-3;

type Call = Box<dyn Fn(&Api3, I) -> c_int>;

struct Case {
    what: String,
    at: At,
    expect: String,
    call: Call,
}

fn case(what: impl Into<String>, at: At, expect: impl Into<String>, call: Call) -> Case {
    Case {
        what: what.into(),
        at,
        expect: expect.into(),
        call,
    }
}

fn vars() -> Vec<Variable> {
    table_with_time()
}

fn named(name: &str) -> u32 {
    vars().iter().find(|v| v.name == name).unwrap().vr
}

/// Every variable's value, as bits (readable from Initialization Mode on).
fn read_all(i: &Instance3) -> Vec<u64> {
    let vars = vars();
    let reals: Vec<u32> = vars
        .iter()
        .filter(|v| v.var_type == VarType::Real)
        .map(|v| v.vr)
        .collect();
    let seed = named("track.seed");
    let source = named("track.source");
    let mut y = vec![0.0; reals.len()];
    let (mut s32, mut s64) = (0i32, 0i64);
    // SAFETY: a live instance, lengths match.
    unsafe {
        assert_eq!(
            (i.api.get_float64)(i.c, reals.as_ptr(), reals.len(), y.as_mut_ptr(), y.len()),
            OK
        );
        assert_eq!((i.api.get_int32)(i.c, &seed, 1, &mut s32, 1), OK);
        assert_eq!((i.api.get_int64)(i.c, &source, 1, &mut s64, 1), OK);
    }
    let mut bits: Vec<u64> = y.iter().map(|x| x.to_bits()).collect();
    bits.extend([s32 as u64, s64 as u64]);
    bits
}

/// Steps `from..to` with a changing axle input and a damping factor in steps.
fn steps(i: &Instance3, from: usize, to: usize) {
    let (eta, factor) = (named("track.eta_1"), named("suspension.damping_factor_1"));
    for k in from..to {
        let t = k as f64 * H;
        // three damping levels: each is discretised once, then found in the cache
        let u = [1e-3 * (9.0 * t).sin(), 1.0 + 0.3 * ((k / 50) % 3) as f64];
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                (i.api.set_float64)(i.c, [eta, factor].as_ptr(), 2, u.as_ptr(), 2),
                OK
            );
        }
        assert_eq!(i.step(t, H), OK, "step {k}");
    }
}

/// Brings a fresh instance to `at`.
fn drive(i: &Instance3, at: At) {
    // SAFETY: the FMI calling sequence on a live instance.
    unsafe {
        if at != At::Instantiated {
            assert_eq!((i.api.enter)(i.c, false, 0.0, 0.0, true, 10.0), OK);
        }
        if at == At::Stepping {
            assert_eq!((i.api.exit)(i.c), OK);
            steps(i, 0, PRE_STEPS);
        }
    }
}

/// From `at` to the end of the run; every variable at the end.
fn finish(i: &Instance3, at: At) -> Vec<u64> {
    // SAFETY: as in `drive`.
    unsafe {
        if at == At::Instantiated {
            assert_eq!((i.api.enter)(i.c, false, 0.0, 0.0, true, 10.0), OK);
        }
        if at != At::Stepping {
            assert_eq!((i.api.exit)(i.c), OK);
            steps(i, 0, PRE_STEPS);
        }
    }
    steps(i, PRE_STEPS, STEPS);
    read_all(i)
}

fn set_f64(vrs: Vec<u32>, values: Vec<f64>) -> Call {
    Box::new(move |a, c| {
        // SAFETY: arrays of the given lengths.
        unsafe { (a.set_float64)(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }
    })
}

fn bad_values(var: &Variable) -> Vec<f64> {
    let mut v = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
    if let Some(r) = &var.range {
        if r.min.is_finite() {
            v.push(r.min - r.min.abs().max(1.0) * 1e-6);
        }
        if r.max.is_finite() {
            v.push(r.max + r.max.abs().max(1.0) * 1e-6);
        }
    }
    v
}

fn value_cases(out: &mut Vec<Case>) {
    for var in vars() {
        let vr = var.vr;
        match (var.var_type, var.causality) {
            (VarType::Real, Causality::Parameter | Causality::Input) => {
                let ats: &[At] = if var.variability == Variability::Fixed {
                    &[At::Instantiated, At::Init]
                } else {
                    &ALL_AT
                };
                for at in ats {
                    for x in bad_values(&var) {
                        out.push(case(
                            format!("{} = {x}", var.name),
                            *at,
                            var.name.clone(),
                            set_f64(vec![vr], vec![x]),
                        ));
                    }
                    // a valid value beside a bad one: neither is stored
                    let start = var.start.unwrap();
                    let other = start * 0.5 + 0.25;
                    let range = var.range.clone().unwrap();
                    let good = if railride::Error::check(&var.name, other, range).is_ok() {
                        other
                    } else {
                        start
                    };
                    let zeta = named("suspension.zeta_c");
                    if vr != zeta {
                        out.push(case(
                            format!("{} valid beside a NaN zeta", var.name),
                            *at,
                            "suspension.zeta_c",
                            set_f64(vec![vr, zeta], vec![good, f64::NAN]),
                        ));
                    }
                }
                if var.variability == Variability::Fixed {
                    out.push(case(format!("{} after initialization", var.name), At::Stepping, "is a fixed parameter: it can only be set before fmi3ExitInitializationMode", set_f64(vec![vr], vec![var.start.unwrap()])));
                }
            }
            (VarType::Real, Causality::Local) => {
                // the continuous states and their derivatives (Model Exchange), read-only
                // through fmi3SetFloat64
                let expect = if var.name.starts_with("der(") {
                    "is a state derivative and cannot be set"
                } else {
                    "is a continuous state: set it with fmi3SetContinuousStates"
                };
                for at in ALL_AT {
                    out.push(case(
                        format!("set {}", var.name),
                        at,
                        expect,
                        set_f64(vec![vr], vec![0.0]),
                    ));
                }
            }
            (VarType::Real, Causality::Output | Causality::Independent) => {
                for at in ALL_AT {
                    let expect = if var.causality == Causality::Output {
                        "is an output and cannot be set"
                    } else {
                        "is the independent variable"
                    };
                    out.push(case(
                        format!("set {}", var.name),
                        at,
                        expect,
                        set_f64(vec![vr], vec![0.0]),
                    ));
                }
            }
            (VarType::Integer, _) => {
                for at in [At::Instantiated, At::Init] {
                    for x in [-1, i32::MIN] {
                        out.push(case(
                            format!("{} = {x}", var.name),
                            at,
                            "track.seed",
                            Box::new(move |a, c| unsafe { (a.set_int32)(c, &vr, 1, &x, 1) }),
                        ));
                    }
                    out.push(case(
                        "seed as Int64",
                        at,
                        "is an Int32 variable: set it with fmi3SetInt32",
                        Box::new(move |a, c| unsafe { (a.set_int64)(c, &vr, 1, &1, 1) }),
                    ));
                    out.push(case(
                        "seed as Float64",
                        at,
                        "is an Int32 variable: set it with fmi3SetInt32",
                        set_f64(vec![vr], vec![1.0]),
                    ));
                }
                out.push(case(
                    "seed after initialization",
                    At::Stepping,
                    "is a fixed parameter",
                    Box::new(move |a, c| unsafe { (a.set_int32)(c, &vr, 1, &2, 1) }),
                ));
            }
            (VarType::Enumeration, _) => {
                for at in [At::Instantiated, At::Init] {
                    for x in [0i64, 5, -1, i64::MAX, i64::MIN] {
                        out.push(case(
                            format!("{} = {x}", var.name),
                            at,
                            "track.source",
                            Box::new(move |a, c| unsafe { (a.set_int64)(c, &vr, 1, &x, 1) }),
                        ));
                    }
                    out.push(case(
                        "source as Int32",
                        at,
                        "is an Enumeration variable: set it with fmi3SetInt64",
                        Box::new(move |a, c| unsafe { (a.set_int32)(c, &vr, 1, &2, 1) }),
                    ));
                    out.push(case(
                        "source as Float64",
                        at,
                        "is an Enumeration variable: set it with fmi3SetInt64",
                        set_f64(vec![vr], vec![2.0]),
                    ));
                }
                out.push(case(
                    "source after initialization",
                    At::Stepping,
                    "is a fixed parameter",
                    Box::new(move |a, c| unsafe { (a.set_int64)(c, &vr, 1, &2, 1) }),
                ));
            }
        }
    }
}

fn reference_cases(out: &mut Vec<Case>) {
    let n = vars().len() as u32;
    let zeta = named("suspension.zeta_c");
    let eta = named("track.eta_1");
    let acc = named("carbody.acc_C");
    let seed = named("track.seed");
    for at in ALL_AT {
        for vr in [n, n + 1, u32::MAX] {
            out.push(case(
                format!("set unknown {vr}"),
                at,
                format!(
                    "unknown value reference {vr}: this FMU has variables 0..{}",
                    n - 1
                ),
                set_f64(vec![vr], vec![0.0]),
            ));
        }
        out.push(case(
            "duplicate",
            at,
            "appears twice in one call",
            set_f64(vec![eta, eta], vec![0.0, 0.0]),
        ));
        out.push(case(
            "nValues",
            at,
            "nValues = 1 does not match nValueReferences = 2",
            Box::new(move |a, c| unsafe {
                (a.set_float64)(c, [eta, zeta].as_ptr(), 2, [0.0].as_ptr(), 1)
            }),
        ));
        out.push(case(
            "NULL values",
            at,
            "values is NULL but its length is 1",
            Box::new(move |a, c| unsafe { (a.set_float64)(c, &eta, 1, std::ptr::null(), 1) }),
        ));
        out.push(case(
            "NULL references",
            at,
            "valueReferences is NULL",
            Box::new(move |a, c| unsafe { (a.set_float64)(c, std::ptr::null(), 1, &0.0, 1) }),
        ));
        out.push(case(
            "Boolean",
            at,
            "is not a Boolean variable: this FMU has no Boolean variables",
            Box::new(move |a, c| unsafe { (a.set_boolean)(c, &eta, 1, &true, 1) }),
        ));
        out.push(case(
            "UInt8",
            at,
            "is not a UInt8 variable",
            Box::new(move |a, c| unsafe { (a.set_uint8)(c, &eta, 1, &1, 1) }),
        ));
        out.push(case(
            "Binary",
            at,
            "is not a Binary variable",
            Box::new(move |a, c| unsafe { (a.set_binary)(c, &eta, 1, &1, &std::ptr::null(), 1) }),
        ));
        out.push(case(
            "Int32 of a Float64",
            at,
            "is a Float64 variable: set it with fmi3SetFloat64",
            Box::new(move |a, c| unsafe { (a.set_int32)(c, &zeta, 1, &1, 1) }),
        ));
        out.push(case(
            "log category",
            at,
            "unknown log category `logEverything`",
            Box::new(|a, c| unsafe {
                (a.set_debug_logging)(c, true, 1, &c"logEverything".as_ptr())
            }),
        ));
        out.push(case(
            "NULL category",
            at,
            "a category name is NULL",
            Box::new(|a, c| unsafe { (a.set_debug_logging)(c, true, 1, &std::ptr::null()) }),
        ));
        out.push(case(
            "foreign state",
            at,
            "the FMU state is NULL",
            Box::new(|a, c| unsafe { (a.set_state)(c, std::ptr::null_mut()) }),
        ));
        let garbage: &'static [u8] = b"RRFMU2ST not a state at all";
        out.push(case(
            "FMI 2.0 magic",
            at,
            "does not start with RRFMU3ST",
            Box::new(move |a, c| {
                let mut p: I = std::ptr::null_mut();
                unsafe { (a.deserialize)(c, garbage.as_ptr(), garbage.len(), &mut p) }
            }),
        ));
        out.push(case(
            "NULL slot",
            at,
            "FMUState is NULL",
            Box::new(|a, c| unsafe { (a.get_state)(c, std::ptr::null_mut()) }),
        ));
    }
    for at in [At::Init, At::Stepping] {
        out.push(case(
            "read unknown",
            at,
            "unknown value reference",
            Box::new(move |a, c| {
                let mut y = 0.0;
                unsafe { (a.get_float64)(c, &n, 1, &mut y, 1) }
            }),
        ));
        out.push(case(
            "read seed as Int64",
            at,
            "is an Int32 variable: read it with fmi3GetInt32",
            Box::new(move |a, c| {
                let mut y = 0i64;
                unsafe { (a.get_int64)(c, &seed, 1, &mut y, 1) }
            }),
        ));
        out.push(case(
            "NULL read",
            at,
            "values is NULL",
            Box::new(move |a, c| unsafe { (a.get_float64)(c, &acc, 1, std::ptr::null_mut(), 1) }),
        ));
        out.push(case(
            "directional of a parameter",
            at,
            "is not an input",
            Box::new(move |a, c| {
                let mut y = 0.0;
                unsafe { (a.directional)(c, &acc, 1, &zeta, 1, &1.0, 1, &mut y, 1) }
            }),
        ));
        out.push(case(
            "directional of an input",
            at,
            "is not an output",
            Box::new(move |a, c| {
                let mut y = 0.0;
                unsafe { (a.directional)(c, &eta, 1, &eta, 1, &1.0, 1, &mut y, 1) }
            }),
        ));
        out.push(case(
            "NaN seed",
            at,
            "seed of track.eta_1",
            Box::new(move |a, c| {
                let mut y = 0.0;
                unsafe { (a.directional)(c, &acc, 1, &eta, 1, &f64::NAN, 1, &mut y, 1) }
            }),
        ));
        out.push(case(
            "adjoint NaN seed",
            at,
            "seed of carbody.acc_C",
            Box::new(move |a, c| {
                let mut y = 0.0;
                unsafe { (a.adjoint)(c, &acc, 1, &eta, 1, &f64::NAN, 1, &mut y, 1) }
            }),
        ));
        out.push(case(
            "adjoint lengths",
            at,
            "nSeed = 2",
            Box::new(move |a, c| {
                let mut y = 0.0;
                unsafe { (a.adjoint)(c, &acc, 1, &eta, 1, [1.0, 1.0].as_ptr(), 2, &mut y, 1) }
            }),
        ));
        out.push(case(
            "dependencies of a parameter",
            at,
            "is neither an output nor a state derivative",
            Box::new(move |a, c| {
                let mut k = 0;
                unsafe { (a.n_dependencies)(c, zeta, &mut k) }
            }),
        ));
        out.push(case(
            "dependencies count",
            at,
            "nDependencies = 3 is not allowed",
            Box::new(move |a, c| {
                let (mut d, mut v, mut e, mut k) =
                    ([0usize; 3], [0u32; 3], [0usize; 3], [0 as c_int; 3]);
                unsafe {
                    (a.dependencies)(
                        c,
                        acc,
                        d.as_mut_ptr(),
                        v.as_mut_ptr(),
                        e.as_mut_ptr(),
                        k.as_mut_ptr(),
                        3,
                    )
                }
            }),
        ));
    }
    let at = At::Stepping;
    out.push(case(
        "order 2",
        at,
        "derivative order 2 is not available",
        Box::new(move |a, c| {
            let mut y = 0.0;
            unsafe { (a.get_output_derivatives)(c, &acc, 1, &2, &mut y, 1) }
        }),
    ));
    out.push(case(
        "output derivative of an input",
        at,
        "is not an output",
        Box::new(move |a, c| {
            let mut y = 0.0;
            unsafe { (a.get_output_derivatives)(c, &eta, 1, &1, &mut y, 1) }
        }),
    ));
    let t_now = PRE_STEPS as f64 * H;
    for (what, t, h, expect) in [
        ("wrong time", 0.5, H, "does not match the FMU's time"),
        ("NaN time", f64::NAN, H, "currentCommunicationPoint"),
        ("negative step", t_now, -H, "step"),
        ("NaN step", t_now, f64::NAN, "step"),
        ("past the stop time", t_now, 20.0, "passes the stop time"),
    ] {
        out.push(case(
            what,
            at,
            expect,
            Box::new(move |a, c| {
                let (mut e, mut s, mut r, mut l) = (false, false, false, 0.0);
                unsafe { (a.do_step)(c, t, h, true, &mut e, &mut s, &mut r, &mut l) }
            }),
        ));
    }
    out.push(case(
        "NULL step flags",
        at,
        "eventHandlingNeeded is NULL",
        Box::new(move |a, c| {
            let (mut s, mut r, mut l) = (false, false, 0.0);
            unsafe {
                (a.do_step)(
                    c,
                    t_now,
                    H,
                    true,
                    std::ptr::null_mut(),
                    &mut s,
                    &mut r,
                    &mut l,
                )
            }
        }),
    ));
    out.push(case(
        "serialize too small",
        at,
        "size = 16 is not allowed",
        Box::new(|a, c| {
            let mut p: I = std::ptr::null_mut();
            let mut buf = [0u8; 16];
            unsafe {
                assert_eq!((a.get_state)(c, &mut p), OK);
                let s = (a.serialize)(c, p, buf.as_mut_ptr(), 16);
                let mut q = p;
                // freeing is legal in the Error state too
                assert_eq!((a.free_state)(c, &mut q), OK);
                s
            }
        }),
    ));
    for (what, stop, start, expect) in [
        ("stop before start", 1.0, 2.0, "stopTime = 1 is not allowed"),
        ("NaN start", 10.0, f64::NAN, "startTime"),
    ] {
        out.push(case(
            what,
            At::Instantiated,
            expect,
            Box::new(move |a, c| unsafe { (a.enter)(c, false, 0.0, start, true, stop) }),
        ));
    }
}

#[test]
fn every_bad_call_is_refused_logged_changes_nothing_and_recovers_exactly() {
    let api = library3();
    let mut cases = Vec::new();
    value_cases(&mut cases);
    reference_cases(&mut cases);
    let reference: Vec<Vec<u64>> = ALL_AT
        .iter()
        .map(|at| {
            let i = Instance3::new(&api);
            drive(&i, *at);
            finish(&i, *at)
        })
        .collect();
    for c in &cases {
        let k = ALL_AT.iter().position(|a| *a == c.at).unwrap();
        let i = Instance3::new(&api);
        drive(&i, c.at);
        let mut saved: I = std::ptr::null_mut();
        // SAFETY: a live instance and slot throughout.
        unsafe { assert_eq!((api.get_state)(i.c, &mut saved), OK) };
        let before = (c.at != At::Instantiated).then(|| read_all(&i));
        let logged = i.log.lock().unwrap().len();
        let status = (c.call)(&api, i.c);
        assert_eq!(status, ERROR, "{} at {:?}", c.what, c.at);
        let lines: Vec<(c_int, String, String)> = i.log.lock().unwrap()[logged..].to_vec();
        let (st, cat, msg) = lines
            .last()
            .unwrap_or_else(|| panic!("{}: no log line", c.what));
        assert!(
            *st == ERROR && cat == "logStatusError" && msg.contains(&c.expect),
            "{} at {:?}: {msg:?} lacks {:?}",
            c.what,
            c.at,
            c.expect
        );
        if let Some(before) = before {
            assert_eq!(
                read_all(&i),
                before,
                "{} at {:?} changed a value",
                c.what,
                c.at
            );
        }
        // SAFETY: as above.
        unsafe { assert_eq!((api.set_state)(i.c, saved), OK, "{}", c.what) };
        assert_eq!(
            finish(&i, c.at),
            reference[k],
            "{} at {:?}: restored run differs",
            c.what,
            c.at
        );
        // SAFETY: as above.
        unsafe {
            assert_eq!((api.reset)(i.c), OK);
            assert_eq!((api.free_state)(i.c, &mut saved), OK);
        }
        drive(&i, c.at);
        assert_eq!(
            finish(&i, c.at),
            reference[k],
            "{} at {:?}: reset run differs",
            c.what,
            c.at
        );
    }
    eprintln!("{} bad calls", cases.len());
    assert!(cases.len() > 300, "{} cases", cases.len());
}

#[test]
fn every_function_with_a_null_instance_is_refused() {
    let api = library3();
    let other = Instance3::in_state(&api, State::StepMode);
    let before = read_all(&other);
    let mut saved: I = std::ptr::null_mut();
    // SAFETY: a live instance and slot.
    unsafe { assert_eq!((api.get_state)(other.c, &mut saved), OK) };
    for f in railride::fmi3::machine::Function::all() {
        if f == railride::fmi3::machine::Function::FreeInstance {
            // SAFETY: NULL is ignored.
            unsafe { (api.free_instance)(std::ptr::null_mut()) };
            continue;
        }
        let mut i = Instance3 {
            api: &api,
            c: std::ptr::null_mut(),
            log: Box::default(),
            freed: true,
        };
        assert_eq!(call3(&mut i, f, saved), ERROR, "{f:?} with a NULL instance");
    }
    assert_eq!(read_all(&other), before);
    assert!(other.messages().is_empty(), "{:?}", other.messages());
    // SAFETY: as above.
    unsafe { assert_eq!((api.free_state)(other.c, &mut saved), OK) };
    drop(other);
}
