//! Benchmark of the frequency-domain study (issue: full grid under 0.2 s).
//!
//! `cargo bench --bench study` prints, for each stage, the best and median wall time over
//! repeated runs: building the comfort integrator, the full grid (251 speeds x 36 damping
//! ratios x 3 points), and the whole study (grid, 753 optimum searches, 2 compromises).

use std::hint::black_box;
use std::time::{Duration, Instant};

use railride::comfort::ComfortModel;
use railride::study::{self, StudyConfig};
use railride::track::{TrackQuality, TrackSpectrum};
use railride::{Vehicle, VehicleParams};

fn measure(name: &str, runs: usize, mut f: impl FnMut()) {
    f(); // warm-up: thread pool, caches
    let mut times: Vec<Duration> = (0..runs)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed()
        })
        .collect();
    times.sort();
    println!(
        "{name:<48} best {:>9.2} ms   median {:>9.2} ms   ({runs} runs)",
        times[0].as_secs_f64() * 1e3,
        times[runs / 2].as_secs_f64() * 1e3
    );
}

fn main() {
    let vehicle = Vehicle::new(&VehicleParams::default()).expect("defaults are valid");
    let spectrum = TrackSpectrum::ore_b176(TrackQuality::Low);
    let config = StudyConfig::default();
    let speeds: Vec<f64> = config.speeds_kmh.values().iter().map(|v| v / 3.6).collect();
    let zetas = config.zetas.values();
    println!("threads: {}", rayon::current_num_threads());
    measure("comfort integrator (720 nodes)", 50, || {
        black_box(ComfortModel::standard(&vehicle));
    });
    let model = ComfortModel::standard(&vehicle);
    measure("full grid 251 x 36 x 3 (incl. integrator)", 30, || {
        let m = ComfortModel::standard(&vehicle);
        black_box(m.sweep_variances(&speeds, &zetas, &spectrum));
    });
    measure("full grid 251 x 36 x 3 (integrator reused)", 30, || {
        black_box(model.sweep_variances(&speeds, &zetas, &spectrum));
    });
    measure("whole study (grid + 753 optima + compromises)", 10, || {
        black_box(study::run(&model, &config, &|_, _| {}).expect("valid config"));
    });
}
