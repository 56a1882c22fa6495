//! The ship FMU's state (fmi2GetFMUstate) and its serialized form, in the generic layer's
//! frame ([`fmi_layer::state_format`], magic "SHIPMNFS"):
//!
//! ```text
//! body: machine state u8 | start time f64 | time f64
//!       value count u32, then each variable's value f64 (table order; outputs 0)
//!       motion: u, v, r, heading, north, east, rudder (f64 each)
//! ```
//!
//! Little-endian, f64s by their bits, so a restored state steps bit-identically.

use super::instance::start_values;
use super::variables::VARIABLES;
use crate::manoeuvring::State;
use fmi_layer::fmi2::state_machine::MachineState;
use fmi_layer::state_format::Format;

/// The format of the ship's states.
const FORMAT: Format = Format {
    magic: b"SHIPMNFS",
    version: 1,
    product: "ShipManoeuvring",
};

/// Everything that influences later outputs.
#[derive(Debug, Clone, PartialEq)]
pub struct ShipState {
    pub(super) machine: MachineState,
    /// `startTime` of fmi2SetupExperiment [s].
    pub(super) start_time: f64,
    /// Time the outputs are at [s].
    pub(super) time: f64,
    /// The parameters' and inputs' values, by table position.
    pub(super) values: Vec<f64>,
    pub(super) motion: State,
}

impl ShipState {
    /// The just-instantiated state.
    pub fn start() -> ShipState {
        ShipState {
            machine: MachineState::Instantiated,
            start_time: 0.0,
            time: 0.0,
            values: start_values(),
            motion: State::default(),
        }
    }

    fn motion_values(&self) -> [f64; 7] {
        let m = &self.motion;
        [m.u, m.v, m.r, m.heading, m.north, m.east, m.rudder]
    }

    /// The state as bytes.
    pub fn serialize(&self) -> Vec<u8> {
        let mut body = vec![self.machine.code()];
        let mut f64s = vec![self.start_time, self.time];
        body.extend(f64s.drain(..).flat_map(f64::to_le_bytes));
        body.extend((self.values.len() as u32).to_le_bytes());
        let values = self.values.iter().copied().chain(self.motion_values());
        body.extend(values.flat_map(f64::to_le_bytes));
        FORMAT.frame(&body)
    }

    /// The state from bytes written by [`ShipState::serialize`]; a message saying what is
    /// wrong otherwise (every number finite, a machine state a state can be saved in).
    pub fn deserialize(bytes: &[u8]) -> Result<ShipState, String> {
        let body = FORMAT.body(bytes)?;
        let count = VARIABLES.len();
        let expected = 1 + 2 * 8 + 4 + (count + 7) * 8;
        if body.len() != expected {
            return Err(format!(
                "the state's body has {} bytes, this FMU's {expected}",
                body.len()
            ));
        }
        let machine = MachineState::from_code(body[0])
            .filter(|m| *m != MachineState::Fatal)
            .ok_or_else(|| {
                format!(
                    "machine state code {} is not one a state is saved in",
                    body[0]
                )
            })?;
        let stored = u32::from_le_bytes(body[17..21].try_into().expect("4 bytes")) as usize;
        if stored != count {
            return Err(format!(
                "the state has {stored} variables, this FMU {count}"
            ));
        }
        let f64_at = |i: usize| f64::from_le_bytes(body[i..i + 8].try_into().expect("8 bytes"));
        let numbers: Vec<f64> = (0..count + 7).map(|k| f64_at(21 + 8 * k)).collect();
        let (start_time, time) = (f64_at(1), f64_at(9));
        if let Some(bad) = [start_time, time]
            .iter()
            .chain(&numbers)
            .find(|x| !x.is_finite())
        {
            return Err(format!(
                "the state holds a number that is not finite ({bad})"
            ));
        }
        if time < start_time {
            return Err(format!(
                "time = {time} s is before startTime = {start_time} s"
            ));
        }
        let m = &numbers[count..];
        Ok(ShipState {
            machine,
            start_time,
            time,
            values: numbers[..count].to_vec(),
            motion: State {
                u: m[0],
                v: m[1],
                r: m[2],
                heading: m[3],
                north: m[4],
                east: m[5],
                rudder: m[6],
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_state_comes_back_from_its_bytes_and_a_changed_or_foreign_blob_is_refused() {
        let mut state = ShipState::start();
        state.motion.r = 0.01;
        state.time = 3.0;
        let bytes = state.serialize();
        assert_eq!(ShipState::deserialize(&bytes), Ok(state.clone()));
        let mut changed = bytes.clone();
        changed[30] ^= 1;
        assert!(
            ShipState::deserialize(&changed)
                .unwrap_err()
                .contains("checksum")
        );
        assert!(ShipState::deserialize(b"TOWSIMFS....").is_err());
        state.values[0] = f64::NAN;
        assert!(
            ShipState::deserialize(&state.serialize())
                .unwrap_err()
                .contains("finite")
        );
    }
}
