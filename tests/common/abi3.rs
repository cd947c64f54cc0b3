//! The FMI 3.0 C ABI loaded with libloading from the cdylib of this build, for the FMI
//! 3.0 ABI tests (no packaged FMU needed). FMI 3.0's logger is not variadic, so the
//! test logger is an ordinary `extern "C"` function.

use railride::coach::N_CONTINUOUS_STATES;
use railride::fmi::variables::{Binding, instantiation_token, table_with_time};
use railride::fmi3::machine::{Function, Interface, State};
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::sync::Mutex;

pub type I = *mut c_void;
pub type Logger = unsafe extern "C" fn(*mut c_void, c_int, *const c_char, *const c_char);

/// (status, category, message) of every log call of one instance.
pub type Log = Mutex<Vec<(c_int, String, String)>>;

pub unsafe extern "C" fn record(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: env is the Log of the instance; the strings are the FMU's C strings.
    unsafe {
        let log = &*(env as *const Log);
        let cat = CStr::from_ptr(category).to_string_lossy().into_owned();
        assert!(
            railride::fmi::variables::LOG_CATEGORIES
                .iter()
                .any(|(n, _)| *n == cat),
            "category {cat} is not declared in the model description"
        );
        let msg = CStr::from_ptr(message).to_string_lossy().into_owned();
        log.lock().unwrap().push((status, cat, msg));
    }
}

type Vr = *const u32;

macro_rules! api {
    ($($field:ident : $name:literal : fn($($arg:ty),*) -> $ret:ty;)*) => {
        pub struct Api3 {
            _lib: libloading::Library,
            $(pub $field: unsafe extern "C" fn($($arg),*) -> $ret,)*
        }
        pub fn load3(path: &std::path::Path) -> Api3 {
            // SAFETY: railride's library; the types are the FMI 3.0 signatures.
            unsafe {
                let lib = libloading::Library::new(path).unwrap();
                Api3 { $($field: *lib.get($name).unwrap(),)* _lib: lib }
            }
        }
    };
}

api! {
    get_version: b"fmi3GetVersion": fn() -> *const c_char;
    set_debug_logging: b"fmi3SetDebugLogging": fn(I, bool, usize, *const *const c_char) -> c_int;
    instantiate_me: b"fmi3InstantiateModelExchange": fn(*const c_char, *const c_char, *const c_char, bool, bool, *mut c_void, Option<Logger>) -> I;
    instantiate: b"fmi3InstantiateCoSimulation": fn(*const c_char, *const c_char, *const c_char, bool, bool, bool, bool, Vr, usize, *mut c_void, Option<Logger>, *const c_void) -> I;
    instantiate_se: b"fmi3InstantiateScheduledExecution": fn(*const c_char, *const c_char, *const c_char, bool, bool, *mut c_void, Option<Logger>, *const c_void, *const c_void, *const c_void) -> I;
    free_instance: b"fmi3FreeInstance": fn(I) -> ();
    enter: b"fmi3EnterInitializationMode": fn(I, bool, f64, f64, bool, f64) -> c_int;
    exit: b"fmi3ExitInitializationMode": fn(I) -> c_int;
    enter_event_mode: b"fmi3EnterEventMode": fn(I) -> c_int;
    terminate: b"fmi3Terminate": fn(I) -> c_int;
    reset: b"fmi3Reset": fn(I) -> c_int;
    get_float32: b"fmi3GetFloat32": fn(I, Vr, usize, *mut f32, usize) -> c_int;
    get_float64: b"fmi3GetFloat64": fn(I, Vr, usize, *mut f64, usize) -> c_int;
    get_int8: b"fmi3GetInt8": fn(I, Vr, usize, *mut i8, usize) -> c_int;
    get_uint8: b"fmi3GetUInt8": fn(I, Vr, usize, *mut u8, usize) -> c_int;
    get_int16: b"fmi3GetInt16": fn(I, Vr, usize, *mut i16, usize) -> c_int;
    get_uint16: b"fmi3GetUInt16": fn(I, Vr, usize, *mut u16, usize) -> c_int;
    get_int32: b"fmi3GetInt32": fn(I, Vr, usize, *mut i32, usize) -> c_int;
    get_uint32: b"fmi3GetUInt32": fn(I, Vr, usize, *mut u32, usize) -> c_int;
    get_int64: b"fmi3GetInt64": fn(I, Vr, usize, *mut i64, usize) -> c_int;
    get_uint64: b"fmi3GetUInt64": fn(I, Vr, usize, *mut u64, usize) -> c_int;
    get_boolean: b"fmi3GetBoolean": fn(I, Vr, usize, *mut bool, usize) -> c_int;
    get_string: b"fmi3GetString": fn(I, Vr, usize, *mut *const c_char, usize) -> c_int;
    get_binary: b"fmi3GetBinary": fn(I, Vr, usize, *mut usize, *mut *const u8, usize) -> c_int;
    get_clock: b"fmi3GetClock": fn(I, Vr, usize, *mut bool) -> c_int;
    set_float32: b"fmi3SetFloat32": fn(I, Vr, usize, *const f32, usize) -> c_int;
    set_float64: b"fmi3SetFloat64": fn(I, Vr, usize, *const f64, usize) -> c_int;
    set_int8: b"fmi3SetInt8": fn(I, Vr, usize, *const i8, usize) -> c_int;
    set_uint8: b"fmi3SetUInt8": fn(I, Vr, usize, *const u8, usize) -> c_int;
    set_int16: b"fmi3SetInt16": fn(I, Vr, usize, *const i16, usize) -> c_int;
    set_uint16: b"fmi3SetUInt16": fn(I, Vr, usize, *const u16, usize) -> c_int;
    set_int32: b"fmi3SetInt32": fn(I, Vr, usize, *const i32, usize) -> c_int;
    set_uint32: b"fmi3SetUInt32": fn(I, Vr, usize, *const u32, usize) -> c_int;
    set_int64: b"fmi3SetInt64": fn(I, Vr, usize, *const i64, usize) -> c_int;
    set_uint64: b"fmi3SetUInt64": fn(I, Vr, usize, *const u64, usize) -> c_int;
    set_boolean: b"fmi3SetBoolean": fn(I, Vr, usize, *const bool, usize) -> c_int;
    set_string: b"fmi3SetString": fn(I, Vr, usize, *const *const c_char, usize) -> c_int;
    set_binary: b"fmi3SetBinary": fn(I, Vr, usize, *const usize, *const *const u8, usize) -> c_int;
    set_clock: b"fmi3SetClock": fn(I, Vr, usize, *const bool) -> c_int;
    n_dependencies: b"fmi3GetNumberOfVariableDependencies": fn(I, u32, *mut usize) -> c_int;
    dependencies: b"fmi3GetVariableDependencies": fn(I, u32, *mut usize, *mut u32, *mut usize, *mut c_int, usize) -> c_int;
    get_state: b"fmi3GetFMUState": fn(I, *mut I) -> c_int;
    set_state: b"fmi3SetFMUState": fn(I, I) -> c_int;
    free_state: b"fmi3FreeFMUState": fn(I, *mut I) -> c_int;
    state_size: b"fmi3SerializedFMUStateSize": fn(I, I, *mut usize) -> c_int;
    serialize: b"fmi3SerializeFMUState": fn(I, I, *mut u8, usize) -> c_int;
    deserialize: b"fmi3DeserializeFMUState": fn(I, *const u8, usize, *mut I) -> c_int;
    directional: b"fmi3GetDirectionalDerivative": fn(I, Vr, usize, Vr, usize, *const f64, usize, *mut f64, usize) -> c_int;
    adjoint: b"fmi3GetAdjointDerivative": fn(I, Vr, usize, Vr, usize, *const f64, usize, *mut f64, usize) -> c_int;
    enter_configuration_mode: b"fmi3EnterConfigurationMode": fn(I) -> c_int;
    exit_configuration_mode: b"fmi3ExitConfigurationMode": fn(I) -> c_int;
    get_interval_decimal: b"fmi3GetIntervalDecimal": fn(I, Vr, usize, *mut f64, *mut c_int) -> c_int;
    get_interval_fraction: b"fmi3GetIntervalFraction": fn(I, Vr, usize, *mut u64, *mut u64, *mut c_int) -> c_int;
    get_shift_decimal: b"fmi3GetShiftDecimal": fn(I, Vr, usize, *mut f64) -> c_int;
    get_shift_fraction: b"fmi3GetShiftFraction": fn(I, Vr, usize, *mut u64, *mut u64) -> c_int;
    set_interval_decimal: b"fmi3SetIntervalDecimal": fn(I, Vr, usize, *const f64) -> c_int;
    set_interval_fraction: b"fmi3SetIntervalFraction": fn(I, Vr, usize, *const u64, *const u64) -> c_int;
    set_shift_decimal: b"fmi3SetShiftDecimal": fn(I, Vr, usize, *const f64) -> c_int;
    set_shift_fraction: b"fmi3SetShiftFraction": fn(I, Vr, usize, *const u64, *const u64) -> c_int;
    evaluate_discrete_states: b"fmi3EvaluateDiscreteStates": fn(I) -> c_int;
    update_discrete_states: b"fmi3UpdateDiscreteStates": fn(I, *mut bool, *mut bool, *mut bool, *mut bool, *mut bool, *mut f64) -> c_int;
    enter_continuous_time_mode: b"fmi3EnterContinuousTimeMode": fn(I) -> c_int;
    completed_integrator_step: b"fmi3CompletedIntegratorStep": fn(I, bool, *mut bool, *mut bool) -> c_int;
    set_time: b"fmi3SetTime": fn(I, f64) -> c_int;
    set_continuous_states: b"fmi3SetContinuousStates": fn(I, *const f64, usize) -> c_int;
    get_derivatives: b"fmi3GetContinuousStateDerivatives": fn(I, *mut f64, usize) -> c_int;
    get_event_indicators: b"fmi3GetEventIndicators": fn(I, *mut f64, usize) -> c_int;
    get_continuous_states: b"fmi3GetContinuousStates": fn(I, *mut f64, usize) -> c_int;
    get_nominals: b"fmi3GetNominalsOfContinuousStates": fn(I, *mut f64, usize) -> c_int;
    n_event_indicators: b"fmi3GetNumberOfEventIndicators": fn(I, *mut usize) -> c_int;
    n_continuous_states: b"fmi3GetNumberOfContinuousStates": fn(I, *mut usize) -> c_int;
    enter_step_mode: b"fmi3EnterStepMode": fn(I) -> c_int;
    get_output_derivatives: b"fmi3GetOutputDerivatives": fn(I, Vr, usize, *const i32, *mut f64, usize) -> c_int;
    do_step: b"fmi3DoStep": fn(I, f64, f64, bool, *mut bool, *mut bool, *mut bool, *mut f64) -> c_int;
    activate_model_partition: b"fmi3ActivateModelPartition": fn(I, u32, f64) -> c_int;
}

pub const OK: c_int = 0;
pub const ERROR: c_int = 3;

/// The FMI 3.0 value reference of a binding.
pub fn vr3(b: Binding) -> u32 {
    table_with_time()
        .iter()
        .find(|v| v.binding == b)
        .unwrap()
        .vr
}

/// An FMI 3.0 instance with its log; freed on drop unless already freed.
pub struct Instance3<'a> {
    pub api: &'a Api3,
    pub c: I,
    pub log: Box<Log>,
    pub freed: bool,
}

pub fn token() -> &'static CString {
    static TOKEN: std::sync::OnceLock<CString> = std::sync::OnceLock::new();
    TOKEN.get_or_init(|| CString::new(instantiation_token()).unwrap())
}

impl<'a> Instance3<'a> {
    /// A new Model Exchange instance.
    pub fn new_me(api: &'a Api3) -> Self {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        // SAFETY: valid strings and a logger environment that outlives the instance.
        let c = unsafe {
            (api.instantiate_me)(
                c"t".as_ptr(),
                token().as_ptr(),
                std::ptr::null(),
                false,
                false,
                &*log as *const Log as *mut c_void,
                Some(record),
            )
        };
        assert!(!c.is_null());
        Self {
            api,
            c,
            log,
            freed: false,
        }
    }

    /// A new instance of `interface`.
    pub fn of(api: &'a Api3, interface: Interface) -> Self {
        match interface {
            Interface::CoSimulation => Self::new(api),
            Interface::ModelExchange => Self::new_me(api),
        }
    }

    /// A new Model Exchange instance driven into `state` (Instantiated,
    /// InitializationMode, EventMode, ContinuousTimeMode, Terminated or Error).
    pub fn in_state_me(api: &'a Api3, state: State) -> Self {
        let i = Self::new_me(api);
        // SAFETY: the FMI calling sequence on a live instance.
        unsafe {
            if state != State::Instantiated {
                assert_eq!((api.enter)(i.c, false, 0.0, 0.0, false, 0.0), OK);
            }
            if matches!(
                state,
                State::EventMode | State::ContinuousTimeMode | State::Terminated
            ) {
                assert_eq!((api.exit)(i.c), OK);
            }
            if state == State::ContinuousTimeMode {
                assert_eq!((api.enter_continuous_time_mode)(i.c), OK);
            }
            if state == State::Terminated {
                assert_eq!((api.terminate)(i.c), OK);
            }
            if state == State::Error {
                let out = vr3(Binding::Output(railride::coach::Observable::Distance));
                assert_eq!((api.set_float64)(i.c, &out, 1, &1.0, 1), ERROR);
            }
        }
        i.log.lock().unwrap().clear();
        i
    }

    /// A new instance of `interface` driven into `state`.
    pub fn in_state_of(api: &'a Api3, interface: Interface, state: State) -> Self {
        match interface {
            Interface::CoSimulation => Self::in_state(api, state),
            Interface::ModelExchange => Self::in_state_me(api, state),
        }
    }

    pub fn new(api: &'a Api3) -> Self {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        // SAFETY: valid strings and a logger environment that outlives the instance.
        let c = unsafe {
            (api.instantiate)(
                c"t".as_ptr(),
                token().as_ptr(),
                std::ptr::null(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                &*log as *const Log as *mut c_void,
                Some(record),
                std::ptr::null(),
            )
        };
        assert!(!c.is_null());
        Self {
            api,
            c,
            log,
            freed: false,
        }
    }

    /// A new instance driven into `state`.
    pub fn in_state(api: &'a Api3, state: State) -> Self {
        let i = Self::new(api);
        // SAFETY: the FMI calling sequence on a live instance.
        unsafe {
            if state != State::Instantiated {
                assert_eq!((api.enter)(i.c, false, 0.0, 0.0, false, 0.0), OK);
            }
            if matches!(state, State::StepMode | State::Terminated | State::Error) {
                assert_eq!((api.exit)(i.c), OK);
            }
            if state == State::Terminated {
                assert_eq!((api.terminate)(i.c), OK);
            }
            if state == State::Error {
                let out = vr3(Binding::Output(railride::coach::Observable::Distance));
                assert_eq!((api.set_float64)(i.c, &out, 1, &1.0, 1), ERROR);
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

    /// One held-input step of `h` from the instance's time `t`.
    pub fn step(&self, t: f64, h: f64) -> c_int {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        // SAFETY: a live instance and writable flags.
        let status = unsafe {
            (self.api.do_step)(
                self.c,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        if status == OK {
            assert!(!event && !terminate && !early);
            assert_eq!(last, t + h);
        }
        status
    }
}

impl Drop for Instance3<'_> {
    fn drop(&mut self) {
        if !self.freed {
            // SAFETY: a live instance, freed once.
            unsafe { (self.api.free_instance)(self.c) };
        }
    }
}

/// railride's FMI 3.0 C ABI, loaded from the cdylib of this build (the same library
/// both FMUs carry, see [`super::abi::cdylib`]).
pub fn library3() -> Api3 {
    load3(&super::abi::cdylib())
}

/// Calls `f` on `i` with harmless arguments; `state` is a valid saved state.
pub fn call3(i: &mut Instance3, f: Function, state: I) -> c_int {
    let a = i.api;
    let c = i.c;
    let zeta = vr3(Binding::Parameter(railride::coach::Parameter::ZetaC));
    let eta = vr3(Binding::Input(railride::coach::Input::AxleHeight(
        railride::model::parts::Axle::A1,
    )));
    let acc = vr3(Binding::Output(railride::coach::Observable::Sim(
        railride::sim::Output::CarbodyAcceleration(railride::Point::C),
    )));
    let (mut r, mut b, mut s, mut p) = (
        0.0f64,
        false,
        std::ptr::null::<c_char>(),
        std::ptr::null_mut::<c_void>(),
    );
    let (mut n, mut u, mut kind) = (0usize, 0u32, 0 as c_int);
    let mut buf = vec![0u8; 1 << 16];
    // a state vector of the right length (zeros are finite states)
    let mut x = [0.0f64; N_CONTINUOUS_STATES];
    let nv = std::ptr::null::<u32>();
    let (mut bin, mut f32v, mut u64a, mut u64b) = (std::ptr::null::<u8>(), 0f32, 0u64, 0u64);
    // SAFETY: every pointer is valid for the lengths given.
    unsafe {
        use Function as F;
        match f {
            F::SetDebugLogging => (a.set_debug_logging)(c, true, 0, std::ptr::null()),
            F::FreeInstance => {
                (a.free_instance)(c);
                i.freed = true;
                OK
            }
            F::EnterInitializationMode => (a.enter)(c, false, 0.0, 0.0, false, 0.0),
            F::ExitInitializationMode => (a.exit)(c),
            F::EnterEventMode => (a.enter_event_mode)(c),
            F::Terminate => (a.terminate)(c),
            F::Reset => (a.reset)(c),
            F::GetFloat32 => (a.get_float32)(c, nv, 0, &mut f32v, 0),
            F::GetFloat64 => (a.get_float64)(c, &zeta, 1, &mut r, 1),
            F::GetInt8 => (a.get_int8)(c, nv, 0, std::ptr::null_mut(), 0),
            F::GetUInt8 => (a.get_uint8)(c, nv, 0, std::ptr::null_mut(), 0),
            F::GetInt16 => (a.get_int16)(c, nv, 0, std::ptr::null_mut(), 0),
            F::GetUInt16 => (a.get_uint16)(c, nv, 0, std::ptr::null_mut(), 0),
            F::GetInt32 => (a.get_int32)(c, nv, 0, std::ptr::null_mut(), 0),
            F::GetUInt32 => (a.get_uint32)(c, nv, 0, std::ptr::null_mut(), 0),
            F::GetInt64 => (a.get_int64)(c, nv, 0, std::ptr::null_mut(), 0),
            F::GetUInt64 => (a.get_uint64)(c, nv, 0, std::ptr::null_mut(), 0),
            F::GetBoolean => (a.get_boolean)(c, nv, 0, &mut b, 0),
            F::GetString => (a.get_string)(c, nv, 0, &mut s, 0),
            F::GetBinary => (a.get_binary)(c, nv, 0, &mut n, &mut bin, 0),
            F::GetClock => (a.get_clock)(c, nv, 0, &mut b),
            F::SetFloat32 => (a.set_float32)(c, nv, 0, &f32v, 0),
            F::SetFloat64 => (a.set_float64)(c, &eta, 1, &0.0, 1),
            F::SetInt8 => (a.set_int8)(c, nv, 0, std::ptr::null(), 0),
            F::SetUInt8 => (a.set_uint8)(c, nv, 0, std::ptr::null(), 0),
            F::SetInt16 => (a.set_int16)(c, nv, 0, std::ptr::null(), 0),
            F::SetUInt16 => (a.set_uint16)(c, nv, 0, std::ptr::null(), 0),
            F::SetInt32 => (a.set_int32)(c, nv, 0, std::ptr::null(), 0),
            F::SetUInt32 => (a.set_uint32)(c, nv, 0, std::ptr::null(), 0),
            F::SetInt64 => (a.set_int64)(c, nv, 0, std::ptr::null(), 0),
            F::SetUInt64 => (a.set_uint64)(c, nv, 0, std::ptr::null(), 0),
            F::SetBoolean => (a.set_boolean)(c, nv, 0, &b, 0),
            F::SetString => (a.set_string)(c, nv, 0, &s, 0),
            F::SetBinary => (a.set_binary)(c, nv, 0, &n, &bin, 0),
            F::SetClock => (a.set_clock)(c, nv, 0, &b),
            F::GetNumberOfVariableDependencies => (a.n_dependencies)(c, acc, &mut n),
            F::GetVariableDependencies => {
                let mut count = 0;
                // the count is asked for in a state where it is legal
                let helper = Instance3::in_state(a, State::StepMode);
                assert_eq!((a.n_dependencies)(helper.c, acc, &mut count), OK);
                let (mut d, mut e) = (vec![0usize; count], vec![0usize; count]);
                let (mut v, mut k) = (vec![0u32; count], vec![0 as c_int; count]);
                (a.dependencies)(
                    c,
                    acc,
                    d.as_mut_ptr(),
                    v.as_mut_ptr(),
                    e.as_mut_ptr(),
                    k.as_mut_ptr(),
                    count,
                )
            }
            F::GetFMUState => {
                let st = (a.get_state)(c, &mut p);
                if !p.is_null() {
                    assert_eq!((a.free_state)(c, &mut p), OK);
                }
                st
            }
            F::SetFMUState => (a.set_state)(c, state),
            F::FreeFMUState => (a.free_state)(c, &mut p),
            F::SerializedFMUStateSize => (a.state_size)(c, state, &mut n),
            F::SerializeFMUState => (a.serialize)(c, state, buf.as_mut_ptr(), buf.len()),
            F::DeserializeFMUState => {
                let helper = Instance3::in_state(a, State::StepMode);
                let mut size = 0;
                assert_eq!((a.state_size)(helper.c, state, &mut size), OK);
                assert_eq!(
                    (a.serialize)(helper.c, state, buf.as_mut_ptr(), buf.len()),
                    OK
                );
                let st = (a.deserialize)(c, buf.as_ptr(), size, &mut p);
                if !p.is_null() {
                    assert_eq!((a.free_state)(helper.c, &mut p), OK);
                }
                st
            }
            F::GetDirectionalDerivative => (a.directional)(c, &acc, 1, &eta, 1, &1.0, 1, &mut r, 1),
            F::GetAdjointDerivative => (a.adjoint)(c, &acc, 1, &eta, 1, &1.0, 1, &mut r, 1),
            F::EnterConfigurationMode => (a.enter_configuration_mode)(c),
            F::ExitConfigurationMode => (a.exit_configuration_mode)(c),
            F::GetIntervalDecimal => (a.get_interval_decimal)(c, nv, 0, &mut r, &mut kind),
            F::GetIntervalFraction => {
                (a.get_interval_fraction)(c, nv, 0, &mut u64a, &mut u64b, &mut kind)
            }
            F::GetShiftDecimal => (a.get_shift_decimal)(c, nv, 0, &mut r),
            F::GetShiftFraction => (a.get_shift_fraction)(c, nv, 0, &mut u64a, &mut u64b),
            F::SetIntervalDecimal => (a.set_interval_decimal)(c, nv, 0, &r),
            F::SetIntervalFraction => (a.set_interval_fraction)(c, nv, 0, &u64a, &u64b),
            F::SetShiftDecimal => (a.set_shift_decimal)(c, nv, 0, &r),
            F::SetShiftFraction => (a.set_shift_fraction)(c, nv, 0, &u64a, &u64b),
            F::EvaluateDiscreteStates => (a.evaluate_discrete_states)(c),
            F::UpdateDiscreteStates => {
                let mut f = [false; 5];
                let [f0, f1, f2, f3, f4] = &mut f;
                (a.update_discrete_states)(c, f0, f1, f2, f3, f4, &mut r)
            }
            F::EnterContinuousTimeMode => (a.enter_continuous_time_mode)(c),
            F::CompletedIntegratorStep => {
                let mut e = false;
                (a.completed_integrator_step)(c, true, &mut b, &mut e)
            }
            F::SetTime => (a.set_time)(c, 0.0),
            F::SetContinuousStates => (a.set_continuous_states)(c, x.as_ptr(), x.len()),
            F::GetContinuousStateDerivatives => (a.get_derivatives)(c, x.as_mut_ptr(), x.len()),
            F::GetEventIndicators => (a.get_event_indicators)(c, &mut r, 0),
            F::GetContinuousStates => (a.get_continuous_states)(c, x.as_mut_ptr(), x.len()),
            F::GetNominalsOfContinuousStates => (a.get_nominals)(c, x.as_mut_ptr(), x.len()),
            F::GetNumberOfEventIndicators => (a.n_event_indicators)(c, &mut n),
            F::GetNumberOfContinuousStates => (a.n_continuous_states)(c, &mut n),
            F::EnterStepMode => (a.enter_step_mode)(c),
            F::GetOutputDerivatives => (a.get_output_derivatives)(c, &acc, 1, &1, &mut r, 1),
            F::DoStep => i.step(0.0, 1e-3),
            F::ActivateModelPartition => {
                u += 1;
                (a.activate_model_partition)(c, u, 0.0)
            }
        }
    }
}
