//! An FMI 2.0 Co-Simulation `modelDescription.xml` written from a model's variable table
//! ([`Description`]), with quick-xml. The guid is a hash of the file's content with an empty
//! guid ([`guid_and_xml`]), so it changes exactly when the interface does, and the same sources
//! always give the same file.

use crate::digest::signed;
use crate::variables::{Causality, Initial, Start, Unit, ValueType, Variable, index_of};
use crate::xml::{bound_attributes, finish, root_attributes, sorted_list, variable_attributes};
use crate::xml::{write_default_experiment, write_log_categories, write_units, writer};
use quick_xml::Writer;
use std::io;

/// What a model's FMI 2.0 modelDescription is written from.
#[derive(Debug, Clone)]
pub struct Description<Id: 'static> {
    /// `modelName` and `modelIdentifier`: the shared library's name inside the FMU.
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub version: &'static str,
    pub license: &'static str,
    pub generation_tool: String,
    pub units: &'static [Unit],
    /// (name, description) of each log category.
    pub log_categories: &'static [(&'static str, &'static str)],
    /// DefaultExperiment: start, stop, step [s].
    pub default_experiment: (f64, f64, f64),
    pub variables: &'static [Variable<Id>],
}

/// The guid and the modelDescription.xml that carries it.
pub fn guid_and_xml<Id: PartialEq>(description: &Description<Id>) -> (String, String) {
    signed(|guid| write_xml(description, guid))
}

fn indices<Id: PartialEq>(table: &[Variable<Id>], ids: &[Id]) -> String {
    sorted_list(ids.iter().map(|id| index_of(table, id)).collect())
}

fn write_xml<Id: PartialEq>(d: &Description<Id>, guid: &str) -> io::Result<String> {
    let mut w = writer()?;
    w.create_element("fmiModelDescription")
        .with_attributes(root_attributes("2.0", ("guid", guid), d))
        .with_attribute(("numberOfEventIndicators", "0"))
        .write_inner_content(|w| {
            write_co_simulation(w, d.model_identifier)?;
            write_units(w, d.units)?;
            write_log_categories(w, d.log_categories)?;
            write_default_experiment(w, d.default_experiment)?;
            write_variables(w, d.variables)?;
            write_structure(w, d.variables)
        })?;
    finish(w)
}

fn write_co_simulation(w: &mut Writer<Vec<u8>>, model_identifier: &str) -> io::Result<()> {
    w.create_element("CoSimulation")
        .with_attributes([
            ("modelIdentifier", model_identifier),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "false"),
            ("maxOutputDerivativeOrder", "0"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            // The FMU allocates with Rust's allocator, never through the callbacks.
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ])
        .write_empty()?;
    Ok(())
}

fn write_variables<Id>(w: &mut Writer<Vec<u8>>, variables: &[Variable<Id>]) -> io::Result<()> {
    w.create_element("ModelVariables")
        .write_inner_content(|w| {
            for v in variables {
                let attributes = variable_attributes(v);
                w.create_element("ScalarVariable")
                    .with_attributes(attributes.iter().map(|(n, x)| (*n, x.as_str())))
                    .write_inner_content(|w| write_type_element(w, v))?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_type_element<Id>(w: &mut Writer<Vec<u8>>, v: &Variable<Id>) -> io::Result<()> {
    let tag = match v.value_type {
        ValueType::Real => "Real",
        ValueType::Integer => "Integer",
        ValueType::Boolean => "Boolean",
        ValueType::String => "String",
    };
    let mut attributes: Vec<(&str, String)> = Vec::new();
    if let Some(unit) = v.unit {
        attributes.push(("unit", unit.to_string()));
    }
    if let Some(display) = v.display_unit {
        attributes.push(("displayUnit", display.to_string()));
    }
    match v.start {
        Some(Start::Real(x)) => attributes.push(("start", x.to_string())),
        Some(Start::Integer(i)) => attributes.push(("start", i.to_string())),
        Some(Start::Boolean(b)) => attributes.push(("start", b.to_string())),
        Some(Start::String(s)) => attributes.push(("start", s.to_string())),
        None => {}
    }
    attributes.extend(bound_attributes(v));
    w.create_element(tag)
        .with_attributes(attributes.iter().map(|(n, x)| (*n, x.as_str())))
        .write_empty()?;
    Ok(())
}

fn write_structure<Id: PartialEq>(
    w: &mut Writer<Vec<u8>>,
    table: &[Variable<Id>],
) -> io::Result<()> {
    let outputs: Vec<&Variable<Id>> = table
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    w.create_element("ModelStructure")
        .write_inner_content(|w| {
            // An output changes only in fmi2DoStep (from the inputs the step started with):
            // no output depends directly on an input, so none closes an algebraic loop
            // through a master's connections (FMI 2.0 Sec. 2.2.8: an empty list).
            w.create_element("Outputs").write_inner_content(|w| {
                for v in &outputs {
                    write_unknown(w, table, v, &[])?;
                }
                Ok(())
            })?;
            // FMI 2.0 Sec. 2.2.8: for Co-Simulation, the outputs with initial = approx or
            // calculated (no calculated parameters, no states here).
            w.create_element("InitialUnknowns")
                .write_inner_content(|w| {
                    for v in outputs
                        .iter()
                        .filter(|v| v.initial == Some(Initial::Calculated))
                    {
                        write_unknown(w, table, v, v.initial_depends_on)?;
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(())
}

fn write_unknown<Id: PartialEq>(
    w: &mut Writer<Vec<u8>>,
    table: &[Variable<Id>],
    v: &Variable<Id>,
    depends_on: &[Id],
) -> io::Result<()> {
    let index = index_of(table, &v.id).to_string();
    w.create_element("Unknown")
        .with_attributes([
            ("index", index.as_str()),
            ("dependencies", indices(table, depends_on).as_str()),
        ])
        .write_empty()?;
    Ok(())
}
