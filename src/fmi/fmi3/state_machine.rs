//! The FMI 3.0 Co-Simulation calling sequence: the generic layer's
//! ([`fmi_layer::fmi3::state_machine`]), which every FMI 3.0 FMU of the workspace shares.

pub use fmi_layer::fmi3::state_machine::*;
