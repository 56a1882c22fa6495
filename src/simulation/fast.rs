//! Fast mode (docs/physics.md Sec. 6): the QUICKTOW metamodel at the turn-rate front end's
//! estimate, its inputs clamped into the envelope it was fitted over. [`FastModel`] is the
//! one place the metamodel is clamped and evaluated: the FMU's [`FastEngine`], the filter
//! tuner ([`crate::tuning`]) and the calibration ([`crate::calibration`]) all use it.

use super::Variables;
use super::engine::{Context, Engine, Evaluation, chord_shape};
use super::events::{EnvelopeInput, Event, SimulationError};
use super::models::Models;
use super::outputs::ModelOutputs;
use super::parameters::Mode;
use crate::metamodel::{
    AZIMUTH, DEPRESSION, HeadingDifferenceModel, Metamodel, TENSION, array_placement,
    towpoint_force,
};
use crate::ship;
use crate::snapshot::{Reader, SnapshotError, Writer};
use crate::system::Ship;
use crate::tow_shape::TowShape;
use crate::turn_rate::{TurnFilterConstants, TurnRateEstimate, TurnRateFrontEnd, TurnRateSource};
use crate::units::{FOOT, KNOT};

/// A metamodel ready to evaluate: its envelope in SI and the heading-difference model chosen.
#[derive(Debug, Clone, Copy)]
pub struct FastModel<'a> {
    metamodel: &'a Metamodel,
    heading_difference: HeadingDifferenceModel,
    /// Speed range [m/s].
    speed: (f64, f64),
    /// Largest turn-rate magnitude [rad/s].
    turn_rate: f64,
    /// Cable payed out range [m].
    cable_payed_out: (f64, f64),
}

/// How far past an edge of the envelope, relative to the edge, an input is still taken as on
/// it (clamped without a warning): rounding, not a user's choice, puts an input there (a turn
/// rate differenced from headings at the edge's rate, a speed converted from knots).
const EDGE_TOLERANCE: f64 = 1e-9;

/// The inputs of one evaluation, clamped into the envelope.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clamped {
    /// Ship speed [m/s], turn rate [rad/s], cable payed out [m], clamped.
    pub speed: f64,
    pub turn_rate: f64,
    pub cable_payed_out: f64,
    /// Which were outside, in [`EnvelopeInput`] order.
    pub outside: [bool; 3],
}

impl Clamped {
    /// Whether any input was outside the envelope.
    pub fn any(&self) -> bool {
        self.outside.iter().any(|o| *o)
    }
}

impl<'a> FastModel<'a> {
    /// `metamodel` with `heading_difference` giving the heading difference.
    pub fn new(metamodel: &'a Metamodel, heading_difference: HeadingDifferenceModel) -> Self {
        let envelope = metamodel.envelope();
        FastModel {
            metamodel,
            heading_difference,
            speed: (envelope.speed_kn.0 * KNOT, envelope.speed_kn.1 * KNOT),
            turn_rate: envelope.turn_rate_deg_per_s.to_radians(),
            cable_payed_out: (
                envelope.cable_payed_out_ft.0 * FOOT,
                envelope.cable_payed_out_ft.1 * FOOT,
            ),
        }
    }

    /// The envelope of `input`: its lowest and highest value [SI].
    pub fn envelope(&self, input: EnvelopeInput) -> (f64, f64) {
        match input {
            EnvelopeInput::Speed => self.speed,
            EnvelopeInput::TurnRate => (-self.turn_rate, self.turn_rate),
            EnvelopeInput::CablePayedOut => self.cable_payed_out,
        }
    }

    /// Ship speed [m/s], turn rate [rad/s] and cable payed out [m] clamped into the envelope.
    pub fn clamp(&self, speed: f64, turn_rate: f64, cable_payed_out: f64) -> Clamped {
        let inputs = [speed, turn_rate, cable_payed_out];
        let mut out = [0.0; 3];
        let mut outside = [false; 3];
        for (k, input) in [
            EnvelopeInput::Speed,
            EnvelopeInput::TurnRate,
            EnvelopeInput::CablePayedOut,
        ]
        .into_iter()
        .enumerate()
        {
            let (low, high) = self.envelope(input);
            out[k] = inputs[k].clamp(low, high);
            outside[k] = (inputs[k] - out[k]).abs() > EDGE_TOLERANCE * low.abs().max(high.abs());
        }
        Clamped {
            speed: out[0],
            turn_rate: out[1],
            cable_payed_out: out[2],
            outside,
        }
    }

    /// Every output at the clamped inputs `c`.
    pub fn evaluate(&self, c: &Clamped) -> ModelOutputs {
        let v = self.metamodel.evaluate(
            self.heading_difference,
            c.speed / KNOT,
            c.turn_rate.to_degrees(),
            c.cable_payed_out / FOOT,
        );
        // The metamodel's outputs are in its file's units (crate::metamodel::OUTPUTS).
        ModelOutputs {
            heading_difference: v[0].to_radians(),
            body_depth: v[1],
            body_trail: v[2],
            body_cross_trail: v[3],
            body_roll: v[4].to_radians(),
            body_pitch: v[5].to_radians(),
            body_yaw: v[6].to_radians(),
            body_speed: v[7],
            towpoint_tension: v[TENSION],
            // The tension along the cable's angles: its magnitude is the tension's by
            // construction.
            towpoint_force: towpoint_force(
                v[TENSION],
                v[DEPRESSION].to_radians(),
                v[AZIMUTH].to_radians(),
            ),
            array: array_placement(&v),
        }
    }

    /// The heading difference alone [rad] at the clamped inputs `c`: the same value as
    /// [`FastModel::evaluate`]'s, without the tables of the other outputs when the paper's
    /// form gives it.
    pub fn heading_difference(&self, c: &Clamped) -> f64 {
        let (u, r, l) = (
            c.speed / KNOT,
            c.turn_rate.to_degrees(),
            c.cable_payed_out / FOOT,
        );
        let deg = match self.heading_difference {
            HeadingDifferenceModel::PaperDegree2 => self
                .metamodel
                .heading_difference_degree2
                .heading_difference_deg(u, r, l),
            HeadingDifferenceModel::PaperDegree4 => self
                .metamodel
                .heading_difference_degree4
                .heading_difference_deg(u, r, l),
            HeadingDifferenceModel::Table => {
                self.metamodel
                    .evaluate(HeadingDifferenceModel::Table, u, r, l)[0]
            }
        };
        deg.to_radians()
    }
}

/// How much further to starboard of the lines a ship drifting at `beta` [rad] heads than the
/// metamodel's ship, whose drift angle is the system's formula, at the clamped inputs `c`
/// [rad]: the difference of the drift angles and of the tow point's lags (paper Eq. 30). The
/// lines are taken to follow the tow point's track as they do the formula's (the change of the
/// tow point's turn radius with the drift angle, a fraction of a per cent, is left out).
pub fn drift_correction(ship: &Ship, c: &Clamped, beta: f64) -> f64 {
    if c.turn_rate == 0.0 {
        return beta;
    }
    let own = ship::turn_geometry_with_drift(ship, c.speed, c.turn_rate, beta);
    let formula = ship::turn_geometry(ship, c.speed, c.turn_rate);
    (own.drift_angle + own.towpoint_lag) - (formula.drift_angle + formula.towpoint_lag)
}

/// Fast mode behind the front end: the state it keeps is which envelope excursions were
/// warned about and which metamodel file the outputs come from.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct FastEngine {
    /// Per input of [`EnvelopeInput`] order: it is outside the envelope and that was said;
    /// cleared when it is back inside, so that the next excursion is said again.
    excursions: [bool; 3],
    /// FNV-1a digest of the metamodel file the outputs come from (0: none yet), so that a
    /// state restored over a different file is refused instead of continued.
    metamodel_digest: u64,
}

impl FastEngine {
    /// Reads what [`Engine::write_state`] wrote.
    pub fn read_state(r: &mut Reader<'_>) -> Result<FastEngine, SnapshotError> {
        Ok(FastEngine {
            excursions: [r.bool()?, r.bool()?, r.bool()?],
            metamodel_digest: r.u64()?,
        })
    }

    /// The metamodel at `estimate`, or held below the solver's minimum speed.
    fn evaluate(
        &mut self,
        context: &mut Context<'_>,
        estimate: &TurnRateEstimate,
        front_end: &TurnRateFrontEnd,
    ) -> Result<Evaluation, SimulationError> {
        let minimum = context.minimum_speed()?;
        if estimate.speed < minimum {
            return Ok(Evaluation::SpeedBelowMinimum {
                speed: estimate.speed,
                minimum,
                turn_rate: estimate.rate,
            });
        }
        let loaded = context
            .models
            .metamodel()
            .ok_or(SimulationError::Internal("the metamodel is not loaded"))?;
        let model = FastModel::new(&loaded.model, context.parameters.fast_heading_difference);
        let clamped = model.clamp(
            estimate.speed,
            estimate.rate,
            context.inputs.cable_payed_out,
        );
        let rate_origin = match (front_end.source(), front_end.filter_on()) {
            (TurnRateSource::Heading, true) => " (from ship.heading, filtered)",
            (TurnRateSource::Heading, false) => " (from ship.heading)",
            (TurnRateSource::YawRate, true) => " (from ship.yawRate, filtered)",
            (TurnRateSource::YawRate, false) => " (from ship.yawRate)",
        };
        for (k, (input, value, origin)) in [
            (
                EnvelopeInput::Speed,
                estimate.speed,
                " (the mean of the last two samples)",
            ),
            (EnvelopeInput::TurnRate, estimate.rate, rate_origin),
            (
                EnvelopeInput::CablePayedOut,
                context.inputs.cable_payed_out,
                "",
            ),
        ]
        .into_iter()
        .enumerate()
        {
            if !clamped.outside[k] {
                self.excursions[k] = false;
            } else if !self.excursions[k] {
                self.excursions[k] = true;
                let (low, high) = model.envelope(input);
                context.events.push(Event::InputClamped {
                    input,
                    origin,
                    value,
                    low,
                    high,
                });
            }
        }
        let mut outputs = model.evaluate(&clamped);
        if let Some(beta) = context.through_water().drift_angle {
            let ship = &context.models.solver()?.system().ship;
            outputs = outputs.turned(drift_correction(ship, &clamped, beta));
        }
        Ok(Evaluation::Outputs {
            model: outputs,
            turn_rate: clamped.turn_rate,
            // Version C uses the ship's own speed: it is geometry, not the metamodel.
            speed: estimate.speed,
            clamped: clamped.any(),
        })
    }
}

impl Engine for FastEngine {
    fn mode(&self) -> Mode {
        Mode::Fast
    }

    fn prepare(&mut self, context: &mut Context<'_>) -> Result<(), SimulationError> {
        self.metamodel_digest = context.models.ensure_metamodel(
            context.parameters,
            self.metamodel_digest,
            context.events,
        )?;
        Ok(())
    }

    /// Fast mode filters with the constants its metamodel file carries.
    fn filter_constants(&self, models: &super::models::Models) -> TurnFilterConstants {
        models
            .metamodel()
            .map_or_else(TurnFilterConstants::default, |m| m.model.turn_filter)
    }

    fn initialize(
        &mut self,
        context: &mut Context<'_>,
        front_end: &TurnRateFrontEnd,
        estimate: &TurnRateEstimate,
    ) -> Result<Evaluation, SimulationError> {
        self.evaluate(context, estimate, front_end)
    }

    fn step(
        &mut self,
        context: &mut Context<'_>,
        front_end: &mut TurnRateFrontEnd,
        h: f64,
    ) -> Result<Evaluation, SimulationError> {
        let estimate = context.estimate(front_end, h)?;
        self.evaluate(context, &estimate, front_end)
    }

    fn write_state(&self, w: &mut Writer) {
        for said in self.excursions {
            w.bool(said);
        }
        w.u64(self.metamodel_digest);
    }

    /// The metamodel solves no line: the straight chord of the outputs.
    fn shape(
        &mut self,
        models: &Models,
        variables: &Variables,
        cable_points: usize,
        trailing_points: usize,
    ) -> Result<TowShape, SimulationError> {
        chord_shape(models, variables, cable_points, trailing_points)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shipped() -> Metamodel {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("fmu-build/resources")
            .join(super::super::SHIPPED_METAMODEL);
        Metamodel::from_json(&std::fs::read_to_string(path).unwrap(), "shipped").unwrap()
    }

    #[test]
    fn heading_difference_alone_is_the_full_evaluations_bit_for_bit_in_and_out_of_the_envelope() {
        // The tuner and the calibration use the heading difference alone; the FMU the full
        // evaluation: the same number, so that a filter tuned on one is the other's.
        let metamodel = shipped();
        for model in HeadingDifferenceModel::ALL {
            let fast = FastModel::new(&metamodel, model);
            for (speed, rate, cable) in [
                (7.7, 0.01, 160.0),
                (3.0, -0.05, 500.0),
                (20.0, 0.0, 20.0),
                (12.0, -0.004, 100.0),
            ] {
                let c = fast.clamp(speed, rate, cable);
                assert_eq!(
                    fast.heading_difference(&c).to_bits(),
                    fast.evaluate(&c).heading_difference.to_bits(),
                    "{model:?} at {speed} m/s, {rate} rad/s, {cable} m"
                );
            }
        }
    }

    #[test]
    fn inputs_outside_the_envelope_are_clamped_to_its_edges_and_flagged() {
        let metamodel = shipped();
        let fast = FastModel::new(&metamodel, HeadingDifferenceModel::Table);
        let envelope = metamodel.envelope();
        let c = fast.clamp(0.1, 1.0, 1e4);
        assert_eq!(c.outside, [true, true, true]);
        assert!((c.speed - envelope.speed_kn.0 * KNOT).abs() < 1e-12);
        assert!((c.turn_rate - envelope.turn_rate_deg_per_s.to_radians()).abs() < 1e-15);
        assert!((c.cable_payed_out - envelope.cable_payed_out_ft.1 * FOOT).abs() < 1e-9);
        let inside = fast.clamp(15.0 * KNOT, 0.0, 520.0 * FOOT);
        assert!(!inside.any());
        assert_eq!(inside.speed, 15.0 * KNOT);
    }

    #[test]
    fn a_turn_rate_differenced_from_headings_at_the_envelopes_edge_is_on_the_edge_not_outside() {
        // The ship turning at the envelope's turn rate, its rate differenced from the headings
        // of 0.2 s steps as the heading source does: rounding puts some of those rates a few
        // ulps past the edge, which is no excursion to warn of.
        let metamodel = shipped();
        let fast = FastModel::new(&metamodel, HeadingDifferenceModel::Table);
        let edge = metamodel.envelope().turn_rate_deg_per_s.to_radians();
        let heading = |time: f64| edge * time;
        let rates: Vec<f64> = (0..900)
            .map(|step| {
                let time = step as f64 * 0.2;
                crate::turn_rate::rate_from_headings(heading(time), heading(time + 0.2), 0.2)
            })
            .collect();
        assert!(
            rates.iter().any(|rate| *rate > edge),
            "no rate past the edge"
        );
        for rate in rates {
            let c = fast.clamp(15.0 * KNOT, rate, 520.0 * FOOT);
            assert!(!c.any(), "{rate} rad/s flagged, edge {edge}");
            assert!(c.turn_rate <= edge);
        }
        // A real excursion still is one.
        assert!(fast.clamp(15.0 * KNOT, edge * 1.001, 520.0 * FOOT).outside[1]);
    }
}
