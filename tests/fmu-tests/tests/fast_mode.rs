//! Fast mode through the packaged FMU (docs/interface.md Sec. 2.1: `mode` starts at fast; the
//! shipped metamodel is read from the FMU's resources): a filtered turn agrees with accurate mode
//! within the accuracy the shipped metamodel records, and FMU states restore bit-identically.
//!
//! Run `cargo xtask fmu` first (`cargo xtask test` does).

use fmi::traits::FmiStatus;
use fmu_tests::{
    Fmu, MODE_ACCURATE, Maneuver, Outputs, STEP, Slave, TRIAL_CABLE_PAYED_OUT, TRIAL_SPEED,
    TURN_RATE_FROM_HEADING, rad,
};
use towsim::metamodel::Metamodel;

/// Value of `mode` for the QUICKTOW metamodel (docs/interface.md Sec. 2.2).
const MODE_FAST: i32 = 1;

fn shipped_metamodel() -> Metamodel {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fmu-build/resources/default-metamodel.json");
    Metamodel::from_json(&std::fs::read_to_string(&path).unwrap(), "shipped").unwrap()
}

fn recorded_max(metamodel: &Metamodel, prefix: &str) -> f64 {
    let a = metamodel
        .accuracy
        .iter()
        .find(|a| a.model.starts_with(prefix))
        .unwrap_or_else(|| panic!("{prefix}"));
    a.fit_grid.max.max(a.validation.max)
}

/// Starts a run in `mode` (the start value when `None`) at the trial point, headings in,
/// filter on.
fn start(slave: &mut Slave, mode: Option<i32>) {
    if let Some(mode) = mode {
        slave.set_integer("mode", mode).expect("set mode");
    }
    slave
        .set_integer("turnRateSource", TURN_RATE_FROM_HEADING)
        .expect("set turnRateSource");
    slave
        .set_real("ship.speed", TRIAL_SPEED)
        .expect("set ship.speed");
    slave
        .set_real("cablePayedOut", TRIAL_CABLE_PAYED_OUT)
        .expect("set cablePayedOut");
    slave.initialize();
}

fn fly(slave: &mut Slave, maneuver: &Maneuver, steps: usize) -> Vec<Outputs> {
    (0..steps).map(|_| slave.step_through(maneuver)).collect()
}

fn turn(rate_deg: f64) -> Maneuver {
    Maneuver {
        legs: vec![(10.0, 0.0), (400.0, rad(rate_deg))],
        initial_heading: 0.0,
    }
}

#[test]
fn settled_turn_in_fast_mode_agrees_with_accurate_mode_within_the_recorded_accuracy() {
    let fmu = Fmu::load_packaged();
    let metamodel = shipped_metamodel();
    let maneuver = turn(0.7);
    // No mode set: the start value is fast.
    let mut fast = fmu.instantiate("fast-turn");
    start(&mut fast, None);
    let mut accurate = fmu.instantiate("accurate-turn");
    start(&mut accurate, Some(MODE_ACCURATE));
    let steps = (180.0 / STEP) as usize;
    let (f, a) = (
        fly(&mut fast, &maneuver, steps),
        fly(&mut accurate, &maneuver, steps),
    );
    let dh = rad(recorded_max(
        &metamodel,
        "heading_difference_deg (paper form, degree 4)",
    ));
    let depth = recorded_max(&metamodel, "body_depth_m");
    let tension = recorded_max(&metamodel, "towpoint_tension_n");
    for (f, a) in f.iter().zip(&a).skip((150.0 / STEP) as usize) {
        assert_eq!(f.turn_rate, a.turn_rate);
        assert!(
            (f.heading_difference - a.heading_difference).abs() <= dh,
            "{f:?} {a:?}"
        );
        assert!((f.body_depth - a.body_depth).abs() <= depth * (1.0 + 1e-9));
        assert!((f.towpoint_tension - a.towpoint_tension).abs() <= tension * (1.0 + 1e-9));
        assert_eq!(f.status, 0);
    }
}

#[test]
fn fast_mode_state_serialized_continues_bit_identically_in_another_instance() {
    let fmu = Fmu::load_packaged();
    let maneuver = turn(0.9);
    let bits = |o: &[Outputs]| -> Vec<[u64; 12]> {
        o.iter().map(|o| o.reals().map(f64::to_bits)).collect()
    };
    let mut original = fmu.instantiate("fast-serialize-from");
    start(&mut original, Some(MODE_FAST));
    fly(&mut original, &maneuver, 100);
    let saved_at = original.time();
    let state = original.instance.get_fmu_state().expect("fmi2GetFMUstate");
    let bytes = original
        .instance
        .serialize_fmu_state(&state)
        .expect("fmi2SerializeFMUstate");
    let expected = bits(&fly(&mut original, &maneuver, 100));
    original
        .instance
        .set_fmu_state(&state)
        .ok()
        .expect("fmi2SetFMUstate");
    original.rewind(saved_at);
    assert_eq!(bits(&fly(&mut original, &maneuver, 100)), expected);

    let mut restored = fmu.instantiate("fast-serialize-into");
    start(&mut restored, Some(MODE_FAST));
    restored.restore_serialized(&bytes, saved_at);
    assert_eq!(bits(&fly(&mut restored, &maneuver, 100)), expected);
}
