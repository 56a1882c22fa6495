//! The FMI Co-Simulation FMUs of the towed system, FMI 2.0 and FMI 3.0, on the generic layer
//! ([`fmi_layer`]), which owns the instance, the calling sequence, the checks, the FMU states
//! and the C functions; the FMUs' contract is `docs/interface.md`.
//!
//! - [`variables`]: the variables, each declared once with its binding to the simulation;
//! - [`model`]: the simulation ([`crate::simulation`]) as the layer's
//!   [`fmi_layer::model::Model`], with its own checks and its part of an FMU state;
//! - [`model_description`], [`fmi3::model_description`], [`osp_model_description`]: the
//!   XML files generated from the variables;
//! - [`ffi`], [`fmi3`]: the layer's C functions, exported for [`Instance`].

pub mod ffi;
pub mod fmi3;
pub mod model;
pub mod model_description;
pub mod osp_model_description;
pub mod resource;
pub mod state_machine;
pub mod variables;

pub use fmi_layer::Standard;
pub use fmi_layer::fmi2::Fmi2Model;
/// Receives each log message: status, category name, message.
pub use fmi_layer::logger::LogSink;
/// `fmi2Status` and the log categories: the generic layer's, shared by every FMU of the
/// workspace.
pub use fmi_layer::{LogCategory, Status};
pub use model::{Instance, TowedModel};

/// The `modelIdentifier`: the shared library's name inside the FMU.
pub const MODEL_IDENTIFIER: &str = "TowedSystem";
