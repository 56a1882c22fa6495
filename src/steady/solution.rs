//! What a steady solve takes and gives: the condition, the solver's options, the solution with
//! its junctions, the warm start a nearby solve starts from, and the lines' shapes.

use crate::body::Attitude;
use crate::line::Frame;
use crate::placement::TowPlacement;
use crate::snapshot::{Reader, SnapshotError, Writer};
use nalgebra::Vector3;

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
            max_step: 4.0,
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
    /// The body's place and attitude, the tow point's tension and force, the array's place.
    pub placement: TowPlacement,
    /// Turn radius of the body's tow point; `None` in straight tow [m].
    pub body_turn_radius: Option<f64>,
    /// Turn radius of the ship's centre of gravity; `None` in straight tow [m].
    pub ship_turn_radius: Option<f64>,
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
    /// Body radius minus tow-point radius of the last turn [m] (NaN: no turn yet).
    pub radius_offset: f64,
    /// Tow-point radius of the last turn [m] (NaN: no turn yet).
    pub towpoint_radius: f64,
    /// Body roll, pitch, yaw of the last solve [rad].
    pub attitude: [f64; 3],
    /// Drogue-tail radius minus body radius of the last turn [m].
    pub tail_radius_offset: f64,
    /// Polar position of the drogue tail ahead of the body of the last turn [rad].
    pub tail_polar_angle: f64,
    /// Sign of the last turn (+1, -1; 0 for straight tow).
    pub turn_sign: f64,
    /// Horizontal distance from the body to the ship's tow point in the last solve [m].
    pub horizontal_scope: f64,
    /// d(cable-top radius)/d(body radius) of the last turn's matching [-] (NaN: unknown).
    pub radius_slope: f64,
}

impl WarmStart {
    /// Number of reals in [`WarmStart::to_array`].
    pub const LEN: usize = 10;

    /// The warm start as reals, for an FMU state.
    pub fn to_array(&self) -> [f64; Self::LEN] {
        [
            self.radius_offset,
            self.towpoint_radius,
            self.attitude[0],
            self.attitude[1],
            self.attitude[2],
            self.tail_radius_offset,
            self.tail_polar_angle,
            self.turn_sign,
            self.horizontal_scope,
            self.radius_slope,
        ]
    }

    /// The inverse of [`WarmStart::to_array`]; `None` if `values` has the wrong length.
    pub fn from_array(values: &[f64]) -> Option<WarmStart> {
        let v: [f64; Self::LEN] = values.try_into().ok()?;
        Some(WarmStart {
            radius_offset: v[0],
            towpoint_radius: v[1],
            attitude: [v[2], v[3], v[4]],
            tail_radius_offset: v[5],
            tail_polar_angle: v[6],
            turn_sign: v[7],
            horizontal_scope: v[8],
            radius_slope: v[9],
        })
    }
}

/// A warm start writes and reads its own part of a saved state.
impl WarmStart {
    /// Writes `warm` (none before the first solve) for a saved state.
    pub fn write_snapshot(warm: Option<&WarmStart>, w: &mut Writer) {
        w.bool(warm.is_some());
        if let Some(warm) = warm {
            w.f64s(&warm.to_array());
        }
    }

    /// Reads what [`WarmStart::write_snapshot`] wrote. Unknown parts of a warm start are
    /// NaN; an infinite one is refused.
    pub fn read_snapshot(r: &mut Reader<'_>) -> Result<Option<WarmStart>, SnapshotError> {
        if !r.bool()? {
            return Ok(None);
        }
        let values = r.f64s("warm start")?;
        let warm = WarmStart::from_array(&values).ok_or_else(|| {
            SnapshotError::Invalid(format!(
                "warm start has {} values (allowed: {})",
                values.len(),
                WarmStart::LEN
            ))
        })?;
        if values.iter().any(|x| x.is_infinite()) {
            return Err(SnapshotError::Invalid(
                "the steady solver's warm start holds an infinite value".into(),
            ));
        }
        Ok(Some(warm))
    }
}

/// The point `q` of a steady frame's local axes (origin at the body's tow point, x along the
/// frame's track or the body's velocity, y to starboard, z down) in the ship's axes of
/// [`crate::tow_shape`] (origin at the ship's tow point on the surface, x aft, y to starboard,
/// z down), for the cable's top at `top` (local) and a ship whose centreline is turned
/// `heading` [rad] to starboard of the local x axis [m].
pub fn ship_axes_point(q: &Vector3<f64>, top: &Vector3<f64>, heading: f64) -> Vector3<f64> {
    let (sin_h, cos_h) = heading.sin_cos();
    let d = q - top;
    Vector3::new(
        -(d.x * cos_h + d.y * sin_h),
        -d.x * sin_h + d.y * cos_h,
        d.z,
    )
}

/// The shape of one line in a steady configuration, from its lower (aft) end toward the ship.
#[derive(Debug, Clone, PartialEq)]
pub struct LineShape {
    /// The line's name.
    pub name: String,
    /// Unstretched arc length from the lower end of each point [m].
    pub arc_length: Vec<f64>,
    /// Position of each point in the steady frame's local axes [m].
    pub position: Vec<Vector3<f64>>,
}

impl LineShape {
    pub(super) fn new(name: &str, length: f64, position: Vec<Vector3<f64>>) -> LineShape {
        let steps = position.len().saturating_sub(1).max(1) as f64;
        LineShape {
            name: name.to_string(),
            arc_length: (0..position.len())
                .map(|i| length * i as f64 / steps)
                .collect(),
            position,
        }
    }

    /// Position at unstretched arc length `s` from the lower end, linear between the solver's
    /// points (clamped to the line) [m].
    pub fn position_at(&self, s: f64) -> Vector3<f64> {
        let n = self.position.len();
        if n == 1 {
            return self.position[0];
        }
        let k = self.arc_length.partition_point(|&a| a <= s).clamp(1, n - 1);
        let (s0, s1) = (self.arc_length[k - 1], self.arc_length[k]);
        let f = ((s - s0) / (s1 - s0)).clamp(0.0, 1.0);
        self.position[k - 1] * (1.0 - f) + self.position[k] * f
    }
}

/// The converged configuration of a steady solve: every line's shape and the body's attitude,
/// in the steady frame with its local origin at the body's tow point (straight tow: x along the
/// ship's track; turn: x along the body's velocity, the turn centre at `-origin`).
#[derive(Debug, Clone, PartialEq)]
pub struct SteadyShape {
    /// The steady frame the shapes are in.
    pub frame: Frame,
    /// Body attitude in that frame [rad].
    pub attitude: Attitude,
    /// The faired cable, from the body up to the ship's tow point [m].
    pub cable: LineShape,
    /// The trailing lines in the system's order (from the body aft), each from its aft end [m].
    pub trailing: Vec<LineShape>,
}
