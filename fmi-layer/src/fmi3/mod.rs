//! FMI 3.0 Co-Simulation for any model: the calling sequence ([`state_machine`]), derived
//! from the shared FMI 2.0 one plus Configuration Mode; the 75 C functions' bodies and their
//! export macro ([`ffi`], [`export_fmi3!`](crate::export_fmi3)); the `modelDescription.xml`
//! writer ([`model_description`]); and the layer's own [`crate::instance::Instance`] of any
//! [`crate::model::Model`] under them ([`instance`]). A model plugs in through that instance,
//! or by implementing [`Fmi3Model`] itself.

pub mod ffi;
pub mod instance;
pub mod model_description;
pub mod state_machine;

use crate::Status;
use state_machine::Call;

/// One FMU instance as the FMI 3.0 C functions drive it, after the pointers are checked and
/// the C data read: every getter and setter takes the value references and the values (an
/// array variable counts each of its elements).
pub trait Fmi3Model: crate::fmu::CallingSequence<Call> {
    /// The instantiation token of the model's modelDescription.xml, which
    /// fmi3InstantiateCoSimulation checks.
    fn instantiation_token() -> &'static str;

    fn enter_configuration_mode(&mut self) -> Status;
    fn exit_configuration_mode(&mut self) -> Status;
    fn enter_initialization_mode(&mut self, start_time: f64, stop_time: Option<f64>) -> Status;

    fn get_float64(&mut self, value_references: &[u32], values: &mut [f64]) -> Status;
    fn get_int32(&mut self, value_references: &[u32], values: &mut [i32]) -> Status;
    fn get_boolean(&mut self, value_references: &[u32], values: &mut [bool]) -> Status;
    fn get_string(&mut self, value_references: &[u32], values: &mut [String]) -> Status;
    fn get_uint64(&mut self, value_references: &[u32], values: &mut [u64]) -> Status;
    fn set_float64(&mut self, value_references: &[u32], values: &[f64]) -> Status;
    fn set_int32(&mut self, value_references: &[u32], values: &[i32]) -> Status;
    fn set_boolean(&mut self, value_references: &[u32], values: &[bool]) -> Status;
    fn set_string(&mut self, value_references: &[u32], values: &[&str]) -> Status;
    fn set_uint64(&mut self, value_references: &[u32], values: &[u64]) -> Status;
    /// A getter or setter of a type no variable has (`type_name`, e.g. Float32): fine for no
    /// value references, an error naming the first one otherwise.
    fn no_variables_of_type(
        &self,
        function: &str,
        type_name: &str,
        value_references: &[u32],
    ) -> Status;
    /// A function of a capability the FMU does not declare: fmi3Error with `why`.
    fn not_provided(&self, function: &str, why: &str) -> Status {
        self.error(&format!("{function} is not provided: {why}"))
    }
}
