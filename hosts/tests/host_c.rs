//! The C hosts (hosts/tests/c/host.c for FMI 2.0, hosts/tests/c/host3.c for FMI 3.0):
//! compiled with `gcc -std=c11 -Wall -Wextra -Werror -pedantic` against fmpy's official
//! FMI 2.0 and 3.0 headers and the generated include/railride.h and
//! include/railride_fmi3.h, run on the library of each packaged FMU under valgrind: no
//! errors, nothing lost. Also `nm -D`: the library exports exactly the 44 FMI 2.0
//! functions and the 75 FMI 3.0 functions, and both FMUs carry the same binary. The same
//! hosts on the other platforms: host_platforms.rs.

mod common;

use common::*;
use std::process::Command;

#[test]
fn c_host_under_valgrind_has_no_errors_and_no_leaks() {
    let dir = scratch("c-host");
    let lib = extract("binaries/linux64/railride.so", &dir);
    let exe = dir.join("host");
    compile_c_host("host.c", &exe);

    let args = c_host_args(&lib.display().to_string());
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
fn fmi3_c_host_under_valgrind_has_no_errors_and_no_leaks() {
    let dir = scratch("c-host3");
    let lib = extract_from(&fmu3_path(), "binaries/x86_64-linux/railride.so", &dir);
    let exe = dir.join("host3");
    compile_c_host("host3.c", &exe);
    let args = c_host3_args(&lib.display().to_string());
    let (stdout, stderr) = run_under_valgrind(&exe, &args);
    assert!(
        stdout
            .lines()
            .last()
            .is_some_and(|l| l.starts_with("host3: ")),
        "{stdout}"
    );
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
fn both_fmus_carry_the_same_binary() {
    let dir = scratch("same-binary");
    let two = std::fs::read(extract("binaries/linux64/railride.so", &dir)).unwrap();
    let three = std::fs::read(extract_from(
        &fmu3_path(),
        "binaries/x86_64-linux/railride.so",
        &dir,
    ))
    .unwrap();
    assert!(two == three, "the FMUs carry different libraries");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_library_exports_exactly_the_fmi2_and_the_fmi3_functions() {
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
    let expected = fmi_exports_sorted();
    assert_eq!(exported, expected);
    // the lists fmu-build checks every platform's library against are the headers' too
    let mut listed: Vec<String> = fmu_build::FMI2_FUNCTIONS
        .iter()
        .chain(fmu_build::fmi3::FUNCTIONS.iter())
        .map(|s| s.to_string())
        .collect();
    listed.sort();
    assert_eq!(
        listed, expected,
        "fmu-build's FMI2_FUNCTIONS / fmi3::FUNCTIONS"
    );
    let text = String::from_utf8_lossy(&out.stdout);
    for f in expected.iter() {
        assert!(
            text.lines().any(|l| l.ends_with(&format!(" T {f}"))),
            "{f} is not a text symbol"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
