//! Track irregularity: the ORE B176 spectrum and the axle geometry (spec section 6),
//! and the time-domain sources that feed the four axles: external inputs, a delayed
//! single profile, a harmonic rail and a random ORE B176 rail, all addressed by the
//! distance along the track so that every axle rolls over the same rail.

pub mod delay;
pub mod harmonic;
pub mod psd;
pub mod random;
pub mod rewind;
pub mod rng;
pub mod source;

pub use delay::ProfileDelay;
pub use harmonic::HarmonicTrack;
pub use psd::{TrackQuality, TrackSpectrum};
pub use random::RandomTrack;
pub use rewind::Rewind;
pub use source::{AxleInputs, AxleOffsets, TrackSource, TrackSourceKind};

use crate::error::Range;

/// Running speeds V [m/s] that railride accepts everywhere: the FMU's `vehicle.speed`,
/// `railride ride`, the frequency-domain comfort index and the track sources. Positive
/// (the axle delays d_j / V and the spectrum's Omega = omega / V divide by it) and below
/// 150 m/s (540 km/h, above any passenger railway's).
pub const SPEED_RANGE_M_PER_S: Range =
    Range::open(0.0, 150.0).describe("positive and below 150 m/s (540 km/h)");

/// [`SPEED_RANGE_M_PER_S`] and standing still, [0, 150) m/s: the track sources and the
/// ride drive also place a coach at rest (its static-equilibrium start), where the axle
/// inputs' rates are zero.
pub const SPEED_OR_REST_RANGE_M_PER_S: Range = Range {
    min_inclusive: true,
    ..SPEED_RANGE_M_PER_S
};

/// [`SPEED_RANGE_M_PER_S`] in km/h, for the command line's `--speed`.
pub const SPEED_RANGE_KM_PER_H: Range = SPEED_RANGE_M_PER_S.scaled(3.6);

#[cfg(test)]
mod tests {
    use super::*;

    /// The km/h range is the m/s range times 3.6 to the bit at both ends (150 * 3.6
    /// rounds to exactly 540), and standing still is only in the at-rest range.
    #[test]
    fn one_speed_range_in_both_units() {
        let (ms, kmh) = (SPEED_RANGE_M_PER_S, SPEED_RANGE_KM_PER_H);
        assert_eq!((kmh.min, kmh.max), (0.0, 540.0));
        assert_eq!(
            (kmh.min_inclusive, kmh.max_inclusive),
            (ms.min_inclusive, ms.max_inclusive)
        );
        for v in [1e-9, 1.0, 200.0 / 3.6, 149.999] {
            assert!(ms.contains(v) && kmh.contains(v * 3.6), "{v}");
            assert!(SPEED_OR_REST_RANGE_M_PER_S.contains(v));
        }
        for v in [0.0, -1.0, 150.0, 1e3, f64::NAN, f64::INFINITY] {
            assert!(!ms.contains(v), "{v}");
        }
        assert!(SPEED_OR_REST_RANGE_M_PER_S.contains(0.0));
        assert!(!SPEED_OR_REST_RANGE_M_PER_S.contains(150.0));
    }
}
