//! The ModelStructure of every railride FMU: which inputs each output depends on
//! directly, from the coach's structure ([`Dependencies`]: non-zero feedthrough and
//! damping-dependent terms under any track source, for the default vehicle at the
//! default damping ratio). The model descriptions are written from it and FMI 3.0's
//! fmi3GetVariableDependencies answers from it, so the two agree by construction.

use crate::coach::{ContinuousDependencies, Dependencies, Known, Parameter};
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

/// Model Exchange's structure: each output and each state derivative in table order,
/// with the value references of the knowns it depends on directly (ascending): the
/// inputs and the continuous states, from the non-zero entries of A, B, C and D
/// ([`ContinuousDependencies`], with the damping-factor terms and the rail's slope
/// under the internal sources) and the outputs' feedthrough ([`Dependencies`]). The
/// FMI 2.0 model description, whose one ModelStructure serves both interfaces, writes
/// it, as does the FMI 3.0 one (both interfaces), and fmi3GetVariableDependencies
/// answers from it.
pub fn continuous_dependencies(vars: &[Variable]) -> Vec<(u32, Vec<u32>)> {
    let vehicle = Vehicle::new(&VehicleParams::default()).expect("defaults are valid");
    let zeta = Parameter::ZetaC.default_value();
    let outputs = Dependencies::new(&vehicle, zeta);
    let continuous = ContinuousDependencies::new(&vehicle, zeta);
    let depends = |unknown: Binding, known: Binding| match (unknown, known) {
        (Binding::Output(q), Binding::Input(i)) => outputs.depends(q, i),
        (Binding::Output(q), Binding::State(s)) => continuous.output_depends_on_state(q, s),
        (Binding::Derivative(d), Binding::Input(i)) => {
            continuous.derivative_depends(d, Known::Input(i))
        }
        (Binding::Derivative(d), Binding::State(s)) => {
            continuous.derivative_depends(d, Known::State(s))
        }
        _ => false,
    };
    vars.iter()
        .filter(|v| matches!(v.binding, Binding::Output(_) | Binding::Derivative(_)))
        .map(|v| {
            (
                v.vr,
                vars.iter()
                    .filter(|k| depends(v.binding, k.binding))
                    .map(|k| k.vr)
                    .collect(),
            )
        })
        .collect()
}
