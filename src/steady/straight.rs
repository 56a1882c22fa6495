//! Straight tow: the body's equilibrium and the faired cable from it to the tow point, both in
//! the ship's frame moving at its speed.

use super::model::{Model, in_ship_axes};
use super::{Condition, SteadySolution, WarmStart};
use crate::body::{self, Attitude};
use crate::error::SolveError;
use crate::line::Frame;
use crate::placement::TowPlacement;
use nalgebra::Vector3;

/// A straight-tow result with the body attitude.
pub(super) struct Straight {
    pub solution: SteadySolution,
    pub attitude: Attitude,
    /// Pull of the cable on the body [N].
    pub pull: Vector3<f64>,
}

impl Straight {
    /// The first guesses of a turn solved from cold: the straight-tow attitude and scope.
    pub(super) fn cold_warm_start(&self) -> WarmStart {
        WarmStart {
            radius_offset: f64::NAN,
            towpoint_radius: f64::NAN,
            attitude: [0.0, self.attitude.pitch, 0.0],
            tail_radius_offset: f64::NAN,
            tail_polar_angle: f64::NAN,
            turn_sign: 0.0,
            horizontal_scope: self.solution.placement.body_trail,
            radius_slope: f64::NAN,
        }
    }
}

impl Model<'_> {
    pub(super) fn straight(&self, c: &Condition, guess: Attitude) -> Result<Straight, SolveError> {
        let frame = Frame::Straight {
            speed: c.ship_speed,
        };
        let mut trailing = Vec::with_capacity(self.aft.len());
        let (tail_force, junctions, chain_top) = if self.aft.is_empty() {
            (Vector3::zeros(), Vec::new(), Vector3::zeros())
        } else {
            let (top, junctions) = self.aft_chain(frame, Vector3::zeros(), Some(&mut trailing))?;
            (-top.tension_vector(), junctions, top.position)
        };
        let eq = body::solve(
            &self.system.body,
            &self.surroundings(frame),
            &tail_force,
            guess,
        )?;
        let top = self.cable_top(frame, &eq.cable_pull)?;
        let a = eq.attitude;
        // The frame runs along the track; a ship drifting at `beta` heads that far to starboard
        // of it (the lines stream along the track whatever the heading).
        let beta = self.drift.unwrap_or(0.0);
        let at_ship = in_ship_axes(&top, beta);
        self.place_trailing(frame, a, &chain_top, &mut trailing);
        let heading_difference = beta - a.yaw;
        let array = self.array_placement(&trailing, &top.position, beta, heading_difference);
        let solution = SteadySolution {
            condition: *c,
            heading_difference,
            drift_angle: beta,
            towpoint_lag: 0.0,
            body_lag: 0.0,
            placement: TowPlacement {
                body_depth: -top.position.z,
                body_trail: at_ship.trail,
                body_cross_trail: at_ship.cross_trail,
                body_roll: a.roll,
                body_pitch: a.pitch,
                body_yaw: a.yaw,
                body_speed: c.ship_speed,
                towpoint_tension: top.tension,
                towpoint_force: at_ship.towpoint_force,
                array,
            },
            body_turn_radius: None,
            ship_turn_radius: None,
            body_tension: eq.cable_pull.norm(),
            junctions,
            iterations: 0,
        };
        Ok(Straight {
            solution,
            attitude: a,
            pull: eq.cable_pull,
        })
    }
}
