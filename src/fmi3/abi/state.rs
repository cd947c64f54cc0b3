//! Saving, restoring and (de)serializing FMU states. A state object holds the encoded
//! bytes of the coach's state ([`crate::coach::CoachState`] framed by
//! `fmi3/frame.rs`), so in-memory and serialized states share one checked format.

use super::*;

/// Saves the instance into `*fmu_state` (a new state when it is NULL, else reused).
///
/// # Safety
/// `instance` must be NULL or a live instance; `fmu_state` NULL or pointing to NULL or
/// to a live state of this library.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    fmu_state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetFMUState, |inst| {
            let slot = out(fmu_state, "FMUState")?;
            let bytes = inst.model.save(inst.machine);
            store_state(slot, STATE_MAGIC, FOREIGN_STATE, bytes)?;
            Ok(OK)
        })
    }
}

/// Restores a saved state (also one saved by another instance, or after an error).
///
/// # Safety
/// `instance` must be NULL or a live instance; `fmu_state` NULL or a live state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    fmu_state: fmi3FMUState,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetFMUState, |inst| {
            inst.machine = inst.model.restore(&saved_state(fmu_state)?.bytes)?;
            Ok(OK)
        })
    }
}

/// Frees `*fmu_state` and sets it to NULL (NULL is ignored).
///
/// # Safety
/// `instance` must be NULL or a live instance; `fmu_state` NULL or pointing to NULL or
/// to a live state, which is invalid afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    fmu_state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::FreeFMUState, |_| {
            free_state(out(fmu_state, "FMUState")?, STATE_MAGIC, FOREIGN_STATE)?;
            Ok(OK)
        })
    }
}

/// The number of bytes of a serialized state.
///
/// # Safety
/// `instance` must be NULL or a live instance; `fmu_state` a live state; `size` NULL or
/// writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    fmu_state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SerializedFMUStateSize, |_| {
            let n = saved_state(fmu_state)?.bytes.len();
            *out(size, "size")? = n;
            Ok(OK)
        })
    }
}

/// Writes a state into `serialized_state` of `size` bytes (at least the serialized size).
///
/// # Safety
/// `instance` must be NULL or a live instance; `fmu_state` a live state;
/// `serialized_state` NULL or `size` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    fmu_state: fmi3FMUState,
    serialized_state: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SerializeFMUState, |_| {
            let bytes = &saved_state(fmu_state)?.bytes;
            if size < bytes.len() {
                return Err(FmiError(format!(
                    "size = {size} is not allowed: the serialized state has {} bytes",
                    bytes.len()
                )));
            }
            slice_mut(serialized_state, bytes.len(), "serializedState")?.copy_from_slice(bytes);
            Ok(OK)
        })
    }
}

/// Reads a serialized state into `*fmu_state` after checking all of it; corrupt,
/// truncated or foreign data (an FMI 2.0 state among them) and a state of the other
/// interface (which fmi3SetFMUState would refuse, as FMI 2.0's deserializing does) are
/// rejected and nothing is created or changed.
///
/// # Safety
/// `instance` must be NULL or a live instance; `serialized_state` NULL or `size`
/// readable bytes; `fmu_state` NULL or pointing to NULL or to a live state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serialized_state: *const fmi3Byte,
    size: usize,
    fmu_state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::DeserializeFMUState, |inst| {
            let bytes = slice(serialized_state, size, "serializedState")?.to_vec();
            let (_, _, interface) = decode_state(&bytes)?;
            same_interface(interface, inst.interface)?;
            store_state(
                out(fmu_state, "FMUState")?,
                STATE_MAGIC,
                FOREIGN_STATE,
                bytes,
            )?;
            Ok(OK)
        })
    }
}
