//! The towed system set up for one scope: the lines' properties and step counts, the body's
//! surroundings, the trailing chain from its free tail to the body, the faired cable from the body
//! to the tow point, and the shapes of the lines.

use super::{Junction, LineShape, SolverOptions, SteadyShape, ship_axes_point};
use crate::array::ArrayPlacement;
use crate::body::{self, Attitude, BodySurroundings};
use crate::error::SolveError;
use crate::line::{self, Frame, LineEquations, LineFailure, LinePoint};
use crate::system::{LineProperties, TowedSystem};
use nalgebra::{Rotation3, Vector3};

/// A system set up for one scope: the lines' properties and step counts.
pub(super) struct Model<'a> {
    pub system: &'a TowedSystem,
    pub options: &'a SolverOptions,
    pub cable: LineProperties,
    pub cable_steps: usize,
    /// Trailing lines from the tail forward (drogue, array, tether) with their step counts.
    pub aft: Vec<(LineProperties, usize)>,
    /// The ship's drift angle, bow to starboard of its track [rad]; `None`: the system's
    /// formula of the turn rate ([`crate::ship::drift_angle`]).
    pub drift: Option<f64>,
}

fn line_error(name: &str, failure: LineFailure) -> SolveError {
    match failure {
        LineFailure::Slack { s, tension } => SolveError::NoSteadyConfiguration {
            reason: format!(
                "the {name} would go slack {s:.2} m from its lower end (tension {tension:.1} N)"
            ),
            residual: f64::NAN,
        },
        LineFailure::NotFinite { s } => SolveError::NoSteadyConfiguration {
            reason: format!("the {name} equations broke down {s:.2} m from its lower end"),
            residual: f64::NAN,
        },
    }
}

/// The body's place and the cable's load on the ship, in ship axes.
pub(super) struct ShipAxes {
    /// Body's tow point aft of the ship's tow point [m].
    pub trail: f64,
    /// Body's tow point to starboard of the ship's tow point [m].
    pub cross_trail: f64,
    /// Force of the cable on the ship at the tow point: x forward, y starboard, z down [N].
    pub towpoint_force: Vector3<f64>,
}

/// [`ShipAxes`] of the cable's top `top` (its position relative to the body's tow point and
/// its tangent toward the ship, in a steady frame: x along the frame's track, y starboard, z
/// down) for a ship whose centreline is turned `heading` [rad] to starboard of the frame's x
/// axis. The cable pulls the ship down its tangent: `-T t`.
pub(super) fn in_ship_axes(top: &LinePoint, heading: f64) -> ShipAxes {
    let (sin_h, cos_h) = heading.sin_cos();
    let forward = |v: &Vector3<f64>| v.x * cos_h + v.y * sin_h;
    let starboard = |v: &Vector3<f64>| -v.x * sin_h + v.y * cos_h;
    let (p, pull) = (top.position, -top.tension_vector());
    ShipAxes {
        trail: forward(&p),
        cross_trail: -starboard(&p),
        towpoint_force: Vector3::new(forward(&pull), starboard(&pull), pull.z),
    }
}

impl<'a> Model<'a> {
    pub(super) fn new(
        system: &'a TowedSystem,
        options: &'a SolverOptions,
        scope: f64,
        drift: Option<f64>,
    ) -> Model<'a> {
        let mut cable = system.cable_properties();
        cable.length = scope;
        let cable_steps = line::step_count(scope, options.max_step);
        let aft = system
            .trailing_properties()
            .into_iter()
            .rev()
            .map(|l| {
                let n = line::step_count(l.length, options.max_step);
                (l, n)
            })
            .collect();
        Model {
            system,
            options,
            cable,
            cable_steps,
            aft,
            drift,
        }
    }

    pub(super) fn surroundings(&self, frame: Frame) -> BodySurroundings {
        BodySurroundings {
            frame,
            density: self.system.water.density,
            gravity: self.system.water.gravity,
        }
    }

    /// Integrates the trailing lines from the free tail at local `start`; returns the top of the
    /// foremost one (at the body) and the junction tensions from the body aft.
    pub(super) fn aft_chain(
        &self,
        frame: Frame,
        start: Vector3<f64>,
        mut shapes: Option<&mut Vec<LineShape>>,
    ) -> Result<(LinePoint, Vec<Junction>), SolveError> {
        let density = self.system.water.density;
        let mut point = LinePoint {
            tension: 0.0,
            tangent: Vector3::x(),
            position: start,
        };
        let mut junctions = Vec::with_capacity(self.aft.len());
        for (i, (line, steps)) in self.aft.iter().enumerate() {
            let eq = LineEquations {
                line,
                density,
                frame,
            };
            if i == 0 {
                point.tangent = eq.balanced_free_end_direction(&start);
            }
            let mut nodes = shapes.as_ref().map(|_| Vec::with_capacity(steps + 1));
            point = line::integrate(&eq, point, *steps, nodes.as_mut())
                .map_err(|f| line_error(&line.name, f))?;
            if let (Some(shapes), Some(nodes)) = (shapes.as_deref_mut(), nodes) {
                shapes.push(LineShape::new(&line.name, line.length, nodes));
            }
            let forward = self.aft.get(i + 1).map_or("body", |(l, _)| l.name.as_str());
            junctions.push(Junction {
                name: format!("{forward}/{}", line.name),
                tension: point.tension,
            });
        }
        junctions.reverse();
        Ok((point, junctions))
    }

    /// Integrates the faired cable up from the body, whose cable pull is `pull` [N].
    pub(super) fn cable_top(
        &self,
        frame: Frame,
        pull: &Vector3<f64>,
    ) -> Result<LinePoint, SolveError> {
        self.cable_top_nodes(frame, pull, None)
    }

    /// [`Model::cable_top`], recording the positions after every step in `nodes`.
    fn cable_top_nodes(
        &self,
        frame: Frame,
        pull: &Vector3<f64>,
        nodes: Option<&mut Vec<Vector3<f64>>>,
    ) -> Result<LinePoint, SolveError> {
        let tension = pull.norm();
        if tension == 0.0 {
            return Err(SolveError::NoSteadyConfiguration {
                reason: "the body puts no load on the cable".into(),
                residual: 0.0,
            });
        }
        let eq = LineEquations {
            line: &self.cable,
            density: self.system.water.density,
            frame,
        };
        let start = LinePoint {
            tension,
            tangent: pull / tension,
            position: Vector3::zeros(),
        };
        line::integrate(&eq, start, self.cable_steps, nodes)
            .map_err(|f| line_error(&self.cable.name, f))
    }

    /// The lines' shapes for a converged body (attitude, cable pull); the trailing chain is
    /// integrated from `tail` (a turn's matched free end) and moved so that its top meets the
    /// body's tail attachment.
    pub(super) fn shape(
        &self,
        frame: Frame,
        attitude: Attitude,
        pull: &Vector3<f64>,
        tail: Vector3<f64>,
    ) -> Result<SteadyShape, SolveError> {
        let mut nodes = Vec::with_capacity(self.cable_steps + 1);
        self.cable_top_nodes(frame, pull, Some(&mut nodes))?;
        let cable = LineShape::new(&self.cable.name, self.cable.length, nodes);
        let trailing = self.trailing_shapes(frame, attitude, tail)?;
        Ok(SteadyShape {
            frame,
            attitude,
            cable,
            trailing,
        })
    }

    /// The trailing lines' shapes for a body at `attitude`, in the system's order (from the
    /// body aft), each from its aft end: integrated from `tail` (a turn's matched free end)
    /// and placed ([`Model::place_trailing`]).
    pub(super) fn trailing_shapes(
        &self,
        frame: Frame,
        attitude: Attitude,
        tail: Vector3<f64>,
    ) -> Result<Vec<LineShape>, SolveError> {
        let mut trailing = Vec::with_capacity(self.aft.len());
        if self.aft.is_empty() {
            return Ok(trailing);
        }
        let (top, _) = self.aft_chain(frame, tail, Some(&mut trailing))?;
        self.place_trailing(frame, attitude, &top.position, &mut trailing);
        Ok(trailing)
    }

    /// Places the trailing lines `trailing` as [`Model::aft_chain`] recorded them (from the
    /// tail forward, the chain's top at `top`) for a body at `attitude`: moved so that the
    /// chain's top meets the body's tail attachment, and put in the system's order.
    pub(super) fn place_trailing(
        &self,
        frame: Frame,
        attitude: Attitude,
        top: &Vector3<f64>,
        trailing: &mut [LineShape],
    ) {
        // The loads do not depend on depth, nor (in a turn) on the polar angle: move the
        // chain so that its top meets the tail, as the matching does for its pull.
        let target = body::tail_point(&self.system.body, &attitude);
        let (centre, turn) = match frame {
            Frame::Turn { origin, .. } => {
                let centre = Vector3::new(-origin.x, -origin.y, 0.0);
                let (a, b) = (top - centre, target - centre);
                let zeta = (a.x * b.y - a.y * b.x).atan2(a.x * b.x + a.y * b.y);
                (centre, Rotation3::from_axis_angle(&Vector3::z_axis(), zeta))
            }
            Frame::Straight { .. } => (Vector3::zeros(), Rotation3::identity()),
        };
        let moved = |p: &Vector3<f64>| centre + turn * (p - centre);
        let shift = target - moved(top);
        for line in trailing.iter_mut() {
            for p in &mut line.position {
                *p = moved(p) + shift;
            }
        }
        // Recorded from the tail forward; the system lists them from the body aft.
        trailing.reverse();
    }

    /// The array's place in ship axes ([`crate::array`]) from the trailing lines' shapes
    /// (system order, [`Model::trailing_shapes`]), the cable's top `top` (local) and the
    /// ship's heading `heading` [rad] to starboard of the local x axis; for a system without
    /// an array, the body's place and `body_heading_difference` [rad].
    pub(super) fn array_placement(
        &self,
        trailing: &[LineShape],
        top: &Vector3<f64>,
        heading: f64,
        body_heading_difference: f64,
    ) -> ArrayPlacement {
        let to_ship = |q: &Vector3<f64>| ship_axes_point(q, top, heading);
        self.system
            .array_index()
            .and_then(|i| trailing.get(i))
            .and_then(|line| {
                // Each line runs from its aft end: the head is its last point.
                let points: Vec<Vector3<f64>> = line.position.iter().rev().map(to_ship).collect();
                ArrayPlacement::from_points(&points)
            })
            .unwrap_or_else(|| {
                ArrayPlacement::at_body(to_ship(&Vector3::zeros()), body_heading_difference)
            })
    }
}
