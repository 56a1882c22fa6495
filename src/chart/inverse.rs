//! The planner's inverse of the steady solver: the cable payed out that puts the body at a
//! given depth, or a given layback, at a speed and turn rate, found by bracketed root finding
//! on the solver between the shortest scope and the cable on the drum.

use crate::error::SolveError;
use crate::numerics::roots::{RootError, find_root};
use crate::steady::{Condition, SteadySolution, SteadySolver};
use crate::system::TowedSystem;
use std::fmt;

/// The shortest scope the search starts from: a body this close to the tow point is at the
/// surface for any planner's purpose [m].
pub const SHORTEST_SCOPE: f64 = 0.1;

/// The cable found is within this of the cable that gives the target exactly [m].
pub const CABLE_TOLERANCE: f64 = 1e-9;

/// Most steady solves of one search (the bracket's ends, the root finder's, the final solve).
const MAX_EVALUATIONS: usize = 100;

/// Halvings that find the longest cable with a steady turn when the whole cable has none.
const LONGEST_CABLE_HALVINGS: usize = 40;

/// What the cable is to give.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// The body's depth [m].
    Depth(f64),
    /// The body's layback behind the ship's tow point [m].
    Layback(f64),
}

impl Target {
    /// The value asked for [m].
    pub fn value(self) -> f64 {
        match self {
            Target::Depth(v) | Target::Layback(v) => v,
        }
    }

    /// What it is, in words.
    pub fn name(self) -> &'static str {
        match self {
            Target::Depth(_) => "body depth",
            Target::Layback(_) => "body layback",
        }
    }

    /// The solution's value of the target's quantity [m].
    pub fn of(self, solution: &SteadySolution) -> f64 {
        match self {
            Target::Depth(_) => solution.placement.body_depth,
            Target::Layback(_) => solution.placement.body_trail,
        }
    }
}

/// Why no cable gives the target.
#[derive(Debug, Clone, PartialEq)]
pub enum InverseError {
    /// The target is not a positive finite number.
    InvalidTarget {
        /// The target asked for.
        target: Target,
    },
    /// No cable between the shortest scope and the longest solvable cable gives the target.
    Unreachable {
        /// The target asked for.
        target: Target,
        /// The target's quantity at the shortest and at the longest cable [m].
        reachable: (f64, f64),
        /// The shortest and longest cable payed out searched [m].
        cable: (f64, f64),
        /// Whether the longest is the whole cable on the drum (otherwise the longest with a
        /// steady configuration at the turn rate).
        whole_drum: bool,
    },
    /// The steady solver failed at a cable payed out [m].
    Solve {
        /// The cable payed out solved [m].
        cable_payed_out: f64,
        /// The solver's error.
        error: SolveError,
    },
    /// The root finder did not settle.
    NonConvergence {
        /// The best cable payed out found [m].
        cable_payed_out: f64,
        /// The target's residual there [m].
        residual: f64,
        /// Steady solves made.
        evaluations: usize,
    },
}

impl fmt::Display for InverseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InverseError::InvalidTarget { target } => write!(
                f,
                "{} {} m is outside the allowed range (0, inf) m",
                target.name(),
                target.value()
            ),
            InverseError::Unreachable {
                target,
                reachable,
                cable,
                whole_drum,
            } => write!(
                f,
                "{} {} m cannot be had: the reachable range is [{:.3}, {:.3}] m, with {:.3} to \
                 {:.3} m of cable payed out ({})",
                target.name(),
                target.value(),
                reachable.0.min(reachable.1),
                reachable.0.max(reachable.1),
                cable.0,
                cable.1,
                if *whole_drum {
                    "the whole cable on the drum"
                } else {
                    "the longest cable with a steady configuration at this turn rate"
                }
            ),
            InverseError::Solve {
                cable_payed_out,
                error,
            } => write!(f, "at {cable_payed_out} m of cable payed out: {error}"),
            InverseError::NonConvergence {
                cable_payed_out,
                residual,
                evaluations,
            } => write!(
                f,
                "the search for the cable did not converge after {evaluations} steady solves \
                 (best {cable_payed_out} m of cable payed out, residual {residual:e} m)"
            ),
        }
    }
}

impl std::error::Error for InverseError {}

/// The cable found and the steady solution there.
#[derive(Debug, Clone, PartialEq)]
pub struct CableForTarget {
    /// Cable payed out from the drum [m].
    pub cable_payed_out: f64,
    /// The steady solution at that cable (solved forward again).
    pub solution: SteadySolution,
    /// Steady solves the search made.
    pub evaluations: usize,
}

/// The cable payed out that puts the body at `target` at `ship_speed` [m/s] and `turn_rate`
/// [rad/s] (zero: straight tow), within [`CABLE_TOLERANCE`].
pub fn cable_for(
    system: &TowedSystem,
    target: Target,
    ship_speed: f64,
    turn_rate: f64,
) -> Result<CableForTarget, InverseError> {
    let goal = target.value();
    if !(goal.is_finite() && goal > 0.0) {
        return Err(InverseError::InvalidTarget { target });
    }
    let solver = SteadySolver::new(system.clone());
    let mut evaluations = 0;
    let mut solve = |cable_payed_out: f64| -> Result<SteadySolution, InverseError> {
        evaluations += 1;
        solver
            .solve_cold(&Condition {
                ship_speed,
                turn_rate,
                cable_payed_out,
            })
            .map_err(|error| InverseError::Solve {
                cable_payed_out,
                error,
            })
    };
    let drum = system.ship.drum_to_water;
    let max = system.max_cable_payed_out();
    let lower = drum + SHORTEST_SCOPE.min(0.5 * system.cable.length());
    let at_lower = target.of(&solve(lower)?);
    let (upper, at_upper) = match solve(max) {
        Ok(s) => (max, target.of(&s)),
        Err(InverseError::Solve {
            error: SolveError::NoSteadyConfiguration { .. } | SolveError::NonConvergence { .. },
            ..
        }) if turn_rate != 0.0 => {
            // A long scope can have no steady turn: search below the longest that has one.
            let (mut good, mut bad) = (lower, max);
            let mut at_good = at_lower;
            for _ in 0..LONGEST_CABLE_HALVINGS {
                let mid = 0.5 * (good + bad);
                match solve(mid) {
                    Ok(s) => {
                        good = mid;
                        at_good = target.of(&s);
                    }
                    Err(_) => bad = mid,
                }
            }
            (good, at_good)
        }
        Err(e) => return Err(e),
    };
    let (low, high) = (at_lower.min(at_upper), at_lower.max(at_upper));
    if !(low..=high).contains(&goal) {
        return Err(InverseError::Unreachable {
            target,
            reachable: (at_lower, at_upper),
            cable: (lower, upper),
            whole_drum: upper == max,
        });
    }
    // The secant through the bracket's ends is the first guess and its slope.
    let slope = (at_upper - at_lower) / (upper - lower);
    let guess = (lower + (goal - at_lower) / slope).clamp(lower, upper);
    let root = find_root(
        |cable| solve(cable).map(|s| target.of(&s) - goal),
        guess,
        slope,
        lower,
        upper,
        CABLE_TOLERANCE,
        MAX_EVALUATIONS,
    );
    let cable_payed_out = match root {
        Ok(root) => root.x,
        Err(RootError::Function(e)) => return Err(e),
        Err(
            RootError::NoBracket {
                best,
                residual,
                evaluations: n,
            }
            | RootError::NoConvergence {
                x: best,
                residual,
                evaluations: n,
            },
        ) => {
            return Err(InverseError::NonConvergence {
                cable_payed_out: best,
                residual,
                evaluations: n,
            });
        }
    };
    let solution = solve(cable_payed_out)?;
    Ok(CableForTarget {
        cable_payed_out,
        solution,
        evaluations,
    })
}
