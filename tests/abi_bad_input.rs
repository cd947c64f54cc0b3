//! Bad input through the C ABI, generated from tables (one row per case): NULL arrays,
//! unknown value references, references of another type or causality, duplicates, NaN,
//! infinite and out-of-range values of every settable variable, fixed parameters after
//! initialization, outputs, physically invalid vehicles, bad experiments, bad steps, bad
//! derivative orders and status kinds, unknown log categories, bad FMU-state handles,
//! and every call the state machine (`LEGAL`) forbids in each reachable state.
//!
//! Every row checks: the status is fmi2Error; one `logStatusError` line names the problem;
//! nothing changed (every variable read before and after, and against a twin put into
//! the Error state by a refused call); the instance then refuses every call illegal in
//! the Error state; and both `fmi2SetFMUstate` with a state saved before the bad call and
//! `fmi2Reset` plus the same setup give bit for bit the results of a run that never saw
//! it. Also every function with a NULL instance, and fmi2Instantiate with bad arguments.
//!
//! The same for Model Exchange instances (`At::Me*`: the run goes through the event
//! iteration and an explicit Euler loop of fmi2SetTime, fmi2SetContinuousStates,
//! fmi2GetDerivatives and fmi2CompletedIntegratorStep): a wrong `nx` or `ni`, NULL
//! arrays and flags, states with NaN or infinities, fmi2SetTime out of order or not
//! finite, parameters in continuous-time mode, states and derivatives set as variables,
//! knowns and unknowns of the wrong kind, and a Co-Simulation state restored into a
//! Model Exchange instance (and the other way round).
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod common;

use common::abi::*;
use railride::fmi::variables::{Causality, VarType, Variability, Variable, table};
use railride::fmi2::machine::{Function, Interface, State};
use std::ffi::{CString, c_char, c_int, c_uint, c_void};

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
    /// Right after initialization and its event iteration, in event mode.
    MeEvent,
    /// In continuous-time mode after `PRE_STEPS` integrator steps.
    MeContinuous,
    MeTerminated,
}

const ALL_AT: [At; 9] = [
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
            At::Stepping => State::StepComplete,
            At::Terminated | At::MeTerminated => State::Terminated,
            At::MeEvent => State::EventMode,
            At::MeContinuous => State::ContinuousTimeMode,
        }
    }
}
const STOP_S: f64 = 10.0;
const PRE_STEPS: usize = 50;
const STEPS: usize = 150;
const H: f64 = 1e-3;

fn all_vrs() -> Vec<u32> {
    table()
        .iter()
        .filter(|v| v.var_type == railride::fmi::variables::VarType::Real)
        .map(|v| v.vr)
        .collect()
}

fn of(c: Causality) -> Vec<u32> {
    table()
        .iter()
        .filter(|v| v.causality == c)
        .map(|v| v.vr)
        .collect()
}

fn named(name: &str) -> u32 {
    table().iter().find(|v| v.name == name).unwrap().vr
}

/// Every variable, or None where fmi2GetReal is not allowed.
fn read_all(i: &Instance) -> Option<Vec<u64>> {
    let vrs = all_vrs();
    let mut v = vec![0.0; vrs.len()];
    // SAFETY: valid pointers and lengths.
    let st = unsafe { (i.api.get_real)(i.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
    (st == 0).then(|| v.iter().map(|x| x.to_bits()).collect())
}

fn readable(at: At) -> bool {
    at.state() != State::Instantiated
}

fn ok(st: c_int, what: &str) {
    assert_eq!(st, 0, "{what}");
}

/// The common run: a stop time, inputs and a tunable parameter in initialization mode,
/// steps with a harmonic track, termination; driven up to `at`.
fn drive(i: &Instance, at: At) {
    if at.interface() == Interface::ModelExchange {
        return drive_me(i, at);
    }
    let a = i.api;
    let eta: Vec<u32> = of(Causality::Input)[..4].to_vec();
    // SAFETY: the FMI calling sequence with valid pointers.
    unsafe {
        ok((a.setup_experiment)(i.c, 0, 0.0, 0.0, 1, STOP_S), "setup");
        if at == At::Instantiated {
            return;
        }
        ok((a.enter)(i.c), "enter");
        let e = [1e-3, 0.5e-3, -0.5e-3, 0.0];
        ok((a.set_real)(i.c, eta.as_ptr(), 4, e.as_ptr()), "eta");
        ok(
            (a.set_real)(i.c, &named("suspension.zeta_c"), 1, &0.2),
            "zeta",
        );
        if at == At::Init {
            return;
        }
    }
    finish(i, At::Init, 0..PRE_STEPS);
    if at == At::Terminated {
        // SAFETY: a live instance.
        ok(unsafe { (a.terminate)(i.c) }, "terminate");
    }
}

/// The Model Exchange run: as [`drive`], through the event iteration into
/// continuous-time mode and `PRE_STEPS` integrator steps, terminated from there.
fn drive_me(i: &Instance, at: At) {
    let a = i.api;
    // SAFETY: the FMI calling sequence with valid pointers.
    unsafe {
        ok((a.setup_experiment)(i.c, 0, 0.0, 0.0, 1, STOP_S), "setup");
        if at == At::MeInstantiated {
            return;
        }
        me_init_inputs(i);
        if at == At::MeInit {
            return;
        }
        ok((a.exit)(i.c), "exit");
        ok(
            (a.new_discrete_states)(i.c, &mut EventInfo::default()),
            "event",
        );
        if at == At::MeEvent {
            return;
        }
    }
    finish(i, At::MeEvent, 0..PRE_STEPS);
    if at == At::MeTerminated {
        // SAFETY: a live instance.
        ok(unsafe { (a.terminate)(i.c) }, "terminate");
    }
}

fn me_init_inputs(i: &Instance) {
    let (a, eta) = (i.api, of(Causality::Input)[..4].to_vec());
    // SAFETY: the FMI calling sequence with valid pointers.
    unsafe {
        ok((a.enter)(i.c), "enter");
        let e = [1e-3, 0.5e-3, -0.5e-3, 0.0];
        ok((a.set_real)(i.c, eta.as_ptr(), 4, e.as_ptr()), "eta");
        ok(
            (a.set_real)(i.c, &named("suspension.zeta_c"), 1, &0.2),
            "zeta",
        );
    }
}

/// One explicit Euler step of H from step `k` in continuous-time mode, with the axle
/// inputs of the Co-Simulation run; the event iteration when the FMU asks for it.
fn me_step(i: &Instance, k: usize) {
    let (a, eta) = (i.api, of(Causality::Input)[..4].to_vec());
    let t = k as f64 * H;
    let (mut x, mut dx) = ([0.0; NX], [0.0; NX]);
    let e: Vec<f64> = (0..4).map(|j| 1e-3 * (9.0 * t - j as f64).sin()).collect();
    // SAFETY: the FMI calling sequence with valid pointers.
    unsafe {
        ok((a.set_real)(i.c, eta.as_ptr(), 4, e.as_ptr()), "eta");
        ok((a.get_continuous_states)(i.c, x.as_mut_ptr(), NX), "states");
        ok((a.get_derivatives)(i.c, dx.as_mut_ptr(), NX), "derivatives");
        for (x, d) in x.iter_mut().zip(dx) {
            *x += H * d;
        }
        ok((a.set_time)(i.c, t + H), "time");
        ok((a.set_continuous_states)(i.c, x.as_ptr(), NX), "set states");
        let (mut enter, mut terminate) = (0, 0);
        ok(
            (a.completed_integrator_step)(i.c, 1, &mut enter, &mut terminate),
            "completed step",
        );
        assert_eq!((enter, terminate), (0, 0), "no event within the run");
    }
}

/// The rest of the run from `at`; every variable after every step (and at the end).
fn finish(i: &Instance, at: At, steps: std::ops::Range<usize>) -> Vec<u64> {
    if at.interface() == Interface::ModelExchange {
        return finish_me(i, at, steps);
    }
    let a = i.api;
    let eta: Vec<u32> = of(Causality::Input)[..4].to_vec();
    let mut all = Vec::new();
    // SAFETY: the FMI calling sequence with valid pointers.
    unsafe {
        if at == At::Instantiated {
            ok((a.enter)(i.c), "enter");
            let e = [1e-3, 0.5e-3, -0.5e-3, 0.0];
            ok((a.set_real)(i.c, eta.as_ptr(), 4, e.as_ptr()), "eta");
            ok(
                (a.set_real)(i.c, &named("suspension.zeta_c"), 1, &0.2),
                "zeta",
            );
        }
        if matches!(at, At::Instantiated | At::Init) {
            ok((a.exit)(i.c), "exit");
        }
        if at != At::Terminated {
            for k in steps {
                let t = k as f64 * H;
                let e: Vec<f64> = (0..4).map(|j| 1e-3 * (9.0 * t - j as f64).sin()).collect();
                ok((a.set_real)(i.c, eta.as_ptr(), 4, e.as_ptr()), "eta");
                ok((a.do_step)(i.c, t, H, 1), "step");
                all.extend(read_all(i).unwrap());
            }
        }
    }
    all.extend(read_all(i).unwrap());
    all
}

/// The Model Exchange run's rest from `at`; every variable after every step.
fn finish_me(i: &Instance, at: At, steps: std::ops::Range<usize>) -> Vec<u64> {
    let a = i.api;
    let mut all = Vec::new();
    // SAFETY: the FMI calling sequence with valid pointers.
    unsafe {
        if at == At::MeInstantiated {
            me_init_inputs(i);
        }
        if matches!(at, At::MeInstantiated | At::MeInit) {
            ok((a.exit)(i.c), "exit");
            ok(
                (a.new_discrete_states)(i.c, &mut EventInfo::default()),
                "event",
            );
        }
        if matches!(at, At::MeInstantiated | At::MeInit | At::MeEvent) {
            ok((a.enter_continuous_time_mode)(i.c), "continuous time");
        }
    }
    if at != At::MeTerminated {
        for k in steps {
            me_step(i, k);
            all.extend(read_all(i).unwrap());
        }
    }
    all.extend(read_all(i).unwrap());
    all
}

/// The results after `at` of a run that never saw a bad call.
fn continuation(i: &Instance, at: At) -> Vec<u64> {
    let from = if matches!(
        at,
        At::Instantiated | At::Init | At::MeInstantiated | At::MeInit | At::MeEvent
    ) {
        0
    } else {
        PRE_STEPS
    };
    finish(i, at, from..STEPS)
}

type Call = Box<dyn Fn(&mut Instance) -> c_int + Sync>;

struct Case {
    what: String,
    at: At,
    /// Accepted calls before the bad one (e.g. a parameter that is refused at exit).
    prefix: Option<Call>,
    bad: Call,
    /// What the log line must contain.
    expect: String,
}

fn case(what: impl Into<String>, at: At, expect: impl Into<String>, bad: Call) -> Case {
    Case {
        what: what.into(),
        at,
        prefix: None,
        bad,
        expect: expect.into(),
    }
}

/// A state handle made by a helper instance, usable with any instance of the library.
#[derive(Clone, Copy)]
struct Handle(usize);

impl Handle {
    fn ptr(self) -> C {
        self.0 as C
    }
}

/// Writable memory that is not an FMU state (zeros where a state has its magic).
fn foreign() -> C {
    static FOREIGN: std::sync::OnceLock<usize> = std::sync::OnceLock::new();
    *FOREIGN.get_or_init(|| Box::leak(Box::new([0u64; 16])).as_mut_ptr() as usize) as C
}

fn nul() -> *const c_uint {
    std::ptr::null()
}

fn set_real(vrs: Vec<u32>, values: Vec<f64>) -> Call {
    // SAFETY (of the closure): valid arrays of the same length.
    Box::new(move |i| unsafe { (i.api.set_real)(i.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) })
}

/// Values outside `var`'s range: NaN, the infinities, and just past each finite bound.
fn bad_values(var: &Variable) -> Vec<f64> {
    let r = var.range.clone().unwrap();
    let mut v = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
    if r.min.is_finite() {
        v.push(r.min - 1.0 - r.min.abs());
        if !r.min_inclusive {
            v.push(r.min);
        }
    }
    if r.max.is_finite() {
        v.push(r.max + 1.0 + r.max.abs());
        if !r.max_inclusive {
            v.push(r.max);
        }
    }
    v
}

fn set_integer(vrs: Vec<u32>, values: Vec<c_int>) -> Call {
    // SAFETY (of the closure): valid arrays of the same length.
    Box::new(move |i| unsafe { (i.api.set_integer)(i.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) })
}

/// fmi2SetInteger of an Integer or Enumeration variable: out of its range (NaN and
/// infinities cannot be passed), twice in one call, fixed after initialization.
fn integer_cases(out: &mut Vec<Case>, var: &Variable) {
    let range = var.range.clone().expect("a range");
    let mut bad = vec![i32::MIN, i32::MAX];
    if range.min > f64::from(i32::MIN) {
        bad.push(range.min as i32 - 1);
    }
    if range.max < f64::from(i32::MAX) {
        bad.push(range.max as i32 + 1);
    }
    for at in [At::Instantiated, At::Init] {
        for v in bad.iter().filter(|v| !range.contains(f64::from(**v))) {
            out.push(case(
                format!("fmi2SetInteger {} = {v}", var.name),
                at,
                format!("{} = {v} is not allowed: it must be {range}", var.name),
                set_integer(vec![var.vr], vec![*v]),
            ));
        }
        out.push(case(
            format!("fmi2SetInteger {} twice", var.name),
            at,
            format!("value reference {} appears twice", var.vr),
            set_integer(vec![var.vr, var.vr], vec![1, 1]),
        ));
    }
    if var.variability == Variability::Fixed {
        out.push(case(
            format!("fixed {} after initialization", var.name),
            At::Stepping,
            format!(
                "{} (value reference {}) is a fixed parameter",
                var.name, var.vr
            ),
            set_integer(vec![var.vr], vec![range.min as i32]),
        ));
    }
}

fn value_cases(out: &mut Vec<Case>) {
    let vars = table();
    let eta_1 = of(Causality::Input)[0];
    for var in &vars {
        if var.var_type != VarType::Real {
            integer_cases(out, var);
            for at in [At::Instantiated, At::Init] {
                out.push(case(
                    format!("fmi2SetReal of {:?} {}", var.var_type, var.name),
                    at,
                    format!(
                        "{} (value reference {}) is an {:?} variable",
                        var.name, var.vr, var.var_type
                    ),
                    set_real(vec![var.vr], vec![1.0]),
                ));
            }
            continue;
        }
        match var.causality {
            Causality::Local => {
                let expect = if var.name.starts_with("der(") {
                    "is a state derivative and cannot be set"
                } else {
                    "is a continuous state: set it with fmi2SetContinuousStates"
                };
                for at in [At::Init, At::Stepping, At::MeContinuous] {
                    out.push(case(
                        format!("set local {} in {at:?}", var.name),
                        at,
                        format!("{} (value reference {}) {expect}", var.name, var.vr),
                        set_real(vec![var.vr], vec![0.0]),
                    ));
                }
            }
            Causality::Output => {
                for at in [At::Instantiated, At::Init, At::Stepping] {
                    out.push(case(
                        format!("set output {}", var.name),
                        at,
                        format!("{} (value reference {}) is an output", var.name, var.vr),
                        set_real(vec![var.vr], vec![0.0]),
                    ));
                }
            }
            _ => {
                let Some(range) = var.range.clone() else {
                    continue;
                };
                let ats: &[At] = if var.variability == Variability::Fixed {
                    &[At::Instantiated, At::Init]
                } else if var.causality == Causality::Input {
                    &[At::Instantiated, At::Init, At::MeContinuous, At::Stepping]
                } else {
                    &[At::Instantiated, At::Init, At::MeEvent, At::Stepping]
                };
                for at in ats {
                    for v in bad_values(var) {
                        out.push(case(
                            format!("{} = {v}", var.name),
                            *at,
                            format!("{} = {v} is not allowed: it must be {range}", var.name),
                            set_real(vec![var.vr], vec![v]),
                        ));
                    }
                }
                // one good and one bad value in one call: neither is stored
                if var.vr != eta_1 {
                    out.push(case(
                        format!("track.eta_1 and {} = NaN in one call", var.name),
                        ats[ats.len() - 1],
                        format!("{} = NaN is not allowed", var.name),
                        set_real(vec![eta_1, var.vr], vec![2e-3, f64::NAN]),
                    ));
                }
                if var.variability == Variability::Fixed {
                    out.push(case(
                        format!("fixed {} after initialization", var.name),
                        At::Stepping,
                        format!(
                            "{} (value reference {}) is a fixed parameter",
                            var.name, var.vr
                        ),
                        set_real(vec![var.vr], vec![var.start.unwrap()]),
                    ));
                }
            }
        }
    }
    // physically invalid vehicles: each value allowed on its own, the vehicle refused as
    // a whole at fmi2ExitInitializationMode, naming the variable
    for (name, value, expect) in [
        (
            "geometry.front_support",
            30.0,
            "geometry.front_support (front_support_m) = 30",
        ),
        (
            "geometry.rear_support",
            40.0,
            "geometry.rear_support (rear_support_m) = 40",
        ),
        ("geometry.wheelbase", 25.0, "wheelbase"),
        (
            "carbody.length",
            5.0,
            "inside the carbody (0, carbody_length_m), here (0, 5)",
        ),
    ] {
        let vr = named(name);
        out.push(Case {
            what: format!("vehicle with {name} = {value}"),
            at: At::Init,
            // SAFETY (of the closure): valid pointers.
            prefix: Some(Box::new(move |i| unsafe {
                (i.api.set_real)(i.c, &vr, 1, &value)
            })),
            // SAFETY (of the closure): a live instance.
            bad: Box::new(|i| unsafe { (i.api.exit)(i.c) }),
            expect: expect.into(),
        });
    }
}

fn reference_cases(out: &mut Vec<Case>) {
    let n = table().len() as u32;
    let (inputs, outputs, params) = (
        of(Causality::Input),
        of(Causality::Output),
        of(Causality::Parameter),
    );
    let (eta, acc) = (inputs[0], outputs[0]);
    for unknown in [n, n + 7, u32::MAX] {
        let expect = format!("unknown value reference {unknown}");
        out.push(case(
            format!("fmi2SetReal of unknown {unknown}"),
            At::Stepping,
            &expect,
            set_real(vec![eta, unknown], vec![0.0, 0.0]),
        ));
        out.push(case(
            format!("fmi2GetReal of unknown {unknown}"),
            At::Stepping,
            &expect,
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe {
                let mut v = [0.0; 2];
                (i.api.get_real)(i.c, [acc, unknown].as_ptr(), 2, v.as_mut_ptr())
            }),
        ));
        out.push(case(
            format!("input derivative of unknown {unknown}"),
            At::Stepping,
            &expect,
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe { (i.api.set_input_derivatives)(i.c, &unknown, 1, &1, &1.0) }),
        ));
        out.push(case(
            format!("output derivative of unknown {unknown}"),
            At::Stepping,
            &expect,
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe {
                let mut v = 0.0;
                (i.api.get_output_derivatives)(i.c, &unknown, 1, &1, &mut v)
            }),
        ));
        for (u, k) in [(unknown, eta), (acc, unknown)] {
            out.push(case(
                format!("directional derivative d{u}/d{k}"),
                At::Stepping,
                &expect,
                // SAFETY (of the closure): valid pointers.
                Box::new(move |i| unsafe {
                    let mut v = 0.0;
                    (i.api.directional)(i.c, &u, 1, &k, 1, &1.0, &mut v)
                }),
            ));
        }
    }
    // references of another type: this FMU has only Reals
    for vr in [0, eta, acc, n] {
        type G = fn(&Instance, u32) -> c_int;
        let typed: [(&str, &str, G); 6] = [
            ("fmi2GetInteger", "an Integer", |i, vr| unsafe {
                (i.api.get_integer)(i.c, &vr, 1, &mut 0)
            }),
            ("fmi2GetBoolean", "a Boolean", |i, vr| unsafe {
                (i.api.get_boolean)(i.c, &vr, 1, &mut 0)
            }),
            ("fmi2GetString", "a String", |i, vr| unsafe {
                (i.api.get_string)(i.c, &vr, 1, &mut std::ptr::null())
            }),
            ("fmi2SetInteger", "an Integer", |i, vr| unsafe {
                (i.api.set_integer)(i.c, &vr, 1, &1)
            }),
            ("fmi2SetBoolean", "a Boolean", |i, vr| unsafe {
                (i.api.set_boolean)(i.c, &vr, 1, &1)
            }),
            ("fmi2SetString", "a String", |i, vr| unsafe {
                (i.api.set_string)(i.c, &vr, 1, &c"x".as_ptr())
            }),
        ];
        for (f, kind, g) in typed {
            let expect = if !f.contains("Integer") {
                format!("value reference {vr} is not {kind} variable")
            } else if vr < n {
                // Integer variables exist; this one is a Real
                format!("(value reference {vr}) is a Real variable")
            } else {
                format!("unknown value reference {vr}")
            };
            out.push(case(
                format!("{f} of {vr}"),
                At::Stepping,
                expect,
                Box::new(move |i| g(i, vr)),
            ));
        }
    }
    // references of another causality
    for vr in [params[0], params[params.len() - 1], acc] {
        out.push(case(
            format!("input derivative of non-input {vr}"),
            At::Stepping,
            format!("(value reference {vr}) is not an input"),
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe { (i.api.set_input_derivatives)(i.c, &vr, 1, &1, &1.0) }),
        ));
        out.push(case(
            format!("directional derivative with known {vr}"),
            At::Stepping,
            format!("(value reference {vr}) is not an input"),
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe {
                let mut v = 0.0;
                (i.api.directional)(i.c, &acc, 1, &vr, 1, &1.0, &mut v)
            }),
        ));
    }
    for vr in [params[0], eta] {
        out.push(case(
            format!("output derivative of non-output {vr}"),
            At::Stepping,
            format!("(value reference {vr}) is not an output"),
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe {
                let mut v = 0.0;
                (i.api.get_output_derivatives)(i.c, &vr, 1, &1, &mut v)
            }),
        ));
        out.push(case(
            format!("directional derivative of non-output {vr}"),
            At::Stepping,
            format!("(value reference {vr}) is not an output"),
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe {
                let mut v = 0.0;
                (i.api.directional)(i.c, &vr, 1, &eta, 1, &1.0, &mut v)
            }),
        ));
    }
    // duplicates in one call
    let zeta = named("suspension.zeta_c");
    for (vrs, at) in [
        (vec![eta, eta], At::Stepping),
        (vec![zeta, eta, zeta], At::Stepping),
        (vec![params[0], params[0]], At::Init),
    ] {
        let dup = vrs[0];
        let values = vec![0.1; vrs.len()];
        out.push(case(
            format!("fmi2SetReal with {vrs:?}"),
            at,
            format!("value reference {dup} appears twice in one call"),
            set_real(vrs, values),
        ));
    }
    out.push(case(
        "input derivatives of eta twice",
        At::Stepping,
        format!("value reference {eta} appears twice"),
        // SAFETY (of the closure): valid pointers.
        Box::new(move |i| unsafe {
            (i.api.set_input_derivatives)(
                i.c,
                [eta, eta].as_ptr(),
                2,
                [1, 1].as_ptr(),
                [1.0, 2.0].as_ptr(),
            )
        }),
    ));
}

fn null_cases(out: &mut Vec<Case>, state: Handle, bytes: &'static [c_char]) {
    let (eta, acc) = (of(Causality::Input)[0], of(Causality::Output)[0]);
    let vrs = [eta, acc];
    type F = Box<dyn Fn(&Instance) -> c_int + Sync>;
    // SAFETY (of every closure): every non-NULL pointer is valid for its length.
    let rows: Vec<(&str, &str, F)> = unsafe {
        vec![
            (
                "fmi2GetReal",
                "vr is NULL but its length is 2",
                Box::new(move |i| (i.api.get_real)(i.c, nul(), 2, [0.0; 2].as_mut_ptr())),
            ),
            (
                "fmi2GetReal",
                "value is NULL but its length is 2",
                Box::new(move |i| (i.api.get_real)(i.c, vrs.as_ptr(), 2, std::ptr::null_mut())),
            ),
            (
                "fmi2SetReal",
                "vr is NULL but its length is 1",
                Box::new(move |i| (i.api.set_real)(i.c, nul(), 1, &0.0)),
            ),
            (
                "fmi2SetReal",
                "value is NULL but its length is 1",
                Box::new(move |i| (i.api.set_real)(i.c, &eta, 1, std::ptr::null())),
            ),
            (
                "fmi2GetInteger",
                "vr is NULL",
                Box::new(move |i| (i.api.get_integer)(i.c, nul(), 3, [0; 3].as_mut_ptr())),
            ),
            (
                "fmi2GetBoolean",
                "vr is NULL",
                Box::new(move |i| (i.api.get_boolean)(i.c, nul(), 3, [0; 3].as_mut_ptr())),
            ),
            (
                "fmi2GetString",
                "vr is NULL",
                Box::new(move |i| (i.api.get_string)(i.c, nul(), 1, &mut std::ptr::null())),
            ),
            (
                "fmi2SetInteger",
                "vr is NULL",
                Box::new(move |i| (i.api.set_integer)(i.c, nul(), 1, &0)),
            ),
            (
                "fmi2SetBoolean",
                "vr is NULL",
                Box::new(move |i| (i.api.set_boolean)(i.c, nul(), 1, &0)),
            ),
            (
                "fmi2SetString",
                "vr is NULL",
                Box::new(move |i| (i.api.set_string)(i.c, nul(), 1, &std::ptr::null())),
            ),
            (
                "fmi2SetRealInputDerivatives",
                "vr is NULL",
                Box::new(move |i| (i.api.set_input_derivatives)(i.c, nul(), 1, &1, &1.0)),
            ),
            (
                "fmi2SetRealInputDerivatives",
                "order is NULL",
                Box::new(move |i| {
                    (i.api.set_input_derivatives)(i.c, &eta, 1, std::ptr::null(), &1.0)
                }),
            ),
            (
                "fmi2SetRealInputDerivatives",
                "value is NULL",
                Box::new(move |i| {
                    (i.api.set_input_derivatives)(i.c, &eta, 1, &1, std::ptr::null())
                }),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                "vr is NULL",
                Box::new(move |i| (i.api.get_output_derivatives)(i.c, nul(), 1, &1, &mut 0.0)),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                "order is NULL",
                Box::new(move |i| {
                    (i.api.get_output_derivatives)(i.c, &acc, 1, std::ptr::null(), &mut 0.0)
                }),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                "value is NULL",
                Box::new(move |i| {
                    (i.api.get_output_derivatives)(i.c, &acc, 1, &1, std::ptr::null_mut())
                }),
            ),
            (
                "fmi2GetDirectionalDerivative",
                "vUnknown_ref is NULL",
                Box::new(move |i| (i.api.directional)(i.c, nul(), 1, &eta, 1, &1.0, &mut 0.0)),
            ),
            (
                "fmi2GetDirectionalDerivative",
                "vKnown_ref is NULL",
                Box::new(move |i| (i.api.directional)(i.c, &acc, 1, nul(), 1, &1.0, &mut 0.0)),
            ),
            (
                "fmi2GetDirectionalDerivative",
                "dvKnown is NULL",
                Box::new(move |i| {
                    (i.api.directional)(i.c, &acc, 1, &eta, 1, std::ptr::null(), &mut 0.0)
                }),
            ),
            (
                "fmi2GetDirectionalDerivative",
                "dvUnknown is NULL",
                Box::new(move |i| {
                    (i.api.directional)(i.c, &acc, 1, &eta, 1, &1.0, std::ptr::null_mut())
                }),
            ),
            (
                "fmi2SetDebugLogging",
                "categories is NULL but its length is 2",
                Box::new(|i| (i.api.set_debug_logging)(i.c, 1, 2, std::ptr::null())),
            ),
            (
                "fmi2SetDebugLogging",
                "a category name is NULL",
                Box::new(|i| {
                    let names = [c"logCalls".as_ptr(), std::ptr::null()];
                    (i.api.set_debug_logging)(i.c, 1, 2, names.as_ptr())
                }),
            ),
            (
                "fmi2SetDebugLogging",
                "unknown log category `logAll`",
                Box::new(|i| (i.api.set_debug_logging)(i.c, 1, 1, [c"logAll".as_ptr()].as_ptr())),
            ),
            (
                "fmi2GetFMUstate",
                "FMUstate is NULL",
                Box::new(|i| (i.api.get_state)(i.c, std::ptr::null_mut())),
            ),
            (
                "fmi2GetFMUstate",
                "the FMU state is not one of this FMU's states",
                Box::new(|i| {
                    let mut p = foreign();
                    (i.api.get_state)(i.c, &mut p)
                }),
            ),
            (
                "fmi2SetFMUstate",
                "the FMU state is NULL",
                Box::new(|i| (i.api.set_state)(i.c, std::ptr::null_mut())),
            ),
            (
                "fmi2SetFMUstate",
                "the FMU state is not one of this FMU's states",
                Box::new(|i| (i.api.set_state)(i.c, foreign())),
            ),
            (
                "fmi2FreeFMUstate",
                "FMUstate is NULL",
                Box::new(|i| (i.api.free_state)(i.c, std::ptr::null_mut())),
            ),
            (
                "fmi2FreeFMUstate",
                "the FMU state is not one of this FMU's states",
                Box::new(|i| {
                    let mut p = foreign();
                    (i.api.free_state)(i.c, &mut p)
                }),
            ),
            (
                "fmi2SerializedFMUstateSize",
                "the FMU state is NULL",
                Box::new(|i| (i.api.state_size)(i.c, std::ptr::null_mut(), &mut 0)),
            ),
            (
                "fmi2SerializedFMUstateSize",
                "size is NULL",
                Box::new(move |i| (i.api.state_size)(i.c, state.ptr(), std::ptr::null_mut())),
            ),
            (
                "fmi2SerializeFMUstate",
                "serializedState is NULL",
                Box::new(move |i| {
                    (i.api.serialize)(i.c, state.ptr(), std::ptr::null_mut(), 1 << 20)
                }),
            ),
            (
                "fmi2SerializeFMUstate",
                "size = 10 is not allowed",
                Box::new(move |i| (i.api.serialize)(i.c, state.ptr(), [0; 10].as_mut_ptr(), 10)),
            ),
            (
                "fmi2SerializeFMUstate",
                "the FMU state is NULL",
                Box::new(|i| {
                    (i.api.serialize)(i.c, std::ptr::null_mut(), [0; 10].as_mut_ptr(), 10)
                }),
            ),
            (
                "fmi2DeSerializeFMUstate",
                "serializedState is NULL",
                Box::new(|i| {
                    (i.api.deserialize)(i.c, std::ptr::null(), 100, &mut std::ptr::null_mut())
                }),
            ),
            (
                "fmi2DeSerializeFMUstate",
                "FMUstate is NULL",
                Box::new(move |i| {
                    (i.api.deserialize)(i.c, bytes.as_ptr(), bytes.len(), std::ptr::null_mut())
                }),
            ),
            (
                "fmi2DeSerializeFMUstate",
                "the FMU state is not one of this FMU's states",
                Box::new(move |i| {
                    let mut p = foreign();
                    (i.api.deserialize)(i.c, bytes.as_ptr(), bytes.len(), &mut p)
                }),
            ),
            (
                "fmi2GetStatus",
                "value is NULL",
                Box::new(|i| (i.api.get_status)(i.c, 0, std::ptr::null_mut())),
            ),
            (
                "fmi2GetRealStatus",
                "value is NULL",
                Box::new(|i| (i.api.get_real_status)(i.c, 2, std::ptr::null_mut())),
            ),
            (
                "fmi2GetBooleanStatus",
                "value is NULL",
                Box::new(|i| (i.api.get_boolean_status)(i.c, 3, std::ptr::null_mut())),
            ),
            (
                "fmi2GetStringStatus",
                "value is NULL",
                Box::new(|i| (i.api.get_string_status)(i.c, 1, std::ptr::null_mut())),
            ),
        ]
    };
    for (f, expect, g) in rows {
        out.push(case(
            format!("{f}: {expect}"),
            At::Stepping,
            format!("{f}: {expect}"),
            Box::new(move |i| g(i)),
        ));
    }
}

fn call_cases(out: &mut Vec<Case>) {
    let (eta, acc) = (of(Causality::Input)[0], of(Causality::Output)[0]);
    type F = Box<dyn Fn(&Instance) -> c_int + Sync>;
    let mut rows: Vec<(At, String, F)> = Vec::new();
    for (start, defined, stop, expect) in [
        (f64::NAN, 0, 0.0, "startTime = NaN is not allowed"),
        (f64::INFINITY, 0, 0.0, "startTime = inf is not allowed"),
        (0.0, 1, f64::NAN, "stopTime = NaN is not allowed"),
        (0.0, 1, f64::NEG_INFINITY, "stopTime = -inf is not allowed"),
        (
            1.0,
            1,
            0.5,
            "stopTime = 0.5 is not allowed: it must not be before startTime = 1",
        ),
    ] {
        rows.push((
            At::Instantiated,
            format!("fmi2SetupExperiment: {expect}"),
            // SAFETY (of the closure): a live instance.
            Box::new(move |i| unsafe {
                (i.api.setup_experiment)(i.c, 0, 0.0, start, defined, stop)
            }),
        ));
    }
    let now = PRE_STEPS as f64 * H;
    for h in [0.0, -1e-3, -0.0, f64::NAN, f64::NEG_INFINITY] {
        rows.push((
            At::Stepping,
            format!(
                "communication step size = {h} is not allowed: it must be positive and at most 10 s"
            ),
            // SAFETY (of the closure): a live instance.
            Box::new(move |i| unsafe { (i.api.do_step)(i.c, now, h, 1) }),
        ));
    }
    for t in [now + 0.01, now - H, 0.0, -now, now * (1.0 + 1e-6)] {
        rows.push((
            At::Stepping,
            format!("currentCommunicationPoint = {t} does not match the FMU's time {now}"),
            // SAFETY (of the closure): a live instance.
            Box::new(move |i| unsafe { (i.api.do_step)(i.c, t, H, 1) }),
        ));
    }
    for t in [f64::NAN, f64::INFINITY] {
        rows.push((
            At::Stepping,
            format!("currentCommunicationPoint = {t} is not allowed"),
            // SAFETY (of the closure): a live instance.
            Box::new(move |i| unsafe { (i.api.do_step)(i.c, t, H, 1) }),
        ));
    }
    // (too large steps pass the stop time first)
    for h in [STOP_S, STOP_S - now + 1e-6, 10.5, 1e300, f64::INFINITY] {
        rows.push((
            At::Stepping,
            format!("a step of {h} s from {now} s passes the stop time {STOP_S} s"),
            // SAFETY (of the closure): a live instance.
            Box::new(move |i| unsafe { (i.api.do_step)(i.c, now, h, 1) }),
        ));
    }
    for order in [0, 2, 3, -1] {
        rows.push((
            At::Stepping,
            format!("derivative order {order} is not available"),
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe { (i.api.set_input_derivatives)(i.c, &eta, 1, &order, &1.0) }),
        ));
        rows.push((
            At::Stepping,
            format!("derivative order {order} is not available"),
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe {
                (i.api.get_output_derivatives)(i.c, &acc, 1, &order, &mut 0.0)
            }),
        ));
    }
    for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for at in [At::Init, At::Stepping] {
            rows.push((
                at,
                format!("derivative of track.eta_1 = {v} is not allowed"),
                // SAFETY (of the closure): valid pointers.
                Box::new(move |i| unsafe { (i.api.set_input_derivatives)(i.c, &eta, 1, &1, &v) }),
            ));
        }
        rows.push((
            At::Stepping,
            format!("seed of track.eta_1 = {v} is not allowed"),
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe { (i.api.directional)(i.c, &acc, 1, &eta, 1, &v, &mut 0.0) }),
        ));
    }
    for kind in [-1, 1, 2, 3, 99] {
        rows.push((
            At::Stepping,
            format!("status kind {kind} is not available from fmi2GetStatus"),
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe { (i.api.get_status)(i.c, kind, &mut 0) }),
        ));
    }
    for kind in [0, 1, 3] {
        rows.push((
            At::Stepping,
            format!("status kind {kind} is not available from fmi2GetRealStatus"),
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe { (i.api.get_real_status)(i.c, kind, &mut 0.0) }),
        ));
        rows.push((
            At::Stepping,
            format!("status kind {kind} is not available from fmi2GetIntegerStatus"),
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe { (i.api.get_integer_status)(i.c, kind, &mut 0) }),
        ));
        rows.push((
            At::Terminated,
            format!(
                "status kind {} is not available from fmi2GetBooleanStatus",
                kind % 3
            ),
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe { (i.api.get_boolean_status)(i.c, kind % 3, &mut 0) }),
        ));
        rows.push((
            At::Terminated,
            format!(
                "status kind {} is not available from fmi2GetStringStatus",
                kind + 2
            ),
            // SAFETY (of the closure): valid pointers.
            Box::new(move |i| unsafe {
                (i.api.get_string_status)(i.c, kind + 2, &mut std::ptr::null())
            }),
        ));
    }
    for (at, expect, g) in rows {
        out.push(case(expect.clone(), at, expect, Box::new(move |i| g(i))));
    }
}

/// The Model Exchange calls with bad arguments; `cs` and `me` are saved states (handle
/// and serialized bytes) of a Co-Simulation and a Model Exchange instance.
fn me_cases(out: &mut Vec<Case>, cs: (Handle, &'static [c_char]), me: (Handle, &'static [c_char])) {
    type F = Box<dyn Fn(&Instance) -> c_int + Sync>;
    let mut rows: Vec<(At, String, F)> = Vec::new();
    // the time of the last completed step, as the run computes it
    let now = (PRE_STEPS - 1) as f64 * H + H;
    // SAFETY (of every closure below): every non-NULL pointer is valid for its length.
    unsafe {
        for nx in [0, NX - 1, NX + 1, usize::MAX / 8] {
            let expect = format!("nx = {nx} is not allowed: this FMU has {NX} continuous states");
            rows.push((
                At::MeContinuous,
                format!("fmi2SetContinuousStates: {expect}"),
                Box::new(move |i| (i.api.set_continuous_states)(i.c, [0.0; NX + 1].as_ptr(), nx)),
            ));
            for at in [At::MeInit, At::MeEvent, At::MeContinuous, At::MeTerminated] {
                if at != At::MeInit {
                    rows.push((
                        at,
                        format!("fmi2GetDerivatives: {expect}"),
                        Box::new(move |i| {
                            (i.api.get_derivatives)(i.c, [0.0; NX + 1].as_mut_ptr(), nx)
                        }),
                    ));
                }
                rows.push((
                    at,
                    format!("fmi2GetContinuousStates: {expect}"),
                    Box::new(move |i| {
                        (i.api.get_continuous_states)(i.c, [0.0; NX + 1].as_mut_ptr(), nx)
                    }),
                ));
            }
            rows.push((
                At::MeInstantiated,
                format!("fmi2GetNominalsOfContinuousStates: {expect}"),
                Box::new(move |i| (i.api.get_nominals)(i.c, [0.0; NX + 1].as_mut_ptr(), nx)),
            ));
        }
        for (f, expect, g) in [
            (
                "fmi2SetContinuousStates",
                "x is NULL but its length is 42",
                (|i| (i.api.set_continuous_states)(i.c, std::ptr::null(), NX))
                    as fn(&Instance) -> c_int,
            ),
            (
                "fmi2GetDerivatives",
                "derivatives is NULL but its length is 42",
                |i| (i.api.get_derivatives)(i.c, std::ptr::null_mut(), NX),
            ),
            (
                "fmi2GetContinuousStates",
                "x is NULL but its length is 42",
                |i| (i.api.get_continuous_states)(i.c, std::ptr::null_mut(), NX),
            ),
            (
                "fmi2GetNominalsOfContinuousStates",
                "x_nominal is NULL but its length is 42",
                |i| (i.api.get_nominals)(i.c, std::ptr::null_mut(), NX),
            ),
            (
                "fmi2CompletedIntegratorStep",
                "enterEventMode is NULL",
                |i| (i.api.completed_integrator_step)(i.c, 1, std::ptr::null_mut(), &mut 0),
            ),
            (
                "fmi2CompletedIntegratorStep",
                "terminateSimulation is NULL",
                |i| (i.api.completed_integrator_step)(i.c, 1, &mut 0, std::ptr::null_mut()),
            ),
            (
                "fmi2GetEventIndicators",
                "ni = 1 is not allowed: this FMU has 0 event indicators",
                |i| (i.api.get_event_indicators)(i.c, [0.0; 2].as_mut_ptr(), 1),
            ),
            ("fmi2GetEventIndicators", "ni = 42 is not allowed", |i| {
                (i.api.get_event_indicators)(i.c, std::ptr::null_mut(), NX)
            }),
        ] {
            rows.push((At::MeContinuous, format!("{f}: {expect}"), Box::new(g)));
        }
        rows.push((
            At::MeEvent,
            "fmi2NewDiscreteStates: fmi2eventInfo is NULL".into(),
            Box::new(|i| (i.api.new_discrete_states)(i.c, std::ptr::null_mut())),
        ));
        // states with NaN or infinities, in every slot: the message names the state
        let names: Vec<String> = railride::coach::ContinuousState::all()
            .iter()
            .map(|s| s.name())
            .collect();
        for (k, name) in names.into_iter().enumerate() {
            for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                rows.push((
                    At::MeContinuous,
                    format!("fmi2SetContinuousStates: {name} = {v} is not allowed: a continuous state must be finite"),
                    Box::new(move |i| {
                        let mut x = [0.0; NX];
                        ok((i.api.get_continuous_states)(i.c, x.as_mut_ptr(), NX), "states");
                        x[k] = v;
                        (i.api.set_continuous_states)(i.c, x.as_ptr(), NX)
                    }),
                ));
            }
        }
        // the time: not behind the last completed step, finite
        for (at, t) in [
            (At::MeContinuous, now - H),
            (At::MeContinuous, 0.0),
            (At::MeContinuous, -1.0),
            (At::MeEvent, -1e-3),
        ] {
            let committed = if at == At::MeContinuous { now } else { 0.0 };
            rows.push((
                at,
                format!(
                    "fmi2SetTime: time = {t} s is not allowed: it is before the last completed \
                     integrator step or event at {committed} s"
                ),
                Box::new(move |i| (i.api.set_time)(i.c, t)),
            ));
        }
        for t in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            rows.push((
                At::MeContinuous,
                format!("fmi2SetTime: time = {t} is not allowed: it must be finite"),
                Box::new(move |i| (i.api.set_time)(i.c, t)),
            ));
        }
        // parameters only at events, and fixed ones not even then
        for name in [
            "vehicle.speed",
            "suspension.zeta_c",
            "carbody.mass",
            "track.A",
        ] {
            let vr = named(name);
            rows.push((
                At::MeContinuous,
                format!(
                    "fmi2SetReal: {name} (value reference {vr}) is a parameter: in \
                     continuous-time mode only inputs can be set"
                ),
                Box::new(move |i| (i.api.set_real)(i.c, &vr, 1, &0.5)),
            ));
        }
        let mass = named("carbody.mass");
        rows.push((
            At::MeEvent,
            format!("fmi2SetReal: carbody.mass (value reference {mass}) is a fixed parameter"),
            Box::new(move |i| (i.api.set_real)(i.c, &mass, 1, &3.5e4)),
        ));
        // knowns and unknowns of the wrong kind
        let (state, der) = (named("states.z_c"), named("der(states.z_c)"));
        let (zeta, acc) = (named("suspension.zeta_c"), of(Causality::Output)[0]);
        let name_of = |vr: u32| table()[vr as usize].name.clone();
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
            rows.push((
                At::MeContinuous,
                format!(
                    "fmi2GetDirectionalDerivative: {} (value reference {bad}) {expect}",
                    name_of(bad)
                ),
                Box::new(move |i| (i.api.directional)(i.c, &u, 1, &k, 1, &1.0, &mut 0.0)),
            ));
        }
        rows.push((
            At::MeContinuous,
            "fmi2GetDirectionalDerivative: seed of states.z_c = NaN is not allowed".into(),
            Box::new(move |i| (i.api.directional)(i.c, &der, 1, &state, 1, &f64::NAN, &mut 0.0)),
        ));
    }
    // a state of the other interface, as a handle and as bytes
    let refused = |by: &str, this: &str| {
        format!(
            "serialized FMU state rejected: it was saved by a {by} instance, this is a {this} instance"
        )
    };
    for (at, (handle, bytes), by, this) in [
        (At::MeContinuous, cs, "CoSimulation", "ModelExchange"),
        (At::MeInstantiated, cs, "CoSimulation", "ModelExchange"),
        (At::Stepping, me, "ModelExchange", "CoSimulation"),
    ] {
        rows.push((
            at,
            format!("fmi2SetFMUstate: {}", refused(by, this)),
            // SAFETY (of the closure): a live state.
            Box::new(move |i| unsafe { (i.api.set_state)(i.c, handle.ptr()) }),
        ));
        rows.push((
            at,
            format!("fmi2DeSerializeFMUstate: {}", refused(by, this)),
            // SAFETY (of the closure): valid bytes and slot.
            Box::new(move |i| unsafe {
                (i.api.deserialize)(i.c, bytes.as_ptr(), bytes.len(), &mut std::ptr::null_mut())
            }),
        ));
    }
    for (at, expect, g) in rows {
        out.push(case(expect.clone(), at, expect, Box::new(move |i| g(i))));
    }
}

/// Every call `LEGAL` forbids in each reachable state of each interface (with harmless
/// arguments; `states` are saved states of a Co-Simulation and a Model Exchange instance).
fn illegal_cases(out: &mut Vec<Case>, states: [Handle; 2]) {
    for at in ALL_AT {
        let (s, interface) = (at.state(), at.interface());
        let state = states[usize::from(interface == Interface::ModelExchange)];
        for f in Function::all() {
            if !f.allowed_in(interface, s) {
                out.push(case(
                    format!("{} in {s:?}", f.c_name()),
                    at,
                    format!("{} is not allowed in state {s:?}", f.c_name()),
                    Box::new(move |i| call(i, f, state.ptr())),
                ));
            }
        }
    }
}

fn last_error(i: &Instance, from: usize) -> Vec<(c_int, String, String)> {
    i.log.lock().unwrap()[from..]
        .iter()
        .filter(|(s, _, _)| *s >= ERROR)
        .cloned()
        .collect()
}

/// One row: the bad call, its log line, nothing changed, the Error state, and recovery
/// by fmi2SetFMUstate and by fmi2Reset to the untouched run.
fn check(api: &Api, c: &Case, states: [Handle; 2], reference: &[Vec<u64>; 9]) {
    let what = &c.what;
    let untouched = &reference[c.at as usize];
    let interface = c.at.interface();
    let state = states[usize::from(interface == Interface::ModelExchange)];
    for recover_by_reset in [false, true] {
        let mut i = Instance::of(api, interface);
        drive(&i, c.at);
        let mut saved: C = std::ptr::null_mut();
        // SAFETY: a live instance and slot.
        ok(unsafe { (api.get_state)(i.c, &mut saved) }, "save");
        // (before the accepted prefix too: a vehicle refused as a whole is not kept)
        let before = readable(c.at).then(|| read_all(&i).unwrap());
        if let Some(p) = &c.prefix {
            assert_eq!(p(&mut i), 0, "{what}: prefix");
        }
        let from = i.log.lock().unwrap().len();
        let status = (c.bad)(&mut i);
        assert_eq!(status, ERROR, "{what}: status");
        let errors = last_error(&i, from);
        assert!(
            errors.len() == 1 && errors[0].1 == "logStatusError" && errors[0].2.contains(&c.expect),
            "{what}: expected one error line with `{}`, got {errors:?}",
            c.expect
        );
        let after = read_all(&i).expect("readable in the Error state");
        if let Some(before) = &before {
            assert_eq!(before, &after, "{what}: the bad call changed a value");
        }
        // a twin in the same place, put into Error by a refused call, reads the same
        if c.prefix.is_none() {
            let twin = Instance::of(api, interface);
            drive(&twin, c.at);
            if readable(c.at) {
                read_all(&twin).unwrap();
            }
            // SAFETY: a live instance.
            assert_eq!(unsafe { (api.cancel_step)(twin.c) }, ERROR);
            assert_eq!(
                read_all(&twin).unwrap(),
                after,
                "{what}: differs from the twin"
            );
        }
        // only the calls legal in the Error state are accepted
        for f in Function::all() {
            if !f.allowed_in(interface, State::Error) {
                let from = i.log.lock().unwrap().len();
                assert_eq!(
                    call(&mut i, f, state.ptr()),
                    ERROR,
                    "{what}: {f:?} in Error"
                );
                let errors = last_error(&i, from);
                let refusal = format!("{} is not allowed in state Error", f.c_name());
                assert!(
                    errors.len() == 1 && errors[0].2 == refusal,
                    "{what}: {f:?}: {errors:?}"
                );
            }
        }
        assert_eq!(
            read_all(&i).unwrap(),
            after,
            "{what}: changed in the Error state"
        );
        let continued = if recover_by_reset {
            // SAFETY: a live instance.
            ok(unsafe { (api.reset)(i.c) }, "reset");
            drive(&i, c.at);
            continuation(&i, c.at)
        } else {
            // SAFETY: a live instance and state.
            ok(unsafe { (api.set_state)(i.c, saved) }, "restore");
            continuation(&i, c.at)
        };
        assert!(
            &continued == untouched,
            "{what}: recovered by {} differs from the untouched run",
            if recover_by_reset {
                "fmi2Reset"
            } else {
                "fmi2SetFMUstate"
            }
        );
        // SAFETY: a live state, freed once.
        ok(unsafe { (api.free_state)(i.c, &mut saved) }, "free");
    }
}

/// A saved state (handle and serialized bytes) of a helper instance driven to `at`.
fn helper_state(api: &Api, at: At) -> (Instance<'_>, C, &'static [c_char]) {
    let helper = Instance::of(api, at.interface());
    drive(&helper, at);
    let mut state: C = std::ptr::null_mut();
    let mut size = 0;
    // SAFETY: a live instance, slot and buffer.
    let bytes: &'static [c_char] = unsafe {
        ok((api.get_state)(helper.c, &mut state), "helper state");
        ok((api.state_size)(helper.c, state, &mut size), "size");
        let bytes = Box::leak(vec![0 as c_char; size].into_boxed_slice());
        ok(
            (api.serialize)(helper.c, state, bytes.as_mut_ptr(), size),
            "serialize",
        );
        bytes
    };
    (helper, state, bytes)
}

#[test]
fn every_bad_call_is_refused_logged_changes_nothing_and_recovers_exactly() {
    let api = library();
    let (helper, mut state, bytes) = helper_state(&api, At::Stepping);
    let (me_helper, mut me_state, me_bytes) = helper_state(&api, At::MeContinuous);
    let handle = Handle(state as usize);
    let me_handle = Handle(me_state as usize);
    let mut cases = Vec::new();
    value_cases(&mut cases);
    reference_cases(&mut cases);
    null_cases(&mut cases, handle, bytes);
    call_cases(&mut cases);
    me_cases(&mut cases, (handle, bytes), (me_handle, me_bytes));
    illegal_cases(&mut cases, [handle, me_handle]);
    let reference: [Vec<u64>; 9] = ALL_AT.map(|at| {
        let i = Instance::of(&api, at.interface());
        drive(&i, at);
        continuation(&i, at)
    });
    let started = std::time::Instant::now();
    let failed = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for part in cases.chunks(cases.len().div_ceil(2)) {
            let (api, reference, failed) = (&api, &reference, &failed);
            s.spawn(move || {
                for c in part {
                    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                        check(api, c, [handle, me_handle], reference)
                    }));
                    if r.is_err() {
                        failed.lock().unwrap().push(c.what.clone());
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
        "bad input: {} cases, each refused with its log line, unchanged, and recovered by \
         fmi2SetFMUstate and by fmi2Reset bit for bit ({:.1} s)",
        cases.len(),
        started.elapsed().as_secs_f64()
    );
    assert!(cases.len() >= 300, "{} cases", cases.len());
    common::figures::check_readme("bad-input cases", cases.len() as u64);
    // SAFETY: the helpers' states, freed once.
    ok(unsafe { (api.free_state)(helper.c, &mut state) }, "free");
    // SAFETY: as above.
    ok(
        unsafe { (api.free_state)(me_helper.c, &mut me_state) },
        "free",
    );
    drop((helper, me_helper));
}

#[test]
fn every_function_with_a_null_instance_is_refused_and_touches_no_other_instance() {
    let api = library();
    let mut i = Instance::new(&api);
    drive(&i, At::Stepping);
    let mut state: C = std::ptr::null_mut();
    // SAFETY: a live instance and slot.
    ok(unsafe { (api.get_state)(i.c, &mut state) }, "save");
    let before = read_all(&i).unwrap();
    let live = i.c;
    let mut n = 0;
    for f in Function::all() {
        i.c = std::ptr::null_mut();
        let status = call(&mut i, f, state);
        i.c = live;
        if f == Function::FreeInstance {
            i.freed = false; // fmi2FreeInstance(NULL) is a no-op
        } else {
            assert_eq!(status, ERROR, "{f:?} with a NULL instance");
        }
        n += 1;
    }
    assert!(i.log.lock().unwrap().is_empty(), "a NULL instance logged");
    assert_eq!(read_all(&i).unwrap(), before);
    // and the instance is still stepping
    // SAFETY: a live instance.
    ok(
        unsafe { (api.do_step)(i.c, PRE_STEPS as f64 * H, H, 1) },
        "step",
    );
    // SAFETY: a live state, freed once.
    ok(unsafe { (api.free_state)(i.c, &mut state) }, "free");
    // the table names every exported function that takes an instance
    // SAFETY: railride's library, only symbols looked up.
    let lib = unsafe { libloading::Library::new(cdylib()) }.unwrap();
    for f in Function::all() {
        // SAFETY: only the address is taken.
        let sym = unsafe { lib.get::<*const c_void>(f.c_name().as_bytes()) };
        assert!(sym.is_ok(), "{} is not exported", f.c_name());
    }
    drop(lib);
    assert_eq!(
        n + 3,
        44,
        "with fmi2Instantiate, fmi2GetVersion and fmi2GetTypesPlatform"
    );
    println!("NULL instance: {n} functions refused");
    common::figures::check_readme("functions refused with a NULL instance", n as u64);
    drop(i);
}

/// fmi2Instantiate with bad arguments: NULL and a log line where a logger exists; odd
/// resource locations are not needed by this FMU and give the ordinary instance.
#[test]
fn instantiate_refuses_bad_arguments_and_ignores_odd_resource_locations() {
    let api = library();
    let guid = CString::new(railride::fmi::variables::guid()).unwrap();
    let log: Box<Log> = Box::new(std::sync::Mutex::new(Vec::new()));
    // SAFETY: see tests/common/abi.rs on the logger.
    let logger: Logger = unsafe { std::mem::transmute::<SixArgs, Logger>(record) };
    let callbacks = Callbacks {
        logger: Some(logger),
        allocate: std::ptr::null_mut(),
        free: std::ptr::null_mut(),
        step_finished: std::ptr::null_mut(),
        env: &*log as *const Log as *mut c_void,
    };
    let silent = Callbacks {
        logger: None,
        ..callbacks
    };
    let wrong = c"{00000000-0000-0000-0000-000000000000}";
    let g = guid.as_ptr();
    let null = std::ptr::null::<c_char>();
    /// (what, instanceName, fmuType, GUID, callbacks, expected log line)
    type Row<'a> = (
        &'a str,
        *const c_char,
        c_int,
        *const c_char,
        *const Callbacks,
        Option<&'a str>,
    );
    let rows: Vec<Row> = vec![
        (
            "NULL name",
            null,
            1,
            g,
            &callbacks,
            Some("instanceName is NULL"),
        ),
        (
            "NULL GUID",
            c"x".as_ptr(),
            1,
            null,
            &callbacks,
            Some("GUID (null) does not match"),
        ),
        (
            "wrong GUID",
            c"x".as_ptr(),
            1,
            wrong.as_ptr(),
            &callbacks,
            Some("does not match this FMU's"),
        ),
        (
            "empty GUID",
            c"x".as_ptr(),
            1,
            c"".as_ptr(),
            &callbacks,
            Some("does not match"),
        ),
        (
            "fmuType 2",
            c"x".as_ptr(),
            2,
            g,
            &callbacks,
            Some(
                "fmuType 2 is not supported: railride offers fmi2ModelExchange = 0 and fmi2CoSimulation = 1",
            ),
        ),
        (
            "fmuType -1",
            c"x".as_ptr(),
            -1,
            g,
            &callbacks,
            Some("fmuType -1 is not supported"),
        ),
        (
            "NULL callbacks",
            c"x".as_ptr(),
            1,
            g,
            std::ptr::null(),
            None,
        ),
        ("NULL logger", c"x".as_ptr(), 1, g, &silent, None),
    ];
    for (what, name, kind, id, cb, expect) in &rows {
        let from = log.lock().unwrap().len();
        // SAFETY: NULL or valid strings and callbacks.
        let c = unsafe { (api.instantiate)(*name, *kind, *id, c"".as_ptr(), *cb, 0, 0) };
        assert!(c.is_null(), "{what} was accepted");
        let lines = log.lock().unwrap()[from..].to_vec();
        match expect {
            Some(e) => assert!(
                lines.len() == 1
                    && lines[0].0 == ERROR
                    && lines[0].1 == "logStatusError"
                    && lines[0].2.contains(e),
                "{what}: {lines:?}"
            ),
            None => assert!(lines.is_empty()),
        }
    }
    log.lock().unwrap().clear();
    // odd resource locations: accepted, and the instance runs like any other
    let long = CString::new(format!("file:///{}", "a/".repeat(50_000))).unwrap();
    let odd: Vec<*const c_char> = vec![
        null,
        c"".as_ptr(),
        c"http://example.com/resources".as_ptr(),
        c"file://".as_ptr(),
        c"not a uri at all \u{e9}".as_ptr(),
        c"\xff\xfe".as_ptr(),
        long.as_ptr(),
    ];
    let reference = {
        let i = Instance::new(&api);
        drive(&i, At::Stepping);
        continuation(&i, At::Stepping)
    };
    for location in &odd {
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe { (api.instantiate)(c"odd".as_ptr(), 1, g, *location, &callbacks, 0, 0) };
        assert!(!c.is_null());
        let mut i = Instance::new(&api);
        // SAFETY: swap in the new instance (the old one is freed here).
        unsafe { (api.free_instance)(i.c) };
        i.c = c;
        drive(&i, At::Stepping);
        assert_eq!(continuation(&i, At::Stepping), reference);
    }
    assert!(
        log.lock().unwrap().iter().all(|(s, _, _)| *s < ERROR),
        "an odd resource location was refused"
    );
    println!(
        "fmi2Instantiate: {} bad arguments refused, {} odd resource locations accepted",
        rows.len(),
        odd.len()
    );
}
