//! fmpy as a Model Exchange host: `simulate_fmu(fmi_type="ModelExchange")` with CVode at
//! a relative tolerance of 1e-8 (hosts/tests/python/host_fmpy_me.py, which also validates
//! the FMU), checked against routes that share nothing with CVode:
//!
//! - the harmonic rail at 1.5, 4 and 8 Hz, 200 km/h: the steady-state amplitude of every
//!   output (accelerations, weighted accelerations, coordinates, rates, strokes) against
//!   the direct complex frequency response (`common::frequency_response`), within 1e-3;
//! - the random rail, 60 s at 250 km/h: the rms of `comfort.aw_*` and the comfort
//!   statistics at the end against the Co-Simulation FMU at 1 ms steps in the same fmpy,
//!   within 2e-3. The wall times of both runs are printed (BENCHMARKS.md);
//! - the same random rail through railride-fmi3.fmu: FMI 3.0 Model Exchange (CVode)
//!   against FMI 3.0 Co-Simulation at 1 ms steps, within 2e-3.

mod common;

use common::*;
use railride::sim::Output;
use std::collections::HashMap;
use std::process::Command;

/// Runs host_fmpy_me.py on railride.fmu; the result's columns by name, and the wall
/// time [s].
fn run(name: &str, args: &[String]) -> (HashMap<String, Vec<f64>>, f64) {
    run_on(&fmu_path(), name, args)
}

/// Runs host_fmpy_me.py on `fmu`.
fn run_on(fmu: &std::path::Path, name: &str, args: &[String]) -> (HashMap<String, Vec<f64>>, f64) {
    let dir = scratch(name);
    let output = dir.join("output.csv");
    let script = hosts_dir().join("tests/python/host_fmpy_me.py");
    let out = Command::new(python())
        .arg(&script)
        .arg(&args[0])
        .arg(fmu)
        .arg(&output)
        .args(&args[1..])
        .output()
        .expect("RAILRIDE_PYTHON runs");
    assert!(
        out.status.success(),
        "host_fmpy_me.py {args:?} failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    let wall: f64 = stdout
        .lines()
        .find_map(|l| l.strip_prefix("wall_s "))
        .expect("the script prints its wall time")
        .trim()
        .parse()
        .unwrap();
    let text = std::fs::read_to_string(&output).unwrap();
    let mut lines = text.lines();
    let names: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_string)
        .collect();
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    for line in lines {
        for (c, x) in columns.iter_mut().zip(line.split(',')) {
            c.push(x.parse().unwrap());
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    (names.into_iter().zip(columns).collect(), wall)
}

#[test]
fn cvode_reproduces_the_frequency_response_at_1_5_4_and_8_hz() {
    let v = vehicle();
    let leads = axle_leads_s(&v, SPEED_M_PER_S);
    let amplitude_m = 1e-3; // track.harmonic.amplitude's default
    let (settle_s, measure_s) = (25.0, 10.0);
    for f in [1.5, 4.0, 8.0] {
        let omega = std::f64::consts::TAU * f;
        let wavelength = SPEED_M_PER_S / f;
        let stop = settle_s + measure_s;
        let (result, wall) = run(
            &format!("fmpy-me-{f}"),
            &[
                "harmonic".into(),
                stop.to_string(),
                SPEED_M_PER_S.to_string(),
                wavelength.to_string(),
            ],
        );
        let t = &result["time"];
        // the last 10 s: a whole number of periods at each frequency
        let from = t.iter().position(|tk| *tk >= settle_s - 1e-9).unwrap();
        let expected = frequency_response(&v, ZETA, omega, &leads);
        let mut worst = (0.0f64, String::new());
        for (o, h) in Output::all().iter().zip(&expected) {
            let name = railride::coach::Observable::Sim(*o).name();
            let y = &result[&name];
            let measured = amplitude(&t[from..], &y[from..], omega);
            let exact = amplitude_m * h.norm();
            let error = measured / exact - 1.0;
            if error.abs() > worst.0 {
                worst = (error.abs(), name.clone());
            }
            assert!(
                error.abs() < 1e-3,
                "{f} Hz, {name}: CVode {measured:e}, frequency response {exact:e} ({error:+e})"
            );
        }
        println!(
            "Model Exchange, CVode 1e-8, harmonic rail {f} Hz at 200 km/h: every output's \
             amplitude within {:.1e} of the frequency response (worst {}); {wall:.1} s wall",
            worst.0, worst.1
        );
    }
}

#[test]
fn cvode_on_the_random_rail_agrees_with_co_simulation_at_1_ms() {
    random_rail_me_against_cs(&fmu_path(), "FMI 2.0");
}

#[test]
fn fmi3_cvode_on_the_random_rail_agrees_with_fmi3_co_simulation_at_1_ms() {
    random_rail_me_against_cs(&fmu3_path(), "FMI 3.0");
}

/// 60 s at 250 km/h on the random rail through `fmu` in Model Exchange (CVode) and in
/// Co-Simulation (1 ms steps), in the same fmpy.
fn random_rail_me_against_cs(fmu: &std::path::Path, version: &str) {
    let speed = (250.0 / 3.6f64).to_string();
    let tag = version.replace([' ', '.'], "");
    let (me, me_wall) = run_on(
        fmu,
        &format!("fmpy-me-random-{tag}"),
        &[
            "random".into(),
            "60".into(),
            speed.clone(),
            "1".into(),
            "ModelExchange".into(),
        ],
    );
    let (cs, cs_wall) = run_on(
        fmu,
        &format!("fmpy-cs-random-{tag}"),
        &[
            "random".into(),
            "60".into(),
            speed,
            "1".into(),
            "CoSimulation".into(),
        ],
    );
    let rms = |y: &[f64]| (y.iter().map(|v| v * v).sum::<f64>() / y.len() as f64).sqrt();
    for p in ["C", "B1", "B2"] {
        let name = format!("comfort.aw_{p}");
        let (a, b) = (rms(&me[&name]), rms(&cs[&name]));
        let error = a / b - 1.0;
        println!(
            "{version}, random rail 60 s, 250 km/h: rms {name} ME {a:.6e}, CS {b:.6e} ({error:+.2e})"
        );
        assert!(error.abs() < 2e-3, "{name}: ME {a:e}, CS {b:e}");
        for stat in ["rms5", "N_MV", "N_gauss"] {
            let name = format!("comfort.{stat}_{p}");
            let (a, b) = (*me[&name].last().unwrap(), *cs[&name].last().unwrap());
            let error = a / b - 1.0;
            println!("  {name} at 60 s: ME {a:.6e}, CS {b:.6e} ({error:+.2e})");
            assert!(b > 0.0 && error.abs() < 2e-3, "{name}: ME {a:e}, CS {b:e}");
        }
    }
    println!(
        "{version}: wall time of simulate_fmu, 60 s at 250 km/h on the random rail: Model Exchange \
         (CVode, 1e-8) {me_wall:.1} s, Co-Simulation (1 ms) {cs_wall:.1} s"
    );
}
