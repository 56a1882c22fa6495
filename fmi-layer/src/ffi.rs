//! What both standards' C functions share: the pointer helpers that turn C data into Rust
//! data, the [`Component`] an instance pointer points to, its [`free_instance`], and
//! [`guarded`], which every call on an instance goes through (null check,
//! calling-sequence check, [`crate::quiet_panic::catch`]: a panic becomes fatal with its
//! message and place, on the importer's logger only, and the move
//! to the error or fatal state after the call). With [`crate::fmi2::ffi`] and
//! [`crate::fmi3::ffi`] the layer's only places with `unsafe`.

// The helpers take the importer's pointers as the C functions received them: FMI's contract on
// every argument, not Rust's, is what makes them valid (as for the C functions themselves).
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use crate::fmu::{CallingSequence, Fmu};
use crate::saved_states::SavedStates;
use crate::{LogCategory, Status, fault_injection};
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

/// What an instance pointer of either standard points to: the instance, with what its C
/// functions keep for the importer between calls.
pub struct Component<F: Fmu> {
    pub instance: F,
    /// Keeps the strings of the last get-string call alive until the next call, as FMI asks.
    pub strings: Vec<CString>,
    /// The FMU states this instance handed out and has not freed (freed with it).
    pub states: SavedStates<F::State>,
}

impl<F: Fmu> Component<F> {
    /// `instance` as the pointer an instantiate function returns (a leaked `Box`).
    pub fn into_pointer(instance: F) -> *mut c_void {
        let component = Box::new(Component {
            instance,
            strings: Vec::new(),
            states: SavedStates::default(),
        });
        Box::into_raw(component) as *mut c_void
    }
}

/// Frees the instance at `c` (null: nothing), with the FMU states it still holds.
///
/// `c` must be null or a pointer [`Component::into_pointer`] returned for `F` that the importer
/// hands back once, here, and never uses again.
pub fn free_instance<F: Fmu>(c: *mut c_void) {
    if c.is_null() {
        return;
    }
    // SAFETY: as the contract above, which is FMI's for a free-instance call: a leaked
    // Box<Component<F>>, handed back once. Dropping it frees the FMU states it still holds
    // (unless the test-only fault forgets them, for the leak check).
    let mut component = unsafe { Box::from_raw(c as *mut Component<F>) };
    if fault_injection::injected(fault_injection::KEEP_STATES_AT_FREE_INSTANCE) {
        std::mem::forget(std::mem::take(&mut component.states));
    }
    // A panic in a destructor must not cross the C boundary.
    let _ = crate::quiet_panic::catch(move || drop(component));
}

/// Runs `body` for the component at `c`, a call of the calling sequence `C`: null check,
/// calling-sequence check for `call`, panic catching, and the move to the error or fatal state
/// after the call.
///
/// `c` must be null or a pointer that [`Component::into_pointer`] returned for `F` and that is
/// not yet freed, used by one thread at a time: the FMI contract of every instance argument.
pub fn guarded<F: CallingSequence<C>, C>(
    c: *mut c_void,
    call: C,
    function: &str,
    body: impl FnOnce(&mut Component<F>) -> Status,
) -> Status {
    if c.is_null() {
        // No instance, so no logger to tell.
        return Status::Error;
    }
    // SAFETY: a non-null instance pointer is, by the FMI contract, a pointer the
    // instantiate function returned (a leaked Box<Component<F>>) and not yet freed, used by
    // one thread at a time.
    let component = unsafe { &mut *(c as *mut Component<F>) };
    let result =
        crate::quiet_panic::catch(|| match component.instance.check_call(call, function) {
            Ok(()) => body(component),
            Err(status) => status,
        });
    let status = match result {
        Ok(status) => status,
        Err(panic) => {
            component.instance.log(
                Status::Fatal,
                LogCategory::StatusFatal,
                &format!(
                    "{function}: internal error (panic: {panic}); the instance cannot continue"
                ),
            );
            Status::Fatal
        }
    };
    component.instance.after_call(status);
    status
}

/// The importer's environment pointer, carried into the logger closure.
pub struct Environment(pub *mut c_void);

// SAFETY: the pointer is never dereferenced by the FMU; it is only handed back to the
// importer's logger, which FMI requires to accept it from whichever thread drives the instance.
unsafe impl Send for Environment {}

/// The FMU-state out-parameter of a get-, free- or deserialize-state call as a reference.
pub fn state_slot<'a>(pointer: *mut *mut c_void) -> Option<&'a mut *mut c_void> {
    // SAFETY: FMI requires a non-null out-parameter to point to an FMU state pointer the
    // importer owns, valid for the call.
    unsafe { pointer.as_mut() }
}

/// The body of a set-debug-logging call (`function`) on `instance`: the `n` category names
/// at `categories` read, each checked.
pub fn set_debug_logging<F: Fmu>(
    instance: &mut F,
    function: &str,
    logging_on: bool,
    categories: *const *const c_char,
    n: usize,
) -> Status {
    let Some(pointers) = input_slice(categories, n) else {
        return instance.error(&null_argument_message(function, "categories"));
    };
    let mut names = Vec::with_capacity(pointers.len());
    for p in pointers {
        match read_string(*p) {
            Some(name) => names.push(name),
            None => {
                return instance.error(&format!(
                    "{function}: a category is null or not UTF-8 (allowed: the LogCategories of \
                     modelDescription.xml)"
                ));
            }
        }
    }
    instance.set_debug_logging(logging_on, &names)
}

/// The message of a null pointer argument.
pub fn null_argument_message(function: &str, argument: &str) -> String {
    format!("{function}: argument {argument} is a null pointer (allowed: a valid pointer)")
}
