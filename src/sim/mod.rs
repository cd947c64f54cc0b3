//! Time-domain simulation of the coach with the comfort filters: the stepping core of the
//! FMU, in safe Rust and without any FMI notion (no value references, no pointers).
//!
//! - [`system`]: vehicle + three W_ab filters as one linear system, and its outputs.
//! - [`discrete`]: exact discretisation over a step (held or ramped inputs) and a cache.
//! - [`stepper`]: the [`Simulator`] that owns the state and the input side.

pub mod discrete;
pub mod stepper;
pub mod system;

pub use stepper::{AxleRamp, AxleSource, Inputs, Simulator, Snapshot};
pub use system::{CoachSystem, NU, NX, NY, Operating, Output};
