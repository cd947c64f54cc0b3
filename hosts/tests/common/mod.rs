//! Shared by the host tests (the hosts tier): the packaged FMU, the `railride` command,
//! the Python with fmpy, the C compiler and valgrind, on top of the fast tier's helpers
//! (`tests/common`: the independent frequency response, the README's figures, scratch
//! directories). A missing tool or FMU is a failure, never a skip.
#![allow(dead_code)]

#[path = "../../../tests/common/mod.rs"]
mod fast;
pub use fast::*;

use std::path::{Path, PathBuf};

/// This package's directory, `hosts/` (its C and Python hosts are under `tests/`).
pub fn hosts_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The packaged FMI 2.0 FMU (built by `cargo run --release -p fmu-build`, which
/// scripts/test.sh runs before the tests).
pub fn fmu_path() -> PathBuf {
    fmu_file("railride.fmu")
}

/// The packaged FMI 3.0 FMU.
pub fn fmu3_path() -> PathBuf {
    fmu_file("railride-fmi3.fmu")
}

/// A packaged FMU of target/fmu, checked to be newer than the sources.
pub fn fmu_file(name: &str) -> PathBuf {
    let target = std::env::var("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|_| root().join("target"));
    let fmu = target.join("fmu").join(name);
    assert!(
        fmu.is_file(),
        "{} is missing: run `cargo run --release -p fmu-build` first (scripts/test.sh does)",
        fmu.display()
    );
    let built = std::fs::metadata(&fmu).unwrap().modified().unwrap();
    if let Some(newer) = newest_source(&root().join("src")).filter(|(t, _)| *t > built) {
        panic!(
            "{} is older than {}: run `cargo run --release -p fmu-build` (scripts/test.sh does)",
            fmu.display(),
            newer.1.display()
        );
    }
    fmu
}

/// The most recently modified file under `dir`.
fn newest_source(dir: &Path) -> Option<(std::time::SystemTime, PathBuf)> {
    let mut newest: Option<(std::time::SystemTime, PathBuf)> = None;
    for entry in std::fs::read_dir(dir).ok()?.flatten() {
        let path = entry.path();
        let candidate = if path.is_dir() {
            newest_source(&path)
        } else {
            entry.metadata().ok()?.modified().ok().map(|t| (t, path))
        };
        if let Some(c) = candidate
            && newest.as_ref().is_none_or(|n| c.0 > n.0)
        {
            newest = Some(c);
        }
    }
    newest
}

/// The `railride` command of this build, `target/<profile>/railride`. Only the railride
/// package's own tests get `CARGO_BIN_EXE_railride`; cargo builds the command for them,
/// so `cargo test --workspace` (scripts/test.sh) has it. Run on its own, this tier needs
/// `cargo build [--release] --bin railride` first.
pub fn railride_bin() -> PathBuf {
    let exe = std::env::current_exe().expect("the test knows its executable");
    // target/<profile>/deps/<test>-<hash>
    let bin = exe
        .parent()
        .and_then(Path::parent)
        .expect("the test runs from target/<profile>/deps")
        .join("railride");
    assert!(
        bin.is_file(),
        "{} is missing: run `cargo build --bin railride` with this profile first \
         (scripts/test.sh builds it with the fast tier)",
        bin.display()
    );
    let built = std::fs::metadata(&bin).unwrap().modified().unwrap();
    if let Some(newer) = newest_source(&root().join("src")).filter(|(t, _)| *t > built) {
        panic!(
            "{} is older than {}: run `cargo build --bin railride` with this profile",
            bin.display(),
            newer.1.display()
        );
    }
    bin
}

/// Extracts one entry of the FMI 2.0 FMU into `dir`, returning its path.
pub fn extract(entry: &str, dir: &Path) -> PathBuf {
    extract_from(&fmu_path(), entry, dir)
}

/// Extracts one entry of `fmu` into `dir`, returning its path.
pub fn extract_from(fmu: &Path, entry: &str, dir: &Path) -> PathBuf {
    let file = std::fs::File::open(fmu).unwrap();
    let mut zip = zip::ZipArchive::new(file).unwrap();
    let mut e = zip.by_name(entry).unwrap();
    let out = dir.join(Path::new(entry).file_name().unwrap());
    let mut f = std::fs::File::create(&out).unwrap();
    std::io::copy(&mut e, &mut f).unwrap();
    out
}

/// The Python with fmpy (scripts/test.sh exports RAILRIDE_PYTHON).
pub fn python() -> String {
    std::env::var("RAILRIDE_PYTHON").expect(
        "RAILRIDE_PYTHON is not set: run the tests with scripts/test.sh, which installs fmpy \
         into .venv and exports it",
    )
}

/// Where fmpy keeps the official FMI 2.0 and 3.0 headers (`c-code/`) and schemas.
pub fn fmpy_dir() -> PathBuf {
    let out = std::process::Command::new(python())
        .args(["-c", "import fmpy,os;print(os.path.dirname(fmpy.__file__))"])
        .output()
        .expect("RAILRIDE_PYTHON runs");
    assert!(
        out.status.success(),
        "fmpy is not importable: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    PathBuf::from(String::from_utf8(out.stdout).unwrap().trim())
}

/// Compiles the C host `hosts/tests/c/<source>` into `exe` with `gcc -std=c11 -Wall -Wextra
/// -Werror -pedantic` against fmpy's official FMI 2.0 headers and include/railride.h.
pub fn compile_c_host(source: &str, exe: &Path) {
    let headers = fmpy_dir().join("c-code");
    assert!(
        headers.join("fmi2Functions.h").is_file(),
        "fmpy ships no FMI 2.0 headers"
    );
    let gcc = std::process::Command::new("gcc")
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
        .arg(hosts_dir().join("tests/c").join(source))
        .arg("-o")
        .arg(exe)
        .args(["-ldl", "-lm"])
        .output()
        .expect("gcc is installed");
    assert!(
        gcc.status.success(),
        "gcc: {}",
        String::from_utf8_lossy(&gcc.stderr)
    );
}

/// Runs `exe` with `args` under valgrind memcheck and checks that it succeeded, that the
/// host's own closing line says `, 0 failed`, that valgrind saw 0 errors and that nothing
/// was definitely, indirectly or possibly lost. Returns (stdout, stderr).
pub fn run_under_valgrind(exe: &Path, args: &[String]) -> (String, String) {
    let out = std::process::Command::new("valgrind")
        .args([
            "--error-exitcode=1",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite,indirect,possible",
            "--show-leak-kinds=definite,indirect,possible",
        ])
        .arg(exe)
        .args(args)
        .output()
        .expect("valgrind is installed");
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    );
    assert!(
        out.status.success(),
        "{} failed:\n{stdout}\n{stderr}",
        exe.display()
    );
    assert!(stdout.contains(", 0 failed"), "{stdout}");
    assert!(stderr.contains("ERROR SUMMARY: 0 errors"), "{stderr}");
    for kind in ["definitely lost", "indirectly lost", "possibly lost"] {
        assert!(
            stderr.contains(&format!("{kind}: 0 bytes")) || !stderr.contains(kind),
            "{kind}:\n{stderr}"
        );
    }
    (stdout, stderr)
}
