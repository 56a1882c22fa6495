//! The 75 FMI 3.0 Co-Simulation functions (FMI 3.0 `fmi3Functions.h`), generic over the model
//! ([`Fmi3Model`]), and [`export_fmi3!`](crate::export_fmi3), which gives them their C names for
//! one model type in the crate that invokes it. With [`crate::ffi`] and [`crate::fmi2::ffi`] the
//! layer's only places with `unsafe`: it checks every pointer, turns C data into Rust data, and
//! calls the model's safe instance. Every call with an instance goes through [`guarded3`], the
//! layer's `guarded`: null check, calling-sequence check, the layer's `quiet_panic::catch` (a
//! panic becomes `fmi3Fatal` with its message and place, on the importer's logger only), and the
//! move to the error state after `fmi3Error`.
//!
//! The FMUs are Co-Simulation only, without event mode, clocks, intermediate update or
//! derivatives: the functions of those capabilities answer `fmi3Error` with a message naming
//! the capability flag, and fmi3InstantiateModelExchange / fmi3InstantiateScheduledExecution
//! return null after logging why.
//!
//! The C types are written here (FMI 3.0 `fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`) so that
//! no crate needs bindgen. `fmi3Boolean` is C's `bool`: it is read as a byte and any non-zero
//! byte is true, so no byte the importer passes is an invalid Rust `bool`.

#![allow(non_snake_case, non_camel_case_types)]
#![allow(clippy::not_unsafe_ptr_arg_deref, clippy::too_many_arguments)]

use super::Fmi3Model;
use super::state_machine::Call;
use crate::ffi::{Component, Environment, c_string, guarded, input_slice, output_slice};
use crate::ffi::{read_string, state_slot};
use crate::logger::LogSink;
use crate::quiet_panic;
use crate::resource::resource_directory;
use crate::state_calls::{self, StateFunctions};
use crate::{LogCategory, Standard, Status};
use std::ffi::{c_char, c_int, c_void};
use std::path::PathBuf;

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// C `bool`, one byte.
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
/// C `bool`, one byte.
pub type fmi3Clock = u8;
/// `fmi3Status`, passed as a plain int so that no out-of-range value is ever an invalid enum.
pub type fmi3Status = c_int;
/// `fmi3DependencyKind`, never written (dependencies are not provided).
pub type fmi3DependencyKind = c_int;
/// `fmi3IntervalQualifier`, never written (no clocks).
pub type fmi3IntervalQualifier = c_int;

const FMI3_TRUE: fmi3Boolean = 1;
const FMI3_FALSE: fmi3Boolean = 0;

/// `fmi3LogMessageCallback`: (instanceEnvironment, status, category, message).
pub type fmi3LogMessageCallback =
    unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);
/// `fmi3IntermediateUpdateCallback`, `fmi3ClockUpdateCallback`, `fmi3LockPreemptionCallback`,
/// `fmi3UnlockPreemptionCallback`: never called (no intermediate update, no clocks), so only
/// carried as pointers.
pub type fmi3CallbackNeverCalled = *const c_void;

/// Calls the importer's `logger`.
fn call_logger(
    logger: fmi3LogMessageCallback,
    environment: fmi3InstanceEnvironment,
    status: Status,
    category: &str,
    message: &str,
) {
    let category = c_string(category);
    let message = c_string(message);
    // SAFETY: the logger is the importer's function of the fmi3LogMessageCallback type; both
    // strings are valid NUL-terminated C strings that outlive the call.
    unsafe {
        logger(
            environment,
            status as fmi3Status,
            category.as_ptr(),
            message.as_ptr(),
        )
    };
}

/// Runs `body` for the instance `c` through the layer's [`guarded`] (null check,
/// calling-sequence check, panic catching, the move to the error or fatal state).
fn guarded3<M: Fmi3Model>(
    c: fmi3Instance,
    call: Call,
    function: &str,
    body: impl FnOnce(&mut Component<M>) -> Status,
) -> fmi3Status {
    // FMI 3.0 has no fmi3Pending.
    guarded::<M, Call>(c, call, function, body).min(Status::Fatal) as fmi3Status
}

fn null_argument<M: Fmi3Model>(fmu: &M, function: &str, argument: &str) -> Status {
    fmu.error(&crate::ffi::null_argument_message(function, argument))
}

// ---------------------------------------------------------------------------------------
// Version, logging

pub fn fmi3GetVersion<M: Fmi3Model>() -> *const c_char {
    c"3.0".as_ptr()
}

pub fn fmi3SetDebugLogging<M: Fmi3Model>(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    guarded3::<M>(
        instance,
        Call::SetDebugLogging,
        "fmi3SetDebugLogging",
        |c: &mut Component<M>| {
            let on = loggingOn != FMI3_FALSE;
            let function = "fmi3SetDebugLogging";
            crate::ffi::set_debug_logging(&mut c.instance, function, on, categories, nCategories)
        },
    )
}

// ---------------------------------------------------------------------------------------
// Creation and destruction

/// Logs through `logger` before an instance exists.
fn log_without_instance(
    logger: Option<fmi3LogMessageCallback>,
    environment: fmi3InstanceEnvironment,
    status: Status,
    message: &str,
) {
    if let Some(logger) = logger {
        call_logger(
            logger,
            environment,
            status,
            LogCategory::for_status(status).name(),
            message,
        );
    }
}

pub fn fmi3InstantiateModelExchange<M: Fmi3Model>(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    let _ = quiet_panic::catch(|| {
        log_without_instance(
            logMessage,
            instanceEnvironment,
            Status::Error,
            "fmi3InstantiateModelExchange: this FMU is Co-Simulation only (modelDescription.xml \
             has no ModelExchange element); use fmi3InstantiateCoSimulation",
        )
    });
    std::ptr::null_mut()
}

pub fn fmi3InstantiateScheduledExecution<M: Fmi3Model>(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    _clockUpdate: fmi3CallbackNeverCalled,
    _lockPreemption: fmi3CallbackNeverCalled,
    _unlockPreemption: fmi3CallbackNeverCalled,
) -> fmi3Instance {
    let _ = quiet_panic::catch(|| {
        log_without_instance(
            logMessage,
            instanceEnvironment,
            Status::Error,
            "fmi3InstantiateScheduledExecution: this FMU is Co-Simulation only \
             (modelDescription.xml has no ScheduledExecution element); use \
             fmi3InstantiateCoSimulation",
        )
    });
    std::ptr::null_mut()
}

/// The resources directory of `fmi3InstantiateCoSimulation`'s `resourcePath`: FMI 3.0 gives
/// an absolute path; a `file:` URI, as FMI 2.0 gives it, is accepted too.
fn resource_path(path: &str) -> Result<PathBuf, String> {
    if path.is_empty() {
        Err("resourcePath is empty".into())
    } else if path.starts_with("file:") {
        resource_directory(path).map_err(|e| e.to_string())
    } else {
        Ok(PathBuf::from(path))
    }
}

pub fn fmi3InstantiateCoSimulation<M: Fmi3Model>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<fmi3LogMessageCallback>,
    _intermediateUpdate: fmi3CallbackNeverCalled,
) -> fmi3Instance {
    let result = quiet_panic::catch(|| {
        let fail = |message: &str| {
            log_without_instance(logMessage, instanceEnvironment, Status::Error, message);
            std::ptr::null_mut()
        };
        let Some(name) = read_string(instanceName) else {
            return fail(
                "fmi3InstantiateCoSimulation: instanceName is null or not UTF-8 (allowed: a \
                 UTF-8 string)",
            );
        };
        match read_string(instantiationToken) {
            Some(token) if token == M::instantiation_token() => {}
            token => {
                return fail(&format!(
                    "fmi3InstantiateCoSimulation ({name}): instantiationToken = {:?} does not \
                     match this binary's {} (the modelDescription.xml and the binary are from \
                     different builds)",
                    token.unwrap_or("<null>"),
                    M::instantiation_token()
                ));
            }
        }
        if eventModeUsed != FMI3_FALSE {
            return fail(&format!(
                "fmi3InstantiateCoSimulation ({name}): eventModeUsed = true is not supported \
                 (hasEventMode = false: fmi3DoStep never stops at an event)"
            ));
        }
        if nRequiredIntermediateVariables != 0 {
            return fail(&format!(
                "fmi3InstantiateCoSimulation ({name}): nRequiredIntermediateVariables = \
                 {nRequiredIntermediateVariables} is outside the allowed range [0, 0] \
                 (providesIntermediateUpdate = false)"
            ));
        }
        let resource_dir = match read_string(resourcePath).map(resource_path) {
            Some(Ok(dir)) => Some(dir),
            Some(Err(e)) => {
                log_without_instance(
                    logMessage,
                    instanceEnvironment,
                    Status::Warning,
                    &format!(
                        "fmi3InstantiateCoSimulation ({name}): {e}; {}",
                        M::WITHOUT_RESOURCES
                    ),
                );
                None
            }
            None => None,
        };
        let logger: Option<LogSink> = logMessage.map(|logger| {
            let environment = Environment(instanceEnvironment);
            Box::new(move |status: Status, category: &str, message: &str| {
                let environment = &environment;
                call_logger(logger, environment.0, status, category, message)
            }) as LogSink
        });
        let instance = M::instantiate(
            Standard::Fmi3,
            name,
            resource_dir,
            logger,
            loggingOn != FMI3_FALSE,
        );
        Component::into_pointer(instance)
    });
    result.unwrap_or(std::ptr::null_mut())
}

pub fn fmi3FreeInstance<M: Fmi3Model>(instance: fmi3Instance) {
    crate::ffi::free_instance::<M>(instance)
}

// ---------------------------------------------------------------------------------------
// Configuration, initialization, termination, reset

pub fn fmi3EnterConfigurationMode<M: Fmi3Model>(instance: fmi3Instance) -> fmi3Status {
    guarded3::<M>(
        instance,
        Call::EnterConfigurationMode,
        "fmi3EnterConfigurationMode",
        |c| c.instance.enter_configuration_mode(),
    )
}

pub fn fmi3ExitConfigurationMode<M: Fmi3Model>(instance: fmi3Instance) -> fmi3Status {
    guarded3::<M>(
        instance,
        Call::ExitConfigurationMode,
        "fmi3ExitConfigurationMode",
        |c| c.instance.exit_configuration_mode(),
    )
}

pub fn fmi3EnterInitializationMode<M: Fmi3Model>(
    instance: fmi3Instance,
    _toleranceDefined: fmi3Boolean,
    _tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    guarded3::<M>(
        instance,
        Call::EnterInitializationMode,
        "fmi3EnterInitializationMode",
        |c| {
            let stop = (stopTimeDefined != FMI3_FALSE).then_some(stopTime);
            c.instance.enter_initialization_mode(startTime, stop)
        },
    )
}

pub fn fmi3ExitInitializationMode<M: Fmi3Model>(instance: fmi3Instance) -> fmi3Status {
    guarded3::<M>(
        instance,
        Call::ExitInitializationMode,
        "fmi3ExitInitializationMode",
        |c| c.instance.exit_initialization_mode(),
    )
}

pub fn fmi3Terminate<M: Fmi3Model>(instance: fmi3Instance) -> fmi3Status {
    guarded3::<M>(instance, Call::Terminate, "fmi3Terminate", |c| {
        c.instance.terminate()
    })
}

pub fn fmi3Reset<M: Fmi3Model>(instance: fmi3Instance) -> fmi3Status {
    guarded3::<M>(instance, Call::Reset, "fmi3Reset", |c| c.instance.reset())
}

// ---------------------------------------------------------------------------------------
// Getting and setting variable values

/// The value references and the output array of a getter.
fn get_arrays<'a, M: Fmi3Model, T>(
    c: &Component<M>,
    function: &str,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut T,
    nValues: usize,
) -> Result<(&'a [u32], &'a mut [T]), Status> {
    let Some(references) = input_slice(valueReferences, nValueReferences) else {
        return Err(null_argument(&c.instance, function, "valueReferences"));
    };
    let Some(out) = output_slice(values, nValues) else {
        return Err(null_argument(&c.instance, function, "values"));
    };
    Ok((references, out))
}

/// The value references and the input array of a setter.
fn set_arrays<'a, M: Fmi3Model, T>(
    c: &Component<M>,
    function: &str,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const T,
    nValues: usize,
) -> Result<(&'a [u32], &'a [T]), Status> {
    let Some(references) = input_slice(valueReferences, nValueReferences) else {
        return Err(null_argument(&c.instance, function, "valueReferences"));
    };
    let Some(input) = input_slice(values, nValues) else {
        return Err(null_argument(&c.instance, function, "values"));
    };
    Ok((references, input))
}

pub fn fmi3GetFloat64<M: Fmi3Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    guarded3::<M>(instance, Call::Get, "fmi3GetFloat64", |c| match get_arrays(
        c,
        "fmi3GetFloat64",
        valueReferences,
        nValueReferences,
        values,
        nValues,
    ) {
        Ok((references, out)) => c.instance.get_float64(references, out),
        Err(status) => status,
    })
}

pub fn fmi3GetInt32<M: Fmi3Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    guarded3::<M>(instance, Call::Get, "fmi3GetInt32", |c| {
        match get_arrays(
            c,
            "fmi3GetInt32",
            valueReferences,
            nValueReferences,
            values,
            nValues,
        ) {
            Ok((references, out)) => c.instance.get_int32(references, out),
            Err(status) => status,
        }
    })
}

pub fn fmi3GetBoolean<M: Fmi3Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    guarded3::<M>(instance, Call::Get, "fmi3GetBoolean", |c| match get_arrays(
        c,
        "fmi3GetBoolean",
        valueReferences,
        nValueReferences,
        values,
        nValues,
    ) {
        Ok((references, out)) => {
            let mut flags = vec![false; out.len()];
            let status = c.instance.get_boolean(references, &mut flags);
            if status <= Status::Warning {
                for (slot, flag) in out.iter_mut().zip(flags) {
                    *slot = if flag { FMI3_TRUE } else { FMI3_FALSE };
                }
            }
            status
        }
        Err(status) => status,
    })
}

pub fn fmi3GetString<M: Fmi3Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> fmi3Status {
    guarded3::<M>(instance, Call::Get, "fmi3GetString", |c| {
        match get_arrays(
            c,
            "fmi3GetString",
            valueReferences,
            nValueReferences,
            values,
            nValues,
        ) {
            Ok((references, out)) => {
                let mut texts = vec![String::new(); out.len()];
                let status = c.instance.get_string(references, &mut texts);
                if status <= Status::Warning {
                    c.strings = texts.iter().map(|t| c_string(t)).collect();
                    // A CString's heap buffer stays put while it lives in `c.strings`.
                    for (slot, text) in out.iter_mut().zip(&c.strings) {
                        *slot = text.as_ptr();
                    }
                }
                status
            }
            Err(status) => status,
        }
    })
}

pub fn fmi3SetFloat64<M: Fmi3Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    guarded3::<M>(instance, Call::Set, "fmi3SetFloat64", |c| match set_arrays(
        c,
        "fmi3SetFloat64",
        valueReferences,
        nValueReferences,
        values,
        nValues,
    ) {
        Ok((references, input)) => c.instance.set_float64(references, input),
        Err(status) => status,
    })
}

pub fn fmi3SetInt32<M: Fmi3Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    guarded3::<M>(instance, Call::Set, "fmi3SetInt32", |c| {
        match set_arrays(
            c,
            "fmi3SetInt32",
            valueReferences,
            nValueReferences,
            values,
            nValues,
        ) {
            Ok((references, input)) => c.instance.set_int32(references, input),
            Err(status) => status,
        }
    })
}

pub fn fmi3SetBoolean<M: Fmi3Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    guarded3::<M>(instance, Call::Set, "fmi3SetBoolean", |c| match set_arrays(
        c,
        "fmi3SetBoolean",
        valueReferences,
        nValueReferences,
        values,
        nValues,
    ) {
        Ok((references, input)) => {
            let flags: Vec<bool> = input.iter().map(|b| *b != FMI3_FALSE).collect();
            c.instance.set_boolean(references, &flags)
        }
        Err(status) => status,
    })
}

pub fn fmi3SetString<M: Fmi3Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    guarded3::<M>(instance, Call::Set, "fmi3SetString", |c| {
        match set_arrays(
            c,
            "fmi3SetString",
            valueReferences,
            nValueReferences,
            values,
            nValues,
        ) {
            Ok((references, input)) => {
                let mut texts = Vec::with_capacity(input.len());
                for (i, p) in input.iter().enumerate() {
                    match read_string(*p) {
                        Some(text) => texts.push(text),
                        None => {
                            return c.instance.error(&format!(
                                "fmi3SetString: value {i} is null or not UTF-8 (allowed: a \
                                 UTF-8 string); nothing was set"
                            ));
                        }
                    }
                }
                c.instance.set_string(references, &texts)
            }
            Err(status) => status,
        }
    })
}

pub fn fmi3GetUInt64<M: Fmi3Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    guarded3::<M>(instance, Call::Get, "fmi3GetUInt64", |c| {
        match get_arrays(
            c,
            "fmi3GetUInt64",
            valueReferences,
            nValueReferences,
            values,
            nValues,
        ) {
            Ok((references, out)) => c.instance.get_uint64(references, out),
            Err(status) => status,
        }
    })
}

pub fn fmi3SetUInt64<M: Fmi3Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    guarded3::<M>(instance, Call::Set, "fmi3SetUInt64", |c| {
        match set_arrays(
            c,
            "fmi3SetUInt64",
            valueReferences,
            nValueReferences,
            values,
            nValues,
        ) {
            Ok((references, input)) => c.instance.set_uint64(references, input),
            Err(status) => status,
        }
    })
}

/// A getter and a setter of a type no variable of this FMU has.
macro_rules! no_variables_of_type {
    ($get:ident, $set:ident, $ty:ty, $name:literal) => {
        pub fn $get<M: Fmi3Model>(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *mut $ty,
            _nValues: usize,
        ) -> fmi3Status {
            guarded3::<M>(
                instance,
                Call::Get,
                stringify!($get),
                |c| match input_slice(valueReferences, nValueReferences) {
                    Some(references) => {
                        c.instance
                            .no_variables_of_type(stringify!($get), $name, references)
                    }
                    None => null_argument(&c.instance, stringify!($get), "valueReferences"),
                },
            )
        }

        pub fn $set<M: Fmi3Model>(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *const $ty,
            _nValues: usize,
        ) -> fmi3Status {
            guarded3::<M>(
                instance,
                Call::Set,
                stringify!($set),
                |c| match input_slice(valueReferences, nValueReferences) {
                    Some(references) => {
                        c.instance
                            .no_variables_of_type(stringify!($set), $name, references)
                    }
                    None => null_argument(&c.instance, stringify!($set), "valueReferences"),
                },
            )
        }
    };
}

no_variables_of_type!(fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, "Float32");
no_variables_of_type!(fmi3GetInt8, fmi3SetInt8, fmi3Int8, "Int8");
no_variables_of_type!(fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, "UInt8");
no_variables_of_type!(fmi3GetInt16, fmi3SetInt16, fmi3Int16, "Int16");
no_variables_of_type!(fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, "UInt16");
no_variables_of_type!(fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32, "UInt32");
no_variables_of_type!(fmi3GetInt64, fmi3SetInt64, fmi3Int64, "Int64");

pub fn fmi3GetBinary<M: Fmi3Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    _values: *mut fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    guarded3::<M>(instance, Call::Get, "fmi3GetBinary", |c| match input_slice(
        valueReferences,
        nValueReferences,
    ) {
        Some(references) => c
            .instance
            .no_variables_of_type("fmi3GetBinary", "Binary", references),
        None => null_argument(&c.instance, "fmi3GetBinary", "valueReferences"),
    })
}

pub fn fmi3SetBinary<M: Fmi3Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    _values: *const fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    guarded3::<M>(instance, Call::Set, "fmi3SetBinary", |c| match input_slice(
        valueReferences,
        nValueReferences,
    ) {
        Some(references) => c
            .instance
            .no_variables_of_type("fmi3SetBinary", "Binary", references),
        None => null_argument(&c.instance, "fmi3SetBinary", "valueReferences"),
    })
}

// ---------------------------------------------------------------------------------------
// FMU state

/// The FMI 3.0 names of the state functions.
const STATE_FUNCTIONS: StateFunctions = StateFunctions {
    get: "fmi3GetFMUState",
    set: "fmi3SetFMUState",
    free: "fmi3FreeFMUState",
    size: "fmi3SerializedFMUStateSize",
    serialize: "fmi3SerializeFMUState",
    deserialize: "fmi3DeserializeFMUState",
    argument: "FMUState",
};

pub fn fmi3GetFMUState<M: Fmi3Model>(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    let names = &STATE_FUNCTIONS;
    guarded3::<M>(instance, Call::GetFmuState, names.get, |c| {
        state_calls::get(&c.instance, &mut c.states, names, state_slot(FMUState))
    })
}

pub fn fmi3SetFMUState<M: Fmi3Model>(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    let names = &STATE_FUNCTIONS;
    guarded3::<M>(instance, Call::SetFmuState, names.set, |c| {
        state_calls::set(&mut c.instance, &c.states, names, FMUState)
    })
}

pub fn fmi3FreeFMUState<M: Fmi3Model>(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    let names = &STATE_FUNCTIONS;
    guarded3::<M>(instance, Call::FreeFmuState, names.free, |c| {
        state_calls::free(&c.instance, &mut c.states, names, state_slot(FMUState))
    })
}

pub fn fmi3SerializedFMUStateSize<M: Fmi3Model>(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    let names = &STATE_FUNCTIONS;
    guarded3::<M>(instance, Call::SerializedFmuStateSize, names.size, |c| {
        state_calls::size(
            &c.instance,
            &c.states,
            names,
            FMUState,
            output_slice(size, 1),
        )
    })
}

pub fn fmi3SerializeFMUState<M: Fmi3Model>(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    let names = &STATE_FUNCTIONS;
    guarded3::<M>(instance, Call::SerializeFmuState, names.serialize, |c| {
        let out = |n| output_slice(serializedState, n);
        state_calls::serialize(&c.instance, &c.states, names, (FMUState, size), out, |b| b)
    })
}

pub fn fmi3DeserializeFMUState<M: Fmi3Model>(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    let names = &STATE_FUNCTIONS;
    guarded3::<M>(
        instance,
        Call::DeserializeFmuState,
        names.deserialize,
        |c| {
            let bytes = input_slice(serializedState, size);
            state_calls::deserialize(
                &mut c.instance,
                &mut c.states,
                names,
                bytes,
                state_slot(FMUState),
            )
        },
    )
}

// ---------------------------------------------------------------------------------------
// Stepping

pub fn fmi3DoStep<M: Fmi3Model>(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    guarded3::<M>(instance, Call::DoStep, "fmi3DoStep", |c| {
        let status = c
            .instance
            .do_step(currentCommunicationPoint, communicationStepSize);
        // The FMU has no events, never asks to end the simulation and never returns early;
        // the step either reached t + h or left the time where it was. A null out-argument is
        // skipped rather than written through.
        for flag in [eventHandlingNeeded, terminateSimulation, earlyReturn] {
            if let Some(out) = output_slice(flag, 1) {
                out[0] = FMI3_FALSE;
            }
        }
        if let Some(out) = output_slice(lastSuccessfulTime, 1) {
            out[0] = c.instance.time();
        }
        status
    })
}

// ---------------------------------------------------------------------------------------
// Capabilities the FMU does not declare

/// A function of a capability the FMU does not declare: fmi3Error with a message saying why.
macro_rules! not_provided {
    ($name:ident ( $($argument:ident : $type:ty),* ) => $why:literal) => {
        pub fn $name<M: Fmi3Model>(instance: fmi3Instance, $($argument: $type),*) -> fmi3Status {
            $(let _ = $argument;)*
            guarded3::<M>(instance, Call::NotProvided, stringify!($name), |c| {
                c.instance.not_provided(stringify!($name), $why)
            })
        }
    };
}

not_provided!(fmi3EnterEventMode() => "hasEventMode = false");
not_provided!(fmi3EnterStepMode() =>
    "hasEventMode = false: fmi3ExitInitializationMode enters Step Mode itself");
not_provided!(fmi3EvaluateDiscreteStates() => "providesEvaluateDiscreteStates = false");
not_provided!(fmi3UpdateDiscreteStates(
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64
) => "hasEventMode = false");
not_provided!(fmi3GetClock(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Clock
) => "the FMU has no clocks");
not_provided!(fmi3SetClock(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Clock
) => "the FMU has no clocks");
not_provided!(fmi3GetIntervalDecimal(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *mut fmi3Float64,
    qualifiers: *mut fmi3IntervalQualifier
) => "the FMU has no clocks");
not_provided!(fmi3GetIntervalFraction(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
    qualifiers: *mut fmi3IntervalQualifier
) => "the FMU has no clocks");
not_provided!(fmi3GetShiftDecimal(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *mut fmi3Float64
) => "the FMU has no clocks");
not_provided!(fmi3GetShiftFraction(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64
) => "the FMU has no clocks");
not_provided!(fmi3SetIntervalDecimal(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *const fmi3Float64
) => "the FMU has no clocks");
not_provided!(fmi3SetIntervalFraction(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64
) => "the FMU has no clocks");
not_provided!(fmi3SetShiftDecimal(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *const fmi3Float64
) => "the FMU has no clocks");
not_provided!(fmi3SetShiftFraction(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64
) => "the FMU has no clocks");
not_provided!(fmi3ActivateModelPartition(
    clockReference: fmi3ValueReference,
    activationTime: fmi3Float64
) => "the FMU is Co-Simulation only (no ScheduledExecution)");
not_provided!(fmi3GetNumberOfVariableDependencies(
    valueReference: fmi3ValueReference,
    nDependencies: *mut usize
) => "providesPerElementDependencies = false (ModelStructure declares the dependencies)");
not_provided!(fmi3GetVariableDependencies(
    dependent: fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: usize
) => "providesPerElementDependencies = false (ModelStructure declares the dependencies)");
not_provided!(fmi3GetDirectionalDerivative(
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize
) => "providesDirectionalDerivatives = false");
not_provided!(fmi3GetAdjointDerivative(
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize
) => "providesAdjointDerivatives = false");
not_provided!(fmi3GetOutputDerivatives(
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize
) => "maxOutputDerivativeOrder = 0");
not_provided!(fmi3EnterContinuousTimeMode() => "the FMU is Co-Simulation only (no ModelExchange)");
not_provided!(fmi3CompletedIntegratorStep(
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean
) => "the FMU is Co-Simulation only (no ModelExchange)");
not_provided!(fmi3SetTime(time: fmi3Float64) =>
    "the FMU is Co-Simulation only (no ModelExchange): time advances with fmi3DoStep");
not_provided!(fmi3SetContinuousStates(
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize
) => "the FMU is Co-Simulation only (no ModelExchange)");
not_provided!(fmi3GetContinuousStateDerivatives(
    derivatives: *mut fmi3Float64,
    nContinuousStates: usize
) => "the FMU is Co-Simulation only (no ModelExchange)");
not_provided!(fmi3GetEventIndicators(
    eventIndicators: *mut fmi3Float64,
    nEventIndicators: usize
) => "the FMU is Co-Simulation only (no ModelExchange)");
not_provided!(fmi3GetContinuousStates(
    continuousStates: *mut fmi3Float64,
    nContinuousStates: usize
) => "the FMU is Co-Simulation only (no ModelExchange)");
not_provided!(fmi3GetNominalsOfContinuousStates(
    nominals: *mut fmi3Float64,
    nContinuousStates: usize
) => "the FMU is Co-Simulation only (no ModelExchange)");
not_provided!(fmi3GetNumberOfEventIndicators(nEventIndicators: *mut usize) =>
    "the FMU is Co-Simulation only (no ModelExchange)");
not_provided!(fmi3GetNumberOfContinuousStates(nContinuousStates: *mut usize) =>
    "the FMU is Co-Simulation only (no ModelExchange)");

/// Exports the 75 FMI 3.0 functions under their C names for the model type `$model` (an
/// [`Fmi3Model`]), in a module `fmi3_exports` of the invoking crate, when `$cfg` holds (as
/// [`export_fmi2!`](crate::export_fmi2) does for FMI 2.0).
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        $crate::export_fmi3!($model, all());
    };
    ($model:ty, $cfg:meta) => {
        /// The model whose FMI 3.0 functions this crate exports.
        #[doc(hidden)]
        pub type Fmi3ExportedModel = $model;

        /// The FMI 3.0 C functions of [`Fmi3ExportedModel`].
        #[doc(hidden)]
        #[allow(non_snake_case, clippy::too_many_arguments)]
        pub mod fmi3_exports {
            use super::Fmi3ExportedModel as Model;
            use $crate::fmi3::ffi::*;
            use std::ffi::c_char;

            $crate::export_fmi3!(@functions $cfg;
            fmi3GetVersion() -> *const c_char;
            fmi3SetDebugLogging(instance: fmi3Instance, loggingOn: fmi3Boolean,
                nCategories: usize, categories: *const fmi3String) -> fmi3Status;
            fmi3InstantiateModelExchange(_instanceName: fmi3String,
                _instantiationToken: fmi3String, _resourcePath: fmi3String, _visible: fmi3Boolean,
                _loggingOn: fmi3Boolean, instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: Option<fmi3LogMessageCallback>) -> fmi3Instance;
            fmi3InstantiateScheduledExecution(_instanceName: fmi3String,
                _instantiationToken: fmi3String, _resourcePath: fmi3String, _visible: fmi3Boolean,
                _loggingOn: fmi3Boolean, instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: Option<fmi3LogMessageCallback>, _clockUpdate: fmi3CallbackNeverCalled,
                _lockPreemption: fmi3CallbackNeverCalled,
                _unlockPreemption: fmi3CallbackNeverCalled) -> fmi3Instance;
            fmi3InstantiateCoSimulation(instanceName: fmi3String, instantiationToken: fmi3String,
                resourcePath: fmi3String, _visible: fmi3Boolean, loggingOn: fmi3Boolean,
                eventModeUsed: fmi3Boolean, _earlyReturnAllowed: fmi3Boolean,
                _requiredIntermediateVariables: *const fmi3ValueReference,
                nRequiredIntermediateVariables: usize,
                instanceEnvironment: fmi3InstanceEnvironment,
                logMessage: Option<fmi3LogMessageCallback>,
                _intermediateUpdate: fmi3CallbackNeverCalled) -> fmi3Instance;
            fmi3FreeInstance(instance: fmi3Instance);
            fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status;
            fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status;
            fmi3EnterInitializationMode(instance: fmi3Instance, _toleranceDefined: fmi3Boolean,
                _tolerance: fmi3Float64, startTime: fmi3Float64, stopTimeDefined: fmi3Boolean,
                stopTime: fmi3Float64) -> fmi3Status;
            fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status;
            fmi3Terminate(instance: fmi3Instance) -> fmi3Status;
            fmi3Reset(instance: fmi3Instance) -> fmi3Status;
            fmi3GetFloat64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, values: *mut fmi3Float64, nValues: usize) -> fmi3Status;
            fmi3GetInt32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, values: *mut fmi3Int32, nValues: usize) -> fmi3Status;
            fmi3GetBoolean(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, values: *mut fmi3Boolean, nValues: usize) -> fmi3Status;
            fmi3GetString(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, values: *mut fmi3String, nValues: usize) -> fmi3Status;
            fmi3SetFloat64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, values: *const fmi3Float64, nValues: usize) -> fmi3Status;
            fmi3SetInt32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, values: *const fmi3Int32, nValues: usize) -> fmi3Status;
            fmi3SetBoolean(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, values: *const fmi3Boolean, nValues: usize) -> fmi3Status;
            fmi3SetString(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, values: *const fmi3String, nValues: usize) -> fmi3Status;
            fmi3GetUInt64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, values: *mut fmi3UInt64, nValues: usize) -> fmi3Status;
            fmi3SetUInt64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, values: *const fmi3UInt64, nValues: usize) -> fmi3Status;
            fmi3GetBinary(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _valueSizes: *mut usize, _values: *mut fmi3Binary,
                _nValues: usize) -> fmi3Status;
            fmi3SetBinary(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _valueSizes: *const usize, _values: *const fmi3Binary,
                _nValues: usize) -> fmi3Status;
            fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
            fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status;
            fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
            fmi3SerializedFMUStateSize(instance: fmi3Instance, FMUState: fmi3FMUState,
                size: *mut usize) -> fmi3Status;
            fmi3SerializeFMUState(instance: fmi3Instance, FMUState: fmi3FMUState,
                serializedState: *mut fmi3Byte, size: usize) -> fmi3Status;
            fmi3DeserializeFMUState(instance: fmi3Instance, serializedState: *const fmi3Byte,
                size: usize, FMUState: *mut fmi3FMUState) -> fmi3Status;
            fmi3DoStep(instance: fmi3Instance, currentCommunicationPoint: fmi3Float64,
                communicationStepSize: fmi3Float64,
                _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
                eventHandlingNeeded: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean,
                earlyReturn: *mut fmi3Boolean, lastSuccessfulTime: *mut fmi3Float64) -> fmi3Status;
            fmi3GetFloat32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _values: *mut fmi3Float32, _nValues: usize) -> fmi3Status;
            fmi3SetFloat32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _values: *const fmi3Float32, _nValues: usize
                ) -> fmi3Status;
            fmi3GetInt8(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _values: *mut fmi3Int8, _nValues: usize) -> fmi3Status;
            fmi3SetInt8(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _values: *const fmi3Int8, _nValues: usize) -> fmi3Status;
            fmi3GetUInt8(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _values: *mut fmi3UInt8, _nValues: usize) -> fmi3Status;
            fmi3SetUInt8(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _values: *const fmi3UInt8, _nValues: usize) -> fmi3Status;
            fmi3GetInt16(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _values: *mut fmi3Int16, _nValues: usize) -> fmi3Status;
            fmi3SetInt16(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _values: *const fmi3Int16, _nValues: usize) -> fmi3Status;
            fmi3GetUInt16(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _values: *mut fmi3UInt16, _nValues: usize) -> fmi3Status;
            fmi3SetUInt16(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _values: *const fmi3UInt16, _nValues: usize) -> fmi3Status;
            fmi3GetUInt32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _values: *mut fmi3UInt32, _nValues: usize) -> fmi3Status;
            fmi3SetUInt32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _values: *const fmi3UInt32, _nValues: usize) -> fmi3Status;
            fmi3GetInt64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _values: *mut fmi3Int64, _nValues: usize) -> fmi3Status;
            fmi3SetInt64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, _values: *const fmi3Int64, _nValues: usize) -> fmi3Status;
            fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status;
            fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status;
            fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status;
            fmi3UpdateDiscreteStates(instance: fmi3Instance,
                discreteStatesNeedUpdate: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean,
                nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
                valuesOfContinuousStatesChanged: *mut fmi3Boolean,
                nextEventTimeDefined: *mut fmi3Boolean, nextEventTime: *mut fmi3Float64
                ) -> fmi3Status;
            fmi3GetClock(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, values: *mut fmi3Clock) -> fmi3Status;
            fmi3SetClock(instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, values: *const fmi3Clock) -> fmi3Status;
            fmi3GetIntervalDecimal(instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier) -> fmi3Status;
            fmi3GetIntervalFraction(instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64,
                qualifiers: *mut fmi3IntervalQualifier) -> fmi3Status;
            fmi3GetShiftDecimal(instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                shifts: *mut fmi3Float64) -> fmi3Status;
            fmi3GetShiftFraction(instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64) -> fmi3Status;
            fmi3SetIntervalDecimal(instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                intervals: *const fmi3Float64) -> fmi3Status;
            fmi3SetIntervalFraction(instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) -> fmi3Status;
            fmi3SetShiftDecimal(instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                shifts: *const fmi3Float64) -> fmi3Status;
            fmi3SetShiftFraction(instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                counters: *const fmi3UInt64, resolutions: *const fmi3UInt64) -> fmi3Status;
            fmi3ActivateModelPartition(instance: fmi3Instance, clockReference: fmi3ValueReference,
                activationTime: fmi3Float64) -> fmi3Status;
            fmi3GetNumberOfVariableDependencies(instance: fmi3Instance,
                valueReference: fmi3ValueReference, nDependencies: *mut usize) -> fmi3Status;
            fmi3GetVariableDependencies(instance: fmi3Instance, dependent: fmi3ValueReference,
                elementIndicesOfDependent: *mut usize, independents: *mut fmi3ValueReference,
                elementIndicesOfIndependents: *mut usize,
                dependencyKinds: *mut fmi3DependencyKind, nDependencies: usize) -> fmi3Status;
            fmi3GetDirectionalDerivative(instance: fmi3Instance,
                unknowns: *const fmi3ValueReference, nUnknowns: usize,
                knowns: *const fmi3ValueReference, nKnowns: usize, seed: *const fmi3Float64,
                nSeed: usize, sensitivity: *mut fmi3Float64, nSensitivity: usize) -> fmi3Status;
            fmi3GetAdjointDerivative(instance: fmi3Instance, unknowns: *const fmi3ValueReference,
                nUnknowns: usize, knowns: *const fmi3ValueReference, nKnowns: usize,
                seed: *const fmi3Float64, nSeed: usize, sensitivity: *mut fmi3Float64,
                nSensitivity: usize) -> fmi3Status;
            fmi3GetOutputDerivatives(instance: fmi3Instance,
                valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                orders: *const fmi3Int32, values: *mut fmi3Float64, nValues: usize) -> fmi3Status;
            fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status;
            fmi3CompletedIntegratorStep(instance: fmi3Instance,
                noSetFMUStatePriorToCurrentPoint: fmi3Boolean, enterEventMode: *mut fmi3Boolean,
                terminateSimulation: *mut fmi3Boolean) -> fmi3Status;
            fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status;
            fmi3SetContinuousStates(instance: fmi3Instance, continuousStates: *const fmi3Float64,
                nContinuousStates: usize) -> fmi3Status;
            fmi3GetContinuousStateDerivatives(instance: fmi3Instance,
                derivatives: *mut fmi3Float64, nContinuousStates: usize) -> fmi3Status;
            fmi3GetEventIndicators(instance: fmi3Instance, eventIndicators: *mut fmi3Float64,
                nEventIndicators: usize) -> fmi3Status;
            fmi3GetContinuousStates(instance: fmi3Instance, continuousStates: *mut fmi3Float64,
                nContinuousStates: usize) -> fmi3Status;
            fmi3GetNominalsOfContinuousStates(instance: fmi3Instance, nominals: *mut fmi3Float64,
                nContinuousStates: usize) -> fmi3Status;
            fmi3GetNumberOfEventIndicators(instance: fmi3Instance, nEventIndicators: *mut usize
                ) -> fmi3Status;
            fmi3GetNumberOfContinuousStates(instance: fmi3Instance, nContinuousStates: *mut usize
                ) -> fmi3Status;
            );
        }
    };
    (@functions $cfg:meta; $($name:ident($($argument:ident: $type:ty),*) $(-> $ret:ty)?;)*) => {
        $(
            #[cfg_attr($cfg, unsafe(no_mangle))]
            pub extern "C" fn $name($($argument: $type),*) $(-> $ret)? {
                $crate::fmi3::ffi::$name::<Model>($($argument),*)
            }
        )*
    };
}
