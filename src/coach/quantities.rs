//! What a [`Coach`](super::Coach) can be told and asked: its parameters, its inputs and
//! the quantities it computes, each with its structured name, and, for what can be set,
//! its default and the range it must lie in. The FMU's variable table is built from
//! these (adding value references, units and descriptions), so a name, a default or a
//! range is written once, here or in [`crate::model::params::PARAMETERS`].

use crate::error::Range;
use crate::model::params::VehicleParam;
use crate::model::parts::{Axle, Bogie};
use crate::model::points::Point;
use crate::ride::en12299::ComfortStatistics;
use crate::sim::Output;
use crate::sim::stepper::{damping_factor_range, zeta_range};
use crate::sim::system::{ETA, FORCE};
use crate::track::TrackSourceKind;
use crate::track::psd::A_LOW_QUALITY;

/// Default running speed [m/s] (200 km/h).
pub const DEFAULT_SPEED_M_PER_S: f64 = 200.0 / 3.6;
/// Default secondary damping ratio.
pub const DEFAULT_ZETA_C: f64 = 0.15;
/// Allowed running speeds [m/s] (the track's, defined once there).
pub use crate::track::SPEED_RANGE_M_PER_S;
/// Default harmonic amplitude \[m\].
pub const DEFAULT_AMPLITUDE_M: f64 = 1e-3;
/// Default harmonic wavelength \[m\].
pub const DEFAULT_WAVELENGTH_M: f64 = 20.0;
/// Default seed of the random rail.
pub const DEFAULT_SEED: i32 = 1;
/// Allowed track heights under an axle \[m\].
const HEIGHT_RANGE_M: Range = Range::open(-1.0, 1.0).describe("finite and within +/- 1 m");
/// Allowed active forces \[N\].
const FORCE_RANGE_N: Range = Range::open(-1e7, 1e7).describe("finite and within +/- 1e7 N");

/// A real-valued parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Parameter {
    /// One of the vehicle parameters (fixed once the run starts).
    Vehicle(VehicleParam),
    /// Secondary vertical damping ratio zeta_c (tunable).
    ZetaC,
    /// Running speed V [m/s] (tunable).
    Speed,
    /// Amplitude of the harmonic rail \[m\].
    HarmonicAmplitude,
    /// Wavelength of the harmonic rail \[m\].
    HarmonicWavelength,
    /// Roughness A of the random rail's ORE B176 spectrum [rad m].
    Roughness,
}

impl Parameter {
    /// The structured name.
    pub fn name(self) -> &'static str {
        match self {
            Parameter::Vehicle(p) => p.spec().name,
            Parameter::ZetaC => "suspension.zeta_c",
            Parameter::Speed => "vehicle.speed",
            Parameter::HarmonicAmplitude => "track.harmonic.amplitude",
            Parameter::HarmonicWavelength => "track.harmonic.wavelength",
            Parameter::Roughness => "track.A",
        }
    }

    /// The value a new coach has.
    pub fn default_value(self) -> f64 {
        match self {
            Parameter::Vehicle(p) => p.spec().default,
            Parameter::ZetaC => DEFAULT_ZETA_C,
            Parameter::Speed => DEFAULT_SPEED_M_PER_S,
            Parameter::HarmonicAmplitude => DEFAULT_AMPLITUDE_M,
            Parameter::HarmonicWavelength => DEFAULT_WAVELENGTH_M,
            Parameter::Roughness => A_LOW_QUALITY,
        }
    }

    /// The values it may take.
    pub fn range(self) -> Range {
        match self {
            Parameter::Vehicle(p) => p.spec().range.clone(),
            Parameter::ZetaC => zeta_range(),
            Parameter::Speed => SPEED_RANGE_M_PER_S,
            Parameter::HarmonicAmplitude => Range::closed(0.0, 1.0),
            Parameter::HarmonicWavelength => Range::closed(0.1, 1e4),
            Parameter::Roughness => {
                Range::open(0.0, 1e-3).describe("positive and below 1e-3 rad m")
            }
        }
    }

    /// Whether it may change while the coach runs (the others are fixed at the start).
    pub fn tunable(self) -> bool {
        matches!(self, Parameter::ZetaC | Parameter::Speed)
    }
}

/// An integer-valued parameter (fixed once the run starts).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum IntegerParameter {
    /// Which source feeds the axles, 1-based in [`TrackSourceKind::ALL`] order.
    TrackSource,
    /// Seed of the random rail.
    Seed,
}

impl IntegerParameter {
    /// The structured name.
    pub fn name(self) -> &'static str {
        match self {
            IntegerParameter::TrackSource => "track.source",
            IntegerParameter::Seed => "track.seed",
        }
    }

    /// The value a new coach has.
    pub fn default_value(self) -> i32 {
        match self {
            IntegerParameter::TrackSource => track_source_value(TrackSourceKind::Axles),
            IntegerParameter::Seed => DEFAULT_SEED,
        }
    }

    /// The values it may take.
    pub fn range(self) -> Range {
        match self {
            IntegerParameter::TrackSource => Range::closed(1.0, 4.0)
                .describe("1 (axles), 2 (profile), 3 (harmonic) or 4 (random)"),
            IntegerParameter::Seed => Range::closed(0.0, f64::from(i32::MAX)),
        }
    }
}

/// The value of `track.source` for a source kind (1-based).
pub fn track_source_value(kind: TrackSourceKind) -> i32 {
    TrackSourceKind::ALL
        .iter()
        .position(|k| *k == kind)
        .expect("every kind is listed") as i32
        + 1
}

/// An input, set by whoever drives the coach at any time.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Input {
    /// The track height under one axle \[m\] (used by the `axles` source only).
    AxleHeight(Axle),
    /// The track height under the leading axle \[m\], recorded and replayed to the others
    /// (used by the `profile` source only).
    LeadingHeight,
    /// Factor on the vertical secondary damping of a bogie (semi-active control).
    DampingFactor(Bogie),
    /// Active force between a bogie and the carbody \[N\], positive lifting the carbody.
    Force(Bogie),
}

impl Input {
    /// Every input, in the order of the FMU's value references.
    pub const ALL: [Input; 9] = [
        Input::AxleHeight(Axle::A1),
        Input::AxleHeight(Axle::A2),
        Input::AxleHeight(Axle::A3),
        Input::AxleHeight(Axle::A4),
        Input::DampingFactor(Bogie::B1),
        Input::DampingFactor(Bogie::B2),
        Input::Force(Bogie::B1),
        Input::Force(Bogie::B2),
        Input::LeadingHeight,
    ];

    /// The structured name.
    pub fn name(self) -> &'static str {
        match self {
            Input::AxleHeight(a) => {
                ["track.eta_1", "track.eta_2", "track.eta_3", "track.eta_4"][a.index()]
            }
            Input::LeadingHeight => "track.eta",
            Input::DampingFactor(b) => {
                ["suspension.damping_factor_1", "suspension.damping_factor_2"][b.index()]
            }
            Input::Force(b) => ["suspension.force_1", "suspension.force_2"][b.index()],
        }
    }

    /// The value before anything is set.
    pub fn start_value(self) -> f64 {
        match self {
            Input::DampingFactor(_) => 1.0,
            _ => 0.0,
        }
    }

    /// The values it may take.
    pub fn range(self) -> Range {
        match self {
            Input::AxleHeight(_) | Input::LeadingHeight => HEIGHT_RANGE_M,
            Input::DampingFactor(_) => damping_factor_range(),
            Input::Force(_) => FORCE_RANGE_N,
        }
    }

    /// The column of the simulator's linear input vector u that this input drives when
    /// `source` feeds the axles, `None` when that source ignores it or when it is not a
    /// linear input (the damping factors change the system instead). This is the one
    /// place that routes inputs to axles.
    pub fn linear_column(self, source: TrackSourceKind) -> Option<usize> {
        match self {
            Input::AxleHeight(a) => (source == TrackSourceKind::Axles).then_some(ETA + a.index()),
            Input::LeadingHeight => {
                (source == TrackSourceKind::Profile).then_some(ETA + Axle::LEADING.index())
            }
            Input::Force(b) => Some(FORCE + b.index()),
            Input::DampingFactor(_) => None,
        }
    }
}

/// The EN 12299 statistics the coach keeps per point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ComfortOutput {
    /// rms over the last completed 5 s block [m/s^2].
    Rms5,
    /// 6 a_95 of the completed block values.
    NMv,
    /// 6 Phi^-1(0.95) times the running rms.
    NGauss,
}

impl ComfortOutput {
    /// This statistic of a stepping coach's sampled statistics at one point.
    #[inline]
    pub fn of(self, stats: &ComfortStatistics) -> f64 {
        match self {
            ComfortOutput::Rms5 => stats.rms5(),
            ComfortOutput::NMv => stats.n_mv(),
            ComfortOutput::NGauss => stats.n_gauss(),
        }
    }
}

/// Something the coach computes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Observable {
    /// An output of the simulator (accelerations, weighted accelerations, coordinates,
    /// rates, strokes, velocities).
    Sim(Output),
    /// Distance travelled by the carbody centre since the start \[m\].
    Distance,
    /// The height applied under an axle at the current time, from whichever source \[m\].
    AppliedHeight(Axle),
    /// An EN 12299 statistic at a point.
    Comfort(ComfortOutput, Point),
}

impl Observable {
    /// Whether it changes only at communication points and events (the block
    /// statistics rms5 and N_MV) rather than continuously (everything else: N_gauss too,
    /// which in continuous time follows the current block's integral).
    pub fn discrete(self) -> bool {
        match self {
            Observable::Comfort(what, _) => block_statistic(what),
            _ => false,
        }
    }
}

/// Whether a comfort output is a block statistic. Out of line on purpose: inlined into
/// [`Observable::discrete`], LLVM tested the byte of `what` before the variant, and for
/// the other variants that byte is uninitialised padding, a conditional jump on
/// uninitialised memory that valgrind reports in the C hosts (harmless in itself, but
/// the hosts' tests accept no valgrind errors).
#[inline(never)]
fn block_statistic(what: ComfortOutput) -> bool {
    what != ComfortOutput::NGauss
}

impl Observable {
    /// The structured name.
    pub fn name(self) -> String {
        use crate::model::matrices::dof;
        match self {
            Observable::Sim(o) => match o {
                Output::CarbodyAcceleration(p) => format!("carbody.acc_{}", p.name()),
                Output::WeightedAcceleration(p) => format!("comfort.aw_{}", p.name()),
                Output::Coordinate(k) => format!("coordinates.{}", dof::NAMES[k]),
                Output::Rate(k) => format!("rates.{}", dof::NAMES[k]),
                Output::Stroke(i) => format!("suspension.stroke_{}", i + 1),
                Output::StrokeRate(i) => format!("suspension.stroke_rate_{}", i + 1),
                Output::CarbodyVelocity(i) => format!("carbody.vel_B{}", i + 1),
            },
            Observable::Distance => "track.distance".into(),
            Observable::AppliedHeight(a) => format!("track.eta_applied_{}", a.number()),
            Observable::Comfort(what, p) => {
                let stat = match what {
                    ComfortOutput::Rms5 => "rms5",
                    ComfortOutput::NMv => "N_MV",
                    ComfortOutput::NGauss => "N_gauss",
                };
                format!("comfort.{stat}_{}", p.name())
            }
        }
    }
}
