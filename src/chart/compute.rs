//! A towing chart's numbers: at every speed and cable length, the body's depth, layback and
//! cross-trail, the tension at the tow point and the array's depth, from the steady solver's
//! converged lines; the points the solver has no answer for, with the reason.

use crate::error::SolveError;
use crate::steady::{Condition, SteadyShape, SteadySolution, SteadySolver};
use crate::system::TowedSystem;
use rayon::prelude::*;
use std::fmt;

/// Depths of the array's forward end, middle (by arc length) and aft end [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArrayDepth {
    /// Depth of the forward end (toward the body) [m].
    pub head: f64,
    /// Depth half-way along the array's length [m].
    pub centre: f64,
    /// Depth of the aft end [m].
    pub tail: f64,
}

/// What a chart shows at one speed and cable length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TowingPoint {
    /// Depth of the body's tow point [m].
    pub body_depth: f64,
    /// Layback: distance of the body's tow point aft of the ship's tow point [m].
    pub body_layback: f64,
    /// Distance of the body's tow point to starboard of the ship's centreline [m].
    pub body_cross_trail: f64,
    /// Tension at the ship's tow point [N].
    pub towpoint_tension: f64,
    /// The array's depth; `None` for a system without an array.
    pub array: Option<ArrayDepth>,
}

/// Why a chart point has no value.
#[derive(Debug, Clone, PartialEq)]
pub enum Missing {
    /// The ship is slower than the solver's slowest towed configuration [m/s].
    TooSlow {
        /// The solver's minimum speed [m/s].
        minimum: f64,
    },
    /// No cable is in the water: the cable payed out is within the drum-to-water length [m].
    CableTooShort {
        /// The system's drum-to-water length [m].
        drum_to_water: f64,
    },
    /// The solver found no steady configuration there.
    NoSolution(SolveError),
}

impl fmt::Display for Missing {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Missing::TooSlow { minimum } => write!(
                f,
                "too slow: below the solver's minimum speed of {:.3} kn ({minimum:.4} m/s) for \
                 a towed configuration",
                minimum / crate::units::KNOT
            ),
            Missing::CableTooShort { drum_to_water } => write!(
                f,
                "cable too short: no cable in the water within the drum-to-water length of \
                 {drum_to_water:.4} m"
            ),
            Missing::NoSolution(e) => write!(f, "no solution: {e}"),
        }
    }
}

/// One point of a chart: the condition and what the solver gave there.
#[derive(Debug, Clone, PartialEq)]
pub struct ChartPoint {
    /// Ship speed [m/s].
    pub speed: f64,
    /// Cable payed out [m].
    pub cable_payed_out: f64,
    /// The values, or why there are none.
    pub outcome: Result<TowingPoint, Missing>,
}

/// A towing chart: every speed at every cable length, at one turn rate.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// The system's description.
    pub description: String,
    /// Yaw rate of every point, positive = starboard, zero = straight tow [rad/s].
    pub turn_rate: f64,
    /// Ship speeds, increasing [m/s].
    pub speeds: Vec<f64>,
    /// Cable lengths payed out, increasing, one curve each [m].
    pub cables: Vec<f64>,
    /// Whether the system has an array (whose depth the points then carry).
    pub has_array: bool,
    /// The points, cable by cable and, within a cable, speed by speed.
    pub points: Vec<ChartPoint>,
}

impl Chart {
    /// The points of cable length `cable` (an index into [`Chart::cables`]), speed by speed.
    pub fn curve(&self, cable: usize) -> &[ChartPoint] {
        let n = self.speeds.len();
        &self.points[cable * n..(cable + 1) * n]
    }

    /// The points without a value.
    pub fn missing(&self) -> impl Iterator<Item = &ChartPoint> {
        self.points.iter().filter(|p| p.outcome.is_err())
    }
}

/// What the chart shows of a steady solution and its converged lines (`array`: the index of
/// the array among the trailing lines).
pub fn towing_point(
    solution: &SteadySolution,
    shape: &SteadyShape,
    array: Option<usize>,
) -> TowingPoint {
    // Depths are measured from the cable's top, the ship's tow point at the surface; the
    // steady frame's z is down.
    let surface = shape.cable.position.last().map_or(0.0, |p| p.z);
    let array = array.and_then(|i| shape.trailing.get(i)).map(|line| {
        let length = line.arc_length.last().copied().unwrap_or(0.0);
        let depth = |s: f64| line.position_at(s).z - surface;
        // Each line runs from its aft end (arc length 0) forward.
        ArrayDepth {
            head: depth(length),
            centre: depth(0.5 * length),
            tail: depth(0.0),
        }
    });
    TowingPoint {
        body_depth: solution.placement.body_depth,
        body_layback: solution.placement.body_trail,
        body_cross_trail: solution.placement.body_cross_trail,
        towpoint_tension: solution.placement.towpoint_tension,
        array,
    }
}

/// Solves one chart point; the points below the solver's minimum speed or without cable in the
/// water are [`Missing`] without a solve.
pub fn solve_point(solver: &SteadySolver, condition: &Condition) -> Result<TowingPoint, Missing> {
    let minimum = solver.options().minimum_speed;
    if condition.ship_speed < minimum {
        return Err(Missing::TooSlow { minimum });
    }
    let drum_to_water = solver.system().ship.drum_to_water;
    if condition.cable_payed_out <= drum_to_water {
        return Err(Missing::CableTooShort { drum_to_water });
    }
    let (solution, shape) = solver
        .solve_cold_with_shape(condition)
        .map_err(Missing::NoSolution)?;
    let values = towing_point(&solution, &shape, solver.system().array_index());
    let finite = [
        values.body_depth,
        values.body_layback,
        values.body_cross_trail,
        values.towpoint_tension,
    ]
    .into_iter()
    .chain(values.array.iter().flat_map(|a| [a.head, a.centre, a.tail]))
    .all(f64::is_finite);
    if finite {
        Ok(values)
    } else {
        Err(Missing::NoSolution(SolveError::NoSteadyConfiguration {
            reason: "the solution is not finite".into(),
            residual: f64::NAN,
        }))
    }
}

/// The chart of `system` over `speeds` and `cables` (SI, as [`super::sweep`] gives them) at
/// `turn_rate` [rad/s], its points solved in parallel, each from cold.
pub fn towing_chart(system: &TowedSystem, speeds: &[f64], cables: &[f64], turn_rate: f64) -> Chart {
    let solver = SteadySolver::new(system.clone());
    let conditions: Vec<Condition> = cables
        .iter()
        .flat_map(|&cable_payed_out| {
            speeds.iter().map(move |&ship_speed| Condition {
                ship_speed,
                turn_rate,
                cable_payed_out,
            })
        })
        .collect();
    let points = conditions
        .par_iter()
        .map(|c| ChartPoint {
            speed: c.ship_speed,
            cable_payed_out: c.cable_payed_out,
            outcome: solve_point(&solver, c),
        })
        .collect();
    Chart {
        description: system.description.clone(),
        turn_rate,
        speeds: speeds.to_vec(),
        cables: cables.to_vec(),
        has_array: system.array_index().is_some(),
        points,
    }
}
