//! Many instances on many threads at the same time: 64 instances, 8 threads, each thread
//! stepping its 8 instances in turn after a common start (a barrier), every instance with
//! its own inputs and damping; every value after every step is bit-identical to running
//! the 64 instances one after another.
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod common;

use common::abi::*;
use railride::coach::{Input, Parameter};
use railride::fmi::variables::{Binding, Causality, table};
use railride::fmi2::machine::State;

pub const THREADS: usize = 8;
pub const INSTANCES: usize = 64;
const STEPS: usize = 2000;

struct Run<'a> {
    i: Instance<'a>,
    seed: usize,
    values: Vec<u64>,
}

fn start(api: &Api, seed: usize) -> Run<'_> {
    let i = Instance::in_state(api, State::InitializationMode);
    let zeta = vr(Binding::Parameter(Parameter::ZetaC));
    // SAFETY: valid pointers.
    unsafe {
        assert_eq!(
            (api.set_real)(i.c, &zeta, 1, &(0.05 + 0.01 * seed as f64)),
            0
        );
        assert_eq!((api.exit)(i.c), 0);
    }
    Run {
        i,
        seed,
        values: Vec::with_capacity(STEPS * 64),
    }
}

fn step(r: &mut Run, k: usize, all: &[u32], inputs: &[(u32, Binding)]) {
    let t = k as f64 * 1e-3;
    let s = r.seed as f64;
    let u: Vec<f64> = inputs
        .iter()
        .map(|(_, b)| match b {
            Binding::Input(Input::AxleHeight(a)) => 1e-3 * ((3.0 + s) * t + a.index() as f64).sin(),
            Binding::Input(Input::DampingFactor(_)) => {
                1.0 + 0.5 * ((1.0 + 0.1 * s) * t).sin().signum()
            }
            _ => 100.0 * s * (2.0 * t).cos(),
        })
        .collect();
    let inputs: Vec<u32> = inputs.iter().map(|(v, _)| *v).collect();
    let mut y = vec![0.0; all.len()];
    let a = r.i.api;
    // SAFETY: valid pointers and lengths.
    unsafe {
        assert_eq!(
            (a.set_real)(r.i.c, inputs.as_ptr(), inputs.len(), u.as_ptr()),
            0
        );
        assert_eq!((a.do_step)(r.i.c, t, 1e-3, 1), 0);
        assert_eq!(
            (a.get_real)(r.i.c, all.as_ptr(), all.len(), y.as_mut_ptr()),
            0
        );
    }
    r.values.extend(y.iter().map(|v| v.to_bits()));
}

#[test]
fn sixty_four_instances_on_eight_threads_equal_running_them_one_after_another() {
    let api = library();
    let vars = table();
    let all: Vec<u32> = vars
        .iter()
        .filter(|v| v.var_type == railride::fmi::variables::VarType::Real)
        .map(|v| v.vr)
        .collect();
    let inputs: Vec<(u32, Binding)> = vars
        .iter()
        .filter(|v| {
            v.causality == Causality::Input
                && matches!(
                    v.binding,
                    Binding::Input(
                        Input::AxleHeight(_) | Input::Force(_) | Input::DampingFactor(_)
                    )
                )
        })
        .map(|v| (v.vr, v.binding))
        .collect();
    assert!(
        inputs.len() >= 6,
        "four track inputs, two damping factors, forces"
    );
    let sequential: Vec<Vec<u64>> = (0..INSTANCES)
        .map(|seed| {
            let mut r = start(&api, seed);
            for k in 0..STEPS {
                step(&mut r, k, &all, &inputs);
            }
            r.values
        })
        .collect();
    let started = std::time::Instant::now();
    let barrier = std::sync::Barrier::new(THREADS);
    let parallel: Vec<(usize, Vec<u64>)> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..THREADS)
            .map(|t| {
                let (api, all, inputs, barrier) = (&api, &all, &inputs, &barrier);
                s.spawn(move || {
                    let mut runs: Vec<Run> = (t..INSTANCES)
                        .step_by(THREADS)
                        .map(|seed| start(api, seed))
                        .collect();
                    barrier.wait();
                    for k in 0..STEPS {
                        for r in runs.iter_mut() {
                            step(r, k, all, inputs);
                        }
                    }
                    runs.into_iter()
                        .map(|r| (r.seed, r.values))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    });
    assert_eq!(parallel.len(), INSTANCES);
    for (seed, values) in &parallel {
        assert!(
            values == &sequential[*seed],
            "instance {seed} differs on its thread"
        );
    }
    // the instances really differ from each other
    assert!(sequential[0] != sequential[1]);
    println!(
        "threads: {INSTANCES} instances on {THREADS} threads, {STEPS} steps each, bit-identical \
         to sequential ({:.2} s)",
        started.elapsed().as_secs_f64()
    );
    // README: "threads x instances | T x N", neither larger than tested here
    let readme = std::fs::read_to_string(common::root().join("README.md")).unwrap();
    let row = readme
        .lines()
        .find(|l| l.starts_with("| threads x instances |"))
        .expect("README.md has the threads row");
    let cell: Vec<usize> = row
        .split('|')
        .nth(2)
        .unwrap()
        .split('x')
        .map(|n| n.trim().parse().unwrap())
        .collect();
    assert!(
        cell[0] <= THREADS && cell[1] <= INSTANCES,
        "README claims {cell:?}"
    );
}
