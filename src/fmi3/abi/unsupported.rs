//! What railride does not offer, refused with the reason in a log line and fmi3Error,
//! in every state: Configuration Mode (no structural parameters), clocks and their
//! intervals and shifts, Event Mode and discrete-state updates (`hasEventMode =
//! false`), the Model Exchange functions (no `<ModelExchange>` yet) and Scheduled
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

/// Not offered: railride has no Event Mode.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::EvaluateDiscreteStates) }
}

/// Not offered: railride has no Event Mode.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_of_continuous_states_changed: *mut fmi3Boolean,
    values_of_continuous_states_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (
        discrete_states_need_update,
        terminate_simulation,
        nominals_of_continuous_states_changed,
        values_of_continuous_states_changed,
        next_event_time_defined,
        next_event_time,
    );
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::UpdateDiscreteStates) }
}

/// Not offered: model Exchange is not offered.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::EnterContinuousTimeMode) }
}

/// Not offered: model Exchange is not offered.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (
        no_set_fmu_state_prior_to_current_point,
        enter_event_mode,
        terminate_simulation,
    );
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::CompletedIntegratorStep) }
}

/// Not offered: model Exchange is not offered.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    // not used: the call is refused
    let _ = time;
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::SetTime) }
}

/// Not offered: model Exchange is not offered.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuous_states: *const fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (continuous_states, n_continuous_states);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::SetContinuousStates) }
}

/// Not offered: model Exchange is not offered.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (derivatives, n_continuous_states);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::GetContinuousStateDerivatives) }
}

/// Not offered: model Exchange is not offered.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    event_indicators: *mut fmi3Float64,
    n_event_indicators: usize,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (event_indicators, n_event_indicators);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::GetEventIndicators) }
}

/// Not offered: model Exchange is not offered.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuous_states: *mut fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (continuous_states, n_continuous_states);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::GetContinuousStates) }
}

/// Not offered: model Exchange is not offered.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (nominals, n_continuous_states);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::GetNominalsOfContinuousStates) }
}

/// Not offered: model Exchange is not offered.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    n_event_indicators: *mut usize,
) -> fmi3Status {
    // not used: the call is refused
    let _ = n_event_indicators;
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::GetNumberOfEventIndicators) }
}

/// Not offered: model Exchange is not offered.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    n_continuous_states: *mut usize,
) -> fmi3Status {
    // not used: the call is refused
    let _ = n_continuous_states;
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::GetNumberOfContinuousStates) }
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
