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

/// Model identifier: the name of the shared library and of the FMU.
pub const MODEL_IDENTIFIER: &str = "railride";
