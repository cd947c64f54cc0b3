//! The C ABI loaded with libloading, for the ABI tests: from the cdylib that `cargo test`
//! builds beside the test (crate-type `["cdylib", "rlib"]`), the same code that
//! `fmu-build` packages into the FMU, so these tests need no packaged FMU.
//!
//! The logger: stable Rust cannot define a variadic function, so the test logger takes
//! the five fixed arguments plus one more. On x86-64 System V the first variadic
//! argument (a pointer) is passed in the sixth integer register, exactly where a sixth
//! fixed argument goes, and the FMU always calls the logger as (..., "%s", text).

use railride::coach::{Input, Observable, Parameter};
use railride::fmi::variables::{Binding, guid, table};
use railride::fmi2::machine::{Function, Interface, State};
use railride::model::parts::Axle;
use railride::sim::Output;
use std::ffi::{CStr, CString, c_char, c_int, c_uint, c_void};
use std::sync::Mutex;

pub type C = *mut c_void;
pub type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);
pub type SixArgs = unsafe extern "C" fn(
    *mut c_void,
    *const c_char,
    c_int,
    *const c_char,
    *const c_char,
    *const c_char,
);

#[repr(C)]
pub struct Callbacks {
    pub logger: Option<Logger>,
    pub allocate: *mut c_void,
    pub free: *mut c_void,
    pub step_finished: *mut c_void,
    pub env: *mut c_void,
}

/// (status, category, message) of every log call of one instance.
pub type Log = Mutex<Vec<(c_int, String, String)>>;

pub unsafe extern "C" fn record(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    text: *const c_char,
) {
    // SAFETY: env is the Log of the instance; the strings are the FMU's C strings.
    unsafe {
        let log = &*(env as *const Log);
        assert_eq!(
            CStr::from_ptr(format).to_bytes(),
            b"%s",
            "the format is always %s"
        );
        let cat = CStr::from_ptr(category).to_string_lossy().into_owned();
        assert!(
            railride::fmi::variables::LOG_CATEGORIES
                .iter()
                .any(|(n, _)| *n == cat),
            "category {cat} is not declared in the model description"
        );
        let msg = CStr::from_ptr(text).to_string_lossy().into_owned();
        log.lock().unwrap().push((status, cat, msg));
    }
}

macro_rules! api {
    ($($field:ident : $name:literal : fn($($arg:ty),*) -> $ret:ty;)*) => {
        pub struct Api {
            _lib: libloading::Library,
            $(pub $field: unsafe extern "C" fn($($arg),*) -> $ret,)*
        }
        pub fn load(path: &std::path::Path) -> Api {
            // SAFETY: railride's library; the types are the FMI 2.0 signatures.
            unsafe {
                let lib = libloading::Library::new(path).unwrap();
                Api { $($field: *lib.get($name).unwrap(),)* _lib: lib }
            }
        }
    };
}

api! {
    instantiate: b"fmi2Instantiate": fn(*const c_char, c_int, *const c_char, *const c_char, *const Callbacks, c_int, c_int) -> C;
    free_instance: b"fmi2FreeInstance": fn(C) -> ();
    set_debug_logging: b"fmi2SetDebugLogging": fn(C, c_int, usize, *const *const c_char) -> c_int;
    setup_experiment: b"fmi2SetupExperiment": fn(C, c_int, f64, f64, c_int, f64) -> c_int;
    enter: b"fmi2EnterInitializationMode": fn(C) -> c_int;
    exit: b"fmi2ExitInitializationMode": fn(C) -> c_int;
    terminate: b"fmi2Terminate": fn(C) -> c_int;
    reset: b"fmi2Reset": fn(C) -> c_int;
    get_real: b"fmi2GetReal": fn(C, *const c_uint, usize, *mut f64) -> c_int;
    get_integer: b"fmi2GetInteger": fn(C, *const c_uint, usize, *mut c_int) -> c_int;
    get_boolean: b"fmi2GetBoolean": fn(C, *const c_uint, usize, *mut c_int) -> c_int;
    get_string: b"fmi2GetString": fn(C, *const c_uint, usize, *mut *const c_char) -> c_int;
    set_real: b"fmi2SetReal": fn(C, *const c_uint, usize, *const f64) -> c_int;
    set_integer: b"fmi2SetInteger": fn(C, *const c_uint, usize, *const c_int) -> c_int;
    set_boolean: b"fmi2SetBoolean": fn(C, *const c_uint, usize, *const c_int) -> c_int;
    set_string: b"fmi2SetString": fn(C, *const c_uint, usize, *const *const c_char) -> c_int;
    get_state: b"fmi2GetFMUstate": fn(C, *mut C) -> c_int;
    set_state: b"fmi2SetFMUstate": fn(C, C) -> c_int;
    free_state: b"fmi2FreeFMUstate": fn(C, *mut C) -> c_int;
    state_size: b"fmi2SerializedFMUstateSize": fn(C, C, *mut usize) -> c_int;
    serialize: b"fmi2SerializeFMUstate": fn(C, C, *mut c_char, usize) -> c_int;
    deserialize: b"fmi2DeSerializeFMUstate": fn(C, *const c_char, usize, *mut C) -> c_int;
    directional: b"fmi2GetDirectionalDerivative": fn(C, *const c_uint, usize, *const c_uint, usize, *const f64, *mut f64) -> c_int;
    set_input_derivatives: b"fmi2SetRealInputDerivatives": fn(C, *const c_uint, usize, *const c_int, *const f64) -> c_int;
    get_output_derivatives: b"fmi2GetRealOutputDerivatives": fn(C, *const c_uint, usize, *const c_int, *mut f64) -> c_int;
    do_step: b"fmi2DoStep": fn(C, f64, f64, c_int) -> c_int;
    cancel_step: b"fmi2CancelStep": fn(C) -> c_int;
    get_status: b"fmi2GetStatus": fn(C, c_int, *mut c_int) -> c_int;
    get_real_status: b"fmi2GetRealStatus": fn(C, c_int, *mut f64) -> c_int;
    get_integer_status: b"fmi2GetIntegerStatus": fn(C, c_int, *mut c_int) -> c_int;
    get_boolean_status: b"fmi2GetBooleanStatus": fn(C, c_int, *mut c_int) -> c_int;
    get_string_status: b"fmi2GetStringStatus": fn(C, c_int, *mut *const c_char) -> c_int;
    enter_event_mode: b"fmi2EnterEventMode": fn(C) -> c_int;
    new_discrete_states: b"fmi2NewDiscreteStates": fn(C, *mut EventInfo) -> c_int;
    enter_continuous_time_mode: b"fmi2EnterContinuousTimeMode": fn(C) -> c_int;
    completed_integrator_step: b"fmi2CompletedIntegratorStep": fn(C, c_int, *mut c_int, *mut c_int) -> c_int;
    set_time: b"fmi2SetTime": fn(C, f64) -> c_int;
    set_continuous_states: b"fmi2SetContinuousStates": fn(C, *const f64, usize) -> c_int;
    get_event_indicators: b"fmi2GetEventIndicators": fn(C, *mut f64, usize) -> c_int;
    get_continuous_states: b"fmi2GetContinuousStates": fn(C, *mut f64, usize) -> c_int;
    get_derivatives: b"fmi2GetDerivatives": fn(C, *mut f64, usize) -> c_int;
    get_nominals: b"fmi2GetNominalsOfContinuousStates": fn(C, *mut f64, usize) -> c_int;
}

/// `fmi2EventInfo`.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EventInfo {
    pub new_discrete_states_needed: c_int,
    pub terminate_simulation: c_int,
    pub nominals_changed: c_int,
    pub values_changed: c_int,
    pub next_event_time_defined: c_int,
    pub next_event_time: f64,
}

/// The number of continuous states.
pub const NX: usize = railride::coach::N_CONTINUOUS_STATES;

pub const ERROR: c_int = 3;

pub fn vr(b: Binding) -> u32 {
    table().iter().find(|v| v.binding == b).unwrap().vr
}

/// An instance with its log; freed on drop unless already freed.
pub struct Instance<'a> {
    pub api: &'a Api,
    pub c: C,
    pub log: Box<Log>,
    _callbacks: Box<Callbacks>,
    pub freed: bool,
}

impl<'a> Instance<'a> {
    /// A Co-Simulation instance.
    pub fn new(api: &'a Api) -> Self {
        Self::of(api, Interface::CoSimulation)
    }

    /// A Model Exchange instance.
    pub fn new_me(api: &'a Api) -> Self {
        Self::of(api, Interface::ModelExchange)
    }

    /// An instance of `interface`.
    pub fn of(api: &'a Api, interface: Interface) -> Self {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        // SAFETY: see the module comment on the logger.
        let logger: Logger = unsafe { std::mem::transmute::<SixArgs, Logger>(record) };
        let callbacks = Box::new(Callbacks {
            logger: Some(logger),
            allocate: std::ptr::null_mut(),
            free: std::ptr::null_mut(),
            step_finished: std::ptr::null_mut(),
            env: &*log as *const Log as *mut c_void,
        });
        static GUID: std::sync::OnceLock<CString> = std::sync::OnceLock::new();
        let g = GUID.get_or_init(|| CString::new(guid()).unwrap());
        // SAFETY: valid strings and callbacks that outlive the instance.
        let c = unsafe {
            (api.instantiate)(
                c"t".as_ptr(),
                match interface {
                    Interface::ModelExchange => 0,
                    Interface::CoSimulation => 1,
                },
                g.as_ptr(),
                c"".as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        Self {
            api,
            c,
            log,
            _callbacks: callbacks,
            freed: false,
        }
    }

    /// A new Co-Simulation instance driven into `state`.
    pub fn in_state(api: &'a Api, state: State) -> Self {
        Self::in_state_of(api, Interface::CoSimulation, state)
    }

    /// A new instance of `interface` driven into `state` (Model Exchange: through the
    /// event iteration after initialization into continuous-time mode; terminated from
    /// event mode).
    pub fn in_state_of(api: &'a Api, interface: Interface, state: State) -> Self {
        if interface == Interface::ModelExchange {
            return Self::in_me_state(api, state);
        }
        let i = Self::new(api);
        // SAFETY: the FMI calling sequence on a live instance.
        unsafe {
            if state != State::Instantiated {
                assert_eq!((api.enter)(i.c), 0);
            }
            if matches!(
                state,
                State::StepComplete | State::Terminated | State::Error
            ) {
                assert_eq!((api.exit)(i.c), 0);
            }
            if state == State::Terminated {
                assert_eq!((api.terminate)(i.c), 0);
            }
            if state == State::Error {
                let out = vr(Binding::Output(Observable::Sim(Output::Coordinate(0))));
                assert_eq!((api.set_real)(i.c, &out, 1, &1.0), ERROR);
            }
        }
        i.log.lock().unwrap().clear();
        i
    }

    fn in_me_state(api: &'a Api, state: State) -> Self {
        let i = Self::new_me(api);
        // SAFETY: the FMI calling sequence on a live instance.
        unsafe {
            if state != State::Instantiated {
                assert_eq!((api.enter)(i.c), 0);
            }
            if !matches!(state, State::Instantiated | State::InitializationMode) {
                assert_eq!((api.exit)(i.c), 0);
                let mut info = EventInfo::default();
                assert_eq!((api.new_discrete_states)(i.c, &mut info), 0);
            }
            if matches!(state, State::ContinuousTimeMode | State::Error) {
                assert_eq!((api.enter_continuous_time_mode)(i.c), 0);
            }
            if state == State::Terminated {
                assert_eq!((api.terminate)(i.c), 0);
            }
            if state == State::Error {
                let out = vr(Binding::Output(Observable::Sim(Output::Coordinate(0))));
                assert_eq!((api.set_real)(i.c, &out, 1, &1.0), ERROR);
            }
        }
        i.log.lock().unwrap().clear();
        i
    }

    pub fn messages(&self) -> Vec<String> {
        self.log
            .lock()
            .unwrap()
            .iter()
            .map(|(_, _, m)| m.clone())
            .collect()
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        if !self.freed {
            // SAFETY: a live instance, freed once.
            unsafe { (self.api.free_instance)(self.c) };
        }
    }
}

/// railride's cdylib of this build, `target/<profile>/deps/librailride.so`, beside the
/// running test. Cargo compiles the library target once with both crate types
/// (`["cdylib", "rlib"]`) before it links the integration tests against the rlib, so
/// this is always the build the test binary itself contains. (Not the copy in
/// `target/<profile>/`: cargo refreshes that only when the library itself is built, as
/// `fmu-build` does, not when it is built for the tests.)
pub fn cdylib() -> std::path::PathBuf {
    let exe = std::env::current_exe().expect("the test knows its executable");
    let lib = exe
        .parent()
        .expect("the test runs from target/<profile>/deps")
        .join("librailride.so");
    assert!(
        lib.is_file(),
        "{} is missing: cargo builds it with the tests (crate-type cdylib)",
        lib.display()
    );
    lib
}

/// railride's C ABI, loaded from [`cdylib`].
pub fn library() -> Api {
    load(&cdylib())
}

/// Calls `f` on `i` with harmless arguments; `state` is a valid saved state.
pub fn call(i: &mut Instance, f: Function, state: C) -> c_int {
    let a = i.api;
    let c = i.c;
    let zeta = vr(Binding::Parameter(Parameter::ZetaC));
    let eta = vr(Binding::Input(Input::AxleHeight(Axle::A1)));
    let acc = vr(Binding::Output(Observable::Sim(
        Output::CarbodyAcceleration(railride::Point::C),
    )));
    let (mut r, mut n, mut s, mut p) = (
        0.0f64,
        0 as c_int,
        std::ptr::null::<c_char>(),
        std::ptr::null_mut::<c_void>(),
    );
    let mut size = 0usize;
    let mut buf = vec![0 as c_char; 4096];
    let null_vr = std::ptr::null::<c_uint>();
    // SAFETY: every pointer is valid for the lengths given.
    unsafe {
        match f {
            Function::SetDebugLogging => (a.set_debug_logging)(c, 1, 0, std::ptr::null()),
            Function::FreeInstance => {
                let before = i.messages().len();
                (a.free_instance)(c);
                // freed unless the call was refused with a log line
                i.freed = i.log.lock().unwrap().len() == before;
                if i.freed { 0 } else { ERROR }
            }
            Function::SetupExperiment => (a.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0),
            Function::EnterInitializationMode => (a.enter)(c),
            Function::ExitInitializationMode => (a.exit)(c),
            Function::Terminate => (a.terminate)(c),
            Function::Reset => (a.reset)(c),
            Function::GetReal => (a.get_real)(c, &zeta, 1, &mut r),
            Function::GetInteger => (a.get_integer)(c, null_vr, 0, &mut n),
            Function::GetBoolean => (a.get_boolean)(c, null_vr, 0, &mut n),
            Function::GetString => (a.get_string)(c, null_vr, 0, &mut s),
            Function::SetReal => (a.set_real)(c, &eta, 1, &0.0),
            Function::SetInteger => (a.set_integer)(c, null_vr, 0, &n),
            Function::SetBoolean => (a.set_boolean)(c, null_vr, 0, &n),
            Function::SetString => (a.set_string)(c, null_vr, 0, &s),
            Function::GetFMUstate => {
                let st = (a.get_state)(c, &mut p);
                if !p.is_null() {
                    assert_eq!((a.free_state)(c, &mut p), 0);
                }
                st
            }
            Function::SetFMUstate => (a.set_state)(c, state),
            Function::FreeFMUstate => (a.free_state)(c, &mut p),
            Function::SerializedFMUstateSize => (a.state_size)(c, state, &mut size),
            Function::SerializeFMUstate => (a.serialize)(c, state, buf.as_mut_ptr(), buf.len()),
            Function::DeSerializeFMUstate => {
                let helper = Instance::in_state(a, State::StepComplete);
                let mut n_bytes = 0;
                (a.state_size)(helper.c, state, &mut n_bytes);
                (a.serialize)(helper.c, state, buf.as_mut_ptr(), buf.len());
                let st = (a.deserialize)(c, buf.as_ptr(), n_bytes, &mut p);
                if !p.is_null() {
                    assert_eq!((a.free_state)(helper.c, &mut p), 0);
                }
                st
            }
            Function::GetDirectionalDerivative => {
                (a.directional)(c, &acc, 1, &eta, 1, &1.0, &mut r)
            }
            Function::SetRealInputDerivatives => (a.set_input_derivatives)(c, &eta, 1, &1, &0.0),
            Function::GetRealOutputDerivatives => {
                (a.get_output_derivatives)(c, &acc, 1, &1, &mut r)
            }
            Function::DoStep => (a.do_step)(c, 0.0, 1e-3, 1),
            Function::CancelStep => (a.cancel_step)(c),
            Function::GetStatus => (a.get_status)(c, 0, &mut n),
            Function::GetRealStatus => (a.get_real_status)(c, 2, &mut r),
            Function::GetIntegerStatus => (a.get_integer_status)(c, 0, &mut n),
            Function::GetBooleanStatus => (a.get_boolean_status)(c, 3, &mut n),
            Function::GetStringStatus => (a.get_string_status)(c, 1, &mut s),
            Function::EnterEventMode => (a.enter_event_mode)(c),
            Function::NewDiscreteStates => {
                let mut info = EventInfo::default();
                (a.new_discrete_states)(c, &mut info)
            }
            Function::EnterContinuousTimeMode => (a.enter_continuous_time_mode)(c),
            Function::CompletedIntegratorStep => {
                let (mut enter, mut terminate) = (0, 0);
                (a.completed_integrator_step)(c, 1, &mut enter, &mut terminate)
            }
            Function::SetTime => (a.set_time)(c, 0.0),
            // the default coach at rest at the start: every state is zero
            Function::SetContinuousStates => (a.set_continuous_states)(c, [0.0; NX].as_ptr(), NX),
            Function::GetEventIndicators => (a.get_event_indicators)(c, std::ptr::null_mut(), 0),
            Function::GetContinuousStates => {
                (a.get_continuous_states)(c, [0.0; NX].as_mut_ptr(), NX)
            }
            Function::GetDerivatives => (a.get_derivatives)(c, [0.0; NX].as_mut_ptr(), NX),
            Function::GetNominalsOfContinuousStates => {
                (a.get_nominals)(c, [0.0; NX].as_mut_ptr(), NX)
            }
        }
    }
}
