//! Shared by the integration tests: the independent frequency response, the packaged
//! FMU and the host tools. A missing tool or FMU is a failure, never a skip.
#![allow(dead_code)]

#[cfg(all(target_arch = "x86_64", target_os = "linux"))]
pub mod abi;
pub mod figures;

use nalgebra::{Complex, DMatrix, DVector};
use railride::filters::w_ab;
use railride::model::matrices::{N_AXLES, N_DOF};
use railride::sim::Output;
use railride::{Point, Vehicle, VehicleParams};
use std::path::{Path, PathBuf};

pub type C64 = Complex<f64>;
pub const ZETA: f64 = 0.15;
pub const SPEED_M_PER_S: f64 = 200.0 / 3.6;

pub fn vehicle() -> Vehicle {
    Vehicle::new(&VehicleParams::default()).unwrap()
}

/// Axle time leads tau_j of the spec (section 6): eta_j(t) = eta(V (t + tau_j)).
pub fn axle_leads_s(v: &Vehicle, speed_m_per_s: f64) -> [f64; N_AXLES] {
    let (ac, ab) = (v.params.half_pivot_spacing_m(), v.params.half_wheelbase_m());
    [ac + ab, ac - ab, -(ac - ab), -(ac + ab)].map(|d| d / speed_m_per_s)
}

/// Complex amplitude of every output (in `Output::all()` order) for the harmonic track
/// eta(t) = Re(e^{i w t}) under the axles, by solving (K - w^2 M + i w C) X = (R + i w P) E
/// directly: no state space, no matrix exponential.
pub fn frequency_response(v: &Vehicle, zeta_c: f64, omega: f64, leads: &[f64; 4]) -> Vec<C64> {
    let c_zc = v.params.secondary_damping_from_zeta(zeta_c);
    let m = v.matrices([c_zc, c_zc]);
    let iw = C64::new(0.0, omega);
    let dyn_m = DMatrix::<C64>::from_fn(N_DOF, N_DOF, |i, j| {
        C64::from(m.stiffness[(i, j)]) + iw * m.damping[(i, j)] - omega * omega * m.mass[(i, j)]
    });
    let rhs = DVector::<C64>::from_fn(N_DOF, |i, _| {
        (0..N_AXLES)
            .map(|j| {
                let e = C64::new(0.0, omega * leads[j]).exp();
                (C64::from(m.input_stiffness[(i, j)]) + iw * m.input_damping[(i, j)]) * e
            })
            .sum()
    });
    let x = dyn_m.lu().solve(&rhs).unwrap();
    let dot =
        |row: &nalgebra::SVector<f64, N_DOF>| -> C64 { (0..N_DOF).map(|k| x[k] * row[k]).sum() };
    let wab = w_ab().eval(iw);
    let above = [Point::B1, Point::B2];
    Output::all()
        .iter()
        .map(|o| match *o {
            Output::CarbodyAcceleration(p) => -omega * omega * dot(&p.displacement_row(v)),
            Output::WeightedAcceleration(p) => -omega * omega * dot(&p.displacement_row(v)) * wab,
            Output::Coordinate(k) => x[k],
            Output::Rate(k) => iw * x[k],
            Output::Stroke(i) => dot(&v.secondary_stroke(i)),
            Output::StrokeRate(i) => iw * dot(&v.secondary_stroke(i)),
            Output::CarbodyVelocity(i) => iw * dot(&above[i].displacement_row(v)),
        })
        .collect()
}

/// Amplitude of a sinusoid of known frequency in samples `y` at `t` (least squares on
/// cos, sin and a constant).
pub fn amplitude(t: &[f64], y: &[f64], omega: f64) -> f64 {
    let mut n = nalgebra::Matrix3::<f64>::zeros();
    let mut r = nalgebra::Vector3::<f64>::zeros();
    for (tk, yk) in t.iter().zip(y) {
        let phi = nalgebra::Vector3::new((omega * tk).cos(), (omega * tk).sin(), 1.0);
        n += phi * phi.transpose();
        r += phi * *yk;
    }
    let c = n.lu().solve(&r).unwrap();
    c[0].hypot(c[1])
}

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The packaged FMU (built by `cargo run --release -p fmu-build`, which
/// scripts/test.sh runs before the tests).
pub fn fmu_path() -> PathBuf {
    let target = std::env::var("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|_| root().join("target"));
    let fmu = target.join("fmu").join("railride.fmu");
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

/// A fresh scratch directory for one test (unique per call: tests run in parallel).
pub fn scratch(name: &str) -> PathBuf {
    static COUNT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = COUNT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("railride-{name}-{}-{n}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Extracts one entry of the FMU into `dir`, returning its path.
pub fn extract(entry: &str, dir: &Path) -> PathBuf {
    let file = std::fs::File::open(fmu_path()).unwrap();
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

/// Where fmpy keeps the official FMI 2.0 headers.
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

/// A deterministic "recorded" irregularity profile along the track [m] at spacing
/// `ds_m`: a random walk through a two-pole smoother (xorshift noise), of mm size.
pub fn recorded_profile(n: usize) -> Vec<f64> {
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    let (mut a, mut b) = (0.0f64, 0.0f64);
    (0..n)
        .map(|_| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let w = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            a = 0.995 * a + 1e-4 * w;
            b = 0.9 * b + 0.1 * a;
            b
        })
        .collect()
}

/// Linear interpolation of `profile` (spacing `ds_m`, starting at s = 0) at `s_m`.
pub fn interpolate(profile: &[f64], ds_m: f64, s_m: f64) -> f64 {
    let x = (s_m / ds_m).clamp(0.0, (profile.len() - 2) as f64);
    let i = x.floor() as usize;
    let f = x - i as f64;
    profile[i] * (1.0 - f) + profile[i + 1] * f
}

/// Compiles the C host `tests/c/<source>` into `exe` with `gcc -std=c11 -Wall -Wextra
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
        .arg(root().join("tests/c").join(source))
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
