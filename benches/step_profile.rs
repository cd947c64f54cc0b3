//! One stepping scenario, N steps, for instruction counts under callgrind (deterministic
//! where wall-clock times on a shared machine are not):
//!
//! ```sh
//! cargo bench --bench step_profile --no-run
//! valgrind --tool=callgrind --toggle-collect='*measured_*' \
//!     target/release/deps/step_profile-<hash> abi-step 2000
//! ```
//!
//! Each measured step is one call of a `measured_*` function (never inlined), so
//! `--toggle-collect` counts only the steps, not the set-up, the warm-up or the first
//! discretisation; instructions per step = the total / N. `scripts/step_counts.sh` runs
//! every scenario and prints the table. Scenarios: `abi-step` (fmi2DoStep +
//! fmi2GetReal of the 26 outputs), `abi-set-step` (fmi2SetReal of the 4 track inputs
//! first), `abi-ride` (random rail at 200 km/h, fmi2DoStep + fmi2GetReal of the 12
//! comfort outputs), `abi-dostep`, `abi-get26`, `abi-get1`, `abi-get0`, `abi-set4` (one
//! call alone: fmi2DoStep; fmi2GetReal of 26, 1 or 0 outputs already computed;
//! fmi2SetReal of the 4 track inputs), `me-axles`, `me-harmonic`, `me-random` (the
//! library's `Coach::set_continuous_states` + `Coach::derivatives` of all states on each
//! track source, the Model Exchange pair without the C ABI), `lib-step` (`Simulator::step` + `outputs`), `lib-ride`
//! (`RideDrive::step` on the random rail at 200 km/h), `kernel-<path>-held` and
//! `kernel-<path>-ramp` (`Discrete::step_on` + `outputs_on` on the path sse2, avx2 or
//! avx512f, with zero inputs or four ramped axle inputs; `-step` or `-outputs` appended
//! times only that half). `RAILRIDE_LIB=path` loads another
//! build of the library for the `abi-*` scenarios (an earlier commit's, to compare).

#[path = "common/fmi_api.rs"]
#[allow(dead_code)]
mod fmi_api;

use std::hint::black_box;

use fmi_api::{Api, Component, vr};
use railride::coach::{Coach, IntegerParameter, N_CONTINUOUS_STATES as N_STATES};
use railride::ride::RideDrive;
use railride::sim::discrete::{Discrete, Key, PaddedState};
use railride::sim::kernel::{Kernel, Path};
use railride::sim::{CoachSystem, NU, NY, Operating, Simulator};
use railride::track::{AxleOffsets, TrackQuality, TrackSource, TrackSpectrum};

const H: f64 = 1e-3;
const WARM_UP: usize = 1000;

struct Abi {
    api: Api,
    c: Component,
    t: f64,
    read: Vec<u32>,
    y: Vec<f64>,
    eta: [u32; 4],
}

impl Abi {
    fn new(read: Vec<u32>, c: Component, api: Api) -> Self {
        let y = vec![0.0; read.len()];
        let eta = [1, 2, 3, 4].map(|j| vr(&format!("track.eta_{j}")));
        Self {
            api,
            c,
            t: 0.0,
            read,
            y,
            eta,
        }
    }

    #[inline(always)]
    fn step(&mut self, set_inputs: bool, k: usize) {
        let e = [1e-3, 0.9e-3, 0.8e-3, 0.7e-3].map(|v| v * (1 + k % 7) as f64);
        // SAFETY: a live, initialized instance; arrays of the lengths passed.
        unsafe {
            if set_inputs {
                assert_eq!(
                    (self.api.set_real)(self.c, self.eta.as_ptr(), 4, e.as_ptr()),
                    0
                );
            }
            assert_eq!((self.api.do_step)(self.c, self.t, H, 1), 0);
            let n = self.read.len();
            assert_eq!(
                (self.api.get_real)(self.c, self.read.as_ptr(), n, self.y.as_mut_ptr()),
                0
            );
        }
        self.t += H;
    }
}

#[inline(never)]
fn measured_abi_step(abi: &mut Abi, set_inputs: bool, k: usize) {
    abi.step(set_inputs, k);
}

#[inline(never)]
fn measured_abi_call(abi: &mut Abi, which: &str, nvr: usize, k: usize) {
    let e = [1e-3, 0.9e-3, 0.8e-3, 0.7e-3].map(|v| v * (1 + k % 7) as f64);
    // SAFETY: a live, initialized instance; arrays of the lengths passed.
    unsafe {
        match which {
            "abi-dostep" => {
                assert_eq!((abi.api.do_step)(abi.c, abi.t, H, 1), 0);
                abi.t += H;
            }
            "abi-set4" => {
                assert_eq!(
                    (abi.api.set_real)(abi.c, abi.eta.as_ptr(), 4, e.as_ptr()),
                    0
                )
            }
            _ => assert_eq!(
                (abi.api.get_real)(abi.c, abi.read.as_ptr(), nvr, abi.y.as_mut_ptr()),
                0
            ),
        }
    }
}

#[inline(never)]
fn measured_kernel(
    disc: &Discrete,
    kernel: Kernel,
    part: &str,
    x: &mut PaddedState,
    u: &[f64; NU],
    du: Option<&[f64; NU]>,
    y: &mut [f64; NY],
) {
    if part != "outputs" {
        disc.step_on(kernel, x, black_box(u), du);
    }
    if part != "step" {
        disc.outputs_on(kernel, black_box(x), u, y);
    }
}

#[inline(never)]
fn measured_me_pair(coach: &mut Coach, x: &mut [f64; N_STATES], dx: &mut [f64; N_STATES]) {
    coach.set_continuous_states(black_box(&x[..])).unwrap();
    coach.derivatives(&mut dx[..]).unwrap();
    // an explicit Euler walk of 10 us: new states on every call
    for (xi, di) in x.iter_mut().zip(dx.iter()) {
        *xi += 1e-5 * di;
    }
}

#[inline(never)]
fn measured_lib_step(sim: &mut Simulator, k: usize) -> f64 {
    sim.set_linear_input(0, 1e-3 * (k % 7) as f64);
    sim.step(H).unwrap();
    sim.outputs()[0]
}

#[inline(never)]
fn measured_lib_ride(drive: &mut RideDrive, sim: &mut Simulator, speed_m_per_s: f64) {
    drive.step(sim, speed_m_per_s, (0.0, 0.0), H).unwrap();
}

fn all_outputs() -> Vec<u32> {
    railride::fmi::variables::table()
        .iter()
        .filter(|v| {
            matches!(
                v.binding,
                railride::fmi::variables::Binding::Output(railride::coach::Observable::Sim(_))
            )
        })
        .map(|v| v.vr)
        .collect()
}

fn comfort_outputs() -> Vec<u32> {
    let mut names: Vec<String> = ["C", "B1", "B2"]
        .iter()
        .flat_map(|p| ["aw", "rms5", "N_MV", "N_gauss"].map(|s| format!("comfort.{s}_{p}")))
        .collect();
    names.sort_by_key(|n| vr(n));
    names.iter().map(|n| vr(n)).collect()
}

/// With `RAILRIDE_TIME=bursts`, the minimum wall-clock time per step over that many
/// bursts of `n` steps (short bursts fit between the scheduler's preemptions on a
/// loaded machine, so the minimum approaches the unloaded time); else `n` steps.
/// Each burst is followed by a chain of 1,000 dependent additions, whose minimum gives
/// the clock period in the same run (the clock of a shared host varies): the time per
/// step is also printed in those periods, taking 2 cycles per dependent addition on the
/// cores with AVX-512 FP16 (Sapphire Rapids and later: the fast adder) and 4 on older
/// ones.
fn run(n: usize, mut step: impl FnMut(usize)) {
    match std::env::var("RAILRIDE_TIME") {
        Ok(bursts) => {
            let bursts: usize = bursts.parse().expect("a burst count");
            let (mut best, mut add) = (f64::INFINITY, f64::INFINITY);
            let mut a = black_box(1.0f64);
            for b in 0..bursts {
                let start = std::time::Instant::now();
                for k in 0..n {
                    step(b * n + k);
                }
                best = best.min(start.elapsed().as_secs_f64());
                let start = std::time::Instant::now();
                for _ in 0..1000 {
                    a += 1e-300;
                }
                add = add.min(start.elapsed().as_secs_f64() / 1000.0);
                a = black_box(a);
            }
            let per_step = best / n as f64;
            let cycles_per_add = if fast_adder() { 2.0 } else { 4.0 };
            println!(
                "{:.1} ns per step, {:.0} cycles at {:.2} GHz (minimum over {bursts} bursts of {n})",
                per_step * 1e9,
                per_step / add * cycles_per_add,
                cycles_per_add / add / 1e9
            );
        }
        Err(_) => {
            for k in 0..n {
                step(k);
            }
        }
    }
}

/// Whether the core has the 2-cycle floating-point adder (Sapphire Rapids and later,
/// told apart by AVX-512 FP16).
fn fast_adder() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx512fp16")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let scenario = args.get(1).map(String::as_str).unwrap_or("abi-step");
    let n: usize = args
        .get(2)
        .map_or(2000, |s| s.parse().expect("a step count"));
    let lib = || {
        Api::load(&fmi_api::library_path(
            std::env::var("RAILRIDE_LIB").ok().as_deref(),
        ))
    };
    match scenario {
        "abi-step" | "abi-set-step" => {
            let api = lib();
            let c = api.initialized();
            let mut abi = Abi::new(all_outputs(), c, api);
            let set = scenario == "abi-set-step";
            for k in 0..WARM_UP {
                abi.step(set, k);
            }
            run(n, |k| measured_abi_step(&mut abi, set, k));
            black_box(&abi.y);
        }
        "abi-dostep" | "abi-get26" | "abi-get1" | "abi-get0" | "abi-set4" => {
            // one C ABI call alone: fmi2DoStep (the statistics still read the outputs),
            // fmi2GetReal of 26, 1 or 0 outputs of a step already read (no kernel),
            // fmi2SetReal of the 4 track inputs (no step)
            let api = lib();
            let c = api.initialized();
            let mut abi = Abi::new(all_outputs(), c, api);
            for k in 0..WARM_UP {
                abi.step(false, k);
            }
            let nvr = match scenario {
                "abi-get26" => 26,
                "abi-get1" => 1,
                _ => 0,
            };
            let which = scenario.to_string();
            run(n, |k| measured_abi_call(&mut abi, &which, nvr, k));
            black_box(&abi.y);
        }
        "abi-ride" => {
            let api = lib();
            let c = api.instantiate_cs();
            let speed = 200.0 / 3.6;
            // SAFETY: a live instance; one value each.
            unsafe {
                assert_eq!((api.set_integer)(c, &vr("track.source"), 1, &4), 0);
                assert_eq!((api.set_real)(c, &vr("vehicle.speed"), 1, &speed), 0);
                assert_eq!((api.enter)(c), 0);
                assert_eq!((api.exit)(c), 0);
            }
            let mut abi = Abi::new(comfort_outputs(), c, api);
            for k in 0..WARM_UP {
                abi.step(false, k);
            }
            run(n, |k| measured_abi_step(&mut abi, false, k));
            black_box(&abi.y);
        }
        "lib-step" => {
            let v = railride::Vehicle::new(&railride::VehicleParams::default()).unwrap();
            let mut sim = Simulator::new(v, 0.15, H).unwrap();
            let mut sum = 0.0;
            for k in 0..WARM_UP {
                sum += warm_lib_step(&mut sim, k);
            }
            run(n, |k| sum += measured_lib_step(&mut sim, k));
            black_box(sum);
        }
        "lib-ride" => {
            let params = railride::VehicleParams::default();
            let v = railride::Vehicle::new(&params).unwrap();
            let axles = AxleOffsets::from_params(&params);
            let spectrum = TrackSpectrum::ore_b176(TrackQuality::Low);
            let source = TrackSource::random(spectrum, 1, &axles).unwrap();
            let mut drive = RideDrive::new(axles, source);
            let mut sim = Simulator::new(v, 0.15, H).unwrap();
            drive.place(&mut sim, 0.0).unwrap();
            sim.settle();
            let speed = 200.0 / 3.6;
            for _ in 0..WARM_UP {
                drive.step(&mut sim, speed, (0.0, 0.0), H).unwrap();
            }
            run(n, |_| measured_lib_ride(&mut drive, &mut sim, speed));
            black_box(drive.comfort().unwrap()[0].n_gauss());
        }
        "me-axles" | "me-harmonic" | "me-random" => {
            // Model Exchange without the C ABI: Coach::set_continuous_states +
            // Coach::derivatives of all states, the pair a solver calls
            let source = match scenario {
                "me-axles" => 1,
                "me-harmonic" => 3,
                _ => 4,
            };
            let mut coach = Coach::new_continuous();
            coach
                .set_integers([(IntegerParameter::TrackSource, source)])
                .unwrap();
            coach.start().unwrap();
            coach.event_update().unwrap();
            let mut x = [0.0; N_STATES];
            let mut dx = [0.0; N_STATES];
            coach.continuous_states(&mut x).unwrap();
            for _ in 0..WARM_UP {
                measured_me_pair(&mut coach, &mut x, &mut dx);
            }
            run(n, |_| measured_me_pair(&mut coach, &mut x, &mut dx));
            black_box(&dx);
        }
        kernel if kernel.starts_with("kernel-") => {
            // kernel-<path>-held (zero inputs) or kernel-<path>-ramp (4 ramped axles)
            let parts: Vec<&str> = kernel.split('-').collect();
            let path = Path::ALL
                .into_iter()
                .find(|p| p.name() == parts[1])
                .unwrap_or_else(|| panic!("no kernel path {}", parts[1]));
            let kernel = Kernel::new(path).unwrap_or_else(|| panic!("{} unsupported", parts[1]));
            let v = railride::Vehicle::new(&railride::VehicleParams::default()).unwrap();
            let op = Operating {
                zeta_c: 0.15,
                damping_factor: [1.0, 1.0],
            };
            let disc = Discrete::new(
                &CoachSystem::new(&v, op),
                Key::new(H, op.zeta_c, op.damping_factor),
            );
            let (u, du) = match parts[2] {
                "held" => ([0.0; NU], None),
                _ => (
                    [1e-3, 0.9e-3, 0.8e-3, 0.7e-3, 0.0, 0.0],
                    Some([2e-2, -1e-2, 3e-2, 1e-2, 0.0, 0.0]),
                ),
            };
            let mut x = PaddedState::default();
            let mut y = [0.0; NY];
            let part = parts.get(3).copied().unwrap_or("both");
            run(n, |_| {
                measured_kernel(&disc, kernel, part, &mut x, &u, du.as_ref(), &mut y)
            });
            black_box(y);
        }
        "clock" => {
            // 4000 dependent additions per step (2 or 4 cycles each, see `run`): the
            // time per step / 4000 is one addition's latency
            let mut a = black_box(1.0f64);
            run(n, |_| {
                for _ in 0..4000 {
                    a += 1e-300;
                }
            });
            black_box(a);
        }
        other => panic!("unknown scenario {other}"),
    }
}

/// The warm-up of `lib-step` (not counted: the first step computes the discretisation).
fn warm_lib_step(sim: &mut Simulator, k: usize) -> f64 {
    sim.set_linear_input(0, 1e-3 * (k % 7) as f64);
    sim.step(H).unwrap();
    sim.outputs()[0]
}
