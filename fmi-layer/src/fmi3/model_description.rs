//! An FMI 3.0 Co-Simulation `modelDescription.xml` written from a model's declaration (the
//! FMI 2.0 [`Description`] with the FMI 3.0 array outputs, [`Description3`]), with quick-xml.
//!
//! What differs from FMI 2.0 (FMI 3.0 Secs. 2.4.4-2.4.8): the variables are typed elements
//! (`Float64`, `Int32`, `Boolean`, `String` with a `Start` child); each Float64 with a unit
//! declares it through a `Float64Type` of `TypeDefinitions`, one per unit with its display unit
//! (the form every FMI 3.0 importer reads: rust-fmi 0.8 reads no `unit` attribute on a
//! variable); `time` is declared as the independent variable, value reference
//! [`TIME_VALUE_REFERENCE`]; arrays are sized by structural parameters; `ModelStructure` names
//! variables by value reference; the instantiation token, checked by
//! fmi3InstantiateCoSimulation, is a hash of the file with an empty token, as the FMI 2.0 guid
//! is.

use crate::digest::signed;
use crate::fmi2::model_description::Description;
use crate::variables::{ArrayOutput, Causality, Initial, Start, Unit, ValueType, Variable};
use crate::xml::{bound_attributes, finish, root_attributes, sorted_list, variable_attributes};
use crate::xml::{write_default_experiment, write_log_categories, write_units, writer};
use quick_xml::Writer;
use std::io;

/// Value reference of `time`, the independent variable every FMI 3.0 FMU of the layer declares
/// (the models' tables start at 1).
pub const TIME_VALUE_REFERENCE: u32 = 0;

/// The unit of `time` (FMI 2.0 leaves it implicit, so only FMI 3.0 lists it).
pub const TIME_UNIT: Unit = Unit {
    name: "s",
    kg: 0,
    m: 0,
    s: 1,
    kelvin: 0,
    rad: 0,
    display: &[],
};

/// What an FMI 3.0 modelDescription.xml is written from.
#[derive(Debug, Clone)]
pub struct Description3<Id: 'static> {
    /// The scalar variables and everything else the FMI 2.0 file has too.
    pub base: Description<Id>,
    /// The array outputs, after the scalars.
    pub arrays: &'static [ArrayOutput<Id>],
}

/// The instantiation token and the FMI 3.0 modelDescription.xml that carries it.
pub fn token_and_xml<Id: Copy + PartialEq>(description: &Description3<Id>) -> (String, String) {
    signed(|token| write_xml(description, token))
}

/// The FMI 3.0 element name of a variable of `value_type`.
pub fn type_name(value_type: ValueType) -> &'static str {
    match value_type {
        ValueType::Real => "Float64",
        ValueType::Integer => "Int32",
        ValueType::Boolean => "Boolean",
        ValueType::String => "String",
    }
}

fn write_xml<Id: Copy + PartialEq>(d: &Description3<Id>, token: &str) -> io::Result<String> {
    let b = &d.base;
    let mut w = writer()?;
    w.create_element("fmiModelDescription")
        .with_attributes(root_attributes("3.0", ("instantiationToken", token), b))
        .write_inner_content(|w| {
            write_co_simulation(w, b.model_identifier)?;
            let units: Vec<Unit> = b.units.iter().copied().chain([TIME_UNIT]).collect();
            write_units(w, &units)?;
            write_type_definitions(w, &units)?;
            write_log_categories(w, b.log_categories)?;
            write_default_experiment(w, b.default_experiment)?;
            write_variables(w, b.variables, d.arrays, &units)?;
            write_structure(w, b.variables, d.arrays)
        })?;
    finish(w)
}

/// The name of the `Float64Type` of the variables in `unit` (the quantity it measures).
pub fn type_of_unit(unit: &str) -> &'static str {
    match unit {
        "m/s" => "Velocity",
        "m" => "Length",
        "rad" => "Angle",
        "rad/s" => "AngularVelocity",
        "N" => "Force",
        "N.m" => "Torque",
        "K" => "ThermodynamicTemperature",
        "s" => "Time",
        other => panic!("unit {other} has no Float64Type: add it to type_of_unit"),
    }
}

/// The `Float64Type` of the variables in `unit` shown in `display`: the quantity's name
/// ([`type_of_unit`]) for the unit's first display unit (or none), else the quantity "In" the
/// display unit (`VelocityInFtPerMin`). Some importers (rust-fmi) read no display unit on a
/// variable itself, so each pair has its type.
pub fn type_of(unit: &Unit, display: Option<&str>) -> String {
    let base = type_of_unit(unit.name);
    match (display, unit.display.first()) {
        (Some(d), Some(first)) if d != first.name => {
            let capitalised = d.split('/').map(|part| {
                let mut chars = part.chars();
                chars.next().map_or(String::new(), |c| {
                    c.to_ascii_uppercase().to_string() + chars.as_str()
                })
            });
            format!("{base}In{}", capitalised.collect::<Vec<_>>().join("Per"))
        }
        _ => base.to_string(),
    }
}

/// One `Float64Type` per unit with the unit's first display unit, and one for each of its other
/// display units ([`type_of`]).
fn write_type_definitions(w: &mut Writer<Vec<u8>>, units: &[Unit]) -> io::Result<()> {
    w.create_element("TypeDefinitions")
        .write_inner_content(|w| {
            for unit in units {
                let quantity = type_of_unit(unit.name);
                let displays: Vec<Option<&str>> = if unit.display.is_empty() {
                    vec![None]
                } else {
                    unit.display.iter().map(|d| Some(d.name)).collect()
                };
                for display in displays {
                    let name = type_of(unit, display);
                    let mut attributes = vec![
                        ("name", name.as_str()),
                        ("quantity", quantity),
                        ("unit", unit.name),
                    ];
                    if let Some(display) = display {
                        attributes.push(("displayUnit", display));
                    }
                    w.create_element("Float64Type")
                        .with_attributes(attributes)
                        .write_empty()?;
                }
            }
            Ok(())
        })?;
    Ok(())
}

fn write_co_simulation(w: &mut Writer<Vec<u8>>, model_identifier: &str) -> io::Result<()> {
    w.create_element("CoSimulation")
        .with_attributes([
            ("modelIdentifier", model_identifier),
            ("needsExecutionTool", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canGetAndSetFMUState", "true"),
            ("canSerializeFMUState", "true"),
            ("providesDirectionalDerivatives", "false"),
            ("providesAdjointDerivatives", "false"),
            ("providesPerElementDependencies", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("maxOutputDerivativeOrder", "0"),
            ("providesIntermediateUpdate", "false"),
            ("mightReturnEarlyFromDoStep", "false"),
            ("canReturnEarlyAfterIntermediateUpdate", "false"),
            // fmi3DoStep is one synchronous step with no events inside it.
            ("hasEventMode", "false"),
        ])
        .write_empty()?;
    Ok(())
}

fn write_variables<Id>(
    w: &mut Writer<Vec<u8>>,
    variables: &[Variable<Id>],
    arrays: &[ArrayOutput<Id>],
    units: &[Unit],
) -> io::Result<()> {
    w.create_element("ModelVariables")
        .write_inner_content(|w| {
            let vr = TIME_VALUE_REFERENCE.to_string();
            w.create_element("Float64")
                .with_attributes([
                    ("name", "time"),
                    ("valueReference", vr.as_str()),
                    (
                        "description",
                        "simulation time: the communication point the outputs are at",
                    ),
                    ("causality", "independent"),
                    ("variability", "continuous"),
                    ("declaredType", type_of_unit(TIME_UNIT.name)),
                ])
                .write_empty()?;
            for v in variables {
                write_variable(w, v, units)?;
            }
            for array in arrays {
                write_array(w, array)?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_variable<Id>(w: &mut Writer<Vec<u8>>, v: &Variable<Id>, units: &[Unit]) -> io::Result<()> {
    let mut attributes = variable_attributes(v);
    // The unit and display unit come with the declared type (one per unit and display unit).
    if let Some(unit) = v.unit {
        let declared = match units.iter().find(|u| u.name == unit) {
            Some(u) => type_of(u, v.display_unit),
            None => type_of_unit(unit).to_string(),
        };
        attributes.push(("declaredType", declared));
    }
    attributes.extend(bound_attributes(v));
    // A String's start is a child element (FMI 3.0 Sec. 2.4.7.5), every other one an attribute.
    let mut string_start = None;
    match v.start {
        Some(Start::Real(x)) => attributes.push(("start", x.to_string())),
        Some(Start::Integer(i)) => attributes.push(("start", i.to_string())),
        Some(Start::Boolean(b)) => attributes.push(("start", b.to_string())),
        Some(Start::String(s)) => string_start = Some(s),
        None => {}
    }
    let element = w
        .create_element(type_name(v.value_type))
        .with_attributes(attributes.iter().map(|(n, x)| (*n, x.as_str())));
    match string_start {
        Some(start) => {
            element.write_inner_content(|w| {
                w.create_element("Start")
                    .with_attribute(("value", start))
                    .write_empty()?;
                Ok(())
            })?;
        }
        None => {
            element.write_empty()?;
        }
    }
    Ok(())
}

/// An array's structural parameter (UInt64) and its output, `[points, columns]` Float64.
fn write_array<Id>(w: &mut Writer<Vec<u8>>, shape: &ArrayOutput<Id>) -> io::Result<()> {
    let points_vr = shape.points_value_reference.to_string();
    let (min, max) = (
        shape.points_range.0.to_string(),
        shape.points_range.1.to_string(),
    );
    let start = shape.points_start.to_string();
    w.create_element("UInt64")
        .with_attributes([
            ("name", shape.points_name),
            ("valueReference", points_vr.as_str()),
            ("description", shape.points_description),
            ("causality", "structuralParameter"),
            ("variability", "fixed"),
            ("initial", "exact"),
            ("min", min.as_str()),
            ("max", max.as_str()),
            ("start", start.as_str()),
        ])
        .write_empty()?;
    let shape_vr = shape.shape_value_reference.to_string();
    w.create_element("Float64")
        .with_attributes([
            ("name", shape.shape_name),
            ("valueReference", shape_vr.as_str()),
            ("description", shape.shape_description),
            ("causality", "output"),
            ("variability", "continuous"),
            ("initial", "calculated"),
            ("declaredType", type_of_unit(shape.unit)),
        ])
        .write_inner_content(|w| {
            // [points, columns]: the first dimension is the structural parameter's value.
            let columns = shape.columns.to_string();
            w.create_element("Dimension")
                .with_attribute(("valueReference", points_vr.as_str()))
                .write_empty()?;
            w.create_element("Dimension")
                .with_attribute(("start", columns.as_str()))
                .write_empty()?;
            Ok(())
        })?;
    Ok(())
}

/// The value references of `ids`, sorted, as a list attribute.
fn value_references<Id: PartialEq>(variables: &[Variable<Id>], ids: &[Id]) -> String {
    let list = ids.iter().map(|id| {
        let v = variables.iter().find(|v| v.id == *id);
        v.expect("every id names a row of its table")
            .value_reference
    });
    sorted_list(list.collect())
}

fn write_structure<Id: PartialEq>(
    w: &mut Writer<Vec<u8>>,
    variables: &[Variable<Id>],
    arrays: &[ArrayOutput<Id>],
) -> io::Result<()> {
    let outputs: Vec<&Variable<Id>> = variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            // As in FMI 2.0: an output changes only in fmi3DoStep, from the inputs the step
            // started with, so no output depends directly on an input (an empty list).
            for v in &outputs {
                write_unknown(w, "Output", v.value_reference, "")?;
            }
            for shape in arrays {
                write_unknown(w, "Output", shape.shape_value_reference, "")?;
            }
            // FMI 3.0 Sec. 2.4.8: the outputs with initial = approx or calculated (no
            // calculated parameters, no states here).
            for v in outputs
                .iter()
                .filter(|v| v.initial == Some(Initial::Calculated))
            {
                let dependencies = value_references(variables, v.initial_depends_on);
                write_unknown(w, "InitialUnknown", v.value_reference, &dependencies)?;
            }
            // An array depends on what it declares, and on its number of points.
            for shape in arrays {
                let mut dependencies = value_references(variables, shape.initial_depends_on);
                dependencies.push_str(&format!(" {}", shape.points_value_reference));
                write_unknown(
                    w,
                    "InitialUnknown",
                    shape.shape_value_reference,
                    &dependencies,
                )?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_unknown(
    w: &mut Writer<Vec<u8>>,
    tag: &str,
    value_reference: u32,
    dependencies: &str,
) -> io::Result<()> {
    let vr = value_reference.to_string();
    w.create_element(tag)
        .with_attributes([
            ("valueReference", vr.as_str()),
            ("dependencies", dependencies),
        ])
        .write_empty()?;
    Ok(())
}
