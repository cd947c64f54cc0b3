//! The FMI 3.0 C ABI: every function of the standard's fmi3Functions.h, each written
//! out in full so that cbindgen sees it, each body going through `with_instance` (or the
//! shared panic guard for the four functions without an instance). With `fmi2::abi`
//! and `crate::c_abi` this is the only code with `unsafe`.
//!
//! Handles (instances and saved FMU states) are created by `into_handle` and destroyed
//! by `from_handle` (`crate::c_abi`, shared with the FMI 2.0 ABI, as are the panic guard
//! `dispatch` and the saved states), nowhere else. FMI 3.0's logger is not variadic:
//! the message is passed as a plain string, never as a format.
#![allow(non_snake_case, non_camel_case_types)]

use std::ffi::{CStr, CString, c_char, c_int, c_void};

use crate::c_abi::{
    Guarded, c_string, dispatch, free_state, from_handle, guarded, into_handle, log_categories,
    out, slice, slice_mut, store_state,
};
use crate::fmi::FmiError;
use crate::fmi::variables::LOG_CATEGORIES;
use crate::fmi3::frame::{decode_state, same_interface};
use crate::fmi3::machine::{Function, Interface, State};
use crate::fmi3::model::Model;

/// `fmi3Instance`: an instance handle.
pub type fmi3Instance = *mut c_void;
/// `fmi3InstanceEnvironment`: the host's pointer passed back to its callbacks.
pub type fmi3InstanceEnvironment = *mut c_void;
/// `fmi3FMUState`: a saved-state handle.
pub type fmi3FMUState = *mut c_void;
/// `fmi3ValueReference`.
pub type fmi3ValueReference = u32;
/// `fmi3Float32`.
pub type fmi3Float32 = f32;
/// `fmi3Float64`.
pub type fmi3Float64 = f64;
/// `fmi3Int8`.
pub type fmi3Int8 = i8;
/// `fmi3UInt8`.
pub type fmi3UInt8 = u8;
/// `fmi3Int16`.
pub type fmi3Int16 = i16;
/// `fmi3UInt16`.
pub type fmi3UInt16 = u16;
/// `fmi3Int32`.
pub type fmi3Int32 = i32;
/// `fmi3UInt32`.
pub type fmi3UInt32 = u32;
/// `fmi3Int64`.
pub type fmi3Int64 = i64;
/// `fmi3UInt64`.
pub type fmi3UInt64 = u64;
/// `fmi3Boolean` (C `bool`).
pub type fmi3Boolean = bool;
/// `fmi3Char`.
pub type fmi3Char = c_char;
/// `fmi3String`.
pub type fmi3String = *const fmi3Char;
/// `fmi3Byte`.
pub type fmi3Byte = u8;
/// `fmi3Binary`.
pub type fmi3Binary = *const fmi3Byte;
/// `fmi3Clock` (C `bool`).
pub type fmi3Clock = bool;
/// `fmi3Status` (a C enum: OK 0, Warning 1, Discard 2, Error 3, Fatal 4).
pub type fmi3Status = c_int;
/// `fmi3DependencyKind` (a C enum: Independent 0, Constant 1, Fixed 2, Tunable 3,
/// Discrete 4, Dependent 5).
pub type fmi3DependencyKind = c_int;
/// `fmi3IntervalQualifier` (a C enum).
pub type fmi3IntervalQualifier = c_int;
/// `fmi3LogMessageCallback`: not variadic in FMI 3.0.
pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String)>;
/// `fmi3ClockUpdateCallback` (Scheduled Execution, not offered).
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
/// `fmi3IntermediateUpdateCallback` (not used: `providesIntermediateUpdate = false`).
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;
/// `fmi3LockPreemptionCallback` (Scheduled Execution, not offered).
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
/// `fmi3UnlockPreemptionCallback` (Scheduled Execution, not offered).
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;

const OK: fmi3Status = 0;
const ERROR: fmi3Status = crate::c_abi::ERROR;
const FATAL: fmi3Status = crate::c_abi::FATAL;
const DEPENDENT: fmi3DependencyKind = 5;
const LOG_ERROR: usize = 0;
const LOG_CALLS: usize = 2;
const LOG_INFO: usize = 3;
const INSTANCE_MAGIC: u64 = 0x7261_696c_7269_6433;
const STATE_MAGIC: u64 = 0x7374_6174_6533_7272;

/// One instance: host callbacks, logging switches, state machine, model.
struct Instance {
    magic: u64,
    logger: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    category_names: Vec<CString>,
    categories: [bool; LOG_CATEGORIES.len()],
    interface: Interface,
    machine: State,
    model: Model,
}

/// Calls the host logger (if any) with `message`.
fn call_logger(
    logger: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: &CStr,
    message: &str,
) {
    if let Some(log) = logger {
        let text = c_string(message);
        // SAFETY: `log` is the host's logger given at instantiation; both strings are
        // valid and NUL-terminated for the duration of the call.
        unsafe { log(env, status, category.as_ptr(), text.as_ptr()) };
    }
}

impl Instance {
    fn log(&self, status: fmi3Status, category: usize, message: &str) {
        if self.categories[category] {
            let cat = &self.category_names[category];
            call_logger(self.logger, self.env, status, cat, message);
        }
    }
}

/// # Safety
/// `c` must be NULL or a live handle from `fmi3InstantiateCoSimulation` or
/// `fmi3InstantiateModelExchange`.
unsafe fn instance<'a>(c: fmi3Instance) -> Option<&'a mut Instance> {
    if c.is_null() {
        return None;
    }
    // SAFETY: non-null handles are live Instances by the caller's contract; the magic
    // catches some use-after-free and foreign pointers.
    let inst = unsafe { &mut *c.cast::<Instance>() };
    (inst.magic == INSTANCE_MAGIC).then_some(inst)
}

/// What a handle that is not one of this layer's states is told.
const FOREIGN_STATE: &str = "the FMU state is not one of this FMU's FMI 3.0 states";

/// # Safety
/// `s` must be NULL or a live handle from this library's FMI 3.0 FMU-state functions.
unsafe fn saved_state<'a>(s: fmi3FMUState) -> Result<&'a mut crate::c_abi::SavedState, FmiError> {
    // SAFETY: forwarded contract.
    unsafe { crate::c_abi::saved_state(s, STATE_MAGIC, FOREIGN_STATE) }
}

impl Guarded for Instance {
    type Function = Function;

    fn c_name(f: Function) -> String {
        f.c_name()
    }

    fn logs_calls(&self) -> bool {
        self.categories[LOG_CALLS]
    }

    fn log_call(&self, f: Function) {
        self.log(OK, LOG_CALLS, &f.c_name());
    }

    fn allowed(&self, f: Function) -> bool {
        f.allowed_in(self.interface, self.machine)
    }

    /// A function railride does not offer, or not in this interface, is refused with
    /// its reason (built only once the inline check has refused it).
    fn refusal(&self, f: Function) -> String {
        f.refusal(self.interface, self.machine)
            .unwrap_or_else(|| format!("{} is not allowed in state {:?}", f.c_name(), self.machine))
    }

    fn fail(&mut self, message: &str) {
        self.log(ERROR, LOG_ERROR, message);
        if self.machine != State::Fatal {
            self.machine = State::Error;
        }
    }

    fn fatal(&mut self, message: &str) {
        self.machine = State::Fatal;
        self.log(FATAL, LOG_ERROR, message);
    }
}

/// Checks the handle and runs `body` through the shared guard ([`dispatch`]: the state
/// machine, the panic guard, errors as `fmi3Error` plus a log line and the Error state).
///
/// # Safety
/// `c` must be NULL or a live handle from `fmi3InstantiateCoSimulation` or
/// `fmi3InstantiateModelExchange`.
unsafe fn with_instance(
    c: fmi3Instance,
    f: Function,
    body: impl FnOnce(&mut Instance) -> Result<fmi3Status, FmiError>,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    match unsafe { instance(c) } {
        Some(inst) => dispatch(inst, f, body),
        None => ERROR,
    }
}

/// A function railride does not offer: refused with its reason, in every state.
///
/// # Safety
/// `c` must be NULL or a live instance.
unsafe fn refuse(c: fmi3Instance, f: Function) -> fmi3Status {
    debug_assert!(f.unsupported().is_some(), "{f:?} is offered");
    // SAFETY: forwarded contract; the state check refuses before the body runs.
    unsafe {
        with_instance(c, f, |_| {
            Err(FmiError(f.unsupported().unwrap_or("not offered").into()))
        })
    }
}

/// FMI 3.0 arrays of scalars: as many values as value references.
fn scalars(n_vr: usize, n_values: usize) -> Result<(), FmiError> {
    if n_vr == n_values {
        Ok(())
    } else {
        Err(FmiError(format!(
            "nValues = {n_values} does not match nValueReferences = {n_vr}: every railride \
             variable is a scalar"
        )))
    }
}

/// A getter or setter of a base type railride has no variables of (`kind`, e.g.
/// "Int8"): only an empty call succeeds.
fn none_of(vrs: &[fmi3ValueReference], kind: &str) -> Result<fmi3Status, FmiError> {
    // "an Int8", "a UInt8" (a you-int)
    let article = if kind.starts_with(['A', 'E', 'I', 'O']) {
        "an"
    } else {
        "a"
    };
    match vrs.first() {
        None => Ok(OK),
        Some(vr) => Err(FmiError(format!(
            "value reference {vr} is not {article} {kind} variable: this FMU has no {kind} \
             variables"
        ))),
    }
}

// The exported functions.
mod common;
mod cosim;
mod derivatives;
mod model_exchange;
mod state;
mod unsupported;
mod values;
