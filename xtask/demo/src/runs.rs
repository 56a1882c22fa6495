//! The demo's four runs of one maneuver, each through its own instance of the FMU.

use anyhow::{Context, Result, anyhow};

use crate::fmu::UnpackedFmu;
use crate::maneuver::{self, CABLE_PAYED_OUT, SPEED, STEP};

/// How one run computes the towed system.
#[derive(Debug, Clone, Copy)]
pub struct Configuration {
    /// Legend and CSV label.
    pub label: &'static str,
    /// Short name for the CSV header.
    pub key: &'static str,
    /// The `mode` parameter's code (docs/interface.md: 1 fast, 2 accurate, 3 dynamic).
    pub mode: i32,
    /// The `turnFilter` parameter.
    pub turn_filter: bool,
}

/// The runs, the reference (the time-domain model) last.
pub const CONFIGURATIONS: [Configuration; 4] = [
    Configuration {
        label: "fast, no filter (the paper's steady-state QUICKTOW)",
        key: "fastUnfiltered",
        mode: 1,
        turn_filter: false,
    },
    Configuration {
        label: "fast with the two-stage turn-rate filter",
        key: "fast",
        mode: 1,
        turn_filter: true,
    },
    Configuration {
        label: "accurate (steady-state solver, filtered turn rate)",
        key: "accurate",
        mode: 2,
        turn_filter: true,
    },
    Configuration {
        label: "dynamic (time-domain model: the reference)",
        key: "dynamic",
        mode: 3,
        turn_filter: true,
    },
];

/// What one run gives at one communication point.
#[derive(Debug, Clone, Copy)]
pub struct Sample {
    /// [s]
    pub time: f64,
    /// Ship's heading minus the body's [rad].
    pub heading_difference: f64,
    /// Depth of the body [m].
    pub body_depth: f64,
}

/// One run of the maneuver.
pub struct Run {
    pub configuration: Configuration,
    /// At t = 0 and after every step.
    pub samples: Vec<Sample>,
}

/// Flies the maneuver in `configuration` through a fresh instance of `fmu`'s binary.
pub fn fly(
    fmu: &UnpackedFmu,
    binary: &abi_loader::Binary,
    configuration: Configuration,
) -> Result<Run> {
    let reference = |name: &str| fmu.reference(name);
    let error = |message: String| anyhow!("{}: {message}", configuration.label);
    let instance = binary
        .instantiate("demo", &fmu.resource_location, &fmu.guid)
        .map_err(error)?;
    instance
        .set_integer(reference("mode")?, configuration.mode)
        .map_err(error)?;
    instance
        .set_boolean(reference("turnFilter")?, configuration.turn_filter)
        .map_err(error)?;
    // The turn rate from `ship.yawRate` (code 2): the exact rate of each step, where rates
    // differenced from headings sit a rounding error off it.
    instance
        .set_integer(reference("turnRateSource")?, 2)
        .map_err(error)?;
    let heading = reference("ship.heading")?;
    let yaw_rate = reference("ship.yawRate")?;
    instance
        .set_real(reference("ship.speed")?, SPEED)
        .map_err(error)?;
    instance
        .set_real(reference("cablePayedOut")?, CABLE_PAYED_OUT)
        .map_err(error)?;
    instance
        .set_real(heading, maneuver::heading(0.0))
        .map_err(error)?;
    instance
        .set_real(yaw_rate, maneuver::yaw_rate(0.0))
        .map_err(error)?;
    instance.initialize().map_err(error)?;
    let outputs = [reference("headingDifference")?, reference("body.depth")?];
    let read = |time: f64| -> Result<Sample> {
        let mut values = [0.0; 2];
        instance.get_reals(&outputs, &mut values).map_err(error)?;
        Ok(Sample {
            time,
            heading_difference: values[0],
            body_depth: values[1],
        })
    };
    let steps = (maneuver::duration() / STEP).round() as usize;
    let mut samples = Vec::with_capacity(steps + 1);
    samples.push(read(0.0)?);
    for step in 0..steps {
        let time = step as f64 * STEP;
        // The heading the ship reaches at the end of the step, so that the outputs read at
        // t + h and the ship's heading of that row belong to the same instant; the yaw rate
        // of the step.
        instance
            .set_real(heading, maneuver::heading(time + STEP))
            .map_err(error)?;
        instance
            .set_real(yaw_rate, maneuver::yaw_rate(time))
            .map_err(error)?;
        instance
            .do_step(time, STEP)
            .map_err(error)
            .with_context(|| format!("at t = {time:.1} s"))?;
        samples.push(read((step + 1) as f64 * STEP)?);
    }
    instance.terminate().map_err(error)?;
    Ok(Run {
        configuration,
        samples,
    })
}

/// Worst and RMS difference of `run`'s heading difference from `reference`'s [rad].
pub fn error_against(run: &Run, reference: &Run) -> (f64, f64) {
    let differences: Vec<f64> = run
        .samples
        .iter()
        .zip(&reference.samples)
        .map(|(a, b)| a.heading_difference - b.heading_difference)
        .collect();
    let worst = differences.iter().fold(0.0_f64, |m, d| m.max(d.abs()));
    let rms = (differences.iter().map(|d| d * d).sum::<f64>() / differences.len() as f64).sqrt();
    (worst, rms)
}
