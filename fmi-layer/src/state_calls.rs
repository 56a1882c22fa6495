//! The FMU-state functions' bodies, the same in FMI 2.0 and 3.0 once each standard's C function
//! has checked its instance and read its pointers: get, set, free, size, serialize and
//! deserialize, over any [`Fmu`] and the [`SavedStates`] it handed out.

use crate::Status;
use crate::ffi::null_argument_message;
use crate::fmu::Fmu;
use crate::saved_states::SavedStates;
use std::ffi::c_void;

/// The C names of one standard's state functions and of their state argument, for messages.
pub struct StateFunctions {
    pub get: &'static str,
    pub set: &'static str,
    pub free: &'static str,
    pub size: &'static str,
    pub serialize: &'static str,
    pub deserialize: &'static str,
    /// The state argument's name (`FMUstate` in FMI 2.0, `FMUState` in FMI 3.0).
    pub argument: &'static str,
}

fn null<F: Fmu>(fmu: &F, function: &str, argument: &str) -> Status {
    fmu.error(&null_argument_message(function, argument))
}

/// Get: a copy of the instance's state into `slot` (a new state, or the one it points to
/// overwritten).
pub fn get<F: Fmu>(
    fmu: &F,
    states: &mut SavedStates<F::State>,
    names: &StateFunctions,
    slot: Option<&mut *mut c_void>,
) -> Status {
    let Some(slot) = slot else {
        return null(fmu, names.get, names.argument);
    };
    *slot = states.store(*slot, fmu.get_state());
    Status::Ok
}

/// Set: the instance continues from the state `pointer` names, one it handed out.
pub fn set<F: Fmu>(
    fmu: &mut F,
    states: &SavedStates<F::State>,
    names: &StateFunctions,
    pointer: *mut c_void,
) -> Status {
    match states.get(pointer) {
        Some(saved) => fmu.set_state(saved),
        None => fmu.error(&format!(
            "{}: {} is null or not a state of this instance (allowed: a state from {} or {})",
            names.set, names.argument, names.get, names.deserialize
        )),
    }
}

/// Free: the state `slot` points to, then null there; a null slot or state is nothing to do.
pub fn free<F: Fmu>(
    fmu: &F,
    states: &mut SavedStates<F::State>,
    names: &StateFunctions,
    slot: Option<&mut *mut c_void>,
) -> Status {
    let Some(slot) = slot else {
        return Status::Ok;
    };
    if slot.is_null() {
        return Status::Ok;
    }
    if !states.free(*slot) {
        return fmu.error(&format!(
            "{}: *{} is not a state of this instance (allowed: one from its {} or {}, not yet \
             freed)",
            names.free, names.argument, names.get, names.deserialize
        ));
    }
    *slot = std::ptr::null_mut();
    Status::Ok
}

/// The serialized bytes of the state `pointer` names, for `function`.
fn bytes_of<F: Fmu>(
    fmu: &F,
    states: &SavedStates<F::State>,
    function: &str,
    argument: &str,
    pointer: *mut c_void,
) -> Result<Vec<u8>, Status> {
    states.get(pointer).map(F::serialize_state).ok_or_else(|| {
        fmu.error(&format!(
            "{function}: {argument} is null or not of this instance"
        ))
    })
}

/// Size: the number of bytes the state `pointer` names serializes to, into `out`.
pub fn size<F: Fmu>(
    fmu: &F,
    states: &SavedStates<F::State>,
    names: &StateFunctions,
    pointer: *mut c_void,
    out: Option<&mut [usize]>,
) -> Status {
    let bytes = match bytes_of(fmu, states, names.size, names.argument, pointer) {
        Ok(bytes) => bytes,
        Err(status) => return status,
    };
    let Some(out) = out else {
        return null(fmu, names.size, "size");
    };
    out[0] = bytes.len();
    Status::Ok
}

/// Serialize: the state `pointer` names into the `size` bytes `out` gives for the length it
/// needs, each written by `byte` (the standard's byte type).
pub fn serialize<'a, F: Fmu, B: 'a>(
    fmu: &F,
    states: &SavedStates<F::State>,
    names: &StateFunctions,
    (pointer, size): (*mut c_void, usize),
    out: impl FnOnce(usize) -> Option<&'a mut [B]>,
    byte: impl Fn(u8) -> B,
) -> Status {
    let bytes = match bytes_of(fmu, states, names.serialize, names.argument, pointer) {
        Ok(bytes) => bytes,
        Err(status) => return status,
    };
    if size < bytes.len() {
        return fmu.error(&format!(
            "{}: size = {size} bytes is outside the allowed range [{}, inf) (see {})",
            names.serialize,
            bytes.len(),
            names.size
        ));
    }
    let Some(out) = out(bytes.len()) else {
        return null(fmu, names.serialize, "serializedState");
    };
    for (slot, b) in out.iter_mut().zip(&bytes) {
        *slot = byte(*b);
    }
    Status::Ok
}

/// Deserialize: a state from `bytes`, checked as setting it would check it, into `slot`.
pub fn deserialize<F: Fmu>(
    fmu: &mut F,
    states: &mut SavedStates<F::State>,
    names: &StateFunctions,
    bytes: Option<&[u8]>,
    slot: Option<&mut *mut c_void>,
) -> Status {
    let Some(bytes) = bytes else {
        return null(fmu, names.deserialize, "serializedState");
    };
    let Some(slot) = slot else {
        return null(fmu, names.deserialize, names.argument);
    };
    match fmu.deserialize_state(bytes) {
        Ok(state) => {
            *slot = states.store(*slot, state);
            Status::Ok
        }
        Err(e) => fmu.error(&format!("{}: {e}", names.deserialize)),
    }
}
