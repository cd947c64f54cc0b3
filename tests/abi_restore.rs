//! Regression: a state saved in initialization mode, before the equilibrium was computed,
//! restored with fmi2SetFMUstate, must start the run at the equilibrium as the instance
//! it came from would (the restore used to mark the state as settled, so the run
//! started at rest away from the equilibrium of the inputs).
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

mod common;

use common::abi::*;
use railride::coach::{Input, IntegerParameter};
use railride::fmi::variables::{Binding, table};
use railride::fmi2::machine::State;
use railride::model::parts::Axle;

#[test]
fn a_state_saved_before_exit_restores_to_the_same_start() {
    let api = library();
    let all: Vec<u32> = table()
        .iter()
        .filter(|v| v.var_type == railride::fmi::variables::VarType::Real)
        .map(|v| v.vr)
        .collect();
    let eta: Vec<u32> = Axle::ALL
        .iter()
        .map(|a| vr(Binding::Input(Input::AxleHeight(*a))))
        .collect();
    let start = |restore: bool| {
        let i = Instance::in_state(&api, State::InitializationMode);
        let mut y = vec![0.0; all.len()];
        // SAFETY: valid pointers and lengths.
        unsafe {
            let e = [3e-3, 2e-3, -1e-3, 1e-3];
            assert_eq!((api.set_real)(i.c, eta.as_ptr(), 4, e.as_ptr()), 0);
            let mut s: C = std::ptr::null_mut();
            assert_eq!((api.get_state)(i.c, &mut s), 0);
            if restore {
                assert_eq!((api.set_state)(i.c, s), 0);
            }
            assert_eq!((api.free_state)(i.c, &mut s), 0);
            assert_eq!((api.exit)(i.c), 0);
            assert_eq!((api.do_step)(i.c, 0.0, 1e-3, 1), 0);
            assert_eq!(
                (api.get_real)(i.c, all.as_ptr(), all.len(), y.as_mut_ptr()),
                0
            );
        }
        y.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    };
    assert_eq!(start(true), start(false));
}

/// Regression: after fmi2SetInteger of `track.source` before initialization, the saved
/// state restores (it used to keep the old source's drive and be refused by its own
/// decoder), and the restored run equals the run that was not restored.
#[test]
fn a_state_saved_after_changing_the_track_source_restores() {
    use railride::fmi::variables::VarType;
    let api = library();
    let vars = table();
    let Some(source) = vars
        .iter()
        .find(|v| v.binding == Binding::Integer(IntegerParameter::TrackSource))
    else {
        return; // no track sources in this FMU
    };
    let reals: Vec<u32> = vars
        .iter()
        .filter(|v| v.var_type == VarType::Real)
        .map(|v| v.vr)
        .collect();
    let run = |restore: bool| {
        let i = Instance::new(&api);
        let mut y = vec![0.0; reals.len()];
        // SAFETY: valid pointers and lengths.
        unsafe {
            assert_eq!((api.set_integer)(i.c, &source.vr, 1, &3), 0, "harmonic");
            let mut s: C = std::ptr::null_mut();
            assert_eq!((api.get_state)(i.c, &mut s), 0);
            if restore {
                assert_eq!((api.set_state)(i.c, s), 0, "{:?}", i.messages());
            }
            assert_eq!((api.free_state)(i.c, &mut s), 0);
            assert_eq!((api.enter)(i.c), 0);
            assert_eq!((api.exit)(i.c), 0);
            for k in 0..100 {
                assert_eq!((api.do_step)(i.c, k as f64 * 1e-3, 1e-3, 1), 0);
            }
            assert_eq!(
                (api.get_real)(i.c, reals.as_ptr(), reals.len(), y.as_mut_ptr()),
                0
            );
        }
        y.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    };
    assert_eq!(run(true), run(false));
}
