//! The common FMI 3.0 functions: version, logging, instances, initialization,
//! termination and reset.

use super::*;
use crate::fmi::variables::instantiation_token as token;

/// Returns "3.0".
///
/// # Safety
/// Always safe; `unsafe` only for a uniform ABI.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// Switches logging categories on or off (all of them when `n_categories` is 0).
///
/// # Safety
/// `instance` must be NULL or a live instance; `categories` must be NULL or point to
/// `n_categories` NUL-terminated strings.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetDebugLogging, |inst| {
            let chosen = log_categories(categories, n_categories)?;
            if chosen.is_empty() {
                inst.categories = [logging_on; LOG_CATEGORIES.len()];
            }
            for i in chosen {
                inst.categories[i] = logging_on;
            }
            Ok(OK)
        })
    }
}

/// Creates a Model Exchange instance: the host integrates the coach's 42 continuous
/// states; NULL (with a log line when a logger is given) when the instantiation token
/// does not match or the instance name is missing.
///
/// # Safety
/// Every pointer must be NULL or valid as the FMI 3.0 standard describes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    // not used by this FMU: resource_path, visible
    let _ = (resource_path, visible);
    guarded(|| {
        let fail = |msg: &str| {
            call_logger(
                log_message,
                instance_environment,
                ERROR,
                c"logStatusError",
                &format!("fmi3InstantiateModelExchange: {msg}"),
            );
            std::ptr::null_mut()
        };
        // SAFETY: forwarded contract.
        if let Err(msg) = unsafe { check_name_and_token(instance_name, instantiation_token) } {
            return fail(&msg);
        }
        new_instance(
            Interface::ModelExchange,
            logging_on,
            instance_environment,
            log_message,
        )
    })
    .unwrap_or(std::ptr::null_mut())
}

/// The instance name must be given and the instantiation token be this FMU's.
///
/// # Safety
/// Each pointer must be NULL or a NUL-terminated string.
unsafe fn check_name_and_token(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
) -> Result<(), String> {
    if instance_name.is_null() {
        return Err("instanceName is NULL".into());
    }
    let expected = token();
    let given = if instantiation_token.is_null() {
        None
    } else {
        // SAFETY: a non-null token is a NUL-terminated string by contract.
        Some(
            unsafe { CStr::from_ptr(instantiation_token) }
                .to_string_lossy()
                .into_owned(),
        )
    };
    if given.as_deref() != Some(expected.as_str()) {
        return Err(format!(
            "instantiationToken {} does not match this FMU's {expected}",
            given.as_deref().unwrap_or("(null)")
        ));
    }
    Ok(())
}

/// A new instance of `interface` at its start values, as a handle.
fn new_instance(
    interface: Interface,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    logger: fmi3LogMessageCallback,
) -> fmi3Instance {
    let mut categories = [logging_on; LOG_CATEGORIES.len()];
    categories[LOG_ERROR] = true;
    into_handle(Box::new(Instance {
        magic: INSTANCE_MAGIC,
        logger,
        env,
        category_names: LOG_CATEGORIES.iter().map(|(n, _)| c_string(n)).collect(),
        categories,
        interface,
        machine: State::Instantiated,
        model: Model::of(interface),
    }))
}

/// Creates a Co-Simulation instance; NULL (with a log line when a logger is given) when
/// the instantiation token does not match, an argument is missing or the host asks for
/// Event Mode or intermediate variables, which railride does not offer.
///
/// # Safety
/// Every pointer must be NULL or valid as the FMI 3.0 standard describes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    early_return_allowed: fmi3Boolean,
    required_intermediate_variables: *const fmi3ValueReference,
    n_required_intermediate_variables: usize,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    // not used by this FMU: resource_path, visible, the intermediate variables (none can
    // be asked for) and the callback; a step never returns early, so allowing it is moot
    let _ = (
        resource_path,
        visible,
        early_return_allowed,
        required_intermediate_variables,
        intermediate_update,
    );
    guarded(|| {
        let fail = |msg: &str| {
            call_logger(
                log_message,
                instance_environment,
                ERROR,
                c"logStatusError",
                &format!("fmi3InstantiateCoSimulation: {msg}"),
            );
            std::ptr::null_mut()
        };
        // SAFETY: forwarded contract.
        if let Err(msg) = unsafe { check_name_and_token(instance_name, instantiation_token) } {
            return fail(&msg);
        }
        if event_mode_used {
            return fail(
                "eventModeUsed = true, but railride has no Event Mode (hasEventMode = false)",
            );
        }
        if n_required_intermediate_variables > 0 {
            return fail(&format!(
                "{n_required_intermediate_variables} required intermediate variables, but \
                 railride provides no intermediate update (providesIntermediateUpdate = false)"
            ));
        }
        new_instance(
            Interface::CoSimulation,
            logging_on,
            instance_environment,
            log_message,
        )
    })
    .unwrap_or(std::ptr::null_mut())
}

/// Scheduled Execution is not offered: returns NULL after a log line.
///
/// # Safety
/// Every pointer must be NULL or valid as the FMI 3.0 standard describes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    instance_environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    clock_update: fmi3ClockUpdateCallback,
    lock_preemption: fmi3LockPreemptionCallback,
    unlock_preemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    // not used by this function: it refuses whatever it is given
    let _ = (
        instance_name,
        instantiation_token,
        resource_path,
        visible,
        logging_on,
        clock_update,
        lock_preemption,
        unlock_preemption,
    );
    guarded(|| {
        call_logger(
            log_message,
            instance_environment,
            ERROR,
            c"logStatusError",
            "fmi3InstantiateScheduledExecution: railride offers no Scheduled Execution \
             (its modelDescription.xml has no <ScheduledExecution>)",
        );
    });
    std::ptr::null_mut()
}

/// Frees an instance (NULL is ignored).
///
/// # Safety
/// `instance` must be NULL or a live instance, which is invalid afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    // SAFETY: forwarded contract.
    let Some(inst) = (unsafe { super::instance(instance) }) else {
        return;
    };
    inst.log(OK, LOG_CALLS, "fmi3FreeInstance");
    inst.magic = 0;
    guarded(|| {
        // SAFETY: a live Instance handle, freed exactly once (the magic is cleared).
        drop(unsafe { from_handle::<Instance>(instance) });
    });
}

/// Enters initialization mode with the experiment's start and, optionally, a stop time
/// that steps must not pass. The tolerance is not used: every step is exact.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::EnterInitializationMode, |inst| {
            let stop = stop_time_defined.then_some(stop_time);
            inst.model.enter_initialization(start_time, stop)?;
            if tolerance_defined {
                let msg = format!(
                    "fmi3EnterInitializationMode: tolerance {tolerance} is not used: every \
                     step is exact"
                );
                inst.log(OK, LOG_INFO, &msg);
            }
            inst.machine = State::InitializationMode;
            Ok(OK)
        })
    }
}

/// Checks the parameters as a whole and starts at rest under the current inputs; a
/// Co-Simulation instance is then in Step Mode (it has no Event Mode), a Model Exchange
/// one in Event Mode.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::ExitInitializationMode, |inst| {
            inst.model.exit_initialization()?;
            inst.machine = match inst.interface {
                Interface::CoSimulation => State::StepMode,
                Interface::ModelExchange => State::EventMode,
            };
            Ok(OK)
        })
    }
}

/// Ends the simulation; values stay readable.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::Terminate, |inst| {
            inst.machine = State::Terminated;
            Ok(OK)
        })
    }
}

/// Back to the state after instantiation, every variable at its start value.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::Reset, |inst| {
            inst.model = Model::of(inst.interface);
            inst.machine = State::Instantiated;
            Ok(OK)
        })
    }
}
