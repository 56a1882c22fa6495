//! Physical bounds of the metamodel file's values, in the file's units (documented in the
//! README's metamodel section): what a fit of a real towed system can hold.

/// Largest metamodel file read [bytes] (the shipped one takes 200 kB; a 100-point cube of
/// tables some 200 MB, beyond what any fit needs).
pub const MAX_FILE_BYTES: u64 = 32 << 20;
/// Most points of one matrix axis (and accuracy entries).
pub const MAX_AXIS_POINTS: usize = 100;
/// Longest text of a provenance or accuracy string [characters].
pub const MAX_TEXT: usize = 200;
/// Ship speeds of a fit [kn].
pub const SPEED_KN: (f64, f64) = (0.5, 60.0);
/// Turn rates of a fit's matrix [deg/s] (the steady solver's limit is 10 deg/s).
pub const FIT_TURN_RATE_DEG_PER_S: (f64, f64) = (1e-3, 10.0);
/// Turn rates of the tables' grid, which starts at straight tow [deg/s].
pub const TABLE_TURN_RATE_DEG_PER_S: (f64, f64) = (0.0, 10.0);
/// Cable payed out [ft] (10 km of cable and 100 m of drum-to-water are 33,137 ft).
pub const CABLE_PAYED_OUT_FT: (f64, f64) = (1.0, 40_000.0);
/// Drum-to-water length [ft] (the system file's 0 to 100 m).
pub const DRUM_TO_WATER_FT: (f64, f64) = (0.0, 330.0);
/// Highest polynomial degree in scope of the paper form.
pub const MAX_DEGREE: usize = 8;
/// Largest paper-form coefficient (in deg per power of hundreds of feet; a real fit's are
/// below 1e3).
pub const MAX_COEFFICIENT: f64 = 1e6;
/// Each turn-rate filter constant, in transit times: the filter's own range.
pub use crate::turn_rate::FILTER_CONSTANT;
/// Largest recorded error, in any output's unit.
pub const MAX_ERROR: f64 = 1e9;
/// The tables' value ranges and units, in [`super::OUTPUTS`] order.
pub const OUTPUT_RANGES: [((f64, f64), &str); super::OUTPUT_COUNT] = [
    ((-180.0, 180.0), "deg"),
    ((-2e4, 2e4), "m"),
    ((-2e4, 2e4), "m"),
    ((-2e4, 2e4), "m"),
    ((-180.0, 180.0), "deg"),
    ((-180.0, 180.0), "deg"),
    ((-180.0, 180.0), "deg"),
    ((0.0, 100.0), "m/s"),
    ((0.0, 1e9), "N"),
    ((-90.0, 90.0), "deg"),
    ((-180.0, 180.0), "deg"),
    // The array's heading differences, unwrapped along the turn rate (super::WRAPPED_OUTPUTS).
    ((-360.0, 360.0), "deg"),
    ((-360.0, 360.0), "deg"),
    ((-2e4, 2e4), "m"),
    ((-2e4, 2e4), "m"),
    ((-2e4, 2e4), "m"),
    ((-2e4, 2e4), "m"),
    ((-2e4, 2e4), "m"),
    ((-2e4, 2e4), "m"),
];
