//! The study's CSV files and its printed summary.
//!
//! Speeds and damping ratios are printed with `{}` (shortest round-trip form), so a grid
//! value reads as the user wrote it (`0.08`, not `0.08000000000000002`, which
//! [`Grid::values`](crate::study::Grid::values) already rounds away). N_MV, optimal damping
//! ratios and losses get a fixed number of decimals: six for N_MV (well below the 1e-4
//! relative accuracy of the quadrature) and for zeta (well below the 1e-3 of the optimiser),
//! four for losses in percent. The CSV writers build their rows by hand
//! (`number::push_fixed`, the grid values formatted once): the same bytes as `write!` with
//! `{}` and `{:.6}`, at a fraction of the cost.

use std::fmt::Write;

use super::number::{push_fixed, shortest};
use crate::model::points::Point;
use crate::study::{Compromise, StudyResult};

/// Header of `comfort.csv`.
pub const COMFORT_HEADER: &str = "speed_kmh,zeta,point,n_mv";
/// Header of `optimum.csv`.
pub const OPTIMUM_HEADER: &str = "speed_kmh,point,zeta_opt,n_mv_min";
/// Header of `compromise.csv`.
pub const COMPROMISE_HEADER: &str = "criterion,zeta_c,speed_kmh,point,n_mv,n_mv_min,loss_percent";

/// N_MV for every speed x damping ratio x point of the grid.
pub fn comfort_csv(result: &StudyResult) -> String {
    let (speeds, zetas) = (shortest(&result.speeds_kmh), shortest(&result.zetas));
    let mut out = String::with_capacity(32 * speeds.len() * zetas.len() * 3);
    out.push_str(COMFORT_HEADER);
    out.push('\n');
    for (speed, row) in speeds.iter().zip(&result.n_mv) {
        for (zeta, values) in zetas.iter().zip(row) {
            for point in Point::ALL {
                for field in [speed.as_str(), zeta, point.name()] {
                    out.push_str(field);
                    out.push(',');
                }
                push_fixed(&mut out, values[point as usize], 6);
                out.push('\n');
            }
        }
    }
    out
}

/// The optimal damping ratio and the minimum N_MV per speed and point.
pub fn optimum_csv(result: &StudyResult) -> String {
    let mut out = String::with_capacity(48 * result.speeds_kmh.len() * 3);
    out.push_str(OPTIMUM_HEADER);
    out.push('\n');
    for (speed, optima) in shortest(&result.speeds_kmh).iter().zip(&result.optimum) {
        for point in Point::ALL {
            let o = optima[point as usize];
            for field in [speed.as_str(), point.name()] {
                out.push_str(field);
                out.push(',');
            }
            push_fixed(&mut out, o.zeta_opt, 6);
            out.push(',');
            push_fixed(&mut out, o.n_mv_min, 6);
            out.push('\n');
        }
    }
    out
}

/// One row per criterion x speed in the compromise range x point: N_MV at the compromise
/// damping against the point's own minimum at that speed.
pub fn compromise_csv(result: &StudyResult) -> String {
    let speeds = shortest(&result.speeds_kmh);
    let rows: usize = result
        .compromises
        .iter()
        .map(|c| c.speed_indices.len())
        .sum();
    let mut out = String::with_capacity(80 * 3 * rows + 64);
    out.push_str(COMPROMISE_HEADER);
    out.push('\n');
    for c in &result.compromises {
        let mut prefix = format!("{},", c.criterion.name());
        push_fixed(&mut prefix, c.zeta, 6);
        prefix.push(',');
        for (k, &i) in c.speed_indices.iter().enumerate() {
            for point in Point::ALL {
                let p = point as usize;
                for field in [prefix.as_str(), &speeds[i], ",", point.name(), ","] {
                    out.push_str(field);
                }
                push_fixed(&mut out, c.n_mv[k][p], 6);
                out.push(',');
                push_fixed(&mut out, result.optimum[i][p].n_mv_min, 6);
                out.push(',');
                push_fixed(&mut out, result.loss_percent(c, k, point), 4);
                out.push('\n');
            }
        }
    }
    out
}

/// What a compromise costs one point over the compromise speed range, in percent of the
/// point's own optimum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loss {
    /// Largest loss [%].
    pub max_percent: f64,
    /// Speed of the largest loss [km/h].
    pub max_at_kmh: f64,
    /// Mean loss over the range [%].
    pub mean_percent: f64,
}

/// The loss of each point (C, B1, B2) under `compromise`.
pub fn losses(result: &StudyResult, compromise: &Compromise) -> [Loss; 3] {
    Point::ALL.map(|point| {
        let n = compromise.speed_indices.len();
        let mut loss = Loss {
            max_percent: f64::NEG_INFINITY,
            max_at_kmh: f64::NAN,
            mean_percent: 0.0,
        };
        for k in 0..n {
            let l = result.loss_percent(compromise, k, point);
            if l > loss.max_percent {
                loss.max_percent = l;
                loss.max_at_kmh = result.speeds_kmh[compromise.speed_indices[k]];
            }
            loss.mean_percent += l / n as f64;
        }
        loss
    })
}

/// Notes on optima that lie on an end of the damping grid: there the minimiser was
/// stopped by the grid, and the true optimum may lie outside `--zetas`.
pub fn bound_notes(result: &StudyResult) -> Vec<String> {
    let (lo, hi) = (result.zetas[0], result.zetas[result.zetas.len() - 1]);
    let mut notes = Vec::new();
    for point in Point::ALL {
        let p = point as usize;
        for (end, zeta, lower) in [("lower", lo, true), ("upper", hi, false)] {
            let speeds: Vec<f64> = result
                .optimum
                .iter()
                .zip(&result.speeds_kmh)
                .filter(|(o, _)| {
                    let z = o[p].zeta_opt;
                    o[p].at_bound && ((z - lo).abs() <= (z - hi).abs()) == lower
                })
                .map(|(_, &v)| v)
                .collect();
            if let (Some(first), Some(last)) = (speeds.first(), speeds.last()) {
                notes.push(format!(
                    "note: at {point} the optimum lies on the {end} end of the damping grid \
                     (zeta = {zeta}) at {} of {} speeds ({first} to {last} km/h); \
                     the true optimum may lie outside --zetas",
                    speeds.len(),
                    result.speeds_kmh.len(),
                ));
            }
        }
    }
    notes
}

/// The printed summary: the compromise per criterion, what it costs each point, and the
/// notes on optima at the grid bounds.
pub fn summary(result: &StudyResult) -> String {
    let mut out = String::new();
    let (lo, hi) = result.config.compromise_range_kmh;
    let _ = writeln!(out, "compromise damping over {lo} to {hi} km/h:");
    for c in &result.compromises {
        let _ = writeln!(
            out,
            "  {:<12} zeta_c = {:.4}   (criterion value {:.4})",
            c.criterion.name(),
            c.zeta,
            c.value
        );
        for (point, loss) in Point::ALL.iter().zip(losses(result, c)) {
            let _ = writeln!(
                out,
                "    {:<3} loss against its own optimum: max {:6.2} % (at {} km/h), mean {:6.2} %",
                point.name(),
                loss.max_percent,
                loss.max_at_kmh,
                loss.mean_percent
            );
        }
    }
    for note in bound_notes(result) {
        out.push_str(&note);
        out.push('\n');
    }
    out
}
