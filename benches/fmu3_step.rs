//! FMI 3.0 against FMI 2.0 stepping through the C ABI, in the same run: the release
//! library (which exports both) is loaded once with libloading, as a host would, and one
//! instance of each FMI version is driven with plain function pointers, 1 ms steps,
//! logging off. Each round times 300,000 steps of `fmi3DoStep` + `fmi3GetFloat64` of the
//! 26 simulator outputs and 300,000 of `fmi2DoStep` + `fmi2GetReal` of the same outputs,
//! alternating, so that both see the same machine load; best of 7 rounds each.
//!
//! `cargo bench --bench fmu3_step` prints both figures and their ratio (target: FMI 3.0
//! within 10 % of FMI 2.0).

use std::ffi::{c_char, c_int, c_uint, c_void};
use std::time::Instant;

use railride::coach::Observable;
use railride::fmi::variables::{Binding, guid, instantiation_token, table};

type Component = *mut c_void;

#[repr(C)]
struct Callbacks {
    logger: *const c_void,
    allocate: *mut c_void,
    free: *mut c_void,
    step_finished: *mut c_void,
    env: *mut c_void,
}

unsafe extern "C" fn logger3(_: *mut c_void, _: c_int, _: *const c_char, _: *const c_char) {}

/// fmi2Instantiate needs a logger; it is never called (logging is off, no call fails),
/// so any function pointer serves.
unsafe extern "C" fn logger2() {}

struct Api {
    _lib: libloading::Library,
    instantiate2: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const Callbacks,
        c_int,
        c_int,
    ) -> Component,
    free2: unsafe extern "C" fn(Component),
    enter2: unsafe extern "C" fn(Component) -> c_int,
    exit2: unsafe extern "C" fn(Component) -> c_int,
    get_real: unsafe extern "C" fn(Component, *const c_uint, usize, *mut f64) -> c_int,
    do_step2: unsafe extern "C" fn(Component, f64, f64, c_int) -> c_int,
    #[allow(clippy::type_complexity)]
    instantiate3: unsafe extern "C" fn(
        *const c_char,
        *const c_char,
        *const c_char,
        bool,
        bool,
        bool,
        bool,
        *const u32,
        usize,
        *mut c_void,
        Option<unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char)>,
        *const c_void,
    ) -> Component,
    free3: unsafe extern "C" fn(Component),
    enter3: unsafe extern "C" fn(Component, bool, f64, f64, bool, f64) -> c_int,
    exit3: unsafe extern "C" fn(Component) -> c_int,
    get_float64: unsafe extern "C" fn(Component, *const u32, usize, *mut f64, usize) -> c_int,
    #[allow(clippy::type_complexity)]
    do_step3: unsafe extern "C" fn(
        Component,
        f64,
        f64,
        bool,
        *mut bool,
        *mut bool,
        *mut bool,
        *mut f64,
    ) -> c_int,
}

/// Builds (if needed) and loads the release library, as `benches/fmu_step.rs` does.
fn load() -> Api {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = std::process::Command::new(cargo)
        .current_dir(root)
        .args(["build", "--release", "--lib", "-p", "railride", "--quiet"])
        .status()
        .expect("cargo runs");
    assert!(status.success(), "cargo build --release --lib failed");
    let path = root.join("target/release/librailride.so");
    // SAFETY: railride's own release build; the symbol types are the FMI 2.0 and FMI
    // 3.0 signatures it exports.
    unsafe {
        let lib =
            libloading::Library::new(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        Api {
            instantiate2: *lib.get(b"fmi2Instantiate").unwrap(),
            free2: *lib.get(b"fmi2FreeInstance").unwrap(),
            enter2: *lib.get(b"fmi2EnterInitializationMode").unwrap(),
            exit2: *lib.get(b"fmi2ExitInitializationMode").unwrap(),
            get_real: *lib.get(b"fmi2GetReal").unwrap(),
            do_step2: *lib.get(b"fmi2DoStep").unwrap(),
            instantiate3: *lib.get(b"fmi3InstantiateCoSimulation").unwrap(),
            free3: *lib.get(b"fmi3FreeInstance").unwrap(),
            enter3: *lib.get(b"fmi3EnterInitializationMode").unwrap(),
            exit3: *lib.get(b"fmi3ExitInitializationMode").unwrap(),
            get_float64: *lib.get(b"fmi3GetFloat64").unwrap(),
            do_step3: *lib.get(b"fmi3DoStep").unwrap(),
            _lib: lib,
        }
    }
}

fn main() {
    let api = load();
    let outputs: Vec<u32> = table()
        .iter()
        .filter(|v| matches!(v.binding, Binding::Output(Observable::Sim(_))))
        .map(|v| v.vr)
        .collect();
    let n_out = outputs.len();
    let (guid, token) = (
        std::ffi::CString::new(guid()).unwrap(),
        std::ffi::CString::new(instantiation_token()).unwrap(),
    );
    let callbacks = Callbacks {
        logger: logger2 as *const c_void,
        allocate: std::ptr::null_mut(),
        free: std::ptr::null_mut(),
        step_finished: std::ptr::null_mut(),
        env: std::ptr::null_mut(),
    };
    let h = 1e-3;
    let n = 300_000;
    let mut y = vec![0.0; n_out];
    // SAFETY: the FMI calling sequences with valid pointers and lengths throughout.
    unsafe {
        let a = (api.instantiate2)(
            c"b2".as_ptr(),
            1,
            guid.as_ptr(),
            c"".as_ptr(),
            &callbacks,
            0,
            0,
        );
        assert!(!a.is_null());
        assert_eq!((api.enter2)(a), 0);
        assert_eq!((api.exit2)(a), 0);
        let b = (api.instantiate3)(
            c"b3".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            Some(logger3),
            std::ptr::null(),
        );
        assert!(!b.is_null());
        assert_eq!((api.enter3)(b, false, 0.0, 0.0, false, 0.0), 0);
        assert_eq!((api.exit3)(b), 0);
        let (mut t2, mut t3) = (0.0, 0.0);
        let mut run2 = |steps: usize, y: &mut [f64]| {
            for _ in 0..steps {
                (api.do_step2)(a, t2, h, 1);
                (api.get_real)(a, outputs.as_ptr(), n_out, y.as_mut_ptr());
                t2 += h;
            }
        };
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        let mut run3 = |steps: usize, y: &mut [f64]| {
            for _ in 0..steps {
                (api.do_step3)(
                    b,
                    t3,
                    h,
                    true,
                    &mut event,
                    &mut terminate,
                    &mut early,
                    &mut last,
                );
                (api.get_float64)(b, outputs.as_ptr(), n_out, y.as_mut_ptr(), n_out);
                t3 += h;
            }
        };
        run2(10_000, &mut y); // warm-up, first discretisation
        run3(10_000, &mut y);
        let (mut best2, mut best3) = (f64::INFINITY, f64::INFINITY);
        for round in 0..7 {
            // alternate which goes first, so neither always follows the other
            for first3 in [round % 2 == 0, round % 2 == 1] {
                let start = Instant::now();
                if first3 {
                    run3(n, &mut y);
                    best3 = best3.min(start.elapsed().as_secs_f64());
                } else {
                    run2(n, &mut y);
                    best2 = best2.min(start.elapsed().as_secs_f64());
                }
            }
        }
        let (ns2, ns3) = (best2 / n as f64 * 1e9, best3 / n as f64 * 1e9);
        println!("fmi2DoStep + fmi2GetReal({n_out} outputs), h = 1 ms: {ns2:.0} ns per step");
        println!("fmi3DoStep + fmi3GetFloat64({n_out} outputs), h = 1 ms: {ns3:.0} ns per step");
        println!(
            "FMI 3.0 / FMI 2.0: {:.3} (target <= 1.10; best of 7 rounds of {n} steps each)",
            ns3 / ns2
        );
        (api.free2)(a);
        (api.free3)(b);
    }
}
