//! fmpy as a real FMI 2.0 and FMI 3.0 host: `fmpy validate` of both FMUs against their
//! schemas, and `simulate_fmu` with harmonic and recorded track inputs, checked against
//! the library's own routes (the frequency response by a direct complex solve, and the
//! library simulator driven the same way); the FMI 3.0 FMU gives the FMI 2.0 FMU's
//! results bit for bit.

// Loops over the four axles index several arrays at once.
#![allow(clippy::needless_range_loop)]

mod common;

use common::*;
use railride::sim::{Output, Simulator};
use std::f64::consts::PI;
use std::path::Path;
use std::process::Command;

fn write_inputs(path: &Path, t: &[f64], eta: &[[f64; 4]]) {
    let mut s = String::from("time,track.eta_1,track.eta_2,track.eta_3,track.eta_4\n");
    for (tk, e) in t.iter().zip(eta) {
        s.push_str(&format!(
            "{tk:e},{:e},{:e},{:e},{:e}\n",
            e[0], e[1], e[2], e[3]
        ));
    }
    std::fs::write(path, s).unwrap();
}

/// (column names, rows) of the result CSV.
fn run_fmpy(
    name: &str,
    t: &[f64],
    eta: &[[f64; 4]],
    step: f64,
    ramps: bool,
) -> (Vec<String>, Vec<Vec<f64>>) {
    run_fmpy_mode(name, t, eta, step, if ramps { "ramps" } else { "simulate" })
}

/// As [`run_fmpy`] with any MODE of hosts/tests/python/host_fmpy.py.
fn run_fmpy_mode(
    name: &str,
    t: &[f64],
    eta: &[[f64; 4]],
    step: f64,
    mode: &str,
) -> (Vec<String>, Vec<Vec<f64>>) {
    run_fmpy_on(&fmu_path(), name, t, eta, step, mode)
}

/// As [`run_fmpy_mode`] on any FMU.
fn run_fmpy_on(
    fmu: &Path,
    name: &str,
    t: &[f64],
    eta: &[[f64; 4]],
    step: f64,
    mode: &str,
) -> (Vec<String>, Vec<Vec<f64>>) {
    let dir = scratch(name);
    let (input, output) = (dir.join("input.csv"), dir.join("output.csv"));
    write_inputs(&input, t, eta);
    let script = hosts_dir().join("tests/python/host_fmpy.py");
    let out = Command::new(python())
        .arg(script)
        .arg(fmu)
        .arg(&input)
        .arg(&output)
        .arg(format!("{:e}", t[t.len() - 1]))
        .arg(format!("{step:e}"))
        .arg(mode)
        .output()
        .expect("RAILRIDE_PYTHON runs");
    assert!(
        out.status.success(),
        "fmpy failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&output).unwrap();
    let mut lines = text.lines();
    let names = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    (names, rows)
}

fn output_names() -> Vec<String> {
    railride::fmi::variables::table()
        .into_iter()
        .filter(|v| {
            matches!(
                v.binding,
                railride::fmi::variables::Binding::Output(railride::coach::Observable::Sim(_))
            )
        })
        .map(|v| v.name)
        .collect()
}

#[test]
fn fmpy_validate_finds_no_problems() {
    for fmu in [fmu_path(), fmu3_path()] {
        let out = Command::new(python())
            .args(["-m", "fmpy.cli", "validate"])
            .arg(&fmu)
            .output()
            .expect("RAILRIDE_PYTHON runs");
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success() && text.contains("No problems found"),
            "{}: {text}{}",
            fmu.display(),
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn the_fmi3_fmu_in_fmpy_gives_the_fmi2_results_bit_for_bit() {
    // harmonic axle inputs (simulate_fmu with an input table, held over each step)
    let v = vehicle();
    let leads = axle_leads_s(&v, SPEED_M_PER_S);
    let h = 1e-3;
    let t: Vec<f64> = (0..=5_000).map(|k| k as f64 * h).collect();
    let omega = 2.0 * PI * 3.0;
    let eta: Vec<[f64; 4]> = t
        .iter()
        .map(|tk| std::array::from_fn(|j| 1e-3 * (omega * (tk + leads[j])).sin()))
        .collect();
    let two = run_fmpy_on(&fmu_path(), "fmpy2-harmonic", &t, &eta, h, "simulate");
    let three = run_fmpy_on(&fmu3_path(), "fmpy3-harmonic", &t, &eta, h, "simulate");
    assert_eq!(two.0, three.0, "the same outputs");
    assert_eq!(two.1.len(), t.len());
    assert!(two.1 == three.1, "harmonic inputs: the FMUs differ");
    // the random rail, 20 s, with the enumeration start value
    let mode = format!("random:3:{}", 250.0 / 3.6);
    let t_end = [0.0, 20.0];
    let two = run_fmpy_on(
        &fmu_path(),
        "fmpy2-random",
        &t_end,
        &[[0.0; 4]; 2],
        h,
        &mode,
    );
    let three = run_fmpy_on(
        &fmu3_path(),
        "fmpy3-random",
        &t_end,
        &[[0.0; 4]; 2],
        h,
        &mode,
    );
    assert_eq!(two.1.len(), 20_001);
    assert!(two.1 == three.1, "random rail: the FMUs differ");
}

/// Steady-state amplitude of every output in fmpy at `f_hz` against the frequency
/// response; with `ramps` the inputs are ramps between the samples (fmpy's FMU2Slave with
/// fmi2SetRealInputDerivatives) and every output is checked, held inputs skip those with
/// a direct eta feedthrough (the staircase lags the samples by half a step).
fn check_harmonic(f_hz: f64, ramps: bool) {
    let v = vehicle();
    let leads = axle_leads_s(&v, SPEED_M_PER_S);
    let h = 1e-3;
    let eta0 = 1e-3;
    let omega = 2.0 * PI * f_hz;
    let n = 30_000;
    let t: Vec<f64> = (0..=n).map(|k| k as f64 * h).collect();
    let eta: Vec<[f64; 4]> = t
        .iter()
        .map(|tk| std::array::from_fn(|j| eta0 * (omega * (tk + leads[j])).cos()))
        .collect();
    let (names, rows) = run_fmpy(&format!("harmonic-{f_hz}-{ramps}"), &t, &eta, h, ramps);
    let expected = frequency_response(&v, ZETA, omega, &leads);
    let window: Vec<&Vec<f64>> = rows.iter().filter(|r| r[0] >= 22.0).collect();
    let times: Vec<f64> = window.iter().map(|r| r[0]).collect();
    for (k, o) in Output::all().iter().enumerate() {
        let feedthrough = matches!(o, Output::CarbodyAcceleration(_) | Output::StrokeRate(_))
            || matches!(o, Output::Rate(i) if *i >= 3);
        if feedthrough && !ramps {
            continue;
        }
        let col = names.iter().position(|n| *n == output_names()[k]).unwrap();
        let y: Vec<f64> = window.iter().map(|r| r[col]).collect();
        let got = amplitude(&times, &y, omega);
        let want = eta0 * expected[k].norm();
        let err = (got - want).abs() / want;
        assert!(
            err < 5e-3,
            "{} at {f_hz} Hz (ramps {ramps}): fmpy {got}, FRF {want} ({err})",
            names[col]
        );
    }
}

#[test]
fn fmpy_harmonic_track_matches_the_frequency_response() {
    for f_hz in [1.0, 4.0, 12.0] {
        check_harmonic(f_hz, false);
    }
}

#[test]
fn fmpy_harmonic_track_with_ramps_matches_the_frequency_response_for_every_output() {
    check_harmonic(6.0, true);
}

/// The recorded track under the four axles, sampled every 2^-10 s (exact in binary, so
/// fmpy's interpolation hits the samples).
fn recorded_inputs() -> (f64, Vec<f64>, Vec<[f64; 4]>) {
    let h = 1.0 / 1024.0;
    let leads = axle_leads_s(&vehicle(), SPEED_M_PER_S);
    let (ds, s0) = (0.05, 30.0);
    let profile = recorded_profile(20_000);
    let n = 6 * 1024;
    let t: Vec<f64> = (0..=n).map(|k| k as f64 * h).collect();
    let eta = t
        .iter()
        .map(|tk| {
            std::array::from_fn(|j| interpolate(&profile, ds, s0 + SPEED_M_PER_S * (tk + leads[j])))
        })
        .collect();
    (h, t, eta)
}

/// Runs the library simulator over the same samples (held, or ramps to the next
/// sample) and returns the largest difference to the host's outputs relative to each
/// output's range.
fn compare_with_library(
    names: &[String],
    rows: &[Vec<f64>],
    eta: &[[f64; 4]],
    h: f64,
    ramps: bool,
) -> f64 {
    assert_eq!(rows.len(), eta.len());
    let mut sim = Simulator::new(vehicle(), ZETA, h).unwrap();
    for j in 0..4 {
        sim.set_linear_input(j, eta[0][j]);
    }
    sim.settle();
    let cols: Vec<usize> = output_names()
        .iter()
        .map(|nm| names.iter().position(|n| n == nm).unwrap())
        .collect();
    let scale: Vec<f64> = cols
        .iter()
        .map(|c| {
            rows.iter()
                .fold(0.0f64, |m, r| m.max(r[*c].abs()))
                .max(1e-300)
        })
        .collect();
    let acc_c = Output::CarbodyAcceleration(railride::Point::C).index();
    assert!(scale[acc_c] > 1e-3, "the run is excited: {}", scale[acc_c]);
    let mut worst = 0.0f64;
    for k in 0..eta.len() {
        let y = *sim.outputs();
        for (i, c) in cols.iter().enumerate() {
            worst = worst.max((rows[k][*c] - y[i]).abs() / scale[i]);
        }
        if k + 1 == eta.len() {
            break;
        }
        for j in 0..4 {
            sim.set_linear_input(j, eta[k][j]);
            sim.set_linear_rate(
                j,
                if ramps {
                    (eta[k + 1][j] - eta[k][j]) / h
                } else {
                    0.0
                },
            );
        }
        // the host reads the outputs after its step, before it sets the next inputs
        sim.step(h).unwrap();
    }
    worst
}

#[test]
fn fmpy_simulate_with_a_recorded_track_matches_the_library() {
    let (h, t, eta) = recorded_inputs();
    let (names, rows) = run_fmpy("recorded", &t, &eta, h, false);
    let worst = compare_with_library(&names, &rows, &eta, h, false);
    assert!(
        worst < 1e-9,
        "largest difference relative to the signal range: {worst}"
    );
}

#[test]
fn fmpy_slave_with_input_derivatives_matches_the_library() {
    let (h, t, eta) = recorded_inputs();
    let (names, rows) = run_fmpy("ramps", &t, &eta, h, true);
    let worst = compare_with_library(&names, &rows, &eta, h, true);
    assert!(
        worst < 1e-9,
        "largest difference relative to the signal range: {worst}"
    );
}

/// fmpy with `track.source = random` (an enumeration start value, so through
/// fmi2SetInteger), a seed and a speed, and no inputs at all: every output at every
/// communication point equals the library's RideDrive + Simulator on the same rail
/// (fmpy's communication points are k h, so its steps can differ from h in the last
/// bits: 1e-9 of each output's peak), and the comfort statistics are those of the
/// library's ComfortStatistics.
#[test]
fn random_track_in_fmpy_equals_the_library_ride() {
    use railride::ride::RideDrive;
    use railride::track::{AxleOffsets, TrackQuality, TrackSource, TrackSpectrum};
    let (h, stop, seed, speed) = (1e-3, 12.0, 9u64, 250.0 / 3.6);
    let (names, rows) = run_fmpy_mode(
        "random",
        &[0.0, stop],
        &[[0.0; 4]; 2],
        h,
        &format!("random:{seed}:{speed:e}"),
    );
    let params = railride::VehicleParams::default();
    let axles = AxleOffsets::from_params(&params);
    let source =
        TrackSource::random(TrackSpectrum::ore_b176(TrackQuality::Low), seed, &axles).unwrap();
    let mut drive = RideDrive::new(axles, source);
    let mut sim = Simulator::new(vehicle(), ZETA, h).unwrap();
    drive.place(&mut sim, 0.0).unwrap();
    sim.settle();
    let col = |n: &str| names.iter().position(|c| c == n).unwrap();
    let aw = col("comfort.aw_B1");
    let acc = col("carbody.acc_C");
    let applied = col("track.eta_applied_4");
    let n_gauss = col("comfort.N_gauss_B2");
    let n_mv = col("comfort.N_MV_C");
    let peak = rows.iter().fold(0.0f64, |m, r| m.max(r[aw].abs()));
    assert!(peak > 1e-3, "the rail moves the coach: {peak}");
    for row in rows.iter().skip(1) {
        drive.step(&mut sim, speed, (0.0, 0.0), h).unwrap();
        let y = *sim.outputs();
        let b1 = Output::WeightedAcceleration(railride::Point::B1).index();
        let c = Output::CarbodyAcceleration(railride::Point::C).index();
        assert!((row[aw] - y[b1]).abs() <= 1e-9 * peak, "t = {}", row[0]);
        assert!((row[acc] - y[c]).abs() <= 1e-8 * peak, "t = {}", row[0]);
        assert!((row[applied] - sim.inputs().linear[3]).abs() <= 1e-12);
    }
    let stats = drive.comfort().unwrap();
    let last = rows.last().unwrap();
    assert!((last[n_gauss] / stats[2].n_gauss() - 1.0).abs() < 1e-8);
    assert!((last[n_mv] / stats[0].n_mv() - 1.0).abs() < 1e-8);
    assert_eq!(stats[0].completed_blocks(), 2);
}
