//! FMU state: get/set, serialize/deserialize and reset (docs/interface.md Sec. 5.6: "restoring
//! a state and stepping again gives bit-identical outputs"; "fmi2Reset returns to the
//! just-instantiated state with the start values").
//!
//! Run `cargo xtask fmu` first (`cargo xtask test` does).

use fmi::traits::FmiStatus;
use fmu_tests::{Fmu, Maneuver, STEP, Slave, TURN_RATE_FROM_HEADING, rad};

/// Steps `slave` `steps` times feeding the maneuver's heading at each step's start; returns
/// the bit patterns of every real output and the status after each step.
fn fly(slave: &mut Slave, maneuver: &Maneuver, steps: usize) -> Vec<([u64; 12], i32)> {
    (0..steps)
        .map(|_| {
            let outputs = slave.step_through(maneuver);
            (outputs.reals().map(f64::to_bits), outputs.status)
        })
        .collect()
}

/// 20 s straight, then a starboard turn at 1 deg/s: a state saved 10 s into the turn holds a
/// filter on the move, a heading history and a warm start, all of which shape what follows.
fn turn() -> Maneuver {
    Maneuver {
        legs: vec![(20.0, 0.0), (200.0, rad(1.0))],
        initial_heading: 0.0,
    }
}

const SAVE_AFTER_STEPS: usize = 150;
const CONTINUE_STEPS: usize = 100;

#[test]
fn restored_state_continues_bit_identically() {
    let fmu = Fmu::load_packaged();
    let maneuver = turn();
    let mut slave = fmu.instantiate("get-set-state");
    slave.start_accurate_trial(TURN_RATE_FROM_HEADING, true);
    fly(&mut slave, &maneuver, SAVE_AFTER_STEPS);
    let saved_at = slave.time();
    let state = slave.instance.get_fmu_state().expect("fmi2GetFMUstate");
    let first = fly(&mut slave, &maneuver, CONTINUE_STEPS);
    slave
        .instance
        .set_fmu_state(&state)
        .ok()
        .expect("fmi2SetFMUstate");
    slave.rewind(saved_at);
    let again = fly(&mut slave, &maneuver, CONTINUE_STEPS);
    assert_eq!(first, again);
}

#[test]
fn deserialized_state_continues_bit_identically_in_another_instance() {
    let fmu = Fmu::load_packaged();
    let maneuver = turn();
    let mut original = fmu.instantiate("serialize-from");
    original.start_accurate_trial(TURN_RATE_FROM_HEADING, true);
    fly(&mut original, &maneuver, SAVE_AFTER_STEPS);
    let saved_at = original.time();
    let state = original.instance.get_fmu_state().expect("fmi2GetFMUstate");
    let bytes = original
        .instance
        .serialize_fmu_state(&state)
        .expect("fmi2SerializeFMUstate");
    assert!(!bytes.is_empty());
    let expected = fly(&mut original, &maneuver, CONTINUE_STEPS);

    // A different instance, initialized straight at other inputs: everything that matters
    // must come from the serialized state.
    let mut restored = fmu.instantiate("serialize-into");
    restored.start_accurate_trial(TURN_RATE_FROM_HEADING, true);
    restored
        .set_real("ship.heading", rad(123.0))
        .expect("set ship.heading");
    restored.step(STEP);
    restored.restore_serialized(&bytes, saved_at);
    assert_eq!(fly(&mut restored, &maneuver, CONTINUE_STEPS), expected);
}

/// `mode = dynamic` in the modelDescription's `TowMode` enumeration.
const MODE_DYNAMIC: i32 = 3;

/// Initializes `slave` in dynamic mode at the trial operating point (15 kn, 520 ft), turn rate
/// from the heading.
fn start_dynamic_trial(slave: &mut Slave) {
    slave.set_integer("mode", MODE_DYNAMIC).expect("set mode");
    slave
        .set_integer("turnRateSource", TURN_RATE_FROM_HEADING)
        .expect("set turnRateSource");
    slave.initialize();
}

#[test]
fn dynamic_mode_state_deserialized_into_another_instance_continues_bit_identically() {
    let fmu = Fmu::load_packaged();
    let maneuver = turn();
    let mut original = fmu.instantiate("dynamic-serialize-from");
    start_dynamic_trial(&mut original);
    // 20 s straight and 10 s into the turn: the lines are on the move.
    fly(&mut original, &maneuver, SAVE_AFTER_STEPS);
    let saved_at = original.time();
    let state = original.instance.get_fmu_state().expect("fmi2GetFMUstate");
    let bytes = original
        .instance
        .serialize_fmu_state(&state)
        .expect("fmi2SerializeFMUstate");
    let expected = fly(&mut original, &maneuver, CONTINUE_STEPS);
    assert!(expected.iter().all(|(_, status)| *status == 0));

    // Rewound in the same instance.
    original
        .instance
        .set_fmu_state(&state)
        .ok()
        .expect("fmi2SetFMUstate");
    original.rewind(saved_at);
    assert_eq!(fly(&mut original, &maneuver, CONTINUE_STEPS), expected);

    // Another instance, started elsewhere: the model comes from the bytes.
    let mut restored = fmu.instantiate("dynamic-serialize-into");
    start_dynamic_trial(&mut restored);
    restored
        .set_real("ship.heading", rad(123.0))
        .expect("set ship.heading");
    restored.restore_serialized(&bytes, saved_at);
    assert_eq!(fly(&mut restored, &maneuver, CONTINUE_STEPS), expected);
}

/// Parameters and inputs whose start values fmi2Reset must restore (docs/interface.md Secs. 2.1,
/// 2.3).
const START_VALUE_NAMES: [&str; 5] = [
    "ship.speed",
    "cablePayedOut",
    "staticOffset",
    "ship.heading",
    "ship.yawRate",
];

fn start_values(slave: &mut Slave) -> [u64; 5] {
    START_VALUE_NAMES.map(|name| slave.real(name).to_bits())
}

#[test]
fn reset_returns_to_the_start_values() {
    let fmu = Fmu::load_packaged();
    let maneuver = turn();
    let mut fresh = fmu.instantiate("fresh");
    fresh.enter_initialization();
    let fresh_start_values = start_values(&mut fresh);
    let mut fresh = fmu.instantiate("fresh-run");
    fresh.start_accurate_trial(TURN_RATE_FROM_HEADING, true);
    let expected = fly(&mut fresh, &maneuver, SAVE_AFTER_STEPS);

    let mut reused = fmu.instantiate("reset");
    reused
        .set_real("staticOffset", 0.0)
        .expect("set staticOffset");
    reused
        .set_real("ship.yawRate", 0.01)
        .expect("set ship.yawRate");
    reused.start_accurate_trial(TURN_RATE_FROM_HEADING, false);
    reused.set_real("ship.speed", 5.0).expect("set ship.speed");
    reused
        .set_real("cablePayedOut", 100.0)
        .expect("set cablePayedOut");
    fly(&mut reused, &maneuver, 50);
    fmi::traits::FmiInstance::reset(&mut reused.instance).expect("fmi2Reset");
    reused.enter_initialization();
    assert_eq!(
        start_values(&mut reused),
        fresh_start_values,
        "{START_VALUE_NAMES:?} after fmi2Reset"
    );
    // docs/interface.md Sec. 2.3: ship.speed starts at 15 kn, cablePayedOut at 520 ft.
    assert_eq!(reused.real("ship.speed"), 15.0 * towsim::units::KNOT);
    assert_eq!(reused.real("cablePayedOut"), 520.0 * towsim::units::FOOT);

    // And a run after the reset is bit-identical to one in a fresh instance.
    let mut reused = fmu.instantiate("reset-run");
    reused.set_real("ship.speed", 5.0).expect("set ship.speed");
    reused.start_accurate_trial(TURN_RATE_FROM_HEADING, false);
    fly(&mut reused, &maneuver, 50);
    fmi::traits::FmiInstance::reset(&mut reused.instance).expect("fmi2Reset");
    reused.start_accurate_trial(TURN_RATE_FROM_HEADING, true);
    reused.rewind(0.0);
    assert_eq!(fly(&mut reused, &maneuver, SAVE_AFTER_STEPS), expected);
}
