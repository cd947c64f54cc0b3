//! The four axle inputs from one track source, addressed by the carbody centre's
//! distance along the track.
//!
//! Axle j is d_j ahead of the carbody centre, d = [a_c + a_b, a_c - a_b, -(a_c - a_b),
//! -(a_c + a_b)] (spec section 6; axle 1 leads, at the greatest distance), so with the
//! centre at distance x it stands on the rail at x + d_j. At constant speed V this is
//! the spec's eta_j(t) = eta(V (t + tau_j)), tau_j = d_j / V. Every source but `Axles`
//! derives all four heights from one rail, so the trailing axles meet exactly what the
//! leading axle met, whatever the step size or speed history.
//!
//! The caller integrates the distance from the speed (the stepping code owns time);
//! these sources only map distances to heights.

use super::delay::ProfileDelay;
use super::harmonic::HarmonicTrack;
use super::psd::TrackSpectrum;
use super::random::{DEFAULT_HISTORY_M, DEFAULT_SPACING_M, RandomTrack};
use crate::error::{Error, Range};
use crate::model::params::VehicleParams;
use crate::snapshot::{ByteReader, ByteWriter};

const SNAPSHOT_TAG: &[u8; 4] = b"RTS1";
/// Rail kept behind the rear axle \[m\], so that a query at the start of a step can follow
/// a record at its end: covers steps of up to 64 m (0.77 s at 300 km/h).
pub const STEP_MARGIN_M: f64 = 64.0;

/// Distances of the axles ahead of the carbody centre \[m\], axle 1 first.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxleOffsets {
    offsets_m: [f64; 4],
}

impl AxleOffsets {
    /// d = [a_c + a_b, a_c - a_b, -(a_c - a_b), -(a_c + a_b)] of the coach.
    pub fn from_params(params: &VehicleParams) -> Self {
        let (ac, ab) = (params.half_pivot_spacing_m(), params.half_wheelbase_m());
        Self {
            offsets_m: [ac + ab, ac - ab, -(ac - ab), -(ac + ab)],
        }
    }

    /// Any offsets, strictly decreasing (axle 1 leads) and finite.
    pub fn new(offsets_m: [f64; 4]) -> Result<Self, Error> {
        for (j, pair) in offsets_m.windows(2).enumerate() {
            Error::check(
                &format!("axle {} offset ahead of the carbody centre [m]", j + 2),
                pair[1],
                Range::open(f64::NEG_INFINITY, pair[0]).describe("behind the axle before it"),
            )?;
        }
        Error::check(
            "axle 1 offset ahead of the carbody centre [m]",
            offsets_m[0],
            Range::open(f64::NEG_INFINITY, f64::INFINITY).describe("finite"),
        )?;
        Ok(Self { offsets_m })
    }

    /// d_j \[m\].
    pub fn offsets_m(&self) -> [f64; 4] {
        self.offsets_m
    }

    /// d_1 - d_4 \[m\], how far the rear axle trails the leading one.
    pub fn spread_m(&self) -> f64 {
        self.offsets_m[0] - self.offsets_m[3]
    }

    /// tau_j = d_j / V \[s\], the spec's time shifts at speed V.
    pub fn time_shifts_s(&self, speed_m_per_s: f64) -> [f64; 4] {
        self.offsets_m.map(|d| d / speed_m_per_s)
    }

    /// Track distances \[m\] of the four axles with the centre at `centre_distance_m`.
    pub fn axle_distances_m(&self, centre_distance_m: f64) -> [f64; 4] {
        self.offsets_m.map(|d| centre_distance_m + d)
    }
}

/// Which source feeds the axles; the names are the FMU enumeration items.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrackSourceKind {
    /// Four external inputs, one per axle.
    Axles,
    /// One external input at the leading axle, delayed for the others.
    Profile,
    /// eta_0 cos(2 pi s / Lambda).
    Harmonic,
    /// A random ORE B176 rail.
    Random,
}

impl TrackSourceKind {
    /// Every kind, in the order of the FMU enumeration (1-based there).
    pub const ALL: [TrackSourceKind; 4] =
        [Self::Axles, Self::Profile, Self::Harmonic, Self::Random];

    /// The enumeration item's name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Axles => "axles",
            Self::Profile => "profile",
            Self::Harmonic => "harmonic",
            Self::Random => "random",
        }
    }
}

impl std::str::FromStr for TrackSourceKind {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self, Error> {
        Self::ALL
            .into_iter()
            .find(|k| k.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| {
                Error::ParameterFile(format!(
                    "track source `{s}`: expected axles, profile, harmonic or random"
                ))
            })
    }
}

/// Heights of the four axles and, where the source knows them, their time rates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxleInputs {
    /// eta_j \[m\].
    pub heights_m: [f64; 4],
    /// d eta_j / dt = V d eta / ds [m/s]: `Some` for the harmonic rail (exact) and the
    /// random rail (slope of its grid cell), `None` for external inputs and the profile,
    /// whose leading value is only known at the communication points; ramp those
    /// between the heights at the step's two ends instead.
    pub rates_m_per_s: Option<[f64; 4]>,
}

/// A track source with its state.
#[derive(Debug, Clone, PartialEq)]
pub enum TrackSource {
    /// The caller supplies all four heights.
    Axles,
    /// The leading axle's input, recorded and replayed to the others.
    Profile(ProfileDelay),
    /// A harmonic rail.
    Harmonic(HarmonicTrack),
    /// A random ORE B176 rail.
    Random(RandomTrack),
}

impl TrackSource {
    /// A profile delay line keeping the axle spread plus [`STEP_MARGIN_M`].
    pub fn profile(axles: &AxleOffsets) -> Self {
        Self::Profile(
            ProfileDelay::new(axles.spread_m() + STEP_MARGIN_M)
                .expect("a positive spread plus margin is a valid history"),
        )
    }

    /// A harmonic rail of amplitude \[m\] and wavelength \[m\].
    pub fn harmonic(amplitude_m: f64, wavelength_m: f64) -> Result<Self, Error> {
        Ok(Self::Harmonic(HarmonicTrack::new(
            amplitude_m,
            wavelength_m,
        )?))
    }

    /// A random rail on the default grid, keeping the axle spread plus
    /// [`STEP_MARGIN_M`] of history (at least [`DEFAULT_HISTORY_M`]).
    pub fn random(spectrum: TrackSpectrum, seed: u64, axles: &AxleOffsets) -> Result<Self, Error> {
        let history_m = (axles.spread_m() + STEP_MARGIN_M).max(DEFAULT_HISTORY_M);
        Ok(Self::Random(RandomTrack::with_history(
            spectrum,
            seed,
            DEFAULT_SPACING_M,
            history_m,
        )?))
    }

    /// Which source this is.
    pub fn kind(&self) -> TrackSourceKind {
        match self {
            Self::Axles => TrackSourceKind::Axles,
            Self::Profile(_) => TrackSourceKind::Profile,
            Self::Harmonic(_) => TrackSourceKind::Harmonic,
            Self::Random(_) => TrackSourceKind::Random,
        }
    }

    /// Records the leading axle's measured height \[m\] with the centre at
    /// `centre_distance_m`; only the profile source uses it, the others ignore it.
    pub fn record_leading(
        &mut self,
        axles: &AxleOffsets,
        centre_distance_m: f64,
        leading_height_m: f64,
    ) -> Result<(), Error> {
        if let Self::Profile(delay) = self {
            delay.record(centre_distance_m + axles.offsets_m[0], leading_height_m)?;
        }
        Ok(())
    }

    /// The four axle inputs with the carbody centre at `centre_distance_m` moving at
    /// `speed_m_per_s` (0 at rest, see [`super::SPEED_OR_REST_RANGE_M_PER_S`]; used only for
    /// the rates). `external_m` are the four
    /// `track.eta_i` inputs, used by [`TrackSource::Axles`] only.
    pub fn axle_inputs(
        &mut self,
        axles: &AxleOffsets,
        centre_distance_m: f64,
        speed_m_per_s: f64,
        external_m: [f64; 4],
    ) -> Result<AxleInputs, Error> {
        Error::check(
            "speed [m/s]",
            speed_m_per_s,
            super::SPEED_OR_REST_RANGE_M_PER_S,
        )?;
        Error::check(
            "carbody centre distance [m]",
            centre_distance_m,
            Range::open(f64::NEG_INFINITY, f64::INFINITY).describe("finite"),
        )?;
        let at = axles.axle_distances_m(centre_distance_m);
        let mut heights_m = [0.0; 4];
        let mut slopes = [0.0; 4];
        let rates_known = match self {
            Self::Axles => {
                heights_m = external_m;
                false
            }
            Self::Profile(delay) => {
                for j in 0..4 {
                    heights_m[j] = delay.height_at(at[j])?;
                }
                false
            }
            Self::Harmonic(h) => {
                for j in 0..4 {
                    heights_m[j] = h.height_at(at[j]);
                    slopes[j] = h.slope_at(at[j]);
                }
                true
            }
            Self::Random(r) => {
                for j in 0..4 {
                    (heights_m[j], slopes[j]) = r.height_and_slope_at(at[j])?;
                }
                true
            }
        };
        Ok(AxleInputs {
            heights_m,
            rates_m_per_s: rates_known.then(|| slopes.map(|s| s * speed_m_per_s)),
        })
    }

    /// The heights \[m\] of the internal rails (harmonic, random) under the four axles with
    /// the centre at `centre_distance_m`, without rates: the stepping's fast path.
    /// `None` for the sources fed from outside (axles, profile).
    pub fn rail_heights_m(
        &mut self,
        axles: &AxleOffsets,
        centre_distance_m: f64,
    ) -> Result<Option<[f64; 4]>, Error> {
        let at = axles.axle_distances_m(centre_distance_m);
        Ok(match self {
            Self::Harmonic(h) => Some(at.map(|x| h.height_at(x))),
            Self::Random(r) => Some(r.heights_at(at)?),
            Self::Axles | Self::Profile(_) => None,
        })
    }

    /// Bit-exact snapshot of the source and its state.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = ByteWriter::new(SNAPSHOT_TAG);
        match self {
            Self::Axles => {
                w.u64(0);
            }
            Self::Profile(d) => {
                w.u64(1).bytes(&d.to_bytes());
            }
            Self::Harmonic(h) => {
                w.u64(2).f64(h.amplitude_m()).f64(h.wavelength_m());
            }
            Self::Random(r) => {
                w.u64(3).bytes(&r.to_bytes());
            }
        }
        w.finish()
    }

    /// Restores a snapshot made by [`Self::to_bytes`].
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, Error> {
        let mut r = ByteReader::new(bytes, SNAPSHOT_TAG, "track source")?;
        let source = match r.u64()? {
            0 => Self::Axles,
            1 => Self::Profile(ProfileDelay::from_bytes(r.bytes()?)?),
            2 => Self::Harmonic(HarmonicTrack::new(r.f64()?, r.f64()?)?),
            3 => Self::Random(RandomTrack::from_bytes(r.bytes()?)?),
            other => {
                return Err(Error::parameter(
                    "saved track source state: kind",
                    other as f64,
                    Range::closed(0.0, 3.0),
                ));
            }
        };
        r.finish()?;
        Ok(source)
    }
}

#[cfg(test)]
mod tests;
