//! The FMI 2.0 functions of the release library, loaded with libloading as a host would,
//! shared by the benches that drive the C ABI.

use std::ffi::{CString, c_char, c_int, c_uint, c_void};

use railride::fmi::variables::{guid, table};

pub type Component = *mut c_void;
type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

#[repr(C)]
pub struct Callbacks {
    logger: Option<Logger>,
    allocate: *mut c_void,
    free: *mut c_void,
    step_finished: *mut c_void,
    env: *mut c_void,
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

/// The exported functions the benches call, as plain function pointers.
pub struct Api {
    _lib: libloading::Library,
    pub instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const Callbacks,
        c_int,
        c_int,
    ) -> Component,
    pub free: unsafe extern "C" fn(Component),
    pub enter: unsafe extern "C" fn(Component) -> c_int,
    pub exit: unsafe extern "C" fn(Component) -> c_int,
    pub set_real: unsafe extern "C" fn(Component, *const c_uint, usize, *const f64) -> c_int,
    pub get_real: unsafe extern "C" fn(Component, *const c_uint, usize, *mut f64) -> c_int,
    pub do_step: unsafe extern "C" fn(Component, f64, f64, c_int) -> c_int,
    pub set_integer: unsafe extern "C" fn(Component, *const c_uint, usize, *const c_int) -> c_int,
    callbacks: Box<Callbacks>,
    guid: CString,
}

/// The release library a host loads: `target/release/librailride.so`, built here with
/// `cargo build --release --lib` (`cargo bench` builds only the rlib, with the bench
/// profile); or the library at `path` as it is (an earlier build to compare against).
pub fn library_path(path: Option<&str>) -> std::path::PathBuf {
    if let Some(p) = path {
        return p.into();
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = std::process::Command::new(cargo)
        .current_dir(root)
        .args(["build", "--release", "--lib", "-p", "railride", "--quiet"])
        .status()
        .expect("cargo runs");
    assert!(status.success(), "cargo build --release --lib failed");
    root.join("target/release/librailride.so")
}

impl Api {
    /// Loads the library at `path`.
    pub fn load(path: &std::path::Path) -> Api {
        Self::load_with_guid(path, guid())
    }

    /// Loads the library at `path` for a model description with `guid` (a library
    /// built from another variable table, e.g. before Model Exchange added its states,
    /// refuses this build's GUID).
    pub fn load_with_guid(path: &std::path::Path, guid: String) -> Api {
        // SAFETY: the library is a railride build; the symbol types are the FMI 2.0
        // signatures it exports.
        unsafe {
            let lib = libloading::Library::new(path)
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            // SAFETY: see `logger`; both are C function pointers of the same size.
            let variadic: Logger = std::mem::transmute::<FixedLogger, Logger>(logger);
            Api {
                instantiate: *lib.get(b"fmi2Instantiate").unwrap(),
                free: *lib.get(b"fmi2FreeInstance").unwrap(),
                enter: *lib.get(b"fmi2EnterInitializationMode").unwrap(),
                exit: *lib.get(b"fmi2ExitInitializationMode").unwrap(),
                set_real: *lib.get(b"fmi2SetReal").unwrap(),
                get_real: *lib.get(b"fmi2GetReal").unwrap(),
                do_step: *lib.get(b"fmi2DoStep").unwrap(),
                set_integer: *lib.get(b"fmi2SetInteger").unwrap(),
                _lib: lib,
                callbacks: Box::new(Callbacks {
                    logger: Some(variadic),
                    allocate: std::ptr::null_mut(),
                    free: std::ptr::null_mut(),
                    step_finished: std::ptr::null_mut(),
                    env: std::ptr::null_mut(),
                }),
                guid: CString::new(guid).unwrap(),
            }
        }
    }

    /// A co-simulation instance, logging off, not yet initialized.
    pub fn instantiate_cs(&self) -> Component {
        // SAFETY: valid NUL-terminated strings and callbacks that outlive the instance.
        let c = unsafe {
            (self.instantiate)(
                c"bench".as_ptr(),
                1,
                self.guid.as_ptr(),
                c"".as_ptr(),
                &*self.callbacks,
                0,
                0,
            )
        };
        assert!(
            !c.is_null(),
            "fmi2Instantiate refused the GUID {:?}: a library of another variable table \
             needs its own (RAILRIDE_BENCH_BEFORE_GUID, the guid of its modelDescription.xml)",
            self.guid
        );
        c
    }

    /// A co-simulation instance, initialized (ready for fmi2DoStep).
    pub fn initialized(&self) -> Component {
        let c = self.instantiate_cs();
        // SAFETY: a live instance.
        unsafe {
            assert_eq!((self.enter)(c), 0);
            assert_eq!((self.exit)(c), 0);
        }
        c
    }
}

/// The value reference of the variable called `name`.
pub fn vr(name: &str) -> u32 {
    table()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}
