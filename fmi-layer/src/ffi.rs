//! What every FMI shell's C functions share: the pointer helpers that turn C data into Rust
//! data, and [`guarded`], which every call on an instance goes through (null check,
//! calling-sequence check, [`crate::quiet_panic::catch`]: a panic becomes fatal with its
//! message and place, on the importer's logger only, and the move
//! to the error or fatal state after the call). With [`crate::fmi2::ffi`] the layer's only
//! places with `unsafe`.

// The helpers take the importer's pointers as the C functions received them: FMI's contract on
// every argument, not Rust's, is what makes them valid (as for the C functions themselves).
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use crate::Status;
use std::ffi::{CStr, CString, c_char, c_void};

/// A C string for `text`, with any NUL replaced (messages come from Rust strings).
pub fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

/// Reads a C string argument; `None` for null or non-UTF-8.
pub fn read_string<'a>(text: *const c_char) -> Option<&'a str> {
    if text.is_null() {
        return None;
    }
    // SAFETY: FMI requires string arguments to be NUL-terminated and valid for the call; the
    // borrow does not outlive it.
    unsafe { CStr::from_ptr(text) }.to_str().ok()
}

/// A slice from a C array of `n` elements; empty for `n = 0` whatever the pointer.
pub fn input_slice<'a, T>(pointer: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if pointer.is_null() {
        return None;
    }
    // SAFETY: FMI requires the importer's arrays to hold `n` elements, aligned, valid for the
    // call; the slice does not outlive it.
    Some(unsafe { std::slice::from_raw_parts(pointer, n) })
}

/// A mutable slice over a C output array of `n` elements.
pub fn output_slice<'a, T>(pointer: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if pointer.is_null() {
        return None;
    }
    // SAFETY: as for `input_slice`; the importer owns the array and does not touch it during
    // the call.
    Some(unsafe { std::slice::from_raw_parts_mut(pointer, n) })
}

/// What an FMI instance pointer points to, as [`guarded`] sees it: a component that checks
/// its calling sequence, logs, and moves to the error state.
pub trait Guard {
    /// The calls of the FMI version's calling sequence.
    type Call: Copy;
    /// Checks that `call` (the C function `function`) is allowed now; logs and gives the
    /// status to return if not.
    fn check_call(&self, call: Self::Call, function: &str) -> Result<(), Status>;
    /// Logs `message` as fatal.
    fn log_fatal(&self, message: &str);
    /// Moves to the error or fatal state after a call returned `status`.
    fn after_call(&mut self, status: Status);
}

/// Runs `body` for the component at `c`: null check, calling-sequence check for `call`, panic
/// catching, and the move to the error or fatal state after the call.
///
/// `c` must be null or a pointer that the shell's instantiate function returned (a leaked
/// `Box<C>`) and that is not yet freed, used by one thread at a time: the FMI contract of
/// every instance argument.
pub fn guarded<C: Guard>(
    c: *mut c_void,
    call: C::Call,
    function: &str,
    body: impl FnOnce(&mut C) -> Status,
) -> Status {
    if c.is_null() {
        // No instance, so no logger to tell.
        return Status::Error;
    }
    // SAFETY: a non-null instance pointer is, by the FMI contract, a pointer the
    // instantiate function returned (a leaked Box<C>) and not yet freed, used by one thread at
    // a time.
    let component = unsafe { &mut *(c as *mut C) };
    let result = crate::quiet_panic::catch(|| match component.check_call(call, function) {
        Ok(()) => body(component),
        Err(status) => status,
    });
    let status = match result {
        Ok(status) => status,
        Err(panic) => {
            component.log_fatal(&format!(
                "{function}: internal error (panic: {panic}); the instance cannot continue"
            ));
            Status::Fatal
        }
    };
    component.after_call(status);
    status
}

/// The message of a null pointer argument.
pub fn null_argument_message(function: &str, argument: &str) -> String {
    format!("{function}: argument {argument} is a null pointer (allowed: a valid pointer)")
}
