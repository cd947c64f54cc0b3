//! What the C ABIs of both FMI layers (`fmi2::abi`, `fmi3::abi`) share: the one place
//! that catches panics, the one place handles are created and the one place they are
//! destroyed, and the checks that turn a host's pointer and length into a slice. With
//! the two `abi` modules these are the only places with `unsafe`.

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::fmi::FmiError;

/// A C string of `s` (an interior NUL, which C cannot carry, becomes a space).
pub(crate) fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

/// The one place a handle is created: an instance or a saved state leaves Rust here.
pub(crate) fn into_handle<T>(b: Box<T>) -> *mut c_void {
    Box::into_raw(b).cast()
}

/// The one place a handle is destroyed.
///
/// # Safety
/// `p` must come from [`into_handle`] with the same `T` and not have been freed.
pub(crate) unsafe fn from_handle<T>(p: *mut c_void) -> Box<T> {
    // SAFETY: guaranteed by the caller.
    unsafe { Box::from_raw(p.cast::<T>()) }
}

/// The one place that catches panics: `None` if `body` panicked.
pub(crate) fn guarded<R>(body: impl FnOnce() -> R) -> Option<R> {
    catch_unwind(AssertUnwindSafe(body)).ok()
}

/// # Safety
/// `p` must be NULL or point to `n` readable `T`.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], FmiError> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(FmiError(format!("{what} is NULL but its length is {n}")));
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(FmiError(format!("length {n} of {what} is impossible")));
    }
    // SAFETY: non-null, length checked against the address space; readable by contract.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// # Safety
/// `p` must be NULL or point to `n` writable `T`.
pub(crate) unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], FmiError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(FmiError(format!("{what} is NULL but its length is {n}")));
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(FmiError(format!("length {n} of {what} is impossible")));
    }
    // SAFETY: as for `slice`, writable by contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// # Safety
/// `p` must be NULL or point to a writable `T`.
pub(crate) unsafe fn out<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, FmiError> {
    if p.is_null() {
        return Err(FmiError(format!("{what} is NULL")));
    }
    // SAFETY: non-null and writable by contract.
    Ok(unsafe { &mut *p })
}

/// `fmi2Error` / `fmi3Error`: the same value in both standards.
pub(crate) const ERROR: c_int = 3;
/// `fmi2Fatal` / `fmi3Fatal`.
pub(crate) const FATAL: c_int = 4;

/// An instance as the shared guard ([`dispatch`]) sees it: each FMI layer says how it
/// logs, when a function is refused and what an error does to its state machine.
pub(crate) trait Guarded {
    /// The layer's functions.
    type Function: Copy;
    /// The C name of `f`, for log lines.
    fn c_name(f: Self::Function) -> String;
    /// Whether the layer logs calls now (looked at on every call, inline).
    fn logs_calls(&self) -> bool;
    /// Logs the call (only called when [`Self::logs_calls`]).
    fn log_call(&self, f: Self::Function);
    /// Whether the state machine allows `f` now (a table lookup, inline on every call).
    fn allowed(&self, f: Self::Function) -> bool;
    /// Why `f` may not be called now (only called when it is not [`Self::allowed`]).
    fn refusal(&self, f: Self::Function) -> String;
    /// A refused or failed call: logs `message` as an error and enters the Error state
    /// (Fatal stays Fatal).
    fn fail(&mut self, message: &str);
    /// A panic: enters the Fatal state and logs `message`.
    fn fatal(&mut self, message: &str);
}

/// Runs `body` for `f` on `inst` when the state machine allows it, under the one panic
/// guard, and turns its error into `ERROR` plus a log line (and the Error state), a
/// panic into `FATAL` (and the Fatal state).
pub(crate) fn dispatch<G: Guarded>(
    inst: &mut G,
    f: G::Function,
    body: impl FnOnce(&mut G) -> Result<c_int, FmiError>,
) -> c_int {
    // the two checks every call makes stay inline; what they lead to (a log line, a
    // refusal's message) is built out of line, only when needed
    if inst.logs_calls() {
        log_call(inst, f);
    }
    if !inst.allowed(f) {
        refuse(inst, f);
        return ERROR;
    }
    match guarded(|| body(&mut *inst)) {
        Some(Ok(status)) => status,
        Some(Err(e)) => {
            inst.fail(&format!("{}: {e}", G::c_name(f)));
            ERROR
        }
        None => {
            inst.fatal(&format!("{}: internal error (panic)", G::c_name(f)));
            FATAL
        }
    }
}

#[cold]
#[inline(never)]
fn log_call<G: Guarded>(inst: &G, f: G::Function) {
    inst.log_call(f);
}

#[cold]
#[inline(never)]
fn refuse<G: Guarded>(inst: &mut G, f: G::Function) {
    let why = inst.refusal(f);
    inst.fail(&why);
}

/// A saved FMU state: the encoded bytes (pointer-free by construction) and the magic of
/// the layer that made it.
pub(crate) struct SavedState {
    magic: u64,
    pub(crate) bytes: Vec<u8>,
}

/// The saved state behind the handle `s`, when it carries `magic`.
///
/// # Safety
/// `s` must be NULL or a live handle from [`store_state`].
pub(crate) unsafe fn saved_state<'a>(
    s: *mut c_void,
    magic: u64,
    foreign: &str,
) -> Result<&'a mut SavedState, FmiError> {
    if s.is_null() {
        return Err(FmiError("the FMU state is NULL".into()));
    }
    // SAFETY: non-null handles are live SavedStates by the caller's contract; the magic
    // catches some use-after-free and foreign pointers.
    let st = unsafe { &mut *s.cast::<SavedState>() };
    if st.magic != magic {
        return Err(FmiError(foreign.into()));
    }
    Ok(st)
}

/// Stores `bytes` in the state `*slot` points to, or in a new one when it is NULL.
///
/// # Safety
/// `*slot` must be NULL or a live handle from this function with the same `magic`.
pub(crate) unsafe fn store_state(
    slot: &mut *mut c_void,
    magic: u64,
    foreign: &str,
    bytes: Vec<u8>,
) -> Result<(), FmiError> {
    if slot.is_null() {
        *slot = into_handle(Box::new(SavedState { magic, bytes }));
    } else {
        // SAFETY: forwarded contract.
        unsafe { saved_state(*slot, magic, foreign) }?.bytes = bytes;
    }
    Ok(())
}

/// Frees the state `*slot` points to (NULL is ignored) and sets it to NULL.
///
/// # Safety
/// `*slot` must be NULL or a live handle from [`store_state`], invalid afterwards.
pub(crate) unsafe fn free_state(
    slot: &mut *mut c_void,
    magic: u64,
    foreign: &str,
) -> Result<(), FmiError> {
    if slot.is_null() {
        return Ok(());
    }
    // SAFETY: forwarded contract; the magic is cleared before the memory goes.
    unsafe {
        saved_state(*slot, magic, foreign)?.magic = 0;
        drop(from_handle::<SavedState>(*slot));
    }
    *slot = std::ptr::null_mut();
    Ok(())
}

/// The log categories named by the host's `n` strings at `names`, as positions in the
/// declared categories.
///
/// # Safety
/// `names` must be NULL or point to `n` pointers, each NULL or a NUL-terminated string.
pub(crate) unsafe fn log_categories(
    names: *const *const c_char,
    n: usize,
) -> Result<Vec<usize>, FmiError> {
    // SAFETY: forwarded contract.
    let names = unsafe { slice(names, n, "categories") }?;
    let mut chosen = Vec::with_capacity(names.len());
    for name in names {
        if name.is_null() {
            return Err(FmiError("a category name is NULL".into()));
        }
        // SAFETY: a non-null name is a NUL-terminated string by contract.
        let name = unsafe { CStr::from_ptr(*name) }.to_string_lossy();
        chosen.push(crate::fmi::names::category_index(&name)?);
    }
    Ok(chosen)
}
