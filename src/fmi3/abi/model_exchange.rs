//! The Model Exchange functions: modes, time, continuous states, derivatives, event
//! indicators (there are none) and nominals. The host integrates the states; the coach
//! gives the exact derivatives ([`crate::coach::continuous`]). The checks (vector
//! lengths) and the dispatch are FMI 2.0 Model Exchange's (`crate::fmi::continuous`,
//! `crate::fmi::model`): only the names and the out-parameters are FMI 3.0's.

use super::*;

use crate::coach::N_CONTINUOUS_STATES;
use crate::fmi::continuous::{N_EVENT_INDICATORS, check_ni, check_nx};

/// From continuous-time mode (or event mode) to event mode.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::EnterEventMode, |inst| {
            inst.machine = State::EventMode;
            Ok(OK)
        })
    }
}

/// Handles the event at the current time: closes a 5 s comfort block that ends now
/// (its integrals restart at zero: `valuesOfContinuousStatesChanged`), records the
/// profile's leading input, and gives the next time event (the block's end).
///
/// # Safety
/// `instance` must be NULL or a live instance; the six out-pointers NULL or writable.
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
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::UpdateDiscreteStates, |inst| {
            let again = out(discrete_states_need_update, "discreteStatesNeedUpdate")?;
            let terminate = out(terminate_simulation, "terminateSimulation")?;
            let nominals = out(
                nominals_of_continuous_states_changed,
                "nominalsOfContinuousStatesChanged",
            )?;
            let values = out(
                values_of_continuous_states_changed,
                "valuesOfContinuousStatesChanged",
            )?;
            let defined = out(next_event_time_defined, "nextEventTimeDefined")?;
            let next = out(next_event_time, "nextEventTime")?;
            let update = inst.model.event_update()?;
            *again = false;
            *terminate = false;
            *nominals = false;
            *values = update.states_changed;
            *defined = true;
            *next = update.next_time_event_s;
            Ok(OK)
        })
    }
}

/// From event mode to continuous-time mode.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::EnterContinuousTimeMode, |inst| {
            inst.machine = State::ContinuousTimeMode;
            Ok(OK)
        })
    }
}

/// The host accepted a step at the current time and states: the profile records its
/// leading input, the random rail may forget what lies behind the rear axle.
/// `enterEventMode` is set when the host went past a block end without stopping there.
///
/// # Safety
/// `instance` must be NULL or a live instance; the two flags NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    no_set_fmu_state_prior_to_current_point: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    // not used by this FMU: no_set_fmu_state_prior_to_current_point
    let _ = no_set_fmu_state_prior_to_current_point;
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::CompletedIntegratorStep, |inst| {
            let event = out(enter_event_mode, "enterEventMode")?;
            let terminate = out(terminate_simulation, "terminateSimulation")?;
            *event = inst.model.completed_integrator_step()?;
            *terminate = false;
            Ok(OK)
        })
    }
}

/// Sets the time (not before the last completed integrator step or event).
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetTime, |inst| {
            inst.model.set_time(time)?;
            Ok(OK)
        })
    }
}

/// Sets the `n_continuous_states` continuous states (all finite; checked before any is
/// stored).
///
/// # Safety
/// `instance` must be NULL or a live instance; `continuous_states` NULL or of length
/// `n_continuous_states`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuous_states: *const fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetContinuousStates, |inst| {
            check_nx(n_continuous_states, "nContinuousStates")?;
            let x = slice(continuous_states, n_continuous_states, "continuousStates")?;
            inst.model.set_continuous_states(x)?;
            Ok(OK)
        })
    }
}

/// The derivatives of the continuous states at the current time, states and inputs.
///
/// # Safety
/// `instance` must be NULL or a live instance; `derivatives` NULL or of length
/// `n_continuous_states`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetContinuousStateDerivatives, |inst| {
            check_nx(n_continuous_states, "nContinuousStates")?;
            let dx = slice_mut(derivatives, n_continuous_states, "derivatives")?;
            inst.model.derivatives(dx)?;
            Ok(OK)
        })
    }
}

/// The FMU has no event indicators: only `n_event_indicators` = 0 succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `event_indicators` NULL or of length
/// `n_event_indicators`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    event_indicators: *mut fmi3Float64,
    n_event_indicators: usize,
) -> fmi3Status {
    // not used by this FMU: event_indicators (there are none to write)
    let _ = event_indicators;
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetEventIndicators, |_| {
            check_ni(n_event_indicators, "nEventIndicators")?;
            Ok(OK)
        })
    }
}

/// The continuous states (before the run, those of the static equilibrium).
///
/// # Safety
/// `instance` must be NULL or a live instance; `continuous_states` NULL or of length
/// `n_continuous_states`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuous_states: *mut fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetContinuousStates, |inst| {
            check_nx(n_continuous_states, "nContinuousStates")?;
            let x = slice_mut(continuous_states, n_continuous_states, "continuousStates")?;
            inst.model.continuous_states(x)?;
            Ok(OK)
        })
    }
}

/// The nominal values of the continuous states (their rms in a reference ride, rounded
/// to a power of ten; fixed once the vehicle is).
///
/// # Safety
/// `instance` must be NULL or a live instance; `nominals` NULL or of length
/// `n_continuous_states`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    n_continuous_states: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetNominalsOfContinuousStates, |inst| {
            check_nx(n_continuous_states, "nContinuousStates")?;
            let x = slice_mut(nominals, n_continuous_states, "nominals")?;
            inst.model.nominals(x)?;
            Ok(OK)
        })
    }
}

/// Writes the number of event indicators: 0 (the events are time events).
///
/// # Safety
/// `instance` must be NULL or a live instance; `n_event_indicators` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    n_event_indicators: *mut usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetNumberOfEventIndicators, |_| {
            *out(n_event_indicators, "nEventIndicators")? = N_EVENT_INDICATORS;
            Ok(OK)
        })
    }
}

/// Writes the number of continuous states: 42.
///
/// # Safety
/// `instance` must be NULL or a live instance; `n_continuous_states` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    n_continuous_states: *mut usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetNumberOfContinuousStates, |_| {
            *out(n_continuous_states, "nContinuousStates")? = N_CONTINUOUS_STATES;
            Ok(OK)
        })
    }
}
