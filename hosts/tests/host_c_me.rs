//! The C Model Exchange hosts (hosts/tests/c/host_me.c for FMI 2.0, hosts/tests/c/host3_me.c
//! for FMI 3.0): compiled with `gcc -std=c11 -Wall -Wextra -Werror -pedantic` against
//! fmpy's official headers and the generated include/railride.h and
//! include/railride_fmi3.h, run on the library of each packaged FMU under valgrind (no
//! errors, nothing lost). Each integrates the coach on the harmonic rail (4 Hz at 200
//! km/h) with its own fixed-step RK4 loop for 12 s, with the event iteration at the 5 s
//! block ends, refused bad calls and a restore from serialized bytes that must end bit for
//! bit like the original (the hosts check that themselves).
//!
//! Their results at 12 s are checked here against the library by another method: the
//! Co-Simulation coach of the same FMI version stepping the same ride with the exact
//! matrix-exponential steps of the same step size, its statistics from the sampled
//! weighted accelerations rather than from integrals. Each state and output must agree
//! within 1e-3 of its own rms over the last second, and the comfort statistics within
//! 1e-3 relative. The FMI 3.0 host's result must also equal the FMI 2.0 host's to the
//! last digit: the same RK4 on the same coach through the other standard's functions.

mod common;

use common::*;
use railride::coach::{ContinuousState, IntegerParameter, Observable, Parameter};
use railride::fmi::variables::{
    Binding, VarType, Variable, guid, instantiation_token, table, table_with_time,
};
use std::path::Path;

/// The first value reference and the number of the variables `keep` selects, which must
/// be consecutive (the C hosts address them as a range).
fn range(keep: impl Fn(&Variable) -> bool) -> (u32, usize) {
    let vrs: Vec<u32> = table().iter().filter(|v| keep(v)).map(|v| v.vr).collect();
    for w in vrs.windows(2) {
        assert_eq!(w[1], w[0] + 1, "the selected variables are consecutive");
    }
    (vrs[0], vrs.len())
}

const H: f64 = 1.0 / 1024.0;
const END_S: f64 = 12.0;
/// 200 km/h, and the harmonic wavelength of 4 Hz there.
const SPEED_M_PER_S: f64 = 200.0 / 3.6;

/// The value references the hosts are given (FMI 2.0 and FMI 3.0 number these alike;
/// FMI 3.0's `time` comes after them, before the states).
struct Vrs {
    source: u32,
    speed: u32,
    wavelength: u32,
    first_output: u32,
    n_outputs: usize,
    first_comfort: u32,
    n_comfort: usize,
}

fn vrs() -> Vrs {
    let (first_output, n_outputs) =
        range(|v| matches!(v.binding, Binding::Output(Observable::Sim(_))));
    let (first_comfort, n_comfort) =
        range(|v| matches!(v.binding, Binding::Output(Observable::Comfort(..))));
    Vrs {
        source: vr_of(Binding::Integer(IntegerParameter::TrackSource)),
        speed: vr_of(Binding::Parameter(Parameter::Speed)),
        wavelength: vr_of(Binding::Parameter(Parameter::HarmonicWavelength)),
        first_output,
        n_outputs,
        first_comfort,
        n_comfort,
    }
}

/// Compiles the host `source` into `dir`, runs it on `lib` (with the GUID or the
/// instantiation token), under valgrind or natively, and returns its `result` line.
fn run_host(source: &str, lib: &Path, token: &str, dir: &Path, valgrind: bool) -> String {
    let exe = dir.join(source.trim_end_matches(".c"));
    compile_c_host(source, &exe);
    let v = vrs();
    let args = [
        lib.display().to_string(),
        token.to_string(),
        v.source.to_string(),
        v.speed.to_string(),
        v.wavelength.to_string(),
        v.first_output.to_string(),
        v.n_outputs.to_string(),
        v.first_comfort.to_string(),
        v.n_comfort.to_string(),
    ];
    let stdout = if valgrind {
        let (stdout, stderr) = run_under_valgrind(&exe, &args);
        eprintln!(
            "{source}: {}",
            stderr
                .lines()
                .filter(|l| {
                    ["SUMMARY", "lost", "in use at exit", "no leaks"]
                        .iter()
                        .any(|k| l.contains(k))
                })
                .collect::<Vec<_>>()
                .join("\n")
        );
        stdout
    } else {
        let out = std::process::Command::new(&exe)
            .args(&args)
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
        assert!(
            out.status.success() && stdout.contains(", 0 failed"),
            "{source}:\n{stdout}{}",
            String::from_utf8_lossy(&out.stderr)
        );
        stdout
    };
    let last = stdout.lines().last().unwrap_or_default();
    assert!(last.starts_with(source.trim_end_matches(".c")), "{stdout}");
    stdout
        .lines()
        .find(|l| l.starts_with("result "))
        .expect("the host prints its result")
        .to_string()
}

fn parse(result: &str) -> Vec<f64> {
    result
        .strip_prefix("result ")
        .unwrap()
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect()
}

/// A Co-Simulation model of the library, as the reference steps it.
trait Stepping {
    fn step(&mut self, t_s: f64, h_s: f64);
    fn time_s(&self) -> f64;
    fn read(&mut self, vrs: &[u32], out: &mut [f64]);
}

impl Stepping for railride::fmi2::model::Model {
    fn step(&mut self, t_s: f64, h_s: f64) {
        self.do_step(t_s, h_s).unwrap();
    }
    fn time_s(&self) -> f64 {
        railride::fmi2::model::Model::time_s(self)
    }
    fn read(&mut self, vrs: &[u32], out: &mut [f64]) {
        self.get_real(vrs, out).unwrap();
    }
}

impl Stepping for railride::fmi3::model::Model {
    fn step(&mut self, t_s: f64, h_s: f64) {
        self.do_step(t_s, h_s).unwrap();
    }
    fn time_s(&self) -> f64 {
        railride::fmi3::model::Model::time_s(self)
    }
    fn read(&mut self, vrs: &[u32], out: &mut [f64]) {
        self.get_float64(vrs, out).unwrap();
    }
}

/// The FMI 2.0 Co-Simulation model on the host's ride, initialized.
fn fmi2_reference() -> railride::fmi2::model::Model {
    use railride::fmi2::machine::State;
    let v = vrs();
    let mut cs = railride::fmi2::model::Model::new();
    cs.set_integer(State::Instantiated, &[v.source], &[3])
        .unwrap();
    cs.set_real(
        State::Instantiated,
        &[v.speed, v.wavelength],
        &[SPEED_M_PER_S, SPEED_M_PER_S / 4.0],
    )
    .unwrap();
    cs.setup_experiment(0.0, None).unwrap();
    cs.exit_initialization().unwrap();
    cs
}

/// The FMI 3.0 Co-Simulation model on the host's ride, initialized.
fn fmi3_reference() -> railride::fmi3::model::Model {
    use railride::fmi3::machine::State;
    let v = vrs();
    let mut cs = railride::fmi3::model::Model::new();
    cs.set_integers(
        VarType::Enumeration,
        State::Instantiated,
        &[v.source],
        &[3i64],
    )
    .unwrap();
    cs.set_float64(
        State::Instantiated,
        &[v.speed, v.wavelength],
        &[SPEED_M_PER_S, SPEED_M_PER_S / 4.0],
    )
    .unwrap();
    cs.enter_initialization(0.0, None).unwrap();
    cs.exit_initialization().unwrap();
    cs
}

/// Steps `cs` (whose variables are `table`) to 12 s and checks `result` (the host's
/// states, outputs and comfort statistics) against it; the worst error relative to its
/// scale, and where.
fn check_against(
    result: &[f64],
    cs: &mut impl Stepping,
    table: &[Variable],
    host: &str,
) -> (f64, String) {
    let v = vrs();
    let nx = ContinuousState::all().len();
    assert_eq!(result.len(), nx + v.n_outputs + v.n_comfort);
    // the states by binding: FMI 3.0 numbers them after its `time`
    let mut vrs: Vec<u32> = ContinuousState::all()
        .iter()
        .map(|s| {
            table
                .iter()
                .find(|v| v.binding == Binding::State(*s))
                .unwrap()
                .vr
        })
        .collect();
    vrs.extend((0..v.n_outputs as u32).map(|k| v.first_output + k));
    let comfort_vrs: Vec<u32> = (0..v.n_comfort as u32)
        .map(|k| v.first_comfort + k)
        .collect();
    let steps = (END_S / H).round() as usize;
    let last_second = (1.0 / H).round() as usize;
    let mut y = vec![0.0; vrs.len()];
    let mut sq = vec![0.0; vrs.len()];
    for k in 0..steps {
        let t = cs.time_s();
        cs.step(t, H);
        if k >= steps - last_second {
            cs.read(&vrs, &mut y);
            for (s, y) in sq.iter_mut().zip(&y) {
                *s += y * y;
            }
        }
    }
    let mut comfort = vec![0.0; v.n_comfort];
    cs.read(&comfort_vrs, &mut comfort);
    let names: Vec<String> = vrs
        .iter()
        .chain(&comfort_vrs)
        .map(|vr| table[*vr as usize].name.clone())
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
            "{name}: {host} (RK4, Model Exchange) {me:e}, library (Co-Simulation) {lib:e}, \
             {error:e} of its scale {scale:e}"
        );
    }
    worst
}

#[test]
fn c_model_exchange_host_under_valgrind_matches_the_stepping_library() {
    let dir = scratch("c-host-me");
    let lib = extract("binaries/linux64/railride.so", &dir);
    let result = parse(&run_host("host_me.c", &lib, &guid(), &dir, true));
    let worst = check_against(&result, &mut fmi2_reference(), &table(), "C host");
    println!(
        "C Model Exchange host at {END_S} s against the stepping library: worst {:.2e} of \
         the scale ({})",
        worst.0, worst.1
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn fmi3_c_model_exchange_host_under_valgrind_matches_the_library_and_the_fmi2_host() {
    let dir = scratch("c-host3-me");
    let lib3 = extract_from(&fmu3_path(), "binaries/x86_64-linux/railride.so", &dir);
    let line = run_host("host3_me.c", &lib3, &instantiation_token(), &dir, true);
    let result = parse(&line);
    let worst = check_against(
        &result,
        &mut fmi3_reference(),
        &table_with_time(),
        "FMI 3.0 C host",
    );
    // the FMI 2.0 host on the FMI 2.0 FMU's library (natively: valgrind runs it in the
    // test above), the same ride to the last digit
    let two = dir.join("fmi2");
    std::fs::create_dir_all(&two).unwrap();
    let lib2 = extract("binaries/linux64/railride.so", &two);
    let line2 = run_host("host_me.c", &lib2, &guid(), &two, false);
    assert!(
        line == line2,
        "FMI 3.0 and FMI 2.0 Model Exchange hosts differ:\n{line}\n{line2}"
    );
    println!(
        "FMI 3.0 C Model Exchange host at {END_S} s: against the stepping library worst \
         {:.2e} of the scale ({}); {} values equal to the FMI 2.0 host's",
        worst.0,
        worst.1,
        result.len()
    );
    let _ = std::fs::remove_dir_all(&dir);
}
