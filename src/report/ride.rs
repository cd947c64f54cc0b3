//! What `railride ride` prints and writes: the comfort table (time domain next to the
//! frequency domain), `ride.csv` and two SVG figures, staged like the study's outputs.

use std::fmt::Write;
use std::path::PathBuf;

use plotters::prelude::*;

use super::{ReportError, StagedOutput, StagedWriter};
use crate::model::points::Point;
use crate::ride::{RideConfig, RideResult, RideSample};

/// File names of the ride outputs, in the order they are written.
pub const RIDE_FILES: [&str; 3] = ["ride.csv", "aw_vs_time.svg", "aw_psd.svg"];

/// Columns of ride.csv.
pub const RIDE_CSV_HEADER: &str = "time_s,distance_m,eta_1_m,eta_2_m,eta_3_m,eta_4_m,\
acc_C_m_per_s2,acc_B1_m_per_s2,acc_B2_m_per_s2,aw_C_m_per_s2,aw_B1_m_per_s2,aw_B2_m_per_s2";

/// The frequency-domain side of the comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct FrequencyDomain {
    /// N_MV = 6 Phi^-1(0.95) sigma_w at C, B1, B2.
    pub n_mv: [f64; 3],
    /// The one-sided PSD of a_w in the spec's 1/pi convention at each Welch bin
    /// frequency of the ride (rad/s), per point.
    pub aw_psd: [Vec<f64>; 3],
}

impl FrequencyDomain {
    /// The library's frequency-domain N_MV and a_w PSD for the ride's operating point.
    pub fn of(
        model: &crate::comfort::ComfortModel,
        config: &RideConfig,
        result: &RideResult,
    ) -> Self {
        let (v, z, track) = (config.speed_m_per_s, config.zeta_c, &config.spectrum);
        let psd = |i: usize| {
            model.acceleration_psd(
                v,
                z,
                track,
                Point::ALL[i],
                crate::comfort::Weighting::Wab,
                &result.aw_psd[i].frequency,
            )
        };
        Self {
            n_mv: model.n_mv(v, z, track),
            aw_psd: [psd(0), psd(1), psd(2)],
        }
    }
}

/// The comfort table: per point the EN 12299 N_MV of the 5 s blocks, the Gaussian
/// estimate from the running rms, and the frequency-domain N_MV.
pub fn ride_summary(config: &RideConfig, result: &RideResult, freq: &FrequencyDomain) -> String {
    let mut out = format!(
        "ride: {:.0} s at {:.1} km/h, zeta_c {}, track A = {:e} rad m, seed {}, step {} s \
         (after {:.0} s of settling)\n",
        config.duration_s,
        config.speed_m_per_s * 3.6,
        config.zeta_c,
        config.spectrum.roughness_rad_m,
        config.seed,
        config.step_s,
        config.settle_s
    );
    out.push_str("point  N_MV(EN 12299)  N_gauss(time)  N_MV(frequency)\n");
    for (i, p) in Point::ALL.iter().enumerate() {
        let _ = writeln!(
            out,
            "{:<5}  {:>14.6}  {:>13.6}  {:>15.6}",
            p.name(),
            result.comfort[i].n_mv(),
            result.comfort[i].n_gauss(),
            freq.n_mv[i]
        );
    }
    out
}

/// ride.csv: the kept samples (every `record_every`-th step, not filtered).
pub fn ride_csv(result: &RideResult) -> String {
    let mut out = String::with_capacity(160 * result.history.len() + 200);
    out.push_str(RIDE_CSV_HEADER);
    out.push('\n');
    for s in &result.history {
        push_csv_row(&mut out, s);
    }
    out
}

/// One row of ride.csv: time and distance in shortest round-trip form, the rest in
/// exponent form.
fn push_csv_row(out: &mut String, s: &RideSample) {
    let _ = write!(out, "{},{}", s.time_s, s.distance_m);
    for v in s
        .heights_m
        .iter()
        .chain(&s.acc_m_per_s2)
        .chain(&s.aw_m_per_s2)
    {
        let _ = write!(out, ",{v:e}");
    }
    out.push('\n');
}

fn plot_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> ReportError {
    ReportError::Plot(e.to_string())
}

const BLUE_: RGBColor = RGBColor(0, 114, 178);
const ORANGE_: RGBColor = RGBColor(213, 94, 0);

/// Time bins of the a_w figure: a record of more than twice as many samples draws as the
/// minimum and maximum of each bin.
const ENVELOPE_BINS: usize = 1500;

/// What the a_w-against-time figure draws, gathered sample by sample: every sample of a
/// record of up to 2 x `ENVELOPE_BINS` (1,500) samples, and for a longer one the minimum
/// and the maximum of each run of ceil(samples / `ENVELOPE_BINS`) samples, in time order
/// (fixed size, whatever the ride's length). The same points for the same record
/// whether it was kept whole or streamed.
#[derive(Debug, Clone)]
pub struct TimeEnvelope {
    /// Samples per bin; 0 keeps every sample.
    per_bin: u64,
    /// Samples of the current bin so far.
    in_bin: u64,
    /// The current bin's first minimum and first maximum per point.
    bin: [((f64, f64), (f64, f64)); 3],
    points: [Vec<(f64, f64)>; 3],
    t_end_s: Option<f64>,
}

impl TimeEnvelope {
    /// For a record of `samples` samples.
    pub fn new(samples: u64) -> Self {
        let bins = ENVELOPE_BINS as u64;
        let per_bin = if samples <= 2 * bins {
            0
        } else {
            samples.div_ceil(bins)
        };
        let capacity = if per_bin == 0 { samples } else { 2 * bins } as usize;
        Self {
            per_bin,
            in_bin: 0,
            bin: [((0.0, 0.0), (0.0, 0.0)); 3],
            points: std::array::from_fn(|_| Vec::with_capacity(capacity)),
            t_end_s: None,
        }
    }

    /// Adds the next sample.
    pub fn push(&mut self, s: &RideSample) {
        self.t_end_s = Some(s.time_s);
        for (i, &y) in s.aw_m_per_s2.iter().enumerate() {
            let p = (s.time_s, y);
            if self.per_bin == 0 {
                self.points[i].push(p);
                continue;
            }
            let (lo, hi) = &mut self.bin[i];
            if self.in_bin == 0 {
                (*lo, *hi) = (p, p);
            } else {
                if p.1 < lo.1 {
                    *lo = p;
                }
                if p.1 > hi.1 {
                    *hi = p;
                }
            }
        }
        if self.per_bin > 0 {
            self.in_bin += 1;
            if self.in_bin == self.per_bin {
                self.close_bin();
            }
        }
    }

    fn close_bin(&mut self) {
        for (points, &(lo, hi)) in self.points.iter_mut().zip(&self.bin) {
            if lo.0 <= hi.0 {
                points.extend([lo, hi]);
            } else {
                points.extend([hi, lo]);
            }
        }
        self.in_bin = 0;
    }

    /// The points to draw per point C, B1, B2 (closing a last, shorter bin), and the time
    /// of the last sample.
    fn finish(mut self) -> ([Vec<(f64, f64)>; 3], Option<f64>) {
        if self.in_bin > 0 {
            self.close_bin();
        }
        (self.points, self.t_end_s)
    }
}

/// Weighted acceleration against time, one panel per point, from the kept history.
pub fn aw_against_time(result: &RideResult) -> Result<String, ReportError> {
    let mut envelope = TimeEnvelope::new(result.history.len() as u64);
    for s in &result.history {
        envelope.push(s);
    }
    draw_aw_against_time(envelope)
}

/// Weighted acceleration against time, one panel per point.
fn draw_aw_against_time(envelope: TimeEnvelope) -> Result<String, ReportError> {
    let (panels, t_end_s) = envelope.finish();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 900)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let t_end = t_end_s.unwrap_or(1.0);
        for (i, (area, points)) in root.split_evenly((3, 1)).iter().zip(panels).enumerate() {
            let peak = points.iter().fold(1e-9f64, |m, p| m.max(p.1.abs())) * 1.05;
            let mut chart = ChartBuilder::on(area)
                .caption(
                    format!("weighted acceleration a_w at {}", Point::ALL[i].name()),
                    ("sans-serif", 18),
                )
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(70)
                .build_cartesian_2d(0.0..t_end, -peak..peak)
                .map_err(plot_error)?;
            chart
                .configure_mesh()
                .x_desc("time [s]")
                .y_desc("a_w [m/s^2]")
                .draw()
                .map_err(plot_error)?;
            chart
                .draw_series(LineSeries::new(points, BLUE_))
                .map_err(plot_error)?;
        }
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

/// The Welch PSD of the simulated a_w against the frequency-domain PSD, one-sided per
/// Hz (2 x the spec's 1/pi density), log scales, 0.2-40 Hz.
pub fn aw_psd(result: &RideResult, freq: &FrequencyDomain) -> Result<String, ReportError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (900, 900)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        for (i, area) in root.split_evenly((3, 1)).iter().enumerate() {
            let psd = &result.aw_psd[i];
            let in_band = |w: f64| {
                let f = w / std::f64::consts::TAU;
                (0.2..=40.0).contains(&f)
            };
            let series = |density: &[f64]| -> Vec<(f64, f64)> {
                psd.frequency
                    .iter()
                    .zip(density)
                    .filter(|(w, d)| in_band(**w) && **d > 0.0)
                    .map(|(w, d)| (w / std::f64::consts::TAU, 2.0 * d))
                    .collect()
            };
            let sim = series(&psd.density);
            let model = series(&freq.aw_psd[i]);
            let (lo, hi) = sim
                .iter()
                .chain(&model)
                .fold((f64::INFINITY, 0.0f64), |(lo, hi), p| {
                    (lo.min(p.1), hi.max(p.1))
                });
            let lo = lo.max(hi * 1e-8).max(f64::MIN_POSITIVE);
            let mut chart = ChartBuilder::on(area)
                .caption(
                    format!("PSD of a_w at {}", Point::ALL[i].name()),
                    ("sans-serif", 18),
                )
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(70)
                .build_cartesian_2d((0.2..40.0).log_scale(), (lo * 0.5..hi * 2.0).log_scale())
                .map_err(plot_error)?;
            chart
                .configure_mesh()
                .x_desc("frequency [Hz]")
                .y_desc("PSD [(m/s^2)^2/Hz]")
                .y_label_formatter(&|v| format!("{v:.0e}"))
                .draw()
                .map_err(plot_error)?;
            chart
                .draw_series(LineSeries::new(sim, BLUE_))
                .map_err(plot_error)?
                .label("time domain (Welch)")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE_));
            chart
                .draw_series(LineSeries::new(model, ORANGE_.stroke_width(2)))
                .map_err(plot_error)?
                .label("frequency domain")
                .legend(|(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], ORANGE_.stroke_width(2))
                });
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .position(SeriesLabelPosition::LowerLeft)
                .draw()
                .map_err(plot_error)?;
        }
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

/// Renders and writes every ride output of a kept history into `out`; nothing appears
/// under a final name unless all of them could be rendered and written.
pub fn write_ride(
    result: &RideResult,
    freq: &FrequencyDomain,
    mut out: StagedOutput,
) -> Result<Vec<PathBuf>, ReportError> {
    let contents = [
        ride_csv(result),
        aw_against_time(result)?,
        aw_psd(result, freq)?,
    ];
    for (name, text) in RIDE_FILES.iter().zip(&contents) {
        out.stage(name, text.as_bytes())?;
    }
    out.commit()
}

/// The ride outputs written as the ride runs: `ride.csv` row by row (a staged, buffered
/// file) and the points of the a_w figure ([`TimeEnvelope`]); nothing grows with the
/// ride's length but the file. Feed it from [`run_ride_with`](crate::ride::run_ride_with),
/// then [`finish`](Self::finish) it.
#[derive(Debug)]
pub struct RideRecorder {
    out: StagedOutput,
    csv: StagedWriter,
    row: String,
    envelope: TimeEnvelope,
}

impl RideRecorder {
    /// Starts `ride.csv` in `out` (its header is written at once) for a ride that keeps
    /// `samples` samples ([`RideConfig::samples`]).
    pub fn new(mut out: StagedOutput, samples: u64) -> Result<Self, ReportError> {
        let mut csv = out.stream(RIDE_FILES[0])?;
        csv.write(format!("{RIDE_CSV_HEADER}\n").as_bytes())?;
        Ok(Self {
            out,
            csv,
            row: String::with_capacity(256),
            envelope: TimeEnvelope::new(samples),
        })
    }

    /// Records one kept sample.
    pub fn push(&mut self, sample: &RideSample) -> Result<(), ReportError> {
        self.row.clear();
        push_csv_row(&mut self.row, sample);
        self.envelope.push(sample);
        self.csv.write(self.row.as_bytes())
    }

    /// Completes `ride.csv`, renders the two figures and writes everything; nothing
    /// appears under a final name unless all of it could be rendered and written.
    pub fn finish(
        self,
        result: &RideResult,
        freq: &FrequencyDomain,
    ) -> Result<Vec<PathBuf>, ReportError> {
        let Self {
            mut out,
            csv,
            envelope,
            ..
        } = self;
        out.finish(csv)?;
        out.stage(RIDE_FILES[1], draw_aw_against_time(envelope)?.as_bytes())?;
        out.stage(RIDE_FILES[2], aw_psd(result, freq)?.as_bytes())?;
        out.commit()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ride::Psd;
    use crate::track::rng::Xoshiro256StarStar;

    // The figure's points as they were drawn before they were gathered sample by
    // sample (src/report/ride.rs of 01d8e0d), kept as the reference.
    fn envelope(points: &[(f64, f64)], bins: usize) -> Vec<(f64, f64)> {
        if points.len() <= 2 * bins {
            return points.to_vec();
        }
        let per = points.len().div_ceil(bins);
        let mut out = Vec::with_capacity(2 * bins);
        for chunk in points.chunks(per) {
            let lo = chunk
                .iter()
                .copied()
                .fold(chunk[0], |a, b| if b.1 < a.1 { b } else { a });
            let hi = chunk
                .iter()
                .copied()
                .fold(chunk[0], |a, b| if b.1 > a.1 { b } else { a });
            if lo.0 <= hi.0 {
                out.extend([lo, hi]);
            } else {
                out.extend([hi, lo]);
            }
        }
        out
    }

    fn reference_aw_against_time(result: &RideResult) -> Result<String, ReportError> {
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, (900, 900)).into_drawing_area();
            root.fill(&WHITE).map_err(plot_error)?;
            let t_end = result.history.last().map_or(1.0, |s| s.time_s);
            for (i, area) in root.split_evenly((3, 1)).iter().enumerate() {
                let points: Vec<(f64, f64)> = result
                    .history
                    .iter()
                    .map(|s| (s.time_s, s.aw_m_per_s2[i]))
                    .collect();
                let peak = points.iter().fold(1e-9f64, |m, p| m.max(p.1.abs())) * 1.05;
                let mut chart = ChartBuilder::on(area)
                    .caption(
                        format!("weighted acceleration a_w at {}", Point::ALL[i].name()),
                        ("sans-serif", 18),
                    )
                    .margin(12)
                    .x_label_area_size(40)
                    .y_label_area_size(70)
                    .build_cartesian_2d(0.0..t_end, -peak..peak)
                    .map_err(plot_error)?;
                chart
                    .configure_mesh()
                    .x_desc("time [s]")
                    .y_desc("a_w [m/s^2]")
                    .draw()
                    .map_err(plot_error)?;
                chart
                    .draw_series(LineSeries::new(envelope(&points, 1500), BLUE_))
                    .map_err(plot_error)?;
            }
            root.present().map_err(plot_error)?;
        }
        Ok(svg)
    }

    /// A history with runs of equal values (ties for the first minimum and maximum) and
    /// a minimum after the maximum in some bins.
    fn history(samples: usize) -> RideResult {
        let mut rng = Xoshiro256StarStar::seed_from_u64(7);
        let history = (0..samples)
            .map(|k| {
                let (a, b) = rng.normal_pair();
                let aw = [a, (b * 4.0).round() / 4.0, (k % 5) as f64 - 2.0];
                RideSample {
                    time_s: (k + 1) as f64 * 0.01,
                    distance_m: k as f64,
                    heights_m: [0.0; 4],
                    acc_m_per_s2: aw,
                    aw_m_per_s2: aw,
                }
            })
            .collect();
        let psd = Psd {
            frequency: vec![],
            density: vec![],
            segments: 0,
            bin_width: 1.0,
        };
        RideResult {
            comfort: std::array::from_fn(|_| crate::ride::ComfortStatistics::new(0.01).unwrap()),
            acc_rms_m_per_s2: [0.0; 3],
            aw_rms_m_per_s2: [0.0; 3],
            aw_psd: std::array::from_fn(|_| psd.clone()),
            acc_psd: std::array::from_fn(|_| psd.clone()),
            history,
            steps: samples as u64,
        }
    }

    /// Gathered sample by sample, the a_w figure has the points it had when it was drawn
    /// from the whole history, for every way a record divides into bins; the SVG is the
    /// same byte for byte.
    #[test]
    fn streamed_envelope_draws_the_figure_of_the_whole_history() {
        for samples in [0, 1, 2, 2999, 3000, 3001, 4500, 4501, 10_007, 30_000] {
            let result = history(samples);
            let mut streamed = TimeEnvelope::new(samples as u64);
            for s in &result.history {
                streamed.push(s);
            }
            let (points, t_end) = streamed.finish();
            for (i, points) in points.iter().enumerate() {
                let all: Vec<(f64, f64)> = result
                    .history
                    .iter()
                    .map(|s| (s.time_s, s.aw_m_per_s2[i]))
                    .collect();
                assert_eq!(points, &envelope(&all, ENVELOPE_BINS), "{samples} samples");
            }
            assert_eq!(t_end, result.history.last().map(|s| s.time_s));
            assert_eq!(
                aw_against_time(&result).unwrap(),
                reference_aw_against_time(&result).unwrap(),
                "{samples} samples"
            );
        }
    }
}
