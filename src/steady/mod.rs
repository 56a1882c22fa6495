//! The accurate steady-state solver (the paper's MASTER, docs/physics.md Secs. 3-5): straight tow
//! and steady turns, the body's equilibrium, the turn-radius matching, and the heading difference.
//!
//! `solution` holds what a solve takes and gives (condition, options, solution, warm start,
//! shapes); `solver` the public solver and its checks; `model` the system set up for one scope
//! (the lines and the body, integrated together); `straight` and `turn` the two kinds of steady
//! motion.

mod model;
mod solution;
mod solver;
mod straight;
mod turn;

pub use solution::{
    Condition, Junction, LineShape, RadiusMethod, SolverOptions, SteadyShape, SteadySolution,
    WarmStart, ship_axes_point,
};
pub use solver::SteadySolver;

/// Slowest turn solved as a turn [rad/s]. Below it (turn radii beyond some 7000 km) the
/// radius-matching tolerance becomes comparable with the lines' sideways offsets, so the turn is
/// solved at this rate and its odd outputs scaled to the rate asked for (even outputs differ
/// from straight tow there by less than a micrometre).
pub const SLOWEST_RESOLVED_TURN_RATE: f64 = 1e-6;

/// Fastest turn accepted [rad/s] (10 deg/s, far beyond any frigate).
pub const MAX_TURN_RATE: f64 = 10.0 * std::f64::consts::PI / 180.0;
