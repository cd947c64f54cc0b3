//! Randomized call sequences through the C ABI (the packaged library, loaded with
//! libloading): legal and illegal calls with good and bad values, in any order.
//!
//! Every call's status is predicted independently of the FMU, from the one legality table
//! (`LEGAL`) and the ranges of the variable table, and must match; a rejection must come
//! with a `logStatusError` line. The results must equal a straight-line reference: a
//! second instance that sees only the accepted calls, rebuilt from a fresh instance by
//! replaying the history of a saved state at every `fmi2SetFMUstate` and started afresh
//! at every `fmi2Reset`, so it never sees a rejected call, a restore or a reset. Every
//! value read (all variables, output derivatives, directional derivatives, the time) is
//! compared bit for bit.
//!
//! Half the sequences run a Model Exchange instance (`fmuType` 0): the same calls where
//! they are legal there, and the Model Exchange ones: the event iteration, fmi2SetTime
//! forward and back (behind the last completed step or event it is refused),
//! fmi2SetContinuousStates with good vectors, NaN, infinities, a wrong `nx` or NULL,
//! the derivatives, states, nominals and event indicators, and completed integrator
//! steps, whose flags are compared like every other value read.
//!
//! Plain `cargo test` (the fast tier): 2,000 sequences on two threads. scripts/test.sh:
//! the 100,000 of the README's "Reliability" table (`RAILRIDE_FUZZ_CASES=100000`). Long
//! run: `RAILRIDE_FUZZ_CASES=500000 cargo test --release --test abi_fuzz -- --nocapture`.
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod common;

use common::abi::*;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};
use railride::coach::Parameter;
use railride::fmi::variables::{Binding, Causality, Variability, Variable, table};
use railride::fmi2::machine::{Function, Interface, State};
use std::ffi::{c_char, c_int};
use std::sync::atomic::{AtomicUsize, Ordering::Relaxed};

/// Sequences of plain `cargo test` (`RAILRIDE_FUZZ_CASES` overrides).
pub const FAST_SEQUENCES: usize = 2_000;
/// Sequences of the README's figure, which scripts/test.sh runs.
pub const DOCUMENTED_SEQUENCES: usize = 100_000;
const OK: c_int = 0;
const DISCARD: c_int = 2;
const SLOTS: usize = 2;

#[derive(Debug, Clone)]
enum Op {
    Setup {
        start: u8,
        stop: u8,
    },
    Enter,
    Exit,
    Terminate,
    Reset,
    /// (variable pick, value pick) pairs; picks past the table are unknown references.
    SetReal(Vec<(u16, u8)>),
    InputDerivative {
        pick: u16,
        order: u8,
        value: u8,
    },
    /// fmi2SetInteger: (variable pick, mostly an Integer or Enumeration one; value pick).
    SetInteger(u8, u8),
    DoStep {
        off: bool,
        h: u8,
    },
    GetReal,
    OutputDerivatives,
    Directional {
        bad: bool,
    },
    GetState(u8),
    SetState(u8),
    FreeState(u8),
    Serialize(u8),
    Deserialize {
        to: u8,
        damage: u8,
        at: u16,
    },
    Status {
        which: u8,
        kind: u8,
    },
    CancelStep,
    Logging(u8),
    NullArray(u8),
    NullInstance(u8),
    // Model Exchange
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    /// fmi2CompletedIntegratorStep; its two flags are read.
    Completed,
    /// fmi2SetTime at the pick's offset from the run's time (some behind the last
    /// commit, some not finite).
    SetTime(u8),
    /// fmi2SetContinuousStates: (kind, size); kind 0..4 good vectors, 4 NaN, 5 an
    /// infinity, 6 a wrong `nx`, 7 NULL.
    SetStates(u8, u8),
    /// fmi2GetContinuousStates (0), fmi2GetDerivatives (1),
    /// fmi2GetNominalsOfContinuousStates (2), fmi2GetEventIndicators with ni 0 (3) or 1
    /// (4), fmi2GetDerivatives with a wrong nx (5).
    GetVector(u8),
}

fn ops() -> impl Strategy<Value = Op> {
    prop_oneof![
        2 => (0u8..3, 0u8..5).prop_map(|(start, stop)| Op::Setup { start, stop }),
        4 => Just(Op::Enter),
        4 => Just(Op::Exit),
        1 => Just(Op::Terminate),
        2 => Just(Op::Reset),
        8 => prop::collection::vec((any::<u16>(), any::<u8>()), 1..4).prop_map(Op::SetReal),
        2 => (any::<u8>(), any::<u8>()).prop_map(|(p, v)| Op::SetInteger(p, v)),
        2 => (any::<u16>(), 0u8..6, any::<u8>())
            .prop_map(|(pick, order, value)| Op::InputDerivative { pick, order, value }),
        8 => (prop::bool::weighted(0.1), 0u8..12).prop_map(|(off, h)| Op::DoStep { off, h }),
        3 => Just(Op::GetReal),
        1 => Just(Op::OutputDerivatives),
        1 => prop::bool::weighted(0.2).prop_map(|bad| Op::Directional { bad }),
        2 => (0u8..SLOTS as u8).prop_map(Op::GetState),
        3 => (0u8..SLOTS as u8).prop_map(Op::SetState),
        1 => (0u8..SLOTS as u8).prop_map(Op::FreeState),
        1 => (0u8..SLOTS as u8).prop_map(Op::Serialize),
        1 => (0u8..SLOTS as u8, 0u8..5, any::<u16>())
            .prop_map(|(to, damage, at)| Op::Deserialize { to, damage, at }),
        1 => (0u8..5, 0u8..4).prop_map(|(which, kind)| Op::Status { which, kind }),
        1 => Just(Op::CancelStep),
        1 => (0u8..6).prop_map(Op::Logging),
        1 => (0u8..3).prop_map(Op::NullArray),
        1 => (0u8..6).prop_map(Op::NullInstance),
        3 => Just(Op::EnterEventMode),
        3 => Just(Op::NewDiscreteStates),
        3 => Just(Op::EnterContinuousTimeMode),
        5 => Just(Op::Completed),
        5 => (0u8..10).prop_map(Op::SetTime),
        6 => (0u8..8, any::<u8>()).prop_map(|(k, size)| Op::SetStates(k, size)),
        3 => (0u8..6).prop_map(Op::GetVector),
    ]
}

/// fmi2SetTime offsets from the run's time [s]: forward (one step, past a block end),
/// the same time, back (refused behind the last commit), not finite.
const DT: [f64; 10] = [
    1e-3,
    1e-3,
    2.5e-3,
    0.0,
    5.0,
    -1e-3,
    -0.5,
    f64::NAN,
    f64::INFINITY,
    1e-3,
];

/// The number of continuous states.
const NX: usize = railride::coach::N_CONTINUOUS_STATES;

/// The state vector of an fmi2SetContinuousStates op (kind < 4): small departures from
/// rest (the default coach's states at rest are zero) in units of the nominals, and
/// the distance a little ahead of the run's (never back: the rail behind the last commit
/// is gone, and a host's distance never goes back either).
fn states(t: &Tables, run: &Run, kind: u8, size: u8) -> Vec<f64> {
    let scale = [1e-3, -2e-3, 5e-4, 0.0][kind as usize % 4];
    let mut x: Vec<f64> = t
        .nominals
        .iter()
        .enumerate()
        .map(|(i, n)| n * scale * (1.0 + ((i + size as usize) % 7) as f64 / 7.0))
        .collect();
    x[NX - 4] = run.distance + 0.01 * (size % 5) as f64;
    // the block integrals stay non-negative, as a host's would
    for q in &mut x[NX - 3..] {
        *q = q.abs();
    }
    x
}

/// Step sizes: mostly the default (each new size costs a matrix exponential), and bad.
const H: [f64; 12] = [
    1e-3,
    1e-3,
    1e-3,
    1e-3,
    2e-3,
    0.0,
    -1e-3,
    f64::NAN,
    f64::INFINITY,
    20.0,
    1e-3,
    0.0125,
];

/// The value of a pick for `var`: mostly good ones (small changes of the start value, so
/// the vehicle stays valid as a whole), some non-finite or out of range.
fn value(var: Option<&Variable>, pick: u8) -> f64 {
    let start = var.and_then(|v| v.start).unwrap_or(0.0);
    let v = raw_value(var, pick, start);
    match var {
        // vehicle parameters are also checked as a whole at fmi2ExitInitializationMode
        // (which the bad-input test covers): only small changes of masses, stiffnesses
        // and dampings when valid on their own (lengths are tied to each other)
        Some(var)
            if matches!(var.binding, Binding::Parameter(Parameter::Vehicle(_)))
                && var.range.as_ref().is_some_and(|r| r.contains(v)) =>
        {
            if var.unit == "m" {
                start
            } else {
                start * [1.0, 1.01][pick as usize % 2]
            }
        }
        _ => v,
    }
}

fn raw_value(var: Option<&Variable>, pick: u8, start: f64) -> f64 {
    match pick % 24 {
        0 => f64::NAN,
        1 => f64::INFINITY,
        2 => f64::NEG_INFINITY,
        3 => -1.0 - start.abs(),
        4 => 1e9,
        k => {
            let f = [1.0, 1.02, 1.0][k as usize % 3];
            let k = k % 16;
            match var {
                Some(v) if v.causality == Causality::Input && start == 0.0 => {
                    1e-3 * (k as f64 - 9.0)
                }
                _ => start * f,
            }
        }
    }
}

/// Where a run is, apart from the Error state: the shadow of an instance that never saw a
/// rejected call, with the accepted calls that brought it there.
#[derive(Debug, Clone)]
struct Run {
    interface: Interface,
    machine: State,
    t: f64,
    start: f64,
    stop: Option<f64>,
    /// Model Exchange: the time of the last completed integrator step or event, which
    /// fmi2SetTime may not go behind, and the distance state last set.
    committed: f64,
    distance: f64,
    history: Vec<Op>,
}

impl Run {
    fn fresh(interface: Interface) -> Self {
        Run {
            interface,
            machine: State::Instantiated,
            t: 0.0,
            start: 0.0,
            stop: None,
            committed: 0.0,
            distance: 0.0,
            history: Vec::new(),
        }
    }
}

struct Tables {
    vars: Vec<Variable>,
    integers: Vec<u32>,
    settable: Vec<u32>,
    all: Vec<u32>,
    outputs: Vec<u32>,
    inputs: Vec<u32>,
    nominals: Vec<f64>,
}

impl Tables {
    fn new() -> Self {
        let vars = table();
        let all = vars
            .iter()
            .filter(|v| v.var_type == railride::fmi::variables::VarType::Real)
            .map(|v| v.vr)
            .collect();
        let of = |c| {
            vars.iter()
                .filter(|v| v.causality == c)
                .map(|v| v.vr)
                .collect()
        };
        Tables {
            integers: vars
                .iter()
                .filter(|v| v.var_type != railride::fmi::variables::VarType::Real)
                .map(|v| v.vr)
                .collect(),
            settable: vars
                .iter()
                .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
                .map(|v| v.vr)
                .collect(),
            outputs: of(Causality::Output),
            inputs: of(Causality::Input),
            nominals: {
                let mut n = vec![0.0; NX];
                railride::coach::Coach::new_continuous()
                    .nominals(&mut n)
                    .unwrap();
                n
            },
            all,
            vars,
        }
    }

    /// A value reference: mostly a parameter or input, some any variable, few unknown.
    fn vr(&self, pick: u16) -> u32 {
        let n = self.vars.len();
        let k = pick as usize / 20;
        match pick % 20 {
            0..14 => self.settable[k % self.settable.len()],
            14..19 => (k % n) as u32,
            _ => [n as u32, n as u32 + 1000, u32::MAX][k % 3],
        }
    }

    /// fmi2SetInteger's reference and value: mostly an Integer variable, a good value.
    fn integer(&self, pick: u8, value: u8) -> (u32, c_int) {
        let vr = match pick % 8 {
            0 => 0,
            1 => self.vars.len() as u32,
            _ if self.integers.is_empty() => 0,
            k => self.integers[k as usize % self.integers.len()],
        };
        let v = [1, 2, 3, 4, 1, 0, 5, -1, 7, 12345][value as usize % 10];
        (vr, v)
    }

    fn var(&self, vr: u32) -> Option<&Variable> {
        self.vars.get(vr as usize)
    }

    /// Whether fmi2SetReal(vrs, values) is valid in `machine` (independently of the FMU:
    /// the causality, variability and range of each variable, and no duplicates).
    /// In Model Exchange's continuous-time mode only inputs may be set.
    fn set_real_valid(&self, machine: State, vrs: &[u32], values: &[f64]) -> bool {
        let before_init = matches!(machine, State::Instantiated | State::InitializationMode);
        vrs.iter().enumerate().all(|(i, vr)| {
            !vrs[..i].contains(vr)
                && self.var(*vr).is_some_and(|v| {
                    v.var_type == railride::fmi::variables::VarType::Real
                        && matches!(v.causality, Causality::Parameter | Causality::Input)
                        && (machine != State::ContinuousTimeMode || v.causality == Causality::Input)
                        && (before_init || v.variability != Variability::Fixed)
                        && v.range.as_ref().is_some_and(|r| r.contains(values[i]))
                })
        })
    }
}

struct Harness<'a> {
    api: &'a Api,
    t: &'a Tables,
    fuzz: Instance<'a>,
    reference: Instance<'a>,
    run: Run,
    error: bool,
    errors_logged: bool,
    slots: [(C, Option<Run>); SLOTS],
    buffer: Option<(Vec<c_char>, Run)>,
    calls: usize,
    rejected: usize,
    /// Accepted calls of the Model Exchange functions (so that the test shows they ran).
    me_accepted: usize,
}

type Reads = Vec<u64>;

/// Runs `op` on `c` as the run `run` describes it; the status and every value read.
/// Only for the calls the reference replays (no FMU-state handles).
fn exec(api: &Api, t: &Tables, c: C, run: &Run, op: &Op) -> (c_int, Reads) {
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Reads>();
    // SAFETY: every pointer is valid for the lengths given.
    unsafe {
        match op {
            Op::Setup { start, stop } => {
                let s = [0.0, 0.5, f64::NAN][*start as usize];
                let (defined, e) = match stop {
                    0 => (0, 0.0),
                    1 => (1, s + 0.005),
                    2 => (1, s + 10.0),
                    3 => (1, s - 1.0),
                    _ => (1, f64::NAN),
                };
                ((api.setup_experiment)(c, 0, 0.0, s, defined, e), vec![])
            }
            Op::Enter => ((api.enter)(c), vec![]),
            Op::Exit => ((api.exit)(c), vec![]),
            Op::Terminate => ((api.terminate)(c), vec![]),
            Op::SetReal(picks) => {
                let vrs: Vec<u32> = picks.iter().map(|(p, _)| t.vr(*p)).collect();
                let vals: Vec<f64> = picks
                    .iter()
                    .zip(&vrs)
                    .map(|((_, v), vr)| value(t.var(*vr), *v))
                    .collect();
                let st = (api.set_real)(c, vrs.as_ptr(), vrs.len(), vals.as_ptr());
                (st, vec![])
            }
            Op::InputDerivative {
                pick,
                order,
                value: v,
            } => {
                let vr = t.vr(*pick);
                let order = [1, 1, 1, 2, 0, -1][*order as usize] as c_int;
                let d = value(None, *v) + 0.01;
                let st = (api.set_input_derivatives)(c, &vr, 1, &order, &d);
                (st, vec![])
            }
            Op::SetInteger(p, v) => {
                let (vr, v) = t.integer(*p, *v);
                ((api.set_integer)(c, &vr, 1, &v), vec![])
            }
            Op::DoStep { off, h } => {
                let at = if *off { run.t + 0.25 } else { run.t };
                ((api.do_step)(c, at, H[*h as usize], 1), vec![])
            }
            Op::GetReal => {
                let mut v = vec![0.0; t.all.len()];
                let st = (api.get_real)(c, t.all.as_ptr(), t.all.len(), v.as_mut_ptr());
                (st, bits(&v))
            }
            Op::OutputDerivatives => {
                let n = t.outputs.len();
                let (orders, mut v) = (vec![1 as c_int; n], vec![0.0; n]);
                let st = (api.get_output_derivatives)(
                    c,
                    t.outputs.as_ptr(),
                    n,
                    orders.as_ptr(),
                    v.as_mut_ptr(),
                );
                (st, bits(&v))
            }
            Op::Directional { bad } => {
                let mut known = t.inputs.clone();
                if *bad {
                    known.push(t.outputs[0]);
                }
                let seeds: Vec<f64> = (0..known.len()).map(|k| 1.0 + k as f64).collect();
                let mut v = vec![0.0; t.outputs.len()];
                let st = (api.directional)(
                    c,
                    t.outputs.as_ptr(),
                    t.outputs.len(),
                    known.as_ptr(),
                    known.len(),
                    seeds.as_ptr(),
                    v.as_mut_ptr(),
                );
                (st, bits(&v))
            }
            Op::Status { which, kind } => {
                let k = *kind as c_int;
                let (mut s, mut r, mut p) = (0 as c_int, 0.0f64, std::ptr::null::<c_char>());
                match which {
                    0 => ((api.get_status)(c, k, &mut s), vec![s as u64]),
                    1 => ((api.get_real_status)(c, k, &mut r), vec![r.to_bits()]),
                    2 => ((api.get_integer_status)(c, k, &mut s), vec![]),
                    3 => ((api.get_boolean_status)(c, k, &mut s), vec![s as u64]),
                    _ => ((api.get_string_status)(c, k, &mut p), vec![]),
                }
            }
            Op::CancelStep => ((api.cancel_step)(c), vec![]),
            Op::NullArray(k) => {
                let vr = [t.inputs[0], t.inputs[1]];
                let mut v = [0.0; 2];
                let st = match k {
                    0 => (api.set_real)(c, vr.as_ptr(), 2, std::ptr::null()),
                    1 => (api.get_real)(c, std::ptr::null(), 2, v.as_mut_ptr()),
                    _ => (api.get_real)(c, vr.as_ptr(), 2, std::ptr::null_mut()),
                };
                (st, vec![])
            }
            Op::EnterEventMode => ((api.enter_event_mode)(c), vec![]),
            Op::EnterContinuousTimeMode => ((api.enter_continuous_time_mode)(c), vec![]),
            Op::NewDiscreteStates => {
                let mut info = EventInfo::default();
                let st = (api.new_discrete_states)(c, &mut info);
                let reads = vec![
                    info.new_discrete_states_needed as u64,
                    info.terminate_simulation as u64,
                    info.nominals_changed as u64,
                    info.values_changed as u64,
                    info.next_event_time_defined as u64,
                    info.next_event_time.to_bits(),
                ];
                (st, reads)
            }
            Op::Completed => {
                let (mut enter, mut terminate) = (7 as c_int, 7 as c_int);
                let st = (api.completed_integrator_step)(c, 1, &mut enter, &mut terminate);
                (st, vec![enter as u64, terminate as u64])
            }
            Op::SetTime(k) => ((api.set_time)(c, run.t + DT[*k as usize]), vec![]),
            Op::SetStates(kind, size) => {
                let mut x = states(t, run, *kind, *size);
                let st = match kind {
                    0..4 => (api.set_continuous_states)(c, x.as_ptr(), NX),
                    4 | 5 => {
                        x[*size as usize % NX] = [f64::NAN, f64::NEG_INFINITY][*kind as usize - 4];
                        (api.set_continuous_states)(c, x.as_ptr(), NX)
                    }
                    6 => (api.set_continuous_states)(c, x.as_ptr(), NX - 1),
                    _ => (api.set_continuous_states)(c, std::ptr::null(), NX),
                };
                (st, vec![])
            }
            Op::GetVector(k) => {
                let mut v = vec![0.0; NX + 1];
                let st = match k {
                    0 => (api.get_continuous_states)(c, v.as_mut_ptr(), NX),
                    1 => (api.get_derivatives)(c, v.as_mut_ptr(), NX),
                    2 => (api.get_nominals)(c, v.as_mut_ptr(), NX),
                    3 => (api.get_event_indicators)(c, v.as_mut_ptr(), 0),
                    4 => (api.get_event_indicators)(c, v.as_mut_ptr(), 1),
                    _ => (api.get_derivatives)(c, v.as_mut_ptr(), NX + 1),
                };
                (st, bits(&v))
            }
            other => unreachable!("{other:?} is not replayed"),
        }
    }
}

/// The function an op calls, and whether its arguments are valid (when it is legal).
fn predict(t: &Tables, run: &Run, machine: State, op: &Op) -> (Function, bool) {
    match op {
        Op::Setup { start, stop } => {
            let ok = *start < 2 && *stop < 3;
            (Function::SetupExperiment, ok)
        }
        Op::Enter => (Function::EnterInitializationMode, true),
        Op::Exit => (Function::ExitInitializationMode, true),
        Op::Terminate => (Function::Terminate, true),
        Op::Reset => (Function::Reset, true),
        Op::SetReal(picks) => {
            let vrs: Vec<u32> = picks.iter().map(|(p, _)| t.vr(*p)).collect();
            let vals: Vec<f64> = picks
                .iter()
                .zip(&vrs)
                .map(|((_, v), vr)| value(t.var(*vr), *v))
                .collect();
            (Function::SetReal, t.set_real_valid(machine, &vrs, &vals))
        }
        Op::InputDerivative {
            pick,
            order,
            value: v,
        } => {
            let vr = t.vr(*pick);
            let input = t.var(vr).is_some_and(|v| v.causality == Causality::Input);
            let ok = input && *order < 3 && (value(None, *v) + 0.01).is_finite();
            (Function::SetRealInputDerivatives, ok)
        }
        Op::SetInteger(p, v) => {
            let (vr, v) = t.integer(*p, *v);
            let before_init = matches!(machine, State::Instantiated | State::InitializationMode);
            let ok = t.var(vr).is_some_and(|var| {
                var.var_type != railride::fmi::variables::VarType::Real
                    && (before_init || var.variability != Variability::Fixed)
                    && var.range.as_ref().is_some_and(|r| r.contains(f64::from(v)))
            });
            (Function::SetInteger, ok)
        }
        Op::DoStep { off, h } => {
            let h = H[*h as usize];
            let within_stop = run
                .stop
                // as the FMU compares: a NaN step does not pass the stop time (it is
                // refused as a step size)
                .is_none_or(|stop| {
                    (run.t + h).partial_cmp(&(stop + 1e-9 * stop.abs().max(1.0)))
                        != Some(std::cmp::Ordering::Greater)
                });
            let ok = !off && h > 0.0 && h <= 10.0 && within_stop;
            (Function::DoStep, ok)
        }
        Op::GetReal => (Function::GetReal, true),
        Op::OutputDerivatives => (Function::GetRealOutputDerivatives, true),
        Op::Directional { bad } => (Function::GetDirectionalDerivative, !bad),
        Op::GetState(_) => (Function::GetFMUstate, true),
        Op::SetState(_) | Op::FreeState(_) | Op::Serialize(_) | Op::Deserialize { .. } => {
            unreachable!("handled with the slots")
        }
        Op::Status { which, kind } => {
            let f = [
                Function::GetStatus,
                Function::GetRealStatus,
                Function::GetIntegerStatus,
                Function::GetBooleanStatus,
                Function::GetStringStatus,
            ][*which as usize];
            let ok = match which {
                0 => *kind == 0,
                1 => *kind == 2,
                2 => false,
                3 => *kind == 3,
                _ => *kind == 1,
            };
            (f, ok)
        }
        Op::CancelStep => (Function::CancelStep, true),
        Op::Logging(k) => (Function::SetDebugLogging, *k != 5),
        Op::NullArray(_) => {
            let f = [Function::SetReal, Function::GetReal, Function::GetReal];
            let k = match op {
                Op::NullArray(k) => *k as usize,
                _ => 0,
            };
            (f[k], false)
        }
        Op::NullInstance(_) => unreachable!("no instance"),
        Op::EnterEventMode => (Function::EnterEventMode, true),
        Op::NewDiscreteStates => (Function::NewDiscreteStates, true),
        Op::EnterContinuousTimeMode => (Function::EnterContinuousTimeMode, true),
        Op::Completed => (Function::CompletedIntegratorStep, true),
        Op::SetTime(k) => {
            let to = run.t + DT[*k as usize];
            // as the coach compares: behind the commit by more than rounding is refused
            let behind =
                to < run.committed && run.committed - to > 1e-12 * run.committed.abs().max(1.0);
            (Function::SetTime, to.is_finite() && !behind)
        }
        Op::SetStates(kind, _) => (Function::SetContinuousStates, *kind < 4),
        Op::GetVector(k) => {
            let f = [
                Function::GetContinuousStates,
                Function::GetDerivatives,
                Function::GetNominalsOfContinuousStates,
                Function::GetEventIndicators,
                Function::GetEventIndicators,
                Function::GetDerivatives,
            ][*k as usize];
            (f, *k < 4)
        }
    }
}

impl<'a> Harness<'a> {
    fn new(api: &'a Api, t: &'a Tables, interface: Interface) -> Self {
        Harness {
            api,
            t,
            fuzz: Instance::of(api, interface),
            reference: Instance::of(api, interface),
            run: Run::fresh(interface),
            error: false,
            errors_logged: true,
            slots: [(std::ptr::null_mut(), None), (std::ptr::null_mut(), None)],
            buffer: None,
            calls: 0,
            rejected: 0,
            me_accepted: 0,
        }
    }

    fn machine(&self) -> State {
        if self.error {
            State::Error
        } else {
            self.run.machine
        }
    }

    /// Checks one call of `f` on the fuzzed instance: the status against the prediction
    /// and the log line of a rejection; enters the Error state on a rejection.
    fn check(&mut self, f: Function, valid: bool, status: c_int, log_from: usize) -> bool {
        self.calls += 1;
        let machine = self.machine();
        let legal = f.allowed_in(self.run.interface, machine);
        let expected = if !legal || !valid {
            ERROR
        } else if f == Function::GetStringStatus {
            DISCARD
        } else {
            OK
        };
        let log = self.fuzz.log.lock().unwrap()[log_from..].to_vec();
        assert_eq!(
            status, expected,
            "{f:?} in {machine:?} (valid arguments: {valid}), log {log:?}"
        );
        let errors: Vec<_> = log.iter().filter(|(s, _, _)| *s >= ERROR).collect();
        if status == ERROR {
            self.rejected += 1;
            self.error = true;
            if self.errors_logged {
                assert!(
                    errors.len() == 1 && errors[0].1 == "logStatusError" && !errors[0].2.is_empty(),
                    "{f:?} in {machine:?}: rejected without one error line: {log:?}"
                );
                let illegal = format!("{} is not allowed in state {machine:?}", f.c_name());
                assert_eq!(!legal, errors[0].2 == illegal, "{f:?}: {log:?}");
            }
        } else {
            assert!(errors.is_empty(), "{f:?} accepted with error lines {log:?}");
            if !f.belongs_to(Interface::CoSimulation) {
                self.me_accepted += 1;
            }
        }
        status != ERROR
    }

    fn log_len(&self) -> usize {
        self.fuzz.log.lock().unwrap().len()
    }

    /// Replays an accepted op on the reference (when legal in its state); its reads.
    fn replay(&mut self, op: &Op) -> Option<Reads> {
        let (f, _) = predict(self.t, &self.run, self.run.machine, op);
        if !f.allowed_in(self.run.interface, self.run.machine) {
            return None;
        }
        let (st, reads) = exec(self.api, self.t, self.reference.c, &self.run, op);
        assert!(st == OK || st == DISCARD, "reference refused {op:?}: {st}");
        Some(reads)
    }

    fn advance(&mut self, op: &Op) {
        match op {
            Op::Setup { start, stop } => {
                let s = [0.0, 0.5][*start as usize];
                self.run.start = s;
                self.run.t = s;
                self.run.stop = [None, Some(s + 0.005), Some(s + 10.0)][*stop as usize];
            }
            Op::Enter => self.run.machine = State::InitializationMode,
            Op::Exit => {
                self.run.machine = match self.run.interface {
                    Interface::CoSimulation => State::StepComplete,
                    Interface::ModelExchange => State::EventMode,
                };
                self.run.t = self.run.start;
                self.run.committed = self.run.start;
            }
            Op::Terminate => self.run.machine = State::Terminated,
            Op::DoStep { h, .. } => self.run.t += H[*h as usize],
            Op::EnterEventMode => self.run.machine = State::EventMode,
            Op::EnterContinuousTimeMode => self.run.machine = State::ContinuousTimeMode,
            Op::NewDiscreteStates | Op::Completed => self.run.committed = self.run.t,
            Op::SetTime(k) => self.run.t += DT[*k as usize],
            Op::SetStates(kind, size) => {
                self.run.distance = states(self.t, &self.run, *kind, *size)[NX - 4];
            }
            _ => {}
        }
    }

    /// A fresh reference that has seen the accepted calls of `run` in a straight line.
    fn rebuild(&mut self, run: Run) {
        self.reference = Instance::of(self.api, run.interface);
        self.run = Run::fresh(run.interface);
        for op in &run.history {
            self.replay(op);
            self.advance(op);
        }
        assert_eq!(self.run.machine, run.machine);
        assert_eq!(self.run.t.to_bits(), run.t.to_bits());
        self.run.history = run.history;
    }

    fn apply(&mut self, op: &Op) {
        let (api, c) = (self.api, self.fuzz.c);
        let from = self.log_len();
        match op {
            Op::NullInstance(k) => {
                let mut v = 0.0;
                let vr = self.t.inputs[0];
                // SAFETY: NULL instances are refused before anything is read.
                let st = unsafe {
                    match k {
                        0 => (api.do_step)(std::ptr::null_mut(), 0.0, 1e-3, 1),
                        1 => (api.set_real)(std::ptr::null_mut(), &vr, 1, &1.0),
                        2 => (api.get_real)(std::ptr::null_mut(), &vr, 1, &mut v),
                        3 => (api.enter)(std::ptr::null_mut()),
                        4 => (api.reset)(std::ptr::null_mut()),
                        _ => {
                            (api.free_instance)(std::ptr::null_mut());
                            ERROR
                        }
                    }
                };
                self.calls += 1;
                assert_eq!(st, ERROR);
                assert_eq!(self.log_len(), from, "a NULL instance logged on another");
            }
            Op::Reset => {
                // SAFETY: a live instance.
                let st = unsafe { (api.reset)(c) };
                if self.check(Function::Reset, true, st, from) {
                    self.error = false;
                    self.rebuild(Run::fresh(self.run.interface));
                }
            }
            Op::Logging(k) => {
                let cats: &[*const c_char] = match k {
                    0 | 1 => &[],
                    2 | 3 => &[c"logCalls".as_ptr()],
                    4 => &[c"logStatusError".as_ptr()],
                    _ => &[c"logNothing".as_ptr()],
                };
                let on = matches!(k, 0 | 2 | 4) as c_int;
                // SAFETY: valid category strings.
                let st = unsafe { (api.set_debug_logging)(c, on, cats.len(), cats.as_ptr()) };
                let legal =
                    Function::SetDebugLogging.allowed_in(self.run.interface, self.machine());
                if self.check(Function::SetDebugLogging, *k != 5, st, from)
                    && legal
                    && matches!(k, 0 | 1 | 4)
                {
                    self.errors_logged = on != 0;
                }
            }
            Op::GetState(s) => {
                let s = *s as usize;
                // SAFETY: the slot is NULL or a live state.
                let st = unsafe { (api.get_state)(c, &mut self.slots[s].0) };
                if self.check(Function::GetFMUstate, true, st, from) {
                    assert!(!self.slots[s].0.is_null());
                    self.slots[s].1 = Some(self.run.clone());
                }
            }
            Op::SetState(s) => {
                let s = *s as usize;
                let valid = self.slots[s].1.is_some();
                // SAFETY: NULL or a live state.
                let st = unsafe { (api.set_state)(c, self.slots[s].0) };
                if self.check(Function::SetFMUstate, valid, st, from) {
                    self.error = false;
                    let run = self.slots[s].1.clone().unwrap();
                    self.rebuild(run);
                }
            }
            Op::FreeState(s) => {
                let s = *s as usize;
                // SAFETY: the slot is NULL or a live state.
                let st = unsafe { (api.free_state)(c, &mut self.slots[s].0) };
                if self.check(Function::FreeFMUstate, true, st, from) {
                    assert!(self.slots[s].0.is_null());
                    self.slots[s].1 = None;
                }
            }
            Op::Serialize(s) => {
                let s = *s as usize;
                let (state, valid) = (self.slots[s].0, self.slots[s].1.is_some());
                let mut size = 0usize;
                // SAFETY: NULL or a live state, a valid size slot.
                let st = unsafe { (api.state_size)(c, state, &mut size) };
                if self.check(Function::SerializedFMUstateSize, valid, st, from) {
                    let mut bytes = vec![0 as c_char; size];
                    let from = self.log_len();
                    // SAFETY: `size` writable bytes.
                    let st = unsafe { (api.serialize)(c, state, bytes.as_mut_ptr(), size) };
                    if self.check(Function::SerializeFMUstate, true, st, from) {
                        self.buffer = Some((bytes, self.slots[s].1.clone().unwrap()));
                    }
                }
            }
            Op::Deserialize { to, damage, at } => {
                let to = *to as usize;
                let (mut bytes, run) = self
                    .buffer
                    .clone()
                    .unwrap_or_else(|| (vec![0x52; 24], Run::fresh(self.run.interface)));
                let mut valid = self.buffer.is_some();
                let n = bytes.len();
                match damage {
                    0 => {}
                    1 => bytes[*at as usize % n] ^= 1 << (at % 8),
                    2 => bytes.truncate(*at as usize % n),
                    3 => bytes.extend((0..1 + at % 8).map(|k| k as c_char)),
                    _ => bytes[8] ^= 0x02, // the version
                }
                valid &= *damage == 0;
                // SAFETY: `bytes.len()` readable bytes; the slot NULL or a live state.
                let st = unsafe {
                    (api.deserialize)(c, bytes.as_ptr(), bytes.len(), &mut self.slots[to].0)
                };
                if self.check(Function::DeSerializeFMUstate, valid, st, from) {
                    self.slots[to].1 = Some(run);
                }
            }
            op => {
                let machine = self.machine();
                let (f, valid) = predict(self.t, &self.run, machine, op);
                let (st, reads) = exec(api, self.t, c, &self.run, op);
                if self.check(f, valid, st, from) {
                    if let Some(expected) = self.replay(op) {
                        assert_eq!(reads, expected, "{op:?} differs from the reference");
                    }
                    if !matches!(op, Op::Status { .. } | Op::Logging(_)) {
                        self.run.history.push(op.clone());
                    }
                    self.advance(op);
                }
            }
        }
    }

    /// Frees the saved states and the instances (the fuzzed one in whatever state it
    /// is), after a last comparison of every variable.
    fn finish(mut self) {
        let machine = self.machine();
        if Function::GetReal.allowed_in(self.run.interface, machine)
            && Function::GetReal.allowed_in(self.run.interface, self.run.machine)
        {
            let (st, reads) = exec(self.api, self.t, self.fuzz.c, &self.run, &Op::GetReal);
            assert_eq!(st, OK);
            let (st, expected) = exec(self.api, self.t, self.reference.c, &self.run, &Op::GetReal);
            assert_eq!(st, OK);
            assert_eq!(
                reads, expected,
                "the final values differ from the reference"
            );
        }
        for s in 0..SLOTS {
            // SAFETY: the slot is NULL or a live state.
            let st = unsafe { (self.api.free_state)(self.fuzz.c, &mut self.slots[s].0) };
            assert_eq!(st, OK);
        }
    }
}

/// A legal start (also checked call by call), so that the random tail runs in every
/// state, not mostly in the Error state.
fn prefix(kind: u8, interface: Interface) -> Vec<Op> {
    let setup = Op::Setup {
        start: kind % 2,
        stop: kind % 3,
    };
    // picks 5.. are good values; picks below 14 * 20 are parameters and inputs
    let inputs = Op::SetReal(vec![(22 * 20 + 14 * 20 * 3, 9), (25 * 20, 12)]);
    let steps = Op::DoStep { off: false, h: 0 };
    let running = match interface {
        Interface::CoSimulation => vec![steps.clone(), steps],
        Interface::ModelExchange => vec![
            Op::NewDiscreteStates,
            Op::EnterContinuousTimeMode,
            Op::SetTime(0),
            Op::SetStates(0, 1),
            Op::Completed,
        ],
    };
    match kind {
        0 | 1 => vec![],
        2 => vec![setup, Op::Enter],
        3 | 4 => vec![setup, Op::Enter, inputs],
        _ => [vec![setup, Op::Enter, inputs, Op::Exit], running].concat(),
    }
}

fn cases() -> usize {
    std::env::var("RAILRIDE_FUZZ_CASES")
        .ok()
        .and_then(|s| s.replace('_', "").parse().ok())
        .unwrap_or(FAST_SEQUENCES)
}

#[test]
fn random_call_sequences_give_legal_statuses_and_the_straight_line_results() {
    let api = library();
    let tables = Tables::new();
    let total = cases();
    let threads = 2;
    let (sequences, calls, rejected) = (
        AtomicUsize::new(0),
        AtomicUsize::new(0),
        AtomicUsize::new(0),
    );
    let me_accepted = AtomicUsize::new(0);
    let started = std::time::Instant::now();
    let done = std::sync::atomic::AtomicBool::new(false);
    let attempts = AtomicUsize::new(0);
    std::thread::scope(|s| {
        // no hang: some sequence must finish every 30 s (also while shrinking a failure)
        let (watched, done) = (&attempts, &done);
        s.spawn(move || {
            let mut last = (0, std::time::Instant::now());
            while !done.load(Relaxed) {
                std::thread::sleep(std::time::Duration::from_millis(100));
                let n = watched.load(Relaxed);
                if n != last.0 {
                    last = (n, std::time::Instant::now());
                } else if last.1.elapsed().as_secs() > 30 {
                    eprintln!("fuzz: no sequence finished for 30 s after {n}: hang");
                    std::process::abort();
                }
            }
        });
        let workers: Vec<_> = (0..threads)
            .map(|k| {
                let (api, tables) = (&api, &tables);
                let (sequences, calls, rejected) = (&sequences, &calls, &rejected);
                let me_accepted = &me_accepted;
                let attempts = &attempts;
                s.spawn(move || {
                    let mut runner = TestRunner::new(Config {
                        cases: (total / threads + usize::from(k < total % threads)) as u32,
                        failure_persistence: None,
                        max_shrink_iters: 2000,
                        ..Config::default()
                    });
                    let strategy = (0u8..6, any::<bool>(), prop::collection::vec(ops(), 1..10));
                    let result = runner.run(&strategy, |(start, me, tail)| {
                        let interface = if me {
                            Interface::ModelExchange
                        } else {
                            Interface::CoSimulation
                        };
                        let seq: Vec<Op> =
                            prefix(start, interface).into_iter().chain(tail).collect();
                        attempts.fetch_add(1, Relaxed);
                        let outcome =
                            std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                                let mut h = Harness::new(api, tables, interface);
                                for op in &seq {
                                    h.apply(op);
                                }
                                let counts = (h.calls, h.rejected, h.me_accepted);
                                h.finish();
                                counts
                            }));
                        match outcome {
                            Ok((c, r, m)) => {
                                sequences.fetch_add(1, Relaxed);
                                calls.fetch_add(c, Relaxed);
                                rejected.fetch_add(r, Relaxed);
                                me_accepted.fetch_add(m, Relaxed);
                                Ok(())
                            }
                            Err(e) => Err(TestCaseError::fail(
                                e.downcast_ref::<String>()
                                    .cloned()
                                    .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                                    .unwrap_or_default(),
                            )),
                        }
                    });
                    if let Err(e) = result {
                        panic!("{e}");
                    }
                })
            })
            .collect();
        let outcome: Vec<_> = workers.into_iter().map(|w| w.join()).collect();
        done.store(true, Relaxed);
        for o in outcome {
            if let Err(e) = o {
                std::panic::resume_unwind(e);
            }
        }
    });
    let n = sequences.load(Relaxed);
    let me = me_accepted.load(Relaxed);
    println!(
        "fuzz: {n} sequences, {} calls ({} rejected, {me} accepted Model Exchange calls), 0 \
         crashes, 0 corrupted states, {:.1} s",
        calls.load(Relaxed),
        rejected.load(Relaxed),
        started.elapsed().as_secs_f64()
    );
    assert!(n >= total, "{n} of {total} sequences ran");
    // half the sequences are Model Exchange ones, a sixth of them with a running prefix
    assert!(
        me >= total / 4,
        "only {me} Model Exchange calls were accepted"
    );
    if total >= DOCUMENTED_SEQUENCES {
        common::figures::check_readme("fuzzed call sequences", n as u64);
    }
}
