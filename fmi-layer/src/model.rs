//! What a model is to the layer: its declared variables bound to its values ([`Declared`],
//! written by [`declare_variables!`](crate::declare_variables)), and the few hooks of
//! [`Model`]: start, initialize, step, its own part of a saved state. Everything else an FMU
//! instance is (calling sequence, logger, times, checks, saved states, statuses) is the
//! layer's [`crate::instance::Instance`].

use crate::instance::Standard;
use crate::model_description::Generated;
use crate::snapshot::{Reader, Writer};
use crate::state_format::Format;
use crate::variables::{ArrayOutput, Value, Variable};
use std::path::PathBuf;

/// The variables of a model, declared once: the table and the binding of each row to the
/// model's value. [`declare_variables!`](crate::declare_variables) writes this impl.
pub trait Declared: Sized + 'static {
    /// Names a variable inside the model; its discriminant is its position in the table.
    type Id: Copy + PartialEq + std::fmt::Debug + 'static;
    /// Every variable, in modelDescription order.
    const VARIABLES: &'static [Variable<Self::Id>];
    /// The value of variable `id`.
    fn get(&self, id: Self::Id) -> Value;
    /// Sets variable `id` to `value`, of the variable's type (the layer has checked the type,
    /// the declared range and the calling state); a message if the model refuses it.
    fn set(&mut self, id: Self::Id, value: Value) -> Result<(), String>;
}

/// The kind of an [`Event`], which decides its status and log category.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    /// Something the user should know: the call returns a warning.
    Warning,
    /// Progress (logEvents).
    Progress,
    /// The solver's report (logSolver).
    Solver,
}

/// Something a model reports from a call that succeeded or failed.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    pub kind: EventKind,
    pub message: String,
}

/// What went wrong in a model's initialization or step: the events before it and the error.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    pub events: Vec<Event>,
    pub message: String,
}

impl From<String> for Failure {
    fn from(message: String) -> Failure {
        Failure {
            events: Vec::new(),
            message,
        }
    }
}

/// The events of a call that succeeded, or its failure.
pub type Outcome = Result<Vec<Event>, Failure>;

/// A model: its variables and its physics, no FMI.
pub trait Model: Declared + Clone {
    /// The frame of its saved states (magic, version, product name).
    const STATE_FORMAT: Format;
    /// What an instance cannot do when its resource location is unusable (the tail of the
    /// warning instantiation logs).
    const WITHOUT_RESOURCES: &'static str;
    /// Its modelDescription.xml files (a `static` of the model's).
    fn model_descriptions() -> &'static Generated<Self::Id>;

    /// The guid (FMI 2.0) or instantiation token (FMI 3.0) of its modelDescription.xml for
    /// `standard`.
    fn instantiation_token(standard: Standard) -> &'static str {
        Self::model_descriptions().token(standard)
    }

    /// A model with every variable at its start value, its files found in `resources`.
    fn new(resources: Option<PathBuf>) -> Self;

    /// The array outputs (FMI 3.0 only), each sized by its structural parameter.
    const ARRAYS: &'static [ArrayOutput<Self::Id>] = &[];

    /// Checks a value of the variable's type about to be set, before the checks its
    /// declaration implies (so that the model's message, which may say more, is the one
    /// given): a failure naming the value and the allowed range, or the events of what the
    /// check did (a file read to know the range).
    fn check(&mut self, _id: Self::Id, _value: &Value) -> Outcome {
        Ok(Vec::new())
    }

    /// The values of every array of [`Model::ARRAYS`] at the outputs' time, `points[k]` points
    /// for the k-th, each flattened row by row (`points[k]` x its columns values).
    fn arrays(&mut self, _points: &[usize]) -> Result<Vec<Vec<f64>>, String> {
        Ok(Vec::new())
    }

    /// Brings the outputs to the start for the inputs and parameters as they stand, at
    /// `start_time` [s].
    fn initialize(&mut self, start_time: f64) -> Outcome;

    /// Advances from `time` by `step` [s]: the inputs as set hold over the step, the outputs
    /// are at its end.
    fn step(&mut self, time: f64, step: f64) -> Outcome;

    /// Writes what a saved state holds beyond the variables' values.
    fn write_state(&self, writer: &mut Writer);

    /// Reads what [`Model::write_state`] wrote into this model, whose variables already hold
    /// the state's values; a message saying what is wrong otherwise.
    fn read_state(&mut self, reader: &mut Reader) -> Result<(), String>;
}

/// Reads a [`Value`] as the Rust type a binding takes.
pub trait FromValue: Sized {
    fn from_value(value: Value, name: &str) -> Result<Self, String>;
}

macro_rules! from_value {
    ($($type:ty => $variant:ident),*) => {$(
        impl FromValue for $type {
            fn from_value(value: Value, name: &str) -> Result<$type, String> {
                match value {
                    Value::$variant(x) => Ok(x),
                    other => Err(format!(
                        "{name} is not of type {}: {other:?}", stringify!($variant)
                    )),
                }
            }
        }
        impl From<$type> for Value {
            fn from(x: $type) -> Value {
                Value::$variant(x)
            }
        }
    )*};
}

from_value!(f64 => Real, i32 => Integer, bool => Boolean, String => String);

/// Declares a model's variables once: for each, its id, the Rust type of its value, its row
/// (a builder call of the model's or of [`crate::variables::Variable`], without the id) and its
/// binding, `get |m| expression` and, unless it is an output, `set |m, x| statement` (which may
/// use `?` on a `Result<_, String>`). It defines the id enum, the table and the
/// [`Declared`] impl, so a variable is written in one place.
///
/// ```ignore
/// fmi_layer::declare_variables! {
///     ShipModel, VarId, VARIABLES;
///     HullLength: f64 = parameter("hull.length", 1, 120.0, "length").bounded(Some(1.0), None)
///         => get |m| m.hull.length, set |m, x| m.hull.length = x;
///     Heading: f64 = Row::output("heading", 200, "rad", "deg", &[], "heading")
///         => get |m| m.motion.heading;
/// }
/// ```
#[macro_export]
macro_rules! declare_variables {
    (
        $model:ty, $id:ident, $table:ident;
        $(
            $(#[$meta:meta])*
            $name:ident : $type:ty = $($builder:ident)::+ ( $($argument:expr),* $(,)? )
                $( . $method:ident ( $($method_argument:expr),* $(,)? ) )*
            => get |$get_model:ident| $get:expr
            $( , set |$set_model:ident, $set_value:ident| $set:expr )? ;
        )*
    ) => {
        /// Names a variable inside the crate; the discriminant is its position in the table.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum $id {
            $( $(#[$meta])* $name, )*
        }

        impl $id {
            /// Position in the table (0-based; the modelDescription index is this + 1).
            pub fn index(self) -> usize {
                self as usize
            }

            /// The variable's table entry.
            pub fn variable(self) -> &'static $crate::variables::Variable<$id> {
                &$table[self as usize]
            }
        }

        /// Every variable, in modelDescription order (position = id discriminant).
        pub const $table: &[$crate::variables::Variable<$id>] = &[
            $( $($builder)::+ ($id::$name, $($argument),*) $( .$method($($method_argument),*) )*, )*
        ];

        impl $crate::model::Declared for $model {
            type Id = $id;
            const VARIABLES: &'static [$crate::variables::Variable<$id>] = $table;

            fn get(&self, id: $id) -> $crate::variables::Value {
                match id {
                    $( $id::$name => {
                        let $get_model = self;
                        let value: $type = $get;
                        $crate::variables::Value::from(value)
                    } )*
                }
            }

            fn set(
                &mut self,
                id: $id,
                value: $crate::variables::Value,
            ) -> Result<(), String> {
                match id {
                    $( $id::$name => {
                        $crate::declare_variables!(
                            @set self, value, $type, $table[$id::$name as usize].name,
                            [$( $set_model, $set_value, $set )?]
                        )
                    } )*
                }
            }
        }
    };
    (@set $self:ident, $value:ident, $type:ty, $variable:expr, [$m:ident, $x:ident, $set:expr]) => {{
        let $m = $self;
        let $x: $type = $crate::model::FromValue::from_value($value, $variable)?;
        $set;
        Ok(())
    }};
    (@set $self:ident, $value:ident, $type:ty, $variable:expr, []) => {{
        let _ = $value;
        Err(format!("{} is an output and cannot be set", $variable))
    }};
}

/// `model` with every variable that has a start value set to it (the declaration's start is
/// the only place a start value is written).
pub fn with_start_values<M: Declared>(mut model: M) -> M {
    for variable in M::VARIABLES {
        let value = match variable.start {
            Some(crate::variables::Start::Real(x)) => Value::Real(x),
            Some(crate::variables::Start::Integer(i)) => Value::Integer(i),
            Some(crate::variables::Start::Boolean(b)) => Value::Boolean(b),
            Some(crate::variables::Start::String(s)) => Value::String(s.to_string()),
            None => continue,
        };
        model
            .set(variable.id, value)
            .expect("a declared start value is one its binding takes");
    }
    model
}
