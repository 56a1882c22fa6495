//! What the C functions of both standards ask of an FMU instance alike ([`Fmu`]), and the
//! layer's [`Instance`] of any [`Model`] answering it, once for both: each standard's own
//! trait ([`crate::fmi2::Fmi2Model`], [`crate::fmi3::Fmi3Model`]) adds only what differs.

use crate::Standard;
use crate::instance::{Instance, Saved};
use crate::logger::LogSink;
use crate::model::Model;
use crate::{LogCategory, Status};
use std::path::PathBuf;

/// One FMU instance, in safe Rust, as either standard's C functions drive it after the
/// pointers are checked and the C data read.
pub trait Fmu: Sized {
    /// What a get-FMU-state call saves.
    type State;

    /// What an instance cannot do when its resource location is unusable (the tail of the
    /// warning instantiation logs).
    const WITHOUT_RESOURCES: &'static str;

    /// A new instance driven by the C functions of `standard`, named `name`, with the
    /// resources in `resource_dir`, logging through `logger`; debug categories on when
    /// `debug_logging` (`loggingOn`).
    fn instantiate(
        standard: Standard,
        name: &str,
        resource_dir: Option<PathBuf>,
        logger: Option<LogSink>,
        debug_logging: bool,
    ) -> Self;

    /// Logs `message` under `category` if that category is enabled.
    fn log(&self, status: Status, category: LogCategory, message: &str);
    /// Logs `message` as an error and returns [`Status::Error`].
    fn error(&self, message: &str) -> Status {
        self.log(Status::Error, LogCategory::StatusError, message);
        Status::Error
    }

    fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Status;
    fn exit_initialization_mode(&mut self) -> Status;
    fn terminate(&mut self) -> Status;
    fn reset(&mut self) -> Status;

    /// DoStep(t, h): the inputs as set hold over [t, t + h]; the outputs are at t + h.
    fn do_step(&mut self, current_communication_point: f64, step_size: f64) -> Status;
    /// Time the outputs are at [s].
    fn time(&self) -> f64;

    /// A copy of the state.
    fn get_state(&self) -> Self::State;
    /// Restores a state; a state that is refused leaves the instance as it was.
    fn set_state(&mut self, state: &Self::State) -> Status;
    /// The state as bytes.
    fn serialize_state(state: &Self::State) -> Vec<u8>;
    /// The state from bytes, checked as setting it would check it, leaving this instance as
    /// it is; a message saying what is wrong otherwise.
    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<Self::State, String>;
}

/// What the calling sequence of a standard whose calls are `C` asks of an instance its C
/// functions drive (each standard's trait requires it with its own calls).
pub trait CallingSequence<C>: Fmu {
    /// Checks that `call` (the C function `function`) is allowed now; logs and gives the
    /// status to return if not.
    fn check_call(&self, call: C, function: &str) -> Result<(), Status>;
    /// Moves to the error or fatal state after a call returned `status`.
    fn after_call(&mut self, status: Status);
}

impl<M: Model> Fmu for Instance<M> {
    type State = Saved<M>;

    const WITHOUT_RESOURCES: &'static str = M::WITHOUT_RESOURCES;

    fn instantiate(
        standard: Standard,
        _name: &str,
        resource_dir: Option<PathBuf>,
        logger: Option<LogSink>,
        debug_logging: bool,
    ) -> Self {
        Instance::new(standard, resource_dir, logger, debug_logging)
    }

    fn log(&self, status: Status, category: LogCategory, message: &str) {
        self.logger().log(status, category, message);
    }

    fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Status {
        self.logger_mut().set_debug_logging(logging_on, categories)
    }

    fn exit_initialization_mode(&mut self) -> Status {
        Instance::exit_initialization_mode(self)
    }

    fn terminate(&mut self) -> Status {
        Instance::terminate(self)
    }

    fn reset(&mut self) -> Status {
        Instance::reset(self)
    }

    fn do_step(&mut self, current_communication_point: f64, step_size: f64) -> Status {
        Instance::do_step(self, current_communication_point, step_size)
    }

    fn time(&self) -> f64 {
        Instance::time(self)
    }

    fn get_state(&self) -> Saved<M> {
        Instance::get_state(self)
    }

    fn set_state(&mut self, state: &Saved<M>) -> Status {
        Instance::set_state(self, state)
    }

    fn serialize_state(state: &Saved<M>) -> Vec<u8> {
        Instance::serialize_state(state)
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<Saved<M>, String> {
        Instance::deserialize_state(self, bytes)
    }
}
