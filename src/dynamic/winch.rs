//! The winch: it pays the faired cable out or hauls it in at one rate over a communication step,
//! at most at its speed, lengthening or shortening the cable's top segment and remeshing it as
//! it goes.

use super::DynamicModel;
use super::state::vec3;

/// Cable payed out closer than this to its input is left alone [m] (rounding of the sum of
/// segment lengths).
const WINCH_TOLERANCE: f64 = 1e-9;

/// The winch over one communication step: it pays out at `rate` from `from` at `start`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct WinchRun {
    /// Start of the communication step [s].
    start: f64,
    /// Cable payed out at the start [m].
    from: f64,
    /// Rate of payout, positive paying out, at most the winch's speed [m/s].
    rate: f64,
}

impl WinchRun {
    /// Rate of payout over a part of the run that pays out `change` [m] (zero where it pays
    /// nothing), positive paying out [m/s].
    pub(super) fn rate_paying(&self, change: f64) -> f64 {
        if change == 0.0 { 0.0 } else { self.rate }
    }
}

impl DynamicModel {
    /// Cable payed out [m].
    pub fn cable_payed_out(&self) -> f64 {
        self.dynamics.cable.iter().map(|s| s.length).sum::<f64>()
            + self.dynamics.system.ship.drum_to_water
    }

    /// The winch's run over the communication step of `dt` [s] from `start` [s] towards
    /// `payed_out` [m]: one rate, at most its speed, from the cable payed out at the start, so
    /// that the input is reached at the step's end when the winch can, as a heading input is
    /// (an input that moves from call to call is followed at an even speed; a step of the input
    /// is run at full speed over as many calls as it takes).
    pub(super) fn winch_run(&self, payed_out: f64, start: f64, dt: f64) -> WinchRun {
        let from = self.cable_payed_out();
        let gap = payed_out - from;
        let winch = self.dynamics.system.winch_limits().max_speed;
        let rate = if gap.abs() < WINCH_TOLERANCE {
            0.0
        } else {
            (gap / dt).clamp(-winch, winch)
        };
        WinchRun { start, from, rate }
    }

    /// Runs the winch on its `run` until `t` [s].
    pub(super) fn run_winch(&mut self, run: &WinchRun, t: f64) {
        let change = self.winch_change(run, t);
        self.run_winch_by(run, change, t);
    }

    /// Pays out `change` [m] of the winch's `run`, ending at `t` [s].
    pub(super) fn run_winch_by(&mut self, run: &WinchRun, change: f64, t: f64) {
        self.dynamics.payout_rate = run.rate_paying(change);
        if change != 0.0 {
            self.pay_out(change, t);
        }
    }

    /// The cable the winch pays out (negative: hauls in) from now to `t` [s] on `run` [m]
    /// (the cable payed out is measured again, so that rounding does not add up).
    pub(super) fn winch_change(&self, run: &WinchRun, t: f64) -> f64 {
        if run.rate == 0.0 {
            return 0.0;
        }
        let change = run.from + run.rate * (t - run.start) - self.cable_payed_out();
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
