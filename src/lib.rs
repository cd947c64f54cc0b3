//! # railride
//!
//! Vertical ride comfort of a railway passenger coach: a flexible carbody (bounce, pitch,
//! first vertical bending) on two bogies (bounce, pitch), 7 degrees of freedom, excited
//! by the vertical track irregularity at its four axles. The carbody accelerations at the
//! centre and above both bogies are weighted with the EN 12299 filters to give the
//! partial comfort index N_MV.
//!
//! The crate is layered in one direction: [`model`] (pure physics) is used by the
//! frequency-domain analysis ([`frf`], [`comfort`], [`study`]) and by the time-domain
//! stepping that the FMU exposes through its C ABI.
#![deny(missing_docs)]

pub mod error;
pub mod filters;
pub mod fmi2;
pub mod model;
pub mod quadrature;
pub mod sim;
pub mod track;

pub use error::{Error, Range};
pub use model::matrices::Vehicle;
pub use model::params::VehicleParams;
pub use model::points::Point;
