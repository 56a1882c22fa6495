//! The model-independent FMI Co-Simulation layer: what every FMU of the workspace shares, as
//! Reference-FMUs keep `fmi2Functions.c` apart from each model's `model.c`. A model crate
//! brings its variables (declared once with [`declare_variables!`]), its [`model::Model`]
//! hooks and one `export_fmi2!` and `export_fmi3!` line each; everything here is generic over
//! the model, and the layer's [`instance::Instance`] is what both standards' functions drive.
//!
//! - [`model`]: what a model is to the layer ([`model::Model`]: its declared variables,
//!   bound to its values by [`declare_variables!`], and its physics' hooks);
//! - [`instance`]: the FMU instance of any model, owned by the layer;
//! - [`fmu`]: what both standards' C functions ask of an instance alike;
//! - [`variables`]: the variable table's mechanics (the [`variables::Variable`] row, kinds,
//!   units, coded choices, values, lookup by value reference);
//! - [`model_description`]: a model's modelDescription.xml of each standard, generated once;
//! - [`units`]: the unit definitions the FMUs share (SI with knots, feet, degrees);
//! - [`logger`]: the importer's logger with FMI's debug-logging categories;
//! - [`fmi2`]: the FMI 2.0 calling sequence, the 34 C functions' bodies over any
//!   [`fmi2::Fmi2Model`] and the macro that exports them, the `modelDescription.xml` writer;
//! - [`fmi3`]: the FMI 3.0 calling sequence, the 75 C functions' bodies and their export macro,
//!   the `modelDescription.xml` writer;
//! - [`calling_sequence`]: what both standards' calling sequences share (state sets, the
//!   check of a call);
//! - [`ffi`]: the pointer helpers and [`ffi::guarded`] every C function goes through;
//! - [`saved_states`]: the FMU states an instance handed out; [`state_calls`]: the state
//!   functions' bodies, the same in both standards;
//! - [`snapshot`]: the little-endian Writer and bounded Reader every saved state is written
//!   and read with;
//! - [`state_format`]: the framing of a serialized FMU state (magic, version, length,
//!   checksum);
//! - [`osp`]: the `OspModelDescription.xml` writer;
//! - [`resource`]: `fmuResourceLocation` URIs;
//! - [`digest`]: FNV-1a, the states' checksum and the guids' hash.
//!
//! Nothing here has a C name: this crate exports no symbol, so any number of model cdylibs
//! can depend on it.

pub mod calling_sequence;
pub mod digest;
pub mod fault_injection;
pub mod ffi;
pub mod fmi2;
pub mod fmi3;
pub mod fmu;
pub mod instance;
pub mod logger;
pub mod model;
pub mod model_description;
pub mod osp;
pub mod quiet_panic;
pub mod resource;
pub mod saved_states;
pub mod snapshot;
pub mod state_calls;
pub mod state_format;
#[cfg(test)]
pub(crate) mod test_model;
pub mod units;
pub mod variables;
pub mod xml;

/// The FMI standard whose C functions drive an instance: it names them in messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

impl Standard {
    /// The C name of `function` (`"DoStep"`) in this standard: `fmi2DoStep`.
    pub fn function(self, function: &str) -> String {
        match self {
            Standard::Fmi2 => format!("fmi2{function}"),
            Standard::Fmi3 => format!("fmi3{function}"),
        }
    }
}

/// `fmi2Status` (FMI 3.0's `fmi3Status` is the same list without `Pending`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

/// The log categories every FMU of the layer declares (same order as [`LOG_CATEGORY_NAMES`];
/// each model gives their descriptions in its modelDescription).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogCategory {
    StatusWarning,
    StatusError,
    StatusFatal,
    Events,
    Solver,
    All,
}

/// The names of the [`LogCategory`]s, as the importer sees them.
pub const LOG_CATEGORY_NAMES: [&str; 6] = [
    "logStatusWarning",
    "logStatusError",
    "logStatusFatal",
    "logEvents",
    "logSolver",
    "logAll",
];

impl LogCategory {
    pub const ALL: [LogCategory; 6] = [
        LogCategory::StatusWarning,
        LogCategory::StatusError,
        LogCategory::StatusFatal,
        LogCategory::Events,
        LogCategory::Solver,
        LogCategory::All,
    ];

    /// The name the importer sees.
    pub fn name(self) -> &'static str {
        LOG_CATEGORY_NAMES[self as usize]
    }

    /// The category named `name`, if any.
    pub fn from_name(name: &str) -> Option<LogCategory> {
        Self::ALL.into_iter().find(|c| c.name() == name)
    }

    /// The category a message of `status` is logged under.
    pub fn for_status(status: Status) -> LogCategory {
        match status {
            Status::Warning => LogCategory::StatusWarning,
            Status::Error | Status::Discard => LogCategory::StatusError,
            Status::Fatal => LogCategory::StatusFatal,
            Status::Ok | Status::Pending => LogCategory::Events,
        }
    }
}
