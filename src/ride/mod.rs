//! Time-domain ride evaluation: online EN 12299 comfort statistics (from samples of
//! steps, or from integrals a host's solver computes), and the Welch PSD used to
//! compare a simulated ride with the frequency-domain study.

pub mod drive;
pub mod en12299;
pub mod integrals;
pub mod run;
pub mod welch;

pub use drive::RideDrive;
pub use en12299::ComfortStatistics;
pub use run::{RideConfig, RideResult, RideSample, run_ride, run_ride_with};
pub use welch::{Psd, Welch, welch_psd};
