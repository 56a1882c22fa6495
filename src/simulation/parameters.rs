//! The simulation's parameters: what is fixed for a run (the mode, the system and metamodel
//! files, the turn-rate front end's set-up, the system's overrides) and the two tunable
//! sea-trial corrections. SI: lengths [m], angles [rad], temperatures [K].

pub use crate::metamodel::HeadingDifferenceModel;
use crate::turn_rate::TurnRateSource;
use crate::units::FOOT;

/// How the towed system is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// The QUICKTOW metamodel behind the turn-rate filter.
    Fast,
    /// A steady-state solve every step.
    Accurate,
    /// The time-domain model.
    Dynamic,
}

/// Where the ship's drift angle (its bow's angle to starboard of its track) comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DriftAngleSource {
    /// The system's empirical formula of the turn rate (docs/physics.md Sec. 5).
    Formula,
    /// The ship's own sway velocity, `ship.swayVelocity` (a coupled ship model's).
    SwayVelocity,
}

/// What fast mode does at a step whose speed, turn rate or cable payed out is outside its
/// metamodel's envelope (docs/physics.md Sec. 6.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutsideEnvelope {
    /// Solve that step with the accurate mode's steady solver, warm-started from the last such
    /// step: the outputs are right, only slower (the default).
    Accurate,
    /// Clamp the inputs into the envelope and evaluate the metamodel there (status = 1).
    Clamp,
    /// Refuse the step with an error naming the input, its value and the envelope.
    Error,
}

/// The start values of the parameters (the FMU's start values are these).
pub mod defaults {
    use super::*;

    pub const MODE: Mode = Mode::Fast;
    pub const TURN_RATE_SOURCE: TurnRateSource = TurnRateSource::Heading;
    /// Version B static offset [rad] (4.75 deg).
    pub const STATIC_OFFSET: f64 = 4.75_f64.to_radians();
    pub const CURRENT_CORRECTION: bool = false;
    pub const TURN_FILTER: bool = true;
    /// Ship length of the paper's ship [m] (414.5 ft).
    pub const SHIP_LENGTH: f64 = 414.5 * FOOT;
    /// Water temperature [K] (59 degF, the system file's reference).
    pub const WATER_TEMPERATURE: f64 = crate::seawater::REFERENCE_TEMPERATURE;
    pub const FAST_HEADING_DIFFERENCE: HeadingDifferenceModel =
        HeadingDifferenceModel::PaperDegree4;
    pub const DRIFT_ANGLE_SOURCE: DriftAngleSource = DriftAngleSource::Formula;
    pub const FAST_OUTSIDE_ENVELOPE: OutsideEnvelope = OutsideEnvelope::Accurate;
}

/// The parameters (their interface names in backquotes).
#[derive(Debug, Clone, PartialEq)]
pub struct Parameters {
    /// `mode`.
    pub mode: Mode,
    /// `turnRateSource`: where the turn rate comes from.
    pub turn_rate_source: TurnRateSource,
    /// `systemFile`: a towed-system file, relative paths from the simulation's base directory;
    /// "" for the built-in default system.
    pub system_file: String,
    /// `metamodelFile`: a fitted metamodel (fast mode); "" for the shipped one.
    pub metamodel_file: String,
    /// `staticOffset`: Version B offset added to the heading difference [rad] (tunable).
    pub static_offset: f64,
    /// `currentCorrection`: apply the Version C current correction (tunable).
    pub current_correction: bool,
    /// `turnFilter`: the two-stage turn-rate filter on.
    pub turn_filter: bool,
    /// `ship.length`: overrides the system file's ship length [m].
    pub ship_length: f64,
    /// `waterTemperature`: scales the system's water density [K].
    pub water_temperature: f64,
    /// `fastHeadingDifference`: which metamodel gives fast mode's heading difference.
    pub fast_heading_difference: HeadingDifferenceModel,
    /// `driftAngleSource`: where the ship's drift angle comes from.
    pub drift_angle_source: DriftAngleSource,
    /// `fastOutsideEnvelope`: what fast mode does outside its metamodel's envelope.
    pub fast_outside_envelope: OutsideEnvelope,
    /// `winch.mode`: what the winch is run by.
    pub winch_mode: super::winch::WinchMode,
}

impl Default for Parameters {
    fn default() -> Parameters {
        Parameters {
            mode: defaults::MODE,
            turn_rate_source: defaults::TURN_RATE_SOURCE,
            system_file: String::new(),
            metamodel_file: String::new(),
            static_offset: defaults::STATIC_OFFSET,
            current_correction: defaults::CURRENT_CORRECTION,
            turn_filter: defaults::TURN_FILTER,
            ship_length: defaults::SHIP_LENGTH,
            water_temperature: defaults::WATER_TEMPERATURE,
            fast_heading_difference: defaults::FAST_HEADING_DIFFERENCE,
            drift_angle_source: defaults::DRIFT_ANGLE_SOURCE,
            fast_outside_envelope: defaults::FAST_OUTSIDE_ENVELOPE,
            winch_mode: super::winch::WinchMode::Length,
        }
    }
}
