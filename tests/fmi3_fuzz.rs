//! The call-sequence fuzzer for the FMI 3.0 C ABI, as `tests/abi_fuzz.rs` is for FMI
//! 2.0: random sequences of calls (values of every variable, good and bad, steps good and
//! at the wrong time, initialization, termination, reset, saved and serialized states,
//! derivatives, what railride does not offer; half the sequences on Model Exchange
//! instances, with event iteration, time forward, state vectors good and bad, state
//! derivatives and completed steps) on one instance. Every status is predicted
//! from the one legality table (`LEGAL`, `UNSUPPORTED`) and the variable table, and every
//! value read is compared bit for bit with a straight-line reference instance that gets
//! only the calls predicted to succeed (a refused call must change nothing).
//! `RAILRIDE_FUZZ_CASES` sets the number of sequences (default 400).
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod common;

use common::abi3::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};
use railride::coach::N_CONTINUOUS_STATES as NX;
use railride::fmi::variables::{
    Binding, Causality, VarType, Variability, Variable, table_with_time,
};
use railride::fmi3::machine::{Function, Interface, State, UNSUPPORTED};
use std::ffi::c_int;

const DEFAULT_SEQUENCES: usize = 400;

#[derive(Debug, Clone)]
enum Op {
    SetFloat64 { pick: u16, value: u8 },
    GetFloat64 { pick: u16 },
    SetSource(i64),
    SetSeed(i32),
    Step { h: u8, wrong_time: bool },
    Enter,
    Exit,
    Terminate,
    Reset,
    Save,
    Restore,
    SerializedRestore,
    Derivatives,
    Unsupported(u8),
    // Model Exchange (also tried on Co-Simulation instances, which refuse them)
    EnterEventMode,
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    SetTime { dt: u8 },
    SetStates { scale: u8, bad: u8 },
    StateDerivatives,
    CompletedIntegratorStep,
}

fn ops() -> impl Strategy<Value = Op> {
    prop_oneof![
        6 => (any::<u16>(), any::<u8>()).prop_map(|(pick, value)| Op::SetFloat64 { pick, value }),
        4 => any::<u16>().prop_map(|pick| Op::GetFloat64 { pick }),
        1 => (-1i64..6).prop_map(Op::SetSource),
        1 => (-2i32..4).prop_map(Op::SetSeed),
        8 => (0u8..3, prop::bool::weighted(0.1)).prop_map(|(h, wrong_time)| Op::Step { h, wrong_time }),
        1 => Just(Op::Enter),
        1 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        2 => Just(Op::Save),
        2 => Just(Op::Restore),
        1 => Just(Op::SerializedRestore),
        2 => Just(Op::Derivatives),
        1 => any::<u8>().prop_map(Op::Unsupported),
        2 => Just(Op::EnterEventMode),
        2 => Just(Op::UpdateDiscreteStates),
        2 => Just(Op::EnterContinuousTimeMode),
        4 => (0u8..4).prop_map(|dt| Op::SetTime { dt }),
        4 => (any::<u8>(), 0u8..8).prop_map(|(scale, bad)| Op::SetStates { scale, bad }),
        4 => Just(Op::StateDerivatives),
        3 => Just(Op::CompletedIntegratorStep),
    ]
}

/// The value a pick stands for, and whether a setter must accept it: vehicle parameters
/// get only their start value or a refused one (a random vehicle could be refused as a
/// whole at initialization, which the prediction does not model).
fn value(var: &Variable, pick: u8) -> (f64, bool) {
    let start = var.start.unwrap_or(0.0);
    let range = var.range.clone();
    let vehicle = matches!(
        var.binding,
        Binding::Parameter(railride::coach::Parameter::Vehicle(_))
    );
    let candidate = match pick % 8 {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => -1e30,
        3 if !vehicle => start * 0.9 + 1e-4,
        4 if !vehicle => start * 1.1,
        _ => start,
    };
    let valid = range.is_some_and(|r| railride::Error::check(&var.name, candidate, r).is_ok());
    (candidate, valid)
}

struct Run<'a> {
    api: &'a Api3,
    interface: Interface,
    vars: Vec<Variable>,
    test: Instance3<'a>,
    reference: Instance3<'a>,
    machine: State,
    /// The reference's machine (never Error).
    reference_machine: State,
    t: f64,
    saved: Option<(I, I, State, f64)>,
}

impl<'a> Run<'a> {
    fn new(api: &'a Api3, interface: Interface) -> Self {
        Self {
            api,
            interface,
            vars: table_with_time(),
            test: Instance3::of(api, interface),
            reference: Instance3::of(api, interface),
            machine: State::Instantiated,
            reference_machine: State::Instantiated,
            t: 0.0,
            saved: None,
        }
    }

    fn before_init(&self) -> bool {
        matches!(
            self.machine,
            State::Instantiated | State::InitializationMode
        )
    }

    /// Runs `call` on the test instance, checks the status against the prediction
    /// (legal in the state and `valid`), and on success also on the reference.
    fn check(&mut self, f: Function, valid: bool, call: impl Fn(&Api3, I) -> c_int) -> bool {
        let legal = f.allowed_in(self.interface, self.machine);
        let logged = self.test.log.lock().unwrap().len();
        let status = call(self.api, self.test.c);
        let ok = legal && valid;
        assert_eq!(
            status == OK,
            ok,
            "{f:?} in {:?} (valid {valid}): status {status}, log {:?}",
            self.machine,
            &self.test.messages()[logged..]
        );
        if ok {
            assert_eq!(
                call(self.api, self.reference.c),
                OK,
                "{f:?} on the reference"
            );
        } else {
            assert_eq!(status, ERROR);
            let log = self.test.log.lock().unwrap();
            let (st, cat, _) = log.last().expect("a refusal is logged");
            assert!(*st == ERROR && cat == "logStatusError");
            drop(log);
            self.machine = State::Error;
        }
        ok
    }

    fn apply(&mut self, op: &Op) {
        let n = self.vars.len();
        match op {
            Op::SetFloat64 { pick, value: v } => {
                let var = self.vars[*pick as usize % n].clone();
                let (x, mut valid) = value(&var, *v);
                valid &= var.var_type == VarType::Real
                    && matches!(var.causality, Causality::Parameter | Causality::Input)
                    && (var.variability != Variability::Fixed || self.before_init())
                    // in continuous-time mode only inputs
                    && (self.machine != State::ContinuousTimeMode
                        || var.causality == Causality::Input);
                let vr = var.vr;
                self.check(Function::SetFloat64, valid, |a, c| unsafe {
                    (a.set_float64)(c, &vr, 1, &x, 1)
                });
            }
            Op::GetFloat64 { pick } => {
                let var = &self.vars[*pick as usize % n];
                let (vr, real) = (var.vr, var.var_type == VarType::Real);
                let (mut x, mut y) = (f64::NAN, f64::NAN);
                let legal = Function::GetFloat64.allowed_in(self.interface, self.machine);
                let status = unsafe { (self.api.get_float64)(self.test.c, &vr, 1, &mut x, 1) };
                assert_eq!(
                    status == OK,
                    legal && real,
                    "GetFloat64({vr}) in {:?}",
                    self.machine
                );
                if status != OK {
                    self.machine = State::Error;
                } else if Function::GetFloat64.allowed_in(self.interface, self.reference_machine) {
                    assert_eq!(
                        unsafe { (self.api.get_float64)(self.reference.c, &vr, 1, &mut y, 1) },
                        OK
                    );
                    assert_eq!(
                        x.to_bits(),
                        y.to_bits(),
                        "value of {vr} differs from the straight line"
                    );
                }
            }
            Op::SetSource(v) => {
                let valid = self.before_init() && (1..=4).contains(v);
                let vr = 58;
                self.check(Function::SetInt64, valid, |a, c| unsafe {
                    (a.set_int64)(c, &vr, 1, v, 1)
                });
            }
            Op::SetSeed(v) => {
                let valid = self.before_init() && *v >= 0;
                let vr = 63;
                self.check(Function::SetInt32, valid, |a, c| unsafe {
                    (a.set_int32)(c, &vr, 1, v, 1)
                });
            }
            Op::Step { h, wrong_time } => {
                let h = [1e-3, 2.5e-3, 1e-2][*h as usize];
                let t = if *wrong_time { self.t + 0.5 } else { self.t };
                if self.check(Function::DoStep, !wrong_time, |a, c| {
                    let (mut e, mut s, mut r, mut l) = (false, false, false, 0.0);
                    unsafe { (a.do_step)(c, t, h, true, &mut e, &mut s, &mut r, &mut l) }
                }) {
                    self.t += h;
                }
            }
            Op::Enter => {
                if self.check(Function::EnterInitializationMode, true, |a, c| unsafe {
                    (a.enter)(c, false, 0.0, 0.0, false, 0.0)
                }) {
                    self.machine = State::InitializationMode;
                    self.reference_machine = self.machine;
                }
            }
            Op::Exit => {
                if self.check(Function::ExitInitializationMode, true, |a, c| unsafe {
                    (a.exit)(c)
                }) {
                    self.machine = match self.interface {
                        Interface::CoSimulation => State::StepMode,
                        Interface::ModelExchange => State::EventMode,
                    };
                    self.reference_machine = self.machine;
                }
            }
            Op::Terminate => {
                if self.check(Function::Terminate, true, |a, c| unsafe {
                    (a.terminate)(c)
                }) {
                    self.machine = State::Terminated;
                    self.reference_machine = self.machine;
                }
            }
            Op::Reset => {
                if self.check(Function::Reset, true, |a, c| unsafe { (a.reset)(c) }) {
                    self.machine = State::Instantiated;
                    self.reference_machine = self.machine;
                    self.t = 0.0;
                }
            }
            Op::Save => {
                let mut slots: [I; 2] = [std::ptr::null_mut(); 2];
                if let Some((p, q, ..)) = self.saved {
                    slots = [p, q];
                }
                let (mut p, mut q) = (slots[0], slots[1]);
                let legal = Function::GetFMUState.allowed_in(self.interface, self.machine);
                let status = unsafe { (self.api.get_state)(self.test.c, &mut p) };
                assert_eq!(status == OK, legal, "GetFMUState in {:?}", self.machine);
                if legal {
                    assert_eq!(
                        unsafe { (self.api.get_state)(self.reference.c, &mut q) },
                        OK
                    );
                    self.saved = Some((p, q, self.machine, self.t));
                } else {
                    self.machine = State::Error;
                }
            }
            Op::Restore | Op::SerializedRestore => {
                let Some((p, q, machine, t)) = self.saved else {
                    return;
                };
                let mut p = p;
                if matches!(op, Op::SerializedRestore)
                    && Function::SerializeFMUState.allowed_in(self.interface, self.machine)
                {
                    // through the bytes: a deserialized copy restores as the original
                    let mut size = 0;
                    unsafe {
                        assert_eq!((self.api.state_size)(self.test.c, p, &mut size), OK);
                        let mut bytes = vec![0u8; size];
                        assert_eq!(
                            (self.api.serialize)(self.test.c, p, bytes.as_mut_ptr(), size),
                            OK
                        );
                        assert_eq!(
                            (self.api.deserialize)(self.test.c, bytes.as_ptr(), size, &mut p),
                            OK
                        );
                    }
                }
                let tested = self.test.c;
                if self.check(Function::SetFMUState, true, |a, c| unsafe {
                    (a.set_state)(c, if c == tested { p } else { q })
                }) {
                    self.machine = machine;
                    self.reference_machine = machine;
                    self.t = t;
                }
            }
            Op::Derivatives => {
                let (acc, eta) = (32u32, 24u32);
                let mut y = [0.0f64; 2];
                let results: Vec<(f64, f64)> = [
                    Function::GetDirectionalDerivative,
                    Function::GetAdjointDerivative,
                    Function::GetOutputDerivatives,
                ]
                .into_iter()
                .filter_map(|f| {
                    let call = |a: &Api3, c: I, y: &mut f64| unsafe {
                        match f {
                            Function::GetDirectionalDerivative => {
                                (a.directional)(c, &acc, 1, &eta, 1, &1.0, 1, y, 1)
                            }
                            Function::GetAdjointDerivative => {
                                (a.adjoint)(c, &acc, 1, &eta, 1, &1.0, 1, y, 1)
                            }
                            _ => (a.get_output_derivatives)(c, &acc, 1, &1, y, 1),
                        }
                    };
                    let legal = f.allowed_in(self.interface, self.machine);
                    let status = call(self.api, self.test.c, &mut y[0]);
                    assert_eq!(status == OK, legal, "{f:?} in {:?}", self.machine);
                    if !legal {
                        self.machine = State::Error;
                        return None;
                    }
                    (f.allowed_in(self.interface, self.reference_machine)).then(|| {
                        assert_eq!(call(self.api, self.reference.c, &mut y[1]), OK);
                        (y[0], y[1])
                    })
                })
                .collect();
                for (x, r) in results {
                    assert_eq!(
                        x.to_bits(),
                        r.to_bits(),
                        "derivative differs from the straight line"
                    );
                }
            }
            Op::EnterEventMode => {
                if self.check(Function::EnterEventMode, true, |a, c| unsafe {
                    (a.enter_event_mode)(c)
                }) {
                    self.machine = State::EventMode;
                    self.reference_machine = self.machine;
                }
            }
            Op::EnterContinuousTimeMode => {
                if self.check(Function::EnterContinuousTimeMode, true, |a, c| unsafe {
                    (a.enter_continuous_time_mode)(c)
                }) {
                    self.machine = State::ContinuousTimeMode;
                    self.reference_machine = self.machine;
                }
            }
            Op::UpdateDiscreteStates => {
                let next = std::cell::Cell::new([f64::NAN; 2]);
                let tested = self.test.c;
                self.check(Function::UpdateDiscreteStates, true, |a, c| {
                    let mut f = [true; 5];
                    let mut t = f64::NAN;
                    let [f0, f1, f2, f3, f4] = &mut f;
                    let s = unsafe { (a.update_discrete_states)(c, f0, f1, f2, f3, f4, &mut t) };
                    let mut n = next.get();
                    n[usize::from(c != tested)] = t;
                    next.set(n);
                    s
                });
                let [x, r] = next.get();
                if !x.is_nan() {
                    assert_eq!(x.to_bits(), r.to_bits(), "next event time");
                }
            }
            Op::SetTime { dt } => {
                // forward only: a time before the last commit is refused (abi tests)
                let t = self.t + [0.0, 1e-3, 0.37, 5.2][*dt as usize];
                if self.check(Function::SetTime, true, |a, c| unsafe {
                    (a.set_time)(c, t)
                }) {
                    self.t = t;
                }
            }
            Op::SetStates { scale, bad } => {
                let x: Vec<f64> = (0..NX)
                    .map(|j| 1e-4 * f64::from(*scale) * ((j + 1) as f64).sin())
                    .collect();
                let mut x = x;
                let (n, valid) = match bad {
                    0 => (NX - 1, false),
                    1 => {
                        x[3] = f64::NAN;
                        (NX, false)
                    }
                    _ => (NX, true),
                };
                self.check(Function::SetContinuousStates, valid, |a, c| unsafe {
                    (a.set_continuous_states)(c, x.as_ptr(), n)
                });
            }
            Op::StateDerivatives => {
                // readable in Error too (for debugging), where the reference may not be
                let f = Function::GetContinuousStateDerivatives;
                let legal = f.allowed_in(self.interface, self.machine);
                let mut d = [[0.0f64; NX]; 2];
                let status =
                    unsafe { (self.api.get_derivatives)(self.test.c, d[0].as_mut_ptr(), NX) };
                assert_eq!(status == OK, legal, "{f:?} in {:?}", self.machine);
                if !legal {
                    self.machine = State::Error;
                } else if f.allowed_in(self.interface, self.reference_machine) {
                    let status = unsafe {
                        (self.api.get_derivatives)(self.reference.c, d[1].as_mut_ptr(), NX)
                    };
                    assert_eq!(status, OK, "{f:?} on the reference");
                    for (j, (x, r)) in d[0].iter().zip(&d[1]).enumerate() {
                        assert_eq!(
                            x.to_bits(),
                            r.to_bits(),
                            "derivative {j} differs from the straight line"
                        );
                    }
                }
            }
            Op::CompletedIntegratorStep => {
                self.check(Function::CompletedIntegratorStep, true, |a, c| {
                    let (mut e, mut t) = (false, true);
                    unsafe { (a.completed_integrator_step)(c, true, &mut e, &mut t) }
                });
            }
            Op::Unsupported(k) => {
                let (f, _) = UNSUPPORTED[*k as usize % UNSUPPORTED.len()];
                let mut i = Instance3 {
                    api: self.api,
                    c: self.test.c,
                    log: Box::default(),
                    freed: true,
                };
                let status = call3(&mut i, f, std::ptr::null_mut());
                assert_eq!(status, ERROR, "{f:?}");
                if self.machine != State::Fatal {
                    self.machine = State::Error;
                }
            }
        }
    }

    fn finish(mut self) {
        if let Some((mut p, mut q, ..)) = self.saved.take() {
            unsafe {
                assert_eq!((self.api.free_state)(self.test.c, &mut p), OK);
                assert_eq!((self.api.free_state)(self.reference.c, &mut q), OK);
            }
        }
    }
}

fn cases() -> usize {
    std::env::var("RAILRIDE_FUZZ_CASES")
        .ok()
        .and_then(|s| s.replace('_', "").parse().ok())
        .unwrap_or(DEFAULT_SEQUENCES)
}

#[test]
fn random_call_sequences_give_legal_statuses_and_the_straight_line_results() {
    let api = library3();
    let total = cases();
    let mut runner = TestRunner::new(Config {
        cases: total as u32,
        failure_persistence: None,
        max_shrink_iters: 1000,
        ..Config::default()
    });
    let prefix = |kind: u8| -> Vec<Op> {
        match kind {
            0 => vec![],
            1 => vec![Op::Enter],
            _ => vec![
                Op::Enter,
                Op::Exit,
                Op::Step {
                    h: 0,
                    wrong_time: false,
                },
            ],
        }
    };
    let calls = std::sync::atomic::AtomicUsize::new(0);
    let result = runner.run(
        &(0u8..3, any::<bool>(), prop::collection::vec(ops(), 1..40)),
        |(start, me, tail)| {
            let seq: Vec<Op> = prefix(start).into_iter().chain(tail).collect();
            calls.fetch_add(seq.len(), std::sync::atomic::Ordering::Relaxed);
            std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                // half the sequences on Model Exchange instances
                let interface = if me {
                    Interface::ModelExchange
                } else {
                    Interface::CoSimulation
                };
                let mut run = Run::new(&api, interface);
                for op in &seq {
                    run.apply(op);
                }
                run.finish();
            }))
            .map_err(|e| {
                TestCaseError::fail(
                    e.downcast_ref::<String>()
                        .cloned()
                        .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                        .unwrap_or_default(),
                )
            })
        },
    );
    if let Err(e) = result {
        panic!("{e}");
    }
    println!(
        "fmi3 fuzz: {total} sequences, {} calls, statuses and values as predicted",
        calls.into_inner()
    );
}
