//! One FMU instance, in safe Rust: the variable values, the calling-sequence state, the
//! turn-rate front end, the steady solver and the importer's logger. The C functions in
//! [`super::ffi`] only translate pointers and call the methods here.
//!
//! Timing (docs/interface.md Sec. 5.1): inputs set before `do_step(t, h)` hold over the step; the
//! outputs after it are at `t + h`. In initialization mode the outputs are the steady solution
//! for the inputs and parameters as they stand.

use super::seawater::{MAXIMUM_TEMPERATURE, MINIMUM_TEMPERATURE, density_ratio};
use super::state_machine::{Call, MachineState, is_allowed, may_set};
use super::variables::{
    self, Causality, FAST_DH_PAPER_DEGREE2, FAST_DH_TABLE, MODE_DYNAMIC, MODE_FAST,
    SOURCE_YAW_RATE, STATUS_INPUT_OUT_OF_RANGE, STATUS_NOT_CONVERGED, STATUS_OK, Start, ValueType,
    VarId, Variable,
};
use super::{LogCategory, Status};
pub use crate::corrections::current_corrected;
use crate::corrections::{OceanCurrent, SeaTrialCorrections};
use crate::dynamic::{
    DynamicError, DynamicInputs, DynamicModel, DynamicOptions, DynamicOutputs, Steering,
};
use crate::error::SolveError;
use crate::metamodel::{HeadingDifferenceModel, Metamodel};
use crate::steady::{Condition, SteadySolution, SteadySolver, WarmStart};
use crate::system::TowedSystem;
use crate::turn_rate::{TurnFilterConstants, TurnRateEstimate, TurnRateFrontEnd, TurnRateSource};
use crate::units::{FOOT, KNOT};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// One variable's value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    fn from_start(start: Option<Start>, value_type: ValueType) -> Value {
        match (start, value_type) {
            (Some(Start::Real(x)), _) => Value::Real(x),
            (Some(Start::Integer(i)), _) => Value::Integer(i),
            (Some(Start::Boolean(b)), _) => Value::Boolean(b),
            (Some(Start::String(s)), _) => Value::String(s.to_string()),
            // Outputs have no start; they read zero until the first solve.
            (None, ValueType::Real) => Value::Real(0.0),
            (None, ValueType::Integer) => Value::Integer(0),
            (None, ValueType::Boolean) => Value::Boolean(false),
            (None, ValueType::String) => Value::String(String::new()),
        }
    }
}

/// Everything that influences later outputs: what an FMU state holds.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelState {
    /// Place in the calling sequence.
    pub machine: MachineState,
    /// Every variable's value, in [`variables::VARIABLES`] order (SI).
    pub values: Vec<Value>,
    /// `startTime` of fmi2SetupExperiment [s].
    pub start_time: f64,
    /// `stopTime` of fmi2SetupExperiment, if defined [s].
    pub stop_time: Option<f64>,
    /// Time the outputs are at: the end of the last step [s].
    pub time: f64,
    /// Heading history and filter states.
    pub front_end: TurnRateFrontEnd,
    /// The steady solver's warm start for the next solve.
    pub warm: Option<WarmStart>,
    /// The speed-too-low warning was given for the current excursion.
    pub speed_warning_given: bool,
    /// A steady solution has been had since initialization (else the held outputs are zero).
    pub has_solution: bool,
    /// The initialization-mode outputs are up to date with the inputs and parameters.
    pub initial_outputs_current: bool,
    /// Fast mode: an input is outside the metamodel's envelope and its warning was given, per
    /// input of [`EnvelopeInput`] order (speed, turn rate, cable payed out); cleared when the
    /// input is back inside, so that the next excursion warns again.
    pub envelope_warnings_given: [bool; 3],
    /// Fast mode: FNV-1a digest of the metamodel file the outputs come from (0: none yet), so
    /// that a state restored over a different metamodel file is refused instead of continued.
    pub metamodel_digest: u64,
    /// Dynamic mode: the time-domain model's state after the last step (or the start); `None`
    /// before it has started.
    pub dynamic: Option<DynamicSnapshot>,
}

/// The time-domain model's whole state, as an FMU state keeps it.
#[derive(Debug, Clone, PartialEq)]
pub struct DynamicSnapshot {
    /// [`DynamicModel::state_to_vec`]: time, ship, winch, mesh, positions and velocities (SI).
    pub state: Vec<f64>,
    /// The model's internal step [s] ([`DynamicModel::max_internal_step`]).
    pub max_internal_step: f64,
}

impl DynamicSnapshot {
    fn of(model: &DynamicModel) -> DynamicSnapshot {
        DynamicSnapshot {
            state: model.state_to_vec(),
            max_internal_step: model.max_internal_step(),
        }
    }
}

/// The inputs fast mode clamps into the metamodel's envelope.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EnvelopeInput {
    Speed = 0,
    TurnRate = 1,
    CablePayedOut = 2,
}

/// What the model gives for one condition (SI), before the Version B/C corrections.
#[derive(Debug, Clone, Copy, PartialEq)]
struct ModelOutputs {
    heading_difference: f64,
    body_depth: f64,
    body_trail: f64,
    body_cross_trail: f64,
    body_roll: f64,
    body_pitch: f64,
    body_yaw: f64,
    body_speed: f64,
    towpoint_tension: f64,
}

impl ModelOutputs {
    fn from_solution(s: &SteadySolution) -> ModelOutputs {
        ModelOutputs {
            heading_difference: s.heading_difference,
            body_depth: s.body_depth,
            body_trail: s.body_trail,
            body_cross_trail: s.body_cross_trail,
            body_roll: s.body_roll,
            body_pitch: s.body_pitch,
            body_yaw: s.body_yaw,
            body_speed: s.body_speed,
            towpoint_tension: s.towpoint_tension,
        }
    }

    /// From the time-domain model's outputs.
    fn from_dynamic(o: &DynamicOutputs) -> ModelOutputs {
        ModelOutputs {
            heading_difference: o.heading_difference,
            body_depth: o.body_depth,
            body_trail: o.body_trail,
            body_cross_trail: o.body_cross_trail,
            body_roll: o.body_roll,
            body_pitch: o.body_pitch,
            body_yaw: o.body_yaw,
            body_speed: o.body_speed,
            towpoint_tension: o.towpoint_tension,
        }
    }

    /// From the metamodel's outputs in the file's units ([`crate::metamodel::OUTPUTS`]).
    fn from_metamodel(v: &[f64; 9]) -> ModelOutputs {
        ModelOutputs {
            heading_difference: v[0].to_radians(),
            body_depth: v[1],
            body_trail: v[2],
            body_cross_trail: v[3],
            body_roll: v[4].to_radians(),
            body_pitch: v[5].to_radians(),
            body_yaw: v[6].to_radians(),
            body_speed: v[7],
            towpoint_tension: v[8],
        }
    }
}

/// A metamodel read for the system in use, with its envelope in SI.
#[derive(Debug)]
struct LoadedMetamodel {
    /// `metamodelFile` as set ("" for the shipped one).
    file_parameter: String,
    /// The path it was read from, for messages.
    path: String,
    model: Metamodel,
    /// FNV-1a digest of the file's bytes.
    digest: u64,
    /// Speed range [m/s].
    speed: (f64, f64),
    /// Largest turn-rate magnitude [rad/s].
    turn_rate: f64,
    /// Cable payed out range [m].
    cable_payed_out: (f64, f64),
}

/// File name of the default system's metamodel in the FMU's resources.
pub const SHIPPED_METAMODEL: &str = "default-metamodel.json";

impl ModelState {
    /// The just-instantiated state: every variable at its start value.
    pub fn start() -> ModelState {
        ModelState {
            machine: MachineState::Instantiated,
            values: variables::VARIABLES
                .iter()
                .map(|v| Value::from_start(v.start, v.value_type))
                .collect(),
            start_time: 0.0,
            stop_time: None,
            time: 0.0,
            front_end: TurnRateFrontEnd::new(
                TurnRateSource::Heading,
                true,
                TurnFilterConstants::default(),
            ),
            warm: None,
            speed_warning_given: false,
            has_solution: false,
            initial_outputs_current: false,
            envelope_warnings_given: [false; 3],
            metamodel_digest: 0,
            dynamic: None,
        }
    }

    /// The Real value of `id` (0 if `id` is not a Real, which the table rules out).
    pub fn real(&self, id: VarId) -> f64 {
        match self.values[id.index()] {
            Value::Real(x) => x,
            _ => 0.0,
        }
    }

    fn integer(&self, id: VarId) -> i32 {
        match self.values[id.index()] {
            Value::Integer(i) => i,
            _ => 0,
        }
    }

    fn boolean(&self, id: VarId) -> bool {
        matches!(self.values[id.index()], Value::Boolean(true))
    }

    fn string(&self, id: VarId) -> &str {
        match &self.values[id.index()] {
            Value::String(s) => s,
            _ => "",
        }
    }

    fn set_real(&mut self, id: VarId, x: f64) {
        self.values[id.index()] = Value::Real(x);
    }
}

/// Receives each log message: status, category name, message.
pub type LogSink = Box<dyn Fn(Status, &str, &str) + Send>;

/// The fixed parameters a built system depends on.
#[derive(Debug, Clone, PartialEq)]
struct SystemKey {
    system_file: String,
    ship_length: u64,
    water_temperature: u64,
}

/// One FMU instance.
pub struct Instance {
    /// `instanceName` of fmi2Instantiate.
    name: String,
    /// The FMU's `resources` directory, if the importer gave a usable one.
    resource_dir: Option<PathBuf>,
    logger: Option<LogSink>,
    /// Enabled log categories, by [`LogCategory`] index.
    enabled: [bool; 6],
    state: ModelState,
    /// The solver for the system built from `SystemKey`.
    solver: Option<(SystemKey, SteadySolver)>,
    /// Fast mode's metamodel, checked against the solver's system (dropped when that is
    /// rebuilt).
    metamodel: Option<Arc<LoadedMetamodel>>,
    /// Dynamic mode: the running time-domain model, in step with `state.dynamic` while it is
    /// `Some` (dropped when a state is restored or the system rebuilt, and then rebuilt from
    /// `state.dynamic`).
    dynamic_model: Option<DynamicModel>,
    /// The built-in system, for range checks before a system file is read.
    default_system: TowedSystem,
}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name)
            .field("state", &self.state)
            .finish_non_exhaustive()
    }
}

/// A message naming a variable, the value received and the allowed range.
fn out_of_range(variable: &Variable, value: impl std::fmt::Display, allowed: &str) -> String {
    let unit = variable.unit.map(|u| format!(" {u}")).unwrap_or_default();
    format!(
        "{} = {value}{unit} is outside the allowed range {allowed}",
        variable.name
    )
}

impl Instance {
    /// A new instance named `name`, with the resources in `resource_dir`, logging through
    /// `logger`; debug categories (events, solver) on when `debug_logging`.
    pub fn new(
        name: &str,
        resource_dir: Option<PathBuf>,
        logger: Option<LogSink>,
        debug_logging: bool,
    ) -> Instance {
        Instance {
            name: name.to_string(),
            resource_dir,
            logger,
            enabled: [true, true, true, debug_logging, debug_logging, false],
            state: ModelState::start(),
            solver: None,
            metamodel: None,
            dynamic_model: None,
            default_system: TowedSystem::default_system(),
        }
    }

    /// `instanceName`.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The calling-sequence state.
    pub fn machine_state(&self) -> MachineState {
        self.state.machine
    }

    /// Time the outputs are at [s].
    pub fn time(&self) -> f64 {
        self.state.time
    }

    /// Whether a message under `category` would reach the logger (so that a message is only
    /// formatted when it will be read).
    pub fn logs(&self, category: LogCategory) -> bool {
        self.logger.is_some()
            && (self.enabled[category as usize] || self.enabled[LogCategory::All as usize])
    }

    /// Logs `message` under `category` if that category (or logAll) is enabled.
    pub fn log(&self, status: Status, category: LogCategory, message: &str) {
        if let (true, Some(logger)) = (self.logs(category), &self.logger) {
            logger(status, category.name(), message);
        }
    }

    /// Logs `message` as an error and returns [`Status::Error`].
    pub fn error(&self, message: &str) -> Status {
        self.log(Status::Error, LogCategory::StatusError, message);
        Status::Error
    }

    fn warning(&self, message: &str) -> Status {
        self.log(Status::Warning, LogCategory::StatusWarning, message);
        Status::Warning
    }

    /// Checks that `call` is allowed now; logs and gives [`Status::Error`] if not. Every
    /// exported function goes through here first.
    pub fn check_call(&self, call: Call, function: &str) -> Result<(), Status> {
        if is_allowed(call, self.state.machine) {
            Ok(())
        } else if self.state.machine == MachineState::Fatal {
            // fmi2Fatal sticks (FMI 2.0.4 Sec. 2.1.3): only fmi2FreeInstance is left.
            self.log(
                Status::Fatal,
                LogCategory::StatusFatal,
                &format!(
                    "{function}: the instance returned fmi2Fatal before and cannot continue \
                     (allowed: fmi2FreeInstance)"
                ),
            );
            Err(Status::Fatal)
        } else {
            Err(self.error(&format!(
                "{function} is not allowed in state {:?}",
                self.state.machine
            )))
        }
    }

    /// Moves to the error or fatal state after a call returned `status`.
    pub fn after_call(&mut self, status: Status) {
        if self.state.machine == MachineState::Fatal {
            return;
        }
        match status {
            Status::Error => self.state.machine = MachineState::Error,
            Status::Fatal => self.state.machine = MachineState::Fatal,
            _ => {}
        }
    }

    /// fmi2SetDebugLogging (FMI 2.0 Sec. 2.1.5). With no categories, every category goes on or
    /// off. With categories and `logging_on`, exactly the named ones are on afterwards (the
    /// status categories too: an importer that names only `logEvents` gets only those); with
    /// categories and not `logging_on`, the named ones go off and the others stay as they were.
    /// Names that are not categories are skipped with a warning that names them, given before
    /// the known ones are applied (so that switching `logStatusWarning` off in the same call
    /// cannot hide it); the known ones still take effect, and a call naming none changes
    /// nothing.
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Status {
        if categories.is_empty() {
            self.enabled = [logging_on; 6];
            return Status::Ok;
        }
        let unknown: Vec<&str> = categories
            .iter()
            .copied()
            .filter(|name| LogCategory::from_name(name).is_none())
            .collect();
        let status = if unknown.is_empty() {
            Status::Ok
        } else {
            let allowed: Vec<&str> = LogCategory::ALL.iter().map(|c| c.name()).collect();
            self.warning(&format!(
                "fmi2SetDebugLogging: unknown log categor{} {} skipped (allowed: {}); the \
                 others are applied",
                if unknown.len() == 1 { "y" } else { "ies" },
                unknown
                    .iter()
                    .map(|name| format!("'{name}'"))
                    .collect::<Vec<_>>()
                    .join(", "),
                allowed.join(", ")
            ))
        };
        let known: Vec<LogCategory> = categories
            .iter()
            .filter_map(|name| LogCategory::from_name(name))
            .collect();
        // Only unknown names change nothing: a misspelt category must not silence the rest.
        if logging_on && !known.is_empty() {
            self.enabled = [false; 6];
        }
        for category in known {
            self.enabled[category as usize] = logging_on;
        }
        status
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Status {
        if !start_time.is_finite() {
            return self.error(&format!(
                "fmi2SetupExperiment: startTime = {start_time} s is not a finite number"
            ));
        }
        if let Some(stop) = stop_time.filter(|s| !(s.is_finite() && *s >= start_time)) {
            return self.error(&format!(
                "fmi2SetupExperiment: stopTime = {stop} s is outside the allowed range \
                 [startTime = {start_time} s, inf)"
            ));
        }
        self.state.start_time = start_time;
        self.state.stop_time = stop_time;
        self.state.time = start_time;
        Status::Ok
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Status {
        self.state.machine = MachineState::InitializationMode;
        self.state.initial_outputs_current = false;
        Status::Ok
    }

    /// fmi2ExitInitializationMode: reads the system, checks everything, and solves for the
    /// initial outputs.
    pub fn exit_initialization_mode(&mut self) -> Status {
        let status = if self.state.initial_outputs_current {
            Status::Ok
        } else {
            self.initialize_outputs()
        };
        if status <= Status::Warning {
            self.state.machine = MachineState::StepComplete;
            self.log(
                Status::Ok,
                LogCategory::Events,
                &format!("initialized at t = {} s", self.state.time),
            );
        }
        status
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Status {
        self.state.machine = MachineState::Terminated;
        Status::Ok
    }

    /// fmi2Reset: back to the just-instantiated state with the start values.
    pub fn reset(&mut self) -> Status {
        self.state = ModelState::start();
        // A system or metamodel file may have changed on disk: read it again.
        self.solver = None;
        self.metamodel = None;
        self.dynamic_model = None;
        Status::Ok
    }

    /// The variable with `value_reference`, if it is of type `value_type`.
    fn variable(
        &self,
        value_reference: u32,
        value_type: ValueType,
    ) -> Result<&'static Variable, Status> {
        match variables::by_value_reference(value_reference) {
            Some(v) if v.value_type == value_type => Ok(v),
            Some(v) => Err(self.error(&format!(
                "value reference {value_reference} is {} of type {:?}, not {value_type:?}",
                v.name, v.value_type
            ))),
            None => Err(self.error(&format!(
                "value reference {value_reference} is unknown (allowed: the valueReferences of \
                 modelDescription.xml)"
            ))),
        }
    }

    /// Brings the outputs up to date before one is read in initialization mode.
    fn before_get(&mut self, variable: &Variable) -> Result<(), Status> {
        if variable.causality == Causality::Output
            && self.state.machine == MachineState::InitializationMode
            && !self.state.initial_outputs_current
        {
            let status = self.initialize_outputs();
            if status > Status::Warning {
                return Err(status);
            }
        }
        Ok(())
    }

    /// fmi2GetReal for one value reference.
    pub fn get_real(&mut self, value_reference: u32) -> Result<f64, Status> {
        let v = self.variable(value_reference, ValueType::Real)?;
        self.before_get(v)?;
        Ok(self.state.real(v.id))
    }

    /// fmi2GetInteger (integers and enumerations) for one value reference.
    pub fn get_integer(&mut self, value_reference: u32) -> Result<i32, Status> {
        let v = self.variable(value_reference, ValueType::Integer)?;
        self.before_get(v)?;
        Ok(self.state.integer(v.id))
    }

    /// fmi2GetBoolean for one value reference.
    pub fn get_boolean(&mut self, value_reference: u32) -> Result<bool, Status> {
        let v = self.variable(value_reference, ValueType::Boolean)?;
        self.before_get(v)?;
        Ok(self.state.boolean(v.id))
    }

    /// fmi2GetString for one value reference.
    pub fn get_string(&mut self, value_reference: u32) -> Result<String, Status> {
        let v = self.variable(value_reference, ValueType::String)?;
        self.before_get(v)?;
        Ok(self.state.string(v.id).to_string())
    }

    /// Whether `variable` may be set now; logs why not.
    fn check_settable(&self, variable: &Variable) -> Result<(), Status> {
        if may_set(variable, self.state.machine) {
            return Ok(());
        }
        let why = match (variable.causality, self.state.machine) {
            (Causality::Output, _) => "it is an output".to_string(),
            (Causality::Parameter, MachineState::StepComplete) => {
                "it is a fixed parameter and initialization has ended".to_string()
            }
            (_, state) => format!("nothing may be set in state {state:?}"),
        };
        Err(self.error(&format!("{} cannot be set: {why}", variable.name)))
    }

    fn store(&mut self, id: VarId, value: Value) {
        self.state.values[id.index()] = value;
        if self.state.machine != MachineState::StepComplete {
            self.state.initial_outputs_current = false;
        }
    }

    /// fmi2SetReal for one value reference; a bad value is not taken.
    pub fn set_real(&mut self, value_reference: u32, value: f64) -> Status {
        let v = match self.variable(value_reference, ValueType::Real) {
            Ok(v) => v,
            Err(s) => return s,
        };
        if let Err(s) = self.check_settable(v) {
            return s;
        }
        if v.id == VarId::CablePayedOut && self.system_for_checks().is_none() {
            // The drum of a named system file is checked here, as the contract says: read the
            // file now. A file that cannot be read is reported at exit-initialization, and
            // until then the cable is checked loosely.
            let _ = self.ensure_solver();
        }
        if let Err(message) = self.check_real(v, value) {
            return self.error(&message);
        }
        self.store(v.id, Value::Real(value));
        Status::Ok
    }

    /// fmi2SetInteger (integers and enumerations) for one value reference.
    pub fn set_integer(&mut self, value_reference: u32, value: i32) -> Status {
        let v = match self.variable(value_reference, ValueType::Integer) {
            Ok(v) => v,
            Err(s) => return s,
        };
        if let Err(s) = self.check_settable(v) {
            return s;
        }
        if let Some(choice) = v.choice
            && !choice.contains(value)
        {
            return self.error(&out_of_range(v, value, &choice.allowed()));
        }
        self.store(v.id, Value::Integer(value));
        Status::Ok
    }

    /// fmi2SetBoolean for one value reference.
    pub fn set_boolean(&mut self, value_reference: u32, value: bool) -> Status {
        let v = match self.variable(value_reference, ValueType::Boolean) {
            Ok(v) => v,
            Err(s) => return s,
        };
        if let Err(s) = self.check_settable(v) {
            return s;
        }
        self.store(v.id, Value::Boolean(value));
        Status::Ok
    }

    /// fmi2SetString for one value reference.
    pub fn set_string(&mut self, value_reference: u32, value: &str) -> Status {
        let v = match self.variable(value_reference, ValueType::String) {
            Ok(v) => v,
            Err(s) => return s,
        };
        if let Err(s) = self.check_settable(v) {
            return s;
        }
        self.store(v.id, Value::String(value.to_string()));
        Status::Ok
    }

    /// The system the range checks use now: the built one if it is current, the built-in
    /// one while `systemFile` is "", and none while a file is named but not yet read.
    fn system_for_checks(&self) -> Option<&TowedSystem> {
        match &self.solver {
            Some((key, solver)) if key.system_file == self.state.string(VarId::SystemFile) => {
                Some(solver.system())
            }
            _ if self.state.string(VarId::SystemFile).is_empty() => Some(&self.default_system),
            _ => None,
        }
    }

    /// The range check of a Real about to be set.
    fn check_real(&self, v: &Variable, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(out_of_range(
                v,
                value,
                "of finite numbers; the value was not taken",
            ));
        }
        match v.id {
            VarId::ShipSpeed if value < 0.0 => Err(out_of_range(v, value, "[0, inf) m/s")),
            VarId::CablePayedOut => self.check_cable_payed_out(value),
            VarId::ShipLength if value <= 0.0 => Err(out_of_range(v, value, "(0, inf) m")),
            VarId::WaterTemperature
                if !(MINIMUM_TEMPERATURE..=MAXIMUM_TEMPERATURE).contains(&value) =>
            {
                Err(out_of_range(
                    v,
                    value,
                    &format!(
                        "[{MINIMUM_TEMPERATURE}, {MAXIMUM_TEMPERATURE}] K (-2 to 40 deg C, the \
                         seawater density formula's range)"
                    ),
                ))
            }
            _ => Ok(()),
        }
    }

    /// `cablePayedOut` must leave a positive scope and fit on the drum: (drum_to_water,
    /// cable length + drum_to_water] of the system known now.
    fn check_cable_payed_out(&self, value: f64) -> Result<(), String> {
        let v = VarId::CablePayedOut.variable();
        match self.system_for_checks() {
            Some(system) => {
                let low = system.ship.drum_to_water;
                let high = system.max_cable_payed_out();
                if value > low && value <= high {
                    Ok(())
                } else {
                    Err(out_of_range(
                        v,
                        value,
                        &format!(
                            "({low}, {high}] m (scope = cablePayedOut - {low} m must be > 0, \
                             and at most the {} m of cable on the drum)",
                            high - low
                        ),
                    ))
                }
            }
            None if value > 0.0 => Ok(()),
            None => Err(out_of_range(v, value, "(0, inf) m")),
        }
    }

    /// The path `systemFile` names: absolute, or relative to the resources directory.
    fn resolve(&self, file: &str) -> PathBuf {
        let path = Path::new(file);
        match &self.resource_dir {
            Some(dir) if path.is_relative() => dir.join(path),
            _ => path.to_path_buf(),
        }
    }

    /// Builds the solver for the current fixed parameters unless it is built already.
    fn ensure_solver(&mut self) -> Result<(), String> {
        let (file, length, temperature) = (
            self.state.string(VarId::SystemFile),
            self.state.real(VarId::ShipLength).to_bits(),
            self.state.real(VarId::WaterTemperature).to_bits(),
        );
        // Checked every step: compare in place, without building a key.
        if self.solver.as_ref().is_some_and(|(k, _)| {
            k.system_file == file && k.ship_length == length && k.water_temperature == temperature
        }) {
            return Ok(());
        }
        self.metamodel = None;
        self.dynamic_model = None;
        let key = SystemKey {
            system_file: self.state.string(VarId::SystemFile).to_string(),
            ship_length: self.state.real(VarId::ShipLength).to_bits(),
            water_temperature: self.state.real(VarId::WaterTemperature).to_bits(),
        };
        if self.solver.as_ref().is_some_and(|(k, _)| *k == key) {
            return Ok(());
        }
        let system = if key.system_file.is_empty() {
            TowedSystem::default_system()
        } else {
            let path = self.resolve(&key.system_file);
            TowedSystem::from_file(&path).map_err(|e| format!("systemFile: {e}"))?
        };
        let system = system_with_parameters(
            system,
            self.state.real(VarId::ShipLength),
            self.state.real(VarId::WaterTemperature),
        );
        system.validate().map_err(|e| {
            format!(
                "systemFile '{}' with ship.length = {} m and waterTemperature = {} K: {e}",
                key.system_file,
                self.state.real(VarId::ShipLength),
                self.state.real(VarId::WaterTemperature)
            )
        })?;
        self.log(
            Status::Ok,
            LogCategory::Events,
            &format!(
                "system: {} (water density {} kg/m^3)",
                if key.system_file.is_empty() {
                    "built-in default".to_string()
                } else {
                    self.resolve(&key.system_file).display().to_string()
                },
                system.water.density
            ),
        );
        self.solver = Some((key, SteadySolver::new(system)));
        Ok(())
    }

    /// The checks that need the system: mode, system file, metamodel, inputs against the
    /// system.
    fn check_model_ready(&mut self) -> Result<(), String> {
        let mode = self.state.integer(VarId::Mode);
        self.ensure_solver()?;
        if mode == MODE_FAST {
            self.ensure_metamodel()?;
        }
        let speed = self.state.real(VarId::ShipSpeed);
        if speed < 0.0 {
            return Err(out_of_range(
                VarId::ShipSpeed.variable(),
                speed,
                "[0, inf) m/s",
            ));
        }
        self.check_cable_payed_out(self.state.real(VarId::CablePayedOut))
    }

    /// Reads the metamodel `metamodelFile` names (the shipped one for "") and checks it was
    /// fitted for the system in use, unless it is read already.
    fn ensure_metamodel(&mut self) -> Result<(), String> {
        let file = self.state.string(VarId::MetamodelFile);
        let current = self.metamodel.as_ref().filter(|m| m.file_parameter == file);
        let digest = self.state.metamodel_digest;
        if let Some(m) = current {
            return if digest == 0 || digest == m.digest {
                Ok(())
            } else {
                Err(format!(
                    "metamodelFile: {} has changed since this FMU state was saved (digest \
                     {:016x}, the state's {digest:016x})",
                    m.path, m.digest
                ))
            };
        }
        let path = if file.is_empty() {
            match &self.resource_dir {
                Some(dir) => dir.join(SHIPPED_METAMODEL),
                None => {
                    return Err(format!(
                        "metamodelFile = \"\" stands for resources/{SHIPPED_METAMODEL}, but \
                         fmuResourceLocation gave no usable resources directory (allowed: a \
                         file: URI of the unpacked FMU's resources, or set metamodelFile to \
                         an absolute path)"
                    ));
                }
            }
        } else {
            self.resolve(file)
        };
        let shown = path.display().to_string();
        let text = Metamodel::read_text(&path).map_err(|e| format!("metamodelFile: {e}"))?;
        let model =
            Metamodel::from_json(&text, &shown).map_err(|e| format!("metamodelFile: {e}"))?;
        let Some((_, solver)) = &self.solver else {
            return Err("internal: the system is not built before the metamodel".into());
        };
        model.check_system(solver.system(), &shown).map_err(|e| {
            format!(
                "metamodelFile: {e}. The system in use is systemFile '{}' with ship.length = {} m \
                 and waterTemperature = {} K; set those to the values the metamodel was fitted \
                 for, or fit one for this system with `towsim fit --system FILE --ship-length \
                 LENGTH --water-temperature TEMPERATURE -o FILE`",
                self.state.string(VarId::SystemFile),
                self.state.real(VarId::ShipLength),
                self.state.real(VarId::WaterTemperature)
            )
        })?;
        let digest = crate::metamodel::fnv1a(text.as_bytes());
        if self.state.metamodel_digest != 0 && self.state.metamodel_digest != digest {
            return Err(format!(
                "metamodelFile: {shown} is not the metamodel this FMU state was saved with \
                 (digest {digest:016x}, the state's {:016x})",
                self.state.metamodel_digest
            ));
        }
        let envelope = model.envelope();
        self.log(
            Status::Ok,
            LogCategory::Events,
            &format!(
                "metamodel: {shown} (envelope {:?} kn, |r| <= {} deg/s, {:?} ft payed out)",
                envelope.speed_kn, envelope.turn_rate_deg_per_s, envelope.cable_payed_out_ft
            ),
        );
        self.metamodel = Some(Arc::new(LoadedMetamodel {
            file_parameter: file.to_string(),
            path: shown,
            digest,
            speed: (envelope.speed_kn.0 * KNOT, envelope.speed_kn.1 * KNOT),
            turn_rate: envelope.turn_rate_deg_per_s.to_radians(),
            cable_payed_out: (
                envelope.cable_payed_out_ft.0 * FOOT,
                envelope.cable_payed_out_ft.1 * FOOT,
            ),
            model,
        }));
        Ok(())
    }

    fn front_end_settings(&self) -> TurnRateFrontEnd {
        let source = if self.state.integer(VarId::TurnRateSource) == SOURCE_YAW_RATE {
            TurnRateSource::YawRate
        } else {
            TurnRateSource::Heading
        };
        // Fast mode filters with the constants its metamodel file carries.
        let constants = match (&self.metamodel, self.state.integer(VarId::Mode)) {
            (Some(m), MODE_FAST) => m.model.turn_filter,
            _ => TurnFilterConstants::default(),
        };
        TurnRateFrontEnd::new(source, self.state.boolean(VarId::TurnFilter), constants)
    }

    /// One model evaluation at the front end's estimate in the current mode.
    fn evaluate(&mut self, estimate: &TurnRateEstimate) -> Status {
        let mode = self.state.integer(VarId::Mode);
        if mode == MODE_FAST {
            self.evaluate_metamodel(estimate)
        } else if mode == MODE_DYNAMIC {
            self.start_dynamic(estimate.raw_rate)
        } else {
            self.solve_and_apply(estimate)
        }
    }

    /// Initialization: the steady solution for the inputs and parameters as they stand
    /// (straight tow with the heading source: one sample gives no rate).
    fn initialize_outputs(&mut self) -> Status {
        // A new initialization starts a new history: whatever metamodel is read now is the one.
        self.state.metamodel_digest = 0;
        if let Err(message) = self.check_model_ready() {
            return self.error(&message);
        }
        let s = &self.state;
        let mut front_end = self.front_end_settings();
        let estimate = front_end.initialize(
            s.time,
            s.real(VarId::ShipHeading),
            s.real(VarId::ShipYawRate),
            s.real(VarId::ShipSpeed),
        );
        self.state.front_end = front_end;
        self.state.warm = None;
        self.state.has_solution = false;
        self.state.speed_warning_given = false;
        self.state.envelope_warnings_given = [false; 3];
        self.state.dynamic = None;
        self.dynamic_model = None;
        self.state.metamodel_digest = match (&self.metamodel, self.state.integer(VarId::Mode)) {
            (Some(m), MODE_FAST) => m.digest,
            _ => 0,
        };
        for output in variables::VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Output)
        {
            self.state.values[output.id.index()] = Value::from_start(None, output.value_type);
        }
        let status = self.evaluate(&estimate);
        if status <= Status::Warning {
            self.state.initial_outputs_current = true;
        }
        status
    }

    /// fmi2DoStep(t, h): the inputs as set hold over [t, t + h]; the outputs are at t + h.
    pub fn do_step(&mut self, current_communication_point: f64, step_size: f64) -> Status {
        let t = current_communication_point;
        let h = step_size;
        if !(h.is_finite() && h > 0.0) {
            return self.error(&format!(
                "fmi2DoStep: communicationStepSize = {h} s is outside the allowed range (0, inf) s"
            ));
        }
        let last = self.state.time;
        if !t.is_finite() || (t - last).abs() > 1e-9 * last.abs().max(1.0) {
            return self.error(&format!(
                "fmi2DoStep: currentCommunicationPoint = {t} s does not continue the last step, \
                 which ended at {last} s (allowed: {last} s within 1e-9 relative)"
            ));
        }
        if let Err(message) = self.check_model_ready() {
            return self.error(&message);
        }
        if self.state.integer(VarId::Mode) == MODE_DYNAMIC {
            let status = self.step_dynamic(h);
            if status <= Status::Warning {
                self.state.time = t + h;
            }
            return status;
        }
        let scope = self.scope();
        let s = &self.state;
        let (heading, yaw_rate, speed) = (
            s.real(VarId::ShipHeading),
            s.real(VarId::ShipYawRate),
            s.real(VarId::ShipSpeed),
        );
        let estimate = self
            .state
            .front_end
            .step(t, h, heading, yaw_rate, speed, scope);
        let status = self.evaluate(&estimate);
        if status <= Status::Warning {
            self.state.time = t + h;
        }
        status
    }

    /// Immersed scope [m] (the solver is built).
    fn scope(&self) -> f64 {
        let drum_to_water = self
            .solver
            .as_ref()
            .map_or(0.0, |(_, s)| s.system().ship.drum_to_water);
        self.state.real(VarId::CablePayedOut) - drum_to_water
    }

    /// One steady solve at the front end's estimate; sets the outputs, or holds the last good
    /// ones with `status` 1 or 2.
    fn solve_and_apply(&mut self, estimate: &TurnRateEstimate) -> Status {
        let condition = Condition {
            ship_speed: estimate.speed,
            turn_rate: estimate.rate,
            cable_payed_out: self.state.real(VarId::CablePayedOut),
        };
        let Some((_, solver)) = self.solver.as_mut() else {
            return self.error("internal: the steady solver is not built");
        };
        solver.set_warm_start(self.state.warm);
        let result = solver.solve(&condition);
        self.state.warm = solver.warm_start();
        self.state.set_real(VarId::TurnRate, estimate.rate);
        let status = match result {
            Ok(solution) => {
                if self.logs(LogCategory::Solver) {
                    self.log(
                        Status::Ok,
                        LogCategory::Solver,
                        &format!(
                            "t = {} s: solved at {} m/s, {} rad/s, {} m in {} iterations",
                            self.state.time,
                            condition.ship_speed,
                            condition.turn_rate,
                            condition.cable_payed_out,
                            solution.iterations
                        ),
                    );
                }
                match self.apply_outputs(
                    &ModelOutputs::from_solution(&solution),
                    condition.ship_speed,
                ) {
                    Ok(()) => {
                        self.state.has_solution = true;
                        self.state.speed_warning_given = false;
                        self.state.values[VarId::Status.index()] = Value::Integer(STATUS_OK);
                        Status::Ok
                    }
                    Err(message) => self.error(&message),
                }
            }
            Err(SolveError::SpeedTooLow { speed, minimum }) => {
                self.hold_for_low_speed(speed, minimum)
            }
            Err(
                e @ (SolveError::NonConvergence { .. } | SolveError::NoSteadyConfiguration { .. }),
            ) => {
                self.state.values[VarId::Status.index()] = Value::Integer(STATUS_NOT_CONVERGED);
                self.warning(&format!(
                    "steady solve at ship.speed = {} m/s, turnRate = {} rad/s, cablePayedOut = \
                     {} m: {e}; the last good outputs are held (status = 2)",
                    condition.ship_speed, condition.turn_rate, condition.cable_payed_out
                ))
            }
            Err(e @ SolveError::InvalidCondition { .. }) => self.error(&format!(
                "steady solve at ship.speed = {} m/s, turnRate = {} rad/s, cablePayedOut = {} m: \
                 {e}",
                condition.ship_speed, condition.turn_rate, condition.cable_payed_out
            )),
        };
        self.update_body_heading();
        status
    }

    /// The body follows the ship's heading even while the heading difference is held. Not
    /// wrapped: wrapping into [0, 2 pi) would jump by 2 pi wherever the body's heading crosses
    /// north, a jump the ship's heading does not have; this way body.heading jumps only where a
    /// wrapped ship.heading does.
    fn update_body_heading(&mut self) {
        let body_heading =
            self.state.real(VarId::ShipHeading) - self.state.real(VarId::HeadingDifference);
        self.state.set_real(VarId::BodyHeading, body_heading);
    }

    /// Speed below the solver's minimum `minimum` [m/s] (docs/interface.md Sec. 6): the last valid
    /// outputs are held with status 1, and the warning is given once per excursion.
    fn hold_for_low_speed(&mut self, speed: f64, minimum: f64) -> Status {
        self.state.values[VarId::Status.index()] = Value::Integer(STATUS_INPUT_OUT_OF_RANGE);
        if self.state.speed_warning_given {
            Status::Ok
        } else {
            self.state.speed_warning_given = true;
            self.warning(&format!(
                "ship.speed = {speed} m/s is outside the allowed range [{minimum}, inf) m/s for \
                 a towed configuration: the last valid outputs are held (status = 1) until the \
                 speed is back in range"
            ))
        }
    }

    /// Clamps `value` into `[low, high]`; warns (once per excursion) when it is outside.
    /// Returns the clamped value and whether it was outside.
    fn clamp_into_envelope(
        &mut self,
        input: EnvelopeInput,
        value: f64,
        (low, high): (f64, f64),
        what: &str,
        status: &mut Status,
    ) -> (f64, bool) {
        let clamped = value.clamp(low, high);
        let outside = clamped != value;
        let given = &mut self.state.envelope_warnings_given[input as usize];
        if !outside {
            *given = false;
        } else if !*given {
            *given = true;
            let (name, unit, display, factor) = match input {
                EnvelopeInput::Speed => ("ship.speed", "m/s", "kn", 1.0 / KNOT),
                EnvelopeInput::TurnRate => {
                    ("turnRate", "rad/s", "deg/s", 180.0 / std::f64::consts::PI)
                }
                EnvelopeInput::CablePayedOut => ("cablePayedOut", "m", "ft", 1.0 / FOOT),
            };
            *status = self.warning(&format!(
                "{name} = {value} {unit}{what} is outside the metamodel's envelope [{low}, {high}] \
                 {unit} ({} to {} {display}): clamped to {clamped} {unit} (status = 1) until it \
                 is back inside",
                low * factor,
                high * factor
            ));
        }
        (clamped, outside)
    }

    /// Fast mode: the metamodel at the front end's estimate, inputs clamped into its
    /// envelope; sets the outputs, or holds them below the solver's minimum speed.
    fn evaluate_metamodel(&mut self, estimate: &TurnRateEstimate) -> Status {
        let (Some(metamodel), Some((_, solver))) = (self.metamodel.clone(), &self.solver) else {
            return self.error("internal: the metamodel is not loaded");
        };
        let minimum = solver.options().minimum_speed;
        if estimate.speed < minimum {
            self.state.set_real(VarId::TurnRate, estimate.rate);
            let status = self.hold_for_low_speed(estimate.speed, minimum);
            self.update_body_heading();
            return status;
        }
        self.state.speed_warning_given = false;
        let m = &*metamodel;
        let mut status = Status::Ok;
        let rate_note = match (self.state.front_end.source, self.state.front_end.filter_on) {
            (TurnRateSource::Heading, true) => " (from ship.heading, filtered)",
            (TurnRateSource::Heading, false) => " (from ship.heading)",
            (TurnRateSource::YawRate, true) => " (from ship.yawRate, filtered)",
            (TurnRateSource::YawRate, false) => " (from ship.yawRate)",
        };
        let (speed, speed_out) = self.clamp_into_envelope(
            EnvelopeInput::Speed,
            estimate.speed,
            m.speed,
            " (the mean of the last two samples)",
            &mut status,
        );
        let (rate, rate_out) = self.clamp_into_envelope(
            EnvelopeInput::TurnRate,
            estimate.rate,
            (-m.turn_rate, m.turn_rate),
            rate_note,
            &mut status,
        );
        let (cable, cable_out) = self.clamp_into_envelope(
            EnvelopeInput::CablePayedOut,
            self.state.real(VarId::CablePayedOut),
            m.cable_payed_out,
            "",
            &mut status,
        );
        let model = match self.state.integer(VarId::FastHeadingDifference) {
            FAST_DH_PAPER_DEGREE2 => HeadingDifferenceModel::PaperDegree2,
            FAST_DH_TABLE => HeadingDifferenceModel::Table,
            _ => HeadingDifferenceModel::PaperDegree4,
        };
        let values = m
            .model
            .evaluate(model, speed / KNOT, rate.to_degrees(), cable / FOOT);
        self.state.set_real(VarId::TurnRate, rate);
        // Version C uses the ship's own speed: it is geometry, not the metamodel.
        if let Err(message) =
            self.apply_outputs(&ModelOutputs::from_metamodel(&values), estimate.speed)
        {
            return self.error(&message);
        }
        self.state.has_solution = true;
        let clamped = speed_out || rate_out || cable_out;
        self.state.values[VarId::Status.index()] = Value::Integer(if clamped {
            STATUS_INPUT_OUT_OF_RANGE
        } else {
            STATUS_OK
        });
        self.update_body_heading();
        status
    }

    /// Sets the outputs from the model's, with the Version B and C corrections (docs/physics.md
    /// Sec. 7) at ship speed `speed` [m/s]: the one place every mode sets them. Outputs that
    /// are not all finite are not set (the last good ones are held): the message names them.
    fn apply_outputs(&mut self, solution: &ModelOutputs, speed: f64) -> Result<(), String> {
        let s = &self.state;
        let symmetric = solution.heading_difference;
        let corrections = SeaTrialCorrections {
            static_offset: s.real(VarId::StaticOffset),
            current: s.boolean(VarId::CurrentCorrection).then(|| OceanCurrent {
                speed_difference: s.real(VarId::CurrentSpeedDifference),
                direction: s.real(VarId::CurrentDirection),
            }),
        };
        let corrected = corrections.apply(symmetric, s.real(VarId::ShipHeading), speed);
        let outputs = [
            (VarId::HeadingDifference, corrected),
            (VarId::HeadingDifferenceSymmetric, symmetric),
            (VarId::BodyDepth, solution.body_depth),
            (VarId::BodyTrail, solution.body_trail),
            (VarId::BodyCrossTrail, solution.body_cross_trail),
            (VarId::BodyRoll, solution.body_roll),
            (VarId::BodyPitch, solution.body_pitch),
            (VarId::BodyYaw, solution.body_yaw),
            (VarId::BodySpeed, solution.body_speed),
            (VarId::CableTowpointTension, solution.towpoint_tension),
        ];
        let turn_rate = (VarId::TurnRate, s.real(VarId::TurnRate));
        let bad: Vec<String> = outputs
            .iter()
            .chain([&turn_rate])
            .filter(|(_, value)| !value.is_finite())
            .map(|(id, value)| format!("{} = {value}", id.variable().name))
            .collect();
        if !bad.is_empty() {
            return Err(format!(
                "the model's outputs at t = {} s are not finite ({}); the last good outputs \
                 are held",
                self.state.time,
                bad.join(", ")
            ));
        }
        for (id, value) in outputs {
            self.state.set_real(id, value);
        }
        Ok(())
    }

    /// A copy of the state (fmi2GetFMUstate).
    pub fn get_state(&self) -> ModelState {
        self.state.clone()
    }

    /// Restores a state (fmi2SetFMUstate); the solver is rebuilt on the next step if the
    /// state's fixed parameters differ from the ones it was built for.
    pub fn set_state(&mut self, state: &ModelState) -> Status {
        if state.values.len() != self.state.values.len() {
            return self.error("fmi2SetFMUstate: the state does not belong to this FMU");
        }
        let own = std::mem::replace(&mut self.state, state.clone());
        let running = self.dynamic_model.take();
        match self.check_restored() {
            Ok(model) => {
                // The time-domain model rebuilt from the state (if it has one) runs on.
                self.dynamic_model = model;
                Status::Ok
            }
            Err(message) => {
                self.state = own;
                self.dynamic_model = running;
                self.error(&format!(
                    "fmi2SetFMUstate: the state is not usable: {message}; it was not set"
                ))
            }
        }
    }

    /// The checks of fmi2SetFMUstate for a state from outside (fmi2DeSerializeFMUstate), which
    /// leave this instance's own state as it is.
    pub fn check_state(&mut self, state: &ModelState) -> Result<(), String> {
        if state.values.len() != self.state.values.len() {
            return Err("the state does not belong to this FMU".into());
        }
        let own = std::mem::replace(&mut self.state, state.clone());
        let running = self.dynamic_model.take();
        let result = self.check_restored().map(|_| ());
        self.state = own;
        self.dynamic_model = running;
        result
    }

    /// Checks the state just put in `self.state` as fmi2SetXXX checks each value: every value
    /// in its variable's range (the cable against the system, when it is known), and the
    /// time-domain model's state against the system it is for, which gives the model rebuilt
    /// from it.
    fn check_restored(&mut self) -> Result<Option<DynamicModel>, String> {
        super::fmu_state::check_values(&self.state)?;
        for v in variables::VARIABLES {
            match self.state.values[v.id.index()] {
                Value::Real(x) if v.causality != Causality::Output => self.check_real(v, x)?,
                Value::Integer(i) => {
                    if let Some(choice) = v.choice
                        && !choice.contains(i)
                    {
                        return Err(out_of_range(v, i, &choice.allowed()));
                    }
                    if v.id == VarId::Status && !(STATUS_OK..=STATUS_NOT_CONVERGED).contains(&i) {
                        return Err(out_of_range(
                            v,
                            i,
                            &format!("[{STATUS_OK}, {STATUS_NOT_CONVERGED}]"),
                        ));
                    }
                }
                _ => {}
            }
        }
        let Some(snapshot) = self.state.dynamic.clone() else {
            return Ok(None);
        };
        self.ensure_solver()?;
        let Some((_, solver)) = &self.solver else {
            return Err("internal: the system is not built".into());
        };
        DynamicModel::from_state(
            solver.system(),
            DynamicOptions::default(),
            &snapshot.state,
            snapshot.max_internal_step,
        )
        .map(Some)
        .map_err(|e| format!("dynamic mode: {e}"))
    }

    /// Dynamic mode: starts the time-domain model in the steady configuration of the inputs
    /// as they stand, with the ship turning at `rate` [rad/s] (0 with the heading source: one
    /// sample gives no rate), and sets the outputs from it. Below the steady solver's minimum
    /// speed there is no steady start: the outputs are held with `status` 1
    /// (docs/interface.md Sec. 5.4), and every step tries again until the speed allows a start.
    fn start_dynamic(&mut self, rate: f64) -> Status {
        let s = &self.state;
        let condition = Condition {
            ship_speed: s.real(VarId::ShipSpeed),
            turn_rate: rate,
            cable_payed_out: s.real(VarId::CablePayedOut),
        };
        let heading = s.real(VarId::ShipHeading);
        let Some((_, solver)) = &self.solver else {
            return self.error("internal: the system is not built");
        };
        self.state.set_real(VarId::TurnRate, rate);
        let minimum = solver.options().minimum_speed;
        if condition.ship_speed < minimum {
            let status = self.hold_for_low_speed(condition.ship_speed, minimum);
            self.update_body_heading();
            return status;
        }
        let started = DynamicModel::start(
            solver.system(),
            DynamicOptions::default(),
            &condition,
            heading,
        );
        match started {
            Ok(model) => {
                self.log(
                    Status::Ok,
                    LogCategory::Events,
                    &format!(
                        "dynamic model started at {} m/s, {} rad/s, {} m payed out: {} nodes, \
                         internal step {} s",
                        condition.ship_speed,
                        condition.turn_rate,
                        condition.cable_payed_out,
                        model.node_count(),
                        model.max_internal_step()
                    ),
                );
                self.dynamic_model = Some(model);
                self.apply_dynamic_outputs()
            }
            Err(e) => self.dynamic_failure(e),
        }
    }

    /// Dynamic mode, fmi2DoStep over `h` [s]: advances the time-domain model with the inputs
    /// as set (the ship steered by `ship.heading` or `ship.yawRate` per `turnRateSource`, the
    /// winch following `cablePayedOut`), rebuilding it first from the FMU state if one was
    /// restored. A model that could not start yet tries to start from the inputs now.
    fn step_dynamic(&mut self, h: f64) -> Status {
        if self.dynamic_model.is_none() {
            let Some(snapshot) = &self.state.dynamic else {
                let rate = if self.state.integer(VarId::TurnRateSource) == SOURCE_YAW_RATE {
                    self.state.real(VarId::ShipYawRate)
                } else {
                    0.0
                };
                return self.start_dynamic(rate);
            };
            let Some((_, solver)) = &self.solver else {
                return self.error("internal: the system is not built");
            };
            match DynamicModel::from_state(
                solver.system(),
                DynamicOptions::default(),
                &snapshot.state,
                snapshot.max_internal_step,
            ) {
                Ok(model) => self.dynamic_model = Some(model),
                Err(e) => return self.dynamic_failure(e),
            }
        }
        let s = &self.state;
        let steering = if s.integer(VarId::TurnRateSource) == SOURCE_YAW_RATE {
            Steering::YawRate(s.real(VarId::ShipYawRate))
        } else {
            Steering::Heading(s.real(VarId::ShipHeading))
        };
        let inputs = DynamicInputs {
            ship_speed: s.real(VarId::ShipSpeed),
            steering,
            cable_payed_out: s.real(VarId::CablePayedOut),
        };
        let Some(model) = self.dynamic_model.as_mut() else {
            return self.error("internal: the dynamic model is not built");
        };
        match model.advance(&inputs, h) {
            Ok(()) => self.apply_dynamic_outputs(),
            Err(e) => {
                let part = model.non_finite_part();
                let status = self.dynamic_failure_in(e, part);
                // A model that failed part-way is not continued; the FMU state keeps the last
                // good one.
                self.dynamic_model = None;
                status
            }
        }
    }

    /// Sets the outputs from the running time-domain model and keeps its state in the FMU
    /// state; `turnRate` is the ship's yaw rate the model used.
    fn apply_dynamic_outputs(&mut self) -> Status {
        let Some(model) = &self.dynamic_model else {
            return self.error("internal: the dynamic model is not built");
        };
        let outputs = ModelOutputs::from_dynamic(&model.outputs());
        let rate = model.ship_yaw_rate();
        let snapshot = DynamicSnapshot::of(model);
        self.state.set_real(VarId::TurnRate, rate);
        if let Err(message) = self.apply_outputs(&outputs, self.state.real(VarId::ShipSpeed)) {
            // The model is not continued; the FMU state keeps the last good one.
            self.dynamic_model = None;
            return self.error(&format!("dynamic mode: {message}"));
        }
        self.state.dynamic = Some(snapshot);
        self.state.has_solution = true;
        self.state.speed_warning_given = false;
        self.state.values[VarId::Status.index()] = Value::Integer(STATUS_OK);
        self.update_body_heading();
        Status::Ok
    }

    fn dynamic_failure(&mut self, e: DynamicError) -> Status {
        self.dynamic_failure_in(e, None)
    }

    /// The FMU's answer to a typed error of the time-domain model (docs/interface.md Sec. 6);
    /// `part` says what became non-finite, if that is known.
    fn dynamic_failure_in(&mut self, e: DynamicError, part: Option<String>) -> Status {
        match e {
            DynamicError::InvalidInput {
                name,
                value,
                allowed,
            } => {
                let heading_source = self.state.integer(VarId::TurnRateSource) != SOURCE_YAW_RATE;
                let (variable, unit) = match name {
                    "ship speed [m/s]" => ("ship.speed", "m/s"),
                    "ship heading [rad]" => ("ship.heading", "rad"),
                    "yaw rate [rad/s]" if heading_source => (
                        "the turn rate from ship.heading over the step (the heading change \
                         over communicationStepSize)",
                        "rad/s",
                    ),
                    "yaw rate [rad/s]" => ("ship.yawRate", "rad/s"),
                    "cable payed out [m]" => ("cablePayedOut", "m"),
                    "communication step [s]" => ("communicationStepSize", "s"),
                    other => (other, ""),
                };
                let value = crate::error::shown(value);
                self.error(&format!(
                    "dynamic mode: {variable} = {value} {unit} is outside the allowed range \
                     {allowed} {unit} of the time-domain model"
                ))
            }
            DynamicError::NotFinite { time } => self.error(&format!(
                "dynamic mode: the time-domain model's state became non-finite ({}) at model \
                 time {time} s, in the step from t = {} s; the last good state is kept in the \
                 FMU state",
                part.unwrap_or_else(|| "which part is not known".into()),
                self.state.time
            )),
            DynamicError::Start(SolveError::SpeedTooLow { speed, minimum }) => {
                let status = self.hold_for_low_speed(speed, minimum);
                self.update_body_heading();
                status
            }
            DynamicError::Start(
                e @ (SolveError::NonConvergence { .. } | SolveError::NoSteadyConfiguration { .. }),
            ) => {
                self.state.values[VarId::Status.index()] = Value::Integer(STATUS_NOT_CONVERGED);
                self.update_body_heading();
                self.warning(&format!(
                    "dynamic mode: no steady configuration to start from at ship.speed = {} \
                     m/s, cablePayedOut = {} m: {e}; the last good outputs are held (status = \
                     2) and the next step tries again",
                    self.state.real(VarId::ShipSpeed),
                    self.state.real(VarId::CablePayedOut)
                ))
            }
            e @ (DynamicError::Start(SolveError::InvalidCondition { .. })
            | DynamicError::BadState { .. }) => self.error(&format!("dynamic mode: {e}")),
        }
    }
}

/// The system the FMU uses: `system` (built-in or from `systemFile`) with the FMU's fixed
/// parameters applied, the ship length `ship_length` [m] and the water density scaled to
/// `water_temperature` [K]. A metamodel is valid for exactly this system: its hash
/// ([`crate::metamodel::system_hash`]) covers the overrides, and `towsim fit` applies the same
/// ones (`--ship-length`, `--water-temperature`).
pub fn system_with_parameters(
    mut system: TowedSystem,
    ship_length: f64,
    water_temperature: f64,
) -> TowedSystem {
    system.ship.length = ship_length;
    system.water.density *= density_ratio(water_temperature);
    system
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::variables::SOURCE_HEADING;
    use std::f64::consts::TAU;
    use std::sync::{Arc, Mutex};

    type Messages = Arc<Mutex<Vec<(Status, String, String)>>>;

    fn instance() -> (Instance, Messages) {
        instance_with_logging(false)
    }

    /// An instance whose messages are collected, instantiated with `loggingOn` = `debug`.
    fn instance_with_logging(debug: bool) -> (Instance, Messages) {
        let messages: Messages = Arc::default();
        let sink = messages.clone();
        let logger: LogSink = Box::new(move |status, category, message| {
            sink.lock()
                .unwrap()
                .push((status, category.to_string(), message.to_string()));
        });
        (Instance::new("test", None, Some(logger), debug), messages)
    }

    fn vr(id: VarId) -> u32 {
        id.variable().value_reference
    }

    fn last_message(messages: &Messages) -> String {
        messages
            .lock()
            .unwrap()
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }

    #[test]
    fn start_values_come_from_the_variable_table() {
        let (mut inst, _) = instance();
        assert!(
            (inst.get_real_unchecked(VarId::ShipSpeed) - 15.0 * crate::units::KNOT).abs() < 1e-12
        );
        // docs/interface.md Sec. 2.1: mode starts at fast.
        assert_eq!(inst.state.integer(VarId::Mode), MODE_FAST);
        assert_eq!(inst.state.integer(VarId::TurnRateSource), SOURCE_HEADING);
        assert!(inst.state.boolean(VarId::TurnFilter));
        assert!(!inst.state.boolean(VarId::CurrentCorrection));
        assert_eq!(inst.state.string(VarId::SystemFile), "");
        inst.enter_initialization_mode();
        assert_eq!(inst.get_string(vr(VarId::SystemFile)), Ok(String::new()));
    }

    impl Instance {
        fn get_real_unchecked(&self, id: VarId) -> f64 {
            self.state.real(id)
        }
    }

    #[test]
    fn set_then_get_by_value_reference() {
        let (mut inst, _) = instance();
        inst.enter_initialization_mode();
        assert_eq!(inst.set_real(vr(VarId::ShipSpeed), 5.0), Status::Ok);
        assert_eq!(inst.get_real(vr(VarId::ShipSpeed)), Ok(5.0));
        assert_eq!(inst.set_integer(vr(VarId::TurnRateSource), 2), Status::Ok);
        assert_eq!(inst.get_integer(vr(VarId::TurnRateSource)), Ok(2));
        assert_eq!(
            inst.set_boolean(vr(VarId::CurrentCorrection), true),
            Status::Ok
        );
        assert_eq!(inst.get_boolean(vr(VarId::CurrentCorrection)), Ok(true));
        assert_eq!(
            inst.set_string(vr(VarId::MetamodelFile), "m.toml"),
            Status::Ok
        );
        assert_eq!(
            inst.get_string(vr(VarId::MetamodelFile)),
            Ok("m.toml".into())
        );
    }

    #[test]
    fn unknown_value_reference_and_wrong_type_are_errors_with_messages() {
        let (mut inst, messages) = instance();
        assert_eq!(inst.set_real(9999, 1.0), Status::Error);
        assert!(last_message(&messages).contains("9999"));
        assert_eq!(inst.set_real(vr(VarId::Mode), 1.0), Status::Error);
        assert!(last_message(&messages).contains("mode"));
        inst.enter_initialization_mode();
        assert_eq!(inst.get_integer(vr(VarId::ShipSpeed)), Err(Status::Error));
    }

    #[test]
    fn non_finite_value_is_rejected_and_not_taken() {
        let (mut inst, messages) = instance();
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(inst.set_real(vr(VarId::ShipHeading), bad), Status::Error);
            assert_eq!(inst.state.real(VarId::ShipHeading), 0.0);
        }
        let message = last_message(&messages);
        assert!(
            message.contains("ship.heading") && message.contains("-inf"),
            "{message}"
        );
    }

    #[test]
    fn negative_speed_is_an_error_naming_value_and_range() {
        let (mut inst, messages) = instance();
        assert_eq!(inst.set_real(vr(VarId::ShipSpeed), -1.0), Status::Error);
        let message = last_message(&messages);
        assert!(message.contains("ship.speed = -1 m/s") && message.contains("[0, inf)"));
        assert_eq!(inst.set_real(vr(VarId::ShipSpeed), 0.0), Status::Ok);
    }

    #[test]
    fn cable_payed_out_beyond_the_drum_or_without_scope_is_an_error() {
        let (mut inst, messages) = instance();
        let system = TowedSystem::default_system();
        let max = system.max_cable_payed_out();
        assert_eq!(
            inst.set_real(vr(VarId::CablePayedOut), max + 0.01),
            Status::Error
        );
        assert!(last_message(&messages).contains("cablePayedOut"));
        assert_eq!(inst.set_real(vr(VarId::CablePayedOut), max), Status::Ok);
        let drum = system.ship.drum_to_water;
        assert_eq!(inst.set_real(vr(VarId::CablePayedOut), drum), Status::Error);
        assert!(last_message(&messages).contains("scope"));
    }

    #[test]
    fn cable_payed_out_is_checked_only_loosely_while_a_system_file_cannot_be_read() {
        let (mut inst, _) = instance();
        inst.set_string(vr(VarId::SystemFile), "long.toml");
        assert_eq!(inst.set_real(vr(VarId::CablePayedOut), 1000.0), Status::Ok);
        assert_eq!(inst.set_real(vr(VarId::CablePayedOut), -1.0), Status::Error);
    }

    #[test]
    fn enumeration_outside_its_items_is_an_error() {
        let (mut inst, messages) = instance();
        assert_eq!(inst.set_integer(vr(VarId::Mode), 4), Status::Error);
        let message = last_message(&messages);
        assert!(
            message.contains("mode = 4") && message.contains("accurate = 2"),
            "{message}"
        );
        assert_eq!(
            inst.set_integer(vr(VarId::TurnRateSource), 0),
            Status::Error
        );
    }

    /// An initialised dynamic-mode instance with turn-rate `source` at `yaw_rate` [rad/s],
    /// default speed (15 kn) and cable (520 ft).
    fn dynamic_instance(source: i32, yaw_rate: f64) -> (Instance, Messages) {
        let (mut inst, messages) = instance();
        assert_eq!(inst.set_integer(vr(VarId::Mode), MODE_DYNAMIC), Status::Ok);
        assert_eq!(
            inst.set_integer(vr(VarId::TurnRateSource), source),
            Status::Ok
        );
        assert_eq!(inst.set_real(vr(VarId::ShipYawRate), yaw_rate), Status::Ok);
        inst.enter_initialization_mode();
        assert_eq!(
            inst.exit_initialization_mode(),
            Status::Ok,
            "{}",
            last_message(&messages)
        );
        (inst, messages)
    }

    /// Every output, by its bits.
    fn output_bits(inst: &Instance) -> Vec<u64> {
        variables::VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| match inst.state.values[v.id.index()] {
                Value::Real(x) => x.to_bits(),
                Value::Integer(i) => i as u64,
                _ => 0,
            })
            .collect()
    }

    /// Steps `inst` over `duration` [s] in steps of 0.2 s, turning the heading input at
    /// `rate` [rad/s] (heading source) and setting `ship.yawRate` to it; DH [deg] after each.
    fn run_turn(inst: &mut Instance, duration: f64, rate: f64) -> Vec<(f64, f64)> {
        let h = 0.2;
        let mut out = Vec::new();
        for _ in 0..(duration / h).round() as usize {
            let t = inst.time();
            let heading = inst.state.real(VarId::ShipHeading) + rate * h;
            assert_eq!(inst.set_real(vr(VarId::ShipHeading), heading), Status::Ok);
            assert_eq!(inst.set_real(vr(VarId::ShipYawRate), rate), Status::Ok);
            assert_eq!(inst.do_step(t, h), Status::Ok);
            out.push((
                inst.time(),
                inst.state
                    .real(VarId::HeadingDifferenceSymmetric)
                    .to_degrees(),
            ));
        }
        out
    }

    #[test]
    fn dynamic_mode_initialises_and_constant_inputs_keep_heading_difference_for_a_minute() {
        let rate = 0.5f64.to_radians();
        let (mut inst, _) = dynamic_instance(SOURCE_YAW_RATE, rate);
        let dh0 = inst
            .state
            .real(VarId::HeadingDifferenceSymmetric)
            .to_degrees();
        assert!(dh0 > 0.5, "a starboard turn gives a positive DH, {dh0} deg");
        assert_eq!(inst.state.integer(VarId::Status), STATUS_OK);
        assert_eq!(inst.state.real(VarId::TurnRate), rate);
        // Version B: the offset is added in the same place as in the other modes.
        let offset = inst.state.real(VarId::StaticOffset);
        let dh = inst.state.real(VarId::HeadingDifference);
        assert!((dh - (dh0.to_radians() + offset)).abs() < 1e-15);
        let depth = inst.state.real(VarId::BodyDepth);
        assert!(depth > 10.0 && depth < 100.0, "depth {depth} m");
        assert!(inst.state.real(VarId::BodyTrail) > 50.0);
        assert!(inst.state.real(VarId::CableTowpointTension) > 1e3);
        assert!((inst.state.real(VarId::BodySpeed) - 15.0 * KNOT).abs() < 2.0);
        let history = run_turn(&mut inst, 60.0, rate);
        for (t, dh) in history {
            assert!(
                (dh - dh0).abs() < 0.01,
                "DH {dh} deg at {t} s, {dh0} at the start"
            );
        }
        assert_eq!(inst.state.real(VarId::TurnRate), rate);
        assert!((inst.time() - 60.0).abs() < 1e-9);
    }

    #[test]
    fn dynamic_turn_builds_up_over_scope_over_speed_and_settles_near_accurate_mode() {
        let (mut dynamic, _) = dynamic_instance(SOURCE_HEADING, 0.0);
        let (mut accurate, messages) = instance();
        accurate.set_integer(vr(VarId::Mode), variables::MODE_ACCURATE);
        accurate.enter_initialization_mode();
        assert_eq!(
            accurate.exit_initialization_mode(),
            Status::Ok,
            "{}",
            last_message(&messages)
        );
        let straight = dynamic
            .state
            .real(VarId::HeadingDifferenceSymmetric)
            .to_degrees();
        assert!(straight.abs() < 0.01, "straight tow DH {straight} deg");
        let rate = 1f64.to_radians();
        let history = run_turn(&mut dynamic, 150.0, rate);
        run_turn(&mut accurate, 150.0, rate);
        let last = history.last().unwrap().1;
        let reference = accurate
            .state
            .real(VarId::HeadingDifferenceSymmetric)
            .to_degrees();
        assert!(
            (last - reference).abs() < 0.5,
            "dynamic {last} deg, accurate {reference} deg"
        );
        assert!((dynamic.state.real(VarId::TurnRate) - rate).abs() < 1e-9);
        // 63 % of the change within a few times scope / speed.
        let scope = 510.0 * FOOT;
        let transit = scope / (15.0 * KNOT);
        let t63 = history
            .iter()
            .find(|(_, dh)| *dh >= straight + 0.63 * (last - straight))
            .unwrap()
            .0;
        assert!(
            t63 > 0.2 * transit && t63 < 2.0 * transit,
            "63 % after {t63} s, scope / speed = {transit} s"
        );
        let body = dynamic.state.real(VarId::BodyHeading);
        let ship = dynamic.state.real(VarId::ShipHeading);
        let dh = dynamic.state.real(VarId::HeadingDifference);
        assert!((body - (ship - dh)).abs() < 1e-12);
    }

    #[test]
    fn dynamic_port_and_starboard_turns_mirror() {
        let mut results = Vec::new();
        for rate in [0.8f64.to_radians(), -0.8f64.to_radians()] {
            let (mut inst, _) = dynamic_instance(SOURCE_YAW_RATE, 0.0);
            let history = run_turn(&mut inst, 40.0, rate);
            results.push((
                history,
                inst.state.real(VarId::BodyCrossTrail),
                inst.state.real(VarId::BodyDepth),
            ));
        }
        let (port, starboard) = (&results[1], &results[0]);
        for (p, s) in port.0.iter().zip(&starboard.0) {
            assert!((p.1 + s.1).abs() < 1e-5, "DH {} and {} deg", s.1, p.1);
        }
        assert!(starboard.0.last().unwrap().1 > 1.0);
        assert!((port.1 + starboard.1).abs() < 1e-4);
        assert!((port.2 - starboard.2).abs() < 1e-4);
    }

    #[test]
    fn dynamic_state_restored_into_a_new_instance_steps_bit_identically() {
        let (mut inst, _) = dynamic_instance(SOURCE_HEADING, 0.0);
        run_turn(&mut inst, 10.0, 1f64.to_radians());
        let bytes = super::super::fmu_state::serialize(&inst.get_state());
        let saved = super::super::fmu_state::deserialize(&bytes).unwrap();
        assert_eq!(saved, inst.get_state());
        assert!(saved.dynamic.is_some());
        run_turn(&mut inst, 5.0, 0.5f64.to_radians());
        let expected = output_bits(&inst);
        // A fresh instance that never started a model, and the same one rewound.
        let (mut fresh, _) = instance();
        assert_eq!(fresh.set_state(&saved), Status::Ok);
        run_turn(&mut fresh, 5.0, 0.5f64.to_radians());
        assert_eq!(output_bits(&fresh), expected);
        assert_eq!(inst.set_state(&saved), Status::Ok);
        run_turn(&mut inst, 5.0, 0.5f64.to_radians());
        assert_eq!(output_bits(&inst), expected);
        assert_eq!(inst.get_state(), fresh.get_state());
    }

    #[test]
    fn dynamic_mode_rejects_a_yaw_rate_beyond_the_model_with_value_and_range() {
        let (mut inst, messages) = dynamic_instance(SOURCE_YAW_RATE, 0.0);
        inst.set_real(vr(VarId::ShipYawRate), 0.5);
        assert_eq!(inst.do_step(0.0, 0.2), Status::Error);
        let message = last_message(&messages);
        assert!(
            message.contains("ship.yawRate = 0.5 rad/s") && message.contains("0.1745"),
            "{message}"
        );
        let (mut inst, messages) = dynamic_instance(SOURCE_HEADING, 0.0);
        inst.set_real(vr(VarId::ShipHeading), 1.0);
        assert_eq!(inst.do_step(0.0, 0.2), Status::Error);
        assert!(last_message(&messages).contains("ship.heading"));
    }

    #[test]
    fn dynamic_mode_below_the_minimum_speed_holds_then_starts_when_the_speed_allows() {
        let (mut inst, messages) = instance();
        inst.set_integer(vr(VarId::Mode), MODE_DYNAMIC);
        inst.set_real(vr(VarId::ShipSpeed), 0.0);
        inst.enter_initialization_mode();
        assert_eq!(inst.exit_initialization_mode(), Status::Warning);
        assert!(last_message(&messages).contains("ship.speed = 0"));
        assert_eq!(inst.state.integer(VarId::Status), STATUS_INPUT_OUT_OF_RANGE);
        assert_eq!(inst.do_step(0.0, 0.2), Status::Ok);
        assert_eq!(inst.state.integer(VarId::Status), STATUS_INPUT_OUT_OF_RANGE);
        inst.set_real(vr(VarId::ShipSpeed), 10.0 * KNOT);
        assert_eq!(inst.do_step(0.2, 0.2), Status::Ok);
        assert_eq!(inst.state.integer(VarId::Status), STATUS_OK);
        assert!(inst.state.real(VarId::BodyDepth) > 10.0);
        assert_eq!(inst.do_step(0.4, 0.2), Status::Ok);
    }

    #[test]
    fn running_dynamic_model_goes_on_through_a_stop_and_tows_again() {
        let (mut inst, _) = dynamic_instance(SOURCE_HEADING, 0.0);
        run_turn(&mut inst, 10.0, 0.0);
        let towed_depth = inst.state.real(VarId::BodyDepth);
        inst.set_real(vr(VarId::ShipSpeed), 0.0);
        run_turn(&mut inst, 30.0, 0.0);
        assert_eq!(inst.state.integer(VarId::Status), STATUS_OK);
        let stopped_depth = inst.state.real(VarId::BodyDepth);
        assert!(
            stopped_depth > towed_depth,
            "the body sinks when the ship stops: {towed_depth} m -> {stopped_depth} m"
        );
        inst.set_real(vr(VarId::ShipSpeed), 15.0 * KNOT);
        run_turn(&mut inst, 120.0, 0.0);
        let depth = inst.state.real(VarId::BodyDepth);
        assert!(
            (depth - towed_depth).abs() < 0.01 * towed_depth,
            "{depth} m after towing again, {towed_depth} m before"
        );
    }

    #[test]
    fn missing_system_file_fails_at_exit_initialization_naming_the_file() {
        let (mut inst, messages) = instance();
        inst.set_string(vr(VarId::SystemFile), "/nonexistent/system.toml");
        inst.enter_initialization_mode();
        assert_eq!(inst.exit_initialization_mode(), Status::Error);
        assert!(last_message(&messages).contains("/nonexistent/system.toml"));
    }

    #[test]
    fn invalid_system_file_error_names_line_and_key() {
        let dir = std::env::temp_dir().join(format!("towsim-fmi-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut text = TowedSystem::default_system().to_toml_string();
        text = text.replacen("density = 1025.0", "density = -3.0", 1);
        std::fs::write(dir.join("bad.toml"), &text).unwrap();
        let messages: Messages = Arc::default();
        let sink = messages.clone();
        let logger: LogSink =
            Box::new(move |s, c, m| sink.lock().unwrap().push((s, c.to_string(), m.to_string())));
        let mut inst = Instance::new("t", Some(dir.clone()), Some(logger), false);
        // A relative path is found in the resources directory.
        inst.set_string(vr(VarId::SystemFile), "bad.toml");
        inst.enter_initialization_mode();
        assert_eq!(inst.exit_initialization_mode(), Status::Error);
        let message = last_message(&messages);
        assert!(
            message.contains("bad.toml:") && message.contains("density"),
            "{message}"
        );
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn fixed_parameter_cannot_be_set_after_initialization() {
        let (mut inst, messages) = instance();
        inst.state.machine = MachineState::StepComplete;
        assert_eq!(
            inst.set_boolean(vr(VarId::TurnFilter), false),
            Status::Error
        );
        assert!(last_message(&messages).contains("fixed parameter"));
        assert_eq!(inst.set_real(vr(VarId::StaticOffset), 0.0), Status::Ok);
        assert_eq!(
            inst.set_real(vr(VarId::HeadingDifference), 0.0),
            Status::Error
        );
    }

    #[test]
    fn do_step_rejects_bad_step_sizes_and_discontinuous_times() {
        let (mut inst, messages) = instance();
        inst.state.machine = MachineState::StepComplete;
        assert_eq!(inst.do_step(0.0, 0.0), Status::Error);
        assert!(last_message(&messages).contains("communicationStepSize = 0"));
        assert_eq!(inst.do_step(0.0, -0.2), Status::Error);
        assert_eq!(inst.do_step(0.0, f64::NAN), Status::Error);
        assert_eq!(inst.do_step(1.0, 0.2), Status::Error);
        assert!(last_message(&messages).contains("does not continue"));
    }

    #[test]
    fn reset_returns_to_start_values() {
        let (mut inst, _) = instance();
        inst.set_real(vr(VarId::ShipSpeed), 3.0);
        inst.enter_initialization_mode();
        inst.reset();
        assert_eq!(inst.get_state(), ModelState::start());
    }

    #[test]
    fn debug_logging_is_honoured() {
        let (mut inst, messages) = instance();
        inst.log(Status::Ok, LogCategory::Events, "hidden");
        assert!(messages.lock().unwrap().is_empty());
        assert_eq!(inst.set_debug_logging(true, &["logEvents"]), Status::Ok);
        inst.log(Status::Ok, LogCategory::Events, "shown");
        assert_eq!(last_message(&messages), "shown");
        assert_eq!(inst.set_debug_logging(false, &[]), Status::Ok);
        inst.error("silenced");
        assert_eq!(last_message(&messages), "shown");
    }

    /// The categories of the messages `inst` lets through, one probe message each.
    fn categories_logged(inst: &Instance, messages: &Messages) -> Vec<String> {
        messages.lock().unwrap().clear();
        for category in LogCategory::ALL {
            inst.log(Status::Ok, category, "probe");
        }
        let logged = messages
            .lock()
            .unwrap()
            .iter()
            .map(|m| m.1.clone())
            .collect();
        messages.lock().unwrap().clear();
        logged
    }

    #[test]
    fn debug_logging_on_for_named_categories_lets_only_those_through() {
        // Instantiated with loggingOn = fmi2True (events and solver on), then
        // fmi2SetDebugLogging(fmi2True, {"logEvents"}): FMI 2.0 Sec. 2.1.5, "only debug
        // messages according to the categories argument shall be output".
        let (mut inst, messages) = instance_with_logging(true);
        assert!(categories_logged(&inst, &messages).contains(&"logSolver".to_string()));
        assert_eq!(inst.set_debug_logging(true, &["logEvents"]), Status::Ok);
        assert_eq!(categories_logged(&inst, &messages), ["logEvents"]);
        assert_eq!(
            inst.set_debug_logging(true, &["logSolver", "logStatusError"]),
            Status::Ok
        );
        assert_eq!(
            categories_logged(&inst, &messages),
            ["logStatusError", "logSolver"]
        );
        // Off for named categories: those go off, the others stay.
        assert_eq!(inst.set_debug_logging(false, &["logSolver"]), Status::Ok);
        assert_eq!(categories_logged(&inst, &messages), ["logStatusError"]);
        assert_eq!(inst.set_debug_logging(true, &["logAll"]), Status::Ok);
        assert_eq!(categories_logged(&inst, &messages).len(), 6);
    }

    #[test]
    fn unknown_log_category_is_named_in_a_warning_and_the_known_ones_still_apply() {
        // fmi2SetDebugLogging(fmi2False, {"logStatusError", "<unknown>"}) used to return
        // fmi2Error with no message (switching logStatusError off first silenced it) and left
        // logStatusError as it was.
        let (mut inst, messages) = instance();
        assert_eq!(
            inst.set_debug_logging(false, &["logStatusError", "<unknown>"]),
            Status::Warning
        );
        let all = messages.lock().unwrap().clone();
        assert_eq!(all.len(), 1, "{all:?}");
        let (status, category, message) = &all[0];
        assert_eq!(
            (*status, category.as_str()),
            (Status::Warning, "logStatusWarning")
        );
        assert!(message.contains("'<unknown>'"), "{message}");
        assert!(
            message.contains("logStatusError, logStatusFatal"),
            "{message}"
        );
        let logged = categories_logged(&inst, &messages);
        assert!(!logged.contains(&"logStatusError".to_string()));
        // A call naming only unknown categories changes nothing.
        assert_eq!(inst.set_debug_logging(true, &["logEvent"]), Status::Warning);
        assert_eq!(categories_logged(&inst, &messages), logged);
        // The instance goes on: a warning is not an error state.
        inst.after_call(Status::Warning);
        assert_ne!(inst.machine_state(), MachineState::Error);
    }

    #[test]
    fn body_heading_jumps_only_where_the_ship_heading_does() {
        // A turn from north to either side, with ship.heading wrapped into [0, 360) deg as a
        // compass gives it: body.heading = ship.heading - headingDifference stays continuous
        // through the body's crossing of north (it used to jump by 360 deg there, 95 s into
        // a starboard turn and 60.4 s into a port one), and follows the input's own wrap.
        let h = 0.2;
        for rate in [1f64.to_radians(), -1f64.to_radians()] {
            let (mut inst, _) = instance();
            assert_eq!(
                inst.set_integer(vr(VarId::Mode), variables::MODE_ACCURATE),
                Status::Ok
            );
            inst.enter_initialization_mode();
            assert_eq!(inst.exit_initialization_mode(), Status::Ok);
            // From north in straight tow: the static offset to port, not 355.25 deg.
            let offset = inst.state.real(VarId::StaticOffset);
            let start = inst.state.real(VarId::BodyHeading);
            assert!((start + offset).abs() < 1e-6, "{} deg", start.to_degrees());
            let (mut previous_ship, mut previous_body) = (0.0, start);
            let mut input_wraps = 0;
            for step in 1..=(200.0 / h) as usize {
                let ship = (rate * step as f64 * h).rem_euclid(TAU);
                assert_eq!(inst.set_real(vr(VarId::ShipHeading), ship), Status::Ok);
                assert_eq!(inst.do_step(inst.time(), h), Status::Ok);
                let body = inst.state.real(VarId::BodyHeading);
                let ship_jump = ship - previous_ship;
                let input_jump = if ship_jump.abs() > std::f64::consts::PI {
                    input_wraps += 1;
                    ship_jump.signum() * TAU
                } else {
                    0.0
                };
                let body_change = body - previous_body - input_jump;
                assert!(
                    body_change.abs() < 1f64.to_radians(),
                    "body.heading moved {} deg in one step at t = {} s",
                    body_change.to_degrees(),
                    inst.time()
                );
                (previous_ship, previous_body) = (ship, body);
            }
            // The port turn wraps the input at its first step; the starboard one never does.
            assert_eq!(input_wraps, usize::from(rate < 0.0), "rate {rate}");
        }
    }

    #[test]
    fn cable_beyond_the_drum_of_a_named_system_file_is_refused_when_set() {
        // docs/interface.md Sec. 6: refused when set, not only at initialization.
        let dir = std::env::temp_dir().join(format!("towsim-drum-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut system = TowedSystem::default_system();
        match &mut system.cable {
            crate::system::LineSpec::General { length, .. } => *length = 100.0,
            other => panic!("the default cable is a general line, not {other:?}"),
        }
        let path = dir.join("short.toml");
        std::fs::write(&path, system.to_toml_string()).unwrap();
        let (mut inst, messages) = instance();
        inst.set_string(vr(VarId::SystemFile), path.to_str().unwrap());
        assert_eq!(
            inst.set_real(vr(VarId::CablePayedOut), 150.0),
            Status::Error
        );
        let message = last_message(&messages);
        assert!(message.contains("(3.048, 103.048] m"), "{message}");
        assert_eq!(inst.set_real(vr(VarId::CablePayedOut), 100.0), Status::Ok);
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn first_step_turns_by_the_heading_change_since_initialization_in_every_mode() {
        // A heading set between fmi2ExitInitializationMode and the first fmi2DoStep is reached
        // over that step in every mode, at the rate change / h.
        let metamodel = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("fmu-build/resources")
            .join(SHIPPED_METAMODEL);
        let (change, h) = (0.4f64.to_radians(), 1.0);
        for mode in [MODE_FAST, variables::MODE_ACCURATE, MODE_DYNAMIC] {
            let (mut inst, messages) = instance();
            assert_eq!(inst.set_integer(vr(VarId::Mode), mode), Status::Ok);
            inst.set_string(vr(VarId::MetamodelFile), metamodel.to_str().unwrap());
            inst.set_boolean(vr(VarId::TurnFilter), false);
            inst.enter_initialization_mode();
            assert_eq!(inst.exit_initialization_mode(), Status::Ok);
            assert_eq!(inst.set_real(vr(VarId::ShipHeading), change), Status::Ok);
            assert_eq!(
                inst.do_step(0.0, h),
                Status::Ok,
                "{}",
                last_message(&messages)
            );
            let rate = inst.state.real(VarId::TurnRate);
            assert!(
                (rate - change / h).abs() < 1e-12,
                "mode {mode}: turnRate {rate} rad/s, not {}",
                change / h
            );
            assert!(
                inst.state.real(VarId::HeadingDifference) != 0.0,
                "mode {mode}"
            );
        }
    }

    #[test]
    fn fatal_sticks_until_the_instance_is_freed() {
        let (mut inst, _) = instance();
        inst.after_call(Status::Fatal);
        for call in [Call::Reset, Call::DoStep, Call::SetReal, Call::GetFmuState] {
            assert_eq!(inst.check_call(call, "f"), Err(Status::Fatal), "{call:?}");
            // A refused call does not turn fmi2Fatal into fmi2Error.
            inst.after_call(Status::Error);
            assert_eq!(inst.machine_state(), MachineState::Fatal);
        }
        assert_eq!(
            inst.check_call(Call::FreeInstance, "fmi2FreeInstance"),
            Ok(())
        );
    }

    #[test]
    fn non_finite_outputs_are_refused_and_the_last_good_ones_held() {
        let (mut inst, _) = instance();
        inst.state.set_real(VarId::BodyDepth, 84.0);
        let outputs = ModelOutputs {
            heading_difference: 0.1,
            body_depth: f64::NAN,
            body_trail: 1.0,
            body_cross_trail: 0.0,
            body_roll: 0.0,
            body_pitch: 0.0,
            body_yaw: f64::INFINITY,
            body_speed: 7.0,
            towpoint_tension: 1e4,
        };
        let message = inst.apply_outputs(&outputs, 7.7).unwrap_err();
        assert!(
            message.contains("body.depth = NaN") && message.contains("body.yaw = inf"),
            "{message}"
        );
        assert_eq!(inst.state.real(VarId::BodyDepth), 84.0);
        assert_eq!(inst.state.real(VarId::HeadingDifference), 0.0);
    }

    #[test]
    fn instance_can_move_to_another_thread() {
        fn assert_send<T: Send>() {}
        assert_send::<Instance>();
    }
}
