//! Saving, restoring and (de)serializing FMU states. A state object holds the encoded
//! bytes of the coach's state ([`crate::coach::CoachState`] framed by
//! [`crate::fmi2::model`]), so in-memory and serialized states share one checked format.

use super::*;

/// Saves the instance into `*fmu_state` (a new state when it is NULL, else reused).
///
/// # Safety
/// `c` must be NULL or a live instance; `fmu_state` NULL or pointing to NULL or to a
/// live state of this library.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::GetFMUstate, |comp| {
            let slot = out(fmu_state, "FMUstate")?;
            let bytes = comp.model.save(comp.machine);
            store_state(slot, STATE_MAGIC, FOREIGN_STATE, bytes)?;
            Ok(OK)
        })
    }
}

/// Restores a saved state (also one saved by another instance, or after an error).
///
/// # Safety
/// `c` must be NULL or a live instance; `fmu_state` NULL or a live state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, fmu_state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::SetFMUstate, |comp| {
            comp.machine = comp.model.restore(&saved_state(fmu_state)?.bytes)?;
            Ok(OK)
        })
    }
}

/// Frees `*fmu_state` and sets it to NULL (NULL is ignored).
///
/// # Safety
/// `c` must be NULL or a live instance; `fmu_state` NULL or pointing to NULL or to a
/// live state, which is invalid afterwards.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::FreeFMUstate, |_| {
            free_state(out(fmu_state, "FMUstate")?, STATE_MAGIC, FOREIGN_STATE)?;
            Ok(OK)
        })
    }
}

/// The number of bytes of a serialized state.
///
/// # Safety
/// `c` must be NULL or a live instance; `fmu_state` a live state; `size` NULL or
/// writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::SerializedFMUstateSize, |_| {
            let n = saved_state(fmu_state)?.bytes.len();
            *out(size, "size")? = n;
            Ok(OK)
        })
    }
}

/// Writes a state into `serialized_state` of `size` bytes (at least the serialized size).
///
/// # Safety
/// `c` must be NULL or a live instance; `fmu_state` a live state; `serialized_state`
/// NULL or `size` writable bytes.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::SerializeFMUstate, |_| {
            let bytes = &saved_state(fmu_state)?.bytes;
            if size < bytes.len() {
                return Err(FmiError(format!(
                    "size = {size} is not allowed: the serialized state has {} bytes",
                    bytes.len()
                )));
            }
            let dest = slice_mut(serialized_state, bytes.len(), "serializedState")?;
            for (d, b) in dest.iter_mut().zip(bytes.iter()) {
                *d = *b as fmi2Byte;
            }
            Ok(OK)
        })
    }
}

/// Reads a serialized state into `*fmu_state` after checking all of it; corrupt,
/// truncated or foreign data are rejected and nothing is created or changed.
///
/// # Safety
/// `c` must be NULL or a live instance; `serialized_state` NULL or `size` readable
/// bytes; `fmu_state` NULL or pointing to NULL or to a live state.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_component(c, Function::DeSerializeFMUstate, |comp| {
            let src = slice(serialized_state, size, "serializedState")?;
            // c_char is i8 on x86_64 and u8 on aarch64: its byte either way, no cast lint.
            let bytes: Vec<u8> = src.iter().map(|b| b.to_ne_bytes()[0]).collect();
            let (_, _, interface) = decode_state(&bytes)?;
            same_interface(interface, comp.interface)?;
            store_state(
                out(fmu_state, "FMUstate")?,
                STATE_MAGIC,
                FOREIGN_STATE,
                bytes,
            )?;
            Ok(OK)
        })
    }
}
