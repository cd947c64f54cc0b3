//! Generation of the FMU's artefacts from the variable table: modelDescription.xml,
//! the C header (cbindgen) and the documentation page. The binary (`main.rs`) builds
//! the library, writes these and zips the FMU; the tests compare the checked-in copies
//! with what these functions produce.

use std::path::{Path, PathBuf};

use railride::coach::{Coach, DEFAULT_STEP_S, N_CONTINUOUS_STATES};
use railride::fmi::MODEL_IDENTIFIER;
use railride::fmi::structure::continuous_dependencies;
use railride::fmi::variables::{
    Binding, Causality, LOG_CATEGORIES, TRACK_SOURCE_TYPE, UNITS, VarType, Variability, Variable,
    guid, table,
};
pub mod binaries;
pub mod cross_check;
pub mod fmi3;
pub mod guide;
pub mod markdown;
pub mod platform;
pub mod xml;
pub mod xml3;

/// The workspace root (the railride crate).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu-build lives inside the workspace")
        .to_path_buf()
}

/// Checked-in model description, relative to the workspace root.
pub const MODEL_DESCRIPTION_PATH: &str = "modelDescription/modelDescription.xml";
/// Checked-in C header, relative to the workspace root.
pub const HEADER_PATH: &str = "include/railride.h";

/// The FMI 2.0 function names, as exported by the library: the 34 common and
/// Co-Simulation functions, then the 10 of Model Exchange.
pub const FMI2_FUNCTIONS: [&str; 44] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// The direct dependencies of the outputs and the state derivatives as FMI 2.0 writes
/// them (1-based ModelVariables indices): on the inputs (both interfaces) and the
/// continuous states (Model Exchange), from the structure every railride FMU shares
/// ([`continuous_dependencies`]: the coach's non-zero entries of A, B, C, D and the
/// damping-dependent terms, under any track source). The value references are the
/// positions in the table, so index = value reference + 1.
fn dependency_indices(vars: &[Variable], keep: fn(Binding) -> bool) -> Vec<xml::Unknown> {
    continuous_dependencies(vars)
        .into_iter()
        .filter(|(vr, _)| keep(vars[*vr as usize].binding))
        .map(|(vr, deps)| {
            let list: Vec<String> = deps.iter().map(|k| (k + 1).to_string()).collect();
            xml::Unknown {
                index: vr as usize + 1,
                dependencies: Some(list.join(" ")),
            }
        })
        .collect()
}

/// The nominals of the default coach's continuous states.
pub(crate) fn nominals() -> [f64; N_CONTINUOUS_STATES] {
    let mut out = [0.0; N_CONTINUOUS_STATES];
    Coach::new_continuous()
        .nominals(&mut out)
        .expect("the default coach has nominals");
    out
}

/// The unit definitions of the table, as both model descriptions write them.
pub(crate) fn unit_definitions() -> Vec<xml::Unit> {
    use xml::*;
    UNITS
        .iter()
        .map(|u| {
            let e = |k: usize| (u.exponents[k] != 0).then_some(u.exponents[k]);
            Unit {
                name: u.name.into(),
                base_unit: BaseUnit {
                    kg: e(0),
                    m: e(1),
                    s: e(2),
                    rad: e(3),
                },
                display_units: u
                    .display
                    .iter()
                    .map(|(n, f)| DisplayUnit {
                        name: (*n).into(),
                        factor: *f,
                    })
                    .collect(),
            }
        })
        .collect()
}

/// The model description, as the XML text that goes into the FMU.
pub fn model_description() -> String {
    use xml::*;
    let vars = table();
    let units = unit_definitions();
    let nominal = nominals();
    // 1-based index of each state variable, for the `derivative` attributes
    let state_index = |slot| {
        vars.iter()
            .position(|v| v.binding == Binding::State(slot))
            .expect("every state is a variable")
            + 1
    };
    let variables = vars
        .iter()
        .map(|v| {
            let bound = |inclusive: bool, x: f64| (inclusive && x.is_finite()).then_some(x);
            ScalarVariable {
                name: v.name.clone(),
                value_reference: v.vr,
                description: v.description.clone(),
                causality: v.causality.as_str().into(),
                variability: v.variability.as_str().into(),
                initial: match v.causality {
                    Causality::Parameter => Some("exact".into()),
                    // the run starts at the static equilibrium, computed at initialization
                    Causality::Local => Some("calculated".into()),
                    _ => None,
                },
                real: (v.var_type == VarType::Real).then(|| Real {
                    unit: v.unit.into(),
                    display_unit: v.display_unit.map(Into::into),
                    start: v.start,
                    min: v.range.as_ref().and_then(|r| bound(r.min_inclusive, r.min)),
                    max: v.range.as_ref().and_then(|r| bound(r.max_inclusive, r.max)),
                    nominal: match v.binding {
                        Binding::State(slot) => Some(nominal[slot.index()]),
                        _ => None,
                    },
                    derivative: match v.binding {
                        Binding::Derivative(slot) => Some(state_index(slot)),
                        _ => None,
                    },
                }),
                integer: (v.var_type == VarType::Integer).then(|| Integer {
                    start: v.start.map(|x| x as i32),
                    min: v
                        .range
                        .as_ref()
                        .and_then(|r| bound(r.min_inclusive, r.min))
                        .map(|x| x as i32),
                    max: v
                        .range
                        .as_ref()
                        .and_then(|r| bound(r.max_inclusive, r.max))
                        .map(|x| x as i32),
                }),
                enumeration: (v.var_type == VarType::Enumeration).then(|| Enumeration {
                    declared_type: TRACK_SOURCE_TYPE.0.into(),
                    start: v.start.map(|x| x as i32),
                }),
            }
        })
        .collect();
    let outputs = dependency_indices(&vars, |b| matches!(b, Binding::Output(_)));
    let derivatives = dependency_indices(&vars, |b| matches!(b, Binding::Derivative(_)));
    // Initial values of the outputs, states and derivatives depend on inputs and
    // parameters alike (the start is the static equilibrium): no dependencies
    // attribute, i.e. "on all knowns".
    let initial = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            matches!(
                v.binding,
                Binding::Output(_) | Binding::State(_) | Binding::Derivative(_)
            )
        })
        .map(|(i, _)| Unknown {
            index: i + 1,
            dependencies: None,
        })
        .collect();
    let md = FmiModelDescription {
        fmi_version: "2.0".into(),
        model_name: "railride".into(),
        guid: guid(),
        description: "Vertical ride comfort of a railway coach: flexible carbody on two \
                      bogies (7 DOF) with EN 12299 W_ab-weighted accelerations at C, B1, B2 \
                      (Model Exchange and Co-Simulation)"
            .into(),
        version: env!("CARGO_PKG_VERSION").into(),
        license: "MIT OR Apache-2.0".into(),
        generation_tool: "railride fmu-build".into(),
        variable_naming_convention: "structured".into(),
        number_of_event_indicators: 0,
        model_exchange: ModelExchange {
            model_identifier: MODEL_IDENTIFIER.into(),
            needs_execution_tool: false,
            // the profile records its input and the random rail moves its horizon there
            completed_integrator_step_not_needed: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: true,
        },
        co_simulation: CoSimulation {
            model_identifier: MODEL_IDENTIFIER.into(),
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: true,
            can_interpolate_inputs: true,
            max_output_derivative_order: 1,
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            provides_directional_derivative: true,
        },
        unit_definitions: UnitDefinitions { units },
        type_definitions: TypeDefinitions {
            simple_types: vec![SimpleType {
                name: TRACK_SOURCE_TYPE.0.into(),
                enumeration: EnumerationType {
                    items: TRACK_SOURCE_TYPE
                        .1
                        .iter()
                        .map(|(value, name, description)| Item {
                            name: (*name).into(),
                            value: *value,
                            description: (*description).into(),
                        })
                        .collect(),
                },
            }],
        },
        log_categories: LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|(n, d)| Category {
                    name: (*n).into(),
                    description: (*d).into(),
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
            outputs: Unknowns { unknowns: outputs },
            derivatives: Unknowns {
                unknowns: derivatives,
            },
            initial_unknowns: Unknowns { unknowns: initial },
        },
    };
    xml::to_string(&md)
}

/// The C header of the exported functions, generated by cbindgen from `src/fmi2/abi`.
/// It declares the functions with the official FMI 2.0 type names and includes
/// `fmi2Functions.h` for them, so a host compiles against both.
pub fn header() -> String {
    cbindgen_header(
        "src/fmi2/abi/mod.rs",
        "RAILRIDE_H",
        "fmi2Functions.h",
        "/* railride: FMI 2.0 FMU (Model Exchange and Co-Simulation) of the vertical ride\n \
         * comfort of a railway coach. Generated by `cargo run -p fmu-build` (cbindgen)\n \
         * from src/fmi2/abi; do not edit. The types are the official ones from\n \
         * fmi2Functions.h. */",
    )
}

/// A header of the functions exported by the ABI module `src` (relative to the
/// workspace root): only functions, declared with the official type names of the
/// standard header `include` (which it includes), in source order.
pub(crate) fn cbindgen_header(src: &str, guard: &str, include: &str, banner: &str) -> String {
    let mut config = cbindgen::Config {
        language: cbindgen::Language::C,
        include_guard: Some(guard.into()),
        includes: vec![include.into()],
        no_includes: true,
        usize_is_size_t: true,
        style: cbindgen::Style::Type,
        documentation: true,
        header: Some(banner.into()),
        autogen_warning: None,
        ..Default::default()
    };
    config.export.item_types = vec![cbindgen::ItemType::Functions];
    config.function.sort_by = Some(cbindgen::SortKey::None);
    let mut out = Vec::new();
    cbindgen::Builder::new()
        .with_config(config)
        .with_src(workspace_root().join(src))
        .generate()
        .unwrap_or_else(|e| panic!("cbindgen parses {src}: {e}"))
        .write(&mut out);
    String::from_utf8(out).expect("cbindgen writes UTF-8")
}

pub(crate) fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The rows of the documentation's variable table, descriptions in `wording`.
pub(crate) fn variable_rows(vars: &[Variable], wording: fn(&str) -> String) -> String {
    let mut rows = String::new();
    for v in vars {
        let start = v.start.map(|s| s.to_string()).unwrap_or_default();
        let range = v.range.as_ref().map(|r| r.to_string()).unwrap_or_default();
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(&v.name),
            v.vr,
            v.causality.as_str(),
            v.variability.as_str(),
            escape(v.unit),
            escape(v.display_unit.unwrap_or("")),
            start,
            escape(&range),
            escape(&wording(&v.description))
        ));
    }
    rows
}

/// The tunable parameters' names.
pub(crate) fn tunable_names() -> String {
    table()
        .iter()
        .filter(|v| v.variability == Variability::Tunable)
        .map(|v| v.name.clone())
        .collect::<Vec<_>>()
        .join(", ")
}

/// documentation/index.html: the variable table with units and descriptions.
pub fn documentation() -> String {
    let rows = variable_rows(&table(), |d| d.to_string());
    let tunable = tunable_names();
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>railride FMU</title>
<style>body{{font-family:sans-serif;max-width:80em;margin:auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;vertical-align:top}}</style>
</head><body>
<h1>railride {version}: FMI 2.0 FMU (Model Exchange and Co-Simulation)</h1>
<p>Vertical ride comfort of a railway passenger coach: a flexible carbody (bounce, pitch,
first vertical bending) on two bogies (bounce, pitch), excited by the track irregularity
under its four axles. The carbody accelerations at the centre C and above the bogie pivots
B1 and B2 are weighted with the EN 12299 filter W<sub>ab</sub>; the rms of
<code>comfort.aw_*</code> over 5 s blocks gives the comfort index N<sub>MV</sub>.</p>
{guide}<h2>Stepping</h2>
<p>The vehicle and the three filters are one linear system. Every communication step is
exact for inputs held over the step and, when the master gives first derivatives of the
inputs (<code>fmi2SetRealInputDerivatives</code>), for ramps. Discretisations are cached per
step size, damping factors and damping ratio. The damping factors are held over each step.
The run starts at rest under the inputs present at <code>fmi2ExitInitializationMode</code>
(static equilibrium). Tunable parameters: {tunable}; the others can only be set before
<code>fmi2ExitInitializationMode</code>. <code>vehicle.speed</code> moves the internal
track sources (profile, harmonic, random) under the axles; with <code>axles</code> the
master gives the four heights and the speed is not used.</p>
<p>Directional derivatives (<code>fmi2GetDirectionalDerivative</code>) of outputs with
respect to inputs are exact. Output derivatives of order 1 are available. FMU states can be
saved, restored (also into another instance) and serialized (versioned,
checksummed; {size} bytes plus the track source's state, about 28 kB with the random
rail).</p>
<h2>Model Exchange</h2>
<p>The same binary, instantiated with <code>fmi2ModelExchange</code>, lets the host's own
solver integrate the coach: {nx} continuous states (the variables <code>states.*</code>,
each with its derivative <code>der(states.*)</code>): the 14 vehicle states (coordinates and
generalised momenta), the 24 states of the three W<sub>ab</sub> filters, the distance
<code>states.distance</code> (d/dt = <code>vehicle.speed</code>) and the integrals
<code>states.aw2_integral_*</code> of a<sub>w</sub><sup>2</sup> over the current 5 s block.
The derivatives are exact (A x + B u of the same system the Co-Simulation steps
exponentiate), and so are the directional derivatives of derivatives and outputs with
respect to states and inputs. The harmonic and random rails are functions of the distance
state, exact at every evaluation; with <code>axles</code> the inputs are the host's values,
with <code>profile</code> the leading input is recorded at every
<code>fmi2CompletedIntegratorStep</code> and event and the trailing axles interpolate that
record in distance. The 5 s block ends are time events
(<code>nextEventTimeDefined</code>): there <code>comfort.rms5_*</code> and
<code>comfort.N_MV_*</code> take the block's integral and the integrals restart at zero
(<code>valuesOfContinuousStatesChanged</code>); <code>comfort.N_gauss_*</code> follows the
integral over all time. There are no event indicators. Nominals
(<code>fmi2GetNominalsOfContinuousStates</code>, and the <code>nominal</code> attributes) are
each state's rms in a reference ride, so a relative tolerance means the same for all of
them. Time must not go back behind the last completed integrator step or event.</p>
<h2>Logging categories</h2><ul>{cats}</ul>
<h2>Variables</h2>
<table><tr><th>name</th><th>value reference</th><th>causality</th><th>variability</th><th>unit</th><th>display unit</th><th>start</th><th>allowed</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        version = env!("CARGO_PKG_VERSION"),
        guide = guide::quick_start_html(),
        tunable = tunable,
        size = railride::coach::state::FIXED_SIZE,
        nx = N_CONTINUOUS_STATES,
        cats = LOG_CATEGORIES
            .iter()
            .map(|(n, d)| format!("<li><code>{n}</code>: {}</li>", escape(d)))
            .collect::<String>(),
    )
}
