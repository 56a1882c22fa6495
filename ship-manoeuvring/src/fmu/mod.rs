//! The ship's FMUs (FMI 2.0 and 3.0) on the generic layer ([`fmi_layer`]), which owns the
//! instance, the calling sequence, the checks, the FMU state and the C functions, exported
//! here for [`Instance`]`<`[`model::ShipModel`]`>`.
//!
//! - [`variables`]: the variables, each declared once with its binding;
//! - [`model`]: the manoeuvring model as the layer's [`fmi_layer::model::Model`];
//! - [`model_description`]: both `modelDescription.xml` files and `OspModelDescription.xml`.

pub mod model;
pub mod model_description;
pub mod variables;

pub use fmi_layer::instance::Instance;

/// The `modelIdentifier`: the shared library's name inside the FMU.
pub const MODEL_IDENTIFIER: &str = "ShipManoeuvring";

/// One FMU instance of the ship.
pub type ShipInstance = Instance<model::ShipModel>;

fmi_layer::export_fmi2!(ShipInstance, feature = "fmi2-abi");
fmi_layer::export_fmi3!(ShipInstance, feature = "fmi3-abi");
