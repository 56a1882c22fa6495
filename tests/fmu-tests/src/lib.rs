//! Loading the packaged `TowedSystem.fmu` with the rust-fmi importer, as a tool would: the
//! shared helpers of the integration tests and the demo.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Mutex, Once};

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::{Fmi2Error, Fmi2Res};
use fmi::traits::{FmiImport, FmiInstance, FmiStatus};

pub mod towed_ship;

/// The README's Rust snippet ("Using the FMU"), compiled and run as a doctest of this crate,
/// which has the `fmi` crate (`TOWSIM_FMU` names the packaged FMU: `.cargo/config.toml`).
#[doc = include_str!("../../../README.md")]
#[cfg(doctest)]
pub struct ReadmeSnippets;

/// Value of `mode` for the accurate steady solve each step (docs/interface.md Sec. 2.2; the
/// codes are the simulation core's, `src/simulation/codes.rs`).
pub const MODE_ACCURATE: i32 = towsim::fmi::variables::MODE_ACCURATE;
/// Value of `turnRateSource` taking the turn rate from `ship.heading` samples.
pub const TURN_RATE_FROM_HEADING: i32 = towsim::fmi::variables::SOURCE_HEADING;
/// Value of `turnRateSource` taking the turn rate from `ship.yawRate`.
pub const TURN_RATE_FROM_YAW_RATE: i32 = towsim::fmi::variables::SOURCE_YAW_RATE;

/// The communication step of the production system, and the FMU's default (0.2 s).
pub const STEP: f64 = 0.2;

/// `target/fmu/TowedSystem.fmu` of this workspace, as `cargo xtask fmu` writes it.
pub fn packaged_fmu_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../target/fmu/TowedSystem.fmu")
}

/// An unpacked FMU with its model description, from which instances are made.
pub struct Fmu {
    import: Fmi2Import,
    value_references: HashMap<String, u32>,
}

impl Fmu {
    /// Loads the packaged FMU; panics, saying to run `cargo xtask fmu`, if it is not there.
    pub fn load_packaged() -> Fmu {
        let path = packaged_fmu_path();
        assert!(
            path.exists(),
            "{} is missing: run `cargo xtask fmu` first (or `cargo xtask test`)",
            path.display()
        );
        Fmu::load(path)
    }

    /// Loads the FMU at `path`.
    pub fn load(path: PathBuf) -> Fmu {
        capture_log_messages();
        let import: Fmi2Import = fmi::import::from_path(&path)
            .unwrap_or_else(|error| panic!("cannot import {}: {error}", path.display()));
        let value_references = import
            .model_description()
            .model_variables
            .variables
            .iter()
            .map(|variable| (variable.name.clone(), variable.value_reference))
            .collect();
        Fmu {
            import,
            value_references,
        }
    }

    /// The value reference of the variable `name`; panics if the FMU has no such variable.
    pub fn value_reference(&self, name: &str) -> u32 {
        match self.value_references.get(name) {
            Some(reference) => *reference,
            None => {
                let mut known: Vec<&String> = self.value_references.keys().collect();
                known.sort();
                panic!("the FMU has no variable {name:?}; it has {known:?}")
            }
        }
    }

    /// A new Co-Simulation instance (logging on, so that messages reach [`log_messages`]).
    pub fn instantiate(&self, instance_name: &str) -> Slave<'_> {
        let instance = self
            .import
            .instantiate_cs(instance_name, false, true)
            .unwrap_or_else(|error| panic!("fmi2Instantiate({instance_name}) failed: {error}"));
        Slave {
            fmu: self,
            instance,
            time: 0.0,
        }
    }
}

/// One Co-Simulation instance, addressed by variable names, that keeps its communication time.
pub struct Slave<'fmu> {
    fmu: &'fmu Fmu,
    /// The rust-fmi instance, for calls this wrapper does not cover.
    pub instance: InstanceCS,
    time: f64,
}

/// An FMI call's result as rust-fmi gives it.
pub type FmiResult = Result<Fmi2Res, Fmi2Error>;

impl Slave<'_> {
    /// The name this instance was created with.
    pub fn name(&self) -> &str {
        self.instance.name()
    }

    /// The communication time reached.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Sets the communication time this wrapper continues from, after `fmi2SetFMUstate`
    /// restored a state saved at `time`.
    pub fn rewind(&mut self, time: f64) {
        self.time = time;
    }

    /// `fmi2SetReal` of one variable.
    pub fn set_real(&mut self, name: &str, value: f64) -> FmiResult {
        let reference = self.fmu.value_reference(name);
        self.instance.set_real(&[reference], &[value])
    }

    /// `fmi2SetInteger` of one variable (enumerations are set as integers in FMI 2.0).
    pub fn set_integer(&mut self, name: &str, value: i32) -> FmiResult {
        let reference = self.fmu.value_reference(name);
        self.instance.set_integer(&[reference], &[value])
    }

    /// `fmi2SetBoolean` of one variable.
    pub fn set_boolean(&mut self, name: &str, value: bool) -> FmiResult {
        let reference = self.fmu.value_reference(name);
        self.instance.set_boolean(&[reference], &[value as i32])
    }

    /// `fmi2GetReal` of one variable; panics if the call fails.
    pub fn real(&mut self, name: &str) -> f64 {
        let reference = self.fmu.value_reference(name);
        let mut value = [f64::NAN];
        self.instance
            .get_real(&[reference], &mut value)
            .unwrap_or_else(|error| panic!("fmi2GetReal({name}) failed: {error}"));
        value[0]
    }

    /// `fmi2GetInteger` of one variable; panics if the call fails.
    pub fn integer(&mut self, name: &str) -> i32 {
        let reference = self.fmu.value_reference(name);
        let mut value = [i32::MIN];
        self.instance
            .get_integer(&[reference], &mut value)
            .unwrap_or_else(|error| panic!("fmi2GetInteger({name}) failed: {error}"));
        value[0]
    }

    /// Sets the parameters of an accurate-mode run (before [`Slave::initialize`]).
    pub fn set_accurate_mode(&mut self, turn_rate_source: i32, turn_filter: bool) {
        self.set_integer("mode", MODE_ACCURATE).expect("set mode");
        self.set_integer("turnRateSource", turn_rate_source)
            .expect("set turnRateSource");
        self.set_boolean("turnFilter", turn_filter)
            .expect("set turnFilter");
    }

    /// Sets the trial operating point (15 kn, 520 ft) and initializes an accurate-mode run
    /// with the turn rate from `turn_rate_source` and the filter on or off.
    pub fn start_accurate_trial(&mut self, turn_rate_source: i32, turn_filter: bool) {
        self.set_accurate_mode(turn_rate_source, turn_filter);
        self.set_real("ship.speed", TRIAL_SPEED)
            .expect("set ship.speed");
        self.set_real("cablePayedOut", TRIAL_CABLE_PAYED_OUT)
            .expect("set cablePayedOut");
        self.initialize();
    }

    /// `fmi2SetupExperiment` at t = 0 and `fmi2EnterInitializationMode` (where, unlike right
    /// after instantiation, values can be read: FMI 2.0 Sec. 4.2.4).
    pub fn enter_initialization(&mut self) {
        FmiInstance::enter_initialization_mode(&mut self.instance, None, 0.0, None).unwrap_or_else(
            |error| panic!("{}: entering initialization failed: {error}", self.name()),
        );
    }

    /// `fmi2SetupExperiment` at t = 0, `fmi2EnterInitializationMode`, `fmi2ExitInitializationMode`.
    pub fn initialize(&mut self) {
        self.enter_initialization();
        Common::exit_initialization_mode(&mut self.instance).unwrap_or_else(|error| {
            panic!("{}: exiting initialization failed: {error}", self.name())
        });
        self.time = 0.0;
    }

    /// `fmi2DoStep(time, h)`; the time advances only if the step succeeds.
    pub fn try_step(&mut self, step: f64) -> FmiResult {
        let result = self.instance.do_step(self.time, step, true);
        if result.is_ok() {
            self.time += step;
        }
        result
    }

    /// `fmi2DoStep(time, h)`; panics if it fails.
    pub fn step(&mut self, step: f64) {
        let time = self.time;
        self.try_step(step).unwrap_or_else(|error| {
            panic!(
                "{}: fmi2DoStep({time}, {step}) failed: {error}",
                self.name()
            )
        });
    }

    /// One communication step of `maneuver`: its heading at the current time set, then
    /// `fmi2DoStep` over [`STEP`]; returns the outputs after it.
    pub fn step_through(&mut self, maneuver: &Maneuver) -> Outputs {
        let heading = maneuver.heading(self.time);
        self.set_real("ship.heading", heading)
            .expect("set ship.heading");
        self.step(STEP);
        self.outputs()
    }

    /// `fmi2DeSerializeFMUstate` of `bytes` and `fmi2SetFMUstate` of the result, then the
    /// wrapper's time set to `saved_at` [s], the time the state was saved at.
    pub fn restore_serialized(&mut self, bytes: &[u8], saved_at: f64) {
        let state = self
            .instance
            .deserialize_fmu_state(bytes)
            .expect("fmi2DeSerializeFMUstate");
        self.instance
            .set_fmu_state(&state)
            .ok()
            .expect("fmi2SetFMUstate");
        self.rewind(saved_at);
    }

    /// The outputs the scenarios check.
    pub fn outputs(&mut self) -> Outputs {
        Outputs {
            heading_difference: self.real("headingDifference"),
            heading_difference_symmetric: self.real("headingDifferenceSymmetric"),
            body_heading: self.real("body.heading"),
            turn_rate: self.real("turnRate"),
            body_depth: self.real("body.depth"),
            body_trail: self.real("body.trail"),
            body_cross_trail: self.real("body.crossTrail"),
            body_roll: self.real("body.roll"),
            body_pitch: self.real("body.pitch"),
            body_yaw: self.real("body.yaw"),
            body_speed: self.real("body.speed"),
            towpoint_tension: self.real("cable.towpointTension"),
            status: self.integer("status"),
        }
    }
}

/// The FMU's outputs at one communication point (docs/interface.md Sec. 2.4), SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs {
    pub heading_difference: f64,
    pub heading_difference_symmetric: f64,
    pub body_heading: f64,
    pub turn_rate: f64,
    pub body_depth: f64,
    pub body_trail: f64,
    pub body_cross_trail: f64,
    pub body_roll: f64,
    pub body_pitch: f64,
    pub body_yaw: f64,
    pub body_speed: f64,
    pub towpoint_tension: f64,
    pub status: i32,
}

impl Outputs {
    /// Every real output, for bit-for-bit comparisons.
    pub fn reals(&self) -> [f64; 12] {
        [
            self.heading_difference,
            self.heading_difference_symmetric,
            self.body_heading,
            self.turn_rate,
            self.body_depth,
            self.body_trail,
            self.body_cross_trail,
            self.body_roll,
            self.body_pitch,
            self.body_yaw,
            self.body_speed,
            self.towpoint_tension,
        ]
    }
}

/// A message the FMU sent to its logger.
#[derive(Debug, Clone)]
pub struct LogMessage {
    /// The instance that logged it.
    pub instance: String,
    pub level: log::Level,
    pub text: String,
}

static LOG_MESSAGES: Mutex<Vec<LogMessage>> = Mutex::new(Vec::new());

/// rust-fmi hands every FMU log message to the `log` crate with the instance name as target;
/// this logger keeps them so that tests can check what the FMU said.
struct MessageCollector;

impl log::Log for MessageCollector {
    fn enabled(&self, _metadata: &log::Metadata) -> bool {
        true
    }

    fn log(&self, record: &log::Record) {
        // Only the FMU's messages (rust-fmi's C logger shim); not the importer's own tracing.
        if record.module_path() == Some("logger") {
            LOG_MESSAGES.lock().unwrap().push(LogMessage {
                instance: record.target().to_owned(),
                level: record.level(),
                text: record.args().to_string(),
            });
        }
    }

    fn flush(&self) {}
}

fn capture_log_messages() {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        if log::set_logger(&MessageCollector).is_ok() {
            log::set_max_level(log::LevelFilter::Trace);
        }
    });
}

/// The messages logged so far by the instance `instance_name`.
pub fn log_messages(instance_name: &str) -> Vec<LogMessage> {
    LOG_MESSAGES
        .lock()
        .unwrap()
        .iter()
        .filter(|message| message.instance == instance_name)
        .cloned()
        .collect()
}

/// Degrees to radians.
pub fn rad(degrees: f64) -> f64 {
    degrees.to_radians()
}

/// Radians to degrees.
pub fn deg(radians: f64) -> f64 {
    radians.to_degrees()
}

/// 15 kn, the trials' speed (docs/physics.md Sec. 12), in m/s (7.716667).
pub const TRIAL_SPEED: f64 = 15.0 * towsim::units::KNOT;
/// 520 ft payed out, the trials' cable (docs/physics.md Sec. 12), in m (158.496).
pub const TRIAL_CABLE_PAYED_OUT: f64 = 520.0 * towsim::units::FOOT;

/// The TTF font the plots' text uses (Debian's fonts-dejavu-core, which xtask installs):
/// plotters' `ab_glyph` backend needs the font's bytes, not a system font lookup.
pub const PLOT_FONT: &str = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// Registers [`PLOT_FONT`] as plotters' "sans-serif" (once per process).
pub fn register_plot_font() -> anyhow::Result<()> {
    use anyhow::Context;
    static REGISTERED: std::sync::OnceLock<Result<(), String>> = std::sync::OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            let bytes = std::fs::read(PLOT_FONT)
                .with_context(|| format!("reading {PLOT_FONT} (Debian package fonts-dejavu-core)"))
                .map_err(|error| format!("{error:#}"))?;
            // plotters keeps the font for the life of the process.
            let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
            plotters::style::register_font("sans-serif", plotters::style::FontStyle::Normal, bytes)
                .map_err(|_| format!("{PLOT_FONT} is not a valid TrueType font"))
        })
        .clone()
        .map_err(anyhow::Error::msg)
}

/// A maneuver as legs of constant yaw rate, starting on heading 0 at t = 0.
#[derive(Debug, Clone)]
pub struct Maneuver {
    /// (duration [s], yaw rate [rad/s]) of each leg, in order.
    pub legs: Vec<(f64, f64)>,
    /// Heading at t = 0 [rad].
    pub initial_heading: f64,
}

impl Maneuver {
    /// Total duration [s].
    pub fn duration(&self) -> f64 {
        self.legs.iter().map(|(duration, _)| duration).sum()
    }

    /// Yaw rate at `time` [rad/s] (a leg's own rate from its start; the last leg's after the end).
    pub fn yaw_rate(&self, time: f64) -> f64 {
        let mut start = 0.0;
        for &(duration, rate) in &self.legs {
            if time < start + duration {
                return rate;
            }
            start += duration;
        }
        self.legs.last().map_or(0.0, |&(_, rate)| rate)
    }

    /// Heading at `time`, unwrapped (continuous) [rad]: the integral of the yaw rate.
    pub fn heading(&self, time: f64) -> f64 {
        let mut heading = self.initial_heading;
        let mut start = 0.0;
        for &(duration, rate) in &self.legs {
            let in_leg = (time - start).clamp(0.0, duration);
            heading += rate * in_leg;
            start += duration;
        }
        if time > start {
            heading += self.legs.last().map_or(0.0, |&(_, rate)| rate) * (time - start);
        }
        heading
    }
}
