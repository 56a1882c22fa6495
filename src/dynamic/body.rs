//! The rigid towed body: its inertia about the tow point, and its six-degree-of-freedom
//! equation of motion with the end nodes of both chains on it as rigid point masses (the faired
//! cable's bottom node at the tow point, the trailing chain's top node at the tail attachment).

use super::options::DynamicOptions;
use crate::body::{self, WingedBodyFlow};
use crate::system::{BodySpec, Water};
use nalgebra::{Matrix3, Matrix6, Quaternion, Vector3, Vector6};

/// The rigid body's inertia in body axes about its tow point.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct BodyInertia {
    /// Mass plus (isotropic) added mass at the centre of gravity [kg].
    pub mass: f64,
    /// Structural mass [kg].
    pub structural_mass: f64,
    /// Centre of gravity, body axes [m].
    pub centre_of_gravity: Vector3<f64>,
    /// Rotational inertia (structural plus added) about the centre of gravity, body axes
    /// [kg m^2].
    pub rotational: Matrix3<f64>,
    /// Tether attachment, body axes [m].
    pub tail: Vector3<f64>,
}

/// The body's motion at one instant, earth axes.
#[derive(Debug, Clone, Copy)]
pub(super) struct BodyMotion {
    /// Body-to-earth rotation [-].
    pub rotation: Matrix3<f64>,
    /// Velocity of the tow point [m/s].
    pub velocity: Vector3<f64>,
    /// Angular velocity [rad/s].
    pub angular_velocity: Vector3<f64>,
}

/// A chain's end node on the body: the load the chain puts on it and its lumped inertia, a
/// point mass rigidly at `offset` from the tow point.
#[derive(Debug, Clone, Copy)]
pub(super) struct Attachment {
    /// Load on the node from its chain [N].
    pub force: Vector3<f64>,
    /// The node's lumped inertia [kg].
    pub inertia: Matrix3<f64>,
    /// Where the node is, from the tow point, earth axes [m].
    pub offset: Vector3<f64>,
}

impl BodyInertia {
    /// The inertia of `body` in water of `density` [kg/m^3], with the representative radii of
    /// gyration of `options` for a winged body.
    pub fn of(body: &BodySpec, density: f64, options: &DynamicOptions) -> BodyInertia {
        match body {
            BodySpec::Winged(b) => {
                // The steady turn's centrifugal load uses mass plus lateral added mass at G in
                // every direction (docs/physics.md Sec. 4); isotropic added mass keeps that limit.
                let [kr, kp, ky] = options.body_radii_of_gyration;
                let total = b.mass + b.lateral_added_mass;
                BodyInertia {
                    mass: total,
                    structural_mass: b.mass,
                    centre_of_gravity: Vector3::from(b.centre_of_gravity),
                    rotational: Matrix3::from_diagonal(&Vector3::new(
                        total * kr * kr,
                        total * kp * kp,
                        total * ky * ky,
                    )),
                    tail: Vector3::from(b.tail_attachment),
                }
            }
            BodySpec::Point(b) => BodyInertia {
                mass: b.mass + b.added_mass_coefficient * density * b.displaced_volume,
                structural_mass: b.mass,
                centre_of_gravity: Vector3::zeros(),
                // A point body has no attitude: any inertia, no moments, keeps it from rotating.
                rotational: Matrix3::identity(),
                tail: Vector3::zeros(),
            },
        }
    }

    /// The equations of motion `M a = G` of `body` moving with `motion` in still `water`, with
    /// the faired cable's bottom node at the tow point (`cable`, offset zero) and the trailing
    /// chain's top node at the tail (`tail`) on it: the 6x6 mass matrix `M` about the tow point
    /// with the attached nodes [kg, kg m, kg m^2] and the generalised force `G`, force and
    /// moment about the tow point with the gyroscopic and centripetal terms [N, N m], earth
    /// axes. `a` is the tow point's acceleration and the angular acceleration.
    pub fn equations(
        &self,
        body: &BodySpec,
        water: &Water,
        motion: &BodyMotion,
        cable: &Attachment,
        tail: &Attachment,
    ) -> (Matrix6<f64>, Vector6<f64>) {
        let rot = motion.rotation;
        let v_origin = motion.velocity;
        let omega = motion.angular_velocity;
        let density = water.density;
        let gravity = water.gravity;
        let r_g = rot * self.centre_of_gravity;
        let (mut force, mut moment) = match body {
            BodySpec::Winged(wb) => {
                let r_h = rot * Vector3::from(wb.hydrodynamic_centre);
                let flow = WingedBodyFlow {
                    rotation: rot,
                    water_velocity_at_hydrodynamic_centre: -(v_origin + omega.cross(&r_h)),
                    inertial_force_at_centre_of_gravity: Vector3::zeros(),
                    density,
                    gravity,
                };
                body::winged_loads_in_flow(wb, &flow, &tail.force)
            }
            BodySpec::Point(pb) => (
                body::point_body_loads_in_flow(pb, density, gravity, &-v_origin) + tail.force,
                Vector3::zeros(),
            ),
        };
        force += cable.force;
        let i_rot = rot * self.rotational * rot.transpose();
        let mut m6 = Matrix6::zeros();
        m6.fixed_view_mut::<3, 3>(3, 3).copy_from(&i_rot);
        moment -= omega.cross(&(i_rot * omega));
        let g_mass = Matrix3::identity() * self.mass;
        for (mass, r) in [
            (g_mass, r_g),
            (cable.inertia, cable.offset),
            (tail.inertia, tail.offset),
        ] {
            let rx = r.cross_matrix();
            let block = mass * rx;
            let mut top_left = m6.fixed_view_mut::<3, 3>(0, 0);
            top_left += mass;
            let mut top_right = m6.fixed_view_mut::<3, 3>(0, 3);
            top_right -= block;
            let mut bottom_left = m6.fixed_view_mut::<3, 3>(3, 0);
            bottom_left += rx * mass;
            let mut bottom_right = m6.fixed_view_mut::<3, 3>(3, 3);
            bottom_right -= rx * block;
            let centripetal = mass * omega.cross(&omega.cross(&r));
            force -= centripetal;
            moment -= r.cross(&centripetal);
        }
        let rhs = Vector6::new(force.x, force.y, force.z, moment.x, moment.y, moment.z);
        (m6, rhs)
    }
}

/// Rate of the attitude quaternion `attitude` turning at `angular_velocity` [rad/s] (earth
/// axes): `dq/dt = 1/2 (0, omega) q` [1/s].
pub(super) fn attitude_rate(
    attitude: &Quaternion<f64>,
    angular_velocity: &Vector3<f64>,
) -> Quaternion<f64> {
    let w = Quaternion::new(
        0.0,
        angular_velocity.x,
        angular_velocity.y,
        angular_velocity.z,
    );
    w * attitude * 0.5
}

/// Scales the quaternion `w, i, j, k` back to unit norm (the time scheme drifts off it).
pub(super) fn normalise_attitude(q: &mut [f64]) {
    let norm = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    for x in &mut q[..4] {
        *x /= norm;
    }
}
