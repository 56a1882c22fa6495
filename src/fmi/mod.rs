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
pub mod resource;
pub mod saved_states;
pub mod state_machine;
pub mod variables;

/// `fmi2Status` and the log categories: the generic layer's, shared by every FMU of the
/// workspace.
pub use fmi_layer::{LogCategory, Status};

/// The `modelIdentifier`: the shared library's name inside the FMU.
pub const MODEL_IDENTIFIER: &str = "TowedSystem";
