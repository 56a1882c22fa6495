//! `OspModelDescription.xml` (the Open Simulation Platform's Interface Specification, OSP-IS
//! 1.0) written from a model's variable table and its variable groups, so that OSP tools
//! connect models by what their variables are (libcosim's `VariableGroupConnection`, the OSP
//! validator).

use crate::variables::{Unit, Variable};
use crate::xml::{finish, writer};
use quick_xml::Writer;
use std::io;

/// The OSP-IS 1.0 namespace.
const NAMESPACE: &str = "https://open-simulation-platform.com/OspModelDescription/1.0.0";

/// One OSP-IS variable group: its type (the element name, a quantity of the OSP ontology), a
/// name unique in the file, and its variables (a vector's components in order); or, for a
/// `Generic` group, the groups inside it.
#[derive(Debug, Clone, Copy)]
pub struct Group<Id: 'static> {
    pub kind: &'static str,
    pub name: &'static str,
    pub variables: &'static [Id],
    pub groups: &'static [Group<Id>],
}

/// A quantity group of `variables`.
pub const fn group<Id>(
    kind: &'static str,
    name: &'static str,
    variables: &'static [Id],
) -> Group<Id> {
    Group {
        kind,
        name,
        variables,
        groups: &[],
    }
}

/// The generated OspModelDescription.xml of the variables of `table` grouped by `groups`,
/// with the units `units`.
pub fn write<Id: PartialEq>(
    units: &[Unit],
    groups: &[Group<Id>],
    table: &'static [Variable<Id>],
) -> String {
    write_xml(units, groups, table).expect("writing XML to memory cannot fail")
}

fn write_xml<Id: PartialEq>(
    units: &[Unit],
    groups: &[Group<Id>],
    table: &'static [Variable<Id>],
) -> io::Result<String> {
    let mut w = writer()?;
    w.create_element("OspModelDescription")
        .with_attributes([("xmlns", NAMESPACE), ("version", "1.0")])
        .write_inner_content(|w| {
            w.create_element("UnitDefinitions")
                .write_inner_content(|w| {
                    for unit in units {
                        let exponents = [
                            ("kg", unit.kg),
                            ("m", unit.m),
                            ("s", unit.s),
                            ("A", 0),
                            ("K", unit.kelvin),
                            ("mol", 0),
                            ("cd", 0),
                            ("rad", unit.rad),
                        ]
                        .map(|(name, exponent)| (name, exponent.to_string()));
                        w.create_element("Unit")
                            .with_attribute(("name", unit.name))
                            .write_inner_content(|w| {
                                w.create_element("BaseUnit")
                                    .with_attributes(
                                        exponents.iter().map(|(n, e)| (*n, e.as_str())),
                                    )
                                    .with_attributes([("factor", "1.0"), ("offset", "0.0")])
                                    .write_empty()?;
                                Ok(())
                            })?;
                    }
                    Ok(())
                })?;
            w.create_element("VariableGroups")
                .write_inner_content(|w| {
                    for group in groups {
                        write_group(w, group, table)?;
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    finish(w)
}

fn write_group<Id: PartialEq>(
    w: &mut Writer<Vec<u8>>,
    group: &Group<Id>,
    table: &'static [Variable<Id>],
) -> io::Result<()> {
    w.create_element(group.kind)
        .with_attribute(("name", group.name))
        .write_inner_content(|w| {
            for id in group.variables {
                let variable = table
                    .iter()
                    .find(|v| v.id == *id)
                    .expect("every id names a row of its table");
                let mut element = w
                    .create_element("Variable")
                    .with_attribute(("ref", variable.name));
                if let Some(unit) = variable.unit {
                    element = element.with_attribute(("unit", unit));
                }
                element.write_empty()?;
            }
            for inner in group.groups {
                write_group(w, inner, table)?;
            }
            Ok(())
        })?;
    Ok(())
}
