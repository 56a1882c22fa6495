//! The assembled right-hand side: the two chains of [`super::line`] and the rigid body of
//! [`super::body`] on the flat state of [`super::state`], the ship's tow point moved
//! kinematically. This is what the time scheme steps; the scheme itself knows none of it.
//!
//! Two chains of nodes joined by straight elastic segments (MoorDyn's lumped-mass layout): the
//! faired cable from the body's tow point (node 0, on the body) up to the ship's tow point (the
//! last node, moved kinematically), and the trailing lines joined end to end from the drogue's free
//! tail (node 0) up to the body's tail attachment (the last node, on the body). The nodes on the
//! body are rigid point masses of it.

use super::DynamicError;
use super::body::{self, Attachment, BodyInertia, BodyMotion};
use super::line::{ChainNodes, NodeJacobian, Segment, trailing_mesh};
use super::options::{
    DynamicOptions, MAX_CHAIN_SEGMENTS, TimeScheme, check_options, dynamic_system,
};
use super::scheme::{ImplicitRightHandSide, SemiImplicitEuler, SplitRightHandSide};
use super::ship::{ShipMotion, ShipPose};
use super::state::{Layout, WinchInStep, put_quaternion, put3, quaternion_at, rotation_of, vec3};
use crate::numerics::chains_at_hub::{Arm, ChainsAtHub, ChainsAtHubFactors};
use crate::system::{LineProperties, LineSpec, TowedSystem};
use nalgebra::{
    Matrix3, Matrix3x6, Matrix6, Matrix6x3, Rotation3, UnitQuaternion, Vector3, Vector6,
};

/// Scratch of the implicit scheme's Newton matrix: both chains' node loads and their
/// derivatives, the block system and its factors.
#[derive(Debug, Clone, Default)]
struct NewtonScratch {
    cable: ChainNodes,
    trailing: ChainNodes,
    ends: ChainNodes,
    cable_jacobian: Vec<NodeJacobian>,
    trailing_jacobian: Vec<NodeJacobian>,
    system: ChainsAtHub,
    factors: ChainsAtHubFactors,
    arm_rhs: [Vec<Vector3<f64>>; 2],
    /// The body's yaw where the Newton matrix was made [rad]: a solve turns it about the
    /// vertical with the body (in a steady turn the whole system turns so).
    yaw: f64,
    /// Where the Newton matrix's own evaluation of the loads was made, while `cable` and
    /// `trailing` still hold its loads: the scheme's next residual is usually there.
    evaluated: EvaluatedAt,
}

/// The yaw of the body's attitude at `at` in `q` [rad] (its heading, from north to east).
fn body_yaw(q: &[f64], at: usize) -> f64 {
    let r = rotation_of(q, at);
    r[(1, 0)].atan2(r[(0, 0)])
}

/// The rotation by `angle` [rad] about the vertical (z down: north towards east).
fn turn_about_vertical(angle: f64) -> Matrix3<f64> {
    *Rotation3::from_axis_angle(&Vector3::z_axis(), angle).matrix()
}

/// The point `(t, q, v)` and winch of one evaluation of the loads, and the body's equations
/// there (mass matrix [kg, kg m, kg m^2], generalised force [N, N m]).
#[derive(Debug, Clone, Default)]
struct EvaluatedAt {
    /// Whether the scratch still holds this evaluation.
    valid: bool,
    t: f64,
    q: Vec<f64>,
    v: Vec<f64>,
    winch: Option<WinchInStep>,
    body: (Matrix6<f64>, Vector6<f64>),
}

impl EvaluatedAt {
    fn is_at(&self, t: f64, q: &[f64], v: &[f64], winch: Option<WinchInStep>) -> bool {
        self.valid && self.t == t && self.winch == winch && self.q == q && self.v == v
    }
}

/// Everything the right-hand side needs besides the state.
#[derive(Debug, Clone)]
pub(super) struct Dynamics {
    /// The system with the model's EA.
    pub system: TowedSystem,
    /// The options, segment lengths raised to respect [`MAX_CHAIN_SEGMENTS`].
    pub options: DynamicOptions,
    /// Line properties: the faired cable first, then the trailing lines in system order.
    pub lines: Vec<LineProperties>,
    /// Faired cable from the body up; the last segment's length varies with the winch.
    pub cable: Vec<Segment>,
    /// Trailing chain from the free tail up to the body's tail.
    pub trailing: Vec<Segment>,
    /// The rigid body's inertia.
    pub inertia: BodyInertia,
    /// The ship's motion, which moves the cable's top node.
    pub ship: ShipMotion,
    /// Winch speed over the last internal step, positive paying out [m/s].
    pub payout_rate: f64,
    /// The winch within the current implicit step; `None` outside one (the explicit scheme
    /// pays out between its steps).
    pub winch_in_step: Option<WinchInStep>,
    /// The ship's motion and the winch when the Newton matrix was last factorised (with the
    /// scheme's linearisation point, what it was made from); `None` before the first.
    pub factorised_in: Option<FactorisedIn>,
    /// Scratch for the chains' evaluation and the Newton matrix.
    scratch: NewtonScratch,
}

/// What, besides the point `(t, q, v)`, a factorisation of the Newton matrix was made from:
/// the ship's motion (which moves the cable's top node) and the winch within the step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct FactorisedIn {
    pub ship: ShipMotion,
    pub winch: Option<WinchInStep>,
}

impl Dynamics {
    /// The right-hand side's fixed parts for `system` and `options`, checked: the system with
    /// the model's EA, line properties, body inertia and the trailing mesh; the ship at rest at
    /// the origin and no faired cable yet.
    pub fn prepare(
        system: &TowedSystem,
        options: DynamicOptions,
    ) -> Result<Dynamics, DynamicError> {
        check_options(&options)?;
        // Longer segments for lines too long for MAX_CHAIN_SEGMENTS of the asked length.
        let mut options = options;
        let chain = MAX_CHAIN_SEGMENTS as f64;
        let trailing: f64 = system.trailing.iter().map(LineSpec::length).sum();
        options.cable_segment_length = options
            .cable_segment_length
            .max(system.cable.length() / chain);
        options.trailing_segment_length = options.trailing_segment_length.max(trailing / chain);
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
        let inertia = BodyInertia::of(&system.body, density, &options);
        if inertia.mass.is_nan() || inertia.mass <= 0.0 {
            return Err(DynamicError::InvalidInput {
                name: "body mass plus added mass [kg] (the rigid body needs inertia)",
                value: inertia.mass,
                allowed: "(0, inf)".into(),
            });
        }
        let ship = ShipMotion::new(&system.ship, 0.0, Vector3::zeros(), 0.0, 0.0, 0.0);
        let trailing = trailing_mesh(&lines, &options);
        Ok(Dynamics {
            system,
            options,
            lines,
            cable: Vec::new(),
            trailing,
            inertia,
            ship,
            payout_rate: 0.0,
            winch_in_step: None,
            factorised_in: None,
            scratch: NewtonScratch::default(),
        })
    }

    /// The layout of the flat state for the current mesh.
    pub fn layout(&self) -> Layout {
        Layout {
            cable_free: self.cable.len() - 1,
            trailing_free: self.trailing.len(),
        }
    }

    /// A segment of `line` with unstretched `length` [m].
    pub fn segment(&self, line: usize, length: f64) -> Segment {
        Segment::new(&self.lines, &self.options, line, length)
    }

    /// The internal step of the options' scheme [s]: the explicit scheme's stable step, or
    /// the implicit scheme's step (set by accuracy alone).
    pub fn internal_step(&self) -> f64 {
        match self.options.scheme {
            TimeScheme::SemiImplicitEuler => self.stable_step(),
            TimeScheme::Sdirk2 => self.options.implicit_step,
        }
    }

    /// Longest stable internal step for the current mesh [s]: the semi-implicit Euler limit
    /// for the highest axial mode of the stiffest segment, with the internal damping, times
    /// the safety factor.
    pub fn stable_step(&self) -> f64 {
        let o = &self.options;
        let limit = SemiImplicitEuler::stability_limit(o.internal_damping_ratio);
        let omega = self
            .cable
            .iter()
            .chain(self.trailing.iter())
            .map(|s| s.highest_axial_frequency(&self.lines, o))
            .fold(0.0, f64::max);
        o.step_safety * limit / omega
    }

    /// Puts the faired cable's nodes of the state `(q, v)` into `nodes`: the body's tow point,
    /// the free nodes, the ship's tow point at `pose`.
    pub fn cable_nodes(&self, q: &[f64], v: &[f64], pose: &ShipPose, nodes: &mut ChainNodes) {
        let layout = self.layout();
        let b = layout.body();
        nodes.clear();
        nodes.push(vec3(q, b), vec3(v, b));
        for k in 1..self.cable.len() {
            nodes.push(vec3(q, layout.cable_node(k)), vec3(v, layout.cable_node(k)));
        }
        nodes.push(pose.towpoint, pose.towpoint_velocity);
    }

    /// Puts the trailing chain's nodes of the state `(q, v)` into `nodes`: the free nodes from
    /// the tail up, then the body's tail attachment with the body turned by `rotation` (its
    /// rotation in `q`). Returns the attachment's offset from the tow point, earth axes [m].
    pub fn trailing_nodes(
        &self,
        q: &[f64],
        v: &[f64],
        rotation: &Matrix3<f64>,
        nodes: &mut ChainNodes,
    ) -> Vector3<f64> {
        let layout = self.layout();
        let b = layout.body();
        let omega = vec3(v, layout.attitude());
        let r_tail = rotation * self.inertia.tail;
        nodes.clear();
        for j in 0..self.trailing.len() {
            nodes.push(
                vec3(q, layout.trailing_node(j)),
                vec3(v, layout.trailing_node(j)),
            );
        }
        nodes.push(vec3(q, b) + r_tail, vec3(v, b) + omega.cross(&r_tail));
        r_tail
    }
}

impl Dynamics {
    /// Sets the top segment's length for time `t` [s] within an implicit step (nothing
    /// outside one).
    fn set_top_length(&mut self, t: f64) {
        if let Some(w) = self.winch_in_step {
            let top = self.cable.len() - 1;
            self.cable[top].length = w.top_length + w.rate * (t - w.start);
        }
    }

    /// Forgets the loads the scratch holds (the next residual evaluates them afresh).
    pub fn forget_loads(&mut self) {
        self.scratch.evaluated.valid = false;
    }

    /// Loads both chains' nodes at `(t, q, v)` into the scratch and returns the body's
    /// equations of motion, mass matrix and generalised force (with the chains' end nodes on
    /// it).
    fn evaluate(&mut self, t: f64, q: &[f64], v: &[f64]) -> (Matrix6<f64>, Vector6<f64>) {
        self.scratch.evaluated.valid = false;
        self.set_top_length(t);
        let layout = self.layout();
        let b = layout.body();
        let density = self.system.water.density;
        let rotation = rotation_of(q, layout.attitude());
        let mut cable = std::mem::take(&mut self.scratch.cable);
        let mut trailing = std::mem::take(&mut self.scratch.trailing);

        // Faired cable: node 0 on the body's tow point, the last at the ship's tow point.
        let pose = self.ship.pose(t);
        self.cable_nodes(q, v, &pose, &mut cable);
        cable.load(&self.cable, &self.lines, density);
        let cable_end = Attachment {
            force: cable.forces[0],
            inertia: cable.inertias[0].matrix(),
            offset: Vector3::zeros(),
        };

        // Trailing chain: free tail first, the last node on the body's tail.
        let tail = if self.trailing.is_empty() {
            Attachment {
                force: Vector3::zeros(),
                inertia: Matrix3::zeros(),
                offset: rotation * self.inertia.tail,
            }
        } else {
            let offset = self.trailing_nodes(q, v, &rotation, &mut trailing);
            trailing.load(&self.trailing, &self.lines, density);
            let nt = self.trailing.len();
            Attachment {
                force: trailing.forces[nt],
                inertia: trailing.inertias[nt].matrix(),
                offset,
            }
        };
        self.scratch.cable = cable;
        self.scratch.trailing = trailing;

        // The body with the nodes on it as rigid point masses, about its tow point.
        let motion = BodyMotion {
            rotation,
            velocity: vec3(v, b),
            angular_velocity: vec3(v, layout.attitude()),
        };
        self.inertia.equations(
            &self.system.body,
            &self.system.water,
            &motion,
            &cable_end,
            &tail,
        )
    }

    /// The body's generalised force [N, N m] with its tow point moved by `dq[..3]` [m], turned
    /// by the rotation vector `dq[3..]` [rad] and its velocities changed by `dv` [m/s, rad/s],
    /// every free node where `(q, v)` has it (scratch's chains loaded at `t` first).
    fn body_force_moved(
        &mut self,
        q: &[f64],
        v: &[f64],
        dq: &Vector6<f64>,
        dv: &Vector6<f64>,
    ) -> Vector6<f64> {
        let layout = self.layout();
        let (b, at) = (layout.body(), layout.attitude());
        let density = self.system.water.density;
        let turn = Rotation3::new(Vector3::new(dq[3], dq[4], dq[5]));
        let rotation = turn.matrix() * rotation_of(q, at);
        let p_b = vec3(q, b) + dq.fixed_rows::<3>(0);
        let v_b = vec3(v, b) + dv.fixed_rows::<3>(0);
        let omega = vec3(v, at) + dv.fixed_rows::<3>(3);
        let mut ends = std::mem::take(&mut self.scratch.ends);
        ends.clear();
        ends.push(p_b, v_b);
        ends.push(vec3(q, layout.cable_node(1)), vec3(v, layout.cable_node(1)));
        ends.load(&self.cable[..1], &self.lines, density);
        let cable_end = Attachment {
            force: ends.forces[0],
            inertia: ends.inertias[0].matrix(),
            offset: Vector3::zeros(),
        };
        let r_tail = rotation * self.inertia.tail;
        let tail = match self.trailing.len() {
            0 => Attachment {
                force: Vector3::zeros(),
                inertia: Matrix3::zeros(),
                offset: r_tail,
            },
            nt => {
                let last = layout.trailing_node(nt - 1);
                ends.clear();
                ends.push(vec3(q, last), vec3(v, last));
                ends.push(p_b + r_tail, v_b + omega.cross(&r_tail));
                ends.load(&self.trailing[nt - 1..], &self.lines, density);
                Attachment {
                    force: ends.forces[1],
                    inertia: ends.inertias[1].matrix(),
                    offset: r_tail,
                }
            }
        };
        self.scratch.ends = ends;
        let motion = BodyMotion {
            rotation,
            velocity: v_b,
            angular_velocity: omega,
        };
        self.inertia
            .equations(
                &self.system.body,
                &self.system.water,
                &motion,
                &cable_end,
                &tail,
            )
            .1
    }

    /// Derivatives of the body's generalised force with respect to its own positions (tow
    /// point, rotation vector) and velocities, the free nodes held [N/m, N, N m/m, N m; N s/m,
    /// ...]: forward differences of [`Dynamics::body_force_moved`] (the body's own loads,
    /// shared with the steady solver, and its end nodes), twelve columns from thirteen
    /// evaluations. The block only sets how fast Newton contracts, not where it converges:
    /// forward differences (half the evaluations of central ones) err by half the step times
    /// the second derivative, which the end segments' EA over their length sets; steps of
    /// 1 um and 0.1 urad keep that within some 2e-6 of the right-hand side's derivatives with
    /// a 35 MN cable (10 um and 1 urad gave 1.1e-5), and rounding (positions of hundreds of
    /// metres, tensions of tens of kN) below 1e-7 (`implicit_tests`).
    fn body_jacobian(&mut self, q: &[f64], v: &[f64]) -> (Matrix6<f64>, Matrix6<f64>) {
        let (mut d_q, mut d_v) = (Matrix6::zeros(), Matrix6::zeros());
        let steps = [1e-6, 1e-6, 1e-6, 1e-7, 1e-7, 1e-7];
        let zero = Vector6::zeros();
        let base = self.body_force_moved(q, v, &zero, &zero);
        for c in 0..6 {
            let mut e = Vector6::zeros();
            e[c] = steps[c];
            let moved = self.body_force_moved(q, v, &e, &zero);
            d_q.set_column(c, &((moved - base) / steps[c]));
            let moved = self.body_force_moved(q, v, &zero, &e);
            d_v.set_column(c, &((moved - base) / steps[c]));
        }
        (d_q, d_v)
    }

    /// The derivatives of the generalised forces of every free node and the body with
    /// respect to every position and velocity at `(t, q, v)`, as the blocks of
    /// `-(c_v dG/dv + c_q dG/dq)` plus the mass matrix `M` (the implicit scheme's Newton matrix)
    /// into the scratch's block system.
    fn assemble_newton_matrix(&mut self, t: f64, q: &[f64], v: &[f64], c_v: f64, c_q: f64) {
        let body = self.evaluate(t, q, v);
        let m6 = body.0;
        let density = self.system.water.density;
        let layout = self.layout();
        let at = layout.attitude();
        let mut s = std::mem::take(&mut self.scratch);
        s.cable
            .jacobian(&self.cable, &self.lines, density, &mut s.cable_jacobian);
        let nt = self.trailing.len();
        if nt > 0 {
            s.trailing.jacobian(
                &self.trailing,
                &self.lines,
                density,
                &mut s.trailing_jacobian,
            );
        }
        s.system.arms.resize_with(2, Arm::default);
        let block = |j: &NodeJacobian, k: usize| j.newton_block(k, c_v, c_q);

        // Arm 0: the trailing chain's free nodes from the tail (the far end) up to the body.
        let arm = &mut s.system.arms[0];
        arm.reset(nt);
        let jt = &s.trailing_jacobian;
        for j in 0..nt {
            arm.diagonal[j] = s.trailing.inertias[j].matrix() + block(&jt[j], 1);
            if j + 1 < nt {
                arm.upper[j] = block(&jt[j], 2);
                arm.lower[j] = block(&jt[j + 1], 0);
            }
        }
        if nt > 0 {
            // The tail node sits at p_b + R r with velocity v_b + omega x R r: a body
            // displacement (dp, dtheta) moves it by dp - [R r]x dtheta, a velocity change
            // (dv, domega) by dv - [R r]x domega, and dtheta changes its velocity by
            // -[omega]x [R r]x dtheta.
            let r = rotation_of(q, at) * self.inertia.tail;
            let rx = r.cross_matrix();
            let wx = vec3(v, at).cross_matrix();
            let row = &jt[nt - 1];
            let (jp, jv) = (row.position[2], row.velocity[2]);
            let mut to_hub = Matrix3x6::zeros();
            to_hub
                .fixed_view_mut::<3, 3>(0, 0)
                .copy_from(&-(jv * c_v + jp * c_q));
            to_hub
                .fixed_view_mut::<3, 3>(0, 3)
                .copy_from(&((jv * c_v + (jp + jv * wx) * c_q) * rx));
            arm.to_hub = to_hub;
            // The tail node's load is a force on the body at r: force and moment rows.
            let pull = block(&jt[nt], 0);
            let mut from_hub = Matrix6x3::zeros();
            from_hub.fixed_view_mut::<3, 3>(0, 0).copy_from(&pull);
            from_hub
                .fixed_view_mut::<3, 3>(3, 0)
                .copy_from(&(rx * pull));
            arm.from_hub = from_hub;
        }

        // Arm 1: the faired cable's free nodes from the ship (the far end) down to the body;
        // block i is node nc - i.
        let nc = self.cable.len() - 1;
        let arm = &mut s.system.arms[1];
        arm.reset(nc);
        let jc = &s.cable_jacobian;
        for i in 0..nc {
            let k = nc - i;
            arm.diagonal[i] = s.cable.inertias[k].matrix() + block(&jc[k], 1);
            if i + 1 < nc {
                arm.upper[i] = block(&jc[k], 0);
                arm.lower[i] = block(&jc[k - 1], 2);
            }
        }
        // Node 1 next to the body's tow point (node 0, no offset).
        let mut to_hub = Matrix3x6::zeros();
        to_hub
            .fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&block(&jc[1], 0));
        arm.to_hub = to_hub;
        let mut from_hub = Matrix6x3::zeros();
        from_hub
            .fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&block(&jc[0], 2));
        arm.from_hub = from_hub;
        self.scratch = s;

        let (d_q, d_v) = self.body_jacobian(q, v);
        self.scratch.system.hub = m6 - d_v * c_v - d_q * c_q;
        // The chains' loads in the scratch are still those at (t, q, v): say so.
        let at = &mut self.scratch.evaluated;
        at.valid = true;
        at.t = t;
        at.q.clear();
        at.q.extend_from_slice(q);
        at.v.clear();
        at.v.extend_from_slice(v);
        at.winch = self.winch_in_step;
        at.body = body;
    }
}

impl SplitRightHandSide for Dynamics {
    fn velocity_rate(&mut self, t: f64, q: &[f64], v: &[f64], dv: &mut [f64]) {
        let (m6, rhs) = self.evaluate(t, q, v);
        let layout = self.layout();
        let (cable, trailing) = (&self.scratch.cable, &self.scratch.trailing);
        for k in 1..self.cable.len() {
            let a = cable.inertias[k].accelerate(&cable.forces[k]);
            put3(dv, layout.cable_node(k), &a);
        }
        for j in 0..self.trailing.len() {
            let a = trailing.inertias[j].accelerate(&trailing.forces[j]);
            put3(dv, layout.trailing_node(j), &a);
        }
        let a = m6
            .lu()
            .solve(&rhs)
            .unwrap_or_else(|| Vector6::repeat(f64::NAN));
        let b = layout.body();
        dv[b..b + 6].copy_from_slice(a.as_slice());
    }

    fn position_rate(&mut self, _t: f64, q: &[f64], v: &[f64], dq: &mut [f64]) {
        let layout = self.layout();
        let (b, at) = (layout.body(), layout.attitude());
        dq[..b + 3].copy_from_slice(&v[..b + 3]);
        let rate = body::attitude_rate(&quaternion_at(q, at), &vec3(v, at));
        put_quaternion(dq, at, &rate);
    }

    fn project(&mut self, q: &mut [f64], _v: &mut [f64]) {
        let at = self.layout().attitude();
        body::normalise_attitude(&mut q[at..at + 4]);
    }
}

impl ImplicitRightHandSide for Dynamics {
    fn displace(&self, q0: &[f64], dx: &[f64], q: &mut [f64]) {
        let at = self.layout().attitude();
        for i in 0..at {
            q[i] = q0[i] + dx[i];
        }
        // Earth-axes rotation vector: the attitude turns by exp(dtheta) from the left.
        let turn = UnitQuaternion::from_scaled_axis(vec3(dx, at));
        let turned = turn.quaternion() * quaternion_at(q0, at);
        put_quaternion(q, at, &turned);
    }

    fn residual(&mut self, t: f64, q: &[f64], v: &[f64], a: &[f64], r: &mut [f64]) {
        // Right after a factorisation the loads are usually where its evaluation left them.
        let at = &self.scratch.evaluated;
        let (m6, rhs) = if at.is_at(t, q, v, self.winch_in_step) {
            at.body
        } else {
            self.evaluate(t, q, v)
        };
        let layout = self.layout();
        let (cable, trailing) = (&self.scratch.cable, &self.scratch.trailing);
        for k in 1..self.cable.len() {
            let i = layout.cable_node(k);
            let f = cable.inertias[k].force_for(&vec3(a, i)) - cable.forces[k];
            put3(r, i, &f);
        }
        for j in 0..self.trailing.len() {
            let i = layout.trailing_node(j);
            let f = trailing.inertias[j].force_for(&vec3(a, i)) - trailing.forces[j];
            put3(r, i, &f);
        }
        let b = layout.body();
        let body = m6 * Vector6::from_column_slice(&a[b..b + 6]) - rhs;
        r[b..b + 6].copy_from_slice(body.as_slice());
    }

    fn factorise(&mut self, t: f64, q: &[f64], v: &[f64], c_v: f64, c_q: f64) -> bool {
        self.factorised_in = Some(FactorisedIn {
            ship: self.ship,
            winch: self.winch_in_step,
        });
        self.assemble_newton_matrix(t, q, v, c_v, c_q);
        self.scratch.yaw = body_yaw(q, self.layout().attitude());
        let s = &mut self.scratch;
        s.factors.factorise(&s.system).is_ok()
    }

    fn solve(&mut self, q: &[f64], r: &mut [f64]) {
        let layout = self.layout();
        let (nc, nt) = (self.cable.len() - 1, self.trailing.len());
        let s = &mut self.scratch;
        // The matrix turned with the body since it was made: N' = R N R^T, so
        // N'^-1 r = R N^-1 R^T r, every 3-vector (the body's two included) in earth axes.
        let turn = turn_about_vertical(body_yaw(q, layout.attitude()) - s.yaw);
        let back = turn.transpose();
        let [trailing, cable] = &mut s.arm_rhs;
        trailing.clear();
        trailing.extend((0..nt).map(|j| back * vec3(r, layout.trailing_node(j))));
        cable.clear();
        cable.extend((0..nc).map(|i| back * vec3(r, layout.cable_node(nc - i))));
        let b = layout.body();
        let (force, moment) = (back * vec3(r, b), back * vec3(r, b + 3));
        let mut hub = Vector6::new(force.x, force.y, force.z, moment.x, moment.y, moment.z);
        s.factors.solve(
            &mut [trailing.as_mut_slice(), cable.as_mut_slice()],
            &mut hub,
        );
        for (j, x) in trailing.iter().enumerate() {
            put3(r, layout.trailing_node(j), &(turn * x));
        }
        for (i, x) in cable.iter().enumerate() {
            put3(r, layout.cable_node(nc - i), &(turn * x));
        }
        put3(r, b, &(turn * hub.fixed_rows::<3>(0)));
        put3(r, b + 3, &(turn * hub.fixed_rows::<3>(3)));
    }

    fn project(&mut self, q: &mut [f64], _v: &mut [f64]) {
        let at = self.layout().attitude();
        body::normalise_attitude(&mut q[at..at + 4]);
    }

    /// Turned about the vertical with the body (as [`ImplicitRightHandSide::solve`] turns
    /// the matrix), every segment's chord within [`MATRIX_CHORD_TURN`] of its length and its
    /// length within [`MATRIX_STRETCH`] (the axial stiffness's direction and the tension), every
    /// velocity within [`MATRIX_VELOCITY`] (the drag's derivatives) and the body's attitude
    /// within [`MATRIX_ATTITUDE`].
    fn matrix_serves(&self, q0: &[f64], v0: &[f64], q: &[f64], v: &[f64]) -> bool {
        let layout = self.layout();
        if q0.len() != layout.q_len() || q.len() != q0.len() || v0.len() != v.len() {
            return false;
        }
        let (b, at) = (layout.body(), layout.attitude());
        let turn = turn_about_vertical(body_yaw(q, at) - body_yaw(q0, at));
        let (r0, r) = (rotation_of(q0, at), rotation_of(q, at));
        if (turn * r0 - r).norm() > MATRIX_ATTITUDE {
            return false;
        }
        let chord_serves =
            |from0: Vector3<f64>, to0: Vector3<f64>, from: Vector3<f64>, to: Vector3<f64>| {
                let (d0, d) = (turn * (to0 - from0), to - from);
                let length = d.norm();
                (d0 - d).norm() <= MATRIX_CHORD_TURN * length
                    && (d0.norm() - length).abs() <= MATRIX_STRETCH * length
            };
        // The faired cable from the body's tow point up to the highest free node (the top
        // segment's upper end is the ship's tow point, which is not in the state).
        let nc = self.cable.len() - 1;
        let cable_node = |x: &[f64], k: usize| {
            if k == 0 {
                vec3(x, b)
            } else {
                vec3(x, layout.cable_node(k))
            }
        };
        let cable = (0..nc).all(|k| {
            chord_serves(
                cable_node(q0, k),
                cable_node(q0, k + 1),
                cable_node(q, k),
                cable_node(q, k + 1),
            )
        });
        // The trailing chain from the tail up to the body's tail attachment.
        let nt = self.trailing.len();
        let trailing_node = |x: &[f64], rotation: &Matrix3<f64>, j: usize| {
            if j == nt {
                vec3(x, b) + rotation * self.inertia.tail
            } else {
                vec3(x, layout.trailing_node(j))
            }
        };
        let trailing = (0..nt).all(|j| {
            chord_serves(
                trailing_node(q0, &r0, j),
                trailing_node(q0, &r0, j + 1),
                trailing_node(q, &r, j),
                trailing_node(q, &r, j + 1),
            )
        });
        let velocities = (0..layout.v_len()).step_by(3).all(|i| {
            let (w0, w) = (turn * vec3(v0, i), vec3(v, i));
            (w0 - w).norm() <= MATRIX_VELOCITY * (1.0 + w.norm())
        });
        cable && trailing && velocities
    }
}

/// How far a Newton matrix may serve from where it was made (turned with the body): each
/// chord's direction [rad] and stretch [-], each node's velocity and the body's angular
/// velocity [fraction of 1 + |v| in m/s, rad/s] and the body's attitude [Frobenius norm of
/// the rotations' difference, about rad]. In a steady turn the system turns as a whole and a
/// matrix serves on; in a maneuver it is made again when a chord has turned by 1 deg or a
/// segment's tension has changed by 0.1 % of EA. So bounded, a matrix's stiffness and
/// damping are within a small factor of the true ones: a correction it gives is not much
/// smaller than Newton's own, and a forged linearisation point beyond them is refused.
const MATRIX_CHORD_TURN: f64 = 0.02;
const MATRIX_STRETCH: f64 = 1e-3;
const MATRIX_VELOCITY: f64 = 0.1;
const MATRIX_ATTITUDE: f64 = 0.05;
