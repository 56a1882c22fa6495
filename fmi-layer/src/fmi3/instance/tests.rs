//! The instance every model gets, through FMI 3.0's face, on the layer's test tank.

use super::*;
use crate::fmu::Fmu;
use crate::logger::LogSink;
use crate::test_model::{PROFILE, Tank, TankId};
use std::sync::{Arc, Mutex};

fn vr(id: TankId) -> u32 {
    id.variable().value_reference
}

/// An FMI 3.0 instance whose log messages are collected.
fn instance() -> (Instance<Tank>, Arc<Mutex<Vec<String>>>) {
    let messages = Arc::new(Mutex::new(Vec::new()));
    let sink = messages.clone();
    let logger: LogSink =
        Box::new(move |_, _, message: &str| sink.lock().expect("log").push(message.to_string()));
    (
        Instance::new(Standard::Fmi3, None, Some(logger), false),
        messages,
    )
}

fn log(messages: &Arc<Mutex<Vec<String>>>) -> String {
    messages.lock().expect("log").join("\n")
}

#[test]
fn a_value_count_that_does_not_match_the_references_is_refused_with_both_counts() {
    let (mut fmu, messages) = instance();
    Fmi3Model::enter_initialization_mode(&mut fmu, 0.0, None);
    let mut values = [0.0; 2];
    assert_eq!(
        fmu.get_float64(&[vr(TankId::Level)], &mut values),
        Status::Error
    );
    assert!(log(&messages).contains("nValues = 2"), "{}", log(&messages));
}

#[test]
fn time_reads_as_a_float64_and_cannot_be_set() {
    let (mut fmu, messages) = instance();
    Fmi3Model::enter_initialization_mode(&mut fmu, 12.5, None);
    let mut time = [f64::NAN];
    assert_eq!(
        fmu.get_float64(&[TIME_VALUE_REFERENCE], &mut time),
        Status::Ok
    );
    assert_eq!(time[0], 12.5);
    assert_eq!(
        fmu.set_float64(&[TIME_VALUE_REFERENCE], &[1.0]),
        Status::Error
    );
    assert!(log(&messages).contains("independent variable"));
}

#[test]
fn a_type_mismatch_names_the_fmi3_types() {
    let (mut fmu, messages) = instance();
    assert_eq!(fmu.set_int32(&[vr(TankId::Gain)], &[1]), Status::Error);
    assert!(
        log(&messages).contains("gain of type Float64, not Int32"),
        "{}",
        log(&messages)
    );
    assert_eq!(
        fmu.set_int32(&[PROFILE[0].shape_value_reference], &[1]),
        Status::Error
    );
    assert!(log(&messages).contains("profile of type Float64, not Int32"));
}

#[test]
fn configuration_mode_takes_only_structural_parameters() {
    let (mut fmu, messages) = instance();
    fmu.enter_configuration_mode();
    assert_eq!(fmu.fmi3_state(), Fmi3State::ConfigurationMode);
    assert_eq!(fmu.set_int32(&[vr(TankId::Scheme)], &[2]), Status::Error);
    assert!(log(&messages).contains("scheme cannot be set in Configuration Mode"));
    let mut level = [0.0];
    assert_eq!(
        fmu.get_float64(&[vr(TankId::Level)], &mut level),
        Status::Error
    );
    fmu.exit_configuration_mode();
    assert_eq!(fmu.fmi3_state(), Fmi3State::Instantiated);
    assert_eq!(fmu.set_int32(&[vr(TankId::Scheme)], &[2]), Status::Ok);
}

#[test]
fn structural_parameters_are_set_before_initialization_within_their_range() {
    let (mut fmu, messages) = instance();
    let points = PROFILE[0].points_value_reference;
    let mut n = [0];
    fmu.enter_configuration_mode();
    assert_eq!(fmu.get_uint64(&[points], &mut n), Status::Ok);
    assert_eq!(n[0], PROFILE[0].points_start);
    assert_eq!(fmu.set_uint64(&[points], &[5]), Status::Ok);
    assert_eq!(fmu.set_uint64(&[points], &[1]), Status::Error);
    assert!(log(&messages).contains("profile.points = 1 is outside the allowed range [2, 50]"));
    assert_eq!(fmu.points(0), 5);
    fmu.exit_configuration_mode();
    Fmi3Model::enter_initialization_mode(&mut fmu, 0.0, None);
    assert_eq!(fmu.set_uint64(&[points], &[4]), Status::Error);
    assert!(log(&messages).contains("fixed structural parameter"));
    fmu.reset();
    assert_eq!(fmu.points(0), PROFILE[0].points_start);
}

#[test]
fn an_array_counts_its_points_times_its_columns_beside_the_scalars() {
    let (mut fmu, messages) = instance();
    assert_eq!(fmu.set_float64(&[vr(TankId::Inflow)], &[2.0]), Status::Ok);
    Fmi3Model::enter_initialization_mode(&mut fmu, 0.0, None);
    fmu.exit_initialization_mode();
    assert_eq!(fmu.do_step(0.0, 0.5), Status::Ok);
    let references = [
        vr(TankId::Level),
        PROFILE[0].shape_value_reference,
        TIME_VALUE_REFERENCE,
    ];
    let mut values = [f64::NAN; 1 + 6 + 1];
    assert_eq!(fmu.get_float64(&references, &mut values), Status::Ok);
    assert_eq!(values, [1.0, 0.0, 1.0, 1.0, 1.0, 2.0, 1.0, 0.5]);
    assert_eq!(
        fmu.get_float64(&references, &mut values[..7]),
        Status::Error
    );
    assert!(log(&messages).contains("nValues = 7") && log(&messages).contains("which have 8"));
    assert_eq!(
        fmu.set_float64(&[PROFILE[0].shape_value_reference], &[0.0]),
        Status::Error
    );
    assert!(log(&messages).contains("profile cannot be set: it is an output"));
}

#[test]
fn messages_name_the_fmi3_functions_of_the_call() {
    let (mut fmu, messages) = instance();
    let last = || messages.lock().unwrap().last().cloned().unwrap_or_default();
    assert_eq!(
        fmu.set_debug_logging(true, &["logNothing"]),
        Status::Warning
    );
    assert!(last().starts_with("fmi3SetDebugLogging:"), "{}", last());
    assert_eq!(
        Fmi3Model::enter_initialization_mode(&mut fmu, 5.0, Some(1.0)),
        Status::Error
    );
    assert!(
        last().starts_with("fmi3EnterInitializationMode:"),
        "{}",
        last()
    );
    let (mut fmu, messages) = instance();
    let last = || messages.lock().unwrap().last().cloned().unwrap_or_default();
    Fmi3Model::enter_initialization_mode(&mut fmu, 0.0, None);
    fmu.exit_initialization_mode();
    assert_eq!(fmu.do_step(1.0, 0.2), Status::Error);
    assert!(last().starts_with("fmi3DoStep:"), "{}", last());
}

#[test]
fn types_without_variables_accept_no_references_and_name_a_given_one() {
    let (fmu, messages) = instance();
    assert_eq!(
        fmu.no_variables_of_type("fmi3GetFloat32", "Float32", &[]),
        Status::Ok
    );
    let r = [vr(TankId::Level)];
    assert_eq!(
        fmu.no_variables_of_type("fmi3GetFloat32", "Float32", &r),
        Status::Error
    );
    assert!(log(&messages).contains("level of type Float64, not Float32"));
    let r = [PROFILE[0].points_value_reference];
    assert_eq!(
        fmu.no_variables_of_type("fmi3GetInt8", "Int8", &r),
        Status::Error
    );
    assert!(log(&messages).contains("profile.points of type UInt64, not Int8"));
}
