//! The examples under `examples/` run as users would run them, with their results
//! checked against independent library computations: the frequency-domain sigma_w and
//! the statistical tolerance of a finite record (`ComfortModel::rms_relative_std`), the
//! direct frequency response, and the library's own simulator. A missing tool (Python
//! with fmpy/matplotlib/dask, gcc, g++) is a failure, never a skip.

// Loops over the four axles index several arrays at once.
#![allow(clippy::needless_range_loop)]

mod common;

use common::*;
use railride::Point;
use railride::comfort::{ComfortModel, Weighting};
use railride::sim::{Output, Simulator};
use railride::track::{TrackQuality, TrackSpectrum};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output as ProcessOutput};

const POINTS: [(&str, Point); 3] = [("C", Point::C), ("B1", Point::B1), ("B2", Point::B2)];
/// Tolerance of a time-domain rms against sigma_w, in standard deviations of the
/// estimate: a false alarm once in about 16,000 checks of a Gaussian estimate.
const SIGMAS: f64 = 4.0;

fn example(path: &str) -> PathBuf {
    root().join("examples").join(path)
}

fn run(command: &mut Command) -> String {
    let out: ProcessOutput = command.output().expect("the example's interpreter runs");
    assert!(
        out.status.success(),
        "{command:?} failed ({}):\n{}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn python_example(script: &str) -> Command {
    let mut c = Command::new(python());
    c.arg(example(script)).arg("--fmu").arg(fmu_path());
    c
}

fn json(text: &str) -> Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}):\n{text}"))
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// Checks a time-domain rms of the weighted acceleration against the frequency-domain
/// sigma_w within SIGMAS standard deviations of a record of `record_s`.
fn check_rms(model: &ComfortModel, speed_kmh: f64, zeta: f64, record_s: f64, rms: &Value) {
    let low = TrackSpectrum::ore_b176(TrackQuality::Low);
    let v = speed_kmh / 3.6;
    let sigma = model.sigmas(v, zeta, &low, Weighting::Wab);
    for (k, (name, point)) in POINTS.iter().enumerate() {
        let rel = model.rms_relative_std(v, zeta, &low, *point, Weighting::Wab, record_s);
        let got = num(&rms[name]);
        let dev = got / sigma[k] - 1.0;
        eprintln!(
            "{speed_kmh} km/h, zeta {zeta}, {name}: rms/sigma_w - 1 = {:+.2} % (std {:.2} %)",
            100.0 * dev,
            100.0 * rel
        );
        assert!(
            dev.abs() < SIGMAS * rel,
            "{speed_kmh} km/h, zeta {zeta}, {name}: rms {got} vs sigma_w {} ({:+.2} %, \
             tolerance {SIGMAS} x {:.2} %)",
            sigma[k],
            100.0 * dev,
            100.0 * rel
        );
    }
}

#[test]
fn quickstart_plots_and_its_rms_match_the_frequency_domain_sigma() {
    let dir = scratch("quickstart");
    let plot = dir.join("quickstart.png");
    let report = json(&run(python_example("python/quickstart.py")
        .arg("--out")
        .arg(&plot)));
    let bytes = std::fs::read(&plot).expect("the plot was written");
    assert!(
        bytes.starts_with(b"\x89PNG") && bytes.len() > 20_000,
        "not a PNG figure"
    );
    assert_eq!(report["fmi_version"], "2.0");
    assert_eq!(num(&report["speed_kmh"]), 250.0);
    let model = ComfortModel::standard(&vehicle());
    check_rms(
        &model,
        250.0,
        0.15,
        num(&report["record_s"]),
        &report["rms_aw"],
    );
    // the same ride through the FMI 3.0 FMU (the later --fmu wins; the script reads the
    // FMI version from the model description) gives the same numbers, to the last digit
    // JSON prints (Python's repr of a float round-trips)
    let plot3 = dir.join("quickstart3.svg");
    let report3 = json(&run(python_example("python/quickstart.py")
        .arg("--fmu")
        .arg(fmu3_path())
        .arg("--out")
        .arg(&plot3)));
    assert_eq!(report3["fmi_version"], "3.0");
    assert!(std::fs::read_to_string(&plot3).unwrap().contains("<svg"));
    assert_eq!(report3["rms_aw"], report["rms_aw"]);
    assert_eq!(report3["fmu_at_end"], report["fmu_at_end"]);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The unpacked FMU (modelDescription.xml and the library) in a scratch directory.
fn unpack_fmu(dir: &Path) -> PathBuf {
    let file = std::fs::File::open(fmu_path()).unwrap();
    let target = dir.join("railride");
    zip::ZipArchive::new(file)
        .unwrap()
        .extract(&target)
        .unwrap();
    target
}

/// rms of comfort.aw_C/_B1/_B2 in steady state under a harmonic rail of amplitude
/// `amplitude_m` at `freq_hz`, from the direct frequency response: |H| A / sqrt 2.
fn harmonic_rms(speed_kmh: f64, freq_hz: f64, amplitude_m: f64) -> [f64; 3] {
    let v = vehicle();
    let speed = speed_kmh / 3.6;
    let h = frequency_response(
        &v,
        ZETA,
        2.0 * std::f64::consts::PI * freq_hz,
        &axle_leads_s(&v, speed),
    );
    POINTS
        .map(|(_, p)| h[Output::WeightedAcceleration(p).index()].norm() * amplitude_m / 2f64.sqrt())
}

/// The printed rms matches the frequency response within 0.5 %: the master holds the
/// inputs over each 1 ms step (a half-step delay and a sinc of the sample-and-hold,
/// 0.1 % at 8 Hz) and the record is whole periods after 5 s of settling.
fn check_harmonic(label: &str, speed_kmh: f64, freq_hz: f64, printed: &[f64]) {
    let expected = harmonic_rms(speed_kmh, freq_hz, 1e-3);
    for k in 0..3 {
        let rel = printed[k] / expected[k] - 1.0;
        eprintln!(
            "{label}, {freq_hz} Hz, {}: {:+.4} %",
            POINTS[k].0,
            100.0 * rel
        );
        assert!(
            rel.abs() < 5e-3,
            "{label}, {freq_hz} Hz, {}: rms {} vs {} from the frequency response ({:+.3} %)",
            POINTS[k].0,
            printed[k],
            expected[k],
            100.0 * rel
        );
    }
}

fn compile(compiler: &str, standard: &str, source: &Path, exe: &Path, libs: &[&str]) {
    let headers = fmpy_dir().join("c-code");
    assert!(
        headers.join("fmi2Functions.h").is_file(),
        "fmpy ships no FMI 2.0 headers"
    );
    run(Command::new(compiler)
        .args([standard, "-Wall", "-Wextra", "-Werror", "-pedantic", "-O1"])
        .arg("-I")
        .arg(&headers)
        .arg("-I")
        .arg(root().join("include"))
        .arg(source)
        .arg("-o")
        .arg(exe)
        .args(libs));
}

#[test]
fn c_example_compiles_with_warnings_as_errors_and_matches_the_frequency_response() {
    let dir = scratch("example-c");
    let fmu = unpack_fmu(&dir);
    let exe = dir.join("cosim");
    compile(
        "gcc",
        "-std=c11",
        &example("c/cosim.c"),
        &exe,
        &["-ldl", "-lm"],
    );
    let text = run(Command::new(&exe).arg(&fmu).args(["200", "2"]));
    let printed: Vec<f64> = POINTS
        .iter()
        .map(|(name, _)| {
            let line = text
                .lines()
                .find(|l| l.starts_with(&format!("rms comfort.aw_{name} ")))
                .unwrap_or_else(|| panic!("no rms of {name} in:\n{text}"));
            line.split_whitespace().nth(2).unwrap().parse().unwrap()
        })
        .collect();
    check_harmonic("C example", 200.0, 2.0, &printed);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn cpp_example_compiles_with_warnings_as_errors_and_matches_the_frequency_response() {
    let dir = scratch("example-cpp");
    let fmu = unpack_fmu(&dir);
    let exe = dir.join("cosim_cpp");
    compile(
        "g++",
        "-std=c++17",
        &example("cpp/cosim.cpp"),
        &exe,
        &["-ldl"],
    );
    let frequencies = ["1", "2", "4", "8"];
    let text = run(Command::new(&exe).arg(&fmu).arg("250").args(frequencies));
    let rows: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| l.starts_with(|c: char| c.is_ascii_digit()))
        .map(|l| l.split_whitespace().map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(
        rows.len(),
        frequencies.len(),
        "one row per frequency:\n{text}"
    );
    for row in rows {
        check_harmonic("C++ example", 250.0, row[0], &row[1..]);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The library's simulator on the axle signals the example builds from the same CSV,
/// ramped between communication points as fmpy passes them: rms of comfort.aw_C/_B1/_B2
/// over the ride (the sample at t = 0 included, as in the example).
fn library_ride_rms(csv: &Path, speed_kmh: f64, duration_s: f64, step_s: f64) -> [f64; 3] {
    let text = std::fs::read_to_string(csv).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let (t_rec, eta): (Vec<f64>, Vec<f64>) = rows.iter().map(|r| (r[0], r[2])).unzip();
    let interp = |t: f64| {
        if t <= t_rec[0] {
            return eta[0];
        }
        let k = t_rec.partition_point(|&x| x <= t).min(t_rec.len() - 1);
        let f = (t - t_rec[k - 1]) / (t_rec[k] - t_rec[k - 1]);
        eta[k - 1] + f * (eta[k] - eta[k - 1])
    };
    let v = vehicle();
    let leads = axle_leads_s(&v, speed_kmh / 3.6);
    let lags = leads.map(|lead| lead - leads[0]);
    let at = |t: f64| lags.map(|lag| interp(t + lag));
    let mut sim = Simulator::new(v, ZETA, step_s).unwrap();
    let first = at(0.0);
    for j in 0..4 {
        sim.set_linear_input(j, first[j]);
    }
    sim.settle();
    let n = (duration_s / step_s).round() as usize;
    let mut sum_sq = [0.0; 3];
    for k in 0..n {
        let (h0, h1) = (at(k as f64 * step_s), at((k + 1) as f64 * step_s));
        for j in 0..4 {
            sim.set_linear_input(j, h0[j]);
            sim.set_linear_rate(j, (h1[j] - h0[j]) / step_s);
        }
        sim.step(step_s).unwrap();
        let y = sim.outputs();
        for (p, (_, point)) in POINTS.iter().enumerate() {
            sum_sq[p] += y[Output::WeightedAcceleration(*point).index()].powi(2);
        }
    }
    // the weighted accelerations start at zero (the filters start at rest)
    sum_sq.map(|s| (s / (n + 1) as f64).sqrt())
}

#[test]
fn external_track_through_the_axle_inputs_and_the_profile_input_agree() {
    let dir = scratch("external-track");
    let csv = dir.join("track.csv");
    // The CSV written by the library (`railride track`), then read by the example.
    run(Command::new(railride_bin())
        .args([
            "track",
            "--speed-kmh",
            "200",
            "--duration",
            "20",
            "--step",
            "0.001",
            "--seed",
            "11",
            "--out",
        ])
        .arg(&csv));
    let report = json(&run(python_example("python/external_track.py")
        .arg("--csv")
        .arg(&csv)
        .args(["--speed-kmh", "200", "--duration", "20"])));
    // Same piecewise-linear rail both ways; only rounding of the delayed time (master)
    // against the accumulated distance (FMU) differs.
    let worst = num(&report["max_difference_over_rms"]);
    assert!(
        worst < 1e-6,
        "axles vs profile differ by {worst} of the rms"
    );
    // And the axle route equals the library's simulator on the same signals.
    let library = library_ride_rms(&csv, 200.0, 20.0, 1e-3);
    for (k, (name, _)) in POINTS.iter().enumerate() {
        let fmu = num(&report[format!("comfort.aw_{name}")]["rms_axles"]);
        assert!(
            (fmu / library[k] - 1.0).abs() < 1e-6,
            "{name}: fmpy {fmu} vs library {}",
            library[k]
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The FMU's N_MV at the end of a passive ride by plain `simulate_fmu`.
fn direct_n_mv(speed_kmh: f64, zeta: f64, seed: u64, duration_s: f64) -> Vec<f64> {
    let code = format!(
        "from fmpy import simulate_fmu\n\
         r = simulate_fmu({fmu:?}, stop_time={duration_s}, step_size=1e-3, output_interval=1e-3,\n\
             start_values={{'track.source': 4, 'track.seed': {seed}, 'track.A': 1.080e-6,\n\
                           'vehicle.speed': {speed}, 'suspension.zeta_c': {zeta}}},\n\
             output=['comfort.N_MV_C', 'comfort.N_MV_B1', 'comfort.N_MV_B2'])\n\
         print(' '.join(repr(float(r[n][-1])) for n in r.dtype.names[1:]))\n",
        fmu = fmu_path().display().to_string(),
        speed = speed_kmh / 3.6,
    );
    run(Command::new(python()).args(["-c", &code]))
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect()
}

#[test]
fn skyhook_reports_both_and_its_passive_ride_equals_a_direct_fmpy_run() {
    let report = json(&run(python_example("python/skyhook.py").args([
        "--speed-kmh",
        "200",
        "--duration",
        "60",
        "--seed",
        "5",
    ])));
    let direct = direct_n_mv(200.0, 0.15, 5, 60.0);
    for (k, (name, _)) in POINTS.iter().enumerate() {
        let passive = num(&report["n_mv_passive"][name]);
        let skyhook = num(&report["n_mv_skyhook"][name]);
        assert!(
            (passive / direct[k] - 1.0).abs() < 1e-9,
            "{name}: passive N_MV {passive} in the master loop vs {} by simulate_fmu",
            direct[k]
        );
        assert!(skyhook.is_finite() && skyhook > 0.0, "{name}: {skyhook}");
    }
    for f in report["mean_damping_factor"].as_array().unwrap() {
        assert!((0.2..=3.0).contains(&num(f)), "mean factor {f}");
    }
}

#[test]
fn dask_sweep_equals_a_serial_run_and_the_frequency_domain_study() {
    let grid = [
        "--speeds",
        "150,250",
        "--zetas",
        "0.1,0.3",
        "--duration",
        "60",
    ];
    // Both at once: the cluster's start-up overlaps the serial rides.
    let spawn = |extra: &[&str]| {
        python_example("python/sweep_dask.py")
            .args(grid)
            .args(extra)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("RAILRIDE_PYTHON runs")
    };
    let (cluster, serial) = (spawn(&["--workers", "2"]), spawn(&["--serial"]));
    let finish = |child: std::process::Child| {
        let out = child.wait_with_output().unwrap();
        assert!(
            out.status.success(),
            "sweep failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        json(&String::from_utf8(out.stdout).unwrap())
    };
    let (cluster, serial) = (finish(cluster), finish(serial));
    assert!(cluster["where"].as_str().unwrap().starts_with("tcp://"));
    let (a, b) = (
        cluster["rides"].as_array().unwrap(),
        serial["rides"].as_array().unwrap(),
    );
    assert_eq!(a.len(), 4);
    let model = ComfortModel::standard(&vehicle());
    let record_s = num(&cluster["duration_s"]) - num(&cluster["settle_s"]);
    for (x, y) in a.iter().zip(b) {
        // bit for bit: the same FMU, rail and arithmetic in another process
        assert_eq!(x["rms_aw"], y["rms_aw"]);
        assert_eq!(x["n_mv"], y["n_mv"]);
        assert_ne!(
            x["pid"], cluster["client_pid"],
            "the ride ran in a worker process"
        );
        assert_eq!(y["pid"], serial["client_pid"]);
        check_rms(
            &model,
            num(&x["speed_kmh"]),
            num(&x["zeta_c"]),
            record_s,
            &x["rms_aw"],
        );
    }
}
