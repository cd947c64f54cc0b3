//! The `railride` command: modal analysis, comfort at one operating point, the full
//! damping study and a time-domain ride. Parsing and printing only; the work is in the library.

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{CommandFactory, Parser, Subcommand, error::ErrorKind};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use railride::comfort::ComfortModel;
use railride::error::Range;
use railride::model::modes::modes;
use railride::report::ride::{FrequencyDomain, RideRecorder};
use railride::report::track::{TrackColumns, TrackRecord, track_csv, write_track_csv};
use railride::report::{self, StagedOutput};
use railride::ride::run::{RIDE_DURATION_S, RIDE_STEP_S};
use railride::ride::{RideConfig, run_ride_with};
use railride::study::{self, Grid, StudyConfig};
use railride::track::SPEED_RANGE_KM_PER_H;
use railride::track::{TrackQuality, TrackSpectrum};
use railride::{Error, Vehicle, VehicleParams};

/// Largest speed x damping grid the study accepts: about 200 MB of comfort.csv.
const MAX_GRID_POINTS: usize = 2_000_000;

#[derive(Parser)]
#[command(
    name = "railride",
    version,
    about = "Vertical ride comfort (EN 12299 N_MV) of a railway coach with a flexible carbody",
    after_help = "Exit status: 0 on success, 2 for a bad command line, 1 for a bad parameter \
                  file or a failure while computing or writing."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Natural frequencies, damping ratios and dominant motions of the 7 modes.
    Modes {
        /// Secondary vertical damping ratio zeta_c.
        #[arg(long, value_name = "Z", default_value_t = 0.15, value_parser = parse_zeta, allow_negative_numbers = true)]
        zeta: f64,
        #[command(flatten)]
        params: ParamsArg,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// N_MV at the carbody centre (C) and above the bogies (B1, B2) at one speed and damping.
    Comfort {
        /// Running speed [km/h].
        #[arg(long, value_name = "V", value_parser = parse_speed, allow_negative_numbers = true)]
        speed_kmh: f64,
        /// Secondary vertical damping ratio zeta_c.
        #[arg(long, value_name = "Z", value_parser = parse_zeta, allow_negative_numbers = true)]
        zeta: f64,
        #[command(flatten)]
        track: TrackArg,
        #[command(flatten)]
        params: ParamsArg,
        /// Print a JSON object instead of one `point value` line per point.
        #[arg(long)]
        json: bool,
    },
    /// Sweep speed x damping ratio; optimum and compromise damping; CSV files and SVG figures.
    Study {
        /// Speeds [km/h], start:end:step (inclusive).
        #[arg(
            long,
            value_name = "START:END:STEP",
            default_value = "50:300:1",
            allow_hyphen_values = true
        )]
        speeds: Grid,
        /// Damping ratios zeta_c, start:end:step (inclusive).
        #[arg(
            long,
            value_name = "START:END:STEP",
            default_value = "0.05:0.40:0.01",
            allow_hyphen_values = true
        )]
        zetas: Grid,
        #[command(flatten)]
        track: TrackArg,
        /// Output directory (created if missing).
        #[arg(long, value_name = "DIR", default_value = "results")]
        out: PathBuf,
        #[command(flatten)]
        params: ParamsArg,
        /// Speed range [km/h] of the compromise damping, low:high (inclusive).
        #[arg(long, value_name = "LOW:HIGH", default_value = "50:300", value_parser = parse_speed_range, allow_hyphen_values = true)]
        compromise_range: (f64, f64),
        /// Weights of C, B1, B2 in the weighted-sum compromise criterion.
        #[arg(long, value_name = "W_C,W_B1,W_B2", default_value = "1,1,1", value_parser = parse_weights, allow_hyphen_values = true)]
        weights: [f64; 3],
    },
    /// A random ORE B176 rail as the coach meets it at a constant speed, as CSV: time,
    /// distance and the leading axle's height (or the four axle heights).
    Track {
        /// Running speed [km/h].
        #[arg(long, value_name = "V", value_parser = parse_speed, allow_negative_numbers = true)]
        speed_kmh: f64,
        /// Length of the record [s].
        #[arg(long, value_name = "T", allow_negative_numbers = true)]
        duration: f64,
        /// Time between samples [s].
        #[arg(
            long,
            value_name = "H",
            default_value_t = 1e-3,
            allow_negative_numbers = true
        )]
        step: f64,
        #[command(flatten)]
        track: TrackArg,
        /// Seed of the rail (the FMU's `track.seed` draws the same rail).
        #[arg(long, value_name = "S", default_value_t = 1)]
        seed: u64,
        /// Write the four axle heights instead of the leading axle's.
        #[arg(long)]
        axles: bool,
        /// Output CSV file (written complete or not at all).
        #[arg(long, value_name = "FILE.csv")]
        out: PathBuf,
        #[command(flatten)]
        params: ParamsArg,
    },
    /// Time-domain ride on a random ORE B176 rail through the FMU's stepping code: EN 12299
    /// N_MV (5 s blocks) and the Gaussian estimate next to the frequency-domain N_MV;
    /// ride.csv and SVG figures.
    Ride {
        /// Running speed [km/h].
        #[arg(long, value_name = "V", value_parser = parse_speed, allow_negative_numbers = true)]
        speed_kmh: f64,
        /// Secondary vertical damping ratio zeta_c.
        #[arg(long, value_name = "Z", value_parser = parse_zeta, allow_negative_numbers = true)]
        zeta: f64,
        #[command(flatten)]
        track: TrackArg,
        /// Recorded duration [s], after 20 s of settling that is discarded.
        #[arg(
            long,
            value_name = "S",
            default_value_t = 300.0,
            value_parser = parse_duration,
            allow_negative_numbers = true
        )]
        duration: f64,
        /// Seed of the random rail.
        #[arg(long, value_name = "SEED", default_value_t = 1)]
        seed: u64,
        /// Time step [s].
        #[arg(
            long,
            value_name = "H",
            default_value_t = 0.001,
            value_parser = parse_step,
            allow_negative_numbers = true
        )]
        step: f64,
        /// Output directory (created if missing).
        #[arg(long, value_name = "DIR", default_value = "ride")]
        out: PathBuf,
        #[command(flatten)]
        params: ParamsArg,
    },
    /// Print the vehicle parameters as JSON (the defaults, or a checked --params file): a
    /// starting point for your own parameter file.
    Params {
        #[command(flatten)]
        params: ParamsArg,
    },
}

#[derive(clap::Args)]
struct ParamsArg {
    /// JSON file of vehicle parameters; missing fields keep the reference coach's values.
    #[arg(long = "params", value_name = "FILE")]
    file: Option<PathBuf>,
}

#[derive(clap::Args)]
struct TrackArg {
    /// Track quality: low, high, or the ORE B176 roughness A [rad m].
    #[arg(
        long,
        value_name = "low|high|A",
        default_value = "low",
        allow_hyphen_values = true
    )]
    track: TrackQuality,
}

fn parse_zeta(s: &str) -> Result<f64, String> {
    let z: f64 = s.parse().map_err(|_| format!("`{s}` is not a number"))?;
    ComfortModel::check_zeta(z).map_err(|e| e.to_string())
}

fn parse_speed(s: &str) -> Result<f64, String> {
    let v: f64 = s.parse().map_err(|_| format!("`{s}` is not a number"))?;
    Error::check("speed [km/h]", v, SPEED_RANGE_KM_PER_H).map_err(|e| e.to_string())
}

fn parse_duration(s: &str) -> Result<f64, String> {
    let d: f64 = s.parse().map_err(|_| format!("`{s}` is not a number"))?;
    Error::check("ride duration [s]", d, RIDE_DURATION_S).map_err(|e| e.to_string())
}

fn parse_step(s: &str) -> Result<f64, String> {
    let h: f64 = s.parse().map_err(|_| format!("`{s}` is not a number"))?;
    Error::check("time step [s]", h, RIDE_STEP_S).map_err(|e| e.to_string())
}

fn parse_speed_range(s: &str) -> Result<(f64, f64), String> {
    let parts: Vec<&str> = s.split(':').collect();
    let [lo, hi] = parts.as_slice() else {
        return Err(format!("`{s}`: expected low:high in km/h"));
    };
    let (lo, hi) = (parse_speed(lo)?, parse_speed(hi)?);
    Error::check(
        "compromise speed range end [km/h]",
        hi,
        Range::closed(lo, f64::INFINITY).describe("at least the start of the range"),
    )
    .map_err(|e| e.to_string())?;
    Ok((lo, hi))
}

fn parse_weights(s: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = s.split(',').collect();
    let [c, b1, b2] = parts.as_slice() else {
        return Err(format!("`{s}`: expected three weights w_C,w_B1,w_B2"));
    };
    let mut weights = [0.0; 3];
    for ((w, text), name) in weights.iter_mut().zip([c, b1, b2]).zip(["C", "B1", "B2"]) {
        let value: f64 = text
            .trim()
            .parse()
            .map_err(|_| format!("weight of {name}: `{text}` is not a number"))?;
        *w = Error::check(&format!("weight {name}"), value, Range::non_negative())
            .map_err(|e| e.to_string())?;
    }
    Ok(weights)
}

/// A failure after the command line was accepted (exit status 1).
struct Failure(String);

impl<E: std::fmt::Display> From<E> for Failure {
    fn from(e: E) -> Self {
        Failure(e.to_string())
    }
}

fn load_params(arg: &ParamsArg) -> Result<VehicleParams, Failure> {
    let Some(path) = &arg.file else {
        return Ok(VehicleParams::default());
    };
    let text = std::fs::read_to_string(path).map_err(|e| {
        Failure(format!(
            "cannot read parameter file {}: {e}",
            path.display()
        ))
    })?;
    VehicleParams::from_json(&text).map_err(|e| Failure(format!("{}: {e}", path.display())))
}

/// Writes to stdout. A closed pipe (`railride modes | head -1`) is the reader's choice,
/// not an error; `print!` would panic on it.
fn emit(text: &str) -> Result<(), Failure> {
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(Failure(format!("writing to stdout: {e}")))
        }
        _ => Ok(()),
    }
}

/// A usage error found after parsing (a combination of arguments): clap's format and
/// exit status 2, with the usage line of `subcommand`.
fn usage_error(subcommand: &str, message: impl std::fmt::Display) -> ! {
    let mut command = Cli::command();
    command.build();
    command
        .find_subcommand_mut(subcommand)
        .expect("the subcommand exists")
        .error(ErrorKind::ValueValidation, message)
        .exit()
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure(message)) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run(command: Command) -> Result<(), Failure> {
    match command {
        Command::Modes { zeta, params, json } => {
            let vehicle = Vehicle::new(&load_params(&params)?)?;
            let list = modes(&vehicle, &vehicle.matrices_for_zeta(zeta));
            if json {
                emit(&(report::modes_json(zeta, &list) + "\n"))?;
            } else {
                emit(&report::modes_table(&list))?;
            }
        }
        Command::Comfort {
            speed_kmh,
            zeta,
            track,
            params,
            json,
        } => {
            let vehicle = Vehicle::new(&load_params(&params)?)?;
            let spectrum = TrackSpectrum::ore_b176(track.track);
            let n_mv = ComfortModel::standard(&vehicle).n_mv(speed_kmh / 3.6, zeta, &spectrum);
            if json {
                let text = report::comfort_json(speed_kmh, zeta, spectrum.roughness_rad_m, n_mv);
                emit(&(text + "\n"))?;
            } else {
                emit(&report::comfort_lines(n_mv))?;
            }
        }
        Command::Study {
            speeds,
            zetas,
            track,
            out,
            params,
            compromise_range,
            weights,
        } => {
            let config = StudyConfig {
                speeds_kmh: speeds,
                zetas,
                track: track.track,
                compromise_range_kmh: compromise_range,
                weights,
            };
            check_study(&config);
            let vehicle = Vehicle::new(&load_params(&params)?)?;
            study(&vehicle, &config, &out)?;
        }
        Command::Track {
            speed_kmh,
            duration,
            step,
            track,
            seed,
            axles,
            out,
            params,
        } => {
            let record = TrackRecord {
                speed_m_per_s: speed_kmh / 3.6,
                duration_s: duration,
                step_s: step,
                spectrum: TrackSpectrum::ore_b176(track.track),
                seed,
                columns: if axles {
                    TrackColumns::Axles
                } else {
                    TrackColumns::Leading
                },
            };
            if let Err(e) = record.validate() {
                usage_error("track", e);
            }
            let csv = track_csv(&load_params(&params)?, &record)?;
            let path = write_track_csv(&out, &csv)?;
            emit(&format!(
                "wrote {} samples to {}\n",
                record.samples(),
                path.display()
            ))?;
        }
        Command::Ride {
            speed_kmh,
            zeta,
            track,
            duration,
            seed,
            step,
            out,
            params,
        } => {
            let mut config = RideConfig::new(
                speed_kmh / 3.6,
                zeta,
                TrackSpectrum::ore_b176(track.track),
                seed,
            );
            config.duration_s = duration;
            config.step_s = step;
            // about 100 samples per second in ride.csv
            config.record_every = ((0.01 / step).round() as usize).max(1);
            ride(&load_params(&params)?, &config, &out)?;
        }
        Command::Params { params } => emit(&(load_params(&params)?.to_json() + "\n"))?,
    }
    Ok(())
}

/// Everything about the study's arguments that clap cannot check one value at a time.
fn check_study(config: &StudyConfig) {
    for zeta in [config.zetas.start, config.zetas.end] {
        if let Err(e) = ComfortModel::check_zeta(zeta) {
            usage_error("study", format!("--zetas: {e}"));
        }
    }
    if let Err(e) = config.validate() {
        usage_error("study", e);
    }
    let points = config.speeds_kmh.len() * config.zetas.len();
    if points > MAX_GRID_POINTS {
        usage_error(
            "study",
            format!(
                "the study grid has {} speeds x {} damping ratios = {points} points; \
             at most {MAX_GRID_POINTS} are allowed",
                config.speeds_kmh.len(),
                config.zetas.len()
            ),
        );
    }
}

fn study(vehicle: &Vehicle, config: &StudyConfig, out: &Path) -> Result<(), Failure> {
    // Before the work: an unusable output directory is reported at once.
    let staged = StagedOutput::new(out)?;
    let model = ComfortModel::standard(vehicle);
    let bar = progress_bar(config.speeds_kmh.len());
    let result = study::run(&model, config, &|done, _total| {
        bar.set_position(done as u64)
    });
    bar.finish_and_clear();
    let result = result?;
    let written = report::write_study(&result, staged)?;
    emit(&report::tables::summary(&result))?;
    emit(&format!(
        "wrote {} files to {}\n",
        written.len(),
        out.display()
    ))
}

/// The ride streams ride.csv and the figure's points as it runs: memory stays the same for
/// a 5 minute and a 24 hour ride.
fn ride(params: &VehicleParams, config: &RideConfig, out: &Path) -> Result<(), Failure> {
    let staged = StagedOutput::new(out)?;
    let mut recorder = RideRecorder::new(staged, config.samples()?)?;
    let result = run_ride_with(params, config, |sample| {
        recorder.push(sample).map_err(Failure::from)
    })?;
    let model = ComfortModel::standard(&Vehicle::new(params)?);
    let freq = FrequencyDomain::of(&model, config, &result);
    let written = recorder.finish(&result, &freq)?;
    emit(&report::ride::ride_summary(config, &result, &freq))?;
    emit(&format!(
        "wrote {} files to {}\n",
        written.len(),
        out.display()
    ))
}

/// A bar on stderr when it is a terminal; hidden when piped, so logs stay clean.
fn progress_bar(total: usize) -> ProgressBar {
    let target = if std::io::stderr().is_terminal() {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    };
    let bar = ProgressBar::with_draw_target(Some(total as u64), target);
    bar.set_style(
        ProgressStyle::with_template("{elapsed:>4} [{bar:40}] {pos}/{len} speeds")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar
}
