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
//!
//! ```
//! use railride::comfort::ComfortModel;
//! use railride::track::{TrackQuality, TrackSpectrum};
//! use railride::{Vehicle, VehicleParams};
//!
//! let vehicle = Vehicle::new(&VehicleParams::default())?;
//! let model = ComfortModel::standard(&vehicle);
//! let low_quality = TrackSpectrum::ore_b176(TrackQuality::Low);
//! // N_MV at C, B1, B2 at 200 km/h with a secondary damping ratio of 0.15
//! let [c, b1, b2] = model.n_mv(200.0 / 3.6, 0.15, &low_quality);
//! assert!(c < b1 && c < b2, "the centre rides best");
//! # Ok::<(), railride::Error>(())
//! ```
#![deny(missing_docs)]
// The C ABIs (fmi2::abi, fmi3::abi and their shared helpers in c_abi) and the step
// kernel's run-time instruction-set dispatch (sim::kernel: calls of #[target_feature]
// functions after detection) are the only places allowed to use `unsafe`.
#![deny(unsafe_code)]

// The C-ABI helpers both FMI layers share: the one panic guard, handles, pointer checks.
#[allow(unsafe_code)]
mod c_abi;
pub mod coach;
pub mod comfort;
pub mod error;
pub mod filters;
pub mod fmi;
pub mod fmi2;
pub mod fmi3;
pub mod frf;
pub mod model;
pub mod optimize;
pub mod quadrature;
pub mod report;
pub mod sim;
pub mod study;
pub mod track;

// Time-domain ride evaluation, and the byte snapshots its stateful pieces share.
pub mod ride;
pub mod snapshot;

pub use error::{Error, Range};
pub use model::matrices::Vehicle;
pub use model::params::VehicleParams;
pub use model::points::Point;
