//! Long runs through the C ABI: from the static equilibrium under constant inputs, 10^7
//! exact steps of 1 ms (almost three hours of simulated time) stay at the exact solution
//! K p = R eta (solved here directly, without the state space) up to round-off.
//! `RAILRIDE_LONG_STEPS` changes the number of steps.
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod common;

use common::abi::*;
use common::{ZETA, vehicle};
use railride::coach::{Input, Observable, Parameter};
use railride::fmi::variables::{Binding, table};
use railride::fmi2::machine::State;
use railride::model::matrices::N_DOF;
use railride::model::parts::Axle;
use railride::sim::Output;

pub const REGULAR_STEPS: usize = 10_000_000;

#[test]
fn ten_million_steps_stay_at_the_static_equilibrium() {
    let steps: usize = std::env::var("RAILRIDE_LONG_STEPS")
        .ok()
        .and_then(|s| s.replace('_', "").parse().ok())
        .unwrap_or(REGULAR_STEPS);
    let v = vehicle();
    let m = v.matrices([v.params.secondary_damping_from_zeta(ZETA); 2]);
    let eta = [2e-3, 1e-3, -1e-3, 0.5e-3];
    let rhs = m.input_stiffness * nalgebra::SVector::<f64, 4>::from(eta);
    let exact = m.stiffness.lu().solve(&rhs).unwrap();

    let api = library();
    let i = Instance::in_state(&api, State::InitializationMode);
    let eta_vr: Vec<u32> = Axle::ALL
        .iter()
        .map(|a| vr(Binding::Input(Input::AxleHeight(*a))))
        .collect();
    let coords: Vec<u32> = (0..N_DOF)
        .map(|k| vr(Binding::Output(Observable::Sim(Output::Coordinate(k)))))
        .collect();
    let rates: Vec<u32> = (0..N_DOF)
        .map(|k| vr(Binding::Output(Observable::Sim(Output::Rate(k)))))
        .collect();
    let zeta = table()
        .iter()
        .find(|v| v.binding == Binding::Parameter(Parameter::ZetaC))
        .unwrap()
        .vr;
    let read = |vrs: &[u32]| {
        let mut y = vec![0.0; vrs.len()];
        // SAFETY: valid pointers and lengths.
        assert_eq!(
            unsafe { (api.get_real)(i.c, vrs.as_ptr(), vrs.len(), y.as_mut_ptr()) },
            0
        );
        y
    };
    // SAFETY: valid pointers.
    unsafe {
        assert_eq!((api.set_real)(i.c, &zeta, 1, &ZETA), 0);
        assert_eq!((api.set_real)(i.c, eta_vr.as_ptr(), 4, eta.as_ptr()), 0);
        assert_eq!((api.exit)(i.c), 0);
    }
    let deviation = |p: &[f64]| {
        (0..N_DOF)
            .map(|k| (p[k] - exact[k]).abs() / exact.amax())
            .fold(0.0, f64::max)
    };
    let start = read(&coords);
    assert!(deviation(&start) < 1e-12, "start {}", deviation(&start));
    let h = 1e-3;
    let started = std::time::Instant::now();
    let mut worst = 0.0f64;
    let chunk = (steps / 10).max(1);
    let mut done = 0;
    while done < steps {
        let n = chunk.min(steps - done);
        for k in done..done + n {
            // the FMU's time is t + h accumulated the same way
            let t = k as f64 * h;
            // SAFETY: a live instance.
            let st = unsafe { (api.do_step)(i.c, t, h, 1) };
            if st != 0 {
                // communication points from k * h drift from the sum of steps by more
                // than 1e-9 relative only far beyond 10^7 steps; stop loudly if they do
                panic!("step {k} refused: {:?}", i.messages());
            }
        }
        done += n;
        worst = worst.max(deviation(&read(&coords)));
    }
    let elapsed = started.elapsed().as_secs_f64();
    let r = read(&rates);
    assert!(worst < 1e-12, "drift {worst:e} after {steps} steps");
    assert!(r.iter().all(|x| x.abs() < 1e-12), "rates {r:?}");
    println!(
        "long run: {steps} steps through fmi2DoStep, largest deviation from K p = R eta \
         {worst:.1e} (relative), {elapsed:.1} s ({:.0} ns/step)",
        elapsed / steps as f64 * 1e9
    );
    if steps >= REGULAR_STEPS {
        common::figures::check_readme("steps without drift", steps as u64);
    }
}
