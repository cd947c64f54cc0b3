//! The Model Exchange functions: modes, time, continuous states, derivatives, event
//! indicators (there are none) and nominals. The host integrates the states; the coach
//! gives the exact derivatives ([`crate::coach::continuous`]).

use super::*;

use crate::fmi::continuous::{check_ni, check_nx};

/// From continuous-time mode (or event mode) to event mode.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::EnterEventMode, |comp| {
            comp.machine = State::EventMode;
            Ok(OK)
        })
    }
}

/// Handles the event at the current time: closes a 5 s comfort block that ends now
/// (its integrals restart at zero: `valuesOfContinuousStatesChanged`), records the
/// profile's leading input, and gives the next time event (the block's end).
///
/// # Safety
/// `c` must be NULL or a live instance; `event_info` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    event_info: *mut fmi2EventInfo,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::NewDiscreteStates, |comp| {
            let info = out(event_info, "fmi2eventInfo")?;
            let update = comp.model.event_update()?;
            *info = fmi2EventInfo {
                newDiscreteStatesNeeded: 0,
                terminateSimulation: 0,
                nominalsOfContinuousStatesChanged: 0,
                valuesOfContinuousStatesChanged: fmi2Boolean::from(update.states_changed),
                nextEventTimeDefined: 1,
                nextEventTime: update.next_time_event_s,
            };
            Ok(OK)
        })
    }
}

/// From event mode to continuous-time mode.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::EnterContinuousTimeMode, |comp| {
            comp.machine = State::ContinuousTimeMode;
            Ok(OK)
        })
    }
}

/// The host accepted a step at the current time and states: the profile records its
/// leading input, the random rail may forget what lies behind the rear axle.
/// `enterEventMode` is set when the host went past a block end without stopping there.
///
/// # Safety
/// `c` must be NULL or a live instance; the two flags NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    no_set_fmu_state_prior_to_current_point: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    // not used by this FMU: no_set_fmu_state_prior_to_current_point
    let _ = no_set_fmu_state_prior_to_current_point;
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::CompletedIntegratorStep, |comp| {
            let event = out(enter_event_mode, "enterEventMode")?;
            let terminate = out(terminate_simulation, "terminateSimulation")?;
            let needed = comp.model.completed_integrator_step()?;
            *event = fmi2Boolean::from(needed);
            *terminate = 0;
            Ok(OK)
        })
    }
}

/// Sets the time (not before the last completed integrator step or event).
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::SetTime, |comp| {
            comp.model.set_time(time)?;
            Ok(OK)
        })
    }
}

/// Sets the `nx` continuous states (all finite; checked before any is stored).
///
/// # Safety
/// `c` must be NULL or a live instance; `x` NULL or of length `nx`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::SetContinuousStates, |comp| {
            check_nx(nx, "nx")?;
            comp.model.set_continuous_states(slice(x, nx, "x")?)?;
            Ok(OK)
        })
    }
}

/// The derivatives of the `nx` continuous states at the current time, states and inputs.
///
/// # Safety
/// `c` must be NULL or a live instance; `derivatives` NULL or of length `nx`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetDerivatives, |comp| {
            check_nx(nx, "nx")?;
            comp.model
                .derivatives(slice_mut(derivatives, nx, "derivatives")?)?;
            Ok(OK)
        })
    }
}

/// The FMU has no event indicators: only `ni` = 0 succeeds.
///
/// # Safety
/// `c` must be NULL or a live instance; `event_indicators` NULL or of length `ni`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    event_indicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    // not used by this FMU: event_indicators (there are none to write)
    let _ = event_indicators;
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetEventIndicators, |_| {
            check_ni(ni, "ni")?;
            Ok(OK)
        })
    }
}

/// The `nx` continuous states (before the run, those of the static equilibrium).
///
/// # Safety
/// `c` must be NULL or a live instance; `x` NULL or of length `nx`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetContinuousStates, |comp| {
            check_nx(nx, "nx")?;
            comp.model.continuous_states(slice_mut(x, nx, "x")?)?;
            Ok(OK)
        })
    }
}

/// The nominal values of the `nx` continuous states (their rms in a reference ride,
/// rounded to a power of ten; fixed once the vehicle is).
///
/// # Safety
/// `c` must be NULL or a live instance; `x_nominal` NULL or of length `nx`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetNominalsOfContinuousStates, |comp| {
            check_nx(nx, "nx")?;
            comp.model
                .nominals(slice_mut(x_nominal, nx, "x_nominal")?)?;
            Ok(OK)
        })
    }
}
