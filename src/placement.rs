//! Where the towed body is and what the cable does at the ship: what every model of the tow
//! gives alike (the steady solver, the time-domain model, the metamodel), and what the FMU's
//! outputs carry of it.
//!
//! Axes: the body's place in the ship's axes from the ship's tow point ([`crate::tow_shape`]'s:
//! x aft, y to starboard, z down); the tow point's force in the ship's axes of motion (x
//! forward, surge; y to starboard, sway; z down, heave).

use crate::array::ArrayPlacement;
use nalgebra::Vector3;

/// The towed body's place and attitude and the cable's load on the ship.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TowPlacement {
    /// Depth of the body's tow point below the surface [m].
    pub body_depth: f64,
    /// Distance of the body's tow point aft of the ship's tow point, ship axes [m].
    pub body_trail: f64,
    /// Distance of the body's tow point to starboard of the ship's tow point, ship axes [m].
    pub body_cross_trail: f64,
    /// Body roll, starboard side down positive [rad].
    pub body_roll: f64,
    /// Body pitch, nose up positive [rad].
    pub body_pitch: f64,
    /// Body yaw relative to its own velocity, bow to starboard positive [rad].
    pub body_yaw: f64,
    /// Body speed through the water (the time-domain model's over ground, the same in still
    /// water) [m/s].
    pub body_speed: f64,
    /// Tension at the ship's tow point [N].
    pub towpoint_tension: f64,
    /// Force of the cable on the ship at the tow point, ship axes (x forward, y starboard, z
    /// down) [N]; its magnitude is `towpoint_tension`.
    pub towpoint_force: Vector3<f64>,
    /// The hydrophone array's place ([`crate::array`]); the body's place and heading for a
    /// system without an array [m, rad].
    pub array: ArrayPlacement,
}

impl TowPlacement {
    /// The placement seen from a ship whose centreline is turned `delta` [rad] further to
    /// starboard: what is in ship axes (the body's trail and cross-trail, the tow point's
    /// force, the array's ends) turns by `-delta`, the array's heading differences grow by it.
    pub fn turned(&self, delta: f64) -> TowPlacement {
        let (sin_d, cos_d) = delta.sin_cos();
        let f = self.towpoint_force;
        TowPlacement {
            body_trail: self.body_trail * cos_d - self.body_cross_trail * sin_d,
            body_cross_trail: self.body_trail * sin_d + self.body_cross_trail * cos_d,
            towpoint_force: Vector3::new(
                f.x * cos_d + f.y * sin_d,
                -f.x * sin_d + f.y * cos_d,
                f.z,
            ),
            array: self.array.turned(delta),
            ..*self
        }
    }

    /// Each value with its output's interface name, for messages.
    pub fn named(&self) -> impl Iterator<Item = (&'static str, f64)> {
        [
            ("body.depth", self.body_depth),
            ("body.trail", self.body_trail),
            ("body.crossTrail", self.body_cross_trail),
            ("body.roll", self.body_roll),
            ("body.pitch", self.body_pitch),
            ("body.yaw", self.body_yaw),
            ("body.speed", self.body_speed),
            ("cable.towpointTension", self.towpoint_tension),
            ("towpoint.force.surge", self.towpoint_force.x),
            ("towpoint.force.sway", self.towpoint_force.y),
            ("towpoint.force.heave", self.towpoint_force.z),
        ]
        .into_iter()
        .chain(self.array.named())
    }
}
