//! What railride offers in neither interface, refused with the reason in a log line and
//! fmi3Error, in every state: Configuration Mode (no structural parameters), clocks and
//! their intervals and shifts, the evaluation of clocked discrete states and Scheduled
//! Execution. Each is written out so that every function of fmi3Functions.h is
//! exported; none reads its arguments.

use super::*;

/// Not offered: railride has no structural parameters.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::EnterConfigurationMode) }
}

/// Not offered: railride has no structural parameters.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::ExitConfigurationMode) }
}

/// Not offered: railride has no clocks.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    intervals: *mut fmi3Float64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (value_references, n_value_references, intervals, qualifiers);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::GetIntervalDecimal) }
}

/// Not offered: railride has no clocks.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetIntervalFraction(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (
        value_references,
        n_value_references,
        counters,
        resolutions,
        qualifiers,
    );
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::GetIntervalFraction) }
}

/// Not offered: railride has no clocks.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    shifts: *mut fmi3Float64,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (value_references, n_value_references, shifts);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::GetShiftDecimal) }
}

/// Not offered: railride has no clocks.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetShiftFraction(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (value_references, n_value_references, counters, resolutions);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::GetShiftFraction) }
}

/// Not offered: railride has no clocks.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    intervals: *const fmi3Float64,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (value_references, n_value_references, intervals);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::SetIntervalDecimal) }
}

/// Not offered: railride has no clocks.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetIntervalFraction(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (value_references, n_value_references, counters, resolutions);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::SetIntervalFraction) }
}

/// Not offered: railride has no clocks.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetShiftDecimal(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    shifts: *const fmi3Float64,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (value_references, n_value_references, shifts);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::SetShiftDecimal) }
}

/// Not offered: railride has no clocks.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetShiftFraction(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (value_references, n_value_references, counters, resolutions);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::SetShiftFraction) }
}

/// Not offered: railride has no clocks.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::EvaluateDiscreteStates) }
}

/// Not offered: scheduled Execution is not offered.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    clock_reference: fmi3ValueReference,
    activation_time: fmi3Float64,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (clock_reference, activation_time);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::ActivateModelPartition) }
}
