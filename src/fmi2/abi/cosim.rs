//! The co-simulation functions: input ramps, output derivatives, stepping, status.

use super::*;

/// Sets first derivatives of inputs: the inputs are ramps over the following steps
/// (exact first-order hold). Higher orders are rejected.
///
/// # Safety
/// `c` must be NULL or a live instance; the arrays NULL or of length `nvr`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::SetRealInputDerivatives, |comp| {
            let vrs = slice(vr, nvr, "vr")?;
            let orders = slice(order, nvr, "order")?;
            let values = slice(value, nvr, "value")?;
            comp.model.set_input_derivatives(vrs, orders, values)?;
            Ok(OK)
        })
    }
}

/// First time derivatives of outputs at the current communication point.
///
/// # Safety
/// `c` must be NULL or a live instance; the arrays NULL or of length `nvr`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetRealOutputDerivatives, |comp| {
            let vrs = slice(vr, nvr, "vr")?;
            let orders = slice(order, nvr, "order")?;
            let values = slice_mut(value, nvr, "value")?;
            comp.model.output_derivatives(vrs, orders, values)?;
            Ok(OK)
        })
    }
}

/// One exact communication step from `current_communication_point` (which must be the
/// instance's time) over `communication_step_size` seconds.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    // not used by this FMU: no_set_fmu_state_prior_to_current_point
    let _ = no_set_fmu_state_prior_to_current_point;
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::DoStep, |comp| {
            comp.model
                .do_step(current_communication_point, communication_step_size)?;
            Ok(OK)
        })
    }
}

/// Steps are synchronous, so there is never a step to cancel: legal only in
/// StepInProgress, which is never entered.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe { with_component(c, Function::CancelStep, |_| Ok(OK)) }
}

fn not_available(kind: fmi2StatusKind, what: &str) -> Result<fmi2Status, FmiError> {
    Err(FmiError(format!(
        "status kind {kind} is not available from {what}: steps are synchronous"
    )))
}

/// fmi2DoStepStatus: the status of the last step (always fmi2OK).
///
/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetStatus, |_| {
            if s != 0 {
                return not_available(s, "fmi2GetStatus");
            }
            *out(value, "value")? = OK;
            Ok(OK)
        })
    }
}

/// fmi2LastSuccessfulTime: the instance's time.
///
/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetRealStatus, |comp| {
            if s != 2 {
                return not_available(s, "fmi2GetRealStatus");
            }
            *out(value, "value")? = comp.model.time_s();
            Ok(OK)
        })
    }
}

/// No integer status exists.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // not used by this FMU: value
    let _ = value;
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetIntegerStatus, |_| {
            not_available(s, "fmi2GetIntegerStatus")
        })
    }
}

/// fmi2Terminated: whether the slave wants to end the simulation (never).
///
/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetBooleanStatus, |_| {
            if s != 3 {
                return not_available(s, "fmi2GetBooleanStatus");
            }
            *out(value, "value")? = 0;
            Ok(OK)
        })
    }
}

/// fmi2PendingStatus: there is never a pending step.
///
/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetStringStatus, |_| {
            if s != 1 {
                return not_available(s, "fmi2GetStringStatus");
            }
            *out(value, "value")? = c"no asynchronous step is pending".as_ptr();
            Ok(DISCARD)
        })
    }
}
