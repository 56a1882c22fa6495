//! The layer's own [`Instance`] of any [`Model`] as the FMI 2.0 functions drive it.

use super::Fmi2Model;
use super::state_machine::{Call, check_call};
use crate::Status;
use crate::fmu::CallingSequence;
use crate::instance::{Instance, Standard};
use crate::model::{FromValue, Model};
use crate::variables::{Value, ValueType};

impl<M: Model> Instance<M> {
    /// The value of `value_reference`, of `value_type`, as the Rust type `T` of that type.
    fn get_typed<T: FromValue>(
        &mut self,
        value_reference: u32,
        value_type: ValueType,
    ) -> Result<T, Status> {
        let variable = self.variable(value_reference, value_type)?;
        let value = self.get(variable)?;
        T::from_value(value, variable.name).map_err(|e| self.error(&format!("internal: {e}")))
    }

    /// Sets `value_reference`, of `value_type`.
    fn set_typed(&mut self, value_reference: u32, value_type: ValueType, value: Value) -> Status {
        match self.variable(value_reference, value_type) {
            Ok(variable) => self.set(variable, value),
            Err(status) => status,
        }
    }
}

impl<M: Model> CallingSequence<Call> for Instance<M> {
    fn check_call(&self, call: Call, function: &str) -> Result<(), Status> {
        check_call(self.machine(), self.logger(), call, function)
    }

    fn after_call(&mut self, status: Status) {
        self.set_machine(self.machine().after(status));
    }
}

impl<M: Model> Fmi2Model for Instance<M> {
    fn guid() -> &'static str {
        M::instantiation_token(Standard::Fmi2)
    }

    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        Instance::setup_experiment(self, start_time, stop_time)
    }

    fn enter_initialization_mode(&mut self) -> Status {
        Instance::enter_initialization_mode(self)
    }

    fn get_real(&mut self, value_reference: u32) -> Result<f64, Status> {
        self.get_typed(value_reference, ValueType::Real)
    }

    fn get_integer(&mut self, value_reference: u32) -> Result<i32, Status> {
        self.get_typed(value_reference, ValueType::Integer)
    }

    fn get_boolean(&mut self, value_reference: u32) -> Result<bool, Status> {
        self.get_typed(value_reference, ValueType::Boolean)
    }

    fn get_string(&mut self, value_reference: u32) -> Result<String, Status> {
        self.get_typed(value_reference, ValueType::String)
    }

    fn set_real(&mut self, value_reference: u32, value: f64) -> Status {
        self.set_typed(value_reference, ValueType::Real, Value::Real(value))
    }

    fn set_integer(&mut self, value_reference: u32, value: i32) -> Status {
        self.set_typed(value_reference, ValueType::Integer, Value::Integer(value))
    }

    fn set_boolean(&mut self, value_reference: u32, value: bool) -> Status {
        self.set_typed(value_reference, ValueType::Boolean, Value::Boolean(value))
    }

    fn set_string(&mut self, value_reference: u32, value: &str) -> Status {
        self.set_typed(
            value_reference,
            ValueType::String,
            Value::String(value.to_string()),
        )
    }
}
