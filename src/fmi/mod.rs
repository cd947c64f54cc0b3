//! What every FMI layer of railride shares: the variable table (value references,
//! names, units, causality, start values, ranges, descriptions), its units and log
//! categories, the model identifier and the error of a rejected call. The table is the
//! single source of the model descriptions and the documentation; the names, defaults
//! and ranges in it come from the coach's quantities ([`crate::coach::quantities`]).

pub(crate) mod continuous;
pub(crate) mod model;
pub(crate) mod names;
pub(crate) mod state_vars;
pub mod structure;
pub(crate) mod track_vars;
pub mod variables;

/// A rejected call: the message names the variable, the value and what is allowed.
#[derive(Debug, Clone, PartialEq)]
pub struct FmiError(pub String);

impl From<crate::Error> for FmiError {
    fn from(e: crate::Error) -> Self {
        FmiError(e.to_string())
    }
}

impl std::fmt::Display for FmiError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// The interface an instance was created for (FMI 2.0's `fmuType`, FMI 3.0's
/// instantiation function): both FMI layers have both.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Interface {
    /// Model Exchange: the host integrates the continuous states.
    ModelExchange,
    /// Co-Simulation: the FMU steps itself.
    CoSimulation,
}

impl Interface {
    /// The interface that saved `state`: a coach in continuous time saves its continuous
    /// part.
    pub(crate) fn of_saved(state: &crate::coach::CoachState) -> Interface {
        if state.continuous.is_some() {
            Interface::ModelExchange
        } else {
            Interface::CoSimulation
        }
    }
}

/// A saved state restores only into an instance of the interface that saved it: a
/// Co-Simulation state has no continuous part, a Model Exchange one a committed time
/// and integrals that a stepping coach has no place for.
pub(crate) fn same_interface(saved: Interface, this: Interface) -> Result<(), FmiError> {
    if saved == this {
        Ok(())
    } else {
        Err(FmiError(format!(
            "serialized FMU state rejected: it was saved by a {saved:?} instance, this is a \
             {this:?} instance"
        )))
    }
}

/// Model identifier: the name of the shared library and of the FMU.
pub const MODEL_IDENTIFIER: &str = "railride";
