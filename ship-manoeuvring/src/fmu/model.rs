//! The ship as the generic layer's [`Model`]: the manoeuvring model ([`crate::manoeuvring`])
//! with its parameters, inputs and motion, which [`super::variables`] binds to the FMU's
//! variables. Everything else an FMU instance is, the layer owns.
//!
//! Timing: inputs set before a step hold over it; the outputs after it are at its end. In
//! initialization mode the outputs are those of the start: straight ahead at `initial.speed`
//! on `initial.heading`, the rudder at its command.
//!
//! Its part of an FMU state, after the layer's (the calling state, the guid, the times and the
//! variables' values), is the motion ([`State::write_snapshot`]). Format 3: the layer's part
//! names the guid.

use crate::manoeuvring::{Inputs, LONGEST_STEP, Parameters, Ship, State};
use fmi_layer::model::{Model, Outcome, with_start_values};
use fmi_layer::model_description::Generated;
use fmi_layer::snapshot::{Reader, Writer};
use fmi_layer::state_format::Format;
use std::path::PathBuf;

/// The ship's parameters, inputs and motion.
#[derive(Debug, Clone)]
pub struct ShipModel {
    pub(super) parameters: Parameters,
    /// Surge velocity at the start [m/s].
    pub(super) initial_speed: f64,
    /// Heading at the start, clockwise from north [rad].
    pub(super) initial_heading: f64,
    pub(super) inputs: Inputs,
    /// The motion the outputs give.
    pub(super) motion: State,
}

impl Model for ShipModel {
    const STATE_FORMAT: Format = Format {
        magic: b"SHIPMNFS",
        version: 3,
        product: "ShipManoeuvring",
    };

    const WITHOUT_RESOURCES: &'static str = "the ship model reads no resources";

    fn model_descriptions() -> &'static Generated<super::variables::VarId> {
        &super::model_description::GENERATED
    }

    fn new(_resources: Option<PathBuf>) -> Self {
        with_start_values(ShipModel {
            parameters: Parameters::knox(),
            initial_speed: 0.0,
            initial_heading: 0.0,
            inputs: Inputs::default(),
            motion: State::default(),
        })
    }

    fn initialize(&mut self, _start_time: f64) -> Outcome {
        let limit = self.parameters.rudder_limit;
        self.motion = State {
            rudder: self.inputs.rudder_command.clamp(-limit, limit),
            ..State::straight(self.initial_speed, self.initial_heading)
        };
        Ok(Vec::new())
    }

    fn step(&mut self, time: f64, step: f64) -> Outcome {
        if step > LONGEST_STEP {
            // A step of 1e308 s once ran without end (the hostile suite's FMI 3.0 sequences).
            return Err(format!(
                "communicationStepSize = {step:e} s is outside the allowed range (0, \
                 {LONGEST_STEP}] s: the longest step one call integrates"
            )
            .into());
        }
        let next = Ship::new(self.parameters).step(&self.motion, &self.inputs, step);
        let finite = [next.u, next.v, next.r, next.heading, next.north, next.east];
        if !finite.iter().all(|x| x.is_finite()) {
            return Err(format!(
                "the motion is not finite after the step from t = {time} s (u = {} m/s, r = {} \
                 rad/s): the inputs or parameters are outside what the model holds",
                next.u, next.r
            )
            .into());
        }
        self.motion = next;
        Ok(Vec::new())
    }

    fn write_state(&self, writer: &mut Writer) {
        self.motion.write_snapshot(writer);
    }

    fn read_state(&mut self, reader: &mut Reader) -> Result<(), String> {
        self.motion = State::read_snapshot(reader).map_err(|e| e.to_string())?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::super::ShipInstance;
    use super::super::variables::VarId;
    use fmi_layer::fmi2::Fmi2Model;
    use fmi_layer::logger::LogSink;
    use fmi_layer::{Standard, Status};

    fn vr(id: VarId) -> u32 {
        id.variable().value_reference
    }

    fn ship(logger: Option<LogSink>) -> ShipInstance {
        ShipInstance::new(Standard::Fmi2, None, logger, false)
    }

    #[test]
    fn outputs_in_initialization_are_the_start_and_steps_move_the_ship() {
        let mut ship = ship(None);
        ship.enter_initialization_mode();
        assert_eq!(ship.set_real(vr(VarId::InitialHeading), 0.5), Status::Ok);
        assert_eq!(ship.get_real(vr(VarId::Heading)), Ok(0.5));
        let speed = ship.get_real(vr(VarId::Speed)).unwrap();
        assert_eq!(ship.exit_initialization_mode(), Status::Ok);
        assert_eq!(ship.do_step(0.0, 10.0), Status::Ok);
        let north = ship.get_real(vr(VarId::North)).unwrap();
        let east = ship.get_real(vr(VarId::East)).unwrap();
        // Straight on 0.5 rad for 10 s (the bias turns it a little).
        assert!(
            (north.hypot(east) - 10.0 * speed).abs() < 0.01 * speed,
            "{north} {east}"
        );
        assert!((east.atan2(north) - 0.5).abs() < 0.01);
    }

    #[test]
    fn out_of_range_and_fixed_values_are_refused_with_the_range_named() {
        let messages = std::sync::Arc::new(std::sync::Mutex::new(Vec::<String>::new()));
        let sink = messages.clone();
        let logger: LogSink = Box::new(move |_, _, m| sink.lock().unwrap().push(m.to_string()));
        let last = || messages.lock().unwrap().last().cloned().unwrap_or_default();
        let mut ship = ship(Some(logger));
        assert_eq!(ship.set_real(vr(VarId::SpeedDemand), -1.0), Status::Error);
        assert!(last().contains("[0, 20] m/s"), "{}", last());
        assert_eq!(ship.set_real(vr(VarId::ForceSway), f64::NAN), Status::Error);
        ship.enter_initialization_mode();
        assert_eq!(ship.get_real(vr(VarId::ForceSway)), Ok(0.0));
        ship.exit_initialization_mode();
        assert_eq!(ship.set_real(vr(VarId::HullLength), 100.0), Status::Error);
        assert!(last().contains("fixed parameter"), "{}", last());
        assert_eq!(ship.set_real(vr(VarId::Heading), 1.0), Status::Error);
        assert_eq!(ship.get_integer(vr(VarId::Heading)), Err(Status::Error));
    }

    #[test]
    fn a_step_beyond_the_longest_is_refused_at_once_naming_the_range() {
        let messages = std::sync::Arc::new(std::sync::Mutex::new(Vec::<String>::new()));
        let sink = messages.clone();
        let logger: LogSink = Box::new(move |_, _, m| sink.lock().unwrap().push(m.to_string()));
        let mut ship = ship(Some(logger));
        ship.enter_initialization_mode();
        ship.exit_initialization_mode();
        assert_eq!(ship.do_step(0.0, 1e308), Status::Error);
        let last = messages.lock().unwrap().last().cloned().unwrap_or_default();
        assert!(
            last.contains("1e308 s") && last.contains("(0, 50000] s"),
            "{last}"
        );
    }

    #[test]
    fn a_restored_state_steps_bit_identically() {
        let mut ship = ship(None);
        ship.enter_initialization_mode();
        ship.exit_initialization_mode();
        ship.set_real(vr(VarId::RudderCommand), 0.2);
        ship.do_step(0.0, 5.0);
        let bytes = ShipInstance::serialize_state(&ship.get_state());
        ship.do_step(5.0, 5.0);
        let after = ship.get_real(vr(VarId::YawRate)).unwrap();
        let state = ship.deserialize_state(&bytes).unwrap();
        assert_eq!(ship.set_state(&state), Status::Ok);
        ship.do_step(5.0, 5.0);
        assert_eq!(
            ship.get_real(vr(VarId::YawRate)).unwrap().to_bits(),
            after.to_bits()
        );
    }

    #[test]
    fn the_fmi3_face_reads_time_counts_values_and_refuses_ordinary_values_while_configuring() {
        use fmi_layer::fmi3::Fmi3Model;
        let messages = std::sync::Arc::new(std::sync::Mutex::new(Vec::<String>::new()));
        let sink = messages.clone();
        let logger: LogSink = Box::new(move |_, _, m| sink.lock().unwrap().push(m.to_string()));
        let last = || messages.lock().unwrap().last().cloned().unwrap_or_default();
        let mut ship = ShipInstance::new(Standard::Fmi3, None, Some(logger), false);
        assert_eq!(ship.enter_configuration_mode(), Status::Ok);
        let heading = vr(VarId::InitialHeading);
        assert_eq!(ship.set_float64(&[heading], &[0.5]), Status::Error);
        assert!(last().contains("Configuration Mode"), "{}", last());
        assert_eq!(ship.exit_configuration_mode(), Status::Ok);
        assert_eq!(ship.set_float64(&[heading], &[0.5]), Status::Ok);
        assert_eq!(
            Fmi3Model::enter_initialization_mode(&mut ship, 10.0, None),
            Status::Ok
        );
        let mut values = [0.0; 2];
        assert_eq!(
            ship.get_float64(&[0, vr(VarId::Heading)], &mut values),
            Status::Ok
        );
        assert_eq!(values, [10.0, 0.5]);
        assert_eq!(ship.get_float64(&[0], &mut values), Status::Error);
        assert!(last().contains("nValues = 2"), "{}", last());
        assert_eq!(ship.set_float64(&[0], &[1.0]), Status::Error);
        assert!(last().contains("independent variable"), "{}", last());
        assert_eq!(ship.get_int32(&[heading], &mut [0]), Status::Error);
        assert!(last().contains("of type Float64, not Int32"), "{}", last());
        assert_eq!(
            ship.no_variables_of_type("fmi3GetInt8", "Int8", &[]),
            Status::Ok
        );
        assert_eq!(ship.exit_initialization_mode(), Status::Ok);
        assert_eq!(ship.do_step(10.0, 2.0), Status::Ok);
        assert_eq!(ship.time(), 12.0);
        assert_eq!(ship.do_step(11.0, 2.0), Status::Error);
        assert!(last().starts_with("fmi3DoStep:"), "{}", last());
    }
}
