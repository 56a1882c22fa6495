//! Hostile metamodel files: values no fit of a towed system holds, run in fast mode.

use proptest::prelude::*;
use towsim::fmi::Status;
use towsim::fmi::variables::{MODE_FAST, VarId};

use crate::support::{Probe, bounded, call_limit, cases, resources, scratch};
use crate::system_files::hostile_value;

fn shipped() -> String {
    std::fs::read_to_string(resources().join("default-metamodel.json")).unwrap()
}

/// A JSON number for `x`: JSON has no specials, so they go in as the out-of-range literal a
/// hand edit would write.
fn json_number(x: f64) -> String {
    if x.is_nan() {
        "1e999".into()
    } else if x.is_infinite() {
        if x > 0.0 {
            "1e999".into()
        } else {
            "-1e999".into()
        }
    } else {
        format!("{x:?}")
    }
}

/// Fast mode on the metamodel `text` (the default system), with a turn entry of a few steps;
/// the status of initialization and the last message.
fn fly_on(text: String, name: &str) -> (Status, String) {
    let path = scratch().join(format!("{name}.json"));
    std::fs::write(&path, text).unwrap();
    bounded(name, call_limit(), move || {
        let mut probe = Probe::new("metamodel-file");
        let status = probe.initialize(MODE_FAST, |p| {
            assert_eq!(
                p.set_string(VarId::MetamodelFile, path.to_str().unwrap()),
                Status::Ok
            );
        });
        if status <= Status::Warning {
            let mut heading = 0.0;
            for _ in 0..10 {
                heading += 0.2f64.to_radians();
                assert_eq!(probe.set_real(VarId::ShipHeading, heading), Status::Ok);
                if probe.step(0.2) > Status::Warning {
                    break;
                }
            }
        }
        (status, probe.last_message())
    })
}

/// Every metamodel value of the first campaign that ran to non-finite outputs is refused at
/// initialization naming the key, the value and the range.
#[test]
fn values_that_once_gave_non_finite_outputs_are_refused_naming_key_and_range() {
    let text = shipped();
    // The first coefficient of the degree-4 paper form, whatever the current fit's value.
    let after = text.find("\"heading_difference_degree4\"").unwrap();
    let after = after + text[after..].find("\"coefficients\"").unwrap();
    let (start, end, _) = *numbers(&text)
        .iter()
        .find(|(start, _, _)| *start > after)
        .unwrap();
    let coefficient = &text[start..end];
    let with_coefficient = |x: &str| format!("{}{x}{}", &text[..start], &text[end..]);
    let stage1 = text.find("\"stage1\": ").unwrap() + "\"stage1\": ".len();
    let stage1 = &text[stage1..stage1 + text[stage1..].find(',').unwrap()];
    let stage1 = format!("\"stage1\": {stage1},");
    for (from, to, key) in [
        (
            "\"drum_to_water_ft\": 10.0,",
            "\"drum_to_water_ft\": 1e308,",
            "drum_to_water_ft",
        ),
        (
            "\"drum_to_water_ft\": 10.0,",
            "\"drum_to_water_ft\": -1e308,",
            "drum_to_water_ft",
        ),
        (
            "\"smallest_turn_rate_deg_per_s\": 0.1,",
            "\"smallest_turn_rate_deg_per_s\": 1e308,",
            "smallest_turn_rate_deg_per_s",
        ),
        (coefficient, "1e308", "coefficients[0][0]"),
        (&stage1, "\"stage1\": 1e308,", "turn_filter.stage1"),
    ] {
        let mutated = if from == coefficient {
            with_coefficient(to)
        } else {
            text.replacen(from, to, 1)
        };
        assert_ne!(mutated, text, "{from}");
        let (status, message) = fly_on(mutated, key);
        assert_eq!(status, Status::Error, "{to}: {message}");
        assert!(
            message.contains(key) && message.contains("outside the allowed range"),
            "{to}: {message}"
        );
    }
    // Within every bound, yet no fit: DH of half a turn and more at the fitted conditions.
    let (status, message) = fly_on(with_coefficient("900000.0"), "wild");
    assert_eq!(status, Status::Error, "{message}");
    assert!(message.contains("allowed: [-180, 180] deg"), "{message}");
    // A drum-to-water length that is not the system's, though in range.
    let (status, message) = fly_on(
        text.replacen(
            "\"drum_to_water_ft\": 10.0,",
            "\"drum_to_water_ft\": 12.0,",
            1,
        ),
        "drum",
    );
    assert_eq!(status, Status::Error, "{message}");
    assert!(
        message.contains("not the system's ship.drum_to_water"),
        "{message}"
    );
}

#[test]
fn an_oversized_metamodel_file_is_refused_before_it_is_read() {
    let mut text = shipped();
    text.push_str(&" ".repeat(32 << 20));
    let (status, message) = fly_on(text, "oversized");
    assert_eq!(status, Status::Error, "{message}");
    assert!(message.contains("[0, 33554432] bytes"), "{message}");
}

/// Byte offsets and values of every number in the shipped metamodel file.
fn numbers(text: &str) -> Vec<(usize, usize, f64)> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts = (bytes[i] == b'-' || bytes[i].is_ascii_digit())
            && i > 0
            && matches!(bytes[i - 1], b' ' | b'[' | b'\n');
        if starts {
            let end = (i + 1..bytes.len())
                .find(|&j| !matches!(bytes[j], b'0'..=b'9' | b'.' | b'e' | b'E' | b'-' | b'+'))
                .unwrap_or(bytes.len());
            if let Ok(x) = text[i..end].parse::<f64>() {
                out.push((i, end, x));
            }
            i = end;
        } else {
            i += 1;
        }
    }
    out
}

fn mutated_metamodel() -> impl Strategy<Value = (String, String)> {
    let text = shipped();
    let spots = numbers(&text);
    (0..spots.len()).prop_flat_map(move |k| {
        let (start, end, original) = spots[k];
        let text = text.clone();
        hostile_value(original).prop_map(move |x| {
            let number = json_number(x);
            let changed = format!("byte {start}: {} -> {number}", &text[start..end]);
            (
                format!("{}{number}{}", &text[..start], &text[end..]),
                changed,
            )
        })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(24)))]

    /// Any one number of the shipped metamodel replaced by a hostile one: fast mode answers
    /// in bounded time, without fmi2Fatal, finite when OK.
    #[test]
    fn any_mutated_metamodel_value_is_answered_in_bounded_time(
        (text, changed) in mutated_metamodel(),
    ) {
        let (status, message) = fly_on(text, "mutated-metamodel");
        prop_assert!(status != Status::Fatal, "{changed}: {message}");
    }
}
