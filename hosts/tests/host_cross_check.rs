//! The FMI cross-check layout that fmu-build writes into target/fmu/cross-check/: one
//! folder per FMI 2.0 platform of the FMU (linux64, and win64 after
//! scripts/fmu-all-platforms.sh) with the FMU, the inputs, the reference from the
//! library's simulator (no FMI) and the experiment's options.
//! hosts/tests/python/cross_check.py simulates the linux64 FMU with fmpy as a
//! cross-check importer, writes the result folder, and runs fmpy's validator of vendor
//! repositories over all of it: no problem, and fmpy's result equals the reference to
//! rounding. Co-Simulation only: the `me` folders of the FMU's Model Exchange interface
//! are not written yet.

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
    for p in &platforms {
        let dir = source.join(format!("fmus/2.0/cs/{p}/railride/{version}/railride"));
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
            "{p}: the FMU is the packaged one"
        );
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
        stdout.contains(&format!("Validated {} FMUs and 1 results", platforms.len())),
        "{stdout}"
    );
    let passed = vendor.join(format!(
        "results/2.0/cs/linux64/FMPy/0.3.32/railride/{version}/railride/passed"
    ));
    assert!(passed.is_file(), "{}", passed.display());
    // fmpy holds the inputs of railride_in.csv as the reference's simulator did: the
    // same numbers but for rounding (the outputs are written with 17 digits)
    let worst: f64 = stdout
        .lines()
        .find_map(|l| l.strip_prefix("compared "))
        .and_then(|l| l.split_whitespace().last())
        .and_then(|w| w.parse().ok())
        .expect("a compared line");
    assert!(worst < 1e-9, "fmpy against the reference: {worst:e}");
    let _ = std::fs::remove_dir_all(vendor.parent().unwrap());
}
