//! Where the time of `railride study` on its defaults goes, stage by stage, in the order
//! the command runs them (the pipeline of `study::run` and `report::write_study`
//! rebuilt from the library's public API).
//!
//! `cargo bench --bench study_stages` prints the median and best wall time of each stage
//! over repeated runs. `cargo bench --bench study_stages -- --once` runs each stage once,
//! for an instruction count per stage under callgrind:
//!
//! ```sh
//! valgrind --tool=callgrind --dump-before='*stage_*' target/release/deps/study_stages-* --once
//! ```
//!
//! (one dump file per stage, named after the stage function that follows it).
use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

use railride::comfort::{ComfortModel, SpeedBasis, SpeedColumns, n_mv_from_sigma};
use railride::optimize::brent_minimize_with_ends;
use railride::report::{self, StagedOutput, figures, tables};
use railride::study::{self, StudyConfig, StudyResult, ZETA_TOLERANCE};
use railride::track::{TrackQuality, TrackSpectrum};
use railride::{Point, Vehicle, VehicleParams};

struct Inputs {
    config: StudyConfig,
    spectrum: TrackSpectrum,
    zetas: Vec<f64>,
    speeds: Vec<f64>,
}

fn inputs() -> Inputs {
    let config = StudyConfig::default();
    Inputs {
        spectrum: TrackSpectrum::ore_b176(TrackQuality::Low),
        zetas: config.zetas.values(),
        speeds: config.speeds_kmh.values().iter().map(|v| v / 3.6).collect(),
        config,
    }
}

fn refine(zetas: &[f64], values: &[f64], f: impl Fn(f64) -> f64) -> (f64, f64) {
    let best = values
        .iter()
        .enumerate()
        .fold(0, |bi, (i, &v)| if v < values[bi] { i } else { bi });
    let lo = best.saturating_sub(1);
    let hi = (best + 1).min(zetas.len() - 1);
    brent_minimize_with_ends(
        f,
        (zetas[lo], values[lo]),
        (zetas[hi], values[hi]),
        ZETA_TOLERANCE,
    )
}

#[inline(never)]
fn stage_rayon_pool() {
    rayon::join(|| (), || ());
}

#[inline(never)]
fn stage_vehicle() -> Vehicle {
    Vehicle::new(&VehicleParams::default()).expect("defaults are valid")
}

#[inline(never)]
fn stage_integrator(vehicle: &Vehicle) -> ComfortModel {
    ComfortModel::standard(vehicle)
}

#[inline(never)]
fn stage_speed_basis(model: &ComfortModel, i: &Inputs) -> SpeedBasis {
    model.speed_basis(&i.speeds, &i.spectrum)
}

#[inline(never)]
fn stage_grid(model: &ComfortModel, basis: &SpeedBasis, i: &Inputs) -> Vec<Vec<[f64; 3]>> {
    model
        .variances_on(basis, &i.zetas)
        .into_iter()
        .map(|row| {
            row.into_iter()
                .map(|v| v.map(|s| n_mv_from_sigma(s.sqrt())))
                .collect()
        })
        .collect()
}

/// The per-speed slices alone (the first half of the optimum search), serial.
#[inline(never)]
fn stage_slices(model: &ComfortModel, i: &Inputs) {
    for &v in &i.speeds {
        black_box(model.at_speed(v, &i.spectrum));
    }
}

/// Slices and the 753 Brent searches, serial (`study::run` runs them on both cores).
#[inline(never)]
fn stage_optimum(model: &ComfortModel, n_mv: &[Vec<[f64; 3]>], i: &Inputs) -> usize {
    let mut evaluations = 0;
    for (k, &v) in i.speeds.iter().enumerate() {
        let slice = model.at_speed(v, &i.spectrum);
        for point in Point::ALL {
            let values: Vec<f64> = n_mv[k].iter().map(|r| r[point as usize]).collect();
            let count = std::cell::Cell::new(0);
            black_box(refine(&i.zetas, &values, |z| {
                count.set(count.get() + 1);
                slice.n_mv(z, point)
            }));
            evaluations += count.get();
        }
    }
    evaluations
}

/// One evaluation of the compromise criteria's N_MV table at one damping ratio.
#[inline(never)]
fn stage_compromise_evaluation(columns: &SpeedColumns<'_>) {
    black_box(columns.variances(0.16));
}

/// The whole `study::run` (grid, optima and compromises on both cores).
#[inline(never)]
fn stage_study_run(model: &ComfortModel, i: &Inputs) -> StudyResult {
    study::run(model, &i.config, &|_, _| {}).expect("valid config")
}

#[inline(never)]
fn stage_comfort_csv(r: &StudyResult) -> String {
    tables::comfort_csv(r)
}

#[inline(never)]
fn stage_optimum_csv(r: &StudyResult) -> String {
    tables::optimum_csv(r)
}

#[inline(never)]
fn stage_compromise_csv(r: &StudyResult) -> String {
    tables::compromise_csv(r)
}

#[inline(never)]
fn stage_figure_n_mv_vs_speed(r: &StudyResult) -> String {
    figures::n_mv_against_speed(r).expect("draws")
}

#[inline(never)]
fn stage_figure_optimal_zeta(r: &StudyResult) -> String {
    figures::optimal_zeta(r).expect("draws")
}

#[inline(never)]
fn stage_figure_minimum_n_mv(r: &StudyResult) -> String {
    figures::minimum_n_mv(r).expect("draws")
}

#[inline(never)]
fn stage_figure_compromise(r: &StudyResult) -> String {
    figures::compromise(r).expect("draws")
}

#[inline(never)]
fn stage_summary(r: &StudyResult) -> String {
    tables::summary(r)
}

/// Rendering, temporaries, their flush to disk and the renames: what `railride study`
/// does after the computation.
#[inline(never)]
fn stage_write_study(r: &StudyResult, dir: &Path) {
    let out = StagedOutput::new(dir).expect("scratch directory");
    black_box(report::write_study(r, out).expect("written"));
}

#[inline(never)]
fn stage_end() {}

fn measure<T>(name: &str, runs: usize, mut f: impl FnMut() -> T) {
    black_box(f());
    let mut t: Vec<f64> = (0..runs)
        .map(|_| {
            let s = Instant::now();
            black_box(f());
            s.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    println!(
        "{name:<48} median {:>8.3} ms   best {:>8.3} ms   ({runs} runs)",
        t[runs / 2],
        t[0]
    );
}

fn main() {
    let once = std::env::args().any(|a| a == "--once");
    let dir = std::env::temp_dir().join(format!("railride-stages-{}", std::process::id()));
    let i = inputs();
    if once {
        stage_rayon_pool();
        let vehicle = stage_vehicle();
        let model = stage_integrator(&vehicle);
        let basis = stage_speed_basis(&model, &i);
        let n_mv = stage_grid(&model, &basis, &i);
        stage_slices(&model, &i);
        let evaluations = stage_optimum(&model, &n_mv, &i);
        let all: Vec<usize> = (0..i.speeds.len()).collect();
        stage_compromise_evaluation(&model.speed_columns(&basis, &all));
        let r = stage_study_run(&model, &i);
        stage_comfort_csv(&r);
        stage_optimum_csv(&r);
        stage_compromise_csv(&r);
        stage_figure_n_mv_vs_speed(&r);
        stage_figure_optimal_zeta(&r);
        stage_figure_minimum_n_mv(&r);
        stage_figure_compromise(&r);
        stage_summary(&r);
        stage_write_study(&r, &dir);
        stage_end();
        println!("optimum searches: {evaluations} evaluations");
    } else {
        let t = Instant::now();
        stage_rayon_pool();
        println!(
            "rayon pool start-up (first join)                 {:>8.3} ms",
            t.elapsed().as_secs_f64() * 1e3
        );
        measure(
            "vehicle (parameters, bending mode, matrices)",
            50,
            stage_vehicle,
        );
        let vehicle = stage_vehicle();
        measure("integrator (720 nodes)", 30, || stage_integrator(&vehicle));
        let model = stage_integrator(&vehicle);
        measure("speed basis (251 speeds)", 20, || {
            stage_speed_basis(&model, &i)
        });
        let basis = stage_speed_basis(&model, &i);
        measure("grid 251 x 36 x 3 (speed basis reused)", 20, || {
            stage_grid(&model, &basis, &i)
        });
        let n_mv = stage_grid(&model, &basis, &i);
        measure("per-speed slices, serial", 10, || stage_slices(&model, &i));
        measure("slices + 753 Brent searches, serial", 10, || {
            stage_optimum(&model, &n_mv, &i)
        });
        let all: Vec<usize> = (0..i.speeds.len()).collect();
        let columns = model.speed_columns(&basis, &all);
        measure("one compromise evaluation (251 speeds)", 20, || {
            stage_compromise_evaluation(&columns)
        });
        measure("whole study::run", 10, || stage_study_run(&model, &i));
        let r = stage_study_run(&model, &i);
        measure("comfort.csv", 20, || stage_comfort_csv(&r));
        measure("optimum.csv", 20, || stage_optimum_csv(&r));
        measure("compromise.csv", 20, || stage_compromise_csv(&r));
        measure("n_mv_vs_speed.svg", 20, || stage_figure_n_mv_vs_speed(&r));
        measure("optimal_zeta.svg", 20, || stage_figure_optimal_zeta(&r));
        measure("minimum_n_mv.svg", 20, || stage_figure_minimum_n_mv(&r));
        measure("compromise.svg", 20, || stage_figure_compromise(&r));
        measure("summary", 20, || stage_summary(&r));
        measure("write_study (render, stage, flush, rename)", 10, || {
            stage_write_study(&r, &dir)
        });
    }
    let _ = std::fs::remove_dir_all(&dir);
}
