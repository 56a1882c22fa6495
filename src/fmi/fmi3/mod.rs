//! The FMI 3.0 Co-Simulation FMU: the same instance ([`super::Instance`]), variables and
//! FMU-state format as the FMI 2.0 one, under FMI 3.0's calling sequence and types
//! (`docs/interface.md`, FMI 3.0 section), with the tow's shape as two array outputs
//! ([`super::variables::SHAPES`]). The 75 C functions are the generic layer's
//! ([`fmi_layer::fmi3::ffi`]), exported when the crate is built with the feature `fmi3-abi`
//! (the FMI 3.0 FMU's binary).
//!
//! - [`model_description`]: the FMI 3.0 `modelDescription.xml` generated from the variables;
//! - [`state_machine`]: FMI 3.0's calling sequence as data.

pub mod model_description;
pub mod state_machine;

fmi_layer::export_fmi3!(super::Instance, feature = "fmi3-abi");

#[cfg(test)]
mod tests;
