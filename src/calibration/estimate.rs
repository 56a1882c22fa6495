//! The estimation: first guesses the paper's way (the static offset from the straight legs, the
//! current from the DH excursion over the body heading in full turns, paper Eqs. 46-47), then
//! bounded nonlinear least squares (Levenberg-Marquardt, the `levenberg-marquardt` crate) on
//! the body-heading residual over the whole log, then the uncertainty from the Jacobian at the
//! optimum and the parameters the log cannot tell apart.
//!
//! Bounds are kept by the sine transform `theta = lo + (hi - lo) (1 + sin phi) / 2` (the
//! optimiser works in `phi`). The residuals of a log are correlated in time (the body's
//! response lasts many samples), so the covariance `s^2 (J^T J)^-1` is inflated by the AR(1)
//! factor `(1 + rho) / (1 - rho)` of the residuals' lag-one autocorrelation `rho`.
//!
//! SI throughout; angles [rad], speeds [m/s].

use super::log::TrialLog;
use super::parameters::{
    FilterConstant, Parameter, ParameterKey, system_value, with_filter_constant, with_system_value,
};
use super::simulate::{Engine, Mode, Simulation, SimulationError, fit_metamodel, simulate};
use super::track::{SegmentKind, ShipTrack};
use crate::corrections::{OceanCurrent, SeaTrialCorrections};
use crate::system::TowedSystem;
use crate::turn_rate::{TurnFilterConstants, wrap_difference};
use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use lm_linalg::{DMatrix, DVector, Dyn, Owned};
use std::collections::HashMap;
use std::f64::consts::{PI, TAU};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// Two parameters whose estimates correlate more than this are reported as not identifiable
/// from the log [-].
pub const IDENTIFIABLE_CORRELATION: f64 = 0.95;

/// Time after the start of a leg that the offset's first guess leaves out, for the body to
/// settle after the turn before it [s].
pub const LEG_SETTLING: f64 = 90.0;

/// What to calibrate.
#[derive(Debug, Clone)]
pub struct Setup {
    /// The system to start from.
    pub system: TowedSystem,
    /// The fast mode's filter constants to start from.
    pub filter: TurnFilterConstants,
    /// The model to run.
    pub mode: Mode,
    /// What to fit.
    pub parameters: Vec<Parameter>,
    /// Largest number of optimiser iterations (each runs the model about once per fitted
    /// coefficient).
    pub max_iterations: usize,
}

/// One fitted value [SI].
#[derive(Debug, Clone, PartialEq)]
pub struct Estimate {
    /// What was fitted, and its bounds.
    pub parameter: Parameter,
    /// The first guess [SI].
    pub first_guess: f64,
    /// The estimate [SI].
    pub value: f64,
    /// Standard error [SI] (inflated for the residuals' correlation in time).
    pub standard_error: f64,
    /// 95 % interval, clipped to the bounds [SI].
    pub interval95: (f64, f64),
}

/// Parameters the log cannot tell apart.
#[derive(Debug, Clone, PartialEq)]
pub struct NotIdentifiable {
    /// Their names.
    pub parameters: Vec<String>,
    /// Correlation of the estimates [-] (for a pair).
    pub correlation: Option<f64>,
    /// Why, in words.
    pub reason: String,
}

/// Progress of a calibration, for a progress bar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Model runs so far.
    pub simulations: usize,
    /// Largest number of model runs expected.
    pub expected: usize,
    /// RMS body-heading residual of the latest evaluation [rad].
    pub rms: f64,
}

/// A calibration's result.
#[derive(Debug, Clone)]
pub struct Calibration {
    /// The fitted values, in the order asked.
    pub estimates: Vec<Estimate>,
    /// What the log cannot separate.
    pub not_identifiable: Vec<NotIdentifiable>,
    /// The system with the fitted coefficients.
    pub system: TowedSystem,
    /// The filter constants with the fitted ones.
    pub filter: TurnFilterConstants,
    /// The fitted corrections.
    pub corrections: SeaTrialCorrections,
    /// The ship's track from the log (legs, turns, smoothed motion).
    pub track: ShipTrack,
    /// Computed body heading at each log row before (the given system, no corrections) [rad].
    pub body_heading_before: Vec<f64>,
    /// Computed body heading after [rad].
    pub body_heading_after: Vec<f64>,
    /// Residual (measured minus computed body heading) before; `NaN` where not measured [rad].
    pub residual_before: Vec<f64>,
    /// Residual after [rad].
    pub residual_after: Vec<f64>,
    /// Model runs made.
    pub simulations: usize,
    /// Why the optimiser stopped.
    pub termination: String,
    /// Lag-one autocorrelation of the final residuals [-].
    pub residual_autocorrelation: f64,
}

/// Why a calibration failed.
#[derive(Debug, Clone, PartialEq)]
pub enum CalibrationError {
    /// The setup is not usable (what, in words).
    Setup(String),
    /// The model failed for the values tried.
    Model(ModelFailure),
}

/// Why the model could not run for the values tried.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelFailure {
    /// The values make a system the file checks refuse (what, in words).
    System(String),
    /// The run through the log failed.
    Simulation(SimulationError),
}

impl std::fmt::Display for ModelFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModelFailure::System(e) => write!(f, "{e}"),
            ModelFailure::Simulation(e) => write!(f, "{e}"),
        }
    }
}

impl std::fmt::Display for CalibrationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CalibrationError::Setup(e) => write!(f, "{e}"),
            CalibrationError::Model(e) => write!(f, "the model failed: {e}"),
        }
    }
}

impl std::error::Error for CalibrationError {}

/// From `phi` (the optimiser's) to the parameter's value.
fn to_value(phi: f64, bounds: Option<(f64, f64)>) -> f64 {
    match bounds {
        Some((lo, hi)) => lo + (hi - lo) * 0.5 * (1.0 + phi.sin()),
        None => phi,
    }
}

/// From the parameter's value to `phi`.
fn to_phi(value: f64, bounds: Option<(f64, f64)>) -> f64 {
    match bounds {
        Some((lo, hi)) => (2.0 * (value - lo) / (hi - lo) - 1.0)
            .clamp(-1.0, 1.0)
            .asin(),
        None => value,
    }
}

/// d value / d phi.
fn value_per_phi(phi: f64, bounds: Option<(f64, f64)>) -> f64 {
    match bounds {
        Some((lo, hi)) => (hi - lo) * 0.5 * phi.cos(),
        None => 1.0,
    }
}

/// Everything the residuals need, shared by the optimiser's calls.
struct Context<'a> {
    log: &'a TrialLog,
    track: &'a ShipTrack,
    setup: &'a Setup,
    /// Log rows with a measured body heading.
    rows: Vec<usize>,
    /// Model runs by the bits of the values that need one.
    cache: Mutex<HashMap<Vec<u64>, std::sync::Arc<Simulation>>>,
    simulations: AtomicUsize,
    expected: usize,
    progress: &'a (dyn Fn(Progress) + Sync),
}

impl Context<'_> {
    /// The system and filter constants for the values `theta`.
    fn system_and_filter(
        &self,
        theta: &[f64],
    ) -> Result<(TowedSystem, TurnFilterConstants), ModelFailure> {
        let mut system = self.setup.system.clone();
        let mut filter = self.setup.filter;
        for (p, &v) in self.setup.parameters.iter().zip(theta) {
            match &p.key {
                ParameterKey::System(key) => {
                    system = with_system_value(&system, key, v).map_err(ModelFailure::System)?;
                }
                ParameterKey::Filter(which) => filter = with_filter_constant(filter, *which, v),
                _ => {}
            }
        }
        system
            .validate()
            .map_err(|e| ModelFailure::System(e.to_string()))?;
        Ok((system, filter))
    }

    /// The corrections for the values `theta` (the setup's zero where not fitted).
    fn corrections(&self, theta: &[f64]) -> SeaTrialCorrections {
        corrections_of(&self.setup.parameters, theta)
    }

    /// The model's run for the values `theta` (cached).
    fn simulation(&self, theta: &[f64]) -> Result<std::sync::Arc<Simulation>, ModelFailure> {
        let key: Vec<u64> = self
            .setup
            .parameters
            .iter()
            .zip(theta)
            .filter(|(p, _)| p.key.needs_simulation())
            .map(|(_, v)| v.to_bits())
            .collect();
        if let Some(s) = self.cache.lock().expect("cache").get(&key) {
            return Ok(s.clone());
        }
        let (system, filter) = self.system_and_filter(theta)?;
        let simulation = run_model(self.setup.mode, &system, filter, self.track, &self.log.time)
            .map_err(ModelFailure::Simulation)?;
        let simulation = std::sync::Arc::new(simulation);
        let mut cache = self.cache.lock().expect("cache");
        if cache.len() > 64 {
            cache.clear();
        }
        cache.insert(key, simulation.clone());
        drop(cache);
        let done = self.simulations.fetch_add(1, Ordering::Relaxed) + 1;
        let rms = rms(&residuals_of(
            self.log,
            &simulation,
            &self.corrections(theta),
            &self.rows,
        ));
        (self.progress)(Progress {
            simulations: done,
            expected: self.expected,
            rms,
        });
        Ok(simulation)
    }

    /// Residuals at the used rows for the values `theta` [rad].
    fn residuals(&self, theta: &[f64]) -> Result<Vec<f64>, ModelFailure> {
        let simulation = self.simulation(theta)?;
        Ok(residuals_of(
            self.log,
            &simulation,
            &self.corrections(theta),
            &self.rows,
        ))
    }

    /// Finite-difference step for parameter `j` at value `v` [SI].
    fn step(&self, j: usize, v: f64) -> f64 {
        let p = &self.setup.parameters[j];
        let step = match p.key {
            ParameterKey::StaticOffset | ParameterKey::CurrentDirection => 1e-4,
            ParameterKey::CurrentSpeedDifference => 1e-3,
            // Solvers converge to tolerances: steps of 1 % stay clear of their noise.
            ParameterKey::Filter(_) | ParameterKey::System(_) => {
                let span = p.bounds.map_or(1.0, |(lo, hi)| hi - lo);
                (0.01 * v.abs()).max(1e-3 * span)
            }
        };
        // Step inward from an upper bound.
        match p.bounds {
            Some((_, hi)) if v + step > hi => -step,
            _ => step,
        }
    }

    /// Jacobian of the residuals in the values (columns: d residual / d value) at `theta`,
    /// the model runs of the columns in parallel.
    fn jacobian(&self, theta: &[f64]) -> Result<DMatrix<f64>, ModelFailure> {
        use rayon::prelude::*;
        let base = self.residuals(theta)?;
        let columns: Vec<Result<Vec<f64>, ModelFailure>> = (0..theta.len())
            .into_par_iter()
            .map(|j| {
                let h = self.step(j, theta[j]);
                let mut moved = theta.to_vec();
                moved[j] += h;
                let r = self.residuals(&moved)?;
                Ok(r.iter()
                    .zip(&base)
                    .map(|(a, b)| wrap_difference(a - b) / h)
                    .collect())
            })
            .collect();
        let mut jacobian = DMatrix::zeros(base.len(), theta.len());
        for (j, column) in columns.into_iter().enumerate() {
            for (i, v) in column?.into_iter().enumerate() {
                jacobian[(i, j)] = v;
            }
        }
        Ok(jacobian)
    }
}

/// The corrections in `theta` for `parameters` (zero where not fitted).
fn corrections_of(parameters: &[Parameter], theta: &[f64]) -> SeaTrialCorrections {
    let mut c = SeaTrialCorrections::default();
    let mut current = OceanCurrent::default();
    let mut has_current = false;
    for (p, &v) in parameters.iter().zip(theta) {
        match p.key {
            ParameterKey::StaticOffset => c.static_offset = v,
            ParameterKey::CurrentSpeedDifference => {
                current.speed_difference = v;
                has_current = true;
            }
            ParameterKey::CurrentDirection => {
                current.direction = v;
                has_current = true;
            }
            _ => {}
        }
    }
    c.current = has_current.then_some(current);
    c
}

/// Runs the model of `mode` for `system` through the track.
pub fn run_model(
    mode: Mode,
    system: &TowedSystem,
    filter: TurnFilterConstants,
    track: &ShipTrack,
    times: &[f64],
) -> Result<Simulation, SimulationError> {
    match mode {
        Mode::Dynamic => simulate(&Engine::Dynamic(system), track, times),
        Mode::Fast => {
            let metamodel = fit_metamodel(system)?;
            simulate(
                &Engine::Fast(&metamodel, filter, system.ship.drum_to_water),
                track,
                times,
            )
        }
    }
}

/// Measured minus computed body heading at `rows` [rad].
fn residuals_of(
    log: &TrialLog,
    simulation: &Simulation,
    corrections: &SeaTrialCorrections,
    rows: &[usize],
) -> Vec<f64> {
    rows.iter()
        .map(|&i| wrap_difference(log.body_heading[i] - simulation.body_heading(i, corrections)))
        .collect()
}

/// Root mean square [-].
pub fn rms(values: &[f64]) -> f64 {
    let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    (finite.iter().map(|v| v * v).sum::<f64>() / finite.len().max(1) as f64).sqrt()
}

/// Largest magnitude [-].
pub fn worst(values: &[f64]) -> f64 {
    values
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .fold(0.0, |a, v| a.max(v.abs()))
}

/// The optimiser's problem in `phi`.
struct Problem<'a, 'b> {
    context: &'b Context<'a>,
    phi: DVector<f64>,
    failure: &'b Mutex<Option<ModelFailure>>,
}

impl Problem<'_, '_> {
    fn theta(&self) -> Vec<f64> {
        self.context
            .setup
            .parameters
            .iter()
            .zip(self.phi.iter())
            .map(|(p, &f)| to_value(f, p.bounds))
            .collect()
    }

    fn fail(&self, e: ModelFailure) {
        self.failure.lock().expect("failure").get_or_insert(e);
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_, '_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        self.phi.copy_from(x);
    }

    fn params(&self) -> DVector<f64> {
        self.phi.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        match self.context.residuals(&self.theta()) {
            Ok(r) => Some(DVector::from_vec(r)),
            Err(e) => {
                self.fail(e);
                None
            }
        }
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        match self.context.jacobian(&self.theta()) {
            Ok(mut j) => {
                for (c, (p, &f)) in self
                    .context
                    .setup
                    .parameters
                    .iter()
                    .zip(self.phi.iter())
                    .enumerate()
                {
                    let scale = value_per_phi(f, p.bounds);
                    j.column_mut(c).scale_mut(scale);
                }
                Some(j)
            }
            Err(e) => {
                self.fail(e);
                None
            }
        }
    }
}

/// First guesses the paper's way from the model's run without corrections: the offset is the
/// mean DH excess over the straight legs (each leg after [`LEG_SETTLING`], the legs weighted
/// equally, so that a current cancels over legs on opposite headings), and the current comes
/// from the DH excess over the body heading in full turns, `e = c + A sin(psi_b) + B cos(psi_b)`:
/// paper Eq. 46, `tan a = dUc / U` with `a = sqrt(A^2 + B^2)` half the excursion, and the
/// direction from its phase, `atan2(-B, A)` (Eq. 47 reads it from the depth trace: shallowest
/// going with the current; the DH phase gives the same without a depth log). Without full
/// turns the legs stand in for them if they head three or more ways. Returns
/// (offset [rad], speed difference [m/s], direction [rad]).
pub fn first_guesses(
    log: &TrialLog,
    track: &ShipTrack,
    simulation: &Simulation,
) -> (f64, f64, f64) {
    let excess = |i: usize| {
        let measured = wrap_difference(simulation.ship_heading[i] - log.body_heading[i]);
        wrap_difference(measured - simulation.heading_difference[i])
    };
    let finite = |i: &usize| {
        log.body_heading[*i].is_finite() && simulation.heading_difference[*i].is_finite()
    };
    let legs: Vec<Vec<usize>> = track
        .segments
        .iter()
        .filter(|s| s.kind == SegmentKind::Leg)
        .map(|s| {
            let t0 = log.time[s.rows.0] + LEG_SETTLING;
            let settled: Vec<usize> = (s.rows.0..s.rows.1)
                .filter(|&i| log.time[i] >= t0)
                .filter(finite)
                .collect();
            if settled.is_empty() {
                (s.rows.0..s.rows.1).filter(finite).collect()
            } else {
                settled
            }
        })
        .filter(|rows: &Vec<usize>| !rows.is_empty())
        .collect();
    let mean = |rows: &[usize]| rows.iter().map(|&i| excess(i)).sum::<f64>() / rows.len() as f64;
    let offset = if legs.is_empty() {
        let all: Vec<usize> = (0..log.len()).filter(finite).collect();
        if all.is_empty() { 0.0 } else { mean(&all) }
    } else {
        legs.iter().map(|rows| mean(rows)).sum::<f64>() / legs.len() as f64
    };
    let mut turn_rows: Vec<usize> = track
        .segments
        .iter()
        .filter(|s| s.kind == SegmentKind::FullTurn)
        .flat_map(|s| s.rows.0..s.rows.1)
        .filter(finite)
        .collect();
    if turn_rows.is_empty() {
        let mut quadrants = [false; 4];
        for rows in &legs {
            if let Some(&i) = rows.first() {
                let q = (log.body_heading[i].rem_euclid(TAU) / (0.5 * PI) + 0.5) as usize % 4;
                quadrants[q] = true;
            }
        }
        if quadrants.iter().filter(|&&q| q).count() >= 3 {
            turn_rows = legs.concat();
        }
    }
    if turn_rows.len() < 10 {
        return (offset, 0.0, 0.0);
    }
    // Linear least squares for (c, A, B).
    let mut normal = nalgebra::Matrix3::<f64>::zeros();
    let mut rhs = nalgebra::Vector3::<f64>::zeros();
    let mut speed = 0.0;
    for &i in &turn_rows {
        let psi = log.body_heading[i];
        let x = nalgebra::Vector3::new(1.0, psi.sin(), psi.cos());
        normal += x * x.transpose();
        rhs += x * excess(i);
        speed += simulation.ship_speed[i];
    }
    speed /= turn_rows.len() as f64;
    let Some(solution) = normal.lu().solve(&rhs) else {
        return (offset, 0.0, 0.0);
    };
    let (a, b) = (solution[1], solution[2]);
    let amplitude = a.hypot(b);
    (
        offset,
        speed * amplitude.tan(),
        (-b).atan2(a).rem_euclid(TAU),
    )
}

/// Calibrates `setup` to `log`; `progress` hears of every model run.
pub fn calibrate(
    log: &TrialLog,
    setup: &Setup,
    progress: &(dyn Fn(Progress) + Sync),
) -> Result<Calibration, CalibrationError> {
    if setup.parameters.is_empty() {
        return Err(CalibrationError::Setup("nothing to fit".into()));
    }
    for (i, p) in setup.parameters.iter().enumerate() {
        if setup.parameters[..i].iter().any(|q| q.key == p.key) {
            return Err(CalibrationError::Setup(format!(
                "{} is asked twice",
                p.key.name()
            )));
        }
        if setup.mode == Mode::Dynamic && matches!(p.key, ParameterKey::Filter(_)) {
            return Err(CalibrationError::Setup(format!(
                "{} is a fast-mode filter constant: the dynamic model has no filter (use \
                 --mode fast)",
                p.key.name()
            )));
        }
    }
    let track = ShipTrack::new(log);
    let rows: Vec<usize> = (0..log.len())
        .filter(|&i| log.body_heading[i].is_finite())
        .collect();
    let p = setup.parameters.len();
    if rows.len() <= p {
        return Err(CalibrationError::Setup(format!(
            "the log has {} measured body headings, too few for {p} parameters",
            rows.len()
        )));
    }
    let expensive = setup
        .parameters
        .iter()
        .filter(|p| p.key.needs_simulation())
        .count();
    let expected = 1 + (setup.max_iterations + 2) * (expensive + 1).max(1);
    let context = Context {
        log,
        track: &track,
        setup,
        rows,
        cache: Mutex::new(HashMap::new()),
        simulations: AtomicUsize::new(0),
        expected,
        progress,
    };
    // The starting values: the system's and filter's own, the corrections' first guesses.
    let start_values: Vec<f64> = setup
        .parameters
        .iter()
        .map(|p| match &p.key {
            ParameterKey::System(key) => system_value(&setup.system, key).unwrap_or(f64::NAN),
            ParameterKey::Filter(FilterConstant::Stage1) => setup.filter.stage1,
            ParameterKey::Filter(FilterConstant::Attack) => setup.filter.attack,
            ParameterKey::Filter(FilterConstant::Release) => setup.filter.release,
            _ => 0.0,
        })
        .collect();
    let uncorrected: Vec<f64> = setup
        .parameters
        .iter()
        .zip(&start_values)
        .map(|(p, &v)| if p.key.needs_simulation() { v } else { 0.0 })
        .collect();
    let before = context
        .simulation(&uncorrected)
        .map_err(CalibrationError::Model)?;
    let (offset0, speed0, direction0) = first_guesses(log, &track, &before);
    let first: Vec<f64> = setup
        .parameters
        .iter()
        .zip(&start_values)
        .map(|(p, &v)| {
            let guess = match p.key {
                ParameterKey::StaticOffset => offset0,
                ParameterKey::CurrentSpeedDifference => speed0,
                ParameterKey::CurrentDirection => direction0,
                _ => v,
            };
            match p.bounds {
                // Strictly inside, where the transform's slope is not zero.
                Some((lo, hi)) => guess.clamp(lo + 1e-3 * (hi - lo), hi - 1e-3 * (hi - lo)),
                None => guess,
            }
        })
        .collect();
    let failure = Mutex::new(None);
    let problem = Problem {
        context: &context,
        phi: DVector::from_iterator(
            p,
            setup
                .parameters
                .iter()
                .zip(&first)
                .map(|(p, &v)| to_phi(v, p.bounds)),
        ),
        failure: &failure,
    };
    let (problem, report) = LevenbergMarquardt::new()
        .with_patience(setup.max_iterations.max(1))
        .with_ftol(1e-8)
        .with_xtol(1e-8)
        .minimize(problem);
    if let Some(e) = failure.lock().expect("failure").take() {
        return Err(CalibrationError::Model(e));
    }
    let mut theta = problem.theta();
    // The optimum's Jacobian in the values, for the uncertainty.
    let jacobian = context.jacobian(&theta).map_err(CalibrationError::Model)?;
    let residuals = context.residuals(&theta).map_err(CalibrationError::Model)?;
    let rho = lag_one_autocorrelation(&residuals).clamp(0.0, 0.995);
    let inflation = (1.0 + rho) / (1.0 - rho);
    let n = residuals.len();
    let variance = residuals.iter().map(|r| r * r).sum::<f64>() / (n - p).max(1) as f64;
    let (covariance, null_directions) = covariance(&jacobian, variance * inflation);
    let names: Vec<String> = setup.parameters.iter().map(|p| p.key.name()).collect();
    let mut not_identifiable = Vec::new();
    for direction in &null_directions {
        let members: Vec<String> = direction
            .iter()
            .enumerate()
            .filter(|(_, v)| v.abs() > 0.2)
            .map(|(i, _)| names[i].clone())
            .collect();
        not_identifiable.push(NotIdentifiable {
            reason: if members.len() == 1 {
                "the log does not move the body heading with it".into()
            } else {
                "the log moves the body heading only with a combination of them".into()
            },
            parameters: members,
            correlation: None,
        });
    }
    for i in 0..p {
        for j in i + 1..p {
            let c = covariance[(i, j)] / (covariance[(i, i)] * covariance[(j, j)]).sqrt();
            if c.abs() > IDENTIFIABLE_CORRELATION {
                not_identifiable.push(NotIdentifiable {
                    parameters: vec![names[i].clone(), names[j].clone()],
                    correlation: Some(c),
                    reason: format!(
                        "their estimates correlate by {c:.3}: the log cannot tell them apart"
                    ),
                });
            }
        }
    }
    // A negative speed difference is the positive one setting the other way.
    let speed = setup
        .parameters
        .iter()
        .position(|p| p.key == ParameterKey::CurrentSpeedDifference);
    let direction = setup
        .parameters
        .iter()
        .position(|p| p.key == ParameterKey::CurrentDirection);
    if let Some(s) = speed
        && theta[s] < 0.0
    {
        theta[s] = -theta[s];
        if let Some(d) = direction {
            theta[d] += PI;
        }
    }
    if let Some(d) = direction {
        theta[d] = theta[d].rem_euclid(TAU);
    }
    let estimates: Vec<Estimate> = setup
        .parameters
        .iter()
        .enumerate()
        .map(|(i, parameter)| {
            let standard_error = covariance[(i, i)].sqrt();
            let half = 1.96 * standard_error;
            let (mut lo, mut hi) = (theta[i] - half, theta[i] + half);
            if let Some((a, b)) = parameter.bounds {
                let (a, b) = if parameter.key == ParameterKey::CurrentSpeedDifference {
                    (0.0, b)
                } else {
                    (a, b)
                };
                lo = lo.clamp(a, b);
                hi = hi.clamp(a, b);
            } else if half >= PI {
                (lo, hi) = (0.0, TAU);
            }
            Estimate {
                parameter: parameter.clone(),
                first_guess: first[i],
                value: theta[i],
                standard_error,
                interval95: (lo, hi),
            }
        })
        .collect();
    let (system, filter) = context
        .system_and_filter(&theta)
        .map_err(|e| CalibrationError::Setup(e.to_string()))?;
    let after = context
        .simulation(&theta)
        .map_err(CalibrationError::Model)?;
    let none = SeaTrialCorrections::default();
    let corrections = context.corrections(&theta);
    let all: Vec<usize> = (0..log.len()).collect();
    let body_heading_before: Vec<f64> =
        all.iter().map(|&i| before.body_heading(i, &none)).collect();
    let body_heading_after: Vec<f64> = all
        .iter()
        .map(|&i| after.body_heading(i, &corrections))
        .collect();
    let residual = |computed: &[f64]| -> Vec<f64> {
        (0..log.len())
            .map(|i| wrap_difference(log.body_heading[i] - computed[i]))
            .collect()
    };
    Ok(Calibration {
        estimates,
        not_identifiable,
        system,
        filter,
        corrections,
        residual_before: residual(&body_heading_before),
        residual_after: residual(&body_heading_after),
        body_heading_before,
        body_heading_after,
        track: track.clone(),
        simulations: context.simulations.load(Ordering::Relaxed),
        termination: format!("{:?}", report.termination),
        residual_autocorrelation: rho,
    })
}

/// Lag-one autocorrelation of `values` [-].
fn lag_one_autocorrelation(values: &[f64]) -> f64 {
    let n = values.len();
    if n < 3 {
        return 0.0;
    }
    let mean = values.iter().sum::<f64>() / n as f64;
    let var: f64 = values.iter().map(|v| (v - mean).powi(2)).sum();
    if var == 0.0 {
        return 0.0;
    }
    let cov: f64 = values
        .windows(2)
        .map(|w| (w[0] - mean) * (w[1] - mean))
        .sum();
    cov / var
}

/// Covariance `variance (J^T J)^-1` of the estimates, from the SVD of the column-scaled
/// Jacobian; directions whose singular value is below 1e-6 of the largest are returned as not
/// identifiable (their variance is that of the cut-off, huge).
fn covariance(jacobian: &DMatrix<f64>, variance: f64) -> (nalgebra::DMatrix<f64>, Vec<Vec<f64>>) {
    let (n, p) = jacobian.shape();
    let j = nalgebra::DMatrix::from_fn(n, p, |r, c| jacobian[(r, c)]);
    let scales: Vec<f64> = (0..p).map(|c| j.column(c).norm().max(1e-300)).collect();
    let mut scaled = j.clone();
    for (c, s) in scales.iter().enumerate() {
        scaled.column_mut(c).scale_mut(1.0 / s);
    }
    let svd = scaled.svd(false, true);
    let v_t = svd.v_t.expect("asked for V");
    let largest = svd.singular_values.max();
    let cut = 1e-6 * largest.max(1e-300);
    let mut inverse = nalgebra::DMatrix::<f64>::zeros(p, p);
    let mut null = Vec::new();
    for (k, &s) in svd.singular_values.iter().enumerate() {
        let row = v_t.row(k);
        let s_used = if s < cut {
            null.push(row.iter().copied().collect());
            cut
        } else {
            s
        };
        inverse += row.transpose() * row / (s_used * s_used);
    }
    let covariance = nalgebra::DMatrix::from_fn(p, p, |a, b| {
        variance * inverse[(a, b)] / (scales[a] * scales[b])
    });
    (covariance, null)
}
