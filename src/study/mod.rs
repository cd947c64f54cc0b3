//! The damping study (spec sections 1 and 9): N_MV over speed x damping ratio at C, B1,
//! B2; the optimal damping ratio per speed and point; the compromise damping for a speed
//! range.

pub mod grid;
#[cfg(test)]
mod reference;

use std::cell::RefCell;
use std::rc::Rc;

use rayon::prelude::*;

use crate::comfort::{ComfortModel, SpeedBasis, SpeedColumns, n_mv_from_sigma};
use crate::error::{Error, Range};
use crate::model::points::Point;
use crate::optimize::brent_minimize_with_ends;
use crate::track::{TrackQuality, TrackSpectrum};

pub use grid::Grid;

/// Tolerance of the optimum search in zeta_c: Brent stops within a third of this, so the
/// reported optimum is within 1e-3 of the true minimiser.
pub const ZETA_TOLERANCE: f64 = 3e-4;

/// How the compromise damping is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Criterion {
    /// Smallest worst-case N_MV over the three points and the speed range.
    Minimax,
    /// Smallest weighted sum over the points (weights for C, B1, B2) of the mean N_MV
    /// over the speed range.
    WeightedSum([f64; 3]),
}

impl Criterion {
    /// Name used in files.
    pub fn name(&self) -> &'static str {
        match self {
            Criterion::Minimax => "minimax",
            Criterion::WeightedSum(_) => "weighted_sum",
        }
    }
}

/// What the study computes, in user units.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyConfig {
    /// Speeds [km/h].
    pub speeds_kmh: Grid,
    /// Damping ratios zeta_c.
    pub zetas: Grid,
    /// Track quality.
    pub track: TrackQuality,
    /// Speed range [km/h] over which the compromise is chosen (inclusive).
    pub compromise_range_kmh: (f64, f64),
    /// Point weights of the weighted-sum criterion (C, B1, B2).
    pub weights: [f64; 3],
}

impl Default for StudyConfig {
    fn default() -> Self {
        Self {
            speeds_kmh: Grid::new(50.0, 300.0, 1.0).expect("valid default"),
            zetas: Grid::new(0.05, 0.40, 0.01).expect("valid default"),
            track: TrackQuality::Low,
            compromise_range_kmh: (50.0, 300.0),
            weights: [1.0, 1.0, 1.0],
        }
    }
}

impl StudyConfig {
    /// Checks speeds, damping ratios, the compromise range and the weights.
    pub fn validate(&self) -> Result<(), Error> {
        for (name, v) in [
            ("lowest speed [km/h]", self.speeds_kmh.start),
            ("highest speed [km/h]", self.speeds_kmh.end),
        ] {
            Error::check(name, v, crate::track::SPEED_RANGE_KM_PER_H)?;
        }
        Error::check("lowest zeta_c", self.zetas.start, Range::non_negative())?;
        let (lo, hi) = self.compromise_range_kmh;
        let speeds = self.speeds_kmh.values();
        let inside = speeds
            .iter()
            .filter(|&&v| v >= lo - 1e-9 && v <= hi + 1e-9)
            .count();
        if inside == 0 {
            return Err(Error::parameter(
                "compromise speed range start [km/h]",
                lo,
                Range::closed(self.speeds_kmh.start, self.speeds_kmh.end)
                    .describe("a range holding at least one study speed"),
            ));
        }
        for (name, w) in ["weight C", "weight B1", "weight B2"]
            .iter()
            .zip(self.weights)
        {
            Error::check(name, w, Range::non_negative())?;
        }
        if self.weights.iter().sum::<f64>() <= 0.0 {
            return Err(Error::parameter(
                "weight C",
                self.weights[0],
                Range::positive().describe("weights with a positive sum"),
            ));
        }
        Ok(())
    }
}

/// The damping ratio that minimises N_MV at one speed and point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Optimum {
    /// The minimiser, within [`ZETA_TOLERANCE`].
    pub zeta_opt: f64,
    /// N_MV at the minimiser.
    pub n_mv_min: f64,
    /// True when the minimum lies on an end of the damping range.
    pub at_bound: bool,
}

/// The compromise damping and what it costs each point.
#[derive(Debug, Clone, PartialEq)]
pub struct Compromise {
    /// The criterion.
    pub criterion: Criterion,
    /// The compromise damping ratio.
    pub zeta: f64,
    /// The criterion's value at `zeta`.
    pub value: f64,
    /// Indices of the study speeds inside the compromise range.
    pub speed_indices: Vec<usize>,
    /// N_MV at `zeta`, `[speed in range][point]`.
    pub n_mv: Vec<[f64; 3]>,
}

/// Everything the study computed.
#[derive(Debug, Clone, PartialEq)]
pub struct StudyResult {
    /// The configuration.
    pub config: StudyConfig,
    /// Speeds [km/h].
    pub speeds_kmh: Vec<f64>,
    /// Damping ratios.
    pub zetas: Vec<f64>,
    /// N_MV, `[speed][zeta][point]`.
    pub n_mv: Vec<Vec<[f64; 3]>>,
    /// Optimum per speed and point, `[speed][point]`.
    pub optimum: Vec<[Optimum; 3]>,
    /// Compromise by the minimax and the weighted-sum criteria.
    pub compromises: Vec<Compromise>,
}

impl StudyResult {
    /// Loss of `point` at speed index `i` under `compromise`, in percent of its optimum.
    pub fn loss_percent(&self, compromise: &Compromise, k: usize, point: Point) -> f64 {
        let i = compromise.speed_indices[k];
        let p = point as usize;
        100.0 * (compromise.n_mv[k][p] / self.optimum[i][p].n_mv_min - 1.0)
    }
}

/// Runs the study. `progress(done, total)` is called as speeds are finished (from worker
/// threads; it must be cheap and thread-safe).
///
/// ```
/// use railride::comfort::ComfortModel;
/// use railride::study::{self, Grid, StudyConfig};
/// use railride::{Vehicle, VehicleParams};
///
/// let model = ComfortModel::standard(&Vehicle::new(&VehicleParams::default())?);
/// let config = StudyConfig {
///     speeds_kmh: Grid::new(100.0, 300.0, 100.0)?,
///     zetas: Grid::new(0.05, 0.40, 0.05)?,
///     compromise_range_kmh: (100.0, 300.0),
///     ..StudyConfig::default()
/// };
/// let result = study::run(&model, &config, &|_done, _total| {})?;
/// assert_eq!(result.speeds_kmh, [100.0, 200.0, 300.0]);
/// // at 300 km/h each point's optimum is no worse than the best grid value
/// for p in 0..3 {
///     let grid_best = result.n_mv[2].iter().map(|z| z[p]).fold(f64::INFINITY, f64::min);
///     assert!(result.optimum[2][p].n_mv_min <= grid_best + 1e-9);
/// }
/// // the compromise damping ratio lies inside the damping range
/// let compromise = &result.compromises[0];
/// assert!(compromise.zeta >= 0.05 && compromise.zeta <= 0.40);
/// # Ok::<(), railride::Error>(())
/// ```
pub fn run(
    model: &ComfortModel,
    config: &StudyConfig,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<StudyResult, Error> {
    config.validate()?;
    let spectrum = TrackSpectrum::ore_b176(config.track);
    let speeds_kmh = config.speeds_kmh.values();
    let zetas = config.zetas.values();
    let speeds: Vec<f64> = speeds_kmh.iter().map(|v| v / 3.6).collect();
    let basis = model.speed_basis(&speeds, &spectrum);
    let n_mv: Vec<Vec<[f64; 3]>> = model
        .variances_on(&basis, &zetas)
        .into_iter()
        .map(|row| {
            row.into_iter()
                .map(|v| v.map(|s| n_mv_from_sigma(s.sqrt())))
                .collect()
        })
        .collect();
    // The optimum searches (per speed, on both cores) and the compromise searches (one
    // damping ratio after another, each evaluation in parallel over the speeds, with
    // serial steps between) run side by side, so that each fills the other's gaps.
    let (optimum, compromises) = rayon::join(
        || optimum_search(model, &spectrum, &speeds, &zetas, &n_mv, progress),
        || compromise_search(model, &basis, config, &speeds_kmh, &zetas, &n_mv),
    );
    Ok(StudyResult {
        config: config.clone(),
        speeds_kmh,
        zetas,
        n_mv,
        optimum,
        compromises,
    })
}

/// The damping ratio minimising N_MV at each speed and point, by Brent's method from the
/// grid's bracket, `[speed][point]`.
fn optimum_search(
    model: &ComfortModel,
    spectrum: &TrackSpectrum,
    speeds: &[f64],
    zetas: &[f64],
    n_mv: &[Vec<[f64; 3]>],
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Vec<[Optimum; 3]> {
    let total = speeds.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    speeds
        .par_iter()
        .zip(n_mv.par_iter())
        .map(|(&v, row)| {
            let slice = model.at_speed(v, spectrum);
            let result = Point::ALL.map(|point| {
                let values: Vec<f64> = row.iter().map(|r| r[point as usize]).collect();
                let (zeta_opt, n_mv_min) = refine_minimum(zetas, &values, |z| slice.n_mv(z, point));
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
        .collect()
}

/// The compromise damping ratio of each criterion over the compromise speed range.
fn compromise_search(
    model: &ComfortModel,
    basis: &SpeedBasis,
    config: &StudyConfig,
    speeds_kmh: &[f64],
    zetas: &[f64],
    n_mv: &[Vec<[f64; 3]>],
) -> Vec<Compromise> {
    let (lo, hi) = config.compromise_range_kmh;
    let speed_indices: Vec<usize> = (0..speeds_kmh.len())
        .filter(|&i| speeds_kmh[i] >= lo - 1e-9 && speeds_kmh[i] <= hi + 1e-9)
        .collect();
    let tables = CompromiseTables {
        columns: model.speed_columns(basis, &speed_indices),
        evaluated: RefCell::new(Vec::new()),
    };
    let at = |zeta: f64| tables.at(zeta);
    [Criterion::Minimax, Criterion::WeightedSum(config.weights)]
        .into_iter()
        .map(|criterion| {
            let evaluate = |table: &[[f64; 3]]| criterion_value(criterion, table);
            let on_grid: Vec<f64> = (0..zetas.len())
                .map(|z| {
                    let table: Vec<[f64; 3]> = speed_indices.iter().map(|&i| n_mv[i][z]).collect();
                    evaluate(&table)
                })
                .collect();
            let (zeta, value) = refine_minimum(zetas, &on_grid, |z| evaluate(&at(z)));
            Compromise {
                criterion,
                zeta,
                value,
                speed_indices: speed_indices.clone(),
                n_mv: at(zeta).to_vec(),
            }
        })
        .collect()
}

/// N_MV over the compromise range at one damping ratio after another, from the range's
/// columns of the grid's basis (a basis column depends only on its own speed). Every
/// table evaluated is kept: both criteria start from the same grid bracket when their
/// grid minima agree, and each ends on a damping ratio it has evaluated.
struct CompromiseTables<'a> {
    columns: SpeedColumns<'a>,
    evaluated: RefCell<Vec<(f64, NmvTable)>>,
}

/// N_MV `[speed][point]`.
type NmvTable = Rc<[[f64; 3]]>;

impl CompromiseTables<'_> {
    /// N_MV `[speed in range][point]` at damping ratio zeta_c.
    fn at(&self, zeta_c: f64) -> NmvTable {
        if let Some((_, table)) = self.evaluated.borrow().iter().find(|(z, _)| *z == zeta_c) {
            return Rc::clone(table);
        }
        let table: NmvTable = self
            .columns
            .variances(zeta_c)
            .into_iter()
            .map(|v| v.map(|s| n_mv_from_sigma(s.sqrt())))
            .collect();
        self.evaluated
            .borrow_mut()
            .push((zeta_c, Rc::clone(&table)));
        table
    }
}

fn criterion_value(criterion: Criterion, table: &[[f64; 3]]) -> f64 {
    match criterion {
        Criterion::Minimax => table
            .iter()
            .flatten()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max),
        Criterion::WeightedSum(w) => {
            let n = table.len() as f64;
            (0..3)
                .map(|p| w[p] * table.iter().map(|r| r[p]).sum::<f64>() / n)
                .sum::<f64>()
                / w.iter().sum::<f64>()
        }
    }
}

/// Minimum of `f` near the grid minimum of `values` (sampled at `zetas`): Brent's method
/// on the bracket formed by the grid neighbours of the smallest sample.
fn refine_minimum(zetas: &[f64], values: &[f64], f: impl Fn(f64) -> f64) -> (f64, f64) {
    let best = values
        .iter()
        .enumerate()
        .fold(0, |bi, (i, &v)| if v < values[bi] { i } else { bi });
    if zetas.len() < 2 {
        return (zetas[0], values[0]);
    }
    let lo = best.saturating_sub(1);
    let hi = (best + 1).min(zetas.len() - 1);
    brent_minimize_with_ends(
        f,
        (zetas[lo], values[lo]),
        (zetas[hi], values[hi]),
        ZETA_TOLERANCE,
    )
}
