//! The FMI 3.0 FMU's artefacts, from the same variable table as the FMI 2.0 FMU's:
//! modelDescription.xml (Float64 for the Reals, Int32 for `track.seed`, an Enumeration
//! for `track.source`; the same value references, names, units and display units), the
//! cbindgen header of the fmi3 functions and the documentation page.

use railride::coach::DEFAULT_STEP_S;
use railride::fmi::MODEL_IDENTIFIER;
use railride::fmi::structure::continuous_dependencies;
use railride::fmi::variables::{
    Binding, Causality, LOG_CATEGORIES, TRACK_SOURCE_TYPE, VarType, fmi3_wording,
    instantiation_token, table_with_time,
};

use crate::xml3::*;
use crate::{cbindgen_header, escape, tunable_names, unit_definitions, variable_rows};

/// Checked-in FMI 3.0 model description, relative to the workspace root.
pub const MODEL_DESCRIPTION_PATH: &str = "modelDescription/fmi3/modelDescription.xml";
/// Checked-in C header of the fmi3 functions, relative to the workspace root.
pub const HEADER_PATH: &str = "include/railride_fmi3.h";
/// The FMI 3.0 FMU's file name.
pub const FMU_NAME: &str = "railride-fmi3.fmu";

/// Every function of the standard's fmi3Functions.h, as exported by the library.
pub const FUNCTIONS: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

/// The FMI 3.0 model description, as the XML text that goes into the FMU.
pub fn model_description() -> String {
    let vars = table_with_time();
    // The continuous states' nominals go through declared types, one per unit and
    // nominal: FMI 3.0 allows `nominal` on the variable too, but the fmi crate's 0.8
    // schema (a host the tests run) refuses that attribute on a Float64 variable while it
    // reads it on a Float64Type; a variable without its own nominal has its declared
    // type's, so every host gets them either way, and fmi3GetNominalsOfContinuousStates
    // gives the same numbers.
    let nominal = crate::nominals();
    let mut float64_types: Vec<Float64Type> = Vec::new();
    let mut declared_type = |unit: &str, nominal: f64| {
        let name = format!(
            "{}.nominal_{nominal:e}",
            if unit.is_empty() { "1" } else { unit }
        );
        if !float64_types.iter().any(|t| t.name == name) {
            float64_types.push(Float64Type {
                name: name.clone(),
                unit: (!unit.is_empty()).then(|| unit.into()),
                nominal,
            });
        }
        name
    };
    // the value reference of each state, for the `derivative` attributes
    let state_vr = |slot| {
        vars.iter()
            .find(|v| v.binding == Binding::State(slot))
            .expect("every state is a variable")
            .vr
    };
    let bound = |inclusive: bool, x: f64| (inclusive && x.is_finite()).then_some(x);
    let variables = vars
        .iter()
        .map(|v| {
            let min = v.range.as_ref().and_then(|r| bound(r.min_inclusive, r.min));
            let max = v.range.as_ref().and_then(|r| bound(r.max_inclusive, r.max));
            let (name, value_reference) = (v.name.clone(), v.vr);
            let description = fmi3_wording(&v.description);
            let causality: String = v.causality.as_str().into();
            let variability: String = v.variability.as_str().into();
            let initial = match v.causality {
                Causality::Parameter => Some("exact".to_string()),
                // the run starts at the static equilibrium, computed at initialization
                Causality::Local => Some("calculated".to_string()),
                _ => None,
            };
            match v.var_type {
                VarType::Real => Variable::Float64(Float64 {
                    name,
                    value_reference,
                    description,
                    causality,
                    variability,
                    initial,
                    unit: (!v.unit.is_empty()).then(|| v.unit.into()),
                    display_unit: v.display_unit.map(Into::into),
                    min,
                    max,
                    // in the declared type (above)
                    nominal: None,
                    declared_type: match v.binding {
                        Binding::State(slot) => Some(declared_type(v.unit, nominal[slot.index()])),
                        _ => None,
                    },
                    start: v.start,
                    derivative: match v.binding {
                        Binding::Derivative(slot) => Some(state_vr(slot)),
                        _ => None,
                    },
                }),
                VarType::Integer => Variable::Int32(Int32 {
                    name,
                    value_reference,
                    description,
                    causality,
                    variability,
                    initial,
                    min: min.map(|x| x as i32),
                    max: max.map(|x| x as i32),
                    start: v.start.map(|x| x as i32),
                }),
                VarType::Enumeration => Variable::Enumeration(Enumeration {
                    name,
                    value_reference,
                    description,
                    causality,
                    variability,
                    initial,
                    declared_type: TRACK_SOURCE_TYPE.0.into(),
                    start: v.start.map(|x| x as i64),
                }),
            }
        })
        .collect();
    // one ModelStructure for both interfaces: the outputs and the state derivatives
    // with the inputs and continuous states they depend on directly, as
    // fmi3GetVariableDependencies gives them
    let (mut outputs, mut derivatives) = (Vec::new(), Vec::new());
    for (vr, deps) in continuous_dependencies(&vars) {
        let unknown = Unknown {
            value_reference: vr,
            dependencies: Some(
                deps.iter()
                    .map(|d| d.to_string())
                    .collect::<Vec<_>>()
                    .join(" "),
            ),
        };
        match vars[vr as usize].binding {
            Binding::Derivative(_) => derivatives.push(unknown),
            _ => outputs.push(unknown),
        }
    }
    // Initial values of the outputs, states and derivatives depend on inputs and
    // parameters alike (the start is the static equilibrium): no dependencies
    // attribute, i.e. "on all knowns".
    let initial = vars
        .iter()
        .filter(|v| {
            matches!(
                v.binding,
                Binding::Output(_) | Binding::State(_) | Binding::Derivative(_)
            )
        })
        .map(|v| Unknown {
            value_reference: v.vr,
            dependencies: None,
        })
        .collect();
    let md = FmiModelDescription {
        fmi_version: "3.0".into(),
        model_name: "railride".into(),
        instantiation_token: instantiation_token(),
        description: "Vertical ride comfort of a railway coach: flexible carbody on two \
                      bogies (7 DOF) with EN 12299 W_ab-weighted accelerations at C, B1, B2"
            .into(),
        version: env!("CARGO_PKG_VERSION").into(),
        license: "MIT OR Apache-2.0".into(),
        generation_tool: "railride fmu-build".into(),
        variable_naming_convention: "structured".into(),
        model_exchange: ModelExchange {
            model_identifier: MODEL_IDENTIFIER.into(),
            needs_execution_tool: false,
            can_be_instantiated_only_once_per_process: false,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivatives: true,
            provides_adjoint_derivatives: true,
            // every completed step commits (the profile's record, the random rail's
            // horizon)
            needs_completed_integrator_step: true,
            provides_evaluate_discrete_states: false,
        },
        co_simulation: CoSimulation {
            model_identifier: MODEL_IDENTIFIER.into(),
            needs_execution_tool: false,
            can_be_instantiated_only_once_per_process: false,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivatives: true,
            provides_adjoint_derivatives: true,
            max_output_derivative_order: 1,
            provides_intermediate_update: false,
            can_handle_variable_communication_step_size: true,
            has_event_mode: false,
        },
        unit_definitions: UnitDefinitions {
            units: unit_definitions(),
        },
        type_definitions: TypeDefinitions {
            float64_types,
            enumeration_types: vec![EnumerationType {
                name: TRACK_SOURCE_TYPE.0.into(),
                items: TRACK_SOURCE_TYPE
                    .1
                    .iter()
                    .map(|(value, name, description)| Item {
                        name: (*name).into(),
                        value: *value,
                        description: (*description).into(),
                    })
                    .collect(),
            }],
        },
        log_categories: LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|(n, d)| Category {
                    name: (*n).into(),
                    description: fmi3_wording(d),
                })
                .collect(),
        },
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            step_size: DEFAULT_STEP_S,
        },
        model_variables: ModelVariables { variables },
        model_structure: ModelStructure {
            outputs,
            derivatives,
            initial_unknowns: initial,
        },
    };
    to_string(&md)
}

/// The C header of the fmi3 functions, generated by cbindgen from `src/fmi3/abi`. It
/// declares them with the official FMI 3.0 type names and includes `fmi3Functions.h`
/// for them, so a host compiles against both.
pub fn header() -> String {
    cbindgen_header(
        "src/fmi3/abi/mod.rs",
        "RAILRIDE_FMI3_H",
        "fmi3Functions.h",
        "/* railride: FMI 3.0 FMU (co-simulation and model exchange) of the vertical ride\n \
         * comfort of a railway coach. Generated by `cargo run -p fmu-build` (cbindgen) from src/fmi3/abi;\n \
         * do not edit. The types are the official ones from fmi3Functions.h. */",
    )
}

/// documentation/index.html of the FMI 3.0 FMU.
pub fn documentation() -> String {
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>railride FMU (FMI 3.0)</title>
<style>body{{font-family:sans-serif;max-width:80em;margin:auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;vertical-align:top}}</style>
</head><body>
<h1>railride {version}: FMI 3.0 FMU (Co-Simulation and Model Exchange)</h1>
<p>Vertical ride comfort of a railway passenger coach: a flexible carbody (bounce, pitch,
first vertical bending) on two bogies (bounce, pitch), excited by the track irregularity
under its four axles. The carbody accelerations at the centre C and above the bogie pivots
B1 and B2 are weighted with the EN 12299 filter W<sub>ab</sub>; the rms of
<code>comfort.aw_*</code> over 5 s blocks gives the comfort index N<sub>MV</sub>. The same
model, variables and value references as the FMI 2.0 FMU <code>railride.fmu</code>, from
the same library.</p>
<h2>Quick start</h2>
<p>With <a href="https://github.com/CATIA-Systems/FMPy">fmpy</a>
(<code>pip install fmpy</code>): 60 s at 250 km/h on the FMU's own random
low-quality track.</p>
<pre>from fmpy import simulate_fmu
result = simulate_fmu("railride-fmi3.fmu", stop_time=60, step_size=1e-3, output_interval=1e-3,
    start_values={{"track.source": 4,          # 1 axles, 2 profile, 3 harmonic, 4 random
                  "vehicle.speed": 250 / 3.6, # m/s (display unit km/h)
                  "suspension.zeta_c": 0.15}},
    output=["comfort.aw_C", "comfort.N_MV_C"])
print(result["comfort.N_MV_C"][-1])</pre>
<p>From C: unzip the FMU, <code>dlopen</code> <code>binaries/x86_64-linux/railride.so</code>
and call <code>fmi3InstantiateCoSimulation</code> with the <code>instantiationToken</code> of
<code>modelDescription.xml</code>, <code>fmi3EnterInitializationMode</code>, set parameters
and inputs (<code>fmi3SetFloat64</code>; <code>track.seed</code> with
<code>fmi3SetInt32</code>, the enumeration <code>track.source</code> with
<code>fmi3SetInt64</code>), <code>fmi3ExitInitializationMode</code>, then
<code>fmi3SetFloat64</code>, <code>fmi3DoStep</code>, <code>fmi3GetFloat64</code> each
step.</p>
<h2>Stepping</h2>
<p>The vehicle and the three filters are one linear system. Every communication step is
exact for inputs held over the step (FMI 3.0 has no input derivatives for Co-Simulation;
railride provides no intermediate update, so inputs are held: take smaller steps for
faster inputs, or let the <code>profile</code> source ramp the trailing axles along the
distance). Variable communication step sizes are allowed. There is no Event Mode:
<code>fmi3ExitInitializationMode</code> enters Step Mode. The run starts at rest under the
inputs present at <code>fmi3ExitInitializationMode</code> (static equilibrium). Tunable
parameters: {tunable}; the others can only be set before
<code>fmi3ExitInitializationMode</code>.</p>
<p>Directional and adjoint derivatives of outputs with respect to inputs are exact;
<code>fmi3GetVariableDependencies</code> gives the ModelStructure's dependencies of each
output. Output derivatives of order 1 are available. FMU states can be saved, restored
(also into another instance) and serialized ({size} bytes plus the track source's
state). Not offered, and refused with a log line: Scheduled Execution (its instantiation
returns NULL), clocks, Configuration Mode, and Event Mode in Co-Simulation.</p>
<h2>Model Exchange</h2>
<p><code>fmi3InstantiateModelExchange</code> gives an instance whose host integrates the 42
continuous states (<code>states.*</code>, each with its derivative
<code>der(states.*)</code>): the 14 vehicle states, the 24 of the W<sub>ab</sub> filters,
the distance travelled and three integrals of a<sub>w</sub><sup>2</sup> over the current
5 s block. The derivatives are exact (A x + B u of the same system the Co-Simulation
steps exponentiate), as are the directional and adjoint derivatives of derivatives and
outputs with respect to states and inputs. There are no event indicators; the block ends
are time events (<code>nextEventTime</code> of <code>fmi3UpdateDiscreteStates</code>), at
which the block integrals restart at zero. <code>fmi3ExitInitializationMode</code> enters
Event Mode; <code>fmi3CompletedIntegratorStep</code> is needed (it commits the track
sources' history).</p>
<h2>Logging categories</h2><ul>{cats}</ul>
<h2>Variables</h2>
<p>Reals are Float64, <code>track.seed</code> is an Int32, <code>track.source</code> an
Enumeration (read and set as Int64).</p>
<table><tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>unit</th><th>display unit</th><th>start</th><th>allowed</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        version = env!("CARGO_PKG_VERSION"),
        tunable = tunable_names(),
        size = railride::coach::state::FIXED_SIZE,
        cats = LOG_CATEGORIES
            .iter()
            .map(|(n, d)| format!("<li><code>{n}</code>: {}</li>", escape(&fmi3_wording(d))))
            .collect::<String>(),
        rows = variable_rows(&table_with_time(), fmi3_wording),
    )
}
