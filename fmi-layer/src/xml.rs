//! The parts of a modelDescription that FMI 2.0 and 3.0 write alike, with quick-xml.

use crate::variables::{Causality, Unit, Variability};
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
