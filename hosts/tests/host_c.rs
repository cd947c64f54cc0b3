//! The C host (hosts/tests/c/host.c): compiled with `gcc -std=c11 -Wall -Wextra -Werror
//! -pedantic` against fmpy's official FMI 2.0 headers and the generated
//! include/railride.h, run on the library of the packaged FMU under valgrind: no
//! errors, nothing lost. Also `nm -D`: the library exports exactly the 34 FMI functions.

mod common;

use common::*;
use railride::coach::{Input, Observable, Parameter};
use railride::fmi::variables::{Binding, guid, table};
use railride::model::parts::Axle;
use std::process::Command;

fn vr_of(b: Binding) -> u32 {
    table().iter().find(|v| v.binding == b).unwrap().vr
}

#[test]
fn c_host_under_valgrind_has_no_errors_and_no_leaks() {
    let dir = scratch("c-host");
    let lib = extract("binaries/linux64/railride.so", &dir);
    let exe = dir.join("host");
    compile_c_host("host.c", &exe);

    let first_output = table()
        .iter()
        .find(|v| matches!(v.binding, Binding::Output(Observable::Sim(_))))
        .unwrap()
        .vr;
    let n_outputs = table()
        .iter()
        .filter(|v| matches!(v.binding, Binding::Output(Observable::Sim(_))))
        .count();
    let args = [
        lib.display().to_string(),
        guid(),
        vr_of(Binding::Input(Input::AxleHeight(Axle::A1))).to_string(),
        first_output.to_string(),
        n_outputs.to_string(),
        vr_of(Binding::Parameter(Parameter::ZetaC)).to_string(),
    ];
    let (stdout, stderr) = run_under_valgrind(&exe, &args);
    eprintln!(
        "{stdout}{}",
        stderr
            .lines()
            .filter(|l| l.contains("SUMMARY") || l.contains("lost") || l.contains("reachable"))
            .collect::<Vec<_>>()
            .join("\n")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_library_exports_exactly_the_34_fmi2_functions() {
    let dir = scratch("nm");
    let lib = extract("binaries/linux64/railride.so", &dir);
    let out = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&lib)
        .output()
        .expect("nm (binutils) is installed");
    assert!(out.status.success());
    let mut exported: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(String::from))
        .collect();
    exported.sort();
    let mut expected: Vec<String> = fmu_functions().iter().map(|s| s.to_string()).collect();
    expected.sort();
    assert_eq!(exported, expected);
    let text = String::from_utf8_lossy(&out.stdout);
    for f in fmu_functions() {
        assert!(
            text.lines().any(|l| l.ends_with(&format!(" T {f}"))),
            "{f} is not a text symbol"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The 34 names of the FMI 2.0 standard (common and co-simulation functions).
fn fmu_functions() -> [&'static str; 34] {
    [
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
    ]
}
