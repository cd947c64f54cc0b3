//! Track irregularity: the ORE B176 spectrum and the axle geometry (spec section 6).

pub mod psd;
pub mod random;
pub mod rng;

pub use psd::{TrackQuality, TrackSpectrum};
pub use random::RandomTrack;
