//! The 34 FMI 2.0 Co-Simulation functions of the towed system: the generic layer's
//! ([`fmi_layer::fmi2::ffi`]) over the layer's [`Instance`] of the towed model, with their C names exported when the crate is
//! built with the feature `fmi2-abi` (the default; the FMI 3.0 binary is built without it).
//! The layer checks every pointer, turns C data into Rust data, and calls the safe
//! [`Instance`]; every call goes through its `guarded`: null check, calling-sequence check,
//! the layer's `quiet_panic::catch` (a panic becomes `fmi2Fatal` with its message and place,
//! on the importer's logger only), and the move to the error
//! state after `fmi2Error`. This module has no `unsafe` of its own.

use super::Instance;

/// The FMI 2.0 C types (FMI 2.0.4 `fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`).
pub use fmi_layer::fmi2::ffi::{
    fmi2Boolean, fmi2Byte, fmi2CallbackAllocateMemory, fmi2CallbackFreeMemory,
    fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Char, fmi2Component, fmi2ComponentEnvironment,
    fmi2FMUstate, fmi2Integer, fmi2Real, fmi2Status, fmi2StatusKind, fmi2StepFinished, fmi2String,
    fmi2Type, fmi2ValueReference,
};

fmi_layer::export_fmi2!(Instance, feature = "fmi2-abi");
