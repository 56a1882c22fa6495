//! The variable table's mechanics, for any model: one [`Variable`] row per scalar variable
//! (the model's table is a `&'static [Variable<Id>]` indexed by its own id type), the kinds
//! FMI gives it, its unit, its coded choices, and the lookup that every get and set goes
//! through. `modelDescription.xml` ([`crate::fmi2::model_description`]) and
//! `OspModelDescription.xml` ([`crate::osp`]) are written from such a table.

/// The FMI base type a variable is accessed with.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueType {
    Real,
    /// Integers and enumerations (both use fmi2Get/SetInteger).
    Integer,
    Boolean,
    String,
}

/// FMI 2.0 causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

/// FMI 2.0 variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// FMI 2.0 `initial`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

/// A start value, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// One variable's value, as FMI types it.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    /// Integers and the coded choices.
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// One scalar variable of a model whose variables are named by `Id`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable<Id: 'static> {
    pub id: Id,
    /// Structured name, exactly as in the interface contract.
    pub name: &'static str,
    pub value_reference: u32,
    pub value_type: ValueType,
    /// For coded choices: the codes and what each means.
    pub choice: Option<&'static Choice>,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` where FMI forbids the attribute (inputs).
    pub initial: Option<Initial>,
    /// SI unit, one of the model's units.
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub start: Option<Start>,
    /// Smallest and largest value the FMU accepts (SI), declared so that importers can check
    /// before they set; `None` where there is no fixed bound.
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
    /// Outputs: the inputs and exact parameters the value in initialization mode depends on.
    /// (After initialization an output changes only in fmi2DoStep, from the inputs the step
    /// started with, so no output depends directly on an input: `ModelStructure/Outputs`
    /// declares empty dependencies.)
    pub initial_depends_on: &'static [Id],
}

impl<Id: Copy> Variable<Id> {
    /// A parameter (initial exact) of `value_type` starting at `start`.
    pub const fn parameter(
        id: Id,
        name: &'static str,
        value_reference: u32,
        value_type: ValueType,
        variability: Variability,
        start: Start,
        description: &'static str,
    ) -> Self {
        Variable {
            id,
            name,
            value_reference,
            value_type,
            choice: None,
            causality: Causality::Parameter,
            variability,
            initial: Some(Initial::Exact),
            unit: None,
            display_unit: None,
            start: Some(start),
            min: None,
            max: None,
            description,
            initial_depends_on: &[],
        }
    }

    /// A fixed Real parameter starting at `start`.
    pub const fn real_parameter(
        id: Id,
        name: &'static str,
        value_reference: u32,
        start: f64,
        description: &'static str,
    ) -> Self {
        let real = Start::Real(start);
        Self::parameter(
            id,
            name,
            value_reference,
            ValueType::Real,
            Variability::Fixed,
            real,
            description,
        )
    }

    /// A continuous Real input in `unit`, shown in `display`, starting at `start`.
    pub const fn input(
        id: Id,
        name: &'static str,
        value_reference: u32,
        unit: &'static str,
        display: &'static str,
        start: f64,
        description: &'static str,
    ) -> Self {
        Variable {
            id,
            name,
            value_reference,
            value_type: ValueType::Real,
            choice: None,
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            unit: Some(unit),
            display_unit: Some(display),
            start: Some(Start::Real(start)),
            min: None,
            max: None,
            description,
            initial_depends_on: &[],
        }
    }

    /// A continuous Real output (initial calculated) in `unit`, shown in `display`, whose
    /// value in initialization mode depends on `initial_depends_on`.
    pub const fn output(
        id: Id,
        name: &'static str,
        value_reference: u32,
        unit: &'static str,
        display: &'static str,
        initial_depends_on: &'static [Id],
        description: &'static str,
    ) -> Self {
        Variable {
            id,
            name,
            value_reference,
            value_type: ValueType::Real,
            choice: None,
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: Some(Initial::Calculated),
            unit: Some(unit),
            display_unit: Some(display),
            start: None,
            min: None,
            max: None,
            description,
            initial_depends_on,
        }
    }

    /// This variable in `unit`, shown in `display`.
    pub const fn with_unit(mut self, unit: &'static str, display: &'static str) -> Self {
        self.unit = Some(unit);
        self.display_unit = Some(display);
        self
    }

    /// This variable as the coded choice `choice`, its codes declared as `min`/`max`.
    pub const fn coded(mut self, choice: &'static Choice) -> Self {
        let (min, max) = choice.range();
        self.choice = Some(choice);
        self.min = Some(min as f64);
        self.max = Some(max as f64);
        self
    }

    /// This variable with the bounds the FMU checks when it is set.
    pub const fn bounded(mut self, min: Option<f64>, max: Option<f64>) -> Self {
        self.min = min;
        self.max = max;
        self
    }
}

/// An FMI 3.0 Float64 array output of `points` rows of `columns` values, sized by a UInt64
/// structural parameter (FMI 2.0 has no arrays, so only an FMI 3.0 modelDescription declares
/// these).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArrayOutput<Id: 'static> {
    /// The structural parameter (UInt64, fixed, exact): the number of points.
    pub points_name: &'static str,
    pub points_value_reference: u32,
    pub points_start: u64,
    /// The fewest and most points (a bound on what the parameter can make the FMU allocate).
    pub points_range: (u64, u64),
    pub points_description: &'static str,
    /// The output: Float64 `[points, columns]` in `unit`.
    pub shape_name: &'static str,
    pub shape_value_reference: u32,
    pub shape_description: &'static str,
    pub unit: &'static str,
    pub columns: usize,
    /// What its value in initialization mode depends on besides its number of points.
    pub initial_depends_on: &'static [Id],
}

/// A display unit: `display = factor * value + offset`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// An SI unit with its base-unit exponents and display units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    /// Exponents of kg, m, s, K, rad.
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub kelvin: i32,
    pub rad: i32,
    pub display: &'static [DisplayUnit],
}

/// A parameter whose Integer values are codes for named choices. FMI 2.0 `Enumeration`
/// would carry the names, but libcosim and ecos (the Open Simulation Platform) ignore
/// Enumeration variables, so these are `Integer`s with `min`/`max` and the meaning of each code
/// in their description, as maritime FMUs declare them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Choice {
    /// What is chosen.
    pub summary: &'static str,
    /// (code, name, what it means), codes consecutive and increasing.
    pub items: &'static [(i32, &'static str, &'static str)],
}

impl Choice {
    /// The smallest and largest code.
    pub const fn range(&self) -> (i32, i32) {
        (self.items[0].0, self.items[self.items.len() - 1].0)
    }

    /// Whether `code` names one of the choices.
    pub fn contains(&self, code: i32) -> bool {
        self.items.iter().any(|item| item.0 == code)
    }

    /// The codes as a message lists them: `{fast = 1, accurate = 2, dynamic = 3}`.
    pub fn allowed(&self) -> String {
        let items: Vec<String> = self
            .items
            .iter()
            .map(|(code, name, _)| format!("{name} = {code}"))
            .collect();
        format!("{{{}}}", items.join(", "))
    }

    /// The variable's description in modelDescription.xml: the summary, then each code as
    /// `1 = fast (meaning)`, separated by `; ` (the documentation's variable table reads the
    /// names back from this form).
    pub fn description(&self) -> String {
        let items: Vec<String> = self
            .items
            .iter()
            .map(|(code, name, meaning)| format!("{code} = {name} ({meaning})"))
            .collect();
        format!("{}: {}", self.summary, items.join("; "))
    }
}

/// The variable of `table` with value reference `value_reference`, if any.
pub fn by_value_reference<Id>(
    table: &'static [Variable<Id>],
    value_reference: u32,
) -> Option<&'static Variable<Id>> {
    table.iter().find(|v| v.value_reference == value_reference)
}

/// The variable of `table` named `name`, if any.
pub fn by_name<Id>(table: &'static [Variable<Id>], name: &str) -> Option<&'static Variable<Id>> {
    table.iter().find(|v| v.name == name)
}

/// The variable of `table` with `value_reference`, if it is of type `value_type`; otherwise
/// the message an fmi2GetXXX or fmi2SetXXX logs.
pub fn lookup<Id>(
    table: &'static [Variable<Id>],
    value_reference: u32,
    value_type: ValueType,
) -> Result<&'static Variable<Id>, String> {
    match by_value_reference(table, value_reference) {
        Some(v) if v.value_type == value_type => Ok(v),
        Some(v) => Err(format!(
            "value reference {value_reference} is {} of type {:?}, not {value_type:?}",
            v.name, v.value_type
        )),
        None => Err(format!(
            "value reference {value_reference} is unknown (allowed: the valueReferences of \
             modelDescription.xml)"
        )),
    }
}

/// The 1-based modelDescription index of the variable `id` of `table`.
pub fn index_of<Id: PartialEq>(table: &[Variable<Id>], id: &Id) -> usize {
    table
        .iter()
        .position(|v| v.id == *id)
        .expect("every id names a row of its table")
        + 1
}

#[cfg(test)]
mod tests {
    use super::*;

    const CHOICE: Choice = Choice {
        summary: "what",
        items: &[(1, "one", "the first"), (2, "two", "the second")],
    };

    const TABLE: &[Variable<u8>] = &[Variable {
        id: 7,
        name: "x",
        value_reference: 3,
        value_type: ValueType::Real,
        choice: None,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        unit: None,
        display_unit: None,
        start: None,
        min: None,
        max: None,
        description: "",
        initial_depends_on: &[],
    }];

    #[test]
    fn choice_lists_codes_for_messages_and_descriptions() {
        assert_eq!(CHOICE.range(), (1, 2));
        assert!(CHOICE.contains(2) && !CHOICE.contains(3));
        assert_eq!(CHOICE.allowed(), "{one = 1, two = 2}");
        assert_eq!(
            CHOICE.description(),
            "what: 1 = one (the first); 2 = two (the second)"
        );
    }

    #[test]
    fn lookup_names_the_unknown_reference_or_the_wrong_type() {
        assert_eq!(lookup(TABLE, 3, ValueType::Real).map(|v| v.id), Ok(7));
        assert!(
            lookup(TABLE, 4, ValueType::Real)
                .unwrap_err()
                .contains("4 is unknown")
        );
        assert!(
            lookup(TABLE, 3, ValueType::Integer)
                .unwrap_err()
                .contains("x of type Real, not Integer")
        );
        assert_eq!(index_of(TABLE, &7), 1);
    }
}
