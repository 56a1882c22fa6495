//! The winch as operators run it (`winch.mode`): to a length (`cablePayedOut`, the default), at a
//! rate (`winch.rate`), holding a tension (`winch.tensionDemand`) or the body's depth
//! (`winch.depthDemand`), always within the drum's limits ([`WinchLimits`]).
//!
//! The law is the same in every mode (docs/dynamic-model.md, "The winch"): the cable the
//! steady solver needs for the demand at the ship's speed and turn rate (one Newton step of the
//! steady inverse per communication step, from the last one: the feed-forward), plus an
//! integral trim on the error of the outputs the mode gives, is the length the winch runs
//! to, at most at its speed and acceleration and braking to stop there. In length mode the
//! engine takes `cablePayedOut` as it always has.

use super::events::{Event, RangeError, SimulationError};
use super::outputs::Outputs;
use crate::error::SolveError;
use crate::snapshot::{Reader, SnapshotError, Writer, finite};
use crate::steady::{Condition, SteadySolution, SteadySolver, WarmStart};
use crate::system::WinchLimits;

/// `winch.mode`: what the winch is run by.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum WinchMode {
    /// `cablePayedOut` is the length to run to (fast and accurate mode take it at once,
    /// dynamic mode's winch runs to it at its speed).
    #[default]
    Length,
    /// `winch.rate`: paying out (positive) or hauling in at a rate [m/s].
    Rate,
    /// `winch.tensionDemand`: paying out above it, hauling in below; rendering above the
    /// rated tension.
    Tension,
    /// `winch.depthDemand`: holding the body at a depth.
    Depth,
}

/// The winch's inputs over a step, with the limits and the ship's motion the feed-forward
/// solves at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WinchSetting {
    /// What the winch is run by.
    pub mode: WinchMode,
    /// `cablePayedOut` [m].
    pub cable_payed_out: f64,
    /// `winch.rate` [m/s].
    pub rate: f64,
    /// `winch.tensionDemand` [N].
    pub tension_demand: f64,
    /// `winch.depthDemand` [m].
    pub depth_demand: f64,
    /// The drum's limits.
    pub limits: WinchLimits,
    /// Ship speed through the water [m/s].
    pub ship_speed: f64,
    /// Turn rate the model uses [rad/s].
    pub turn_rate: f64,
    /// Drift angle [rad]; `None`: the system's formula.
    pub drift_angle: Option<f64>,
    /// The faired cable's axial stiffness over its scope now, EA / scope [N/m] (tension mode's;
    /// 0 in the others).
    pub cable_stiffness: f64,
    /// The cable's immersed scope now [m].
    pub scope: f64,
    /// The mode's outputs are steady (fast, accurate): the trim may act as fast as the steps
    /// come; a time-domain model's body lags, and its trim acts slowly.
    pub steady_outputs: bool,
}

/// What the feed-forward holds: a depth or a tow-point tension.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Held {
    /// Body depth [m].
    Depth(f64),
    /// Tow-point tension [N].
    Tension(f64),
}

impl Held {
    fn goal(self) -> f64 {
        match self {
            Held::Depth(x) | Held::Tension(x) => x,
        }
    }

    fn of_solution(self, s: &SteadySolution) -> f64 {
        match self {
            Held::Depth(_) => s.placement.body_depth,
            Held::Tension(_) => s.placement.towpoint_tension,
        }
    }

    fn of_outputs(self, o: &Outputs) -> f64 {
        match self {
            Held::Depth(_) => o.placement.body_depth,
            Held::Tension(_) => o.placement.towpoint_tension,
        }
    }

    fn input(self) -> (&'static str, &'static str) {
        match self {
            Held::Depth(_) => ("winch.depthDemand", "m"),
            Held::Tension(_) => ("winch.tensionDemand", "N"),
        }
    }
}

/// Cable step of the feed-forward's slope, a finite difference [m].
const SLOPE_STEP: f64 = 0.5;

/// Step of the feed-forward back to shorter cable where the tension falls with more [m].
const BACK_STEP: f64 = 5.0;

/// Most the feed-forward moves in one Newton step [m]: the steady map bends (depth flattens,
/// tension steepens with scope), so a long step is taken over several.
const MAX_NEWTON_STEP: f64 = 100.0;

/// Newton steps of the feed-forward at initialization, and when it is within this of its
/// root it stops [m].
const START_NEWTON_STEPS: usize = 30;
const START_TOLERANCE: f64 = 1e-6;

/// The trim's time constant [s]: with steady outputs, the error of the mode's model against
/// the steady solver's (fast mode's fit) is trimmed out within seconds; a time-domain body
/// lags the winch by some tens of seconds, and a trim as fast would integrate that lag into
/// an overshoot, so its trim only takes out a lasting difference.
const TRIM_TIME_STEADY: f64 = 5.0;
const TRIM_TIME_DYNAMIC: f64 = 60.0;

/// The time a towed body takes to answer a change of the ship's speed or turn rate, in
/// transits of its scope at the ship's speed: the feed-forward solves at the ship's condition
/// lagged by it, so that it moves the winch as the body moves, not before.
const RESPONSE_TRANSITS: f64 = 1.0;
/// The least speed the response time is taken at [m/s] (the solver's minimum is some 0.5 m/s).
const MIN_LAG_SPEED: f64 = 0.5;
/// The proportional gain on a time-domain body's depth error, over the feed-forward's slope
/// [-]: half the cable the steady map says the error is worth, paid out or hauled in at once
/// (at 1 the winch hunts at 0.16 m/s in steady tow on the body's small oscillations; at 0.5 it
/// stands still).
const PROPORTIONAL_GAIN: f64 = 0.5;

/// Most the trim adds to the feed-forward, either way [m]: it takes out a model's error
/// against the steady solver, some decimetres to metres.
const MAX_TRIM: f64 = 10.0;

/// Tension mode: the time the winch takes to close on the steady length [s] (slowly: the
/// tension answers the winch at once through the cable's stretch).
const TENSION_APPROACH_TIME: f64 = 60.0;
/// Tension mode: the fastest the winch closes on the steady length [m/s]. Hauling in raises
/// the tension by the drag of the cable and body moving faster through the water (some 12 kN
/// per m/s on the default tow at 15 kn, 40 % of its tension): at 0.05 m/s that is 2 %.
const TENSION_APPROACH_SPEED: f64 = 0.05;
/// Tension mode: the time in which its rendering (paying out above the demand, hauling in
/// below) takes out a tension error [s]: the winch's speed is the error over the cable's axial
/// stiffness per length times this (or twice the step, if longer: a loop closed faster than
/// the steps come would ring).
const RENDER_TIME: f64 = 1.0;

/// The winch's state: where it is, how fast it runs, and its law's memory.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WinchControl {
    /// Cable payed out [m].
    length: f64,
    /// Speed over the last step, positive paying out [m/s].
    speed: f64,
    /// The steady inverse's cable for the demand [m] and its slope (demand's unit per m);
    /// `None` before the first solve.
    feed_forward: Option<(f64, f64)>,
    /// The integral trim added to the feed-forward [m].
    trim: f64,
    /// The ship's speed [m/s] and turn rate [rad/s] the feed-forward solves at: with a
    /// time-domain model's outputs, lagged by the body's response (see [`RESPONSE_TRANSITS`]).
    condition: Option<(f64, f64)>,
    /// The feed-forward's own warm start of the steady solver.
    warm: Option<WarmStart>,
    /// An over-tension has been warned about and not ended since.
    over_tension: bool,
    /// A demand beyond the drum's limits has been warned about and not ended since.
    limited: bool,
}

/// How far outside `[min, max]` a value is checked to be [m]: rounding of the steps' sums.
const LENGTH_SLACK: f64 = 1e-9;

impl WinchControl {
    /// Cable payed out [m].
    pub fn length(&self) -> f64 {
        self.length
    }

    /// A winch at rest with `cable` [m] out (length mode's start, without the law).
    pub fn start_at(&mut self, cable: f64) {
        *self = WinchControl {
            length: cable,
            ..WinchControl::default()
        };
    }

    /// The cable payed out the engine is to have at initialization [m] in the modes with a law
    /// (length mode starts with [`WinchControl::start_at`]): the input in rate mode, the
    /// steady inverse of the demand in tension and depth mode.
    pub fn start(
        &mut self,
        setting: &WinchSetting,
        solver: &SteadySolver,
        events: &mut Vec<Event>,
    ) -> Result<f64, SimulationError> {
        *self = WinchControl::default();
        let WinchLimits {
            min_length,
            max_length,
            ..
        } = setting.limits;
        match held(setting)? {
            None => self.length = self.within_drum(setting.cable_payed_out, setting, events),
            Some(target) => {
                self.condition = Some((setting.ship_speed, setting.turn_rate));
                self.length = setting.cable_payed_out.clamp(min_length, max_length);
                for _ in 0..START_NEWTON_STEPS {
                    let before = self.feed_forward.map(|(l, _)| l);
                    let Some((after, _)) = self.newton(setting, target, solver, events) else {
                        break;
                    };
                    if before.is_some_and(|b| (after - b).abs() < START_TOLERANCE) {
                        break;
                    }
                }
                if let Some((l, _)) = self.feed_forward {
                    self.length = l;
                }
            }
        }
        Ok(self.length)
    }

    /// The cable payed out the engine is to have at the end of a step of `h` [s], from the
    /// outputs `measured` at its start, in the modes with a law (in length mode the engine
    /// takes `cablePayedOut` itself).
    pub fn step(
        &mut self,
        setting: &WinchSetting,
        measured: &Outputs,
        h: f64,
        solver: &SteadySolver,
        events: &mut Vec<Event>,
    ) -> Result<f64, SimulationError> {
        let h = whole_nanoseconds(h);
        let limits = &setting.limits;
        let (target, cap) = match held(setting)? {
            None => {
                let rate = setting.rate;
                let end = if rate > 0.0 {
                    limits.max_length
                } else if rate < 0.0 {
                    limits.min_length
                } else {
                    self.length
                };
                self.warn_at_drum_end(rate, setting, events);
                (end, rate.abs().min(limits.max_speed))
            }
            Some(target) => {
                let setting = &self.lagged(setting, h);
                let (feed_forward, slope) = self
                    .newton(setting, target, solver, events)
                    .unwrap_or((self.length, 0.0));
                if slope > 0.0 && !self.limited {
                    let error = target.goal() - target.of_outputs(measured);
                    let time = if setting.steady_outputs {
                        TRIM_TIME_STEADY
                    } else {
                        TRIM_TIME_DYNAMIC
                    };
                    // Anti-windup: no integration while the winch runs flat out towards
                    // its command (the error is then the winch's lag, not the model's) or
                    // is held at an end of the drum.
                    let command = feed_forward + self.trim;
                    let running = (command - self.length).abs() > limits.max_speed * h;
                    let pinned = (command >= limits.max_length && error > 0.0)
                        || (command <= limits.min_length && error < 0.0);
                    if !(running || pinned) {
                        self.trim += (h / time).min(1.0) * error / slope;
                        self.trim = self.trim.clamp(-MAX_TRIM, MAX_TRIM);
                    }
                }
                // A time-domain body's depth error, fed back at once (tension mode renders
                // instead).
                let proportional = match target {
                    Held::Depth(goal)
                        if !setting.steady_outputs && slope > 0.0 && !self.limited =>
                    {
                        (PROPORTIONAL_GAIN * (goal - measured.placement.body_depth) / slope)
                            .clamp(-MAX_TRIM, MAX_TRIM)
                    }
                    _ => 0.0,
                };
                let command = (feed_forward + self.trim + proportional)
                    .clamp(limits.min_length, limits.max_length);
                if let Held::Tension(goal) = target {
                    // Towards the steady length slowly, and rendering: paying out while the
                    // tension is above the demand, hauling in while below.
                    let approach = ((command - self.length) / TENSION_APPROACH_TIME)
                        .clamp(-TENSION_APPROACH_SPEED, TENSION_APPROACH_SPEED);
                    let damping = setting.cable_stiffness * RENDER_TIME.max(2.0 * h);
                    let render = (measured.placement.towpoint_tension - goal) / damping;
                    return Ok(self.run_at(approach + render, h, limits));
                }
                (command, limits.max_speed)
            }
        };
        Ok(self.run_towards(target, cap, h, limits))
    }

    /// After the epilogue: the winch where the engine put it, its speed over the step of `h`
    /// [s] (none: initialization) in `mode`, and the over-tension flag, warned once per
    /// excursion.
    pub fn conclude(
        &mut self,
        outputs: &mut Outputs,
        (mode, h): (WinchMode, Option<f64>),
        limits: &WinchLimits,
        events: &mut Vec<Event>,
    ) {
        let reached = outputs.cable_payed_out;
        self.speed = match h {
            // In length mode the speed is only an output (the law does not run on it).
            Some(h) if mode == WinchMode::Length => (reached - self.length) / h,
            Some(h) => (reached - self.length) / whole_nanoseconds(h),
            None => 0.0,
        };
        self.length = reached;
        outputs.winch_speed = self.speed;
        let tension = outputs.placement.towpoint_tension;
        outputs.winch_over_tension = tension > limits.rated_tension;
        if outputs.winch_over_tension && !self.over_tension {
            events.push(Event::WinchOverTension {
                tension,
                rated: limits.rated_tension,
            });
        }
        self.over_tension = outputs.winch_over_tension;
    }

    /// The winch run towards `target` [m] over `h` [s] at most at `cap` [m/s], its
    /// acceleration bounded and braking to stop at the target; the cable it reaches [m].
    fn run_towards(&self, target: f64, cap: f64, h: f64, limits: &WinchLimits) -> f64 {
        let gap = target - self.length;
        let a = limits.max_acceleration;
        let wanted = gap.signum() * cap.min(gap.abs() / h).min((2.0 * a * gap.abs()).sqrt());
        self.run_at(wanted, h, limits)
    }

    /// The winch run at `wanted` [m/s] over `h` [s] as far as its speed and acceleration
    /// allow, braking to stop at the drum's ends; the cable it reaches [m].
    fn run_at(&self, wanted: f64, h: f64, limits: &WinchLimits) -> f64 {
        let a = limits.max_acceleration;
        let room = if wanted > 0.0 {
            limits.max_length - self.length
        } else {
            self.length - limits.min_length
        }
        .max(0.0);
        let most = limits.max_speed.min(room / h).min((2.0 * a * room).sqrt());
        let speed = wanted
            .clamp(-most, most)
            .clamp(self.speed - a * h, self.speed + a * h);
        (self.length + speed * h).clamp(limits.min_length, limits.max_length)
    }

    /// `cable` [m] within the drum's limits, warned once when it is not.
    fn within_drum(&mut self, cable: f64, setting: &WinchSetting, events: &mut Vec<Event>) -> f64 {
        let WinchLimits {
            min_length,
            max_length,
            ..
        } = setting.limits;
        let within = cable.clamp(min_length, max_length);
        if within != cable {
            events.push(Event::WinchLimited {
                input: "cablePayedOut",
                unit: "m",
                value: cable,
                reachable: (min_length, max_length),
                cable: within,
            });
        }
        within
    }

    /// Warns once per excursion that rate mode's winch has stopped at an end of the drum.
    fn warn_at_drum_end(&mut self, rate: f64, setting: &WinchSetting, events: &mut Vec<Event>) {
        let l = &setting.limits;
        let at_end = (rate > 0.0 && self.length >= l.max_length - LENGTH_SLACK)
            || (rate < 0.0 && self.length <= l.min_length + LENGTH_SLACK);
        if at_end && !self.limited {
            events.push(Event::WinchLimited {
                input: "winch.rate",
                unit: "m/s",
                value: rate,
                reachable: (l.min_length, l.max_length),
                cable: self.length,
            });
        }
        self.limited = at_end;
    }

    /// `setting` with the ship's condition the feed-forward solves at over a step of `h` [s]:
    /// as it is with steady outputs; else lagged, first order, by the body's response time.
    fn lagged(&mut self, setting: &WinchSetting, h: f64) -> WinchSetting {
        let now = (setting.ship_speed, setting.turn_rate);
        let (speed, rate) = match self.condition {
            Some((speed, rate)) if !setting.steady_outputs => {
                let response = RESPONSE_TRANSITS * setting.scope / speed.max(MIN_LAG_SPEED);
                let a = (h / response).min(1.0);
                (speed + a * (now.0 - speed), rate + a * (now.1 - rate))
            }
            _ => now,
        };
        self.condition = Some((speed, rate));
        WinchSetting {
            ship_speed: speed,
            turn_rate: rate,
            ..*setting
        }
    }

    /// One Newton step of the steady inverse for `target` from the last feed-forward (or the
    /// winch's cable), within the drum's limits; the feed-forward and its slope, or `None`
    /// (with an event) where the steady solver has no answer, the last being held.
    fn newton(
        &mut self,
        setting: &WinchSetting,
        target: Held,
        solver: &SteadySolver,
        events: &mut Vec<Event>,
    ) -> Option<(f64, f64)> {
        let WinchLimits {
            min_length,
            max_length,
            ..
        } = setting.limits;
        let from = self
            .feed_forward
            .map_or(self.length, |(l, _)| l)
            .clamp(min_length, max_length);
        let step = if from + SLOPE_STEP <= max_length {
            SLOPE_STEP
        } else {
            -SLOPE_STEP
        };
        let solved = steady(setting, solver, from, self.warm).and_then(|(at, warm)| {
            steady(setting, solver, from + step, Some(warm)).map(|(next, _)| (at, next, warm))
        });
        let (at, next, warm) = match solved {
            Ok(s) => s,
            Err(error) => {
                events.push(Event::WinchFeedForwardFailed {
                    ship_speed: setting.ship_speed,
                    cable_payed_out: from,
                    error,
                });
                return self.feed_forward;
            }
        };
        self.warm = Some(warm);
        let value = target.of_solution(&at);
        let slope = (target.of_solution(&next) - value) / step;
        if !slope.is_finite() || slope == 0.0 {
            return self.feed_forward;
        }
        if slope < 0.0 {
            // Past the top of the tension's curve (in a turn, more cable slows the body and
            // the tension falls): the demand is on the shorter side, or above the top.
            let cable = if value < target.goal() {
                if !self.limited {
                    let (input, unit) = target.input();
                    events.push(Event::WinchLimited {
                        input,
                        unit,
                        value: target.goal(),
                        reachable: (self.reachable(setting, target, solver).0, value),
                        cable: from,
                    });
                }
                self.limited = true;
                from
            } else {
                self.limited = false;
                (from - BACK_STEP).max(min_length)
            };
            self.feed_forward = Some((cable, self.feed_forward.map_or(0.0, |(_, s)| s)));
            return self.feed_forward;
        }
        let newton = ((target.goal() - value) / slope).clamp(-MAX_NEWTON_STEP, MAX_NEWTON_STEP);
        let unclamped = from + newton;
        let cable = unclamped.clamp(min_length, max_length);
        let beyond = cable != unclamped;
        if beyond && !self.limited {
            let (input, unit) = target.input();
            events.push(Event::WinchLimited {
                input,
                unit,
                value: target.goal(),
                reachable: self.reachable(setting, target, solver),
                cable,
            });
        }
        self.limited = beyond;
        self.feed_forward = Some((cable, slope));
        self.feed_forward
    }

    /// The held quantity at the drum's two limits (NaN where the solver has none).
    fn reachable(&self, setting: &WinchSetting, target: Held, solver: &SteadySolver) -> (f64, f64) {
        let at = |cable| {
            steady(setting, solver, cable, self.warm)
                .map_or(f64::NAN, |(s, _)| target.of_solution(&s))
        };
        (at(setting.limits.min_length), at(setting.limits.max_length))
    }

    /// Writes the state: cable payed out, speed, trim f64; the feed-forward as a flag u8 and
    /// its cable and slope f64; the warm start ([`WarmStart::write_snapshot`]); the condition
    /// as a flag u8 and its speed and turn rate f64; the over-tension and limited flags u8.
    pub fn write_snapshot(&self, w: &mut Writer) {
        w.f64(self.length);
        w.f64(self.speed);
        w.f64(self.trim);
        w.bool(self.feed_forward.is_some());
        if let Some((cable, slope)) = self.feed_forward {
            w.f64(cable);
            w.f64(slope);
        }
        WarmStart::write_snapshot(self.warm.as_ref(), w);
        w.bool(self.condition.is_some());
        if let Some((speed, rate)) = self.condition {
            w.f64(speed);
            w.f64(rate);
        }
        w.bool(self.over_tension);
        w.bool(self.limited);
    }

    /// Reads what [`WinchControl::write_snapshot`] wrote; every value must be finite, the
    /// trim within its bound.
    pub fn read_snapshot(r: &mut Reader<'_>) -> Result<WinchControl, SnapshotError> {
        let length = finite("winch cable payed out", r.f64()?)?;
        let speed = finite("winch speed", r.f64()?)?;
        let trim = finite("winch trim", r.f64()?)?;
        if trim.abs() > MAX_TRIM {
            return Err(SnapshotError::Invalid(format!(
                "winch trim {trim} m is outside [-{MAX_TRIM}, {MAX_TRIM}] m"
            )));
        }
        let feed_forward = if r.bool()? {
            let cable = finite("winch feed-forward", r.f64()?)?;
            let slope = finite("winch feed-forward slope", r.f64()?)?;
            Some((cable, slope))
        } else {
            None
        };
        let warm = WarmStart::read_snapshot(r)?;
        let condition = if r.bool()? {
            let speed = finite("winch feed-forward speed", r.f64()?)?;
            let rate = finite("winch feed-forward turn rate", r.f64()?)?;
            Some((speed, rate))
        } else {
            None
        };
        Ok(WinchControl {
            length,
            speed,
            feed_forward,
            trim,
            condition,
            warm,
            over_tension: r.bool()?,
            limited: r.bool()?,
        })
    }

    /// Whether the state fits `limits` in `mode` (a restored state's check): the cable within
    /// the drum and the speed within the winch's in every mode but length mode.
    pub fn check(&self, mode: WinchMode, limits: &WinchLimits) -> Result<(), SimulationError> {
        if mode == WinchMode::Length {
            return Ok(());
        }
        let (lo, hi) = (limits.min_length, limits.max_length);
        if !(lo - LENGTH_SLACK..=hi + LENGTH_SLACK).contains(&self.length) {
            return Err(RangeError::new(
                "cable.payedOut",
                self.length,
                Some("m"),
                format!("[{lo}, {hi}] m (the winch's limits)"),
            )
            .into());
        }
        let top = limits.max_speed * (1.0 + 1e-9);
        if self.speed.abs() > top {
            return Err(RangeError::new(
                "winch.speed",
                self.speed,
                Some("m/s"),
                format!("[-{top}, {top}] m/s (the winch's limits)"),
            )
            .into());
        }
        Ok(())
    }
}

/// The steady solution at `cable` [m] for the ship's motion `setting` gives, from `warm`.
fn steady(
    setting: &WinchSetting,
    solver: &SteadySolver,
    cable: f64,
    warm: Option<WarmStart>,
) -> Result<(SteadySolution, WarmStart), SolveError> {
    let condition = Condition {
        ship_speed: setting.ship_speed,
        turn_rate: setting.turn_rate,
        cable_payed_out: cable,
    };
    solver.solve_from(&condition, warm, setting.drift_angle)
}

/// `h` [s] as the whole number of nanoseconds it is within a relative 1e-9 of (else as it is):
/// importers add up time in their own ways (fmpy's steps are differences of `k h`, libcosim's of
/// integer nanoseconds), and a rounding error in the winch's law would move the cable by as
/// much and, through the time-domain model's remeshing, the outputs by millimetres.
fn whole_nanoseconds(h: f64) -> f64 {
    let nanoseconds = (h * 1e9).round();
    let whole = nanoseconds / 1e9;
    if ((whole - h) / h).abs() < 1e-9 {
        whole
    } else {
        h
    }
}

/// What `setting` holds (none in length and rate mode), its demand checked.
fn held(setting: &WinchSetting) -> Result<Option<Held>, SimulationError> {
    let positive = |name: &'static str, unit: &'static str, x: f64| {
        if x.is_finite() && x > 0.0 {
            Ok(x)
        } else {
            Err(SimulationError::from(RangeError::new(
                name,
                x,
                Some(unit),
                format!("(0, inf) {unit}"),
            )))
        }
    };
    match setting.mode {
        WinchMode::Length => Ok(None),
        WinchMode::Rate if setting.rate.is_finite() => Ok(None),
        WinchMode::Rate => Err(RangeError::new(
            "winch.rate",
            setting.rate,
            Some("m/s"),
            "a finite number (the winch runs at most at its speed)",
        )
        .into()),
        WinchMode::Tension => {
            let demand = positive("winch.tensionDemand", "N", setting.tension_demand)?;
            Ok(Some(Held::Tension(
                demand.min(setting.limits.rated_tension),
            )))
        }
        WinchMode::Depth => Ok(Some(Held::Depth(positive(
            "winch.depthDemand",
            "m",
            setting.depth_demand,
        )?))),
    }
}
