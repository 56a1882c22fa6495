//! The 34 FMI 2.0 Co-Simulation functions, generic over the model ([`Fmi2Model`]), and
//! [`export_fmi2!`](crate::export_fmi2), which gives them their C names for one model type in
//! the crate that invokes it. Nothing here is exported by this crate: each model cdylib
//! carries exactly its own 34 functions. With [`crate::ffi`] the layer's only place with
//! `unsafe`: it checks every pointer, turns C data into Rust data, and calls the model's safe
//! instance. Every call on an instance goes through [`guarded`].
//!
//! The C types are written here (FMI 2.0.4 `fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`) so
//! that no crate needs bindgen or libclang.

#![allow(non_snake_case, non_camel_case_types)]
#![allow(clippy::not_unsafe_ptr_arg_deref, clippy::too_many_arguments)]

use super::Fmi2Model;
use super::state_machine::Call;
use crate::ffi::read_string;
use crate::ffi::{Component, Environment, c_string, guarded, input_slice, state_slot};
use crate::ffi::{null_argument_message, output_slice};
use crate::logger::LogSink;
use crate::quiet_panic;
use crate::resource::resource_directory;
use crate::state_calls::{self, StateFunctions};
use crate::{LogCategory, Standard, Status};
use std::ffi::{CStr, c_char, c_int, c_uint, c_void};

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

/// [`guarded`] for an FMI 2.0 component of model `M`.
fn guarded2<M: Fmi2Model>(
    c: fmi2Component,
    call: Call,
    function: &str,
    body: impl FnOnce(&mut Component<M>) -> Status,
) -> fmi2Status {
    guarded::<M, Call>(c, call, function, body) as fmi2Status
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

fn null_argument<M: Fmi2Model>(instance: &M, function: &str, argument: &str) -> Status {
    instance.error(&null_argument_message(function, argument))
}

// ---------------------------------------------------------------------------------------
// Inquire platform and version, logging

pub fn get_types_platform() -> fmi2String {
    c"default".as_ptr()
}

pub fn get_version() -> fmi2String {
    c"2.0".as_ptr()
}

pub fn set_debug_logging<M: Fmi2Model>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guarded2(
        c,
        Call::SetDebugLogging,
        "fmi2SetDebugLogging",
        |comp: &mut Component<M>| {
            let on = loggingOn != FMI2_FALSE;
            let function = "fmi2SetDebugLogging";
            crate::ffi::set_debug_logging(&mut comp.instance, function, on, categories, nCategories)
        },
    )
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

pub fn instantiate<M: Fmi2Model>(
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
            Some(g) if g == M::guid() => {}
            g => {
                return fail(
                    name,
                    &format!(
                        "fmi2Instantiate: fmuGUID = {:?} does not match this binary's guid {} \
                         (the modelDescription.xml and the binary are from different builds)",
                        g.unwrap_or("<null>"),
                        M::guid()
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
                    &format!("fmi2Instantiate: {e}; {}", M::WITHOUT_RESOURCES),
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
        let instance = M::instantiate(
            Standard::Fmi2,
            name,
            resource_dir,
            logger,
            loggingOn == FMI2_TRUE,
        );
        Component::into_pointer(instance)
    });
    result.unwrap_or(std::ptr::null_mut())
}

pub fn free_instance<M: Fmi2Model>(c: fmi2Component) {
    crate::ffi::free_instance::<M>(c)
}

// ---------------------------------------------------------------------------------------
// Initialization, termination, reset

pub fn setup_experiment<M: Fmi2Model>(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guarded2(
        c,
        Call::SetupExperiment,
        "fmi2SetupExperiment",
        |comp: &mut Component<M>| {
            let stop = (stopTimeDefined != FMI2_FALSE).then_some(stopTime);
            comp.instance.setup_experiment(startTime, stop)
        },
    )
}

pub fn enter_initialization_mode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    guarded2(
        c,
        Call::EnterInitializationMode,
        "fmi2EnterInitializationMode",
        |comp: &mut Component<M>| comp.instance.enter_initialization_mode(),
    )
}

pub fn exit_initialization_mode<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    guarded2(
        c,
        Call::ExitInitializationMode,
        "fmi2ExitInitializationMode",
        |comp: &mut Component<M>| comp.instance.exit_initialization_mode(),
    )
}

pub fn terminate<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    guarded2(
        c,
        Call::Terminate,
        "fmi2Terminate",
        |comp: &mut Component<M>| comp.instance.terminate(),
    )
}

pub fn reset<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    guarded2(c, Call::Reset, "fmi2Reset", |comp: &mut Component<M>| {
        comp.instance.reset()
    })
}

// ---------------------------------------------------------------------------------------
// Getting and setting variable values

/// The shared body of the fmi2GetXXX functions.
fn get_values<M: Fmi2Model, T>(
    comp: &mut Component<M>,
    function: &str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    mut get: impl FnMut(&mut Component<M>, u32) -> Result<T, Status>,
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
fn set_values<M: Fmi2Model, T: Copy>(
    comp: &mut Component<M>,
    function: &str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    mut set: impl FnMut(&mut Component<M>, u32, T) -> Status,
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

pub fn get_real<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded2(
        c,
        Call::GetReal,
        "fmi2GetReal",
        |comp: &mut Component<M>| {
            get_values(comp, "fmi2GetReal", vr, nvr, value, |comp, r| {
                comp.instance.get_real(r)
            })
        },
    )
}

pub fn get_integer<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    guarded2(
        c,
        Call::GetInteger,
        "fmi2GetInteger",
        |comp: &mut Component<M>| {
            get_values(comp, "fmi2GetInteger", vr, nvr, value, |comp, r| {
                comp.instance.get_integer(r)
            })
        },
    )
}

pub fn get_boolean<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded2(
        c,
        Call::GetBoolean,
        "fmi2GetBoolean",
        |comp: &mut Component<M>| {
            get_values(comp, "fmi2GetBoolean", vr, nvr, value, |comp, r| {
                comp.instance
                    .get_boolean(r)
                    .map(|b| if b { FMI2_TRUE } else { FMI2_FALSE })
            })
        },
    )
}

pub fn get_string<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guarded2(
        c,
        Call::GetString,
        "fmi2GetString",
        |comp: &mut Component<M>| {
            comp.strings.clear();
            get_values(comp, "fmi2GetString", vr, nvr, value, |comp, r| {
                let text = c_string(&comp.instance.get_string(r)?);
                // The CString's heap buffer does not move when the Vec grows.
                let pointer = text.as_ptr();
                comp.strings.push(text);
                Ok(pointer)
            })
        },
    )
}

pub fn set_real<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    guarded2(
        c,
        Call::SetReal,
        "fmi2SetReal",
        |comp: &mut Component<M>| {
            set_values(comp, "fmi2SetReal", vr, nvr, value, |comp, r, x| {
                comp.instance.set_real(r, x)
            })
        },
    )
}

pub fn set_integer<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    guarded2(
        c,
        Call::SetInteger,
        "fmi2SetInteger",
        |comp: &mut Component<M>| {
            set_values(comp, "fmi2SetInteger", vr, nvr, value, |comp, r, x| {
                comp.instance.set_integer(r, x)
            })
        },
    )
}

pub fn set_boolean<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    guarded2(
        c,
        Call::SetBoolean,
        "fmi2SetBoolean",
        |comp: &mut Component<M>| {
            set_values(comp, "fmi2SetBoolean", vr, nvr, value, |comp, r, x| {
                comp.instance.set_boolean(r, x != FMI2_FALSE)
            })
        },
    )
}

pub fn set_string<M: Fmi2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guarded2(
        c,
        Call::SetString,
        "fmi2SetString",
        |comp: &mut Component<M>| {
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
        },
    )
}

// ---------------------------------------------------------------------------------------
// FMU state

/// The FMI 2.0 names of the state functions.
const STATE_FUNCTIONS: StateFunctions = StateFunctions {
    get: "fmi2GetFMUstate",
    set: "fmi2SetFMUstate",
    free: "fmi2FreeFMUstate",
    size: "fmi2SerializedFMUstateSize",
    serialize: "fmi2SerializeFMUstate",
    deserialize: "fmi2DeSerializeFMUstate",
    argument: "FMUstate",
};

pub fn get_fmu_state<M: Fmi2Model>(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    let names = &STATE_FUNCTIONS;
    guarded2(
        c,
        Call::GetFmuState,
        names.get,
        |comp: &mut Component<M>| {
            state_calls::get(
                &comp.instance,
                &mut comp.states,
                names,
                state_slot(FMUstate),
            )
        },
    )
}

pub fn set_fmu_state<M: Fmi2Model>(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    let names = &STATE_FUNCTIONS;
    guarded2(
        c,
        Call::SetFmuState,
        names.set,
        |comp: &mut Component<M>| {
            state_calls::set(&mut comp.instance, &comp.states, names, FMUstate)
        },
    )
}

pub fn free_fmu_state<M: Fmi2Model>(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    let names = &STATE_FUNCTIONS;
    guarded2(
        c,
        Call::FreeFmuState,
        names.free,
        |comp: &mut Component<M>| {
            state_calls::free(
                &comp.instance,
                &mut comp.states,
                names,
                state_slot(FMUstate),
            )
        },
    )
}

pub fn serialized_fmu_state_size<M: Fmi2Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let names = &STATE_FUNCTIONS;
    let call = Call::SerializedFmuStateSize;
    guarded2(c, call, names.size, |comp: &mut Component<M>| {
        let out = output_slice(size, 1);
        state_calls::size(&comp.instance, &comp.states, names, FMUstate, out)
    })
}

pub fn serialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let names = &STATE_FUNCTIONS;
    let call = Call::SerializeFmuState;
    guarded2(c, call, names.serialize, |comp: &mut Component<M>| {
        let out = |n| output_slice(serializedState, n);
        let state = (FMUstate, size);
        state_calls::serialize(&comp.instance, &comp.states, names, state, out, |b| {
            b as fmi2Byte
        })
    })
}

pub fn de_serialize_fmu_state<M: Fmi2Model>(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let names = &STATE_FUNCTIONS;
    let call = Call::DeSerializeFmuState;
    guarded2(c, call, names.deserialize, |comp: &mut Component<M>| {
        let bytes: Option<Vec<u8>> =
            input_slice(serializedState, size).map(|b| b.iter().map(|b| *b as u8).collect());
        let (instance, states) = (&mut comp.instance, &mut comp.states);
        state_calls::deserialize(
            instance,
            states,
            names,
            bytes.as_deref(),
            state_slot(FMUstate),
        )
    })
}

// ---------------------------------------------------------------------------------------
// Derivatives: not provided (see the CoSimulation capability flags)

pub fn get_directional_derivative<M: Fmi2Model>(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    guarded2(
        c,
        Call::GetDirectionalDerivative,
        "fmi2GetDirectionalDerivative",
        |comp: &mut Component<M>| {
            comp.instance.error(
                "fmi2GetDirectionalDerivative is not provided (providesDirectionalDerivative = \
                 false)",
            )
        },
    )
}

pub fn set_real_input_derivatives<M: Fmi2Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    guarded2(
        c,
        Call::SetRealInputDerivatives,
        "fmi2SetRealInputDerivatives",
        |comp: &mut Component<M>| {
            comp.instance.error(
                "fmi2SetRealInputDerivatives is not supported (canInterpolateInputs = false): \
                 inputs hold over each step",
            )
        },
    )
}

pub fn get_real_output_derivatives<M: Fmi2Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    guarded2(
        c,
        Call::GetRealOutputDerivatives,
        "fmi2GetRealOutputDerivatives",
        |comp: &mut Component<M>| {
            comp.instance.error(
                "fmi2GetRealOutputDerivatives is not supported (maxOutputDerivativeOrder = 0)",
            )
        },
    )
}

// ---------------------------------------------------------------------------------------
// Stepping and status

pub fn do_step<M: Fmi2Model>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    guarded2(c, Call::DoStep, "fmi2DoStep", |comp: &mut Component<M>| {
        comp.instance
            .do_step(currentCommunicationPoint, communicationStepSize)
    })
}

pub fn cancel_step<M: Fmi2Model>(c: fmi2Component) -> fmi2Status {
    // fmi2DoStep never returns fmi2Pending, so the state table rejects this in every state.
    guarded2(
        c,
        Call::CancelStep,
        "fmi2CancelStep",
        |_: &mut Component<M>| Status::Error,
    )
}

/// A status kind this FMU has no value for: fmi2Discard with a message.
fn no_status<M: Fmi2Model>(instance: &M, function: &str, kind: fmi2StatusKind) -> Status {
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

pub fn get_status<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    guarded2(
        c,
        Call::GetStatus,
        "fmi2GetStatus",
        |comp: &mut Component<M>| no_status(&comp.instance, "fmi2GetStatus", s),
    )
}

pub fn get_real_status<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded2(
        c,
        Call::GetRealStatus,
        "fmi2GetRealStatus",
        |comp: &mut Component<M>| {
            if s != STATUS_KIND_LAST_SUCCESSFUL_TIME {
                return no_status(&comp.instance, "fmi2GetRealStatus", s);
            }
            let Some(out) = output_slice(value, 1) else {
                return null_argument(&comp.instance, "fmi2GetRealStatus", "value");
            };
            out[0] = comp.instance.time();
            Status::Ok
        },
    )
}

pub fn get_integer_status<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guarded2(
        c,
        Call::GetIntegerStatus,
        "fmi2GetIntegerStatus",
        |comp: &mut Component<M>| no_status(&comp.instance, "fmi2GetIntegerStatus", s),
    )
}

pub fn get_boolean_status<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded2(
        c,
        Call::GetBooleanStatus,
        "fmi2GetBooleanStatus",
        |comp: &mut Component<M>| {
            if s != STATUS_KIND_TERMINATED {
                return no_status(&comp.instance, "fmi2GetBooleanStatus", s);
            }
            let Some(out) = output_slice(value, 1) else {
                return null_argument(&comp.instance, "fmi2GetBooleanStatus", "value");
            };
            // The FMU never asks to end the simulation.
            out[0] = FMI2_FALSE;
            Status::Ok
        },
    )
}

pub fn get_string_status<M: Fmi2Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    guarded2(
        c,
        Call::GetStringStatus,
        "fmi2GetStringStatus",
        |comp: &mut Component<M>| no_status(&comp.instance, "fmi2GetStringStatus", s),
    )
}

/// The 34 FMI 2.0 Co-Simulation functions of the model type `$model` (an
/// [`Fmi2Model`](crate::fmi2::Fmi2Model)), as `pub extern "C"` functions of the module that
/// invokes this, carrying their C names (`#[no_mangle]`) when the predicate `$cfg` holds
/// (`all()`, the default: always; `feature = "fmi2-abi"`: when the invoking crate is built with
/// that feature). Invoke it once per model cdylib.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        $crate::export_fmi2!($model, all());
    };
    ($model:ty, $cfg:meta) => {
        $crate::export_fmi2!(@functions $model, $cfg;
            fmi2GetTypesPlatform = get_types_platform() -> $crate::fmi2::ffi::fmi2String;
            fmi2GetVersion = get_version() -> $crate::fmi2::ffi::fmi2String;
        );
        $crate::export_fmi2!(@model_functions $model, $cfg;
            fmi2SetDebugLogging = set_debug_logging(c: $crate::fmi2::ffi::fmi2Component, logging_on: $crate::fmi2::ffi::fmi2Boolean,
                n_categories: usize, categories: *const $crate::fmi2::ffi::fmi2String) -> $crate::fmi2::ffi::fmi2Status;
            fmi2Instantiate = instantiate(instance_name: $crate::fmi2::ffi::fmi2String, fmu_type: $crate::fmi2::ffi::fmi2Type,
                fmu_guid: $crate::fmi2::ffi::fmi2String, fmu_resource_location: $crate::fmi2::ffi::fmi2String,
                functions: *const $crate::fmi2::ffi::fmi2CallbackFunctions, visible: $crate::fmi2::ffi::fmi2Boolean,
                logging_on: $crate::fmi2::ffi::fmi2Boolean) -> $crate::fmi2::ffi::fmi2Component;
            fmi2FreeInstance = free_instance(c: $crate::fmi2::ffi::fmi2Component) -> ();
            fmi2SetupExperiment = setup_experiment(c: $crate::fmi2::ffi::fmi2Component, tolerance_defined: $crate::fmi2::ffi::fmi2Boolean,
                tolerance: $crate::fmi2::ffi::fmi2Real, start_time: $crate::fmi2::ffi::fmi2Real, stop_time_defined: $crate::fmi2::ffi::fmi2Boolean,
                stop_time: $crate::fmi2::ffi::fmi2Real) -> $crate::fmi2::ffi::fmi2Status;
            fmi2EnterInitializationMode = enter_initialization_mode(c: $crate::fmi2::ffi::fmi2Component) -> $crate::fmi2::ffi::fmi2Status;
            fmi2ExitInitializationMode = exit_initialization_mode(c: $crate::fmi2::ffi::fmi2Component) -> $crate::fmi2::ffi::fmi2Status;
            fmi2Terminate = terminate(c: $crate::fmi2::ffi::fmi2Component) -> $crate::fmi2::ffi::fmi2Status;
            fmi2Reset = reset(c: $crate::fmi2::ffi::fmi2Component) -> $crate::fmi2::ffi::fmi2Status;
            fmi2GetReal = get_real(c: $crate::fmi2::ffi::fmi2Component, vr: *const $crate::fmi2::ffi::fmi2ValueReference, nvr: usize,
                value: *mut $crate::fmi2::ffi::fmi2Real) -> $crate::fmi2::ffi::fmi2Status;
            fmi2GetInteger = get_integer(c: $crate::fmi2::ffi::fmi2Component, vr: *const $crate::fmi2::ffi::fmi2ValueReference,
                nvr: usize, value: *mut $crate::fmi2::ffi::fmi2Integer) -> $crate::fmi2::ffi::fmi2Status;
            fmi2GetBoolean = get_boolean(c: $crate::fmi2::ffi::fmi2Component, vr: *const $crate::fmi2::ffi::fmi2ValueReference,
                nvr: usize, value: *mut $crate::fmi2::ffi::fmi2Boolean) -> $crate::fmi2::ffi::fmi2Status;
            fmi2GetString = get_string(c: $crate::fmi2::ffi::fmi2Component, vr: *const $crate::fmi2::ffi::fmi2ValueReference,
                nvr: usize, value: *mut $crate::fmi2::ffi::fmi2String) -> $crate::fmi2::ffi::fmi2Status;
            fmi2SetReal = set_real(c: $crate::fmi2::ffi::fmi2Component, vr: *const $crate::fmi2::ffi::fmi2ValueReference, nvr: usize,
                value: *const $crate::fmi2::ffi::fmi2Real) -> $crate::fmi2::ffi::fmi2Status;
            fmi2SetInteger = set_integer(c: $crate::fmi2::ffi::fmi2Component, vr: *const $crate::fmi2::ffi::fmi2ValueReference,
                nvr: usize, value: *const $crate::fmi2::ffi::fmi2Integer) -> $crate::fmi2::ffi::fmi2Status;
            fmi2SetBoolean = set_boolean(c: $crate::fmi2::ffi::fmi2Component, vr: *const $crate::fmi2::ffi::fmi2ValueReference,
                nvr: usize, value: *const $crate::fmi2::ffi::fmi2Boolean) -> $crate::fmi2::ffi::fmi2Status;
            fmi2SetString = set_string(c: $crate::fmi2::ffi::fmi2Component, vr: *const $crate::fmi2::ffi::fmi2ValueReference,
                nvr: usize, value: *const $crate::fmi2::ffi::fmi2String) -> $crate::fmi2::ffi::fmi2Status;
            fmi2GetFMUstate = get_fmu_state(c: $crate::fmi2::ffi::fmi2Component, state: *mut $crate::fmi2::ffi::fmi2FMUstate)
                -> $crate::fmi2::ffi::fmi2Status;
            fmi2SetFMUstate = set_fmu_state(c: $crate::fmi2::ffi::fmi2Component, state: $crate::fmi2::ffi::fmi2FMUstate) -> $crate::fmi2::ffi::fmi2Status;
            fmi2FreeFMUstate = free_fmu_state(c: $crate::fmi2::ffi::fmi2Component, state: *mut $crate::fmi2::ffi::fmi2FMUstate)
                -> $crate::fmi2::ffi::fmi2Status;
            fmi2SerializedFMUstateSize = serialized_fmu_state_size(c: $crate::fmi2::ffi::fmi2Component,
                state: $crate::fmi2::ffi::fmi2FMUstate, size: *mut usize) -> $crate::fmi2::ffi::fmi2Status;
            fmi2SerializeFMUstate = serialize_fmu_state(c: $crate::fmi2::ffi::fmi2Component, state: $crate::fmi2::ffi::fmi2FMUstate,
                serialized: *mut $crate::fmi2::ffi::fmi2Byte, size: usize) -> $crate::fmi2::ffi::fmi2Status;
            fmi2DeSerializeFMUstate = de_serialize_fmu_state(c: $crate::fmi2::ffi::fmi2Component,
                serialized: *const $crate::fmi2::ffi::fmi2Byte, size: usize, state: *mut $crate::fmi2::ffi::fmi2FMUstate)
                -> $crate::fmi2::ffi::fmi2Status;
            fmi2GetDirectionalDerivative = get_directional_derivative(c: $crate::fmi2::ffi::fmi2Component,
                unknown: *const $crate::fmi2::ffi::fmi2ValueReference, n_unknown: usize,
                known: *const $crate::fmi2::ffi::fmi2ValueReference, n_known: usize, dv_known: *const $crate::fmi2::ffi::fmi2Real,
                dv_unknown: *mut $crate::fmi2::ffi::fmi2Real) -> $crate::fmi2::ffi::fmi2Status;
            fmi2SetRealInputDerivatives = set_real_input_derivatives(c: $crate::fmi2::ffi::fmi2Component,
                vr: *const $crate::fmi2::ffi::fmi2ValueReference, nvr: usize, order: *const $crate::fmi2::ffi::fmi2Integer,
                value: *const $crate::fmi2::ffi::fmi2Real) -> $crate::fmi2::ffi::fmi2Status;
            fmi2GetRealOutputDerivatives = get_real_output_derivatives(c: $crate::fmi2::ffi::fmi2Component,
                vr: *const $crate::fmi2::ffi::fmi2ValueReference, nvr: usize, order: *const $crate::fmi2::ffi::fmi2Integer,
                value: *mut $crate::fmi2::ffi::fmi2Real) -> $crate::fmi2::ffi::fmi2Status;
            fmi2DoStep = do_step(c: $crate::fmi2::ffi::fmi2Component, current_communication_point: $crate::fmi2::ffi::fmi2Real,
                communication_step_size: $crate::fmi2::ffi::fmi2Real, no_set_prior: $crate::fmi2::ffi::fmi2Boolean) -> $crate::fmi2::ffi::fmi2Status;
            fmi2CancelStep = cancel_step(c: $crate::fmi2::ffi::fmi2Component) -> $crate::fmi2::ffi::fmi2Status;
            fmi2GetStatus = get_status(c: $crate::fmi2::ffi::fmi2Component, s: $crate::fmi2::ffi::fmi2StatusKind,
                value: *mut $crate::fmi2::ffi::fmi2Status) -> $crate::fmi2::ffi::fmi2Status;
            fmi2GetRealStatus = get_real_status(c: $crate::fmi2::ffi::fmi2Component, s: $crate::fmi2::ffi::fmi2StatusKind,
                value: *mut $crate::fmi2::ffi::fmi2Real) -> $crate::fmi2::ffi::fmi2Status;
            fmi2GetIntegerStatus = get_integer_status(c: $crate::fmi2::ffi::fmi2Component, s: $crate::fmi2::ffi::fmi2StatusKind,
                value: *mut $crate::fmi2::ffi::fmi2Integer) -> $crate::fmi2::ffi::fmi2Status;
            fmi2GetBooleanStatus = get_boolean_status(c: $crate::fmi2::ffi::fmi2Component, s: $crate::fmi2::ffi::fmi2StatusKind,
                value: *mut $crate::fmi2::ffi::fmi2Boolean) -> $crate::fmi2::ffi::fmi2Status;
            fmi2GetStringStatus = get_string_status(c: $crate::fmi2::ffi::fmi2Component, s: $crate::fmi2::ffi::fmi2StatusKind,
                value: *mut $crate::fmi2::ffi::fmi2String) -> $crate::fmi2::ffi::fmi2Status;
        );
    };
    (@functions $model:ty, $cfg:meta; $($name:ident = $body:ident() -> $ret:ty;)*) => {
        $(
            #[cfg_attr($cfg, unsafe(no_mangle))]
            pub extern "C" fn $name() -> $ret {
                $crate::fmi2::ffi::$body()
            }
        )*
    };
    (@model_functions $model:ty, $cfg:meta;
        $($name:ident = $body:ident($($arg:ident: $ty:ty),*) -> $ret:ty;)*) => {
        $(
            #[cfg_attr($cfg, unsafe(no_mangle))]
            #[allow(non_snake_case, clippy::too_many_arguments)]
            pub extern "C" fn $name($($arg: $ty),*) -> $ret {
                $crate::fmi2::ffi::$body::<$model>($($arg),*)
            }
        )*
    };
}
