//! The instance every model gets, through FMI 2.0's face, on the layer's test tank.

use super::*;
use crate::fmi2::Fmi2Model;
use crate::fmi2::state_machine::Call;
use crate::fmu::CallingSequence;
use crate::state_format::{CHECKSUM_LEN, HEADER_LEN};
use crate::test_model::{MOST_INFLOW, Tank, TankId};
use std::sync::{Arc, Mutex};

type Messages = Arc<Mutex<Vec<(Status, String, String)>>>;

fn instance() -> (Instance<Tank>, Messages) {
    let messages: Messages = Arc::default();
    let sink = messages.clone();
    let logger: LogSink = Box::new(move |status, category, message| {
        sink.lock()
            .unwrap()
            .push((status, category.to_string(), message.to_string()));
    });
    (
        Instance::new(Standard::Fmi2, None, Some(logger), true),
        messages,
    )
}

fn vr(id: TankId) -> u32 {
    id.variable().value_reference
}

fn last_message(messages: &Messages) -> String {
    let messages = messages.lock().unwrap();
    messages.last().map(|m| m.2.clone()).unwrap_or_default()
}

/// An instance initialized with `inflow`, stepped `steps` times by 0.5 s.
fn stepped(inflow: f64, steps: usize) -> (Instance<Tank>, Messages) {
    let (mut inst, messages) = instance();
    assert_eq!(inst.set_real(vr(TankId::Inflow), inflow), Status::Ok);
    assert_eq!(inst.setup_experiment(1.0, None), Status::Ok);
    inst.enter_initialization_mode();
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    for _ in 0..steps {
        assert_eq!(inst.do_step(inst.time(), 0.5), Status::Ok);
    }
    (inst, messages)
}

#[test]
fn start_values_come_from_the_declarations() {
    let (mut inst, _) = instance();
    assert_eq!(inst.get_real(vr(TankId::Gain)), Ok(1.0));
    assert_eq!(inst.get_integer(vr(TankId::Scheme)), Ok(1));
    assert_eq!(inst.get_boolean(vr(TankId::Leaky)), Ok(false));
    assert_eq!(inst.get_string(vr(TankId::Label)), Ok(String::new()));
}

#[test]
fn a_value_outside_its_declared_range_or_choices_is_refused_naming_both_and_not_taken() {
    let (mut inst, messages) = instance();
    assert_eq!(inst.set_real(vr(TankId::Gain), 11.0), Status::Error);
    let message = last_message(&messages);
    assert!(
        message.contains("gain = 11 is outside the allowed range [0, 10]"),
        "{message}"
    );
    for bad in [f64::NAN, f64::NEG_INFINITY] {
        assert_eq!(inst.set_real(vr(TankId::Inflow), bad), Status::Error);
    }
    let message = last_message(&messages);
    assert!(
        message.contains("inflow = -inf m/s") && message.contains("(-inf, inf) m/s"),
        "{message}"
    );
    assert_eq!(inst.set_integer(vr(TankId::Scheme), 3), Status::Error);
    assert!(last_message(&messages).contains("scheme = 3"));
    assert_eq!(inst.model().gain, 1.0);
    assert_eq!(inst.model().inflow, 0.0);
    assert_eq!(inst.model().scheme, 1);
}

#[test]
fn the_models_own_check_comes_first_and_its_events_are_logged() {
    let (mut inst, messages) = instance();
    assert_eq!(
        inst.set_real(vr(TankId::Inflow), 2.0 * MOST_INFLOW),
        Status::Error
    );
    assert!(last_message(&messages).contains("pump"));
    assert_eq!(inst.set_string(vr(TankId::Label), "north"), Status::Ok);
    assert_eq!(last_message(&messages), "label checked");
}

#[test]
fn unknown_references_wrong_types_and_outputs_are_refused_with_messages() {
    let (mut inst, messages) = instance();
    assert_eq!(inst.set_real(9999, 1.0), Status::Error);
    assert!(last_message(&messages).contains("9999"));
    assert_eq!(inst.set_real(vr(TankId::Scheme), 1.0), Status::Error);
    assert!(last_message(&messages).contains("scheme"));
    assert_eq!(inst.set_real(vr(TankId::Level), 1.0), Status::Error);
    assert_eq!(inst.get_integer(vr(TankId::Gain)), Err(Status::Error));
}

#[test]
fn a_fixed_parameter_is_refused_after_initialization_a_tunable_one_is_not() {
    let (mut inst, messages) = stepped(1.0, 1);
    assert_eq!(inst.set_real(vr(TankId::Gain), 2.0), Status::Error);
    assert!(last_message(&messages).contains("fixed parameter"));
    assert_eq!(inst.set_boolean(vr(TankId::Leaky), true), Status::Ok);
}

#[test]
fn outputs_read_in_initialization_mode_are_initialized_first() {
    let (mut inst, messages) = instance();
    inst.enter_initialization_mode();
    assert_eq!(inst.get_real(vr(TankId::Level)), Ok(0.0));
    assert_eq!(last_message(&messages), "tank started");
}

#[test]
fn steps_advance_the_time_and_a_failed_step_logs_its_events_and_error() {
    let (mut inst, messages) = stepped(2.0, 4);
    assert_eq!(inst.time(), 3.0);
    assert_eq!(inst.get_real(vr(TankId::Level)), Ok(4.0));
    assert_eq!(inst.do_step(3.0, 1e3), Status::Error);
    let all = messages.lock().unwrap().clone();
    let n = all.len();
    assert_eq!(all[n - 2].2, "nearly full");
    assert!(all[n - 1].2.contains("overflows"), "{all:?}");
    assert_eq!(inst.time(), 3.0);
    assert_eq!(inst.do_step(2.0, 0.5), Status::Error);
    assert!(last_message(&messages).contains("does not continue"));
}

#[test]
fn reset_returns_to_the_start_values() {
    let (mut inst, _) = stepped(2.0, 2);
    assert_eq!(inst.reset(), Status::Ok);
    let (fresh, _) = instance();
    assert_eq!(inst.model(), fresh.model());
    assert_eq!(inst.machine(), MachineState::Instantiated);
    assert_eq!(inst.time(), 0.0);
}

#[test]
fn fatal_sticks_until_the_instance_is_freed() {
    let (mut inst, _) = instance();
    let check = |inst: &Instance<Tank>, call| CallingSequence::<Call>::check_call(inst, call, "f");
    CallingSequence::<Call>::after_call(&mut inst, Status::Fatal);
    for call in [Call::Reset, Call::DoStep, Call::SetReal, Call::GetFmuState] {
        assert_eq!(check(&inst, call), Err(Status::Fatal), "{call:?}");
        CallingSequence::<Call>::after_call(&mut inst, Status::Error);
        assert_eq!(inst.machine(), MachineState::Fatal);
    }
    assert_eq!(check(&inst, Call::FreeInstance), Ok(()));
}

#[test]
fn a_state_round_trips_and_continues_bit_identically() {
    let (mut inst, _) = stepped(1.5, 3);
    let bytes = Instance::serialize_state(&inst.get_state());
    assert_eq!(inst.do_step(inst.time(), 0.5), Status::Ok);
    let expected = inst.get_real(vr(TankId::Level));
    let (mut other, _) = instance();
    let state = other.deserialize_state(&bytes).expect("round trip");
    assert_eq!(Instance::serialize_state(&state), bytes);
    assert_eq!(other.set_state(&state), Status::Ok);
    assert_eq!(other.do_step(other.time(), 0.5), Status::Ok);
    assert_eq!(other.get_real(vr(TankId::Level)), expected);
}

/// `bytes` with the checksum recomputed, as a forger would.
fn resealed(mut bytes: Vec<u8>) -> Vec<u8> {
    let n = bytes.len() - CHECKSUM_LEN;
    let checksum = crate::digest::fnv1a(&bytes[..n]);
    bytes[n..].copy_from_slice(&checksum.to_le_bytes());
    bytes
}

#[test]
fn a_changed_byte_is_refused_by_the_checksum() {
    let (inst, _) = stepped(1.0, 1);
    let bytes = Instance::serialize_state(&inst.get_state());
    let (mut other, _) = instance();
    for at in HEADER_LEN..bytes.len() {
        let mut bad = bytes.clone();
        bad[at] ^= 0x10;
        let message = other.deserialize_state(&bad).err().expect("refused");
        assert!(message.contains("checksum"), "byte {at}: {message}");
    }
}

#[test]
fn a_forged_state_is_refused_naming_what_is_wrong() {
    let (inst, _) = stepped(1.0, 1);
    let bytes = Instance::serialize_state(&inst.get_state());
    let (mut other, _) = instance();
    let mut refused = |bytes: Vec<u8>| other.deserialize_state(&resealed(bytes)).err().unwrap();
    // The layer's part: the machine state, the guid (4 + 8 bytes), the times, the flag.
    let mut fatal = bytes.clone();
    fatal[HEADER_LEN] = MachineState::Fatal.code();
    assert!(refused(fatal).contains("machine state code"));
    let mut other_guid = bytes.clone();
    other_guid[HEADER_LEN + 7] = b'x';
    let message = refused(other_guid);
    assert!(
        message.contains("{txnk-2}") && message.contains("{tank-2}"),
        "{message}"
    );
    // The values: gain (after the times and the flag) beyond its range; the model's part.
    let values = HEADER_LEN + 1 + 4 + 8 + 8 + 8 + 1;
    let mut gain = bytes.clone();
    gain[values..values + 8].copy_from_slice(&20.0f64.to_le_bytes());
    assert!(refused(gain).contains("gain = 20"));
    let level = bytes.len() - CHECKSUM_LEN - 8;
    let mut nan = bytes.clone();
    nan[level..level + 8].copy_from_slice(&f64::NAN.to_le_bytes());
    assert!(refused(nan).contains("level"));
}
