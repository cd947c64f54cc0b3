//! What the `railride` command prints and writes: the modes table, the comfort lines, the
//! study's CSV files, summary and SVG figures.
//!
//! This layer sits on top of [`model`](crate::model) and [`study`](crate::study) and is the
//! only part of the library that touches files; the binary stays a thin argument parser.
//! Every output is written through [`StagedOutput`] (built in memory first, or, for a long
//! ride's `ride.csv`, streamed as it is produced), so a failure leaves no complete-looking
//! file behind.

pub mod figures;
mod number;
pub mod ride;
pub mod staging;
pub mod tables;
pub mod track;

use std::fmt::{self, Write};
use std::path::{Path, PathBuf};

use serde_json::json;

use crate::model::modes::Mode;
use crate::model::points::Point;
use crate::study::StudyResult;

pub use staging::{StagedOutput, StagedWriter};

/// A failure while writing outputs. Messages name the file, because the user has to act
/// on it (permissions, disk space, a file where a directory was expected).
#[derive(Debug)]
pub enum ReportError {
    /// A file system operation failed on `path`.
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// plotters could not draw a figure.
    Plot(String),
}

impl ReportError {
    /// An I/O error on `path`.
    pub fn io(path: &Path, source: std::io::Error) -> Self {
        Self::Io {
            path: path.to_path_buf(),
            source,
        }
    }
}

impl fmt::Display for ReportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io { path, source } => write!(f, "{}: {source}", path.display()),
            Self::Plot(msg) => write!(f, "drawing a figure: {msg}"),
        }
    }
}

impl std::error::Error for ReportError {}

/// File names of the study outputs, in the order they are written.
pub const STUDY_FILES: [&str; 7] = [
    "comfort.csv",
    "optimum.csv",
    "compromise.csv",
    "n_mv_vs_speed.svg",
    "optimal_zeta.svg",
    "minimum_n_mv.svg",
    "compromise.svg",
];

/// Renders every study output and writes them into `out`; returns the written paths.
/// Nothing appears under a final name unless every file could be rendered and written.
pub fn write_study(
    result: &StudyResult,
    mut out: StagedOutput,
) -> Result<Vec<PathBuf>, ReportError> {
    let contents: [String; 7] = [
        tables::comfort_csv(result),
        tables::optimum_csv(result),
        tables::compromise_csv(result),
        figures::n_mv_against_speed(result)?,
        figures::optimal_zeta(result)?,
        figures::minimum_n_mv(result)?,
        figures::compromise(result)?,
    ];
    for (name, text) in STUDY_FILES.iter().zip(&contents) {
        out.stage(name, text.as_bytes())?;
    }
    out.commit()
}

/// The modes as an aligned table, one line per mode.
pub fn modes_table(modes: &[Mode]) -> String {
    let mut out = String::from("mode  frequency [Hz]  damping ratio  dominant motion\n");
    for (k, m) in modes.iter().enumerate() {
        let _ = writeln!(
            out,
            "{:>4}  {:>14.4}  {:>13.4}  {}",
            k + 1,
            m.frequency_hz,
            m.damping_ratio,
            m.motion
        );
    }
    out
}

/// The modes as a JSON array of `{frequency_hz, damping_ratio, motion}`.
pub fn modes_json(zeta_c: f64, modes: &[Mode]) -> String {
    let list: Vec<_> = modes
        .iter()
        .map(|m| {
            json!({
                "frequency_hz": m.frequency_hz,
                "damping_ratio": m.damping_ratio,
                "motion": m.motion.to_string(),
            })
        })
        .collect();
    serde_json::to_string_pretty(&json!({ "zeta_c": zeta_c, "modes": list }))
        .expect("plain values serialise")
}

/// Decimals of N_MV on the command line and in the CSV files.
pub const N_MV_DECIMALS: usize = 6;

/// `C <value>`, `B1 <value>`, `B2 <value>`, one line each: easy to read and to `grep`.
pub fn comfort_lines(n_mv: [f64; 3]) -> String {
    Point::ALL
        .iter()
        .map(|&p| format!("{p} {:.*}\n", N_MV_DECIMALS, n_mv[p as usize]))
        .collect()
}

/// The comfort result as JSON, with the inputs that produced it and full precision.
pub fn comfort_json(speed_kmh: f64, zeta_c: f64, roughness_rad_m: f64, n_mv: [f64; 3]) -> String {
    let value = json!({
        "speed_kmh": speed_kmh,
        "zeta_c": zeta_c,
        "track_roughness_rad_m": roughness_rad_m,
        "n_mv": { "C": n_mv[0], "B1": n_mv[1], "B2": n_mv[2] },
    });
    serde_json::to_string_pretty(&value).expect("plain values serialise")
}
