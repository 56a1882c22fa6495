//! The parts of a modelDescription that FMI 2.0 and 3.0 write alike, with quick-xml.

use crate::fmi2::model_description::Description;
use crate::variables::{Causality, Initial, Unit, ValueType, Variability, Variable};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use std::io;

/// A writer with the XML declaration written, indenting by two spaces.
pub fn writer() -> io::Result<Writer<Vec<u8>>> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    Ok(w)
}

/// The text `w` wrote, with a final newline.
pub fn finish(w: Writer<Vec<u8>>) -> io::Result<String> {
    let mut text = String::from_utf8(w.into_inner()).map_err(io::Error::other)?;
    text.push('\n');
    Ok(text)
}

/// The attributes of `fmiModelDescription` both standards write: `fmiVersion`, the
/// description's names, and the token that the instantiate function checks under its name in
/// that standard (`guid`, `instantiationToken`).
pub fn root_attributes<'a, Id>(
    fmi_version: &'a str,
    (token_name, token): (&'a str, &'a str),
    d: &'a Description<Id>,
) -> Vec<(&'a str, &'a str)> {
    vec![
        ("fmiVersion", fmi_version),
        ("modelName", d.model_identifier),
        (token_name, token),
        ("description", d.description),
        ("version", d.version),
        ("license", d.license),
        ("generationTool", d.generation_tool.as_str()),
        ("variableNamingConvention", "structured"),
    ]
}

/// The attributes a variable's element starts with in both standards: name, valueReference,
/// description (a choice's lists its codes), causality, variability and initial.
pub fn variable_attributes<Id>(v: &Variable<Id>) -> Vec<(&'static str, String)> {
    let description = match v.choice {
        Some(choice) => choice.description(),
        None => v.description.to_string(),
    };
    let mut attributes = vec![
        ("name", v.name.to_string()),
        ("valueReference", v.value_reference.to_string()),
        ("description", description),
        ("causality", causality(v.causality).to_string()),
        ("variability", variability(v.variability).to_string()),
    ];
    match v.initial {
        Some(Initial::Exact) => attributes.push(("initial", "exact".into())),
        Some(Initial::Calculated) => attributes.push(("initial", "calculated".into())),
        None => {}
    }
    attributes
}

/// A variable's `min` and `max`, if it has them: an integer's as integers (FMI 2.0 Sec. 2.2.7,
/// FMI 3.0 Sec. 2.4.7.5).
pub fn bound_attributes<Id>(v: &Variable<Id>) -> Vec<(&'static str, String)> {
    let bound = |x: f64| match v.value_type {
        ValueType::Integer => (x as i32).to_string(),
        _ => x.to_string(),
    };
    [("min", v.min), ("max", v.max)]
        .into_iter()
        .filter_map(|(name, x)| Some((name, bound(x?))))
        .collect()
}

/// `numbers`, sorted, as an XML list attribute (space-separated).
pub fn sorted_list<T: Ord + ToString>(mut numbers: Vec<T>) -> String {
    numbers.sort_unstable();
    numbers
        .iter()
        .map(|n| n.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

pub fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

pub fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// `UnitDefinitions` with `units` (the same element in FMI 2.0 and 3.0).
pub fn write_units(w: &mut Writer<Vec<u8>>, units: &[Unit]) -> io::Result<()> {
    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for unit in units {
                w.create_element("Unit")
                    .with_attribute(("name", unit.name))
                    .write_inner_content(|w| {
                        let exponents = [
                            ("kg", unit.kg),
                            ("m", unit.m),
                            ("s", unit.s),
                            ("K", unit.kelvin),
                            ("rad", unit.rad),
                        ];
                        let attributes: Vec<(&str, String)> = exponents
                            .iter()
                            .filter(|(_, e)| *e != 0)
                            .map(|(n, e)| (*n, e.to_string()))
                            .collect();
                        w.create_element("BaseUnit")
                            .with_attributes(attributes.iter().map(|(n, e)| (*n, e.as_str())))
                            .write_empty()?;
                        for display in unit.display {
                            let factor = display.factor.to_string();
                            let offset = display.offset.to_string();
                            let mut element = w
                                .create_element("DisplayUnit")
                                .with_attribute(("name", display.name))
                                .with_attribute(("factor", factor.as_str()));
                            if display.offset != 0.0 {
                                element = element.with_attribute(("offset", offset.as_str()));
                            }
                            element.write_empty()?;
                        }
                        Ok(())
                    })?;
            }
            Ok(())
        })?;
    Ok(())
}

/// `LogCategories`: (name, description) of each (the same element in FMI 2.0 and 3.0).
pub fn write_log_categories(
    w: &mut Writer<Vec<u8>>,
    categories: &[(&str, &str)],
) -> io::Result<()> {
    w.create_element("LogCategories").write_inner_content(|w| {
        for (name, description) in categories {
            w.create_element("Category")
                .with_attributes([("name", *name), ("description", *description)])
                .write_empty()?;
        }
        Ok(())
    })?;
    Ok(())
}

/// `DefaultExperiment` of (start, stop, step) [s].
pub fn write_default_experiment(
    w: &mut Writer<Vec<u8>>,
    (start, stop, step): (f64, f64, f64),
) -> io::Result<()> {
    w.create_element("DefaultExperiment")
        .with_attributes([
            ("startTime", start.to_string().as_str()),
            ("stopTime", stop.to_string().as_str()),
            ("stepSize", step.to_string().as_str()),
        ])
        .write_empty()?;
    Ok(())
}
