//! FMI 2.0 Co-Simulation for any model: the calling sequence ([`state_machine`]), the 34 C
//! functions' bodies and their export macro ([`ffi`], [`export_fmi2!`](crate::export_fmi2)),
//! and the `modelDescription.xml` writer ([`model_description`]). The functions drive any
//! [`Fmi2Model`]; the layer's [`crate::instance::Instance`] of a [`crate::model::Model`] is the
//! one every model of the workspace uses ([`instance`]).

pub mod ffi;
pub mod instance;
pub mod model_description;
pub mod state_machine;

use crate::logger::LogSink;
use crate::{LogCategory, Status};
use state_machine::Call;
use std::path::PathBuf;

/// One FMU instance of a model, in safe Rust, as the FMI 2.0 C functions drive it: every
/// method is one C function's meaning after the pointers are checked and the C data read.
/// Values cross by value reference.
pub trait Fmi2Model: Sized {
    /// What fmi2GetFMUstate saves.
    type State;

    /// What an instance cannot do when its resource location is unusable (the tail of the
    /// warning fmi2Instantiate logs).
    const WITHOUT_RESOURCES: &'static str;

    /// The guid of the model's modelDescription.xml, which fmi2Instantiate checks.
    fn guid() -> &'static str;

    /// A new instance named `name`, with the resources in `resource_dir`, logging through
    /// `logger`; debug categories on when `debug_logging` (`loggingOn`).
    fn instantiate(
        name: &str,
        resource_dir: Option<PathBuf>,
        logger: Option<LogSink>,
        debug_logging: bool,
    ) -> Self;

    /// Checks that `call` is allowed now; logs and gives the status to return if not.
    fn check_call(&self, call: Call, function: &str) -> Result<(), Status>;
    /// Moves to the error or fatal state after a call returned `status`.
    fn after_call(&mut self, status: Status);
    /// Logs `message` under `category` if that category is enabled.
    fn log(&self, status: Status, category: LogCategory, message: &str);
    /// Logs `message` as an error and returns [`Status::Error`].
    fn error(&self, message: &str) -> Status {
        self.log(Status::Error, LogCategory::StatusError, message);
        Status::Error
    }

    fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Status;
    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status;
    fn enter_initialization_mode(&mut self) -> Status;
    fn exit_initialization_mode(&mut self) -> Status;
    fn terminate(&mut self) -> Status;
    fn reset(&mut self) -> Status;

    fn get_real(&mut self, value_reference: u32) -> Result<f64, Status>;
    fn get_integer(&mut self, value_reference: u32) -> Result<i32, Status>;
    fn get_boolean(&mut self, value_reference: u32) -> Result<bool, Status>;
    fn get_string(&mut self, value_reference: u32) -> Result<String, Status>;
    fn set_real(&mut self, value_reference: u32, value: f64) -> Status;
    fn set_integer(&mut self, value_reference: u32, value: i32) -> Status;
    fn set_boolean(&mut self, value_reference: u32, value: bool) -> Status;
    fn set_string(&mut self, value_reference: u32, value: &str) -> Status;

    /// fmi2DoStep(t, h): the inputs as set hold over [t, t + h]; the outputs are at t + h.
    fn do_step(&mut self, current_communication_point: f64, step_size: f64) -> Status;
    /// Time the outputs are at [s] (fmi2LastSuccessfulTime).
    fn time(&self) -> f64;

    /// A copy of the state (fmi2GetFMUstate).
    fn get_state(&self) -> Self::State;
    /// Restores a state (fmi2SetFMUstate); a state that is refused leaves the instance as it
    /// was.
    fn set_state(&mut self, state: &Self::State) -> Status;
    /// The state as bytes (fmi2SerializeFMUstate).
    fn serialize_state(state: &Self::State) -> Vec<u8>;
    /// The state from bytes (fmi2DeSerializeFMUstate), checked as fmi2SetFMUstate would check
    /// it, leaving this instance as it is; a message saying what is wrong otherwise.
    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<Self::State, String>;
}
