//! The FMI Co-Simulation layers, FMI 2.0 and FMI 3.0 ([`fmi3`]): the FMUs' contract,
//! `docs/interface.md`.
//!
//! - [`variables`]: the variable table, the single source of truth for get/set and the XML;
//! - [`model_description`]: `modelDescription.xml` generated from the table;
//! - [`osp_model_description`]: `OspModelDescription.xml` (OSP-IS variable groups) from it too;
//! - [`state_machine`]: the FMI calling sequence as data;
//! - [`binding`]: the one mapping between the variables and the simulation's typed values;
//! - [`instance`]: one FMU instance (safe Rust): the calling sequence over the simulation
//!   ([`crate::simulation`]), its events turned into statuses and log messages;
//! - [`fmu_state`]: the versioned byte format of FMU states;
//! - [`resource`]: `fmuResourceLocation` URIs;
//! - [`saved_states`]: the FMU states an instance handed out, for both shells;
//! - [`ffi`]: the 34 FMI 2.0 C functions, the FMI 2.0 shell's only place with `unsafe` (its
//!   pointer helpers are shared with the FMI 3.0 shell);
//! - [`fmi3`]: the FMI 3.0 shell over the same instance and variable table.

pub mod binding;
pub mod ffi;
pub mod fmi3;
pub mod fmu_state;
pub mod instance;
pub mod model_description;
pub mod osp_model_description;
pub mod quiet_panic;
pub mod resource;
pub mod saved_states;
pub mod state_machine;
pub mod variables;

/// `fmi2Status`.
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

/// The log categories of the modelDescription (same order as
/// [`variables::LOG_CATEGORIES`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogCategory {
    StatusWarning,
    StatusError,
    StatusFatal,
    Events,
    Solver,
    All,
}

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
        variables::LOG_CATEGORIES[self as usize].0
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

/// The `modelIdentifier`: the shared library's name inside the FMU.
pub const MODEL_IDENTIFIER: &str = "TowedSystem";
