//! The FMI 2.0 Co-Simulation FMU of the ship, on the generic layer ([`fmi_layer`]): its
//! variable table, its instance, its state format and its XML. The 34 C functions are the
//! layer's, exported here for [`instance::ShipInstance`].
//!
//! - [`variables`]: the variable table;
//! - [`instance`]: one instance over [`crate::manoeuvring`];
//! - [`state`]: the FMU state and its bytes;
//! - [`model_description`]: `modelDescription.xml` and `OspModelDescription.xml`.

pub mod instance;
pub mod model_description;
pub mod state;
pub mod variables;

/// The `modelIdentifier`: the shared library's name inside the FMU.
pub const MODEL_IDENTIFIER: &str = "ShipManoeuvring";

fmi_layer::export_fmi2!(instance::ShipInstance, feature = "fmi2-abi");
