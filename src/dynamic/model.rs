//! The lumped-mass towed system and its time stepping.
//!
//! Two chains of nodes joined by straight elastic segments (MoorDyn's lumped-mass layout): the
//! faired cable from the body's tow point (node 0, on the body) up to the ship's tow point (the
//! last node, moved kinematically), and the trailing lines joined end to end from the drogue's free
//! tail (node 0) up to the body's tail attachment (the last node, on the body). A node carries half
//! of each adjacent segment: mass, normal added mass, wet weight and the hydrodynamic load of
//! docs/physics.md Sec. 3.2 with the node's tangent and its velocity through the water, all per
//! unstretched length. A segment carries `T = EA e + BA de/dt` while taut (strain `e > 0`), nothing
//! while slack. The nodes on the body are rigid point masses of it.

use super::DynamicError;
use super::scheme::{SemiImplicitEuler, SplitRightHandSide};
use super::ship::{ShipMotion, ShipPose};
use crate::body::{self, WingedBodyFlow};
use crate::line::{Frame, hydrodynamic_load_in_flow};
use crate::steady::{Condition, LineShape, SteadyShape, SteadySolver};
use crate::system::{BodySpec, LineProperties, LineSpec, TowedSystem};
use crate::turn_rate::wrap_difference;
use nalgebra::{Matrix3, Matrix6, Quaternion, Rotation3, UnitQuaternion, Vector3, Vector6};

/// Numerical and representative physical settings of the time-domain model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicOptions {
    /// Length of the faired cable's segments (the top one varies between this and twice
    /// this as the winch pays out and hauls in) [m].
    pub cable_segment_length: f64,
    /// Longest segment of the trailing lines [m].
    pub trailing_segment_length: f64,
    /// Axial wave speed `sqrt(EA/m)` that sets a line's EA when the system gives none [m/s].
    ///
    /// Representative (a numerical choice, softer than a steel-armoured cable): 1700 m/s gives
    /// the default system EA = 15.7 MN (faired cable), 3.2 MN (tether), 16.4 MN (array) and
    /// 0.38 MN (drogue), strains below 0.5 % up to 20 kn with 600 ft out (largest: the tether
    /// at the body, 0.47 %), and an internal step of about 1.9 ms with 4 m segments.
    pub default_wave_speed: f64,
    /// Damping ratio of the shortest axial mode from the segments' internal damping [-].
    pub internal_damping_ratio: f64,
    /// Fraction of the semi-implicit Euler stability limit used as the internal step [-].
    pub step_safety: f64,
    /// Radii of gyration of the winged body about its centre of gravity, roll, pitch and yaw
    /// [m]. Representative: 0.4 m in roll, L/sqrt(12) = 1.15 m in pitch and yaw for a 4 m body.
    pub body_radii_of_gyration: [f64; 3],
    /// Fastest winch, paying out or hauling in [m/s]. Representative: 1 m/s (about 200 ft/min).
    pub winch_speed: f64,
    /// Time the model runs with the start's inputs before time 0 to settle the lumped lines on
    /// their own equilibrium, as a multiple of the system's transit time (cable scope plus
    /// trailing length, over the speed) [-].
    pub relaxation_transits: f64,
}

impl Default for DynamicOptions {
    fn default() -> Self {
        DynamicOptions {
            cable_segment_length: 4.0,
            trailing_segment_length: 4.0,
            default_wave_speed: 1700.0,
            internal_damping_ratio: 0.1,
            step_safety: 0.9,
            body_radii_of_gyration: [0.4, 1.15, 1.15],
            winch_speed: 1.0,
            relaxation_transits: 2.0,
        }
    }
}

/// `system` with every line's EA filled in where it gives none: `EA = m c^2` with `c` =
/// `options.default_wave_speed`. Compare the steady solver on this system with the dynamic
/// model (docs/physics.md Sec. 3.1: both then settle on the same stretched shape).
pub fn dynamic_system(system: &TowedSystem, options: &DynamicOptions) -> TowedSystem {
    let mut s = system.clone();
    let fill = |line: &mut LineSpec| {
        let c2 = options.default_wave_speed * options.default_wave_speed;
        match line {
            LineSpec::General {
                mass_per_length,
                axial_stiffness,
                ..
            }
            | LineSpec::Cylinder {
                mass_per_length,
                axial_stiffness,
                ..
            } => {
                if axial_stiffness.is_none() {
                    *axial_stiffness = Some(*mass_per_length * c2);
                }
            }
        }
    };
    fill(&mut s.cable);
    for line in &mut s.trailing {
        fill(line);
    }
    s
}

/// How the ship is steered over a communication step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Steering {
    /// Yaw rate held over the step, positive = starboard [rad/s].
    YawRate(f64),
    /// Heading to reach at the end of the step, clockwise from north [rad]; the yaw rate is
    /// the wrapped difference over the step.
    Heading(f64),
}

/// The inputs over one communication step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicInputs {
    /// Ship speed through the water at its centre of gravity [m/s].
    pub ship_speed: f64,
    /// Yaw rate or heading.
    pub steering: Steering,
    /// Cable payed out from the drum [m]; the winch follows it at most at its speed.
    pub cable_payed_out: f64,
}

/// What the model reports at the current time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicOutputs {
    /// Model time [s].
    pub time: f64,
    /// Ship heading minus body heading, wrapped into (-pi, pi] [rad].
    pub heading_difference: f64,
    /// Ship heading [rad].
    pub ship_heading: f64,
    /// Body heading from north [rad]: the yaw of a winged body's x axis, a point body's
    /// direction of motion.
    pub body_heading: f64,
    /// Body roll, starboard side down positive [rad].
    pub body_roll: f64,
    /// Body pitch, nose up positive [rad].
    pub body_pitch: f64,
    /// Body yaw relative to its velocity, bow to starboard positive [rad].
    pub body_yaw: f64,
    /// Depth of the body's tow point [m].
    pub body_depth: f64,
    /// Body's tow point aft of the ship's tow point, ship axes [m].
    pub body_trail: f64,
    /// Body's tow point to starboard of the ship's tow point, ship axes [m].
    pub body_cross_trail: f64,
    /// Body speed over ground (still water: through the water) [m/s].
    pub body_speed: f64,
    /// Horizontal distance of the body's tow point from the ship's turn centre; `None` when
    /// the ship goes straight [m].
    pub body_turn_radius: Option<f64>,
    /// Tension in the faired cable's top segment [N].
    pub towpoint_tension: f64,
    /// Tension in the faired cable's bottom segment [N].
    pub body_tension: f64,
    /// Cable payed out [m].
    pub cable_payed_out: f64,
    /// Largest strain of any segment [-].
    pub max_strain: f64,
}

/// Mechanical energy of the system in earth axes [J].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energy {
    /// Kinetic energy of the nodes and the body, structural mass only [J].
    pub kinetic: f64,
    /// Strain energy of the taut segments [J].
    pub elastic: f64,
    /// Potential of the wet weight, zero at the surface [J].
    pub potential: f64,
}

/// One segment: which line it belongs to, its unstretched length, EA and BA.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Segment {
    line: usize,
    length: f64,
    /// Axial stiffness [N].
    stiffness: f64,
    /// Internal damping, tension per strain rate [N s].
    damping: f64,
}

/// A node's lumped inertia: structural mass `m` [kg] and normal added mass `a` [kg] about its
/// unit tangent `t`: `M = m I + a (I - t t^T)`.
#[derive(Debug, Clone, Copy)]
struct NodeInertia {
    mass: f64,
    added: f64,
    tangent: Vector3<f64>,
}

impl NodeInertia {
    fn matrix(&self) -> Matrix3<f64> {
        let tt = self.tangent * self.tangent.transpose();
        Matrix3::identity() * (self.mass + self.added) - tt * self.added
    }

    fn accelerate(&self, force: &Vector3<f64>) -> Vector3<f64> {
        let along = self.tangent * self.tangent.dot(force);
        along / self.mass + (force - along) / (self.mass + self.added)
    }
}

/// The rigid body's inertia in body axes about its tow point.
#[derive(Debug, Clone, PartialEq)]
struct BodyInertia {
    /// Mass plus (isotropic) added mass at the centre of gravity [kg].
    mass: f64,
    /// Structural mass [kg].
    structural_mass: f64,
    /// Centre of gravity, body axes [m].
    centre_of_gravity: Vector3<f64>,
    /// Rotational inertia (structural plus added) about the centre of gravity, body axes
    /// [kg m^2].
    rotational: Matrix3<f64>,
    /// Tether attachment, body axes [m].
    tail: Vector3<f64>,
}

fn body_inertia(body: &BodySpec, density: f64, options: &DynamicOptions) -> BodyInertia {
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

/// Everything the right-hand side needs besides the state.
#[derive(Debug, Clone)]
struct Dynamics {
    system: TowedSystem,
    options: DynamicOptions,
    /// Line properties: the faired cable first, then the trailing lines in system order.
    lines: Vec<LineProperties>,
    /// Faired cable from the body up; the last segment's length varies with the winch.
    cable: Vec<Segment>,
    /// Trailing chain from the free tail up to the body's tail.
    trailing: Vec<Segment>,
    inertia: BodyInertia,
    ship: ShipMotion,
    /// Winch speed over the last internal step, positive paying out [m/s].
    payout_rate: f64,
    // Scratch.
    positions: Vec<Vector3<f64>>,
    velocities: Vec<Vector3<f64>>,
    forces: Vec<Vector3<f64>>,
    inertias: Vec<NodeInertia>,
}

/// Index layout of the flat state: positions `q` and velocities `v`.
#[derive(Debug, Clone, Copy)]
struct Layout {
    /// Free cable nodes (all but the two ends).
    cable_free: usize,
    /// Free trailing nodes (all but the top, on the body).
    trailing_free: usize,
}

impl Layout {
    fn cable_node(&self, k: usize) -> usize {
        3 * (k - 1)
    }
    fn trailing_node(&self, j: usize) -> usize {
        3 * (self.cable_free + j)
    }
    fn body(&self) -> usize {
        3 * (self.cable_free + self.trailing_free)
    }
    fn q_len(&self) -> usize {
        self.body() + 7
    }
    fn v_len(&self) -> usize {
        self.body() + 6
    }
}

fn vec3(x: &[f64], i: usize) -> Vector3<f64> {
    Vector3::new(x[i], x[i + 1], x[i + 2])
}

fn put3(x: &mut [f64], i: usize, v: &Vector3<f64>) {
    x[i] = v.x;
    x[i + 1] = v.y;
    x[i + 2] = v.z;
}

fn rotation_of(q: &[f64], i: usize) -> Matrix3<f64> {
    let uq = UnitQuaternion::from_quaternion(Quaternion::new(q[i], q[i + 1], q[i + 2], q[i + 3]));
    *uq.to_rotation_matrix().matrix()
}

fn cross_matrix(r: &Vector3<f64>) -> Matrix3<f64> {
    r.cross_matrix()
}

/// Tension of a segment from its end positions and velocities [N]; also its strain [-].
#[inline]
fn segment_tension(
    seg: &Segment,
    pa: &Vector3<f64>,
    pb: &Vector3<f64>,
    va: &Vector3<f64>,
    vb: &Vector3<f64>,
) -> (f64, f64, Vector3<f64>) {
    let d = pb - pa;
    let len = d.norm();
    if len <= 0.0 {
        return (0.0, -1.0, Vector3::zeros());
    }
    let dir = d / len;
    let strain = len / seg.length - 1.0;
    let tension = if strain > 0.0 {
        let strain_rate = dir.dot(&(vb - va)) / seg.length;
        (seg.stiffness * strain + seg.damping * strain_rate).max(0.0)
    } else {
        0.0
    };
    (tension, strain, dir)
}

impl Dynamics {
    fn layout(&self) -> Layout {
        Layout {
            cable_free: self.cable.len() - 1,
            trailing_free: self.trailing.len(),
        }
    }

    fn density(&self) -> f64 {
        self.system.water.density
    }

    /// A segment of `line` with unstretched `length` [m].
    fn segment(&self, line: usize, length: f64) -> Segment {
        let l = &self.lines[line];
        // `dynamic_system` has filled in every EA; the same rule again keeps this total.
        let c = self.options.default_wave_speed;
        let ea = l.axial_stiffness.unwrap_or(l.mass_per_length * c * c);
        // Critical damping of the shortest (two-node) axial mode is sqrt(EA m) per strain
        // rate times the length.
        let shortest = if line == 0 {
            self.options.cable_segment_length
        } else {
            length
        };
        Segment {
            line,
            length,
            stiffness: ea,
            damping: self.options.internal_damping_ratio
                * shortest
                * (ea * l.mass_per_length).sqrt(),
        }
    }

    /// Loads on the nodes of a chain whose positions and velocities are in the scratch
    /// buffers: segment tensions plus each node's half segments' drag and wet weight [N], and
    /// each node's inertia.
    fn chain_loads(&mut self, trailing: bool) {
        let segments = if trailing {
            &self.trailing
        } else {
            &self.cable
        };
        let n = segments.len();
        let (p, v) = (&self.positions, &self.velocities);
        let density = self.system.water.density;
        self.forces.clear();
        self.forces.resize(n + 1, Vector3::zeros());
        self.inertias.clear();
        for (j, seg) in segments.iter().enumerate() {
            let (tension, _, dir) = segment_tension(seg, &p[j], &p[j + 1], &v[j], &v[j + 1]);
            self.forces[j] += dir * tension;
            self.forces[j + 1] -= dir * tension;
        }
        for i in 0..=n {
            let chord = if i == 0 {
                p[1] - p[0]
            } else if i == n {
                p[n] - p[n - 1]
            } else {
                p[i + 1] - p[i - 1]
            };
            let norm = chord.norm();
            let tangent = if norm > 0.0 {
                chord / norm
            } else {
                Vector3::z()
            };
            let u = -v[i];
            let mut inertia = NodeInertia {
                mass: 0.0,
                added: 0.0,
                tangent,
            };
            let mut load = Vector3::zeros();
            let mut half = |seg: &Segment, share: f64| {
                let line = &self.lines[seg.line];
                let mut f = hydrodynamic_load_in_flow(line, density, &tangent, &u);
                f.z += line.wet_weight_per_length;
                load += f * share;
                inertia.mass += line.mass_per_length * share;
                inertia.added += line.normal_added_mass * share;
            };
            match (i.checked_sub(1).map(|k| &segments[k]), segments.get(i)) {
                (Some(a), Some(b)) if a.line == b.line => half(a, 0.5 * (a.length + b.length)),
                (a, b) => {
                    if let Some(a) = a {
                        half(a, 0.5 * a.length);
                    }
                    if let Some(b) = b {
                        half(b, 0.5 * b.length);
                    }
                }
            }
            self.forces[i] += load;
            self.inertias.push(inertia);
        }
    }
}

impl SplitRightHandSide for Dynamics {
    fn velocity_rate(&mut self, t: f64, q: &[f64], v: &[f64], dv: &mut [f64]) {
        let layout = self.layout();
        let b = layout.body();
        let origin = vec3(q, b);
        let rot = rotation_of(q, b + 3);
        let v_origin = vec3(v, b);
        let omega = vec3(v, b + 3);
        let pose = self.ship.pose(t);

        // Faired cable: node 0 on the body's tow point, the last at the ship's tow point.
        let nc = self.cable.len();
        self.positions.clear();
        self.velocities.clear();
        self.positions.push(origin);
        self.velocities.push(v_origin);
        for k in 1..nc {
            self.positions.push(vec3(q, layout.cable_node(k)));
            self.velocities.push(vec3(v, layout.cable_node(k)));
        }
        self.positions.push(pose.towpoint);
        self.velocities.push(pose.towpoint_velocity);
        self.chain_loads(false);
        for k in 1..nc {
            let a = self.inertias[k].accelerate(&self.forces[k]);
            put3(dv, layout.cable_node(k), &a);
        }
        let cable_force = self.forces[0];
        let cable_inertia = self.inertias[0].matrix();

        // Trailing chain: free tail first, the last node on the body's tail.
        let r_tail = rot * self.inertia.tail;
        let (tail_force, tail_inertia) = if self.trailing.is_empty() {
            (Vector3::zeros(), Matrix3::zeros())
        } else {
            let nt = self.trailing.len();
            self.positions.clear();
            self.velocities.clear();
            for j in 0..nt {
                self.positions.push(vec3(q, layout.trailing_node(j)));
                self.velocities.push(vec3(v, layout.trailing_node(j)));
            }
            self.positions.push(origin + r_tail);
            self.velocities.push(v_origin + omega.cross(&r_tail));
            self.chain_loads(true);
            for j in 0..nt {
                let a = self.inertias[j].accelerate(&self.forces[j]);
                put3(dv, layout.trailing_node(j), &a);
            }
            (self.forces[nt], self.inertias[nt].matrix())
        };

        // The body with the nodes on it as rigid point masses, about its tow point.
        let density = self.density();
        let gravity = self.system.water.gravity;
        let r_g = rot * self.inertia.centre_of_gravity;
        let (mut force, mut moment) = match &self.system.body {
            BodySpec::Winged(wb) => {
                let r_h = rot * Vector3::from(wb.hydrodynamic_centre);
                let flow = WingedBodyFlow {
                    rotation: rot,
                    water_velocity_at_hydrodynamic_centre: -(v_origin + omega.cross(&r_h)),
                    inertial_force_at_centre_of_gravity: Vector3::zeros(),
                    density,
                    gravity,
                };
                body::winged_loads_in_flow(wb, &flow, &tail_force)
            }
            BodySpec::Point(pb) => (
                body::point_body_loads_in_flow(pb, density, gravity, &-v_origin) + tail_force,
                Vector3::zeros(),
            ),
        };
        force += cable_force;
        let i_rot = rot * self.inertia.rotational * rot.transpose();
        let mut m6 = Matrix6::zeros();
        m6.fixed_view_mut::<3, 3>(3, 3).copy_from(&i_rot);
        moment -= omega.cross(&(i_rot * omega));
        let g_mass = Matrix3::identity() * self.inertia.mass;
        for (mass, r) in [
            (g_mass, r_g),
            (cable_inertia, Vector3::zeros()),
            (tail_inertia, r_tail),
        ] {
            let rx = cross_matrix(&r);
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
        let a = m6
            .lu()
            .solve(&rhs)
            .unwrap_or_else(|| Vector6::repeat(f64::NAN));
        for k in 0..6 {
            dv[b + k] = a[k];
        }
    }

    fn position_rate(&mut self, _t: f64, q: &[f64], v: &[f64], dq: &mut [f64]) {
        let b = self.layout().body();
        dq[..b + 3].copy_from_slice(&v[..b + 3]);
        // dq/dt = 1/2 (0, omega) q with omega in earth axes.
        let quat = Quaternion::new(q[b + 3], q[b + 4], q[b + 5], q[b + 6]);
        let w = Quaternion::new(0.0, v[b + 3], v[b + 4], v[b + 5]);
        let rate = w * quat * 0.5;
        dq[b + 3] = rate.w;
        dq[b + 4] = rate.i;
        dq[b + 5] = rate.j;
        dq[b + 6] = rate.k;
    }

    fn project(&mut self, q: &mut [f64], _v: &mut [f64]) {
        let b = self.layout().body() + 3;
        let norm =
            (q[b] * q[b] + q[b + 1] * q[b + 1] + q[b + 2] * q[b + 2] + q[b + 3] * q[b + 3]).sqrt();
        for x in &mut q[b..b + 4] {
            *x /= norm;
        }
    }
}

/// The time-domain model of one towed system.
#[derive(Debug, Clone)]
pub struct DynamicModel {
    dynamics: Dynamics,
    scheme: SemiImplicitEuler,
    time: f64,
    q: Vec<f64>,
    v: Vec<f64>,
    /// Longest internal step [s].
    max_step: f64,
}

/// Cable payed out closer than this to its input is left alone [m] (rounding of the sum of
/// segment lengths).
const WINCH_TOLERANCE: f64 = 1e-9;

/// Number of reals before `q` and `v` in [`DynamicModel::state_to_vec`].
const STATE_HEADER: usize = 12;

impl DynamicModel {
    /// Starts the model in the steady configuration of `condition` (straight tow or a steady
    /// turn) with the ship's centre of gravity at the origin heading `heading` [rad] at time 0.
    ///
    /// The steady solver's shapes (with the model's EA) are put on the lumped nodes, and the
    /// model then runs with the same inputs for `options.relaxation_transits` transit times to
    /// settle on the lumped lines' own equilibrium; the result is moved rigidly back so that
    /// the ship is where it was asked to be.
    pub fn start(
        system: &TowedSystem,
        options: DynamicOptions,
        condition: &Condition,
        heading: f64,
    ) -> Result<DynamicModel, DynamicError> {
        if !heading.is_finite() {
            return Err(DynamicError::InvalidInput {
                name: "ship heading [rad]",
                value: heading,
                allowed: "a finite number".into(),
            });
        }
        let mut dynamics = prepared_dynamics(system, options)?;
        let solver = SteadySolver::new(dynamics.system.clone());
        let (_, shape) = solver.solve_cold_with_shape(condition)?;
        dynamics.ship = ShipMotion::new(
            &dynamics.system.ship,
            0.0,
            Vector3::zeros(),
            heading,
            condition.ship_speed,
            condition.turn_rate,
        );
        let scope = condition.cable_payed_out - dynamics.system.ship.drum_to_water;
        let min_scope = 2.0 * options.cable_segment_length;
        if scope < min_scope {
            return Err(DynamicError::InvalidInput {
                name: "cable payed out [m]",
                value: condition.cable_payed_out,
                allowed: format!(
                    "at least {} (drum-to-water length plus two cable segments)",
                    dynamics.system.ship.drum_to_water + min_scope
                ),
            });
        }
        dynamics.cable = cable_mesh(&dynamics, scope);
        let (q, v) = initial_state(&dynamics, &shape);
        let mut model = DynamicModel {
            dynamics,
            scheme: SemiImplicitEuler::default(),
            time: 0.0,
            q,
            v,
            max_step: 0.0,
        };
        model.max_step = model.stable_step();
        model.relax(condition)?;
        Ok(model)
    }

    /// Runs the start's inputs for the relaxation time and moves the result back rigidly.
    fn relax(&mut self, condition: &Condition) -> Result<(), DynamicError> {
        let o = self.dynamics.options;
        let trailing: f64 = self.dynamics.trailing.iter().map(|s| s.length).sum();
        let scope: f64 = self.dynamics.cable.iter().map(|s| s.length).sum();
        let speed = condition.ship_speed.max(0.5);
        let duration = o.relaxation_transits * (scope + trailing) / speed;
        if duration <= 0.0 {
            return Ok(());
        }
        let start = self.dynamics.ship.pose(0.0);
        let inputs = DynamicInputs {
            ship_speed: condition.ship_speed,
            steering: Steering::YawRate(condition.turn_rate),
            cable_payed_out: condition.cable_payed_out,
        };
        let chunk = 1.0;
        let mut left = duration;
        while left > 0.0 {
            let dt = left.min(chunk);
            self.advance(&inputs, dt)?;
            left -= dt;
        }
        // Rigid motion taking the ship back to its starting pose.
        let now = self.dynamics.ship.pose(self.time);
        let turn = Rotation3::from_axis_angle(&Vector3::z_axis(), start.heading - now.heading);
        let rm = *turn.matrix();
        let layout = self.dynamics.layout();
        let b = layout.body();
        let moved = |p: Vector3<f64>| start.position + rm * (p - now.position);
        for i in (0..b + 3).step_by(3) {
            let p = moved(vec3(&self.q, i));
            put3(&mut self.q, i, &p);
            let w = rm * vec3(&self.v, i);
            put3(&mut self.v, i, &w);
        }
        let w = rm * vec3(&self.v, b + 3);
        put3(&mut self.v, b + 3, &w);
        let quat = UnitQuaternion::from_quaternion(Quaternion::new(
            self.q[b + 3],
            self.q[b + 4],
            self.q[b + 5],
            self.q[b + 6],
        ));
        let turned = UnitQuaternion::from_rotation_matrix(&turn) * quat;
        self.q[b + 3] = turned.w;
        self.q[b + 4] = turned.i;
        self.q[b + 5] = turned.j;
        self.q[b + 6] = turned.k;
        self.time = 0.0;
        self.dynamics.ship = ShipMotion::new(
            &self.dynamics.system.ship,
            0.0,
            start.position,
            start.heading,
            condition.ship_speed,
            condition.turn_rate,
        );
        Ok(())
    }

    /// Longest stable internal step for the current mesh [s]: the semi-implicit Euler limit
    /// for the highest axial mode `2 sqrt(EA / (m l^2))` of the stiffest segment, with the
    /// internal damping, times the safety factor.
    fn stable_step(&self) -> f64 {
        let d = &self.dynamics;
        let o = &d.options;
        let limit = SemiImplicitEuler::stability_limit(o.internal_damping_ratio);
        let omega = d
            .cable
            .iter()
            .chain(d.trailing.iter())
            .map(|s| {
                let m = d.lines[s.line].mass_per_length;
                // The cable's top segment is never shorter than the nominal one.
                let l = if s.line == 0 {
                    o.cable_segment_length.min(s.length)
                } else {
                    s.length
                };
                2.0 * (s.stiffness / m).sqrt() / l
            })
            .fold(0.0, f64::max);
        o.step_safety * limit / omega
    }

    /// The internal step the model uses at most [s].
    pub fn max_internal_step(&self) -> f64 {
        self.max_step
    }

    /// A model of `system` with `options` in the state `state` of
    /// [`DynamicModel::state_to_vec`], stepping with the internal step `max_internal_step` [s]
    /// of the model it was taken from ([`DynamicModel::max_internal_step`]), without the
    /// steady start: continuing it gives bit for bit what the original gives.
    pub fn from_state(
        system: &TowedSystem,
        options: DynamicOptions,
        state: &[f64],
        max_internal_step: f64,
    ) -> Result<DynamicModel, DynamicError> {
        if !(max_internal_step.is_finite() && max_internal_step > 0.0) {
            return Err(DynamicError::BadState {
                reason: format!("internal step {max_internal_step} s is not in (0, inf) s"),
            });
        }
        let mut model = DynamicModel {
            dynamics: prepared_dynamics(system, options)?,
            scheme: SemiImplicitEuler::default(),
            time: 0.0,
            q: Vec::new(),
            v: Vec::new(),
            max_step: max_internal_step,
        };
        model.set_state_from_slice(state)?;
        Ok(model)
    }

    /// The ship's yaw rate over the last communication step (or the start's), positive =
    /// starboard [rad/s].
    pub fn ship_yaw_rate(&self) -> f64 {
        self.dynamics.ship.yaw_rate
    }

    /// What of the state is not finite, in words (`None` if all of it is finite): the first
    /// such node or body coordinate, for messages after [`DynamicError::NotFinite`].
    pub fn non_finite_part(&self) -> Option<String> {
        let layout = self.dynamics.layout();
        let b = layout.body();
        let name = |i: usize, what: &str| -> String {
            let axis = ["x", "y", "z"];
            if i < 3 * layout.cable_free {
                format!("faired cable node {} {what} ({})", i / 3 + 1, axis[i % 3])
            } else if i < b {
                let j = (i - 3 * layout.cable_free) / 3;
                format!("trailing-line node {j} {what} ({})", axis[i % 3])
            } else if i < b + 3 {
                format!("body tow point {what} ({})", axis[i - b])
            } else if what == "position" {
                "body attitude (quaternion)".to_string()
            } else {
                format!("body angular velocity ({})", axis[(i - b - 3).min(2)])
            }
        };
        if let Some(i) = self.q.iter().position(|x| !x.is_finite()) {
            return Some(name(i, "position"));
        }
        self.v
            .iter()
            .position(|x| !x.is_finite())
            .map(|i| name(i, "velocity"))
    }

    /// Number of nodes (both chains, ends included).
    pub fn node_count(&self) -> usize {
        self.dynamics.cable.len() + 1 + self.dynamics.trailing.len() + 1
    }

    /// The system the model runs (with the EA it uses).
    pub fn system(&self) -> &TowedSystem {
        &self.dynamics.system
    }

    /// The centre of the ship's current turn; `None` when it goes straight [m].
    pub fn turn_centre(&self) -> Option<Vector3<f64>> {
        self.dynamics.ship.turn_centre(self.time)
    }

    /// Model time [s].
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Advances by `dt` [s] with `inputs` held over it, in equal internal steps no longer than
    /// the stable step (independent of `dt`).
    pub fn advance(&mut self, inputs: &DynamicInputs, dt: f64) -> Result<(), DynamicError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(DynamicError::InvalidInput {
                name: "communication step [s]",
                value: dt,
                allowed: "(0, inf)".into(),
            });
        }
        let (speed, rate, payed_out) = self.check_inputs(inputs, dt)?;
        let ship_params = self.dynamics.system.ship.clone();
        self.dynamics
            .ship
            .restart(&ship_params, self.time, speed, rate);
        let winch = self.dynamics.options.winch_speed;
        let steps = (dt / self.max_step).ceil().max(1.0) as usize;
        let h = dt / steps as f64;
        let start = self.time;
        for i in 0..steps {
            let t = start + h * i as f64;
            self.scheme
                .step(&mut self.dynamics, t, h, &mut self.q, &mut self.v);
            // The winch runs at its speed until it reaches the input, wherever that falls in
            // the communication step (so the run does not depend on the step).
            let mut change = (payed_out - self.cable_payed_out()).clamp(-winch * h, winch * h);
            if change.abs() < WINCH_TOLERANCE {
                change = 0.0;
            }
            self.dynamics.payout_rate = change / h;
            if change != 0.0 {
                self.pay_out(change, t + h);
            }
        }
        self.time = start + dt;
        if !self.q.iter().chain(self.v.iter()).all(|x| x.is_finite()) {
            return Err(DynamicError::NotFinite { time: self.time });
        }
        Ok(())
    }

    fn check_inputs(
        &self,
        inputs: &DynamicInputs,
        dt: f64,
    ) -> Result<(f64, f64, f64), DynamicError> {
        let speed = inputs.ship_speed;
        if !(speed.is_finite() && speed >= 0.0) {
            return Err(DynamicError::InvalidInput {
                name: "ship speed [m/s]",
                value: speed,
                allowed: "[0, inf)".into(),
            });
        }
        let max_rate = crate::steady::MAX_TURN_RATE;
        let rate = match inputs.steering {
            Steering::YawRate(r) => r,
            Steering::Heading(h) => {
                if !h.is_finite() {
                    return Err(DynamicError::InvalidInput {
                        name: "ship heading [rad]",
                        value: h,
                        allowed: "a finite number".into(),
                    });
                }
                let now = self.dynamics.ship.pose(self.time).heading;
                wrap_difference(h - now) / dt
            }
        };
        if !(rate.is_finite() && rate.abs() <= max_rate) {
            return Err(DynamicError::InvalidInput {
                name: "yaw rate [rad/s]",
                value: rate,
                allowed: format!("[-{max_rate}, {max_rate}] (10 deg/s)"),
            });
        }
        let ship = &self.dynamics.system.ship;
        let lo = ship.drum_to_water + 2.0 * self.dynamics.options.cable_segment_length;
        let hi = self.dynamics.system.max_cable_payed_out();
        let p = inputs.cable_payed_out;
        if !(p.is_finite() && p >= lo && p <= hi * (1.0 + 1e-12)) {
            return Err(DynamicError::InvalidInput {
                name: "cable payed out [m]",
                value: p,
                allowed: format!("[{lo}, {hi}]"),
            });
        }
        Ok((speed, rate, p.min(hi)))
    }

    /// Cable payed out [m].
    pub fn cable_payed_out(&self) -> f64 {
        self.dynamics.cable.iter().map(|s| s.length).sum::<f64>()
            + self.dynamics.system.ship.drum_to_water
    }

    /// Lengthens (or shortens, `change` < 0) the cable's top segment by `change` [m] at time
    /// `t` [s], splitting it when it reaches twice the nominal length and merging it with the
    /// one below when it falls under the nominal length. Mass per unstretched length is kept,
    /// so the line's mass is always `m` times its unstretched length; cable leaving or
    /// reaching the drum takes the momentum of its node.
    fn pay_out(&mut self, change: f64, t: f64) {
        let nominal = self.dynamics.options.cable_segment_length;
        let top = self.dynamics.cable.len() - 1;
        let length = self.dynamics.cable[top].length + change;
        self.dynamics.cable[top].length = length;
        let layout = self.dynamics.layout();
        if length >= 2.0 * nominal {
            // New node `nominal` above the highest free node, on the straight top segment.
            let below = if top == 0 {
                vec3(&self.q, layout.body())
            } else {
                vec3(&self.q, layout.cable_node(top))
            };
            let below_v = if top == 0 {
                vec3(&self.v, layout.body())
            } else {
                vec3(&self.v, layout.cable_node(top))
            };
            let pose = self.dynamics.ship.pose(t);
            let f = nominal / length;
            let p = below + (pose.towpoint - below) * f;
            let w = below_v + (pose.towpoint_velocity - below_v) * f;
            let at = layout.cable_node(top + 1);
            self.q.splice(at..at, [p.x, p.y, p.z]);
            self.v.splice(at..at, [w.x, w.y, w.z]);
            self.dynamics.cable[top].length = nominal;
            let seg = self.dynamics.segment(0, length - nominal);
            self.dynamics.cable.push(seg);
        } else if length < nominal && top >= 2 {
            // Remove the highest free node; the segment below takes its length.
            let at = layout.cable_node(top);
            self.q.drain(at..at + 3);
            self.v.drain(at..at + 3);
            self.dynamics.cable.pop();
            let merged = self.dynamics.cable[top - 1].length + length;
            self.dynamics.cable[top - 1].length = merged;
        }
    }

    /// The outputs at the current time.
    pub fn outputs(&self) -> DynamicOutputs {
        let d = &self.dynamics;
        let layout = d.layout();
        let b = layout.body();
        let origin = vec3(&self.q, b);
        let v_origin = vec3(&self.v, b);
        let rot = Rotation3::from_matrix_unchecked(rotation_of(&self.q, b + 3));
        let (roll, pitch, axis_heading) = rot.euler_angles();
        let track = v_origin.y.atan2(v_origin.x);
        // A point body has no attitude (its frame never turns): its heading is its direction
        // of motion, as the steady solver takes it (yaw relative to its velocity 0).
        let body_heading = match d.system.body {
            BodySpec::Point(_) => track,
            BodySpec::Winged(_) => axis_heading,
        };
        let pose = d.ship.pose(self.time);
        let towpoint_tension;
        let body_tension;
        let mut max_strain = f64::NEG_INFINITY;
        {
            let (p, v) = self.cable_nodes(&pose);
            let n = d.cable.len();
            let mut tensions = Vec::with_capacity(n);
            for (j, seg) in d.cable.iter().enumerate() {
                let (t, e, _) = segment_tension(seg, &p[j], &p[j + 1], &v[j], &v[j + 1]);
                tensions.push(t);
                max_strain = max_strain.max(e);
            }
            towpoint_tension = tensions[n - 1];
            body_tension = tensions[0];
            let (p, v) = self.trailing_nodes();
            for (j, seg) in d.trailing.iter().enumerate() {
                let (_, e, _) = segment_tension(seg, &p[j], &p[j + 1], &v[j], &v[j + 1]);
                max_strain = max_strain.max(e);
            }
        }
        let (sh, ch) = pose.heading.sin_cos();
        let to_body = origin - pose.towpoint;
        DynamicOutputs {
            time: self.time,
            heading_difference: wrap_difference(pose.heading - body_heading),
            ship_heading: pose.heading,
            body_heading,
            body_roll: roll,
            body_pitch: pitch,
            body_yaw: wrap_difference(body_heading - track),
            body_depth: origin.z,
            body_trail: -(to_body.x * ch + to_body.y * sh),
            body_cross_trail: -to_body.x * sh + to_body.y * ch,
            body_speed: v_origin.norm(),
            body_turn_radius: d
                .ship
                .turn_centre(self.time)
                .map(|c| (origin.x - c.x).hypot(origin.y - c.y)),
            towpoint_tension,
            body_tension,
            cable_payed_out: self.cable_payed_out(),
            max_strain,
        }
    }

    fn cable_nodes(&self, pose: &ShipPose) -> (Vec<Vector3<f64>>, Vec<Vector3<f64>>) {
        let layout = self.dynamics.layout();
        let b = layout.body();
        let n = self.dynamics.cable.len();
        let mut p = vec![vec3(&self.q, b)];
        let mut v = vec![vec3(&self.v, b)];
        for k in 1..n {
            p.push(vec3(&self.q, layout.cable_node(k)));
            v.push(vec3(&self.v, layout.cable_node(k)));
        }
        p.push(pose.towpoint);
        v.push(pose.towpoint_velocity);
        (p, v)
    }

    fn trailing_nodes(&self) -> (Vec<Vector3<f64>>, Vec<Vector3<f64>>) {
        let d = &self.dynamics;
        let layout = d.layout();
        let b = layout.body();
        let rot = rotation_of(&self.q, b + 3);
        let omega = vec3(&self.v, b + 3);
        let r_tail = rot * d.inertia.tail;
        let mut p = Vec::new();
        let mut v = Vec::new();
        for j in 0..d.trailing.len() {
            p.push(vec3(&self.q, layout.trailing_node(j)));
            v.push(vec3(&self.v, layout.trailing_node(j)));
        }
        p.push(vec3(&self.q, b) + r_tail);
        v.push(vec3(&self.v, b) + omega.cross(&r_tail));
        (p, v)
    }

    /// Positions of every node, the faired cable from the body up to the ship, then the
    /// trailing chain from the tail up to the body [m].
    pub fn node_positions(&self) -> (Vec<Vector3<f64>>, Vec<Vector3<f64>>) {
        let pose = self.dynamics.ship.pose(self.time);
        (self.cable_nodes(&pose).0, self.trailing_nodes().0)
    }

    /// The system's mechanical energy [J].
    pub fn energy(&self) -> Energy {
        let d = &self.dynamics;
        let pose = d.ship.pose(self.time);
        let mut e = Energy {
            kinetic: 0.0,
            elastic: 0.0,
            potential: 0.0,
        };
        let mut chain = |segments: &[Segment], p: &[Vector3<f64>], v: &[Vector3<f64>]| {
            for (j, seg) in segments.iter().enumerate() {
                let line = &d.lines[seg.line];
                let strain = (p[j + 1] - p[j]).norm() / seg.length - 1.0;
                if strain > 0.0 {
                    e.elastic += 0.5 * seg.stiffness * strain * strain * seg.length;
                }
                let half = 0.5 * seg.length * line.mass_per_length;
                e.kinetic += 0.5 * half * (v[j].norm_squared() + v[j + 1].norm_squared());
                e.potential -=
                    0.5 * seg.length * line.wet_weight_per_length * (p[j].z + p[j + 1].z);
            }
        };
        let (p, v) = self.cable_nodes(&pose);
        chain(&d.cable, &p, &v);
        let (p, v) = self.trailing_nodes();
        chain(&d.trailing, &p, &v);
        let b = d.layout().body();
        let omega = vec3(&self.v, b + 3);
        let rot = rotation_of(&self.q, b + 3);
        let v_g = vec3(&self.v, b) + omega.cross(&(rot * d.inertia.centre_of_gravity));
        e.kinetic += 0.5 * d.inertia.structural_mass * v_g.norm_squared();
        e
    }

    /// The whole state as reals (for an FMU state): a header (time, ship, winch, mesh), then
    /// positions and velocities.
    pub fn state_to_vec(&self) -> Vec<f64> {
        let d = &self.dynamics;
        let s = &d.ship;
        let mut out = Vec::with_capacity(STATE_HEADER + self.q.len() + self.v.len());
        out.extend_from_slice(&[
            self.time,
            s.start_time,
            s.start_position.x,
            s.start_position.y,
            s.start_heading,
            s.speed,
            s.yaw_rate,
            d.payout_rate,
            d.cable.len() as f64,
            d.cable[d.cable.len() - 1].length,
            self.q.len() as f64,
            self.v.len() as f64,
        ]);
        out.extend_from_slice(&self.q);
        out.extend_from_slice(&self.v);
        out
    }

    /// Restores a state from [`DynamicModel::state_to_vec`] of a model of the same system
    /// and options.
    pub fn set_state_from_slice(&mut self, state: &[f64]) -> Result<(), DynamicError> {
        let bad = |reason: String| Err(DynamicError::BadState { reason });
        if state.len() < STATE_HEADER || !state.iter().all(|x| x.is_finite()) {
            return bad(format!(
                "{} reals, some not finite or fewer than the {STATE_HEADER}-real header",
                state.len()
            ));
        }
        let segments = state[8];
        let top = state[9];
        let nominal = self.dynamics.options.cable_segment_length;
        if segments < 2.0 || segments.fract() != 0.0 || top.is_nan() || top <= 0.0 {
            return bad(format!(
                "{segments} cable segments with a top segment of {top} m"
            ));
        }
        let layout = Layout {
            cable_free: segments as usize - 1,
            trailing_free: self.dynamics.trailing.len(),
        };
        let (nq, nv) = (layout.q_len(), layout.v_len());
        if state[10] != nq as f64 || state[11] != nv as f64 || state.len() != STATE_HEADER + nq + nv
        {
            return bad(format!(
                "{} reals do not fit {segments} cable segments ({} expected)",
                state.len(),
                STATE_HEADER + nq + nv
            ));
        }
        let mut cable = vec![self.dynamics.segment(0, nominal); segments as usize - 1];
        cable.push(self.dynamics.segment(0, top));
        let ship = &self.dynamics.system.ship;
        let mut motion = ShipMotion::new(
            ship,
            state[1],
            Vector3::new(state[2], state[3], 0.0),
            state[4],
            state[5],
            state[6],
        );
        motion.start_time = state[1];
        self.dynamics.cable = cable;
        self.dynamics.ship = motion;
        self.dynamics.payout_rate = state[7];
        self.time = state[0];
        self.q = state[STATE_HEADER..STATE_HEADER + nq].to_vec();
        self.v = state[STATE_HEADER + nq..].to_vec();
        Ok(())
    }
}

/// The right-hand side's fixed parts for `system` and `options`, checked: the system with the
/// model's EA, line properties, body inertia and the trailing mesh; the ship at rest at the
/// origin and no faired cable yet.
fn prepared_dynamics(
    system: &TowedSystem,
    options: DynamicOptions,
) -> Result<Dynamics, DynamicError> {
    check_options(&options)?;
    let system = dynamic_system(system, &options);
    let density = system.water.density;
    let mut lines = vec![system.cable_properties()];
    lines.extend(system.trailing_properties());
    for line in &lines {
        if line.mass_per_length.is_nan() || line.mass_per_length <= 0.0 {
            return Err(DynamicError::InvalidInput {
                name: "line mass per length [kg/m] (a lumped-mass line needs mass)",
                value: line.mass_per_length,
                allowed: "(0, inf)".into(),
            });
        }
    }
    let inertia = body_inertia(&system.body, density, &options);
    if inertia.mass.is_nan() || inertia.mass <= 0.0 {
        return Err(DynamicError::InvalidInput {
            name: "body mass plus added mass [kg] (the rigid body needs inertia)",
            value: inertia.mass,
            allowed: "(0, inf)".into(),
        });
    }
    let ship = ShipMotion::new(&system.ship, 0.0, Vector3::zeros(), 0.0, 0.0, 0.0);
    let mut dynamics = Dynamics {
        system,
        options,
        lines,
        cable: Vec::new(),
        trailing: Vec::new(),
        inertia,
        ship,
        payout_rate: 0.0,
        positions: Vec::new(),
        velocities: Vec::new(),
        forces: Vec::new(),
        inertias: Vec::new(),
    };
    dynamics.trailing = trailing_mesh(&dynamics);
    Ok(dynamics)
}

fn check_options(o: &DynamicOptions) -> Result<(), DynamicError> {
    let positive = [
        ("cable segment length [m]", o.cable_segment_length),
        ("trailing segment length [m]", o.trailing_segment_length),
        ("default axial wave speed [m/s]", o.default_wave_speed),
        ("step safety factor [-]", o.step_safety),
        ("winch speed [m/s]", o.winch_speed),
        (
            "body roll radius of gyration [m]",
            o.body_radii_of_gyration[0],
        ),
        (
            "body pitch radius of gyration [m]",
            o.body_radii_of_gyration[1],
        ),
        (
            "body yaw radius of gyration [m]",
            o.body_radii_of_gyration[2],
        ),
    ];
    for (name, value) in positive {
        if !(value.is_finite() && value > 0.0) {
            return Err(DynamicError::InvalidInput {
                name,
                value,
                allowed: "(0, inf)".into(),
            });
        }
    }
    for (name, value, hi) in [
        ("internal damping ratio [-]", o.internal_damping_ratio, 1.0),
        ("relaxation transits [-]", o.relaxation_transits, 1e3),
    ] {
        if !(value.is_finite() && (0.0..=hi).contains(&value)) {
            return Err(DynamicError::InvalidInput {
                name,
                value,
                allowed: format!("[0, {hi}]"),
            });
        }
    }
    if o.step_safety > 1.0 {
        return Err(DynamicError::InvalidInput {
            name: "step safety factor [-]",
            value: o.step_safety,
            allowed: "(0, 1]".into(),
        });
    }
    Ok(())
}

/// The faired cable's segments for `scope` [m]: nominal ones from the body up and a top one
/// between one and two nominal lengths.
fn cable_mesh(d: &Dynamics, scope: f64) -> Vec<Segment> {
    let nominal = d.options.cable_segment_length;
    let n = ((scope / nominal).floor() as usize).max(2);
    let mut segments = vec![d.segment(0, nominal); n - 1];
    segments.push(d.segment(0, scope - nominal * (n - 1) as f64));
    segments
}

/// The trailing chain's segments from the free tail up: each line in equal segments no longer
/// than the option's, the drogue first.
fn trailing_mesh(d: &Dynamics) -> Vec<Segment> {
    let mut segments = Vec::new();
    for line in (1..d.lines.len()).rev() {
        let length = d.lines[line].length;
        let n = ((length / d.options.trailing_segment_length).ceil() as usize).max(1);
        let seg = d.segment(line, length / n as f64);
        segments.extend(std::iter::repeat_n(seg, n));
    }
    segments
}

/// Positions and velocities of the steady shape on the lumped nodes, in earth axes, with the
/// ship's centre of gravity where `d.ship` has it at time 0.
fn initial_state(d: &Dynamics, shape: &SteadyShape) -> (Vec<f64>, Vec<f64>) {
    let pose = d.ship.pose(0.0);
    let cable_top = *shape.cable.position.last().expect("a line has points");
    // Local steady frame -> earth: a rotation about z by `angle` and a translation, and the
    // velocity field of the steady motion.
    let (angle, centre_local, centre_earth, rate) = match shape.frame {
        Frame::Straight { .. } => (pose.heading, cable_top, pose.towpoint, 0.0),
        Frame::Turn { yaw_rate, origin } => {
            let centre_earth = d.ship.turn_centre(0.0).unwrap_or(pose.towpoint);
            let local = cable_top + origin;
            let earth = pose.towpoint - centre_earth;
            (
                earth.y.atan2(earth.x) - local.y.atan2(local.x),
                // The turn's axis at the tow point's depth (the surface).
                Vector3::new(-origin.x, -origin.y, cable_top.z),
                centre_earth,
                yaw_rate,
            )
        }
    };
    let rz = *Rotation3::from_axis_angle(&Vector3::z_axis(), angle).matrix();
    let to_earth = |p: &Vector3<f64>| centre_earth + rz * (p - centre_local);
    let straight_velocity = pose.velocity;
    let velocity = |e: &Vector3<f64>| {
        if rate == 0.0 {
            straight_velocity
        } else {
            let r = e - centre_earth;
            Vector3::new(-r.y, r.x, 0.0) * rate
        }
    };
    let layout = d.layout();
    let mut q = vec![0.0; layout.q_len()];
    let mut v = vec![0.0; layout.v_len()];
    let mut s = 0.0;
    for k in 1..d.cable.len() {
        s += d.cable[k - 1].length;
        let e = to_earth(&shape.cable.position_at(s));
        put3(&mut q, layout.cable_node(k), &e);
        put3(&mut v, layout.cable_node(k), &velocity(&e));
    }
    // Trailing chain from the tail: the shapes are in system order, each from its aft end.
    let lines: Vec<&LineShape> = shape.trailing.iter().rev().collect();
    let mut line = 0;
    let mut s_line = 0.0;
    for (j, seg) in d.trailing.iter().enumerate() {
        while line < lines.len() && seg.line != d.lines.len() - 1 - line {
            line += 1;
            s_line = 0.0;
        }
        let e = to_earth(&lines[line].position_at(s_line));
        put3(&mut q, layout.trailing_node(j), &e);
        put3(&mut v, layout.trailing_node(j), &velocity(&e));
        s_line += seg.length;
    }
    let b = layout.body();
    let origin = to_earth(&Vector3::zeros());
    put3(&mut q, b, &origin);
    put3(&mut v, b, &velocity(&origin));
    let attitude = Rotation3::from_matrix_unchecked(rz * shape.attitude.rotation());
    let quat = UnitQuaternion::from_rotation_matrix(&attitude);
    q[b + 3] = quat.w;
    q[b + 4] = quat.i;
    q[b + 5] = quat.j;
    q[b + 6] = quat.k;
    put3(&mut v, b + 3, &Vector3::new(0.0, 0.0, rate));
    (q, v)
}
