//! The checked-in model descriptions (modelDescription/modelDescription.xml, FMI 2.0;
//! modelDescription/fmi3/modelDescription.xml, FMI 3.0) and headers (include/railride.h,
//! include/railride_fmi3.h) must be what fmu-build generates from the current sources.
//! `BLESS=1 cargo test -p fmu-build` rewrites them.

use fmu_build::{
    HEADER_PATH, MODEL_DESCRIPTION_PATH, header, model_description, workspace_root, xml,
};
use railride::fmi::variables::VarType;

fn check(path: &str, fresh: &str) {
    let file = workspace_root().join(path);
    if std::env::var_os("BLESS").is_some_and(|v| v == "1") {
        std::fs::create_dir_all(file.parent().unwrap()).unwrap();
        std::fs::write(&file, fresh).unwrap();
        return;
    }
    let current = std::fs::read_to_string(&file).unwrap_or_default();
    assert!(
        current == fresh,
        "{path} is stale: run `cargo run --release -p fmu-build` or `BLESS=1 cargo test -p fmu-build`"
    );
}

#[test]
fn model_description_is_current() {
    check(MODEL_DESCRIPTION_PATH, &model_description());
}

#[test]
fn header_is_current() {
    check(HEADER_PATH, &header());
}

#[test]
fn model_description_parses_back_and_matches_the_table() {
    let md = xml::parse(&model_description()).unwrap();
    let table = railride::fmi::variables::table();
    assert_eq!(md.model_variables.variables.len(), table.len());
    for (sv, v) in md.model_variables.variables.iter().zip(&table) {
        assert_eq!(sv.name, v.name);
        assert_eq!(sv.value_reference, v.vr);
        match v.var_type {
            VarType::Real => {
                let real = sv.real.as_ref().expect("a Real");
                assert_eq!(real.unit, v.unit);
                assert_eq!(real.start, v.start);
            }
            VarType::Integer => {
                let int = sv.integer.as_ref().expect("an Integer");
                assert_eq!(int.start.map(f64::from), v.start);
            }
            VarType::Enumeration => {
                let e = sv.enumeration.as_ref().expect("an Enumeration");
                assert_eq!(e.start.map(f64::from), v.start);
                let declared = &md.type_definitions.simple_types[0];
                assert_eq!(declared.name, e.declared_type);
                let items: Vec<&str> = declared
                    .enumeration
                    .items
                    .iter()
                    .map(|i| i.name.as_str())
                    .collect();
                assert_eq!(items, ["axles", "profile", "harmonic", "random"]);
            }
        }
    }
    // every output is in Outputs and InitialUnknowns, in order
    let outputs: Vec<usize> = table
        .iter()
        .filter(|v| v.causality.as_str() == "output")
        .map(|v| v.vr as usize + 1)
        .collect();
    let listed: Vec<usize> = md
        .model_structure
        .outputs
        .unknowns
        .iter()
        .map(|u| u.index)
        .collect();
    assert_eq!(listed, outputs);
    // InitialUnknowns: the outputs, the states and their derivatives (Model Exchange),
    // in index order
    let initial: Vec<usize> = md
        .model_structure
        .initial_unknowns
        .unknowns
        .iter()
        .map(|u| u.index)
        .collect();
    let expected: Vec<usize> = table
        .iter()
        .filter(|v| matches!(v.causality.as_str(), "output" | "local"))
        .map(|v| v.vr as usize + 1)
        .collect();
    assert_eq!(initial, expected);
    let index = |name: &str| table.iter().position(|v| v.name == name).unwrap() + 1;
    let kind = |i: usize| table[i - 1].causality.as_str();
    let deps_of = |u: &fmu_build::xml::Unknown| -> Vec<usize> {
        u.dependencies
            .as_deref()
            .unwrap()
            .split(' ')
            .filter(|d| !d.is_empty())
            .map(|d| d.parse().unwrap())
            .collect()
    };
    // weighted accelerations depend on no input directly but on states, carbody
    // accelerations on all inputs (the four eta_j, track.eta for the profile source,
    // forces and damping factors) and on states, a coordinate on its own state only
    for u in &md.model_structure.outputs.unknowns {
        let name = &table[u.index - 1].name;
        let deps = deps_of(u);
        let inputs = deps.iter().filter(|d| kind(**d) == "input").count();
        let states = deps.iter().filter(|d| kind(**d) == "local").count();
        assert_eq!(
            inputs + states,
            deps.len(),
            "{name}: only inputs and states"
        );
        if name.starts_with("comfort.aw_") {
            // W_ab is strictly proper and its last section (16 Hz, numerator of degree 1)
            // has no feedthrough: a_w is that section's two states
            assert_eq!((inputs, states), (0, 2), "{name}: the last filter section");
        }
        if let Some(coordinate) = name.strip_prefix("coordinates.") {
            assert_eq!(deps, [index(&format!("states.{coordinate}"))], "{name}");
        }
        if name.starts_with("carbody.acc_") {
            assert_eq!(inputs, 9, "{name}");
            assert!(deps.contains(&index("track.eta")), "{name}");
        }
        if name == "track.distance" {
            assert_eq!(deps, [index("states.distance")], "{name}");
        }
        if name.starts_with("comfort.N_MV") || name.starts_with("comfort.rms5") {
            assert!(deps.is_empty(), "{name}");
        }
    }
    // every derivative names its state, in the order of the states
    let derivatives: Vec<usize> = md
        .model_structure
        .derivatives
        .unknowns
        .iter()
        .map(|u| u.index)
        .collect();
    assert_eq!(derivatives.len(), railride::coach::N_CONTINUOUS_STATES);
    for (u, d) in md
        .model_structure
        .derivatives
        .unknowns
        .iter()
        .zip(&derivatives)
    {
        let var = &md.model_variables.variables[d - 1];
        let state = var.real.as_ref().unwrap().derivative.unwrap();
        let state_var = &md.model_variables.variables[state - 1];
        assert_eq!(var.name, format!("der({})", state_var.name));
        assert!(state_var.real.as_ref().unwrap().nominal.unwrap() > 0.0);
        let deps = deps_of(u);
        match state_var.name.as_str() {
            // d z_c / dt = (M^-1 y2)_z_c: its own momentum only
            "states.z_c" => assert_eq!(deps, [index("states.momentum_z_c")]),
            "states.distance" => assert!(deps.is_empty()),
            // a_w^2: the two states a_w is made of
            "states.aw2_integral_B1" => assert_eq!(deps.len(), 2),
            // the front bogie's momentum sees the rail (through the distance), the
            // axle inputs of its axles, the leading input, the force and damping
            "states.momentum_z_b1" => {
                for input in ["track.eta_1", "track.eta_2", "track.eta", "states.distance"] {
                    assert!(deps.contains(&index(input)), "{input}");
                }
                assert!(!deps.contains(&index("track.eta_4")));
            }
            _ => {}
        }
    }
    assert_eq!(md.default_experiment.step_size, 1e-3);
}

#[test]
fn header_declares_every_function_with_the_official_types() {
    let h = header();
    for f in fmu_build::FMI2_FUNCTIONS {
        assert!(h.contains(&format!("{f}(")), "{f} is not declared");
    }
    assert!(h.contains("#include \"fmi2Functions.h\""));
    assert!(
        !h.contains("struct fmi2"),
        "types must be the official typedefs"
    );
}

#[test]
fn fmi3_model_description_is_current() {
    check(
        fmu_build::fmi3::MODEL_DESCRIPTION_PATH,
        &fmu_build::fmi3::model_description(),
    );
}

#[test]
fn fmi3_header_is_current() {
    check(fmu_build::fmi3::HEADER_PATH, &fmu_build::fmi3::header());
}

#[test]
fn fmi3_model_description_has_the_fmi2_variables_with_fmi3_types_and_words() {
    use fmu_build::xml3::{Variable, parse};
    let text = fmu_build::fmi3::model_description();
    let md = parse(&text).unwrap();
    // every FMI 2.0 variable: those of both interfaces with their value references, then
    // the independent variable time, then the continuous states and their derivatives
    // (Model Exchange), one value reference above FMI 2.0's
    let fmi2 = railride::fmi::variables::table();
    let n_common = fmi2
        .iter()
        .filter(|v| v.causality != railride::fmi::variables::Causality::Local)
        .count();
    let vars = &md.model_variables.variables;
    assert_eq!(vars.len(), fmi2.len() + 1);
    let fmi3_of = |k: usize| if k < n_common { k } else { k + 1 };
    for (k, v) in fmi2.iter().enumerate() {
        let sv = &vars[fmi3_of(k)];
        assert_eq!(sv.common().name, v.name);
        assert_eq!(sv.common().value_reference as usize, fmi3_of(v.vr as usize));
        match (sv, v.var_type) {
            (Variable::Float64(f), VarType::Real) => {
                assert_eq!(f.unit.as_deref(), Some(v.unit));
                assert_eq!(f.display_unit.as_deref(), v.display_unit);
                assert_eq!(f.start, v.start);
            }
            (Variable::Int32(i), VarType::Integer) => {
                assert_eq!(i.start.map(f64::from), v.start);
                assert_eq!(i.min, Some(0));
            }
            (Variable::Enumeration(e), VarType::Enumeration) => {
                assert_eq!(e.declared_type, "TrackSource");
                assert_eq!(e.start, Some(1));
            }
            (sv, t) => panic!("{} is {sv:?}, the table says {t:?}", v.name),
        }
        // a derivative names its state by value reference
        if let (Variable::Float64(f), Some(state)) = (sv, v.name.strip_prefix("der(")) {
            let state = state.trim_end_matches(')');
            let target = f.derivative.expect("a derivative attribute");
            assert_eq!(vars[target as usize].common().name, state);
        }
    }
    match &vars[n_common] {
        Variable::Float64(t) => {
            assert_eq!(
                (t.name.as_str(), t.causality.as_str()),
                ("time", "independent")
            );
            assert_eq!(t.value_reference as usize, n_common);
        }
        other => panic!("variable {n_common} is {other:?}"),
    }
    // FMI 3.0 words: nothing names an FMI 2.0 function
    assert!(
        !text.contains("fmi2"),
        "the FMI 3.0 description names FMI 2.0 functions"
    );
    // the ModelStructure lists every output and state derivative with the same
    // dependencies, by name, as the FMI 2.0 description (value references instead of
    // 1-based indices)
    let two = xml::parse(&model_description()).unwrap();
    let name3 = |vr: u32| vars[vr as usize].common().name.to_string();
    let name2 = |index: usize| fmi2[index - 1].name.clone();
    let deps3 = |u: &fmu_build::xml3::Unknown| -> Vec<String> {
        let d = u.dependencies.as_deref().unwrap();
        d.split_whitespace()
            .map(|d| name3(d.parse().unwrap()))
            .collect()
    };
    let deps2 = |u: &fmu_build::xml::Unknown| -> Vec<String> {
        let d = u.dependencies.as_deref().unwrap();
        d.split_whitespace()
            .map(|d| name2(d.parse().unwrap()))
            .collect()
    };
    for (three, two) in [
        (
            &md.model_structure.outputs,
            &two.model_structure.outputs.unknowns,
        ),
        (
            &md.model_structure.derivatives,
            &two.model_structure.derivatives.unknowns,
        ),
    ] {
        assert_eq!(three.len(), two.len());
        for (u3, u2) in three.iter().zip(two) {
            assert_eq!(name3(u3.value_reference), name2(u2.index));
            assert_eq!(deps3(u3), deps2(u2), "{}", name3(u3.value_reference));
        }
    }
    assert_eq!(
        md.model_structure.derivatives.len(),
        railride::coach::N_CONTINUOUS_STATES
    );
    // outputs, states and derivatives
    assert_eq!(
        md.model_structure.initial_unknowns.len(),
        md.model_structure.outputs.len() + 2 * railride::coach::N_CONTINUOUS_STATES
    );
    // each continuous state's nominal comes through its declared Float64Type: the
    // nominal of the FMI 2.0 description's state of the same name, in the same unit
    let types = &md.type_definitions.float64_types;
    let mut states = 0;
    for (sv, v2) in vars.iter().filter_map(|sv| match sv {
        Variable::Float64(f) => two
            .model_variables
            .variables
            .iter()
            .find(|v2| v2.name == f.name)
            .map(|v2| (f, v2)),
        _ => None,
    }) {
        let nominal2 = v2.real.as_ref().and_then(|r| r.nominal);
        match &sv.declared_type {
            Some(name) => {
                let t = types
                    .iter()
                    .find(|t| &t.name == name)
                    .unwrap_or_else(|| panic!("{}: no type {name}", sv.name));
                assert_eq!(Some(t.nominal), nominal2, "{}", sv.name);
                assert_eq!(t.unit, sv.unit, "{}", sv.name);
                states += 1;
            }
            None => assert_eq!(nominal2, None, "{} has a nominal in FMI 2.0", sv.name),
        }
    }
    assert_eq!(states, railride::coach::N_CONTINUOUS_STATES);
    let me = &md.model_exchange;
    assert!(me.needs_completed_integrator_step && !me.provides_evaluate_discrete_states);
    assert!(me.can_serialize_fmu_state && me.provides_directional_derivatives);
    let cs = &md.co_simulation;
    assert!(cs.can_handle_variable_communication_step_size && !cs.has_event_mode);
    assert!(!cs.provides_intermediate_update && cs.provides_adjoint_derivatives);
}

#[test]
fn fmi3_header_declares_every_function_with_the_official_types() {
    let h = fmu_build::fmi3::header();
    for f in fmu_build::fmi3::FUNCTIONS {
        assert!(h.contains(&format!("{f}(")), "{f} is not declared");
    }
    assert!(h.contains("#include \"fmi3Functions.h\""));
    assert!(
        !h.contains("struct fmi3"),
        "types must be the official typedefs"
    );
}
