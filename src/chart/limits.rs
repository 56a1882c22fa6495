//! What a chart may ask of the solver: speeds up to the fastest any towing ship makes, cable up
//! to the system's drum, turn rates up to the solver's, and few enough points to be solved in
//! seconds and drawn legibly.

use super::sweep::{SweepError, SweepLimits, shown_value};
use crate::steady::MAX_TURN_RATE;
use crate::system::TowedSystem;
use crate::units::KNOT;

/// Fastest ship speed a chart shows (the metamodel's bound too) [m/s].
pub const MAX_SPEED: f64 = 60.0 * KNOT;

/// Most speeds on a chart.
pub const MAX_SPEEDS: usize = 1000;

/// Most cable lengths (curves) on a chart.
pub const MAX_CABLES: usize = 50;

/// Most points (speeds times cable lengths) on a chart.
pub const MAX_POINTS: usize = 10_000;

/// The speeds' limits.
pub fn speed_limits() -> SweepLimits {
    SweepLimits {
        max: MAX_SPEED,
        max_count: MAX_SPEEDS,
    }
}

/// The cable lengths' limits: up to the whole cable on the drum of `system`.
pub fn cable_limits(system: &TowedSystem) -> SweepLimits {
    SweepLimits {
        max: system.max_cable_payed_out(),
        max_count: MAX_CABLES,
    }
}

/// Checks the chart's size, `speeds` times `cables` points, against [`MAX_POINTS`].
pub fn check_size(speeds: usize, cables: usize) -> Result<(), SweepError> {
    let points = speeds.saturating_mul(cables);
    if points > MAX_POINTS {
        return Err(SweepError {
            option: "--speeds and --cable",
            message: format!(
                "{speeds} speeds times {cables} cable lengths give {points} points, more than \
                 the {MAX_POINTS} allowed"
            ),
        });
    }
    Ok(())
}

/// Checks a turn rate [rad/s] given as `text` against the solver's [`MAX_TURN_RATE`].
pub fn check_turn_rate(turn_rate: f64, text: &str) -> Result<(), SweepError> {
    if turn_rate.is_finite() && turn_rate.abs() <= MAX_TURN_RATE {
        return Ok(());
    }
    let max = shown_value(MAX_TURN_RATE.to_degrees());
    Err(SweepError {
        option: "--turn-rate",
        message: format!("{text} is outside the allowed range [-{max}, {max}] deg/s"),
    })
}
