//! The study as `railride study` computed and wrote it before the optimum and compromise
//! searches were batched and the CSV formatting was written out by hand (kept for tests
//! only): `study::run` and the CSV writers are compared with it byte for byte, on the
//! defaults and on other configurations.
//!
//! Provenance: `run` and the three writers of commit 01d8e0d (`src/study/mod.rs`,
//! `src/report/tables.rs`), with `at_speed` replaced by `reference_at_speed`, the old
//! per-node slice of that commit, and `speed_basis` and `variances_on` by their copies of
//! that commit (`src/comfort/reference.rs`).

use std::fmt::Write;

use super::{
    Compromise, Criterion, Optimum, StudyConfig, StudyResult, ZETA_TOLERANCE, criterion_value,
    refine_minimum,
};
use crate::comfort::{ComfortModel, n_mv_from_sigma};
use crate::error::Error;
use crate::model::points::Point;
use crate::report::tables::{COMFORT_HEADER, COMPROMISE_HEADER, OPTIMUM_HEADER};
use crate::track::TrackSpectrum;
use rayon::prelude::*;

pub(crate) fn reference_run(
    model: &ComfortModel,
    config: &StudyConfig,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<StudyResult, Error> {
    config.validate()?;
    let spectrum = TrackSpectrum::ore_b176(config.track);
    let speeds_kmh = config.speeds_kmh.values();
    let zetas = config.zetas.values();
    let speeds: Vec<f64> = speeds_kmh.iter().map(|v| v / 3.6).collect();
    let basis = model.reference_speed_basis(&speeds, &spectrum);
    let n_mv: Vec<Vec<[f64; 3]>> = model
        .reference_variances_on(&basis, &zetas)
        .into_iter()
        .map(|row| {
            row.into_iter()
                .map(|v| v.map(|s| n_mv_from_sigma(s.sqrt())))
                .collect()
        })
        .collect();
    let total = speeds.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let optimum: Vec<[Optimum; 3]> = speeds
        .par_iter()
        .zip(n_mv.par_iter())
        .map(|(&v, row)| {
            let slice = model.reference_at_speed(v, &spectrum);
            let result = Point::ALL.map(|point| {
                let values: Vec<f64> = row.iter().map(|r| r[point as usize]).collect();
                let (zeta_opt, n_mv_min) =
                    refine_minimum(&zetas, &values, |z| slice.n_mv(z, point));
                let at_bound = zeta_opt <= zetas[0] + ZETA_TOLERANCE
                    || zeta_opt >= zetas[zetas.len() - 1] - ZETA_TOLERANCE;
                Optimum {
                    zeta_opt,
                    n_mv_min,
                    at_bound,
                }
            });
            progress(
                done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1,
                total,
            );
            result
        })
        .collect();
    let (lo, hi) = config.compromise_range_kmh;
    let speed_indices: Vec<usize> = (0..speeds.len())
        .filter(|&i| speeds_kmh[i] >= lo - 1e-9 && speeds_kmh[i] <= hi + 1e-9)
        .collect();
    let range_speeds: Vec<f64> = speed_indices.iter().map(|&i| speeds[i]).collect();
    let range_basis = model.reference_speed_basis(&range_speeds, &spectrum);
    let compromises = [Criterion::Minimax, Criterion::WeightedSum(config.weights)]
        .into_iter()
        .map(|criterion| {
            let evaluate = |table: &[[f64; 3]]| criterion_value(criterion, table);
            let on_grid: Vec<f64> = zetas
                .iter()
                .enumerate()
                .map(|(z, _)| {
                    let table: Vec<[f64; 3]> = speed_indices.iter().map(|&i| n_mv[i][z]).collect();
                    evaluate(&table)
                })
                .collect();
            let at = |zeta: f64| -> Vec<[f64; 3]> {
                model
                    .reference_variances_on(&range_basis, &[zeta])
                    .into_iter()
                    .map(|row| row[0].map(|s| n_mv_from_sigma(s.sqrt())))
                    .collect()
            };
            let (zeta, value) = refine_minimum(&zetas, &on_grid, |z| evaluate(&at(z)));
            Compromise {
                criterion,
                zeta,
                value,
                speed_indices: speed_indices.clone(),
                n_mv: at(zeta),
            }
        })
        .collect();
    Ok(StudyResult {
        config: config.clone(),
        speeds_kmh,
        zetas,
        n_mv,
        optimum,
        compromises,
    })
}

pub(crate) fn reference_comfort_csv(result: &StudyResult) -> String {
    let mut out = String::with_capacity(32 * result.speeds_kmh.len() * result.zetas.len() * 3);
    out.push_str(COMFORT_HEADER);
    out.push('\n');
    for (speed, row) in result.speeds_kmh.iter().zip(&result.n_mv) {
        for (zeta, values) in result.zetas.iter().zip(row) {
            for point in Point::ALL {
                let _ = writeln!(out, "{speed},{zeta},{point},{:.6}", values[point as usize]);
            }
        }
    }
    out
}
pub(crate) fn reference_optimum_csv(result: &StudyResult) -> String {
    let mut out = String::new();
    out.push_str(OPTIMUM_HEADER);
    out.push('\n');
    for (speed, optima) in result.speeds_kmh.iter().zip(&result.optimum) {
        for point in Point::ALL {
            let o = optima[point as usize];
            let _ = writeln!(out, "{speed},{point},{:.6},{:.6}", o.zeta_opt, o.n_mv_min);
        }
    }
    out
}
pub(crate) fn reference_compromise_csv(result: &StudyResult) -> String {
    let mut out = String::new();
    out.push_str(COMPROMISE_HEADER);
    out.push('\n');
    for c in &result.compromises {
        for (k, &i) in c.speed_indices.iter().enumerate() {
            for point in Point::ALL {
                let p = point as usize;
                let _ = writeln!(
                    out,
                    "{},{:.6},{},{point},{:.6},{:.6},{:.4}",
                    c.criterion.name(),
                    c.zeta,
                    result.speeds_kmh[i],
                    c.n_mv[k][p],
                    result.optimum[i][p].n_mv_min,
                    result.loss_percent(c, k, point),
                );
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::matrices::Vehicle;
    use crate::model::params::VehicleParams;
    use crate::report::tables;
    use crate::study::{self, Grid};
    use crate::track::TrackQuality;

    fn assert_same_files(model: &ComfortModel, config: &StudyConfig) {
        let new = study::run(model, config, &|_, _| {}).unwrap();
        let old = reference_run(model, config, &|_, _| {}).unwrap();
        assert_eq!(new, old, "{config:?}");
        for (name, new, old) in [
            (
                "comfort.csv",
                tables::comfort_csv(&new),
                reference_comfort_csv(&old),
            ),
            (
                "optimum.csv",
                tables::optimum_csv(&new),
                reference_optimum_csv(&old),
            ),
            (
                "compromise.csv",
                tables::compromise_csv(&new),
                reference_compromise_csv(&old),
            ),
        ] {
            assert!(new == old, "{name} differs for {config:?}");
        }
    }

    /// `railride study` on its defaults: the three CSV files byte for byte as before, and
    /// every number of the result to the bit.
    #[test]
    fn default_study_is_unchanged_to_the_bit() {
        let model = ComfortModel::standard(&Vehicle::new(&VehicleParams::default()).unwrap());
        assert_same_files(&model, &StudyConfig::default());
    }

    /// Other grids, tracks, ranges and weights, and a coach whose axles are not
    /// symmetric to the bit (the four-phase path of the slice).
    #[test]
    fn other_studies_are_unchanged_to_the_bit() {
        let model = ComfortModel::standard(&Vehicle::new(&VehicleParams::default()).unwrap());
        let grid = |s: &str| s.parse::<Grid>().unwrap();
        for config in [
            StudyConfig {
                speeds_kmh: grid("60:290:10"),
                zetas: grid("0.02:0.6:0.02"),
                track: TrackQuality::High,
                compromise_range_kmh: (120.0, 250.0),
                weights: [2.0, 0.5, 1.0],
            },
            StudyConfig {
                speeds_kmh: grid("200"),
                zetas: grid("0.1:0.3:0.1"),
                compromise_range_kmh: (200.0, 200.0),
                ..StudyConfig::default()
            },
            StudyConfig {
                speeds_kmh: grid("80:120:20"),
                zetas: grid("0.15"),
                compromise_range_kmh: (80.0, 100.0),
                ..StudyConfig::default()
            },
        ] {
            assert_same_files(&model, &config);
        }
        // the third axle 1e-8 m off the mirror image of the second
        let model = ComfortModel::standard(&Vehicle::new(&VehicleParams::default()).unwrap())
            .with_third_axle_shifted(1e-8);
        let config = StudyConfig {
            speeds_kmh: grid("50:300:25"),
            ..StudyConfig::default()
        };
        assert_same_files(&model, &config);
    }
}
