//! Model Exchange through the C ABI: the release library is loaded with libloading, as a
//! host would, and one instance in continuous-time mode is asked for its derivatives
//! the way a solver asks, fmi2SetContinuousStates of all 42 states and then
//! fmi2GetDerivatives of all 42, at states that change on every call (an explicit
//! Euler walk of 10 us steps, so the distance, and with it the rail, moves on).
//!
//! `cargo bench --bench fmu_me` prints the time per call pair for the three kinds of
//! track source (the inputs `axles`, the internal `harmonic` and `random` rails, the
//! latter generated forward on demand), best of 5 runs of 1,000,000 pairs each (target:
//! at most 200 ns per pair, issue 10), and the library's `Coach` doing the same without
//! the C ABI; then the same pair of FMI 3.0 (`fmi3SetContinuousStates` +
//! `fmi3GetContinuousStateDerivatives`) from the same library.

use std::ffi::{c_char, c_int, c_uint, c_void};
use std::time::Instant;

use railride::coach::{Coach, IntegerParameter, N_CONTINUOUS_STATES as NX};
use railride::fmi::variables::{Binding, guid, instantiation_token, table, table_with_time};

type Component = *mut c_void;
type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

#[repr(C)]
struct Callbacks {
    logger: Option<Logger>,
    allocate: *mut c_void,
    free: *mut c_void,
    step_finished: *mut c_void,
    env: *mut c_void,
}

#[repr(C)]
struct EventInfo {
    new_discrete_states_needed: c_int,
    terminate_simulation: c_int,
    nominals_changed: c_int,
    values_changed: c_int,
    next_event_time_defined: c_int,
    next_event_time: f64,
}

/// Stable Rust cannot define a variadic function; this one takes the five fixed
/// arguments. It is never called here (logging is off and no call fails), and on x86-64
/// System V a callee may ignore trailing variadic arguments anyway.
unsafe extern "C" fn logger(
    _: *mut c_void,
    _: *const c_char,
    _: c_int,
    _: *const c_char,
    _: *const c_char,
) {
}

type FixedLogger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

struct Api {
    _lib: libloading::Library,
    instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const Callbacks,
        c_int,
        c_int,
    ) -> Component,
    free: unsafe extern "C" fn(Component),
    enter: unsafe extern "C" fn(Component) -> c_int,
    exit: unsafe extern "C" fn(Component) -> c_int,
    set_integer: unsafe extern "C" fn(Component, *const c_uint, usize, *const c_int) -> c_int,
    new_discrete_states: unsafe extern "C" fn(Component, *mut EventInfo) -> c_int,
    enter_continuous: unsafe extern "C" fn(Component) -> c_int,
    set_states: unsafe extern "C" fn(Component, *const f64, usize) -> c_int,
    get_states: unsafe extern "C" fn(Component, *mut f64, usize) -> c_int,
    derivatives: unsafe extern "C" fn(Component, *mut f64, usize) -> c_int,
}

/// Builds (if needed) and loads the release library: `cargo bench` builds the rlib with
/// the bench profile, the cdylib a host loads comes from `cargo build --release`.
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
    // SAFETY: the library is railride's own release build; the symbol types are the FMI
    // 2.0 signatures it exports.
    unsafe {
        let lib =
            libloading::Library::new(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        Api {
            instantiate: *lib.get(b"fmi2Instantiate").unwrap(),
            free: *lib.get(b"fmi2FreeInstance").unwrap(),
            enter: *lib.get(b"fmi2EnterInitializationMode").unwrap(),
            exit: *lib.get(b"fmi2ExitInitializationMode").unwrap(),
            set_integer: *lib.get(b"fmi2SetInteger").unwrap(),
            new_discrete_states: *lib.get(b"fmi2NewDiscreteStates").unwrap(),
            enter_continuous: *lib.get(b"fmi2EnterContinuousTimeMode").unwrap(),
            set_states: *lib.get(b"fmi2SetContinuousStates").unwrap(),
            get_states: *lib.get(b"fmi2GetContinuousStates").unwrap(),
            derivatives: *lib.get(b"fmi2GetDerivatives").unwrap(),
            _lib: lib,
        }
    }
}

/// The FMI 3.0 Model Exchange functions the bench calls, from the same library.
struct Api3 {
    _lib: libloading::Library,
    instantiate: unsafe extern "C" fn(
        *const c_char,
        *const c_char,
        *const c_char,
        bool,
        bool,
        *mut c_void,
        *const c_void,
    ) -> Component,
    free: unsafe extern "C" fn(Component),
    set_int64: unsafe extern "C" fn(Component, *const c_uint, usize, *const i64, usize) -> c_int,
    enter: unsafe extern "C" fn(Component, bool, f64, f64, bool, f64) -> c_int,
    exit: unsafe extern "C" fn(Component) -> c_int,
    update_discrete_states: unsafe extern "C" fn(
        Component,
        *mut bool,
        *mut bool,
        *mut bool,
        *mut bool,
        *mut bool,
        *mut f64,
    ) -> c_int,
    enter_continuous: unsafe extern "C" fn(Component) -> c_int,
    set_states: unsafe extern "C" fn(Component, *const f64, usize) -> c_int,
    get_states: unsafe extern "C" fn(Component, *mut f64, usize) -> c_int,
    derivatives: unsafe extern "C" fn(Component, *mut f64, usize) -> c_int,
}

/// The FMI 3.0 functions of the library `load` built.
fn load3() -> Api3 {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/release/librailride.so");
    // SAFETY: railride's own release build; the symbol types are the FMI 3.0 signatures
    // it exports (fmi3Boolean is C's bool).
    unsafe {
        let lib =
            libloading::Library::new(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        Api3 {
            instantiate: *lib.get(b"fmi3InstantiateModelExchange").unwrap(),
            free: *lib.get(b"fmi3FreeInstance").unwrap(),
            set_int64: *lib.get(b"fmi3SetInt64").unwrap(),
            enter: *lib.get(b"fmi3EnterInitializationMode").unwrap(),
            exit: *lib.get(b"fmi3ExitInitializationMode").unwrap(),
            update_discrete_states: *lib.get(b"fmi3UpdateDiscreteStates").unwrap(),
            enter_continuous: *lib.get(b"fmi3EnterContinuousTimeMode").unwrap(),
            set_states: *lib.get(b"fmi3SetContinuousStates").unwrap(),
            get_states: *lib.get(b"fmi3GetContinuousStates").unwrap(),
            derivatives: *lib.get(b"fmi3GetContinuousStateDerivatives").unwrap(),
            _lib: lib,
        }
    }
}

/// The FMI 3.0 pair, fmi3SetContinuousStates + fmi3GetContinuousStateDerivatives, on
/// each source (no logger: FMI 3.0 allows a NULL one).
fn fmi3_pairs(sources: &[(i64, &str)]) {
    let api = load3();
    let token = std::ffi::CString::new(instantiation_token()).unwrap();
    let vr_source = table_with_time()
        .iter()
        .find(|v| v.binding == Binding::Integer(IntegerParameter::TrackSource))
        .unwrap()
        .vr;
    for &(source, name) in sources {
        // SAFETY: the FMI 3.0 calling sequence with valid pointers and lengths throughout.
        unsafe {
            let c = (api.instantiate)(
                c"bench".as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                std::ptr::null_mut(),
                std::ptr::null(),
            );
            assert!(!c.is_null());
            assert_eq!((api.set_int64)(c, &vr_source, 1, &source, 1), 0);
            assert_eq!((api.enter)(c, false, 0.0, 0.0, false, 0.0), 0);
            assert_eq!((api.exit)(c), 0);
            let mut flags = [false; 5];
            let mut next = 0.0;
            let [a, b, d, e, f] = &mut flags;
            assert_eq!((api.update_discrete_states)(c, a, b, d, e, f, &mut next), 0);
            assert_eq!((api.enter_continuous)(c), 0);
            let mut x0 = [0.0; NX];
            assert_eq!((api.get_states)(c, x0.as_mut_ptr(), NX), 0);
            let best = best_of_5(&x0, |x, dx| {
                (api.set_states)(c, x.as_ptr(), NX);
                (api.derivatives)(c, dx.as_mut_ptr(), NX);
            });
            println!(
                "fmi3SetContinuousStates + fmi3GetContinuousStateDerivatives (42 states), \
                 {name}: {:.0} ns per pair (best of 5 x {PAIRS})",
                best / PAIRS as f64 * 1e9
            );
            (api.free)(c);
        }
    }
}

const PAIRS: usize = 1_000_000;
const DT: f64 = 1e-5;

/// Best of 5 times [s] of `PAIRS` calls of `pair` (which sets `x`, reads `dx`), on an
/// Euler walk from `x0`.
fn best_of_5(x0: &[f64; NX], mut pair: impl FnMut(&[f64; NX], &mut [f64; NX])) -> f64 {
    let mut best = f64::INFINITY;
    let mut x = *x0;
    let mut dx = [0.0; NX];
    for _ in 0..5 {
        let start = Instant::now();
        for _ in 0..PAIRS {
            pair(&x, &mut dx);
            for (x, d) in x.iter_mut().zip(&dx) {
                *x += DT * d;
            }
        }
        best = best.min(start.elapsed().as_secs_f64());
    }
    assert!(x.iter().all(|v| v.is_finite()));
    best
}

fn main() {
    let sources = [(1, "axles"), (3, "harmonic"), (4, "random")];
    for (source, name) in sources {
        let mut coach = Coach::new_continuous();
        coach
            .set_integers([(IntegerParameter::TrackSource, source)])
            .unwrap();
        coach.start().unwrap();
        coach.event_update().unwrap();
        let mut x0 = [0.0; NX];
        coach.continuous_states(&mut x0).unwrap();
        let best = best_of_5(&x0, |x, dx| {
            coach.set_continuous_states(x).unwrap();
            coach.derivatives(dx).unwrap();
        });
        println!(
            "library Coach::set_continuous_states + derivatives, {name}: {:.0} ns per pair",
            best / PAIRS as f64 * 1e9
        );
    }
    let api = load();
    // SAFETY: see `logger`; both are C function pointers of the same size.
    let variadic: Logger = unsafe { std::mem::transmute::<FixedLogger, Logger>(logger) };
    let callbacks = Callbacks {
        logger: Some(variadic),
        allocate: std::ptr::null_mut(),
        free: std::ptr::null_mut(),
        step_finished: std::ptr::null_mut(),
        env: std::ptr::null_mut(),
    };
    let guid = std::ffi::CString::new(guid()).unwrap();
    let vr_source = table()
        .iter()
        .find(|v| v.binding == Binding::Integer(IntegerParameter::TrackSource))
        .unwrap()
        .vr;
    for (source, name) in sources {
        // SAFETY: the FMI calling sequence with valid pointers and lengths throughout.
        unsafe {
            let c = (api.instantiate)(
                c"bench".as_ptr(),
                0,
                guid.as_ptr(),
                c"".as_ptr(),
                &callbacks,
                0,
                0,
            );
            assert!(!c.is_null());
            assert_eq!((api.set_integer)(c, &vr_source, 1, &source), 0);
            assert_eq!((api.enter)(c), 0);
            assert_eq!((api.exit)(c), 0);
            let mut info = std::mem::zeroed::<EventInfo>();
            assert_eq!((api.new_discrete_states)(c, &mut info), 0);
            assert_eq!((api.enter_continuous)(c), 0);
            let mut x0 = [0.0; NX];
            assert_eq!((api.get_states)(c, x0.as_mut_ptr(), NX), 0);
            let best = best_of_5(&x0, |x, dx| {
                (api.set_states)(c, x.as_ptr(), NX);
                (api.derivatives)(c, dx.as_mut_ptr(), NX);
            });
            println!(
                "fmi2SetContinuousStates + fmi2GetDerivatives (42 states), {name}: {:.0} ns \
                 per pair (best of 5 x {PAIRS})",
                best / PAIRS as f64 * 1e9
            );
            (api.free)(c);
        }
    }
    fmi3_pairs(&sources.map(|(s, n)| (i64::from(s), n)));
}
