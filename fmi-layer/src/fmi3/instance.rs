//! The layer's own [`Instance`] of any [`Model`] as the FMI 3.0 functions drive it: FMI 3.0's
//! calling sequence with Configuration Mode, `time` as the variable [`TIME_VALUE_REFERENCE`],
//! the typed getters and setters with their value counts (a scalar counts one value, an array
//! its points times its columns), and the model's arrays, each sized by a UInt64 structural
//! parameter that is set in Configuration Mode or before it.

use super::Fmi3Model;
use super::model_description::{TIME_VALUE_REFERENCE, type_name};
use super::state_machine::{Call, Fmi3State, check_call};
use crate::Status;
use crate::fmu::CallingSequence;
use crate::instance::{Instance, Standard};
use crate::model::Model;
use crate::variables::{ArrayOutput, Value, ValueType, Variable, by_value_reference};

/// What a value reference names, for the FMI 3.0 getters and setters.
#[derive(Clone, Copy)]
enum Target<Id: 'static> {
    Time,
    Scalar(&'static Variable<Id>),
    /// The array output of this position in the model's arrays.
    Array(usize),
}

impl<M: Model> Instance<M> {
    /// The place in FMI 3.0's calling sequence.
    pub fn fmi3_state(&self) -> Fmi3State {
        Fmi3State::of(self.machine(), self.configuring())
    }

    /// The array whose structural parameter has `value_reference`, if any.
    fn points_of(value_reference: u32) -> Option<(usize, &'static ArrayOutput<M::Id>)> {
        M::ARRAYS
            .iter()
            .enumerate()
            .find(|(_, a)| a.points_value_reference == value_reference)
    }

    /// What `value_reference` names, if it is of `value_type` (or time, a Float64); the
    /// message names both types in FMI 3.0's words otherwise.
    fn target(
        &self,
        function: &str,
        value_reference: u32,
        value_type: ValueType,
    ) -> Result<Target<M::Id>, Status> {
        let mismatch = |name: &str, its_type: &str| {
            self.error(&format!(
                "{function}: value reference {value_reference} is {name} of type {its_type}, not \
                 {}",
                type_name(value_type)
            ))
        };
        if let Some(index) = M::ARRAYS
            .iter()
            .position(|a| a.shape_value_reference == value_reference)
        {
            return match value_type {
                ValueType::Real => Ok(Target::Array(index)),
                _ => Err(mismatch(M::ARRAYS[index].shape_name, "Float64")),
            };
        }
        if let Some((_, array)) = Self::points_of(value_reference) {
            return Err(mismatch(array.points_name, "UInt64"));
        }
        if value_reference == TIME_VALUE_REFERENCE {
            return match value_type {
                ValueType::Real => Ok(Target::Time),
                _ => Err(mismatch("time", "Float64")),
            };
        }
        match by_value_reference(M::VARIABLES, value_reference) {
            Some(v) if v.value_type == value_type => Ok(Target::Scalar(v)),
            Some(v) => Err(mismatch(v.name, type_name(v.value_type))),
            None => Err(self.unknown(function, value_reference)),
        }
    }

    fn unknown(&self, function: &str, value_reference: u32) -> Status {
        self.error(&format!(
            "{function}: value reference {value_reference} is unknown (allowed: the \
             valueReferences of modelDescription.xml)"
        ))
    }

    /// Every variable of a type without arrays is a scalar: `n_values` must be the number of
    /// value references.
    fn check_counts(&self, function: &str, n_references: usize, n_values: usize) -> Status {
        if n_values == n_references {
            Status::Ok
        } else {
            self.error(&format!(
                "{function}: nValues = {n_values} does not match the {n_references} value \
                 references (every variable of this type is a scalar: allowed nValues = \
                 {n_references})"
            ))
        }
    }

    /// The number of values `target` has.
    fn values_of(&self, target: Target<M::Id>) -> usize {
        match target {
            Target::Time | Target::Scalar(_) => 1,
            Target::Array(index) => M::ARRAYS[index].columns * self.points(index) as usize,
        }
    }

    /// In Configuration Mode only the structural parameters (UInt64) may be read.
    fn check_readable(&self, function: &str) -> Result<(), Status> {
        if self.configuring() {
            return Err(self.error(&format!(
                "{function}: in Configuration Mode only structural parameters (UInt64) can be \
                 read"
            )));
        }
        Ok(())
    }

    /// The shared body of the scalar getters: each value reference's value into `values`.
    fn get_values<T>(
        &mut self,
        function: &str,
        value_type: ValueType,
        value_references: &[u32],
        values: &mut [T],
        read: impl Fn(Value) -> Option<T>,
    ) -> Status {
        let status = self.check_counts(function, value_references.len(), values.len());
        if status != Status::Ok {
            return status;
        }
        if let Err(status) = self.check_readable(function) {
            return status;
        }
        for (r, slot) in value_references.iter().zip(values.iter_mut()) {
            let value = match self.target(function, *r, value_type) {
                Ok(Target::Scalar(v)) => self.get(v),
                Ok(_) => Err(self.error("internal: a scalar getter of an array or time")),
                Err(status) => Err(status),
            };
            match value.map(&read) {
                Ok(Some(x)) => *slot = x,
                Ok(None) => return self.error("internal: a variable of another type's value"),
                Err(status) => return status,
            }
        }
        Status::Ok
    }

    /// The shared body of the setters: each value in turn, stopping at the first refused.
    fn set_values<T: Copy>(
        &mut self,
        function: &str,
        value_type: ValueType,
        value_references: &[u32],
        values: &[T],
        write: impl Fn(T) -> Value,
    ) -> Status {
        let status = self.check_counts(function, value_references.len(), values.len());
        if status != Status::Ok {
            return status;
        }
        let mut worst = Status::Ok;
        for (r, x) in value_references.iter().zip(values) {
            let status = match self.target(function, *r, value_type) {
                Ok(Target::Time) => self.error(&format!(
                    "{function}: time (value reference {r}) is the independent variable: it \
                     cannot be set (it advances with fmi3DoStep)"
                )),
                Ok(Target::Array(index)) => self.error(&format!(
                    "{} cannot be set: it is an output",
                    M::ARRAYS[index].shape_name
                )),
                Ok(Target::Scalar(v)) if self.configuring() => self.error(&format!(
                    "{function}: {} cannot be set in Configuration Mode (only structural \
                     parameters can; leave it with fmi3ExitConfigurationMode first)",
                    v.name
                )),
                Ok(Target::Scalar(v)) => self.set(v, write(*x)),
                Err(status) => status,
            };
            worst = worst.max(status);
            if status > Status::Warning {
                return status;
            }
        }
        worst
    }
}

impl<M: Model> CallingSequence<Call> for Instance<M> {
    fn check_call(&self, call: Call, function: &str) -> Result<(), Status> {
        check_call(self.fmi3_state(), self.logger(), call, function)
    }

    fn after_call(&mut self, status: Status) {
        self.set_machine(self.machine().after(status));
        if status >= Status::Error {
            self.set_configuring(false);
        }
    }
}

impl<M: Model> Fmi3Model for Instance<M> {
    fn instantiation_token() -> &'static str {
        M::instantiation_token(Standard::Fmi3)
    }

    fn enter_configuration_mode(&mut self) -> Status {
        self.set_configuring(true);
        Status::Ok
    }

    fn exit_configuration_mode(&mut self) -> Status {
        self.set_configuring(false);
        Status::Ok
    }

    fn enter_initialization_mode(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        let status = self.setup_experiment(start_time, stop_time);
        if status > Status::Warning {
            return status;
        }
        Instance::enter_initialization_mode(self).max(status)
    }

    fn get_float64(&mut self, value_references: &[u32], values: &mut [f64]) -> Status {
        const FUNCTION: &str = "fmi3GetFloat64";
        if let Err(status) = self.check_readable(FUNCTION) {
            return status;
        }
        let mut targets = Vec::with_capacity(value_references.len());
        for r in value_references {
            match self.target(FUNCTION, *r, ValueType::Real) {
                Ok(target) => targets.push(target),
                Err(status) => return status,
            }
        }
        let needed: usize = targets.iter().map(|t| self.values_of(*t)).sum();
        if needed != values.len() {
            return self.error(&format!(
                "{FUNCTION}: nValues = {} does not match the value references, which have \
                 {needed} values (an array has its structural parameter's number of points \
                 times its columns)",
                values.len()
            ));
        }
        let mut arrays = None;
        let mut offset = 0;
        for target in targets {
            let n = self.values_of(target);
            let slots = &mut values[offset..offset + n];
            offset += n;
            match target {
                Target::Time => slots[0] = self.time(),
                Target::Scalar(v) => match self.get(v) {
                    Ok(Value::Real(x)) => slots[0] = x,
                    Ok(_) => return self.error("internal: a Float64 variable of another type"),
                    Err(status) => return status,
                },
                Target::Array(index) => {
                    if arrays.is_none() {
                        match self.arrays() {
                            Ok(computed) => arrays = Some(computed),
                            Err(status) => return status,
                        }
                    }
                    match arrays.as_ref().and_then(|a| a.get(index)) {
                        Some(array) if array.len() == n => slots.copy_from_slice(array),
                        other => {
                            return self.error(&format!(
                                "internal: {} has {} values, its structural parameter says {n}",
                                M::ARRAYS[index].shape_name,
                                other.map_or(0, |a| a.len())
                            ));
                        }
                    }
                }
            }
        }
        Status::Ok
    }

    fn get_int32(&mut self, value_references: &[u32], values: &mut [i32]) -> Status {
        let read = |v| match v {
            Value::Integer(x) => Some(x),
            _ => None,
        };
        self.get_values(
            "fmi3GetInt32",
            ValueType::Integer,
            value_references,
            values,
            read,
        )
    }

    fn get_boolean(&mut self, value_references: &[u32], values: &mut [bool]) -> Status {
        let read = |v| match v {
            Value::Boolean(x) => Some(x),
            _ => None,
        };
        self.get_values(
            "fmi3GetBoolean",
            ValueType::Boolean,
            value_references,
            values,
            read,
        )
    }

    fn get_string(&mut self, value_references: &[u32], values: &mut [String]) -> Status {
        let read = |v| match v {
            Value::String(x) => Some(x),
            _ => None,
        };
        self.get_values(
            "fmi3GetString",
            ValueType::String,
            value_references,
            values,
            read,
        )
    }

    fn get_uint64(&mut self, value_references: &[u32], values: &mut [u64]) -> Status {
        const FUNCTION: &str = "fmi3GetUInt64";
        let status = self.check_counts(FUNCTION, value_references.len(), values.len());
        if status != Status::Ok {
            return status;
        }
        for (r, slot) in value_references.iter().zip(values.iter_mut()) {
            match Self::points_of(*r) {
                Some((index, _)) => *slot = self.points(index),
                None => return self.no_variables_of_type(FUNCTION, "UInt64", &[*r]),
            }
        }
        Status::Ok
    }

    fn set_float64(&mut self, value_references: &[u32], values: &[f64]) -> Status {
        self.set_values(
            "fmi3SetFloat64",
            ValueType::Real,
            value_references,
            values,
            Value::Real,
        )
    }

    fn set_int32(&mut self, value_references: &[u32], values: &[i32]) -> Status {
        let write = Value::Integer;
        self.set_values(
            "fmi3SetInt32",
            ValueType::Integer,
            value_references,
            values,
            write,
        )
    }

    fn set_boolean(&mut self, value_references: &[u32], values: &[bool]) -> Status {
        let write = Value::Boolean;
        self.set_values(
            "fmi3SetBoolean",
            ValueType::Boolean,
            value_references,
            values,
            write,
        )
    }

    fn set_string(&mut self, value_references: &[u32], values: &[&str]) -> Status {
        let write = |s: &str| Value::String(s.to_string());
        self.set_values(
            "fmi3SetString",
            ValueType::String,
            value_references,
            values,
            write,
        )
    }

    fn set_uint64(&mut self, value_references: &[u32], values: &[u64]) -> Status {
        const FUNCTION: &str = "fmi3SetUInt64";
        let status = self.check_counts(FUNCTION, value_references.len(), values.len());
        if status != Status::Ok {
            return status;
        }
        for (r, x) in value_references.iter().zip(values) {
            let Some((index, array)) = Self::points_of(*r) else {
                return self.no_variables_of_type(FUNCTION, "UInt64", &[*r]);
            };
            let state = self.fmi3_state();
            if state != Fmi3State::ConfigurationMode && state != Fmi3State::Instantiated {
                return self.error(&format!(
                    "{FUNCTION}: {} cannot be set in state {state:?}: it is a fixed structural \
                     parameter (set it in Configuration Mode, before initialization)",
                    array.points_name
                ));
            }
            let (min, max) = array.points_range;
            if !(min..=max).contains(x) {
                return self.error(&format!(
                    "{FUNCTION}: {} = {x} is outside the allowed range [{min}, {max}]; the value \
                     was not taken",
                    array.points_name
                ));
            }
            self.set_points(index, *x);
        }
        Status::Ok
    }

    fn no_variables_of_type(
        &self,
        function: &str,
        type_name: &str,
        value_references: &[u32],
    ) -> Status {
        let Some(r) = value_references.first() else {
            return Status::Ok;
        };
        let named = |name: &str, its_type: &str| {
            self.error(&format!(
                "{function}: value reference {r} is {name} of type {its_type}, not {type_name}"
            ))
        };
        if *r == TIME_VALUE_REFERENCE {
            return named("time", "Float64");
        }
        if let Some((_, array)) = Self::points_of(*r) {
            return named(array.points_name, "UInt64");
        }
        if let Some(array) = M::ARRAYS.iter().find(|a| a.shape_value_reference == *r) {
            return named(array.shape_name, "Float64");
        }
        match by_value_reference(M::VARIABLES, *r) {
            Some(v) => named(v.name, super::model_description::type_name(v.value_type)),
            None => self.unknown(function, *r),
        }
    }
}

#[cfg(test)]
mod tests;
