//! A whole time-domain ride at constant speed on a random ORE B176 rail, through the
//! same [`Coach`] as the FMU: the engine of `railride ride` and of the agreement tests
//! against the frequency-domain study.
//!
//! The vehicle starts at rest (static equilibrium) on the rail, then runs
//! [`RideConfig::settle_s`] seconds whose results are discarded, so that the start-up
//! transient (the slowest mode, carbody bounce at about 1 Hz with zeta_c = 0.15, decays
//! as e^(-t / 1.1 s)) does not enter the statistics; the recorded ride follows on the
//! same rail. Everything of the recorded part is accumulated online (EN 12299
//! statistics, rms, Welch PSDs); the decimated time history is kept ([`run_ride`]) or
//! handed out sample by sample ([`run_ride_with`], what `railride ride` streams to
//! `ride.csv`).

use crate::coach::{Coach, IntegerParameter, Observable, Parameter};
use crate::error::{Error, Range};
use crate::model::params::VehicleParams;
use crate::model::parts::Axle;
use crate::model::points::Point;
use crate::ride::en12299::ComfortStatistics;
use crate::ride::welch::{Psd, Welch};
use crate::sim::Output;
use crate::track::TrackSpectrum;

/// Allowed ride durations \[s\]: at least one 5 s block, at most a day.
pub const RIDE_DURATION_S: Range = Range {
    min: 5.0,
    max: 86_400.0,
    min_inclusive: true,
    max_inclusive: true,
    description: None,
};
/// Allowed steps \[s\].
pub const RIDE_STEP_S: Range = Range {
    min: 1e-5,
    max: 0.01,
    min_inclusive: true,
    max_inclusive: true,
    description: None,
};

/// What to ride.
#[derive(Debug, Clone, PartialEq)]
pub struct RideConfig {
    /// Constant running speed V [m/s].
    pub speed_m_per_s: f64,
    /// Secondary damping ratio zeta_c.
    pub zeta_c: f64,
    /// The rail's spectrum.
    pub spectrum: TrackSpectrum,
    /// The rail's seed.
    pub seed: u64,
    /// Length of the recorded ride \[s\].
    pub duration_s: f64,
    /// Step \[s\].
    pub step_s: f64,
    /// Settling run before the record \[s\].
    pub settle_s: f64,
    /// Keep every n-th step in the time history (0: keep none).
    pub record_every: usize,
    /// Welch segment length \[samples\] (a power of two; halved until it fits the ride).
    pub welch_segment: usize,
}

impl RideConfig {
    /// A 5 minute ride at 1 kHz after 20 s of settling, history every 10 ms, Welch
    /// segments of 8192 samples (0.12 Hz bins at 1 kHz).
    pub fn new(speed_m_per_s: f64, zeta_c: f64, spectrum: TrackSpectrum, seed: u64) -> Self {
        Self {
            speed_m_per_s,
            zeta_c,
            spectrum,
            seed,
            duration_s: 300.0,
            step_s: 1e-3,
            settle_s: 20.0,
            record_every: 10,
            welch_segment: 8192,
        }
    }

    /// Number of samples the ride keeps: one every `record_every` steps of the record.
    pub fn samples(&self) -> Result<u64, Error> {
        let steps = steps_for("ride steps", self.duration_s, self.step_s)?;
        Ok(steps.checked_div(self.record_every as u64).unwrap_or(0))
    }
}

/// One kept instant of the ride.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RideSample {
    /// Time since the start of the record \[s\].
    pub time_s: f64,
    /// Distance of the carbody centre since the start of the settling run \[m\].
    pub distance_m: f64,
    /// Heights under the four axles \[m\].
    pub heights_m: [f64; 4],
    /// Carbody accelerations at C, B1, B2 [m/s^2].
    pub acc_m_per_s2: [f64; 3],
    /// W_ab-weighted accelerations at C, B1, B2 [m/s^2].
    pub aw_m_per_s2: [f64; 3],
}

/// The results of a ride.
#[derive(Debug, Clone)]
pub struct RideResult {
    /// EN 12299 statistics of the weighted accelerations at C, B1, B2.
    pub comfort: [ComfortStatistics; 3],
    /// rms of the carbody accelerations at C, B1, B2 over the record [m/s^2].
    pub acc_rms_m_per_s2: [f64; 3],
    /// rms of the weighted accelerations [m/s^2].
    pub aw_rms_m_per_s2: [f64; 3],
    /// Welch PSDs of the weighted accelerations (spec's 1/pi convention, rad/s).
    pub aw_psd: [Psd; 3],
    /// Welch PSDs of the carbody accelerations.
    pub acc_psd: [Psd; 3],
    /// The decimated time history ([`run_ride`]; empty from [`run_ride_with`], which
    /// hands the samples out as the ride runs).
    pub history: Vec<RideSample>,
    /// Number of recorded steps.
    pub steps: u64,
}

fn steps_for(what: &str, duration_s: f64, step_s: f64) -> Result<u64, Error> {
    let n = (duration_s / step_s).round();
    Error::check(
        what,
        n,
        Range::closed(0.0, 1e9).describe("between 0 and 1e9 steps"),
    )?;
    Ok(n as u64)
}

/// The coach of `params` on `config`'s random rail at its speed and damping, at rest on
/// the rail and started: the same [`Coach`] the FMU drives. The rail is an ORE B176 rail
/// (the shape the coach's track source generates) of the spectrum's roughness.
fn ride_coach(params: &VehicleParams, config: &RideConfig) -> Result<Coach, Error> {
    let ore = TrackSpectrum::ore_b176_with_roughness(config.spectrum.roughness_rad_m);
    if config.spectrum != ore {
        return Err(Error::Argument(format!(
            "the ride's rail has the ORE B176 shape (omega_c = {} rad/m, omega_r = {} rad/m); \
             a spectrum with omega_c = {} rad/m, omega_r = {} rad/m is not available in the \
             time domain",
            ore.omega_c_rad_per_m,
            ore.omega_r_rad_per_m,
            config.spectrum.omega_c_rad_per_m,
            config.spectrum.omega_r_rad_per_m
        )));
    }
    let seed = IntegerParameter::Seed;
    Error::check(seed.name(), config.seed as f64, seed.range())?;
    let mut coach = Coach::with_vehicle(params)?;
    coach.set_integers([
        (IntegerParameter::TrackSource, 4),
        (seed, config.seed as i32),
    ])?;
    coach.set_reals([
        (Parameter::Roughness.into(), config.spectrum.roughness_rad_m),
        (Parameter::ZetaC.into(), config.zeta_c),
        (Parameter::Speed.into(), config.speed_m_per_s),
    ])?;
    coach.start()?;
    Ok(coach)
}

/// Rides `params`' coach as `config` says, keeping the decimated time history in
/// [`RideResult::history`].
pub fn run_ride(params: &VehicleParams, config: &RideConfig) -> Result<RideResult, Error> {
    // (a configuration error is reported by the ride, in its order of checks)
    let mut history = Vec::with_capacity(config.samples().unwrap_or(0) as usize);
    let mut result = run_ride_with(params, config, |sample| {
        history.push(*sample);
        Ok::<(), Error>(())
    })?;
    result.history = history;
    Ok(result)
}

/// Rides `params`' coach as `config` says and hands every kept sample to `on_sample` as
/// the ride runs, instead of keeping it (the result's `history` stays empty): memory does
/// not grow with the ride's length. An error from `on_sample` ends the ride.
pub fn run_ride_with<E: From<Error>>(
    params: &VehicleParams,
    config: &RideConfig,
    mut on_sample: impl FnMut(&RideSample) -> Result<(), E>,
) -> Result<RideResult, E> {
    Error::check("ride duration [s]", config.duration_s, RIDE_DURATION_S)?;
    Error::check(
        "speed [m/s]",
        config.speed_m_per_s,
        crate::track::SPEED_RANGE_M_PER_S,
    )?;
    Error::check("time step [s]", config.step_s, RIDE_STEP_S)?;
    let mut coach = ride_coach(params, config)?;
    let h = config.step_s;
    for _ in 0..steps_for("settling steps", config.settle_s, h)? {
        coach.step(coach.time_s(), h)?;
    }
    coach.restart_statistics();
    let n = steps_for("ride steps", config.duration_s, h)?;
    let mut statistics = RecordStatistics::new(h, config.welch_segment, n)?;
    for k in 0..n {
        coach.step(coach.time_s(), h)?;
        let y = coach.outputs()?;
        let acc = Point::ALL.map(|p| y[Output::CarbodyAcceleration(p).index()]);
        let aw = Point::ALL.map(|p| y[Output::WeightedAcceleration(p).index()]);
        statistics.push(acc, aw);
        if config.record_every > 0 && (k + 1) % config.record_every as u64 == 0 {
            let heights_m = Axle::ALL.map(|a| coach.observed(Observable::AppliedHeight(a)));
            on_sample(&RideSample {
                time_s: (k + 1) as f64 * h,
                distance_m: coach.drive().distance_m(),
                heights_m,
                acc_m_per_s2: acc,
                aw_m_per_s2: aw,
            })?;
        }
    }
    let comfort = coach
        .drive()
        .comfort()
        .cloned()
        .expect("at least one step was recorded");
    Ok(statistics.finish(comfort, n)?)
}

/// The running sums of the record: mean squares and Welch PSDs of the carbody and the
/// weighted accelerations, fed one step at a time (fixed size, whatever the length).
struct RecordStatistics {
    acc_sq: [f64; 3],
    aw_sq: [f64; 3],
    acc_welch: [Welch; 3],
    aw_welch: [Welch; 3],
}

impl RecordStatistics {
    fn new(step_s: f64, welch_segment: usize, steps: u64) -> Result<Self, Error> {
        // a short ride gets shorter segments (at least one must complete)
        let mut segment = welch_segment.max(8);
        while segment as u64 > steps && segment > 8 {
            segment /= 2;
        }
        let new_welch = || Welch::new(step_s, segment);
        Ok(Self {
            acc_sq: [0.0; 3],
            aw_sq: [0.0; 3],
            acc_welch: [new_welch()?, new_welch()?, new_welch()?],
            aw_welch: [new_welch()?, new_welch()?, new_welch()?],
        })
    }

    fn push(&mut self, acc: [f64; 3], aw: [f64; 3]) {
        for i in 0..3 {
            self.acc_sq[i] += acc[i] * acc[i];
            self.aw_sq[i] += aw[i] * aw[i];
            self.acc_welch[i].push(acc[i]);
            self.aw_welch[i].push(aw[i]);
        }
    }

    fn finish(self, comfort: [ComfortStatistics; 3], steps: u64) -> Result<RideResult, Error> {
        let rms = |sq: [f64; 3]| sq.map(|s| (s / steps as f64).sqrt());
        let psd = |w: &[Welch; 3]| -> Result<[Psd; 3], Error> {
            Ok([w[0].estimate()?, w[1].estimate()?, w[2].estimate()?])
        };
        Ok(RideResult {
            comfort,
            acc_rms_m_per_s2: rms(self.acc_sq),
            aw_rms_m_per_s2: rms(self.aw_sq),
            aw_psd: psd(&self.aw_welch)?,
            acc_psd: psd(&self.acc_welch)?,
            history: Vec::new(),
            steps,
        })
    }
}
