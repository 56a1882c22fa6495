//! The accurate steady-state solver (the paper's MASTER, physics.md Secs. 3-5): straight tow and
//! steady turns, the body's equilibrium, the turn-radius matching, and the heading difference.

use crate::error::SolveError;
use crate::system::TowedSystem;

/// The operating condition of one steady solve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Condition {
    /// Ship speed through the water at its centre of gravity [m/s].
    pub ship_speed: f64,
    /// Yaw rate, positive = starboard turn [rad/s]; zero = straight tow.
    pub turn_rate: f64,
    /// Cable payed out from the drum [m]; immersed scope = this - the drum-to-water length.
    pub cable_payed_out: f64,
}

/// How the body's turn radius is matched to the tow point's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RadiusMethod {
    /// Bracketed Brent root finder on the body radius (the default).
    Bracketed,
    /// The paper's fixed-point iteration `Rd(n+1) = Rtp Rd(n) / Rt(n)` (for comparison).
    PaperFixedPoint,
}

/// Numerical settings of the solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverOptions {
    /// Longest RK4 step along a line [m].
    pub max_step: f64,
    /// Turn-radius matching tolerance [m].
    pub radius_tolerance: f64,
    /// Most outer iterations before `NonConvergence`.
    pub max_iterations: usize,
    /// Turn-radius matching method.
    pub radius_method: RadiusMethod,
    /// Slowest ship speed with a towed configuration [m/s].
    pub minimum_speed: f64,
}

impl Default for SolverOptions {
    fn default() -> Self {
        SolverOptions {
            max_step: 2.0,
            radius_tolerance: 1e-6,
            max_iterations: 60,
            radius_method: RadiusMethod::Bracketed,
            // One knot: below it the body hangs under the ship and the drift model is meaningless.
            minimum_speed: crate::units::KNOT,
        }
    }
}

/// Tension where two parts of the system meet.
#[derive(Debug, Clone, PartialEq)]
pub struct Junction {
    /// Where, e.g. `tether/array`.
    pub name: String,
    /// Tension [N].
    pub tension: f64,
}

/// A steady solution.
#[derive(Debug, Clone, PartialEq)]
pub struct SteadySolution {
    /// The condition solved.
    pub condition: Condition,
    /// Ship heading minus body heading, `beta + alpha + eta - psi_b`, signed like the turn [rad].
    pub heading_difference: f64,
    /// Ship drift angle `beta` (bow inside the turn), signed like the turn [rad].
    pub drift_angle: f64,
    /// Polar angle by which the tow point lags the ship's centre of gravity, `alpha` [rad].
    pub towpoint_lag: f64,
    /// Polar angle by which the body lags the tow point, `eta` [rad].
    pub body_lag: f64,
    /// Body yaw relative to its own velocity, bow to starboard positive, `psi_b` [rad].
    pub body_yaw: f64,
    /// Body roll, starboard side down positive [rad].
    pub body_roll: f64,
    /// Body pitch, nose up positive [rad].
    pub body_pitch: f64,
    /// Depth of the body's tow point below the surface [m].
    pub body_depth: f64,
    /// Distance of the body's tow point aft of the ship's tow point, ship axes [m].
    pub body_trail: f64,
    /// Distance of the body's tow point to starboard of the ship's centreline, ship axes [m].
    pub body_cross_trail: f64,
    /// Body speed through the water [m/s].
    pub body_speed: f64,
    /// Turn radius of the body's tow point; `None` in straight tow [m].
    pub body_turn_radius: Option<f64>,
    /// Turn radius of the ship's centre of gravity; `None` in straight tow [m].
    pub ship_turn_radius: Option<f64>,
    /// Tension at the ship's tow point [N].
    pub towpoint_tension: f64,
    /// Tension at the lower end of the faired cable (the body's tow point) [N].
    pub body_tension: f64,
    /// Tensions at the tail junctions, from the body aft [N].
    pub junctions: Vec<Junction>,
    /// Outer (turn-radius) iterations used.
    pub iterations: usize,
}

/// What a solve leaves for the next one nearby: the matched radii and the body's attitude.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WarmStart {
    /// Body radius minus tow-point radius of the last turn [m] (NaN: none yet).
    pub radius_offset: f64,
    /// Body roll, pitch, yaw of the last solve [rad].
    pub attitude: [f64; 3],
    /// Drogue-tail radius minus body radius of the last turn [m].
    pub tail_radius_offset: f64,
    /// Polar position of the drogue tail ahead of the body of the last turn [rad].
    pub tail_polar_angle: f64,
    /// Sign of the last turn (+1, -1; 0 for straight tow).
    pub turn_sign: f64,
}

impl WarmStart {
    /// Number of reals in [`WarmStart::to_array`].
    pub const LEN: usize = 7;

    /// The warm start as reals, for an FMU state.
    pub fn to_array(&self) -> [f64; Self::LEN] {
        [
            self.radius_offset,
            self.attitude[0],
            self.attitude[1],
            self.attitude[2],
            self.tail_radius_offset,
            self.tail_polar_angle,
            self.turn_sign,
        ]
    }

    /// The inverse of [`WarmStart::to_array`]; `None` if `values` has the wrong length.
    pub fn from_array(values: &[f64]) -> Option<WarmStart> {
        let v: [f64; Self::LEN] = values.try_into().ok()?;
        Some(WarmStart {
            radius_offset: v[0],
            attitude: [v[1], v[2], v[3]],
            tail_radius_offset: v[4],
            tail_polar_angle: v[5],
            turn_sign: v[6],
        })
    }
}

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
        let (solution, warm) = self.solve_from(condition, self.warm)?;
        self.warm = Some(warm);
        Ok(solution)
    }

    /// Solves from cold, leaving the warm start alone.
    pub fn solve_cold(&self, condition: &Condition) -> Result<SteadySolution, SolveError> {
        self.solve_from(condition, None).map(|(s, _)| s)
    }

    fn solve_from(
        &self,
        _condition: &Condition,
        _warm: Option<WarmStart>,
    ) -> Result<(SteadySolution, WarmStart), SolveError> {
        todo!("steady solver")
    }
}
