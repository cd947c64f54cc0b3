//! The README's variable table must be what fmu-build generates from the variable table.
//! `BLESS=1 cargo test -p fmu-build` (or `cargo run --release -p fmu-build`) rewrites it.

use fmu_build::markdown::{BEGIN, END, README_PATH, with_current_table};
use fmu_build::workspace_root;

#[test]
fn readme_variable_table_is_current() {
    let path = workspace_root().join(README_PATH);
    let readme = std::fs::read_to_string(&path).unwrap();
    let fresh = with_current_table(&readme)
        .unwrap_or_else(|| panic!("{README_PATH} lacks the markers {BEGIN} ... {END}"));
    if std::env::var_os("BLESS").is_some_and(|v| v == "1") {
        std::fs::write(&path, fresh).unwrap();
        return;
    }
    assert!(
        readme == fresh,
        "the variable table in {README_PATH} is stale: run `cargo run --release -p fmu-build` \
         or `BLESS=1 cargo test -p fmu-build`"
    );
}

#[test]
fn table_lists_every_variable_once() {
    let table = fmu_build::markdown::variables_table();
    for v in railride::fmi::variables::table() {
        assert_eq!(
            table.matches(&format!("| `{}` |", v.name)).count(),
            1,
            "{}",
            v.name
        );
    }
}

#[test]
fn fmu_documentation_has_the_quick_start_the_comfort_index_and_every_variable() {
    let html = fmu_build::documentation();
    for section in [
        "<h2>Quick start</h2>",
        "<h2>The comfort index</h2>",
        "simulate_fmu(",
    ] {
        assert!(
            html.contains(section),
            "documentation/index.html lacks {section}"
        );
    }
    for v in railride::fmi::variables::table() {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{} is not documented",
            v.name
        );
    }
}

#[test]
fn fmi3_documentation_has_the_quick_start_the_decisions_and_every_variable() {
    let html = fmu_build::fmi3::documentation();
    for section in [
        "<h2>Quick start</h2>",
        "railride-fmi3.fmu",
        "no intermediate update",
        "fmi3SetInt64",
    ] {
        assert!(
            html.contains(section),
            "the FMI 3.0 documentation lacks {section}"
        );
    }
    assert!(
        !html.contains("fmi2"),
        "the FMI 3.0 documentation names FMI 2.0 functions"
    );
    for v in railride::fmi::variables::table_with_time() {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{} is not documented",
            v.name
        );
    }
}
