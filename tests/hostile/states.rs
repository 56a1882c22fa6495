//! Hostile serialized FMU states: changed bytes, and forged ones (a value changed and the
//! checksum recomputed, as someone who read the format would).

use proptest::prelude::*;
use towsim::digest::fnv1a;
use towsim::fmi::Instance;
use towsim::fmi::Status;
use towsim::fmi::variables::{
    Causality, MODE_DYNAMIC, SOURCE_YAW_RATE, VARIABLES, ValueType, VarId,
};

use crate::support::{MODES, Probe, bounded, call_limit, cases};
use crate::system_files::hostile_value;

/// The bytes of a state of `mode` after a few steps of a turn entry with the yaw-rate source.
fn saved_state(mode: i32) -> Vec<u8> {
    let mut probe = Probe::new("saved");
    let status = probe.initialize(mode, |p| {
        assert_eq!(
            p.set_integer(VarId::TurnRateSource, SOURCE_YAW_RATE),
            Status::Ok
        );
    });
    assert_eq!(status, Status::Ok, "{}", probe.last_message());
    assert_eq!(
        probe.set_real(VarId::ShipYawRate, 0.5f64.to_radians()),
        Status::Ok
    );
    for _ in 0..3 {
        assert_eq!(probe.step(0.2), Status::Ok, "{}", probe.last_message());
    }
    Instance::serialize_state(&probe.instance.get_state())
}

fn saved_states() -> &'static [Vec<u8>; 3] {
    static STATES: std::sync::OnceLock<[Vec<u8>; 3]> = std::sync::OnceLock::new();
    STATES.get_or_init(|| MODES.map(saved_state))
}

/// `bytes` with its checksum recomputed.
fn resealed(mut bytes: Vec<u8>) -> Vec<u8> {
    let n = bytes.len() - 8;
    let checksum = fnv1a(&bytes[..n]);
    bytes[n..].copy_from_slice(&checksum.to_le_bytes());
    bytes
}

/// `bytes` with the value of variable `id` replaced by `value` (its little-endian bytes) and
/// the checksum recomputed: the values of every variable but the outputs follow, in table
/// order, the 20-byte header and the layer's part (the machine state, the guid with its
/// length, the start time, the time and the outputs-current flag).
fn with_value(bytes: &[u8], id: VarId, value: &[u8]) -> Vec<u8> {
    let length = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().unwrap()) as usize;
    let mut at = 20 + 1;
    at += 4 + length(at) + 8 + 8 + 1;
    for variable in VARIABLES
        .iter()
        .filter(|v| v.causality != Causality::Output)
    {
        let size = match variable.value_type {
            ValueType::Real => 8,
            ValueType::Integer => 4,
            ValueType::Boolean => 1,
            ValueType::String => 4 + length(at),
        };
        if variable.id == id {
            assert_eq!(size, value.len(), "{id:?}");
            let mut forged = bytes.to_vec();
            forged[at..at + size].copy_from_slice(value);
            return resealed(forged);
        }
        at += size;
    }
    unreachable!("{id:?} is a parameter or input of the table")
}

/// What a restored state does: refused at fmi2DeSerializeFMUstate or fmi2SetFMUstate with a
/// message, or run for a few steps within the rules.
fn restore_and_run(bytes: Vec<u8>, what: String) -> Result<(), String> {
    bounded(&what.clone(), call_limit(), move || {
        let mut probe = Probe::new("restored");
        assert_eq!(
            probe.initialize(towsim::fmi::variables::MODE_FAST, |_| {}),
            Status::Ok
        );
        let state = match probe.instance.deserialize_state(&bytes) {
            Ok(state) => state,
            Err(message) => return Err(message),
        };
        let status = probe.instance.set_state(&state);
        probe.check_answer("fmi2SetFMUstate", status);
        if status >= Status::Error {
            return Err(probe.last_message());
        }
        if probe.instance.machine() == towsim::fmi::state_machine::MachineState::StepComplete {
            for _ in 0..3 {
                if probe.step(0.2) > Status::Warning {
                    break;
                }
            }
        }
        Ok(())
    })
}

#[test]
fn a_changed_last_byte_of_a_dynamic_state_is_refused_and_never_run() {
    // Once accepted: the internal step became 2.9e-297 s and the next step never returned.
    // The internal step is the engine's last f64, before the checksum and the winch's part (in
    // length mode its cable, speed and trim f64, no feed-forward, warm start or condition, two
    // flags).
    let mut bytes = saved_states()[2].clone();
    let winch = 3 * 8 + 5;
    let last = bytes.len() - 8 - winch - 1;
    bytes[last] ^= 0x01;
    let message = restore_and_run(bytes.clone(), "last byte".into()).unwrap_err();
    assert!(message.contains("checksum"), "{message}");
    // Forged, with the checksum recomputed: the step is not this system's.
    let message = restore_and_run(resealed(bytes), "forged step".into()).unwrap_err();
    assert!(message.contains("internal step"), "{message}");
}

#[test]
fn a_forged_state_with_a_value_set_real_would_refuse_is_refused() {
    // Once stepped to NaN outputs with status OK: a NaN staticOffset inside a state.
    let bytes = &saved_states()[0];
    let forged = with_value(bytes, VarId::StaticOffset, &f64::NAN.to_le_bytes());
    let message = restore_and_run(forged, "NaN offset".into()).unwrap_err();
    assert!(message.contains("staticOffset = NaN"), "{message}");
    let forged = with_value(bytes, VarId::ShipSpeed, &(-3.0f64).to_le_bytes());
    let message = restore_and_run(forged, "negative speed".into()).unwrap_err();
    assert!(message.contains("ship.speed = -3"), "{message}");
    let forged = with_value(bytes, VarId::Mode, &(MODE_DYNAMIC + 5).to_le_bytes());
    let message = restore_and_run(forged, "mode".into()).unwrap_err();
    assert!(message.contains("mode = 8"), "{message}");
}

fn forged(mode: usize) -> impl Strategy<Value = (Vec<u8>, String)> {
    let bytes = saved_states()[mode].clone();
    // Offsets of the body (after the 20-byte header, before the checksum).
    let body = 20..bytes.len() - 8;
    prop_oneof![
        // One byte flipped: the checksum must catch it.
        (body.clone(), 1u8..=255).prop_map({
            let bytes = bytes.clone();
            move |(at, flip)| {
                let mut b = bytes.clone();
                b[at] ^= flip;
                (b, format!("byte {at} ^ {flip:#04x}"))
            }
        }),
        // Eight bytes read as an f64 replaced by a hostile value, resealed.
        (body.start..body.end - 8, any::<u64>())
            .prop_flat_map({
                let bytes = bytes.clone();
                move |(at, _)| {
                    let old = f64::from_le_bytes(bytes[at..at + 8].try_into().unwrap());
                    let original = if old.is_finite() { old } else { 1.0 };
                    (Just(at), hostile_value(original))
                }
            })
            .prop_map(move |(at, x)| {
                let mut b = bytes.clone();
                b[at..at + 8].copy_from_slice(&x.to_le_bytes());
                (resealed(b), format!("f64 at byte {at} = {x:e}, resealed"))
            }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(48)))]

    /// Mutated and forged states of every mode: refused with a message, or run within the
    /// rules (bounded, no fmi2Fatal, finite when OK); a flipped byte is always refused.
    #[test]
    fn any_mutated_state_is_refused_or_runs_within_the_rules(
        (mode, (bytes, what)) in (0usize..3).prop_flat_map(|m| (Just(m), forged(m))),
    ) {
        let flipped = what.starts_with("byte");
        let result = restore_and_run(bytes, format!("mode {mode}: {what}"));
        if flipped {
            prop_assert!(
                matches!(&result, Err(m) if m.contains("checksum")),
                "mode {mode}: {what}: {result:?}"
            );
        }
    }
}
