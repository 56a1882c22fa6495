//! Typed errors of the physics. Only the FMI layer maps them to `fmi2Status`.

use std::fmt;

/// Why a steady solution could not be had.
#[derive(Debug, Clone, PartialEq)]
pub enum SolveError {
    /// A condition is outside what the solver accepts.
    InvalidCondition {
        /// Which input, e.g. `ship speed`.
        name: &'static str,
        /// The value received, SI.
        value: f64,
        /// The allowed range, in words.
        allowed: String,
    },
    /// The ship is too slow for a towed configuration.
    SpeedTooLow {
        /// Ship speed received [m/s].
        speed: f64,
        /// The solver's minimum [m/s].
        minimum: f64,
    },
    /// An iteration did not settle.
    NonConvergence {
        /// What was being iterated.
        what: &'static str,
        /// Iterations made.
        iterations: usize,
        /// The residual left [m, N m or N, as `what` says].
        residual: f64,
    },
    /// No steady configuration exists for the condition (e.g. scope too long for the turn).
    NoSteadyConfiguration {
        /// Why.
        reason: String,
        /// The smallest matching residual found [m]; NaN where no radius residual applies.
        residual: f64,
    },
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::InvalidCondition {
                name,
                value,
                allowed,
            } => {
                write!(f, "{name} = {value} is outside the allowed range {allowed}")
            }
            SolveError::SpeedTooLow { speed, minimum } => write!(
                f,
                "ship speed {speed} m/s is below the solver's minimum {minimum} m/s for a towed configuration"
            ),
            SolveError::NonConvergence {
                what,
                iterations,
                residual,
            } => write!(
                f,
                "{what} did not converge after {iterations} iterations (residual {residual:e})"
            ),
            SolveError::NoSteadyConfiguration { reason, residual } if residual.is_nan() => {
                write!(f, "no steady configuration: {reason}")
            }
            SolveError::NoSteadyConfiguration { reason, residual } => {
                write!(
                    f,
                    "no steady configuration: {reason} (residual {residual:e} m)"
                )
            }
        }
    }
}

impl std::error::Error for SolveError {}

/// A number as messages show it: plain where that is short, in exponent form where plain
/// notation would run to hundreds of digits (`5e-324`, `1e308`).
pub fn shown(x: f64) -> String {
    if x == 0.0 || !x.is_finite() || (1e-4..1e16).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}
