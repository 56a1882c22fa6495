//! One ship FMU instance, in safe Rust: the generic layer's calling sequence and logger over
//! the manoeuvring model ([`crate::manoeuvring`]). The C functions are the layer's
//! ([`fmi_layer::fmi2::ffi`]), exported for this type in [`super`].
//!
//! Timing: inputs set before `do_step(t, h)` hold over the step; the outputs after it are at
//! `t + h`. In initialization mode the outputs are those of the start: straight ahead at
//! `initial.speed` on `initial.heading`, the rudder at its command.

use super::state::ShipState;
use super::variables::{VARIABLES, VarId, Variable};
use crate::hull::Hull;
use crate::manoeuvring::{Inputs, Parameters, Ship, State};
use fmi_layer::fmi2::Fmi2Model;
use fmi_layer::fmi2::state_machine::{
    Call, MachineState, check_call, check_experiment, check_settable, check_step,
};
use fmi_layer::logger::{LogSink, Logger};
use fmi_layer::variables::{Causality, Start, ValueType, lookup};
use fmi_layer::{LogCategory, Status};
use std::path::PathBuf;

/// One FMU instance.
#[derive(Debug)]
pub struct ShipInstance {
    logger: Logger,
    /// What an FMU state holds.
    pub(super) saved: ShipState,
}

/// The start values of the parameters and inputs, by table position (outputs: 0).
pub(super) fn start_values() -> Vec<f64> {
    VARIABLES
        .iter()
        .map(|v| match v.start {
            Some(Start::Real(x)) => x,
            _ => 0.0,
        })
        .collect()
}

impl ShipInstance {
    pub fn new(logger: Option<LogSink>, debug_logging: bool) -> ShipInstance {
        ShipInstance {
            logger: Logger::new(logger, debug_logging),
            saved: ShipState::start(),
        }
    }

    fn value(&self, id: VarId) -> f64 {
        self.saved.values[id.index()]
    }

    /// The model's parameters as set.
    fn parameters(&self) -> Parameters {
        let v = |id| self.value(id);
        Parameters {
            hull: Hull {
                length: v(VarId::HullLength),
                beam: v(VarId::HullBeam),
                draught: v(VarId::HullDraught),
                block_coefficient: v(VarId::HullBlockCoefficient),
            },
            resistance_coefficient: v(VarId::HullResistanceCoefficient),
            rudder_force_derivative: v(VarId::RudderForceDerivative),
            rudder_bias: v(VarId::RudderBias),
            rudder_limit: v(VarId::RudderMaxAngle),
            rudder_rate: v(VarId::RudderMaxRate),
            yaw_radius_of_gyration: 0.25 * v(VarId::HullLength),
        }
    }

    /// The inputs as set.
    fn inputs(&self) -> Inputs {
        let v = |id| self.value(id);
        Inputs {
            rudder_command: v(VarId::RudderCommand),
            speed_demand: v(VarId::SpeedDemand),
            force: [
                v(VarId::ForceSurge),
                v(VarId::ForceSway),
                v(VarId::ForceHeave),
            ],
            point: [v(VarId::PointX), v(VarId::PointY), v(VarId::PointZ)],
        }
    }

    /// The motion at the start (initialization mode's outputs).
    fn initial_motion(&self) -> State {
        let limit = self.value(VarId::RudderMaxAngle);
        State {
            rudder: self.value(VarId::RudderCommand).clamp(-limit, limit),
            ..State::straight(
                self.value(VarId::InitialSpeed),
                self.value(VarId::InitialHeading),
            )
        }
    }

    /// The motion the outputs give now.
    fn motion(&self) -> State {
        match self.saved.machine {
            MachineState::Instantiated | MachineState::InitializationMode => self.initial_motion(),
            _ => self.saved.motion,
        }
    }

    /// The value of output `id`.
    fn output(&self, id: VarId) -> f64 {
        let s = self.motion();
        let inputs = self.inputs();
        match id {
            VarId::North => s.north,
            VarId::East => s.east,
            VarId::Heading => s.heading,
            VarId::Surge => s.u,
            VarId::Sway => s.v,
            VarId::YawRate => s.r,
            VarId::Speed => s.speed(),
            VarId::RudderAngle => s.rudder,
            VarId::Thrust => self.parameters().thrust(inputs.speed_demand),
            VarId::ExternalYawMoment => {
                inputs.point[0] * inputs.force[1] - inputs.point[1] * inputs.force[0]
            }
            _ => self.value(id),
        }
    }

    /// The range check of a value about to be set.
    fn check_value(v: &Variable, value: f64) -> Result<(), String> {
        let allowed = |low: Option<f64>, high: Option<f64>| {
            let unit = v.unit.map(|u| format!(" {u}")).unwrap_or_default();
            let low = low.map_or("-inf".to_string(), |x| x.to_string());
            let high = high.map_or("inf".to_string(), |x| x.to_string());
            format!(
                "{} = {value}{unit} is outside the allowed range [{low}, {high}]{unit}; the \
                 value was not taken",
                v.name
            )
        };
        if !value.is_finite() {
            return Err(allowed(v.min, v.max));
        }
        if v.min.is_some_and(|min| value < min) || v.max.is_some_and(|max| value > max) {
            return Err(allowed(v.min, v.max));
        }
        Ok(())
    }
}

impl Fmi2Model for ShipInstance {
    type State = ShipState;

    const WITHOUT_RESOURCES: &'static str = "the ship model reads no resources";

    fn guid() -> &'static str {
        super::model_description::guid()
    }

    fn instantiate(
        _name: &str,
        _resource_dir: Option<PathBuf>,
        logger: Option<LogSink>,
        debug_logging: bool,
    ) -> Self {
        ShipInstance::new(logger, debug_logging)
    }

    fn check_call(&self, call: Call, function: &str) -> Result<(), Status> {
        check_call(self.saved.machine, &self.logger, call, function)
    }

    fn after_call(&mut self, status: Status) {
        self.saved.machine = self.saved.machine.after(status);
    }

    fn log(&self, status: Status, category: LogCategory, message: &str) {
        self.logger.log(status, category, message);
    }

    fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Status {
        self.logger.set_debug_logging(logging_on, categories)
    }

    fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        if let Err(message) = check_experiment(start_time, stop_time) {
            return self.error(&message);
        }
        self.saved.start_time = start_time;
        self.saved.time = start_time;
        Status::Ok
    }

    fn enter_initialization_mode(&mut self) -> Status {
        self.saved.machine = MachineState::InitializationMode;
        Status::Ok
    }

    fn exit_initialization_mode(&mut self) -> Status {
        self.saved.motion = self.initial_motion();
        self.saved.machine = MachineState::StepComplete;
        self.log(
            Status::Ok,
            LogCategory::Events,
            &format!("initialized at t = {} s", self.saved.time),
        );
        Status::Ok
    }

    fn terminate(&mut self) -> Status {
        self.saved.machine = MachineState::Terminated;
        Status::Ok
    }

    fn reset(&mut self) -> Status {
        self.saved = ShipState::start();
        Status::Ok
    }

    fn get_real(&mut self, value_reference: u32) -> Result<f64, Status> {
        let v = lookup(VARIABLES, value_reference, ValueType::Real)
            .map_err(|message| self.error(&message))?;
        Ok(self.output(v.id))
    }

    fn get_integer(&mut self, value_reference: u32) -> Result<i32, Status> {
        Err(lookup(VARIABLES, value_reference, ValueType::Integer)
            .err()
            .map_or(Status::Error, |message| self.error(&message)))
    }

    fn get_boolean(&mut self, value_reference: u32) -> Result<bool, Status> {
        Err(lookup(VARIABLES, value_reference, ValueType::Boolean)
            .err()
            .map_or(Status::Error, |message| self.error(&message)))
    }

    fn get_string(&mut self, value_reference: u32) -> Result<String, Status> {
        Err(lookup(VARIABLES, value_reference, ValueType::String)
            .err()
            .map_or(Status::Error, |message| self.error(&message)))
    }

    fn set_real(&mut self, value_reference: u32, value: f64) -> Status {
        let checked = lookup(VARIABLES, value_reference, ValueType::Real).and_then(|v| {
            check_settable(v, self.saved.machine)?;
            Self::check_value(v, value)?;
            Ok(v)
        });
        match checked {
            Ok(v) => {
                self.saved.values[v.id.index()] = value;
                Status::Ok
            }
            Err(message) => self.error(&message),
        }
    }

    fn set_integer(&mut self, value_reference: u32, _value: i32) -> Status {
        self.get_integer(value_reference)
            .err()
            .unwrap_or(Status::Error)
    }

    fn set_boolean(&mut self, value_reference: u32, _value: bool) -> Status {
        self.get_boolean(value_reference)
            .err()
            .unwrap_or(Status::Error)
    }

    fn set_string(&mut self, value_reference: u32, _value: &str) -> Status {
        self.get_string(value_reference)
            .err()
            .unwrap_or(Status::Error)
    }

    fn do_step(&mut self, current_communication_point: f64, step_size: f64) -> Status {
        let h = step_size;
        if let Err(message) = check_step(current_communication_point, h, self.saved.time) {
            return self.error(&message);
        }
        let ship = Ship::new(self.parameters());
        let next = ship.step(&self.saved.motion, &self.inputs(), h);
        let finite = [next.u, next.v, next.r, next.heading, next.north, next.east];
        if !finite.iter().all(|x| x.is_finite()) {
            return self.error(&format!(
                "fmi2DoStep: the motion is not finite after the step from t = {} s (u = {} m/s, \
                 r = {} rad/s): the inputs or parameters are outside what the model holds",
                self.saved.time, next.u, next.r
            ));
        }
        self.saved.motion = next;
        self.saved.time += h;
        Status::Ok
    }

    fn time(&self) -> f64 {
        self.saved.time
    }

    fn get_state(&self) -> ShipState {
        self.saved.clone()
    }

    fn set_state(&mut self, state: &ShipState) -> Status {
        self.saved = state.clone();
        Status::Ok
    }

    fn serialize_state(state: &ShipState) -> Vec<u8> {
        state.serialize()
    }

    fn deserialize_state(&mut self, bytes: &[u8]) -> Result<ShipState, String> {
        let state = ShipState::deserialize(bytes)?;
        for v in VARIABLES
            .iter()
            .filter(|v| v.causality != Causality::Output)
        {
            Self::check_value(v, state.values[v.id.index()])?;
        }
        Ok(state)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vr(id: VarId) -> u32 {
        id.variable().value_reference
    }

    #[test]
    fn outputs_in_initialization_are_the_start_and_steps_move_the_ship() {
        let mut ship = ShipInstance::new(None, false);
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
        let mut ship = ShipInstance::new(Some(logger), false);
        assert_eq!(ship.set_real(vr(VarId::SpeedDemand), -1.0), Status::Error);
        assert!(
            messages
                .lock()
                .unwrap()
                .last()
                .unwrap()
                .contains("[0, 20] m/s"),
            "{:?}",
            messages.lock().unwrap()
        );
        assert_eq!(ship.set_real(vr(VarId::ForceSway), f64::NAN), Status::Error);
        assert_eq!(ship.get_real(vr(VarId::ForceSway)), Ok(0.0));
        ship.enter_initialization_mode();
        ship.exit_initialization_mode();
        assert_eq!(ship.set_real(vr(VarId::HullLength), 100.0), Status::Error);
        assert!(
            messages
                .lock()
                .unwrap()
                .last()
                .unwrap()
                .contains("fixed parameter")
        );
        assert_eq!(ship.set_real(vr(VarId::Heading), 1.0), Status::Error);
        assert_eq!(ship.get_integer(vr(VarId::Heading)), Err(Status::Error));
    }

    #[test]
    fn a_restored_state_steps_bit_identically() {
        let mut ship = ShipInstance::new(None, false);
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
}
