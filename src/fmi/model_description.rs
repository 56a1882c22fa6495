//! Both `modelDescription.xml` files, generated from the variable table by the generic layer.
//!
//! The committed copies are `modelDescription/modelDescription.xml` and
//! `modelDescription-fmi3.xml`; the test `committed_model_descriptions_are_current` fails when
//! one differs from what the code generates. Regenerate it with
//!
//! ```text
//! TOWSIM_BLESS=1 cargo test -p towsim --lib model_description
//! ```
//!
//! The guid is a hash of the file's content with an empty guid, so it changes exactly when the
//! interface does, and the same sources always give the same file.

use super::MODEL_IDENTIFIER;
use super::variables::{LOG_CATEGORIES, SHAPES, UNITS, VARIABLES, VarId};
use fmi_layer::Standard;
use fmi_layer::fmi2::model_description::Description;
use fmi_layer::fmi3::model_description::Description3;
use fmi_layer::model_description::Generated;

/// Where the committed copies live, relative to the crate root.
pub const COMMITTED_PATH: &str = "modelDescription/modelDescription.xml";
pub const FMI3_COMMITTED_PATH: &str = "modelDescription/modelDescription-fmi3.xml";

/// DefaultExperiment: start, stop, step [s] (the production system's 0.2 s data rate).
const DEFAULT_EXPERIMENT: (f64, f64, f64) = (0.0, 600.0, 0.2);

/// What the towed system's modelDescription of `standard` is written from: the variables, and
/// in FMI 3.0 the shape arrays.
fn description(standard: Standard) -> Description3<VarId> {
    let version = env!("CARGO_PKG_VERSION");
    let source = match standard {
        Standard::Fmi2 => "src/fmi/model_description.rs",
        Standard::Fmi3 => "src/fmi/fmi3/model_description.rs",
    };
    let base = Description {
        model_identifier: MODEL_IDENTIFIER,
        description: env!("CARGO_PKG_DESCRIPTION"),
        version,
        license: env!("CARGO_PKG_LICENSE"),
        generation_tool: format!("towsim {version} ({source})"),
        units: UNITS,
        log_categories: LOG_CATEGORIES,
        default_experiment: DEFAULT_EXPERIMENT,
        variables: VARIABLES,
    };
    Description3 {
        base,
        arrays: &SHAPES,
    }
}

/// Both generated modelDescription.xml files.
pub static GENERATED: Generated<VarId> = Generated::new(description);

/// The generated FMI 2.0 modelDescription.xml.
pub fn model_description() -> &'static str {
    GENERATED.xml(Standard::Fmi2)
}

/// Its guid, which fmi2Instantiate checks.
pub fn guid() -> &'static str {
    GENERATED.token(Standard::Fmi2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::variables::Causality;
    use fmi_layer::digest::guid_of;
    use fmi_layer::model_description::check_committed;
    use quick_xml::events::Event;
    use std::collections::HashMap;

    #[test]
    fn committed_model_descriptions_are_current() {
        let command = "cargo test -p towsim --lib model_description";
        let crate_dir = env!("CARGO_MANIFEST_DIR");
        for (standard, path) in [
            (Standard::Fmi2, COMMITTED_PATH),
            (Standard::Fmi3, FMI3_COMMITTED_PATH),
        ] {
            check_committed(crate_dir, path, GENERATED.xml(standard), command);
        }
    }

    #[test]
    fn guid_is_deterministic_and_depends_on_content() {
        assert_eq!(guid_of("abc"), guid_of("abc"));
        assert_ne!(guid_of("abc"), guid_of("abd"));
        assert_eq!(guid_of("").len(), 38);
        assert!(model_description().contains(&format!("guid=\"{}\"", guid())));
    }

    #[test]
    fn xml_has_the_capabilities_the_contract_requires() {
        let xml = model_description();
        for needle in [
            "fmiVersion=\"2.0\"",
            "variableNamingConvention=\"structured\"",
            "numberOfEventIndicators=\"0\"",
            "modelIdentifier=\"TowedSystem\"",
            "canHandleVariableCommunicationStepSize=\"true\"",
            "canGetAndSetFMUstate=\"true\"",
            "canSerializeFMUstate=\"true\"",
            "canBeInstantiatedOnlyOncePerProcess=\"false\"",
            "needsExecutionTool=\"false\"",
            "<DefaultExperiment startTime=\"0\" stopTime=\"600\" stepSize=\"0.2\"/>",
        ] {
            assert!(xml.contains(needle), "missing {needle}");
        }
        // The `fmi` crate's strict parser rejects this attribute.
        assert!(!xml.contains("canHandleMultipleSetPerTimeInstant"));
        assert!(!xml.contains("Annotations"));
    }

    #[test]
    fn xml_is_well_formed_and_lists_every_variable_in_order() {
        let xml = model_description();
        let mut reader = quick_xml::Reader::from_str(xml);
        let mut names = Vec::new();
        loop {
            match reader.read_event().expect("well-formed XML") {
                Event::Eof => break,
                Event::Start(e) | Event::Empty(e) if e.name().as_ref() == "ScalarVariable" => {
                    let name = e
                        .try_get_attribute("name")
                        .expect("attribute")
                        .expect("name");
                    names.push(name.value.to_string());
                }
                _ => {}
            }
        }
        let expected: Vec<&str> = VARIABLES.iter().map(|v| v.name).collect();
        assert_eq!(names, expected);
    }

    /// The attributes of every element named `tag` inside an element named `parent`, in
    /// document order.
    fn elements_in(xml: &str, parent: &str, tag: &str) -> Vec<HashMap<String, String>> {
        let mut reader = quick_xml::Reader::from_str(xml);
        let (mut inside, mut found) = (false, Vec::new());
        loop {
            match reader.read_event().expect("well-formed XML") {
                Event::Eof => break,
                Event::Start(e) if e.name().as_ref() == parent => inside = true,
                Event::End(e) if e.name().as_ref() == parent => inside = false,
                Event::Start(e) | Event::Empty(e) if inside && e.name().as_ref() == tag => {
                    let attribute = |a: Result<_, _>| {
                        let a: quick_xml::events::attributes::Attribute = a.expect("attribute");
                        let value = a
                            .normalized_value(quick_xml::XmlVersion::Implicit1_0)
                            .expect("value")
                            .into_owned();
                        (a.key.as_ref().to_string(), value)
                    };
                    found.push(e.attributes().map(attribute).collect());
                }
                _ => {}
            }
        }
        found
    }

    #[test]
    fn outputs_declare_no_direct_feedthrough_and_initial_unknowns_keep_theirs() {
        // Outputs change only in fmi2DoStep: a master reading ModelStructure must see no
        // algebraic loop (headingDifference -> autopilot -> ship.yawRate is none).
        let xml = model_description();
        let unknowns = elements_in(xml, "Outputs", "Unknown");
        let output_count = VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .count();
        assert_eq!(unknowns.len(), output_count);
        for unknown in &unknowns {
            assert_eq!(unknown["dependencies"], "", "{unknown:?}");
        }
        for unknown in elements_in(xml, "InitialUnknowns", "Unknown") {
            assert!(!unknown["dependencies"].is_empty(), "{unknown:?}");
        }
    }

    /// The text of the ScalarVariable element named `name`, up to the next one.
    fn scalar_variable<'a>(xml: &'a str, name: &str) -> &'a str {
        xml.split("<ScalarVariable ")
            .find(|part| part.starts_with(&format!("name=\"{name}\"")))
            .unwrap_or_else(|| panic!("no variable {name}"))
    }

    #[test]
    fn choices_are_integers_with_bounds_and_named_codes() {
        // libcosim and ecos ignore FMI 2.0 Enumeration variables: the choices are Integers.
        let xml = model_description();
        assert!(!xml.contains("<Enumeration"));
        for (name, bounds, codes) in [
            (
                "mode",
                "min=\"1\" max=\"3\"",
                ["1 = fast (", "2 = accurate (", "3 = dynamic ("].as_slice(),
            ),
            (
                "turnRateSource",
                "min=\"1\" max=\"2\"",
                &["1 = heading (", "2 = yawRate ("],
            ),
            (
                "fastHeadingDifference",
                "min=\"1\" max=\"3\"",
                &["1 = paperDegree2 (", "2 = paperDegree4 (", "3 = table ("],
            ),
        ] {
            let element = scalar_variable(xml, name);
            assert!(element.contains("<Integer "), "{name}: {element}");
            assert!(element.contains(bounds), "{name}: {element}");
            for code in codes {
                assert!(element.contains(code), "{name}: {code}");
            }
        }
    }

    #[test]
    fn range_checked_inputs_declare_their_bounds() {
        let xml = model_description();
        for (name, bounds) in [
            ("ship.speed", "min=\"0\""),
            ("cablePayedOut", "min=\"0\""),
            ("waterTemperature", "min=\"271.15\" max=\"313.15\""),
        ] {
            let element = scalar_variable(xml, name);
            assert!(element.contains(bounds), "{name}: {element}");
        }
    }
}
