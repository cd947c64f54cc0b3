//! The ModelStructure of every railride FMU: which inputs each output depends on
//! directly, from the coach's structure ([`Dependencies`]: non-zero feedthrough and
//! damping-dependent terms under any track source, for the default vehicle at the
//! default damping ratio). The model descriptions are written from it and FMI 3.0's
//! fmi3GetVariableDependencies answers from it, so the two agree by construction.

use crate::coach::{Dependencies, Parameter};
use crate::fmi::variables::{Binding, Variable};
use crate::{Vehicle, VehicleParams};

/// For each output in table order: its value reference and the value references of the
/// inputs it depends on directly (ascending).
pub fn output_dependencies(vars: &[Variable]) -> Vec<(u32, Vec<u32>)> {
    let vehicle = Vehicle::new(&VehicleParams::default()).expect("defaults are valid");
    let structure = Dependencies::new(&vehicle, Parameter::ZetaC.default_value());
    vars.iter()
        .filter_map(|v| {
            match v.binding {
            Binding::Output(q) => Some((
                v.vr,
                vars.iter()
                    .filter(|k| {
                        matches!(k.binding, Binding::Input(input) if structure.depends(q, input))
                    })
                    .map(|k| k.vr)
                    .collect(),
            )),
            _ => None,
        }
        })
        .collect()
}
