//! Getting and setting variable values: Float64 (the Reals), Int32 (`track.seed`),
//! Int64 (the Enumeration `track.source`, as FMI 3.0 accesses enumerations); the other
//! base types have no variables, so only empty calls succeed; clocks are not offered.

use super::*;
use crate::fmi::variables::VarType;

/// No Float32 variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFloat32(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Float32,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetFloat32, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not written: there is nothing to read
            let _ = (values, inst);
            none_of(vrs, "Float32")
        })
    }
}

/// Reads Float64 variables (every Real of the table); outputs come from the coach brought up to date.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetFloat64, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            let values = slice_mut(values, n_values, "values")?;
            inst.model.get_float64(vrs, values)?;
            Ok(OK)
        })
    }
}

/// No Int8 variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetInt8(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Int8,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetInt8, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not written: there is nothing to read
            let _ = (values, inst);
            none_of(vrs, "Int8")
        })
    }
}

/// No UInt8 variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetUInt8(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3UInt8,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetUInt8, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not written: there is nothing to read
            let _ = (values, inst);
            none_of(vrs, "UInt8")
        })
    }
}

/// No Int16 variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetInt16(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Int16,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetInt16, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not written: there is nothing to read
            let _ = (values, inst);
            none_of(vrs, "Int16")
        })
    }
}

/// No UInt16 variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetUInt16(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3UInt16,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetUInt16, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not written: there is nothing to read
            let _ = (values, inst);
            none_of(vrs, "UInt16")
        })
    }
}

/// Reads the Int32 variable `track.seed`.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetInt32, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            let values = slice_mut(values, n_values, "values")?;
            inst.model.get_integers(VarType::Integer, vrs, values)?;
            Ok(OK)
        })
    }
}

/// No UInt32 variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetUInt32(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3UInt32,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetUInt32, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not written: there is nothing to read
            let _ = (values, inst);
            none_of(vrs, "UInt32")
        })
    }
}

/// Reads the Enumeration `track.source` (FMI 3.0 reads enumerations as Int64).
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetInt64(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Int64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetInt64, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            let values = slice_mut(values, n_values, "values")?;
            inst.model.get_integers(VarType::Enumeration, vrs, values)?;
            Ok(OK)
        })
    }
}

/// No UInt64 variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetUInt64(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3UInt64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetUInt64, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not written: there is nothing to read
            let _ = (values, inst);
            none_of(vrs, "UInt64")
        })
    }
}

/// No Boolean variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetBoolean, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not written: there is nothing to read
            let _ = (values, inst);
            none_of(vrs, "Boolean")
        })
    }
}

/// No String variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetString, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not written: there is nothing to read
            let _ = (values, inst);
            none_of(vrs, "String")
        })
    }
}

/// No Float32 variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFloat32(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Float32,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetFloat32, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not read: there is nothing to set
            let _ = (values, inst);
            none_of(vrs, "Float32")
        })
    }
}

/// Sets Float64 parameters and inputs; all values are checked before any is stored.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetFloat64, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            let values = slice(values, n_values, "values")?;
            inst.model.set_float64(inst.machine, vrs, values)?;
            Ok(OK)
        })
    }
}

/// No Int8 variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetInt8(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Int8,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetInt8, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not read: there is nothing to set
            let _ = (values, inst);
            none_of(vrs, "Int8")
        })
    }
}

/// No UInt8 variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetUInt8(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3UInt8,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetUInt8, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not read: there is nothing to set
            let _ = (values, inst);
            none_of(vrs, "UInt8")
        })
    }
}

/// No Int16 variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetInt16(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Int16,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetInt16, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not read: there is nothing to set
            let _ = (values, inst);
            none_of(vrs, "Int16")
        })
    }
}

/// No UInt16 variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetUInt16(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3UInt16,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetUInt16, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not read: there is nothing to set
            let _ = (values, inst);
            none_of(vrs, "UInt16")
        })
    }
}

/// Sets the Int32 parameter `track.seed`; all values are checked before any is stored.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetInt32, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            let values = slice(values, n_values, "values")?;
            inst.model
                .set_integers(VarType::Integer, inst.machine, vrs, values)?;
            Ok(OK)
        })
    }
}

/// No UInt32 variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetUInt32(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3UInt32,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetUInt32, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not read: there is nothing to set
            let _ = (values, inst);
            none_of(vrs, "UInt32")
        })
    }
}

/// Sets the Enumeration `track.source` (set as Int64 in FMI 3.0); all values are checked before any is stored.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetInt64(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Int64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetInt64, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            let values = slice(values, n_values, "values")?;
            inst.model
                .set_integers(VarType::Enumeration, inst.machine, vrs, values)?;
            Ok(OK)
        })
    }
}

/// No UInt64 variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetUInt64(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3UInt64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetUInt64, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not read: there is nothing to set
            let _ = (values, inst);
            none_of(vrs, "UInt64")
        })
    }
}

/// No Boolean variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Boolean,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetBoolean, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not read: there is nothing to set
            let _ = (values, inst);
            none_of(vrs, "Boolean")
        })
    }
}

/// No String variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`, `values` NULL or of length `n_values`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetString, |inst| {
            scalars(n_value_references, n_values)?;
            let vrs = slice(value_references, n_value_references, "valueReferences")?;
            // not read: there is nothing to set
            let _ = (values, inst);
            none_of(vrs, "String")
        })
    }
}

/// No Binary variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    value_sizes: *mut usize,
    values: *mut fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    // not written: there is nothing to read
    let _ = (value_sizes, values);
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::GetBinary, |_| {
            scalars(n_value_references, n_values)?;
            none_of(
                slice(value_references, n_value_references, "valueReferences")?,
                "Binary",
            )
        })
    }
}

/// No Binary variables: only an empty call succeeds.
///
/// # Safety
/// `instance` must be NULL or a live instance; `value_references` NULL or of length
/// `n_value_references`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    value_sizes: *const usize,
    values: *const fmi3Binary,
    n_values: usize,
) -> fmi3Status {
    // not read: there is nothing to set
    let _ = (value_sizes, values);
    // SAFETY: forwarded contract.
    unsafe {
        with_instance(instance, Function::SetBinary, |_| {
            scalars(n_value_references, n_values)?;
            none_of(
                slice(value_references, n_value_references, "valueReferences")?,
                "Binary",
            )
        })
    }
}

/// Not offered: railride has no clocks.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *mut fmi3Clock,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (value_references, n_value_references, values);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::GetClock) }
}

/// Not offered: railride has no clocks.
///
/// # Safety
/// `instance` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    value_references: *const fmi3ValueReference,
    n_value_references: usize,
    values: *const fmi3Clock,
) -> fmi3Status {
    // not used: the call is refused
    let _ = (value_references, n_value_references, values);
    // SAFETY: forwarded contract.
    unsafe { refuse(instance, Function::SetClock) }
}
