//! The layer's own [`Instance`] of any [`Model`] as the FMI 2.0 functions drive it.

use super::Fmi2Model;
use super::state_machine::{Call, check_call};
use crate::Status;
use crate::instance::{Instance, Standard};
use crate::model::Model;
use crate::variables::{Value, ValueType};

impl<M: Model> Instance<M> {
    /// The value of `value_reference`, of `value_type`.
    fn get_typed(&mut self, value_reference: u32, value_type: ValueType) -> Result<Value, Status> {
        let variable = self.variable(value_reference, value_type)?;
        self.get(variable)
    }

    /// Sets `value_reference`, of `value_type`.
    fn set_typed(&mut self, value_reference: u32, value_type: ValueType, value: Value) -> Status {
        match self.variable(value_reference, value_type) {
            Ok(variable) => self.set(variable, value),
            Err(status) => status,
        }
    }
}

impl<M: Model> Fmi2Model for Instance<M> {
    fn guid() -> &'static str {
        M::instantiation_token(Standard::Fmi2)
    }

    fn check_call(&self, call: Call, function: &str) -> Result<(), Status> {
        check_call(self.machine(), self.logger(), call, function)
    }

    fn after_call(&mut self, status: Status) {
        self.set_machine(self.machine().after(status));
    }

    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        Instance::setup_experiment(self, start_time, stop_time)
    }

    fn enter_initialization_mode(&mut self) -> Status {
        Instance::enter_initialization_mode(self)
    }

    fn get_real(&mut self, value_reference: u32) -> Result<f64, Status> {
        match self.get_typed(value_reference, ValueType::Real)? {
            Value::Real(x) => Ok(x),
            _ => Err(self.error("internal: a Real variable without a Real value")),
        }
    }

    fn get_integer(&mut self, value_reference: u32) -> Result<i32, Status> {
        match self.get_typed(value_reference, ValueType::Integer)? {
            Value::Integer(i) => Ok(i),
            _ => Err(self.error("internal: an Integer variable without an Integer value")),
        }
    }

    fn get_boolean(&mut self, value_reference: u32) -> Result<bool, Status> {
        match self.get_typed(value_reference, ValueType::Boolean)? {
            Value::Boolean(b) => Ok(b),
            _ => Err(self.error("internal: a Boolean variable without a Boolean value")),
        }
    }

    fn get_string(&mut self, value_reference: u32) -> Result<String, Status> {
        match self.get_typed(value_reference, ValueType::String)? {
            Value::String(s) => Ok(s),
            _ => Err(self.error("internal: a String variable without a String value")),
        }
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
