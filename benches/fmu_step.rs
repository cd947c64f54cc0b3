//! FMU stepping through the C ABI and the stepping kernel alone.
//!
//! `cargo bench --bench fmu_step` prints, per step, the median (and best) of 9 runs of
//! 300,000 steps and the median (and best) of 1,001 bursts of 500 steps: on a machine
//! shared with other work a burst of about 0.1 ms mostly runs between two preemptions,
//! so the burst median stays near the unloaded time when the run median does not. The
//! rides (which include the instance's set-up) are medians of 9 whole rides, plus the
//! set-up and the steps' burst median added up. It prints:
//!
//! - the machine: CPU features, the kernel path the library chose, the load average,
//!   and the core clock estimated from a chain of dependent additions;
//! - the kernel alone (`Discrete::step` + `outputs`) on every instruction-set path
//!   the CPU supports, with held zero inputs (the `fmi2DoStep` line's case) and with
//!   four ramped axle inputs (the random rail's case), and its multiply-adds per step and per
//!   cycle;
//! - the library's `Simulator::step` + `outputs`, and the ride through `RideDrive`;
//! - through the C ABI (the release library loaded with libloading, as a host would):
//!   `fmi2DoStep` + `fmi2GetReal` of the 26 outputs, the same after `fmi2SetReal` of
//!   the 4 track inputs, steps that need a new discretisation, and the 5-minute ride
//!   on the random rail (`track.source = random`, 300,000 steps of 1 ms, the 12
//!   comfort outputs read every step) at 200 and 300 km/h.
//!
//! With `RAILRIDE_BENCH_BEFORE=/path/to/librailride.so` the C ABI lines also run on that
//! library (an earlier build, e.g. main's), interleaved with this one, so that before
//! and after come from the same run on the same machine load. A library of another
//! variable table (before Model Exchange added its states, for one) refuses this build's
//! GUID: give it its own with `RAILRIDE_BENCH_BEFORE_GUID` (the `guid` attribute of its
//! modelDescription.xml).

#[path = "common/fmi_api.rs"]
mod fmi_api;

use std::hint::black_box;
use std::time::Instant;

use fmi_api::{Api, vr};
use railride::coach::Observable;
use railride::fmi::variables::{Binding, table};
use railride::sim::discrete::{Discrete, Key, PaddedState};
use railride::sim::kernel::Kernel;
use railride::sim::{CoachSystem, NU, NY, Operating, Simulator};

const H: f64 = 1e-3;
/// Runs per figure; the median is reported.
const RUNS: usize = 9;

/// Median and best of `RUNS` wall-clock times [s] of `f`, plus `f`'s last result.
fn timed<R>(mut f: impl FnMut() -> R) -> (f64, f64, R) {
    let mut times = Vec::with_capacity(RUNS);
    let mut last = None;
    for _ in 0..RUNS {
        let start = Instant::now();
        last = Some(black_box(f()));
        times.push(start.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    (times[RUNS / 2], times[0], last.expect("RUNS > 0"))
}

/// Steps per burst and bursts of the burst figures.
const BURST: usize = 500;
const BURSTS: usize = 1001;

/// Times per step [s] of `run(k)`, which runs k steps: median and best over `RUNS` runs
/// of `n` steps, and median and best over `BURSTS` bursts of `BURST` steps. A burst
/// (about 0.1 ms) fits between the scheduler's preemptions, so on a machine shared with
/// other work most bursts run undisturbed and their median stays near the unloaded
/// time, where a run of 300,000 steps (tens of ms) is preempted several times.
struct PerStep {
    runs: (f64, f64),
    bursts: (f64, f64),
}

fn per_step(n: usize, mut run: impl FnMut(usize)) -> PerStep {
    let (median, best, _) = timed(|| run(n));
    let mut times: Vec<f64> = (0..BURSTS)
        .map(|_| {
            let start = Instant::now();
            run(BURST);
            start.elapsed().as_secs_f64() / BURST as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    PerStep {
        runs: (median / n as f64, best / n as f64),
        bursts: (times[BURSTS / 2], times[0]),
    }
}

impl std::fmt::Display for PerStep {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{:.1} ns per step (best {:.1}); in bursts of {BURST}: {:.1} ns (best {:.1})",
            self.runs.0 * 1e9,
            self.runs.1 * 1e9,
            self.bursts.0 * 1e9,
            self.bursts.1 * 1e9
        )
    }
}

fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

/// The core clock [GHz] from a chain of dependent double additions: the minimum over
/// short bursts (so that preemption on a loaded machine does not count), at 2 cycles per
/// addition on the cores with AVX-512 FP16 (Sapphire Rapids and later: the fast adder)
/// and 4 on the older ones.
fn clock_ghz() -> (f64, f64) {
    let mut best = f64::INFINITY;
    let mut a = black_box(1.0f64);
    for _ in 0..300 {
        let start = Instant::now();
        for _ in 0..10_000 {
            a += 1e-300;
        }
        best = best.min(start.elapsed().as_secs_f64() / 10_000.0);
        a = black_box(a);
    }
    let cycles = if is_x86("avx512fp16") { 2.0 } else { 4.0 };
    (best * 1e9, cycles / best / 1e9)
}

/// Prints the machine line and the clock line; returns the clock [GHz].
fn machine() -> f64 {
    let features: Vec<&str> = [
        ("sse2", cfg!(target_arch = "x86_64")),
        ("avx", is_x86("avx")),
        ("avx2", is_x86("avx2")),
        ("fma", is_x86("fma")),
        ("avx512f", is_x86("avx512f")),
        ("avx512dq", is_x86("avx512dq")),
        ("avx512vl", is_x86("avx512vl")),
        ("avx512fp16", is_x86("avx512fp16")),
    ]
    .into_iter()
    .filter_map(|(name, has)| has.then_some(name))
    .collect();
    let supported: Vec<&str> = Kernel::supported()
        .iter()
        .map(|k| k.path().name())
        .collect();
    println!(
        "machine: CPU features {}; kernel paths {}, the library uses {}; load average {}",
        features.join(" "),
        supported.join(" "),
        Kernel::best().path().name(),
        load_average()
    );
    let (add_ns, ghz) = clock_ghz();
    println!(
        "clock: a dependent double addition takes {add_ns:.3} ns, {} cycles on this core: \
         {ghz:.2} GHz",
        if is_x86("avx512fp16") { 2 } else { 4 }
    );
    ghz
}

fn is_x86(feature: &str) -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        match feature {
            "avx" => std::arch::is_x86_feature_detected!("avx"),
            "avx2" => std::arch::is_x86_feature_detected!("avx2"),
            "fma" => std::arch::is_x86_feature_detected!("fma"),
            "avx512f" => std::arch::is_x86_feature_detected!("avx512f"),
            "avx512dq" => std::arch::is_x86_feature_detected!("avx512dq"),
            "avx512vl" => std::arch::is_x86_feature_detected!("avx512vl"),
            "avx512fp16" => std::arch::is_x86_feature_detected!("avx512fp16"),
            _ => false,
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        let _ = feature;
        false
    }
}

/// The kernel alone on each path: steps + outputs from a state of the ride. `ghz` is
/// the clock measured in [`machine`], for multiply-adds per cycle.
fn kernel_only(ghz: f64) {
    let v = railride::Vehicle::new(&railride::VehicleParams::default()).unwrap();
    let op = Operating {
        zeta_c: 0.15,
        damping_factor: [1.0, 1.0],
    };
    let disc = Discrete::new(
        &CoachSystem::new(&v, op),
        Key::new(H, op.zeta_c, op.damping_factor),
    );
    let rail = [1e-3, 0.9e-3, 0.8e-3, 0.7e-3, 0.0, 0.0];
    let rates = [2e-2, -1e-2, 3e-2, 1e-2, 0.0, 0.0];
    /// What is measured, the inputs, their rates.
    type Case<'a> = (&'a str, [f64; NU], Option<&'a [f64; NU]>);
    let cases: [Case; 2] = [
        ("held zero inputs", [0.0; NU], None),
        ("4 ramped axle inputs", rail, Some(&rates)),
    ];
    for (what, u, du) in cases {
        let madds = disc.multiply_adds(&u, du);
        for kernel in Kernel::supported() {
            let mut x = PaddedState::default();
            let mut y = [0.0; NY];
            let t = per_step(300_000, |n| {
                for _ in 0..n {
                    disc.step_on(kernel, &mut x, black_box(&u), du);
                    disc.outputs_on(kernel, &x, &u, &mut y);
                }
                black_box(&y);
            });
            println!(
                "kernel {:7} Discrete::step + outputs, {what}: {t} ({madds} multiply-adds, \
                 {:.2} per cycle in the burst median)",
                kernel.path().name(),
                madds as f64 / (t.bursts.0 * 1e9 * ghz)
            );
        }
    }
}

/// The library's stepper alone, for comparison with the C ABI figures.
fn library_only() {
    let v = railride::Vehicle::new(&railride::VehicleParams::default()).unwrap();
    let mut sim = Simulator::new(v, 0.15, H).unwrap();
    let mut sum = 0.0;
    for _ in 0..10_000 {
        sim.step(H).unwrap();
        sum += sim.outputs()[0];
    }
    let mut k = 0usize;
    let t = per_step(300_000, |n| {
        for _ in 0..n {
            sim.set_linear_input(0, 1e-3 * (k % 7) as f64);
            sim.step(H).unwrap();
            sum += sim.outputs()[0];
            k += 1;
        }
    });
    black_box(sum);
    println!("library Simulator::step + outputs (no C ABI): {t}");
}

/// A 5 minute ride at 1 kHz through the library: the FMU's own stepping code.
fn library_ride(speed_m_per_s: f64) {
    use railride::ride::RideDrive;
    use railride::track::{AxleOffsets, TrackQuality, TrackSource, TrackSpectrum};
    let params = railride::VehicleParams::default();
    let start = || {
        let v = railride::Vehicle::new(&params).unwrap();
        let axles = AxleOffsets::from_params(&params);
        let spectrum = TrackSpectrum::ore_b176(TrackQuality::Low);
        let source = TrackSource::random(spectrum, 1, &axles).unwrap();
        let mut drive = RideDrive::new(axles, source);
        let mut sim = Simulator::new(v, 0.15, H).unwrap();
        drive.place(&mut sim, 0.0).unwrap();
        sim.settle();
        (drive, sim)
    };
    let (median, best, n_mv) = timed(|| {
        let (mut drive, mut sim) = start();
        for _ in 0..300_000 {
            drive.step(&mut sim, speed_m_per_s, (0.0, 0.0), H).unwrap();
        }
        drive.comfort().unwrap()[0].n_mv()
    });
    let (mut drive, mut sim) = start();
    let bursts = per_step(BURST, |n| {
        for _ in 0..n {
            drive.step(&mut sim, speed_m_per_s, (0.0, 0.0), H).unwrap();
        }
    });
    println!(
        "ride {:.0} km/h, library RideDrive + Simulator, random rail + comfort statistics, \
         300,000 steps: {median:.4} s (best {best:.4}, N_MV_C {n_mv:.3}); steps in bursts \
         of {BURST}: {:.1} ns (best {:.1})",
        speed_m_per_s * 3.6,
        bursts.bursts.0 * 1e9,
        bursts.bursts.1 * 1e9
    );
}

/// The C ABI figures of one library build, each line prefixed with `label`.
struct AbiBench {
    label: &'static str,
    api: Api,
}

impl AbiBench {
    /// fmi2DoStep + fmi2GetReal (all outputs), after fmi2SetReal of the four track inputs
    /// when `set_inputs`. The warm-up sets them in either case, as main's bench did, so
    /// that the plain steps run with those inputs held (not zero, which the kernel
    /// skips).
    fn step_and_read(&self, set_inputs: bool) -> PerStep {
        let api = &self.api;
        let c = api.initialized();
        let outputs: Vec<u32> = table()
            .iter()
            .filter(|v| matches!(v.binding, Binding::Output(Observable::Sim(_))))
            .map(|v| v.vr)
            .collect();
        let eta: Vec<u32> = (1..=4).map(|j| vr(&format!("track.eta_{j}"))).collect();
        let mut y = vec![0.0; outputs.len()];
        let mut t = 0.0;
        let e = [1e-3, 0.9e-3, 0.8e-3, 0.7e-3];
        let mut run = |n: usize, set_inputs: bool| {
            // SAFETY: a live, initialized instance; arrays of the lengths passed.
            unsafe {
                for _ in 0..n {
                    if set_inputs {
                        (api.set_real)(c, eta.as_ptr(), 4, e.as_ptr());
                    }
                    (api.do_step)(c, t, H, 1);
                    (api.get_real)(c, outputs.as_ptr(), outputs.len(), y.as_mut_ptr());
                    t += H;
                }
            }
            black_box(&y);
        };
        run(10_000, true); // warm-up, first discretisation
        let times = per_step(300_000, |n| run(n, set_inputs));
        // SAFETY: the live instance, freed once.
        unsafe { (api.free)(c) };
        times
    }

    fn plain(&self) {
        println!(
            "{}fmi2DoStep + fmi2GetReal(26 outputs), h = 1 ms: {}",
            self.label,
            self.step_and_read(false)
        );
    }

    fn with_inputs(&self) {
        let t = self.step_and_read(true);
        println!(
            "{}fmi2SetReal(4 inputs) + fmi2DoStep + fmi2GetReal(26 outputs): {t}; 300,000 \
             steps (5 min at 1 kHz): {:.4} s",
            self.label,
            t.runs.0 * 300_000.0
        );
    }

    /// Steps that need a new discretisation (a new damping factor or step size every
    /// step), against two alternating damping factors that are always cached.
    fn rediscretisation(&self) {
        let api = &self.api;
        let c = api.initialized();
        let factor = vr("suspension.damping_factor_1");
        let outputs: Vec<u32> = table()
            .iter()
            .filter(|v| matches!(v.binding, Binding::Output(Observable::Sim(_))))
            .map(|v| v.vr)
            .collect();
        let mut y = vec![0.0; outputs.len()];
        let mut t = 0.0;
        let m = 300;
        // SAFETY: a live, initialized instance; arrays of the lengths passed.
        unsafe {
            let start = Instant::now();
            for k in 0..m {
                let f = 1.0 + 1e-3 * (k + 1) as f64;
                (api.set_real)(c, &factor, 1, &f);
                (api.do_step)(c, t, H, 1);
                (api.get_real)(c, outputs.as_ptr(), outputs.len(), y.as_mut_ptr());
                t += H;
            }
            let miss = start.elapsed().as_secs_f64() / m as f64;
            let mut k = 0usize;
            let alternating = per_step(20_000, |n| {
                for _ in 0..n {
                    let f = if k.is_multiple_of(2) { 0.5 } else { 1.5 };
                    (api.set_real)(c, &factor, 1, &f);
                    (api.do_step)(c, t, H, 1);
                    (api.get_real)(c, outputs.as_ptr(), outputs.len(), y.as_mut_ptr());
                    t += H;
                    k += 1;
                }
            });
            let start = Instant::now();
            for k in 0..m {
                let hk = H * (1.0 + 1e-4 * (k + 1) as f64);
                (api.do_step)(c, t, hk, 1);
                t += hk;
            }
            let new_step = start.elapsed().as_secs_f64() / m as f64;
            (api.free)(c);
            println!(
                "{}step with a new damping factor (re-discretisation): {:.1} us per step; \
                 with a new step size: {:.1} us; alternating two cached damping factors: {}",
                self.label,
                miss * 1e6,
                new_step * 1e6,
                alternating
            );
        }
    }

    /// The 5-minute ride through the C ABI: instantiate, track.source = random, speed,
    /// initialize, 300,000 x (fmi2DoStep + fmi2GetReal of the 12 comfort outputs).
    fn ride(&self, kmh: f64) {
        let api = &self.api;
        let read: Vec<u32> = table()
            .iter()
            .filter(|v| {
                matches!(v.binding, Binding::Output(Observable::Comfort(..)))
                    || v.name.starts_with("comfort.aw_")
            })
            .map(|v| v.vr)
            .collect();
        assert_eq!(read.len(), 12);
        assert_eq!(table()[read[4] as usize].name, "comfort.N_MV_C");
        let mut r = vec![0.0; read.len()];
        let speed: f64 = kmh / 3.6;
        let start = || {
            let c = api.instantiate_cs();
            // SAFETY: the FMI calling sequence on a live instance with valid pointers.
            unsafe {
                assert_eq!((api.set_integer)(c, &vr("track.source"), 1, &4), 0);
                assert_eq!((api.set_real)(c, &vr("vehicle.speed"), 1, &speed), 0);
                assert_eq!((api.enter)(c), 0);
                assert_eq!((api.exit)(c), 0);
            }
            c
        };
        let steps = |c, t: &mut f64, n: usize, r: &mut [f64]| {
            // SAFETY: a live, initialized instance; arrays of the lengths passed.
            unsafe {
                for _ in 0..n {
                    (api.do_step)(c, *t, H, 1);
                    (api.get_real)(c, read.as_ptr(), read.len(), r.as_mut_ptr());
                    *t += H;
                }
            }
        };
        let (median, best, n_mv) = timed(|| {
            let c = start();
            steps(c, &mut 0.0, 300_000, &mut r);
            // SAFETY: the live instance, freed once.
            unsafe { (api.free)(c) };
            r[4]
        });
        // the same ride's steps in short bursts, and its set-up alone
        let (setup, _, _) = timed(|| {
            let c = start();
            // SAFETY: the live instance, freed once.
            unsafe { (api.free)(c) };
        });
        let c = start();
        let mut t = 0.0;
        steps(c, &mut t, 1000, &mut r);
        let bursts = per_step(BURST, |n| steps(c, &mut t, n, &mut r));
        // SAFETY: the live instance, freed once.
        unsafe { (api.free)(c) };
        println!(
            "{}ride {kmh:.0} km/h through the C ABI (instantiate, track.source = random, \
             300,000 x fmi2DoStep + fmi2GetReal of 12 comfort outputs): {median:.4} s \
             (best {best:.4}, N_MV_C {n_mv:.3}); set-up {:.2} ms + 300,000 steps at the \
             burst median {:.1} ns = {:.4} s",
            self.label,
            setup * 1e3,
            bursts.bursts.0 * 1e9,
            setup + 300_000.0 * bursts.bursts.0
        );
    }
}

fn main() {
    let ghz = machine();
    kernel_only(ghz);
    library_only();
    library_ride(200.0 / 3.6);
    library_ride(300.0 / 3.6);
    let mut builds = vec![AbiBench {
        label: "",
        api: Api::load(&fmi_api::library_path(None)),
    }];
    if let Ok(before) = std::env::var("RAILRIDE_BENCH_BEFORE") {
        builds.push(AbiBench {
            label: "BEFORE ",
            api: match std::env::var("RAILRIDE_BENCH_BEFORE_GUID") {
                Ok(guid) => Api::load_with_guid(&fmi_api::library_path(Some(&before)), guid),
                Err(_) => Api::load(&fmi_api::library_path(Some(&before))),
            },
        });
    }
    for b in &builds {
        b.plain();
    }
    for b in &builds {
        b.with_inputs();
    }
    for b in &builds {
        b.rediscretisation();
    }
    for kmh in [200.0, 300.0] {
        for b in &builds {
            b.ride(kmh);
        }
    }
}
