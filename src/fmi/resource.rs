//! The `fmuResourceLocation` URI of fmi2Instantiate as a directory path: the generic layer's
//! ([`fmi_layer::resource`]).

pub use fmi_layer::resource::*;
