//! The 34 FMI 2.0 Co-Simulation functions, with their C names exported when the crate is built
//! with the feature `fmi2-abi` (the default; the FMI 3.0 binary is built without it). This is
//! the only module of the FMI 2.0 shell with `unsafe`: it checks every pointer, turns C data
//! into Rust data, and calls the safe [`Instance`]. Every call goes through [`guarded`]: null
//! check, calling-sequence check, [`quiet_panic::catch`] (a panic becomes `fmi2Fatal` with its
//! message and place, on the importer's logger only), and the move to the error state after
//! `fmi2Error`.
//!
//! The C types are written here (FMI 2.0.4 `fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`) so
//! that the crate needs no bindgen or libclang.

#![allow(non_snake_case, non_camel_case_types)]
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use super::fmu_state::{deserialize, serialize};
use super::instance::{Instance, LogSink};
use super::model_description::guid;
use super::quiet_panic;
use super::resource::resource_directory;
use super::saved_states::SavedStates;
use super::state_machine::Call;
use super::{LogCategory, Status};
use crate::fault_injection::{self, Fault};
use std::ffi::{CStr, CString, c_char, c_int, c_uint, c_void};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;
/// `fmi2Status`, passed as a plain int so that no out-of-range value is ever an invalid enum.
pub type fmi2Status = c_int;
/// `fmi2Type`: 0 = ModelExchange, 1 = CoSimulation.
pub type fmi2Type = c_int;
/// `fmi2StatusKind`: 0 DoStepStatus, 1 PendingStatus, 2 LastSuccessfulTime, 3 Terminated.
pub type fmi2StatusKind = c_int;

const FMI2_TRUE: fmi2Boolean = 1;
const FMI2_FALSE: fmi2Boolean = 0;
const FMI2_CO_SIMULATION: fmi2Type = 1;
const STATUS_KIND_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
const STATUS_KIND_TERMINATED: fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: (componentEnvironment, instanceName, status, category, message, ...).
pub type fmi2CallbackLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
pub type fmi2StepFinished = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status);

/// `fmi2CallbackFunctions`; every function pointer may be null (`None`).
#[repr(C)]
pub struct fmi2CallbackFunctions {
    pub logger: Option<fmi2CallbackLogger>,
    pub allocateMemory: Option<fmi2CallbackAllocateMemory>,
    pub freeMemory: Option<fmi2CallbackFreeMemory>,
    pub stepFinished: Option<fmi2StepFinished>,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// What an `fmi2Component` points to.
struct Component {
    instance: Instance,
    /// Keeps the strings of the last fmi2GetString alive until the next call, as FMI asks.
    strings: Vec<CString>,
    /// The FMU states this instance handed out and has not freed (freed with it).
    states: SavedStates,
}

/// The importer's environment pointer, carried into the logger closure.
struct Environment(fmi2ComponentEnvironment);

// SAFETY: the pointer is never dereferenced by the FMU; it is only handed back to the
// importer's logger, which FMI requires to accept it from whichever thread drives the instance.
unsafe impl Send for Environment {}

/// A C string for `text`, with any NUL replaced (messages come from Rust strings).
pub(super) fn c_string(text: &str) -> CString {
    CString::new(text.replace('\0', "\u{FFFD}")).unwrap_or_default()
}

/// Calls the importer's `logger` with the `"%s"` format and `message` as its argument.
fn call_logger(
    logger: fmi2CallbackLogger,
    environment: fmi2ComponentEnvironment,
    instance_name: &CStr,
    status: Status,
    category: &str,
    message: &str,
) {
    let category = c_string(category);
    let message = c_string(message);
    // SAFETY: the logger is the importer's function of the fmi2CallbackLogger type; every
    // string passed is a valid NUL-terminated C string that outlives the call, and the format
    // "%s" consumes exactly the one `char*` argument passed.
    unsafe {
        logger(
            environment,
            instance_name.as_ptr(),
            status as fmi2Status,
            category.as_ptr(),
            c"%s".as_ptr(),
            message.as_ptr(),
        );
    }
}

/// Reads a C string argument; `None` for null or non-UTF-8.
pub(super) fn read_string<'a>(text: *const c_char) -> Option<&'a str> {
    if text.is_null() {
        return None;
    }
    // SAFETY: FMI requires string arguments to be NUL-terminated and valid for the call; the
    // borrow does not outlive it.
    unsafe { CStr::from_ptr(text) }.to_str().ok()
}

/// Runs `body` for the component `c`: null check, calling-sequence check for `call`, panic
/// catching, and the move to the error or fatal state after the call.
fn guarded(
    c: fmi2Component,
    call: Call,
    function: &str,
    body: impl FnOnce(&mut Component) -> Status,
) -> fmi2Status {
    if c.is_null() {
        // No instance, so no logger to tell.
        return Status::Error as fmi2Status;
    }
    // SAFETY: a non-null fmi2Component is, by the FMI contract, a pointer fmi2Instantiate
    // returned (a leaked Box<Component>) and not yet freed, used by one thread at a time.
    let component = unsafe { &mut *(c as *mut Component) };
    let result = quiet_panic::catch(|| match component.instance.check_call(call, function) {
        Ok(()) => body(component),
        Err(status) => status,
    });
    let status = match result {
        Ok(status) => status,
        Err(panic) => {
            let message = format!(
                "{function}: internal error (panic: {panic}); the instance cannot continue"
            );
            component
                .instance
                .log(Status::Fatal, LogCategory::StatusFatal, &message);
            Status::Fatal
        }
    };
    component.instance.after_call(status);
    status as fmi2Status
}

/// A slice from a C array of `n` elements; empty for `n = 0` whatever the pointer.
pub(super) fn input_slice<'a, T>(pointer: *const T, n: usize) -> Option<&'a [T]> {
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
pub(super) fn output_slice<'a, T>(pointer: *mut T, n: usize) -> Option<&'a mut [T]> {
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

fn null_argument(instance: &Instance, function: &str, argument: &str) -> Status {
    instance.error(&format!(
        "{function}: argument {argument} is a null pointer (allowed: a valid pointer)"
    ))
}

// ---------------------------------------------------------------------------------------
// Inquire platform and version, logging

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2GetTypesPlatform() -> fmi2String {
    c"default".as_ptr()
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2GetVersion() -> fmi2String {
    c"2.0".as_ptr()
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guarded(c, Call::SetDebugLogging, "fmi2SetDebugLogging", |comp| {
        let Some(pointers) = input_slice(categories, nCategories) else {
            return null_argument(&comp.instance, "fmi2SetDebugLogging", "categories");
        };
        let mut names = Vec::with_capacity(pointers.len());
        for p in pointers {
            match read_string(*p) {
                Some(name) => names.push(name),
                None => {
                    return comp.instance.error(
                        "fmi2SetDebugLogging: a category is null or not UTF-8 (allowed: the \
                         LogCategories of modelDescription.xml)",
                    );
                }
            }
        }
        comp.instance
            .set_debug_logging(loggingOn != FMI2_FALSE, &names)
    })
}

// ---------------------------------------------------------------------------------------
// Creation and destruction

/// Logs through the callbacks before an instance exists.
fn log_without_instance(
    functions: Option<&fmi2CallbackFunctions>,
    name: &str,
    status: Status,
    message: &str,
) {
    if let Some(f) = functions
        && let Some(logger) = f.logger
    {
        let name = c_string(name);
        call_logger(
            logger,
            f.componentEnvironment,
            &name,
            status,
            LogCategory::for_status(status).name(),
            message,
        );
    }
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let result = quiet_panic::catch(|| {
        // SAFETY: a non-null `functions` points to the importer's fmi2CallbackFunctions,
        // valid for this call (the fields are copied out before it returns).
        let functions = unsafe { functions.as_ref() };
        let fail = |name: &str, message: &str| {
            log_without_instance(functions, name, Status::Error, message);
            std::ptr::null_mut()
        };
        let Some(name) = read_string(instanceName) else {
            return fail(
                "",
                "fmi2Instantiate: instanceName is null or not UTF-8 (allowed: a UTF-8 string)",
            );
        };
        if fmuType != FMI2_CO_SIMULATION {
            return fail(
                name,
                &format!(
                    "fmi2Instantiate: fmuType = {fmuType} is not supported (allowed: \
                     fmi2CoSimulation = {FMI2_CO_SIMULATION})"
                ),
            );
        }
        match read_string(fmuGUID) {
            Some(g) if g == guid() => {}
            g => {
                return fail(
                    name,
                    &format!(
                        "fmi2Instantiate: fmuGUID = {:?} does not match this binary's guid {} \
                         (the modelDescription.xml and the binary are from different builds)",
                        g.unwrap_or("<null>"),
                        guid()
                    ),
                );
            }
        }
        let resource_dir = match read_string(fmuResourceLocation).map(resource_directory) {
            Some(Ok(dir)) => Some(dir),
            Some(Err(e)) => {
                log_without_instance(
                    functions,
                    name,
                    Status::Warning,
                    &format!("fmi2Instantiate: {e}; relative systemFile paths cannot be found"),
                );
                None
            }
            None => None,
        };
        let logger: Option<LogSink> = functions.and_then(|f| {
            let logger = f.logger?;
            let environment = Environment(f.componentEnvironment);
            let instance_name = c_string(name);
            Some(
                Box::new(move |status: Status, category: &str, message: &str| {
                    let environment = &environment;
                    call_logger(
                        logger,
                        environment.0,
                        &instance_name,
                        status,
                        category,
                        message,
                    )
                }) as LogSink,
            )
        });
        let instance = Instance::new(name, resource_dir, logger, loggingOn == FMI2_TRUE);
        let component = Box::new(Component {
            instance,
            strings: Vec::new(),
            states: SavedStates::default(),
        });
        Box::into_raw(component) as fmi2Component
    });
    result.unwrap_or(std::ptr::null_mut())
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: a non-null component is a Box<Component> from fmi2Instantiate that the importer
    // hands back once, here, and never uses again. Dropping it frees the FMU states it still
    // holds (unless the test-only fault `keep-states` forgets them, for the leak check).
    let mut component = unsafe { Box::from_raw(c as *mut Component) };
    if fault_injection::injected(Fault::KeepStatesAtFreeInstance) {
        std::mem::forget(std::mem::take(&mut component.states));
    }
    // A panic in a destructor must not cross the C boundary.
    let _ = quiet_panic::catch(move || drop(component));
}

// ---------------------------------------------------------------------------------------
// Initialization, termination, reset

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guarded(c, Call::SetupExperiment, "fmi2SetupExperiment", |comp| {
        let stop = (stopTimeDefined != FMI2_FALSE).then_some(stopTime);
        comp.instance.setup_experiment(startTime, stop)
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(
        c,
        Call::EnterInitializationMode,
        "fmi2EnterInitializationMode",
        |comp| comp.instance.enter_initialization_mode(),
    )
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(
        c,
        Call::ExitInitializationMode,
        "fmi2ExitInitializationMode",
        |comp| comp.instance.exit_initialization_mode(),
    )
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guarded(c, Call::Terminate, "fmi2Terminate", |comp| {
        comp.instance.terminate()
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guarded(c, Call::Reset, "fmi2Reset", |comp| comp.instance.reset())
}

// ---------------------------------------------------------------------------------------
// Getting and setting variable values

/// The shared body of the fmi2GetXXX functions.
fn get_values<T>(
    comp: &mut Component,
    function: &str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    mut get: impl FnMut(&mut Component, u32) -> Result<T, Status>,
) -> Status {
    let Some(refs) = input_slice(vr, nvr) else {
        return null_argument(&comp.instance, function, "vr");
    };
    let Some(out) = output_slice(value, nvr) else {
        return null_argument(&comp.instance, function, "value");
    };
    for (r, slot) in refs.iter().zip(out.iter_mut()) {
        match get(comp, *r) {
            Ok(x) => *slot = x,
            Err(status) => return status,
        }
    }
    Status::Ok
}

/// The shared body of the fmi2SetXXX functions; stops at the first value not taken.
fn set_values<T: Copy>(
    comp: &mut Component,
    function: &str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    mut set: impl FnMut(&mut Component, u32, T) -> Status,
) -> Status {
    let Some(refs) = input_slice(vr, nvr) else {
        return null_argument(&comp.instance, function, "vr");
    };
    let Some(values) = input_slice(value, nvr) else {
        return null_argument(&comp.instance, function, "value");
    };
    let mut worst = Status::Ok;
    for (r, x) in refs.iter().zip(values) {
        let status = set(comp, *r, *x);
        if status >= Status::Error {
            return status;
        }
        worst = worst.max(status);
    }
    worst
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded(c, Call::GetReal, "fmi2GetReal", |comp| {
        get_values(comp, "fmi2GetReal", vr, nvr, value, |comp, r| {
            comp.instance.get_real(r)
        })
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    guarded(c, Call::GetInteger, "fmi2GetInteger", |comp| {
        get_values(comp, "fmi2GetInteger", vr, nvr, value, |comp, r| {
            comp.instance.get_integer(r)
        })
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded(c, Call::GetBoolean, "fmi2GetBoolean", |comp| {
        get_values(comp, "fmi2GetBoolean", vr, nvr, value, |comp, r| {
            comp.instance
                .get_boolean(r)
                .map(|b| if b { FMI2_TRUE } else { FMI2_FALSE })
        })
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guarded(c, Call::GetString, "fmi2GetString", |comp| {
        comp.strings.clear();
        get_values(comp, "fmi2GetString", vr, nvr, value, |comp, r| {
            let text = c_string(&comp.instance.get_string(r)?);
            // The CString's heap buffer does not move when the Vec grows.
            let pointer = text.as_ptr();
            comp.strings.push(text);
            Ok(pointer)
        })
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    guarded(c, Call::SetReal, "fmi2SetReal", |comp| {
        set_values(comp, "fmi2SetReal", vr, nvr, value, |comp, r, x| {
            comp.instance.set_real(r, x)
        })
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    guarded(c, Call::SetInteger, "fmi2SetInteger", |comp| {
        set_values(comp, "fmi2SetInteger", vr, nvr, value, |comp, r, x| {
            comp.instance.set_integer(r, x)
        })
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    guarded(c, Call::SetBoolean, "fmi2SetBoolean", |comp| {
        set_values(comp, "fmi2SetBoolean", vr, nvr, value, |comp, r, x| {
            comp.instance.set_boolean(r, x != FMI2_FALSE)
        })
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guarded(c, Call::SetString, "fmi2SetString", |comp| {
        set_values(
            comp,
            "fmi2SetString",
            vr,
            nvr,
            value,
            |comp, r, p| match read_string(p) {
                Some(text) => comp.instance.set_string(r, text),
                None => comp.instance.error(&format!(
                    "fmi2SetString: the value for value reference {r} is null or not UTF-8 \
                     (allowed: a UTF-8 string)"
                )),
            },
        )
    })
}

// ---------------------------------------------------------------------------------------
// FMU state

/// The `fmi2FMUstate*` out-parameter as a reference.
fn state_slot<'a>(pointer: *mut fmi2FMUstate) -> Option<&'a mut fmi2FMUstate> {
    // SAFETY: FMI requires a non-null out-parameter to point to an fmi2FMUstate the importer
    // owns, valid for the call.
    unsafe { pointer.as_mut() }
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    guarded(c, Call::GetFmuState, "fmi2GetFMUstate", |comp| {
        let Some(slot) = state_slot(FMUstate) else {
            return null_argument(&comp.instance, "fmi2GetFMUstate", "FMUstate");
        };
        let state = comp.instance.get_state();
        *slot = comp.states.store(*slot, state);
        Status::Ok
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    guarded(c, Call::SetFmuState, "fmi2SetFMUstate", |comp| {
        match comp.states.get(FMUstate) {
            Some(saved) => comp.instance.set_state(saved),
            None => comp.instance.error(
                "fmi2SetFMUstate: FMUstate is null or not a state of this instance (allowed: a state \
                 from fmi2GetFMUstate or fmi2DeSerializeFMUstate)",
            ),
        }
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    guarded(c, Call::FreeFmuState, "fmi2FreeFMUstate", |comp| {
        let Some(slot) = state_slot(FMUstate) else {
            return Status::Ok;
        };
        if slot.is_null() {
            return Status::Ok;
        }
        if !comp.states.free(*slot) {
            return comp.instance.error(
                "fmi2FreeFMUstate: *FMUstate is not a state of this instance (allowed: one \
                 from its fmi2GetFMUstate or fmi2DeSerializeFMUstate, not yet freed)",
            );
        }
        *slot = std::ptr::null_mut();
        Status::Ok
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guarded(
        c,
        Call::SerializedFmuStateSize,
        "fmi2SerializedFMUstateSize",
        |comp| {
            let Some(saved) = comp.states.get(FMUstate) else {
                return comp
                    .instance
                    .error("fmi2SerializedFMUstateSize: FMUstate is null or not of this instance");
            };
            let Some(out) = output_slice(size, 1) else {
                return null_argument(&comp.instance, "fmi2SerializedFMUstateSize", "size");
            };
            out[0] = serialize(saved).len();
            Status::Ok
        },
    )
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guarded(
        c,
        Call::SerializeFmuState,
        "fmi2SerializeFMUstate",
        |comp| {
            let Some(saved) = comp.states.get(FMUstate) else {
                return comp
                    .instance
                    .error("fmi2SerializeFMUstate: FMUstate is null or not of this instance");
            };
            let bytes = serialize(saved);
            if size < bytes.len() {
                return comp.instance.error(&format!(
                    "fmi2SerializeFMUstate: size = {size} bytes is outside the allowed range [{}, \
                 inf) (see fmi2SerializedFMUstateSize)",
                    bytes.len()
                ));
            }
            let Some(out) = output_slice(serializedState, bytes.len()) else {
                return null_argument(&comp.instance, "fmi2SerializeFMUstate", "serializedState");
            };
            for (slot, byte) in out.iter_mut().zip(&bytes) {
                *slot = *byte as fmi2Byte;
            }
            Status::Ok
        },
    )
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guarded(
        c,
        Call::DeSerializeFmuState,
        "fmi2DeSerializeFMUstate",
        |comp| {
            let Some(bytes) = input_slice(serializedState, size) else {
                return null_argument(&comp.instance, "fmi2DeSerializeFMUstate", "serializedState");
            };
            let Some(slot) = state_slot(FMUstate) else {
                return null_argument(&comp.instance, "fmi2DeSerializeFMUstate", "FMUstate");
            };
            let bytes: Vec<u8> = bytes.iter().map(|b| *b as u8).collect();
            match deserialize(&bytes).and_then(|state| {
                comp.instance.check_state(&state)?;
                Ok(state)
            }) {
                Ok(state) => {
                    *slot = comp.states.store(*slot, state);
                    Status::Ok
                }
                Err(e) => comp
                    .instance
                    .error(&format!("fmi2DeSerializeFMUstate: {e}")),
            }
        },
    )
}

// ---------------------------------------------------------------------------------------
// Derivatives: not provided (see the CoSimulation capability flags)

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    guarded(
        c,
        Call::GetDirectionalDerivative,
        "fmi2GetDirectionalDerivative",
        |comp| {
            comp.instance.error(
                "fmi2GetDirectionalDerivative is not provided (providesDirectionalDerivative = \
                 false)",
            )
        },
    )
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    guarded(
        c,
        Call::SetRealInputDerivatives,
        "fmi2SetRealInputDerivatives",
        |comp| {
            comp.instance.error(
                "fmi2SetRealInputDerivatives is not supported (canInterpolateInputs = false): \
                 inputs hold over each step",
            )
        },
    )
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    guarded(
        c,
        Call::GetRealOutputDerivatives,
        "fmi2GetRealOutputDerivatives",
        |comp| {
            comp.instance.error(
                "fmi2GetRealOutputDerivatives is not supported (maxOutputDerivativeOrder = 0)",
            )
        },
    )
}

// ---------------------------------------------------------------------------------------
// Stepping and status

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    guarded(c, Call::DoStep, "fmi2DoStep", |comp| {
        comp.instance
            .do_step(currentCommunicationPoint, communicationStepSize)
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // fmi2DoStep never returns fmi2Pending, so the state table rejects this in every state.
    guarded(c, Call::CancelStep, "fmi2CancelStep", |_| Status::Error)
}

/// A status kind this FMU has no value for: fmi2Discard with a message.
fn no_status(instance: &Instance, function: &str, kind: fmi2StatusKind) -> Status {
    instance.log(
        Status::Discard,
        LogCategory::StatusError,
        &format!(
            "{function}: status kind {kind} is not available (fmi2DoStep is synchronous; \
             available: fmi2LastSuccessfulTime = 2 from fmi2GetRealStatus, fmi2Terminated = 3 \
             from fmi2GetBooleanStatus)"
        ),
    );
    Status::Discard
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    guarded(c, Call::GetStatus, "fmi2GetStatus", |comp| {
        no_status(&comp.instance, "fmi2GetStatus", s)
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded(c, Call::GetRealStatus, "fmi2GetRealStatus", |comp| {
        if s != STATUS_KIND_LAST_SUCCESSFUL_TIME {
            return no_status(&comp.instance, "fmi2GetRealStatus", s);
        }
        let Some(out) = output_slice(value, 1) else {
            return null_argument(&comp.instance, "fmi2GetRealStatus", "value");
        };
        out[0] = comp.instance.time();
        Status::Ok
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guarded(c, Call::GetIntegerStatus, "fmi2GetIntegerStatus", |comp| {
        no_status(&comp.instance, "fmi2GetIntegerStatus", s)
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded(c, Call::GetBooleanStatus, "fmi2GetBooleanStatus", |comp| {
        if s != STATUS_KIND_TERMINATED {
            return no_status(&comp.instance, "fmi2GetBooleanStatus", s);
        }
        let Some(out) = output_slice(value, 1) else {
            return null_argument(&comp.instance, "fmi2GetBooleanStatus", "value");
        };
        // The FMU never asks to end the simulation.
        out[0] = FMI2_FALSE;
        Status::Ok
    })
}

#[cfg_attr(feature = "fmi2-abi", unsafe(no_mangle))]
pub extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    guarded(c, Call::GetStringStatus, "fmi2GetStringStatus", |comp| {
        no_status(&comp.instance, "fmi2GetStringStatus", s)
    })
}
