//! Every platform of the FMUs (issue 12), after `scripts/fmu-all-platforms.sh`:
//!
//! - railride.fmu carries exactly binaries/linux64/railride.so and
//!   binaries/win64/railride.dll (FMI 2.0 has no aarch64 folder); railride-fmi3.fmu
//!   exactly binaries/x86_64-linux/railride.so, binaries/x86_64-windows/railride.dll and
//!   binaries/aarch64-linux/railride.so, the same bytes as the FMI 2.0 FMU's for the same
//!   platform; each has the build record documentation/build-info.txt naming each
//!   platform's toolchain;
//! - the win64 DLL exports exactly the FMI 2.0 and FMI 3.0 functions and imports only DLLs
//!   of Windows (no MinGW runtime), and carries no link time; the aarch64 library exports
//!   exactly the same functions and needs only the C library, libm, libgcc_s and the loader;
//! - the C hosts (hosts/tests/c/host.c, host_errors.c for FMI 2.0, host3.c for FMI 3.0),
//!   compiled for each platform with `-ffp-contract=off`, pass natively, under wine
//!   (scripts/wine-run.sh, with the test-only ProcessPrng shim) and under qemu-aarch64,
//!   and print bit-identical outputs and serialized states on all three.
//!
//! valgrind runs natively only (host_c.rs, host_c_errors.rs).

mod common;

use common::*;
use std::path::{Path, PathBuf};
use std::process::Command;

fn fmu_entries(fmu: &Path) -> Vec<String> {
    let file = std::fs::File::open(fmu).unwrap();
    let zip = zip::ZipArchive::new(file).unwrap();
    let mut names: Vec<String> = zip.file_names().map(|n| n.unwrap().into_owned()).collect();
    names.sort();
    names
}

fn stdout_of(program: &str, args: &[&str], file: &Path) -> String {
    let out = Command::new(program)
        .args(args)
        .arg(file)
        .output()
        .unwrap_or_else(|e| panic!("{program} is installed (scripts/platform-deps.sh): {e}"));
    assert!(
        out.status.success(),
        "{program}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn the_fmi2_fmu_has_linux64_and_win64_and_a_build_record_for_each() {
    let names = fmu_entries(&fmu_path());
    let binaries: Vec<&String> = names
        .iter()
        .filter(|n| n.starts_with("binaries/"))
        .collect();
    assert_eq!(
        binaries,
        [
            "binaries/linux64/railride.so",
            "binaries/win64/railride.dll"
        ],
        "run scripts/fmu-all-platforms.sh (a plain fmu-build packages linux64 only)"
    );
    let dir = scratch("build-info");
    let info = std::fs::read_to_string(extract("documentation/build-info.txt", &dir)).unwrap();
    check_build_record(&info, &["x86_64-linux", "x86_64-windows"]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_fmi3_fmu_has_all_three_platforms_with_the_fmi2_fmus_bytes_and_records() {
    let names = fmu_entries(&fmu3_path());
    let binaries: Vec<&String> = names
        .iter()
        .filter(|n| n.starts_with("binaries/"))
        .collect();
    assert_eq!(
        binaries,
        [
            "binaries/aarch64-linux/railride.so",
            "binaries/x86_64-linux/railride.so",
            "binaries/x86_64-windows/railride.dll"
        ],
        "run scripts/fmu-all-platforms.sh (a plain fmu-build packages x86_64-linux only)"
    );
    let dir = scratch("build-info3");
    for sub in ["2", "3"] {
        std::fs::create_dir_all(dir.join(sub)).unwrap();
    }
    for (two, three) in [
        (
            "binaries/linux64/railride.so",
            "binaries/x86_64-linux/railride.so",
        ),
        (
            "binaries/win64/railride.dll",
            "binaries/x86_64-windows/railride.dll",
        ),
    ] {
        let a = std::fs::read(extract(two, &dir.join("2"))).unwrap();
        let b = std::fs::read(extract_from(&fmu3_path(), three, &dir.join("3"))).unwrap();
        assert!(a == b, "{two} and {three} differ");
    }
    let info = std::fs::read_to_string(extract_from(
        &fmu3_path(),
        "documentation/build-info.txt",
        &dir,
    ))
    .unwrap();
    check_build_record(&info, &["x86_64-linux", "x86_64-windows", "aarch64-linux"]);
    assert!(info.contains("libstd-rust-web-dev:arm64 1."), "{info}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A build record has a section for each of `platforms` naming its toolchain, and only
/// those.
fn check_build_record(info: &str, platforms: &[&str]) {
    let sections = info.matches("\n[").count() + usize::from(info.starts_with('['));
    assert_eq!(sections, platforms.len(), "{info}");
    for platform in platforms {
        let (target, linker) = match *platform {
            "x86_64-linux" => ("x86_64-unknown-linux-gnu", "cc"),
            "x86_64-windows" => ("x86_64-pc-windows-gnu", "x86_64-w64-mingw32-gcc"),
            _ => ("aarch64-unknown-linux-gnu", "aarch64-linux-gnu-gcc"),
        };
        let section = info
            .split("\n[")
            .find(|s| {
                s.trim_start_matches('[')
                    .starts_with(&format!("{platform}]"))
            })
            .unwrap_or_else(|| panic!("no [{platform}] in build-info.txt:\n{info}"));
        for key in [
            "rustc: rustc 1.",
            "cargo: cargo 1.",
            "rustflags:",
            "packages:",
            "sha256: ",
        ] {
            assert!(
                section.contains(key),
                "[{platform}] lacks {key}:\n{section}"
            );
        }
        assert!(section.contains(&format!("target: {target}")), "{section}");
        assert!(
            section.contains(&format!("linker: {linker}: ")),
            "{section}"
        );
    }
    assert!(info.contains("--no-insert-timestamp") && info.contains("rust-web-src 1."));
}

#[test]
fn the_win64_dll_exports_exactly_the_fmi_functions_and_imports_only_windows() {
    let dir = scratch("win64-dll");
    let dll = extract("binaries/win64/railride.dll", &dir);
    let text = stdout_of("x86_64-w64-mingw32-objdump", &["-p"], &dll);
    let mut exports = Vec::new();
    let mut imports = Vec::new();
    let mut in_names = false;
    for line in text.lines().map(str::trim) {
        if line.starts_with("[Ordinal/Name Pointer] Table") {
            in_names = true;
        } else if in_names {
            match line.strip_prefix('[').and_then(|r| r.split_once(']')) {
                Some((_, name)) => exports.push(name.trim().to_string()),
                None => in_names = false,
            }
        }
        if let Some(d) = line.strip_prefix("DLL Name:") {
            imports.push(d.trim().to_ascii_lowercase());
        }
    }
    exports.sort();
    assert_eq!(exports, fmi_exports_sorted());
    // Windows' own DLLs (api-ms-win-* are its API sets); never MinGW's runtime
    let windows = [
        "kernel32.dll",
        "ntdll.dll",
        "msvcrt.dll",
        "bcryptprimitives.dll",
        "userenv.dll",
        "ws2_32.dll",
    ];
    assert!(!imports.is_empty());
    for dll in &imports {
        assert!(
            windows.contains(&dll.as_str()) || dll.starts_with("api-ms-win-"),
            "imports {dll}: {imports:?}"
        );
    }
    // reproducible: no link time in the COFF header (ld --no-insert-timestamp)
    let stamp = text
        .lines()
        .find(|l| l.starts_with("Time/Date"))
        .expect("objdump prints the time stamp");
    assert!(stamp.contains("1970"), "{stamp}");
    println!("win64 imports: {}", imports.join(", "));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_aarch64_library_exports_exactly_the_fmi_functions() {
    let dir = scratch("aarch64-lib");
    let lib = extract_from(&fmu3_path(), "binaries/aarch64-linux/railride.so", &dir);
    let text = stdout_of("aarch64-linux-gnu-nm", &["-D", "--defined-only"], &lib);
    let mut exports: Vec<String> = text
        .lines()
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            assert_eq!(f.get(1), Some(&"T"), "not a text symbol: {l}");
            f[2].to_string()
        })
        .collect();
    exports.sort();
    assert_eq!(exports, fmi_exports_sorted());
    let header = stdout_of("aarch64-linux-gnu-objdump", &["-p"], &lib);
    let needed: Vec<&str> = header
        .lines()
        .filter_map(|l| l.trim().strip_prefix("NEEDED"))
        .map(str::trim)
        .collect();
    for n in &needed {
        assert!(
            [
                "libc.so.6",
                "libm.so.6",
                "libgcc_s.so.1",
                "ld-linux-aarch64.so.1"
            ]
            .contains(n),
            "needs {n}: {needed:?}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Which FMU a host loads its library from.
#[derive(Clone, Copy, Debug)]
enum Fmi {
    Two,
    Three,
}

/// How a host of each platform runs here.
#[derive(Clone, Copy, Debug)]
enum Platform {
    Linux64,
    Win64,
    Aarch64,
}

impl Platform {
    fn compiler(self) -> &'static str {
        match self {
            Platform::Linux64 => "gcc",
            Platform::Win64 => "x86_64-w64-mingw32-gcc",
            Platform::Aarch64 => "aarch64-linux-gnu-gcc",
        }
    }

    /// The platform's library from the FMU of `fmi` (FMI 2.0 has no aarch64 folder: its
    /// hosts load the same library from the FMI 3.0 FMU).
    fn library(self, fmi: Fmi, dir: &Path) -> PathBuf {
        match (self, fmi) {
            (Platform::Linux64, Fmi::Two) => extract("binaries/linux64/railride.so", dir),
            (Platform::Win64, Fmi::Two) => extract("binaries/win64/railride.dll", dir),
            (Platform::Linux64, Fmi::Three) => {
                extract_from(&fmu3_path(), "binaries/x86_64-linux/railride.so", dir)
            }
            (Platform::Win64, Fmi::Three) => {
                extract_from(&fmu3_path(), "binaries/x86_64-windows/railride.dll", dir)
            }
            (Platform::Aarch64, _) => {
                extract_from(&fmu3_path(), "binaries/aarch64-linux/railride.so", dir)
            }
        }
    }

    /// Runs `exe` natively, under wine or under qemu; stdout with Windows' CRLF
    /// turned into LF.
    fn run(self, exe: &Path, args: &[String]) -> String {
        let mut cmd = match self {
            Platform::Linux64 => Command::new(exe),
            Platform::Win64 => {
                let mut c = Command::new(root().join("scripts/wine-run.sh"));
                c.arg(exe);
                c
            }
            Platform::Aarch64 => {
                let mut c = Command::new("qemu-aarch64");
                c.args(["-L", "/usr/aarch64-linux-gnu"]).arg(exe);
                c
            }
        };
        let out = cmd
            .args(args)
            .output()
            .unwrap_or_else(|e| panic!("{self:?} runner (scripts/platform-deps.sh): {e}"));
        let stdout = String::from_utf8_lossy(&out.stdout).replace("\r\n", "\n");
        assert!(
            out.status.success(),
            "{} on {self:?} failed ({}):\n{stdout}\n{}",
            exe.display(),
            out.status,
            String::from_utf8_lossy(&out.stderr)
        );
        stdout
    }
}

/// Compiles `source` for every platform, runs it there and returns each stdout.
fn run_everywhere(
    source: &str,
    fmi: Fmi,
    args_for: fn(&str) -> Vec<String>,
) -> Vec<(Platform, String)> {
    let dir = scratch(source.trim_end_matches(".c"));
    let results = [Platform::Linux64, Platform::Win64, Platform::Aarch64]
        .into_iter()
        .map(|p| {
            let sub = dir.join(format!("{p:?}"));
            std::fs::create_dir_all(&sub).unwrap();
            let lib = p.library(fmi, &sub);
            let exe = sub.join(match p {
                Platform::Win64 => "host.exe",
                _ => "host",
            });
            compile_c_host_with(p.compiler(), source, &exe);
            // wine sees the Unix root as drive Z:
            let path = match p {
                Platform::Win64 => format!("Z:{}", lib.display()).replace('/', "\\"),
                _ => lib.display().to_string(),
            };
            (p, p.run(&exe, &args_for(&path)))
        })
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    results
}

fn check_identical(results: &[(Platform, String)], digest_lines: usize) {
    let (_, native) = &results[0];
    println!("linux64:\n{native}");
    assert!(native.contains(", 0 failed"), "{native}");
    assert!(
        native.lines().filter(|l| l.contains(": ")).count() >= digest_lines,
        "{native}"
    );
    for (p, out) in &results[1..] {
        assert_eq!(out, native, "{p:?} differs from linux64");
    }
}

#[test]
fn c_host_outputs_are_bit_identical_on_linux64_win64_and_aarch64() {
    let results = run_everywhere("host.c", Fmi::Two, c_host_args);
    check_identical(&results, 5);
}

#[test]
fn c_error_paths_pass_with_identical_outputs_on_linux64_win64_and_aarch64() {
    let results = run_everywhere("host_errors.c", Fmi::Two, c_host_errors_args);
    check_identical(&results, 2);
}

#[test]
fn fmi3_c_host_outputs_are_bit_identical_on_x86_64_linux_windows_and_aarch64() {
    let results = run_everywhere("host3.c", Fmi::Three, c_host3_args);
    check_identical(&results, 6);
}
