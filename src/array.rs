//! The hydrophone array's place: the trailing line the system file names as the array
//! ([`crate::system::TowedSystem::array_index`]), given by its two ends and its heading, in the
//! ship's axes of `body.trail`, `body.crossTrail` and `body.depth`.
//!
//! Axes ([`crate::tow_shape`]'s): origin at the ship's tow point on the water surface, x aft
//! along the ship's centreline [m], y to starboard [m], z down (depth) [m]. The array's heading
//! is the way its forward end points, from the tail toward the head; like the body's, it is
//! given as the ship's heading minus it (positive: the array points to port of the ship's
//! heading, as it does when it lags in a starboard turn).

use nalgebra::Vector3;

/// Where the array is, in the ship's axes (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ArrayPlacement {
    /// The array's forward end (head): aft, to starboard, down [m].
    pub head: Vector3<f64>,
    /// The array's aft end (tail) [m].
    pub tail: Vector3<f64>,
    /// Ship heading minus the heading of the array's chord, from its tail to its head [rad].
    pub heading_difference: f64,
    /// Ship heading minus the array's heading at its centre (the tangent at half its length,
    /// pointing forward) [rad].
    pub centre_heading_difference: f64,
}

/// Ship heading minus the heading of `forward` [rad], a horizontal direction in the ship's
/// axes (x aft, y starboard) that points the way the line faces.
fn heading_difference_of(forward: &Vector3<f64>) -> f64 {
    // Ahead is -x, starboard +y: the direction is atan2(y, -x) to starboard of the ship's
    // heading; the difference is its negative.
    (-forward.y).atan2(-forward.x)
}

impl ArrayPlacement {
    /// From the array's points `points`, from its head (first) to its tail (last), ship axes
    /// [m]: the ends, the chord's heading, and the heading at half the array's length along the
    /// points, of the chord between the points half a mean spacing either side of it (the
    /// tangent there to second order in the spacing). `None` for fewer than two points or an
    /// array of no length.
    pub fn from_points(points: &[Vector3<f64>]) -> Option<ArrayPlacement> {
        let (head, tail) = (*points.first()?, *points.last()?);
        let mut lengths = vec![0.0];
        for p in points.windows(2) {
            lengths.push(lengths[lengths.len() - 1] + (p[1] - p[0]).norm());
        }
        let total = lengths[lengths.len() - 1];
        if total.is_nan() || total <= 0.0 {
            return None;
        }
        let at = |s: f64| {
            let k = lengths
                .partition_point(|&a| a < s)
                .clamp(1, points.len() - 1);
            let (s0, s1) = (lengths[k - 1], lengths[k]);
            let f = if s1 > s0 { (s - s0) / (s1 - s0) } else { 0.0 };
            points[k - 1] * (1.0 - f) + points[k] * f
        };
        let half_spacing = 0.5 * total / (points.len() - 1) as f64;
        let centre = at(0.5 * total - half_spacing) - at(0.5 * total + half_spacing);
        Some(ArrayPlacement {
            head,
            tail,
            heading_difference: heading_difference_of(&(head - tail)),
            centre_heading_difference: heading_difference_of(&centre),
        })
    }

    /// The stand-in of a system without an array: both ends at the body's tow point `body`
    /// (trail, cross trail, depth) [m], the body's heading difference `heading_difference`
    /// [rad].
    pub fn at_body(body: Vector3<f64>, heading_difference: f64) -> ArrayPlacement {
        ArrayPlacement {
            head: body,
            tail: body,
            heading_difference,
            centre_heading_difference: heading_difference,
        }
    }

    /// The placement seen from a ship whose centreline is turned `delta` [rad] further to
    /// starboard: the heading differences grow by `delta`, the points turn by `-delta` about
    /// the tow point (as [`crate::simulation::outputs::ModelOutputs::turned`] turns the body).
    pub fn turned(&self, delta: f64) -> ArrayPlacement {
        let (sin_d, cos_d) = delta.sin_cos();
        let turn = |p: &Vector3<f64>| {
            Vector3::new(p.x * cos_d - p.y * sin_d, p.x * sin_d + p.y * cos_d, p.z)
        };
        ArrayPlacement {
            head: turn(&self.head),
            tail: turn(&self.tail),
            heading_difference: self.heading_difference + delta,
            centre_heading_difference: self.centre_heading_difference + delta,
        }
    }

    /// What is odd in the turn rate (the cross-trails and the heading differences) scaled by
    /// `scale` [-], for a turn solved at another rate than the one asked for.
    pub fn scaled_odd(&self, scale: f64) -> ArrayPlacement {
        let odd = |p: &Vector3<f64>| Vector3::new(p.x, p.y * scale, p.z);
        ArrayPlacement {
            head: odd(&self.head),
            tail: odd(&self.tail),
            heading_difference: self.heading_difference * scale,
            centre_heading_difference: self.centre_heading_difference * scale,
        }
    }

    /// Each value with its output's interface name, for messages.
    pub fn named(&self) -> [(&'static str, f64); 8] {
        [
            ("array.headingDifference", self.heading_difference),
            ("array.centreHeading", self.centre_heading_difference),
            ("array.head.trail", self.head.x),
            ("array.head.crossTrail", self.head.y),
            ("array.head.depth", self.head.z),
            ("array.tail.trail", self.tail.x),
            ("array.tail.crossTrail", self.tail.y),
            ("array.tail.depth", self.tail.z),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_straight_array_astern_heads_as_the_ship_and_one_lagging_to_starboard_is_positive() {
        let astern = [
            Vector3::new(100.0, 0.0, 50.0),
            Vector3::new(150.0, 0.0, 50.0),
            Vector3::new(200.0, 0.0, 52.0),
        ];
        let a = ArrayPlacement::from_points(&astern).unwrap();
        assert_eq!((a.head, a.tail), (astern[0], astern[2]));
        assert_eq!(a.heading_difference, 0.0);
        assert_eq!(a.centre_heading_difference, 0.0);
        // The tail 10 m to starboard of the head over 100 m aft: the array points to port of
        // the ship's heading by atan(0.1).
        let lagging = [
            Vector3::new(100.0, 0.0, 0.0),
            Vector3::new(200.0, 10.0, 0.0),
        ];
        let a = ArrayPlacement::from_points(&lagging).unwrap();
        assert!((a.heading_difference - 0.1_f64.atan()).abs() < 1e-15);
        // Turned 0.2 rad further to starboard: the difference grows by it and the tail, seen
        // from the ship, swings to starboard.
        let t = a.turned(0.2);
        assert!((t.heading_difference - a.heading_difference - 0.2).abs() < 1e-15);
        assert!(t.tail.y > a.tail.y && (t.tail.norm() - a.tail.norm()).abs() < 1e-12);
        assert!(ArrayPlacement::from_points(&lagging[..1]).is_none());
    }

    #[test]
    fn the_centre_heading_is_the_tangent_half_way_along_a_bent_array() {
        // Points on a circle of radius 100 m (an array bending to starboard as it goes aft):
        // the tangent half way along is the circle's there, within the second-order error of
        // the chord about it.
        let radius = 100.0;
        let angles: Vec<f64> = (0..=12).map(|k| 0.05 * k as f64).collect();
        let on_circle = |a: f64| Vector3::new(radius * a.sin(), radius * (1.0 - a.cos()), 30.0);
        let points: Vec<Vector3<f64>> = angles.iter().map(|&a| on_circle(a)).collect();
        let a = ArrayPlacement::from_points(&points).unwrap();
        // Half way, at 0.3 rad round the circle, the tangent pointing forward is 0.3 rad to
        // port of the ship's heading: a difference of 0.3 rad.
        assert!((a.centre_heading_difference - 0.3).abs() < 1e-12, "{a:?}");
        // The chord from tail to head: half the arc's angle.
        assert!((a.heading_difference - 0.3).abs() < 1e-12);
        // Unevenly spaced points (up to 0.15 rad apart): the centre falls inside a segment,
        // the tangent within a tenth of the spacing.
        let uneven: Vec<Vector3<f64>> = [0.0, 0.1, 0.17, 0.31, 0.4, 0.55, 0.6]
            .iter()
            .map(|&a| on_circle(a))
            .collect();
        let a = ArrayPlacement::from_points(&uneven).unwrap();
        assert!((a.centre_heading_difference - 0.3).abs() < 0.015, "{a:?}");
    }
}
