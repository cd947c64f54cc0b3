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
    let initial: Vec<usize> = md
        .model_structure
        .initial_unknowns
        .unknowns
        .iter()
        .map(|u| u.index)
        .collect();
    assert_eq!(initial, outputs);
    // weighted accelerations depend on no input directly, carbody accelerations on all
    // (the four eta_j, track.eta for the profile source, forces and damping factors)
    for u in &md.model_structure.outputs.unknowns {
        let name = &table[u.index - 1].name;
        let deps = u.dependencies.as_deref().unwrap();
        if name.starts_with("comfort.") || name.starts_with("coordinates.") {
            assert_eq!(deps, "", "{name}");
        }
        if name.starts_with("carbody.acc_") {
            assert_eq!(deps.split(' ').count(), 9, "{name}");
            let eta = table.iter().position(|v| v.name == "track.eta").unwrap() + 1;
            assert!(deps.split(' ').any(|d| d == eta.to_string()), "{name}");
        }
        if name.starts_with("track.distance") {
            assert_eq!(deps, "", "{name}");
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
    let fmi2 = railride::fmi::variables::table();
    let vars = &md.model_variables.variables;
    // the same variables and value references, then the independent variable time
    assert_eq!(vars.len(), fmi2.len() + 1);
    for (sv, v) in vars.iter().zip(&fmi2) {
        assert_eq!(sv.common().name, v.name);
        assert_eq!(sv.common().value_reference, v.vr);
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
    }
    match vars.last().unwrap() {
        Variable::Float64(t) => {
            assert_eq!(
                (t.name.as_str(), t.causality.as_str()),
                ("time", "independent")
            );
            assert_eq!(t.value_reference as usize, fmi2.len());
        }
        other => panic!("the last variable is {other:?}"),
    }
    // FMI 3.0 words: nothing names an FMI 2.0 function
    assert!(
        !text.contains("fmi2"),
        "the FMI 3.0 description names FMI 2.0 functions"
    );
    // the ModelStructure lists every output with its dependencies, as the FMI 2.0
    // description does (value references instead of 1-based indices)
    let two = xml::parse(&model_description()).unwrap();
    assert_eq!(
        md.model_structure.outputs.len(),
        two.model_structure.outputs.unknowns.len()
    );
    for (o3, o2) in md
        .model_structure
        .outputs
        .iter()
        .zip(&two.model_structure.outputs.unknowns)
    {
        assert_eq!(o3.value_reference as usize + 1, o2.index);
        let shifted: Vec<String> = o3
            .dependencies
            .as_deref()
            .unwrap()
            .split_whitespace()
            .map(|d| (d.parse::<usize>().unwrap() + 1).to_string())
            .collect();
        assert_eq!(shifted.join(" "), o2.dependencies.clone().unwrap());
    }
    assert_eq!(
        md.model_structure.initial_unknowns.len(),
        md.model_structure.outputs.len()
    );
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
