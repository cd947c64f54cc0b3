//! Time-domain simulation of the coach with the comfort filters: the stepping core of the
//! FMU, in safe Rust and without any FMI notion (no value references, no pointers).
//!
//! - [`system`]: vehicle + three W_ab filters as one linear system, and its outputs.
//! - [`exponential`]: exact discretisation over a step (held or ramped inputs).
//! - [`discrete`]: the discretisation in the step kernel's layout, and a cache.
//! - [`kernel`]: the instruction-set path (SSE2, AVX2, AVX-512) of the step, chosen at
//!   run time; every path gives the same bits.
//! - [`continuous`]: the same A, B, C, D evaluated at a point (derivatives and outputs)
//!   for hosts that integrate the states themselves, and a cache.
//! - [`stepper`]: the [`Simulator`] that owns the state and the input side.
//!
//! A track source plugs in through [`AxleSource`]: per step it gives the four axle
//! heights and their rates, and the step is exact for that ramp.
//!
//! ```
//! use railride::sim::{AxleRamp, AxleSource, Output, Simulator};
//! use railride::{Point, Vehicle, VehicleParams};
//!
//! /// A 1 mm bump of 0.1 s under all four axles at once.
//! struct Bump;
//! impl AxleSource for Bump {
//!     fn axle_inputs(&mut self, time_s: f64, _step_s: f64) -> AxleRamp {
//!         let eta = if time_s < 0.1 { 1e-3 } else { 0.0 };
//!         AxleRamp { eta_m: [eta; 4], rate_m_per_s: [0.0; 4] }
//!     }
//! }
//!
//! let vehicle = Vehicle::new(&VehicleParams::default()).unwrap();
//! let mut sim = Simulator::new(vehicle, 0.15, 1e-3).unwrap();
//! let mut peak = 0.0f64;
//! for _ in 0..2000 {
//!     sim.step_with(&mut Bump, 1e-3).unwrap();
//!     peak = peak.max(sim.outputs()[Output::CarbodyAcceleration(Point::C).index()].abs());
//! }
//! assert!(peak > 1e-3 && peak < 1.0, "peak carbody acceleration {peak} m/s^2");
//! assert_eq!(sim.discretisations_computed(), 1);
//! ```

pub mod continuous;
pub mod discrete;
pub mod exponential;
// The one place with `unsafe` outside the C ABI: calls of the `#[target_feature]`
// instantiations of the kernel after run-time detection (see the module).
#[allow(unsafe_code)]
pub mod kernel;
pub mod stepper;
pub mod system;

pub use stepper::{AxleRamp, AxleSource, Inputs, Simulator, Snapshot};
pub use system::{CoachSystem, NU, NX, NY, Operating, Output};
