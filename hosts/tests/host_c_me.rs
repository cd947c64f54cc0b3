//! The C Model Exchange host (hosts/tests/c/host_me.c): compiled with `gcc -std=c11 -Wall
//! -Wextra -Werror -pedantic` against fmpy's official FMI 2.0 headers and the generated
//! include/railride.h, run on the library of the packaged FMU under valgrind (no errors,
//! nothing lost). It integrates the coach on the harmonic rail (4 Hz at 200 km/h) with
//! its own fixed-step RK4 loop for 12 s, with the event iteration at the 5 s block ends,
//! refused bad calls and a restore from serialized bytes that must end bit for bit like
//! the original (the host checks that itself).
//!
//! Its results at 12 s are checked here against the library by another method: the
//! Co-Simulation coach stepping the same ride with the exact matrix-exponential steps of
//! the same step size, its statistics from the sampled weighted accelerations rather than
//! from integrals. Each state and output must agree within 1e-3 of its own rms over the
//! last second, and the comfort statistics within 1e-3 relative.

mod common;

use common::*;
use railride::coach::{ContinuousState, IntegerParameter, Observable, Parameter};
use railride::fmi::variables::{Binding, Variable, guid, table};
use railride::fmi2::machine::State;
use railride::fmi2::model::Model;

fn vr_of(b: Binding) -> u32 {
    table().iter().find(|v| v.binding == b).unwrap().vr
}

/// The first value reference and the number of the variables `keep` selects, which must
/// be consecutive (the C host addresses them as a range).
fn range(keep: impl Fn(&Variable) -> bool) -> (u32, usize) {
    let vrs: Vec<u32> = table().iter().filter(|v| keep(v)).map(|v| v.vr).collect();
    for w in vrs.windows(2) {
        assert_eq!(w[1], w[0] + 1, "the selected variables are consecutive");
    }
    (vrs[0], vrs.len())
}

const H: f64 = 1.0 / 1024.0;
const END_S: f64 = 12.0;

#[test]
fn c_model_exchange_host_under_valgrind_matches_the_stepping_library() {
    let dir = scratch("c-host-me");
    let lib = extract("binaries/linux64/railride.so", &dir);
    let exe = dir.join("host_me");
    compile_c_host("host_me.c", &exe);

    let (first_output, n_outputs) =
        range(|v| matches!(v.binding, Binding::Output(Observable::Sim(_))));
    let (first_comfort, n_comfort) =
        range(|v| matches!(v.binding, Binding::Output(Observable::Comfort(..))));
    let (source, speed, wavelength) = (
        vr_of(Binding::Integer(IntegerParameter::TrackSource)),
        vr_of(Binding::Parameter(Parameter::Speed)),
        vr_of(Binding::Parameter(Parameter::HarmonicWavelength)),
    );
    let args = [
        lib.display().to_string(),
        guid(),
        source.to_string(),
        speed.to_string(),
        wavelength.to_string(),
        first_output.to_string(),
        n_outputs.to_string(),
        first_comfort.to_string(),
        n_comfort.to_string(),
    ];
    let (stdout, stderr) = run_under_valgrind(&exe, &args);
    eprintln!(
        "{}",
        stderr
            .lines()
            .filter(|l| l.contains("SUMMARY") || l.contains("lost"))
            .collect::<Vec<_>>()
            .join("\n")
    );
    let result: Vec<f64> = stdout
        .lines()
        .find_map(|l| l.strip_prefix("result "))
        .expect("the host prints its result")
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    let nx = ContinuousState::all().len();
    assert_eq!(result.len(), nx + n_outputs + n_comfort);

    // the library, stepping: the same ride, the same step size
    let state_vrs: Vec<u32> = ContinuousState::all()
        .iter()
        .map(|s| vr_of(Binding::State(*s)))
        .collect();
    let mut vrs = state_vrs.clone();
    vrs.extend((0..n_outputs as u32).map(|k| first_output + k));
    let comfort_vrs: Vec<u32> = (0..n_comfort as u32).map(|k| first_comfort + k).collect();
    let mut cs = Model::new();
    let v = 200.0 / 3.6;
    cs.set_integer(State::Instantiated, &[source], &[3])
        .unwrap();
    cs.set_real(State::Instantiated, &[speed, wavelength], &[v, v / 4.0])
        .unwrap();
    cs.setup_experiment(0.0, None).unwrap();
    cs.exit_initialization().unwrap();
    let steps = (END_S / H).round() as usize;
    let last_second = (1.0 / H).round() as usize;
    let mut y = vec![0.0; vrs.len()];
    let mut sq = vec![0.0; vrs.len()];
    for k in 0..steps {
        let t = cs.time_s();
        cs.do_step(t, H).unwrap();
        if k >= steps - last_second {
            cs.get_real(&vrs, &mut y).unwrap();
            for (s, y) in sq.iter_mut().zip(&y) {
                *s += y * y;
            }
        }
    }
    let mut comfort = vec![0.0; n_comfort];
    cs.get_real(&comfort_vrs, &mut comfort).unwrap();
    let names: Vec<String> = vrs
        .iter()
        .chain(&comfort_vrs)
        .map(|vr| table()[*vr as usize].name.clone())
        .collect();
    let mut worst = (0.0f64, String::new());
    for (i, name) in names.iter().enumerate() {
        let (me, (lib, scale)) = if i < vrs.len() {
            (result[i], (y[i], (sq[i] / last_second as f64).sqrt()))
        } else {
            let c = comfort[i - vrs.len()];
            (result[i], (c, c.abs()))
        };
        let error = if scale > 0.0 {
            (me - lib).abs() / scale
        } else {
            (me - lib).abs()
        };
        if error > worst.0 {
            worst = (error, name.clone());
        }
        assert!(
            error <= 1e-3,
            "{name}: C host (RK4, Model Exchange) {me:e}, library (Co-Simulation) {lib:e}, \
             {error:e} of its scale {scale:e}"
        );
    }
    println!(
        "C Model Exchange host at {END_S} s against the stepping library: worst {:.2e} of \
         the scale ({})",
        worst.0, worst.1
    );
    let _ = std::fs::remove_dir_all(&dir);
}
