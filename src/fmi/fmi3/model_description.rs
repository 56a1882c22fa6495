//! The FMI 3.0 `modelDescription.xml`'s own checks. The file is written by the generic layer
//! ([`fmi_layer::fmi3::model_description`]) from the same variable table as the FMI 2.0 one,
//! with the shape arrays (`SHAPES`), in [`crate::fmi::model_description::GENERATED`]; its
//! committed copy is `modelDescription/modelDescription-fmi3.xml`, checked beside the FMI 2.0
//! one.

#[cfg(test)]
mod tests {
    use crate::fmi::model_description::GENERATED;
    use crate::fmi::variables::{Causality, SHAPES, TIME_VALUE_REFERENCE, UNITS, VARIABLES, VarId};
    use fmi_layer::Standard;
    use fmi_layer::fmi3::model_description::{type_name, type_of, type_of_unit};
    use quick_xml::events::Event;
    use std::collections::HashMap;

    /// The generated FMI 3.0 modelDescription.xml.
    fn model_description() -> &'static str {
        GENERATED.xml(Standard::Fmi3)
    }

    /// The `instantiationToken` in it, which fmi3InstantiateCoSimulation checks.
    fn instantiation_token() -> &'static str {
        GENERATED.token(Standard::Fmi3)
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
    fn every_variable_declares_the_type_of_its_unit_and_display_unit() {
        for v in VARIABLES {
            if let Some(unit) = v.unit {
                let u = UNITS.iter().find(|u| u.name == unit).expect(unit);
                let name = type_of(u, v.display_unit);
                let declared = format!("declaredType=\"{name}\"");
                let element = model_description()
                    .split(&format!("name=\"{}\"", v.name))
                    .nth(1)
                    .expect(v.name);
                assert!(element[..element.find('>').expect("closed")].contains(&declared));
                // The type carries the variable's unit and display unit.
                let definition = format!(
                    "<Float64Type name=\"{name}\" quantity=\"{}\" unit=\"{unit}\" \
                     displayUnit=\"{}\"/>",
                    type_of_unit(unit),
                    v.display_unit.expect(v.name)
                );
                assert!(model_description().contains(&definition), "{definition}");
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
