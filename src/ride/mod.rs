//! Time-domain ride evaluation: online EN 12299 comfort statistics and the Welch PSD
//! used to compare a simulated ride with the frequency-domain study.

pub mod en12299;
pub mod welch;

pub use en12299::ComfortStatistics;
pub use welch::{Psd, Welch, welch_psd};
