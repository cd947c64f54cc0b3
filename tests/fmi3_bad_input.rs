//! Bad input through the FMI 3.0 C ABI, generated from tables (one row per case), as
//! `tests/abi_bad_input.rs` does for FMI 2.0: NaN, infinite and out-of-range values of
//! every settable Float64, Int32 and Int64 variable, fixed parameters after
//! initialization, outputs and `time`, unknown value references, references of another
//! base type, duplicates, a valid value beside a bad one, `nValues` that do not match,
//! NULL arrays, bad experiments, steps, derivative orders, seeds, dependency queries,
//! unknown log categories and bad FMU states.
//!
//! The same for Model Exchange instances (`At::Me*`: the run goes through the event
//! iteration and an explicit Euler loop of fmi3SetTime, fmi3SetContinuousStates,
//! fmi3GetContinuousStateDerivatives and fmi3CompletedIntegratorStep), as
//! `tests/abi_bad_input.rs` does for FMI 2.0: a wrong `nContinuousStates` or
//! `nEventIndicators`, NULL arrays and flags (fmi3UpdateDiscreteStates' six among
//! them), states with NaN or infinities in every slot, fmi3SetTime behind the second
//! last completed step or not finite, parameters in continuous-time mode, derivatives set
//! as variables, knowns and unknowns of the wrong kind for both directional and adjoint
//! derivatives, and a state of the other interface as a handle and as bytes. And every
//! call `LEGAL` forbids in each reachable state of each interface.
//!
//! Every row checks: the status is fmi3Error; the last `logStatusError` line names the
//! problem; nothing changed (every variable read before and after, in the Error state
//! where reading is allowed for debugging); and both `fmi3SetFMUState` with a state
//! saved before the bad call and `fmi3Reset` plus the same setup give bit for bit the
//! results of a run that never saw it.
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod common;

use common::abi3::*;
use railride::coach::N_CONTINUOUS_STATES as NX;
use railride::fmi::variables::{Causality, VarType, Variability, Variable, table_with_time};
use railride::fmi3::machine::{Function, Interface, State};
use std::ffi::c_int;

/// Where in the run a bad call comes: a Co-Simulation run, or a Model Exchange run
/// (`Me*`).
#[derive(Debug, Clone, Copy, PartialEq)]
enum At {
    Instantiated,
    Init,
    Stepping,
    Terminated,
    MeInstantiated,
    MeInit,
    /// Right after fmi3ExitInitializationMode and one fmi3UpdateDiscreteStates.
    MeEvent,
    /// In Continuous-Time Mode after `PRE_STEPS` integrator steps.
    MeContinuous,
    MeTerminated,
}

/// The Co-Simulation places of the value and reference rows.
const ALL_AT: [At; 3] = [At::Instantiated, At::Init, At::Stepping];
/// Every place, of both interfaces.
const EVERY_AT: [At; 9] = [
    At::Instantiated,
    At::Init,
    At::Stepping,
    At::Terminated,
    At::MeInstantiated,
    At::MeInit,
    At::MeEvent,
    At::MeContinuous,
    At::MeTerminated,
];
const PRE_STEPS: usize = 50;
const STEPS: usize = 150;
const H: f64 = 1e-3;
const STOP_S: f64 = 10.0;

impl At {
    fn interface(self) -> Interface {
        match self {
            At::Instantiated | At::Init | At::Stepping | At::Terminated => Interface::CoSimulation,
            _ => Interface::ModelExchange,
        }
    }

    fn state(self) -> State {
        match self {
            At::Instantiated | At::MeInstantiated => State::Instantiated,
            At::Init | At::MeInit => State::InitializationMode,
            At::Stepping => State::StepMode,
            At::Terminated | At::MeTerminated => State::Terminated,
            At::MeEvent => State::EventMode,
            At::MeContinuous => State::ContinuousTimeMode,
        }
    }
}

type Call = Box<dyn Fn(&Api3, I) -> c_int + Sync>;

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

/// Brings a fresh instance (of `at`'s interface) to `at`.
fn drive(i: &Instance3, at: At) {
    if at.interface() == Interface::ModelExchange {
        return drive_me(i, at);
    }
    // SAFETY: the FMI calling sequence on a live instance.
    unsafe {
        if at != At::Instantiated {
            assert_eq!((i.api.enter)(i.c, false, 0.0, 0.0, true, STOP_S), OK);
        }
        if matches!(at, At::Stepping | At::Terminated) {
            assert_eq!((i.api.exit)(i.c), OK);
            steps(i, 0, PRE_STEPS);
        }
        if at == At::Terminated {
            assert_eq!((i.api.terminate)(i.c), OK);
        }
    }
}

/// From `at` to the end of the run; every variable at the end (and, in Model Exchange,
/// after every step).
fn finish(i: &Instance3, at: At) -> Vec<u64> {
    if at.interface() == Interface::ModelExchange {
        return finish_me(i, at);
    }
    // SAFETY: as in `drive`.
    unsafe {
        if at == At::Instantiated {
            assert_eq!((i.api.enter)(i.c, false, 0.0, 0.0, true, STOP_S), OK);
        }
        if matches!(at, At::Instantiated | At::Init) {
            assert_eq!((i.api.exit)(i.c), OK);
            steps(i, 0, PRE_STEPS);
        }
    }
    if at != At::Terminated {
        steps(i, PRE_STEPS, STEPS);
    }
    read_all(i)
}

/// Initialization Mode of a Model Exchange run: the experiment, axle inputs and a
/// tunable parameter.
fn me_init_inputs(i: &Instance3) {
    let eta: Vec<u32> = (1..=4).map(|j| named(&format!("track.eta_{j}"))).collect();
    let e = [1e-3, 0.5e-3, -0.5e-3, 0.0];
    // SAFETY: the FMI calling sequence on a live instance, arrays of the lengths given.
    unsafe {
        assert_eq!((i.api.enter)(i.c, false, 0.0, 0.0, true, STOP_S), OK);
        assert_eq!((i.api.set_float64)(i.c, eta.as_ptr(), 4, e.as_ptr(), 4), OK);
        let zeta = named("suspension.zeta_c");
        assert_eq!((i.api.set_float64)(i.c, &zeta, 1, &0.2, 1), OK);
    }
}

/// One fmi3UpdateDiscreteStates in Event Mode (nothing else needed, no termination).
fn update(i: &Instance3) {
    let (mut again, mut term, mut nom, mut val, mut def, mut next) =
        (true, true, true, true, false, f64::NAN);
    // SAFETY: a live instance and writable flags.
    let s = unsafe {
        (i.api.update_discrete_states)(
            i.c, &mut again, &mut term, &mut nom, &mut val, &mut def, &mut next,
        )
    };
    assert_eq!(s, OK);
    assert!(!again && !term && !nom && def && next == 5.0);
}

/// One explicit Euler step of H from step `k` in Continuous-Time Mode, with the axle
/// inputs and damping factor of the Co-Simulation run (the block end at 5 s is not
/// reached).
fn me_step(i: &Instance3, k: usize) {
    let (eta, factor) = (named("track.eta_1"), named("suspension.damping_factor_1"));
    let t = k as f64 * H;
    let u = [1e-3 * (9.0 * t).sin(), 1.0 + 0.3 * ((k / 50) % 3) as f64];
    let (mut x, mut dx) = ([0.0; NX], [0.0; NX]);
    // SAFETY: the FMI calling sequence on a live instance, vectors of nx.
    unsafe {
        let a = i.api;
        assert_eq!(
            (a.set_float64)(i.c, [eta, factor].as_ptr(), 2, u.as_ptr(), 2),
            OK
        );
        assert_eq!((a.get_continuous_states)(i.c, x.as_mut_ptr(), NX), OK);
        assert_eq!((a.get_derivatives)(i.c, dx.as_mut_ptr(), NX), OK);
        for (x, d) in x.iter_mut().zip(dx) {
            *x += H * d;
        }
        assert_eq!((a.set_time)(i.c, t + H), OK);
        assert_eq!((a.set_continuous_states)(i.c, x.as_ptr(), NX), OK);
        let (mut enter, mut terminate) = (true, true);
        assert_eq!(
            (a.completed_integrator_step)(i.c, true, &mut enter, &mut terminate),
            OK
        );
        assert!(!enter && !terminate, "no event within the run");
    }
}

/// The Model Exchange run up to `at`: initialization, the event iteration,
/// Continuous-Time Mode and `PRE_STEPS` integrator steps, terminated from there.
fn drive_me(i: &Instance3, at: At) {
    if at == At::MeInstantiated {
        return;
    }
    me_init_inputs(i);
    if at == At::MeInit {
        return;
    }
    // SAFETY: the FMI calling sequence on a live instance.
    assert_eq!(unsafe { (i.api.exit)(i.c) }, OK);
    update(i);
    if at == At::MeEvent {
        return;
    }
    // SAFETY: as above.
    assert_eq!(unsafe { (i.api.enter_continuous_time_mode)(i.c) }, OK);
    for k in 0..PRE_STEPS {
        me_step(i, k);
    }
    if at == At::MeTerminated {
        // SAFETY: as above.
        assert_eq!(unsafe { (i.api.terminate)(i.c) }, OK);
    }
}

/// The Model Exchange run's rest from `at`; every variable after every step and at the
/// end.
fn finish_me(i: &Instance3, at: At) -> Vec<u64> {
    if at == At::MeInstantiated {
        me_init_inputs(i);
    }
    if matches!(at, At::MeInstantiated | At::MeInit) {
        // SAFETY: the FMI calling sequence on a live instance.
        assert_eq!(unsafe { (i.api.exit)(i.c) }, OK);
        update(i);
    }
    if matches!(at, At::MeInstantiated | At::MeInit | At::MeEvent) {
        // SAFETY: as above.
        assert_eq!(unsafe { (i.api.enter_continuous_time_mode)(i.c) }, OK);
    }
    let mut all = Vec::new();
    if at != At::MeTerminated {
        let from = if at == At::MeContinuous { PRE_STEPS } else { 0 };
        for k in from..STEPS {
            me_step(i, k);
            all.extend(read_all(i));
        }
    }
    all.extend(read_all(i));
    all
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
                // and in Model Exchange: inputs in Continuous-Time Mode, tunable
                // parameters in Event Mode (where each may be set)
                let ats: Vec<At> = if var.variability == Variability::Fixed {
                    vec![At::Instantiated, At::Init]
                } else if var.causality == Causality::Input {
                    [&ALL_AT[..], &[At::MeContinuous]].concat()
                } else {
                    [&ALL_AT[..], &[At::MeEvent]].concat()
                };
                for at in ats {
                    for x in bad_values(&var) {
                        out.push(case(
                            format!("{} = {x}", var.name),
                            at,
                            format!("fmi3SetFloat64: {} = {x} is not allowed", var.name),
                            set_f64(vec![vr], vec![x]),
                        ));
                    }
                    // a valid value beside a bad one: neither is stored (in
                    // Continuous-Time Mode the NaN one is an input: a parameter is
                    // refused there whatever its value)
                    let start = var.start.unwrap();
                    let other = start * 0.5 + 0.25;
                    let range = var.range.clone().unwrap();
                    let good = if railride::Error::check(&var.name, other, range).is_ok() {
                        other
                    } else {
                        start
                    };
                    let partner = if at == At::MeContinuous {
                        let eta = named("track.eta_1");
                        if vr == eta { named("track.eta_2") } else { eta }
                    } else {
                        named("suspension.zeta_c")
                    };
                    if vr != partner {
                        let name = vars()[partner as usize].name.clone();
                        out.push(case(
                            format!("{} valid beside a NaN {name}", var.name),
                            at,
                            format!("{name} = NaN is not allowed"),
                            set_f64(vec![vr, partner], vec![good, f64::NAN]),
                        ));
                    }
                }
                if var.variability == Variability::Fixed {
                    out.push(case(format!("{} after initialization", var.name), At::Stepping, "is a fixed parameter: it can only be set before fmi3ExitInitializationMode", set_f64(vec![vr], vec![var.start.unwrap()])));
                }
            }
            (VarType::Real, Causality::Local) => {
                // the continuous states and their derivatives (Model Exchange), read-only
                // through fmi3SetFloat64; a derivative in Continuous-Time Mode too (a
                // state there is not a row: FMI 3.0.2 lets fmi3SetFloat64 set continuous
                // states in Continuous-Time Mode, which railride refuses so far)
                let derivative = var.name.starts_with("der(");
                let expect = if derivative {
                    "is a state derivative and cannot be set"
                } else {
                    "is a continuous state: set it with fmi3SetContinuousStates"
                };
                let me: &[At] = if derivative { &[At::MeContinuous] } else { &[] };
                for at in ALL_AT.iter().chain(me) {
                    out.push(case(
                        format!("set {}", var.name),
                        *at,
                        format!(
                            "fmi3SetFloat64: {} (value reference {vr}) {expect}",
                            var.name
                        ),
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
    // (in Model Exchange's Event Mode every setter of the rows is legal)
    for at in ALL_AT.into_iter().chain([At::MeEvent]) {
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
    // in Continuous-Time Mode only fmi3SetFloat64 of inputs is legal: its arguments
    for vr in [n, u32::MAX] {
        out.push(case(
            format!("set unknown {vr} in continuous time"),
            At::MeContinuous,
            format!("fmi3SetFloat64: unknown value reference {vr}: this FMU has variables"),
            set_f64(vec![vr], vec![0.0]),
        ));
    }
    for (what, expect, call) in [
        (
            "duplicate",
            format!("value reference {eta} appears twice in one call"),
            set_f64(vec![eta, eta], vec![0.0, 0.0]),
        ),
        (
            "nValues",
            "nValues = 1 does not match nValueReferences = 2".to_string(),
            Box::new(move |a: &Api3, c| unsafe {
                (a.set_float64)(c, [eta, eta + 1].as_ptr(), 2, [0.0].as_ptr(), 1)
            }) as Call,
        ),
        (
            "NULL values",
            "values is NULL but its length is 1".to_string(),
            Box::new(move |a: &Api3, c| unsafe {
                (a.set_float64)(c, &eta, 1, std::ptr::null(), 1)
            }),
        ),
        (
            "NULL references",
            "valueReferences is NULL".to_string(),
            Box::new(|a: &Api3, c| unsafe { (a.set_float64)(c, std::ptr::null(), 1, &0.0, 1) }),
        ),
    ] {
        out.push(case(
            format!("{what} in continuous time"),
            At::MeContinuous,
            format!("fmi3SetFloat64: {expect}"),
            call,
        ));
    }
    // the reads, in the states of both interfaces
    for at in [
        At::Init,
        At::Stepping,
        At::MeInit,
        At::MeEvent,
        At::MeContinuous,
        At::MeTerminated,
    ] {
        out.push(case(
            "read unknown",
            at,
            "fmi3GetFloat64: unknown value reference",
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
            "fmi3GetFloat64: values is NULL",
            Box::new(move |a, c| unsafe { (a.get_float64)(c, &acc, 1, std::ptr::null_mut(), 1) }),
        ));
    }
    for at in [At::Init, At::Stepping] {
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

/// A state handle made by a helper instance, usable with any instance of the library.
#[derive(Clone, Copy)]
struct Handle(usize);

impl Handle {
    fn ptr(self) -> I {
        self.0 as I
    }
}

/// The Model Exchange calls with bad arguments, as `tests/abi_bad_input.rs` has them for
/// FMI 2.0, with FMI 3.0's names; `cs` and `me` are saved states (handle and serialized
/// bytes) of a Co-Simulation and a Model Exchange instance.
fn me_cases(out: &mut Vec<Case>, cs: (Handle, &'static [u8]), me: (Handle, &'static [u8])) {
    // the time of the last completed step, as the run computes it
    let now = (PRE_STEPS - 1) as f64 * H + H;
    let continuous_states = format!("this FMU has {NX} continuous states");
    let lengths = [0, NX - 1, NX + 1, usize::MAX / 8];
    // SAFETY (of every closure below): every non-NULL pointer is valid for the length
    // the FMU reads (a wrong length is refused before the vector is touched).
    unsafe {
        for nx in lengths {
            let expect = format!("nContinuousStates = {nx} is not allowed: {continuous_states}");
            out.push(case(
                format!("fmi3SetContinuousStates nx = {nx}"),
                At::MeContinuous,
                format!("fmi3SetContinuousStates: {expect}"),
                Box::new(move |a, c| (a.set_continuous_states)(c, [0.0; NX + 1].as_ptr(), nx)),
            ));
            for at in [At::MeInit, At::MeEvent, At::MeContinuous, At::MeTerminated] {
                if at != At::MeInit {
                    out.push(case(
                        format!("fmi3GetContinuousStateDerivatives nx = {nx}"),
                        at,
                        format!("fmi3GetContinuousStateDerivatives: {expect}"),
                        Box::new(move |a, c| {
                            (a.get_derivatives)(c, [0.0; NX + 1].as_mut_ptr(), nx)
                        }),
                    ));
                }
                out.push(case(
                    format!("fmi3GetContinuousStates nx = {nx}"),
                    at,
                    format!("fmi3GetContinuousStates: {expect}"),
                    Box::new(move |a, c| {
                        (a.get_continuous_states)(c, [0.0; NX + 1].as_mut_ptr(), nx)
                    }),
                ));
            }
            for at in [At::MeInstantiated, At::MeContinuous] {
                out.push(case(
                    format!("fmi3GetNominalsOfContinuousStates nx = {nx}"),
                    at,
                    format!("fmi3GetNominalsOfContinuousStates: {expect}"),
                    Box::new(move |a, c| (a.get_nominals)(c, [0.0; NX + 1].as_mut_ptr(), nx)),
                ));
            }
        }
        // the event indicators: there are none
        for (ni, at) in [
            (1, At::MeContinuous),
            (NX, At::MeEvent),
            (2, At::MeTerminated),
        ] {
            out.push(case(
                format!("fmi3GetEventIndicators ni = {ni}"),
                at,
                format!(
                    "fmi3GetEventIndicators: nEventIndicators = {ni} is not allowed: this FMU \
                     has 0 event indicators"
                ),
                Box::new(move |a, c| (a.get_event_indicators)(c, [0.0; NX].as_mut_ptr(), ni)),
            ));
        }
        type Row = (&'static str, &'static str, fn(&Api3, I) -> c_int);
        let nulls: [Row; 8] = [
            (
                "fmi3SetContinuousStates",
                "continuousStates is NULL but its length is 42",
                |a, c| (a.set_continuous_states)(c, std::ptr::null(), NX),
            ),
            (
                "fmi3GetContinuousStateDerivatives",
                "derivatives is NULL but its length is 42",
                |a, c| (a.get_derivatives)(c, std::ptr::null_mut(), NX),
            ),
            (
                "fmi3GetContinuousStates",
                "continuousStates is NULL but its length is 42",
                |a, c| (a.get_continuous_states)(c, std::ptr::null_mut(), NX),
            ),
            (
                "fmi3GetNominalsOfContinuousStates",
                "nominals is NULL but its length is 42",
                |a, c| (a.get_nominals)(c, std::ptr::null_mut(), NX),
            ),
            (
                "fmi3CompletedIntegratorStep",
                "enterEventMode is NULL",
                |a, c| (a.completed_integrator_step)(c, true, std::ptr::null_mut(), &mut false),
            ),
            (
                "fmi3CompletedIntegratorStep",
                "terminateSimulation is NULL",
                |a, c| (a.completed_integrator_step)(c, true, &mut false, std::ptr::null_mut()),
            ),
            (
                "fmi3GetNumberOfContinuousStates",
                "nContinuousStates is NULL",
                |a, c| (a.n_continuous_states)(c, std::ptr::null_mut()),
            ),
            (
                "fmi3GetNumberOfEventIndicators",
                "nEventIndicators is NULL",
                |a, c| (a.n_event_indicators)(c, std::ptr::null_mut()),
            ),
        ];
        for (f, expect, g) in nulls {
            out.push(case(
                format!("{f}: {expect}"),
                At::MeContinuous,
                format!("{f}: {expect}"),
                Box::new(g),
            ));
        }
        // fmi3UpdateDiscreteStates: each of its six out-arguments NULL, checked before the
        // event is handled
        let flags = [
            "discreteStatesNeedUpdate",
            "terminateSimulation",
            "nominalsOfContinuousStatesChanged",
            "valuesOfContinuousStatesChanged",
            "nextEventTimeDefined",
            "nextEventTime",
        ];
        for (k, flag) in flags.into_iter().enumerate() {
            out.push(case(
                format!("fmi3UpdateDiscreteStates: {flag} is NULL"),
                At::MeEvent,
                format!("fmi3UpdateDiscreteStates: {flag} is NULL"),
                Box::new(move |a, c| {
                    let mut b = [false; 5];
                    let mut next = 0.0;
                    let p: Vec<*mut bool> = (0..5)
                        .map(|j| {
                            if j == k {
                                std::ptr::null_mut()
                            } else {
                                &mut b[j] as *mut bool
                            }
                        })
                        .collect();
                    let t = if k == 5 {
                        std::ptr::null_mut()
                    } else {
                        &mut next as *mut f64
                    };
                    (a.update_discrete_states)(c, p[0], p[1], p[2], p[3], p[4], t)
                }),
            ));
        }
        // states with NaN or infinities, in every slot: the message names the state
        let names: Vec<String> = railride::coach::ContinuousState::all()
            .iter()
            .map(|s| s.name())
            .collect();
        for (k, name) in names.into_iter().enumerate() {
            for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                out.push(case(
                    format!("fmi3SetContinuousStates {name} = {v}"),
                    At::MeContinuous,
                    format!(
                        "fmi3SetContinuousStates: {name} = {v} is not allowed: a continuous \
                         state must be finite"
                    ),
                    Box::new(move |a, c| {
                        let mut x = [0.0; NX];
                        assert_eq!((a.get_continuous_states)(c, x.as_mut_ptr(), NX), OK);
                        x[k] = v;
                        (a.set_continuous_states)(c, x.as_ptr(), NX)
                    }),
                ));
            }
        }
        // the time: finite, and not before the start, the second last completed step or
        // the last event (FMI 3.0, fmi3SetTime). railride keeps the last completed step
        // instead of the second last, so `now - H` is refused too: not a row here, since
        // FMI 3.0 allows it
        for (at, t, committed) in [
            (At::MeContinuous, now - 2.0 * H, now),
            (At::MeContinuous, 0.0, now),
            (At::MeContinuous, -1.0, now),
            (At::MeEvent, -1e-3, 0.0),
        ] {
            out.push(case(
                format!("fmi3SetTime {t} in {at:?}"),
                at,
                format!(
                    "fmi3SetTime: time = {t} s is not allowed: it is before the last completed \
                     integrator step or event at {committed} s"
                ),
                Box::new(move |a, c| (a.set_time)(c, t)),
            ));
        }
        for at in [At::MeEvent, At::MeContinuous] {
            for t in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                out.push(case(
                    format!("fmi3SetTime {t} in {at:?}"),
                    at,
                    format!("fmi3SetTime: time = {t} is not allowed: it must be finite"),
                    Box::new(move |a, c| (a.set_time)(c, t)),
                ));
            }
        }
    }
    // parameters only in Event Mode, and fixed ones not even then
    for name in [
        "vehicle.speed",
        "suspension.zeta_c",
        "carbody.mass",
        "track.A",
    ] {
        let vr = named(name);
        out.push(case(
            format!("{name} in continuous time"),
            At::MeContinuous,
            format!(
                "fmi3SetFloat64: {name} (value reference {vr}) is a parameter: in \
                 continuous-time mode only inputs can be set"
            ),
            set_f64(vec![vr], vec![0.5]),
        ));
    }
    let mass = named("carbody.mass");
    out.push(case(
        "carbody.mass in Event Mode",
        At::MeEvent,
        format!("fmi3SetFloat64: carbody.mass (value reference {mass}) is a fixed parameter"),
        set_f64(vec![mass], vec![3.5e4]),
    ));
    // knowns and unknowns of the wrong kind, directional and adjoint
    let (state, der) = (named("states.z_c"), named("der(states.z_c)"));
    let (zeta, acc) = (named("suspension.zeta_c"), named("carbody.acc_C"));
    let name_of = |vr: u32| vars()[vr as usize].name.clone();
    for (u, k, bad, expect) in [
        (
            zeta,
            state,
            zeta,
            "is neither an output nor a state derivative",
        ),
        (
            state,
            state,
            state,
            "is neither an output nor a state derivative",
        ),
        (der, acc, acc, "is neither an input nor a continuous state"),
        (der, der, der, "is neither an input nor a continuous state"),
        (
            der,
            zeta,
            zeta,
            "is neither an input nor a continuous state",
        ),
    ] {
        for (f, adjoint) in [
            ("fmi3GetDirectionalDerivative", false),
            ("fmi3GetAdjointDerivative", true),
        ] {
            out.push(case(
                format!("{f} of {} by {}", name_of(u), name_of(k)),
                At::MeContinuous,
                format!("{f}: {} (value reference {bad}) {expect}", name_of(bad)),
                Box::new(move |a, c| {
                    let g = if adjoint { a.adjoint } else { a.directional };
                    let mut y = 0.0;
                    // SAFETY: arrays of one value each.
                    unsafe { g(c, &u, 1, &k, 1, &1.0, 1, &mut y, 1) }
                }),
            ));
        }
    }
    // the seeds: finite, one per known (directional) or unknown (adjoint)
    for (f, adjoint, seeded) in [
        ("fmi3GetDirectionalDerivative", false, "states.z_c"),
        ("fmi3GetAdjointDerivative", true, "der(states.z_c)"),
    ] {
        for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            out.push(case(
                format!("{f} seed {v}"),
                At::MeContinuous,
                format!("{f}: seed of {seeded} = {v} is not allowed: it must be finite"),
                Box::new(move |a, c| {
                    let g = if adjoint { a.adjoint } else { a.directional };
                    let mut y = 0.0;
                    // SAFETY: arrays of one value each.
                    unsafe { g(c, &der, 1, &state, 1, &v, 1, &mut y, 1) }
                }),
            ));
        }
        out.push(case(
            format!("{f} lengths"),
            At::MeContinuous,
            format!("{f}: nSeed = 2 and nSensitivity = 1 are not allowed"),
            Box::new(move |a, c| {
                let g = if adjoint { a.adjoint } else { a.directional };
                let mut y = 0.0;
                // SAFETY: a seed of two values, a sensitivity of one.
                unsafe { g(c, &der, 1, &state, 1, [1.0, 1.0].as_ptr(), 2, &mut y, 1) }
            }),
        ));
    }
    // the experiment of a Model Exchange instance
    for (what, stop, start, expect) in [
        ("stop before start", 1.0, 2.0, "stopTime = 1 is not allowed"),
        ("NaN start", STOP_S, f64::NAN, "startTime"),
    ] {
        out.push(case(
            format!("{what} (Model Exchange)"),
            At::MeInstantiated,
            format!("fmi3EnterInitializationMode: {expect}"),
            // SAFETY (of the closure): a live instance.
            Box::new(move |a, c| unsafe { (a.enter)(c, false, 0.0, start, true, stop) }),
        ));
    }
    // a state of the other interface, as a handle and as bytes
    let refused = |by: &str, this: &str| {
        format!(
            "serialized FMU state rejected: it was saved by a {by} instance, this is a {this} \
             instance"
        )
    };
    for (at, (handle, bytes), by, this) in [
        (At::MeContinuous, cs, "CoSimulation", "ModelExchange"),
        (At::MeInstantiated, cs, "CoSimulation", "ModelExchange"),
        (At::Stepping, me, "ModelExchange", "CoSimulation"),
        (At::Terminated, me, "ModelExchange", "CoSimulation"),
    ] {
        out.push(case(
            format!("fmi3SetFMUState of a {by} state in {at:?}"),
            at,
            format!("fmi3SetFMUState: {}", refused(by, this)),
            // SAFETY (of the closure): a live state.
            Box::new(move |a, c| unsafe { (a.set_state)(c, handle.ptr()) }),
        ));
        out.push(case(
            format!("fmi3DeserializeFMUState of a {by} state in {at:?}"),
            at,
            format!("fmi3DeserializeFMUState: {}", refused(by, this)),
            // SAFETY (of the closure): valid bytes and slot.
            Box::new(move |a, c| unsafe {
                let mut p: I = std::ptr::null_mut();
                (a.deserialize)(c, bytes.as_ptr(), bytes.len(), &mut p)
            }),
        ));
    }
}

/// Every call `LEGAL` forbids in each reachable state of each interface (with harmless
/// arguments, `tests/common/abi3.rs`'s `call3`; `states` are saved states of a
/// Co-Simulation and a Model Exchange instance): refused with the table's reason.
fn illegal_cases(out: &mut Vec<Case>, states: [Handle; 2]) {
    for at in EVERY_AT {
        let (s, interface) = (at.state(), at.interface());
        let state = states[usize::from(interface == Interface::ModelExchange)];
        // (fmi3FreeInstance is legal wherever an instance can be: the case frees it)
        for f in Function::all()
            .into_iter()
            .filter(|f| *f != Function::FreeInstance)
        {
            if let Some(why) = f.refusal(interface, s) {
                out.push(case(
                    format!("{} in {at:?}", f.c_name()),
                    at,
                    why,
                    Box::new(move |a, c| {
                        // a view of the case's instance: the case frees it, not this
                        let mut i = Instance3 {
                            api: a,
                            c,
                            log: Box::default(),
                            freed: true,
                        };
                        call3(&mut i, f, state.ptr())
                    }),
                ));
            }
        }
    }
}

/// A saved state (handle and serialized bytes) of a helper instance driven to `at`.
fn helper_state(api: &Api3, at: At) -> (Instance3<'_>, I, &'static [u8]) {
    let helper = Instance3::of(api, at.interface());
    drive(&helper, at);
    let mut state: I = std::ptr::null_mut();
    let mut size = 0;
    // SAFETY: a live instance, slot and buffer.
    let bytes: &'static [u8] = unsafe {
        assert_eq!((api.get_state)(helper.c, &mut state), OK);
        assert_eq!((api.state_size)(helper.c, state, &mut size), OK);
        let bytes = Box::leak(vec![0u8; size].into_boxed_slice());
        assert_eq!(
            (api.serialize)(helper.c, state, bytes.as_mut_ptr(), size),
            OK
        );
        bytes
    };
    (helper, state, bytes)
}

/// One row: the bad call, its log line, nothing changed, and recovery by
/// fmi3SetFMUState and by fmi3Reset to the untouched run.
fn check(api: &Api3, c: &Case, reference: &[Vec<u64>]) {
    let k = EVERY_AT.iter().position(|a| *a == c.at).unwrap();
    let i = Instance3::of(api, c.at.interface());
    drive(&i, c.at);
    let mut saved: I = std::ptr::null_mut();
    // SAFETY: a live instance and slot throughout.
    unsafe { assert_eq!((api.get_state)(i.c, &mut saved), OK) };
    let before = (c.at.state() != State::Instantiated).then(|| read_all(&i));
    let logged = i.log.lock().unwrap().len();
    let status = (c.call)(api, i.c);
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
    assert!(
        finish(&i, c.at) == reference[k],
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
    assert!(
        finish(&i, c.at) == reference[k],
        "{} at {:?}: reset run differs",
        c.what,
        c.at
    );
}

#[test]
fn every_bad_call_is_refused_logged_changes_nothing_and_recovers_exactly() {
    let api = library3();
    let (cs_helper, mut cs_state, cs_bytes) = helper_state(&api, At::Stepping);
    let (me_helper, mut me_state, me_bytes) = helper_state(&api, At::MeContinuous);
    let (cs, me) = (Handle(cs_state as usize), Handle(me_state as usize));
    let mut cases = Vec::new();
    value_cases(&mut cases);
    reference_cases(&mut cases);
    let n_values = cases.len();
    me_cases(&mut cases, (cs, cs_bytes), (me, me_bytes));
    let n_me_rows = cases.len() - n_values;
    illegal_cases(&mut cases, [cs, me]);
    let n_illegal = cases.len() - n_values - n_me_rows;
    let n_me = cases
        .iter()
        .filter(|c| c.at.interface() == Interface::ModelExchange)
        .count();
    let reference: Vec<Vec<u64>> = EVERY_AT
        .iter()
        .map(|at| {
            let i = Instance3::of(&api, at.interface());
            drive(&i, *at);
            finish(&i, *at)
        })
        .collect();
    let started = std::time::Instant::now();
    let failed = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for part in cases.chunks(cases.len().div_ceil(2)) {
            let (api, reference, failed) = (&api, &reference, &failed);
            s.spawn(move || {
                for c in part {
                    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                        check(api, c, reference)
                    }));
                    if r.is_err() {
                        failed
                            .lock()
                            .unwrap()
                            .push(format!("{} at {:?}", c.what, c.at));
                    }
                }
            });
        }
    });
    let failed = failed.into_inner().unwrap();
    assert!(
        failed.is_empty(),
        "{} failed cases: {failed:#?}",
        failed.len()
    );
    println!(
        "FMI 3.0 bad input: {} cases, {n_me} of them Model Exchange ({n_values} of values \
         and references, {n_me_rows} of Model Exchange calls, {n_illegal} calls LEGAL \
         forbids), each refused with its log line, unchanged, and recovered by \
         fmi3SetFMUState and by fmi3Reset bit for bit ({:.1} s)",
        cases.len(),
        started.elapsed().as_secs_f64()
    );
    assert!(
        n_me_rows >= 220 && n_illegal >= 300 && n_me >= 500,
        "{n_me_rows}, {n_illegal} and {n_me} cases"
    );
    // SAFETY: the helpers' states, freed once.
    unsafe {
        assert_eq!((api.free_state)(cs_helper.c, &mut cs_state), OK);
        assert_eq!((api.free_state)(me_helper.c, &mut me_state), OK);
    }
    drop((cs_helper, me_helper));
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
