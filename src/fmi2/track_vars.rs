//! The variables of the track sources and the comfort statistics, appended to the
//! table after the simulator's outputs (so the value references of the earlier
//! variables did not move when they were added).

use super::variables::{Binding, Causality, ComfortOutput, Variability};
use crate::error::Range;
use crate::model::points::Point;
use crate::track::psd::{A_HIGH_QUALITY, A_LOW_QUALITY};

/// Default harmonic amplitude \[m\].
pub const DEFAULT_AMPLITUDE_M: f64 = 1e-3;
/// Default harmonic wavelength \[m\].
pub const DEFAULT_WAVELENGTH_M: f64 = 20.0;
/// Default seed of the random rail.
pub const DEFAULT_SEED: i32 = 1;

/// Allowed values of `track.seed`.
pub fn seed_range() -> Range {
    Range::closed(0.0, f64::from(i32::MAX))
}

/// Allowed values of `track.source` (the enumeration's values).
pub fn source_range() -> Range {
    Range::closed(1.0, 4.0).describe("1 (axles), 2 (profile), 3 (harmonic) or 4 (random)")
}

fn point_text(p: Point) -> &'static str {
    match p {
        Point::C => "at the carbody centre C",
        Point::B1 => "above the front bogie pivot B1",
        Point::B2 => "above the rear bogie pivot B2",
    }
}

/// The same signature as the table's `push`.
pub(super) trait Push:
    FnMut(
    String,
    String,
    Causality,
    Variability,
    &'static str,
    Option<&'static str>,
    Option<f64>,
    Option<Range>,
    Binding,
)
{
}
impl<F> Push for F where
    F: FnMut(
        String,
        String,
        Causality,
        Variability,
        &'static str,
        Option<&'static str>,
        Option<f64>,
        Option<Range>,
        Binding,
    )
{
}

/// Appends the track and comfort variables.
pub(super) fn push_track_and_comfort(push: &mut impl Push) {
    use Causality::*;
    use Variability::*;
    push(
        "track.source".into(),
        "Which source feeds the axles: axles = the four inputs track.eta_1..4; profile = \
         the input track.eta at the leading axle, delayed to axles 2-4 by distance; \
         harmonic = internal rail track.harmonic.amplitude cos(2 pi s / \
         track.harmonic.wavelength); random = internal ORE B176 rail of roughness track.A \
         and seed track.seed"
            .into(),
        Parameter,
        Fixed,
        "",
        None,
        Some(1.0),
        Some(source_range()),
        Binding::TrackSource,
    );
    push(
        "track.eta".into(),
        "Vertical irregularity under the leading axle (profile source; ignored by the \
         others), up positive; recorded against distance and replayed to axles 2-4, held \
         over a step or ramped with its derivative (fmi2SetRealInputDerivatives)"
            .into(),
        Input,
        Continuous,
        "m",
        Some("mm"),
        Some(0.0),
        Some(Range::open(-1.0, 1.0).describe("finite and within +/- 1 m")),
        Binding::TrackEta,
    );
    push(
        "track.harmonic.amplitude".into(),
        "Amplitude eta_0 of the harmonic rail eta(s) = eta_0 cos(2 pi s / Lambda), s the \
         distance of the rail point (harmonic source)"
            .into(),
        Parameter,
        Fixed,
        "m",
        Some("mm"),
        Some(DEFAULT_AMPLITUDE_M),
        Some(Range::closed(0.0, 1.0)),
        Binding::HarmonicAmplitude,
    );
    push(
        "track.harmonic.wavelength".into(),
        "Wavelength Lambda of the harmonic rail (harmonic source)".into(),
        Parameter,
        Fixed,
        "m",
        None,
        Some(DEFAULT_WAVELENGTH_M),
        Some(Range::closed(0.1, 1e4)),
        Binding::HarmonicWavelength,
    );
    push(
        "track.A".into(),
        format!(
            "Roughness A of the ORE B176 spectrum of the random rail: low-quality track \
             {A_LOW_QUALITY:e} (default), high-quality track {A_HIGH_QUALITY:e} rad m"
        ),
        Parameter,
        Fixed,
        "rad.m",
        None,
        Some(A_LOW_QUALITY),
        Some(Range::open(0.0, 1e-3).describe("positive and below 1e-3 rad m")),
        Binding::Roughness,
    );
    push(
        "track.seed".into(),
        "Seed of the random rail: the same seed gives the same rail, bit for bit, on \
         every run, for every step size and across FMU states"
            .into(),
        Parameter,
        Fixed,
        "",
        None,
        Some(f64::from(DEFAULT_SEED)),
        Some(seed_range()),
        Binding::Seed,
    );
    push(
        "track.distance".into(),
        "Distance travelled by the carbody centre since the start (integral of \
         vehicle.speed)"
            .into(),
        Output,
        Continuous,
        "m",
        None,
        None,
        None,
        Binding::Distance,
    );
    for j in 0..4 {
        push(
            format!("track.eta_applied_{}", j + 1),
            format!(
                "Irregularity applied under axle {} at the current time, from whichever \
                 source feeds the axles",
                j + 1
            ),
            Output,
            Continuous,
            "m",
            Some("mm"),
            None,
            None,
            Binding::AppliedHeight(j),
        );
    }
    for p in Point::ALL {
        let name = p.name();
        let at = point_text(p);
        push(
            format!("comfort.rms5_{name}"),
            format!(
                "rms of comfort.aw_{name} ({at}) over the last completed 5 s block \
                 (blocks [5k, 5k + 5) s from the first step); 0 until the first block \
                 completes"
            ),
            Output,
            Discrete,
            "m/s2",
            None,
            None,
            None,
            Binding::Comfort(ComfortOutput::Rms5, p),
        );
        push(
            format!("comfort.N_MV_{name}"),
            format!(
                "EN 12299 standard method, vertical part, {at}: 6 times the 95th \
                 percentile (linear interpolation, type 7) of all completed 5 s block rms \
                 values of comfort.aw_{name} so far (the standard takes 60 blocks, 5 min); \
                 0 until the first block completes"
            ),
            Output,
            Discrete,
            "1",
            None,
            None,
            None,
            Binding::Comfort(ComfortOutput::NMv, p),
        );
        push(
            format!("comfort.N_gauss_{name}"),
            format!(
                "Gaussian estimate of N_MV {at}, as in the frequency-domain study: \
                 6 * 1.6449 * rms of comfort.aw_{name} over every step so far; 0 before \
                 the first step"
            ),
            Output,
            Discrete,
            "1",
            None,
            None,
            None,
            Binding::Comfort(ComfortOutput::NGauss, p),
        );
    }
}
