//! The time-domain model of one towed system: its state and how it advances over a
//! communication step. The right-hand side is [`super::dynamics`], the time scheme
//! [`super::scheme`]; starting, the winch, the outputs and the serialized state have their own
//! modules.

use super::dynamics::Dynamics;
use super::options::MAX_NODE_STEPS_PER_CALL;
use super::scheme::SemiImplicitEuler;
use super::{DynamicError, DynamicInputs};
use crate::fault_injection::Fault;
use crate::system::TowedSystem;
use nalgebra::Vector3;

/// The time-domain model of one towed system.
#[derive(Debug, Clone)]
pub struct DynamicModel {
    pub(super) dynamics: Dynamics,
    pub(super) scheme: SemiImplicitEuler,
    /// Model time [s].
    pub(super) time: f64,
    /// Positions, laid out as [`super::state::Layout`] says.
    pub(super) q: Vec<f64>,
    /// Velocities, laid out as [`super::state::Layout`] says.
    pub(super) v: Vec<f64>,
    /// Longest internal step [s].
    pub(super) max_step: f64,
}

impl DynamicModel {
    /// The internal step the model uses at most [s].
    pub fn max_internal_step(&self) -> f64 {
        self.max_step
    }

    /// Longest `dt` one [`DynamicModel::advance`] takes [s]: [`MAX_NODE_STEPS_PER_CALL`] over
    /// the node count, in internal steps.
    pub fn max_advance(&self) -> f64 {
        MAX_NODE_STEPS_PER_CALL / self.node_count() as f64 * self.max_step
    }

    /// The ship's yaw rate over the last communication step (or the start's), positive =
    /// starboard [rad/s].
    pub fn ship_yaw_rate(&self) -> f64 {
        self.dynamics.ship.yaw_rate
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
        let longest = if crate::fault_injection::injected(Fault::NoNodeStepLimit) {
            f64::INFINITY
        } else {
            self.max_advance()
        };
        if !(dt.is_finite() && dt > 0.0 && dt <= longest) {
            return Err(DynamicError::InvalidInput {
                name: "communication step [s]",
                value: dt,
                allowed: format!("(0, {longest}]"),
            });
        }
        let (speed, rate, payed_out) = self.check_inputs(inputs, dt)?;
        let d = &mut self.dynamics;
        d.ship
            .restart(&d.system.ship, self.time, speed, rate, inputs.drift_angle);
        let steps = (dt / self.max_step).ceil().max(1.0) as usize;
        let h = dt / steps as f64;
        let start = self.time;
        for i in 0..steps {
            let t = start + h * i as f64;
            self.scheme
                .step(&mut self.dynamics, t, h, &mut self.q, &mut self.v);
            self.run_winch(payed_out, h, t + h);
        }
        self.time = start + dt;
        if !self.q.iter().chain(self.v.iter()).all(|x| x.is_finite()) {
            return Err(DynamicError::NotFinite { time: self.time });
        }
        Ok(())
    }
}
