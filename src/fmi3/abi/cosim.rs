//! The Co-Simulation functions: output derivatives and stepping.

use super::*;

/// Not offered: without Event Mode, fmi3ExitInitializationMode enters Step Mode itself.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::EnterStepMode) }
}

/// First time derivatives of outputs at the current communication point (order 1).
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` and `orders` NULL or
/// of length `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetOutputDerivatives, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            let orders = slice(orders, n_value_references, "orders")?;
            let values = slice_mut(values, n_values, "values")?;
            inst.model.output_derivatives(vrs, orders, values)?;
            Ok(OK)
        })
    }
}

/// One exact communication step from `current_communication_point` (which must be the
/// instance's time) over `communication_step_size` seconds, for inputs held over the
/// step. It never needs event handling, never asks to terminate and never returns
/// early, so `*last_successful_time` is the end of the step.
///
/// # Safety
/// `instance` must be NULL or a live instance; the four output pointers NULL or
/// writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    // not used by this FMU: no_set_fmu_state_prior_to_current_point
    let _ = no_set_fmu_state_prior_to_current_point;
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::DoStep, |inst| {
            let event = out(event_handling_needed, "eventHandlingNeeded")?;
            let terminate = out(terminate_simulation, "terminateSimulation")?;
            let early = out(early_return, "earlyReturn")?;
            let last = out(last_successful_time, "lastSuccessfulTime")?;
            inst.model
                .do_step(current_communication_point, communication_step_size)?;
            *event = false;
            *terminate = false;
            *early = false;
            *last = inst.model.time_s();
            Ok(OK)
        })
    }
}
