//! The steady solver: its public interface, the checks of a condition, and the choice between
//! straight tow and a turn.

use super::model::Model;
use super::turn::tail_start;
use super::{
    Condition, MAX_TURN_RATE, SLOWEST_RESOLVED_TURN_RATE, SolverOptions, SteadyShape,
    SteadySolution, WarmStart,
};
use crate::body::Attitude;
use crate::error::SolveError;
use crate::line::Frame;
use crate::system::TowedSystem;
use nalgebra::Vector3;

/// The steady solver for one towed system. It keeps the last solution as a warm start.
#[derive(Debug, Clone)]
pub struct SteadySolver {
    system: TowedSystem,
    options: SolverOptions,
    warm: Option<WarmStart>,
}

impl SteadySolver {
    /// A solver with the default options.
    pub fn new(system: TowedSystem) -> SteadySolver {
        Self::with_options(system, SolverOptions::default())
    }

    /// A solver with the given options.
    pub fn with_options(system: TowedSystem, options: SolverOptions) -> SteadySolver {
        SteadySolver {
            system,
            options,
            warm: None,
        }
    }

    /// The system solved.
    pub fn system(&self) -> &TowedSystem {
        &self.system
    }

    /// The numerical options.
    pub fn options(&self) -> &SolverOptions {
        &self.options
    }

    /// The warm start the next [`SteadySolver::solve`] will use.
    pub fn warm_start(&self) -> Option<WarmStart> {
        self.warm
    }

    /// Replaces the warm start (e.g. when an FMU state is restored).
    pub fn set_warm_start(&mut self, warm: Option<WarmStart>) {
        self.warm = warm;
    }

    /// Solves from the warm start (if any) and keeps the result as the next warm start.
    pub fn solve(&mut self, condition: &Condition) -> Result<SteadySolution, SolveError> {
        self.solve_with_drift(condition, None)
    }

    /// [`SteadySolver::solve`] with the ship's drift angle `drift` (bow to starboard of its
    /// track) [rad]: a ship model's own instead of the system's formula of the turn rate
    /// (`None`). With a given drift angle a turn slower than [`SLOWEST_RESOLVED_TURN_RATE`] is
    /// solved as straight tow.
    pub fn solve_with_drift(
        &mut self,
        condition: &Condition,
        drift: Option<f64>,
    ) -> Result<SteadySolution, SolveError> {
        let (solution, warm) = self.solve_from(condition, self.warm, drift)?;
        self.warm = Some(warm);
        Ok(solution)
    }

    /// Solves from cold, leaving the warm start alone.
    pub fn solve_cold(&self, condition: &Condition) -> Result<SteadySolution, SolveError> {
        self.solve_from(condition, None, None).map(|(s, _)| s)
    }

    /// Solves from cold and also returns the converged configuration's shape (the lines'
    /// points at the solver's integration steps, the body attitude), for starting a
    /// time-domain model from it. Turns slower than [`SLOWEST_RESOLVED_TURN_RATE`] get the
    /// straight-tow shape.
    pub fn solve_cold_with_shape(
        &self,
        condition: &Condition,
    ) -> Result<(SteadySolution, SteadyShape), SolveError> {
        self.solve_cold_with_shape_and_drift(condition, None)
    }

    /// [`SteadySolver::solve_cold_with_shape`] with the ship's drift angle `drift` [rad] as
    /// [`SteadySolver::solve_with_drift`] takes it.
    pub fn solve_cold_with_shape_and_drift(
        &self,
        condition: &Condition,
        drift: Option<f64>,
    ) -> Result<(SteadySolution, SteadyShape), SolveError> {
        let scope = self.check(condition)?;
        let model = Model::new(&self.system, &self.options, scope, drift);
        let straight = model.straight(condition, Attitude::default())?;
        if condition.turn_rate.abs() < SLOWEST_RESOLVED_TURN_RATE {
            let frame = Frame::Straight {
                speed: condition.ship_speed,
            };
            let shape = model.shape(frame, straight.attitude, &straight.pull, Vector3::zeros())?;
            let solution = if condition.turn_rate == 0.0 || drift.is_some() {
                straight.solution
            } else {
                self.solve_cold(condition)?
            };
            return Ok((solution, shape));
        }
        let warm = straight.cold_warm_start();
        let (solution, _, trial) = model.turn_with_trial(condition, &warm)?;
        let frame = Frame::Turn {
            yaw_rate: condition.turn_rate,
            origin: trial.origin,
        };
        let tail = tail_start(
            condition.turn_rate.signum(),
            trial.body_radius,
            trial.tail_polar_angle,
            trial.tail_radius_offset,
        );
        let shape = model.shape(frame, trial.attitude, &trial.pull, tail)?;
        Ok((solution, shape))
    }

    /// Solves from `warm` (none: cold), leaving the solver's own warm start alone; gives the
    /// solution and the warm start it ends at (for a caller that keeps its own).
    pub fn solve_from(
        &self,
        condition: &Condition,
        warm: Option<WarmStart>,
        drift: Option<f64>,
    ) -> Result<(SteadySolution, WarmStart), SolveError> {
        let scope = self.check(condition)?;
        if let Some(beta) = drift
            && !(beta.is_finite() && beta.abs() <= std::f64::consts::FRAC_PI_2)
        {
            return Err(SolveError::InvalidCondition {
                name: "drift angle [rad]",
                value: beta,
                allowed: "[-pi/2, pi/2]".into(),
            });
        }
        let model = Model::new(&self.system, &self.options, scope, drift);
        let straight_tow = condition.turn_rate == 0.0
            || (drift.is_some() && condition.turn_rate.abs() < SLOWEST_RESOLVED_TURN_RATE);
        if straight_tow {
            let guess = warm
                .map(|w| Attitude {
                    roll: 0.0,
                    pitch: w.attitude[1],
                    yaw: 0.0,
                })
                .unwrap_or_default();
            let straight = model.straight(condition, guess)?;
            let warm_out = WarmStart {
                radius_offset: warm.map_or(f64::NAN, |w| w.radius_offset),
                towpoint_radius: warm.map_or(f64::NAN, |w| w.towpoint_radius),
                attitude: [0.0, straight.attitude.pitch, 0.0],
                tail_radius_offset: warm.map_or(f64::NAN, |w| w.tail_radius_offset),
                tail_polar_angle: warm.map_or(f64::NAN, |w| w.tail_polar_angle),
                turn_sign: 0.0,
                horizontal_scope: straight
                    .solution
                    .placement
                    .body_trail
                    .hypot(straight.solution.placement.body_cross_trail),
                radius_slope: warm.map_or(f64::NAN, |w| w.radius_slope),
            };
            return Ok((straight.solution, warm_out));
        }
        let warm = match warm {
            Some(w) if w.horizontal_scope.is_finite() => w,
            // Cold: the straight-tow solution gives the first guesses.
            _ => model
                .straight(condition, Attitude::default())?
                .cold_warm_start(),
        };
        if condition.turn_rate.abs() >= SLOWEST_RESOLVED_TURN_RATE {
            return model.turn(condition, &warm);
        }
        // Slower turns: solve at the slowest resolved rate and scale what is odd in r.
        let rate = SLOWEST_RESOLVED_TURN_RATE.copysign(condition.turn_rate);
        let (mut s, warm_out) = model.turn(
            &Condition {
                turn_rate: rate,
                ..*condition
            },
            &warm,
        )?;
        let scale = condition.turn_rate / rate;
        s.condition = *condition;
        for odd in [
            &mut s.heading_difference,
            &mut s.drift_angle,
            &mut s.towpoint_lag,
            &mut s.body_lag,
            &mut s.placement.body_yaw,
            &mut s.placement.body_roll,
            &mut s.placement.body_cross_trail,
            &mut s.placement.towpoint_force.y,
        ] {
            *odd *= scale;
        }
        s.placement.array = s.placement.array.scaled_odd(scale);
        s.ship_turn_radius = Some(condition.ship_speed / condition.turn_rate.abs());
        s.body_turn_radius = s.body_turn_radius.map(|r| r / scale);
        Ok((s, warm_out))
    }

    /// Checks a condition; returns the immersed scope [m].
    fn check(&self, c: &Condition) -> Result<f64, SolveError> {
        let finite = |name: &'static str, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(SolveError::InvalidCondition {
                    name,
                    value: v,
                    allowed: "a finite number".into(),
                })
            }
        };
        finite("ship speed [m/s]", c.ship_speed)?;
        finite("turn rate [rad/s]", c.turn_rate)?;
        finite("cable payed out [m]", c.cable_payed_out)?;
        if c.ship_speed < 0.0 {
            return Err(SolveError::InvalidCondition {
                name: "ship speed [m/s]",
                value: c.ship_speed,
                allowed: "[0, inf)".into(),
            });
        }
        if c.ship_speed < self.options.minimum_speed {
            return Err(SolveError::SpeedTooLow {
                speed: c.ship_speed,
                minimum: self.options.minimum_speed,
            });
        }
        if c.turn_rate.abs() > MAX_TURN_RATE {
            return Err(SolveError::InvalidCondition {
                name: "turn rate [rad/s]",
                value: c.turn_rate,
                allowed: format!("[-{MAX_TURN_RATE}, {MAX_TURN_RATE}] (10 deg/s)"),
            });
        }
        let drum = self.system.ship.drum_to_water;
        let scope = c.cable_payed_out - drum;
        let max = self.system.max_cable_payed_out();
        if scope <= 0.0 || c.cable_payed_out > max * (1.0 + 1e-12) {
            return Err(SolveError::InvalidCondition {
                name: "cable payed out [m]",
                value: c.cable_payed_out,
                allowed: format!(
                    "({drum}, {max}] (drum-to-water length, cable on the drum + drum-to-water)"
                ),
            });
        }
        Ok(scope.min(self.system.cable.length()))
    }
}
