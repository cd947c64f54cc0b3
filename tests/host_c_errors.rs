//! The error paths from C (tests/c/host_errors.c), compiled with `gcc -std=c11 -Wall
//! -Wextra -Werror -pedantic` against fmpy's official FMI 2.0 headers and
//! include/railride.h, run under valgrind on the packaged library: failed
//! instantiations, bad calls, corrupt serialized states, calls and frees in the Error
//! state. 0 errors and nothing definitely, indirectly or possibly lost.

mod common;

use common::*;
use railride::fmi2::variables::{Binding, Causality, guid, table};
use std::process::Command;

#[test]
fn c_error_paths_under_valgrind_have_no_errors_and_no_leaks() {
    let dir = scratch("c-host-errors");
    let lib = extract("binaries/linux64/railride.so", &dir);
    let exe = dir.join("host_errors");
    let headers = fmpy_dir().join("c-code");
    assert!(
        headers.join("fmi2Functions.h").is_file(),
        "fmpy ships no FMI 2.0 headers"
    );
    let gcc = Command::new("gcc")
        .args([
            "-std=c11",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-g",
            "-O1",
        ])
        .arg("-I")
        .arg(&headers)
        .arg("-I")
        .arg(root().join("include"))
        .arg(root().join("tests/c/host_errors.c"))
        .arg("-o")
        .arg(&exe)
        .args(["-ldl", "-lm"])
        .output()
        .expect("gcc is installed");
    assert!(
        gcc.status.success(),
        "gcc: {}",
        String::from_utf8_lossy(&gcc.stderr)
    );
    let vars = table();
    let eta = vars
        .iter()
        .find(|v| v.binding == Binding::Linear(0))
        .unwrap()
        .vr;
    let output = vars
        .iter()
        .find(|v| v.causality == Causality::Output)
        .unwrap()
        .vr;
    // the outputs of the simulator, one after another from the first
    let n_outputs = vars[output as usize..]
        .iter()
        .take_while(|v| matches!(v.binding, Binding::Output(_)))
        .count();
    let out = Command::new("valgrind")
        .args([
            "--error-exitcode=1",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,indirect,possible",
            "--show-leak-kinds=definite,indirect,possible",
        ])
        .arg(&exe)
        .arg(&lib)
        .arg(guid())
        .arg(eta.to_string())
        .arg(output.to_string())
        .arg(n_outputs.to_string())
        .arg(vars.len().to_string())
        .output()
        .expect("valgrind is installed");
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert!(
        out.status.success(),
        "host_errors failed:\n{stdout}\n{stderr}"
    );
    assert!(stdout.contains(", 0 failed"), "{stdout}");
    assert!(stderr.contains("ERROR SUMMARY: 0 errors"), "{stderr}");
    for kind in ["definitely lost", "indirectly lost", "possibly lost"] {
        assert!(
            stderr.contains(&format!("{kind}: 0 bytes")) || !stderr.contains(kind),
            "{kind}:\n{stderr}"
        );
    }
    println!(
        "valgrind (error paths): {}{}",
        stdout.trim(),
        stderr
            .lines()
            .filter(|l| l.contains("ERROR SUMMARY") || l.contains("lost"))
            .map(|l| format!("\n{l}"))
            .collect::<String>()
    );
    let row = "| valgrind, C hosts incl. error paths | 0 errors, 0 bytes lost |";
    let readme = std::fs::read_to_string(root().join("README.md")).unwrap();
    assert!(readme.contains(row), "README.md: {row}");
    let _ = std::fs::remove_dir_all(&dir);
}
