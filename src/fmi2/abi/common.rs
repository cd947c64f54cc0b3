//! The common FMI 2.0 functions: inquiry, instances, logging, initialization, getters
//! and setters.

use super::*;

/// Returns "default": the standard types of fmi2TypesPlatform.h.
///
/// # Safety
/// Always safe; `unsafe` only for a uniform ABI.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// Returns "2.0".
///
/// # Safety
/// Always safe; `unsafe` only for a uniform ABI.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// Switches logging categories on or off (all of them when `n_categories` is 0).
///
/// # Safety
/// `c` must be NULL or a live instance; `categories` must be NULL or point to
/// `n_categories` NUL-terminated strings.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::SetDebugLogging, |comp| {
            let chosen = log_categories(categories, n_categories)?;
            let on = logging_on != 0;
            if chosen.is_empty() {
                comp.categories = [on; LOG_CATEGORIES.len()];
            }
            for i in chosen {
                comp.categories[i] = on;
            }
            Ok(OK)
        })
    }
}

/// Creates a Model Exchange (`fmuType` 0) or Co-Simulation (1) instance; NULL (with a
/// log line when possible) when the GUID or the FMU type do not match or an argument is
/// missing.
///
/// # Safety
/// Every pointer must be NULL or valid as the FMI 2.0 standard describes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    // not used by this FMU: fmu_resource_location, visible
    let _ = (fmu_resource_location, visible);
    guarded(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null and a valid struct by contract.
        let callbacks = unsafe { &*functions };
        let (logger, env) = (callbacks.logger, callbacks.componentEnvironment);
        let name = if instance_name.is_null() {
            None
        } else {
            // SAFETY: a non-null instance name is a NUL-terminated string by contract.
            Some(unsafe { CStr::from_ptr(instance_name) }.to_owned())
        };
        let shown = name.clone().unwrap_or_else(|| c"(null)".to_owned());
        let fail = |msg: &str| {
            call_logger(logger, env, &shown, ERROR, c"logStatusError", msg);
            std::ptr::null_mut()
        };
        if logger.is_none() {
            return std::ptr::null_mut();
        }
        let Some(name) = name else {
            return fail("fmi2Instantiate: instanceName is NULL");
        };
        let interface = match fmu_type {
            MODEL_EXCHANGE => Interface::ModelExchange,
            CO_SIMULATION => Interface::CoSimulation,
            other => {
                return fail(&format!(
                    "fmi2Instantiate: fmuType {other} is not supported: railride offers \
                     fmi2ModelExchange = 0 and fmi2CoSimulation = 1"
                ));
            }
        };
        let expected = guid();
        let given = if fmu_guid.is_null() {
            None
        } else {
            // SAFETY: a non-null GUID is a NUL-terminated string by contract.
            Some(
                unsafe { CStr::from_ptr(fmu_guid) }
                    .to_string_lossy()
                    .into_owned(),
            )
        };
        if given.as_deref() != Some(expected.as_str()) {
            return fail(&format!(
                "fmi2Instantiate: GUID {} does not match this FMU's {expected}",
                given.as_deref().unwrap_or("(null)")
            ));
        }
        let on = logging_on != 0;
        let mut categories = [on; LOG_CATEGORIES.len()];
        categories[LOG_ERROR] = true;
        into_handle(Box::new(Component {
            magic: COMPONENT_MAGIC,
            name,
            logger,
            env,
            category_names: LOG_CATEGORIES.iter().map(|(n, _)| c_string(n)).collect(),
            categories,
            interface,
            machine: State::Instantiated,
            model: Model::of(interface),
        }))
    })
    .unwrap_or(std::ptr::null_mut())
}

/// Frees an instance (NULL is ignored).
///
/// # Safety
/// `c` must be NULL or a live instance, which is invalid afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: forwarded contract.
    let Some(comp) = (unsafe { component(c) }) else {
        return;
    };
    comp.log(OK, LOG_CALLS, "fmi2FreeInstance");
    if !Function::FreeInstance.allowed_in(comp.interface, comp.machine) {
        let msg = format!(
            "fmi2FreeInstance is not allowed in state {:?}",
            comp.machine
        );
        comp.log(ERROR, LOG_ERROR, &msg);
        return;
    }
    comp.magic = 0;
    guarded(|| {
        // SAFETY: a live Component handle, freed exactly once (the magic is cleared).
        drop(unsafe { from_handle::<Component>(c) });
    });
}

/// Sets the start time and, optionally, a stop time that steps must not pass.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::SetupExperiment, |comp| {
            let stop = (stop_time_defined != 0).then_some(stop_time);
            comp.model.setup_experiment(start_time, stop)?;
            // FMI 2.0 lets a co-simulation FMU ignore the tolerance: a note, not a warning
            // (a master counts fmi2Warning lines as something to act on)
            if tolerance_defined != 0 {
                let msg = format!(
                    "fmi2SetupExperiment: tolerance {tolerance} is not used: every step is exact"
                );
                comp.log(OK, LOG_INFO, &msg);
            }
            Ok(OK)
        })
    }
}

/// Enters initialization mode.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::EnterInitializationMode, |comp| {
            comp.model.enter_initialization();
            comp.machine = State::InitializationMode;
            Ok(OK)
        })
    }
}

/// Checks the parameters as a whole and starts at rest under the current inputs; a
/// Model Exchange instance is then in event mode.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::ExitInitializationMode, |comp| {
            comp.model.exit_initialization()?;
            comp.machine = match comp.interface {
                Interface::CoSimulation => State::StepComplete,
                Interface::ModelExchange => State::EventMode,
            };
            Ok(OK)
        })
    }
}

/// Ends the simulation; values stay readable.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::Terminate, |comp| {
            comp.machine = State::Terminated;
            Ok(OK)
        })
    }
}

/// Back to the state after fmi2Instantiate, every variable at its start value.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::Reset, |comp| {
            comp.model = Model::of(comp.interface);
            comp.machine = State::Instantiated;
            Ok(OK)
        })
    }
}

/// Reads Real variables.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` and `value` NULL or of length `nvr`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetReal, |comp| {
            let vrs = slice(vr, nvr, "vr")?;
            let values = slice_mut(value, nvr, "value")?;
            comp.model.get_real(vrs, values)?;
            Ok(OK)
        })
    }
}

/// Reads the Integer and Enumeration variables (`track.source`, `track.seed`).
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` and `value` NULL or of length `nvr`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetInteger, |comp| {
            let vrs = slice(vr, nvr, "vr")?;
            let values = slice_mut(value, nvr, "value")?;
            comp.model.get_integer(vrs, values)?;
            Ok(OK)
        })
    }
}

/// No Boolean variables: only nvr = 0 succeeds.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` NULL or of length `nvr`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // not used by this FMU: value
    let _ = value;
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetBoolean, |_| {
            only_reals(slice(vr, nvr, "vr")?, " Boolean")
        })
    }
}

/// No String variables: only nvr = 0 succeeds.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` NULL or of length `nvr`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // not used by this FMU: value
    let _ = value;
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetString, |_| {
            only_reals(slice(vr, nvr, "vr")?, " String")
        })
    }
}

/// Sets Real parameters and inputs; all values are checked before any is stored.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` and `value` NULL or of length `nvr`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::SetReal, |comp| {
            let vrs = slice(vr, nvr, "vr")?;
            let values = slice(value, nvr, "value")?;
            comp.model.set_real(comp.machine, vrs, values)?;
            Ok(OK)
        })
    }
}

/// Sets the Integer and Enumeration parameters (`track.source`, `track.seed`); all
/// values are checked before any is stored.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` and `value` NULL or of length `nvr`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::SetInteger, |comp| {
            let vrs = slice(vr, nvr, "vr")?;
            let values = slice(value, nvr, "value")?;
            comp.model.set_integer(comp.machine, vrs, values)?;
            Ok(OK)
        })
    }
}

/// No Boolean variables: only nvr = 0 succeeds.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` NULL or of length `nvr`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // not used by this FMU: value
    let _ = value;
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::SetBoolean, |_| {
            only_reals(slice(vr, nvr, "vr")?, " Boolean")
        })
    }
}

/// No String variables: only nvr = 0 succeeds.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` NULL or of length `nvr`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // not used by this FMU: value
    let _ = value;
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::SetString, |_| {
            only_reals(slice(vr, nvr, "vr")?, " String")
        })
    }
}

/// Exact partial derivatives of outputs (unknowns) with respect to inputs (knowns).
///
/// # Safety
/// `c` must be NULL or a live instance; the arrays NULL or of the given lengths
/// (`dv_known` of `n_known`, `dv_unknown` of `n_unknown`).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    v_unknown_ref: *const fmi2ValueReference,
    n_unknown: usize,
    v_known_ref: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetDirectionalDerivative, |comp| {
            let unknowns = slice(v_unknown_ref, n_unknown, "vUnknown_ref")?;
            let knowns = slice(v_known_ref, n_known, "vKnown_ref")?;
            let seeds = slice(dv_known, n_known, "dvKnown")?;
            let result = slice_mut(dv_unknown, n_unknown, "dvUnknown")?;
            comp.model
                .directional_derivative(unknowns, knowns, seeds, result)?;
            Ok(OK)
        })
    }
}
