//! A random ORE B176 rail sampled in time as a coach would meet it, as CSV: the input of
//! masters that bring their own track (the `railride track` command, and the fmpy
//! example `examples/python/external_track.py`).
//!
//! The rail is [`TrackSource::random`], the same rail the FMU's `random` source draws for
//! the same seed and spectrum; the carbody centre is at distance V t, axle j at V t + d_j.

use std::fmt::Write;
use std::path::{Path, PathBuf};

use super::{ReportError, StagedOutput};
use crate::error::{Error, Range};
use crate::model::params::VehicleParams;
use crate::track::{AxleOffsets, TrackSource, TrackSpectrum};

/// Which heights a track record holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrackColumns {
    /// The leading axle only (a measured profile, delayed by the master or the FMU).
    Leading,
    /// All four axles.
    Axles,
}

/// What to sample: a constant speed, a duration and a time step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackRecord {
    /// Running speed [m/s], > 0.
    pub speed_m_per_s: f64,
    /// Length of the record \[s\], > 0.
    pub duration_s: f64,
    /// Time between samples \[s\], > 0 and at most the duration.
    pub step_s: f64,
    /// The rail's spectrum.
    pub spectrum: TrackSpectrum,
    /// The rail's seed.
    pub seed: u64,
    /// Leading axle or all four.
    pub columns: TrackColumns,
}

/// Most samples a record may have (about 100 MB of CSV with four axles).
pub const MAX_SAMPLES: f64 = 1e6;

impl TrackRecord {
    /// Checks every field; the message names the value and the allowed range.
    pub fn validate(&self) -> Result<(), Error> {
        Error::check(
            "speed [m/s]",
            self.speed_m_per_s,
            crate::track::SPEED_RANGE_M_PER_S,
        )?;
        Error::check("duration [s]", self.duration_s, Range::positive())?;
        Error::check(
            "time step [s]",
            self.step_s,
            Range::open(0.0, self.duration_s).describe("positive and below the duration"),
        )?;
        let samples = (self.duration_s / self.step_s).floor() + 1.0;
        if samples > MAX_SAMPLES {
            return Err(Error::Argument(format!(
                "duration {} s / step {} s gives {samples} samples; at most {MAX_SAMPLES} are allowed",
                self.duration_s, self.step_s
            )));
        }
        Ok(())
    }

    /// Number of samples: t_k = k h for k = 0..n, t_k <= duration (to 1e-9 of a step).
    pub fn samples(&self) -> usize {
        (self.duration_s / self.step_s + 1e-9).floor() as usize + 1
    }
}

/// The record as CSV: `time_s,distance_m,eta_m` (distance and height of the leading
/// axle) or `time_s,distance_m,eta_1_m,...,eta_4_m` (distance of the carbody centre and
/// the four axle heights), 17 significant digits.
///
/// ```
/// use railride::VehicleParams;
/// use railride::report::track::{TrackColumns, TrackRecord, track_csv};
/// use railride::track::{TrackQuality, TrackSpectrum};
///
/// let record = TrackRecord {
///     speed_m_per_s: 250.0 / 3.6,
///     duration_s: 1.0,
///     step_s: 0.01,
///     spectrum: TrackSpectrum::ore_b176(TrackQuality::Low),
///     seed: 7,
///     columns: TrackColumns::Leading,
/// };
/// let csv = track_csv(&VehicleParams::default(), &record)?;
/// assert_eq!(csv.lines().count(), 1 + 101);
/// assert!(csv.starts_with("time_s,distance_m,eta_m\n0,"));
/// # Ok::<(), railride::Error>(())
/// ```
pub fn track_csv(params: &VehicleParams, record: &TrackRecord) -> Result<String, Error> {
    record.validate()?;
    params.validate()?;
    let axles = AxleOffsets::from_params(params);
    let mut source = TrackSource::random(record.spectrum, record.seed, &axles)?;
    let mut out = String::from(match record.columns {
        TrackColumns::Leading => "time_s,distance_m,eta_m\n",
        TrackColumns::Axles => "time_s,distance_m,eta_1_m,eta_2_m,eta_3_m,eta_4_m\n",
    });
    let leading_offset_m = axles.offsets_m()[0];
    for k in 0..record.samples() {
        let t = k as f64 * record.step_s;
        let centre_m = record.speed_m_per_s * t;
        let heights = source
            .axle_inputs(&axles, centre_m, record.speed_m_per_s, [0.0; 4])?
            .heights_m;
        // Writing into a String cannot fail.
        let _ = match record.columns {
            TrackColumns::Leading => writeln!(
                out,
                "{t},{},{:.16e}",
                centre_m + leading_offset_m,
                heights[0]
            ),
            TrackColumns::Axles => writeln!(
                out,
                "{t},{centre_m},{:.16e},{:.16e},{:.16e},{:.16e}",
                heights[0], heights[1], heights[2], heights[3]
            ),
        };
    }
    Ok(out)
}

/// Writes `csv` to `path` through [`StagedOutput`]: the file appears under its name only
/// once it was written in full.
pub fn write_track_csv(path: &Path, csv: &str) -> Result<PathBuf, ReportError> {
    let name = path
        .file_name()
        .and_then(|n| n.to_str())
        .ok_or_else(|| ReportError::io(path, std::io::Error::other("is not a file name")))?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let mut out = StagedOutput::new(dir)?;
    out.stage(name, csv.as_bytes())?;
    Ok(out.commit()?.remove(0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::{RandomTrack, TrackQuality};

    fn record(columns: TrackColumns) -> TrackRecord {
        TrackRecord {
            speed_m_per_s: 50.0,
            duration_s: 2.0,
            step_s: 0.01,
            spectrum: TrackSpectrum::ore_b176(TrackQuality::Low),
            seed: 3,
            columns,
        }
    }

    fn rows(csv: &str) -> Vec<Vec<f64>> {
        csv.lines()
            .skip(1)
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect()
    }

    #[test]
    fn leading_axle_is_the_random_rail_at_its_distance() {
        let params = VehicleParams::default();
        let csv = track_csv(&params, &record(TrackColumns::Leading)).unwrap();
        let rows = rows(&csv);
        assert_eq!(rows.len(), 201);
        let d1 = AxleOffsets::from_params(&params).offsets_m()[0];
        // An independent rail with the same seed, queried in order.
        let mut rail = RandomTrack::new(
            TrackSpectrum::ore_b176(TrackQuality::Low),
            3,
            crate::track::random::DEFAULT_SPACING_M,
        )
        .unwrap();
        for (k, r) in rows.iter().enumerate() {
            let t = k as f64 * 0.01;
            assert_eq!(r[0], t);
            assert_eq!(r[1], 50.0 * t + d1);
            assert_eq!(r[2], rail.height_at(50.0 * t + d1).unwrap());
        }
    }

    #[test]
    fn trailing_axles_repeat_the_leading_one_after_their_delay() {
        let params = VehicleParams::default();
        let rows = rows(&track_csv(&params, &record(TrackColumns::Axles)).unwrap());
        let d = AxleOffsets::from_params(&params).offsets_m();
        // Every axle stands on the one rail (rear axle first: queries in distance order).
        let mut rail = RandomTrack::new(
            TrackSpectrum::ore_b176(TrackQuality::Low),
            3,
            crate::track::random::DEFAULT_SPACING_M,
        )
        .unwrap();
        for r in rows.iter().take(50) {
            for j in (0..4).rev() {
                assert_eq!(r[2 + j], rail.height_at(r[1] + d[j]).unwrap());
            }
        }
    }

    #[test]
    fn bad_records_name_the_value() {
        let mut r = record(TrackColumns::Leading);
        r.step_s = 3.0;
        let e = track_csv(&VehicleParams::default(), &r)
            .unwrap_err()
            .to_string();
        assert!(e.contains("time step"), "{e}");
        r.step_s = 1e-7;
        r.duration_s = 1.0;
        let e = track_csv(&VehicleParams::default(), &r)
            .unwrap_err()
            .to_string();
        assert!(e.contains("samples"), "{e}");
    }
}
