//! The lumped-mass lines: segments, the loads and inertia of their nodes, and their meshes.
//!
//! A chain is a run of nodes joined by straight elastic segments. A node carries half of each
//! adjacent segment: mass, normal added mass, wet weight and the hydrodynamic load of
//! docs/physics.md Sec. 3.2 with the node's tangent and its velocity through the water, all per
//! unstretched length. A segment carries `T = EA e + BA de/dt` while taut (strain `e > 0`),
//! nothing while slack. Line 0 is the faired cable; lines 1.. are the trailing lines in system
//! order.

use super::options::DynamicOptions;
use crate::line::hydrodynamic_load_in_flow;
use crate::system::LineProperties;
use nalgebra::{Matrix3, Vector3};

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
pub(super) struct Segment {
    /// Index of its line: 0 the faired cable, then the trailing lines in system order.
    pub line: usize,
    /// Unstretched length [m].
    pub length: f64,
    /// Axial stiffness [N].
    pub stiffness: f64,
    /// Internal damping, tension per strain rate [N s].
    pub damping: f64,
}

impl Segment {
    /// A segment of `lines[line]` with unstretched `length` [m].
    pub fn new(
        lines: &[LineProperties],
        options: &DynamicOptions,
        line: usize,
        length: f64,
    ) -> Segment {
        let l = &lines[line];
        // `dynamic_system` has filled in every EA; the same rule again keeps this total.
        let c = options.default_wave_speed;
        let ea = l.axial_stiffness.unwrap_or(l.mass_per_length * c * c);
        // Critical damping of the shortest (two-node) axial mode is sqrt(EA m) per strain
        // rate times the length.
        let shortest = if line == 0 {
            options.cable_segment_length
        } else {
            length
        };
        Segment {
            line,
            length,
            stiffness: ea,
            damping: options.internal_damping_ratio * shortest * (ea * l.mass_per_length).sqrt(),
        }
    }

    /// Tension of the segment from its end positions and velocities [N]; also its strain [-]
    /// and its unit direction from `pa` to `pb`.
    ///
    /// Kelvin-Voigt, `EA strain + damping * strain rate`, clipped at zero: a line does not
    /// push. The damper is not switched off below zero strain, so that the tension stays
    /// continuous in the state: a slack segment pulled taut at strain rate `r` would otherwise
    /// jump from zero to `damping r` at zero strain, a step in the right-hand side that
    /// Newton's method cannot converge across at any step length. It engages instead within a
    /// strain of `damping r / EA` before taut (`0.1 l r / c`, `c` the axial wave speed: some
    /// 1e-5 for a 4 m segment pulled taut at 0.5 m/s).
    #[inline]
    pub fn tension(
        &self,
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
        let strain = len / self.length - 1.0;
        let strain_rate = dir.dot(&(vb - va)) / self.length;
        let tension = (self.stiffness * strain + self.damping * strain_rate).max(0.0);
        (tension, strain, dir)
    }

    /// Derivatives of the force `T u` the segment puts on its first node `a` (`u` the unit
    /// direction from `a` to `b`): with respect to `pb` [N/m] and to `vb` [N s/m]. The force on
    /// `b` is the opposite and each derivative with respect to `a`'s motion the opposite too.
    /// Zero where the tension is clipped to zero ([`Segment::tension`]).
    #[inline]
    pub fn tension_jacobian(
        &self,
        pa: &Vector3<f64>,
        pb: &Vector3<f64>,
        va: &Vector3<f64>,
        vb: &Vector3<f64>,
    ) -> (Matrix3<f64>, Matrix3<f64>) {
        let d = pb - pa;
        let len = d.norm();
        let zero = (Matrix3::zeros(), Matrix3::zeros());
        if len <= 0.0 {
            return zero;
        }
        let u = d / len;
        let strain = len / self.length - 1.0;
        let dv = vb - va;
        let tension = self.stiffness * strain + self.damping * u.dot(&dv) / self.length;
        if tension <= 0.0 {
            return zero;
        }
        let across = (Matrix3::identity() - u * u.transpose()) / len;
        let d_tension =
            u * (self.stiffness / self.length) + across * dv * (self.damping / self.length);
        let position = u * d_tension.transpose() + across * tension;
        let velocity = u * u.transpose() * (self.damping / self.length);
        (position, velocity)
    }

    /// Angular frequency of the highest axial mode the segment can carry, `2 sqrt(EA / m) / l`
    /// [rad/s]. The cable's top segment counts as a nominal one: it is never shorter at the
    /// start, so the frequency (and the internal step) depends on the system only (a restored
    /// state is checked against it).
    pub fn highest_axial_frequency(
        &self,
        lines: &[LineProperties],
        options: &DynamicOptions,
    ) -> f64 {
        let m = lines[self.line].mass_per_length;
        let l = if self.line == 0 {
            options.cable_segment_length
        } else {
            self.length
        };
        2.0 * (self.stiffness / m).sqrt() / l
    }
}

/// A node's lumped inertia: structural mass `m` [kg] and normal added mass `a` [kg] about its
/// unit tangent `t`: `M = m I + a (I - t t^T)`.
#[derive(Debug, Clone, Copy)]
pub(super) struct NodeInertia {
    /// Structural mass [kg].
    pub mass: f64,
    /// Added mass normal to the tangent [kg].
    pub added: f64,
    /// Unit tangent [-].
    pub tangent: Vector3<f64>,
}

impl NodeInertia {
    /// The inertia as a matrix [kg].
    pub fn matrix(&self) -> Matrix3<f64> {
        let tt = self.tangent * self.tangent.transpose();
        Matrix3::identity() * (self.mass + self.added) - tt * self.added
    }

    /// The force [N] that gives the node the acceleration `a` [m/s^2]: `M a`.
    pub fn force_for(&self, a: &Vector3<f64>) -> Vector3<f64> {
        a * (self.mass + self.added) - self.tangent * (self.added * self.tangent.dot(a))
    }

    /// The acceleration `force` [N] gives the node [m/s^2].
    pub fn accelerate(&self, force: &Vector3<f64>) -> Vector3<f64> {
        let along = self.tangent * self.tangent.dot(force);
        along / self.mass + (force - along) / (self.mass + self.added)
    }
}

/// One chain's nodes, end nodes included, and the loads on them: positions and velocities in,
/// forces and inertias out of [`ChainNodes::load`]. Reused from one evaluation to the next.
#[derive(Debug, Clone, Default)]
pub(super) struct ChainNodes {
    /// Node positions, earth axes [m].
    pub positions: Vec<Vector3<f64>>,
    /// Node velocities, earth axes [m/s].
    pub velocities: Vec<Vector3<f64>>,
    /// Load on each node: segment tensions plus its half segments' drag and wet weight [N].
    pub forces: Vec<Vector3<f64>>,
    /// Each node's lumped inertia.
    pub inertias: Vec<NodeInertia>,
}

impl ChainNodes {
    /// Empties the positions and velocities for the next chain.
    pub fn clear(&mut self) {
        self.positions.clear();
        self.velocities.clear();
    }

    /// Adds a node at `position` [m] moving with `velocity` [m/s].
    pub fn push(&mut self, position: Vector3<f64>, velocity: Vector3<f64>) {
        self.positions.push(position);
        self.velocities.push(velocity);
    }

    /// The loads on and inertias of the nodes joined by `segments` (one node more than
    /// segments) in still water of `density` [kg/m^3].
    pub fn load(&mut self, segments: &[Segment], lines: &[LineProperties], density: f64) {
        let n = segments.len();
        let (p, v) = (&self.positions, &self.velocities);
        self.forces.clear();
        self.forces.resize(n + 1, Vector3::zeros());
        self.inertias.clear();
        for (j, seg) in segments.iter().enumerate() {
            let (tension, _, dir) = seg.tension(&p[j], &p[j + 1], &v[j], &v[j + 1]);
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
                let line = &lines[seg.line];
                let mut f = hydrodynamic_load_in_flow(line, density, &tangent, &u);
                f.z += line.wet_weight_per_length;
                load += f * share;
                inertia.mass += line.mass_per_length * share;
                inertia.added += line.normal_added_mass * share;
            };
            for_each_share(segments, i, &mut half);
            self.forces[i] += load;
            self.inertias.push(inertia);
        }
    }
}

/// Derivatives of one node's load ([`ChainNodes::forces`]) with respect to the positions
/// [N/m] and velocities [N s/m] of the node before it (index 0), itself (1) and the node after
/// it (2); zero where there is no such node.
#[derive(Debug, Clone, Copy)]
pub(super) struct NodeJacobian {
    /// With respect to positions [N/m].
    pub position: [Matrix3<f64>; 3],
    /// With respect to velocities [N s/m].
    pub velocity: [Matrix3<f64>; 3],
}

impl NodeJacobian {
    const ZERO: NodeJacobian = NodeJacobian {
        position: [Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0); 3],
        velocity: [Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0); 3],
    };

    /// `-(c_v dF/dv + c_q dF/dq)` for the neighbour `k` (0, 1, 2): a block of the Newton
    /// matrix without the mass [kg].
    pub fn newton_block(&self, k: usize, c_v: f64, c_q: f64) -> Matrix3<f64> {
        -(self.velocity[k] * c_v + self.position[k] * c_q)
    }
}

/// Derivatives of [`hydrodynamic_load_in_flow`] with respect to the unit tangent `t` and the
/// water velocity `u` [N s/m per m]: the normal part `k_n |u_n| u_n` and the tangential part
/// `k_t |u_t| u_t` with `u_t = t (t . u)`, `u_n = u - u_t`.
fn hydrodynamic_load_jacobian(
    line: &LineProperties,
    density: f64,
    t: &Vector3<f64>,
    u: &Vector3<f64>,
) -> (Matrix3<f64>, Matrix3<f64>) {
    let kn = 0.5 * density * line.normal_drag_width * line.normal_drag_coefficient;
    let kt = 0.5
        * density
        * std::f64::consts::PI
        * line.tangential_drag_diameter
        * line.tangential_drag_coefficient;
    let along = u.dot(t);
    let un = u - t * along;
    let n = un.norm();
    let identity = Matrix3::identity();
    // d(|un| un)/d(un).
    let normal = if n > 0.0 {
        (identity * n + un * un.transpose() / n) * kn
    } else {
        Matrix3::zeros()
    };
    let tt = t * t.transpose();
    let d_u = normal * (identity - tt) + tt * (2.0 * kt * along.abs());
    let d_t = -normal * (identity * along + t * u.transpose())
        + (t * u.transpose() * (2.0 * along.abs()) + identity * (along.abs() * along)) * kt;
    (d_t, d_u)
}

impl ChainNodes {
    /// The derivatives of every node's load of [`ChainNodes::load`] (same `segments`, `lines`
    /// and `density`) into `out`, one per node: the segments' tensions and the half segments'
    /// drag through each node's velocity and its tangent (the chord to its neighbours).
    pub fn jacobian(
        &self,
        segments: &[Segment],
        lines: &[LineProperties],
        density: f64,
        out: &mut Vec<NodeJacobian>,
    ) {
        let n = segments.len();
        let (p, v) = (&self.positions, &self.velocities);
        out.clear();
        out.resize(n + 1, NodeJacobian::ZERO);
        for (j, seg) in segments.iter().enumerate() {
            let (k, c) = seg.tension_jacobian(&p[j], &p[j + 1], &v[j], &v[j + 1]);
            let a = &mut out[j];
            a.position[2] += k;
            a.position[1] -= k;
            a.velocity[2] += c;
            a.velocity[1] -= c;
            let b = &mut out[j + 1];
            b.position[0] += k;
            b.position[1] -= k;
            b.velocity[0] += c;
            b.velocity[1] -= c;
        }
        for i in 0..=n {
            let (before, after) = (i.saturating_sub(1), (i + 1).min(n));
            let chord = p[after] - p[before];
            let norm = chord.norm();
            let tangent = self.inertias[i].tangent;
            let u = -v[i];
            let (mut d_t, mut d_u) = (Matrix3::zeros(), Matrix3::zeros());
            let mut half = |seg: &Segment, share: f64| {
                let (a, b) = hydrodynamic_load_jacobian(&lines[seg.line], density, &tangent, &u);
                d_t += a * share;
                d_u += b * share;
            };
            for_each_share(segments, i, &mut half);
            let node = &mut out[i];
            node.velocity[1] -= d_u;
            if norm > 0.0 {
                // The tangent is the chord from `before` to `after` normalised.
                let d_chord = d_t * (Matrix3::identity() - tangent * tangent.transpose()) / norm;
                let (lo, hi) = (if i == 0 { 1 } else { 0 }, if i == n { 1 } else { 2 });
                node.position[hi] += d_chord;
                node.position[lo] -= d_chord;
            }
        }
    }
}

/// Adds the energy of the chain of `segments` with nodes at `p` [m] moving at `v` [m/s] to
/// `energy`: strain energy of its taut segments, kinetic energy of its structural mass and the
/// potential of its wet weight, each segment's half on each of its nodes.
pub(super) fn add_chain_energy(
    energy: &mut Energy,
    segments: &[Segment],
    lines: &[LineProperties],
    p: &[Vector3<f64>],
    v: &[Vector3<f64>],
) {
    for (j, seg) in segments.iter().enumerate() {
        let line = &lines[seg.line];
        let strain = (p[j + 1] - p[j]).norm() / seg.length - 1.0;
        if strain > 0.0 {
            energy.elastic += 0.5 * seg.stiffness * strain * strain * seg.length;
        }
        let half = 0.5 * seg.length * line.mass_per_length;
        energy.kinetic += 0.5 * half * (v[j].norm_squared() + v[j + 1].norm_squared());
        energy.potential -= 0.5 * seg.length * line.wet_weight_per_length * (p[j].z + p[j + 1].z);
    }
}

/// The faired cable's segments for `scope` [m]: nominal ones from the body up and a top one
/// between one and two nominal lengths.
pub(super) fn cable_mesh(
    lines: &[LineProperties],
    options: &DynamicOptions,
    scope: f64,
) -> Vec<Segment> {
    let nominal = options.cable_segment_length;
    let n = ((scope / nominal).floor() as usize).max(2);
    let mut segments = vec![Segment::new(lines, options, 0, nominal); n - 1];
    segments.push(Segment::new(
        lines,
        options,
        0,
        scope - nominal * (n - 1) as f64,
    ));
    segments
}

/// The trailing chain's segments from the free tail up: each line in equal segments no longer
/// than the option's, the drogue first.
pub(super) fn trailing_mesh(lines: &[LineProperties], options: &DynamicOptions) -> Vec<Segment> {
    let mut segments = Vec::new();
    for line in (1..lines.len()).rev() {
        let length = lines[line].length;
        let n = ((length / options.trailing_segment_length).ceil() as usize).max(1);
        let seg = Segment::new(lines, options, line, length / n as f64);
        segments.extend(std::iter::repeat_n(seg, n));
    }
    segments
}

/// Calls `half` with each segment next to node `i` and the length of it the node carries [m]:
/// half of each, as one share where both belong to one line.
fn for_each_share(segments: &[Segment], i: usize, half: &mut impl FnMut(&Segment, f64)) {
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
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::TowedSystem;

    #[test]
    fn node_load_derivatives_equal_central_differences() {
        // A taut, moving chain of the default array and tether, against central differences
        // of `ChainNodes::load`, position and velocity columns alike.
        let system = TowedSystem::default_system();
        let mut lines = vec![system.cable_properties()];
        lines.extend(system.trailing_properties());
        let options = DynamicOptions::default();
        let segments: Vec<Segment> = (0..5)
            .map(|j| Segment::new(&lines, &options, if j < 3 { 2 } else { 1 }, 4.0))
            .collect();
        let mut nodes = ChainNodes::default();
        for i in 0..=5 {
            let s = i as f64;
            nodes.push(
                Vector3::new(-4.01 * s, 0.3 * s.sin(), 0.2 * s + 0.01 * s * s),
                Vector3::new(7.5 + 0.1 * s, 0.4 * (0.7 * s).cos(), 0.2 - 0.05 * s),
            );
        }
        let density = 1025.0;
        nodes.load(&segments, &lines, density);
        let mut jacobian = Vec::new();
        nodes.jacobian(&segments, &lines, density, &mut jacobian);
        let eps = 1e-6;
        let mut worst: f64 = 0.0;
        for moved in 0..=5 {
            for axis in 0..3 {
                for velocity in [false, true] {
                    let force_at = |sign: f64| {
                        let mut n = nodes.clone();
                        let x = if velocity {
                            &mut n.velocities[moved]
                        } else {
                            &mut n.positions[moved]
                        };
                        x[axis] += sign * eps;
                        n.load(&segments, &lines, density);
                        n.forces
                    };
                    let (plus, minus) = (force_at(1.0), force_at(-1.0));
                    for i in 0..=5 {
                        let fd = (plus[i] - minus[i]) / (2.0 * eps);
                        let analytic = match moved as isize - i as isize {
                            k @ -1..=1 => {
                                let j = &jacobian[i];
                                let m = if velocity {
                                    j.velocity[(k + 1) as usize]
                                } else {
                                    j.position[(k + 1) as usize]
                                };
                                m.column(axis).into_owned()
                            }
                            _ => Vector3::zeros(),
                        };
                        let scale = fd.norm().max(1.0);
                        worst = worst.max((fd - analytic).norm() / scale);
                        assert!(
                            (fd - analytic).norm() < 1e-4 * scale,
                            "node {i} by node {moved} axis {axis} velocity {velocity}: \
                             {fd:?} against {analytic:?}"
                        );
                    }
                }
            }
        }
        assert!(worst < 1e-4);
    }
}
