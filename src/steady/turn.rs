//! Steady turns: the trailing lines matched to the body's tail, the body in the turn's flow,
//! the faired cable up to the tow point, and the body radius found so that the cable's top
//! lands on the tow point's radius.

use super::model::{Model, in_ship_axes};
use super::{Condition, Junction, LineShape, RadiusMethod, SteadySolution, WarmStart};
use crate::body::{self, Attitude};
use crate::error::SolveError;
use crate::line::{Frame, LinePoint};
use crate::numerics::roots::{self, RootError};
use crate::placement::TowPlacement;
use crate::ship;
use nalgebra::{Rotation3, Vector3};

/// Most passes of the body/tail coupling before `NonConvergence`.
const MAX_COUPLING_PASSES: usize = 40;

/// Tail position change that ends the body/tail coupling [m].
const COUPLING_TOLERANCE: f64 = 1e-7;

/// Tail-radius matching tolerance [m].
const TAIL_TOLERANCE: f64 = 1e-8;

/// Start of the trailing chain (the free tail) at polar angle `gamma` [rad] ahead of the body
/// and radius `epsilon` [m] outside it, in the turn's local frame with the body at the origin
/// moving along +x and the turn centre to the side `sign` [m].
pub(super) fn tail_start(sign: f64, body_radius: f64, gamma: f64, epsilon: f64) -> Vector3<f64> {
    // Local unit vectors at the body: outward-from-centre is -c_hat; motion is +x.
    let c_hat = Vector3::new(0.0, -sign, 0.0);
    let motion = Vector3::x();
    let half = (0.5 * gamma).sin();
    c_hat * (epsilon * gamma.cos() - 2.0 * body_radius * half * half)
        + motion * ((body_radius + epsilon) * gamma.sin())
}

/// What the trailing lines' matching gives: the tether's pull on the body [N], the junction
/// tensions, and the lines as integrated (from the tail forward) with the chain's top [m].
type MatchedChain = (Vector3<f64>, Vec<Junction>, (Vec<LineShape>, Vector3<f64>));

/// What one turn-radius trial produced.
#[derive(Clone)]
pub(super) struct TurnTrial {
    pub body_radius: f64,
    pub origin: Vector3<f64>,
    pub top: LinePoint,
    pub bottom_tension: f64,
    /// Pull of the cable on the body [N].
    pub pull: Vector3<f64>,
    pub attitude: Attitude,
    pub junctions: Vec<Junction>,
    /// The trailing lines as the last matching integrated them (from the tail forward) and
    /// the chain's top there, for [`Model::place_trailing`] [m].
    pub trailing: (Vec<LineShape>, Vector3<f64>),
    pub tail_radius_offset: f64,
    pub tail_polar_angle: f64,
    pub residual: f64,
}

/// The guesses a turn carries from trial to trial.
struct TurnGuess {
    attitude: Attitude,
    tail_radius_offset: f64,
    tail_polar_angle: f64,
    /// d(top radius)/d(tail radius) of the trailing lines, from the last match.
    tail_slope: f64,
}

impl Model<'_> {
    /// One trial of the body radius `radius_offset` = Rd - Rtp [m]: the body, the trailing
    /// lines matched to the body's tail, and the faired cable; the residual is the cable top's
    /// radius minus the tow point's [m].
    fn turn_trial(
        &self,
        c: &Condition,
        towpoint_radius: f64,
        radius_offset: f64,
        guess: &mut TurnGuess,
    ) -> Result<TurnTrial, SolveError> {
        let sign = c.turn_rate.signum();
        let body_radius = towpoint_radius + radius_offset;
        if body_radius <= 0.0 {
            return Err(SolveError::NoSteadyConfiguration {
                reason: "the body would have to be at the turn centre".into(),
                residual: radius_offset,
            });
        }
        // Body at (0, -sign Rd): it moves along +x, the centre on the inside.
        let origin = Vector3::new(0.0, -sign * body_radius, 0.0);
        let frame = Frame::Turn {
            yaw_rate: c.turn_rate,
            origin,
        };
        let around = self.surroundings(frame);
        let mut attitude = guess.attitude;
        let mut pull = Vector3::zeros();
        let mut junctions = Vec::new();
        let mut trailing = (Vec::new(), Vector3::zeros());
        let mut converged = false;
        let mut change = f64::INFINITY;
        for _ in 0..MAX_COUPLING_PASSES {
            let tail = body::tail_point(&self.system.body, &attitude);
            let tail_force = if self.aft.is_empty() {
                Vector3::zeros()
            } else {
                let (force, j, lines) =
                    self.matched_aft_chain(frame, body_radius, sign, &tail, guess)?;
                junctions = j;
                trailing = lines;
                force
            };
            let eq = body::solve(&self.system.body, &around, &tail_force, attitude)?;
            attitude = eq.attitude;
            pull = eq.cable_pull;
            change = (body::tail_point(&self.system.body, &attitude) - tail).norm();
            if change < COUPLING_TOLERANCE {
                converged = true;
                break;
            }
        }
        if !converged {
            return Err(SolveError::NonConvergence {
                what: "body/trailing-line coupling",
                iterations: MAX_COUPLING_PASSES,
                residual: change,
            });
        }
        guess.attitude = attitude;
        let top = self.cable_top(frame, &pull)?;
        let p = top.position;
        // |O + p|^2 - Rtp^2 without cancellation at large radii.
        let difference = radius_offset * (2.0 * towpoint_radius + radius_offset)
            + 2.0 * (origin.x * p.x + origin.y * p.y)
            + p.x * p.x
            + p.y * p.y;
        let top_radius = (origin.x + p.x).hypot(origin.y + p.y);
        Ok(TurnTrial {
            body_radius,
            origin,
            top,
            bottom_tension: pull.norm(),
            pull,
            attitude,
            junctions,
            trailing,
            tail_radius_offset: guess.tail_radius_offset,
            tail_polar_angle: guess.tail_polar_angle,
            residual: difference / (top_radius + towpoint_radius),
        })
    }

    /// The trailing lines matched so that the top of the foremost reaches the body's tail at
    /// local `tail` [m]; returns the tether's pull on the body [N], the junction tensions, and
    /// the lines as integrated (from the tail forward) with the chain's top there.
    fn matched_aft_chain(
        &self,
        frame: Frame,
        body_radius: f64,
        sign: f64,
        tail: &Vector3<f64>,
        guess: &mut TurnGuess,
    ) -> Result<MatchedChain, SolveError> {
        let origin = Vector3::new(0.0, -sign, 0.0) * body_radius;
        let gamma = guess.tail_polar_angle;
        let start_for = |epsilon: f64| tail_start(sign, body_radius, gamma, epsilon);
        let radius_difference = |p: &Vector3<f64>| {
            // |O + p| - |O + tail| (horizontal) without cancellation.
            let d = 2.0 * (origin.x * (p.x - tail.x) + origin.y * (p.y - tail.y))
                + p.x * p.x
                + p.y * p.y
                - tail.x * tail.x
                - tail.y * tail.y;
            let sum = (origin.x + p.x).hypot(origin.y + p.y)
                + (origin.x + tail.x).hypot(origin.y + tail.y);
            d / sum
        };
        // Each trial's lines are kept: the last one's are the matched chain's shape.
        let mut last: Option<(f64, LinePoint, Vec<Junction>, Vec<LineShape>)> = None;
        let root = roots::find_root(
            |epsilon| {
                let mut lines = Vec::with_capacity(self.aft.len());
                let (top, junctions) =
                    self.aft_chain(frame, start_for(epsilon), Some(&mut lines))?;
                let r = radius_difference(&top.position);
                last = Some((epsilon, top, junctions, lines));
                Ok(r)
            },
            guess.tail_radius_offset,
            guess.tail_slope,
            -body_radius,
            body_radius,
            TAIL_TOLERANCE,
            60,
        )
        .map_err(|e| root_error(e, "trailing-line radius matching"))?;
        let (top, junctions, lines) = match last {
            Some((epsilon, top, junctions, lines)) if epsilon == root.x => (top, junctions, lines),
            _ => {
                let mut lines = Vec::with_capacity(self.aft.len());
                let (top, junctions) =
                    self.aft_chain(frame, start_for(root.x), Some(&mut lines))?;
                (top, junctions, lines)
            }
        };
        guess.tail_radius_offset = root.x;
        if root.slope.is_finite() && root.slope > 0.0 {
            guess.tail_slope = root.slope;
        }
        // Rotate the chain about the turn axis so that its top lands on the tail.
        let a = top.position;
        let cross =
            origin.x * (tail.y - a.y) - origin.y * (tail.x - a.x) + (a.x * tail.y - a.y * tail.x);
        let dot = body_radius * body_radius
            + origin.x * (a.x + tail.x)
            + origin.y * (a.y + tail.y)
            + a.x * tail.x
            + a.y * tail.y;
        let zeta = cross.atan2(dot);
        guess.tail_polar_angle = gamma + sign * zeta;
        let pull_on_chain =
            Rotation3::from_axis_angle(&Vector3::z_axis(), zeta) * top.tension_vector();
        Ok((-pull_on_chain, junctions, (lines, top.position)))
    }

    pub(super) fn turn(
        &self,
        c: &Condition,
        warm: &WarmStart,
    ) -> Result<(SteadySolution, WarmStart), SolveError> {
        self.turn_with_trial(c, warm).map(|(s, w, _)| (s, w))
    }

    /// [`Model::turn`], also returning the matched trial (for the shape).
    pub(super) fn turn_with_trial(
        &self,
        c: &Condition,
        warm: &WarmStart,
    ) -> Result<(SteadySolution, WarmStart, TurnTrial), SolveError> {
        let sign = c.turn_rate.signum();
        let geometry = match self.drift {
            Some(beta) => {
                ship::turn_geometry_with_drift(&self.system.ship, c.ship_speed, c.turn_rate, beta)
            }
            None => ship::turn_geometry(&self.system.ship, c.ship_speed, c.turn_rate),
        };
        let rtp = geometry.towpoint_radius;
        let scope_h = warm.horizontal_scope;
        // Tractrix estimate: the body runs inside on sqrt(Rtp^2 - L^2), but no deeper than half
        // the radius in: a line nearly as long as the radius would put the guess by the turn's
        // centre, where the lines wrap inward, lose their flow and go slack (a branch of no
        // steady tow), and the matching would start there.
        let tractrix_offset = |radius: f64, length: f64| {
            let deepest = -0.5 * radius;
            if length < radius {
                (-length * length / (radius + (radius * radius - length * length).sqrt()))
                    .max(deepest)
            } else {
                deepest
            }
        };
        let mirror = if warm.turn_sign != 0.0 && warm.turn_sign != sign {
            -1.0
        } else {
            1.0
        };
        let radius_offset = if warm.radius_offset.is_finite() && warm.towpoint_radius.is_finite() {
            // The offset scales as 1/R.
            warm.radius_offset * warm.towpoint_radius / rtp
        } else {
            tractrix_offset(rtp, scope_h)
        };
        let body_radius_guess = rtp + radius_offset;
        let aft_length: f64 = self.aft.iter().map(|(l, _)| l.length).sum();
        let (tail_offset, tail_angle) = if warm.tail_radius_offset.is_finite()
            && warm.tail_polar_angle.is_finite()
            && warm.towpoint_radius.is_finite()
        {
            let old_body = warm.towpoint_radius + warm.radius_offset;
            let scale = old_body / body_radius_guess;
            (
                warm.tail_radius_offset * scale,
                warm.tail_polar_angle * scale,
            )
        } else {
            let offset = tractrix_offset(body_radius_guess, aft_length);
            (offset, -(aft_length / body_radius_guess).min(1.0).asin())
        };
        let mut guess = TurnGuess {
            attitude: Attitude {
                roll: mirror * warm.attitude[0],
                pitch: warm.attitude[1],
                yaw: mirror * warm.attitude[2],
            },
            tail_radius_offset: tail_offset,
            tail_polar_angle: tail_angle,
            tail_slope: 1.0,
        };
        let tolerance = self.options.radius_tolerance;
        let mut trials: Vec<TurnTrial> = Vec::new();
        let mut radius_slope = f64::NAN;
        let (root, evaluations) = match self.options.radius_method {
            RadiusMethod::Bracketed => {
                let r = roots::find_root(
                    |offset| {
                        let trial = self.turn_trial(c, rtp, offset, &mut guess)?;
                        let residual = trial.residual;
                        if trials.len() > 2 {
                            trials.remove(0);
                        }
                        trials.push(trial);
                        Ok(residual)
                    },
                    radius_offset,
                    if warm.radius_slope.is_finite() && warm.radius_slope > 0.0 {
                        warm.radius_slope
                    } else {
                        1.0
                    },
                    -rtp * (1.0 - 1e-9),
                    rtp,
                    tolerance,
                    self.options.max_iterations,
                )
                .map_err(|e| root_error(e, "turn-radius matching"))?;
                radius_slope = r.slope;
                (r.x, r.evaluations)
            }
            RadiusMethod::PaperFixedPoint => {
                let mut offset = radius_offset;
                let mut n = 0;
                loop {
                    n += 1;
                    let trial = self.turn_trial(c, rtp, offset, &mut guess)?;
                    let residual = trial.residual;
                    // Rd(n+1) = Rtp Rd(n) / Rt(n), with Rt = Rtp + residual.
                    let next = rtp * (offset - residual) / (rtp + residual);
                    trials.clear();
                    trials.push(trial);
                    if (next - offset).abs() < tolerance {
                        break;
                    }
                    if n >= self.options.max_iterations {
                        return Err(SolveError::NonConvergence {
                            what: "turn-radius fixed-point iteration",
                            iterations: n,
                            residual,
                        });
                    }
                    offset = next;
                }
                (offset, n)
            }
        };
        let trial = match trials.iter().rev().find(|t| t.body_radius == rtp + root) {
            Some(t) => t.clone(),
            None => self.turn_trial(c, rtp, root, &mut guess)?,
        };
        let (solution, mut warm_out) = self.turn_solution(c, &geometry, trial.clone(), evaluations);
        warm_out.radius_slope = radius_slope;
        Ok((solution, warm_out, trial))
    }

    fn turn_solution(
        &self,
        c: &Condition,
        geometry: &ship::TurnGeometry,
        trial: TurnTrial,
        iterations: usize,
    ) -> (SteadySolution, WarmStart) {
        let sign = c.turn_rate.signum();
        let (o, p) = (trial.origin, trial.top.position);
        // Signed polar angle from the body to the cable top (positive = about +z).
        let body_lag = (o.x * p.y - o.y * p.x)
            .atan2(trial.body_radius * trial.body_radius + o.x * p.x + o.y * p.y);
        let heading = body_lag + geometry.towpoint_lag + geometry.drift_angle;
        let at_ship = in_ship_axes(&trial.top, heading);
        let a = trial.attitude;
        let heading_difference = geometry.drift_angle + geometry.towpoint_lag + body_lag - a.yaw;
        let frame = Frame::Turn {
            yaw_rate: c.turn_rate,
            origin: o,
        };
        let (mut trailing, chain_top) = trial.trailing;
        self.place_trailing(frame, a, &chain_top, &mut trailing);
        let array = self.array_placement(&trailing, &p, heading, heading_difference);
        let solution = SteadySolution {
            condition: *c,
            heading_difference,
            drift_angle: geometry.drift_angle,
            towpoint_lag: geometry.towpoint_lag,
            body_lag,
            placement: TowPlacement {
                body_depth: -p.z,
                body_trail: at_ship.trail,
                body_cross_trail: at_ship.cross_trail,
                body_roll: a.roll,
                body_pitch: a.pitch,
                body_yaw: a.yaw,
                body_speed: c.turn_rate.abs() * trial.body_radius,
                towpoint_tension: trial.top.tension,
                towpoint_force: at_ship.towpoint_force,
                array,
            },
            body_turn_radius: Some(trial.body_radius),
            ship_turn_radius: Some(geometry.ship_radius),
            body_tension: trial.bottom_tension,
            junctions: trial.junctions,
            iterations,
        };
        let warm = WarmStart {
            radius_offset: trial.body_radius - geometry.towpoint_radius,
            towpoint_radius: geometry.towpoint_radius,
            attitude: [a.roll, a.pitch, a.yaw],
            tail_radius_offset: trial.tail_radius_offset,
            tail_polar_angle: trial.tail_polar_angle,
            turn_sign: sign,
            horizontal_scope: p.x.hypot(p.y),
            radius_slope: f64::NAN,
        };
        (solution, warm)
    }
}

fn root_error(e: RootError<SolveError>, what: &'static str) -> SolveError {
    match e {
        RootError::Function(e) => e,
        RootError::NoBracket { residual, .. } => SolveError::NoSteadyConfiguration {
            reason: format!(
                "{what} found no radius at which the lines meet (scope too long for the turn?)"
            ),
            residual,
        },
        RootError::NoConvergence {
            residual,
            evaluations,
            ..
        } => SolveError::NonConvergence {
            what,
            iterations: evaluations,
            residual,
        },
    }
}
