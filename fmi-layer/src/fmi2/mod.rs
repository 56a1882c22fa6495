//! FMI 2.0 Co-Simulation for any model: the calling sequence ([`state_machine`]), the 34 C
//! functions' bodies and their export macro ([`ffi`], [`export_fmi2!`](crate::export_fmi2)),
//! and the `modelDescription.xml` writer ([`model_description`]). The functions drive any
//! [`Fmi2Model`]; the layer's [`crate::instance::Instance`] of a [`crate::model::Model`] is the
//! one every model of the workspace uses ([`instance`]).

pub mod ffi;
pub mod instance;
pub mod model_description;
pub mod state_machine;

use crate::Status;
use state_machine::Call;

/// One FMU instance of a model, in safe Rust, as the FMI 2.0 C functions drive it: every
/// method is one C function's meaning after the pointers are checked and the C data read.
/// Values cross by value reference.
pub trait Fmi2Model: crate::fmu::CallingSequence<Call> {
    /// The guid of the model's modelDescription.xml, which fmi2Instantiate checks.
    fn guid() -> &'static str;

    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status;
    fn enter_initialization_mode(&mut self) -> Status;

    fn get_real(&mut self, value_reference: u32) -> Result<f64, Status>;
    fn get_integer(&mut self, value_reference: u32) -> Result<i32, Status>;
    fn get_boolean(&mut self, value_reference: u32) -> Result<bool, Status>;
    fn get_string(&mut self, value_reference: u32) -> Result<String, Status>;
    fn set_real(&mut self, value_reference: u32, value: f64) -> Status;
    fn set_integer(&mut self, value_reference: u32, value: i32) -> Status;
    fn set_boolean(&mut self, value_reference: u32, value: bool) -> Status;
    fn set_string(&mut self, value_reference: u32, value: &str) -> Status;
}
