//! The FMI 3.0 Co-Simulation and Model Exchange interfaces of railride
//! (`railride-fmi3.fmu`), from the same library binary as the FMI 2.0 FMU and onto the
//! same coach (in Model Exchange its continuous-time core, as FMI 2.0 Model Exchange).
//!
//! - `abi`: every function of the standard's fmi3Functions.h, exported; the only
//!   module of this layer with `unsafe`. Every call goes through one guard that checks
//!   pointers, lengths and the state machine, catches panics (in the shared
//!   `crate::c_abi`), and turns errors into a status plus a log line.
//! - [`machine`]: the FMI 3.0 state machines, their legality table as data (a column
//!   per interface), and what is not offered (with the reason each refusal names).
//! - [`model`]: value references dispatched onto the FMI-free [`crate::coach::Coach`]
//!   through the dispatch both layers share (`crate::fmi::model`).
//! - `frame`: the framing of saved FMU states around the coach's byte format.
//!
//! In Co-Simulation, inputs are held over each communication step and every step is exact for them.
//! FMI 3.0 has no counterpart of FMI 2.0's input derivatives for Co-Simulation other
//! than intermediate updates inside a step, which railride does not provide (see
//! docs/fmu.md): a master that wants ramps takes smaller steps or lets the `profile`
//! source interpolate the track.

// The exported C functions: raw pointers from the host, checked in one guard.
#[allow(unsafe_code)]
pub(crate) mod abi;
pub(crate) mod frame;
pub mod machine;
pub mod model;
