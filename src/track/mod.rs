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
