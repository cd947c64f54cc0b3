//! Every instruction-set path of the step kernel gives the same bits, and the same bits
//! as a plain scalar loop over the dense matrices in the kernel's summation order (the
//! order the kernel had before it was vectorised across row blocks).
//!
//! `cargo test --release --test kernel_paths -- --nocapture` prints which paths ran. The
//! test fails when the CPU lists a feature (in /proc/cpuinfo on Linux) whose path the
//! library does not offer, so a path cannot silently drop out, and when the disassembly
//! of a wide path shows narrow registers or a fused multiply-add. With
//! `RAILRIDE_KERNEL=sse2` (or `avx2`) the library steps on that narrower path by
//! default, so that every other test (the golden traces too) can run on it.

use nalgebra::DMatrix;
use railride::model::points::Point;
use railride::sim::discrete::{CACHE_SIZE, Cache, Discrete, Key, PaddedState, discretise_dense};
use railride::sim::kernel::{Kernel, Path};
use railride::sim::system::{N_FILTER, N_VEHICLE};
use railride::sim::{CoachSystem, NU, NX, NY, Operating, Output, Simulator};
use railride::track::rng::Xoshiro256StarStar;
use railride::{Vehicle, VehicleParams};

/// The step sizes of one full cache.
const STEPS_S: [f64; CACHE_SIZE] = [1e-4, 2.5e-4, 5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 0.1];

/// The CPU's feature flags as the kernel names them, from /proc/cpuinfo where there is
/// one (independent of the library's detection), else from std's detection.
fn cpu_has(feature: &str) -> bool {
    match std::fs::read_to_string("/proc/cpuinfo") {
        Ok(info) => info
            .lines()
            .find(|l| l.starts_with("flags"))
            .is_some_and(|l| l.split_whitespace().any(|f| f == feature)),
        Err(_) => Path::ALL
            .into_iter()
            .find(|p| p.name() == feature)
            .is_some_and(Path::is_supported),
    }
}

#[test]
fn every_path_the_cpu_has_is_offered_and_the_best_one_is_used() {
    let supported = Kernel::supported();
    let names: Vec<&str> = supported.iter().map(|k| k.path().name()).collect();
    println!(
        "kernel paths on this CPU: {names:?}, used: {}",
        Kernel::best().path().name()
    );
    assert_eq!(supported[0].path(), Path::Baseline);
    if cfg!(target_arch = "x86_64") {
        for path in [Path::Avx2, Path::Avx512] {
            assert_eq!(
                Kernel::new(path).is_some(),
                cpu_has(path.name()),
                "the CPU flags and the library disagree on {}",
                path.name()
            );
        }
    } else {
        assert_eq!(supported.len(), 1, "only the baseline off x86-64");
    }
    // RAILRIDE_KERNEL asks for a narrower path (to run the other tests on it)
    if std::env::var_os("RAILRIDE_KERNEL").is_none() {
        assert_eq!(Kernel::best(), *supported.last().unwrap());
    }
}

struct Random(Xoshiro256StarStar);

impl Random {
    fn unit(&mut self) -> f64 {
        (self.0.next_u64() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    }
    /// A value of about `scale`, sometimes exactly zero, of either sign, with the
    /// magnitude spread over six decades.
    fn value(&mut self, scale: f64) -> f64 {
        match self.0.next_u64() % 16 {
            0 => 0.0,
            1 => -0.0,
            _ => scale * self.unit() * 10f64.powf(3.0 * self.unit()),
        }
    }
}

/// x' = Phi x + Gamma0 u (+ Gamma1 du), row by row: vehicle columns, the row's own
/// filter columns, the non-zero inputs, the rates.
fn reference_step(
    (phi, g0, g1): &(DMatrix<f64>, DMatrix<f64>, DMatrix<f64>),
    x: &[f64; NX],
    u: &[f64; NU],
    du: Option<&[f64; NU]>,
) -> [f64; NX] {
    let mut next = [0.0; NX];
    for (i, out) in next.iter_mut().enumerate() {
        let mut acc = 0.0;
        for j in 0..N_VEHICLE {
            acc += phi[(i, j)] * x[j];
        }
        if i >= N_VEHICLE {
            let z0 = N_VEHICLE + (i - N_VEHICLE) / N_FILTER * N_FILTER;
            for j in z0..z0 + N_FILTER {
                acc += phi[(i, j)] * x[j];
            }
        }
        for j in (0..NU).filter(|j| u[*j] != 0.0) {
            acc += g0[(i, j)] * u[j];
        }
        if let Some(du) = du {
            for j in 0..NU {
                acc += g1[(i, j)] * du[j];
            }
        }
        *out = acc;
    }
    next
}

/// y = C x + D u, row by row: the vehicle columns and the non-zero inputs whose column
/// is not all zero in the row's block of outputs ([`Discrete::output_block`]; zero
/// products within such a column are added: they matter for a non-finite state, where
/// 0 x inf is NaN), and for a weighted acceleration its filter's dot product.
// matrix indices (i, j) address several arrays at once here
#[allow(clippy::needless_range_loop)]
fn reference_outputs(sys: &CoachSystem, x: &[f64; NX], u: &[f64; NU]) -> [f64; NY] {
    let in_block = |i: usize, m: &DMatrix<f64>, j: usize| {
        let block = Discrete::output_block(i);
        (0..NY).any(|r| Discrete::output_block(r) == block && m[(r, j)] != 0.0)
    };
    let mut y = [0.0; NY];
    for (i, out) in y.iter_mut().enumerate() {
        let mut acc = 0.0;
        for j in 0..N_VEHICLE {
            if in_block(i, &sys.c, j) {
                acc += sys.c[(i, j)] * x[j];
            }
        }
        for j in 0..NU {
            if in_block(i, &sys.d, j) && u[j] != 0.0 {
                acc += sys.d[(i, j)] * u[j];
            }
        }
        if (3..6).contains(&i) {
            let z0 = N_VEHICLE + (i - 3) * N_FILTER;
            acc += (z0..z0 + N_FILTER)
                .map(|j| sys.c[(i, j)] * x[j])
                .sum::<f64>();
        }
        *out = acc;
    }
    y
}

/// Panics naming the first element whose bits differ (any NaN equals any NaN: which of
/// two NaN operands an addition returns is the compiler's choice, so NaN payloads are
/// not specified).
fn assert_bits<const N: usize>(got: &[f64; N], want: &[f64; N], what: &str) {
    let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
    if let Some(i) = (0..N).find(|i| !same(got[*i], want[*i])) {
        panic!(
            "{what}: element {i} is {:e}, the scalar loop gives {:e}",
            got[i], want[i]
        );
    }
}

#[test]
fn every_path_gives_the_bits_of_the_scalar_loop() {
    let vehicle = Vehicle::new(&VehicleParams::default()).unwrap();
    let kernels = Kernel::supported();
    let mut rng = Random(Xoshiro256StarStar::seed_from_u64(13));
    let mut compared = 0usize;
    for damping_factor in [[1.0, 1.0], [0.3, 2.0], [0.0, 0.0]] {
        let op = Operating {
            zeta_c: 0.15,
            damping_factor,
        };
        let sys = CoachSystem::new(&vehicle, op);
        let mut cache = Cache::default();
        for h in STEPS_S {
            cache.get(Key::new(h, op.zeta_c, damping_factor), || sys.clone());
        }
        assert_eq!(cache.computed, CACHE_SIZE as u64);
        for h in STEPS_S {
            let key = Key::new(h, op.zeta_c, damping_factor);
            let disc: &Discrete = cache.get(key, || unreachable!("cached"));
            let dense = discretise_dense(&sys, h);
            for trial in 0..200 {
                // coordinates ~1e-3 m, momenta ~1e3, filter states ~1; inputs ~1e-3 m
                // and ~1e4 N, rates ~1e-2 m/s
                let mut x: [f64; NX] = std::array::from_fn(|i| {
                    rng.value([1e-3, 1e3, 1.0][(i >= 7) as usize + (i >= N_VEHICLE) as usize])
                });
                // a diverged state now and then: the outputs' exact (sparse) fallback
                if trial % 50 == 7 {
                    x[(rng.0.next_u64() % NX as u64) as usize] =
                        [f64::INFINITY, f64::NEG_INFINITY, f64::NAN][trial % 3];
                }
                let u: [f64; NU] = std::array::from_fn(|j| rng.value([1e-3, 1e4][j / 4]));
                let du: [f64; NU] = std::array::from_fn(|j| rng.value([1e-2, 1e5][j / 4]));
                let du = (trial % 2 == 1).then_some(&du);
                let want = reference_step(&dense, &x, &u, du);
                let want_y = reference_outputs(&sys, &x, &u);
                // the weighted accelerations alone, as the comfort statistics take them
                let padded = PaddedState::from_state(&x);
                let weighted = disc.weighted_accelerations(&padded, &u);
                let case = format!("h = {h}, factors {damping_factor:?}, trial {trial}");
                assert_bits(
                    &weighted,
                    &[3, 4, 5].map(|i| want_y[i]),
                    &format!("weighted, {case}"),
                );
                for k in &kernels {
                    let mut next = padded;
                    disc.step_on(*k, &mut next, &u, du);
                    let got = next.to_state();
                    let case = format!(
                        "{} path, h = {h}, factors {damping_factor:?}, trial {trial}",
                        k.path().name()
                    );
                    assert_bits(&got, &want, &format!("step, {case}"));
                    let mut y = [0.0; NY];
                    disc.outputs_on(*k, &padded, &u, &mut y);
                    assert_bits(&y, &want_y, &format!("outputs, {case}"));
                    compared += 1;
                }
            }
        }
    }
    println!("{compared} steps and output sets compared bit for bit");
}

/// A simulator whose outputs are not read after each step computes only the weighted
/// accelerations for the comfort statistics; they, and the outputs when read, are the
/// bits of a simulator whose outputs are read after every step (ramped inputs, damping
/// factors that move, a step size that changes).
#[test]
fn the_weighted_accelerations_alone_are_the_outputs_bits() {
    let vehicle = Vehicle::new(&VehicleParams::default()).unwrap();
    let mut reading = Simulator::new(vehicle.clone(), 0.15, 1e-3).unwrap();
    let mut sparing = Simulator::new(vehicle, 0.15, 1e-3).unwrap();
    let mut rng = Random(Xoshiro256StarStar::seed_from_u64(29));
    let weighted = |y: &[f64; NY]| Point::ALL.map(|p| y[Output::WeightedAcceleration(p).index()]);
    for k in 0..3000 {
        for sim in [&mut reading, &mut sparing] {
            if k % 500 == 0 {
                let f = [1.0, 0.3, 2.0][k / 500 % 3];
                sim.set_damping_factor(0, f).unwrap();
                sim.set_damping_factor_rate(1, [0.0, 5.0, -5.0][k / 500 % 3]);
            }
        }
        let u: [f64; NU] = std::array::from_fn(|j| rng.value([1e-3, 1e4][j / 4]));
        let du: [f64; NU] = std::array::from_fn(|j| rng.value([1e-2, 1e5][j / 4]));
        let h = if k % 700 < 350 { 1e-3 } else { 2.5e-4 };
        for sim in [&mut reading, &mut sparing] {
            for j in 0..NU {
                sim.set_linear_input(j, u[j]);
                sim.set_linear_rate(j, du[j]);
            }
            sim.step(h).unwrap();
        }
        let want = *reading.outputs();
        let case = format!("step {k}");
        assert_bits(&sparing.weighted_accelerations(), &weighted(&want), &case);
        // kept until the state or the inputs change
        assert_bits(&sparing.weighted_accelerations(), &weighted(&want), &case);
        // read now and then: the step after a read computes all outputs at once
        if k % 7 == 3 {
            assert_bits(sparing.outputs(), &want, &case);
        }
    }
}

/// A long trajectory (held, then ramped inputs) stays bit-identical on every path, and
/// the default path (`Discrete::step`) is one of them.
#[test]
fn trajectories_are_bit_identical_on_every_path() {
    let vehicle = Vehicle::new(&VehicleParams::default()).unwrap();
    let op = Operating {
        zeta_c: 0.15,
        damping_factor: [1.0, 1.0],
    };
    let sys = CoachSystem::new(&vehicle, op);
    let disc = Discrete::new(&sys, Key::new(1e-3, op.zeta_c, op.damping_factor));
    let run = |kernel: Option<Kernel>| {
        let mut x = PaddedState::default();
        let mut trace = Vec::new();
        for k in 0..5000 {
            let t = k as f64 * 1e-3;
            let u = [
                1e-3 * (7.0 * t).sin(),
                0.0,
                -2e-3 * (3.0 * t).cos(),
                1e-4,
                0.0,
                5e3,
            ];
            let du = [
                7e-3 * (7.0 * t).cos(),
                0.0,
                6e-3 * (3.0 * t).sin(),
                0.0,
                0.0,
                0.0,
            ];
            let du = (k >= 2500).then_some(&du);
            match kernel {
                Some(kernel) => disc.step_on(kernel, &mut x, &u, du),
                None => disc.step(&mut x, &u, du),
            }
            let mut y = [0.0; NY];
            match kernel {
                Some(kernel) => disc.outputs_on(kernel, &x, &u, &mut y),
                None => disc.outputs(&x, &u, &mut y),
            }
            trace.extend(x.to_state().iter().chain(&y).map(|v| v.to_bits()));
        }
        trace
    };
    let default = run(None);
    assert!(default.iter().any(|b| *b != 0));
    for k in Kernel::supported() {
        assert!(run(Some(k)) == default, "{} path", k.path().name());
    }
}

/// The library's wide instantiations use their registers and no fused multiply-add (a
/// `vfmadd` would round once instead of twice and change the bits): checked in the
/// disassembly of the library this test was built with, where `objdump` is installed.
#[test]
fn the_wide_paths_use_wide_registers_and_no_fused_multiply_add() {
    if !cfg!(all(target_arch = "x86_64", target_os = "linux")) {
        return;
    }
    if cfg!(debug_assertions) {
        // the fast tier's build (opt-level 1) does not vectorise: the registers are the
        // release build's to check (`cargo test --release --test kernel_paths`)
        println!("not an optimised build: disassembly not checked");
        return;
    }
    // the cdylib beside this test binary (target/<profile>/deps), else the one cargo
    // copies up to target/<profile>
    let exe = std::env::current_exe().unwrap();
    let deps = exe.parent().unwrap();
    let lib = [deps, deps.parent().unwrap()]
        .map(|d| d.join("librailride.so"))
        .into_iter()
        .find(|p| p.exists())
        .unwrap_or_else(|| panic!("no librailride.so in {} or above", deps.display()));
    let out = std::process::Command::new("objdump")
        .args(["-d", "-C", "--no-show-raw-insn"])
        .arg(&lib)
        .output();
    let Ok(out) = out.map(|o| String::from_utf8_lossy(&o.stdout).into_owned()) else {
        println!("objdump is not installed: disassembly not checked");
        return;
    };
    for (function, register) in [
        ("step_avx2", "%ymm"),
        ("outputs_avx2", "%ymm"),
        ("step_avx512", "%zmm"),
        ("outputs_avx512", "%zmm"),
    ] {
        let start = format!("<railride::sim::kernel::x86::{function}>:");
        let body: Vec<&str> = out
            .lines()
            .skip_while(|l| !l.ends_with(&start))
            .skip(1)
            .take_while(|l| !l.trim().is_empty())
            .collect();
        assert!(!body.is_empty(), "{function} is not in {}", lib.display());
        let wide = body
            .iter()
            .filter(|l| l.contains("vmulpd") && l.contains(register))
            .count();
        assert!(wide >= 30, "{function}: {wide} vmulpd on {register}");
        let fused: Vec<&&str> = body
            .iter()
            .filter(|l| l.contains("vfm") || l.contains("vfnm"))
            .collect();
        assert!(fused.is_empty(), "{function} fuses: {fused:?}");
        println!("{function}: {wide} vmulpd on {register}, no fused multiply-add");
    }
}
