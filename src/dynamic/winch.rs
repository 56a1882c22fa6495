//! The winch: it pays the faired cable out or hauls it in at most at its speed, lengthening or
//! shortening the cable's top segment and remeshing it as it goes.

use super::DynamicModel;
use super::state::vec3;

/// Cable payed out closer than this to its input is left alone [m] (rounding of the sum of
/// segment lengths).
const WINCH_TOLERANCE: f64 = 1e-9;

impl DynamicModel {
    /// Cable payed out [m].
    pub fn cable_payed_out(&self) -> f64 {
        self.dynamics.cable.iter().map(|s| s.length).sum::<f64>()
            + self.dynamics.system.ship.drum_to_water
    }

    /// Runs the winch over one internal step of `h` [s] ending at `t` [s] towards `payed_out`
    /// [m]: it runs at its speed until it reaches the input, wherever that falls in the
    /// communication step (so the run does not depend on the step).
    pub(super) fn run_winch(&mut self, payed_out: f64, h: f64, t: f64) {
        let change = self.winch_change(payed_out, h);
        self.dynamics.payout_rate = change / h;
        if change != 0.0 {
            self.pay_out(change, t);
        }
    }

    /// The cable the winch pays out (negative: hauls in) over `h` [s] towards `payed_out` [m]
    /// [m].
    pub(super) fn winch_change(&self, payed_out: f64, h: f64) -> f64 {
        let winch = self.dynamics.options.winch_speed;
        let change = (payed_out - self.cable_payed_out()).clamp(-winch * h, winch * h);
        if change.abs() < WINCH_TOLERANCE {
            0.0
        } else {
            change
        }
    }

    /// Lengthens (or shortens, `change` < 0) the cable's top segment by `change` [m] at time
    /// `t` [s], splitting it when it reaches twice the nominal length and merging it with the
    /// one below when it falls under the nominal length. Mass per unstretched length is kept,
    /// so the line's mass is always `m` times its unstretched length; cable leaving or
    /// reaching the drum takes the momentum of its node.
    pub(super) fn pay_out(&mut self, change: f64, t: f64) {
        let nominal = self.dynamics.options.cable_segment_length;
        let top = self.dynamics.cable.len() - 1;
        let length = self.dynamics.cable[top].length + change;
        self.dynamics.cable[top].length = length;
        let layout = self.dynamics.layout();
        if length >= 2.0 * nominal {
            // New node `nominal` above the highest free node, on the straight top segment.
            let i = if top == 0 {
                layout.body()
            } else {
                layout.cable_node(top)
            };
            let (below, below_v) = (vec3(&self.q, i), vec3(&self.v, i));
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
}
