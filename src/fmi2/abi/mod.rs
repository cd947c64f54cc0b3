//! The C ABI: the 44 FMI 2.0 functions (common, Co-Simulation and Model Exchange), each
//! written out in full so that cbindgen sees it, each body going through
//! `with_component` (or `guarded` for the three functions without an instance). This is
//! the only module with `unsafe`.
//!
//! Handles (instances and saved FMU states) are created by `into_handle` and destroyed
//! by `from_handle` (in `crate::c_abi`, shared with the FMI 3.0 ABI, as are the panic
//! guard `dispatch` and the saved states), nowhere else. The host's variadic logger is
//! always called with
//! the format `"%s"` and the message as its argument.
#![allow(non_snake_case, non_camel_case_types)]

use std::ffi::{CStr, CString, c_char, c_int, c_uint, c_void};

use crate::c_abi::{
    Guarded, c_string, dispatch, free_state, from_handle, guarded, into_handle, log_categories,
    out, slice, slice_mut, store_state,
};

use crate::fmi::FmiError;
use crate::fmi::variables::{LOG_CATEGORIES, guid};
use crate::fmi2::frame::{decode_state, same_interface};
use crate::fmi2::machine::{Function, Interface, State};
use crate::fmi2::model::Model;

/// `fmi2Component`: an instance handle.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the host's pointer passed back to its callbacks.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: a saved-state handle.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type fmi2Real = f64;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean` (0 false, otherwise true).
pub type fmi2Boolean = c_int;
/// `fmi2Char`.
pub type fmi2Char = c_char;
/// `fmi2String`.
pub type fmi2String = *const fmi2Char;
/// `fmi2Byte`.
pub type fmi2Byte = c_char;
/// `fmi2Status` (a C enum: OK 0, Warning 1, Discard 2, Error 3, Fatal 4, Pending 5).
pub type fmi2Status = c_int;
/// `fmi2Type` (ModelExchange 0, CoSimulation 1); an int, so any value a host passes is
/// representable.
pub type fmi2Type = c_int;
/// `fmi2StatusKind` (DoStepStatus 0, PendingStatus 1, LastSuccessfulTime 2, Terminated 3).
pub type fmi2StatusKind = c_int;
/// `fmi2CallbackLogger`: variadic, printf-like.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;

/// `fmi2EventInfo`: what fmi2NewDiscreteStates reports.
#[repr(C)]
pub struct fmi2EventInfo {
    /// Another fmi2NewDiscreteStates is needed (never: one call settles everything).
    pub newDiscreteStatesNeeded: fmi2Boolean,
    /// The FMU wants the simulation to end (never).
    pub terminateSimulation: fmi2Boolean,
    /// The nominals changed (never: they depend on fixed parameters only).
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    /// The states changed (a comfort block closed and its integrals restarted at zero).
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    /// `nextEventTime` is defined (always: the end of the current 5 s block).
    pub nextEventTimeDefined: fmi2Boolean,
    /// The next time event \[s\].
    pub nextEventTime: fmi2Real,
}

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct fmi2CallbackFunctions {
    /// Message sink.
    pub logger: fmi2CallbackLogger,
    /// Not used (the FMU allocates with Rust's allocator).
    pub allocateMemory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// Not used.
    pub freeMemory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// Not used (steps are synchronous).
    pub stepFinished: Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>,
    /// Passed back to the logger.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

const OK: fmi2Status = 0;
const DISCARD: fmi2Status = 2;
const ERROR: fmi2Status = crate::c_abi::ERROR;
const FATAL: fmi2Status = crate::c_abi::FATAL;
const MODEL_EXCHANGE: fmi2Type = 0;
const CO_SIMULATION: fmi2Type = 1;
const LOG_ERROR: usize = 0;
const LOG_CALLS: usize = 2;
const LOG_INFO: usize = 3;
const COMPONENT_MAGIC: u64 = 0x7261_696c_7269_6465;
const STATE_MAGIC: u64 = 0x7374_6174_6532_7272;

/// One instance: host callbacks, logging switches, state machine, model.
struct Component {
    magic: u64,
    name: CString,
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    category_names: Vec<CString>,
    categories: [bool; LOG_CATEGORIES.len()],
    interface: Interface,
    machine: State,
    model: Model,
}

/// Calls the host logger with "%s" and `message`.
fn call_logger(
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: &CStr,
    status: fmi2Status,
    category: &CStr,
    message: &str,
) {
    if let Some(log) = logger {
        let text = c_string(message);
        // SAFETY: `log` is the host's logger from fmi2CallbackFunctions; every pointer
        // is a valid NUL-terminated string that outlives the call, and the format "%s"
        // consumes exactly the one string argument given.
        unsafe {
            log(
                env,
                name.as_ptr(),
                status,
                category.as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            )
        };
    }
}

impl Component {
    fn log(&self, status: fmi2Status, category: usize, message: &str) {
        if self.categories[category] {
            let cat = &self.category_names[category];
            call_logger(self.logger, self.env, &self.name, status, cat, message);
        }
    }
}

/// # Safety
/// `c` must be NULL or a live handle from `fmi2Instantiate`.
unsafe fn component<'a>(c: fmi2Component) -> Option<&'a mut Component> {
    if c.is_null() {
        return None;
    }
    // SAFETY: non-null handles are live Components by the caller's contract; the magic
    // catches some use-after-free and foreign pointers.
    let comp = unsafe { &mut *c.cast::<Component>() };
    (comp.magic == COMPONENT_MAGIC).then_some(comp)
}

/// What a handle that is not one of this layer's states is told.
const FOREIGN_STATE: &str = "the FMU state is not one of this FMU's states";

/// # Safety
/// `s` must be NULL or a live handle from this library's FMU-state functions.
unsafe fn saved_state<'a>(s: fmi2FMUstate) -> Result<&'a mut crate::c_abi::SavedState, FmiError> {
    // SAFETY: forwarded contract.
    unsafe { crate::c_abi::saved_state(s, STATE_MAGIC, FOREIGN_STATE) }
}

impl Guarded for Component {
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

    fn refusal(&self, f: Function) -> String {
        format!("{} is not allowed in state {:?}", f.c_name(), self.machine)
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

/// Checks the handle and the state machine, runs `body` under the panic guard and turns
/// its error into `fmi2Error` plus a log line (and the Error state).
///
/// # Safety
/// `c` must be NULL or a live handle from `fmi2Instantiate`.
unsafe fn with_component(
    c: fmi2Component,
    f: Function,
    body: impl FnOnce(&mut Component) -> Result<fmi2Status, FmiError>,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    match unsafe { component(c) } {
        Some(comp) => dispatch(comp, f, body),
        None => ERROR,
    }
}

fn only_reals(vrs: &[fmi2ValueReference], kind: &str) -> Result<fmi2Status, FmiError> {
    match vrs.first() {
        None => Ok(OK),
        Some(vr) => Err(FmiError(format!(
            "value reference {vr} is not a{kind} variable: this FMU has no{kind} variables"
        ))),
    }
}

// The exported functions: the common ones, the co-simulation ones and the model
// exchange ones.
mod common;
mod cosim;
mod model_exchange;
mod state;
