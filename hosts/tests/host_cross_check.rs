//! The FMI cross-check layout that fmu-build writes into target/fmu/cross-check/: one
//! folder per interface (cs, me) and FMI 2.0 platform of the FMU (linux64, and win64
//! after scripts/fmu-all-platforms.sh) with the FMU, the inputs, the reference from the
//! library's simulator (no FMI) and the experiment's options.
//! hosts/tests/python/cross_check.py simulates the linux64 FMU of both interfaces with
//! fmpy as a cross-check importer, writes the result folders, and runs fmpy's validator
//! of vendor repositories over all of it: no problem; fmpy's Co-Simulation result equals
//! the cs reference to rounding; fmpy's Model Exchange result (CVode, the inputs
//! interpolated linearly) is within the tolerance that the me ReadMe states, converges
//! to the me reference as CVode's tolerance shrinks, and is far from the cs reference
//! (held inputs), so that a me reference with held inputs, or one a step late, fails.

mod common;

use common::*;
use std::path::{Path, PathBuf};
use std::process::Command;

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap().flatten() {
        let target = to.join(entry.file_name());
        if entry.path().is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), &target).unwrap();
        }
    }
}

fn layout() -> PathBuf {
    // fmu_path() checks that the FMU (and so the layout written with it) is current
    let dir = fmu_path().with_file_name("cross-check");
    assert!(dir.join("fmus").is_dir(), "{} is missing", dir.display());
    dir
}

/// What the me ReadMe promises of a solver at the options' RelTol, relative to each
/// output's peak (fmu-build's `cross_check::ME_TOLERANCE`).
const ME_TOLERANCE: f64 = 1e-3;
/// What CVode at a hundredth of that RelTol must reach: it measured 1.7e-6 (7.1e-5 at
/// the RelTol itself), so a reference off by more than about 1e-5 fails here though it
/// passes the ReadMe's tolerance.
const ME_TIGHTER_TOLERANCE: f64 = 1e-5;
/// How far the held-input solution must be from the Model Exchange result: it is 0.24
/// (the bogies' pitch rates); anything under 0.1 would mean that the two references no
/// longer tell the interpolated inputs from the held ones.
const HELD_MIN_DIFFERENCE: f64 = 0.1;

/// The last number of the line of `stdout` that starts with `prefix`.
fn figure(stdout: &str, prefix: &str) -> f64 {
    stdout
        .lines()
        .find_map(|l| l.strip_prefix(prefix))
        .and_then(|l| l.split_whitespace().last())
        .and_then(|w| w.parse().ok())
        .unwrap_or_else(|| panic!("no line `{prefix}...` in\n{stdout}"))
}

#[test]
fn fmpy_cross_check_validates_the_layout_and_the_linux64_result() {
    let version = env!("CARGO_PKG_VERSION");
    let mut platforms = vec!["linux64"];
    let names = zip::ZipArchive::new(std::fs::File::open(fmu_path()).unwrap())
        .unwrap()
        .file_names()
        .map(|n| n.unwrap().into_owned())
        .collect::<Vec<_>>();
    if names.iter().any(|n| n.starts_with("binaries/win64/")) {
        platforms.push("win64");
    }
    let source = layout();
    for (interface, p) in ["cs", "me"]
        .iter()
        .flat_map(|i| platforms.iter().map(move |p| (i, p)))
    {
        let dir = source.join(format!(
            "fmus/2.0/{interface}/{p}/railride/{version}/railride"
        ));
        for file in [
            "railride.fmu",
            "railride_in.csv",
            "railride_ref.csv",
            "railride_ref.opt",
            "ReadMe.txt",
        ] {
            assert!(dir.join(file).is_file(), "{} lacks {file}", dir.display());
        }
        assert_eq!(
            std::fs::read(dir.join("railride.fmu")).unwrap(),
            std::fs::read(fmu_path()).unwrap(),
            "{interface} {p}: the FMU is the packaged one"
        );
        if *interface == "me" {
            let readme = std::fs::read_to_string(dir.join("ReadMe.txt")).unwrap();
            let promise = format!("to within {ME_TOLERANCE:e} of the output's peak");
            assert!(
                readme.replace('\n', " ").contains(&promise),
                "{p}: the me ReadMe states `{promise}`:\n{readme}"
            );
        }
    }
    let vendor = scratch("cross-check").join("vendor");
    copy_dir(&source.join("fmus"), &vendor.join("fmus"));
    let out = Command::new(python())
        .arg(hosts_dir().join("tests/python/cross_check.py"))
        .arg(&vendor)
        .output()
        .expect("RAILRIDE_PYTHON runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    println!("{stdout}");
    assert!(
        out.status.success(),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("0 problems found"), "{stdout}");
    assert!(
        stdout.contains(&format!(
            "Validated {} FMUs and 2 results",
            2 * platforms.len()
        )),
        "{stdout}"
    );
    for interface in ["cs", "me"] {
        let passed = vendor.join(format!(
            "results/2.0/{interface}/linux64/FMPy/0.3.32/railride/{version}/railride/passed"
        ));
        assert!(passed.is_file(), "{}", passed.display());
    }
    // fmpy holds the inputs of railride_in.csv as the reference's simulator did: the
    // same numbers but for rounding (the outputs are written with 17 digits)
    let cs = figure(&stdout, "compared cs ");
    assert!(
        cs < 1e-9,
        "fmpy's co-simulation against the cs reference: {cs:e}"
    );
    // CVode meets the exact solution for interpolated inputs to its tolerance, comes
    // closer at a tighter one, and the held-input solution is not the one it meets
    let me = figure(&stdout, "compared me ");
    let tighter = figure(&stdout, "tighter me ");
    let held = figure(&stdout, "held me ");
    assert!(
        me < ME_TOLERANCE,
        "fmpy's model exchange against the me reference: {me:e}"
    );
    assert!(
        tighter < ME_TIGHTER_TOLERANCE && tighter < me / 10.0,
        "at a hundredth of RelTol against the me reference: {tighter:e} (at RelTol {me:e})"
    );
    assert!(
        held > HELD_MIN_DIFFERENCE,
        "fmpy's model exchange against the cs reference: {held:e}"
    );
    let _ = std::fs::remove_dir_all(vendor.parent().unwrap());
}
