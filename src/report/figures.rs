//! The study's SVG figures.
//!
//! Each figure is rendered into a string first (plotters' SVG backend), so that it can be
//! staged with the CSV files and appear only when everything was written. Without the
//! `ttf` feature plotters estimates text widths and leaves the fonts to the SVG viewer,
//! which keeps the build free of font libraries.

use plotters::prelude::*;

use super::ReportError;
use crate::model::points::Point;
use crate::study::StudyResult;

/// Damping ratios shown in the N_MV-against-speed figure when they lie on the grid.
pub const PREFERRED_ZETAS: [f64; 5] = [0.05, 0.10, 0.20, 0.30, 0.40];

/// Line colours, distinguishable in print and for the common colour-vision deficiencies
/// (Okabe-Ito).
const COLOURS: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
];

/// One curve.
struct Series {
    label: String,
    points: Vec<(f64, f64)>,
}

/// One chart of a figure; panels are stacked vertically and share the x axis label.
struct Panel {
    title: String,
    y_label: &'static str,
    series: Vec<Series>,
    /// Where the curves leave room: N_MV grows with speed, so its legends go top left.
    legend: SeriesLabelPosition,
}

const SPEED_LABEL: &str = "speed [km/h]";
const PANEL_SIZE: (u32, u32) = (900, 340);

fn plot_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> ReportError {
    ReportError::Plot(e.to_string())
}

/// [min, max] of the finite values, widened by 5 % (or by a unit for a single value) so
/// that curves do not run along the frame and a one-point grid still has an axis.
fn padded_range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.1 * lo.abs().max(1.0)
    };
    (lo - pad, hi + pad)
}

fn render(panels: &[Panel]) -> Result<String, ReportError> {
    let mut svg = String::new();
    {
        let size = (PANEL_SIZE.0, PANEL_SIZE.1 * panels.len() as u32);
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        for (area, panel) in root.split_evenly((panels.len(), 1)).iter().zip(panels) {
            let all = || panel.series.iter().flat_map(|s| s.points.iter());
            let (x0, x1) = padded_range(all().map(|p| p.0));
            let (y0, y1) = padded_range(all().map(|p| p.1));
            let mut chart = ChartBuilder::on(area)
                .caption(&panel.title, ("sans-serif", 18))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(plot_error)?;
            chart
                .configure_mesh()
                .x_desc(SPEED_LABEL)
                .x_label_formatter(&|v| format!("{v:.0}"))
                .y_desc(panel.y_label)
                .draw()
                .map_err(plot_error)?;
            for (k, series) in panel.series.iter().enumerate() {
                let colour = COLOURS[k % COLOURS.len()];
                let points: Vec<(f64, f64)> = series
                    .points
                    .iter()
                    .copied()
                    .filter(|p| p.1.is_finite())
                    .collect();
                chart
                    .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))
                    .map_err(plot_error)?
                    .label(series.label.as_str())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                    });
                // A one-speed study has no line to see.
                if points.len() == 1 {
                    chart
                        .draw_series(PointSeries::of_element(
                            points,
                            4,
                            colour.filled(),
                            &|c, s, st| Circle::new(c, s, st),
                        ))
                        .map_err(plot_error)?;
                }
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .position(panel.legend.clone())
                .draw()
                .map_err(plot_error)?;
        }
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

/// Indices of the damping ratios to draw: the preferred ones that lie on the grid, or, when
/// fewer than two do, up to five spread evenly over the grid.
fn shown_zetas(zetas: &[f64]) -> Vec<usize> {
    let on_grid: Vec<usize> = PREFERRED_ZETAS
        .iter()
        .filter_map(|&z| zetas.iter().position(|&g| (g - z).abs() < 1e-9))
        .collect();
    if on_grid.len() >= 2 || zetas.len() < 2 {
        return if on_grid.is_empty() { vec![0] } else { on_grid };
    }
    let n = zetas.len().min(5);
    let mut picked: Vec<usize> = (0..n).map(|k| k * (zetas.len() - 1) / (n - 1)).collect();
    picked.dedup();
    picked
}

/// N_MV against speed at each point for several damping ratios.
pub fn n_mv_against_speed(result: &StudyResult) -> Result<String, ReportError> {
    let shown = shown_zetas(&result.zetas);
    let panels: Vec<Panel> = Point::ALL
        .iter()
        .map(|&point| Panel {
            title: format!("N_MV at {point}"),
            y_label: "N_MV",
            legend: SeriesLabelPosition::UpperLeft,
            series: shown
                .iter()
                .map(|&z| Series {
                    label: format!("zeta_c = {}", result.zetas[z]),
                    points: result
                        .speeds_kmh
                        .iter()
                        .zip(&result.n_mv)
                        .map(|(&v, row)| (v, row[z][point as usize]))
                        .collect(),
                })
                .collect(),
        })
        .collect();
    render(&panels)
}

fn per_point(result: &StudyResult, value: impl Fn(usize, usize) -> f64) -> Vec<Series> {
    Point::ALL
        .iter()
        .map(|&point| Series {
            label: point.name().to_string(),
            points: (0..result.speeds_kmh.len())
                .map(|i| (result.speeds_kmh[i], value(i, point as usize)))
                .collect(),
        })
        .collect()
}

/// The optimal damping ratio against speed for the three points.
pub fn optimal_zeta(result: &StudyResult) -> Result<String, ReportError> {
    render(&[Panel {
        title: "Damping ratio that minimises N_MV".into(),
        y_label: "zeta_opt",
        legend: SeriesLabelPosition::UpperRight,
        series: per_point(result, |i, p| result.optimum[i][p].zeta_opt),
    }])
}

/// The minimum N_MV against speed for the three points.
pub fn minimum_n_mv(result: &StudyResult) -> Result<String, ReportError> {
    render(&[Panel {
        title: "Minimum N_MV (each point at its own optimal damping)".into(),
        y_label: "N_MV min",
        legend: SeriesLabelPosition::UpperLeft,
        series: per_point(result, |i, p| result.optimum[i][p].n_mv_min),
    }])
}

/// N_MV at each compromise damping against the point's own minimum, over the compromise
/// speed range.
pub fn compromise(result: &StudyResult) -> Result<String, ReportError> {
    let panels: Vec<Panel> = Point::ALL
        .iter()
        .map(|&point| {
            let p = point as usize;
            let Some(first) = result.compromises.first() else {
                return Panel {
                    title: format!("N_MV at {point}"),
                    y_label: "N_MV",
                    series: Vec::new(),
                    legend: SeriesLabelPosition::UpperLeft,
                };
            };
            let mut series = vec![Series {
                label: "own optimum".into(),
                points: first
                    .speed_indices
                    .iter()
                    .map(|&i| (result.speeds_kmh[i], result.optimum[i][p].n_mv_min))
                    .collect(),
            }];
            series.extend(result.compromises.iter().map(|c| {
                Series {
                    label: format!("{} zeta_c = {:.3}", c.criterion.name(), c.zeta),
                    points: c
                        .speed_indices
                        .iter()
                        .zip(&c.n_mv)
                        .map(|(&i, values)| (result.speeds_kmh[i], values[p]))
                        .collect(),
                }
            }));
            Panel {
                title: format!("N_MV at {point}: compromise damping against the optimum"),
                y_label: "N_MV",
                series,
                legend: SeriesLabelPosition::UpperLeft,
            }
        })
        .collect();
    render(&panels)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn preferred_zetas_are_used_when_on_the_grid() {
        let zetas: Vec<f64> = (0..36).map(|i| (5 + i) as f64 / 100.0).collect();
        let shown: Vec<f64> = shown_zetas(&zetas).iter().map(|&i| zetas[i]).collect();
        assert_eq!(shown, vec![0.05, 0.1, 0.2, 0.3, 0.4]);
    }

    #[test]
    fn other_grids_are_spread_evenly() {
        let zetas = [0.11, 0.13, 0.15];
        assert_eq!(shown_zetas(&zetas), vec![0, 1, 2]);
        assert_eq!(shown_zetas(&[0.12]), vec![0]);
    }
}
