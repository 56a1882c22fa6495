//! The FMI 3.0 `modelDescription.xml`, generated from the same variable table as the FMI 2.0
//! one, with quick-xml.
//!
//! The committed copy is `modelDescription/modelDescription-fmi3.xml`; the test
//! `committed_model_description_is_current` fails when it differs from what the code
//! generates. Regenerate it with
//!
//! ```text
//! TOWSIM_BLESS=1 cargo test -p towsim --lib model_description
//! ```
//!
//! What differs from FMI 2.0 (FMI 3.0 Secs. 2.4.4-2.4.8): the variables are typed elements
//! (`Float64`, `Int32`, `Boolean`, `String` with a `Start` child); each Float64 with a unit
//! declares it through a `Float64Type` of `TypeDefinitions`, one per unit with its display unit
//! (the form every FMI 3.0 importer reads: rust-fmi 0.8 reads no `unit` attribute on a
//! variable); `time` is declared as the independent variable; `ModelStructure` names variables
//! by value reference; the instantiation token, checked by fmi3InstantiateCoSimulation, is a
//! hash of the file with an empty token, as the FMI 2.0 guid is.

use super::super::MODEL_IDENTIFIER;
use super::super::model_description::{DEFAULT_EXPERIMENT, guid_of};
use super::super::variables::{
    Causality, Initial, LOG_CATEGORIES, SHAPE_POINTS_RANGE, SHAPES, ShapeVariables, Start,
    TIME_UNIT, TIME_VALUE_REFERENCE, UNITS, Unit, VARIABLES, ValueType, VarId, Variable,
};
use fmi_layer::xml::{causality, variability, write_log_categories, write_units};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use std::io;
use std::sync::LazyLock;

/// Where the committed copy lives, relative to the crate root.
pub const COMMITTED_PATH: &str = "modelDescription/modelDescription-fmi3.xml";

/// The generated FMI 3.0 modelDescription.xml.
pub fn model_description() -> &'static str {
    static XML: LazyLock<String> = LazyLock::new(|| {
        write_xml(instantiation_token()).expect("writing XML to memory cannot fail")
    });
    &XML
}

/// The `instantiationToken` in [`model_description`], which fmi3InstantiateCoSimulation checks.
pub fn instantiation_token() -> &'static str {
    static TOKEN: LazyLock<String> =
        LazyLock::new(|| guid_of(&write_xml("").expect("writing XML to memory cannot fail")));
    &TOKEN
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

fn write_xml(token: &str) -> io::Result<String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let version = env!("CARGO_PKG_VERSION");
    let tool = format!("towsim {version} (src/fmi/fmi3/model_description.rs)");
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "3.0"),
            ("modelName", MODEL_IDENTIFIER),
            ("instantiationToken", token),
            ("description", env!("CARGO_PKG_DESCRIPTION")),
            ("version", version),
            ("license", env!("CARGO_PKG_LICENSE")),
            ("generationTool", tool.as_str()),
            ("variableNamingConvention", "structured"),
        ])
        .write_inner_content(|w| {
            write_co_simulation(w)?;
            let units: Vec<Unit> = UNITS.iter().copied().chain([TIME_UNIT]).collect();
            write_units(w, &units)?;
            write_type_definitions(w, &units)?;
            write_log_categories(w, LOG_CATEGORIES)?;
            let (start, stop, step) = DEFAULT_EXPERIMENT;
            w.create_element("DefaultExperiment")
                .with_attributes([
                    ("startTime", start.to_string().as_str()),
                    ("stopTime", stop.to_string().as_str()),
                    ("stepSize", step.to_string().as_str()),
                ])
                .write_empty()?;
            write_variables(w)?;
            write_structure(w)
        })?;
    let mut text = String::from_utf8(w.into_inner()).map_err(io::Error::other)?;
    text.push('\n');
    Ok(text)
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

/// One `Float64Type` per unit, with the unit's display unit (each unit has one).
fn write_type_definitions(w: &mut Writer<Vec<u8>>, units: &[Unit]) -> io::Result<()> {
    w.create_element("TypeDefinitions")
        .write_inner_content(|w| {
            for unit in units {
                let name = type_of_unit(unit.name);
                let mut attributes = vec![("name", name), ("quantity", name), ("unit", unit.name)];
                if let Some(display) = unit.display.first() {
                    attributes.push(("displayUnit", display.name));
                }
                w.create_element("Float64Type")
                    .with_attributes(attributes)
                    .write_empty()?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_co_simulation(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    w.create_element("CoSimulation")
        .with_attributes([
            ("modelIdentifier", MODEL_IDENTIFIER),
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

fn write_variables(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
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
            for v in VARIABLES {
                write_variable(w, v)?;
            }
            for shape in &SHAPES {
                write_shape(w, shape)?;
            }
            Ok(())
        })?;
    Ok(())
}

fn write_variable(w: &mut Writer<Vec<u8>>, v: &Variable) -> io::Result<()> {
    let vr = v.value_reference.to_string();
    let description = match v.choice {
        Some(choice) => choice.description(),
        None => v.description.to_string(),
    };
    let mut attributes: Vec<(&str, String)> = vec![
        ("name", v.name.to_string()),
        ("valueReference", vr),
        ("description", description),
        ("causality", causality(v.causality).to_string()),
        ("variability", variability(v.variability).to_string()),
    ];
    match v.initial {
        Some(Initial::Exact) => attributes.push(("initial", "exact".into())),
        Some(Initial::Calculated) => attributes.push(("initial", "calculated".into())),
        None => {}
    }
    // The unit and display unit come with the declared type (one per unit).
    if let Some(unit) = v.unit {
        attributes.push(("declaredType", type_of_unit(unit).to_string()));
    }
    // FMI 3.0 Sec. 2.4.7.5: min and max of an Int32 are integers.
    let bound = |x: f64| match v.value_type {
        ValueType::Integer => (x as i32).to_string(),
        _ => x.to_string(),
    };
    if let Some(min) = v.min {
        attributes.push(("min", bound(min)));
    }
    if let Some(max) = v.max {
        attributes.push(("max", bound(max)));
    }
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

/// A shape's structural parameter (UInt64) and its array output, `[points, 3]` Float64.
fn write_shape(w: &mut Writer<Vec<u8>>, shape: &ShapeVariables) -> io::Result<()> {
    let points_vr = shape.points_value_reference.to_string();
    let (min, max) = (
        SHAPE_POINTS_RANGE.0.to_string(),
        SHAPE_POINTS_RANGE.1.to_string(),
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
            ("declaredType", type_of_unit("m")),
        ])
        .write_inner_content(|w| {
            // [points, 3]: the first dimension is the structural parameter's value.
            w.create_element("Dimension")
                .with_attribute(("valueReference", points_vr.as_str()))
                .write_empty()?;
            w.create_element("Dimension")
                .with_attribute(("start", "3"))
                .write_empty()?;
            Ok(())
        })?;
    Ok(())
}

fn value_references(ids: &[VarId]) -> String {
    let mut list: Vec<u32> = ids.iter().map(|id| id.variable().value_reference).collect();
    list.sort_unstable();
    list.iter()
        .map(|r| r.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

fn write_structure(w: &mut Writer<Vec<u8>>) -> io::Result<()> {
    let outputs: Vec<&Variable> = VARIABLES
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
            for shape in &SHAPES {
                write_unknown(w, "Output", shape.shape_value_reference, "")?;
            }
            // FMI 3.0 Sec. 2.4.8: the outputs with initial = approx or calculated (no
            // calculated parameters, no states here).
            for v in outputs
                .iter()
                .filter(|v| v.initial == Some(Initial::Calculated))
            {
                let dependencies = value_references(v.initial_depends_on);
                write_unknown(w, "InitialUnknown", v.value_reference, &dependencies)?;
            }
            // A shape depends on what the body's position does, and on its number of points.
            for shape in &SHAPES {
                let mut dependencies =
                    value_references(VarId::BodyDepth.variable().initial_depends_on);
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;
    use std::path::Path;

    #[test]
    fn committed_model_description_is_current() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(COMMITTED_PATH);
        let generated = model_description();
        if std::env::var_os("TOWSIM_BLESS").is_some() {
            std::fs::create_dir_all(path.parent().expect("has a parent")).expect("mkdir");
            std::fs::write(&path, generated).expect("write modelDescription-fmi3.xml");
            return;
        }
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == generated,
            "{} differs from the XML the variable table generates.\nRegenerate it with:\n    \
             TOWSIM_BLESS=1 cargo test -p towsim --lib model_description\nand commit it.",
            path.display()
        );
    }

    #[test]
    fn instantiation_token_is_the_hash_of_the_content_and_differs_from_the_fmi2_guid() {
        assert!(
            model_description()
                .contains(&format!("instantiationToken=\"{}\"", instantiation_token()))
        );
        assert_ne!(
            instantiation_token(),
            super::super::super::model_description::guid()
        );
    }

    /// Every element's tag and attributes, in document order.
    fn elements(xml: &str) -> Vec<(String, HashMap<String, String>)> {
        let mut reader = quick_xml::Reader::from_str(xml);
        let mut found = Vec::new();
        loop {
            match reader.read_event().expect("well-formed XML") {
                Event::Eof => break,
                Event::Start(e) | Event::Empty(e) => {
                    let attributes = e
                        .attributes()
                        .map(|a| {
                            let a = a.expect("attribute");
                            let value = a
                                .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                                .expect("value")
                                .into_owned();
                            (a.key.as_ref().to_string(), value)
                        })
                        .collect();
                    found.push((e.name().as_ref().to_string(), attributes));
                }
                _ => {}
            }
        }
        found
    }

    #[test]
    fn every_variable_of_the_table_appears_with_its_value_reference_and_fmi3_type() {
        let elements = elements(model_description());
        for v in VARIABLES {
            let (tag, attributes) = elements
                .iter()
                .find(|(_, a)| a.get("name").map(String::as_str) == Some(v.name))
                .unwrap_or_else(|| panic!("{} missing", v.name));
            assert_eq!(tag, type_name(v.value_type), "{}", v.name);
            assert_eq!(
                attributes["valueReference"],
                v.value_reference.to_string(),
                "{}",
                v.name
            );
        }
        let time = elements
            .iter()
            .find(|(_, a)| a.get("causality").map(String::as_str) == Some("independent"))
            .expect("an independent variable");
        assert_eq!(time.1["name"], "time");
        assert_eq!(time.1["valueReference"], TIME_VALUE_REFERENCE.to_string());
        assert!(
            VARIABLES
                .iter()
                .all(|v| v.value_reference != TIME_VALUE_REFERENCE)
        );
    }

    #[test]
    fn outputs_declare_no_direct_feedthrough_and_initial_unknowns_name_value_references() {
        let elements = elements(model_description());
        let outputs: Vec<_> = elements.iter().filter(|(t, _)| t == "Output").collect();
        let output_count = VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .count();
        assert_eq!(outputs.len(), output_count + SHAPES.len());
        assert!(outputs.iter().all(|(_, a)| a["dependencies"].is_empty()));
        let heading = elements
            .iter()
            .find(|(t, a)| {
                t == "InitialUnknown"
                    && a["valueReference"]
                        == VarId::HeadingDifference
                            .variable()
                            .value_reference
                            .to_string()
            })
            .expect("headingDifference is an initial unknown");
        let dependencies: Vec<u32> = heading.1["dependencies"]
            .split(' ')
            .map(|r| r.parse().expect("a value reference"))
            .collect();
        // ship.speed and staticOffset by value reference (100 and 5), not by index.
        assert!(dependencies.contains(&VarId::ShipSpeed.variable().value_reference));
        assert!(dependencies.contains(&VarId::StaticOffset.variable().value_reference));
    }

    #[test]
    fn every_unit_has_a_type_whose_display_unit_is_the_variables() {
        for v in VARIABLES {
            if let Some(unit) = v.unit {
                let u = UNITS.iter().find(|u| u.name == unit).expect(unit);
                // The type carries the unit's first display unit: it must be the variable's.
                assert_eq!(
                    u.display.first().map(|d| d.name),
                    v.display_unit,
                    "{}",
                    v.name
                );
                let declared = format!("declaredType=\"{}\"", type_of_unit(unit));
                let element = model_description()
                    .split(&format!("name=\"{}\"", v.name))
                    .nth(1)
                    .expect(v.name);
                assert!(element[..element.find('>').expect("closed")].contains(&declared));
            }
        }
        // Only the types carry units.
        for line in model_description().lines() {
            if line.trim_start().starts_with("<Float64 ") {
                assert!(!line.contains(" unit="), "{line}");
            }
        }
    }

    #[test]
    fn each_shape_is_an_array_sized_by_its_structural_parameter() {
        let xml = model_description();
        for shape in &SHAPES {
            let points = format!(
                "<UInt64 name=\"{}\" valueReference=\"{}\"",
                shape.points_name, shape.points_value_reference
            );
            let element = xml.split(&points).nth(1).expect(shape.points_name);
            let element = &element[..element.find("/>").expect("closed")];
            assert!(
                element.contains("causality=\"structuralParameter\""),
                "{element}"
            );
            assert!(element.contains(&format!("start=\"{}\"", shape.points_start)));
            let array = xml
                .split(&format!("<Float64 name=\"{}\"", shape.shape_name))
                .nth(1)
                .expect(shape.shape_name);
            let array = &array[..array.find("</Float64>").expect("closed")];
            assert!(array.contains("causality=\"output\""), "{array}");
            assert!(
                array.contains(&format!(
                    "<Dimension valueReference=\"{}\"/>",
                    shape.points_value_reference
                )),
                "{array}"
            );
            assert!(array.contains("<Dimension start=\"3\"/>"), "{array}");
        }
    }

    #[test]
    fn strings_carry_their_start_as_a_child_element() {
        let xml = model_description();
        assert!(xml.contains("<String name=\"systemFile\""));
        let system_file = xml
            .split("<String name=\"systemFile\"")
            .nth(1)
            .expect("systemFile");
        let element = &system_file[..system_file.find("</String>").expect("closed")];
        assert!(element.contains("<Start value=\"\"/>"), "{element}");
    }

    #[test]
    fn capabilities_declare_a_synchronous_co_simulation_with_fmu_state() {
        let xml = model_description();
        for needle in [
            "fmiVersion=\"3.0\"",
            "canGetAndSetFMUState=\"true\"",
            "canSerializeFMUState=\"true\"",
            "hasEventMode=\"false\"",
            "mightReturnEarlyFromDoStep=\"false\"",
            "providesIntermediateUpdate=\"false\"",
            "canHandleVariableCommunicationStepSize=\"true\"",
            "<DefaultExperiment startTime=\"0\" stopTime=\"600\" stepSize=\"0.2\"/>",
        ] {
            assert!(xml.contains(needle), "missing {needle}");
        }
    }
}
