//! A 5 minute ride at 1 kHz: the random ORE B176 rail at the four axles and the EN 12299
//! statistics at three points (the target for the whole time-domain ride is
//! 0.2 s; this measures the track and comfort parts of it).
//!
//! `cargo bench --bench ride_track`. Speeds 200 and 300 km/h; at 300 km/h the rail is
//! 25 km, a million grid points at the default 0.025 m.

use std::hint::black_box;
use std::time::Instant;

use railride::VehicleParams;
use railride::ride::ComfortStatistics;
use railride::track::{AxleOffsets, TrackQuality, TrackSource, TrackSpectrum};

const STEP_S: f64 = 1e-3;
const STEPS: usize = 300_000;

fn ride(speed_m_per_s: f64, with_comfort: bool) -> f64 {
    let axles = AxleOffsets::from_params(&VehicleParams::default());
    let spectrum = TrackSpectrum::ore_b176(TrackQuality::Low);
    let mut source = TrackSource::random(spectrum, 1, &axles).unwrap();
    let mut stats: Vec<ComfortStatistics> = (0..3)
        .map(|_| ComfortStatistics::new(STEP_S).unwrap())
        .collect();
    let mut checksum = 0.0;
    for i in 0..STEPS {
        let x = i as f64 * STEP_S * speed_m_per_s;
        let inputs = source
            .axle_inputs(&axles, x, speed_m_per_s, [0.0; 4])
            .unwrap();
        let h = inputs.heights_m;
        if with_comfort {
            // Stand-in accelerations; the statistics cost does not depend on the values.
            for (k, s) in stats.iter_mut().enumerate() {
                s.push(h[k] + 0.5 * h[3]).unwrap();
            }
        }
        checksum += h[0];
    }
    checksum + stats.iter().map(|s| s.n_mv() + s.n_gauss()).sum::<f64>()
}

fn time(label: &str, f: impl Fn() -> f64) {
    let mut times = Vec::new();
    for _ in 0..7 {
        let start = Instant::now();
        black_box(f());
        times.push(start.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    println!(
        "{label}: best {:.1} ms, median {:.1} ms",
        1e3 * times[0],
        1e3 * times[times.len() / 2]
    );
}

fn main() {
    for kmh in [200.0, 300.0] {
        let v = kmh / 3.6;
        time(&format!("{kmh} km/h, rail at 4 axles"), || ride(v, false));
        time(&format!("{kmh} km/h, rail + comfort at 3 points"), || {
            ride(v, true)
        });
    }
}
