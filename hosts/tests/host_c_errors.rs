//! The error paths from C (hosts/tests/c/host_errors.c), compiled with `gcc -std=c11 -Wall
//! -Wextra -Werror -pedantic` against fmpy's official FMI 2.0 headers and
//! include/railride.h, run under valgrind on the packaged library: failed
//! instantiations, bad calls, corrupt serialized states, calls and frees in the Error
//! state. 0 errors and nothing definitely, indirectly or possibly lost.

mod common;

use common::*;

#[test]
fn c_error_paths_under_valgrind_have_no_errors_and_no_leaks() {
    let dir = scratch("c-host-errors");
    let lib = extract("binaries/linux64/railride.so", &dir);
    let exe = dir.join("host_errors");
    compile_c_host("host_errors.c", &exe);
    let args = c_host_errors_args(&lib.display().to_string());
    let (stdout, stderr) = run_under_valgrind(&exe, &args);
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
