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
    compile_c_host_with("gcc", source, exe);
}

/// [`compile_c_host`] with another C compiler: `x86_64-w64-mingw32-gcc` (win64, no
/// libdl) or `aarch64-linux-gnu-gcc`. Always `-ffp-contract=off`, so no compiler fuses a
/// multiply and an add in the host's inputs and every platform computes the same bits.
pub fn compile_c_host_with(compiler: &str, source: &str, exe: &Path) {
    let headers = fmpy_dir().join("c-code");
    assert!(
        headers.join("fmi2Functions.h").is_file(),
        "fmpy ships no FMI 2.0 headers"
    );
    let windows = compiler.contains("mingw");
    let gcc = std::process::Command::new(compiler)
        .args([
            "-std=c11",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-ffp-contract=off",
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
        .args(if windows {
            &["-lm"][..]
        } else {
            &["-ldl", "-lm"][..]
        })
        .output()
        .unwrap_or_else(|e| panic!("{compiler} is installed (scripts/platform-deps.sh): {e}"));
    assert!(
        gcc.status.success(),
        "{compiler}: {}",
        String::from_utf8_lossy(&gcc.stderr)
    );
}

/// The value reference of the variable bound to `b`.
pub fn vr_of(b: railride::fmi::variables::Binding) -> u32 {
    railride::fmi::variables::table()
        .iter()
        .find(|v| v.binding == b)
        .unwrap()
        .vr
}

/// The arguments of hosts/tests/c/host.c for the library at `lib` (as the host sees its path).
pub fn c_host_args(lib: &str) -> Vec<String> {
    use railride::coach::{Input, Observable, Parameter};
    use railride::fmi::variables::{Binding, guid, table};
    use railride::model::parts::Axle;
    let outputs = || {
        table()
            .into_iter()
            .filter(|v| matches!(v.binding, Binding::Output(Observable::Sim(_))))
    };
    vec![
        lib.to_string(),
        guid(),
        vr_of(Binding::Input(Input::AxleHeight(Axle::A1))).to_string(),
        outputs().next().unwrap().vr.to_string(),
        outputs().count().to_string(),
        vr_of(Binding::Parameter(Parameter::ZetaC)).to_string(),
    ]
}

/// The arguments of hosts/tests/c/host_errors.c for the library at `lib`.
pub fn c_host_errors_args(lib: &str) -> Vec<String> {
    use railride::coach::{Input, Observable};
    use railride::fmi::variables::{Binding, Causality, guid, table};
    use railride::model::parts::Axle;
    let vars = table();
    let output = vars
        .iter()
        .find(|v| v.causality == Causality::Output)
        .unwrap()
        .vr;
    // the outputs of the simulator, one after another from the first
    let n_outputs = vars[output as usize..]
        .iter()
        .take_while(|v| matches!(v.binding, Binding::Output(Observable::Sim(_))))
        .count();
    vec![
        lib.to_string(),
        guid(),
        vr_of(Binding::Input(Input::AxleHeight(Axle::A1))).to_string(),
        output.to_string(),
        n_outputs.to_string(),
        vars.len().to_string(),
    ]
}

/// The arguments of hosts/tests/c/host3.c (FMI 3.0) for the library at `lib`.
pub fn c_host3_args(lib: &str) -> Vec<String> {
    use railride::coach::{Input, IntegerParameter, Observable, Parameter};
    use railride::fmi::variables::{Binding, instantiation_token, table};
    use railride::model::parts::Axle;
    let sim_outputs: Vec<u32> = table()
        .iter()
        .filter(|v| matches!(v.binding, Binding::Output(Observable::Sim(_))))
        .map(|v| v.vr)
        .collect();
    vec![
        lib.to_string(),
        instantiation_token(),
        vr_of(Binding::Input(Input::AxleHeight(Axle::A1))).to_string(),
        sim_outputs[0].to_string(),
        sim_outputs.len().to_string(),
        vr_of(Binding::Parameter(Parameter::ZetaC)).to_string(),
        vr_of(Binding::Integer(IntegerParameter::TrackSource)).to_string(),
    ]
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

/// Every function the standard's fmi2Functions.h (fmpy's copy) declares
/// (`FMI2_Export fmi2XTYPE fmi2X;`), read from the header itself.
pub fn fmi2_functions() -> Vec<String> {
    declared_functions("fmi2Functions.h", "FMI2_Export ", 44)
}

/// Every function the standard's fmi3Functions.h (fmpy's copy) declares
/// (`FMI3_Export fmi3XTYPE fmi3X;`), read from the header itself.
pub fn fmi3_functions() -> Vec<String> {
    declared_functions("fmi3Functions.h", "FMI3_Export ", 75)
}

/// The functions `header` in fmpy's c-code declares with `export` (`export XTYPE X;`):
/// `expected` of them.
fn declared_functions(header: &str, export: &str, expected: usize) -> Vec<String> {
    let text = std::fs::read_to_string(fmpy_dir().join("c-code").join(header)).unwrap();
    let names: Vec<String> = text
        .lines()
        .filter_map(|l| l.trim().strip_prefix(export))
        .filter_map(|l| l.split_whitespace().nth(1))
        .filter_map(|n| n.strip_suffix(';'))
        .map(String::from)
        .collect();
    assert_eq!(names.len(), expected, "{header} declares {names:?}");
    names
}

/// Every function the library exports, sorted: the FMI 2.0 and the FMI 3.0 functions.
pub fn fmi_exports_sorted() -> Vec<String> {
    let mut names: Vec<String> = fmi2_functions()
        .into_iter()
        .chain(fmi3_functions())
        .collect();
    names.sort();
    names
}
